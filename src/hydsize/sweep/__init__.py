"""Sweeps and Monte Carlo over a design's simulation parameters (issue 9, docs/sweep.md).

Public API::

    from hydsize.sweep import parse_spec, merge_vary, plan_sweep

    spec = merge_vary(parse_spec(doc, file="spec.toml"), ["simulation.fluid.bulk_modulus=1 GPa..1.6 GPa:4"])
    plan = plan_sweep(spec, circuit, scenario, limits, design="design.toml")

The plan is run into its results folder by :func:`hydsize.workflows.sweep.run_sweep`
(``hydsize sweep``), its results table read and written by :mod:`hydsize.io.runs`, drawn
by :mod:`hydsize.report.sweep` and :mod:`hydsize.report.figures.sweep`.

Layer: above :mod:`hydsize.batch` (whose runs it plans); no files.
"""

from hydsize.sweep.plan import (
    MAX_RUNS,
    SweepOutcome,
    SweepPlan,
    plan_sweep,
    spec_scenario,
    summary_of,
)
from hydsize.sweep.spec import SweepSpec, Varied, merge_vary, parse_spec, parse_vary_option

__all__ = [
    "MAX_RUNS", "SweepOutcome", "SweepPlan", "SweepSpec", "Varied", "merge_vary", "parse_spec",
    "parse_vary_option", "plan_sweep", "spec_scenario", "summary_of",
]
