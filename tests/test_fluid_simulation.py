"""Fluid temperature and the suction line in the simulated circuit: hand calculations of
the line loss and of the leakage scaling, a −40 °C cold start, volume balance."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from hydsize.simulation import model, run, simulate
from hydsize.simulation import states as S
from hydsize.simulation.parameters import thesis_as_built_parameters, with_fluid
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.scenarios import step_train

K = 273.15


def _equilibrium(p):
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    return y, d, s


@pytest.fixture(scope="module")
def base():
    return thesis_as_built_parameters()


def test_suction_line_lowers_the_pump_inlet_by_the_hagen_poiseuille_loss(base):
    """1 m of 12 mm bore, 46 mm²/s, 850 kg/m³, pump suction q ≈ 14 L/min: laminar
    (Re ≈ 540), Δp = 128 μ L q / (π D⁴) ≈ 0.18 bar; the reservoir pressure (set by p_S
    A_S/A_T) does not move, so p_in falls by exactly the line loss."""
    y0, d0, s0 = _equilibrium(base)
    with_line = base.replace(lines={"suction_line_length": 1.0})
    y1, d1, s1 = _equilibrium(with_line)
    scales = np.array(S.STATE_SCALES)
    assert np.all(np.abs(d1[:S.V_COMP] / scales[:S.V_COMP]) < 1e-3)  # still static
    q = s1[S.S_Q_SUCTION]
    mu = 850.0 * 4.6e-5
    hand = 128 * mu * 1.0 * q / (math.pi * 0.012**4)
    assert 0.17e5 < hand < 0.19e5
    assert y1[S.P_T] == pytest.approx(y0[S.P_T], rel=1e-4)
    assert y0[S.P_IN] - y1[S.P_IN] == pytest.approx(hand, rel=1e-3)


def test_cold_oil_scales_the_leakages_by_the_viscosity_ratio(base):
    """MIL-PRF-5606 at −40 °C (495 mm²/s) against the 46 mm²/s reference: each laminar
    leakage coefficient (the spool's, the pump's) × 46/495 = 0.0929; the pilot's orifice law
    unchanged (issue 19); the pump leakage flow at the same pressures too."""
    cold = with_fluid(base, "MIL-PRF-5606", -40 + K)
    q_ref = model.pack_parameters(base, startup=False, load_force=0.0)
    q_cold = model.pack_parameters(cold, startup=False, load_force=0.0)
    for slot in (S.K_K_LEAK_LAM, S.K_PUMP_KLEAK):
        assert q_cold[slot] / q_ref[slot] == pytest.approx(46.0 / 495.0, rel=1e-12)
    assert q_cold[S.K_K_PILOT] == q_ref[S.K_K_PILOT]
    assert q_cold[S.K_K_LEAK] == q_ref[S.K_K_LEAK] == 0.0  # no orifice-law spool leakage
    _, _, s_ref = _equilibrium(base)
    y, _, s = _equilibrium(cold)
    k_leak = base.pump.leakage_coefficient * 46.0 / 495.0
    assert s[S.S_Q_LEAK] == pytest.approx(k_leak * (y[S.P_OUT] - y[S.P_IN]), rel=1e-12)


def test_cold_start_at_minus_40_c_hand_calculation_of_the_inlet(base):
    """MIL-PRF-5606 at −40 °C (ν 495 mm²/s, ρ 912 kg/m³) through 1 m of 12 mm: still
    laminar (Re ≈ 50), Δp_line = 128 ρν L q/(π D⁴) ≈ 2.1 bar, about 10.8 × 1.07 the warm
    loss; the pump inlet (absolute) = p_T − Δp_port − Δp_line + ambient."""
    cold = with_fluid(base, "MIL-PRF-5606", -40 + K).replace(lines={"suction_line_length": 1.0})
    y, d, s = _equilibrium(cold)
    q = s[S.S_Q_SUCTION]
    rho, nu = cold.fluid.density, cold.fluid.kinematic_viscosity
    assert rho == pytest.approx(912.1, rel=1e-3) and nu == pytest.approx(495e-6)
    dp_line = 128 * rho * nu * 1.0 * q / (math.pi * 0.012**4)
    assert 2.0e5 < dp_line < 2.2e5
    c = cold.fluid.discharge_coefficient * cold.pump.suction_port_area * math.sqrt(2 / rho)
    # the port drop (≈ 0.01 bar) lies in the regularised region of s(Δp) (p_tr = 0.1 bar):
    # invert q = c Δp/(Δp² + p_tr²)^¼
    p_tr = cold.numerics.transition_pressure
    dp_port = brentq(lambda x: c * x / (x * x + p_tr * p_tr) ** 0.25 - q, 0.0, 1e5)
    assert dp_port < 0.02e5
    assert y[S.P_T] - y[S.P_IN] == pytest.approx(dp_line + dp_port, rel=1e-4)


def test_cold_start_volume_balance_and_verdict(base):
    """−40 °C with a 1 m suction line: volume balance still ≤ 1e-6 from a start-up (and
    from the equilibrium); over a step from the pressurised equilibrium the pump inlet
    minimum falls below the warm one by at least the steady line loss (≈ 2.1 bar), and the
    verdict against the A10VO's 0.8 bar absolute is the comparison of that minimum.  (From
    a cold start-up the inlet goes sub-atmospheric before the reservoir is pressurised,
    warm or cold: the check reports it.)"""
    warm = base
    cold = with_fluid(base, "MIL-PRF-5606", -40 + K).replace(lines={"suction_line_length": 1.0})
    lim = VerificationLimits.thesis()
    rs = simulate(cold, step_train(0.05), initial="startup", duration=2.0, limits=lim)
    rw = simulate(warm, step_train(0.05), duration=2.0, limits=lim)
    rc = simulate(cold, step_train(0.05), duration=2.0, limits=lim)
    for r in (rs, rw, rc):
        assert r.metrics["volume_balance_residual"].value < 1e-6
    p_w = rw.metrics["pump_inlet_pressure_min"].value
    p_c = rc.metrics["pump_inlet_pressure_min"].value
    assert p_c < p_w - 2.0e5
    check = next(c for c in rc.checks if c.name == "pump_inlet_pressure")
    assert check.passed == (p_c >= 0.8e5)
