"""One verdict everywhere; scenarios judge every verdict; the assumption ledger on the
command line; its bad input (issue 19 items 5–7).

Evidence: in every command, with and without ``--strict``, the JSON ``"passed"`` and the
verdict shown agree with the exit status; the pump-failure scenario fails on
thesis-as-built (it judges cavitation and the ratings too) and says why its hold time is
unknown; a scenario excluding an unknown verdict is refused with the closest name; the
ledger's flip fails only under ``--strict``; bad ranges and values exit 2 naming the key.
"""

from __future__ import annotations

import json
import re
import tomllib
from pathlib import Path
from typing import Any

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.examples import example_text

ROOT = Path(__file__).resolve().parents[1]
ILLUSTRATIVE = str(ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml")
runner = CliRunner()


def run(*args: str) -> Any:
    return runner.invoke(app, list(args))


@pytest.fixture(scope="module")
def design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The thesis with a retuned gain (400 V/m) and the illustrative 5 bar reservoir: every
    simulated verdict passes, some are unknown (no pump inlet minimum), so --strict decides."""
    tmp = tmp_path_factory.mktemp("verdicts")
    raw = tomllib.loads(example_text("thesis"))
    raw.setdefault("controller", {})["proportional_gain"] = "400 V/m"
    req = tmp / "req.toml"
    req.write_text(tomli_w.dumps(raw), encoding="utf-8")
    out = tmp / "design.toml"
    r = run("size", str(req), "--catalog", ILLUSTRATIVE, "-o", str(out))
    assert r.exit_code == 0, r.stdout
    return out


def _shown(text: str) -> bool | None:
    """The verdict a command's text output shows: PASS(ED) or FAIL(ED) on its verdict line."""
    lines = [ln for ln in text.splitlines()
             if re.match(r"^(selection|check|verdict): ", ln.strip())]
    if not lines:
        return None
    last = lines[-1]
    return "PASS" in last.split(":", 1)[1].split("(")[0]


COMMANDS = {
    "size": lambda d: ["size", "--example", "thesis", "--catalog", ILLUSTRATIVE],
    "check": lambda d: ["check", str(d)],
    "simulate": lambda d: ["simulate", str(d)],
    "analyze": lambda d: ["analyze", str(d)],
}


@pytest.mark.parametrize("strict", [False, True])
@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_shown_verdict_json_passed_and_exit_status_agree(design, command, strict):
    args = COMMANDS[command](design) + (["--strict"] if strict else [])
    js = run(*args, "--json")
    assert js.exit_code in (0, 1), js.stdout
    assert json.loads(js.stdout)["passed"] is (js.exit_code == 0), (args, js.stdout[-500:])
    text = run(*args)
    assert text.exit_code == js.exit_code
    assert _shown(text.stdout) is (text.exit_code == 0), (args, text.stdout[-800:])


def test_strict_turns_unknowns_into_failures_where_there_are_unknowns(design):
    """`size --example thesis --catalog X --strict` used to print "selection: PASS" and
    `"passed": true` while exiting 1."""
    plain = run("size", "--example", "thesis", "--catalog", ILLUSTRATIVE, "--json")
    strict = run("size", "--example", "thesis", "--catalog", ILLUSTRATIVE, "--json", "--strict")
    assert plain.exit_code == 0 and json.loads(plain.stdout)["unknown"]
    assert strict.exit_code == 1 and json.loads(strict.stdout)["passed"] is False
    text = run("size", "--example", "thesis", "--catalog", ILLUSTRATIVE, "--strict").stdout
    assert "selection: FAIL" in text and "a failure under --strict" in text
    sim = run("simulate", str(design), "--strict")
    assert sim.exit_code == 1 and "verdict: FAILED (unknown checks fail under --strict" in sim.stdout


def test_report_prints_the_verdict_it_exits_by(design, tmp_path):
    for strict in (False, True):
        out = tmp_path / f"r{strict}.md"
        r = run("report", str(design), "-o", str(out), "--format", "md",
                *(["--strict"] if strict else []))
        assert r.exit_code in (0, 1), r.stderr
        line = [ln for ln in r.stderr.splitlines() if ln.startswith("verdict: ")][-1]
        assert ("PASS" in line) is (r.exit_code == 0)
        assert "What the verdicts rest on" in out.read_text(encoding="utf-8")


def test_pump_failure_judges_every_verdict_and_fails_on_thesis_as_built():
    """The scenario used to judge only the hold time (unknown) and the volume balance, and
    passed while its own table showed no_cavitation and the reservoir rating FAIL."""
    r = run("simulate", "--example", "thesis-as-built", "-s", "pump-failure", "--json")
    assert r.exit_code == 1
    doc = json.loads(r.stdout)
    assert doc["passed"] is False
    checks = {c["name"]: c for c in doc["checks"]}
    assert checks["reservoir_pressure_rating"]["passed"] is False
    assert checks["no_cavitation"]["passed"] is False  # the load drives the piston back
    # the hold time is not silently unknown: the rule says why
    hold = checks["hold_time_after_pump_loss"]
    assert hold["passed"] is None and "state no [accumulator] hold_time" in hold["description"]
    assert doc["metrics"]["hold_time_after_pump_loss"]["value"] > 1.0
    # the only exclusion is named, with its reason, in the JSON and the table
    assert doc["scenario"]["excluded"] == [
        {"check": "settling_time",
         "reason": "the reference holds x_st from t = 0: there is no step to settle"}]
    assert "settling_time" not in doc["unknown"]
    text = run("simulate", "--example", "thesis-as-built", "-s", "pump-failure").stdout
    flat = " ".join(text.split())
    assert "NOT JUDGED" in flat and "excluded (" in flat  # the table's cells wrap
    assert "verdict: FAILED" in flat and "scenario pump-failure excludes settling_time" in flat


def _scenario(tmp: Path, text: str) -> Path:
    f = tmp / "sc.toml"
    f.write_text(text, encoding="utf-8")
    return f


def test_scenario_exclusions_are_checked(tmp_path):
    bad = _scenario(tmp_path, 'reference = "step"\n[exclude]\nhold_eror = "why"\n')
    r = run("simulate", "--example", "thesis-as-built", "-s", str(bad))
    assert r.exit_code == 2
    assert "exclude.hold_eror" in r.stderr and "unknown verdict" in r.stderr
    assert "Did you mean 'hold_error'?" in r.stderr
    no_reason = _scenario(tmp_path, 'reference = "step"\n[exclude]\nhold_error = " "\n')
    r = run("simulate", "--example", "thesis-as-built", "-s", str(no_reason))
    assert r.exit_code == 2 and "needs its reason" in r.stderr
    old = _scenario(tmp_path, 'reference = "step"\nverdicts = ["settling_time"]\n')
    r = run("simulate", "--example", "thesis-as-built", "-s", str(old))
    assert r.exit_code == 2 and "judges every verdict" in r.stderr
    ok = _scenario(tmp_path, 'reference = "step"\nduration = "3 s"\n'
                             '[exclude]\nreservoir_pressure_rating = "rated elsewhere"\n')
    r = run("simulate", "--example", "thesis-as-built", "-s", str(ok), "--json")
    doc = json.loads(r.stdout)
    assert doc["passed"] is True and r.exit_code == 0  # the failing rating is not judged
    rating = next(c for c in doc["checks"] if c["name"] == "reservoir_pressure_rating")
    assert rating["passed"] is False  # computed and shown all the same


def _with(design: Path, tmp: Path, edit: Any) -> Path:
    doc = tomllib.loads(design.read_text(encoding="utf-8"))
    edit(doc)
    f = tmp / "edited.toml"
    f.write_text(tomli_w.dumps(doc), encoding="utf-8")
    return f


def test_assumptions_flip_fails_only_under_strict(design, tmp_path):
    """A stored range of the load up to 11 kN flips the settling verdict: simulate exits by
    the nominal verdicts (0), and under --strict the flip fails (1) — and the unknown pump
    inlet too; the JSON names the parameter, its range and the flip point.  (11 kN stays
    below the cylinder's stall force (p_S − p_T)·A ≈ 72.6 bar × 15.8 cm² ≈ 11.5 kN of this
    design, above which no pressurised equilibrium exists to start from.)"""
    def one_range(doc: dict) -> None:
        doc["assumptions"] = {"load": {"external_force": {
            "low": "6880 N", "high": "11 kN", "reason": "gusts, a test range"}}}

    f = _with(design, tmp_path, one_range)
    r = run("simulate", str(f), "--assumptions", "--json")
    assert r.exit_code == 0, r.stdout[-2000:]
    doc = json.loads(r.stdout)
    led = doc["assumptions"]
    assert led["robust"] is False and doc["passed"] is True
    flip = next(x for x in led["flips"] if x["verdict"] == "settling_time")
    assert flip["parameter"] == "simulation.load.external_force"
    assert flip["range"] == [6880.0, 11000.0] and 6880.0 < flip["flips_at"] < 11000.0
    r = run("simulate", str(f), "--assumptions", "--strict", "--json")
    assert r.exit_code == 1 and json.loads(r.stdout)["passed"] is False
    text = run("simulate", str(f), "--assumptions").stdout
    assert "What the verdicts rest on" in text and "simulation.load.external_force" in text


def test_assumptions_without_any_stored_range_say_so(design, tmp_path):
    f = _with(design, tmp_path, lambda doc: doc.pop("assumptions"))
    r = run("simulate", str(f), "--assumptions")
    assert r.exit_code == 0
    assert "the design has no assumed parameter" in r.stdout


def test_a_design_stores_its_assumptions(design):
    doc = tomllib.loads(design.read_text(encoding="utf-8"))
    seals = doc["assumptions"]["reservoir_seals"]
    assert seals["friction_coefficient"]["low"] == 0.05
    assert seals["contact_width"]["high"] == "3 mm" and seals["contact_width"]["reason"]
    assert doc["assumptions"]["reservoir"]["piston_mass"]["reason"]  # the geometric estimate


@pytest.mark.parametrize("edit, key", [
    (lambda d: d["assumptions"]["reservoir_seals"]["friction_coefficient"].update(
        low=0.2), "assumptions.reservoir_seals.friction_coefficient"),
    (lambda d: d["assumptions"]["reservoir_seals"]["friction_coefficient"].update(
        low=-0.1), "assumptions.reservoir_seals.friction_coefficient"),
    (lambda d: d["assumptions"]["reservoir_seals"]["contact_width"].update(
        low="4 mm"), "assumptions.reservoir_seals.contact_width"),
    (lambda d: d["assumptions"]["reservoir_seals"]["contact_width"].pop("reason"),
     "assumptions.reservoir_seals.contact_width"),
    (lambda d: d["assumptions"].setdefault("reservoir", {}).update(
        strokes={"low": "1 m", "high": "2 m", "reason": "x"}), "assumptions.reservoir.strokes"),
    (lambda d: d["simulation"].setdefault("reservoir_seals", {}).update(
        friction_coefficient=-0.1), "simulation.reservoir_seals.friction_coefficient"),
    (lambda d: d["simulation"]["accumulator"].update(charging_temperature="-300 degC"),
     "simulation.accumulator.charging_temperature"),
])
def test_bad_assumption_input_exits_2_naming_the_key(design, tmp_path, edit, key):
    f = _with(design, tmp_path, edit)
    r = run("simulate", str(f), "--assumptions")
    assert r.exit_code == 2, r.stdout[-1000:]
    assert key in r.stderr and "Traceback" not in r.stderr


def test_requirements_charging_temperature_below_absolute_zero_exits_2(tmp_path):
    raw = tomllib.loads(example_text("thesis"))
    raw["accumulator"]["charging_temperature"] = "-300 degC"
    f = tmp_path / "req.toml"
    f.write_text(tomli_w.dumps(raw), encoding="utf-8")
    r = run("size", str(f))
    assert r.exit_code == 2 and "accumulator.charging_temperature" in r.stderr
