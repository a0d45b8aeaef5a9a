"""``hydsize analyze``: linearisation at the hold equilibrium, modes and margins."""

from __future__ import annotations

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
    StrictOpt,
    _print_json,
    _stdout,
    app,
    handle_errors,
    option_names,
)
from hydsize.cli.common import (
    _announce_first_compile,
    _catalog,
    _design_arg,
)

#: Library keys of the errors → this command's option names.
OPTIONS = option_names("position", "load", "step", "out", "force")


@app.command("analyze")
@handle_errors(options=OPTIONS)
def analyze_cmd(
    design: Annotated[
        Path | None, typer.Argument(help="Design TOML file written by hydsize size -o.")
    ] = None,
    example: ExampleOpt = None,
    position: Annotated[
        str | None, typer.Option("--position", help="Reference position to hold [m] from "
                                 "mid-stroke, e.g. \"0 mm\" (default: mid-stroke).")
    ] = None,
    load: Annotated[
        str | None, typer.Option("--load", help="Constant external load [N], e.g. \"5 kN\" "
                                 "(default: the design's load force).")
    ] = None,
    step: Annotated[
        str | None, typer.Option("--step", help="Step of the linear vs nonlinear step "
                                 "comparison [m], e.g. \"1 mm\" (default: x_st).")
    ] = None,
    out: Annotated[
        Path | None, typer.Option("--out", help="Write Bode plots (closed loop, loop opened at "
                                  "the controller output), the step plot (PNG) and "
                                  "analysis.json into this new folder, atomically.")
    ] = None,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    strict: StrictOpt = False,
    force: ForceOpt = False,
) -> None:
    """Linearise the circuit at its hold equilibrium: modes, bandwidth, margins, step.

    Modes named in words with their participating states; closed-loop −3 dB bandwidth
    against ω_n (4.1); gain and phase margins with the loop opened at the controller
    output; rise time, overshoot and 2 % settling of the linear model beside the nonlinear
    simulation's (docs/analysis.md).  Exit status 0 when every check passes (unknown ones
    do not fail unless --strict), 1 when any fails, 2 for bad input, an inconsistent design
    or a design without a pressurised equilibrium, 3 for an internal error.
    """
    _announce_first_compile()
    from hydsize.report.analysis import render_analysis
    from hydsize.report.verdict import render_unknown
    from hydsize.workflows.analyze import AnalyzeOptions
    from hydsize.workflows.analyze import analyze as analyze_design

    options = AnalyzeOptions.from_values(position=position, load=load, step=step, out=out,
                                         strict=strict)
    if force:
        import dataclasses

        options = dataclasses.replace(options, force=True)
    cat = _catalog(catalog) if example is not None else None
    loaded = _design_arg(design, example, cat, "analyze")
    result = analyze_design(loaded, options)
    if json_out:
        _print_json(result.to_json())
    else:
        console = _stdout()
        render_analysis(result.result, console, strict=strict)
        if result.written:
            console.print(f"wrote {len(result.written)} files to {out}")
        render_unknown(result.unknown, strict, console)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)
