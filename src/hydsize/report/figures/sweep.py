"""Figures of a sweep (docs/sweep.md §3), written as PNG beside its results table.

* ``hist_settling_time.png``, ``hist_reservoir_pressure_max.png``: histograms with the limit;
* ``param_<section>.<field>.png``: each varied parameter against each key metric, passing
  runs and failing runs marked;
* ``passfail_map.png``: for a 2-D grid, the pass/fail map.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from hydsize.batch import OK, RunResult
from hydsize.units import to_unit

if TYPE_CHECKING:
    from hydsize.sweep.plan import SweepPlan

#: metric → (display unit, label) of the plotted key metrics.
PLOTTED = {
    "settling_time": ("s", "settling time [s]"),
    "reservoir_pressure_max": ("bar", "peak reservoir pressure [bar, gauge]"),
    "system_pressure_max": ("bar", "peak system pressure [bar, gauge]"),
    "pump_inlet_pressure_min": ("bar", "min pump inlet pressure [bar, absolute]"),
}
LIMITS = {"settling_time": "settling_time_max", "reservoir_pressure_max": "reservoir_pressure_max",
          "system_pressure_max": "system_pressure_max",
          "pump_inlet_pressure_min": "pump_inlet_min_abs"}


def _factor(si: str, display: str) -> float:
    return 1.0 if si == display or display == "1" else to_unit(1.0, si, display)


def _metric(results: Sequence[RunResult], name: str) -> np.ndarray:
    return np.array([math.nan if r.status != OK or r.metrics.get(name) is None
                     else float(r.metrics[name] or 0.0) for r in results])


#: Resolution of the sweep's PNG files [dots per inch].
DPI = 110


def _subplots(nrow: int, ncol: int, figsize: tuple[float, float]) -> tuple[Any, Any]:
    from hydsize.report.figures import new_figure

    fig = new_figure(figsize)
    return fig, fig.subplots(nrow, ncol, squeeze=False)


def sweep_figures(plan: SweepPlan, results: Sequence[RunResult], units: dict[str, str]
                  ) -> list[tuple[str, Any]]:
    """(file name, figure) of every plot of the sweep (save them at :data:`DPI`)."""
    files: list[tuple[str, Any]] = []
    passed = np.array([r.passed is True for r in results])
    solved = np.array([r.status == OK for r in results])
    for name in ("settling_time", "reservoir_pressure_max"):
        if name not in units:
            continue
        disp, label = PLOTTED[name]
        f = _factor(units[name], disp)
        y = _metric(results, name) * f
        fig, axs = _subplots(1, 1, (6.4, 4.0))
        ax = axs[0, 0]
        good = y[np.isfinite(y)]
        if good.size:
            ax.hist(good, bins=min(40, max(5, int(math.sqrt(good.size)))), color="tab:blue")
        lim = getattr(plan.limits, LIMITS[name])
        if lim is not None:
            ax.axvline(lim * f, color="tab:red", ls="--", label=f"limit {lim * f:.4g} {disp}")
            ax.legend()
        missing = int(solved.sum() - good.size)
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.set_title(f"{len(results)} runs" + (f"; {missing} never settled" if missing else ""))
        fig.tight_layout()
        files.append((f"hist_{name}.png", fig))
    shown = [m for m in PLOTTED if m in units]
    for j, v in enumerate(plan.spec.vary):
        fx = _factor(v.unit, v.display)
        x = plan.table[: len(results), j] * fx
        ncol = 2
        nrow = math.ceil(len(shown) / ncol)
        fig, axes = _subplots(nrow, ncol, (9.0, 3.2 * nrow))
        for ax, name in zip(axes.flat, shown, strict=False):
            disp, label = PLOTTED[name]
            y = _metric(results, name) * _factor(units[name], disp)
            ax.scatter(x[passed], y[passed], s=10, color="tab:green", label="passes")
            ax.scatter(x[~passed], y[~passed], s=10, color="tab:red", label="fails")
            lim = getattr(plan.limits, LIMITS[name])
            if lim is not None:
                ax.axhline(lim * _factor(units[name], disp), color="tab:red", ls="--", lw=0.8)
            ax.set_ylabel(label, fontsize=8)
            ax.set_xlabel(f"{v.key} [{v.display}]", fontsize=8)
        for ax in list(axes.flat)[len(shown):]:
            ax.set_visible(False)
        axes.flat[0].legend(fontsize=8)
        fig.tight_layout()
        files.append((f"param_{v.section}.{v.name}.png", fig))
    if plan.spec.method == "grid" and len(plan.spec.vary) == 2:
        files.append(("passfail_map.png", _passfail_map(plan, results, passed, solved)))
    return files


def _passfail_map(plan: SweepPlan, results: Sequence[RunResult], passed: np.ndarray,
                  solved: np.ndarray) -> Any:
    v0, v1 = plan.spec.vary
    x = plan.table[: len(results), 0] * _factor(v0.unit, v0.display)
    y = plan.table[: len(results), 1] * _factor(v1.unit, v1.display)
    fig, axs = _subplots(1, 1, (6.4, 5.0))
    ax = axs[0, 0]
    ok = solved & passed
    bad = solved & ~passed
    ax.scatter(x[ok], y[ok], marker="s", s=80, color="tab:green", label="passes")
    ax.scatter(x[bad], y[bad], marker="s", s=80, color="tab:red", label="a verdict fails")
    ax.scatter(x[~solved], y[~solved], marker="x", s=60, color="k", label="run failed")
    ax.set_xlabel(f"{v0.key} [{v0.display}]", fontsize=8)
    ax.set_ylabel(f"{v1.key} [{v1.display}]", fontsize=8)
    ax.legend(fontsize=8, loc="best")
    ax.set_title("pass / fail")
    fig.tight_layout()
    return fig
