"""Read a requirements TOML file into :class:`hydsize.requirements.Requirements`.

Every dimensional value is a string with units (``"50 mm"``, ``"70 bar"``, ``"35 %"``); a
bare number for a dimensional field is rejected as ambiguous.  Unknown or misspelt keys are
errors with the closest known key suggested.  The key table :data:`REQUIREMENT_KEYS` is the
documentation of the file format (docs/requirements.md is checked against it by a test).
"""

from __future__ import annotations

import difflib
import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hydsize import textfile
from hydsize.components._param import choice_index
from hydsize.components.cylinder import CYLINDER_TYPES
from hydsize.components.pump import CONTROL_OPTIONS
from hydsize.errors import InputError, InputWarning, ParameterError
from hydsize.fluid import FLUIDS, Fluid, fluid_properties, kinematic_viscosity, known_fluid
from hydsize.requirements import ROLES, Requirements, Tolerances, requirement_inconsistencies
from hydsize.units import parse_quantity


@dataclass(frozen=True)
class Key:
    """One key of the requirements file.

    ``unit`` is the SI unit the value is converted to ("1" dimensionless, None for text).
    ``low``/``high`` bound the SI value (sanity ranges, inclusive).
    """

    section: str
    name: str
    field: str
    unit: str | None
    required: bool
    doc: str
    example: str
    default: str = ""
    low: float | None = None
    high: float | None = None
    allow_zero: bool = False
    bare_number: bool = False  # dimensionless ratios may be written as plain numbers


REQUIREMENT_KEYS: tuple[Key, ...] = (
    Key("motion", "max_step", "max_step", "m", True,
        "largest position step x_st (4.2); at most half the stroke (steps start at mid-stroke)",
        '"50 mm"', low=1e-4, high=5.0),
    Key("motion", "settling_time", "settling_time", "s", True,
        "settling time t_s to the 2 % band (4.1)", '"1 s"', low=1e-3, high=100.0),
    Key("motion", "stroke", "stroke", "m", True, "minimum cylinder stroke", '"500 mm"',
        low=1e-3, high=10.0),
    Key("motion", "moving_mass", "moving_mass", "kg", True,
        "mass moved by the piston: piston, rod and load", '"13.1 kg"', low=1e-3, high=1e5),
    Key("load", "force", "load_force", "N", True,
        "external load F_L opposing extension (4.4)", '"6880 N"', allow_zero=True, high=1e8),
    Key("load", "retraction_force", "retraction_force", "N", False,
        "load opposing retraction F_R of a differential cylinder (cylinder.type = "
        "\"differential\"): the load then opposes every move, F_L out and F_R in", '"3 kN"',
        default="none: the load F_L opposes extension and aids retraction", allow_zero=True,
        high=1e8),
    Key("load", "viscous_friction", "viscous_friction", "N*s/m", True,
        "viscous friction coefficient B (4.4)", '"1000 N*s/m"', allow_zero=True, high=1e9),
    Key("supply", "pressure", "supply_pressure", "Pa", True,
        "supply pressure p_S, gauge (4.3)", '"70 bar"', low=1e5, high=1e8),
    Key("supply", "pump_speed", "pump_speed", "revolution/s", True,
        "pump shaft speed n", '"1500 rpm"', low=0.1, high=2000.0),
    Key("supply", "flow_margin", "flow_margin", "1", True,
        "pump flow margin over the required flow (4.5)", '"35 %"', allow_zero=True, high=10.0),
    Key("supply", "relief_cracking_pressure", "given_relief_cracking_pressure", "Pa", False,
        "relief valve cracking pressure, gauge", '"70 bar"',
        default="the supply pressure (a fixed-displacement pump's relief valve holds p_S)",
        low=1e5, high=1e8),
    Key("reservoir", "pressure", "reservoir_pressure", "Pa", True,
        "target static reservoir pressure p_T, gauge (3.38)", '"2.8 bar"', low=1e3, high=1e7),
    Key("reservoir", "high_pressure_bore", "reservoir_high_pressure_bore", "m", False,
        "high-pressure piston bore d_S of a bootstrap reservoir designed to specification "
        "(A_S = π/4·d_S², A_T = A_S·p_S/p_T)", '"40 mm"',
        default="49.2 mm: the thesis's Parker 3810041 (A_S = 19 cm²), the only bootstrap "
                "reservoir whose geometry is public", low=2e-3, high=0.5),
    Key("reservoir", "leakage_allowance", "reservoir_leakage_allowance", "m**3", False,
        "fluid a reservoir designed to specification holds for the external leakage between "
        "two servicings", '"0.2 L"', default="10 % of the circuit's fluid outside the "
                                            "reservoir (hydsize choice)",
        allow_zero=True, high=1.0),
    Key("accumulator", "precharge_fraction", "accumulator_precharge_fraction", "1", True,
        "gas pre-charge as a fraction of the working pressure (thesis 0.7…0.9)", '"90 %"',
        low=0.05, high=0.99),
    Key("accumulator", "working_pressure", "accumulator_working_pressure", "Pa", True,
        "accumulator working pressure, gauge", '"75 bar"', low=1e5, high=1e8),
    Key("accumulator", "hold_time", "accumulator_hold_time", "s", False,
        "after a pump loss the accumulator keeps p_S above the pressure that holds the load "
        "for this time (sizes the gas volume; docs/requirements.md)", '"2 s"',
        default="no hold requirement (the gas volume is sized for the motion deficit only)",
        low=1e-3, high=3600.0),
    Key("accumulator", "charging_temperature", "accumulator_charging_temperature", "K", False,
        "gas temperature at which the pre-charge is set (it is absolute there and scales "
        "with the gas temperature)", '"20 degC"', default="20 °C", low=150.0, high=400.0),
    Key("environment", "altitude", "altitude", "m", True,
        "altitude of operation (ISA) for absolute-pressure checks", '"0 m"',
        allow_zero=True, low=-500.0, high=20_000.0),
    Key("environment", "fluid_temperature", "fluid_temperature", "K", False,
        "fluid temperature of the simulation (with environment.fluid)", '"-40 degC"',
        default="40 °C, the ISO 3448 reference temperature", low=150.0, high=600.0),
    Key("pump", "min_inlet_pressure_abs", "pump_min_inlet_pressure_abs", "Pa", False,
        "minimum pump inlet pressure, ABSOLUTE", '"0.8 bar"',
        default="the selected pump's catalogue value", low=1e3, high=1e7),
    Key("fluid", "bulk_modulus", "bulk_modulus", "Pa", False, "effective bulk modulus β",
        '"1.4 GPa"', default="1.4 GPa (hydsize.fluid)", low=1e7, high=1e11),
    Key("fluid", "density", "density", "kg/m**3", False, "fluid density ρ", '"850 kg/m^3"',
        default="850 kg/m³ (hydsize.fluid)", low=100.0, high=3000.0),
    Key("fluid", "discharge_coefficient", "discharge_coefficient", "1", False,
        "orifice discharge coefficient c_d", "0.611", default="π/(π+2) = 0.611 (hydsize.fluid)",
        low=0.05, high=1.0, bare_number=True),
    Key("criteria", "valve_frequency_ratio", "valve_frequency_ratio", "1", False,
        "servo-valve natural frequency over ω_n, at least", "3",
        default="3 (Moog: 90° phase frequency ≥ 3 × load resonance)", low=1.0, high=100.0,
        bare_number=True),
    Key("criteria", "kv_band_factor", "kv_band_factor", "1", False,
        "K_v acceptance band factor f: K_v/f ≤ K_v,cat ≤ f·K_v (4.9)", "2",
        default="2 (thesis, (4.9))", low=1.0, high=100.0, bare_number=True),
    Key("criteria", "hydraulic_frequency_ratio", "hydraulic_frequency_ratio", "1", False,
        "cylinder hydraulic natural frequency ω_h over ω_n, at least", "3",
        default="3 (hydsize: docs/model.md §2 asks ω_h above ω_n; the valve's factor)",
        low=1.0, high=1000.0, bare_number=True),
    Key("criteria", "gain_margin_min_db", "gain_margin_min_db", "1", False,
        "smallest gain margin in dB, loop opened at the controller output (hydsize analyze)",
        "6", default="6 dB (hydsize default, the usual servo rule)", low=0.0, high=60.0,
        allow_zero=True, bare_number=True),
    Key("criteria", "phase_margin_min", "phase_margin_min", "rad", False,
        "smallest phase margin (hydsize analyze)", '"45 deg"',
        default="45° (hydsize default, the usual servo rule)", low=1e-3, high=math.pi),
    Key("criteria", "bandwidth_ratio_min", "bandwidth_ratio_min", "1", False,
        "closed-loop −3 dB bandwidth over ω_n (4.1), at least (hydsize analyze)", "1",
        default="1 (hydsize default: the loop reaches the ω_n the sizing asked for)",
        low=1e-3, high=1000.0, bare_number=True),
    Key("criteria", "hydraulic_mode_tolerance", "hydraulic_mode_tolerance", "1", False,
        "largest relative difference of the linearised cylinder mode from the sizing's ω_h "
        "(hydsize analyze)", "0.2",
        default="0.2 (hydsize default: the sizing's V_t leaves out dead and line volumes)",
        low=1e-4, high=10.0, bare_number=True),
    Key("controller", "proportional_gain", "proportional_gain", "V/m", False,
        "position controller gain K_P (simulation)", '"200 V/m"',
        default="U_nom / x_st, the thesis's rule (200 V/m for 50 mm → 10 V)", low=1e-3, high=1e7),
    Key("controller", "integral_gain", "integral_gain", "V/(m*s)", False,
        "position controller integral gain K_i (simulation)", '"0.1 V/(m*s)"',
        default="0.1 V/(m·s), the thesis's", allow_zero=True, high=1e8),
    Key("cylinder", "area_ratio", "cylinder_area_ratio", "1", False,
        "required area ratio φ = A_A/A_B of a differential cylinder (full bore over annulus), "
        "in (1, 5]", "2", default="chosen with the part (any φ)", low=1.0, high=5.0,
        bare_number=True),
    Key("cylinder", "bore", "cylinder_bore", "m", False,
        "bore D to size with when no cylinder is selected (with cylinder.rod)", '"50 mm"',
        default="the selected cylinder's", low=1e-3, high=2.0),
    Key("cylinder", "rod", "cylinder_rod", "m", False,
        "rod d to size with when no cylinder is selected (with cylinder.bore); smaller than "
        "the bore", '"22 mm"', default="the selected cylinder's", low=1e-3, high=2.0),
    Key("selection", "cylinder_area", "cylinder_area", "m**2", False,
        "effective piston area to size with when no cylinder is selected", '"15.8 cm^2"',
        default="the selected cylinder's area", low=1e-7, high=10.0),
)
#: ``[environment]`` keys that are not a single quantity: the fluid's name and the envelope.
ENVIRONMENT_TEXT_KEYS = ("fluid", "altitude_range", "fluid_temperature_range")
#: Reference temperature of a named fluid without ``fluid_temperature`` [K] (ISO 3448: 40 °C).
DEFAULT_FLUID_TEMPERATURE = 313.15
_PIN_KEYS = {role: f"part id pinned for the {role.replace('_', ' ')} role" for role in ROLES}
_FLUID_FIELDS = ("bulk_modulus", "density", "discharge_coefficient")
_BY_SECTION: dict[str, dict[str, Key]] = {}
for _k in REQUIREMENT_KEYS:
    _BY_SECTION.setdefault(_k.section, {})[_k.name] = _k


#: ``[tolerances]`` keys (robustness runs of ``size --verify``, docs/verify.md): name →
#: (Tolerances field, SI unit, form, doc, default as written).  form "range": a list of two
#: values; "plusminus": one relative value r giving the factors (1 − r, 1 + r).
TOLERANCE_KEYS: dict[str, tuple[str, str, str, str, str]] = {
    "bulk_modulus": ("bulk_modulus", "Pa", "range", "effective bulk modulus β, low and high",
                     '["1.0 GPa", "1.6 GPa"]'),
    "valve_leakage": ("valve_leakage_factor", "1", "range",
                      "factor on the servo valve's internal leakage K_vin, low and high (wear)",
                      "[0.5, 3]"),
    "load": ("load_factor", "1", "plusminus", "± relative change of the load force F_L",
             '"20 %"'),
    "viscous_friction": ("viscous_friction_factor", "1", "plusminus",
                         "± relative change of the viscous friction B", '"50 %"'),
}


def _parse_models(raw: Any, file: str) -> tuple[tuple[str, tuple[float, ...]], ...]:
    """``[tolerances.models]``: "section.field" = [values] of simulation parameters: SI
    numbers, or a choice parameter's option names (stored as their index)."""
    from hydsize.simulation.parameters import choice_field, parameter_fields

    known = {f"{sec}.{fld}": unit for sec, fld, unit, *_ in parameter_fields()}
    if not isinstance(raw, Mapping):
        raise InputError("must be a table", file=file, key="tolerances.models", value=raw,
                         expected='[tolerances.models] "cylinder.friction_model" = '
                                  '["viscous", "polynomial"]')
    out = []
    for name, values in raw.items():
        key = f"tolerances.models.{name}"
        if name not in known:
            raise InputError("unknown simulation parameter", file=file, key=key,
                             expected='"section.field" of docs/simulation.md, e.g. '
                                      '"cylinder.friction_model"',
                             hint=_suggest(name, list(known)))
        sec, _, fld = name.partition(".")
        options = choice_field(sec, fld)
        if options is not None:  # names; the stored index, as earlier files wrote, is read too
            names = ", ".join(f'"{o}"' for o in options)
            try:
                if not isinstance(values, list) or not values:
                    raise ParameterError("not a list")
                picked = tuple(choice_index(options, v, key) for v in values)
            except ParameterError:
                raise InputError("must be a list of option names", file=file, key=key,
                                 value=values, expected=f"some of {names}") from None
            out.append((name, picked))
            continue
        if not isinstance(values, list) or not values or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                for v in values):
            raise InputError("must be a list of numbers (SI)", file=file, key=key, value=values,
                             expected=f"the values of {name} to run, in {known[name]}")
        out.append((name, tuple(float(v) for v in values)))
    return tuple(out)


def known_keys() -> list[str]:
    """Every dotted key a requirements file may hold."""
    keys = [f"{k.section}.{k.name}" for k in REQUIREMENT_KEYS]
    keys += [f"selection.{r}" for r in ROLES]
    keys.append("supply.pump_control")
    keys.append("cylinder.type")
    keys += [f"environment.{k}" for k in ENVIRONMENT_TEXT_KEYS]
    keys += [f"tolerances.{k}" for k in TOLERANCE_KEYS] + ["tolerances.models"]
    return keys


def _parse_tolerances(table: Mapping[str, Any], file: str) -> Tolerances:
    """The ``[tolerances]`` table (see :data:`TOLERANCE_KEYS`) as :class:`Tolerances`."""
    got: dict[str, Any] = {}
    for name, raw in table.items():
        key = f"tolerances.{name}"
        if name == "models":
            got["models"] = _parse_models(raw, file)
            continue
        spec = TOLERANCE_KEYS.get(name)
        if spec is None:
            raise InputError("unknown key", file=file, key=key,
                             expected="one of " + ", ".join(f"tolerances.{k}"
                                                            for k in TOLERANCE_KEYS),
                             hint=_suggest(name, list(TOLERANCE_KEYS)))
        fld, unit, form, doc, example = spec

        def one(v: Any, unit: str = unit, key: str = key, doc: str = doc,
                name: str = name, example: str = example) -> float:
            if unit == "1" and isinstance(v, (int, float)) and not isinstance(v, bool):
                if not math.isfinite(float(v)) or v < 0:
                    raise InputError("not a finite number ≥ 0", file=file, key=key, value=v,
                                     expected=f"{doc}, e.g. {name} = {example}")
                return float(v)
            return parse_quantity(v, unit, file=file, key=key, allow_zero=unit == "1")

        if form == "range":
            if not isinstance(raw, list) or len(raw) != 2:
                raise InputError("must be a list of two values", file=file, key=key,
                                 value=raw, expected=f"{doc}, e.g. {name} = {example}")
            lo, hi = one(raw[0]), one(raw[1])
            if lo > hi:
                raise InputError("low value above the high one", file=file, key=key,
                                 value=raw, expected=f"{doc}, e.g. {name} = {example}")
            got[fld] = (lo, hi)
        else:
            r = one(raw)
            if not r < 1:
                raise InputError("outside the sensible range", file=file, key=key, value=raw,
                                 expected=f"{doc}, below 100 %, e.g. {name} = {example}")
            got[fld] = (1.0 - r, 1.0 + r)
    if "bulk_modulus" in got and got["bulk_modulus"][0] < 1e7:
        raise InputError("outside the sensible range", file=file, key="tolerances.bulk_modulus",
                         value=table.get("bulk_modulus"), expected="β above 0.01 GPa")
    return Tolerances(**got)


def _suggest(name: str, options: list[str]) -> str | None:
    close = difflib.get_close_matches(name, options, n=1, cutoff=0.5)
    return f"Did you mean {close[0]!r}?" if close else None


def read_toml(path: Path) -> dict[str, Any]:
    """Read a TOML file; a missing file, non-UTF-8 text (the byte, line and column named) or a
    syntax error is an :class:`InputError` (:func:`hydsize.textfile.read_toml`)."""
    return textfile.read_toml(path)


#: Keys an earlier hydsize read under another name: (section, old name) → new name.  A file
#: with the old name is read as the new one, with an :class:`InputWarning` saying so; both
#: at once are bad input (one value, two spellings).
RENAMED_KEYS: dict[tuple[str, str], str] = {
    ("supply", "relief_setting"): "relief_cracking_pressure",  # issue 22: one name per quantity
}


def current_tables(data: Mapping[str, Any], *, file: str = "<requirements>",
                   warn: bool = True) -> dict[str, Any]:
    """``data`` with every key of :data:`RENAMED_KEYS` under its current name (a copy).

    Warns once per renamed key (:class:`hydsize.errors.InputWarning`) unless ``warn`` is
    False.

    Raises
    ------
    InputError
        A table holding a key under both its old and its new name.
    """
    out = {sec: dict(t) if isinstance(t, Mapping) else t for sec, t in data.items()}
    for (sec, old), new in RENAMED_KEYS.items():
        table = out.get(sec)
        if not isinstance(table, dict) or old not in table:
            continue
        if new in table:
            raise InputError("the same value under its old and its new name", file=file,
                             key=f"{sec}.{old}", value=table[old],
                             expected=f"only {sec}.{new}, its current name")
        table[new] = table.pop(old)
        if warn:
            warnings.warn(InputWarning(
                f"{file}: {sec}.{old} is now called {sec}.{new}; read as {sec}.{new} = "
                f"{table[new]!r} (rename it in the file)"), stacklevel=2)
    return out


def parse_requirements(data: Mapping[str, Any], *, file: str = "<requirements>") -> Requirements:
    """Build :class:`Requirements` from parsed TOML ``data`` (see :data:`REQUIREMENT_KEYS`;
    a key an earlier version named otherwise is read under its current name,
    :func:`current_tables`)."""
    data = current_tables(data, file=file)
    sections = sorted(set(_BY_SECTION) | {"selection", "tolerances"})
    values: dict[str, Any] = {}
    fluid: dict[str, float] = {}
    pins: dict[str, str] = {}
    for sec_name, table in data.items():
        if sec_name not in sections:
            raise InputError(
                "unknown section", file=file, key=f"[{sec_name}]",
                expected="one of " + ", ".join(f"[{s}]" for s in sections),
                hint=_suggest(sec_name, sections),
            )
        if not isinstance(table, Mapping):
            raise InputError("must be a table", file=file, key=sec_name, value=table,
                             expected=f"a [{sec_name}] table")
        if sec_name == "tolerances":
            values["tolerances"] = _parse_tolerances(table, file)
            continue
        section_keys = _BY_SECTION.get(sec_name, {})
        allowed = list(section_keys) + (list(ROLES) if sec_name == "selection" else []) \
            + (["pump_control"] if sec_name == "supply" else []) \
            + (["type"] if sec_name == "cylinder" else []) \
            + (list(ENVIRONMENT_TEXT_KEYS) if sec_name == "environment" else [])
        for key_name, raw in table.items():
            dotted = f"{sec_name}.{key_name}"
            if (sec_name, key_name) == ("supply", "pump_control"):
                if raw not in CONTROL_OPTIONS:
                    raise InputError("unknown pump control", file=file, key=dotted, value=raw,
                                     expected="one of " + ", ".join(f'"{c}"'
                                                                    for c in CONTROL_OPTIONS))
                values["pump_control"] = raw
                continue
            if (sec_name, key_name) == ("cylinder", "type"):
                if raw not in CYLINDER_TYPES:
                    raise InputError("unknown cylinder type", file=file, key=dotted, value=raw,
                                     expected="one of " + ", ".join(f'"{c}"'
                                                                    for c in CYLINDER_TYPES))
                values["cylinder_type"] = raw
                continue
            if sec_name == "environment" and key_name in ENVIRONMENT_TEXT_KEYS:
                values.update(_environment_value(key_name, raw, file=file, key=dotted))
                continue
            if sec_name == "selection" and key_name in ROLES:
                if not isinstance(raw, str) or not raw.strip():
                    raise InputError("a pinned part must be a part id", file=file, key=dotted,
                                     value=raw, expected='a catalogue id such as "moog-760c262a"')
                pins[key_name] = raw.strip()
                continue
            key = section_keys.get(key_name)
            if key is None:
                raise InputError(
                    "unknown key", file=file, key=dotted,
                    expected="one of " + ", ".join(f"{sec_name}.{a}" for a in allowed),
                    hint=_suggest(key_name, allowed),
                )
            v = _parse_value(key, raw, file=file, key=dotted)
            if key.section == "fluid":
                fluid[key.field] = v
            else:
                values[key.field] = v
    for key in REQUIREMENT_KEYS:
        if key.required and key.field not in values:
            sec = data.get(key.section)
            raise InputError(
                "missing key" if isinstance(sec, Mapping) else f"missing section [{key.section}]",
                file=file, key=f"{key.section}.{key.name}",
                expected=f"{key.doc}, e.g. {key.name} = {key.example}",
            )
    _check_cylinder(values, data, file)
    _check_fluid_data(values, file)
    if values.get("fluid_name") is not None:
        # the named fluid at its temperature, for the sizing as for the simulation; an
        # explicit [fluid] value wins
        named = fluid_properties(values["fluid_name"], values["fluid_temperature"])
        fluid = {**named, **fluid}
    if values.get("accumulator_hold_time") is not None and values["load_force"] == 0.0:
        raise InputError(
            "a hold time without a load to hold", file=file, key="accumulator.hold_time",
            value=data["accumulator"]["hold_time"],
            expected="a non-zero load.force (the hold requirement keeps p_S above F_L/A), or "
                     "no accumulator.hold_time")
    try:
        req = Requirements(**values, pins=pins, fluid=Fluid(**fluid))
    except ParameterError as exc:
        raise InputError(str(exc), file=file) from None
    broken = requirement_inconsistencies(req)
    if broken:
        first = broken[0]
        more = "; ".join(f"{b.key}: {b.rule}" for b in broken[1:])
        raise InputError(first.rule, file=file, key=first.key, value=first.value,
                         expected=first.expected,
                         hint=f"Also inconsistent: {more}" if more else None)
    return req


def _check_cylinder(values: dict[str, Any], data: Mapping[str, Any], file: str) -> None:
    """The ``[cylinder]`` keys and ``load.retraction_force`` agree with the cylinder type."""
    differential = values.get("cylinder_type") == CYLINDER_TYPES[1]
    for fld, key in (("cylinder_area_ratio", "cylinder.area_ratio"),
                     ("retraction_force", "load.retraction_force")):
        if fld in values and not differential:
            sec, name = key.split(".")
            raise InputError(
                "applies only to a differential cylinder", file=file, key=key,
                value=data[sec][name],
                expected='cylinder.type = "differential" with it, or no ' + key
                         + (" (a double-rod cylinder's areas are equal: φ = 1)"
                            if name == "area_ratio" else
                            " (a double-rod cylinder's load opposes extension, load.force)"))
    phi = values.get("cylinder_area_ratio")
    if phi is not None and not phi > 1.0:
        raise InputError("outside the sensible range", file=file, key="cylinder.area_ratio",
                         value=data["cylinder"]["area_ratio"],
                         expected="an area ratio φ = A_A/A_B in (1, 5]: a differential "
                                  "cylinder's full bore is larger than its annulus")
    bore, rod = values.get("cylinder_bore"), values.get("cylinder_rod")
    if (bore is None) != (rod is None):
        missing = "cylinder.rod" if rod is None else "cylinder.bore"
        raise InputError("missing key", file=file, key=missing,
                         expected="cylinder.bore and cylinder.rod are given together, e.g. "
                                  'bore = "50 mm", rod = "22 mm"')
    if bore is not None and rod is not None:
        if rod >= bore:
            raise InputError("the rod is not smaller than the bore", file=file,
                             key="cylinder.rod", value=data["cylinder"]["rod"],
                             expected=f"a rod smaller than cylinder.bore = "
                                      f"{data['cylinder']['bore']}")
        if phi is not None and differential:
            got = bore**2 / (bore**2 - rod**2)
            if abs(got / phi - 1.0) > 0.01:  # bore and rod written to 3 figures
                raise InputError(
                    "the area ratio disagrees with the bore and rod", file=file,
                    key="cylinder.area_ratio", value=data["cylinder"]["area_ratio"],
                    expected=f"bore²/(bore² − rod²) = {got:.4g}, or no cylinder.area_ratio")


def _environment_value(name: str, raw: Any, *, file: str, key: str) -> dict[str, Any]:
    if name == "fluid":
        if not isinstance(raw, str):
            raise InputError("not a fluid name", file=file, key=key, value=raw,
                             expected="one of " + ", ".join(f'"{f}"' for f in FLUIDS))
        try:
            return {"fluid_name": known_fluid(raw, key=key).name}
        except ParameterError:
            raise InputError("unknown fluid (or a fluid without data)", file=file, key=key,
                             value=raw, expected="one of " + ", ".join(
                                 f'"{f}"' for f in FLUIDS)) from None
    unit, fld = ("m", "altitude_range") if name == "altitude_range" else \
        ("K", "fluid_temperature_range")
    example = '["0 m", "10000 m"]' if unit == "m" else '["-40 degC", "100 degC"]'
    if not isinstance(raw, list) or len(raw) != 2:
        raise InputError("not a [lowest, highest] pair", file=file, key=key, value=raw,
                         expected=f"two quantities, e.g. {name} = {example}")
    spec = next(k for k in REQUIREMENT_KEYS if k.section == "environment"
                and k.name == ("altitude" if unit == "m" else "fluid_temperature"))
    lo, hi = (_parse_value(spec, v, file=file, key=key) for v in raw)
    if lo > hi:
        raise InputError("the range is reversed", file=file, key=key, value=raw,
                         expected="[lowest, highest]")
    return {fld: (lo, hi)}


def _check_fluid_data(values: dict[str, Any], file: str) -> None:
    """A named fluid must have data at its temperature and across the envelope."""
    name = values.get("fluid_name")
    if name is None:
        for k in ("fluid_temperature", "fluid_temperature_range"):
            if k in values:
                raise InputError("a fluid temperature needs a named fluid", file=file,
                                 key=f"environment.{k}",
                                 expected="environment.fluid = one of " + ", ".join(
                                     f'"{f}"' for f in FLUIDS))
        return
    values.setdefault("fluid_temperature", DEFAULT_FLUID_TEMPERATURE)
    temps = [("environment.fluid_temperature", values["fluid_temperature"])]
    temps += [("environment.fluid_temperature_range", t)
              for t in values.get("fluid_temperature_range", ())]
    for key, t in temps:
        try:
            kinematic_viscosity(name, t, key=key)
        except ParameterError as exc:
            raise InputError(str(exc).removeprefix(key + " = "), file=file, key=key) from None


def _parse_value(spec: Key, raw: Any, *, file: str, key: str) -> float:
    if spec.bare_number and isinstance(raw, (int, float)) and not isinstance(raw, bool):
        v = float(raw)
        if not math.isfinite(v):
            raise InputError("not a finite number", file=file, key=key, value=raw,
                             expected="a finite number")
    else:
        assert spec.unit is not None
        v = parse_quantity(raw, spec.unit, file=file, key=key, allow_zero=spec.allow_zero,
                           allow_negative=spec.low is not None and spec.low < 0)
    if (spec.low is not None and v < spec.low) or (spec.high is not None and v > spec.high):
        lo = "-inf" if spec.low is None else f"{spec.low:g}"
        hi = "inf" if spec.high is None else f"{spec.high:g}"
        raise InputError(
            "outside the sensible range", file=file, key=key, value=raw,
            expected=f"{spec.doc}, between {lo} and {hi} {spec.unit}",
        )
    return v


def load_requirements(path: Path) -> Requirements:
    """Read and validate a requirements TOML file."""
    return parse_requirements(read_toml(path), file=str(path))


def write_requirements(path: Path, tables: Mapping[str, Any]) -> None:
    """Write requirement tables as a TOML file, atomically (the old file or the whole new one)."""
    import tomli_w

    from hydsize.atomic import write_text_atomic

    write_text_atomic(path, tomli_w.dumps(dict(tables)))
