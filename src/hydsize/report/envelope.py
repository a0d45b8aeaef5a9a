"""Terminal table of ``hydsize simulate --envelope``: every verdict at every corner."""

from __future__ import annotations

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hydsize.envelope import EnvelopeResult

#: Metrics shown above the verdicts: (metric, row header, SI → display factor).
SHOWN = (
    ("settling_time", "t_s \\[s]", 1.0),
    ("pump_inlet_pressure_min", "pump inlet min \\[bar abs]", 1e-5),
    ("reservoir_pressure_max", "reservoir max \\[bar]", 1e-5),
)


def _verdict(v: bool | None) -> str:
    return "[green]pass[/]" if v is True else "[red]FAIL[/]" if v is False else "?"


def render_envelope(result: EnvelopeResult, console: Console, strict: bool = False) -> None:
    """One column per corner (altitude, fluid temperature); rows: key metrics, then every
    verdict (pass / FAIL / ? unknown limit); the overall verdict as the exit status gives it
    (``strict``: an unknown verdict fails)."""
    names: list[str] = []
    for r in result.results:
        names += [n for n in r.checks if n not in names]
    t = Table(title="environment envelope: every verdict at every corner")
    t.add_column("corner")
    for c in result.corners:
        temp = ("design fluid" if c.fluid_temperature is None
                else f"{c.fluid_temperature - 273.15:g} °C")
        t.add_column(f"{c.altitude:g} m\n{temp}", justify="right")
    for metric, head, f in SHOWN:
        cells = []
        for r in result.results:
            v = r.metrics.get(metric) if r.ok else None
            cells.append("–" if v is None else f"{v * f:.4g}")
        t.add_row(head, *cells)
    for n in names:
        t.add_row(n, *[_verdict(r.checks.get(n)) if r.ok else f"[red]{escape(r.status)}[/]"
                       for r in result.results])
    console.print(t)
    for c, r in zip(result.corners, result.results, strict=True):
        if not r.ok:
            console.print(f"[red]{c.altitude:g} m: {escape(r.status)}[/] {escape(r.message)}")
    if result.verdict(strict):
        console.print("[green]every corner passes[/]")
    elif result.passed:
        console.print("[red]FAIL: a verdict is unknown at a corner (a failure under --strict)[/]")
    else:
        console.print("[red]a verdict fails (or a corner did not run) in the envelope[/]")
