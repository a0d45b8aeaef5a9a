"""The design requirements, in SI floats (no pint, no files).

:func:`hydsize.io.requirements_file.load_requirements` builds one from a TOML file; the
sizing engine and the part selection read it.  Pressures are **gauge** unless the name
ends in ``_abs``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

from hydsize.components.cylinder import (
    CYLINDER_TYPES,
    FRICTION_POLYNOMIAL,
    FRICTION_VISCOUS,
    MAX_AREA_RATIO,
)
from hydsize.components.pump import CONTROL_COMPENSATED, CONTROL_OPTIONS, RELIEF_MARGIN
from hydsize.errors import ParameterError
from hydsize.fluid import Fluid

#: Roles of the parts a design selects, in circuit order.
ROLES = ("cylinder", "pump", "servo_valve", "relief_valve", "accumulator", "reservoir")


@dataclass(frozen=True)
class Tolerances:
    """Ranges a verified design is re-simulated over (``[tolerances]``, docs/verify.md).

    Each range is (low, high); the robustness runs take every corner of the box they span
    (2^4 = 16 runs) plus the nominal design.  Defaults: issue 10 of hydsize.

    Parameters
    ----------
    bulk_modulus : tuple[float, float]
        Effective bulk modulus β [Pa] (default 1.0…1.6 GPa: a hydsize assumption around
        the 1.4 GPa default, spanning the effective β of order 1–1.5 GPa that
        docs/simulation.md names for aircraft fluids with air and hoses).
    valve_leakage_factor : tuple[float, float]
        Factor on the servo valve's internal leakage coefficient K_vin [-] (default
        0.5…3: a new to a worn valve).
    load_factor : tuple[float, float]
        Factor on the external load F_L [-] (default 0.8…1.2, ±20 %).
    viscous_friction_factor : tuple[float, float]
        Factor on the viscous friction B [-] (default 0.5…1.5, ±50 %).
    models : tuple[tuple[str, tuple[float, ...]], ...]
        Model alternatives crossed with the corners: ("section.field", values) of a
        simulation parameter (default: ``cylinder.friction_model`` 0 viscous (3.6) and
        1 the thesis's polynomial friction, Table 3.1).
    """

    bulk_modulus: tuple[float, float] = (1.0e9, 1.6e9)
    valve_leakage_factor: tuple[float, float] = (0.5, 3.0)
    load_factor: tuple[float, float] = (0.8, 1.2)
    viscous_friction_factor: tuple[float, float] = (0.5, 1.5)
    models: tuple[tuple[str, tuple[float, ...]], ...] = (
        ("cylinder.friction_model", (FRICTION_VISCOUS, FRICTION_POLYNOMIAL)),)

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.name == "models":
                continue
            lo, hi = getattr(self, f.name)
            if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
                raise ParameterError(f"tolerance {f.name} = ({lo!r}, {hi!r}) must be finite, "
                                     "≥ 0 and low ≤ high")


@dataclass(frozen=True)
class Requirements:
    """What the actuator must do and the system it lives in.

    Parameters
    ----------
    max_step : float
        Largest position step x_st [m].
    settling_time : float
        Settling time t_s to the 2 % band [s].
    stroke : float
        Minimum cylinder stroke [m].
    moving_mass : float
        Mass moved by the piston (piston, rod and load) [kg].
    load_force : float
        External load F_L opposing extension [N].  With ``retraction_force`` None it aids
        retraction (one constant load pushing −x_c).
    viscous_friction : float
        Viscous friction coefficient B [N·s/m].
    supply_pressure : float
        Supply pressure p_S, gauge [Pa].
    pump_speed : float
        Pump shaft speed n [rev/s].
    flow_margin : float
        Pump flow margin over the required flow [-] (0.35 for 35 %).
    reservoir_pressure : float
        Target static reservoir pressure p_T, gauge [Pa].
    accumulator_precharge_fraction : float
        Gas pre-charge as a fraction of the working pressure [-] (0.7…0.9).
    accumulator_working_pressure : float
        Accumulator working pressure, gauge [Pa].
    accumulator_hold_time : float | None
        Hold requirement after a pump loss [s] (``[accumulator] hold_time``); None: none.
    accumulator_charging_temperature : float
        Gas temperature at which the pre-charge is set [K] (``[accumulator]
        charging_temperature``; default 20 °C): the pre-charge is absolute at it and scales
        with the gas temperature (HYDAC FPU manual p.44 §4.1).
    altitude : float
        Altitude of operation, ISA [m]; sets the ambient pressure for absolute checks.
    given_relief_cracking_pressure : float | None
        Relief valve cracking pressure as given (``[supply] relief_cracking_pressure``),
        gauge [Pa].  None: equal to ``supply_pressure`` (with a fixed-displacement pump the
        relief valve is what holds p_S), or 10 % above it with a pressure-compensated pump
        (the relief is then a safety valve); :attr:`relief_cracking_pressure` is the value
        used either way.
    fluid_name : str | None
        Named hydraulic fluid (``[environment] fluid``, :data:`hydsize.fluid.FLUIDS`) whose
        density, viscosity and bulk modulus at ``fluid_temperature`` the simulation uses;
        None: the ``fluid`` defaults.
    fluid_temperature : float | None
        Fluid temperature [K] (with ``fluid_name``; default 40 °C, the ISO 3448 reference).
    altitude_range, fluid_temperature_range : tuple[float, float] | None
        The environment envelope: lowest and highest altitude [m] and fluid temperature [K]
        whose corners ``hydsize simulate --envelope`` runs.
    pump_control : str
        ``"fixed"`` displacement (default) or ``"pressure-compensated"`` (the compensator
        holds ``supply_pressure``; docs/simulation.md).
    pump_min_inlet_pressure_abs : float | None
        Minimum pump inlet pressure, **absolute** [Pa]; None: from the pump's catalogue data.
    cylinder_area : float | None
        Effective piston area A [m²] to size with when no cylinder part is selected
        (``[selection] cylinder_area``).
    pins : dict[str, str]
        Part id pinned per role (``[selection] servo_valve = "ID"``).
    fluid : Fluid
        Fluid properties (docs/model.md §3.9 defaults).
    valve_frequency_ratio : float
        Required ratio of valve natural frequency to ω_n [-] (Moog: ≥ 3).
    kv_band_factor : float
        Acceptance band factor of (4.9) [-]: K_v/f ≤ K_v,cat ≤ f·K_v (thesis: 2).
    hydraulic_frequency_ratio : float
        Required ratio of the cylinder's hydraulic natural frequency ω_h to ω_n [-].
    proportional_gain : float | None
        Position controller gain K_P [V/m]; None: the thesis's rule U_nom / x_st (§5.1.1).
    integral_gain : float | None
        Position controller integral gain K_i [V/(m·s)]; None: the thesis's 0.1 V/(m·s).
    gain_margin_min_db, phase_margin_min, bandwidth_ratio_min, hydraulic_mode_tolerance : float
        Rules of ``hydsize analyze`` (docs/analysis.md §5): gain margin [dB], phase margin
        [rad], bandwidth over ω_n [-], sizing ω_h vs linearised cylinder mode [-].
    tolerances : Tolerances
        Ranges of the robustness runs of ``hydsize size --verify`` (``[tolerances]``).
    cylinder_type : str
        ``"double-rod"`` (default, the thesis's symmetric cylinder) or ``"differential"``
        (single-rod: full bore A_A on the extension side, annulus A_B = A_A/φ;
        ``[cylinder] type``, docs/requirements.md).
    cylinder_area_ratio : float | None
        Required area ratio φ = A_A/A_B of a differential cylinder [-], in (1, 5]
        (``[cylinder] area_ratio``); None: the selection chooses it with the part.
    retraction_force : float | None
        Load opposing retraction F_R [N] of a differential cylinder (``[load]
        retraction_force``): the load then opposes every move; None: F_L aids retraction.
    cylinder_bore, cylinder_rod : float | None
        Bore D and rod d [m] to size with when no cylinder part is selected (``[cylinder]
        bore``, ``rod``; the analogue of ``cylinder_area``).
    reservoir_high_pressure_bore : float | None
        High-pressure piston bore d_S [m] of a bootstrap reservoir designed to specification
        (``[reservoir] high_pressure_bore``); None: the thesis's Parker 3810041's
        (:data:`hydsize.sizing_custom.DEFAULT_HIGH_PRESSURE_AREA`).
    reservoir_leakage_allowance : float | None
        Fluid [m³] a reservoir designed to specification holds for the leakage between two
        servicings (``[reservoir] leakage_allowance``); None: 10 % of the circuit's fluid
        (:data:`hydsize.sizing_custom.LEAKAGE_ALLOWANCE_FRACTION`).
    """

    max_step: float
    settling_time: float
    stroke: float
    moving_mass: float
    load_force: float
    viscous_friction: float
    supply_pressure: float
    pump_speed: float
    flow_margin: float
    reservoir_pressure: float
    accumulator_precharge_fraction: float
    accumulator_working_pressure: float
    altitude: float = 0.0
    given_relief_cracking_pressure: float | None = None
    pump_min_inlet_pressure_abs: float | None = None
    cylinder_area: float | None = None
    pins: dict[str, str] = field(default_factory=dict)
    fluid: Fluid = field(default_factory=Fluid)
    valve_frequency_ratio: float = 3.0
    kv_band_factor: float = 2.0
    hydraulic_frequency_ratio: float = 3.0
    proportional_gain: float | None = None
    integral_gain: float | None = None
    gain_margin_min_db: float = 6.0
    phase_margin_min: float = math.radians(45.0)
    bandwidth_ratio_min: float = 1.0
    hydraulic_mode_tolerance: float = 0.2
    pump_control: str = "fixed"
    fluid_name: str | None = None
    fluid_temperature: float | None = None
    altitude_range: tuple[float, float] | None = None
    fluid_temperature_range: tuple[float, float] | None = None
    tolerances: Tolerances = field(default_factory=Tolerances)
    accumulator_hold_time: float | None = None
    cylinder_type: str = CYLINDER_TYPES[0]
    cylinder_area_ratio: float | None = None
    retraction_force: float | None = None
    cylinder_bore: float | None = None
    cylinder_rod: float | None = None
    accumulator_charging_temperature: float = 293.15
    reservoir_high_pressure_bore: float | None = None
    reservoir_leakage_allowance: float | None = None

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, float) and not math.isfinite(v):
                raise ParameterError(f"requirement {f.name} = {v!r} is not finite")
        positive = (
            "max_step", "settling_time", "stroke", "moving_mass", "supply_pressure",
            "pump_speed", "reservoir_pressure", "accumulator_working_pressure",
        )
        for name in positive:
            if getattr(self, name) <= 0:
                raise ParameterError(f"requirement {name} = {getattr(self, name)!r} must be > 0")
        for name in ("load_force", "viscous_friction", "flow_margin"):
            if getattr(self, name) < 0:
                raise ParameterError(f"requirement {name} = {getattr(self, name)!r} must be ≥ 0")
        if self.accumulator_hold_time is not None and not self.accumulator_hold_time > 0:
            raise ParameterError(f"accumulator_hold_time = {self.accumulator_hold_time!r} s "
                                 "must be > 0")
        if self.accumulator_hold_time is not None and self.load_force == 0.0:
            raise ParameterError("accumulator_hold_time given without a load to hold "
                                 "(load_force = 0 N)")
        if not 0 < self.accumulator_precharge_fraction < 1:
            raise ParameterError(
                f"accumulator_precharge_fraction = {self.accumulator_precharge_fraction!r} "
                "must be between 0 and 1 (thesis: 0.7…0.9)"
            )
        if self.pump_control not in CONTROL_OPTIONS:
            raise ParameterError(
                f"pump_control = {self.pump_control!r} is not one of "
                + ", ".join(repr(c) for c in CONTROL_OPTIONS))
        if (self.pump_control == CONTROL_OPTIONS[int(CONTROL_COMPENSATED)]
                and self.given_relief_cracking_pressure is not None
                and self.given_relief_cracking_pressure
                < (1.0 + RELIEF_MARGIN) * self.supply_pressure):
            raise ParameterError(
                f"relief_cracking_pressure = {self.given_relief_cracking_pressure / 1e5:.4g} "
                "bar is too low for a "
                f"pressure-compensated pump holding {self.supply_pressure / 1e5:.4g} bar: the "
                f"relief is then a safety valve at least {RELIEF_MARGIN:.0%} above it, ≥ "
                f"{(1.0 + RELIEF_MARGIN) * self.supply_pressure / 1e5:.4g} bar")
        for role in self.pins:
            if role not in ROLES:
                raise ParameterError(f"pinned role {role!r} is not one of {', '.join(ROLES)}")
        self._check_cylinder()

    def _check_cylinder(self) -> None:
        if self.cylinder_type not in CYLINDER_TYPES:
            raise ParameterError(f"cylinder_type = {self.cylinder_type!r} is not one of "
                                 + ", ".join(repr(c) for c in CYLINDER_TYPES))
        if not self.differential:
            for name in ("cylinder_area_ratio", "retraction_force"):
                if getattr(self, name) is not None:
                    raise ParameterError(
                        f"{name} = {getattr(self, name)!r} applies only to a differential "
                        "cylinder (cylinder_type = 'differential'): a double-rod cylinder "
                        "has equal areas and its load opposes extension")
        phi = self.cylinder_area_ratio
        if phi is not None and not 1.0 < phi <= MAX_AREA_RATIO:
            raise ParameterError(f"cylinder_area_ratio = {phi!r} must be in (1, "
                                 f"{MAX_AREA_RATIO:g}]")
        if self.retraction_force is not None and not self.retraction_force >= 0:
            raise ParameterError(f"retraction_force = {self.retraction_force!r} N must be ≥ 0")
        bore, rod = self.cylinder_bore, self.cylinder_rod
        if (bore is None) != (rod is None):
            raise ParameterError("cylinder_bore and cylinder_rod are given together")
        if bore is not None and rod is not None and not 0 < rod < bore:
            raise ParameterError(f"cylinder_rod = {rod!r} m must be smaller than "
                                 f"cylinder_bore = {bore!r} m")

    @property
    def differential(self) -> bool:
        """True for a differential (single-rod) cylinder."""
        return self.cylinder_type == CYLINDER_TYPES[1]

    @property
    def retraction_load(self) -> float:
        """Load opposing retraction [N]: ``retraction_force``, or −F_L when F_L aids it."""
        return -self.load_force if self.retraction_force is None else self.retraction_force

    @property
    def relief_cracking_pressure(self) -> float:
        """Relief valve cracking pressure, gauge [Pa]: the given one or, by default,
        ``supply_pressure`` (fixed pump) or ``supply_pressure`` × (1 + ``RELIEF_MARGIN``)
        (compensated pump)."""
        if self.given_relief_cracking_pressure is not None:
            return self.given_relief_cracking_pressure
        if self.pump_control == CONTROL_OPTIONS[int(CONTROL_COMPENSATED)]:
            return (1.0 + RELIEF_MARGIN) * self.supply_pressure
        return self.supply_pressure


@dataclass(frozen=True)
class Inconsistency:
    """A physical rule a set of requirements breaks (each field is valid on its own).

    ``key`` is the requirements-file key to change (``section.name``), ``rule`` what is
    wrong, ``value`` the offending value in engineering units, ``expected`` the limit.
    """

    key: str
    rule: str
    value: str
    expected: str


def requirement_inconsistencies(req: Requirements) -> list[Inconsistency]:
    """Every physical rule ``req`` breaks, in the order of the requirements file.

    1. Steps start at mid-stroke: x_st ≤ stroke / 2.
    2. A bootstrap reservoir multiplies p_S by A_S/A_T = p_T/p_S (3.38): p_T < p_S, so the
       area ratio is below 1.
    3. The relief valve holds the system pressure: its setting ≥ p_S, or p_S is never reached.
    4. The accumulator takes oil only above its gas pre-charge: pre-charge (fraction ×
       working pressure) < p_S.
    5. The reservoir feeds the pump: p_T + ambient pressure (ISA at the altitude) ≥ the pump's
       minimum inlet pressure (absolute), when the requirements give one.
    """
    from hydsize.atmosphere import ambient_pressure

    out: list[Inconsistency] = []
    bar = 1e5
    if req.max_step > req.stroke / 2:
        out.append(Inconsistency(
            "motion.max_step", "the step does not fit in the stroke",
            f"{req.max_step * 1e3:g} mm",
            f"at most half the stroke ({req.stroke * 1e3 / 2:g} mm): steps start at mid-stroke"))
    if req.reservoir_pressure >= req.supply_pressure:
        out.append(Inconsistency(
            "reservoir.pressure",
            "the reservoir pressure is not below the supply pressure (area ratio "
            f"A_S/A_T = p_T/p_S = {req.reservoir_pressure / req.supply_pressure:.4g} ≥ 1, "
            "(3.38))",
            f"{req.reservoir_pressure / bar:g} bar",
            f"below supply.pressure = {req.supply_pressure / bar:g} bar (a bootstrap "
            "reservoir reduces the pressure)"))
    given = req.given_relief_cracking_pressure
    if given is not None and given < req.supply_pressure:
        out.append(Inconsistency(
            "supply.relief_cracking_pressure",
            "the relief valve opens below the supply pressure, which is then never reached",
            f"{given / bar:g} bar",
            f"at least supply.pressure = {req.supply_pressure / bar:g} bar"))
    precharge = req.accumulator_precharge_fraction * req.accumulator_working_pressure
    if precharge >= req.supply_pressure:
        out.append(Inconsistency(
            "accumulator.working_pressure",
            f"the gas pre-charge ({req.accumulator_precharge_fraction:.3g} × "
            f"{req.accumulator_working_pressure / bar:g} bar = {precharge / bar:.4g} bar) is not "
            "below the supply pressure: the accumulator would never take oil",
            f"{req.accumulator_working_pressure / bar:g} bar",
            f"a pre-charge below supply.pressure = {req.supply_pressure / bar:g} bar"))
    if req.pump_min_inlet_pressure_abs is not None:
        available = req.reservoir_pressure + ambient_pressure(req.altitude)
        if available < req.pump_min_inlet_pressure_abs:
            out.append(Inconsistency(
                "pump.min_inlet_pressure_abs",
                f"the reservoir ({req.reservoir_pressure / bar:g} bar gauge + "
                f"{ambient_pressure(req.altitude) / bar:.4g} bar ambient = "
                f"{available / bar:.4g} bar absolute) cannot give the pump its minimum inlet "
                "pressure",
                f"{req.pump_min_inlet_pressure_abs / bar:g} bar (absolute)",
                f"at most {available / bar:.4g} bar absolute, or a higher reservoir.pressure"))
    return out
