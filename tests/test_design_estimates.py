"""Estimated parameters end to end: the design file marks them, catalog show lists them, an
edit outside the plausible range is bad input, and the robustness runs cover the ranges."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.errors import DesignError, InputError
from hydsize.examples import example_text
from hydsize.io.design_file import load_design
from hydsize.io.requirements_file import parse_requirements
from hydsize.search.build import build_design
from hydsize.search.robustness import estimate_extremes
from hydsize.simulation.parameters import ParameterKey

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    from hydsize.cli import app

    return runner.invoke(app, list(args))


@pytest.fixture(scope="module")
def design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("e") / "design.toml"
    # catalogue parts only: the Parker 3810041 and its estimates (a reservoir designed to
    # specification has its own, tests/test_custom_parts.py)
    r = run("size", "--example", "thesis", "-o", str(f), "--no-custom")
    assert r.exit_code == 1 and f.exists()  # the reservoir rating fails (README)
    return f


def test_design_file_marks_every_estimate_with_its_rule_and_range(design: Path) -> None:
    doc = tomllib.loads(design.read_text())
    prov = doc["provenance"]
    spring = prov["relief_valve"]["spring_stiffness"]
    assert spring.startswith("ESTIMATED (relief_spring_rate) for part rexroth-dbd-6g1x-100")
    assert "plausible" in spring and "N/m" in spring
    assert prov["servo_valve"]["natural_frequency"].startswith(
        "ESTIMATED (natural_frequency_from_step) for part moog-g772-19lpm")
    loaded = load_design(design)
    assert {k.field for k in loaded.estimated if k.section == "relief_valve"} == {
        "inlet_orifice_area", "poppet_mass", "chamber_volume", "seat_diameter", "cone_angle",
        "spring_stiffness"}
    rng = loaded.estimated[ParameterKey("relief_valve", "spring_stiffness")]
    # 22 N/mm × 100/315 (docs/catalogs.md), ×0.5…×2
    assert (rng.low, rng.high) == pytest.approx((22000 * 100 / 315 / 2, 22000 * 100 / 315 * 2))
    assert not [k for k in loaded.estimated if k.section == "pump"]  # the thesis pump's own


def _edited(design: Path, tmp: Path, sec: str, key: str, value: str,
            provenance: str | None = None) -> Path:
    doc = tomllib.loads(design.read_text())
    doc["simulation"][sec][key] = value
    if provenance is not None:
        doc["provenance"][sec][key] = provenance
    out = tmp / "edited.toml"
    out.write_text(tomli_w.dumps(doc))
    return out


def test_an_estimate_edited_outside_its_range_is_bad_input(design: Path, tmp_path: Path) -> None:
    bad = _edited(design, tmp_path, "relief_valve", "spring_stiffness", "100 N/mm")
    out = tmp_path / "run"
    r = run("simulate", str(bad), "--out", str(out))
    assert r.exit_code == 2
    msg = r.stderr
    assert str(bad) in msg and "simulation.relief_valve.spring_stiffness" in msg
    assert "100 N/mm" in msg and "3.49206 N/mm … 13.9683 N/mm" in msg
    assert "Traceback" not in msg and not out.exists()
    assert run("check", str(bad)).exit_code == 2


def test_a_data_sheet_value_with_its_source_is_accepted(design: Path, tmp_path: Path) -> None:
    """The same value with a provenance naming a data sheet is no estimate any more; its
    range in the assumption ledger ([assumptions], issue 19) goes with it — an edit of the
    value and provenance alone leaves a range that excludes the value, refused by name."""
    half = _edited(design, tmp_path, "relief_valve", "spring_stiffness", "100 N/mm",
                   provenance="data sheet XYZ p.3")
    with pytest.raises(InputError, match=r"assumptions\.relief_valve\.spring_stiffness: the "
                                         r"range excludes the nominal value") as info:
        load_design(half)
    assert "remove assumptions.relief_valve.spring_stiffness" in (info.value.hint or "")
    doc = tomllib.loads(half.read_text())
    del doc["assumptions"]["relief_valve"]["spring_stiffness"]
    ok = tmp_path / "datasheet.toml"
    ok.write_text(tomli_w.dumps(doc))
    loaded = load_design(ok)
    assert ParameterKey("relief_valve", "spring_stiffness") not in loaded.estimated
    assert ParameterKey("relief_valve", "spring_stiffness") not in loaded.assumptions
    assert loaded.simulation["relief_valve"]["spring_stiffness"] == pytest.approx(1e5)


def test_an_edit_inside_the_range_is_accepted(design: Path, tmp_path: Path) -> None:
    ok = _edited(design, tmp_path, "relief_valve", "spring_stiffness", "10 N/mm")
    assert load_design(ok).simulation["relief_valve"]["spring_stiffness"] == pytest.approx(1e4)


def test_estimate_extremes_run_each_bound_one_at_a_time() -> None:
    raw = tomllib.loads(example_text("thesis"))
    req = parse_requirements(raw)
    built = build_design(req, raw, "thesis", load_catalog())
    circuit = built.assembled.require_circuit()
    ranges = built.assembled.estimated_ranges()
    n = len(ranges)
    runs = estimate_extremes(circuit, ranges)
    assert len(runs) == 2 * n
    for corner in runs:
        (key, v), = corner.values.items()
        changed = ParameterKey.parse(key)
        rng = ranges[changed]
        assert v in (rng.low, rng.high)
        assert corner.params.value(changed) == v
        # every other value stays the design's
        for other in ranges:
            if other != changed:
                assert corner.params.value(other) == circuit.value(other)


def test_catalog_show_lists_the_estimates() -> None:
    r = run("catalog", "show", "rexroth-a10vo-31-45")
    assert r.exit_code == 0
    assert "estimated for the simulation" in r.stdout and "port_area_from_flow" in r.stdout
    r = run("catalog", "show", "rexroth-a10vo-31-45", "--json")
    doc = json.loads(r.stdout)
    e = doc["estimated"]["pump.suction_port_area"]
    assert e["unit"] == "m**2" and e["low"] < e["value"] < e["high"]
    assert e["rule"] == "port_area_from_flow"
    assert doc["not_estimated"] == {}
    # the thesis's own pump gives them: nothing to estimate
    r = run("catalog", "show", "rexroth-a10vo-53-18", "--json")
    assert json.loads(r.stdout)["estimated"] == {}


def test_a_bound_read_back_at_12_figures_is_inside(design: Path, tmp_path: Path) -> None:
    """The upper bound 22 N/mm × 100/315 × 2 = 13.968253968253968… N/mm written with 12
    significant figures rounds up (…254): still inside (the file's own precision)."""
    ok = _edited(design, tmp_path, "relief_valve", "spring_stiffness", "13.968253968254 N/mm")
    assert load_design(ok).simulation["relief_valve"]["spring_stiffness"] > 22000 * 100 / 315 * 2
    bad = _edited(design, tmp_path, "relief_valve", "spring_stiffness", "13.9683 N/mm")
    with pytest.raises(DesignError, match="outside its plausible range"):
        load_design(bad)


def test_estimates_and_assumed_defaults_both_reach_the_ledger() -> None:
    """Assembled.ranges holds both kinds of range (issues 18 and 19): the catalogue estimates
    (the DBD 100-bar stage's spring, the reservoir's piston-pair mass from its geometry:
    ESTIMATED, in Assembled.estimated too) and the simulator's assumed defaults (the seals'
    friction coefficient, the valve's leakage reference viscosity: not estimated)."""
    from hydsize.components.reservoir import PISTON_MASS_RANGE, estimated_piston_mass

    raw = tomllib.loads(example_text("thesis"))
    built = build_design(parse_requirements(raw), raw, "thesis", load_catalog(), custom=False)
    a = built.assembled
    assert "spring_stiffness" in a.ranges["relief_valve"]
    assert "spring_stiffness" in a.estimated["relief_valve"]
    assert "friction_coefficient" in a.ranges["reservoir_seals"]
    assert "leakage_reference_viscosity" in a.ranges["servo_valve"]
    assert "reservoir_seals" not in a.estimated
    # the piston pair of the Parker 3810041 (A_T 4.8e-2, A_S 1.9e-3 m², 40 mm stroke)
    m = estimated_piston_mass(4.8e-2, 1.9e-3, 0.04)
    assert a.sections["reservoir"]["piston_mass"] == pytest.approx(m, rel=1e-12)
    assert a.estimated["reservoir"]["piston_mass"] == "reservoir_piston_mass"
    rng = a.ranges["reservoir"]["piston_mass"]
    assert (rng.low, rng.high) == pytest.approx((PISTON_MASS_RANGE[0] * m, PISTON_MASS_RANGE[1] * m))
    assert a.provenance["reservoir"]["piston_mass"].startswith(
        "ESTIMATED (reservoir_piston_mass) for part parker-3810041")
