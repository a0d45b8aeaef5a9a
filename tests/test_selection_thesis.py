"""Part selection on the thesis's design (Condessa 2024 ch. 4; docs/model.md §2).

Reference values are the thesis's, checked at the precision it prints them.  Values
labelled "regression" are hydsize's own results, computed once and pinned here.
"""

from __future__ import annotations

import json
import math

import pytest

from hydsize.catalog import load_catalog
from hydsize.catalog.select import DesignSelection, evaluate_parts, select_design
from hydsize.requirements import ROLES, Requirements


def thesis_requirements(**overrides: object) -> Requirements:
    """The thesis's design inputs (docs/model.md §2 'Inputs', thesis ch. 4)."""
    base: dict[str, object] = {
        "max_step": 0.05, "settling_time": 1.0, "stroke": 0.5, "moving_mass": 13.1,
        "load_force": 6880.0, "viscous_friction": 1000.0, "supply_pressure": 70e5,
        "pump_speed": 1500 / 60, "flow_margin": 0.35, "reservoir_pressure": 2.8e5,
        "accumulator_precharge_fraction": 0.9, "accumulator_working_pressure": 75e5,
        "altitude": 0.0,
    }
    base.update(overrides)
    return Requirements(**base)  # type: ignore[arg-type]


#: The parts the thesis actually chose (docs/model.md §2 "Parts the thesis selected").
AS_BUILT = {
    "cylinder": "rexroth-cgt3-ms2-50-22-500",
    "pump": "rexroth-a10vo-53-18",
    "servo_valve": "moog-760c262a",
    "relief_valve": "rexroth-dbd-6k1x-315",
    "accumulator": "hydac-sm50p-0.38",
    "reservoir": "parker-3810041",
}

CATALOG = load_catalog()


@pytest.fixture(scope="module")
def thesis() -> DesignSelection:
    return select_design(thesis_requirements(), CATALOG)


@pytest.fixture(scope="module")
def as_built() -> DesignSelection:
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    return evaluate_parts(thesis_requirements(), parts, settings={"pump_displacement": 9.5e-6})


def test_selects_cgt3_50_22_and_sizes_with_its_area(thesis: DesignSelection) -> None:
    cyl = thesis.roles["cylinder"]
    assert cyl.chosen is not None and cyl.chosen.type_code == "CGT3 MS2 50/22-500"
    assert thesis.sizing.cylinder_area == pytest.approx(1.58e-3, abs=0.005e-3)  # thesis
    assert thesis.sizing.area_required == pytest.approx(1.50e-3, abs=0.005e-3)  # thesis (4.4)
    assert cyl.evaluation.check("cylinder_area").passed is True


def test_selects_a10vo_18_set_to_9_5_cm3(thesis: DesignSelection) -> None:
    pump = thesis.roles["pump"]
    assert pump.chosen is not None and pump.chosen.id == "rexroth-a10vo-53-18"
    assert pump.chosen.type_code.startswith("A10VO18")
    # thesis: 9.47 cm³ needed (with A rounded to 1.58e-3), set to 9.5 cm³ = 14.25 L/min
    assert thesis.sizing.pump_displacement == pytest.approx(9.47e-6, rel=5e-3)
    assert thesis.settings["pump_displacement"] == pytest.approx(9.5e-6, rel=1e-12)
    assert thesis.settings["pump_flow"] * 6e4 == pytest.approx(14.25, rel=1e-9)
    assert pump.settings["pump_displacement"] == thesis.settings["pump_displacement"]


def test_selects_the_valve_closest_to_kv_and_10_gpm_fails_4_9(thesis: DesignSelection) -> None:
    """K_v = 1.095e-7 (thesis ≈ 1.1e-7): the G772 19 L/min at 70 bar total (1.197e-7,
    |ln| 0.089) is a little closer than the 760 5 gpm at 1000 psi (1.201e-7, |ln| 0.093)."""
    sv = thesis.roles["servo_valve"]
    assert sv.chosen is not None and sv.chosen.id == "moog-g772-19lpm"
    kv_req = thesis.sizing.kv_required
    dist = {e.part.id: abs(math.log(e.check("kv_band").value / kv_req))
            for e in sv.candidates if e.adequate}
    assert min(dist, key=dist.__getitem__) == "moog-g772-19lpm"
    assert dist["moog-760-5gpm"] - dist["moog-g772-19lpm"] == pytest.approx(0.0037, abs=5e-4)
    ten = next(e for e in sv.candidates if e.part.id == "moog-760c262a")
    kv = ten.check("kv_band")
    assert kv.passed is False
    assert kv.value == pytest.approx(2.40e-7, rel=1e-2)  # thesis Table 4.3
    assert kv.limit == pytest.approx((0.55e-7, 2.2e-7), rel=1e-2)  # thesis K_v = 1.1e-7, (4.9)
    # the valves whose K_v,cat lies in the band (2.5 and 5 gpm of the thesis's table, and
    # the Moog G77x/D661 rated 10 … 20 L/min at 70 bar total)
    inside = sorted(e.part.id for e in sv.candidates if e.check("kv_band").passed)
    assert inside == ["moog-760-2.5gpm", "moog-760-5gpm", "moog-d661-5628c",
                      "moog-g771-10lpm", "moog-g772-10lpm", "moog-g772-19lpm"]
    assert "closest" in sv.rule


def test_unknown_valve_frequency_is_reported_not_passed(thesis: DesignSelection) -> None:
    e = thesis.roles["servo_valve"].evaluation
    assert e.check("valve_frequency").passed is None  # 87.3 Hz is given for 760C262A only
    assert e.passed is None and e.adequate


def test_thesis_fails_only_on_the_reservoir_rating(thesis: DesignSelection) -> None:
    assert thesis.passed is False
    failing = {r for r, rs in thesis.roles.items() if not rs.passed}
    assert failing == {"reservoir"}
    rs = thesis.roles["reservoir"]
    assert rs.chosen is None
    # docs/model.md inconsistency 6: 70 bar × 0.0396 = 2.77 bar above 2.75 bar
    assert "reservoir_rating" in rs.diagnosis
    assert "2.771 bar" in rs.diagnosis and "2.75 bar" in rs.diagnosis
    # the fixes: rating / p_S = 2.75/70 = 0.03929; rating / A_ratio = 2.75 × 48/1.9 = 69.47 bar
    assert "area ratio ≤ 0.03929" in rs.diagnosis and "≤ 69.47 bar" in rs.diagnosis


def test_as_built_fails_naming_kv_band_and_reservoir_rating(as_built: DesignSelection) -> None:
    assert as_built.passed is False
    failed = {(role, c.name) for role, c in as_built.failures()}
    assert ("servo_valve", "kv_band") in failed
    assert ("reservoir", "reservoir_rating") in failed
    kv = as_built.roles["servo_valve"].evaluation.check("kv_band")
    assert kv.value == pytest.approx(2.40e-7, rel=1e-2)  # thesis
    lo, hi = kv.limit
    assert (lo, hi) == pytest.approx((0.55e-7, 2.2e-7), rel=1e-2)  # thesis
    res = as_built.roles["reservoir"].evaluation.check("reservoir_rating")
    assert res.value == pytest.approx(70e5 * 1.9e-3 / 4.8e-2, rel=1e-3)  # 2.77 bar, docs/model.md
    assert res.limit == pytest.approx(2.75e5)
    assert "2.771 bar" in as_built.roles["reservoir"].diagnosis


def test_as_built_other_roles_have_no_failure(as_built: DesignSelection) -> None:
    for role in ("cylinder", "pump", "relief_valve", "accumulator"):
        assert as_built.roles[role].passed, role
    pump = as_built.roles["pump"].evaluation
    assert pump.check("pump_setting").passed is True  # 9.5 cm³ × 1500 rpm ≥ 14.23 L/min
    assert pump.check("pump_inlet_pressure").passed is None  # series 53 limit not found


def test_as_built_pump_setting_too_small_fails() -> None:
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    sel = evaluate_parts(thesis_requirements(), parts, settings={"pump_displacement": 9.0e-6})
    c = sel.roles["pump"].evaluation.check("pump_setting")
    assert c.passed is False
    assert "9.49" in sel.roles["pump"].diagnosis  # regression: needed 9.49 cm³ (exact annulus)


def test_to_json_shape(thesis: DesignSelection, as_built: DesignSelection) -> None:
    for sel in (thesis, as_built):
        j = sel.to_json()
        assert list(j) == list(ROLES)
        for role, entry in j.items():
            assert {"id", "type_code", "checks", "passed"} <= set(entry), role
            for c in entry["checks"]:
                assert {"name", "value", "limit", "unit", "passed", "description"} <= set(c)
        json.dumps(j, allow_nan=False)
    assert thesis.to_json()["servo_valve"]["id"] == "moog-g772-19lpm"
    assert as_built.to_json()["servo_valve"]["passed"] is False


def test_reservoir_check_uses_derived_ratio_not_rounded_one(as_built: DesignSelection) -> None:
    # 0.04 (thesis, rounded) would give 2.8 bar; the areas give 0.03958 → 2.771 bar
    v = as_built.roles["reservoir"].evaluation.check("reservoir_rating").value
    assert not math.isclose(v, 70e5 * 0.04, rel_tol=1e-3)
