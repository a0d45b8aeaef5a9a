"""What one batch run is and what it gives back: :class:`Run` and :class:`RunResult`.

Both are frozen and picklable (they cross process and network boundaries); SI floats only.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from hydsize.simulation.parameters import CircuitParameters
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.run import DEFAULT_RTOL
from hydsize.simulation.scenarios import Scenario

#: Status of a run that solved and was measured.
OK = "ok"
#: The solver (or the equilibrium search) failed: :class:`hydsize.errors.SimulationError`.
SOLVER_FAILURE = "solver-failure"
#: A parameter out of its range or a bad value: any other :class:`hydsize.errors.HydsizeError`
#: or a ``ValueError`` raised by the simulator's argument checks.
BAD_INPUT = "bad-input"
#: Anything else (a bug, a worker that died): the exception type and text are the message.
ERROR = "error"
STATUSES = (OK, SOLVER_FAILURE, BAD_INPUT, ERROR)


@dataclass(frozen=True)
class Run:
    """One simulation to run: the arguments of :func:`hydsize.simulation.simulate`.

    Attributes
    ----------
    run_id : int
        Unique within a batch; results are ordered by it.
    params : CircuitParameters
        The circuit, SI.
    scenario : Scenario
        The reference (and optional load) to follow.
    limits : VerificationLimits | None
        Requirements for the verdicts (None: ``VerificationLimits()``).
    duration : float | None
        Simulated time [s] (None: the scenario's).
    initial : str
        ``"equilibrium"`` or ``"startup"``.
    load_force : float | None
        Constant external load [N] overriding the circuit's and the scenario's.
    rtol : float
        Solver relative tolerance [-].
    values : Mapping[str, float]
        What was varied (key → SI value), echoed in the result.
    tag : str
        Free label (e.g. a candidate id), echoed in the result.
    """

    run_id: int
    params: CircuitParameters
    scenario: Scenario
    limits: VerificationLimits | None = None
    duration: float | None = None
    initial: str = "equilibrium"
    load_force: float | None = None
    rtol: float = DEFAULT_RTOL
    values: Mapping[str, float] = field(default_factory=dict)
    tag: str = ""


@dataclass(frozen=True)
class RunResult:
    """What one run gave: metrics and verdicts (SI), or why it failed.

    Attributes
    ----------
    run_id, values, tag
        Echoed from the :class:`Run`.
    status : str
        ``"ok"`` | ``"solver-failure"`` | ``"bad-input"`` | ``"error"``.
    message : str
        Why the run failed; ``""`` when ok.
    metrics : Mapping[str, float | None]
        Every scalar metric of ``hydsize simulate --json`` (SI; pressures gauge unless the
        name says absolute; booleans as 0.0/1.0; None when undefined).  Empty when failed.
    checks : Mapping[str, bool | None]
        Every verdict by name (None: unknown).  Empty when failed.
    passed : bool | None
        True unless a judged verdict failed; None when the run failed.
    wall_time : float
        Solver wall time of this run [s] (0 when it failed before solving).
    unknown : tuple[str, ...]
        The judged verdicts whose data is unknown (they fail under ``--strict``).
    """

    run_id: int
    values: Mapping[str, float]
    tag: str
    status: str
    message: str
    metrics: Mapping[str, float | None]
    checks: Mapping[str, bool | None]
    passed: bool | None
    wall_time: float
    unknown: tuple[str, ...] = ()

    @property
    def ok(self) -> bool:
        """True when the run solved (whatever its verdict)."""
        return self.status == OK

    def to_json(self) -> dict[str, Any]:
        """A plain dict with stable keys (non-finite floats as None)."""
        return {
            "run_id": self.run_id, "values": {k: _finite(v) for k, v in self.values.items()},
            "tag": self.tag, "status": self.status, "message": self.message,
            "metrics": {k: _finite(v) for k, v in self.metrics.items()},
            "checks": dict(self.checks), "passed": self.passed, "wall_time": self.wall_time,
            "unknown": list(self.unknown),
        }


def _finite(v: float | None) -> float | None:
    return v if v is None or math.isfinite(v) else None


def failed_result(run: Run, status: str, message: str, wall_time: float = 0.0) -> RunResult:
    """The row of a run that did not give metrics."""
    return RunResult(run.run_id, dict(run.values), run.tag, status, message, {}, {}, None,
                     wall_time)
