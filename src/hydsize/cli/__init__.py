"""The ``hydsize`` command line: a thin typer layer over the library, one module per command.

Exit status, the same in every command (docs/cli.md): 0 every verdict passes, 1 a verdict
fails (a result, not an error), 2 bad input (:class:`hydsize.errors.HydsizeError`, an
unreadable or unwritable file; one message on stderr, nothing written), 3 an internal error
(any other exception: one line saying it is a bug; the traceback with ``hydsize --debug``).
"""

from __future__ import annotations

import importlib

from hydsize.cli.base import app
from hydsize.cli.common import _complete_scenario

#: One module per command, imported in the order ``hydsize --help`` lists them.
COMMANDS = ("example", "size", "check", "simulate", "sweep", "analyze", "report", "export",
            "catalog")
for _command in COMMANDS:
    importlib.import_module(f"hydsize.cli.{_command}")

__all__ = ["COMMANDS", "_complete_scenario", "app"]
