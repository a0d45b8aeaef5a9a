"""Symmetric cylinder (docs/model.md §3.1)."""

import pytest

from hydsize.components.cylinder import (
    CylinderParameters,
    chamber_volumes,
    piston_acceleration,
    polynomial_friction_force,
)
from hydsize.errors import ParameterError


def test_chamber_volumes_at_mid_stroke_and_sum_constant():
    # CGT3 MS2 50/22-500 (docs/model.md Table 4.1): A = 1.58e-3 m², L = 0.5 m, "volume 3.95e-4 m³"
    # = A·L/2, i.e. one chamber at mid-stroke (our reading of the table)
    va, vb = chamber_volumes(0.0, 1.58e-3, 1.58e-3, 0.5, 0.0, 0.0)
    assert va == pytest.approx(3.95e-4, rel=1e-3) and vb == pytest.approx(va)
    va2, vb2 = chamber_volumes(0.1, 1.58e-3, 1.58e-3, 0.5, 1e-5, 1e-5)
    assert va2 + vb2 == pytest.approx(2 * 3.95e-4 + 2e-5, rel=1e-3)
    assert va2 > vb2  # extension grows A


def test_polynomial_friction_reduces_to_thesis_branches_away_from_zero():
    # Table 3.1 (Gonzalez 2012): advance 6.511e4 v³ + 1.298e3 v² + 1.047e3 v + 1.498e3
    v = 0.1
    adv = 6.511e4 * v**3 + 1.298e3 * v**2 + 1.047e3 * v + 1.498e3
    assert polynomial_friction_force(v, 1e-3) == pytest.approx(adv, rel=1e-9)
    v = -0.1
    ret = -7.6699e4 * v**2 - 3.049e3 * v - 1.542e3
    assert polynomial_friction_force(v, 1e-3) == pytest.approx(ret, rel=1e-9)


def test_polynomial_friction_smooth_through_zero():
    f0 = polynomial_friction_force(0.0, 1e-3)
    assert f0 == pytest.approx(0.5 * (1.498e3 - 1.542e3))
    fs = [polynomial_friction_force(v * 1e-5, 1e-3) for v in range(-10, 11)]
    assert all(b > a for a, b in zip(fs, fs[1:], strict=False))


def test_sign_load_pushes_back_and_pressure_extends():
    # F_L opposes +x (docs/model.md §0); p_A > p_B extends
    assert piston_acceleration(0.0, 0.0, 1.58e-3, 1.58e-3, 0.0, 6880.0, 0.0, 13.1) < 0
    assert piston_acceleration(5e6, 0.0, 1.58e-3, 1.58e-3, 0.0, 0.0, 0.0, 13.1) > 0


@pytest.mark.parametrize("field,value,match", [
    ("dead_volume", 0.0, "dead_volume = 0 m\\*\\*3 is not physical: it must be > 0"),
    ("moving_mass", -1.0, "moving_mass = -1 kg is not physical"),
    ("piston_area", float("nan"), "not a finite number"),
    ("friction_model", 2.0, "friction_model"),
])
def test_non_physical_values_raise_parameter_error(field, value, match):
    kw = dict(piston_area=1.58e-3, stroke=0.5, moving_mass=13.1)
    kw[field] = value
    with pytest.raises(ParameterError, match=match):
        CylinderParameters(**kw)
