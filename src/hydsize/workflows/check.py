"""Re-check a design's parts, and its stored verification (``hydsize check``).

With ``verify``, the stored ``[verification]`` is re-run and, when the design stores the
plausible ranges of its assumed parameters (``[assumptions]``), their ledger on the step
train (:mod:`hydsize.workflows.assumptions`).  The verdict is one
(:func:`hydsize.checks.verdict`): shown, written as ``"passed"`` and the exit status.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from hydsize.assumptions import LedgerResult
    from hydsize.catalog.loader import Catalog
    from hydsize.design_check import CheckReport
    from hydsize.io.design_file import LoadedDesign
    from hydsize.search.record import Recheck


@dataclass(frozen=True)
class CheckOptions:
    """Options of :func:`check`.

    Attributes
    ----------
    junit : Path, optional
        Write a JUnit XML report here (one test case per criterion), atomically.
    strict : bool
        Criteria whose data no catalogue gives, and a flip of the ledger, count as failures.
    verify : bool
        Also re-run the design's stored ``[verification]`` (docs/verify.md §6).
    assumptions : bool
        With ``verify``: also run the assumption ledger when the design stores its ranges
        (``[assumptions]``; a flip fails only under ``strict``).
    """

    junit: Path | None = None
    strict: bool = False
    verify: bool = False
    assumptions: bool = True


@dataclass(frozen=True, eq=False)
class CheckResult:
    """Every criterion of every part, and the re-run verification when asked for."""

    report: CheckReport
    recheck: Recheck | None = None
    options: CheckOptions = field(default_factory=CheckOptions)
    ledger: LedgerResult | None = None

    @property
    def passed(self) -> bool:
        """No criterion fails, and the stored verification reproduces (when re-run)."""
        return self.report.passed and (self.recheck is None or self.recheck.passed)

    @property
    def flipped(self) -> bool:
        """The ledger ran and an assumption (or a combination) flips a verdict."""
        return self.ledger is not None and not self.ledger.robust

    @property
    def flip_fails(self) -> bool:
        """A flip of the ledger fails the result: under ``strict`` only."""
        return self.options.strict and self.flipped

    @property
    def unknown(self) -> list[str]:
        """``role.criterion`` whose data no catalogue gives."""
        from hydsize.requirements import ROLES

        return [f"{r}.{c.name}" for r in ROLES for c in self.report.checks(r)
                if c.passed is None]

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): passed, and under ``strict``
        nothing unknown and no flip of the ledger — what is shown, the JSON ``"passed"``
        and the exit status 0."""
        from hydsize.checks import verdict

        strict = self.options.strict
        return verdict(self.passed, self.unknown, strict) and not self.flip_fails

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize check --json`` prints (``"passed"``: :attr:`accepted`)."""
        return (self.report.to_json() | {"passed": self.accepted, "unknown": self.unknown,
                                         "strict": self.options.strict}
                | ({"verification": self.recheck.to_json()} if self.recheck is not None
                   else {})
                | ({"assumptions": self.ledger.to_json()} if self.ledger is not None else {}))


def check(design: LoadedDesign, catalog: Catalog, options: CheckOptions | None = None
          ) -> CheckResult:
    """Evaluate every criterion of every part of ``design`` against its own data and the
    current catalogues; write the JUnit report; re-run the stored verification and the
    ledger of the stored assumptions.

    Raises
    ------
    CatalogError
        A part pinned in the design's requirements is in no catalogue.
    DesignError
        ``verify`` on a design without a (well-formed) ``[verification]`` table.
    """
    from hydsize.design_check import check_design

    options = options or CheckOptions()
    report = check_design(design, catalog)
    if options.junit is not None:
        from hydsize.atomic import write_text_atomic
        from hydsize.report.junit import junit_xml
        from hydsize.requirements import ROLES

        write_text_atomic(options.junit, junit_xml([(r, report.checks(r)) for r in ROLES],
                                                   name=f"hydsize check {design.file}"))
    recheck = None
    if options.verify:
        from hydsize.search.record import recheck_design
        from hydsize.simulation.scenarios import scenario_named

        recheck = recheck_design(design, lambda source, max_step: scenario_named(
            source, max_step, key="verification.scenarios"))
    led = None
    if options.verify and options.assumptions and design.assumptions:
        from hydsize.search.verify import step_scenario
        from hydsize.workflows.assumptions import design_ledger

        led = design_ledger(design, step_scenario(design.requirements))
    return CheckResult(report, recheck, options, led)
