"""Hand the sized circuit to another simulator (docs/export.md).

:mod:`hydsize.export.hopsan` builds a Hopsan model file (``.hmf``, XML) of the circuit from
components of Hopsan's default component library: the model text, the mapping of hydsize's
variables onto Hopsan's, and every difference between hydsize's component laws and the
Hopsan components chosen.  Building is pure (no file is touched); the job that checks the
output, builds the model of a design and writes it atomically is
:func:`hydsize.workflows.export.export` (``hydsize export``).

Layer: beside :mod:`hydsize.report`, on the simulation layer; no files.
"""

from __future__ import annotations

from hydsize.export.hopsan import (
    Difference,
    HopsanExport,
    VariableMapping,
    build_hopsan_model,
    export_scenario,
)

__all__ = ["Difference", "HopsanExport", "VariableMapping", "build_hopsan_model",
           "export_scenario"]
