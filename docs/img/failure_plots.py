"""Regenerate the README's failure-case plots and figures (thesis as-built circuit).

    .venv/bin/python docs/img/failure_plots.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from hydsize.report.figures import DPI, WIDTH  # noqa: E402
from hydsize.report.figures.simulation import PLOTS, draw_time_plot  # noqa: E402
from hydsize.simulation import simulate, step_train, thesis_as_built_parameters  # noqa: E402
from hydsize.simulation.result import VerificationLimits  # noqa: E402
from hydsize.simulation.scenarios import bundled_scenario  # noqa: E402

HERE = Path(__file__).parent
X_ST = 0.05
p = thesis_as_built_parameters()
lim = VerificationLimits.thesis()


def show(name, r):
    m = r.metrics
    keys = ("hold_time_after_pump_loss", "accumulator_empty_time", "pump_inlet_pressure_min",
            "pump_inlet_margin_min", "settling_time", "steady_state_error",
            "volume_balance_residual")
    print(name, {k: m[k].value for k in keys}, "passed", r.passed)


# pump failure
r = simulate(p, bundled_scenario("pump-failure", X_ST), limits=lim)
show("pump-failure", r)
# the standard plots' panels: limits as lines, the pump stop marked, the hold band
panels = {f.removesuffix(".png"): (series, unit, factor) for f, _t, series, unit, factor in PLOTS}
fig, ax = plt.subplots(3, 1, sharex=True, figsize=(WIDTH, 7.5))
for a, name in zip(ax, ("position", "system_pressure", "chamber_pressures"), strict=True):
    series, unit, factor = panels[name]
    draw_time_plot(a, r, name, series, unit, factor)
    a.set_xlabel("")
ax[-1].set_xlabel("time [s]")
fig.suptitle("pump-failure: thesis as built, HYDAC SM50P-0.38")
fig.tight_layout()
fig.savefig(HERE / "failure-pump.png", dpi=DPI)

# filter clogging
r = simulate(p, bundled_scenario("filter-clogging", X_ST), limits=lim)
base = simulate(p, step_train(X_ST), limits=lim)
show("filter-clogging", r)
show("nominal", base)
amb = r.metrics["ambient_pressure"].value
fig, ax = plt.subplots(figsize=(WIDTH, 3.5))
ax.plot(base.time, (base.state("p_in") + amb) / 1e5, label="clean filter")
ax.plot(r.time, (r.state("p_in") + amb) / 1e5, label="clogging (0 → 1 bar at 14.25 L/min)")
ax.axhline(lim.pump_inlet_min_abs / 1e5, color="r", lw=0.8, label="0.8 bar abs (A10V(S)O series 31 minimum)")
ax.set_ylabel("pump inlet [bar abs]")
ax.set_xlabel("time [s]")
ax.legend(fontsize=8)
fig.suptitle("filter-clogging: pump-inlet pressure during the step train")
fig.tight_layout()
fig.savefig(HERE / "failure-filter.png", dpi=DPI)

# worn valve
r = simulate(p, bundled_scenario("worn-valve", X_ST), limits=lim)
show("worn-valve", r)
fig, ax = plt.subplots(figsize=(WIDTH, 3.5))
ax.plot(base.time, base.state("x_c") * 1e3, label="new valve")
ax.plot(r.time, r.state("x_c") * 1e3, "--", label="leakage × 3")
ax.plot(base.time, base.signal("x_ref") * 1e3, ":", color="k", label="x_ref")
ax.set_ylabel("position [mm]")
ax.set_xlabel("time [s]")
ax.legend(fontsize=8)
fig.suptitle("worn-valve: step train with the servo valve's leakage tripled")
fig.tight_layout()
fig.savefig(HERE / "failure-valve.png", dpi=DPI)
