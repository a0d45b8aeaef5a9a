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

from hydsize.components import accumulator as acc
from hydsize.components import controller as ctl
from hydsize.components import cylinder as cyl
from hydsize.components import line as lin
from hydsize.components import orifice as ori
from hydsize.components import pump as pmp
from hydsize.components import relief_valve as rlf
from hydsize.components import seal as sl
from hydsize.components import servo_valve as sv
from hydsize.components._kernel import kernel
from hydsize.simulation import model
from hydsize.simulation.model import evaluate
from hydsize.simulation.states import (
    DU_C,
    E_INT,
    EPS_PUMP,
    K_ACC_COEF,
    K_ACC_EMPTY,
    K_ACC_GAMMA,
    K_ACC_OIL_COMP,
    K_ACC_V0,
    K_AREA,
    K_AREA_B,
    K_BETA,
    K_FBLEND,
    K_FMODEL,
    K_FV,
    K_K_EDGE,
    K_K_EDGE_B,
    K_K_LEAK,
    K_K_LEAK_B,
    K_K_LEAK_LAM,
    K_K_LEAK_LAM_B,
    K_K_PILOT,
    K_KI,
    K_KP,
    K_MASS,
    K_NU,
    K_OMEGA_V,
    K_P_AMB,
    K_P_TR,
    K_PUMP_CONTROL,
    K_PUMP_D,
    K_PUMP_KLEAK,
    K_PUMP_N,
    K_PUMP_OUT_COEF,
    K_PUMP_PC,
    K_PUMP_PC_BAND,
    K_PUMP_PC_TAU,
    K_PUMP_RAMP,
    K_PUMP_RIPPLE,
    K_PUMP_SUC_COEF,
    K_PUMP_V0,
    K_PUMP_V_IN,
    K_PUMP_V_OUT,
    K_R_AS,
    K_R_AT,
    K_R_B,
    K_R_BV,
    K_R_DELTA,
    K_R_FCP_S,
    K_R_FCP_T,
    K_R_FPR_S,
    K_R_FPR_T,
    K_R_MASS,
    K_R_RATIO,
    K_R_SIGMA0,
    K_R_SIGMA1,
    K_R_STROKE,
    K_R_VS,
    K_RHO,
    K_RV_ALPHA,
    K_RV_AREA_LAW,
    K_RV_B,
    K_RV_CD_SQ,
    K_RV_D,
    K_RV_JET_CD,
    K_RV_K,
    K_RV_MASS,
    K_RV_ORI_COEF,
    K_RV_SPRING_CHAMBER,
    K_RV_VOL,
    K_SEAT_K,
    K_STOP_DEPTH,
    K_STOP_K,
    K_STOP_ZETA,
    K_STROKE,
    K_SUC_BORE,
    K_SUC_LEN,
    K_SUC_ROUGH,
    K_U_NOM,
    K_UMAX,
    K_XI_V,
    N_STATES,
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    S_OPENING,
    S_P_GAS,
    S_Q_ACC,
    S_Q_SUCTION,
    S_V_A,
    S_V_B,
    S_V_S,
    S_V_T,
    S_X_REF,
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


@kernel
def _stop_partials(penetration_low: float, penetration_high: float, velocity: float,
                   stiffness: float, damping: float, depth: float) -> tuple[float, float]:
    """(∂F/∂x, ∂F/∂v) of a pair of end stops F = C(δ_lo, −v) − C(δ_hi, v) with
    δ_lo = x_lo − x and δ_hi = x − x_hi (the cylinder's and the bootstrap piston's)."""
    a_lo, b_lo = ori.contact_force_partials(penetration_low, -velocity, stiffness, damping, depth)
    a_hi, b_hi = ori.contact_force_partials(penetration_high, velocity, stiffness, damping, depth)
    return -a_lo - a_hi, -b_lo - b_hi


@kernel
def jacobian_analytic(t: float, t_seg: float, y: np.ndarray, q: np.ndarray, rt: np.ndarray,
                      rx: np.ndarray, kind: int, lt: np.ndarray, lf: np.ndarray,
                      f0: np.ndarray, sig0: np.ndarray, jac: np.ndarray) -> int:
    """J = ∂f/∂y at (t, y) into ``jac`` from the component laws' partial derivatives; returns
    the right-hand-side evaluations made (none).

    The chain rule through :func:`hydsize.simulation.model.evaluate`, law by law (each
    law's partials function sits next to it in :mod:`hydsize.components`).  A node of
    capacitance V/β with net inflow Q, ṗ = β Q/V, contributes

        ∂ṗ/∂y_j = (β ∂Q/∂y_j − ṗ ∂V/∂y_j) / V,

    and the bookkeeping row dV_comp/dt = Σ_i V_i ṗ_i/β (+ the accumulator's term) is
    Σ_i (V_i ∂ṗ_i/∂y_j + ṗ_i ∂V_i/∂y_j)/β.  ``f0`` and ``sig0`` are f and the work signals at
    (t, y) (:func:`evaluate`, as for :func:`jacobian`): the flows, volumes and the suction
    line's flow are read from them, not recomputed.  At a kink of a law (a clip, a contact
    starting, the seal's unloading) the derivative taken is the one on the side a forward
    difference sees.  Every entry outside :data:`PATTERN` and the bookkeeping row is 0; the
    whole matrix is written.
    """
    for i in range(N_STATES):
        for j in range(N_STATES):
            jac[i, j] = 0.0
    beta = q[K_BETA]
    p_tr = q[K_P_TR]
    x_c, v_c, p_a, p_b = y[X_C], y[V_C], y[P_A], y[P_B]
    p_s, p_t, x_r, v_r = y[P_S], y[P_T], y[X_R], y[V_R]
    p_rv, x_rv, v_rv, p_in, p_out = y[P_RV], y[X_RV], y[V_RV], y[P_IN], y[P_OUT]
    v_acc = y[V_ACC]
    ev_speed, ev_r_suc, ev_valve, ev_pump, _x0, k_ext, _load = model.event_terms(
        t, t_seg, q, 0.0, 0.0)

    # --- controller: e = x_ref − x_c, U_n = sat(K_P e + K_i ∫e) ---
    err = sig0[S_X_REF] - x_c
    u_raw = ctl.unsaturated_output(err, y[E_INT], q[K_KP], q[K_KI])
    d_sat = ctl.saturate_slope(u_raw, q[K_UMAX])
    jac[E_INT, X_C] = -ctl.integral_rate_slope(err, u_raw, q[K_UMAX])
    omega = q[K_OMEGA_V]
    w2 = omega * omega
    # --- servo valve (3.7): d²U_c/dt² = ω² (U_n − U_c) − 2 ξ ω dU_c/dt ---
    jac[U_C, DU_C] = 1.0
    jac[DU_C, X_C] = -w2 * d_sat * q[K_KP]
    jac[DU_C, E_INT] = w2 * d_sat * q[K_KI]
    jac[DU_C, U_C] = -w2
    jac[DU_C, DU_C] = -2.0 * q[K_XI_V] * omega
    u = sig0[S_OPENING]
    du = sv.opening_slope(y[U_C], q[K_U_NOM])
    g_pa, g_at, g_pb, g_bt, h_pa, h_at, h_pb, h_bt = sv.edge_flows_split_partials(
        u, p_s, p_t, p_a, p_b, q[K_K_EDGE], q[K_K_EDGE_B], q[K_K_LEAK] * ev_valve,
        q[K_K_LEAK_B] * ev_valve, q[K_K_LEAK_LAM] * ev_valve, q[K_K_LEAK_LAM_B] * ev_valve,
        p_tr)
    g_pil = q[K_K_PILOT] * ev_valve * ori.regularised_sqrt_slope(p_s - p_t, p_tr)

    # --- cylinder (3.1)–(3.6) ---
    area, area_b, mass = q[K_AREA], q[K_AREA_B], q[K_MASS]
    half = 0.5 * q[K_STROKE]
    c_stop = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_STOP_K] * mass)
    s_x, s_v = _stop_partials(-half - x_c, x_c - half, v_c, q[K_STOP_K], c_stop, q[K_STOP_DEPTH])
    jac[X_C, V_C] = 1.0
    jac[V_C, P_A] = area / mass
    jac[V_C, P_B] = -area_b / mass
    jac[V_C, X_C] = s_x / mass
    jac[V_C, V_C] = (s_v - cyl.friction_slope(v_c, q[K_FMODEL], q[K_FV], q[K_FBLEND])) / mass
    # (3.3): Q_A = q_PA − q_AT − A_A v_c, V_A = V_A0 + A_A (L/2 + x_c)
    v_a, v_b = sig0[S_V_A], sig0[S_V_B]
    k = beta / v_a
    jac[P_A, P_S] = k * g_pa
    jac[P_A, P_A] = -k * (g_pa + g_at)
    jac[P_A, P_T] = k * g_at
    jac[P_A, U_C] = k * (h_pa - h_at) * du
    jac[P_A, V_C] = -k * area
    jac[P_A, X_C] = -f0[P_A] * area / v_a
    # (3.4): Q_B = q_PB − q_BT + A_B v_c, V_B = V_B0 + A_B (L/2 − x_c)
    k = beta / v_b
    jac[P_B, P_S] = k * g_pb
    jac[P_B, P_B] = -k * (g_pb + g_bt)
    jac[P_B, P_T] = k * g_bt
    jac[P_B, U_C] = k * (h_pb - h_bt) * du
    jac[P_B, V_C] = k * area_b
    jac[P_B, X_C] = f0[P_B] * area_b / v_b

    # --- pump (3.17)–(3.23) ---
    compensated = q[K_PUMP_CONTROL] == pmp.CONTROL_COMPENSATED
    q_geo_full = (pmp.geometric_flow(q[K_PUMP_D], q[K_PUMP_N])
                  * pmp.speed_factor(t, q[K_PUMP_RAMP]) * ev_speed)  # ∂q_geo/∂ε
    if compensated:
        tau = q[K_PUMP_PC_TAU]
        jac[EPS_PUMP, EPS_PUMP] = -1.0 / tau
        jac[EPS_PUMP, P_OUT] = pmp.compensator_target_slope(p_out, q[K_PUMP_PC],
                                                            q[K_PUMP_PC_BAND]) / tau
    k_suc = q[K_PUMP_SUC_COEF] / math.sqrt(1.0 + ev_r_suc * q[K_PUMP_SUC_COEF] ** 2)
    g_suc = lin.series_flow_slope(k_suc, p_t - p_in, sig0[S_Q_SUCTION], p_tr, q[K_SUC_LEN],
                                  q[K_SUC_BORE], q[K_NU], q[K_RHO], q[K_SUC_ROUGH])
    g_out = q[K_PUMP_OUT_COEF] * ori.regularised_sqrt_slope(p_out - p_s, p_tr)
    g_leak = q[K_PUMP_KLEAK] * ev_pump
    rip = pmp.ripple_factor(t, q[K_PUMP_N], q[K_PUMP_RIPPLE])
    v_in = q[K_PUMP_V_IN] + rip * q[K_PUMP_V0]
    v_out = q[K_PUMP_V_OUT] - rip * q[K_PUMP_V0]
    k = beta / v_in  # (3.19): Q_in = q_suction + q_leak − q_geo
    jac[P_IN, P_T] = k * g_suc
    jac[P_IN, P_IN] = -k * (g_suc + g_leak)
    jac[P_IN, P_OUT] = k * g_leak
    k = beta / v_out  # (3.20): Q_out = q_geo − q_out − q_leak
    jac[P_OUT, P_OUT] = -k * (g_out + g_leak)
    jac[P_OUT, P_S] = k * g_out
    jac[P_OUT, P_IN] = k * g_leak
    if compensated:
        jac[P_IN, EPS_PUMP] = -beta / v_in * q_geo_full
        jac[P_OUT, EPS_PUMP] = beta / v_out * q_geo_full

    # --- accumulator (3.11)–(3.16) ---
    amb = q[K_P_AMB]
    p_gas = sig0[S_P_GAS]
    k_pg = acc.gas_pressure_slope(v_acc, q[K_ACC_V0], p_gas, q[K_ACC_GAMMA], amb)
    dp_acc = p_s - p_gas
    q_or = q[K_ACC_COEF] * ori.regularised_sqrt(dp_acc, p_tr)
    g_or = q[K_ACC_COEF] * ori.regularised_sqrt_slope(dp_acc, p_tr)
    a_or, a_v = acc.accumulator_flow_partials(q_or, v_acc, q[K_ACC_EMPTY])
    qa_ps = a_or * g_or  # ∂q_acc/∂p_S
    qa_v = -a_or * g_or * k_pg + a_v  # ∂q_acc/∂V_acc
    comp_ps, comp_v = 0.0, 0.0
    if q[K_ACC_OIL_COMP] == acc.OIL_COMPRESSIBILITY_ON:  # (3.15): dV_acc/dt = q_acc/(1 + V_acc k_g/β)
        k_gas = acc.gas_stiffness(v_acc, q[K_ACC_V0], p_gas, q[K_ACC_GAMMA], amb)
        dk = acc.gas_stiffness_slope(v_acc, q[K_ACC_V0], p_gas, q[K_ACC_GAMMA], amb)
        den = 1.0 + v_acc * k_gas / beta
        d_den = (k_gas + v_acc * dk) / beta
        q_acc = sig0[S_Q_ACC]
        dv_ps = qa_ps / den
        dv_v = qa_v / den - q_acc * d_den / (den * den)
        jac[V_ACC, P_S] = dv_ps
        jac[V_ACC, V_ACC] = dv_v
        dv = f0[V_ACC]
        comp_ps = v_acc * k_gas * dv_ps  # V_acc k_g dV_acc/dt, booked with the nodes
        comp_v = (k_gas + v_acc * dk) * dv + v_acc * k_gas * dv_v
    else:
        jac[V_ACC, P_S] = qa_ps
        jac[V_ACC, V_ACC] = qa_v

    # --- relief valve (3.24)–(3.30) ---
    d_rv, alpha = q[K_RV_D], q[K_RV_ALPHA]
    g_rin = q[K_RV_ORI_COEF] * ori.regularised_sqrt_slope(p_s - p_rv, p_tr)
    a_t = rlf.throttle_area(x_rv, d_rv, alpha)
    s_seat = ori.regularised_sqrt(p_rv - p_t, p_tr)
    g_rout = q[K_RV_CD_SQ] * a_t * ori.regularised_sqrt_slope(p_rv - p_t, p_tr)  # ∂/∂(p_rv − p_T)
    x_rout = q[K_RV_CD_SQ] * rlf.throttle_area_slope(x_rv, d_rv, alpha) * s_seat  # ∂/∂x_rv
    k = beta / q[K_RV_VOL]  # (3.25): q_rv,in − q_rv,out
    jac[P_RV, P_S] = k * g_rin
    jac[P_RV, P_RV] = -k * (g_rin + g_rout)
    jac[P_RV, P_T] = k * g_rout
    jac[P_RV, X_RV] = -k * x_rout
    jac[X_RV, V_RV] = 1.0
    m_rv = q[K_RV_MASS]
    jet = rlf.jet_force_factor(x_rv, d_rv, alpha, q[K_RV_JET_CD])
    d_jet = rlf.jet_force_factor_slope(x_rv, d_rv, alpha, q[K_RV_JET_CD])
    tank = q[K_RV_SPRING_CHAMBER] == rlf.SPRING_CHAMBER_TANK  # p_T on the poppet's back
    a_prv, a_pt, a_back, a_x, a_v_rv = rlf.poppet_acceleration_partials(
        p_rv, p_t, p_t if tank else 0.0, x_rv, d_rv, alpha, q[K_RV_AREA_LAW], jet, d_jet, q[K_RV_K],
        q[K_RV_B], m_rv)
    c_seat = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_SEAT_K] * m_rv)
    seat_x, seat_v = ori.contact_force_partials(-x_rv, -v_rv, q[K_SEAT_K], c_seat,
                                                q[K_STOP_DEPTH])
    jac[V_RV, P_RV] = a_prv
    jac[V_RV, P_T] = a_pt + a_back if tank else a_pt
    jac[V_RV, X_RV] = a_x - seat_x / m_rv
    jac[V_RV, V_RV] = a_v_rv - seat_v / m_rv

    # --- bootstrap reservoir (3.31)–(3.38) ---
    a_t_res, a_s_res, m_r = q[K_R_AT], q[K_R_AS], q[K_R_MASS]
    v_t, v_s = sig0[S_V_T], sig0[S_V_S]
    # q_T,net = q_rv,out + q_AT + q_BT + q_pilot − q_suction: its partials
    n_xrv = x_rout
    n_prv = g_rout
    n_pt = -g_rout - g_at - g_bt - g_pil - g_suc
    n_pa = g_at
    n_pb = g_bt
    n_ps = g_pil
    n_pin = g_suc
    n_uc = (h_at + h_bt) * du
    k = beta / v_t  # (3.34): Q_T = q_T,net − A_T v_R, V_T = V_T0 + A_T x_R
    jac[P_T, X_RV] = k * n_xrv
    jac[P_T, P_RV] = k * n_prv
    jac[P_T, P_T] = k * n_pt
    jac[P_T, P_A] = k * n_pa
    jac[P_T, P_B] = k * n_pb
    jac[P_T, P_S] = k * n_ps
    jac[P_T, P_IN] = k * n_pin
    jac[P_T, U_C] = k * n_uc
    jac[P_T, V_R] = -k * a_t_res
    jac[P_T, X_R] = -f0[P_T] * a_t_res / v_t
    # (3.31): Q_S = q_out − q_acc − q_rv,in − q_PA − q_PB − q_pilot − q_ext + A_S v_R,
    # V_S = V_S,line + V_HP0 + A_S (stroke − x_R)
    g_ext = ori.regularised_sqrt_slope(p_s, p_tr) * k_ext if k_ext > 0.0 else 0.0
    k = beta / v_s
    jac[P_S, P_OUT] = k * g_out
    jac[P_S, P_S] = -k * (g_out + qa_ps + g_rin + g_pa + g_pb + g_pil + g_ext)
    jac[P_S, V_ACC] = -k * qa_v
    jac[P_S, P_RV] = k * g_rin
    jac[P_S, P_A] = k * g_pa
    jac[P_S, P_B] = k * g_pb
    jac[P_S, P_T] = k * g_pil
    jac[P_S, U_C] = -k * (h_pa + h_pb) * du
    jac[P_S, V_R] = k * a_s_res
    jac[P_S, X_R] = f0[P_S] * a_s_res / v_s
    if k_ext > 0.0:
        jac[V_LOST, P_S] = g_ext
    # seal friction (components/seal.py (1)–(4)): F = σ_0 z + σ_1 e(v) ż + σ_2 v, with
    # ż(v, z, g(v, F_C(p_T, p_S)))
    f_c = (sl.coulomb_force(p_t, q[K_R_FPR_T], q[K_R_FCP_T])
           + sl.coulomb_force(p_s, q[K_R_FPR_S], q[K_R_FCP_S]))
    ratio, v_str = q[K_R_RATIO], q[K_R_VS]
    level = sl.stribeck_level(v_r, f_c, ratio * f_c, v_str)
    g_v, g_fc, g_fs = sl.stribeck_level_partials(v_r, f_c, ratio * f_c, v_str)
    g_f = g_fc + ratio * g_fs  # ∂g/∂F_C with F_S = r F_C
    z_v, z_z, z_g = sl.deflection_rate_partials(v_r, y[Z_R], level, q[K_R_SIGMA0], q[K_R_DELTA])
    dz_v = z_v + z_g * g_v
    dz_pt = z_g * g_f * sl.coulomb_force_slope(p_t, q[K_R_FCP_T])
    dz_ps = z_g * g_f * sl.coulomb_force_slope(p_s, q[K_R_FCP_S])
    jac[Z_R, V_R] = dz_v
    jac[Z_R, Z_R] = z_z
    jac[Z_R, P_T] = dz_pt
    jac[Z_R, P_S] = dz_ps
    fs_z, fs_rate, fs_v = sl.friction_force_partials(y[Z_R], f0[Z_R], v_r, q[K_R_SIGMA0],
                                                     q[K_R_SIGMA1], q[K_R_BV], v_str)
    c_rstop = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_STOP_K] * m_r)
    r_x, r_v = _stop_partials(-x_r, x_r - q[K_R_STROKE], v_r, q[K_STOP_K], c_rstop,
                              q[K_STOP_DEPTH])
    # M_R dv_R/dt = p_T A_T − p_S A_S − F_seal − B (v_R − q_T,net/A_T) + F_stop
    b_col = q[K_R_B]
    kb = b_col / a_t_res / m_r  # the oil-column damping's pull of q_T,net
    jac[V_R, X_R] = r_x / m_r
    jac[V_R, V_R] = (r_v - b_col - fs_v - fs_rate * dz_v) / m_r
    jac[V_R, Z_R] = -(fs_z + fs_rate * z_z) / m_r
    jac[V_R, P_T] = (a_t_res - fs_rate * dz_pt) / m_r + kb * n_pt
    jac[V_R, P_S] = (-a_s_res - fs_rate * dz_ps) / m_r + kb * n_ps
    jac[V_R, X_RV] = kb * n_xrv
    jac[V_R, P_RV] = kb * n_prv
    jac[V_R, P_A] = kb * n_pa
    jac[V_R, P_B] = kb * n_pb
    jac[V_R, P_IN] = kb * n_pin
    jac[V_R, U_C] = kb * n_uc
    jac[X_R, V_R] = 1.0

    # --- dV_comp/dt = Σ_i V_i ṗ_i/β + V_acc k_g dV_acc/dt/β (volume bookkeeping) ---
    inv_beta = 1.0 / beta
    vol_rv = q[K_RV_VOL]
    for j in range(N_STATES):
        jac[V_COMP, j] = (v_a * jac[P_A, j] + v_b * jac[P_B, j] + v_s * jac[P_S, j]
                          + v_t * jac[P_T, j] + vol_rv * jac[P_RV, j] + v_in * jac[P_IN, j]
                          + v_out * jac[P_OUT, j]) * inv_beta
    jac[V_COMP, X_C] += (f0[P_A] * area - f0[P_B] * area_b) * inv_beta
    jac[V_COMP, X_R] += (f0[P_T] * a_t_res - f0[P_S] * a_s_res) * inv_beta
    jac[V_COMP, P_S] += comp_ps * inv_beta
    jac[V_COMP, V_ACC] += comp_v * inv_beta
    return 0
