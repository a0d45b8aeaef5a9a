"""The sizing method of Furst & De Negri (2002) as applied by the thesis (docs/model.md §2).

Pure algebra over SI floats.  Every function cites its equation; :func:`size_system`
chains them for a chosen cylinder area and returns a :class:`SizingResult`.

References
----------
Furst, F. L.; De Negri, V. J. *Projeto de sistemas hidráulicos de controle de posição*.
UFSC, 2002.  Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
application in aircraft*, UFSC, 2024, ch. 4.

The differential (single-rod) cylinder's case, equations (D.1)–(D.9) of docs/model.md §2
"Differential cylinders", is derived by hydsize from the same laws the method and the
model use — the orifice law of each metering edge (3.8)–(3.9), continuity (3.3)–(3.4) and
the piston's force balance (3.5) — with the two chamber areas A_A (full bore, extension
side) and A_B = A_A/φ (annulus).  Each reduces to the thesis's equation at φ = 1 (tests).
Merritt, H. E., *Hydraulic Control Systems*, Wiley, 1967, ch. 5–6 (valve and valve-piston
analysis); Destro, M. C.; De Negri, V. J., "Method for combining valves with symmetric and
asymmetric cylinders for hydraulic systems", Int. J. Fluid Power 19 (2018), and Rydberg,
K.-E., *Hydraulic Servo Systems*, Linköping University, TMHP51, 2008, treat the asymmetric
case; hydsize could not read their equations in a public copy, so none is cited by number.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from hydsize.atmosphere import SEA_LEVEL_PRESSURE
from hydsize.components.accumulator import delivery_factor, precharge_at
from hydsize.components.cylinder import chamber_pressures_at_rest
from hydsize.components.servo_valve import (  # noqa: F401  (re-exported: the sizing API)
    catalog_flow_coefficient,
    edge_flow_coefficient,
)
from hydsize.errors import SizingError
from hydsize.requirements import Requirements

#: Ratio ω_n · t_s of a critically damped 2nd-order response settling to 2 % (4.1).
SETTLING_CONSTANT = 6.0
#: Peak velocity of that response per unit step and ω_n: max of ω_n² t e^(−ω_n t) = ω_n/e (4.2).
VELOCITY_CONSTANT = 0.37


def natural_frequency(settling_time: float) -> float:
    """Return the natural frequency of the reference response ω_n [rad/s].

    ω_n = 6 / t_s  (4.1): critically damped, 2 % band.

    Parameters
    ----------
    settling_time : float
        Settling time t_s to the 2 % band [s].

    Returns
    -------
    float
        ω_n [rad/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.1), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    >>> natural_frequency(1.0)
    6.0
    """
    return SETTLING_CONSTANT / settling_time  # Eq. (4.1)


def max_velocity(max_step: float, omega_n: float) -> float:
    """Return the maximum piston velocity v_max [m/s] of the reference response.

    v_max = 0.37 · x_st · ω_n  (4.2).

    Parameters
    ----------
    max_step : float
        Largest position step x_st [m].
    omega_n : float
        Natural frequency of the reference response ω_n [rad/s] (4.1).

    Returns
    -------
    float
        v_max [m/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.2), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    >>> round(max_velocity(0.05, 6.0), 3)
    0.111
    """
    return VELOCITY_CONSTANT * max_step * omega_n  # Eq. (4.2)


def load_pressure(supply_pressure: float) -> float:
    """Return the design load pressure p_L [Pa, gauge] for a symmetric cylinder and valve.

    p_L = 2/3 · p_S  (4.3): maximum power transfer through the valve.

    Parameters
    ----------
    supply_pressure : float
        Supply pressure p_S [Pa, gauge].

    Returns
    -------
    float
        p_L [Pa, gauge].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.3), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The thesis's 70 bar supply gives 4.67 MPa (thesis §4.1):

    >>> f"{load_pressure(70e5):.3g}"
    '4.67e+06'
    """
    return 2.0 / 3.0 * supply_pressure  # Eq. (4.3)


def required_area(viscous_friction: float, v_max: float, load_force: float, p_load: float) -> float:
    """Return the required effective piston area A_e [m²].

    A_e = (B · v_max + F_L) / p_L  (4.4), with B [N·s/m], v_max [m/s], F_L [N], p_L [Pa].

    Parameters
    ----------
    viscous_friction : float
        Viscous friction coefficient B [N·s/m].
    v_max : float
        Maximum piston velocity [m/s] (4.2).
    load_force : float
        Load force F_L [N].
    p_load : float
        Design load pressure p_L [Pa, gauge] (4.3).

    Returns
    -------
    float
        A_e [m²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.4), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The thesis's load, 6880 N and 1000 N·s/m at 0.111 m/s against 4.67 MPa, needs
    1.50e-3 m² (thesis §4.1, (4.4)):

    >>> f"{required_area(1000.0, 0.111, 6880.0, load_pressure(70e5)):.3g}"
    '0.0015'
    """
    return (viscous_friction * v_max + load_force) / p_load  # Eq. (4.4)


def required_flow(area: float, v_max: float) -> float:
    """Return the flow the valve must pass at v_max [m³/s]: q = A · v_max  (4.5).

    Parameters
    ----------
    area : float
        Effective piston area A of the chosen cylinder [m²].
    v_max : float
        Maximum piston velocity [m/s] (4.2).

    Returns
    -------
    float
        q [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.5), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The CGT3 50/22 annulus π/4·(50² − 22²) mm² at 0.111 m/s: 1.76e-4 m³/s, the thesis's
    10.55 L/min (thesis §4.1, (4.5)):

    >>> area = math.pi / 4 * (0.050**2 - 0.022**2)
    >>> f"{required_flow(area, 0.111) * 60e3:.2f} L/min"
    '10.55 L/min'
    """
    return area * v_max  # Eq. (4.5)


def load_pressure_at_vmax(
    viscous_friction: float, v_max: float, load_force: float, area: float
) -> float:
    """Return the load pressure at v_max with the chosen area [Pa]: (B · v_max + F_L) / A  (4.6).

    Parameters
    ----------
    viscous_friction : float
        Viscous friction coefficient B [N·s/m].
    v_max : float
        Maximum piston velocity [m/s] (4.2).
    load_force : float
        Load force F_L [N].
    area : float
        Effective piston area A of the chosen cylinder [m²].

    Returns
    -------
    float
        p_L,vmax [Pa, gauge]; negative when the load aids the motion.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.6), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The thesis's load on the CGT3 50/22 annulus: 4.42 MPa (thesis §4.1, (4.6)):

    >>> area = math.pi / 4 * (0.050**2 - 0.022**2)
    >>> f"{load_pressure_at_vmax(1000.0, 0.111, 6880.0, area):.3g}"
    '4.42e+06'
    """
    return (viscous_friction * v_max + load_force) / area  # Eq. (4.6)


def valve_pressure_drop(supply_pressure: float, p_load_vmax: float) -> float:
    """Return the total pressure drop across the valve at v_max [Pa]: Δp_T = p_S − p_L,vmax  (4.7).

    Parameters
    ----------
    supply_pressure : float
        Supply pressure p_S [Pa, gauge].
    p_load_vmax : float
        Load pressure at v_max p_L,vmax [Pa, gauge] (4.6).

    Returns
    -------
    float
        Δp_T [Pa] (a pressure difference).

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.7), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    70 bar less the thesis's 4.42 MPa: 2.58 MPa (thesis §4.1, (4.7)):

    >>> f"{valve_pressure_drop(70e5, 4.42e6):.3g}"
    '2.58e+06'
    """
    return supply_pressure - p_load_vmax  # Eq. (4.7)


def flow_coefficient(flow: float, pressure_drop: float) -> float:
    """Return the valve flow coefficient K_v [m³/(s·√Pa)] = q / √Δp  (4.8), Δp the **total** drop.

    Parameters
    ----------
    flow : float
        Flow q the valve must pass [m³/s] (4.5).
    pressure_drop : float
        Total pressure drop across the valve Δp_T [Pa] (4.7).

    Returns
    -------
    float
        K_v [m³/(s·√Pa)].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.8), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The thesis's 1.76e-4 m³/s at 2.58 MPa needs K_v = 1.1e-7 (thesis §4.1, (4.8)):

    >>> f"{flow_coefficient(1.76e-4, 2.58e6):.2g}"
    '1.1e-07'
    """
    return flow / math.sqrt(pressure_drop)  # Eq. (4.8)


def kv_band(kv_required: float, factor: float = 2.0) -> tuple[float, float]:
    """Return the acceptance band of the catalogue K_v: K_v/2 ≤ K_v,cat ≤ 2·K_v  (4.9).

    Parameters
    ----------
    kv_required : float
        Required flow coefficient K_v [m³/(s·√Pa)] (4.8).
    factor : float
        Width of the band [-]: the thesis's 2.

    Returns
    -------
    tuple of float
        (K_v / factor, K_v · factor) [m³/(s·√Pa)].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.9), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.

    Examples
    --------
    The thesis's K_v = 1.1e-7 accepts 0.55e-7 … 2.2e-7 (thesis §4.1, (4.9)), which the
    Moog 760 10 gpm's 2.40e-7 of Table 4.3 misses and its 5 gpm's 1.20e-7 meets:

    >>> [f"{k:.2g}" for k in kv_band(1.1e-7)]
    ['5.5e-08', '2.2e-07']
    """
    return kv_required / factor, kv_required * factor  # Eq. (4.9)


def area_ratio(reservoir_pressure: float, supply_pressure: float) -> float:
    """Return the bootstrap reservoir area ratio A_S/A_T = p_T / p_S  (3.38), both gauge [Pa].

    Parameters
    ----------
    reservoir_pressure : float
        Target static reservoir pressure p_T [Pa, gauge].
    supply_pressure : float
        Supply pressure p_S [Pa, gauge].

    Returns
    -------
    float
        A_S/A_T [-].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.38).

    Examples
    --------
    The thesis's 2.8 bar reservoir on a 70 bar supply: 0.04 (thesis §4.1, (3.38)):

    >>> area_ratio(2.8e5, 70e5)
    0.04
    """
    return reservoir_pressure / supply_pressure  # Eq. (3.38)


def accumulator_precharge(fraction: float, working_pressure: float) -> float:
    """Return the gas pre-charge p_0 = fraction × working pressure [Pa, gauge].

    The thesis takes a fraction of 0.7…0.9; the pre-charge is as set on the ground at the
    charging temperature (:func:`accumulator_precharge_abs`).

    Parameters
    ----------
    fraction : float
        Pre-charge fraction [-] (thesis: 0.7…0.9).
    working_pressure : float
        Accumulator working pressure p_1 [Pa, gauge].

    Returns
    -------
    float
        p_0 [Pa, gauge].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024 (the fraction 0.7…0.9).
    """
    return fraction * working_pressure


def accumulator_precharge_abs(req: Requirements, precharge: float) -> float:
    """Return the pre-charge at the design's gas temperature [Pa, ABSOLUTE].

    ``precharge`` is set on the ground at the requirements' charging temperature.  Charged on
    the ground: + the ISA sea-level pressure; at the gas temperature T (the environment's fluid
    temperature when it names one, else the charging temperature T_0): × T/T_0
    (:func:`hydsize.components.accumulator.precharge_at`, HYDAC FPU manual §4.1).

    Parameters
    ----------
    req : Requirements
        The requirements (charging temperature T_0, fluid temperature).
    precharge : float
        Pre-charge p_0 [Pa, gauge], set on the ground at the charging temperature.

    Returns
    -------
    float
        The pre-charge the gas holds at T [Pa, ABSOLUTE].

    References
    ----------
    HYDAC, FPU manual, p. 44, §4.1.
    """
    gas = (req.fluid_temperature if req.fluid_name is not None
           and req.fluid_temperature is not None else req.accumulator_charging_temperature)
    return precharge_at(precharge + SEA_LEVEL_PRESSURE, req.accumulator_charging_temperature,
                        gas)


#: HYDAC's rule for an accumulator storing energy: the pre-charge p_0 ≤ 0.9·p_1, p_1 the
#: (minimum) working pressure, and at the highest operating temperature when the
#: temperature varies (4ming.de "Hydraulic accumulator"; olaer.com.au "Correct pre-charge
#: settings"; docs/catalog-sources.md §5).  The thesis's 90 % of the working pressure is
#: this rule at the charging temperature.
PRECHARGE_WORKING_RATIO_MAX = 0.9


def hottest_gas_state(req: Requirements) -> tuple[float, float]:
    """Return the gas state at which the accumulator's pre-charge is highest as gauge.

    The hottest gas temperature and the highest altitude of the requirements' envelope.
    The gas follows the fluid (docs/simulation.md): the top of ``fluid_temperature_range``,
    else ``fluid_temperature`` when a fluid is named, else the charging temperature; the
    top of ``altitude_range``, else ``altitude`` (the ambient there is lowest).

    Parameters
    ----------
    req : Requirements
        The requirements.

    Returns
    -------
    tuple of float
        (T [K], altitude [m]).
    """
    if req.fluid_temperature_range is not None:
        temp = req.fluid_temperature_range[1]
    elif req.fluid_name is not None and req.fluid_temperature is not None:
        temp = req.fluid_temperature
    else:
        temp = req.accumulator_charging_temperature
    alt = req.altitude if req.altitude_range is None else max(req.altitude_range)
    return temp, alt


def precharge_at_hottest(req: Requirements, precharge: float) -> float:
    """Return the pre-charge at :func:`hottest_gas_state` [Pa, gauge at that altitude].

    Absolute on the ground (+ the ISA sea-level pressure), × T/T_0 (HYDAC FPU manual
    §4.1), − the ambient there.

    Parameters
    ----------
    req : Requirements
        The requirements (charging temperature, envelope).
    precharge : float
        The pre-charge setting [Pa gauge], set on the ground at the charging temperature.

    Returns
    -------
    float
        The pre-charge at the hottest gas state [Pa gauge].

    Examples
    --------
    >>> from hydsize.requirements import Requirements
    >>> r = Requirements(0.05, 1.0, 0.5, 13.1, 6880.0, 1000.0, 70e5, 25.0, 0.35, 2.8e5,
    ...                  0.9, 75e5, fluid_temperature_range=(233.15, 373.15))
    >>> round(precharge_at_hottest(r, 67.5e5) / 1e5, 1)  # 67.5 bar at 20 °C, at 100 °C
    86.2
    """
    from hydsize.atmosphere import ambient_pressure

    temp, alt = hottest_gas_state(req)
    return precharge_at(precharge + SEA_LEVEL_PRESSURE, req.accumulator_charging_temperature,
                        temp) - ambient_pressure(alt)


def precharge_fraction_max_hot(req: Requirements) -> float:
    """Return the largest pre-charge fraction that passes ``precharge_hot``.

    The fraction [-] of the working pressure, set at the charging temperature, whose
    pre-charge stays ≤ :data:`PRECHARGE_WORKING_RATIO_MAX` × the working pressure at
    :func:`hottest_gas_state` (the inverse of :func:`precharge_at_hottest`).

    Parameters
    ----------
    req : Requirements
        The requirements.

    Returns
    -------
    float
        The largest fraction [-].
    """
    from hydsize.atmosphere import ambient_pressure

    temp, alt = hottest_gas_state(req)
    p_w = req.accumulator_working_pressure
    limit_abs = PRECHARGE_WORKING_RATIO_MAX * p_w + ambient_pressure(alt)
    return (limit_abs * req.accumulator_charging_temperature / temp - SEA_LEVEL_PRESSURE) / p_w


def hydraulic_natural_frequency(
    bulk_modulus: float, area: float, total_volume: float, mass: float
) -> float:
    """Return the hydraulic natural frequency ω_h [rad/s] of a symmetric cylinder at mid-stroke.

    ω_h = √(4 β A² / (V_t M))  (docs/model.md §2, standard practice; Merritt 1967 §6.3).

    Parameters
    ----------
    bulk_modulus : float
        Effective bulk modulus of the oil β [Pa].
    area : float
        Effective piston area A [m²].
    total_volume : float
        Total oil volume of both chambers V_t [m³].
    mass : float
        Moving mass M [kg].

    Returns
    -------
    float
        ω_h [rad/s].

    References
    ----------
    Merritt, H. E., *Hydraulic Control Systems*, Wiley, 1967, §6.3.

    Examples
    --------
    The thesis's CGT3 50/22-500 (Table 4.1: annulus 1.58e-3 m², oil volume 3.95e-4 m³) with
    its 13.1 kg at β = 1.4 GPa: about 1640 rad/s, 270 times the ω_n = 6 rad/s of (4.1), so
    the criterion ω_h ≥ 3·ω_n is far from binding (hand value √(4·1.4e9·1.58e-3²/(3.95e-4·13.1))
    = 1.64e3):

    >>> f"{hydraulic_natural_frequency(1.4e9, 1.58e-3, 3.95e-4, 13.1):.3g}"
    '1.64e+03'
    """
    return math.sqrt(4.0 * bulk_modulus * area**2 / (total_volume * mass))


# --- differential (single-rod) cylinders: docs/model.md §2 "Differential cylinders" ---

#: Area ratio a differential cylinder's sizing assumes when neither a part, nor
#: ``[cylinder] area_ratio``, nor ``[cylinder] bore``/``rod`` gives it: 2, one of ISO 3320's
#: preferred ratios (an assumption, named in the selection's notes).
ASSUMED_AREA_RATIO = 2.0


def meter_in_pressure_drop(supply_pressure: float, return_pressure: float, force: float,
                           area_in: float, area_out: float, edge_ratio: float) -> float:
    """Return the drop across the meter-in edge of a cylinder moving steadily [Pa] (D.2).

    The moving piston is fed through the supply edge of the chamber it moves into (area
    ``area_in`` A_i, edge coefficient K_i) and drains the other chamber (A_o, K_o) to the
    return.  One velocity v gives q_i = A_i v and q_o = A_o v, so by the edge law (3.8)
    Δp_o = (A_o K_i / (A_i K_o))² Δp_i, and the force balance (3.5)
    (p_S − Δp_i) A_i − (p_T + Δp_o) A_o = F gives

        Δp_i = (p_S A_i − p_T A_o − F) / (A_i + (A_o/A_i)² (K_i/K_o)² A_o)         (D.2)

    Parameters
    ----------
    supply_pressure, return_pressure : float
        p_S, p_T, gauge [Pa].
    force : float
        Force the piston delivers against the motion, F = F_load + B v [N].
    area_in, area_out : float
        A_i, A_o [m²]: extension A_A, A_B; retraction A_B, A_A.
    edge_ratio : float
        K_i/K_o [-]: 1 for a symmetric spool; extension r, retraction 1/r for a spool of
        flow ratio r = K_A/K_B.

    Returns
    -------
    float
        Δp_i [Pa] (a pressure difference).

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.5), (3.8).  (D.2) is hydsize's, docs/model.md §2 "Differential
    cylinders".

    Examples
    --------
    For a symmetric valve and cylinder (A_i = A_o, K_i = K_o) it is the thesis's equal
    split of (4.7) over two edges, (p_S − p_T − F/A)/2.

    >>> meter_in_pressure_drop(70e5, 0.0, 0.0, 1e-3, 1e-3, 1.0)
    3500000.0
    """
    out_factor = (area_out / area_in) ** 2 * edge_ratio**2
    return ((supply_pressure * area_in - return_pressure * area_out - force)
            / (area_in + out_factor * area_out))  # Eq. (D.2)


def meter_out_pressure_drop(meter_in_drop: float, area_in: float, area_out: float,
                            edge_ratio: float) -> float:
    """Return the drop across the meter-out edge Δp_o = (A_o K_i/(A_i K_o))² Δp_i [Pa] (D.2).

    Parameters
    ----------
    meter_in_drop : float
        Drop across the meter-in edge Δp_i [Pa] (D.2).
    area_in, area_out : float
        A_i, A_o [m²]: extension A_A, A_B; retraction A_B, A_A.
    edge_ratio : float
        K_i/K_o [-].

    Returns
    -------
    float
        Δp_o [Pa] (a pressure difference).
    """
    return (area_out / area_in * edge_ratio) ** 2 * meter_in_drop


def steady_velocity(edge_coefficient_in: float, opening: float, meter_in_drop: float,
                    area_in: float) -> float:
    """Return the steady piston speed v = K_i u √Δp_i / A_i [m/s] (D.3), from the meter-in edge (3.8).

    Parameters
    ----------
    edge_coefficient_in : float
        K_i [m³/(s·√Pa)] (K_edge,A extending, K_edge,B retracting).
    opening : float
        Valve opening u [-].
    meter_in_drop : float
        Drop across the meter-in edge Δp_i [Pa] (D.2).
    area_in : float
        Area of the chamber the piston moves into A_i [m²].

    Returns
    -------
    float
        v [m/s]; 0 when Δp_i ≤ 0.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.8).
    """
    if meter_in_drop <= 0.0:
        return 0.0
    return edge_coefficient_in * opening * math.sqrt(meter_in_drop) / area_in  # Eq. (D.3)


def reversal_pressure_jump(supply_pressure: float, return_pressure: float,
                           extension_load: float, retraction_load: float, area_a: float,
                           area_b: float, flow_ratio: float = 1.0) -> float:
    """Return the jump of p_A when the motion reverses from extension to retraction [Pa] (D.4).

    Moving slowly out, p_A = p_S − Δp_A (D.2); moving slowly in, p_A = p_T + Δp_o of the
    retraction, A_A draining through its meter-out edge.  The difference is

        Δp_A,rev = p_T + (φ/r)² Δp_B,ret − (p_S − Δp_A,ext)                         (D.4)

    (loads at v → 0: F_L out, F_R in); it is 0 for a double-rod cylinder with a symmetric
    spool and for a spool matched to the area ratio (r = φ), where both sides give (D.1).

    Parameters
    ----------
    supply_pressure, return_pressure : float
        p_S, p_T [Pa, gauge].
    extension_load, retraction_load : float
        F_L opposing extension, F_R opposing retraction [N].
    area_a, area_b : float
        A_A (full bore), A_B (annulus) [m²].
    flow_ratio : float
        Flow ratio of the spool r = K_A/K_B [-].

    Returns
    -------
    float
        Δp_A,rev [Pa] (a pressure difference).
    """
    dp_a = meter_in_pressure_drop(supply_pressure, return_pressure, extension_load,
                                  area_a, area_b, flow_ratio)
    dp_b = meter_in_pressure_drop(supply_pressure, return_pressure, retraction_load,
                                  area_b, area_a, 1.0 / flow_ratio)
    p_a_out = supply_pressure - dp_a
    p_a_in = return_pressure + meter_out_pressure_drop(dp_b, area_b, area_a, 1.0 / flow_ratio)
    return p_a_in - p_a_out  # Eq. (D.4)


def side_flow_coefficient(flow_in: float, supply_pressure: float, load_pressure_in: float,
                          area_in: float, area_out: float, edge_ratio: float,
                          a_over_in: float) -> float:
    """Return the catalogue K_v,cat a valve needs to move one way at ``flow_in`` [m³/(s·√Pa)] (D.5).

    The meter-in edge must pass q_i = A_i v_max across Δp_i of (D.2) (p_T neglected, as
    (4.7) does, F = p_L,i A_i with p_L,i = (B v_max + F)/A_i (4.6)):

        K_v,cat = (K_A/K_i) · q_i / √(2 Δp_i)                                        (D.5)

    K_v,cat refers to the valve's A edges (its rated flow, K_edge,A = √2 K_v,cat,
    docs/model.md §2 item 1); ``a_over_in`` = K_A/K_i is 1 extending and r retracting.
    For a symmetric valve and cylinder Δp_i = (p_S − p_L)/2 and (D.5) is (4.8).

    Parameters
    ----------
    flow_in : float
        Flow into the moving chamber q_i = A_i v_max [m³/s].
    supply_pressure : float
        p_S [Pa, gauge].
    load_pressure_in : float
        p_L,i [Pa, gauge] (4.6) on the meter-in area.
    area_in, area_out : float
        A_i, A_o [m²].
    edge_ratio : float
        K_i/K_o [-].
    a_over_in : float
        K_A/K_i [-].

    Returns
    -------
    float
        K_v,cat [m³/(s·√Pa)]; ``inf`` when Δp_i ≤ 0.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (4.6)–(4.8).
    """
    dp_in = meter_in_pressure_drop(supply_pressure, 0.0, load_pressure_in * area_in, area_in,
                                   area_out, edge_ratio)
    if dp_in <= 0.0:
        return math.inf
    return a_over_in * flow_in / math.sqrt(2.0 * dp_in)  # Eq. (D.5)


def valve_flow_coefficients(supply_pressure: float, flow_extension: float,
                            flow_retraction: float, p_load_extension: float,
                            p_load_retraction: float, area_a: float, area_b: float,
                            flow_ratio: float = 1.0) -> tuple[float, float]:
    """Return (K_v,ext, K_v,ret) of (D.5) for a spool of flow ratio r = K_A/K_B [m³/(s·√Pa)].

    Parameters
    ----------
    supply_pressure : float
        p_S [Pa, gauge].
    flow_extension, flow_retraction : float
        q_A = A_A v_max, q_B = A_B v_max [m³/s].
    p_load_extension, p_load_retraction : float
        p_L,vmax of each direction [Pa, gauge] (4.6).
    area_a, area_b : float
        A_A (full bore), A_B (annulus) [m²].
    flow_ratio : float
        r = K_A/K_B [-].

    Returns
    -------
    tuple of float
        (K_v,ext, K_v,ret) [m³/(s·√Pa)].
    """
    ext = side_flow_coefficient(flow_extension, supply_pressure, p_load_extension, area_a,
                                area_b, flow_ratio, 1.0)
    ret = side_flow_coefficient(flow_retraction, supply_pressure, p_load_retraction, area_b,
                                area_a, 1.0 / flow_ratio, flow_ratio)
    return ext, ret


def hydraulic_stiffness(bulk_modulus: float, area_a: float, area_b: float, volume_a: float,
                        volume_b: float) -> float:
    """Return the oil-column stiffness of the two chambers k_h = β (A_A²/V_A + A_B²/V_B) [N/m] (D.6).

    Parameters
    ----------
    bulk_modulus : float
        Effective bulk modulus β [Pa].
    area_a, area_b : float
        A_A, A_B [m²].
    volume_a, volume_b : float
        Oil volumes of chambers A and B V_A, V_B [m³].

    Returns
    -------
    float
        k_h [N/m].
    """
    return bulk_modulus * (area_a**2 / volume_a + area_b**2 / volume_b)  # Eq. (D.6)


def worst_position(area_a: float, area_b: float, stroke: float, dead_volume_a: float = 0.0,
                   dead_volume_b: float = 0.0) -> float:
    """Return the piston position x* [m from mid-stroke] of the lowest hydraulic stiffness (D.7).

    dk_h/dx = 0 of (D.6) with V_A = V_A0 + A_A (L/2 + x), V_B = V_B0 + A_B (L/2 − x) gives
    V_A / V_B = (A_A/A_B)^{3/2} = φ^{3/2} (D.7), solved for x and kept within the stroke;
    x* = 0 (mid-stroke) for equal areas and dead volumes.

    Parameters
    ----------
    area_a, area_b : float
        A_A, A_B [m²].
    stroke : float
        Stroke L [m].
    dead_volume_a, dead_volume_b : float
        Dead volumes V_A0, V_B0 [m³].

    Returns
    -------
    float
        x* [m], within ±L/2.
    """
    k = (area_a / area_b) ** 1.5
    x = ((k * (dead_volume_b + area_b * 0.5 * stroke) - dead_volume_a - area_a * 0.5 * stroke)
         / (area_a + k * area_b))  # Eq. (D.7)
    return min(max(x, -0.5 * stroke), 0.5 * stroke)


def hydraulic_natural_frequency_min(bulk_modulus: float, area_a: float, area_b: float,
                                    stroke: float, mass: float, dead_volume_a: float = 0.0,
                                    dead_volume_b: float = 0.0) -> tuple[float, float]:
    """Return the lowest hydraulic natural frequency over the stroke ω_h,min [rad/s] and where (D.8).

    ω_h = √(k_h / M) of (D.6) at the worst position x* of (D.7).  Without dead volumes

        ω_h,min = √(β (√A_A + √A_B)² / (L M))                                       (D.8)

    at L/2 + x* = √φ L/(1 + √φ) from the A end; with A_A = A_B = A it is the symmetric
    √(4 β A² / (V_t M)), V_t = A L, at mid-stroke.

    Parameters
    ----------
    bulk_modulus : float
        Effective bulk modulus β [Pa].
    area_a, area_b : float
        A_A, A_B [m²].
    stroke : float
        Stroke L [m].
    mass : float
        Moving mass M [kg].
    dead_volume_a, dead_volume_b : float
        Dead volumes V_A0, V_B0 [m³].

    Returns
    -------
    tuple of float
        (ω_h,min [rad/s], x* [m from mid-stroke]).

    References
    ----------
    Merritt, H. E., *Hydraulic Control Systems*, Wiley, 1967, §6.3 (the symmetric case).
    """
    x = worst_position(area_a, area_b, stroke, dead_volume_a, dead_volume_b)
    va = dead_volume_a + area_a * (0.5 * stroke + x)
    vb = dead_volume_b + area_b * (0.5 * stroke - x)
    return math.sqrt(hydraulic_stiffness(bulk_modulus, area_a, area_b, va, vb) / mass), x


@dataclass(frozen=True)
class SizingResult:
    """Everything docs/model.md §2 computes for one set of requirements and one cylinder area.

    All SI; pressures gauge.  Field names are the public JSON keys of ``hydsize size --json``.
    """

    omega_n: float  #: [rad/s] (4.1)
    v_max: float  #: [m/s] (4.2)
    p_load: float  #: [Pa] (4.3)
    area_required: float  #: [m²] A_e (4.4)
    cylinder_area: float  #: [m²] A of the chosen cylinder
    flow_required: float  #: [m³/s] (4.5)
    pump_flow: float  #: [m³/s] q (1 + margin)
    pump_displacement: float  #: [m³/rev] pump_flow / speed
    p_load_vmax: float  #: [Pa] (4.6)
    dp_valve: float  #: [Pa] (4.7)
    kv_required: float  #: [m³/(s·√Pa)] (4.8)
    kv_min: float  #: [m³/(s·√Pa)] (4.9)
    kv_max: float  #: [m³/(s·√Pa)] (4.9)
    area_ratio: float  #: [-] (3.38)
    reservoir_pressure: float  #: [Pa] target static p_T
    accumulator_precharge: float  #: [Pa]
    relief_cracking_pressure: float  #: [Pa], gauge
    omega_h: float  #: [rad/s] hydraulic natural frequency of the cylinder
    valve_frequency_min: float  #: [rad/s] valve natural frequency wanted: ratio × ω_n
    #: [m³] gas volume V_0 the accumulator needs: max of the motion and the hold parts
    #: (the hold part once a servo valve's leakage is known: :func:`with_accumulator_hold`)
    accumulator_volume_required: float = 0.0
    accumulator_volume_motion: float = 0.0  #: [m³] (a) for the motion deficit
    accumulator_volume_hold: float = 0.0  #: [m³] (b) for ``[accumulator] hold_time``
    accumulator_hold_pressure: float = 0.0  #: [Pa] lowest p_S that holds the load (b)
    # --- both directions; for a double-rod cylinder A_B = A, φ = 1 (docs/model.md §2) ---
    cylinder_area_ratio: float = 1.0  #: [-] φ = A_A/A_B of the cylinder sized with
    rod_side_area: float = 0.0  #: [m²] A_B = A_A/φ, the retraction side
    rod_side_area_required: float = 0.0  #: [m²] A_e,B = (B v_max + F_R)/p_L (4.4 on B)
    flow_required_retraction: float = 0.0  #: [m³/s] q_B = A_B v_max into B (4.5)
    p_load_vmax_retraction: float = 0.0  #: [Pa] (B v_max + F_R)/A_B (4.6); < 0: load aids
    dp_valve_retraction: float = 0.0  #: [Pa] p_S − p_L,vmax,ret (4.7)
    kv_required_extension: float = 0.0  #: [m³/(s·√Pa)] (D.5) extending, spool of the design
    kv_required_retraction: float = 0.0  #: [m³/(s·√Pa)] (D.5) retracting
    kv_required_matched: float = 0.0  #: [m³/(s·√Pa)] K_v with a spool matched to φ (r = φ)
    chamber_pressure_a_rest: float = 0.0  #: [Pa] p_A at rest (D.1), p_T the target
    chamber_pressure_b_rest: float = 0.0  #: [Pa] p_B at rest (D.1)
    reversal_pressure_jump: float = 0.0  #: [Pa] |Δp_A| on reversal, symmetric spool (D.4)
    omega_h_position: float = 0.0  #: [m] x* of ω_h,min from mid-stroke (D.7)
    differential_volume: float = 0.0  #: [m³] (A_A − A_B) L the reservoir takes up

    def as_dict(self) -> dict[str, float]:
        """Return the fields as a dict keyed by the public JSON names (SI)."""
        return asdict(self)

    @property
    def limiting_direction(self) -> str:
        """``"extension"`` or ``"retraction"``: the direction that sets K_v (D.5)."""
        return ("retraction" if self.kv_required_retraction > self.kv_required_extension
                else "extension")


#: SI unit of every SizingResult field (for JSON and reports).
SIZING_UNITS: dict[str, str] = {
    "omega_n": "rad/s", "v_max": "m/s", "p_load": "Pa", "area_required": "m**2",
    "cylinder_area": "m**2", "flow_required": "m**3/s", "pump_flow": "m**3/s",
    "pump_displacement": "m**3", "p_load_vmax": "Pa", "dp_valve": "Pa",
    "kv_required": "m**3/(s*Pa**0.5)", "kv_min": "m**3/(s*Pa**0.5)",
    "kv_max": "m**3/(s*Pa**0.5)", "area_ratio": "1", "reservoir_pressure": "Pa",
    "accumulator_precharge": "Pa", "relief_cracking_pressure": "Pa", "omega_h": "rad/s",
    "valve_frequency_min": "rad/s", "accumulator_volume_required": "m**3",
    "accumulator_volume_motion": "m**3", "accumulator_volume_hold": "m**3",
    "accumulator_hold_pressure": "Pa", "cylinder_area_ratio": "1", "rod_side_area": "m**2",
    "rod_side_area_required": "m**2", "flow_required_retraction": "m**3/s",
    "p_load_vmax_retraction": "Pa", "dp_valve_retraction": "Pa",
    "kv_required_extension": "m**3/(s*Pa**0.5)", "kv_required_retraction": "m**3/(s*Pa**0.5)",
    "kv_required_matched": "m**3/(s*Pa**0.5)", "chamber_pressure_a_rest": "Pa",
    "chamber_pressure_b_rest": "Pa", "reversal_pressure_jump": "Pa", "omega_h_position": "m",
    "differential_volume": "m**3",
}


#: Sizing keys that are legitimately 0 (no motion deficit, no hold requirement).
SIZING_MAY_BE_ZERO = frozenset({"accumulator_volume_required", "accumulator_volume_motion",
                                "accumulator_volume_hold", "accumulator_hold_pressure",
                                "rod_side_area_required", "reversal_pressure_jump",
                                "omega_h_position", "differential_volume",
                                "chamber_pressure_a_rest", "chamber_pressure_b_rest"})
#: Sizing keys that may be negative: a load that aids the motion gives a negative p_L (4.6).
SIZING_SIGNED = frozenset({"p_load_vmax_retraction", "omega_h_position"})


def size_required_area(req: Requirements) -> float:
    """Return the required effective area A_e [m²] from the requirements alone, (4.1)–(4.4).

    Parameters
    ----------
    req : Requirements
        The requirements (SI).

    Returns
    -------
    float
        A_e [m²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.1)–(4.4), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.
    """
    w = natural_frequency(req.settling_time)
    v = max_velocity(req.max_step, w)
    return required_area(req.viscous_friction, v, req.load_force, load_pressure(req.supply_pressure))


def size_required_rod_side_area(req: Requirements) -> float:
    """Return the required area A_e,B [m²] of the retraction side, (4.4) with the retraction load (D.9).

    A_e,B = (B v_max + F_R)/p_L with F_R the load opposing retraction (−F_L when F_L aids
    it); 0 when the load's help exceeds the friction.  For a double-rod cylinder A_e
    covers both sides (its load aids retraction).

    Parameters
    ----------
    req : Requirements
        The requirements (SI).

    Returns
    -------
    float
        A_e,B [m²] (≥ 0).

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (4.4), after Furst, F. L.; De Negri, V. J.,
    *Projeto de sistemas hidráulicos de controle de posição*, UFSC, 2002.
    """
    w = natural_frequency(req.settling_time)
    v = max_velocity(req.max_step, w)
    return max(0.0, required_area(req.viscous_friction, v, req.retraction_load,
                                  load_pressure(req.supply_pressure)))  # Eq. (D.9)


def requirement_cylinder_areas(req: Requirements) -> tuple[float, float] | None:
    """Return (A_A, A_B) [m²] of ``[cylinder] bore``/``rod`` when given, else None.

    Parameters
    ----------
    req : Requirements
        The requirements (SI).

    Returns
    -------
    tuple of float or None
        (A_A, A_B) [m²]: full bore and annulus of a differential cylinder, the annulus twice
        for a double-rod one; None without bore and rod.
    """
    if req.cylinder_bore is None or req.cylinder_rod is None:
        return None
    full = math.pi / 4.0 * req.cylinder_bore**2
    annulus = math.pi / 4.0 * (req.cylinder_bore**2 - req.cylinder_rod**2)
    return (full, annulus) if req.differential else (annulus, annulus)


def size_system(
    req: Requirements,
    cylinder_area: float | None = None,
    cylinder_oil_volume: float | None = None,
    *,
    rod_side_area: float | None = None,
    stroke: float | None = None,
    flow_ratio: float = 1.0,
) -> SizingResult:
    """Run the whole §2 chain for a chosen cylinder.

    Parameters
    ----------
    req : Requirements
        The requirements (SI).
    cylinder_area : float, optional
        Effective piston area A of the chosen cylinder [m²] (a differential cylinder's
        full bore A_A); default ``req.cylinder_area``, ``[cylinder] bore``/``rod``, A_e.
        Once a cylinder is selected from a catalogue the caller passes its area.
    cylinder_oil_volume : float, optional
        Total oil volume of both chambers V_t [m³] for ω_h of a double-rod cylinder;
        default A · stroke.
    rod_side_area : float, optional
        A_B of a differential cylinder [m²]; default from the requirements' area ratio
        (or bore and rod), else :data:`ASSUMED_AREA_RATIO` (or the annulus (D.9) needs
        when that is larger).
    stroke : float, optional
        The cylinder's stroke L [m] for ω_h,min (D.8); default ``req.stroke``.
    flow_ratio : float
        Flow ratio r = K_A/K_B of the spool the design's K_v is sized for (D.5); 1: a
        symmetric spool.

    Returns
    -------
    SizingResult
        Every quantity of the chain (SI; pressures gauge).

    Raises
    ------
    SizingError
        When the chosen area cannot carry the load at the supply pressure (Δp_T ≤ 0).
    """
    given = requirement_cylinder_areas(req)
    area = req.cylinder_area if cylinder_area is None else cylinder_area
    if area is None and given is not None:
        area = given[0]
    w = natural_frequency(req.settling_time)
    v = max_velocity(req.max_step, w)
    pl = load_pressure(req.supply_pressure)
    ae = required_area(req.viscous_friction, v, req.load_force, pl)
    if area is None:
        area = ae
    if area <= 0:
        raise SizingError(f"cylinder area {area!r} m² must be > 0")
    if not req.differential:
        area_b = area
    elif rod_side_area is not None:
        area_b = rod_side_area
    elif cylinder_area is None and given is not None:
        area_b = given[1]
    elif req.cylinder_area_ratio is not None:
        area_b = area / req.cylinder_area_ratio
    else:  # assumed φ, unless the retraction needs a larger annulus (D.9)
        area_b = min(area, max(area / ASSUMED_AREA_RATIO, size_required_rod_side_area(req)))
    if not 0 < area_b <= area:
        raise SizingError(f"rod-side area {area_b!r} m² must be > 0 and ≤ the piston area "
                          f"{area!r} m²")
    phi = area / area_b
    q = required_flow(area, v)
    plv = load_pressure_at_vmax(req.viscous_friction, v, req.load_force, area)
    dpt = valve_pressure_drop(req.supply_pressure, plv)
    if dpt <= 0:
        raise SizingError(
            f"with a cylinder area of {area * 1e4:.4g} cm² the load pressure at v_max "
            f"({plv / 1e5:.4g} bar, (4.6)) reaches the supply pressure "
            f"({req.supply_pressure / 1e5:.4g} bar): no pressure is left for the valve (4.7). "
            f"Choose an area of at least {ae * 1e4:.4g} cm² (4.4) or raise the supply pressure"
        )
    f_ret = req.retraction_load
    q_b = required_flow(area_b, v)  # (4.5) on the B side
    plv_b = load_pressure_at_vmax(req.viscous_friction, v, f_ret, area_b)  # (4.6) on B
    dpt_b = valve_pressure_drop(req.supply_pressure, plv_b)
    if dpt_b <= 0:
        aeb = size_required_rod_side_area(req)
        raise SizingError(
            f"with a rod-side area of {area_b * 1e4:.4g} cm² the retraction load pressure at "
            f"v_max ({plv_b / 1e5:.4g} bar, (4.6)) reaches the supply pressure "
            f"({req.supply_pressure / 1e5:.4g} bar): no pressure is left for the valve (4.7). "
            f"Choose a rod-side area of at least {aeb * 1e4:.4g} cm² (D.9) or raise the "
            "supply pressure")
    if req.differential:
        kv_ext, kv_ret = valve_flow_coefficients(req.supply_pressure, q, q_b, plv, plv_b,
                                                 area, area_b, flow_ratio)
        kv = max(kv_ext, kv_ret)
        kv_matched = max(valve_flow_coefficients(req.supply_pressure, q, q_b, plv, plv_b,
                                                 area, area_b, phi))
    else:  # the thesis's (4.8); retraction, aided by F_L, needs less
        kv_ext = kv = flow_coefficient(q, dpt)
        kv_ret = flow_coefficient(q_b, dpt_b)
        kv_matched = kv
    kmin, kmax = kv_band(kv, req.kv_band_factor)
    pump_q = q * (1.0 + req.flow_margin)
    length = req.stroke if stroke is None else stroke
    if req.differential:
        omega_h, x_h = hydraulic_natural_frequency_min(req.fluid.bulk_modulus, area, area_b,
                                                       length, req.moving_mass)
    else:
        vt = area * length if cylinder_oil_volume is None else cylinder_oil_volume
        omega_h = hydraulic_natural_frequency(req.fluid.bulk_modulus, area, vt, req.moving_mass)
        x_h = 0.0
    p_a0, p_b0 = chamber_pressures_at_rest(req.supply_pressure, req.reservoir_pressure,
                                           req.load_force, area, area_b)
    jump = abs(reversal_pressure_jump(req.supply_pressure, req.reservoir_pressure,
                                      req.load_force, f_ret, area, area_b, flow_ratio))
    p0 = accumulator_precharge(req.accumulator_precharge_fraction,
                               req.accumulator_working_pressure)
    from hydsize.atmosphere import ambient_pressure

    acc = accumulator_volume_required(
        precharge_abs=accumulator_precharge_abs(req, p0),
        working=req.accumulator_working_pressure,
        relief_cracking_pressure=req.relief_cracking_pressure,
        ambient=ambient_pressure(req.altitude),
        area=area, max_step=req.max_step, omega_n=w, pump_flow=pump_q,
        load_force=req.load_force, area_ratio_=area_ratio(req.reservoir_pressure,
                                                          req.supply_pressure))
    return SizingResult(
        omega_n=w,
        v_max=v,
        p_load=pl,
        area_required=ae,
        cylinder_area=area,
        flow_required=q,
        pump_flow=pump_q,
        pump_displacement=pump_q / req.pump_speed,
        p_load_vmax=plv,
        dp_valve=dpt,
        kv_required=kv,
        kv_min=kmin,
        kv_max=kmax,
        area_ratio=area_ratio(req.reservoir_pressure, req.supply_pressure),
        reservoir_pressure=req.reservoir_pressure,
        accumulator_precharge=accumulator_precharge(
            req.accumulator_precharge_fraction, req.accumulator_working_pressure
        ),
        relief_cracking_pressure=req.relief_cracking_pressure,
        omega_h=omega_h,
        valve_frequency_min=req.valve_frequency_ratio * w,
        accumulator_volume_required=acc.volume_required,
        accumulator_volume_motion=acc.volume_motion,
        cylinder_area_ratio=phi,
        rod_side_area=area_b,
        rod_side_area_required=size_required_rod_side_area(req) if req.differential else ae,
        flow_required_retraction=q_b,
        p_load_vmax_retraction=plv_b,
        dp_valve_retraction=dpt_b,
        kv_required_extension=kv_ext,
        kv_required_retraction=kv_ret,
        kv_required_matched=kv_matched,
        chamber_pressure_a_rest=max(p_a0, 0.0),
        chamber_pressure_b_rest=max(p_b0, 0.0),
        reversal_pressure_jump=jump,
        omega_h_position=x_h,
        differential_volume=(area - area_b) * length,
    )


def with_accumulator_hold(s: SizingResult, req: Requirements, *, valve_leakage: float,
                          pilot_leakage: float, edge_coefficient: float,
                          pump_leakage: float, pump_flow: float | None = None,
                          area_ratio_: float | None = None,
                          valve_leakage_test_pressure: float | None = None) -> SizingResult:
    """Return ``s`` with the accumulator volume re-sized for the chosen servo valve's leakage.

    Adds the pump-loss hold (b) of :func:`accumulator_volume_required` when the requirements
    give ``[accumulator] hold_time``; ``pump_flow`` and ``area_ratio_`` default to the
    sizing's (pass the chosen pump's delivery and reservoir's ratio when known).  The
    leakage laws are the simulation's defaults: the valve's spool leakage ``valve_leakage``
    (K_vin, rated at ``valve_leakage_test_pressure``, default 21 MPa) laminar, its pilot an
    orifice, the pump's ``pump_leakage`` laminar, each laminar one at the requirements' fluid
    viscosity from its reference viscosity (components/servo_valve.py, pump.py).

    Parameters
    ----------
    s : SizingResult
        The sizing to re-size.
    req : Requirements
        The requirements (SI).
    valve_leakage : float
        Spool leakage of the servo valve K_vin [m³/(s·√Pa)], rated at
        ``valve_leakage_test_pressure``.
    pilot_leakage : float
        Pilot leakage K_pilot [m³/(s·√Pa)] (3.10).
    edge_coefficient : float
        Coefficient of one open metering edge K_edge [m³/(s·√Pa)].
    pump_leakage : float
        Laminar leakage coefficient of the stopped pump K_leak [m³/(s·Pa)] (3.22), at its
        reference viscosity.
    pump_flow : float, optional
        Pump delivery [m³/s]; default ``s.pump_flow``.
    area_ratio_ : float, optional
        Reservoir area ratio A_S/A_T [-]; default ``s.area_ratio``.
    valve_leakage_test_pressure : float, optional
        Pressure drop at which ``valve_leakage`` is rated [Pa]; default 21 MPa.

    Returns
    -------
    SizingResult
        ``s`` with the accumulator volumes [m³] and hold pressure [Pa, gauge] replaced.
    """
    import dataclasses

    from hydsize.atmosphere import ambient_pressure
    from hydsize.components import servo_valve as sv
    from hydsize.components.pump import PUMP_LEAKAGE_REFERENCE_VISCOSITY
    from hydsize.fluid import laminar_viscosity_factor

    nu = req.fluid.kinematic_viscosity
    k_lam = sv.laminar_edge_coefficient(
        valve_leakage, sv.LEAKAGE_TEST_PRESSURE if valve_leakage_test_pressure is None
        else valve_leakage_test_pressure, sv.LEAKAGE_REFERENCE_VISCOSITY, nu)
    pump_leakage = pump_leakage * laminar_viscosity_factor(PUMP_LEAKAGE_REFERENCE_VISCOSITY, nu)

    acc = accumulator_volume_required(
        precharge_abs=accumulator_precharge_abs(req, s.accumulator_precharge),
        working=req.accumulator_working_pressure,
        relief_cracking_pressure=s.relief_cracking_pressure,
        ambient=ambient_pressure(req.altitude),
        area=s.cylinder_area, max_step=req.max_step, omega_n=s.omega_n,
        pump_flow=s.pump_flow if pump_flow is None else pump_flow, load_force=req.load_force,
        area_ratio_=s.area_ratio if area_ratio_ is None else area_ratio_,
        hold_time=req.accumulator_hold_time, valve_leakage=0.0,
        pilot_leakage=pilot_leakage, pump_leakage=pump_leakage,
        edge_coefficient=edge_coefficient, valve_laminar_leakage=k_lam)
    return dataclasses.replace(s, accumulator_volume_required=acc.volume_required,
                               accumulator_volume_motion=acc.volume_motion,
                               accumulator_volume_hold=acc.volume_hold,
                               accumulator_hold_pressure=acc.hold_pressure)


# --- accumulator gas volume (issue 13; docs/requirements.md [accumulator], docs/model.md §2) ---

#: Polytropic exponent of the discharge (nitrogen, adiabatic: a discharge over seconds).
ADIABATIC_EXPONENT = 1.4
#: Margin on the pressure that holds the load, (1 + m)·p_hold (hydsize choice: 10 %).
HOLD_PRESSURE_MARGIN = 0.10
#: Drop of p_S allowed while the accumulator covers a motion deficit (hydsize choice: 10 %).
MOTION_PRESSURE_DROP = 0.10


def gas_delivery_factor(precharge_abs: float, working: float, high: float, low: float,
                        ambient: float, gamma: float = ADIABATIC_EXPONENT) -> float:
    """Return the fluid delivered per unit gas volume between ``high`` and ``low`` [-].

    The accumulator's one gas law (:func:`hydsize.components.accumulator.delivery_factor`,
    the simulation's too): the gas, pre-charged to ``precharge_abs`` p_0 [Pa, ABSOLUTE, at
    the gas temperature], is charged slowly (isothermal, p_0 V_0 = p_1 V_1) to the working
    pressure p_1 and expands quickly (adiabatic, p V^γ = const) while the accumulator
    delivers:  V(p) = V_0 (p_0/p_1) (p_1/p)^{1/γ}, so from ``high`` to ``low``

        ΔV / V_0 = (p_0/p_1) [(p_1/p_low)^{1/γ} − (p_1/p_high)^{1/γ}],

    absolute pressures (gauge + ``ambient`` [Pa abs], the operating ambient); ``high`` is
    capped at p_1 and ``low`` floored at p_0 (below its pre-charge the accumulator is
    empty).  ``working``, ``high``, ``low`` gauge [Pa].

    Parameters
    ----------
    precharge_abs : float
        Pre-charge p_0 at the gas temperature [Pa, absolute].
    working : float
        Working pressure p_1 [Pa, gauge].
    high, low : float
        Pressures between which the accumulator delivers [Pa, gauge].
    ambient : float
        Operating ambient pressure [Pa, absolute].
    gamma : float
        Polytropic exponent of the discharge γ [-] (1.4: adiabatic nitrogen).

    Returns
    -------
    float
        ΔV / V_0 [-].

    Examples
    --------
    >>> round(gas_delivery_factor(67.5e5 + 101325.0, 75e5, 75e5, 67.5e5, 101325.0), 4)
    0.0694
    """
    return delivery_factor(precharge_abs, working + ambient, high + ambient, low + ambient,
                           gamma)


def motion_deficit_volume(area: float, max_step: float, omega_n: float,
                          pump_flow: float) -> float:
    """Return the volume the pump cannot give during the largest step [m³].

    The reference response of the sizing, x(t) = x_st (1 − (1 + ω_n t) e^{−ω_n t}) (critically
    damped, (4.1)–(4.2)), asks the flow A ẋ(t) = A x_st ω_n² t e^{−ω_n t}; the deficit is
    ∫ max(0, A ẋ − q_pump) dt over the step (0 when the pump covers the peak A x_st ω_n/e),
    in closed form between the two times t_1 < 1/ω_n < t_2 at which A ẋ = q_pump:
    [−A x_st (1 + ω_n t) e^{−ω_n t}] from t_1 to t_2 − q_pump (t_2 − t_1).  Pure Python
    (``hydsize size`` imports no numpy).

    Parameters
    ----------
    area : float
        Effective piston area A [m²].
    max_step : float
        Largest position step x_st [m].
    omega_n : float
        Natural frequency of the reference response ω_n [rad/s] (4.1).
    pump_flow : float
        Pump delivery q_pump [m³/s].

    Returns
    -------
    float
        Deficit volume [m³] (≥ 0).
    """
    a, w = area * abs(max_step), omega_n
    if a <= 0.0 or w <= 0.0 or pump_flow >= a * w / math.e:
        return 0.0
    if pump_flow <= 0.0:
        return a

    def demand(t: float) -> float:
        return a * w * w * t * math.exp(-w * t) - pump_flow

    def root(lo: float, hi: float) -> float:  # demand changes sign on [lo, hi]
        f_lo = demand(lo)
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            f_mid = demand(mid)
            if (f_mid > 0.0) == (f_lo > 0.0):
                lo, f_lo = mid, f_mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    t_peak = 1.0 / w
    t_far = t_peak
    while demand(t_far) > 0.0:
        t_far *= 2.0
    t1, t2 = root(0.0, t_peak), root(t_peak, t_far)

    def volume(t: float) -> float:
        return -a * (1.0 + w * t) * math.exp(-w * t)

    return max(0.0, volume(t2) - volume(t1) - pump_flow * (t2 - t1))


def hold_pressure(load_force: float, area: float, area_ratio_: float, leakage_flow: float,
                  edge_coefficient: float, margin: float = HOLD_PRESSURE_MARGIN) -> float:
    """Return the lowest p_S [Pa gauge] that still holds the design load after a pump loss.

    The piston needs p_A − p_B = F_L/A; the valve feeds the leakage through an open metering
    edge, Δp = (q_L/K_edge)²; with the bootstrap reservoir p_T = p_S·A_S/A_T (3.38), so

        p_hold = (1 + m) (F_L/A + (q_L/K_edge)²) / (1 − A_S/A_T).

    Parameters
    ----------
    load_force : float
        Load force F_L [N] (its magnitude is used).
    area : float
        Effective piston area A [m²].
    area_ratio_ : float
        Reservoir area ratio A_S/A_T [-] (3.38).
    leakage_flow : float
        Leakage q_L [m³/s].
    edge_coefficient : float
        Coefficient of the open metering edge K_edge [m³/(s·√Pa)]; ≤ 0 ignores the edge drop.
    margin : float
        Margin m [-] (hydsize choice: 10 %).

    Returns
    -------
    float
        p_hold [Pa, gauge].
    """
    dp_edge = (leakage_flow / edge_coefficient) ** 2 if edge_coefficient > 0 else 0.0
    return (1.0 + margin) * (abs(load_force) / area + dp_edge) / (1.0 - area_ratio_)


def hold_leakage_flow(pressure: float, area_ratio_: float, valve_leakage: float,
                      pilot_leakage: float, pump_leakage: float = 0.0,
                      valve_laminar_leakage: float = 0.0) -> float:
    """Return the leakage out of node S at p_S = ``pressure`` with the pump stopped [m³/s].

    q_L = (1 − r)[(√2 K_vin + K_pilot) √((1 − r) p) + (K_lam + K_leak) (1 − r) p]: the valve's
    spool at null with p_A = p_B = (p_S + p_T)/2 — an orifice-law leakage K_vin (3.8) or a
    laminar one K_lam (``valve_laminar_leakage``, per edge q = K_lam Δp: the simulation's
    default law, components/servo_valve.py) — its pilot (3.10), the stopped pump's laminar
    leakage backwards (3.22); r = A_S/A_T of which the bootstrap piston returns r of the
    leaked volume to node S (the law the simulation is tested against, docs/simulation.md
    Events).  Coefficients at the fluid's viscosity.

    Parameters
    ----------
    pressure : float
        Supply pressure p_S [Pa, gauge].
    area_ratio_ : float
        Reservoir area ratio r = A_S/A_T [-].
    valve_leakage : float
        Orifice-law spool leakage K_vin [m³/(s·√Pa)] (3.8).
    pilot_leakage : float
        Pilot leakage K_pilot [m³/(s·√Pa)] (3.10).
    pump_leakage : float
        Laminar leakage of the stopped pump K_leak [m³/(s·Pa)] (3.22).
    valve_laminar_leakage : float
        Laminar spool leakage per edge K_lam [m³/(s·Pa)].

    Returns
    -------
    float
        q_L [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.8), (3.10), (3.22).
    """
    r = area_ratio_
    dp = (1.0 - r) * pressure
    return (1.0 - r) * ((math.sqrt(2.0) * valve_leakage + pilot_leakage) * math.sqrt(dp)
                        + (valve_laminar_leakage + pump_leakage) * dp)


@dataclass(frozen=True)
class AccumulatorSizing:
    """Gas volume the accumulator needs (SI; pressures gauge)."""

    volume_motion: float  #: [m³] gas volume for the motion deficit
    volume_hold: float  #: [m³] gas volume for the pump-loss hold
    volume_required: float  #: [m³] the larger of the two
    deficit_volume: float  #: [m³] fluid the pump cannot give over the largest step
    hold_volume: float  #: [m³] fluid the leakage takes over the hold time
    hold_pressure: float  #: [Pa] lowest p_S that holds the load
    hold_leakage: float  #: [m³/s] leakage at the start of the hold (upper bound)


def accumulator_volume_required(
    *, precharge_abs: float, working: float, relief_cracking_pressure: float, ambient: float,
    area: float, max_step: float, omega_n: float, pump_flow: float, load_force: float,
    area_ratio_: float, hold_time: float | None = None, valve_leakage: float = 0.0,
    pilot_leakage: float = 0.0, pump_leakage: float = 0.0, edge_coefficient: float = 0.0,
    valve_laminar_leakage: float = 0.0,
) -> AccumulatorSizing:
    """Return the gas volume V_0 [m³] for (a) the motion deficit and (b) the pump-loss hold.

    (a) ΔV_a = :func:`motion_deficit_volume`, delivered from p_1 down to (1 − 10 %) p_1.
    (b) ΔV_b = q_L(p_high) · hold_time, the leakage at the highest hold pressure (an upper
    bound: q_L falls with p_S), delivered from p_high = min(p_1, relief setting) — above its
    cracking pressure the relief valve dumps the stored fluid once the pump stops — down to
    the hold pressure (:func:`hold_pressure`).  Each V_0 = ΔV / :func:`gas_delivery_factor`
    (isothermal charge, adiabatic discharge), ``precharge_abs`` [Pa, ABSOLUTE] at the gas
    temperature (:func:`accumulator_precharge_abs`), the other pressures gauge at the
    operating ``ambient`` [Pa abs].

    Parameters
    ----------
    precharge_abs : float
        Pre-charge p_0 at the gas temperature [Pa, absolute].
    working : float
        Working pressure p_1 [Pa, gauge].
    relief_cracking_pressure : float
        Relief valve cracking pressure [Pa, gauge].
    ambient : float
        Operating ambient pressure [Pa, absolute].
    area : float
        Effective piston area A [m²].
    max_step : float
        Largest position step x_st [m].
    omega_n : float
        Natural frequency of the reference response ω_n [rad/s] (4.1).
    pump_flow : float
        Pump delivery [m³/s].
    load_force : float
        Load force F_L [N].
    area_ratio_ : float
        Reservoir area ratio A_S/A_T [-] (3.38).
    hold_time : float, optional
        Time the accumulator must hold the load after a pump loss [s]; None: no hold (b).
    valve_leakage, pilot_leakage : float
        K_vin, K_pilot [m³/(s·√Pa)] (:func:`hold_leakage_flow`).
    pump_leakage, valve_laminar_leakage : float
        K_leak, K_lam [m³/(s·Pa)] (:func:`hold_leakage_flow`).
    edge_coefficient : float
        K_edge of an open metering edge [m³/(s·√Pa)] (:func:`hold_pressure`).

    Returns
    -------
    AccumulatorSizing
        The volumes [m³], the hold pressure [Pa, gauge] and the hold leakage [m³/s].

    Raises
    ------
    SizingError
        When the gas can deliver nothing in the range (e.g. the pre-charge above the range).
    """
    da = motion_deficit_volume(area, max_step, omega_n, pump_flow)
    va = 0.0
    if da > 0.0:
        fa = gas_delivery_factor(precharge_abs, working, working,
                                 (1.0 - MOTION_PRESSURE_DROP) * (working + ambient) - ambient,
                                 ambient)
        if fa <= 0.0:
            raise SizingError(
                f"the accumulator pre-charge {(precharge_abs - ambient) / 1e5:.4g} bar (at the "
                f"gas temperature and operating ambient) leaves no gas range "
                f"above {(1 - MOTION_PRESSURE_DROP):.0%} of the working pressure for the motion "
                "deficit: lower the pre-charge fraction")
        va = da / fa
    vb = db = 0.0
    q_l = 0.0
    p_hold = 0.0
    if hold_time is not None:
        high = min(working, relief_cracking_pressure)
        q_l = hold_leakage_flow(high, area_ratio_, valve_leakage, pilot_leakage, pump_leakage,
                                valve_laminar_leakage)
        p_hold = hold_pressure(load_force, area, area_ratio_, q_l, edge_coefficient)
        db = q_l * hold_time
        fb = gas_delivery_factor(precharge_abs, working, high, p_hold, ambient)
        if fb <= 0.0:
            raise SizingError(
                f"no accumulator can hold the load after a pump loss: the hold needs p_S ≥ "
                f"{p_hold / 1e5:.4g} bar, the accumulator delivers from "
                f"{high / 1e5:.4g} bar (min of working pressure and relief setting) down to its "
                f"pre-charge {(precharge_abs - ambient) / 1e5:.4g} bar (gauge, at the gas "
                f"temperature and operating ambient): raise the working pressure or lower "
                "the pre-charge")
        vb = db / fb
    return AccumulatorSizing(va, vb, max(va, vb), da, db, p_hold, q_l)
