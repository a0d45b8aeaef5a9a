"""Double-rod (symmetric) or differential (single-rod) cylinder (docs/model.md §3.1).

The cylinder has dead volumes, end stops and friction.  Position x_c is measured from mid-stroke, positive = extension; the stroke spans −L/2…+L/2.
Chamber A is on the extension side (oil in A pushes +x): for a differential cylinder it is
the full-bore (cap) side, A_A = π/4·D², and chamber B the annulus (rod) side,
A_B = π/4·(D² − d²) = A_A / φ with the area ratio φ = A_A / A_B ≥ 1 (ISO 3320's φ).  A
double-rod cylinder is the case φ = 1, A_A = A_B = A.  Equations (3.1)–(3.6) with the two
areas:

    V_A = V_A0 + A_A (L/2 + x_c),   V_B = V_B0 + A_B (L/2 − x_c)            (3.1), (3.2)
    dp_A/dt = β/V_A (q_A − A_A v_c),  dp_B/dt = β/V_B (A_B v_c − q_B)       (3.3), (3.4)
    M dv_c/dt = p_A A_A − p_B A_B − F_fr(v_c) − F_L + F_stop                 (3.5)
    F_fr = f_v v  (viscous, 3.6)  or the thesis's polynomial (Table 3.1, Gonzalez 2012)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_choice, check_range, param

#: Thesis Table 3.1 (Gonzalez 2012) friction polynomial, descending powers of v [m/s] → N.
POLY_ADVANCE = (6.511e4, 1.298e3, 1.047e3, 1.498e3)
#: Same table, retraction (v < 0).
POLY_RETRACT = (-7.6699e4, -3.049e3, -1.542e3)

#: The friction models of ``cylinder.friction_model`` (stored as the index of the name).
FRICTION_MODELS = ("viscous", "polynomial")
FRICTION_VISCOUS = float(FRICTION_MODELS.index("viscous"))  #: f_v·v (3.6)
FRICTION_POLYNOMIAL = float(FRICTION_MODELS.index("polynomial"))  #: thesis Table 3.1

#: The cylinder types a requirement may name (``[cylinder] type``): double-rod is the thesis's.
CYLINDER_TYPES = ("double-rod", "differential")

#: Largest area ratio φ = A_A/A_B hydsize accepts: ISO 3320's preferred ratios end at 5
#: (the ISO 3320 series, docs/model.md §2 "Differential cylinders").
MAX_AREA_RATIO = 5.0


@dataclass(frozen=True)
class CylinderParameters:
    """Double-rod or differential cylinder (docs/model.md §3.1).

    ``piston_area`` is the area of chamber A (extension side); chamber B's is
    ``piston_area / area_ratio`` (:attr:`rod_side_area`).  ``area_ratio`` = 1 is the
    double-rod cylinder of the thesis.
    """

    piston_area: float = param(unit="m**2", display="cm**2",
                               doc="area A_A of chamber A, the extension side: a double-rod "
                                   "cylinder's annulus A = A_A = A_B, a differential "
                                   "cylinder's full bore π/4·D²")
    stroke: float = param(unit="m", display="mm", doc="stroke L (spans −L/2…+L/2)")
    moving_mass: float = param(unit="kg", display="kg",
                               doc="mass moved by the piston: piston, rod and load M_at")
    dead_volume: float = param(
        2.0e-5, unit="m**3", display="L",
        doc="dead volume of each chamber at its end of stroke V_A0 = V_B0 (ports, cushions)",
        source="hydsize choice: about 1 cm of a 50 mm bore (19.6 mL/cm) for ports and "
               "cushions; the thesis gives none (docs/model.md §3.9)",
        plausible=(1.0e-5, 4.0e-5, "half to twice the assumed 1 cm of bore"))
    viscous_friction: float = param(
        1000.0, unit="N*s/m", display="N*s/m", doc="viscous friction coefficient f_v (3.6)",
        source="thesis sizing example B = 1000 N·s/m (docs/model.md §2, eq. 4.4)")
    friction_model: float = param(
        "viscous", unit="1", display="1", choices=FRICTION_MODELS,
        doc='"viscous" f_v·v (3.6), or "polynomial": the thesis\'s polynomial (Table 3.1) '
            "blended through v = 0",
        source="hydsize choice: viscous, the model the sizing (4.4) assumes")
    friction_blend_velocity: float = param(
        1.0e-3, unit="m/s", display="mm/s",
        doc="velocity scale v_s of the tanh blend of the polynomial branches through v = 0",
        source="hydsize choice: 1 mm/s, well below the 0.1 m/s operating velocities")
    area_ratio: float = param(
        1.0, unit="1", display="1",
        doc="area ratio φ = A_A / A_B of the two chambers (ISO 3320's φ); 1: double rod, "
            "> 1: differential (single-rod) cylinder, A_B = π/4·(D² − d²)",
        source="thesis: double-rod CGT3 (φ = 1); a differential part gives its bore and rod")

    def __post_init__(self) -> None:
        """Check every parameter's range and the friction model."""
        check_range(self, "piston_area", low=0.0, high=1.0)
        check_range(self, "stroke", low=0.0, high=20.0)
        check_range(self, "moving_mass", low=0.0, high=1e6)
        check_range(self, "dead_volume", low=0.0, high=1.0)
        check_range(self, "viscous_friction", low=0.0, low_inclusive=True)
        check_choice(self, "friction_model")
        check_range(self, "friction_blend_velocity", low=0.0, high=1.0)
        check_range(self, "area_ratio", low=1.0, low_inclusive=True, high=MAX_AREA_RATIO)

    @property
    def rod_side_area(self) -> float:
        """Area A_B = A_A / φ of chamber B, the retraction side [m²]."""
        return self.piston_area / self.area_ratio


@kernel
def chamber_volumes(position: float, area_a: float, area_b: float, stroke: float,
                    dead_volume_a: float, dead_volume_b: float) -> tuple[float, float]:
    """Return the chamber volumes (V_A, V_B) [m³] at ``position`` x_c [m] (3.1), (3.2).

    Parameters
    ----------
    position : float
        Piston position x_c from mid-stroke [m], + extending.
    area_a, area_b : float
        The areas A_A, A_B of the two chambers [m²] (equal for a double-rod cylinder).
    stroke : float
        Stroke L [m].
    dead_volume_a, dead_volume_b : float
        Dead volumes V_A0, V_B0 [m³].

    Returns
    -------
    tuple of float
        (V_A, V_B) [m³].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.1), (3.2).
    """
    v_a = dead_volume_a + area_a * (0.5 * stroke + position)  # Eq. (3.1)
    v_b = dead_volume_b + area_b * (0.5 * stroke - position)  # Eq. (3.2)
    return v_a, v_b


@kernel
def viscous_friction_force(velocity: float, coefficient: float) -> float:
    """Return the viscous friction F_fr = f_v · v [N] (3.6), opposing ``velocity`` [m/s].

    Parameters
    ----------
    velocity : float
        Piston velocity v [m/s].
    coefficient : float
        Viscous friction coefficient f_v [N·s/m].

    Returns
    -------
    float
        F_fr [N], the sign of ``velocity``.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.6).
    """
    return coefficient * velocity  # Eq. (3.6)


@kernel
def polynomial_friction_force(velocity: float, blend_velocity: float) -> float:
    """Return the thesis friction polynomial (Table 3.1, Gonzalez 2012) [N], blended through v = 0.

    F⁺(v) = 6.511e4 v³ + 1.298e3 v² + 1.047e3 v + 1.498e3 (advance),
    F⁻(v) = −7.6699e4 v² − 3.049e3 v − 1.542e3 (retract);
    F = w F⁺ + (1 − w) F⁻ with w = (1 + tanh(v / v_s)) / 2 (hydsize's smooth blend, so the
    Coulomb-like jump of ≈ 3 kN at v = 0 becomes a steep but smooth ramp over ±v_s).

    Parameters
    ----------
    velocity : float
        Piston velocity v [m/s].
    blend_velocity : float
        Velocity scale of the blend v_s [m/s].

    Returns
    -------
    float
        F [N].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, Table 3.1 (after Gonzalez 2012).
    """
    v = velocity
    f_adv = ((6.511e4 * v + 1.298e3) * v + 1.047e3) * v + 1.498e3
    f_ret = (-7.6699e4 * v - 3.049e3) * v - 1.542e3
    w = 0.5 * (1.0 + math.tanh(v / blend_velocity))
    return w * f_adv + (1.0 - w) * f_ret


@kernel
def friction_force(velocity: float, friction_model: float, viscous_coefficient: float,
                   blend_velocity: float) -> float:
    """Return the friction force [N] of the selected ``friction_model`` (viscous or polynomial).

    Parameters
    ----------
    velocity : float
        Piston velocity v [m/s].
    friction_model : float
        FRICTION_VISCOUS (3.6) or FRICTION_POLYNOMIAL (Table 3.1).
    viscous_coefficient : float
        f_v [N·s/m].
    blend_velocity : float
        v_s of the polynomial's blend [m/s].

    Returns
    -------
    float
        F_fr [N].
    """
    if friction_model == FRICTION_POLYNOMIAL:
        return polynomial_friction_force(velocity, blend_velocity)
    return viscous_friction_force(velocity, viscous_coefficient)


@kernel
def chamber_pressure_rate(bulk_modulus: float, volume: float, net_inflow: float,
                          volume_rate: float) -> float:
    """Return the pressure rate dp/dt = β / V · (q_in − dV/dt) [Pa/s] of a fluid node (3.3), (3.4).

    Parameters
    ----------
    bulk_modulus : float
        Effective bulk modulus β [Pa].
    volume : float
        Node volume V [m³].
    net_inflow : float
        Net inflow q_in [m³/s].
    volume_rate : float
        dV/dt [m³/s].

    Returns
    -------
    float
        dp/dt [Pa/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.3), (3.4).
    """
    return bulk_modulus / volume * (net_inflow - volume_rate)


@kernel
def hydraulic_force(p_a: float, p_b: float, area_a: float, area_b: float) -> float:
    """Return the hydraulic force on the piston p_A A_A − p_B A_B [N], + extending (3.5).

    Parameters
    ----------
    p_a, p_b : float
        Chamber pressures [Pa, gauge].
    area_a, area_b : float
        Chamber areas A_A, A_B [m²].

    Returns
    -------
    float
        Force [N].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.5).
    """
    return p_a * area_a - p_b * area_b


@kernel
def piston_acceleration(p_a: float, p_b: float, area_a: float, area_b: float,
                        friction: float, load_force: float, stop_force: float,
                        mass: float) -> float:
    """Return dv_c/dt [m/s²] from (3.5): (p_A A_A − p_B A_B − F_fr − F_L + F_stop) / M.

    Parameters
    ----------
    p_a, p_b : float
        Chamber pressures [Pa, gauge].
    area_a, area_b : float
        Chamber areas A_A, A_B [m²].
    friction : float
        Friction force F_fr [N].
    load_force : float
        Load force F_L [N], opposing extension.
    stop_force : float
        End-stop force F_stop [N].
    mass : float
        Moving mass M [kg].

    Returns
    -------
    float
        dv_c/dt [m/s²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.5).
    """
    return (hydraulic_force(p_a, p_b, area_a, area_b) - friction - load_force
            + stop_force) / mass  # Eq. (3.5)


@kernel
def friction_slope(velocity: float, friction_model: float, viscous_coefficient: float,
                   blend_velocity: float) -> float:
    """Return dF_fr/dv [N·s/m] of :func:`friction_force`.

    Viscous: f_v.  Polynomial (Table 3.1, blended): d/dv [w F⁺ + (1 − w) F⁻] =
    w' (F⁺ − F⁻) + w F⁺' + (1 − w) F⁻', with w' = (1 − tanh²(v/v_s)) / (2 v_s),
    F⁺' = 3·6.511e4 v² + 2·1.298e3 v + 1.047e3 and F⁻' = −2·7.6699e4 v − 3.049e3.

    Parameters
    ----------
    velocity : float
        Piston velocity v [m/s].
    friction_model : float
        FRICTION_VISCOUS or FRICTION_POLYNOMIAL.
    viscous_coefficient : float
        f_v [N·s/m].
    blend_velocity : float
        v_s [m/s].

    Returns
    -------
    float
        dF_fr/dv [N·s/m].
    """
    if friction_model != FRICTION_POLYNOMIAL:
        return viscous_coefficient
    v = velocity
    f_adv = ((6.511e4 * v + 1.298e3) * v + 1.047e3) * v + 1.498e3
    f_ret = (-7.6699e4 * v - 3.049e3) * v - 1.542e3
    d_adv = (3.0 * 6.511e4 * v + 2.0 * 1.298e3) * v + 1.047e3
    d_ret = -2.0 * 7.6699e4 * v - 3.049e3
    th = math.tanh(v / blend_velocity)
    w = 0.5 * (1.0 + th)
    dw = 0.5 * (1.0 - th * th) / blend_velocity
    return dw * (f_adv - f_ret) + w * d_adv + (1.0 - w) * d_ret


def chamber_pressures_at_rest(supply_pressure: float, return_pressure: float,
                              load_force: float, area_a: float,
                              area_b: float) -> tuple[float, float]:
    """Chamber pressures (p_A, p_B) [Pa gauge] of a cylinder held at rest by its valve (D.1).

    At rest each chamber sits between the supply and the return through its two metering
    edges; when the edges of each pair leak or open in the same proportion (a symmetric
    spool, or a spool matched to the area ratio, docs/model.md §3.2) the two chamber
    balances give p_A + p_B = p_S + p_T, and the piston's force balance
    p_A A_A − p_B A_B = F_L (3.5) then fixes both:

        p_A = (F_L + (p_S + p_T) A_B) / (A_A + A_B),   p_B = p_S + p_T − p_A      (D.1)

    For a double-rod cylinder (A_A = A_B = A) this is p_{A,B} = (p_S + p_T)/2 ± F_L/(2A).

    Parameters
    ----------
    supply_pressure, return_pressure : float
        p_S and p_T, gauge [Pa].
    load_force : float
        External load F_L opposing extension [N].
    area_a, area_b : float
        Chamber areas A_A, A_B [m²].

    Returns
    -------
    tuple of float
        (p_A, p_B) [Pa, gauge].

    References
    ----------
    Derived by hydsize from the edge law (3.8)–(3.9) and the force balance (3.5); for the
    symmetric cylinder it is the null pressure p_S/2 of a matched, symmetric four-way valve
    (Merritt, *Hydraulic Control Systems*, Wiley, 1967, ch. 5).

    Examples
    --------
    >>> chamber_pressures_at_rest(70e5, 0.0, 0.0, 1e-3, 1e-3)
    (3500000.0, 3500000.0)
    """
    p_a = (load_force + (supply_pressure + return_pressure) * area_b) / (area_a + area_b)
    return p_a, supply_pressure + return_pressure - p_a
