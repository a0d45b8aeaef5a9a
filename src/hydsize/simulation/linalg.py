"""The solver's linear algebra: LU of the iteration matrix W = I/(hγ) − J (docs/simulation.md §5).

Every Rosenbrock step solves four systems with W.  J has the circuit's structure (each
derivative reads a few states, :data:`hydsize.simulation.jacobian.READS`), so W has 103
non-zeros of 441.  Eliminated in a *minimum-degree* order (the pivot with the fewest
neighbours first; Tinney & Walker, "Direct solutions of sparse network equations by optimally
ordered triangular factorization", Proc. IEEE 55 (1967) 1801–1809; George & Liu, *Computer
Solution of Large Sparse Positive Definite Systems*, 1981, ch. 5) the factors gain only 13
fill-ins, and a factorisation costs 180 multiply-adds instead of the dense 3 080.  The order
and the fill are fixed (the structure does not change), so they are worked out once, here,
in Python, and the compiled factorisation only walks index lists — as KPP's generated
Rosenbrock solvers do for the same method (Sandu et al. 1997; Damian et al., "The kinetic
preprocessor KPP", Comput. Chem. Eng. 26 (2002) 1567–1579).

**Pivots on the diagonal.**  Like KPP's, the sparse factorisation does not pivot: it takes
the diagonal of W, in the fixed order.  Its pivots do not depend on the states' units (a
diagonal scaling D W D⁻¹ of the states leaves them unchanged, where partial pivoting in SI
units compares pascals with metres).  W = I/(hγ) − J starts diagonal for small h and the
circuit's dissipation keeps its pivots from vanishing; should one lose more than 8 of its 16
digits to cancellation (|u_kk| ≤ 1e-8 · (|w_kk| + Σ|l_ki u_ik|)), or not be finite, the
solver factors that step's W densely with partial pivoting instead (:func:`lu_factor`), and
counts it.  A test compares the two factorisations' solutions along every bundled scenario.
"""

from __future__ import annotations

import math

import numpy as np

from hydsize.components._kernel import kernel
from hydsize.simulation.jacobian import PATTERN, TERM_READS
from hydsize.simulation.states import N_STATES, V_ACC, V_COMP, X_C, X_R

#: A pivot that lost more than this fraction of its magnitude to cancellation sends the
#: step to the dense, pivoted factorisation (8 of float64's 16 digits).
CANCELLATION = 1e-8


def matrix_pattern() -> np.ndarray:
    """Boolean N×N structure of W = I/(hγ) − J: the declared structure of J
    (:data:`~hydsize.simulation.jacobian.PATTERN`), the bookkeeping row dV_comp/dt (which
    sums every oil node's row and the volumes' dependence on x_c, x_R, V_acc) and the
    diagonal."""
    pat = PATTERN.copy()
    pat[V_COMP, :] = TERM_READS.any(axis=1)
    pat[V_COMP, [X_C, X_R, V_ACC]] = True
    np.fill_diagonal(pat, True)
    return pat


def minimum_degree_order(pat: np.ndarray) -> list[int]:
    """Elimination order: repeatedly the node of least degree in the graph of pat + patᵀ,
    its neighbours then joined into a clique (the fill its elimination makes); ties to the
    lower index.  Deterministic."""
    n = pat.shape[0]
    graph = pat | pat.T
    np.fill_diagonal(graph, False)
    alive = list(range(n))
    order: list[int] = []
    while alive:
        k = min(alive, key=lambda j: (int(graph[j, alive].sum()), j))
        near = [j for j in alive if graph[k, j]]
        for a in near:
            for b in near:
                if a != b:
                    graph[a, b] = True
        alive.remove(k)
        order.append(k)
    return order


def symbolic_factor(pat: np.ndarray, order: list[int]) -> tuple[np.ndarray, list[list[int]],
                                                                list[list[int]]]:
    """(filled pattern, rows below each pivot, columns right of each pivot), in state
    indices; pivot k of ``order`` eliminates the rows listed for it, over the columns listed
    for it (each list in elimination order)."""
    filled = pat.copy()
    rank = {s: r for r, s in enumerate(order)}
    below: list[list[int]] = []
    right: list[list[int]] = []
    for r, k in enumerate(order):
        later = order[r + 1:]
        rows = [i for i in later if filled[i, k]]
        cols = [j for j in later if filled[k, j]]
        for i in rows:
            for j in cols:
                filled[i, j] = True
        below.append(sorted(rows, key=rank.__getitem__))
        right.append(sorted(cols, key=rank.__getitem__))
    return filled, below, right


def _flat(lists: list[list[int]]) -> tuple[np.ndarray, np.ndarray]:
    start = np.cumsum([0] + [len(x) for x in lists]).astype(np.int64)
    flat = np.array([i for x in lists for i in x], dtype=np.int64)
    return start, flat


MATRIX_PATTERN = matrix_pattern()
_order = minimum_degree_order(MATRIX_PATTERN)
FILLED, _below, _right = symbolic_factor(MATRIX_PATTERN, _order)
#: the elimination order (state indices)
ORDER = np.array(_order, dtype=np.int64)
BELOW_START, BELOW = _flat(_below)
RIGHT_START, RIGHT = _flat(_right)
#: per pivot: the rows whose diagonal its elimination updates (below ∩ right)
_diag = [sorted(set(b) & set(c), key=_order.index) for b, c in zip(_below, _right, strict=True)]
DIAG_START, DIAG = _flat(_diag)
ENTRY_ROW, ENTRY_COL = (a.astype(np.int64) for a in np.nonzero(FILLED))
#: multiply-adds of one factorisation (multipliers included)
FACTOR_OPERATIONS = int(sum(len(b) * (len(c) + 1) for b, c in zip(_below, _right, strict=True)))
del _order, _below, _right, _diag


@kernel
def form_matrix(jac: np.ndarray, diagonal: float, w: np.ndarray) -> None:
    """W = diagonal·I − J on the filled structure (fill-ins reset to 0; ``jac`` is 0 there)."""
    for m in range(ENTRY_ROW.shape[0]):
        i = ENTRY_ROW[m]
        j = ENTRY_COL[m]
        w[i, j] = -jac[i, j]
    for i in range(N_STATES):
        w[i, i] += diagonal


@kernel
def lu_factor_sparse(w: np.ndarray, magnitude: np.ndarray) -> bool:
    """In-place LU of ``w`` (from :func:`form_matrix`) on the fixed structure, diagonal
    pivots in :data:`ORDER`; False when a pivot is not finite or lost its digits to
    cancellation (:data:`CANCELLATION`).  ``magnitude`` (length N) is scratch."""
    for i in range(N_STATES):
        magnitude[i] = abs(w[i, i])
    for r in range(N_STATES):
        k = ORDER[r]
        pivot = w[k, k]
        if not math.isfinite(pivot) or abs(pivot) <= CANCELLATION * magnitude[k]:
            return False
        inv = 1.0 / pivot
        for m in range(BELOW_START[r], BELOW_START[r + 1]):
            i = BELOW[m]
            w[i, k] *= inv
            f = w[i, k]
            for c in range(RIGHT_START[r], RIGHT_START[r + 1]):
                j = RIGHT[c]
                w[i, j] -= f * w[k, j]
        for m in range(DIAG_START[r], DIAG_START[r + 1]):
            i = DIAG[m]
            magnitude[i] += abs(w[i, k] * w[k, i])
    return True


@kernel
def lu_solve_sparse(w: np.ndarray, b: np.ndarray) -> None:
    """Solve W x = b in place with the factors of :func:`lu_factor_sparse`."""
    for r in range(N_STATES):
        k = ORDER[r]
        bk = b[k]
        if bk != 0.0:
            for m in range(BELOW_START[r], BELOW_START[r + 1]):
                i = BELOW[m]
                b[i] -= w[i, k] * bk
    for r in range(N_STATES - 1, -1, -1):
        k = ORDER[r]
        s = b[k]
        for c in range(RIGHT_START[r], RIGHT_START[r + 1]):
            j = RIGHT[c]
            s -= w[k, j] * b[j]
        b[k] = s / w[k, k]


@kernel
def lu_factor(a: np.ndarray, piv: np.ndarray) -> bool:
    """In-place dense LU with partial pivoting; False if singular (the fallback of
    :func:`lu_factor_sparse`)."""
    n = a.shape[0]
    for k in range(n):
        p = k
        m = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > m:
                m = abs(a[i, k])
                p = i
        piv[k] = p
        if m == 0.0 or not math.isfinite(m):
            return False
        if p != k:
            for j in range(n):
                tmp = a[k, j]
                a[k, j] = a[p, j]
                a[p, j] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[i, k] *= inv
            f = a[i, k]
            if f != 0.0:
                for j in range(k + 1, n):
                    a[i, j] -= f * a[k, j]
    return True


@kernel
def lu_solve(a: np.ndarray, piv: np.ndarray, b: np.ndarray) -> None:
    """Solve in place with the factors of :func:`lu_factor`."""
    n = a.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            tmp = b[k]
            b[k] = b[p]
            b[p] = tmp
    for i in range(n):
        s = b[i]
        for j in range(i):
            s -= a[i, j] * b[j]
        b[i] = s
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= a[i, j] * b[j]
        b[i] = s / a[i, i]
