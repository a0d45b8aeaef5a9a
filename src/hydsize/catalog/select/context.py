"""What every role's criteria read: the requirements, the sizing, the parts chosen so far,
and the shared helpers (check constructors, part quantities used by several roles)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from hydsize.atmosphere import ambient_pressure
from hydsize.catalog.schema import Part
from hydsize.checks import Check
from hydsize.requirements import Requirements
from hydsize.sizing import SizingResult, catalog_flow_coefficient, edge_flow_coefficient


@dataclass
class SelectionContext:
    """The state of one selection: requirements, sizing, the parts chosen so far and the
    settings a design states (``hydsize check``)."""

    req: Requirements
    sizing: SizingResult
    cylinder: Part | None = None
    pump: Part | None = None
    pump_displacement: float | None = None
    reservoir: Part | None = None
    given_settings: Mapping[str, float] = field(default_factory=dict)
    servo_valve: Part | None = None
    #: a hold time is required but the servo valve's leakage is not known
    hold_unknown: bool = False

    def size_accumulator_hold(self, valve: Part | None) -> None:
        """Re-size the accumulator for ``valve``'s leakage (docs/requirements.md)."""
        from hydsize.components.pump import PumpParameters
        from hydsize.sizing import with_accumulator_hold

        self.servo_valve = valve
        kin = None if valve is None else valve.get("internal_leakage_coefficient")
        kp = None if valve is None else valve.get("pilot_leakage_coefficient")
        qn = None if valve is None else valve.get("rated_flow")
        dpn = None if valve is None else valve.get("rated_pressure_drop")
        self.hold_unknown = self.req.accumulator_hold_time is not None and (
            kin is None or kp is None)
        k_edge = edge_flow_coefficient(catalog_flow_coefficient(qn, dpn) if qn and dpn
                                       else self.sizing.kv_required)
        pump_leak = PumpParameters.__dataclass_fields__["leakage_coefficient"].default
        if self.hold_unknown:  # no hold part without the valve's leakage (check unknown)
            self.sizing = with_accumulator_hold(
                self.sizing, dataclasses.replace(self.req, accumulator_hold_time=None),
                valve_leakage=0.0, pilot_leakage=0.0, edge_coefficient=k_edge,
                pump_leakage=0.0, pump_flow=self.pump_delivery)
            return
        self.sizing = with_accumulator_hold(
            self.sizing, self.req, valve_leakage=kin or 0.0, pilot_leakage=kp or 0.0,
            edge_coefficient=k_edge, pump_leakage=float(pump_leak),  # type: ignore[arg-type]
            pump_flow=self.pump_delivery,
            valve_leakage_test_pressure=None if valve is None
            else valve.get("internal_leakage_pressure"))

    def kv_required_for(self, valve: Part) -> tuple[float, float, float]:
        """(K_v, K_v,min, K_v,max) [m³/(s·√Pa)] a valve needs with its own spool (D.5), (4.9).

        A symmetric spool (no ``flow_ratio``, or 1) needs the sizing's K_v; a spool of
        flow ratio r on a differential cylinder the larger of (D.5)'s two directions.
        """
        from hydsize.sizing import kv_band, valve_flow_coefficients

        s, r = self.sizing, valve.get("flow_ratio")
        if r is None or r == 1.0 or not self.req.differential:
            return s.kv_required, s.kv_min, s.kv_max
        kv = max(valve_flow_coefficients(
            self.req.supply_pressure, s.flow_required, s.flow_required_retraction,
            s.p_load_vmax, s.p_load_vmax_retraction, s.cylinder_area, s.rod_side_area, r))
        return (kv, *kv_band(kv, self.req.kv_band_factor))

    @property
    def system_pressure(self) -> float:
        return max(self.req.supply_pressure, self.req.relief_cracking_pressure)

    @property
    def ambient(self) -> float:
        return ambient_pressure(self.req.altitude)

    @property
    def pump_delivery(self) -> float:
        """Flow the pump delivers at its setting [m³/s] (sizing's q (1 + margin) if none)."""
        if self.pump_displacement is not None:
            return self.pump_displacement * self.req.pump_speed
        return self.sizing.pump_flow

    def static_reservoir_pressure(self) -> tuple[float, str]:
        """p_S · A_ratio [Pa gauge] of the chosen reservoir, or the required p_T."""
        if self.reservoir is not None:
            ratio = area_ratio(self.reservoir)
            return self.req.supply_pressure * ratio, (
                f"p_S · A_ratio of {self.reservoir.id} = "
                f"{self.req.supply_pressure / 1e5:.4g} bar × {ratio:.4g}")
        return self.req.reservoir_pressure, "the required reservoir pressure p_T (3.38)"

    def pump_min_inlet_abs(self, pump: Part | None = None) -> tuple[float | None, str]:
        if self.req.pump_min_inlet_pressure_abs is not None:
            return self.req.pump_min_inlet_pressure_abs, "requirement pump_min_inlet_pressure_abs"
        pump = pump if pump is not None else self.pump
        if pump is None:
            return None, "no pump chosen"
        v = pump.get("suction_pressure_min_abs")
        return v, (f"{pump.id} suction_pressure_min_abs" if v is not None
                   else f"{pump.id} gives no minimum suction pressure")


def area_ratio(res: Part) -> float:
    """A_S / A_T from the two areas (read values); the stated ``area_ratio`` is rounded."""
    return res.get("high_pressure_area") / res.get("low_pressure_area")  # type: ignore[operator]


def bar(p: float) -> str:
    """A pressure [Pa] in bar for messages."""
    return f"{p / 1e5:.4g} bar"


def at_least(name: str, value: float | None, limit: float | None, unit: str, desc: str) -> Check:
    """Check ``value ≥ limit``; unknown when either is not given."""
    passed = None if value is None or limit is None else value >= limit
    return Check(name, value, limit, unit, passed, desc)


def at_most(name: str, value: float | None, limit: float | None, unit: str, desc: str) -> Check:
    """Check ``value ≤ limit``; unknown when either is not given."""
    passed = None if value is None or limit is None else value <= limit
    return Check(name, value, limit, unit, passed, desc)


def value_or_inf(part: Part, name: str) -> float:
    """A part's value, or +∞ when not given (it then ranks last)."""
    v = part.get(name)
    return math.inf if v is None else v


def cylinder_area(part: Part) -> float:
    """Effective piston area A [m²]: stated, or from bore and rod (single rod: full bore)."""
    a = part.get("area")
    if a is None:
        b, r = part.get("bore"), part.get("rod")
        single = part.flag("double_rod") is False
        a = math.pi / 4 * (b**2 if single else b**2 - r**2)  # type: ignore[operator]
    return a


def cylinder_rod_side_area(part: Part) -> float:
    """Area A_B [m²] of the retraction side: a double-rod cylinder's A, a single-rod
    cylinder's annulus (stated ``annulus_area``, or π/4·(bore² − rod²))."""
    if part.flag("double_rod") is not False:
        return cylinder_area(part)
    a = part.get("annulus_area")
    if a is None:
        b, r = part.get("bore"), part.get("rod")
        a = math.pi / 4 * (b**2 - r**2)  # type: ignore[operator]
    return a


def cylinder_stroke(part: Part, req: Requirements) -> float:
    """The part's stroke [m]: fixed or ordered, else the requirement's (a family)."""
    stroke = part.get("stroke")
    return req.stroke if stroke is None else stroke
