"""hydsize.units_table: pint's factors for the units hydsize's own files and reports use.

Evidence: every entry is the factor pint converts with — for several numbers, the table's
``number × factor`` equals pint's conversion bit for bit; and a workload of what a user of the
bundled data does (every catalogue part, both examples, a design written and read back,
simulate, check, analyze, report, the catalogue views, every spelling docs/cli.md lists)
needs no conversion the table lacks, so those commands never import pint.

When a new catalogue, parameter or display unit brings a unit the table lacks, the second
test fails naming it; ``python tests/test_units_table.py`` regenerates the table (the
current entries and the workload's misses, each computed by pint).
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
import sys
from pathlib import Path

import pytest

from hydsize import units, units_table

_NUMBERS = (1.0, 0.1, 3.7, 1e-7, 12345.678, -2.5, 7.3e9)

#: Spellings docs/cli.md §4 and units.SPELLINGS promise, per SI unit (read as a user types them).
SPELLINGS = {
    "Pa": ["Pa", "kPa", "MPa", "GPa", "bar", "mbar", "psi", "psig"],
    "revolution/s": ["rpm", "rev/min", "r/min", "1/min", "min⁻¹", "rev/s", "Hz"],
    "Hz": ["Hz", "kHz", "rad/s"],
    "rad/s": ["rad/s", "Hz"],
    "m": ["m", "mm", "cm", "µm", "μm", "in", "ft"],
    "m**2": ["m²", "cm²", "mm²", "in²", "m**2", "cm^2"],
    "m**3": ["m³", "L", "cm³", "in³"],
    "m**3/s": ["L/min", "l/min", "ℓ/min", "gpm", "m³/s", "cm³/s"],
    "N": ["N", "kN", "lbf"],
    "kg": ["kg", "g", "lb"],
    "s": ["s", "ms", "min", "h"],
    "1": ["%", ""],
}


@pytest.mark.parametrize("kind,table", [("parse", units_table.PARSE),
                                        ("display", units_table.DISPLAY)])
def test_every_entry_is_pints_factor(kind: str, table: dict[tuple[str, str], float]) -> None:
    for (source, target), factor in table.items():
        if kind == "parse":
            pint_values = [units._convert_with_pint(x, source, target, "", None, None)
                           for x in _NUMBERS]
        else:
            reg = units.registry()
            pint_values = [float(reg.Quantity(x, units._unit(source)).to(units._unit(target))
                                 .magnitude) for x in _NUMBERS]
        assert [x * factor for x in _NUMBERS] == pint_values, (source, target)


def test_the_offset_conversions_are_pints() -> None:
    """°C ↔ K, read and shown without pint (a temperature is an offset, not a factor): the
    same floats pint gives, for the numbers above and the temperatures hydsize quotes."""
    reg = units.registry()
    temperatures = (*_NUMBERS, 20.0, -40.0, -54.0, 100.0, 0.0)
    for (source, target), offset in units.OFFSET_PARSE.items():
        for x in temperatures:
            assert x + offset == units._convert_with_pint(x, source, target, "", None, None)
            assert units.parse_quantity(f"{x!r} {source}", target, allow_negative=True) == \
                x + offset
    for (source, target), offset in units.OFFSET_DISPLAY.items():
        for x in (t + 273.15 for t in temperatures):
            pint_value = float(reg.Quantity(x, units._unit(source)).to(units._unit(target))
                               .magnitude)
            assert units.to_unit(x, source, target) == x + offset == pint_value
    assert units.parse_quantity("-40 °C", "K", allow_negative=True) == -40.0 + 273.15


def test_plain_text_reads_as_normalised_text() -> None:
    """The shortcut for plain ASCII ("70 bar") gives what the full reading gives: the table's
    keys are left unchanged by normalisation, and the number is the same float."""
    for source, target in units_table.PARSE:
        if not source:
            continue
        for x in _NUMBERS:
            text = f"{x!r} {source}"
            assert units.normalise_quantity_text(text) == text
            number, rest = units._split(text, text, None, None, target)
            assert (number, rest) == (x, source)
            assert units.parse_quantity(text, target, allow_negative=True) == \
                x * units_table.PARSE[source, target]


def workload(tmp: Path) -> set[tuple[str, str, str]]:
    """Run what a user of the bundled data runs; the conversions the table lacked."""
    from typer.testing import CliRunner

    import hydsize.components
    from hydsize.catalog import load_catalog
    from hydsize.catalog.schema import FIELDS
    from hydsize.cli import app

    units.table_misses.clear()
    for unit, spellings in SPELLINGS.items():
        for s in spellings:
            units.parse_quantity(f"2 {s}".strip(), unit, absolute=False)
    for info in pkgutil.iter_modules(hydsize.components.__path__):
        mod = importlib.import_module(f"hydsize.components.{info.name}")
        for cls in vars(mod).values():
            if dataclasses.is_dataclass(cls) and isinstance(cls, type):
                for f in dataclasses.fields(cls):
                    if "unit" in f.metadata and "display" in f.metadata:
                        units.to_unit(1.0, f.metadata["unit"], f.metadata["display"])
    for specs in FIELDS.values():
        for spec in specs.values():
            if spec.kind == "quantity":
                units.to_unit(1.0, spec.unit, spec.display)
    catalog = load_catalog(())
    runner = CliRunner()
    design = tmp / "design.toml"

    def cli(*args: str) -> None:
        r = runner.invoke(app, list(args))
        assert r.exit_code in (0, 1), (args, r.output)

    cli("size", "--example", "thesis", "-o", str(design))
    cli("check", str(design))
    cli("check", "--example", "thesis-as-built")
    cli("simulate", str(design), "--duration", "0.2 s")
    cli("simulate", "--example", "thesis-as-built", "--duration", "0.2 s", "--out",
        str(tmp / "run"))
    cli("simulate", "--example", "thesis-as-built", "--scenario", "pump-failure",
        "--duration", "1.5 s", "--load", "5 kN")
    cli("simulate", "--example", "thesis-as-built", "--duration", "1.5 s",
        "--event", "pump-stop at 0.1 s")
    cli("analyze", "--example", "thesis-as-built")
    cli("report", "--example", "thesis-as-built", "-o", str(tmp / "sheet.html"))
    cli("catalog", "list")
    for part in catalog:
        cli("catalog", "show", part.id)
    return set(units.table_misses)


def _needed(misses: set[tuple[str, str, str]]) -> set[tuple[str, str, str]]:
    """The misses the table can hold (not offset units, which pint keeps)."""
    return {m for m in misses if units.table_entry(*m) is not None}


@pytest.mark.slow
def test_bundled_data_needs_no_unit_outside_the_table(tmp_path: Path) -> None:
    missing = _needed(workload(tmp_path))
    assert not missing, (f"units missing from hydsize.units_table: {sorted(missing)}; "
                         "regenerate it: python tests/test_units_table.py")


def write_table(path: Path, keys: set[tuple[str, str, str]]) -> None:
    import pint

    lines = [
        '"""pint\'s conversion factors for the units hydsize\'s own files and reports use.',
        "",
        "Generated by ``python tests/test_units_table.py`` (with pint "
        f"{pint.__version__}); tests/test_units_table.py",
        "checks each factor against pint.  :mod:`hydsize.units` converts ``number × factor``",
        "(what pint computes) and asks pint only for what is not here.",
        '"""',
        "",
        "#: (unit text as parse_quantity reads it after normalisation, SI unit) → factor",
        "PARSE: dict[tuple[str, str], float] = {",
    ]
    for kind in ("parse", "display"):
        if kind == "display":
            lines += ["}", "", "#: (SI unit, display unit) → factor",
                      "DISPLAY: dict[tuple[str, str], float] = {"]
        for _k, source, target in sorted(k for k in keys if k[0] == kind):
            factor = units.table_entry(kind, source, target)
            if factor is not None:
                lines.append(f"    ({source!r}, {target!r}): {factor!r},")
    lines.append("}")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    import tempfile

    current = {("parse", s, t) for s, t in units_table.PARSE}
    current |= {("display", s, t) for s, t in units_table.DISPLAY}
    with tempfile.TemporaryDirectory() as tmp:
        misses = workload(Path(tmp))
    write_table(Path(units_table.__file__), current | misses)
    print(f"{len(current | misses)} entries ({len(misses)} new) in {units_table.__file__}",
          file=sys.stderr)
