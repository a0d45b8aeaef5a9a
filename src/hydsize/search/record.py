"""The ``[verification]`` table of a design file, and ``hydsize check --verify`` (docs/verify.md §6).

``hydsize size --verify -o DESIGN.toml`` writes the best design in the normal design-file
format (docs/design.md) with the designed gain in ``[simulation.controller]`` (its
provenance says how it was found) and a ``[verification]`` table: the scenarios with
every verdict and the key metrics, the robustness runs and their worst case, the solver,
the hydsize version.

``hydsize check --verify DESIGN.toml`` re-runs those simulations from the design file
alone and compares: a verdict that flips, or a metric that moves by more than
:data:`METRIC_TOLERANCE` (relative, with the absolute floors of :data:`ABSOLUTE_FLOOR`),
is a regression (exit status 1).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydsize import __version__
from hydsize.batch import Run, RunResult, run_batch
from hydsize.catalog.loader import Catalog
from hydsize.design import assemble_circuit, verification_limits
from hydsize.errors import DesignError
from hydsize.io.design_file import LoadedDesign, design_document
from hydsize.requirements import Requirements
from hydsize.search.robustness import WORST, corners, estimate_extremes, summarise
from hydsize.search.verify import REPORTED_METRICS, DesignOutcome, SearchResult, step_scenario
from hydsize.simulation.parameters import ParameterKey
from hydsize.simulation.run import DEFAULT_RTOL
from hydsize.simulation.scenarios import Scenario
from hydsize.simulation.solver import METHOD
from hydsize.units import parse_quantity

#: A stored metric may move by this much (relative) before ``check --verify`` fails.
METRIC_TOLERANCE = 0.02
#: ... or by this much absolutely, per SI unit (for values near zero).
ABSOLUTE_FLOOR = {"s": 0.005, "Pa": 1e3, "m": 1e-4, "1": 1e-9}


def _si(value: float, unit: str) -> str | float:
    return float(value) if unit == "1" else f"{float(value)!r} {unit}"


def _metrics_table(metrics: Mapping[str, float | None]) -> dict[str, Any]:
    return {k: _si(v, u) for k, u in REPORTED_METRICS.items()
            if (v := metrics.get(k)) is not None and math.isfinite(v)}


def _checks_table(checks: Mapping[str, bool | None]) -> dict[str, Any]:
    return {k: ("unknown" if v is None else bool(v)) for k, v in sorted(checks.items())}


def verification_table(o: DesignOutcome, result: SearchResult, req: Requirements,
                       scenario_sources: Mapping[str, str]) -> dict[str, Any]:
    """The ``[verification]`` table of the design ``o`` (TOML-ready, SI strings)."""
    scen: dict[str, Any] = {}
    for name, res in o.results.items():
        scen[name] = {"source": scenario_sources.get(name, name), "status": res.status,
                      "passed": bool(res.passed is not False and res.status == "ok"),
                      "checks": _checks_table(res.checks),
                      "metrics": _metrics_table(res.metrics)}
    tol = req.tolerances
    table: dict[str, Any] = {
        "verified": o.verified,
        "generator": f"hydsize {__version__}",
        "objective": result.objective,
        "rank": 1,
        "candidates_simulated": result.candidates_simulated,
        "settling_margin": result.settling_margin,
        "metric_tolerance": METRIC_TOLERANCE,
        "failures": [f"{f.verdict}: {f.fix}" for f in o.failures],
        "controller": {"proportional_gain": f"{o.proportional_gain!r} V/m",
                       "integral_gain": f"{o.integral_gain!r} V/(m*s)", "how": o.gain_how},
        "solver": {"method": METHOD, "rtol": DEFAULT_RTOL, "initial": "equilibrium"},
        "scenarios": scen,
    }
    rob = o.robustness
    if rob is not None:
        table["robustness"] = {
            "runs": rob.runs, "pass_rate": rob.pass_rate, "robust": rob.robust,
            "tolerances": {"bulk_modulus": [f"{v!r} Pa" for v in tol.bulk_modulus],
                           "valve_leakage": list(tol.valve_leakage_factor),
                           "load": list(tol.load_factor),
                           "viscous_friction": list(tol.viscous_friction_factor),
                           "models": {m: [ParameterKey.parse(m).label(x) for x in v]
                                      for m, v in tol.models}},
            "worst": {k: _si(v, REPORTED_METRICS[k]) for k, v in rob.worst.items()
                      if v is not None and math.isfinite(v)},
        }
        estimated = o.candidate.assembled.estimated_ranges()
        if estimated:  # each estimate at both ends of its range, one at a time
            table["robustness"]["estimates"] = {
                str(key): [_si(estimated[key].low, key.unit), _si(estimated[key].high, key.unit)]
                for key in sorted(estimated)}
    return table


def best_design_document(o: DesignOutcome, result: SearchResult, req: Requirements,
                         requirements_raw: Mapping[str, Any], source: str, catalog: Catalog,
                         scenario_sources: Mapping[str, str]) -> dict[str, Any]:
    """The design file of outcome ``o``: the normal format plus ``[verification]``."""
    c = o.candidate
    overrides: dict[ParameterKey, float] = {}
    if req.proportional_gain is None and o.proportional_gain is not None:
        overrides[ParameterKey("controller", "proportional_gain")] = o.proportional_gain
    assembled = assemble_circuit(req, c.selection.sizing, c.selection.settings, c.parts,
                                 catalog, overrides)
    if overrides:
        assembled.provenance["controller"]["proportional_gain"] = o.gain_how
    doc = design_document(requirements_raw=requirements_raw, requirements_source=source,
                          selection=c.selection, parts=c.parts, unmet=[], assembled=assembled)
    doc["verification"] = verification_table(o, result, req, scenario_sources)
    return doc


# --------------------------------------------------------------------------- re-check


@dataclass
class Recheck:
    """``check --verify``: what changed between the stored and the new verification."""

    changes: list[str] = field(default_factory=list)
    compared: int = 0
    results: dict[str, RunResult] = field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return not self.changes

    def to_json(self) -> dict[str, Any]:
        return {"passed": self.passed, "compared": self.compared, "changes": list(self.changes),
                "metric_tolerance": METRIC_TOLERANCE,
                "scenarios": {k: {"status": r.status, "passed": r.passed,
                                  "checks": dict(r.checks),
                                  "metrics": {m: r.metrics.get(m) for m in REPORTED_METRICS}}
                              for k, r in self.results.items()}}


def _moved(old: float, new: float | None, unit: str) -> bool:
    if new is None or not math.isfinite(new):
        return True
    floor = ABSOLUTE_FLOOR.get(unit, 0.0)
    return abs(new - old) > max(METRIC_TOLERANCE * abs(old), floor)


def _stored_value(raw: Any, unit: str, file: str, key: str) -> float:
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        return float(raw)
    return parse_quantity(raw, unit, file=file, key=key, allow_zero=True, allow_negative=True)


def recheck_design(design: LoadedDesign, scenario_for: Callable[[str, float], Scenario], *,
                   executor: Any = None, jobs: int | None = None) -> Recheck:
    """Re-run the stored verification of ``design`` and list every change.

    ``scenario_for(source, max_step)`` rebuilds a scenario from its stored source (the
    CLI's ``--scenario`` names and CSV paths).

    Raises
    ------
    DesignError
        The design has no ``[verification]`` table, or the table is malformed.
    """
    table = design.verification
    file = design.file
    if not table:
        raise DesignError("no [verification] table: the design was not written by "
                          "hydsize size --verify", file=file, key="verification",
                          hint="Write it with hydsize size --verify -o DESIGN.toml")
    scen = table.get("scenarios")
    if not isinstance(scen, Mapping) or not scen:
        raise DesignError("missing or empty", file=file, key="verification.scenarios")
    req = design.requirements
    circuit = design.circuit()
    limits = verification_limits(req, design.parts)
    names = sorted(scen, key=lambda n: (n != "step", n))
    runs = []
    for i, name in enumerate(names):
        entry = scen[name]
        if not isinstance(entry, Mapping):
            raise DesignError("must be a table", file=file, key=f"verification.scenarios.{name}")
        sc = step_scenario(req) if name == "step" else scenario_for(
            str(entry.get("source", name)), req.max_step)
        runs.append(Run(run_id=i, params=circuit, scenario=sc, limits=limits))
    rob = table.get("robustness")
    robust_runs: list[Run] = []
    if isinstance(rob, Mapping):
        extremes = estimate_extremes(circuit, design.estimated)
        for j, corner in enumerate(corners(circuit, req.tolerances) + extremes):
            robust_runs.append(Run(run_id=len(runs) + j, params=corner.params,
                                   scenario=step_scenario(req), limits=limits,
                                   load_force=corner.load_force, values=corner.values))
    results = run_batch(runs + robust_runs, executor=executor, jobs=jobs)
    out = Recheck()
    for name, res in zip(names, results[:len(runs)], strict=True):
        out.results[name] = res
        entry = scen[name]
        if res.status != "ok":
            out.changes.append(f"{name}: the simulation now fails ({res.status}: {res.message})")
            continue
        for chk, stored in dict(entry.get("checks", {})).items():
            new = res.checks.get(chk)
            old = None if stored == "unknown" else bool(stored)
            out.compared += 1
            if new != old:
                out.changes.append(f"{name}: verdict {chk} flipped from "
                                   f"{_word(old)} to {_word(new)}")
        for m, stored in dict(entry.get("metrics", {})).items():
            unit = REPORTED_METRICS.get(m)
            if unit is None:
                continue
            old_v = _stored_value(stored, unit, file, f"verification.scenarios.{name}.metrics.{m}")
            new_v = res.metrics.get(m)
            out.compared += 1
            if _moved(old_v, new_v, unit):
                out.changes.append(f"{name}: {m} moved from {old_v:.6g} to "
                                   f"{new_v if new_v is None else f'{new_v:.6g}'} {unit} "
                                   f"(tolerance {METRIC_TOLERANCE:.0%})")
    if robust_runs:
        assert isinstance(rob, Mapping)
        rs = results[len(runs):]
        summary = summarise(rs, [r.values for r in rs])
        old_rate = float(rob.get("pass_rate", math.nan))
        out.compared += 1
        if not math.isclose(summary.pass_rate, old_rate, abs_tol=1e-12):
            out.changes.append(f"robustness: pass rate moved from {old_rate:.0%} to "
                               f"{summary.pass_rate:.0%}")
        for m, stored in dict(rob.get("worst", {})).items():
            if m not in WORST:
                continue
            unit = REPORTED_METRICS[m]
            old_v = _stored_value(stored, unit, file, f"verification.robustness.worst.{m}")
            out.compared += 1
            if _moved(old_v, summary.worst.get(m), unit):
                out.changes.append(f"robustness: worst {m} moved from {old_v:.6g} to "
                                   f"{summary.worst.get(m)!r} {unit}")
    return out


def _word(v: bool | None) -> str:
    return "unknown" if v is None else ("pass" if v else "fail")


def scenario_sources(names_and_sources: Mapping[str, str]) -> dict[str, str]:
    """Scenario name → how ``check --verify`` rebuilds it (a CLI name or a CSV path)."""
    return {k: (str(Path(v).resolve()) if v.lower().endswith(".csv") else v)
            for k, v in names_and_sources.items()}
