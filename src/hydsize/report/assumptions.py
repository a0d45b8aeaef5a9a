"""The assumption ledger as a table (``hydsize simulate --assumptions``, ``check --verify``).

Display units from the parameter table (docs/simulation.md §4): each assumed parameter with
its nominal value, range and reason, then each verdict: robust, or which assumption flips it
and where.
"""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hydsize.assumptions import COMBINATION, LedgerResult
from hydsize.simulation.parameters import parameter_fields
from hydsize.units import to_unit


def _display(key: str) -> tuple[str, str]:
    """(SI unit, display unit) of ``simulation.<section>.<field>``."""
    _, sec, fld = key.split(".", 2)
    for s, f, unit, disp, *_ in parameter_fields():
        if (s, f) == (sec, fld):
            return unit, disp
    return "", ""  # pragma: no cover - every ledger key is a parameter


def value_text(key: str, value: float | None) -> str:
    """``value`` [SI] of parameter ``key`` in its display unit, e.g. "0.05" or "1.5 mm"."""
    if value is None:
        return "—"
    unit, disp = _display(key)
    if disp in ("1", "") or unit in ("1", ""):
        return f"{value:.4g}"
    return f"{to_unit(value, unit, disp):.4g} {disp}"


def render_assumptions(ledger: LedgerResult, console: Console) -> None:
    """Print the ledger: the assumptions, then each verdict robust or flipped (and where)."""
    if not ledger.assumptions:
        console.print("assumptions: the design has no assumed parameter (no [assumptions] "
                      "table): nothing to run")
        return
    t = Table(title="Assumptions (plausible ranges)", header_style="bold")
    for col in ("parameter", "nominal", "range", "reason"):
        t.add_column(col)
    for a in ledger.assumptions:
        t.add_row(a.key, value_text(a.key, a.nominal),
                  f"{value_text(a.key, a.low)} … {value_text(a.key, a.high)}", escape(a.reason))
    console.print(t)
    if ledger.nominal is not None and not ledger.nominal.ok:
        console.print(f"[red]the nominal run did not solve:[/] {escape(ledger.nominal.message)}")
        return
    v = Table(title=f"What the verdicts rest on ({ledger.runs} runs)", header_style="bold")
    for col in ("verdict", "nominal", "across every range", "flipped by", "at"):
        v.add_column(col)
    for name, info in ledger.verdicts().items():
        nom = "pass" if info["nominal"] else "FAIL"
        if info["robust"]:
            v.add_row(name, nom, "[green]robust[/]", "", "")
            continue
        for i, f in enumerate(info["flips"]):
            at = ("—" if f["flips_at"] is None else value_text(f["parameter"], f["flips_at"]))
            who = (escape(f["note"]) if f["parameter"] == COMBINATION else f["parameter"])
            v.add_row(name if i == 0 else "", nom if i == 0 else "",
                      "[red]flips[/]" if i == 0 else "", who, at)
    console.print(v)
    console.print("assumptions: " + ("[green]every verdict robust[/]" if ledger.robust else
                                     f"[red]{len(ledger.flips)} flip(s)[/] (a failure under "
                                     "--strict)"))


def assumptions_section(ledger: LedgerResult | None, message: str = "") -> Any:
    """The calculation sheet's section "What the verdicts rest on" (report/html.py)."""
    from hydsize.report.html import Section, Table

    sec = Section("assumptions", "What the verdicts rest on: the assumption ledger")
    if ledger is None or not ledger.assumptions:
        sec.paragraphs.append(message or "The design stores no assumed parameter "
                                         "([assumptions]): nothing to run.")
        return sec
    sec.paragraphs.append(
        "Every assumed or estimated parameter at each end of its plausible range, one at a "
        "time, and each verdict's adverse combination (all assumptions at the end that moves "
        f"its metric towards flipping), on the step train: {ledger.runs} runs "
        "(docs/simulation.md, \"What the verdicts rest on\").")
    sec.tables.append(Table(["parameter", "nominal", "range", "reason"], [
        [a.key, value_text(a.key, a.nominal),
         f"{value_text(a.key, a.low)} … {value_text(a.key, a.high)}", a.reason]
        for a in ledger.assumptions], caption="Assumptions"))
    rows = []
    for name, info in ledger.verdicts().items():
        if info["robust"]:
            rows.append([name, "pass" if info["nominal"] else "FAIL", "robust", "", ""])
        for f in info["flips"]:
            rows.append([name, "pass" if info["nominal"] else "FAIL", "flips",
                         f["note"] if f["parameter"] == COMBINATION else f["parameter"],
                         "—" if f["flips_at"] is None
                         else value_text(f["parameter"], f["flips_at"])])
    sec.tables.append(Table(["verdict", "nominal", "across every range", "flipped by", "at"],
                            rows, caption="Verdicts", status_column=1))
    return sec
