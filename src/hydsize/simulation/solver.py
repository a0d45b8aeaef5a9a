"""An adaptive, L-stable Rosenbrock integrator (RODAS3) compiled with numba.

Method: RODAS3 of Sandu et al. (1997), *Benchmarking stiff ODE solvers for atmospheric
chemistry problems II: Rosenbrock solvers*, Atmos. Environ. 31, 3459–3472 (coefficients as in
KPP's ``Rodas3``): 4 stages, order 3, stiffly accurate and L-stable, with an embedded order-2
error estimate.  Each step solves (I/(hγ) − J) K_i = f(t + α_i h, y + Σ a_ij K_j)
+ Σ (c_ij / h) K_j + h γ_i ∂f/∂t with one LU factorisation (γ = 1/2).

J = ∂f/∂y and ∂f/∂t are computed by forward differences of the compiled right-hand side,
which keeps the Jacobian exactly consistent with the model; the states no derivative reads
together are perturbed at once (:mod:`hydsize.simulation.jacobian`: 10 evaluations for the
20 states, each of well under a microsecond).  Error control: weighted RMS norm with weights
atol·scale_i + rtol·max(|y_i|, |y_new,i|), step factor 0.9·err^(−1/3) limited to [0.2, 6].
The step never crosses a breakpoint of the reference (``tstops``) so piecewise-constant
references are exact.
"""

from __future__ import annotations

import math

import numpy as np

from hydsize.components._kernel import kernel
from hydsize.simulation.jacobian import SQRT_EPS, jacobian, jacobian_analytic
from hydsize.simulation.linalg import (
    form_matrix,
    lu_factor,
    lu_factor_sparse,
    lu_solve,
    lu_solve_sparse,
)
from hydsize.simulation.model import depends_on_time, evaluate
from hydsize.simulation.states import N_STATES, N_WORK, P_A, P_B, P_IN, P_OUT, P_RV, P_S, P_T

METHOD = ("RODAS3 (Sandu et al. 1997), L-stable Rosenbrock order 3(2), numba, analytic "
          "Jacobian")
#: The method with the finite-difference Jacobian (``simulate(..., jacobian=...)``).
METHOD_FD = ("RODAS3 (Sandu et al. 1997), L-stable Rosenbrock order 3(2), numba, "
             "finite-difference Jacobian")

#: ``jacobian_kind`` of :func:`integrate`: J from the component laws' partial derivatives
#: (simulation/jacobian.py ``jacobian_analytic``) or by grouped forward differences.
JACOBIAN_ANALYTIC = 0
JACOBIAN_FD = 1

STATUS_DONE = 0
STATUS_BUFFER_FULL = 1
STATUS_STEP_TOO_SMALL = 2
STATUS_MAX_STEPS = 3
STATUS_ABSURD = 4

#: A gauge pressure beyond ±1e10 Pa (100 kbar) is taken as the solution blowing up.
ABSURD_PRESSURE = 1e10

# RODAS3 coefficients (Sandu et al. 1997; KPP Rodas3)
_A31, _A41, _A43 = 2.0, 2.0, 1.0
_C21, _C31, _C32, _C41, _C42, _C43 = 4.0, 1.0, -1.0, 1.0, -1.0, -8.0 / 3.0
_M1, _M3, _M4 = 2.0, 1.0, 1.0
_G1, _G2 = 0.5, 1.5
_GAMMA = 0.5
_ELO = 3.0


@kernel
def _solve(w: np.ndarray, piv: np.ndarray, b: np.ndarray, dense: bool) -> None:
    if dense:
        lu_solve(w, piv, b)
    else:
        lu_solve_sparse(w, b)


@kernel(entry="void(f8, f8, f8[::1], f8[::1], f8[::1], f8[::1], i8, f8[::1], f8[::1], "
              "f8[::1], f8[::1], f8[:, ::1])")
def evaluate_with_jacobian(t: float, t_seg: float, y: np.ndarray, q: np.ndarray,
                           rt: np.ndarray, rx: np.ndarray, kind: int, lt: np.ndarray,
                           lf: np.ndarray, dydt: np.ndarray, sig: np.ndarray,
                           jac: np.ndarray) -> None:
    """f(t, y) into ``dydt``, the work signals into ``sig`` (length ``states.N_WORK``) and
    the analytic J = ∂f/∂y into ``jac``: one call from Python for Newton's method on the
    equilibrium (:func:`hydsize.simulation.run.equilibrium_state`)."""
    evaluate(t, t_seg, y, q, rt, rx, kind, lt, lf, dydt, sig)
    jacobian_analytic(t, t_seg, y, q, rt, rx, kind, lt, lf, dydt, sig, jac)


@kernel(entry="Tuple((i8, f8, f8, i8, i8))(f8, f8, f8[::1], f8, f8, f8, f8[::1], f8, i8, "
              "f8[::1], f8[::1], f8[::1], i8, f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], "
              "f8[:, ::1], i8[::1], i8)")
def integrate(t: float, t_end: float, y0: np.ndarray, h: float, rtol: float, atol: float,
              scales: np.ndarray, h_max: float, max_steps: int, q: np.ndarray, rt: np.ndarray,
              rx: np.ndarray, kind: int, lt: np.ndarray, lf: np.ndarray, tstops: np.ndarray,
              out_t: np.ndarray, out_tseg: np.ndarray, out_y: np.ndarray,
              counters: np.ndarray, jacobian_kind: int) -> tuple[int, float, float, int, int]:
    """Integrate from ``t`` to ``t_end``; store every accepted step in the ``out_*`` buffers.

    Returns (status, t reached, next step size, rows stored, index of the bad state or −1).
    ``counters`` accumulates [nfev, njev, accepted, rejected, lu, dense lu] in place (the
    last: factorisations that fell back from the sparse LU to the dense one).
    """
    n = N_STATES
    y = y0.copy()
    f0 = np.empty(n)
    f1 = np.empty(n)
    dfdt = np.empty(n)
    sig = np.empty(N_WORK)
    sig1 = np.empty(N_WORK)
    dj = np.empty(n)
    saved = np.empty(n)
    jac = np.zeros((n, n))  # entries no derivative reads stay 0 (jacobian.jacobian)
    w = np.zeros((n, n))  # entries outside the LU's structure stay 0 (linalg.form_matrix)
    piv = np.empty(n, dtype=np.int64)
    mag = np.empty(n)
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    ys = np.empty(n)
    ynew = np.empty(n)
    cap = out_t.shape[0]
    stored = 0
    steps = 0
    bad = -1
    istop = 0
    while t < t_end:
        if stored >= cap:
            return STATUS_BUFFER_FULL, t, h, stored, -1
        if steps >= max_steps:
            return STATUS_MAX_STEPS, t, h, stored, bad
        # next breakpoint strictly after t (tstops sorted ascending)
        while istop < tstops.shape[0] and tstops[istop] <= t * (1.0 + 1e-14) + 1e-14:
            istop += 1
        t_stop = t_end
        if istop < tstops.shape[0] and tstops[istop] < t_end:
            t_stop = tstops[istop]
        t_seg = t
        # Jacobian at (t, y) (simulation/jacobian.py: analytic, or grouped forward
        # differences) and ∂f/∂t by a forward difference where f reads t at all
        evaluate(t, t_seg, y, q, rt, rx, kind, lt, lf, f0, sig)
        if jacobian_kind == JACOBIAN_FD:
            nj = jacobian(t, t_seg, y, q, rt, rx, kind, lt, lf, scales, f0, sig, f1, sig1, dj,
                          saved, jac)
        else:
            nj = jacobian_analytic(t, t_seg, y, q, rt, rx, kind, lt, lf, f0, sig, jac)
        dt = SQRT_EPS * max(abs(t), 1e-3)
        if depends_on_time(t, dt, t_seg, q, kind, lt):
            evaluate(t + dt, t_seg, y, q, rt, rx, kind, lt, lf, f1, sig1)
            for i in range(n):
                dfdt[i] = (f1[i] - f0[i]) / dt
            nj += 1
        else:
            for i in range(n):
                dfdt[i] = 0.0
        counters[0] += nj + 1
        counters[1] += 1
        while True:
            if h > h_max:
                h = h_max
            if t + h >= t_stop or t_stop - (t + h) < 1e-3 * h:
                h = t_stop - t
            h_min = 1e-14 * max(1.0, abs(t))
            if h < h_min:
                return STATUS_STEP_TOO_SMALL, t, h, stored, bad
            ghinv = 1.0 / (h * _GAMMA)
            # W = I/(hγ) − J: sparse LU on the circuit's structure (simulation/linalg.py);
            # dense with partial pivoting should a diagonal pivot lose its digits
            form_matrix(jac, ghinv, w)
            counters[4] += 1
            dense = not lu_factor_sparse(w, mag)
            ok = True
            if dense:
                counters[5] += 1
                for i in range(n):
                    for j in range(n):
                        w[i, j] = -jac[i, j]
                    w[i, i] += ghinv
                ok = lu_factor(w, piv)
            err = np.inf
            if ok:
                # stage 1
                for i in range(n):
                    k1[i] = f0[i] + h * _G1 * dfdt[i]
                _solve(w, piv, k1, dense)
                # stage 2 (a21 = 0: same f as stage 1)
                for i in range(n):
                    k2[i] = f0[i] + _C21 / h * k1[i] + h * _G2 * dfdt[i]
                _solve(w, piv, k2, dense)
                # stage 3
                for i in range(n):
                    ys[i] = y[i] + _A31 * k1[i]
                evaluate(t + h, t_seg, ys, q, rt, rx, kind, lt, lf, f1, sig)
                for i in range(n):
                    k3[i] = f1[i] + (_C31 * k1[i] + _C32 * k2[i]) / h
                _solve(w, piv, k3, dense)
                # stage 4
                for i in range(n):
                    ys[i] = y[i] + _A41 * k1[i] + _A43 * k3[i]
                evaluate(t + h, t_seg, ys, q, rt, rx, kind, lt, lf, f1, sig)
                for i in range(n):
                    k4[i] = f1[i] + (_C41 * k1[i] + _C42 * k2[i] + _C43 * k3[i]) / h
                _solve(w, piv, k4, dense)
                counters[0] += 2
                s = 0.0
                worst = 0.0
                finite = True
                for i in range(n):
                    ynew[i] = y[i] + _M1 * k1[i] + _M3 * k3[i] + _M4 * k4[i]
                    if not math.isfinite(ynew[i]):
                        finite = False
                        bad = i
                        break
                    wt = atol * scales[i] + rtol * max(abs(y[i]), abs(ynew[i]))
                    r = k4[i] / wt
                    r2 = r * r
                    if r2 > worst:
                        worst = r2
                        bad = i
                    s += r2
                if finite:
                    err = math.sqrt(s / n)
            if err <= 1.0:
                t = t_stop if h == t_stop - t else t + h
                for i in range(n):
                    y[i] = ynew[i]
                steps += 1
                counters[2] += 1
                out_t[stored] = t
                out_tseg[stored] = t_seg
                for i in range(n):
                    out_y[stored, i] = y[i]
                stored += 1
                for idx in (P_A, P_B, P_S, P_T, P_RV, P_IN, P_OUT):
                    if abs(y[idx]) > ABSURD_PRESSURE:
                        return STATUS_ABSURD, t, h, stored, idx
                fac = 0.9 * err ** (-1.0 / _ELO) if err > 0.0 else 6.0
                h = h * min(6.0, max(0.2, fac))
                break
            counters[3] += 1
            if math.isfinite(err):
                fac = 0.9 * err ** (-1.0 / _ELO)
                h = h * min(1.0, max(0.2, fac))
            else:
                h = h * 0.25
    return STATUS_DONE, t, h, stored, -1
