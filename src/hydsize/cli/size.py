"""``hydsize size``: sizing and part selection, and ``--verify`` (the design search)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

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
    err_console,
    handle_errors,
    option_names,
)
from hydsize.cli.common import (
    _announce_first_compile,
    _catalog,
    _complete_scenario,
    _requirements_arg,
)
from hydsize.errors import InputError

if TYPE_CHECKING:  # imported lazily at run time: `hydsize --help` stays fast
    from hydsize.catalog.loader import Catalog
    from hydsize.workflows.inputs import RequirementsFile


#: Library keys of the errors → this command's option names.
OPTIONS = option_names("objective", "jobs", "scheduler", "settling_margin", "verify", "force",
                       output="--output",
                       scenarios="--scenario")


@app.command("size")
@handle_errors(options=OPTIONS)
def size_cmd(
    file: Annotated[
        Path | None, typer.Argument(help="Requirements TOML file (see docs/requirements.md).")
    ] = None,
    example: ExampleOpt = None,
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", metavar="DESIGN.toml", help="Write the design (parts with their catalogue data "
                     "and every simulation parameter) to this TOML file, atomically."),
    ] = None,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
    strict: StrictOpt = False,
    force: ForceOpt = False,
    verify: Annotated[
        bool, typer.Option("--verify", help="Search the candidate designs, design each one's "
                           "gain and verify it by simulation; exit 1 when none verifies "
                           "(docs/verify.md).")
    ] = False,
    objective: Annotated[
        str, typer.Option("--objective", metavar="power|margin|size",
                          autocompletion=lambda: ["power", "margin", "size"], help="With --verify: rank by power (lowest p_S·q_P, "
                          "then smaller parts) | margin | size.")
    ] = "power",
    scenario: Annotated[
        list[str] | None, typer.Option("--scenario", "-s", metavar="NAME|FILE.csv",
                                       autocompletion=_complete_scenario,
                                       help="With --verify: verify also "
                                       "on this scenario (aileron | aileron-full | a CSV "
                                       "file); repeatable.")
    ] = None,
    jobs: Annotated[
        int | None, typer.Option("--jobs", "-j", metavar="N", help="With --verify: simulations in "
                                 "parallel (default: every core; 1: in process).")
    ] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", metavar="ADDRESS", help="With --verify: a Dask scheduler "
                                 "address tcp://HOST:PORT or tls://HOST:PORT to run the "
                                 "simulations on; it must be trusted (it runs hydsize's code "
                                 "and returns pickled results, docs/sweep.md §5).")
    ] = None,
    details: Annotated[
        str, typer.Option("--details", metavar="summary|parts|full",
                          autocompletion=lambda: ["summary", "parts", "full"], help="How much of the selection to print: summary "
                          "(the summary only) | parts (the sizing and the chosen parts' "
                          "criteria; default) | full (every candidate of every role). "
                          "--json always has everything.")
    ] = "parts",
    settling_margin: Annotated[
        str | None, typer.Option("--settling-margin", metavar="PERCENT", help="With --verify: the designed gain "
                                 "settles the worst step within (1 − margin)·t_s, e.g. "
                                 "\"50 %\" [-] (default 20 %).")
    ] = None,
    no_custom: Annotated[
        bool, typer.Option("--no-custom", help="Use catalogue parts only: a role no catalogue "
                           "part fills stays unmet (exit 1 with the diagnosis) instead of "
                           "getting a reservoir or accumulator designed to a procurement "
                           "specification (docs/catalogs.md).")
    ] = False,
) -> None:
    """Size the system and select its parts (docs/model.md §2: ω_n, v_max, p_L, A_e, q, K_v, ...).

    Output in engineering units: rad/s, m/s, bar (gauge), cm², L/min, m³/(s·√Pa); with
    --json, SI.  Exit status 0 when every role has a part meeting every criterion, 1 when
    the selection fails (with -o the design is still written, marked failing), 2 for bad
    input (nothing written), 3 for an internal error.
    With --verify: 0 when a design verifies, 1 when none does (the nearest are
    diagnosed).
    """
    if verify:
        _announce_first_compile()
    from hydsize.report.selection import DETAILS
    from hydsize.report.sizing import render_size
    from hydsize.report.verdict import render_unknown
    from hydsize.workflows.size import SizeOptions
    from hydsize.workflows.size import size as size_design

    if details not in DETAILS:
        raise InputError("unknown --details level", key="--details", value=details,
                         expected=" | ".join(DETAILS))
    if verify and details != "parts":
        raise InputError("--details folds the selection of `size`; --verify prints its "
                         "ranking", key="--details", value=details, hint="Drop --details")
    req = _requirements_arg(file, example)
    cat = _catalog(catalog)
    if verify:
        _size_verify(req, cat, output, json_out, objective, scenario or [], jobs,
                     scheduler, settling_margin, strict, force, custom=not no_custom)
    elif objective != "power" or scenario or jobs is not None or scheduler is not None \
            or settling_margin is not None:
        raise InputError("--objective, --scenario, --jobs, --scheduler and --settling-margin "
                         "need --verify", key="--verify", hint="Add --verify")
    result = size_design(req, cat, SizeOptions(output=output, strict=strict, force=force,
                                               custom=not no_custom))
    if json_out:
        _print_json(result.to_json())
    else:
        out = _stdout()
        from hydsize.report.summary import render_size_summary

        render_size(result.built, cat, output, out,
                    strict_unknown=result.unknown if strict else (), details=details)
        if details != "summary":
            render_unknown(result.unknown, strict, out)
        render_size_summary(result.selection, out, source=req.source, output=output,
                            unknown=result.unknown, strict=strict, accepted=result.accepted)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)


def _size_verify(requirements: RequirementsFile, cat: Catalog, output: Path | None,
                 json_out: bool, objective: str, scenarios: list[str], jobs: int | None,
                 scheduler: str | None, settling_margin: str | None,
                 strict: bool = False, force: bool = False, custom: bool = True) -> None:
    """``size --verify`` (docs/verify.md): search, verify, rank; exit 0 or 1."""
    from hydsize.report.search import render_verify
    from hydsize.workflows.verify import VerifyOptions, verify

    options = VerifyOptions.from_values(objective=objective, scenarios=scenarios, jobs=jobs,
                                        scheduler=scheduler, settling_margin=settling_margin,
                                        output=output, strict=strict, custom=custom)
    if force:
        import dataclasses

        options = dataclasses.replace(options, force=True)
    if not json_out and sys.stderr.isatty():
        from hydsize.report.progress import search_progress

        with search_progress(err_console) as (on_result, on_stage):
            result = verify(requirements, cat, options, on_result=on_result,
                            on_stage=on_stage)
    else:
        result = verify(requirements, cat, options)
    if json_out:
        _print_json(result.to_json())
    else:
        render_verify(result.search, cat, output, result.written is not None, _stdout(),
                      passed=result.accepted, unknown=result.unknown, strict=strict)
    raise typer.Exit(code=EXIT_PASS if result.accepted else EXIT_FAIL)
