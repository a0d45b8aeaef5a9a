"""Bootstrap reservoir: two pistons on one rod, with end stops (docs/model.md §3.6, (3.31)–(3.38)).

One displacement x_R (0…x_R,max) grows the low-pressure (reservoir) chamber and shrinks the
high-pressure one (docs/model.md §2 item 4):

    V_T  = V_pT + V_T0 + A_T x_R,    V_HP = V_HP0 + A_S (x_R,max − x_R)
    M_T ẍ_R = p_T A_T − p_S A_S − F_seal − B_R (ẋ_R − q_T,net/A_T) + F_stops
    static: p_T = p_S A_S / A_T                                              (3.38)

Forces on the piston besides the pressures: the friction of its two seals, the reservoir
piston's (diameter d_T, holding p_T) and the high-pressure piston's (d_S, holding p_S), each
at its own pressure with a true stick state (:mod:`hydsize.components.seal`, the section
``reservoir_seals``), and a damping of the piston-on-oil mode (k = β A_T² / V_T, a few kHz,
docs/model.md §3.8): B_R = 2 ζ √(k M_T) acting on the piston's velocity *relative to the
flow-imposed one* q_T,net / A_T, so that it damps the oscillation of the piston on the oil
column without a force in quasi-static motion (a Kelvin–Voigt damper on the oil column, not
on the housing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_range, param
from hydsize.components.seal import SealParameters, coulomb_force
from hydsize.errors import ParameterError


@dataclass(frozen=True)
class ReservoirParameters:
    """Bootstrap reservoir (docs/model.md §3.6)."""

    low_pressure_area: float = param(unit="m**2", display="cm**2",
                                     doc="reservoir (low-pressure) piston area A_T")
    high_pressure_area: float = param(unit="m**2", display="cm**2",
                                      doc="high-pressure piston area A_S")
    piston_mass: float = param(
        unit="kg", display="kg",
        doc="moving mass M_T of the piston pair (the two pistons and their rod, not the "
            "housing); a design estimates it from the geometry when the maker gives none "
            "(:func:`estimated_piston_mass`)")
    stroke: float = param(
        0.04, unit="m", display="mm", doc="piston stroke x_R,max",
        source="hydsize choice: 40 mm → 1.9 L capacity on A_T = 4.8e-2 m², V_T ≈ 1 L at half "
               "stroke as docs/model.md §3.8 assumes; no public Parker data (catalog-sources.md §6)",
        plausible=(0.02, 0.08, "half to twice the assumed 40 mm (no Parker data)"))
    dead_volume_low: float = param(
        5.0e-5, unit="m**3", display="L",
        doc="dead volume V_T0 of the reservoir chamber at x_R = 0",
        source="hydsize choice: about 1 mm of A_T for ports and the piston gap",
        plausible=(2.5e-5, 1.0e-4, "half to twice the assumed 1 mm of A_T"))
    dead_volume_high: float = param(
        1.0e-5, unit="m**3", display="L",
        doc="dead volume V_HP0 of the high-pressure chamber at x_R = x_R,max",
        source="hydsize choice: about 5 mm of A_S for the port",
        plausible=(5.0e-6, 2.0e-5, "half to twice the assumed 5 mm of A_S"))
    damping_ratio: float = param(
        0.05, unit="1", display="1",
        doc="damping of the piston on the reservoir oil column, ratio of critical, on the "
            "velocity relative to q_T,net/A_T; B_R = 2 ζ √(k M_T), k = β A_T² / V_T at the "
            "initial fill",
        source="hydsize choice (numerical, docs/model.md §3.8): 0.05 damps the 2 kHz mode in a few "
               "ms so the solver need not follow it; a test shows every verdict metric, peaks "
               "included, within 1 % of the undamped run (ζ = 0)")
    initial_fill: float = param(
        0.5, unit="1", display="1",
        doc="initial piston position as a fraction of the stroke (fluid in the reservoir)",
        source="hydsize choice: half full, the middle of the working range",
        plausible=(0.25, 0.75, "a quarter to three quarters full"))

    def __post_init__(self) -> None:
        """Check every parameter's range and that A_S < A_T."""
        check_range(self, "low_pressure_area", low=0.0, high=10.0)
        check_range(self, "high_pressure_area", low=0.0, high=10.0)
        check_range(self, "piston_mass", low=0.0, high=1e5)
        check_range(self, "stroke", low=0.0, high=10.0)
        check_range(self, "dead_volume_low", low=0.0, high=1.0)
        check_range(self, "dead_volume_high", low=0.0, high=1.0)
        check_range(self, "damping_ratio", low=0.0, low_inclusive=True, high=100.0)
        check_range(self, "initial_fill", low=0.0, high=1.0, high_inclusive=False)
        if self.high_pressure_area >= self.low_pressure_area:
            raise ParameterError(
                f"ReservoirParameters.high_pressure_area = {self.high_pressure_area:g} m**2 must "
                f"be smaller than low_pressure_area = {self.low_pressure_area:g} m**2 "
                "(a bootstrap reservoir reduces the pressure, (3.38))")

    @property
    def area_ratio(self) -> float:
        """A_S / A_T [-] (3.38)."""
        return self.high_pressure_area / self.low_pressure_area

    @property
    def low_pressure_diameter(self) -> float:
        """Diameter d_T = √(4 A_T/π) of the reservoir piston and its seal [m]."""
        return math.sqrt(4.0 * self.low_pressure_area / math.pi)

    @property
    def high_pressure_diameter(self) -> float:
        """Diameter d_S = √(4 A_S/π) of the high-pressure piston and its seal [m]."""
        return math.sqrt(4.0 * self.high_pressure_area / math.pi)

    @property
    def seal_length(self) -> float:
        """Sealed circumference of the piston pair π (d_T + d_S) [m]."""
        return math.pi * (self.low_pressure_diameter + self.high_pressure_diameter)


#: Densities of the piston-mass estimate [kg/m³]: wrought aluminium alloy and carbon steel,
#: the handbook values (e.g. ASM Handbook vol. 2, 1990: 2.70 g/cm³ for 6061; vol. 1: 7.85
#: g/cm³ for carbon steels).
ALUMINIUM_DENSITY = 2700.0
STEEL_DENSITY = 7850.0
#: Geometry of the piston-mass estimate [m] (hydsize estimate): the reservoir piston a 10 mm
#: aluminium disc, the high-pressure piston a solid steel plunger as long as the stroke plus
#: 20 mm of seal land and shoulder.
PISTON_DISC_THICKNESS = 0.010
PLUNGER_EXTRA_LENGTH = 0.020
#: Plausible range of the estimate, as multiples of it: a hollow plunger or a thinner disc
#: halves it; a steel reservoir piston (2.9 × the density) or a longer rod triples it.
PISTON_MASS_RANGE = (0.5, 3.0)


def estimated_piston_mass(low_pressure_area: float, high_pressure_area: float,
                          stroke: float) -> float:
    """Return the moving mass of a bootstrap piston pair estimated from its geometry [kg].

    M_T ≈ ρ_Al A_T t + ρ_steel A_S (x_R,max + l): an aluminium reservoir piston of thickness
    t = :data:`PISTON_DISC_THICKNESS` on a solid steel high-pressure plunger of the stroke
    plus l = :data:`PLUNGER_EXTRA_LENGTH` (hydsize estimate, for a maker that gives only the
    whole unit's mass; plausible ×0.5 … ×3, :data:`PISTON_MASS_RANGE`).

    Parameters
    ----------
    low_pressure_area, high_pressure_area : float
        Piston areas A_T, A_S [m²].
    stroke : float
        Piston stroke x_R,max [m].

    Returns
    -------
    float
        M_T [kg].

    References
    ----------
    ASM Handbook vol. 2, 1990 (2.70 g/cm³ for 6061) and vol. 1 (7.85 g/cm³ for carbon
    steels): the densities :data:`ALUMINIUM_DENSITY`, :data:`STEEL_DENSITY`.

    Examples
    --------
    >>> round(estimated_piston_mass(4.8e-2, 1.9e-3, 0.04), 2)  # Parker 3810041
    2.19
    """
    return (ALUMINIUM_DENSITY * low_pressure_area * PISTON_DISC_THICKNESS
            + STEEL_DENSITY * high_pressure_area * (stroke + PLUNGER_EXTRA_LENGTH))


def seal_coulomb_force(seals: SealParameters, p: ReservoirParameters, p_s: float,
                       p_t: float) -> float:
    """Return the running friction of both piston seals F_C [N] at p_S, p_T [Pa gauge].

    Each seal at its own pressure (:func:`hydsize.components.seal.coulomb_force`).

    Parameters
    ----------
    seals : SealParameters
        The seal type of both pistons.
    p : ReservoirParameters
        The reservoir (its piston diameters).
    p_s : float
        Pressure on the high-pressure piston p_S [Pa, gauge].
    p_t : float
        Pressure on the reservoir piston p_T [Pa, gauge].

    Returns
    -------
    float
        F_C [N] (≥ 0).
    """
    d_t, d_s = p.low_pressure_diameter, p.high_pressure_diameter
    return (coulomb_force(p_t, seals.preload_force(d_t), seals.pressure_coefficient(d_t))
            + coulomb_force(p_s, seals.preload_force(d_s), seals.pressure_coefficient(d_s)))


def damping_coefficient(p: ReservoirParameters, bulk_modulus: float, volume: float) -> float:
    """Return B_R = 2 ζ √(k M_T) [N·s/m] with k = β A_T² / V_T [N/m] (docs/model.md §3.8).

    Parameters
    ----------
    p : ReservoirParameters
        The reservoir (A_T, ζ, M_T).
    bulk_modulus : float
        Effective bulk modulus β [Pa].
    volume : float
        Reservoir oil volume V_T [m³].

    Returns
    -------
    float
        B_R [N·s/m].
    """
    k = bulk_modulus * p.low_pressure_area**2 / volume
    return 2.0 * p.damping_ratio * math.sqrt(k * p.piston_mass)


@kernel
def reservoir_volumes(position: float, area_low: float, area_high: float, stroke: float,
                      dead_low: float, dead_high: float) -> tuple[float, float]:
    """Return (V_T chamber without line, V_HP) [m³] at piston ``position`` x_R [m] (docs/model.md §3.6).

    Parameters
    ----------
    position : float
        Piston position x_R [m] (0: V_T at its dead volume).
    area_low, area_high : float
        Piston areas A_T, A_S [m²].
    stroke : float
        Piston stroke x_R,max [m].
    dead_low, dead_high : float
        Dead volumes of the low- and high-pressure chambers [m³].

    Returns
    -------
    tuple of float
        (V_T, V_HP) [m³].
    """
    return dead_low + area_low * position, dead_high + area_high * (stroke - position)


@kernel
def piston_force(p_t: float, p_s: float, area_low: float, area_high: float) -> float:
    """Return the net pressure force on the piston pair p_T A_T − p_S A_S [N] (docs/model.md §3.6).

    Parameters
    ----------
    p_t, p_s : float
        Reservoir and supply pressures [Pa, gauge].
    area_low, area_high : float
        Piston areas A_T, A_S [m²].

    Returns
    -------
    float
        Force [N], + along x_R (growing V_T).
    """
    return p_t * area_low - p_s * area_high
