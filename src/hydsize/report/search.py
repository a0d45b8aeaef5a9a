"""Rich output of ``hydsize size --verify`` and ``hydsize check --verify``."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.markup import escape
from rich.table import Table

from hydsize.requirements import ROLES
from hydsize.search.record import Recheck
from hydsize.search.verify import DesignOutcome, SearchResult

_SHORT = {"cylinder": "cyl", "pump": "pump", "servo_valve": "valve", "relief_valve": "relief",
          "accumulator": "acc", "reservoir": "res"}


def _bar(v: float | None) -> str:
    return "—" if v is None or not math.isfinite(v) else f"{v / 1e5:.4g} bar"


def _groups(outcomes: list[DesignOutcome]) -> list[list[DesignOutcome]]:
    """Outcomes grouped by identical simulation, in rank order."""
    groups: list[list[DesignOutcome]] = []
    index: dict[str, int] = {}
    for o in outcomes:
        fp = o.fingerprint or f"#{o.candidate.index}"
        if fp in index:
            groups[index[fp]].append(o)
        else:
            index[fp] = len(groups)
            groups.append([o])
    return groups


def _alternatives(group: list[DesignOutcome]) -> str:
    """The parts by which the other members of a group differ from the first."""
    first = group[0].candidate.ids()
    alts: dict[str, list[str]] = {}
    for o in group[1:]:
        for r, pid in o.candidate.ids().items():
            if pid != first.get(r) and pid not in alts.setdefault(r, []):
                alts[r].append(pid)
    return "; ".join(f"{r} {', '.join(v)}" for r, v in alts.items() if v)


def _parts_cell(o: DesignOutcome, roles: list[str]) -> str:
    ids = o.candidate.ids()
    return "\n".join(f"{_SHORT[r]} {ids[r]}" for r in roles if r in ids)


def _metric(o: DesignOutcome, name: str) -> float | None:
    r = o.results.get("step")
    if r is None or r.status != "ok":
        return None
    return r.metrics.get(name)


def render_search(result: SearchResult, console: Console, show: int = 10) -> None:
    """The verified designs, the failures per verdict, and the nearest designs."""
    verified = result.verified
    console.print(f"[bold]hydsize size --verify[/]: {result.candidates_simulated} candidate "
                  f"designs simulated ({result.simulations} simulations, "
                  f"{result.wall_time:.1f} s), {len(verified)} verified; objective "
                  f"{result.objective}; scenarios {', '.join(result.scenarios)}")
    _explain(result, console)
    console.print("candidates: " + counts_text(result))
    if verified:
        groups = _groups(verified)
        shown = [g[0] for g in groups[:show]]
        common = [r for r in ROLES if len({o.candidate.ids().get(r) for o in shown}) == 1]
        varying = [r for r in ROLES if r not in common]
        console.print("every design below has " + ", ".join(
            f"{r} {shown[0].candidate.ids()[r]}" for r in common))
        t = Table(title="Verified designs (identical simulations on one row)", show_lines=True)
        for col in ("rank", "parts", "K_P", "settling (margin)", "peak reservoir /\nrating",
                    "min pump\ninlet (abs)", "robustness"):
            if col == "parts":
                t.add_column(col, justify="left", min_width=28, overflow="fold")
            else:
                t.add_column(col, justify="right")
        for g in groups[:show]:
            o = g[0]
            ranks = [verified.index(m) + 1 for m in g]
            st = o.settling_time
            rating = o.limits.reservoir_pressure_max if o.limits is not None else None
            rob = o.robustness
            rob_cell = "—" if rob is None else (
                f"{rob.passed}/{rob.runs} robust" if rob.robust
                else f"{rob.passed}/{rob.runs} ({rob.pass_rate:.0%})")
            parts = _parts_cell(o, varying) or "(the common parts)"
            alt = _alternatives(g)
            if alt:
                parts += f"\n(same simulation with {alt})"
            rank_cell = (f"{ranks[0]}–{ranks[-1]}" if len(ranks) > 1 and
                         ranks == list(range(ranks[0], ranks[-1] + 1))
                         else ", ".join(map(str, ranks)))
            t.add_row(rank_cell, escape(parts),
                      f"{o.proportional_gain:.4g} V/m" if o.proportional_gain else "—",
                      _settling_cell(o, result.settling_margin),
                      f"{_bar(_metric(o, 'reservoir_pressure_max'))} / {_bar(rating)}",
                      _bar(_metric(o, "pump_inlet_pressure_min")), rob_cell)
        console.print(t)
        short = [verified.index(g[0]) + 1 for g in groups[:show]
                 if g[0].rule is not None and g[0].settling_margin < result.settling_margin - 1e-9]
        if short:
            console.print(
                f"note: the rank is by the objective alone: rank{'s' if len(short) > 1 else ''}"
                f" {', '.join(map(str, short))} settle{'s' if len(short) == 1 else ''} within "
                f"t_s (the verdict) but miss the asked {result.settling_margin:.0%} margin — "
                "the designed gain reached the bound the search allows it (docs/verify.md §2); "
                "--objective margin ranks by the margin")
        if len(groups) > show:
            console.print(f"… and {len(groups) - show} more (--json lists every design)")
        for g in groups[:show]:
            o = g[0]
            rob = o.robustness
            if rob is not None and not rob.robust:
                w = rob.worst
                worst = (f"settling {_s(w.get('settling_time'))}, peak reservoir "
                         f"{_bar(w.get('reservoir_pressure_max'))}, min pump inlet "
                         f"{_bar(w.get('pump_inlet_pressure_min'))} abs")
                failing = sorted({f for fr in rob.failures for f in fr["failed"]})
                console.print(f"rank {verified.index(o) + 1}: {rob.runs - rob.passed} of "
                              f"{rob.runs} tolerance runs fail ({', '.join(failing)}); "
                              f"worst case {worst}")
    if verified:
        from hydsize.catalog.custom import procurement_note

        note = procurement_note(verified[0].candidate.parts)
        if note:
            console.print(f"[bold yellow]rank 1: {escape(note)}[/]")
    fails = result.failure_counts()
    if fails:
        console.print("designs failed per verdict: " + ", ".join(
            f"{k} {v}" for k, v in fails.items()))
    for role, why in result.unmet_roles.items():
        console.print(f"[bold]no {role} in the catalogues passes its static criteria[/]: "
                      f"{escape(why)}")
    if not verified:
        console.print("[bold red]no design verifies.[/] Nearest designs (identical simulations "
                      "grouped):")
        for i, g in enumerate(_groups(result.outcomes)[:3]):
            o = g[0]
            st = o.settling_time
            console.print(f"{i + 1}. {escape(', '.join(o.candidate.ids().values()))}"
                          + (f" — K_P {o.proportional_gain:.4g} V/m, settling "
                             f"{'never' if st is None else f'{st:.3g} s'}"
                             if o.proportional_gain else ""))
            alt = _alternatives(g)
            if alt:
                console.print(f"   (same simulation with {escape(alt)})")
            for f in o.failures:
                miss = "" if not math.isfinite(f.miss) else f" (by {f.miss:.1%})"
                console.print(f"   fails {escape(f.verdict)}{miss}: {escape(f.fix)}")


def counts_text(result: SearchResult) -> str:
    """The search's counts at each stage (docs/verify.md §3), one line."""
    c = result.counts
    parts = [f"{c.get('combinations', 0)} combinations",
             f"{c.get('evaluated', 0)} evaluated in context",
             f"{c.get('pruned_static', 0)} pruned (a static failure beyond "
             f"{result.near_margin:.0%})",
             f"{c.get('near', 0)} near misses held back",
             f"{c.get('bounded', 0)} bounded (the settling bound above t_s)",
             f"{c.get('simulated', 0)} simulated ({c.get('circuits', 0)} distinct circuits, "
             f"{c.get('shared', 0)} shared)"]
    if c.get("not_simulable"):
        parts.append(f"{c['not_simulable']} not simulable")
    if c.get("dominated"):
        parts.append(f"{c['dominated']} dominated (ranked below the best verified ones by "
                     f"the objective: not simulated)")
    if c.get("capped"):
        parts.append(f"stopped at the cap of simulated designs, {c.get('not_reached', 0)} "
                     "not reached")
    return ", ".join(parts) + " (docs/verify.md §3)"


def render_verify(result: SearchResult, catalog: Any, output: Path | None, written: bool,
                  console: Console, *, passed: bool | None = None,
                  unknown: Sequence[str] = (), strict: bool = False) -> None:
    """``hydsize size --verify``: the search, what was written to ``output`` and the one
    verdict ``passed`` (default: a design verifies; ``unknown`` the best design's unknown
    verdicts, which fail under ``strict``)."""
    from hydsize.report.verdict import render_overrides

    render_overrides(catalog, console)
    render_search(result, console)
    best = result.best
    if written and best is not None:
        console.print(f"{'verified' if best.verified else 'nearest (NOT verified)'} design "
                      f"written to {output}")
    elif output is not None:
        console.print(f"nothing written to {output}: no candidate design could be simulated")
    ok = bool(result.verified) if passed is None else passed
    console.print("verdict: " + ("PASS" if ok else "FAIL")
                  + (" (unknown verdicts fail under --strict: " + ", ".join(unknown) + ")"
                     if strict and unknown and result.verified else ""))


def _explain(result: SearchResult, console: Console) -> None:
    """What the ranking means: the objective, and the settling margin the gains are designed
    for (the verdict itself is the settling time within t_s)."""
    from hydsize.search.objective import OBJECTIVES

    what = OBJECTIVES.get(result.objective, str(result.objective))  # type: ignore[call-overload]
    console.print(f"objective {result.objective}: ranks the verified designs by {what}")
    console.print(f"settling margin {result.settling_margin:.0%}: each design's gain K_P is "
                  f"designed to settle the worst step within (1 − {result.settling_margin:.0%})"
                  "·t_s; a design passes when it settles within t_s, so one whose gain is "
                  "bounded may pass short of the margin (its cell says the target)")


def _settling_cell(o: DesignOutcome, target: float) -> str:
    """Settling time and margin; a designed gain that could not reach the target margin
    (slew-limited, or bounded by cavitation) says so (docs/verify.md §2)."""
    st = o.settling_time
    if st is None:
        return "—"
    short = o.rule is not None and o.settling_margin < target - 1e-9
    return f"{st:.3g} s ({o.settling_margin:.0%}" + (
        f", target {target:.0%})" if short else ")")


def _s(v: float | None) -> str:
    return "never" if v is None or not math.isfinite(v) else f"{v:.3g} s"


def render_recheck(check: Recheck, console: Console) -> None:
    """The result of ``check --verify``."""
    if check.passed:
        console.print(f"verification: PASS — {check.compared} stored verdicts and metrics "
                      "re-simulated, none changed beyond the tolerance")
    else:
        console.print(f"[bold red]verification: FAIL[/] — {len(check.changes)} of "
                      f"{check.compared} stored verdicts and metrics changed:")
        for c in check.changes:
            console.print(f"  {escape(c)}")
