"""The sweep summary for people (rich tables, engineering units); its progress bar is
:func:`hydsize.report.progress.sweep_progress`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from rich.console import Console
from rich.table import Table

from hydsize.units import engineering_unit, to_unit

#: SI unit → display unit of the summary table.
DISPLAY = {"Pa": "bar", "m": "mm", "m**3/s": "L/min", "m**3": "cm**3"}
#: Metrics shown in the table (all are in summary.json and --json).
SHOWN = ("settling_time", "steady_state_error", "tracking_error_max", "reservoir_pressure_max",
         "reservoir_pressure_min", "system_pressure_max", "chamber_pressure_max",
         "pump_inlet_pressure_min", "pressure_min_abs", "relief_flow_mean",
         "volume_balance_residual")


def _fmt(v: float | None, unit: str) -> str:
    if v is None:
        return "—"
    disp = DISPLAY.get(unit, unit)
    x = to_unit(v, unit, disp) if disp != unit else v
    return f"{x:.4g}"


#: Fewer solved runs than this and the rank correlations are printed with a warning
#: (hydsize choice: below 10 runs the 5 % critical |ρ| exceeds 0.63, and with n runs a
#: perfect ρ = ±1 arises by chance with probability 2/n!, 1 in 12 for 4 runs).
SPEARMAN_MIN_RUNS = 10


def spearman_critical(n: int) -> float | None:
    """The two-sided 5 % critical |ρ| of Spearman's rank correlation of ``n`` runs (the
    t approximation, t = ρ √((n−2)/(1−ρ²)) with n − 2 degrees of freedom; Zar,
    *Biostatistical Analysis*, 5th ed., 2010, §19.9); None below 4 runs."""
    if n < 4:
        return None
    from scipy import stats

    t = float(stats.t.ppf(0.975, n - 2))
    return t / math.sqrt(n - 2 + t * t)


def spearman_notes(n: int) -> list[str]:
    """What a reader must know about ρ from ``n`` solved runs."""
    crit = spearman_critical(n)
    notes = []
    if n < SPEARMAN_MIN_RUNS:
        notes.append(f"warning: ρ from {n} solved run{'s' if n != 1 else ''} is not "
                     f"reliable (fewer than {SPEARMAN_MIN_RUNS}); with {n} runs ρ = ±1 "
                     f"arises by chance with probability 2/{n}! = "
                     f"{2 / math.factorial(n):.3g}" if n >= 2 else
                     f"warning: ρ needs at least 3 solved runs (here {n})")
    if crit is not None:
        notes.append(f"|ρ| below {crit:.2f} is indistinguishable from chance at the 5 % "
                     f"level with {n} runs")
    return notes


def _idx(v: float | None) -> str:
    return "—" if v is None else f"{v:.2f}"


def render_sweep(summary: Mapping[str, Any], keys: list[str], console: Console) -> None:
    """Runs, pass rate, each key metric against its limit, and what drives it."""
    n, passed = summary["runs"], summary["passed"]
    rate = summary["pass_rate"]
    st = summary["status"]
    failed_runs = {k: v for k, v in st.items() if k != "ok" and v}
    console.print(f"{n} runs: {passed} pass ({100 * rate:.1f} %)" if rate is not None
                  else "0 runs")
    if failed_runs:
        console.print("runs that did not solve: " + ", ".join(f"{v} {k}"
                                                              for k, v in failed_runs.items()))
    checks = summary["checks"]
    if checks:
        console.print("verdicts failing: " + (", ".join(
            f"{name} {c['failed']}" for name, c in checks.items() if c["failed"]) or "none"))
    t = Table(title="metrics over the solved runs (gauge unless absolute)")
    for col in ("metric", "unit", "min", "median", "p95", "max", "limit", "within"):
        t.add_column(col, justify="left" if col in ("metric", "unit") else "right")
    for name in SHOWN:
        m = summary["metrics"].get(name)
        if m is None:
            continue
        unit = m["unit"]
        lim = m.get("limit")
        within = m.get("within_limit")
        t.add_row(name, engineering_unit(DISPLAY.get(unit, unit)) + (" abs" if name.endswith(("_abs", "inlet_pressure_min")) else ""),
                  *(_fmt(m[k], unit) for k in ("min", "median", "p95", "max")),
                  ("≤ " if m.get("limit_kind") == "max" else "≥ ") + _fmt(lim, unit)
                  if lim is not None else "—",
                  f"{100 * within:.0f} %" if within is not None else "—")
    console.print(t)
    sens = summary["sensitivity"]
    s = Table(title=("Sobol' total indices S_T (first-order S_1)" if sens["method"] == "sobol"
                     else "Spearman rank correlation ρ") + " of each metric with each parameter")
    s.add_column("metric")
    for k in keys:
        s.add_column(k.removeprefix("simulation."), justify="right")
    for name, row in sens["rank_correlation"].items():
        if sens["method"] == "sobol":
            idx = sens["sobol"][name]["indices"]
            cells = [f"{_idx(idx[k]['ST'])} ({_idx(idx[k]['S1'])})" for k in keys]
        else:
            cells = ["—" if row[k] is None else f"{row[k]:+.2f}" for k in keys]
        s.add_row(name, *cells)
    console.print(s)
    if sens["method"] != "sobol":
        for note in spearman_notes(int(st.get("ok", n))):
            console.print(note, style="yellow" if note.startswith("warning") else None)
