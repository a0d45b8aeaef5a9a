"""Criteria and choice rule of the bootstrap reservoir (docs/model.md §2).

``reservoir_inlet`` p_S·A_ratio ≥ pump minimum suction pressure as gauge at the
altitude; ``reservoir_rating`` p_S·A_ratio ≤ the reservoir's maximum pressure (and
``reservoir_rating_relief`` at the relief setting when it is above p_S); for a differential
cylinder ``reservoir_stroke`` the piston's travel for the rod's volume difference within half
its stroke.
"""

from __future__ import annotations

import math
from typing import Any

from hydsize.catalog.schema import Part
from hydsize.catalog.select.context import SelectionContext, area_ratio, at_least, at_most, bar
from hydsize.catalog.select.results import Evaluation, overall
from hydsize.checks import Check

#: The rule that chooses among the adequate parts.
RULE = ("area ratio A_S/A_T closest to the required p_T / p_S (3.38), then fewer "
        "unknown criteria, id")


def evaluate(part: Part, ctx: SelectionContext) -> Evaluation:
    """The criteria of one candidate, with what would fix each failed one."""
    req = ctx.req
    ratio = area_ratio(part)
    ps = req.supply_pressure
    pt = ps * ratio
    pmin_abs, pmin_src = ctx.pump_min_inlet_abs()
    pmin_g = None if pmin_abs is None else pmin_abs - ctx.ambient
    rating = part.get("max_reservoir_pressure")
    checks = [
        at_least("reservoir_inlet", pt, pmin_g, "Pa",
            f"static reservoir pressure p_S·A_ratio (3.38) ≥ pump minimum suction pressure as "
            f"gauge at {req.altitude:g} m ({pmin_src})"),
        at_most("reservoir_rating", pt, rating, "Pa",
            "static reservoir pressure p_S·A_ratio (3.38) ≤ the reservoir's maximum pressure"
            + ("" if rating is not None else "; rating not given (unknown)")),
    ]
    if req.differential:  # the bootstrap piston takes up the rod's volume (docs/model.md §3.6)
        checks.append(_stroke_check(part, ctx))
    relief = req.relief_cracking_pressure
    if relief > ps:
        checks.append(at_most("reservoir_rating_relief", relief * ratio, rating, "Pa",
                          "reservoir pressure at the relief setting ≤ its maximum pressure"))
    fixes: dict[str, str] = {}
    if checks[0].passed is False:
        assert pmin_g is not None  # a failed check had a limit (_ge gives None without one)
        fixes["reservoir_inlet"] = (
            f"p_S·A_ratio = {bar(ps)} × {ratio:.4g} = {bar(pt)} below {bar(pmin_g)} "
            f"gauge: an area ratio ≥ {pmin_g / ps:.4g}")
    if checks[1].passed is False:
        assert rating is not None  # a failed check had a limit (_le gives None without one)
        fixes["reservoir_rating"] = (
            f"p_S·A_ratio = {bar(ps)} × {ratio:.4g} = {bar(pt)} above the rating "
            f"{bar(rating)}: an area ratio ≤ {rating / ps:.4g}, or a supply pressure ≤ "
            f"{bar(rating / ratio)}, or a reservoir rated ≥ {bar(pt)}")
    if len(checks) > 2 and checks[2].passed is False:
        assert rating is not None  # a failed check had a limit (_le gives None without one)
        fixes["reservoir_rating_relief"] = (
            f"at the relief setting {bar(relief)} the reservoir sees {bar(relief * ratio)} > "
            f"{bar(rating)}: an area ratio ≤ {rating / relief:.4g} or a lower relief setting")
    return Evaluation(part, checks, overall(checks), fixes)

def _stroke_check(part: Part, ctx: SelectionContext) -> Check:
    """``reservoir_stroke``: the bootstrap piston's travel for the differential cylinder's
    volume over its whole stroke, ΔV/(A_T − A_S), within half the reservoir's stroke (it
    starts half full, ``reservoir.initial_fill``); unknown when the part gives no stroke."""
    a_t, a_s = part.get("low_pressure_area"), part.get("high_pressure_area")
    travel = ctx.sizing.differential_volume / (a_t - a_s)  # type: ignore[operator]
    stroke = part.get("stroke")
    return at_most("reservoir_stroke", travel, None if stroke is None else 0.5 * stroke, "m",
                   "bootstrap-piston travel for the cylinder's differential volume (A_A − A_B)·L "
                   "/ (A_T − A_S) ≤ half the reservoir's stroke (it starts half full)"
                   + ("" if stroke is not None else "; stroke not given (unknown; the "
                      "simulation's reservoir_no_stop verdict checks it with its stroke)"))


def rank(e: Evaluation, ctx: SelectionContext) -> tuple[Any, ...]:
    """Sort key of an adequate candidate under :data:`RULE` (smallest first)."""
    p = e.part
    return (abs(math.log(area_ratio(p) / ctx.sizing.area_ratio)), len(e.unknown), p.id)
