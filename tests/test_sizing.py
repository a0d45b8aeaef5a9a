"""Sizing engine against the thesis's worked example (docs/model.md §2, thesis ch. 4).

Reference values are the thesis's and are checked only at the precision the thesis
prints them (2–3 significant figures).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize import sizing
from hydsize.errors import SizingError
from hydsize.requirements import Requirements


def thesis_requirements(**overrides: float) -> Requirements:
    """The thesis's design inputs (docs/model.md §2 'Inputs', thesis ch. 4)."""
    base = dict(
        max_step=0.05, settling_time=1.0, stroke=0.5, moving_mass=13.1, load_force=6880.0,
        viscous_friction=1000.0, supply_pressure=70e5, pump_speed=1500 / 60, flow_margin=0.35,
        reservoir_pressure=2.8e5, accumulator_precharge_fraction=0.9,
        accumulator_working_pressure=75e5,
    )
    base.update(overrides)
    return Requirements(**base)  # type: ignore[arg-type]


# Thesis chain (docs/model.md §2 table, "thesis example" column) with the CGT3 50/22 annulus.
# The thesis prints A = 1.58e-3 m² but its q = 10.55 L/min needs the unrounded annulus
# π/4 (50² − 22²) mm² = 1.5834e-3 m² (1.58e-3 × 0.111 would give 10.52 L/min).
THESIS_AREA = math.pi / 4 * (0.050**2 - 0.022**2)
PSI_1000 = 1000 * 6894.757  # Moog rates servo valves at 1000 psi total valve drop [Pa]


def test_thesis_chain_at_thesis_precision() -> None:
    s = sizing.size_system(thesis_requirements(), cylinder_area=THESIS_AREA)
    assert s.omega_n == pytest.approx(6.0, rel=1e-12)  # (4.1) 6 rad/s
    assert s.v_max == pytest.approx(0.111, abs=0.0005)  # (4.2) 0.111 m/s
    assert s.p_load == pytest.approx(4.67e6, abs=0.005e6)  # (4.3) 4.67 MPa
    assert s.area_required == pytest.approx(1.50e-3, abs=0.005e-3)  # (4.4) 1.50e-3 m²
    assert s.flow_required == pytest.approx(1.76e-4, abs=0.005e-4)  # (4.5) 1.76e-4 m³/s
    assert s.flow_required * 60e3 == pytest.approx(10.55, abs=0.05)  # 10.55 L/min
    assert s.p_load_vmax == pytest.approx(4.42e6, abs=0.005e6)  # (4.6) 4.42 MPa
    assert s.dp_valve == pytest.approx(2.58e6, abs=0.005e6)  # (4.7) 2.58 MPa
    assert s.kv_required == pytest.approx(1.1e-7, abs=0.05e-7)  # (4.8) 1.1e-7
    assert s.kv_min == pytest.approx(0.55e-7, abs=0.005e-7)  # (4.9) 0.55e-7
    assert s.kv_max == pytest.approx(2.2e-7, abs=0.05e-7)  # (4.9) 2.2e-7
    assert s.area_ratio == pytest.approx(0.04, abs=0.0005)  # (3.38) 0.04
    assert s.accumulator_precharge == pytest.approx(67.5e5, rel=1e-12)  # 0.9 × 75 bar


def test_thesis_pump_setting() -> None:
    """Thesis: 9.5 cm³ at 1500 rpm = 14.25 L/min covers 10.55 L/min with a 35 % margin."""
    s = sizing.size_system(thesis_requirements(), cylinder_area=THESIS_AREA)
    assert s.pump_flow * 60e3 == pytest.approx(10.55 * 1.35, abs=0.07)  # 14.2 L/min
    assert s.pump_displacement * 1e6 <= 9.5  # the thesis's 9.5 cm³ setting suffices
    assert s.pump_displacement * 1e6 == pytest.approx(9.5, abs=0.05)


@pytest.mark.parametrize(
    ("gpm", "kv_table", "digits"),
    [(1, 2.40e-8, 0.5), (2.5, 6.01e-8, 0.5), (5, 1.20e-7, 0.5), (10, 2.40e-7, 0.5), (15, 3.61e-7, 1)],
)
def test_moog_table_4_3_kv(gpm: float, kv_table: float, digits: float) -> None:
    """Thesis Table 4.3 (1 gpm = 6.309e-5 m³/s).  The table's values follow from Moog's
    rating drop of 1000 psi = 6.895 MPa (the "7 MPa"/"70 bar" of the text is that rounded;
    at exactly 7 MPa 10 gpm would give 2.38e-7).  Checked at the table's 3 figures (15 gpm
    computes to 3.604e-7, printed 3.61e-7: tolerance one unit in the last printed digit)."""
    kv = sizing.catalog_flow_coefficient(gpm * 6.309e-5, PSI_1000)
    last_digit = 10 ** (math.floor(math.log10(kv_table)) - 2)
    assert kv == pytest.approx(kv_table, abs=digits * last_digit)


def test_thesis_band_accepts_5_gpm_rejects_10_gpm() -> None:
    """docs/model.md §2: 5 gpm passes (4.9); 10 gpm fails (the thesis used it anyway)."""
    s = sizing.size_system(thesis_requirements(), cylinder_area=THESIS_AREA)
    kv5 = sizing.catalog_flow_coefficient(5 * 6.309e-5, PSI_1000)
    kv10 = sizing.catalog_flow_coefficient(10 * 6.309e-5, PSI_1000)
    assert s.kv_min <= kv5 <= s.kv_max
    assert not (s.kv_min <= kv10 <= s.kv_max)


def test_second_case_by_hand() -> None:
    """A case of our own, computed by hand (not from the source):

    t_s = 0.5 s → ω_n = 6/0.5 = 12 rad/s;  x_st = 20 mm → v_max = 0.37·0.02·12 = 0.0888 m/s;
    p_S = 210 bar → p_L = 140 bar;  A_e = (500·0.0888 + 2000)/14e6 = 2044.4/14e6 = 1.4603e-4 m²;
    A = 2.0e-4 m²: q = 1.776e-5 m³/s;  p_L,vmax = 2044.4/2e-4 = 10.222 MPa;
    Δp_T = 21 − 10.222 = 10.778 MPa;  K_v = 1.776e-5/√10.778e6 = 1.776e-5/3283.0 = 5.410e-9;
    band 2.705e-9 … 1.082e-8;  p_T 3.5 bar → A_ratio = 3.5/210 = 0.016667.
    """
    req = thesis_requirements(
        settling_time=0.5, max_step=0.02, supply_pressure=210e5, load_force=2000.0,
        viscous_friction=500.0, reservoir_pressure=3.5e5,
    )
    s = sizing.size_system(req, cylinder_area=2.0e-4)
    assert s.omega_n == pytest.approx(12.0, rel=1e-9)
    assert s.v_max == pytest.approx(0.0888, rel=1e-9)
    assert s.p_load == pytest.approx(14e6, rel=1e-9)
    assert s.area_required == pytest.approx(1.4603e-4, rel=1e-4)
    assert s.flow_required == pytest.approx(1.776e-5, rel=1e-9)
    assert s.p_load_vmax == pytest.approx(10.222e6, rel=1e-9)
    assert s.dp_valve == pytest.approx(10.778e6, rel=1e-9)
    assert s.kv_required == pytest.approx(5.410e-9, rel=1e-3)
    assert (s.kv_min, s.kv_max) == pytest.approx((2.705e-9, 1.082e-8), rel=1e-3)
    assert s.area_ratio == pytest.approx(0.016667, rel=1e-4)


def test_hydraulic_natural_frequency_formula() -> None:
    """ω_h = √(4βA²/(V_t M)); hand check with β = 1.4e9, A = 1.58e-3, V_t = A·0.5, M = 13.1:
    4·1.4e9·(1.58e-3)² / (7.9e-4·13.1) = 13979.8…/0.010349 = 1.3508e6 → ω_h = 1162.2 rad/s
    (a hand calculation, not a source value)."""
    w = sizing.hydraulic_natural_frequency(1.4e9, 1.58e-3, 1.58e-3 * 0.5, 13.1)
    assert w == pytest.approx(1162.2, rel=1e-4)


def test_area_too_small_is_a_sizing_error() -> None:
    with pytest.raises(SizingError, match=r"no pressure is left for the valve.*4\.4"):
        sizing.size_system(thesis_requirements(), cylinder_area=0.9e-3)


def test_sizing_uses_required_area_without_a_cylinder() -> None:
    s = sizing.size_system(thesis_requirements())
    assert s.cylinder_area == s.area_required
    # with A = A_e the load pressure at v_max is exactly p_L = 2/3 p_S (4.3)/(4.6)
    assert s.p_load_vmax == pytest.approx(s.p_load, rel=1e-12)


requirement_values = st.fixed_dictionaries({
    "settling_time": st.floats(0.01, 50.0),
    "max_step": st.floats(1e-3, 0.2),
    "load_force": st.floats(1.0, 1e6),
    "viscous_friction": st.floats(0.0, 1e5),
    "supply_pressure": st.floats(1e6, 5e7),
    "reservoir_pressure": st.floats(1e4, 1e6),
})


@settings(max_examples=200, deadline=None)
@given(requirement_values)
def test_outputs_finite_and_positive_over_valid_domain(v: dict[str, float]) -> None:
    req = thesis_requirements(**v)
    s = sizing.size_system(req, cylinder_area=sizing.size_required_area(req) * 1.2)
    for name, value in s.as_dict().items():
        if name in sizing.SIZING_SIGNED:  # a load aiding retraction gives p_L,ret < 0
            assert math.isfinite(value), name
        elif name in sizing.SIZING_MAY_BE_ZERO:
            # 0 when the pump covers the motion and no hold time is required, or for the
            # differential-cylinder values of a double-rod one
            assert math.isfinite(value) and value >= 0, name
        else:
            assert math.isfinite(value) and value > 0, name


@settings(max_examples=100, deadline=None)
@given(requirement_values, st.floats(1.0, 1e5))
def test_area_grows_with_load(v: dict[str, float], extra: float) -> None:
    a1 = sizing.size_required_area(thesis_requirements(**v))
    a2 = sizing.size_required_area(thesis_requirements(**{**v, "load_force": v["load_force"] + extra}))
    assert a2 > a1


@settings(max_examples=100, deadline=None)
@given(st.floats(0.01, 50.0), st.floats(1.01, 10.0))
def test_natural_frequency_falls_with_settling_time(ts: float, factor: float) -> None:
    assert sizing.natural_frequency(ts * factor) < sizing.natural_frequency(ts)


@settings(max_examples=100, deadline=None)
@given(requirement_values)
def test_kv_band_brackets_required(v: dict[str, float]) -> None:
    req = thesis_requirements(**v)
    s = sizing.size_system(req, cylinder_area=sizing.size_required_area(req) * 1.5)
    assert s.kv_min < s.kv_required < s.kv_max
    assert s.kv_max / s.kv_min == pytest.approx(4.0)


# --- differential (single-rod) cylinders: docs/model.md §2 (D.1)–(D.9) ------------------------

def differential_requirements(**overrides: object) -> Requirements:
    return thesis_requirements(cylinder_type="differential", **overrides)  # type: ignore[arg-type]


SHARED = ("area_required", "flow_required", "p_load_vmax", "dp_valve", "kv_required", "kv_min",
          "kv_max", "omega_h", "pump_flow", "accumulator_volume_required",
          "chamber_pressure_a_rest", "chamber_pressure_b_rest", "kv_required_matched")


def test_area_ratio_one_reduces_to_the_double_rod_sizing() -> None:
    """The physics parent test: a differential cylinder of area ratio φ = 1 + 1e-9 gives the
    thesis chain (4.1)–(4.9) and its ω_h: (D.5) → (4.8), (D.8) → √(4βA²/(V_t M))."""
    sym = sizing.size_system(thesis_requirements(), cylinder_area=THESIS_AREA)
    diff = sizing.size_system(differential_requirements(), cylinder_area=THESIS_AREA,
                              rod_side_area=THESIS_AREA / (1 + 1e-9))
    for name in SHARED:
        assert getattr(diff, name) == pytest.approx(getattr(sym, name), rel=1e-7), name
    assert diff.reversal_pressure_jump == pytest.approx(0.0, abs=1e-2)
    assert diff.omega_h_position == pytest.approx(0.0, abs=1e-9)


def test_differential_valve_coefficients_by_hand() -> None:
    """(D.5), φ = 2, p_T neglected as in (4.7): a symmetric spool extending needs
    K_v = q_A √((1 + 1/φ³)/2)/√(p_S − p_L) = 0.75 × (4.8), retracting with the load's help
    K_v = q_B √((1 + φ³)/2)/√(p_S − p_L,ret); a matched spool (r = φ) extending
    q_A √((1 + 1/φ)/2)/√(p_S − p_L), retracting r·q_B √((1 + φ)/2)/√(p_S − p_L,ret)."""
    a_a = 2.4e-3
    req = differential_requirements()
    s = sizing.size_system(req, cylinder_area=a_a, rod_side_area=a_a / 2)
    v = s.v_max
    q_a, q_b = a_a * v, a_a / 2 * v
    pl = (1000.0 * v + 6880.0) / a_a
    pl_ret = (1000.0 * v - 6880.0) / (a_a / 2)
    assert s.p_load_vmax == pytest.approx(pl) and s.p_load_vmax_retraction == pytest.approx(pl_ret)
    ext = q_a * math.sqrt((1 + 1 / 8) / 2) / math.sqrt(70e5 - pl)
    ret = q_b * math.sqrt((1 + 8) / 2) / math.sqrt(70e5 - pl_ret)
    assert s.kv_required_extension == pytest.approx(ext)
    assert s.kv_required_retraction == pytest.approx(ret)
    assert s.kv_required == pytest.approx(max(ext, ret))
    assert ext == pytest.approx(0.75 * q_a / math.sqrt(70e5 - pl))  # √(9/16) of (4.8)
    m_ext = q_a * math.sqrt((1 + 1 / 2) / 2) / math.sqrt(70e5 - pl)
    m_ret = 2 * q_b * math.sqrt((1 + 2) / 2) / math.sqrt(70e5 - pl_ret)
    assert s.kv_required_matched == pytest.approx(max(m_ext, m_ret))


def test_retraction_side_area_d9() -> None:
    """(D.9): with a retraction load F_R the annulus needs (B v_max + F_R)/p_L; with the load
    aiding (F_R = −F_L) the friction alone, here less than nothing: 0."""
    s = sizing.size_system(differential_requirements(retraction_force=3000.0),
                           cylinder_area=2.4e-3, rod_side_area=1.2e-3)
    assert s.rod_side_area_required == pytest.approx((1000.0 * s.v_max + 3000.0) / s.p_load)
    aided = sizing.size_system(differential_requirements(), cylinder_area=2.4e-3,
                               rod_side_area=1.2e-3)
    assert aided.rod_side_area_required == 0.0
    assert aided.differential_volume == pytest.approx(1.2e-3 * 0.5)  # (A_A − A_B)·L


@settings(max_examples=50, deadline=None)
@given(st.floats(1.05, 5.0), st.floats(0.05, 2.0), st.floats(0.0, 1e-4), st.floats(0.0, 1e-4))
def test_worst_position_is_the_minimum_of_the_stiffness(phi: float, stroke: float, v0a: float,
                                                        v0b: float) -> None:
    """(D.7)–(D.8): x* minimises k_h (D.6) over the stroke (checked on a fine grid), and
    without dead volumes ω_h,min = √(β(√A_A + √A_B)²/(L M)) at L/2 + x* = √φ L/(1 + √φ)."""
    a_a, beta, m = 2e-3, 1.4e9, 20.0
    a_b = a_a / phi
    w, x = sizing.hydraulic_natural_frequency_min(beta, a_a, a_b, stroke, m, v0a, v0b)
    grid = np.linspace(-stroke / 2, stroke / 2, 2001)
    k = [sizing.hydraulic_stiffness(beta, a_a, a_b, v0a + a_a * (stroke / 2 + g),
                                    v0b + a_b * (stroke / 2 - g)) for g in grid
         if v0a + a_a * (stroke / 2 + g) > 1e-9 and v0b + a_b * (stroke / 2 - g) > 1e-9]
    assert w**2 * m <= min(k) * (1 + 1e-9)
    if v0a == 0.0 and v0b == 0.0:
        w0, x0 = sizing.hydraulic_natural_frequency_min(beta, a_a, a_b, stroke, m)
        assert w0 == pytest.approx(math.sqrt(beta * (math.sqrt(a_a) + math.sqrt(a_b))**2
                                             / (stroke * m)))
        assert stroke / 2 + x0 == pytest.approx(math.sqrt(phi) * stroke / (1 + math.sqrt(phi)))
