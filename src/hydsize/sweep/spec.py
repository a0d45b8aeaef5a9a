"""Sweep specification files and the ``--vary`` short form (docs/sweep.md §1).

A spec is TOML::

    [sweep]
    method = "lhs"            # grid | monte-carlo | lhs | sobol
    samples = 200             # runs (monte-carlo, lhs) or base samples N (sobol: N·(k+2) runs)
    seed = 1
    scenario = "step"         # step | aileron | aileron-full | a CSV file (relative to the spec)
    duration = "10 s"
    initial = "equilibrium"   # or "startup"

    [vary]
    "simulation.fluid.bulk_modulus" = {low = "1.0 GPa", high = "1.6 GPa", steps = 4}
    "simulation.load.external_force" = {nominal = "6880 N", tolerance = "20 %", distribution = "normal"}
    "simulation.servo_valve.internal_leakage_coefficient" = {factor = [0.5, 3.0]}
    "simulation.controller.proportional_gain" = ["150 V/m", "200 V/m", "250 V/m"]

Every value is parsed here, at the boundary, into SI floats; nothing is written before the
whole spec is valid.  Errors name the file and the key (``vary."simulation.x.y".low``).
"""

from __future__ import annotations

import difflib
import math
import re
import unicodedata
import warnings
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydsize.errors import InputError, InputWarning
from hydsize.ranges import DURATION, RTOL
from hydsize.simulation.parameters import ParameterKey, choice_field, parameter_fields
from hydsize.units import parse_number, parse_quantity

METHODS = ("grid", "monte-carlo", "lhs", "sobol")
INITIALS = ("equilibrium", "startup")
SWEEP_KEYS = ("method", "samples", "seed", "scenario", "duration", "initial", "rtol")
TOP_KEYS = ("sweep", "vary")
#: Kinds of a varied parameter.
VALUES, RANGE, FACTOR, TOLERANCE = "values", "range", "factor", "tolerance"
RANGE_DISTRIBUTIONS = ("uniform", "log-uniform")
TOLERANCE_DISTRIBUTIONS = ("uniform", "normal")
#: Keys of one ``[vary]`` entry table (how an unquoted dotted key's nested tables end).
ENTRY_KEYS = ("low", "high", "steps", "factor", "nominal", "tolerance", "distribution")
#: Where entries of the short form come from, in messages: the library key ``vary`` (the
#: CLI's ``--vary``, hydsize.errors.renamed_message).
VARY_OPTION = "vary"
#: A normal tolerance is a ±3σ band: 99.73 % of the samples fall inside it (hydsize choice,
#: the usual reading of a ± tolerance in tolerance stack-up analysis).
NORMAL_TOLERANCE_SIGMAS = 3.0


@dataclass(frozen=True)
class Varied:
    """One varied parameter, SI.

    ``kind``: ``values`` (a list), ``range`` (low…high), ``factor`` (low…high times the
    design's value, resolved by :meth:`resolve`), ``tolerance`` (nominal ± tolerance).
    """

    key: str                      # simulation.<section>.<field>
    section: str
    name: str
    unit: str                     # SI unit of the field
    display: str                  # display unit of the field
    kind: str
    values: tuple[float, ...] = ()
    low: float = math.nan
    high: float = math.nan
    steps: int | None = None
    distribution: str = "uniform"
    nominal: float = math.nan
    tolerance: float = math.nan   # absolute, SI [unit]
    #: The option names of a choice parameter (``values`` are their indices), else empty.
    choices: tuple[str, ...] = ()
    #: Where the entry was written: the spec file, or ``vary`` (for messages).
    source: str = ""

    @property
    def parameter(self) -> ParameterKey:
        """The simulator parameter varied."""
        return ParameterKey(self.section, self.name)

    @property
    def where(self) -> str:
        """The entry's key in messages: ``vary."simulation.x.y"``."""
        return f'vary."{self.key}"'

    def resolve(self, design_value: float) -> Varied:
        """A ``factor`` entry becomes a ``range`` around the design's value.

        Raises
        ------
        InputError
            For a design value of 0 (every factor of it is 0: the runs would be identical)
            or a non-finite one.
        """
        if self.kind != FACTOR:
            return self
        if design_value == 0.0 or not math.isfinite(design_value):
            raise InputError(
                "a factor of the design's value, which is 0: every run would be the same",
                file=self.source or None, key=f"{self.where}.factor",
                value=f"x{self.low:g}..x{self.high:g} of {design_value:g} {self.unit}",
                expected=f'a range with units instead, e.g. {{low = "…", high = "…"}} '
                         f'(on the command line {self.key}=LOW..HIGH:STEPS)')
        lo, hi = sorted((self.low * design_value, self.high * design_value))
        return Varied(self.key, self.section, self.name, self.unit, self.display, RANGE,
                      low=lo, high=hi, steps=self.steps, distribution=self.distribution,
                      source=self.source)

    def describe(self) -> dict[str, Any]:
        """A plain dict of what is varied (for sweep.json and --json)."""
        d: dict[str, Any] = {"key": self.key, "unit": self.unit, "kind": self.kind}
        if self.kind == VALUES:
            d["values"] = list(self.values)
            if self.choices:
                d["names"] = [self.choices[int(i)] for i in self.values]
        elif self.kind in (RANGE, FACTOR):
            d |= {"low": self.low, "high": self.high, "distribution": self.distribution}
        else:
            d |= {"nominal": self.nominal, "tolerance": self.tolerance,
                  "distribution": self.distribution}
        if self.steps is not None:
            d["steps"] = self.steps
        return d


@dataclass(frozen=True)
class SweepSpec:
    """A parsed, validated sweep specification (SI)."""

    method: str = "grid"
    samples: int | None = None
    seed: int = 0
    scenario: str = "step"
    duration: float | None = None
    initial: str = "equilibrium"
    rtol: float | None = None
    vary: tuple[Varied, ...] = ()
    file: str = "<command line>"
    extra: Mapping[str, Any] = field(default_factory=dict)

    def describe(self) -> dict[str, Any]:
        return {"method": self.method, "samples": self.samples, "seed": self.seed,
                "scenario": self.scenario, "duration": self.duration, "initial": self.initial,
                "rtol": self.rtol, "vary": [v.describe() for v in self.vary]}


def _fields() -> dict[str, tuple[str, str, str, str]]:
    """simulation.<section>.<field> → (section, field, SI unit, display unit)."""
    return {f"simulation.{s}.{n}": (s, n, u, d) for s, n, u, d, *_ in parameter_fields()}


def _suggest(name: str, choices: Sequence[str]) -> str | None:
    close = difflib.get_close_matches(name, list(choices), n=1, cutoff=0.5)
    return f"Did you mean {close[0]!r}?" if close else None


def _unknown(what: str, name: str, choices: Sequence[str], file: str, key: str) -> InputError:
    return InputError(what, file=file, key=key, value=name,
                      expected="one of " + ", ".join(choices) if len(choices) < 12 else None,
                      hint=_suggest(name, choices))


def parameter_key(key: str, file: str, where: str | None = None) -> tuple[str, str, str, str]:
    """Validate a varied key against the design's parameters; suggest the closest."""
    fields = _fields()
    if key in fields:
        return fields[key]
    hint = _suggest(key, list(fields))
    if hint is None and not key.startswith("simulation."):
        hint = _suggest(f"simulation.{key}", list(fields))
    raise InputError("unknown parameter path", file=file, key=where or key, value=key,
                     expected="simulation.<section>.<field> of the design file "
                              "(docs/simulation.md lists them)", hint=hint)


def _quantity(value: Any, unit: str, file: str, key: str, display: str | None = None) -> float:
    """A value with units (a bare number only for dimensionless fields).

    A bare number for a dimensional key is refused with the key's own units suggested (its
    SI unit, as ``runs.csv`` writes it, and the unit the design file writes it in).
    """
    if unit == "1" and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not math.isfinite(float(value)):
            raise InputError("not a finite number", file=file, key=key, value=value)
        return float(value)
    if unit != "1":
        bare: float | None = None
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            bare = float(value)
        elif isinstance(value, str):
            try:
                bare = parse_number(value)
            except InputError:
                bare = None
        if bare is not None:
            shown = f'"{bare:g} {unit}"'
            if display and display != unit:
                shown += f' (SI) or a value in {display}, the unit the design file uses'
            raise InputError("the value has no unit (a bare number)", file=file, key=key, value=value,
                             expected=f"a string with units, e.g. {shown}")
    # signs and ranges are the component's business: an out-of-range run is a failed row
    return parse_quantity(value, unit, file=file, key=key, allow_zero=True, allow_negative=True)


def _number(value: Any, file: str, key: str, *, positive: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError("not a number", file=file, key=key, value=value,
                         expected="a plain finite number (a multiplier of the design's value)")
    if positive and value <= 0:
        raise InputError("must be positive", file=file, key=key, value=value,
                         expected="a factor > 0")
    return float(value)


def _steps(value: Any, file: str, key: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise InputError("steps must be a whole number ≥ 1", file=file, key=key, value=value)
    return value


def _check_keys(table: Mapping[str, Any], allowed: Sequence[str], file: str, where: str) -> None:
    for k in table:
        if k not in allowed:
            raise _unknown("unknown key", k, allowed, file, f"{where}.{k}" if where else k)


def _choice_entry(value: Any, options: tuple[str, ...], file: str, where: str,
                  base: dict[str, Any]) -> Varied:
    """A choice parameter is varied over a list of its option names, nothing else."""
    example = "[" + ", ".join(f'"{o}"' for o in options) + "]"
    expected = (f"a list of its names, e.g. {example} (on the command line "
                f"{base['key']}={','.join(options)})")
    if not isinstance(value, list):
        raise InputError("a choice is varied over its names: it has no range, factor or "
                         "tolerance", file=file, key=where, value=value, expected=expected)
    if not value:
        raise InputError("an empty list of values", file=file, key=where, expected=expected)
    indices = []
    for i, v in enumerate(value):
        if not isinstance(v, str) or v.strip() not in options:
            raise InputError("not one of the choice's names", file=file, key=f"{where}[{i}]",
                             value=v, expected="one of " + ", ".join(f'"{o}"' for o in options),
                             hint=_suggest(str(v).strip(), options) if isinstance(v, str)
                             else None)
        indices.append(float(options.index(v.strip())))
    return Varied(kind=VALUES, values=tuple(indices), choices=options, **base)


def parse_varied(key: str, value: Any, file: str) -> Varied:
    """One ``[vary]`` entry: a list, a range, a factor range or a tolerance; a choice
    parameter (``simulation.relief_valve.area_law``) a list of its option names."""
    section, name, unit, display = parameter_key(key, file, f'vary."{key}"')
    where = f'vary."{key}"'
    base = dict(key=key, section=section, name=name, unit=unit, display=display, source=file)
    options = choice_field(section, name)
    if options is not None:
        return _choice_entry(value, options, file, where, base)
    if isinstance(value, list):
        if not value:
            raise InputError("an empty list of values", file=file, key=where,
                             expected="at least one value with units")
        vals = tuple(_quantity(v, unit, file, f"{where}[{i}]", display)
                     for i, v in enumerate(value))
        return Varied(kind=VALUES, values=vals, **base)  # type: ignore[arg-type]
    if not isinstance(value, Mapping):
        raise InputError("cannot read this entry", file=file, key=where, value=value,
                         expected='a list ["1.0 GPa", "1.4 GPa"], a range {low = ..., high = ...}, '
                                  '{factor = [0.5, 3.0]} or {nominal = ..., tolerance = "20 %"}')
    steps = _steps(value["steps"], file, f"{where}.steps") if "steps" in value else None
    if "factor" in value:
        _check_keys(value, ("factor", "steps", "distribution"), file, where)
        fac = value["factor"]
        if not isinstance(fac, list) or len(fac) != 2:
            raise InputError("factor must be a pair [low, high]", file=file,
                             key=f"{where}.factor", value=fac, expected="e.g. [0.5, 3.0]")
        lo = _number(fac[0], file, f"{where}.factor[0]")
        hi = _number(fac[1], file, f"{where}.factor[1]")
        if lo > hi:
            raise InputError("low > high", file=file, key=f"{where}.factor", value=fac,
                             expected="[low, high] with low ≤ high")
        dist = _choice(value.get("distribution", "uniform"), RANGE_DISTRIBUTIONS, file,
                       f"{where}.distribution")
        return Varied(kind=FACTOR, low=lo, high=hi, steps=steps, distribution=dist,
                      **base)  # type: ignore[arg-type]
    if "low" in value or "high" in value:
        _check_keys(value, ("low", "high", "steps", "distribution"), file, where)
        for k in ("low", "high"):
            if k not in value:
                raise InputError(f"a range needs {k}", file=file, key=f"{where}.{k}",
                                 expected="{low = ..., high = ...} with units")
        lo = _quantity(value["low"], unit, file, f"{where}.low", display)
        hi = _quantity(value["high"], unit, file, f"{where}.high", display)
        if lo > hi:
            raise InputError("low > high", file=file, key=where,
                             value=f"low = {value['low']}, high = {value['high']}",
                             expected="low ≤ high")
        dist = _choice(value.get("distribution", "uniform"), RANGE_DISTRIBUTIONS, file,
                       f"{where}.distribution")
        if dist == "log-uniform" and lo <= 0:
            raise InputError("a log-uniform range needs low > 0", file=file, key=f"{where}.low",
                             value=value["low"])
        return Varied(kind=RANGE, low=lo, high=hi, steps=steps, distribution=dist,
                      **base)  # type: ignore[arg-type]
    if "nominal" in value:
        _check_keys(value, ("nominal", "tolerance", "steps", "distribution"), file, where)
        nom = _quantity(value["nominal"], unit, file, f"{where}.nominal", display)
        if "tolerance" not in value:
            raise InputError("a nominal value needs a tolerance", file=file,
                             key=f"{where}.tolerance", expected='e.g. tolerance = "20 %"')
        tol = _tolerance(value["tolerance"], nom, unit, file, f"{where}.tolerance")
        dist = _choice(value.get("distribution", "uniform"), TOLERANCE_DISTRIBUTIONS, file,
                       f"{where}.distribution")
        return Varied(kind=TOLERANCE, nominal=nom, tolerance=tol, steps=steps,
                      distribution=dist, **base)  # type: ignore[arg-type]
    bad = next(iter(value), "")
    if not value:
        raise InputError("an empty entry", file=file, key=where, value=value,
                         expected="a list, {low, high}, {factor} or {nominal, tolerance}")
    raise _unknown("unknown key", str(bad), ENTRY_KEYS, file, f"{where}.{bad}")


def _tolerance(value: Any, nominal: float, unit: str, file: str, key: str) -> float:
    """A tolerance as a fraction ("20 %") or in the parameter's unit ("500 N") → absolute SI."""
    from hydsize.units import ureg

    if isinstance(value, str):
        try:
            q: Any = ureg.Quantity(value.strip().replace("%", " percent"))
            relative = bool(getattr(q, "dimensionless", False))
        except Exception:
            relative = False
        if relative and unit != "1":
            frac = parse_quantity(value, "1", file=file, key=key, allow_zero=True)
            if frac < 0:
                raise InputError("must not be negative", file=file, key=key, value=value)
            return abs(nominal) * frac
    tol = _quantity(value, unit, file, key)
    if tol < 0:
        raise InputError("must not be negative", file=file, key=key, value=value)
    return tol


def _choice(value: Any, choices: Sequence[str], file: str, key: str) -> str:
    if value not in choices:
        raise _unknown("unknown value", str(value), choices, file, key)
    return str(value)


def parse_spec(doc: Mapping[str, Any], *, file: str) -> SweepSpec:
    """Validate a parsed spec document (see the module docstring)."""
    _check_keys(doc, TOP_KEYS, file, "")
    sw = doc.get("sweep", {})
    if not isinstance(sw, Mapping):
        raise InputError("must be a table", file=file, key="sweep")
    _check_keys(sw, SWEEP_KEYS, file, "sweep")
    method = _choice(sw.get("method", "grid"), METHODS, file, "sweep.method")
    samples = sw.get("samples")
    if samples is not None and (isinstance(samples, bool) or not isinstance(samples, int)
                                or samples < 1):
        raise InputError("samples must be a whole number ≥ 1", file=file, key="sweep.samples",
                         value=samples)
    seed = sw.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError("seed must be a whole number ≥ 0", file=file, key="sweep.seed",
                         value=seed)
    scenario = sw.get("scenario", "step")
    if not isinstance(scenario, str) or not scenario:
        raise InputError("not a scenario name", file=file, key="sweep.scenario", value=scenario,
                         expected="step, aileron, aileron-full or a CSV file")
    if scenario not in ("step", "aileron", "aileron-full") and file not in ("<command line>",):
        path = Path(scenario)
        if not path.is_absolute():  # a CSV is found next to the spec
            scenario = str(Path(file).parent / path)
    duration = None
    if "duration" in sw:  # the range of simulate --duration (hydsize.ranges)
        duration = DURATION.check(parse_quantity(sw["duration"], "s", file=file,
                                                 key="sweep.duration"),
                                  file=file, key="sweep.duration", shown=sw["duration"])
    initial = _choice(sw.get("initial", "equilibrium"), INITIALS, file, "sweep.initial")
    rtol = sw.get("rtol")
    if rtol is not None:  # the range of simulate --rtol
        RTOL.check(rtol, file=file, key="sweep.rtol")
    vary_doc = doc.get("vary", {})
    if not isinstance(vary_doc, Mapping):
        raise InputError("must be a table", file=file, key="vary")
    vary = tuple(parse_varied(k, v, file) for k, v in _vary_entries(vary_doc))
    return SweepSpec(method, samples, seed, scenario, duration, initial,
                     None if rtol is None else float(rtol), vary, file)


def _vary_entries(doc: Mapping[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    """The ``[vary]`` entries as (path, value).

    An unquoted dotted key (``simulation.fluid.bulk_modulus = {...}``) is read by TOML as
    nested tables; it is joined back into the same path, so it gives the same sweep as the
    quoted key.  A table is an entry when its keys are entry keys (:data:`ENTRY_KEYS`) or its
    path is a parameter.
    """
    fields = _fields()
    for k, v in doc.items():
        path = f"{prefix}.{k}" if prefix else str(k)
        nested = (isinstance(v, Mapping) and v and path not in fields
                  and not set(v) & set(ENTRY_KEYS))
        if nested:
            yield from _vary_entries(v, path)
        else:
            yield path, v


def _dash_hint(text: str, rhs: str) -> None:
    """A range written with a dash that is not ``..`` (``1 GPa–2 GPa:4``): say so."""
    for c in ("\u2013", "\u2014", "\u2012", "\u2010", "\u2212", "-"):
        head, sep, tail = rhs.partition(c)
        if not sep or ".." in rhs or "+-" in rhs or not head.strip():
            continue
        if c in ("-", "\u2212") and not (re.search(r"\d\s*[A-Za-z%]+$", head.strip())
                                         and not re.search(r"\d[eE]$", head.strip())
                                         and re.match(r"\s*\d", tail)):
            continue  # a minus sign or an exponent, not a range between two quantities
        name = unicodedata.name(c, "dash")
        raise InputError(f"the range separator is the character U+{ord(c):04X} {name}, "
                         "which `vary` does not read as a range", key=VARY_OPTION, value=text,
                         expected='LOW..HIGH with two dots, e.g. '
                                  f'"{head.strip()}..{tail.strip()}"')


def parse_vary_option(text: str) -> tuple[str, Any]:
    """The ``--vary`` short form → (key, the equivalent ``[vary]`` TOML value).

    ``KEY=LOW..HIGH`` a range, ``KEY=LOW..HIGH:STEPS`` a range with grid steps,
    ``KEY=A,B,C`` a list, ``KEY=xLOW..xHIGH[:STEPS]`` a factor range (``x0.5..x3``),
    ``KEY=NOMINAL+-TOL`` a uniform tolerance (``6880 N+-20 %``).
    """
    key, sep, rhs = text.partition("=")
    key, rhs = key.strip(), rhs.strip()
    if not sep or not key or not rhs:
        raise InputError("cannot read `vary`", key="vary", value=text,
                         expected='KEY=LOW..HIGH[:STEPS], KEY=A,B,C, KEY=xLOW..xHIGH or '
                                  'KEY=NOMINAL+-TOL, e.g. "simulation.fluid.bulk_modulus=1.0 GPa..1.6 GPa"')
    steps: int | None = None
    if ":" in rhs:
        rhs, _, st = rhs.rpartition(":")
        try:
            steps = int(st)
        except ValueError:
            raise InputError("steps after ':' must be a whole number", key="vary",
                             value=text) from None
    if "," not in rhs:
        _dash_hint(text, rhs)
    entry: dict[str, Any]
    if "+-" in rhs:
        nom, _, tol = rhs.partition("+-")
        entry = {"nominal": nom.strip(), "tolerance": tol.strip()}
    elif ".." in rhs:
        lo, _, hi = rhs.partition("..")
        lo, hi = lo.strip(), hi.strip()
        if lo[:1] in "x*" and hi[:1] in "x*":
            try:
                entry = {"factor": [float(lo[1:]), float(hi[1:])]}
            except ValueError:
                raise InputError("a factor range is xLOW..xHIGH with numbers", key="vary",
                                 value=text) from None
        else:
            entry = {"low": lo, "high": hi}
    else:
        items = [s.strip() for s in rhs.split(",") if s.strip()]
        if steps is not None:
            raise InputError("steps apply to a range, not to a list", key="vary", value=text)
        return key, items
    if steps is not None:
        entry["steps"] = steps
    return key, entry


def merge_vary(spec: SweepSpec, options: Sequence[str]) -> SweepSpec:
    """The spec with ``vary`` entries in the short form added (an entry for the same key
    replaces it; the CLI's ``--vary``)."""
    if not options:
        return spec
    items = {v.key: v for v in spec.vary}
    for text in options:
        key, entry = parse_vary_option(text)
        items[key] = parse_varied(key, entry, VARY_OPTION)
    return SweepSpec(spec.method, spec.samples, spec.seed, spec.scenario, spec.duration,
                     spec.initial, spec.rtol, tuple(items.values()), spec.file)


def check_plan(spec: SweepSpec) -> None:
    """What a method needs: something varied, samples or steps (before anything runs)."""
    file = spec.file
    if not spec.vary:
        raise InputError("nothing is varied", file=file, key="vary",
                         expected='at least one [vary] entry or `vary` "KEY=LOW..HIGH"')
    if spec.method == "grid":
        for v in spec.vary:
            if v.kind != VALUES and v.steps is None:
                raise InputError("a grid needs steps for every range", file=v.source or file,
                                 key=f'vary."{v.key}".steps',
                                 expected="steps = N (or a list of values); on the command "
                                          "line LOW..HIGH:N",
                                 hint="Or sample it: [sweep] method = \"lhs\" with samples")
            if v.steps is not None and v.steps < 2 and not (v.kind == RANGE and v.low == v.high):
                raise InputError("a grid range needs steps ≥ 2", file=v.source or file,
                                 key=f'vary."{v.key}".steps', value=v.steps)
    elif spec.samples is None:
        raise InputError(f"method {spec.method!r} needs samples", file=file,
                         key="sweep.samples",
                         expected="a whole number ≥ 1" + (" (base samples N: N·(k+2) runs)"
                                                          if spec.method == "sobol" else ""))
    elif spec.method == "sobol" and spec.samples & (spec.samples - 1):
        lower = 1 << (spec.samples.bit_length() - 1)
        warnings.warn(InputWarning(
            f"{file} › sweep.samples: {spec.samples} Sobol' base samples is not a power of two: "
            "the points lose the balance that makes the indices converge fastest (scipy.stats."
            f"qmc.Sobol); the sweep runs, but {lower} or {lower * 2} is better"), stacklevel=2)
