"""Building a design from requirements: size, select, assemble, document (no file written).

The orchestration of ``hydsize size`` (and of the API's ``hydsize.size``, the report and
``check``'s re-selection): :func:`hydsize.catalog.select.select_design` chooses the parts,
:func:`hydsize.design.assemble_circuit` gives the simulation parameters, and
:func:`hydsize.io.design_file.design_document` the TOML document that
:func:`hydsize.io.design_file.write_design` writes.  ``--verify`` builds on it
(:mod:`hydsize.search.verify`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import Part
from hydsize.catalog.select import DesignSelection, select_design
from hydsize.design import Assembled, assemble_circuit, design_parts
from hydsize.io.design_file import design_document
from hydsize.requirements import Requirements


@dataclass(frozen=True)
class BuiltDesign:
    """A design made from requirements: selection, the parts written, and its document."""

    requirements: Requirements
    selection: DesignSelection
    parts: dict[str, Part]
    unmet: list[str]
    assembled: Assembled
    document: dict[str, Any]


def build_design(
    req: Requirements, requirements_raw: Mapping[str, Any], source: str, catalog: Catalog,
    *, custom: bool = True,
) -> BuiltDesign:
    """Size, select and assemble a design from requirements (no file written).

    ``custom``: a role no catalogue part fills gets a part designed to specification
    (:mod:`hydsize.catalog.custom`; False: ``--no-custom``, the role stays unmet).
    """
    selection = select_design(req, catalog, custom=custom)
    parts, unmet = design_parts(selection)
    assembled = assemble_circuit(req, selection.sizing, selection.settings, parts, catalog)
    doc = design_document(requirements_raw=requirements_raw, requirements_source=source,
                          selection=selection, parts=parts, unmet=unmet, assembled=assembled)
    return BuiltDesign(req, selection, parts, unmet, assembled, doc)
