"""Simulate a design in time and verify it (``hydsize simulate``; docs/simulation.md).

:func:`prepare` makes every check a simulation of a design needs — the option ranges, the
scenario and its events, the reference inside the stroke, the fluid at its temperature —
and returns the :class:`PreparedRun` (circuit, scenario, limits) that :func:`simulate`
solves once and :func:`envelope` at every corner of the environment envelope.  A further
kind of run of the same design starts from :func:`prepare` too: the assumption ledger
(:mod:`hydsize.workflows.assumptions`; ``SimulateOptions(assumptions=True)``, ``hydsize
simulate --assumptions``).

The verdict of every result is one (:func:`hydsize.checks.verdict`): what the command line
shows, what ``to_json()`` writes as ``"passed"`` and the exit status, with and without
``strict``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError
from hydsize.ranges import ALTITUDE, DURATION, LOAD_FORCE, RTOL
from hydsize.workflows.values import (
    QuantityLike,
    choice,
    quantity,
    temperature,
)

if TYPE_CHECKING:
    from hydsize.assumptions import LedgerResult
    from hydsize.envelope import EnvelopeResult
    from hydsize.io.design_file import LoadedDesign
    from hydsize.simulation.parameters import CircuitParameters
    from hydsize.simulation.result import SimulationResult, VerificationLimits
    from hydsize.simulation.scenarios import Scenario


class InitialState(StrEnum):
    """Where a simulation starts."""

    EQUILIBRIUM = "equilibrium"  #: the computed pressurised static equilibrium
    STARTUP = "startup"          #: at rest, with the pump starting


#: Initial states and what they mean (documentation and --help).
INITIAL_STATES: dict[str, str] = {
    InitialState.EQUILIBRIUM: "the computed pressurised static equilibrium (default)",
    InitialState.STARTUP: "at rest, with the pump starting",
}
SUMMARY_JSON = "summary.json"


@dataclass(frozen=True)
class SimulateOptions:
    """Options of :func:`simulate` and :func:`envelope`, SI (checked when made).

    Attributes
    ----------
    scenario : str or Scenario
        ``step`` (the step train of docs/model.md §4), ``aileron``, ``aileron-full``, a
        bundled failure scenario, a scenario TOML or reference CSV file, or a
        :class:`~hydsize.simulation.scenarios.Scenario`.
    events : tuple of str
        Timed events added to the scenario (``"pump-stop at 3 s"``; docs/simulation.md §10).
    duration : float, optional
        Simulated time [s], :data:`hydsize.ranges.DURATION` (above 0 and at most 3600 s;
        default: the scenario's).
    load : float, optional
        Constant external load [N], :data:`hydsize.ranges.LOAD_FORCE` (0 … 100 MN;
        default: the design's).
    initial : InitialState
        Start from the pressurised equilibrium, or from rest with the pump starting.
    rtol : float, optional
        Solver relative tolerance [-], :data:`hydsize.ranges.RTOL` (1e-10 … 1e-2; default
        ``hydsize.simulation.run.DEFAULT_RTOL``).
    altitude : float, optional
        Altitude of operation [m], :data:`hydsize.ranges.ALTITUDE` (−500 … 20 000; default:
        the design's).
    fluid_temperature : float, optional
        Fluid temperature [K]: the design's named fluid at it (default: the design's).
    out : Path, optional
        A new folder for the time series (CSV) and the plots (PNG); one run only.
    assumptions : bool
        Also run the assumption ledger (:mod:`hydsize.workflows.assumptions`): every
        assumed parameter of the design's ``[assumptions]`` at each end of its range, one at
        a time and the adverse combination; a flip fails only under ``strict``.
    strict : bool
        Verdicts whose limit is unknown, and a flip of the ledger, count as failures.
    """

    scenario: str | Scenario = "step"
    events: tuple[str, ...] = ()
    duration: float | None = None
    load: float | None = None
    initial: InitialState = InitialState.EQUILIBRIUM
    rtol: float | None = None
    altitude: float | None = None
    fluid_temperature: float | None = None
    out: Path | None = None
    assumptions: bool = False
    strict: bool = False
    force: bool = False  #: replace an existing ``out`` folder (else it is refused)

    def __post_init__(self) -> None:
        object.__setattr__(self, "initial",
                           choice(InitialState, self.initial, "initial", "initial state"))
        if isinstance(self.scenario, PathLike):
            object.__setattr__(self, "scenario", str(self.scenario))
        object.__setattr__(self, "events", tuple(self.events))
        RTOL.check(self.rtol, key="rtol")
        DURATION.check(self.duration, key="duration")
        LOAD_FORCE.check(self.load, key="load")
        ALTITUDE.check(self.altitude, key="altitude")

    @classmethod
    def from_values(cls, *, scenario: str | PathLike[str] | Scenario = "step",
                    events: Sequence[str] = (), duration: QuantityLike | None = None,
                    load: QuantityLike | None = None, initial: str = "equilibrium",
                    rtol: float | None = None, altitude: QuantityLike | None = None,
                    fluid_temperature: QuantityLike | None = None,
                    out: str | PathLike[str] | None = None, assumptions: bool = False,
                    strict: bool = False) -> SimulateOptions:
        """Options from the values people write: ``duration="12 s"``, ``load="5 kN"``,
        ``altitude="33000 ft"``, ``fluid_temperature="-40 degC"`` (with its scale: a bare
        number is refused), or SI floats; a value out of its range is named as written."""
        initial = choice(InitialState, initial, "initial", "initial state")
        RTOL.check(rtol, key="rtol")
        dur = DURATION.check(quantity(duration, "s", "duration"), key="duration",
                             shown=duration)
        force = LOAD_FORCE.check(quantity(load, "N", "load", allow_zero=True,
                                          allow_negative=True), key="load", shown=load)
        alt = ALTITUDE.check(quantity(altitude, "m", "altitude", allow_zero=True,
                                      allow_negative=True), key="altitude", shown=altitude)
        return cls(
            scenario=str(scenario) if isinstance(scenario, PathLike) else scenario,
            events=tuple(events), duration=dur, load=force, initial=initial, rtol=rtol,
            altitude=alt, fluid_temperature=temperature(fluid_temperature, "fluid_temperature"),
            out=None if out is None else Path(out), assumptions=assumptions, strict=strict)


@dataclass(frozen=True, eq=False)
class PreparedRun:
    """A checked simulation of a design: what :func:`simulate` solves."""

    design: LoadedDesign
    circuit: CircuitParameters   #: at the options' altitude and fluid temperature
    scenario: Scenario           #: with the options' events
    limits: VerificationLimits
    options: SimulateOptions

    @property
    def rtol(self) -> float:
        from hydsize.simulation.run import DEFAULT_RTOL

        return self.options.rtol if self.options.rtol is not None else DEFAULT_RTOL

    @property
    def fluid_temperature(self) -> float | None:
        """The fluid temperature simulated [K] (None: the design's fluid properties)."""
        t = self.options.fluid_temperature
        return t if t is not None else self.design.requirements.fluid_temperature


def scenario_for(scenario: str | PathLike[str] | Scenario, max_step: float) -> Scenario:
    """The scenario a person names (a profile, a bundled failure scenario, a scenario TOML
    or CSV file; :func:`hydsize.simulation.scenarios.scenario_named`) with the design's
    largest step ``max_step`` [m], or a Scenario as it is."""
    from hydsize.simulation.scenarios import Scenario, scenario_named

    if isinstance(scenario, Scenario):
        return scenario
    return scenario_named(str(scenario), max_step, key="scenario")


def prepare(design: LoadedDesign, options: SimulateOptions | None = None) -> PreparedRun:
    """Every check of a simulation of ``design``, before anything runs.

    Raises
    ------
    InputError
        An unknown scenario or a bad scenario file; a reference that leaves the simulated
        cylinder's stroke; a scenario longer than :data:`hydsize.ranges.DURATION` without a
        ``duration``; an event outside the simulated time; a fluid temperature without a
        named fluid, or outside the fluid's data; a design that lacks a parameter.
    """
    from hydsize.design import verification_limits

    options = options or SimulateOptions()
    req = design.requirements
    circuit = design.circuit()
    if options.altitude is not None:
        circuit = circuit.replace(load={"altitude": options.altitude})
    temp = options.fluid_temperature
    if temp is not None:
        if req.fluid_name is None:
            raise InputError("`fluid_temperature` needs a named fluid",
                             key="fluid_temperature", value=f"{temp:g} K",
                             hint='Add [environment] fluid = "MIL-PRF-5606" (or another, '
                                  "docs/requirements.md) to the requirements")
        from hydsize.simulation.parameters import with_fluid

        circuit = with_fluid(circuit, req.fluid_name, temp, key="fluid_temperature")
    sc = scenario_for(options.scenario, req.max_step)
    shown = options.scenario if isinstance(options.scenario, str) else sc.name
    dur = options.duration
    if dur is None and sc.duration > DURATION.high:
        raise InputError("the scenario lasts longer than hydsize simulates", key="scenario",
                         value=f"{shown}: {sc.duration:g} s",
                         expected=f"at most {DURATION.high:g} s; pass `duration` to simulate "
                                  "its beginning (docs/cli.md §3)")
    half = circuit.cylinder.stroke / 2
    reach = float(abs(sc.position).max())
    if reach > half:
        raise InputError(
            "the reference leaves the cylinder's stroke", file=design.file, key="scenario",
            option=True, value=f"{shown}: |x_ref| up to {reach * 1e3:g} mm",
            expected=f"at most half the stroke ({half * 1e3:g} mm) from mid-stroke "
                     "(simulation.cylinder.stroke)")
    limits = verification_limits(req, design.parts)
    if options.events:
        from hydsize.simulation.events import check_times, parse_events

        evs = parse_events(options.events, key="event")
        check_times(evs, dur if dur is not None else sc.duration, key="event")
        sc = sc.with_events(evs)
    if dur is not None and sc.events:
        from hydsize.simulation.events import check_times

        check_times(sc.events, dur, key="duration")
    if options.assumptions:  # each stored range around this run's nominal values
        from hydsize.simulation.parameters import assumed_parameters

        assumed_parameters(circuit, design.assumptions, file=design.file)
    return PreparedRun(design, circuit, sc, limits, options)


@dataclass(frozen=True, eq=False)
class SimulateResult:
    """One simulation of a design: the simulator's result, the files written and, with
    ``assumptions``, the assumption ledger."""

    run: PreparedRun
    result: SimulationResult
    written: list[Path] = field(default_factory=list)
    ledger: LedgerResult | None = None

    @property
    def passed(self) -> bool:
        """No judged verdict fails (unknown ones do not fail; a scenario's exclusions are
        not judged)."""
        return self.result.passed

    @property
    def unknown(self) -> list[str]:
        """Judged verdicts whose limit is unknown."""
        return self.result.unknown

    @property
    def flipped(self) -> bool:
        """The ledger ran and an assumption (or a combination) flips a verdict."""
        return self.ledger is not None and not self.ledger.robust

    @property
    def flip_fails(self) -> bool:
        """A flip of the ledger fails the result: under ``strict`` only."""
        return self.run.options.strict and self.flipped

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): passed, and under ``strict``
        nothing unknown and no flip of the ledger — what is shown, the JSON ``"passed"``
        and the exit status 0."""
        strict = self.run.options.strict
        return self.result.verdict(strict) and not self.flip_fails

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize simulate --json`` prints (SI; ``"passed"`` is :attr:`accepted`)."""
        req = self.run.design.requirements
        doc = self.result.to_json()
        doc["passed"] = self.accepted
        doc["design"] = self.run.design.file
        doc["outputs"] = [str(p) for p in self.written]
        doc["unknown"] = self.unknown
        doc["strict"] = self.run.options.strict
        if self.ledger is not None:
            doc["assumptions"] = self.ledger.to_json()
        fluid = self.run.circuit.fluid
        doc["fluid"] = {"name": req.fluid_name, "temperature": self.run.fluid_temperature,
                        **{k: getattr(fluid, k) for k in
                           ("density", "kinematic_viscosity", "bulk_modulus")}}
        return doc


def simulate(design: LoadedDesign, options: SimulateOptions | None = None, *,
             progress: Callable[[float], None] | None = None) -> SimulateResult:
    """Simulate ``design`` once and verify it; write ``options.out`` when given; with
    ``options.assumptions`` run the assumption ledger of the design's stored ranges on the
    same scenario and options (:func:`hydsize.workflows.assumptions.ledger`).

    ``progress`` is called with the fraction simulated (0 … 1) of the nominal run.

    Raises
    ------
    InputError
        As :func:`prepare`; an output folder that exists already.
    SimulationError
        The solver failed (the message names the design, the time and the state).
    """
    from hydsize.errors import SimulationError

    options = options or SimulateOptions()
    if options.out is not None:
        from hydsize.io.folders import check_new_folder

        check_new_folder(options.out, parent_must_exist=False, force=options.force,
                         marker=SUMMARY_JSON)
    run = prepare(design, options)
    import hydsize.simulation  # its simulate is looked up when called (tests replace it)

    try:
        result = hydsize.simulation.simulate(
            run.circuit, run.scenario, rtol=run.rtol, initial=options.initial.value,
            duration=options.duration, load_force=options.load, limits=run.limits,
            progress=progress)
    except SimulationError as exc:
        raise SimulationError(f"{design.file}: {exc}") from None
    written = write_outputs(result, options.out) if options.out is not None else []
    led = None
    if options.assumptions:
        from hydsize.workflows.assumptions import ledger

        led = ledger(run)
    return SimulateResult(run, result, written, led)


def write_outputs(result: SimulationResult, out_dir: Path) -> list[Path]:
    """Write ``timeseries.csv`` (SI, ``name [unit]`` header), ``summary.json`` and the PNG
    plots into ``out_dir``, atomically (an existing folder is replaced only once the new
    one is complete).  Returns the paths written."""
    import json

    from hydsize.io.folders import write_folder
    from hydsize.io.timeseries import CSV_NAME, timeseries_csv
    from hydsize.report.figures import figure_bytes
    from hydsize.report.figures.simulation import standard_figures

    files: dict[str, str | bytes] = {CSV_NAME: timeseries_csv(result),
                                     SUMMARY_JSON: json.dumps(result.to_json(), indent=2)}
    for name, fig in standard_figures(result):
        files[name] = figure_bytes(fig, "png")
    return write_folder(Path(out_dir), files)


@dataclass(frozen=True, eq=False)
class EnvelopeRun:
    """Every corner of the environment envelope of a design."""

    run: PreparedRun
    result: EnvelopeResult

    @property
    def passed(self) -> bool:
        """Every corner solved and passed every known verdict."""
        return self.result.passed

    @property
    def accepted(self) -> bool:
        """The one verdict: :attr:`passed`, and under ``strict`` no corner with an unknown
        verdict (:meth:`hydsize.envelope.EnvelopeResult.verdict`)."""
        return self.result.verdict(self.run.options.strict)

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize simulate --envelope --json`` prints (SI; temperatures in K)."""
        strict = self.run.options.strict
        return self.result.to_json(strict) | {"design": self.run.design.file,
                                              "strict": strict}


def envelope(design: LoadedDesign, options: SimulateOptions | None = None, *,
             executor: Any = None, jobs: int | None = None) -> EnvelopeRun:
    """Simulate every corner of the requirements' altitude_range × fluid_temperature_range
    in one batch (``executor``/``jobs`` as :func:`hydsize.batch.run_batch`).

    A corner that cannot run is a row of the result (its status and message), not an
    error.

    Raises
    ------
    InputError
        As :func:`prepare`; ``out`` or ``assumptions`` given (an envelope has several
        runs); requirements without an envelope.
    """
    from hydsize.envelope import envelope_corners, simulate_envelope

    options = options or SimulateOptions()
    if options.assumptions:
        import dataclasses

        prepare(design, dataclasses.replace(options, assumptions=False))
        raise InputError("`assumptions` runs one design's ledger; an envelope has several "
                         "corners", key="assumptions",
                         hint="Drop `envelope`, or run the ledger at one corner with "
                              "`altitude` and `fluid_temperature`")
    run = prepare(design, options)
    req = design.requirements
    if options.out is not None:
        raise InputError("`out` writes one run's time series; an envelope has several",
                         key="out", hint="Drop `out`, or simulate one corner with "
                         "`altitude` and `fluid_temperature`")
    if req.altitude_range is None and req.fluid_temperature_range is None:
        raise InputError("the requirements give no envelope", key="envelope",
                         hint="Add [environment] altitude_range = [\"0 m\", \"10000 m\"] "
                              "and/or fluid_temperature_range = [\"-40 degC\", \"100 degC\"]")
    corners = envelope_corners(
        run.circuit.load.altitude, run.fluid_temperature,
        altitude_range=req.altitude_range, fluid_temperature_range=req.fluid_temperature_range)
    result = simulate_envelope(run.circuit, req.fluid_name, corners, run.scenario,
                               limits=run.limits, duration=options.duration,
                               initial=options.initial.value, load_force=options.load,
                               rtol=run.rtol, executor=executor, jobs=jobs)
    return EnvelopeRun(run, result)
