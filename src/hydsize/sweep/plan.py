"""Plan and summarise a sweep (docs/sweep.md).

:func:`plan_sweep` turns a validated spec and a design into the table of runs (nothing
runs, nothing is written: every bad input is found here); :func:`summary_of` summarises the
finished runs.  Running a plan on the batch engine into its results folder (``runs.csv``
streamed, resumed after Ctrl-C, ``summary.json``, Parquet, plots) is the job of
:mod:`hydsize.workflows.sweep`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hydsize.batch import BAD_INPUT, Run, RunResult
from hydsize.batch.runs import failed_result
from hydsize.errors import HydsizeError, InputError
from hydsize.ranges import DURATION
from hydsize.simulation.parameters import CircuitParameters, circuit_to_sections
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.run import DEFAULT_RTOL
from hydsize.simulation.scenarios import Scenario
from hydsize.sweep.analysis import summarize
from hydsize.sweep.sampling import sample_table
from hydsize.sweep.spec import FACTOR, SweepSpec, Varied, check_plan

#: Largest number of runs a sweep may plan (hydsize choice: a typo such as steps = 1000 on
#: four axes must not plan 10¹² runs).
MAX_RUNS = 1_000_000


@dataclass(frozen=True)
class SweepPlan:
    """Every run of a sweep, decided before anything runs (SI)."""

    spec: SweepSpec               # factors resolved to ranges around the design's values
    design: str
    base: CircuitParameters
    scenario: Scenario
    limits: VerificationLimits
    table: np.ndarray             # (runs, k) varied values, SI
    n_base: int | None            # sobol: N base points

    @property
    def keys(self) -> list[str]:
        return [v.key for v in self.spec.vary]

    @property
    def units(self) -> list[str]:
        return [v.unit for v in self.spec.vary]

    def __len__(self) -> int:
        return int(self.table.shape[0])

    def values(self, run_id: int) -> dict[str, float]:
        return {k: float(x) for k, x in zip(self.keys, self.table[run_id], strict=True)}

    def fingerprint(self) -> str:
        """What must not change between an interrupted sweep and its --resume."""
        h = hashlib.sha256()
        h.update(json.dumps([self.spec.describe() | {"file": None},
                             circuit_to_sections(self.base),
                             dataclasses.asdict(self.limits)], sort_keys=True,
                            default=repr).encode())
        for arr in (self.scenario.time, self.scenario.position, self.table):
            h.update(np.ascontiguousarray(arr, dtype=float).tobytes())
        if self.scenario.load_force is not None:
            h.update(np.ascontiguousarray(self.scenario.load_force, dtype=float).tobytes())
        return h.hexdigest()

    def run(self, run_id: int) -> Run | RunResult:
        """The run with this id, or its bad-input row when a value is out of its range."""
        values = self.values(run_id)
        changes = {v.parameter: float(x)
                   for v, x in zip(self.spec.vary, self.table[run_id], strict=True)}
        stub = Run(run_id, self.base, self.scenario, values=values)
        try:
            params = self.base.with_values(changes)
        except (HydsizeError, ValueError) as exc:
            return failed_result(stub, BAD_INPUT, str(exc))
        s = self.spec
        return Run(run_id, params, self.scenario, limits=self.limits, duration=s.duration,
                   initial=s.initial, rtol=s.rtol if s.rtol is not None else DEFAULT_RTOL,
                   values=values)


def spec_scenario(spec: SweepSpec, max_step: float) -> Scenario:
    """The scenario ``[sweep] scenario`` names (a profile, a bundled failure scenario, a TOML
    or CSV file next to the spec); an unknown name is reported against the spec file and
    ``sweep.scenario``, not a command-line option."""
    from hydsize.simulation.scenarios import scenario_named

    return scenario_named(spec.scenario, max_step, key="sweep.scenario",
                          file=None if spec.file == "<command line>" else spec.file)


def plan_sweep(spec: SweepSpec, base: CircuitParameters, scenario: Scenario,
               limits: VerificationLimits, design: str) -> SweepPlan:
    """Validate the spec against the method and sample its table (nothing runs).

    Raises
    ------
    InputError
        What the method lacks (:func:`check_plan`), a factor of a zero design value, a
        scenario longer than ``simulate`` allows without a ``duration``, too many runs.
    """
    check_plan(spec)
    if spec.duration is None:
        DURATION.check(scenario.duration, file=spec.file, key="sweep.scenario",
                       shown=f"{scenario.name}: {scenario.duration:g} s (set sweep.duration)")
    resolved: list[Varied] = []
    for v in spec.vary:
        if v.kind == FACTOR:
            v = v.resolve(base.value(v.parameter))
        resolved.append(v)
    spec = dataclasses.replace(spec, vary=tuple(resolved))
    n = _count(spec)
    if n > MAX_RUNS:
        raise InputError(f"the sweep would have {n} runs", file=spec.file,
                         key="sweep.samples" if spec.method != "grid" else "vary",
                         expected=f"at most {MAX_RUNS}")
    table = sample_table(spec.method, spec.vary, spec.samples, spec.seed)
    return SweepPlan(spec, design, base, scenario, limits, table,
                     spec.samples if spec.method == "sobol" else None)


def _count(spec: SweepSpec) -> int:
    if spec.method == "grid":
        return math.prod(len(v.values) if v.steps is None else v.steps for v in spec.vary)
    assert spec.samples is not None
    return spec.samples * (len(spec.vary) + 2 if spec.method == "sobol" else 1)


@dataclass
class SweepOutcome:
    """A finished sweep."""

    results: list[RunResult]
    summary: dict[str, Any]
    out_dir: Path
    files: list[Path]
    resumed: int                 # runs taken from the folder instead of being run


def summary_of(plan: SweepPlan, results: Sequence[RunResult],
               metric_units: dict[str, str]) -> dict[str, Any]:
    """Runs, pass rate, each metric's spread against its limit, and the sensitivity."""
    return summarize(results, keys=plan.keys, units=metric_units, limits=plan.limits,
                     method=plan.spec.method, n_base=plan.n_base, seed=plan.spec.seed)
