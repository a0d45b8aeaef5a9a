"""Selecting a differential (single-rod) cylinder (docs/catalogs.md, docs/model.md §2 (D.5)–(D.9)).

The user catalogues here are hand-written test data (bore/rod pairs of the ISO 3320 series,
no ratings), not reference values.  Evidence: each direction's criterion uses its own area;
the kind is a criterion that never makes a near miss; a single-rod part whose rod tends to
nothing designs and simulates as the double-rod part of the same bore (the parent model).
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from test_selection_thesis import thesis_requirements

from hydsize.catalog import load_catalog
from hydsize.catalog.schema import order_cylinder
from hydsize.catalog.select import evaluate_parts, select_design
from hydsize.design import assemble_circuit
from hydsize.errors import CatalogError
from hydsize.search.candidates import relative_miss
from hydsize.simulation import simulate, step_train

HEADER = """schema_version = 1
manufacturer = "Test"
series = "T"
role = "cylinder"
[source]
document = "hand-written test catalogue"
number = "TEST-D"
"""


def part(pid: str, bore: float, rod: float, double_rod: bool = False,
         stroke: str = 'stroke_max = "2000 mm"') -> str:
    return (f'\n[[parts]]\nid = "{pid}"\ntype_code = "T {bore}/{rod}-{{stroke}}"\nsource = "test"\n'
            f'double_rod = {str(double_rod).lower()}\nbore = "{bore} mm"\nrod = "{rod} mm"\n'
            f'{stroke}\nrated_pressure = "160 bar"\n')


def catalog(tmp_path: Path, *parts: str):  # type: ignore[no-untyped-def]
    f = tmp_path / "cyl.toml"
    f.write_text(HEADER + "".join(parts), encoding="utf-8")
    return load_catalog([f], bundled=True)


def test_each_direction_is_checked_on_its_own_area(tmp_path: Path) -> None:
    """6 kN opposing retraction: A_e,B = (B v_max + F_R)/p_L = (111 + 6000)/46.7e5 = 13.1 cm²
    (D.9).  The 50/22 annulus (15.83 cm²) passes, a 50/36 one (9.456 cm²) fails although both
    full bores (19.63 cm²) pass A_e = 15.0 cm² (4.4)."""
    cat = catalog(tmp_path, part("a-50-36", 50, 36), part("b-50-22", 50, 22))
    req = thesis_requirements(cylinder_type="differential", retraction_force=6000.0)
    role = select_design(req, cat).roles["cylinder"]
    ev = {e.part.family: e for e in role.candidates}
    a, b = ev["a-50-36"], ev["b-50-22"]
    assert a.check("cylinder_area").passed and b.check("cylinder_area").passed
    limit = a.check("cylinder_rod_side_area").limit
    assert limit == pytest.approx((1000 * 0.111 + 6000) / (2 / 3 * 70e5), rel=1e-3)
    assert a.check("cylinder_rod_side_area").value == pytest.approx(math.pi / 4 * (50**2 - 36**2)
                                                                   * 1e-6)
    assert a.check("cylinder_rod_side_area").passed is False
    assert "the retraction side limits" in a.fixes["cylinder_rod_side_area"]
    assert b.check("cylinder_rod_side_area").passed is True
    assert role.chosen.id == "b-50-22-500"  # the smallest adequate full bore


def test_required_area_ratio_and_the_kind(tmp_path: Path) -> None:
    cat = catalog(tmp_path, part("a-50-22", 50, 22), part("b-50-36", 50, 36),
                  part("c-50-22", 50, 22, double_rod=True))
    req = thesis_requirements(cylinder_type="differential", cylinder_area_ratio=2.0)
    role = select_design(req, cat).roles["cylinder"]
    ev = {e.part.family: e for e in role.candidates}
    assert ev["a-50-22"].check("cylinder_area_ratio").passed is False  # φ = 1.24
    assert ev["b-50-36"].check("cylinder_area_ratio").passed is True  # φ = 2.08
    kind = ev["c-50-22"].check("cylinder_type")
    assert kind.passed is False and kind.value == 0.0
    assert relative_miss(kind) == math.inf  # a part of the other kind is never a near miss
    assert role.chosen.family == "b-50-36"
    # the thesis (double rod) never takes a single-rod part
    thesis = select_design(thesis_requirements(), cat).roles["cylinder"]
    assert thesis.chosen.flag("double_rod") is True
    assert all(e.check("cylinder_type").passed is False for e in thesis.candidates
               if e.part.flag("double_rod") is False)


def test_a_vanishing_rod_designs_and_simulates_as_the_double_rod_cylinder(tmp_path: Path) -> None:
    """The parent model through the whole pipeline: a single-rod 50/0.05 (φ = 1 + 1e-6) and a
    double-rod 50/0.05 part, each with its requirement type: the same sizing, circuit and
    step-train run (verdict metrics to 1e-4, the solver's tolerance)."""
    cat = catalog(tmp_path, part("single-50", 50, 0.05),
                  part("double-50", 50, 0.05, double_rod=True))
    out = {}
    for kind, pid in (("differential", "single-50"), ("double-rod", "double-50")):
        req = thesis_requirements(cylinder_type=kind, pins={"cylinder": pid})
        sel = select_design(req, cat)
        parts = {r: rs.chosen for r, rs in sel.roles.items() if rs.chosen is not None}
        parts["reservoir"] = cat.get("parker-3810041")
        sel = evaluate_parts(req, parts, sel.settings)
        asm = assemble_circuit(req, sel.sizing, sel.settings, parts, cat)
        run = simulate(asm.require_circuit(), step_train(0.05), initial="equilibrium")
        out[kind] = (sel.sizing, run)
    (s_d, r_d), (s_s, r_s) = out["differential"], out["double-rod"]
    for name in ("area_required", "cylinder_area", "kv_required", "omega_h", "pump_flow"):
        assert getattr(s_d, name) == pytest.approx(getattr(s_s, name), rel=1e-5), name
    for name in ("settling_time", "reservoir_pressure_max", "chamber_pressure_max",
                 "system_pressure_min"):
        assert r_d.metrics[name].value == pytest.approx(r_s.metrics[name].value, rel=1e-4), name


def test_family_ordering(tmp_path: Path) -> None:
    cat = catalog(tmp_path, part("fam", 63, 45, stroke='stroke_min = "50 mm"\n'
                                                      'stroke_max = "1400 mm"\n'
                                                      'stated_stroke = "100 mm"\nmass = "8 kg"\n'
                                                      'mass_per_stroke = "22 kg/m"'))
    fam = cat.get("fam")
    short = order_cylinder(fam, 0.0301)  # below stroke_min: ordered at 50 mm
    assert short.id == "fam-50" and short.get("stroke") == 0.05 and short.type_code == "T 63/45-50"
    assert short.get("mass") == pytest.approx(8.0 - 22 * 0.05)
    assert order_cylinder(fam, 0.2504).id == "fam-251"  # rounded up to a whole mm
    assert order_cylinder(fam, 1.5) is fam  # too long: stays the family (fails its stroke)
    assert cat.get("fam-250").get("mass") == pytest.approx(8.0 + 22 * 0.15)
    assert "fam-250" in cat and "fam-1500" not in cat and "fam-49" not in cat


@pytest.mark.parametrize("body, key, expected", [
    ('\n[[parts]]\nid = "x"\ntype_code = "T"\nsource = "s"\nbore = "50 mm"\nrod = "22 mm"\n'
     'stroke = "100 mm"\n', "double_rod", "kind"),
    (part("x", 50, 22, double_rod=True) + 'annulus_area = "15 cm**2"\n', "annulus_area",
     "double-rod cylinder's area is its annulus"),
    (part("x", 50, 22, stroke='stroke_min = "300 mm"\nstroke_max = "200 mm"'), "stroke_min",
     "≤ stroke_max 200 mm"),
    (part("x", 50, 22) + 'annulus_area = "19.6 cm**2"\n', "annulus_area",
     "π/4·(bore² − rod²)"),
    (part("x", 50, 22) + 'mass_per_stroke = "10 kg/m"\n', "mass_per_stroke", "stated_stroke"),
])
def test_bad_cylinder_entries(tmp_path: Path, body: str, key: str, expected: str) -> None:
    f = tmp_path / "bad.toml"
    f.write_text(HEADER + body, encoding="utf-8")
    with pytest.raises(CatalogError) as info:
        load_catalog([f], bundled=False)
    msg = str(info.value)
    assert str(f) in msg and f"› {key}" in msg and expected in msg, msg
