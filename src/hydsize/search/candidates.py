"""Candidate designs of ``hydsize size --verify`` (docs/verify.md §3).

Per role, the catalogue parts that pass the static criteria (or are unknown on some), plus
*near misses*: parts whose every failed criterion misses its limit by at most
``near_margin`` (relative, default 10 %).  A near miss is simulated and reported (it is
how the nearest designs are diagnosed) but a design with a static failure is never
*verified*.

Pruning, so that the count stays bounded and the search deterministic:

1. per role at most ``max_per_role`` adequate parts (default 4; the selection's choice
   first, then in the order of the role's choice rule, then smaller parts) and at most :data:`NEAR_PER_ROLE` (2) near misses, the
   smallest misses first; a pinned role (``[selection]``) has only its pinned part;
2. every combination is re-evaluated with the static criteria in its own context
   (:func:`hydsize.catalog.select.evaluate_parts`: the pump's inlet depends on the
   reservoir, the relief valve's flow on the pump); a combination with a failure beyond
   the margin is dropped;
3. the rest are ordered by (simulable first — a design whose parts lack a simulation
   parameter cannot be verified —, number of near-miss failures, installed power p_S·q_P,
   smaller parts, ids) and at most ``max_designs`` (default 48) are kept.

Candidates whose simulation parameters are identical (e.g. relief valves of one series
that differ only in their pressure stage, whose valve data the design assumes from the
thesis's valve) share their simulations (:mod:`hydsize.search.verify`).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from typing import Any

from hydsize.catalog.estimate import nominal_size_number
from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import Part
from hydsize.catalog.select import DesignSelection, Evaluation, evaluate_parts, select_design
from hydsize.checks import Check
from hydsize.design import Assembled, assemble_circuit
from hydsize.requirements import ROLES, Requirements

#: A failed static criterion within this relative miss makes a near miss (hydsize choice).
NEAR_MISS_MARGIN = 0.10
#: Parts kept per role (hydsize choice: 4⁶ combinations at most before the cap).
MAX_PER_ROLE = 4
#: Near misses kept per role besides those (hydsize choice).
NEAR_PER_ROLE = 2
#: Combinations kept for simulation (hydsize choice: ≈ 10 s of simulation on 2 cores).
MAX_DESIGNS = 48


def relative_miss(c: Check) -> float:
    """How far a failed criterion misses its limit, relative (0.05 = 5 %); inf if unknown."""
    if c.value is None or c.limit is None:
        return math.inf
    v = float(c.value)
    if isinstance(c.limit, tuple):
        lo, hi = c.limit
        if lo <= v <= hi:
            return 0.0
        lim = lo if v < lo else hi
    else:
        lim = float(c.limit)
    if lim == 0.0 or v <= 0.0 or lim < 0.0:
        return math.inf if v != lim else 0.0
    return abs(max(v, lim) / min(v, lim) - 1.0)


@dataclass(frozen=True)
class RoleCandidate:
    """One part considered for a role: kind ``pass``, ``unknown`` or ``near`` (miss)."""

    part: Part
    kind: str
    miss: float
    evaluation: Evaluation


@dataclass
class CandidateDesign:
    """One combination of parts, its static evaluation and its simulation parameters."""

    index: int
    parts: dict[str, Part]
    selection: DesignSelection
    assembled: Assembled
    near: list[tuple[str, Check, float]] = field(default_factory=list)  #: (role, check, miss)
    supply_pressure: float = math.nan  #: p_S of the requirements, gauge [Pa]

    @property
    def static_passed(self) -> bool:
        return not self.selection.failures()

    @property
    def simulable(self) -> bool:
        return self.assembled.circuit is not None

    def ids(self) -> dict[str, str]:
        return {role: self.parts[role].id for role in ROLES if role in self.parts}

    def installed_power(self) -> float:
        """p_S·q_P [W]: supply pressure × the pump's delivered flow at its setting."""
        q = self.selection.settings.get("pump_flow")
        return math.inf if q is None else self.supply_pressure * q


def _size_value(role: str, p: Part) -> float:
    fld = {"cylinder": "area", "pump": "displacement", "servo_valve": "rated_flow",
           "relief_valve": "pressure_stage", "accumulator": "volume",
           "reservoir": "low_pressure_area"}[role]
    v = p.get(fld)
    return math.inf if v is None else float(v)


def size_key(parts: dict[str, Part]) -> tuple[float, ...]:
    """"Smaller parts": valve rated flow, pump V_g, relief stage, accumulator volume,
    cylinder area, reservoir area, compared in this order; then the relief valve's nominal
    size (NG6 before NG10 in one stage)."""
    order = ("servo_valve", "pump", "relief_valve", "accumulator", "cylinder", "reservoir")
    key = tuple(_size_value(r, parts[r]) if r in parts else math.inf for r in order)
    rv = parts.get("relief_valve")
    ng = None if rv is None else nominal_size_number(rv.data.get("nominal_size"))  # type: ignore[arg-type]
    return key + (math.inf if ng is None else ng,)


def role_candidates(req: Requirements, catalog: Catalog, *, near_margin: float = NEAR_MISS_MARGIN,
                    max_per_role: int = MAX_PER_ROLE,
                    unmet: dict[str, str] | None = None) -> dict[str, list[RoleCandidate]]:
    """Per role, the parts to combine (see the module docstring), deterministic order.

    ``unmet``, when given, receives role → the selection's diagnosis for every role in
    which no part passes (or is unknown on) every static criterion.
    """
    sel = select_design(req, catalog)
    out: dict[str, list[RoleCandidate]] = {}
    for role in ROLES:
        rs = sel.roles[role]
        evals = rs.candidates
        if rs.pinned and rs.chosen is not None:
            evals = [e for e in evals if e.part.id == rs.chosen.id]
        ranked: list[RoleCandidate] = []
        near: list[RoleCandidate] = []
        chosen_id = rs.chosen.id if rs.chosen is not None else None
        for e in evals:
            if e.adequate:
                ranked.append(RoleCandidate(e.part, "pass" if e.passed else "unknown", 0.0, e))
            else:
                miss = max(relative_miss(c) for c in e.failed)
                if miss <= near_margin or rs.pinned:
                    near.append(RoleCandidate(e.part, "near", miss, e))
        # the selection's own choice first, then the order of the role's choice rule
        # (e.g. K_v closest to the required one), then smaller parts
        order = {pid: i for i, pid in enumerate(rs.ranking)}
        ranked.sort(key=lambda c: (c.part.id != chosen_id, order.get(c.part.id, len(order)),
                                   _size_value(role, c.part), c.part.id))
        near.sort(key=lambda c: (c.miss, c.part.id))
        out[role] = ranked[:max_per_role] + near[:NEAR_PER_ROLE]
        if unmet is not None and not ranked:
            unmet[role] = rs.diagnosis or f"no {role} part passes"
    return out


def candidate_designs(
    req: Requirements, catalog: Catalog, *, near_margin: float = NEAR_MISS_MARGIN,
    max_per_role: int = MAX_PER_ROLE, max_designs: int = MAX_DESIGNS,
) -> tuple[list[CandidateDesign], dict[str, int], dict[str, str]]:
    """The combinations to simulate, counts of what was pruned (docs/verify.md §3), and
    the roles no part meets (role → diagnosis)."""
    unmet: dict[str, str] = {}
    pools = role_candidates(req, catalog, near_margin=near_margin, max_per_role=max_per_role,
                            unmet=unmet)
    counts = {"combinations": 0, "pruned_static": 0, "pruned_cap": 0}
    kept: list[tuple[tuple[Any, ...], dict[str, Part], DesignSelection,
                     list[tuple[str, Check, float]], Assembled]] = []
    if any(not pools[r] for r in ROLES):
        return [], counts | {"empty_roles": sum(1 for r in ROLES if not pools[r])}, unmet
    for combo in itertools.product(*(pools[r] for r in ROLES)):
        counts["combinations"] += 1
        parts = {r: c.part for r, c in zip(ROLES, combo, strict=True)}
        sel = evaluate_parts(req, parts)
        near = [(role, c, relative_miss(c)) for role, c in sel.failures()]
        if any(m > near_margin for _, _, m in near) and not any(
                req.pins.get(role) in (parts[role].id, parts[role].family)
                for role, _, _ in near):
            counts["pruned_static"] += 1
            continue
        assembled = assemble_circuit(req, sel.sizing, sel.settings, parts, catalog)
        q = sel.settings.get("pump_flow", math.inf)
        key = (assembled.circuit is None, len(near), req.supply_pressure * q, size_key(parts),
               tuple(parts[r].id for r in ROLES))
        kept.append((key, parts, sel, near, assembled))
    kept.sort(key=lambda k: k[0])
    counts["pruned_cap"] = max(0, len(kept) - max_designs)
    designs = []
    for i, (_key, parts, sel, near, assembled) in enumerate(kept[:max_designs]):
        designs.append(CandidateDesign(i, parts, sel, assembled, near, req.supply_pressure))
    return designs, counts, unmet
