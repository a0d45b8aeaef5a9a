"""Pressure-compensated pump (issue 8 item 2): the compensator holds its setting, the relief
valve stays shut as a safety valve, and the pump draws less power than a fixed one."""

from __future__ import annotations

import numpy as np
import pytest

from hydsize.components.pump import compensator_target
from hydsize.errors import InputError, ParameterError
from hydsize.simulation import simulate, step_train, thesis_as_built_parameters
from hydsize.simulation.parameters import circuit_from_sections, circuit_to_sections

#: Compensator at the thesis accumulator's working pressure 75 bar (its pre-charge is 90 %
#: of it, thesis Table 4.6), relief as a safety valve 10 % above.
SETTING, BAND, RELIEF = 75e5, 3e5, 82.5e5


@pytest.fixture(scope="module")
def runs():
    p = thesis_as_built_parameters()
    comp = p.replace(pump={"control": "pressure-compensated", "compensator_setting": SETTING},
                     relief_valve={"cracking_pressure": RELIEF})
    return (simulate(p, step_train(0.05), initial="startup"),
            simulate(comp, step_train(0.05), initial="startup"))


def test_compensator_static_law():
    assert compensator_target(70e5, SETTING, BAND) == 1.0  # below the setting: full stroke
    assert compensator_target(SETTING + BAND, SETTING, BAND) == 0.0
    assert compensator_target(SETTING + 0.5 * BAND, SETTING, BAND) == pytest.approx(0.5)


def test_compensator_holds_its_setting(runs):
    """In the last 0.5 s of every hold (and of the start-up) p_S stays within the
    compensator band [p_c − 0.5 bar, p_c + Δp_c] (0.5 bar: the outlet port's drop)."""
    r = runs[1]
    t, ps = r.time, r.state("p_S")
    for t_end in (2.0, 4.0, 6.0, 8.0, 10.0):
        w = (t > t_end - 0.5) & (t < t_end)
        assert ps[w].min() > SETTING - 0.5e5
        assert ps[w].max() < SETTING + BAND
    # the swash plate sits part-stroked in the holds, passing only the leakages
    eps = r.state("eps_pump")
    w = (t > 1.5) & (t < 2.0)
    assert 0.0 < eps[w].mean() < 0.3


def test_relief_stays_shut(runs):
    r = runs[1]
    assert r.metrics["relief_flow_max"].value < 1e-9
    assert r.state("x_rv").max() <= 0.0  # the poppet never leaves its seat
    assert r.metrics["volume_balance_residual"].value < 1e-6


def test_power_fixed_against_compensated(runs):
    fixed, comp = runs
    # fixed pump: the displacement's power is (p_out − p_in) D n (hand form, metric window)
    t = fixed.time
    w = t >= 2.0
    dp = np.trapezoid((fixed.state("p_out") - fixed.state("p_in"))[w], t[w]) / (t[w][-1] - 2.0)
    assert fixed.metrics["pump_power_mean"].value == pytest.approx(dp * 9.5e-6 * 25.0, rel=1e-3)
    # the compensated pump delivers only what is used: well under half the fixed pump's
    # power (regression values of this model: 1.76 kW against 0.48 kW)
    assert comp.metrics["pump_power_mean"].value < 0.5 * fixed.metrics["pump_power_mean"].value


def test_relief_below_the_margin_is_bad_input():
    p = thesis_as_built_parameters()
    with pytest.raises(ParameterError, match="at least 10% above the compensator setting"):
        p.replace(pump={"control": "pressure-compensated", "compensator_setting": 70e5})
    sec = circuit_to_sections(p)
    sec["pump"]["control"] = "variable"
    with pytest.raises(InputError, match=r'simulation.pump.control.*"pressure-compensated"'):
        circuit_from_sections(sec)


def test_requirements_teach_sizing_and_selection_the_compensator(tmp_path):
    """[supply] pump_control = "pressure-compensated": the relief setting defaults to 10 %
    above the supply pressure (a safety valve), the selection checks the relief valve at it,
    and the design simulates a compensated pump holding the supply pressure."""
    import json
    import tomllib

    from typer.testing import CliRunner

    from hydsize.cli import app
    from hydsize.examples import example_text

    runner = CliRunner()
    text = example_text("thesis-as-built").replace(
        '[supply]\n', '[supply]\npump_control = "pressure-compensated"\n', 1)
    req = tmp_path / "req.toml"
    req.write_text(text)
    d = tmp_path / "d.toml"
    r = runner.invoke(app, ["size", str(req), "-o", str(d)])
    assert r.exit_code in (0, 1), r.stderr
    doc = tomllib.loads(d.read_text())
    assert doc["settings"]["relief_cracking_pressure"] == "7700000 Pa"  # 1.1 × 70 bar
    assert doc["simulation"]["pump"]["control"] == "pressure-compensated"
    assert doc["simulation"]["pump"]["compensator_setting"] == "70 bar"
    assert doc["simulation"]["relief_valve"]["cracking_pressure"] == "77 bar"
    r = runner.invoke(app, ["simulate", str(d), "--duration", "1.5 s", "--json"])
    assert r.exit_code in (0, 1), r.stderr
    m = json.loads(r.stdout)["metrics"]
    assert m["relief_flow_max"]["value"] < 1e-9
    assert 69.5e5 < m["system_pressure_max"]["value"] < 73.5e5  # holds 70 bar (+3 bar band)
    # a relief setting inside the margin, or an unknown control, is bad input (exit 2)
    for bad in ('relief_cracking_pressure = "72 bar"\n', 'pump_control = "variable"\n'):
        req.write_text(example_text("thesis-as-built").replace("[supply]\n",
                                                               "[supply]\n" + bad, 1)
                       .replace('[supply]\nrelief', '[supply]\npump_control = '
                                '"pressure-compensated"\nrelief', 1))
        r = runner.invoke(app, ["size", str(req)])
        assert r.exit_code == 2, r.stdout
        assert "supply" in r.stderr or "relief_cracking_pressure" in r.stderr
