"""Fixed- or variable-displacement pump (docs/model.md §3.4).

The pump has internal leakage and suction / delivery chambers:

    q_suction = c_d A_S √(2/ρ) s(p_T − p_in)      (reservoir → suction chamber)
    q_out     = c_d A_O √(2/ρ) s(p_out − p_S)     (delivery chamber → node S)
    q_leak    = K_leak (p_out − p_in) ν_ref/ν     (3.22), internal, delivery → suction
    dp_in/dt  = β/V_in  (q_suction + q_leak − D n)                      (3.19)
    dp_out/dt = β/V_out (D n − q_out − q_leak)                          (3.20)

The internal leakage of an axial piston pump passes the lubricating gaps of the pistons,
the valve plate and the slippers: laminar, ∝ Δp/μ (the thesis's linear (3.22)), so it scales
with the viscosity from the one at which K_leak was given, ν_ref (issue 19).

Chamber volumes are constant by default (docs/model.md §2 item 5).  ``ripple = "thesis"``
varies them as the thesis's (3.19)–(3.21) do, in the capacitance only (no dV/dt term):
V_in = V_P0 (1 + 0.95 sin ω t) (+ the suction line), V_out = V_P0 (1 − 0.95 sin ω t), with
ω = 2π n the shaft speed (hydsize reading of the thesis's ω).  p_in is the pump inlet pressure.

``control = "pressure-compensated"``: the geometric flow is ε D n with the swash-plate
fraction ε (a state) following the compensator, dε/dt = (ε_ss(p_out) − ε)/τ_c, ε_ss = 1 below
the setting p_c and 0 above p_c + Δp_c (C¹ ramp between).  The relief valve is then a safety
valve, set at least ``RELIEF_MARGIN`` (10 %) above p_c.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_choice, check_range, param
from hydsize.components.orifice import smoothstep, smoothstep_slope

#: ``control`` options.
CONTROL_OPTIONS = ("fixed", "pressure-compensated")
CONTROL_FIXED = float(CONTROL_OPTIONS.index("fixed"))
CONTROL_COMPENSATED = float(CONTROL_OPTIONS.index("pressure-compensated"))
#: The relief valve's margin above the compensator setting when the pump is pressure
#: compensated: the relief is then a safety valve (hydsize choice, docs/simulation.md).
RELIEF_MARGIN = 0.10
#: Viscosity at which the default pump leakage coefficient holds [m²/s] (an assumption:
#: ISO VG 46 at 40 °C; the volumetric efficiency behind it comes with no fluid temperature).
PUMP_LEAKAGE_REFERENCE_VISCOSITY = 46.0e-6
#: ``ripple`` options.
RIPPLE_OPTIONS = ("off", "thesis")
RIPPLE_OFF = float(RIPPLE_OPTIONS.index("off"))
RIPPLE_THESIS = float(RIPPLE_OPTIONS.index("thesis"))
#: Relative amplitude of the thesis's chamber-volume variation V_P0 (1 ± 0.95 sin ω t)
#: ((3.19)–(3.21), docs/model.md §2 item 5).
THESIS_RIPPLE_AMPLITUDE = 0.95


@dataclass(frozen=True)
class PumpParameters:
    """Fixed-displacement pump (docs/model.md §3.4)."""

    displacement: float = param(unit="m**3", display="cm**3",
                                doc="geometric displacement D per revolution")
    speed: float = param(unit="revolution/s", display="rpm", doc="shaft speed n")
    suction_port_area: float = param(unit="m**2", display="cm**2", doc="suction port area")
    outlet_port_area: float = param(unit="m**2", display="cm**2", doc="outlet port area")
    chamber_volume: float = param(unit="m**3", display="L",
                                  doc="volume V_P0 of each of the suction and delivery chambers")
    leakage_coefficient: float = param(
        5.4e-13, unit="m**3/s/Pa", display="m**3/s/Pa",
        doc="internal leakage coefficient K_leak (3.22): q_leak = K_leak (p_out − p_in)",
        source="hydsize choice (3.23): volumetric efficiency 0.97 at the A10VO's 250 bar "
               "nominal pressure (RE 92703 p.1) for 18 cm³ at 1500 rpm: "
               "0.03·4.5e-4 m³/s / 2.5e7 Pa; no catalogue volumetric data (catalog-sources.md)",
        plausible=(1.8e-13, 9.0e-13, "volumetric efficiency 0.99 … 0.95 at 250 bar instead of "
                                     "the assumed 0.97 (same rule)"))
    leakage_reference_viscosity: float = param(
        PUMP_LEAKAGE_REFERENCE_VISCOSITY, unit="m**2/s", display="mm**2/s",
        doc="kinematic viscosity ν_ref at which leakage_coefficient holds; the laminar "
            "leakage scales by ν_ref/ν",
        source="ASSUMED: 46 mm²/s (ISO VG 46 at 40 °C); the volumetric efficiency behind "
               "leakage_coefficient comes with no fluid temperature",
        plausible=(28.8e-6, 50.6e-6, "a mineral oil of ISO VG 32 or 46 at 40 °C, within the "
                                     "ISO 3448 grade limits"))
    startup_ramp_time: float = param(
        0.1, unit="s", display="s",
        doc="time the motor takes to reach speed in an initial='startup' run (C¹ ramp)",
        source="hydsize choice: an electric motor starts in a fraction of a second; the "
               "thesis does not model the start-up",
        plausible=(0.05, 0.5, "a direct-on-line start of a small motor to a soft start"))
    control: float = param(
        "fixed", unit="1", display="1", choices=CONTROL_OPTIONS,
        doc='"fixed" displacement, or "pressure-compensated": the swash plate destrokes as the '
            "delivery pressure rises through compensator_setting … + compensator_band",
        source="hydsize choice: fixed, as the thesis's model; the thesis's first future work "
               "and its A10VO (DR pressure controller, RE 92703 p.10) are variable")
    compensator_setting: float = param(
        70e5, unit="Pa", display="bar",
        doc="compensator setting p_c, gauge: full displacement up to p_c",
        source="thesis supply pressure p_S = 70 bar (the design sets it from the requirements)")
    compensator_band: float = param(
        3e5, unit="Pa", display="bar",
        doc="pressure rise Δp_c over which the displacement falls from full to zero",
        source="hydsize assumption: 3 bar; the DR controller's static characteristic "
               "(RE 92703 p.10) was not reachable in a public copy",
        plausible=(1e5, 6e5, "a third to twice the assumed 3 bar"))
    compensator_time_constant: float = param(
        0.02, unit="s", display="ms",
        doc="first-order time constant τ_c of the swash plate following the compensator",
        source="hydsize assumption: 20 ms; Rexroth's DR response times (RE 92703) were not "
               "reachable in a public copy",
        plausible=(0.01, 0.05, "half to 2.5 × the assumed 20 ms"))
    ripple: float = param(
        "off", unit="1", display="1", choices=RIPPLE_OPTIONS,
        doc='chamber capacitances: "off" constant V_P0; "thesis" V_P0 (1 ± 0.95 sin 2πn t) as '
            "(3.19)–(3.21), capacitance only",
        source="hydsize choice: off (docs/model.md §2 item 5: the thesis's variation has no "
               "matching dV/dt term); the thesis form is an option")

    def __post_init__(self) -> None:
        """Check every parameter's range and choice."""
        check_range(self, "displacement", low=0.0, high=1e-2)
        check_range(self, "speed", low=0.0, high=1e3)
        check_range(self, "suction_port_area", low=0.0, high=1.0)
        check_range(self, "outlet_port_area", low=0.0, high=1.0)
        check_range(self, "chamber_volume", low=0.0, high=1.0)
        check_range(self, "leakage_coefficient", low=0.0, low_inclusive=True, high=1e-8)
        check_range(self, "leakage_reference_viscosity", low=1e-7, low_inclusive=True,
                    high=1e-1)
        check_range(self, "startup_ramp_time", low=0.0, low_inclusive=True, high=100.0)
        check_choice(self, "ripple")
        check_choice(self, "control")
        check_range(self, "compensator_setting", low=0.0, high=1e9)
        check_range(self, "compensator_band", low=0.0, high=1e8)
        check_range(self, "compensator_time_constant", low=0.0, high=10.0)


@kernel
def speed_factor(time: float, ramp_time: float) -> float:
    """Return the fraction of full speed at ``time`` [s] of a start-up ramp of ``ramp_time`` [s] (0: none).

    Parameters
    ----------
    time : float
        Time t [s].
    ramp_time : float
        Duration of the start-up ramp [s]; ≤ 0: no ramp.

    Returns
    -------
    float
        Fraction of full speed [-] in [0, 1].
    """
    if ramp_time <= 0.0:
        return 1.0
    return smoothstep(time / ramp_time)


@kernel
def geometric_flow(displacement: float, speed: float) -> float:
    """Return the geometric delivery D · n [m³/s] (3.17).

    Parameters
    ----------
    displacement : float
        Displacement D [m³/rev].
    speed : float
        Shaft speed n [rev/s].

    Returns
    -------
    float
        D · n [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.17).
    """
    return displacement * speed


@kernel
def leakage_flow(coefficient: float, p_out: float, p_in: float) -> float:
    """Return the internal leakage K_leak (p_out − p_in) [m³/s] (3.22).

    Parameters
    ----------
    coefficient : float
        Leakage coefficient K_leak [m³/(s·Pa)] at the fluid's viscosity.
    p_out, p_in : float
        Delivery and suction chamber pressures [Pa, gauge].

    Returns
    -------
    float
        q_leak [m³/s], delivery → suction.

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.22).
    """
    return coefficient * (p_out - p_in)  # Eq. (3.22)


@kernel
def ripple_factor(time: float, speed: float, amplitude: float) -> float:
    """Return a sin(2π n t) [-], the relative chamber-volume variation of (3.19)–(3.21) (0: off).

    Parameters
    ----------
    time : float
        Time t [s].
    speed : float
        Shaft speed n [rev/s].
    amplitude : float
        Amplitude a [-] (0: off).

    Returns
    -------
    float
        a sin(2π n t) [-].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.19)–(3.21).
    """
    if amplitude == 0.0:
        return 0.0
    return amplitude * math.sin(2.0 * math.pi * speed * time)


@kernel
def compensator_target(delivery_pressure: float, setting: float, band: float) -> float:
    """Return the steady displacement fraction ε_ss [-] of the pressure compensator.

    At ``delivery_pressure`` [Pa gauge]: 1 up to ``setting``, 0 from ``setting + band`` on, a
    C¹ ramp between.

    Parameters
    ----------
    delivery_pressure : float
        Delivery pressure p_out [Pa, gauge].
    setting : float
        Compensator setting p_c [Pa, gauge].
    band : float
        Width of the ramp Δp_c [Pa].

    Returns
    -------
    float
        ε_ss [-] in [0, 1].
    """
    return 1.0 - smoothstep((delivery_pressure - setting) / band)


@kernel
def swash_rate(fraction: float, target: float, time_constant: float) -> float:
    """Return dε/dt [1/s] of the swash plate, first order towards ``target`` (docs/simulation.md).

    Parameters
    ----------
    fraction : float
        Displacement fraction ε [-].
    target : float
        Steady fraction ε_ss [-] (:func:`compensator_target`).
    time_constant : float
        Time constant of the swash plate [s].

    Returns
    -------
    float
        dε/dt [1/s].
    """
    return (target - fraction) / time_constant


@kernel
def compensator_target_slope(delivery_pressure: float, setting: float, band: float) -> float:
    """Return dε_ss/dp_out [1/Pa] of :func:`compensator_target`.

    −smoothstep'((p − p_c)/Δp_c)/Δp_c, i.e. −6 s (1 − s)/Δp_c inside the band (s the
    fraction of the band), 0 outside.

    Parameters
    ----------
    delivery_pressure : float
        Delivery pressure p_out [Pa, gauge].
    setting : float
        Compensator setting p_c [Pa, gauge].
    band : float
        Width of the ramp Δp_c [Pa].

    Returns
    -------
    float
        dε_ss/dp_out [1/Pa].
    """
    return -smoothstep_slope((delivery_pressure - setting) / band) / band
