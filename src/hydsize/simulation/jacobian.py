"""The circuit's Jacobian ∂f/∂y by grouped forward differences (docs/simulation.md, Solver).

The solver needs J = ∂f/∂y at every step.  Differencing one state at a time costs one
evaluation of the right-hand side per state, about nine tenths of the solver's time.  But
each derivative reads only a few states: the relief poppet's acceleration does not read the
cylinder position, the controller's integral does not read a pressure.  States that no single
derivative reads together can be perturbed *at once*, and every entry is still read off
exactly (Curtis, Powell & Reid, "On the estimation of sparse Jacobian matrices", J. Inst.
Maths Applics 13 (1974) 117–119; the groups are a colouring of the column-intersection graph,
Coleman & Moré, SIAM J. Numer. Anal. 20 (1983) 187–209).  Perturbation, step and quotient
are those of the one-at-a-time difference, so every entry is the same number.

:data:`READS` is the structure of :func:`hydsize.simulation.model.evaluate`: for each state
derivative, the states its code reads (through the component laws).  A superset is safe, a
missing state is not: a test differences the model one state at a time along every bundled
scenario and model option and finds no entry outside it.

One row is dense: dV_comp/dt = Σ_i V_i ṗ_i / β sums every oil node.  It is left out of the
grouping and differenced term by term (the work slots ``states.W_COMP_*``), each term having
the structure of its node's pressure row; the sum of the terms' differences is the row's
difference, up to rounding.
"""

from __future__ import annotations

import math

import numpy as np

from hydsize.components._kernel import kernel
from hydsize.simulation.model import evaluate
from hydsize.simulation.states import (
    DU_C,
    E_INT,
    EPS_PUMP,
    K_BETA,
    N_STATES,
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    STATE_NAMES,
    U_C,
    V_ACC,
    V_C,
    V_COMP,
    V_LOST,
    V_R,
    V_RV,
    W_COMP_A,
    W_COMP_ACC,
    W_COMP_B,
    W_COMP_IN,
    W_COMP_OUT,
    W_COMP_RV,
    W_COMP_S,
    W_COMP_T,
    X_C,
    X_R,
    X_RV,
    Z_R,
)

# flows read by several derivatives (model.evaluate)
_EDGES_A = (U_C, P_S, P_A, P_T)  # q_PA, q_AT
_EDGES_B = (U_C, P_S, P_B, P_T)  # q_PB, q_BT
_VALVE_EDGES = (U_C, P_S, P_T, P_A, P_B)  # all four, and q_pilot (p_S, p_T)
_RELIEF_OUT = (X_RV, P_RV, P_T)  # q_rv,out through the seat
_SUCTION = (P_T, P_IN)  # q_suction
_Q_T_NET = _RELIEF_OUT + _VALVE_EDGES + _SUCTION  # every flow into T but the piston's

#: For each state derivative, the states :func:`~hydsize.simulation.model.evaluate` reads.
READS: dict[int, tuple[int, ...]] = {
    X_C: (V_C,),
    V_C: (X_C, V_C, P_A, P_B),  # pressures, friction, end stops
    P_A: (X_C, V_C) + _EDGES_A,  # (3.3): V_A(x_c), A v_c, q_PA − q_AT
    P_B: (X_C, V_C) + _EDGES_B,  # (3.4)
    U_C: (DU_C,),
    DU_C: (X_C, E_INT, U_C, DU_C),  # command from e = x_ref − x_c and ∫e
    E_INT: (X_C, E_INT),  # anti-windup reads the unsaturated command
    P_S: (X_R, V_R, P_OUT, P_S, V_ACC, P_RV) + _VALVE_EDGES,  # (3.31)
    P_T: (X_R, V_R) + _Q_T_NET,  # (3.34)
    X_R: (V_R,),
    # pressures, seals (each at its own pressure, deflection z_R), stops, oil-column damping
    V_R: (X_R, V_R, P_S, Z_R) + _Q_T_NET,
    V_ACC: (P_S, V_ACC),  # (3.16), with the oil compressibility (3.15)
    P_RV: (P_S, P_RV) + _RELIEF_OUT,  # (3.25): inlet orifice (3.28), seat (3.30)
    X_RV: (V_RV,),
    V_RV: (X_RV, V_RV, P_RV, P_T),  # (3.24): pressure, spring, flow force, seat contact
    P_IN: (EPS_PUMP, P_OUT) + _SUCTION,  # (3.19): suction, leakage, ε D n
    P_OUT: (EPS_PUMP, P_OUT, P_S, P_IN),  # (3.20): ε D n, outlet port, leakage
    EPS_PUMP: (EPS_PUMP, P_OUT),  # swash plate toward the compensator's target
    V_LOST: (P_S,),  # external leak S → outside (events)
    Z_R: (V_R, Z_R, P_S, P_T),  # seal deflection (components/seal.py (3)): z_ss from F_C(p)
}

#: The node each term of dV_comp/dt belongs to, in work-slot order W_COMP_A … W_COMP_ACC:
#: term i reads what that node's derivative reads (the accumulator's: V_acc's).
TERM_SLOTS = np.array([W_COMP_A, W_COMP_B, W_COMP_S, W_COMP_T, W_COMP_RV, W_COMP_IN,
                       W_COMP_OUT, W_COMP_ACC], dtype=np.int64)
TERM_ROWS = np.array([P_A, P_B, P_S, P_T, P_RV, P_IN, P_OUT, V_ACC], dtype=np.int64)


def pattern() -> np.ndarray:
    """Boolean N×N matrix: ``[i, j]`` when derivative i reads state j (:data:`READS`)."""
    pat = np.zeros((N_STATES, N_STATES), dtype=np.bool_)
    for row, cols in READS.items():
        pat[row, list(cols)] = True
    return pat


def groups(pat: np.ndarray) -> list[list[int]]:
    """States that can be perturbed together: no row of ``pat`` reads two of one group.

    Greedy colouring of the column-intersection graph, the columns taken by decreasing
    degree (Coleman & Moré 1983, "largest first"); columns no row reads are left out (their
    entries are zero).  Deterministic.
    """
    n = pat.shape[1]
    conflict = (pat.T.astype(np.int64) @ pat.astype(np.int64)) > 0
    used = [j for j in range(n) if pat[:, j].any()]
    order = sorted(used, key=lambda j: (-int(conflict[j].sum()), j))
    out: list[list[int]] = []
    for j in order:
        for g in out:
            if not any(conflict[j, k] for k in g):
                g.append(j)
                break
        else:
            out.append([j])
    return [sorted(g) for g in out]


def _check() -> None:
    missing = [STATE_NAMES[i] for i in range(N_STATES) if i not in READS and i != V_COMP]
    if missing:  # pragma: no cover - a state added to the model but not here
        raise AssertionError(f"jacobian.READS lacks the derivative of {missing}")
    if any(V_COMP in cols for cols in READS.values()) or V_COMP in READS:
        raise AssertionError("V_comp is bookkeeping: no derivative reads it")  # pragma: no cover


_check()
PATTERN = pattern()
_GROUPS = groups(PATTERN)
#: number of evaluations one Jacobian costs (one per group)
N_GROUPS = len(_GROUPS)
GROUP_START = np.cumsum([0] + [len(g) for g in _GROUPS]).astype(np.int64)
GROUP_COLS = np.array([j for g in _GROUPS for j in g], dtype=np.int64)
_rows = [np.nonzero(PATTERN[:, j])[0] for j in range(N_STATES)]
ROW_START = np.cumsum([0] + [len(r) for r in _rows]).astype(np.int64)
ROWS = np.concatenate(_rows).astype(np.int64)
#: [j, m]: term m of dV_comp/dt reads state j
TERM_READS = np.ascontiguousarray(PATTERN[TERM_ROWS, :].T)
#: √ε of float64, the relative finite-difference step (also the solver's ∂f/∂t step)
SQRT_EPS = math.sqrt(2.220446049250313e-16)
del _rows


@kernel
def jacobian(t: float, t_seg: float, y: np.ndarray, q: np.ndarray, rt: np.ndarray,
             rx: np.ndarray, kind: int, lt: np.ndarray, lf: np.ndarray, scales: np.ndarray,
             f0: np.ndarray, sig0: np.ndarray, f1: np.ndarray, sig1: np.ndarray,
             d: np.ndarray, saved: np.ndarray, jac: np.ndarray) -> int:
    """J = ∂f/∂y at (t, y) into ``jac`` by grouped forward differences; returns the
    evaluations made.

    ``f0``, ``sig0``: f and the work signals at (t, y), already evaluated (``sig`` of length
    ``states.N_WORK``).  Entries no derivative reads are not written: ``jac`` must hold zeros
    there (start from a zero matrix).  Step per state d_j = √ε · max(|y_j|, scale_j), the
    quotient (f_i(y + d) − f_i(y)) / d_j.  ``y`` is perturbed and restored exactly; ``f1``,
    ``sig1``, ``d`` and ``saved`` (length N_STATES) are scratch.
    """
    inv_beta = 1.0 / q[K_BETA]
    for g in range(N_GROUPS):
        for m in range(GROUP_START[g], GROUP_START[g + 1]):
            j = GROUP_COLS[m]
            saved[j] = y[j]
            d[j] = SQRT_EPS * max(abs(y[j]), scales[j])
            y[j] = saved[j] + d[j]
        evaluate(t, t_seg, y, q, rt, rx, kind, lt, lf, f1, sig1)
        for m in range(GROUP_START[g], GROUP_START[g + 1]):
            j = GROUP_COLS[m]
            y[j] = saved[j]
            for r in range(ROW_START[j], ROW_START[j + 1]):
                i = ROWS[r]
                jac[i, j] = (f1[i] - f0[i]) / d[j]
            s = 0.0
            for k in range(TERM_SLOTS.shape[0]):
                if TERM_READS[j, k]:
                    s += sig1[TERM_SLOTS[k]] - sig0[TERM_SLOTS[k]]
            jac[V_COMP, j] = s * inv_beta / d[j]
    return N_GROUPS
