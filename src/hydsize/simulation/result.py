"""Verification limits and the simulation result object (docs/model.md §5)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hydsize.checks import Check, verdict
from hydsize.errors import ParameterError
from hydsize.simulation.states import SIGNAL_NAMES, SIGNAL_UNITS, STATE_NAMES, STATE_UNITS


@dataclass(frozen=True)
class VerificationLimits:
    """Requirements a simulated design is checked against (docs/model.md §5, issue 4).

    A limit left None makes its check *unknown* (``passed=None``), never silently passed.

    Attributes
    ----------
    settling_time_max : float
        Required settling time t_s to the 2 % band [s].
    reservoir_pressure_max : float | None
        The reservoir's pressure rating, gauge [Pa].
    pump_inlet_min_abs : float | None
        The pump's minimum inlet pressure, **absolute** [Pa].
    ambient_pressure : float | None
        Ambient absolute pressure [Pa]; None: ISA at the circuit's ``load.altitude``.
    chamber_pressure_max : float | None
        Cylinder chamber pressure rating, gauge [Pa].
    system_pressure_max : float | None
        Rating of the components on node S (accumulator, valve, lines), gauge [Pa].
    cavitation_pressure_abs : float
        Any node below this absolute pressure is reported as cavitation [Pa abs].  Default
        0 Pa: the linear-compressibility model has no vapour phase, so a pressure at or below
        absolute zero is meaningless (hydsize choice; raise it to the fluid's vapour or
        air-release pressure when known).
    volume_balance_max : float
        Largest acceptable fluid-volume balance residual, relative to the circuit's fluid
        volume [-] (hydsize choice: 1e-6).
    hold_time_min : float | None
        Required hold after a pump loss, ``[accumulator] hold_time`` [s] (failure scenarios).
    """

    settling_time_max: float = 1.0
    reservoir_pressure_max: float | None = None
    pump_inlet_min_abs: float | None = None
    ambient_pressure: float | None = None
    chamber_pressure_max: float | None = None
    system_pressure_max: float | None = None
    cavitation_pressure_abs: float = 0.0
    volume_balance_max: float = 1e-6
    hold_time_min: float | None = None

    def __post_init__(self) -> None:
        for name in ("settling_time_max", "reservoir_pressure_max", "pump_inlet_min_abs",
                     "ambient_pressure", "chamber_pressure_max", "system_pressure_max",
                     "volume_balance_max", "hold_time_min"):
            v = getattr(self, name)
            if v is not None and not (math.isfinite(v) and v > 0):
                raise ParameterError(f"VerificationLimits.{name} = {v!r} must be a positive "
                                     "finite number (SI) or None")
        if not (math.isfinite(self.cavitation_pressure_abs) and self.cavitation_pressure_abs >= 0):
            raise ParameterError("VerificationLimits.cavitation_pressure_abs must be ≥ 0 Pa abs")

    @classmethod
    def thesis(cls) -> VerificationLimits:
        """The thesis's requirements and ratings: t_s = 1 s (docs/model.md §2), Parker 3810041
        2.75 bar maximum (docs/model.md parts table), pump inlet ≥ 0.8 bar abs (Rexroth A10V(S)O
        series 31, RE 92701-01-B p.27, catalog-sources.md; series 52/53 value not found)."""
        return cls(settling_time_max=1.0, reservoir_pressure_max=2.75e5,
                   pump_inlet_min_abs=0.8e5)


@dataclass(frozen=True)
class SolverInfo:
    """How the solution was obtained."""

    method: str
    rtol: float
    atol: float
    max_step: float
    nfev: int
    njev: int
    nlu: int
    nsteps: int
    nrejected: int
    wall_time: float  #: [s] the integration, without compile_time
    success: bool
    message: str
    #: [s] compiling the model or loading it from numba's cache during this run (a first
    #: run on a machine compiles for seconds; later runs load in a fraction of a second)
    compile_time: float = 0.0
    #: [s] processor time of the integration (this process, without compile_time): steadier
    #: than ``wall_time`` on a shared machine (bench/bench_solver.py)
    cpu_time: float = 0.0
    #: factorisations that fell back from the sparse LU to the dense, pivoted one (a
    #: diagonal pivot lost its digits; simulation/linalg.py), of ``nlu``
    nlu_dense: int = 0

    def to_json(self) -> dict[str, Any]:
        return {"method": self.method, "rtol": self.rtol, "atol": self.atol,
                "max_step": self.max_step, "nfev": self.nfev, "njev": self.njev,
                "nlu": self.nlu, "nlu_dense": self.nlu_dense, "nsteps": self.nsteps,
                "nrejected": self.nrejected,
                "wall_time": self.wall_time, "cpu_time": self.cpu_time,
                "compile_time": self.compile_time,
                "success": self.success, "message": self.message}


@dataclass(frozen=True)
class Metric:
    """One scalar result: SI value (None when undefined), SI unit, a note for people."""

    value: float | bool | None
    unit: str
    note: str = ""

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {"value": self.value, "unit": self.unit}
        if self.note:
            d["note"] = self.note
        return d


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """Everything a report needs from one simulation (SI; pressures gauge unless ``_abs``)."""

    time: np.ndarray
    states: np.ndarray
    signals: np.ndarray
    metrics: dict[str, Metric]
    settling_times: list[float | None]
    steady_state_errors: list[float]
    checks: list[Check]
    solver: SolverInfo
    scenario: Any
    initial: str
    parameters: Any
    initial_state: dict[str, float] = field(default_factory=dict)

    @property
    def excluded(self) -> dict[str, str]:
        """Checks the scenario does not judge → the reason it states (shown, not judged)."""
        return dict(getattr(self.scenario, "excluded", ()) or ())

    @property
    def judged(self) -> list[Check]:
        """The checks that decide the verdict: every one but the scenario's exclusions."""
        skip = self.excluded
        return [c for c in self.checks if c.name not in skip]

    @property
    def unknown(self) -> list[str]:
        """Names of the judged checks whose data is unknown (``passed`` None)."""
        return [c.name for c in self.judged if c.passed is None]

    @property
    def passed(self) -> bool:
        """True unless a judged check failed (unknown checks do not fail; see
        :meth:`verdict` for ``--strict``).  Every check that applies to the run is judged
        except those the scenario excludes by name, with its reason (issue 19)."""
        return all(c.passed is not False for c in self.judged)

    def verdict(self, strict: bool = False) -> bool:
        """The run's one verdict: :attr:`passed`, and under ``strict`` no unknown judged
        check (:func:`hydsize.checks.verdict`) — what is shown, the JSON ``"passed"`` and
        the exit status."""
        return verdict(self.passed, self.unknown, strict)

    def state(self, name: str) -> np.ndarray:
        """Time series of the named state (see ``STATE_NAMES``), SI."""
        if name not in STATE_NAMES:
            raise KeyError(f"unknown state {name!r}; states: {', '.join(STATE_NAMES)}")
        return self.states[:, STATE_NAMES.index(name)]

    def signal(self, name: str) -> np.ndarray:
        """Time series of the named derived signal (see ``SIGNAL_NAMES``), SI."""
        if name not in SIGNAL_NAMES:
            raise KeyError(f"unknown signal {name!r}; signals: {', '.join(SIGNAL_NAMES)}")
        return self.signals[:, SIGNAL_NAMES.index(name)]

    @staticmethod
    def state_names() -> tuple[str, ...]:
        return STATE_NAMES

    @staticmethod
    def state_units() -> tuple[str, ...]:
        return STATE_UNITS

    @staticmethod
    def signal_names() -> tuple[str, ...]:
        return SIGNAL_NAMES

    @staticmethod
    def signal_units() -> tuple[str, ...]:
        return SIGNAL_UNITS

    def to_json(self) -> dict[str, Any]:
        """Stable JSON keys (SI): metrics, checks, passed, solver, scenario, initial,
        relief_valve (the static characteristic, :mod:`hydsize.simulation.relief`)."""
        from hydsize.simulation.relief import relief_characteristic

        metrics: dict[str, Any] = {k: m.to_json() for k, m in self.metrics.items()}
        # lists of plain SI floats: seconds (None = never settled) and metres
        metrics["settling_times"] = list(self.settling_times)
        metrics["steady_state_errors"] = list(self.steady_state_errors)
        return {
            "metrics": metrics,
            "checks": [c.to_json() for c in self.checks],
            "passed": self.passed,
            "solver": self.solver.to_json(),
            "scenario": self.scenario.to_json(),
            "initial": self.initial,
            "relief_valve": (relief_characteristic(self.parameters)
                             if self.parameters is not None else None),
        }
