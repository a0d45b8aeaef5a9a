"""Sliding seals: pressure-dependent friction with a true stick state (issue 19).

Each seal of a moving part (the bootstrap reservoir's two piston seals; the same functions
serve a cylinder's piston and rod seals) presses on its counter-surface with the squeeze of
its installation plus the pressure it seals.  Its Coulomb (running) friction is that
contact stress times a friction coefficient over the contact band:

    F_C,i = μ (σ_0 + |p_i|) π d_i b                                                   (1)

with μ the friction coefficient, σ_0 the contact stress of the squeeze alone, p_i the
pressure the seal holds (gauge: the other side is vented), d_i its sliding diameter and b
the width of the contact band.  This is the form of the Simscape Cylinder Friction block,
F_C = F_pr + f_cfr (p_A + p_B) (MathWorks, Simscape Fluids reference, "Cylinder Friction"),
with F_pr = μ σ_0 π d b and f_cfr = μ π d b, each seal at its own pressure, and of the
Parker O-Ring Handbook's running-friction estimate, a compression term plus a pressure term
(Parker ORD 5700, Appendix A6 "Friction Estimation", F = f_c L_p + f_h A_p).

Breakaway above running friction falls off with the velocity (Stribeck curve,
Armstrong-Hélouvry, Dupont & Canudas de Wit, Automatica 30 (1994) 1083–1138):

    g(v) = F_C + (F_S − F_C) exp(−(v/v_S)²),   F_S = r F_C                            (2)

**Stick.**  The friction force is that of the elasto-plastic single-state model (Dupont,
Hayward, Armstrong & Altpeter, "Single state elastoplastic friction models", IEEE Trans.
Automatic Control 47(5) (2002) 787–792), the LuGre model (Canudas de Wit, Olsson, Åström &
Lischinsky, IEEE Trans. Automatic Control 40(3) (1995) 419–425) with a purely elastic
pre-sliding range so that a stuck part does not drift:

    ż = v [1 − α(z, v) z / z_ss(v)],   z_ss(v) = g(v)/σ_0 · sign(v)                   (3)
    F = σ_0 z + σ_1 exp(−(v/v_S)²) ż + σ_2 v                                         (4)

z [m] is the mean deflection of the contact (the bristles), σ_0 [N/m] its tangential
stiffness, σ_1 [N·s/m] its damping, σ_2 [N·s/m] the viscous friction.  α = 0 while
|z| ≤ z_ba (elastic: ż = v, the part is stuck and the force is a spring's), rises smoothly
(½ sin(π (|z| − (z_ss + z_ba)/2)/(z_ss − z_ba)) + ½, Dupont et al. eq. 12) to 1 at |z| = z_ss
(gross sliding, F → g(v) sign(v) + σ_2 v), and is 0 when z and v have opposite signs (the
contact unloads elastically).  A constant force below breakaway therefore moves the part by
the deflection F/σ_0 and no further: no creep.  The equations are continuous in every state,
as the Rosenbrock solver needs; the force's only kink is in ż at v = 0.

σ_0 = F_S/δ from the pre-sliding displacement δ at breakaway; z_ba = :data:`ELASTIC_FRACTION`
× |z_ss|; σ_1 = 2 √(σ_0 M) (the moving mass M on the contact stiffness, critically damped;
it acts only at low velocity, (4)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_range, param

#: Fraction of the steady deflection |z_ss| below which the contact is purely elastic, z_ba
#: (hydsize choice: a stuck seal neither creeps nor drifts up to 70 % of its breakaway force;
#: Dupont et al. 2002 require 0 < z_ba < z_ss).
ELASTIC_FRACTION = 0.7
#: Damping ratio of the moving mass on the contact stiffness σ_0, σ_1 = 2 ζ √(σ_0 M)
#: (hydsize choice: critical, so a stuck part does not ring on its seals).
BRISTLE_DAMPING_RATIO = 1.0


@dataclass(frozen=True)
class SealParameters:
    """The seals of one moving part (equations (1)–(4) of :mod:`hydsize.components.seal`).

    The seal diameters come from the part (the reservoir's piston diameters); these are
    the seals' material and geometry, the same for each seal of the part.
    """

    friction_coefficient: float = param(
        0.1, unit="1", display="1",
        doc="friction coefficient μ of the seal on its counter-surface, oil-lubricated (1)",
        source="ESTIMATE (issue 19): 0.1 for an oil-lubricated elastomer or filled-PTFE seal "
               "on steel; no friction data of the seals is public",
        plausible=(0.05, 0.3, "lubricated PTFE-based seals ≈ 0.05, elastomer seals under "
                              "boundary lubrication up to ≈ 0.3 (HAWE Fluid Lexicon "
                              "'Sealing friction': quantitative data rarely available)"))
    contact_width: float = param(
        1.5e-3, unit="m", display="mm",
        doc="width b of each seal's contact band on the counter-surface (1)",
        source="ESTIMATE (issue 19): 1.5 mm, the flattened land of a 3.5 mm-section O-ring "
               "or the lip of a compact piston seal",
        plausible=(0.75e-3, 3.0e-3, "half to twice the estimate: a narrow lip seal to a wide "
                                    "compact seal"))
    squeeze_stress: float = param(
        1.0e6, unit="Pa", display="MPa",
        doc="contact stress σ_0 of the installation squeeze alone, without pressure (1); "
            "μ σ_0 π d b is the preload force F_pr of Simscape's cylinder friction",
        source="ESTIMATE (issue 19): 1 MPa, the order of an elastomer's squeeze stress at "
               "10–20 % compression (Parker ORD 5700 App. A6 gives it as the compression term "
               "f_c L_p; its chart values were not read)",
        plausible=(0.3e6, 3.0e6, "a lightly squeezed PTFE cap to a hard (90 Shore A) "
                                 "elastomer at 20 % squeeze"))
    breakaway_ratio: float = param(
        1.0, unit="1", display="1",
        doc="breakaway (static) over running friction F_S/F_C (2)",
        source="thesis Table 3.1 (Gonzalez 2012) shows no Stribeck peak (1.0)",
        plausible=(1.0, 3.0, "Parker ORD 5700 Appendix A6: break-out friction up to 3 × the "
                             "running friction after long dwell (70 durometer on an 8 µin "
                             "finish)"))
    stribeck_velocity: float = param(
        1.0e-3, unit="m/s", display="mm/s",
        doc="Stribeck velocity v_S over which breakaway friction falls to running friction (2)",
        source="hydsize choice: 1 mm/s, the blend scale of the cylinder friction",
        plausible=(1.0e-4, 1.0e-2, "a decade either side of the 1 mm/s choice (no data of "
                                   "these seals)"))
    viscous_friction: float = param(
        3.55e3, unit="N*s/m**2", display="N*s/m**2",
        doc="viscous friction per metre of sealed circumference σ_2/L (force per velocity "
            "per metre) (4)",
        source="ASSUMED transfer: thesis Table 3.1 (Gonzalez 2012), 1047 N·s/m linear term "
               "on the thesis cylinder's 0.295 m of seal (piston Ø50 + two rods Ø22 mm)",
        plausible=(0.0, 1.07e4, "none to three times the transferred value: the cylinder's "
                                "term holds for its own seals and speed range"))
    presliding_displacement: float = param(
        5.0e-5, unit="m", display="mm",
        doc="pre-sliding displacement δ: the seal's tangential deflection at breakaway; "
            "σ_0 = F_S/δ (3)",
        source="ESTIMATE (issue 19): 50 µm, about 1.5 % of a 3.5 mm seal cross-section "
               "sheared before gross sliding",
        plausible=(1.0e-5, 2.0e-4, "a stiff PTFE cap (10 µm) to a soft elastomer that rolls "
                                   "in its groove (0.2 mm)"))

    def __post_init__(self) -> None:
        """Check every parameter's range."""
        check_range(self, "friction_coefficient", low=0.0, low_inclusive=True, high=2.0)
        check_range(self, "contact_width", low=0.0, high=0.1)
        check_range(self, "squeeze_stress", low=0.0, low_inclusive=True, high=1e9)
        check_range(self, "breakaway_ratio", low=1.0, low_inclusive=True, high=10.0)
        check_range(self, "stribeck_velocity", low=0.0, high=10.0)
        check_range(self, "viscous_friction", low=0.0, low_inclusive=True, high=1e9)
        check_range(self, "presliding_displacement", low=0.0, high=0.01)

    def preload_force(self, diameter: float) -> float:
        """Return F_pr = μ σ_0 π d b [N] of one seal of sliding diameter ``diameter`` [m] (1).

        Parameters
        ----------
        diameter : float
            Sliding diameter d [m].

        Returns
        -------
        float
            F_pr [N].
        """
        return self.friction_coefficient * self.squeeze_stress * math.pi * diameter \
            * self.contact_width

    def pressure_coefficient(self, diameter: float) -> float:
        """Return the pressure coefficient f = μ π d b [N/Pa] of one seal: its friction per pascal it holds (1).

        Parameters
        ----------
        diameter : float
            Sliding diameter d [m].

        Returns
        -------
        float
            f [N/Pa].
        """
        return self.friction_coefficient * math.pi * diameter * self.contact_width


@kernel
def coulomb_force(pressure: float, preload: float, pressure_coefficient: float) -> float:
    """Return the running (Coulomb) friction F_C [N] of one seal holding ``pressure`` [Pa gauge] (1).

    ``preload`` F_pr [N] and ``pressure_coefficient`` f [N/Pa] as
    :meth:`SealParameters.preload_force` and :meth:`SealParameters.pressure_coefficient`:
    F_C = F_pr + f |p| (Simscape's F_C = F_pr + f_cfr (p_A + p_B), one seal, one pressure).

    Parameters
    ----------
    pressure : float
        Pressure the seal holds p [Pa, gauge] (the other side vented).
    preload : float
        F_pr [N].
    pressure_coefficient : float
        f [N/Pa].

    Returns
    -------
    float
        F_C [N].

    References
    ----------
    MathWorks, Simscape Fluids reference, "Cylinder Friction".
    Parker, O-Ring Handbook ORD 5700, Appendix A6 "Friction Estimation".
    """
    return preload + pressure_coefficient * abs(pressure)  # Eq. (1)


@kernel
def stribeck_level(velocity: float, coulomb: float, breakaway: float,
                   stribeck_velocity: float) -> float:
    """Return the steady friction magnitude g(v) [N] at ``velocity`` v [m/s] (2).

    g(v) = F_C + (F_S − F_C) exp(−(v/v_S)²).

    Parameters
    ----------
    velocity : float
        Sliding velocity v [m/s].
    coulomb : float
        Running friction F_C [N].
    breakaway : float
        Breakaway friction F_S [N].
    stribeck_velocity : float
        Stribeck velocity v_S [m/s].

    Returns
    -------
    float
        g(v) [N].

    References
    ----------
    Armstrong-Hélouvry, B.; Dupont, P.; Canudas de Wit, C., Automatica 30 (1994)
    1083–1138.
    """
    if breakaway == coulomb:
        return coulomb
    r = velocity / stribeck_velocity
    return coulomb + (breakaway - coulomb) * math.exp(-r * r)  # Eq. (2)


@kernel
def deflection_rate(velocity: float, deflection: float, level: float, stiffness: float,
                    presliding: float) -> float:
    """Return ż [m/s] of the contact deflection z [m] at sliding velocity v [m/s] (3).

    ``level`` g(v) [N] from :func:`stribeck_level`, ``stiffness`` σ_0 [N/m]; ``presliding``
    δ [m] stands for z_ss when σ_0 = 0 (a frictionless seal, whose z carries no force).
    Elastic (ż = v) below z_ba = ELASTIC_FRACTION |z_ss| and whenever z and v have opposite
    signs; sliding (ż → 0 at |z| = |z_ss|) through Dupont et al.'s sine blend (eq. 12).

    Parameters
    ----------
    velocity : float
        Sliding velocity v [m/s].
    deflection : float
        Contact deflection z [m].
    level : float
        g(v) [N].
    stiffness : float
        Contact stiffness σ_0 [N/m].
    presliding : float
        Pre-sliding displacement δ [m].

    Returns
    -------
    float
        ż [m/s].

    References
    ----------
    Dupont, P.; Hayward, V.; Armstrong, B.; Altpeter, F., "Single state elastoplastic
    friction models", IEEE Trans. Automatic Control 47(5) (2002) 787–792.  Eq. 12.
    """
    z_ss = level / stiffness if stiffness > 0.0 else presliding
    if z_ss <= 0.0:
        return velocity
    az = abs(deflection)
    if velocity * deflection <= 0.0:
        return velocity  # α = 0: unloading, or at rest
    z_ba = ELASTIC_FRACTION * z_ss
    if az <= z_ba:
        return velocity
    if az >= z_ss:
        alpha = 1.0
    else:
        alpha = 0.5 * math.sin(math.pi * (az - 0.5 * (z_ss + z_ba)) / (z_ss - z_ba)) + 0.5
    return velocity * (1.0 - alpha * az / z_ss)  # Eq. (3)


@kernel
def friction_force(deflection: float, rate: float, velocity: float, stiffness: float,
                   damping: float, viscous: float, stribeck_velocity: float) -> float:
    """Return the friction force [N] opposing ``velocity`` v [m/s] (4).

    σ_0 z + σ_1 exp(−(v/v_S)²) ż + σ_2 v, with z [m], ż [m/s] (``rate``), σ_0 [N/m],
    σ_1 [N·s/m] (``damping``), σ_2 [N·s/m] (``viscous``).

    Parameters
    ----------
    deflection : float
        Contact deflection z [m].
    rate : float
        ż [m/s].
    velocity : float
        Sliding velocity v [m/s].
    stiffness : float
        σ_0 [N/m].
    damping : float
        σ_1 [N·s/m].
    viscous : float
        σ_2 [N·s/m].
    stribeck_velocity : float
        v_S [m/s].

    Returns
    -------
    float
        F [N].

    References
    ----------
    Canudas de Wit, C.; Olsson, H.; Åström, K. J.; Lischinsky, P., IEEE Trans. Automatic
    Control 40(3) (1995) 419–425.
    Dupont, P.; Hayward, V.; Armstrong, B.; Altpeter, F., "Single state elastoplastic
    friction models", IEEE Trans. Automatic Control 47(5) (2002) 787–792.
    """
    r = velocity / stribeck_velocity
    return (stiffness * deflection + damping * math.exp(-r * r) * rate
            + viscous * velocity)  # Eq. (4)


def contact_stiffness(breakaway_force: float, presliding_displacement: float) -> float:
    """Return σ_0 = F_S/δ [N/m], the contact stiffness that reaches the breakaway force at δ (3).

    Parameters
    ----------
    breakaway_force : float
        Breakaway force F_S [N].
    presliding_displacement : float
        Pre-sliding displacement δ [m].

    Returns
    -------
    float
        σ_0 [N/m].
    """
    return breakaway_force / presliding_displacement


def contact_damping(stiffness: float, mass: float) -> float:
    """Return σ_1 = 2 ζ √(σ_0 M) [N·s/m], ζ = :data:`BRISTLE_DAMPING_RATIO` (4).

    For the moving mass ``mass`` M [kg] on the contact stiffness σ_0 [N/m].

    Parameters
    ----------
    stiffness : float
        σ_0 [N/m].
    mass : float
        Moving mass M [kg].

    Returns
    -------
    float
        σ_1 [N·s/m].
    """
    return 2.0 * BRISTLE_DAMPING_RATIO * math.sqrt(stiffness * mass)


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def coulomb_force_slope(pressure: float, pressure_coefficient: float) -> float:
    """dF_C/dp [N/Pa] of :func:`coulomb_force`: f sign(p), +f at p = 0 (the forward side).

    Parameters
    ----------
    pressure : float
        Pressure the seal holds p [Pa, gauge].
    pressure_coefficient : float
        f [N/Pa].

    Returns
    -------
    float
        dF_C/dp [N/Pa].
    """
    return pressure_coefficient if pressure >= 0.0 else -pressure_coefficient


@kernel
def stribeck_level_partials(velocity: float, coulomb: float, breakaway: float,
                            stribeck_velocity: float) -> tuple[float, float, float]:
    """(∂g/∂v [N·s/m], ∂g/∂F_C [-], ∂g/∂F_S [-]) of :func:`stribeck_level` (2).

    With e = exp(−(v/v_S)²): ∂g/∂v = −2 (F_S − F_C) e v/v_S², ∂g/∂F_C = 1 − e,
    ∂g/∂F_S = e (for F_S = F_C these give ∂g/∂v = 0 and, with F_S = r F_C, r = 1, a total
    ∂g/∂F_C of 1, as the law's shortcut g = F_C).

    Parameters
    ----------
    velocity : float
        Sliding velocity v [m/s].
    coulomb, breakaway : float
        F_C, F_S [N].
    stribeck_velocity : float
        v_S [m/s].

    Returns
    -------
    tuple of float
        (∂g/∂v [N·s/m], ∂g/∂F_C [-], ∂g/∂F_S [-]).
    """
    r = velocity / stribeck_velocity
    e = math.exp(-r * r)
    return -2.0 * (breakaway - coulomb) * e * r / stribeck_velocity, 1.0 - e, e


@kernel
def deflection_rate_partials(velocity: float, deflection: float, level: float,
                             stiffness: float, presliding: float
                             ) -> tuple[float, float, float]:
    """(∂ż/∂v [-], ∂ż/∂z [1/s], ∂ż/∂g [m/(s·N)]) of :func:`deflection_rate` (3).

    Elastic (ż = v): (1, 0, 0).  Otherwise, with z_ss = g/σ_0, ρ = |z|/z_ss and
    H(ρ) = α(ρ) ρ, so that ż = v (1 − H(ρ)):

        ∂ż/∂v = 1 − H,   ∂ż/∂z = −v H'(ρ) sign(z)/z_ss,   ∂ż/∂g = v H'(ρ) ρ/(z_ss σ_0),

    H' = α + ρ α', α' = (π/2) cos(π (ρ − (1 + E)/2)/(1 − E))/(1 − E) in the blend
    (E = :data:`ELASTIC_FRACTION`, Dupont et al. 2002 eq. 12) and α = 1, α' = 0 in gross
    sliding.  ∂ż/∂g = 0 when σ_0 = 0 (z_ss = δ does not depend on g).  At the law's kinks
    (v z = 0, |z| = z_ba, |z| = z_ss) the side taken is the one the code's branches give
    at the point itself.

    Parameters
    ----------
    velocity : float
        Sliding velocity v [m/s].
    deflection : float
        Contact deflection z [m].
    level : float
        g(v) [N].
    stiffness : float
        Contact stiffness σ_0 [N/m].
    presliding : float
        Pre-sliding displacement δ [m].

    Returns
    -------
    tuple of float
        (∂ż/∂v [-], ∂ż/∂z [1/s], ∂ż/∂g [m/(s·N)]).
    """
    z_ss = level / stiffness if stiffness > 0.0 else presliding
    if z_ss <= 0.0:
        return 1.0, 0.0, 0.0
    if velocity * deflection <= 0.0:
        return 1.0, 0.0, 0.0
    az = abs(deflection)
    if az <= ELASTIC_FRACTION * z_ss:
        return 1.0, 0.0, 0.0
    rho = az / z_ss
    if az >= z_ss:
        alpha = 1.0
        d_alpha = 0.0
    else:
        width = 1.0 - ELASTIC_FRACTION
        phase = math.pi * (rho - 0.5 * (1.0 + ELASTIC_FRACTION)) / width
        alpha = 0.5 * math.sin(phase) + 0.5
        d_alpha = 0.5 * math.pi * math.cos(phase) / width
    d_h = alpha + rho * d_alpha
    sign = 1.0 if deflection > 0.0 else -1.0
    d_g = velocity * d_h * rho / (z_ss * stiffness) if stiffness > 0.0 else 0.0
    return 1.0 - alpha * rho, -velocity * d_h * sign / z_ss, d_g


@kernel
def friction_force_partials(deflection: float, rate: float, velocity: float, stiffness: float,
                            damping: float, viscous: float, stribeck_velocity: float
                            ) -> tuple[float, float, float]:
    """Return (∂F/∂z [N/m], ∂F/∂ż [N·s/m], ∂F/∂v [N·s/m]) of :func:`friction_force` (4) at fixed ż.

    σ_0, σ_1 e and σ_2 − 2 σ_1 e ż v/v_S², e = exp(−(v/v_S)²).  ``deflection`` is unused
    (F is linear in z); it keeps the law's argument list.

    Parameters
    ----------
    deflection : float
        Contact deflection z [m] (unused).
    rate : float
        ż [m/s].
    velocity : float
        Sliding velocity v [m/s].
    stiffness, damping, viscous : float
        σ_0 [N/m], σ_1 [N·s/m], σ_2 [N·s/m].
    stribeck_velocity : float
        v_S [m/s].

    Returns
    -------
    tuple of float
        (∂F/∂z [N/m], ∂F/∂ż [N·s/m], ∂F/∂v [N·s/m]).
    """
    r = velocity / stribeck_velocity
    e = math.exp(-r * r)
    return stiffness, damping * e, viscous - 2.0 * damping * e * rate * r / stribeck_velocity
