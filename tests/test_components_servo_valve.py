"""Servo valve (docs/model.md §3.2, §2 items 1 and 2)."""

import math

import pytest

from hydsize.components.servo_valve import (
    ServoValveParameters,
    edge_flows,
    opening,
    pilot_leakage,
    spool_acceleration,
)
from hydsize.sizing import catalog_flow_coefficient, edge_flow_coefficient

GPM = 3.785411784e-3 / 60


PSI_1000 = 1000 * 6894.757293168  # [Pa], NIST SP 811


def _valve():
    return ServoValveParameters(rated_flow=10 * GPM, natural_frequency=87.3)


def test_edge_coefficient_is_sqrt2_catalogue():
    # thesis Table 4.3: 10 gpm at Moog's 1000 psi → K_v,cat = 2.40e-7; K_edge = √2 K_v,cat
    v = _valve()
    assert v.rated_pressure_drop == pytest.approx(1000 * 6894.757293168)  # the default
    assert float(f"{v.catalog_flow_coefficient:.3g}") == 2.40e-7
    assert v.edge_flow_coefficient == pytest.approx(
        edge_flow_coefficient(catalog_flow_coefficient(10 * GPM, PSI_1000)), rel=1e-12)


def test_rated_flow_at_rated_total_drop():
    # at full opening with the rated 1000 psi total drop (500 psi per edge, no load): Q_n
    v = _valve()
    k = v.edge_flow_coefficient
    q_pa, q_at, q_pb, q_bt = edge_flows(1.0, PSI_1000, 0.0, PSI_1000 / 2, PSI_1000 / 2, k, 0.0,
                                        0.0, 1e4)
    assert q_pa == pytest.approx(10 * GPM, rel=1e-4)
    assert q_bt == pytest.approx(q_pa, rel=1e-12)
    assert q_at == 0.0 and q_pb == 0.0


def test_reduces_to_thesis_eq_3_8_for_positive_opening():
    # (3.8): q_VA = K u √(p_S − p_A), q_VB = K u √(p_B − p_T) when leakage is zero
    k = 3.4e-7
    q_pa, _, _, q_bt = edge_flows(0.4, 80e5, 3e5, 50e5, 10e5, k, 0.0, 0.0, 1e4)
    assert q_pa == pytest.approx(k * 0.4 * math.sqrt(30e5), rel=1e-4)  # p_tr regularisation
    assert q_bt == pytest.approx(k * 0.4 * math.sqrt(7e5), rel=1e-4)


def test_leakage_at_null_matches_measurement():
    # docs/model.md parts table: K_vin = 3.63e-9 ↔ 1 L/min at 21 MPa; pilot 2.90e-9 ↔ 0.8 L/min
    q_pa, *_ = edge_flows(0.0, 21e6, 0.0, 0.0, 0.0, 3.4e-7, 3.63e-9, 0.0, 1e4)
    assert q_pa * 6e4 == pytest.approx(1.0, rel=0.01)
    assert pilot_leakage(21e6, 0.0, 2.90e-9, 1e4) * 6e4 == pytest.approx(0.8, rel=0.01)
    # the laminar law (the default) gives the same at the test pressure …
    v = _valve()
    k_ori, k_lam = v.leakage_coefficients(46e-6)
    assert k_ori == 0.0
    q_lam, *_ = edge_flows(0.0, 21e6, 0.0, 0.0, 0.0, 3.4e-7, k_ori, k_lam, 1e4)
    assert q_lam == pytest.approx(q_pa, rel=0.01)
    # … and is linear in Δp below it: at 35 bar, 35/210 of it (the orifice law: √(35/210))
    q35, *_ = edge_flows(0.0, 35e5, 0.0, 0.0, 0.0, 3.4e-7, k_ori, k_lam, 1e4)
    assert q35 == pytest.approx(v.internal_leakage_coefficient * math.sqrt(21e6) * 35 / 210,
                                rel=1e-12)


def test_laminar_leakage_scales_as_one_over_viscosity():
    """q = k Δp/μ: ten times the viscosity, a tenth of the leakage; the orifice law (the
    thesis's, and the pilot's) does not change with it (issue 19)."""
    v = _valve()
    _, k46 = v.leakage_coefficients(46e-6)
    _, k460 = v.leakage_coefficients(460e-6)
    _, k5 = v.leakage_coefficients(5.1e-6)
    assert k460 == pytest.approx(k46 / 10, rel=1e-12)
    assert k5 == pytest.approx(k46 * 46 / 5.1, rel=1e-12)
    ori = ServoValveParameters(rated_flow=10 * GPM, natural_frequency=87.3,
                               internal_leakage_law="orifice")
    assert ori.leakage_coefficients(46e-6) == ori.leakage_coefficients(460e-6) == (3.63e-9, 0.0)
    # ν_ref: the test fluid's viscosity, where the coefficient holds as given
    ref = ServoValveParameters(rated_flow=10 * GPM, natural_frequency=87.3,
                               leakage_reference_viscosity=32e-6)
    assert ref.leakage_coefficients(32e-6)[1] == pytest.approx(3.63e-9 / math.sqrt(21e6))


def test_opening_saturates_and_spool_static_gain_is_one():
    assert opening(20.0, 10.0) == 1.0 and opening(-20.0, 10.0) == -1.0
    assert opening(5.0, 10.0) == 0.5
    w = 2 * math.pi * 87.3
    assert spool_acceleration(3.0, 3.0, 0.0, w, 0.9) == 0.0  # (3.7) DC gain 1
    assert spool_acceleration(3.0, 0.0, 0.0, w, 0.9) == pytest.approx(w**2 * 3.0)


def test_negative_opening_connects_p_to_b():
    q_pa, q_at, q_pb, q_bt = edge_flows(-0.5, 70e5, 0.0, 30e5, 30e5, 3.4e-7, 0.0, 0.0, 1e4)
    assert q_pb > 0 and q_at > 0 and q_pa == 0 and q_bt == 0


@pytest.mark.parametrize("law", ["laminar", "orifice"])
def test_flow_ratio_splits_both_leakage_laws_and_keeps_their_total(law: str) -> None:
    """A spool of flow ratio r (docs/model.md §3.2): B edges K_edge/r; each leakage law split
    2r/(1+r) on the A edges and 2/(1+r) on the B edges, the total A + B that of the
    symmetric valve; r = 1 gives the symmetric valve's coefficients exactly."""
    r = 1.6
    sym = ServoValveParameters(rated_flow=10 * GPM, natural_frequency=87.3,
                               internal_leakage_law=law)
    matched = ServoValveParameters(rated_flow=10 * GPM, natural_frequency=87.3,
                                   internal_leakage_law=law, flow_ratio=r)
    k_ori, k_lam = sym.leakage_coefficients(20e-6)
    e1 = sym.edge_coefficients(20e-6)
    assert e1 == (sym.edge_flow_coefficient, sym.edge_flow_coefficient, k_ori, k_ori, k_lam,
                  k_lam)
    e = matched.edge_coefficients(20e-6)
    assert e.edge_a == sym.edge_flow_coefficient
    assert e.edge_b == pytest.approx(sym.edge_flow_coefficient / r, rel=1e-12)
    assert (e.leak_a, e.leak_b) == pytest.approx((2 * r / (1 + r) * k_ori, 2 / (1 + r) * k_ori),
                                                 rel=1e-12)
    assert (e.laminar_a, e.laminar_b) == pytest.approx(
        (2 * r / (1 + r) * k_lam, 2 / (1 + r) * k_lam), rel=1e-12)
    assert e.leak_a + e.leak_b == pytest.approx(2 * k_ori, rel=1e-12)
    assert e.laminar_a + e.laminar_b == pytest.approx(2 * k_lam, rel=1e-12)
    # the one law chosen: the other's coefficients are 0
    assert (k_ori == 0.0) == (law == "laminar") and (k_lam == 0.0) == (law == "orifice")


def test_split_edges_reduce_to_the_symmetric_law_and_book_the_laminar_part() -> None:
    """edge_flows_split with equal pairs is edge_flows; its laminar part is K_lam Δp on each
    edge (by hand), its B edges the B coefficients."""
    from hydsize.components.servo_valve import edge_flows_split

    args = (0.3, 80e5, 3e5, 50e5, 20e5)
    assert edge_flows_split(*args, 3.4e-7, 3.4e-7, 1e-9, 1e-9, 2e-13, 2e-13, 1e4) == \
        edge_flows(*args, 3.4e-7, 1e-9, 2e-13, 1e4)
    # no metering (u = 0) and no orifice leakage: each edge K_lam,i Δp exactly
    q_pa, q_at, q_pb, q_bt = edge_flows_split(0.0, 80e5, 3e5, 50e5, 20e5, 3.4e-7, 2e-7, 0.0,
                                              0.0, 3e-13, 1e-13, 1e4)
    assert (q_pa, q_at) == pytest.approx((3e-13 * 30e5, 3e-13 * 47e5), rel=1e-12)
    assert (q_pb, q_bt) == pytest.approx((1e-13 * 60e5, 1e-13 * 17e5), rel=1e-12)
