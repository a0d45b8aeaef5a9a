"""``hydsize export``: the sized circuit as a model for another simulator (Hopsan)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hydsize.cli.base import (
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
from hydsize.simulation.scenario_names import PROFILES

#: Library keys of the errors → this command's option names.
OPTIONS = option_names("hopsan", "scenario", "strict", "force")


@app.command("export")
@handle_errors(options=OPTIONS)
def export_cmd(
    design: Annotated[
        Path | None, typer.Argument(help="Design TOML file written by hydsize size -o.")
    ] = None,
    example: ExampleOpt = None,
    hopsan: Annotated[
        Path | None, typer.Option("--hopsan", metavar="OUT.hmf",
                                  help="Write a Hopsan model file (.hmf) of the circuit, "
                                  "built from Hopsan's default component library, "
                                  "atomically (docs/export.md).")
    ] = None,
    scenario: Annotated[
        str, typer.Option("--scenario", "-s", metavar="|".join([*PROFILES, "FILE.csv"]),
                          help="The reference the model follows: step: " + PROFILES["step"]
                          + "; aileron: " + PROFILES["aileron"] + "; aileron-full: "
                          + PROFILES["aileron-full"] + "; or a CSV file with units in the "
                          "header: time [s], position [mm][, load [N]].")
    ] = "step",
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    strict: Annotated[
        bool, typer.Option("--strict", help="A part or model option with no Hopsan "
                           "equivalent is an error (exit 2, nothing written) instead of a "
                           "warning.")
    ] = False,
    force: ForceOpt = False,
) -> None:
    """Export the design as a Hopsan model that starts at its pressurised hold.

    Every parameter comes from the design; every difference between hydsize's model and
    the Hopsan components chosen is listed here and in the model's description.  Exit
    status 0 when the model is written (a part with no Hopsan equivalent is a warning),
    2 for bad input, an output that cannot be written, or, with --strict, a part with no
    Hopsan equivalent (nothing written), 3 for an internal error.
    """
    if hopsan is None:
        raise InputError("give the file to write", key="--hopsan",
                         expected="hydsize export DESIGN --hopsan OUT.hmf")
    _announce_first_compile()
    from hydsize.report.hopsan import render_hopsan_export, render_no_equivalent
    from hydsize.workflows.export import ExportOptions, export

    options = ExportOptions(hopsan=hopsan, scenario=scenario, strict=strict, force=force)
    cat = _catalog(catalog) if example is not None else None
    loaded = _design_arg(design, example, cat, "export")
    result = export(loaded, options)
    render_no_equivalent(result.exported, err_console)
    if json_out:
        _print_json(result.to_json())
    else:
        render_hopsan_export(result.exported, hopsan, _stdout())
    raise typer.Exit(code=EXIT_PASS)
