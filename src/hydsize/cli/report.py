"""``hydsize report``: the calculation sheet (HTML or Markdown)."""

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
    StrictOpt,
    app,
    err_console,
    handle_errors,
    option_names,
)
from hydsize.cli.common import (
    _announce_first_compile,
    _catalog,
    _one_source,
)

#: Library keys of the errors → this command's option names.
OPTIONS = option_names("output", "format", "force")


@app.command("report")
@handle_errors(options=OPTIONS)
def report_cmd(
    design: Annotated[
        Path | None, typer.Argument(help="Design TOML file written by hydsize size -o.")
    ] = None,
    example: ExampleOpt = None,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="The report file to write "
                                  "(REPORT.html or REPORT.md), atomically.")
    ] = None,
    fmt: Annotated[
        str, typer.Option("--format", "-f", help="html: one self-contained file with inline "
                          "SVG plots; md: Markdown with PNGs in REPORT_files/ beside it.")
    ] = "html",
    catalog: CatalogOpt = None,
    strict: StrictOpt = False,
    force: ForceOpt = False,
) -> None:
    """Write the calculation sheet of a design: requirements, sizing (4.x), selection,
    parts with sources, simulation verdicts and plots, linear analysis, provenance.

    Exit status 0 when the sheet was written and every verdict in it passes (unknown ones
    do not fail unless --strict), 1 when one fails, 2 for bad input (nothing written), 3 for
    an internal error.  See docs/report.md.
    """
    _announce_first_compile()
    from hydsize.report.verdict import render_report_verdict, render_unknown
    from hydsize.workflows.report import (
        ReportOptions,
        example_sheet_input,
        report,
        sheet_input_from_file,
    )

    options = ReportOptions(output=output, format=fmt, strict=strict,  # type: ignore[arg-type]
                            force=force)
    cat = _catalog(catalog)
    _one_source(design, example, "report", "a design file", "DESIGN.toml")
    source = (sheet_input_from_file(design) if design is not None
              else example_sheet_input(example or "", cat))
    if sys.stderr.isatty():  # the sheet simulates and linearises: seconds
        with err_console.status("computing the sheet: selection, simulation, linear "
                                "analysis, plots …"):
            result = report(source, cat, options)
    else:
        result = report(source, cat, options)
    err_console.print(f"wrote {', '.join(map(str, result.written))}")
    render_unknown(result.unknown, strict, err_console)
    render_report_verdict(result.accepted, result.unknown, strict, err_console,
                          failed=result.failed)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)
