"""Bootstrap reservoir (docs/model.md §3.6)."""

import pytest

from hydsize.components.reservoir import (
    ReservoirParameters,
    damping_coefficient,
    estimated_piston_mass,
    piston_force,
    reservoir_volumes,
    seal_coulomb_force,
)
from hydsize.components.seal import SealParameters
from hydsize.errors import ParameterError


def _res(**kw):
    # Parker 3810041 (docs/model.md parts table)
    return ReservoirParameters(low_pressure_area=4.8e-2, high_pressure_area=1.9e-3,
                               piston_mass=19.2, **kw)


def test_area_ratio_matches_catalogue_derivation():
    # catalog-sources.md §6 (D): 1.9e-3 / 4.8e-2 = 0.0396
    assert _res().area_ratio == pytest.approx(0.0396, abs=1e-4)


def test_static_balance_is_eq_3_38():
    r = _res()
    p_s = 70e5
    assert piston_force(p_s * r.area_ratio, p_s, 4.8e-2, 1.9e-3) == pytest.approx(0.0, abs=1e-6)


def test_volumes_move_in_opposite_directions():
    vt0, vhp0 = reservoir_volumes(0.01, 4.8e-2, 1.9e-3, 0.04, 0.0, 0.0)
    vt1, vhp1 = reservoir_volumes(0.02, 4.8e-2, 1.9e-3, 0.04, 0.0, 0.0)
    assert vt1 - vt0 == pytest.approx(4.8e-4) and vhp1 - vhp0 == pytest.approx(-1.9e-5)


def test_damping_from_ratio():
    # B_R = 2ζ√(kM), k = β A_T²/V_T: docs/model.md §3.8 "about 2 kHz" for V_T ≈ 1 L
    r = _res()
    k = 1.4e9 * 4.8e-2**2 / 1e-3
    zeta = r.damping_ratio
    assert damping_coefficient(r, 1.4e9, 1e-3) == pytest.approx(2 * zeta * (k * 19.2) ** 0.5)
    f_hz = (k / 19.2) ** 0.5 / (2 * 3.141592653589793)
    assert 1500 < f_hz < 2500


def test_bad_values():
    with pytest.raises(ParameterError, match="smaller than low_pressure_area"):
        ReservoirParameters(low_pressure_area=1e-3, high_pressure_area=2e-3, piston_mass=1.0)
    with pytest.raises(ParameterError, match="piston_mass = -3 kg"):
        ReservoirParameters(low_pressure_area=4.8e-2, high_pressure_area=1.9e-3,
                            piston_mass=-3.0)


def test_seal_diameters_and_length_hand_calculation():
    # d_T = √(4·4.8e-2/π) = 247.2 mm, d_S = √(4·1.9e-3/π) = 49.2 mm → L = π·0.2964 = 0.9312 m
    r = _res()
    assert r.low_pressure_diameter == pytest.approx(0.2472, abs=1e-4)
    assert r.high_pressure_diameter == pytest.approx(0.04918, abs=1e-5)
    assert r.seal_length == pytest.approx(0.9312, rel=1e-4)


def test_each_seal_at_its_own_pressure_hand_calculation():
    """F_C = μ (σ_0 + p_T) π d_T b + μ (σ_0 + p_S) π d_S b (issue 19's estimate): with
    μ 0.1, b 1.5 mm, σ_0 1 MPa, p_S 77 bar, p_T = p_S·A_S/A_T = 3.05 bar:
    reservoir seal 0.1·1.305e6·π·0.2472·1.5e-3 = 152.0 N, high-pressure seal
    0.1·8.7e6·π·0.04918·1.5e-3 = 201.6 N, total ≈ 0.35 kN (against the 4.72 kN the model
    assumed before)."""
    r, se = _res(), SealParameters()
    p_s = 77e5
    p_t = p_s * r.area_ratio
    f = seal_coulomb_force(se, r, p_s, p_t)
    hand = (0.1 * (1e6 + p_t) * 3.141592653589793 * 0.2472 * 1.5e-3
            + 0.1 * (1e6 + p_s) * 3.141592653589793 * 0.04918 * 1.5e-3)
    assert f == pytest.approx(hand, rel=2e-4)
    assert 340.0 < f < 360.0
    # the pressure term alone: 1 bar more on the high-pressure seal adds μ π d_S b · 1e5
    df = seal_coulomb_force(se, r, p_s + 1e5, p_t) - f
    assert df == pytest.approx(0.1 * 3.141592653589793 * r.high_pressure_diameter * 1.5e-3
                               * 1e5, rel=1e-12)


def test_piston_mass_estimate_from_the_geometry():
    """Aluminium disc 2700 kg/m³ × 4.8e-2 m² × 10 mm = 1.296 kg plus a steel plunger
    7850 kg/m³ × 1.9e-3 m² × (40 + 20) mm = 0.895 kg: 2.19 kg, not the unit's 19.2 kg."""
    assert estimated_piston_mass(4.8e-2, 1.9e-3, 0.04) == pytest.approx(1.296 + 0.8949,
                                                                        rel=1e-3)
    # it grows with the stroke by the plunger alone
    assert (estimated_piston_mass(4.8e-2, 1.9e-3, 0.05)
            - estimated_piston_mass(4.8e-2, 1.9e-3, 0.04)) == pytest.approx(7850 * 1.9e-3 * 0.01)
