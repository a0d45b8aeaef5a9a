"""Progress bars on a terminal (rich), as observers the jobs call: they change nothing.

Each function is a context manager yielding the callbacks a job takes; the bar is gone
when the job ends (``transient``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    Task,
    TextColumn,
    TimeRemainingColumn,
)
from rich.text import Text


@contextmanager
def simulation_progress(console: Console, name: str) -> Iterator[Callable[[float], None]]:
    """``progress(fraction)`` of one simulation (0 … 1)."""
    with Progress(console=console, transient=True) as bar:
        task = bar.add_task(f"simulating {name}", total=1.0)
        yield lambda f: bar.update(task, completed=f)


@contextmanager
def search_progress(console: Console
                    ) -> Iterator[tuple[Callable[[Any], None], Callable[[str], None]]]:
    """``(on_result, on_stage)`` of the design search: simulations done and passed."""
    with Progress(console=console, transient=True) as bar:
        task = bar.add_task("searching", total=None)
        n = [0, 0]
        where = ["searching"]  # a stage's name; the count is of simulations, not designs

        def on_result(res: Any) -> None:
            n[0] += 1
            n[1] += res.status == "ok" and res.passed is not False
            bar.update(task, completed=n[0], description=(
                f"{where[0]}: {n[0]} simulations run, {n[1]} passed"))

        def on_stage(s: str) -> None:
            where[0] = s
            bar.update(task, description=f"{s}: {n[0]} simulations run, {n[1]} passed")

        yield on_result, on_stage


class _Rate(ProgressColumn):
    def render(self, task: Task) -> Text:
        speed = task.finished_speed or task.speed
        return Text("… runs/s" if speed is None else f"{speed:.1f} runs/s")


class _Failing(ProgressColumn):
    def render(self, task: Task) -> Text:
        n = int(task.fields.get("failing", 0))
        return Text(f"{n} failing", style="red" if n else "")


def progress_bar(console: Console) -> Progress:
    """Runs done / total, runs failing (a verdict or the run), runs/s and ETA."""
    return Progress(TextColumn("sweep"), BarColumn(), MofNCompleteColumn(), _Failing(),
                    _Rate(), TimeRemainingColumn(), console=console, transient=True)


@contextmanager
def sweep_progress(console: Console
                   ) -> Iterator[tuple[Callable[[list[Any], int], None],
                                       Callable[[Any], None]]]:
    """``(on_start, on_result)`` of a sweep: runs done, runs failing, runs/s, ETA."""
    with progress_bar(console) as bar:
        task = bar.add_task("sweep", total=None, failing=0)
        failing = [0]

        def on_start(kept: list[Any], total: int) -> None:
            failing[0] = sum(r.passed is not True for r in kept)
            bar.update(task, total=total, completed=len(kept), failing=failing[0])

        def on_result(r: Any) -> None:
            failing[0] += r.passed is not True
            bar.update(task, advance=1, failing=failing[0])

        yield on_start, on_result
