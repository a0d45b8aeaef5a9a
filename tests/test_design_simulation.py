"""The whole chain on the bundled examples: requirements → parts → simulation parameters →
simulation.  Physics expectations, not reference values: no source simulates hydsize's own
selection."""

from __future__ import annotations

import tomllib

import pytest

from hydsize.catalog import load_catalog
from hydsize.design import verification_limits
from hydsize.examples import example_text
from hydsize.io.requirements_file import parse_requirements
from hydsize.search.build import build_design
from hydsize.simulation import simulate, step_train


def _run(example: str, extra: str = ""):  # type: ignore[no-untyped-def]
    raw = tomllib.loads(example_text(example) + extra)
    req = parse_requirements(raw)
    built = build_design(req, raw, example, load_catalog())
    res = simulate(built.assembled.require_circuit(), step_train(req.max_step),
                   limits=verification_limits(req, built.parts))
    return built, res


FIVE_GPM = '\n[selection]\nservo_valve = "moog-760-5gpm"\n'


@pytest.fixture(scope="module")
def runs():  # type: ignore[no-untyped-def]
    # the thesis's requirements with the 5 gpm valve of its Table 4.3 (the selection's own
    # choice is the G772 19 L/min, whose K_v is as close: test_selection_thesis.py)
    return {"thesis": _run("thesis", FIVE_GPM), "thesis-as-built": _run("thesis-as-built")}


def test_smaller_valve_settles_slower_at_the_same_gain(runs) -> None:  # type: ignore[no-untyped-def]
    """With the thesis's gain rule K_P = U_nom/x_st in both designs, the loop gain of a
    valve-controlled cylinder is K_P·(Q_n/U_nom)·√(Δp/Δp_n)/A: halving Q_n (10 → 5 gpm)
    halves it, so the exponential tail of the step response lasts about twice as long.
    The settling times must order accordingly (a ratio between 1.3 and 2.5)."""
    t5 = runs["thesis"][1].metrics["settling_time"].value
    t10 = runs["thesis-as-built"][1].metrics["settling_time"].value
    assert runs["thesis"][0].parts["servo_valve"].id == "moog-760-5gpm"
    assert runs["thesis-as-built"][0].parts["servo_valve"].id == "moog-760c262a"
    assert 1.3 < t5 / t10 < 2.5


def test_reservoir_follows_the_area_ratio_in_both_designs(runs) -> None:  # type: ignore[no-untyped-def]
    """(3.38): the mean reservoir pressure is p_S·A_S/A_T of the simulated p_S to within the
    bootstrap seals' breakaway band F_S/A_T (the piston sticks anywhere inside it), the seals
    each at its own (peak) pressure."""
    from hydsize.components.reservoir import seal_coulomb_force

    for built, res in runs.values():
        m = res.metrics
        r, se = res.parameters.reservoir, res.parameters.reservoir_seals
        assert built.parts["reservoir"].id == "parker-3810041"
        f_s = se.breakaway_ratio * seal_coulomb_force(se, r, m["system_pressure_max"].value,
                                                      m["reservoir_pressure_max"].value)
        assert abs(m["reservoir_pressure_mean"].value - m["reservoir_pressure_static"].value) \
            < f_s / r.low_pressure_area


def test_estimated_values_are_marked(runs) -> None:  # type: ignore[no-untyped-def]
    """The 5 gpm valve's dynamics are not in any source: the design marks them ESTIMATED,
    by the series rule (the 760C262A's 87.3 Hz), with a plausible range around it."""
    built = runs["thesis"][0]
    prov = built.assembled.provenance["servo_valve"]
    assert prov["natural_frequency"].startswith(
        "ESTIMATED (natural_frequency_from_series) for part moog-760-5gpm")
    assert built.assembled.estimated["servo_valve"]["natural_frequency"] == \
        "natural_frequency_from_series"
    rng = built.assembled.ranges["servo_valve"]["natural_frequency"]
    assert (rng.low, rng.high) == pytest.approx((87.3 / 2, 87.3 * 2))
    assert built.assembled.sections["servo_valve"]["natural_frequency"] == pytest.approx(87.3)
    prov = runs["thesis-as-built"][0].assembled.provenance["servo_valve"]
    assert prov["natural_frequency"].startswith("part moog-760c262a")


def test_controller_gain_from_the_requirements(runs) -> None:  # type: ignore[no-untyped-def]
    """[controller] proportional_gain reaches the simulation.  Doubling K_P restores the loop
    gain the 5 gpm valve halved (see above), so it settles faster; that it then meets the
    1 s requirement (≈0.75 s) is hydsize's own regression result, not a source value."""
    built, res = _run("thesis", FIVE_GPM + '\n[controller]\nproportional_gain = "400 V/m"\n')
    assert built.assembled.sections["controller"]["proportional_gain"] == pytest.approx(400.0)
    assert built.assembled.provenance["controller"]["proportional_gain"].startswith("requirements")
    t_fast = res.metrics["settling_time"].value
    t_thesis = runs["thesis"][1].metrics["settling_time"].value
    assert t_fast < t_thesis
    assert t_fast < 1.0
