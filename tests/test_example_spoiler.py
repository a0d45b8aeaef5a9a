"""The bundled single-rod example (`hydsize example spoiler`): it sizes, simulates, and
`size --verify` says exactly why it does not verify (issue 17; README "The bundled examples").

The requirements are illustrative (src/hydsize/examples/spoiler.toml names what they rest
on).  The outcome asserted here follows from the bundled catalogues: the only bootstrap
reservoir (Parker 3810041, 2.75 bar, area ratio 0.0396) sits at 103.4 bar × 0.0396 =
4.09 bar; every other role has a part.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.examples import EXAMPLES, example_text
from hydsize.io.requirements_file import parse_requirements
from hydsize.units import parse_quantity

ROOT = Path(__file__).resolve().parents[1]
ILLUSTRATIVE = str(ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml")
runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def test_example_is_bundled_and_reads_as_a_differential_cylinder() -> None:
    assert "spoiler" in EXAMPLES
    req = parse_requirements(tomllib.loads(example_text("spoiler")), file="spoiler.toml")
    assert req.differential and req.retraction_force is None  # the air load aids retraction
    assert req.supply_pressure == pytest.approx(1500 * 6894.757, rel=1e-3)  # 1500 psi


@pytest.fixture(scope="module")
def sized(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    out = tmp_path_factory.mktemp("spoiler") / "design.toml"
    r = run("size", "--example", "spoiler", "-o", str(out), "--json")
    return r, out


def test_it_sizes_and_only_the_reservoir_fails(sized) -> None:  # type: ignore[no-untyped-def]
    r, out = sized
    assert r.exit_code == 1, r.output
    doc = json.loads(r.stdout)
    sel = doc["selection"]
    failing = [role for role, v in sel.items() if not v["passed"]]
    assert failing == ["reservoir"], failing
    cyl = sel["cylinder"]
    # a CDT3 single-rod family ordered at the required 100 mm stroke (docs/catalogs.md)
    assert cyl["id"].startswith("rexroth-cdt3-") and cyl["id"].endswith("-100")
    assert "/100Z3X/" in cyl["type_code"]
    s = {k: v["value"] for k, v in doc["sizing"].items()}
    assert s["cylinder_area_ratio"] > 1.0 and s["rod_side_area"] < s["cylinder_area"]
    assert s["differential_volume"] == pytest.approx(
        (s["cylinder_area"] - s["rod_side_area"]) * 0.1)
    assert "reservoir_rating" in sel["reservoir"]["diagnosis"]
    assert out.is_file()  # written with the closest reservoir, marked failing


def test_the_written_design_simulates(sized) -> None:  # type: ignore[no-untyped-def]
    _, out = sized
    r = run("simulate", str(out), "--json")
    assert r.exit_code == 1, r.output  # the reservoir's rating fails in simulation too
    doc = json.loads(r.stdout)
    checks = {c["name"]: c["passed"] for c in doc["checks"]}
    assert checks["reservoir_pressure_rating"] is False
    assert checks["volume_balance"] is True and checks["reservoir_no_stop"] is True
    assert checks["no_cavitation"] is True and checks["chamber_pressure_rating"] is True


def test_verify_says_why_not_with_the_bundled_catalogues(tmp_path: Path) -> None:
    r = run("size", "--example", "spoiler", "--verify", "--jobs", "1", "-o",
            str(tmp_path / "d.toml"))
    assert r.exit_code == 1
    text = " ".join(r.output.split())
    assert "no reservoir in the catalogues passes its static criteria" in text
    assert "reservoir_rating" in text and "4.093 bar" in text


def test_verify_with_a_reservoir_rated_5_bar_holds_its_peak(tmp_path: Path) -> None:
    """With the illustrative 5 bar reservoir (NOT A REAL PART, docs/examples) every role has
    a part: the candidate designs are simulated, a gain is designed for each, and they
    verify — the bootstrap seals, each at its own pressure (issue 19), hold the reservoir
    near its static pressure p_S·A_S/A_T (3.38), between that and the 5 bar rating.  (With
    the 4.72 kN regularised seal friction of before, the peak was ≈ 5.6 bar and every design
    failed on it.)"""
    r = run("size", "--example", "spoiler", "--verify", "--jobs", "1", "--json",
            "--catalog", ILLUSTRATIVE, "-o", str(tmp_path / "d.toml"))
    assert r.exit_code == 0, r.stdout[-2000:]
    doc = json.loads(r.stdout)
    v = doc["verification"]
    assert v["candidates_simulated"] > 0 and v["verified"]
    best = v["designs"][0]
    assert best["parts"]["cylinder"].startswith("rexroth-cdt3-")
    step = best["metrics"]["step"]
    written = tomllib.loads((tmp_path / "d.toml").read_text())["parts"]["reservoir"]
    a_t = parse_quantity(written["low_pressure_area"], "m**2")
    a_s = parse_quantity(written["high_pressure_area"], "m**2")
    # (3.38): the reservoir's mean sits at the mean p_S × A_S/A_T (within the seals' band)
    static = step["system_pressure_mean"]["value"] * a_s / a_t
    assert step["reservoir_pressure_mean"]["value"] == pytest.approx(static, rel=0.02)
    assert static < step["reservoir_pressure_max"]["value"] < 5e5  # under the 5 bar rating


def test_bad_differential_input_exits_2_and_writes_nothing(tmp_path: Path) -> None:
    """A retraction load on a double-rod cylinder (issue 17's bad input): exit 2, one line
    naming the file, the key, the value and what was expected, no design written."""
    text = example_text("spoiler").replace('type = "differential"', 'type = "double-rod"')
    text = text.replace('force = "15 kN"', 'force = "15 kN"\nretraction_force = "3 kN"')
    f = tmp_path / "req.toml"
    f.write_text(text, encoding="utf-8")
    out = tmp_path / "design.toml"
    r = run("size", str(f), "-o", str(out))
    assert r.exit_code == 2 and not out.exists()
    msg = " ".join(r.output.split())
    assert str(f) in msg and "load.retraction_force" in msg and "3 kN" in msg
    assert 'cylinder.type = "differential"' in msg and "Traceback" not in r.output
