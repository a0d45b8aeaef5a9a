"""Differential (single-rod) cylinders in the circuit model (docs/model.md §3.1, §2 (D.1)–(D.8)).

Evidence: the model's steady states equal the hand calculations (D.1)–(D.4) in both
directions, for a symmetric spool and a spool matched to the area ratio; the fluid-volume
balance closes with the rod's volume difference, which the bootstrap reservoir takes up;
a differential cylinder with φ → 1 reduces to the double-rod cylinder (the parent model).
Hand-calculation inputs are the thesis's circuit (thesis_as_built_parameters) with the
cylinder's bore area 1.5 × the thesis annulus and φ = 2: illustrative values, not data.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydsize import sizing
from hydsize.analysis.linear import linearize
from hydsize.analysis.modes import compute_modes
from hydsize.components.cylinder import chamber_pressures_at_rest
from hydsize.simulation import (
    Scenario,
    VerificationLimits,
    model,
    run,
    simulate,
    step_train,
    thesis_as_built_parameters,
)
from hydsize.simulation import states as S

AREA_A = 1.5 * 1.58e-3  # [m²] full bore of the illustrative differential cylinder
PHI = 2.0


def differential(phi: float = PHI, **sections):  # type: ignore[no-untyped-def]
    p = thesis_as_built_parameters()
    cyl = {"piston_area": AREA_A, "area_ratio": phi} | sections.pop("cylinder", {})
    return p.replace(cylinder=cyl, **sections)


def _rhs(p, y: np.ndarray, t: float = 1.0) -> np.ndarray:  # type: ignore[no-untyped-def]
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    model.evaluate(t, t, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    return d


# --- (D.1): chamber pressures at rest ------------------------------------------------------

@pytest.mark.parametrize("flow_ratio", [1.0, PHI])
def test_equilibrium_chamber_pressures_at_rest_match_d1(flow_ratio: float) -> None:
    """At the pressurised hold, p_A + p_B = p_S + p_T and p_A A_A − p_B A_B = F_L (D.1): by
    hand from the equilibrium's own p_S and p_T, for a symmetric and a matched spool."""
    p = differential(servo_valve={"flow_ratio": flow_ratio})
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    p_a, p_b = chamber_pressures_at_rest(y[S.P_S], y[S.P_T], 6880.0, AREA_A, AREA_A / PHI)
    assert y[S.P_A] == pytest.approx(p_a, rel=1e-6)
    assert y[S.P_B] == pytest.approx(p_b, rel=1e-6)
    # hand numbers for 70 bar, p_T = 0, F_L = 6880 N: p_A = (6880 + 70e5·1.185e-3)/3.555e-3
    assert chamber_pressures_at_rest(70e5, 0.0, 6880.0, AREA_A, AREA_A / 2) == pytest.approx(
        ((6880 + 70e5 * 1.185e-3) / 3.555e-3, 70e5 - (6880 + 70e5 * 1.185e-3) / 3.555e-3))


# --- (D.2)–(D.3): steady motion in both directions --------------------------------------------

@pytest.mark.parametrize("flow_ratio", [1.0, PHI])
@pytest.mark.parametrize("direction", [+1, -1])
def test_steady_motion_at_full_opening_matches_d2_d3(direction: int, flow_ratio: float) -> None:
    """Valve fully open, piston at the hand-calculated speed (D.3) with the chamber pressures
    of (D.2): the model's accelerations and pressure rates vanish.  Leakage off and a tiny
    orifice transition pressure so that the hand calculation's √Δp law holds."""
    p = differential(servo_valve={"flow_ratio": flow_ratio, "internal_leakage_coefficient": 0.0,
                                  "pilot_leakage_coefficient": 0.0},
                     numerics={"transition_pressure": 1.0})
    area_a, area_b = AREA_A, AREA_A / PHI
    edges = p.servo_valve.edge_coefficients(p.fluid.kinematic_viscosity)
    k_a, k_b = edges.edge_a, edges.edge_b
    p_s, p_t, load, b = 70e5, 2.8e5, 6880.0, p.cylinder.viscous_friction
    a_in, a_out, k_in, ratio = ((area_a, area_b, k_a, flow_ratio) if direction > 0
                                else (area_b, area_a, k_b, 1.0 / flow_ratio))
    f_motion = load if direction > 0 else -load  # the load aids retraction
    v = 0.0
    for _ in range(60):  # (D.2)–(D.3) with the friction B·v, by fixed point
        dp_in = sizing.meter_in_pressure_drop(p_s, p_t, f_motion + b * v, a_in, a_out, ratio)
        v = sizing.steady_velocity(k_in, 1.0, dp_in, a_in)
    dp_out = sizing.meter_out_pressure_drop(dp_in, a_in, a_out, ratio)
    y = np.zeros(S.N_STATES)
    y[S.V_C] = direction * v
    y[S.U_C] = direction * p.servo_valve.nominal_signal
    y[S.P_S], y[S.P_T] = p_s, p_t
    if direction > 0:
        y[S.P_A], y[S.P_B] = p_s - dp_in, p_t + dp_out
    else:
        y[S.P_B], y[S.P_A] = p_s - dp_in, p_t + dp_out
    d = _rhs(p, y)
    force_scale = p_s * area_a
    assert abs(d[S.V_C]) * p.cylinder.moving_mass < 1e-9 * force_scale
    # each chamber's net inflow vs its swept volume: rates relative to β A v / V
    for row, area in ((S.P_A, area_a), (S.P_B, area_b)):  # vs the swept term β A v / V
        assert abs(d[row]) < 1e-6 * p.fluid.bulk_modulus * area * v / 1e-4
    # hand numbers (symmetric spool, extension): Δp_A = (p_S A_A − p_T A_B − F)/(A_A(1 + 1/φ³))
    if direction > 0 and flow_ratio == 1.0:
        f = load + b * v
        assert dp_in == pytest.approx((p_s * area_a - p_t * area_b - f) / (area_a * (1 + 1 / 8)))


def test_reversal_pressure_jump_d4() -> None:
    """(D.4): a symmetric spool on a φ = 2 cylinder makes p_A jump by
    p_T + φ²Δp_B,ret − (p_S − Δp_A,ext) on reversal; a matched spool (r = φ) and a
    double-rod cylinder do not (both sides then give (D.1))."""
    p_s, p_t, f = 70e5, 2.8e5, 6880.0
    a, b = AREA_A, AREA_A / PHI
    dp_a = (p_s * a - p_t * b - f) / (a + b / 4)  # (D.2), extension, r = 1
    dp_b = (p_s * b - p_t * a + f) / (b + 4 * a)  # (D.2), retraction, load aiding
    hand = p_t + 4 * dp_b - (p_s - dp_a)
    assert sizing.reversal_pressure_jump(p_s, p_t, f, -f, a, b) == pytest.approx(hand)
    # by hand: out p_A = 70 − 35.2 = 34.8 bar, in p_A = 2.8 + 4 × 13.6 = 57.2 bar: +22.4 bar
    assert hand == pytest.approx(22.4e5, rel=1e-3)
    assert sizing.reversal_pressure_jump(p_s, p_t, f, -f, a, b, PHI) == pytest.approx(0.0,
                                                                                     abs=1e-6)
    assert sizing.reversal_pressure_jump(p_s, p_t, f, -f, a, a) == pytest.approx(0.0, abs=1e-6)


def test_simulated_reversal_shows_the_jump_with_a_symmetric_spool_only() -> None:
    """A slow triangle reference (10 mm/s out and back): p_A on the way out and on the way in,
    0.5 s each side of the turn, differs by (D.4) (friction B·v included) with a symmetric
    spool; with the matched spool the difference is the friction's alone.  The valve's
    internal leakage is cut to 1e-11 m³/(s·√Pa) (from 3.63e-9): at 10 mm/s the thesis
    valve's leakage would be a quarter of the metered flow, which (D.2) leaves out."""
    t = np.array([0.0, 1.0, 3.0, 5.0, 6.0])
    x = np.array([0.0, 0.0, 0.02, 0.0, 0.0])
    sc = Scenario("triangle", t, x, None, 6.0, "test: slow triangle", "linear")
    out = {}
    for r in (1.0, PHI):
        p = differential(servo_valve={"flow_ratio": r, "internal_leakage_coefficient": 1e-11},
                         controller={"proportional_gain": 2000.0})
        res = simulate(p, sc, initial="equilibrium")
        pa = np.interp([2.5, 3.5], res.time, res.state("p_A"))
        ps = np.interp([2.5, 3.5], res.time, res.state("p_S"))
        pt = np.interp([2.5, 3.5], res.time, res.state("p_T"))
        bv = p.cylinder.viscous_friction * 0.01
        hand = sizing.reversal_pressure_jump(ps.mean(), pt.mean(), 6880.0 + bv, -6880.0 + bv,
                                             AREA_A, AREA_A / PHI, r)
        out[r] = (pa[1] - pa[0], hand)
    jump, hand = out[1.0]
    assert jump == pytest.approx(hand, rel=0.05)
    jump_m, hand_m = out[PHI]
    assert abs(jump_m) < 0.05 * abs(jump) and abs(hand_m) < 0.05 * abs(hand)


# --- conservation and the reservoir -----------------------------------------------------------

@pytest.fixture(scope="module")
def diff_step():  # type: ignore[no-untyped-def]
    return simulate(differential(), step_train(0.05), initial="equilibrium",
                    limits=VerificationLimits.thesis())


def test_volume_balance_with_the_differential_volume(diff_step) -> None:  # type: ignore[no-untyped-def]
    """≤ 1e-6 of the circuit's fluid volume although the cylinder's oil content changes by
    (A_A − A_B)·x_st = 1.185e-3 m² × 0.05 m = 59 cm³ on each step."""
    assert diff_step.metrics["volume_balance_residual"].value <= 1e-6


def test_bootstrap_reservoir_takes_up_the_rod_volume(diff_step) -> None:  # type: ignore[no-untyped-def]
    """Between the hold at mid-stroke (t = 1.9 s) and the hold at +x_st (3.9 s) the cylinder
    holds (A_A − A_B)·Δx_c more oil: the bootstrap piston gives it up, (A_T − A_S)·Δx_R,
    with the accumulator's change and the oil's compression (≈ 2 %) the rest."""
    p = differential()
    ts = [1.9, 3.9]
    x_c = np.interp(ts, diff_step.time, diff_step.state("x_c"))
    x_r = np.interp(ts, diff_step.time, diff_step.state("x_R"))
    v_acc = np.interp(ts, diff_step.time, diff_step.state("V_acc"))
    r = p.reservoir
    taken = (r.low_pressure_area - r.high_pressure_area) * -(x_r[1] - x_r[0]) - (v_acc[1] - v_acc[0])
    need = (AREA_A - AREA_A / PHI) * (x_c[1] - x_c[0])
    assert need == pytest.approx(5.9e-5, rel=0.02)
    assert taken == pytest.approx(need, rel=0.05)
    assert next(c for c in diff_step.checks if c.name == "reservoir_no_stop").passed is True


def test_matched_spool_with_laminar_leakage_conserves_volume() -> None:
    """A spool matched to the area ratio (r = φ) with the default laminar spool leakage
    (issue 19) split 2r/(1+r) : 2/(1+r) between its A and B edges: the four leakage
    coefficients are packed as the split says (by hand: K_lam = K_vin/√Δp_test · ν_ref/ν of
    the symmetric valve, total kept), and the fluid-volume balance of the step train closes
    to 1e-6 while the differential volume moves 59 cm³ on each step."""
    p = differential(servo_valve={"flow_ratio": PHI})
    v = p.servo_valve
    assert v.internal_leakage_law == 0.0  # "laminar", the default
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    k_lam = 3.63e-9 / math.sqrt(21e6) * 46e-6 / p.fluid.kinematic_viscosity
    assert q[S.K_K_LEAK] == q[S.K_K_LEAK_B] == 0.0  # no orifice-law leakage
    assert q[S.K_K_LEAK_LAM] == pytest.approx(2 * PHI / (1 + PHI) * k_lam, rel=1e-12)
    assert q[S.K_K_LEAK_LAM_B] == pytest.approx(2 / (1 + PHI) * k_lam, rel=1e-12)
    assert q[S.K_K_EDGE_B] == pytest.approx(q[S.K_K_EDGE] / PHI, rel=1e-12)
    res = simulate(p, step_train(0.05), initial="equilibrium",
                   limits=VerificationLimits.thesis())
    assert res.metrics["volume_balance_residual"].value <= 1e-6
    # at the hold before the first step, the leakage flows in and out of each chamber
    # balance (ṗ = 0, v = 0): q_PA = q_AT and q_PB = q_BT
    i = int(np.searchsorted(res.time, 1.9))
    for a, b in (("q_PA", "q_AT"), ("q_PB", "q_BT")):
        assert res.signal(a)[i] == pytest.approx(res.signal(b)[i], rel=1e-3, abs=1e-9)


# --- the parent model ------------------------------------------------------------------------

def test_area_ratio_one_reduces_to_the_double_rod_cylinder() -> None:
    """φ = 1 + 1e-9 (a single-rod cylinder whose rod tends to nothing): the same run as the
    double-rod cylinder of equal area, every verdict metric to 1e-4 (a 1e-9 change of the
    model moves the adaptive solver's steps: differences at its rtol = 1e-5 remain)."""
    a = simulate(differential(phi=1.0), step_train(0.05), initial="equilibrium")
    b = simulate(differential(phi=1.0 + 1e-9), step_train(0.05), initial="equilibrium")
    for name in ("settling_time", "reservoir_pressure_max", "system_pressure_min",
                 "chamber_pressure_max", "pump_inlet_pressure_min", "reservoir_position_min"):
        assert b.metrics[name].value == pytest.approx(a.metrics[name].value, rel=1e-4), name


# --- the linearisation -----------------------------------------------------------------------

def test_linearised_cylinder_mode_matches_the_chamber_stiffness() -> None:
    """`hydsize analyze` linearises a differential cylinder: its hydraulic mode at mid-stroke
    is √(k_h/M) of (D.6) with both chambers' volumes (dead and line volumes included) within
    10 % (the valve and leakage shift it a little)."""
    p = differential()
    lin = linearize(p, position=0.0)
    cyl = next(m for m in compute_modes(lin.a, lin.state_names)
               if m.name.startswith("cylinder hydraulic"))
    c, ln = p.cylinder, p.lines
    v0 = c.dead_volume + ln.cylinder_line_volume
    va = v0 + c.piston_area * c.stroke / 2
    vb = v0 + c.rod_side_area * c.stroke / 2
    k_h = sizing.hydraulic_stiffness(p.fluid.bulk_modulus, c.piston_area, c.rod_side_area, va, vb)
    assert cyl.frequency == pytest.approx(math.sqrt(k_h / c.moving_mass), rel=0.10)
