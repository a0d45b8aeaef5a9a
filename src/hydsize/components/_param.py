"""Field and range-check helpers shared by the component parameter dataclasses.

Every parameter field carries ``metadata = {"unit", "display", "doc", "source"}``:
``unit`` is the SI unit of the stored float (pint-parsable, ``"1"`` dimensionless),
``display`` the engineering unit used in files and reports, ``source`` where the default
comes from (``"required"`` when there is none).

A parameter whose default is an assumption or an estimate (not a datum of a source) carries
a *plausible range* (``plausible=(low, high, reason)``, stored as :class:`PlausibleRange` in
``metadata["plausible"]``): the range the assumption ledger runs over (issue 19) and the
robustness runs may cover.

A *choice* parameter (``choices=("seat", "thesis")``) is stored as the float index of the
chosen name, so that it packs like every other parameter; files and reports show the name
(:func:`choice_names`, :func:`choice_index`).  Next to its options tuple each module defines
one named constant per choice, at the name's index (``SPRING_CHAMBER_TANK =
float(SPRING_CHAMBER_OPTIONS.index("tank"))``): code compares a stored choice with those, never
with a bare number (tests/test_choices.py).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from hydsize.errors import ParameterError

REQUIRED = "required: no default (the design gives it)"


@dataclass(frozen=True)
class PlausibleRange:
    """Where an assumed or estimated parameter may plausibly lie, and why.

    Parameters
    ----------
    low, high : float
        Bounds in the parameter's SI unit, ``low ≤ high``.
    reason : str
        Why this range: the source of its bounds or the rule that gives them.
    """

    low: float
    high: float
    reason: str

    def __post_init__(self) -> None:
        if not (math.isfinite(self.low) and math.isfinite(self.high)) or self.low > self.high:
            raise ParameterError(f"plausible range ({self.low!r}, {self.high!r}) must be "
                                 "finite with low ≤ high")
        if not self.reason.strip():
            raise ParameterError("a plausible range needs its reason")

    def contains(self, value: float) -> bool:
        """Return True when ``value`` lies in [low, high]."""
        return self.low <= value <= self.high


def param(default: Any = dataclasses.MISSING, *, unit: str, display: str, doc: str,
          source: str = REQUIRED, choices: tuple[str, ...] | None = None,
          plausible: tuple[float, float, str] | None = None) -> Any:
    """Return a dataclass field with hydsize's parameter metadata.

    ``choices`` makes a choice parameter: the field holds the float index of a name, and
    ``default`` may be given as the name.  ``plausible`` = (low, high, reason) marks the
    default as an assumption with its plausible range (:class:`PlausibleRange`).
    """
    md: dict[str, Any] = {"unit": unit, "display": display, "doc": doc, "source": source}
    if plausible is not None:
        md["plausible"] = PlausibleRange(*plausible)
    if choices is not None:
        md["choices"] = tuple(choices)
        if isinstance(default, str):
            default = float(choices.index(default))
    if default is dataclasses.MISSING:
        return dataclasses.field(metadata=md)
    return dataclasses.field(default=default, metadata=md)


def check_range(obj: object, name: str, *, low: float | None = None, high: float | None = None,
                low_inclusive: bool = False, high_inclusive: bool = True) -> None:
    """Raise :class:`ParameterError` if ``obj.name`` is not finite or outside (low, high].

    The message names the component, the field, the value with its unit and the limit.
    """
    value = getattr(obj, name)
    meta = {f.name: f.metadata for f in dataclasses.fields(obj)}[name]  # type: ignore[arg-type]
    unit = meta.get("unit", "")
    unit_txt = "" if unit == "1" else f" {unit}"
    where = f"{type(obj).__name__}.{name}"
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ParameterError(f"{where} = {value!r}{unit_txt} is not a finite number",
                             field=name)
    if low is not None:
        bad = value < low if low_inclusive else value <= low
        if bad:
            rel = "≥" if low_inclusive else ">"
            raise ParameterError(
                f"{where} = {value:g}{unit_txt} is not physical: it must be {rel} {low:g}{unit_txt}"
                f" ({meta.get('doc', '')})", field=name)
    if high is not None:
        bad = value > high if high_inclusive else value >= high
        if bad:
            rel = "≤" if high_inclusive else "<"
            raise ParameterError(
                f"{where} = {value:g}{unit_txt} is out of range: it must be {rel} {high:g}{unit_txt}"
                f" ({meta.get('doc', '')})", field=name)


def choice_names(f: dataclasses.Field[Any]) -> tuple[str, ...] | None:
    """Return the names of a choice parameter's options, or None for a numeric parameter."""
    return f.metadata.get("choices")


def choice_index(choices: tuple[str, ...], value: object, where: str) -> float:
    """Return the stored float of a choice given by name (or already as its index).

    Raises :class:`ParameterError` naming ``where``, the value and the known names.
    """
    if isinstance(value, str) and value in choices:
        return float(choices.index(value))
    if (isinstance(value, (int, float)) and not isinstance(value, bool)
            and float(value) in range(len(choices))):
        return float(value)
    raise ParameterError(
        f"{where} = {value!r} is not a known option: expected one of "
        + ", ".join(f'"{c}"' for c in choices))


def check_choice(obj: object, name: str) -> None:
    """Store ``obj.name`` as the float index of its choice (a name is accepted).

    Raise :class:`ParameterError` if it is neither a known name nor a valid index.  For
    frozen dataclasses, called from ``__post_init__``.
    """
    f = {f.name: f for f in dataclasses.fields(obj)}[name]  # type: ignore[arg-type]
    choices = choice_names(f)
    assert choices is not None
    index = choice_index(choices, getattr(obj, name), f"{type(obj).__name__}.{name}")
    object.__setattr__(obj, name, index)
