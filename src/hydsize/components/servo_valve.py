"""Four-way closed-centre servo valve: spool dynamics, four metering edges, leakage (docs/model.md §3.2).

Spool (3.7): U_c(s)/U_n(s) = ω_nv² / (s² + 2 ξ ω_nv s + ω_nv²).
Opening u = clip(U_c / U_nom, −1, 1), u⁺ = max(u, 0), u⁻ = max(−u, 0).  Edge flows (3.8), (3.9)
as docs/model.md restates them, each with its internal leakage K_vin (docs/model.md §2 item 2):

    q_PA = K_edge u⁺ s(p_S − p_A) + q_L(p_S − p_A)    q_AT = K_edge u⁻ s(p_A − p_T) + q_L(p_A − p_T)
    q_PB = K_edge u⁻ s(p_S − p_B) + q_L(p_S − p_B)    q_BT = K_edge u⁺ s(p_B − p_T) + q_L(p_B − p_T)

and the pilot leakage q_pilot = K_vin,pilot s(p_S − p_T) (3.10).  Each edge flow is booked
at both of its nodes by the circuit (mass conserving).  K_edge = √2 K_v,cat: the catalogue
K_v is rated at the *total* drop, the edge law uses one edge's drop (docs/model.md §2 item 1).

A spool matched to a differential cylinder (flow ratio r = K_A/K_B, docs/model.md §3.2) has
its A edges (P→A, A→T) r times wider than its B edges (P→B, B→T): K_edge,A = K_edge from the
rated flow (Q_n is rated on the A side), K_edge,B = K_edge / r, and the null leakage split in
the same proportion with the total kept, K_vin,A = 2r/(1+r)·K_vin, K_vin,B = 2/(1+r)·K_vin,
whichever leakage law below applies (the laminar K_lam split alike;
:meth:`ServoValveParameters.edge_coefficients`).  r = 1 is the symmetric valve of the thesis.

**Leakage laws (issue 19).**  Which law a leak follows depends on its path:

* The spool's internal leakage q_L flows through the radial clearance of the lands: a
  laminar annular gap, q ∝ Δp/μ (Merritt, *Hydraulic Control Systems*, Wiley 1967, ch. 5,
  the leakage of a practical critical-centre valve).  ``internal_leakage_law = "laminar"`` (the
  default): q_L(Δp) = K_vin √Δp_test · (Δp/Δp_test) · ν_ref/ν, the thesis's coefficient K_vin
  (1 L/min at 21 MPa) met exactly at the test pressure Δp_test and scaled linearly from it,
  and with the viscosity from the test fluid's ν_ref.  ``"orifice"``: the thesis's (3.8)
  law K_vin s(Δp), independent of the viscosity (an orifice law is inertial).
* The pilot stage's flow passes its fixed inlet orifices and nozzles (a nozzle-flapper
  bridge, Merritt 1967 ch. 5): an orifice law, K_vin,pilot s(p_S − p_T) (3.10), not scaled by
  the viscosity.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from hydsize.components._kernel import kernel
from hydsize.components._param import check_choice, check_range, param
from hydsize.components.orifice import regularised_sqrt, regularised_sqrt_slope
from hydsize.fluid import laminar_viscosity_factor

#: Moog's servo-valve rating drop [Pa]: 1000 psi total valve drop (1 psi = 6894.757293168 Pa,
#: NIST SP 811), 68.95 bar; thesis Table 4.3's K_v values follow from it (docs/model.md §2).
MOOG_RATED_PRESSURE_DROP = 1000.0 * 6894.757293168361
#: Pressure drop at which the thesis measured the Moog 760's leakage [Pa] (21 MPa, ISO
#: 10770-1 §8.1.3; docs/model.md §2 parts table): the default ``leakage_test_pressure``.
LEAKAGE_TEST_PRESSURE = 21e6
#: ``internal_leakage_law`` options.
LEAKAGE_LAWS = ("laminar", "orifice")
LEAKAGE_LAMINAR = float(LEAKAGE_LAWS.index("laminar"))
LEAKAGE_ORIFICE = float(LEAKAGE_LAWS.index("orifice"))
#: Reference viscosity of the leakage data [m²/s]: 46 mm²/s, an ISO VG 46 test oil at 40 °C
#: (ISO 3448 grade mid-point).  ISO 10770-1 fixes the test fluid in its standard test
#: conditions (§5); those values were not reachable in a public copy, and the thesis does
#: not say which fluid its measurement used: an assumption with its range.
LEAKAGE_REFERENCE_VISCOSITY = 46.0e-6
#: Plausible range of that assumption [m²/s]: ISO VG 32 to VG 46 at 40 °C within the ISO 3448
#: grade limits (28.8 … 50.6 mm²/s).
LEAKAGE_REFERENCE_RANGE = (28.8e-6, 50.6e-6, "a mineral test oil of ISO VG 32 or 46 at "
                                             "40 °C, within the ISO 3448 grade limits")


def catalog_flow_coefficient(rated_flow: float, rated_pressure_drop: float) -> float:
    """Return the catalogue valve coefficient K_v,cat = Q_n / √Δp_n [m³/(s·√Pa)] (docs/model.md §2).

    ``rated_flow`` Q_n [m³/s] at the rated **total** drop ``rated_pressure_drop`` Δp_n [Pa]
    (both metering edges together): Moog rates its servo valves at 1000 psi = 68.95 bar total
    (500 psi per metering land), and thesis Table 4.3 follows from it, 10 gpm → 2.40e-7
    (docs/model.md §2 item 7).

    Parameters
    ----------
    rated_flow : float
        Catalogue rated flow Q_n [m³/s].
    rated_pressure_drop : float
        Rated **total** valve drop Δp_n [Pa] (a pressure difference).

    Returns
    -------
    float
        K_v,cat [m³/(s·√Pa)].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, Table 4.3.
    Moog, "Electrohydraulic Valves… A Technical Look", General Terminology (the rating drop
    as the sum over the control orifices; docs/catalog-sources.md §4).

    Examples
    --------
    >>> f"{catalog_flow_coefficient(10 * 6.309e-5, 1000 * 6894.757):.3g}"
    '2.4e-07'
    """
    return rated_flow / math.sqrt(rated_pressure_drop)


def edge_flow_coefficient(kv_catalog: float) -> float:
    """Return the per-metering-edge coefficient K_edge = √2 · K_v,cat [m³/(s·√Pa)] (docs/model.md §2 item 1).

    A 4-way valve at rated flow drops Δp_n/2 on each of its two active edges, so one edge's
    law q = K_edge·u·√Δp_edge passes Q_n at Δp_n/2: K_edge = Q_n/√(Δp_n/2) = √2·K_v,cat.

    Parameters
    ----------
    kv_catalog : float
        Catalogue valve coefficient K_v,cat [m³/(s·√Pa)], rated at the total drop.

    Returns
    -------
    float
        K_edge [m³/(s·√Pa)].
    """
    return math.sqrt(2.0) * kv_catalog


class EdgeCoefficients(NamedTuple):
    """Flow and leakage coefficients of a spool's A edges (P→A, A→T) and B edges (P→B, B→T)."""

    edge_a: float  #: K_edge,A [m³/(s·√Pa)]
    edge_b: float  #: K_edge,B = K_edge,A / r [m³/(s·√Pa)]
    leak_a: float  #: orifice-law leakage K_vin,A of each A edge [m³/(s·√Pa)]
    leak_b: float  #: orifice-law leakage K_vin,B of each B edge [m³/(s·√Pa)]
    laminar_a: float  #: laminar leakage K_lam,A of each A edge [m³/(s·Pa)]
    laminar_b: float  #: laminar leakage K_lam,B of each B edge [m³/(s·Pa)]


@dataclass(frozen=True)
class ServoValveParameters:
    """Servo valve (docs/model.md §3.2)."""

    rated_flow: float = param(unit="m**3/s", display="L/min",
                              doc="catalogue rated flow Q_n at the rated total drop Δp_n")
    natural_frequency: float = param(unit="Hz", display="Hz",
                                     doc="spool natural frequency f_nv (−90° point) (3.7)")
    rated_pressure_drop: float = param(
        MOOG_RATED_PRESSURE_DROP, unit="Pa", display="bar", doc="rated total valve drop Δp_n of Q_n",
        source="Moog rating drop 1000 psi = 68.95 bar total (500 psi per land); thesis Table "
               "4.3's K_v follow from it exactly (docs/model.md §2 item 7)")
    damping_ratio: float = param(
        0.9, unit="1", display="1", doc="spool damping ratio ξ (3.7)",
        source="thesis Table 4.3, 'assumed' 0.9 (docs/model.md §2 parts table)",
        plausible=(0.6, 1.0, "the thesis's assumed 0.9 up to critical damping and a third "
                             "below it (no data of the spool's damping)"))
    nominal_signal: float = param(
        10.0, unit="V", display="V", doc="nominal spool signal U_nom (full opening)",
        source="Moog 760, 10 V nominal (docs/model.md §0 and parts table)")
    internal_leakage_coefficient: float = param(
        3.63e-9, unit="m**3/s/Pa**0.5", display="m**3/s/Pa**0.5",
        doc="internal leakage coefficient K_vin of each metering edge",
        source="measured on a Moog 760 per ISO 10770-1 §8.1.3: 1 L/min at 21 MPa "
               "(docs/model.md §2 parts table)")
    pilot_leakage_coefficient: float = param(
        2.90e-9, unit="m**3/s/Pa**0.5", display="m**3/s/Pa**0.5",
        doc="pilot-stage leakage coefficient K_vin,pilot, S→T (3.10): an orifice law, not "
            "scaled by the viscosity",
        source="measured on a Moog 760: 0.8 L/min at 21 MPa (docs/model.md §2 parts table)")
    flow_ratio: float = param(
        1.0, unit="1", display="1",
        doc="flow ratio r = K_A/K_B of the spool's A edges (P→A, A→T) over its B edges "
            "(P→B, B→T); 1: symmetric spool, r = φ: matched to a differential cylinder",
        source="thesis: a symmetric Moog 760 (r = 1); a spool with unequal edges states it")
    internal_leakage_law: float = param(
        "laminar", unit="1", display="1", choices=LEAKAGE_LAWS,
        doc='law of the spool\'s internal leakage: "laminar" (clearance flow ∝ Δp/ν, matching '
            'K_vin at leakage_test_pressure) or "orifice" (the thesis\'s K_vin s(Δp))',
        source="Merritt 1967 ch. 5: the leakage of a practical critical-centre valve is laminar "
               "flow through the radial clearance of the lands (issue 19)")
    leakage_test_pressure: float = param(
        LEAKAGE_TEST_PRESSURE, unit="Pa", display="MPa",
        doc="pressure drop Δp_test at which K_vin was measured; the laminar law equals "
            "K_vin √Δp_test there",
        source="thesis: the Moog 760's leakage measured at 21 MPa per ISO 10770-1 §8.1.3 "
               "(docs/model.md §2 parts table)")
    leakage_reference_viscosity: float = param(
        LEAKAGE_REFERENCE_VISCOSITY, unit="m**2/s", display="mm**2/s",
        doc="kinematic viscosity ν_ref of the test fluid of the leakage measurement; the "
            "laminar leakage scales by ν_ref/ν",
        source="ASSUMED: an ISO VG 46 test oil at 40 °C (46 mm²/s); ISO 10770-1's standard test "
               "conditions (§5) fix the test fluid but were not reachable in a public copy, "
               "and the thesis does not name its fluid",
        plausible=LEAKAGE_REFERENCE_RANGE)

    def __post_init__(self) -> None:
        """Check every parameter's range and choice."""
        check_range(self, "rated_flow", low=0.0, high=1.0)
        check_range(self, "natural_frequency", low=0.0, high=1e5)
        check_range(self, "rated_pressure_drop", low=0.0, high=1e9)
        check_range(self, "damping_ratio", low=0.0, high=10.0)
        check_range(self, "nominal_signal", low=0.0, high=1e3)
        check_range(self, "internal_leakage_coefficient", low=0.0, low_inclusive=True, high=1e-5)
        check_range(self, "pilot_leakage_coefficient", low=0.0, low_inclusive=True, high=1e-5)
        check_range(self, "flow_ratio", low=0.2, low_inclusive=True, high=5.0)
        check_choice(self, "internal_leakage_law")
        check_range(self, "leakage_test_pressure", low=0.0, high=1e9)
        check_range(self, "leakage_reference_viscosity", low=1e-7, low_inclusive=True,
                    high=1e-1)

    @property
    def catalog_flow_coefficient(self) -> float:
        """K_v,cat = Q_n / √Δp_n [m³/(s·√Pa)] (docs/model.md §2)."""
        return catalog_flow_coefficient(self.rated_flow, self.rated_pressure_drop)

    @property
    def edge_flow_coefficient(self) -> float:
        """K_edge = √2 · K_v,cat [m³/(s·√Pa)] (docs/model.md §2 item 1)."""
        return edge_flow_coefficient(self.catalog_flow_coefficient)

    def edge_coefficients(self, viscosity: float) -> EdgeCoefficients:
        """Return the coefficients of the A edges and the B edges, split by the flow ratio r.

        The A edges are P→A, A→T and the B edges P→B, B→T, in a fluid of kinematic viscosity
        ``viscosity`` [m²/s]:

            K_edge,A = K_edge,              K_edge,B = K_edge / r,
            K_vin,A  = 2r/(1+r) K_vin,      K_vin,B  = 2/(1+r) K_vin,
            K_lam,A  = 2r/(1+r) K_lam,      K_lam,B  = 2/(1+r) K_lam,

        the leakage's total (A + B) that of the symmetric valve and K_vin, K_lam from
        :meth:`leakage_coefficients` (one of the two is 0, by ``internal_leakage_law``).

        Parameters
        ----------
        viscosity : float
            Kinematic viscosity of the fluid ν [m²/s].

        Returns
        -------
        EdgeCoefficients
            K_edge, K_vin [m³/(s·√Pa)] and K_lam [m³/(s·Pa)] of the A and B edges.
        """
        r = self.flow_ratio
        split_a, split_b = 2.0 * r / (1.0 + r), 2.0 / (1.0 + r)
        k = self.edge_flow_coefficient
        k_ori, k_lam = self.leakage_coefficients(viscosity)
        return EdgeCoefficients(k, k / r, split_a * k_ori, split_b * k_ori,
                                split_a * k_lam, split_b * k_lam)

    def leakage_coefficients(self, viscosity: float) -> tuple[float, float]:
        """Return (orifice K_vin [m³/(s·√Pa)], laminar K_lam [m³/(s·Pa)]) of each edge's internal leakage.

        In a fluid of kinematic viscosity ``viscosity`` [m²/s]; the law not chosen is 0.
        K_lam = K_vin/√Δp_test · ν_ref/ν (laminar clearance flow).

        Parameters
        ----------
        viscosity : float
            Kinematic viscosity of the fluid ν [m²/s].

        Returns
        -------
        tuple of float
            (K_vin [m³/(s·√Pa)], K_lam [m³/(s·Pa)]).

        References
        ----------
        Merritt, H. E., *Hydraulic Control Systems*, Wiley, 1967, ch. 5 (laminar leakage through the radial clearance of the lands).
        """
        if self.internal_leakage_law == LEAKAGE_LAMINAR:
            return 0.0, laminar_edge_coefficient(self.internal_leakage_coefficient,
                                                 self.leakage_test_pressure,
                                                 self.leakage_reference_viscosity, viscosity)
        return self.internal_leakage_coefficient, 0.0

    def internal_leakage(self, pressure_drop: float, viscosity: float) -> float:
        """Return the internal leakage of one edge [m³/s] at ``pressure_drop`` Δp [Pa] ≥ 0.

        No regularisation; for hand calculations and the sizing.

        Parameters
        ----------
        pressure_drop : float
            Drop across the edge Δp [Pa] (a pressure difference, ≥ 0).
        viscosity : float
            Kinematic viscosity of the fluid ν [m²/s].

        Returns
        -------
        float
            Leakage [m³/s].
        """
        k_ori, k_lam = self.leakage_coefficients(viscosity)
        return k_ori * math.sqrt(pressure_drop) + k_lam * pressure_drop

    def leakage_flow_pressure_coefficient(self, supply_pressure: float, return_pressure: float,
                                          viscosity: float) -> float:
        """Flow-pressure coefficient K_c [m³/(s·Pa)] of the spool's leakage at null.

        Merritt (*Hydraulic Control Systems*, 1967, §2.5 and §6.3): K_c = −∂q_L/∂p_L of the
        load flow against the load pressure, at null (u = 0) with both chambers at
        p_A = p_B = (p_S + p_T)/2.  Only the leakage then flows: each chamber is fed through
        its supply edge and drained through its return edge, each at Δp = (p_S − p_T)/2, and
        p_A moves by half of p_L, so K_c is the slope of one edge's leakage law there:

            orifice (3.8):  K_c = K_vin / (2 √Δp),      laminar:  K_c = K_lam,

        with the coefficients at the fluid's viscosity (:meth:`leakage_coefficients`), the
        mean over the A and B edges (their split keeps the symmetric total,
        :meth:`edge_coefficients`).

        Parameters
        ----------
        supply_pressure, return_pressure : float
            p_S and p_T [Pa, gauge], p_S > p_T.
        viscosity : float
            Kinematic viscosity ν of the fluid [m²/s].

        References
        ----------
        H. E. Merritt, *Hydraulic Control Systems*, Wiley, 1967, §2.5 (valve coefficients)
        and §6.3 (the damping ζ_h of the valve-controlled piston).

        >>> sv = ServoValveParameters(rated_flow=19e-3 / 60, natural_frequency=100.0,
        ...                           internal_leakage_law="orifice")
        >>> round(sv.leakage_flow_pressure_coefficient(70e5, 0.0, 46e-6) * 1e15, 1)  # mm³/(s·MPa)
        970.2
        """
        edges = self.edge_coefficients(viscosity)
        dp = 0.5 * (supply_pressure - return_pressure)
        k_ori = 0.5 * (edges.leak_a + edges.leak_b)
        k_lam = 0.5 * (edges.laminar_a + edges.laminar_b)
        return k_ori / (2.0 * math.sqrt(dp)) + k_lam


def laminar_edge_coefficient(orifice_coefficient: float, test_pressure: float,
                             reference_viscosity: float, viscosity: float) -> float:
    """Return the laminar leakage coefficient K_lam [m³/(s·Pa)] of one edge.

    The edge's leakage was rated as the orifice coefficient K_vin [m³/(s·√Pa)] at
    ``test_pressure`` Δp_test [Pa] in a fluid of ``reference_viscosity`` ν_ref [m²/s]; at
    ``viscosity`` ν [m²/s]:

        K_lam = K_vin / √Δp_test · ν_ref / ν,

    so that K_lam Δp_test = K_vin √Δp_test at the test (issue 19; laminar clearance flow,
    Merritt 1967 ch. 5).

    Parameters
    ----------
    orifice_coefficient : float
        Rated leakage as an orifice coefficient K_vin [m³/(s·√Pa)].
    test_pressure : float
        Pressure drop of the rating Δp_test [Pa] (a pressure difference).
    reference_viscosity : float
        Kinematic viscosity of the test fluid ν_ref [m²/s].
    viscosity : float
        Kinematic viscosity of the fluid ν [m²/s].

    Returns
    -------
    float
        K_lam [m³/(s·Pa)].

    References
    ----------
    Merritt, H. E., *Hydraulic Control Systems*, Wiley, 1967, ch. 5.

    Examples
    --------
    >>> round(laminar_edge_coefficient(3.63e-9, 21e6, 46e-6, 46e-6) * 21e6 * 6e4, 2)  # L/min
    1.0
    """
    return (orifice_coefficient / math.sqrt(test_pressure)
            * laminar_viscosity_factor(reference_viscosity, viscosity))


@kernel
def spool_acceleration(command: float, spool_signal: float, spool_rate: float,
                       omega: float, damping_ratio: float) -> float:
    """Return d²U_c/dt² [V/s²] of the 2nd-order spool (3.7) driven by ``command`` U_n [V].

    Parameters
    ----------
    command : float
        Command signal U_n [V].
    spool_signal : float
        Spool position as a signal U_c [V].
    spool_rate : float
        dU_c/dt [V/s].
    omega : float
        Spool natural frequency ω_nv [rad/s].
    damping_ratio : float
        Spool damping ratio ξ [-].

    Returns
    -------
    float
        d²U_c/dt² [V/s²].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.7).
    """
    return omega * omega * (command - spool_signal) - 2.0 * damping_ratio * omega * spool_rate


@kernel
def opening(spool_signal: float, nominal_signal: float) -> float:
    """Return the normalised opening u = clip(U_c / U_nom, −1, 1) [-].

    Parameters
    ----------
    spool_signal : float
        Spool position as a signal U_c [V].
    nominal_signal : float
        Nominal signal U_nom [V] (full opening).

    Returns
    -------
    float
        u [-] in [−1, 1].
    """
    u = spool_signal / nominal_signal
    if u > 1.0:
        return 1.0
    if u < -1.0:
        return -1.0
    return u


@kernel
def edge_flows(u: float, p_s: float, p_t: float, p_a: float, p_b: float, k_edge: float,
               k_leak: float, k_laminar: float,
               p_tr: float) -> tuple[float, float, float, float]:
    """Return the four metering-edge flows (q_PA, q_AT, q_PB, q_BT) [m³/s] (3.8), (3.9), docs/model.md §3.2.

    A symmetric spool: equal A and B edges of :func:`edge_flows_split`.

    Parameters
    ----------
    u : float
        Opening [-].
    p_s, p_t, p_a, p_b : float
        Supply, return and chamber pressures [Pa, gauge].
    k_edge : float
        K_edge [m³/(s·√Pa)].
    k_leak : float
        Orifice-law leakage K_vin [m³/(s·√Pa)].
    k_laminar : float
        Laminar leakage [m³/(s·Pa)] (:meth:`ServoValveParameters.leakage_coefficients`: one
        of ``k_leak``, ``k_laminar`` is 0).
    p_tr : float
        Orifice transition pressure [Pa] (§3.8).

    Returns
    -------
    tuple of float
        (q_PA, q_AT, q_PB, q_BT) [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.8), (3.9).
    """
    return edge_flows_split(u, p_s, p_t, p_a, p_b, k_edge, k_edge, k_leak, k_leak,
                            k_laminar, k_laminar, p_tr)


@kernel
def edge_flows_split(u: float, p_s: float, p_t: float, p_a: float, p_b: float,
                     k_edge_a: float, k_edge_b: float, k_leak_a: float, k_leak_b: float,
                     k_lam_a: float, k_lam_b: float,
                     p_tr: float) -> tuple[float, float, float, float]:
    """Return (q_PA, q_AT, q_PB, q_BT) [m³/s] with the A and B edges' own coefficients (docs/model.md §3.2).

    ``k_edge_a``/``k_leak_a`` [m³/(s·√Pa)] and ``k_lam_a`` [m³/(s·Pa)] for P→A and A→T,
    ``k_edge_b``/``k_leak_b``/``k_lam_b`` for P→B and B→T: a spool matched to a
    differential cylinder (:meth:`ServoValveParameters.edge_coefficients`); equal pairs are
    :func:`edge_flows`.  Each edge: (K_edge u± + K_vin) s(Δp) + K_lam Δp.

    Parameters
    ----------
    u : float
        Opening [-].
    p_s, p_t, p_a, p_b : float
        Supply, return and chamber pressures [Pa, gauge].
    k_edge_a, k_edge_b : float
        K_edge,A, K_edge,B [m³/(s·√Pa)].
    k_leak_a, k_leak_b : float
        Orifice-law leakage K_vin,A, K_vin,B [m³/(s·√Pa)].
    k_lam_a, k_lam_b : float
        Laminar leakage K_lam,A, K_lam,B [m³/(s·Pa)].
    p_tr : float
        Orifice transition pressure [Pa] (§3.8).

    Returns
    -------
    tuple of float
        (q_PA, q_AT, q_PB, q_BT) [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eqs. (3.8), (3.9).
    """
    up = u if u > 0.0 else 0.0
    um = -u if u < 0.0 else 0.0
    d_pa, d_at, d_pb, d_bt = p_s - p_a, p_a - p_t, p_s - p_b, p_b - p_t
    q_pa = (k_edge_a * up + k_leak_a) * regularised_sqrt(d_pa, p_tr) + k_lam_a * d_pa
    q_at = (k_edge_a * um + k_leak_a) * regularised_sqrt(d_at, p_tr) + k_lam_a * d_at
    q_pb = (k_edge_b * um + k_leak_b) * regularised_sqrt(d_pb, p_tr) + k_lam_b * d_pb
    q_bt = (k_edge_b * up + k_leak_b) * regularised_sqrt(d_bt, p_tr) + k_lam_b * d_bt
    return q_pa, q_at, q_pb, q_bt


@kernel
def pilot_leakage(p_s: float, p_t: float, k_pilot: float, p_tr: float) -> float:
    """Return the pilot leakage S→T q_pilot = K_vin,pilot s(p_S − p_T) [m³/s] (3.10).

    Parameters
    ----------
    p_s, p_t : float
        Supply and return pressures [Pa, gauge].
    k_pilot : float
        Pilot leakage coefficient K_vin,pilot [m³/(s·√Pa)].
    p_tr : float
        Orifice transition pressure [Pa] (§3.8).

    Returns
    -------
    float
        q_pilot [m³/s].

    References
    ----------
    Condessa, *Development of dynamic model of pressurized hydraulic reservoir for
    application in aircraft*, UFSC, 2024, eq. (3.10).
    """
    return k_pilot * regularised_sqrt(p_s - p_t, p_tr)  # Eq. (3.10)


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def opening_slope(spool_signal: float, nominal_signal: float) -> float:
    """Return du/dU_c [1/V] of :func:`opening`.

    1/U_nom inside the clip, 0 where it holds u at ±1 (the forward difference's side at the
    clip's edges).

    Parameters
    ----------
    spool_signal : float
        Spool position as a signal U_c [V].
    nominal_signal : float
        Nominal signal U_nom [V].

    Returns
    -------
    float
        du/dU_c [1/V].
    """
    u = spool_signal / nominal_signal
    if u >= 1.0 or u < -1.0:
        return 0.0
    return 1.0 / nominal_signal


@kernel
def edge_flows_split_partials(u: float, p_s: float, p_t: float, p_a: float, p_b: float,
                              k_edge_a: float, k_edge_b: float, k_leak_a: float,
                              k_leak_b: float, k_lam_a: float, k_lam_b: float,
                              p_tr: float) -> tuple[float, float, float, float,
                                                    float, float, float, float]:
    """Partial derivatives of :func:`edge_flows_split`'s four edge flows.

    Returns (g_PA, g_AT, g_PB, g_BT, h_PA, h_AT, h_PB, h_BT): for each edge of flow
    q = (K_edge u± + K_vin) s(Δp) + K_lam Δp, its conductance g = ∂q/∂Δp [m³/(s·Pa)] and its
    opening gain h = ∂q/∂u [m³/s]:

        g = (K_edge u± + K_vin) s'(Δp) + K_lam,    h = ± K_edge s(Δp) (0 on the closed side)

    with u⁺ = max(u, 0) (∂u⁺/∂u = 1 for u ≥ 0), u⁻ = max(−u, 0) (∂u⁻/∂u = −1 for u < 0) and
    s' of :func:`hydsize.components.orifice.regularised_sqrt_slope`.  Each Δp is the edge's
    own drop (P→A: p_S − p_A, A→T: p_A − p_T, P→B: p_S − p_B, B→T: p_B − p_T).

    Parameters
    ----------
    u : float
        Opening [-].
    p_s, p_t, p_a, p_b : float
        Supply, return and chamber pressures [Pa, gauge].
    k_edge_a, k_edge_b : float
        K_edge,A, K_edge,B [m³/(s·√Pa)].
    k_leak_a, k_leak_b : float
        Orifice-law leakage K_vin,A, K_vin,B [m³/(s·√Pa)].
    k_lam_a, k_lam_b : float
        Laminar leakage K_lam,A, K_lam,B [m³/(s·Pa)].
    p_tr : float
        Orifice transition pressure [Pa] (§3.8).

    Returns
    -------
    tuple of float
        (g_PA, g_AT, g_PB, g_BT) [m³/(s·Pa)], (h_PA, h_AT, h_PB, h_BT) [m³/s].
    """
    up = u if u > 0.0 else 0.0
    um = -u if u < 0.0 else 0.0
    dup = 1.0 if u >= 0.0 else 0.0
    dum = -1.0 if u < 0.0 else 0.0
    d_pa, d_at, d_pb, d_bt = p_s - p_a, p_a - p_t, p_s - p_b, p_b - p_t
    g_pa = (k_edge_a * up + k_leak_a) * regularised_sqrt_slope(d_pa, p_tr) + k_lam_a
    g_at = (k_edge_a * um + k_leak_a) * regularised_sqrt_slope(d_at, p_tr) + k_lam_a
    g_pb = (k_edge_b * um + k_leak_b) * regularised_sqrt_slope(d_pb, p_tr) + k_lam_b
    g_bt = (k_edge_b * up + k_leak_b) * regularised_sqrt_slope(d_bt, p_tr) + k_lam_b
    h_pa = k_edge_a * dup * regularised_sqrt(d_pa, p_tr) if dup != 0.0 else 0.0
    h_at = k_edge_a * dum * regularised_sqrt(d_at, p_tr) if dum != 0.0 else 0.0
    h_pb = k_edge_b * dum * regularised_sqrt(d_pb, p_tr) if dum != 0.0 else 0.0
    h_bt = k_edge_b * dup * regularised_sqrt(d_bt, p_tr) if dup != 0.0 else 0.0
    return g_pa, g_at, g_pb, g_bt, h_pa, h_at, h_pb, h_bt
