"""Accumulator gas volume (issue 13): gas law, motion deficit, hold requirement, selection,
and the simulation confirming the sizing on the thesis as-built circuit."""

from __future__ import annotations

import json
import math

import pytest
from test_selection_thesis import AS_BUILT, thesis_requirements
from typer.testing import CliRunner

from hydsize import sizing
from hydsize.catalog import load_catalog
from hydsize.catalog.select import evaluate_parts, select_design
from hydsize.cli import app
from hydsize.errors import ParameterError
from hydsize.simulation import simulate, thesis_as_built_parameters
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.scenarios import bundled_scenario

CATALOG = load_catalog()
runner = CliRunner()


def test_gas_delivery_isothermal_is_boyle() -> None:
    """γ = 1: V(p) = V_0 p_0/p, so ΔV/V_0 = p_0 (1/p_low − 1/p_high) (Boyle), absolute
    (the pre-charge is given absolute, the working pressures gauge at the ambient)."""
    f = sizing.gas_delivery_factor(41e5, 70e5, 70e5, 50e5, ambient=1e5, gamma=1.0)
    assert f == pytest.approx(41e5 * (1 / 51e5 - 1 / 71e5), rel=1e-12)


def test_gas_delivery_adiabatic_conserves_p_v_gamma() -> None:
    """Isothermal charge to p_1, then p V^1.4 constant during the discharge."""
    p0, p1, p2, amb, v0 = 40e5, 70e5, 50e5, 1e5, 1.0
    v1 = v0 * (p0 + amb) / (p1 + amb)  # Boyle
    v2 = v1 * ((p1 + amb) / (p2 + amb)) ** (1 / 1.4)
    assert (p1 + amb) * v1**1.4 == pytest.approx((p2 + amb) * v2**1.4, rel=1e-12)
    assert sizing.gas_delivery_factor(p0 + amb, p1, p1, p2, amb) == pytest.approx(v2 - v1,
                                                                                rel=1e-12)
    # below the pre-charge the accumulator is empty: nothing more comes out
    assert sizing.gas_delivery_factor(p0 + amb, p1, p1, 10e5, amb) == pytest.approx(
        sizing.gas_delivery_factor(p0 + amb, p1, p1, p0, amb))
    assert sizing.gas_delivery_factor(p0 + amb, p1, 30e5, 20e5, amb) == 0.0


def test_motion_deficit_limits() -> None:
    """No pump: the whole step volume A x_st; a pump covering A v_max: nothing."""
    area, x, w = 1.58e-3, 0.05, 6.0
    assert sizing.motion_deficit_volume(area, x, w, 0.0) == pytest.approx(area * x, rel=1e-4)
    v_peak = x * w / math.e  # max of x ω² t e^{−ωt} (4.2)
    assert sizing.motion_deficit_volume(area, x, w, area * v_peak * 1.0001) == 0.0
    half = sizing.motion_deficit_volume(area, x, w, 0.5 * area * v_peak)
    assert 0.0 < half < area * x


def test_thesis_sizing_needs_no_motion_volume() -> None:
    """The 35 % flow margin (4.5) covers A v_max: no motion deficit, no hold requirement."""
    s = sizing.size_system(thesis_requirements(), cylinder_area=1.58e-3)
    assert s.accumulator_volume_required == 0.0 and s.accumulator_volume_motion == 0.0


def test_motion_deficit_sizes_the_gas_volume() -> None:
    """A pump giving half the flow peak: V_0 = ΔV_a / factor (p_S may sag 10 %)."""
    acc = sizing.accumulator_volume_required(
        precharge_abs=60e5 + 101_325.0, working=75e5, relief_cracking_pressure=70e5, ambient=101_325.0,
        area=1.58e-3,
        max_step=0.05, omega_n=6.0, pump_flow=0.5 * 1.58e-3 * 0.05 * 6.0 / math.e,
        load_force=6880.0, area_ratio_=0.04)
    f = sizing.gas_delivery_factor(60e5 + 101_325.0, 75e5, 75e5,
                                   0.9 * (75e5 + 101_325.0) - 101_325.0, 101_325.0)
    assert acc.volume_required == pytest.approx(acc.deficit_volume / f, rel=1e-12)


def test_hold_time_without_load_is_bad_input(tmp_path) -> None:
    with pytest.raises(ParameterError, match="without a load"):
        thesis_requirements(load_force=0.0, accumulator_hold_time=1.0)
    from importlib import resources

    f = tmp_path / "req.toml"
    text = resources.files("hydsize").joinpath("examples/thesis.toml").read_text("utf-8")
    text = text.replace('force = "6880 N"', 'force = "0 N"')
    text = text.replace('working_pressure = "75 bar"', 'working_pressure = "75 bar"\n'
                        'hold_time = "2 s"')
    f.write_text(text)
    r = runner.invoke(app, ["size", str(f)])
    assert r.exit_code == 2, r.output
    assert "accumulator.hold_time" in r.output and "without a load" in r.output
    assert "Traceback" not in r.output


def _as_built(hold: float):
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    return evaluate_parts(thesis_requirements(accumulator_hold_time=hold), parts,
                          settings={"pump_displacement": 9.5e-6})


def test_hold_volume_and_selection_criterion() -> None:
    """Moog 760C262A leakage (catalogue, ISO 10770-1; the spool's laminar, the pilot's an
    orifice, issue 19): the SM50P-0.38 covers 0.2 s, not 1 s (regression values of this
    method: 0.129 L per 0.2 s, 0.646 L per s)."""
    short, long_ = _as_built(0.2), _as_built(1.0)
    for sel in (short, long_):
        s = sel.sizing
        assert s.accumulator_volume_required == s.accumulator_volume_hold
        # the hold pressure carries the load: F_L/A / (1 − A_S/A_T) plus 10 % (≈ 49.8 bar)
        assert s.accumulator_hold_pressure > 6880.0 / 1.58e-3
    assert long_.sizing.accumulator_volume_hold == pytest.approx(
        5 * short.sizing.accumulator_volume_hold, rel=1e-12)  # linear in the hold time
    assert short.sizing.accumulator_volume_hold == pytest.approx(1.29e-4, rel=0.01)
    c_short = short.roles["accumulator"].candidates[0].check("accumulator_volume")
    c_long = long_.roles["accumulator"].candidates[0].check("accumulator_volume")
    assert c_short.passed is True and c_long.passed is False
    assert "needs a gas volume" in long_.roles["accumulator"].diagnosis


def test_precharge_is_a_setting_not_a_catalogue_value() -> None:
    """Issue 13: an 85 bar working pressure (p_0 = 76.5 bar) used to find no accumulator
    because the only part carried the thesis's 67.5 bar as if it were a property."""
    sel = select_design(thesis_requirements(accumulator_working_pressure=85e5), CATALOG)
    acc = sel.roles["accumulator"]
    assert acc.chosen is not None and acc.chosen.id == "hydac-sm50p-0.38"
    c = acc.candidates[0].check("accumulator_precharge")
    assert c.value == pytest.approx(76.5e5) and c.passed is not False
    assert sel.settings["accumulator_precharge"] == pytest.approx(76.5e5)


def test_size_json_has_the_accumulator_volume() -> None:
    r = runner.invoke(app, ["size", "--example", "thesis", "--json"])
    assert r.exit_code in (0, 1), r.output
    s = json.loads(r.stdout)["sizing"]
    assert s["accumulator_volume_required"]["unit"] == "m**3"


@pytest.mark.parametrize("hold", [0.2, 1.0])
def test_simulation_confirms_the_hold_sizing(hold: float) -> None:
    """The as-built circuit with the required gas volume holds x_st within the 2 % band for
    at least the required time after the pump stops (bundled pump-failure scenario)."""
    sel = _as_built(hold)
    v = sel.sizing.accumulator_volume_required
    p = thesis_as_built_parameters().replace(accumulator={"gas_volume": v})
    sc = bundled_scenario("pump-failure", 0.05).with_duration(1.0 + hold + 1.0)
    r = simulate(p, sc, limits=VerificationLimits(hold_time_min=hold))
    check = next(c for c in r.checks if c.name == "hold_time_after_pump_loss")
    assert check.passed is True, r.metrics["hold_time_after_pump_loss"]
    # the sizing is conservative (leakage taken at the highest hold pressure)
    assert r.metrics["hold_time_after_pump_loss"].value >= hold


def test_hydsize_check_rechecks_the_accumulator_volume(tmp_path) -> None:
    """A design written with [accumulator] hold_time is re-checked by `hydsize check`."""
    from importlib import resources

    req = tmp_path / "req.toml"
    text = resources.files("hydsize").joinpath("examples/thesis.toml").read_text("utf-8")
    req.write_text(text.replace('working_pressure = "75 bar"',
                                'working_pressure = "75 bar"\nhold_time = "0.2 s"')
                   + '\n[selection]\nservo_valve = "moog-760c262a"\n')
    design = tmp_path / "design.toml"
    r = runner.invoke(app, ["size", str(req), "-o", str(design)])
    assert r.exit_code in (0, 1), r.output
    r = runner.invoke(app, ["check", str(design), "--json"])
    assert r.exit_code in (0, 1), r.output
    checks = json.loads(r.stdout)["selection"]["accumulator"]["checks"]
    c = next(c for c in checks if c["name"] == "accumulator_volume")
    # the as-built valve's leakage: 0.129 L needed for 0.2 s (regression value), the
    # SM50P-0.38 has 0.38 L
    assert c["limit"] == pytest.approx(1.29e-4, rel=0.01) and c["passed"] is True


def test_precharge_at_the_hottest_gas_temperature_is_a_criterion() -> None:
    """HYDAC's p_0 ≤ 0.9·p_1 at the highest operating temperature (docs/catalog-sources.md
    §5).  The thesis's 67.5 bar gauge set at 20 °C is (68.51 bar abs × 373.15/293.15) −
    1.013 = 86.2 bar at 100 °C (by hand), above 0.9 × 75 bar: every accumulator fails, and
    the fix names the largest fraction, ((67.5 + 1.013) × 293.15/373.15 − 1.013)/75 =
    70.4 %; at exactly that fraction it passes.  With no envelope the rule is the 90 %
    band's upper end at the charging temperature (the thesis's 90 % passes)."""
    plain = select_design(thesis_requirements(), CATALOG).roles["accumulator"]
    assert plain.candidates[0].check("precharge_hot").passed is True
    hot_req = thesis_requirements(fluid_temperature_range=(233.15, 373.15))
    hot = select_design(hot_req, CATALOG).roles["accumulator"]
    c = hot.candidates[0].check("precharge_hot")
    p_sl = 101325.0
    by_hand = (67.5e5 + p_sl) * 373.15 / 293.15 - p_sl
    assert c.value == pytest.approx(by_hand, rel=1e-12) and c.limit == pytest.approx(67.5e5)
    assert c.value == pytest.approx(86.2e5, abs=0.05e5)
    assert c.passed is False and hot.chosen is None
    f_max = ((67.5e5 + p_sl) * 293.15 / 373.15 - p_sl) / 75e5
    assert f_max == pytest.approx(0.704, abs=5e-4)
    assert f"≤ {f_max:.1%}" in hot.diagnosis
    ok = select_design(thesis_requirements(fluid_temperature_range=(233.15, 373.15),
                                           accumulator_precharge_fraction=f_max), CATALOG)
    assert ok.roles["accumulator"].candidates[0].check("precharge_hot").passed is True
    # at altitude the ambient falls and the gauge pre-charge rises by as much
    high = select_design(thesis_requirements(altitude_range=(0.0, 10000.0)), CATALOG)
    ch = high.roles["accumulator"].candidates[0].check("precharge_hot")
    assert ch.value == pytest.approx(67.5e5 + p_sl - 26436.3, rel=1e-6)  # ISA 10 km
    assert ch.passed is False
