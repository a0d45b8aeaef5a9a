"""The assumption ledger of a design: which verdict rests on which assumed number
(``hydsize simulate --assumptions``, ``hydsize check --verify``, the calculation sheet's
section "What the verdicts rest on"; docs/simulation.md).

A kind of run of a design that starts from :func:`hydsize.workflows.simulate.prepare`: the
checked circuit, scenario, limits and options of one simulation, run again with every
assumed parameter of the design's ``[assumptions]`` at each end of its plausible range,
one at a time and in each verdict's adverse combination, on the batch engine
(:func:`hydsize.assumptions.run_ledger`).  The ledger never changes the nominal verdicts;
a flip fails the command only under ``strict`` (its result's ``flipped``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from hydsize.assumptions import LedgerResult
    from hydsize.io.design_file import LoadedDesign
    from hydsize.simulation.scenarios import Scenario
    from hydsize.workflows.simulate import PreparedRun


def ledger(run: PreparedRun, *, executor: Any = None, jobs: int | None = None
           ) -> LedgerResult:
    """The ledger of ``run``'s design on ``run``'s scenario, with its options (duration,
    load, initial state, tolerance) and limits; ``executor``/``jobs`` as
    :func:`hydsize.batch.run_batch` (default: a local pool).

    Raises
    ------
    InputError
        A stored range the parameter refuses, or that excludes the nominal value, naming
        ``assumptions.<section>.<field>``.
    """
    from hydsize.assumptions import run_ledger

    o = run.options
    return run_ledger(run.circuit, run.design.assumptions, run.scenario, file=run.design.file,
                      limits=run.limits, duration=o.duration, initial=o.initial.value,
                      load_force=o.load, rtol=run.rtol, executor=executor, jobs=jobs)


def design_ledger(design: LoadedDesign, scenario: Scenario) -> LedgerResult:
    """The ledger of ``design`` as it is (nominal options, the design's limits) on
    ``scenario``: the step train of ``check --verify`` and of the calculation sheet."""
    from hydsize.design import verification_limits
    from hydsize.workflows.simulate import PreparedRun, SimulateOptions

    run = PreparedRun(design, design.circuit(), scenario,
                      verification_limits(design.requirements, design.parts),
                      SimulateOptions(assumptions=True))
    return ledger(run)
