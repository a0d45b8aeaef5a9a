"""Lines every command prints alike: the criteria left unknown, the catalogue overrides, the
warnings."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rich.console import Console


def render_unknown(unknown: Sequence[str], strict: bool, console: Console) -> None:
    """The criteria whose data is unknown, and whether they fail (``--strict``)."""
    if unknown:
        console.print(f"unknown ({'fail under --strict' if strict else 'not failures'}): "
                      + ", ".join(unknown))


def render_overrides(catalog: Any, console: Console) -> None:
    """One note per user part that overrides a bundled one of the same id."""
    for pid, bundled, user in catalog.overrides:
        console.print(f"note: user part {pid} from {user} overrides the bundled one in {bundled}")


def render_warning(note: str, console: Console) -> None:
    """One ``warning: …`` line (an input hydsize accepts but a user should reconsider,
    :class:`hydsize.errors.InputWarning`)."""
    from rich.markup import escape

    console.print(f"[bold yellow]warning:[/] {escape(note)}", soft_wrap=True)


def render_report_verdict(passed: bool, unknown: Sequence[str], strict: bool,
                          console: Console, *, failed: Sequence[str] = ()) -> None:
    """``hydsize report``'s verdict line: the one verdict it exits by, naming the verdicts
    that fail (``failed``)."""
    console.print("verdict: " + ("PASS" if passed else "FAIL")
                  + (f" ({', '.join(failed)})" if failed and not passed else "")
                  + (" (unknown criteria fail under --strict)" if strict and unknown else ""))
