"""Sizing results for people (a rich table) and for pipelines (JSON, SI)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from rich.console import Console
from rich.table import Table

from hydsize.sizing import SIZING_UNITS, SizingResult
from hydsize.units import to_unit

if TYPE_CHECKING:
    from hydsize.catalog.loader import Catalog
    from hydsize.search.build import BuiltDesign

#: field → (symbol, description, display unit, formula)
SIZING_ROWS: dict[str, tuple[str, str, str, str]] = {
    "omega_n": ("ω_n", "natural frequency of the reference response", "rad/s", "(4.1)"),
    "v_max": ("v_max", "maximum velocity", "m/s", "(4.2)"),
    "p_load": ("p_L", "design load pressure (gauge)", "bar", "(4.3)"),
    "area_required": ("A_e", "required effective area", "cm**2", "(4.4)"),
    "cylinder_area": ("A", "effective area of the chosen cylinder", "cm**2", "catalogue"),
    "flow_required": ("q", "required flow", "L/min", "(4.5)"),
    "pump_flow": ("q_P", "pump flow with margin", "L/min", "q·(1+margin)"),
    "pump_displacement": ("D", "pump displacement needed at the speed", "cm**3", "q_P / n"),
    "p_load_vmax": ("p_L,vmax", "load pressure at v_max (gauge)", "bar", "(4.6)"),
    "dp_valve": ("Δp_T", "total valve pressure drop at v_max", "bar", "(4.7)"),
    "kv_required": ("K_v", "required valve flow coefficient", "m**3/(s*Pa**0.5)", "(4.8)"),
    "kv_min": ("K_v,min", "lowest acceptable catalogue K_v", "m**3/(s*Pa**0.5)", "(4.9)"),
    "kv_max": ("K_v,max", "highest acceptable catalogue K_v", "m**3/(s*Pa**0.5)", "(4.9)"),
    "area_ratio": ("A_S/A_T", "reservoir area ratio", "1", "(3.38)"),
    "reservoir_pressure": ("p_T", "target static reservoir pressure (gauge)", "bar", "input"),
    "accumulator_precharge": ("p_0", "accumulator gas pre-charge (gauge)", "bar",
                              "fraction × p_work"),
    "relief_cracking_pressure": ("p_cr", "relief valve cracking pressure (gauge)", "bar",
                                 "input"),
    "omega_h": ("ω_h", "hydraulic natural frequency of the cylinder", "rad/s",
                "√(4βA²/(V_t M))"),
    "valve_frequency_min": ("ω_v,min", "servo-valve natural frequency wanted", "rad/s",
                            "ratio × ω_n"),
    "accumulator_volume_required": ("V_0", "accumulator gas volume required", "L",
                                    "max(motion, hold)"),
    "accumulator_volume_motion": ("V_0,a", "gas volume for the motion deficit", "L",
                                  "ΔV_a / gas law"),
    "accumulator_volume_hold": ("V_0,b", "gas volume for the pump-loss hold", "L",
                                "q_L t_h / gas law"),
    "accumulator_hold_pressure": ("p_hold", "lowest p_S holding the load (gauge)", "bar",
                                  "1.1 (F_L/A + Δp_edge)/(1 − A_S/A_T)"),
}


#: Rows of the pump-loss hold, sized only for ``[accumulator] hold_time``: "—" without one
#: (a 0 there would read as a result).
NO_HOLD_ROWS = frozenset({"accumulator_volume_hold", "accumulator_hold_pressure"})

#: Rows shown for a differential cylinder only (φ > 1; docs/model.md §2 "Differential
#: cylinders"), after the rows above.
DIFFERENTIAL_ROWS: dict[str, tuple[str, str, str, str]] = {
    "cylinder_area_ratio": ("φ", "area ratio A_A/A_B of the cylinder", "1", "catalogue"),
    "rod_side_area": ("A_B", "rod-side (annulus) area, retraction", "cm**2", "A_A/φ"),
    "rod_side_area_required": ("A_e,B", "required rod-side area", "cm**2", "(D.9)"),
    "flow_required_retraction": ("q_B", "flow into B retracting at v_max", "L/min", "(4.5)"),
    "p_load_vmax_retraction": ("p_L,ret", "retraction load pressure at v_max (gauge)", "bar",
                               "(4.6)"),
    "kv_required_extension": ("K_v,ext", "K_v needed extending", "m**3/(s*Pa**0.5)", "(D.5)"),
    "kv_required_retraction": ("K_v,ret", "K_v needed retracting", "m**3/(s*Pa**0.5)",
                               "(D.5)"),
    "kv_required_matched": ("K_v,r=φ", "K_v with a spool matched to φ", "m**3/(s*Pa**0.5)",
                            "(D.5)"),
    "chamber_pressure_a_rest": ("p_A,0", "chamber A pressure at rest (gauge)", "bar", "(D.1)"),
    "chamber_pressure_b_rest": ("p_B,0", "chamber B pressure at rest (gauge)", "bar", "(D.1)"),
    "reversal_pressure_jump": ("Δp_A,rev", "p_A jump on reversal, symmetric spool", "bar",
                               "(D.4)"),
    "omega_h_position": ("x*", "position of ω_h,min from mid-stroke", "mm", "(D.7)"),
    "differential_volume": ("ΔV", "rod volume the reservoir takes up, (A_A − A_B)·L", "L",
                            "docs/model.md §3.6"),
}


def pretty_unit(unit: str) -> str:
    """``"m**3/(s*Pa**0.5)"`` → ``"m³/(s·√Pa)"``; ``"1"`` → ``"–"``."""
    from hydsize.units import engineering_unit

    return "–" if unit == "1" else engineering_unit(unit)


def _fmt(v: float) -> str:
    return f"{v:.4g}" if 1e-3 <= abs(v) < 1e5 or v == 0 else f"{v:.3e}"


def sizing_table(s: SizingResult, title: str = "Sizing (Furst & De Negri, docs/model.md §2)",
                 *, hold_time: float | None = None) -> Table:
    """The sizing as a table; ``hold_time`` [s]: the requirements' ``[accumulator]
    hold_time`` (None: none set, the hold rows say so instead of showing 0)."""
    t = Table(title=title, title_justify="left")
    t.add_column("symbol")
    t.add_column("quantity")
    t.add_column("value", justify="right")
    t.add_column("unit")
    t.add_column("formula")
    rows = dict(SIZING_ROWS)
    if s.cylinder_area_ratio > 1.0:
        rows |= DIFFERENTIAL_ROWS
    if s.cylinder_area_ratio > 1.0:
        rows["omega_h"] = ("ω_h,min", "lowest hydraulic natural frequency over the stroke",
                           "rad/s", "(D.8)")
    # the hold part is sized only for an [accumulator] hold_time, and only once the servo
    # valve's leakage is known (its hold pressure is then > 0: a hold needs a load)
    why = ("no hold_time set" if hold_time is None else
           "unknown: the servo valve gives no leakage data" if s.accumulator_hold_pressure == 0.0
           else "")
    for name, (sym, desc, unit, eq) in rows.items():
        if why and name in NO_HOLD_ROWS:
            t.add_row(sym, desc, "—", "", why)
            continue
        v = getattr(s, name)
        shown = to_unit(v, SIZING_UNITS[name], unit) if unit != "1" else v
        if why and name == "accumulator_volume_required":
            eq = f"motion only ({why})"
        t.add_row(sym, desc, _fmt(shown), pretty_unit(unit), eq)
    return t


def render_sizing(s: SizingResult, console: Console, *, hold_time: float | None = None) -> None:
    console.print(sizing_table(s, hold_time=hold_time))
    ratio = s.omega_h / s.omega_n
    console.print(
        f"ω_h / ω_n = {ratio:.3g} (hydraulic natural frequency of the cylinder over the wanted "
        f"response; well above 1 is the designer's rule)"
    )


def render_size(built: BuiltDesign, catalog: Catalog, output: Path | None,
                console: Console, *, strict_unknown: Sequence[str] = (),
                details: str = "full") -> None:
    """``hydsize size``: the sizing, every role's candidates, notes, the verdict
    (``strict_unknown``: the unknown criteria that fail under ``--strict``) and what was
    written.  ``details`` (:data:`hydsize.report.selection.DETAILS`): ``"summary"`` prints
    nothing here (the summary follows), ``"parts"`` the chosen parts' criteria only,
    ``"full"`` every candidate."""
    from hydsize.report.selection import render_selection
    from hydsize.report.verdict import render_overrides

    if details == "summary":
        render_overrides(catalog, console)
        if output is not None:
            console.print(f"design written to {output}")
        return
    render_sizing(built.selection.sizing, console,
                  hold_time=built.requirements.accumulator_hold_time)
    console.print()
    render_overrides(catalog, console)
    render_selection(built.selection, console, catalog, strict_unknown=strict_unknown,
                     details=details)
    if built.assembled.missing:
        console.print("note: before hydsize simulate, the design needs "
                      + ", ".join(f"simulation.{k} ({why})"
                                  for k, why in built.assembled.missing.items()))
    if output is not None:
        console.print(f"design written to {output}"
                      + (f" (closest candidates for {', '.join(built.unmet)}, which no part meets)"
                         if built.unmet else ""))


def sizing_to_json(s: SizingResult) -> dict[str, Any]:
    """``{"omega_n": {"value": 6.0, "unit": "rad/s"}, ...}`` in SI (the public keys)."""
    return {
        name: {"value": value, "unit": SIZING_UNITS[name]} for name, value in s.as_dict().items()
    }
