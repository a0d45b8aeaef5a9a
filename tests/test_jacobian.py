"""The grouped finite-difference Jacobian (simulation/jacobian.py).

Evidence: (1) the declared structure ``READS`` holds every dependence the model has: the
one-state-at-a-time difference, taken along the trajectories of every bundled scenario and
model option, is zero wherever ``READS`` says a derivative does not read a state; (2) the
grouped Jacobian equals the one-at-a-time one entry by entry (the same quotient of the same
numbers, bit for bit, outside the bookkeeping row dV_comp/dt, which sums its terms' differences
and so agrees to rounding); (3) the groups are valid (no derivative reads two states of one
group) and fewer evaluations than states.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydsize.simulation import aileron, model, simulate, step_train, thesis_as_built_parameters
from hydsize.simulation import jacobian as jac
from hydsize.simulation import states as S
from hydsize.simulation.parameters import with_fluid
from hydsize.simulation.run import ScenarioArrays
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
