"""Simulation scenarios: the reference position (and optional load) over time (docs/model.md §4).

* :func:`step_train` — thesis Fig. 5.1: 0 for 0–2 s, then x_st, 0, x_st, 0 at 2, 4, 6, 8 s.
  Piecewise constant, exact step times.
* :func:`aileron` — the right-aileron command of the Hopsan F16 manoeuvre (bundled derived
  copies, see ``hydsize/data/scenarios/PROVENANCE.md``), scaled so max |value| = x_st.  Linear.
* :func:`load_scenario_csv` — any CSV ``time, position[, load]`` with units in the header,
  e.g. ``time [s],position [mm],load [N]``.  Linear.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np

from hydsize.errors import InputError, ScenarioError
from hydsize.ranges import DURATION, LOAD_FORCE
from hydsize.simulation.events import Event, check_sequence, check_times, parse_events
from hydsize.simulation.scenario_names import BUNDLED, PROFILES
from hydsize.textfile import decode_utf8, read_text
from hydsize.units import accepted_spellings, parse_number, parse_quantity

STEP = "piecewise_constant"
LINEAR = "linear"

#: Step times of the thesis step train [s] (docs/model.md §4).
STEP_TIMES = (0.0, 2.0, 4.0, 6.0, 8.0)


@dataclass(frozen=True, eq=False)
class Scenario:
    """A reference to follow.

    Attributes
    ----------
    name : str
        Short name (``"step"``, ``"aileron-window"``, a file name).
    time : numpy.ndarray
        Strictly increasing sample times [s], first ≥ 0.
    position : numpy.ndarray
        Reference position x_ref [m] (from mid-stroke, + = extension) at ``time``.
    load_force : numpy.ndarray | None
        External load [N] at ``time`` (None: the circuit's constant F_L).
    duration : float
        End of the simulation [s].
    provenance : str
        Where the profile comes from.
    interpolation : str
        ``"piecewise_constant"`` (each value held until the next time) or ``"linear"``.
    events : tuple[Event, ...]
        Timed events (pump stop, wear, leaks …; :mod:`hydsize.simulation.events`), by time.
    hold_tolerance : float | None
        Position tolerance [m] of the hold metrics (``hold_time_after_pump_loss``); None:
        2 % of the largest |x_ref| (the settling band's fraction, docs/model.md §5), or 1 mm for
        a reference that is 0 throughout (hydsize choice).
    excluded : tuple[tuple[str, str], ...]
        Checks this scenario does not judge, each (check name, the stated reason): every
        other check that applies to the run decides its verdict (issue 19).  Excluded checks
        are still computed and shown, with the reason.
    """

    name: str
    time: np.ndarray
    position: np.ndarray
    load_force: np.ndarray | None = None
    duration: float = 10.0
    provenance: str = ""
    interpolation: str = LINEAR
    events: tuple[Event, ...] = ()
    hold_tolerance: float | None = None
    excluded: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        t = np.asarray(self.time, dtype=float)
        x = np.asarray(self.position, dtype=float)
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "position", x)
        if self.load_force is not None:
            object.__setattr__(self, "load_force", np.asarray(self.load_force, dtype=float))
        if t.ndim != 1 or t.shape != x.shape or t.size < 1:
            raise ScenarioError("time and position must be 1-D arrays of equal length",
                                key=self.name)
        if self.load_force is not None and self.load_force.shape != t.shape:
            raise ScenarioError("load_force must have the length of time", key=self.name)
        if t.size > 1 and not np.all(np.diff(t) > 0):
            raise ScenarioError("time must be strictly increasing", key=self.name)
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
            raise ScenarioError("time and position must be finite", key=self.name)
        if t[0] < 0:
            raise ScenarioError("time must start at or after 0 s", key=self.name, value=t[0])
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ScenarioError("duration must be > 0 s", key=self.name, value=self.duration)
        if self.interpolation not in (STEP, LINEAR):
            raise ScenarioError("unknown interpolation", key=self.name,
                                value=self.interpolation, expected=f"{STEP!r} or {LINEAR!r}")
        object.__setattr__(self, "events",
                           tuple(sorted(self.events, key=lambda e: e.time)))
        check_times(self.events, self.duration, key=f"{self.name} events")
        check_sequence(self.events, key=f"{self.name} events")
        if self.hold_tolerance is not None and not (math.isfinite(self.hold_tolerance)
                                                    and self.hold_tolerance > 0):
            raise ScenarioError("hold tolerance must be > 0 m", key=self.name,
                                value=self.hold_tolerance)
        object.__setattr__(self, "excluded", tuple((str(n), str(r)) for n, r in self.excluded))
        check_exclusions(self.excluded, key=f"{self.name} exclude")

    @property
    def excluded_names(self) -> tuple[str, ...]:
        """Names of the checks this scenario does not judge."""
        return tuple(n for n, _ in self.excluded)

    def with_duration(self, duration: float) -> Scenario:
        """The same profile simulated for ``duration`` [s]."""
        return dataclasses.replace(self, duration=duration)

    def with_events(self, events: tuple[Event, ...]) -> Scenario:
        """The same scenario with ``events`` added."""
        return dataclasses.replace(self, events=tuple(self.events) + tuple(events))

    @property
    def hold_band(self) -> float:
        """Position tolerance of the hold metrics [m] (``hold_tolerance`` or 2 % of max |x|)."""
        if self.hold_tolerance is not None:
            return self.hold_tolerance
        return 0.02 * float(np.max(np.abs(self.position))) or 1e-3

    def reference(self, t: np.ndarray | float) -> np.ndarray:
        """x_ref [m] at ``t`` [s] with this scenario's interpolation (held beyond the ends)."""
        tt = np.asarray(t, dtype=float)
        if self.interpolation == STEP:
            i = np.clip(np.searchsorted(self.time, tt, side="right") - 1, 0, self.time.size - 1)
            return self.position[i]
        return np.interp(tt, self.time, self.position)

    def step_events(self) -> list[tuple[float, float, float, float]]:
        """Steps of a piecewise-constant reference within the duration.

        (t_step, x_before, x_after, t_hold_end) for every change of value.
        """
        if self.interpolation != STEP:
            return []
        out = []
        for i in range(1, self.time.size):
            t_i = float(self.time[i])
            if t_i >= self.duration:
                break
            if self.position[i] != self.position[i - 1]:
                # the hold lasts until the next change of value (samples may repeat a value)
                nxt = [j for j in range(i + 1, self.time.size)
                       if self.position[j] != self.position[i]]
                end = float(self.time[nxt[0]]) if nxt else self.duration
                out.append((t_i, float(self.position[i - 1]), float(self.position[i]),
                            min(end, self.duration)))
        return out

    def to_json(self) -> dict[str, object]:
        """Summary for ``SimulationResult.to_json()``."""
        return {"name": self.name, "duration": self.duration, "samples": int(self.time.size),
                "interpolation": self.interpolation, "provenance": self.provenance,
                "position_min": float(self.position.min()),
                "position_max": float(self.position.max()),
                "has_load_column": self.load_force is not None,
                "events": [e.to_json() for e in self.events],
                "hold_tolerance": self.hold_band,
                "excluded": [{"check": n, "reason": r} for n, r in self.excluded]}


def step_train(max_step: float, duration: float = 10.0) -> Scenario:
    """The thesis step train (docs/model.md §4, thesis Fig. 5.1) with step ``max_step`` x_st [m].

    Reference 0 for 0–2 s, then x_st, 0, x_st, 0 at 2, 4, 6, 8 s; held to ``duration`` [s].
    """
    if not (math.isfinite(max_step) and max_step != 0.0):
        raise InputError("max_step must be a finite, non-zero length", key="max_step",
                         value=max_step, expected="e.g. 0.05 m")
    values = (0.0, max_step, 0.0, max_step, 0.0)
    return Scenario("step", np.array(STEP_TIMES), np.array(values), None, duration,
                    "docs/model.md §4 step train (thesis Fig. 5.1)", STEP)


_HEADER = re.compile(r"^\s*([^\[\]]*?)\s*\[\s*([^\[\]]+?)\s*\]\s*$")


def _column_unit(cell: str, si_unit: str, *, file: str, column: int, role: str) -> float:
    m = _HEADER.match(cell)
    if not m:
        err = ScenarioError("header cell without a unit in brackets", file=file,
                            key=f"line 1, column {column}", value=cell,
                            expected=f"'{role} [unit]', e.g. '{role} [{_EXAMPLE[si_unit]}]'")
        err.line, err.column = 1, column  # type: ignore[attr-defined]
        raise err
    unit = m.group(2)
    try:
        return parse_quantity(f"1 {unit}", si_unit)
    except InputError as exc:
        why = str(exc).split("; got ")[0]
        err = ScenarioError(f"bad unit for the {role} column ({why})", file=file,
                            key=f"line 1, column {column}", value=unit,
                            expected=f"a unit of {_EXAMPLE_DIM[si_unit]}, e.g. "
                                     f"'{_EXAMPLE[si_unit]}'; accepted spellings: "
                                     f"{accepted_spellings(si_unit)}")
        err.line, err.column = 1, column  # type: ignore[attr-defined]
        raise err from None


_EXAMPLE = {"s": "s", "m": "mm", "N": "N", "rad": "rad"}
_EXAMPLE_DIM = {"s": "time", "m": "length", "N": "force", "rad": "angle"}


def _read_table(path: Path | str, roles: tuple[tuple[str, str], ...], *, min_cols: int,
                display_name: str | None = None) -> list[np.ndarray]:
    """Read a numeric CSV with a units header; columns scaled to SI.  ScenarioError on errors."""
    file = display_name or str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise ScenarioError(f"cannot read the file ({exc.strerror})", file=file) from None
    try:
        text = decode_utf8(raw, file=file, what="a UTF-8 CSV file", strip_bom=True)
    except InputError as exc:
        err = ScenarioError(exc.what, file=file, key=exc.key, expected=exc.expected,
                            hint=exc.hint)
        err.line, err.column = exc.line, exc.column  # type: ignore[attr-defined]
        raise err from None
    rows = list(csv.reader(text.splitlines()))
    rows = [r for r in rows if any(c.strip() for c in r)]
    if not rows:
        raise ScenarioError("empty file", file=file, expected="a header and at least 2 rows")
    header = rows[0]
    if len(header) < min_cols or len(header) > len(roles):
        raise ScenarioError(f"{len(header)} columns in the header", file=file, key="line 1",
                            value=",".join(header),
                            expected=" , ".join(f"{r} [{_EXAMPLE[u]}]" for r, u in roles)
                            + (" (the last one optional)" if len(roles) > min_cols else ""))
    factors = [_column_unit(c, roles[j][1], file=file, column=j + 1, role=roles[j][0])
               for j, c in enumerate(header)]
    data = rows[1:]
    if len(data) < 2:
        raise ScenarioError(f"{len(data)} data row(s)", file=file,
                            expected="at least 2 rows of numbers")
    cols = [np.empty(len(data)) for _ in header]
    for i, r in enumerate(data):
        line = i + 2
        if len(r) != len(header):
            err = ScenarioError(f"{len(r)} cells, the header has {len(header)}", file=file,
                                key=f"line {line}", value=",".join(r))
            err.line, err.column = line, None  # type: ignore[attr-defined]
            raise err
        for j, cell in enumerate(r):
            where = f"line {line}, column {j + 1} ({roles[j][0]})"
            try:
                v = parse_number(cell, file=file, key=where)
            except InputError as exc:
                err = ScenarioError(str(exc).partition(f"{where}: ")[2].split("; ")[0],
                                    file=file, key=where, value=cell,
                                    expected="a number in the header's unit")
                err.line, err.column = line, j + 1  # type: ignore[attr-defined]
                raise err from None
            cols[j][i] = v * factors[j]
    t = cols[0]
    for i in range(1, t.size):
        if not t[i] > t[i - 1]:
            what = "duplicate time" if t[i] == t[i - 1] else "time goes backwards (unsorted)"
            err = ScenarioError(what, file=file, key=f"line {i + 2}, column 1 (time)",
                                value=data[i][0],
                                expected=f"a time greater than {data[i - 1][0]} (line {i + 1})")
            err.line, err.column = i + 2, 1  # type: ignore[attr-defined]
            raise err
    if t[0] < 0:
        err = ScenarioError("negative time", file=file, key="line 2, column 1 (time)",
                            value=data[0][0], expected="time ≥ 0")
        err.line, err.column = 2, 1  # type: ignore[attr-defined]
        raise err
    return cols


def load_scenario_csv(path: Path | str) -> Scenario:
    """Read ``time, position[, load]`` from a CSV with units in the header.

    Example header ``time [s],position [mm],load [N]``; unit names are read with
    :mod:`hydsize.units` (pint).  Reference interpolated linearly; the duration is the last
    time.  Raises :class:`~hydsize.errors.ScenarioError` (file, line, column, value, expected)
    for unsorted or duplicate times, bad or missing units, non-numeric cells, < 2 rows.
    """
    cols = _read_table(path, (("time", "s"), ("position", "m"), ("load", "N")), min_cols=2)
    t, x = cols[0], cols[1]
    load = cols[2] if len(cols) > 2 else None
    return Scenario(Path(path).name, t, x, load, float(t[-1]), f"file {path}", LINEAR)


def aileron(max_step: float, window: Literal["window", "full"] = "window") -> Scenario:
    """The Hopsan F16 right-aileron command (thesis Fig. 5.2), scaled to ``max_step`` [m].

    ``window``: 99.5–109.5 s shifted to start at 0 (10 s); ``"full"``: the whole 300 s.
    Bundled derived copies; provenance in ``hydsize/data/scenarios/PROVENANCE.md``.
    """
    names = {"window": "aileron_window.csv", "full": "aileron_full.csv"}
    if window not in names:
        raise InputError("unknown aileron window", key="window", value=window,
                         expected="'window' or 'full'")
    res = resources.files("hydsize").joinpath("data/scenarios", names[window])
    with resources.as_file(res) as path:
        t, angle = _read_table(path, (("time", "s"), ("right_aileron_cmd", "rad")), min_cols=2,
                               display_name=f"hydsize/data/scenarios/{names[window]}")
    scale = max_step / float(np.max(np.abs(angle)))
    prov = (f"Hopsan F16systemManeuver right_aileron_cmd_rad ({window}), scaled "
            f"{scale:.6g} m/rad so max |x_ref| = x_st; see hydsize/data/scenarios/PROVENANCE.md")
    return Scenario(f"aileron-{window}", t, angle * scale, None, float(t[-1]), prov, LINEAR)


_SCENARIO_KEYS = ("name", "description", "reference", "duration", "load", "hold_tolerance",
                  "events", "exclude")


def check_exclusions(excluded: tuple[tuple[str, str], ...], *, key: str = "exclude",
                     file: str | None = None) -> None:
    """Each excluded check a known check name (:data:`hydsize.simulation.metrics.CHECK_NAMES`)
    with a stated reason; :class:`ScenarioError` naming the key otherwise (the closest name
    suggested)."""
    import difflib

    from hydsize.simulation.metrics import CHECK_NAMES

    for name, reason in excluded:
        if name not in CHECK_NAMES:
            close = difflib.get_close_matches(name, CHECK_NAMES, n=1)
            raise ScenarioError("unknown verdict", file=file, key=f"{key}.{name}", value=name,
                                expected="one of " + ", ".join(CHECK_NAMES),
                                hint=f"Did you mean {close[0]!r}?" if close else None)
        if not reason.strip():
            raise ScenarioError("an excluded verdict needs its reason", file=file,
                                key=f"{key}.{name}", value=reason,
                                expected='why this scenario cannot judge it, e.g. '
                                         f'{name} = "the reference holds still: no step"')


def _profile(name: str, max_step: float) -> Scenario | None:
    """The named reference profile (:data:`PROFILES`), or None for any other name."""
    if name == "step":
        return step_train(max_step)
    if name == "aileron":
        return aileron(max_step, "window")
    if name == "aileron-full":
        return aileron(max_step, "full")
    return None


def _reference(spec: str, max_step: float, *, file: str, base: Path | None) -> Scenario:
    key = "reference"
    words = spec.split()
    named = _profile(spec, max_step)
    if named is not None:
        return named
    if words and words[0] == "hold":
        x = max_step if len(words) == 1 else parse_quantity(
            " ".join(words[1:]), "m", file=file, key=key, allow_zero=True,
            allow_negative=True)
        return Scenario("hold", np.array([0.0]), np.array([x]), None, 10.0,
                        f"constant reference {x * 1e3:g} mm", STEP)
    path = Path(spec)
    if base is not None and not path.is_absolute():
        path = base / path
    if path.suffix.lower() == ".csv":
        if not path.is_file():
            raise ScenarioError("the reference CSV file does not exist", file=file, key=key,
                                value=str(path), expected=_REFERENCE_EXPECTED,
                                hint="A relative path is read from the scenario file's folder")
        try:
            return load_scenario_csv(path)
        except InputError as exc:  # named where the user wrote it: the scenario file's key
            raise _in_scenario_file(exc, path, file=file, key=key) from None
    hint = None
    if _force_or_none(spec) is not None:
        hint = "A force belongs in load = \"…\"; reference is the position to follow"
    raise ScenarioError("unknown reference: not a profile name nor a .csv file", file=file,
                        key=key, value=spec, expected=_REFERENCE_EXPECTED, hint=hint)


_REFERENCE_EXPECTED = ("step, aileron, aileron-full, hold, 'hold 20 mm' or a CSV file "
                       "'time [s],position [mm][,load [N]]' (relative to the scenario file)")
_LOAD_EXPECTED = ("a constant force such as \"9 kN\", or a CSV file 'time [s],load [N]' "
                  "(relative to the scenario file)")


def _force_or_none(text: str) -> float | None:
    """``text`` as a force [N] if it reads as one, else None."""
    try:
        return parse_quantity(text, "N", allow_zero=True, allow_negative=True)
    except InputError:
        return None


def _scenario_load(sc: Scenario, value: object, file: str, base: Path | None) -> Scenario:
    """``load = "9 kN"`` (a constant load, in the range of simulate --load) or ``load =
    "profile.csv"`` (a load profile over time)."""
    if not isinstance(value, str):
        LOAD_FORCE.check(parse_quantity(value, "N", file=file, key="load"), file=file,
                         key="load")  # a bare number: parse_quantity names it
    text = str(value).strip()
    if text.lower().endswith(".csv"):
        lp = Path(text)
        if base is not None and not lp.is_absolute():
            lp = base / lp
        if not lp.is_file():
            raise ScenarioError("the load CSV file does not exist", file=file, key="load",
                                value=str(lp), expected=_LOAD_EXPECTED,
                                hint="A relative path is read from the scenario file's folder")
        try:
            return _with_load_profile(sc, lp, file)
        except InputError as exc:
            if exc.file == file:
                raise
            raise _in_scenario_file(exc, lp, file=file, key="load") from None
    force = _force_or_none(text)
    if force is None:
        try:  # the quantity's own message (a wrong unit, a refused character, ...)
            parse_quantity(text, "N", file=file, key="load", allow_zero=True,
                           allow_negative=True)
        except InputError as exc:
            raise ScenarioError(exc.what, file=file, key="load", value=exc.value,
                                expected=_LOAD_EXPECTED) from None
    assert force is not None
    LOAD_FORCE.check(force, file=file, key="load", shown=text)
    return dataclasses.replace(sc, load_force=np.full(sc.time.shape, force),
                               provenance=sc.provenance + f"; constant load {text}")


def _in_scenario_file(exc: InputError, path: Path, *, file: str, key: str) -> ScenarioError:
    """A CSV file's error, named from the scenario file's key that points to it
    (``s.toml › reference: gust.csv › line 1, column 2: …``)."""
    where = f"{path.name} › {exc.key}: " if exc.key else f"{path.name}: "
    return ScenarioError(where + exc.what, file=file, key=key, value=exc.value,
                         expected=exc.expected, hint=exc.hint)


def _with_load_profile(sc: Scenario, path: Path, file: str) -> Scenario:
    lt, lf = _read_table(path, (("time", "s"), ("load", "N")), min_cols=2)
    t = np.union1d(sc.time, lt)
    pos = sc.reference(t)
    return dataclasses.replace(sc, time=t, position=pos, load_force=np.interp(t, lt, lf),
                               provenance=sc.provenance + f"; load profile {path}")


def load_scenario_toml(path: Path | str, max_step: float, *,
                       display_name: str | None = None) -> Scenario:
    """A scenario file: reference, optional load profile, events, hold tolerance, exclusions.

    Keys (docs/simulation.md, Scenario files): ``reference`` (step | aileron | aileron-full |
    hold [| "hold 20 mm"] | a CSV path relative to the file), ``duration`` ("8 s"), ``load``
    (a CSV ``time [s],load [N]``), ``hold_tolerance`` ("1 mm"), ``events`` (list of event
    strings, :mod:`hydsize.simulation.events`), ``[exclude]`` (check name = the reason it is
    not judged), ``name``, ``description``.  Every error names the file and key
    (:class:`ScenarioError`); an unknown check name is refused with the closest one.
    """
    import tomllib

    file = display_name or str(path)
    try:
        text = read_text(path, file=file, what="a UTF-8 scenario TOML file")
    except InputError as exc:
        raise ScenarioError(exc.what, file=file, key=exc.key, expected=exc.expected,
                            hint=exc.hint) from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"not valid TOML ({exc})", file=file) from None
    if "verdicts" in doc:
        raise ScenarioError(
            "a scenario no longer picks its verdicts", file=file, key="verdicts",
            value=doc["verdicts"],
            hint="A scenario judges every verdict that applies to its run; exclude one only by "
                 'name with the reason: [exclude] hold_error = "why it cannot be judged"')
    for k in doc:
        if k not in _SCENARIO_KEYS:
            import difflib

            close = difflib.get_close_matches(k, _SCENARIO_KEYS, n=1)
            raise ScenarioError("unknown key", file=file, key=k,
                                expected="one of " + ", ".join(_SCENARIO_KEYS),
                                hint=f"Did you mean {close[0]!r}?" if close else None)
    for k in ("name", "description"):
        if k in doc and not isinstance(doc[k], str):
            raise ScenarioError("not a string", file=file, key=k, value=doc[k],
                                expected='text in quotes, e.g. name = "gust"')
    base = None if display_name else Path(path).parent
    ref = doc.get("reference", "step")
    if not isinstance(ref, str):
        raise ScenarioError("not a string", file=file, key="reference", value=ref,
                            expected=_REFERENCE_EXPECTED)
    sc = _reference(ref.strip(), max_step, file=file, base=base)
    if "load" in doc:
        sc = _scenario_load(sc, doc["load"], file, base)
    duration = sc.duration
    if "duration" in doc:  # the range of simulate --duration (hydsize.ranges)
        duration = parse_quantity(doc["duration"], "s", file=file, key="duration")
        DURATION.check(duration, file=file, key="duration", shown=doc["duration"])
    tol = None
    if "hold_tolerance" in doc:
        tol = parse_quantity(doc["hold_tolerance"], "m", file=file, key="hold_tolerance")
    texts = doc.get("events", [])
    if not isinstance(texts, list):
        raise ScenarioError("not a list of event strings", file=file, key="events", value=texts,
                            expected='e.g. ["pump-stop at 1 s"]')
    evs = parse_events(texts, key="events", file=file)
    check_times(evs, duration, key="events", file=file)
    raw_excl = doc.get("exclude", {})
    if not (isinstance(raw_excl, dict)
            and all(isinstance(v, str) for v in raw_excl.values())):
        raise ScenarioError("not a table of check names with their reasons", file=file,
                            key="exclude", value=raw_excl,
                            expected='[exclude] settling_time = "the reference holds still"')
    excluded = tuple((str(k), v) for k, v in raw_excl.items())
    check_exclusions(excluded, file=file)
    name = str(doc.get("name", Path(file).stem))
    prov = str(doc.get("description", "")) or sc.provenance
    if doc.get("description"):
        prov = f"{prov} (reference: {sc.provenance})"
    return dataclasses.replace(sc, name=name, duration=duration, events=evs,
                               hold_tolerance=tol, excluded=excluded, provenance=prov)


def bundled_scenario(name: str, max_step: float) -> Scenario:
    """One of :data:`BUNDLED` (``hydsize/data/scenarios/<name>.toml``)."""
    if name not in BUNDLED:
        raise InputError("unknown bundled scenario", key="scenario", value=name,
                         expected="one of " + ", ".join(BUNDLED))
    res = resources.files("hydsize").joinpath("data/scenarios", f"{name}.toml")
    with resources.as_file(res) as path:
        return load_scenario_toml(path, max_step,
                                  display_name=f"hydsize/data/scenarios/{name}.toml")


def scenario_named(name: str, max_step: float, *, key: str = "scenario",
                   file: str | None = None) -> Scenario:
    """The scenario a person names: a profile (:data:`PROFILES`), a bundled failure scenario
    (:data:`BUNDLED`), a scenario TOML file or a reference CSV file (docs/simulation.md §10).

    ``max_step`` [m] scales the profiles; ``file`` and ``key`` name where the name was
    written in messages (``scenario``, the CLI's ``--scenario``, or a sweep spec's
    ``sweep.scenario``).

    Raises
    ------
    InputError
        An unknown name that is not a CSV file (the closest name suggested), or a bad file.
    """
    if name in BUNDLED:
        return bundled_scenario(name, max_step)
    if name.lower().endswith(".toml"):
        return load_scenario_toml(Path(name), max_step)
    named = _profile(name, max_step)
    if named is not None:
        return named
    path = Path(name)
    if path.suffix.lower() != ".csv" and not path.exists():
        import difflib

        close = difflib.get_close_matches(name, [*PROFILES, *BUNDLED], n=1)
        raise InputError("unknown scenario", file=file, key=key, value=name,
                         expected=", ".join([*PROFILES, *BUNDLED])
                                  + ", a scenario TOML file or a CSV file "
                                  "'time [s],position [mm][,load [N]]'",
                         hint=f"Did you mean {close[0]!r}?" if close else None)
    return load_scenario_csv(path)
