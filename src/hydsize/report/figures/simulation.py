"""Figures of a simulation: the standard plots of ``simulate --out``, the relief valve's
characteristic, and any named series (the API's ``SimulationRun.plot``)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from hydsize.errors import InputError
from hydsize.simulation.result import SimulationResult

#: Standard plots: file name, title, [(series, label)], display unit, display factor.
PLOTS = (
    ("position.png", "Cylinder position and reference",
     [("signal:x_ref", "reference x_ref"), ("state:x_c", "position x_c")], "mm", 1e3),
    ("system_pressure.png", "System pressure (gauge)",
     [("state:p_S", "system p_S"), ("signal:p_gas", "accumulator gas")], "bar", 1e-5),
    ("reservoir_pressure.png", "Reservoir and pump inlet pressure (gauge)",
     [("state:p_T", "reservoir p_T"), ("state:p_in", "pump inlet p_in")], "bar", 1e-5),
    ("chamber_pressures.png", "Cylinder chamber pressures (gauge)",
     [("state:p_A", "p_A"), ("state:p_B", "p_B")], "bar", 1e-5),
    ("valve_command.png", "Servo-valve command and spool signal",
     [("signal:U_n", "command U_n"), ("state:U_c", "spool U_c")], "V", 1.0),
    ("reservoir_piston.png", "Bootstrap reservoir piston position",
     [("state:x_R", "x_R")], "mm", 1e3),
    ("flows.png", "Flows",
     [("signal:q_pump", "pump delivery"), ("signal:q_relief", "relief"),
      ("signal:q_acc", "accumulator (in +)"), ("signal:q_PA", "valve P→A"),
      ("signal:q_AT", "valve A→T"), ("signal:q_PB", "valve P→B"), ("signal:q_BT", "valve B→T"),
      ("signal:q_pilot", "pilot")], "L/min", 6e4),
)
#: The standard plots by name (``plot("reservoir_pressure")``), as ``--out`` writes them.
PLOT_NAMES = tuple(p[0].removesuffix(".png") for p in PLOTS)
RELIEF_PLOT = "relief_characteristic.png"


def _series(result: SimulationResult, key: str) -> np.ndarray:
    kind, name = key.split(":")
    return result.state(name) if kind == "state" else result.signal(name)


#: Size [in] of a time plot (at :data:`hydsize.report.figures.DPI`: 1400 × 700 px).
FIGSIZE = (7.0, 3.5)
#: Line styles given in turn to the series of one plot, so two that coincide stay visible
#: (the later one is drawn dashed over the earlier one).
LINESTYLES = ("-", (0, (5, 3)), (0, (1, 2)), (0, (6, 2, 1, 2)))
#: Two series coincide when they differ by at most this fraction of the plot's span: at a
#: figure a few hundred pixels high they would be drawn over each other.
COINCIDE_FRACTION = 5e-3

#: Limits drawn as horizontal lines on the standard plots, per plot: (check name, label,
#: the check's limit is absolute → drawn as gauge).  The values are the run's own checks
#: (:func:`hydsize.simulation.metrics.compute_checks`), so a plot shows the limit judged.
LIMIT_LINES: dict[str, tuple[tuple[str, str, bool], ...]] = {
    "system_pressure": (("system_pressure_rating", "system rating", False),),
    "reservoir_pressure": (("reservoir_pressure_rating", "reservoir rating", False),
                           ("pump_inlet_pressure", "pump minimum inlet pressure", True),
                           ("no_cavitation", "absolute vacuum (cavitation)", True)),
    "chamber_pressures": (("chamber_pressure_rating", "chamber rating", False),
                          ("no_cavitation", "absolute vacuum (cavitation)", True)),
}
#: Event kinds → what their marker says ("suction-restriction" is the clogging filter).
EVENT_LABELS = {"pump-stop": "pump stops", "pump-start": "pump starts",
                "suction-restriction": "suction restriction (clogging) starts",
                "valve-wear": "valve wear", "pump-wear": "pump wear",
                "relief-setting": "relief setting changes", "external-leak": "external leak",
                "load": "load changes"}


def coinciding(a: np.ndarray, b: np.ndarray, span: float) -> bool:
    """The two series are drawn over each other: max |a − b| ≤ :data:`COINCIDE_FRACTION`
    of the plot's ``span`` (its y axis; or both equal when the span is 0)."""
    diff = float(np.max(np.abs(a - b))) if a.size else 0.0
    return diff <= COINCIDE_FRACTION * span if span > 0 else diff == 0.0


def _limit_values(result: SimulationResult, plot: str) -> list[tuple[str, str, float]]:
    """(check name, label, value [SI, gauge]) of the limit lines of ``plot``."""
    ambient_m = result.metrics.get("ambient_pressure")
    ambient = None if ambient_m is None else ambient_m.value
    checks = {c.name: c for c in result.checks}
    out = []
    for name, label, absolute in LIMIT_LINES.get(plot, ()):
        c = checks.get(name)
        if c is None or not isinstance(c.limit, float | int):
            continue
        value = float(c.limit)
        if absolute:
            if not isinstance(ambient, float | int):
                continue
            value -= float(ambient)
            label += f" ({float(c.limit) * 1e-5:.4g} bar abs)"
        out.append((name, label, value))
    return out


def draw_time_plot(ax: Any, result: SimulationResult, plot: str,
                   series: Sequence[tuple[str, str]], unit: str, factor: float) -> None:
    """The series of one plot against time, with the limits judged on it as horizontal
    lines (:data:`LIMIT_LINES`), the scenario's events as vertical markers and, on the
    position plot of a run with a pump stop, the hold band.  Series that coincide
    (:func:`coinciding`) get distinct line styles and the legend says so.

    Artists carry a ``gid`` the tests read: ``series:<key>``, ``limit:<check>``,
    ``event:<kind>``, ``band:hold``."""
    t = result.time
    ys = [_series(result, key) * factor for key, _ in series]
    drawn = [ax.plot(t, y, label=label, lw=1.6 if i == 0 else 1.2,
                     ls=LINESTYLES[i % len(LINESTYLES)], gid=f"series:{key}")[0]
             for i, ((key, label), y) in enumerate(zip(series, ys, strict=True))]
    for name, label, value in _limit_values(result, plot):
        ax.axhline(value * factor, color="tab:red", ls="--", lw=0.9,
                   label=f"{label}: {value * factor:.4g} {unit}", gid=f"limit:{name}")
    if plot == "position" and any(e.kind == "pump-stop" for e in result.scenario.events):
        band = result.scenario.hold_band * factor
        ref = result.scenario.reference(t) * factor
        ax.fill_between(t, ref - band, ref + band, color="tab:green", alpha=0.15, lw=0,
                        label=f"hold band ±{band:.3g} {unit}", gid="band:hold")
    shown: set[str] = set()
    for ev in result.scenario.events:
        what = EVENT_LABELS.get(ev.kind, ev.kind)
        ax.axvline(ev.time, color="0.3", ls=":", lw=1.0, gid=f"event:{ev.kind}",
                   label=None if ev.kind in shown else f"{what} ({ev.time:g} s)")
        if ev.end > ev.time:
            ax.axvspan(ev.time, ev.end, color="0.5", alpha=0.08, lw=0,
                       gid=f"event:{ev.kind}:growth")
        shown.add(ev.kind)
    # coinciding at the drawn scale (the limits included): the legend says so
    low, high = ax.get_ylim()
    for i, line in enumerate(drawn):
        same = [series[j][1] for j in range(i) if coinciding(ys[j], ys[i], high - low)]
        if same:
            line.set_label(f"{series[i][1]} (coincides with {', '.join(same)})")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"[{unit}]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=7)


def standard_figures(result: SimulationResult) -> list[tuple[str, Any]]:
    """(file name, figure) of every standard plot, then the relief characteristic when the
    result carries its parameters."""
    from hydsize.report.figures import new_figure

    figures = []
    for fname, title, series, unit, factor in PLOTS:
        fig = new_figure(FIGSIZE)
        ax = fig.add_subplot(1, 1, 1)
        draw_time_plot(ax, result, fname.removesuffix(".png"), series, unit, factor)
        ax.set_title(f"{title} — {result.scenario.name}", fontsize=10)
        fig.tight_layout()
        figures.append((fname, fig))
    if result.parameters is not None:
        figures.append((RELIEF_PLOT, relief_figure(result)))
    return figures


def relief_figure(result: SimulationResult) -> Any:
    """The relief valve's static p–Q curve with the run's (relief flow, p_S) points on it."""
    from hydsize.report.figures import new_figure
    from hydsize.simulation.relief import relief_characteristic

    assert result.parameters is not None
    rc = relief_characteristic(result.parameters, points=41)
    fig = new_figure(FIGSIZE)
    ax = fig.add_subplot(1, 1, 1)
    ax.plot(np.array(rc["curve"]["flow"]) * 6e4, np.array(rc["curve"]["pressure"]) * 1e-5,
            label=f"static curve, area law {rc['area_law']}, flow force {rc['flow_force']}",
            lw=1.5)
    ax.plot(result.signal("q_relief") * 6e4, result.state("p_S") * 1e-5, ".", ms=2,
            alpha=0.4, label="simulation: relief flow vs p_S")
    cal = rc["calibration"]
    if cal is not None:
        ax.plot([pt["flow"] * 6e4 for pt in cal["points"]],
                [pt["pressure"] * 1e-5 for pt in cal["points"]], "kx", ms=8,
                label="data-sheet points")
    ax.set_xlabel("relief flow [L/min]")
    ax.set_ylabel("inlet pressure (gauge) [bar]")
    ax.set_title(f"Relief valve characteristic — {result.scenario.name}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


def series_figure(result: SimulationResult, series: Sequence[str], *, ax: Any = None,
                  unit: str | None = None, title: str | None = None) -> Any:
    """One standard plot by name (:data:`PLOT_NAMES`), or named series sharing a unit,
    converted to ``unit``; into ``ax`` when given (its figure is returned)."""
    from hydsize.units import to_unit

    names = tuple(series) or ("position",)
    units = dict(zip(["time", *result.state_names(), *result.signal_names()],
                     ["s", *result.state_units(), *result.signal_units()], strict=True))
    lines: list[tuple[str, str]]
    if len(names) == 1 and names[0] in PLOT_NAMES:
        _fname, std_title, std_series, std_unit, _factor = next(
            p for p in PLOTS if p[0] == f"{names[0]}.png")
        lines = [(key.split(":", 1)[1], label) for key, label in std_series]
        unit = unit or std_unit
        title = title or std_title
    else:
        lines = [(n, n) for n in names]
    si_units = {units[n] for n, _ in lines}
    if len(si_units) != 1:
        raise InputError("the series have different units", key="series",
                         value=", ".join(n for n, _ in lines),
                         expected="series of one unit per figure")
    si_unit = si_units.pop()
    unit = unit or si_unit
    factor = to_unit(1.0, si_unit, unit) if unit != si_unit else 1.0
    if ax is None:
        from hydsize.report.figures import new_figure

        fig = new_figure(FIGSIZE)
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    keys = [(f"{'state' if n in result.state_names() else 'signal'}:{n}", label)
            for n, label in lines]
    plot = names[0] if len(names) == 1 and names[0] in PLOT_NAMES else ""
    draw_time_plot(ax, result, plot, keys, unit, factor)
    ax.set_title(f"{title or ', '.join(names)} — {result.scenario.name}")
    return fig


#: The calculation sheet's simulation plots: title, [(series, label)], display unit, factor
#: (the standard plots but the flows; :data:`PLOTS`).
SHEET_PLOTS = tuple((title, series, unit, factor) for fname, title, series, unit, factor
                    in PLOTS if fname != "flows.png")


def sheet_figures(result: SimulationResult) -> list[tuple[str, str, Any]]:
    """(name, title, figure) of the calculation sheet's simulation plots, drawn as the
    standard plots (limits, events, coinciding series; :func:`draw_time_plot`)."""
    from hydsize.report.figures import new_figure

    figs = []
    for i, (fname, title, series, unit, factor) in enumerate(
            p for p in PLOTS if p[0] != "flows.png"):
        fig = new_figure((FIGSIZE[0], 3.2))
        ax = fig.add_subplot(1, 1, 1)
        draw_time_plot(ax, result, fname.removesuffix(".png"), series, unit, factor)
        ax.set_title(title, fontsize=10)
        fig.tight_layout()
        figs.append((f"simulation-{i + 1}", title, fig))
    return figs
