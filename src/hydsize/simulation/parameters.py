"""All parameters of the simulated circuit, in one frozen record (docs/model.md §3, §3.9).

:class:`CircuitParameters` is composed of one frozen dataclass per component (defined with its
physics in :mod:`hydsize.components`) plus the lines, the load and the numerics.  Every field
carries ``metadata = {"unit", "display", "doc", "source"}``; :func:`parameter_fields` lists them
for the docs and the design-file writer.  SI floats throughout; pressures gauge.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from hydsize.atmosphere import SEA_LEVEL_PRESSURE, ambient_pressure
from hydsize.components._param import (
    REQUIRED,
    PlausibleRange,
    check_choice,
    check_range,
    choice_index,
    choice_names,
    param,
)
from hydsize.components.accumulator import AccumulatorParameters
from hydsize.components.controller import ControllerParameters
from hydsize.components.cylinder import CylinderParameters
from hydsize.components.pump import CONTROL_COMPENSATED, RELIEF_MARGIN, PumpParameters
from hydsize.components.relief_valve import ReliefCalibration, ReliefValveParameters, calibrate
from hydsize.components.reservoir import ReservoirParameters, estimated_piston_mass
from hydsize.components.seal import SealParameters
from hydsize.components.servo_valve import MOOG_RATED_PRESSURE_DROP, ServoValveParameters
from hydsize.errors import InputError, ParameterError, ParameterInputError
from hydsize.fluid import Fluid, fluid_properties

#: Display units, docs and sources of :class:`hydsize.fluid.Fluid` (whose defaults live there).
FLUID_METADATA: dict[str, dict[str, Any]] = {
    "bulk_modulus": {
        "display": "GPa", "doc": "effective bulk modulus β",
        "source": "hydsize.fluid.BULK_MODULUS: Wolfram SystemModeler Hydraulic.Media oil "
                  "record, 1.4 GPa (docs/model.md §3.9: 1–1.5 GPa)",
        "plausible": PlausibleRange(1.0e9, 1.6e9, "the effective β of an aircraft fluid with "
                                                  "air and hoses, 1–1.5 GPa (docs/model.md "
                                                  "§3.9), to the pure oil's 1.6 GPa; the "
                                                  "[tolerances] default")},
    "density": {
        "display": "kg/m**3", "doc": "density ρ",
        "source": "hydsize.fluid.DENSITY: same record, 850 kg/m³ (docs/model.md §3.9)"},
    "discharge_coefficient": {
        "display": "1", "doc": "orifice discharge coefficient c_d",
        "source": "hydsize.fluid.DISCHARGE_COEFFICIENT: von Mises π/(π+2) = 0.611 "
                  "(Merritt 1967 §3.4; docs/model.md §3.9 0.6–0.7)",
        "plausible": PlausibleRange(0.6, 0.7, "sharp-edged orifices, docs/model.md §3.9")},
    "kinematic_viscosity": {
        "display": "mm**2/s", "doc": "kinematic viscosity ν (laminar leakages, suction-line "
                                     "loss); a named [environment] fluid sets it",
        "source": "hydsize.fluid.KINEMATIC_VISCOSITY: Wolfram SystemModeler "
                  "Hydraulic.Media.Oil record, 46 mm²/s"},
}


@dataclass(frozen=True)
class LineParameters:
    """Line and node volumes not belonging to a component (docs/model.md §3.6, §3.9)."""

    supply_volume: float = param(
        1.13e-4, unit="m**3", display="L",
        doc="volume V_pS of node S: pump delivery line, accumulator and relief connections",
        source="hydsize choice: 1 m of 12 mm bore tube (assumed installation)",
        plausible=(5.65e-5, 2.26e-4, "half to twice the assumed 1 m of 12 mm tube"))
    return_volume: float = param(
        1.13e-4, unit="m**3", display="L",
        doc="return line volume V_pT added to the reservoir chamber (node T)",
        source="hydsize choice: 1 m of 12 mm bore tube (assumed installation)",
        plausible=(5.65e-5, 2.26e-4, "half to twice the assumed 1 m of 12 mm tube"))
    suction_volume: float = param(
        1.13e-4, unit="m**3", display="L",
        doc="suction line volume added to the pump suction chamber",
        source="hydsize choice: 1 m of 12 mm bore tube (assumed installation)",
        plausible=(5.65e-5, 2.26e-4, "half to twice the assumed 1 m of 12 mm tube"))
    cylinder_line_volume: float = param(
        3.9e-5, unit="m**3", display="L",
        doc="volume of each valve-to-cylinder line (added to V_A and to V_B)",
        source="hydsize choice: 0.5 m of 10 mm bore tube per line (assumed installation)",
        plausible=(1.95e-5, 7.8e-5, "half to twice the assumed 0.5 m of 10 mm tube"))
    suction_line_length: float = param(
        0.0, unit="m", display="m",
        doc="length L of the reservoir-to-pump suction line whose friction loss "
            "(Darcy–Weisbach, Churchill 1977 friction factor) is in series with the suction "
            "port; 0: no line loss",
        source="hydsize choice: 0, as the thesis's model (no line loss); give the "
               "installation's length",
        plausible=(0.0, 1.0, "no line (the thesis's model) to 1 m of suction line, an "
                             "assumed installation"))
    suction_line_bore: float = param(
        12e-3, unit="m", display="mm", doc="inner diameter D of the suction line",
        source="hydsize choice: 12 mm, the tube of suction_volume (assumed installation)",
        plausible=(8e-3, 16e-3, "the 8 … 16 mm tubes of a small circuit (assumed "
                                "installation)"))
    suction_line_roughness: float = param(
        1.5e-6, unit="m", display="mm", doc="absolute wall roughness ε of the suction line",
        source="drawn tubing 0.0015 mm (Moody, Trans. ASME 66, 1944, roughness chart)")

    def __post_init__(self) -> None:
        for name in ("supply_volume", "return_volume", "suction_volume", "cylinder_line_volume"):
            check_range(self, name, low=0.0, low_inclusive=True, high=1.0)
        check_range(self, "suction_line_length", low=0.0, low_inclusive=True, high=1000.0)
        check_range(self, "suction_line_bore", low=1e-4, high=1.0)
        check_range(self, "suction_line_roughness", low=0.0, low_inclusive=True, high=1e-2)


#: Options of ``load.retraction`` (stored as their index): how the load acts on retraction.
LOAD_RETRACTION_OPTIONS = ("aided", "opposed")
LOAD_RETRACTION_AIDED = float(LOAD_RETRACTION_OPTIONS.index("aided"))
LOAD_RETRACTION_OPPOSED = float(LOAD_RETRACTION_OPTIONS.index("opposed"))


@dataclass(frozen=True)
class LoadParameters:
    """External load and environment (docs/model.md §0, §3.1)."""

    external_force: float = param(unit="N", display="N",
                                  doc="external load F_L, opposing +x_c (constant unless the "
                                      "scenario gives a load column)")
    altitude: float = param(
        0.0, unit="m", display="m", doc="altitude of operation (ISA) for the ambient pressure",
        source="hydsize choice: sea level, ISA 101 325 Pa (docs/model.md §0)")
    retraction: float = param(
        "aided", unit="1", display="1", choices=LOAD_RETRACTION_OPTIONS,
        doc="\"aided\": the constant load F_L opposes extension and aids retraction; "
            "\"opposed\": the load opposes every move, F_L after an extending move of the "
            "reference and −retraction_force after a retracting one (docs/model.md §3.1)",
        source="thesis: one constant load opposing extension (\"aided\")")
    retraction_force: float = param(
        0.0, unit="N", display="N",
        doc="load opposing retraction F_R with retraction = \"opposed\" (pushes +x_c)",
        source="requirements load.retraction_force; 0 without one")

    def __post_init__(self) -> None:
        check_range(self, "external_force", low=-1e8, high=1e8)
        check_range(self, "altitude", low=-500.0, low_inclusive=True, high=20_000.0)
        check_choice(self, "retraction")
        check_range(self, "retraction_force", low=0.0, low_inclusive=True, high=1e8)

    @property
    def ambient_pressure(self) -> float:
        """Ambient absolute pressure [Pa] at ``altitude`` (ISA)."""
        return ambient_pressure(self.altitude)


@dataclass(frozen=True)
class NumericsParameters:
    """Regularisations of the model (docs/model.md §3.8); none is a physical datum."""

    transition_pressure: float = param(
        1.0e4, unit="Pa", display="bar",
        doc="orifice laminar/turbulent transition p_tr of s(Δp) = Δp/(Δp²+p_tr²)^¼ (§3.8)",
        source="hydsize choice: 0.1 bar (0.14 % of p_S); flow within 0.25 % of the √ law "
               "above 1 bar")
    end_stop_stiffness: float = param(
        1.0e8, unit="N/m", display="N/mm",
        doc="contact stiffness of the cylinder end stops and the reservoir piston stops",
        source="hydsize choice: 0.1 mm penetration under 10 kN, rigid compared with the oil")
    seat_stiffness: float = param(
        1.0e7, unit="N/m", display="N/mm", doc="contact stiffness of the relief poppet seat",
        source="hydsize choice: 9 µm penetration under the thesis spring preload (88 N)")
    contact_damping_ratio: float = param(
        0.7, unit="1", display="1",
        doc="damping of every contact, ratio of critical on the contacting mass",
        source="hydsize choice: no bounce at the stops")
    contact_smoothing_depth: float = param(
        1.0e-5, unit="m", display="mm",
        doc="penetration over which a contact's damping fades in (continuous force)",
        source="hydsize choice: 10 µm")
    accumulator_empty_volume: float = param(
        1.0e-7, unit="m**3", display="cm**3",
        doc="fluid volume over which an empty accumulator's outflow fades to zero",
        source="hydsize choice: 0.1 cm³, 0.03 % of the thesis accumulator")

    def __post_init__(self) -> None:
        check_range(self, "transition_pressure", low=0.0, high=1e7)
        check_range(self, "end_stop_stiffness", low=0.0, high=1e12)
        check_range(self, "seat_stiffness", low=0.0, high=1e12)
        check_range(self, "contact_damping_ratio", low=0.0, low_inclusive=True, high=100.0)
        check_range(self, "contact_smoothing_depth", low=0.0, high=1.0)
        check_range(self, "accumulator_empty_volume", low=0.0, high=1.0)


#: Section name → dataclass, in circuit order.  Section names are CircuitParameters fields.
SECTIONS: dict[str, type] = {
    "fluid": Fluid,
    "cylinder": CylinderParameters,
    "servo_valve": ServoValveParameters,
    "accumulator": AccumulatorParameters,
    "pump": PumpParameters,
    "relief_valve": ReliefValveParameters,
    "reservoir": ReservoirParameters,
    "reservoir_seals": SealParameters,
    "controller": ControllerParameters,
    "lines": LineParameters,
    "load": LoadParameters,
    "numerics": NumericsParameters,
}


@dataclass(frozen=True, order=True)
class ParameterKey:
    """One simulator parameter, ``section.field`` of docs/simulation.md's table.

    The typed name every layer passes for a parameter to change (the sweep's varied
    parameters, the robustness corners, the assumption ledger's runs, the overrides of a
    design's assembly): made only for a known section and field, so a wrong name fails
    where it is made, with the closest known name.  ``str(key)`` is ``"section.field"``.

    Raises
    ------
    InputError
        An unknown section or field, naming ``simulation.<section>.<field>``.
    """

    section: str
    field: str

    def __post_init__(self) -> None:
        cls = SECTIONS.get(self.section)
        if cls is None:
            raise InputError("unknown simulation section", key=f"simulation.{self.section}",
                             hint=_suggest(self.section, list(SECTIONS)))
        names = [f.name for f in dataclasses.fields(cls)]
        if self.field not in names:
            raise InputError("unknown parameter", key=f"simulation.{self}",
                             hint=_suggest(self.field, names))

    @classmethod
    def parse(cls, name: str) -> ParameterKey:
        """The key of ``"section.field"``."""
        sec, _, fld = name.partition(".")
        return cls(sec, fld)

    def __str__(self) -> str:
        return f"{self.section}.{self.field}"

    @property
    def file_key(self) -> str:
        """``simulation.<section>.<field>``, the design file's key."""
        return f"simulation.{self}"

    @property
    def unit(self) -> str:
        """The SI unit of the stored float (``"1"`` for a choice's index)."""
        f = _field_named(self.section, self.field)
        assert f is not None  # checked when the key was made
        return str(_field_meta(self.section, f).get("unit", "1"))

    @property
    def choices(self) -> tuple[str, ...] | None:
        """The option names of a choice parameter, else None."""
        return choice_field(self.section, self.field)

    def label(self, value: float) -> str | float:
        """``value`` as files and reports show it (:func:`choice_label`)."""
        return choice_label(self.section, self.field, value)


@dataclass(frozen=True)
class CircuitParameters:
    """The whole circuit of docs/model.md §1, SI floats, pressures gauge."""

    fluid: Fluid
    cylinder: CylinderParameters
    servo_valve: ServoValveParameters
    accumulator: AccumulatorParameters
    pump: PumpParameters
    relief_valve: ReliefValveParameters
    reservoir: ReservoirParameters
    controller: ControllerParameters
    lines: LineParameters
    load: LoadParameters
    numerics: NumericsParameters = dataclasses.field(default_factory=NumericsParameters)
    #: The bootstrap piston's two seals (components/seal.py; issue 19).
    reservoir_seals: SealParameters = dataclasses.field(default_factory=SealParameters)
    #: The data-sheet fit that set the relief valve's cracking pressure and spring rate
    #: (``[simulation.relief_valve] datasheet_points``), None without one.
    relief_calibration: ReliefCalibration | None = None

    def __post_init__(self) -> None:
        for name, cls in SECTIONS.items():
            if not isinstance(getattr(self, name), cls):
                raise ParameterError(
                    f"CircuitParameters.{name} must be a {cls.__name__}, "
                    f"got {type(getattr(self, name)).__name__}")
        if self.relief_valve.spring_precompression <= 0.0:  # pragma: no cover - guarded above
            raise ParameterError("relief valve spring precompression must be > 0 m")
        pu, rv = self.pump, self.relief_valve
        if pu.control == CONTROL_COMPENSATED:
            need = (1.0 + RELIEF_MARGIN) * pu.compensator_setting
            if rv.cracking_pressure < need * (1.0 - 1e-12):
                raise ParameterError(
                    f"simulation.relief_valve.cracking_pressure = {rv.cracking_pressure / 1e5:.4g} "
                    f"bar is too low for a pressure-compensated pump set at "
                    f"{pu.compensator_setting / 1e5:.4g} bar: the relief is then a safety valve "
                    f"at least {RELIEF_MARGIN:.0%} above the compensator setting, ≥ "
                    f"{need / 1e5:.4g} bar (raise it, or lower simulation.pump."
                    "compensator_setting)")
        aa = self.reservoir.area_ratio
        if not (0.0 < aa < 1.0):  # pragma: no cover - guarded by ReservoirParameters
            raise ParameterError(f"reservoir area ratio {aa:g} must be in (0, 1)")

    def value(self, key: ParameterKey) -> float:
        """The stored SI float of parameter ``key`` (a choice's index)."""
        return float(getattr(getattr(self, key.section), key.field))

    def with_values(self, values: Mapping[ParameterKey, float]) -> CircuitParameters:
        """A copy with the parameters of ``values`` changed (SI floats; a choice by its name
        or stored index): ``p.with_values({ParameterKey("fluid", "bulk_modulus"): 1.2e9})``.

        Raises
        ------
        ParameterError
            A value out of its parameter's range (the section's dataclass checks it).
        """
        sections: dict[str, dict[str, float]] = {}
        for key, v in values.items():
            sections.setdefault(key.section, {})[key.field] = v
        return self.replace(**sections) if sections else self

    def replace(self, **sections: Mapping[str, float]) -> CircuitParameters:
        """A copy with some fields changed: ``p.replace(reservoir={"damping_ratio": 0.3})``."""
        kw: dict[str, Any] = {}
        for sec, changes in sections.items():
            if sec not in SECTIONS:
                raise InputError("unknown section", key=f"simulation.{sec}",
                                 hint=_suggest(sec, list(SECTIONS)))
            obj = getattr(self, sec)
            ch = {f.name: f for f in dataclasses.fields(obj)}
            given = dict(changes)
            for k, v in given.items():
                names = choice_names(ch[k]) if k in ch else None
                if names is not None:
                    given[k] = choice_index(names, v, f"simulation.{sec}.{k}")
            kw[sec] = dataclasses.replace(obj, **given)
        return dataclasses.replace(self, **kw)


def _field_meta(section: str, f: dataclasses.Field) -> dict[str, Any]:
    md = dict(f.metadata)
    if section == "fluid":
        md = {"unit": f.metadata.get("unit", "1"), **FLUID_METADATA[f.name]}
    return md


def _field_named(section: str, name: str) -> dataclasses.Field[Any] | None:
    """The dataclass field ``section.name`` of :data:`SECTIONS`, None if there is none."""
    cls = SECTIONS.get(section)
    if cls is None:
        return None
    return next((f for f in dataclasses.fields(cls) if f.name == name), None)


def choice_field(section: str, name: str) -> tuple[str, ...] | None:
    """The option names of ``section.name`` if it is a choice parameter, else None."""
    f = _field_named(section, name)
    return None if f is None else choice_names(f)


def choice_label(section: str, name: str, value: float) -> str | float:
    """A stored value as files and reports show it: a choice parameter's name for its index
    (``cylinder.friction_model`` 1.0 → ``"polynomial"``), any other value as the float."""
    options = choice_field(section, name) or ()
    i = int(value)
    return options[i] if float(i) == value and 0 <= i < len(options) else float(value)


def default_plausible(section: str, name: str) -> PlausibleRange | None:
    """The plausible range of ``section.name``'s default when that default is an assumption
    (``param(..., plausible=...)``), else None."""
    f = _field_named(section, name)
    return None if f is None else _field_meta(section, f).get("plausible")


def default_ranges(p: CircuitParameters) -> dict[ParameterKey, PlausibleRange]:
    """The plausible range of every parameter of ``p`` that holds its assumed default, by
    parameter: the assumption ledger's ranges of a circuit built without a design
    (``thesis_as_built_parameters()``, the API); a design's own are its file's
    ``[assumptions]`` (``LoadedDesign.assumptions``)."""
    out: dict[ParameterKey, PlausibleRange] = {}
    for sec, cls in SECTIONS.items():
        obj = getattr(p, sec)
        for f in dataclasses.fields(cls):
            rng = _field_meta(sec, f).get("plausible")
            if rng is not None and f.default is not dataclasses.MISSING \
                    and float(getattr(obj, f.name)) == float(f.default):
                out[ParameterKey(sec, f.name)] = rng
    return out


@dataclass(frozen=True)
class Assumption:
    """One assumed parameter: its nominal value and plausible range (SI)."""

    section: str
    field: str
    nominal: float
    low: float
    high: float
    reason: str
    unit: str

    @property
    def parameter(self) -> ParameterKey:
        """The simulator parameter assumed."""
        return ParameterKey(self.section, self.field)

    @property
    def key(self) -> str:
        """``simulation.<section>.<field>``, the design file's key."""
        return self.parameter.file_key

    def to_json(self) -> dict[str, Any]:
        return {"parameter": self.key, "nominal": self.nominal, "range": [self.low, self.high],
                "unit": self.unit, "reason": self.reason}


def assumed_parameters(circuit: CircuitParameters,
                       ranges: Mapping[ParameterKey, PlausibleRange], *,
                       file: str | None = None) -> tuple[Assumption, ...]:
    """The assumption ledger's parameters (hydsize.assumptions): every range of ``ranges``
    (by parameter, in their order) with ``circuit``'s nominal value, checked.

    Raises
    ------
    InputError
        Naming ``assumptions.<section>.<field>``: a choice parameter (its options are model
        choices, not a range), a range that excludes the nominal value, or an end the
        parameter refuses (a negative friction, a temperature below absolute zero, …).
    """
    out = []
    for assumed, rng in ranges.items():
        key = f"assumptions.{assumed}"
        if assumed.choices is not None:
            raise InputError("a choice has no range", file=file, key=key,
                             expected="a numeric parameter")
        nominal = circuit.value(assumed)
        unit = assumed.unit
        if not rng.contains(nominal):
            raise InputError("the range excludes the nominal value", file=file, key=key,
                             value=f"[{rng.low:g}, {rng.high:g}] {unit}",
                             expected=f"a range containing the design's {nominal:g} {unit}",
                             hint=f"Widen the range to the value, or remove {key} if the "
                                  f"value is no longer an assumption (its [provenance."
                                  f"{assumed.section}] names its source)")
        for end in (rng.low, rng.high):
            try:
                circuit.with_values({assumed: end})
            except ParameterError as exc:
                raise InputError(f"an end of the range is not a valid value ({exc})",
                                 file=file, key=key, value=end) from None
        out.append(Assumption(assumed.section, assumed.field, nominal, rng.low, rng.high,
                              rng.reason, unit))
    return tuple(out)


#: The one non-float key of the simulation sections: data-sheet (flow, pressure) points.
DATASHEET_KEY = ("relief_valve", "datasheet_points")


def parameter_fields() -> list[tuple[str, str, str, str, float | None, str, str]]:
    """Every parameter: (section, field, SI unit, display unit, default or None, doc, source)."""
    rows = []
    for section, cls in SECTIONS.items():
        for f in dataclasses.fields(cls):
            md = _field_meta(section, f)
            default = None if f.default is dataclasses.MISSING else float(f.default)
            source = md.get("source", REQUIRED) if default is not None else REQUIRED
            rows.append((section, f.name, md["unit"], md["display"], default, md["doc"], source))
    return rows


def _suggest(name: str, choices: list[str]) -> str:
    close = difflib.get_close_matches(name, choices, n=1, cutoff=0.5)
    if close:
        return f"Did you mean '{close[0]}'?"
    return "Known names: " + ", ".join(choices) + "."


def circuit_from_sections(sections: Mapping[str, Mapping[str, float]], *,
                          file: str | None = None) -> CircuitParameters:
    """Build :class:`CircuitParameters` from SI floats keyed by section and field.

    Missing fields take their default; an unknown section or key, or a missing field that has
    no default, raises :class:`~hydsize.errors.InputError` naming ``simulation.<section>.<key>``
    (with the closest known name).  A value out of its range raises
    :class:`~hydsize.errors.ParameterInputError` (an ``InputError`` and a ``ParameterError``)
    naming ``simulation.<section>.<field>``.
    """
    for sec in sections:
        if sec not in SECTIONS:
            raise InputError("unknown simulation section", file=file, key=f"simulation.{sec}",
                             hint=_suggest(sec, list(SECTIONS)))
    built: dict[str, Any] = {}
    points: Any = None
    for sec, cls in SECTIONS.items():
        given = dict(sections.get(sec, {}))
        if sec == DATASHEET_KEY[0] and DATASHEET_KEY[1] in given:
            points = given.pop(DATASHEET_KEY[1])
        fields = {f.name: f for f in dataclasses.fields(cls)}
        names = list(fields)
        for key, value in given.items():
            if key not in names:
                raise InputError("unknown parameter", file=file, key=f"simulation.{sec}.{key}",
                                 hint=_suggest(key, names))
            options = choice_names(fields[key])
            if options is not None:
                try:
                    given[key] = choice_index(options, value, f"simulation.{sec}.{key}")
                except ParameterError:
                    raise InputError("unknown option", file=file, key=f"simulation.{sec}.{key}",
                                     value=value, expected="one of " + ", ".join(
                                         f'"{o}"' for o in options)) from None
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise InputError("not a number", file=file, key=f"simulation.{sec}.{key}",
                                 value=value, expected="an SI float")
        for f in dataclasses.fields(cls):
            if f.name not in given and f.default is dataclasses.MISSING:
                md = _field_meta(sec, f)
                raise InputError(
                    "missing parameter (it has no default)", file=file,
                    key=f"simulation.{sec}.{f.name}",
                    expected=f"{md['doc']} in {md['display']}")
        try:
            built[sec] = cls(**{k: float(v) for k, v in given.items()})
        except ParameterError as exc:
            if exc.field is None:
                raise
            raise ParameterInputError(str(exc), file=file,
                                      key=f"simulation.{sec}.{exc.field}") from None
    if points is not None:
        key = "simulation.relief_valve.datasheet_points"
        pts = _datasheet_pairs(points, key, file)
        try:
            built["relief_valve"], built["relief_calibration"] = calibrate(
                built["relief_valve"], pts, built["fluid"].discharge_coefficient,
                built["fluid"].density, key=key)
        except ParameterError as exc:
            raise InputError(str(exc).removeprefix(key + ": "), file=file, key=key) from None
    return CircuitParameters(**built)


def _datasheet_pairs(points: Any, key: str, file: str | None) -> tuple[tuple[float, float], ...]:
    expected = "a list of [flow, pressure] pairs in SI floats (m³/s, Pa gauge)"
    if not isinstance(points, (list, tuple)) or not points:
        raise InputError("not a list of points", file=file, key=key, value=points,
                         expected=expected)
    out = []
    for pt in points:
        if (not isinstance(pt, (list, tuple)) or len(pt) != 2
                or any(isinstance(v, bool) or not isinstance(v, (int, float))
                       or not math.isfinite(v) for v in pt)):
            raise InputError("not a [flow, pressure] pair", file=file, key=key, value=pt,
                             expected=expected)
        out.append((float(pt[0]), float(pt[1])))
    return tuple(out)


def circuit_to_sections(p: CircuitParameters) -> dict[str, dict[str, float]]:
    """The inverse of :func:`circuit_from_sections`: every field as an SI float (exact)."""
    out: dict[str, dict[str, float]] = {}
    for sec in SECTIONS:
        obj = getattr(p, sec)
        out[sec] = {f.name: float(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    return out


US_GALLON = 3.785411784e-3  # [m³], exact (NIST SP 811)


def thesis_as_built_parameters() -> CircuitParameters:
    """The circuit the thesis built (docs/model.md §2 parts tables, Condessa 2024 Tables 4.1–4.7).

    CGT3 MS2 50/22-500; A10VO size 18 set to 9.5 cm³ at 1500 rpm; Moog 760C262A 10 gpm
    (K_v,cat from 10 gpm at Moog's 1000 psi = 68.95 bar), 87.3 Hz, ξ 0.9, K_vin 3.63e-9, pilot 2.90e-9; DBD-NG6;
    HYDAC SM50P-0.38 (6.75 MPa gauge charged at sea level and 20 °C, Ø 12.7 mm inlet);
    Parker 3810041 (its piston pair's mass estimated from the geometry,
    :func:`~hydsize.components.reservoir.estimated_piston_mass`: the maker gives only the
    unit's 19.2 kg); F_L = 6880 N, M = 13.1 kg, relief cracking 70 bar; PI K_P = 200 V/m,
    K_i = 0.1 V/(m·s).  Everything else takes its documented default.
    """
    return CircuitParameters(
        fluid=Fluid(),
        cylinder=CylinderParameters(piston_area=1.58e-3, stroke=0.5, moving_mass=13.1),
        servo_valve=ServoValveParameters(rated_flow=10.0 * US_GALLON / 60.0,
                                         natural_frequency=87.3,
                                         rated_pressure_drop=MOOG_RATED_PRESSURE_DROP,
                                         damping_ratio=0.9,
                                         internal_leakage_coefficient=3.63e-9,
                                         pilot_leakage_coefficient=2.90e-9),
        accumulator=AccumulatorParameters(gas_volume=3.8e-4,
                                          precharge_pressure_abs=6.75e6 + SEA_LEVEL_PRESSURE,
                                          inlet_diameter=12.7e-3),
        pump=PumpParameters(displacement=9.5e-6, speed=1500.0 / 60.0, suction_port_area=7.9e-4,
                            outlet_port_area=2.8e-4, chamber_volume=6e-5),
        relief_valve=ReliefValveParameters(cracking_pressure=70e5, inlet_orifice_area=1.13e-4,
                                           poppet_mass=0.1, chamber_volume=1.63e-6,
                                           seat_diameter=4e-3, cone_angle=math.radians(60.0),
                                           spring_stiffness=22_000.0),
        reservoir=ReservoirParameters(low_pressure_area=4.8e-2, high_pressure_area=1.9e-3,
                                      piston_mass=estimated_piston_mass(4.8e-2, 1.9e-3, 0.04)),
        controller=ControllerParameters(proportional_gain=200.0, integral_gain=0.1),
        lines=LineParameters(),
        load=LoadParameters(external_force=6880.0),
        numerics=NumericsParameters(),
    )


def with_fluid(p: CircuitParameters, fluid: str, temperature: float, *,
               key: str = "environment.fluid_temperature") -> CircuitParameters:
    """``p`` with the density, kinematic viscosity and bulk modulus of ``fluid`` at
    ``temperature`` [K] (:func:`hydsize.fluid.fluid_properties`; the discharge coefficient is
    kept), and the accumulator's gas at that temperature (``accumulator.gas_temperature``:
    the gas follows the fluid).  :class:`ParameterError` outside the data.
    """
    return p.replace(fluid=fluid_properties(fluid, temperature, key=key),
                     accumulator={"gas_temperature": temperature})


def _fmt_default(value: float | None, unit: str, display: str) -> str:
    if value is None:
        return "—"
    if display in ("1", unit):
        return f"{value:.6g}"
    from hydsize.units import to_unit

    return f"{to_unit(value, unit, display):.6g} {display}"


def parameter_table_markdown() -> str:
    """The parameter table of docs/simulation.md, generated from :func:`parameter_fields`:
    every parameter with its unit, default, meaning, source and — for an assumption or an
    estimate — its plausible range and the reason (the assumption ledger's, issue 19)."""
    lines = ["| section.field | SI unit | default | meaning | source of the default | "
             "plausible range (reason) |",
             "| --- | --- | --- | --- | --- | --- |"]
    for sec, name, unit, display, default, doc, source in parameter_fields():
        cell = lambda s: s.replace("|", "\\|")  # noqa: E731
        options = choice_field(sec, name)
        shown = (_fmt_default(default, unit, display) if options is None or default is None
                 else f'"{options[int(default)]}" (' + " \\| ".join(options) + ")")
        rng = default_plausible(sec, name)
        span = ("" if rng is None else
                f"{_fmt_default(rng.low, unit, display)} … {_fmt_default(rng.high, unit, display)}"
                f" ({cell(rng.reason)})")
        lines.append(f"| `{sec}.{name}` | {'choice' if options else unit} | {shown} | "
                     f"{cell(doc)} | {cell(source)} | {span} |")
    return "\n".join(lines)
