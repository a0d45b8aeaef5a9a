"""Size the system and select its parts (``hydsize size``; docs/model.md §2)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from hydsize.catalog.loader import Catalog
    from hydsize.catalog.select import DesignSelection
    from hydsize.io.design_file import LoadedDesign
    from hydsize.search.build import BuiltDesign
    from hydsize.workflows.inputs import RequirementsFile


@dataclass(frozen=True)
class SizeOptions:
    """Options of :func:`size`.

    Attributes
    ----------
    output : Path, optional
        Write the design file here, atomically — also when the selection fails (the file
        is then marked failing).
    strict : bool
        Criteria whose data no catalogue gives count as failures.
    force : bool
        Replace an existing output (atomically, once the new one is complete); without
        it an existing output is refused (issue 20: the same rule for every writer).
    custom : bool
        A reservoir or accumulator role no catalogue part fills gets a part designed to a
        procurement specification (docs/catalogs.md "Parts designed to specification");
        False: catalogue parts only (``--no-custom``).
    """

    output: Path | None = None
    strict: bool = False
    force: bool = False
    custom: bool = True


@dataclass(frozen=True, eq=False)
class SizeResult:
    """A sized design: the selection, the design document, and the verdict."""

    requirements: RequirementsFile
    catalog: Catalog
    built: BuiltDesign
    options: SizeOptions = field(default_factory=SizeOptions)

    @property
    def selection(self) -> DesignSelection:
        return self.built.selection

    @property
    def passed(self) -> bool:
        """Every role has a part that fails no criterion."""
        return bool(self.built.selection.passed)

    @property
    def unknown(self) -> list[str]:
        """``role.criterion`` of the chosen parts' criteria whose data no catalogue gives."""
        return [f"{role}.{c.name}" for role, rs in self.built.selection.roles.items()
                if rs.evaluation is not None for c in rs.evaluation.checks if c.passed is None]

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): passed, and nothing unknown
        under ``strict`` — what is shown, the JSON ``"passed"`` and the exit status 0."""
        from hydsize.checks import verdict

        return verdict(self.passed, self.unknown, self.options.strict)

    @cached_property
    def design(self) -> LoadedDesign:
        """The design as its written file would be read back."""
        from hydsize.workflows.inputs import as_read_back

        return as_read_back(self.built.document, self.requirements.source)

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize size --json`` prints (SI; ``"passed"``: :attr:`accepted`)."""
        from hydsize.report.sizing import sizing_to_json

        sel = self.built.selection
        out = self.options.output
        return {
            "requirements": self.requirements.source,
            "sizing": sizing_to_json(sel.sizing),
            "selection": sel.to_json(),
            "settings": sel.settings,
            "overrides": [list(o) for o in self.catalog.overrides],
            "design_file": str(out) if out else None,
            "passed": self.accepted,
            "unknown": self.unknown,
            "strict": self.options.strict,
        }


def size(requirements: RequirementsFile, catalog: Catalog,
         options: SizeOptions | None = None) -> SizeResult:
    """Size, select and assemble a design; write it when ``options.output`` says where.

    The design is complete even when no part meets a role (the closest candidate is used;
    the result then fails and ``built.unmet`` names the roles).
    """
    from hydsize.io.design_file import write_design
    from hydsize.search.build import build_design

    options = options or SizeOptions()
    if options.output is not None:
        from hydsize.io.folders import check_output_file

        check_output_file(options.output, force=options.force, expected="DESIGN.toml")
    req = requirements
    built = build_design(req.values, req.tables, req.source, catalog, custom=options.custom)
    if options.output is not None:
        write_design(options.output, built.document)
    return SizeResult(requirements, catalog, built, options)
