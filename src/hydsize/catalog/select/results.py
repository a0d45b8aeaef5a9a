"""What a selection produces: each candidate's evaluation, each role's choice, the design."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from hydsize.catalog.schema import Part
from hydsize.checks import Check
from hydsize.requirements import ROLES
from hydsize.sizing import SizingResult

#: SI unit of each entry of DesignSelection.settings.
SETTINGS_UNITS = {
    "cylinder_stroke": "m",
    "pump_displacement": "m**3",
    "pump_flow": "m**3/s",
    "relief_cracking_pressure": "Pa",
    "accumulator_precharge": "Pa",
    "reservoir_static_pressure": "Pa",
    "pump_inlet_pressure_abs": "Pa",
    "system_pressure": "Pa",
}

#: Direction of each criterion's comparison (for reports): value OP limit.
CHECK_OPS = {
    "cylinder_type": "=", "cylinder_area": "≥", "cylinder_rod_side_area": "≥",
    "cylinder_area_ratio": "in", "cylinder_stroke": "≥", "cylinder_pressure": "≥",
    "hydraulic_frequency": "≥",
    "pump_flow": "≥", "pump_speed": "≤", "pump_pressure": "≥", "pump_inlet_pressure": "≥",
    "pump_setting": "≥", "kv_band": "in", "valve_frequency": "≥", "valve_pressure": "≥",
    "relief_range": "≤",
    "relief_flow": "≥", "precharge_fraction": "in", "precharge_hot": "≤", "accumulator_precharge": "in", "accumulator_volume": "≥",
    "accumulator_pressure": "≥", "reservoir_inlet": "≥", "reservoir_rating": "≤",
    "reservoir_rating_relief": "≤", "reservoir_stroke": "≤",
}


@dataclass(frozen=True)
class Evaluation:
    """One candidate part against the criteria of its role.

    ``passed``: False when any criterion fails, None when none fails but some are unknown,
    True when all pass.  ``fixes`` maps a failed criterion's name to what would fix it.
    """

    part: Part
    checks: list[Check]
    passed: bool | None
    fixes: dict[str, str] = field(default_factory=dict)

    @property
    def adequate(self) -> bool:
        """No criterion fails (unknown criteria allowed)."""
        return self.passed is not False

    @property
    def failed(self) -> list[Check]:
        return [c for c in self.checks if c.passed is False]

    @property
    def unknown(self) -> list[Check]:
        return [c for c in self.checks if c.passed is None]

    def check(self, name: str) -> Check | None:
        for c in self.checks:
            if c.name == name:
                return c
        return None


def overall(checks: list[Check]) -> bool | None:
    """False when any check fails, None when none fails but some are unknown, else True."""
    if any(c.passed is False for c in checks):
        return False
    if any(c.passed is None for c in checks):
        return None
    return True


@dataclass
class RoleSelection:
    """The choice for one role, every candidate's evaluation, the rule and a diagnosis."""

    role: str
    chosen: Part | None
    pinned: bool
    rule: str
    candidates: list[Evaluation]
    diagnosis: str = ""
    settings: dict[str, float] = field(default_factory=dict)
    #: ids of the adequate candidates in the order of the role's choice rule (best first)
    ranking: list[str] = field(default_factory=list)
    #: why the chosen part was designed to specification: the catalogue's diagnosis
    custom_reason: str = ""

    @property
    def evaluation(self) -> Evaluation | None:
        """The chosen part's evaluation."""
        if self.chosen is None:
            return None
        for e in self.candidates:
            if e.part.id == self.chosen.id:
                return e
        return None  # pragma: no cover

    @property
    def passed(self) -> bool:
        """A part is chosen and none of its known criteria fails."""
        e = self.evaluation
        return e is not None and e.adequate

    def to_json(self) -> dict[str, Any]:
        e = self.evaluation
        return {
            "id": self.chosen.id if self.chosen else None,
            "type_code": self.chosen.type_code if self.chosen else None,
            "manufacturer": self.chosen.manufacturer if self.chosen else None,
            "source": self.chosen.source if self.chosen else None,
            "pinned": self.pinned,
            "checks": [c.to_json() for c in e.checks] if e else [],
            "passed": self.passed,
            "rule": self.rule,
            "diagnosis": self.diagnosis,
            "settings": dict(self.settings),
            "candidates": [
                {"id": c.part.id, "passed": c.passed,
                 "failed": [k.name for k in c.failed], "unknown": [k.name for k in c.unknown],
                 "custom": c.part.custom}
                for c in self.candidates
            ],
            "custom": bool(self.chosen is not None and self.chosen.custom),
            "specification": (dict(self.chosen.raw["specification"])  # type: ignore[call-overload]
                              if self.chosen is not None and self.chosen.custom else None),
            "custom_reason": self.custom_reason,
        }


@dataclass
class DesignSelection:
    """A whole design: sizing with the chosen cylinder, and one RoleSelection per role.

    ``passed``: every role has a chosen part and no chosen part fails a known criterion.
    ``settings``: SI values the design sets (units in :data:`SETTINGS_UNITS`).
    """

    sizing: SizingResult
    roles: dict[str, RoleSelection]
    passed: bool
    settings: dict[str, float]
    notes: list[str] = field(default_factory=list)

    def part(self, role: str) -> Part | None:
        return self.roles[role].chosen if role in self.roles else None

    def failures(self) -> list[tuple[str, Check]]:
        """(role, check) of every failed criterion of the chosen parts."""
        out = []
        for role, rs in self.roles.items():
            e = rs.evaluation
            if e is not None:
                out += [(role, c) for c in e.failed]
        return out

    def to_json(self) -> dict[str, Any]:
        """``{"cylinder": {...}, "pump": {...}, ...}`` in ROLES order."""
        return {role: self.roles[role].to_json() for role in ROLES if role in self.roles}
