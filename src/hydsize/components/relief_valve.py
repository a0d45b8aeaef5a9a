"""Direct-operated poppet relief valve with chamber and poppet dynamics (docs/model.md §3.5).

    dp_rv/dt = β/V_rv (q_rv,in − q_rv,out)                                     (3.25)
    M ẍ = p_rv A_p(x) − F_jet − k (x + x_0) − B ẋ + F_seat,  x ≥ 0 (seat x = 0)  (3.26)
    A_p = π d²/4                          (area_law "seat", the hydsize default)
    A_p = π/4 (d − 2 x sin(α/2) cos(α/2))²  (area_law "thesis")                 (3.27)
    q_rv,in  = c_d A_ori √(2/ρ) s(p_S − p_rv)                                   (3.28)
    A_t = π x sin(α/2) (d − x sin(α/2) cos(α/2))                                (3.29)
    q_rv,out = c_d A_t √(2/ρ) s(p_rv − p_T)                                     (3.30)
    F_jet = κ 2 c_d c_v A_t (p_rv − p_T) cos θ,  c_v = 1, θ = α/2   (flow_force "on")
    − p_T A_p(x) on the right of (3.26)            (spring_chamber "tank", the default)

with α the cone vertex angle.  Cracking p_crack = k x_0 / (π d²/4): x_0 follows from the wanted
cracking pressure.  The seat is a stiff contact (hydsize: :func:`contact_force`).

**Area law.**  (3.27) lets the pressurised area shrink to the diameter left inside the gap as
the poppet lifts.  The pressure on the cone face beyond the seat line is not zero, however:
it falls along the gap, so a lumped model that keeps the whole seat area pressurised is at
least as defensible (docs/simulation.md §13).  With the DBD-NG6 data (d 4 mm, 60°, 22 N/mm, cracking
70 bar) passing the thesis pump's surplus, (3.27) puts the valve at ≈ 91.6 bar (1.81 bar per
L/min above cracking), the seat area at ≈ 77.5 bar (0.61 bar per L/min), where an independent
Hopsan model of the same circuit sits (78.0 bar) and near the ≈ 74 bar the thesis reports.
"seat" is the default.

**Flow (jet) force.**  The momentum of the jet leaving the seat gap pushes the poppet closed:
F = ρ Q v cos θ = 2 c_d c_v A_t Δp cos θ (steady flow force from the momentum equation:
Vacca & Franzoni, *Hydraulic Fluid Power*, Wiley 2021, §3.8.1; Merritt, *Hydraulic Control
Systems*, Wiley 1967, ch. 5).  hydsize takes c_v = 1 and the jet angle θ equal to the cone
half-angle α/2 (assumption; Rundo & Altare, Energy Procedia 126:1107, 2017,
doi:10.1016/j.egypro.2017.08.261, compare this estimate with CFD for conical poppets).

hydsize takes c_v = 1 and the jet angle θ equal to the cone half-angle α/2; κ
(``flow_force_coefficient``, 1 by default) scales that estimate and is what a data-sheet fit
adjusts.

**Spring chamber** (issue 19).  A direct-acting poppet valve's spring chamber is drained to its
outlet, so the outlet (here the bootstrap reservoir's) pressure acts on the back of the
poppet and adds to the setting: Bosch Rexroth's DBD documents say so ("the system pressure
increases by the counter pressure in the discharge line (port T)", RD 25710 edition 2016-07
p.9, safety instructions of the type-tested DBD), so ``spring_chamber = "tank"`` is the
default; ``"vented"`` is the thesis's (3.26), the back at ambient (a closed bootstrap circuit
has no ambient vent).

**Static characteristic and data-sheet calibration.**  :func:`static_state` is the closed-form
force balance at an opening x (p_rv from the balance, Q from (3.30)); :func:`static_pressure`
inverts it for a flow and adds the inlet orifice drop (3.28), giving the valve's p–Q curve as
a data sheet plots it (inlet pressure against flow, tank at ``back_pressure``).
:func:`calibrate` fits the effective spring rate — and, with the flow force on and two points
above cracking, the flow-force coefficient κ — (and the cracking pressure when a zero-flow
point is given) to data-sheet points.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from hydsize.components._kernel import kernel
from hydsize.components._param import check_choice, check_range, param
from hydsize.errors import ParameterError

if TYPE_CHECKING:  # NumPy only where calibrate() needs it: `hydsize size` does not load it
    import numpy as np

#: ``area_law`` options, in the order of their stored float index.
AREA_LAWS = ("seat", "thesis")
AREA_SEAT = float(AREA_LAWS.index("seat"))
AREA_THESIS = float(AREA_LAWS.index("thesis"))
#: ``flow_force`` options.
FLOW_FORCE_OPTIONS = ("off", "on")
FLOW_FORCE_OFF = float(FLOW_FORCE_OPTIONS.index("off"))
FLOW_FORCE_ON = float(FLOW_FORCE_OPTIONS.index("on"))
#: ``spring_chamber`` options: what pressure acts on the back of the poppet.
SPRING_CHAMBER_OPTIONS = ("vented", "tank")
SPRING_CHAMBER_VENTED = float(SPRING_CHAMBER_OPTIONS.index("vented"))
SPRING_CHAMBER_TANK = float(SPRING_CHAMBER_OPTIONS.index("tank"))


@dataclass(frozen=True)
class ReliefValveParameters:
    """Poppet relief valve (docs/model.md §3.5)."""

    cracking_pressure: float = param(unit="Pa", display="bar",
                                     doc="cracking pressure p_crack, gauge; sets x_0")
    inlet_orifice_area: float = param(unit="m**2", display="mm**2", doc="inlet orifice A_ori (3.28)")
    poppet_mass: float = param(unit="kg", display="g", doc="poppet mass (3.26)")
    chamber_volume: float = param(unit="m**3", display="cm**3", doc="chamber volume V_rv (3.25)")
    seat_diameter: float = param(unit="m", display="mm", doc="seat diameter d (3.27), (3.29)")
    cone_angle: float = param(unit="rad", display="degree", doc="cone vertex angle α (3.27)")
    spring_stiffness: float = param(unit="N/m", display="N/mm", doc="spring rate k (3.26)")
    damping_ratio: float = param(
        0.7, unit="1", display="1",
        doc="poppet damping as a ratio of critical, B = 2ζ√(k M) (3.26)",
        source="hydsize choice: the thesis gives no poppet damping (docs/model.md §3.9); 0.7 "
               "keeps the 75 Hz poppet from chattering without slowing the relief",
        plausible=(0.35, 1.4, "half to twice the assumed 0.7 (a test shows the verdict metrics "
                              "within 1 % over it)"))
    area_law: float = param(
        "seat", unit="1", display="1", choices=AREA_LAWS,
        doc='pressurised poppet area: "seat" = π d²/4 at every lift; "thesis" = (3.27), '
            "shrinking with the lift",
        source="hydsize choice: the seat area puts the thesis valve at 77.5 bar, where an "
               "independent Hopsan model of the circuit sits (78.0 bar; thesis ≈ 74 bar); (3.27) "
               "puts it at 91.6 bar (docs/simulation.md §13)")
    flow_force: float = param(
        "off", unit="1", display="1", choices=FLOW_FORCE_OPTIONS,
        doc='steady flow (jet) force on the poppet, κ 2 c_d A_t Δp cos(α/2), closing: "off" or '
            '"on"',
        source="hydsize choice: off, as the thesis (3.26); the jet force of Vacca & Franzoni "
               "2021 §3.8.1 is an option")
    flow_force_coefficient: float = param(
        1.0, unit="1", display="1",
        doc="κ: the effective flow force over its momentum estimate 2 c_d c_v A_t Δp cos(α/2) "
            "(with flow_force \"on\"; datasheet_points may fit it)",
        source="hydsize assumption: 1, the estimate with c_v = 1 and the jet angle the cone "
               "half-angle (Rundo & Altare, Energy Procedia 126 (2017) 1107, compare such "
               "estimates with CFD for conical poppets)",
        plausible=(0.5, 1.5, "the momentum estimate's jet angle and velocity coefficient "
                             "uncertain by about half (Rundo & Altare 2017)"))
    spring_chamber: float = param(
        "tank", unit="1", display="1", choices=SPRING_CHAMBER_OPTIONS,
        doc='pressure on the back of the poppet: "tank" = the spring chamber drained to the '
            "outlet, so the tank (reservoir) pressure p_T pushes the poppet closed over A_p "
            'and adds to the setting; "vented" = ambient (gauge 0), as (3.26)',
        source="Bosch Rexroth DBD, RD 25710 (2016-07) p.9: \"the system pressure increases by "
               "the counter pressure in the discharge line (port T)\" — the DBD's spring chamber "
               "drains to T (issue 19); the thesis's (3.26) vents it")

    def __post_init__(self) -> None:
        """Check every parameter's range and choice."""
        check_range(self, "cracking_pressure", low=0.0, high=1e9)
        check_range(self, "inlet_orifice_area", low=0.0, high=1.0)
        check_range(self, "poppet_mass", low=0.0, high=100.0)
        check_range(self, "chamber_volume", low=0.0, high=1.0)
        check_range(self, "seat_diameter", low=0.0, high=1.0)
        check_range(self, "cone_angle", low=0.0, high=math.pi, high_inclusive=False)
        check_range(self, "spring_stiffness", low=0.0, high=1e9)
        check_range(self, "damping_ratio", low=0.0, low_inclusive=True, high=100.0)
        check_choice(self, "area_law")
        check_choice(self, "flow_force")
        check_choice(self, "spring_chamber")
        check_range(self, "flow_force_coefficient", low=0.0, low_inclusive=True, high=10.0)

    @property
    def seat_area(self) -> float:
        """π d² / 4 [m²]."""
        return math.pi * self.seat_diameter**2 / 4.0

    @property
    def spring_precompression(self) -> float:
        """x_0 = p_crack (π d²/4) / k [m], from p_crack = k x_0 / (π d²/4) (docs/model.md §3.5)."""
        return self.cracking_pressure * self.seat_area / self.spring_stiffness

    @property
    def damping_coefficient(self) -> float:
        """B = 2 ζ √(k M) [N·s/m]."""
        return 2.0 * self.damping_ratio * math.sqrt(self.spring_stiffness * self.poppet_mass)


@kernel
def _clamped_opening(opening: float, seat_diameter: float, cone_angle: float) -> float:
    """max(0, min(x, x*)) with x* = d / sin α, the geometric end of (3.27) and (3.29)."""
    if opening <= 0.0:
        return 0.0
    x_star = seat_diameter / math.sin(cone_angle)
    return opening if opening < x_star else x_star


@kernel
def poppet_area(opening: float, seat_diameter: float, cone_angle: float,
                area_law: float) -> float:
    """Return the pressurised poppet area A_p [m²] at ``opening`` x [m].

    The seat area π d²/4 (``area_law`` 0, "seat") or (3.27) (``area_law`` 1, "thesis").

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    area_law : float
        0: "seat"; 1: "thesis" (3.27).

    Returns
    -------
    float
        A_p [m²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.27).
    """
    if area_law == AREA_SEAT:
        return 0.25 * math.pi * seat_diameter * seat_diameter
    x = _clamped_opening(opening, seat_diameter, cone_angle)
    half = 0.5 * cone_angle
    dd = seat_diameter - 2.0 * x * math.sin(half) * math.cos(half)
    return 0.25 * math.pi * dd * dd  # Eq. (3.27)


@kernel
def throttle_area(opening: float, seat_diameter: float, cone_angle: float) -> float:
    """Return the flow area A_t [m²] of the conical seat at ``opening`` x [m] (3.29); 0 when seated.

    (3.29) is a quadratic in x whose maximum π d²/(4 cos(α/2)) lies at x* = d/sin α, where
    the gap's inner edge reaches the axis; beyond x* the formula would shrink again, which
    is not physical, so the opening is clamped at x* (hydsize; smooth, since dA_t/dx = 0
    there).

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].

    Returns
    -------
    float
        A_t [m²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.29).
    """
    x = _clamped_opening(opening, seat_diameter, cone_angle)
    half = 0.5 * cone_angle
    return math.pi * x * math.sin(half) * (seat_diameter - x * math.sin(half) * math.cos(half))


@kernel
def jet_force_factor(opening: float, seat_diameter: float, cone_angle: float,
                     discharge_coefficient: float) -> float:
    """Return F_jet / Δp = 2 c_d c_v A_t cos(α/2) [m²] with c_v = 1 (Vacca & Franzoni 2021 §3.8.1).

    The steady flow force [N], closing the poppet, is this times the seat drop p_rv − p_T.

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    discharge_coefficient : float
        Discharge coefficient c_d of the jet [-] (κ c_d: :func:`jet_discharge_coefficient`).

    Returns
    -------
    float
        F_jet / Δp [m²].

    References
    ----------
    Vacca, A.; Franzoni, G., *Hydraulic Fluid Power*, Wiley, 2021, §3.8.1.
    """
    return (2.0 * discharge_coefficient * throttle_area(opening, seat_diameter, cone_angle)
            * math.cos(0.5 * cone_angle))


@kernel
def poppet_acceleration(p_rv: float, p_t: float, back_pressure: float, opening: float,
                        velocity: float, seat_diameter: float, cone_angle: float,
                        area_law: float, jet_factor: float, stiffness: float,
                        precompression: float, damping: float, seat_force: float,
                        mass: float) -> float:
    """Return ẍ_rv [m/s²] from (3.26), ``seat_force`` the seat contact force [N] (≥ 0 opens).

    ``back_pressure`` [Pa gauge] acts on the back of the poppet over A_p: p_T when the spring
    chamber drains to the outlet (``spring_chamber`` "tank"), 0 when vented, as (3.26).
    ``jet_factor`` [m²] is :func:`jet_force_factor` (0 without the flow force); the flow
    force is ``jet_factor``·(p_rv − p_T), closing.

    Parameters
    ----------
    p_rv : float
        Valve chamber pressure [Pa, gauge].
    p_t : float
        Outlet (reservoir) pressure p_T [Pa, gauge].
    back_pressure : float
        Pressure on the back of the poppet [Pa, gauge].
    opening : float
        Poppet opening x [m].
    velocity : float
        Poppet velocity ẋ [m/s].
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    area_law : float
        0: "seat"; 1: "thesis" (3.27).
    jet_factor : float
        :func:`jet_force_factor` [m²].
    stiffness : float
        Spring rate k [N/m].
    precompression : float
        Spring precompression x_0 [m].
    damping : float
        Damping coefficient B [N·s/m].
    seat_force : float
        Seat contact force F_seat [N].
    mass : float
        Poppet mass M [kg].

    Returns
    -------
    float
        ẍ [m/s²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.26).
    Bosch Rexroth, DBD pressure relief valve, RD 25710 (2016-07), p. 9 ("the system
    pressure increases by the counter pressure in the discharge line (port T)").
    """
    f = ((p_rv - back_pressure) * poppet_area(opening, seat_diameter, cone_angle, area_law)
         - jet_factor * (p_rv - p_t)
         - stiffness * (opening + precompression) - damping * velocity + seat_force)
    return f / mass  # Eq. (3.26)


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def _clamped_opening_slope(opening: float, seat_diameter: float, cone_angle: float) -> float:
    """Return d/dx of :func:`_clamped_opening`.

    1 on [0, x*), 0 where it is held (the forward difference's side at both ends).
    """
    if opening < 0.0 or opening >= seat_diameter / math.sin(cone_angle):
        return 0.0
    return 1.0


@kernel
def poppet_area_slope(opening: float, seat_diameter: float, cone_angle: float,
                      area_law: float) -> float:
    """Return dA_p/dx [m] of :func:`poppet_area`.

    0 for the seat area; from (3.27), −π (d − 2 x sin(α/2) cos(α/2)) sin(α/2) cos(α/2) while
    the opening is not clamped.

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    area_law : float
        0: "seat"; 1: "thesis" (3.27).

    Returns
    -------
    float
        dA_p/dx [m].
    """
    if area_law == AREA_SEAT:
        return 0.0
    c = _clamped_opening_slope(opening, seat_diameter, cone_angle)
    if c == 0.0:
        return 0.0
    x = _clamped_opening(opening, seat_diameter, cone_angle)
    half = 0.5 * cone_angle
    sc = math.sin(half) * math.cos(half)
    return -math.pi * (seat_diameter - 2.0 * x * sc) * sc


@kernel
def throttle_area_slope(opening: float, seat_diameter: float, cone_angle: float) -> float:
    """Return dA_t/dx [m] of :func:`throttle_area` (3.29).

    π sin(α/2) (d − 2 x sin(α/2) cos(α/2)) on [0, x*), 0 seated or beyond x* (where it is 0
    anyway: the maximum of (3.29)).

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].

    Returns
    -------
    float
        dA_t/dx [m].
    """
    c = _clamped_opening_slope(opening, seat_diameter, cone_angle)
    if c == 0.0:
        return 0.0
    x = _clamped_opening(opening, seat_diameter, cone_angle)
    half = 0.5 * cone_angle
    return math.pi * math.sin(half) * (seat_diameter - 2.0 * x * math.sin(half) * math.cos(half))


@kernel
def jet_force_factor_slope(opening: float, seat_diameter: float, cone_angle: float,
                           discharge_coefficient: float) -> float:
    """Return d/dx [m] of :func:`jet_force_factor`: 2 c_d A_t'(x) cos(α/2).

    Parameters
    ----------
    opening : float
        Poppet opening x [m] (0: seated).
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    discharge_coefficient : float
        Discharge coefficient of the jet [-].

    Returns
    -------
    float
        d(F_jet/Δp)/dx [m].
    """
    return (2.0 * discharge_coefficient * throttle_area_slope(opening, seat_diameter, cone_angle)
            * math.cos(0.5 * cone_angle))


@kernel
def poppet_acceleration_partials(p_rv: float, p_t: float, back_pressure: float, opening: float,
                                 seat_diameter: float, cone_angle: float, area_law: float,
                                 jet_factor: float, jet_factor_slope: float, stiffness: float,
                                 damping: float, mass: float
                                 ) -> tuple[float, float, float, float, float]:
    """Return the partial derivatives of :func:`poppet_acceleration` (3.26).

    M ẍ = (p_rv − p_b) A_p(x) − j(x) (p_rv − p_T) − k (x + x_0) − B ẋ + F_seat.

    Returns (∂/∂p_rv, ∂/∂p_T, ∂/∂p_b, ∂/∂x, ∂/∂ẋ) [1/(kg·…)]: (A_p − j)/M, j/M (the jet's
    drop; the back pressure p_b is a separate argument), −A_p/M,
    ((p_rv − p_b) A_p'(x) − j'(x) (p_rv − p_T) − k)/M and −B/M, without the seat force, whose
    partials come from :func:`hydsize.components.orifice.contact_force_partials` (÷ M).
    ``jet_factor`` j and ``jet_factor_slope`` j' from :func:`jet_force_factor` and
    :func:`jet_force_factor_slope`.

    Parameters
    ----------
    p_rv : float
        Valve chamber pressure [Pa, gauge].
    p_t : float
        Outlet (reservoir) pressure p_T [Pa, gauge].
    back_pressure : float
        Pressure on the back of the poppet p_b [Pa, gauge].
    opening : float
        Poppet opening x [m].
    seat_diameter : float
        Seat diameter d [m].
    cone_angle : float
        Cone vertex angle α [rad].
    area_law : float
        0: "seat"; 1: "thesis" (3.27).
    jet_factor, jet_factor_slope : float
        j [m²] and j' [m] (:func:`jet_force_factor`, :func:`jet_force_factor_slope`).
    stiffness : float
        Spring rate k [N/m].
    damping : float
        Damping coefficient B [N·s/m].
    mass : float
        Poppet mass M [kg].

    Returns
    -------
    tuple of float
        (∂ẍ/∂p_rv, ∂ẍ/∂p_T, ∂ẍ/∂p_b [m/(s²·Pa)], ∂ẍ/∂x [1/s²], ∂ẍ/∂ẋ [1/s]).
    """
    a_p = poppet_area(opening, seat_diameter, cone_angle, area_law)
    d_a = poppet_area_slope(opening, seat_diameter, cone_angle, area_law)
    inv = 1.0 / mass
    d_x = ((p_rv - back_pressure) * d_a - jet_factor_slope * (p_rv - p_t) - stiffness) * inv
    return (a_p - jet_factor) * inv, jet_factor * inv, -a_p * inv, d_x, -damping * inv


# --- static characteristic (closed form) -------------------------------------------------

def jet_discharge_coefficient(rv: ReliefValveParameters, discharge_coefficient: float) -> float:
    """Return the c_d of the jet force, κ c_d, or 0 with the flow force off [-].

    Parameters
    ----------
    rv : ReliefValveParameters
        The valve.
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].

    Returns
    -------
    float
        κ c_d [-], or 0.
    """
    return rv.flow_force_coefficient * discharge_coefficient if rv.flow_force == FLOW_FORCE_ON else 0.0


def _spring_chamber_pressure(rv: ReliefValveParameters, outlet_pressure: float) -> float:
    """Return the pressure on the back of the poppet: p_T when the spring chamber drains to it."""
    return outlet_pressure if rv.spring_chamber == SPRING_CHAMBER_TANK else 0.0


def _jet(rv: ReliefValveParameters, x: float, discharge_coefficient: float) -> float:
    cd = jet_discharge_coefficient(rv, discharge_coefficient)
    if cd == 0.0:
        return 0.0
    return float(jet_force_factor(x, rv.seat_diameter, rv.cone_angle, cd))


def static_state(rv: ReliefValveParameters, opening: float, discharge_coefficient: float,
                 density: float, back_pressure: float = 0.0) -> tuple[float, float]:
    """Return (p_rv [Pa gauge], Q [m³/s]) of the poppet held open at ``opening`` x > 0 [m].

    Closed-form force balance of (3.26) at rest, p_rv A_p(x) − F_jet − c p_T A_p(x) =
    k (x + x_0), with F_jet = j(x)(p_rv − p_T) and c = 1 when the spring chamber drains to the
    outlet (``spring_chamber`` "tank"), else 0:
    p_rv = (k (x + x_0) − j p_T + c p_T A_p) / (A_p(x) − j); the flow is (3.30),
    Q = c_d A_t(x) √(2 (p_rv − p_T)/ρ).  ``back_pressure`` p_T [Pa gauge].

    Parameters
    ----------
    rv : ReliefValveParameters
        The valve.
    opening : float
        Poppet opening x > 0 [m].
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].
    density : float
        Fluid density ρ [kg/m³].
    back_pressure : float
        Outlet pressure p_T [Pa, gauge].

    Returns
    -------
    tuple of float
        (p_rv [Pa, gauge], Q [m³/s]).

    Raises
    ------
    ParameterError
        When the flow force exceeds the pressure force at that opening.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.26), (3.30).
    """
    ap = float(poppet_area(opening, rv.seat_diameter, rv.cone_angle, rv.area_law))
    j = _jet(rv, opening, discharge_coefficient)
    if ap - j <= 0.0:
        raise ParameterError(
            f"relief valve: at an opening of {opening * 1e3:.3g} mm the flow force exceeds the "
            "pressure force; the poppet cannot be held open there")
    p_rv = (rv.spring_stiffness * (opening + rv.spring_precompression)
            - j * back_pressure + _spring_chamber_pressure(rv, back_pressure) * ap) / (ap - j)
    at = float(throttle_area(opening, rv.seat_diameter, rv.cone_angle))
    q = discharge_coefficient * at * math.sqrt(2.0 * max(p_rv - back_pressure, 0.0) / density)
    return p_rv, q


def static_opening(rv: ReliefValveParameters, flow: float, discharge_coefficient: float,
                   density: float, back_pressure: float = 0.0) -> float:
    """Return the poppet opening x [m] at which the valve passes ``flow`` Q > 0 [m³/s] at rest.

    Parameters
    ----------
    rv : ReliefValveParameters
        The valve.
    flow : float
        Flow Q > 0 [m³/s].
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].
    density : float
        Fluid density ρ [kg/m³].
    back_pressure : float
        Outlet pressure p_T [Pa, gauge].

    Returns
    -------
    float
        x [m].

    Raises
    ------
    ParameterError
        When no static opening passes ``flow``.
    """
    from hydsize.roots import brentq  # scipy's brentq step for step, without scipy's import

    def resid(x: float) -> float:
        return static_state(rv, x, discharge_coefficient, density, back_pressure)[1] - flow

    # Q(x) grows with x: without bound under "seat" (p rises with the spring, A_t holds its
    # maximum beyond x* = d/sin α); under "thesis" A_p → 0 and p → ∞ as x → x*.
    x_star = rv.seat_diameter / math.sin(rv.cone_angle)
    limit = x_star * (1.0 - 1e-9) if rv.area_law == AREA_THESIS else 1.0
    hi = 1e-6 * rv.seat_diameter
    while True:
        try:
            if resid(hi) >= 0.0:
                break
        except ParameterError:  # flow force beyond the pressure force: no static opening
            raise ParameterError(
                f"relief valve: no static opening passes {flow * 6e4:.4g} L/min (the flow "
                "force exceeds the pressure force first)") from None
        if hi >= limit:
            raise ParameterError(
                f"relief valve: no opening up to {limit * 1e3:.4g} mm passes "
                f"{flow * 6e4:.4g} L/min")
        hi = min(2.0 * hi, limit)
    return float(brentq(resid, 0.0, hi, xtol=1e-15, rtol=1e-13))


def static_pressure(rv: ReliefValveParameters, flow: float, discharge_coefficient: float,
                    density: float, back_pressure: float = 0.0) -> float:
    """Return the inlet pressure [Pa gauge] of the valve passing ``flow`` [m³/s] at rest: the p–Q curve.

    p_inlet = p_rv + ρ/2 (Q / (c_d A_ori))² (3.28) with p_rv from :func:`static_state`; the
    cracking pressure at Q = 0 (plus ``back_pressure`` when the spring chamber drains to the
    outlet).

    Parameters
    ----------
    rv : ReliefValveParameters
        The valve.
    flow : float
        Flow Q [m³/s].
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].
    density : float
        Fluid density ρ [kg/m³].
    back_pressure : float
        Outlet pressure p_T [Pa, gauge].

    Returns
    -------
    float
        p_inlet [Pa, gauge].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.26), (3.28), (3.30).
    """
    if flow <= 0.0:
        return rv.cracking_pressure + _spring_chamber_pressure(rv, back_pressure)
    x = static_opening(rv, flow, discharge_coefficient, density, back_pressure)
    p_rv, _ = static_state(rv, x, discharge_coefficient, density, back_pressure)
    return p_rv + 0.5 * density * (flow / (discharge_coefficient * rv.inlet_orifice_area))**2


@dataclass(frozen=True)
class ReliefCalibration:
    """Effective relief-valve parameters fitted to data-sheet points (:func:`calibrate`)."""

    points: tuple[tuple[float, float], ...]  #: (Q [m³/s], p [Pa gauge]) as given
    cracking_pressure: float  #: fitted (or kept) cracking pressure [Pa gauge]
    spring_stiffness: float  #: fitted effective spring rate [N/m]
    catalogue_spring_stiffness: float  #: the spring rate before the fit [N/m]
    model_pressures: tuple[float, ...]  #: the fitted curve at each point's flow [Pa gauge]
    #: the flow-force coefficient κ after the fit (fitted or kept) [-]
    flow_force_coefficient: float = 1.0
    #: what the fit adjusted: "spring_stiffness", and "flow_force_coefficient" when fitted
    fitted: tuple[str, ...] = ("spring_stiffness",)

    @property
    def relative_errors(self) -> tuple[float, ...]:
        """(p_model − p_given) / p_given at each point [-]."""
        return tuple((m - p) / p for m, (_, p) in zip(self.model_pressures, self.points, strict=True))


#: Bounds of the fit: spring rate [N/m] and flow-force coefficient κ [-].
FIT_SPRING_RANGE = (1.0, 1e9)
FIT_FLOW_FORCE_RANGE = (0.0, 5.0)


def calibrate(rv: ReliefValveParameters, points: tuple[tuple[float, float], ...],
              discharge_coefficient: float, density: float,
              key: str = "simulation.relief_valve.datasheet_points"
              ) -> tuple[ReliefValveParameters, ReliefCalibration]:
    """Fit the valve to data-sheet points (Q [m³/s], p [Pa gauge]) of its p–Q curve.

    A point at Q = 0 sets the cracking pressure; otherwise the design's is kept.  The
    effective spring rate k (which then also stands for what the lumped model leaves out:
    flow-force errors, seat geometry) is fitted by least squares on the relative pressure
    error of the points above cracking (one point: exactly).  With the flow force on and at
    least two points above cracking, the flow-force coefficient κ (0 … 5) is fitted with k.
    The data sheet's curve is read with the tank at 0 bar gauge.

    Parameters
    ----------
    rv : ReliefValveParameters
        The valve to fit (its geometry, area law and flow-force option are kept).
    points : tuple of (float, float)
        Data-sheet points (Q [m³/s], p [Pa, gauge]) of the p–Q curve.
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].
    density : float
        Fluid density ρ [kg/m³].
    key : str
        The input key the error messages name.

    Returns
    -------
    tuple of (ReliefValveParameters, ReliefCalibration)
        The fitted valve and the fit's record (points, fitted values, model pressures
        [Pa, gauge]).

    Raises
    ------
    ParameterError
        Naming ``key`` for no point above cracking, a negative flow, a point at or below the
        cracking pressure, or a fit that fails (the message says what was tried and what
        else may fit).
    """
    import numpy as np
    from scipy import optimize

    pts = tuple((float(q), float(p)) for q, p in points)
    if any(q < 0.0 for q, _ in pts):
        raise ParameterError(f"{key}: a flow is negative; expected flows ≥ 0 L/min")
    zero = [p for q, p in pts if q == 0.0]
    if len(zero) > 1:
        raise ParameterError(f"{key}: more than one point at zero flow")
    crack = zero[0] if zero else rv.cracking_pressure
    above = [(q, p) for q, p in pts if q > 0.0]
    if not above:
        raise ParameterError(
            f"{key}: no point above cracking; expected at least one (flow, pressure) pair "
            'with a flow > 0, e.g. ["15 L/min", "78 bar"]')
    for q, p in above:
        if p <= crack:
            raise ParameterError(
                f"{key}: the point ({q * 6e4:.4g} L/min, {p / 1e5:.4g} bar) is at or below the "
                f"cracking pressure {crack / 1e5:.4g} bar; a relief valve passing flow sits "
                "above its cracking pressure")
    fit_kappa = rv.flow_force == FLOW_FORCE_ON and len(above) >= 2
    (k_lo, k_hi), (c_lo, c_hi) = FIT_SPRING_RANGE, FIT_FLOW_FORCE_RANGE

    def valve(z: np.ndarray) -> ReliefValveParameters:
        kappa = float(z[1]) if fit_kappa else rv.flow_force_coefficient
        return dataclasses.replace(rv, cracking_pressure=crack,
                                   spring_stiffness=float(math.exp(float(z[0]))),
                                   flow_force_coefficient=kappa)

    def model(v: ReliefValveParameters, q: float) -> float:
        try:
            return static_pressure(v, q, discharge_coefficient, density)
        except ParameterError:  # the flow force beats the pressure: no static opening
            return math.inf

    def resid(z: np.ndarray) -> np.ndarray:
        v = valve(z)
        return np.array([min((model(v, q) - p) / p, 1e6) for q, p in above])

    x0 = [math.log(rv.spring_stiffness)] + ([rv.flow_force_coefficient] if fit_kappa else [])
    lo = [math.log(k_lo)] + ([c_lo] if fit_kappa else [])
    hi = [math.log(k_hi)] + ([c_hi] if fit_kappa else [])
    sol = optimize.least_squares(resid, x0, bounds=(lo, hi), xtol=1e-14, ftol=1e-14,
                                 gtol=1e-14)
    best = valve(sol.x)
    worst = max(above, key=lambda qp: abs(model(best, qp[0]) - qp[1]) / qp[1])
    got = model(best, worst[0])
    at_bound = not (lo[0] + 1e-6 < sol.x[0] < hi[0] - 1e-6)
    err = abs(got - worst[1]) / worst[1] if math.isfinite(got) else math.inf
    # a fit pinned at a bound of the spring rate that misses a point, or that misses one by
    # a quarter, reproduces nothing
    if (at_bound and err > 1e-3) or err > 0.25:
        law = AREA_LAWS[int(rv.area_law)]
        tried = (f"the spring rate {k_lo:g} … {k_hi:g} N/m"
                 + (f" and the flow-force coefficient κ {c_lo:g} … {c_hi:g}" if fit_kappa
                    else "")
                 + f", with area law {law!r} and the flow force "
                 + ("on" + ("" if fit_kappa else f" at κ = {rv.flow_force_coefficient:g}")
                    if rv.flow_force == FLOW_FORCE_ON else "off"))
        other = []
        if rv.area_law == AREA_THESIS:
            other.append('area_law = "seat" (the shrinking-area law (3.27) rises steeply)')
        if rv.flow_force == FLOW_FORCE_ON:
            other.append('flow_force = "off"')
            if not fit_kappa:
                other.append("a second point above cracking, so that κ is fitted too")
        shown = "inf" if not math.isfinite(got) else f"{got / 1e5:.4g} bar"
        raise ParameterError(
            f"{key}: the fit cannot reproduce the point ({worst[0] * 6e4:.4g} L/min, "
            f"{worst[1] / 1e5:.4g} bar) (closest: {shown}); tried {tried}"
            + (f"; try {' or '.join(other)}" if other else "; the valve's data may not "
               "belong to this model (check the seat diameter, cone angle and inlet orifice)"))
    model_p = tuple(model(best, q) if q > 0.0 else best.cracking_pressure for q, _ in pts)
    fitted = ("spring_stiffness",) + (("flow_force_coefficient",) if fit_kappa else ())
    return best, ReliefCalibration(pts, crack, best.spring_stiffness, rv.spring_stiffness,
                                   model_p, best.flow_force_coefficient, fitted)
