"""``hydsize catalog list|show``: the parts of the bundled and user catalogues."""

from __future__ import annotations

from typing import Annotated

import typer

from hydsize.cli.base import (
    CatalogOpt,
    JsonOpt,
    _print_json,
    _stdout,
    app,
    handle_errors,
    option_names,
)
from hydsize.cli.common import (
    _catalog,
)

catalog_app = typer.Typer(help="List and show the parts of the bundled and user catalogues.",
                          rich_markup_mode=None,
                          no_args_is_help=True)
app.add_typer(catalog_app, name="catalog")


#: Library keys of the errors → this command's argument names.
OPTIONS = option_names(role="ROLE")


@catalog_app.command("list")
@handle_errors(options=OPTIONS)
def catalog_list_cmd(
    role: Annotated[
        str | None,
        typer.Argument(help="cylinder, pump, servo_valve, relief_valve, accumulator or "
                       "reservoir; all roles when left out."),
    ] = None,
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """List catalogue parts (id, type code, key data in engineering units; SI with --json)."""
    from hydsize.report.selection import render_catalog_list
    from hydsize.report.verdict import render_overrides
    from hydsize.workflows.catalog import check_role

    if role is not None:
        check_role(role)
    cat = _catalog(catalog)
    if json_out:
        from hydsize.report.catalog import catalog_to_json

        _print_json(catalog_to_json(cat, role))
        return
    out = _stdout()
    render_overrides(cat, out)
    render_catalog_list(cat, role, out)


def _complete_part_id(incomplete: str) -> list[str]:
    """Shell completion of a part id: the bundled catalogues' ids."""
    from hydsize.catalog import load_catalog

    return [pid for pid in load_catalog().ids if pid.startswith(incomplete)]


@catalog_app.command("show")
@handle_errors
def catalog_show_cmd(
    part_id: Annotated[str, typer.Argument(metavar="ID", autocompletion=_complete_part_id,
                                           help="Part id (see hydsize catalog list).")],
    catalog: CatalogOpt = None,
    json_out: JsonOpt = False,
) -> None:
    """Show one part: every value with its unit and source, derived values marked."""
    from hydsize.report.selection import render_part
    from hydsize.workflows.catalog import part

    cat = _catalog(catalog)
    found = part(cat, part_id)
    if json_out:
        from hydsize.report.catalog import part_to_json

        _print_json(part_to_json(found, cat))
        return
    render_part(found, _stdout(), cat)


