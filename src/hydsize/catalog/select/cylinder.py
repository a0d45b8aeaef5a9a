"""Criteria and choice rule of the cylinder (docs/model.md §2).

``cylinder_type`` the part's kind (double-rod or differential) is the one the requirements
name; ``cylinder_area`` A_A ≥ A_e (4.4), the extension side; for a differential cylinder
also ``cylinder_rod_side_area`` A_B ≥ A_e,B (D.9), the retraction side, and, when the
requirements fix it, ``cylinder_area_ratio`` φ within ±10 % of it; ``cylinder_stroke``
stroke (a family's longest) ≥ required; ``cylinder_pressure`` rated pressure ≥ system
pressure; ``hydraulic_frequency`` ω_h ≥ ratio · ω_n (ω_h,min over the stroke, (D.8), for
a differential cylinder).
"""

from __future__ import annotations

from typing import Any

from hydsize.catalog.schema import Part
from hydsize.catalog.select.context import (
    SelectionContext,
    at_least,
    bar,
    cylinder_area,
    cylinder_rod_side_area,
    value_or_inf,
)
from hydsize.catalog.select.results import Evaluation, overall
from hydsize.checks import Check
from hydsize.requirements import Requirements
from hydsize.sizing import hydraulic_natural_frequency, hydraulic_natural_frequency_min

#: The rule that chooses among the adequate parts.
RULE = ("smallest adequate effective area A (then lower rated pressure, shorter "
        "stroke, id)")
#: Largest relative difference of a part's area ratio φ from a required one (hydsize
#: choice: ISO 3320's bore/rod pairs give ratios a few per cent off their nominal φ).
AREA_RATIO_TOLERANCE = 0.10


def _kind(double_rod: bool | None) -> str:
    return "double-rod" if double_rod is not False else "differential (single-rod)"


def evaluate(part: Part, ctx: SelectionContext) -> Evaluation:
    """The criteria of one candidate, with what would fix each failed one."""
    req = ctx.req
    ae = ctx.sizing.area_required
    area = cylinder_area(part)
    area_b = cylinder_rod_side_area(part)
    phi = area / area_b
    stroke = part.get("stroke") if part.get("stroke") is not None else part.get("stroke_max")
    rated = part.get("rated_pressure")
    single = part.flag("double_rod") is False
    kind_ok = single == req.differential
    checks = [
        Check("cylinder_type", 1.0 if kind_ok else 0.0, 1.0, "1", kind_ok,
              f"the part is of the required cylinder.type \"{req.cylinder_type}\" (1: it "
              "is, 0: it is of the other kind)"),
        at_least("cylinder_area", area, ae, "m**2",
            "effective area A ≥ A_e = (B·v_max + F_L)/p_L (4.4)"
            + (", the extension side A_A (full bore)" if req.differential else "")),
    ]
    aeb = ctx.sizing.rod_side_area_required
    if req.differential:
        checks.append(at_least("cylinder_rod_side_area", area_b, aeb, "m**2",
            "rod-side (annulus) area A_B ≥ A_e,B = (B·v_max + F_R)/p_L (D.9), the retraction "
            "side" + ("" if req.retraction_force is not None else
                      "; the load aids retraction (F_R = −F_L)")))
        if req.cylinder_area_ratio is not None:
            lo = req.cylinder_area_ratio * (1.0 - AREA_RATIO_TOLERANCE)
            hi = req.cylinder_area_ratio * (1.0 + AREA_RATIO_TOLERANCE)
            checks.append(Check("cylinder_area_ratio", phi, (lo, hi), "1", lo <= phi <= hi,
                                f"area ratio φ = A_A/A_B within ±{AREA_RATIO_TOLERANCE:.0%} of "
                                f"the required cylinder.area_ratio = {req.cylinder_area_ratio:g}"))
    checks += [
        at_least("cylinder_stroke", stroke, req.stroke, "m",
            "stroke ≥ required stroke"
            + (" (the family's longest stroke: it is ordered at the required length)"
               if part.get("stroke") is None else
               " (ordered from its family at the required length)" if part.family else "")),
        at_least("cylinder_pressure", rated, ctx.system_pressure, "Pa",
            "rated (nominal) pressure ≥ system pressure max(p_S, relief setting)"),
        at_least("hydraulic_frequency", _omega_h(part, area, area_b, stroke, req),
            req.hydraulic_frequency_ratio * ctx.sizing.omega_n, "rad/s",
            ("lowest hydraulic natural frequency over the stroke ω_h,min = "
             "√(β(√A_A + √A_B)²/(L M)) (D.8) (of a double-rod part: √(4βA²/(V_t M)))"
             if req.differential else
             "hydraulic natural frequency ω_h = √(4βA²/(V_t M)) at mid-stroke, V_t = A·stroke")
            + f" ≥ {req.hydraulic_frequency_ratio:g}·ω_n (docs/model.md §2, 'other checks a "
              "designer expects')"),
    ]
    by_name = {c.name: c for c in checks}
    fixes: dict[str, str] = {}
    if by_name["cylinder_type"].passed is False:
        fixes["cylinder_type"] = (f"a {_kind(not req.differential)} cylinder is required "
                                  f"(cylinder.type = \"{req.cylinder_type}\"); this part is "
                                  f"{_kind(part.flag('double_rod'))}")
    if by_name["cylinder_area"].passed is False:
        need_ps = 1.5 * (req.viscous_friction * ctx.sizing.v_max + req.load_force) / area
        fixes["cylinder_area"] = (
            f"needs A ≥ {ae * 1e4:.4g} cm² (4.4), this part has {area * 1e4:.4g} cm²: a larger "
            f"bore or thinner rod, or a supply pressure ≥ {bar(need_ps)} for this area")
    c = by_name.get("cylinder_rod_side_area")
    if c is not None and c.passed is False:
        need_ps = 1.5 * (req.viscous_friction * ctx.sizing.v_max + req.retraction_load) / area_b
        fixes["cylinder_rod_side_area"] = (
            f"the retraction side limits: needs A_B ≥ {aeb * 1e4:.4g} cm² (D.9), this part has "
            f"{area_b * 1e4:.4g} cm²: a thinner rod or a larger bore, or a supply pressure ≥ "
            f"{bar(need_ps)} for this annulus")
    c = by_name.get("cylinder_area_ratio")
    if c is not None and c.passed is False:
        fixes["cylinder_area_ratio"] = (f"φ = {phi:.4g} is not within "
                                        f"±{AREA_RATIO_TOLERANCE:.0%} of the required "
                                        f"{req.cylinder_area_ratio:g}: another rod for this bore")
    if by_name["cylinder_stroke"].passed is False:
        fixes["cylinder_stroke"] = (f"needs a stroke ≥ {req.stroke * 1e3:.4g} mm "
                                    f"(part: {stroke * 1e3:.4g} mm)")  # type: ignore[operator]
    if by_name["cylinder_pressure"].passed is False:
        fixes["cylinder_pressure"] = (f"needs a rating ≥ {bar(ctx.system_pressure)} (part: "
                                      f"{bar(rated)}), or a lower relief setting")  # type: ignore[arg-type]
    return Evaluation(part, checks, overall(checks), fixes)


def _omega_h(part: Part, area: float, area_b: float, stroke: float | None,
             req: Requirements) -> float | None:
    """ω_h [rad/s] of a candidate cylinder with the requirements' moving mass and fluid."""
    if stroke is None:
        return None
    if part.flag("double_rod") is False:
        return hydraulic_natural_frequency_min(req.fluid.bulk_modulus, area, area_b, stroke,
                                               req.moving_mass)[0]
    return hydraulic_natural_frequency(req.fluid.bulk_modulus, area, area * stroke,
                                       req.moving_mass)


def rank(e: Evaluation, ctx: SelectionContext) -> tuple[Any, ...]:
    """Sort key of an adequate candidate under :data:`RULE` (smallest first)."""
    p = e.part
    stroke = p.get("stroke") if p.get("stroke") is not None else value_or_inf(p, "stroke_max")
    return (cylinder_area(p), value_or_inf(p, "rated_pressure"), stroke, len(e.unknown), p.id)


