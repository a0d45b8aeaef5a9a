"""The typer application, the exit statuses, the error handling every command shares,
and the options several commands declare alike."""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Callable, Mapping
from functools import wraps
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console
from rich.markup import escape

from hydsize import __version__
from hydsize.errors import HydsizeError, renamed_message
from hydsize.examples import EXAMPLES
from hydsize.json_safe import json_safe

app = typer.Typer(
    name="hydsize",
    help=(
        "Size, select and verify an electro-hydraulic position system fed by a bootstrap "
        "reservoir (Furst & De Negri sizing, manufacturer catalogues, time-domain simulation). "
        "Values in files are strings with units, e.g. \"70 bar\"; pressures are gauge unless "
        "a key ends in _abs.  Exit status of every command: 0 every verdict passes, 1 a "
        "verdict fails, 2 bad input (nothing written), 3 internal error (docs/cli.md). The "
        "documents the help cites (docs/model.md, docs/api.md, ...) are in the repository's "
        "docs/ and installed with the package as hydsize/docs."
    ),
    no_args_is_help=True,
    add_completion=True,  # --install-completion / --show-completion (bash, zsh, fish, pwsh)
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # help text keeps its literal "[s]", "[N]" units
)

def _argument_placeholder() -> None:
    """An argument's ``metavar`` is its whole placeholder in ``--help`` (typer otherwise
    adds the Python type after it: ``[DESIGN.toml] [SPEC.toml] <list[Path]>``)."""
    from typer.core import TyperArgument

    shown = TyperArgument.display_type_rich

    def display_type_rich(self: TyperArgument, ctx: Any) -> str | None:
        return None if self.metavar else shown(self, ctx)

    TyperArgument.display_type_rich = display_type_rich  # type: ignore[method-assign,assignment]


_argument_placeholder()
F = TypeVar("F", bound=Callable[..., Any])
err_console = Console(stderr=True, highlight=False)


#: Width of the output when piped and ``COLUMNS`` is not set [characters].  Every table also
#: fits 80 columns (tests/test_table_widths.py), so a narrower ``COLUMNS`` only wraps more.
PIPED_WIDTH = 120


def output_width() -> int | None:
    """The output's width: the terminal's (None: rich asks it), else ``COLUMNS`` when it is
    a number ≥ 40, else :data:`PIPED_WIDTH`."""
    if sys.stdout.isatty():
        return None
    cols = os.environ.get("COLUMNS", "")
    return int(cols) if cols.isdigit() and int(cols) >= 40 else PIPED_WIDTH


def _stdout() -> Console:
    from hydsize.report.tables import FittingConsole  # every table fits (nothing cut)

    return FittingConsole(highlight=False, width=output_width())


#: Exit statuses of every command (docs/cli.md, README).
EXIT_PASS, EXIT_FAIL, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3
EXIT_INTERRUPTED = 130  # 128 + SIGINT, the shell's convention for Ctrl-C
_state = {"debug": False}


def option_names(*keys: str, **named: str) -> dict[str, str]:
    """A command's table: library key → the option name it shows (``out`` → ``--out``,
    ``fluid_temperature`` → ``--fluid-temperature``; ``named`` for any other spelling)."""
    return {k: "--" + k.replace("_", "-") for k in keys} | named


def show_input_warnings() -> None:
    """Show the library's :class:`hydsize.errors.InputWarning` (an input it accepts but a
    user should change: a key under its old name) as one ``warning: …`` line on stderr;
    other warnings as Python shows them.  Installed by :func:`handle_errors` for every
    command (once: a display already installed stays)."""
    import warnings

    from hydsize.errors import InputWarning

    shown = warnings.showwarning
    if getattr(shown, "_hydsize_input_warnings", False):
        return

    def show(message: Warning | str, category: type[Warning], filename: str, lineno: int,
             file: Any = None, line: str | None = None) -> None:
        if issubclass(category, InputWarning):
            err_console.print(f"[bold yellow]warning:[/] {escape(str(message))}",
                              soft_wrap=True)
        else:
            shown(message, category, filename, lineno, file, line)

    show._hydsize_input_warnings = True  # type: ignore[attr-defined]
    warnings.showwarning = show


def handle_errors(func: F | None = None, /, *, options: Mapping[str, str] | None = None
                  ) -> Any:
    """Exit 2 with one message for bad input; exit 3 with one line for an internal error.

    A :class:`HydsizeError` or an :class:`OSError` (a file that cannot be read or written)
    is bad input; its message names the library's keys, shown under the command's option
    names of ``options`` (:func:`option_names`; :func:`hydsize.errors.renamed_message`).
    Any other exception is a bug in hydsize: one line on stderr, the traceback only under
    the global ``--debug``.  ``@handle_errors`` or ``@handle_errors(options=TABLE)``.
    """
    names = dict(options or {})

    def decorate(f: F) -> F:
        @wraps(f)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            show_input_warnings()
            try:
                return f(*args, **kwargs)
            except (typer.Exit, typer.Abort, typer.TyperException):
                raise
            except HydsizeError as exc:
                err_console.print(f"[bold red]error:[/] {escape(renamed_message(exc, names))}",
                                  soft_wrap=True)
                raise typer.Exit(code=EXIT_INPUT) from None
            except OSError as exc:
                where = f"{exc.filename}: " if exc.filename else ""
                err_console.print(f"[bold red]error:[/] {escape(where)}"
                                  f"{escape(exc.strerror or str(exc))}", soft_wrap=True)
                raise typer.Exit(code=EXIT_INPUT) from None
            except KeyboardInterrupt as exc:
                stopped = renamed_message(exc, names) if str(exc) else ""
                if stopped:  # a batch stopped with its finished runs kept, which it names
                    err_console.print(f"[bold yellow]stopped:[/] {escape(stopped)}",
                                      soft_wrap=True)
                else:
                    err_console.print("interrupted")
                raise typer.Exit(code=EXIT_INTERRUPTED) from None
            except Exception as exc:
                if _state["debug"]:
                    import traceback

                    traceback.print_exc(file=sys.stderr)
                err_console.print(
                    f"[bold red]internal error:[/] {escape(type(exc).__name__)}: "
                    f"{escape(str(exc))} — this is a bug in hydsize; please report it with "
                    "the command and input (hydsize --debug … prints the traceback)",
                    soft_wrap=True)
                raise typer.Exit(code=EXIT_INTERNAL) from None

        return wrapper  # type: ignore[return-value]

    return decorate(func) if func is not None else decorate


StrictOpt = Annotated[
    bool, typer.Option("--strict", help="Count criteria whose data is unknown (no catalogue "
                       "gives it) as failures: exit 1.  The same in size, check and simulate.")
]


def _print_json(obj: Any) -> None:
    text = json.dumps(json_safe(obj), indent=2, ensure_ascii=False, allow_nan=False, default=str)
    sys.stdout.write(text + "\n")


def _version(value: bool) -> None:
    if value:
        typer.echo(f"hydsize {__version__}")
        raise typer.Exit()


@app.callback()
def main(
    version: Annotated[
        bool, typer.Option("--version", callback=_version, is_eager=True, help="Print the version.")
    ] = False,
    debug: Annotated[
        bool, typer.Option("--debug", help="On an internal error (exit 3) print the traceback.")
    ] = False,
) -> None:
    """hydsize command line.  Exit status: 0 pass, 1 a verdict fails, 2 bad input, 3 internal
    error (docs/cli.md)."""
    _state["debug"] = debug


def _complete_example(incomplete: str) -> list[str]:
    """Shell completion of --example: the bundled examples' names."""
    return [n for n in EXAMPLES if n.startswith(incomplete)]


ExampleOpt = Annotated[
    str | None,
    typer.Option("--example", "-e", metavar="NAME", autocompletion=_complete_example,
                 help="Use a bundled example instead of a file: " + ", ".join(EXAMPLES) + "."),
]
CatalogOpt = Annotated[
    list[Path] | None,
    typer.Option("--catalog", "-c", metavar="FILE|FOLDER",
                 help="Add a catalogue file or folder of *.toml (repeatable); "
                 "a user part with a bundled part's id overrides it."),
]
ForceOpt = Annotated[
    bool, typer.Option("--force", help="Replace an existing output (atomically, once the "
                       "new one is complete); without it hydsize refuses to overwrite "
                       "(docs/cli.md §5).")
]
JsonOpt = Annotated[
    bool, typer.Option("--json", help="Print one JSON object with SI values to stdout.")
]


