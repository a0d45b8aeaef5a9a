"""Load the bundled catalogues and a user's own, into one :class:`Catalog`.

Bundled catalogues are ``importlib.resources.files("hydsize") / "catalogs"`` in an
installed wheel (hatch force-includes the repository's ``catalogs/``), or the repository's
top-level ``catalogs/`` in an editable install.
"""

from __future__ import annotations

import importlib.resources
import re
import tomllib
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydsize.catalog.schema import SCHEMA_VERSION, Part, order_cylinder, parse_part, suggest
from hydsize.errors import CatalogError
from hydsize.requirements import ROLES

#: Keys a catalogue file may have at its top level.
FILE_KEYS = ("schema_version", "manufacturer", "series", "role", "source", "notes", "parts")
#: Keys of a file's ``[source]`` table; ``document`` and ``number`` are required.
SOURCE_KEYS = ("document", "number", "url", "edition", "pages", "note")
#: Keys a file passes down to each of its parts unless the part sets them.
INHERITED = ("manufacturer", "series", "role")


def bundled_catalog_dir() -> Path:
    """Folder of the bundled catalogue files (installed wheel or source checkout)."""
    try:
        res = importlib.resources.files("hydsize") / "catalogs"
        if res.is_dir():
            return Path(str(res))
    except (ModuleNotFoundError, FileNotFoundError, NotADirectoryError):  # pragma: no cover
        pass
    # editable install: src/hydsize/catalog/loader.py → parents[3] is the repository
    return Path(__file__).resolve().parents[3] / "catalogs"


@dataclass(frozen=True)
class CatalogFile:
    """What a catalogue file says about itself."""

    path: Path
    schema_version: int
    manufacturer: str
    series: str
    role: str | None
    source: Mapping[str, str]
    bundled: bool


def _load_toml(path: Path) -> dict[str, Any]:
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as exc:
        raise CatalogError(f"not valid TOML ({exc})", file=str(path),
                           hint="fix the syntax; every value is a quoted string with units"
                           ) from None
    except UnicodeDecodeError as exc:
        raise CatalogError(f"not UTF-8 text (byte {exc.start}: {exc.object[exc.start:exc.start + 1]!r})",
                           file=str(path), expected="a UTF-8 TOML catalogue (save it as UTF-8)"
                           ) from None
    except OSError as exc:
        raise CatalogError(f"cannot read the file ({exc.strerror})", file=str(path)) from None


def load_catalog_file(path: Path, *, bundled: bool = False) -> tuple[CatalogFile, list[Part]]:
    """Read and validate one catalogue file.

    Raises
    ------
    CatalogError
        File › part › field and what was expected (see :func:`parse_part`), a wrong or
        missing ``schema_version``, a missing ``[source]``, a duplicate id inside the file.
    """
    doc = _load_toml(path)
    f = str(path)
    for k in doc:
        if k not in FILE_KEYS:
            raise CatalogError("unknown top-level key", file=f, key=k,
                               expected="one of " + ", ".join(FILE_KEYS),
                               hint=suggest(k, FILE_KEYS) or "part fields go in [[parts]]")
    ver = doc.get("schema_version")
    if ver is None:
        raise CatalogError("missing field", file=f, key="schema_version",
                           expected=f"schema_version = {SCHEMA_VERSION}")
    if isinstance(ver, bool) or ver != SCHEMA_VERSION:
        raise CatalogError("unsupported schema version", file=f, key="schema_version",
                           value=ver, expected=f"{SCHEMA_VERSION}")
    src = doc.get("source")
    if not isinstance(src, Mapping):
        raise CatalogError("missing [source] table" if src is None else "not a table",
                           file=f, key="source", value=src,
                           expected='[source] with document = "…" and number = "…"')
    for k in src:
        if k not in SOURCE_KEYS:
            raise CatalogError("unknown key", file=f, key=f"source › {k}",
                               expected="one of " + ", ".join(SOURCE_KEYS),
                               hint=suggest(k, SOURCE_KEYS))
    for k in ("document", "number"):
        if not isinstance(src.get(k), str) or not src[k].strip():
            raise CatalogError("missing field", file=f, key=f"source › {k}",
                               value=src.get(k), expected="a non-empty string")
    role = doc.get("role")
    if role is not None and role not in ROLES:
        raise CatalogError("unknown role", file=f, key="role", value=role,
                           expected="one of " + ", ".join(ROLES), hint=suggest(str(role), ROLES))
    entries = doc.get("parts", [])
    if not isinstance(entries, list) or not all(isinstance(e, Mapping) for e in entries):
        raise CatalogError("parts must be an array of tables", file=f, key="parts",
                           expected="[[parts]] entries")
    meta = CatalogFile(path=path, schema_version=ver, manufacturer=str(doc.get("manufacturer", "")),
                       series=str(doc.get("series", "")), role=role,
                       source={k: str(v) for k, v in src.items()}, bundled=bundled)
    parts: list[Part] = []
    seen: dict[str, int] = {}
    for i, entry in enumerate(entries):
        table = dict(entry)
        for k in INHERITED:
            if k in doc and k not in table:
                table[k] = doc[k]
        pid = table.get("id")
        where = f"parts[{i}]" + (f" ({pid})" if isinstance(pid, str) else "")
        part = parse_part(table, role=role, file=f, where=where)
        if part.id in seen:
            raise CatalogError("duplicate id", file=f, key=f"{where} › id", value=part.id,
                               expected=f"an id not already used by parts[{seen[part.id]}]")
        seen[part.id] = i
        parts.append(part)
    return meta, parts


def _expand(paths: Sequence[Path | str]) -> list[Path]:
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob("*.toml"))
            if not found:
                raise CatalogError("folder holds no *.toml catalogue file", file=str(p))
            files.extend(found)
        elif p.is_file():
            files.append(p)
        else:
            raise CatalogError("no such catalogue file or folder", file=str(p),
                               hint="pass a .toml file or a folder of them")
    return files


@dataclass
class Catalog:
    """All parts of the bundled and user catalogues, by id.

    Attributes
    ----------
    files : list[Path]
        Every file read, bundled first.
    overrides : list[tuple[str, str, str]]
        (id, bundled file, user file) for each user part that replaced a bundled one.
    """

    files: list[Path] = field(default_factory=list)
    overrides: list[tuple[str, str, str]] = field(default_factory=list)
    file_info: dict[str, CatalogFile] = field(default_factory=dict)
    _parts: dict[str, Part] = field(default_factory=dict)

    def __iter__(self) -> Iterator[Part]:
        return iter(self._parts.values())

    def __len__(self) -> int:
        return len(self._parts)

    def __contains__(self, part_id: object) -> bool:
        return part_id in self._parts or (isinstance(part_id, str)
                                          and self._ordered(part_id) is not None)

    @property
    def ids(self) -> list[str]:
        return list(self._parts)

    def parts(self, role: str | None = None) -> list[Part]:
        """Parts of ``role`` (all parts when None), in file order; may be empty.

        Raises
        ------
        CatalogError
            When ``role`` is not one of :data:`~hydsize.requirements.ROLES`.
        """
        if role is None:
            return list(self._parts.values())
        if role not in ROLES:
            raise CatalogError("unknown role", value=role, expected="one of " + ", ".join(ROLES),
                               hint=suggest(role, ROLES))
        return [p for p in self._parts.values() if p.role == role]

    def require(self, role: str) -> list[Part]:
        """Parts of ``role``; CatalogError "no <role> parts in the catalogues" when none."""
        found = self.parts(role)
        if not found:
            names = ", ".join(str(f) for f in self.files) or "none"
            raise CatalogError(
                f"no {role} parts in the catalogues (files: {names})",
                hint=f"add a catalogue with role = \"{role}\" parts (--catalog PATH)",
            )
        return found

    def get(self, part_id: str) -> Part:
        """The part with ``part_id``; CatalogError with the closest ids when unknown.

        ``<family id>-<stroke in mm>`` is a cylinder family ordered at that stroke
        (:func:`~hydsize.catalog.schema.order_cylinder`).
        """
        found = self._parts.get(part_id)
        if found is not None:
            return found
        ordered = self._ordered(part_id)
        if ordered is not None:
            return ordered
        try:
            return self._parts[part_id]
        except KeyError:
            hint = suggest(part_id, self._parts, n=5)
            raise CatalogError(
                "unknown part id", value=part_id,
                hint=(hint + " " if hint else "") + "`hydsize catalog list` shows every id",
            ) from None

    def _ordered(self, part_id: str) -> Part | None:
        match = re.fullmatch(r"(.+)-([0-9]+)", part_id)
        family = None if match is None else self._parts.get(match.group(1))
        if family is None or family.role != "cylinder" or family.get("stroke") is not None:
            return None
        part = order_cylinder(family, int(match.group(2)) / 1e3)  # type: ignore[union-attr]
        return part if part.id == part_id else None

    def override_of(self, part_id: str) -> tuple[str, str] | None:
        """(bundled file, user file) when the user's ``part_id`` replaced a bundled part."""
        for pid, b, u in self.overrides:
            if pid == part_id:
                return b, u
        return None

    def is_bundled(self, part: Part) -> bool:
        info = self.file_info.get(part.origin)
        return bool(info and info.bundled)


def load_catalog(extra: Sequence[Path | str] = (), *, bundled: bool = True) -> Catalog:
    """Load the bundled catalogues plus the user's files or folders ``extra``.

    Parameters
    ----------
    extra : sequence of Path
        User catalogue files, or folders (every ``*.toml`` in them), same schema.
    bundled : bool
        Include the bundled catalogues (tests switch them off).

    A user part with the id of a bundled part replaces it; ``Catalog.overrides`` records
    each such replacement.  Two bundled files, or two user files, giving the same id is an
    error (it would be ambiguous).

    Raises
    ------
    CatalogError
        For a malformed file (file › part › field), a missing path, a duplicate id.
    """
    cat = Catalog()
    sources: list[tuple[Path, bool]] = []
    if bundled:
        d = bundled_catalog_dir()
        if not d.is_dir():  # pragma: no cover - packaging error
            raise CatalogError("bundled catalogue folder not found", file=str(d),
                               hint="reinstall hydsize; the wheel ships hydsize/catalogs")
        sources += [(p, True) for p in sorted(d.glob("*.toml"))]
    sources += [(p, False) for p in _expand(extra)]
    user_ids: dict[str, str] = {}
    for path, is_bundled in sources:
        info, parts = load_catalog_file(path, bundled=is_bundled)
        cat.files.append(path)
        cat.file_info[str(path)] = info
        for part in parts:
            prev = cat._parts.get(part.id)
            if prev is not None:
                if is_bundled:
                    raise CatalogError("duplicate id across bundled catalogues", file=str(path),
                                       key=part.id, value=part.id,
                                       expected=f"an id not already used in {prev.origin}")
                if part.id in user_ids:
                    raise CatalogError("duplicate id across user catalogues", file=str(path),
                                       key=part.id, value=part.id,
                                       expected=f"an id not already used in {user_ids[part.id]}")
                cat.overrides.append((part.id, prev.origin, str(path)))
            if not is_bundled:
                user_ids[part.id] = str(path)
            cat._parts[part.id] = part
    return cat
