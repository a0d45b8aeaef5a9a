"""hydsize: from requirements to verified part numbers for electro-hydraulic position control.

The public API (docs/api.md) is importable from here::

    import hydsize

    req = hydsize.example("thesis")          # or hydsize.read_requirements("req.toml")
    design = hydsize.size(req)               # sizing + part selection, as `hydsize size`
    result = design.simulate("step")         # as `hydsize simulate`
    result.passed, result.metrics["settling_time"].value

Its names are loaded on first use (PEP 562), so ``import hydsize`` stays cheap.

Layers (imports point one way only, bottom to top; tests/test_layers.py keeps it so)::

    hydsize.components   physics of each component: frozen dataclasses + pure functions, SI floats
    hydsize.requirements the requirements, SI
    hydsize.simulation   assemble the circuit, solve it, measure it (docs/model.md §3–§5)
    hydsize.analysis     linearisation of the same compiled model: modes, margins
    hydsize.batch        many runs on any concurrent.futures executor (sweep, envelope, verify)
    hydsize.sweep        sweep specs, sampling, the plan, sensitivity; hydsize.envelope
    hydsize.sizing       the Furst & De Negri sizing algebra (docs/model.md §2)
    hydsize.catalog      bundled manufacturer catalogues: load, validate, select (per role)
    hydsize.design       parts + requirements → simulation parameters, with provenance
    hydsize.io           the files: requirement and design files (pint at the boundary), the
                         time-series CSV, a sweep's runs table (CSV, Parquet), output folders;
                         hydsize.atomic, at the bottom, is its primitive (atomic writes)
    hydsize.search       building a design, and the design search of size --verify
    hydsize.design_check hydsize check
    hydsize.report       drawing the results of the layers below: rich tables, matplotlib
                         figures, the HTML/Markdown calculation sheet, JSON, JUnit; it takes
                         plain result objects and computes, loads and writes nothing
    hydsize.export       the Hopsan model of a design (docs/export.md), beside report
    hydsize.workflows    one function per job (size, verify, check, simulate, analyze,
                         sweep, report, catalog): typed inputs, options as a frozen
                         dataclass, a result object; every domain check and every file
                         written is here, so the CLI and the API refuse alike
    hydsize.api          the public Python API, a thin veneer over the workflows
    hydsize.cli          the typer command line: parse → call a workflow → render, one module
                         per command; it shows the library's keys as its option names

The workflows sit above report (they hand results to it and write what it draws) and
below the API and the CLI, which both call them.

SI units everywhere inside the library; pressures are gauge unless a name says ``_abs``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from hydsize.lazy import lazy_names

__version__ = "0.1.0"

#: public name → module it comes from (imported on first access)
_LAZY: dict[str, str] = {
    "Design": "hydsize.api",
    "RequirementsFile": "hydsize.api",
    "SimulationRun": "hydsize.api",
    "TimeSeries": "hydsize.api",
    "Value": "hydsize.api",
    "check": "hydsize.api",
    "example": "hydsize.api",
    "load_catalog": "hydsize.api",
    "load_design": "hydsize.api",
    "read_requirements": "hydsize.api",
    "size": "hydsize.api",
    "verify": "hydsize.api",
    "HydsizeError": "hydsize.errors",
    "InputError": "hydsize.errors",
    "SimulationError": "hydsize.errors",
}

__all__ = [
    "Design", "HydsizeError", "InputError", "RequirementsFile", "SimulationError",
    "SimulationRun", "TimeSeries", "Value", "__version__", "check", "example", "load_catalog",
    "load_design", "read_requirements", "size", "verify",
]

if TYPE_CHECKING:  # type checkers see the names; at run time __getattr__ loads them
    from hydsize.api import (
        Design,
        RequirementsFile,
        SimulationRun,
        TimeSeries,
        Value,
        check,
        example,
        load_catalog,
        load_design,
        read_requirements,
        size,
        verify,
    )
    from hydsize.errors import HydsizeError, InputError, SimulationError


__getattr__, __dir__ = lazy_names("hydsize", _LAZY, globals())
