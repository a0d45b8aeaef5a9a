"""Parts designed to a procurement specification where no catalogue part fits (issue 18 item 3).

Aircraft programmes do not buy a bootstrap reservoir from a catalogue: they write a
procurement specification.  SAE AS5586 (2005), *General Requirements for Hydraulic System
Reservoirs*, "provides a basis for the Procurement Specification" and names the bootstrap
reservoir **Type A, separated, hydraulically pressurized**; its Appendix A (fluid volume
requirements and reservoir sizing) was not reachable in a public copy, so the volume
categories below are hydsize's reading of the four the issue names (unused, minimum
required, full, maximum), each with its rule.  When no catalogue reservoir (or accumulator)
meets the requirements, ``hydsize size`` designs one here, and the part is marked
``custom = true`` with its specification (docs/catalogs.md "Parts designed to
specification").

Pure functions over SI floats (pressures gauge unless a name ends in ``_abs``), one per
rule, and the specification records :class:`ReservoirSpecification`,
:class:`AccumulatorSpecification`: every value with the rule or source it follows.

**Bootstrap reservoir** (docs/model.md §3.6):

* area ratio A_S/A_T = p_T/p_S (3.38), A_S = π/4·d_S² from a stated high-pressure bore d_S
  (``[reservoir] high_pressure_bore``; default :data:`DEFAULT_HIGH_PRESSURE_AREA`, the
  thesis's Parker 3810041), A_T = A_S/(A_S/A_T);
* fluid volumes, as the fluid the reservoir exchanges with the circuit, (A_T − A_S)·x_R
  (the piston gains A_T·dx on the reservoir side and gives A_S·dx back on the system side):
  the actuators' differential volume ΔV_a = (A_A − A_B)·L, the accumulator's fluid at the
  system pressure with its coldest (lowest) pre-charge V_acc, the thermal expansion
  α·ΔT·V of all the fluid over the temperature range, a leakage allowance V_leak, and an
  unused reserve (:func:`reservoir_fluid_volumes`);
* the stroke x_R,max = V_max/(A_T − A_S);
* the rated, proof and ultimate pressures of each chamber from its design operating pressure
  (DOP) by 14 CFR 25.1435 (:func:`chamber_pressures`);
* the seals' running friction at the DOPs (:mod:`hydsize.components.seal`) and the piston
  pair's moving mass by the geometry estimate of issue 19
  (:func:`hydsize.components.reservoir.estimated_piston_mass`), each with its range.

**Accumulator**: the gas volume the sizing requires (motion deficit and hold,
:func:`hydsize.sizing.accumulator_volume_required`) rounded up, the pre-charge setting, and
the rated, proof and ultimate pressures (14 CFR 25.1435: a high-pressure gas vessel).

References
----------
SAE AS5586, *General Requirements for Hydraulic System Reservoirs*, SAE International, 2005
(abstract and foreword: types A–E; based on MIL-R-5520 and MIL-R-8931).
14 CFR 25.1435 *Hydraulic systems*, (a)(1) as amended by Amdt. 25-104, 66 FR 27402, May 16
2001: proof and ultimate pressures as multiples of the design operating pressure; (c)(3) the
system functional test at the relief pressure or 1.25 × DOP.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from hydsize.components.accumulator import reference_state
from hydsize.components.reservoir import (
    PISTON_MASS_RANGE,
    ReservoirParameters,
    estimated_piston_mass,
    seal_coulomb_force,
)
from hydsize.components.seal import SealParameters
from hydsize.errors import SizingError

#: The reservoir type of SAE AS5586 a bootstrap reservoir is procured as.
AS5586_TYPE_A = "SAE AS5586 Type A (separated, hydraulically pressurized: bootstrap)"
#: The accumulator's procurement basis (no SAE accumulator standard was read).
ACCUMULATOR_BASIS = ("gas-charged accumulator to a procurement specification; pressures "
                     "by 14 CFR 25.1435(a)(1), pre-charge rules of HYDAC "
                     "(docs/catalog-sources.md §5)")
#: Where the pressure factors come from.
CFR_25_1435 = ("14 CFR 25.1435(a)(1), Amdt. 25-104 (66 FR 27402, May 16 2001): proof and "
               "ultimate pressure as multiples of the design operating pressure")

#: 14 CFR 25.1435(a)(1) (proof, ultimate) factors on the DOP.  "Pressure vessels containing
#: gas — low pressure (e.g. reservoirs)": a reservoir's low-pressure chamber.
RESERVOIR_FACTORS = (1.5, 3.0)
#: "All other elements": the reservoir's high-pressure chamber holds system pressure and no
#: gas (the low-pressure row names reservoirs of gas; hydsize takes this row for it).
OTHER_ELEMENT_FACTORS = (1.5, 2.0)
#: "Pressure vessels containing gas — high pressure (e.g. accumulators)".
ACCUMULATOR_FACTORS = (3.0, 4.0)
#: 14 CFR 25.1435(c)(3): the system is functionally tested at the relief pressure or 1.25 ×
#: the DOP; hydsize rates every chamber for it (its maximum operating pressure, the rating
#: the simulation's pressure verdicts check), which also covers the relief valve's override
#: above its setting at full flow.
FUNCTIONAL_TEST_FACTOR = 1.25

#: Default high-pressure piston area A_S [m²]: the thesis's Parker 3810041 (1.9e-3 m²,
#: Condessa 2024 §4), the only bootstrap reservoir whose geometry is public to hydsize
#: (docs/catalog-sources.md §6); d_S = √(4 A_S/π) = 49.2 mm.
DEFAULT_HIGH_PRESSURE_AREA = 1.9e-3
#: Unused reserve as a fraction of the maximum fluid volume (hydsize choice: the fluid left
#: above the piston's empty stop at the lowest level, so that the pump inlet never sees the
#: piston on its stop).
UNUSED_FRACTION = 0.10
#: Default leakage allowance as a fraction of the circuit's fluid outside the reservoir
#: (hydsize choice: the external leakage the reservoir makes up between two servicings; SAE
#: ARP1084A gives the allowable leakage of in-service components, but only its abstract is
#: public).  ``[reservoir] leakage_allowance`` states it.
LEAKAGE_ALLOWANCE_FRACTION = 0.10
#: Gas volume of a custom accumulator is the required one rounded up to this step [m³]
#: (hydsize choice: 0.1 L, the resolution of accumulator size series).
ACCUMULATOR_VOLUME_STEP = 1e-4


@dataclass(frozen=True)
class SpecValue:
    """One value of a specification: SI value, its SI unit, and the rule or source.

    ``low``/``high`` bound an estimated value (its plausible range, the robustness runs'),
    None for a value that follows from a rule exactly.
    """

    value: float
    unit: str
    rule: str
    low: float | None = None
    high: float | None = None


@dataclass(frozen=True)
class ChamberPressures:
    """Pressures of one chamber [Pa, gauge]: DOP, rated (maximum operating), proof, ultimate."""

    design_operating: float
    rated: float
    proof: float
    ultimate: float


def chamber_pressures(design_operating: float, factors: tuple[float, float]) -> ChamberPressures:
    """Rated, proof and ultimate pressures of a chamber of DOP ``design_operating`` [Pa gauge].

    rated = :data:`FUNCTIONAL_TEST_FACTOR` × DOP (14 CFR 25.1435(c)(3)); proof and ultimate =
    ``factors`` × DOP (14 CFR 25.1435(a)(1): :data:`RESERVOIR_FACTORS`,
    :data:`OTHER_ELEMENT_FACTORS` or :data:`ACCUMULATOR_FACTORS`).

    >>> c = chamber_pressures(2.8e5, RESERVOIR_FACTORS)
    >>> round(c.rated / 1e5, 3), round(c.proof / 1e5, 3), round(c.ultimate / 1e5, 3)
    (3.5, 4.2, 8.4)
    """
    proof, ultimate = factors
    return ChamberPressures(design_operating, FUNCTIONAL_TEST_FACTOR * design_operating,
                            proof * design_operating, ultimate * design_operating)


def piston_areas(high_pressure_bore: float, area_ratio: float) -> tuple[float, float]:
    """(A_S, A_T) [m²] of a bootstrap piston pair: A_S = π/4·d_S² of the high-pressure bore
    ``high_pressure_bore`` d_S [m], A_T = A_S / (A_S/A_T) for ``area_ratio`` = p_T/p_S (3.38).

    >>> a_s, a_t = piston_areas(math.sqrt(4 * 1.9e-3 / math.pi), 0.04)
    >>> round(a_s, 6), round(a_t, 5)
    (0.0019, 0.0475)
    """
    if not 0.0 < area_ratio < 1.0:
        raise SizingError(f"a bootstrap reservoir's area ratio A_S/A_T = {area_ratio:g} must "
                          "be between 0 and 1 (p_T < p_S, (3.38))")
    a_s = math.pi / 4.0 * high_pressure_bore**2
    return a_s, a_s / area_ratio


def accumulator_fluid_volume(gas_volume: float, precharge_abs: float,
                             pressure_abs: float) -> float:
    """Fluid in an accumulator charged slowly (isothermally) to ``pressure_abs`` [Pa abs]
    from its pre-charge ``precharge_abs`` [Pa abs, at the gas temperature]: V_0 (1 − p_0/p)
    [m³], 0 at or below the pre-charge (:func:`hydsize.components.accumulator.reference_state`).

    >>> round(accumulator_fluid_volume(0.38e-3, 68.5e5, 71.0e5) * 1e6, 2)  # cm³
    13.38
    """
    _, v_ref = reference_state(precharge_abs, gas_volume, pressure_abs)
    return gas_volume - v_ref


@dataclass(frozen=True)
class ReservoirVolumes:
    """The fluid volumes of a bootstrap reservoir [m³] (fluid exchanged with the circuit,
    (A_T − A_S)·x_R) and what they are made of.

    Levels by state: lowest (coldest, accumulator full, actuators extended, the leakage
    allowance lost) = ``unused``; the servicing state (pressurised, actuators retracted, at
    the servicing temperature) holds ``full`` just serviced and ``minimum_required`` at the
    end of a servicing interval; highest (hottest, depressurised so the accumulator has
    emptied into the reservoir, retracted, just serviced) = ``maximum``.
    """

    differential: float  #: ΔV_a = (A_A − A_B)·L of the actuators
    accumulator: float  #: V_acc at the system pressure, coldest pre-charge
    accumulator_service: float  #: V_acc at the system pressure at the servicing temperature
    thermal_cold: float  #: α (T_svc − T_min) V_total
    thermal_hot: float  #: α (T_max − T_svc) V_total
    leakage: float  #: V_leak
    unused: float  #: the reserve never delivered
    minimum_required: float  #: unused + ΔV_a + thermal_cold + (V_acc − V_acc,svc)
    full: float  #: minimum_required + V_leak
    maximum: float  #: full + V_acc,svc + thermal_hot
    total_fluid: float  #: V_total: the circuit's and the reservoir's fluid that expands
    temperature_service: float  #: T_svc [K], clipped into the range
    expansion_coefficient: float  #: α [1/K]

    @property
    def thermal(self) -> float:
        """α ΔT V_total over the whole range [m³]."""
        return self.thermal_cold + self.thermal_hot

    def level(self, *, extension: float, accumulator: float, temperature: float,
              leaked: float = 0.0) -> float:
        """Fluid in the reservoir [m³] in a state: the cylinder ``extension`` (0 retracted …
        1 extended), the accumulator holding ``accumulator`` [m³], at ``temperature`` [K],
        ``leaked`` [m³] of the allowance lost; from the servicing level ``full``."""
        return (self.full - extension * self.differential
                + (self.accumulator_service - accumulator)
                + self.expansion_coefficient * (temperature - self.temperature_service)
                * self.total_fluid - leaked)


def reservoir_fluid_volumes(*, differential: float, accumulator: float, circuit: float,
                            leakage: float, expansion_coefficient: float,
                            temperature_min: float, temperature_service: float,
                            temperature_max: float, area_ratio: float,
                            accumulator_service: float | None = None,
                            unused_fraction: float = UNUSED_FRACTION) -> ReservoirVolumes:
    """The four fluid volumes of a bootstrap reservoir (:class:`ReservoirVolumes`).

    V_max = V_u + ΔV_a + V_acc + α ΔT V_total + V_leak with the unused reserve V_u = f_u V_max
    and V_total = V_c + V_max/(1 − r): the circuit's fluid outside the reservoir ``circuit``
    V_c plus the reservoir's own, at most V_max on its low-pressure side and r/(1 − r) V_max
    in its high-pressure chamber (r = A_S/A_T).  Solved for V_max (linear):

        V_max = (ΔV_a + V_acc + V_leak + α ΔT V_c) / (1 − f_u − α ΔT/(1 − r)).

    Parameters
    ----------
    differential, accumulator, circuit, leakage : float
        ΔV_a, V_acc (the accumulator's fluid at the system pressure with its coldest
        pre-charge, the most it draws), V_c, V_leak [m³].
    expansion_coefficient : float
        Cubical thermal expansion α of the fluid [1/K].
    temperature_min, temperature_service, temperature_max : float
        Lowest, servicing and highest fluid temperature [K] (the servicing one clipped into
        the range).
    area_ratio : float
        r = A_S/A_T [-].
    accumulator_service : float | None
        The accumulator's fluid at the servicing temperature [m³] (default ``accumulator``).
    unused_fraction : float
        f_u [-] (:data:`UNUSED_FRACTION`).

    >>> v = reservoir_fluid_volumes(differential=0.0, accumulator=1e-4, circuit=1e-3,
    ...                             leakage=1e-4, expansion_coefficient=0.0,
    ...                             temperature_min=233.15, temperature_service=293.15,
    ...                             temperature_max=373.15, area_ratio=0.04)
    >>> round(v.maximum * 1e6, 3), round(v.unused * 1e6, 3)  # (0.1 + 0.1 L)/0.9
    (222.222, 22.222)
    """
    if temperature_max < temperature_min:
        raise SizingError("the fluid temperature range is reversed")
    acc_svc = accumulator if accumulator_service is None else accumulator_service
    t_svc = min(max(temperature_service, temperature_min), temperature_max)
    a_dt = expansion_coefficient * (temperature_max - temperature_min)
    denominator = 1.0 - unused_fraction - a_dt / (1.0 - area_ratio)
    if denominator <= 0.0:
        raise SizingError(
            f"the thermal expansion over the temperature range (α ΔT = {a_dt:.3g}) leaves no "
            "reservoir volume that can take it up")
    v_max = (differential + accumulator + leakage + a_dt * circuit) / denominator
    total = circuit + v_max / (1.0 - area_ratio)
    cold = expansion_coefficient * (t_svc - temperature_min) * total
    hot = expansion_coefficient * (temperature_max - t_svc) * total
    unused = unused_fraction * v_max
    minimum = unused + differential + cold + (accumulator - acc_svc)
    full = minimum + leakage
    return ReservoirVolumes(differential, accumulator, acc_svc, cold, hot, leakage, unused,
                            minimum, full, full + acc_svc + hot, total, t_svc,
                            expansion_coefficient)


@dataclass(frozen=True)
class ReservoirSpecification:
    """A bootstrap reservoir designed to specification (SI; every value in :attr:`values`
    with its rule).  The part's catalogue data (areas, ratio, stroke, rating) repeat the
    values of the same names."""

    standard: str
    values: dict[str, SpecValue] = field(default_factory=dict)

    def value(self, key: str) -> float:
        return self.values[key].value


@dataclass(frozen=True)
class AccumulatorSpecification:
    """An accumulator designed to specification (SI; every value with its rule)."""

    standard: str
    values: dict[str, SpecValue] = field(default_factory=dict)

    def value(self, key: str) -> float:
        return self.values[key].value


#: The keys of a reservoir specification: SI unit, display unit, description.
RESERVOIR_SPEC_KEYS: dict[str, tuple[str, str, str]] = {
    "area_ratio": ("1", "1", "area ratio A_S/A_T = p_T/p_S (3.38)"),
    "high_pressure_bore": ("m", "mm", "high-pressure (system-side) piston bore d_S"),
    "low_pressure_bore": ("m", "mm", "low-pressure (reservoir-side) piston bore d_T"),
    "high_pressure_area": ("m**2", "cm**2", "high-pressure piston area A_S"),
    "low_pressure_area": ("m**2", "cm**2", "low-pressure piston area A_T"),
    "differential_volume": ("m**3", "L", "actuators' differential volume ΔV_a"),
    "accumulator_volume": ("m**3", "L", "accumulator's fluid at the system pressure, "
                                        "coldest pre-charge"),
    "circuit_volume": ("m**3", "L", "fluid of the circuit outside the reservoir V_c"),
    "total_fluid_volume": ("m**3", "L", "fluid that expands, circuit and reservoir"),
    "expansion_coefficient": ("1/K", "1/K", "cubical thermal expansion α of the fluid"),
    "temperature_min": ("K", "degC", "lowest fluid temperature"),
    "temperature_service": ("K", "degC", "servicing temperature"),
    "temperature_max": ("K", "degC", "highest fluid temperature"),
    "thermal_expansion_volume": ("m**3", "L", "thermal expansion α ΔT V_total"),
    "leakage_allowance": ("m**3", "L", "leakage allowance V_leak"),
    "unused_volume": ("m**3", "L", "unused volume"),
    "minimum_required_volume": ("m**3", "L", "minimum required volume"),
    "full_volume": ("m**3", "L", "full volume"),
    "maximum_volume": ("m**3", "L", "maximum volume"),
    "stroke": ("m", "mm", "piston stroke x_R,max"),
    "initial_fill": ("1", "1", "fill of the simulated state (fraction of the stroke)"),
    "low_pressure_design_operating_pressure": ("Pa", "bar", "reservoir chamber DOP"),
    "low_pressure_rated_pressure": ("Pa", "bar", "reservoir chamber rated pressure"),
    "low_pressure_proof_pressure": ("Pa", "bar", "reservoir chamber proof pressure"),
    "low_pressure_ultimate_pressure": ("Pa", "bar", "reservoir chamber ultimate pressure"),
    "high_pressure_design_operating_pressure": ("Pa", "bar", "high-pressure chamber DOP"),
    "high_pressure_rated_pressure": ("Pa", "bar", "high-pressure chamber rated pressure"),
    "high_pressure_proof_pressure": ("Pa", "bar", "high-pressure chamber proof pressure"),
    "high_pressure_ultimate_pressure": ("Pa", "bar", "high-pressure chamber ultimate pressure"),
    "seal_running_friction": ("N", "N", "running friction of both seals at the DOPs"),
    "piston_mass": ("kg", "kg", "moving mass of the piston pair"),
}

#: The keys of an accumulator specification: SI unit, display unit, description.
ACCUMULATOR_SPEC_KEYS: dict[str, tuple[str, str, str]] = {
    "gas_volume": ("m**3", "L", "gas volume V_0"),
    "gas_volume_required": ("m**3", "L", "gas volume the sizing requires"),
    "precharge_pressure": ("Pa", "bar", "pre-charge setting p_0 at the charging temperature"),
    "charging_temperature": ("K", "degC", "charging temperature T_0"),
    "precharge_hot": ("Pa", "bar", "pre-charge at the hottest gas state"),
    "working_pressure": ("Pa", "bar", "working pressure p_1"),
    "design_operating_pressure": ("Pa", "bar", "design operating pressure"),
    "rated_pressure": ("Pa", "bar", "rated (maximum operating) pressure"),
    "proof_pressure": ("Pa", "bar", "proof pressure"),
    "ultimate_pressure": ("Pa", "bar", "ultimate pressure"),
}


def _mm(x: float) -> str:
    return f"{x * 1e3:.4g} mm"


def _bar(p: float) -> str:
    return f"{p / 1e5:.4g} bar"


def _litre(v: float) -> str:
    return f"{v * 1e3:.4g} L"


def size_custom_reservoir(
    *, supply_pressure: float, reservoir_pressure: float, system_pressure: float,
    high_pressure_bore: float, bore_rule: str, differential_volume: float,
    accumulator_volume: float, circuit_volume: float, circuit_rule: str,
    leakage_allowance: float, leakage_rule: str, expansion_coefficient: float,
    expansion_rule: str, temperature_range: tuple[float, float], temperature_rule: str,
    temperature_service: float, accumulator_service: float | None = None,
    simulated_state: tuple[float, float] | None = None, seals: SealParameters | None = None,
) -> ReservoirSpecification:
    """Design a bootstrap reservoir (SAE AS5586 Type A) to specification (module docstring).

    Parameters
    ----------
    supply_pressure, reservoir_pressure : float
        p_S and the target static p_T [Pa gauge]: the area ratio p_T/p_S (3.38).
    system_pressure : float
        Highest steady system pressure max(p_S, relief setting) [Pa gauge]: the
        high-pressure chamber's DOP, and × A_S/A_T the reservoir chamber's.
    high_pressure_bore : float
        d_S [m]; ``bore_rule`` says where it comes from.
    differential_volume, accumulator_volume, circuit_volume, leakage_allowance : float
        ΔV_a, V_acc (coldest pre-charge), V_c, V_leak [m³] (:func:`reservoir_fluid_volumes`),
        with the rules of the last two; ``accumulator_service`` V_acc at the servicing
        temperature.
    expansion_coefficient : float
        α [1/K], with its source.
    temperature_range : tuple[float, float]
        Lowest and highest fluid temperature [K], with their source.
    temperature_service : float
        Servicing temperature [K] (the accumulator's charging temperature).
    simulated_state : tuple[float, float] | None
        (the accumulator's fluid [m³], the fluid temperature [K]) of the simulated state —
        pressurised, the cylinder at mid-stroke, just serviced — whose level over the
        maximum volume is the simulation's initial fill; None: the simulator's half-full
        default.
    seals : SealParameters | None
        The seals whose running friction the specification states (default: the
        simulator's, :mod:`hydsize.components.seal`).

    Raises
    ------
    SizingError
        p_T not below p_S, or a temperature range the reservoir cannot take up.
    """
    ratio = reservoir_pressure / supply_pressure  # Eq. (3.38)
    a_s, a_t = piston_areas(high_pressure_bore, ratio)
    d_t = math.sqrt(4.0 * a_t / math.pi)
    t_min, t_max = temperature_range
    vol = reservoir_fluid_volumes(
        differential=differential_volume, accumulator=accumulator_volume,
        circuit=circuit_volume, leakage=leakage_allowance,
        expansion_coefficient=expansion_coefficient, temperature_min=t_min,
        temperature_service=temperature_service, temperature_max=t_max, area_ratio=ratio,
        accumulator_service=accumulator_service)
    stroke = vol.maximum / (a_t - a_s)
    lp = chamber_pressures(system_pressure * ratio, RESERVOIR_FACTORS)
    hp = chamber_pressures(system_pressure, OTHER_ELEMENT_FACTORS)
    seals = seals or SealParameters()
    geometry = ReservoirParameters(low_pressure_area=a_t, high_pressure_area=a_s,
                                   piston_mass=1.0, stroke=stroke)
    friction = seal_coulomb_force(seals, geometry, hp.design_operating, lp.design_operating)
    mu = type(seals).__dataclass_fields__["friction_coefficient"].metadata["plausible"]
    f_lo, f_hi = (seal_coulomb_force(dataclasses.replace(seals, friction_coefficient=m),
                                     geometry, hp.design_operating, lp.design_operating)
                  for m in (mu.low, mu.high))
    mass = estimated_piston_mass(a_t, a_s, stroke)
    m_lo, m_hi = PISTON_MASS_RANGE
    t_svc = vol.temperature_service
    fill = 0.5
    if simulated_state is not None:
        acc_sim, t_sim = simulated_state
        level = vol.level(extension=0.5, accumulator=acc_sim,
                          temperature=min(max(t_sim, t_min), t_max))
        fill = min(max(level / vol.maximum, 0.0), 1.0 - 1e-9)
    net = "(A_T − A_S)·x_R, the fluid exchanged with the circuit"
    v: dict[str, SpecValue] = {
        "area_ratio": SpecValue(ratio, "1", f"p_T/p_S = {_bar(reservoir_pressure)} / "
                                            f"{_bar(supply_pressure)} (3.38)"),
        "high_pressure_bore": SpecValue(high_pressure_bore, "m", bore_rule),
        "high_pressure_area": SpecValue(a_s, "m**2", "π/4·d_S²"),
        "low_pressure_area": SpecValue(a_t, "m**2", "A_S / (A_S/A_T)"),
        "low_pressure_bore": SpecValue(d_t, "m", "√(4 A_T/π)"),
        "differential_volume": SpecValue(
            differential_volume, "m**3", "(A_A − A_B)·L of the cylinder: the rod's volume the "
                                         "reservoir gives when it extends (0: double rod)"),
        "accumulator_volume": SpecValue(
            accumulator_volume, "m**3", "the accumulator's fluid charged isothermally to the "
                                        "system pressure from its pre-charge at the lowest "
                                        "temperature, V_0 (1 − p_0/p): what it draws when the "
                                        "system is pressurised"),
        "circuit_volume": SpecValue(circuit_volume, "m**3", circuit_rule),
        "total_fluid_volume": SpecValue(vol.total_fluid, "m**3",
                                        "V_c + V_max/(1 − A_S/A_T): the circuit's fluid and "
                                        "the reservoir's, both chambers at most"),
        "expansion_coefficient": SpecValue(expansion_coefficient, "1/K", expansion_rule),
        "temperature_min": SpecValue(t_min, "K", temperature_rule),
        "temperature_max": SpecValue(t_max, "K", temperature_rule),
        "temperature_service": SpecValue(
            t_svc, "K", "serviced pressurised at the accumulator's charging temperature "
                        "(requirements accumulator.charging_temperature), within the range"),
        "thermal_expansion_volume": SpecValue(
            vol.thermal, "m**3", f"α (T_max − T_min) V_total = {expansion_coefficient:.3g} /K × "
                                 f"{t_max - t_min:.4g} K × {_litre(vol.total_fluid)}"),
        "leakage_allowance": SpecValue(leakage_allowance, "m**3", leakage_rule),
        "unused_volume": SpecValue(
            vol.unused, "m**3", f"{UNUSED_FRACTION:.0%} of the maximum volume, left above "
                                "the empty stop at the lowest level (coldest, accumulator "
                                "full, actuators extended, the leakage allowance lost): "
                                "hydsize choice"),
        "minimum_required_volume": SpecValue(
            vol.minimum_required, "m**3",
            "unused + ΔV_a + α (T_svc − T_min) V_total + (V_acc − V_acc at T_svc): the least "
            "fluid at the servicing state (pressurised, actuators retracted, at T_svc) with "
            "which every state still keeps the unused reserve"),
        "full_volume": SpecValue(vol.full, "m**3", "minimum required + the leakage allowance: "
                                                   "the servicing level"),
        "maximum_volume": SpecValue(
            vol.maximum, "m**3", "full + V_acc at T_svc + α (T_max − T_svc) V_total: hottest, "
                                 "depressurised (the accumulator emptied into the reservoir), "
                                 "retracted, just serviced; " + net),
        "stroke": SpecValue(stroke, "m", "maximum volume / (A_T − A_S)"),
        "initial_fill": SpecValue(
            fill, "1", "the simulator's default, half full" if simulated_state is None
            else "the level of the simulated state (pressurised at the simulated p_S, the "
                 "cylinder at mid-stroke, at the simulated fluid temperature, just serviced) "
                 "over the maximum volume"),
        "low_pressure_design_operating_pressure": SpecValue(
            lp.design_operating, "Pa", f"system pressure {_bar(system_pressure)} × A_S/A_T: "
                                       "the static reservoir pressure (3.38)"),
        "low_pressure_rated_pressure": SpecValue(
            lp.rated, "Pa", f"{FUNCTIONAL_TEST_FACTOR:g} × DOP: 14 CFR 25.1435(c)(3), the "
                            "functional test at 1.25 × DOP (the rating the simulation's "
                            "reservoir verdict checks)"),
        "low_pressure_proof_pressure": SpecValue(
            lp.proof, "Pa", f"{RESERVOIR_FACTORS[0]:g} × DOP: {CFR_25_1435}, pressure vessels "
                            "containing gas, low pressure (e.g. reservoirs)"),
        "low_pressure_ultimate_pressure": SpecValue(
            lp.ultimate, "Pa", f"{RESERVOIR_FACTORS[1]:g} × DOP: same row"),
        "high_pressure_design_operating_pressure": SpecValue(
            hp.design_operating, "Pa", "the system pressure max(p_S, relief setting)"),
        "high_pressure_rated_pressure": SpecValue(
            hp.rated, "Pa", f"{FUNCTIONAL_TEST_FACTOR:g} × DOP: 14 CFR 25.1435(c)(3)"),
        "high_pressure_proof_pressure": SpecValue(
            hp.proof, "Pa", f"{OTHER_ELEMENT_FACTORS[0]:g} × DOP: {CFR_25_1435}, all other "
                            "elements (the chamber holds system pressure, no gas)"),
        "high_pressure_ultimate_pressure": SpecValue(
            hp.ultimate, "Pa", f"{OTHER_ELEMENT_FACTORS[1]:g} × DOP: same row"),
        "seal_running_friction": SpecValue(
            friction, "N", "both piston seals at the DOPs, F_C = μ (σ_0 + p) π d b each "
                           "(hydsize.components.seal (1), the simulator's seal estimates; the "
                           "range: μ over its plausible range, the assumption ledger)",
            f_lo, f_hi),
        "piston_mass": SpecValue(
            mass, "kg", "ESTIMATED: an aluminium reservoir piston on a steel plunger of the "
                        "stroke (hydsize.components.reservoir.estimated_piston_mass, issue 19)",
            m_lo * mass, m_hi * mass),
    }
    return ReservoirSpecification(AS5586_TYPE_A, v)


def custom_gas_volume(required: float) -> float:
    """Gas volume [m³] of a custom accumulator: the required ``required`` [m³] rounded up to
    :data:`ACCUMULATOR_VOLUME_STEP`, at least one step.

    >>> round(custom_gas_volume(0.61e-3) * 1e3, 3), round(custom_gas_volume(0.0) * 1e3, 3)
    (0.7, 0.1)
    """
    steps = math.ceil(round(required / ACCUMULATOR_VOLUME_STEP, 9))
    return max(1, steps) * ACCUMULATOR_VOLUME_STEP


def size_custom_accumulator(
    *, volume_required: float, volume_rule: str, precharge: float, charging_temperature: float,
    precharge_hot: float, hot_rule: str, working_pressure: float, system_pressure: float,
) -> AccumulatorSpecification:
    """Design an accumulator to specification: gas volume :func:`custom_gas_volume` of the
    required one, pressures of a high-pressure gas vessel (:data:`ACCUMULATOR_FACTORS`).

    Parameters
    ----------
    volume_required : float
        Gas volume the sizing requires [m³], with its rule.
    precharge, precharge_hot : float
        Pre-charge setting at the charging temperature, and at the hottest gas state [Pa
        gauge] (:func:`hydsize.sizing.precharge_at_hottest`, with its rule).
    charging_temperature : float
        T_0 [K].
    working_pressure, system_pressure : float
        p_1 and max(p_S, relief setting) [Pa gauge] (the DOP).
    """
    c = chamber_pressures(system_pressure, ACCUMULATOR_FACTORS)
    v = {
        "gas_volume": SpecValue(custom_gas_volume(volume_required), "m**3",
                                f"the required gas volume rounded up to "
                                f"{ACCUMULATOR_VOLUME_STEP * 1e3:g} L (hydsize choice)"),
        "gas_volume_required": SpecValue(volume_required, "m**3", volume_rule),
        "precharge_pressure": SpecValue(precharge, "Pa", "requirements: pre-charge fraction × "
                                                         "working pressure, set on the ground"),
        "charging_temperature": SpecValue(charging_temperature, "K",
                                          "requirements accumulator.charging_temperature"),
        "precharge_hot": SpecValue(precharge_hot, "Pa", hot_rule),
        "working_pressure": SpecValue(working_pressure, "Pa",
                                      "requirements accumulator.working_pressure"),
        "design_operating_pressure": SpecValue(c.design_operating, "Pa",
                                               "the system pressure max(p_S, relief setting)"),
        "rated_pressure": SpecValue(c.rated, "Pa", f"{FUNCTIONAL_TEST_FACTOR:g} × DOP: 14 CFR "
                                                   "25.1435(c)(3), the functional test"),
        "proof_pressure": SpecValue(c.proof, "Pa", f"{ACCUMULATOR_FACTORS[0]:g} × DOP: "
                                                   f"{CFR_25_1435}, pressure vessels containing "
                                                   "gas, high pressure (e.g. accumulators)"),
        "ultimate_pressure": SpecValue(c.ultimate, "Pa",
                                       f"{ACCUMULATOR_FACTORS[1]:g} × DOP: same row"),
    }
    return AccumulatorSpecification(ACCUMULATOR_BASIS, v)


#: Relative slack of the consistency checks of a specification read back from a file (the
#: file stores 12 significant figures).
SPEC_TOLERANCE = 1e-9


def specification_inconsistencies(role: str, values: dict[str, float],
                                  data: dict[str, float]) -> list[tuple[str, str, str]]:
    """Every rule a specification ``values`` (key → SI) breaks, with the part's catalogue
    ``data`` (field → SI): (key, what is wrong, what was expected).

    Reservoir: each chamber's rated pressure ≥ its DOP, proof ≥ rated, ultimate ≥ proof;
    unused ≤ minimum required ≤ full ≤ maximum; the stroke × (A_T − A_S) ≥ the maximum
    volume (a key ``part.stroke`` when it is the part's stroke); the part's areas, ratio,
    stroke and rating those of the specification.
    Accumulator: rated ≥ DOP, proof ≥ rated, ultimate ≥ proof; gas volume ≥ the required
    one; the part's volume and maximum pressure those of the specification.
    """
    out: list[tuple[str, str, str]] = []
    tol = 1.0 + SPEC_TOLERANCE

    def at_least(key: str, ref: str, what: str) -> None:
        if key in values and ref in values and values[key] * tol < values[ref]:
            out.append((key, f"{what} below the {ref.replace('_', ' ')}",
                        f"≥ {values[ref]:.12g} (the {ref})"))

    def same(fld: str, key: str) -> None:
        if fld in data and key in values and not math.isclose(
                data[fld], values[key], rel_tol=SPEC_TOLERANCE * 10):
            out.append((key, f"the part's {fld} is not the specification's",
                        f"{data[fld]:.12g} (the part's {fld})"))

    chambers = (("low_pressure_", "high_pressure_") if role == "reservoir" else ("",))
    for c in chambers:
        at_least(f"{c}rated_pressure", f"{c}design_operating_pressure",
                 "rated pressure is")
        at_least(f"{c}proof_pressure", f"{c}rated_pressure", "proof pressure is")
        at_least(f"{c}ultimate_pressure", f"{c}proof_pressure", "ultimate pressure is")
    if role == "reservoir":
        at_least("minimum_required_volume", "unused_volume", "minimum required volume is")
        at_least("full_volume", "minimum_required_volume", "full volume is")
        at_least("maximum_volume", "full_volume", "maximum volume is")
        a_t, a_s = data.get("low_pressure_area"), data.get("high_pressure_area")
        if a_t is not None and a_s is not None and "maximum_volume" in values:
            need = values["maximum_volume"] / (a_t - a_s)
            # the specification's stroke, and the part's ("part.stroke")
            for key, stroke in (("stroke", values.get("stroke")),
                                ("part.stroke", data.get("stroke"))):
                if stroke is not None and stroke * tol < need:
                    out.append((key, "the stroke is shorter than the maximum fluid volume "
                                     "needs", f"≥ {need:.12g} (maximum volume / (A_T − A_S))"))
        same("low_pressure_area", "low_pressure_area")
        same("high_pressure_area", "high_pressure_area")
        same("stroke", "stroke")
        same("max_reservoir_pressure", "low_pressure_rated_pressure")
    else:
        at_least("gas_volume", "gas_volume_required", "gas volume is")
        same("volume", "gas_volume")
        same("max_pressure", "rated_pressure")
    return out
