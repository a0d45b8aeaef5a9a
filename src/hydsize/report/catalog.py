"""Catalogue parts as JSON (``hydsize catalog list|show --json``), SI like every --json."""

from __future__ import annotations

from typing import Any

from hydsize.catalog.estimate import estimate_part
from hydsize.catalog.loader import Catalog
from hydsize.catalog.schema import FIELDS, Part


def part_to_json(part: Part, catalog: Catalog | None = None) -> dict[str, Any]:
    """One part: identity, source, and every field as ``{"value", "unit"}`` (SI) with its
    source and a ``"derived"``/``"assumed"`` mark; text and yes/no fields as written; the
    simulation parameters no source gives, under ``"estimated"`` (SI value, range and rule,
    hydsize.catalog.estimate) or ``"not_estimated"`` (why no rule applies)."""
    fields: dict[str, Any] = {}
    for name, spec in FIELDS[part.role].items():
        if name not in part.data:
            continue
        entry: dict[str, Any] = {"value": part.data[name]}
        if spec.kind == "quantity":
            entry["unit"] = spec.unit
            written = part.raw.get(name)
            if isinstance(written, str):
                entry["as_written"] = written
        entry["source"] = part.field_source(name)
        if name in part.derived:
            entry["derived"] = part.derived[name]
        if name in part.assumed:
            entry["assumed"] = part.assumed[name]
        fields[name] = entry
    doc: dict[str, Any] = {
        "id": part.id, "role": part.role, "manufacturer": part.manufacturer,
        "series": part.series, "type_code": part.type_code, "description": part.description,
        "source": part.source, "file": part.origin, "fields": fields,
        "unknown": [n for n in FIELDS[part.role] if n not in part.data],
    }
    if part.notes:
        doc["notes"] = part.notes
    estimates, unavailable = estimate_part(part)
    doc["estimated"] = {f"{sec}.{fld}": {"value": e.value, "unit": e.unit, "low": e.low,
                                         "high": e.high, "rule": e.rule, "how": e.how}
                        for (sec, fld), e in sorted(estimates.items())}
    doc["not_estimated"] = {f"{sec}.{fld}": why for (sec, fld), why in sorted(unavailable.items())}
    if catalog is not None:
        doc["bundled"] = catalog.is_bundled(part)
        override = catalog.override_of(part.id)
        doc["overrides"] = ({"bundled_file": override[0], "user_file": override[1]}
                            if override else None)
    return doc


def catalog_to_json(catalog: Catalog, role: str | None = None) -> dict[str, Any]:
    """``{"parts": [...], "overrides": [[id, bundled file, user file], ...]}``."""
    return {"parts": [part_to_json(p, catalog) for p in catalog.parts(role)],
            "overrides": [list(o) for o in catalog.overrides]}
