"""Objectives ranking the verified designs of ``hydsize size --verify`` (docs/verify.md §4).

Each objective is a sort key (smaller ranks first) over a design outcome; ties fall to
the next criterion and finally to the part ids, so the ranking is deterministic.
"""

from __future__ import annotations

from collections.abc import Callable
from enum import StrEnum
from typing import Any

from hydsize.errors import InputError


class Objective(StrEnum):
    """What ranks the verified designs (a ``str``: ``Objective.POWER == "power"``)."""

    POWER = "power"
    MARGIN = "margin"
    SIZE = "size"


#: objective → what it ranks by (documentation and --help).
OBJECTIVES: dict[Objective, str] = {
    Objective.POWER: "lowest installed hydraulic power p_S·q_P (supply pressure × the pump's "
                     "delivered flow), then smaller parts",
    Objective.MARGIN: "largest settling-time margin (t_s − worst settling time)/t_s, then "
                      "lowest installed power, then smaller parts",
    Objective.SIZE: "smaller parts (valve rated flow, pump displacement, relief stage, "
                    "accumulator volume, cylinder area, reservoir area, relief nominal size), "
                    "then lowest installed power",
}


def check_objective(name: str) -> Objective:
    """The :class:`Objective` named ``name``; else an :class:`InputError` (key
    ``objective``) naming the choices."""
    try:
        return Objective(name)
    except ValueError:
        import difflib

        close = difflib.get_close_matches(str(name), [o.value for o in Objective], n=1)
        raise InputError("unknown objective", key="objective", value=name,
                         expected=" | ".join(o.value for o in Objective),
                         hint=f"Did you mean {close[0]!r}?" if close else None) from None


def objective_value(name: str, outcome: Any) -> float:
    """The objective's headline number of a design (SI): W for power, - for margin."""
    if name == "margin":
        return float(outcome.settling_margin)
    return float(outcome.candidate.installed_power())


def sort_key(name: str) -> Callable[[Any], tuple[Any, ...]]:
    """Sort key for design outcomes under objective ``name`` (smaller first)."""
    from hydsize.search.candidates import size_key

    check_objective(name)

    def key(o: Any) -> tuple[Any, ...]:
        ids = tuple(sorted(o.candidate.ids().items()))
        power = o.candidate.installed_power()
        size = size_key(o.candidate.parts)
        if name == "power":
            return (power, size, ids)
        if name == "margin":
            return (-o.settling_margin, power, size, ids)
        return (size, power, ids)

    return key
