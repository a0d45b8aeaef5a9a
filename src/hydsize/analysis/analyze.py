"""Linear analysis of a design: modes, closed-loop bandwidth, margins, step metrics, checks.

:func:`analyze_circuit` linearises the circuit (:mod:`hydsize.analysis.linear`), names its
modes (:mod:`hydsize.analysis.modes`), computes the closed-loop response x_ref → x_c and the
loop opened at the controller output (:mod:`hydsize.analysis.frequency`), compares the linear
step with a nonlinear simulation of the same step, and checks the rules of
:class:`AnalysisCriteria` (docs/analysis.md §5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hydsize.analysis.frequency import (
    Margins,
    bandwidth,
    dc_gain,
    frequency_response,
    stability_margins,
    step_info,
    step_response,
)
from hydsize.analysis.linear import Linearization, linearize
from hydsize.analysis.modes import Mode, compute_modes
from hydsize.checks import Check
from hydsize.errors import InputError, ParameterError, SimulationError
from hydsize.json_safe import json_safe
from hydsize.requirements import Requirements
from hydsize.simulation.parameters import CircuitParameters

#: Frequency grid of the responses and the margin search [rad/s].
OMEGA_MIN = 1e-3
OMEGA_MAX = 1e6
OMEGA_POINTS = 1200
#: Hold after the step in the step comparison [s]: the step train's hold (docs/simulation.md).
STEP_HOLD = 2.0
#: The nonlinear step starts at this time, after a short hold at the equilibrium [s].
STEP_START = 0.1


@dataclass(frozen=True)
class AnalysisCriteria:
    """Rules of the linear-analysis checks (SI; defaults are hydsize's, docs/analysis.md §5).

    gain_margin_min : float
        Smallest gain margin as a ratio [-]; default 10^(6/20) (6 dB, the usual servo rule).
    phase_margin_min : float
        Smallest phase margin [rad]; default 45°.
    bandwidth_ratio_min : float
        Closed-loop −3 dB bandwidth over the ω_n the sizing asked for (4.1), at least [-].
    hydraulic_frequency_ratio : float
        The linearised cylinder hydraulic mode over ω_n, at least [-] (the sizing's
        criterion ``criteria.hydraulic_frequency_ratio``, re-checked with the model's volumes).
    hydraulic_mode_tolerance : float
        Largest relative difference between the sizing's ω_h = √(4βA²/(V_t M)) and the
        linearised cylinder mode [-] (hydsize default 0.2).
    """

    gain_margin_min: float = 10.0 ** (6.0 / 20.0)
    phase_margin_min: float = math.radians(45.0)
    bandwidth_ratio_min: float = 1.0
    hydraulic_frequency_ratio: float = 3.0
    hydraulic_mode_tolerance: float = 0.2

    def __post_init__(self) -> None:
        for name in ("gain_margin_min", "phase_margin_min", "bandwidth_ratio_min",
                     "hydraulic_frequency_ratio", "hydraulic_mode_tolerance"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ParameterError(f"AnalysisCriteria.{name} = {v!r} must be > 0 and finite")


def criteria_from_requirements(req: Requirements) -> AnalysisCriteria:
    """The ``[criteria]`` of a requirements file as analysis rules (docs/requirements.md)."""
    return AnalysisCriteria(
        gain_margin_min=10.0 ** (req.gain_margin_min_db / 20.0),
        phase_margin_min=req.phase_margin_min,
        bandwidth_ratio_min=req.bandwidth_ratio_min,
        hydraulic_frequency_ratio=req.hydraulic_frequency_ratio,
        hydraulic_mode_tolerance=req.hydraulic_mode_tolerance)


@dataclass(frozen=True, eq=False)
class AnalysisResult:
    """Everything ``hydsize analyze`` and the report show (SI)."""

    linearization: Linearization
    modes: list[Mode]
    omega_n: float  #: [rad/s] ω_n the sizing asked for (4.1)
    omega_h_sizing: float | None  #: [rad/s] the sizing's ω_h
    dc_gain: float  #: closed loop, x_c/x_ref at ω → 0 [-]
    bandwidth: float  #: closed-loop −3 dB bandwidth [rad/s]
    margins: Margins
    step_size: float  #: [m]
    step_linear: dict[str, float]
    step_nonlinear: dict[str, float] | None
    nonlinear_message: str
    checks: list[Check]
    omega: np.ndarray  #: frequency grid [rad/s]
    closed_loop: np.ndarray  #: T(jω)
    loop: np.ndarray  #: L(jω)
    step_time: np.ndarray  #: [s]
    step_linear_response: np.ndarray  #: x_c − x_0 [m]
    step_nonlinear_time: np.ndarray = field(default_factory=lambda: np.zeros(0))
    step_nonlinear_response: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def passed(self) -> bool:
        return all(c.passed is not False for c in self.checks)

    @property
    def cylinder_mode(self) -> Mode | None:
        return next((m for m in self.modes if m.name.startswith("cylinder hydraulic")), None)

    def to_json(self) -> dict[str, Any]:
        """The ``hydsize analyze --json`` document (SI; a non-finite number becomes null
        with a note, e.g. an infinite gain margin when the phase never crosses −180°)."""
        return json_safe(self._json())

    def _json(self) -> dict[str, Any]:
        lin = self.linearization
        m = self.margins
        cyl = self.cylinder_mode
        return {
            "equilibrium": {
                "reference_position": lin.reference_position, "load_force": lin.load_force,
                "valve_command": lin.valve_command, "states": dict(lin.equilibrium),
                "kept_states": list(lin.state_names), "dropped_states": list(lin.dropped),
                "jacobian": lin.jacobian.to_json(),
            },
            "modes": [md.to_json() for md in self.modes],
            "state_space": lin.state_space(),
            "omega_n": self.omega_n,
            "dc_gain": self.dc_gain,
            "bandwidth": self.bandwidth,
            "gain_margin": m.gain_margin,
            "gain_margin_db": m.gain_margin_db,
            "phase_margin": m.phase_margin,
            "phase_margin_deg": m.phase_margin_deg,
            "crossover": {"gain": m.gain_crossover, "phase": m.phase_crossover},
            "notes": ([] if math.isfinite(m.gain_margin) else
                      ["gain_margin is infinite (null): the phase never crosses −180°"])
            + ([] if math.isfinite(m.phase_margin) else
               ["phase_margin is infinite (null): |L| never crosses 1"])
            + ([] if math.isfinite(self.bandwidth) else
               ["bandwidth is null: |T| stays within 3 dB of its DC value on the grid"]),
            "hydraulic_mode": {"linearised": cyl.frequency if cyl else None,
                               "damping": cyl.damping if cyl else None,
                               "sizing": self.omega_h_sizing},
            "step": {"size": self.step_size, "linear": dict(self.step_linear),
                     "nonlinear": dict(self.step_nonlinear) if self.step_nonlinear else None,
                     "nonlinear_message": self.nonlinear_message},
            "units": {"frequency": "rad/s", "bandwidth": "rad/s", "crossover": "rad/s",
                      "gain_margin": "1", "phase_margin": "rad", "RiseTime": "s",
                      "SettlingTime": "s", "PeakTime": "s", "Overshoot": "%", "Peak": "m",
                      "SteadyStateValue": "m", "reference_position": "m", "load_force": "N",
                      "valve_command": "V"},
            "checks": [c.to_json() for c in self.checks],
            "passed": self.passed,
        }


def _nonlinear_step(params: CircuitParameters, position: float, step: float,
                    load_force: float | None) -> tuple[np.ndarray, np.ndarray, str]:
    from hydsize.simulation import simulate
    from hydsize.simulation.scenarios import STEP, Scenario

    sc = Scenario("analysis-step", np.array([0.0, STEP_START]),
                  np.array([position, position + step]), None, STEP_START + STEP_HOLD,
                  "linear-analysis step comparison", STEP)
    res = simulate(params, sc, initial="equilibrium", load_force=load_force)
    t = res.time
    sel = t >= STEP_START
    x = res.state("x_c")
    return t[sel] - STEP_START, x[sel] - x[0], ""


def check_operating_point(stroke: float, position: float | None, step: float | None, *,
                          file: str | None = None, position_key: str = "position",
                          step_key: str = "step", shown: tuple[object, object] = (None, None)
                          ) -> None:
    """The analysis point must lie in the stroke: |X| < stroke/2 from mid-stroke (either
    side), and the step 0 < DX ≤ stroke/2 − |X| (docs/cli.md §3).

    ``position_key``/``step_key`` name where the values came from (``--position``, or the
    API's ``position``); ``shown`` the values as written.  Raises :class:`InputError`.
    """
    half = 0.5 * stroke
    if position is not None and not (math.isfinite(position) and abs(position) < half):
        raise InputError("the position is outside the stroke", file=file, key=position_key,
                         value=shown[0] if shown[0] is not None else f"{position * 1e3:g} mm",
                         expected=f"|X| < {half * 1e3:g} mm from mid-stroke, either side "
                                  f"(-{half * 1e3:g} mm < X < {half * 1e3:g} mm: half the "
                                  "stroke, simulation.cylinder.stroke)")
    if step is not None and not (math.isfinite(step) and 0.0 < step
                                 <= half - abs(position or 0.0)):
        raise InputError("the step leaves the stroke", file=file, key=step_key,
                         value=shown[1] if shown[1] is not None else f"{step * 1e3:g} mm",
                         expected=f"above 0 and at most {(half - abs(position or 0.0)) * 1e3:g} "
                                  f"mm from the position held (half the stroke is "
                                  f"{half * 1e3:g} mm)")


def analyze_circuit(params: CircuitParameters, *, omega_n: float,
                    omega_h_sizing: float | None = None, step: float = 1e-3,
                    position: float = 0.0, load_force: float | None = None,
                    criteria: AnalysisCriteria | None = None,
                    nonlinear: bool = True) -> AnalysisResult:
    """Linear analysis of ``params`` at its hold equilibrium.

    Parameters
    ----------
    params : CircuitParameters
    omega_n : float
        Natural frequency the sizing asked for (4.1) [rad/s].
    omega_h_sizing : float, optional
        The sizing's ω_h [rad/s] to compare with the linearised cylinder mode.
    step : float
        Step of the step comparison [m] (the linear step is scaled to it).
    position, load_force : float
        Linearisation point: reference position [m] from mid-stroke, load [N].
    criteria : AnalysisCriteria, optional
    nonlinear : bool
        Also simulate the same step with the nonlinear model.
    """
    crit = criteria or AnalysisCriteria()
    check_operating_point(params.cylinder.stroke, position, step)
    lin = linearize(params, position=position, load_force=load_force)
    a, b, c = lin.scaled("closed")
    ao, bo, co = lin.scaled("open")
    modes = compute_modes(a, lin.state_names)
    omega = np.logspace(math.log10(OMEGA_MIN), math.log10(OMEGA_MAX), OMEGA_POINTS)

    def closed(w: np.ndarray) -> np.ndarray:
        return frequency_response(a, b, c, w)

    def loop(w: np.ndarray) -> np.ndarray:
        return frequency_response(ao, bo, co, w)

    tcl = closed(omega)
    lol = loop(omega)
    dc = dc_gain(a, b, c)
    bw = bandwidth(closed, dc, omega)
    margins = stability_margins(loop, omega)
    t_lin, y_lin = step_response(a, b, c, STEP_HOLD, n=8001)
    y_lin = y_lin * step
    info_lin = step_info(t_lin, y_lin, dc * step)
    info_nl: dict[str, float] | None = None
    msg = ""
    t_nl = np.zeros(0)
    y_nl = np.zeros(0)
    if nonlinear:
        try:
            t_nl, y_nl, msg = _nonlinear_step(params, position, step, load_force)
            info_nl = step_info(t_nl, y_nl, step)
        except SimulationError as exc:
            msg = f"nonlinear step not available: {exc}"

    checks: list[Check] = []
    unstable = [md for md in modes if md.frequency > 0 and md.eigenvalue.real >= 0]
    worst_re = max((md.eigenvalue.real for md in modes if md.frequency > 0), default=-math.inf)
    checks.append(Check(
        "closed_loop_stable", worst_re, 0.0, "1/s", not unstable,
        "every eigenvalue of the closed loop has a negative real part (the conserved fluid "
        "content, λ = 0, excepted)"
        + (f"; unstable: {', '.join(md.name for md in unstable)}" if unstable else "")))
    gm = margins.gain_margin
    checks.append(Check(
        "gain_margin", gm, crit.gain_margin_min, "1", bool(gm >= crit.gain_margin_min),
        f"gain margin ≥ {20 * math.log10(crit.gain_margin_min):.3g} dB, loop opened at the "
        f"controller output (got {margins.gain_margin_db:.3g} dB"
        + (f" at {margins.phase_crossover:.4g} rad/s)" if math.isfinite(gm) else ": the phase "
           "never crosses −180°)")))
    pm = margins.phase_margin
    checks.append(Check(
        "phase_margin", pm, crit.phase_margin_min, "rad", bool(pm >= crit.phase_margin_min),
        f"phase margin ≥ {math.degrees(crit.phase_margin_min):.3g}° (got "
        f"{math.degrees(pm):.3g}° at {margins.gain_crossover:.4g} rad/s)"))
    bw_min = crit.bandwidth_ratio_min * omega_n
    checks.append(Check(
        "bandwidth", bw, bw_min, "rad/s", bool(math.isfinite(bw) and bw >= bw_min),
        f"closed-loop −3 dB bandwidth ≥ {crit.bandwidth_ratio_min:g} × ω_n = {bw_min:.4g} rad/s "
        "(4.1)"))
    cyl = next((md for md in modes if md.name.startswith("cylinder hydraulic")), None)
    wh_min = crit.hydraulic_frequency_ratio * omega_n
    checks.append(Check(
        "hydraulic_mode", cyl.frequency if cyl else None, wh_min, "rad/s",
        None if cyl is None else bool(cyl.frequency >= wh_min),
        f"linearised cylinder hydraulic mode ≥ {crit.hydraulic_frequency_ratio:g} × ω_n "
        "(the sizing's ω_h criterion with the model's chamber, dead and line volumes)"
        + ("" if cyl else "; no oscillatory cylinder mode found")))
    if omega_h_sizing is not None:
        rel = None if cyl is None else (cyl.frequency - omega_h_sizing) / omega_h_sizing
        checks.append(Check(
            "hydraulic_mode_vs_sizing", rel,
            (-crit.hydraulic_mode_tolerance, crit.hydraulic_mode_tolerance), "1",
            None if rel is None else bool(abs(rel) <= crit.hydraulic_mode_tolerance),
            f"(linearised − sizing ω_h) / sizing ω_h within ±{crit.hydraulic_mode_tolerance:g}; "
            "sizing ω_h = "
            + ("√(4βA²/(V_t M))" if params.cylinder.area_ratio == 1.0 else
               "ω_h,min over the stroke (D.8)")
            + f" = {omega_h_sizing:.4g} rad/s"))
    return AnalysisResult(
        linearization=lin, modes=modes, omega_n=omega_n, omega_h_sizing=omega_h_sizing,
        dc_gain=dc, bandwidth=bw, margins=margins, step_size=step, step_linear=info_lin,
        step_nonlinear=info_nl, nonlinear_message=msg, checks=checks, omega=omega,
        closed_loop=tcl, loop=lol, step_time=t_lin, step_linear_response=y_lin,
        step_nonlinear_time=t_nl, step_nonlinear_response=y_nl)
