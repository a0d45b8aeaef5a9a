"""Linearise a design at its hold equilibrium: modes, bandwidth, margins, step
(``hydsize analyze``; docs/analysis.md)."""

from __future__ import annotations

from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.ranges import LOAD_FORCE
from hydsize.workflows.values import QuantityLike, quantity

if TYPE_CHECKING:
    from hydsize.analysis.analyze import AnalysisResult
    from hydsize.io.design_file import LoadedDesign

ANALYSIS_JSON = "analysis.json"


@dataclass(frozen=True)
class AnalyzeOptions:
    """Options of :func:`analyze`, SI (checked when made).

    Attributes
    ----------
    position : float
        Reference position held [m] from mid-stroke, either side; |position| < stroke / 2
        (checked against the design's stroke by :func:`analyze`).
    load : float, optional
        Constant external load [N], :data:`hydsize.ranges.LOAD_FORCE` (0 … 100 MN;
        default: the design's).
    step : float, optional
        Step of the linear vs nonlinear comparison [m], above 0 and inside the stroke from
        the position held (default: x_st).
    out : Path, optional
        A new folder (in an existing one) for the Bode and step plots and analysis.json.
    strict : bool
        Checks whose limit is unknown count as failures.
    shown : tuple
        The position and step as written (``"-300 mm"``), for messages; not compared.
    """

    position: float = 0.0
    load: float | None = None
    step: float | None = None
    out: Path | None = None
    strict: bool = False
    force: bool = False  #: replace an existing ``out`` folder (else it is refused)
    shown: tuple[object, object] = field(default=(None, None), compare=False, repr=False)

    def __post_init__(self) -> None:
        LOAD_FORCE.check(self.load, key="load")

    @classmethod
    def from_values(cls, *, position: QuantityLike | None = None,
                    load: QuantityLike | None = None, step: QuantityLike | None = None,
                    out: str | PathLike[str] | None = None,
                    strict: bool = False) -> AnalyzeOptions:
        """Options from the values people write (``position="10 mm"``, ``load="5 kN"``)."""
        pos = quantity(position, "m", "position", allow_zero=True, allow_negative=True)
        force = LOAD_FORCE.check(quantity(load, "N", "load", allow_zero=True,
                                          allow_negative=True), key="load", shown=load)
        return cls(position=pos or 0.0, load=force,
                   step=quantity(step, "m", "step", allow_negative=True),
                   out=None if out is None else Path(out), strict=strict,
                   shown=(position, step))


@dataclass(frozen=True, eq=False)
class AnalyzeResult:
    """The linear analysis of a design, and the files written."""

    design: LoadedDesign
    result: AnalysisResult
    options: AnalyzeOptions = field(default_factory=AnalyzeOptions)
    written: list[Path] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return self.result.passed

    @property
    def unknown(self) -> list[str]:
        return [c.name for c in self.result.checks if c.passed is None]

    @property
    def accepted(self) -> bool:
        """The one verdict (:func:`hydsize.checks.verdict`): passed, and nothing unknown
        under ``strict`` — what is shown, the JSON ``"passed"`` and the exit status 0."""
        from hydsize.checks import verdict

        return verdict(self.passed, self.unknown, self.options.strict)

    def document(self) -> dict[str, Any]:
        """``analysis.json``: the analysis (``"passed"``: :attr:`accepted`), the design,
        what is unknown."""
        return self.result.to_json() | {"passed": self.accepted, "design": self.design.file,
                                        "unknown": self.unknown,
                                        "strict": self.options.strict}

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize analyze --json`` prints."""
        return self.document() | {"outputs": [str(p) for p in self.written]}


def linear_analysis(design: LoadedDesign, *, step: float | None = None, position: float = 0.0,
                    load_force: float | None = None, nonlinear: bool = True
                    ) -> AnalysisResult:
    """The linear analysis of ``design`` with the rules of its requirements' ``[criteria]``;
    the step defaults to the design's x_st (4.2)."""
    from hydsize.analysis.analyze import analyze_circuit, criteria_from_requirements
    from hydsize.sizing import natural_frequency

    req = design.requirements
    omega_n = design.sizing.get("omega_n", natural_frequency(req.settling_time))
    return analyze_circuit(
        design.circuit(), omega_n=omega_n, omega_h_sizing=design.sizing.get("omega_h"),
        step=req.max_step if step is None else step, position=position,
        load_force=load_force, criteria=criteria_from_requirements(req), nonlinear=nonlinear)


def analyze(design: LoadedDesign, options: AnalyzeOptions | None = None) -> AnalyzeResult:
    """Linearise ``design`` at its hold equilibrium; write ``options.out`` when given.

    Raises
    ------
    InputError
        A position or step outside the stroke; an output folder that exists or whose
        parent does not; a design without a pressurised equilibrium.
    """
    options = options or AnalyzeOptions()
    if options.out is not None:
        from hydsize.io.folders import check_new_folder

        check_new_folder(options.out, force=options.force, marker=ANALYSIS_JSON)
    from hydsize.analysis.analyze import check_operating_point

    pos = options.position
    check_operating_point(design.circuit().cylinder.stroke, pos, options.step,
                          shown=options.shown)
    result = linear_analysis(design, step=options.step, position=pos, load_force=options.load)
    done = AnalyzeResult(design, result, options)
    if options.out is None:
        return done
    return AnalyzeResult(design, result, options,
                         write_analysis(done, options.out, force=options.force))


def write_analysis(analysis: AnalyzeResult, out_dir: Path, *, force: bool = False
                   ) -> list[Path]:
    """The figures (PNG) and ``analysis.json`` as the new folder ``out_dir``, atomically."""
    import json

    from hydsize.io.folders import check_new_folder, write_folder
    from hydsize.report.figures import figure_bytes
    from hydsize.report.figures.analysis import FIGURES

    check_new_folder(out_dir, force=force, marker=ANALYSIS_JSON)
    files: dict[str, str | bytes] = {name: figure_bytes(make(analysis.result), "png")
                                     for name, make in FIGURES}
    files[ANALYSIS_JSON] = json.dumps(analysis.document(), indent=2, default=str)
    return write_folder(Path(out_dir), files)
