"""Regularised turbulent orifice (docs/model.md §3.8; used by (3.8)–(3.10), (3.16), (3.28), (3.30)).

The square-root law q = c_d A √(2/ρ) · sign(Δp) √|Δp| has infinite slope at Δp = 0, which
an implicit solver cannot linearise.  hydsize replaces s(Δp) = sign(Δp)·√|Δp| by

    s(Δp) = Δp / (Δp² + p_tr²)^¼

(docs/model.md §3.8): smooth (C∞), odd, slope 1/√p_tr at Δp = 0 (laminar region), and equal to the
√ law within (1 + (p_tr/Δp)²)^(−¼), i.e. −0.25 % at Δp = 10·p_tr, −0.0025 % at 100·p_tr.
"""

from __future__ import annotations

import math

from hydsize.components._kernel import kernel


@kernel
def regularised_sqrt(pressure_drop: float, transition_pressure: float) -> float:
    """Return the regularised signed square root s(Δp) [√Pa] (docs/model.md §3.8).

    Parameters
    ----------
    pressure_drop : float
        Δp across the orifice [Pa], positive in the flow direction named.
    transition_pressure : float
        p_tr [Pa] > 0, the pressure below which the law turns laminar (linear).

    Returns
    -------
    float
        s(Δp) = Δp / (Δp² + p_tr²)^¼ [√Pa].

    Examples
    --------
    Far above p_tr it is the square root within (1 + (p_tr/Δp)²)^(−¼) (the module's bound):

    >>> s = regularised_sqrt(100e5, 1e3)
    >>> abs(s / 100e5**0.5 - 1.0) < 1e-8
    True
    """
    # x^(1/4) as √√x: two correctly rounded square roots, several times cheaper than a
    # power and within an ulp of it (the right-hand side evaluates this ten times)
    return pressure_drop / math.sqrt(math.sqrt(pressure_drop * pressure_drop
                                               + transition_pressure * transition_pressure))


@kernel
def orifice_coefficient(discharge_coefficient: float, area: float, density: float) -> float:
    """Return the turbulent orifice coefficient c_d A √(2/ρ) [m³/(s·√Pa)] (3.16), (3.28), (3.30).

    Parameters
    ----------
    discharge_coefficient : float
        c_d [-].
    area : float
        Orifice area A [m²].
    density : float
        Fluid density ρ [kg/m³].

    Returns
    -------
    float
        c_d A √(2/ρ) [m³/(s·√Pa)].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.16), (3.28), (3.30).
    """
    return discharge_coefficient * area * math.sqrt(2.0 / density)


@kernel
def orifice_flow(coefficient: float, pressure_drop: float, transition_pressure: float) -> float:
    """Return the flow q = K · s(Δp) [m³/s] through an orifice of coefficient K [m³/(s·√Pa)].

    Parameters
    ----------
    coefficient : float
        K [m³/(s·√Pa)] (:func:`orifice_coefficient`).
    pressure_drop : float
        Δp [Pa], positive in the flow direction named.
    transition_pressure : float
        p_tr [Pa] (:func:`regularised_sqrt`).

    Returns
    -------
    float
        q [m³/s], the sign of Δp.
    """
    return coefficient * regularised_sqrt(pressure_drop, transition_pressure)


@kernel
def smoothstep(s: float) -> float:
    """Return the C¹ ramp 0 → 1 on s ∈ [0, 1] (3s² − 2s³), clamped outside; a regularisation helper.

    Parameters
    ----------
    s : float
        Argument [-].

    Returns
    -------
    float
        The ramp [-] in [0, 1].
    """
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 1.0
    return s * s * (3.0 - 2.0 * s)


@kernel
def contact_force(penetration: float, velocity_into: float, stiffness: float,
                  damping: float, smoothing_depth: float) -> float:
    """Return the force of a stiff end stop or seat [N], pushing out of the contact (≥ 0 sense).

    F = k·δ + c·v·min(δ/δ_s, 1) for penetration δ > 0 (else 0): a spring-damper whose
    damping fades in over the first δ_s of penetration so that the force is continuous
    when contact starts at non-zero velocity (hydsize choice, docs/model.md §3.1 "stiff
    spring-damper").  ``velocity_into`` is the velocity that increases δ [m/s].

    Parameters
    ----------
    penetration : float
        Penetration δ [m] (≤ 0: no contact).
    velocity_into : float
        Velocity that increases δ [m/s].
    stiffness : float
        Contact stiffness k [N/m].
    damping : float
        Contact damping c [N·s/m].
    smoothing_depth : float
        Depth δ_s over which the damping fades in [m].

    Returns
    -------
    float
        F [N] (≥ 0).
    """
    if penetration <= 0.0:
        return 0.0
    ramp = penetration / smoothing_depth
    if ramp > 1.0:
        ramp = 1.0
    f = stiffness * penetration + damping * velocity_into * ramp
    return f if f > 0.0 else 0.0


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def regularised_sqrt_slope(pressure_drop: float, transition_pressure: float) -> float:
    """ds/dΔp [1/√Pa] of :func:`regularised_sqrt`.

    Differentiating s = Δp (Δp² + p_tr²)^(−1/4):

        s'(Δp) = (Δp²/2 + p_tr²) / (Δp² + p_tr²)^(5/4),

    1/√p_tr at Δp = 0 (the laminar slope), → 1/(2√|Δp|) far from it (the √ law's).

    Parameters
    ----------
    pressure_drop : float
        Δp [Pa].
    transition_pressure : float
        p_tr [Pa] > 0.

    Returns
    -------
    float
        ds/dΔp [1/√Pa].
    """
    a = pressure_drop * pressure_drop + transition_pressure * transition_pressure
    return ((0.5 * pressure_drop * pressure_drop + transition_pressure * transition_pressure)
            / (a * math.sqrt(math.sqrt(a))))


@kernel
def smoothstep_slope(s: float) -> float:
    """d/ds of :func:`smoothstep`: 6 s (1 − s) on (0, 1), 0 outside [1/unit of s].

    Parameters
    ----------
    s : float
        Argument [-].

    Returns
    -------
    float
        d smoothstep/ds [-].
    """
    if s <= 0.0 or s >= 1.0:
        return 0.0
    return 6.0 * s * (1.0 - s)


@kernel
def contact_force_partials(penetration: float, velocity_into: float, stiffness: float,
                           damping: float, smoothing_depth: float) -> tuple[float, float]:
    """(∂F/∂δ [N/m], ∂F/∂v [N·s/m]) of :func:`contact_force` F = k δ + c v min(δ/δ_s, 1).

    In contact (δ > 0, F > 0): ∂F/∂δ = k + c v/δ_s while δ < δ_s (the damping fading in),
    k beyond; ∂F/∂v = c min(δ/δ_s, 1).  Out of contact, or where the force would pull
    (clipped at 0): both 0.

    Parameters
    ----------
    penetration : float
        Penetration δ [m].
    velocity_into : float
        Velocity that increases δ [m/s].
    stiffness : float
        k [N/m].
    damping : float
        c [N·s/m].
    smoothing_depth : float
        δ_s [m].

    Returns
    -------
    tuple of float
        (∂F/∂δ [N/m], ∂F/∂v [N·s/m]).
    """
    if penetration <= 0.0:
        return 0.0, 0.0
    ramp = penetration / smoothing_depth
    if ramp >= 1.0:
        if stiffness * penetration + damping * velocity_into <= 0.0:
            return 0.0, 0.0
        return stiffness, damping
    if stiffness * penetration + damping * velocity_into * ramp <= 0.0:
        return 0.0, 0.0
    return stiffness + damping * velocity_into / smoothing_depth, damping * ramp
