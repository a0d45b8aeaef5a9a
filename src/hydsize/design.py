"""Assemble a design: selected parts + requirements → simulation parameters (docs/model.md §3.9).

This layer sits above the catalogue and the simulator.  It says where every simulation
parameter comes from: a part's catalogue data, the requirements, a setting the selection
made, an estimate by a stated rule from the part's rated data (marked *ESTIMATED*, with its
plausible range; :mod:`hydsize.catalog.estimate`), or the simulator's documented default.
The design file stores both the values and these provenance notes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from hydsize.atmosphere import SEA_LEVEL_PRESSURE
from hydsize.catalog.estimate import estimate_part
from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import Part
from hydsize.catalog.select import DesignSelection
from hydsize.catalog.select.context import cylinder_area, cylinder_rod_side_area
from hydsize.components._param import PlausibleRange
from hydsize.components.pump import CONTROL_OPTIONS
from hydsize.errors import DesignError
from hydsize.fluid import Fluid, fluid_properties, known_fluid
from hydsize.requirements import Requirements
from hydsize.simulation.parameters import (
    FLUID_METADATA,
    LOAD_RETRACTION_OPPOSED,
    CircuitParameters,
    ParameterKey,
    circuit_from_sections,
    default_plausible,
    parameter_fields,
)
from hydsize.sizing import SizingResult

if TYPE_CHECKING:  # simulation.result imports NumPy; only verification_limits needs it
    from hydsize.simulation.result import VerificationLimits

#: (simulation section, field) ← (role, catalogue field) for values copied from parts.
PART_FIELDS: dict[tuple[str, str], tuple[str, str]] = {
    ("cylinder", "piston_area"): ("cylinder", "area"),
    ("cylinder", "stroke"): ("cylinder", "stroke"),
    ("servo_valve", "rated_flow"): ("servo_valve", "rated_flow"),
    ("servo_valve", "rated_pressure_drop"): ("servo_valve", "rated_pressure_drop"),
    ("servo_valve", "natural_frequency"): ("servo_valve", "natural_frequency"),
    ("servo_valve", "damping_ratio"): ("servo_valve", "damping_ratio"),
    ("servo_valve", "nominal_signal"): ("servo_valve", "nominal_signal"),
    ("servo_valve", "internal_leakage_coefficient"): ("servo_valve", "internal_leakage_coefficient"),
    ("servo_valve", "pilot_leakage_coefficient"): ("servo_valve", "pilot_leakage_coefficient"),
    ("servo_valve", "flow_ratio"): ("servo_valve", "flow_ratio"),
    ("servo_valve", "leakage_test_pressure"): ("servo_valve", "internal_leakage_pressure"),
    ("accumulator", "gas_volume"): ("accumulator", "volume"),
    ("accumulator", "inlet_diameter"): ("accumulator", "inlet_diameter"),
    ("pump", "suction_port_area"): ("pump", "suction_port_area"),
    ("pump", "outlet_port_area"): ("pump", "outlet_port_area"),
    ("pump", "chamber_volume"): ("pump", "chamber_volume"),
    ("relief_valve", "inlet_orifice_area"): ("relief_valve", "inlet_orifice_area"),
    ("relief_valve", "poppet_mass"): ("relief_valve", "poppet_mass"),
    ("relief_valve", "chamber_volume"): ("relief_valve", "internal_volume"),
    ("relief_valve", "seat_diameter"): ("relief_valve", "seat_diameter"),
    ("relief_valve", "cone_angle"): ("relief_valve", "cone_angle"),
    ("relief_valve", "spring_stiffness"): ("relief_valve", "spring_rate"),
    ("reservoir", "low_pressure_area"): ("reservoir", "low_pressure_area"),
    ("reservoir", "high_pressure_area"): ("reservoir", "high_pressure_area"),
    # the piston pair's own mass; the catalogue's ``mass`` is the whole unit's (issue 19):
    # without ``piston_mass`` it is estimated (catalog/estimate.py reservoir_piston_mass)
    ("reservoir", "piston_mass"): ("reservoir", "piston_mass"),
    ("reservoir", "stroke"): ("reservoir", "stroke"),
}

#: Controller rule of thesis §5.1.1: the largest step gives the full valve command
#: (K_P = 200 V/m for 50 mm → 10 V); integral gain as the thesis, 0.1 V/(m·s).
THESIS_INTEGRAL_GAIN = 0.1


@dataclass(frozen=True)
class Assembled:
    """Simulation parameters of a design and where each value came from."""

    circuit: CircuitParameters | None  #: None while a parameter is missing
    sections: dict[str, dict[str, float]]  #: SI floats, as circuit_to_sections
    provenance: dict[str, dict[str, str]]  #: section → field → where the value came from
    missing: dict[str, str] = field(default_factory=dict)  #: "section.field" → why
    #: section → field → plausible range of every value that is an assumption or an
    #: estimate (the assumption ledger, issue 19; estimated catalogue values, issue 18)
    ranges: dict[str, dict[str, PlausibleRange]] = field(default_factory=dict)
    #: section → field → rule name of every value estimated from a part's rated data
    #: (:mod:`hydsize.catalog.estimate`); its range is in :attr:`ranges`
    estimated: dict[str, dict[str, str]] = field(default_factory=dict)

    def estimated_ranges(self) -> dict[ParameterKey, PlausibleRange]:
        """The plausible range of each estimated value only (the ones the robustness runs
        of ``size --verify`` cover), by parameter."""
        return {ParameterKey(sec, f): self.ranges[sec][f]
                for sec, fields in self.estimated.items()
                for f in fields if f in self.ranges.get(sec, {})}

    def require_circuit(self) -> CircuitParameters:
        """The circuit; :class:`DesignError` naming every missing parameter if incomplete."""
        if self.circuit is None:
            raise missing_parameters_error(self.missing)
        return self.circuit


def missing_parameters_error(missing: Mapping[str, str], file: str | None = None) -> DesignError:
    first = next(iter(missing))
    return DesignError(
        "the simulation needs parameters that neither the parts nor the defaults give: "
        + "; ".join(f"{k} ({why})" for k, why in missing.items()),
        file=file, key=f"simulation.{first}",
        hint="Add them to the design file's [simulation] tables (engineering units, e.g. "
             '"7.9 cm**2"), or choose parts whose catalogue entries give them',
    )


def _part_value(part: Part | None, fld: str) -> float | None:
    if part is None:
        return None
    try:
        return part.get(fld)
    except KeyError:
        return None


def design_parts(selection: DesignSelection) -> tuple[dict[str, Part], list[str]]:
    """One part per role for the design file: the chosen part, or, where no candidate
    passes, the closest candidate (fewest failed criteria, catalogue order), so that the
    design stays complete and simulable while ``hydsize check`` reports what it fails.

    Returns the parts and the roles filled with a failing closest candidate.
    """
    parts: dict[str, Part] = {}
    unmet: list[str] = []
    for role, rs in selection.roles.items():
        if rs.chosen is not None:
            parts[role] = rs.chosen
        elif rs.candidates:
            best = min(rs.candidates, key=lambda e: len(e.failed))
            parts[role] = best.part
            unmet.append(role)
    return parts, unmet


def assemble_circuit(
    req: Requirements,
    sizing: SizingResult,
    settings: Mapping[str, float],
    parts: Mapping[str, Part],
    catalog: Catalog | None = None,
    overrides: Mapping[ParameterKey, float] | None = None,
) -> Assembled:
    """Simulation parameters for the chosen parts (docs/model.md §3.9).

    For each parameter, in order: the chosen part's catalogue value; the requirements or a
    setting of the selection (pump displacement, relief setting, accumulator pre-charge);
    an estimate by a stated rule from the part's rated data (marked *ESTIMATED* with the
    rule, and its plausible range in :attr:`Assembled.ranges`;
    :func:`hydsize.catalog.estimate.estimate_part`); the simulator's documented default.
    ``overrides`` (SI) win over all of them.  ``catalog`` is accepted for the callers'
    convenience; the estimates need only the part.

    A parameter without default, without a catalogue value and without a rule that applies
    (the part lacks the rated value the rule needs) is listed in :attr:`Assembled.missing`
    (the circuit is then None): sizing, selection and the design file still work, and
    ``hydsize simulate`` names what to add.
    """
    values: dict[str, dict[str, float]] = {}
    prov: dict[str, dict[str, str]] = {}
    ranges: dict[str, dict[str, PlausibleRange]] = {}
    estimated: dict[str, dict[str, str]] = {}

    def put(sec: str, fld: str, v: float, where: str,
            plausible: PlausibleRange | None = None, rule: str | None = None) -> None:
        values.setdefault(sec, {})[fld] = float(v)
        prov.setdefault(sec, {})[fld] = where
        if plausible is not None:
            ranges.setdefault(sec, {})[fld] = plausible
        else:
            ranges.get(sec, {}).pop(fld, None)
        if rule is not None:
            estimated.setdefault(sec, {})[fld] = rule
        else:
            estimated.get(sec, {}).pop(fld, None)

    s = sizing
    put("cylinder", "moving_mass", req.moving_mass, "requirements motion.moving_mass")
    put("cylinder", "viscous_friction", req.viscous_friction,
        "requirements load.viscous_friction (B of (4.4))")
    put("load", "external_force", req.load_force, "requirements load.force")
    put("load", "altitude", req.altitude, "requirements environment.altitude")
    default_fluid = Fluid()
    named: dict[str, float] = {}
    if req.fluid_name is not None and req.fluid_temperature is not None:
        named = fluid_properties(req.fluid_name, req.fluid_temperature)
        at = f"{req.fluid_name} at {req.fluid_temperature - 273.15:g} °C"
        sources = known_fluid(req.fluid_name).sources
    for fld in ("bulk_modulus", "density", "discharge_coefficient", "kinematic_viscosity"):
        v = getattr(req.fluid, fld)
        if fld in named and v == named[fld]:
            where = f"requirements environment.fluid: {at} ({sources[fld]})"
        elif v == getattr(default_fluid, fld):
            where = f"default: hydsize.fluid.{fld.upper()} ({FLUID_METADATA[fld]['source']})"
            put("fluid", fld, v, where, default_plausible("fluid", fld))
            continue
        else:
            where = f"requirements fluid.{fld}"
        put("fluid", fld, v, where)
    put("pump", "speed", req.pump_speed, "requirements supply.pump_speed")
    put("pump", "control", float(CONTROL_OPTIONS.index(req.pump_control)),
        "requirements supply.pump_control")
    put("pump", "compensator_setting", req.supply_pressure,
        "requirements supply.pressure (the compensator holds it when pump.control = "
        "\"pressure-compensated\"; the relief is then ≥ 10 % above it)")
    disp = settings.get("pump_displacement")
    if disp is not None:
        put("pump", "displacement", disp,
            "selection setting: q·(1+margin)/n rounded up to 0.1 cm³ (thesis: 9.5 cm³)")
    put("relief_valve", "cracking_pressure", settings.get(
        "relief_cracking_pressure", req.relief_cracking_pressure),
        "requirements supply.relief_cracking_pressure (default: the supply pressure)")
    put("accumulator", "precharge_pressure_abs", s.accumulator_precharge + SEA_LEVEL_PRESSURE,
        "sizing: pre-charge fraction × working pressure, set gauge on the ground (ISA sea "
        "level 101 325 Pa added: absolute) at the charging temperature")
    put("accumulator", "charging_temperature", req.accumulator_charging_temperature,
        "requirements accumulator.charging_temperature (default 20 °C)")
    if req.fluid_name is not None and req.fluid_temperature is not None:
        put("accumulator", "gas_temperature", req.fluid_temperature,
            "requirements environment.fluid_temperature: the gas follows the fluid")
    else:
        put("accumulator", "gas_temperature", req.accumulator_charging_temperature,
            "the charging temperature: the environment names no fluid temperature")
    full_signal = 10.0
    valve = parts.get("servo_valve")
    if valve is not None and _part_value(valve, "nominal_signal") is not None:
        full_signal = float(_part_value(valve, "nominal_signal"))  # type: ignore[arg-type]
    if req.proportional_gain is not None:
        put("controller", "proportional_gain", req.proportional_gain,
            "requirements controller.proportional_gain")
    else:
        put("controller", "proportional_gain", full_signal / req.max_step,
            "thesis §5.1.1 rule: the largest step x_st gives the nominal signal (200 V/m for "
            "50 mm)")
    if req.integral_gain is not None:
        put("controller", "integral_gain", req.integral_gain,
            "requirements controller.integral_gain")
    else:
        put("controller", "integral_gain", THESIS_INTEGRAL_GAIN,
            "thesis §5.1.1: K_i = 0.1 V/(m·s)")

    estimates = {role: estimate_part(p) for role, p in parts.items()}
    for (sec, fld), (role, pfld) in PART_FIELDS.items():
        part = parts.get(role)
        if part is None:
            continue
        v = _part_value(part, pfld)
        if v is not None:
            put(sec, fld, v, f"part {part.id}: {pfld} ({part.field_source(pfld)})")
            continue
        est = estimates[role][0].get((sec, fld))
        if est is not None:
            put(sec, fld, est.value, est.provenance(part.id), est.plausible, est.rule)

    res = parts.get("reservoir")
    if res is not None and res.custom and "initial_fill" in res.specification:
        put("reservoir", "initial_fill", res.specification["initial_fill"],
            f"part {res.id}: specification initial_fill, the level of the simulated state "
            "over the maximum volume (designed to specification, hydsize.sizing_custom)")
    cyl = parts.get("cylinder")
    if cyl is not None and "piston_area" not in values.get("cylinder", {}):
        put("cylinder", "piston_area", s.cylinder_area, "sizing: the chosen cylinder's area")
    if cyl is not None and cyl.flag("double_rod") is False:
        put("cylinder", "area_ratio", cylinder_area(cyl) / cylinder_rod_side_area(cyl),
            f"part {cyl.id}: φ = A_A/A_B, full bore over annulus (bore and rod: "
            f"{cyl.field_source('bore')}; {cyl.field_source('rod')})")
    if req.retraction_force is not None:
        put("load", "retraction", LOAD_RETRACTION_OPPOSED, "requirements load.retraction_force: the load "
            "opposes every move (F_L out, F_R in)")
        put("load", "retraction_force", req.retraction_force,
            "requirements load.retraction_force")
    if cyl is not None and "stroke" not in values.get("cylinder", {}):
        put("cylinder", "stroke", req.stroke, "requirements motion.stroke")

    for key, v in (overrides or {}).items():
        put(key.section, key.field, v, "design file (edited)")

    missing: dict[str, str] = {}
    for sec, fld, _unit, _disp, default, _doc, source in parameter_fields():
        if fld in values.get(sec, {}):
            continue
        if default is None:
            role = next((r for (ss, ff), (r, _) in PART_FIELDS.items() if (ss, ff) == (sec, fld)),
                        sec)
            part = parts.get(role)
            why = estimates[role][1].get((sec, fld)) if role in estimates else None
            missing[f"{sec}.{fld}"] = (
                f"no {role} part is selected" if part is None
                else f"part {part.id} gives no value and no estimation rule applies"
                + (f": {why}" if why else ""))
            continue
        put(sec, fld, default, f"default: {source}", default_plausible(sec, fld))
    circuit = circuit_from_sections(values) if not missing else None
    return Assembled(circuit, values, prov, missing, ranges, estimated)


def verification_limits(req: Requirements, parts: Mapping[str, Part]) -> VerificationLimits:
    """What a simulation of this design is verified against (docs/model.md §5, issue 4).

    Settling time from the requirements; the reservoir's rating; the pump's minimum inlet
    pressure (absolute; the requirements' override first); the cylinder's pressure rating
    for the chamber peaks (maximum operating pressure, else nominal); the lowest known
    pressure rating of the parts on node S (pump, servo valve, accumulator).  A rating no
    part gives leaves its check unknown.
    """

    from hydsize.simulation.result import VerificationLimits

    def value(role: str, *fields: str) -> float | None:
        part = parts.get(role)
        for f in fields:
            v = _part_value(part, f)
            if v is not None:
                return v
        return None

    node_s = [v for v in (value("pump", "max_pressure"), value("servo_valve", "max_pressure"),
                          value("accumulator", "max_pressure")) if v is not None]
    return VerificationLimits(
        settling_time_max=req.settling_time,
        reservoir_pressure_max=value("reservoir", "max_reservoir_pressure"),
        pump_inlet_min_abs=(req.pump_min_inlet_pressure_abs
                            if req.pump_min_inlet_pressure_abs is not None
                            else value("pump", "suction_pressure_min_abs")),
        chamber_pressure_max=value("cylinder", "max_pressure", "rated_pressure"),
        system_pressure_max=min(node_s) if node_s else None,
        hold_time_min=req.accumulator_hold_time,
    )
