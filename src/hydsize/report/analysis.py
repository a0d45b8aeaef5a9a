"""Rich summary of a linear analysis (engineering units: Hz and rad/s, dB, degrees, s)."""

from __future__ import annotations

import math

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hydsize.analysis.analyze import AnalysisResult


def _num(v: float | None, fmt: str = ".4g") -> str:
    return "—" if v is None or not math.isfinite(v) else format(v, fmt)


def check_value_text(name: str, value: float | None, unit: str) -> str:
    """A check's value in the unit people read (dB, degrees, rad/s)."""
    if value is None:
        return "—"
    if name == "gain_margin":
        return "∞" if math.isinf(value) else f"{20 * math.log10(value):.3g} dB"
    if name == "phase_margin":
        return "∞" if math.isinf(value) else f"{math.degrees(value):.3g}°"
    if unit == "1":
        return f"{value:.3g}"
    return f"{value:.4g} {unit}"


def limit_text(name: str, limit, unit: str) -> str:
    if limit is None:
        return "—"
    if isinstance(limit, tuple):
        return " … ".join(check_value_text(name, v, unit) for v in limit)
    return check_value_text(name, limit, unit)


def render_analysis(r: AnalysisResult, console: Console, strict: bool = False) -> None:
    """Print the equilibrium, the modes, the loop figures, the step metrics and the checks."""
    lin = r.linearization
    eq = lin.equilibrium
    console.print(
        f"[bold]Linear analysis[/bold] at the hold equilibrium: x_ref = "
        f"{lin.reference_position * 1e3:.4g} mm, F_L = {lin.load_force:.4g} N, "
        f"p_S = {eq['p_S'] / 1e5:.4g} bar, p_T = {eq['p_T'] / 1e5:.4g} bar (gauge), "
        f"U_n = {lin.valve_command:.4g} V")
    j = lin.jacobian
    console.print(f"Jacobian: {j.method} (first step {j.first_step:g} × state scale; last two "
                  f"estimates agree to {j.max_relative_change:.2g}, "
                  f"{'converged' if j.converged else 'NOT converged'}); dropped: "
                  + (", ".join(lin.dropped) or "none"))
    t = Table(title="Modes (slowest first)", header_style="bold")
    for col, just in (("mode", "left"), ("f \\[Hz]", "right"), ("ω \\[rad/s]", "right"),
                      ("ζ", "right"), ("states taking part (share)", "left")):
        t.add_column(col, justify=just)  # type: ignore[arg-type]
    for m in r.modes:
        t.add_row(escape(m.name), _num(m.frequency_hz), _num(m.frequency), _num(m.damping, ".3g"),
                  ", ".join(f"{k} {v:.2f}" for k, v in m.states.items()))
    console.print(t)
    mg = r.margins
    console.print(
        f"closed loop: −3 dB bandwidth {_num(r.bandwidth)} rad/s against ω_n = "
        f"{r.omega_n:.4g} rad/s (4.1); DC gain {r.dc_gain:.6g}")
    console.print(
        f"loop opened at the controller output: gain margin "
        f"{'∞' if math.isinf(mg.gain_margin) else f'{mg.gain_margin_db:.3g} dB'}"
        f" (phase crossover {_num(mg.phase_crossover)} rad/s), phase margin "
        f"{_num(mg.phase_margin_deg, '.3g')}° (gain crossover {_num(mg.gain_crossover)} rad/s)")
    s = Table(title=f"Step of {r.step_size * 1e3:.4g} mm (python-control step_info)",
              header_style="bold")
    s.add_column("metric")
    s.add_column("linear", justify="right")
    s.add_column("nonlinear simulation", justify="right")
    s.add_column("unit")
    for key, unit, f in (("RiseTime", "s", 1.0), ("SettlingTime", "s", 1.0),
                         ("Overshoot", "%", 1.0), ("Peak", "mm", 1e3), ("PeakTime", "s", 1.0)):
        lv = r.step_linear.get(key)
        nv = r.step_nonlinear.get(key) if r.step_nonlinear else None
        s.add_row(key, _num(lv * f if lv is not None else None),
                  _num(nv * f if nv is not None else None), unit)
    console.print(s)
    if r.nonlinear_message:
        console.print(escape(r.nonlinear_message))
    c = Table(title="Checks", header_style="bold")
    for col in ("check", "value", "limit", "verdict", "rule"):
        c.add_column(col)
    for ch in r.checks:
        verdict = ("[green]pass[/green]" if ch.passed is True else
                   "[bold red]FAIL[/bold red]" if ch.passed is False else
                   "[yellow]unknown[/yellow]")
        c.add_row(ch.name, check_value_text(ch.name, ch.value, ch.unit),
                  limit_text(ch.name, ch.limit, ch.unit), verdict, escape(ch.description))
    console.print(c)
    unknown = [ch.name for ch in r.checks if ch.passed is None]
    ok = r.passed and not (strict and unknown)  # one verdict with the exit status (issue 19)
    overall = "[bold green]PASSED[/bold green]" if ok else "[bold red]FAILED[/bold red]"
    console.print(f"verdict: {overall} (" + ("unknown checks fail under --strict: "
                                             + ", ".join(unknown) if strict and unknown
                                             else "unknown checks do not fail") + ")")

