"""Circuit-level evidence (docs/model.md §3–§5): equilibria, conservation, convergence, linear limit.

Reference values name their source; values computed by hydsize itself are labelled
regression values.
"""

import math

import numpy as np
import pytest
from scipy import signal
from scipy.integrate import solve_ivp

from hydsize.errors import SimulationError
from hydsize.simulation import (
    Scenario,
    VerificationLimits,
    metrics,
    model,
    run,
    simulate,
    step_train,
    thesis_as_built_parameters,
)
from hydsize.simulation import states as S


@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


@pytest.fixture(scope="module")
def step_startup(params):
    return simulate(params, step_train(0.05), initial="startup",
                    limits=VerificationLimits.thesis())


@pytest.fixture(scope="module")
def step_eq(params):
    return simulate(params, step_train(0.05), initial="equilibrium")


def _equilibrium(p, x0=0.0):
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, x0, p.load.external_force)
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    return y, d, s, q


# --- static equilibria at rest (within 1 %) ---

def test_equilibrium_is_static(params):
    y, d, _s, _q = _equilibrium(params)
    scales = np.array(S.STATE_SCALES)
    assert np.all(np.abs(d[:S.V_COMP] / scales[:S.V_COMP]) < 1e-3)


def test_reservoir_pressure_ratio_eq_3_38(params):
    y, *_ = _equilibrium(params)
    # (3.38): p_T / p_S = A_S / A_T
    assert y[S.P_T] / y[S.P_S] == pytest.approx(1.9e-3 / 4.8e-2, rel=0.01)


def test_chamber_pressure_difference_carries_load(params):
    y, *_ = _equilibrium(params)
    # (3.5) at rest: p_A − p_B = F_L / A = 6880 N / 1.58e-3 m²
    assert y[S.P_A] - y[S.P_B] == pytest.approx(6880.0 / 1.58e-3, rel=0.01)


def test_pump_delivery_is_geometric_minus_leakage(params):
    y, _d, s, _q = _equilibrium(params)
    # (3.17), (3.22): delivery = D n − K_leak (p_out − p_in)
    expect = 9.5e-6 * 25.0 - params.pump.leakage_coefficient * (y[S.P_OUT] - y[S.P_IN])
    assert s[S.S_Q_PUMP] == pytest.approx(expect, rel=0.01)


@pytest.mark.parametrize("chamber", ["vented", "tank"])
def test_relief_cracks_at_k_x0_over_seat_area(params, chamber):
    # docs/model.md §3.5: p_crack = k x_0 / (π d²/4) = 70 bar.  Two pump speeds just above the
    # circuit's leakage open the poppet slightly; extrapolating the relief chamber pressure
    # to zero relief flow gives the cracking pressure — plus the tank pressure p_T when the
    # spring chamber drains to T (the default; RD 25710 p.9: the counter pressure at T adds).
    pts = []
    for n in (3.5, 4.5):  # D n = 3.3e-5 and 4.3e-5 m³/s
        y, _d, s, _q = _equilibrium(params.replace(pump={"speed": n},
                                                   relief_valve={"spring_chamber": chamber}))
        assert s[S.S_Q_RELIEF] > 0 and y[S.X_RV] > 0
        pts.append((s[S.S_Q_RELIEF], y[S.P_RV], y[S.P_T]))
    (q1, p1, t1), (q2, p2, t2) = pts
    p0 = p1 - q1 * (p2 - p1) / (q2 - q1)
    back = 0.0 if chamber == "vented" else 0.5 * (t1 + t2)
    assert p0 == pytest.approx(70e5 + back, rel=0.01)
    if chamber == "tank":
        assert back > 2.5e5  # ≈ 2.8 bar: the reservoir's p_S A_S/A_T


def test_accumulator_on_its_isentrope(params):
    y, _d, s, _q = _equilibrium(params)
    assert s[S.S_P_GAS] == pytest.approx(y[S.P_S], rel=1e-6)


# --- conservation ---

def test_volume_balance_residual(step_startup, step_eq):
    for r in (step_startup, step_eq):
        assert r.metrics["volume_balance_residual"].value < 1e-6
        assert r.metrics["circuit_fluid_volume"].value > 1e-3


def _short_run_with(rhs_mod, p, t_end=0.2):
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y0 = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    y0[S.E_INT] += 0.05 / p.controller.integral_gain  # kick the loop so flows change
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)

    def f(t, y):
        model.evaluate(t, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
        rhs_mod(y, d, s, q)
        return d.copy()

    sol = solve_ivp(f, (0.0, t_end), y0, method="Radau", rtol=1e-9, atol=1e-12 * np.array(
        S.STATE_SCALES) * 1e6)
    ys = sol.y.T
    resid = metrics.volume_balance(ys, model.geometric_volume(ys, q))
    return np.abs(resid).max() / model.geometric_volume(ys[:1], q)[0]


def test_volume_balance_can_fail_when_a_flow_is_booked_at_one_node(params):
    def unchanged(y, d, s, q):
        pass

    def pilot_only_at_s(y, d, s, q):
        # book the pilot leakage leaving S but forget to book it arriving at T
        v_t = s[S.S_V_T]
        dp = q[S.K_BETA] / v_t * s[S.S_Q_PILOT]
        d[S.P_T] -= dp
        d[S.V_COMP] -= v_t * dp / q[S.K_BETA]

    assert _short_run_with(unchanged, params) < 1e-6
    # the lost pilot flow (≈ 8e-6 m³/s × 0.2 s) is ~6e-4 of the circuit volume
    assert _short_run_with(pilot_only_at_s, params) > 1e-4


# --- numerics ---

def test_settling_time_converged_under_tighter_tolerances(params, step_startup):
    tight = simulate(params, step_train(0.05), initial="startup",
                     rtol=step_startup.solver.rtol / 10, atol=step_startup.solver.atol / 10)
    for a, b in zip(step_startup.settling_times, tight.settling_times, strict=True):
        assert a == pytest.approx(b, rel=0.01)
    assert step_startup.metrics["reservoir_pressure_mean"].value == pytest.approx(
        tight.metrics["reservoir_pressure_mean"].value, rel=1e-3)


#: Every metric a verdict reads (docs/simulation.md §7), peaks included.
VERDICT_METRICS = ("settling_time", "reservoir_pressure_max", "reservoir_pressure_min",
                   "pump_inlet_pressure_min", "pressure_min_abs", "chamber_pressure_max",
                   "system_pressure_max", "system_pressure_min", "reservoir_pressure_mean",
                   "system_pressure_mean")


def _convergence_cases():
    from hydsize.simulation import aileron
    from hydsize.simulation.parameters import with_fluid
    from hydsize.simulation.scenarios import bundled_scenario

    p = thesis_as_built_parameters()
    cold = with_fluid(p, "MIL-PRF-5606", 233.15).replace(lines={"suction_line_length": 1.0})
    comp = p.replace(pump={"control": "pressure-compensated", "compensator_setting": 75e5},
                     relief_valve={"cracking_pressure": 82.5e5})
    return {"step-equilibrium": (p, step_train(0.05), "equilibrium"),
            "step-startup": (p, step_train(0.05), "startup"),
            "aileron": (p, aileron(0.05, "window"), "equilibrium"),
            "cold-start-line": (cold, step_train(0.05), "equilibrium"),
            "compensated-pump": (comp, step_train(0.05), "startup"),
            **{n: (p, bundled_scenario(n, 0.05), "equilibrium")
               for n in ("pump-failure", "filter-clogging", "worn-valve")}}


#: Every metric a verdict of the failure scenarios reads, besides VERDICT_METRICS.
FAILURE_METRICS = ("hold_time_after_pump_loss", "accumulator_empty_time",
                   "accumulator_volume_min")


@pytest.mark.parametrize("case", list(_convergence_cases()))
def test_default_tolerance_converged_for_every_verdict_metric(case):
    """The default tolerance (rtol 1e-5, atol rtol/10) is chosen by this study (docs/
    simulation.md §5): every verdict metric of every bundled scenario and model variant within
    0.05 % of the run 1000 times tighter (the settling time of each step too); a near-empty
    accumulator volume within 0.5 %."""
    p, sc, init = _convergence_cases()[case]
    lim = VerificationLimits.thesis()
    r = simulate(p, sc, initial=init, limits=lim)
    assert r.solver.rtol == run.DEFAULT_RTOL and r.solver.atol == run.DEFAULT_RTOL / 10
    tight = simulate(p, sc, initial=init, limits=lim, rtol=run.DEFAULT_RTOL / 1000)
    assert tight.solver.nsteps > 5 * r.solver.nsteps  # the reference really is finer
    for key in VERDICT_METRICS + FAILURE_METRICS:
        a, b = r.metrics[key].value, tight.metrics[key].value
        if b is None or not math.isfinite(b):
            assert a is None or not math.isfinite(a), key
            continue
        if key == "accumulator_volume_min":  # empty after a pump stop: 1 mm³ absolute
            assert a == pytest.approx(b, rel=5e-3, abs=1e-9), key
        else:
            assert a == pytest.approx(b, rel=5e-4), key
    for a, b in zip(r.settling_times, tight.settling_times, strict=True):
        assert (a is None) == (b is None)
        if b is not None:
            assert a == pytest.approx(b, rel=5e-4)


def test_reservoir_numerical_damping_does_not_change_verdict_metrics(params, step_startup):
    """docs/model.md §3.8 / issue 8: the oil-column damping of the 2 kHz bootstrap mode is
    numerical; every verdict metric, peaks included, of the default (ζ = 0.05) is within 1 %
    of the run without it (ζ = 0: only the seal's own viscous friction damps the mode)."""
    r0 = simulate(params.replace(reservoir={"damping_ratio": 0.0}), step_train(0.05),
                  initial="startup")
    for key in VERDICT_METRICS:
        assert step_startup.metrics[key].value == pytest.approx(r0.metrics[key].value,
                                                                rel=0.01), key


def test_relief_poppet_damping_does_not_change_metrics(params, step_startup):
    # the poppet's damping ratio (0.7) is a choice too: halved and doubled
    for v in (0.35, 1.4):
        r = simulate(params.replace(relief_valve={"damping_ratio": v}), step_train(0.05),
                     initial="startup")
        for key in VERDICT_METRICS:
            assert r.metrics[key].value == pytest.approx(step_startup.metrics[key].value,
                                                         rel=0.01), key


NO_SEAL_FRICTION = {"friction_coefficient": 0.0, "viscous_friction": 0.0}


def test_reservoir_mean_is_the_area_ratio_within_the_friction_band(params, step_startup):
    """The seals (each at its own pressure, components/seal.py) hold the bootstrap piston:
    p_T may sit anywhere within p_S A_S/A_T ± F_S/A_T (force balance), F_S the seals'
    breakaway at the run's pressures; without friction it sits at (3.38)."""
    from hydsize.components.reservoir import seal_coulomb_force

    r0 = simulate(params.replace(reservoir_seals=NO_SEAL_FRICTION), step_train(0.05),
                  initial="startup")
    res, se = params.reservoir, params.reservoir_seals
    t = step_startup.time
    w = t >= 2.0
    p_s, p_t = step_startup.state("p_S")[w], step_startup.state("p_T")[w]
    band = se.breakaway_ratio * seal_coulomb_force(se, res, p_s.max(), p_t.max()) \
        / res.low_pressure_area  # ≈ 0.075 bar: 0.36 kN on 4.8e-2 m²
    assert 0.05e5 < band < 0.1e5
    w0 = r0.time >= 2.0
    dev0 = r0.state("p_T")[w0] - r0.state("p_S")[w0] * res.area_ratio
    assert np.max(np.abs(dev0)) < 0.1 * band
    mean = step_startup.metrics["reservoir_pressure_mean"].value
    static = step_startup.metrics["reservoir_pressure_static"].value
    assert abs(mean - static) <= band
    dev = p_t - p_s * res.area_ratio
    # the friction offsets the reservoir by most of its band ...
    assert np.max(np.abs(dev)) > 0.8 * band
    # ... and not beyond it, but for the first milliseconds after each step, while the piston
    # breaks away and accelerates (M_T ẍ_R)
    tw = t[w]
    settled = np.all([(tw < ts) | (tw > ts + 0.05) for ts in (2.0, 4.0, 6.0, 8.0)], axis=0)
    # (5 %: the viscous seal term and the residual piston acceleration)
    assert np.max(np.abs(dev[settled])) < 1.05 * band


def test_stuck_bootstrap_piston_does_not_creep(params):
    """After the last step (8 s) the seals hold the piston for 12 s: it moves less than a
    hundredth of the pre-sliding displacement and the seal force stays (the tanh-regularised
    law let it decay from −4.7 kN to −0.7 kN in 11 s, issue 19)."""
    r = simulate(params, step_train(0.05, duration=20.0))
    t, x, f = r.time, r.state("x_R"), r.signal("F_reservoir_seal")
    i, j = np.searchsorted(t, 9.0), len(t) - 1
    assert abs(x[j] - x[i]) < 0.01 * params.reservoir_seals.presliding_displacement
    assert abs(f[j] - f[i]) < 0.02 * abs(f[i])
    assert abs(f[i]) > 300.0  # held near breakaway: ≈ 0.36 kN


# --- the linear limit ---

def test_small_step_matches_linearised_loop(params):
    """A 1 mm step (no saturation) against the linear loop derived in docs/simulation.md.

    Valve flow gain about the operating point K_q = K_edge √Δp_e / U_nom with the edge drop
    Δp_e = (p_S − p_T − F_L/A)/2; plant ẋ = K_q U_c / A; spool (3.7); PI (3.7 of docs/model.md).
    Tolerance 3 % of the step: the linear model ignores oil compliance, leakage and friction.
    """
    step = 1e-3
    sc = Scenario("small", np.array([0.0, 0.2]), np.array([0.0, step]), None, 1.2,
                  "test", "piecewise_constant")
    # the linear loop holds p_T constant: no seal friction on the bootstrap piston here (with
    # it, the stuck piston lets p_T move by up to F_S/A_T ≈ 0.075 bar)
    params = params.replace(reservoir_seals=NO_SEAL_FRICTION)
    r = simulate(params, sc, initial="equilibrium")
    y0 = r.initial_state
    v = params.servo_valve
    dpe = 0.5 * (y0["p_S"] - y0["p_T"] - params.load.external_force / params.cylinder.piston_area)
    kq = v.edge_flow_coefficient * math.sqrt(dpe) / v.nominal_signal
    kv = kq / params.cylinder.piston_area
    w = 2 * math.pi * v.natural_frequency
    kp, ki = params.controller.proportional_gain, params.controller.integral_gain
    # open loop L = (K_P s + K_i)/s · ω²/(s² + 2ξωs + ω²) · K_v/s
    num = np.polymul([kp, ki], [w * w * kv])
    den = np.polymul([1, 0, 0], [1, 2 * v.damping_ratio * w, w * w])
    cl = signal.TransferFunction(num, np.polyadd(den, num))
    t_rel = np.linspace(0.0, 1.0, 2001)
    _, x_lin = signal.step(cl, T=t_rel)
    x_sim = np.interp(t_rel + 0.2, r.time, r.state("x_c")) - y0["x_c"]
    assert np.max(np.abs(x_sim - step * x_lin)) < 0.03 * step
    # and the linear settling time 3.9/(K_P K_v) (first-order limit) is reproduced within 3 %
    t_lin = math.log(50) / (kp * kv)
    assert r.settling_times[0] == pytest.approx(t_lin, rel=0.03)


# --- signs ---

def test_sign_conventions(params, step_eq):
    y, _d, _s, q = _equilibrium(params)
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    e = np.zeros(0)
    rt, rx = np.array([0.0]), np.array([0.0])
    yy = y.copy()
    yy[S.U_C] = 2.0  # positive spool signal: P→A, B→T
    model.evaluate(0.0, 0.0, yy, q, rt, rx, 0, e, e, d, s)
    assert s[S.S_Q_PA] > 0 and s[S.S_Q_BT] > 0 and d[S.P_A] > 0 and d[S.P_B] < 0
    yy = y.copy()
    yy[S.P_A] = yy[S.P_B] = 0.0  # no pressure: the load pushes the piston back
    model.evaluate(0.0, 0.0, yy, q, rt, rx, 0, e, e, d, s)
    assert d[S.V_C] < 0
    # in the run: extension follows a positive step and needs u > 0 against the load
    x = step_eq.state("x_c")
    assert x[np.searchsorted(step_eq.time, 3.9)] == pytest.approx(0.05, abs=1e-3)
    assert np.all(step_eq.signal("u_valve")[(step_eq.time > 3.5) & (step_eq.time < 4)] > 0)


def test_thesis_step_regression(step_startup):
    # regression values (hydsize itself, this model and these defaults), not thesis data.
    # Relief area law "seat", spring chamber drained to T (the defaults): p_S sits ≈ 3 bar
    # above the 77.5 bar of the vented valve.  Bootstrap seals each at its own pressure
    # (≈ 0.36 kN): the reservoir stays within 0.1–0.2 bar of its static 3.1 bar.
    r = step_startup
    assert r.metrics["settling_time"].value == pytest.approx(0.821, abs=0.005)
    assert r.metrics["reservoir_pressure_mean"].value == pytest.approx(3.082e5, rel=0.01)
    assert r.metrics["reservoir_pressure_max"].value == pytest.approx(3.203e5, rel=0.01)
    assert r.metrics["system_pressure_max"].value == pytest.approx(80.84e5, rel=0.005)
    # docs/model.md §2 item 6: the reservoir sits above the Parker 3810041's 2.75 bar — caught
    chk = {c.name: c for c in r.checks}
    assert chk["reservoir_pressure_rating"].passed is False
    assert chk["settling_time"].passed is True
    assert chk["chamber_pressure_rating"].passed is None  # no rating given: unknown
    assert r.passed is False
    assert r.metrics["reservoir_pressure_static"].value == pytest.approx(
        r.metrics["system_pressure_mean"].value * 1.9e-3 / 4.8e-2, rel=1e-9)


def test_thesis_area_law_reproduces_the_literal_model(params):
    # area_law "thesis", the vented spring chamber (3.26), no seal friction, the whole unit's
    # 19.2 kg and the thesis's orifice-law leakage (3.8) are the model before issue 8 (but for
    # the 1000 psi Moog rating, +0.7 % valve gain): the model reduces to its parent.
    # Regression values of that model (hydsize):
    # settling 0.781 s at 70 bar, 0.775 s at 1000 psi; reservoir mean 3.466 bar; p_S max
    # 91.6 bar (the 91.6 bar of docs/model.md §2 item 8); the reservoir peak is the 3.64 bar
    # issue 8 measured with a nearly undamped piston (ζ 0.004), not the 4.35 bar of the old
    # damper to ground (ζ 0.5): the oil-column damping adds no force in quasi-static motion.
    r = simulate(params.replace(relief_valve={"area_law": "thesis", "spring_chamber": "vented"},
                                reservoir={"piston_mass": 19.2},
                                reservoir_seals=NO_SEAL_FRICTION,
                                servo_valve={"internal_leakage_law": "orifice"}),
                 step_train(0.05), initial="startup")
    assert r.metrics["reservoir_pressure_max"].value == pytest.approx(3.64e5, rel=0.005)
    assert r.metrics["settling_time"].value == pytest.approx(0.775, abs=0.005)
    assert r.metrics["reservoir_pressure_mean"].value == pytest.approx(3.466e5, rel=0.005)
    assert r.metrics["system_pressure_max"].value == pytest.approx(91.6e5, rel=0.005)


def test_startup_builds_pressure_from_rest(step_startup):
    r = step_startup
    assert r.state("p_S")[0] == 0.0 and r.state("V_acc")[0] == 0.0
    assert r.state("p_S")[np.searchsorted(r.time, 1.9)] > 70e5
    assert r.metrics["metrics_window_start"].value == 2.0


# --- failures ---

def test_forced_solver_failure_names_time_and_state(params):
    with pytest.raises(SimulationError, match=r"failed at t = [0-9.e-]+ s: .*state \w+"):
        simulate(params, step_train(0.05), max_steps=20)


def test_absurd_state_is_named(params):
    with pytest.raises(SimulationError, match=r"failed at t = .* s: .*(p_A|p_B|x_c|v_c)"):
        simulate(params, step_train(0.05), initial="startup", load_force=1e11, duration=1.0)


def test_progress_and_json(params):
    seen = []
    r = simulate(params, step_train(0.05), duration=1.0, progress=seen.append)
    assert seen and seen[-1] == pytest.approx(1.0) and all(np.diff(seen) >= 0)
    j = r.to_json()
    assert set(j) == {"metrics", "checks", "passed", "solver", "scenario", "initial",
                      "relief_valve"}
    for key in ("settling_time", "steady_state_error", "reservoir_pressure_mean",
                "reservoir_pressure_min", "reservoir_pressure_max", "reservoir_pressure_static",
                "system_pressure_mean", "system_pressure_min", "system_pressure_max",
                "pump_inlet_pressure_min", "volume_balance_residual"):
        assert set(j["metrics"][key]) >= {"value", "unit"}, key
    assert isinstance(j["metrics"]["settling_times"], list)
    assert {"method", "rtol", "nfev", "wall_time"} <= set(j["solver"])
    with pytest.raises(KeyError, match="unknown state"):
        r.state("p_X")


# --- scenarios through the simulator ---

def test_load_column_and_load_override(params, tmp_path):
    from hydsize.simulation import load_scenario_csv

    f = tmp_path / "ref.csv"
    f.write_text("time [s],position [mm],load [kN]\n0,0,0\n1,0,0\n")
    r = simulate(params, load_scenario_csv(f))
    dp = r.state("p_A") - r.state("p_B")
    assert abs(dp[-1]) < 0.01 * 6880.0 / 1.58e-3  # no load: no pressure difference
    r = simulate(params, load_scenario_csv(f), load_force=3000.0)
    assert (r.state("p_A") - r.state("p_B"))[-1] == pytest.approx(3000.0 / 1.58e-3, rel=0.01)
    assert r.signal("F_L")[-1] == 3000.0


def test_aileron_window_has_no_steps_and_unknown_settling(params):
    from hydsize.simulation import aileron

    r = simulate(params, aileron(0.05, "window"), limits=VerificationLimits.thesis())
    chk = {c.name: c for c in r.checks}
    assert r.settling_times == [] and chk["settling_time"].passed is None
    # regression values (hydsize): the loop follows the profile within a few mm RMS
    assert r.metrics["tracking_error_rms"].value < 5e-3
    assert r.metrics["volume_balance_residual"].value < 1e-6


def test_polynomial_friction_option(params):
    r = simulate(params.replace(cylinder={"friction_model": 1.0}), step_train(0.05))
    # regression value (hydsize): the thesis polynomial adds ≈1.5 kN of Coulomb-like friction,
    # so the extension step settles later than with viscous friction (0.73 s; relief law
    # "seat", spring chamber to T, p_S ≈ 80 bar)
    assert r.metrics["settling_time"].value == pytest.approx(0.924, abs=0.01)
    assert r.metrics["volume_balance_residual"].value < 1e-6


def test_startup_state_is_consistent(params):
    # stated startup state: at rest, the load carried by the oil trapped in A, poppet seated
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(params, startup=True, load_force=6880.0)
    y = run.startup_state(params, q, arr, 0.0, 6880.0)
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    assert d[S.V_C] == pytest.approx(0.0, abs=1e-9)  # piston force balance
    assert d[S.V_RV] == pytest.approx(0.0, abs=1e-6)  # poppet pressed into its seat
    # reservoir at rest with no pressure force; only the oil-column damper sees the valve's
    # leakage into T (B_R V_T/(β A_T) ṗ_T ≈ 4 N, against ≈ 0.1 kN of seal preload)
    assert y[S.P_T] == 0.0 and y[S.P_S] == 0.0 and y[S.V_R] == 0.0
    assert abs(d[S.V_R]) * params.reservoir.piston_mass < 10.0
    assert s[S.S_Q_GEO] == 0.0  # pump not yet turning
