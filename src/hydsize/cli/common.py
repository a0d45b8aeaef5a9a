"""Helpers of several commands: reading a requirements or design argument (FILE or
--example NAME), the compile notices, scenario names."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.cli.base import (
    _state,
    err_console,
)
from hydsize.errors import InputError
from hydsize.examples import EXAMPLES
from hydsize.simulation.scenario_names import PROFILES

if TYPE_CHECKING:  # imported lazily at run time: `hydsize --help` stays fast
    from hydsize.catalog.loader import Catalog
    from hydsize.io.design_file import LoadedDesign
    from hydsize.workflows.inputs import RequirementsFile


def _one_source(file: Path | None, example: str | None, command: str, what: str,
                metavar: str) -> None:
    """Exactly one of FILE and --example must be given."""
    if (file is None) == (example is None):
        raise InputError(
            f"give {what} or --example NAME (one of them)",
            expected=f"hydsize {command} {metavar} or hydsize {command} --example "
                     + "|".join(EXAMPLES),
        )


def _requirements_arg(file: Path | None, example: str | None,
                      command: str = "size") -> RequirementsFile:
    """The requirements of FILE or of --example NAME."""
    from hydsize.workflows.inputs import example_requirements, read_requirements

    _one_source(file, example, command, "a file", "FILE")
    if example is not None:
        return example_requirements(example)
    assert file is not None
    return read_requirements(file)


def _announce_first_compile() -> None:
    """Show the simulation runtime's notices (:class:`hydsize.errors.CompileNotice`: the model
    is being compiled, once on a machine, 10–60 s; how long it took; the cache folder used)
    as plain lines on stderr, once each — every command that simulates.  Other warnings are
    shown as Python shows them."""
    if _state.get("announce"):
        return
    _state["announce"] = True
    import warnings

    from hydsize.errors import CompileNotice

    shown = warnings.showwarning

    def show(message: Warning | str, category: type[Warning], filename: str, lineno: int,
             file: Any = None, line: str | None = None) -> None:
        if issubclass(category, CompileNotice):
            err_console.print(str(message).removeprefix("hydsize: "), soft_wrap=True,
                              markup=False, highlight=False)
        else:
            shown(message, category, filename, lineno, file, line)

    warnings.showwarning = show


def _catalog(paths: list[Path] | None) -> Catalog:
    from hydsize.workflows.inputs import catalog_of

    return catalog_of(paths)


def _design_arg(
    file: Path | None, example: str | None, catalog: Catalog | None, command: str
) -> LoadedDesign:
    """A LoadedDesign from a design FILE, or built in memory from a bundled example."""
    from hydsize.workflows.inputs import example_design, load_design

    _one_source(file, example, command, "a design file", "DESIGN.toml")
    if file is not None:
        return load_design(file)
    assert example is not None
    return example_design(example, catalog if catalog is not None else _catalog(None))


def _complete_initial() -> list[str]:
    """Shell completion of --initial: the initial states."""
    from hydsize.workflows.simulate import InitialState

    return [s.value for s in InitialState]


def _complete_scenario(incomplete: str) -> list[str]:
    """Shell completion of --scenario: the bundled scenarios and CSV files here."""
    from hydsize.simulation.scenario_names import BUNDLED

    names = [n for n in [*PROFILES, *BUNDLED] if n.startswith(incomplete)]
    folder = Path(incomplete).parent if incomplete else Path(".")
    try:
        names += sorted(str(p) for pat in ("*.csv", "*.toml") for p in folder.glob(pat)
                        if str(p).startswith(incomplete))
    except OSError:
        pass
    return names
