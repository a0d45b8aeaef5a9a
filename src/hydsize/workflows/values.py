"""People's values → SI, and the ranges of the jobs' options (docs/cli.md §3).

Where a person gives a value — on the command line or to the API — it is a string with
units (``"12 s"``; a bare number is read in the SI unit: ``"12"`` is 12 s), a pint quantity,
or a float already in SI.  :func:`quantity` reads all three with one set of messages, named
by the option's library key; the jobs check the ranges (:mod:`hydsize.ranges`), so the
command line and the API refuse the same values alike.
"""

from __future__ import annotations

import math
from enum import StrEnum
from typing import Any, TypeVar

from hydsize import ranges as _ranges
from hydsize.errors import InputError

#: A value a person writes: ``"12 s"``, a pint quantity, or a float already in SI.
QuantityLike = Any
E = TypeVar("E", bound=StrEnum)

#: Option ranges (docs/cli.md §3), for callers of these names: the rules themselves are
#: :mod:`hydsize.ranges`, one per kind of value, shared by every command and the API.
RTOL_RANGE = (_ranges.RTOL.low, _ranges.RTOL.high)
DURATION_MAX = _ranges.DURATION.high  # [s]
LOAD_MAX = _ranges.LOAD_FORCE.high  # [N]
ALTITUDE_RANGE = (_ranges.ALTITUDE.low, _ranges.ALTITUDE.high)  # [m]
SETTLING_MARGIN_RANGE = (0.0, 0.9)  # [-] of t_s


def quantity_text(value: Any) -> Any:
    """A pint quantity (from any registry) as text our registry reads; others unchanged."""
    if hasattr(value, "magnitude") and hasattr(value, "units"):
        return f"{float(value.magnitude)!r} {value.units}"
    return value


def quantity(value: QuantityLike | None, unit: str, key: str, *, allow_zero: bool = False,
             allow_negative: bool = False) -> float | None:
    """``value`` as an SI float in ``unit`` (None stays None).

    A string with units or a pint quantity is read by :func:`hydsize.units.parse_quantity`
    (a bare number in ``unit``); an int or float is taken as SI.  By default the value
    must be finite and above zero.

    Raises
    ------
    InputError
        Naming ``key``, the value and what was expected.
    """
    if value is None:
        return None
    if isinstance(value, bool):
        raise InputError("not a quantity", key=key, value=value,
                         expected=f"a string with units or a float in {unit}")
    if isinstance(value, (int, float)):
        v = float(value)
        if not math.isfinite(v) or (v < 0 and not allow_negative) or (v == 0 and not allow_zero):
            raise InputError("out of range", key=key, value=value,
                             expected=f"a finite{'' if allow_negative else ' positive'} value "
                                      f"in {unit}")
        return v
    from hydsize.units import parse_quantity

    return parse_quantity(quantity_text(value), unit, key=key, allow_zero=allow_zero,
                          allow_negative=allow_negative, bare_unit=unit)


def temperature(value: QuantityLike | None, key: str) -> float | None:
    """A temperature [K] (None stays None): a string or pint quantity with its scale
    (``"-40 degC"``, ``"300 K"``; a bare number is refused, it could be K, °C or °F:
    :func:`hydsize.units.parse_temperature`), or an int or float already in K.

    Raises
    ------
    InputError
        Naming ``key``, the value and what was expected.
    """
    if value is None:
        return None
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return quantity(value, "K", key)
    if isinstance(value, bool):
        raise InputError("not a temperature", key=key, value=value,
                         expected='a temperature with its scale, e.g. "-40 degC", or a float '
                                  "in K")
    from hydsize.units import parse_temperature

    return parse_temperature(quantity_text(value), key=key)


def choice(kind: type[E], value: str, key: str, what: str) -> E:
    """The member of the enum ``kind`` whose value is ``value``; else an
    :class:`InputError` (``unknown WHAT``) naming the choices."""
    try:
        return kind(value)
    except ValueError:
        raise InputError(f"unknown {what}", key=key, value=value,
                         expected=" or ".join(m.value for m in kind)) from None
