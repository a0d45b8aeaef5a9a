"""Gas accumulator (docs/model.md §3.3; issue 19: absolute charge, one gas law)."""

import math

import pytest

from hydsize.components.accumulator import (
    AccumulatorParameters,
    accumulator_flow,
    delivery_factor,
    fluid_volume_at,
    gas_pressure,
    precharge_at,
    reference_state,
)
from hydsize.errors import ParameterError

AMB = 101325.0
P0_ABS = 6.75e6 + AMB  # the thesis's 67.5 bar gauge charged at sea level


def _acc(**kw):
    # HYDAC SM50P-0.38 (docs/model.md Table 4.6)
    return AccumulatorParameters(gas_volume=3.8e-4, precharge_pressure_abs=P0_ABS,
                                 inlet_diameter=12.7e-3, **kw)


def test_inlet_area_from_diameter():
    # docs/model.md §2 item 3: a 12.7 mm circle is 1.27e-4 m² (not the table's 1.27e-3)
    assert _acc().inlet_area == pytest.approx(1.267e-4, rel=1e-3)


def test_isentrope_through_the_reference_state_in_absolute_pressure():
    a = _acc()
    p_ref, v_ref = P0_ABS, a.gas_volume  # an empty accumulator's: the pre-charge itself
    for v in (0.0, 1e-5, 5e-5, 2e-4):
        pg = gas_pressure(v, a.gas_volume, p_ref, v_ref, 1.4, AMB)
        lhs = (pg + AMB) * (a.gas_volume - v) ** 1.4
        assert lhs == pytest.approx(P0_ABS * a.gas_volume**1.4, rel=1e-12)


def test_isothermal_limit_halves_volume_at_double_absolute_pressure():
    pg = gas_pressure(1.9e-4, 3.8e-4, 1e6 + AMB, 3.8e-4, 1.0, AMB)
    assert pg + AMB == pytest.approx(2 * (1e6 + AMB), rel=1e-12)


def test_slow_charge_is_isothermal_and_the_adiabat_passes_through_it():
    """The one gas law: charged slowly to p (Boyle: p V_g = p_0 V_0), then quick changes on
    the adiabat through that state."""
    a = _acc()
    p = 75e5 + AMB
    p_ref, v_ref = reference_state(P0_ABS, a.gas_volume, p)
    assert p_ref * v_ref == pytest.approx(P0_ABS * a.gas_volume, rel=1e-12)
    v = fluid_volume_at(75e5, a, AMB)
    assert v == pytest.approx(a.gas_volume * (1 - P0_ABS / p), rel=1e-12)
    assert gas_pressure(v, a.gas_volume, p_ref, v_ref, 1.4, AMB) == pytest.approx(75e5)
    assert fluid_volume_at(60e5, a, AMB) == 0.0  # below pre-charge: empty
    assert reference_state(P0_ABS, a.gas_volume, 50e5) == (P0_ABS, a.gas_volume)


def test_precharge_at_minus_40_degc_by_the_gas_law():
    """A sealed charge at constant volume: p T_0 = p_0 T (HYDAC FPU manual §4.1), absolute.
    67.5 bar gauge at 20 °C on the ground = 68.513 bar abs; at −40 °C: 68.513 · 233.15/293.15
    = 54.490 bar abs = 53.477 bar gauge (the issue's "about 54 bar")."""
    a = _acc(gas_temperature=233.15)
    hand = 68.51325e5 * 233.15 / 293.15
    assert a.precharge_at_gas_temperature == pytest.approx(hand, rel=1e-12)
    assert (hand - AMB) / 1e5 == pytest.approx(53.477, abs=1e-3)
    assert precharge_at(P0_ABS, 293.15, 293.15) == P0_ABS


def test_usable_gas_at_altitude_by_the_gas_law():
    """At 10 000 m (ISA 26 436 Pa) the absolute charge is unchanged, so the gauge pre-charge
    rises to 68.51325 − 0.26436 = 68.249 bar: the band from the 70 bar relief down to it is
    1.751 bar instead of the 2.5 bar a gauge pre-charge would give, 30 % less gas delivered
    (hand calculation with the one law, isothermal charge to 75 bar, adiabatic discharge)."""
    amb = 26436.0
    low = delivery_factor(P0_ABS, 75e5 + amb, 70e5 + amb, 0.0, 1.4)
    wrong = delivery_factor(6.75e6 + amb, 75e5 + amb, 70e5 + amb, 0.0, 1.4)
    assert (P0_ABS - amb) / 1e5 == pytest.approx(68.249, abs=1e-3)
    assert 1.0 - low / wrong == pytest.approx(0.30, abs=0.01)
    # the factor itself by hand: (p_0/p_1) [(p_1/p_0)^{1/γ} − (p_1/p_high)^{1/γ}]
    p1, ph = 75e5 + amb, 70e5 + amb
    assert low == pytest.approx((P0_ABS / p1) * ((p1 / P0_ABS) ** (1 / 1.4)
                                                 - (p1 / ph) ** (1 / 1.4)), rel=1e-12)


def test_empty_accumulator_passes_no_outflow_but_fills():
    assert accumulator_flow(-1e-4, 0.0, 1e-7) == 0.0
    assert accumulator_flow(-1e-4, -1e-9, 1e-7) == 0.0
    assert accumulator_flow(-1e-4, 1e-6, 1e-7) == -1e-4
    assert accumulator_flow(2e-4, 0.0, 1e-7) == 2e-4


def test_bad_values():
    with pytest.raises(ParameterError, match="gas_volume = 0"):
        AccumulatorParameters(gas_volume=0.0, precharge_pressure_abs=6e6, inlet_diameter=0.01)
    with pytest.raises(ParameterError, match="polytropic_exponent"):
        AccumulatorParameters(gas_volume=1e-4, precharge_pressure_abs=6e6, inlet_diameter=0.01,
                              polytropic_exponent=2.0)
    with pytest.raises(ParameterError, match="charging_temperature = -10 K") as exc:
        _acc(charging_temperature=-10.0)
    assert exc.value.field == "charging_temperature"
    assert math.isfinite(_acc().inlet_area)
