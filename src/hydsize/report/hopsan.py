"""Rich summary of a Hopsan export (:class:`~hydsize.export.hopsan.HopsanExport`) and its
warnings."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hydsize.export.hopsan import LIBRARY, NO_EQUIVALENT, HopsanExport


def _number(value: float) -> str:
    return "" if value == 0.0 else f"{value:.6g}"


def render_hopsan_export(exported: HopsanExport, path: Path | str, console: Console) -> None:
    """Print what was written, the variable mapping and every difference from hydsize's
    model (the no-equivalent ones marked)."""
    sc = exported.scenario
    hold = exported.hold
    console.print(f"[bold]Hopsan model[/bold] {escape(str(path))}: {len(exported.components)} "
                  f"components of {LIBRARY}, {len(exported.connections)} connections; "
                  f"scenario [cyan]{escape(sc.name)}[/cyan], {exported.duration:g} s at a "
                  f"fixed step of {exported.timestep * 1e6:g} µs, {exported.log_samples} "
                  "logged samples", soft_wrap=True)
    console.print(f"start values: the pressurised hold of hydsize simulate --initial "
                  f"{exported.initial} (p_S = {hold['p_S'] / 1e5:.4g} bar, p_T = "
                  f"{hold['p_T'] / 1e5:.4g} bar, x_R = {hold['x_R'] * 1e3:.4g} mm); pressures "
                  "gauge", soft_wrap=True)
    table = Table(title="hydsize variable = scale × Hopsan variable + offset (SI)")
    for col in ("hydsize", "unit", "Hopsan variable", "scale", "offset", "note"):
        table.add_column(col)
    for m in exported.mapping:
        table.add_row(m.variable, m.unit, m.hopsan, "" if m.scale == 1.0 else f"{m.scale:.6g}",
                      _number(m.offset), m.note)
    console.print(table)
    console.print("[bold]Differences from hydsize's model[/bold] (also in the model's "
                  "description):")
    for i, d in enumerate(exported.differences, start=1):
        mark = "[bold yellow]no Hopsan equivalent[/] " if d.kind == NO_EQUIVALENT else ""
        console.print(f"{i:2d}. {mark}[bold]{escape(d.part)}[/bold]: hydsize "
                      f"{escape(d.hydsize)}; Hopsan {escape(d.hopsan)}", soft_wrap=True)
    console.print(f"run it: hopsancli -m {escape(str(path))} -s hmf --resultsCSVSort cols "
                  "--resultsFullCSV results.csv (docs/export.md)", soft_wrap=True)


def render_no_equivalent(exported: HopsanExport, console: Console) -> None:
    """One warning line per part with no Hopsan equivalent (stderr on the command line)."""
    for d in exported.no_equivalent:
        console.print(f"[bold yellow]warning:[/] {escape(d.part)} has no Hopsan "
                      f"equivalent: hydsize {escape(d.hydsize)}; the model uses "
                      f"{escape(d.hopsan)} (--strict makes this an error)", soft_wrap=True)
