"""Candidate designs of ``hydsize size --verify`` (docs/verify.md §3).

Per role, the catalogue parts that pass the static criteria (or are unknown on some) —
every one of them, no cap — plus *near misses*: parts whose every failed criterion misses
its limit by at most ``near_margin`` (relative, default 10 %; at most :data:`NEAR_PER_ROLE`
per role, the smallest misses first).  A near miss is simulated only to diagnose when
nothing verifies; a design with a static failure is never *verified*.  A role no
catalogue part fills has the part designed to specification (:mod:`hydsize.catalog.custom`)
unless ``custom`` is off; a pinned role (``[selection]``) has only its pinned part.

The search space is the product of the per-role pools, one product per cylinder (each
cylinder's pools are evaluated with the sizing for that cylinder).  It is never formed:
:class:`CandidateStream` enumerates it **in the order of the objective** — fewest near-miss
parts, then the installed power p_S·q_P and the smaller parts for ``power`` and ``margin``,
or the smaller parts then the power for ``size``, then the ids — by a best-first walk of
the index lattice (each pool sorted by its share of the key, the key monotone in every
index, so a heap of frontier indices yields the combinations in key order).  Only the
combinations the search reaches are evaluated with every static criterion *in their own
context* (:func:`hydsize.catalog.select.evaluate_parts`: the pump's inlet depends on the
reservoir, the relief valve's flow on the pump; a custom part designed again for them),
re-keyed, and dropped when a failure misses by more than the margin.  So the cost of a
search grows with the number of designs it simulates, not with the product of the
catalogues' sizes.

Candidates whose simulation parameters are identical (e.g. a DBD cartridge and a threaded
DBD of the same size and stage, whose poppet data are the same estimates) share their
simulations (:mod:`hydsize.search.verify`).
"""

from __future__ import annotations

import dataclasses
import heapq
import itertools
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from hydsize.catalog import custom as custom_parts
from hydsize.catalog.estimate import nominal_size_number
from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import Part
from hydsize.catalog.select import DesignSelection, Evaluation, evaluate_parts, select_design
from hydsize.catalog.select.pump import pump_setting
from hydsize.checks import Check
from hydsize.design import Assembled, assemble_circuit
from hydsize.requirements import ROLES, Requirements

#: A failed static criterion within this relative miss makes a near miss (hydsize choice).
NEAR_MISS_MARGIN = 0.10
#: Near misses kept per role besides the adequate parts (hydsize choice).
NEAR_PER_ROLE = 2
#: Designs simulated at most while looking for verified ones (hydsize choice: ≈ 10 s of
#: simulation on 2 cores; reached only when few designs verify, or with ``margin``).
MAX_DESIGNS = 48
#: Order of the roles in "smaller parts" (:func:`size_key`).
SIZE_ORDER = ("servo_valve", "pump", "relief_valve", "accumulator", "cylinder", "reservoir")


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
    """One part considered for a role: kind ``pass``, ``unknown``, ``custom`` (designed to
    specification) or ``near`` (miss)."""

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

    @property
    def custom_roles(self) -> list[str]:
        """Roles whose part is designed to specification."""
        return [r for r in ROLES if r in self.parts and self.parts[r].custom]


def _size_value(role: str, p: Part) -> float:
    fld = {"cylinder": "area", "pump": "displacement", "servo_valve": "rated_flow",
           "relief_valve": "pressure_stage", "accumulator": "volume",
           "reservoir": "low_pressure_area"}[role]
    v = p.get(fld)
    return math.inf if v is None else float(v)


def _nominal_size(p: Part | None) -> float:
    ng = None if p is None else nominal_size_number(p.data.get("nominal_size"))  # type: ignore[arg-type]
    return math.inf if ng is None else ng


def size_key(parts: dict[str, Part]) -> tuple[float, ...]:
    """"Smaller parts": valve rated flow, pump V_g, relief stage, accumulator volume,
    cylinder area, reservoir area, compared in this order; then the relief valve's nominal
    size (NG6 before NG10 in one stage)."""
    key = tuple(_size_value(r, parts[r]) if r in parts else math.inf for r in SIZE_ORDER)
    return key + (_nominal_size(parts.get("relief_valve")),)


def static_key(objective: str, n_near: int, power: float, size: tuple[float, ...],
               ids: tuple[Any, ...]) -> tuple[Any, ...]:
    """The order in which the search takes the designs (smaller first): fewest near-miss
    failures, then the objective's static part — ``size``: smaller parts, then power;
    ``power`` and ``margin`` (whose margin needs the simulation): power, then smaller
    parts — then the ids."""
    if objective == "size":
        return (n_near, size, power, ids)
    return (n_near, power, size, ids)


def _pool(role: str, rs: Any, near_margin: float, pinned: bool) -> list[RoleCandidate]:
    evals = rs.candidates
    if pinned and rs.chosen is not None:
        evals = [e for e in evals if e.part.id == rs.chosen.id]
    ranked: list[RoleCandidate] = []
    near: list[RoleCandidate] = []
    for e in evals:
        if e.adequate:
            kind = "custom" if e.part.custom else "pass" if e.passed else "unknown"
            ranked.append(RoleCandidate(e.part, kind, 0.0, e))
        else:
            miss = max(relative_miss(c) for c in e.failed)
            if miss <= near_margin or pinned:
                near.append(RoleCandidate(e.part, "near", miss, e))
    near.sort(key=lambda c: (c.miss, c.part.id))
    return ranked + near[:NEAR_PER_ROLE]


def role_candidates(req: Requirements, catalog: Catalog, *, near_margin: float = NEAR_MISS_MARGIN,
                    unmet: dict[str, str] | None = None, custom: bool = True,
                    selection: DesignSelection | None = None) -> dict[str, list[RoleCandidate]]:
    """Per role, the parts to combine (see the module docstring), in the selection's order.

    ``unmet``, when given, receives role → the selection's diagnosis for every role in
    which no part passes (or is unknown on) every static criterion.  ``selection``: the
    selection whose evaluations to use (default :func:`select_design` of ``req``).
    """
    sel = selection if selection is not None else select_design(req, catalog, custom=custom)
    out: dict[str, list[RoleCandidate]] = {}
    for role in ROLES:
        rs = sel.roles[role]
        pool = _pool(role, rs, near_margin, rs.pinned)
        out[role] = pool
        if unmet is not None and not any(c.kind != "near" for c in pool):
            unmet[role] = rs.diagnosis or f"no {role} part passes"
    return out


def _pool_keys(role: str, pool: list[RoleCandidate], objective: str,
               delivery: Callable[[Part], float]) -> list[tuple[Any, ...]]:
    """Each pool entry's share of :func:`static_key`, for sorting the pool."""
    keys = []
    for c in pool:
        near = c.kind == "near"
        size = _size_value(role, c.part)
        extra = _nominal_size(c.part) if role == "relief_valve" else 0.0
        if role == "pump":
            q = delivery(c.part)
            k: tuple[Any, ...] = ((near, size, q) if objective == "size" else (near, q, size))
        else:
            k = (near, size, extra)
        keys.append(k + (c.part.id,))
    return keys


@dataclass(order=True)
class _Item:
    key: tuple[Any, ...]
    seq: int
    cylinder: int = field(compare=False)
    index: tuple[int, ...] = field(compare=False)
    design: CandidateDesign | None = field(compare=False, default=None)


#: The roles combined per cylinder, in the order of the index tuples.
_OTHER = tuple(r for r in ROLES if r != "cylinder")


class CandidateStream:
    """The candidate designs in the order of the objective (module docstring), evaluated
    statically on demand.

    Iterate it (or call :meth:`take`) for :class:`CandidateDesign` objects; :attr:`counts`
    says how many combinations the space holds, how many were evaluated, and how many of
    those a static failure beyond the margin pruned.
    """

    def __init__(self, req: Requirements, catalog: Catalog, *, objective: str = "power",
                 near_margin: float = NEAR_MISS_MARGIN, custom: bool = True) -> None:
        self.req, self.catalog, self.objective = req, catalog, objective
        self.near_margin = near_margin
        self.unmet: dict[str, str] = {}
        self.selection = select_design(req, catalog, custom=custom)
        base = role_candidates(req, catalog, near_margin=near_margin, unmet=self.unmet,
                               custom=custom, selection=self.selection)
        self.counts = {"combinations": 0, "evaluated": 0, "pruned_static": 0}
        self._seq = itertools.count()
        self._heap: list[_Item] = []
        self._seen: set[tuple[int, tuple[int, ...]]] = set()
        self._cylinders: list[tuple[RoleCandidate, list[list[RoleCandidate]],
                                    list[list[tuple[Any, ...]]], Any]] = []
        self._index = itertools.count()
        if any(not base[r] for r in ROLES):
            self.counts["empty_roles"] = sum(1 for r in ROLES if not base[r])
            return
        for cyl in base["cylinder"]:
            pools = base if cyl.part.id == (self.selection.roles["cylinder"].chosen.id
                                            if self.selection.roles["cylinder"].chosen
                                            else None) else self._pools_for(cyl, custom)
            if pools is None or any(not pools[r] for r in _OTHER):
                continue
            ctx_sizing = self._sizing_for(cyl.part)
            delivery = self._delivery(cyl.part, ctx_sizing)
            ordered, keys = [], []
            for r in _OTHER:
                pk = _pool_keys(r, pools[r], objective, delivery)
                order = sorted(range(len(pk)), key=pk.__getitem__)
                ordered.append([pools[r][i] for i in order])
                keys.append([pk[i] for i in order])
            self._cylinders.append((cyl, ordered, keys, delivery))
            self.counts["combinations"] += math.prod(len(p) for p in ordered)
            self._push_raw(len(self._cylinders) - 1, (0,) * len(_OTHER))

    # --- the lattice walk ----------------------------------------------------------------

    def _pools_for(self, cyl: RoleCandidate, custom: bool) -> dict[str, list[RoleCandidate]] | None:
        pins = dict(self.req.pins)
        pins["cylinder"] = cyl.part.family or cyl.part.id
        req = dataclasses.replace(self.req, pins=pins)
        sel = select_design(req, self.catalog, custom=custom)
        pools = role_candidates(req, self.catalog, near_margin=self.near_margin, custom=custom,
                                selection=sel)
        pools["cylinder"] = [cyl]
        return pools

    def _sizing_for(self, cyl: Part) -> Any:
        from hydsize.catalog.select.choose import _sizing_for

        return _sizing_for(self.req, cyl, [])

    def _delivery(self, cyl: Part, sizing: Any) -> Callable[[Part], float]:
        from hydsize.catalog.select.context import SelectionContext

        ctx = SelectionContext(self.req, sizing, cylinder=cyl)
        cache: dict[str, float] = {}

        def delivery(pump: Part) -> float:
            if pump.id not in cache:
                cache[pump.id] = pump_setting(pump, ctx) * self.req.pump_speed
            return cache[pump.id]

        return delivery

    def _raw_key(self, ci: int, index: tuple[int, ...]) -> tuple[Any, ...]:
        cyl, pools, _keys, delivery = self._cylinders[ci]
        parts = {"cylinder": cyl.part} | {r: pools[j][i].part
                                           for j, (r, i) in enumerate(zip(_OTHER, index,
                                                                          strict=True))}
        n_near = (cyl.kind == "near") + sum(pools[j][i].kind == "near"
                                            for j, i in enumerate(index))
        power = self.req.supply_pressure * delivery(parts["pump"])
        ids = tuple(sorted((r, parts[r].id) for r in ROLES))  # as objective.sort_key
        return (False,) + static_key(self.objective, n_near, power, size_key(parts), ids)

    def _push_raw(self, ci: int, index: tuple[int, ...]) -> None:
        if (ci, index) in self._seen:
            return
        self._seen.add((ci, index))
        heapq.heappush(self._heap, _Item(self._raw_key(ci, index), next(self._seq), ci, index))

    def _evaluate(self, ci: int, index: tuple[int, ...]) -> CandidateDesign | None:
        cyl, pools, _keys, _d = self._cylinders[ci]
        parts = {"cylinder": cyl.part} | {r: pools[j][i].part
                                           for j, (r, i) in enumerate(zip(_OTHER, index,
                                                                          strict=True))}
        req = self.req
        self.counts["evaluated"] += 1
        sel = evaluate_parts(req, parts)
        if any(p.custom for p in parts.values()):
            parts = custom_parts.redesign(req, sel.sizing, parts)
            sel = evaluate_parts(req, parts)
        near = [(role, c, relative_miss(c)) for role, c in sel.failures()]
        if any(m > self.near_margin for _, _, m in near) and not any(
                req.pins.get(role) in (parts[role].id, parts[role].family)
                for role, _, _ in near):
            self.counts["pruned_static"] += 1
            return None
        assembled = assemble_circuit(req, sel.sizing, sel.settings, parts, self.catalog)
        return CandidateDesign(next(self._index), parts, sel, assembled, near,
                               req.supply_pressure)

    def key(self, c: CandidateDesign) -> tuple[Any, ...]:
        """The design's key after its static evaluation (:func:`static_key`; a design that
        cannot be simulated last)."""
        ids = tuple(sorted((r, c.parts[r].id) for r in ROLES))  # as objective.sort_key
        return (not c.simulable,) + static_key(self.objective, len(c.near), c.installed_power(),
                                               size_key(c.parts), ids)

    def __iter__(self) -> Iterator[CandidateDesign]:
        while self._heap:
            item = heapq.heappop(self._heap)
            if item.design is not None:
                yield item.design
                continue
            for j in range(len(_OTHER)):
                if item.index[j] + 1 < len(self._cylinders[item.cylinder][1][j]):
                    nxt = item.index[:j] + (item.index[j] + 1,) + item.index[j + 1:]
                    self._push_raw(item.cylinder, nxt)
            design = self._evaluate(item.cylinder, item.index)
            if design is not None:
                heapq.heappush(self._heap, _Item(self.key(design), next(self._seq),
                                                 item.cylinder, item.index, design))

    @property
    def remaining(self) -> int:
        """Combinations not yet evaluated."""
        return self.counts["combinations"] - self.counts["evaluated"]

    def is_selection(self, c: CandidateDesign) -> bool:
        """Whether ``c`` is the selection's own design (``hydsize size``'s choice)."""
        chosen = {r: rs.chosen for r, rs in self.selection.roles.items()}
        return all(chosen.get(r) is not None and (
            chosen[r].id == c.parts[r].id or (chosen[r].custom and c.parts[r].custom))  # type: ignore[union-attr]
                   for r in ROLES)


def candidate_designs(
    req: Requirements, catalog: Catalog, *, near_margin: float = NEAR_MISS_MARGIN,
    max_designs: int = MAX_DESIGNS, custom: bool = True, objective: str = "power",
) -> tuple[list[CandidateDesign], dict[str, int], dict[str, str]]:
    """The first ``max_designs`` candidate designs in the search's order
    (:class:`CandidateStream`), the stream's counts and the roles no part meets."""
    stream = CandidateStream(req, catalog, objective=objective, near_margin=near_margin,
                             custom=custom)
    designs = list(itertools.islice(iter(stream), max_designs))
    return designs, dict(stream.counts), stream.unmet
