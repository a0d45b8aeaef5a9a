"""Catalogue schema: the fields each role may carry, and :func:`parse_part`.

A part is one TOML table.  Every physical value is a string with units (``"50 mm"``); it is
turned into an SI float here, through :func:`hydsize.units.parse_quantity`, and nowhere else.
The same function reads catalogue files and the ``[parts.<role>]`` tables a design file
copies from them, so both are validated alike.  See ``docs/catalogs.md`` for the format.

Bookkeeping keys of a part (not data):

``id``, ``role``, ``manufacturer``, ``series``, ``type_code``, ``description``, ``source``
    identity and the source reference of the entry (document, page or table);
``derived``
    table ``field = "how it was derived"`` for values computed rather than read (an area
    from a diameter, K_v from a rated flow); the loader checks them against their inputs;
``assumed``
    table ``field = "why"`` for values that are assumptions of the source, not data
    (the thesis's valve damping 0.9);
``sources``
    table ``field = "document, page"`` for values whose source differs from ``source``;
``notes``
    free text;
``family``
    on a part ordered from a family (:func:`order_cylinder`), the family's id;
``custom``, ``specification``
    ``custom = true`` marks a part hydsize designed to a procurement specification where no
    catalogue part fits (a bootstrap reservoir, an accumulator; :mod:`hydsize.catalog.custom`,
    docs/catalogs.md "Parts designed to specification"); ``specification`` holds its
    standard and every value with its rule, checked for consistency on every read.

A cylinder *family* is ordered in any stroke of its range (``stroke_min`` … ``stroke_max``)
and has no fixed ``stroke``; its ``type_code`` carries ``{stroke}`` where the ordering
code writes the stroke in millimetres (``"CDT3MP1/63/45/{stroke}Z3X/…"``).  The selection
orders it at the required stroke: :func:`order_cylinder` gives the part with that stroke,
the id ``<family id>-<stroke in mm>`` and the ordering code with the stroke in it.
"""

from __future__ import annotations

import copy
import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from hydsize.components.servo_valve import catalog_flow_coefficient
from hydsize.errors import CatalogError, InputError
from hydsize.requirements import ROLES
from hydsize.units import accepted_spellings, parse_quantity, to_unit

#: Version of the catalogue file format this module reads.
SCHEMA_VERSION = 1

#: Relative tolerance of a derived value against its inputs at load time (values are written
#: with 3–4 significant figures; the bundled-catalogue tests use a tighter 0.1 %).
DERIVED_TOLERANCE = 1e-2

KV_UNIT = "m**3/(s*Pa**0.5)"


@dataclass(frozen=True)
class FieldSpec:
    """One data field a part of a role may carry.

    Attributes
    ----------
    name : str
        Key in the TOML table.
    kind : str
        ``"quantity"`` (a string with units, stored as an SI float), ``"bool"`` or ``"text"``.
    unit : str
        SI unit of a quantity ("1" for dimensionless); "" for bool/text.
    display : str
        Engineering unit for tables and files.
    description : str
        What the value is; says *absolute* for absolute pressures.
    allow_zero : bool
        Whether 0 is a valid value (ratings, dimensions and masses are strictly positive).
    """

    name: str
    kind: str
    unit: str = ""
    display: str = ""
    description: str = ""
    allow_zero: bool = False


def _q(name: str, unit: str, display: str, description: str, **kw: Any) -> FieldSpec:
    return FieldSpec(name, "quantity", unit, display or unit, description, **kw)


def _b(name: str, description: str) -> FieldSpec:
    return FieldSpec(name, "bool", description=description)


def _t(name: str, description: str) -> FieldSpec:
    return FieldSpec(name, "text", description=description)


_ROLE_FIELDS: dict[str, tuple[FieldSpec, ...]] = {
    "cylinder": (
        _q("bore", "m", "mm", "piston diameter"),
        _q("rod", "m", "mm", "piston rod diameter (both rods of a double-rod cylinder)"),
        _q("stroke", "m", "mm", "stroke of this part: fixed, or the stroke a family was "
                                "ordered with"),
        _q("stroke_min", "m", "mm", "shortest stroke the family can be ordered with"),
        _q("stroke_max", "m", "mm", "longest stroke the family (series) can be ordered with"),
        _q("area", "m**2", "cm**2", "effective piston area of the extension side A_A: the "
                                    "annulus π/4·(bore² − rod²) of a double-rod cylinder, "
                                    "the full bore π/4·bore² of a single-rod one"),
        _q("annulus_area", "m**2", "cm**2", "annulus (rod-side, retraction) area A_B = "
                                            "π/4·(bore² − rod²) of a single-rod cylinder"),
        _q("rated_pressure", "Pa", "bar", "nominal (continuous) pressure, gauge"),
        _q("max_pressure", "Pa", "bar", "maximum operating pressure, gauge"),
        _q("oil_volume", "m**3", "cm**3", "oil volume as the source states it (of a family: "
                                          "at stated_stroke)"),
        _q("mass", "kg", "kg", "mass (of a family: at stated_stroke)"),
        _q("stated_stroke", "m", "mm", "stroke at which a family's stroke-dependent values "
                                       "(mass, oil_volume) are stated"),
        _q("mass_per_stroke", "kg/m", "kg/m", "mass a family adds per metre of stroke"),
        _b("double_rod", "the cylinder's kind: true double-rod (symmetric), false "
                         "single-rod (differential)"),
        _t("mounting", "mounting type"),
    ),
    "pump": (
        _q("displacement", "m**3", "cm**3", "maximum geometric displacement per revolution V_g"),
        _b("variable", "displacement adjustable (swash plate) between 0 and V_g"),
        _q("max_speed", "revolution/s", "rpm", "maximum speed n_max (at 1 bar abs suction)"),
        _q("max_flow", "m**3/s", "L/min", "maximum flow q_max = V_g · n_max"),
        _q("nominal_pressure", "Pa", "bar", "nominal (continuous) pressure, gauge"),
        _q("max_pressure", "Pa", "bar", "maximum (peak) pressure, gauge"),
        _q("suction_pressure_min_abs", "Pa", "bar",
           "minimum pressure at suction port S, absolute"),
        _q("suction_pressure_max_abs", "Pa", "bar",
           "maximum pressure at suction port S, absolute"),
        _q("max_power", "W", "kW", "maximum drive power"),
        _q("max_torque", "N*m", "N*m", "maximum drive torque"),
        _q("mass", "kg", "kg", "mass without fluid"),
        _q("suction_port_area", "m**2", "cm**2", "suction port flow area"),
        _q("outlet_port_area", "m**2", "cm**2", "outlet (pressure) port flow area"),
        _q("chamber_volume", "m**3", "cm**3", "piston chamber volume V_P0"),
        _t("control", "displacement control"),
    ),
    "servo_valve": (
        _q("rated_flow", "m**3/s", "L/min", "rated flow Q_n at the rated drop"),
        _q("rated_pressure_drop", "Pa", "bar",
           "rated **total** valve pressure drop Δp_n (sum over both metering edges)"),
        _q("flow_coefficient", KV_UNIT, KV_UNIT, "catalogue K_v,cat = Q_n / √Δp_n"),
        _q("natural_frequency", "Hz", "Hz", "spool natural frequency (−90° phase point)"),
        _q("damping_ratio", "1", "1", "spool damping ratio ξ"),
        _q("spool_diameter", "m", "mm", "spool diameter"),
        _q("radial_clearance_min", "m", "µm", "spool/bushing radial clearance, smallest"),
        _q("radial_clearance_max", "m", "µm", "spool/bushing radial clearance, largest"),
        _q("nominal_signal", "V", "V", "nominal input signal U_nom"),
        _q("internal_leakage_flow", "m**3/s", "L/min", "internal (P→T) leakage at null"),
        _q("internal_leakage_pressure", "Pa", "MPa", "supply pressure of that measurement"),
        _q("internal_leakage_coefficient", KV_UNIT, KV_UNIT,
           "internal leakage coefficient K_vin = q / √p"),
        _q("pilot_leakage_flow", "m**3/s", "L/min", "pilot stage leakage"),
        _q("pilot_leakage_pressure", "Pa", "MPa", "supply pressure of that measurement"),
        _q("pilot_leakage_coefficient", KV_UNIT, KV_UNIT,
           "pilot leakage coefficient K_vin,pilot = q / √p"),
        _q("max_pressure", "Pa", "bar", "maximum operating pressure, gauge"),
        _q("flow_ratio", "1", "1", "flow ratio of the spool's A edges over its B edges "
                                   "(rated flow on the A side); 1: symmetric spool"),
        _q("step_response_time", "s", "ms",
           "0–100 % step response time of the spool, as the data sheet states it"),
        _t("configuration", "ports / positions and centre"),
        _t("construction", "stages, pilot and feedback"),
    ),
    "relief_valve": (
        _t("nominal_size", "nominal size (NG)"),
        _t("connection", "connection type"),
        _q("pressure_stage", "Pa", "bar", "pressure stage: highest setting, gauge"),
        _q("setting_min", "Pa", "bar", "lowest setting of the pressure stage, gauge"),
        _q("max_operating_pressure", "Pa", "bar", "maximum operating pressure, gauge"),
        _q("max_flow", "m**3/s", "L/min", "maximum flow"),
        _q("inlet_orifice_area", "m**2", "mm**2", "inlet orifice area A_ori"),
        _q("poppet_mass", "kg", "g", "poppet mass"),
        _q("internal_volume", "m**3", "cm**3", "chamber volume V_rv"),
        _q("seat_diameter", "m", "mm", "seat diameter d"),
        _q("cone_angle", "radian", "degree", "poppet cone vertex angle α"),
        _q("spring_rate", "N/m", "N/mm", "spring rate k"),
        _t("port_thread", "threaded port, ISO 228-1 (e.g. \"G1/4\")"),
    ),
    "accumulator": (
        _q("volume", "m**3", "L", "gas volume V_0"),
        _q("precharge_pressure", "Pa", "bar", "gas pre-charge p_0 as stated, gauge"),
        _q("max_pressure", "Pa", "bar", "maximum operating pressure, gauge"),
        _q("inlet_diameter", "m", "mm", "fluid inlet diameter"),
        _q("inlet_area", "m**2", "mm**2", "fluid inlet area π/4·d²"),
        _q("max_flow", "m**3/s", "L/s", "maximum fluid flow rate"),
        _q("mass", "kg", "kg", "mass"),
        _t("port_thread", "fluid port thread, ISO 228-1 (e.g. \"G1 1/4\")"),
        _t("construction", "bladder, piston, metal bellows…"),
    ),
    "reservoir": (
        _q("low_pressure_area", "m**2", "cm**2", "reservoir-side (low-pressure) piston area A_T"),
        _q("high_pressure_area", "m**2", "cm**2", "system-side (high-pressure) piston area A_S"),
        _q("area_ratio", "1", "1", "area ratio A_S / A_T (3.38)"),
        _q("max_reservoir_pressure", "Pa", "bar", "maximum reservoir pressure (rating), gauge"),
        _q("stroke", "m", "mm", "piston stroke x_R,max of the bootstrap piston pair"),
        _q("mass", "kg", "kg", "mass (the whole unit's)"),
        _q("piston_mass", "kg", "kg", "moving mass of the piston pair, as the maker states it"),
    ),
}

#: Data fields a part of each role must have.
REQUIRED: dict[str, tuple[str, ...]] = {
    "cylinder": ("bore", "rod", "double_rod"),
    "pump": ("displacement", "variable"),
    "servo_valve": ("rated_flow", "rated_pressure_drop"),
    "relief_valve": ("pressure_stage",),
    "accumulator": ("volume",),
    "reservoir": ("low_pressure_area", "high_pressure_area"),
}

#: Bookkeeping keys (not data) every part table may carry; the first five are required.
META_REQUIRED = ("id", "manufacturer", "series", "type_code", "source")
META_KEYS = META_REQUIRED + ("role", "description", "derived", "assumed", "sources", "notes",
                             "family", "custom", "specification")

FIELDS: Mapping[str, Mapping[str, FieldSpec]] = MappingProxyType(
    {role: MappingProxyType({f.name: f for f in specs}) for role, specs in _ROLE_FIELDS.items()}
)

_ID_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+/-]*$")


def field_spec(role: str, name: str) -> FieldSpec:
    """The :class:`FieldSpec` of data field ``name`` of ``role`` (KeyError if none)."""
    return FIELDS[role][name]


def suggest(name: str, choices: Any, n: int = 3) -> str:
    """A "did you mean" hint for ``name`` among ``choices`` ("" when nothing is close)."""
    close = difflib.get_close_matches(name, list(choices), n=n, cutoff=0.6)
    if not close:
        return ""
    return "did you mean " + " or ".join(repr(c) for c in close) + "?"


@dataclass(frozen=True)
class Part:
    """One catalogue part, validated, with its data in SI floats.

    Attributes
    ----------
    id : str
        Unique id across the catalogues (``"moog-760c262a"``).
    role : str
        One of :data:`hydsize.requirements.ROLES`.
    manufacturer, series, type_code, description : str
        Identity; ``type_code`` as the manufacturer writes it (partial codes keep ``…``).
    source : str
        Source reference of the entry (document, page or table).
    data : Mapping[str, float | str | bool | None]
        Data fields in SI (quantities) or as written (bool, text).
    derived : Mapping[str, str]
        Field → how it was derived from other fields (not read from the source).
    assumed : Mapping[str, str]
        Field → why the value is an assumption of the source, not data.
    sources : Mapping[str, str]
        Field → source reference, where it differs from ``source``.
    raw : Mapping[str, object]
        The TOML table as written, completed with the file-level ``manufacturer``,
        ``series`` and ``role``: self-contained, so that ``parse_part(part.raw, ...)``
        rebuilds the part (a design file copies it).
    origin : str
        File the part was read from.
    """

    id: str
    role: str
    manufacturer: str
    series: str
    type_code: str
    description: str
    source: str
    data: Mapping[str, float | str | bool | None] = field(hash=False)
    derived: Mapping[str, str] = field(hash=False)
    raw: Mapping[str, object] = field(hash=False, compare=False)
    origin: str = field(default="", compare=False)
    assumed: Mapping[str, str] = field(default_factory=dict, hash=False)
    sources: Mapping[str, str] = field(default_factory=dict, hash=False)
    notes: str = ""
    family: str = ""  #: id of the family this part was ordered from ("" otherwise)
    #: designed by hydsize to a procurement specification (not a catalogue part)
    custom: bool = False
    #: the specification's values in SI (key → value) of a custom part
    #: (:mod:`hydsize.catalog.custom`); the table as written is in :attr:`raw`
    specification: Mapping[str, float] = field(default_factory=dict, hash=False)

    def get(self, name: str) -> float | None:
        """SI value of quantity ``name`` [its FieldSpec unit], None when the part lacks it.

        Raises
        ------
        KeyError
            When ``name`` is not a quantity field of this role (a typo in code).
        """
        spec = FIELDS[self.role].get(name)
        if spec is None or spec.kind != "quantity":
            raise KeyError(f"{name!r} is not a quantity field of a {self.role} part")
        v = self.data.get(name)
        return None if v is None else float(v)

    def flag(self, name: str) -> bool | None:
        """Value of boolean field ``name``, None when not given."""
        v = self.data.get(name)
        return v if isinstance(v, bool) else None

    def field_source(self, name: str) -> str:
        """Where field ``name`` comes from: its own source, its derivation, or the entry's."""
        if name in self.derived:
            return f"derived: {self.derived[name]}"
        return self.sources.get(name, self.source)

    def to_table(self) -> dict[str, object]:
        """A deep copy of :attr:`raw` as plain dicts, for writing into a design file
        (``[parts.<role>]``); :func:`parse_part` reads it back to an equal part."""
        return copy.deepcopy(dict(self.raw))

    @property
    def label(self) -> str:
        """``manufacturer type_code`` for people."""
        return f"{self.manufacturer} {self.type_code}"


def _err(what: str, file: str, where: str, fld: str | None = None, **kw: Any) -> CatalogError:
    key = where if fld is None else f"{where} › {fld}"
    return CatalogError(what, file=file, key=key, **kw)


def _text(table: Mapping[str, Any], name: str, file: str, where: str, required: bool) -> str:
    v = table.get(name)
    if v is None:
        if required:
            raise _err("missing field", file, where, name, expected="a non-empty string")
        return ""
    if not isinstance(v, str) or not v.strip():
        raise _err("not a non-empty string", file, where, name, value=v,
                   expected="a non-empty string")
    return v.strip()


def _notes_table(
    table: Mapping[str, Any], name: str, role: str, present: set[str], file: str, where: str
) -> dict[str, str]:
    v = table.get(name, {})
    if not isinstance(v, Mapping):
        raise _err("not a table", file, where, name, value=v,
                   expected='a table of field = "text", e.g. {area = "π/4·(bore² − rod²)"}')
    out: dict[str, str] = {}
    for k, text in v.items():
        if k not in FIELDS[role]:
            raise _err(f"names an unknown {role} field", file, where, f"{name}.{k}",
                       expected="one of " + ", ".join(FIELDS[role]), hint=suggest(k, FIELDS[role]))
        if k not in present:
            raise _err("names a field the part does not give", file, where, f"{name}.{k}",
                       expected=f"the part to give {k!r} too")
        if not isinstance(text, str) or not text.strip():
            raise _err("not a non-empty string", file, where, f"{name}.{k}", value=text,
                       expected="the derivation / reason as text")
        out[k] = text.strip()
    return out


def _parse_value(spec: FieldSpec, value: Any, file: str, where: str) -> float | str | bool:
    key = f"{where} › {spec.name}"
    if spec.kind == "bool":
        if not isinstance(value, bool):
            raise CatalogError("not a boolean", file=file, key=key, value=value,
                               expected="true or false")
        return value
    if spec.kind == "text":
        if not isinstance(value, str) or not value.strip():
            raise CatalogError("not a non-empty string", file=file, key=key, value=value,
                               expected=spec.description)
        return value.strip()
    text = value
    if isinstance(text, str) and spec.name == "displacement":
        # pint treats a revolution as 2π rad (dimensionless): "cm³/rev" would be divided by 2π.
        text = re.sub(r"\s*/\s*(rev|revolution|r)\s*$", "", text)
    try:
        return parse_quantity(text, spec.unit, allow_zero=spec.allow_zero,
                              absolute=spec.name.endswith("_abs"))
    except InputError as exc:
        what = str(exc).split("; ")[0]
        example = (f'"… {spec.display}"' if spec.unit != "1" else '"0.9" (dimensionless)')
        raise CatalogError(
            what, file=file, key=key, value=value,
            expected=f"{spec.description} [{spec.unit}] as a string with units, e.g. {example}"
                     + ("" if spec.unit == "1" else
                        f"; accepted spellings: {accepted_spellings(spec.unit)}"),
            hint=exc.hint,
        ) from None


def parse_part(
    table: Mapping[str, Any], *, role: str | None, file: str, where: str
) -> Part:
    """Validate one part table and return the :class:`Part` (SI data).

    Parameters
    ----------
    table : Mapping
        The part's TOML table (catalogue entry or a design file's ``[parts.<role>]``).
    role : str or None
        The role the context expects (the catalogue file's ``role``, or the design file's
        ``<role>`` key).  None: the table must say its ``role``.
    file : str
        File name for messages.
    where : str
        Location of the table in the file for messages, e.g. ``"parts[2]"``.

    Raises
    ------
    CatalogError
        Naming file › part › field, the value and what was expected: missing or unknown
        field (with the closest name), bad unit, negative or zero rating, rod ≥ bore, a
        derived value inconsistent with its inputs, a role mismatch.
    """
    if not isinstance(table, Mapping):
        raise _err("a part must be a table", file, where, value=table,
                   expected="a TOML table with id, type_code, source, …")
    pid = table.get("id")
    if not isinstance(pid, str) or not _ID_PATTERN.match(pid):
        raise _err("missing or malformed id" if pid is not None else "missing field",
                   file, where, "id", value=pid,
                   expected="an id of letters, digits and . _ + / - (e.g. \"moog-760c262a\")")
    where = f"{where} ({pid})" if pid not in where else where

    table_role = table.get("role")
    if table_role is not None and table_role not in ROLES:
        raise _err("unknown role", file, where, "role", value=table_role,
                   expected="one of " + ", ".join(ROLES), hint=suggest(str(table_role), ROLES))
    if role is not None and role not in ROLES:
        raise _err("unknown role", file, where, "role", value=role,
                   expected="one of " + ", ".join(ROLES), hint=suggest(str(role), ROLES))
    if role is not None and table_role is not None and table_role != role:
        raise _err(f"part is a {table_role}, but it stands where a {role} is expected",
                   file, where, "role", value=table_role, expected=repr(role))
    the_role = table_role or role
    if the_role is None:
        raise _err("missing field", file, where, "role",
                   expected="one of " + ", ".join(ROLES))
    specs = FIELDS[the_role]

    for k in table:
        if k not in META_KEYS and k not in specs:
            allowed = list(META_KEYS) + list(specs)
            raise _err(f"unknown field for a {the_role} part", file, where, k,
                       expected="one of " + ", ".join(allowed), hint=suggest(k, allowed))

    meta = {k: _text(table, k, file, where, k in META_REQUIRED)
            for k in ("manufacturer", "series", "type_code", "source", "description", "notes",
                      "family")}

    data: dict[str, float | str | bool | None] = {}
    for name, spec in specs.items():
        if name in table:
            data[name] = _parse_value(spec, table[name], file, where)
    for name in REQUIRED[the_role]:
        if name not in data:
            spec = specs[name]
            raise _err("missing field", file, where, name,
                       expected=f"{spec.description}"
                       + (f" as a string with units, e.g. \"… {spec.display}\""
                          if spec.kind == "quantity" else f" ({spec.kind})"))
    present = set(data)
    derived = _notes_table(table, "derived", the_role, present, file, where)
    assumed = _notes_table(table, "assumed", the_role, present, file, where)
    sources = _notes_table(table, "sources", the_role, present, file, where)

    _check_role(the_role, data, file, where, table)
    custom = table.get("custom", False)
    if not isinstance(custom, bool):
        raise _err("not a boolean", file, where, "custom", value=custom,
                   expected="true for a part designed to specification, or no key")
    spec_values: dict[str, float] = {}
    if custom or "specification" in table:
        from hydsize.catalog.custom import parse_specification

        if not custom:
            raise _err("a specification belongs to a custom part", file, where,
                       "specification", expected="custom = true with it, or no specification")
        spec_values = parse_specification(the_role, table.get("specification"), data, file,
                                          where)

    raw = dict(table)
    raw.setdefault("role", the_role)
    return Part(
        id=pid, role=the_role, manufacturer=meta["manufacturer"], series=meta["series"],
        type_code=meta["type_code"], description=meta["description"], source=meta["source"],
        data=MappingProxyType(data), derived=MappingProxyType(derived),
        raw=MappingProxyType(raw), origin=file, assumed=MappingProxyType(assumed),
        sources=MappingProxyType(sources), notes=meta["notes"], family=meta["family"],
        custom=custom, specification=MappingProxyType(spec_values),
    )


def derived_values(role: str, data: Mapping[str, Any]) -> dict[str, tuple[float, str]]:
    """Values of derivable fields computed from their inputs: field → (SI value, formula).

    Only fields whose inputs are all present are returned.  Used at load (against the
    stated derived values) and by the consistency tests.

    The thesis's parts (Condessa 2024, Tables 4.1–4.7; docs/model.md §2 "Parts the thesis
    selected") at the thesis's printed precision.  Table 4.1, the CGT3 50/22 annulus,
    1.58e-3 m²:

    >>> f"{derived_values('cylinder', {'bore': 0.050, 'rod': 0.022})['area'][0]:.3g}"
    '0.00158'

    The Moog 760C262A: 10 gpm at 1000 psi gives K_v 2.40e-7 (Table 4.3); its leakages,
    1 L/min and 0.8 L/min at 21 MPa, give K_vin 3.637e-9 and 2.910e-9 m³/(s·√Pa), which the
    thesis prints truncated as 3.63e-9 and 2.90e-9:

    >>> v = derived_values("servo_valve", {
    ...     "rated_flow": 10 * 6.309e-5, "rated_pressure_drop": 1000 * 6894.757,
    ...     "internal_leakage_flow": 1e-3 / 60, "internal_leakage_pressure": 21e6,
    ...     "pilot_leakage_flow": 0.8e-3 / 60, "pilot_leakage_pressure": 21e6})
    >>> [f"{v[k][0]:.4g}" for k in ("flow_coefficient", "internal_leakage_coefficient",
    ...                             "pilot_leakage_coefficient")]
    ['2.403e-07', '3.637e-09', '2.91e-09']

    The HYDAC SM50P-0.38's 12.7 mm inlet is 1.27e-4 m² (Table 4.6 prints 1.27e-3 m²:
    docs/model.md §2 item 3), and the Parker 3810041's areas 1.9e-3 m² over 4.8e-2 m² give
    the ratio 0.04 of Table 4.7 (0.0396 unrounded):

    >>> f"{derived_values('accumulator', {'inlet_diameter': 0.0127})['inlet_area'][0]:.3g}"
    '0.000127'
    >>> r = derived_values("reservoir", {"low_pressure_area": 4.8e-2, "high_pressure_area": 1.9e-3})
    >>> f"{r['area_ratio'][0]:.2g}", f"{r['area_ratio'][0]:.4f}"
    ('0.04', '0.0396')
    """
    out: dict[str, tuple[float, str]] = {}

    def have(*names: str) -> bool:
        return all(isinstance(data.get(n), float) for n in names)

    if role == "cylinder" and have("bore", "rod"):
        b, r = data["bore"], data["rod"]
        if data.get("double_rod") is False:
            out["area"] = (math.pi / 4 * b**2, "π/4·bore² (piston side of a single-rod cylinder)")
            out["annulus_area"] = (math.pi / 4 * (b**2 - r**2), "π/4·(bore² − rod²)")
        else:
            out["area"] = (math.pi / 4 * (b**2 - r**2), "π/4·(bore² − rod²)")
    if role == "pump" and have("displacement", "max_speed"):
        out["max_flow"] = (data["displacement"] * data["max_speed"], "V_g · n_max")
    if role == "servo_valve":
        if have("rated_flow", "rated_pressure_drop"):
            out["flow_coefficient"] = (
                catalog_flow_coefficient(data["rated_flow"], data["rated_pressure_drop"]),
                "Q_n / √Δp_n")
        for kind in ("internal", "pilot"):
            q, p = f"{kind}_leakage_flow", f"{kind}_leakage_pressure"
            if have(q, p):
                out[f"{kind}_leakage_coefficient"] = (data[q] / math.sqrt(data[p]), "q / √p")
    if role == "accumulator" and have("inlet_diameter"):
        out["inlet_area"] = (math.pi / 4 * data["inlet_diameter"] ** 2, "π/4·d²")
    if role == "reservoir" and have("low_pressure_area", "high_pressure_area"):
        out["area_ratio"] = (data["high_pressure_area"] / data["low_pressure_area"], "A_S / A_T")
    return out


def _check_role(
    role: str, data: Mapping[str, Any], file: str, where: str,
    raw: Mapping[str, Any] | None = None,
) -> None:
    if role == "cylinder":
        if data["rod"] >= data["bore"]:
            raise _err("rod diameter must be smaller than the bore", file, where, "rod",
                       value=f"{data['rod'] * 1e3:g} mm",
                       expected=f"< bore {data['bore'] * 1e3:g} mm")
        if "stroke" not in data and "stroke_max" not in data:
            raise _err("missing field", file, where, "stroke",
                       expected="the part's stroke (\"500 mm\") or the series' stroke_max")
        lo, hi = data.get("stroke_min"), data.get("stroke_max")
        if lo is not None and hi is not None and lo > hi:
            raise _err("shortest stroke above the longest", file, where, "stroke_min",
                       value=f"{lo * 1e3:g} mm", expected=f"≤ stroke_max {hi * 1e3:g} mm")
        if data["double_rod"] is True and "annulus_area" in data:
            raise _err("a double-rod cylinder's area is its annulus", file, where,
                       "annulus_area", expected="no annulus_area (give area), or "
                                                "double_rod = false")
        if "mass_per_stroke" in data and not ("mass" in data and "stated_stroke" in data):
            raise _err("mass_per_stroke needs the mass at a stated stroke", file, where,
                       "mass_per_stroke", expected="mass and stated_stroke too")
        if "stated_stroke" in data and "stroke" in data:
            raise _err("stated_stroke belongs to a family (no fixed stroke)", file, where,
                       "stated_stroke", expected="no stated_stroke on a part of fixed stroke")
    if role == "servo_valve":
        lo, hi = data.get("radial_clearance_min"), data.get("radial_clearance_max")
        if lo is not None and hi is not None and lo > hi:
            raise _err("smallest clearance exceeds the largest", file, where,
                       "radial_clearance_min", value=lo, expected=f"≤ {hi} m")
        z = data.get("damping_ratio")
        if z is not None and z > 10:
            raise _err("implausible damping ratio", file, where, "damping_ratio", value=z,
                       expected="a ratio such as \"0.9\" (dimensionless)")
    if role == "reservoir" and data["high_pressure_area"] >= data["low_pressure_area"]:
        raise _err("the high-pressure (system) area must be smaller than the reservoir area",
                   file, where, "high_pressure_area",
                   value=f"{data['high_pressure_area']:g} m²",
                   expected=f"< low_pressure_area {data['low_pressure_area']:g} m²")
    if role == "relief_valve":
        lo = data.get("setting_min")
        if lo is not None and lo > data["pressure_stage"]:
            raise _err("lowest setting above the pressure stage", file, where, "setting_min",
                       value=lo, expected=f"≤ pressure_stage {data['pressure_stage']:g} Pa")
    for name, (value, formula) in derived_values(role, data).items():
        stated = data.get(name)
        if isinstance(stated, float) and abs(stated - value) > DERIVED_TOLERANCE * abs(value):
            spec = FIELDS[role][name]
            shown = to_unit(value, spec.unit, spec.display) if spec.display != spec.unit else value
            raise _err(f"inconsistent with its inputs ({formula})", file, where, name,
                       value=(raw or {}).get(name, stated),
                       expected=f"{shown:.4g} {spec.display} within {DERIVED_TOLERANCE:.0%}")


def _stroke_mm(stroke: float) -> int:
    """A stroke [m] in whole millimetres, rounded up (ordering codes carry whole mm)."""
    return int(math.ceil(round(stroke * 1e3, 6)))


def family_stroke(part: Part, stroke: float) -> float | None:
    """The stroke [m] a cylinder family is ordered with for a required ``stroke`` [m]:
    the required stroke rounded up to a whole millimetre (ordering codes carry mm), at least
    the family's ``stroke_min``; None when it is above ``stroke_max`` (or ``part`` has a
    fixed stroke)."""
    if part.role != "cylinder" or part.get("stroke") is not None:
        return None
    lo, hi = part.get("stroke_min"), part.get("stroke_max")
    mm = _stroke_mm(stroke)
    if lo is not None:
        mm = max(mm, _stroke_mm(lo))
    if hi is not None and mm > round(hi * 1e3, 6):
        return None
    return mm / 1e3


def order_cylinder(part: Part, stroke: float) -> Part:
    """``part`` ordered at the stroke :func:`family_stroke` gives for ``stroke`` [m].

    A part of fixed stroke, or a family that cannot be ordered that long, is returned
    unchanged (its stroke criterion then decides).  The ordered part's id is
    ``<family id>-<stroke in mm>``, its ``type_code`` the ordering code with ``{stroke}``
    filled in, its ``stroke`` the ordered one (``sources.stroke`` says so) and its
    ``family`` the family's id; a mass follows ``mass_per_stroke`` (else it is kept only
    at ``stated_stroke``, as the oil volume is).
    """
    chosen = family_stroke(part, stroke)
    if chosen is None:
        return part
    mm = _stroke_mm(chosen)
    table = copy.deepcopy(dict(part.raw))
    table["id"] = f"{part.id}-{mm}"
    code = part.type_code
    table["type_code"] = (code.replace("{stroke}", str(mm)) if "{stroke}" in code
                          else f"{code}, stroke {mm} mm")
    table["stroke"] = f"{mm} mm"
    table["family"] = part.id
    if part.description:
        table["description"] = f"{part.description}; ordered at {mm} mm"
    sources: dict[str, Any] = dict(part.sources)
    lo, hi = part.get("stroke_min"), part.get("stroke_max")
    rng = ((f"{lo * 1e3:g} … " if lo is not None else "up to ")
           + (f"{hi * 1e3:g} mm" if hi is not None else "any length"))
    sources["stroke"] = (f"ordered by hydsize: the required stroke rounded up to a whole mm, "
                         f"within the family {part.id}'s range {rng} ({part.field_source('stroke_max')})")
    derived: dict[str, Any] = dict(part.derived)
    stated = part.get("stated_stroke")
    per = part.get("mass_per_stroke")
    mass = part.get("mass")
    at_stated = stated is not None and abs(stated - chosen) < 5e-4
    for k in ("stated_stroke", "mass_per_stroke"):
        table.pop(k, None)
        sources.pop(k, None)
    if mass is not None and per is not None and stated is not None:
        table["mass"] = f"{mass + per * (chosen - stated):.6g} kg"
        derived["mass"] = (f"mass {mass:g} kg at {stated * 1e3:g} mm + {per:g} kg/m × "
                           f"(stroke − {stated * 1e3:g} mm) ({part.field_source('mass_per_stroke')})")
        sources.pop("mass", None)
    elif not at_stated:
        for k in ("mass", "oil_volume"):
            table.pop(k, None)
            sources.pop(k, None)
            derived.pop(k, None)
    if not at_stated:
        table.pop("oil_volume", None)
        sources.pop("oil_volume", None)
    table["sources"] = sources
    if derived:
        table["derived"] = derived
    return parse_part(table, role="cylinder", file=part.origin, where=f"ordered {table['id']}")
