"""The pressurised equilibrium's solve and its reuse between runs that differ only in the
proportional gain (issue 23 item 4; ``simulation.run.equilibrium_state``).

Physics: with an integral gain K_i ≠ 0, the balance of ∫e (its rate is e) makes the static
error e = 0, so the equilibrium does not depend on K_P (3.7); with K_i = 0 the spool's
static opening needs e = u_c/K_P.  Reuse: the state returned is the same bit for bit whichever gain asked first,
kept or solved afresh.  Newton's method with the analytic Jacobian reaches the root the
forward-difference one reaches.
"""

from __future__ import annotations

import numpy as np
import pytest

from hydsize.roots import newton, solve_root
from hydsize.simulation import model, run, simulate, step_train, thesis_as_built_parameters
from hydsize.simulation import states as S


@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


def _equilibrium(p, *, fresh=True):
    if fresh:
        run._EQUILIBRIA.clear()
    arr = run.ScenarioArrays(step_train(0.05), 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    return y, q, arr


def _residual(p, y, q, arr):
    d, s = np.zeros(S.N_STATES), np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    return d


def test_with_integral_gain_the_equilibrium_does_not_depend_on_the_gain(params):
    assert params.controller.integral_gain != 0.0
    kp = params.controller.proportional_gain
    ya, qa, arr = _equilibrium(params.replace(controller={"proportional_gain": kp}))
    yb, qb, _ = _equilibrium(params.replace(controller={"proportional_gain": 3.7 * kp}))
    assert np.array_equal(ya, yb)  # one solve, bit for bit, whichever gain asked
    assert np.array_equal(qa[[S.K_ACC_P0, S.K_ACC_VGREF]], qb[[S.K_ACC_P0, S.K_ACC_VGREF]])
    # an equilibrium for both gains: the position error is nil and every balance holds
    assert abs(ya[S.X_C]) < 1e-12
    for k, q in ((kp, qa), (3.7 * kp, qb)):
        d = _residual(params.replace(controller={"proportional_gain": k}), ya, q, arr)
        for i in run._EQS:
            assert abs(d[i]) < 1e-6 * S.STATE_SCALES[i] * 1e3, S.STATE_NAMES[i]


def test_a_kept_equilibrium_is_the_one_solved_afresh(params):
    p = params.replace(controller={"proportional_gain": 1.9 * params.controller.proportional_gain})
    y_fresh, q_fresh, _ = _equilibrium(p)
    y_kept, q_kept, _ = _equilibrium(p, fresh=False)
    assert len(run._EQUILIBRIA) == 1  # the second call found it
    assert np.array_equal(y_fresh, y_kept)
    assert np.array_equal(q_fresh, q_kept)
    y_kept[S.P_S] = 0.0  # the caller's copy: the kept state is untouched
    assert np.array_equal(_equilibrium(p, fresh=False)[0], y_fresh)


def test_without_integral_gain_the_static_error_opens_the_spool(params):
    """K_i = 0: u_c = K_P e at rest, so the error halves when K_P doubles (3.7), and the
    two gains' equilibria differ (the gain stays in the key)."""
    kp = params.controller.proportional_gain
    states = []
    for k in (kp, 2.0 * kp):
        p = params.replace(controller={"proportional_gain": k, "integral_gain": 0.0})
        y, q, arr = _equilibrium(p, fresh=False)
        err = 0.0 - y[S.X_C]
        assert y[S.U_C] == pytest.approx(k * err, rel=1e-6)
        states.append(y)
    assert states[0][S.U_C] != 0.0
    assert states[0][S.X_C] == pytest.approx(2.0 * states[1][S.X_C], rel=1e-3)


def test_a_run_is_the_same_whatever_ran_before(params):
    """The gain search's runs of one circuit: the second gain's run after the first equals
    its run alone."""
    sc = step_train(0.05)
    kp = params.controller.proportional_gain
    p2 = params.replace(controller={"proportional_gain": 1.5 * kp})
    run._EQUILIBRIA.clear()
    alone = simulate(p2, sc, duration=3.0)
    run._EQUILIBRIA.clear()
    simulate(params, sc, duration=3.0)
    after = simulate(p2, sc, duration=3.0)
    assert np.array_equal(alone.time, after.time)
    assert np.array_equal(alone.states, after.states)


def test_the_cache_is_bounded(params):
    run._EQUILIBRIA.clear()
    for i in range(run.EQUILIBRIUM_CACHE_SIZE + 3):
        _equilibrium(params.replace(load={"external_force": 10.0 * i}), fresh=False)
    assert len(run._EQUILIBRIA) == run.EQUILIBRIUM_CACHE_SIZE


def _rosenbrock_system(x):
    return np.array([10.0 * (x[1] - x[0] ** 2), 1.0 - x[0]])


def _rosenbrock_jacobian(x):
    return np.array([[-20.0 * x[0], 10.0], [-1.0, 0.0]])


def test_newton_with_a_jacobian_finds_the_forward_difference_root():
    x0 = np.array([-1.2, 1.0])
    fd = newton(_rosenbrock_system, x0)
    an = newton(_rosenbrock_system, x0, jac=_rosenbrock_jacobian)
    assert fd.success and an.success
    np.testing.assert_allclose(an.x, [1.0, 1.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(an.x, fd.x, rtol=0, atol=1e-9)


def test_a_wrong_jacobian_falls_back_to_forward_differences():
    """solve_root: Newton with ``jac`` first; when that fails, without it."""
    def wrong(x):
        return np.zeros((2, 2))  # singular: the first Newton fails at once

    sol = solve_root(_rosenbrock_system, np.array([-1.2, 1.0]), wrong)
    assert sol.success and sol.method == "newton"
    np.testing.assert_allclose(sol.x, [1.0, 1.0], rtol=0, atol=1e-12)


def test_newton_stops_at_round_off_only_when_the_residual_is_that_small():
    # |x² − 2| cannot fall below round-off near √2; a tolerance of 0 forces the line search
    # to fail there: accepted within 1000·ftol, refused with ftol = 0
    f = lambda x: np.array([x[0] ** 2 - 2.0])  # noqa: E731
    j = lambda x: np.array([[2.0 * x[0]]])  # noqa: E731
    near = newton(f, np.array([1.0]), jac=j, ftol=1e-15)
    assert near.success
    assert near.x[0] == pytest.approx(np.sqrt(2.0), rel=1e-15)
    assert not newton(f, np.array([1.0]), jac=j, ftol=0.0).success
