"""The assumption ledger (hydsize/assumptions.py; issue 19 item 5).

Evidence: a range of the seal friction that spans the reservoir's rating flips the rating
verdict, reported with the parameter and a flip point that a fresh run on either side of
it confirms (bisection); a pair of assumptions that flips a verdict only together is found by
the adverse combination; a range that moves nothing is robust; bad ranges (excluding the
nominal value, an end the parameter refuses, an unknown key, a choice) are refused naming
the key; every assumed default of the model carries a plausible range with its reason.
"""

from __future__ import annotations

import dataclasses

import pytest

from hydsize.assumptions import COMBINATION, run_ledger
from hydsize.components._param import PlausibleRange
from hydsize.errors import InputError
from hydsize.simulation import VerificationLimits, simulate, step_train, thesis_as_built_parameters
from hydsize.simulation.parameters import (
    SECTIONS,
    ParameterKey,
    _field_meta,
    choice_field,
    default_ranges,
)

KEY = "simulation.reservoir_seals.friction_coefficient"


@pytest.fixture(scope="module")
def params():
    return thesis_as_built_parameters()


@pytest.fixture(scope="module")
def nominal_peak(params) -> float:
    return float(simulate(params, step_train(0.05)).metrics["reservoir_pressure_max"].value)


def _ledger(params, ranges, limit, **kw):
    return run_ledger(params, ranges, step_train(0.05),
                      limits=VerificationLimits(reservoir_pressure_max=limit), jobs=1, **kw)


def test_seal_friction_spanning_the_rating_flips_the_reservoir_verdict(params, nominal_peak):
    """A rating 0.06 bar above the nominal peak (≈ 3.24 bar): the friction coefficient's
    range 0.05 … 0.3 (the seals' plausible range) reaches it; the ledger names the seal
    friction as what decides the reservoir verdict, and where."""
    limit = nominal_peak + 0.06e5
    rng = {ParameterKey("reservoir_seals", "friction_coefficient"):
           PlausibleRange(0.05, 0.3, "test")}
    led = _ledger(params, rng, limit)
    assert not led.robust
    flips = [f for f in led.flips if f.verdict == "reservoir_pressure_rating"]
    assert len(flips) == 1
    f = flips[0]
    assert f.parameter == KEY and f.range == (0.05, 0.3) and f.nominal is True and f.to is False
    assert 0.1 < f.flips_at < 0.3
    # the bisection's bracket is 1/64 of the distance to the end: a run on either side agrees
    half = (0.3 - 0.1) / 2 ** 6
    below = simulate(params.replace(reservoir_seals={"friction_coefficient": f.flips_at - half}),
                     step_train(0.05), limits=VerificationLimits(reservoir_pressure_max=limit))
    above = simulate(params.replace(reservoir_seals={"friction_coefficient": f.flips_at + half}),
                     step_train(0.05), limits=VerificationLimits(reservoir_pressure_max=limit))
    chk = {r: next(c.passed for c in x.checks if c.name == "reservoir_pressure_rating")
           for r, x in (("below", below), ("above", above))}
    assert chk == {"below": True, "above": False}
    # every other verdict holds across the range
    verdicts = led.verdicts()
    assert verdicts["reservoir_pressure_rating"]["robust"] is False
    assert verdicts["settling_time"]["robust"] is True
    doc = led.to_json()
    assert doc["robust"] is False
    assert doc["flips"][0].keys() >= {"verdict", "parameter", "range", "flips_at"}
    assert doc["flips"][0]["parameter"] == KEY


def test_two_assumptions_that_flip_a_verdict_only_together(params, nominal_peak):
    """Friction coefficient 0.1 … 0.15 and breakaway ratio 1 … 1.5: each alone raises the
    peak by less than the margin left to a rating set between them and their combination
    (regression values: +0.034 bar, +0.011 bar, together +0.046 bar), so only the adverse
    combination flips it."""
    limit = nominal_peak + 0.040e5
    rng = {ParameterKey("reservoir_seals", "friction_coefficient"):
           PlausibleRange(0.1, 0.15, "test"),
           ParameterKey("reservoir_seals", "breakaway_ratio"): PlausibleRange(1.0, 1.5, "test")}
    led = _ledger(params, rng, limit, bisection_steps=0)
    flips = [f for f in led.flips if f.verdict == "reservoir_pressure_rating"]
    assert [f.parameter for f in flips] == [COMBINATION]
    assert flips[0].flips_at is None and "friction_coefficient = 0.15" in flips[0].note
    assert "breakaway_ratio = 1.5" in flips[0].note


def test_a_range_that_moves_nothing_is_robust(params):
    rng = {ParameterKey("reservoir", "initial_fill"): PlausibleRange(0.45, 0.55, "test")}
    led = _ledger(params, rng, 10e5)
    assert led.robust and led.to_json()["flips"] == []
    assert led.runs == 3  # nominal and both ends; no combination of a single assumption
    assert all(v["robust"] for v in led.verdicts().values())


def test_no_assumption_runs_nothing(params):
    led = run_ledger(params, {}, step_train(0.05))
    assert led.nominal is None and led.runs == 0 and led.robust
    assert led.to_json()["assumptions"] == []


@pytest.mark.parametrize("name, low, high, what", [
    ("reservoir_seals.friction_coefficient", 0.2, 0.3, "excludes the nominal"),
    ("reservoir_seals.friction_coefficient", -0.1, 0.3, "not a valid value"),
    ("accumulator.charging_temperature", -10.0, 300.0, "not a valid value"),
    ("relief_valve.area_law", 0.0, 1.0, "a choice has no range"),
])
def test_bad_ranges_are_refused_naming_the_key(params, name, low, high, what):
    ranges = {ParameterKey.parse(name): PlausibleRange(low, high, "x")}
    with pytest.raises(InputError, match=what) as exc:
        run_ledger(params, ranges, step_train(0.05))
    assert exc.value.key == f"assumptions.{name}"


@pytest.mark.parametrize("name, key, what", [
    ("reservoirs.stroke", "simulation.reservoirs", "unknown simulation section"),
    ("reservoir.strokes", "simulation.reservoir.strokes", "unknown parameter"),
])
def test_an_unknown_parameter_cannot_be_given_a_range(name, key, what):
    """The typed key refuses it where it is made (a design file's [assumptions] names its
    own key: tests/test_cli_verdicts.py)."""
    with pytest.raises(InputError, match=what) as exc:
        ParameterKey.parse(name)
    assert exc.value.key == key


#: Defaults that are not a physical assumption: regularisations and numerical choices,
#: each shown by a test not to move the verdicts (docs/simulation.md §2, §5).
NOT_ASSUMPTIONS = {
    ("reservoir", "damping_ratio"): "numerical damping of the oil-column mode (< 1 % on "
                                    "every verdict metric, tests/test_simulation_physics.py)",
    ("cylinder", "friction_blend_velocity"): "regularisation of the polynomial friction",
    ("cylinder", "friction_model"): "a model option (viscous, or the thesis's polynomial)",
    ("reservoir_seals", "stribeck_velocity"): None,  # carries a range: checked below
    ("lines", "suction_line_roughness"): "Moody's drawn-tubing roughness (a datum)",
    ("load", "altitude"): "the requirements' environment",
}


def test_every_assumed_default_carries_a_plausible_range():
    """Issue 19 item 5: every parameter whose default is an assumption or an estimate (its
    source says so) carries a plausible range that contains the default, with its reason;
    the numerics section (regularisations) and the choices (model options) aside."""
    words = ("ASSUM", "ESTIMAT", "hydsize choice", "hydsize assumption")
    missing = []
    for sec, cls in SECTIONS.items():
        if sec == "numerics":
            continue
        for f in dataclasses.fields(cls):
            if f.default is dataclasses.MISSING or choice_field(sec, f.name) is not None:
                continue
            md = _field_meta(sec, f)
            rng = md.get("plausible")
            if rng is not None:
                assert rng.contains(float(f.default)), (sec, f.name)
                assert rng.reason.strip()
                continue
            if any(w.lower() in md.get("source", "").lower() for w in words) \
                    and not NOT_ASSUMPTIONS.get((sec, f.name)):
                missing.append(f"{sec}.{f.name}")
    assert not missing, missing


def test_default_ranges_of_the_thesis_circuit(params):
    """The ranges a circuit built without a design carries: its assumed defaults (the seals'
    among them), not its catalogue or requirement values."""
    rng = default_ranges(params)
    assert {k.field for k in rng if k.section == "reservoir_seals"} >= {
        "friction_coefficient", "contact_width", "squeeze_stress", "presliding_displacement"}
    assert ParameterKey("reservoir", "piston_mass") not in rng  # set by the design
    assert ParameterKey("servo_valve", "leakage_reference_viscosity") in rng
