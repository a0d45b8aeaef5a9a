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


def standard_figures(result: SimulationResult) -> list[tuple[str, Any]]:
    """(file name, figure) of every standard plot, then the relief characteristic when the
    result carries its parameters."""
    from hydsize.report.figures import new_figure

    figures = []
    t = result.time
    for fname, title, series, unit, factor in PLOTS:
        fig = new_figure((8, 4))
        ax = fig.add_subplot(1, 1, 1)
        for key, label in series:
            ax.plot(t, _series(result, key) * factor, label=label, lw=1.0)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"[{unit}]")
        ax.set_title(f"{title} — {result.scenario.name}")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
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
    fig = new_figure((8, 4))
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
        from matplotlib.figure import Figure

        fig = Figure(figsize=(8, 4), dpi=100)
        ax = fig.add_subplot(1, 1, 1)
    else:
        fig = ax.figure
    t = result.time
    for name, label in lines:
        y = result.state(name) if name in result.state_names() else result.signal(name)
        ax.plot(t, y * factor, label=label, lw=1.0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"[{unit}]")
    ax.set_title(f"{title or ', '.join(names)} — {result.scenario.name}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return fig


#: The calculation sheet's simulation plots: title, [(series, label)], display unit, factor.
SHEET_PLOTS = (
    ("Cylinder position and reference", [("signal:x_ref", "reference x_ref"),
                                         ("state:x_c", "position x_c")], "mm", 1e3),
    ("System pressure (gauge)", [("state:p_S", "system p_S"),
                                 ("signal:p_gas", "accumulator gas")], "bar", 1e-5),
    ("Reservoir and pump inlet pressure (gauge)", [("state:p_T", "reservoir p_T"),
                                                   ("state:p_in", "pump inlet p_in")],
     "bar", 1e-5),
    ("Cylinder chamber pressures (gauge)", [("state:p_A", "p_A"), ("state:p_B", "p_B")],
     "bar", 1e-5),
    ("Servo-valve command and spool signal", [("signal:U_n", "command U_n"),
                                              ("state:U_c", "spool U_c")], "V", 1.0),
    ("Bootstrap reservoir piston position", [("state:x_R", "x_R")], "mm", 1e3),
)


def sheet_figures(result: SimulationResult) -> list[tuple[str, str, Any]]:
    """(name, title, figure) of the calculation sheet's simulation plots."""
    from hydsize.report.figures import new_figure

    figs = []
    for i, (title, series, unit, factor) in enumerate(SHEET_PLOTS):
        fig = new_figure((8, 3.2))
        ax = fig.add_subplot(1, 1, 1)
        for key, label in series:
            ax.plot(result.time, _series(result, key) * factor, lw=1.0, label=label)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"[{unit}]")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        fig.tight_layout()
        figs.append((f"simulation-{i + 1}", title, fig))
    return figs
