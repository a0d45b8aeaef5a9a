"""One range rule per kind of value (hydsize.ranges, issue 21): `simulate`'s option ranges
hold for the API, envelope corners and verify scenarios too, each message naming where the
value came from (docs/cli.md §3)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

import hydsize
from hydsize.cli import app
from hydsize.errors import InputError
from hydsize.ranges import ALTITUDE, DURATION, LOAD_FORCE, RTOL, Range
from hydsize.simulation import step_train, thesis_as_built_parameters
from hydsize.simulation.scenarios import LINEAR, Scenario

runner = CliRunner()


def test_a_range_says_what_where_and_why() -> None:
    r = Range("thing", "m", 0.0, 2.0, low_open=True, reason="a reason")
    assert r.check(None) is None and r.check(2.0) == 2.0
    for bad in (0.0, 2.5, math.nan, math.inf):
        assert not r.contains(bad)
    with pytest.raises(InputError) as info:
        r.check(3.0, file="f.toml", key="k", shown="3 m")
    assert str(info.value) == ("f.toml › k: out of range (thing); got '3 m'; expected above 0 m "
                               "and at most 2 m (a reason; docs/cli.md §3)")


def test_the_documented_numbers() -> None:
    """docs/cli.md §3 and README state these bounds."""
    assert (RTOL.low, RTOL.high) == (1e-10, 1e-2)
    assert (DURATION.low, DURATION.high, DURATION.low_open) == (0.0, 3600.0, True)
    assert (LOAD_FORCE.low, LOAD_FORCE.high) == (0.0, 1e8)
    assert (ALTITUDE.low, ALTITUDE.high) == (-500.0, 20_000.0)


def test_altitude_rule_is_the_isa_range_of_the_atmosphere() -> None:
    from hydsize.atmosphere import ambient_pressure
    from hydsize.errors import ParameterError

    ambient_pressure(ALTITUDE.low)
    ambient_pressure(ALTITUDE.high)
    with pytest.raises(ParameterError):
        ambient_pressure(ALTITUDE.high + 1.0)


@pytest.fixture(scope="module")
def design() -> hydsize.Design:
    return hydsize.size(hydsize.example("thesis-as-built"))


@pytest.mark.parametrize("kwargs, needle", [
    ({"duration": "2 h"}, "duration: out of range (simulated time); got '2 h'"),
    ({"rtol": 0.5}, "rtol: out of range (solver relative tolerance)"),
    ({"load": "-5 kN"}, "load: out of range (external load); got '-5 kN'"),
])
def test_the_api_takes_simulates_ranges(design: hydsize.Design, kwargs: dict,
                                        needle: str) -> None:
    with pytest.raises(InputError) as info:
        design.simulate("step", **kwargs)
    assert needle in str(info.value)


def test_envelope_corners_and_options_take_the_same_ranges() -> None:
    from hydsize.envelope import Corner, envelope_runs

    p, sc = thesis_as_built_parameters(), step_train(0.05)
    assert len(envelope_runs(p, None, [Corner(0.0, None)], sc)) == 1
    with pytest.raises(InputError, match=r"environment\.altitude: out of range \(altitude\)"):
        envelope_runs(p, None, [Corner(25_000.0, None)], sc)
    with pytest.raises(InputError, match=r"duration: out of range"):
        envelope_runs(p, None, [Corner(0.0, None)], sc, duration=1e5)
    with pytest.raises(InputError, match=r"rtol: out of range"):
        envelope_runs(p, None, [Corner(0.0, None)], sc, rtol=0.1)


def test_verify_scenarios_take_the_duration_rule() -> None:
    from hydsize.catalog import load_catalog
    from hydsize.search.verify import verify_designs

    long = Scenario("long.csv", np.array([0.0, 5000.0]), np.array([0.0, 0.01]), None, 5000.0,
                    "test", LINEAR)
    req = hydsize.example("thesis").values
    with pytest.raises(InputError, match=r"--scenario: out of range \(simulated time\); got "
                                         r"'long\.csv: 5000 s'"):
        verify_designs(req, load_catalog(()), extra_scenarios=[long], scenario_key="--scenario")


def test_analyze_position_either_side_of_mid_stroke() -> None:
    """|X| < stroke/2 on both sides (docs/cli.md §3); outside it, refused for that reason."""
    from hydsize.analysis.analyze import check_operating_point

    check_operating_point(0.5, -0.1, None)
    check_operating_point(0.5, -0.1, 0.05)
    with pytest.raises(InputError, match=r"--position: the position is outside the stroke; got "
                                         r"'-300 mm'; expected \|X\| < 250 mm from mid-stroke, "
                                         r"either side"):
        check_operating_point(0.5, -0.3, None, position_key="--position", shown=("-300 mm", None))
    with pytest.raises(InputError, match="the step leaves the stroke.*at most 50 mm"):
        check_operating_point(0.5, -0.2, 0.06)


@pytest.mark.slow
def test_analyze_cli_negative_position(tmp_path) -> None:  # type: ignore[no-untyped-def]
    import json

    r = runner.invoke(app, ["analyze", "--example", "thesis-as-built", "--position", "-100 mm",
                            "--json"])
    assert r.exit_code in (0, 1), r.output
    assert json.loads(r.stdout)["equilibrium"]["reference_position"] == pytest.approx(-0.1)
    r = runner.invoke(app, ["analyze", "--example", "thesis-as-built", "--position", "-300 mm"])
    assert r.exit_code == 2 and "outside the stroke" in r.stderr
    assert "must not be negative" not in r.stderr


def test_bare_fluid_temperature_is_refused() -> None:
    from hydsize.units import parse_temperature

    assert parse_temperature("-40 degC") == pytest.approx(233.15)
    assert parse_temperature("300 K") == 300.0
    with pytest.raises(InputError, match=r"--fluid-temperature: a temperature without its scale; "
                                         r"got '300'; expected a value with its scale, e\.g\. "
                                         r"\"300 K\", \"300 degC\" or \"300 degF\""):
        parse_temperature("300", key="--fluid-temperature")
    r = runner.invoke(app, ["simulate", "--example", "thesis-as-built", "--fluid-temperature",
                            "300"])
    assert r.exit_code == 2 and "a temperature without its scale" in r.stderr
