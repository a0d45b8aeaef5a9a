"""Parts designed to a procurement specification (issue 18 item 3; hydsize.sizing_custom,
hydsize.catalog.custom; docs/catalogs.md "Parts designed to specification").

Reference values: 14 CFR 25.1435(a)(1) (Amdt. 25-104) proof/ultimate factors — reservoirs
(pressure vessels containing gas, low pressure) 1.5/3.0, accumulators (high pressure)
3.0/4.0, all other elements 1.5/2.0 — and (c)(3)'s functional test at 1.25 × DOP; the area
ratio p_T/p_S of the thesis (3.38).  Physics: the fluid volumes balance (the lowest state
keeps exactly the unused reserve, the highest fills exactly the maximum volume), the stroke
holds the maximum volume.
"""

from __future__ import annotations

import json
import math
import tomllib
from pathlib import Path

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.catalog.custom import design_reservoir, procurement_note
from hydsize.catalog.select import select_design
from hydsize.cli import app
from hydsize.errors import SizingError
from hydsize.examples import example_text
from hydsize.io.requirements_file import parse_requirements
from hydsize.sizing_custom import (
    ACCUMULATOR_FACTORS,
    OTHER_ELEMENT_FACTORS,
    RESERVOIR_FACTORS,
    UNUSED_FRACTION,
    chamber_pressures,
    custom_gas_volume,
    piston_areas,
    reservoir_fluid_volumes,
)

runner = CliRunner()
CATALOG = load_catalog()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def thesis():  # type: ignore[no-untyped-def]
    return parse_requirements(tomllib.loads(example_text("thesis")), file="thesis.toml")


# ------------------------------------------------------------------------ the design rules


def test_cfr_25_1435_factors() -> None:
    """14 CFR 25.1435(a)(1): the table's rows as the regulation gives them."""
    assert RESERVOIR_FACTORS == (1.5, 3.0)
    assert ACCUMULATOR_FACTORS == (3.0, 4.0)
    assert OTHER_ELEMENT_FACTORS == (1.5, 2.0)
    c = chamber_pressures(70e5, ACCUMULATOR_FACTORS)
    assert (c.rated, c.proof, c.ultimate) == pytest.approx((87.5e5, 210e5, 280e5))


def test_piston_areas_give_the_ratio_of_3_38() -> None:
    a_s, a_t = piston_areas(0.04, 2.8 / 70.0)
    assert a_s == pytest.approx(math.pi / 4 * 0.04**2)
    assert a_s / a_t == pytest.approx(0.04)
    with pytest.raises(SizingError):
        piston_areas(0.04, 1.2)  # p_T above p_S


@pytest.mark.parametrize("alpha", [0.0, 8.3e-4])
def test_fluid_volumes_balance(alpha: float) -> None:
    """The lowest state (coldest, accumulator full at its coldest pre-charge, actuators
    extended, the leakage allowance lost) leaves exactly the unused reserve; the highest
    (hottest, depressurised: the accumulator empty, retracted, just serviced) fills exactly
    the maximum volume; V_total counts the reservoir's own fluid at most."""
    t_min, t_svc, t_max = 233.15, 293.15, 373.15
    v = reservoir_fluid_volumes(differential=0.3e-3, accumulator=0.12e-3, circuit=1.5e-3,
                                leakage=0.15e-3, expansion_coefficient=alpha,
                                temperature_min=t_min, temperature_service=t_svc,
                                temperature_max=t_max, area_ratio=0.04,
                                accumulator_service=0.1e-3)
    low = v.level(extension=1.0, accumulator=0.12e-3, temperature=t_min, leaked=0.15e-3)
    high = v.level(extension=0.0, accumulator=0.0, temperature=t_max)
    assert low == pytest.approx(v.unused, rel=1e-12)
    assert high == pytest.approx(v.maximum, rel=1e-12)
    assert v.unused == pytest.approx(UNUSED_FRACTION * v.maximum, rel=1e-12)
    assert v.total_fluid == pytest.approx(1.5e-3 + v.maximum / 0.96, rel=1e-12)
    assert v.thermal == pytest.approx(alpha * (t_max - t_min) * v.total_fluid, abs=1e-18)
    assert v.unused <= v.minimum_required <= v.full <= v.maximum
    if alpha == 0.0:  # by hand: (0.3 + 0.12 + 0.15) L / 0.9
        assert v.maximum == pytest.approx(0.57e-3 / 0.9, rel=1e-12)


def test_accumulator_gas_volume_rounds_up() -> None:
    assert custom_gas_volume(0.61e-3) == pytest.approx(0.7e-3)
    assert custom_gas_volume(0.7e-3) == pytest.approx(0.7e-3)
    assert custom_gas_volume(0.0) == pytest.approx(0.1e-3)


# ------------------------------------------------------------------- the thesis's reservoir


def test_thesis_reservoir_designed_to_specification() -> None:
    """The thesis (p_S 70 bar, p_T 2.8 bar, relief above p_S): A_S/A_T = 0.04 (3.38); the
    reservoir chamber's DOP is the system pressure × 0.04, rated 1.25 ×, proof 1.5 ×,
    ultimate 3 × (reservoirs); the high-pressure chamber 1.25/1.5/2 × (all other elements);
    the stroke holds the maximum volume; the default bore is the Parker 3810041's."""
    req = thesis()
    sel = select_design(req, CATALOG)
    part = sel.roles["reservoir"].chosen
    assert part is not None and part.custom
    s = part.specification
    system = max(req.supply_pressure, req.relief_cracking_pressure)
    assert s["area_ratio"] == pytest.approx(0.04, rel=1e-12)
    assert s["high_pressure_area"] == pytest.approx(1.9e-3, rel=1e-9)
    assert s["low_pressure_design_operating_pressure"] == pytest.approx(0.04 * system)
    assert s["low_pressure_rated_pressure"] == pytest.approx(1.25 * 0.04 * system)
    assert s["low_pressure_proof_pressure"] == pytest.approx(1.5 * 0.04 * system)
    assert s["low_pressure_ultimate_pressure"] == pytest.approx(3.0 * 0.04 * system)
    assert s["high_pressure_rated_pressure"] == pytest.approx(1.25 * system)
    assert s["high_pressure_ultimate_pressure"] == pytest.approx(2.0 * system)
    assert part.get("stroke") * (part.get("low_pressure_area") - part.get("high_pressure_area")) \
        == pytest.approx(s["maximum_volume"], rel=1e-9)
    assert part.get("max_reservoir_pressure") == pytest.approx(s["low_pressure_rated_pressure"])
    assert s["differential_volume"] == 0.0  # double-rod cylinder
    lo, hi = (part.raw["specification"]["values"]["piston_mass"][k] for k in ("low", "high"))
    assert lo and hi  # the estimate carries its range
    assert 0.0 < s["initial_fill"] < 1.0


def test_stated_bore_and_leakage_allowance_are_used() -> None:
    raw = tomllib.loads(example_text("thesis"))
    raw["reservoir"].update(high_pressure_bore="40 mm", leakage_allowance="0.3 L")
    req = parse_requirements(raw)
    sel = select_design(req, CATALOG)
    part = design_reservoir(req, sel.sizing, {r: rs.chosen for r, rs in sel.roles.items()
                                              if rs.chosen is not None and r != "reservoir"})
    assert part.specification["high_pressure_bore"] == pytest.approx(0.04)
    assert part.specification["leakage_allowance"] == pytest.approx(0.3e-3)
    rules = part.raw["specification"]["values"]
    assert "requirements reservoir.high_pressure_bore" in rules["high_pressure_bore"]["rule"]


def test_a_custom_accumulator_for_a_gas_volume_no_catalogue_part_holds() -> None:
    """A required gas volume above every bundled accumulator's (here 20 L, stated): the
    accumulator designed to specification holds it (rounded up to 0.1 L), is rated for
    1.25 × the DOP, proof 3 × and ultimate 4 × (high-pressure gas vessels), and passes the
    accumulator's own criteria."""
    import dataclasses

    from hydsize.catalog.custom import design_accumulator
    from hydsize.catalog.select.accumulator import evaluate
    from hydsize.catalog.select.context import SelectionContext

    req = thesis()
    sizing = dataclasses.replace(select_design(req, CATALOG).sizing,
                                 accumulator_volume_required=20.03e-3)
    assert all((p.get("volume") or 0.0) < 20e-3 for p in CATALOG.parts("accumulator"))
    part = design_accumulator(req, sizing)
    s = part.specification
    assert part.custom and part.get("volume") == pytest.approx(20.1e-3)
    dop = max(req.supply_pressure, req.relief_cracking_pressure)
    assert s["design_operating_pressure"] == pytest.approx(dop)
    assert part.get("max_pressure") == pytest.approx(1.25 * dop)
    assert s["proof_pressure"] == pytest.approx(3.0 * dop)
    assert s["ultimate_pressure"] == pytest.approx(4.0 * dop)
    e = evaluate(part, SelectionContext(req, sizing))
    assert e.adequate, [c.name for c in e.failed]


# ----------------------------------------------------------------------- CLI and files


@pytest.fixture(scope="module")
def sized(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path, str]:
    out = tmp_path_factory.mktemp("custom") / "design.toml"
    r = run("size", "--example", "thesis", "-o", str(out), "--json")
    assert r.exit_code == 0, r.stdout + r.stderr
    text = run("size", "--example", "thesis").stdout
    return json.loads(r.stdout), out, " ".join(text.split())


def test_json_console_and_file_mark_the_custom_part(sized) -> None:  # type: ignore[no-untyped-def]
    doc, out, text = sized
    res = doc["selection"]["reservoir"]
    assert res["custom"] is True and doc["passed"] is True
    assert res["specification"]["standard"].startswith("SAE AS5586 Type A")
    assert "2.771 bar" in res["custom_reason"]  # why the catalogue's reservoir does not do
    assert doc["selection"]["pump"]["custom"] is False
    assert "to be procured to specification" in text and res["id"] in text
    part = tomllib.loads(out.read_text())["parts"]["reservoir"]
    assert part["custom"] is True
    for entry in part["specification"]["values"].values():
        assert entry["rule"].strip()  # every value with its rule
    assert run("check", str(out)).exit_code == 0


def test_no_custom_gives_the_catalogue_diagnosis() -> None:
    r = run("size", "--example", "thesis", "--no-custom")
    assert r.exit_code == 1
    text = " ".join(r.stdout.split())
    assert "2.771 bar above the rating 2.75 bar" in text
    assert "to be procured to specification" not in text


def _edit(src: Path, dst: Path, key: str, value: str) -> Path:
    doc = tomllib.loads(src.read_text())
    if key == "stroke":
        doc["parts"]["reservoir"]["stroke"] = value
        doc["parts"]["reservoir"]["specification"]["values"]["stroke"]["value"] = value
    elif key == "part.stroke":  # the part's own stroke only
        doc["parts"]["reservoir"]["stroke"] = value
    else:
        doc["parts"]["reservoir"]["specification"]["values"][key]["value"] = value
    dst.write_text(tomli_w.dumps(doc))
    return dst


@pytest.mark.parametrize(("key", "value", "expected"), [
    ("low_pressure_rated_pressure", "2 bar", "≥"),  # below its DOP 2.8+ bar
    ("stroke", "5 mm", "maximum volume / (A_T − A_S)"),  # shorter than the volume needs
    ("part.stroke", "5 mm", "maximum volume / (A_T − A_S)"),
    ("full_volume", "0.01 L", "≥"),  # below the minimum required volume
])
def test_an_inconsistent_specification_is_bad_input(sized, tmp_path: Path, key: str,  # type: ignore[no-untyped-def]
                                                     value: str, expected: str) -> None:
    _, out, _ = sized
    bad = _edit(out, tmp_path / "bad.toml", key, value)
    report = tmp_path / "report.html"
    for args in (("check", str(bad)), ("report", str(bad), "-o", str(report))):
        r = run(*args)
        assert r.exit_code == 2, (args, r.stdout)
        msg = " ".join(r.stderr.split())
        assert "bad.toml" in msg and "specification" in msg and expected in msg, msg
        assert f"got '{value}'" in msg, msg  # the value as edited
        assert "Traceback" not in r.stderr + r.stdout
    assert not report.exists()  # nothing written


def test_report_has_one_specification_sheet(sized, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    _, out, _ = sized
    html = tmp_path / "report.html"
    r = run("report", str(out), "-o", str(html))
    assert r.exit_code in (0, 1), r.stdout + r.stderr
    text = html.read_text()
    assert text.count("specification sheet:") == 1  # one per custom part
    assert "SAE AS5586 Type A" in text and "14 CFR 25.1435" in text


def test_procurement_note_names_only_custom_parts() -> None:
    sel = select_design(thesis(), CATALOG, custom=False)
    assert procurement_note({r: rs.chosen for r, rs in sel.roles.items()}) == ""


def test_the_simulation_and_its_ranges_use_the_specification() -> None:
    """The assembled circuit takes the custom reservoir's areas, stroke and initial fill from
    its specification; its piston mass is the specification's estimate, with the estimate's
    range in Assembled.ranges (what the robustness runs and the assumption ledger cover)."""
    from hydsize.search.build import build_design

    raw = tomllib.loads(example_text("thesis"))
    built = build_design(parse_requirements(raw), raw, "thesis", CATALOG)
    part, a = built.parts["reservoir"], built.assembled
    assert part.custom
    sec = a.sections["reservoir"]
    for key in ("low_pressure_area", "high_pressure_area", "stroke", "initial_fill"):
        assert sec[key] == pytest.approx(part.specification[key], rel=1e-9), key
    assert sec["piston_mass"] == pytest.approx(part.specification["piston_mass"], rel=1e-9)
    rng = a.ranges["reservoir"]["piston_mass"]
    assert rng.low < sec["piston_mass"] < rng.high
    assert "friction_coefficient" in a.ranges["reservoir_seals"]
