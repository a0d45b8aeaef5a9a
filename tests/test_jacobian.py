"""The circuit's Jacobian (simulation/jacobian.py): grouped finite differences and analytic.

Evidence for the finite-difference one: (1) the declared structure ``READS`` holds every
dependence the model has: the one-state-at-a-time difference, taken along the trajectories of
every bundled scenario and model option, is zero wherever ``READS`` says a derivative does not
read a state; (2) the grouped Jacobian equals the one-at-a-time one entry by entry (the same
quotient of the same numbers, bit for bit, outside the bookkeeping row dV_comp/dt, which sums
its terms' differences and so agrees to rounding); (3) the groups are valid (no derivative
reads two states of one group) and fewer evaluations than states.

Evidence for the analytic one (``jacobian_analytic``, the solver's default): (4) it writes
nothing outside the declared structure; (5) along the same trajectories it equals a
Richardson-extrapolated central difference, O(h⁴), to 1e-7 of each row (in the states'
nominal scales), and the solver's forward difference to its O(√ε) accuracy, 1e-4; (6) so it
does at points placed inside every regularised or clipped region of the laws (orifice
laminar range, spool clip, end stops, seat contact, empty and full accumulator, seal stick and
its blend, controller saturation, compensator band, suction line laminar and turbulent,
events, every model option); (7) the solver with either Jacobian gives every verdict metric
within the convergence study's tolerance (docs/simulation.md §5).  Where a law has a kink at
the point itself (a contact starting, the spool at u = 0) the analytic derivative is the
forward side's; an entry whose difference stencil straddles a kink is not compared (counted:
under 0.5 % of the entries).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydsize.simulation import (
    VerificationLimits,
    aileron,
    model,
    run,
    simulate,
    step_train,
    thesis_as_built_parameters,
)
from hydsize.simulation import jacobian as jac
from hydsize.simulation import states as S
from hydsize.simulation.events import parse_event
from hydsize.simulation.parameters import with_fluid
from hydsize.simulation.run import ScenarioArrays, equilibrium_state
from hydsize.simulation.runtime import compiled, jit
from hydsize.simulation.scenarios import bundled_scenario

SQEPS = math.sqrt(2.220446049250313e-16)


def _variants():
    p = thesis_as_built_parameters()
    yield "step", p, step_train(0.05), "startup"
    yield "aileron", p, aileron(0.05, "window"), "equilibrium"
    for name in ("pump-failure", "filter-clogging", "worn-valve"):
        yield name, p, bundled_scenario(name, 0.05), "equilibrium"
    yield "cold+line", (with_fluid(p, "MIL-PRF-5606", 233.15)
                        .replace(lines={"suction_line_length": 1.0})), step_train(0.05), \
        "equilibrium"
    yield "compensated+options", p.replace(
        pump={"control": "pressure-compensated", "compensator_setting": 75e5, "ripple": "thesis"},
        relief_valve={"cracking_pressure": 82.5e5, "area_law": "thesis", "flow_force": "on",
                      "spring_chamber": "tank"},
        accumulator={"oil_compressibility": "on"}), step_train(0.05), "startup"
    # a differential cylinder (φ = 2), a spool of flow ratio 1.5 and a load that reverses with
    # the motion (docs/model.md §3.1): no derivative reads a state it did not read before
    yield "differential+opposed", p.replace(
        cylinder={"piston_area": 2.37e-3, "area_ratio": 2.0}, servo_valve={"flow_ratio": 1.5},
        load={"retraction": "opposed", "retraction_force": 3000.0}), step_train(0.05), \
        "equilibrium"


def _points(per_run=300):
    """(label, t, t_seg, y, q, arrays) at ``per_run`` stored steps of each variant's run."""
    for label, p, sc, init in _variants():
        r = simulate(p, sc, initial=init)
        arr = ScenarioArrays(r.scenario, r.scenario.duration, None)
        q = model.pack_parameters(p, startup=(init == "startup"),
                                  load_force=p.load.external_force, events=r.scenario.events)
        for k in range(1, len(r.time), max(1, len(r.time) // per_run)):
            yield label, float(r.time[k]), float(r.time[k]), r.states[k].copy(), q, arr


def _dense(t, tseg, y, q, arr, scales):
    """One state at a time, as the solver did before the grouping."""
    n = S.N_STATES
    f0, f1 = np.empty(n), np.empty(n)
    sig = np.empty(S.N_WORK)
    compiled(model.evaluate)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f0, sig)
    out = np.empty((n, n))
    for j in range(n):
        yj = y[j]
        d = SQEPS * max(abs(yj), scales[j])
        y[j] = yj + d
        compiled(model.evaluate)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f1, sig)
        y[j] = yj
        out[:, j] = (f1 - f0) / d
    return out


def _grouped(t, tseg, y, q, arr, scales):
    n = S.N_STATES
    f0, f1 = np.empty(n), np.empty(n)
    sig0, sig1 = np.empty(S.N_WORK), np.empty(S.N_WORK)
    compiled(model.evaluate)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f0, sig0)
    out = np.zeros((n, n))
    y_before = y.copy()
    evals = jit(jac.jacobian)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, scales,
                              f0, sig0, f1, sig1, np.empty(n), np.empty(n), out)
    assert np.array_equal(y, y_before)  # restored exactly
    assert evals == jac.N_GROUPS
    return out


@pytest.fixture(scope="module")
def points():
    return list(_points())


def test_groups_are_valid_and_save_evaluations():
    pat = jac.PATTERN
    assert jac.N_GROUPS < S.N_STATES
    seen = []
    for g in range(jac.N_GROUPS):
        cols = jac.GROUP_COLS[jac.GROUP_START[g]:jac.GROUP_START[g + 1]]
        seen += cols.tolist()
        # no derivative reads two states of one group
        assert (pat[:, cols].sum(axis=1) <= 1).all(), [S.STATE_NAMES[c] for c in cols]
    # every state some derivative reads is in exactly one group; the bookkeeping ones in none
    read = [j for j in range(S.N_STATES) if pat[:, j].any()]
    assert sorted(seen) == read
    assert S.V_COMP not in seen and S.V_LOST not in seen


def test_groups_reject_a_conflict():
    """The colouring itself: two states read by one derivative never share a group."""
    pat = np.zeros((3, 3), dtype=bool)
    pat[0, [0, 1]] = True
    pat[1, [1, 2]] = True
    pat[2, 2] = True
    gs = jac.groups(pat)
    assert sorted(map(sorted, gs)) == [[0, 2], [1]]


def test_declared_structure_holds_every_dependence(points):
    scales = np.array(S.STATE_SCALES)
    outside = ~jac.PATTERN
    outside[S.V_COMP, :] = False  # the dense bookkeeping row is differenced term by term
    found = set()
    for label, t, tseg, y, q, arr in points:
        dense = _dense(t, tseg, y, q, arr, scales)
        for i, j in zip(*np.nonzero((dense != 0.0) & outside), strict=True):
            found.add((label, S.STATE_NAMES[i], S.STATE_NAMES[j]))
    assert not found, sorted(found)[:10]


#: Declared dependences no bundled run exercises, each a branch of the code that stays off.
DORMANT = {
    ("v_c", "x_c"): "cylinder end-stop contact: no run reaches the stops",
    ("e_int", "e_int"): "anti-windup reads the integral only while the command saturates",
    ("v_R", "x_R"): "reservoir end-stop contact",
    ("V_lost", "p_S"): "an external leak (no bundled scenario opens one)",
}


def test_declared_structure_is_not_vacuous(points):
    """Each declared dependence shows up somewhere but the dormant ones: READS is no blanket
    'everything'."""
    scales = np.array(S.STATE_SCALES)
    seen = np.zeros_like(jac.PATTERN)
    for _label, t, tseg, y, q, arr in points:
        seen |= _dense(t, tseg, y, q, arr, scales) != 0.0
    unused = {(S.STATE_NAMES[i], S.STATE_NAMES[j])
              for i, j in zip(*np.nonzero(jac.PATTERN & ~seen), strict=True)}
    assert unused == set(DORMANT)


def test_grouped_equals_one_at_a_time(points):
    scales = np.array(S.STATE_SCALES)
    others = [i for i in range(S.N_STATES) if i != S.V_COMP]
    for label, t, tseg, y, q, arr in points:
        dense = _dense(t, tseg, y.copy(), q, arr, scales)
        grouped = _grouped(t, tseg, y.copy(), q, arr, scales)
        assert np.array_equal(grouped[others], dense[others]), (label, t)
        row = dense[S.V_COMP]
        # the bookkeeping row: the same differences summed in another order
        size = np.abs(row).max()
        assert np.abs(grouped[S.V_COMP] - row).max() <= 1e-6 * size, (label, t)


# --- the analytic Jacobian ------------------------------------------------------------------

#: Tolerance against the Richardson central difference: of each row's largest entry, all in
#: the states' nominal scales (J_ij · scale_j / scale_i); observed ≈ 2e-9.
ANALYTIC_RTOL = 1e-7
#: Tolerance against the solver's forward difference (error O(√ε) relative to the curvature).
FORWARD_RTOL = 1e-4


def _analytic(t, tseg, y, q, arr):
    n = S.N_STATES
    f0, sig = np.empty(n), np.empty(S.N_WORK)
    compiled(model.evaluate)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f0, sig)
    out = np.full((n, n), np.nan)
    y_before = y.copy()
    evals = jit(jac.jacobian_analytic)(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf,
                                       f0, sig, out)
    assert np.array_equal(y, y_before) and evals == 0
    assert np.isfinite(out).all()  # every entry written
    return out


def _columns(t, tseg, y, q, arr, rel):
    """f at y and at y + k d_j e_j, k = ±1, ±2, for every state j: (f0, {k: columns}, d,
    the rounding error of a quotient of these over d_j)."""
    n = S.N_STATES
    ev = compiled(model.evaluate)
    sig = np.empty(S.N_WORK)
    f0 = np.empty(n)
    ev(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f0, sig)
    d = rel * np.maximum(np.abs(y), np.array(S.STATE_SCALES))
    out = {k: np.empty((n, n)) for k in (-2, -1, 1, 2)}
    f = np.empty(n)
    for j in range(n):
        yj = y[j]
        for k, cols in out.items():
            y[j] = yj + k * d[j]
            ev(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f, sig)
            cols[:, j] = f
        y[j] = yj
    size = np.maximum(np.abs(f0), np.max([np.abs(c).max(axis=1) for c in out.values()], axis=0))
    return f0, out, d, 8 * 2.220446049250313e-16 * size[:, None] / d[None, :]


def _references(t, tseg, y, q, arr, rel=2e-5, rel_side=2e-6):
    """Columns of ∂f/∂y: (central, its error estimate, forward, backward, their error
    estimates, rounding level).  Central: Richardson-extrapolated, O(d⁴), its error estimated
    against the same at d/4; one-sided: second order, O(d²), at a smaller step, each against
    itself at half the step.  A side whose estimate is large has a kink inside its stencil."""
    def central(r):
        _, c, d, _ = _columns(t, tseg, y.copy(), q, arr, r)
        return (4 * (c[1] - c[-1]) / (2 * d) - (c[2] - c[-2]) / (4 * d)) / 3

    def sides(r):
        f0, c, d, noise = _columns(t, tseg, y.copy(), q, arr, r)
        fwd = (-3 * f0[:, None] + 4 * c[1] - c[2]) / (2 * d)
        bwd = (3 * f0[:, None] - 4 * c[-1] + c[-2]) / (2 * d)
        return fwd, bwd, noise

    r1, r2 = central(rel), central(rel / 4)
    f1, b1, _ = sides(rel_side)
    f2, b2, noise = sides(rel_side / 2)
    return r2, r2 - r1, f2, f2 - f1, b2, b2 - b1, noise


def _scaled(m):
    sc = np.array(S.STATE_SCALES)
    return m * sc[None, :] / sc[:, None]


#: The smallest diagonal of the solver's W = I/(hγ) − J [1/s], at its largest step (γ = 0.5,
#: h = DEFAULT_MAX_STEP): in the states' nominal scales an entry of J matters beside it, so
#: an error below ``tol`` × this is below the tolerance whatever the row (a row that is all
#: ≈ 0, as an empty accumulator's, has no scale of its own).
W_DIAGONAL_MIN = 1.0 / (0.5 * run.DEFAULT_MAX_STEP)

#: Tolerance of the comparison with a one-sided difference (O(d²)), where a kink lies within
#: the central difference's stencil.
SIDE_RTOL = 1e-4


def _compare(label, t, tseg, y, q, arr, tol=ANALYTIC_RTOL):
    """Entries of the analytic Jacobian off the references: (bad entries, entries not
    compared, entries).  All in the states' nominal scales."""
    a = _scaled(_analytic(t, tseg, y.copy(), q, arr))
    central, c_err, fwd, f_err, bwd, b_err, noise = (
        _scaled(m) for m in _references(t, tseg, y, q, arr))
    floor = 1e-10 * np.abs(a).max(axis=1, keepdims=True) + noise + tol * W_DIAGONAL_MIN
    smooth = ((np.abs(c_err) <= tol * np.abs(central) + floor)
              & (np.abs(fwd - bwd) <= SIDE_RTOL * np.abs(central) + floor))
    rows = np.maximum(np.where(smooth, np.abs(central), 0.0).max(axis=1, keepdims=True),
                      np.abs(a).max(axis=1, keepdims=True))
    ok = smooth & (np.abs(a - central) <= tol * rows + floor)
    # a kink within the stencil: the analytic derivative is one side's (the side the state is
    # on, or the forward one at the kink itself); a side is clean when its difference has
    # converged, i.e. its own stencil holds no kink
    f_clean = np.abs(f_err) <= 0.1 * SIDE_RTOL * np.abs(fwd) + floor
    b_clean = np.abs(b_err) <= 0.1 * SIDE_RTOL * np.abs(bwd) + floor
    ok |= ~smooth & f_clean & (np.abs(a - fwd) <= SIDE_RTOL * np.abs(fwd) + tol * rows + floor)
    ok |= ~smooth & b_clean & (np.abs(a - bwd) <= SIDE_RTOL * np.abs(bwd) + tol * rows + floor)
    unclear = ~smooth & ~f_clean & ~b_clean  # a kink within every stencil: not compared
    bad = [(label, t, S.STATE_NAMES[i], S.STATE_NAMES[j], a[i, j], central[i, j])
           for i, j in zip(*np.nonzero(~ok & ~unclear), strict=True)]
    return bad, int(unclear.sum()), unclear.size


def test_analytic_writes_only_the_declared_structure(points):
    from hydsize.simulation.linalg import MATRIX_PATTERN

    declared = jac.PATTERN.copy()
    declared[S.V_COMP, :] = MATRIX_PATTERN[S.V_COMP, :]  # the bookkeeping row: every node's
    found = set()
    for label, t, tseg, y, q, arr in points:
        a = _analytic(t, tseg, y, q, arr)
        for i, j in zip(*np.nonzero((a != 0.0) & ~declared), strict=True):
            found.add((label, S.STATE_NAMES[i], S.STATE_NAMES[j]))
    assert not found, sorted(found)[:10]


def test_analytic_equals_differences_along_every_scenario(points):
    bad, skipped, compared = [], 0, 0
    for label, t, tseg, y, q, arr in points[::4]:
        b, s_, c = _compare(label, t, tseg, y, q, arr)
        bad += b
        skipped += s_
        compared += c
    assert not bad, bad[:10]
    assert skipped <= 0.005 * compared, (skipped, compared)


def test_analytic_equals_the_solvers_forward_difference(points):
    """To the forward difference's own accuracy, O(√ε) relative to the curvature, but where a
    forward step crosses a kink or a strongly curved ramp (the accumulator's empty ramp,
    10 nm³ wide, a contact starting): under 0.5 % of the entries."""
    scales = np.array(S.STATE_SCALES)
    off, total = 0, 0
    for _label, t, tseg, y, q, arr in points:
        a = _scaled(_analytic(t, tseg, y.copy(), q, arr))
        g = _scaled(_grouped(t, tseg, y.copy(), q, arr, scales))
        rows = np.maximum(np.abs(a).max(axis=1, keepdims=True),
                          np.abs(g).max(axis=1, keepdims=True)) + 1e-300
        err = np.abs(a - g) / rows
        err[S.V_COMP] = 0.0  # the bookkeeping row's difference sums terms ≫ the row (above)
        off += int((err > FORWARD_RTOL).sum())
        total += err.size
    assert off <= 0.005 * total, (off, total)


def _z_ss(y, q):
    """The seals' steady deflection z_ss at the state's pressures and velocity (seal.py (3))."""
    from hydsize.components import seal as sl

    f_c = (sl.coulomb_force(y[S.P_T], q[S.K_R_FPR_T], q[S.K_R_FCP_T])
           + sl.coulomb_force(y[S.P_S], q[S.K_R_FPR_S], q[S.K_R_FCP_S]))
    level = sl.stribeck_level(y[S.V_R], f_c, q[S.K_R_RATIO] * f_c, q[S.K_R_VS])
    return level / q[S.K_R_SIGMA0]


def _regions():
    """(name, parameters, changes to the equilibrium state, t, events): each puts one law
    inside a regularised or clipped region, away from its kinks.  A change is a value, or
    (state, offset) relative to another state's equilibrium value; "z" is the seals'
    deflection as a fraction of z_ss."""
    p = thesis_as_built_parameters()
    half = 0.5 * p.cylinder.stroke
    dep = p.numerics.contact_smoothing_depth
    u_nom = p.servo_valve.nominal_signal
    stroke_r = p.reservoir.stroke
    thesis_relief = p.replace(relief_valve={"area_law": "thesis", "flow_force": "on",
                                            "spring_chamber": "tank"})
    x_star = p.relief_valve.seat_diameter / math.sin(p.relief_valve.cone_angle)
    cold = with_fluid(p, "MIL-PRF-5606", 233.15).replace(lines={"suction_line_length": 1.0})
    comp = p.replace(pump={"control": "pressure-compensated", "compensator_setting": 75e5},
                     relief_valve={"cracking_pressure": 82.5e5})
    ps, pt = S.P_S, S.P_T
    yield ("orifices laminar (|Δp| < p_tr)", p,
           {S.U_C: 0.3 * u_nom, S.P_A: (ps, -3e3), S.P_RV: (ps, -2e3), S.P_OUT: (ps, 4e3)},
           0.5, ())
    yield "spool clipped open", p, {S.U_C: 1.4 * u_nom, S.DU_C: 10.0}, 0.5, ()
    yield "spool clipped closed", p, {S.U_C: -1.3 * u_nom}, 0.5, ()
    yield "spool partly open, retracting", p, {S.U_C: -0.4 * u_nom}, 0.5, ()
    yield "end stop, damping fading in", p, {S.X_C: half + 0.4 * dep, S.V_C: 0.05}, 0.5, ()
    yield "end stop, beyond the fade", p, {S.X_C: -half - 3 * dep, S.V_C: -0.02}, 0.5, ()
    yield "end stop, leaving (force clipped at 0)", p, {S.X_C: half + 0.2 * dep,
                                                        S.V_C: -50.0}, 0.5, ()
    yield "seat contact, fading in", p, {S.X_RV: -0.4 * dep, S.V_RV: -0.01}, 0.5, ()
    yield "seat contact, pressed", p, {S.X_RV: -4 * dep, S.V_RV: 0.001}, 0.5, ()
    yield "poppet open, thesis area law and jet force", thesis_relief, {
        S.X_RV: 0.3 * x_star, S.V_RV: 0.01}, 0.5, ()
    yield "poppet beyond x* (area clamped)", thesis_relief, {S.X_RV: 1.2 * x_star}, 0.5, ()
    yield "accumulator nearly empty, discharging", p, {S.V_ACC: 0.5e-7, S.P_S: (ps, -30e5)}, \
        0.5, ()
    yield "accumulator full (gas volume at its floor)", p, {
        S.V_ACC: p.accumulator.gas_volume * (1 - 1e-7)}, 0.5, ()
    yield "accumulator oil compressible, charging", p.replace(
        accumulator={"oil_compressibility": "on"}), {S.P_S: (ps, 2e5)}, 0.5, ()
    yield "reservoir piston on its low stop", p, {S.X_R: -0.3 * dep, S.V_R: -0.01}, 0.5, ()
    yield "reservoir piston on its high stop", p, {S.X_R: stroke_r + 3 * dep, S.V_R: 0.01}, \
        0.5, ()
    yield "seal stuck (elastic)", p, {S.V_R: 1e-4, "z": 0.4}, 0.5, ()
    yield "seal in the stick-slip blend", p, {S.V_R: 1e-4, "z": 0.85}, 0.5, ()
    yield "seal sliding", p, {S.V_R: 5e-3, "z": 1.1}, 0.5, ()
    yield "seal unloading", p, {S.V_R: -2e-4, "z": 0.9}, 0.5, ()
    yield "seal with a Stribeck peak", p.replace(reservoir_seals={"breakaway_ratio": 2.0}), \
        {S.V_R: 4e-4, "z": 0.8}, 0.5, ()
    yield "controller saturated, integral held", p, {S.X_C: -0.05, S.E_INT: 0.0}, 2.5, ()
    yield "controller saturated, integrating back", p, {S.X_C: -0.05, S.E_INT: -400.0}, 2.5, ()
    yield "compensator in its band", comp, {S.P_OUT: 76e5, S.EPS_PUMP: 0.4}, 0.5, ()
    yield "suction line turbulent", cold, {S.P_IN: (pt, -0.5e5)}, 0.5, ()
    yield "suction line laminar (Re < 1)", cold, {S.P_IN: (pt, -2.0)}, 0.5, ()
    yield "polynomial cylinder friction", p.replace(cylinder={"friction_model": 1.0}), \
        {S.V_C: 4e-4}, 0.5, ()
    yield "differential cylinder, split spool, opposed load", p.replace(
        cylinder={"piston_area": 2.37e-3, "area_ratio": 2.0}, servo_valve={"flow_ratio": 1.5},
        load={"retraction": "opposed", "retraction_force": 3000.0}), {S.U_C: -0.2 * u_nom}, \
        0.5, ()
    yield "pump ripple", p.replace(pump={"ripple": "thesis"}), {}, 0.0123, ()
    yield "events: external leak, wear, growing suction restriction", p, {}, 3.0, (
        "external-leak 1 L/min at 70 bar at 1 s", "valve-wear 3 at 1 s", "pump-wear 2 at 1 s",
        "suction-restriction 0.5 bar at 14 L/min from 2 s to 4 s")
    yield "pump restarting (speed ramp)", p, {}, 3.05, ("pump-stop at 1 s", "pump-start at 3 s")


_REGIONS = {r[0]: r for r in _regions()}


@pytest.mark.parametrize("name", list(_REGIONS))
def test_analytic_inside_each_regularised_region(name):
    _, p, changes, t, texts = _REGIONS[name]
    events = tuple(parse_event(e) for e in texts)
    sc = step_train(0.05)
    arr = ScenarioArrays(sc, sc.duration, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force, events=events)
    y0 = equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    y = y0.copy()
    for key, v in changes.items():
        if key != "z":
            y[key] = y0[v[0]] + v[1] if isinstance(v, tuple) else v
    if "z" in changes:
        y[S.Z_R] = changes["z"] * _z_ss(y, q)
    bad, skipped, _ = _compare(name, t, t, y, q, arr)
    assert not bad, bad[:10]
    assert skipped == 0, (name, skipped)


_SOLVER_CASES = ("step-equilibrium", "step-startup", "aileron", "cold-start-line",
                 "compensated-pump", "pump-failure", "filter-clogging", "worn-valve")


@pytest.mark.parametrize("case", _SOLVER_CASES)
def test_solver_with_either_jacobian_gives_the_same_verdict_metrics(case):
    """The analytic Jacobian only changes how the solver converges, not what it converges to:
    every verdict metric within the convergence study's 0.05 % (docs/simulation.md §5)."""
    from test_simulation_physics import FAILURE_METRICS, VERDICT_METRICS, _convergence_cases

    p, sc, init = _convergence_cases()[case]
    lim = VerificationLimits.thesis()
    a = simulate(p, sc, initial=init, limits=lim)
    f = simulate(p, sc, initial=init, limits=lim, jacobian="finite-difference")
    assert "analytic" in a.solver.method and "finite-difference" in f.solver.method
    assert a.solver.nfev < 0.4 * f.solver.nfev  # 3–4 evaluations a step instead of 13–14
    for key in VERDICT_METRICS + FAILURE_METRICS:
        x, ref = a.metrics[key].value, f.metrics[key].value
        if ref is None or not math.isfinite(ref):
            assert x is None or not math.isfinite(x), key
        elif key == "accumulator_volume_min":
            assert x == pytest.approx(ref, rel=5e-3, abs=1e-9), key
        else:
            assert x == pytest.approx(ref, rel=5e-4), key


def test_time_derivative_is_skipped_only_where_f_does_not_read_t(points):
    """Where ``depends_on_time`` says f does not change with t over the solver's difference
    step (it then takes ∂f/∂t = 0 and saves an evaluation), f at t + dt is f at t bit for
    bit; and it does say so along most of a step train and of the failure scenarios with
    step events, but not through the pump's start-up ramp, its ripple, a linear reference
    (the aileron profile) or a growing event."""
    ev = compiled(model.evaluate)
    dep = jit(model.depends_on_time)
    n = S.N_STATES
    f0, f1, sig = np.empty(n), np.empty(n), np.empty(S.N_WORK)
    skipped: dict[str, int] = {}
    kept: dict[str, int] = {}
    for label, t, tseg, y, q, arr in points:
        dt = jac.SQRT_EPS * max(abs(t), 1e-3)
        if dep(t, dt, tseg, q, arr.kind, arr.lt):
            kept[label] = kept.get(label, 0) + 1
            continue
        skipped[label] = skipped.get(label, 0) + 1
        ev(t, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f0, sig)
        ev(t + dt, tseg, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, f1, sig)
        assert np.array_equal(f0, f1), (label, t)
    assert skipped.get("step", 0) > 0.5 * (skipped.get("step", 0) + kept.get("step", 0))
    assert skipped.get("pump-failure", 0) > 0.5 * (skipped.get("pump-failure", 0)
                                                 + kept.get("pump-failure", 0))
    assert "compensated+options" not in skipped  # the ripple reads t everywhere
    assert "aileron" not in skipped  # linear between its samples
    assert kept.get("step", 0) > 0  # the start-up ramp
    assert kept.get("filter-clogging", 0) > 0  # a restriction growing from … to …
