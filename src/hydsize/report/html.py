"""The calculation sheet of a design: ``hydsize report`` (docs/report.md).

:func:`build_report` turns the results of a design — its file, the selection re-run, the
simulation, the linear analysis (computed by :mod:`hydsize.workflows.report`) — into a
:class:`Report` of plain, already formatted strings and figures, and :func:`render_html` /
:func:`render_markdown` fill the Jinja2 templates of ``report/templates/`` with it; this
module loads, builds and simulates nothing, and writes no file.  The HTML is one self-contained
file (CSS inline, plots inline as SVG); the Markdown references PNGs written beside it.
Every string that comes from a user (file names, requirement values, part data, notes) is
escaped by the template engine (HTML: autoescape; Markdown: a finaliser that escapes HTML
and table pipes), never concatenated into markup.

Jinja2 is imported only here, and this module only by the ``report`` job.
"""

from __future__ import annotations

import datetime as _dt
import math
import platform
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hydsize import __version__
from hydsize.catalog.schema import FIELDS
from hydsize.catalog.select import SETTINGS_UNITS, DesignSelection
from hydsize.checks import Check
from hydsize.io.requirements_file import REQUIREMENT_KEYS
from hydsize.report.selection import DISPLAY_UNITS, ROLE_TITLES, check_text, format_value
from hydsize.requirements import ROLES
from hydsize.simulation.parameters import parameter_fields
from hydsize.sizing import SIZING_UNITS

#: The sizing chain (docs/model.md §2): key, symbol, equation, formula, input keys.
SIZING_STEPS: tuple[tuple[str, str, str, str, tuple[str, ...]], ...] = (
    ("omega_n", "ω_n", "(4.1)", "ω_n = 6 / t_s", ("req:settling_time",)),
    ("v_max", "v_max", "(4.2)", "v_max = 0.37 · x_st · ω_n", ("req:max_step", "omega_n")),
    ("p_load", "p_L", "(4.3)", "p_L = 2/3 · p_S", ("req:supply_pressure",)),
    ("area_required", "A_e", "(4.4)", "A_e = (B · v_max + F_L) / p_L",
     ("req:viscous_friction", "v_max", "req:load_force", "p_load")),
    ("cylinder_area", "A", "catalogue", "A of the chosen cylinder ≥ A_e", ("area_required",)),
    ("flow_required", "q", "(4.5)", "q = A · v_max", ("cylinder_area", "v_max")),
    ("pump_flow", "q_pump", "", "q_pump = q · (1 + margin)", ("flow_required", "req:flow_margin")),
    ("pump_displacement", "D", "", "D = q_pump / n", ("pump_flow", "req:pump_speed")),
    ("p_load_vmax", "p_L,vmax", "(4.6)", "p_L,vmax = (B · v_max + F_L) / A",
     ("req:viscous_friction", "v_max", "req:load_force", "cylinder_area")),
    ("dp_valve", "Δp_T", "(4.7)", "Δp_T = p_S − p_L,vmax", ("req:supply_pressure", "p_load_vmax")),
    ("kv_required", "K_v", "(4.8)", "K_v = q / √Δp_T", ("flow_required", "dp_valve")),
    ("kv_min", "K_v,min", "(4.9)", "K_v / f", ("kv_required", "req:kv_band_factor")),
    ("kv_max", "K_v,max", "(4.9)", "f · K_v", ("kv_required", "req:kv_band_factor")),
    ("area_ratio", "A_S/A_T", "(3.38)", "A_S/A_T = p_T / p_S",
     ("req:reservoir_pressure", "req:supply_pressure")),
    ("reservoir_pressure", "p_T", "", "target static reservoir pressure",
     ("req:reservoir_pressure",)),
    ("accumulator_precharge", "p_0", "", "p_0 = fraction × working pressure",
     ("req:accumulator_precharge_fraction", "req:accumulator_working_pressure")),
    ("relief_cracking_pressure", "p_cr", "", "relief cracking pressure (default p_S)",
     ("req:relief_cracking_pressure",)),
    ("omega_h", "ω_h", "", "ω_h = √(4βA²/(V_t M)), V_t = A · stroke",
     ("req:bulk_modulus", "cylinder_area", "req:moving_mass")),
    ("valve_frequency_min", "ω_v,min", "", "ratio × ω_n", ("req:valve_frequency_ratio", "omega_n")),
)
#: A differential cylinder's steps (docs/model.md §2 "Differential cylinders"): they replace
#: the rows of the same key and follow the chain.
DIFFERENTIAL_STEPS: tuple[tuple[str, str, str, str, tuple[str, ...]], ...] = (
    ("kv_required", "K_v", "(D.5)", "K_v = max(K_v,ext, K_v,ret)",
     ("kv_required_extension", "kv_required_retraction")),
    ("omega_h", "ω_h,min", "(D.8)", "ω_h,min = √(β(√A_A + √A_B)²/(L M))",
     ("req:bulk_modulus", "cylinder_area", "rod_side_area", "req:moving_mass")),
    ("cylinder_area_ratio", "φ", "catalogue", "φ = A_A / A_B", ("cylinder_area", "rod_side_area")),
    ("rod_side_area_required", "A_e,B", "(D.9)", "A_e,B = (B · v_max + F_R) / p_L",
     ("req:viscous_friction", "v_max", "req:retraction_load", "p_load")),
    ("rod_side_area", "A_B", "catalogue", "A_B of the chosen cylinder ≥ A_e,B",
     ("rod_side_area_required",)),
    ("flow_required_retraction", "q_B", "(4.5)", "q_B = A_B · v_max", ("rod_side_area", "v_max")),
    ("p_load_vmax_retraction", "p_L,ret", "(4.6)", "p_L,ret = (B · v_max + F_R) / A_B",
     ("req:viscous_friction", "v_max", "req:retraction_load", "rod_side_area")),
    ("kv_required_extension", "K_v,ext", "(D.5)", "q_A √((1 + r²/φ³)/2) / √(p_S − p_L)",
     ("flow_required", "p_load_vmax", "cylinder_area_ratio")),
    ("kv_required_retraction", "K_v,ret", "(D.5)", "r q_B √((1 + φ³/r²)/2) / √(p_S − p_L,ret)",
     ("flow_required_retraction", "p_load_vmax_retraction", "cylinder_area_ratio")),
    ("kv_required_matched", "K_v,r=φ", "(D.5)", "K_v with a spool matched to φ (r = φ)",
     ("flow_required", "flow_required_retraction", "cylinder_area_ratio")),
    ("chamber_pressure_a_rest", "p_A,0", "(D.1)", "p_A = (F_L + (p_S + p_T) A_B)/(A_A + A_B)",
     ("req:load_force", "req:supply_pressure", "req:reservoir_pressure")),
    ("chamber_pressure_b_rest", "p_B,0", "(D.1)", "p_B = p_S + p_T − p_A",
     ("chamber_pressure_a_rest",)),
    ("reversal_pressure_jump", "Δp_A,rev", "(D.4)", "|p_T + (φ/r)² Δp_B,ret − (p_S − Δp_A,ext)|",
     ("req:supply_pressure", "req:load_force", "cylinder_area_ratio")),
    ("omega_h_position", "x*", "(D.7)", "V_A/V_B = φ^{3/2}", ("cylinder_area_ratio",)),
    ("differential_volume", "ΔV", "§3.6", "ΔV = (A_A − A_B) · L", ("cylinder_area", "rod_side_area")),
)
_REQ_UNITS = {"settling_time": "s", "max_step": "m", "supply_pressure": "Pa",
              "viscous_friction": "N*s/m", "load_force": "N", "flow_margin": "1",
              "pump_speed": "revolution/s", "kv_band_factor": "1", "reservoir_pressure": "Pa",
              "accumulator_precharge_fraction": "1", "accumulator_working_pressure": "Pa",
              "relief_cracking_pressure": "Pa", "bulk_modulus": "Pa", "moving_mass": "kg",
              "valve_frequency_ratio": "1", "retraction_load": "N"}
_EXTRA_DISPLAY = {"rad/s": "rad/s", "N*s/m": "N*s/m", "N": "N", "s": "s",
                  "revolution/s": "rpm", "m**3": "cm**3", "m**3/rev": "cm**3"}

TEMPLATES = Path(__file__).parent / "templates"


@dataclass
class Figure:
    """One figure: a file-safe name, a caption, its SVG text and its PNG bytes."""

    name: str
    caption: str
    svg: str = ""
    png: bytes = b""


@dataclass
class Table:
    """A table for the templates: header cells and rows of cells (plain strings)."""

    header: list[str]
    rows: list[list[str]]
    caption: str = ""
    status_column: int | None = None  #: index of a pass/FAIL/unknown column (styled)
    #: the role of a selection table: its unknown criteria are named ``role.criterion``,
    #: as ``size`` and ``check`` name them
    role: str | None = None


@dataclass
class Section:
    """One numbered section: paragraphs, tables and figures, in that order."""

    key: str
    title: str
    paragraphs: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    verdict: str = ""  #: "pass", "FAIL", "unknown" or ""


@dataclass
class Report:
    title: str
    design: str
    verdict: str
    generated: str
    sections: list[Section]

    def failures(self) -> list[str]:
        """The sheet's failing verdicts, named as ``size``, ``check`` and ``simulate`` name
        them: ``role.criterion`` of the chosen parts, ``section.check`` of the others."""
        out: list[str] = []
        for sec in self.sections:
            for table, row, col in _status_rows(sec):
                if sec.key == "selection":
                    if row[0].startswith("► "):
                        out += _chosen_criteria(table, row, col, "FAIL")
                elif row[col] == "FAIL":
                    out.append(f"{sec.key}.{row[0]}")
        return list(dict.fromkeys(out))

    def unknown(self) -> list[str]:
        """What the sheet leaves unknown: the chosen parts' criteria, the simulated and
        linear checks whose status is unknown, and sections that could not be computed."""
        out: list[str] = []
        for sec in self.sections:
            found = False
            for table, row, col in _status_rows(sec):
                if sec.key == "selection":
                    if not row[0].startswith("► "):  # a candidate, not the chosen part
                        continue
                    # each unknown criterion of the chosen part (whatever its overall
                    # result), named as size and check name it
                    named = _chosen_criteria(table, row, col, "unknown")
                    if not named and row[col] == "unknown":
                        named = [f"selection.{row[1]}"]
                    out += named
                    found = found or bool(named)
                elif row[col] == "unknown":
                    out.append(f"{sec.key}.{row[0]}")
                    found = True
            if sec.verdict == "unknown" and not found:
                out.append(sec.key)
        return out


def _status_rows(section: Section) -> Iterator[tuple[Table, list[str], int]]:
    """Each row of ``section``'s tables that have a status column, with its table and the
    column's index."""
    for table in section.tables:
        if table.status_column is not None:
            for row in table.rows:
                yield table, row, table.status_column


def _chosen_criteria(table: Table, row: list[str], col: int, status: str) -> list[str]:
    """The criteria of a chosen part's selection row whose cell reads ``status``, named
    ``role.criterion`` as ``size`` and ``check`` name them."""
    return [f"{table.role or 'selection'}.{h}"
            for h, cell in zip(table.header[2:col], row[2:col], strict=True)
            if cell.endswith(f" {status}")]


def _pretty(unit: str) -> str:
    """``kg/m**3`` → ``kg/m³``, ``N*s/m`` → ``N·s/m`` (display only;
    :func:`hydsize.units.engineering_unit`)."""
    from hydsize.units import engineering_unit

    return engineering_unit(unit) if unit != "1" else unit


def design_name(file: str) -> str:
    """How a sheet names its design: the file's name, or "bundled example NAME" for the
    ``<example NAME>`` of a bundled example."""
    if file.startswith("<example ") and file.endswith(">"):
        return f"bundled example {file[len('<example '):-1]}"
    return Path(file).name


def _status(passed: bool | None) -> str:
    return "pass" if passed is True else "FAIL" if passed is False else "unknown"


def _fmt_si(value: float | None, unit: str) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if unit in _EXTRA_DISPLAY:
        from hydsize.units import to_unit

        disp = _EXTRA_DISPLAY[unit]
        v = value if disp == unit else to_unit(value, unit, disp)
        return f"{v:.4g} {_pretty(disp)}"
    return format_value(value, unit)


# ----------------------------------------------------------------------------- figures

def _render_figure(fig: Any, name: str, caption: str, want_svg: bool,
                   want_png: bool) -> Figure:
    import matplotlib

    from hydsize.report.figures import figure_bytes

    out = Figure(name, caption)
    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": f"hydsize-{name}"}):
        if want_svg:
            out.svg = figure_bytes(fig, "svg").decode("utf-8")
        if want_png:
            out.png = figure_bytes(fig, "png")
    return out


def _simulation_figures(result: Any, want_svg: bool, want_png: bool) -> list[Figure]:
    from hydsize.report.figures.simulation import sheet_figures

    return [_render_figure(fig, name, title, want_svg, want_png)
            for name, title, fig in sheet_figures(result)]


# ----------------------------------------------------------------------------- sections

def _requirements_section(loaded: Any) -> Section:
    keys = {(k.section, k.name): k for k in REQUIREMENT_KEYS}
    rows = []
    for sec, table in loaded.requirements_raw.items():
        if not isinstance(table, Mapping):
            continue
        for name, raw in table.items():
            k = keys.get((sec, name))
            meaning = k.doc if k else ("part id pinned for this role" if sec == "selection"
                                       else "")
            rows.append([f"{sec}.{name}", str(raw), _pretty(k.unit) if k and k.unit else "",
                         meaning])
    given = {(s, n) for s, t in loaded.requirements_raw.items() if isinstance(t, Mapping)
             for n in t}
    defaults = [[f"{k.section}.{k.name}", k.default, _pretty(k.unit or ""), k.doc]
                for k in REQUIREMENT_KEYS if not k.required and (k.section, k.name) not in given]
    return Section("requirements", "Requirements", [
        "The requirements exactly as written in the design file (pressures gauge unless the "
        "key ends in _abs), then the defaults that apply to the keys left out."],
        [Table(["key", "value as written", "SI unit", "meaning"], rows, "as given"),
         Table(["key", "default", "SI unit", "meaning"], defaults, "defaults in force")])


def _sizing_section(loaded: Any) -> Section:
    req = loaded.requirements
    sz = loaded.sizing

    def val(key: str) -> str:
        if key.startswith("req:"):
            nm = key[4:]
            v = (getattr(req.fluid, nm) if nm == "bulk_modulus" else getattr(req, nm))
            if nm == "bulk_modulus":
                return f"{nm} = {v / 1e9:.4g} GPa"
            return f"{nm} = {_fmt_si(v, _REQ_UNITS.get(nm, '1'))}"
        return f"{key} = {_fmt_si(sz.get(key), SIZING_UNITS.get(key, '1'))}"

    steps = list(SIZING_STEPS)
    if sz.get("cylinder_area_ratio", 1.0) > 1.0:
        diff = {step[0]: step for step in DIFFERENTIAL_STEPS}
        steps = [diff.pop(step[0], step) for step in steps] + list(diff.values())
    rows = [[symbol, eq, formula, "; ".join(val(i) for i in inputs),
             _fmt_si(sz.get(key), SIZING_UNITS[key])]
            for key, symbol, eq, formula, inputs in steps if key in sz]
    return Section("sizing", "Sizing, step by step", [
        "The method of Furst & De Negri (2002) as the thesis applies it (docs/model.md §2), "
        "with the chosen cylinder's area from (4.5) on. Equation numbers are the thesis's; "
        "(D.x) are hydsize's for a differential cylinder (docs/model.md §2)."],
        [Table(["symbol", "equation", "formula", "inputs", "result"], rows)])


def _selection_section(loaded: Any, sel: DesignSelection) -> Section:
    sec = Section("selection", "Part selection", [
        "Every candidate of the catalogues against every criterion of its role, with the "
        "rule that chose among the adequate ones (docs/catalogs.md). Re-run from the "
        "design's requirements on the catalogues in use."], verdict=_status(sel.passed))
    for role in ROLES:
        rs = sel.roles.get(role)
        if rs is None:
            continue
        names: list[str] = []
        for e in rs.candidates:
            for c in e.checks:
                if c.name not in names:
                    names.append(c.name)
        rows = []
        for e in rs.candidates:
            chosen = rs.chosen is not None and e.part.id == rs.chosen.id
            cells = [("► " if chosen else "") + e.part.type_code, e.part.id]
            for n in names:
                ck = e.check(n)
                cells.append("–" if ck is None else f"{check_text(ck)} {_status(ck.passed)}")
            cells.append(_status(e.passed))
            rows.append(cells)
        descs = {c.name: c.description for e in rs.candidates for c in e.checks}
        # the rule as the chosen part's evaluation states it (a rule can cite its own data)
        if rs.evaluation is not None:
            descs |= {c.name: c.description for c in rs.evaluation.checks}
        design_part = loaded.parts.get(role)
        caption = (f"{ROLE_TITLES.get(role, role)}: "
                   + (f"chosen {rs.chosen.label} [{rs.chosen.id}]" if rs.chosen
                      else "no part meets every criterion")
                   + f" — rule: {rs.rule}")
        sec.tables.append(Table(["candidate", "id", *names, "result"], rows, caption,
                                status_column=len(names) + 2, role=role))
        notes = [f"{n}: {descs[n]}" for n in names]
        if rs.diagnosis:
            notes.append(f"diagnosis: {rs.diagnosis}")
        if design_part is not None and (rs.chosen is None or rs.chosen.id != design_part.id):
            notes.append(f"the design file carries {design_part.id}"
                         + (" (closest candidate: none passes)" if rs.chosen is None else ""))
        sec.tables.append(Table(["criterion / note"], [[n] for n in notes],
                                f"{ROLE_TITLES.get(role, role)}: criteria and diagnosis"))
    sec.paragraphs += [f"note: {n}" for n in sel.notes]
    return sec


def _parts_section(loaded: Any) -> Section:
    sec = Section("parts", "Chosen parts and the source of every value", [
        "The parts written into the design file, each value as the catalogue gives it, with "
        "its source document (page or table); derived values say how they were derived."])
    for role in ROLES:
        part = loaded.parts.get(role)
        if part is None:
            continue
        rows = []
        for name, spec in FIELDS[part.role].items():
            if name not in part.data:
                continue
            v = part.data[name]
            written = part.raw.get(name)
            if isinstance(written, str):
                shown = written
            elif isinstance(v, bool):
                shown = "yes" if v else "no"
            elif isinstance(v, float):
                shown = format_value(v, spec.unit, spec.display)
            else:
                shown = str(v)
            mark = "derived" if name in part.derived else "assumed" if name in part.assumed else ""
            src = (f"assumed: {part.assumed[name]}" if name in part.assumed
                   else part.field_source(name))
            rows.append([name, shown, mark, src])
        missing = [n for n in FIELDS[part.role] if n not in part.data]
        cap = f"{ROLE_TITLES.get(role, role)}: {part.label} [{part.id}] — {part.source}"
        sec.tables.append(Table(["field", "value", "mark", "source / derivation"], rows, cap))
        if missing:
            sec.paragraphs.append(f"{part.id}: not given by the sources (unknown): "
                                  + ", ".join(missing))
    settings = [[k, _fmt_si(v, SETTINGS_UNITS.get(k, "1"))] for k, v in loaded.settings.items()]
    if settings:
        sec.tables.append(Table(["setting", "value"], settings, "settings the selection made"))
    return sec


def _specification_section(loaded: Any) -> Section | None:
    """One specification sheet per part designed to specification (docs/report.md), None
    when every part is a catalogue part."""
    from hydsize.catalog.custom import specification_rows

    custom = [loaded.parts[r] for r in ROLES
              if loaded.parts.get(r) is not None and loaded.parts[r].custom]
    if not custom:
        return None
    sec = Section("specification", "Parts to be procured to specification", [
        "No catalogue part met the requirements in these roles: hydsize designed each to a "
        "procurement specification (docs/catalogs.md \"Parts designed to specification\"). "
        "Every value with the rule or source it follows; an estimated value with its range "
        "(the robustness runs and the assumption ledger cover it)."])
    for part in custom:
        standard = str(part.raw.get("specification", {}).get("standard", ""))
        rows = [[k, value, rule] for k, _desc, value, rule in specification_rows(part)]
        sec.tables.append(Table(
            ["value", "specified", "rule / source"], rows,
            f"{ROLE_TITLES.get(part.role, part.role)} specification sheet: {part.id} — "
            f"{standard}"))
    return sec


def _check_rows(checks: list[Check], value_text: Callable[[Check], str]) -> list[list[str]]:
    return [[c.name, value_text(c), _status(c.passed), c.description] for c in checks]


def _simulation_section(result: Any | None, message: str, want_svg: bool,
                        want_png: bool) -> Section:
    sec = Section("simulation", "Simulation verdicts")
    if result is None:
        sec.paragraphs.append(f"The design was not simulated: {message}")
        sec.verdict = "unknown"
        return sec
    sec.verdict = _status(result.passed)
    s = result.solver
    sec.paragraphs.append(
        f"Scenario {result.scenario.name} ({result.scenario.provenance}), "
        f"{result.scenario.duration:g} s, from the {result.initial} state. Solver "
        f"{s.method}, rtol {s.rtol:g}, atol {s.atol:g} × state scale, {s.nsteps} steps, "
        f"nfev {s.nfev}, wall time {s.wall_time:.3f} s (docs/simulation.md).")
    steps = ", ".join("never" if x is None else f"{x:.3f} s" for x in result.settling_times)
    if steps:
        sec.paragraphs.append(f"Settling time of each step (2 % band): {steps}.")
    sec.tables.append(Table(
        ["check", "value vs limit", "verdict", "rule"],
        _check_rows(result.checks, lambda c: check_text(c) if c.limit is not None else
                    ("?" if c.value is None else format_value(c.value, c.unit))),
        "checks", status_column=2))
    metrics = []
    for k, m in result.metrics.items():
        if isinstance(m.value, bool):
            txt = "yes" if m.value else "no"
        elif m.value is None:
            txt = "—"
        else:
            txt = _fmt_si(float(m.value), m.unit)
        metrics.append([k, txt, m.note])
    sec.tables.append(Table(["metric", "value", "note"], metrics, "metrics"))
    sec.figures = _simulation_figures(result, want_svg, want_png)
    return sec


def _analysis_section(res: Any | None, message: str, want_svg: bool,
                      want_png: bool) -> Section:
    from hydsize.report.analysis import check_value_text, limit_text
    from hydsize.report.figures.analysis import bode_figure, loop_figure, step_figure

    sec = Section("analysis", "Linear analysis")
    if res is None:
        sec.paragraphs.append(f"No linear analysis: {message}")
        sec.verdict = "unknown"
        return sec
    sec.verdict = _status(res.passed)
    lin = res.linearization
    j = lin.jacobian
    mg = res.margins
    sec.paragraphs += [
        f"Linearised at the hold equilibrium x_ref = {lin.reference_position * 1e3:.4g} mm, "
        f"F_L = {lin.load_force:.4g} N, p_S = {lin.equilibrium['p_S'] / 1e5:.4g} bar (gauge). "
        f"Jacobian of the simulator's own right-hand side by {j.method} (first step "
        f"{j.first_step:g} × state scale; the last two estimates agree to "
        f"{j.max_relative_change:.2g}) (docs/analysis.md).",
        f"Closed loop x_ref → x_c: −3 dB bandwidth {_fmt_si(res.bandwidth, 'rad/s')} against "
        f"ω_n = {res.omega_n:.4g} rad/s (4.1). Loop opened at the controller output: gain "
        f"margin {'∞' if math.isinf(mg.gain_margin) else f'{mg.gain_margin_db:.3g} dB'} at "
        f"{_fmt_si(mg.phase_crossover, 'rad/s')}, phase margin {mg.phase_margin_deg:.3g}° at "
        f"{_fmt_si(mg.gain_crossover, 'rad/s')}.",
    ]
    if res.nonlinear_message:
        sec.paragraphs.append(res.nonlinear_message)
    sec.tables.append(Table(
        ["mode", "f [Hz]", "ω [rad/s]", "ζ", "states taking part (share)"],
        [[m.name, f"{m.frequency_hz:.4g}", f"{m.frequency:.4g}", f"{m.damping:.3g}",
          ", ".join(f"{k} {v:.2f}" for k, v in m.states.items())] for m in res.modes],
        "modes, slowest first (participation factors)"))
    rows = []
    for key, unit, f in (("RiseTime", "s", 1.0), ("SettlingTime", "s", 1.0),
                         ("Overshoot", "%", 1.0), ("Peak", "mm", 1e3), ("PeakTime", "s", 1.0)):
        lv = res.step_linear.get(key)
        nv = res.step_nonlinear.get(key) if res.step_nonlinear else None
        rows.append([key, "—" if lv is None or not math.isfinite(lv) else f"{lv * f:.4g}",
                     "—" if nv is None or not math.isfinite(nv) else f"{nv * f:.4g}", unit])
    sec.tables.append(Table(["metric", "linear", "nonlinear", "unit"], rows,
                            f"step of {res.step_size * 1e3:.4g} mm"))
    sec.tables.append(Table(
        ["check", "value vs limit", "verdict", "rule"],
        [[c.name, f"{check_value_text(c.name, c.value, c.unit)} vs "
                  f"{limit_text(c.name, c.limit, c.unit)}", _status(c.passed), c.description]
         for c in res.checks], "checks", status_column=2))
    sec.figures = [
        _render_figure(bode_figure(res), "bode", "Closed-loop Bode plot", want_svg, want_png),
        _render_figure(loop_figure(res), "loop", "Loop opened at the controller output",
                       want_svg, want_png),
        _render_figure(step_figure(res), "step", "Linear step beside the nonlinear simulation",
                       want_svg, want_png),
    ]
    return sec


def _flatten(prefix: str, obj: Any, rows: list[list[str]]) -> None:
    if isinstance(obj, Mapping):
        for k, v in obj.items():
            _flatten(f"{prefix}.{k}" if prefix else str(k), v, rows)
    elif isinstance(obj, list) and obj and all(isinstance(v, Mapping) for v in obj):
        for i, v in enumerate(obj):
            _flatten(f"{prefix}[{i}]", v, rows)
    else:
        rows.append([prefix, ", ".join(map(_result_value, obj)) if isinstance(obj, list)
                     else _result_value(obj)])


_SI_STRING = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s+(\S+)\s*$")


def _result_value(v: Any) -> str:
    """A value of a result table for people: booleans in TOML spelling, an SI string with
    a known unit (``"427586.03 Pa"``) in engineering units (``4.276 bar``), else as written."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, str):
        m = _SI_STRING.match(v)
        if m and m.group(2) in DISPLAY_UNITS and m.group(2) != "1":
            try:
                return format_value(float(m.group(1)), m.group(2))
            except Exception:  # an unexpected unit spelling: show it as written
                return v
    return str(v)


def _extras_section(extras: Mapping[str, Any]) -> Section:
    sec = Section("robustness", "Robustness and sweep results")
    if not extras:
        sec.paragraphs.append("The design file carries no verification, robustness or sweep "
                              "results (hydsize size --verify writes them).")
        return sec
    sec.paragraphs.append("Tables of the design file beyond the design itself, shown as "
                          "written.")
    for name, table in extras.items():
        rows: list[list[str]] = []
        _flatten("", table, rows)
        sec.tables.append(Table(["key", "value"], rows, f"[{name}]"))
    return sec


def _provenance_section(doc: Mapping[str, Any], loaded: Any) -> Section:
    prov = doc.get("provenance", {}) if isinstance(doc.get("provenance"), Mapping) else {}
    rows = []
    for sec_name, fld, unit, disp, _default, docu, _source in parameter_fields():
        v = loaded.simulation.get(sec_name, {}).get(fld)
        where = prov.get(sec_name, {}).get(fld, "") if isinstance(prov.get(sec_name),
                                                                   Mapping) else ""
        if v is None:
            txt = "missing"
        elif not isinstance(v, (int, float)) or isinstance(v, bool):
            txt = str(v)  # a text or flag parameter (e.g. a model choice)
        elif unit == "1" or disp == unit:
            txt = f"{v:.6g} {'' if unit == '1' else _pretty(unit)}".strip()
        else:
            from hydsize.units import to_unit

            txt = f"{to_unit(v, unit, disp):.6g} {_pretty(disp)}"
        rows.append([f"{sec_name}.{fld}", txt, docu, str(where) or "edited or not recorded"])
    return Section("provenance", "Provenance of every simulation parameter", [
        "Where each value of the design's [simulation] tables comes from: a part's catalogue "
        "data, the requirements, a setting of the selection, an estimate by a stated rule from "
        "the part's rated data (ESTIMATED, with its plausible range), or the simulator's "
        "documented default with its source."],
        [Table(["parameter", "value", "meaning", "source"], rows)])


def _version_section(result: Any | None, analysis: Any | None, generated: str) -> Section:
    import numpy
    import scipy

    rows = [["hydsize", __version__], ["generated (UTC)", generated],
            ["Python", platform.python_version()], ["numpy", numpy.__version__],
            ["scipy", scipy.__version__]]
    if result is not None:
        s = result.solver
        rows += [["solver", s.method], ["rtol / atol", f"{s.rtol:g} / {s.atol:g} × state scale"],
                 ["max step", f"{s.max_step:g} s"],
                 ["steps / rejected", f"{s.nsteps} / {s.nrejected}"],
                 ["nfev / njev / nlu", f"{s.nfev} / {s.njev} / {s.nlu}"],
                 ["solver message", s.message]]
    if analysis is not None:
        rows.append(["Jacobian", analysis.linearization.jacobian.method])
    return Section("version", "hydsize version and solver", [], [Table(["item", "value"], rows)])


# ----------------------------------------------------------------------------- assembly

def build_report(loaded: Any, doc: Mapping[str, Any], selection: DesignSelection,
                 result: Any | None, analysis: Any | None, *,
                 extras: Mapping[str, Any] | None = None, want_svg: bool = True,
                 want_png: bool = False, not_simulated: str = "not requested",
                 not_analysed: str = "not requested", ledger: Any | None = None,
                 not_ledgered: str = "") -> Report:
    """The calculation sheet of ``loaded`` (a LoadedDesign) and its raw ``doc``.

    ``selection`` is the selection re-run from the design's requirements on the catalogues
    in use; ``result`` the simulation of the step train (docs/simulation.md) and
    ``analysis`` the linear analysis (``hydsize analyze``), or None with the reason in
    ``not_simulated`` / ``not_analysed``; ``ledger`` the assumption ledger on the step
    train (:class:`hydsize.assumptions.LedgerResult`), or None with the reason in
    ``not_ledgered`` (empty: the design stores no assumed parameter); ``extras`` the design
    file's result tables.
    """
    generated = _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M:%S")
    from hydsize.report.assumptions import assumptions_section

    spec_sec = _specification_section(loaded)
    sections = [_requirements_section(loaded), _sizing_section(loaded),
                _selection_section(loaded, selection), _parts_section(loaded),
                *([spec_sec] if spec_sec is not None else []),
                _simulation_section(result, not_simulated, want_svg, want_png),
                _analysis_section(analysis, not_analysed, want_svg, want_png),
                assumptions_section(ledger, not_ledgered),
                _extras_section(extras or {}), _provenance_section(doc, loaded),
                _version_section(result, analysis, generated)]
    verdicts = [s.verdict for s in sections if s.verdict]
    overall = "FAIL" if "FAIL" in verdicts else "pass" if verdicts else "unknown"
    return Report(f"hydsize calculation sheet — {design_name(loaded.file)}", loaded.file,
                  overall, generated, sections)


def _environment(markdown: bool) -> Any:
    import jinja2

    if markdown:
        def md(value: Any) -> Any:
            if isinstance(value, jinja2.runtime.Undefined):
                return ""
            if isinstance(value, MarkdownSafe):
                return str(value)
            text = str(value)
            for a, b in (("&", "&amp;"), ("<", "&lt;"), (">", "&gt;"), ("|", "\\|"),
                         ("*", "\\*"), ("\n", " ")):
                text = text.replace(a, b)
            return text

        return jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=False,
                                  finalize=md, undefined=jinja2.StrictUndefined,
                                  keep_trailing_newline=True, trim_blocks=True,
                                  lstrip_blocks=True)
    return jinja2.Environment(loader=jinja2.FileSystemLoader(TEMPLATES),
                              autoescape=jinja2.select_autoescape(["html", "j2"],
                                                                  default_for_string=True,
                                                                  default=True),
                              undefined=jinja2.StrictUndefined, trim_blocks=True,
                              lstrip_blocks=True)


class MarkdownSafe(str):
    """Markdown the report itself writes (image links): not escaped."""


def render_html(report: Report) -> str:
    """The self-contained HTML sheet (inline CSS and SVG; user strings autoescaped)."""
    import markupsafe

    env = _environment(False)
    svgs = {f.name: markupsafe.Markup(f.svg) for s in report.sections for f in s.figures}
    return env.get_template("report.html.j2").render(report=report, svgs=svgs)


def render_markdown(report: Report, figure_dir: str) -> str:
    """The Markdown sheet; figures referenced as ``figure_dir/NAME.png``."""
    env = _environment(True)
    links = {f.name: MarkdownSafe(markdown_image(f.caption, f"{figure_dir}/{f.name}.png"))
             for s in report.sections for f in s.figures}
    return env.get_template("report.md.j2").render(report=report, links=links)


def markdown_image(alt: str, path: str) -> str:
    """A CommonMark image ``![alt](dest)`` that every renderer reads, whatever the path holds.

    The destination is percent-encoded (RFC 3986; a space is ``%20``, as in any URL), which
    CommonMark, GitHub, Pandoc and the original Markdown.pl all read, rather than the
    ``<…>`` form that only CommonMark-era renderers know; ``/`` stays a separator.  In the
    alt text every ASCII punctuation character is backslash-escaped (CommonMark §2.4: it
    stays literal, ``*x*`` is not emphasis and ``]`` does not end the text) and line ends
    become spaces.
    """
    import string
    from urllib.parse import quote

    text = "".join("\\" + c if c in string.punctuation else c for c in " ".join(alt.split()))
    return f"![{text}]({quote(path, safe='/')})"
