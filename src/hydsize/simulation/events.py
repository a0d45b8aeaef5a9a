"""Timed events of a scenario: failures and changes during a run (docs/simulation.md, Events).

An event is written the same way on the command line (``simulate --event "pump-stop at 3 s"``)
and in a scenario TOML file (``events = ["pump-stop at 3 s", ...]``)::

    KIND [VALUE] at TIME                 a step at TIME
    KIND [VALUE] from TIME to TIME       a linear growth between the two times

=======================  ==========================================  ======================
kind                     VALUE                                        timing
=======================  ==========================================  ======================
``pump-stop``            —                                            at
``pump-start``           —  (the pump's ``startup_ramp_time`` ramp)   at
``suction-restriction``  ``Δp at FLOW`` or ``coefficient K`` (SI,     at, or from … to
                         m³/(s·√Pa)): a restriction in the suction     (Δp grows linearly)
                         line, Δp = (q/K)²
``valve-wear``           factor ≥ 0 on the servo valve's internal      at
                         (spool and pilot) leakage
``pump-wear``            factor ≥ 0 on the pump's internal leakage     at
``relief-setting``       new cracking pressure (gauge)                 at, or from … to
``external-leak``        ``FLOW at Δp`` or ``coefficient K``: an       at
                         orifice from node S to the outside
``load``                 the external load from then on                at, or from … to
=======================  ==========================================  ======================

What a user would expect, so decided (docs/simulation.md, Events):

* The pump runs from t = 0 (``--initial equilibrium``, or ramping up with ``startup``), so a
  ``pump-start`` must follow a ``pump-stop``; a ``pump-start`` on a running pump (which
  would restart it from zero speed) and a ``pump-stop`` on a stopped one are refused.
* Two events that set the same thing (the pump's state, the relief setting, the load) at
  one time, or while one of them is still growing, contradict each other: refused, both
  named.  Events that accumulate are fine together: wear factors multiply, suction
  restrictions and external leaks add.
* An event on something the design does not have — ``pump-wear`` with no pump leakage,
  ``valve-wear`` with no valve leakage — would change nothing: refused, naming the
  parameter to give (:func:`check_applicable`).

The compiled model reads the events from a small table (:func:`event_table`) appended to the
packed parameter vector; step events are looked up at the solver step's start (like a
piecewise-constant reference) and every event time is a solver breakpoint, so no step
straddles a discontinuity.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from hydsize.errors import InputError
from hydsize.units import parse_quantity

if TYPE_CHECKING:
    from hydsize.simulation.parameters import CircuitParameters

# kind codes of the compiled table (column 0)
PUMP_STOP = 1
PUMP_START = 2
SUCTION_RESTRICTION = 3
VALVE_WEAR = 4
PUMP_WEAR = 5
RELIEF_SETTING = 6
EXTERNAL_LEAK = 7
LOAD = 8

KINDS: dict[str, int] = {
    "pump-stop": PUMP_STOP, "pump-start": PUMP_START,
    "suction-restriction": SUCTION_RESTRICTION, "valve-wear": VALVE_WEAR,
    "pump-wear": PUMP_WEAR, "relief-setting": RELIEF_SETTING,
    "external-leak": EXTERNAL_LEAK, "load": LOAD,
}
#: Kinds that may grow linearly ``from … to …``.
RAMPABLE = ("suction-restriction", "relief-setting", "load")

#: Columns of one row of the compiled table: kind, t0, t1, value.
EV_COLS = 4

_EXAMPLES = {
    "pump-stop": "pump-stop at 3 s",
    "pump-start": "pump-start at 6 s",
    "suction-restriction": "suction-restriction 0.5 bar at 14 L/min from 2 s to 8 s",
    "valve-wear": "valve-wear 3 at 1 s",
    "pump-wear": "pump-wear 2 at 1 s",
    "relief-setting": "relief-setting 50 bar at 3 s",
    "external-leak": "external-leak 1 L/min at 70 bar at 3 s",
    "load": "load 10 kN at 3 s",
}

_TIMING = re.compile(
    r"^(?P<body>.*?)\s*(?:\bat\s+(?P<at>[^\s]+(?:\s*[A-Za-zµ]+)?)"
    r"|\bfrom\s+(?P<t0>[^\s]+(?:\s*[A-Za-zµ]+)?)\s+to\s+(?P<t1>[^\s]+(?:\s*[A-Za-zµ]+)?))\s*$")


@dataclass(frozen=True)
class Event:
    """One timed event, SI.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    time : float
        When it happens (or starts growing) [s].
    end : float
        End of a linear growth [s]; equal to ``time`` for a step.
    value : float
        Kind-specific, SI: factor [-] (wear), R = Δp/q² [Pa·s²/m⁶] (suction restriction),
        K [m³/(s·√Pa)] (external leak), cracking pressure [Pa gauge] (relief), force [N]
        (load); 0 for pump-stop / pump-start.
    text : str
        The event as written.
    file, key : str | None
        Where it was written (a scenario file and ``events[2]``, or ``event``: the CLI's
        ``--event``), for
        messages; None when made in code.
    """

    kind: str
    time: float
    end: float
    value: float = 0.0
    text: str = ""
    file: str | None = field(default=None, compare=False)
    key: str | None = field(default=None, compare=False)

    def to_json(self) -> dict[str, object]:
        return {"kind": self.kind, "time": self.time, "end": self.end, "value": self.value,
                "text": self.text}


def _time(text: str, key: str, file: str | None) -> float:
    try:
        text = f"{float(text)!r} s"
    except ValueError:
        pass
    return parse_quantity(text, "s", file=file, key=key, allow_zero=True)


def _pair(body: str, first: str, second: str, key: str, file: str | None,
          kind: str) -> tuple[float, float]:
    parts = re.split(r"\s+at\s+", body)
    if len(parts) != 2:
        raise InputError(f"{kind}: expected 'VALUE at VALUE' or 'coefficient K'", file=file,
                         key=key, value=body, expected=f"e.g. {_EXAMPLES[kind]!r}")
    a = parse_quantity(parts[0], first, file=file, key=key)
    b = parse_quantity(parts[1], second, file=file, key=key)
    return a, b


def _coefficient(body: str, key: str, file: str | None, kind: str) -> float | None:
    m = re.match(r"^coefficient\s+(\S+)$", body)
    if not m:
        return None
    try:
        k = float(m.group(1))
    except ValueError:
        k = math.nan
    if not (math.isfinite(k) and k > 0):
        raise InputError(f"{kind}: the flow coefficient must be a positive SI number",
                         file=file, key=key, value=m.group(1), expected="K > 0 in m³/(s·√Pa)")
    return k


def _factor(body: str, key: str, file: str | None, kind: str) -> float:
    b = re.sub(r"^(factor\s+|[x×]\s*)", "", body.strip())
    b = re.sub(r"\s*[x×]$", "", b)
    try:
        f = float(b)
    except ValueError:
        raise InputError(f"{kind}: the leakage factor is not a number", file=file, key=key,
                         value=body, expected=f"a factor ≥ 0, e.g. {_EXAMPLES[kind]!r}") from None
    if not (math.isfinite(f) and f >= 0):
        raise InputError(f"{kind}: negative or non-finite leakage factor", file=file, key=key,
                         value=body, expected="a factor ≥ 0 (1: unchanged)")
    return f


def parse_event(text: str, *, key: str = "event", file: str | None = None) -> Event:
    """Read one event string (module docstring); InputError naming ``key`` when wrong."""
    if not isinstance(text, str):
        raise InputError("an event must be a string", file=file, key=key, value=text,
                         expected="e.g. 'pump-stop at 3 s'")
    s = " ".join(text.strip().split())
    kind = s.split(" ", 1)[0] if s else ""
    if kind not in KINDS:
        import difflib

        close = difflib.get_close_matches(kind, list(KINDS), n=1)
        raise InputError("unknown event kind", file=file, key=key, value=kind or text,
                         expected="one of " + ", ".join(KINDS),
                         hint=f"Did you mean {close[0]!r}?" if close else None)
    rest = s[len(kind):].strip()
    m = _TIMING.match(rest)
    if not m:
        raise InputError("event without a time ('at TIME' or 'from TIME to TIME')", file=file,
                         key=key, value=text, expected=f"e.g. {_EXAMPLES[kind]!r}")
    body = m.group("body").strip()
    if m.group("at") is not None:
        t0 = t1 = _time(m.group("at"), key, file)
    else:
        if kind not in RAMPABLE:
            raise InputError(f"{kind} happens at one time, it cannot grow 'from … to …'",
                             file=file, key=key, value=text, expected=f"e.g. {_EXAMPLES[kind]!r}")
        t0 = _time(m.group("t0"), key, file)
        t1 = _time(m.group("t1"), key, file)
        if not t1 > t0:
            raise InputError("'from … to …' must end after it starts", file=file, key=key,
                             value=text, expected="from t0 to t1 with t1 > t0")
    value = 0.0
    if kind in ("pump-stop", "pump-start"):
        if body:
            raise InputError(f"{kind} takes no value", file=file, key=key, value=text,
                             expected=f"e.g. {_EXAMPLES[kind]!r}")
    elif not body:
        raise InputError(f"{kind} needs a value", file=file, key=key, value=text,
                         expected=f"e.g. {_EXAMPLES[kind]!r}")
    elif kind == "suction-restriction":
        k = _coefficient(body, key, file, kind)
        if k is None:
            dp, flow = _pair(body, "Pa", "m**3/s", key, file, kind)
            value = dp / flow**2
        else:
            value = 1.0 / k**2
    elif kind == "external-leak":
        k = _coefficient(body, key, file, kind)
        if k is None:
            flow, dp = _pair(body, "m**3/s", "Pa", key, file, kind)
            k = flow / math.sqrt(dp)
        value = k
    elif kind in ("valve-wear", "pump-wear"):
        value = _factor(body, key, file, kind)
    elif kind == "relief-setting":
        value = parse_quantity(body, "Pa", file=file, key=key, allow_zero=True)
    elif kind == "load":
        value = parse_quantity(body, "N", file=file, key=key, allow_zero=True,
                               allow_negative=True)
    return Event(kind, float(t0), float(t1), float(value), s, file=file, key=key)


def parse_events(texts: Iterable[str], *, key: str = "event",
                 file: str | None = None) -> tuple[Event, ...]:
    """Several events (sorted by time, stable)."""
    evs = [parse_event(t, key=f"{key}[{i}]" if file else key, file=file)
           for i, t in enumerate(texts)]
    return tuple(sorted(evs, key=lambda e: e.time))


def check_times(events: Sequence[Event], duration: float, *, key: str = "event",
                file: str | None = None) -> None:
    """InputError for an event outside 0 ≤ t ≤ duration."""
    for ev in events:
        if not (0.0 <= ev.time <= duration and ev.end <= duration):
            raise InputError("event at a time outside the scenario", file=file, key=key,
                             value=ev.text, expected=f"times within 0…{duration:g} s")


#: Kinds that set one state (the last one wins in the model): two of a group at one time,
#: or overlapping a growth, contradict each other.
SETTING_GROUPS: tuple[tuple[str, ...], ...] = (("pump-stop", "pump-start"),
                                               ("relief-setting",), ("load",))


def _where(ev: Event, key: str, file: str | None) -> tuple[str | None, str]:
    return (ev.file if ev.key else file), (ev.key or key)


def check_sequence(events: Sequence[Event], *, key: str = "event",
                   file: str | None = None) -> None:
    """The events make sense in time order (module docstring): a ``pump-start`` only on a
    stopped pump, a ``pump-stop`` only on a running one, and no two events of one
    :data:`SETTING_GROUPS` group at one time or during the other's growth.

    Raises
    ------
    InputError
        Naming the event (its file and key when it has them), and the one it contradicts.
    """
    ordered = sorted(events, key=lambda e: e.time)
    running, last = True, None
    for ev in ordered:
        if ev.kind not in ("pump-stop", "pump-start"):
            continue
        f, k = _where(ev, key, file)
        if ev.kind == "pump-start" and running:
            raise InputError(
                "pump-start on a running pump (it would restart from zero speed)", file=f,
                key=k, value=ev.text,
                expected="a pump-start after a pump-stop, e.g. \"pump-stop at 2 s\" then "
                         "\"pump-start at 5 s\"" + (f" (the pump was started at "
                                                   f"{last.time:g} s: {last.text!r})"
                                                   if last is not None else
                                                   " (the pump runs from t = 0)"),
                hint="To start from rest, simulate with `initial` startup")
        if ev.kind == "pump-stop" and not running:
            assert last is not None
            raise InputError("pump-stop on a stopped pump", file=f, key=k, value=ev.text,
                             expected=f"a pump-start between it and {last.text!r}")
        running, last = ev.kind == "pump-start", ev
    for group in SETTING_GROUPS:
        these = [e for e in ordered if e.kind in group]
        for i, a in enumerate(these):
            for b in these[i + 1:]:
                if b.time <= a.end:  # sorted by time: b starts before a ends (or with it)
                    f, k = _where(b, key, file)
                    raise InputError(
                        "two events contradict each other", file=f, key=k, value=b.text,
                        expected=f"one {'/'.join(group)} at a time: {a.text!r} "
                                 + ("happens at the same time" if a.end == a.time
                                    else f"is still growing until {a.end:g} s"),
                        hint="Give them different times")


def check_applicable(events: Sequence[Event], params: CircuitParameters, *,
                     key: str = "event",
                     file: str | None = None) -> None:
    """Each event acts on something the circuit ``params`` has (module docstring).

    Raises :class:`InputError` for a wear event whose leakage is 0 (the event would change
    nothing), naming the parameter to give.
    """
    for ev in events:
        f, k = _where(ev, key, file)
        if ev.kind == "pump-wear" and params.pump.leakage_coefficient == 0.0:
            raise InputError("pump-wear on a pump without internal leakage: it would change "
                             "nothing", file=f, key=k, value=ev.text,
                             expected="a design with simulation.pump.leakage_coefficient > 0")
        if ev.kind == "valve-wear":
            sv = params.servo_valve
            if sv.internal_leakage_coefficient == 0.0 and sv.pilot_leakage_coefficient == 0.0:
                raise InputError(
                    "valve-wear on a servo valve without leakage: it would change nothing",
                    file=f, key=k, value=ev.text,
                    expected="a design with simulation.servo_valve.internal_leakage_coefficient "
                             "or pilot_leakage_coefficient > 0")


def event_table(events: Sequence[Event], *, ramp_time: float, relief_x0_per_pa: float,
                valve_pilot: bool = True) -> np.ndarray:
    """Flat table read by the compiled model: [n, (kind, t0, t1, value) × n].

    Values in the form the model wants: the relief setting as spring precompression x_0 [m]
    (``relief_x0_per_pa`` = seat area / spring rate), pump-start with its ramp time [s].
    """
    rows = [float(len(events))]
    for ev in sorted(events, key=lambda e: e.time):
        v = ev.value
        if ev.kind == "relief-setting":
            v = ev.value * relief_x0_per_pa
        elif ev.kind == "pump-start":
            v = ramp_time
        rows += [float(KINDS[ev.kind]), ev.time, ev.end, v]
    return np.array(rows, dtype=float)


def breakpoints(events: Sequence[Event]) -> list[float]:
    """Times the solver must stop at (every step and the ends of every growth)."""
    out: set[float] = set()
    for ev in events:
        out.add(ev.time)
        out.add(ev.end)
    return sorted(out)
