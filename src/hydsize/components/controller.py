"""PI position controller with output limit and anti-windup (docs/model.md §3.7, thesis §5.1.1).

    e = x_ref − x_c,   U_n = clip(K_P e + K_i ∫e dt, −U_max, +U_max)

Anti-windup by conditional integration (clamping; Åström & Hägglund, *Advanced PID
Control*, 2006, §3.5): the integral stops while the output is saturated and the error
would drive it further into saturation.
"""

from __future__ import annotations

from dataclasses import dataclass

from hydsize.components._kernel import kernel
from hydsize.components._param import check_range, param


@dataclass(frozen=True)
class ControllerParameters:
    """PI controller (docs/model.md §3.7)."""

    proportional_gain: float = param(unit="V/m", display="V/mm", doc="proportional gain K_P")
    integral_gain: float = param(unit="V/(m*s)", display="V/(m*s)", doc="integral gain K_i")
    output_limit: float = param(
        10.0, unit="V", display="V", doc="output limit U_max (symmetric)",
        source="docs/model.md §3.7: ±10 V, the valve's nominal signal")

    def __post_init__(self) -> None:
        """Check every parameter's range."""
        check_range(self, "proportional_gain", low=0.0, high=1e9)
        check_range(self, "integral_gain", low=0.0, low_inclusive=True, high=1e9)
        check_range(self, "output_limit", low=0.0, high=1e3)


@kernel
def unsaturated_output(error: float, integral: float, kp: float, ki: float) -> float:
    """Return K_P e + K_i ∫e [V] (docs/model.md §3.7).

    Parameters
    ----------
    error : float
        Position error e [m].
    integral : float
        ∫e dt [m·s].
    kp : float
        Proportional gain K_P [V/m].
    ki : float
        Integral gain K_i [V/(m·s)].

    Returns
    -------
    float
        Controller output before the limit [V].
    """
    return kp * error + ki * integral


@kernel
def saturate(value: float, limit: float) -> float:
    """Return clip(value, −limit, +limit).

    Parameters
    ----------
    value : float
        Value to limit (the controller output [V]).
    limit : float
        Symmetric limit (> 0), in the unit of ``value``.

    Returns
    -------
    float
        The limited value.
    """
    if value > limit:
        return limit
    if value < -limit:
        return -limit
    return value


@kernel
def integral_rate(error: float, unsaturated: float, limit: float) -> float:
    """Return d(∫e)/dt [m]: e, or 0 while saturated with e pushing further (conditional integration).

    Parameters
    ----------
    error : float
        Position error e [m].
    unsaturated : float
        Controller output before the limit [V] (:func:`unsaturated_output`).
    limit : float
        Output limit U_max [V].

    Returns
    -------
    float
        d(∫e)/dt [m].
    """
    if unsaturated > limit and error > 0.0:
        return 0.0
    if unsaturated < -limit and error < 0.0:
        return 0.0
    return error


# --- partial derivatives (the solver's analytic Jacobian, simulation/jacobian.py) ---------

@kernel
def saturate_slope(value: float, limit: float) -> float:
    """d/dvalue of :func:`saturate`: 1 inside ±limit, 0 where the limit holds.

    Parameters
    ----------
    value : float
        Value to limit.
    limit : float
        Symmetric limit, in the unit of ``value``.

    Returns
    -------
    float
        1 or 0 [-].
    """
    if value >= limit or value < -limit:
        return 0.0
    return 1.0


@kernel
def integral_rate_slope(error: float, unsaturated: float, limit: float) -> float:
    """Return ∂(d∫e/dt)/∂e [-] of :func:`integral_rate`.

    1 while integrating, 0 while it is held (saturated, the error pushing further; the held
    branch reads neither e nor ∫e).

    Parameters
    ----------
    error : float
        Position error e [m].
    unsaturated : float
        Controller output before the limit [V].
    limit : float
        Output limit U_max [V].

    Returns
    -------
    float
        1 or 0 [-].
    """
    if unsaturated > limit and error > 0.0:
        return 0.0
    if unsaturated < -limit and error < 0.0:
        return 0.0
    return 1.0
