"""Fluid properties against temperature (hydsize.fluid): sourced points, ASTM D341
interpolation, density and bulk modulus laws, the leakage factor, and refusals."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize import fluid as fl
from hydsize.errors import ParameterError

K = 273.15


@pytest.mark.parametrize("t_c, cst", [(-54.0, 2450.0), (-40.0, 495.0), (40.0, 13.5),
                                      (100.0, 5.1)])
def test_mil_prf_5606_reproduces_the_data_sheet_points(t_c, cst):
    # Phillips 66 X/C 5606J typical values, at the data sheet's precision
    nu = fl.kinematic_viscosity("MIL-PRF-5606", t_c + K)
    assert nu * 1e6 == pytest.approx(cst, rel=1e-9)


def _walther_z(nu: float) -> float:
    return math.log10(math.log10(nu * 1e6 + 0.7))


@settings(deadline=None)
@given(st.floats(min_value=-54.0, max_value=100.0))
def test_walther_between_the_points_is_linear_in_log_t(t_c):
    """ASTM D341: log log(ν + 0.7) is linear in log T between adjacent points, and ν is
    monotone (falls with temperature)."""
    pts = fl.FLUIDS["MIL-PRF-5606"].viscosity_points
    t = t_c + K
    (t1, n1), (t2, n2) = next(((a, b) for a, b in zip(pts[:-1], pts[1:], strict=True)
                               if t <= b[0]))
    nu = fl.kinematic_viscosity("MIL-PRF-5606", t)
    w = (math.log10(t) - math.log10(t1)) / (math.log10(t2) - math.log10(t1))
    assert _walther_z(nu) == pytest.approx((1 - w) * _walther_z(n1) + w * _walther_z(n2),
                                           abs=1e-12)
    assert min(n1, n2) * (1 - 1e-12) <= nu <= max(n1, n2) * (1 + 1e-12)


def test_walther_hand_value_at_0_c():
    """Hand calculation of ASTM D341 through (−40 °C, 495 cSt) and (40 °C, 13.5 cSt):
    z1 = log log 495.7 = 0.42993, z2 = log log 14.2 = 0.06194, B = (z1 − z2)/(log 313.15 −
    log 233.15) = 2.8766, ν(273.15 K) = 10^10^(z1 − B log(273.15/233.15)) − 0.7 = 50.36 cSt."""
    assert fl.kinematic_viscosity("MIL-PRF-5606", 273.15) * 1e6 == pytest.approx(50.36,
                                                                                rel=2e-4)


def test_density_hand_value():
    """0.871 × 999.0 = 870.1 kg/m³ at 60 °F (15.56 °C); at −40 °C, α = 0.00046/°F ×
    1.8 = 8.28e-4 /K: 870.1 / (1 − 8.28e-4 × 55.56) = 912.1 kg/m³."""
    assert fl.density("MIL-PRF-5606", (60 - 32) / 1.8 + K) == pytest.approx(870.1, rel=1e-4)
    assert fl.density("MIL-PRF-5606", -40 + K) == pytest.approx(912.1, rel=1e-4)


def test_bulk_modulus_lee_reference_and_temperature_factor():
    """Lee: B_ref = 260 000 psi = 1.7926 GPa; E_T 1.10 at 60 °F, 0.86 at 160 °F; at 110 °F
    (midway) E_T = 0.98.  Outside the two points the factor is held."""
    b_ref = 260_000 * 6894.757293168
    f_to_k = lambda f: (f - 32) / 1.8 + K  # noqa: E731
    assert fl.bulk_modulus("MIL-PRF-5606", f_to_k(60)) == pytest.approx(1.10 * b_ref)
    assert fl.bulk_modulus("MIL-PRF-5606", f_to_k(110)) == pytest.approx(0.98 * b_ref)
    assert fl.bulk_modulus("MIL-PRF-5606", f_to_k(160)) == pytest.approx(0.86 * b_ref)
    assert fl.bulk_modulus("MIL-PRF-5606", -40 + K) == pytest.approx(1.10 * b_ref)
    # a grade without a published B_ref keeps hydsize's default effective β
    assert fl.bulk_modulus("ISO-VG-32", 40 + K) == fl.BULK_MODULUS


def test_iso_vg_grades_are_their_iso_3448_mid_points_at_40_c():
    assert fl.kinematic_viscosity("ISO-VG-32", 40 + K) == pytest.approx(32e-6)
    assert fl.kinematic_viscosity("iso-vg-46", 40 + K) == pytest.approx(46e-6)


def test_outside_the_data_is_refused_with_the_range():
    with pytest.raises(ParameterError, match=r"from -54 °C to 100 °C"):
        fl.kinematic_viscosity("MIL-PRF-5606", 120 + K)
    with pytest.raises(ParameterError, match=r"only at 40 °C"):
        fl.fluid_properties("ISO-VG-32", -40 + K)


def test_unknown_fluid_names_the_known_ones():
    with pytest.raises(ParameterError, match=r"known fluids MIL-PRF-5606, ISO-VG-32"):
        fl.known_fluid("Skydrol LD-4")
    with pytest.raises(ParameterError, match=r"no public data was found"):
        fl.known_fluid("MIL-PRF-83282")


def test_laminar_viscosity_factor_is_the_viscosity_ratio():
    cold = fl.Fluid(**fl.fluid_properties("MIL-PRF-5606", -40 + K))
    assert fl.laminar_viscosity_factor(46e-6, cold.kinematic_viscosity) == pytest.approx(
        46.0 / 495.0)
    assert fl.laminar_viscosity_factor(46e-6, fl.Fluid().kinematic_viscosity) == 1.0


def test_every_fluid_has_a_source_per_property():
    for data in fl.FLUIDS.values():
        assert set(data.sources) == {"kinematic_viscosity", "density", "bulk_modulus"}
        assert all(len(s) > 20 for s in data.sources.values())
        ts = [t for t, _ in data.viscosity_points]
        assert ts == sorted(ts)
