"""The estimation rules of hydsize.catalog.estimate.

A rule that uses independent data (a line-velocity band, a port's ISO 228-1 thread, a
second-order step response) is applied to the rated data of the thesis's own part, which it
does not see, and must reproduce the thesis's value within the rule's stated accuracy.  A
rule that scales from the thesis's part reproduces it by construction: for those the tests
check the scaling law (a property that can fail) and cross-check against independent data
where there is any.  Thesis values: Condessa (2024) Tables 4.1–4.7 as restated in
docs/model.md §2.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from hydsize.catalog import estimate as est
from hydsize.catalog import load_catalog
from hydsize.simulation.parameters import parameter_fields

CATALOG = load_catalog()


def _strip(part_id: str, *fields: str):  # type: ignore[no-untyped-def]
    """The part with ``fields`` removed, as if its data sheet did not give them."""
    p = CATALOG.get(part_id)
    data = {k: v for k, v in p.data.items() if k not in fields}
    return dataclasses.replace(p, data=data, derived={}, sources={}, assumed={})


def test_port_areas_reproduce_the_thesis_pump_within_the_velocity_band() -> None:
    """Thesis A10VO 18: q_max 59 L/min, suction port 7.9e-4 m², outlet 2.8e-4 m².  Both lie
    inside the rule's range (the velocity band), and the estimate at the band's geometric
    mean is within the band's half-width factor √(v_hi/v_lo) of each."""
    q = 59 / 6e4
    for band, thesis in ((est.SUCTION_VELOCITY_BAND, 7.9e-4),
                         (est.PRESSURE_VELOCITY_BAND, 2.8e-4)):
        a, lo, hi = est.port_area_from_flow(q, band)
        assert lo <= thesis <= hi
        factor = math.sqrt(band[1] / band[0])
        assert 1 / factor <= a / thesis <= factor
    # the thesis's velocities: 1.24 m/s suction, 3.5 m/s outlet (in the bands)
    assert q / 7.9e-4 == pytest.approx(1.245, abs=1e-3)
    assert q / 2.8e-4 == pytest.approx(3.51, abs=1e-2)


def test_estimate_part_applies_the_port_rule_to_the_thesis_pump() -> None:
    bare = _strip("rexroth-a10vo-53-18", "suction_port_area", "outlet_port_area",
                  "chamber_volume")
    got, why = est.estimate_part(bare)
    assert not why
    s = got[("pump", "suction_port_area")]
    assert s.low <= 7.9e-4 <= s.high and s.rule == "port_area_from_flow"
    o = got[("pump", "outlet_port_area")]
    assert o.low <= 2.8e-4 <= o.high
    v = got[("pump", "chamber_volume")]
    assert v.value == pytest.approx(6e-5)  # the anchor (by construction)
    assert v.low == pytest.approx(18e-6)  # thesis (3.21): V_P0 = displacement per rev


def test_chamber_volume_scales_with_the_displacement() -> None:
    """Geometric similarity, exponent 1: twice the displacement, twice the volume."""
    v1 = est.pump_chamber_volume(28e-6)[0]
    v2 = est.pump_chamber_volume(56e-6)[0]
    assert v2 / v1 == pytest.approx(2.0)


def test_relief_orifice_from_the_port_thread_reproduces_the_thesis_valve() -> None:
    """Thesis DBD NG6: A_ori = 1.13e-4 m².  NG6 is named by its port G1/4 (RE 25402 p.2),
    whose ISO 228-1 minor diameter 11.445 mm gives 1.029e-4 m²: 9 % low, inside the rule's
    ×0.5…×1.5 range."""
    a, lo, hi = est.relief_inlet_orifice_area(est.DBD_SIZE_PORTS[6])
    assert a == pytest.approx(math.pi / 4 * 11.445e-3**2)
    assert lo <= 1.13e-4 <= hi
    assert a / 1.13e-4 == pytest.approx(0.91, abs=0.01)


def test_relief_rules_reproduce_the_thesis_valve_and_scale_by_similarity() -> None:
    bare = _strip("rexroth-dbd-6k1x-315", "inlet_orifice_area", "poppet_mass",
                  "internal_volume", "seat_diameter", "cone_angle", "spring_rate")
    got, why = est.estimate_part(bare)
    assert not why
    thesis = {"seat_diameter": 4e-3, "poppet_mass": 0.1, "chamber_volume": 1.63e-6,
              "cone_angle": math.radians(60), "spring_stiffness": 22000.0}
    for fld, value in thesis.items():  # anchors: reproduced by construction
        assert got[("relief_valve", fld)].value == pytest.approx(value), fld
    # similarity: NG12 doubles lengths (seat), × 8 masses and volumes
    assert est.relief_seat_diameter(12)[0] == pytest.approx(8e-3)
    assert est.relief_poppet_mass(12)[0] == pytest.approx(0.8)
    assert est.relief_chamber_volume(12)[0] == pytest.approx(8 * 1.63e-6)


def test_relief_spring_keeps_the_thesis_travel_at_every_stage() -> None:
    """The spring of each stage is compressed as far at its highest setting as the
    thesis's at 315 bar: p_stage·π d²/4 / k is the same for every stage of a size, and
    scales with the size (travel ∝ d)."""
    def travel(stage: float, size: float) -> float:
        d = est.relief_seat_diameter(size)[0]
        return stage * math.pi / 4 * d**2 / est.relief_spring_rate(stage, size)[0]

    x_thesis = 315e5 * math.pi / 4 * 4e-3**2 / 22000.0  # 18.0 mm
    assert x_thesis == pytest.approx(18.0e-3, abs=0.05e-3)
    for stage in (25e5, 100e5, 400e5):
        assert travel(stage, 6) == pytest.approx(x_thesis)
    assert travel(100e5, 30) == pytest.approx(5 * x_thesis)


def test_step_rule_inverts_the_second_order_rise_time() -> None:
    """The rule's ω_n gives back the step time: simulate the second-order spool
    ẍ + 2ζω_n ẋ + ω_n² x = ω_n² and find where it first reaches 1 (hand integration,
    RK4 on a fine grid)."""
    t_r = 4e-3
    f = est.natural_frequency_from_step(t_r)[0]
    wn, z = 2 * math.pi * f, est.THESIS_VALVE_DAMPING
    x, v, t, dt = 0.0, 0.0, 0.0, 1e-7

    def acc(x: float, v: float) -> float:
        return wn**2 * (1.0 - x) - 2 * z * wn * v

    while x < 1.0:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + dt / 2 * k1v, acc(x + dt / 2 * k1x, v + dt / 2 * k1v)
        k3x, k3v = v + dt / 2 * k2v, acc(x + dt / 2 * k2x, v + dt / 2 * k2v)
        k4x, k4v = v + dt * k3v, acc(x + dt * k3x, v + dt * k3v)
        x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        t += dt
    assert t == pytest.approx(t_r, rel=1e-3)
    assert f == pytest.approx(245.6, abs=0.1)  # regression value of the rule (G77x, 4 ms)


def test_series_rule_gives_the_thesis_valve_with_a_wider_range_outside_its_series() -> None:
    same = est.natural_frequency_from_series(True)
    other = est.natural_frequency_from_series(False)
    assert same[0] == other[0] == pytest.approx(87.3)  # thesis 760C262A
    assert other[1] < same[1] and other[2] > same[2]
    # the thesis's measured leakage, 1 L/min and 0.8 L/min at 21 MPa, as it states the
    # coefficients (3 figures), equal to the simulator's defaults
    assert est.THESIS_VALVE_INTERNAL_LEAKAGE == pytest.approx((1e-3 / 60) / math.sqrt(21e6),
                                                              rel=3e-3)
    assert est.THESIS_VALVE_PILOT_LEAKAGE == pytest.approx((0.8e-3 / 60) / math.sqrt(21e6),
                                                           rel=5e-3)
    defaults = {f: d for s_, f, _u, _d, d, *_ in parameter_fields() if s_ == "servo_valve"}
    assert defaults["internal_leakage_coefficient"] == est.THESIS_VALVE_INTERNAL_LEAKAGE
    assert defaults["pilot_leakage_coefficient"] == est.THESIS_VALVE_PILOT_LEAKAGE


def test_accumulator_inlet_scaling_stays_below_the_port_threads() -> None:
    """Cube-root similarity from the thesis's SM50P-0.38 (12.7 mm): the estimates for the
    HYDAC SB330-4 (G1 1/4) and SB330-10 (G2) must fit through their fluid ports (below the
    ISO 228-1 minor diameters 38.95 and 56.66 mm) — an independent check of the rule."""
    d0 = est.accumulator_inlet_diameter(0.38e-3)[0]
    assert d0 == pytest.approx(12.7e-3)
    assert est.accumulator_inlet_diameter(8 * 0.38e-3)[0] == pytest.approx(2 * 12.7e-3)
    for pid in ("hydac-sb330-4", "hydac-sb330-10"):
        got, _ = est.estimate_part(CATALOG.get(pid))
        e = got[("accumulator", "inlet_diameter")]
        d1 = est.ISO228_MINOR_DIAMETER[est._thread(CATALOG.get(pid).data["port_thread"])]
        assert e.value < d1 and e.high <= d1 and e.low < e.value


def test_iso228_minor_diameters() -> None:
    """ISO 228-1 minor diameters [mm] (threadchart.net in inches × 25.4; G1/4 and G3/8 also
    Mechanical Engineer's Pocket Book §4.1.38: 11.445, 14.950)."""
    inches = {"G1/4": 0.4506, "G3/8": 0.5886, "G1/2": 0.7335, "G3/4": 0.9495, "G1": 1.1926,
              "G1 1/4": 1.5336, "G1 1/2": 1.7656, "G2": 2.2306}
    for t, d in inches.items():
        assert est.ISO228_MINOR_DIAMETER[t] == pytest.approx(d * 25.4e-3, abs=2e-6), t
    assert est._thread("G 1 1/4") == "G1 1/4" and est._thread("G1/4") == "G1/4"
    assert est._thread("M16x1.5") is None


@pytest.mark.parametrize("part", CATALOG.parts(), ids=lambda p: p.id)
def test_every_bundled_part_is_simulable(part) -> None:  # type: ignore[no-untyped-def]
    """Every parameter a part lacks has an estimate: no bundled part is not simulable, and
    every estimate lies inside its range, with its rule named."""
    got, why = est.estimate_part(part)
    assert not why, why
    for e in got.values():
        assert e.low <= e.value <= e.high and e.low > 0
        assert e.rule and e.how and e.plausible.contains(e.value)
        assert e.provenance(part.id).startswith(est.ESTIMATED_PREFIX)
        assert est.rule_of(e.provenance(part.id)) == e.rule


def test_a_part_without_the_rated_value_a_rule_needs_is_not_estimated() -> None:
    """No maximum flow (nor n_max): the port areas stay missing, and say why."""
    bare = _strip("rexroth-a10vo-31-28", "max_flow", "max_speed")
    got, why = est.estimate_part(bare)
    assert ("pump", "suction_port_area") not in got
    assert "maximum flow" in why[("pump", "suction_port_area")]
    bare = _strip("rexroth-dbd-6g1x-100", "nominal_size")
    got, why = est.estimate_part(bare)
    assert "nominal_size" in why[("relief_valve", "spring_stiffness")]


def test_units_are_the_simulators() -> None:
    units = {(s, f): (u, d) for s, f, u, d, *_ in parameter_fields()}
    for key, pair in est.SIM_UNITS.items():
        assert units[key] == pair, key
