"""Model options of issue 8 item 6: pump ripple (docs/model.md §2 item 5) and the oil's
compressibility inside the accumulator (3.15).  Each keeps the fluid-volume balance and
reduces to the default model when off."""

from __future__ import annotations

import numpy as np
import pytest

from hydsize.components.accumulator import gas_pressure, gas_stiffness
from hydsize.simulation import model, run, simulate, step_train, thesis_as_built_parameters
from hydsize.simulation import states as S


@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


@pytest.fixture(scope="module")
def base(params):
    return simulate(params, step_train(0.05), duration=4.0)


def _eval(p, y=None):
    sc = step_train(0.05)
    arr = run.ScenarioArrays(sc, 10.0, None)
    q = model.pack_parameters(p, startup=False, load_force=p.load.external_force)
    if y is None:
        y = run.equilibrium_state(p, q, arr, 0.0, p.load.external_force)
    d, s = np.zeros(S.N_STATES), np.zeros(S.N_SIGNALS)
    return y, q, arr, d, s


def test_ripple_follows_the_thesis_capacitance(params):
    """(3.19)–(3.21): dp_out/dt = β/(V_P0 (1 − 0.95 sin 2πn t)) (…) — the same net flow at a
    quarter revolution changes p_out 20× faster than at t = 0 (1/(1 − 0.95))."""
    p = params.replace(pump={"ripple": "thesis"})
    y, q, arr, d, s = _eval(p)
    y = y.copy()
    y[S.P_OUT] += 1e5  # any state with a net flow out of the delivery chamber
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    rate0 = d[S.P_OUT]
    t_quarter = 0.25 / p.pump.speed
    model.evaluate(t_quarter, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    assert d[S.P_OUT] == pytest.approx(rate0 / (1.0 - 0.95), rel=1e-9)


def test_ripple_run_conserves_fluid_and_shows_the_shaft_frequency(params):
    # the ripple moves p_out by about 160 Pa peak to peak, 2e-5 of it: below what the default
    # rtol 1e-5 resolves, so both runs at 1e-6 (docs/simulation.md, pump ripple)
    base = simulate(params, step_train(0.05), duration=4.0, rtol=1e-6)
    r = simulate(params.replace(pump={"ripple": "thesis"}), step_train(0.05), duration=4.0,
                 rtol=1e-6)
    assert r.metrics["volume_balance_residual"].value < 1e-6
    # what the ripple changes in the delivery pressure oscillates at the shaft frequency
    # n = 25 Hz (a capacitance change alters ṗ only where a net flow charges the chamber)
    t = np.linspace(2.0, 3.92, 8192)
    diff = (np.interp(t, r.time, r.state("p_out"))
            - np.interp(t, base.time, base.state("p_out")))
    spec = np.abs(np.fft.rfft((diff - diff.mean()) * np.hanning(t.size)))
    f = np.fft.rfftfreq(t.size, t[1] - t[0])
    band = f > 5.0
    assert f[band][np.argmax(spec[band])] == pytest.approx(25.0, abs=1.0)
    # the mean operating point is that of the default model (capacitance only: no net flow)
    for key in ("system_pressure_mean", "reservoir_pressure_mean"):
        assert r.metrics[key].value == pytest.approx(base.metrics[key].value, rel=0.01)


def test_accumulator_oil_compressibility_eq_3_15(params):
    p = params.replace(accumulator={"oil_compressibility": "on"})
    y, q, arr, d, s = _eval(p)
    y = y.copy()
    y[S.P_S] += 2e5  # the accumulator fills
    model.evaluate(0.0, 0.0, y, q, arr.rt, arr.rx, arr.kind, arr.lt, arr.lf, d, s)
    a = p.accumulator
    amb = p.load.ambient_pressure
    pg = gas_pressure(y[S.V_ACC], a.gas_volume, q[S.K_ACC_P0], q[S.K_ACC_VGREF], 1.4, amb)
    assert pg == pytest.approx(s[S.S_P_GAS], rel=1e-12)
    kg = gas_stiffness(y[S.V_ACC], a.gas_volume, pg, 1.4, amb)
    # hand form: k_g = γ p_abs / V_g, dV/dt = q / (1 + V k_g / β)
    assert kg == pytest.approx(1.4 * (pg + amb) / (a.gas_volume - y[S.V_ACC]), rel=1e-12)
    expect = s[S.S_Q_ACC] / (1.0 + y[S.V_ACC] * kg / p.fluid.bulk_modulus)
    assert d[S.V_ACC] == pytest.approx(expect, rel=1e-12)
    assert 0.99 < d[S.V_ACC] / s[S.S_Q_ACC] < 1.0  # a fraction of a percent at 75 bar


def test_accumulator_compressibility_run(params, base):
    r = simulate(params.replace(accumulator={"oil_compressibility": "on"}), step_train(0.05),
                 duration=4.0)
    assert r.metrics["volume_balance_residual"].value < 1e-6
    assert r.metrics["settling_time"].value == pytest.approx(
        base.metrics["settling_time"].value, rel=0.01)
