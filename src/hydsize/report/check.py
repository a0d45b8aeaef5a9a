"""``hydsize check`` for people: per role the part, every criterion and the verdict."""

from __future__ import annotations

from collections.abc import Sequence

from rich.console import Console
from rich.table import Table
from rich.text import Text

from hydsize.design_check import CheckReport
from hydsize.report.selection import check_text, status_text
from hydsize.requirements import ROLES


def render_check(report: CheckReport, console: Console, *,
                 strict_unknown: Sequence[str] = (), passed: bool | None = None) -> None:
    """Print every criterion of every part and the verdict: ``passed`` overrides the
    report's own (with a stored verification's result), ``strict_unknown`` the unknown
    criteria that fail under ``--strict`` (one verdict, issue 19)."""
    table = Table(title=f"hydsize check {report.design.file}", title_justify="left")
    # role and part in one column (the part's id under its role) so that the table keeps
    # its columns at 120 characters; part ids are never cut short (issue 11)
    table.add_column("role / part", no_wrap=True,
                     min_width=max((len(p.id) for p in report.design.parts.values()), default=4))
    table.add_column("criterion")
    table.add_column("value vs limit")
    table.add_column("result")
    table.add_column("rule")
    for role in ROLES:
        part = report.selection.roles[role].chosen
        checks = report.checks(role)
        if part is None:
            table.add_row(f"{role}\n–", "part", "", status_text(False), "no part in the design")
            continue
        for i, c in enumerate(checks):
            table.add_row(f"{role}\n{part.id}" if i == 0 else "", c.name,
                          check_text(c) if c.name != "catalogue_data" else "",
                          status_text(c.passed), c.description)
    console.print(table)
    for note in report.selection.notes:
        console.print(Text(f"note: {note}", style="dim"))
    verdict = Text("check: ", style="bold")
    ok = (report.passed if passed is None else passed) and not strict_unknown
    if ok:
        verdict.append("PASS", style="bold green")
    else:
        verdict.append("FAIL", style="bold red")
        failures = [f"{r}.{c.name}" for r, c in report.failures()]
        if failures:
            verdict.append("  (" + ", ".join(failures) + ")")
        if strict_unknown:
            verdict.append("  (unknown, a failure under --strict: " + ", ".join(strict_unknown)
                           + ")")
    console.print(verdict)
