"""Figures of a sweep (docs/sweep.md §3), written as PNG beside its results table.

* ``hist_settling_time.png``, ``hist_reservoir_pressure_max.png``: histograms with the limit;
* ``param_<section>.<field>.png``: each varied parameter against each key metric, each run
  marked by whether it meets that metric's limit;
* ``passfail_map.png``: for a 2-D grid, the pass/fail map.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from hydsize.batch import OK, RunResult
from hydsize.report.figures import DPI as FIGURE_DPI
from hydsize.report.figures import WIDTH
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


#: Resolution of the sweep's PNG files [dots per inch] (:data:`hydsize.report.figures.DPI`).
DPI = FIGURE_DPI
#: A spread of a metric over the runs at most this multiple of the solver's relative
#: tolerance × |median| is solver noise, not an effect of the varied parameters (hydsize
#: choice: a peak or a settling time read from the solution carries a few hundred times
#: ``rtol`` — local error control, interpolation between steps, the 2 % band's crossing).
NOISE_FACTOR = 100.0
#: Smallest span of a metric's axis, as a fraction of |median| (hydsize choice): a narrower
#: spread is drawn at this scale so noise does not look like an effect.
MIN_SPAN_FRACTION = 0.02
#: A limit further from the runs than this many axis spans is named in the plot, not drawn
#: (the runs would shrink to one line).
LIMIT_REACH = 10.0


def noise_band(values: np.ndarray, rtol: float) -> float:
    """The spread below which a metric's runs do not differ measurably: :data:`NOISE_FACTOR`
    × ``rtol`` × |median| (display units as ``values``)."""
    return NOISE_FACTOR * rtol * float(abs(np.median(values))) if values.size else 0.0


def metric_passes(name: str, y: np.ndarray, limit: float | None) -> np.ndarray | None:
    """Per run, whether ``y`` meets this metric's own limit
    (:data:`hydsize.sweep.analysis.METRIC_LIMITS`; the same rule as the summary's
    ``within_limit``); None when the metric has no limit."""
    from hydsize.sweep.analysis import METRIC_LIMITS

    if limit is None or name not in METRIC_LIMITS:
        return None
    kind = METRIC_LIMITS[name][1]
    if kind == "max":
        return y <= limit
    return y > limit if name == "pressure_min_abs" else y >= limit


def axis_range(values: np.ndarray, limit: float | None) -> tuple[float, float, bool]:
    """(low, high, limit drawn) of a metric's axis: the runs' range, at least
    :data:`MIN_SPAN_FRACTION` of |median| wide, widened to the limit when it lies within
    :data:`LIMIT_REACH` spans of the runs."""
    lo, hi = float(values.min()), float(values.max())
    mid = 0.5 * (lo + hi)
    span = max(hi - lo, MIN_SPAN_FRACTION * abs(float(np.median(values))), 1e-12)
    lo, hi = min(lo, mid - span / 2), max(hi, mid + span / 2)
    drawn = limit is not None and (lo - LIMIT_REACH * span <= limit <= hi + LIMIT_REACH * span)
    if drawn:
        assert limit is not None
        lo, hi = min(lo, limit), max(hi, limit)
    pad = 0.06 * (hi - lo)
    return lo - pad, hi + pad, drawn


def _subplots(nrow: int, ncol: int, figsize: tuple[float, float]) -> tuple[Any, Any]:
    from hydsize.report.figures import new_figure

    fig = new_figure(figsize)
    return fig, fig.subplots(nrow, ncol, squeeze=False)


def _limit_note(ax: Any, limit: float, disp: str, drawn: bool, where: str) -> None:
    """The limit as a line at ``limit`` (``where``: "x" or "y"), or, when off the axis, its
    value in the corner."""
    text = f"limit {limit:.4g} {disp}"
    if drawn:
        line = ax.axvline if where == "x" else ax.axhline
        line(limit, color="tab:red", ls="--", lw=0.9, label=text, gid="limit")
    else:
        ax.text(0.99, 0.97, text + " (off the axis)", transform=ax.transAxes, ha="right",
                va="top", fontsize=7, color="tab:red", gid="limit:off-axis")


def histogram_figure(name: str, values: np.ndarray, unit: str, limit: float | None,
                     rtol: float, title: str) -> Any:
    """A histogram of a metric over the runs (display unit ``unit``): bins from the data
    (numpy's "auto" rule) over an axis at least :data:`MIN_SPAN_FRACTION` of |median| wide,
    the limit as a line (or named when off the axis), and a note when the spread is below
    the solver's tolerance (:func:`noise_band`)."""
    disp, label = PLOTTED[name]
    fig, axs = _subplots(1, 1, (WIDTH, 3.6))
    ax = axs[0, 0]
    good = values[np.isfinite(values)]
    if good.size:
        lo, hi, drawn = axis_range(good, limit)
        spread = float(np.ptp(good))
        noise = noise_band(good, rtol)
        if spread > noise:
            edges = np.histogram_bin_edges(good, bins="auto")
        else:  # one bar at the runs' value, as wide as the noise band (or a visible sliver)
            width = max(noise, 0.01 * (hi - lo))
            edges = np.array([good.min() - width / 2, good.max() + width / 2])
        ax.hist(good, bins=edges, color="tab:blue", edgecolor="white", lw=0.5)
        ax.set_xlim(lo, hi)
        if limit is not None:
            _limit_note(ax, limit, disp, drawn, "x")
        if spread <= noise:
            ax.text(0.01, 0.97, f"spread {spread:.3g} {disp} ≤ the solver's tolerance "
                    f"({NOISE_FACTOR:g} × rtol {rtol:g} × |median|):\nthe runs do not "
                    "differ measurably", transform=ax.transAxes, ha="left", va="top",
                    fontsize=7, gid="note:noise")
        if drawn:
            ax.legend(fontsize=7, loc="upper right")
    ax.set_xlabel(label)
    ax.set_ylabel("runs")
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def sweep_figures(plan: SweepPlan, results: Sequence[RunResult], units: dict[str, str]
                  ) -> list[tuple[str, Any]]:
    """(file name, figure) of every plot of the sweep (PNG at :data:`DPI`).

    Histograms (:func:`histogram_figure`) of the settling time and the peak reservoir
    pressure; per varied parameter, each key metric against it, each point coloured by
    *that metric's* limit (passes / fails / no limit), the axis not narrower than
    :data:`MIN_SPAN_FRACTION` of the value; the pass/fail map of a 2-D grid (the runs'
    whole verdicts)."""
    from hydsize.simulation.run import DEFAULT_RTOL

    rtol = plan.spec.rtol if plan.spec.rtol is not None else DEFAULT_RTOL
    files: list[tuple[str, Any]] = []
    passed = np.array([r.passed is True for r in results])
    solved = np.array([r.status == OK for r in results])
    for name in ("settling_time", "reservoir_pressure_max"):
        if name not in units:
            continue
        disp, _label = PLOTTED[name]
        f = _factor(units[name], disp)
        y = _metric(results, name) * f
        lim = getattr(plan.limits, LIMITS[name])
        missing = int(solved.sum() - np.isfinite(y).sum())
        title = f"{len(results)} runs" + (f"; {missing} never settled" if missing else "")
        files.append((f"hist_{name}.png", histogram_figure(
            name, y, disp, None if lim is None else lim * f, rtol, title)))
    shown = [m for m in PLOTTED if m in units]
    for j, v in enumerate(plan.spec.vary):
        fx = _factor(v.unit, v.display)
        x = plan.table[: len(results), j] * fx
        ncol = 2
        nrow = math.ceil(len(shown) / ncol)
        fig, axes = _subplots(nrow, ncol, (WIDTH, 2.8 * nrow))
        for ax, name in zip(axes.flat, shown, strict=False):
            disp, label = PLOTTED[name]
            f = _factor(units[name], disp)
            y = _metric(results, name) * f
            lim = getattr(plan.limits, LIMITS[name])
            lim = None if lim is None else lim * f
            ok = metric_passes(name, y, lim)
            fin = np.isfinite(y)
            if ok is None:
                ax.scatter(x[fin], y[fin], s=10, color="tab:blue", label="no limit",
                           gid="points:no-limit")
            else:
                ax.scatter(x[fin & ok], y[fin & ok], s=10, color="tab:green",
                           label="meets this limit", gid="points:passes")
                ax.scatter(x[fin & ~ok], y[fin & ~ok], s=10, color="tab:red",
                           label="misses this limit", gid="points:fails")
            if fin.any():
                lo, hi, drawn = axis_range(y[fin], lim)
                ax.set_ylim(lo, hi)
                if lim is not None:
                    _limit_note(ax, lim, disp, drawn, "y")
                if np.ptp(y[fin]) <= noise_band(y[fin], rtol):
                    ax.text(0.01, 0.03, "spread below the solver's tolerance",
                            transform=ax.transAxes, fontsize=7, gid="note:noise")
            ax.set_ylabel(label, fontsize=7)
            ax.set_xlabel(f"{v.key} [{v.display}]", fontsize=7)
            ax.tick_params(labelsize=7)
            ax.legend(fontsize=6, loc="best")
        for ax in list(axes.flat)[len(shown):]:
            ax.set_visible(False)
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
    fig, axs = _subplots(1, 1, (WIDTH * 0.8, 5.0))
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
