"""`hydsize size --verify` and `hydsize check --verify` end to end (issue 10's evidence).

Simulations run in process (``--jobs 1``) to keep the suite fast on a shared machine.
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
#: The thesis's own relief valve (its poppet and spring from the thesis, not estimated): the
#: pinned designs below keep the circuit these regression figures were taken on.
THESIS_RELIEF = "rexroth-dbd-6k1x-315"
THESIS_ACCUMULATOR = "hydac-sm50p-0.38"
runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def requirements(tmp: Path, name: str = "req.toml", **tables: dict[str, Any]) -> Path:
    raw = tomllib.loads(example_text("thesis"))
    for sec, table in tables.items():
        raw.setdefault(sec, {}).update(table)
    f = tmp / name
    f.write_text(tomli_w.dumps(raw))
    return f


@pytest.fixture(scope="module")
def loop(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict[str, Any], Path]:
    """The README's loop: thesis requirements + the illustrative user catalogue."""
    out = tmp_path_factory.mktemp("loop") / "best.toml"
    r = run("size", "--example", "thesis", "--verify", "--catalog", ILLUSTRATIVE,
            "-o", str(out), "--json", "--jobs", "1")
    assert r.exit_code == 0, r.stderr + r.stdout
    return json.loads(r.stdout), out


def test_bundled_catalogues_cannot_verify_the_thesis() -> None:
    """The only bundled reservoir (Parker 3810041, 2.75 bar) is below the 2.771 bar static
    pressure of the thesis (70 bar × 0.03958, (3.38)): exit 1, saying exactly that."""
    r = run("size", "--example", "thesis", "--verify", "--jobs", "1")
    assert r.exit_code == 1, r.stderr
    text = " ".join(r.stdout.split())
    assert "no reservoir in the catalogues passes" in text
    assert "2.771 bar above the rating 2.75 bar" in text
    assert "target reservoir pressure p_T = 2.8 bar is itself above the highest rating" in text
    assert "no design verifies" in text and "parker-3810041" in text
    rj = run("size", "--example", "thesis", "--verify", "--jobs", "1", "--json")
    v = json.loads(rj.stdout)["verification"]
    assert v["verified"] is False and v["designs"] == []
    assert "reservoir" in v["unmet_roles"]
    assert v["nearest"][0]["parts"]["reservoir"] == "parker-3810041"
    assert v["failures"]["reservoir.reservoir_rating"] >= 1


def test_json_keys_as_the_issue_lists(loop: tuple[dict[str, Any], Path]) -> None:
    doc, out = loop
    v = doc["verification"]
    assert {"verified", "designs", "candidates_simulated", "failures", "wall_time"} <= set(v)
    assert v["verified"] is True and doc["passed"] is True
    d = v["designs"][0]
    assert {"rank", "parts", "controller", "metrics", "robustness", "objective"} <= set(d)
    assert d["rank"] == 1
    assert set(d["parts"]) == {"cylinder", "pump", "servo_valve", "relief_valve",
                               "accumulator", "reservoir"}
    assert d["parts"]["reservoir"] == "illustrative-reservoir-5bar"
    assert {"proportional_gain", "integral_gain"} <= set(d["controller"])
    assert {"runs", "pass_rate", "worst"} <= set(d["robustness"])
    # 2⁴ corners of [tolerances] × 2 friction models, and each estimated parameter of the
    # design's parts at both ends of its plausible range (docs/verify.md §5)
    stored = tomllib.loads(out.read_text())["verification"]["robustness"]
    assert d["robustness"]["runs"] == 32 + 2 * len(stored["estimates"])
    assert len(stored["estimates"]) >= 1
    st = d["metrics"]["step"]["settling_time"]
    assert st["unit"] == "s" and st["value"] <= 1.0  # t_s of the thesis
    assert v["candidates_simulated"] >= len(v["designs"])
    # ranked by the default objective: installed power, then smaller parts
    powers = [x["objective"]["value"] for x in v["designs"]]
    assert powers == sorted(powers)


def test_written_design_simulates_and_rechecks_on_its_own(
        loop: tuple[dict[str, Any], Path]) -> None:
    """A verified design written with -o passes `simulate` and `check --verify` alone (no
    --catalog: the design file is self-contained)."""
    doc, out = loop
    r = run("simulate", str(out), "--json")
    assert r.exit_code == 0, r.stderr
    sim = json.loads(r.stdout)
    stored = tomllib.loads(out.read_text())["verification"]
    assert stored["verified"] is True
    assert sim["metrics"]["settling_time"]["value"] == pytest.approx(
        doc["verification"]["designs"][0]["metrics"]["step"]["settling_time"]["value"],
        rel=1e-6)
    r = run("check", str(out), "--verify")
    assert r.exit_code == 0, r.stdout + r.stderr
    assert "verification: PASS" in r.stdout
    # the designed gain is in the design, and its provenance says how it was found
    d = tomllib.loads(out.read_text())
    assert "hydsize size --verify" in d["provenance"]["controller"]["proportional_gain"]


def test_check_verify_fails_when_a_metric_moves_or_a_verdict_flips(
        loop: tuple[dict[str, Any], Path], tmp_path: Path) -> None:
    _, out = loop
    d = tomllib.loads(out.read_text())
    del d["verification"]["robustness"]  # keeps the re-runs short; the step is the subject
    step = d["verification"]["scenarios"]["step"]
    st = float(step["metrics"]["settling_time"].split()[0])
    step["metrics"]["settling_time"] = f"{st * 1.1!r} s"  # 10 % > the 2 % tolerance
    moved = tmp_path / "moved.toml"
    moved.write_text(tomli_w.dumps(d))
    r = run("check", str(moved), "--verify")
    assert r.exit_code == 1
    assert "settling_time moved" in r.stdout
    d = tomllib.loads(out.read_text())
    del d["verification"]["robustness"]
    d["verification"]["scenarios"]["step"]["checks"]["settling_time"] = False
    flipped = tmp_path / "flipped.toml"
    flipped.write_text(tomli_w.dumps(d))
    r = run("check", str(flipped), "--verify", "--json")
    assert r.exit_code == 1
    changes = json.loads(r.stdout)["verification"]["changes"]
    assert any("settling_time flipped from fail to pass" in c for c in changes)


def test_designed_gain_passes_where_the_thesis_gain_fails(tmp_path: Path) -> None:
    """The 5 gpm valve at the thesis's K_P = 200 V/m settles in ≈1.48 s > 1 s (README);
    --verify respects a given gain and only verifies it (exit 1), and designs one that
    passes when none is given."""
    pins = {"servo_valve": "moog-760-5gpm", "reservoir": "illustrative-reservoir-5bar",
            "pump": "rexroth-a10vo-53-18", "relief_valve": THESIS_RELIEF,
            "accumulator": THESIS_ACCUMULATOR}
    given = requirements(tmp_path, "given.toml", selection=pins,
                         controller={"proportional_gain": "200 V/m"})
    r = run("size", str(given), "--verify", "--catalog", ILLUSTRATIVE, "--json", "--jobs", "1")
    assert r.exit_code == 1
    v = json.loads(r.stdout)["verification"]
    near = v["nearest"][0]
    assert near["controller"]["proportional_gain"] == pytest.approx(200.0)
    assert near["metrics"]["step"]["settling_time"]["value"] > 1.0
    assert [f["verdict"] for f in near["failures"]] == ["step:settling_time"]
    designed = requirements(tmp_path, "designed.toml", selection=pins)
    out = tmp_path / "d.toml"
    r = run("size", str(designed), "--verify", "--catalog", ILLUSTRATIVE, "--json",
            "--jobs", "1", "-o", str(out))
    assert r.exit_code == 0, r.stdout
    d = json.loads(r.stdout)["verification"]["designs"][0]
    assert d["controller"]["proportional_gain"] > 200.0
    assert d["metrics"]["step"]["settling_time"]["value"] <= 0.8  # (1 − 20 %)·t_s
    assert run("simulate", str(out)).exit_code == 0


def test_slow_valve_needs_a_gain_near_its_stability_bound(tmp_path: Path) -> None:
    """The 2.5 gpm valve slews the thesis's cylinder slowly against its load: the gain that
    settles the worst step within (1 − 20 %)·1 s lies close below the stability bound
    K_P,max = K_v,max·A/K_q0 the rule starts from (docs/verify.md §2).  Regression values
    (this model: the relief's spring chamber drained to T holds p_S ≈ 3 bar higher, issue
    19): 2484 V/m of the bound's 3221 V/m, 0.798 s."""
    pins = {"servo_valve": "moog-760-2.5gpm", "reservoir": "illustrative-reservoir-5bar",
            "pump": "rexroth-a10vo-53-18", "relief_valve": THESIS_RELIEF,
            "accumulator": THESIS_ACCUMULATOR}
    f = requirements(tmp_path, selection=pins, tolerances={"models": {}})  # 16 corners
    rj = run("size", str(f), "--verify", "--catalog", ILLUSTRATIVE, "--jobs", "1", "--json")
    assert rj.exit_code == 0, rj.stdout
    d = json.loads(rj.stdout)["verification"]["designs"][0]
    how = d["controller"]["how"]
    assert "from the rule's 3221 V/m" in how
    assert d["controller"]["proportional_gain"] == pytest.approx(2484.0, rel=0.02)
    assert 0.7 < d["metrics"]["step"]["settling_time"]["value"] <= 0.8


def test_no_design_can_pass_exits_1_naming_the_nearest(tmp_path: Path) -> None:
    """With the 1 gpm valve pinned no gain settles a 50 mm step within 1 s (its slew speed
    alone needs more): exit 1, the nearest design named with what would fix it."""
    f = requirements(tmp_path, selection={"servo_valve": "moog-760-1gpm",
                                          "reservoir": "illustrative-reservoir-5bar",
                                          "pump": "rexroth-a10vo-53-18",
                                          "relief_valve": THESIS_RELIEF,
                                          "accumulator": THESIS_ACCUMULATOR})
    out = tmp_path / "nearest.toml"
    r = run("size", str(f), "--verify", "--catalog", ILLUSTRATIVE, "--jobs", "1", "-o", str(out))
    assert r.exit_code == 1
    text = " ".join(r.stdout.split())
    assert "no design verifies" in text and "moog-760-1gpm" in text
    assert "step:settling_time" in text and "larger rated flow" in text
    assert tomllib.loads(out.read_text())["verification"]["verified"] is False


@pytest.mark.slow
def test_search_is_deterministic(loop: tuple[dict[str, Any], Path]) -> None:
    doc, _ = loop
    r = run("size", "--example", "thesis", "--verify", "--catalog", ILLUSTRATIVE, "--json",
            "--jobs", "1")
    again = json.loads(r.stdout)["verification"]
    first = dict(doc["verification"])
    for v in (first, again):
        v.pop("wall_time")
    assert again == first


@pytest.mark.parametrize(("tables", "args", "pattern"), [
    ({"tolerances": {"load": "20 N"}}, (), "tolerances.load"),
    ({"tolerances": {"bulk_modulus_range": ["1 GPa", "2 GPa"]}}, (), "unknown key"),
    ({}, ("--objective", "cheapest"), "unknown objective"),
    ({"motion": {"settling_time": "3 s"}}, (), "no step scenario can verify"),
    ({}, ("--scenario", "nowhere"), "unknown scenario"),
    ({}, ("--settling-margin", "95 %"), "--settling-margin"),
    ({"tolerances": {"models": {"cylinder.friction_model": [0, 7]}}}, (), "tolerances.models"),
])
def test_bad_input_exit_2_nothing_written(tmp_path: Path, tables: dict[str, Any],
                                          args: tuple[str, ...], pattern: str) -> None:
    f = requirements(tmp_path, **tables)
    out = tmp_path / "design.toml"
    r = run("size", str(f), "--verify", "-o", str(out), "--jobs", "1", *args)
    assert r.exit_code == 2, r.stdout
    assert pattern in " ".join(r.stderr.split())
    assert "Traceback" not in r.stderr
    assert not out.exists()


def test_verify_options_need_verify(tmp_path: Path) -> None:
    r = run("size", "--example", "thesis", "--objective", "margin")
    assert r.exit_code == 2 and "need --verify" in r.stderr


def test_check_verify_without_verification_table(tmp_path: Path) -> None:
    out = tmp_path / "plain.toml"
    # the thesis's own selection fails on the reservoir rating: exit 1, the design is written
    assert run("size", "--example", "thesis", "-o", str(out)).exit_code == 1
    r = run("check", str(out), "--verify")
    assert r.exit_code == 2 and "no [verification] table" in " ".join(r.stderr.split())


@pytest.mark.slow
def test_results_do_not_depend_on_the_executor() -> None:
    """A local process pool (--jobs 2) gives exactly what the in-process run gives."""
    a = run("size", "--example", "thesis", "--verify", "--json", "--jobs", "1")
    b = run("size", "--example", "thesis", "--verify", "--json", "--jobs", "2")
    va, vb = json.loads(a.stdout)["verification"], json.loads(b.stdout)["verification"]
    for v in (va, vb):
        v.pop("wall_time")
    assert va == vb


@pytest.mark.slow
def test_further_scenario_is_verified_and_rechecked(tmp_path: Path) -> None:
    """--scenario aileron is simulated at the designed gain, stored with its source, and
    rebuilt by check --verify from the design file alone."""
    out = tmp_path / "d.toml"
    r = run("size", "--example", "thesis", "--verify", "--catalog", ILLUSTRATIVE,
            "--scenario", "aileron", "-o", str(out), "--json", "--jobs", "1")
    assert r.exit_code == 0, r.stdout
    v = json.loads(r.stdout)["verification"]
    names = set(v["designs"][0]["metrics"])
    assert "step" in names and len(names) == 2
    stored = tomllib.loads(out.read_text())["verification"]["scenarios"]
    (aileron,) = [s for n, s in stored.items() if n != "step"]
    assert aileron["source"] == "aileron"
    r = run("check", str(out), "--verify")
    assert r.exit_code == 0, r.stdout


@pytest.mark.slow
def test_a_larger_settling_margin_designs_more_gain_below_the_cavitation_bound(
        tmp_path: Path) -> None:
    """A larger settling margin asks for a faster step, so more gain.  With the accumulator
    charged on its isotherm at p_S (the one gas law, issue 19) the 5 gpm valve's fast gain no
    longer empties it on the load-aided retraction: the 50 % target is reached, and no
    chamber falls below vacuum (the search's cavitation bound itself is tested in
    tests/test_search.py)."""
    pins = {"servo_valve": "moog-760-5gpm", "reservoir": "illustrative-reservoir-5bar",
            "pump": "rexroth-a10vo-53-18", "relief_valve": THESIS_RELIEF,
            "accumulator": THESIS_ACCUMULATOR}
    f = requirements(tmp_path, selection=pins)
    designs = {}
    for margin in ("20 %", "50 %"):
        r = run("size", str(f), "--verify", "--catalog", ILLUSTRATIVE, "--json", "--jobs", "1",
                "--settling-margin", margin)
        assert r.exit_code == 0, r.stdout
        designs[margin] = json.loads(r.stdout)["verification"]["designs"][0]
    low, high = designs["20 %"], designs["50 %"]
    k_low = low["controller"]["proportional_gain"]
    k_high = high["controller"]["proportional_gain"]
    assert k_high > k_low  # a faster target needs more gain
    step = high["metrics"]["step"]
    assert step["settling_time"]["value"] < low["metrics"]["step"]["settling_time"]["value"]
    assert step["pressure_min_abs"]["value"] > 0.0  # Pa abs: no node below vacuum
    assert step["settling_time"]["value"] <= 0.5  # the 50 % target
    # regression values of this model (issue 19's physics; these pinned parts are the
    # thesis's and the 760 5 gpm, whose estimates are the series' measured values, so
    # issue 18's catalogues do not move them): 20 % → ≈ 408 V/m, 50 % → ≈ 969 V/m
    assert k_low == pytest.approx(408.1, rel=0.02) and k_high == pytest.approx(969.1, rel=0.02)
    # 24 of the 32 tolerance corners pass (the failing ones, 20 % more load with the
    # polynomial friction, settle too late); the estimated parameters — the 5 gpm valve's
    # frequency, internal and pilot leakage, and the illustrative reservoir's piston-pair
    # mass — at both ends of their ranges: 8 runs, all pass
    assert low["robustness"]["runs"] == 32 + 8
    assert low["robustness"]["pass_rate"] == pytest.approx((24 + 8) / 40)
    assert all(fr["values"].get("load_factor") == 1.2
               for fr in low["robustness"]["failures"])
    assert not any("no_cavitation" in fr["failed"] for fr in low["robustness"]["failures"])
    assert high["robustness"]["pass_rate"] == pytest.approx(1.0)


def test_cavitation_diagnosis_in_engineering_units(tmp_path: Path) -> None:
    """Verified also on the pump-failure scenario, the 5 gpm design draws a chamber below
    vacuum once the accumulator is empty and the load drives the piston back (the scenario
    judges cavitation too, issue 19): exit 1, the lowest pressure in bar absolute against the
    limit, and what would fix it — no raw SI numbers."""
    pins = {"servo_valve": "moog-760-5gpm", "reservoir": "illustrative-reservoir-5bar",
            "pump": "rexroth-a10vo-53-18", "relief_valve": THESIS_RELIEF,
            "accumulator": THESIS_ACCUMULATOR}
    f = requirements(tmp_path, selection=pins, controller={"proportional_gain": "1500 V/m"})
    r = run("size", str(f), "--verify", "--catalog", ILLUSTRATIVE, "--jobs", "1",
            "--scenario", "pump-failure")
    assert r.exit_code == 1
    text = " ".join(r.stdout.split())
    assert "fails pump-failure:no_cavitation: lowest absolute pressure -" in text
    assert "bar abs, below the cavitation limit 0 bar abs" in text
    assert "a lower [controller] proportional_gain than 1500 V/m" in text
    assert not re.search(r"\d{6,}", text)  # no raw pascals such as -956193.47…
