"""Choosing one part per role: evaluate every candidate, rank the adequate ones by the role's
rule, diagnose a role nobody passes; and the same criteria applied to given parts
(``hydsize check``)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import ModuleType

from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import Part, order_cylinder
from hydsize.catalog.select import (
    accumulator,
    cylinder,
    pump,
    relief_valve,
    reservoir,
    servo_valve,
)
from hydsize.catalog.select.context import (
    SelectionContext,
    cylinder_area,
    cylinder_rod_side_area,
    cylinder_stroke,
)
from hydsize.catalog.select.pump import pump_setting
from hydsize.catalog.select.results import DesignSelection, Evaluation, RoleSelection
from hydsize.checks import Check
from hydsize.errors import CatalogError, SizingError
from hydsize.requirements import ROLES, Requirements
from hydsize.sizing import ASSUMED_AREA_RATIO, SizingResult, size_required_area, size_system

#: The criteria and rule of each role, one module each.
ROLE_MODULES: dict[str, ModuleType] = {
    "cylinder": cylinder,
    "pump": pump,
    "servo_valve": servo_valve,
    "relief_valve": relief_valve,
    "accumulator": accumulator,
    "reservoir": reservoir,
}
#: The rule that chooses each role's part among the adequate ones.
RULES = {role: module.RULE for role, module in ROLE_MODULES.items()}


def _diagnose(role: str, evals: list[Evaluation]) -> str:
    """Which criterion every candidate failed and what would fix it (numbers)."""
    if not evals:
        return f"no {role} candidates"
    names = [c.name for c in evals[0].checks]
    common = [n for n in names
              if all(e.check(n) is not None and e.check(n).passed is False for e in evals)]  # type: ignore[union-attr]
    lines = []
    if common:
        for n in common:
            # the fix of the candidate closest to passing this criterion
            best = min(evals, key=lambda e: _shortfall(e.check(n)))  # type: ignore[arg-type]
            desc = best.check(n).description  # type: ignore[union-attr]
            lines.append(f"every {role} candidate fails {n} ({desc}); closest {best.part.id}: "
                         f"{best.fixes.get(n, '')}")
    else:
        lines.append(f"no {role} candidate passes every criterion:")
        for e in evals:
            lines.append(f"  {e.part.id} fails " + ", ".join(
                f"{c.name} ({e.fixes.get(c.name, c.description)})" for c in e.failed))
    return "\n".join(lines)


def _shortfall(c: Check) -> float:
    """Relative distance of a failed check from its limit (for 'closest candidate')."""
    if c.value is None or c.limit is None:
        return math.inf
    if isinstance(c.limit, tuple):
        lo, hi = c.limit
        v = c.value
        return abs(math.log(v / lo)) if v < lo else abs(math.log(v / hi)) if v > 0 else math.inf
    if c.limit == 0 or c.value <= 0:
        return abs(c.value - c.limit)
    return abs(math.log(abs(c.value) / abs(c.limit))) if c.limit > 0 else abs(c.value - c.limit)


def _pinned_part(catalog: Catalog, req: Requirements, role: str) -> Part | None:
    pid = req.pins.get(role)
    if pid is None:
        return None
    part = catalog.get(pid)
    if part.role != role:
        raise CatalogError(
            f"pinned part {pid!r} is a {part.role}, not a {role}",
            key=f"selection › {role}", value=pid,
            hint=f"pin it as [selection] {part.role} = \"{pid}\", or pin a {role} "
                 f"(`hydsize catalog list {role}`)")
    return part


def _select_role(role: str, candidates: list[Part], pinned: Part | None,
                 ctx: SelectionContext) -> RoleSelection:
    if role == "cylinder":  # a family is ordered at the required stroke (docs/catalogs.md)
        candidates = [order_cylinder(p, ctx.req.stroke) for p in candidates]
        pinned = None if pinned is None else order_cylinder(pinned, ctx.req.stroke)
    evals = [ROLE_MODULES[role].evaluate(p, ctx) for p in candidates]
    if pinned is not None and all(e.part.id != pinned.id for e in evals):
        evals.insert(0, ROLE_MODULES[role].evaluate(pinned, ctx))
    rule = RULES[role]
    adequate = sorted((e for e in evals if e.adequate), key=lambda e: ROLE_MODULES[role].rank(e, ctx))
    diagnosis = ""
    if pinned is not None:
        chosen = pinned
        pe = next(e for e in evals if e.part.id == pinned.id)
        rule = (f"pinned by the requirements ([selection] {role} = \"{pinned.id}\"); "
                f"otherwise: {rule}")
        if not pe.adequate:
            alt = ", ".join(e.part.id for e in adequate) or "none"
            diagnosis = (f"pinned {pinned.id} fails "
                         + "; ".join(f"{c.name}: {pe.fixes.get(c.name, c.description)}"
                                     for c in pe.failed)
                         + f". Candidates that pass: {alt}")
    elif adequate:
        chosen = adequate[0].part
    else:
        chosen = None
        diagnosis = _diagnose(role, evals)
    return RoleSelection(role, chosen, pinned is not None, rule, evals, diagnosis,
                         ranking=[e.part.id for e in adequate])


def _sizing_for(req: Requirements, cyl: Part | None, notes: list[str]) -> SizingResult:
    if cyl is not None:
        area = cylinder_area(cyl)
        stroke = cylinder_stroke(cyl, req)
        try:
            return size_system(req, area, area * stroke, rod_side_area=(
                cylinder_rod_side_area(cyl) if req.differential else None), stroke=stroke)
        except SizingError as exc:
            notes.append(f"sizing with {cyl.id} impossible ({exc}); sized with "
                         "the requirement's area instead")
    return size_system(req)


def _finish(ctx: SelectionContext, roles: dict[str, RoleSelection], notes: list[str]) -> DesignSelection:
    settings: dict[str, float] = {
        "relief_cracking_pressure": ctx.req.relief_cracking_pressure,
        "accumulator_precharge": ctx.sizing.accumulator_precharge,
        "system_pressure": ctx.system_pressure,
    }
    cyl = ctx.cylinder
    if cyl is not None and cyl.get("stroke") is None:
        # a series entry (stroke_max): the cylinder is ordered at the required stroke
        settings["cylinder_stroke"] = ctx.req.stroke
        roles["cylinder"].settings["cylinder_stroke"] = ctx.req.stroke
    if ctx.pump_displacement is not None:
        settings["pump_displacement"] = ctx.pump_displacement
        settings["pump_flow"] = ctx.pump_delivery
        roles["pump"].settings.update(pump_displacement=ctx.pump_displacement,
                                      pump_flow=ctx.pump_delivery)
    pt, _ = ctx.static_reservoir_pressure()
    if ctx.reservoir is not None:
        settings["reservoir_static_pressure"] = pt
        roles["reservoir"].settings["reservoir_static_pressure"] = pt
    settings["pump_inlet_pressure_abs"] = ctx.ambient + pt
    if "relief_valve" in roles:
        roles["relief_valve"].settings["relief_cracking_pressure"] = \
            ctx.req.relief_cracking_pressure
    if "accumulator" in roles:
        roles["accumulator"].settings["accumulator_precharge"] = ctx.sizing.accumulator_precharge
    notes.append("K_v convention: sizing and catalogue use the total valve drop (4.7)–(4.9); the "
                 "simulator uses the per-edge K_edge = √2·K_v,cat (docs/model.md inconsistency 1)")
    passed = all(role in roles and roles[role].passed for role in ROLES)
    return DesignSelection(ctx.sizing, roles, passed, settings, notes)


def _with_custom(role: str, rs: RoleSelection, ctx: SelectionContext,
                 chosen: Mapping[str, Part | None]) -> RoleSelection:
    """``rs`` with a part designed to specification where no catalogue part passes
    (:mod:`hydsize.catalog.custom`): evaluated by the same criteria and chosen when none of
    them fails; otherwise ``rs`` itself, the custom part's failures added to its diagnosis."""
    from hydsize.catalog import custom

    if rs.chosen is not None or rs.pinned:
        return rs
    parts = {r: p for r, p in chosen.items() if p is not None}
    part = (custom.design_accumulator(ctx.req, ctx.sizing) if role == "accumulator"
            else custom.design_reservoir(ctx.req, ctx.sizing, parts))
    e = ROLE_MODULES[role].evaluate(part, ctx)
    reason = rs.diagnosis
    if not e.adequate:
        why = "; ".join(f"{c.name}: {e.fixes.get(c.name, c.description)}" for c in e.failed)
        return RoleSelection(role, None, False, rs.rule, rs.candidates + [e],
                             rs.diagnosis + f"\na {role} designed to specification would "
                             f"fail too ({part.id}: {why})", ranking=rs.ranking)
    rule = (f"designed to a procurement specification (docs/catalogs.md \"Parts designed to "
            f"specification\"): no catalogue {role} passes; otherwise: {rs.rule}")
    return RoleSelection(role, part, False, rule, rs.candidates + [e], "",
                         ranking=[part.id], custom_reason=reason)


def select_design(req: Requirements, catalog: Catalog, *, custom: bool = True) -> DesignSelection:
    """Choose one part per role from ``catalog`` for ``req`` (docs/model.md §2).

    Order: cylinder (sizing then runs with its area), pump (displacement set), servo valve,
    relief valve, accumulator, reservoir; the pump is then re-evaluated against the chosen
    reservoir's static pressure (its inlet criterion first uses the required p_T).

    With ``custom`` (the default), a role in which no catalogue part passes — the
    accumulator or the reservoir, not pinned — gets a part designed to a procurement
    specification (:mod:`hydsize.catalog.custom`), chosen when it passes every criterion;
    ``custom=False`` (``--no-custom``) leaves the role unmet with the diagnosis.

    Raises
    ------
    CatalogError
        No parts of a role in the catalogues; a pinned id unknown (with suggestions) or of
        the wrong role.
    """
    pins = {role: _pinned_part(catalog, req, role) for role in ROLES}
    pools = {role: catalog.require(role) for role in ROLES}
    notes: list[str] = []
    ae = size_required_area(req)
    ctx = SelectionContext(req, size_system(req, ae))
    roles: dict[str, RoleSelection] = {}
    roles["cylinder"] = _select_role("cylinder", pools["cylinder"], pins["cylinder"], ctx)
    cyl = roles["cylinder"].chosen
    if cyl is None:
        notes.append("no cylinder selected: sized with "
                     + ("the requirement's cylinder_area" if req.cylinder_area else
                        "the requirement's cylinder bore and rod" if req.cylinder_bore else
                        "A_e (4.4)")
                     + (f" and an assumed area ratio φ = {ASSUMED_AREA_RATIO:g} (an ISO 3320 "
                        "preferred ratio; cylinder.area_ratio sets it)"
                        if req.differential and req.cylinder_area_ratio is None
                        and req.cylinder_bore is None else ""))
    ctx.sizing = _sizing_for(req, cyl, notes)
    ctx.cylinder = cyl
    ctx.reservoir = pins["reservoir"]

    def pick_pump() -> None:
        roles["pump"] = _select_role("pump", pools["pump"], pins["pump"], ctx)
        ctx.pump = roles["pump"].chosen
        ctx.pump_displacement = None if ctx.pump is None else pump_setting(ctx.pump, ctx)

    def pick(role: str) -> None:
        roles[role] = _select_role(role, pools[role], pins[role], ctx)
        if custom and role in ("accumulator", "reservoir"):
            roles[role] = _with_custom(role, roles[role], ctx,
                                       {r: rs.chosen for r, rs in roles.items()})

    pick_pump()
    for role in ("servo_valve", "relief_valve", "accumulator", "reservoir"):
        if role == "accumulator":
            ctx.size_accumulator_hold(roles["servo_valve"].chosen)
        pick(role)
    if pins["reservoir"] is None and roles["reservoir"].chosen is not None:
        ctx.reservoir = roles["reservoir"].chosen
        before = ctx.pump.id if ctx.pump else None
        pick_pump()
        if (ctx.pump.id if ctx.pump else None) != before:
            for role in ("relief_valve", "reservoir"):
                pick(role)
            ctx.reservoir = roles["reservoir"].chosen
    return _finish(ctx, roles, notes)


def evaluate_parts(
    req: Requirements,
    parts: Mapping[str, Part],
    settings: Mapping[str, float] | None = None,
) -> DesignSelection:
    """Apply the selection criteria to given parts, one per role, without choosing.

    Used by ``hydsize check`` on a design file's copied part data.

    Parameters
    ----------
    req : Requirements
        The design's requirements.
    parts : Mapping[str, Part]
        role → part.  A missing role makes the design fail (diagnosis says so).
    settings : Mapping[str, float], optional
        Settings the design states, SI: ``pump_displacement`` [m³/rev] is then checked
        (``pump_setting``) instead of being computed.

    Raises
    ------
    CatalogError
        When a part stands under a role it does not have.
    """
    for role, given in parts.items():
        if role not in ROLES:
            raise CatalogError("unknown role", key=f"parts › {role}", value=role,
                               expected="one of " + ", ".join(ROLES))
        if given.role != role:
            raise CatalogError(f"part {given.id!r} is a {given.role}, not a {role}",
                               key=f"parts › {role}", value=given.id)
    notes: list[str] = []
    ctx = SelectionContext(req, _sizing_for(req, parts.get("cylinder"), notes),
                   given_settings=dict(settings or {}))
    ctx.cylinder = parts.get("cylinder")
    ctx.reservoir = parts.get("reservoir")
    ctx.pump = parts.get("pump")
    if ctx.pump is not None:
        ctx.pump_displacement = pump_setting(ctx.pump, ctx)
    ctx.size_accumulator_hold(parts.get("servo_valve"))
    roles: dict[str, RoleSelection] = {}
    for role in ROLES:
        part = parts.get(role)
        if part is None:
            roles[role] = RoleSelection(role, None, False, "given parts (no choice)", [],
                                        f"no {role} part given")
            continue
        e = ROLE_MODULES[role].evaluate(part, ctx)
        diag = "" if e.adequate else f"{part.id} fails " + "; ".join(
            f"{c.name}: {e.fixes.get(c.name, c.description)}" for c in e.failed)
        roles[role] = RoleSelection(role, part, True, "given part (design file), not chosen",
                                    [e], diag)
    return _finish(ctx, roles, notes)
