"""Part selection and catalogues for people: rich tables in engineering units.

:func:`render_selection` prints, per role, the chosen part, the rule, a candidate table with
pass / FAIL / unknown per criterion (value, limit, unit) and the diagnosis;
:func:`render_catalog_list` and :func:`render_part` back ``hydsize catalog list`` / ``show``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rich.console import Console
from rich.table import Table
from rich.text import Text

from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import FIELDS, KV_UNIT, Part
from hydsize.catalog.select import CHECK_OPS, SETTINGS_UNITS, DesignSelection, RoleSelection
from hydsize.checks import Check
from hydsize.requirements import ROLES
from hydsize.units import engineering_unit, to_unit

#: SI unit → engineering display unit of a check value.
DISPLAY_UNITS = {
    "m": "mm", "m**2": "cm**2", "m**3": "cm**3", "m**3/s": "L/min", "Pa": "bar",
    "revolution/s": "rpm", "Hz": "Hz", "kg": "kg", "1": "1", KV_UNIT: KV_UNIT,
    "N/m": "N/mm", "radian": "degree", "V": "V", "W": "kW", "N*m": "N*m",
}

ROLE_TITLES = {
    "cylinder": "Cylinder", "pump": "Pump", "servo_valve": "Servo valve",
    "relief_valve": "Relief valve", "accumulator": "Accumulator",
    "reservoir": "Bootstrap reservoir",
}

#: Fields shown in `catalog list` per role.
LIST_FIELDS = {
    "cylinder": ("bore", "rod", "area", "stroke", "rated_pressure"),
    "pump": ("displacement", "max_speed", "max_flow", "nominal_pressure",
             "suction_pressure_min_abs"),
    "servo_valve": ("rated_flow", "rated_pressure_drop", "flow_coefficient",
                    "natural_frequency"),
    "relief_valve": ("nominal_size", "pressure_stage", "max_flow"),
    "accumulator": ("volume", "precharge_pressure", "max_pressure"),
    "reservoir": ("area_ratio", "max_reservoir_pressure", "mass"),
}


def pretty_unit(unit: str) -> str:
    """A unit in engineering spelling (``m³/(s·√Pa)``, ``cm²``; "" for 1)."""
    return engineering_unit(unit)


def format_value(value: float, si_unit: str, display: str | None = None) -> str:
    """``value`` [si_unit] as text in the engineering unit (4 significant figures)."""
    display = display or DISPLAY_UNITS.get(si_unit, si_unit)
    if display == si_unit:
        v = value
    else:
        v = to_unit(value, si_unit, display)
    if display == KV_UNIT or (v != 0 and (abs(v) < 1e-3 or abs(v) >= 1e6)):
        num = f"{v:.3e}"
    else:
        num = f"{v:.4g}"
    u = pretty_unit(display)
    return f"{num} {u}".rstrip()


def _limit_text(c: Check) -> str:
    if c.limit is None:
        return "?"
    disp = DISPLAY_UNITS.get(c.unit, c.unit)
    if isinstance(c.limit, tuple):
        lo, hi = c.limit
        low = format_value(lo, c.unit, disp)
        if disp != "1":
            low = low.rsplit(" ", 1)[0]  # the unit is printed once, after the upper limit
        return f"{low} … {format_value(hi, c.unit, disp)}"
    return format_value(c.limit, c.unit, disp)


def check_text(c: Check) -> str:
    """``"15.83 cm² ≥ 14.98 cm²"``; ``?`` for what is unknown."""
    value = "?" if c.value is None else format_value(c.value, c.unit)
    op = "in" if isinstance(c.limit, tuple) else CHECK_OPS.get(c.name, "vs")
    return f"{value} {op} {_limit_text(c)}"


def status_text(passed: bool | None) -> Text:
    if passed is True:
        return Text("pass", style="green")
    if passed is False:
        return Text("FAIL", style="bold red")
    return Text("unknown", style="yellow")


def _cell(c: Check | None, shared_limit: bool = False) -> Text:
    """A criterion's cell: value, limit and status — without the limit when the column's
    header states it (``shared_limit``)."""
    if c is None:
        return Text("–", style="dim")
    if shared_limit:
        t = Text(("?" if c.value is None else format_value(c.value, c.unit)) + " ")
    else:
        t = Text(check_text(c) + " ")
    t.append_text(status_text(c.passed))
    return t


def _shared_limit(evals: Sequence[Any], name: str) -> str | None:
    """``"≥ 14.98 cm²"`` when every candidate has criterion ``name`` with the same limit
    (shown once, in the column's header), else None."""
    texts = set()
    for e in evals:
        c = e.check(name)
        if c is None:
            return None
        op = "in" if isinstance(c.limit, tuple) else CHECK_OPS.get(c.name, "vs")
        texts.add(f"{op} {_limit_text(c)}")
    return texts.pop() if len(texts) == 1 else None


#: How much of the selection ``hydsize size`` prints (``--details``).
DETAILS = ("summary", "parts", "full")


def render_role(rs: RoleSelection, console: Console, catalog: Catalog | None = None, *,
                details: str = "full") -> None:
    """One role: chosen part, rule, candidate table, diagnosis.

    ``details="parts"``: the table holds the chosen part only (every candidate when none is
    chosen: they are the evidence of the failure), the others counted; ``"full"``: every
    candidate."""
    title = ROLE_TITLES.get(rs.role, rs.role)
    if rs.chosen is None:
        head = Text(f"{title}: none chosen ", style="bold")
        head.append_text(status_text(False))
    else:
        head = Text(f"{title}: {rs.chosen.label} [{rs.chosen.id}]", style="bold")
        if rs.pinned:
            head.append(" (pinned)" if "pinned" in rs.rule else " (given)")
        head.append(" ")
        e = rs.evaluation
        head.append_text(status_text(e.passed if e else None))
        if catalog is not None and catalog.override_of(rs.chosen.id):
            b, u = catalog.override_of(rs.chosen.id)  # type: ignore[misc]
            head.append(f"  [user part from {u} overrides the bundled one in {b}]",
                        style="magenta")
    console.print(head)
    console.print(Text(f"  rule: {rs.rule}", style="dim"))
    for k, v in rs.settings.items():
        console.print(f"  setting: {k} = {format_value(v, SETTINGS_UNITS.get(k, '1'))}")
    shown = rs.candidates
    if details != "full" and rs.evaluation is not None:
        shown = [rs.evaluation]
    names: list[str] = []
    for e in shown:
        for c in e.checks:
            if c.name not in names:
                names.append(c.name)
    if len(shown) == 1 and details != "full":
        (e,) = shown
        table = Table(show_header=True, header_style="bold")
        table.add_column("criterion")
        table.add_column("value and limit")
        table.add_column("result")
        for c in e.checks:
            table.add_row(c.name, check_text(c), status_text(c.passed))
        console.print(table)
    elif shown:
        table = Table(show_header=True, header_style="bold", pad_edge=False)
        table.add_column("", width=1)
        table.add_column("candidate", min_width=max(len(e.part.id) for e in shown))
        shared = {n: _shared_limit(shown, n) for n in names} if len(shown) > 1 else {}
        for n in names:  # names broken after each "_" so that the columns stay narrow
            name = n.replace("_", "_\n")
            table.add_column(name if shared.get(n) is None else f"{name}\n{shared[n]}")
        table.add_column("result")
        for e in shown:
            mark = "►" if rs.chosen is not None and e.part.id == rs.chosen.id else ""
            row: list[Any] = [mark, f"{e.part.type_code}\n[dim]{e.part.id}[/dim]"]
            row += [_cell(e.check(n), shared.get(n) is not None) for n in names]
            row.append(status_text(e.passed))
            table.add_row(*row)
        console.print(table)
    if shown:
        if len(shown) < len(rs.candidates):
            console.print(Text(f"  {len(rs.candidates) - 1} other candidate"
                               f"{'s' if len(rs.candidates) > 2 else ''} evaluated "
                               "(--details full shows them)", style="dim"))
        # the rule of each criterion as the chosen part's evaluation states it (a rule can
        # cite the part's own data), else as the first candidate's
        first = rs.evaluation or shown[0]
        descs = {c.name: c.description for e in shown for c in e.checks}
        descs |= {c.name: c.description for c in first.checks}
        for n in names:
            console.print(Text(f"  {n}: {descs[n]}", style="dim"))
    if rs.diagnosis:
        console.print(Text("  diagnosis: " + rs.diagnosis.replace("\n", "\n  "), style="red"))


def render_selection(sel: DesignSelection, console: Console,
                     catalog: Catalog | None = None, *,
                     strict_unknown: Sequence[str] = (), details: str = "full") -> None:
    """Print the whole selection: every role, the settings, the notes, the verdict.

    ``strict_unknown``: the unknown criteria that fail under ``--strict`` (empty without it):
    the verdict shown is then FAIL, as the exit status (one verdict, issue 19)."""
    for role in ROLES:
        if role in sel.roles:
            render_role(sel.roles[role], console, catalog, details=details)
            console.print()
    for note in sel.notes:
        console.print(Text(f"note: {note}", style="dim"))
    verdict = Text("selection: ", style="bold")
    ok = sel.passed and not strict_unknown
    verdict.append_text(Text("PASS", style="bold green") if ok
                        else Text("FAIL", style="bold red"))
    failures = sel.failures()
    missing = [r for r in ROLES if r in sel.roles and sel.roles[r].chosen is None]
    if failures or missing:
        verdict.append("  (" + ", ".join(
            [f"{r}.{c.name}" for r, c in failures] + [f"{r}: none" for r in missing]) + ")")
    if strict_unknown:
        verdict.append("  (unknown, a failure under --strict: " + ", ".join(strict_unknown)
                       + ")")
    console.print(verdict)
    from hydsize.catalog.custom import procurement_note

    note = procurement_note({r: rs.chosen for r, rs in sel.roles.items()})
    if note:
        console.print(Text(note, style="bold yellow"))


def _data_text(part: Part, name: str) -> str:
    v = part.data.get(name)
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, str):
        return v
    spec = FIELDS[part.role][name]
    return format_value(v, spec.unit, spec.display)


def render_catalog_list(catalog: Catalog, role: str | None, console: Console) -> None:
    """``hydsize catalog list [ROLE]``: one table per role, key data in engineering units."""
    roles = [role] if role is not None else list(ROLES)
    for r in roles:
        parts = catalog.parts(r)
        table = Table(title=f"{ROLE_TITLES[r]} ({len(parts)})", title_justify="left",
                      header_style="bold")
        # part ids are never cut short, whatever the width (issue 11)
        table.add_column("id", no_wrap=True, min_width=max((len(p.id) for p in parts), default=2))
        table.add_column("manufacturer")
        table.add_column("type code", overflow="fold")
        for f in LIST_FIELDS[r]:
            table.add_column(f)
        table.add_column("origin")
        for p in parts:
            origin = "bundled" if catalog.is_bundled(p) else f"user: {p.origin}"
            if catalog.override_of(p.id):
                origin += " (overrides bundled)"
            table.add_row(p.id, p.manufacturer, p.type_code,
                          *[_data_text(p, f) + ("*" if f in p.derived else "")
                            for f in LIST_FIELDS[r]], origin)
        console.print(table)
    console.print(Text("* derived from other values (see `hydsize catalog show ID`); "
                       "– not given by the sources", style="dim"))


def render_part(part: Part, console: Console, catalog: Catalog | None = None) -> None:
    """``hydsize catalog show ID``: every value with units, its source, derived/assumed marks."""
    console.print(Text(f"{part.label}  [{part.id}]", style="bold"))
    console.print(f"role: {part.role}   series: {part.series}")
    if part.description:
        console.print(part.description)
    console.print(f"source: {part.source}")
    console.print(f"file: {part.origin}")
    if catalog is not None:
        ov = catalog.override_of(part.id)
        if ov:
            console.print(Text(f"user part from {ov[1]} overrides the bundled part in {ov[0]}",
                               style="magenta"))
    table = Table(header_style="bold")
    table.add_column("field")
    table.add_column("as written")
    table.add_column("SI")
    table.add_column("mark")
    table.add_column("source / derivation")
    for name, spec in FIELDS[part.role].items():
        if name not in part.data:
            continue
        v = part.data[name]
        si = f"{v!r} {pretty_unit(spec.unit)}".rstrip() if isinstance(v, float) else ""
        mark = "derived" if name in part.derived else "assumed" if name in part.assumed else ""
        src = part.field_source(name)
        if name in part.assumed:
            src = f"assumed: {part.assumed[name]}"
        written = part.raw.get(name)
        shown = written if isinstance(written, str) else _data_text(part, name)
        table.add_row(name, shown, si, mark, src)
    console.print(table)
    missing = [n for n in FIELDS[part.role] if n not in part.data]
    if missing:
        console.print(Text("not given by the sources (unknown): " + ", ".join(missing),
                           style="dim"))
    if part.notes:
        console.print(Text(f"notes: {part.notes}", style="dim"))
    _render_estimates(part, console)


def _render_estimates(part: Part, console: Console) -> None:
    """The simulation parameters no source gives for ``part``, estimated by a stated rule
    (hydsize.catalog.estimate), with their plausible ranges; and those no rule can give."""
    from hydsize.catalog.estimate import SIM_UNITS, estimate_part
    from hydsize.units import to_unit

    estimates, unavailable = estimate_part(part)
    if estimates:
        table = Table(title="estimated for the simulation (no source gives them)",
                      header_style="bold")
        for col in ("parameter", "estimate", "plausible range", "rule"):
            table.add_column(col)
        for (sec, fld), e in sorted(estimates.items()):
            unit, disp = SIM_UNITS[(sec, fld)]

            def shown(v: float, unit: str = unit, disp: str = disp) -> str:
                return f"{to_unit(v, unit, disp):.4g} {pretty_unit(disp)}"

            table.add_row(f"{sec}.{fld}", shown(e.value),
                          f"{shown(e.low)} … {shown(e.high)}", f"ESTIMATED ({e.rule}): {e.how}")
        console.print(table)
    for (sec, fld), why in sorted(unavailable.items()):
        console.print(Text(f"{sec}.{fld}: not estimated ({why}); a design with this part is "
                           "not simulable until it is given", style="yellow"))

