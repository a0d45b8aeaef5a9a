"""A Hopsan model (``.hmf``) of the sized circuit from Hopsan's default component library
(docs/export.md).

Hopsan (Linköping University; HopsanCore, the default component library and HopsanCLI are
Apache-2.0) simulates by transmission-line modelling (TLM): C-type components (volumes,
cylinders with their chambers) alternate with Q-type components (orifices, valves, pumps,
masses), each node joining one C-type component to Q-type ones.  hydsize's circuit
(docs/model.md §3) maps onto that structure node for node:

* node S is chamber 2 of a ``HydraulicCylinderC`` standing for the bootstrap reservoir,
  whose dead volume carries the supply line, and node T its chamber 1, with the return
  line: both volumes vary with the piston as hydsize's do;
* the pump's suction and delivery chambers and the relief valve's chamber are
  ``HydraulicVolumeMultiPort``; the pump ports, the relief inlet and the pilot leakage are
  ``HydraulicTurbulentOrifice``, the spool's leakages ``HydraulicLaminarOrifice`` (or
  turbulent ones with ``internal_leakage_law = "orifice"``);
* the servo valve is a ``Hydraulic43Valve`` (spool as a 2nd-order transfer function), the
  cylinder a ``HydraulicSymmetricCylinderC`` with a ``MechanicTranslationalMass``, the
  bootstrap piston a ``MechanicTranslationalMassWithCoulombFriction``, the load a
  ``MechanicForceTransformer``, the controller a ``SignalPID``.

Every value comes from the :class:`~hydsize.simulation.parameters.CircuitParameters` given;
the start values are hydsize's pressurised equilibrium
(:func:`hydsize.simulation.run.equilibrium_state`, ``hydsize simulate --initial
equilibrium``).  What a Hopsan component cannot represent exactly is a
:class:`Difference`, written into the model's description and returned; a design option
with no Hopsan equivalent at all is a difference of kind ``"no-equivalent"``.

Building is pure: :func:`build_hopsan_model` returns the model and touches no file;
:func:`hydsize.workflows.export.export` checks the output, builds and writes it (``hydsize
export``, ``Design.export_hopsan``).

Pressures are gauge (0 Pa = ambient), as in hydsize; Hopsan's components clamp pressures
at 0 Pa.

References
----------
Hopsan, github.com/Hopsan/hopsan (default component library, HopsanCore 2.24).
P. Krus, A. Jansson, J.-O. Palmberg, K. Weddfelt, "Distributed Simulation of
Hydromechanical Systems", 3rd Bath International Fluid Power Workshop, 1990 (TLM).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hydsize.components.accumulator import OIL_COMPRESSIBILITY_ON
from hydsize.components.cylinder import FRICTION_POLYNOMIAL
from hydsize.components.orifice import orifice_coefficient
from hydsize.components.pump import CONTROL_COMPENSATED, RIPPLE_THESIS
from hydsize.components.relief_valve import (
    AREA_THESIS,
    FLOW_FORCE_ON,
    SPRING_CHAMBER_TANK,
    throttle_area,
)
from hydsize.components.reservoir import seal_coulomb_force
from hydsize.components.servo_valve import LEAKAGE_LAMINAR
from hydsize.errors import InputError
from hydsize.fluid import laminar_viscosity_factor
from hydsize.simulation import model
from hydsize.simulation.parameters import LOAD_RETRACTION_OPPOSED, CircuitParameters
from hydsize.simulation.run import ScenarioArrays, equilibrium_state
from hydsize.simulation.scenario_names import PROFILES
from hydsize.simulation.scenarios import STEP, Scenario, scenario_named
from hydsize.simulation.states import (
    E_INT,
    N_SIGNALS,
    N_STATES,
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    S_U_N,
    STATE_NAMES,
    U_C,
    V_ACC,
    X_C,
    X_R,
    X_RV,
)

#: The library every component comes from, as the .hmf names it.
LIBRARY = "HopsanDefaultComponentLibrary"
#: Hopsan version the exported files are written for (and were verified with).
HOPSAN_VERSION = "2.24.0"
HMF_VERSION = "0.4"
#: Fixed TLM time step [s].  hydsize choice: 10 µs, about 1/200 of the spool's period at
#: 87 Hz; halving it moves the round-trip settling times by < 0.01 % and the hold pressures
#: not at all (thesis-as-built, docs/export.md).
TIMESTEP = 1e-5
#: Interval of the logged samples [s] (hydsize choice: 1 ms), at most MAX_LOG_SAMPLES.
LOG_INTERVAL = 1e-3
MAX_LOG_SAMPLES = 100_001
#: Low-pass coefficient α of the TLM volumes (Hopsan's default, damps standing waves).
VOLUME_WAVE_FILTER = 0.1
#: Spool stroke standing for the full opening u = 1 [m].  A representation convention:
#: hydsize models the valve's opening, not its spool (docs/model.md §3.2); the spool
#: diameter is set so that this stroke opens K_edge.
SPOOL_STROKE = 1e-3

APPROXIMATION = "approximation"
NO_EQUIVALENT = "no-equivalent"

#: Ports (power ports, and the signal ports of the input and output variables the export
#: connects or maps) and parameters (name → SI unit as written in the .hmf) of the
#: default-library components the export uses, read from each component's source in Hopsan
#: (``configure()`` of componentLibraries/defaultLibrary/**/<typename>.hpp).  "-" is
#: dimensionless.
HOPSAN_PORTS: dict[str, tuple[str, ...]] = {
    "HydraulicVolumeMultiPort": ("P1",),
    "HydraulicTurbulentOrifice": ("P1", "P2"),
    "HydraulicLaminarOrifice": ("P1", "P2"),
    "HydraulicFixedDisplacementPump": ("P1", "P2"),
    "HydraulicPressureReliefValveG": ("P1", "P2", "xv"),
    "HydraulicAckumulator": ("P1", "xmp", "pa", "Va", "vmp"),
    "HydraulicCylinderC": ("P1", "P2", "P3"),
    "HydraulicSymmetricCylinderC": ("P1", "P2", "P3"),
    "Hydraulic43Valve": ("PP", "PT", "PA", "PB", "in", "xv"),
    "MechanicTranslationalMass": ("P1", "P2"),
    "MechanicTranslationalMassWithCoulombFriction": ("P1", "P2"),
    "MechanicForceTransformer": ("P1", "F"),
    "MechanicPositionSensor": ("P1", "out"),
    "SignalPID": ("yref", "y", "dy", "u", "Ierr", "uI"),
    "SignalGain": ("in", "out"),
    "SignalAdd": ("in1", "in2", "out"),
    "SignalStep": ("out",),
    "SignalConstant": ("y",),
    "SignalTime": ("out",),
    "Signal1DLookupTable": ("in", "out"),
}
HOPSAN_PARAMETERS: dict[str, dict[str, str]] = {
    "HydraulicVolumeMultiPort": {"V#Value": "m^3", "Beta_e#Value": "Pa", "alpha#Value": "-",
                                 "P1#Pressure": "Pa", "P1#Flow": "m^3/s"},
    "HydraulicTurbulentOrifice": {"A#Value": "m^2", "C_q#Value": "-", "rho#Value": "kg/m^3"},
    "HydraulicLaminarOrifice": {"Kc#Value": "m^5/Ns"},
    "HydraulicFixedDisplacementPump": {"n_p#Value": "rad/s", "D_p#Value": "m^3/rev",
                                       "C_lp#Value": "m^3/(s*Pa)"},
    "HydraulicPressureReliefValveG": {
        "pref#Value": "Pa", "rho#Value": "kg/m^3", "visc#Value": "Pa*s", "Dv#Value": "m",
        "frac#Value": "-", "Bv#Value": "N*s/m", "Xvmax#Value": "m", "Cq#Value": "-",
        "phi#Value": "rad", "ks#Value": "N/m", "p0#Value": "Pa", "xv#Value": "m"},
    "HydraulicAckumulator": {"V0#Value": "m^3", "Kca#Value": "m^3/(s*Pa)", "kappa#Value": "-",
                             "p0#Value": "Pa", "xmp#Value": "-", "pa#Value": "Pa",
                             "Va#Value": "m^3", "vmp#Value": "1/s"},
    "HydraulicCylinderC": {
        "A_1#Value": "m^2", "A_2#Value": "m^2", "s_l#Value": "m", "V_1#Value": "m^3",
        "V_2#Value": "m^3", "B_p#Value": "N*s/m", "Beta_e#Value": "Pa",
        "c_leak#Value": "m^3/(s*Pa)", "use_sl": "-", "P1#Pressure": "Pa", "P1#Flow": "m^3/s",
        "P2#Pressure": "Pa", "P2#Flow": "m^3/s", "P3#Position": "m", "P3#Velocity": "m/s",
        "P3#EquivalentMass": "kg"},
    "HydraulicSymmetricCylinderC": {
        "A#Value": "m^2", "s_l#Value": "m", "V_1#Value": "m^3", "V_2#Value": "m^3",
        "B_p#Value": "N*s/m", "Beta_e#Value": "Pa", "c_leak#Value": "m^3/(s*Pa)",
        "use_sl": "-", "P1#Pressure": "Pa", "P1#Flow": "m^3/s", "P2#Pressure": "Pa",
        "P2#Flow": "m^3/s", "P3#Position": "m", "P3#Velocity": "m/s",
        "P3#EquivalentMass": "kg"},
    "Hydraulic43Valve": {
        "xv#Value": "m", "C_q#Value": "-", "rho#Value": "kg/m^3", "d#Value": "m",
        "f_pa#Value": "-", "f_pb#Value": "-", "f_at#Value": "-", "f_bt#Value": "-",
        "x_pa#Value": "m", "x_pb#Value": "m", "x_at#Value": "m", "x_bt#Value": "m",
        "x_vmax#Value": "m", "omega_h": "rad/s", "delta_h": "-"},
    "MechanicTranslationalMass": {"m": "kg", "B#Value": "N*s/m", "k#Value": "N/m"},
    "MechanicTranslationalMassWithCoulombFriction": {"m": "kg", "b#Value": "N*s/m",
                                                     "f_s#Value": "N", "f_k#Value": "N"},
    "MechanicForceTransformer": {"F#Value": "N", "P1#Position": "m", "P1#Velocity": "m/s",
                                 "P1#EquivalentMass": "kg"},
    "MechanicPositionSensor": {},
    "SignalPID": {"Kp#Value": "V/m", "KI#Value": "V/(m*s)", "Kd#Value": "V*s/m",
                  "umin#Value": "V", "umax#Value": "V", "dy#Value": "m/s", "u#Value": "V",
                  "Ierr#Value": "m", "uI#Value": "V"},
    "SignalGain": {"k#Value": "m/V"},
    "SignalAdd": {},
    "SignalStep": {"y_0#Value": "m", "y_A#Value": "m", "t_step#Value": "s"},
    "SignalConstant": {"y#Value": "m"},
    "SignalTime": {},
    "Signal1DLookupTable": {"text": "-", "csvsep": "-", "inid": "-", "outid": "-"},
}


#: Where each simulation parameter of a design goes in the model ("section.field" → the
#: Hopsan component and parameter, or the difference that says why it has no place).
#: tests/test_export_hopsan.py asks for every field of CircuitParameters here, so that a
#: parameter added to hydsize's model gets a mapping or a stated difference.
PARAMETER_USE: dict[str, str] = {
    "fluid.bulk_modulus": "Beta_e of every volume and cylinder",
    "fluid.density": "rho of every orifice and valve",
    "fluid.discharge_coefficient": "C_q of every orifice and valve",
    "fluid.kinematic_viscosity": "Relief_valve visc; the laminar leakages' ν_ref/ν (Leak_* Kc, "
                                 "Pump C_lp)",
    "cylinder.piston_area": "Cylinder A",
    "cylinder.stroke": "Cylinder s_l; the position offset L/2",
    "cylinder.moving_mass": "Piston_mass m",
    "cylinder.dead_volume": "Cylinder V_1, V_2",
    "cylinder.viscous_friction": "Cylinder B_p",
    "cylinder.friction_model": "difference 'cylinder friction' when polynomial",
    "cylinder.friction_blend_velocity": "polynomial friction only (no Hopsan equivalent)",
    "cylinder.area_ratio": "HydraulicCylinderC A_2 = A_1 / φ (a differential cylinder)",
    "servo_valve.rated_flow": "Servo_valve d (K_edge)",
    "servo_valve.natural_frequency": "Servo_valve omega_h",
    "servo_valve.rated_pressure_drop": "Servo_valve d (K_edge)",
    "servo_valve.damping_ratio": "Servo_valve delta_h",
    "servo_valve.nominal_signal": "Volt_to_spool k",
    "servo_valve.internal_leakage_coefficient": "Leak_PA, Leak_AT, Leak_PB, Leak_BT Kc "
                                                "(laminar) or A (orifice law)",
    "servo_valve.pilot_leakage_coefficient": "Leak_pilot A (an orifice law, not ν-scaled)",
    "servo_valve.internal_leakage_law": "Leak_* HydraulicLaminarOrifice (\"laminar\") or "
                                        "HydraulicTurbulentOrifice (\"orifice\")",
    "servo_valve.leakage_test_pressure": "Leak_* Kc = K_vin/√Δp_test · ν_ref/ν (laminar)",
    "servo_valve.leakage_reference_viscosity": "Leak_* Kc = K_vin/√Δp_test · ν_ref/ν (laminar)",
    "servo_valve.flow_ratio": "Servo_valve f_pb, f_bt = 1/r; the leakage split 2r/(1+r) : 2/(1+r)",
    "accumulator.gas_volume": "Accumulator V0",
    "accumulator.precharge_pressure_abs": "Accumulator p0 = p_0 T/T_0 − p_amb; difference "
                                          "'accumulator gas law'",
    "accumulator.charging_temperature": "Accumulator p0 (T_0 of p_0 T/T_0)",
    "accumulator.gas_temperature": "Accumulator p0 (T of p_0 T/T_0)",
    "accumulator.inlet_diameter": "Accumulator Kca (secant rule)",
    "accumulator.polytropic_exponent": "Accumulator kappa",
    "accumulator.oil_compressibility": "difference 'accumulator' when on",
    "pump.displacement": "Pump D_p; Accumulator Kca",
    "pump.speed": "Pump n_p; Accumulator Kca",
    "pump.suction_port_area": "Suction_port A",
    "pump.outlet_port_area": "Pump_outlet_port A",
    "pump.chamber_volume": "Pump_suction_chamber, Pump_delivery_chamber V",
    "pump.leakage_coefficient": "Pump C_lp",
    "pump.leakage_reference_viscosity": "Pump C_lp (× ν_ref/ν, laminar)",
    "pump.startup_ramp_time": "used by a run from rest only; the model starts at the "
                              "pressurised hold",
    "pump.control": "difference 'pump' when pressure-compensated",
    "pump.compensator_setting": "pressure-compensated pump only (no Hopsan equivalent)",
    "pump.compensator_band": "pressure-compensated pump only (no Hopsan equivalent)",
    "pump.compensator_time_constant": "pressure-compensated pump only (no equivalent)",
    "pump.ripple": "difference 'pump' when thesis",
    "relief_valve.cracking_pressure": "Relief_valve pref",
    "relief_valve.inlet_orifice_area": "Relief_inlet A",
    "relief_valve.poppet_mass": "difference 'relief valve poppet' (massless); Bv",
    "relief_valve.chamber_volume": "Relief_chamber V",
    "relief_valve.seat_diameter": "Relief_valve Dv, frac, Xvmax",
    "relief_valve.cone_angle": "Relief_valve frac, phi, Xvmax",
    "relief_valve.spring_stiffness": "Relief_valve ks; Bv",
    "relief_valve.damping_ratio": "Relief_valve Bv",
    "relief_valve.area_law": "difference 'relief valve' when thesis",
    "relief_valve.flow_force": "Relief_valve phi, frac",
    "relief_valve.flow_force_coefficient": "Relief_valve phi = arccos(κ cos(α/2)), frac; "
                                           "difference 'relief valve flow force' above "
                                           "1/cos(α/2)",
    "relief_valve.spring_chamber": "Relief_valve pref",
    "reservoir.low_pressure_area": "Reservoir A_1",
    "reservoir.high_pressure_area": "Reservoir A_2",
    "reservoir.piston_mass": "Reservoir_piston m",
    "reservoir.stroke": "Reservoir s_l",
    "reservoir.dead_volume_low": "Reservoir V_1",
    "reservoir.dead_volume_high": "Reservoir V_2",
    "reservoir.damping_ratio": "difference 'bootstrap oil column'",
    "reservoir_seals.friction_coefficient": "Reservoir_piston f_k, f_s (F_C at the hold "
                                            "pressures)",
    "reservoir_seals.contact_width": "Reservoir_piston f_k, f_s (F_C at the hold pressures)",
    "reservoir_seals.squeeze_stress": "Reservoir_piston f_k, f_s (F_C at the hold pressures)",
    "reservoir_seals.breakaway_ratio": "Reservoir_piston f_s",
    "reservoir_seals.stribeck_velocity": "difference 'bootstrap seal friction'",
    "reservoir_seals.viscous_friction": "Reservoir_piston b (× the sealed circumference)",
    "reservoir_seals.presliding_displacement": "difference 'bootstrap seal friction'",
    "reservoir.initial_fill": "start value x_R (the equilibrium)",
    "controller.proportional_gain": "PI_controller Kp",
    "controller.integral_gain": "PI_controller KI",
    "controller.output_limit": "PI_controller umin, umax",
    "lines.supply_volume": "Reservoir V_2",
    "lines.return_volume": "Reservoir V_1",
    "lines.suction_volume": "Pump_suction_chamber V",
    "lines.cylinder_line_volume": "Cylinder V_1, V_2",
    "lines.suction_line_length": "difference 'suction line' when > 0",
    "lines.suction_line_bore": "suction line loss only (no Hopsan equivalent)",
    "lines.suction_line_roughness": "suction line loss only (no Hopsan equivalent)",
    "load.external_force": "Load F",
    "load.retraction": "difference 'retraction load' when \"opposed\"",
    "load.retraction_force": "difference 'retraction load' (no Hopsan equivalent)",
    "load.altitude": "difference 'accumulator gas law' (ambient pressure)",
    "numerics.transition_pressure": "Relief_valve p0; difference 'orifice law'",
    "numerics.end_stop_stiffness": "difference 'end stops'",
    "numerics.seat_stiffness": "difference 'relief valve poppet' (a hard limit at 0)",
    "numerics.contact_damping_ratio": "difference 'end stops'",
    "numerics.contact_smoothing_depth": "difference 'end stops'",
    "numerics.accumulator_empty_volume": "difference 'accumulator gas law' (Hopsan's limits)",
}


@dataclass(frozen=True)
class Parameter:
    """One ``<parameter>`` of a component: name, value (SI), unit, and where it came from."""

    name: str
    value: float | bool | str | int
    unit: str
    source: str = ""

    @property
    def hmf_type(self) -> str:
        if isinstance(self.value, bool):
            return "bool"
        if isinstance(self.value, int):
            return "integer"
        if isinstance(self.value, str):
            return "textblock" if "\n" in self.value else "string"
        return "double"

    def json_value(self) -> float | bool | str | int:
        """The value, a table (text block) as the number of its rows."""
        if isinstance(self.value, str) and "\n" in self.value:
            return f"table of {self.value.count(chr(10)) + 1} rows"
        return self.value

    def hmf_value(self) -> str:
        if isinstance(self.value, bool):
            return "true" if self.value else "false"
        if isinstance(self.value, (int, str)):
            return str(self.value)
        return repr(float(self.value))


@dataclass(frozen=True)
class Component:
    """One Hopsan component of the model: its name, default-library typename, parameters,
    what of hydsize's circuit it stands for, and its place in the GUI."""

    name: str
    typename: str
    parameters: tuple[Parameter, ...]
    represents: str
    pose: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Connection:
    """A connection ``start#port — end#port``."""

    start: str
    start_port: str
    end: str
    end_port: str


@dataclass(frozen=True)
class VariableMapping:
    """Where one of hydsize's time-series variables is in Hopsan's results.

    hydsize's value = ``scale`` × Hopsan's ``Component#Port#Variable`` + ``offset``, in the
    SI ``unit``.
    """

    variable: str
    unit: str
    hopsan: str
    scale: float = 1.0
    offset: float = 0.0
    note: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"variable": self.variable, "unit": self.unit, "hopsan": self.hopsan,
                "scale": self.scale, "offset": self.offset, "note": self.note}


@dataclass(frozen=True)
class Difference:
    """A difference between hydsize's model and the Hopsan component chosen for it.

    ``kind`` is ``"approximation"`` (the component represents the part with the stated
    difference) or ``"no-equivalent"`` (a design option Hopsan's default library cannot
    represent; ``hopsan`` says what was chosen instead).  ``keys`` are the design keys
    (``simulation.<section>.<field>``) involved.
    """

    part: str
    hydsize: str
    hopsan: str
    kind: str = APPROXIMATION
    keys: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"part": self.part, "kind": self.kind, "hydsize": self.hydsize,
                "hopsan": self.hopsan, "keys": list(self.keys)}

    def text(self) -> str:
        tag = "NO HOPSAN EQUIVALENT: " if self.kind == NO_EQUIVALENT else ""
        return f"{tag}{self.part}: hydsize {self.hydsize}; Hopsan {self.hopsan}"


@dataclass(frozen=True)
class HopsanExport:
    """A Hopsan model of a design: the .hmf text and what a reviewer needs to read it."""

    xml: str
    system_name: str
    components: tuple[Component, ...]
    connections: tuple[Connection, ...]
    mapping: tuple[VariableMapping, ...]
    differences: tuple[Difference, ...]
    scenario: Scenario
    duration: float
    timestep: float
    log_samples: int
    initial: str = "equilibrium"
    hold: dict[str, float] = field(default_factory=dict)  #: start state, hydsize names, SI

    @property
    def no_equivalent(self) -> tuple[Difference, ...]:
        """The differences of kind ``"no-equivalent"`` (a warning; an error under strict)."""
        return tuple(d for d in self.differences if d.kind == NO_EQUIVALENT)

    def to_json(self) -> dict[str, Any]:
        """The mapping for scripts comparing a Hopsan run with ``hydsize simulate``."""
        return {
            "format": "hopsan-hmf",
            "library": LIBRARY,
            "hopsan_version": HOPSAN_VERSION,
            "system": self.system_name,
            "initial": self.initial,
            "scenario": self.scenario.to_json(),
            "simulation": {"start": 0.0, "stop": self.duration, "timestep": self.timestep,
                           "log_samples": self.log_samples, "unit": "s"},
            "pressures": "gauge",
            "components": [{"name": c.name, "typename": c.typename, "represents": c.represents,
                            "parameters": [{"name": p.name, "value": p.json_value(),
                                            "unit": p.unit, "source": p.source}
                                           for p in c.parameters]}
                           for c in self.components],
            "mapping": [m.to_json() for m in self.mapping],
            "start_state": dict(self.hold),
            "differences": [d.to_json() for d in self.differences],
            "no_equivalent": [d.part for d in self.no_equivalent],
        }


# ---------------------------------------------------------------------------- start state

def hold_state(circuit: CircuitParameters, scenario: Scenario) -> tuple[np.ndarray, np.ndarray]:
    """(states, signals) at the pressurised equilibrium at the scenario's first reference —
    the start of ``hydsize simulate --initial equilibrium`` (docs/simulation.md)."""
    arr = ScenarioArrays(scenario, scenario.duration, None)
    f_const = float(circuit.load.external_force)
    q = model.pack_parameters(circuit, startup=False, load_force=f_const,
                              events=scenario.events)
    x0 = float(scenario.reference(0.0))
    load0 = float(model.load_at(0.0, arr.lt, arr.lf, f_const))
    y = equilibrium_state(circuit, q, arr, x0, load0)
    d = np.zeros(N_STATES)
    s = np.zeros(N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    return y, s


# ---------------------------------------------------------------------------- the model

def _p(name: str, value: float | bool | str | int, unit: str, source: str = "") -> Parameter:
    return Parameter(name, value, unit, source)


def _orifice_area(coefficient: float, cd: float, rho: float) -> float:
    """Area [m²] of a turbulent orifice whose c_d A √(2/ρ) is ``coefficient`` [m³/(s·√Pa)]."""
    return coefficient / float(orifice_coefficient(cd, 1.0, rho))


class _Builder:
    def __init__(self) -> None:
        self.components: list[Component] = []
        self.connections: list[Connection] = []

    def add(self, name: str, typename: str, represents: str, pose: tuple[float, float],
            *params: Parameter) -> None:
        self.components.append(Component(name, typename, tuple(params), represents, pose))

    def connect(self, a: str, pa: str, b: str, pb: str) -> None:
        self.connections.append(Connection(a, pa, b, pb))


def accumulator_precharge_gauge(circuit: CircuitParameters) -> float:
    """HydraulicAckumulator's p0 [Pa gauge]: the empty accumulator's gas at the run's gas
    temperature, p_0 T/T_0 (absolute, :attr:`AccumulatorParameters.precharge_at_gas_temperature`),
    less the operating ambient (the component's law is in gauge pressures)."""
    return (circuit.accumulator.precharge_at_gas_temperature
            - circuit.load.ambient_pressure)


def _accumulator_start(circuit: CircuitParameters, p_s: float) -> float:
    """Oil fraction x of HydraulicAckumulator at gauge ``p_s`` on its own gas law
    p_a = p_0 / (1 − x)^κ (so that the component starts at rest)."""
    a = circuit.accumulator
    p0 = accumulator_precharge_gauge(circuit)
    if p_s <= p0:
        return 0.0
    return 1.0 - (p0 / p_s) ** (1.0 / a.polytropic_exponent)


def reservoir_seal_forces(circuit: CircuitParameters, p_s: float,
                          p_t: float) -> tuple[float, float]:
    """(kinetic f_k, static f_s) [N] of MechanicTranslationalMassWithCoulombFriction standing
    for the bootstrap piston's two seals: hydsize's running friction F_C at ``p_s``, ``p_t``
    [Pa gauge] (each seal at its own pressure, components/seal.py (1)) and the breakaway
    F_S = r F_C."""
    f_c = seal_coulomb_force(circuit.reservoir_seals, circuit.reservoir, p_s, p_t)
    return f_c, circuit.reservoir_seals.breakaway_ratio * f_c


def relief_stream_angle(circuit: CircuitParameters) -> tuple[float, bool]:
    """(φ [rad], exact) of HydraulicPressureReliefValveG's flow force
    k_f = 2 C_q w Δp cos φ standing for hydsize's κ · 2 c_d A_t Δp cos(α/2): φ = π/2
    without the flow force (cos φ = 0), arccos(κ cos(α/2)) with it; exact is False when
    κ cos(α/2) > 1 (no angle gives it: φ = α/2, κ = 1, is used)."""
    rv = circuit.relief_valve
    if rv.flow_force != FLOW_FORCE_ON:
        return 0.5 * math.pi, True
    c = rv.flow_force_coefficient * math.cos(0.5 * rv.cone_angle)
    if c > 1.0:
        return 0.5 * rv.cone_angle, False
    return math.acos(c), True


def accumulator_inlet_coefficient(circuit: CircuitParameters) -> float:
    """Linear inlet coefficient K_ca [m³/(s·Pa)] standing for the turbulent inlet (3.16).

    hydsize rule: the secant of q = c_d A √(2Δp/ρ) at the pump's geometric flow
    q_ref = D n, K_ca = q_ref / Δp(q_ref) = 2 c_d² A² / (ρ q_ref): the same drop at the flow
    scale of the circuit (HydraulicAckumulator's inlet is linear).
    """
    f, a, pu = circuit.fluid, circuit.accumulator, circuit.pump
    q_ref = pu.displacement * pu.speed
    return 2.0 * (f.discharge_coefficient * a.inlet_area) ** 2 / (f.density * q_ref)


def relief_width(circuit: CircuitParameters, opening: float) -> float:
    """Throttle width w [m] of HydraulicPressureReliefValveG (area w·x) standing for the
    conical seat's area A_t(x) (3.29).

    hydsize rule: the secant at the hold opening, w = A_t(x_hold)/x_hold, so that the valve
    passes the hold flow at the hold pressure; the small-lift width π d sin(α/2) when the
    poppet is shut at the hold.
    """
    rv = circuit.relief_valve
    if opening <= 0.0:
        return math.pi * rv.seat_diameter * math.sin(0.5 * rv.cone_angle)
    return float(throttle_area(opening, rv.seat_diameter, rv.cone_angle)) / opening


def _reference_components(b: _Builder, scenario: Scenario, offset: float) -> tuple[str, str]:
    """The reference x_ref + ``offset`` [m]; returns (component, port) of its output."""
    x = scenario.position
    if scenario.interpolation == STEP:
        steps = scenario.step_events()
        if not steps:
            b.add("Reference", "SignalConstant", "position reference x_ref (+ L/2)",
                  (2700, 2000), _p("y#Value", offset + float(x[0]), "m", "scenario"))
            return "Reference", "y"
        out = ("Reference_step1", "out")
        base = offset + float(scenario.reference(0.0))
        for i, (t_step, before, after, _end) in enumerate(steps, start=1):
            name = f"Reference_step{i}"
            b.add(name, "SignalStep", f"reference step {i}: {before * 1e3:g} → "
                  f"{after * 1e3:g} mm at {t_step:g} s", (2600 + 60 * i, 1900),
                  _p("y_0#Value", base if i == 1 else 0.0, "m", "scenario (+ L/2)"),
                  _p("y_A#Value", after - before, "m", "scenario"),
                  _p("t_step#Value", t_step, "s", "scenario"))
            if i > 1:
                add = f"Reference_sum{i}"
                b.add(add, "SignalAdd", "sum of the reference steps", (2600 + 60 * i, 1960))
                b.connect(out[0], out[1], add, "in1")
                b.connect(name, "out", add, "in2")
                out = (add, "out")
        return out
    rows = "\n".join(f"{t!r},{offset + v!r}" for t, v in zip(scenario.time.tolist(),
                                                               x.tolist(), strict=True))
    b.add("Clock", "SignalTime", "simulation time", (2600, 1900))
    b.add("Reference", "Signal1DLookupTable",
          "position reference x_ref (+ L/2), linear in time, held beyond the ends",
          (2700, 1900), _p("text", rows, "-", f"scenario {scenario.name}"),
          _p("csvsep", ",", "-"), _p("inid", 0, "-"), _p("outid", 1, "-"))
    b.connect("Clock", "out", "Reference", "in")
    return "Reference", "out"


def _build(circuit: CircuitParameters, scenario: Scenario, y: np.ndarray,
           sig: np.ndarray) -> _Builder:
    f, c, v, a, pu, rv, r, k, ln = (circuit.fluid, circuit.cylinder, circuit.servo_valve,
                                    circuit.accumulator, circuit.pump, circuit.relief_valve,
                                    circuit.reservoir, circuit.controller, circuit.lines)
    rho, cd, beta = f.density, f.discharge_coefficient, f.bulk_modulus
    half = 0.5 * c.stroke
    b = _Builder()

    def fluid_params() -> tuple[Parameter, Parameter]:
        return (_p("C_q#Value", cd, "-", "simulation.fluid.discharge_coefficient"),
                _p("rho#Value", rho, "kg/m^3", "simulation.fluid.density"))

    def volume(name: str, what: str, pose: tuple[float, float], vol: float, src: str,
               pressure: float) -> None:
        b.add(name, "HydraulicVolumeMultiPort", what, pose,
              _p("V#Value", vol, "m^3", src),
              _p("Beta_e#Value", beta, "Pa", "simulation.fluid.bulk_modulus"),
              _p("alpha#Value", VOLUME_WAVE_FILTER, "-", "Hopsan default wave filter"),
              _p("P1#Pressure", pressure, "Pa", "hold (equilibrium)"),
              _p("P1#Flow", 0.0, "m^3/s", "hold (equilibrium)"))

    def orifice(name: str, what: str, pose: tuple[float, float], area: float,
                src: str) -> None:
        b.add(name, "HydraulicTurbulentOrifice", what, pose,
              _p("A#Value", area, "m^2", src), *fluid_params())

    # --- bootstrap reservoir: chamber 1 = node T, chamber 2 = node S ---------------------
    x_r = float(y[X_R])
    b.add("Reservoir", "HydraulicCylinderC",
          "bootstrap reservoir: chamber P1 = node T (reservoir + return line), chamber P2 = "
          "node S (high-pressure chamber + supply line)", (2300, 2500),
          _p("A_1#Value", r.low_pressure_area, "m^2", "simulation.reservoir.low_pressure_area"),
          _p("A_2#Value", r.high_pressure_area, "m^2",
             "simulation.reservoir.high_pressure_area"),
          _p("s_l#Value", r.stroke, "m", "simulation.reservoir.stroke"),
          _p("V_1#Value", r.dead_volume_low + ln.return_volume, "m^3",
             "simulation.reservoir.dead_volume_low + simulation.lines.return_volume"),
          _p("V_2#Value", r.dead_volume_high + ln.supply_volume, "m^3",
             "simulation.reservoir.dead_volume_high + simulation.lines.supply_volume"),
          _p("B_p#Value", 0.0, "N*s/m", "friction in Reservoir_piston"),
          _p("Beta_e#Value", beta, "Pa", "simulation.fluid.bulk_modulus"),
          _p("c_leak#Value", 0.0, "m^3/(s*Pa)", "no leakage across the piston"),
          _p("use_sl", True, "-", "end stops at 0 and the stroke"),
          _p("P1#Pressure", float(y[P_T]), "Pa", "hold p_T"),
          _p("P1#Flow", 0.0, "m^3/s", "hold"),
          _p("P2#Pressure", float(y[P_S]), "Pa", "hold p_S"),
          _p("P2#Flow", 0.0, "m^3/s", "hold"),
          _p("P3#Position", -x_r, "m", "hold −x_R"),
          _p("P3#Velocity", 0.0, "m/s", "hold"),
          _p("P3#EquivalentMass", r.piston_mass, "kg", "simulation.reservoir.piston_mass"))
    f_k, f_s = reservoir_seal_forces(circuit, float(y[P_S]), float(y[P_T]))
    b.add("Reservoir_piston", "MechanicTranslationalMassWithCoulombFriction",
          "bootstrap piston pair with its seal friction", (2150, 2500),
          _p("m", r.piston_mass, "kg", "simulation.reservoir.piston_mass"),
          _p("b#Value", circuit.reservoir_seals.viscous_friction * r.seal_length, "N*s/m",
             "simulation.reservoir_seals.viscous_friction × the sealed circumference "
             "π (d_T + d_S)"),
          _p("f_s#Value", f_s, "N",
             "simulation.reservoir_seals.breakaway_ratio × f_k"),
          _p("f_k#Value", f_k, "N",
             "running friction of both seals at the hold p_S, p_T: Σ μ (σ_0 + |p_i|) π d_i b "
             "(simulation.reservoir_seals)"))
    b.add("Reservoir_rod", "MechanicForceTransformer",
          "free side of the bootstrap piston (ambient, no force)", (2000, 2500),
          _p("F#Value", 0.0, "N", "ambient behind the pistons"),
          _p("P1#Position", x_r, "m", "hold x_R"),
          _p("P1#Velocity", 0.0, "m/s", "hold"),
          _p("P1#EquivalentMass", r.piston_mass, "kg", "simulation.reservoir.piston_mass"))
    b.connect("Reservoir", "P3", "Reservoir_piston", "P1")
    b.connect("Reservoir_piston", "P2", "Reservoir_rod", "P1")

    # --- pump: suction port, suction chamber, pump, delivery chamber, outlet port ------
    orifice("Suction_port", "pump suction port, reservoir → suction chamber", (2300, 2750),
            pu.suction_port_area, "simulation.pump.suction_port_area")
    volume("Pump_suction_chamber", "pump suction chamber + suction line (p_in)", (2400, 2750),
           pu.chamber_volume + ln.suction_volume,
           "simulation.pump.chamber_volume + simulation.lines.suction_volume", float(y[P_IN]))
    b.add("Pump", "HydraulicFixedDisplacementPump",
          "pump: geometric flow D·n, internal leakage delivery → suction", (2500, 2750),
          _p("n_p#Value", 2.0 * math.pi * pu.speed, "rad/s", "simulation.pump.speed × 2π"),
          _p("D_p#Value", pu.displacement, "m^3/rev", "simulation.pump.displacement"),
          _p("C_lp#Value", pu.leakage_coefficient * laminar_viscosity_factor(
              pu.leakage_reference_viscosity, f.kinematic_viscosity), "m^3/(s*Pa)",
             "simulation.pump.leakage_coefficient × pump.leakage_reference_viscosity / ν"))
    volume("Pump_delivery_chamber", "pump delivery chamber (p_out)", (2600, 2750),
           pu.chamber_volume, "simulation.pump.chamber_volume", float(y[P_OUT]))
    orifice("Pump_outlet_port", "pump outlet port, delivery chamber → node S", (2700, 2750),
            pu.outlet_port_area, "simulation.pump.outlet_port_area")
    b.connect("Suction_port", "P1", "Reservoir", "P1")
    b.connect("Suction_port", "P2", "Pump_suction_chamber", "P1")
    b.connect("Pump", "P1", "Pump_suction_chamber", "P1")
    b.connect("Pump", "P2", "Pump_delivery_chamber", "P1")
    b.connect("Pump_outlet_port", "P1", "Pump_delivery_chamber", "P1")
    b.connect("Pump_outlet_port", "P2", "Reservoir", "P2")

    # --- relief valve: inlet orifice, chamber, poppet stage ------------------------------
    orifice("Relief_inlet", "relief valve inlet orifice (3.28), node S → chamber",
            (2500, 2400), rv.inlet_orifice_area, "simulation.relief_valve.inlet_orifice_area")
    volume("Relief_chamber", "relief valve chamber (p_rv) (3.25)", (2600, 2400),
           rv.chamber_volume, "simulation.relief_valve.chamber_volume", float(y[P_RV]))
    # Hopsan's throttle area is w·x with w = π D_v frac sin φ and its flow force
    # k_f x = 2 C_q w x Δp cos φ: φ = α/2 with the flow force, π/2 (cos φ = 0) without
    phi, _ = relief_stream_angle(circuit)
    frac = relief_width(circuit, float(y[X_RV])) / (math.pi * rv.seat_diameter * math.sin(phi))
    p_ref = rv.cracking_pressure - (0.0 if rv.spring_chamber == SPRING_CHAMBER_TANK else float(y[P_T]))
    b.add("Relief_valve", "HydraulicPressureReliefValveG",
          "relief valve poppet: B_v ẋ + k_s x = A_v (p_rv − p_T − p_ref), x in 0 … X_vmax",
          (2700, 2400),
          _p("pref#Value", p_ref, "Pa", "simulation.relief_valve.cracking_pressure"
             + ("" if rv.spring_chamber == SPRING_CHAMBER_TANK else " − hold p_T (vented spring chamber)")),
          _p("rho#Value", rho, "kg/m^3", "simulation.fluid.density"),
          _p("visc#Value", f.kinematic_viscosity * rho, "Pa*s",
             "simulation.fluid.kinematic_viscosity × density"),
          _p("Dv#Value", rv.seat_diameter, "m", "simulation.relief_valve.seat_diameter"),
          _p("frac#Value", frac, "-", "A_t(x_hold)/(x_hold π D_v sin φ), (3.29)"),
          _p("Bv#Value", rv.damping_coefficient, "N*s/m", "2 ζ √(k M) of the poppet"),
          _p("Xvmax#Value", rv.seat_diameter / math.sin(rv.cone_angle), "m",
             "d / sin α, the end of (3.29)"),
          _p("Cq#Value", cd, "-", "simulation.fluid.discharge_coefficient"),
          _p("phi#Value", phi, "rad", "π/2 (no flow force) or arccos(κ cos(α/2)), κ = "
             "simulation.relief_valve.flow_force_coefficient"),
          _p("ks#Value", rv.spring_stiffness, "N/m", "simulation.relief_valve.spring_stiffness"),
          _p("p0#Value", circuit.numerics.transition_pressure, "Pa",
             "simulation.numerics.transition_pressure"),
          _p("xv#Value", max(float(y[X_RV]), 0.0), "m", "hold poppet opening"))
    b.connect("Relief_inlet", "P1", "Reservoir", "P2")
    b.connect("Relief_inlet", "P2", "Relief_chamber", "P1")
    b.connect("Relief_valve", "P1", "Relief_chamber", "P1")
    b.connect("Relief_valve", "P2", "Reservoir", "P1")

    # --- accumulator ------------------------------------------------------------------
    xmp = _accumulator_start(circuit, float(y[P_S]))
    b.add("Accumulator", "HydraulicAckumulator", "gas accumulator on node S", (2500, 2250),
          _p("V0#Value", a.gas_volume, "m^3", "simulation.accumulator.gas_volume"),
          _p("Kca#Value", accumulator_inlet_coefficient(circuit), "m^3/(s*Pa)",
             "secant of the turbulent inlet at D·n"),
          _p("kappa#Value", a.polytropic_exponent, "-",
             "simulation.accumulator.polytropic_exponent"),
          _p("p0#Value", accumulator_precharge_gauge(circuit), "Pa",
             "simulation.accumulator.precharge_pressure_abs × gas_temperature / "
             "charging_temperature − the ambient pressure"),
          _p("xmp#Value", xmp, "-", "hold p_S on the component's gas law"),
          _p("pa#Value", max(float(y[P_S]), accumulator_precharge_gauge(circuit)), "Pa",
             "hold"),
          _p("Va#Value", a.gas_volume * (1.0 - xmp), "m^3", "hold"),
          _p("vmp#Value", 0.0, "1/s", "hold"))
    b.connect("Accumulator", "P1", "Reservoir", "P2")

    # --- servo valve with its leakages ---------------------------------------------------
    # K_edge = C_q f π d x_vmax √(2/ρ) with f = 1: the spool diameter that opens K_edge
    diameter = _orifice_area(v.edge_flow_coefficient, cd, rho) / (math.pi * SPOOL_STROKE)
    b.add("Servo_valve", "Hydraulic43Valve",
          "servo valve: spool 2nd order, four zero-lapped metering edges", (2800, 2500),
          _p("xv#Value", float(y[U_C]) / v.nominal_signal * SPOOL_STROKE, "m",
             "hold spool signal × stroke / nominal signal"),
          *fluid_params(),
          _p("d#Value", diameter, "m", "K_edge / (C_q √(2/ρ) π x_vmax)"),
          *(_p(f"f_{e}#Value", 1.0, "-", "whole circumference") for e in ("pa", "at")),
          *(_p(f"f_{e}#Value", 1.0 / v.flow_ratio, "-",
               "1 / simulation.servo_valve.flow_ratio (the B edges' K_edge/r)")
            for e in ("pb", "bt")),
          *(_p(f"x_{e}#Value", 0.0, "m", "zero lap") for e in ("pa", "pb", "at", "bt")),
          _p("x_vmax#Value", SPOOL_STROKE, "m", "representation convention"),
          _p("omega_h", 2.0 * math.pi * v.natural_frequency, "rad/s",
             "simulation.servo_valve.natural_frequency × 2π"),
          _p("delta_h", v.damping_ratio, "-", "simulation.servo_valve.damping_ratio"))
    b.connect("Servo_valve", "PP", "Reservoir", "P2")
    b.connect("Servo_valve", "PT", "Reservoir", "P1")
    b.connect("Servo_valve", "PA", "Cylinder", "P1")
    b.connect("Servo_valve", "PB", "Cylinder", "P2")
    # the spool's leakage split by the flow ratio, laminar (Kc, ν-scaled) or turbulent (A)
    edges = v.edge_coefficients(f.kinematic_viscosity)
    laminar = v.internal_leakage_law == LEAKAGE_LAMINAR
    leak_a, leak_b = ((edges.laminar_a, edges.laminar_b) if laminar
                      else (edges.leak_a, edges.leak_b))
    if leak_a > 0.0:
        split = ("" if v.flow_ratio == 1.0 else
                 ", × 2r/(1+r) on the A edges and 2/(1+r) on the B edges")
        src = ("simulation.servo_valve.internal_leakage_coefficient / √leakage_test_pressure × "
               "leakage_reference_viscosity / ν (laminar)" if laminar else
               "simulation.servo_valve.internal_leakage_coefficient (orifice law)") + split
        for name, p1, p2, pose, k_leak in (
                ("Leak_PA", ("Reservoir", "P2"), ("Cylinder", "P1"), 2400, leak_a),
                ("Leak_AT", ("Cylinder", "P1"), ("Reservoir", "P1"), 2450, leak_a),
                ("Leak_PB", ("Reservoir", "P2"), ("Cylinder", "P2"), 2550, leak_b),
                ("Leak_BT", ("Cylinder", "P2"), ("Reservoir", "P1"), 2600, leak_b)):
            what = f"servo valve internal leakage {name[5]}→{name[6]}"
            if laminar:
                b.add(name, "HydraulicLaminarOrifice", what + " (laminar clearance flow)",
                      (2950, pose), _p("Kc#Value", k_leak, "m^5/Ns", src))
            else:
                orifice(name, what, (2950, pose), _orifice_area(k_leak, cd, rho), src)
            b.connect(name, "P1", *p1)
            b.connect(name, "P2", *p2)
    pilot = v.pilot_leakage_coefficient
    if pilot > 0.0:
        orifice("Leak_pilot", "servo valve pilot-stage leakage S→T (3.10)", (2950, 2650),
                _orifice_area(pilot, cd, rho),
                "simulation.servo_valve.pilot_leakage_coefficient (an orifice law)")
        b.connect("Leak_pilot", "P1", "Reservoir", "P2")
        b.connect("Leak_pilot", "P2", "Reservoir", "P1")

    # --- cylinder, moving mass, load ----------------------------------------------------
    x_c = float(y[X_C])
    c_load = float(circuit.load.external_force)
    dead = c.dead_volume + ln.cylinder_line_volume
    phi_c = c.area_ratio
    if phi_c == 1.0:
        cyl_type, cyl_what = ("HydraulicSymmetricCylinderC",
                              "symmetric cylinder: P1 = chamber A (extension), P2 = chamber B")
        areas: tuple[Parameter, ...] = (
            _p("A#Value", c.piston_area, "m^2", "simulation.cylinder.piston_area"),)
    else:
        cyl_type, cyl_what = ("HydraulicCylinderC", "differential cylinder: P1 = chamber A "
                              "(full bore, extension), P2 = chamber B (annulus)")
        areas = (_p("A_1#Value", c.piston_area, "m^2", "simulation.cylinder.piston_area"),
                 _p("A_2#Value", c.rod_side_area, "m^2",
                    "simulation.cylinder.piston_area / simulation.cylinder.area_ratio"))
    b.add("Cylinder", cyl_type, cyl_what, (2800, 2300),
          *areas,
          _p("s_l#Value", c.stroke, "m", "simulation.cylinder.stroke"),
          _p("V_1#Value", dead, "m^3",
             "simulation.cylinder.dead_volume + simulation.lines.cylinder_line_volume"),
          _p("V_2#Value", dead, "m^3",
             "simulation.cylinder.dead_volume + simulation.lines.cylinder_line_volume"),
          _p("B_p#Value", c.viscous_friction, "N*s/m", "simulation.cylinder.viscous_friction"),
          _p("Beta_e#Value", beta, "Pa", "simulation.fluid.bulk_modulus"),
          _p("c_leak#Value", 0.0, "m^3/(s*Pa)", "no leakage across the piston"),
          _p("use_sl", True, "-", "end stops at ±L/2"),
          _p("P1#Pressure", float(y[P_A]), "Pa", "hold p_A"),
          _p("P1#Flow", 0.0, "m^3/s", "hold"),
          _p("P2#Pressure", float(y[P_B]), "Pa", "hold p_B"),
          _p("P2#Flow", 0.0, "m^3/s", "hold"),
          _p("P3#Position", -(half + x_c), "m", "hold −(L/2 + x_c)"),
          _p("P3#Velocity", 0.0, "m/s", "hold"),
          _p("P3#EquivalentMass", c.moving_mass, "kg", "simulation.cylinder.moving_mass"))
    b.add("Piston_mass", "MechanicTranslationalMass", "moving mass M (piston, rod, load)",
          (2950, 2300),
          _p("m", c.moving_mass, "kg", "simulation.cylinder.moving_mass"),
          _p("B#Value", 0.0, "N*s/m", "friction in the cylinder"),
          _p("k#Value", 0.0, "N/m", "no spring"))
    b.add("Load", "MechanicForceTransformer",
          "external load F_L, opposing extension; its position is L/2 + x_c", (3100, 2300),
          _p("F#Value", c_load if scenario.load_force is None else 0.0, "N",
             "simulation.load.external_force" if scenario.load_force is None
             else "scenario load column"),
          _p("P1#Position", half + x_c, "m", "hold L/2 + x_c"),
          _p("P1#Velocity", 0.0, "m/s", "hold"),
          _p("P1#EquivalentMass", c.moving_mass, "kg", "simulation.cylinder.moving_mass"))
    b.connect("Cylinder", "P3", "Piston_mass", "P1")
    b.connect("Piston_mass", "P2", "Load", "P1")
    if scenario.load_force is not None:
        rows = "\n".join(f"{t!r},{fl!r}" for t, fl in zip(scenario.time.tolist(),
                                                          scenario.load_force.tolist(),
                                                          strict=True))
        if not any(cc.name == "Clock" for cc in b.components):
            b.add("Clock", "SignalTime", "simulation time", (2600, 1900))
        b.add("Load_profile", "Signal1DLookupTable", "external load from the scenario [N]",
              (3100, 2200), _p("text", rows, "-", f"scenario {scenario.name}"),
              _p("csvsep", ",", "-"), _p("inid", 0, "-"), _p("outid", 1, "-"))
        b.connect("Clock", "out", "Load_profile", "in")
        b.connect("Load_profile", "out", "Load", "F")

    # --- controller -----------------------------------------------------------------------
    b.add("Position_sensor", "MechanicPositionSensor", "measured position L/2 + x_c",
          (3100, 2150))
    b.connect("Position_sensor", "P1", "Load", "P1")
    ref, ref_port = _reference_components(b, scenario, half)
    b.add("PI_controller", "SignalPID", "PI controller with output limit ±U_max",
          (3000, 2000),
          _p("Kp#Value", k.proportional_gain, "V/m", "simulation.controller.proportional_gain"),
          _p("KI#Value", k.integral_gain, "V/(m*s)", "simulation.controller.integral_gain"),
          _p("Kd#Value", 0.0, "V*s/m", "PI only"),
          _p("umin#Value", -k.output_limit, "V", "− simulation.controller.output_limit"),
          _p("umax#Value", k.output_limit, "V", "simulation.controller.output_limit"),
          _p("dy#Value", 0.0, "m/s", "no derivative"),
          _p("u#Value", float(sig[S_U_N]), "V", "hold valve command"),
          _p("Ierr#Value", 0.0, "m", "hold"),
          _p("uI#Value", k.integral_gain * float(y[E_INT]), "V", "hold K_i ∫e"))
    b.add("Volt_to_spool", "SignalGain", "valve command [V] → spool position [m]",
          (2900, 2150),
          _p("k#Value", SPOOL_STROKE / v.nominal_signal, "m/V",
             "x_vmax / simulation.servo_valve.nominal_signal"))
    b.connect(ref, ref_port, "PI_controller", "yref")
    b.connect("Position_sensor", "out", "PI_controller", "y")
    b.connect("PI_controller", "u", "Volt_to_spool", "in")
    b.connect("Volt_to_spool", "out", "Servo_valve", "in")
    return b


def _mapping(circuit: CircuitParameters, ref: tuple[str, str]) -> tuple[VariableMapping, ...]:
    c, v, a, k = circuit.cylinder, circuit.servo_valve, circuit.accumulator, circuit.controller
    half = 0.5 * c.stroke
    rows = [
        VariableMapping("x_c", "m", "Load#P1#Position", 1.0, -half,
                        "Hopsan measures the load port from the end of stroke"),
        VariableMapping("v_c", "m/s", "Load#P1#Velocity"),
        VariableMapping("p_A", "Pa", "Servo_valve#PA#Pressure"),
        VariableMapping("p_B", "Pa", "Servo_valve#PB#Pressure"),
        VariableMapping("p_S", "Pa", "Servo_valve#PP#Pressure"),
        VariableMapping("p_T", "Pa", "Servo_valve#PT#Pressure"),
        VariableMapping("p_in", "Pa", "Pump#P1#Pressure"),
        VariableMapping("p_out", "Pa", "Pump#P2#Pressure"),
        VariableMapping("p_rv", "Pa", "Relief_valve#P1#Pressure"),
        VariableMapping("x_rv", "m", "Relief_valve#xv#Value", note="never below 0 in Hopsan "
                        "(no seat contact)"),
        VariableMapping("x_R", "m", "Reservoir_rod#P1#Position"),
        VariableMapping("v_R", "m/s", "Reservoir_rod#P1#Velocity"),
        VariableMapping("V_acc", "m**3", "Accumulator#xmp#Value", a.gas_volume, 0.0,
                        "oil fraction × V_0; Hopsan's gas law is gauge (see differences)"),
        VariableMapping("U_c", "V", "Servo_valve#xv#Value", v.nominal_signal / SPOOL_STROKE,
                        0.0, "spool position × U_nom / x_vmax"),
        VariableMapping("x_ref", "m", f"{ref[0]}#{ref[1]}#Value", 1.0, -half),
        VariableMapping("U_n", "V", "PI_controller#u#Value"),
        VariableMapping("q_relief", "m**3/s", "Relief_valve#P2#Flow"),
        VariableMapping("p_gas", "Pa", "Accumulator#pa#Value"),
    ]
    if k.integral_gain > 0.0:
        rows.insert(15, VariableMapping("e_int", "m*s", "PI_controller#uI#Value",
                                        1.0 / k.integral_gain, 0.0, "K_i ∫e / K_i"))
    return tuple(rows)


def _differences(circuit: CircuitParameters, y: np.ndarray) -> tuple[Difference, ...]:
    c, a, pu, rv, r, ln, nu = (circuit.cylinder, circuit.accumulator, circuit.pump,
                               circuit.relief_valve, circuit.reservoir, circuit.lines,
                               circuit.numerics)
    out: list[Difference] = []
    add = out.append
    amb = circuit.load.ambient_pressure
    p_s, p_t = float(y[P_S]), float(y[P_T])

    # --- options with no Hopsan equivalent -----------------------------------------------
    if circuit.load.retraction == LOAD_RETRACTION_OPPOSED:
        add(Difference("retraction load", "switches the load with the reference's direction: "
                       f"F_L = {circuit.load.external_force:g} N after an extending move, "
                       f"−F_R = −{circuit.load.retraction_force:g} N after a retracting one "
                       "(load.retraction \"opposed\")",
                       "MechanicForceTransformer applies the constant F_L at all times "
                       "(load.retraction \"aided\")", NO_EQUIVALENT,
                       ("simulation.load.retraction", "simulation.load.retraction_force")))
    if rv.area_law == AREA_THESIS:
        add(Difference("relief valve", "lets the pressurised poppet area shrink with the lift "
                       "(area_law \"thesis\", (3.27))",
                       "HydraulicPressureReliefValveG keeps the seat area π d²/4 at every lift "
                       "(area_law \"seat\")", NO_EQUIVALENT,
                       ("simulation.relief_valve.area_law",)))
    if c.friction_model == FRICTION_POLYNOMIAL:
        add(Difference("cylinder friction", "uses the thesis's friction polynomial (Table 3.1)",
                       f"viscous friction B_p = {c.viscous_friction:g} N·s/m "
                       "(simulation.cylinder.viscous_friction) in HydraulicSymmetricCylinderC",
                       NO_EQUIVALENT, ("simulation.cylinder.friction_model",)))
    if pu.ripple == RIPPLE_THESIS:
        add(Difference("pump", "varies the chamber volumes V_P0 (1 ± 0.95 sin 2πnt) (ripple "
                       "\"thesis\")", "constant chamber volumes (ripple \"off\")", NO_EQUIVALENT,
                       ("simulation.pump.ripple",)))
    if pu.control == CONTROL_COMPENSATED:
        add(Difference("pump", "is pressure-compensated (setting "
                       f"{pu.compensator_setting / 1e5:.4g} bar, band "
                       f"{pu.compensator_band / 1e5:.3g} bar)",
                       "HydraulicFixedDisplacementPump at full displacement; the relief valve "
                       "alone limits p_S", NO_EQUIVALENT, ("simulation.pump.control",)))
    if a.oil_compressibility == OIL_COMPRESSIBILITY_ON:
        add(Difference("accumulator", "compresses the oil held in the accumulator (3.15)",
                       "HydraulicAckumulator holds incompressible oil", NO_EQUIVALENT,
                       ("simulation.accumulator.oil_compressibility",)))
    if ln.suction_line_length > 0.0:
        add(Difference("suction line", f"adds the friction loss of {ln.suction_line_length:g} m "
                       f"of {ln.suction_line_bore * 1e3:g} mm line (Churchill 1977)",
                       "the suction port orifice only (the line loss is left out)",
                       NO_EQUIVALENT, ("simulation.lines.suction_line_length",)))

    # --- approximations ------------------------------------------------------------------
    tau = rv.damping_coefficient / rv.spring_stiffness
    omega = math.sqrt(rv.spring_stiffness / rv.poppet_mass) / (2.0 * math.pi)
    add(Difference("relief valve poppet", f"moves a {rv.poppet_mass * 1e3:.4g} g poppet on its "
                   f"spring ({omega:.3g} Hz, ζ = {rv.damping_ratio:g}) against a stiff seat "
                   "(3.26)", "HydraulicPressureReliefValveG's massless spool, first order with "
                   f"B_v/k_s = {tau * 1e3:.3g} ms, its opening limited to 0 … d/sin α",
                   keys=("simulation.relief_valve.poppet_mass",
                         "simulation.relief_valve.damping_ratio")))
    x_hold = max(float(y[X_RV]), 0.0)
    w = relief_width(circuit, x_hold)
    if x_hold > 0.0:
        x_full = 2.0 * x_hold
        gap = (w * x_full / float(throttle_area(x_full, rv.seat_diameter, rv.cone_angle))
               - 1.0)
        rule = (f"w = A_t(x)/x at the hold opening {x_hold * 1e3:.3g} mm: exact there, "
                f"{gap:+.2%} at twice that opening")
    else:
        rule = "w = π d sin(α/2), the small-lift width (the poppet is shut at the hold)"
    add(Difference("relief valve throttle", "uses the conical seat's flow area (3.29), "
                   "π x sin(α/2) (d − x sin(α/2) cos(α/2))",
                   f"an area linear in the lift, w·x with {rule}",
                   keys=("simulation.relief_valve.cone_angle",)))
    if rv.spring_chamber != SPRING_CHAMBER_TANK:
        add(Difference("relief valve reference", "balances p_rv against the vented spring "
                       f"(cracking at p_rv = {rv.cracking_pressure / 1e5:.4g} bar gauge)",
                       "HydraulicPressureReliefValveG references p1 − p2 = p_rv − p_T: "
                       f"p_ref = p_crack − p_T(hold) = {(rv.cracking_pressure - p_t) / 1e5:.4g} "
                       f"bar, exact at the hold, off by p_T − {p_t / 1e5:.4g} bar elsewhere",
                       keys=("simulation.relief_valve.spring_chamber",
                             "simulation.relief_valve.cracking_pressure")))
    if rv.flow_force == FLOW_FORCE_ON:
        phi, exact = relief_stream_angle(circuit)
        kappa = rv.flow_force_coefficient
        if exact:
            add(Difference("relief valve flow force", f"κ · 2 c_d A_t(x) Δp cos(α/2), κ = "
                           f"{kappa:g}, with the area (3.29)",
                           "k_f = 2 C_q w Δp cos φ with the linear width w, φ = arccos(κ "
                           f"cos(α/2)) = {math.degrees(phi):.4g}°",
                           keys=("simulation.relief_valve.flow_force",
                                 "simulation.relief_valve.flow_force_coefficient")))
        else:
            add(Difference("relief valve flow force", f"scales the jet force by κ = {kappa:g}, "
                           f"above 1/cos(α/2) = {1.0 / math.cos(0.5 * rv.cone_angle):.4g}",
                           "k_f = 2 C_q w Δp cos φ reaches at most 2 C_q w Δp (φ → 0): the "
                           "model uses φ = α/2, κ = 1", NO_EQUIVALENT,
                           ("simulation.relief_valve.flow_force_coefficient",)))
    v_hopsan = a.gas_volume * _accumulator_start(circuit, p_s)
    v_hydsize = float(y[V_ACC])
    p0_t = a.precharge_at_gas_temperature
    add(Difference("accumulator gas law", "charges the gas slowly (isothermally) from its "
                   f"pre-charge {p0_t / 1e5:.4g} bar abs (p_0 T/T_0 at {a.gas_temperature:.5g} K) "
                   f"to the hold p_S and moves it on the absolute adiabat (p + p_amb)·V^γ "
                   f"through that state, p_amb = {amb / 1e5:.4g} bar; "
                   f"{v_hydsize * 1e6:.4g} cm³ of oil at the hold",
                   "HydraulicAckumulator's adiabat p_a = p_0/(1 − x)^κ from the gauge "
                   f"pre-charge p_0 = {(p0_t - amb) / 1e5:.4g} bar, in gauge pressures; "
                   f"{v_hopsan * 1e6:.4g} cm³ of oil at the hold; its gas volume is floored at "
                   "10 % of V_0", keys=("simulation.accumulator.precharge_pressure_abs",
                                         "simulation.accumulator.gas_temperature",
                                         "simulation.load.altitude")))
    add(Difference("accumulator inlet", f"is a turbulent orifice of Ø {a.inlet_diameter * 1e3:.4g}"
                   " mm (3.16)", f"linear, K_ca = {accumulator_inlet_coefficient(circuit):.4g} "
                   "m³/(s·Pa), the turbulent law's secant at the pump flow D·n",
                   keys=("simulation.accumulator.inlet_diameter",)))
    f_k, f_s = reservoir_seal_forces(circuit, p_s, p_t)
    if f_k > 0.0:
        se = circuit.reservoir_seals
        add(Difference("bootstrap seal friction",
                       "holds each seal at its own pressure, F_C = Σ F_pr,i + f_i |p_i| "
                       f"({f_k:.4g} N at the hold), breakaway r F_C falling to F_C over the "
                       f"Stribeck velocity {se.stribeck_velocity * 1e3:g} mm/s, and sticks "
                       "elastically on the seal deflection (LuGre/elasto-plastic, pre-sliding "
                       f"{se.presliding_displacement * 1e3:g} mm, components/seal.py)",
                       "MechanicTranslationalMassWithCoulombFriction: constant f_k = "
                       f"{f_k:.4g} N and f_s = {f_s:.4g} N (the hold's), stick below f_s, no "
                       "Stribeck decay, no pre-sliding deflection, no pressure dependence: a "
                       "held piston sticks in both, p_T within "
                       f"± {f_s / r.low_pressure_area / 1e5:.3g} bar of p_S·A_S/A_T",
                       keys=("simulation.reservoir_seals.friction_coefficient",
                             "simulation.reservoir_seals.breakaway_ratio",
                             "simulation.reservoir_seals.stribeck_velocity",
                             "simulation.reservoir_seals.presliding_displacement")))
    if r.damping_ratio > 0.0:
        add(Difference("bootstrap oil column", "damps the piston on the reservoir oil "
                       f"column (ζ = {r.damping_ratio:g}, a numerical choice)",
                       "no such damper (TLM's wave filter α = 0.1 damps the chambers)",
                       keys=("simulation.reservoir.damping_ratio",)))
    add(Difference("end stops", "stiff spring-dampers at the cylinder and reservoir stops "
                   f"({nu.end_stop_stiffness:.3g} N/m, ζ = {nu.contact_damping_ratio:g})",
                   "HydraulicCylinderC's stroke limitation (its stiffness set from the mass "
                   "and the time step)", keys=("simulation.numerics.end_stop_stiffness",)))
    add(Difference("servo valve spool", "integrates the spool signal freely and clips the "
                   "opening at ±1", "Hydraulic43Valve limits the spool's transfer function "
                   "to ±x_vmax", keys=("simulation.servo_valve.natural_frequency",)))
    add(Difference("controller anti-windup", "stops integrating only while the output is "
                   "saturated and the error drives it further", "SignalPID stops integrating "
                   "whenever the output is saturated",
                   keys=("simulation.controller.output_limit",)))
    add(Difference("orifice law", "regularises every √Δp by s(Δp) = Δp/(Δp² + p_tr²)^¼ "
                   f"(p_tr = {nu.transition_pressure / 1e5:g} bar)",
                   "orifices and valve edges are solved exactly against the TLM impedances; "
                   "the relief valve uses the same s(Δp) with p0 = p_tr",
                   keys=("simulation.numerics.transition_pressure",)))
    add(Difference("pressure floor", "lets a gauge pressure fall below 0 (to vacuum at "
                   f"−{amb / 1e5:.4g} bar)", "components clamp pressures at 0 Pa gauge; the "
                   "pump cuts its flow to keep its inlet at ≥ 0 Pa"))
    add(Difference("numerics", "solves the circuit with an error-controlled implicit solver",
                   f"fixed-step TLM, Δt = {TIMESTEP * 1e6:g} µs, a one-step delay between "
                   f"components and the wave filter α = {VOLUME_WAVE_FILTER:g} in every "
                   "volume"))
    return tuple(out)


# ---------------------------------------------------------------------------- XML

def _description(differences: Sequence[Difference], circuit: CircuitParameters,
                 scenario: Scenario, source: str) -> str:
    half = 0.5 * circuit.cylinder.stroke
    lines = [f"Exported by hydsize from {source}: the electro-hydraulic position servo with "
             "bootstrap reservoir, from Hopsan's default component library.",
             f"Scenario {scenario.name}, {scenario.duration:g} s. Pressures are gauge "
             f"(0 Pa = ambient). Cylinder position x_c = Load#P1#Position - {half:g} m "
             "(0 = mid-stroke, + = extension); the load opposes +x_c.",
             "Start values: the pressurised hold of hydsize simulate --initial equilibrium.",
             "Differences from hydsize's model:"]
    lines += [f"{i}. {d.text()}" for i, d in enumerate(differences, start=1)]
    return "\n".join(lines)


def _xml(system: str, components: Sequence[Component], connections: Sequence[Connection],
         mapping: Sequence[VariableMapping], description: str, duration: float,
         samples: int) -> str:
    root = ET.Element("hopsanmodelfile", hmfversion=HMF_VERSION,
                      hopsanguiversion=HOPSAN_VERSION, hopsancoreversion=HOPSAN_VERSION)
    req = ET.SubElement(root, "requirements")
    ET.SubElement(req, "componentlibrary").text = LIBRARY
    sysel = ET.SubElement(root, "system", typename="Subsystem", name=system)
    ET.SubElement(sysel, "simulationtime", start="0", timestep=repr(TIMESTEP),
                  stop=repr(float(duration)), inherit_timestep="true")
    ET.SubElement(sysel, "simulationlogsettings", numsamples=str(samples), starttime="0")
    ET.SubElement(sysel, "parameters")
    aliases = ET.SubElement(sysel, "aliases")
    for m in mapping:
        if m.scale == 1.0 and m.offset == 0.0:  # an alias names the variable as it is
            al = ET.SubElement(aliases, "alias", type="variable", name=m.variable)
            ET.SubElement(al, "fullname").text = m.hopsan
    gui = ET.SubElement(sysel, "hopsangui")
    ET.SubElement(gui, "pose", x="0", y="0", flipped="false", a="0")
    ET.SubElement(gui, "nametext", position="0", visible="0")
    ET.SubElement(gui, "viewport", x="2550", y="2350", zoom="0.8")
    info = ET.SubElement(gui, "info")
    ET.SubElement(info, "author").text = "hydsize (exported model)"
    ET.SubElement(info, "description").text = description
    objects = ET.SubElement(sysel, "objects")
    for comp in components:
        el = ET.SubElement(objects, "component", typename=comp.typename, name=comp.name)
        params = ET.SubElement(el, "parameters")
        for p in comp.parameters:
            ET.SubElement(params, "parameter", name=p.name, value=p.hmf_value(),
                          type=p.hmf_type, unit=p.unit)
        cg = ET.SubElement(el, "hopsangui")
        ET.SubElement(cg, "pose", x=f"{comp.pose[0]:g}", y=f"{comp.pose[1]:g}",
                      flipped="false", a="0")
        ET.SubElement(cg, "nametext", position="0", visible="1")
    conns = ET.SubElement(sysel, "connections")
    for cn in connections:
        ET.SubElement(conns, "connect", startcomponent=cn.start, startport=cn.start_port,
                      endcomponent=cn.end, endport=cn.end_port)
    ET.indent(root, space="  ")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            + ET.tostring(root, encoding="unicode") + "\n")


def _system_name(source: str) -> str:
    stem = Path(source.strip("<>").removeprefix("example ")).stem or "design"
    name = re.sub(r"[^A-Za-z0-9_]", "_", f"hydsize_{stem}")
    return name


def build_hopsan_model(circuit: CircuitParameters, scenario: Scenario, *,
                       source: str = "a hydsize design") -> HopsanExport:
    """The Hopsan model of ``circuit`` following ``scenario`` (pure: no file is touched).

    Parameters
    ----------
    circuit : CircuitParameters
        The design's simulation parameters (SI, gauge pressures); every value of the model
        is read from it.
    scenario : Scenario
        The reference (and optional load column) to follow: a piecewise-constant one
        becomes a sum of ``SignalStep``, a linear one a ``Signal1DLookupTable`` over time.
        Timed events have no Hopsan counterpart: :class:`InputError`.
    source : str
        The design's name for the model's description (a file name).

    Returns
    -------
    HopsanExport
        The .hmf text, its components and connections, the variable mapping and the
        differences from hydsize's model.

    Raises
    ------
    InputError
        For a scenario with events or a reference outside the stroke.
    SimulationError
        When hydsize finds no pressurised equilibrium to start from.
    """
    if scenario.events:
        raise InputError("a scenario with timed events cannot be exported", key="scenario",
                         value=scenario.name,
                         expected="step, aileron or a CSV file time, position[, load]",
                         hint="Hopsan's default library has no counterpart of hydsize's "
                              "events; export the scenario without them")
    half = 0.5 * circuit.cylinder.stroke
    reach = float(np.abs(scenario.position).max())
    if reach > half:
        raise InputError("the reference leaves the cylinder's stroke", key="scenario",
                         value=f"{scenario.name}: |x_ref| up to {reach * 1e3:g} mm",
                         expected=f"at most half the stroke ({half * 1e3:g} mm) from "
                                  "mid-stroke (simulation.cylinder.stroke)")
    y, sig = hold_state(circuit, scenario)
    b = _build(circuit, scenario, y, sig)
    ref = next(cn for cn in b.connections if cn.end == "PI_controller" and cn.end_port == "yref")
    mapping = _mapping(circuit, (ref.start, ref.start_port))
    differences = _differences(circuit, y)
    duration = float(scenario.duration)
    samples = min(int(round(duration / LOG_INTERVAL)) + 1, MAX_LOG_SAMPLES)
    system = _system_name(source)
    text = _xml(system, b.components, b.connections, mapping,
                _description(differences, circuit, scenario, source), duration, samples)
    hold = {n: float(val) for n, val in zip(STATE_NAMES, y, strict=True)}
    return HopsanExport(text, system, tuple(b.components), tuple(b.connections), mapping,
                        differences, scenario, duration, TIMESTEP, samples, "equilibrium",
                        hold)


#: Scenario names the export accepts besides a CSV file (the reference profiles).
EXPORT_SCENARIOS = tuple(PROFILES)


def export_scenario(name: str, max_step: float, *, key: str = "scenario") -> Scenario:
    """The scenario ``name`` for an export: a reference profile (``step``, ``aileron``,
    ``aileron-full``) or a CSV file ``time, position[, load]`` with units in its header.

    Raises
    ------
    InputError
        For another name (a failure scenario or a TOML scenario has events Hopsan's default
        library cannot represent) or a CSV file that does not parse (naming its line).
    """
    if name not in EXPORT_SCENARIOS and not name.lower().endswith(".csv"):
        raise InputError("not a scenario the Hopsan export writes", key=key, value=name,
                         expected=" | ".join(EXPORT_SCENARIOS) + " | FILE.csv",
                         hint="Failure scenarios and scenario TOML files carry timed events, "
                              "which the default library has no counterpart of")
    return scenario_named(name, max_step, key=key)
