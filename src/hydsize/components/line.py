"""Pressure loss of a straight line, and a line in series with an orifice (issue 8 item 5).

Darcy–Weisbach with Churchill's friction factor, which covers the laminar, transitional and
turbulent regimes in one smooth expression (smoothness matters to the implicit solver):

    Δp_line = f(Re, ε/D) · (L/D) · ρ v² / 2,   v = q / (π D²/4),   Re = v D / ν
    f = 8 [(8/Re)¹² + (A + B)^(−3/2)]^(1/12)                                       # Eq. 20
    A = [−2.457 ln((7/Re)^0.9 + 0.27 ε/D)]¹⁶,   B = (37530/Re)¹⁶

S. W. Churchill, "Friction-factor equation spans all fluid-flow regimes", *Chemical
Engineering* 84 (24), 91–92, 1977 (the same correlation as ``fluids.friction.Churchill_1977``
of Caleb Bell's `fluids` library, against which the tests check it).  f → 64/Re as Re → 0
(Hagen–Poiseuille); below Re = 1 the laminar law is used directly (identical there to
double precision, and free of the overflow of (8/Re)¹²).

The pump's suction port (an orifice, docs/model.md §3.4) and the suction line carry the same flow:
:func:`series_flow` solves q from the total pressure difference (bracketed Illinois
iteration to machine precision).  Pressures in Pa (differences, so gauge or absolute alike).
"""

from __future__ import annotations

import math

from hydsize.components._kernel import kernel
from hydsize.components.orifice import regularised_sqrt, regularised_sqrt_slope

#: Below this Reynolds number the Hagen–Poiseuille law replaces Churchill's expression.
LAMINAR_LIMIT = 1.0


@kernel
def churchill_friction_factor(reynolds: float, relative_roughness: float) -> float:
    """Return the Darcy friction factor f [-] of Churchill (1977), Eq. 20, for Re > 0.

    Parameters
    ----------
    reynolds : float
        Reynolds number Re > 0 [-].
    relative_roughness : float
        ε/D [-].

    Returns
    -------
    float
        f [-].

    References
    ----------
    Churchill, S. W., "Friction-factor equation spans all fluid-flow regimes", *Chemical
    Engineering* 84 (24), 91–92, 1977, Eq. 20.

    Examples
    --------
    Laminar flow gives the Hagen–Poiseuille 64/Re:

    >>> round(churchill_friction_factor(100.0, 0.0), 6)
    0.64
    """
    a = (-2.457 * math.log((7.0 / reynolds) ** 0.9 + 0.27 * relative_roughness)) ** 16
    b = (37530.0 / reynolds) ** 16
    return 8.0 * ((8.0 / reynolds) ** 12 + (a + b) ** -1.5) ** (1.0 / 12.0)


@kernel
def line_pressure_loss(flow: float, length: float, bore: float, kinematic_viscosity: float,
                       density: float, roughness: float) -> float:
    """Return the pressure loss Δp [Pa] of ``flow`` [m³/s] through a straight line (odd in the flow).

    Parameters
    ----------
    flow : float
        Flow q [m³/s].
    length : float
        Line length L [m].
    bore : float
        Inner diameter D [m].
    kinematic_viscosity : float
        ν [m²/s].
    density : float
        ρ [kg/m³].
    roughness : float
        Absolute roughness ε [m].

    Returns
    -------
    float
        Δp_line [Pa] (a pressure difference), the sign of ``flow``.

    References
    ----------
    Churchill, S. W., "Friction-factor equation spans all fluid-flow regimes", *Chemical
    Engineering* 84 (24), 91–92, 1977, Eq. 20.
    """
    area = 0.25 * math.pi * bore * bore
    v = abs(flow) / area
    re = v * bore / kinematic_viscosity
    if re < LAMINAR_LIMIT:
        # Hagen–Poiseuille, 128 μ L q / (π D⁴) = 32 μ L v / D²
        dp = 32.0 * density * kinematic_viscosity * length * v / (bore * bore)
    else:
        f = churchill_friction_factor(re, roughness / bore)
        dp = f * (length / bore) * 0.5 * density * v * v
    return dp if flow >= 0.0 else -dp


@kernel
def series_flow(orifice_coefficient: float, pressure_difference: float,
                transition_pressure: float, length: float, bore: float,
                kinematic_viscosity: float, density: float, roughness: float) -> float:
    """Return the flow q [m³/s] through an orifice and a line in series under ``pressure_difference``.

    Solves q = c s(Δp − Δp_line(q)) (c: ``orifice_coefficient`` c_d A √(2/ρ), s the
    regularised square root of :mod:`hydsize.components.orifice`).  The residual is
    monotone in q, bracketed by 0 and the orifice-alone flow; Illinois iteration.

    Parameters
    ----------
    orifice_coefficient : float
        c = c_d A √(2/ρ) [m³/(s·√Pa)].
    pressure_difference : float
        Total pressure difference Δp [Pa].
    transition_pressure : float
        p_tr [Pa] of the regularised square root.
    length : float
        Line length L [m] (0: the orifice alone).
    bore : float
        Inner diameter D [m].
    kinematic_viscosity : float
        ν [m²/s].
    density : float
        ρ [kg/m³].
    roughness : float
        Absolute roughness ε [m].

    Returns
    -------
    float
        q [m³/s], the sign of Δp.
    """
    dp = abs(pressure_difference)
    hi = orifice_coefficient * regularised_sqrt(dp, transition_pressure)
    if hi == 0.0 or length == 0.0:
        return hi if pressure_difference >= 0.0 else -hi
    lo = 0.0
    f_lo = -hi
    dpl_hi = line_pressure_loss(hi, length, bore, kinematic_viscosity, density, roughness)
    f_hi = hi - orifice_coefficient * regularised_sqrt(dp - dpl_hi, transition_pressure)
    # tighten the bracket at the line-alone estimate (exact for a laminar line taking the
    # whole drop), so that a line-dominated case starts next to its root
    q = hi * dp / (dp + dpl_hi)
    fq = q - orifice_coefficient * regularised_sqrt(
        dp - line_pressure_loss(q, length, bore, kinematic_viscosity, density, roughness),
        transition_pressure)
    if fq > 0.0:
        hi, f_hi = q, fq
    else:
        lo, f_lo = q, fq
    side = 0
    for _ in range(100):
        q = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        fq = q - orifice_coefficient * regularised_sqrt(
            dp - line_pressure_loss(q, length, bore, kinematic_viscosity, density, roughness),
            transition_pressure)
        if fq == 0.0 or (hi - lo) <= 1e-13 * hi:
            break
        if fq > 0.0:
            hi, f_hi = q, fq
            if side == 1:
                f_lo *= 0.5
            side = 1
        else:
            lo, f_lo = q, fq
            if side == -1:
                f_hi *= 0.5
            side = -1
        if abs(fq) <= 1e-12 * q:
            break
    return q if pressure_difference >= 0.0 else -q


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def churchill_friction_factor_slope(reynolds: float, relative_roughness: float) -> float:
    """df/dRe [-] of :func:`churchill_friction_factor` (Churchill 1977, Eq. 20).

    With f = 8 g^(1/12), g = (8/Re)¹² + (A + B)^(−3/2), A = L¹⁶, L = −2.457 ln X,
    X = (7/Re)^0.9 + 0.27 ε/D, B = (37530/Re)¹⁶:

        df/dRe = f g' / (12 g),   g' = −12 (8/Re)¹²/Re − 3/2 (A + B)^(−5/2) (A' + B'),
        A' = 16 A L'/L,   L' = −2.457 X'/X,   X' = −0.9 (7/Re)^0.9/Re,   B' = −16 B/Re.

    Parameters
    ----------
    reynolds : float
        Reynolds number Re > 0 [-].
    relative_roughness : float
        ε/D [-].

    Returns
    -------
    float
        df/dRe [-].
    """
    x7 = (7.0 / reynolds) ** 0.9
    x = x7 + 0.27 * relative_roughness
    lg = -2.457 * math.log(x)
    a = lg ** 16
    b = (37530.0 / reynolds) ** 16
    lam = (8.0 / reynolds) ** 12
    ab = a + b
    g = lam + ab ** -1.5
    f = 8.0 * g ** (1.0 / 12.0)
    dx = -0.9 * x7 / reynolds
    dl = -2.457 * dx / x
    da = 16.0 * a * dl / lg
    db = -16.0 * b / reynolds
    dg = -12.0 * lam / reynolds - 1.5 * ab ** -2.5 * (da + db)
    return f * dg / (12.0 * g)


@kernel
def line_pressure_loss_slope(flow: float, length: float, bore: float,
                             kinematic_viscosity: float, density: float,
                             roughness: float) -> float:
    """dΔp_line/dq [Pa·s/m³] of :func:`line_pressure_loss` (even in the flow).

    Laminar (Re < 1): 32 ρ ν L/(D² a), a = π D²/4.  Otherwise, with v = |q|/a,
    d/dq [f (L/D) ρ v²/2] = (L/D) (ρ/2) (f'(Re) (D/ν) v² + 2 f v)/a, f' of
    :func:`churchill_friction_factor_slope`.

    Parameters
    ----------
    flow : float
        Flow q [m³/s].
    length : float
        Line length L [m].
    bore : float
        Inner diameter D [m].
    kinematic_viscosity : float
        ν [m²/s].
    density : float
        ρ [kg/m³].
    roughness : float
        Absolute roughness ε [m].

    Returns
    -------
    float
        dΔp_line/dq [Pa·s/m³].
    """
    area = 0.25 * math.pi * bore * bore
    v = abs(flow) / area
    re = v * bore / kinematic_viscosity
    if re < LAMINAR_LIMIT:
        return 32.0 * density * kinematic_viscosity * length / (bore * bore * area)
    rr = roughness / bore
    f = churchill_friction_factor(re, rr)
    df = churchill_friction_factor_slope(re, rr)
    return ((length / bore) * 0.5 * density
            * (df * (bore / kinematic_viscosity) * v * v + 2.0 * f * v) / area)


@kernel
def series_flow_slope(orifice_coefficient: float, pressure_difference: float, flow: float,
                      transition_pressure: float, length: float, bore: float,
                      kinematic_viscosity: float, density: float, roughness: float) -> float:
    """dq/dΔp [m³/(s·Pa)] of :func:`series_flow` at its solution ``flow`` q.

    Implicit differentiation of q = c s(Δp − Δp_line(q)) (both odd, so the slope is even):

        dq/dΔp = c s'(a) / (1 + c s'(a) Δp_line'(|q|)),   a = |Δp| − Δp_line(|q|),

    with s' of :func:`hydsize.components.orifice.regularised_sqrt_slope` and Δp_line' of
    :func:`line_pressure_loss_slope`; c s'(Δp) without a line (L = 0).

    Parameters
    ----------
    orifice_coefficient : float
        c = c_d A √(2/ρ) [m³/(s·√Pa)].
    pressure_difference : float
        Total pressure difference Δp [Pa].
    flow : float
        The solution q of :func:`series_flow` [m³/s].
    transition_pressure : float
        p_tr [Pa].
    length : float
        Line length L [m].
    bore : float
        Inner diameter D [m].
    kinematic_viscosity : float
        ν [m²/s].
    density : float
        ρ [kg/m³].
    roughness : float
        Absolute roughness ε [m].

    Returns
    -------
    float
        dq/dΔp [m³/(s·Pa)].
    """
    if orifice_coefficient == 0.0:
        return 0.0
    dp = abs(pressure_difference)
    if length == 0.0:
        return orifice_coefficient * regularised_sqrt_slope(dp, transition_pressure)
    aq = abs(flow)
    a = dp - line_pressure_loss(aq, length, bore, kinematic_viscosity, density, roughness)
    cs = orifice_coefficient * regularised_sqrt_slope(a, transition_pressure)
    return cs / (1.0 + cs * line_pressure_loss_slope(aq, length, bore, kinematic_viscosity,
                                                     density, roughness))
