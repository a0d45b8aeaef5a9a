"""Criteria and choice rule of the relief valve (docs/model.md §2).

``relief_range`` setting within the pressure stage; ``relief_flow`` max flow ≥ the
pump's delivered flow.
"""

from __future__ import annotations

import math
from typing import Any

from hydsize.catalog.estimate import nominal_size_number
from hydsize.catalog.schema import Part
from hydsize.catalog.select.context import SelectionContext, at_least, bar, value_or_inf
from hydsize.catalog.select.results import Evaluation, overall
from hydsize.checks import Check

#: The rule that chooses among the adequate parts.
RULE = ("smallest adequate pressure stage (finest setting range), then fewer "
        "unknown criteria, then the smallest nominal size (NG), id")


def evaluate(part: Part, ctx: SelectionContext) -> Evaluation:
    """The criteria of one candidate, with what would fix each failed one."""
    setting = ctx.req.relief_cracking_pressure
    hi, lo = part.get("pressure_stage"), part.get("setting_min")
    assert hi is not None  # a required relief_valve field (schema.REQUIRED)
    if lo is None:
        rng = Check("relief_range", setting, hi, "Pa", setting <= hi,
                    "relief setting ≤ the pressure stage (highest setting; the stage's lowest "
                    "setting is not given)")
    else:
        rng = Check("relief_range", setting, (lo, hi), "Pa", lo <= setting <= hi,
                    "relief setting within the pressure stage's setting range")
    q = ctx.pump_delivery
    checks = [
        rng,
        at_least("relief_flow", part.get("max_flow"), q, "m**3/s",
            "maximum flow ≥ the pump's delivered flow (the relief valve may pass all of it)"
            + ("" if part.get("max_flow") is not None else "; max flow not given (unknown)")),
    ]
    fixes: dict[str, str] = {}
    if rng.passed is False:
        fixes["relief_range"] = (f"setting {bar(setting)} is outside the stage "
                                 f"({bar(lo) + ' … ' if lo else '≤ '}{bar(hi)}): choose a "
                                 f"stage covering {bar(setting)}")
    if checks[1].passed is False:
        fixes["relief_flow"] = f"needs a maximum flow ≥ {q * 6e4:.4g} L/min"
    return Evaluation(part, checks, overall(checks), fixes)

def rank(e: Evaluation, ctx: SelectionContext) -> tuple[Any, ...]:
    """Sort key of an adequate candidate under :data:`RULE` (smallest first)."""
    p = e.part
    ng = nominal_size_number(p.data.get("nominal_size"))  # type: ignore[arg-type]
    return (value_or_inf(p, "pressure_stage"), len(e.unknown),
            math.inf if ng is None else ng, p.id)
