"""``hydsize simulate``: one simulation of a design, or its environment envelope."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.markup import escape

from hydsize.cli.base import (
    EXIT_FAIL,
    EXIT_INPUT,
    EXIT_INTERNAL,
    EXIT_PASS,
    CatalogOpt,
    ExampleOpt,
    ForceOpt,
    JsonOpt,
    StrictOpt,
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
    _complete_initial,
    _complete_scenario,
    _design_arg,
)
from hydsize.errors import renamed_text
from hydsize.simulation.scenario_names import BUNDLED, PROFILES

if TYPE_CHECKING:  # imported lazily at run time: `hydsize --help` stays fast
    from hydsize.io.design_file import LoadedDesign
    from hydsize.workflows.simulate import SimulateOptions

#: Library keys of the errors → this command's option names.
OPTIONS = option_names("scenario", "duration", "load", "initial", "rtol", "out", "altitude",
                       "fluid_temperature", "envelope", "assumptions", "strict", "force",
                       event="--event")


@app.command("simulate")
@handle_errors(options=OPTIONS)
def simulate_cmd(
    design: Annotated[
        Path | None, typer.Argument(help="Design TOML file written by hydsize size -o.")
    ] = None,
    example: ExampleOpt = None,
    scenario: Annotated[
        str, typer.Option("--scenario", "-s",
                          metavar="|".join([*PROFILES, *BUNDLED, "FILE.toml", "FILE.csv"]),
                          autocompletion=_complete_scenario,
                          help="step: " + PROFILES["step"] + "; aileron: "
                          + PROFILES["aileron"] + "; aileron-full: " + PROFILES["aileron-full"]
                          + "; " + " | ".join(BUNDLED) + ": failure "
                          "scenarios with events; a scenario TOML file (docs/simulation.md §10); or a CSV file with "
                          "units in the header: time [s], "
                          "position [mm][, load [N]] (docs/model.md §4).")
    ] = "step",
    event: Annotated[
        list[str] | None, typer.Option("--event", metavar="EVENT",
                                       help="Timed event, repeatable: e.g. "
                                       "\"pump-stop at 3 s\", \"valve-wear 3 at 1 s\", "
                                       "\"suction-restriction 0.5 bar at 14 L/min from 2 s "
                                       "to 8 s\" (docs/simulation.md, Events).")
    ] = None,
    duration: Annotated[
        str | None, typer.Option("--duration", help="Simulated time [s], e.g. \"12 s\", "
                                 "above 0 and at most 3600 s (default: the scenario's).")
    ] = None,
    load: Annotated[
        str | None, typer.Option("--load", help="Constant external load [N], e.g. \"5 kN\", "
                                 "from 0 to 100 MN (default: the design's load force).")
    ] = None,
    initial: Annotated[
        str, typer.Option("--initial", metavar="equilibrium|startup",
                          autocompletion=_complete_initial,
                          help="equilibrium: start from the computed pressurised "
                          "equilibrium; startup: from rest with the pump starting.")
    ] = "equilibrium",
    rtol: Annotated[
        float | None, typer.Option("--rtol", help="Solver relative tolerance [-], from "
                                   "1e-10 to 1e-2 (default 1e-5); the absolute tolerance "
                                   "is a tenth of it.")
    ] = None,
    out: Annotated[
        Path | None, typer.Option("--out", help="Write the time series (CSV, units in the "
                                  "header) and PNG plots into this new folder, atomically.")
    ] = None,
    altitude: Annotated[
        str | None, typer.Option("--altitude", help="Altitude of operation (ISA ambient "
                                 "pressure for the absolute checks), e.g. \"10000 m\" or "
                                 "\"33000 ft\" (default: the design's).")
    ] = None,
    fluid_temperature: Annotated[
        str | None, typer.Option("--fluid-temperature", help="Fluid temperature with its "
                                 "scale, e.g. \"-40 degC\" or \"300 K\" (a bare number is "
                                 "refused): the design's [environment] fluid's density, "
                                 "viscosity and bulk modulus at it (default: the design's).")
    ] = None,
    envelope: Annotated[
        bool, typer.Option("--envelope", help="Run every corner of the requirements' "
                           "[environment] altitude_range × fluid_temperature_range in one "
                           "batch and report each verdict at each corner.")
    ] = False,
    assumptions: Annotated[
        bool, typer.Option("--assumptions", help="Also run the assumption ledger: every "
                           "assumed parameter at each end of its stored range ([assumptions] "
                           "of the design), one at a time and the adverse combination, and "
                           "say which verdict it flips and where; the exit status stays the "
                           "nominal verdicts' (a flip fails under --strict).")
    ] = False,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    strict: StrictOpt = False,
    force: ForceOpt = False,
) -> None:
    """Simulate the whole circuit in time and verify settling time and reservoir pressure.

    Metrics in engineering units (s, mm, bar, L/min; pump inlet pressure absolute).  Exit
    status 0 when every verdict passes (unknown ones do not fail unless --strict), 1 when
    any fails, 2 for bad input, an inconsistent design or a solver failure, 3 for an
    internal error.
    """
    _announce_first_compile()
    from hydsize.report.simulation import render_simulation
    from hydsize.report.verdict import render_unknown
    from hydsize.workflows.simulate import SimulateOptions
    from hydsize.workflows.simulate import simulate as simulate_design

    options = SimulateOptions.from_values(
        scenario=scenario, events=event or (), duration=duration, load=load, initial=initial,
        rtol=rtol, altitude=altitude, fluid_temperature=fluid_temperature, out=out,
        assumptions=assumptions, strict=strict)
    if force:
        import dataclasses

        options = dataclasses.replace(options, force=True)
    cat = _catalog(catalog) if example is not None else None
    loaded = _design_arg(design, example, cat, "simulate")
    if envelope:
        _envelope(loaded, options, json_out)
    if not json_out and sys.stderr.isatty():
        from hydsize.report.progress import simulation_progress

        with simulation_progress(err_console, scenario) as progress:
            result = simulate_design(loaded, options, progress=progress)
    else:
        result = simulate_design(loaded, options)
    if json_out:
        _print_json(result.to_json())
    else:
        console = _stdout()
        render_simulation(result.result, console, strict=strict,
                          also_failed="an assumption flips a verdict (the ledger below)"
                          if result.flip_fails else "")
        if result.ledger is not None:
            from hydsize.report.assumptions import render_assumptions

            render_assumptions(result.ledger, console)
        if result.written:
            console.print(f"wrote {len(result.written)} files to {out}")
        render_unknown(result.unknown, strict, console)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)


def _envelope(loaded: LoadedDesign, options: SimulateOptions, json_out: bool) -> None:
    """simulate --envelope: exit 0 all pass, 1 a verdict fails, 2 a corner with bad input or
    a solver failure, 3 an internal error."""
    from hydsize.report.envelope import render_envelope
    from hydsize.workflows.simulate import envelope

    res = envelope(loaded, options)
    if json_out:
        _print_json(res.to_json())
    else:
        render_envelope(res.result, _stdout(), options.strict)
    if res.result.internal_error:
        raise typer.Exit(code=EXIT_INTERNAL)
    for r in res.result.failed_to_run:
        err_console.print(f"[bold red]error:[/] corner {r.values}: "
                          f"{escape(renamed_text(r.message, OPTIONS))}",
                          soft_wrap=True)
    if res.result.failed_to_run:
        raise typer.Exit(code=EXIT_INPUT)
    raise typer.Exit(code=EXIT_PASS if res.accepted else EXIT_FAIL)
