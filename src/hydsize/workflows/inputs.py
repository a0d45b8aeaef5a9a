"""What the jobs take: requirements and designs, from a file, a bundled example or memory.

:class:`RequirementsFile` is the requirements as a file states them and as SI values (the
API's ``hydsize.RequirementsFile``).  A design is a
:class:`~hydsize.io.design_file.LoadedDesign`: read from a design file, or built from
requirements in memory and passed through TOML and back, exactly as a written design file
would be read (:func:`design_from_requirements`).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError
from hydsize.workflows.values import quantity_text

if TYPE_CHECKING:  # imported when a function runs: the command line's start stays cheap
    from hydsize.catalog.loader import Catalog
    from hydsize.io.design_file import LoadedDesign
    from hydsize.requirements import Requirements
    from hydsize.search.build import BuiltDesign

StrPath = str | PathLike[str]


@dataclass(frozen=True)
class RequirementsFile:
    """Requirements as a file states them (strings with units) and as SI values.

    Attributes
    ----------
    values : Requirements
        The validated requirements, SI floats (pressures gauge).
    tables : dict
        The TOML tables as written (``{"motion": {"max_step": "50 mm", ...}, ...}``); a
        design file stores them and re-reads them on every use.
    source : str
        Where they came from (a path, or ``<example NAME>``), for messages.
    """

    values: Requirements
    tables: dict[str, Any]
    source: str

    def __getitem__(self, key: str) -> Any:
        """The value as written of ``"section.key"``, e.g. ``req["motion.settling_time"]``."""
        sec, _, name = key.partition(".")
        try:
            return self.tables[sec][name]
        except KeyError:
            raise KeyError(f"{key!r} is not set in {self.source}") from None

    def with_values(self, changes: Mapping[str, Any] | None = None,
                    **sections: Mapping[str, Any]) -> RequirementsFile:
        """A copy with some values changed, validated like a file.

        ``changes`` maps ``"section.key"`` to a value (a string with units, a pint quantity,
        a part id for ``selection.*``); keyword arguments give whole sections::

            req.with_values({"motion.settling_time": "0.8 s"})
            req.with_values(selection={"servo_valve": "moog-760-5gpm"})

        A value of None removes the key (its default applies).
        """
        from hydsize.io.requirements_file import parse_requirements

        tables = copy.deepcopy(self.tables)
        items = list((changes or {}).items())
        for sec, table in sections.items():
            items += [(f"{sec}.{k}", v) for k, v in table.items()]
        for key, value in items:
            sec, dot, name = key.partition(".")
            if not dot or not name:
                raise InputError("not a 'section.key' name", key=key,
                                 expected="e.g. 'motion.settling_time'")
            if value is None:
                tables.get(sec, {}).pop(name, None)
            else:
                tables.setdefault(sec, {})[name] = quantity_text(value)
        source = f"{self.source} (changed in Python)"
        return RequirementsFile(parse_requirements(tables, file=source), tables, source)

    def write(self, path: StrPath) -> Path:
        """Write the requirements as a TOML file, atomically; returns the path."""
        from hydsize.io.requirements_file import write_requirements

        p = Path(path)
        write_requirements(p, self.tables)
        return p


def read_requirements(path: StrPath) -> RequirementsFile:
    """Read and validate a requirements TOML file (docs/requirements.md).

    Raises
    ------
    InputError
        Naming the file, the key, the value and what was expected.
    """
    from hydsize.io.requirements_file import parse_requirements, read_toml

    p = Path(path)
    tables = read_toml(p)
    return RequirementsFile(parse_requirements(tables, file=str(p)), tables, str(p))


def example_requirements(name: str) -> RequirementsFile:
    """A bundled example's requirements: ``"thesis"`` or ``"thesis-as-built"``."""
    import tomllib

    from hydsize.examples import example_text
    from hydsize.io.requirements_file import parse_requirements

    tables = tomllib.loads(example_text(name))
    source = f"<example {name}>"
    return RequirementsFile(parse_requirements(tables, file=source), tables, source)


def catalog_of(catalogs: Catalog | StrPath | Sequence[StrPath] | None) -> Catalog:
    """The bundled catalogues plus user catalogue files or folders (``--catalog``), or a
    :class:`~hydsize.catalog.loader.Catalog` as it is."""
    from hydsize.catalog import load_catalog
    from hydsize.catalog.loader import Catalog

    if isinstance(catalogs, Catalog):
        return catalogs
    if isinstance(catalogs, (str, PathLike)):
        catalogs = [catalogs]
    return load_catalog([Path(p) for p in catalogs or ()])


def as_read_back(document: Mapping[str, Any], source: str) -> LoadedDesign:
    """A design document through TOML and back, exactly as a written design file is read."""
    import tomllib

    import tomli_w

    from hydsize.io.design_file import parse_design

    return parse_design(tomllib.loads(tomli_w.dumps(dict(document))), file=source)


def design_from_requirements(requirements: RequirementsFile, catalog: Catalog
                             ) -> tuple[BuiltDesign, LoadedDesign]:
    """Size, select and assemble a design in memory (no file written): the built design and
    the design as a written file of it would be read."""
    from hydsize.search.build import build_design

    built = build_design(requirements.values, requirements.tables, requirements.source,
                         catalog)
    return built, as_read_back(built.document, requirements.source)


def example_design(name: str, catalog: Catalog) -> LoadedDesign:
    """A bundled example's design, built in memory (``--example NAME`` of the commands that
    read a design)."""
    return design_from_requirements(example_requirements(name), catalog)[1]


def load_design(path: StrPath) -> LoadedDesign:
    """Read and validate a design file (docs/design.md)."""
    from hydsize.io.design_file import load_design as _load

    return _load(Path(path))
