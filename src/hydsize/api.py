"""The public Python API: requirements → sized design → simulation, in a few calls.

A thin veneer over :mod:`hydsize.workflows`, the functions the command line calls too, so
a script and ``hydsize size|check|simulate|...`` give the same numbers and refuse the same
input with the same message (the API's names the argument, ``duration``, where the CLI
shows its option, ``--duration``)::

    import hydsize

    req = hydsize.example("thesis")                 # or hydsize.read_requirements("req.toml")
    design = hydsize.size(req)                      # sizing + part selection (hydsize size)
    design.write("design.toml")                     # the design file (hydsize size -o)
    result = design.simulate("step", duration="12 s")   # hydsize simulate
    result.metrics["settling_time"].value           # SI float [s]
    hydsize.check(design).passed                    # hydsize check

Quantities in, SI out: where a person writes a value (a requirement, a duration, a load)
the API accepts a string with units (``"12 s"``), a pint quantity, or a plain float that
is already in SI; results are SI floats with their unit named, as in the JSON output.
Pressures are gauge unless a name ends in ``_abs``.  Errors are
:class:`hydsize.errors.HydsizeError` subclasses with one message naming the key, the
value and what was expected.

This module imports the workflows, and through them the sizing, catalogue and simulation
layers, only when a function needs them, so ``import hydsize`` stays cheap.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

from hydsize.errors import InputError
from hydsize.simulation.scenario_names import PROFILES
from hydsize.workflows.inputs import RequirementsFile
from hydsize.workflows.simulate import INITIAL_STATES as INITIAL_STATES  # what simulate knows
from hydsize.workflows.values import QuantityLike

if TYPE_CHECKING:  # for annotations only; imported lazily at run time
    import numpy as np
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from hydsize.analysis.analyze import AnalysisResult
    from hydsize.assumptions import LedgerResult
    from hydsize.catalog.loader import Catalog
    from hydsize.catalog.schema import Part
    from hydsize.catalog.select import DesignSelection
    from hydsize.checks import Check
    from hydsize.design_check import CheckReport
    from hydsize.envelope import EnvelopeResult
    from hydsize.export.hopsan import HopsanExport
    from hydsize.io.design_file import LoadedDesign
    from hydsize.requirements import Requirements
    from hydsize.simulation.parameters import CircuitParameters
    from hydsize.simulation.result import SimulationResult, SolverInfo
    from hydsize.simulation.scenarios import Scenario
    from hydsize.workflows.report import ReportResult
    from hydsize.workflows.size import SizeResult
    from hydsize.workflows.sweep import SweepResult
    from hydsize.workflows.verify import VerifyResult

__all__ = [
    "Design", "RequirementsFile", "SimulationRun", "TimeSeries", "Value",
    "check", "example", "load_catalog", "load_design", "read_requirements", "size", "verify",
]

StrPath = str | PathLike[str]
#: Scenario names :meth:`Design.simulate` knows (or a CSV path, or a Scenario).
SCENARIOS: dict[str, str] = PROFILES


# --------------------------------------------------------------------------- values


@dataclass(frozen=True)
class Value:
    """An SI value with its SI unit, as the JSON output writes it (``{"value", "unit"}``).

    ``value`` is a float (None when undefined, a bool for yes/no metrics); ``note`` says
    what it is where the name does not (``"gauge"``, ``"ABSOLUTE ..."``).
    """

    value: float | bool | None
    unit: str
    note: str = ""

    def __float__(self) -> float:
        """Return the SI value as a float (NaN when undefined)."""
        return math.nan if self.value is None else float(self.value)

    def to(self, unit: str) -> float:
        """Return the value converted to ``unit`` (e.g. ``"bar"``, ``"L/min"``)."""
        from hydsize.units import to_unit

        if self.value is None or isinstance(self.value, bool):
            raise ValueError(f"{self.value!r} has no unit to convert")
        return to_unit(float(self.value), self.unit, unit)

    def to_json(self) -> dict[str, Any]:
        """Return ``{"value", "unit"}`` (and ``"note"`` when there is one), as the JSON output writes it."""
        d: dict[str, Any] = {"value": self.value, "unit": self.unit}
        if self.note:
            d["note"] = self.note
        return d


# --------------------------------------------------------------------------- requirements


def read_requirements(path: StrPath) -> RequirementsFile:
    """Read and validate a requirements TOML file (docs/requirements.md).

    Raises
    ------
    InputError
        Naming the file, the key, the value and what was expected.
    """
    from hydsize.workflows.inputs import read_requirements as _read

    return _read(path)


def example(name: str = "thesis") -> RequirementsFile:
    """Return a bundled example's requirements (``hydsize example --help`` lists them).

    ``"thesis"``, ``"thesis-as-built"``, ``"spoiler"``, ``"light-jet-aileron"``,
    ``"uav-rudder"``, ``"nose-wheel-steering"``.
    """
    from hydsize.workflows.inputs import example_requirements

    return example_requirements(name)


def load_catalog(*paths: StrPath, bundled: bool = True) -> Catalog:
    """Load the bundled catalogues plus user catalogue files or folders (``--catalog``)."""
    from hydsize.catalog import load_catalog as _load

    return _load([Path(p) for p in paths], bundled=bundled)


def _as_catalog(catalogs: Catalog | Sequence[StrPath] | None) -> Catalog:
    from hydsize.workflows.inputs import catalog_of

    return catalog_of(catalogs)


# --------------------------------------------------------------------------- design


class Design:
    """A design: requirements, sizing, one part per role and every simulation parameter.

    Made by :func:`size` (then :attr:`selection` holds the whole selection, as
    ``hydsize size`` prints it) or read by :func:`load_design` (:attr:`selection` is None;
    :func:`check` re-evaluates the parts).
    """

    def __init__(self, loaded: LoadedDesign, *, sized: SizeResult | None = None,
                 catalog: Catalog | None = None) -> None:
        self._loaded = loaded
        self._sized = sized
        self._built = sized.built if sized is not None else None
        self._catalog = catalog if catalog is not None or sized is None else sized.catalog
        self._evaluated: DesignSelection | None = None

    # -- what it is
    @property
    def file(self) -> str:
        """The design file, or ``<example NAME>`` / the requirements' source."""
        return self._loaded.file

    @property
    def requirements(self) -> Requirements:
        """The design's requirements, SI."""
        return self._loaded.requirements

    @property
    def parts(self) -> dict[str, Part]:
        """Role → the part in the design (the chosen one, or the closest candidate)."""
        return dict(self._loaded.parts)

    @property
    def part_ids(self) -> dict[str, str]:
        """Role → part id."""
        return {role: p.id for role, p in self._loaded.parts.items()}

    @property
    def sizing(self) -> dict[str, Value]:
        """The sizing results (docs/model.md §2) with the keys of ``hydsize size --json``."""
        from hydsize.sizing import SIZING_UNITS

        return {k: Value(v, SIZING_UNITS[k]) for k, v in self._loaded.sizing.items()}

    @property
    def selection(self) -> DesignSelection | None:
        """The whole selection (every candidate with its criteria) when made by :func:`size`."""
        return self._built.selection if self._built is not None else None

    @property
    def unmet_roles(self) -> list[str]:
        """Roles no part meets, filled with the closest candidate."""
        return list(self._loaded.header.get("unmet_roles", []))

    @property
    def passed(self) -> bool:
        """The selection's verdict: every role has a part that fails no criterion."""
        if self._built is not None:
            return bool(self._built.selection.passed)
        return bool(self._loaded.header.get("selection_passed", False))

    @property
    def missing_parameters(self) -> dict[str, str]:
        """Simulation parameters no part or default gives (``"section.field"`` → why)."""
        return dict(self._loaded.header.get("missing_simulation_parameters", {}))

    def criteria(self, role: str) -> list[Check]:
        """Return every selection criterion of the design's ``role`` part.

        Evaluated as ``hydsize check`` does (SI value, limit and unit; ``passed`` None when
        unknown).
        """
        from hydsize.workflows.catalog import check_role

        check_role(role)
        if self._evaluated is None:
            from hydsize.catalog.select import evaluate_parts

            self._evaluated = evaluate_parts(self._loaded.requirements, self._loaded.parts,
                                             self._loaded.settings)
        e = self._evaluated.roles[role].evaluation
        return list(e.checks) if e is not None else []

    def criterion(self, role: str, name: str) -> Check:
        """One criterion of :meth:`criteria`, e.g. ``criterion("servo_valve", "kv_band")``."""
        checks = self.criteria(role)
        for c in checks:
            if c.name == name:
                return c
        raise KeyError(f"{role} has no criterion {name!r}; it has "
                       + ", ".join(c.name for c in checks))

    def circuit(self) -> CircuitParameters:
        """Every simulation parameter, SI (docs/model.md §3.9)."""
        return self._loaded.circuit()

    def to_json(self) -> dict[str, Any]:
        """Return what ``hydsize size --json`` prints (a design made by :func:`size`).

        Without the exit-status keys ``unknown`` and ``strict``.
        """
        if self._sized is None:
            raise InputError("a design read from a file has no selection to print",
                             file=self.file, hint="Use hydsize.check(design).to_json()")
        doc = self._sized.to_json()
        return {k: v for k, v in doc.items() if k not in ("unknown", "strict")}

    def __repr__(self) -> str:
        """Return ``<hydsize.Design FILE: role=id, ...; passed=...>``."""
        ids = ", ".join(f"{r}={i}" for r, i in self.part_ids.items())
        return f"<hydsize.Design {self.file}: {ids}; passed={self.passed}>"

    # -- what it does
    def write(self, path: StrPath) -> Path:
        """Write the design file (``hydsize size -o``), atomically; returns the path."""
        from hydsize.io.design_file import write_design

        if self._built is None:
            raise InputError("write a design made by hydsize.size(); this one is a file "
                             "already", file=self.file)
        p = Path(path)
        write_design(p, self._built.document)
        return p

    def check(self, catalogs: Catalog | Sequence[StrPath] | None = None) -> CheckReport:
        """Re-check every criterion of every part (``hydsize check``); see :func:`check`."""
        return check(self, catalogs)

    def analyze(self, *, position: QuantityLike | None = None,
                load: QuantityLike | None = None,
                step: QuantityLike | None = None) -> AnalysisResult:
        """Linearise the circuit at its hold equilibrium (``hydsize analyze``; docs/analysis.md).

        The result holds modes, closed-loop bandwidth, margins, linear vs nonlinear step.

        ``position`` (from mid-stroke, default 0), ``load`` (default: the design's) and
        ``step`` (default: x_st) take strings with units, pint quantities or SI floats,
        within the ranges of ``hydsize analyze`` (docs/cli.md §3).
        The result has ``.passed``, ``.checks``, ``.modes``, ``.bandwidth`` [rad/s],
        ``.margins`` and ``.to_json()`` (what ``analyze --json`` prints).
        """
        from hydsize.workflows.analyze import AnalyzeOptions, analyze

        options = AnalyzeOptions.from_values(position=position, load=load, step=step)
        return analyze(self._loaded, options).result

    def simulate(
        self,
        scenario: str | StrPath | Scenario = "step",
        *,
        duration: QuantityLike | None = None,
        load: QuantityLike | None = None,
        initial: Literal["equilibrium", "startup"] = "equilibrium",
        rtol: float | None = None,
        events: Sequence[str] = (),
        altitude: QuantityLike | None = None,
        fluid_temperature: QuantityLike | None = None,
        assumptions: bool = False,
        progress: Callable[[float], None] | None = None,
    ) -> SimulationRun:
        """Simulate the circuit in time and verify it (``hydsize simulate``).

        Parameters
        ----------
        scenario : str | path | Scenario
            ``"step"`` (the step train of docs/model.md §4), ``"aileron"``,
            ``"aileron-full"``, a bundled failure scenario (``"pump-failure"``, ...), a
            scenario TOML file, a CSV file ``time [s], position [mm][, load [N]]``, or a
            :class:`hydsize.simulation.Scenario`.
        duration : quantity, optional
            Simulated time (``"12 s"``; a float is seconds), at most 3600 s; default: the
            scenario's.
        load : quantity, optional
            Constant external load (``"5 kN"``; a float is newtons), 0 … 100 MN; default:
            the design's.
        initial : "equilibrium" | "startup"
            Start from the pressurised equilibrium, or from rest with the pump starting.
        rtol : float, optional
            Solver relative tolerance [-], 1e-10 … 1e-2 (default
            ``hydsize.simulation.run.DEFAULT_RTOL``).
        events : sequence of str
            Timed events added to the scenario (``"pump-stop at 3 s"``; docs/simulation.md
            §10), as ``--event``.
        altitude, fluid_temperature : quantity, optional
            Altitude of operation (``"10000 m"``) and fluid temperature (``"-40 degC"``, with
            its scale: the design's named fluid at it; a float is kelvin); default: the
            design's.
        assumptions : bool
            Also run the assumption ledger (``--assumptions``): every assumed parameter of
            the design's ``[assumptions]`` at each end of its range, one at a time and the
            adverse combination; the result's :attr:`SimulationRun.assumptions` says which
            verdict it flips and where.
        progress : callable, optional
            Called with the fraction done (0…1).

        The option ranges are those of ``hydsize simulate`` (docs/cli.md §3).

        Raises
        ------
        InputError
            For an unknown scenario or initial state, a bad quantity, a value outside
            ``simulate``'s ranges (:mod:`hydsize.ranges`, docs/cli.md §3), a reference that
            leaves the cylinder's stroke, a bad stored range (with ``assumptions``).
        SimulationError
            When the solver fails (the message names the design, the time and the state).
        """
        from hydsize.workflows.simulate import SimulateOptions
        from hydsize.workflows.simulate import simulate as _simulate

        options = SimulateOptions.from_values(
            scenario=scenario, events=events, duration=duration, load=load, initial=initial,
            rtol=rtol, altitude=altitude, fluid_temperature=fluid_temperature,
            assumptions=assumptions)
        run = _simulate(self._loaded, options, progress=progress)
        return SimulationRun(run.result, design=self, assumptions=run.ledger)

    def envelope(
        self,
        scenario: str | StrPath | Scenario = "step",
        *,
        duration: QuantityLike | None = None,
        load: QuantityLike | None = None,
        initial: Literal["equilibrium", "startup"] = "equilibrium",
        rtol: float | None = None,
        events: Sequence[str] = (),
        altitude: QuantityLike | None = None,
        fluid_temperature: QuantityLike | None = None,
        jobs: int | None = None,
    ) -> EnvelopeResult:
        """Simulate every corner of the environment's ranges in one batch (``hydsize simulate --envelope``).

        The corners are those of the requirements' ``[environment]`` altitude_range ×
        fluid_temperature_range.

        The arguments are :meth:`simulate`'s; ``jobs`` simulations run in parallel
        (default: one per corner, up to the cores).  The result has ``.passed``,
        ``.corners``, ``.results`` (one batch result per corner: status, metrics, verdicts)
        and ``.to_json()``.
        """
        from hydsize.workflows.simulate import SimulateOptions, envelope

        options = SimulateOptions.from_values(
            scenario=scenario, events=events, duration=duration, load=load, initial=initial,
            rtol=rtol, altitude=altitude, fluid_temperature=fluid_temperature)
        return envelope(self._loaded, options, jobs=jobs).result

    def sweep(
        self,
        spec: StrPath | None = None,
        *,
        vary: Sequence[str] = (),
        out: StrPath | None = None,
        resume: bool = False,
        jobs: int | None = None,
        scheduler: str | None = None,
        plots: bool = True,
    ) -> SweepResult:
        """Run many simulations of the design with parameters varied (``hydsize sweep``; docs/sweep.md).

        The design of the sweep is a grid, Monte Carlo, a Latin hypercube or a Sobol' design.

        Parameters
        ----------
        spec : path, optional
            A sweep spec file (docs/sweep.md §1).
        vary : sequence of str
            Varied parameters in the short form of ``--vary``
            (``"simulation.fluid.bulk_modulus=1.0 GPa..1.6 GPa:4"``); each replaces the
            spec's entry of the same key.  A spec, ``vary`` or both.
        out : path, optional
            The results folder, new (default ``SPEC-sweep`` or ``sweep``): ``runs.csv``,
            ``summary.json``, ``sweep.json``, the plots.
        resume : bool
            Continue the interrupted sweep in ``out``.
        jobs, scheduler
            Local worker processes (default every core; 1 in this process), or a Dask
            scheduler's address.
        plots : bool
            Write the PNG plots.

        The result has ``.passed`` (every run solved and passed), ``.outcome`` (``.results``
        one row per run, ``.summary``, ``.files``) and ``.to_json()`` (``sweep --json``).
        """
        from hydsize.workflows.sweep import SweepOptions
        from hydsize.workflows.sweep import sweep as _sweep

        options = SweepOptions(spec=None if spec is None else Path(spec), vary=tuple(vary),
                               jobs=jobs, scheduler=scheduler,
                               out=None if out is None else Path(out), resume=resume,
                               plots=plots)
        return _sweep(self._loaded, options)

    def report(self, path: StrPath, *, format: Literal["html", "md"] = "html",
               catalogs: Catalog | Sequence[StrPath] | None = None) -> ReportResult:
        """Write the calculation sheet (``hydsize report``; docs/report.md).

        Requirements, sizing step by step, selection, parts with sources, simulation
        verdicts and plots, linear analysis, provenance — one self-contained HTML file, or
        Markdown with its PNGs in ``<stem>_files/``.

        The selection is re-run on ``catalogs`` (default: the design's, or the bundled
        ones).  The result has ``.passed`` (no verdict in the sheet fails), ``.unknown``,
        ``.written`` (the paths) and ``.sheet`` (every section, table and figure).
        """
        from hydsize.workflows.report import (
            ReportOptions,
            report,
            sheet_input_built,
            sheet_input_from_file,
        )

        options = ReportOptions(output=Path(path), format=format)  # type: ignore[arg-type]
        source = (sheet_input_built(self._built.document, self.file) if self._built is not None
                  else sheet_input_from_file(Path(self.file)))
        cat = self._catalog if catalogs is None and self._catalog is not None else \
            _as_catalog(catalogs)
        return report(source, cat, options)

    def export_hopsan(self, path: StrPath, scenario: str | StrPath = "step", *,
                      strict: bool = False) -> HopsanExport:
        """Write a Hopsan model of the design (``hydsize export --hopsan``, docs/export.md).

        The model is built from Hopsan's default component library, follows ``scenario``
        (``"step"``, ``"aileron"``, ``"aileron-full"`` or a CSV file) and starts at the
        pressurised hold; the file is written atomically.  The result holds the .hmf text,
        the variable mapping (``to_json()``) and every difference from hydsize's model.
        With ``strict`` a part with no Hopsan equivalent raises :class:`InputError`.
        """
        from hydsize.workflows.export import ExportOptions, export

        options = ExportOptions(hopsan=Path(path), scenario=str(scenario), strict=strict)
        return export(self._loaded, options).exported


def size(requirements: RequirementsFile | StrPath,
         catalogs: Catalog | Sequence[StrPath] | None = None, *,
         custom: bool = True) -> Design:
    """Size the system and select its parts (``hydsize size``; docs/model.md §2).

    Parameters
    ----------
    requirements : RequirementsFile | path
        From :func:`read_requirements` or :func:`example`, or a requirements file's path.
    catalogs : Catalog | sequence of paths, optional
        User catalogue files or folders added to the bundled ones (``--catalog``), or a
        :class:`~hydsize.catalog.Catalog` from :func:`load_catalog`.
    custom : bool
        A reservoir or accumulator role no catalogue part fills gets a part designed to a
        procurement specification (docs/catalogs.md "Parts designed to specification");
        False: catalogue parts only (``--no-custom``).

    The design is complete even when no part meets a role (the closest candidate is used;
    :attr:`Design.passed` is then False and :attr:`Design.unmet_roles` names the roles).
    """
    from hydsize.workflows.size import SizeOptions
    from hydsize.workflows.size import size as _size

    req = requirements if isinstance(requirements, RequirementsFile) else \
        read_requirements(requirements)
    sized = _size(req, _as_catalog(catalogs), SizeOptions(custom=custom))
    return Design(sized.design, sized=sized)


def verify(requirements: RequirementsFile | StrPath,
           catalogs: Catalog | Sequence[StrPath] | None = None, *,
           objective: str = "power", scenarios: Sequence[StrPath] = (),
           settling_margin: QuantityLike | None = None, jobs: int | None = None,
           scheduler: str | None = None, output: StrPath | None = None) -> VerifyResult:
    """Search, design the gain of, simulate and rank the candidate designs (``hydsize size --verify``).

    See docs/verify.md.

    Parameters
    ----------
    requirements, catalogs
        As :func:`size`.
    objective : "power" | "margin" | "size"
        What ranks the verified designs.
    scenarios : sequence of str or path
        Further scenarios verified at the designed gain (bundled names or CSV files).
    settling_margin : quantity, optional
        The designed gain settles the worst step within (1 − margin)·t_s (``"50 %"`` or
        0.5; default 20 %).
    jobs, scheduler
        Simulations in parallel (default every core; 1 in this process), or a Dask
        scheduler's address.
    output : path, optional
        Write the best design (verified, or the nearest) with its ``[verification]`` table.

    The result has ``.passed`` (a design verifies), ``.search`` (every candidate ranked:
    ``.search.verified``, ``.search.best``) and ``.to_json()`` (what ``--json`` prints).
    """
    from hydsize.workflows.verify import VerifyOptions
    from hydsize.workflows.verify import verify as _verify

    req = requirements if isinstance(requirements, RequirementsFile) else \
        read_requirements(requirements)
    options = VerifyOptions.from_values(
        objective=objective, scenarios=[str(s) for s in scenarios], jobs=jobs,
        scheduler=scheduler, settling_margin=settling_margin,
        output=None if output is None else Path(output))
    return _verify(req, _as_catalog(catalogs), options)


def load_design(path: StrPath) -> Design:
    """Read and validate a design file written by :meth:`Design.write` or ``hydsize size -o``."""
    from hydsize.io.design_file import load_design as _load

    return Design(_load(Path(path)))


def check(design: Design | StrPath,
          catalogs: Catalog | Sequence[StrPath] | None = None) -> CheckReport:
    """Re-check every criterion of every part of a design (``hydsize check``).

    Returns the report the command prints: ``.passed``, ``.checks(role)`` (each
    :class:`~hydsize.checks.Check` with SI value, limit and unit; ``passed`` None when no
    catalogue gives the data), ``.failures()``, ``.to_json()`` (as ``--json``).
    """
    from hydsize.workflows.check import check as _check

    d = design if isinstance(design, Design) else load_design(design)
    cat = d._catalog if catalogs is None and d._catalog is not None else _as_catalog(catalogs)
    return _check(d._loaded, cat).report


# --------------------------------------------------------------------------- simulation


class TimeSeries(Mapping[str, "np.ndarray"]):
    """Named time series of a simulation, SI: ``ts["p_T"]``, ``ts.unit("p_T")``.

    Keys: ``"time"``, every state (``x_c``, ``p_S``, ``p_T``, ...) and every derived signal
    (``x_ref``, ``U_n``, ``q_relief``, ...); docs/simulation.md §3 lists them.
    """

    def __init__(self, result: SimulationResult) -> None:
        self._result = result
        names = ["time", *result.state_names(), *result.signal_names()]
        units = ["s", *result.state_units(), *result.signal_units()]
        self.units: dict[str, str] = dict(zip(names, units, strict=True))

    def __getitem__(self, name: str) -> np.ndarray:
        """Return the series ``name`` in SI (``"time"``: the times [s]); KeyError names the closest."""
        if name == "time":
            return self._result.time
        if name in self._result.state_names():
            return self._result.state(name)
        if name in self._result.signal_names():
            return self._result.signal(name)
        import difflib

        close = [n for n in self.units if n.lower() == name.lower()] or \
            difflib.get_close_matches(name, list(self.units), n=1)
        raise KeyError(f"no time series {name!r}"
                       + (f"; did you mean {close[0]!r}?" if close else ""))

    def __iter__(self) -> Iterator[str]:
        """Iterate over the series names."""
        return iter(self.units)

    def __len__(self) -> int:
        """Return the number of series."""
        return len(self.units)

    def unit(self, name: str) -> str:
        """SI unit of ``name`` (``"Pa"``, ``"m**3/s"``, ...)."""
        self[name]  # a helpful KeyError for an unknown name
        return self.units[name]


#: Standard plots (as ``hydsize simulate --out`` writes them): name → file stem.
PLOTS = ("position", "system_pressure", "reservoir_pressure", "chamber_pressures",
         "valve_command", "reservoir_piston", "flows")


@dataclass(frozen=True, eq=False)
class SimulationRun:
    """A simulation's verdicts, metrics and time series (``hydsize simulate``), SI.

    Attributes
    ----------
    result : SimulationResult
        The simulator's own result object (states, signals, solver statistics, ...).
    design : Design | None
        The design simulated.
    assumptions : LedgerResult | None
        The assumption ledger, when asked for (``simulate(..., assumptions=True)``):
        ``.robust``, ``.flips`` (verdict, parameter, range, flip point), ``.to_json()``.
    """

    result: SimulationResult
    design: Design | None = field(default=None, repr=False)
    assumptions: LedgerResult | None = field(default=None, repr=False)

    @property
    def metrics(self) -> dict[str, Value]:
        """Name → :class:`Value` (``.value`` SI, ``.unit``, ``.note``; ``.to("bar")``).

        The keys of ``hydsize simulate --json`` (docs/simulation.md §7).
        """
        return {k: Value(m.value, m.unit, m.note) for k, m in self.result.metrics.items()}

    @property
    def checks(self) -> list[Check]:
        """Each verdict with SI value, limit and unit; ``passed`` None when unknown."""
        return list(self.result.checks)

    @property
    def passed(self) -> bool:
        """True unless a check failed (unknown checks do not fail)."""
        return self.result.passed

    @property
    def failures(self) -> list[Check]:
        """The checks that failed (``passed`` False; unknown ones are not failures)."""
        return [c for c in self.result.checks if c.passed is False]

    @property
    def settling_times(self) -> list[float | None]:
        """Settling time of each step [s] (None: never settled)."""
        return list(self.result.settling_times)

    @property
    def solver(self) -> SolverInfo:
        """Method, tolerances, evaluation counts, wall time."""
        return self.result.solver

    @property
    def timeseries(self) -> TimeSeries:
        """Every state and signal by name, with units (see :class:`TimeSeries`)."""
        return TimeSeries(self.result)

    def to_json(self) -> dict[str, Any]:
        """Return what ``hydsize simulate --json`` prints.

        Without the ``design``/``outputs`` keys; with the ledger's ``"assumptions"`` when it
        ran.
        """
        doc = self.result.to_json()
        if self.assumptions is not None:
            doc["assumptions"] = self.assumptions.to_json()
        return doc

    def to_frame(self) -> Any:
        """Return the time series as a pandas DataFrame indexed by time [s] (pandas is optional).

        Columns are the series names; ``frame.attrs["units"]`` maps each to its SI unit.
        """
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("SimulationRun.to_frame() needs pandas, which hydsize does not "
                              "install: pip install pandas") from None
        ts = self.timeseries
        cols = [n for n in ts if n != "time"]
        frame = pd.DataFrame({n: ts[n] for n in cols},
                             index=pd.Index(ts["time"], name="time"))
        frame.attrs["units"] = {n: ts.units[n] for n in cols}
        return frame

    def write(self, out_dir: StrPath) -> list[Path]:
        """Write the CSV, summary and PNG plots into a folder (``--out``), atomically."""
        from hydsize.workflows.simulate import write_outputs

        return write_outputs(self.result, Path(out_dir))

    def plot(self, *series: str, ax: Axes | None = None, unit: str | None = None,
             title: str | None = None) -> Figure:
        """Return a matplotlib figure of one standard plot or of named series.

        ``plot()`` is the position and its reference; ``plot("reservoir_pressure")`` one of
        :data:`PLOTS` (as ``--out`` writes them); ``plot("p_S", "p_T", unit="bar")`` any
        series of :attr:`timeseries` sharing a unit, converted to ``unit``.  With ``ax``
        the lines go into that axes and its figure is returned.  The figure is not
        registered with pyplot (display it in a notebook, or ``fig.savefig(path)``).
        """
        from hydsize.report.figures.simulation import series_figure

        if not (len(series) == 1 and series[0] in PLOTS):
            for name in series:
                self.timeseries.unit(name)  # a helpful KeyError for an unknown name
        fig: Figure = series_figure(self.result, series, ax=ax, unit=unit, title=title)
        return fig

    def __repr__(self) -> str:
        """Return ``<hydsize.SimulationRun SCENARIO: settling_time=..., passed=...>``."""
        st = self.result.metrics.get("settling_time")
        s = f"settling_time={st.value!r} s, " if st is not None else ""
        return (f"<hydsize.SimulationRun {self.result.scenario.name}: {s}"
                f"passed={self.passed}>")
