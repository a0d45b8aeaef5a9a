"""The assembled circuit: node balances (3.31), (3.34) over the component laws (docs/model.md §3).

:func:`evaluate` computes the state derivatives and the derived signals in one pass, from the
component functions of :mod:`hydsize.components`; it is compiled with numba and is the only
right-hand side the solver sees.  :func:`pack_parameters` flattens a
:class:`~hydsize.simulation.parameters.CircuitParameters` into the named slots of
:mod:`hydsize.simulation.states` (pint never reaches this module).

Node balances (every flow booked at both of its nodes, docs/model.md §2 item 2):

* A: dp_A/dt = β/V_A (q_PA − q_AT − A_A v_c)                                  (3.3)
* B: dp_B/dt = β/V_B (A_B v_c + q_PB − q_BT)                                  (3.4)
* S: dp_S/dt = β/V_S (q_pump − q_acc − q_rv,in − q_PA − q_PB − q_pilot + A_S ẋ_R)  (3.31)
* T: dp_T/dt = β/V_T (q_rv,out + q_AT + q_BT + q_pilot − q_suction − A_T ẋ_R)      (3.34)
* relief chamber (3.25), pump suction (3.19) and delivery (3.20) chambers.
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
from hydsize.components import reservoir as res
from hydsize.components import seal as sl
from hydsize.components import servo_valve as sv
from hydsize.components._kernel import kernel
from hydsize.components.reservoir import damping_coefficient
from hydsize.fluid import laminar_viscosity_factor
from hydsize.simulation import events as ev
from hydsize.simulation.parameters import LOAD_RETRACTION_OPPOSED, CircuitParameters
from hydsize.simulation.states import (
    DU_C,
    E_INT,
    EPS_PUMP,
    K_ACC_COEF,
    K_ACC_EMPTY,
    K_ACC_GAMMA,
    K_ACC_OIL_COMP,
    K_ACC_P0,
    K_ACC_V0,
    K_ACC_VGREF,
    K_AREA,
    K_AREA_B,
    K_BETA,
    K_EVENTS,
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
    K_LOAD_CONST,
    K_LOAD_MODE,
    K_LOAD_RET,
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
    K_R_V_HP0,
    K_R_V_T0,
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
    K_RV_X0,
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
    K_V_A0,
    K_V_B0,
    K_V_S_LINE,
    K_XI_V,
    N_PARAMS,
    N_SIGNALS,
    N_STATES,
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    S_F_SEAL,
    S_FORCE,
    S_FRICTION,
    S_LOAD,
    S_OPENING,
    S_P_GAS,
    S_P_PUMP,
    S_Q_ACC,
    S_Q_AT,
    S_Q_BT,
    S_Q_EXT,
    S_Q_GEO,
    S_Q_LEAK,
    S_Q_PA,
    S_Q_PB,
    S_Q_PILOT,
    S_Q_PUMP,
    S_Q_RELIEF,
    S_Q_RELIEF_IN,
    S_Q_SUCTION,
    S_U_N,
    S_V_A,
    S_V_B,
    S_V_S,
    S_V_T,
    S_X_REF,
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

PIECEWISE_CONSTANT = 0
LINEAR = 1


def nominal_reservoir_volume(p: CircuitParameters) -> float:
    """V_T at the initial fill [m³] (reservoir chamber, dead volume and return line)."""
    r = p.reservoir
    return p.lines.return_volume + r.dead_volume_low + r.low_pressure_area * r.initial_fill * r.stroke


def reservoir_reference_breakaway(p: CircuitParameters) -> float:
    """Breakaway friction F_S [N] of the bootstrap piston's two seals at the circuit's static
    operating point, p_S at the relief cracking pressure (the pump compensator's setting for a
    compensated pump) and p_T = p_S A_S/A_T (3.38): the force at which the seals' contact
    deflection reaches the pre-sliding displacement (σ_0 = F_S/δ, components/seal.py)."""
    r = p.reservoir
    p_s = (p.pump.compensator_setting if p.pump.control == pmp.CONTROL_COMPENSATED
           else p.relief_valve.cracking_pressure)
    f_c = res.seal_coulomb_force(p.reservoir_seals, r, p_s, p_s * r.area_ratio)
    return p.reservoir_seals.breakaway_ratio * f_c


def pack_parameters(p: CircuitParameters, *, startup: bool, load_force: float,
                    events: tuple[ev.Event, ...] = ()) -> np.ndarray:
    """Flatten ``p`` into the named slots of :mod:`states` (SI floats).

    ``startup`` enables the pump speed ramp; ``load_force`` [N] is the constant load used when
    the scenario has no load column; ``events`` are appended as the event table
    (:func:`hydsize.simulation.events.event_table`, from ``states.K_EVENTS`` on).
    """
    f, c, v, a, pu, rv, r, k, ln, nu = (p.fluid, p.cylinder, p.servo_valve, p.accumulator,
                                        p.pump, p.relief_valve, p.reservoir, p.controller,
                                        p.lines, p.numerics)
    rho, cd = f.density, f.discharge_coefficient
    q = np.zeros(N_PARAMS)
    q[K_BETA] = f.bulk_modulus
    q[K_AREA] = c.piston_area
    q[K_AREA_B] = c.rod_side_area
    q[K_STROKE] = c.stroke
    q[K_MASS] = c.moving_mass
    q[K_V_A0] = c.dead_volume + ln.cylinder_line_volume
    q[K_V_B0] = c.dead_volume + ln.cylinder_line_volume
    q[K_FV] = c.viscous_friction
    q[K_FMODEL] = c.friction_model
    q[K_FBLEND] = c.friction_blend_velocity
    # √2 K_v,cat (docs/model.md §2 item 1) on the A edges, / flow ratio on the B edges; the
    # spool's leakage split the same way, its laminar law scaled with ν_ref/ν, the pilot's
    # orifice law not (components/servo_valve.py, issue 19)
    e = v.edge_coefficients(f.kinematic_viscosity)
    q[K_K_EDGE], q[K_K_EDGE_B] = e.edge_a, e.edge_b
    q[K_K_LEAK], q[K_K_LEAK_B] = e.leak_a, e.leak_b
    q[K_K_LEAK_LAM], q[K_K_LEAK_LAM_B] = e.laminar_a, e.laminar_b
    q[K_K_PILOT] = v.pilot_leakage_coefficient
    q[K_OMEGA_V] = 2.0 * math.pi * v.natural_frequency
    q[K_XI_V] = v.damping_ratio
    q[K_U_NOM] = v.nominal_signal
    q[K_ACC_V0] = a.gas_volume
    # the gas law's reference state: the pre-charge at the gas temperature (an empty
    # accumulator); equilibrium_state moves it onto the isotherm at the initial p_S
    q[K_ACC_P0] = a.precharge_at_gas_temperature
    q[K_ACC_VGREF] = a.gas_volume
    q[K_ACC_GAMMA] = a.polytropic_exponent
    q[K_ACC_COEF] = cd * a.inlet_area * math.sqrt(2.0 / rho)  # (3.16)
    q[K_PUMP_D] = pu.displacement
    q[K_PUMP_N] = pu.speed
    q[K_PUMP_KLEAK] = pu.leakage_coefficient * laminar_viscosity_factor(
        pu.leakage_reference_viscosity, f.kinematic_viscosity)  # laminar gaps (3.22)
    q[K_PUMP_SUC_COEF] = cd * pu.suction_port_area * math.sqrt(2.0 / rho)
    q[K_PUMP_OUT_COEF] = cd * pu.outlet_port_area * math.sqrt(2.0 / rho)
    q[K_PUMP_V_IN] = pu.chamber_volume + ln.suction_volume
    q[K_PUMP_V_OUT] = pu.chamber_volume
    q[K_PUMP_RAMP] = pu.startup_ramp_time if startup else 0.0
    q[K_RV_ORI_COEF] = cd * rv.inlet_orifice_area * math.sqrt(2.0 / rho)  # (3.28)
    q[K_RV_CD_SQ] = cd * math.sqrt(2.0 / rho)  # × A_t(x) (3.30)
    q[K_RV_MASS] = rv.poppet_mass
    q[K_RV_VOL] = rv.chamber_volume
    q[K_RV_D] = rv.seat_diameter
    q[K_RV_ALPHA] = rv.cone_angle
    q[K_RV_K] = rv.spring_stiffness
    q[K_RV_X0] = rv.spring_precompression
    q[K_RV_B] = rv.damping_coefficient
    q[K_R_AT] = r.low_pressure_area
    q[K_R_AS] = r.high_pressure_area
    q[K_R_MASS] = r.piston_mass
    q[K_R_STROKE] = r.stroke
    q[K_R_V_T0] = r.dead_volume_low + ln.return_volume
    q[K_R_V_HP0] = r.dead_volume_high
    q[K_R_B] = damping_coefficient(r, f.bulk_modulus, nominal_reservoir_volume(p))
    q[K_V_S_LINE] = ln.supply_volume
    q[K_KP] = k.proportional_gain
    q[K_KI] = k.integral_gain
    q[K_UMAX] = k.output_limit
    q[K_P_AMB] = p.load.ambient_pressure
    q[K_P_TR] = nu.transition_pressure
    q[K_STOP_K] = nu.end_stop_stiffness
    q[K_SEAT_K] = nu.seat_stiffness
    q[K_STOP_ZETA] = nu.contact_damping_ratio
    q[K_STOP_DEPTH] = nu.contact_smoothing_depth
    q[K_ACC_EMPTY] = nu.accumulator_empty_volume
    q[K_LOAD_CONST] = load_force
    se = p.reservoir_seals
    d_t, d_s = r.low_pressure_diameter, r.high_pressure_diameter
    q[K_R_FPR_T] = se.preload_force(d_t)
    q[K_R_FCP_T] = se.pressure_coefficient(d_t)
    q[K_R_FPR_S] = se.preload_force(d_s)
    q[K_R_FCP_S] = se.pressure_coefficient(d_s)
    q[K_R_RATIO] = se.breakaway_ratio
    q[K_R_VS] = se.stribeck_velocity
    q[K_R_BV] = se.viscous_friction * r.seal_length
    q[K_R_DELTA] = se.presliding_displacement
    sigma0 = sl.contact_stiffness(reservoir_reference_breakaway(p), se.presliding_displacement)
    q[K_R_SIGMA0] = sigma0
    q[K_R_SIGMA1] = sl.contact_damping(sigma0, r.piston_mass)
    q[K_PUMP_RIPPLE] = pmp.THESIS_RIPPLE_AMPLITUDE if pu.ripple == pmp.RIPPLE_THESIS else 0.0
    q[K_PUMP_V0] = pu.chamber_volume
    q[K_PUMP_CONTROL] = pu.control
    q[K_PUMP_PC] = pu.compensator_setting
    q[K_PUMP_PC_BAND] = pu.compensator_band
    q[K_PUMP_PC_TAU] = pu.compensator_time_constant
    q[K_ACC_OIL_COMP] = a.oil_compressibility
    q[K_RV_AREA_LAW] = rv.area_law
    q[K_RV_JET_CD] = rlf.jet_discharge_coefficient(rv, cd)  # κ c_d, 0 without the flow force
    q[K_RV_SPRING_CHAMBER] = rv.spring_chamber
    q[K_SUC_LEN] = ln.suction_line_length
    q[K_SUC_BORE] = ln.suction_line_bore
    q[K_SUC_ROUGH] = ln.suction_line_roughness
    q[K_NU] = f.kinematic_viscosity
    q[K_RHO] = rho
    q[K_LOAD_MODE] = p.load.retraction
    q[K_LOAD_RET] = p.load.retraction_force
    table = ev.event_table(events, ramp_time=pu.startup_ramp_time,
                           relief_x0_per_pa=rv.seat_area / rv.spring_stiffness)
    return np.concatenate((q, table))


@kernel
def _event_fraction(t: float, t_seg: float, t0: float, t1: float) -> float:
    """0 → 1 over a growth t0…t1 (linear in t), or a step at t0 (seen from the step's start)."""
    if t1 > t0:
        return min(1.0, max(0.0, (t - t0) / (t1 - t0)))
    return 1.0 if t_seg >= t0 else 0.0


@kernel(entry="UniTuple(f8, 7)(f8, f8, f8[::1], f8, f8)")
def event_terms(t: float, t_seg: float, q: np.ndarray, x0: float,
                load: float) -> tuple[float, float, float, float, float, float, float]:
    """Event multipliers and terms at ``t`` (docs/simulation.md, Events).

    Returns (pump speed factor, suction restriction R = Δp/q² [Pa·s²/m⁶], valve leakage
    factor, pump leakage factor, relief precompression x_0 [m], external-leak coefficient
    [m³/(s·√Pa)], load [N]); ``x0`` and ``load`` are the values without events.
    """
    speed, r_suc, f_valve, f_pump, k_ext = 1.0, 0.0, 1.0, 1.0, 0.0
    if q.shape[0] <= K_EVENTS:
        return speed, r_suc, f_valve, f_pump, x0, k_ext, load
    n = int(q[K_EVENTS])
    for i in range(n):
        j = K_EVENTS + 1 + ev.EV_COLS * i
        kind, t0, t1, v = q[j], q[j + 1], q[j + 2], q[j + 3]
        w = _event_fraction(t, t_seg, t0, t1)
        if w <= 0.0:
            continue
        if kind == ev.PUMP_STOP:
            speed = 0.0
        elif kind == ev.PUMP_START:
            speed = pmp.speed_factor(t - t0, v)
        elif kind == ev.SUCTION_RESTRICTION:
            r_suc += w * v
        elif kind == ev.VALVE_WEAR:
            f_valve *= v
        elif kind == ev.PUMP_WEAR:
            f_pump *= v
        elif kind == ev.RELIEF_SETTING:
            x0 = x0 + w * (v - x0)
        elif kind == ev.EXTERNAL_LEAK:
            k_ext += v
        elif kind == ev.LOAD:
            load = load + w * (v - load)
    return speed, r_suc, f_valve, f_pump, x0, k_ext, load


@kernel
def interp_clamped(t: float, xs: np.ndarray, ys: np.ndarray) -> float:
    """Linear interpolation of ``ys`` over sorted ``xs`` at ``t``, held constant outside."""
    n = xs.shape[0]
    if t <= xs[0]:
        return ys[0]
    if t >= xs[n - 1]:
        return ys[n - 1]
    i = np.searchsorted(xs, t, side="right") - 1
    w = (t - xs[i]) / (xs[i + 1] - xs[i])
    return ys[i] + w * (ys[i + 1] - ys[i])


@kernel
def reference_at(t: float, t_seg: float, rt: np.ndarray, rx: np.ndarray, kind: int) -> float:
    """Reference position [m]: piecewise constant (held from each time, looked up at the
    integration segment's start ``t_seg`` so a segment never sees the next step) or linear."""
    if kind == PIECEWISE_CONSTANT:
        i = np.searchsorted(rt, t_seg, side="right") - 1
        if i < 0:
            return rx[0]
        return rx[i]
    return interp_clamped(t, rt, rx)


@kernel(entry="f8(f8, f8[::1], f8[::1], f8)")
def load_at(t: float, lt: np.ndarray, lf: np.ndarray, constant: float) -> float:
    """External load [N]: linear in the scenario's load column, else ``constant``."""
    if lt.shape[0] == 0:
        return constant
    return interp_clamped(t, lt, lf)


@kernel
def last_move(t: float, t_seg: float, rt: np.ndarray, rx: np.ndarray, kind: int) -> float:
    """Direction of the reference's latest move at ``t`` [-]: +1 extending, −1 retracting.

    A piecewise-constant reference moves at its samples (seen from the segment's start
    ``t_seg``, as :func:`reference_at`); a linear one along its slopes.  Flat stretches keep
    the direction of the move before them; +1 before the first move.
    """
    n = rx.shape[0]
    if kind == PIECEWISE_CONSTANT:
        i = np.searchsorted(rt, t_seg, side="right") - 1
    else:
        i = np.searchsorted(rt, t, side="right") - 1
        if 0 <= i < n - 1 and rx[i + 1] != rx[i]:
            return 1.0 if rx[i + 1] > rx[i] else -1.0
    i = min(i, n - 1)
    while i >= 1:
        if rx[i] != rx[i - 1]:
            return 1.0 if rx[i] > rx[i - 1] else -1.0
        i -= 1
    return 1.0


@kernel
def depends_on_time(t: float, dt: float, t_seg: float, q: np.ndarray, kind: int,
                    lt: np.ndarray) -> bool:
    """Whether :func:`evaluate` at (t, y) may change over [t, t + dt] through ``t`` itself.

    Only the inputs read at ``t`` do (a piecewise-constant reference and step events are
    read at the step's start ``t_seg``): a linear reference or load column, the pump's
    start-up ramp before it ends, the pump ripple, an event growing ``from … to …`` over
    [t, t + dt], and a ``pump-start``'s speed ramp.  Where none does, ∂f/∂t = 0 exactly
    and the solver skips its difference quotient (simulation/solver.py).
    """
    if kind != PIECEWISE_CONSTANT or lt.shape[0] > 0:
        return True
    ramp = q[K_PUMP_RAMP]
    if ramp > 0.0 and t < ramp:
        return True
    if q[K_PUMP_RIPPLE] != 0.0:
        return True
    if q.shape[0] > K_EVENTS:
        for i in range(int(q[K_EVENTS])):
            j = K_EVENTS + 1 + ev.EV_COLS * i
            code, t0, t1, v = q[j], q[j + 1], q[j + 2], q[j + 3]
            if t1 > t0:
                if t + dt > t0 and t < t1:
                    return True
            elif code == ev.PUMP_START and t_seg >= t0 and v > 0.0 and t - t0 < v:
                return True
    return False


@kernel(entry="void(f8, f8, f8[::1], f8[::1], f8[::1], f8[::1], i8, f8[::1], f8[::1], "
              "f8[::1], f8[::1])")
def evaluate(t: float, t_seg: float, y: np.ndarray, q: np.ndarray, rt: np.ndarray,
             rx: np.ndarray, kind: int, lt: np.ndarray, lf: np.ndarray, dydt: np.ndarray,
             sig: np.ndarray) -> None:
    """State derivatives ``dydt`` and derived signals ``sig`` at time ``t`` [s] (docs/model.md §3)."""
    beta = q[K_BETA]
    p_tr = q[K_P_TR]
    x_c, v_c, p_a, p_b = y[X_C], y[V_C], y[P_A], y[P_B]
    p_s, p_t, x_r, v_r = y[P_S], y[P_T], y[X_R], y[V_R]
    p_rv, x_rv, v_rv, p_in, p_out = y[P_RV], y[X_RV], y[V_RV], y[P_IN], y[P_OUT]
    v_acc = y[V_ACC]
    f_load0 = load_at(t, lt, lf, q[K_LOAD_CONST])
    if q[K_LOAD_MODE] == LOAD_RETRACTION_OPPOSED and lt.shape[0] == 0 and last_move(t, t_seg, rt, rx, kind) < 0.0:
        f_load0 = -q[K_LOAD_RET]  # the load opposes the retracting move (docs/model.md §3.1)
    ev_speed, ev_r_suc, ev_valve, ev_pump, rv_x0, k_ext, f_load = event_terms(
        t, t_seg, q, q[K_RV_X0], f_load0)

    # --- controller (3.7 of docs/model.md) ---
    x_ref = reference_at(t, t_seg, rt, rx, kind)
    err = x_ref - x_c
    u_raw = ctl.unsaturated_output(err, y[E_INT], q[K_KP], q[K_KI])
    u_n = ctl.saturate(u_raw, q[K_UMAX])
    dydt[E_INT] = ctl.integral_rate(err, u_raw, q[K_UMAX])

    # --- servo valve (3.7)–(3.10) ---
    dydt[U_C] = y[DU_C]
    dydt[DU_C] = sv.spool_acceleration(u_n, y[U_C], y[DU_C], q[K_OMEGA_V], q[K_XI_V])
    u = sv.opening(y[U_C], q[K_U_NOM])
    q_pa, q_at, q_pb, q_bt = sv.edge_flows_split(
        u, p_s, p_t, p_a, p_b, q[K_K_EDGE], q[K_K_EDGE_B], q[K_K_LEAK] * ev_valve,
        q[K_K_LEAK_B] * ev_valve, q[K_K_LEAK_LAM] * ev_valve, q[K_K_LEAK_LAM_B] * ev_valve,
        p_tr)
    q_pilot = sv.pilot_leakage(p_s, p_t, q[K_K_PILOT] * ev_valve, p_tr)

    # --- cylinder (3.1)–(3.6) with end stops ---
    area = q[K_AREA]
    area_b = q[K_AREA_B]
    stroke = q[K_STROKE]
    mass = q[K_MASS]
    v_a, v_b = cyl.chamber_volumes(x_c, area, area_b, stroke, q[K_V_A0], q[K_V_B0])
    f_fr = cyl.friction_force(v_c, q[K_FMODEL], q[K_FV], q[K_FBLEND])
    c_stop = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_STOP_K] * mass)
    f_stop = (ori.contact_force(-0.5 * stroke - x_c, -v_c, q[K_STOP_K], c_stop, q[K_STOP_DEPTH])
              - ori.contact_force(x_c - 0.5 * stroke, v_c, q[K_STOP_K], c_stop, q[K_STOP_DEPTH]))
    dydt[X_C] = v_c
    dydt[V_C] = cyl.piston_acceleration(p_a, p_b, area, area_b, f_fr, f_load, f_stop, mass)
    dp_a = cyl.chamber_pressure_rate(beta, v_a, q_pa - q_at, area * v_c)  # (3.3)
    dp_b = cyl.chamber_pressure_rate(beta, v_b, q_pb - q_bt, -area_b * v_c)  # (3.4)

    # --- pump (3.17)–(3.23) ---
    q_geo = (pmp.geometric_flow(q[K_PUMP_D], q[K_PUMP_N]) * pmp.speed_factor(t, q[K_PUMP_RAMP])
             * ev_speed)
    if q[K_PUMP_CONTROL] == pmp.CONTROL_COMPENSATED:
        eps = y[EPS_PUMP]
        q_geo *= eps
        dydt[EPS_PUMP] = pmp.swash_rate(
            eps, pmp.compensator_target(p_out, q[K_PUMP_PC], q[K_PUMP_PC_BAND]),
            q[K_PUMP_PC_TAU])
    else:
        dydt[EPS_PUMP] = 0.0
    # suction port in series with an event's restriction R (Δp = R q²): 1/K² = 1/K_port² + R,
    # then in series with the suction line (the line loss: components/line.py)
    k_suc = q[K_PUMP_SUC_COEF] / math.sqrt(1.0 + ev_r_suc * q[K_PUMP_SUC_COEF] ** 2)
    q_suc = lin.series_flow(k_suc, p_t - p_in, p_tr, q[K_SUC_LEN], q[K_SUC_BORE],
                            q[K_NU], q[K_RHO], q[K_SUC_ROUGH])
    q_out = ori.orifice_flow(q[K_PUMP_OUT_COEF], p_out - p_s, p_tr)
    q_leak = pmp.leakage_flow(q[K_PUMP_KLEAK] * ev_pump, p_out, p_in)
    rip = pmp.ripple_factor(t, q[K_PUMP_N], q[K_PUMP_RIPPLE])
    v_in = q[K_PUMP_V_IN] + rip * q[K_PUMP_V0]  # capacitances, (3.19)–(3.21) with ripple
    v_out = q[K_PUMP_V_OUT] - rip * q[K_PUMP_V0]
    dp_in = beta / v_in * (q_suc + q_leak - q_geo)  # (3.19)
    dp_out = beta / v_out * (q_geo - q_out - q_leak)  # (3.20)

    # --- accumulator (3.11)–(3.16) ---
    p_gas = acc.gas_pressure(v_acc, q[K_ACC_V0], q[K_ACC_P0], q[K_ACC_VGREF], q[K_ACC_GAMMA],
                             q[K_P_AMB])
    q_acc = acc.accumulator_flow(ori.orifice_flow(q[K_ACC_COEF], p_s - p_gas, p_tr), v_acc,
                                 q[K_ACC_EMPTY])
    if q[K_ACC_OIL_COMP] == acc.OIL_COMPRESSIBILITY_ON:  # (3.15): the oil in the accumulator is compressed too
        k_gas = acc.gas_stiffness(v_acc, q[K_ACC_V0], p_gas, q[K_ACC_GAMMA], q[K_P_AMB])
        dv_acc = q_acc / (1.0 + v_acc * k_gas / beta)
        comp_acc = v_acc * k_gas * dv_acc  # V_acc dp_g/dt, booked with the other nodes
    else:
        dv_acc = q_acc
        comp_acc = 0.0
    dydt[V_ACC] = dv_acc

    # --- relief valve (3.24)–(3.30) ---
    q_rv_in = ori.orifice_flow(q[K_RV_ORI_COEF], p_s - p_rv, p_tr)  # (3.28)
    a_t = rlf.throttle_area(x_rv, q[K_RV_D], q[K_RV_ALPHA])  # (3.29)
    q_rv_out = q[K_RV_CD_SQ] * a_t * ori.regularised_sqrt(p_rv - p_t, p_tr)  # (3.30)
    c_seat = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_SEAT_K] * q[K_RV_MASS])
    f_seat = ori.contact_force(-x_rv, -v_rv, q[K_SEAT_K], c_seat, q[K_STOP_DEPTH])
    dydt[X_RV] = v_rv
    jet = rlf.jet_force_factor(x_rv, q[K_RV_D], q[K_RV_ALPHA], q[K_RV_JET_CD])
    # p_T on the poppet's back when the spring chamber drains to T (0 when vented)
    p_back = p_t if q[K_RV_SPRING_CHAMBER] == rlf.SPRING_CHAMBER_TANK else 0.0
    dydt[V_RV] = rlf.poppet_acceleration(p_rv, p_t, p_back, x_rv, v_rv,
                                         q[K_RV_D], q[K_RV_ALPHA], q[K_RV_AREA_LAW], jet,
                                         q[K_RV_K], rv_x0, q[K_RV_B], f_seat, q[K_RV_MASS])
    dp_rv = beta / q[K_RV_VOL] * (q_rv_in - q_rv_out)  # (3.25)

    # --- bootstrap reservoir (3.31)–(3.38) ---
    a_t_res = q[K_R_AT]
    a_s_res = q[K_R_AS]
    r_stroke = q[K_R_STROKE]
    v_t_ch, v_hp = res.reservoir_volumes(x_r, a_t_res, a_s_res, r_stroke, q[K_R_V_T0],
                                         q[K_R_V_HP0])
    v_t = v_t_ch
    v_s = q[K_V_S_LINE] + v_hp
    c_rstop = 2.0 * q[K_STOP_ZETA] * math.sqrt(q[K_STOP_K] * q[K_R_MASS])
    f_rstop = (ori.contact_force(-x_r, -v_r, q[K_STOP_K], c_rstop, q[K_STOP_DEPTH])
               - ori.contact_force(x_r - r_stroke, v_r, q[K_STOP_K], c_rstop, q[K_STOP_DEPTH]))
    q_t_net = q_rv_out + q_at + q_bt + q_pilot - q_suc  # every flow into T but the piston's
    # seal friction (components/seal.py): each seal at its own pressure, stick by the
    # contact deflection z_R
    f_c = (sl.coulomb_force(p_t, q[K_R_FPR_T], q[K_R_FCP_T])
           + sl.coulomb_force(p_s, q[K_R_FPR_S], q[K_R_FCP_S]))
    level = sl.stribeck_level(v_r, f_c, q[K_R_RATIO] * f_c, q[K_R_VS])
    dz_r = sl.deflection_rate(v_r, y[Z_R], level, q[K_R_SIGMA0], q[K_R_DELTA])
    dydt[Z_R] = dz_r
    f_seal = sl.friction_force(y[Z_R], dz_r, v_r, q[K_R_SIGMA0], q[K_R_SIGMA1], q[K_R_BV],
                               q[K_R_VS])
    # oil-column damping: on the piston's velocity relative to the one the flows impose
    # (q_T,net / A_T, at which p_T would hold still); no force in quasi-static motion
    f_col = q[K_R_B] * (v_r - q_t_net / a_t_res)
    dydt[X_R] = v_r
    dydt[V_R] = (res.piston_force(p_t, p_s, a_t_res, a_s_res) - f_seal - f_col
                 + f_rstop) / q[K_R_MASS]
    q_ext = ori.orifice_flow(k_ext, p_s, p_tr) if k_ext > 0.0 else 0.0  # S → outside
    dydt[V_LOST] = q_ext
    dp_s = beta / v_s * (q_out - q_acc - q_rv_in - q_pa - q_pb - q_pilot - q_ext
                         + a_s_res * v_r)  # (3.31)
    dp_t = beta / v_t * (q_t_net - a_t_res * v_r)  # (3.34)

    dydt[P_A] = dp_a
    dydt[P_B] = dp_b
    dydt[P_S] = dp_s
    dydt[P_T] = dp_t
    dydt[P_RV] = dp_rv
    dydt[P_IN] = dp_in
    dydt[P_OUT] = dp_out
    # compressibility volume of every oil node, Σ V_i ṗ_i / β (volume balance bookkeeping)
    c_a, c_b, c_s, c_t = v_a * dp_a, v_b * dp_b, v_s * dp_s, v_t * dp_t
    c_rv, c_in, c_out = q[K_RV_VOL] * dp_rv, v_in * dp_in, v_out * dp_out
    dydt[V_COMP] = (c_a + c_b + c_s + c_t + c_rv + c_in + c_out + comp_acc) / beta
    if sig.shape[0] > N_SIGNALS:  # the solver's work slots (states.W_COMP_*)
        sig[W_COMP_A] = c_a
        sig[W_COMP_B] = c_b
        sig[W_COMP_S] = c_s
        sig[W_COMP_T] = c_t
        sig[W_COMP_RV] = c_rv
        sig[W_COMP_IN] = c_in
        sig[W_COMP_OUT] = c_out
        sig[W_COMP_ACC] = comp_acc

    sig[S_X_REF] = x_ref
    sig[S_U_N] = u_n
    sig[S_LOAD] = f_load
    sig[S_Q_GEO] = q_geo
    sig[S_Q_PUMP] = q_out
    sig[S_Q_LEAK] = q_leak
    sig[S_Q_SUCTION] = q_suc
    sig[S_Q_RELIEF_IN] = q_rv_in
    sig[S_Q_RELIEF] = q_rv_out
    sig[S_Q_ACC] = q_acc
    sig[S_Q_PA] = q_pa
    sig[S_Q_AT] = q_at
    sig[S_Q_PB] = q_pb
    sig[S_Q_BT] = q_bt
    sig[S_Q_PILOT] = q_pilot
    sig[S_P_GAS] = p_gas
    sig[S_FRICTION] = f_fr
    sig[S_FORCE] = cyl.hydraulic_force(p_a, p_b, area, area_b)
    sig[S_V_A] = v_a
    sig[S_V_B] = v_b
    sig[S_V_S] = v_s
    sig[S_V_T] = v_t
    sig[S_OPENING] = u
    sig[S_F_SEAL] = f_seal
    sig[S_P_PUMP] = (p_out - p_in) * q_geo
    sig[S_Q_EXT] = q_ext


@kernel(entry="Tuple((f8[:, ::1], f8[:, ::1]))(f8[::1], f8[::1], f8[:, ::1], f8[::1], "
              "f8[::1], f8[::1], i8, f8[::1], f8[::1])")
def signals_along(ts: np.ndarray, tsegs: np.ndarray, ys: np.ndarray, q: np.ndarray,
                  rt: np.ndarray, rx: np.ndarray, kind: int, lt: np.ndarray,
                  lf: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Derivatives and signals at every stored point (rows of ``ys``)."""
    n = ts.shape[0]
    d = np.empty((n, N_STATES))
    s = np.empty((n, N_SIGNALS))
    for i in range(n):
        evaluate(ts[i], tsegs[i], ys[i], q, rt, rx, kind, lt, lf, d[i], s[i])
    return d, s


def geometric_volume(y: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Σ of all oil-node volumes set by the pistons, plus the accumulator fluid [m³].

    Rows of ``y``: states.  Used by the fluid-volume balance (docs/simulation.md).
    """
    y = np.atleast_2d(y)
    area, area_b, stroke = q[K_AREA], q[K_AREA_B], q[K_STROKE]
    v_a = q[K_V_A0] + area * (0.5 * stroke + y[:, X_C])
    v_b = q[K_V_B0] + area_b * (0.5 * stroke - y[:, X_C])
    v_t = q[K_R_V_T0] + q[K_R_AT] * y[:, X_R]
    v_s = q[K_V_S_LINE] + q[K_R_V_HP0] + q[K_R_AS] * (q[K_R_STROKE] - y[:, X_R])
    fixed = q[K_RV_VOL] + q[K_PUMP_V_IN] + q[K_PUMP_V_OUT]
    return v_a + v_b + v_t + v_s + fixed + y[:, V_ACC]
