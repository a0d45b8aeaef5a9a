"""The calculation sheet of a design (``hydsize report``; docs/report.md).

:func:`report` computes what the sheet shows — the selection re-run from the design's
requirements on the catalogues in use, the step train simulated as ``hydsize simulate``
does, the linear analysis of ``hydsize analyze``, the assumption ledger of the design's
stored ranges (:mod:`hydsize.workflows.assumptions`) — hands the results to
:func:`hydsize.report.html.build_report`, and writes the HTML (one self-contained file) or
the Markdown (with its PNGs in ``REPORT_files/``) through :mod:`hydsize.io`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import StrEnum
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError
from hydsize.workflows.values import choice

if TYPE_CHECKING:
    from hydsize.catalog.loader import Catalog
    from hydsize.io.design_file import LoadedDesign
    from hydsize.report.html import Report

#: Tables of a design file the sheet shows in their own sections.
CORE_TABLES = ("design", "requirements", "sizing", "settings", "parts", "simulation",
               "provenance")
#: Result tables a design file may carry (written by other commands: ``[verification]``
#: of ``size --verify``, sweep or robustness results), shown under "Robustness and sweep
#: results".
RESULT_TABLES = ("verification", "robustness", "sweep", "sweeps")


class ReportFormat(StrEnum):
    """The sheet's format."""

    HTML = "html"      #: one self-contained file, plots inline as SVG
    MARKDOWN = "md"    #: Markdown, with PNGs in ``REPORT_files/`` beside it


@dataclass(frozen=True)
class ReportOptions:
    """Options of :func:`report` (checked when made).

    Attributes
    ----------
    output : Path
        The sheet to write (``REPORT.html`` or ``REPORT.md``), atomically.
    format : ReportFormat
        ``html`` or ``md``.
    strict : bool
        Verdicts whose data is unknown count as failures.
    assumptions : bool
        Run the assumption ledger of the design's stored ranges (``[assumptions]``) on the
        step train for the section "What the verdicts rest on" (default; False: the section
        says "not requested").
    force : bool
        Replace an existing output (atomically, once the new one is complete); without
        it an existing output is refused (issue 20: the same rule for every writer).
    """

    output: Path | None = None
    format: ReportFormat = ReportFormat.HTML
    strict: bool = False
    assumptions: bool = True
    force: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "format",
                           choice(ReportFormat, self.format, "format", "report format"))
        if self.output is None:
            raise InputError("no output file", key="output",
                             expected=f"`output` REPORT.{self.format.value}")
        if isinstance(self.output, (str, PathLike)):
            object.__setattr__(self, "output", Path(self.output))


@dataclass(frozen=True, eq=False)
class SheetInput:
    """A design as the sheet reads it: the design, its document as written (with the
    provenance of every parameter) and its result tables."""

    design: LoadedDesign
    document: dict[str, Any]
    extras: dict[str, Any]


def sheet_input(document: Mapping[str, Any], source: str) -> SheetInput:
    """A design document (a file's tables) as the sheet reads it."""
    from hydsize.io.design_file import TOP_LEVEL, parse_design

    raw = dict(document)
    extras = {k: v for k, v in raw.items() if k not in CORE_TABLES and k in RESULT_TABLES}
    core = {k: v for k, v in raw.items() if k in TOP_LEVEL or k not in RESULT_TABLES}
    return SheetInput(parse_design(core, file=source), raw, extras)


def sheet_input_from_file(path: Path) -> SheetInput:
    """A design file, with any result tables it carries."""
    from hydsize.io.requirements_file import read_toml

    return sheet_input(read_toml(Path(path)), str(path))


def sheet_input_built(document: Mapping[str, Any], source: str) -> SheetInput:
    """A design built in memory, through TOML and back as its written file would be read."""
    import tomllib

    import tomli_w

    return sheet_input(tomllib.loads(tomli_w.dumps(dict(document))), source)


def example_sheet_input(name: str, catalog: Catalog) -> SheetInput:
    """A bundled example's design, built in memory."""
    from hydsize.search.build import build_design
    from hydsize.workflows.inputs import example_requirements

    req = example_requirements(name)
    built = build_design(req.values, req.tables, req.source, catalog)
    return sheet_input_built(built.document, req.source)


@dataclass(frozen=True, eq=False)
class ReportResult:
    """The sheet and the files written."""

    sheet: Report
    written: list[Path]
    options: ReportOptions

    @property
    def passed(self) -> bool:
        """No verdict in the sheet fails."""
        return self.sheet.verdict != "FAIL"

    @property
    def failed(self) -> list[str]:
        """The verdicts of the sheet that fail (``role.criterion``, ``simulation.check``)."""
        return self.sheet.failures()

    @property
    def unknown(self) -> list[str]:
        return self.sheet.unknown()

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): passed, and nothing unknown
        under ``strict`` — what is shown and the exit status 0."""
        from hydsize.checks import verdict

        return verdict(self.passed, self.unknown, self.options.strict)


def report(source: SheetInput, catalog: Catalog, options: ReportOptions) -> ReportResult:
    """Compute, draw and write the calculation sheet of ``source``.

    Raises
    ------
    InputError
        An output folder that does not exist or an output that is a folder (checked
        first: nothing is computed); a design that cannot be simulated or linearised (a
        missing parameter, no pressurised equilibrium).
    """
    from hydsize.catalog.select import select_design
    from hydsize.report.html import build_report, render_html, render_markdown
    from hydsize.workflows.analyze import linear_analysis
    from hydsize.workflows.simulate import simulate

    output = options.output
    assert output is not None
    fmt = options.format
    parent = output.parent if str(output.parent) else Path(".")
    from hydsize.io.folders import check_output_file

    check_output_file(output, force=options.force, expected=f"REPORT.{fmt.value}",
                      companions=(parent / f"{output.stem}_files",)
                      if fmt == ReportFormat.MARKDOWN else ())
    design = source.design
    selection = select_design(design.requirements, catalog)
    result = simulate(design).result
    analysis = linear_analysis(design)
    led = None
    if options.assumptions and design.assumptions:
        from hydsize.simulation.scenarios import step_train
        from hydsize.workflows.assumptions import design_ledger

        led = design_ledger(design, step_train(design.requirements.max_step))
    sheet = build_report(design, source.document, selection, result, analysis,
                         extras=source.extras, want_svg=fmt == ReportFormat.HTML,
                         want_png=fmt == ReportFormat.MARKDOWN, ledger=led,
                         not_ledgered="" if options.assumptions else "not requested")
    if fmt == ReportFormat.HTML:
        from hydsize.atomic import write_text_atomic

        write_text_atomic(output, render_html(sheet))
        written = [output]
    else:
        from hydsize.io.folders import write_text_with_folder

        folder = parent / f"{output.stem}_files"
        pngs = {f"{f.name}.png": f.png for s in sheet.sections for f in s.figures}
        written = write_text_with_folder(output, render_markdown(sheet, folder.name), folder,
                                         pngs)
    return ReportResult(sheet, written, options)
