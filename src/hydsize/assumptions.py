"""The assumption ledger: which verdict rests on which assumed number (issue 19).

Every simulation parameter whose value is an assumption or an estimate carries a plausible
range with its reason (``param(..., plausible=...)``; a design stores them in its
``[assumptions.<section>]`` tables).  :func:`run_ledger` runs, on the batch engine
(:func:`hydsize.batch.run_batch`, so on every core or a Dask cluster alike):

1. the nominal design;
2. every assumption at each end of its range, one at a time (the others nominal);
3. for each verdict, the *adverse combination*: every assumption at the end that moved the
   verdict's metric towards flipping it (:data:`hydsize.simulation.metrics.CHECK_METRICS`:
   towards failing a passing verdict, towards passing a failing one);

and, where an end flips a verdict, bisects between the nominal value and that end for the
flip point (:data:`BISECTION_STEPS` halvings: 1/64 of the distance).  A verdict is *robust*
when no end and no combination flips it; a run that does not solve counts as a flip of every
verdict it leaves undecided.  Unknown nominal verdicts (no limit) are not ledgered.

Layer: beside :mod:`hydsize.envelope`, on :mod:`hydsize.batch` and :mod:`hydsize.simulation`;
no files, no pint.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from hydsize.batch import OK, Run, RunResult, run_batch
from hydsize.components._param import PlausibleRange
from hydsize.simulation.metrics import CHECK_METRICS
from hydsize.simulation.parameters import (
    Assumption,
    CircuitParameters,
    ParameterKey,
    assumed_parameters,
)
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.run import DEFAULT_RTOL
from hydsize.simulation.scenarios import Scenario

#: Halvings of the bracket between the nominal value and the end that flips a verdict.
BISECTION_STEPS = 6
#: Name of the ledger's combination flips (no single assumption flips the verdict).
COMBINATION = "combination"


@dataclass(frozen=True)
class Flip:
    """A verdict that an assumption (or the adverse combination) flips.

    ``flips_at`` [SI] is where the verdict changes (bisected; None for a combination or a run
    that failed), ``to`` the verdict beyond it (None: the run did not solve).
    """

    verdict: str
    parameter: str
    range: tuple[float, float] | None
    flips_at: float | None
    unit: str
    nominal: bool
    to: bool | None
    note: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"verdict": self.verdict, "parameter": self.parameter,
                "range": None if self.range is None else list(self.range),
                "flips_at": self.flips_at, "unit": self.unit, "nominal": self.nominal,
                "to": self.to, "note": self.note}


@dataclass(frozen=True)
class LedgerResult:
    """Everything the ledger ran and found (SI)."""

    assumptions: tuple[Assumption, ...]
    nominal: RunResult | None  #: None when there is no assumption (nothing was run)
    corners: tuple[tuple[str, str, RunResult], ...] = ()  #: (parameter, "low"/"high", result)
    combinations: tuple[tuple[str, dict[str, float], RunResult], ...] = ()
    flips: tuple[Flip, ...] = ()
    runs: int = 0

    @property
    def failed_runs(self) -> list[RunResult]:
        """Runs that did not solve (they count as flips of what they leave undecided)."""
        every = ([self.nominal] if self.nominal is not None else []) + \
            [r for *_, r in self.corners] + [r for *_, r in self.combinations]
        return [r for r in every if r.status != OK]

    @property
    def robust(self) -> bool:
        """No assumption and no adverse combination flips a verdict."""
        return not self.flips

    def verdicts(self) -> dict[str, dict[str, Any]]:
        """Per nominally known verdict: its nominal value, whether it holds across every
        range, and the flips (as JSON)."""
        if self.nominal is None or not self.nominal.ok:
            return {}
        out: dict[str, dict[str, Any]] = {}
        for name, v in self.nominal.checks.items():
            if v is None:
                continue
            flips = [f.to_json() for f in self.flips if f.verdict == name]
            out[name] = {"nominal": v, "robust": not flips, "flips": flips}
        return out

    def to_json(self) -> dict[str, Any]:
        """``{"robust", "flips": [{"verdict", "parameter", "range", "flips_at", ...}],
        "assumptions", "verdicts", "runs", "failed_runs"}`` (SI)."""
        return {
            "robust": self.robust,
            "flips": [f.to_json() for f in self.flips],
            "assumptions": [a.to_json() for a in self.assumptions],
            "verdicts": self.verdicts(),
            "runs": self.runs,
            "failed_runs": [{"values": dict(r.values), "status": r.status,
                             "message": r.message} for r in self.failed_runs],
        }


def _run(run_id: int, circuit: CircuitParameters, values: Mapping[ParameterKey, float],
         scenario: Scenario, options: Mapping[str, Any], tag: str) -> Run:
    return Run(run_id, circuit.with_values(values), scenario,
               values={key.file_key: v for key, v in values.items()}, tag=tag, **options)


def _badness(r: RunResult, verdict: str) -> float:
    """How far ``r`` is towards failing ``verdict``: the verdict's metric in its worsening
    sense (+∞ when undefined: a step that never settled, a run that failed)."""
    if not r.ok:
        return math.inf
    metric, sense = CHECK_METRICS.get(verdict, ("", 1))
    v = r.metrics.get(metric)
    if v is None or not math.isfinite(v):
        return math.inf
    if metric == "steady_state_error":
        v = abs(v)
    return sense * v


def run_ledger(circuit: CircuitParameters,
               ranges: Mapping[ParameterKey, PlausibleRange], scenario: Scenario, *,
               limits: VerificationLimits | None = None, duration: float | None = None,
               initial: str = "equilibrium", load_force: float | None = None,
               rtol: float = DEFAULT_RTOL, executor: Any = None, jobs: int | None = None,
               bisection_steps: int = BISECTION_STEPS,
               file: str | None = None) -> LedgerResult:
    """Run the ledger of ``circuit``'s assumptions on ``scenario`` (module docstring).

    Parameters
    ----------
    circuit : CircuitParameters
        The nominal design (SI).
    ranges : mapping
        :class:`~hydsize.simulation.parameters.ParameterKey` →
        :class:`~hydsize.components._param.PlausibleRange` of every assumed parameter (a
        design file's ``[assumptions]``, ``LoadedDesign.assumptions``;
        :func:`~hydsize.simulation.parameters.default_ranges` for a circuit alone).
    scenario, limits, duration, initial, load_force, rtol
        As :func:`hydsize.simulation.simulate` (every run alike).
    executor, jobs
        As :func:`hydsize.batch.run_batch`; default a local pool of every core.
    bisection_steps : int
        Halvings of each flip's bracket (≥ 0).

    Raises
    ------
    InputError
        For a bad range (:func:`hydsize.simulation.parameters.assumed_parameters`).
    """
    assumptions = assumed_parameters(circuit, ranges, file=file)
    if not assumptions:
        return LedgerResult((), None)
    options: dict[str, Any] = dict(limits=limits, duration=duration, initial=initial,
                                   load_force=load_force, rtol=rtol)
    if executor is None and jobs is None:
        import os

        jobs = max(1, min(1 + 2 * len(assumptions), os.cpu_count() or 1))
    pool = _Pool(executor, jobs)
    try:
        return _ledger(circuit, assumptions, scenario, options, pool, bisection_steps)
    finally:
        pool.close()


class _Pool:
    """One executor for the ledger's successive batches (made here unless given)."""

    def __init__(self, executor: Any, jobs: int | None) -> None:
        from hydsize.batch import make_executor

        self.owned = executor is None
        self.executor = make_executor(jobs) if self.owned else executor
        self.count = 0

    def run(self, runs: Sequence[Run]) -> list[RunResult]:
        self.count += len(runs)
        return run_batch(list(runs), executor=self.executor) if runs else []

    def close(self) -> None:
        if self.owned:
            self.executor.shutdown(wait=True)


def _ledger(circuit: CircuitParameters, assumptions: tuple[Assumption, ...],
            scenario: Scenario, options: Mapping[str, Any], pool: _Pool,
            steps: int) -> LedgerResult:
    ids = iter(range(1_000_000))
    runs = [_run(next(ids), circuit, {}, scenario, options, "nominal")]
    sides: list[tuple[int, str, float]] = []
    for i, a in enumerate(assumptions):
        for side, v in (("low", a.low), ("high", a.high)):
            if v != a.nominal:
                sides.append((i, side, v))
                runs.append(_run(next(ids), circuit, {a.parameter: v}, scenario,
                                 options, f"{a.key} {side}"))
    results = pool.run(runs)
    nominal, corner_res = results[0], results[1:]
    corners = tuple((assumptions[i].key, side, r)
                    for (i, side, _v), r in zip(sides, corner_res, strict=True))
    if not nominal.ok:
        return LedgerResult(assumptions, nominal, corners, (), (), pool.count)
    known = {n: v for n, v in nominal.checks.items() if v is not None}
    flips: list[Flip] = []

    # --- one at a time: which end flips which verdict, and where (bisection) ---
    pending: list[dict[str, Any]] = []
    for (i, side, v), r in zip(sides, corner_res, strict=True):
        a = assumptions[i]
        for name, nom in known.items():
            if not r.ok:
                flips.append(Flip(name, a.key, (a.low, a.high), None, a.unit, nom, None,
                                  f"the run at the {side} end ({v:g} {a.unit}) did not solve: "
                                  f"{r.status}: {r.message}"))
                continue
            got = r.checks.get(name)
            if got is not None and got != nom:
                pending.append({"verdict": name, "a": a, "good": a.nominal, "bad": v,
                                "nominal": nom, "to": got, "side": side})
    for _ in range(steps):
        if not pending:
            break
        batch = [_run(next(ids), circuit, {p["a"].parameter: 0.5 * (p["good"] + p["bad"])},
                      scenario, options, "bisection") for p in pending]
        for p, r in zip(pending, pool.run(batch), strict=True):
            mid = 0.5 * (p["good"] + p["bad"])
            if r.ok and r.checks.get(p["verdict"]) == p["nominal"]:
                p["good"] = mid
            else:
                p["bad"] = mid
    for p in pending:
        a = p["a"]
        flips.append(Flip(p["verdict"], a.key, (a.low, a.high), 0.5 * (p["good"] + p["bad"]),
                          a.unit, p["nominal"], p["to"],
                          f"{'passes' if p['to'] else 'fails'} towards the {p['side']} end"))

    # --- the adverse combination of each verdict ---
    by_side = {(i, side): r for (i, side, _v), r in zip(sides, corner_res, strict=True)}
    combos: dict[tuple[tuple[ParameterKey, float], ...], list[str]] = {}
    for name, nom in known.items():
        sign = 1.0 if nom else -1.0  # passing: towards failure; failing: towards passing
        values: dict[ParameterKey, float] = {}
        for i, a in enumerate(assumptions):
            base = sign * _badness(nominal, name)
            best_v, best = a.nominal, base
            for side, v in (("low", a.low), ("high", a.high)):
                corner = by_side.get((i, side))
                if corner is None:
                    continue
                score = sign * _badness(corner, name)
                if score > best:
                    best_v, best = v, score
            if best_v != a.nominal:
                values[a.parameter] = best_v
        if len(values) >= 2:  # a single change is a corner already run
            combos.setdefault(tuple(sorted(values.items())), []).append(name)
    combo_runs = [_run(next(ids), circuit, dict(k), scenario, options,
                       "combination: " + ", ".join(names))
                  for k, names in combos.items()]
    combinations = []
    flipped_alone = {f.verdict for f in flips}
    for (k, names), r in zip(combos.items(), pool.run(combo_runs), strict=True):
        values_si = {key.file_key: v for key, v in k}
        combinations.append((", ".join(names), values_si, r))
        for name in names:
            if name in flipped_alone:
                continue
            got = r.checks.get(name) if r.ok else None
            if not r.ok or (got is not None and got != known[name]):
                what = ", ".join(f"{key} = {v:g}" for key, v in values_si.items())
                flips.append(Flip(name, COMBINATION, None, None, "", known[name],
                                  got if r.ok else None,
                                  ("the adverse combination " + what
                                   + ("" if r.ok else f" did not solve: {r.message}"))))
    return LedgerResult(assumptions, nominal, corners, tuple(combinations), tuple(flips),
                        pool.count)


__all__ = ["BISECTION_STEPS", "COMBINATION", "Assumption", "Flip", "LedgerResult",
           "assumed_parameters", "run_ledger"]
