"""The catalogues' parts (``hydsize catalog list|show``; docs/catalogs.md)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from hydsize.errors import InputError

if TYPE_CHECKING:
    from hydsize.catalog.loader import Catalog
    from hydsize.catalog.schema import Part


def check_role(role: str) -> str:
    """``role`` if it is a role of a design; else an :class:`InputError` (key ``role``)
    naming the roles and the closest one."""
    import difflib

    from hydsize.requirements import ROLES

    if role not in ROLES:
        close = difflib.get_close_matches(role, ROLES, n=1)
        raise InputError("unknown role", key="role", value=role,
                         expected="one of " + ", ".join(ROLES),
                         hint=f"Did you mean {close[0]!r}?" if close else None)
    return role


def parts(catalog: Catalog, role: str | None = None) -> list[Part]:
    """Every part of ``role`` (all parts when None), in file order."""
    return catalog.parts(None if role is None else check_role(role))


def part(catalog: Catalog, part_id: str) -> Part:
    """The part with id ``part_id``; an unknown id is a
    :class:`~hydsize.errors.CatalogError` with the closest ids."""
    return catalog.get(part_id)
