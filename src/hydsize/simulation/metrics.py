"""What a simulation must verify (docs/model.md §5): metrics and verdicts from a solved trajectory."""

from __future__ import annotations

import numpy as np

from hydsize.checks import Check
from hydsize.simulation.result import Metric, VerificationLimits
from hydsize.simulation.states import (
    P_A,
    P_B,
    P_IN,
    P_OUT,
    P_RV,
    P_S,
    P_T,
    S_FORCE,
    S_P_PUMP,
    S_Q_PUMP,
    S_Q_RELIEF,
    V_ACC,
    V_COMP,
    V_LOST,
    X_C,
    X_R,
)

#: Ogata's settling band: ±2 % of the step size around the new value (docs/model.md §5).
SETTLING_BAND = 0.02
#: Every verdict a simulation can give, in the order of its checks (:func:`compute_checks`,
#: then :func:`failure_checks`); a scenario may exclude one only by these names.
CHECK_NAMES = ("settling_time", "reservoir_pressure_rating", "pump_inlet_pressure",
               "reservoir_no_stop", "cylinder_no_stop", "no_cavitation",
               "chamber_pressure_rating", "system_pressure_rating", "volume_balance",
               "hold_time_after_pump_loss", "pump_inlet_margin", "hold_error")
#: The metric each verdict reads and its sense: +1 when a larger value is worse (an upper
#: limit), −1 when a smaller one is (a lower limit); ``hold_error`` reads the magnitude of
#: ``steady_state_error``.  The assumption ledger moves each assumption to the side that
#: worsens the metric (hydsize.assumptions).
CHECK_METRICS: dict[str, tuple[str, int]] = {
    "settling_time": ("settling_time", 1),
    "reservoir_pressure_rating": ("reservoir_pressure_max", 1),
    "pump_inlet_pressure": ("pump_inlet_pressure_min", -1),
    "reservoir_no_stop": ("reservoir_position_max", 1),
    "cylinder_no_stop": ("stroke_margin", -1),
    "no_cavitation": ("pressure_min_abs", -1),
    "chamber_pressure_rating": ("chamber_pressure_max", 1),
    "system_pressure_rating": ("system_pressure_max", 1),
    "volume_balance": ("volume_balance_residual", 1),
    "hold_time_after_pump_loss": ("hold_time_after_pump_loss", -1),
    "pump_inlet_margin": ("pump_inlet_margin_min", -1),
    "hold_error": ("steady_state_error", 1),
}


def settling_time(t: np.ndarray, x: np.ndarray, t_step: float, x_before: float,
                  x_after: float, t_end: float) -> float | None:
    """Time from ``t_step`` until x stays within ±2 % of |x_after − x_before| of ``x_after``.

    Linear interpolation between samples for the last band crossing.  None when the response
    is outside the band at the end of the hold (never settled).  [s]
    """
    band = SETTLING_BAND * abs(x_after - x_before)
    m = (t >= t_step) & (t <= t_end)
    tt, dev = t[m], np.abs(x[m] - x_after)
    if tt.size == 0:
        return None
    outside = np.nonzero(dev > band)[0]
    if outside.size == 0:
        return 0.0
    k = outside[-1]
    if k == tt.size - 1:
        return None
    # dev crosses the band between samples k and k+1
    d0, d1 = dev[k], dev[k + 1]
    frac = (d0 - band) / (d0 - d1) if d0 != d1 else 0.0
    return float(tt[k] + frac * (tt[k + 1] - tt[k]) - t_step)


def _mean(t: np.ndarray, v: np.ndarray) -> float:
    if t.size < 2 or t[-1] == t[0]:
        return float(v.mean())
    return float(np.trapezoid(v, t) / (t[-1] - t[0]))


def compute_metrics(time: np.ndarray, y: np.ndarray, sig: np.ndarray, scenario, params,
                    window_start: float, ambient: float, balance_residual_abs: float,
                    circuit_volume: float):
    """Metrics (name → :class:`Metric`), per-step settling times and steady-state errors."""
    w = time >= window_start
    t = time[w]
    yw = y[w]
    sw = sig[w]
    x = y[:, X_C]
    settling: list[float | None] = []
    sse: list[float] = []
    for t_step, x0, x1, t_end in scenario.step_events():
        settling.append(settling_time(time, x, t_step, x0, x1, t_end))
        sse.append(float(x1 - np.interp(t_end, time, x)))
    worst: float | None
    if not settling:
        worst = None
        note = "no steps in this scenario"
    elif any(s is None for s in settling):
        worst = None
        note = "at least one step never settled within its hold"
    else:
        worst = max(s for s in settling if s is not None)
        note = "worst step, 2 % band (Ogata)"
    r = params.reservoir
    ratio = r.area_ratio
    p_s, p_t = yw[:, P_S], yw[:, P_T]
    x_ref = scenario.reference(t) if t.size else t
    track = x_ref - yw[:, X_C] if t.size else t
    node_abs = yw[:, [P_A, P_B, P_S, P_T, P_RV, P_IN, P_OUT]] + ambient
    stop_r = bool(np.any(y[:, X_R] <= 0.0) or np.any(y[:, X_R] >= r.stroke))
    stop_c = bool(np.any(np.abs(x) >= 0.5 * params.cylinder.stroke))
    m = {
        "settling_time": Metric(worst, "s", note),
        "steady_state_error": Metric(max(sse, key=abs) if sse else None, "m",
                                     "largest |x_ref − x_c| at the end of a hold"),
        "tracking_error_max": Metric(float(np.max(np.abs(track))) if t.size else None, "m"),
        "tracking_error_rms": Metric(float(np.sqrt(_mean(t, track**2))) if t.size else None,
                                     "m"),
        "reservoir_pressure_mean": Metric(_mean(t, p_t), "Pa", "gauge"),
        "reservoir_pressure_min": Metric(float(p_t.min()), "Pa", "gauge"),
        "reservoir_pressure_max": Metric(float(p_t.max()), "Pa", "gauge"),
        "reservoir_pressure_static": Metric(_mean(t, p_s) * ratio, "Pa",
                                            "gauge; p_S,mean · A_S/A_T (3.38)"),
        "system_pressure_mean": Metric(_mean(t, p_s), "Pa", "gauge"),
        "system_pressure_min": Metric(float(p_s.min()), "Pa", "gauge"),
        "system_pressure_max": Metric(float(p_s.max()), "Pa", "gauge"),
        "pump_inlet_pressure_min": Metric(float(yw[:, P_IN].min() + ambient), "Pa",
                                          "ABSOLUTE (ambient at the design altitude added)"),
        "pressure_min_abs": Metric(float(node_abs.min()), "Pa",
                                   "absolute; lowest of all oil nodes (cavitation check)"),
        "chamber_pressure_max": Metric(float(max(yw[:, P_A].max(), yw[:, P_B].max())), "Pa",
                                       "gauge; cylinder chambers A and B"),
        "accumulator_volume_min": Metric(float(yw[:, V_ACC].min()), "m**3"),
        "accumulator_volume_max": Metric(float(yw[:, V_ACC].max()), "m**3"),
        "reservoir_position_min": Metric(float(y[:, X_R].min()), "m",
                                         f"of 0…{r.stroke:g} m; whole run"),
        "reservoir_position_max": Metric(float(y[:, X_R].max()), "m"),
        "reservoir_stop_hit": Metric(stop_r, "1", "whole run"),
        "cylinder_stop_hit": Metric(stop_c, "1", "whole run"),
        "stroke_margin": Metric(float(0.5 * params.cylinder.stroke - np.abs(x).max()), "m",
                                "L/2 − max |x_c|"),
        "cylinder_force_max": Metric(float(np.abs(sw[:, S_FORCE]).max()), "N",
                                     "|(p_A − p_B) A|"),
        "relief_flow_mean": Metric(_mean(t, sw[:, S_Q_RELIEF]), "m**3/s"),
        "relief_flow_max": Metric(float(sw[:, S_Q_RELIEF].max()), "m**3/s"),
        "pump_flow_mean": Metric(_mean(t, sw[:, S_Q_PUMP]), "m**3/s", "delivery into node S"),
        "pump_power_mean": Metric(_mean(t, sw[:, S_P_PUMP]), "W",
                                  "hydraulic power of the displacement (p_out − p_in) ε D n"),
        "volume_balance_residual": Metric(balance_residual_abs / circuit_volume, "1",
                                          "max |residual| / circuit fluid volume"),
        "volume_balance_residual_abs": Metric(balance_residual_abs, "m**3"),
        "circuit_fluid_volume": Metric(circuit_volume, "m**3"),
        "metrics_window_start": Metric(float(window_start), "s",
                                       "pressure/flow metrics are taken from here on"),
        "ambient_pressure": Metric(float(ambient), "Pa", "absolute"),
    }
    return m, settling, sse


def compute_checks(m: dict[str, Metric], limits: VerificationLimits) -> list[Check]:
    """Verdicts against the requirements (issue 4); unknown limits give ``passed=None``."""

    def upper(name: str, metric: str, limit: float | None, unit: str, desc: str) -> Check:
        v = m[metric].value
        if limit is None or v is None:
            return Check(name, v if isinstance(v, float) else None, limit, unit, None, desc)
        return Check(name, float(v), limit, unit, bool(v <= limit), desc)

    checks = []
    st = m["settling_time"].value
    if st is None and "never settled" in m["settling_time"].note:
        checks.append(Check("settling_time", None, limits.settling_time_max, "s", False,
                            "every step settles within t_s (2 % band, docs/model.md §5): a step "
                            "never settled"))
    else:
        checks.append(upper("settling_time", "settling_time", limits.settling_time_max, "s",
                            "worst step settling time ≤ t_s (2 % band, Ogata; docs/model.md §5)"))
    checks.append(upper("reservoir_pressure_rating", "reservoir_pressure_max",
                        limits.reservoir_pressure_max, "Pa",
                        "max reservoir pressure (gauge) ≤ the reservoir's rating"))
    v = m["pump_inlet_pressure_min"].value
    lim = limits.pump_inlet_min_abs
    checks.append(Check("pump_inlet_pressure", v, lim, "Pa",
                        None if lim is None or v is None else bool(v >= lim),
                        "min pump inlet pressure (absolute) ≥ the pump's minimum"))
    stop_hit = bool(m["reservoir_stop_hit"].value)
    checks.append(Check("reservoir_no_stop", float(stop_hit), 0.0, "1", not stop_hit,
                        "bootstrap piston never at a stop (docs/model.md §5)"))
    checks.append(Check("cylinder_no_stop", m["stroke_margin"].value, 0.0, "m",
                        not m["cylinder_stop_hit"].value, "cylinder never at an end stop"))
    v = m["pressure_min_abs"].value
    checks.append(Check("no_cavitation", v, limits.cavitation_pressure_abs, "Pa",
                        None if v is None else bool(v > limits.cavitation_pressure_abs),
                        "every node's absolute pressure above the cavitation limit"))
    checks.append(upper("chamber_pressure_rating", "chamber_pressure_max",
                        limits.chamber_pressure_max, "Pa",
                        "peak cylinder chamber pressure ≤ rating"))
    checks.append(upper("system_pressure_rating", "system_pressure_max",
                        limits.system_pressure_max, "Pa", "peak system pressure ≤ rating"))
    checks.append(upper("volume_balance", "volume_balance_residual", limits.volume_balance_max,
                        "1", "fluid-volume balance residual (pump + accumulator + reservoir + "
                             "lines + compressibility)"))
    return checks


def volume_balance(y: np.ndarray, geometric: np.ndarray) -> np.ndarray:
    """Residual of the fluid-volume balance along the run [m³] (docs/simulation.md).

    (Σ node volumes + accumulator fluid)(t) − (…)(0) + ∫ Σ V_i ṗ_i / β dt + V_lost(t) −
    V_lost(0): zero when every flow is booked at both of its nodes and the fluid that left by
    an external leak (event) is booked as lost.
    """
    return ((geometric - geometric[0]) + (y[:, V_COMP] - y[0, V_COMP])
            + (y[:, V_LOST] - y[0, V_LOST]))


def _crossing_time(t: np.ndarray, v: np.ndarray, k: int, level: float) -> float:
    """When the sampled ``v`` reaches ``level`` between samples k−1 and k, sample k being the
    first past it (linear interpolation); ``t[0]`` when it is past at the first sample."""
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - v[k - 1]) / (v[k] - v[k - 1]) * (t[k] - t[k - 1]))


def _first_pump_loss(scenario) -> float | None:
    times = [e.time for e in scenario.events if e.kind == "pump-stop"]
    return min(times) if times else None


def failure_metrics(time: np.ndarray, y: np.ndarray, scenario, params,
                    pump_inlet_min_abs: float | None, pump_inlet_min: float) -> dict[str, Metric]:
    """Metrics of the failure cases (issue 13; stable JSON keys, docs/simulation.md Events).

    * ``hold_time_after_pump_loss`` — from the first ``pump-stop`` until |x_ref − x_c| first
      exceeds the scenario's hold tolerance [s] (interpolated between samples); when it never
      does, the time to the end of the run with a note saying it is a lower bound.
    * ``accumulator_empty_time`` — from the first ``pump-stop`` until the accumulator's fluid
      volume first falls to ``numerics.accumulator_empty_volume`` [s] (None: never).
    * ``fluid_lost`` — fluid that left the circuit by external leaks [m³].
    * ``pump_inlet_margin_min`` — lowest absolute pump-inlet pressure minus the pump's minimum
      [Pa] (None when the minimum is unknown).
    """
    m: dict[str, Metric] = {}
    t_loss = _first_pump_loss(scenario)
    band = scenario.hold_band
    if t_loss is None:
        m["hold_time_after_pump_loss"] = Metric(None, "s", "no pump-stop event")
        m["accumulator_empty_time"] = Metric(None, "s", "no pump-stop event")
    else:
        after = time >= t_loss
        ta = time[after]
        dev = np.abs(scenario.reference(ta) - y[after, X_C])
        out = np.nonzero(dev > band)[0]
        note = f"|x_ref − x_c| ≤ {band * 1e3:.4g} mm from the pump loss at {t_loss:g} s"
        if out.size == 0:
            m["hold_time_after_pump_loss"] = Metric(
                float(time[-1] - t_loss), "s", note + "; still holding at the end of the run "
                "(a lower bound: run longer for the true hold time)")
        else:
            t_hit = _crossing_time(ta, dev, int(out[0]), band)
            m["hold_time_after_pump_loss"] = Metric(t_hit - t_loss, "s", note)
        v = y[after, V_ACC]
        v_empty = params.numerics.accumulator_empty_volume
        empty = np.nonzero(v <= v_empty)[0]
        # interpolated between the stored steps, as the hold time
        t_empty = _crossing_time(ta, v, int(empty[0]), v_empty) if empty.size else None
        m["accumulator_empty_time"] = Metric(
            None if t_empty is None else t_empty - t_loss, "s",
            "from the pump loss until the accumulator fluid volume ≤ "
            "numerics.accumulator_empty_volume" + ("" if empty.size else "; never emptied"))
    m["fluid_lost"] = Metric(float(y[-1, V_LOST] - y[0, V_LOST]), "m**3",
                             "fluid that left the circuit by external leaks")
    m["pump_inlet_margin_min"] = Metric(
        None if pump_inlet_min_abs is None else float(pump_inlet_min - pump_inlet_min_abs),
        "Pa", "lowest absolute pump-inlet pressure minus the pump's minimum "
              "(< 0: cavitation risk)")
    return m


def failure_checks(m: dict[str, Metric], limits: VerificationLimits, scenario) -> list[Check]:
    """The verdicts that apply to some runs only (issue 19: a run judges every one that
    applies to it):

    * ``hold_time_after_pump_loss`` — when the scenario stops the pump; unknown, saying why,
      when the requirements give no ``[accumulator] hold_time`` or the run ended still
      holding short of it;
    * ``pump_inlet_margin`` — in a scenario with events (the failure cases);
    * ``hold_error`` — when the reference has holds after steps (``Scenario.step_events``).
    """
    checks: list[Check] = []
    if _first_pump_loss(scenario) is not None:
        v = m["hold_time_after_pump_loss"].value
        lim = limits.hold_time_min
        lower_bound = "lower bound" in m["hold_time_after_pump_loss"].note
        passed: bool | None
        rule = ("the position holds within the hold tolerance after the pump stops for at "
                "least accumulator.hold_time (requirements)")
        if lim is None:
            passed = None
            rule += ("; UNKNOWN: the requirements state no [accumulator] hold_time, so there "
                     "is no hold to judge (the measured hold is reported)")
        elif v is None:
            passed = None
        elif v >= lim:
            passed = True
        elif lower_bound:
            passed = None
            rule += "; UNKNOWN: the run ended while still holding, short of the requirement"
        else:
            passed = False
        checks.append(Check("hold_time_after_pump_loss", v, lim, "s", passed, rule))
    if scenario.events:
        v = m["pump_inlet_margin_min"].value
        checks.append(Check("pump_inlet_margin", v, 0.0, "Pa",
                            None if v is None else bool(v >= 0.0),
                            "absolute pump-inlet pressure minus the pump's minimum ≥ 0"))
    if scenario.step_events():
        sse = m["steady_state_error"].value
        band = scenario.hold_band
        checks.append(Check("hold_error", None if sse is None else abs(float(sse)), band, "m",
                            None if sse is None else bool(abs(float(sse)) <= band),
                            "|x_ref − x_c| at the end of every hold ≤ the hold tolerance"))
    return checks
