"""Relief valve characteristic (issue 8 item 1): area laws, flow force, data-sheet fit.

Closed-form references are hand formulas of the static force balance (3.26) with (3.27) or
the seat area, (3.29), (3.30) and (3.28); the DBD-NG6 data are the thesis's (docs/model.md §2
parts table).  Values computed by hydsize itself are labelled regression values.
"""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.components.relief_valve import (
    ReliefValveParameters,
    calibrate,
    static_pressure,
    static_state,
)
from hydsize.errors import InputError, ParameterError
from hydsize.fluid import Fluid
from hydsize.simulation import model, run, step_train, thesis_as_built_parameters
from hydsize.simulation import states as S
from hydsize.simulation.parameters import circuit_from_sections, circuit_to_sections
from hydsize.simulation.relief import relief_characteristic

D, ALPHA, K, CRACK, A_ORI = 4e-3, math.radians(60.0), 22_000.0, 70e5, 1.13e-4
CD, RHO = Fluid().discharge_coefficient, Fluid().density
LPM = 1.0 / 6e4


def _rv(**kw: object) -> ReliefValveParameters:
    base = dict(cracking_pressure=CRACK, inlet_orifice_area=A_ORI, poppet_mass=0.1,
                chamber_volume=1.63e-6, seat_diameter=D, cone_angle=ALPHA,
                spring_stiffness=K)
    base.update(kw)
    return ReliefValveParameters(**base)  # type: ignore[arg-type]


def _hand(x: float, law: str, jet: bool, p_t: float = 0.0,
          drained: bool = False) -> tuple[float, float]:
    """(inlet pressure, flow) at opening x from the closed-form balance, written out;
    ``drained``: the spring chamber at p_T (spring_chamber "tank")."""
    s, c = math.sin(ALPHA / 2), math.cos(ALPHA / 2)
    x0 = CRACK * math.pi * D**2 / 4 / K
    a_p = math.pi * D**2 / 4 if law == "seat" else math.pi / 4 * (D - 2 * x * s * c) ** 2
    a_t = math.pi * x * s * (D - x * s * c)  # (3.29)
    j = 2 * CD * a_t * c if jet else 0.0  # jet force per Pa of seat drop
    back = p_t * a_p if drained else 0.0  # p_T on the poppet's back
    p_rv = (K * (x + x0) - j * p_t + back) / (a_p - j)  # p A_p − j (p − p_T) − back = k (x + x_0)
    q = CD * a_t * math.sqrt(2 * (p_rv - p_t) / RHO)  # (3.30)
    return p_rv + RHO / 2 * (q / (CD * A_ORI)) ** 2, q  # (3.28) inlet drop


@pytest.mark.parametrize("law", ["seat", "thesis"])
@pytest.mark.parametrize("jet", [False, True])
@pytest.mark.parametrize("x", [2e-5, 1e-4, 4e-4])
@pytest.mark.parametrize("chamber", ["vented", "tank"])
def test_static_curve_is_the_closed_form_force_balance(law: str, jet: bool, x: float,
                                                       chamber: str) -> None:
    rv = _rv(area_law=law, flow_force="on" if jet else "off", spring_chamber=chamber)
    p_hand, q_hand = _hand(x, law, jet)
    assert static_pressure(rv, q_hand, CD, RHO) == pytest.approx(p_hand, rel=1e-9)
    # with a back pressure the flow force acts on the seat drop only; a drained spring
    # chamber adds p_T A_p to the closing force
    p_rv, q = static_state(rv, x, CD, RHO, back_pressure=3e5)
    p_h, q_h = _hand(x, law, jet, p_t=3e5, drained=chamber == "tank")
    assert q == pytest.approx(q_h, rel=1e-12)
    assert p_rv + RHO / 2 * (q / (CD * A_ORI)) ** 2 == pytest.approx(p_h, rel=1e-12)


def test_area_laws_at_the_thesis_relief_flow() -> None:
    # issue 8 / docs/model.md §2 item 8: 12.3 L/min above a 70 bar cracking. Hand evaluation of the
    # closed form above (tank at 0 bar): seat 77.3 bar (0.59 bar per L/min), (3.27) 91.1 bar
    # (1.71 bar per L/min); the circuit with p_T ≈ 3 bar behind the seat gives the issue's
    # 77.5 and 91.6 bar.
    seat = static_pressure(_rv(area_law="seat"), 12.3 * LPM, CD, RHO)
    thesis = static_pressure(_rv(area_law="thesis"), 12.3 * LPM, CD, RHO)
    assert seat == pytest.approx(77.3e5, rel=1e-3)
    assert thesis == pytest.approx(91.1e5, rel=1e-3)
    # the flow force closes the poppet: a steeper curve
    assert static_pressure(_rv(flow_force="on"), 12.3 * LPM, CD, RHO) > seat


@pytest.mark.parametrize(("law", "jet", "chamber"), [
    ("seat", "off", "vented"), ("seat", "on", "vented"), ("thesis", "off", "vented"),
    ("thesis", "on", "vented"), ("seat", "off", "tank"), ("seat", "on", "tank")])
def test_simulated_equilibrium_lies_on_the_static_curve(law: str, jet: str, chamber: str) -> None:
    """The dynamic model at rest (relief passing the pump surplus) sits on the closed form."""
    p = thesis_as_built_parameters().replace(
        relief_valve={"area_law": law, "flow_force": jet, "spring_chamber": chamber})
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    d, s = np.zeros(S.N_STATES), np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    q_rel = s[S.S_Q_RELIEF]
    assert q_rel > 10 * LPM
    # the poppet's force balance and the seat flow: exact but for the regularised √ of
    # (3.30) at ≈ 75 bar (relative 1e-6)
    p_rv, q_seat = static_state(p.relief_valve, y[S.X_RV], CD, RHO, back_pressure=y[S.P_T])
    assert y[S.P_RV] == pytest.approx(p_rv, rel=1e-9)
    assert q_rel == pytest.approx(q_seat, rel=1e-5)
    # inlet pressure p_S: the inlet orifice drops only ≈ 0.04 bar, inside the laminar region
    # of the regularised orifice law (p_tr = 0.1 bar), so p_S differs from the √ law's
    # curve by ≈ 0.03 bar (4e-4)
    expect = static_pressure(p.relief_valve, q_rel, CD, RHO, back_pressure=y[S.P_T])
    assert y[S.P_S] == pytest.approx(expect, rel=1e-3)


@pytest.mark.parametrize("law", ["seat", "thesis"])
def test_drained_spring_chamber_shifts_the_curve_by_the_back_pressure(law: str) -> None:
    """Without a flow force, a valve whose spring chamber drains to T at p_T is the vented
    valve discharging to 0 bar, shifted by p_T (same opening, same seat drop): exactly."""
    vented, tank = _rv(area_law=law, spring_chamber="vented"), _rv(area_law=law)
    assert tank.spring_chamber == 1.0  # "tank" is the default (RD 25710 p.9, issue 19)
    for q in (0.0, 1 * LPM, 12.3 * LPM):
        shifted = static_pressure(tank, q, CD, RHO, back_pressure=3e5)
        assert shifted == pytest.approx(static_pressure(vented, q, CD, RHO) + 3e5, rel=1e-12)


def test_drained_spring_chamber_raises_the_thesis_system_pressure_by_about_p_t() -> None:
    """thesis-as-built at rest: with the spring chamber at the reservoir pressure the relief
    holds p_S higher by nearly p_T (hand reasoning: same seat drop for the same relief flow;
    the pump's leakage grows with p_S, so the relief passes a little less, and p_S rises a
    little less than p_T), and p_T = p_S A_S/A_T with it."""
    base = thesis_as_built_parameters()
    ys = {}
    for chamber in ("vented", "tank"):
        p = base.replace(relief_valve={"spring_chamber": chamber})
        arr = run.ScenarioArrays(step_train(0.05), 10.0, None)
        q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
        ys[chamber] = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    rise = ys["tank"][S.P_S] - ys["vented"][S.P_S]
    p_t = ys["tank"][S.P_T]
    assert 0.8 * p_t < rise < p_t
    ratio = base.reservoir.area_ratio
    assert ys["tank"][S.P_T] == pytest.approx(ys["tank"][S.P_S] * ratio, rel=1e-3)


def test_datasheet_point_reproduced() -> None:
    """One point above cracking: the fitted valve passes it within 1 % (exactly, here)."""
    pts = ((0.0, 70e5), (15 * LPM, 78e5))
    fitted, cal = calibrate(_rv(), pts, CD, RHO)
    assert fitted.cracking_pressure == 70e5
    assert static_pressure(fitted, 15 * LPM, CD, RHO) == pytest.approx(78e5, rel=1e-6)
    assert all(abs(e) < 0.01 for e in cal.relative_errors)
    # the DBD spring (22 N/mm) gives 78.5 bar at 15 L/min: the fit softens it a little
    assert cal.catalogue_spring_stiffness == K and cal.spring_stiffness < K


def test_datasheet_point_reproduced_by_the_simulation() -> None:
    """The calibrated valve in the circuit: the pump's surplus at ≈ 15 L/min sits on the
    data-sheet curve (78 bar at 15 L/min, tank at 0 bar) shifted by the reservoir pressure
    its spring chamber drains to (the tank-vented identity)."""
    base = thesis_as_built_parameters()
    sec = circuit_to_sections(base)
    sec["relief_valve"]["datasheet_points"] = [(0.0, 70e5), (15 * LPM, 78e5)]
    # pump speed so that ≈ 15 L/min goes over the relief at rest (pump, valve and pilot
    # leakages ≈ 1.8 L/min at 78 bar)
    sec["pump"]["speed"] = 16.8 * LPM / sec["pump"]["displacement"]
    p = circuit_from_sections(sec)
    assert p.relief_calibration is not None
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    d, s = np.zeros(S.N_STATES), np.zeros(S.N_SIGNALS)
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    assert s[S.S_Q_RELIEF] == pytest.approx(15 * LPM, rel=0.08)
    curve = static_pressure(p.relief_valve, float(s[S.S_Q_RELIEF]), CD, RHO)
    assert y[S.P_S] == pytest.approx(curve + y[S.P_T], rel=0.01)
    assert static_pressure(p.relief_valve, 15 * LPM, CD, RHO) == pytest.approx(78e5, rel=1e-6)


def test_several_points_least_squares() -> None:
    # points generated by a 20 N/mm spring (seat law): the fit recovers it
    true = _rv(spring_stiffness=20_000.0)
    pts = [(0.0, CRACK)] + [(q * LPM, static_pressure(true, q * LPM, CD, RHO))
                            for q in (5.0, 10.0, 20.0)]
    _fitted, cal = calibrate(_rv(), tuple(pts), CD, RHO)
    assert cal.spring_stiffness == pytest.approx(20_000.0, rel=1e-6)
    assert max(abs(e) for e in cal.relative_errors) < 1e-8


def test_point_without_zero_flow_keeps_the_cracking_pressure() -> None:
    fitted, cal = calibrate(_rv(), ((15 * LPM, 80e5),), CD, RHO)
    assert fitted.cracking_pressure == CRACK == cal.cracking_pressure
    assert static_pressure(fitted, 15 * LPM, CD, RHO) == pytest.approx(80e5, rel=1e-6)


@pytest.mark.parametrize("pts, match", [
    (((0.0, 70e5), (15 * LPM, 69e5)), "at or below the cracking pressure"),
    (((0.0, 70e5),), "no point above cracking"),
    (((-1 * LPM, 70e5),), "negative"),
])
def test_bad_datasheet_points(pts: tuple, match: str) -> None:
    with pytest.raises(ParameterError, match=match):
        calibrate(_rv(), pts, CD, RHO)
    sec = circuit_to_sections(thesis_as_built_parameters())
    sec["relief_valve"]["datasheet_points"] = [list(p) for p in pts]
    with pytest.raises(InputError, match="simulation.relief_valve.datasheet_points"):
        circuit_from_sections(sec)


def test_unknown_area_law_names_the_key() -> None:
    sec: dict = circuit_to_sections(thesis_as_built_parameters())
    sec["relief_valve"]["area_law"] = "cone"
    with pytest.raises(InputError, match=r'simulation.relief_valve.area_law.*"seat", "thesis"'):
        circuit_from_sections(sec)
    sec["relief_valve"]["area_law"] = "thesis"
    assert circuit_from_sections(sec).relief_valve.area_law == 1.0


def test_characteristic_summary() -> None:
    rc = relief_characteristic(thesis_as_built_parameters())
    assert rc["area_law"] == "seat" and rc["flow_force"] == "off"
    assert rc["curve"]["pressure"][0] == CRACK
    assert rc["curve"]["flow"][-1] == pytest.approx(9.5e-6 * 25.0)
    assert np.all(np.diff(rc["curve"]["pressure"]) > 0)
    assert rc["calibration"] is None


# --- the design file and the CLI ------------------------------------------------------

runner = CliRunner()


def _design(tmp_path: Path, **relief: object) -> Path:
    d = tmp_path / "d.toml"
    r = runner.invoke(app, ["size", "--example", "thesis-as-built", "-o", str(d)])
    assert r.exit_code in (0, 1), r.stderr
    doc = tomllib.loads(d.read_text())
    assert doc["simulation"]["relief_valve"]["area_law"] == "seat"  # written by name
    doc["simulation"]["relief_valve"].update(relief)
    d.write_text(tomli_w.dumps(doc))
    return d


def test_cli_prints_and_plots_the_characteristic(tmp_path: Path) -> None:
    d = _design(tmp_path, datasheet_points=[["0 L/min", "70 bar"], ["15 L/min", "78 bar"]])
    out = tmp_path / "run"
    r = runner.invoke(app, ["simulate", str(d), "--duration", "2.5 s", "--out", str(out)])
    assert r.exit_code in (0, 1), r.stderr
    assert "Relief valve static characteristic" in r.stdout
    assert "inlet pressure [bar]" in r.stdout  # not eaten as rich markup
    assert "fitted to data-sheet points" in r.stdout
    png = out / "relief_characteristic.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((out / "summary.json").read_text())
    cal = summary["relief_valve"]["calibration"]
    assert cal["model_pressures"][1] == pytest.approx(78e5, rel=0.01)


@pytest.mark.parametrize("relief, key", [
    ({"area_law": "cone"}, "simulation.relief_valve.area_law"),
    ({"datasheet_points": [["0 L/min", "70 bar"], ["15 L/min", "65 bar"]]},
     "simulation.relief_valve.datasheet_points"),
    ({"datasheet_points": [["15 L/min"]]}, "simulation.relief_valve.datasheet_points"),
])
def test_cli_bad_relief_input_exits_2(tmp_path: Path, relief: dict, key: str) -> None:
    d = _design(tmp_path, **relief)
    r = runner.invoke(app, ["simulate", str(d), "--duration", "1 s"])
    assert r.exit_code == 2
    assert key in r.stderr.replace("\n", "") and "Traceback" not in r.stderr


def test_unreachable_datasheet_point_is_named():
    # (3.27) alone (k → 0) already puts 15 L/min at ≈ 87 bar: 78 bar cannot be fitted; the
    # message says what it tried and suggests only what it did not try
    with pytest.raises(ParameterError, match=r"cannot reproduce the point \(15 L/min, 78 bar"
                                             r"\).*tried the spring rate 1 … 1e\+09 N/m, "
                                             r"with area law 'thesis'.*try area_law = \"seat\""):
        calibrate(_rv(area_law="thesis"), ((0.0, 70e5), (15 * LPM, 78e5)), CD, RHO)
    # with the seat law and the flow force on, the suggestion is never area_law = "seat"
    with pytest.raises(ParameterError) as exc:
        calibrate(_rv(flow_force="on"), ((0.0, 70e5), (15 * LPM, 70.5e5)), CD, RHO)
    msg = str(exc.value)
    assert "area law 'seat'" in msg and 'area_law = "seat"' not in msg
    assert "κ = 1" in msg and 'flow_force = "off"' in msg and "second point" in msg


def test_flow_force_coefficient_fitted_with_two_points():
    """With the flow force on, two points above cracking fit the spring rate and the
    flow-force coefficient κ together: points made by a 20 N/mm spring and κ = 0.6 are
    recovered (the thesis's valve with the jet force at κ = 1 sits at ≈ 94 bar and cannot
    reach a 78 bar point with the spring alone)."""
    true = _rv(flow_force="on", spring_stiffness=20_000.0, flow_force_coefficient=0.6)
    pts = [(0.0, CRACK)] + [(q * LPM, static_pressure(true, q * LPM, CD, RHO))
                            for q in (6.0, 15.0)]
    fitted, cal = calibrate(_rv(flow_force="on"), tuple(pts), CD, RHO)
    assert cal.fitted == ("spring_stiffness", "flow_force_coefficient")
    assert fitted.spring_stiffness == pytest.approx(20_000.0, rel=1e-4)
    assert fitted.flow_force_coefficient == pytest.approx(0.6, rel=1e-4)
    assert max(abs(e) for e in cal.relative_errors) < 1e-8
    # one point: κ kept, the spring alone fitted
    at_one = _rv(flow_force="on", spring_stiffness=20_000.0)
    _, one = calibrate(_rv(flow_force="on"),
                       ((0.0, CRACK), (15 * LPM, static_pressure(at_one, 15 * LPM, CD, RHO))),
                       CD, RHO)
    assert one.fitted == ("spring_stiffness",) and one.flow_force_coefficient == 1.0
    assert one.spring_stiffness == pytest.approx(20_000.0, rel=1e-4)
