"""docs/model.md §6 (the glossary) names only keys that exist where it says.

Every backticked ``section.key`` in a column of the glossary table is looked up in that
column's own registry: the requirements file's key table, the design file's ``[sizing]``
(:class:`hydsize.sizing.SizingResult`) and ``[settings]`` (``SETTINGS_UNITS``), the catalogue
schema's fields per role, and the simulator's parameter dataclasses.  A renamed key makes
this test fail until the glossary follows.
"""

from __future__ import annotations

import dataclasses
import re
import typing
from pathlib import Path

import pytest

from hydsize.catalog.schema import _ROLE_FIELDS
from hydsize.catalog.select import SETTINGS_UNITS
from hydsize.io.requirements_file import REQUIREMENT_KEYS
from hydsize.simulation.parameters import CircuitParameters
from hydsize.sizing import SizingResult

MODEL_MD = Path(__file__).resolve().parents[1] / "docs" / "model.md"
_NAME = re.compile(r"`([a-z_]+)\.([a-z_]+)`")


def _glossary_rows() -> list[list[str]]:
    text = MODEL_MD.read_text(encoding="utf-8")
    section = text.split("## 6. Glossary", 1)[1]
    rows = [line for line in section.splitlines() if line.startswith("| ")]
    header, body = rows[0], rows[2:]
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "symbol", "quantity", "SI unit", "requirements", "`[sizing]` / `[settings]`",
        "catalogue", "simulation"]
    return [[c.strip() for c in row.strip().strip("|").split("|")] for row in body]


def _simulation_names() -> set[tuple[str, str]]:
    hints = typing.get_type_hints(CircuitParameters)
    names = set()
    for section in dataclasses.fields(CircuitParameters):
        kind = hints[section.name]
        if dataclasses.is_dataclass(kind):
            names |= {(section.name, f.name) for f in dataclasses.fields(kind)}
    return names


REGISTRIES = {
    3: {(k.section, k.name) for k in REQUIREMENT_KEYS},
    4: {("sizing", f.name) for f in dataclasses.fields(SizingResult)}
    | {("settings", name) for name in SETTINGS_UNITS},
    5: {(role, spec.name) for role, specs in _ROLE_FIELDS.items() for spec in specs},
    6: _simulation_names(),
}


def test_the_glossary_has_the_core_quantities() -> None:
    symbols = {row[0] for row in _glossary_rows()}
    assert {"p_S", "p_cr", "p_T", "K_v", "ω_h", "A_A", "φ", "p_0", "β"} <= symbols


@pytest.mark.parametrize("row", _glossary_rows(), ids=lambda row: row[0])
def test_every_glossary_name_exists_in_its_column(row: list[str]) -> None:
    assert len(row) == 7, row
    for column, known in REGISTRIES.items():
        for section, key in _NAME.findall(row[column]):
            assert (section, key) in known, (
                f"docs/model.md §6, {row[0]}: `{section}.{key}` is not a known name in "
                f"column {column}")
