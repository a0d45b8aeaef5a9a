"""Seal friction with a true stick state (components/seal.py; issue 19).

Evidence: the pressure dependence equals the hand calculation of (1) and Simscape's form;
the Stribeck curve's limits (2); the deflection law (3) is elastic below z_ba, unloads
elastically, and stops at z_ss; at a constant sliding velocity the force settles on the
steady curve g(v) + σ_2 v; a mass held by the seal under a constant force below breakaway
moves by the elastic deflection F/σ_0 and then not at all (no creep, no drift over 30 s),
where the old tanh-regularised law crept; above breakaway it slides.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from hydsize.components.seal import (
    ELASTIC_FRACTION,
    SealParameters,
    contact_damping,
    contact_stiffness,
    coulomb_force,
    deflection_rate,
    friction_force,
    stribeck_level,
)
from hydsize.errors import ParameterError


def test_coulomb_force_is_simscape_form_with_each_seal_at_its_pressure():
    """F_C = F_pr + f |p| with F_pr = μ σ_0 π d b and f = μ π d b (Simscape Cylinder
    Friction: F_C = F_pr + f_cfr (p_A + p_B)); hand calculation for d = 50 mm."""
    se = SealParameters(friction_coefficient=0.12, contact_width=2e-3, squeeze_stress=0.8e6)
    d = 0.05
    f_pr = 0.12 * 0.8e6 * math.pi * 0.05 * 2e-3  # 30.16 N
    f_p = 0.12 * math.pi * 0.05 * 2e-3  # 3.770e-5 N/Pa
    assert se.preload_force(d) == pytest.approx(f_pr, rel=1e-12)
    assert se.pressure_coefficient(d) == pytest.approx(f_p, rel=1e-12)
    assert coulomb_force(0.0, f_pr, f_p) == f_pr
    assert coulomb_force(100e5, f_pr, f_p) == pytest.approx(30.159 + 376.99, rel=1e-4)
    # a seal presses as hard against a pressure from either side
    assert coulomb_force(-2e5, f_pr, f_p) == coulomb_force(2e5, f_pr, f_p)


def test_stribeck_level_limits():
    fc, fs, vs = 100.0, 300.0, 1e-3
    assert stribeck_level(0.0, fc, fs, vs) == fs
    assert stribeck_level(-0.0, fc, fs, vs) == fs
    assert stribeck_level(1.0, fc, fs, vs) == pytest.approx(fc, rel=1e-12)
    assert stribeck_level(vs, fc, fs, vs) == pytest.approx(fc + (fs - fc) / math.e, rel=1e-12)
    assert stribeck_level(2e-3, fc, fc, vs) == fc  # no peak


def test_deflection_law_regions():
    g, sigma0, delta = 300.0, 300.0 / 50e-6, 50e-6
    z_ss = g / sigma0
    v = 1e-3
    # elastic up to z_ba: ż = v (stuck, a spring)
    for z in (0.0, 0.5 * ELASTIC_FRACTION * z_ss, ELASTIC_FRACTION * z_ss):
        assert deflection_rate(v, z, g, sigma0, delta) == v
    # unloading (z and v of opposite sign): elastic
    assert deflection_rate(-v, 0.9 * z_ss, g, sigma0, delta) == -v
    # gross sliding at z_ss: the deflection stays
    assert deflection_rate(v, z_ss, g, sigma0, delta) == pytest.approx(0.0, abs=1e-15)
    assert deflection_rate(-v, -z_ss, g, sigma0, delta) == pytest.approx(0.0, abs=1e-15)
    # beyond z_ss (the level fell): relaxes back
    assert deflection_rate(v, 1.2 * z_ss, g, sigma0, delta) < 0.0
    # continuous across z_ba and monotone between z_ba and z_ss
    zs = np.linspace(ELASTIC_FRACTION * z_ss, z_ss, 50)
    rates = [deflection_rate(v, z, g, sigma0, delta) for z in zs]
    assert rates[0] == pytest.approx(v)
    assert all(a >= b for a, b in zip(rates, rates[1:], strict=False))
    # a frictionless seal (σ_0 = 0) carries no force whatever z does
    assert friction_force(1e-5, deflection_rate(v, 1e-5, 0.0, 0.0, delta), v, 0.0, 0.0, 0.0,
                          1e-3) == 0.0


def _stuck_mass(force, se_level, *, t_end=30.0, mass=2.2, viscous=0.0, ratio=1.0,
                ramp=0.05):
    """A mass on the seal under an external force ramped (C¹) to a constant over ``ramp``
    seconds (a quasi-static load, no dynamic overshoot); the solution of (x, v, z)."""
    fc = se_level
    fs = ratio * fc
    vs = 1e-3
    delta = 50e-6
    sigma0 = contact_stiffness(fs, delta)
    sigma1 = contact_damping(sigma0, mass)

    def rhs(t, y):
        x, v, z = y
        s = min(t / ramp, 1.0)
        level = stribeck_level(v, fc, fs, vs)
        dz = deflection_rate(v, z, level, sigma0, delta)
        f = friction_force(z, dz, v, sigma0, sigma1, viscous, vs)
        return [v, (force * s * s * (3.0 - 2.0 * s) - f) / mass, dz]

    sol = solve_ivp(rhs, (0.0, t_end), [0.0, 0.0, 0.0], method="LSODA", rtol=1e-8,
                    atol=[1e-12, 1e-10, 1e-12], dense_output=True)
    assert sol.success
    return sol, sigma0


@pytest.mark.parametrize("fraction", [0.5, 0.9])
def test_stuck_mass_under_constant_sub_breakaway_force_does_not_creep(fraction):
    """A constant force below breakaway moves the mass by its deflection and then not at all:
    the displacement is F/σ_0 in the elastic range (below 70 % of breakaway), bounded by a
    few pre-sliding displacements δ above it (Dupont et al.'s plastic pre-sliding), and does
    not change between 10 s and 30 s (the old tanh(v/v_r) law crept at v = F/(F_C/v_r) for
    ever)."""
    f_c = 350.0  # the thesis reservoir's seals
    sol, sigma0 = _stuck_mass(fraction * f_c, f_c)
    x10, x30 = sol.sol(10.0)[0], sol.sol(30.0)[0]
    assert 0.0 < x30 <= 2 * 50e-6  # bounded by the pre-sliding displacement
    assert abs(x30 - x10) < 1e-12  # no drift
    if fraction <= ELASTIC_FRACTION:  # purely elastic: x = F/σ_0
        assert x30 == pytest.approx(fraction * f_c / sigma0, rel=1e-6)
    # the old regularised law under the same force slid at v = F/(F_C/v_r) > 0 for ever:
    # 0.5·350 N / (350 N / 1 µm/s) = 0.5 µm/s, 15 µm in 30 s, and never stopped
    v_old = fraction * f_c / (f_c / 1e-6)
    assert v_old * 30.0 > 1e-5


def test_mass_above_breakaway_slides_on_the_steady_curve():
    """Above breakaway the mass accelerates; at a steady sliding velocity the deflection
    sits at z_ss and the force is g(v) + σ_2 v (LuGre's steady state)."""
    f_c = 350.0
    sol, _ = _stuck_mass(1.5 * f_c, f_c, t_end=0.2, viscous=3300.0)
    # steady: (F − F_C)/σ_2 = 175/3300 = 53 mm/s
    v_end = sol.sol(0.2)[1]
    assert v_end == pytest.approx(0.5 * f_c / 3300.0, rel=1e-3)


def test_parameters_refuse_negative_friction():
    with pytest.raises(ParameterError, match="friction_coefficient = -0.1"):
        SealParameters(friction_coefficient=-0.1)
    with pytest.raises(ParameterError, match="breakaway_ratio = 0.5"):
        SealParameters(breakaway_ratio=0.5)
    with pytest.raises(ParameterError) as exc:
        SealParameters(presliding_displacement=0.0)
    assert exc.value.field == "presliding_displacement"


def test_every_estimate_has_its_plausible_range():
    import dataclasses

    for f in dataclasses.fields(SealParameters):
        rng = f.metadata.get("plausible")
        assert rng is not None, f.name
        assert rng.contains(f.default), f.name
