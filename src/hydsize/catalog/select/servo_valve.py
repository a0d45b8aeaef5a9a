"""Criteria and choice rule of the servo valve (docs/model.md §2).

``kv_band`` K_v/f ≤ K_v,cat ≤ f·K_v (4.9); ``valve_frequency`` f_valve ≥ ratio · ω_n / 2π;
``valve_pressure`` maximum operating pressure ≥ system pressure.  A natural frequency that
is only *estimated* for the simulation (hydsize.catalog.estimate) is not a rated value: the
frequency criterion stays unknown for such a valve.
"""

from __future__ import annotations

import math
from typing import Any

from hydsize.catalog.schema import KV_UNIT, Part
from hydsize.catalog.select.context import SelectionContext, at_least, bar
from hydsize.catalog.select.results import Evaluation, overall
from hydsize.checks import Check

#: The rule that chooses among the adequate parts.
RULE = ("K_v,cat closest to the required K_v (smallest |ln(K_v,cat / K_v)|, then "
        "fewer unknown criteria, id)")


def evaluate(part: Part, ctx: SelectionContext) -> Evaluation:
    """The criteria of one candidate, with what would fix each failed one."""
    req, s = ctx.req, ctx.sizing
    qn, dpn = part.get("rated_flow"), part.get("rated_pressure_drop")
    assert qn is not None and dpn is not None  # required servo_valve fields (schema.REQUIRED)
    kv = part.get("flow_coefficient")
    if kv is None:
        kv = qn / math.sqrt(dpn)
    f = part.get("natural_frequency")
    f_min = s.valve_frequency_min / (2 * math.pi)
    kv_req, kv_min, kv_max = ctx.kv_required_for(part)
    how = (f"q/√Δp_T = {kv_req:.3e} (4.8)" if not req.differential else
           f"{kv_req:.3e}, the {s.limiting_direction} of (D.5)" if kv_req == s.kv_required
           else f"{kv_req:.3e} of (D.5) for this spool's flow ratio {part.get('flow_ratio'):g}")
    checks = [
        Check("kv_band", kv, (kv_min, kv_max), KV_UNIT, kv_min <= kv <= kv_max,
              f"K_v,cat = Q_n/√Δp_n within K_v/{req.kv_band_factor:g} … "
              f"{req.kv_band_factor:g}·K_v, K_v = {how}, (4.9)"),
        at_least("valve_frequency", f, f_min, "Hz",
            f"valve natural frequency ≥ {req.valve_frequency_ratio:g}·ω_n/2π "
            "(Moog 'how to select': servovalve 90° frequency ≥ 3× the loop's)"
            + ("" if f is not None else "; not given for this valve (unknown)")),
        at_least("valve_pressure", part.get("max_pressure"), ctx.system_pressure, "Pa",
            "maximum operating pressure ≥ system pressure max(p_S, relief setting)"
            + ("" if part.get("max_pressure") is not None else "; not given (unknown)")),
    ]
    fixes: dict[str, str] = {}
    if checks[0].passed is False:
        fixes["kv_band"] = (
            f"K_v,cat {kv:.3e} outside {kv_min:.3e} … {kv_max:.3e}: a valve rated "
            f"{kv_min * math.sqrt(dpn) * 6e4:.3g} … {kv_max * math.sqrt(dpn) * 6e4:.3g} L/min "
            f"at {bar(dpn)} total drop, closest to {kv_req * math.sqrt(dpn) * 6e4:.3g} "
            "L/min")
    if checks[1].passed is False:
        fixes["valve_frequency"] = f"needs a valve natural frequency ≥ {f_min:.3g} Hz"
    if checks[2].passed is False:
        fixes["valve_pressure"] = (f"needs a maximum operating pressure ≥ "
                                   f"{bar(ctx.system_pressure)}, or a lower relief setting")
    return Evaluation(part, checks, overall(checks), fixes)

def rank(e: Evaluation, ctx: SelectionContext) -> tuple[Any, ...]:
    """Sort key of an adequate candidate under :data:`RULE` (smallest first)."""
    p = e.part
    kv = e.check("kv_band").value  # type: ignore[union-attr]
    return (abs(math.log(kv / ctx.kv_required_for(p)[0])), len(e.unknown), p.id)  # type: ignore[operator]
