"""Robustness runs of ``hydsize size --verify`` (docs/verify.md §5).

A verified design is re-simulated at every corner of the box spanned by the
``[tolerances]`` ranges (:class:`hydsize.requirements.Tolerances`): bulk modulus, the
servo valve's internal leakage, the load force and the viscous friction — 2⁴ = 16 runs on
the step scenario, crossed with the model alternatives of ``[tolerances.models]`` (default:
the viscous and the thesis's polynomial cylinder friction, 32 runs).  The effects of the
four on settling and pressures are monotone in the linearised loop (docs/verify.md §5), so
the corners bound the box (an assumption); the report gives
the pass rate and the worst value of each metric over the runs.  *Robust* means every run
passes every verdict.

Estimated parameters (catalogue values no data sheet gives, estimated by a stated rule with
a plausible range; :mod:`hydsize.catalog.estimate`) are covered by
:func:`estimate_extremes`: each estimated parameter at the low and at the high end of its
range, one at a time, every other value at the design's (2 runs per estimated parameter).
One at a time is the cheapest cover that still says which estimate a failure comes from;
the corners of a joint box would cost 2^n runs.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from hydsize.components._param import PlausibleRange
from hydsize.errors import InputError, ParameterError
from hydsize.requirements import Tolerances
from hydsize.simulation.parameters import CircuitParameters, ParameterKey

#: Metrics whose worst case is reported, and which way is worse.
WORST: dict[str, str] = {
    "settling_time": "max",
    "reservoir_pressure_max": "max",
    "pump_inlet_pressure_min": "min",
    "system_pressure_max": "max",
    "chamber_pressure_max": "max",
}

#: The parameters a tolerance corner changes.
_BULK_MODULUS = ParameterKey("fluid", "bulk_modulus")
_VALVE_LEAKAGE = ParameterKey("servo_valve", "internal_leakage_coefficient")
_VISCOUS_FRICTION = ParameterKey("cylinder", "viscous_friction")
_RETRACTION_FORCE = ParameterKey("load", "retraction_force")


@dataclass(frozen=True)
class Corner:
    """One robustness run: the changed values (SI) and the parameters to simulate."""

    values: dict[str, float]
    params: CircuitParameters
    load_force: float


def corners(params: CircuitParameters, tol: Tolerances) -> list[Corner]:
    """Every corner of the tolerance box around ``params``, crossed with every model
    alternative of ``tol.models`` (deterministic order).

    Raises
    ------
    InputError
        A model alternative the simulator does not accept (e.g. an unknown option index).
    """
    sv = params.servo_valve
    names = [m for m, _ in tol.models]
    models = [ParameterKey.parse(m) for m in names]
    alternatives = list(itertools.product(*(vals for _, vals in tol.models)))
    out = []
    for beta, leak, load, fric, alt in itertools.product(
            tol.bulk_modulus, tol.valve_leakage_factor, tol.load_factor,
            tol.viscous_friction_factor, alternatives):
        changes: dict[ParameterKey, float] = {
            _BULK_MODULUS: beta,
            _VALVE_LEAKAGE: sv.internal_leakage_coefficient * leak,
            _VISCOUS_FRICTION: params.cylinder.viscous_friction * fric,
        }
        if params.load.retraction_force > 0.0:  # a load opposing retraction scales alike
            changes[_RETRACTION_FORCE] = params.load.retraction_force * load
        changes.update(zip(models, alt, strict=True))
        try:
            p = params.with_values(changes)
        except ParameterError as exc:
            raise InputError(f"a model alternative the simulator does not accept ({exc})",
                             key="tolerances.models",
                             value=dict(zip(names, alt, strict=True))) from None
        force = params.load.external_force * load
        values = {"bulk_modulus": beta, "valve_leakage_factor": leak, "load_factor": load,
                  "viscous_friction_factor": fric} | dict(zip(names, alt, strict=True))
        out.append(Corner(values, p, force))
    return out


def estimate_extremes(params: CircuitParameters,
                      ranges: Mapping[ParameterKey, PlausibleRange]) -> list[Corner]:
    """Each estimated parameter at each end of its plausible range, one at a time.

    Parameters
    ----------
    params : CircuitParameters
        The design's parameters (the estimates at their nominal values).
    ranges : mapping
        :class:`ParameterKey` → :class:`PlausibleRange` of the estimated parameters
        (:meth:`hydsize.design.Assembled.estimated_ranges`).

    Returns
    -------
    list of Corner
        Two per parameter (low, then high), in the keys' sorted order (section, then
        field); a range of zero width gives one run.  ``Corner.values`` is
        ``{"section.field": value}``.
    """
    out = []
    for key in sorted(ranges):
        rng = ranges[key]
        for v in sorted({rng.low, rng.high}):
            out.append(Corner({str(key): v}, params.with_values({key: v}),
                              params.load.external_force))
    return out


@dataclass
class Robustness:
    """Outcome of the robustness runs of one design."""

    runs: int
    passed: int
    worst: dict[str, float | None] = field(default_factory=dict)
    worst_case: dict[str, dict[str, float]] = field(default_factory=dict)  #: metric → corner
    failures: list[dict[str, Any]] = field(default_factory=list)  #: failing corners

    @property
    def pass_rate(self) -> float:
        return self.passed / self.runs if self.runs else math.nan

    @property
    def robust(self) -> bool:
        return self.runs > 0 and self.passed == self.runs

    def to_json(self) -> dict[str, Any]:
        return {"runs": self.runs, "pass_rate": self.pass_rate, "worst": dict(self.worst),
                "worst_case": self.worst_case, "robust": self.robust,
                "failures": self.failures}


def summarise(results: list[Any], values: list[Mapping[str, float]]) -> Robustness:
    """Pass rate and worst case of the runs (RunResults, with the corner of each)."""
    rob = Robustness(runs=len(results), passed=0)
    for name in WORST:
        rob.worst[name] = None
    for res, vals in zip(results, values, strict=True):
        ok = res.status == "ok" and res.passed is not False
        if ok:
            rob.passed += 1
        else:
            failed = sorted(k for k, v in res.checks.items() if v is False) \
                if res.status == "ok" else [res.status]
            rob.failures.append({"values": dict(vals), "failed": failed})
        for name, way in WORST.items():
            v = res.metrics.get(name) if res.status == "ok" else None
            if name == "settling_time" and res.status == "ok" and v is None:
                v = math.inf  # a step never settled
            if v is None:
                continue
            cur = rob.worst[name]
            if cur is None or (v > cur if way == "max" else v < cur):
                rob.worst[name] = float(v)
                rob.worst_case[name] = dict(vals)
    return rob
