"""Export a design as a model for another simulator (``hydsize export``; docs/export.md).

A kind of run of a design that starts from the design alone: its circuit and a reference
(:func:`hydsize.export.hopsan.export_scenario`), built into a Hopsan model by
:func:`hydsize.export.hopsan.build_hopsan_model` (pure) and written here, atomically.
Every check comes before the first byte: an output that cannot be written, a scenario the
export does not write, and under ``strict`` a part with no Hopsan equivalent.
"""

from __future__ import annotations

from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hydsize.errors import InputError

if TYPE_CHECKING:
    from hydsize.export.hopsan import Difference, HopsanExport
    from hydsize.io.design_file import LoadedDesign


@dataclass(frozen=True)
class ExportOptions:
    """Options of :func:`export` (checked when made).

    Attributes
    ----------
    hopsan : Path
        The Hopsan model file (``.hmf``) to write, atomically.
    scenario : str
        The reference the model follows: ``step``, ``aileron``, ``aileron-full`` or a CSV
        file ``time [s], position [mm][, load [N]]`` (timed events have no Hopsan
        counterpart).
    strict : bool
        A part or model option with no Hopsan equivalent is an error (nothing written)
        instead of a difference the result lists.
    """

    hopsan: Path | None = None
    scenario: str = "step"
    strict: bool = False
    force: bool = False  #: replace an existing file (else it is refused)

    def __post_init__(self) -> None:
        if self.hopsan is None:
            raise InputError("give the file to write", key="hopsan",
                             expected="`hopsan` OUT.hmf")
        if isinstance(self.hopsan, (str, PathLike)):
            object.__setattr__(self, "hopsan", Path(self.hopsan))
        object.__setattr__(self, "scenario", str(self.scenario))


@dataclass(frozen=True, eq=False)
class ExportResult:
    """The model written: its text, the variable mapping and every difference."""

    design: LoadedDesign
    exported: HopsanExport
    options: ExportOptions

    @property
    def written(self) -> Path:
        assert self.options.hopsan is not None
        return self.options.hopsan

    @property
    def no_equivalent(self) -> tuple[Difference, ...]:
        """The parts with no Hopsan equivalent (the model uses a replacement)."""
        return self.exported.no_equivalent

    @property
    def accepted(self) -> bool:
        """The model was written (the CLI's exit status 0)."""
        return True

    def to_json(self) -> dict[str, Any]:
        """What ``hydsize export --json`` prints (SI)."""
        return self.exported.to_json() | {"design": self.design.file,
                                          "output": str(self.written),
                                          "strict": self.options.strict}


def export(design: LoadedDesign, options: ExportOptions) -> ExportResult:
    """Build the Hopsan model of ``design`` and write it to ``options.hopsan``.

    Raises
    ------
    InputError
        A design whose simulation parameters are incomplete or out of range, a scenario
        the export does not write (a failure scenario, a scenario TOML file: their events
        have no counterpart), an output folder that does not exist or an output that is a
        folder, or under ``strict`` a part with no Hopsan equivalent; nothing is written
        (an old file is left as it was).
    SimulationError
        When hydsize finds no pressurised equilibrium to start from.
    """
    from hydsize.atomic import write_text_atomic
    from hydsize.export.hopsan import build_hopsan_model, export_scenario

    out = options.hopsan
    assert out is not None
    circuit = design.circuit()
    sc = export_scenario(options.scenario, design.requirements.max_step, key="scenario")
    from hydsize.io.folders import check_output_file

    check_output_file(out, force=options.force, expected="OUT.hmf")  # before the model
    exported = build_hopsan_model(circuit, sc, source=design.file)
    if options.strict and exported.no_equivalent:
        first = exported.no_equivalent[0]
        raise InputError(
            f"{first.part} has no Hopsan equivalent (`strict`): hydsize {first.hydsize}",
            file=design.file, key=first.keys[0] if first.keys else None,
            expected=f"a design Hopsan's default library represents; the export would use "
                     f"{first.hopsan}",
            hint=(f"{len(exported.no_equivalent) - 1} more: "
                  + "; ".join(d.part for d in exported.no_equivalent[1:]) + ". "
                  if len(exported.no_equivalent) > 1 else "")
            + "Export without `strict` to accept the replacement")
    write_text_atomic(out, exported.xml)
    return ExportResult(design, exported, options)
