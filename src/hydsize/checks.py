"""A named pass/fail criterion, shared by part selection, ``hydsize check`` and simulation.

A criterion whose data is missing from the catalogue is *unknown* (``passed is None``):
it is shown, never silently passed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Check:
    """One criterion.

    Attributes
    ----------
    name : str
        Short stable identifier, e.g. ``"kv_band"``.
    value : float | None
        The quantity checked, SI [unit]; None when unknown.
    limit : float | tuple[float, float] | None
        The limit, or (low, high) band, SI [unit].
    unit : str
        SI unit of value and limit ("1" for dimensionless).
    passed : bool | None
        True, False, or None when the data to decide is missing.
    description : str
        One line for people: the rule and its source (equation number).
    """

    name: str
    value: float | None
    limit: float | tuple[float, float] | None
    unit: str
    passed: bool | None
    description: str = ""

    def to_json(self) -> dict[str, Any]:
        lim: Any = list(self.limit) if isinstance(self.limit, tuple) else self.limit
        return {
            "name": self.name,
            "value": self.value,
            "limit": lim,
            "unit": self.unit,
            "passed": self.passed,
            "description": self.description,
        }


def verdict(passed: bool, unknown: Sequence[str], strict: bool) -> bool:
    """The one verdict of a command: ``passed`` (no criterion failed), and under ``strict``
    no criterion unknown either.  What every command shows, writes as ``"passed"`` and exits
    by (0 when True, 1 when False; docs/cli.md §1)."""
    return bool(passed) and not (strict and len(unknown) > 0)
