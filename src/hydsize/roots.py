"""Root finders for the simulator's initial state, without importing scipy.optimize.

``import scipy.optimize`` takes 0.3–0.5 s on the 2-core reference machine (issue 11;
measured again for issue 22: 1.50 billion instructions, 0.45–0.5 s CPU, where a whole
``hydsize simulate --example thesis-as-built`` takes 2.14 billion), several times the 10 s
step's whole solve, only to find the pressurised equilibrium (the relief valve's static
opening, then every state).  These two small solvers do that job;
:func:`solve_root` falls back to scipy's MINPACK ``hybr`` (the method used before) whenever
Newton's method does not converge, so the equilibrium is never less robust than it was.
Plain numerics on floats and NumPy arrays: any layer may use it (the components do).

* :func:`brentq` — Brent's method on a bracket (Brent 1973, *Algorithms for Minimization
  without Derivatives*, ch. 4), translated from ``scipy.optimize.brentq``'s C code.
* :func:`solve_root` — Newton's method with a given or a forward-difference Jacobian and a
  backtracking line search on ‖r‖² (Dennis & Schnabel 1996, *Numerical Methods for
  Unconstrained Optimization and Nonlinear Equations*, §6.3).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

_EPS = float(np.finfo(float).eps)
#: A residual this many times ``ftol`` is accepted as converged when round-off stops
#: Newton's method (no step changes x, or none lowers ‖r‖).
_ROUND_OFF_FACTOR = 1e3


def brentq(f: Callable[[float], float], a: float, b: float, *, xtol: float = 2e-12,
           rtol: float = 4 * _EPS, maxiter: int = 100) -> float:
    """A root of ``f`` in [a, b], where f(a) and f(b) differ in sign.

    The iteration of scipy's ``brentq`` (scipy/optimize/Zeros/brentq.c), step for step, so
    it returns the same root with the same defaults.

    Raises
    ------
    ValueError
        If f(a) and f(b) have the same sign (as ``scipy.optimize.brentq``).
    RuntimeError
        If it does not converge in ``maxiter`` iterations.
    """
    xpre, xcur = float(a), float(b)
    fpre, fcur = f(xpre), f(xcur)
    if fpre * fcur > 0:
        raise ValueError("f(a) and f(b) must have different signs")
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    xblk = fblk = spre = scur = 0.0
    for _ in range(maxiter):
        if fpre != 0 and fcur != 0 and (math.copysign(1.0, fpre) != math.copysign(1.0, fcur)):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:  # interpolate
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:  # extrapolate
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):  # good short step
                spre, scur = scur, stry
            else:  # bisect
                spre = scur = sbis
        else:  # bisect
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = f(xcur)
    raise RuntimeError(f"brentq did not converge in {maxiter} iterations")


@dataclass(frozen=True)
class RootResult:
    """Solution of :func:`solve_root` (the fields of scipy's ``OptimizeResult`` used)."""

    x: np.ndarray
    success: bool
    message: str
    method: str


def newton(fun: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, *, ftol: float = 1e-12,
           max_iter: int = 60,
           jac: Callable[[np.ndarray], np.ndarray] | None = None) -> RootResult:
    """Newton's method with backtracking; the Jacobian ``jac(x)`` if given, else forward
    differences.

    Converged when max |fun(x)| ≤ ``ftol`` (the residuals are expected to be scaled to
    order one), or, with max |fun(x)| ≤ 1000·``ftol`` (round-off), when a full Newton step
    no longer changes x (relative 1e-15) or no step of the line search lowers ‖fun(x)‖.
    """
    x = np.array(x0, dtype=float)
    r = np.asarray(fun(x), dtype=float)
    n = x.size
    fd = np.empty((r.size, n))
    for it in range(max_iter):
        if not np.all(np.isfinite(r)):
            return RootResult(x, False, "non-finite residual", "newton")
        if np.max(np.abs(r)) <= ftol:
            return RootResult(x, True, f"converged in {it} Newton iterations", "newton")
        if jac is not None:
            jm = np.asarray(jac(x), dtype=float)
        else:
            jm = fd
            for j in range(n):
                h = math.sqrt(_EPS) * max(abs(x[j]), 1.0)
                xj = x.copy()
                xj[j] += h
                jm[:, j] = (np.asarray(fun(xj), dtype=float) - r) / h
        try:
            step = np.linalg.solve(jm, -r)
        except np.linalg.LinAlgError:
            return RootResult(x, False, "singular Jacobian", "newton")
        norm0 = float(r @ r)
        lam = 1.0
        for _ in range(30):
            x_new = x + lam * step
            r_new = np.asarray(fun(x_new), dtype=float)
            if np.all(np.isfinite(r_new)) and float(r_new @ r_new) < norm0:
                break
            lam *= 0.5
        else:  # no step lowers ‖r‖: converged to round-off if r is already that small
            ok = _at_round_off(r, ftol)
            return RootResult(x, ok, "line search failed" + (" at round-off" if ok else ""),
                              "newton")
        if np.all(np.abs(x_new - x) <= 1e-15 * (1.0 + np.abs(x))):
            ok = _at_round_off(r_new, ftol)
            return RootResult(x_new, ok, "step below round-off", "newton")
        x, r = x_new, r_new
    return RootResult(x, False, f"no convergence in {max_iter} Newton iterations", "newton")


def _at_round_off(r: np.ndarray, ftol: float) -> bool:
    """Whether a residual Newton cannot lower further is small enough to accept."""
    return bool(np.max(np.abs(r)) <= _ROUND_OFF_FACTOR * ftol)


def solve_root(fun: Callable[[np.ndarray], np.ndarray], x0: np.ndarray,
               jac: Callable[[np.ndarray], np.ndarray] | None = None) -> RootResult:
    """A root of ``fun``: :func:`newton` (with the Jacobian ``jac`` if given, then, should
    that fail, with forward differences), or scipy's MINPACK hybrid Powell method
    (``scipy.optimize.root(method="hybr", xtol=1e-13)``) when Newton fails."""
    if jac is not None:
        sol = newton(fun, x0, jac=jac)
        if sol.success:
            return sol
    sol = newton(fun, x0)
    if sol.success:
        return sol
    from scipy import optimize

    hy = optimize.root(fun, x0, method="hybr", options={"xtol": 1e-13})
    return RootResult(np.asarray(hy.x, dtype=float), bool(hy.success), str(hy.message),
                      "hybr")
