"""Fluid and orifice defaults, kept in one place (docs/model.md §3.9), and fluid properties
against temperature from published data (issue 8).

Values the thesis does not give.  Each has its source; every one can be overridden in a
requirements file (``[fluid]``) or a design file (``[simulation.fluid]``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from hydsize.errors import ParameterError

#: Effective bulk modulus [Pa].  Wolfram System Modeler Hydraulic library, record
#: ``Hydraulic.Media.Oil`` / ``Medium`` default ("general hydraulic oil"): beta = 1.4e9 Pa;
#: inside docs/model.md §3.9's "effective β of order 1–1.5 GPa".
BULK_MODULUS = 1.4e9
#: Density [kg/m³].  Same record: rho = 850 kg/m³; docs/model.md §3.9 "ρ ≈ 850 kg/m³".
DENSITY = 850.0
#: Discharge coefficient of a sharp-edged orifice [-]: von Mises' ideal contraction
#: π/(π+2) = 0.611 (Merritt, *Hydraulic Control Systems*, 1967, §3.4); docs/model.md §3.9 0.6–0.7.
DISCHARGE_COEFFICIENT = math.pi / (math.pi + 2.0)
#: Kinematic viscosity ν [m²/s] of the default fluid, Wolfram SystemModeler
#: ``Hydraulic.Media.Oil`` record: nu = 4.6e-5 m²/s (46 mm²/s).
KINEMATIC_VISCOSITY = 4.6e-5


@dataclass(frozen=True)
class Fluid:
    """Hydraulic fluid properties used by sizing checks and the simulator.

    Parameters
    ----------
    bulk_modulus : float
        Effective bulk modulus β [Pa].
    density : float
        Density ρ [kg/m³].
    discharge_coefficient : float
        Orifice discharge coefficient c_d [-].
    kinematic_viscosity : float
        Kinematic viscosity ν [m²/s] (laminar leakages, suction-line loss).

    The viscosity at which a component's laminar leakage was rated belongs to that component
    (``servo_valve.leakage_reference_viscosity``, ``pump.leakage_reference_viscosity``).
    """

    bulk_modulus: float = field(default=BULK_MODULUS, metadata={"unit": "Pa"})
    density: float = field(default=DENSITY, metadata={"unit": "kg/m**3"})
    discharge_coefficient: float = field(default=DISCHARGE_COEFFICIENT, metadata={"unit": "1"})
    kinematic_viscosity: float = field(default=KINEMATIC_VISCOSITY, metadata={"unit": "m**2/s"})

    def __post_init__(self) -> None:
        if not (1e7 <= self.bulk_modulus <= 1e11):
            raise ParameterError(
                f"fluid bulk_modulus {self.bulk_modulus:g} Pa is outside 1e7…1e11 Pa"
            )
        if not (100.0 <= self.density <= 3000.0):
            raise ParameterError(f"fluid density {self.density:g} kg/m³ is outside 100…3000 kg/m³")
        if not (0.05 <= self.discharge_coefficient <= 1.0):
            raise ParameterError(
                f"fluid discharge_coefficient {self.discharge_coefficient:g} is outside 0.05…1"
            )
        v = self.kinematic_viscosity
        if not (1e-7 <= v <= 1e-1):
            raise ParameterError(f"fluid kinematic_viscosity {v:g} m²/s is outside 1e-7…0.1 "
                                 "m²/s (0.1…100 000 mm²/s)")


# --- fluid properties against temperature (issue 8 item 5, docs/simulation.md "Fluids") ---


_PSI = 6894.757293168  # [Pa], exact (NIST SP 811)
_DEG_F_PER_K = 1.8


def _f_to_k(t_f: float) -> float:
    return (t_f - 32.0) / _DEG_F_PER_K + 273.15


def _c_to_k(t_c: float) -> float:
    return t_c + 273.15


#: The Lee Company's temperature factor E_T of the bulk modulus, the two values its worked
#: examples read off its E_T graph: 1.10 at 60 °F, 0.86 at 160 °F (Lee Technical Hydraulic
#: Handbook, "Bulk Modulus (Actual)", B = E_P·E_T·E_A·B_ref).  Linear between them; held at
#: the end values outside 60…160 °F (hydsize assumption: no published value there).
LEE_TEMPERATURE_FACTOR = ((_f_to_k(60.0), 1.10), (_f_to_k(160.0), 0.86))


@dataclass(frozen=True)
class FluidData:
    """Published properties of one hydraulic fluid (SI; temperatures in K).

    Attributes
    ----------
    name : str
        Key used in files (``[environment] fluid``).
    viscosity_points : tuple of (T [K], ν [m²/s])
        Sourced kinematic viscosities, sorted by temperature; ASTM D341 (Walther) between
        adjacent points; no value outside them.
    density_reference : tuple (T [K], ρ [kg/m³])
        Sourced density at one temperature.
    expansion_coefficient : float | None
        Cubical thermal expansion α [1/K]: ρ(T) = ρ_ref / (1 + α (T − T_ref)); None: the
        density is held at ρ_ref (no published coefficient).
    bulk_modulus_reference : float | None
        Reference bulk modulus of the fluid B_ref [Pa] (times the temperature factor
        :data:`LEE_TEMPERATURE_FACTOR`); None: hydsize's default effective β.
    sources : dict
        Where each property comes from (shown in the design provenance and the docs).
    """

    name: str
    viscosity_points: tuple[tuple[float, float], ...]
    density_reference: tuple[float, float]
    expansion_coefficient: float | None
    bulk_modulus_reference: float | None
    sources: dict[str, str]

    @property
    def temperature_range(self) -> tuple[float, float]:
        """Lowest and highest temperature with viscosity data [K]."""
        return self.viscosity_points[0][0], self.viscosity_points[-1][0]


_CST = 1e-6  # [m²/s] per mm²/s (cSt)

FLUIDS: dict[str, FluidData] = {
    "MIL-PRF-5606": FluidData(
        name="MIL-PRF-5606",
        viscosity_points=((_c_to_k(-54.0), 2450 * _CST), (_c_to_k(-40.0), 495 * _CST),
                          (_c_to_k(40.0), 13.5 * _CST), (_c_to_k(100.0), 5.1 * _CST)),
        # specific gravity 0.871 at 60 °F × water 999.0 kg/m³ at 60 °F
        density_reference=(_f_to_k(60.0), 0.871 * 999.0),
        expansion_coefficient=0.00046 * _DEG_F_PER_K,  # 0.00046 /°F
        bulk_modulus_reference=260_000 * _PSI,
        sources={
            "kinematic_viscosity": "Phillips 66 X/C Aviation Hydraulic Fluid 5606J typical "
                                   "values: 2450 / 495 / 13.5 / 5.1 mm²/s at −54 / −40 / 40 / "
                                   "100 °C (data sheet as reproduced in the readme of "
                                   "src/systems/hydraulic/fluid in the GitHub repository "
                                   "Tacotakedown/e-jet-systems); ASTM D341 (Walther) between "
                                   "the points",
            "density": "same data sheet: specific gravity 0.871 at 60 °F (× water 999.0 "
                       "kg/m³); thermal expansion 0.00046 /°F, Lee Technical Hydraulic "
                       "Handbook, Bulk Modulus reference table (MIL-H-5606)",
            "bulk_modulus": "Lee Technical Hydraulic Handbook, Bulk Modulus reference table: "
                            "B_ref = 260 000 psi (MIL-H-5606) × Lee's temperature factor "
                            "E_T (1.10 at 60 °F, 0.86 at 160 °F, linear; held outside); "
                            "pure fluid, no entrained air",
        }),
    "ISO-VG-32": FluidData(
        name="ISO-VG-32",
        viscosity_points=((_c_to_k(40.0), 32.0 * _CST),),
        density_reference=(_c_to_k(40.0), DENSITY),
        expansion_coefficient=None,
        bulk_modulus_reference=None,
        sources={
            "kinematic_viscosity": "ISO 3448 grade VG 32: mid-point 32 mm²/s at 40 °C "
                                   "(limits 28.8–35.2); no other temperature (no named oil's "
                                   "data sheet in this round)",
            "density": "hydsize default 850 kg/m³ (not specific to the grade)",
            "bulk_modulus": "hydsize default effective β 1.4 GPa (not specific to the grade)",
        }),
    "ISO-VG-46": FluidData(
        name="ISO-VG-46",
        viscosity_points=((_c_to_k(40.0), 46.0 * _CST),),
        density_reference=(_c_to_k(40.0), DENSITY),
        expansion_coefficient=None,
        bulk_modulus_reference=None,
        sources={
            "kinematic_viscosity": "ISO 3448 grade VG 46: mid-point 46 mm²/s at 40 °C "
                                   "(limits 41.4–50.6); no other temperature (no named oil's "
                                   "data sheet in this round)",
            "density": "hydsize default 850 kg/m³ (not specific to the grade)",
            "bulk_modulus": "hydsize default effective β 1.4 GPa (not specific to the grade)",
        }),
}
#: Fluids the issue names for which no public data was found in this round.
FLUIDS_WITHOUT_DATA = ("MIL-PRF-83282",)
#: Tolerance on the temperature of a single-point fluid [K].
SINGLE_POINT_TOLERANCE = 0.5


def walther_viscosity(temperature: float, t1: float, nu1: float, t2: float,
                      nu2: float) -> float:
    """Kinematic viscosity [m²/s] at ``temperature`` [K] by ASTM D341 (Walther).

    log10 log10(ν + 0.7) = A − B log10 T, with ν in mm²/s and T in K, A and B through the
    two points (t1, nu1), (t2, nu2) [K, m²/s].  Reproduces both points exactly.
    """
    def z(nu: float) -> float:
        return math.log10(math.log10(nu / _CST + 0.7))

    b = (z(nu1) - z(nu2)) / (math.log10(t2) - math.log10(t1))
    a = z(nu1) + b * math.log10(t1)
    return (10.0 ** (10.0 ** (a - b * math.log10(temperature))) - 0.7) * _CST


def known_fluid(name: str, *, key: str = "environment.fluid") -> FluidData:
    """The :class:`FluidData` of ``name`` (case-insensitive); :class:`ParameterError`
    naming the known fluids otherwise."""
    for k, data in FLUIDS.items():
        if k.lower() == name.strip().lower():
            return data
    extra = ""
    if name.strip().upper() in FLUIDS_WITHOUT_DATA:
        extra = f" ({name} is named by issue 8 but no public data was found for it yet)"
    raise ParameterError(f"{key} = {name!r} is not a fluid with data{extra}: known fluids "
                         + ", ".join(FLUIDS))


def _check_temperature(data: FluidData, temperature: float, key: str) -> None:
    lo, hi = data.temperature_range
    tol = SINGLE_POINT_TOLERANCE if lo == hi else 1e-9
    if not (lo - tol <= temperature <= hi + tol):
        span = (f"only at {lo - 273.15:g} °C" if lo == hi
                else f"from {lo - 273.15:g} °C to {hi - 273.15:g} °C")
        raise ParameterError(
            f"{key} = {temperature - 273.15:g} °C: {data.name} has viscosity data {span} "
            "(hydsize never extrapolates fluid data)")


def kinematic_viscosity(name: str, temperature: float, *,
                        key: str = "environment.fluid_temperature") -> float:
    """Kinematic viscosity ν [m²/s] of fluid ``name`` at ``temperature`` [K].

    Walther (ASTM D341) between the two sourced points around ``temperature``; a
    temperature outside the sourced points raises :class:`ParameterError` with the range.
    """
    data = known_fluid(name)
    _check_temperature(data, temperature, key)
    pts = data.viscosity_points
    if len(pts) == 1:
        return pts[0][1]
    for (t1, n1), (t2, n2) in zip(pts[:-1], pts[1:], strict=True):
        if temperature <= t2:
            return walther_viscosity(temperature, t1, n1, t2, n2)
    return pts[-1][1]  # pragma: no cover - guarded by _check_temperature


def density(name: str, temperature: float) -> float:
    """Density ρ [kg/m³] of fluid ``name`` at ``temperature`` [K] (see :class:`FluidData`)."""
    data = known_fluid(name)
    t_ref, rho_ref = data.density_reference
    if data.expansion_coefficient is None:
        return rho_ref
    return rho_ref / (1.0 + data.expansion_coefficient * (temperature - t_ref))


def temperature_factor(temperature: float) -> float:
    """Lee's bulk-modulus temperature factor E_T [-] at ``temperature`` [K]
    (:data:`LEE_TEMPERATURE_FACTOR`; held at the end values outside them)."""
    (t1, e1), (t2, e2) = LEE_TEMPERATURE_FACTOR
    t = min(max(temperature, t1), t2)
    return e1 + (e2 - e1) * (t - t1) / (t2 - t1)


def bulk_modulus(name: str, temperature: float) -> float:
    """Bulk modulus β [Pa] of fluid ``name`` at ``temperature`` [K]: B_ref · E_T(T), or
    hydsize's default effective β when the fluid has no published B_ref."""
    data = known_fluid(name)
    if data.bulk_modulus_reference is None:
        return BULK_MODULUS
    return data.bulk_modulus_reference * temperature_factor(temperature)


def fluid_properties(name: str, temperature: float, *,
                     key: str = "environment.fluid_temperature") -> dict[str, float]:
    """Density, kinematic viscosity and bulk modulus of ``name`` at ``temperature`` [K], as
    :class:`Fluid` field values (SI).  Raises :class:`ParameterError` outside the data."""
    return {"density": density(name, temperature),
            "kinematic_viscosity": kinematic_viscosity(name, temperature, key=key),
            "bulk_modulus": bulk_modulus(name, temperature)}


def laminar_viscosity_factor(reference_viscosity: float, viscosity: float) -> float:
    """Scale of a laminar leakage coefficient [-]: ν_ref / ν.

    A laminar (clearance) leakage is q = k Δp / μ (Hagen–Poiseuille in a gap); a coefficient
    given at ``reference_viscosity`` ν_ref [m²/s] scales by the ratio at ``viscosity`` ν
    [m²/s] (kinematic: the density changes by < 8 % over −54…100 °C, docs/simulation.md).
    An orifice (√Δp) law is inertial and is not scaled.

    >>> round(laminar_viscosity_factor(46e-6, 495e-6), 4)  # MIL-PRF-5606 at −40 °C
    0.0929
    """
    return reference_viscosity / viscosity
