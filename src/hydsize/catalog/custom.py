"""Parts hydsize designs to a procurement specification (docs/catalogs.md "Parts designed to
specification"; issue 18 item 3).

When no catalogue part fits the reservoir role — or the accumulator's gas volume — the
selection designs one (:func:`design_reservoir`, :func:`design_accumulator`) by the rules
of :mod:`hydsize.sizing_custom` and returns it as an ordinary :class:`Part` marked
``custom = true``, whose ``specification`` table carries the standard and every value with
its rule.  The part goes through the same criteria, the design file, the simulation and the
robustness runs as a catalogue part: its simulation values come from its catalogue fields
(areas, stroke, rating; gas volume and rating) and, where no field gives one, from the same
estimation rules (the piston pair's mass, an accumulator's inlet) with their plausible
ranges.

:func:`parse_specification` reads a specification back (from a design file): a value edited
into inconsistency — a rated pressure below the working (design operating) pressure, a
stroke shorter than the maximum fluid volume needs, volumes out of order, a part value that
is no longer the specification's — is refused naming the file, the key, the value and what
was expected.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from hydsize import __version__
from hydsize.atmosphere import SEA_LEVEL_PRESSURE
from hydsize.catalog.estimate import estimate_part
from hydsize.catalog.schema import Part, parse_part
from hydsize.components.accumulator import precharge_at
from hydsize.components.cylinder import CylinderParameters
from hydsize.errors import CatalogError
from hydsize.fluid import FLUIDS, known_fluid
from hydsize.requirements import Requirements
from hydsize.sizing import SizingResult, hottest_gas_state, precharge_at_hottest
from hydsize.sizing_custom import (
    ACCUMULATOR_SPEC_KEYS,
    DEFAULT_HIGH_PRESSURE_AREA,
    LEAKAGE_ALLOWANCE_FRACTION,
    RESERVOIR_SPEC_KEYS,
    AccumulatorSpecification,
    ReservoirSpecification,
    SpecValue,
    accumulator_fluid_volume,
    size_custom_accumulator,
    size_custom_reservoir,
    specification_inconsistencies,
)
from hydsize.units import parse_quantity, to_unit

#: Roles hydsize can design to specification.
CUSTOM_ROLES = ("reservoir", "accumulator")
#: The manufacturer field of a custom part.
CUSTOM_MANUFACTURER = "to be procured to specification"
#: Fluid whose expansion coefficient and temperature range a reservoir specification assumes
#: when the requirements' fluid gives none (the aircraft fluid with published data here).
ASSUMED_FLUID = "MIL-PRF-5606"
#: Keys of a ``specification`` table and of each of its values.
SPEC_TABLE_KEYS = ("standard", "values")
SPEC_VALUE_KEYS = ("value", "rule", "low", "high")

_KEYS = {"reservoir": RESERVOIR_SPEC_KEYS, "accumulator": ACCUMULATOR_SPEC_KEYS}


def _shown(value: float, unit: str, display: str) -> str | float:
    if unit == "1":
        return float(value)
    shown = value if display == unit else to_unit(value, unit, display)
    return f"{shown:.12g} {display}"


def specification_table(spec: ReservoirSpecification | AccumulatorSpecification,
                        role: str) -> dict[str, Any]:
    """The ``specification`` table of a part (TOML-ready, engineering units)."""
    keys = _KEYS[role]
    values: dict[str, Any] = {}
    for k, sv in spec.values.items():
        unit, display, _ = keys[k]
        entry: dict[str, Any] = {"value": _shown(sv.value, unit, display), "rule": sv.rule}
        if sv.low is not None and sv.high is not None:
            entry["low"] = _shown(sv.low, unit, display)
            entry["high"] = _shown(sv.high, unit, display)
        values[k] = entry
    return {"standard": spec.standard, "values": values}


def parse_specification(role: str, table: Any, data: Mapping[str, Any], file: str,
                        where: str) -> dict[str, float]:
    """The SI values of a custom part's ``specification`` table, checked (module docstring).

    Raises
    ------
    CatalogError
        Naming ``<where> › specification…``, the value and what was expected.
    """
    key0 = f"{where} › specification"
    if role not in CUSTOM_ROLES:
        raise CatalogError(f"hydsize designs no {role} to specification", file=file, key=key0,
                           expected="a custom part of role " + " or ".join(CUSTOM_ROLES))
    if not isinstance(table, Mapping):
        raise CatalogError("missing or not a table" if table is None else "not a table",
                           file=file, key=key0, value=table,
                           expected='a table {standard = "…", values = {…}} (written by '
                                    "hydsize size)")
    for k in table:
        if k not in SPEC_TABLE_KEYS:
            raise CatalogError("unknown key", file=file, key=f"{key0}.{k}",
                               expected="one of " + ", ".join(SPEC_TABLE_KEYS))
    standard = table.get("standard")
    if not isinstance(standard, str) or not standard.strip():
        raise CatalogError("missing or empty", file=file, key=f"{key0}.standard", value=standard,
                           expected="the standard the part is procured to")
    raw_values = table.get("values")
    if not isinstance(raw_values, Mapping):
        raise CatalogError("missing or not a table", file=file, key=f"{key0}.values",
                           value=raw_values, expected="a table of the specification's values")
    keys = _KEYS[role]
    out: dict[str, float] = {}
    shown: dict[str, Any] = {}
    for k, entry in raw_values.items():
        kk = f"{key0}.values.{k}"
        if k not in keys:
            raise CatalogError("unknown specification value", file=file, key=kk,
                               expected="one of " + ", ".join(keys))
        if not isinstance(entry, Mapping) or "value" not in entry or "rule" not in entry or \
                any(x not in SPEC_VALUE_KEYS for x in entry):
            raise CatalogError("not a specification value", file=file, key=kk, value=entry,
                               expected='{value = "…", rule = "…"} (with low and high for an '
                                        "estimate)")
        rule = entry["rule"]
        if not isinstance(rule, str) or not rule.strip():
            raise CatalogError("a specification value needs its rule", file=file,
                               key=f"{kk}.rule", value=rule, expected="the rule or source")
        unit = keys[k][0]
        out[k] = _parse_spec_quantity(entry["value"], unit, file, f"{kk}.value")
        shown[k] = entry["value"]
        if ("low" in entry) != ("high" in entry):
            raise CatalogError("a range needs both ends", file=file, key=kk,
                               expected="low and high, or neither")
        if "low" in entry:
            lo = _parse_spec_quantity(entry["low"], unit, file, f"{kk}.low")
            hi = _parse_spec_quantity(entry["high"], unit, file, f"{kk}.high")
            if not lo <= out[k] <= hi:
                raise CatalogError("outside its own range", file=file, key=f"{kk}.value",
                                   value=entry["value"],
                                   expected=f"within {entry['low']} … {entry['high']}")
    missing = [k for k in keys if k not in out]
    if missing:
        raise CatalogError("missing specification values", file=file, key=f"{key0}.values",
                           value=", ".join(missing),
                           expected="every value of a " + role + " specification "
                                    "(re-run hydsize size -o)")
    numbers = {k: float(v) for k, v in data.items() if isinstance(v, float)}
    broken = specification_inconsistencies(role, out, numbers)
    if broken:
        k, what, expected = broken[0]
        fld = k.removeprefix("part.")
        unit, display, _ = keys.get(fld, ("m", "mm", ""))
        value: Any
        if k.startswith("part."):  # the part's own value, outside the specification table
            key, value = f"{where} › {fld}", _shown(float(data[fld]), unit, display)
        else:
            key, value = f"{key0}.values.{k}", shown.get(k)
        raise CatalogError(f"inconsistent specification: {what}", file=file, key=key,
                           value=value, expected=_expected_shown(expected, unit, display),
                           hint="Edit the specification consistently, or re-run hydsize size "
                                "-o to design the part again")
    return out


def _expected_shown(expected: str, unit: str, display: str) -> str:
    """'≥ 3.5e5 (the …)' with the number in the display unit."""
    head, _, rest = expected.partition(" ")
    number, _, tail = rest.partition(" ")
    try:
        v = float(number)
    except ValueError:
        return expected
    return f"{head} {_shown(v, unit, display)} {tail}".strip()


def _parse_spec_quantity(value: Any, unit: str, file: str, key: str) -> float:
    if unit == "1" and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(float(value)):
            raise CatalogError("not a finite number", file=file, key=key, value=value)
        return float(value)
    return parse_quantity(value, unit, file=file, key=key, allow_zero=True,
                          allow_negative=unit == "K", absolute=False)


# --- what a specification reads from the design ---------------------------------------------


def _default(cls: type, name: str) -> float:
    return float(cls.__dataclass_fields__[name].default)  # type: ignore[attr-defined]


def _value_or_estimate(part: Part | None, fld: str, sec: str, sim_fld: str) -> float:
    """A part's value of ``fld``, else its estimate for ``[simulation.sec] sim_fld``, else 0."""
    if part is None:
        return 0.0
    v = part.get(fld)
    if v is not None:
        return v
    est = estimate_part(part)[0].get((sec, sim_fld))
    return 0.0 if est is None else est.value


def circuit_fluid_volume(req: Requirements, sizing: SizingResult, parts: Mapping[str, Part],
                         accumulator_fluid: float) -> tuple[float, str]:
    """The circuit's fluid outside the reservoir [m³] and how it was summed.

    The cylinder's oil at full extension A_A·L plus both chambers' dead volumes and lines,
    the supply, return and suction line volumes, the pump's and the relief valve's chambers
    (the parts' values or their estimates) and the accumulator's fluid: the simulator's own
    volumes (docs/simulation.md), with its defaults where the parts give none.
    """
    from hydsize.simulation.parameters import LineParameters

    area = max(sizing.cylinder_area, sizing.rod_side_area or sizing.cylinder_area)
    cyl = parts.get("cylinder")
    fixed = None if cyl is None else cyl.get("stroke")
    stroke = req.stroke if fixed is None else fixed
    dead = _default(CylinderParameters, "dead_volume")
    line = _default(LineParameters, "cylinder_line_volume")
    cylinder = area * stroke + 2.0 * (dead + line)
    lines = sum(_default(LineParameters, n)
                for n in ("supply_volume", "return_volume", "suction_volume"))
    pump = _value_or_estimate(parts.get("pump"), "chamber_volume", "pump", "chamber_volume")
    relief = _value_or_estimate(parts.get("relief_valve"), "internal_volume", "relief_valve",
                                "chamber_volume")
    total = cylinder + lines + pump + relief + accumulator_fluid
    how = (f"the cylinder's oil at full stroke with its dead and line volumes "
           f"{cylinder * 1e3:.4g} L, the supply, return and suction lines {lines * 1e3:.4g} L, "
           f"the pump's and the relief valve's chambers {(pump + relief) * 1e3:.4g} L, the "
           f"accumulator's fluid {accumulator_fluid * 1e3:.4g} L (the simulator's volumes, "
           "its defaults where no part gives one)")
    return total, how


def fluid_expansion(req: Requirements) -> tuple[float, str, tuple[float, float], str]:
    """(α [1/K], its source, (T_min, T_max) [K], their source) of the requirements' fluid.

    α: the named fluid's published coefficient, else :data:`ASSUMED_FLUID`'s (an
    assumption, said).  The range: ``[environment] fluid_temperature_range``, else the
    named fluid's data range, else :data:`ASSUMED_FLUID`'s (said).
    """
    assumed = FLUIDS[ASSUMED_FLUID]
    named = known_fluid(req.fluid_name) if req.fluid_name is not None else None
    if named is not None and named.expansion_coefficient is not None:
        alpha = named.expansion_coefficient
        a_src = f"{named.name}: {named.sources['density']}"
    else:
        alpha = float(assumed.expansion_coefficient)  # type: ignore[arg-type]
        what = (f"{named.name} has no published coefficient here" if named is not None
                else "the requirements name no fluid")
        a_src = (f"ASSUMED: {what}; {ASSUMED_FLUID}'s 0.00046 /°F (Lee Technical Hydraulic "
                 "Handbook, Bulk Modulus reference table), mineral hydraulic oils alike")
    if req.fluid_temperature_range is not None:
        rng = req.fluid_temperature_range
        t_src = "requirements environment.fluid_temperature_range"
    elif named is not None and named.temperature_range[1] > named.temperature_range[0]:
        rng = named.temperature_range
        t_src = f"the range of {named.name}'s published data (no fluid_temperature_range given)"
    else:
        rng = assumed.temperature_range
        t_src = (f"ASSUMED: no fluid_temperature_range given; the range of {ASSUMED_FLUID}'s "
                 "published data (−54 … 100 °C)")
    return alpha, a_src, rng, t_src


def _part(table: dict[str, Any], role: str) -> Part:
    return parse_part(table, role=role, file="hydsize (designed to specification)",
                      where=f"custom {role}")


def design_reservoir(req: Requirements, sizing: SizingResult,
                     parts: Mapping[str, Part]) -> Part:
    """A bootstrap reservoir designed to specification for ``req`` with the other ``parts``
    (:func:`hydsize.sizing_custom.size_custom_reservoir`), as a custom :class:`Part`."""
    system = max(req.supply_pressure, req.relief_cracking_pressure)
    if req.reservoir_high_pressure_bore is not None:
        bore = req.reservoir_high_pressure_bore
        bore_rule = "requirements reservoir.high_pressure_bore"
    else:
        bore = math.sqrt(4.0 * DEFAULT_HIGH_PRESSURE_AREA / math.pi)
        bore_rule = ("default: the high-pressure piston of the thesis's Parker 3810041, A_S = "
                     "19 cm² (Condessa 2024 §4), the only bootstrap reservoir whose geometry "
                     "is public (requirements reservoir.high_pressure_bore sets it)")
    alpha, a_src, (t_min, t_max), t_src = fluid_expansion(req)
    t0 = req.accumulator_charging_temperature
    acc = parts.get("accumulator")
    p0 = sizing.accumulator_precharge + SEA_LEVEL_PRESSURE  # set on the ground, absolute
    p_sys = system + SEA_LEVEL_PRESSURE
    gas = 0.0 if acc is None else float(acc.get("volume") or 0.0)
    acc_cold = accumulator_fluid_volume(gas, precharge_at(p0, t0, min(t_min, t0)), p_sys)
    acc_svc = accumulator_fluid_volume(gas, precharge_at(p0, t0, t0), p_sys)
    t_sim = (req.fluid_temperature if req.fluid_name is not None
             and req.fluid_temperature is not None else t0)
    acc_sim = accumulator_fluid_volume(gas, precharge_at(p0, t0, t_sim), p_sys)
    circuit, circuit_rule = circuit_fluid_volume(req, sizing, parts, acc_cold)
    if req.reservoir_leakage_allowance is not None:
        leak = req.reservoir_leakage_allowance
        leak_rule = "requirements reservoir.leakage_allowance"
    else:
        leak = LEAKAGE_ALLOWANCE_FRACTION * circuit
        leak_rule = (f"{LEAKAGE_ALLOWANCE_FRACTION:.0%} of the circuit's fluid: the external "
                     "leakage made up between two servicings (hydsize choice; SAE ARP1084A "
                     "gives in-service allowable leakages, only its abstract is public; "
                     "requirements reservoir.leakage_allowance sets it)")
    spec = size_custom_reservoir(
        supply_pressure=req.supply_pressure, reservoir_pressure=req.reservoir_pressure,
        system_pressure=system, high_pressure_bore=bore, bore_rule=bore_rule,
        differential_volume=sizing.differential_volume, accumulator_volume=acc_cold,
        accumulator_service=acc_svc, circuit_volume=circuit, circuit_rule=circuit_rule,
        leakage_allowance=leak, leakage_rule=leak_rule, expansion_coefficient=alpha,
        expansion_rule=a_src, temperature_range=(t_min, t_max), temperature_rule=t_src,
        temperature_service=t0, simulated_state=(acc_sim, t_sim))
    return reservoir_part(spec)


def reservoir_part(spec: ReservoirSpecification) -> Part:
    """The custom :class:`Part` of a reservoir specification."""
    v = spec.values
    ratio, stroke = v["area_ratio"].value, v["stroke"].value
    d_t, d_s = v["low_pressure_bore"].value, v["high_pressure_bore"].value
    rating = v["low_pressure_rated_pressure"].value
    spec_table = specification_table(spec, "reservoir")
    sv = spec_table["values"]
    table: dict[str, Any] = {
        "id": f"custom-reservoir-{d_t * 1e3:.0f}x{d_s * 1e3:.1f}x{stroke * 1e3:.1f}",
        "role": "reservoir",
        "manufacturer": CUSTOM_MANUFACTURER,
        "series": "bootstrap reservoir designed by hydsize",
        "type_code": (f"{spec.standard}; A_S/A_T = {ratio:.4g}, "
                      f"Ø{d_t * 1e3:.4g} / Ø{d_s * 1e3:.4g} mm × {stroke * 1e3:.4g} mm, "
                      f"rated {rating / 1e5:.4g} bar"),
        "description": ("NOT a catalogue part: a bootstrap reservoir designed by hydsize to a "
                        "procurement specification, no catalogue reservoir meeting the "
                        "requirements"),
        "source": (f"designed by hydsize {__version__} to specification (hydsize.sizing_custom;"
                   " docs/catalogs.md \"Parts designed to specification\")"),
        "custom": True,
        "low_pressure_area": sv["low_pressure_area"]["value"],
        "high_pressure_area": sv["high_pressure_area"]["value"],
        "area_ratio": f"{ratio:.12g}",
        "max_reservoir_pressure": sv["low_pressure_rated_pressure"]["value"],
        "stroke": sv["stroke"]["value"],
        "derived": {
            "low_pressure_area": "specification low_pressure_area",
            "high_pressure_area": "specification high_pressure_area",
            "area_ratio": "A_S / A_T (3.38)",
            "max_reservoir_pressure": "specification low_pressure_rated_pressure",
            "stroke": "specification stroke",
        },
        "specification": spec_table,
    }
    return _part(table, "reservoir")


def design_accumulator(req: Requirements, sizing: SizingResult) -> Part:
    """An accumulator designed to specification for the sizing's required gas volume
    (:func:`hydsize.sizing_custom.size_custom_accumulator`), as a custom :class:`Part`."""
    system = max(req.supply_pressure, req.relief_cracking_pressure)
    temp, alt = hottest_gas_state(req)
    hot = precharge_at_hottest(req, sizing.accumulator_precharge)
    need = sizing.accumulator_volume_required
    rule = (f"sizing: the motion deficit {sizing.accumulator_volume_motion * 1e3:.4g} L"
            + (f" and the {req.accumulator_hold_time:g} s hold after a pump loss "
               f"{sizing.accumulator_volume_hold * 1e3:.4g} L" if req.accumulator_hold_time
               else "") + " (docs/requirements.md [accumulator])")
    spec = size_custom_accumulator(
        volume_required=need, volume_rule=rule, precharge=sizing.accumulator_precharge,
        charging_temperature=req.accumulator_charging_temperature, precharge_hot=hot,
        hot_rule=(f"the pre-charge at the hottest gas state, {temp - 273.15:g} °C and "
                  f"{alt:g} m (absolute × T/T_0, gauge there): criterion precharge_hot"),
        working_pressure=req.accumulator_working_pressure, system_pressure=system)
    return accumulator_part(spec)


def accumulator_part(spec: AccumulatorSpecification) -> Part:
    """The custom :class:`Part` of an accumulator specification."""
    v = spec.values
    vol, rated = v["gas_volume"].value, v["rated_pressure"].value
    sv = specification_table(spec, "accumulator")
    table: dict[str, Any] = {
        "id": f"custom-accumulator-{vol * 1e3:.3g}L-{rated / 1e5:.0f}bar",
        "role": "accumulator",
        "manufacturer": CUSTOM_MANUFACTURER,
        "series": "accumulator designed by hydsize",
        "type_code": (f"gas-charged accumulator, V_0 = {vol * 1e3:.4g} L, "
                      f"rated {rated / 1e5:.4g} bar, proof "
                      f"{v['proof_pressure'].value / 1e5:.4g} bar"),
        "description": ("NOT a catalogue part: an accumulator designed by hydsize to a "
                        "procurement specification, no catalogue accumulator meeting the "
                        "requirements"),
        "source": (f"designed by hydsize {__version__} to specification (hydsize.sizing_custom;"
                   " docs/catalogs.md \"Parts designed to specification\")"),
        "custom": True,
        "volume": sv["values"]["gas_volume"]["value"],
        "max_pressure": sv["values"]["rated_pressure"]["value"],
        "construction": "gas-charged (bladder or piston) to the specification",
        "derived": {"volume": "specification gas_volume",
                    "max_pressure": "specification rated_pressure"},
        "specification": sv,
    }
    return _part(table, "accumulator")


def redesign(req: Requirements, sizing: SizingResult,
             parts: Mapping[str, Part]) -> dict[str, Part]:
    """``parts`` with every custom part designed again for this combination (its
    specification depends on the other parts: the accumulator's fluid, the cylinder's oil,
    the valve's leakage in the hold sizing)."""
    out = dict(parts)
    acc = out.get("accumulator")
    if acc is not None and acc.custom:
        out["accumulator"] = design_accumulator(req, sizing)
    res = out.get("reservoir")
    if res is not None and res.custom:
        out["reservoir"] = design_reservoir(req, sizing, out)
    return out


def specification_rows(part: Part) -> list[tuple[str, str, str, str]]:
    """(key, description, value as written, rule) of a custom part's specification, for
    reports and the console."""
    spec = part.raw.get("specification")
    if not part.custom or not isinstance(spec, Mapping):
        return []
    keys = _KEYS[part.role]
    rows = []
    for k, entry in dict(spec.get("values", {})).items():
        value = entry["value"]
        if "low" in entry:
            value = f"{value} ({entry['low']} … {entry['high']})"
        rows.append((k, keys[k][2], str(value), str(entry["rule"])))
    return rows


def spec_values(spec: ReservoirSpecification | AccumulatorSpecification) -> dict[str, SpecValue]:
    """The values of a specification (for tests and reports)."""
    return dict(spec.values)


def procurement_note(parts: Mapping[str, Part | None]) -> str:
    """One plain sentence naming the parts of ``parts`` to be procured to specification
    ("" when none is), for the console."""
    custom = [(role, p) for role, p in parts.items() if p is not None and p.custom]
    if not custom:
        return ""
    def standard(p: Part) -> str:
        spec = p.raw.get("specification")
        text = str(spec.get("standard", "")) if isinstance(spec, Mapping) else ""
        return text.split(" (")[0]

    items = "; ".join(f"{role} {p.id} ({standard(p)})" for role, p in custom)
    return (f"to be procured to specification (no catalogue part fits; designed by hydsize, "
            f"docs/catalogs.md \"Parts designed to specification\"): {items}; the "
            "specification is in the design file ([parts.<role>.specification]) and in the "
            "report's specification sheet")
