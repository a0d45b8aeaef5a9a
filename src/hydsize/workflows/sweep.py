"""Many simulations of a design with parameters varied (``hydsize sweep``; docs/sweep.md).

:func:`sweep` reads the spec, plans the runs (:func:`hydsize.sweep.plan_sweep`: every bad
input is found before anything is written) and :func:`run_sweep` runs them on the batch
engine into the results folder: ``sweep.json`` (the plan), ``runs.csv`` streamed row by row
(:mod:`hydsize.io.runs`), resumed after Ctrl-C without redoing finished runs, then the
sorted table, ``runs.parquet`` (with pyarrow), ``summary.json`` and the plots.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError

if TYPE_CHECKING:
    from hydsize.batch import RunResult
    from hydsize.io.design_file import LoadedDesign
    from hydsize.io.runs import Columns
    from hydsize.sweep.plan import SweepOutcome, SweepPlan

PLAN_JSON = "sweep.json"
SUMMARY_JSON = "summary.json"


@dataclass(frozen=True)
class SweepOptions:
    """Options of :func:`sweep` (checked when made).

    Attributes
    ----------
    spec : Path, optional
        A sweep spec file (docs/sweep.md §1).
    vary : tuple of str
        Varied parameters in the short form (``KEY=LOW..HIGH[:STEPS]``, ``KEY=A,B,C``,
        ``KEY=xLOW..xHIGH``, ``KEY=NOMINAL+-TOL``); each replaces the spec's entry for the
        same key.  A spec, ``vary`` or both.
    jobs : int, optional
        Local worker processes (default: every core; 1 runs in this process).
    scheduler : str, optional
        A Dask scheduler's address ``tcp://HOST:PORT``.
    out : Path, optional
        The results folder, new (default ``SPEC-sweep`` or ``sweep``).
    resume : bool
        Continue the interrupted sweep in ``out`` without redoing its finished runs.
    plots : bool
        Write the PNG plots.
    """

    spec: Path | None = None
    vary: tuple[str, ...] = ()
    jobs: int | None = None
    scheduler: str | None = None
    out: Path | None = None
    resume: bool = False
    plots: bool = True
    force: bool = False  #: replace an existing ``out`` folder (else refused; not with resume)

    def __post_init__(self) -> None:
        if isinstance(self.spec, (str, PathLike)):
            object.__setattr__(self, "spec", Path(self.spec))
        if isinstance(self.out, (str, PathLike)):
            object.__setattr__(self, "out", Path(self.out))
        object.__setattr__(self, "vary", tuple(self.vary))
        if self.spec is None and not self.vary:
            raise InputError("give a sweep spec file or `vary`", key="spec",
                             expected="a spec file (docs/sweep.md), or `vary` "
                                      "KEY=LOW..HIGH:STEPS")

    @property
    def out_dir(self) -> Path:
        """The results folder: ``out``, or ``SPEC-sweep`` beside the spec's name, or ``sweep``."""
        if self.out is not None:
            return self.out
        return Path(f"{self.spec.stem}-sweep" if self.spec is not None else "sweep")


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C: the finished runs are in ``out_dir/runs.csv``; ``resume`` continues."""

    def __init__(self, done: int, total: int, out_dir: Path) -> None:
        from hydsize.io.runs import RUNS_CSV

        super().__init__(f"interrupted after {done} of {total} runs; the finished runs are in "
                         f"{out_dir / RUNS_CSV}; continue with `resume`")
        self.done, self.total, self.out_dir = done, total, out_dir


@dataclass(frozen=True, eq=False)
class SweepResult:
    """A finished sweep: its plan, its runs and summary, the files written."""

    design: LoadedDesign
    plan: SweepPlan
    outcome: SweepOutcome
    options: SweepOptions = field(default_factory=SweepOptions)
    #: What the plan warned about (:class:`hydsize.errors.InputWarning`: a Sobol' sample
    #: count that is not a power of two), as messages.
    warnings: tuple[str, ...] = ()

    @property
    def passed(self) -> bool:
        """Every run solved and passed (a run without a verdict counts as failing)."""
        return all(r.passed is True for r in self.outcome.results)

    @property
    def accepted(self) -> bool:
        return self.passed

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize sweep --json`` prints."""
        o = self.outcome
        return o.summary | {
            "results_file": str(o.out_dir / "runs.csv"), "design": self.design.file,
            "spec": self.plan.spec.describe(), "resumed": o.resumed,
            "warnings": list(self.warnings), "outputs": [str(p) for p in o.files]}


def plan(design: LoadedDesign, options: SweepOptions, *,
         on_warning: Callable[[str], None] | None = None) -> SweepPlan:
    """The spec read, the ``vary`` entries merged, every run planned (nothing runs).

    What the plan warns about (:class:`hydsize.errors.InputWarning`) is handed to
    ``on_warning`` as a message when it is given, else issued with :func:`warnings.warn`.
    """
    import warnings

    from hydsize.design import verification_limits
    from hydsize.errors import InputWarning
    from hydsize.io.requirements_file import read_toml
    from hydsize.sweep import SweepSpec, merge_vary, parse_spec, plan_sweep, spec_scenario

    spec = (parse_spec(read_toml(options.spec), file=str(options.spec))
            if options.spec is not None else SweepSpec())
    spec = merge_vary(spec, options.vary)
    limits = verification_limits(design.requirements, design.parts)
    sc = spec_scenario(spec, design.requirements.max_step)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", InputWarning)
        the_plan = plan_sweep(spec, design.circuit(), sc, limits, design.file)
    for w in caught:
        if on_warning is not None and issubclass(w.category, InputWarning):
            on_warning(str(w.message))
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    return the_plan


def sweep(design: LoadedDesign, options: SweepOptions, *,
          on_start: Callable[[list[RunResult], int], None] | None = None,
          on_result: Callable[[RunResult], None] | None = None,
          on_warning: Callable[[str], None] | None = None) -> SweepResult:
    """Plan and run a sweep of ``design`` into ``options.out_dir``.

    ``on_start(kept_rows, total)`` is called once before the runs start (``kept_rows``: the
    rows a resumed sweep keeps), ``on_result`` with each new row, ``on_warning`` with what
    the plan warns about (:func:`plan`; the result's ``warnings`` lists it too).

    Raises
    ------
    InputError
        A bad spec, ``vary`` entry or design; a results folder that exists (or, to
        resume, is not a sweep's, or holds a different sweep) — nothing written.
    SweepInterrupted
        Ctrl-C: every finished run is in ``runs.csv``.
    """
    from hydsize.batch import make_executor, stop_executor

    notes: list[str] = []

    def warned(message: str) -> None:
        notes.append(message)
        if on_warning is not None:
            on_warning(message)

    the_plan = plan(design, options, on_warning=warned)
    if on_warning is None:
        import warnings

        from hydsize.errors import InputWarning

        for note in notes:
            warnings.warn(note, InputWarning, stacklevel=2)
    out_dir = options.out_dir
    check_out_dir(out_dir, options.resume, force=options.force)
    executor = make_executor(options.jobs, options.scheduler)
    interrupted = False
    try:
        outcome = run_sweep(the_plan, out_dir, executor=executor, resume=options.resume,
                            plots=options.plots, on_start=on_start, on_result=on_result,
                            force=options.force)
    except SweepInterrupted:
        interrupted = True
        stop_executor(executor)
        raise
    finally:
        if not interrupted:
            executor.shutdown(wait=False, cancel_futures=True)
    return SweepResult(design, the_plan, outcome, options, tuple(notes))


def check_out_dir(out_dir: Path, resume: bool, *, force: bool = False) -> None:
    """Before anything is written: a new folder (or with ``force`` an existing folder, to
    be replaced), or with ``resume`` a sweep's folder."""
    if force and resume:
        raise InputError("`force` starts the sweep anew; `resume` continues it",
                         key="force", hint="Pass one of them")
    if force and not resume and out_dir.exists():
        from hydsize.io.folders import check_new_folder

        check_new_folder(out_dir, parent_must_exist=False, force=True, marker=PLAN_JSON)
        return
    from hydsize.io.runs import RUNS_CSV

    if resume:
        if not (out_dir / PLAN_JSON).is_file() or not (out_dir / RUNS_CSV).is_file():
            raise InputError("nothing to resume here", file=str(out_dir),
                             expected=f"a folder written by hydsize sweep ({PLAN_JSON}, "
                                      f"{RUNS_CSV})")
    elif out_dir.exists():
        raise InputError("the output folder exists already", file=str(out_dir),
                         hint="Name a new folder, or continue an interrupted sweep with "
                              "`resume`; hydsize never overwrites results")
    elif not out_dir.parent.is_dir():
        raise InputError("the parent folder does not exist", file=str(out_dir),
                         hint=f"Create {out_dir.parent} first")


def run_sweep(plan: SweepPlan, out_dir: Path, *, executor: Any = None, jobs: int | None = None,
              chunksize: int | None = None, resume: bool = False, plots: bool = True,
              on_result: Callable[[RunResult], None] | None = None,
              on_start: Callable[[list[RunResult], int], None] | None = None,
              force: bool = False) -> SweepOutcome:
    """Run ``plan`` into ``out_dir`` (new; or, with ``resume``, an interrupted one).

    ``on_start``/``on_result`` as :func:`sweep`.  Ctrl-C raises :class:`SweepInterrupted`
    with every finished row on disk.
    """
    from hydsize.atomic import write_text_atomic
    from hydsize.batch import BatchInterrupted, Run, RunResult, result_fields, run_batch
    from hydsize.io.runs import RUNS_CSV, Columns, CsvStream, read_results, write_table
    from hydsize.sweep.plan import SweepOutcome

    check_out_dir(out_dir, resume, force=force)
    metric_units, check_names = result_fields()
    cols = Columns.make(plan.keys, plan.units, metric_units, check_names)
    plan_doc = {"hydsize_sweep": 1, "design": plan.design, "runs": len(plan),
                "fingerprint": plan.fingerprint(), "spec": plan.spec.describe(),
                "spec_file": plan.spec.file, "columns": cols.header()}
    csv_path = out_dir / RUNS_CSV
    done: list[RunResult] = []
    if resume:
        _check_same_plan(out_dir / PLAN_JSON, plan_doc)
        done = [r for r in read_results(csv_path, cols) if r.run_id < len(plan)]
        write_table(csv_path, done, cols)  # drop a torn last row before appending
    else:
        if force and out_dir.exists():  # a sweep's folder (checked): started anew
            import shutil

            shutil.rmtree(out_dir)
        out_dir.mkdir()
        write_text_atomic(out_dir / PLAN_JSON, json.dumps(plan_doc, indent=2) + "\n")
    finished = {r.run_id for r in done}
    resumed = len(done)
    stream = CsvStream(csv_path, cols, new=not resume)
    runs: list[Run] = []
    try:
        if on_start is not None:
            on_start(list(done), len(plan))

        def record(r: RunResult) -> None:
            stream.write(r)
            done.append(r)
            if on_result is not None:
                on_result(r)

        for i in range(len(plan)):
            if i in finished:
                continue
            item = plan.run(i)
            if isinstance(item, RunResult):
                record(item)
            else:
                runs.append(item)
        try:
            run_batch(runs, executor=executor, jobs=jobs, chunksize=chunksize,
                      on_result=record)
        except BatchInterrupted:
            raise SweepInterrupted(len(done), len(plan), out_dir) from None
    finally:
        stream.close()
    results = sorted(done, key=lambda r: r.run_id)
    summary, files = finish_sweep(plan, out_dir, results, cols, metric_units, plots=plots)
    return SweepOutcome(results, summary, out_dir, files, resumed)


def finish_sweep(plan: SweepPlan, out_dir: Path, results: list[RunResult], cols: Columns,
                 metric_units: dict[str, str], *, plots: bool = True
                 ) -> tuple[dict[str, Any], list[Path]]:
    """The final sorted table, Parquet, the summary and the plots: the summary and the
    files written."""
    from hydsize.atomic import write_bytes_atomic, write_text_atomic
    from hydsize.io.runs import RUNS_CSV, RUNS_PARQUET, write_parquet, write_table
    from hydsize.json_safe import json_safe
    from hydsize.sweep.plan import summary_of

    csv_path = out_dir / RUNS_CSV
    write_table(csv_path, results, cols)
    files = [csv_path]
    if write_parquet(out_dir / RUNS_PARQUET, results, cols):
        files.append(out_dir / RUNS_PARQUET)
    summary = summary_of(plan, results, metric_units)
    write_text_atomic(out_dir / SUMMARY_JSON,
                      json.dumps(json_safe(summary), indent=2, allow_nan=False) + "\n")
    files.append(out_dir / SUMMARY_JSON)
    if plots:
        from hydsize.report.figures import figure_bytes
        from hydsize.report.figures.sweep import DPI, sweep_figures

        for name, fig in sweep_figures(plan, results, metric_units):
            write_bytes_atomic(out_dir / name, figure_bytes(fig, "png", dpi=DPI))
            files.append(out_dir / name)
    return summary, files


def _check_same_plan(path: Path, plan_doc: dict[str, Any]) -> None:
    try:
        old = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read the sweep's plan ({exc})", file=str(path)) from None
    for key in ("runs", "fingerprint", "columns"):
        if old.get(key) != plan_doc[key]:
            raise InputError("this folder holds a different sweep", file=str(path), key=key,
                             hint="Resume with the same design, spec and `vary` as the "
                                  "interrupted sweep, or name a new folder")
