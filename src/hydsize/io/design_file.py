"""Design files: a self-contained record of one design, written by ``hydsize size -o``.

Layout (TOML; every value with units is a string with units, pressures gauge)::

    [design]            schema_version, generator, requirements source, verdict, unmet roles
    [requirements.*]    the requirements as given (re-read on every use; a key an earlier
                        version named otherwise under its current name)
    [sizing]            the sizing results (docs/model.md §2); ``hydsize check`` recomputes them
    [settings]          what the selection set: pump displacement, relief setting, ...
    [parts.<role>]      each part with its catalogue data copied in, and its source
    [simulation.<sec>]  every simulation parameter (docs/model.md §3.9), editable
    [provenance.<sec>]  where each simulation parameter came from
    [assumptions.<sec>] the plausible range of every assumed or estimated parameter,
                        ``field = {low = "…", high = "…", reason = "…"}`` (the assumption
                        ledger, ``hydsize simulate --assumptions``; docs/simulation.md)
    [verification]      optional: what ``hydsize size --verify`` simulated (docs/verify.md)

A user may edit any value; ``hydsize simulate`` reads only this file.  A file of schema
version 1 (before the relief valve's cracking pressure had one name) is read as version 2
with its ``relief_setting`` keys under their current name, ``relief_cracking_pressure``, and
a warning (:func:`parse_design`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomli_w

from hydsize import __version__
from hydsize.atmosphere import SEA_LEVEL_PRESSURE
from hydsize.atomic import write_text_atomic
from hydsize.catalog.estimate import estimate_part, rule_of
from hydsize.catalog.schema import Part, parse_part
from hydsize.catalog.select import SETTINGS_UNITS, DesignSelection, evaluate_parts
from hydsize.components._param import PlausibleRange
from hydsize.components.pump import CONTROL_OPTIONS
from hydsize.design import Assembled, missing_parameters_error
from hydsize.errors import DesignError, HydsizeError, InputError, InputWarning
from hydsize.io.requirements_file import current_tables, parse_requirements, read_toml
from hydsize.requirements import ROLES, Requirements
from hydsize.simulation.parameters import (
    DATASHEET_KEY,
    CircuitParameters,
    ParameterKey,
    assumed_parameters,
    choice_field,
    choice_label,
    circuit_from_sections,
    parameter_fields,
)
from hydsize.sizing import SIZING_MAY_BE_ZERO, SIZING_SIGNED, SIZING_UNITS
from hydsize.units import parse_quantity, to_unit

SCHEMA_VERSION = 2
#: Keys of ``[sizing]`` and ``[settings]`` renamed since schema version 1: old → new.
_RENAMED_SINCE_1 = {"relief_setting": "relief_cracking_pressure"}
TOP_LEVEL = ("design", "requirements", "sizing", "settings", "parts", "simulation", "provenance",
             "assumptions", "verification")
#: Keys of one ``[assumptions.<sec>]`` entry.
RANGE_KEYS = ("low", "high", "reason")
#: Significant digits of the computed values a design file stores in ``[sizing]`` and
#: ``[settings]`` (issue 20: no float noise such as ``0.11099999999999999 m/s``; values
#: copied from a catalogue or the requirements keep the digits they were given).
STORED_DIGITS = 7
#: Relative tolerance of a stored sizing value against the recomputed one: the rounding to
#: :data:`STORED_DIGITS` digits (at most 5e-7) and no more.
SIZING_TOLERANCE = 1e-6
#: ``[settings]`` that follow from the requirements alone (checked like ``[sizing]``).
DERIVED_SETTINGS = ("relief_cracking_pressure", "accumulator_precharge")


def _si_string(value: float, unit: str) -> str:
    """A computed SI value as stored: :data:`STORED_DIGITS` significant digits."""
    number = f"{float(value):.{STORED_DIGITS}g}"
    return number if unit == "1" else f"{number} {unit}"


def _display_string(value: float, unit: str, display: str) -> str | float:
    if display == "1" or unit == "1":
        return float(value)
    v = to_unit(value, unit, display)
    return f"{v:.12g} {display}"


def design_document(
    *,
    requirements_raw: Mapping[str, Any],
    requirements_source: str,
    selection: DesignSelection,
    parts: Mapping[str, Part],
    unmet: list[str],
    assembled: Assembled,
) -> dict[str, Any]:
    """The TOML document of a design (a plain dict for tomli-w)."""
    fields = {(s, f): (u, d) for s, f, u, d, *_ in parameter_fields()}
    simulation: dict[str, dict[str, Any]] = {}
    for sec, values in assembled.sections.items():
        simulation[sec] = {
            f: choice_label(sec, f, v) if choice_field(sec, f) else
            _display_string(v, *fields[(sec, f)]) for f, v in values.items()
        }
    failures = [f"{role}.{c.name}" for role, c in selection.failures()]
    for role in unmet:
        ev = next(e for e in selection.roles[role].candidates if e.part.id == parts[role].id)
        failures += [f"{role}.{c.name}" for c in ev.failed]
    return {
        "design": {
            "schema_version": SCHEMA_VERSION,
            "generator": f"hydsize {__version__}",
            "requirements_source": requirements_source,
            "selection_passed": bool(selection.passed),
            "failed_criteria": failures,
            "unmet_roles": list(unmet),
            "missing_simulation_parameters": dict(assembled.missing),
            "notes": list(selection.notes) + [
                f"{role}: no catalogue part meets every criterion; the closest candidate "
                f"{parts[role].id} is written so the design stays complete" for role in unmet
            ],
        },
        "requirements": current_tables(requirements_raw, warn=False),
        "sizing": {k: _si_string(v, SIZING_UNITS[k]) for k, v in selection.sizing.as_dict().items()},
        "settings": {k: _si_string(v, SETTINGS_UNITS[k]) for k, v in selection.settings.items()},
        "parts": {role: parts[role].to_table() | {"role": role} for role in ROLES if role in parts},
        "simulation": simulation,
        "provenance": assembled.provenance,
        "assumptions": {
            sec: {f: {"low": _display_string(r.low, *fields[(sec, f)]),
                      "high": _display_string(r.high, *fields[(sec, f)]), "reason": r.reason}
                  for f, r in rs.items()}
            for sec, rs in assembled.ranges.items() if rs},
    }


def write_design(path: Path, document: Mapping[str, Any]) -> None:
    """Write a design file atomically (the old file or the whole new one, never half)."""
    write_text_atomic(path, tomli_w.dumps(dict(document)))


@dataclass(frozen=True)
class LoadedDesign:
    """A design file read back and validated."""

    file: str
    requirements: Requirements
    requirements_raw: dict[str, Any]
    sizing: dict[str, float]
    settings: dict[str, float]
    parts: dict[str, Part]
    simulation: dict[str, dict[str, Any]]  #: SI floats; choice names; data-sheet SI pairs
    header: dict[str, Any]
    #: the ``[verification]`` table as written by ``size --verify`` (empty when absent)
    verification: dict[str, Any] = field(default_factory=dict)
    #: the plausible range of every ``[simulation]`` value the provenance marks ESTIMATED
    #: (recomputed from the part's data by the same rule), by parameter
    estimated: dict[ParameterKey, PlausibleRange] = field(default_factory=dict)
    #: ``[assumptions]``: the plausible range (SI) of every assumed parameter, by parameter
    assumptions: dict[ParameterKey, PlausibleRange] = field(default_factory=dict)

    def circuit(self) -> CircuitParameters:
        """The simulation parameters (docs/model.md §3.9) of ``[simulation.*]``.

        Raises
        ------
        InputError
            Naming ``simulation.<section>.<key>`` for a missing, unknown or non-physical
            parameter; parameters the design itself lists as missing are named all at once,
            with the reason recorded when the design was written.
        """
        listed = self.header.get("missing_simulation_parameters", {})
        absent = {key: str(listed[key]) for key in listed
                  if key.partition(".")[2] not in self.simulation.get(key.partition(".")[0], {})}
        if absent:
            raise missing_parameters_error(absent, file=self.file)
        try:
            return circuit_from_sections(self.simulation, file=self.file)
        except InputError:
            raise
        except HydsizeError as exc:
            raise DesignError(str(exc), file=self.file, key="simulation") from None


def _table(doc: Mapping[str, Any], key: str, file: str) -> dict[str, Any]:
    v = doc.get(key)
    if not isinstance(v, Mapping):
        raise DesignError(f"missing [{key}] table" if v is None else "must be a table",
                          file=file, key=key, hint="Write the design with hydsize size -o")
    return dict(v)


def parse_design(doc: Mapping[str, Any], *, file: str) -> LoadedDesign:
    """Validate a parsed design document; every error names file › table › key."""
    for key in doc:
        if key not in TOP_LEVEL:
            raise DesignError("unknown table", file=file, key=key,
                              expected="one of " + ", ".join(TOP_LEVEL))
    header = _table(doc, "design", file)
    if header.get("schema_version") == 1:
        doc = _from_schema_1(doc, file)
    elif header.get("schema_version") != SCHEMA_VERSION:
        raise DesignError("unsupported schema_version", file=file, key="design.schema_version",
                          value=header.get("schema_version"),
                          expected=f"{SCHEMA_VERSION} (or 1, which is read and converted)")
    req_raw = _table(doc, "requirements", file)
    req = parse_requirements(req_raw, file=f"{file} › requirements")
    sizing = _si_table(doc, "sizing", SIZING_UNITS, file)
    settings = _si_table(doc, "settings", SETTINGS_UNITS, file)
    parts: dict[str, Part] = {}
    for role, table in _table(doc, "parts", file).items():
        if role not in ROLES:
            raise DesignError("unknown role", file=file, key=f"parts.{role}",
                              expected="one of " + ", ".join(ROLES))
        if not isinstance(table, Mapping):
            raise DesignError("must be a table", file=file, key=f"parts.{role}")
        if table.get("role", role) != role:
            raise DesignError(f"the part under [parts.{role}] says role = {table.get('role')!r}",
                              file=file, key=f"parts.{role}.role", value=table.get("role"),
                              expected=repr(role))
        parts[role] = parse_part(table, role=role, file=file, where=f"parts.{role}")
    units = {(s, f): u for s, f, u, *_ in parameter_fields()}
    simulation: dict[str, dict[str, Any]] = {}
    for sec, table in _table(doc, "simulation", file).items():
        if not isinstance(table, Mapping):
            raise DesignError("must be a table", file=file, key=f"simulation.{sec}")
        simulation[sec] = {}
        for k, v in table.items():
            if (sec, k) == DATASHEET_KEY:
                simulation[sec][k] = _datasheet_points(v, file, f"simulation.{sec}.{k}")
                continue
            if choice_field(sec, k) and isinstance(v, str):
                simulation[sec][k] = v  # circuit_from_sections checks the option name
                continue
            unit = units.get((sec, k))
            if unit is None:
                simulation[sec][k] = math.nan  # circuit_from_sections names the unknown key
                continue
            simulation[sec][k] = _parse(v, unit, file, f"simulation.{sec}.{k}", physical=True)
    verification = doc.get("verification", {})
    if not isinstance(verification, Mapping):
        raise DesignError("must be a table", file=file, key="verification")
    estimated = estimated_ranges(doc.get("provenance", {}), parts, simulation, file)
    assumptions = _assumptions(doc.get("assumptions", {}), units, file)
    loaded = LoadedDesign(file, req, req_raw, sizing, settings, parts, simulation, header,
                          dict(verification), estimated, assumptions)
    check_consistency(loaded)
    check_derived_simulation(loaded, doc.get("provenance"))
    if not header.get("missing_simulation_parameters"):
        circuit = loaded.circuit()  # validate the simulation tables when the design claims them
        assumed_parameters(circuit, assumptions, file=file)  # each range holds its nominal
    return loaded


#: Relative slack of the plausible-range check of an estimate read back from a file.
ESTIMATE_READBACK = 1e-9


def _shown(value: float, unit: str, display: str) -> str:
    return f"{to_unit(value, unit, display):.6g} {display}"


def estimated_ranges(provenance: Any, parts: Mapping[str, Part],
                     simulation: Mapping[str, Mapping[str, Any]],
                     file: str) -> dict[ParameterKey, PlausibleRange]:
    """The plausible ranges of the ``[simulation]`` values whose ``[provenance]`` says
    ESTIMATED, recomputed from the part by the same rule (:mod:`hydsize.catalog.estimate`).

    A value edited outside its range is refused: the estimate's range is what the design's
    robustness runs covered.  A value from a data sheet is no estimate: its provenance
    must then say where it comes from.

    Raises
    ------
    DesignError
        Naming ``simulation.<section>.<field>``, the value and the range.
    """
    out: dict[ParameterKey, PlausibleRange] = {}
    if not isinstance(provenance, Mapping):
        return out
    display = {(sec, f): (u, d) for sec, f, u, d, *_ in parameter_fields()}
    for sec, table in provenance.items():
        part = parts.get(sec)
        if not isinstance(table, Mapping) or part is None:
            continue
        estimates = estimate_part(part)[0]
        for fld, text in table.items():
            if not isinstance(text, str) or rule_of(text) is None:
                continue
            est = estimates.get((sec, fld))
            value = simulation.get(sec, {}).get(fld)
            if est is None or not isinstance(value, float):
                continue
            rng = est.plausible
            # the file stores 12 significant figures: a bound read back may move by 1e-12
            if not rng.low * (1 - ESTIMATE_READBACK) <= value <= rng.high * (1 + ESTIMATE_READBACK):
                unit, disp = display[(sec, fld)]
                raise DesignError(
                    "an estimated parameter outside its plausible range", file=file,
                    key=f"simulation.{sec}.{fld}", value=_shown(value, unit, disp),
                    expected=f"{_shown(rng.low, unit, disp)} … {_shown(rng.high, unit, disp)}, "
                             f"the plausible range of the estimate ({est.rule}: {est.how})",
                    hint=f"If the value is a data-sheet value, write its source into "
                         f"[provenance.{sec}] {fld} (it is then no longer an estimate); "
                         "otherwise keep it within the range")
            out[ParameterKey(sec, fld)] = rng
    return out


def _assumptions(table: Any, units: Mapping[tuple[str, str], str],
                 file: str) -> dict[ParameterKey, PlausibleRange]:
    """``[assumptions.<sec>] field = {low = "…", high = "…", reason = "…"}`` → SI ranges;
    every error names ``assumptions.<sec>.<field>``."""
    if not isinstance(table, Mapping):
        raise DesignError("must be a table", file=file, key="assumptions")
    out: dict[ParameterKey, PlausibleRange] = {}
    for sec, fields in table.items():
        if not isinstance(fields, Mapping):
            raise DesignError("must be a table", file=file, key=f"assumptions.{sec}")
        for fld, entry in fields.items():
            key = f"assumptions.{sec}.{fld}"
            unit = units.get((sec, fld))
            if unit is None:
                raise DesignError("unknown parameter", file=file, key=key,
                                  expected="a parameter of a [simulation.<section>] table")
            if not isinstance(entry, Mapping) or set(entry) != set(RANGE_KEYS):
                raise DesignError("not a range", file=file, key=key, value=entry,
                                  expected='{low = "…", high = "…", reason = "why"}')
            lo = _parse(entry["low"], unit, file, key + ".low", physical=True)
            hi = _parse(entry["high"], unit, file, key + ".high", physical=True)
            reason = entry["reason"]
            if not isinstance(reason, str) or not reason.strip():
                raise DesignError("a range needs its reason", file=file, key=key + ".reason",
                                  value=reason, expected="the source or rule of the range")
            if lo > hi:
                raise DesignError("the range is reversed", file=file, key=key,
                                  value=[entry["low"], entry["high"]], expected="low ≤ high")
            out[ParameterKey(str(sec), str(fld))] = PlausibleRange(lo, hi, reason)
    return out


def check_consistency(design: LoadedDesign) -> None:
    """The one consistency rule of every command that reads a design (check, simulate, ...).

    * Each part pinned in ``[requirements.selection]`` is the part under ``[parts.<role>]``.
    * The stored ``[sizing]`` follows from ``[requirements]`` and the cylinder (relative
      tolerance :data:`SIZING_TOLERANCE`): a design whose requirements or sizing were
      edited so that they no longer agree is refused, not used with its old values.
    * So do the ``[settings]`` the requirements alone fix (:data:`DERIVED_SETTINGS`: the
      relief setting and the accumulator pre-charge); the pump's displacement setting is
      the design's own (``hydsize check`` verifies it).

    Raises
    ------
    DesignError
        Naming the file, the key, the stored and the expected value.
    """
    for role, pid in design.requirements.pins.items():
        part = design.parts.get(role)
        if part is not None and pid not in (part.id, part.family):
            raise DesignError(
                f"the requirements pin {pid!r} but [parts.{role}] is {part.id!r}",
                file=design.file, key=f"requirements.selection.{role}", value=pid,
                expected=repr(part.id),
                hint="Edit the requirements and re-run hydsize size -o")
    sel = evaluate_parts(design.requirements, design.parts, design.settings)
    fresh = sel.sizing.as_dict()
    for key, stored in design.sizing.items():
        new = fresh[key]
        if not math.isclose(stored, new, rel_tol=SIZING_TOLERANCE, abs_tol=1e-300):
            raise DesignError(
                "the stored sizing does not follow from the design's requirements and cylinder",
                file=design.file, key=f"sizing.{key}",
                value=f"{stored!r} {SIZING_UNITS[key]}",
                expected=f"{new!r} {SIZING_UNITS[key]} (recomputed)",
                hint="Edit [requirements] (not [sizing]) and re-run hydsize size -o",
            )
    for key in DERIVED_SETTINGS:
        given, derived = design.settings.get(key), sel.settings.get(key)
        if given is not None and derived is not None and not math.isclose(
                given, derived, rel_tol=SIZING_TOLERANCE, abs_tol=1e-300):
            raise DesignError(
                "the stored setting does not follow from the design's requirements",
                file=design.file, key=f"settings.{key}",
                value=f"{given!r} {SETTINGS_UNITS[key]}",
                expected=f"{derived!r} {SETTINGS_UNITS[key]} (recomputed)",
                hint="Edit [requirements] (not [settings]) and re-run hydsize size -o",
            )


@dataclass(frozen=True)
class DerivedValue:
    """A ``[simulation.*]`` value that ``hydsize size`` derives from the requirements (or a
    setting that follows from them; :func:`hydsize.design.assemble_circuit`)."""

    section: str
    name: str
    #: Where the value comes from, as a user finds it in the file.
    source: str
    #: The beginnings of the provenance entries ``hydsize size`` writes for it.
    provenance: tuple[str, ...]


#: Every derived pair (docs/design.md, "Values derived from the requirements").
DERIVED_SIMULATION: tuple[DerivedValue, ...] = (
    DerivedValue("load", "altitude", "requirements.environment.altitude", ("requirements",)),
    DerivedValue("load", "external_force", "requirements.load.force", ("requirements",)),
    DerivedValue("cylinder", "moving_mass", "requirements.motion.moving_mass",
                 ("requirements",)),
    DerivedValue("cylinder", "viscous_friction", "requirements.load.viscous_friction",
                 ("requirements",)),
    DerivedValue("cylinder", "stroke", "requirements.motion.stroke",
                 ("requirements motion.stroke",)),
    DerivedValue("pump", "speed", "requirements.supply.pump_speed", ("requirements",)),
    DerivedValue("pump", "control", "requirements.supply.pump_control", ("requirements",)),
    DerivedValue("pump", "compensator_setting", "requirements.supply.pressure",
                 ("requirements",)),
    DerivedValue("pump", "displacement", "settings.pump_displacement", ("selection setting",)),
    DerivedValue("relief_valve", "cracking_pressure", "settings.relief_cracking_pressure",
                 ("relief setting",)),
    DerivedValue("controller", "proportional_gain", "requirements.controller.proportional_gain",
                 ("requirements",)),
    DerivedValue("controller", "integral_gain", "requirements.controller.integral_gain",
                 ("requirements",)),
    *(DerivedValue("fluid", f, f"requirements.fluid.{f}", ("requirements", "default"))
      for f in ("bulk_modulus", "density", "discharge_coefficient", "kinematic_viscosity")),
    # the pre-charge set gauge on the ground: + the ISA sea-level pressure (design.py)
    DerivedValue("accumulator", "precharge_pressure_abs", "settings.accumulator_precharge",
                 ("sizing",)),
    DerivedValue("accumulator", "charging_temperature",
                 "requirements.accumulator.charging_temperature", ("requirements",)),
    DerivedValue("accumulator", "gas_temperature",
                 "requirements.environment.fluid_temperature",
                 ("requirements", "the charging temperature")),
)


def _derived_value(d: DerivedValue, design: LoadedDesign) -> tuple[float | None, str]:
    """The value ``d`` should have by the design's requirements and settings, and its source
    as named in messages (None when the requirements do not set it)."""
    req = design.requirements
    raw = design.requirements_raw
    if d.section == "fluid":  # only what the requirements state (not the defaults)
        source = d.source
        named = (req.fluid_name is not None and req.fluid_temperature is not None
                 and d.name in ("bulk_modulus", "density", "kinematic_viscosity"))
        if named:
            assert req.fluid_temperature is not None
            source = (f"requirements.environment.fluid = {req.fluid_name!r} at "
                      f"fluid_temperature = {req.fluid_temperature - 273.15:g} °C")
        fluid_table = raw.get("fluid", {})
        if not named and not (isinstance(fluid_table, Mapping) and d.name in fluid_table):
            return None, source
        return float(getattr(req.fluid, d.name)), source
    if d.section == "pump" and d.name == "control":
        supply = raw.get("supply", {})
        if not (isinstance(supply, Mapping) and "pump_control" in supply):
            return None, d.source  # not stated: the design's own choice
        return float(CONTROL_OPTIONS.index(req.pump_control)), d.source
    if d.section == "accumulator" and d.name == "gas_temperature":
        if req.fluid_name is not None and req.fluid_temperature is not None:
            return float(req.fluid_temperature), d.source  # the gas follows the fluid
        return (float(req.accumulator_charging_temperature),
                "requirements.accumulator.charging_temperature (no fluid temperature named)")
    if d.source.startswith("settings."):
        key = d.source.removeprefix("settings.")
        if key == "relief_cracking_pressure" and DATASHEET_KEY[1] in design.simulation.get(
                DATASHEET_KEY[0], {}):
            return None, d.source  # the data-sheet fit sets the cracking pressure
        value = design.settings.get(key)
        if d.name == "precharge_pressure_abs" and value is not None:
            return value + SEA_LEVEL_PRESSURE, f"{d.source} + the ISA sea-level pressure"
        return value, d.source
    attr = {"altitude": "altitude", "external_force": "load_force",
            "moving_mass": "moving_mass", "viscous_friction": "viscous_friction",
            "stroke": "stroke", "speed": "pump_speed", "compensator_setting": "supply_pressure",
            "proportional_gain": "proportional_gain", "integral_gain": "integral_gain",
            "charging_temperature": "accumulator_charging_temperature"}[d.name]
    value = getattr(req, attr)
    return (None if value is None else float(value)), d.source


def _shown_setting(v: float, options: tuple[str, ...] | None, unit: str, display: str) -> str:
    if options is not None:
        i = int(v)
        return f'"{options[i]}"' if float(i) == v and 0 <= i < len(options) else f"{v:g}"
    text = _display_string(v, unit, display)
    return text if isinstance(text, str) else f"{text:g}"


def check_derived_simulation(design: LoadedDesign, provenance: Any = None) -> None:
    """Every ``[simulation.*]`` value derived from the requirements (:data:`DERIVED_SIMULATION`)
    still equals what they give: an edit on one side only is refused, never ignored.

    A pair is checked while its ``[provenance.<section>] <field>`` entry is the one
    ``hydsize size`` writes (or absent); a user who simulates a different value on purpose
    says so there (``"edited: …"``, any other text), and the simulation value is used.
    Values compare to a relative 1e-6 (:data:`SIZING_TOLERANCE`).

    Raises
    ------
    DesignError
        Naming the simulation key, both values and the requirement it derives from.
    """
    prov = provenance if isinstance(provenance, Mapping) else {}
    defaults = {(s, f): (u, disp, dflt) for s, f, u, disp, dflt, *_ in parameter_fields()}
    for d in DERIVED_SIMULATION:
        sec_prov = prov.get(d.section, {})
        entry = sec_prov.get(d.name) if isinstance(sec_prov, Mapping) else None
        if entry is not None and not (isinstance(entry, str) and entry.startswith(d.provenance)):
            continue
        expected, source = _derived_value(d, design)
        unit, display, default = defaults[(d.section, d.name)]
        given = design.simulation.get(d.section, {}).get(d.name, default)
        if expected is None or given is None:
            continue
        options = choice_field(d.section, d.name)
        if options is not None and isinstance(given, str):
            if given not in options:
                continue  # circuit_from_sections names the unknown option
            given = float(options.index(given))
        if isinstance(given, bool) or not isinstance(given, (int, float)) or math.isnan(given):
            continue
        if math.isclose(float(given), expected, rel_tol=SIZING_TOLERANCE, abs_tol=1e-300):
            continue

        raise DesignError(
            f"the simulation value does not follow from {source}", file=design.file,
            key=f"simulation.{d.section}.{d.name}",
            value=_shown_setting(float(given), options, unit, display),
            expected=f"{_shown_setting(expected, options, unit, display)}, as {source} gives",
            hint="An edit on one side only is never ignored: edit both, or re-run hydsize "
                 f"size -o; to simulate another value on purpose, say so in [provenance."
                 f"{d.section}] {d.name} = \"edited: …\" (docs/design.md)")


def _datasheet_points(value: Any, file: str, key: str) -> list[tuple[float, float]]:
    """``[["0 L/min", "70 bar"], ["15 L/min", "78 bar"]]`` → SI (m³/s, Pa gauge) pairs."""
    expected = 'a list of [flow, pressure] pairs, e.g. [["0 L/min", "70 bar"], ["15 L/min", ' \
               '"78 bar"]] (pressures gauge)'
    if not isinstance(value, list) or not value:
        raise DesignError("not a list of data-sheet points", file=file, key=key, value=value,
                          expected=expected)
    out = []
    for pt in value:
        if not isinstance(pt, list) or len(pt) != 2:
            raise DesignError("not a [flow, pressure] pair", file=file, key=key, value=pt,
                              expected=expected)
        out.append((parse_quantity(pt[0], "m**3/s", file=file, key=key, allow_zero=True),
                    parse_quantity(pt[1], "Pa", file=file, key=key)))
    return out


def _from_schema_1(doc: Mapping[str, Any], file: str) -> dict[str, Any]:
    """A schema-1 design document as schema 2: the renamed keys of ``[sizing]``,
    ``[settings]`` and ``[requirements]`` under their current names, with one warning."""
    out = dict(doc)
    for name in ("sizing", "settings"):
        table = doc.get(name)
        if isinstance(table, Mapping):
            out[name] = {_RENAMED_SINCE_1.get(k, k): v for k, v in table.items()}
    req = doc.get("requirements")
    if isinstance(req, Mapping):
        out["requirements"] = current_tables(req, file=f"{file} › requirements", warn=False)
    warnings.warn(InputWarning(
        f"{file}: a design file of schema_version 1 (an earlier hydsize), read with its "
        "relief_setting keys as relief_cracking_pressure; hydsize size -o writes the current "
        f"version {SCHEMA_VERSION}"), stacklevel=3)
    return out


def _si_table(doc: Mapping[str, Any], name: str, units: Mapping[str, str],
              file: str) -> dict[str, float]:
    """A table of SI strings with known keys (``[sizing]``, ``[settings]``) as floats."""
    out = {}
    for k, v in _table(doc, name, file).items():
        if k not in units:
            raise DesignError(f"unknown {name} key", file=file, key=f"{name}.{k}",
                              expected="one of " + ", ".join(units))
        if name == "sizing" and k in SIZING_MAY_BE_ZERO | SIZING_SIGNED:  # e.g. no accumulator
            out[k] = parse_quantity(v, units[k], file=file, key=f"{name}.{k}", allow_zero=True,
                                    allow_negative=k in SIZING_SIGNED)
            continue
        out[k] = _parse(v, units[k], file, f"{name}.{k}")
    return out


def _parse(value: Any, unit: str, file: str, key: str, physical: bool = False) -> float:
    if unit == "1" and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(float(value)):
            raise DesignError("not a finite number", file=file, key=key, value=value)
        return float(value)
    # ranges of simulation parameters are checked by the component dataclasses
    return parse_quantity(value, unit, file=file, key=key, allow_zero=physical,
                          allow_negative=physical)


def load_design(path: Path) -> LoadedDesign:
    """Read and validate a design file."""
    return parse_design(read_toml(path), file=str(path))
