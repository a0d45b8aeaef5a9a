"""Selection rules: pins, unknown criteria, diagnoses, settings, altitude, relief setting.

Numbers labelled "regression" are hydsize's own results; the others cite their source.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_selection_thesis import AS_BUILT, thesis_requirements

from hydsize.atmosphere import ambient_pressure
from hydsize.catalog import load_catalog
from hydsize.catalog.select import (
    DISPLACEMENT_STEP,
    evaluate_parts,
    select_design,
)
from hydsize.errors import CatalogError

CATALOG = load_catalog()


def test_pinned_failing_part_is_chosen_and_its_failures_reported() -> None:
    req = thesis_requirements(pins={"servo_valve": "moog-760c262a"})
    sel = select_design(req, CATALOG)
    sv = sel.roles["servo_valve"]
    assert sv.pinned and sv.chosen.id == "moog-760c262a"
    assert sv.passed is False and sel.passed is False
    assert "kv_band" in sv.diagnosis and "moog-760-5gpm" in sv.diagnosis  # alternatives
    assert "pinned" in sv.rule
    assert ("servo_valve", "kv_band") in {(r, c.name) for r, c in sel.failures()}


def test_pinned_passing_part_is_chosen_over_the_rule() -> None:
    sel = select_design(thesis_requirements(pins={"servo_valve": "moog-760-2.5gpm"}), CATALOG)
    assert sel.roles["servo_valve"].chosen.id == "moog-760-2.5gpm"
    assert sel.roles["servo_valve"].passed and not sel.roles["servo_valve"].diagnosis


def test_pin_of_the_wrong_role() -> None:
    req = thesis_requirements(pins={"servo_valve": "parker-3810041"})
    with pytest.raises(CatalogError, match="is a reservoir, not a servo_valve"):
        select_design(req, CATALOG)


def test_pin_of_an_unknown_id_suggests_close_ids() -> None:
    req = thesis_requirements(pins={"servo_valve": "moog-760c262"})
    with pytest.raises(CatalogError, match="unknown part id.*did you mean 'moog-760c262a'"):
        select_design(req, CATALOG)


def test_none_pass_diagnosis_names_the_common_criterion_and_fix() -> None:
    # 3.1 m: longer than every bundled family orders (CGT3 2700 mm, CDT3 3000 mm)
    sel = select_design(thesis_requirements(stroke=3.1), CATALOG)
    cyl = sel.roles["cylinder"]
    assert cyl.chosen is None and sel.passed is False
    assert "every cylinder candidate fails cylinder_stroke" in cyl.diagnosis
    assert "≥ 3100 mm" in cyl.diagnosis
    # no cylinder: sizing falls back to A_e (4.4)
    assert sel.sizing.cylinder_area == pytest.approx(sel.sizing.area_required)
    assert any("no cylinder selected" in n for n in sel.notes)


def test_pump_min_inlet_override_and_its_fix() -> None:
    # 5 bar abs is above p_amb + p_T = 1.013 + 2.8 bar: every pump fails the inlet criterion
    sel = select_design(thesis_requirements(pump_min_inlet_pressure_abs=5e5), CATALOG)
    pump = sel.roles["pump"]
    assert pump.chosen is None
    assert "every pump candidate fails pump_inlet_pressure" in pump.diagnosis
    need = (5e5 - ambient_pressure(0.0)) / 70e5  # area ratio that would fix it
    assert f"{need:.4g}" in pump.diagnosis  # 0.05695
    # the override also drives the reservoir's lower bound
    res = sel.roles["reservoir"].candidates[0]
    assert res.check("reservoir_inlet").passed is False
    assert res.check("reservoir_inlet").limit == pytest.approx(5e5 - 101325.0)


def test_inlet_pressure_depends_on_altitude() -> None:
    """p_in,abs = p_amb(h) + p_T: at 11 km (ISA 22 632 Pa) 0.5 bar gauge is too little."""
    pid = "rexroth-a10vso-31-18"  # 0.8 bar abs minimum, RE 92701-01-B p.27
    low = select_design(thesis_requirements(reservoir_pressure=0.5e5), CATALOG)
    high = select_design(thesis_requirements(reservoir_pressure=0.5e5, altitude=11_000.0),
                         CATALOG)

    def inlet(sel):
        return next(e for e in sel.roles["pump"].candidates if e.part.id == pid) \
            .check("pump_inlet_pressure")

    assert inlet(low).passed is True
    assert inlet(high).passed is False
    assert inlet(high).value == pytest.approx(22632.0 + 0.5e5, rel=1e-4)  # ISA table value


def test_relief_cracking_pressure_above_supply_adds_a_reservoir_check() -> None:
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    sel = evaluate_parts(thesis_requirements(given_relief_cracking_pressure=75e5), parts)
    res = sel.roles["reservoir"].evaluation
    c = res.check("reservoir_rating_relief")
    assert c is not None and c.passed is False
    assert c.value == pytest.approx(75e5 * 1.9e-3 / 4.8e-2)
    assert sel.roles["cylinder"].evaluation.check("cylinder_pressure").limit == 75e5
    plain = evaluate_parts(thesis_requirements(), parts)
    assert plain.roles["reservoir"].evaluation.check("reservoir_rating_relief") is None


def test_relief_stage_rule_picks_the_smallest_covering_stage() -> None:
    sel = select_design(thesis_requirements(), CATALOG)
    rv = sel.roles["relief_valve"]
    # 70 bar: the 100 bar stage (RE 25402 p.2), the smallest size (NG6) among them; the
    # threaded and the cartridge NG6 rank equal but for the id
    assert rv.chosen.id == "rexroth-dbd-6g1x-100"
    assert rv.ranking[:2] == ["rexroth-dbd-6g1x-100", "rexroth-dbd-6k1x-100"]
    too_low = {e.part.id for e in rv.candidates if e.check("relief_range").passed is False}
    assert too_low == {p.id for p in CATALOG.parts("relief_valve")
                       if p.get("pressure_stage") in (25e5, 50e5)}
    assert all(e.check("relief_flow").passed is None for e in rv.candidates)  # flow NF
    stages = [CATALOG.get(pid).get("pressure_stage") for pid in rv.ranking]
    assert stages == sorted(stages)  # finest covering stage first


def test_larger_load_moves_to_a_larger_pump_and_valve() -> None:
    # regression (hydsize): 3 × the thesis's speed needs V_g ≥ 28.5 cm³ at 1500 rpm
    sel = select_design(thesis_requirements(max_step=0.15), CATALOG)
    assert sel.roles["pump"].chosen.id == "rexroth-a10vo-31-45"
    assert sel.settings["pump_displacement"] == pytest.approx(28.5e-6, abs=0.1e-6)


def test_accumulator_precharge_fraction_outside_band() -> None:
    sel = select_design(thesis_requirements(accumulator_precharge_fraction=0.5), CATALOG)
    acc = sel.roles["accumulator"]
    assert acc.chosen is None
    assert "precharge_fraction" in acc.diagnosis


def test_evaluate_parts_missing_role_and_wrong_role() -> None:
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items() if role != "reservoir"}
    sel = evaluate_parts(thesis_requirements(), parts)
    assert sel.passed is False and "no reservoir part given" in sel.roles["reservoir"].diagnosis
    with pytest.raises(CatalogError, match="is a servo_valve, not a pump"):
        evaluate_parts(thesis_requirements(), {"pump": CATALOG.get("moog-760c262a")})


def test_every_check_has_a_description_and_known_unit() -> None:
    sel = select_design(thesis_requirements(), CATALOG)
    for rs in sel.roles.values():
        for e in rs.candidates:
            for c in e.checks:
                assert c.description and c.unit
                if c.passed is None:
                    assert c.value is None or c.limit is None


@settings(max_examples=40, deadline=None)
@given(rpm=st.floats(600.0, 3000.0), margin=st.floats(0.0, 1.0))
def test_pump_setting_rounds_up_to_a_tenth_of_a_cm3(rpm: float, margin: float) -> None:
    sel = select_design(thesis_requirements(pump_speed=rpm / 60, flow_margin=margin), CATALOG)
    pump = sel.roles["pump"].chosen
    if pump is None:
        return
    need = sel.sizing.pump_displacement
    got = sel.settings["pump_displacement"]
    steps = got / DISPLACEMENT_STEP
    assert math.isclose(steps, round(steps), abs_tol=1e-6)
    assert need <= got * (1 + 1e-12) or got == pump.get("displacement")
    assert got < need + DISPLACEMENT_STEP * (1 + 1e-9)
    assert got <= pump.get("displacement")


def test_every_criterion_has_a_report_direction() -> None:
    from hydsize.catalog.select import CHECK_OPS

    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    sels = [select_design(thesis_requirements(given_relief_cracking_pressure=75e5), CATALOG),
            evaluate_parts(thesis_requirements(given_relief_cracking_pressure=75e5), parts,
                           settings={"pump_displacement": 9.5e-6})]
    names = {c.name for s in sels for rs in s.roles.values() for e in rs.candidates
             for c in e.checks}
    assert names <= set(CHECK_OPS)
    assert {"pump_setting", "reservoir_rating_relief", "accumulator_precharge"} <= names


@settings(max_examples=30, deadline=None)
@given(altitude=st.floats(0.0, 20_000.0), pt=st.floats(0.1e5, 5e5))
def test_pump_inlet_is_ambient_plus_static_pressure(altitude: float, pt: float) -> None:
    """pump_inlet_pressure value = p_amb(h) (ISA) + p_T; passes iff ≥ 0.8 bar abs."""
    sel = select_design(thesis_requirements(altitude=altitude, reservoir_pressure=pt), CATALOG)
    e = next(e for e in sel.roles["pump"].candidates if e.part.id == "rexroth-a10vso-31-18")
    c = e.check("pump_inlet_pressure")
    res = sel.roles["reservoir"].chosen
    static = pt if res is None else 70e5 * res.get("high_pressure_area") / \
        res.get("low_pressure_area")
    assert c.value == pytest.approx(ambient_pressure(altitude) + static)
    assert c.passed is (c.value >= 0.8e5)


@settings(max_examples=30, deadline=None)
@given(step=st.floats(0.01, 0.2), ts=st.floats(0.3, 3.0), ps=st.floats(50e5, 150e5))
def test_servo_choice_is_the_closest_adequate_kv(step: float, ts: float, ps: float) -> None:
    sel = select_design(thesis_requirements(max_step=step, settling_time=ts, supply_pressure=ps,
                                            reservoir_pressure=0.04 * ps), CATALOG)
    sv = sel.roles["servo_valve"]
    kv = sel.sizing.kv_required
    for e in sv.candidates:
        c = e.check("kv_band")
        assert c.passed is (kv / 2 <= c.value <= 2 * kv)  # (4.9)
    adequate = [e for e in sv.candidates if e.adequate]
    if not adequate:
        assert sv.chosen is None and "kv_band" in sv.diagnosis
        return
    best = min(abs(math.log(e.check("kv_band").value / kv)) for e in adequate)
    assert abs(math.log(sv.evaluation.check("kv_band").value / kv)) == best


def test_hydraulic_frequency_of_the_cylinder() -> None:
    """ω_h = √(4βA²/(V_t M)) with β = 1.4 GPa, A = π/4(50² − 22²) mm² = 1.5834e-3 m²,
    V_t = A·0.5 m, M = 13.1 kg: 4·1.4e9·A/(0.5·13.1) = 1.3538e6 → 1163.5 rad/s (hand
    calculation), far above 3·ω_n = 18 rad/s.  A 10 t moving mass brings it to
    1163.5·√(13.1/1e4) = 42.1 rad/s, and 1e5 kg to 13.3 rad/s < 18 rad/s: that fails."""
    c = select_design(thesis_requirements(), CATALOG).roles["cylinder"].evaluation.check(
        "hydraulic_frequency")
    assert c.value == pytest.approx(1163.5, rel=1e-4) and c.limit == pytest.approx(18.0)
    assert c.passed is True
    heavy = select_design(thesis_requirements(moving_mass=1e5), CATALOG).roles["cylinder"]
    cgt3 = next(e for e in heavy.candidates if e.part.family == "rexroth-cgt3-ms2-50-22")
    c = cgt3.check("hydraulic_frequency")
    assert c.value == pytest.approx(13.3, rel=2e-3) and c.passed is False


def test_servo_valve_pressure_rating_against_the_system_pressure() -> None:
    """valve_pressure: the G77x are rated 210 bar (chnfcs G77x table): at a 250 bar relief
    setting they fail, and the choice moves to a valve whose rating is unknown (shown as
    unknown, not passed); at 70 bar they pass."""
    sel = select_design(thesis_requirements(), CATALOG)
    sv = sel.roles["servo_valve"]
    assert sv.evaluation.check("valve_pressure").passed is True  # 210 bar ≥ 70 bar
    sel = select_design(thesis_requirements(given_relief_cracking_pressure=250e5), CATALOG)
    sv = sel.roles["servo_valve"]
    g77x = [e for e in sv.candidates if e.part.series.startswith("G77")]
    assert g77x and all(e.check("valve_pressure").passed is False for e in g77x)
    assert "valve_pressure" in next(iter(g77x)).fixes
    assert not sv.chosen.series.startswith("G77")
    assert sv.evaluation.check("valve_pressure").passed is None
