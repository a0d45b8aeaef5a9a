"""The command line and the Python API call the same workflows (issue 22 items 1, 2, 7).

For each command, one good input gives the same result through ``hydsize COMMAND`` and
through the API, and one bad input is refused by both with the same message: the API's
names the library key (``duration``), the CLI's shows its option there (``--duration``;
:func:`hydsize.errors.renamed_message` with the command's table).  The bad inputs include
the checks that lived in only one of the two before (the scenario reference inside the
stroke was the CLI's alone; rtol's range too).
"""

from __future__ import annotations

import json
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import pytest
import tomli_w
from typer.testing import CliRunner

import hydsize
from hydsize.cli import analyze as analyze_cmd
from hydsize.cli import app
from hydsize.cli import catalog as catalog_cmd
from hydsize.cli import export as export_cmd
from hydsize.cli import report as report_cmd
from hydsize.cli import simulate as simulate_cmd
from hydsize.cli import size as size_cmd
from hydsize.cli import sweep as sweep_cmd
from hydsize.errors import HydsizeError, renamed_message

runner = CliRunner()
BETA = "simulation.fluid.bulk_modulus"


def cli(*args: str) -> Any:
    return runner.invoke(app, list(args))


def refused_alike(args: list[str], api: Callable[[], object],
                  options: Mapping[str, str] | None = None, *, key: str | None = None) -> str:
    """The CLI exits 2 with the API's message, its library keys shown as the options."""
    with pytest.raises(HydsizeError) as exc:
        api()
    r = cli(*args)
    assert r.exit_code == 2, r.stdout + r.stderr
    assert r.stderr == f"error: {renamed_message(exc.value, options or {})}\n"
    if key is not None:  # the library names its key, the CLI the option
        assert str(exc.value).startswith(f"{key}: ") or f" › {key}: " in str(exc.value)
        assert (options or {})[key] in r.stderr
    return str(exc.value)


@pytest.fixture(scope="module")
def as_built() -> hydsize.Design:
    return hydsize.size(hydsize.example("thesis-as-built"))


@pytest.fixture(scope="module")
def as_built_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("parity") / "as-built.toml"
    assert cli("size", "--example", "thesis-as-built", "-o", str(f)).exit_code == 1
    return f


# ----------------------------------------------------------------------------- example

def test_example(tmp_path: Path) -> None:
    r = cli("example", "thesis")
    assert r.exit_code == 0
    assert tomllib.loads(r.stdout) == hydsize.example("thesis").tables
    refused_alike(["example", "thesiss"], lambda: hydsize.example("thesiss"))


# ----------------------------------------------------------------------------- size

def test_size(tmp_path: Path) -> None:
    # by default the reservoir no catalogue part fills is designed to specification (exit 0);
    # catalogue parts only, the bundled reservoir fails its rating (README): exit 1
    for args, custom, code in (((), True, 0), (("--no-custom",), False, 1)):
        r = cli("size", "--example", "thesis", "--json", *args)
        assert r.exit_code == code
        doc = json.loads(r.stdout)
        design = hydsize.size(hydsize.example("thesis"), custom=custom)
        assert json.loads(json.dumps(design.to_json(), default=str)) == {
            k: v for k, v in doc.items() if k not in ("unknown", "strict")}
        assert design.passed is doc["passed"] is (code == 0)
    bad = tmp_path / "req.toml"
    tables = hydsize.example("thesis").tables
    tables["motion"]["settling_time"] = "0 s"
    bad.write_text(tomli_w.dumps(tables), encoding="utf-8")
    refused_alike(["size", str(bad)], lambda: hydsize.size(bad))


def test_size_verify_options() -> None:
    """size --verify refuses an unknown objective before any simulation, as verify() does."""
    req = hydsize.example("thesis")
    refused_alike(["size", "--example", "thesis", "--verify", "--objective", "cheapest"],
                  lambda: hydsize.verify(req, objective="cheapest"), size_cmd.OPTIONS,
                  key="objective")
    refused_alike(["size", "--example", "thesis", "--verify", "--settling-margin", "95 %"],
                  lambda: hydsize.verify(req, settling_margin="95 %"), size_cmd.OPTIONS,
                  key="settling_margin")


# ----------------------------------------------------------------------------- check

def test_check(as_built: hydsize.Design, as_built_file: Path, tmp_path: Path) -> None:
    r = cli("check", str(as_built_file), "--json")
    assert r.exit_code == 1  # the 10 gpm valve's K_v band, the reservoir's rating (README)
    doc = json.loads(r.stdout)
    report = hydsize.check(hydsize.load_design(as_built_file))
    assert json.loads(json.dumps(report.to_json(), default=str)) == {
        k: v for k, v in doc.items() if k not in ("unknown", "strict")}
    edited = tomllib.loads(as_built_file.read_text(encoding="utf-8"))
    edited["sizing"]["omega_n"] = "7.0 rad/s"  # not what the requirements give
    bad = tmp_path / "edited.toml"
    bad.write_text(tomli_w.dumps(edited), encoding="utf-8")
    refused_alike(["check", str(bad)], lambda: hydsize.check(bad))


# ----------------------------------------------------------------------------- simulate

def test_simulate(as_built: hydsize.Design, tmp_path: Path) -> None:
    r = cli("simulate", "--example", "thesis-as-built", "--duration", "2 s", "--json")
    assert r.exit_code in (0, 1), r.stderr
    doc = json.loads(r.stdout)
    run = as_built.simulate("step", duration="2 s")
    mine = json.loads(json.dumps(run.to_json(), default=str))
    assert mine["checks"] == doc["checks"] and mine["passed"] == doc["passed"]
    assert mine["metrics"] == doc["metrics"]
    opts = simulate_cmd.OPTIONS
    refused_alike(["simulate", "--example", "thesis-as-built", "--duration", "2 h"],
                  lambda: as_built.simulate(duration="2 h"), opts, key="duration")
    refused_alike(["simulate", "--example", "thesis-as-built", "--rtol", "0.5"],
                  lambda: as_built.simulate(rtol=0.5), opts, key="rtol")
    far = tmp_path / "far.csv"  # 300 mm from mid-stroke: the CGT3's 500 mm stroke is ±250 mm
    far.write_text("time [s],position [mm]\n0,0\n1,300\n2,300\n", encoding="utf-8")
    text = refused_alike(["simulate", "--example", "thesis-as-built", "--scenario", str(far)],
                         lambda: as_built.simulate(far), opts, key="scenario")
    assert "leaves the cylinder's stroke" in text


def _with_assumptions(design_file: Path, tmp_path: Path, ranges: dict[str, Any]) -> Path:
    """``design_file`` with its ``[assumptions]`` replaced by ``ranges``."""
    doc = tomllib.loads(design_file.read_text(encoding="utf-8"))
    doc["assumptions"] = ranges
    out = tmp_path / "assumed.toml"
    out.write_text(tomli_w.dumps(doc), encoding="utf-8")
    return out


def test_simulate_assumptions(as_built_file: Path, tmp_path: Path) -> None:
    """--assumptions and simulate(assumptions=True) run the same ledger; a stored range the
    run's own value leaves (here the altitude simulated) is refused alike, before anything
    runs."""
    doc = tomllib.loads(as_built_file.read_text(encoding="utf-8"))
    force = doc["simulation"]["load"]["external_force"]
    one = _with_assumptions(as_built_file, tmp_path, {"load": {"external_force": {
        "low": force, "high": f"{float(str(force).split()[0]) * 1.05:g} N",
        "reason": "a test range"}}})
    r = cli("simulate", str(one), "--duration", "2 s", "--assumptions", "--json")
    assert r.exit_code in (0, 1), r.stderr
    cli_doc = json.loads(r.stdout)
    run = hydsize.load_design(one).simulate(duration="2 s", assumptions=True)
    assert run.assumptions is not None
    mine = json.loads(json.dumps(run.to_json(), default=str))
    assert mine["assumptions"] == cli_doc["assumptions"]
    assert [a["parameter"] for a in cli_doc["assumptions"]["assumptions"]] == [
        "simulation.load.external_force"]
    high = _with_assumptions(as_built_file, tmp_path, {"load": {"altitude": {
        "low": "0 m", "high": "1000 m", "reason": "a test range"}}})
    text = refused_alike(
        ["simulate", str(high), "--altitude", "5000 m", "--assumptions"],
        lambda: hydsize.load_design(high).simulate(altitude="5000 m", assumptions=True))
    assert "assumptions.load.altitude" in text and "excludes the nominal" in text


def test_simulate_envelope_refused_alike(as_built: hydsize.Design) -> None:
    """The as-built requirements give no envelope (no [environment] ranges)."""
    refused_alike(["simulate", "--example", "thesis-as-built", "--envelope"],
                  as_built.envelope, simulate_cmd.OPTIONS, key="envelope")


# ----------------------------------------------------------------------------- analyze

def test_analyze(as_built: hydsize.Design) -> None:
    r = cli("analyze", "--example", "thesis-as-built", "--json")
    assert r.exit_code in (0, 1), r.stderr
    doc = json.loads(r.stdout)
    mine = json.loads(json.dumps(as_built.analyze().to_json(), default=str))
    assert mine["checks"] == doc["checks"] and mine["passed"] == doc["passed"]
    refused_alike(["analyze", "--example", "thesis-as-built", "--position", "300 mm"],
                  lambda: as_built.analyze(position="300 mm"), analyze_cmd.OPTIONS,
                  key="position")


# ----------------------------------------------------------------------------- sweep

def test_sweep(as_built: hydsize.Design, tmp_path: Path) -> None:
    vary = f"{BETA}=1.0 GPa,1.4 GPa"
    r = cli("sweep", "--example", "thesis-as-built", "--vary", vary, "--jobs", "1",
            "--no-plots", "--out", str(tmp_path / "a"), "--json")
    assert r.exit_code == 1, r.stderr  # the as-built design fails the reservoir rating
    doc = json.loads(r.stdout)
    res = as_built.sweep(vary=[vary], out=tmp_path / "b", jobs=1, plots=False)
    mine = json.loads(json.dumps(res.to_json(), default=str))
    assert not res.passed
    for key in ("runs", "passed", "pass_rate", "status", "checks", "spec"):
        assert mine[key] == doc[key], key
    assert {k: v["max"] for k, v in mine["metrics"].items()} == {
        k: v["max"] for k, v in doc["metrics"].items()}
    refused_alike(["sweep", "--example", "thesis-as-built", "--vary", "bogus"],
                  lambda: as_built.sweep(vary=["bogus"]), sweep_cmd.OPTIONS, key="vary")
    assert not (Path.cwd() / "sweep").exists()


# ----------------------------------------------------------------------------- report

def test_report(as_built: hydsize.Design, as_built_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "cli.html"
    r = cli("report", str(as_built_file), "-o", str(out))
    assert r.exit_code == 1, r.stderr  # the as-built design fails (README)
    res = hydsize.load_design(as_built_file).report(tmp_path / "api.html")
    assert not res.passed and res.written == [tmp_path / "api.html"]
    assert f"unknown (not failures): {', '.join(res.unknown)}" in " ".join(r.stderr.split())
    titles = [s.title for s in res.sheet.sections]
    html = out.read_text(encoding="utf-8")
    assert all(t in html for t in titles)
    refused_alike(["report", str(as_built_file), "-o", str(tmp_path / "r.pdf"), "--format",
                   "pdf"], lambda: as_built.report(tmp_path / "r.pdf", format="pdf"),  # type: ignore[arg-type]
                  report_cmd.OPTIONS, key="format")
    assert not (tmp_path / "r.pdf").exists()


# ----------------------------------------------------------------------------- export

def test_export(as_built: hydsize.Design, tmp_path: Path) -> None:
    out = tmp_path / "cli.hmf"
    r = cli("export", "--example", "thesis-as-built", "--hopsan", str(out), "--json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    exported = as_built.export_hopsan(tmp_path / "api.hmf")
    mine = json.loads(json.dumps(exported.to_json(), default=str))
    for key in ("components", "mapping", "differences", "start_state", "simulation"):
        assert mine[key] == doc[key], key
    assert (tmp_path / "api.hmf").read_text(encoding="utf-8") == exported.xml
    bad = tmp_path / "bad.hmf"
    text = refused_alike(["export", "--example", "thesis-as-built", "--hopsan", str(bad),
                          "--scenario", "pump-failure"],
                         lambda: as_built.export_hopsan(bad, "pump-failure"),
                         export_cmd.OPTIONS, key="scenario")
    assert "not a scenario the Hopsan export writes" in text
    assert not bad.exists()


# ----------------------------------------------------------------------------- catalog

def test_catalog(as_built: hydsize.Design) -> None:
    r = cli("catalog", "show", "moog-760c262a", "--json")
    assert r.exit_code == 0
    part = hydsize.load_catalog().get("moog-760c262a")
    assert json.loads(r.stdout)["id"] == part.id
    assert json.loads(r.stdout)["role"] == part.role
    refused_alike(["catalog", "show", "moog-760"],
                  lambda: hydsize.load_catalog().get("moog-760"))
    refused_alike(["catalog", "list", "valve"], lambda: as_built.criteria("valve"),
                  catalog_cmd.OPTIONS, key="role")
