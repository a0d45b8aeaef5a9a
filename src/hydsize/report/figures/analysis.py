"""Figures of a linear analysis: closed-loop and open-loop Bode plots, step comparison.

Each function returns a :class:`matplotlib.figure.Figure`
(:func:`hydsize.report.figures.figure_bytes` renders it to PNG or SVG).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hydsize.analysis.analyze import AnalysisResult


def _figure(rows: int, height: float) -> tuple[Any, Any]:
    from hydsize.report.figures import WIDTH, new_figure

    fig = new_figure((WIDTH, height))
    axes = fig.subplots(rows, 1, sharex=rows > 1)
    return fig, axes


def _band(r: AnalysisResult) -> np.ndarray:
    """Plotted frequencies: 0.01 ω_n … 10 × the cylinder mode (or 10⁴ rad/s)."""
    cyl = r.cylinder_mode
    hi = 10.0 * (cyl.frequency if cyl else 1e3)
    lo = 0.01 * r.omega_n
    return (r.omega >= lo) & (r.omega <= hi)


def bode_figure(r: AnalysisResult) -> Any:
    """Closed loop x_ref → x_c: magnitude [dB] and phase [°] against ω [rad/s]."""
    fig, (ax1, ax2) = _figure(2, 6.0)
    m = _band(r)
    w = r.omega[m]
    t = r.closed_loop[m]
    ax1.semilogx(w, 20 * np.log10(np.abs(t) / abs(r.dc_gain)), lw=1.2, label="|T| closed loop")
    ax1.axhline(-3.0, color="0.5", ls=":", lw=1, label="−3 dB")
    ax1.axvline(r.omega_n, color="C2", ls="--", lw=1, label=f"ω_n = {r.omega_n:.3g} rad/s (4.1)")
    if math.isfinite(r.bandwidth):
        ax1.axvline(r.bandwidth, color="C3", ls="-.", lw=1,
                    label=f"bandwidth {r.bandwidth:.3g} rad/s")
    ax1.set_ylabel("magnitude [dB]")
    ax1.set_title("Closed loop: position reference → cylinder position")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(loc="lower left", fontsize=8)
    ax2.semilogx(w, np.degrees(np.unwrap(np.angle(t))), lw=1.2)
    ax2.set_ylabel("phase [°]")
    ax2.set_xlabel("ω [rad/s]")
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    return fig


def loop_figure(r: AnalysisResult) -> Any:
    """Loop opened at the controller output: |L| [dB] and ∠L [°], crossovers marked."""
    fig, (ax1, ax2) = _figure(2, 6.0)
    m = _band(r)
    w = r.omega[m]
    lo = r.loop[m]
    mg = r.margins
    ax1.semilogx(w, 20 * np.log10(np.abs(lo)), lw=1.2, color="C1")
    ax1.axhline(0.0, color="0.5", ls=":", lw=1)
    ax1.set_ylabel("|L| [dB]")
    ax1.set_title(f"Open loop at the controller output: GM {mg.gain_margin_db:.3g} dB, "
                  f"PM {mg.phase_margin_deg:.3g}°")
    ax1.grid(True, which="both", alpha=0.3)
    ax2.semilogx(w, np.degrees(np.unwrap(np.angle(lo))), lw=1.2, color="C1")
    ax2.axhline(-180.0, color="0.5", ls=":", lw=1)
    for x, lab, col in ((mg.gain_crossover, "gain crossover ω_gc", "C3"),
                        (mg.phase_crossover, "phase crossover ω_pc", "C4")):
        if math.isfinite(x):
            ax1.axvline(x, color=col, ls="--", lw=0.8, label=f"{lab} {x:.3g} rad/s")
            ax2.axvline(x, color=col, ls="--", lw=0.8)
    ax1.legend(loc="lower left", fontsize=8)
    ax2.set_ylabel("∠L [°]")
    ax2.set_xlabel("ω [rad/s]")
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    return fig


def step_figure(r: AnalysisResult) -> Any:
    """Step of the linear model beside the nonlinear simulation of the same step [mm]."""
    fig, ax = _figure(1, 3.6)
    ax.plot(r.step_time, r.step_linear_response * 1e3, lw=1.4, label="linear model")
    if r.step_nonlinear_time.size:
        ax.plot(r.step_nonlinear_time, r.step_nonlinear_response * 1e3, lw=1.0, ls="--",
                label="nonlinear simulation")
    s = r.step_size * 1e3
    ax.axhspan(0.98 * s, 1.02 * s, color="C2", alpha=0.15, label="±2 % band")
    ax.set_xlabel("time after the step [s]")
    ax.set_ylabel("x_c − x_0 [mm]")
    ax.set_title(f"Step of {s:.4g} mm from the hold equilibrium")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig


#: The figures of ``analyze --out``: file name, figure of an AnalysisResult.
FIGURES = (("bode.png", bode_figure), ("loop.png", loop_figure), ("step.png", step_figure))
