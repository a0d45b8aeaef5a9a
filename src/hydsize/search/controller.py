"""Controller design for ``hydsize size --verify`` (docs/verify.md §2).

A textbook rule gives a first proportional gain K_P from the selected valve, cylinder and
requirements; a bracket-and-bisect search by simulation then finds the smallest K_P whose
worst step settles within the target ``(1 − margin)·t_s``.

The rule (docs/verify.md §2), for the valve-controlled symmetric cylinder in a
proportional position loop (Merritt, *Hydraulic Control Systems*, 1967, ch. 7):

* velocity gain of the loop K_v = K_P·K_q/A [1/s], K_q the valve's flow gain [m³/(s·V)];
* saturated slew speed v_sat = K_edge·√((p_S − p_L)/2)/A at full opening against the load
  p_L = (F_L + B·v_sat)/A (the drop shared by the two metering edges in series, docs/model.md
  §3.2, K_edge = √2·K_v,cat), so that K_q = v_sat·A/U_nom;
* with the valve saturated while K_P·e > U_nom, a step x_st settles to the 2 % band in
  t(K_v) = x_st/v_sat − 1/K_v + ln(v_sat/(0.02·x_st·K_v))/K_v (slew, then first-order
  approach), or ln(50)/K_v when the step never saturates the valve (v_sat/K_v ≥ x_st);
* K_v is the root of t(K_v) = (1 − margin)·t_s, bounded for stability by
  K_v < 2·ζ_h·ω_h (Merritt ch. 7: Routh–Hurwitz on K_v/(s(s²/ω_h² + 2ζ_h s/ω_h + 1)))
  and likewise by the valve's 2·ξ_v·ω_v, each taken with a gain margin of 2 (6 dB):
  K_v,max = min(ζ_h·ω_h, ξ_v·ω_v).  That bound is on the small-signal loop about the
  settled position, whose flow gain is the valve's at null, largest on the side the load
  aids (each edge then drops (p_S + p_L0)/2, p_L0 = F_L/A):
  K_q0 = K_edge·√((p_S + p_L0)/2)/U_nom, so K_P,max = K_v,max·A/K_q0 (with a load this
  is below K_v,max·A/K_q: the saturated flow against the load understates the gain);
* ω_h = √(4βA²/(V_t M)) at mid-stroke, ζ_h = (K_ce/A)·√(βM/V_t) + (B/4A)·√(V_t/(βM))
  (Merritt §6.3), V_t = both chambers' oil at mid-stroke with dead and line volumes,
  K_ce the slope of the valve's own leakage law at null, each edge at Δp = (p_S − p_T)/2
  (:meth:`hydsize.components.servo_valve.ServoValveParameters.leakage_flow_pressure_coefficient`:
  K_vin/(2√Δp) for the orifice law, K_lam for the laminar one, the default);
* a differential cylinder (docs/model.md §2 "Differential cylinders"): each direction's
  slew speed from (D.2)–(D.3), the slower one in t(K_v); ω_h,min over the stroke (D.8)
  with the dead volumes, ζ_h with A = √(A_A A_B) and the V_t that gives that ω_h (a hydsize
  approximation: the rule only starts and bounds the search); the null gain of the faster
  direction.

The rule only starts and bounds the search; the simulation decides.  The search also
stops below a gain whose run fails a verdict that grows with the gain
(:data:`GAIN_BOUNDING_CHECKS`: a node below the cavitation pressure — with a larger gain
the valve stays saturated longer on the fast, load-aided stroke, the supply's accumulator
empties and the meter-in chamber is drawn below vacuum — and an extension overshoot
beyond the settling band).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from hydsize.simulation.metrics import SETTLING_BAND
from hydsize.simulation.parameters import LOAD_RETRACTION_OPPOSED, CircuitParameters
from hydsize.sizing import (
    hydraulic_natural_frequency_min,
    meter_in_pressure_drop,
    steady_velocity,
)

#: Default settling margin: the designed gain settles the worst step within (1 − 0.2)·t_s
#: (hydsize choice; the robustness runs then have 20 % of t_s to lose).
SETTLING_MARGIN = 0.2
#: The bisection stops when the passing and failing gains are within this ratio (5 %).
GAIN_RESOLUTION = 1.05
#: Bracketing factor per step of the search.
BRACKET_FACTOR = 2.0
#: Largest number of simulations the search of one design may use.
MAX_SIMULATIONS = 12
#: Lowest gain the downward bracket tries, as a fraction of the rule's gain.
MIN_GAIN_FRACTION = 1.0 / 16.0
#: Simulated verdicts whose failure bounds the gain search from above (docs/verify.md §2):
#: they get worse with more gain, so a gain failing one is too high even if it settles.
GAIN_BOUNDING_CHECKS = ("no_cavitation",)


@dataclass(frozen=True)
class GainRule:
    """The controller rule's numbers for one circuit (SI)."""

    settling_target: float  #: (1 − margin)·t_s [s]
    slew_speed: float  #: v_sat [m/s]
    flow_gain: float  #: K_q [m³/(s·V)], saturated against the load (settling)
    flow_gain_null: float  #: K_q0 [m³/(s·V)], at null on the load-aided side (stability)
    omega_h: float  #: [rad/s]
    zeta_h: float  #: [-]
    omega_v: float  #: [rad/s]
    zeta_v: float  #: [-]
    velocity_gain: float  #: K_v of the rule [1/s]
    velocity_gain_max: float  #: K_v,max of the small-signal loop, K_P·K_q0/A [1/s]
    proportional_gain: float  #: K_P = K_v·A/K_q [V/m]
    proportional_gain_max: float  #: K_P,max = K_v,max·A/K_q0 [V/m]
    feasible: bool  #: the rule's t(K_v) reaches the target below K_P,max

    def to_json(self) -> dict[str, Any]:
        return dict(self.__dict__)


def predicted_settling_time(kv: float, slew_speed: float, step: float) -> float:
    """t(K_v) of the rule [s]: slew at v_sat, then first-order approach to the 2 % band."""
    e0 = slew_speed / kv  # error at which the valve leaves saturation [m]
    band = SETTLING_BAND * step
    if e0 >= step:
        return math.log(1.0 / SETTLING_BAND) / kv
    return step / slew_speed - 1.0 / kv + math.log(e0 / band) / kv


def _slew_speed(k_in: float, p_s: float, load: float, friction: float, area_in: float,
                area_out: float, edge_ratio: float) -> float:
    """Full-opening speed against ``load`` [m/s]: (D.2)–(D.3) with the friction B·v added,
    by fixed point; the load pressure is kept below p_S (0.999 p_S)."""
    v = 0.0
    for _ in range(20):  # fixed point: the friction B·v adds to the load
        p_l = min((load + friction * v) / area_in, 0.999 * p_s)
        dp = meter_in_pressure_drop(p_s, 0.0, p_l * area_in, area_in, area_out, edge_ratio)
        v = steady_velocity(k_in, 1.0, dp, area_in)
    return v


def gain_rule(params: CircuitParameters, step: float, settling_time: float,
              margin: float = SETTLING_MARGIN) -> GainRule:
    """The rule's K_P for a circuit, a step x_st [m] and a settling time t_s [s].

    For a differential cylinder (or a spool of flow ratio ≠ 1) the slew speeds of the two
    directions follow (D.2)–(D.3) and the slower one sets the settling; the small-signal
    bound takes the faster direction's null gain and ω_h,min over the stroke (D.8) with
    the dead and line volumes.  For a double-rod cylinder and symmetric spool this is the
    rule above.
    """
    cyl, sv, fl = params.cylinder, params.servo_valve, params.fluid
    area_a, area_b = cyl.piston_area, cyl.rod_side_area
    r = sv.flow_ratio
    p_s = params.relief_valve.cracking_pressure
    edges = sv.edge_coefficients(fl.kinematic_viscosity)
    k_a, k_b = edges.edge_a, edges.edge_b
    f_ext = params.load.external_force
    f_ret = (params.load.retraction_force if params.load.retraction == LOAD_RETRACTION_OPPOSED
             else -params.load.external_force)
    b = cyl.viscous_friction
    v_ext = _slew_speed(k_a, p_s, f_ext, b, area_a, area_b, r)
    v_ret = _slew_speed(k_b, p_s, f_ret, b, area_b, area_a, 1.0 / r)
    v, area = (v_ext, area_a) if v_ext <= v_ret else (v_ret, area_b)
    u_nom = sv.nominal_signal
    k_q = v * area / u_nom
    dead = cyl.dead_volume + params.lines.cylinder_line_volume
    beta, mass = fl.bulk_modulus, cyl.moving_mass
    omega_h = hydraulic_natural_frequency_min(beta, area_a, area_b, cyl.stroke, mass, dead,
                                              dead)[0]
    area_m = math.sqrt(area_a * area_b)
    vt = 4.0 * beta * area_m**2 / (omega_h**2 * mass)  # V_t of ω_h = √(4βA²/(V_t M))
    p_t = p_s * params.reservoir.area_ratio  # the static reservoir pressure (3.38)
    k_ce = sv.leakage_flow_pressure_coefficient(p_s, p_t, fl.kinematic_viscosity)
    zeta_h = (k_ce / area_m) * math.sqrt(beta * mass / vt) + \
        (b / (4.0 * area_m)) * math.sqrt(vt / (beta * mass))
    omega_v = 2.0 * math.pi * sv.natural_frequency
    zeta_v = sv.damping_ratio
    kv_max = min(zeta_h * omega_h, zeta_v * omega_v)
    # small-signal velocity gain at null per volt, the larger of the two directions: the
    # load-aided one of a symmetric cylinder, each edge then dropping (p_S + p_L0)/2
    gains = []
    for k_in, load, a_in, a_out, ratio in ((k_a, f_ext, area_a, area_b, r),
                                           (k_b, f_ret, area_b, area_a, 1.0 / r)):
        p_l0 = min(load / a_in, p_s)
        dp0 = meter_in_pressure_drop(p_s, 0.0, p_l0 * a_in, a_in, a_out, ratio)
        gains.append(steady_velocity(k_in, 1.0, dp0, a_in) / u_nom)
    g0 = max(gains)
    k_q0 = g0 * area
    kp_max = kv_max / g0
    kv_cap = kp_max * k_q / area  # the bound in the large-signal K_v of t(K_v)
    target = (1.0 - margin) * settling_time
    feasible = predicted_settling_time(kv_cap, v, step) <= target
    if feasible:
        lo, hi = 1e-6, kv_cap
        for _ in range(200):
            mid = math.sqrt(lo * hi)
            if predicted_settling_time(mid, v, step) > target:
                lo = mid
            else:
                hi = mid
        kv = hi
    else:
        kv = kv_cap
    return GainRule(target, v, k_q, k_q0, omega_h, zeta_h, omega_v, zeta_v, kv, kv_max,
                    kv * area / k_q, kp_max, feasible)


#: Highest supply pressure a design operates at, as a multiple of its system pressure, for
#: the settling bound (14 CFR 25.1435(c)(3)'s functional test at 1.25 × the design operating
#: pressure; a relief valve's override at the pump's full flow stays below it — the thesis's
#: DBD, 70 → 81 bar).
BOUND_PRESSURE_FACTOR = 1.25
#: The bound is taken this much lower again before it prunes a design (hydsize choice: the
#: steady slew speed ignores the piston's transient, which a lightly damped hydraulic mode
#: can make faster for a moment).
BOUND_MARGIN = 0.9


@dataclass(frozen=True)
class SettlingBound:
    """A lower bound of a design's worst settling time [s], before any simulation."""

    time: float  #: the bound [s]
    slew_time: float  #: (1 − band)·x_st over the valve's fastest slew, the slower direction
    flow_time: float  #: the step's volume the pump and the accumulator cannot give sooner
    how: str

    def exceeds(self, settling_time: float) -> bool:
        return BOUND_MARGIN * self.time > settling_time


def settling_time_bound(params: CircuitParameters, step: float) -> SettlingBound:
    """A lower bound of the worst step's settling time [s] (docs/verify.md §3), two ways:

    * **slew**: the piston must travel (1 − band)·x_st to enter the band; it moves no faster
      than the valve's full-opening speed against the load (D.2)–(D.3) at the highest
      supply pressure p_hi = :data:`BOUND_PRESSURE_FACTOR` × the relief setting — the
      slower direction counts, the worst step being the slower one;
    * **flow**: the chamber that fills takes A·(1 − band)·x_st; only the pump (q_P) and the
      accumulator (at most its gas volume V_0) deliver it, less what the oil's compression
      gives back (V_c p_hi/β of the cylinder's oil).

    A design whose bound, less :data:`BOUND_MARGIN`, exceeds t_s is not simulated: no gain
    can make it settle in time.
    """
    cyl, sv, fl = params.cylinder, params.servo_valve, params.fluid
    area_a, area_b = cyl.piston_area, cyl.rod_side_area
    r = sv.flow_ratio
    p_hi = BOUND_PRESSURE_FACTOR * params.relief_valve.cracking_pressure
    edges = sv.edge_coefficients(fl.kinematic_viscosity)
    f_ext = params.load.external_force
    f_ret = (params.load.retraction_force if params.load.retraction == LOAD_RETRACTION_OPPOSED
             else -params.load.external_force)
    b = cyl.viscous_friction
    travel = (1.0 - SETTLING_BAND) * step
    v_ext = _slew_speed(edges.edge_a, p_hi, f_ext, b, area_a, area_b, r)
    v_ret = _slew_speed(edges.edge_b, p_hi, f_ret, b, area_b, area_a, 1.0 / r)
    slew = travel / min(v_ext, v_ret)
    q_pump = params.pump.displacement * params.pump.speed
    oil = (max(area_a, area_b) * cyl.stroke + 2.0 * (cyl.dead_volume
                                                    + params.lines.cylinder_line_volume))
    give = params.accumulator.gas_volume + oil * p_hi / fl.bulk_modulus
    flow = max(0.0, max(area_a, area_b) * travel - give) / q_pump
    how = (f"slew {slew:.3g} s: (1 − 2 %) × {step * 1e3:.4g} mm at the full-opening speed "
           f"{min(v_ext, v_ret) * 1e3:.4g} mm/s (the slower direction, p_S ≤ "
           f"{p_hi / 1e5:.4g} bar); flow {flow:.3g} s: what the pump and the accumulator "
           "cannot give sooner")
    return SettlingBound(max(slew, flow), slew, flow, how)


def _settling(result: Any) -> float:
    """Worst settling time of a RunResult [s]; inf when a step never settled or it failed."""
    if result.status != "ok":
        return math.inf
    v = result.metrics.get("settling_time")
    return math.inf if v is None else float(v)


def extension_overshoot(result: Any, stroke: float, step: float) -> float | None:
    """Overshoot of the step train's extension steps beyond x_st [m] (≤ 0: none).

    From the run's ``stroke_margin`` = L/2 − max |x_c|: the steps start at mid-stroke and
    go to +x_st, so the peak position past x_st is L/2 − stroke_margin − x_st.  (The
    retraction steps' overshoot below 0 stays hidden in this metric.)
    """
    if result.status != "ok":
        return None
    margin = result.metrics.get("stroke_margin")
    if margin is None:
        return None
    return 0.5 * stroke - float(margin) - step


@dataclass
class GainSearch:
    """Bracket and bisect K_P by simulation (docs/verify.md §2), one design.

    Drive it with :meth:`next_gain` (None when done) and :meth:`update` with the
    simulation result at that gain.  The answer is :attr:`gain` with its :attr:`result`:
    the smallest gain found whose worst step settles within ``target`` (bisected until
    the failing and passing gains are within :data:`GAIN_RESOLUTION`).  A gain whose run
    fails one of ``bounding_checks`` (default :data:`GAIN_BOUNDING_CHECKS`: cavitation)
    or whose extension overshoot exceeds ``overshoot_max`` is too high: it bounds the
    search from above, as ``gain_max`` does.  When no gain below those bounds reaches the
    target, the gain with the shortest settling time among the acceptable ones is kept
    (``converged`` False; the rule's gain when every gain tried was too high).
    """

    start: float
    target: float
    gain_max: float
    #: largest acceptable extension overshoot [m] and how to read it from a result
    overshoot_max: float = math.inf
    overshoot_of: Any = None
    bounding_checks: tuple[str, ...] = GAIN_BOUNDING_CHECKS
    tried: list[tuple[float, float]] = field(default_factory=list)  #: (K_P, settling)
    results: dict[float, Any] = field(default_factory=dict)
    lo: float | None = None  #: highest gain known to settle too slowly
    hi: float | None = None  #: lowest gain known to pass
    cap: float | None = None  #: lowest gain known to be too high (overshoot, cavitation)
    cap_reasons: dict[float, list[str]] = field(default_factory=dict)  #: gain → why too high
    done: bool = False
    _next: float | None = None

    def __post_init__(self) -> None:
        self.gain_max = max(self.gain_max, self.start)
        self._next = self.start

    def next_gain(self) -> float | None:
        return None if self.done else self._next

    def too_high(self, result: Any) -> list[str]:
        """Why a run's gain is too high: the bounding checks it fails, and overshoot."""
        why = []
        checks = getattr(result, "checks", None) or {}
        if getattr(result, "status", "ok") == "ok":
            why = [c for c in self.bounding_checks if checks.get(c) is False]
        if self.overshoot_of is not None:
            over = self.overshoot_of(result)
            if over is not None and over > self.overshoot_max:
                why.append("extension_overshoot")
        return why

    def update(self, gain: float, result: Any) -> None:
        s = _settling(result)
        why = self.too_high(result)
        self.tried.append((gain, math.inf if why else s))
        self.results[gain] = result
        if why:  # too much gain: an upper bound of the search
            self.cap_reasons[gain] = why
            self.cap = gain if self.cap is None else min(self.cap, gain)
        elif s <= self.target:
            self.hi = gain if self.hi is None else min(self.hi, gain)
        else:
            self.lo = gain if self.lo is None else max(self.lo, gain)
        self._next = self._choose()
        if self._next is None or len(self.tried) >= MAX_SIMULATIONS:
            self.done = True

    def _choose(self) -> float | None:
        floor = MIN_GAIN_FRACTION * self.start
        if self.hi is not None:
            if self.lo is not None:
                if self.hi / self.lo <= GAIN_RESOLUTION or self.lo > self.hi:
                    return None
                return math.sqrt(self.hi * self.lo)
            nxt = self.hi / BRACKET_FACTOR  # only passes so far: bracket downwards
            return None if nxt < floor else nxt
        if self.cap is not None:  # too high, nothing passed yet
            if self.lo is not None:
                if self.cap / self.lo <= GAIN_RESOLUTION or self.lo > self.cap:
                    return None
                return math.sqrt(self.cap * self.lo)
            nxt = self.cap / BRACKET_FACTOR
            return None if nxt < floor else nxt
        # only too slow so far: bracket upwards unless the settling time got worse
        assert self.lo is not None
        if len(self.tried) >= 2 and self.tried[-1][1] > self.tried[-2][1] and \
                math.isfinite(self.tried[-2][1]):
            return None
        if self.lo * GAIN_RESOLUTION >= self.gain_max:  # at the bound, to the resolution
            return None
        return min(self.lo * BRACKET_FACTOR, self.gain_max)

    @property
    def converged(self) -> bool:
        return self.hi is not None

    @property
    def gain(self) -> float:
        if self.hi is not None:
            return self.hi
        acceptable = [t for t in self.tried if t[0] not in self.cap_reasons]
        if not acceptable:
            return self.start
        return min(acceptable, key=lambda t: (t[1], t[0]))[0]

    @property
    def result(self) -> Any:
        return self.results[self.gain]

    def how(self) -> str:
        """How the gain was found, for the design file's provenance."""
        def step(k: float, s: float) -> str:
            if k in self.cap_reasons:
                return f"{k:.4g} V/m → too high ({', '.join(self.cap_reasons[k])})"
            return f"{k:.4g} V/m → " + (f"{s:.3g} s" if math.isfinite(s) else "never")

        steps = ", ".join(step(k, s) for k, s in self.tried)
        if self.converged:
            how = (f"bisected to {GAIN_RESOLUTION - 1:.0%}" if self.lo is not None else
                   f"every gain down to {self.hi:.4g} V/m passed (search floor "
                   f"{MIN_GAIN_FRACTION:g} × the rule's or the simulation budget)")
            return (f"hydsize size --verify: smallest K_P whose worst step settles within "
                    f"{self.target:.4g} s ((1 − margin)·t_s), {how}, from the rule's "
                    f"{self.start:.4g} V/m (docs/verify.md §2); simulated: {steps}")
        if self.cap is not None:
            reasons = sorted({r for v in self.cap_reasons.values() for r in v})
            bound = (f"below {self.cap:.4g} V/m (the lowest gain found too high: "
                     f"{', '.join(reasons)}; docs/verify.md §2)")
        else:
            bound = (f"up to {self.gain_max:.4g} V/m (the search's bound K_P,max: a small-signal "
                     "estimate, not the loop's stability limit; docs/verify.md §2)")
        kept = ("the rule's gain kept" if self.gain not in self.results or
                self.gain in self.cap_reasons else "the shortest settling kept")
        return (f"hydsize size --verify: no K_P {bound} settles within {self.target:.4g} s "
                f"((1 − margin)·t_s); {kept}; simulated: {steps}")
