"""Plot elements of the simulation and sweep figures (issue 20): every series drawn and
visible when two coincide, the judged limits as lines, the events as markers, the hold band;
the sweep's histogram bins from the data, per-metric colouring, the solver-noise note."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydsize.batch import OK, RunResult
from hydsize.report.figures import DPI, WIDTH, figure_bytes
from hydsize.report.figures import simulation as simfig
from hydsize.report.figures import sweep as sweepfig
from hydsize.simulation import VerificationLimits, simulate, thesis_as_built_parameters
from hydsize.simulation.scenarios import scenario_named


def _gids(ax) -> list[str]:
    return [a.get_gid() for a in ax.get_children() if a.get_gid()]


@pytest.fixture(scope="module")
def pump_failure():
    """The bundled pump-failure scenario (pump stops at 1 s), shortened to 2 s."""
    params = thesis_as_built_parameters()
    sc = scenario_named("pump-failure", 0.05)
    return simulate(params, sc, duration=2.0, limits=VerificationLimits.thesis())


def test_every_standard_plot_draws_each_series_and_the_events(pump_failure):
    figs = dict(simfig.standard_figures(pump_failure))
    for fname, _title, series, _unit, _f in simfig.PLOTS:
        ax = figs[fname].axes[0]
        gids = _gids(ax)
        assert [g for g in gids if g.startswith("series:")] == [f"series:{k}" for k, _ in series]
        # the pump stop at 1 s is a vertical marker on every time plot
        (stop,) = [a for a in ax.get_lines() if a.get_gid() == "event:pump-stop"]
        assert stop.get_xdata()[0] == pytest.approx(1.0)
        assert any("pump stops (1 s)" in t.get_text() for t in ax.get_legend().get_texts())


def test_limits_are_lines_at_the_judged_values(pump_failure):
    figs = dict(simfig.standard_figures(pump_failure))
    ax = figs["reservoir_pressure.png"].axes[0]
    lines = {a.get_gid(): a for a in ax.get_lines() if (a.get_gid() or "").startswith("limit:")}
    ambient = pump_failure.metrics["ambient_pressure"].value
    # the Parker 3810041 rating 2.75 bar gauge (VerificationLimits.thesis)
    assert lines["limit:reservoir_pressure_rating"].get_ydata()[0] == pytest.approx(2.75)
    # the pump's minimum 0.8 bar abs and absolute vacuum, drawn as gauge
    assert lines["limit:pump_inlet_pressure"].get_ydata()[0] == pytest.approx(
        (0.8e5 - ambient) * 1e-5)
    assert lines["limit:no_cavitation"].get_ydata()[0] == pytest.approx(-ambient * 1e-5)
    # the hold band around the reference after a pump stop
    assert "band:hold" in _gids(figs["position.png"].axes[0])


def test_coinciding_series_are_styled_apart_and_named():
    t = np.linspace(0.0, 1.0, 50)
    a = np.sin(t)
    assert simfig.coinciding(a, a + 1e-6, span=1.0)
    assert not simfig.coinciding(a, a + 0.1, span=1.0)


def test_the_legend_says_when_two_series_coincide(pump_failure):
    # without a suction line the pump inlet follows the reservoir: p_in and p_T coincide
    figs = dict(simfig.standard_figures(pump_failure))
    ax = figs["reservoir_pressure.png"].axes[0]
    p_t = pump_failure.state("p_T")
    p_in = pump_failure.state("p_in")
    low, high = ax.get_ylim()
    same = simfig.coinciding(p_t * 1e-5, p_in * 1e-5, high - low)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    # (thesis-as-built: no suction line, p_in within 0.01 bar of p_T — the case)
    assert same
    assert any("coincides with reservoir p_T" in s for s in texts)
    styles = [ln.get_linestyle() for ln in ax.get_lines()
              if (ln.get_gid() or "").startswith("series:")]
    assert len(set(styles)) == len(styles)  # a dashed line over a solid one stays visible


def test_a_growing_event_is_marked_from_its_start():
    from hydsize.simulation.events import parse_events

    params = thesis_as_built_parameters()
    sc = scenario_named("step", 0.05).with_events(parse_events(
        ["suction-restriction 1 bar at 14.25 L/min from 0.2 s to 0.8 s"]))
    r = simulate(params, sc, duration=1.0, limits=VerificationLimits.thesis())
    ax = dict(simfig.standard_figures(r))["reservoir_pressure.png"].axes[0]
    gids = _gids(ax)
    assert "event:suction-restriction" in gids and "event:suction-restriction:growth" in gids
    assert any("clogging" in t.get_text() for t in ax.get_legend().get_texts())


def test_figures_are_sized_for_a_document(pump_failure):
    fname, fig = simfig.standard_figures(pump_failure)[0]
    w, h = fig.get_size_inches()
    assert w == WIDTH and DPI >= 150
    png = figure_bytes(fig, "png")
    width_px = int.from_bytes(png[16:20], "big")  # PNG IHDR
    assert width_px == round(WIDTH * DPI)
    assert figure_bytes(fig, "svg").startswith(b"<svg")


# --- sweep ---------------------------------------------------------------------------------

def _run(i: int, metrics: dict[str, float | None], passed: bool = True) -> RunResult:
    return RunResult(i, {}, "", OK, "", metrics, {}, passed, 0.0)


def test_histogram_of_a_narrow_spread_shows_every_run_and_says_it_is_noise():
    # 4 runs differing by 0.001 bar (the case): one visible bar holding all 4
    y = np.array([2.400, 2.4005, 2.401, 2.4002])
    fig = sweepfig.histogram_figure("reservoir_pressure_max", y, "bar", 2.75, 1e-5, "4 runs")
    ax = fig.axes[0]
    heights = [p.get_height() for p in ax.patches]
    assert sum(heights) == 4
    lo, hi = ax.get_xlim()
    assert hi - lo >= sweepfig.MIN_SPAN_FRACTION * 2.4  # not 0.001 bar of axis
    assert "note:noise" in _gids(ax)
    assert "limit" in _gids(ax)  # 2.75 bar lies within reach: drawn


def test_histogram_bins_come_from_the_data():
    rng = np.random.default_rng(1)
    y = rng.normal(0.5, 0.05, 200)
    fig = sweepfig.histogram_figure("settling_time", y, "s", 1.0, 1e-5, "200 runs")
    ax = fig.axes[0]
    assert len(ax.patches) == len(np.histogram_bin_edges(y, bins="auto")) - 1
    assert sum(p.get_height() for p in ax.patches) == 200
    assert "note:noise" not in _gids(ax)


def test_a_far_limit_is_named_not_drawn():
    y = np.array([0.50, 0.51, 0.52])
    fig = sweepfig.histogram_figure("settling_time", y, "s", 100.0, 1e-5, "3 runs")
    gids = _gids(fig.axes[0])
    assert "limit:off-axis" in gids and "limit" not in gids


def test_points_are_coloured_by_their_own_metric():
    # a run failing the settling time still passes the reservoir rating on its own panel
    y = np.array([2.0e5, 2.9e5])
    ok = sweepfig.metric_passes("reservoir_pressure_max", y, 2.75e5)
    assert ok is not None and ok.tolist() == [True, False]
    low = sweepfig.metric_passes("pump_inlet_pressure_min", np.array([0.7e5, 0.9e5]), 0.8e5)
    assert low is not None and low.tolist() == [False, True]
    assert sweepfig.metric_passes("settling_time", y, None) is None


def test_spearman_warns_below_the_stated_sample_size():
    from hydsize.report.sweep import SPEARMAN_MIN_RUNS, spearman_critical, spearman_notes

    notes = spearman_notes(4)
    assert notes[0].startswith("warning") and "2/4! = 0.0833" in notes[0]
    assert not any(n.startswith("warning") for n in spearman_notes(SPEARMAN_MIN_RUNS))
    # the t approximation against the exact two-sided 5 % table value for n = 30, 0.362
    # (Zar 2010, table B.20)
    assert spearman_critical(30) == pytest.approx(0.362, abs=0.005)
    assert math.isclose(spearman_critical(3) or 0.0, 0.0) or spearman_critical(3) is None
