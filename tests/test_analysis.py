"""Linear analysis (docs/analysis.md): textbook loops, hand calculations, and the nonlinear
model against its own linearisation.

Textbook values are derived in the docstrings (closed forms, Ogata *Modern Control
Engineering* 5th ed. §5-3, §7-6); values computed by hydsize itself are labelled regression.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize.analysis import analyze_circuit, compute_modes, linearize
from hydsize.analysis.frequency import (
    bandwidth,
    dc_gain,
    frequency_response,
    stability_margins,
    step_info,
    step_response,
)
from hydsize.errors import SimulationError
from hydsize.simulation import states as S
from hydsize.simulation import thesis_as_built_parameters
from hydsize.sizing import hydraulic_natural_frequency

W = np.logspace(-3, 4, 3000)


def _ss(num_gain: float, den: list[float]):
    """Controllable canonical form of K / (s^n + a_(n-1) s^(n-1) + ... + a_0)."""
    n = len(den) - 1
    a = np.zeros((n, n))
    a[:-1, 1:] = np.eye(n - 1)
    a[-1, :] = -np.array(den[:0:-1], dtype=float) / den[0]
    b = np.zeros(n)
    b[-1] = 1.0
    c = np.zeros(n)
    c[0] = num_gain / den[0]
    return a, b, c


def _loop(a, b, c):
    return lambda w: frequency_response(a, b, c, w)


# --- textbook loops -------------------------------------------------------------------------

def test_margins_type1_second_order():
    """L = 1/(s(s+1)): |L| = 1 at ω⁴ + ω² = 1, ω_gc = √((√5−1)/2) = 0.786 rad/s,
    PM = 180° − 90° − atan(ω_gc) = 51.83°; the phase never reaches −180°: GM = ∞."""
    m = stability_margins(_loop(*_ss(1.0, [1, 1, 0])), W)
    wgc = math.sqrt((math.sqrt(5) - 1) / 2)
    assert m.gain_crossover == pytest.approx(wgc, rel=1e-8)
    assert m.phase_margin_deg == pytest.approx(90 - math.degrees(math.atan(wgc)), abs=1e-6)
    assert math.isinf(m.gain_margin) and math.isnan(m.phase_crossover)


@settings(max_examples=20, deadline=None)
@given(k=st.floats(0.1, 100.0), a=st.floats(0.1, 10.0))
def test_margins_type1_property(k, a):
    """L = K/(s(s+a)) for any K, a: ω_gc² = (√(a⁴ + 4K²) − a²)/2, PM = 90° − atan(ω_gc/a)."""
    m = stability_margins(_loop(*_ss(k, [1, a, 0])), np.logspace(-3, 3, 400))
    wgc = math.sqrt((math.sqrt(a**4 + 4 * k**2) - a**2) / 2)
    assert m.gain_crossover == pytest.approx(wgc, rel=1e-7)
    assert m.phase_margin_deg == pytest.approx(90 - math.degrees(math.atan(wgc / a)), abs=1e-5)


def test_margins_third_order_hand_calculation():
    """L = 10/(s(s+1)(s+5)): jω(jω+1)(jω+5) = −6ω² + jω(5 − ω²), real at ω_pc = √5 where
    |den| = 30, so GM = 30/10 = 3 (9.54 dB)."""
    m = stability_margins(_loop(*_ss(10.0, [1, 6, 5, 0])), W)
    assert m.phase_crossover == pytest.approx(math.sqrt(5), rel=1e-8)
    assert m.gain_margin == pytest.approx(3.0, rel=1e-8)
    assert m.gain_margin_db == pytest.approx(20 * math.log10(3), rel=1e-8)
    assert 0 < m.phase_margin_deg < 90


def test_margins_first_order():
    """L = K/(s+a), K = 10, a = 1: |L| = 1 at ω_gc = √(K² − a²), PM = 180° − atan(ω_gc/a)."""
    m = stability_margins(_loop(*_ss(10.0, [1, 1])), W)
    wgc = math.sqrt(99.0)
    assert m.gain_crossover == pytest.approx(wgc, rel=1e-8)
    assert m.phase_margin_deg == pytest.approx(180 - math.degrees(math.atan(wgc)), abs=1e-6)
    assert math.isinf(m.gain_margin)


def test_bandwidth_first_and_second_order():
    """−3 dB is |T|² = 10^(−0.3) = 1/k.  First order a/(s+a): ω_bw = a √(k − 1) (≈ a: the
    half-power point).  Second order ω_n²/(s² + 2ζω_n s + ω_n²): with u = (ω/ω_n)²,
    (1 − u)² + 4ζ²u = k, u = 1 − 2ζ² + √((1 − 2ζ²)² + k − 1) (Ogata §7-6 with k = 2);
    ζ = 0.5, ω_n = 10 → 12.70 rad/s."""
    k = 10.0 ** 0.3
    a, b, c = _ss(3.0, [1, 3])
    assert bandwidth(_loop(a, b, c), dc_gain(a, b, c), W) == pytest.approx(
        3.0 * math.sqrt(k - 1), rel=1e-8)
    z, wn = 0.5, 10.0
    a, b, c = _ss(wn**2, [1, 2 * z * wn, wn**2])
    expect = wn * math.sqrt(1 - 2 * z**2 + math.sqrt((1 - 2 * z**2) ** 2 + k - 1))
    assert bandwidth(_loop(a, b, c), dc_gain(a, b, c), W) == pytest.approx(expect, rel=1e-8)


def test_step_info_first_and_second_order():
    """First order 1/(τs+1): rise 10–90 % = τ ln 9, 2 % settling = τ ln 50.  Second order
    ζ = 0.5: overshoot exp(−πζ/√(1−ζ²)) = 16.30 %, peak time π/(ω_n√(1−ζ²))."""
    a, b, c = _ss(2.0, [1, 2])  # τ = 0.5 s
    t, y = step_response(a, b, c, 5.0, n=50001)
    info = step_info(t, y, dc_gain(a, b, c))
    assert info["RiseTime"] == pytest.approx(0.5 * math.log(9), rel=1e-4)
    assert info["SettlingTime"] == pytest.approx(0.5 * math.log(50), rel=1e-4)
    assert info["Overshoot"] == 0.0
    z, wn = 0.5, 10.0
    a, b, c = _ss(wn**2, [1, 2 * z * wn, wn**2])
    t, y = step_response(a, b, c, 3.0, n=30001)
    info = step_info(t, y, 1.0)
    assert info["Overshoot"] == pytest.approx(100 * math.exp(-math.pi * z / math.sqrt(1 - z**2)),
                                              rel=1e-4)
    assert info["PeakTime"] == pytest.approx(math.pi / (wn * math.sqrt(1 - z**2)), rel=1e-3)


def test_python_control_agrees_when_installed():
    """python-control (optional, not a dependency) gives the same margins and bandwidth."""
    control = pytest.importorskip("control")
    a, b, c = _ss(10.0, [1, 6, 5, 0])
    gm, pm, wpc, wgc = control.margin(control.ss(a, b[:, None], c[None, :], 0))
    m = stability_margins(_loop(a, b, c), W)
    assert m.gain_margin == pytest.approx(gm, rel=1e-6)
    assert m.phase_margin_deg == pytest.approx(pm, rel=1e-6)
    z, wn = 0.5, 10.0
    a, b, c = _ss(wn**2, [1, 2 * z * wn, wn**2])
    bw = control.bandwidth(control.ss(a, b[:, None], c[None, :], 0))
    assert bandwidth(_loop(a, b, c), dc_gain(a, b, c), W) == pytest.approx(bw, rel=1e-6)


# --- the circuit ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


@pytest.fixture(scope="module")
def lin(params):
    return linearize(params)


def test_jacobian_converged_and_hand_entries(lin, params):
    """The finite-difference Jacobian reproduces entries known by hand: ẋ_c = v_c, and
    M v̇_c = (p_A − p_B) A − … (3.1) gives ∂v̇_c/∂p_A = A/M = −∂v̇_c/∂p_B."""
    assert lin.jacobian.converged
    i = {n: k for k, n in enumerate(lin.state_names)}
    area, mass = params.cylinder.piston_area, params.cylinder.moving_mass
    assert lin.a[i["x_c"], i["v_c"]] == pytest.approx(1.0, rel=1e-8)
    assert lin.a[i["v_c"], i["p_A"]] == pytest.approx(area / mass, rel=1e-6)
    assert lin.a[i["v_c"], i["p_B"]] == pytest.approx(-area / mass, rel=1e-6)
    assert "V_comp" not in lin.state_names  # bookkeeping, nothing depends on it
    # closing the opened loop gives back the closed loop
    np.testing.assert_allclose(lin.a_open + np.outer(lin.b_cmd, lin.c_cmd), lin.a,
                               rtol=1e-12, atol=1e-12 * np.abs(lin.a).max())


def test_opened_loop_is_controller_times_plant(lin, params):
    """With the PI law U_n = K_P e + K_i ∫e (thesis §5.1.1), the loop opened at the controller
    output is L(s) = (K_P + K_i/s) P(s), P the valve command → position transfer."""
    kp, ki = params.controller.proportional_gain, params.controller.integral_gain
    w = np.array([0.3, 3.0, 30.0, 300.0, 3000.0])
    L = frequency_response(*lin.scaled("open"), w)
    P = frequency_response(*lin.scaled("plant"), w)
    np.testing.assert_allclose(L, (kp + ki / (1j * w)) * P, rtol=1e-6)


def test_jacobian_converges_with_smaller_steps(params):
    """A 10× smaller first step changes the eigenvalues of interest by < 0.1 %."""
    p = params
    lin = linearize(p)
    fine = linearize(p, first_step=1e-5)
    m1 = {m.name: m.frequency for m in compute_modes(lin.scaled()[0], lin.state_names)}
    m2 = {m.name: m.frequency for m in compute_modes(fine.scaled()[0], fine.state_names)}
    for name in ("cylinder hydraulic mode (ω_h)", "bootstrap piston on its oil column",
                 "servo-valve spool", "position-loop pole"):
        assert m2[name] == pytest.approx(m1[name], rel=1e-3)


def test_modes_of_the_thesis_design_are_named(params):
    """Every component the issue names appears.  The bootstrap piston on its oil column: the
    seals hold it elastically at rest (components/seal.py: ż = v below breakaway), so the
    small-signal model sees the piston pair's mass on the oil columns and the seals' contact
    stiffness, √((β A_T²/V_T + β A_S²/V_S + σ_0)/M_T): with the estimated 2.19 kg ≈ 5.8 kHz
    (hand calculation; the pump's suction chamber, coupled through its port, lowers it a
    little: within 15 %).  (Issue 12's '~2 kHz' was the whole unit's 19.2 kg.)"""
    lin = linearize(params)
    modes = compute_modes(lin.scaled()[0], lin.state_names)
    names = {m.name: m for m in modes}
    for want in ("bootstrap piston on its oil column", "cylinder hydraulic mode (ω_h)",
                 "servo-valve spool", "relief poppet", "accumulator", "position-loop pole"):
        assert want in names, f"{want} missing from {list(names)}"
    boot = names["bootstrap piston on its oil column"]
    r, b = params.reservoir, params.fluid.bulk_modulus
    x0 = r.initial_fill * r.stroke
    v_t = params.lines.return_volume + r.dead_volume_low + r.low_pressure_area * x0
    v_s = params.lines.supply_volume + r.dead_volume_high + r.high_pressure_area * (r.stroke - x0)
    from hydsize.simulation.model import pack_parameters

    q = pack_parameters(params, startup=False, load_force=0.0)
    k = b * r.low_pressure_area**2 / v_t + b * r.high_pressure_area**2 / v_s + q[S.K_R_SIGMA0]
    hand = math.sqrt(k / r.piston_mass) / (2 * math.pi)
    assert 5.0e3 < hand < 6.5e3
    assert boot.frequency_hz == pytest.approx(hand, rel=0.15)
    assert {"v_R", "p_T"} <= set(boot.states)
    assert sum(modes[0].states.values()) <= 1.0 + 1e-9
    assert all(m.stable or m.frequency == 0 for m in modes)


def test_cylinder_mode_matches_omega_h_with_stiff_supply(params):
    """No line and (almost) no dead volume, negligible friction and leakage, a large
    accumulator holding p_S: the cylinder mode is √(βA²(1/V_A + 1/V_B)/M), which at
    mid-stroke (V_A = V_B = A L/2) is the sizing's ω_h = √(4βA²/(V_t M)), V_t = A L.
    Tolerance 0.2 %: what the valve's flow-pressure coefficient and the spool still add."""
    p = params.replace(lines={"cylinder_line_volume": 0.0},
                       cylinder={"dead_volume": 1e-9, "viscous_friction": 1.0},
                       accumulator={"gas_volume": 0.05},
                       servo_valve={"internal_leakage_coefficient": 0.0})
    lin = linearize(p)
    cyl = next(m for m in compute_modes(lin.scaled()[0], lin.state_names)
               if m.name.startswith("cylinder hydraulic"))
    c = p.cylinder
    wh = hydraulic_natural_frequency(p.fluid.bulk_modulus, c.piston_area,
                                     c.piston_area * c.stroke, c.moving_mass)
    assert cyl.frequency == pytest.approx(wh, rel=2e-3)


@pytest.fixture(scope="module")
def small_step(params):
    return analyze_circuit(params, omega_n=6.0, step=1e-5)


def test_small_signal_step_matches_nonlinear(small_step):
    """A 10 µm step: the nonlinear model follows its linearisation to 0.1 % of the step at
    every instant of the 2 s hold, and the step metrics agree to 0.5 %.  (Small enough that
    the pressure transients stay in the linear range of every friction law.)"""
    r = small_step
    y_lin = np.interp(r.step_nonlinear_time, r.step_time, r.step_linear_response)
    err = np.max(np.abs(r.step_nonlinear_response - y_lin)) / r.step_size
    assert err < 1e-3
    for key in ("RiseTime", "SettlingTime"):
        assert r.step_nonlinear[key] == pytest.approx(r.step_linear[key], rel=5e-3)


def test_checks_and_json(small_step):
    r = small_step
    d = r.to_json()
    for key in ("equilibrium", "modes", "bandwidth", "gain_margin", "phase_margin", "crossover",
                "checks", "passed"):
        assert key in d
    assert {"frequency", "damping", "states"} <= set(d["modes"][0])
    names = [c["name"] for c in d["checks"]]
    assert names[:5] == ["closed_loop_stable", "gain_margin", "phase_margin", "bandwidth",
                         "hydraulic_mode"]
    assert d["passed"] == all(c["passed"] is not False for c in d["checks"])
    assert r.dc_gain == pytest.approx(1.0, rel=1e-6)  # integral action: no static error
    assert r.bandwidth > 0 and r.margins.phase_margin > 0


@pytest.mark.filterwarnings("ignore:overflow:RuntimeWarning")  # inside control's ss→tf
def test_circuit_margins_agree_with_python_control(small_step):
    """The circuit's opened loop and closed loop through python-control (when installed)."""
    control = pytest.importorskip("control")
    lin = small_step.linearization
    ao, bo, co = lin.scaled("open")
    gm, pm, wpc, wgc = control.margin(control.ss(ao, bo[:, None], co[None, :], 0))
    m = small_step.margins
    assert m.gain_margin == pytest.approx(gm, rel=1e-6)
    assert m.phase_margin_deg == pytest.approx(pm, rel=1e-6)
    assert (m.phase_crossover, m.gain_crossover) == pytest.approx((wpc, wgc), rel=1e-6)
    a, b, c = lin.scaled("closed")
    assert small_step.bandwidth == pytest.approx(
        control.bandwidth(control.ss(a, b[:, None], c[None, :], 0)), rel=1e-4)


def test_no_equilibrium_says_why_and_what_to_change(params):
    """A load the cylinder cannot hold at the relief setting (≈ 10 × its force)."""
    f = 10 * params.cylinder.piston_area * params.relief_valve.cracking_pressure
    with pytest.raises(SimulationError, match="cannot linearise.*relief setting"):
        linearize(params, load_force=f)


def test_states_named_not_indexed():
    """The analysis follows STATE_NAMES: every state of the model is either kept or dropped
    with a reason (a new state added to the model cannot vanish silently)."""
    lin = linearize(thesis_as_built_parameters())
    dropped = [d.split(" ")[0] for d in lin.dropped]
    assert sorted(lin.state_names + tuple(dropped)) == sorted(S.STATE_NAMES)
