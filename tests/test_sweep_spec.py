"""Sweep spec files and the --vary short form (docs/sweep.md §1): every form into SI, every
bad input one InputError naming the file and the key."""

from __future__ import annotations

import math

import pytest

from hydsize.errors import InputError
from hydsize.sweep.spec import (
    FACTOR,
    RANGE,
    TOLERANCE,
    VALUES,
    SweepSpec,
    check_plan,
    merge_vary,
    parse_spec,
    parse_vary_option,
)

F = "spec.toml"
BETA = "simulation.fluid.bulk_modulus"


def spec(vary: dict, **sweep: object) -> SweepSpec:
    return parse_spec({"sweep": sweep, "vary": vary}, file=F)


def test_every_form_parses_into_si() -> None:
    s = spec({
        BETA: ["1.0 GPa", "14000 bar"],
        "simulation.load.external_force": {"nominal": "6880 N", "tolerance": "20 %",
                                           "distribution": "normal"},
        "simulation.servo_valve.internal_leakage_coefficient": {"factor": [0.5, 3.0]},
        "simulation.controller.proportional_gain": {"low": "150 V/m", "high": "250 V/m",
                                                    "steps": 3},
        "simulation.servo_valve.damping_ratio": [0.7, "90 %"],
    }, method="lhs", samples=8, seed=4, duration="5 s", initial="startup")
    v = {x.key: x for x in s.vary}
    assert v[BETA].kind == VALUES and v[BETA].values == (1.0e9, 1.4e9)
    tol = v["simulation.load.external_force"]
    assert tol.kind == TOLERANCE and tol.nominal == 6880.0
    assert tol.tolerance == pytest.approx(1376.0) and tol.distribution == "normal"
    fac = v["simulation.servo_valve.internal_leakage_coefficient"]
    assert fac.kind == FACTOR and (fac.low, fac.high) == (0.5, 3.0)
    assert fac.resolve(3.63e-9).kind == RANGE
    assert fac.resolve(3.63e-9).high == pytest.approx(3.0 * 3.63e-9)
    kp = v["simulation.controller.proportional_gain"]
    assert (kp.low, kp.high, kp.steps) == (150.0, 250.0, 3)
    assert v["simulation.servo_valve.damping_ratio"].values == (0.7, 0.9)
    assert (s.method, s.samples, s.seed, s.duration, s.initial) == ("lhs", 8, 4, 5.0, "startup")


def test_absolute_tolerance_in_the_parameters_unit() -> None:
    s = spec({"simulation.load.external_force": {"nominal": "6.88 kN", "tolerance": "500 N"}})
    assert s.vary[0].tolerance == 500.0 and s.vary[0].nominal == 6880.0


@pytest.mark.parametrize("vary, sweep, key, needle", [
    ({"simulation.fluid.bulk_modulu": ["1 GPa"]}, {}, 'vary."simulation.fluid.bulk_modulu"',
     "Did you mean 'simulation.fluid.bulk_modulus'"),
    ({"fluid.bulk_modulus": ["1 GPa"]}, {}, 'vary."fluid.bulk_modulus"',
     "Did you mean 'simulation.fluid.bulk_modulus'"),
    ({BETA: ["1 m"]}, {}, f'vary."{BETA}"[0]', "wrong dimension"),
    ({BETA: ["1.4"]}, {}, f'vary."{BETA}"[0]', "no unit"),
    ({BETA: {"low": "2 GPa", "high": "1 GPa"}}, {}, f'vary."{BETA}"', "low > high"),
    ({BETA: {"low": "1 GPa"}}, {}, f'vary."{BETA}".high', "needs high"),
    ({BETA: {"low": "1 GPa", "high": "2 GPa", "step": 3}}, {}, f'vary."{BETA}".step',
     "Did you mean 'steps'"),
    ({BETA: {"factor": [3.0, 0.5]}}, {}, f'vary."{BETA}".factor', "low > high"),
    ({BETA: {"factor": [0.0, 2.0]}}, {}, f'vary."{BETA}".factor[0]', "positive"),
    ({BETA: {"nominal": "1.4 GPa"}}, {}, f'vary."{BETA}".tolerance', "needs a tolerance"),
    ({BETA: {"nominal": "1.4 GPa", "tolerance": "5 %", "distribution": "gauss"}}, {},
     f'vary."{BETA}".distribution', "unknown value"),
    ({BETA: []}, {}, f'vary."{BETA}"', "empty"),
    ({}, {"samples": 0}, "sweep.samples", "≥ 1"),
    ({}, {"samples": -3}, "sweep.samples", "≥ 1"),
    ({}, {"samples": 2.5}, "sweep.samples", "≥ 1"),
    ({}, {"method": "latin"}, "sweep.method", "unknown value"),
    ({}, {"initial": "cold"}, "sweep.initial", "unknown value"),
    ({}, {"duration": "10 m"}, "sweep.duration", "wrong dimension"),
    ({}, {"seed": -1}, "sweep.seed", "seed"),
    ({}, {"rtol": 2.0}, "sweep.rtol", "rtol"),
    ({}, {"sample": 4}, "sweep.sample", "Did you mean 'samples'"),
])
def test_bad_spec_names_file_and_key(vary: dict, sweep: dict, key: str, needle: str) -> None:
    with pytest.raises(InputError, match=needle) as info:
        spec(vary, **sweep)
    assert f"{F} › {key}" in str(info.value)


def test_unknown_top_level_table() -> None:
    with pytest.raises(InputError, match=r"spec.toml › varry.*Did you mean 'vary'"):
        parse_spec({"varry": {}}, file=F)


def test_plan_needs_what_its_method_needs() -> None:
    with pytest.raises(InputError, match="nothing is varied"):
        check_plan(spec({}))
    with pytest.raises(InputError, match="steps"):
        check_plan(spec({BETA: {"low": "1 GPa", "high": "2 GPa"}}))
    with pytest.raises(InputError, match="needs samples"):
        check_plan(spec({BETA: {"low": "1 GPa", "high": "2 GPa"}}, method="sobol"))
    check_plan(spec({BETA: {"low": "1 GPa", "high": "2 GPa"}}, method="lhs", samples=3))


def test_vary_short_forms() -> None:
    assert parse_vary_option(f"{BETA}=1.0 GPa..1.6 GPa") == (BETA, {"low": "1.0 GPa",
                                                                   "high": "1.6 GPa"})
    assert parse_vary_option(f"{BETA}=1.0 GPa..1.6 GPa:4")[1]["steps"] == 4
    assert parse_vary_option(f"{BETA}=1 GPa, 1.2 GPa") == (BETA, ["1 GPa", "1.2 GPa"])
    assert parse_vary_option(f"{BETA}=x0.5..x3:2")[1] == {"factor": [0.5, 3.0], "steps": 2}
    assert parse_vary_option(f"{BETA}=1.4 GPa+-10 %")[1] == {"nominal": "1.4 GPa",
                                                              "tolerance": "10 %"}
    for bad in (BETA, f"{BETA}=", f"{BETA}=1 GPa..2 GPa:many", f"{BETA}=1 GPa,2 GPa:3"):
        with pytest.raises(InputError, match="^vary: "):
            parse_vary_option(bad)


def test_vary_option_replaces_the_spec_entry() -> None:
    s = merge_vary(spec({BETA: ["1 GPa"]}), [f"{BETA}=1.2 GPa,1.3 GPa",
                                            "simulation.load.external_force=5 kN"])
    assert [v.key for v in s.vary] == [BETA, "simulation.load.external_force"]
    assert s.vary[0].values == (1.2e9, 1.3e9)
    with pytest.raises(InputError, match=r"^vary › vary.*Did you mean"):
        merge_vary(s, ["simulation.fluid.bulk_modulos=1 GPa"])


def test_csv_scenario_is_found_next_to_the_spec() -> None:
    s = parse_spec({"sweep": {"scenario": "profile.csv"}}, file="/data/sweeps/spec.toml")
    assert s.scenario == "/data/sweeps/profile.csv"
    assert parse_spec({"sweep": {"scenario": "aileron"}}, file=F).scenario == "aileron"
    assert math.isnan(spec({BETA: ["1 GPa"]}).vary[0].low)


# --- issue 21: choices, zero factors, ranges, where a message points -------------------------

AREA_LAW = "simulation.relief_valve.area_law"


def test_a_choice_is_varied_by_its_names() -> None:
    s = spec({AREA_LAW: ["seat", "thesis"]})
    v = s.vary[0]
    assert v.kind == VALUES and v.values == (0.0, 1.0) and v.choices == ("seat", "thesis")
    assert v.describe()["names"] == ["seat", "thesis"]
    short = merge_vary(SweepSpec(), [f"{AREA_LAW}=seat,thesis"])
    assert short.vary[0].values == (0.0, 1.0)


@pytest.mark.parametrize("text", [f"{AREA_LAW}=x0.5..x2:2", f"{AREA_LAW}=seat..thesis:2",
                                  f"{AREA_LAW}=0+-20 %"])
def test_a_choice_refuses_arithmetic(text: str) -> None:
    with pytest.raises(InputError, match=r"^vary › vary\.\"simulation\.relief_valve\.area_law\": "
                                         r"a choice is varied over its names") as info:
        merge_vary(SweepSpec(), [text])
    assert 'e.g. ["seat", "thesis"]' in str(info.value)


def test_a_choice_name_misspelt_is_suggested() -> None:
    with pytest.raises(InputError, match=r"\[0\]: not one of the choice's names; got 'seatt'.*"
                                         r"Did you mean 'seat'"):
        spec({AREA_LAW: ["seatt"]})
    with pytest.raises(InputError, match="not one of the choice's names; got 0"):
        spec({AREA_LAW: [0, 1]})  # indices are the file's storage, not what users write


def test_a_factor_of_a_zero_design_value_is_refused() -> None:
    from hydsize.simulation import VerificationLimits, step_train, thesis_as_built_parameters
    from hydsize.sweep import plan_sweep

    base = thesis_as_built_parameters()
    assert base.lines.suction_line_length == 0.0  # the thesis's model: no suction line loss
    s = merge_vary(SweepSpec(), ["simulation.lines.suction_line_length=x0.5..x2:3"])
    with pytest.raises(InputError, match=r"^vary › vary\.\"simulation\.lines\.suction_line_"
                                         r"length\"\.factor: a factor of the design's value, "
                                         r"which is 0.*got 'x0\.5\.\.x2 of 0 m'"):
        plan_sweep(s, base, step_train(0.05), VerificationLimits(), "d.toml")
    ok = merge_vary(SweepSpec(), ["simulation.fluid.bulk_modulus=x0.5..x2:3"])
    plan = plan_sweep(ok, base, step_train(0.05), VerificationLimits(), "d.toml")
    assert list(plan.table[:, 0]) == [0.7e9, pytest.approx(1.75e9), 2.8e9]


@pytest.mark.parametrize("sweep, needle", [
    ({"duration": "1e9 s"}, "sweep.duration: out of range (simulated time); got '1e9 s'; "
                            "expected above 0 s and at most 3600 s"),
    ({"duration": "2 h"}, "sweep.duration: out of range (simulated time); got '2 h'"),
    ({"rtol": 0.5}, "sweep.rtol: out of range (solver relative tolerance); got 0.5; expected "
                    "at least 1e-10 and at most 0.01"),
    ({"rtol": 1e-12}, "sweep.rtol: out of range"),
    ({"rtol": "1e-5"}, "sweep.rtol: not a number"),
])
def test_spec_keys_take_simulates_ranges(sweep: dict, needle: str) -> None:
    """The same rule as `simulate --duration/--rtol` (hydsize.ranges), named by spec and key."""
    with pytest.raises(InputError) as info:
        spec({}, **sweep)
    assert f"{F} › " + needle in str(info.value)


def test_spec_scenario_is_named_against_the_spec_file() -> None:
    from hydsize.sweep import spec_scenario

    s = parse_spec({"sweep": {"scenario": "stepp"}}, file="study.toml")
    with pytest.raises(InputError) as info:
        spec_scenario(s, 0.05)
    msg = str(info.value)
    assert msg.startswith("study.toml › sweep.scenario: unknown scenario; got 'stepp'")
    assert "Did you mean 'step'" in msg and "--scenario" not in msg


def test_a_scenario_longer_than_simulate_allows_needs_a_duration(tmp_path) -> None:
    from hydsize.simulation import VerificationLimits, thesis_as_built_parameters
    from hydsize.simulation.scenarios import load_scenario_csv
    from hydsize.sweep import plan_sweep

    csv = tmp_path / "long.csv"
    csv.write_text("time [s],position [mm]\n0,0\n4000,1\n", encoding="utf-8")
    s = parse_spec({"sweep": {"scenario": "long.csv"}, "vary": {BETA: ["1 GPa"]}},
                   file=str(tmp_path / "spec.toml"))
    with pytest.raises(InputError, match=r"spec\.toml › sweep\.scenario: out of range "
                                         r"\(simulated time\); got 'long\.csv: 4000 s"):
        plan_sweep(s, thesis_as_built_parameters(), load_scenario_csv(csv),
                   VerificationLimits(), "d.toml")


def test_en_dash_range_with_a_step_count_names_the_en_dash() -> None:
    for text in (f"{BETA}=1 GPa\u20131.6 GPa:4", f"{BETA}=1 GPa\u20131.6 GPa"):
        with pytest.raises(InputError, match=r"^vary: the range separator is the character "
                                             r"U\+2013 EN DASH.*expected LOW\.\.HIGH with two "
                                             r"dots, e\.g\. \"1 GPa\.\.1\.6 GPa\""):
            parse_vary_option(text)
    # a hyphen between two quantities, too; but not a minus sign or an exponent
    with pytest.raises(InputError, match="U\\+002D HYPHEN-MINUS"):
        parse_vary_option(f"{BETA}=1 GPa-1.6 GPa:4")
    with pytest.raises(InputError, match="steps apply to a range"):
        parse_vary_option(f"{BETA}=1e-3 GPa:4")  # the exponent's minus is no range
    assert parse_vary_option("simulation.load.external_force=-5 kN..5 kN:3")[1]["low"] == "-5 kN"


def test_a_bare_bound_is_told_the_keys_own_unit() -> None:
    with pytest.raises(InputError) as info:
        merge_vary(SweepSpec(), [f"{BETA}=1e9..2e9:3"])
    msg = str(info.value)
    assert '"1e+09 Pa" (SI) or a value in GPa' in msg and "e+09 bar" not in msg
    with pytest.raises(InputError, match=r'e\.g\. "6880 N"'):
        spec({"simulation.load.external_force": [6880]})  # a TOML number, same hint


def test_an_unquoted_dotted_key_is_the_same_sweep() -> None:
    import tomllib

    quoted = tomllib.loads('[vary]\n"simulation.fluid.bulk_modulus" = {low = "1 GPa", '
                           'high = "2 GPa", steps = 3}\n"simulation.relief_valve.area_law" '
                           '= ["seat", "thesis"]\n')
    dotted = tomllib.loads('[vary]\nsimulation.fluid.bulk_modulus = {low = "1 GPa", '
                           'high = "2 GPa", steps = 3}\nsimulation.relief_valve.area_law '
                           '= ["seat", "thesis"]\n')
    assert "simulation" in dotted["vary"]  # TOML made nested tables of it
    a, b = parse_spec(quoted, file=F), parse_spec(dotted, file=F)
    assert a.describe() == b.describe()
    with pytest.raises(InputError, match=r"vary\.\"simulation\.fluid\.bulk_modulos\".*Did you "
                                         r"mean 'simulation\.fluid\.bulk_modulus'"):
        parse_spec(tomllib.loads('[vary]\nsimulation.fluid.bulk_modulos = ["1 GPa"]\n'), file=F)


def test_sobol_sample_count_not_a_power_of_two_warns() -> None:
    import warnings

    from hydsize.errors import InputWarning

    entry = {BETA: {"low": "1 GPa", "high": "2 GPa"}}
    with pytest.warns(InputWarning, match=r"spec\.toml › sweep\.samples: 12 Sobol' base samples "
                                          r"is not a power of two.*8 or 16"):
        check_plan(spec(entry, method="sobol", samples=12))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_plan(spec(entry, method="sobol", samples=16))
        check_plan(spec(entry, method="lhs", samples=12))  # LHS has no such property


def test_a_spec_that_is_not_utf8_names_the_byte_and_line(tmp_path) -> None:
    from hydsize.io.requirements_file import read_toml

    f = tmp_path / "spec.toml"
    f.write_bytes('[sweep]\nmethod = "grid"\n# Temperatur 40 °C\n'.encode("latin-1"))
    with pytest.raises(InputError, match=r"spec\.toml › line 3: not UTF-8 text: byte 0xb0 at "
                                         r"line 3, column 17"):
        read_toml(f)
