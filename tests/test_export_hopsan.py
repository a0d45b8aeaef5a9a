"""`hydsize export --hopsan`: the Hopsan model of a design (docs/export.md).

The structural tests run everywhere: the .hmf parses, every component is a type the default
component library registers (tests/data/hopsan_default_library_typenames.txt, read from
Hopsan's source at the commit named there), every connection joins existing ports of a
TLM C-type and a Q-type component, every parameter is finite with its unit, and the values
are the design's.  The round trip runs when ``HOPSANCLI`` names a HopsanCLI executable
(docs/export.md "Building HopsanCLI"): HopsanCLI simulates the exported model and its
settling times and hold pressures agree with ``hydsize simulate`` within 2 %.
"""

from __future__ import annotations

import copy
import csv
import json
import math
import os
import subprocess
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from typer.testing import CliRunner

import hydsize
from hydsize.cli import app
from hydsize.cli.common import _design_arg
from hydsize.components.accumulator import fluid_volume_at
from hydsize.errors import InputError
from hydsize.export.hopsan import (
    HOPSAN_PARAMETERS,
    HOPSAN_PORTS,
    NO_EQUIVALENT,
    PARAMETER_USE,
    SPOOL_STROKE,
    HopsanExport,
    accumulator_inlet_coefficient,
    accumulator_precharge_gauge,
    build_hopsan_model,
    export_scenario,
    relief_width,
)
from hydsize.simulation import simulate
from hydsize.simulation.metrics import settling_time
from hydsize.simulation.parameters import (
    CircuitParameters,
    circuit_from_sections,
    parameter_fields,
)
from hydsize.simulation.scenarios import Scenario

runner = CliRunner()
DATA = Path(__file__).parent / "data"
TYPENAMES = frozenset(
    line.strip() for line in (DATA / "hopsan_default_library_typenames.txt").read_text(
        encoding="utf-8").splitlines() if line.strip() and not line.startswith("#"))
#: TLM role of each power-port component type (ComponentC or ComponentQ in its Hopsan
#: source): a hydraulic or mechanical node joins one C-type component to Q-type ones.
TLM_TYPE = {
    "HydraulicVolumeMultiPort": "C", "HydraulicCylinderC": "C",
    "HydraulicSymmetricCylinderC": "C", "MechanicForceTransformer": "C",
    "HydraulicTurbulentOrifice": "Q", "HydraulicLaminarOrifice": "Q",
    "HydraulicFixedDisplacementPump": "Q",
    "HydraulicPressureReliefValveG": "Q", "HydraulicAckumulator": "Q",
    "Hydraulic43Valve": "Q", "MechanicTranslationalMass": "Q",
    "MechanicTranslationalMassWithCoulombFriction": "Q",
    "MechanicPositionSensor": "read",  # a read port: it reads a node, it is no end of it
}
SIGNAL_PORTS = {"in", "out", "y", "yref", "dy", "u", "F", "in1", "in2"}


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def _as_built(example: str = "thesis-as-built",
              **changes: dict[str, object]) -> tuple[CircuitParameters, float]:
    loaded = _design_arg(None, example, None, "export")
    sections = copy.deepcopy(loaded.simulation)
    for sec, values in changes.items():
        sections.setdefault(sec, {}).update(values)
    return circuit_from_sections(sections), loaded.requirements.max_step


@pytest.fixture(scope="module")
def as_built() -> tuple[CircuitParameters, HopsanExport]:
    circuit, x_st = _as_built()
    return circuit, build_hopsan_model(circuit, export_scenario("step", x_st),
                                       source="<example thesis-as-built>")


def _components(xml: str) -> dict[str, ET.Element]:
    root = ET.fromstring(xml)
    return {c.get("name", ""): c for c in root.iter("component")}


def _values(el: ET.Element) -> dict[str, str]:
    return {p.get("name", ""): p.get("value", "") for p in el.iter("parameter")}


def _num(el: ET.Element, name: str) -> float:
    return float(_values(el)[name])


# ------------------------------------------------------------------------ structure

def test_typename_list_is_the_libraries_and_covers_the_export() -> None:
    """The stored list is the library's (346 names at the stored commit, including the
    hand-written example's), and every type the export knows is in it."""
    assert len(TYPENAMES) == 346
    assert {"Hydraulic43Valve", "HydraulicAckumulator", "SignalPID"} <= TYPENAMES
    assert set(HOPSAN_PORTS) <= TYPENAMES and set(HOPSAN_PARAMETERS) == set(HOPSAN_PORTS)


def test_every_simulation_parameter_has_a_place() -> None:
    """Each field of the simulation parameters is mapped or covered by a difference; a field
    added to hydsize's model fails here until the export says what it does with it."""
    fields = {f"{sec}.{name}" for sec, name, *_ in parameter_fields()}
    assert set(PARAMETER_USE) == fields, (
        f"add to hydsize.export.hopsan.PARAMETER_USE (and map or list as a difference): "
        f"{sorted(fields - set(PARAMETER_USE))}; gone: {sorted(set(PARAMETER_USE) - fields)}")


def test_structure(as_built: tuple[CircuitParameters, HopsanExport]) -> None:
    _, exported = as_built
    root = ET.fromstring(exported.xml)  # parses
    assert root.tag == "hopsanmodelfile"
    assert root.findtext("requirements/componentlibrary") == "HopsanDefaultComponentLibrary"
    comps = _components(exported.xml)
    assert len(comps) == len(exported.components)
    for name, el in comps.items():
        assert name.replace("_", "").isalnum(), name  # Hopsan's name rule
        typename = el.get("typename", "")
        assert typename in TYPENAMES, typename
        for p in el.iter("parameter"):
            pname, unit = p.get("name", ""), p.get("unit")
            assert pname in HOPSAN_PARAMETERS[typename], (name, pname)
            assert unit == HOPSAN_PARAMETERS[typename][pname], (name, pname, unit)
            if p.get("type") == "double":
                assert math.isfinite(float(p.get("value", "nan"))), (name, pname)
    on_c_port: dict[tuple[str, str], set[str]] = {}
    for cn in root.iter("connect"):
        ends = [(cn.get("startcomponent", ""), cn.get("startport", "")),
                (cn.get("endcomponent", ""), cn.get("endport", ""))]
        for comp, port in ends:
            assert comp in comps, comp
            assert port in HOPSAN_PORTS[comps[comp].get("typename", "")], (comp, port)
        (a, pa), (b, pb) = ends
        if pa in SIGNAL_PORTS or pb in SIGNAL_PORTS:
            assert pa in SIGNAL_PORTS and pb in SIGNAL_PORTS, (a, pa, b, pb)
            continue
        kind_a = TLM_TYPE[comps[a].get("typename", "")]
        kind_b = TLM_TYPE[comps[b].get("typename", "")]
        if "read" in (kind_a, kind_b):
            assert {kind_a, kind_b} - {"read"} <= {"C", "Q"}, (a, pa, b, pb)
            continue
        assert {kind_a, kind_b} == {"C", "Q"}, (a, pa, b, pb)  # TLM: one C end, one Q end
        c_end, q_end = ((a, pa), b) if kind_a == "C" else ((b, pb), a)
        on_c_port.setdefault(c_end, set()).add(q_end)
    # the circuit's nodes (docs/model.md §3): S and T are the bootstrap reservoir's chambers
    assert on_c_port[("Reservoir", "P2")] == {"Pump_outlet_port", "Accumulator", "Relief_inlet",
                                              "Servo_valve", "Leak_PA", "Leak_PB",
                                              "Leak_pilot"}
    assert on_c_port[("Reservoir", "P1")] == {"Suction_port", "Relief_valve", "Servo_valve",
                                              "Leak_AT", "Leak_BT", "Leak_pilot"}
    assert on_c_port[("Cylinder", "P1")] == {"Servo_valve", "Leak_PA", "Leak_AT"}
    every_port = {(c.name, p) for c in exported.components for p in HOPSAN_PORTS[c.typename]
                  if p[0] == "P" and p[1:] in {"1", "2", "3", "P", "T", "A", "B"}}
    used = {(cn.start, cn.start_port) for cn in exported.connections} | {
        (cn.end, cn.end_port) for cn in exported.connections}
    assert every_port <= used, every_port - used  # no dangling power port
    assert len(every_port) > 40


def test_mapping_points_at_existing_variables(
        as_built: tuple[CircuitParameters, HopsanExport]) -> None:
    circuit, exported = as_built
    names = {m.variable for m in exported.mapping}
    assert {"x_c", "p_A", "p_B", "p_S", "p_T", "p_in", "x_R"} <= names
    comps = {c.name: c for c in exported.components}
    for m in exported.mapping:
        comp, port, var = m.hopsan.split("#")
        assert port in HOPSAN_PORTS[comps[comp].typename], m
        assert var in {"Pressure", "Flow", "Position", "Velocity", "Value"}, m
        assert math.isfinite(m.scale) and math.isfinite(m.offset)
    x_c = next(m for m in exported.mapping if m.variable == "x_c")
    assert x_c.offset == -0.5 * circuit.cylinder.stroke  # measured from the end of stroke
    doc = exported.to_json()
    assert doc["initial"] == "equilibrium" and doc["pressures"] == "gauge"
    assert json.loads(json.dumps(doc)) == doc


def test_values_come_from_the_design(as_built: tuple[CircuitParameters, HopsanExport]) -> None:
    """Hand calculations from the design's values (docs/export.md mapping table)."""
    c, exported = as_built
    comps = _components(exported.xml)
    f, v, pu = c.fluid, c.servo_valve, c.pump
    k_orifice = f.discharge_coefficient * math.sqrt(2.0 / f.density)
    nu = f.kinematic_viscosity
    pump = comps["Pump"]
    assert _num(pump, "n_p#Value") == pytest.approx(2 * math.pi * 1500 / 60)  # 157.08 rad/s
    assert _num(pump, "D_p#Value") == pytest.approx(9.5e-6)
    # the pump's laminar leakage scaled from its reference viscosity (components/pump.py)
    assert _num(pump, "C_lp#Value") == pytest.approx(
        pu.leakage_coefficient * pu.leakage_reference_viscosity / nu, rel=1e-12)
    valve = comps["Servo_valve"]
    # C_q π d x_vmax √(2/ρ) = K_edge = √2 Q_n/√Δp_n (docs/model.md §2 item 1)
    k_edge = math.sqrt(2.0) * v.rated_flow / math.sqrt(v.rated_pressure_drop)
    assert (k_orifice * math.pi * _num(valve, "d#Value") * _num(valve, "x_vmax#Value")
            == pytest.approx(k_edge, rel=1e-12))
    assert _num(valve, "omega_h") == pytest.approx(2 * math.pi * 87.3)
    # the spool's leakage laminar by default: q = K_c Δp with K_c = K_vin/√Δp_test · ν_ref/ν,
    # 1 L/min at 21 MPa in the 46 mm²/s test oil (components/servo_valve.py); the pilot's an
    # orifice law, not scaled by the viscosity
    assert v.internal_leakage_law == 0.0  # "laminar"
    assert comps["Leak_PA"].get("typename") == "HydraulicLaminarOrifice"
    assert _num(comps["Leak_PA"], "Kc#Value") == pytest.approx(
        3.63e-9 / math.sqrt(21e6) * 46e-6 / nu, rel=1e-12)
    assert (_num(comps["Leak_pilot"], "A#Value") * k_orifice
            == pytest.approx(v.pilot_leakage_coefficient, rel=1e-12))
    res = comps["Reservoir"]
    r, ln = c.reservoir, c.lines
    assert _num(res, "V_2#Value") == pytest.approx(r.dead_volume_high + ln.supply_volume)
    assert _num(res, "V_1#Value") == pytest.approx(r.dead_volume_low + ln.return_volume)
    # running friction of the two seals at the hold (components/seal.py (1)), by hand:
    # μ (σ_0 + |p|) π d b for the reservoir seal at p_T and the high-pressure seal at p_S
    se, hold = c.reservoir_seals, exported.hold
    f_c = sum(se.friction_coefficient * (se.squeeze_stress + abs(p)) * math.pi * d
              * se.contact_width
              for d, p in ((r.low_pressure_diameter, hold["p_T"]),
                           (r.high_pressure_diameter, hold["p_S"])))
    piston = comps["Reservoir_piston"]
    assert _num(piston, "f_k#Value") == pytest.approx(f_c, rel=1e-12)
    assert _num(piston, "f_s#Value") == pytest.approx(se.breakaway_ratio * f_c, rel=1e-12)
    assert _num(piston, "b#Value") == pytest.approx(
        se.viscous_friction * math.pi * (r.low_pressure_diameter + r.high_pressure_diameter))
    cyl = comps["Cylinder"]
    assert _num(cyl, "V_1#Value") == pytest.approx(c.cylinder.dead_volume
                                                   + ln.cylinder_line_volume)
    assert _num(comps["Load"], "F#Value") == 6880.0
    assert (_num(comps["Volt_to_spool"], "k#Value")
            == pytest.approx(SPOOL_STROKE / v.nominal_signal))
    rv, relief = comps["Relief_valve"], c.relief_valve
    # the component references p1 − p2 = p_rv − p_T: a vented spring chamber is referred to
    # the hold's p_T, one drained to T is exact
    vented = relief.spring_chamber == 0.0
    assert _num(rv, "pref#Value") == pytest.approx(
        relief.cracking_pressure - (hold["p_T"] if vented else 0.0))
    assert _num(rv, "phi#Value") == pytest.approx(
        math.pi / 2 if relief.flow_force == 0.0 else relief.cone_angle / 2)
    assert _num(rv, "ks#Value") == relief.spring_stiffness == 22_000.0  # DBD-NG6 data
    acc = comps["Accumulator"]
    a = c.accumulator  # K_ca: turbulent drop ρ/2 (q/(c_d A))² at q = D n, as a secant
    q_ref = pu.displacement * pu.speed
    drop = 0.5 * f.density * (q_ref / (f.discharge_coefficient * a.inlet_area)) ** 2
    assert _num(acc, "Kca#Value") == pytest.approx(q_ref / drop)
    assert accumulator_inlet_coefficient(c) == pytest.approx(q_ref / drop)


def test_start_values_are_the_pressurised_hold(
        as_built: tuple[CircuitParameters, HopsanExport]) -> None:
    """The start values are the state ``hydsize simulate --initial equilibrium`` starts
    from, and each component starts at rest on its own law."""
    c, exported = as_built
    result = simulate(c, exported.scenario, duration=0.01)
    for name, value in result.initial_state.items():
        assert exported.hold[name] == pytest.approx(value, rel=1e-12, abs=1e-15), name
    comps = _components(exported.xml)
    hold = exported.hold
    cyl = comps["Cylinder"]
    # force balance at the hold: (p_A − p_B) A = F_L (3.5, no motion, no friction)
    dp = _num(cyl, "P1#Pressure") - _num(cyl, "P2#Pressure")
    assert dp * c.cylinder.piston_area == pytest.approx(6880.0, rel=1e-6)
    assert _num(comps["Load"], "P1#Position") == pytest.approx(0.25 + hold["x_c"])
    # accumulator at rest on HydraulicAckumulator's law p_a = p_0/(1 − x)^κ
    acc, a = comps["Accumulator"], c.accumulator
    x = _num(acc, "xmp#Value")
    p0 = a.precharge_pressure_abs * a.gas_temperature / a.charging_temperature - 101325.0
    assert _num(acc, "p0#Value") == pytest.approx(p0, rel=1e-12)  # gauge, at the gas's T
    assert accumulator_precharge_gauge(c) == pytest.approx(p0, rel=1e-12)
    assert p0 / (1 - x) ** a.polytropic_exponent == pytest.approx(hold["p_S"], rel=1e-12)
    # … which holds less oil than hydsize's slow (isothermal) charge to p_S (a stated
    # difference): Hopsan's adiabat from the pre-charge is the stiffer curve
    assert x * c.accumulator.gas_volume < fluid_volume_at(hold["p_S"], c.accumulator, 101325.0)
    # bootstrap: p_T A_T = p_S A_S at rest with no friction force (3.38)
    r = c.reservoir
    assert (hold["p_T"] * r.low_pressure_area
            == pytest.approx(hold["p_S"] * r.high_pressure_area, rel=1e-6))
    # relief valve passes the hold flow at the hold pressure with the secant width
    w = relief_width(c, hold["x_rv"])
    rv = comps["Relief_valve"]
    assert _num(rv, "frac#Value") * math.pi * 4e-3 == pytest.approx(w)


def test_description_lists_every_difference(
        as_built: tuple[CircuitParameters, HopsanExport]) -> None:
    _, exported = as_built
    root = ET.fromstring(exported.xml)
    text = root.findtext("system/hopsangui/info/description") or ""
    assert "gauge" in text and "Load#P1#Position - 0.25 m" in text
    for d in exported.differences:
        assert d.text() in text
    parts = {d.part for d in exported.differences}
    assert {"relief valve poppet", "accumulator gas law", "numerics"} <= parts


def test_every_value_follows_the_design() -> None:
    """Nothing is a copy of a default: change the design, the model changes."""
    c, x_st = _as_built(relief_valve={"cracking_pressure": 72e5, "spring_chamber": "tank",
                                      "flow_force": "on"},
                        reservoir={"damping_ratio": 0.0},
                        reservoir_seals={"friction_coefficient": 0.0},
                        lines={"supply_volume": 2e-4})
    exported = build_hopsan_model(c, export_scenario("step", x_st))
    comps = _components(exported.xml)
    rv = comps["Relief_valve"]
    assert _num(rv, "pref#Value") == 72e5  # spring chamber drained to T: p1 − p2 exactly
    assert _num(rv, "phi#Value") == pytest.approx(math.radians(30.0))  # α/2: flow force on
    assert _num(comps["Reservoir_piston"], "f_k#Value") == 0.0
    assert _num(comps["Reservoir"], "V_2#Value") == pytest.approx(1e-5 + 2e-4)
    parts = {d.part for d in exported.differences}
    assert "relief valve reference" not in parts and "bootstrap seal friction" not in parts
    assert "bootstrap oil column" not in parts and "relief valve flow force" in parts
    # a vented spring chamber is referred to the hold's p_T (exact there, a difference)
    c, _ = _as_built(relief_valve={"spring_chamber": "vented"})
    exported = build_hopsan_model(c, export_scenario("step", x_st))
    assert _num(_components(exported.xml)["Relief_valve"], "pref#Value") == pytest.approx(
        c.relief_valve.cracking_pressure - exported.hold["p_T"], rel=1e-12)
    assert "relief valve reference" in {d.part for d in exported.differences}


def test_flow_force_coefficient_sets_the_stream_angle() -> None:
    """κ of the jet force κ·2 c_d A_t Δp cos(α/2) maps onto Hopsan's k_f = 2 C_q w Δp cos φ
    as cos φ = κ cos(α/2), the width w·x kept by frac; above 1/cos(α/2) no angle gives it."""
    c, x_st = _as_built(relief_valve={"flow_force": "on", "flow_force_coefficient": 1.1})
    exported = build_hopsan_model(c, export_scenario("step", x_st))
    rv = _components(exported.xml)["Relief_valve"]
    phi = _num(rv, "phi#Value")
    assert math.cos(phi) == pytest.approx(1.1 * math.cos(math.radians(30.0)), rel=1e-12)
    w = relief_width(c, exported.hold["x_rv"])
    assert math.pi * 4e-3 * _num(rv, "frac#Value") * math.sin(phi) == pytest.approx(w)
    c, _ = _as_built(relief_valve={"flow_force": "on", "flow_force_coefficient": 1.5})
    exported = build_hopsan_model(c, export_scenario("step", x_st))
    assert "relief valve flow force" in {d.part for d in exported.no_equivalent}


def test_orifice_leakage_law_is_a_turbulent_orifice() -> None:
    """With ``internal_leakage_law = "orifice"`` the spool's leakage is the thesis's
    K_vin s(Δp), independent of the viscosity: a turbulent orifice of c_d A √(2/ρ) = K_vin."""
    c, x_st = _as_built(servo_valve={"internal_leakage_law": "orifice"},
                        fluid={"kinematic_viscosity": 15e-6})
    comps = _components(build_hopsan_model(c, export_scenario("step", x_st)).xml)
    leak = comps["Leak_BT"]
    assert leak.get("typename") == "HydraulicTurbulentOrifice"
    assert _num(leak, "A#Value") == pytest.approx(
        _orifice_area_of(c.servo_valve.internal_leakage_coefficient, c), rel=1e-12)

def test_linear_profile_and_load_column_become_lookup_tables(tmp_path: Path) -> None:
    csv_file = tmp_path / "profile.csv"
    csv_file.write_text("time [s],position [mm],load [N]\n0,0,6000\n1,10,6500\n3,-5,7000\n")
    c, x_st = _as_built()
    exported = build_hopsan_model(c, export_scenario(str(csv_file), x_st))
    comps = _components(exported.xml)
    table = _values(comps["Reference"])["text"].splitlines()
    assert [tuple(float(v) for v in row.split(",")) for row in table] == [
        (0.0, 0.25), (1.0, 0.26), (3.0, 0.245)]  # x_ref + L/2 [m] against time [s]
    load = _values(comps["Load_profile"])["text"].splitlines()
    assert load[-1] == "3.0,7000.0"
    conns = {(cn.start, cn.end, cn.end_port) for cn in exported.connections}
    assert ("Load_profile", "Load", "F") in conns and ("Clock", "Reference", "in") in conns
    assert exported.duration == 3.0


def test_no_equivalent_options_are_named() -> None:
    c, x_st = _as_built(relief_valve={"area_law": "thesis"}, pump={"ripple": "thesis"},
                        cylinder={"friction_model": 1.0})
    exported = build_hopsan_model(c, export_scenario("step", x_st))
    kinds = {d.part: d.kind for d in exported.no_equivalent}
    assert set(kinds) == {"relief valve", "pump", "cylinder friction"}
    assert all(k == NO_EQUIVALENT for k in kinds.values())
    assert "NO HOPSAN EQUIVALENT: relief valve" in exported.xml


def test_differential_cylinder_and_matched_spool() -> None:
    """A single-rod cylinder becomes a HydraulicCylinderC with A_2 = A_1/φ (docs/model.md
    §3.1); a spool with unequal edges opens its B edges by 1/r and splits the leakage
    2r/(1+r) : 2/(1+r) as hydsize does (the total kept); a load that opposes retraction
    has no equivalent and says so."""
    circuit, x_st = _as_built("spoiler", servo_valve={"flow_ratio": 1.6},
                              load={"retraction": "opposed", "retraction_force": 2000.0})
    c, v = circuit.cylinder, circuit.servo_valve
    assert c.area_ratio > 1.0
    exported = build_hopsan_model(circuit, export_scenario("step", x_st))
    comps = _components(exported.xml)
    cyl = comps["Cylinder"]
    assert cyl.get("typename") == "HydraulicCylinderC"
    assert _num(cyl, "A_1#Value") == pytest.approx(c.piston_area, rel=1e-12)
    assert _num(cyl, "A_2#Value") == pytest.approx(c.piston_area / c.area_ratio, rel=1e-12)
    valve = comps["Servo_valve"]
    assert _num(valve, "f_pa#Value") == 1.0 and _num(valve, "f_at#Value") == 1.0
    assert _num(valve, "f_pb#Value") == pytest.approx(1 / 1.6, rel=1e-12)
    assert _num(valve, "f_bt#Value") == pytest.approx(1 / 1.6, rel=1e-12)
    kc = {n: _num(comps[n], "Kc#Value") for n in ("Leak_PA", "Leak_AT", "Leak_PB", "Leak_BT")}
    r = 1.6
    assert kc["Leak_PA"] == kc["Leak_AT"] and kc["Leak_PB"] == kc["Leak_BT"]
    assert kc["Leak_PA"] / kc["Leak_PB"] == pytest.approx(r, rel=1e-12)  # 2r/(1+r) : 2/(1+r)
    k_lam = (v.internal_leakage_coefficient / math.sqrt(v.leakage_test_pressure)
             * v.leakage_reference_viscosity / circuit.fluid.kinematic_viscosity)
    assert kc["Leak_PA"] + kc["Leak_PB"] == pytest.approx(2.0 * k_lam, rel=1e-12)
    assert "retraction load" in [d.part for d in exported.no_equivalent]


def _orifice_area_of(coefficient: float, circuit: CircuitParameters) -> float:
    """A = K / (c_d √(2/ρ)): the orifice whose turbulent coefficient is K [m²]."""
    return coefficient / (circuit.fluid.discharge_coefficient
                          * (2.0 / circuit.fluid.density) ** 0.5)


def test_scenarios_with_events_are_refused() -> None:
    _, x_st = _as_built()
    with pytest.raises(InputError, match="not a scenario the Hopsan export writes"):
        export_scenario("pump-failure", x_st)
    c, _ = _as_built()
    sc = export_scenario("step", x_st)
    from hydsize.simulation.events import parse_events

    with pytest.raises(InputError, match="timed events"):
        build_hopsan_model(c, sc.with_events(parse_events(["pump-stop at 3 s"], key="e")))
    far = Scenario("far", np.array([0.0, 1.0]), np.array([0.0, 0.3]), duration=2.0)
    with pytest.raises(InputError, match="leaves the cylinder's stroke"):
        build_hopsan_model(c, far)


# ------------------------------------------------------------------------ command line

def test_cli_writes_the_model_and_prints_the_mapping(tmp_path: Path) -> None:
    out = tmp_path / "servo.hmf"
    r = run("export", "--example", "thesis-as-built", "--hopsan", str(out), "--json")
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["output"] == str(out) and doc["initial"] == "equilibrium"
    assert {m["variable"] for m in doc["mapping"]} >= {"x_c", "p_S", "p_T", "p_in", "x_R"}
    assert all({"part", "kind", "hydsize", "hopsan"} <= set(d) for d in doc["differences"])
    ET.fromstring(out.read_text(encoding="utf-8"))
    # an existing file is replaced only with --force (docs/cli.md §5)
    r = run("export", "--example", "thesis-as-built", "--hopsan", str(out), "--force")
    assert r.exit_code == 0, r.stderr
    assert "Load#P1#Position" in r.stdout and "relief valve poppet" in r.stdout


def _design_file(tmp_path: Path, **changes: dict[str, object]) -> Path:
    path = tmp_path / "design.toml"
    hydsize.size(hydsize.example("thesis-as-built")).write(path)
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    for sec, values in changes.items():
        doc["simulation"].setdefault(sec, {}).update(values)
    path.write_text(tomli_w.dumps(doc), encoding="utf-8")
    return path


def test_cli_no_equivalent_warns_and_strict_refuses(tmp_path: Path) -> None:
    design = _design_file(tmp_path, relief_valve={"area_law": "thesis"})
    out = tmp_path / "m.hmf"
    r = run("export", str(design), "--hopsan", str(out))
    assert r.exit_code == 0, r.stderr
    assert "warning: relief valve has no Hopsan equivalent" in " ".join(r.stderr.split())
    assert out.exists()
    out.write_text("old", encoding="utf-8")
    r = run("export", str(design), "--hopsan", str(out), "--strict", "--force")
    assert r.exit_code == 2
    msg = " ".join(r.stderr.split())
    assert "simulation.relief_valve.area_law" in msg and "no Hopsan equivalent" in msg
    assert out.read_text(encoding="utf-8") == "old"  # nothing written


@pytest.mark.parametrize("case", ["no-folder", "folder", "bad-csv", "failure-scenario",
                                  "no-output"])
def test_cli_bad_input(tmp_path: Path, case: str) -> None:
    out = tmp_path / "m.hmf"
    args = ["export", "--example", "thesis-as-built", "--hopsan", str(out)]
    expect = {"no-folder": "output folder does not exist", "folder": "is a folder",
              "bad-csv": "bad.csv", "failure-scenario": "not a scenario the Hopsan export",
              "no-output": "--hopsan"}[case]
    if case == "no-folder":
        args[-1] = str(tmp_path / "missing" / "m.hmf")
    elif case == "folder":
        args[-1] = str(tmp_path)
    elif case == "bad-csv":
        bad = tmp_path / "bad.csv"
        bad.write_text("time,position\n0,0\n")
        args += ["--scenario", str(bad)]
    elif case == "failure-scenario":
        args += ["--scenario", "pump-failure"]
    else:
        args = args[:-2]
    r = run(*args)
    assert r.exit_code == 2, (r.stdout, r.stderr)
    assert expect in " ".join(r.stderr.split())
    assert "Traceback" not in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == (["bad.csv"] if case == "bad-csv"
                                                          else [])


def test_api_export_matches_the_command(tmp_path: Path) -> None:
    design = hydsize.size(hydsize.example("thesis-as-built"))
    exported = design.export_hopsan(tmp_path / "api.hmf", "aileron")
    assert (tmp_path / "api.hmf").read_text(encoding="utf-8") == exported.xml
    assert exported.scenario.name == "aileron-window"
    r = run("export", "--example", "thesis-as-built", "--scenario", "aileron", "--hopsan",
            str(tmp_path / "cli.hmf"))
    assert r.exit_code == 0, r.stderr
    norm = [ET.fromstring(p.read_text(encoding="utf-8")).find("system/objects")
            for p in (tmp_path / "api.hmf", tmp_path / "cli.hmf")]
    assert ET.tostring(norm[0]) == ET.tostring(norm[1])  # the same model, by either route


# ------------------------------------------------------------------------ round trip

HOPSANCLI = os.environ.get("HOPSANCLI")
#: Agreement asked of the round trip (issue 24): 2 %.
ROUND_TRIP_TOLERANCE = 0.02


def read_hopsan_csv(path: Path) -> dict[str, np.ndarray]:
    """HopsanCLI's ``--resultsCSVSort cols --resultsFullCSV`` file: one column per variable,
    three header rows (names, aliases, units)."""
    with path.open(newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    data = np.array([[float(x) for x in row] for row in rows[3:]])
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def run_hopsan(exported: HopsanExport, folder: Path) -> dict[str, np.ndarray]:
    """Simulate ``exported`` with HopsanCLI; hydsize's variables (by the export's mapping)
    and ``time``."""
    assert HOPSANCLI is not None
    model = folder / "model.hmf"
    model.write_text(exported.xml, encoding="utf-8")
    out = folder / "results.csv"
    done = subprocess.run([HOPSANCLI, "--log.corelogfile", str(folder / "core.log"), "-m",
                           str(model), "-s", "hmf", "--resultsCSVSort", "cols",
                           "--resultsFullCSV", str(out)], cwd=folder, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0 and out.exists(), done.stdout + done.stderr
    cols = read_hopsan_csv(out)
    series = {m.variable: m.scale * cols[m.hopsan] + m.offset for m in exported.mapping}
    series["time"] = cols["Time"]
    return series


def round_trip_figures(circuit: CircuitParameters, scenario: Scenario,
                       folder: Path) -> list[tuple[str, float, float]]:
    """(quantity, hydsize, Hopsan) for the settling time of each step and p_S, p_T and
    p_A − p_B at the end of each hold (docs/export.md round-trip table)."""
    exported = build_hopsan_model(circuit, scenario)
    hop = run_hopsan(exported, folder)
    ref = simulate(circuit, scenario)
    th, t = ref.time, hop["time"]
    rows: list[tuple[str, float, float]] = []
    for i, (t_step, x0, x1, t_end) in enumerate(scenario.step_events(), start=1):
        mine = settling_time(th, ref.state("x_c"), t_step, x0, x1, t_end)
        theirs = settling_time(t, hop["x_c"], t_step, x0, x1, t_end)
        assert mine is not None and theirs is not None
        rows.append((f"settling time, step {i} at {t_step:g} s [s]", mine, theirs))
    holds = [e[0] for e in scenario.step_events()] + [scenario.duration]
    for t_hold in holds:
        t_at = t_hold - 0.01  # the end of the hold before the step
        for name, label in (("p_S", "p_S"), ("p_T", "p_T")):
            rows.append((f"{label} at {t_at:g} s [Pa]", float(np.interp(t_at, th, ref.state(name))),
                         float(np.interp(t_at, t, hop[name]))))
        rows.append((f"p_A − p_B at {t_at:g} s [Pa]",
                     float(np.interp(t_at, th, ref.state("p_A") - ref.state("p_B"))),
                     float(np.interp(t_at, t, hop["p_A"] - hop["p_B"]))))
    return rows


@pytest.mark.slow
@pytest.mark.skipif(HOPSANCLI is None, reason="set HOPSANCLI to a HopsanCLI executable "
                    "(docs/export.md, Building HopsanCLI)")
def test_round_trip_with_hopsancli(tmp_path: Path) -> None:
    """HopsanCLI on the exported thesis-as-built circuit agrees with hydsize simulate within
    2 % (issue 24) in every step's settling time and in p_S, p_T and p_A − p_B at every hold.

    The model options match Hopsan's components: no Coulomb seal friction on the bootstrap
    piston (Hopsan's constant stick-slip friction and hydsize's pressure-dependent seals with
    their pre-sliding deflection may hold p_T at different points of the friction band);
    everything else is the design's default model.
    """
    circuit, x_st = _as_built(reservoir_seals={"friction_coefficient": 0.0})
    rows = round_trip_figures(circuit, export_scenario("step", x_st), tmp_path)
    assert len(rows) == 4 + 5 * 3
    for label, mine, theirs in rows:
        assert theirs == pytest.approx(mine, rel=ROUND_TRIP_TOLERANCE), label


@pytest.mark.slow
@pytest.mark.skipif(HOPSANCLI is None, reason="set HOPSANCLI to a HopsanCLI executable "
                    "(docs/export.md, Building HopsanCLI)")
def test_round_trip_with_the_default_seal_friction(tmp_path: Path) -> None:
    """With the design's own seal friction: both models hold a stuck bootstrap piston (a
    true stick state in hydsize's seal law, stick-slip in Hopsan's), so the figures of the
    frictionless round trip agree within 2 % here too (the seals' pressure dependence and
    pre-sliding deflection are the stated difference)."""
    circuit, x_st = _as_built()
    assert circuit.reservoir_seals.friction_coefficient > 0.0
    exported = build_hopsan_model(circuit, export_scenario("step", x_st))
    assert "bootstrap seal friction" in {d.part for d in exported.differences}
    rows = round_trip_figures(circuit, export_scenario("step", x_st), tmp_path)
    for label, mine, theirs in rows:
        assert theirs == pytest.approx(mine, rel=ROUND_TRIP_TOLERANCE), label


@pytest.mark.slow
@pytest.mark.skipif(HOPSANCLI is None, reason="set HOPSANCLI to a HopsanCLI executable "
                    "(docs/export.md, Building HopsanCLI)")
def test_round_trip_differential_cylinder(tmp_path: Path) -> None:
    """The single-rod spoiler (``hydsize example spoiler``) round-trips as the double-rod
    thesis does: settling times and p_S, p_T, p_A − p_B at every hold within 2 %."""
    circuit, x_st = _as_built("spoiler", reservoir_seals={"friction_coefficient": 0.0})
    assert circuit.cylinder.area_ratio > 1.0
    for label, mine, theirs in round_trip_figures(circuit, export_scenario("step", x_st),
                                                  tmp_path):
        assert theirs == pytest.approx(mine, rel=ROUND_TRIP_TOLERANCE), label


@pytest.mark.slow
@pytest.mark.skipif(HOPSANCLI is None, reason="set HOPSANCLI to a HopsanCLI executable "
                    "(docs/export.md, Building HopsanCLI)")
def test_round_trip_aileron_lookup_table(tmp_path: Path) -> None:
    """The linear aileron command (a Signal1DLookupTable over time) is followed alike: the
    position within 2 % of x_st at every logged sample, the worst tracking error and the
    extreme system and reservoir pressures within 2 %."""
    circuit, x_st = _as_built(reservoir_seals={"friction_coefficient": 0.0})
    sc = export_scenario("aileron", x_st)
    hop = run_hopsan(build_hopsan_model(circuit, sc), tmp_path)
    ref = simulate(circuit, sc)
    t = hop["time"]
    x_ref = np.interp(t, ref.time, ref.state("x_c"))
    assert np.abs(hop["x_c"] - x_ref).max() <= ROUND_TRIP_TOLERANCE * x_st
    assert (float(np.abs(sc.reference(t) - hop["x_c"]).max())
            == pytest.approx(ref.metrics["tracking_error_max"].value, rel=ROUND_TRIP_TOLERANCE))
    for name, metric in (("p_S", "system_pressure_min"), ("p_T", "reservoir_pressure_min"),
                         ("p_T", "reservoir_pressure_max")):
        pick = np.min if metric.endswith("min") else np.max
        assert float(pick(hop[name])) == pytest.approx(ref.metrics[metric].value,
                                                       rel=ROUND_TRIP_TOLERANCE), metric
