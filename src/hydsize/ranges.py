"""The ranges of the values every simulating command takes, one rule per kind of value.

``simulate``'s options, a sweep spec's ``[sweep]`` keys and varied values, the envelope's
corners, the scenarios of ``size --verify`` and the Python API all check a duration, a
solver tolerance, a constant load or an altitude with the same :class:`Range` (docs/cli.md
§3), so a value refused by one command is refused by its twin, for the same reason.  The
caller says where the value came from (``file`` and ``key``: ``duration``, which the
command line shows as ``--duration``, or ``spec.toml › sweep.duration``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.errors import InputError


@dataclass(frozen=True)
class Range:
    """An accepted interval of one kind of value, SI.

    Attributes
    ----------
    what : str
        The kind of value, for messages ("simulated time").
    unit : str
        SI unit of ``low`` and ``high`` ("" for a pure number).
    low, high : float
        The bounds (inclusive unless ``low_open``).
    low_open : bool
        ``low`` itself is refused (a duration must be > 0 s).
    reason : str
        Where the bounds come from (shown in messages and docs/cli.md §3).
    """

    what: str
    unit: str
    low: float
    high: float
    low_open: bool = False
    reason: str = ""

    def contains(self, value: float) -> bool:
        """Whether ``value`` is finite and inside the range."""
        if not math.isfinite(value):
            return False
        above = value > self.low if self.low_open else value >= self.low
        return above and value <= self.high

    def expected(self) -> str:
        """The range in words: "above 0 s and at most 3600 s (…)"."""
        u = f" {self.unit}" if self.unit else ""
        text = (f"{'above' if self.low_open else 'at least'} {self.low:g}{u} and at most "
                f"{self.high:g}{u}")
        return text + (f" ({self.reason}; docs/cli.md §3)" if self.reason else " (docs/cli.md §3)")

    def check(self, value: float | None, *, file: str | None = None, key: str | None = None,
              shown: object = None) -> float | None:
        """``value`` unchanged when inside the range (None passes); else :class:`InputError`
        naming ``file``, ``key``, the value (``shown``, e.g. as written, if given) and the range.
        """
        if value is None:
            return None
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"not a number ({self.what})", file=file, key=key, value=value,
                             expected=self.expected())
        if not self.contains(float(value)):
            raise InputError(f"out of range ({self.what})", file=file, key=key,
                             value=value if shown is None else shown, expected=self.expected())
        return float(value)


#: Solver relative tolerance [-] (the absolute one is a tenth of it): below 1e-10 the
#: solver's steps reach the rounding of doubles, above 1e-2 the verdicts' 2 % band is lost.
RTOL = Range("solver relative tolerance", "", 1e-10, 1e-2,
             reason="tighter reaches the rounding of doubles, looser the 2 % settling band")
#: Simulated time [s].
DURATION = Range("simulated time", "s", 0.0, 3600.0, low_open=True,
                 reason="12 × the longest bundled scenario, aileron-full, 300 s")
#: A constant external load [N] (the requirements' load.force range).
LOAD_FORCE = Range("external load", "N", 0.0, 1e8,
                   reason="the requirements' load.force range")
#: Altitude of operation [m] (ISA, :mod:`hydsize.atmosphere`).
ALTITUDE = Range("altitude", "m", -500.0, 20_000.0,
                 reason="the ISA range of ISO 2533 that hydsize.atmosphere covers")
