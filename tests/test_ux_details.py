"""The small items of issue 20: the sizing table without a hold time, engineering unit
spellings, JUnit text, help placeholders, completion, the report's title and unknown names,
design files without float noise (and their round trip), the first-compile message, and
an example whose envelope runs out of the box."""

from __future__ import annotations

import json
import re
import tomllib
import warnings
from pathlib import Path

import pytest
from rich.console import Console
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.checks import Check
from hydsize.cli import COMMANDS, app
from hydsize.cli.base import _complete_example
from hydsize.cli.catalog import _complete_part_id
from hydsize.examples import example_text
from hydsize.report.junit import junit_xml
from hydsize.report.sizing import sizing_table
from hydsize.units import engineering_unit
from hydsize.workflows.inputs import catalog_of, example_requirements, read_requirements
from hydsize.workflows.size import size

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args), env={"COLUMNS": "200"})


def _table_rows(table) -> dict[str, list[str]]:  # type: ignore[no-untyped-def]
    cols = [[str(c) for c in col.cells] for col in table.columns]
    return {row[0]: row for row in zip(*cols, strict=True)}


def test_no_hold_time_is_said_not_shown_as_zero(tmp_path: Path) -> None:
    rows = _table_rows(sizing_table(size(example_requirements("thesis"),
                                         catalog_of(None)).selection.sizing))
    for sym in ("V_0,b", "p_hold"):
        assert rows[sym][2] == "—" and rows[sym][4] == "no hold_time set"
    assert rows["V_0"][4] == "motion only (no hold_time set)"
    f = tmp_path / "req.toml"
    f.write_text(example_text("thesis").replace('working_pressure = "75 bar"',
                                                'working_pressure = "75 bar"\nhold_time = "2 s"'))
    # with a hold time, but the chosen valve (Moog G772) gives no leakage: unknown, said so
    res = size(read_requirements(f), catalog_of(None))
    rows = _table_rows(sizing_table(res.selection.sizing,
                                    hold_time=res.requirements.values.accumulator_hold_time))
    assert rows["p_hold"][4] == "unknown: the servo valve gives no leakage data"
    # the thesis's valve (Moog 760C262A) gives its leakage: the hold is sized
    res = size(read_requirements(f).with_values(selection={"servo_valve": "moog-760c262a"}),
               catalog_of(None))
    rows = _table_rows(sizing_table(res.selection.sizing,
                                    hold_time=res.requirements.values.accumulator_hold_time))
    assert rows["p_hold"][2] != "—" and float(rows["p_hold"][2]) > 0


@pytest.mark.parametrize(("pint", "shown"), [
    ("m**3/s/Pa**0.5", "m³/(s·√Pa)"), ("m**3/(s*Pa**0.5)", "m³/(s·√Pa)"), ("cm**2", "cm²"),
    ("N*m", "N·m"), ("Pa*s**2/m**6", "Pa·s²/m⁶"), ("m**3/s", "m³/s"), ("kg/m**3", "kg/m³"),
    ("1", ""), ("bar", "bar"), ("degree", "°")])
def test_units_in_engineering_spelling(pint: str, shown: str) -> None:
    assert engineering_unit(pint) == shown


def test_catalog_show_prints_no_pint_spelling_outside_as_written(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import hydsize.report.tables as tables

    seen = []
    real = tables.fit
    monkeypatch.setattr(tables, "fit", lambda t, c: seen.append(t) or real(t, c))
    r = run("catalog", "show", "moog-760c262a")
    assert r.exit_code == 0
    main = seen[0]
    si = next(col for col in main.columns if col.header == "SI")
    assert all("**" not in str(cell) for cell in si.cells)
    assert any("m³/(s·√Pa)" in str(cell) for cell in si.cells)


def test_junit_text_has_no_unit_one() -> None:
    xml = junit_xml([("simulation", [Check("reservoir_no_stop", 0.0, 0.0, "1", False, "rule")]),
                     ("cylinder", [Check("cylinder_area", 1.5834e-3, 1.4981e-3, "m**2", True,
                                         "A ≥ A_e")])])
    assert " 1," not in xml and "limit 0 1" not in xml
    assert "15.83 cm² ≥ 14.98 cm²: A ≥ A_e (SI: value 0.0015834 m**2" in xml


def test_help_has_no_python_type_placeholders() -> None:
    commands = [c for c in COMMANDS if c != "catalog"] + ["catalog list", "catalog show"]
    for cmd in commands:
        r = run(*cmd.split(), "--help")
        assert r.exit_code == 0
        assert "<list[" not in r.stdout, cmd


def test_completion_offers_examples_and_part_ids() -> None:
    assert _complete_example("thesis") == [n for n in ("thesis", "thesis-as-built",
                                                       "thesis-envelope")]
    assert "moog-760c262a" in _complete_part_id("moog-760")
    assert all(p.startswith("parker") for p in _complete_part_id("parker"))


def test_report_title_and_unknowns_are_named_as_check_names_them(tmp_path: Path) -> None:
    out = tmp_path / "sheet.md"
    r = run("report", "--example", "thesis-as-built", "-o", str(out), "--format", "md")
    assert r.exit_code == 1
    assert out.read_text().splitlines()[0] == (
        "# hydsize calculation sheet — bundled example thesis-as-built")
    flat = " ".join(r.stderr.split())
    check = json.loads(run("check", "--example", "thesis-as-built", "--json").stdout)
    assert check["unknown"] and "selection." not in flat
    for name in check["unknown"]:
        assert name in flat


def _user_reservoir(tmp_path: Path) -> Path:
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "3.5 bar"'))
    return user


def test_design_file_without_float_noise_round_trips(tmp_path: Path) -> None:
    user = _user_reservoir(tmp_path)
    design = tmp_path / "design.toml"
    sized = run("size", "--example", "thesis", "--catalog", str(user), "-o", str(design),
                "--json")
    assert sized.exit_code == 0, sized.stderr
    doc = tomllib.loads(design.read_text())
    for sec in ("sizing", "settings"):
        for key, text in doc[sec].items():
            mantissa = re.sub(r"e[+-]?\d+$", "", str(text).split()[0]).lstrip("-")
            digits = mantissa.replace(".", "").lstrip("0")
            assert len(digits) <= 7, f"{sec}.{key} = {text!r}"
    # engineering values as given keep their digits (thesis: x_st ω_n = 0.05 × 6 … m/s)
    assert doc["sizing"]["v_max"] == "0.111 m/s"
    # size → write → read → check: the same verdict, criterion by criterion
    checked = run("check", str(design), "--catalog", str(user), "--json")
    assert checked.exit_code == 0, checked.stderr
    a, b = json.loads(sized.stdout), json.loads(checked.stdout)
    for role, rs in a["selection"].items():
        got = {c["name"]: c for c in b["selection"][role]["checks"]}
        for c in rs["checks"]:
            assert got[c["name"]]["passed"] == c["passed"], (role, c["name"])
            if isinstance(c["value"], float):
                assert got[c["name"]]["value"] == pytest.approx(c["value"], rel=1e-6)


def test_the_first_compile_says_once_and_an_honest_range(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from hydsize.errors import CompileNotice
    from hydsize.simulation import runtime

    monkeypatch.setattr(runtime._State, "announced", False)
    monkeypatch.setattr(runtime._State, "compiled_here", False)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        runtime._announce_compiling()
    (w,) = [w for w in caught if issubclass(w.category, CompileNotice)]
    text = str(w.message)
    assert "once" in text and runtime.COMPILE_TIME_RANGE in text
    lo, hi = (int(x) for x in re.findall(r"\d+", runtime.COMPILE_TIME_RANGE))
    assert lo <= 10 and hi >= 32  # the loaded 2-core machine took 31.6 s


def test_an_example_runs_the_envelope_out_of_the_box() -> None:
    r = run("simulate", "--example", "thesis-envelope", "--envelope", "--json")
    assert r.exit_code in (0, 1), r.stderr
    doc = json.loads(r.stdout)
    corners = {(c["altitude"], round(c["fluid_temperature"], 2)) for c in doc["corners"]}
    # the example's ranges: 0 … 10 000 m, −40 … 100 °C
    assert corners == {(0.0, 233.15), (0.0, 373.15), (10000.0, 233.15), (10000.0, 373.15)}
    assert all(c["status"] == "ok" for c in doc["corners"])
    con = Console(width=80)
    assert con.width == 80
