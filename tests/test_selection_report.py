"""Rich rendering of selections and catalogues (hydsize size / check / catalog list / show)."""

from __future__ import annotations

from pathlib import Path

from rich.console import Console
from test_selection_thesis import AS_BUILT, thesis_requirements

from hydsize.catalog import load_catalog
from hydsize.catalog.select import evaluate_parts, select_design
from hydsize.report.selection import (
    check_text,
    format_value,
    render_catalog_list,
    render_part,
    render_selection,
)

CATALOG = load_catalog()


def console() -> Console:
    return Console(width=240, record=True, color_system=None)


def test_render_selection_shows_choice_table_rule_and_diagnosis() -> None:
    sel = select_design(thesis_requirements(), CATALOG)
    con = console()
    render_selection(sel, con, CATALOG)
    out = con.export_text()
    assert "Servo valve: Moog G772 (19 L/min) [moog-g772-19lpm]" in out
    assert "kv_band" in out and "FAIL" in out and "unknown" in out and "pass" in out
    assert "rule: K_v,cat closest" in out
    assert "pump_displacement = 9.5 cm³" in out
    assert "diagnosis: every reservoir candidate fails reservoir_rating" in out
    assert "selection: FAIL" in out


def test_render_as_built_names_the_failures() -> None:
    parts = {role: CATALOG.get(pid) for role, pid in AS_BUILT.items()}
    sel = evaluate_parts(thesis_requirements(), parts, settings={"pump_displacement": 9.5e-6})
    con = console()
    render_selection(sel, con)
    out = con.export_text()
    assert "selection: FAIL  (servo_valve.kv_band, reservoir.reservoir_rating)" in out
    assert "2.771 bar ≤ 2.75 bar FAIL" in out  # 70 bar × 0.0396 vs the 2.75 bar rating


def test_check_text_engineering_units() -> None:
    sel = select_design(thesis_requirements(), CATALOG)
    c = sel.roles["cylinder"].evaluation.check("cylinder_area")
    assert check_text(c) == "15.83 cm² ≥ 14.98 cm²"
    assert format_value(25.0, "revolution/s") == "1500 rpm"
    assert format_value(2.385e-7, "m**3/(s*Pa**0.5)") == "2.385e-07 m³/(s·√Pa)"


def test_catalog_list_and_show(tmp_path: Path) -> None:
    con = console()
    render_catalog_list(CATALOG, "servo_valve", con)
    out = con.export_text()
    assert "moog-760c262a" in out and "87.3 Hz" in out and "Pump" not in out
    con = console()
    render_part(CATALOG.get("moog-760c262a"), con, CATALOG)
    out = con.export_text()
    assert "derived" in out and "assumed" in out and "10 gpm" in out
    assert "ISO 10770-1" in out  # the leakage values' own source


def test_show_override_note(tmp_path: Path) -> None:
    from test_catalog_user import RESERVOIR

    f = tmp_path / "mine.toml"
    f.write_text(RESERVOIR, encoding="utf-8")
    cat = load_catalog([f])
    con = console()
    render_part(cat.get("parker-3810041"), con, cat)
    assert "overrides the bundled part" in con.export_text()
    con = console()
    render_catalog_list(cat, None, con)
    assert "(overrides bundled)" in con.export_text()
