"""hydsize.search: the gain rule, the gain search, candidates, robustness (docs/verify.md)."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from types import SimpleNamespace

import pytest

from hydsize.catalog import load_catalog
from hydsize.catalog.select import select_design
from hydsize.checks import Check
from hydsize.errors import InputError
from hydsize.examples import example_text
from hydsize.io.requirements_file import parse_requirements
from hydsize.requirements import ROLES, Tolerances
from hydsize.search.candidates import candidate_designs, relative_miss, role_candidates
from hydsize.search.controller import (
    GAIN_RESOLUTION,
    GainSearch,
    gain_rule,
    predicted_settling_time,
)
from hydsize.search.objective import check_objective
from hydsize.search.robustness import corners, summarise
from hydsize.search.verify import step_scenario
from hydsize.simulation import thesis_as_built_parameters

ROOT = Path(__file__).resolve().parents[1]
ILLUSTRATIVE = ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml"


def thesis_requirements(**changes: dict[str, object]):  # type: ignore[no-untyped-def]
    raw = tomllib.loads(example_text("thesis"))
    for sec, table in changes.items():
        raw.setdefault(sec, {}).update(table)
    return parse_requirements(raw), raw


# --------------------------------------------------------------------------- gain rule


def test_predicted_settling_without_saturation_is_first_order() -> None:
    """A step that never saturates the valve settles like e^(−K_v t): ln(50)/K_v to 2 %."""
    assert predicted_settling_time(10.0, slew_speed=10.0, step=0.05) == pytest.approx(
        math.log(50.0) / 10.0)


def test_predicted_settling_with_saturation_hand_calculation() -> None:
    """Slew at v_sat until e = v_sat/K_v, then first order: hand calculation."""
    kv, v, x = 5.0, 0.1, 0.05  # e0 = 0.02 m < x
    slew = (x - v / kv) / v  # 0.3 s
    tail = math.log((v / kv) / (0.02 * x)) / kv  # ln(20)/5
    assert predicted_settling_time(kv, v, x) == pytest.approx(slew + tail)
    # monotone: a higher loop gain never settles slower in this model
    ts = [predicted_settling_time(k, v, x) for k in (2.0, 4.0, 8.0, 16.0, 32.0)]
    assert ts == sorted(ts, reverse=True)


def test_gain_rule_thesis_as_built_hand_numbers() -> None:
    """Thesis as built (10 gpm, A = 15.8 cm², 70 bar, F_L = 6880 N): v_sat and K_q by hand."""
    p = thesis_as_built_parameters()
    area, p_s = p.cylinder.piston_area, p.relief_valve.cracking_pressure
    assert (area, p_s, p.load.external_force) == (1.58e-3, 70e5, 6880.0)  # thesis Tables 4.1–4.7
    rule = gain_rule(p, step=0.05, settling_time=1.0)
    sv = p.servo_valve
    k_edge = math.sqrt(2.0) * sv.rated_flow / math.sqrt(sv.rated_pressure_drop)
    v = rule.slew_speed
    p_l = (6880.0 + p.cylinder.viscous_friction * v) / area  # (4.6) with B·v
    assert v == pytest.approx(k_edge * math.sqrt((p_s - p_l) / 2.0) / area, rel=1e-9)
    assert 0.05 < v < 0.5  # of the order of v_max = 0.111 m/s of (4.2)
    assert rule.flow_gain == pytest.approx(v * area / 10.0)
    assert rule.settling_target == pytest.approx(0.8)
    assert predicted_settling_time(rule.velocity_gain, v, 0.05) == pytest.approx(0.8, rel=1e-6)
    assert rule.velocity_gain < rule.velocity_gain_max
    # K_P = K_v·A/K_q, and stability bound ζ_h·ω_h below Merritt's 2·ζ_h·ω_h
    assert rule.proportional_gain == pytest.approx(rule.velocity_gain * area / rule.flow_gain)
    assert rule.velocity_gain_max <= rule.zeta_h * rule.omega_h + 1e-12
    # the bound is on the small-signal loop at null: flow gain of the load-aided side, each
    # edge dropping (p_S + F_L/A)/2 = (70 + 43.5)/2 bar, by hand
    k_q0 = k_edge * math.sqrt((p_s + 6880.0 / area) / 2.0) / sv.nominal_signal
    assert rule.flow_gain_null == pytest.approx(k_q0, rel=1e-12)
    assert rule.proportional_gain_max == pytest.approx(rule.velocity_gain_max * area / k_q0)
    # with a load that aids one stroke, the null gain exceeds the saturated one against it,
    # so the K_P bound is lower than K_v,max·A/K_q (which would halve the gain margin)
    assert rule.flow_gain_null > 1.5 * rule.flow_gain
    assert rule.proportional_gain_max < rule.velocity_gain_max * area / rule.flow_gain


def test_gain_rule_bound_without_load_is_the_saturated_flow_gain() -> None:
    """Limit F_L = 0, B = 0: both sides alike, K_q0 = K_q = K_edge·√(p_S/2)/U_nom."""
    p = thesis_as_built_parameters()
    p = p.replace(load={"external_force": 0.0}, cylinder={"viscous_friction": 0.0})
    rule = gain_rule(p, step=0.05, settling_time=1.0)
    assert rule.flow_gain_null == pytest.approx(rule.flow_gain, rel=1e-12)


@pytest.mark.parametrize("law", ["laminar", "orifice"])
def test_gain_rule_damping_uses_the_valves_own_leakage_law(law: str) -> None:
    """ζ_h = (K_ce/A)·√(βM/V_t) + (B/4A)·√(V_t/(βM)) (Merritt §6.3) with K_ce the slope of
    the leakage law the simulation uses (the laminar default, or the orifice law), at null
    with the chambers at (p_S + p_T)/2: by hand from the rule's own ω_h and V_t."""
    p = thesis_as_built_parameters().replace(servo_valve={"internal_leakage_law": law})
    rule = gain_rule(p, step=0.05, settling_time=1.0)
    sv, fl, cyl = p.servo_valve, p.fluid, p.cylinder
    p_s = p.relief_valve.cracking_pressure
    p_t = p_s * p.reservoir.area_ratio
    k_ce = sv.leakage_flow_pressure_coefficient(p_s, p_t, fl.kinematic_viscosity)
    k_ori, k_lam = sv.leakage_coefficients(fl.kinematic_viscosity)
    assert k_ce == pytest.approx(k_lam if law == "laminar"
                                 else k_ori / (2 * math.sqrt((p_s - p_t) / 2)), rel=1e-12)
    area, beta, mass = cyl.piston_area, fl.bulk_modulus, cyl.moving_mass
    vt = 4 * beta * area**2 / (rule.omega_h**2 * mass)
    zeta = (k_ce / area) * math.sqrt(beta * mass / vt) + \
        (cyl.viscous_friction / (4 * area)) * math.sqrt(vt / (beta * mass))
    assert rule.zeta_h == pytest.approx(zeta, rel=1e-12)


class _Plant:
    """A fake batch result: worst settling c/K_P (monotone), for the search alone."""

    def __init__(self, c: float) -> None:
        self.c = c

    def __call__(self, k: float) -> SimpleNamespace:
        return SimpleNamespace(status="ok", metrics={"settling_time": self.c / k})


@pytest.mark.parametrize("start", [50.0, 400.0, 3000.0])
def test_gain_search_finds_smallest_passing_gain(start: float) -> None:
    """Settling c/K ≤ 0.8 s ⇔ K ≥ c/0.8: bisection lands within GAIN_RESOLUTION above it."""
    plant = _Plant(c=300.0)  # needs K ≥ 375 V/m
    s = GainSearch(start, target=0.8, gain_max=1e5)
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert s.converged
    assert 375.0 <= s.gain <= 375.0 * GAIN_RESOLUTION * 1.0001
    assert s.result.metrics["settling_time"] <= 0.8
    assert "bisected" in s.how()


def test_gain_search_reports_when_no_gain_reaches_the_target() -> None:
    plant = _Plant(c=300.0)
    s = GainSearch(100.0, target=0.8, gain_max=200.0)  # bound below the 375 V/m needed
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert not s.converged
    assert s.gain == pytest.approx(200.0)  # the shortest settling kept
    assert "no K_P up to" in s.how()


class _CavitatingPlant(_Plant):
    """Settling c/K_P; above ``k_cav`` a node falls below vacuum (no_cavitation fails)."""

    def __init__(self, c: float, k_cav: float) -> None:
        super().__init__(c)
        self.k_cav = k_cav

    def __call__(self, k: float) -> SimpleNamespace:
        r = super().__call__(k)
        r.checks = {"no_cavitation": k < self.k_cav, "settling_time": True}
        return r


def test_gain_search_stays_below_the_cavitation_bound() -> None:
    """Target needs K ≥ 375 V/m but every K ≥ 300 V/m cavitates: the search keeps the fastest
    gain below 300 V/m (within the resolution) and never one that cavitated."""
    plant = _CavitatingPlant(c=300.0, k_cav=300.0)
    s = GainSearch(450.0, target=0.8, gain_max=1e5)
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert not s.converged
    assert s.cap is not None and s.cap >= 300.0
    assert s.gain < 300.0 and s.cap / s.gain <= GAIN_RESOLUTION * 1.0001
    assert all(k >= 300.0 for k in s.cap_reasons)
    assert s.result.checks["no_cavitation"] is True
    assert "no_cavitation" in s.how() and "too high" in s.how()


def test_gain_search_cavitation_above_the_target_gain_does_not_matter() -> None:
    """Cavitation only above 2000 V/m: the smallest passing gain (≈375 V/m) as before."""
    plant = _CavitatingPlant(c=300.0, k_cav=2000.0)
    s = GainSearch(3000.0, target=0.8, gain_max=1e5)
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert s.converged and 375.0 <= s.gain <= 375.0 * GAIN_RESOLUTION * 1.0001


def test_gain_search_keeps_the_rules_gain_when_every_gain_cavitates() -> None:
    plant = _CavitatingPlant(c=300.0, k_cav=0.0)
    s = GainSearch(400.0, target=0.8, gain_max=1e5)
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert not s.converged and s.gain == 400.0
    assert min(s.cap_reasons) < 400.0 / 8  # it searched down towards the floor
    assert "the rule's gain kept" in s.how()


# --------------------------------------------------------------------------- candidates


def test_relative_miss() -> None:
    assert relative_miss(Check("x", 2.771e5, 2.75e5, "Pa", False)) == pytest.approx(
        2.771 / 2.75 - 1)
    assert relative_miss(Check("x", 2.385e-7, (0.5466e-7, 2.186e-7), "1", False)) == \
        pytest.approx(2.385 / 2.186 - 1)
    assert relative_miss(Check("x", None, 1.0, "1", None)) == math.inf


def test_thesis_candidates_near_misses_and_pruning_counts() -> None:
    """Bundled catalogues, catalogue parts only: the Parker 3810041 is only a near miss
    (2.771 bar vs 2.75 bar, 0.8 %, docs/catalogs.md); the valves rated ≈ 38 L/min (10 gpm at
    1000 psi, 38 L/min at 70 bar) miss the K_v band by ≈ 9 % (4.9), and the two smallest
    misses are kept; every adequate part is in its pool (no cap)."""
    req, _ = thesis_requirements()
    cat = load_catalog()
    pools = role_candidates(req, cat, custom=False)
    res = {c.part.id: c for c in pools["reservoir"]}
    assert res["parker-3810041"].kind == "near"
    assert res["parker-3810041"].miss == pytest.approx(0.0077, abs=5e-4)
    valves = {c.part.id: c.kind for c in pools["servo_valve"]}
    near = sorted(pid for pid, kind in valves.items() if kind == "near")
    assert near == ["moog-g772-38lpm", "moog-g773-38lpm"]  # 2.394e-7: 9.3 % above 2.19e-7
    misses = {c.part.id: c.miss for c in pools["servo_valve"]}
    assert misses["moog-g772-38lpm"] == pytest.approx(0.093, abs=0.002)
    assert valves["moog-g772-19lpm"] in ("pass", "unknown")  # the selection's choice
    assert valves["moog-760-5gpm"] in ("pass", "unknown")  # next closest K_v (4.9)
    assert "moog-760-1gpm" not in valves  # misses its band by far more than 10 %
    sel = select_design(req, cat, custom=False)
    for role, pool in pools.items():  # every adequate part, and at most 2 near misses
        adequate = {e.part.id for e in sel.roles[role].candidates if e.adequate}
        assert {c.part.id for c in pool if c.kind != "near"} == adequate, role
        assert sum(c.kind == "near" for c in pool) <= 2
    designs, counts, unmet = candidate_designs(req, cat, custom=False)
    assert "reservoir" in unmet and "2.75 bar" in unmet["reservoir"]
    # one cylinder passes: the space is the product of the pools
    assert len(pools["cylinder"]) == 1
    assert counts["combinations"] == math.prod(len(v) for v in pools.values())
    assert all(not d.static_passed for d in designs)  # every design has the near-miss reservoir
    assert counts["evaluated"] == len(designs) + counts["pruned_static"]  # only what it gave


@pytest.mark.parametrize("objective", ["power", "size"])
def test_stream_takes_the_designs_in_the_objectives_order(objective: str) -> None:
    """The best-first walk of the index lattice yields the designs in the order of the
    objective's static key, exactly as sorting every combination would: checked against
    the brute-force product on a space small enough to evaluate whole (cylinder, pump and
    reservoir pinned; every valve, relief valve and accumulator combined)."""
    import itertools

    from hydsize.catalog.select import evaluate_parts
    from hydsize.search.candidates import CandidateDesign, CandidateStream, size_key, static_key

    cat = load_catalog([ILLUSTRATIVE])
    req = parse_requirements({**tomllib.loads(example_text("thesis")),
                              "selection": {"pump": "rexroth-a10vo-53-18",
                                            "reservoir": "illustrative-reservoir-5bar"}})
    stream = CandidateStream(req, cat, objective=objective, custom=False)
    got = [stream.key(d) for d in itertools.islice(iter(stream), 40)]
    assert got == sorted(got)
    pools = role_candidates(req, cat, custom=False)
    everything = []
    for combo in itertools.product(*(pools[r] for r in ROLES)):
        parts = {r: c.part for r, c in zip(ROLES, combo, strict=True)}
        sel = evaluate_parts(req, parts)
        near = [c for _, c in sel.failures()]
        if any(relative_miss(c) > 0.10 for c in near):
            continue
        d = CandidateDesign(0, parts, sel, SimpleNamespace(circuit=True), [], req.supply_pressure)  # type: ignore[arg-type]
        everything.append((False,) + static_key(objective, len(near), d.installed_power(),
                                                size_key(parts),
                                                tuple(sorted((r, parts[r].id) for r in ROLES))))
    assert stream.counts["combinations"] == math.prod(len(v) for v in pools.values())
    assert got == sorted(everything)[:40]
    assert stream.counts["evaluated"] < stream.counts["combinations"]


def test_candidates_are_deterministic() -> None:
    req, _ = thesis_requirements()
    cat = load_catalog([ILLUSTRATIVE])
    a = [d.ids() for d in candidate_designs(req, cat)[0]]
    b = [d.ids() for d in candidate_designs(req, cat)[0]]
    assert a == b
    assert any(d["reservoir"] == "illustrative-reservoir-5bar" for d in a)


def test_settling_bound_by_hand_and_against_the_simulated_gains() -> None:
    """The slew bound of a 50 mm step on the thesis's cylinder, by hand: at p_hi = 1.25 ×
    70 bar the full-opening speed against F_L (4.6), v = K_edge √((p_hi − p_L)/2)/A with
    the friction B·v in p_L; the bound (1 − 2 %)·x_st / v.  The 2.5 gpm valve's bound is
    below the 0.798 s it settles in (tests/test_verify_cli.py), the 1 gpm valve's above
    t_s = 1 s (no gain can settle it)."""
    from hydsize.search.controller import BOUND_MARGIN, settling_time_bound

    gpm = 3.785411784e-3 / 60
    p = thesis_as_built_parameters()
    for q, slow in ((2.5, False), (1.0, True)):
        pp = p.replace(servo_valve={"rated_flow": q * gpm})
        b = settling_time_bound(pp, 0.05)
        k = math.sqrt(2.0) * pp.servo_valve.rated_flow / math.sqrt(pp.servo_valve.rated_pressure_drop)
        area, f, bb = 1.58e-3, 6880.0, pp.cylinder.viscous_friction
        v = 0.0
        for _ in range(50):
            v = k * math.sqrt((1.25 * 70e5 - (f + bb * v) / area) / 2.0) / area
        assert b.slew_time == pytest.approx(0.98 * 0.05 / v, rel=1e-6)
        assert b.exceeds(1.0) is slow
    rule_valve = p.replace(servo_valve={"rated_flow": 2.5 * gpm})
    assert BOUND_MARGIN * settling_time_bound(rule_valve, 0.05).time < 0.798


# --------------------------------------------------------------------------- robustness


def test_corners_cover_the_box() -> None:
    p = thesis_as_built_parameters()
    tol = Tolerances()
    cs = corners(p, tol)
    assert len(cs) == 32  # 2⁴ corners × the two default friction models
    assert sorted({c.params.cylinder.friction_model for c in cs}) == [0.0, 1.0]
    assert len(corners(p, Tolerances(models=()))) == 16
    betas = {c.params.fluid.bulk_modulus for c in cs}
    assert betas == {1.0e9, 1.6e9}
    leaks = sorted({c.params.servo_valve.internal_leakage_coefficient for c in cs})
    assert leaks == pytest.approx([0.5 * 3.63e-9, 3.0 * 3.63e-9])
    frictions = sorted({c.params.cylinder.viscous_friction for c in cs})
    assert frictions == pytest.approx([0.5 * p.cylinder.viscous_friction,
                                       1.5 * p.cylinder.viscous_friction])
    assert sorted({round(c.load_force, 6) for c in cs}) == [round(0.8 * 6880.0, 6),
                                                           round(1.2 * 6880.0, 6)]


def test_summarise_pass_rate_and_worst() -> None:
    ok = SimpleNamespace(status="ok", passed=True, checks={}, metrics={"settling_time": 0.7})
    slow = SimpleNamespace(status="ok", passed=False, checks={"settling_time": False},
                           metrics={"settling_time": 1.2})
    bad = SimpleNamespace(status="solver-failure", passed=None, checks={}, metrics={})
    rob = summarise([ok, slow, bad], [{"a": 1.0}, {"a": 2.0}, {"a": 3.0}])
    assert rob.runs == 3 and rob.passed == 1 and rob.pass_rate == pytest.approx(1 / 3)
    assert rob.worst["settling_time"] == 1.2 and rob.worst_case["settling_time"] == {"a": 2.0}
    assert not rob.robust
    assert [f["failed"] for f in rob.failures] == [["settling_time"], ["solver-failure"]]


def test_diagnosis_quantities_in_engineering_units() -> None:
    """Failure values are printed in bar (gauge or absolute said), mm and s, not raw SI."""
    from hydsize.search.verify import _quantity

    assert _quantity(-956193.4731886454, "Pa", "no_cavitation") == "-9.562 bar abs"
    assert _quantity(4.2e5, "Pa", "reservoir_pressure_max") == "4.2 bar gauge"
    assert _quantity(2.5e4, "Pa", "pump_inlet_pressure_min_abs") == "0.25 bar abs"
    assert _quantity(-0.0012, "m", "stroke_margin") == "-1.2 mm"
    assert _quantity(None, "Pa", "x") == "unknown"


# --------------------------------------------------------------------------- bad input


def test_unknown_objective_is_input_error() -> None:
    with pytest.raises(InputError, match="unknown objective.*power"):
        check_objective("cheapest")


def test_settling_time_longer_than_the_holds_has_no_step_to_verify() -> None:
    req, _ = thesis_requirements(motion={"settling_time": "2.5 s"})
    with pytest.raises(InputError, match="no step scenario can verify"):
        step_scenario(req)


@pytest.mark.parametrize(("table", "pattern"), [
    ({"load": "20 N"}, "tolerances.load"),
    ({"bulk_modulus": ["1 GPa"]}, "list of two"),
    ({"bulk_modulus": ["1.6 GPa", "1 GPa"]}, "low value above"),
    ({"leakage": [0.5, 3]}, "unknown key.*valve_leakage"),
    ({"viscous_friction": "150 %"}, "sensible range"),
])
def test_tolerances_bad_input(table: dict[str, object], pattern: str) -> None:
    raw = tomllib.loads(example_text("thesis"))
    raw["tolerances"] = table
    with pytest.raises(InputError, match=pattern):
        parse_requirements(raw, file="req.toml")


def test_tolerance_models_bad_input() -> None:
    raw = tomllib.loads(example_text("thesis"))
    raw["tolerances"] = {"models": {"cylinder.friction_modle": [0, 1]}}
    with pytest.raises(InputError, match="unknown simulation parameter.*friction_model"):
        parse_requirements(raw, file="req.toml")
    for bad in ([0, 7], ["viscous", "coulomb"], "viscous", []):  # a choice: its names
        raw["tolerances"] = {"models": {"cylinder.friction_model": bad}}
        with pytest.raises(InputError, match="tolerances.models.cylinder.friction_model.*"
                                             'must be a list of option names.*"polynomial"'):
            parse_requirements(raw, file="req.toml")
    raw["tolerances"] = {"models": {"cylinder.friction_blend_velocity": [-1.0]}}
    req = parse_requirements(raw, file="req.toml")  # the value is checked by the simulator
    with pytest.raises(InputError, match="tolerances.models"):
        corners(thesis_as_built_parameters(), req.tolerances)


def test_tolerance_models_take_a_choice_by_name() -> None:
    """A choice parameter's alternatives by name (the stored index, as earlier files
    wrote, reads the same)."""
    by_name, _ = thesis_requirements(
        tolerances={"models": {"cylinder.friction_model": ["viscous", "polynomial"]}})
    by_index, _ = thesis_requirements(tolerances={"models": {"cylinder.friction_model": [0, 1]}})
    assert by_name.tolerances.models == (("cylinder.friction_model", (0.0, 1.0)),)
    assert by_index.tolerances == by_name.tolerances


def test_tolerances_parse_and_default() -> None:
    req, _ = thesis_requirements()
    assert req.tolerances == Tolerances()  # issue 10 defaults
    req, _ = thesis_requirements(tolerances={"bulk_modulus": ["0.9 GPa", "1.5 GPa"],
                                             "valve_leakage": [1, 2], "load": "10 %",
                                             "viscous_friction": "25 %",
                                             "models": {"cylinder.friction_model": [1]}})
    t = req.tolerances
    assert t.bulk_modulus == pytest.approx((0.9e9, 1.5e9))
    assert t.valve_leakage_factor == (1.0, 2.0)
    assert t.load_factor == pytest.approx((0.9, 1.1))
    assert t.viscous_friction_factor == pytest.approx((0.75, 1.25))
    assert t.models == (("cylinder.friction_model", (1.0,)),)


def test_gain_search_rejects_overshoot_beyond_the_band() -> None:
    """A gain whose step overshoots beyond the 2 % band fails even when it settles in time:
    plant settling c/K, overshoot growing past the band above 500 V/m."""

    def plant(k: float) -> SimpleNamespace:
        over = 0.0 if k <= 500.0 else 0.002 * (k / 500.0)  # [m], band 1 mm for 50 mm
        return SimpleNamespace(status="ok", metrics={"settling_time": 300.0 / k,
                                                     "stroke_margin": 0.25 - 0.05 - over})

    from hydsize.search.controller import extension_overshoot

    s = GainSearch(1000.0, target=0.8, gain_max=1e5, overshoot_max=0.02 * 0.05,
                   overshoot_of=lambda r: extension_overshoot(r, 0.5, 0.05))
    while (k := s.next_gain()) is not None:
        s.update(k, plant(k))
    assert s.converged and 375.0 <= s.gain <= 500.0
    assert extension_overshoot(plant(1000.0), 0.5, 0.05) == pytest.approx(0.004)


def test_objectives_rank_as_documented() -> None:
    """power: lowest p_S·q_P then smaller parts; margin: largest settling margin first."""
    from hydsize.search.objective import sort_key

    def outcome(power: float, margin: float, flow: float, pid: str) -> SimpleNamespace:
        part = SimpleNamespace(get=lambda f, flow=flow: flow if f == "rated_flow" else 1.0,
                               id=pid)
        cand = SimpleNamespace(installed_power=lambda p=power: p,
                               parts={"servo_valve": part}, ids=lambda pid=pid: {"v": pid})
        return SimpleNamespace(candidate=cand, settling_margin=margin)

    a = outcome(1000.0, 0.1, 3e-4, "a")
    b = outcome(1000.0, 0.3, 2e-4, "b")  # same power, smaller valve, more margin
    c = outcome(900.0, 0.05, 6e-4, "c")  # least power
    assert [o.candidate.ids()["v"] for o in sorted([a, b, c], key=sort_key("power"))] == \
        ["c", "b", "a"]
    assert [o.candidate.ids()["v"] for o in sorted([a, b, c], key=sort_key("margin"))] == \
        ["b", "a", "c"]
    assert [o.candidate.ids()["v"] for o in sorted([a, b, c], key=sort_key("size"))] == \
        ["b", "a", "c"]
