"""Scenario events (issue 13): parsing, the compiled event terms, and hand calculations.

Reference values are hand calculations from the model's own laws (named in each test) on the
thesis as-built circuit (Condessa 2024 Tables 4.1–4.7 via thesis_as_built_parameters).
"""

from __future__ import annotations

import json
import math
import re
import tomllib

import numpy as np
import pytest
from scipy import integrate
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.components.pump import speed_factor
from hydsize.errors import InputError
from hydsize.simulation import metrics, model, run, simulate, thesis_as_built_parameters
from hydsize.simulation import states as S
from hydsize.simulation.events import parse_event, parse_events
from hydsize.simulation.scenarios import STEP, Scenario, bundled_scenario, load_scenario_toml

runner = CliRunner()
AMBIENT = 101_325.0


@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


def hold(x: float, duration: float, *events: str) -> Scenario:
    return Scenario("hold", np.array([0.0]), np.array([x]), None, duration, "", STEP,
                    events=parse_events(events))


# --- parsing ---

def test_parse_every_kind_to_si() -> None:
    e = parse_event("pump-stop at 3 s")
    assert (e.kind, e.time, e.end) == ("pump-stop", 3.0, 3.0)
    e = parse_event("suction-restriction 0.5 bar at 14 L/min from 2 s to 8 s")
    assert (e.time, e.end) == (2.0, 8.0)
    assert e.value == pytest.approx(0.5e5 / (14e-3 / 60) ** 2, rel=1e-12)  # R = Δp/q²
    assert parse_event("suction-restriction coefficient 2e-6 at 1 s").value == pytest.approx(
        1 / 4e-12)
    e = parse_event("external-leak 1 L/min at 70 bar at 3 s")
    assert e.value == pytest.approx(1e-3 / 60 / math.sqrt(70e5), rel=1e-12)  # K = Q/√Δp
    assert parse_event("valve-wear 3 at 1 s").value == 3.0
    assert parse_event("pump-wear x2 at 0 s").value == 2.0
    assert parse_event("relief-setting 50 bar at 2 s").value == pytest.approx(50e5)
    assert parse_event("load -2 kN from 1 s to 2 s").value == pytest.approx(-2000.0)
    assert parse_event("pump-start at 500 ms").time == pytest.approx(0.5)


@pytest.mark.parametrize("text, words", [
    ("pump-stpo at 3 s", "unknown event kind"),
    ("valve-wear -2 at 1 s", "negative"),
    ("pump-stop", "without a time"),
    ("pump-stop from 1 s to 2 s", "cannot grow"),
    ("relief-setting 50 bar from 3 s to 2 s", "end after"),
    ("valve-wear at 1 s", "needs a value"),
    ("external-leak 1 L/min at 3 s", "expected 'VALUE at VALUE'"),
])
def test_bad_events_name_the_option(text: str, words: str) -> None:
    """The library names its key, ``event`` (the CLI shows it as --event)."""
    with pytest.raises(InputError, match="^event: ") as exc:
        parse_event(text)
    assert words in str(exc.value)


def test_unknown_kind_suggests_the_closest() -> None:
    with pytest.raises(InputError, match="Did you mean 'pump-stop'"):
        parse_event("pump-stpo at 3 s")


def test_event_outside_the_scenario_is_bad_input() -> None:
    with pytest.raises(InputError, match="outside the scenario"):
        hold(0.0, 2.0, "pump-stop at 3 s")


@pytest.mark.parametrize("args, words", [
    (["--event", "pump-stop at 30 s"], "outside the scenario"),
    (["--event", "leak at 3 s"], "unknown event kind"),
    (["--event", "pump-wear -1 at 3 s"], "negative"),
    (["--event", "pump-stop at 3 s", "--duration", "2 s"], "outside the scenario"),
])
def test_cli_bad_event_exit_2(args: list[str], words: str) -> None:
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", *args])
    assert r.exit_code == 2, r.output
    assert words in r.output and "Traceback" not in r.output


def test_scenario_file_errors_name_file_and_key(tmp_path) -> None:
    f = tmp_path / "s.toml"
    f.write_text('reference = "step"\nevents = ["pump-stop at 12 s"]\n')
    with pytest.raises(InputError, match=r"s\.toml › events.*outside"):
        load_scenario_toml(f, 0.05)
    f.write_text('referense = "step"\n')
    with pytest.raises(InputError, match="Did you mean 'reference'"):
        load_scenario_toml(f, 0.05)
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", "-s", str(f)])
    assert r.exit_code == 2 and "referense" in r.output


def test_scenario_file_with_load_profile(tmp_path) -> None:
    (tmp_path / "gust.csv").write_text("time [s],load [kN]\n0,6.88\n3,6.88\n3.5,9\n4,6.88\n")
    f = tmp_path / "gust.toml"
    f.write_text('reference = "step"\nload = "gust.csv"\nduration = "6 s"\n'
                 'events = ["valve-wear 2 at 1 s"]\nhold_tolerance = "0.5 mm"\n')
    sc = load_scenario_toml(f, 0.05)
    assert sc.duration == 6.0 and sc.hold_band == pytest.approx(5e-4)
    assert sc.load_force is not None
    assert np.interp(3.5, sc.time, sc.load_force) == pytest.approx(9000.0)
    # the reference is unchanged by the merged sample times: steps and their holds
    assert sc.step_events() == [(2.0, 0.0, 0.05, 4.0), (4.0, 0.05, 0.0, 6.0)]


def test_bundled_scenarios_load() -> None:
    for name in ("pump-failure", "filter-clogging", "worn-valve"):
        sc = bundled_scenario(name, 0.05)
        assert sc.events
        # every verdict judged (issue 19): an exclusion only by name, with its reason
        for check, reason in sc.excluded:
            assert check in metrics.CHECK_NAMES and reason.strip()


# --- the compiled event terms, at one state (exact) ---

def _rhs(p, events, t, t_seg=None):
    sc = hold(0.0, 10.0)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q0 = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q0, arr, 0.0, p.load.external_force)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force,
                              events=parse_events(events))
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    model.evaluate(t, t if t_seg is None else t_seg, y, q, arr.rt, arr.rx, arr.kind, arr.lt,
                   arr.lf, d, s)
    return y, d, s


def test_event_terms_multiply_the_named_laws(params) -> None:
    p = params
    _y, d0, s0 = _rhs(p, [], 2.0)
    _y, d1, s1 = _rhs(p, ["valve-wear 3 at 1 s", "pump-wear 2 at 1 s"], 2.0)
    assert s1[S.S_Q_PILOT] == pytest.approx(3 * s0[S.S_Q_PILOT], rel=1e-12)  # (3.10) × 3
    assert s1[S.S_Q_LEAK] == pytest.approx(2 * s0[S.S_Q_LEAK], rel=1e-12)  # (3.22) × 2
    # a step is seen from the solver step that starts at its time, not before
    _y, _d, s = _rhs(p, ["pump-stop at 2 s"], 2.0, t_seg=1.999)
    assert s[S.S_Q_GEO] == pytest.approx(s0[S.S_Q_GEO])
    _y, _d, s = _rhs(p, ["pump-stop at 2 s"], 2.0)
    assert s[S.S_Q_GEO] == 0.0
    # pump-start: the start-up ramp from the restart time
    ramp = p.pump.startup_ramp_time
    _y, _d, s = _rhs(p, ["pump-stop at 1 s", "pump-start at 2 s"], 2.0 + 0.3 * ramp)
    assert s[S.S_Q_GEO] == pytest.approx(s0[S.S_Q_GEO] * speed_factor(0.3 * ramp, ramp))
    # load growing linearly from the design load to 10 kN over 1…3 s
    _y, _d, s = _rhs(p, ["load 10 kN from 1 s to 3 s"], 2.5)
    assert s[S.S_LOAD] == pytest.approx(6880 + 0.75 * (10_000 - 6880))
    # relief setting: the spring force changes by k Δx0 = Δp_crack · A_seat
    _y, d2, _s = _rhs(p, ["relief-setting 50 bar at 1 s"], 2.0)
    rv = p.relief_valve
    dx0 = (50e5 - rv.cracking_pressure) * rv.seat_area / rv.spring_stiffness
    assert d2[S.V_RV] - d0[S.V_RV] == pytest.approx(-rv.spring_stiffness * dx0 / rv.poppet_mass,
                                                    rel=1e-9)


def test_external_leak_term_and_booking(params) -> None:
    k = 6e-9
    y, d, s = _rhs(params, [f"external-leak coefficient {k} at 0 s"], 1.0)
    assert s[S.S_Q_EXT] == pytest.approx(k * math.sqrt(y[S.P_S]), rel=1e-6)  # orifice (3.16)
    assert d[S.V_LOST] == s[S.S_Q_EXT]


# --- simulated against hand calculations ---

def test_suction_restriction_lowers_pump_inlet_by_its_dp(params) -> None:
    """A restriction of Δp = 0.5 bar at the suction flow q lowers p_in by 0.5 bar (1 %)."""
    base = simulate(params, hold(0.0, 1.0))
    q_suc = float(base.signal("q_suction")[-1])
    r = simulate(params, hold(0.0, 1.0, f"suction-restriction 0.5 bar at {q_suc} m**3/s "
                                        "at 0.3 s"))
    # measured from the reservoir pressure: p_T itself may settle elsewhere by a few hundred
    # Pa after the transient (the bootstrap seal's Coulomb friction holds the piston)
    drop = ((r.state("p_T")[-1] - r.state("p_in")[-1])
            - (base.state("p_T")[-1] - base.state("p_in")[-1]))
    assert drop == pytest.approx(0.5e5, rel=0.01)
    assert r.signal("q_suction")[-1] == pytest.approx(q_suc, rel=1e-3)


def test_external_leak_removes_the_expected_volume(params) -> None:
    """Leak K √p_S from 0.5 s to 2 s (p_S held by the relief): fluid lost = K √p_S · 1.5 s."""
    k = 6e-9  # about 1 L/min at the as-built 78 bar
    r = simulate(params, hold(0.0, 2.0, f"external-leak coefficient {k} at 0.5 s"))
    p_s0 = r.state("p_S")[0]
    expected = k * math.sqrt(p_s0) * 1.5
    lost = r.metrics["fluid_lost"].value
    assert lost == pytest.approx(expected, rel=0.01)
    t, ps = r.time, r.state("p_S")
    m = t >= 0.5
    assert lost == pytest.approx(np.trapezoid(k * np.sqrt(ps[m]), t[m]), rel=1e-3)
    # the reservoir inventory fell by it (compressibility change is far below 1 %)
    geo = model.geometric_volume(r.states, model.pack_parameters(
        params, startup=False, load_force=6880.0))
    assert geo[0] - geo[-1] == pytest.approx(lost, rel=0.01)
    assert r.metrics["volume_balance_residual"].value <= 1e-6


def test_accumulator_drain_after_pump_loss_matches_boyle_and_leakage(params) -> None:
    """Pump stops at 0.5 s, no load, valve at null.  From the relief's cracking pressure
    (relief shut) to empty the accumulator feeds the leakage alone; hand calculation with the
    one gas law (components/accumulator.py: charged isothermally to the initial p_S, then the
    adiabat through that state, p V_g^γ = p_ref V_ref^γ, absolute):

        t = ∫_{p_empty}^{p_crack} (dV/dp) / q_L(p) dp,   V(p) = V0 − V_ref (p_ref/(p+p_a))^{1/γ}

    with q_L = (1 − r)[K_pilot √((1 − r) p) + (K_lam + K_leak,pump) (1 − r) p] — the valve's
    spool at null with p_A = p_B = (p_S + p_T)/2, laminar (K_lam = K_vin/√21 MPa), its pilot
    (an orifice, (3.10)) and the stopped pump's laminar leakage (3.22) backwards, r = A_S/A_T
    the bootstrap ratio (the piston returns r of the leaked volume to node S).  Agreement
    within 3 %."""
    p = params
    r = simulate(p, hold(0.0, 8.0, "pump-stop at 0.5 s"), load_force=0.0)
    a, v, ratio = p.accumulator, p.servo_valve, p.reservoir.area_ratio
    g, v0 = a.polytropic_exponent, a.gas_volume
    p_ref = r.initial_state["p_S"] + AMBIENT
    v_ref = v0 * a.precharge_pressure_abs / p_ref  # Boyle: the slow charge
    k_lam = v.internal_leakage_coefficient / math.sqrt(21e6)  # ν = ν_ref: no scaling

    def q_l(ps: float) -> float:
        dp = (1 - ratio) * ps
        return (1 - ratio) * (v.pilot_leakage_coefficient * math.sqrt(dp)
                              + (k_lam + p.pump.leakage_coefficient) * dp)

    def dv_dp(ps: float) -> float:
        return v_ref / g * (p_ref / (ps + AMBIENT)) ** (1 / g) / (ps + AMBIENT)

    p_empty = p_ref * (v_ref / v0) ** g - AMBIENT  # below the pre-charge: the fast expansion
    hand, _ = integrate.quad(lambda ps: dv_dp(ps) / q_l(ps), p_empty,
                             p.relief_valve.cracking_pressure)
    t, ps = r.time, r.state("p_S")
    t_crack = t[np.nonzero((t > 0.5) & (ps <= p.relief_valve.cracking_pressure))[0][0]]
    t_empty = 0.5 + r.metrics["accumulator_empty_time"].value
    assert t_empty - t_crack == pytest.approx(hand, rel=0.03)
    assert r.metrics["volume_balance_residual"].value <= 1e-6


def test_pump_failure_cli_json_keys() -> None:
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", "-s", "pump-failure",
                            "--json"])
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    m = doc["metrics"]
    for key in ("hold_time_after_pump_loss", "accumulator_empty_time", "fluid_lost",
                "pump_inlet_margin_min"):
        assert key in m and m[key]["unit"] in ("s", "m**3", "Pa")
    # regression values (this model, thesis as built): the SM50P-0.38 empties about 2.36 s
    # and the aileron drifts out of ±1 mm about 2.57 s after the pump loss
    assert m["accumulator_empty_time"]["value"] == pytest.approx(2.36, abs=0.02)
    assert m["hold_time_after_pump_loss"]["value"] == pytest.approx(2.57, abs=0.02)
    assert doc["scenario"]["events"][0]["kind"] == "pump-stop"
    assert m["volume_balance_residual"]["value"] <= 1e-6


def test_cli_event_reaches_the_run() -> None:
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", "--duration", "3 s",
                            "--event", "valve-wear 3 at 0 s", "--event",
                            "external-leak 0.5 L/min at 70 bar at 2 s", "--json"])
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    assert [e["kind"] for e in doc["scenario"]["events"]] == ["valve-wear", "external-leak"]
    lost = doc["metrics"]["fluid_lost"]["value"]
    # about 0.5 L/min × √(p_S/70 bar) for 1 s
    assert lost == pytest.approx(0.5e-3 / 60 * math.sqrt(77.6 / 70), rel=0.05)
    assert doc["metrics"]["volume_balance_residual"]["value"] <= 1e-6


def test_cli_pump_failure_runs_long_enough_for_the_hold_requirement(tmp_path) -> None:
    """A 6 s hold requirement: the 6 s bundled run is extended to 1 + 6 + 1 s, and the
    thesis's SM50P-0.38 (pinned) fails it (it holds under a second); left to the selection,
    the requirement's gas volume picks a HYDAC SB330, which holds."""
    from importlib import resources

    text = resources.files("hydsize").joinpath("examples/thesis.toml").read_text("utf-8")
    text = text.replace('working_pressure = "75 bar"',
                        'working_pressure = "75 bar"\nhold_time = "6 s"')
    holds = {}
    for name, pins in (("sm50", 'accumulator = "hydac-sm50p-0.38"\n'), ("chosen", "")):
        req = tmp_path / f"req-{name}.toml"
        req.write_text(text + '\n[selection]\nservo_valve = "moog-760c262a"\n' + pins)
        design = tmp_path / f"design-{name}.toml"
        r = runner.invoke(app, ["size", str(req), "-o", str(design)])
        assert r.exit_code in (0, 1), r.output
        r = runner.invoke(app, ["simulate", str(design), "-s", "pump-failure", "--json"])
        doc = json.loads(r.stdout)
        assert doc["scenario"]["duration"] == pytest.approx(8.0)
        c = next(c for c in doc["checks"] if c["name"] == "hold_time_after_pump_loss")
        assert c["limit"] == pytest.approx(6.0)
        holds[name] = (c["passed"], r.exit_code,
                       tomllib.loads(design.read_text())["parts"]["accumulator"]["id"])
    assert holds["sm50"] == (False, 1, "hydac-sm50p-0.38")
    assert holds["chosen"][0] is True and holds["chosen"][2].startswith("hydac-sb330")


def test_pump_restart_recovers_the_supply(params) -> None:
    """Pump stops at 0.5 s, restarts with its ramp at 0.8 s: p_S returns to the relief's
    equilibrium (within 0.5 %) and the relief setting event moves it to the new setting."""
    r = simulate(params, hold(0.0, 3.0, "pump-stop at 0.5 s", "pump-start at 0.8 s"))
    ps = r.state("p_S")
    assert ps[r.time < 0.5].min() == pytest.approx(ps[0], rel=1e-6)
    assert ps[(r.time > 0.5) & (r.time < 0.8)].min() < 0.95 * ps[0]
    assert ps[-1] == pytest.approx(ps[0], rel=5e-3)
    assert r.metrics["volume_balance_residual"].value <= 1e-6
    # relief set to 60 bar: the poppet chamber sits on the static characteristic of the valve
    # re-set to 60 bar at the flow it passes (3.24)–(3.30), within 0.5 %
    import dataclasses

    from hydsize.components.relief_valve import static_opening, static_state

    r2 = simulate(params, hold(0.0, 2.0, "relief-setting 60 bar at 0.5 s"))
    rv = dataclasses.replace(params.relief_valve, cracking_pressure=60e5)
    f = params.fluid
    q_rv, p_t = float(r2.signal("q_relief")[-1]), float(r2.state("p_T")[-1])
    x = static_opening(rv, q_rv, f.discharge_coefficient, f.density, back_pressure=p_t)
    p_static = static_state(rv, x, f.discharge_coefficient, f.density, back_pressure=p_t)[0]
    assert r2.state("p_rv")[-1] == pytest.approx(p_static, rel=5e-3)
    assert r2.state("p_S")[-1] < ps[0] - 8e5


def test_library_simulate_runs_a_pump_stop_long_enough_to_decide_the_hold() -> None:
    """The rule lives in simulate itself, so the CLI, the API and batch runs share it:
    pump loss + required hold time + 1 s, unless the scenario is longer already."""
    from hydsize.simulation.result import VerificationLimits
    from hydsize.simulation.run import hold_deciding_duration
    from hydsize.simulation.scenarios import bundled_scenario

    sc = bundled_scenario("pump-failure", 0.05)
    stop = min(e.time for e in sc.events if e.kind == "pump-stop")
    long_hold = VerificationLimits(hold_time_min=sc.duration)
    assert hold_deciding_duration(sc, long_hold) == pytest.approx(stop + sc.duration + 1.0)
    short = hold_deciding_duration(sc, VerificationLimits(hold_time_min=1e-3))
    assert short == (None if stop + 1e-3 + 1.0 <= sc.duration else
                     pytest.approx(stop + 1e-3 + 1.0))
    assert hold_deciding_duration(sc, VerificationLimits()) is None
    assert hold_deciding_duration(bundled_scenario("worn-valve", 0.05), long_hold) is None


# --- issue 21: what a sequence of events means ---------------------------------------------

from hydsize.simulation.events import check_applicable, check_sequence  # noqa: E402


def test_pump_start_on_a_running_pump_is_refused() -> None:
    """The pump runs from t = 0; a pump-start would restart it from zero speed."""
    with pytest.raises(InputError, match=r"^event: pump-start on a running pump \(it would "
                                         r"restart from zero speed\); got 'pump-start at 3 s'.*"
                                         r"runs from t = 0.*`initial` startup"):
        check_sequence(parse_events(["pump-start at 3 s"]))  # the library names its keys
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", "--event",
                            "pump-start at 3 s"])
    assert r.exit_code == 2, r.output  # the command line shows its options there
    assert re.search(r"--event: pump-start on a running pump \(it would restart from zero "
                     r"speed\); got 'pump-start at 3 s'.*runs from t = 0.*--initial startup",
                     " ".join(r.stderr.split())), r.stderr
    check_sequence(parse_events(["pump-stop at 1 s", "pump-start at 3 s", "pump-stop at 5 s",
                                 "pump-start at 7 s"]))  # a valid sequence


def test_pump_stop_on_a_stopped_pump_is_refused() -> None:
    with pytest.raises(InputError, match=r"pump-stop on a stopped pump; got 'pump-stop at 4 s'; "
                                         r"expected a pump-start between it and 'pump-stop at "
                                         r"1 s'"):
        check_sequence(parse_events(["pump-stop at 1 s", "pump-stop at 4 s"]))


@pytest.mark.parametrize("texts", [
    ["pump-stop at 3 s", "pump-start at 3 s"],
    ["relief-setting 50 bar at 3 s", "relief-setting 60 bar at 3 s"],
    ["load 5 kN at 3 s", "load 10 kN at 3 s"],
    ["load 5 kN from 2 s to 6 s", "load 10 kN at 4 s"],
])
def test_contradictory_events_are_refused(texts: list[str]) -> None:
    with pytest.raises(InputError, match="two events contradict each other"):
        check_sequence(parse_events(texts))


def test_events_that_accumulate_are_fine_together() -> None:
    check_sequence(parse_events(["valve-wear 2 at 3 s", "valve-wear 1.5 at 3 s",
                                 "external-leak 1 L/min at 70 bar at 3 s",
                                 "external-leak 1 L/min at 70 bar at 3 s",
                                 "load 5 kN at 2 s", "load 6 kN at 4 s"]))


def test_a_scenario_file_names_the_contradicting_event(tmp_path) -> None:
    f = tmp_path / "s.toml"
    f.write_text('events = ["relief-setting 50 bar at 3 s", "relief-setting 60 bar at 3 s"]\n',
                 encoding="utf-8")
    with pytest.raises(InputError, match=r"s\.toml › events\[1\]: two events contradict each "
                                         r"other; got 'relief-setting 60 bar at 3 s'"):
        load_scenario_toml(f, 0.05)


def test_wear_of_a_leakage_the_design_lacks_is_refused(params) -> None:
    no_pump_leak = params.replace(pump={"leakage_coefficient": 0.0})
    with pytest.raises(InputError, match=r"^event: pump-wear on a pump without internal "
                                         r"leakage.*simulation\.pump\.leakage_coefficient > 0"):
        check_applicable(parse_events(["pump-wear 2 at 1 s"]), no_pump_leak)
    tight = params.replace(servo_valve={"internal_leakage_coefficient": 0.0,
                                        "pilot_leakage_coefficient": 0.0})
    sc = Scenario("s", np.array([0.0]), np.array([0.0]), duration=2.0, interpolation=STEP,
                  events=parse_events(["valve-wear 3 at 1 s"]))
    with pytest.raises(InputError, match="valve-wear on a servo valve without leakage"):
        simulate(tight, sc)  # before any solving
    check_applicable(sc.events, params)  # the thesis valve leaks: fine
