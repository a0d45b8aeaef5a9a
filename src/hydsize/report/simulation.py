"""Rich summary of a :class:`~hydsize.simulation.SimulationResult` (engineering units)."""

from __future__ import annotations

from rich.console import Console
from rich.table import Table

from hydsize.units import engineering_unit, to_unit

#: metric → (label, display unit); SI units come from the metric itself.
_ROWS = (
    ("settling_time", "settling time (worst step, 2 %)", "s"),
    ("steady_state_error", "steady-state error (worst hold end)", "mm"),
    ("tracking_error_max", "tracking error max", "mm"),
    ("system_pressure_mean", "system pressure mean", "bar"),
    ("system_pressure_min", "system pressure min", "bar"),
    ("system_pressure_max", "system pressure max", "bar"),
    ("reservoir_pressure_mean", "reservoir pressure mean", "bar"),
    ("reservoir_pressure_min", "reservoir pressure min", "bar"),
    ("reservoir_pressure_max", "reservoir pressure max", "bar"),
    ("reservoir_pressure_static", "reservoir pressure static p_S·A_S/A_T", "bar"),
    ("pump_inlet_pressure_min", "pump inlet pressure min (absolute)", "bar"),
    ("pressure_min_abs", "lowest node pressure (absolute)", "bar"),
    ("chamber_pressure_max", "chamber pressure max", "bar"),
    ("accumulator_volume_min", "accumulator fluid min", "L"),
    ("accumulator_volume_max", "accumulator fluid max", "L"),
    ("reservoir_position_min", "reservoir piston min", "mm"),
    ("reservoir_position_max", "reservoir piston max", "mm"),
    ("stroke_margin", "cylinder stroke margin", "mm"),
    ("cylinder_force_max", "cylinder force max", "N"),
    ("relief_flow_mean", "relief flow mean", "L/min"),
    ("pump_flow_mean", "pump delivery mean", "L/min"),
    ("pump_power_mean", "pump hydraulic power mean", "kW"),
    ("volume_balance_residual", "fluid-volume balance residual", "1"),
    # failure metrics (scenario events, docs/simulation.md §10): shown when defined
    ("hold_time_after_pump_loss", "hold time after the pump loss", "s"),
    ("accumulator_empty_time", "accumulator empty after the pump loss", "s"),
    ("fluid_lost", "fluid lost by external leaks", "L"),
    ("pump_inlet_margin_min", "pump inlet margin min (abs − pump minimum)", "bar"),
)
_OPTIONAL = {"hold_time_after_pump_loss", "accumulator_empty_time", "fluid_lost",
             "pump_inlet_margin_min"}


def _fmt(value, si_unit: str, display: str) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if si_unit == "1" or display == si_unit:
        return f"{value:.4g}"
    return f"{to_unit(float(value), si_unit, display):.4g}"


def render_simulation(result, console: Console, strict: bool = False,
                      also_failed: str = "") -> None:
    """Print metrics (bar, L/min, mm, s), checks (pass / FAIL / unknown; a check the scenario
    excludes with its reason), the solver line and the verdict (``strict``: an unknown check
    fails, as the exit status says; ``also_failed``: a reason beyond the checks that fails
    the verdict, e.g. a flip of the assumption ledger under --strict)."""
    sc = result.scenario
    console.print(f"[bold]Simulation[/bold] — scenario [cyan]{sc.name}[/cyan], "
                  f"{sc.duration:g} s, initial state: {result.initial}")
    steps = ", ".join("never" if s is None else f"{s:.3f}" for s in result.settling_times)
    if steps:
        console.print(f"settling time per step \\[s]: {steps}")
    for ev in getattr(sc, "events", ()):
        console.print(f"event: {ev.text}", markup=False)
    t = Table(title="Metrics", show_header=True, header_style="bold")
    t.add_column("quantity")
    t.add_column("value", justify="right")
    t.add_column("unit")
    for key, label, disp in _ROWS:
        m = result.metrics.get(key)
        if m is None or (key in _OPTIONAL and (m.value is None or not sc.events)):
            continue
        t.add_row(label, _fmt(m.value, m.unit, disp), engineering_unit(disp))
    console.print(t)
    c = Table(title="Checks", show_header=True, header_style="bold")
    c.add_column("check")
    c.add_column("value", justify="right")
    c.add_column("limit", justify="right")
    c.add_column("verdict")
    c.add_column("rule")
    disp_of = {"Pa": "bar", "s": "s", "m": "mm", "1": "1"}
    excluded = result.excluded
    for ch in result.checks:
        d = disp_of.get(ch.unit, ch.unit)
        lim = ch.limit
        lim_txt = ("—" if lim is None else
                   " … ".join(_fmt(v, ch.unit, d) for v in lim) if isinstance(lim, tuple)
                   else _fmt(lim, ch.unit, d))
        verdict = ("[green]pass[/green]" if ch.passed is True else
                   "[bold red]FAIL[/bold red]" if ch.passed is False else "[yellow]unknown[/yellow]")
        rule = ch.description
        if ch.name in excluded:
            verdict = "excluded (" + verdict + ")"
            rule = f"NOT JUDGED by scenario {sc.name}: {excluded[ch.name]}. {rule}"
        unit_txt = "" if d == "1" else f" {d}"
        c.add_row(ch.name, _fmt(ch.value, ch.unit, d) + unit_txt,
                  lim_txt + ("" if lim is None else unit_txt), verdict, rule)
    console.print(c)
    _render_relief(result, console)
    s = result.solver
    console.print(f"solver: {s.method}; rtol {s.rtol:g}, atol {s.atol:g} (× state scale), "
                  f"max step {s.max_step:g} s; {s.nsteps} steps ({s.nrejected} rejected), "
                  f"nfev {s.nfev}, njev {s.njev}; wall time {s.wall_time:.3f} s")
    ok = result.verdict(strict) and not also_failed
    overall = "[bold green]PASSED[/bold green]" if ok else "[bold red]FAILED[/bold red]"
    unknown = result.unknown
    why = ("unknown checks fail under --strict: " + ", ".join(unknown) if strict and unknown
           else "unknown checks fail only under --strict" if unknown
           else "no check unknown")
    if also_failed:
        why = f"{also_failed}; {why}"
    console.print(f"verdict: {overall} ({why}"
                  + (f"; scenario {sc.name} excludes " + ", ".join(excluded) if excluded else "")
                  + ")", markup=True)


def _render_relief(result, console: Console) -> None:
    """The relief valve's static p–Q curve (law, flow force, data-sheet fit) in bar, L/min."""
    from hydsize.simulation.relief import relief_characteristic

    if result.parameters is None:
        return
    rc = relief_characteristic(result.parameters)
    slope = rc["slope"]
    slope_txt = "" if slope is None else f", {slope * 1e-5 / 6e4:.3g} bar per L/min"
    console.print(f"relief valve: area law [cyan]{rc['area_law']}[/cyan], flow force "
                  f"{rc['flow_force']}, spring chamber {rc['spring_chamber']}; cracking {rc['cracking_pressure'] / 1e5:.4g} bar, "
                  f"spring {rc['spring_stiffness'] / 1e3:.4g} N/mm{slope_txt}")
    cal = rc["calibration"]
    if cal is not None:
        pts = ", ".join(f"{pt['flow'] * 6e4:.4g} L/min → {pt['pressure'] / 1e5:.4g} bar "
                        f"(model {m / 1e5:.4g} bar, {e * 100:+.2g} %)"
                        for pt, m, e in zip(cal["points"], cal["model_pressures"],
                                            cal["relative_errors"], strict=True))
        console.print(f"  fitted to data-sheet points: {pts}; spring rate "
                      f"{cal['catalogue_spring_stiffness'] / 1e3:.4g} → "
                      f"{cal['spring_stiffness'] / 1e3:.4g} N/mm (effective)"
                      + (f", flow-force coefficient κ {cal['flow_force_coefficient']:.3g}"
                         if "flow_force_coefficient" in cal["fitted"] else ""))
    t = Table(title="Relief valve static characteristic (tank at 0 bar)", show_header=True,
              header_style="bold")
    t.add_column("flow \\[L/min]", justify="right")
    t.add_column("inlet pressure \\[bar], gauge", justify="right")
    for q, pr in zip(rc["curve"]["flow"], rc["curve"]["pressure"], strict=True):
        t.add_row(f"{q * 6e4:.3g}", f"{pr / 1e5:.4g}")
    console.print(t)
