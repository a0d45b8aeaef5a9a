"""``hydsize check``: a design file re-checked (parts, and with ``--verify`` its verification)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hydsize.cli.base import (
    EXIT_FAIL,
    EXIT_PASS,
    CatalogOpt,
    ExampleOpt,
    JsonOpt,
    StrictOpt,
    _print_json,
    _stdout,
    app,
    handle_errors,
)
from hydsize.cli.common import (
    _announce_first_compile,
    _catalog,
    _design_arg,
)


@app.command("check")
@handle_errors
def check_cmd(
    design: Annotated[
        Path | None, typer.Argument(help="Design TOML file written by hydsize size -o.")
    ] = None,
    example: ExampleOpt = None,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    junit: Annotated[
        Path | None,
        typer.Option("--junit", help="Write a JUnit XML report (one test case per criterion)."),
    ] = None,
    strict: StrictOpt = False,
    verify: Annotated[
        bool, typer.Option("--verify", help="Also re-run the design's stored [verification] "
                           "(size --verify -o) and fail when a verdict flips or a metric moves "
                           "beyond the tolerance (docs/verify.md §6).")
    ] = False,
) -> None:
    """Re-check every criterion of every part of a design, for CI.

    Exit status 0 when all pass (criteria whose data is unknown do not fail unless
    --strict), 1 when any criterion fails (including a part whose catalogue data changed
    since the design was written), 2 for bad input or an inconsistent design, 3 for an
    internal error.
    """
    if verify:
        _announce_first_compile()
    from hydsize.report.check import render_check
    from hydsize.report.verdict import render_unknown
    from hydsize.workflows.check import CheckOptions
    from hydsize.workflows.check import check as check_design

    cat = _catalog(catalog)
    loaded = _design_arg(design, example, cat, "check")
    result = check_design(loaded, cat, CheckOptions(junit=junit, strict=strict, verify=verify))
    if json_out:
        _print_json(result.to_json())
    else:
        out = _stdout()
        render_check(result.report, out, strict_unknown=result.unknown if strict else (),
                     passed=result.passed and not result.flip_fails)
        render_unknown(result.unknown, strict, out)
        if result.recheck is not None:
            from hydsize.report.search import render_recheck  # imports the search (NumPy)

            render_recheck(result.recheck, out)
        if result.ledger is not None:
            from hydsize.report.assumptions import render_assumptions

            render_assumptions(result.ledger, out)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)
