"""The design search: gain design, simulation, ranking (``hydsize size --verify``; docs/verify.md)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError
from hydsize.workflows.values import SETTLING_MARGIN_RANGE, QuantityLike, quantity

if TYPE_CHECKING:
    from hydsize.batch import RunResult
    from hydsize.catalog.loader import Catalog
    from hydsize.search.objective import Objective
    from hydsize.search.verify import SearchResult
    from hydsize.workflows.inputs import RequirementsFile

@dataclass(frozen=True)
class VerifyOptions:
    """Options of :func:`verify` (checked when made).

    Attributes
    ----------
    objective : Objective
        What ranks the verified designs (``power`` | ``margin`` | ``size``).
    scenarios : tuple of str
        Further scenarios verified at the designed gain besides the step train: bundled
        names or CSV files, each once (stored with their source in the design file).
    jobs : int, optional
        Simulations in parallel (default: every core; 1: in this process).
    scheduler : str, optional
        A Dask scheduler's address to run the simulations on.
    settling_margin : float, optional
        The designed gain settles the worst step within (1 − margin)·t_s [-], 0 … 0.9
        (default :data:`hydsize.search.controller.SETTLING_MARGIN`, 20 %).
    output : Path, optional
        Write the best design (verified or nearest) with its ``[verification]`` table here.
    strict : bool
        A verdict of the best design's simulations whose limit is unknown counts as a
        failure.
    custom : bool
        A role no catalogue part fills gets a part designed to specification (False:
        ``--no-custom``, catalogue parts only).
    """

    objective: str = "power"
    scenarios: tuple[str, ...] = ()
    jobs: int | None = None
    scheduler: str | None = None
    settling_margin: float | None = None
    output: Path | None = None
    strict: bool = False
    force: bool = False  #: replace an existing ``output`` file (else it is refused)
    custom: bool = True

    def __post_init__(self) -> None:
        from hydsize.search.objective import check_objective

        object.__setattr__(self, "objective", check_objective(self.objective))
        object.__setattr__(self, "scenarios", tuple(str(s) for s in self.scenarios))
        m = self.settling_margin
        if m is not None and not SETTLING_MARGIN_RANGE[0] <= m <= SETTLING_MARGIN_RANGE[1]:
            raise InputError("outside the sensible range", key="settling_margin", value=m,
                             expected="a margin of 0 … 90 % of t_s, e.g. \"50 %\"")

    @classmethod
    def from_values(cls, *, objective: str | Objective = "power",
                    scenarios: Sequence[str | Path] = (), jobs: int | None = None,
                    scheduler: str | None = None,
                    settling_margin: QuantityLike | None = None,
                    output: Path | None = None, strict: bool = False,
                    custom: bool = True) -> VerifyOptions:
        """Options from the values people write (``settling_margin="50 %"`` or 0.5)."""
        margin = None
        if settling_margin is not None:
            try:
                margin = float(settling_margin)
            except (TypeError, ValueError):
                m = quantity(settling_margin, "1", "settling_margin", allow_zero=True)
                assert m is not None
                margin = m
        return cls(str(objective), tuple(str(s) for s in scenarios), jobs, scheduler, margin,
                   output, strict, custom=custom)


class VerifyInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped the design search; nothing was written."""


@dataclass(frozen=True, eq=False)
class VerifyResult:
    """What the search found, and whether the best design was written."""

    requirements: RequirementsFile
    catalog: Catalog
    search: SearchResult
    options: VerifyOptions = field(default_factory=VerifyOptions)
    written: Path | None = None

    @property
    def passed(self) -> bool:
        """A design verifies."""
        return bool(self.search.verified)

    @property
    def unknown(self) -> list[str]:
        """``scenario.verdict`` of the verified best design's simulations whose limit is
        unknown (none when no design verifies)."""
        best = self.search.best
        if best is None or not best.verified:
            return []
        return sorted({f"{sc}.{n}" for sc, r in best.results.items() for n in r.unknown})

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): a design verifies, and under
        ``strict`` none of its verdicts is unknown — what is shown, the JSON ``"passed"``
        and the exit status 0."""
        from hydsize.checks import verdict

        return verdict(self.passed, self.unknown, self.options.strict)

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize size --verify --json`` prints."""
        from hydsize.report.sizing import sizing_to_json

        best = self.search.best
        sel = best.candidate.selection if best is not None else None
        return {
            "requirements": self.requirements.source,
            "sizing": sizing_to_json(sel.sizing) if sel else None,
            "selection": sel.to_json() if sel else None,
            "settings": sel.settings if sel else None,
            "overrides": [list(o) for o in self.catalog.overrides],
            "design_file": str(self.written) if self.written is not None else None,
            "passed": self.accepted,
            "unknown": self.unknown,
            "strict": self.options.strict,
            "verification": self.search.to_json(),
        }


def verify(requirements: RequirementsFile, catalog: Catalog,
           options: VerifyOptions | None = None, *,
           on_result: Callable[[RunResult], None] | None = None,
           on_stage: Callable[[str], None] | None = None) -> VerifyResult:
    """Search the candidate designs, design each one's gain, verify and rank them; write the
    best one (``options.output``) when a candidate could be simulated.

    ``on_result`` is called with each finished simulation, ``on_stage`` with the name of
    each stage (observers: they change nothing).

    Raises
    ------
    InputError
        Bad requirements or options (before any simulation).
    VerifyInterrupted
        Ctrl-C: the simulations stopped, nothing written.
    """
    from hydsize.batch import BatchInterrupted, make_executor, stop_executor
    from hydsize.io.design_file import write_design
    from hydsize.search.controller import SETTLING_MARGIN
    from hydsize.search.record import best_design_document, scenario_sources
    from hydsize.search.verify import step_scenario, verify_designs
    from hydsize.simulation.scenarios import scenario_named

    options = options or VerifyOptions()
    if options.output is not None:
        from hydsize.io.folders import check_output_file

        check_output_file(options.output, force=options.force, expected="DESIGN.toml")
    req = requirements.values
    step_scenario(req)  # bad input before any simulation
    extra = [scenario_named(s, req.max_step, key="scenarios") for s in options.scenarios]
    sources = scenario_sources({sc.name: src for sc, src in zip(extra, options.scenarios,
                                                                strict=True)})
    executor = make_executor(jobs=options.jobs, scheduler=options.scheduler)
    stopped = False
    try:
        search = verify_designs(req, catalog, objective=options.objective,
                                extra_scenarios=extra, executor=executor,
                                settling_margin=(SETTLING_MARGIN if options.settling_margin is None
                                                 else options.settling_margin),
                                on_result=on_result, on_stage=on_stage,
                                scenario_key="scenarios", custom=options.custom)
    except BatchInterrupted as exc:
        stopped = True
        stop_executor(executor)
        raise VerifyInterrupted(f"{exc}; nothing written") from None
    finally:
        if not stopped:
            executor.shutdown(wait=False, cancel_futures=True)
    best = search.best
    written = None
    if options.output is not None and best is not None and best.results:
        write_design(options.output, best_design_document(
            best, search, req, requirements.tables, requirements.source, catalog, sources))
        written = options.output
    return VerifyResult(requirements, catalog, search, options, written)
