"""``hydsize size --verify``: search, verify and rank designs by simulation (docs/verify.md).

:func:`verify_designs` builds the candidate designs (:mod:`hydsize.search.candidates`),
designs or takes each one's controller gain (:mod:`hydsize.search.controller`), simulates
every candidate on the requirements' step train (and any further scenarios) through the
batch engine, evaluates every verdict, ranks the verified designs by an objective
(:mod:`hydsize.search.objective`) and re-simulates the best ones over the tolerances
(:mod:`hydsize.search.robustness`).  A design is *verified* when every static criterion
and every simulated verdict passes (unknown ones do not fail, as everywhere in hydsize).
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from hydsize.batch import Run, RunResult, run_batch
from hydsize.catalog.loader import Catalog
from hydsize.design import verification_limits
from hydsize.errors import InputError
from hydsize.ranges import DURATION
from hydsize.requirements import ROLES, Requirements
from hydsize.search.candidates import (
    MAX_DESIGNS,
    NEAR_MISS_MARGIN,
    CandidateDesign,
    CandidateStream,
)
from hydsize.search.controller import (
    SETTLING_MARGIN,
    GainRule,
    GainSearch,
    SettlingBound,
    extension_overshoot,
    gain_rule,
    settling_time_bound,
)
from hydsize.search.objective import check_objective, objective_value, sort_key
from hydsize.search.robustness import Robustness, corners, estimate_extremes, summarise
from hydsize.simulation.metrics import SETTLING_BAND
from hydsize.simulation.parameters import CircuitParameters, circuit_to_sections
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.scenarios import STEP_TIMES, Scenario, step_train

#: Verified designs re-simulated over the tolerances (issue 10: the best 3).
ROBUST_TOP = 3

#: Simulated verdict → (metric, VerificationLimits attribute or None, "max"|"min" bound).
CHECK_METRICS: dict[str, tuple[str, str | None, str]] = {
    "settling_time": ("settling_time", "settling_time_max", "max"),
    "reservoir_pressure_rating": ("reservoir_pressure_max", "reservoir_pressure_max", "max"),
    "pump_inlet_pressure": ("pump_inlet_pressure_min", "pump_inlet_min_abs", "min"),
    "chamber_pressure_rating": ("chamber_pressure_max", "chamber_pressure_max", "max"),
    "system_pressure_rating": ("system_pressure_max", "system_pressure_max", "max"),
    "no_cavitation": ("pressure_min_abs", "cavitation_pressure_abs", "min"),
    "volume_balance": ("volume_balance_residual", "volume_balance_max", "max"),
    "cylinder_no_stop": ("stroke_margin", None, "min"),
    "reservoir_no_stop": ("reservoir_stop_hit", None, "max"),
}

#: Metrics reported per design and scenario, with their SI unit.
REPORTED_METRICS: dict[str, str] = {
    "settling_time": "s",
    "steady_state_error": "m",
    "reservoir_pressure_max": "Pa",
    "reservoir_pressure_mean": "Pa",
    "pump_inlet_pressure_min": "Pa",
    "system_pressure_max": "Pa",
    "system_pressure_mean": "Pa",
    "chamber_pressure_max": "Pa",
    "pressure_min_abs": "Pa",
}


@dataclass(frozen=True)
class Failure:
    """One failed verdict of a design: what, by how much, and what would fix it."""

    verdict: str  #: "role.criterion" (static) or "scenario:check" (simulated) or a status
    value: float | None
    limit: float | None
    unit: str
    miss: float  #: relative miss (0.05 = 5 %), inf when not measurable
    fix: str

    def to_json(self) -> dict[str, Any]:
        return {"verdict": self.verdict, "value": self.value, "limit": self.limit,
                "unit": self.unit, "miss": self.miss, "fix": self.fix}


@dataclass
class DesignOutcome:
    """One candidate design after simulation."""

    candidate: CandidateDesign
    limits: VerificationLimits | None
    settling_time_required: float
    max_step: float = 0.0  #: x_st of the requirements [m]
    proportional_gain: float | None = None
    integral_gain: float | None = None
    gain_how: str = ""
    rule: GainRule | None = None
    results: dict[str, RunResult] = field(default_factory=dict)  #: scenario name → result
    robustness: Robustness | None = None
    failures: list[Failure] = field(default_factory=list)
    fingerprint: str = ""  #: equal for candidates with identical simulations
    gain_cap: float | None = None  #: lowest gain the search found too high [V/m]
    gain_cap_reason: str = ""  #: which verdicts made it too high

    @property
    def verified(self) -> bool:
        return not self.failures and bool(self.results)

    @property
    def settling_time(self) -> float | None:
        r = self.results.get("step")
        if r is None or r.status != "ok":
            return None
        v = r.metrics.get("settling_time")
        return None if v is None else float(v)

    @property
    def settling_margin(self) -> float:
        st = self.settling_time
        if st is None:
            return -math.inf
        return (self.settling_time_required - st) / self.settling_time_required

    def metrics_json(self) -> dict[str, Any]:
        """{scenario: {metric: {"value", "unit"}}} in SI; the step train also gives
        ``extension_overshoot`` (peak past x_st, ≤ 0 when none)."""
        out: dict[str, Any] = {}
        for name, res in self.results.items():
            out[name] = {k: {"value": res.metrics.get(k), "unit": u}
                         for k, u in REPORTED_METRICS.items()} if res.status == "ok" else {}
        circuit = self.candidate.assembled.circuit
        step = self.results.get("step")
        if step is not None and step.status == "ok" and circuit is not None:
            out["step"]["extension_overshoot"] = {
                "value": extension_overshoot(step, circuit.cylinder.stroke, self.max_step),
                "unit": "m"}
        return out

    def nearness(self) -> tuple[int, float]:
        """(failures, largest miss): smaller is nearer to verified."""
        return (len(self.failures), max((f.miss for f in self.failures), default=0.0))


@dataclass
class SearchResult:
    """What ``size --verify`` found."""

    outcomes: list[DesignOutcome]  #: every candidate: verified ranked first, then nearest
    objective: str
    scenarios: list[str]
    counts: dict[str, int]
    simulations: int
    wall_time: float
    near_margin: float
    settling_margin: float
    #: role → the selection's diagnosis, for roles where no part passes its static criteria
    unmet_roles: dict[str, str] = field(default_factory=dict)

    @property
    def verified(self) -> list[DesignOutcome]:
        return [o for o in self.outcomes if o.verified]

    @property
    def best(self) -> DesignOutcome | None:
        return self.outcomes[0] if self.outcomes else None

    @property
    def candidates_simulated(self) -> int:
        return sum(1 for o in self.outcomes if o.results)

    def failure_counts(self) -> dict[str, int]:
        """Designs failed per verdict (a design counts once per verdict it fails)."""
        counts: dict[str, int] = {}
        for o in self.outcomes:
            for v in sorted({f.verdict for f in o.failures}):
                counts[v] = counts.get(v, 0) + 1
        return dict(sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))

    def design_json(self, rank: int, o: DesignOutcome) -> dict[str, Any]:
        rob = o.robustness
        return {
            "rank": rank,
            "parts": o.candidate.ids(),
            "controller": {"proportional_gain": o.proportional_gain,
                           "integral_gain": o.integral_gain, "how": o.gain_how},
            "metrics": o.metrics_json(),
            "robustness": ({"runs": rob.runs, "pass_rate": rob.pass_rate, "worst": rob.worst,
                            "robust": rob.robust, "failures": rob.failures}
                           if rob is not None else None),
            "objective": {"name": self.objective,
                          "value": objective_value(self.objective, o)},
            "verified": o.verified,
            "failures": [f.to_json() for f in o.failures],
        }

    def to_json(self, nearest: int = 3) -> dict[str, Any]:
        verified = self.verified
        return {
            "verified": bool(verified),
            "designs": [self.design_json(i + 1, o) for i, o in enumerate(verified)],
            "candidates_simulated": self.candidates_simulated,
            "counts": dict(self.counts),
            "failures": self.failure_counts(),
            "wall_time": self.wall_time,
            "simulations": self.simulations,
            "unmet_roles": dict(self.unmet_roles),
            "nearest": [] if verified else [
                self.design_json(i + 1, o) for i, o in enumerate(self.outcomes[:nearest])],
        }


def _fingerprint(params: CircuitParameters, limits: VerificationLimits) -> str:
    return repr(sorted((s, sorted(v.items())) for s, v in circuit_to_sections(params).items())) \
        + repr(limits)


def step_scenario(req: Requirements) -> Scenario:
    """The requirements' step train (docs/model.md §4, docs/simulation.md), checked usable.

    Raises
    ------
    InputError
        When t_s is not shorter than the train's holds: no step can show it settles.
    """
    hold = min(b - a for a, b in zip(STEP_TIMES, STEP_TIMES[1:], strict=False))
    if req.settling_time >= hold:
        raise InputError(
            "no step scenario can verify this settling time", key="motion.settling_time",
            value=f"{req.settling_time:g} s",
            expected=f"shorter than the step train's {hold:g} s holds (docs/verify.md §1)",
            hint="hydsize size without --verify sizes and selects; simulate with a CSV "
                 "scenario whose holds are longer")
    return step_train(req.max_step)


class _Runner:
    """Numbers the runs, sends them to the batch engine and counts them."""

    def __init__(self, executor: Any, jobs: int | None,
                 on_result: Callable[[RunResult], None] | None) -> None:
        self.executor, self.jobs, self.on_result = executor, jobs, on_result
        self.count = 0

    def __call__(self, specs: Sequence[dict[str, Any]]) -> list[RunResult]:
        runs = []
        for spec in specs:
            runs.append(Run(run_id=self.count, **spec))
            self.count += 1
        if not runs:
            return []
        return run_batch(runs, executor=self.executor, jobs=self.jobs,
                         on_result=self.on_result)


def _static_failures(c: CandidateDesign) -> list[Failure]:
    out = []
    for role, chk, miss in c.near:
        ev = c.selection.roles[role].evaluation
        fix = ev.fixes.get(chk.name, chk.description) if ev is not None else chk.description
        val = chk.value
        lim = chk.limit
        if isinstance(lim, tuple):
            lim = lim[0] if val is not None and val < lim[0] else lim[1]
        out.append(Failure(f"{role}.{chk.name}", val, lim, chk.unit, miss,
                           f"{c.parts[role].id}: {fix}"))
    return out


def _bar(p: float) -> str:
    return f"{p / 1e5:.4g} bar"


def _sim_failures(o: DesignOutcome, user_gain: bool) -> list[Failure]:
    out = []
    lim_obj = o.limits
    for scen, res in o.results.items():
        if res.status != "ok":
            out.append(Failure(f"{scen}:{res.status}", None, None, "", math.inf,
                               res.message or "the simulation failed"))
            continue
        for name, passed in sorted(res.checks.items()):
            if passed is not False:
                continue
            metric, attr, way = CHECK_METRICS.get(name, (name, None, "max"))
            v = res.metrics.get(metric)
            lim = getattr(lim_obj, attr) if (attr and lim_obj is not None) else None
            miss = math.inf
            if v is not None and lim is not None and lim > 0 and v > 0:
                miss = abs(max(v, lim) / min(v, lim) - 1.0)
            out.append(Failure(f"{scen}:{name}", None if v is None else float(v), lim,
                               _unit(metric), miss, _fix(name, v, lim, o, user_gain)))
    return out


def _unit(metric: str) -> str:
    return REPORTED_METRICS.get(metric, {"volume_balance_residual": "1", "stroke_margin": "m",
                                         "reservoir_stop_hit": "1"}.get(metric, ""))


def _fix(name: str, v: float | None, lim: float | None, o: DesignOutcome,
         user_gain: bool) -> str:
    c = o.candidate
    if name == "settling_time":
        got = "never settles" if v is None else f"settles in {v:.3g} s"
        if user_gain:
            return (f"the worst step {got} > t_s = {o.settling_time_required:g} s with the given "
                    f"K_P = {o.proportional_gain:.4g} V/m: leave [controller] proportional_gain "
                    "out so that hydsize designs it, or raise it")
        kmax = o.rule.proportional_gain_max if o.rule is not None else math.nan
        bound = (f"the lowest gain too high, {o.gain_cap:.4g} V/m ({o.gain_cap_reason})"
                 if o.gain_cap is not None and o.gain_cap < kmax
                 else f"the search's bound K_P,max {kmax:.4g} V/m")
        return (f"the worst step {got} > t_s = {o.settling_time_required:g} s even at the best "
                f"gain found ({o.proportional_gain:.4g} V/m; searched up to {bound}): a servo "
                "valve with a larger rated flow, or a higher supply pressure")
    if name == "no_cavitation" and v is not None and lim is not None:
        return _cavitation_fix(v, lim, o, user_gain)
    if name == "reservoir_pressure_rating" and v is not None and lim is not None:
        res = c.parts["reservoir"]
        a_s, a_t = res.get("high_pressure_area"), res.get("low_pressure_area")
        ratio = (a_s / a_t) if a_s and a_t else math.nan
        return (f"peak reservoir pressure {_bar(v)} above {res.id}'s rating {_bar(lim)}: a "
                f"reservoir rated ≥ {_bar(v)}, or an area ratio ≤ {ratio * lim / v:.4g} (now "
                f"{ratio:.4g}), or a lower relief setting (the reservoir follows p_S·A_S/A_T, "
                "(3.38))")
    if name == "pump_inlet_pressure" and v is not None and lim is not None:
        return (f"lowest pump inlet pressure {_bar(v)} abs below the pump's minimum {_bar(lim)} "
                "abs: a larger reservoir area ratio A_S/A_T or a higher supply pressure")
    if name in ("chamber_pressure_rating", "system_pressure_rating") and v is not None:
        return (f"peak {_bar(v)} above the rating {_bar(lim or math.nan)}: parts with a higher "
                "pressure rating, or a lower relief setting")
    return f"{name} fails ({_quantity(v, _unit(CHECK_METRICS.get(name, (name,))[0]), name)} " \
        f"against {_quantity(lim, _unit(CHECK_METRICS.get(name, (name,))[0]), name)})"


#: Checks and metrics whose pressure is absolute though the name does not end in ``_abs``.
_ABSOLUTE = ("no_cavitation", "pump_inlet_pressure", "pump_inlet_pressure_min")


def _quantity(v: float | None, unit: str, name: str) -> str:
    """A value in engineering units; pressures in bar, saying gauge or absolute."""
    if v is None:
        return "unknown"
    if unit == "Pa":
        return f"{v / 1e5:.4g} bar " + ("abs" if name.endswith("_abs") or name in _ABSOLUTE
                                        else "gauge")
    if unit == "m":
        return f"{v * 1e3:.4g} mm"
    if unit == "s":
        return f"{v:.3g} s"
    return f"{v:.4g}" + (f" {unit}" if unit and unit != "1" else "")


def _cavitation_fix(v: float, lim: float, o: DesignOutcome, user_gain: bool) -> str:
    """No node may fall below the cavitation pressure: say how low, why, what would fix it."""
    r = o.results.get("step")
    m = r.metrics if r is not None and r.status == "ok" else {}
    why = []
    p_s_min = m.get("system_pressure_min")
    if p_s_min is not None:
        why.append(f"the supply pressure fell to {_bar(float(p_s_min))} (gauge)")
    acc_min = m.get("accumulator_volume_min")
    if acc_min is not None and acc_min <= 1e-9:
        why.append("the accumulator emptied")
    cause = (" (" + " and ".join(why) + ")") if why else ""
    if user_gain:
        gain = (f"a lower [controller] proportional_gain than {o.proportional_gain:.4g} V/m "
                "(or leave it out so that hydsize designs one below the cavitation limit)")
    else:
        low = o.gain_cap if o.gain_cap is not None else o.proportional_gain
        gain = (f"every gain the search tried cavitated, down to {low:.4g} V/m, so the gain "
                "alone does not cause it")
    return (f"lowest absolute pressure {v / 1e5:.4g} bar abs, below the cavitation limit "
            f"{lim / 1e5:.4g} bar abs (a node drawn below vacuum: the model has no "
            f"cavitation, the real circuit would cavitate){cause}: {gain}; or a larger "
            "accumulator or pump, so that the supply holds while the valve is saturated on "
            "the load-aided stroke")


#: Designs taken from the stream per round of gain searches (hydsize choice: their
#: simulations run side by side; a constant, so that results never depend on the cores).
WAVE = 8
#: When nothing verifies, the nearest designs simulated for the diagnosis (hydsize choice).
NEAREST_SIMULATED = 6


def _bound_failure(bound: SettlingBound, t_s: float) -> Failure:
    return Failure("bound:settling_time", bound.time, t_s, "s",
                   abs(bound.time / t_s - 1.0),
                   f"not simulated: no gain can settle it within t_s = {t_s:g} s, the worst "
                   f"step needs at least {bound.time:.3g} s ({bound.how}; docs/verify.md §3): "
                   "a servo valve with a larger rated flow, a larger pump or accumulator, or "
                   "a higher supply pressure")


def verify_designs(
    req: Requirements,
    catalog: Catalog,
    *,
    objective: str = "power",
    extra_scenarios: Sequence[Scenario] = (),
    executor: Any = None,
    jobs: int | None = None,
    top: int = ROBUST_TOP,
    near_margin: float = NEAR_MISS_MARGIN,
    settling_margin: float = SETTLING_MARGIN,
    max_designs: int = MAX_DESIGNS,
    on_result: Callable[[RunResult], None] | None = None,
    on_stage: Callable[[str], None] | None = None,
    scenario_key: str = "scenario",
    custom: bool = True,
) -> SearchResult:
    """Search, verify and rank designs for ``req`` from ``catalog`` (docs/verify.md).

    The candidates come in the order of the objective (:class:`CandidateStream`); a design
    whose settling bound exceeds t_s is not simulated (:func:`settling_time_bound`); the
    rest are simulated :data:`WAVE` at a time, designs with identical circuits sharing
    their simulations.  For ``power`` and ``size`` the search stops once ``top`` designs of
    distinct circuits verify: every later candidate ranks below them (*dominated*).  At most
    ``max_designs`` designs are simulated.  When none verifies, the nearest designs (up to
    :data:`NEAREST_SIMULATED`, near misses and bounded ones included) are simulated for the
    diagnosis.

    Parameters
    ----------
    objective : str
        ``power`` | ``margin`` | ``size`` (:data:`hydsize.search.objective.OBJECTIVES`).
    extra_scenarios : sequence of Scenario
        Scenarios verified at the final gain besides the requirements' step train; each
        lasts at most ``simulate``'s longest duration (:data:`hydsize.ranges.DURATION`).
    executor, jobs
        Passed to :func:`hydsize.batch.run_batch` (local pool, in-process or Dask).
    top : int
        Verified designs re-simulated over ``req.tolerances`` (0: none).
    near_margin, settling_margin : float
        Near-miss margin of the static criteria [-]; settling-time margin of the gain
        search: the designed gain settles within (1 − margin)·t_s [-].
    scenario_key : str
        Where the extra scenarios came from, for messages (the CLI passes ``--scenario``).
    custom : bool
        A role no catalogue part fills gets a part designed to specification (False:
        ``--no-custom``).

    Raises
    ------
    InputError
        An unknown objective; a settling time no step of the train can verify; a scenario
        given twice or lasting longer than ``simulate`` allows.
    """
    t0 = time.perf_counter()
    objective = check_objective(objective).value
    step = step_scenario(req)
    names = [s.name for s in extra_scenarios]
    if len(set(names)) != len(names) or "step" in names:
        raise InputError("each scenario once", key=scenario_key, value=", ".join(names),
                         expected="distinct scenarios besides the step train")
    for sc in extra_scenarios:
        DURATION.check(sc.duration, key=scenario_key, shown=f"{sc.name}: {sc.duration:g} s")
    stage = on_stage or (lambda _s: None)
    stage("candidates")
    stream = CandidateStream(req, catalog, objective=objective, near_margin=near_margin,
                             custom=custom)
    unmet = stream.unmet
    if "reservoir" in unmet:
        ratings = [r.get("max_reservoir_pressure") for r in catalog.parts("reservoir")]
        known = [r for r in ratings if r is not None]
        if known and len(known) == len(ratings) and max(known) < req.reservoir_pressure:
            unmet["reservoir"] += (
                f"; the requirements' target reservoir pressure p_T = "
                f"{req.reservoir_pressure / 1e5:.4g} bar is itself above the highest rating "
                f"of the catalogues' reservoirs ({max(known) / 1e5:.4g} bar)")
    runner = _Runner(executor, jobs, on_result)
    user_gain = req.proportional_gain is not None
    search = _Search(req, runner, step, extra_scenarios, settling_margin, user_gain)
    outcomes: list[DesignOutcome] = []
    held: list[CandidateDesign] = []  #: near misses and bounded designs, for a diagnosis
    counts = {"near": 0, "bounded": 0, "not_simulable": 0}
    seen: set[tuple[str, ...]] = set()
    checked_models = False
    it = iter(stream)
    first = list(itertools.islice(it, WAVE))
    # the selection's own design (hydsize size's choice) is always among the first simulated
    own = next((c for c in first if stream.is_selection(c)), None)
    if own is not None:
        first.remove(own)
        first.insert(0, own)
    pending = iter(itertools.chain(first, it))
    stopped = ""
    while True:
        wave: list[DesignOutcome] = []
        while len(wave) < WAVE and search.designs < max_designs:
            c = next(pending, None)
            if c is None:
                break
            ids = tuple(c.parts[r].id for r in ROLES)
            if ids in seen:
                continue
            seen.add(ids)
            if c.near:
                counts["near"] += 1
                held.append(c)
                continue
            o = _outcome(req, c)
            if c.assembled.circuit is None:
                counts["not_simulable"] += 1
                outcomes.append(o)
                continue
            bound = settling_time_bound(c.assembled.circuit, req.max_step)
            if bound.exceeds(req.settling_time):
                counts["bounded"] += 1
                o.failures.append(_bound_failure(bound, req.settling_time))
                outcomes.append(o)
                held.append(c)
                continue
            wave.append(o)
        if not wave:
            break
        if not checked_models:  # a model alternative the simulator rejects is bad input
            corners(wave[0].candidate.assembled.require_circuit(), req.tolerances)
            checked_models = True
        stage(f"{search.designs + len(wave)} candidate designs; gain search")
        search.run(wave)
        outcomes += wave
        verified = {o.fingerprint for o in outcomes if o.results and _verifies(o, user_gain)}
        if objective != "margin" and len(verified) >= max(1, top):
            stopped = "dominated"
            break
        if search.designs >= max_designs:
            stopped = "cap"
            break
    if not any(o.results and _verifies(o, user_gain) for o in outcomes):
        # nothing verifies: simulate the nearest designs, near misses and bounded ones
        # included, for the diagnosis
        diag: list[DesignOutcome] = []
        bounded = {id(o.candidate): o for o in outcomes if not o.results}
        for c in held + list(itertools.islice(pending, NEAREST_SIMULATED)):
            if len(diag) >= NEAREST_SIMULATED:
                break
            if c.assembled.circuit is None:
                continue
            if id(c) in bounded:
                o = bounded.pop(id(c))
            else:
                o = _outcome(req, c)
                outcomes.append(o)
            o.failures = []
            diag.append(o)
        if diag:
            if not checked_models:
                corners(diag[0].candidate.assembled.require_circuit(), req.tolerances)
            stage(f"no design verified; {len(diag)} nearest designs simulated")
            search.run(diag)

    for o in outcomes:
        o.failures = _static_failures(o.candidate) + o.failures
        if o.results:
            o.failures += _sim_failures(o, user_gain)

    key_fn = sort_key(objective)
    verified_list = sorted((o for o in outcomes if o.verified), key=key_fn)
    rest = sorted((o for o in outcomes if not o.verified),
                  key=lambda o: (not o.results, o.nearness(), key_fn(o)))
    ranked = verified_list + rest

    # robustness of the best verified designs: the first `top` distinct circuits in rank
    # order; designs that simulate identically share their runs
    simulated = sum(1 for o in outcomes if o.results)
    stage(f"{simulated} candidate designs simulated, {len(verified_list)} verified; robustness")
    chosen: list[DesignOutcome] = []
    for o in verified_list:
        if len(chosen) >= max(0, top):
            break
        if all(o.fingerprint != c.fingerprint for c in chosen):
            chosen.append(o)
    specs, owners = [], []
    for o in chosen:
        circuit = o.candidate.assembled.circuit
        assert circuit is not None and o.proportional_gain is not None
        base = circuit.replace(controller={"proportional_gain": o.proportional_gain})
        extremes = estimate_extremes(base, o.candidate.assembled.estimated_ranges())
        for corner in corners(base, req.tolerances) + extremes:
            specs.append(dict(params=corner.params, scenario=step, limits=o.limits,
                              load_force=corner.load_force, values=corner.values))
            owners.append(o.fingerprint)
    results = runner(specs)
    by_owner: dict[str, list[RunResult]] = {}
    for fp, res in zip(owners, results, strict=True):
        by_owner.setdefault(fp, []).append(res)
    summaries = {fp: summarise(rs, [r.values for r in rs]) for fp, rs in by_owner.items()}
    for o in verified_list:
        o.robustness = summaries.get(o.fingerprint)

    sim_designs = sum(1 for o in outcomes if o.results)
    counts = dict(stream.counts) | counts | {
        "simulated": sim_designs,
        "circuits": search.circuits,
        "shared": sim_designs - search.circuits,
        "dominated": stream.remaining if stopped == "dominated" else 0,
        "not_reached": stream.remaining if stopped != "dominated" else 0,
        "capped": int(stopped == "cap"),
    }
    return SearchResult(ranked, objective, ["step"] + names, counts, runner.count,
                        time.perf_counter() - t0, near_margin, settling_margin, unmet)


def _outcome(req: Requirements, c: CandidateDesign) -> DesignOutcome:
    limits = verification_limits(req, c.parts) if c.simulable else None
    o = DesignOutcome(c, limits, req.settling_time, req.max_step)
    if c.assembled.circuit is None:
        o.failures.append(Failure(
            "not_simulable", None, None, "", math.inf,
            "the simulation needs parameters no part gives: "
            + "; ".join(f"{k} ({why})" for k, why in c.assembled.missing.items())))
    else:
        assert limits is not None
        o.fingerprint = _fingerprint(c.assembled.circuit, limits)
    return o


def _verifies(o: DesignOutcome, user_gain: bool) -> bool:
    """Whether a simulated design passes every static criterion and every verdict."""
    return not o.candidate.near and not _sim_failures(o, user_gain)


class _Search:
    """The gain searches of the designs simulated so far, one per distinct circuit: a
    design whose circuit was searched before (or in the same round) shares its runs."""

    def __init__(self, req: Requirements, runner: _Runner, step: Scenario,
                 extra: Sequence[Scenario], settling_margin: float, user_gain: bool) -> None:
        self.req, self.runner, self.step, self.extra = req, runner, step, extra
        self.settling_margin, self.user_gain = settling_margin, user_gain
        self.done: dict[str, tuple[GainSearch, GainRule | None, dict[str, RunResult]]] = {}
        self.designs = 0  #: designs simulated (their own runs or shared ones)

    @property
    def circuits(self) -> int:
        return len(self.done)

    def run(self, wave: Sequence[DesignOutcome]) -> None:
        req = self.req
        self.designs += len(wave)
        new: dict[str, tuple[GainSearch, GainRule | None, DesignOutcome]] = {}
        for o in wave:
            key = o.fingerprint
            if key in self.done or key in new:
                continue
            circuit = o.candidate.assembled.require_circuit()
            if self.user_gain:
                k0 = circuit.controller.proportional_gain
                s = GainSearch(k0, req.settling_time, k0)
                s.gain_max = k0
                rule = None
            else:
                rule = gain_rule(circuit, req.max_step, req.settling_time, self.settling_margin)
                stroke = circuit.cylinder.stroke
                s = GainSearch(
                    rule.proportional_gain, rule.settling_target, rule.proportional_gain_max,
                    overshoot_max=SETTLING_BAND * req.max_step,
                    overshoot_of=lambda r, L=stroke: extension_overshoot(r, L, req.max_step))
            new[key] = (s, rule, o)
        while True:
            pending = [(k, g) for k, (s, _r, _o) in new.items() if (g := s.next_gain()) is not None]
            if not pending:
                break
            specs = []
            for k, g in pending:
                o = new[k][2]
                circuit = o.candidate.assembled.require_circuit()
                specs.append(dict(params=circuit.replace(controller={"proportional_gain": g}),
                                  scenario=self.step, limits=o.limits))
            for (k, g), res in zip(pending, self.runner(specs), strict=True):
                s = new[k][0]
                s.update(g, res)
                if self.user_gain:
                    s.done = True
        specs, where = [], []
        for k, (s, _r, o) in new.items():
            circuit = o.candidate.assembled.require_circuit()
            for sc in self.extra:
                specs.append(dict(params=circuit.replace(controller={"proportional_gain": s.gain}),
                                  scenario=sc, limits=o.limits))
                where.append((k, sc.name))
        extra: dict[str, dict[str, RunResult]] = {}
        for (k, name), res in zip(where, self.runner(specs), strict=True):
            extra.setdefault(k, {})[name] = res
        for k, (s, rule, _o) in new.items():
            self.done[k] = (s, rule, {"step": s.result} | extra.get(k, {}))
        for o in wave:
            s, rule, results = self.done[o.fingerprint]
            circuit = o.candidate.assembled.require_circuit()
            o.rule = rule
            o.proportional_gain = s.gain
            o.gain_cap = s.cap
            o.gain_cap_reason = ", ".join(s.cap_reasons.get(s.cap, [])) if s.cap else ""
            o.integral_gain = circuit.controller.integral_gain
            o.gain_how = ("requirements [controller] proportional_gain (given; only verified)"
                          if self.user_gain else s.how())
            o.results = dict(results)


def parts_summary(o: DesignOutcome) -> str:
    """``valve / pump / …`` ids for one line of text."""
    ids = o.candidate.ids()
    return ", ".join(f"{r} {ids[r]}" for r in ROLES if r in ids)
