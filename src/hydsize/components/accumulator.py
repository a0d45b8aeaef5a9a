"""Gas-charged accumulator (docs/model.md §3.3, (3.11)–(3.16)).

**The charge** (issue 19).  A sealed gas charge has a fixed amount of gas: its pre-charge is
an **absolute** pressure p_0 stated at the temperature it was charged at, T_0 (20 °C unless the
requirements say otherwise).  At a gas temperature T the empty accumulator's gas is at

    p_0(T) = p_0 · T / T_0                                   (isochoric; HYDAC FPU manual §4.1)

absolute, whatever the ambient: at altitude the gauge pre-charge *rises* by the fall of the
ambient pressure, and at −40 °C a 67.5 bar (gauge, at 20 °C) charge falls to ≈ 53.5 bar.

**The one gas law** (sizing and simulation).  The gas reaches its working state slowly,
isothermally at T (p V_g = p_0(T) V_0, the pump charging it over seconds to minutes), and
moves quickly about that reference state (p_ref, V_ref) on the adiabat

    (p_g + p_amb) V_g^γ = p_ref V_ref^γ,   V_g = V_0 − V_acc                    (3.12), (3.13)

with p_ref V_ref = p_0(T) V_0.  The simulation's reference state is its initial state: on the
isotherm at the initial p_S for the pressurised equilibrium; the pre-charge itself (p_ref =
p_0(T), V_ref = V_0) for a start from rest, whose fill is quick.  The sizing's is the working
pressure (:func:`delivery_factor`).

Inlet flow (3.16) q_acc = c_d A_acc √(2/ρ) s(p_S − p_g), dV_acc/dt = q_acc.  When the fluid
volume is zero the bellows rests on its stop and no fluid can leave: an outflow is scaled by
a C¹ ramp over the first ``empty_volume`` of fluid (hydsize regularisation of "empty passes
no flow").  The inlet area comes from the inlet diameter (docs/model.md §2 item 3).

With ``oil_compressibility = "on"`` the oil held in the accumulator is compressible as in
(3.15): q_acc = dV_acc/dt + V_acc/β · dp_g/dt with dp_g/dt = k_g dV_acc/dt and the gas
stiffness k_g = dp_g/dV_acc = γ (p_g + p_amb)/(V_0 − V_acc), so
dV_acc/dt = q_acc / (1 + V_acc k_g / β).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_choice, check_range, param
from hydsize.components.orifice import smoothstep, smoothstep_slope

#: ``oil_compressibility`` options.
OIL_COMPRESSIBILITY_OPTIONS = ("off", "on")
OIL_COMPRESSIBILITY_OFF = float(OIL_COMPRESSIBILITY_OPTIONS.index("off"))
OIL_COMPRESSIBILITY_ON = float(OIL_COMPRESSIBILITY_OPTIONS.index("on"))


@dataclass(frozen=True)
class AccumulatorParameters:
    """Gas accumulator (docs/model.md §3.3)."""

    gas_volume: float = param(unit="m**3", display="L", doc="gas volume V_0 at pre-charge (3.12)")
    precharge_pressure_abs: float = param(
        unit="Pa", display="bar",
        doc="gas pre-charge p_0, ABSOLUTE, at charging_temperature (3.12)")
    inlet_diameter: float = param(unit="m", display="mm",
                                  doc="inlet opening diameter; area π d²/4 (docs/model.md §2 item 3)")
    charging_temperature: float = param(
        293.15, unit="K", display="degC",
        doc="gas temperature T_0 at which the pre-charge was set",
        source="hydsize default 20 °C, a design value ([accumulator] charging_temperature in "
               "the requirements); HYDAC FPU charging unit manual p.44 §4.1: a pre-charge is "
               "stated at its charging temperature, p_0(t) = p_0(t_0)·(t + 273)/(t_0 + 273)")
    gas_temperature: float = param(
        293.15, unit="K", display="degC",
        doc="gas temperature T of the run; the pre-charge there is p_0·T/T_0 (absolute)",
        source="the run's fluid temperature when the environment names one (the design writes "
               "[environment] fluid_temperature; --fluid-temperature and the envelope set it), "
               "else the charging temperature (no correction)")
    polytropic_exponent: float = param(
        1.4, unit="1", display="1", doc="polytropic exponent γ (1.4 adiabatic, 1.0 isothermal)",
        source="docs/model.md §3.3: γ = 1.4 (adiabatic nitrogen)",
        plausible=(1.0, 1.4, "isothermal (slow) to adiabatic (fast) nitrogen"))
    oil_compressibility: float = param(
        "off", unit="1", display="1", choices=OIL_COMPRESSIBILITY_OPTIONS,
        doc='compressibility of the oil inside the accumulator (3.15): "off" or "on"',
        source="hydsize choice: off, the gas dominates (0.3 % of the accumulator's compliance "
               "at the thesis's 75 bar)")

    def __post_init__(self) -> None:
        """Check every parameter's range and choice."""
        check_range(self, "gas_volume", low=0.0, high=10.0)
        check_range(self, "precharge_pressure_abs", low=0.0, high=1e9)
        check_range(self, "charging_temperature", low=0.0, high=1000.0)
        check_range(self, "gas_temperature", low=0.0, high=1000.0)
        check_range(self, "inlet_diameter", low=0.0, high=1.0)
        check_range(self, "polytropic_exponent", low=1.0, low_inclusive=True, high=1.67)
        check_choice(self, "oil_compressibility")

    @property
    def inlet_area(self) -> float:
        """Inlet area π d²/4 [m²] (docs/model.md §2 item 3: 1.27e-4 m² for 12.7 mm)."""
        return math.pi * self.inlet_diameter**2 / 4.0

    @property
    def precharge_at_gas_temperature(self) -> float:
        """Return p_0(T) = p_0 · T/T_0 [Pa, ABSOLUTE], the empty accumulator's gas at the run's gas temperature.

        Isochoric; HYDAC FPU manual p.44 §4.1.
        """
        return precharge_at(self.precharge_pressure_abs, self.charging_temperature,
                            self.gas_temperature)


def precharge_at(precharge_abs: float, charging_temperature: float,
                 gas_temperature: float) -> float:
    """Return the pre-charge p_0(T) [Pa abs] at gas temperature T [K] of a charge p_0 [Pa abs] set at T_0 [K].

    p_0 T/T_0 (a sealed gas at constant volume; HYDAC FPU manual p.44 §4.1, in absolute
    pressure and temperature).

    Parameters
    ----------
    precharge_abs : float
        Pre-charge p_0 as set at T_0 [Pa, absolute].
    charging_temperature : float
        Charging temperature T_0 [K].
    gas_temperature : float
        Gas temperature T [K].

    Returns
    -------
    float
        p_0(T) [Pa, absolute].

    References
    ----------
    HYDAC, FPU charging unit manual, p. 44, §4.1.

    Examples
    --------
    >>> round(precharge_at(67.5e5 + 101325.0, 293.15, 233.15) / 1e5 - 1.01325, 2)  # −40 °C
    53.48
    """
    return precharge_abs * gas_temperature / charging_temperature


def reference_state(precharge_abs: float, gas_volume: float,
                    pressure_abs: float) -> tuple[float, float]:
    """Return (p_ref [Pa abs], V_ref [m³]), the gas charged slowly (isothermally) to ``pressure_abs``.

    The gas starts from its pre-charge p_0 [Pa abs] (at the gas temperature); at or below the
    pre-charge the reference state is the pre-charge itself (empty accumulator).

    Parameters
    ----------
    precharge_abs : float
        Pre-charge p_0 at the gas temperature [Pa, absolute].
    gas_volume : float
        Gas volume at pre-charge V_0 [m³].
    pressure_abs : float
        Pressure of the charge [Pa, absolute].

    Returns
    -------
    tuple of float
        (p_ref [Pa, absolute], V_ref [m³]).
    """
    if pressure_abs <= precharge_abs:
        return precharge_abs, gas_volume
    return pressure_abs, gas_volume * precharge_abs / pressure_abs


def delivery_factor(precharge_abs: float, reference_abs: float, high_abs: float,
                    low_abs: float, gamma: float) -> float:
    """Return the fluid delivered per unit gas volume V_0 between ``high_abs`` and ``low_abs`` [-].

    The one gas law of this module: charged isothermally to p_ref (V_ref = V_0 p_0/p_ref),
    delivering on the adiabat through it, V_g(p) = V_ref (p_ref/p)^{1/γ}, so

        ΔV / V_0 = (p_0/p_ref) [(p_ref/p_low)^{1/γ} − (p_ref/p_high)^{1/γ}],

    absolute pressures [Pa]; ``high`` is capped at p_ref and ``low`` floored at p_0 (below
    its pre-charge the accumulator is empty).

    Parameters
    ----------
    precharge_abs : float
        Pre-charge p_0 at the gas temperature [Pa, absolute].
    reference_abs : float
        Pressure of the isothermal charge p_ref [Pa, absolute].
    high_abs, low_abs : float
        Pressures between which the accumulator delivers [Pa, absolute].
    gamma : float
        Polytropic exponent γ [-].

    Returns
    -------
    float
        ΔV / V_0 [-] (0 when the range is empty).

    Examples
    --------
    >>> round(delivery_factor(68.5e5, 76e5, 76e5, 68.5e5, 1.4), 4)
    0.0694
    """
    hi = min(high_abs, reference_abs)
    lo = max(low_abs, precharge_abs)
    if hi <= lo:
        return 0.0
    return (precharge_abs / reference_abs) * ((reference_abs / lo) ** (1.0 / gamma)
                                              - (reference_abs / hi) ** (1.0 / gamma))


@kernel
def gas_pressure(fluid_volume: float, gas_volume: float, reference_pressure_abs: float,
                 reference_gas_volume: float, gamma: float, ambient: float) -> float:
    """Return the gas pressure p_g [Pa gauge] at fluid volume V_acc [m³] on the adiabat (3.12), (3.13).

    The adiabat passes through the reference state (p_ref [Pa abs], V_ref [m³]); absolute
    pressures inside.

    Parameters
    ----------
    fluid_volume : float
        Fluid volume in the accumulator V_acc [m³].
    gas_volume : float
        Gas volume at pre-charge V_0 [m³].
    reference_pressure_abs : float
        p_ref [Pa, absolute].
    reference_gas_volume : float
        V_ref [m³].
    gamma : float
        Polytropic exponent γ [-].
    ambient : float
        Ambient pressure p_amb [Pa, absolute].

    Returns
    -------
    float
        p_g [Pa, gauge].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.12), (3.13).
    """
    vg = gas_volume - fluid_volume  # Eq. (3.13)
    if vg < 1e-6 * gas_volume:
        vg = 1e-6 * gas_volume  # the isentrope diverges at V_g → 0; never reached in practice
    return reference_pressure_abs * (reference_gas_volume / vg) ** gamma - ambient  # (3.12)


@kernel
def gas_stiffness(fluid_volume: float, gas_volume: float, gas_pressure_gauge: float,
                  gamma: float, ambient: float) -> float:
    """Return dp_g/dV_acc = γ (p_g + p_amb)/(V_0 − V_acc) [Pa/m³] of the isentrope (3.12).

    Parameters
    ----------
    fluid_volume : float
        Fluid volume V_acc [m³].
    gas_volume : float
        Gas volume at pre-charge V_0 [m³].
    gas_pressure_gauge : float
        Gas pressure p_g [Pa, gauge].
    gamma : float
        Polytropic exponent γ [-].
    ambient : float
        Ambient pressure p_amb [Pa, absolute].

    Returns
    -------
    float
        k_g [Pa/m³].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.12), (3.15).
    """
    vg = gas_volume - fluid_volume
    if vg < 1e-6 * gas_volume:
        vg = 1e-6 * gas_volume
    return gamma * (gas_pressure_gauge + ambient) / vg


@kernel
def accumulator_flow(coefficient_flow: float, fluid_volume: float, empty_volume: float) -> float:
    """Return the inlet flow into the accumulator [m³/s] given the orifice flow K·s(p_S − p_g) (3.16).

    An outflow (negative) fades to zero as V_acc → 0 (empty accumulator passes no flow).

    Parameters
    ----------
    coefficient_flow : float
        Orifice flow K·s(p_S − p_g) [m³/s], + into the accumulator.
    fluid_volume : float
        Fluid volume V_acc [m³].
    empty_volume : float
        Fluid volume over which an outflow is ramped to zero [m³].

    Returns
    -------
    float
        q_acc [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.16).
    """
    if coefficient_flow < 0.0:
        return coefficient_flow * smoothstep(fluid_volume / empty_volume)
    return coefficient_flow


@kernel
def gas_pressure_slope(fluid_volume: float, gas_volume: float, gas_pressure_gauge: float,
                       gamma: float, ambient: float) -> float:
    """Return dp_g/dV_acc [Pa/m³] of :func:`gas_pressure`.

    γ (p_g + p_amb)/V_g (the isentrope's stiffness, :func:`gas_stiffness`), 0 where V_g is
    held at its floor 1e-6 V_0.

    Parameters
    ----------
    fluid_volume : float
        Fluid volume V_acc [m³].
    gas_volume : float
        Gas volume at pre-charge V_0 [m³].
    gas_pressure_gauge : float
        Gas pressure p_g [Pa, gauge].
    gamma : float
        Polytropic exponent γ [-].
    ambient : float
        Ambient pressure p_amb [Pa, absolute].

    Returns
    -------
    float
        dp_g/dV_acc [Pa/m³].
    """
    vg = gas_volume - fluid_volume
    if vg < 1e-6 * gas_volume:
        return 0.0
    return gamma * (gas_pressure_gauge + ambient) / vg


@kernel
def gas_stiffness_slope(fluid_volume: float, gas_volume: float, gas_pressure_gauge: float,
                        gamma: float, ambient: float) -> float:
    """Return dk_g/dV_acc [Pa/m⁶] of :func:`gas_stiffness` k_g = γ (p_g + p_amb)/V_g.

    Along the isentrope: γ (γ + 1) (p_g + p_amb)/V_g² (dp_g/dV_acc = k_g, dV_g/dV_acc = −1);
    0 at the floor of V_g.

    Parameters
    ----------
    fluid_volume : float
        Fluid volume V_acc [m³].
    gas_volume : float
        Gas volume at pre-charge V_0 [m³].
    gas_pressure_gauge : float
        Gas pressure p_g [Pa, gauge].
    gamma : float
        Polytropic exponent γ [-].
    ambient : float
        Ambient pressure p_amb [Pa, absolute].

    Returns
    -------
    float
        dk_g/dV_acc [Pa/m⁶].
    """
    vg = gas_volume - fluid_volume
    if vg < 1e-6 * gas_volume:
        return 0.0
    return gamma * (gamma + 1.0) * (gas_pressure_gauge + ambient) / (vg * vg)


@kernel
def accumulator_flow_partials(coefficient_flow: float, fluid_volume: float,
                              empty_volume: float) -> tuple[float, float]:
    """Return (∂q_acc/∂q_or [-], ∂q_acc/∂V_acc [1/s]) of :func:`accumulator_flow`.

    For the orifice flow q_or = K s(p_S − p_g): an inflow passes as it is, (1, 0); an
    outflow is scaled by the empty ramp S(V/V_e), (S(V/V_e), q_or S'(V/V_e)/V_e).

    Parameters
    ----------
    coefficient_flow : float
        Orifice flow q_or [m³/s].
    fluid_volume : float
        Fluid volume V_acc [m³].
    empty_volume : float
        Ramp volume V_e [m³].

    Returns
    -------
    tuple of float
        (∂q_acc/∂q_or [-], ∂q_acc/∂V_acc [1/s]).
    """
    if coefficient_flow < 0.0:
        r = fluid_volume / empty_volume
        return smoothstep(r), coefficient_flow * smoothstep_slope(r) / empty_volume
    return 1.0, 0.0


def fluid_volume_at(pressure: float, p: AccumulatorParameters, ambient: float) -> float:
    """Return the fluid volume V_acc [m³] after a slow (isothermal) charge to gauge ``pressure`` [Pa].

    At the ambient ``ambient`` [Pa abs] (the reference state of :func:`reference_state`).
    Zero at or below the pre-charge (empty).

    Parameters
    ----------
    pressure : float
        Charge pressure [Pa, gauge].
    p : AccumulatorParameters
        The accumulator.
    ambient : float
        Ambient pressure [Pa, absolute].

    Returns
    -------
    float
        V_acc [m³].
    """
    _, v_ref = reference_state(p.precharge_at_gas_temperature, p.gas_volume,
                               pressure + ambient)
    return p.gas_volume - v_ref
