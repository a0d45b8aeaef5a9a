"""``hydsize sweep``: many simulations with parameters varied, on the batch engine."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

from hydsize.cli.base import (
    EXIT_FAIL,
    EXIT_PASS,
    CatalogOpt,
    ExampleOpt,
    ForceOpt,
    JsonOpt,
    _print_json,
    _stdout,
    app,
    err_console,
    handle_errors,
    option_names,
)
from hydsize.cli.common import (
    _announce_first_compile,
    _catalog,
    _design_arg,
)
from hydsize.errors import InputError

#: Library keys of the errors → this command's option names.
OPTIONS = option_names("vary", "jobs", "scheduler", "out", "resume", "force",
                       spec="SPEC.toml")


@app.command("sweep")
@handle_errors(options=OPTIONS)
def sweep_cmd(
    files: Annotated[
        list[Path] | None,
        typer.Argument(metavar="[DESIGN.toml] [SPEC.toml]",
                       help="A design file (or --example NAME) and a sweep spec (docs/sweep.md); "
                            "the spec may be left out when --vary says what to vary."),
    ] = None,
    example: ExampleOpt = None,
    vary: Annotated[
        list[str] | None,
        typer.Option("--vary", metavar="KEY=VALUES", help="Vary a parameter (repeatable; replaces the spec's entry "
                     "for the same key): KEY=LOW..HIGH[:STEPS], KEY=A,B,C, KEY=xLOW..xHIGH "
                     "(factor on the design's value) or KEY=NOMINAL+-TOL, e.g. "
                     "\"simulation.fluid.bulk_modulus=1.0 GPa..1.6 GPa:4\"."),
    ] = None,
    jobs: Annotated[
        int | None, typer.Option("--jobs", "-j", help="Local worker processes [N] (default: "
                                 "all cores; 1 runs in this process).")
    ] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="Run on a Dask cluster: the scheduler's "
                                 "address tcp://HOST:PORT or tls://HOST:PORT (needs pip install "
                                 "'hydsize[dask]'); it must be trusted: it runs hydsize's code "
                                 "and returns pickled results (docs/sweep.md §5).")
    ] = None,
    out: Annotated[
        Path | None, typer.Option("--out", help="Results folder (new; default SPEC-sweep or "
                                  "sweep): runs.csv streamed, runs.parquet with pyarrow, "
                                  "summary.json, sweep.json and PNG plots.")
    ] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Continue the interrupted sweep in --out without "
                           "redoing finished runs (same design, spec and --vary).")
    ] = False,
    plots: Annotated[
        bool, typer.Option("--plots/--no-plots", help="Write the PNG plots.")
    ] = True,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    force: ForceOpt = False,
) -> None:
    """Run many simulations of a design with parameters varied (grid, Monte Carlo, LHS, Sobol').

    Prints the runs, the pass rate, each metric against its limit and what drives it (rank
    correlation; Sobol' indices for method = "sobol").  Exit status 0 when every run solves
    and passes, 1 when any fails, 2 for bad input (nothing written), 130 on Ctrl-C (the
    finished runs are kept; continue with --resume).
    """
    _announce_first_compile()
    from hydsize.report.sweep import render_sweep
    from hydsize.report.verdict import render_warning
    from hydsize.workflows.sweep import SweepOptions, sweep

    given = list(files or [])
    if len(given) > (1 if example is not None else 2):
        raise InputError("too many files", value=[str(p) for p in given],
                         expected="DESIGN.toml [SPEC.toml], or --example NAME [SPEC.toml]")
    design = None if example is not None else (given.pop(0) if given else None)
    options = SweepOptions(spec=given[0] if given else None, vary=tuple(vary or ()), jobs=jobs,
                           scheduler=scheduler, out=out, resume=resume, plots=plots,
                           force=force)
    cat = _catalog(catalog) if example is not None else None
    loaded = _design_arg(design, example, cat, "sweep")

    def warned(note: str) -> None:
        render_warning(note, err_console)

    if not json_out and sys.stderr.isatty():
        from hydsize.report.progress import sweep_progress

        with sweep_progress(err_console) as (on_start, on_result):
            result = sweep(loaded, options, on_start=on_start, on_result=on_result,
                           on_warning=warned)
    else:
        result = sweep(loaded, options, on_warning=warned)
    if json_out:
        _print_json(result.to_json())
    else:
        console = _stdout()
        o = result.outcome
        render_sweep(o.summary, result.plan.keys, console)
        console.print(f"wrote {len(o.files)} files to {o.out_dir}"
                      + (f" ({o.resumed} runs kept from the interrupted sweep)"
                         if o.resumed else ""))
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)
