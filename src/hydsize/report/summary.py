"""The plain-language summary that ends ``hydsize size`` (issue 20): what was found and what
to do next, derived from the result alone (no text written for one example).

* which roles pass (their parts), and which only on data no catalogue gives (unknown);
* which parts hydsize designed to specification (``selection[role]["custom"]`` of
  ``--json``): not catalogue parts, procured to their stated specification;
* which role fails which criterion, with the one-line fix (the role's own ``fixes``: the
  closest candidate's when no part meets it);
* the verdict and its exit status, and the command that closes the loop.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.text import Text

from hydsize.catalog.select import DesignSelection, RoleSelection
from hydsize.report.selection import format_value
from hydsize.requirements import ROLES


def _role_name(role: str) -> str:
    return role.replace("_", " ")


def _closest(rs: RoleSelection, name: str) -> tuple[str, str] | None:
    """(candidate id, fix) of the candidate closest to meeting criterion ``name``, among
    those that fail it (the selection's own measure of closeness)."""
    from hydsize.catalog.select.choose import _shortfall

    failing = [(e, e.check(name)) for e in rs.candidates]
    failing = [(e, c) for e, c in failing if c is not None and c.passed is False]
    if not failing:
        return None
    e, _c = min(failing, key=lambda ec: _shortfall(ec[1]))  # type: ignore[arg-type]
    return e.part.id, e.fixes.get(name, "")


def _failing_criteria(rs: RoleSelection) -> list[tuple[str, str]]:
    """(criterion, fix) of what makes the role fail: the chosen part's failed criteria, or,
    when no part is chosen, the criteria every candidate fails (else each one's first)."""
    e = rs.evaluation
    if e is not None:
        return [(c.name, e.fixes.get(c.name, c.description)) for c in e.failed]
    names: list[str] = []
    for ev in rs.candidates:
        names += [c.name for c in ev.failed if c.name not in names]
    common = [n for n in names if all(
        (c := ev.check(n)) is not None and c.passed is False for ev in rs.candidates)]
    out = []
    for n in common or names[:1]:
        found = _closest(rs, n)
        if found is not None:
            pid, fix = found
            out.append((n, f"{fix} (closest: {pid})" if fix else f"closest: {pid}"))
    return out


def _custom_text(role_json: Mapping[str, Any]) -> str:
    """What a part designed to specification is, from ``selection[role]`` of ``--json``."""
    spec = role_json.get("specification")
    parts = [str(role_json.get("id") or "")]
    if isinstance(spec, Mapping) and spec:
        values = spec.get("values")
        values = values if isinstance(values, Mapping) else {
            k: v for k, v in spec.items() if k != "standard"}
        keys = [k for k in _SPEC_SHOWN if k in values] or list(values)[:4]
        shown = [f"{k} {_spec_value(values[k])}" for k in keys]
        standard = f"{spec['standard']}: " if spec.get("standard") else ""
        parts.append("specification " + standard + ", ".join(shown)
                     + (f", … ({len(values)} values: --json, the report's sheet)"
                        if len(values) > len(keys) else ""))
    reason = role_json.get("custom_reason")
    if reason:
        parts.append(str(reason))
    return "; ".join(p for p in parts if p)


#: The specification values the summary names, where a part has them (the rest: --json and
#: the report's specification sheet): a reservoir's and an accumulator's defining figures.
_SPEC_SHOWN = ("area_ratio", "high_pressure_bore", "low_pressure_bore", "stroke",
               "low_pressure_rated_pressure", "gas_volume", "precharge_pressure",
               "rated_pressure")
_QUANTITY = re.compile(r"^\s*([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?)\s+(\S.*)$")


def _spec_value(entry: Any) -> str:
    """One specification value as shown: its ``value`` (4 significant digits, engineering
    unit spelling) without its rule."""
    value = entry.get("value") if isinstance(entry, Mapping) else entry
    if isinstance(value, float):
        return f"{value:.4g}"
    text = str(value)
    match = _QUANTITY.match(text)
    if match:  # already in its display unit: formatted as every table formats a value
        return format_value(float(match.group(1)), match.group(2), match.group(2))
    return text


def _example_name(source: str) -> str | None:
    if source.startswith("<example ") and source.endswith(">"):
        return source[len("<example "):-1]
    return None


def summary_lines(selection: DesignSelection, *, source: str, output: Path | None,
                  unknown: Sequence[str], strict: bool, accepted: bool) -> list[Text]:
    """The summary's lines (rich Text), from the selection and the verdict."""
    roles = [r for r in ROLES if r in selection.roles]
    docs = selection.to_json()
    passing, failing, custom = [], [], []
    for role in roles:
        rs = selection.roles[role]
        js = docs.get(role, {})
        if js.get("custom"):
            custom.append((role, _custom_text(js)))
        if rs.passed:
            passing.append(f"{_role_name(role)} ({rs.chosen.id if rs.chosen else '?'})")
        else:
            failing.append((role, rs))
    lines = [Text("Summary", style="bold")]
    if passing:
        lines.append(Text(f"  passes: {', '.join(passing)}"))
    for role, text in custom:
        lines.append(Text(f"  designed to specification, not a catalogue part: "
                          f"{_role_name(role)} — {text}; procure it to that specification",
                          style="magenta"))
    for role, rs in failing:
        why = _failing_criteria(rs)
        what = "no part meets" if rs.chosen is None else f"{rs.chosen.id} fails"
        if not why:
            lines.append(Text(f"  fails: {_role_name(role)} — "
                              + ("no part chosen" if rs.chosen is None else what),
                              style="red"))
        for name, fix in why:
            lines.append(Text(f"  fails: {_role_name(role)} — {what} {name}; fix: {fix}",
                              style="red"))
    if unknown:
        lines.append(Text(
            f"  unknown: {len(unknown)} criteria have no catalogue data "
            + ("(failures under --strict)" if strict else "(not failures; --strict counts "
               "them)") + ": " + ", ".join(unknown), style="yellow"))
    lines.append(Text("  verdict: " + ("PASS (exit 0)" if accepted else "FAIL (exit 1)"),
                      style="bold green" if accepted else "bold red"))
    example = _example_name(source)
    req = "req.toml" if example else source
    design = str(output) if output is not None else "design.toml"
    if accepted:
        start = f"hydsize example {example} -o req.toml; " if example else ""
        nxt = (f"{start}hydsize size {req} -o {design}" if output is None else "")
        steps = [s for s in (nxt, f"hydsize check {design}",
                             f"hydsize simulate {design} (verify it in time)") if s]
        lines.append(Text("  next: " + ", then ".join(steps)))
    else:
        start = (f"hydsize example {example} -o req.toml, edit it to apply a fix"
                 if example else f"edit {source} to apply a fix")
        lines.append(Text(
            f"  next: {start} (or give a part that meets it: --catalog FILE, "
            f"docs/catalogs.md), then hydsize size {req} -o {design} and hydsize check "
            f"{design}"))
    return lines


def render_size_summary(selection: DesignSelection, console: Console, *, source: str,
                        output: Path | None, unknown: Sequence[str], strict: bool,
                        accepted: bool) -> None:
    """Print :func:`summary_lines` after a blank line."""
    console.print()
    for line in summary_lines(selection, source=source, output=output, unknown=unknown,
                              strict=strict, accepted=accepted):
        console.print(line)

