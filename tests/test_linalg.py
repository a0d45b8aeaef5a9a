"""The solver's sparse LU of W = I/(hγ) − J (simulation/linalg.py).

Evidence: (1) the symbolic factorisation holds every fill-in: an unpivoted dense elimination
in the same order, of matrices with the structure's non-zeros, makes no non-zero outside
:data:`FILLED`, and its factors equal the sparse ones; (2) the minimum-degree order makes
less fill than the states' own order, and a factorisation costs fewer operations than the
dense one; (3) along every bundled scenario and model option (the Jacobian test harness's
points), for step sizes from 1e-7 s to the 10 ms maximum, the sparse solution of W x = b
equals a pivoted dense solution (numpy) to 1e-9 of the solution, in the states' nominal
scales, with no fallback; (4) a pivot that vanishes or is not finite sends the step to the
dense factorisation.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_jacobian import _analytic, _points

from hydsize.simulation import linalg as la
from hydsize.simulation import states as S
from hydsize.simulation.runtime import jit

GAMMA = 0.5  # RODAS3's γ (solver._GAMMA)


def _sparse_lu(w):
    w = w.copy()
    ok = jit(la.lu_factor_sparse)(w, np.empty(S.N_STATES))
    return ok, w


def _dense_in_order(w):
    """Unpivoted dense LU of ``w`` in :data:`ORDER` (the same arithmetic, every entry)."""
    order = la.ORDER
    a = w[np.ix_(order, order)].copy()
    n = a.shape[0]
    for k in range(n):
        a[k + 1:, k] /= a[k, k]
        a[k + 1:, k + 1:] -= np.outer(a[k + 1:, k], a[k, k + 1:])
    out = np.empty_like(a)
    out[np.ix_(order, order)] = a
    return out


def _random_on_pattern(rng):
    w = np.where(la.MATRIX_PATTERN, rng.uniform(-1.0, 1.0, la.MATRIX_PATTERN.shape), 0.0)
    w[np.diag_indices_from(w)] = 10.0 + rng.uniform(0.0, 1.0, S.N_STATES)
    return w


def test_symbolic_factorisation_holds_every_fill_in():
    rng = np.random.default_rng(23)
    for _ in range(20):
        w = _random_on_pattern(rng)
        ok, sparse = _sparse_lu(w)
        assert ok
        dense = _dense_in_order(w)
        assert not np.any((dense != 0.0) & ~la.FILLED)
        assert np.allclose(sparse[la.FILLED], dense[la.FILLED], rtol=1e-12, atol=1e-14)


def test_minimum_degree_order_saves_fill_and_operations():
    natural, _, _ = la.symbolic_factor(la.MATRIX_PATTERN, list(range(S.N_STATES)))
    fill = int(la.FILLED.sum() - la.MATRIX_PATTERN.sum())
    assert fill < natural.sum() - la.MATRIX_PATTERN.sum()
    n = S.N_STATES
    dense_ops = sum((n - k - 1) * (n - k) for k in range(n))  # multipliers and updates
    assert la.FACTOR_OPERATIONS < dense_ops / 4
    assert sorted(la.ORDER.tolist()) == list(range(n))


def test_sparse_solution_equals_the_pivoted_dense_one_along_every_scenario():
    scales = np.array(S.STATE_SCALES)
    rng = np.random.default_rng(7)
    solve = jit(la.lu_solve_sparse)
    form = jit(la.form_matrix)
    worst, fallbacks, compared = 0.0, 0, 0
    for _label, t, tseg, y, q, arr in _points(per_run=40):
        jac = _analytic(t, tseg, y.copy(), q, arr)
        for h in (1e-7, 1e-5, 1e-3, 1e-2):
            w = np.zeros((S.N_STATES, S.N_STATES))
            form(jac, 1.0 / (h * GAMMA), w)
            ok, lu = _sparse_lu(w)
            if not ok:
                fallbacks += 1
                continue
            b = rng.normal(size=S.N_STATES) / scales  # a right-hand side of f's size
            x = b.copy()
            solve(lu, x)
            ref = np.linalg.solve(np.eye(S.N_STATES) / (h * GAMMA) - jac, b)
            err = np.abs(x - ref) / scales
            worst = max(worst, err.max() / (np.abs(ref) / scales).max())
            compared += 1
    assert fallbacks == 0
    assert compared > 1000
    assert worst <= 1e-9, worst


@pytest.mark.parametrize("bad", [0.0, np.nan, np.inf])
def test_a_lost_or_non_finite_pivot_falls_back(bad):
    w = _random_on_pattern(np.random.default_rng(1))
    k = int(la.ORDER[3])
    w[k, k] = bad
    ok, _ = _sparse_lu(w)
    assert not ok


def test_cancellation_in_a_pivot_falls_back():
    """A pivot that is the small difference of large terms: 1 − (1 − 1e-12) lost 12 digits."""
    w = np.zeros((S.N_STATES, S.N_STATES))
    w[np.diag_indices_from(w)] = 1.0
    r = next(r for r in range(S.N_STATES) if la.DIAG_START[r + 1] > la.DIAG_START[r])
    k, i = int(la.ORDER[r]), int(la.DIAG[la.DIAG_START[r]])
    w[i, k] = 1.0
    w[k, i] = 1.0 - 1e-12  # u_ii = 1 − 1·(1 − 1e-12)
    assert _sparse_lu(w)[0] is False
    w[k, i] = 0.5  # u_ii = 0.5: no cancellation to speak of
    assert _sparse_lu(w)[0] is True
