"""Assemble, solve and measure: :func:`simulate` (docs/model.md §3–§5)."""

from __future__ import annotations

import hashlib
import math
import time as _time
from collections import OrderedDict
from collections.abc import Callable
from typing import Literal

import numpy as np

from hydsize.components.accumulator import fluid_volume_at, reference_state
from hydsize.components.cylinder import chamber_pressures_at_rest
from hydsize.components.pump import CONTROL_COMPENSATED
from hydsize.errors import SimulationError
from hydsize.roots import solve_root
from hydsize.simulation import metrics as _metrics
from hydsize.simulation import model
from hydsize.simulation.events import breakpoints, check_applicable
from hydsize.simulation.parameters import CircuitParameters
from hydsize.simulation.result import SimulationResult, SolverInfo, VerificationLimits
from hydsize.simulation.runtime import compile_seconds, compiled
from hydsize.simulation.scenarios import STEP, Scenario
from hydsize.simulation.solver import (
    JACOBIAN_ANALYTIC,
    JACOBIAN_FD,
    METHOD,
    METHOD_FD,
    STATUS_ABSURD,
    STATUS_BUFFER_FULL,
    STATUS_DONE,
    STATUS_MAX_STEPS,
    STATUS_STEP_TOO_SMALL,
    evaluate_with_jacobian,
    integrate,
)
from hydsize.simulation.states import (
    DU_C,
    E_INT,
    EPS_PUMP,
    K_ACC_P0,
    K_ACC_VGREF,
    K_KP,
    K_RV_K,
    K_RV_X0,
    K_SEAT_K,
    N_STATES,
    N_WORK,
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    STATE_NAMES,
    STATE_SCALES,
    STATE_UNITS,
    U_C,
    V_ACC,
    V_C,
    V_R,
    V_RV,
    X_C,
    X_R,
    X_RV,
)

#: Default relative tolerance.  hydsize choice from a convergence study (docs/simulation.md
#: §5): every verdict metric of every bundled scenario within 0.02 % of the run at 1e-8
#: (the accumulator's minimum after a pump stop, a near-empty volume, within 0.2 %); a test
#: keeps it so.
DEFAULT_RTOL = 1e-5
#: Absolute tolerance per relative tolerance: atol = rtol / 10 unless given, relative to each
#: state's nominal scale (states.STATE_SCALES).
ATOL_PER_RTOL = 0.1
#: Largest step [s] (hydsize choice: 10 ms keeps plots and band crossings resolved).
DEFAULT_MAX_STEP = 1e-2
DEFAULT_MAX_STEPS = 5_000_000
_CHUNKS = 40
_BUFFER = 100_000


class ScenarioArrays:
    """A scenario's reference, load and breakpoints as the flat float64 arrays the compiled
    model reads (``rt``, ``rx``, ``kind``, ``lt``, ``lf``, ``tstops``); used by
    :func:`simulate` and by the linear analysis, which evaluates the same model."""

    def __init__(self, scenario: Scenario, duration: float, load_override: float | None):
        self.rt = np.ascontiguousarray(scenario.time, dtype=float)
        self.rx = np.ascontiguousarray(scenario.position, dtype=float)
        self.kind = model.PIECEWISE_CONSTANT if scenario.interpolation == STEP else model.LINEAR
        if scenario.load_force is not None and load_override is None:
            self.lt = self.rt.copy()
            self.lf = np.ascontiguousarray(scenario.load_force, dtype=float)
        else:
            self.lt = np.zeros(0)
            self.lf = np.zeros(0)
        # breakpoints the solver must not step over: every sample of the reference (steps
        # of a piecewise-constant one, kinks of a linear one) and of the load column
        stops = (set(self.rt.tolist()) | set(self.lt.tolist())
                 | set(breakpoints(scenario.events)))
        self.tstops = np.array(sorted(t for t in stops if 0.0 < t < duration))


def startup_state(p: CircuitParameters, q: np.ndarray, arr: ScenarioArrays, x0: float,
                  load0: float) -> np.ndarray:
    """At rest, pump about to start (stated consistent state, docs/simulation.md).

    All gauge pressures 0 except the cylinder chamber that carries the load (oil trapped by
    the closed-centre valve: p_A = F_L/A_A for F_L > 0, p_B = −F_L/A_B for F_L < 0); cylinder at
    the reference, accumulator empty, poppet pressed into its seat by the spring preload,
    bootstrap piston at ``reservoir.initial_fill``.
    """
    y = np.zeros(N_STATES)
    y[X_C] = x0
    if load0 >= 0:
        y[P_A] = load0 / p.cylinder.piston_area
    else:
        y[P_B] = -load0 / p.cylinder.rod_side_area
    y[X_R] = p.reservoir.initial_fill * p.reservoir.stroke
    y[X_RV] = -q[K_RV_K] * q[K_RV_X0] / (q[K_SEAT_K] + q[K_RV_K])  # seat force = spring force
    y[EPS_PUMP] = 1.0  # a compensated pump starts at full displacement
    return y


_FREE = [X_C, V_C, P_A, P_B, U_C, DU_C, E_INT, P_S, P_T, V_R, V_ACC, P_RV, X_RV, V_RV, P_IN,
         P_OUT, EPS_PUMP]
_EQS = [X_C, V_C, P_A, P_B, U_C, DU_C, E_INT, P_S, X_R, V_R, V_ACC, P_RV, X_RV, V_RV, P_IN,
        P_OUT, EPS_PUMP]


#: Equilibria solved in this process, newest last (:func:`equilibrium_state`): at most
#: :data:`EQUILIBRIUM_CACHE_SIZE`, keyed by everything the solve reads (issue 23 item 4).
_EQUILIBRIA: OrderedDict[bytes, tuple[np.ndarray, float, float]] = OrderedDict()
#: How many equilibria a process keeps (hydsize choice: a design's gain search and its
#: scenarios, for every design of a search wave, with room to spare; 64 × 31 floats).
EQUILIBRIUM_CACHE_SIZE = 64


def equilibrium_state(p: CircuitParameters, q: np.ndarray, arr: ScenarioArrays, x0: float,
                      load0: float) -> np.ndarray:
    """Pressurised static equilibrium at the initial reference (docs/simulation.md).

    Solves f(y) = 0 by Newton's method (scipy's MINPACK hybrd if Newton fails; see
    :mod:`hydsize.roots`) for every state except x_R (held at
    ``reservoir.initial_fill``: the circuit's fluid content) and V_comp; the node balance of T
    is dropped because it is implied by the others and conservation.  Start: relief poppet
    passing the whole pump flow, p_T = p_S A_S/A_T, chamber pressures carrying F_L at rest
    (:func:`hydsize.components.cylinder.chamber_pressures_at_rest`), accumulator on its
    isotherm at p_S.

    The accumulator's gas has been charged slowly to the equilibrium's p_S: its state is on
    the isotherm there, and the gas law's reference state in ``q`` (``states.K_ACC_P0``,
    ``K_ACC_VGREF``) is moved to it, in place, so that the run's quick changes follow the
    adiabat through it (components/accumulator.py, the one gas law).  The seals' contact
    deflection z_R starts relaxed (0): p_T = p_S A_S/A_T holds exactly.

    **Reuse between candidates** (issue 23 item 4).  With an integral gain K_i ≠ 0 the
    equilibrium does not depend on the proportional gain: ∫e's balance makes the error
    e = 0, so K_P·e vanishes from the controller's output (3.7) and K_i·∫e alone holds the
    spool at its null.  The search's gain bisection simulates one circuit at up to
    :data:`hydsize.search.controller.MAX_SIMULATIONS` gains; it solves the equilibrium once.
    The solve is made with K_P = 0 whenever K_i ≠ 0, and the result is kept per process
    (:data:`EQUILIBRIUM_CACHE_SIZE`) under a key of everything the solve reads — the
    parameter vector with K_P set to 0, the starting guess and the scenario's arrays — so
    the state returned is the same bit for bit whichever gain asked first, cached or not.
    It is accepted for the caller's K_P only if its residuals with that K_P are as small as
    the solve's tolerance; else the equilibrium is solved with the caller's K_P (not kept).
    With K_i = 0 the error e = u/K_P depends on K_P, which then stays in the key.
    """
    amb = p.load.ambient_pressure
    rv = p.relief_valve
    f = p.fluid
    ki = p.controller.integral_gain
    free = list(_FREE)
    eqs = list(_EQS)
    if ki == 0.0:
        free.remove(E_INT)
        eqs.remove(E_INT)
    compensated = p.pump.control == CONTROL_COMPENSATED
    if not compensated:  # ε stays 1: not an unknown
        free.remove(EPS_PUMP)
        eqs.remove(EPS_PUMP)
    # relief static force balance for the guess: poppet at rest passing the pump flow
    q_pump = p.pump.displacement * p.pump.speed
    from hydsize.components.relief_valve import static_opening, static_state
    from hydsize.errors import ParameterError

    cd = f.discharge_coefficient
    try:
        x_rv = static_opening(rv, q_pump, cd, f.density)
        p_s = static_state(rv, x_rv, cd, f.density)[0]
    except ParameterError:  # the poppet cannot pass the pump flow: start half-open
        x_rv = 0.1 * rv.seat_diameter
        p_s = rv.cracking_pressure
    eps0 = 1.0
    if compensated:  # relief shut; the compensator holds p_S a little into its band
        pu = p.pump
        x_rv = -q[K_RV_K] * q[K_RV_X0] / (q[K_SEAT_K] + q[K_RV_K])
        eps0 = 0.1
        p_s = pu.compensator_setting + 0.5 * pu.compensator_band
    p_t = p_s * p.reservoir.area_ratio
    y = np.zeros(N_STATES)
    y[X_C] = x0
    y[P_A], y[P_B] = chamber_pressures_at_rest(p_s, p_t, load0, p.cylinder.piston_area,
                                               p.cylinder.rod_side_area)
    y[P_S] = p_s
    y[P_T] = p_t
    y[P_RV] = p_s
    y[X_RV] = x_rv
    y[P_IN] = p_t
    y[P_OUT] = p_s
    y[V_ACC] = fluid_volume_at(p_s, p.accumulator, amb)
    y[X_R] = p.reservoir.initial_fill * p.reservoir.stroke
    y[EPS_PUMP] = eps0
    precharge = p.accumulator.precharge_at_gas_temperature
    gas_volume = p.accumulator.gas_volume
    solve_q = q.copy()
    if ki != 0.0:
        solve_q[K_KP] = 0.0  # the equilibrium does not depend on K_P (docstring)
    key = _equilibrium_key(solve_q, y, arr, x0, load0, precharge, gas_volume, amb)
    hit = _EQUILIBRIA.get(key)
    if hit is None:
        found = _solve_equilibrium(solve_q, y, free, eqs, arr, precharge, gas_volume, amb)
        _EQUILIBRIA[key] = found
        while len(_EQUILIBRIA) > EQUILIBRIUM_CACHE_SIZE:
            _EQUILIBRIA.popitem(last=False)
    else:
        _EQUILIBRIA.move_to_end(key)
        found = hit
    y_eq, p_ref, v_ref = found
    q_try = q.copy()
    q_try[K_ACC_P0] = p_ref
    q_try[K_ACC_VGREF] = v_ref
    if ki != 0.0 and _residual_max(y_eq, q_try, free, eqs, arr) > _EQUILIBRIUM_TOL:
        y_eq, p_ref, v_ref = _solve_equilibrium(q.copy(), y, free, eqs, arr, precharge,
                                                gas_volume, amb)
    q[K_ACC_P0] = p_ref
    q[K_ACC_VGREF] = v_ref
    return y_eq.copy()


#: Largest residual of an accepted equilibrium, in each state's scale per millisecond.
_EQUILIBRIUM_TOL = 1e-6


def _equilibrium_key(q: np.ndarray, y: np.ndarray, arr: ScenarioArrays, x0: float,
                     load0: float, *extra: float) -> bytes:
    """A digest of everything :func:`_solve_equilibrium` reads."""
    h = hashlib.blake2b(digest_size=20)
    for a in (q, y, arr.rt, arr.rx, arr.lt, arr.lf,
              np.array([float(arr.kind), x0, load0, *extra])):
        h.update(np.ascontiguousarray(a, dtype=float).tobytes())
        h.update(b"|")
    return h.digest()


def _residual_function(q: np.ndarray, y: np.ndarray, free: list[int], eqs: list[int],
                       arr: ScenarioArrays
                       ) -> tuple[Callable[[np.ndarray], np.ndarray],
                                  Callable[[np.ndarray], np.ndarray]]:
    """The equilibrium's residual in the free states scaled by ``STATE_SCALES`` — the
    balances ``eqs`` in each state's scale per millisecond — and its Jacobian, from the
    component laws' partial derivatives (:func:`hydsize.simulation.solver.evaluate_with_jacobian`,
    the solver's)."""
    scales = np.array(STATE_SCALES)
    d = np.zeros(N_STATES)
    s = np.zeros(N_WORK)  # the work slots too: the analytic Jacobian reads them
    jm = np.zeros((N_STATES, N_STATES))
    fi = np.array(free)
    ei = np.array(eqs)
    rscale = scales[ei] * 1e3
    evaluate = compiled(model.evaluate)
    with_jacobian = compiled(evaluate_with_jacobian)

    def state(z: np.ndarray) -> np.ndarray:
        yy = y.copy()
        yy[fi] = z * scales[fi]
        return yy

    def resid(z: np.ndarray) -> np.ndarray:
        evaluate(0.0, 0.0, state(z), q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
        return d[ei] / rscale

    def jac(z: np.ndarray) -> np.ndarray:
        with_jacobian(0.0, 0.0, state(z), q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s,
                      jm)
        return jm[np.ix_(ei, fi)] * scales[fi][None, :] / rscale[:, None]

    return resid, jac


def _residual_max(y_eq: np.ndarray, q: np.ndarray, free: list[int], eqs: list[int],
                  arr: ScenarioArrays) -> float:
    scales = np.array(STATE_SCALES)
    fi = np.array(free)
    r = np.abs(_residual_function(q, y_eq, free, eqs, arr)[0](y_eq[fi] / scales[fi]))
    return float(r.max()) if np.all(np.isfinite(r)) else math.inf


def _solve_equilibrium(q: np.ndarray, y: np.ndarray, free: list[int], eqs: list[int],
                       arr: ScenarioArrays, precharge: float, gas_volume: float,
                       amb: float) -> tuple[np.ndarray, float, float]:
    """Newton from the guess ``y``; the state and the gas law's reference (p_ref, V_ref)."""
    scales = np.array(STATE_SCALES)
    fi = np.array(free)
    ei = np.array(eqs)
    resid, jac = _residual_function(q, y, free, eqs, arr)
    # Newton with the analytic Jacobian; with forward differences, then scipy's hybr, if not
    sol = solve_root(resid, y[fi] / scales[fi], jac)
    r = np.abs(resid(sol.x))
    if not np.all(np.isfinite(r)) or r.max() > _EQUILIBRIUM_TOL:
        k = int(np.nanargmax(r)) if np.any(np.isfinite(r)) else 0
        why = " ".join(str(sol.message).split())
        raise SimulationError(
            f"no pressurised equilibrium found ({why}); the balance of "
            f"{STATE_NAMES[ei[k]]} is off by {r[k]:.3g} scale/ms. Start from rest instead: "
            "`initial` startup")
    y = y.copy()
    y[fi] = sol.x * scales[fi]
    # the gas charged slowly to p_S: on the isotherm, the reference of the run's adiabat
    # (at equilibrium q_acc = 0, so the rest of the solution does not depend on it)
    p_ref, v_ref = reference_state(precharge, gas_volume, float(y[P_S]) + amb)
    y[V_ACC] = gas_volume - v_ref
    return y, p_ref, v_ref


def hold_deciding_duration(scenario: Scenario, limits: VerificationLimits) -> float | None:
    """How long a scenario with a pump stop must run to decide the hold-time verdict [s].

    At least the pump loss + the required hold time (``limits.hold_time_min``) + 1 s; None
    when the scenario's own duration suffices (no pump stop, or no hold time required).
    """
    stops = [e.time for e in scenario.events if e.kind == "pump-stop"]
    if not stops or limits.hold_time_min is None:
        return None
    t = min(stops) + limits.hold_time_min + 1.0
    return t if t > scenario.duration else None


def simulate(params: CircuitParameters, scenario: Scenario, *, rtol: float = DEFAULT_RTOL,
             atol: float | None = None,
             initial: Literal["startup", "equilibrium"] = "equilibrium",
             duration: float | None = None, load_force: float | None = None,
             limits: VerificationLimits | None = None,
             progress: Callable[[float], None] | None = None,
             max_step: float = DEFAULT_MAX_STEP,
             max_steps: int = DEFAULT_MAX_STEPS,
             jacobian: Literal["analytic", "finite-difference"] = "analytic"
             ) -> SimulationResult:
    """Simulate ``params`` following ``scenario`` and verify the result (docs/model.md §3–§5).

    Parameters
    ----------
    params : CircuitParameters
        The circuit, SI.
    scenario : Scenario
        Reference (and optional load) to follow.
    rtol, atol : float
        Relative tolerance [-]; absolute tolerance as a fraction of each state's nominal
        scale (``states.STATE_SCALES``, e.g. 1e6 Pa for pressures) [-], by default
        ``rtol / 10``.
    initial : "startup" | "equilibrium"
        ``"startup"``: at rest, pump starting (:func:`startup_state`); ``"equilibrium"``: the
        pressurised static equilibrium at the initial reference (:func:`equilibrium_state`).
    duration : float, optional
        Override of the scenario's duration [s].  Default: the scenario's, lengthened for a
        pump stop so that the hold-time verdict is decided (:func:`hold_deciding_duration`).
    load_force : float, optional
        Constant external load [N] replacing ``params.load.external_force`` and any load
        column of the scenario.
    limits : VerificationLimits, optional
        Requirements for the checks (default: ``VerificationLimits()``).
    progress : callable, optional
        Called with the fraction done (0…1) as the solver advances.
    max_step : float
        Largest solver step [s].
    max_steps : int
        Step budget; exceeding it raises :class:`SimulationError`.
    jacobian : "analytic" | "finite-difference"
        How the solver gets ∂f/∂y: from the component laws' partial derivatives (the
        default), or by grouped forward differences of the right-hand side (a check of the
        former; docs/simulation.md §5).

    Raises
    ------
    InputError
        An event on something ``params`` lacks (:func:`hydsize.simulation.events.check_applicable`).
    SimulationError
        If the solver fails: the message gives the time reached and the state that went bad.
    """
    if initial not in ("startup", "equilibrium"):
        raise ValueError(f"initial must be 'startup' or 'equilibrium', got {initial!r}")
    if jacobian not in ("analytic", "finite-difference"):
        raise ValueError(f"jacobian must be 'analytic' or 'finite-difference', got {jacobian!r}")
    jac_kind = JACOBIAN_ANALYTIC if jacobian == "analytic" else JACOBIAN_FD
    if atol is None:
        atol = rtol * ATOL_PER_RTOL
    if not (rtol > 0 and atol > 0 and max_step > 0):
        raise ValueError("rtol, atol and max_step must be > 0")
    limits = limits or VerificationLimits()
    check_applicable(scenario.events, params)
    jit_start = compile_seconds()
    if duration is None:
        duration = hold_deciding_duration(scenario, limits)
    t_end = float(duration if duration is not None else scenario.duration)
    if duration is not None:
        scenario = scenario.with_duration(t_end)
    arr = ScenarioArrays(scenario, t_end, load_force)
    f_const = float(load_force if load_force is not None else params.load.external_force)
    q = model.pack_parameters(params, startup=(initial == "startup"), load_force=f_const,
                              events=scenario.events)
    x0 = float(scenario.reference(0.0))
    load0 = float(compiled(model.event_terms)(
        0.0, 0.0, q, 0.0, compiled(model.load_at)(0.0, arr.lt, arr.lf, f_const))[6])
    if initial == "startup":
        y0 = startup_state(params, q, arr, x0, load0)
    else:
        y0 = equilibrium_state(params, q, arr, x0, load0)
    scales = np.array(STATE_SCALES)

    ts = [np.array([0.0])]
    tsegs = [np.array([0.0])]
    ys = [y0[None, :].copy()]
    counters = np.zeros(6, dtype=np.int64)
    out_t = np.empty(_BUFFER)
    out_tseg = np.empty(_BUFFER)
    out_y = np.empty((_BUFFER, N_STATES))
    t, y, h = 0.0, y0.copy(), 1e-6
    wall0 = _time.perf_counter()
    cpu0 = _time.process_time()
    jit0 = compile_seconds()
    chunk_ends = np.linspace(0.0, t_end, _CHUNKS + 1)[1:]
    for ts_ in arr.tstops:  # a breakpoint a rounding error away from a chunk end becomes it
        near = np.abs(chunk_ends - ts_) <= 1e-9 * max(1.0, t_end)
        chunk_ends[near] = ts_
    k = 0
    while k < len(chunk_ends):
        target = float(chunk_ends[k])
        status, t, h, n, bad = compiled(integrate)(
            t, target, y, h, rtol, atol, scales, max_step, max_steps - int(counters[2]), q,
            arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, arr.tstops, out_t, out_tseg, out_y,
            counters, jac_kind)
        if n:
            ts.append(out_t[:n].copy())
            tsegs.append(out_tseg[:n].copy())
            ys.append(out_y[:n].copy())
            y = out_y[n - 1].copy()
        if status == STATUS_BUFFER_FULL:
            continue
        if status != STATUS_DONE:
            _raise_failure(status, t, bad, y, ys)
        if progress is not None:
            progress(min(1.0, t / t_end))
        k += 1
    jit = compile_seconds() - jit0
    wall = _time.perf_counter() - wall0 - jit  # solver only
    cpu = max(0.0, _time.process_time() - cpu0 - jit)

    time_arr = np.concatenate(ts)
    tseg_arr = np.concatenate(tsegs)
    y_arr = np.concatenate(ys)
    _d, sig = compiled(model.signals_along)(time_arr, tseg_arr, y_arr, q, arr.rt, arr.rx, arr.kind,
                                  arr.lt, arr.lf)
    geometric = model.geometric_volume(y_arr, q)
    resid = _metrics.volume_balance(y_arr, geometric)
    amb = limits.ambient_pressure or params.load.ambient_pressure
    window = 0.0
    if initial == "startup":
        changes = np.nonzero(np.diff(scenario.position) != 0)[0]
        window = float(scenario.time[changes[0] + 1]) if changes.size else 0.0
        if window >= t_end:  # the run ends before the reference moves: measure all of it
            window = 0.0
    mets, settling, sse = _metrics.compute_metrics(
        time_arr, y_arr, sig, scenario, params, window, amb, float(np.abs(resid).max()),
        float(geometric[0]))
    mets.update(_metrics.failure_metrics(
        time_arr, y_arr, scenario, params, limits.pump_inlet_min_abs,
        float(mets["pump_inlet_pressure_min"].value)))
    checks = _metrics.compute_checks(mets, limits)
    checks += _metrics.failure_checks(mets, limits, scenario)
    method = METHOD if jac_kind == JACOBIAN_ANALYTIC else METHOD_FD
    info = SolverInfo(method, rtol, atol, max_step, int(counters[0]), int(counters[1]),
                      int(counters[4]), int(counters[2]), int(counters[3]), wall, True,
                      f"reached t = {t_end:g} s", compile_seconds() - jit_start, cpu,
                      int(counters[5]))
    return SimulationResult(time_arr, y_arr, sig, mets, settling, sse, checks, info, scenario,
                            initial, params,
                            {n_: float(v) for n_, v in zip(STATE_NAMES, y0, strict=True)})


def _raise_failure(status: int, t: float, bad: int, y: np.ndarray, ys: list) -> None:
    name = STATE_NAMES[bad] if 0 <= bad < N_STATES else "unknown"
    unit = STATE_UNITS[bad] if 0 <= bad < N_STATES else ""
    value = y[bad] if 0 <= bad < N_STATES else math.nan
    if status == STATUS_ABSURD:
        what = f"state {name} went absurd ({value:.4g} {unit})"
    elif status == STATUS_STEP_TOO_SMALL:
        what = (f"the step size fell below the minimum; state {name} could not be resolved "
                f"(last value {value:.4g} {unit}; non-finite or error-dominating)")
    elif status == STATUS_MAX_STEPS:
        what = f"the step budget ran out; the state limiting the step was {name}"
    else:
        what = f"solver status {status}"
    raise SimulationError(
        f"simulation failed at t = {t:.6g} s: {what}. Check the parameters of the component "
        f"owning {name}, or loosen the tolerances")
