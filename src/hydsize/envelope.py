"""The environment envelope: every verdict at every corner of altitude × fluid temperature
(issue 8 item 4; ``hydsize simulate --envelope``).

The corners are the ends of ``[environment] altitude_range`` and
``fluid_temperature_range`` (docs/requirements.md); an axis without a range keeps the
design's value.  At each corner the ambient pressure follows the altitude (ISA) and the
fluid's density, viscosity and bulk modulus follow its temperature
(:func:`hydsize.simulation.parameters.with_fluid`); all corners run in one call on the batch
engine (:func:`hydsize.batch.run_batch`), so on every core or a Dask cluster alike.

Layer: above :mod:`hydsize.simulation` and :mod:`hydsize.batch`; no files, no pint.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from hydsize.batch import ERROR, OK, Run, RunResult, run_batch
from hydsize.ranges import ALTITUDE, DURATION, LOAD_FORCE, RTOL
from hydsize.simulation.parameters import CircuitParameters, with_fluid
from hydsize.simulation.result import VerificationLimits
from hydsize.simulation.run import DEFAULT_RTOL
from hydsize.simulation.scenarios import Scenario

#: Keys of :attr:`Run.values` naming a corner.
ALTITUDE_KEY = "environment.altitude"
TEMPERATURE_KEY = "environment.fluid_temperature"


@dataclass(frozen=True)
class Corner:
    """One corner of the envelope: altitude [m] and fluid temperature [K] (None: the design's
    fluid properties, no named fluid)."""

    altitude: float
    fluid_temperature: float | None


def envelope_corners(altitude: float, fluid_temperature: float | None, *,
                     altitude_range: tuple[float, float] | None = None,
                     fluid_temperature_range: tuple[float, float] | None = None
                     ) -> list[Corner]:
    """The corners, altitude-major: each range's ends (once if they are equal), or the
    single design value of an axis without a range."""
    alts = sorted(set(altitude_range)) if altitude_range is not None else [altitude]
    temps: list[float | None] = [fluid_temperature]
    if fluid_temperature_range is not None:
        temps = list(sorted(set(fluid_temperature_range)))
    return [Corner(a, t) for a, t in itertools.product(alts, temps)]


@dataclass(frozen=True)
class EnvelopeResult:
    """Every corner with its batch result (same order)."""

    corners: list[Corner]
    results: list[RunResult]

    @property
    def passed(self) -> bool:
        """True when every corner solved and passed every known verdict."""
        return all(r.ok and r.passed for r in self.results)

    def verdict(self, strict: bool = False) -> bool:
        """The envelope's one verdict: :attr:`passed`, and under ``strict`` no corner with an
        unknown verdict (:func:`hydsize.checks.verdict`)."""
        from hydsize.checks import verdict

        return verdict(self.passed, [n for r in self.results for n in r.unknown], strict)

    @property
    def failed_to_run(self) -> list[RunResult]:
        """Corners that did not give metrics (bad input, solver failure, error)."""
        return [r for r in self.results if r.status != OK]

    @property
    def internal_error(self) -> bool:
        """A corner failed for a reason that is neither bad input nor the solver."""
        return any(r.status == ERROR for r in self.results)

    def to_json(self, strict: bool = False) -> dict[str, Any]:
        """Corners with status, verdicts and metrics (SI; temperatures in K); ``"passed"`` is
        :meth:`verdict` under ``strict``."""
        return {
            "passed": self.verdict(strict),
            "corners": [{"altitude": c.altitude, "fluid_temperature": c.fluid_temperature,
                         **r.to_json()} for c, r in zip(self.corners, self.results,
                                                        strict=True)],
        }


def envelope_runs(circuit: CircuitParameters, fluid: str | None, corners: Sequence[Corner],
                  scenario: Scenario, *, limits: VerificationLimits | None = None,
                  duration: float | None = None, initial: str = "equilibrium",
                  load_force: float | None = None, rtol: float = DEFAULT_RTOL) -> list[Run]:
    """One :class:`hydsize.batch.Run` per corner (``run_id`` = corner index).

    The duration, tolerance, load and each corner's altitude are checked against the ranges
    ``simulate`` enforces (:mod:`hydsize.ranges`); :class:`InputError` outside them.
    """
    RTOL.check(rtol, key="rtol")
    DURATION.check(duration, key="duration")
    LOAD_FORCE.check(load_force, key="load")
    if duration is None:
        DURATION.check(scenario.duration, key="scenario",
                       shown=f"{scenario.name}: {scenario.duration:g} s")
    for c in corners:
        ALTITUDE.check(c.altitude, key=ALTITUDE_KEY)
    runs = []
    for i, c in enumerate(corners):
        p = circuit.replace(load={"altitude": c.altitude})
        values = {ALTITUDE_KEY: c.altitude}
        if c.fluid_temperature is not None and fluid is not None:
            p = with_fluid(p, fluid, c.fluid_temperature,
                           key="environment.fluid_temperature_range")
            values[TEMPERATURE_KEY] = c.fluid_temperature
        runs.append(Run(i, p, scenario, limits=limits, duration=duration, initial=initial,
                        load_force=load_force, rtol=rtol, values=values))
    return runs


def simulate_envelope(circuit: CircuitParameters, fluid: str | None,
                      corners: Sequence[Corner], scenario: Scenario, *,
                      executor: Any = None, jobs: int | None = None,
                      **run_options: Any) -> EnvelopeResult:
    """Simulate every corner in one batch (``executor``/``jobs`` as
    :func:`hydsize.batch.run_batch`; ``run_options`` as :func:`envelope_runs`)."""
    runs = envelope_runs(circuit, fluid, corners, scenario, **run_options)
    if jobs is None and executor is None:
        jobs = max(1, min(len(runs), _cpu_count()))
    results = run_batch(runs, executor=executor, jobs=jobs)
    return EnvelopeResult(list(corners), results)


def _cpu_count() -> int:
    import os

    return os.cpu_count() or 1
