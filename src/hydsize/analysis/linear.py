"""Linearisation of the compiled circuit model at its pressurised hold equilibrium.

The Jacobian is taken from the very right-hand side the simulator integrates
(:func:`hydsize.simulation.model.evaluate`) by **central finite differences**, each state
stepped by a fraction of its nominal scale (``states.STATE_SCALES``), with a convergence
check: the step is halved until two successive estimates of every column agree to a stated
tolerance (docs/analysis.md §2).  Nothing here knows a state by its index except through the
named constants of :mod:`hydsize.simulation.states`.

Two linear systems come out (SI, pressures gauge):

* the **closed loop**, input the position reference x_ref [m], output the cylinder position
  x_c [m]: ``ẋ = A x + b_ref r``, ``y = c_pos x``;
* the **loop opened at the controller output**: input the valve command U_n [V], which is
  held instead of fed back (``ẋ = A_open x + b_cmd u``), and the controller output
  ``u_ctrl = c_cmd x`` that would close it, so that the loop transfer is
  L(s) = −c_cmd (sI − A_open)⁻¹ b_cmd and A = A_open + b_cmd c_cmd.

b_cmd is found generically: every state other than the controller's own (``E_INT``) sees the
reference only through U_n, so ∂f/∂U_n = (∂f/∂x_ref) / (∂U_n/∂x_ref) on those rows; U_n is the
derived signal ``S_U_N``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hydsize.errors import SimulationError
from hydsize.simulation import model
from hydsize.simulation import states as S
from hydsize.simulation.parameters import CircuitParameters
from hydsize.simulation.run import ScenarioArrays, equilibrium_state
from hydsize.simulation.runtime import compiled
from hydsize.simulation.scenarios import STEP, Scenario

#: First finite-difference step, as a fraction of each state's nominal scale [-].
FD_FIRST_STEP = 1e-4
#: Two successive column estimates must agree to this relative tolerance [-].
FD_TOLERANCE = 1e-4
#: At most this many halvings of the step.
FD_MAX_HALVINGS = 8


@dataclass(frozen=True)
class JacobianInfo:
    """How the Jacobian was obtained."""

    method: str  #: "central finite differences, step halving"
    first_step: float  #: first step as a fraction of the state scale [-]
    final_steps: dict[str, float]  #: state → final step used [state unit]
    max_relative_change: float  #: largest relative change between the last two estimates [-]
    converged: bool
    tolerance: float

    def to_json(self) -> dict[str, object]:
        return {"method": self.method, "first_step": self.first_step,
                "tolerance": self.tolerance, "converged": self.converged,
                "max_relative_change": self.max_relative_change,
                "final_steps": dict(self.final_steps)}


@dataclass(frozen=True, eq=False)
class Linearization:
    """The linear model of the circuit at one equilibrium (SI; pressures gauge).

    Attributes
    ----------
    state_names : tuple of str
        The states kept (bookkeeping states nothing depends on, such as ``V_comp``, dropped).
    a, b_ref, c_pos : numpy.ndarray
        Closed loop: reference x_ref [m] → cylinder position x_c [m].
    a_open, b_cmd, c_cmd : numpy.ndarray
        Loop opened at the controller output: valve command U_n [V] in, controller output
        [V] out (L(s) = −c_cmd (sI − A_open)⁻¹ b_cmd).
    equilibrium : dict
        Every state of the model at the equilibrium [state unit].
    reference_position : float
        x_ref at the equilibrium [m] (from mid-stroke).
    load_force : float
        External load at the equilibrium [N].
    scales : numpy.ndarray
        Nominal scale of each kept state (used to condition the matrices).
    dropped : tuple of str
        States left out and why they could be.
    jacobian : JacobianInfo
    """

    state_names: tuple[str, ...]
    state_units: tuple[str, ...]
    a: np.ndarray
    b_ref: np.ndarray
    c_pos: np.ndarray
    a_open: np.ndarray
    b_cmd: np.ndarray
    c_cmd: np.ndarray
    equilibrium: dict[str, float]
    reference_position: float
    load_force: float
    scales: np.ndarray
    dropped: tuple[str, ...]
    jacobian: JacobianInfo
    valve_command: float = 0.0  #: U_n at the equilibrium [V]
    signals: dict[str, float] = field(default_factory=dict)  #: derived signals there [SI]

    def state_space(self) -> dict[str, object]:
        """The matrices in SI (unscaled), for JSON: states, units and a, b_ref, c_pos,
        a_open, b_cmd, c_cmd as nested lists."""
        return {"states": list(self.state_names), "units": list(self.state_units),
                "a": self.a.tolist(), "b_ref": self.b_ref.tolist(), "c_pos": self.c_pos.tolist(),
                "a_open": self.a_open.tolist(), "b_cmd": self.b_cmd.tolist(),
                "c_cmd": self.c_cmd.tolist()}

    def scaled(self, which: str = "closed") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A, b, c) in states divided by their scales (better conditioned, same transfer).

        ``"closed"``: x_ref → x_c; ``"open"``: the loop transfer L (U_n injected, minus the
        controller output returned); ``"plant"``: U_n → x_c with the loop open.
        """
        s = self.scales
        if which == "closed":
            a, b, c = self.a, self.b_ref, self.c_pos
        elif which == "open":
            a, b, c = self.a_open, self.b_cmd, -self.c_cmd
        elif which == "plant":  # valve command U_n → cylinder position x_c, loop open
            a, b, c = self.a_open, self.b_cmd, self.c_pos
        else:
            raise ValueError(f"which must be 'closed', 'open' or 'plant', got {which!r}")
        return a * s[None, :] / s[:, None], b / s, c * s


def _arrays(x_ref: float, load_force: float | None) -> ScenarioArrays:
    sc = Scenario("analysis", np.array([0.0]), np.array([x_ref]), None, 1.0,
                  "linearisation point", STEP)
    return ScenarioArrays(sc, 1.0, load_force)


def _rhs(y: np.ndarray, q: np.ndarray, arr: ScenarioArrays, x_ref: float) -> tuple[np.ndarray, np.ndarray]:
    d = np.zeros(S.N_STATES)
    s = np.zeros(S.N_SIGNALS)
    rx = np.array([x_ref])
    compiled(model.evaluate)(0.0, 0.0, y, q, arr.rt, rx, arr.kind, arr.lt, arr.lf, d, s)
    return d, s


def _central_column(fun, h0: float, tol: float) -> tuple[np.ndarray, float, float, bool]:
    """d fun/d z at 0 by central differences with step halving.

    ``fun(dz)`` returns a vector already divided by the row scales.  Returns (column, final
    step, relative change between the last two estimates, converged).
    """
    h = h0
    prev = (fun(h) - fun(-h)) / (2.0 * h)
    change = math.inf
    for _ in range(FD_MAX_HALVINGS):
        h *= 0.5
        cur = (fun(h) - fun(-h)) / (2.0 * h)
        size = max(float(np.max(np.abs(cur))), float(np.max(np.abs(prev))))
        change = float(np.max(np.abs(cur - prev))) / size if size > 0 else 0.0
        prev = cur
        if change <= tol:
            return cur, h, change, True
    return prev, h, change, False


def linearize(params: CircuitParameters, *, position: float = 0.0,
              load_force: float | None = None, first_step: float = FD_FIRST_STEP,
              tolerance: float = FD_TOLERANCE) -> Linearization:
    """Linearise the circuit at its pressurised hold equilibrium.

    Parameters
    ----------
    params : CircuitParameters
        The circuit (SI).
    position : float
        Reference position to hold [m] from mid-stroke (default 0: mid-stroke, where the
        two chamber volumes are equal, as the sizing's ω_h assumes).
    load_force : float, optional
        Constant external load [N]; default ``params.load.external_force``.
    first_step, tolerance : float
        First finite-difference step as a fraction of each state's scale, and the relative
        agreement two successive (halved-step) estimates must reach.

    Raises
    ------
    SimulationError
        When there is no pressurised equilibrium (the message says why and what to change).
    """
    force = float(params.load.external_force if load_force is None else load_force)
    arr = _arrays(position, None)
    q = model.pack_parameters(params, startup=False, load_force=force)
    try:
        y0 = equilibrium_state(params, q, arr, position, force)
    except SimulationError as exc:
        why = str(exc).split(". Start from rest")[0]  # simulate's remedy does not apply here
        raise SimulationError(
            f"cannot linearise: {why}. A design without a pressurised hold equilibrium "
            "usually cannot hold the load: check that the relief setting and the pump flow "
            "keep p_S above the load pressure F_L/A, that the load is inside the cylinder's "
            "force at p_S, and that the reference position lies inside the stroke") from None
    d0, s0 = _rhs(y0, q, arr, position)
    scales_all = np.array(S.STATE_SCALES, dtype=float)
    n = S.N_STATES
    jac = np.zeros((n, n))
    ujac = np.zeros(n)
    steps: dict[str, float] = {}
    worst = 0.0
    ok = True
    for j in range(n):
        def f_col(dz: float, j: int = j) -> np.ndarray:
            y = y0.copy()
            y[j] += dz * scales_all[j]
            d, s = _rhs(y, q, arr, position)
            return np.append(d / scales_all, s[S.S_U_N])

        col, h, change, conv = _central_column(f_col, first_step, tolerance)
        jac[:, j] = col[:n] * scales_all / scales_all[j]
        ujac[j] = col[n] / scales_all[j]
        steps[S.STATE_NAMES[j]] = h * scales_all[j]
        worst = max(worst, change)
        ok = ok and conv
    # reference input: x_ref is stepped by a fraction of the position scale
    r_scale = scales_all[S.X_C]

    def f_ref(dz: float) -> np.ndarray:
        d, s = _rhs(y0, q, arr, position + dz * r_scale)
        return np.append(d / scales_all, s[S.S_U_N])

    col, h, change, conv = _central_column(f_ref, first_step, tolerance)
    b_ref = col[:n] * scales_all / r_scale
    du_dr = col[n] / r_scale
    worst = max(worst, change)
    ok = ok and conv
    steps["x_ref"] = h * r_scale
    if du_dr == 0.0:
        raise SimulationError(
            "cannot open the loop at the controller output: the valve command does not "
            "depend on the position reference (proportional gain 0 or the command saturated "
            f"at {s0[S.S_U_N]:.4g} V). Use a non-zero controller.proportional_gain")
    b_cmd = b_ref / du_dr
    b_cmd[S.E_INT] = 0.0  # the controller's own state sees the reference directly
    a_open = jac - np.outer(b_cmd, ujac)

    # keep states that something depends on (or the output); drop pure bookkeeping states
    keep = [j for j in range(n)
            if j == S.X_C or np.any(jac[np.arange(n) != j, j] != 0.0) or jac[j, j] != 0.0]
    dropped = tuple(f"{S.STATE_NAMES[j]} (no state depends on it: bookkeeping)"
                    for j in range(n) if j not in keep)
    k = np.array(keep)
    c_pos = np.zeros(len(keep))
    c_pos[keep.index(S.X_C)] = 1.0
    info = JacobianInfo("central finite differences, step halving", first_step, steps,
                        worst, ok, tolerance)
    return Linearization(
        state_names=tuple(S.STATE_NAMES[j] for j in keep),
        state_units=tuple(S.STATE_UNITS[j] for j in keep),
        a=jac[np.ix_(k, k)], b_ref=b_ref[k], c_pos=c_pos,
        a_open=a_open[np.ix_(k, k)], b_cmd=b_cmd[k], c_cmd=ujac[k],
        equilibrium={nm: float(v) for nm, v in zip(S.STATE_NAMES, y0, strict=True)},
        reference_position=float(position), load_force=force, scales=scales_all[k],
        dropped=dropped, jacobian=info, valve_command=float(s0[S.S_U_N]),
        signals={nm: float(v) for nm, v in zip(S.SIGNAL_NAMES, s0, strict=True)},
    )
