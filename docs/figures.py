"""The numbers README.md and docs/*.md quote from runs, computed afresh (issue 19 item 8).

Every figure is registered here by name, with the run it comes from, its format and the
tolerance within which a quoted value still counts as the figure.  In the documents a figure
is a marked span::

    the relief valve passes the surplus at p_S ≈ <!-- fig:asbuilt_ps_mean -->80.7 bar<!-- /fig -->

``python docs/figures.py`` checks every span against a fresh run (exit 1 listing those off
by more than their tolerance, or unknown); ``--write`` rewrites the spans' text from the
fresh values; ``--list`` prints every figure; ``--fast`` leaves out the slow ones (the
design search of ``size --verify``).  ``tests/test_docs_figures.py`` runs the check.  The
Hopsan round-trip figures (README, docs/export.md) need HopsanCLI: they are computed when the
environment variable ``HOPSANCLI`` names it (docs/export.md "Building HopsanCLI") and left
as they are, unchecked, otherwise.

Figures are values of this model with its defaults (regression values), not data.
"""

from __future__ import annotations

import argparse
import functools
import math
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
#: The documents whose spans are figures.
DOCUMENTS = (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")))
MARK = re.compile(r"<!-- fig:([a-z0-9_]+) -->(.*?)<!-- /fig -->", re.S)
NUMBER = re.compile(r"[−-]?\d+(?:[.,]\d+)?(?:e[−-]?\d+)?")


@dataclass(frozen=True)
class Figure:
    """One quoted number: ``compute()`` gives its value in the unit shown."""

    name: str
    compute: Callable[[], float]
    fmt: str  #: Python format spec of the value, e.g. ".2f", ".3g"
    unit: str  #: text after the number, e.g. " bar" ("" for none)
    rel: float  #: relative tolerance of a quoted value
    slow: bool = False
    hopsan: bool = False  #: computed by HopsanCLI (only when HOPSANCLI names it)

    def text(self, value: float) -> str:
        return format(value, self.fmt).replace("-", "−") + self.unit

    def agrees(self, shown: str, value: float) -> bool:
        text = shown.strip()
        if self.unit.strip() and text.endswith(self.unit.strip()):
            text = text[:-len(self.unit.strip())]  # a unit such as "e-7" is no exponent
        m = NUMBER.search(text.replace(" ", ""))
        if m is None:
            return False
        quoted = float(m.group(0).replace("−", "-").replace(",", "."))
        exact = float(format(value, self.fmt))  # the value as it is formatted
        return math.isclose(quoted, exact, rel_tol=self.rel, abs_tol=1e-12) or \
            math.isclose(quoted, value, rel_tol=self.rel, abs_tol=1e-12)


FIGURES: dict[str, Figure] = {}


def figure(name: str, fmt: str, unit: str = "", rel: float = 0.01, slow: bool = False,
           hopsan: bool = False) -> Callable[[Callable[[], float]], Callable[[], float]]:
    """Register ``compute`` as figure ``name``."""
    def register(compute: Callable[[], float]) -> Callable[[], float]:
        if name in FIGURES:  # pragma: no cover - a typo in this file
            raise ValueError(f"figure {name} registered twice")
        FIGURES[name] = Figure(name, compute, fmt, unit, rel, slow or hopsan, hopsan)
        return compute
    return register


def hopsan_available() -> bool:
    """HopsanCLI is named by ``HOPSANCLI`` (the round-trip figures can be computed)."""
    import os

    return bool(os.environ.get("HOPSANCLI"))


def _computable(f: Figure, fast: bool) -> bool:
    return not (fast and f.slow) and not (f.hopsan and not hopsan_available())


# --- the runs the figures come from (each once a process) ---------------------------------

@functools.cache
def design(name: str, catalog: str | None = None) -> Any:
    """A bundled example as ``hydsize simulate --example NAME`` reads it (LoadedDesign)."""
    import tomllib

    import tomli_w

    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.io.design_file import parse_design
    from hydsize.search.build import build_design

    req = hydsize.example(name)
    cat = load_catalog([catalog] if catalog else [])
    built = build_design(req.values, req.tables, req.source, cat)
    return parse_design(tomllib.loads(tomli_w.dumps(built.document)), file=name)


def limits(name: str) -> Any:
    from hydsize.design import verification_limits

    d = design(name)
    return verification_limits(d.requirements, d.parts)


@functools.cache
def run(name: str, scenario: str = "step", initial: str = "equilibrium",
        changes: tuple[tuple[str, tuple[tuple[str, Any], ...]], ...] = (),
        duration: float | None = None) -> Any:
    """``hydsize simulate --example NAME -s SCENARIO`` with ``changes`` to the circuit."""
    from hydsize.simulation import simulate
    from hydsize.simulation.scenarios import scenario_named

    d = design(name)
    p = d.circuit()
    if changes:
        p = p.replace(**{sec: dict(kv) for sec, kv in changes})
    sc = scenario_named(scenario, d.requirements.max_step)
    return simulate(p, sc, initial=initial, limits=limits(name), duration=duration)


def cold(name: str, temperature_c: float, line: float = 0.0, altitude: float = 0.0) -> Any:
    """The design with MIL-PRF-5606 at ``temperature_c`` °C, a suction line, an altitude."""
    return _cold(name, temperature_c, line, altitude)


@functools.cache
def _cold(name: str, temperature_c: float, line: float, altitude: float) -> Any:
    from hydsize.simulation import simulate, step_train
    from hydsize.simulation.parameters import with_fluid

    d = design(name)
    p = with_fluid(d.circuit(), "MIL-PRF-5606", temperature_c + 273.15)
    p = p.replace(lines={"suction_line_length": line}, load={"altitude": altitude})
    import dataclasses

    lim = dataclasses.replace(limits(name), pump_inlet_min_abs=0.8e5)
    return simulate(p, step_train(d.requirements.max_step), limits=lim)


@functools.cache
def analysis(name: str) -> Any:
    from hydsize.workflows.analyze import linear_analysis

    return linear_analysis(design(name))


def mode(name: str, which: str) -> Any:
    return next(m for m in analysis(name).modes if m.name.startswith(which))


def metric(result: Any, key: str) -> float:
    return float(result.metrics[key].value)


def check(result: Any, name: str) -> Any:
    return next(c for c in result.checks if c.name == name)


BAR = 1e-5
LPM = 6e4
SEAL_OFF = (("reservoir_seals", (("friction_coefficient", 0.0), ("viscous_friction", 0.0))),)


# --- README "What the tool found in the thesis's design" ----------------------------------

@figure("thesis_settling", ".2f", " s")
def _() -> float:
    return metric(run("thesis"), "settling_time")


@figure("asbuilt_settling", ".2f", " s")
def _() -> float:
    return metric(run("thesis-as-built"), "settling_time")


@figure("thesis_400_settling", ".2f", " s")
def _() -> float:
    return metric(run("thesis", changes=(("controller", (("proportional_gain", 400.0),)),)),
                  "settling_time")


@figure("asbuilt_relief_flow", ".1f", " L/min")
def _() -> float:
    return metric(run("thesis-as-built"), "relief_flow_mean") * LPM


@figure("asbuilt_ps_mean", ".1f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "system_pressure_mean") * BAR


@figure("asbuilt_ps_max", ".1f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "system_pressure_max") * BAR


@figure("relief_slope", ".2f", " bar per L/min")
def _() -> float:
    from hydsize.simulation.relief import relief_characteristic

    return relief_characteristic(design("thesis-as-built").circuit())["slope"] * BAR / LPM


@figure("vented_ps_mean", ".1f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", changes=(
        ("relief_valve", (("spring_chamber", "vented"),)),)), "system_pressure_mean") * BAR


@figure("thesis_law_ps_max", ".1f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", changes=(
        ("relief_valve", (("area_law", "thesis"),)),)), "system_pressure_max") * BAR


@figure("asbuilt_reservoir_static", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "reservoir_pressure_static") * BAR


@figure("asbuilt_reservoir_max", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "reservoir_pressure_max") * BAR


@figure("asbuilt_reservoir_min", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "reservoir_pressure_min") * BAR


@figure("asbuilt_reservoir_mean", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "reservoir_pressure_mean") * BAR


@figure("nofriction_reservoir_max", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", changes=SEAL_OFF), "reservoir_pressure_max") * BAR


@figure("seal_force", ".2f", " kN")
def _() -> float:
    from hydsize.components.reservoir import seal_coulomb_force

    r = run("thesis-as-built")
    p = r.parameters
    return seal_coulomb_force(p.reservoir_seals, p.reservoir, metric(r, "system_pressure_mean"),
                              metric(r, "reservoir_pressure_mean")) / 1e3


@figure("seal_band", ".3f", " bar")
def _() -> float:
    p = run("thesis-as-built").parameters
    return FIGURES["seal_force"].compute() * 1e3 / p.reservoir.low_pressure_area * BAR


@figure("piston_mass", ".2f", " kg")
def _() -> float:
    return design("thesis-as-built").circuit().reservoir.piston_mass


@figure("asbuilt_inlet_min", ".2f", " bar abs")
def _() -> float:
    return metric(run("thesis-as-built"), "pump_inlet_pressure_min") * BAR


@figure("breakaway3_reservoir_max", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", changes=(
        ("reservoir_seals", (("breakaway_ratio", 3.0),)),)), "reservoir_pressure_max") * BAR


@figure("friction03_reservoir_max", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", changes=(
        ("reservoir_seals", (("friction_coefficient", 0.3),)),)), "reservoir_pressure_max") * BAR


@figure("fixed_pump_power", ".2f", " kW")
def _() -> float:
    return metric(run("thesis-as-built", initial="startup"), "pump_power_mean") / 1e3


@figure("compensated_pump_power", ".2f", " kW")
def _() -> float:
    return metric(run("thesis-as-built", initial="startup", changes=(
        ("pump", (("control", "pressure-compensated"), ("compensator_setting", 75e5))),
        ("relief_valve", (("cracking_pressure", 82.5e5),)))), "pump_power_mean") / 1e3


@figure("asbuilt_gain_margin", ".0f", " dB", rel=0.05)
def _() -> float:
    return analysis("thesis-as-built").margins.gain_margin_db


@figure("asbuilt_phase_margin", ".0f", "°", rel=0.05)
def _() -> float:
    return math.degrees(analysis("thesis-as-built").margins.phase_margin)


@figure("asbuilt_bandwidth", ".1f", " rad/s")
def _() -> float:
    return analysis("thesis-as-built").bandwidth


@figure("thesis_bandwidth", ".1f", " rad/s")
def _() -> float:
    return analysis("thesis").bandwidth


# --- README failure cases --------------------------------------------------------------------

@figure("pf_empty_time", ".2f", " s", rel=0.02)
def _() -> float:
    return metric(run("thesis-as-built", "pump-failure"), "accumulator_empty_time")


@figure("pf_hold_time", ".2f", " s", rel=0.02)
def _() -> float:
    return metric(run("thesis-as-built", "pump-failure"), "hold_time_after_pump_loss")


@figure("pf_min_abs", ".1f", " bar abs", rel=0.05)
def _() -> float:
    return metric(run("thesis-as-built", "pump-failure"), "pressure_min_abs") * BAR


@figure("pf_usable_gas", ".1f", " %")
def _() -> float:
    from hydsize.components.accumulator import delivery_factor

    acc = design("thesis-as-built").circuit().accumulator
    amb = 101325.0
    return 100 * delivery_factor(acc.precharge_at_gas_temperature, 75e5 + amb, 70e5 + amb,
                                 0.0, acc.polytropic_exponent)


@figure("pf_hold_volume_per_s", ".2f", " L", rel=0.02)
def _() -> float:
    import dataclasses

    from hydsize.catalog.select import evaluate_parts

    d = design("thesis-as-built")
    req = dataclasses.replace(d.requirements, accumulator_hold_time=1.0)
    sel = evaluate_parts(req, dict(d.parts), d.settings)
    return sel.sizing.accumulator_volume_hold * 1e3


@figure("fc_inlet_min", ".2f", " bar abs")
def _() -> float:
    return metric(run("thesis-as-built", "filter-clogging"), "pump_inlet_pressure_min") * BAR


@figure("fc_margin", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", "filter-clogging"), "pump_inlet_pressure_min") * BAR - 0.8


@figure("clean_margin", ".2f", " bar")
def _() -> float:
    return metric(run("thesis-as-built"), "pump_inlet_pressure_min") * BAR - 0.8


@figure("wv_settling", ".2f", " s")
def _() -> float:
    return metric(run("thesis-as-built", "worn-valve"), "settling_time")


@figure("wv_hold_error", ".0f", " µm", rel=0.05)
def _() -> float:
    return abs(metric(run("thesis-as-built", "worn-valve"), "steady_state_error")) * 1e6


@figure("new_hold_error", ".0f", " µm", rel=0.05)
def _() -> float:
    return abs(metric(run("thesis-as-built"), "steady_state_error")) * 1e6


def _leak_at_hold(name: str, scenario: str) -> float:
    import numpy as np

    r = run(name, scenario)
    i = int(np.searchsorted(r.time, 1.9))  # the hold before the first step
    leak = r.signal("q_AT") + r.signal("q_BT") + r.signal("q_pilot")  # S → T at null
    return float(leak[i]) * LPM


@figure("wv_leak", ".1f", " L/min", rel=0.03)
def _() -> float:
    return _leak_at_hold("thesis-as-built", "worn-valve")


@figure("new_leak", ".1f", " L/min", rel=0.03)
def _() -> float:
    return _leak_at_hold("thesis-as-built", "step")


@figure("wv_inlet_min", ".2f", " bar abs")
def _() -> float:
    return metric(run("thesis-as-built", "worn-valve"), "pump_inlet_pressure_min") * BAR


@figure("wv_ps_min", ".1f", " bar")
def _() -> float:
    return metric(run("thesis-as-built", "worn-valve"), "system_pressure_min") * BAR


# --- environment (README and docs/simulation.md §10a) ---------------------------------------

for _t, _lbl in ((-40.0, "m40"), (40.0, "p40"), (100.0, "p100")):
    def _mk(t: float = _t, lbl: str = _lbl) -> None:
        @figure(f"cold_{lbl}_settling", ".3f", " s")
        def _s() -> float:
            v = cold("thesis-as-built", t).metrics["settling_time"].value
            return float("nan") if v is None else float(v)

        @figure(f"cold_{lbl}_inlet", ".2f", "")
        def _i() -> float:
            return metric(cold("thesis-as-built", t), "pump_inlet_pressure_min") * BAR

        @figure(f"cold_{lbl}_reservoir_max", ".2f", "")
        def _r() -> float:
            return metric(cold("thesis-as-built", t), "reservoir_pressure_max") * BAR
    _mk()

@figure("hot_precharge", ".1f", " bar")
def _() -> float:
    """The as-built pre-charge (67.5 bar gauge at 20 °C) with the gas at 100 °C, gauge."""
    p = cold("thesis-as-built", 100.0).parameters
    return (p.accumulator.precharge_at_gas_temperature - p.load.ambient_pressure) * BAR


@figure("hot_ps_hold", ".1f", " bar")
def _() -> float:
    return cold("thesis-as-built", 100.0).initial_state["p_S"] * BAR


@figure("hot_acc_max", ".2f", " cm³", rel=0.5)
def _() -> float:
    import numpy as np

    return float(np.max(cold("thesis-as-built", 100.0).state("V_acc"))) * 1e6


@functools.cache
def _hot_gas_at_20() -> Any:
    """MIL-PRF-5606 at 100 °C with the accumulator's gas held at its 20 °C charge."""
    import dataclasses

    from hydsize.simulation import simulate, step_train
    from hydsize.simulation.parameters import with_fluid

    d = design("thesis-as-built")
    p = with_fluid(d.circuit(), "MIL-PRF-5606", 373.15).replace(
        accumulator={"gas_temperature": 293.15})
    lim = dataclasses.replace(limits("thesis-as-built"), pump_inlet_min_abs=0.8e5)
    return simulate(p, step_train(d.requirements.max_step), limits=lim)


@figure("hot_gas20_acc", ".0f", " cm³", rel=0.02)
def _() -> float:
    return _hot_gas_at_20().initial_state["V_acc"] * 1e6


@figure("hot_gas20_min_abs", ".2f", " bar abs")
def _() -> float:
    return metric(_hot_gas_at_20(), "pressure_min_abs") * BAR


for _line, _alt, _lbl in ((0.0, 0.0, "none_0"), (0.0, 10000.0, "none_10k"),
                          (1.0, 0.0, "1m_0"), (1.0, 10000.0, "1m_10k"),
                          (2.0, 0.0, "2m_0"), (2.0, 10000.0, "2m_10k")):
    def _mk2(line: float = _line, alt: float = _alt, lbl: str = _lbl) -> None:
        @figure(f"suction_{lbl}", ".2f", "", rel=0.02)
        def _v() -> float:
            return metric(cold("thesis-as-built", -40.0, line, alt),
                          "pump_inlet_pressure_min") * BAR
    _mk2()


# --- docs/simulation.md §2: relief valve, accumulator, friction, compensated pump ----------

def _static(**changes: Any) -> float:
    """The relief's static inlet pressure [bar] at the as-built run's mean relief flow
    (tank at 0 bar), with ``changes`` to the valve."""
    import dataclasses

    from hydsize.components.relief_valve import static_pressure

    p = design("thesis-as-built").circuit()
    rv = dataclasses.replace(p.relief_valve, **changes)
    rv = type(rv)(**{f.name: getattr(rv, f.name) for f in dataclasses.fields(rv)})
    q = metric(run("thesis-as-built"), "relief_flow_mean")
    return static_pressure(rv, q, p.fluid.discharge_coefficient, p.fluid.density) * BAR


@figure("static_seat_p", ".1f", " bar")
def _() -> float:
    return _static()


@figure("static_thesis_p", ".1f", " bar")
def _() -> float:
    return _static(area_law="thesis")


@figure("static_jet_p", ".1f", " bar")
def _() -> float:
    return _static(flow_force="on")


for _ch in ("vented", "tank"):
    def _mk3(ch: str = _ch) -> None:
        changes = (("relief_valve", (("spring_chamber", ch),)),)

        @figure(f"{ch}_ps", ".2f", " bar")
        def _a() -> float:
            return metric(run("thesis-as-built", changes=changes), "system_pressure_mean") * BAR

        @figure(f"{ch}_res_static", ".2f", " bar")
        def _b() -> float:
            return metric(run("thesis-as-built", changes=changes),
                          "reservoir_pressure_static") * BAR

        @figure(f"{ch}_res_max", ".2f", " bar")
        def _c() -> float:
            return metric(run("thesis-as-built", changes=changes),
                          "reservoir_pressure_max") * BAR

        @figure(f"{ch}_settling", ".3f", " s")
        def _d() -> float:
            return metric(run("thesis-as-built", changes=changes), "settling_time")
    _mk3()


@figure("acc_oil_share", ".2f", " %", rel=0.05)
def _() -> float:
    """V_acc k_g/β at the as-built equilibrium: the oil's share of the accumulator's
    compliance (3.15)."""
    r = run("thesis-as-built")
    p = r.parameters
    y = r.initial_state
    v, a = y["V_acc"], p.accumulator
    amb = p.load.ambient_pressure
    k_g = a.polytropic_exponent * (y["p_S"] + amb) / (a.gas_volume - v)
    return 100 * v * k_g / p.fluid.bulk_modulus


#: The rows of docs/simulation.md's friction table: (label, seal changes).
FRICTION_ROWS = (
    ("none", (("friction_coefficient", 0.0), ("viscous_friction", 0.0))),
    ("mu005", (("friction_coefficient", 0.05),)),
    ("default", ()),
    ("mu03", (("friction_coefficient", 0.3),)),
    ("squeeze3", (("squeeze_stress", 3.0e6),)),
    ("ratio3", (("breakaway_ratio", 3.0),)),
    ("worst", (("friction_coefficient", 0.3), ("squeeze_stress", 3.0e6),
               ("contact_width", 3.0e-3), ("breakaway_ratio", 3.0))),
)

for _lbl, _ch in FRICTION_ROWS:
    def _mk4(lbl: str = _lbl, ch: tuple[tuple[str, float], ...] = _ch) -> None:
        changes = (("reservoir_seals", ch),) if ch else ()

        def res() -> Any:
            return run("thesis-as-built", initial="startup", changes=changes)

        @figure(f"fr_{lbl}_fc", ".2f", "")
        def _fc() -> float:
            from hydsize.simulation.model import reservoir_reference_breakaway

            p = res().parameters
            return reservoir_reference_breakaway(p) / p.reservoir_seals.breakaway_ratio / 1e3

        @figure(f"fr_{lbl}_band", ".3f", "")
        def _band() -> float:
            from hydsize.simulation.model import reservoir_reference_breakaway

            p = res().parameters
            return reservoir_reference_breakaway(p) / p.reservoir.low_pressure_area * BAR

        for key, short in (("reservoir_pressure_max", "max"), ("reservoir_pressure_mean", "mean"),
                           ("reservoir_pressure_min", "min"),
                           ("pump_inlet_pressure_min", "inlet")):
            def _mk5(key: str = key, short: str = short) -> None:
                @figure(f"fr_{lbl}_{short}", ".3f", "")
                def _m() -> float:
                    return metric(res(), key) * BAR
            _mk5()

        @figure(f"fr_{lbl}_settling", ".3f", "")
        def _st() -> float:
            return metric(res(), "settling_time")
    _mk4()


for _lbl, _ch in (("fixed", ()), ("comp", (
        ("pump", (("control", "pressure-compensated"), ("compensator_setting", 75e5))),
        ("relief_valve", (("cracking_pressure", 82.5e5),))))):
    def _mk6(lbl: str = _lbl, ch: Any = _ch) -> None:
        def res() -> Any:
            return run("thesis-as-built", initial="startup", changes=ch)

        for key, short, f, fmt in (("system_pressure_mean", "ps_mean", BAR, ".1f"),
                                   ("system_pressure_min", "ps_min", BAR, ".1f"),
                                   ("system_pressure_max", "ps_max", BAR, ".1f"),
                                   ("relief_flow_max", "relief_max", LPM, ".1f"),
                                   ("pump_power_mean", "power", 1e-3, ".2f"),
                                   ("settling_time", "settling", 1.0, ".3f"),
                                   ("reservoir_pressure_max", "res_max", BAR, ".2f")):
            def _mk7(key: str = key, short: str = short, f: float = f, fmt: str = fmt) -> None:
                @figure(f"pc_{lbl}_{short}", fmt, "", rel=0.01 if short != "relief_max" else 0.05)
                def _v() -> float:
                    return metric(res(), key) * f
            _mk7()
    _mk6()


@figure("default_settling", ".3f", " s")
def _() -> float:
    return metric(run("thesis-as-built"), "settling_time")


@figure("default_inlet", ".2f", "")
def _() -> float:
    return metric(run("thesis-as-built"), "pump_inlet_pressure_min") * BAR


@figure("default_reservoir_max", ".2f", "")
def _() -> float:
    return metric(run("thesis-as-built"), "reservoir_pressure_max") * BAR


for _alt in (0.0, 10000.0):
    for _t in (-40.0, 100.0):
        def _mk8(alt: float = _alt, t: float = _t) -> None:
            tag = f"env_{int(alt)}_{'m40' if t < 0 else 'p100'}"

            @figure(f"{tag}_settling", ".3f", "")
            def _s() -> float:
                v = cold("thesis-as-built", t, 0.0, alt).metrics["settling_time"].value
                return float("nan") if v is None else float(v)

            @figure(f"{tag}_inlet", ".2f", "")
            def _i() -> float:
                return metric(cold("thesis-as-built", t, 0.0, alt), "pump_inlet_pressure_min") * BAR

            @figure(f"{tag}_reservoir", ".2f", "")
            def _r() -> float:
                return metric(cold("thesis-as-built", t, 0.0, alt), "reservoir_pressure_max") * BAR
        _mk8()


# --- docs/analysis.md §3 modes ----------------------------------------------------------------

@figure("mode_position_pole", ".2f", " rad/s")
def _() -> float:
    return mode("thesis-as-built", "position-loop pole").frequency


@figure("mode_spool_hz", ".0f", " Hz")
def _() -> float:
    return mode("thesis-as-built", "servo-valve spool").frequency_hz


@figure("mode_relief_hz", ".1f", " Hz")
def _() -> float:
    return mode("thesis-as-built", "relief poppet").frequency_hz


@figure("mode_relief_zeta", ".2f", "", rel=0.02)
def _() -> float:
    return mode("thesis-as-built", "relief poppet").damping


@figure("mode_cylinder_hz", ".1f", " Hz")
def _() -> float:
    return mode("thesis-as-built", "cylinder hydraulic").frequency_hz


@figure("mode_cylinder_rad", ".0f", " rad/s")
def _() -> float:
    return mode("thesis-as-built", "cylinder hydraulic").frequency


@figure("mode_cylinder_zeta", ".2f", "", rel=0.05)
def _() -> float:
    return mode("thesis-as-built", "cylinder hydraulic").damping


@figure("mode_bootstrap_khz", ".1f", " kHz")
def _() -> float:
    return mode("thesis-as-built", "bootstrap piston on its oil").frequency_hz / 1e3


@figure("mode_bootstrap_zeta", ".2f", "", rel=0.05)
def _() -> float:
    return mode("thesis-as-built", "bootstrap piston on its oil").damping


@figure("omega_h_sizing", ".0f", " rad/s")
def _() -> float:
    return float(analysis("thesis-as-built").omega_h_sizing)


@figure("omega_h_below", ".1f", " %", rel=0.03)
def _() -> float:
    a = analysis("thesis-as-built")
    return 100 * (1 - mode("thesis-as-built", "cylinder hydraulic").frequency / a.omega_h_sizing)


# --- docs/simulation.md §9 linearised loop ----------------------------------------------------

def _loop_gain() -> float:
    """K_q/A [m/(s·V)] at the hold equilibrium of thesis-as-built (docs/simulation.md §9)."""
    r = run("thesis-as-built")
    p = r.parameters
    y = r.initial_state
    v = p.servo_valve
    dpe = 0.5 * (y["p_S"] - y["p_T"] - p.load.external_force / p.cylinder.piston_area)
    return v.edge_flow_coefficient * math.sqrt(dpe) / v.nominal_signal / p.cylinder.piston_area


@figure("kq_over_a", ".4f", " m/(s·V)")
def _() -> float:
    return _loop_gain()


@figure("kp_kq_over_a", ".2f", " s⁻¹")
def _() -> float:
    return design("thesis-as-built").circuit().controller.proportional_gain * _loop_gain()


@figure("linear_settling", ".3f", " s")
def _() -> float:
    return math.log(50) / FIGURES["kp_kq_over_a"].compute()


@figure("small_step_settling", ".3f", " s")
def _() -> float:
    import numpy as np

    from hydsize.simulation import Scenario, simulate

    p = design("thesis-as-built").circuit().replace(
        reservoir_seals={"friction_coefficient": 0.0, "viscous_friction": 0.0})
    sc = Scenario("small", np.array([0.0, 0.2]), np.array([0.0, 1e-3]), None, 1.2, "test",
                  "piecewise_constant")
    return float(simulate(p, sc).settling_times[0])


@functools.cache
def ledger(name: str) -> Any:
    """``hydsize simulate --example NAME --assumptions``: the ledger over the design's ranges."""
    from hydsize.assumptions import run_ledger
    from hydsize.simulation.scenarios import step_train

    d = design(name)
    return run_ledger(d.circuit(), d.assumptions, step_train(d.requirements.max_step),
                      limits=limits(name), jobs=2)


@figure("asbuilt_ledger_flips", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(len(ledger("thesis-as-built").flips))


@figure("asbuilt_ledger_runs", ".0f", "", rel=0.1, slow=True)
def _() -> float:
    return float(ledger("thesis-as-built").runs)


# --- README size --verify (slow: the design search) -------------------------------------------

@functools.cache
def search(margin: float = 0.2) -> Any:
    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.search.verify import verify_designs

    cat = load_catalog([ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml"])
    return verify_designs(hydsize.example("thesis").values, cat, settling_margin=margin,
                          jobs=2)


def _best(margin: float = 0.2) -> Any:
    """The first-ranked verified design of the search."""
    return search(margin).verified[0]


def _robustness(margin: float = 0.2) -> Any:
    rob = _best(margin).robustness
    assert rob is not None, "the best design has no robustness runs"
    return rob


@figure("verify_count", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return len(search().verified)


@figure("verify_gain", ".0f", " V/m", rel=0.02, slow=True)
def _() -> float:
    return float(_best().proportional_gain)


@figure("verify_settling", ".2f", " s", rel=0.02, slow=True)
def _() -> float:
    return float(_best().settling_time)


@figure("verify_bound", ".0f", " V/m", rel=0.02, slow=True)
def _() -> float:
    return float(_best().rule.proportional_gain_max)


@figure("verify_robust", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(_robustness().passed)


@figure("verify_runs", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(_robustness().runs)


@figure("verify_failing_loaded", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    """The failing robustness runs, all with 20 % more load — NaN (a failed check, the prose
    to review) when one fails without it."""
    rob = _robustness()
    loaded = [f for f in rob.failures if f["values"].get("load_factor") == 1.2]
    return float(len(loaded)) if len(loaded) == rob.runs - rob.passed else float("nan")


@figure("verify_50_robust", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(_robustness(0.5).passed)


@figure("verify_50_gain", ".0f", " V/m", rel=0.02, slow=True)
def _() -> float:
    return float(_best(0.5).proportional_gain)


@figure("verify_50_settling", ".3f", " s", rel=0.02, slow=True)
def _() -> float:
    return float(_best(0.5).settling_time)


# --- README "The bundled examples", docs/verify.md §7: the single-rod spoiler ---------------

@functools.cache
def spoiler_size() -> Any:
    """``hydsize size --example spoiler``: the selection with the bundled catalogues."""
    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.catalog.select import select_design

    return select_design(hydsize.example("spoiler").values, load_catalog([]))


def _sp(key: str) -> float:
    return float(getattr(spoiler_size().sizing, key))


for _name, _key, _scale, _fmt, _unit in (
        ("sp_area_required", "area_required", 1e4, ".2f", " cm²"),
        ("sp_area_a", "cylinder_area", 1e4, ".2f", " cm²"),
        ("sp_annulus", "rod_side_area", 1e4, ".2f", ""),
        ("sp_phi", "cylinder_area_ratio", 1.0, ".2f", ""),
        ("sp_kv_ext", "kv_required_extension", 1e7, ".2f", "e-7"),
        ("sp_kv_ret", "kv_required_retraction", 1e7, ".2f", "e-7"),
        ("sp_kv_min", "kv_min", 1e7, ".2f", "e-7"),
        ("sp_kv_max", "kv_max", 1e7, ".2f", "e-7"),
        ("sp_pa_rest", "chamber_pressure_a_rest", BAR, ".1f", ""),
        ("sp_pb_rest", "chamber_pressure_b_rest", BAR, ".1f", " bar"),
        ("sp_jump", "reversal_pressure_jump", BAR, ".1f", " bar")):
    def _mk10(name: str = _name, key: str = _key, scale: float = _scale, fmt: str = _fmt,
              unit: str = _unit) -> None:
        @figure(name, fmt, unit)
        def _v() -> float:
            return _sp(key) * scale
    _mk10()


@figure("sp_displacement", ".0f", " cm³")
def _() -> float:
    return spoiler_size().settings["pump_displacement"] * 1e6


@figure("sp_valve_kv", ".2f", "e-7")
def _() -> float:
    valve = spoiler_size().roles["servo_valve"].chosen
    return valve.get("rated_flow") / math.sqrt(valve.get("rated_pressure_drop")) * 1e7


@figure("sp_parker_static", ".2f", " bar")
def _() -> float:
    """p_S × A_S/A_T of the Parker 3810041 (3.38), the reservoir_rating criterion's value."""
    role = spoiler_size().roles["reservoir"]
    ev = next(e for e in role.candidates if e.part.id == "parker-3810041")
    return ev.check("reservoir_rating").value * BAR


@functools.cache
def spoiler_search() -> Any:
    """``hydsize size --example spoiler --verify`` with the illustrative 5 bar reservoir."""
    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.search.verify import verify_designs

    cat = load_catalog([ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml"])
    return verify_designs(hydsize.example("spoiler").values, cat, jobs=2)


@figure("sp_verify_candidates", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(spoiler_search().candidates_simulated)


@figure("sp_verify_count", ".0f", "", rel=0.0, slow=True)
def _() -> float:
    return float(len(spoiler_search().verified))


@figure("sp_best_gain", ".0f", " V/m", rel=0.02, slow=True)
def _() -> float:
    return float(spoiler_search().verified[0].proportional_gain)


@figure("sp_best_settling", ".2f", " s", rel=0.02, slow=True)
def _() -> float:
    return float(spoiler_search().verified[0].settling_time)


@figure("sp_best_reservoir_max", ".2f", " bar", slow=True)
def _() -> float:
    return float(spoiler_search().verified[0].results["step"].metrics["reservoir_pressure_max"]
                 ) * BAR


# --- README "The bundled examples": parts designed to specification, the applications ---------

#: Short names of the bundled application examples (issue 18 item 5) in the figures' names.
APPLICATIONS = {"th": "thesis", "sp": "spoiler", "la": "light-jet-aileron", "ur": "uav-rudder",
                "nw": "nose-wheel-steering"}


@functools.cache
def app_size(name: str) -> Any:
    """``hydsize size --example NAME``: the selection with the bundled catalogues, parts
    designed to specification where none fits."""
    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.catalog.select import select_design

    return select_design(hydsize.example(name).values, load_catalog([]))


@functools.cache
def app_search(name: str) -> Any:
    """``hydsize size --example NAME --verify`` with the bundled catalogues."""
    import hydsize
    from hydsize.catalog import load_catalog
    from hydsize.search.verify import verify_designs

    return verify_designs(hydsize.example(name).values, load_catalog([]), jobs=2)


def _custom_reservoir(name: str) -> Any:
    part = app_size(name).roles["reservoir"].chosen
    assert part is not None and part.custom, f"{name}: no reservoir designed to specification"
    return part


for _short, _app in APPLICATIONS.items():
    def _mk_app(short: str = _short, app: str = _app) -> None:
        @figure(f"{short}_custom_rated", ".2f", " bar")
        def _rated() -> float:
            return _custom_reservoir(app).get("max_reservoir_pressure") * BAR

        @figure(f"{short}_custom_stroke", ".1f", " mm")
        def _stroke() -> float:
            return _custom_reservoir(app).get("stroke") * 1e3

        @figure(f"{short}_custom_volume", ".2f", " L")
        def _volume() -> float:
            return _custom_reservoir(app).specification["maximum_volume"] * 1e3

        @figure(f"{short}_app_settling", ".2f", " s", rel=0.02, slow=True)
        def _settling() -> float:
            return float(app_search(app).verified[0].settling_time)

        @figure(f"{short}_app_reservoir_max", ".2f", " bar", rel=0.02, slow=True)
        def _peak() -> float:
            return float(app_search(app).verified[0].results["step"]
                         .metrics["reservoir_pressure_max"]) * BAR

        @figure(f"{short}_app_simulated", ".0f", "", rel=0.0, slow=True)
        def _simulated() -> float:
            return float(app_search(app).counts["simulated"])

        @figure(f"{short}_app_combinations", ".0f", "", rel=0.0, slow=True)
        def _combinations() -> float:
            return float(app_search(app).counts["combinations"])
    _mk_app()


# --- README and docs/export.md: the Hopsan round trip (HopsanCLI, when HOPSANCLI names it) ----

@functools.cache
def _hopsan_tests() -> Any:
    """tests/test_export_hopsan.py: the round trip the tests assert (one procedure)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("hydsize_test_export_hopsan",
                                                  ROOT / "tests" / "test_export_hopsan.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


#: The round trips' design changes: the tests' (no Coulomb seal friction) and the default.
NO_SEAL_COULOMB = {"reservoir_seals": {"friction_coefficient": 0.0}}


@functools.cache
def round_trip(example: str = "thesis-as-built", seal_friction: bool = False
               ) -> dict[str, tuple[float, float]]:
    """label → (hydsize, HopsanCLI) of ``tests.test_export_hopsan.round_trip_figures`` on
    the step train of ``example``."""
    import tempfile

    t = _hopsan_tests()
    circuit, x_st = t._as_built(example, **({} if seal_friction else NO_SEAL_COULOMB))
    with tempfile.TemporaryDirectory() as folder:
        rows = t.round_trip_figures(circuit, t.export_scenario("step", x_st), Path(folder))
    return {label: (mine, theirs) for label, mine, theirs in rows}


def _rt(kind: str, at: str) -> tuple[float, float]:
    """(hydsize, Hopsan) of the round trip's row ``kind`` ("settling", "p_S", "p_T",
    "p_A − p_B") at ``at`` (a step "1"…"4", or a hold time "1.99")."""
    rows = round_trip()
    label = (f"settling time, step {at} at {2 * int(at)} s [s]" if kind == "settling"
             else f"{kind} at {at} s [Pa]")
    return rows[label]


def _diff(pair: tuple[float, float]) -> float:
    return 100.0 * (pair[1] / pair[0] - 1.0)


for _name, _kind, _at, _scale, _fmt, _diff_quoted in (
        ("ext", "settling", "1", 1.0, ".4f", True), ("ext3", "settling", "3", 1.0, ".4f", False),
        ("ret", "settling", "2", 1.0, ".4f", True), ("ret4", "settling", "4", 1.0, ".4f", False),
        ("ps", "p_S", "1.99", BAR, ".3f", True), ("ps50", "p_S", "3.99", BAR, ".3f", False),
        ("pt", "p_T", "1.99", BAR, ".4f", True), ("dp", "p_A − p_B", "1.99", BAR, ".4f", True)):
    def _mk9(name: str = _name, kind: str = _kind, at: str = _at, scale: float = _scale,
             fmt: str = _fmt, diff_quoted: bool = _diff_quoted) -> None:
        unit = " s" if kind == "settling" else " bar"

        @figure(f"rt_{name}_hyd", fmt, unit, rel=1e-3, hopsan=True)
        def _h() -> float:
            return _rt(kind, at)[0] * scale

        @figure(f"rt_{name}_hop", fmt, unit, rel=1e-3, hopsan=True)
        def _o() -> float:
            return _rt(kind, at)[1] * scale

        if diff_quoted:
            @figure(f"rt_{name}_diff", "+.2f", " %", rel=0.1, hopsan=True)
            def _d() -> float:
                return _diff(_rt(kind, at))
    _mk9()


@functools.cache
def _aileron() -> dict[str, float]:
    """The aileron round trip of tests.test_export_hopsan (no Coulomb seal friction): the
    largest position difference [m], and (hydsize, Hopsan) of the extremes it compares."""
    import tempfile

    import numpy as np

    t = _hopsan_tests()
    circuit, x_st = t._as_built(**NO_SEAL_COULOMB)
    sc = t.export_scenario("aileron", x_st)
    with tempfile.TemporaryDirectory() as folder:
        hop = t.run_hopsan(t.build_hopsan_model(circuit, sc), Path(folder))
    ref = t.simulate(circuit, sc)
    time = hop["time"]
    out = {"dx": float(np.abs(hop["x_c"] - np.interp(time, ref.time, ref.state("x_c"))).max())}
    pairs = {"track": (ref.metrics["tracking_error_max"].value,
                       float(np.abs(sc.reference(time) - hop["x_c"]).max())),
             "psmin": (ref.metrics["system_pressure_min"].value, float(np.min(hop["p_S"]))),
             "ptmin": (ref.metrics["reservoir_pressure_min"].value, float(np.min(hop["p_T"]))),
             "ptmax": (ref.metrics["reservoir_pressure_max"].value, float(np.max(hop["p_T"])))}
    for key, (mine, theirs) in pairs.items():
        out[key] = float(mine)
        out[f"{key}_diff"] = abs(_diff((float(mine), theirs)))
    return out


@figure("rt_ail_dx", ".3f", " mm", rel=0.1, hopsan=True)
def _() -> float:
    return _aileron()["dx"] * 1e3


@figure("rt_ail_track", ".2f", " mm", rel=1e-3, hopsan=True)
def _() -> float:
    return _aileron()["track"] * 1e3


@figure("rt_ail_psmin", ".2f", " bar", rel=1e-3, hopsan=True)
def _() -> float:
    return _aileron()["psmin"] * BAR


@figure("rt_ail_ptmin", ".3f", "", rel=1e-3, hopsan=True)
def _() -> float:
    return _aileron()["ptmin"] * BAR


@figure("rt_ail_ptmax", ".3f", " bar", rel=1e-3, hopsan=True)
def _() -> float:
    return _aileron()["ptmax"] * BAR


@figure("rt_ail_worst", ".1f", " %", rel=0.1, hopsan=True)
def _() -> float:
    a = _aileron()
    return max(a[k] for k in ("track_diff", "psmin_diff", "ptmin_diff", "ptmax_diff"))


def _worst(seal_friction: bool, what: str) -> float:
    """The largest |difference| [%] of the round trip's rows starting with ``what``."""
    rows = round_trip(seal_friction=seal_friction)
    return max(abs(_diff(v)) for k, v in rows.items() if k.startswith(what))


@figure("rt_fr_settling", ".1f", " %", rel=0.1, hopsan=True)
def _() -> float:
    return _worst(True, "settling")


@figure("rt_fr_pt", ".1f", " %", rel=0.1, hopsan=True)
def _() -> float:
    return _worst(True, "p_T")


@figure("rt_fr_ps", ".2f", " %", rel=0.1, hopsan=True)
def _() -> float:
    return _worst(True, "p_S")


@figure("rt_spoiler_worst", ".2f", " %", rel=0.1, hopsan=True)
def _() -> float:
    return max(abs(_diff(v)) for v in round_trip("spoiler").values())


# --- the documents -----------------------------------------------------------------------------

@dataclass(frozen=True)
class Span:
    document: Path
    name: str
    shown: str
    start: int
    end: int


def spans(documents: tuple[Path, ...] = DOCUMENTS) -> list[Span]:
    """Every marked figure of ``documents``, in order."""
    out = []
    for doc in documents:
        text = doc.read_text(encoding="utf-8")
        for m in MARK.finditer(text):
            out.append(Span(doc, m.group(1), m.group(2), m.start(2), m.end(2)))
    return out


def values(names: set[str]) -> dict[str, float]:
    """Each named figure computed (once)."""
    return {n: FIGURES[n].compute() for n in sorted(names)}


def problems(fast: bool = False) -> list[str]:
    """Spans that name no figure or quote a value off by more than its tolerance."""
    found = spans()
    names = {s.name for s in found if s.name in FIGURES and _computable(FIGURES[s.name], fast)}
    vals = values(names)
    out = [f"{s.document.name}: fig:{s.name} is not a registered figure"
           for s in found if s.name not in FIGURES]
    for s in found:
        if s.name in vals and not FIGURES[s.name].agrees(s.shown, vals[s.name]):
            out.append(f"{s.document.name}: fig:{s.name} says {s.shown!r}, a fresh run gives "
                       f"{FIGURES[s.name].text(vals[s.name])!r}")
    return out


def write(fast: bool = False) -> int:
    """Rewrite every span from a fresh run; the number of spans changed."""
    found = spans()
    names = {s.name for s in found if s.name in FIGURES and _computable(FIGURES[s.name], fast)}
    vals = values(names)
    changed = 0
    for doc in DOCUMENTS:
        text = doc.read_text(encoding="utf-8")

        def repl(m: re.Match[str]) -> str:
            nonlocal changed
            name = m.group(1)
            if name not in vals:
                return m.group(0)
            new = FIGURES[name].text(vals[name])
            changed += new != m.group(2)
            return f"<!-- fig:{name} -->{new}<!-- /fig -->"

        new_text = MARK.sub(repl, text)
        if new_text != text:
            doc.write_text(new_text, encoding="utf-8")
    return changed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--write", action="store_true", help="rewrite the spans from fresh runs")
    ap.add_argument("--list", action="store_true", help="print every figure's fresh value")
    ap.add_argument("--fast", action="store_true", help="leave out the slow figures")
    a = ap.parse_args(argv)
    if a.list:
        for name, f in FIGURES.items():
            if not _computable(f, a.fast):
                continue
            print(f"{name:32s} {f.text(f.compute())}")
        return 0
    if a.write:
        print(f"{write(a.fast)} figures rewritten")
        return 0
    bad = problems(a.fast)
    for line in bad:
        print(line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
