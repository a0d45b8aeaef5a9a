"""Design files (hydsize size -o), hydsize check, and the catalogue commands, end to end."""

from __future__ import annotations

import json
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import tomli_w
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.examples import example_text
from hydsize.io.design_file import SIZING_TOLERANCE, STORED_DIGITS, load_design
from hydsize.io.requirements_file import parse_requirements
from hydsize.search.build import build_design
from hydsize.sizing import size_system

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    from hydsize.cli import app

    return runner.invoke(app, list(args))


@pytest.fixture(scope="module")
def as_built_design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    f = tmp_path_factory.mktemp("d") / "as-built.toml"
    r = run("size", "--example", "thesis-as-built", "-o", str(f))
    # the thesis's own parts fail (docs/model.md §2): exit 1, and the design is still written
    assert r.exit_code == 1, r.stderr
    assert "selection: FAIL" in r.stdout and f.exists()
    assert tomllib.loads(f.read_text())["design"]["selection_passed"] is False
    assert run("size", "--example", "thesis-as-built", "--strict").exit_code == 1
    return f


def test_round_trip_resizing_gives_the_same_numbers(as_built_design: Path) -> None:
    """size → write → read → re-size: every sizing number as stored, to the file's
    precision (hydsize.io.design_file.STORED_DIGITS = 7 significant digits)."""
    d = load_design(as_built_design)
    cyl = d.parts["cylinder"]
    again = size_system(d.requirements, cyl.get("area"), cyl.get("area") * cyl.get("stroke"))
    assert d.sizing == pytest.approx(again.as_dict(), rel=SIZING_TOLERANCE, abs=1e-300)
    assert {k: float(f"{v:.{STORED_DIGITS}g}") for k, v in again.as_dict().items()} == d.sizing


def test_design_is_self_contained(as_built_design: Path) -> None:
    doc = tomllib.loads(as_built_design.read_text())
    assert set(doc["parts"]) == {"cylinder", "pump", "servo_valve", "relief_valve",
                                 "accumulator", "reservoir"}
    valve = doc["parts"]["servo_valve"]
    assert valve["id"] == "moog-760c262a" and valve["rated_flow"] == "10 gpm"
    assert "source" in valve
    # every simulation parameter is written, with its provenance
    from hydsize.simulation.parameters import parameter_fields

    for sec, fld, *_ in parameter_fields():
        assert fld in doc["simulation"][sec], (sec, fld)
        assert doc["provenance"][sec][fld]
    # the thesis's settings: 9.5 cm³ on the 18 cm³ pump (docs/model.md §2)
    assert doc["settings"]["pump_displacement"].startswith("9.5e-06")


def test_check_as_built_fails_on_kv_band_and_reservoir_rating(as_built_design: Path,
                                                               tmp_path: Path) -> None:
    """docs/model.md §2: 10 gpm (K_v,cat 2.4e-7) is outside 0.55e-7…2.2e-7, and
    p_S·A_ratio = 70 bar × 0.0396 = 2.77 bar exceeds the Parker 3810041's 2.75 bar."""
    junit = tmp_path / "report.xml"
    r = run("check", str(as_built_design), "--json", "--junit", str(junit))
    assert r.exit_code == 1
    out = json.loads(r.stdout)
    assert out["passed"] is False
    failed = {(role, c["name"]) for role, v in out["selection"].items() for c in v["checks"]
              if c["passed"] is False}
    assert ("servo_valve", "kv_band") in failed
    assert ("reservoir", "reservoir_rating") in failed
    kv = next(c for c in out["selection"]["servo_valve"]["checks"] if c["name"] == "kv_band")
    assert kv["value"] == pytest.approx(2.40e-7, rel=0.01)  # thesis Table 4.3, 10 gpm
    assert kv["limit"] == pytest.approx([0.55e-7, 2.2e-7], rel=0.01)  # (4.9), thesis
    res = next(c for c in out["selection"]["reservoir"]["checks"]
               if c["name"] == "reservoir_rating")
    assert res["value"] == pytest.approx(2.77e5, rel=0.002) and res["limit"] == pytest.approx(2.75e5)
    root = ET.parse(junit).getroot()
    failures = {(c.get("classname").rsplit(".", 1)[-1], c.get("name"))
                for c in root.iter("testcase") if c.find("failure") is not None}
    assert {("servo_valve", "kv_band"), ("reservoir", "reservoir_rating")} <= failures


def test_check_thesis_names_exactly_what_cannot_be_met() -> None:
    """hydsize's own selection for the thesis: no bundled reservoir can meet the rating (the
    only one is the Parker 3810041, 2.75 bar), so the design has a reservoir designed to
    specification, and every criterion of the design passes or is unknown."""
    r = run("check", "--example", "thesis", "--json")
    assert r.exit_code == 0, r.stdout
    out = json.loads(r.stdout)
    failed = [(role, c["name"]) for role, v in out["selection"].items() for c in v["checks"]
              if c["passed"] is False]
    assert failed == []
    assert out["selection"]["reservoir"]["id"].startswith("custom-reservoir-")
    assert out["selection"]["servo_valve"]["id"] == "moog-g772-19lpm"  # passes (4.9)


def test_check_reports_changed_catalogue_data(as_built_design: Path, tmp_path: Path) -> None:
    """A user catalogue overriding the reservoir with other data: check fails catalogue_data."""
    user = tmp_path / "user.toml"
    src = (Path(load_catalog().get("parker-3810041").origin)).read_text()
    user.write_text(src.replace('max_reservoir_pressure = "2.75 bar"',
                                'max_reservoir_pressure = "3.5 bar"'))
    assert user.read_text() != src
    r = run("check", str(as_built_design), "--catalog", str(user), "--json")
    assert r.exit_code == 1
    checks = json.loads(r.stdout)["selection"]["reservoir"]["checks"]
    cat = next(c for c in checks if c["name"] == "catalogue_data")
    assert cat["passed"] is False and "max_reservoir_pressure" in cat["description"]


def test_user_override_is_announced(tmp_path: Path) -> None:
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "3.5 bar"'))
    r = run("size", "--example", "thesis", "--catalog", str(user))
    assert "overrides the bundled one" in r.stdout
    # with a 3.5 bar reservoir the thesis's requirements are all met (unknowns aside)
    assert r.exit_code == 0, r.stdout[-2000:]


def _edited(design: Path, tmp_path: Path, edit) -> Path:  # type: ignore[no-untyped-def]
    doc = tomllib.loads(design.read_text())
    edit(doc)
    f = tmp_path / "edited.toml"
    f.write_text(tomli_w.dumps(doc))
    return f


@pytest.mark.parametrize(
    ("edit", "pattern"),
    [
        (lambda d: d["sizing"].update(kv_required="2e-7 m**3/(s*Pa**0.5)"),
         r"sizing\.kv_required: the stored sizing does not follow"),
        (lambda d: d["requirements"]["load"].update(force="7000 N"),
         r"the stored sizing does not follow"),
        (lambda d: d["parts"]["pump"].update(role="cylinder"), r"parts\.pump\.role"),
        (lambda d: d.update(extra={}), r"extra: unknown table"),
        (lambda d: d["simulation"]["cylinder"].update(moving_mass="-1 kg"), r"moving_mass"),
        (lambda d: d["simulation"]["cylinder"].update(moving_mas="1 kg"),
         r"simulation\.cylinder\.moving_mas.*moving_mass"),
        (lambda d: d["parts"].pop("pump") and None, r"^$"),  # missing part: a failing check
    ],
)
def test_design_edited_into_inconsistency(as_built_design: Path, tmp_path: Path, edit,
                                          pattern: str) -> None:  # type: ignore[no-untyped-def]
    f = _edited(as_built_design, tmp_path, edit)
    r = run("check", str(f))
    if pattern == r"^$":
        assert r.exit_code == 1 and "pump" in r.stdout
        return
    assert r.exit_code == 2, r.stdout
    assert str(f) in r.stderr.replace("\n", "")
    import re

    assert re.search(pattern, r.stderr.replace("\n", "")), r.stderr
    assert "Traceback" not in r.stderr


def test_bad_pins_and_catalogues(tmp_path: Path) -> None:
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis") + '\n[selection]\nservo_valve = "moog-760c262"\n')
    r = run("size", str(req), "-o", str(tmp_path / "out.toml"))
    assert r.exit_code == 2 and "moog-760c262a" in r.stderr  # suggests the close id
    assert not (tmp_path / "out.toml").exists()
    req.write_text(example_text("thesis") + '\n[selection]\nservo_valve = "parker-3810041"\n')
    r = run("size", str(req))
    assert r.exit_code == 2 and "is a reservoir, not a servo_valve" in r.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text("schema_version = 1\n[[parts]\n")
    r = run("size", "--example", "thesis", "--catalog", str(bad))
    assert r.exit_code == 2 and "bad.toml" in r.stderr and "Traceback" not in r.stderr


def test_no_half_written_output(tmp_path: Path) -> None:
    target = tmp_path / "missing-dir" / "d.toml"
    r = run("size", "--example", "thesis", "-o", str(target))
    assert r.exit_code == 2 and "does not exist" in r.stderr
    assert not target.parent.exists()
    existing = tmp_path / "keep.toml"
    existing.write_text("old")
    bad = tmp_path / "bad-req.toml"
    bad.write_text('[motion]\nmax_step = "50 kg"\n')
    assert run("size", str(bad), "-o", str(existing)).exit_code == 2
    assert existing.read_text() == "old"
    assert {p.name for p in tmp_path.iterdir()} == {"keep.toml", "bad-req.toml"}  # no temp left


def test_catalog_commands() -> None:
    r = run("catalog", "list")
    assert r.exit_code == 0 and "moog-760c262a" in r.stdout and "parker-3810041" in r.stdout
    r = run("catalog", "list", "servo_valve")
    assert r.exit_code == 0 and "moog-760-5gpm" in r.stdout and "parker" not in r.stdout
    r = run("catalog", "show", "moog-760c262a")
    assert r.exit_code == 0 and "87.3" in r.stdout
    r = run("catalog", "show", "moog-760c262")
    assert r.exit_code == 2 and "moog-760c262a" in r.stderr
    r = run("catalog", "list", "servovalve")
    assert r.exit_code == 2 and "servo_valve" in r.stderr


def test_library_build_matches_cli(as_built_design: Path) -> None:
    raw = tomllib.loads(example_text("thesis-as-built"))
    built = build_design(parse_requirements(raw), raw, "x", load_catalog())
    stored = load_design(as_built_design).sizing  # STORED_DIGITS significant digits
    assert {k: float(f"{v:.{STORED_DIGITS}g}")
            for k, v in built.selection.sizing.as_dict().items()} == stored


def test_check_strict_fails_on_unknown_criteria(tmp_path: Path) -> None:
    """With a user reservoir rated 3.5 bar every known criterion of the thesis design passes;
    some criteria stay unknown (e.g. the relief valve's flow: no DBD max flow is public), so
    --strict fails where the plain check passes."""
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "3.5 bar"'))
    r = run("check", "--example", "thesis", "--catalog", str(user), "--json")
    assert r.exit_code == 0, r.stdout[-2000:]
    out = json.loads(r.stdout)
    assert "relief_valve.relief_flow" in out["unknown"]
    assert run("check", "--example", "thesis", "--catalog", str(user), "--strict").exit_code == 1


def test_design_with_estimated_simulation_data(tmp_path: Path) -> None:
    """A 100 kN load at 70 bar: no bundled cylinder is large enough and the pump chosen for
    the flow (A10VO 31 size 140) has no public port areas: they are ESTIMATED from its
    q_max (docs/catalogs.md), so the design is simulable, and simulate says what the
    physics does."""
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis").replace('force = "6880 N"', 'force = "100 kN"'))
    d = tmp_path / "d.toml"
    r = run("size", str(req), "-o", str(d))
    assert r.exit_code == 1, r.stderr  # no bundled cylinder is large enough: a failing verdict
    doc = tomllib.loads(d.read_text())
    assert doc["design"]["missing_simulation_parameters"] == {}
    assert doc["parts"]["pump"]["id"] == "rexroth-a10vo-31-140"
    assert doc["provenance"]["pump"]["suction_port_area"].startswith(
        "ESTIMATED (port_area_from_flow) for part rexroth-a10vo-31-140")
    r = run("check", str(d), "--json")
    assert r.exit_code == 1
    assert ("cylinder", "cylinder_area") in {
        (role, c["name"]) for role, v in json.loads(r.stdout)["selection"].items()
        for c in v["checks"] if c["passed"] is False}
    # 100 kN cannot be held by 70 bar on 15.8 cm² (11 kN): no pressurised equilibrium exists,
    # which simulate says (exit 2).  From rest, the pump sized for A_e (≈190 L/min) feeds a
    # DBD NG6 whose 4 mm seat passes that flow only at Δp = ρ/2·(q/(c_d·π/4·d²))² ≈ 690 bar
    # (orifice law, hand estimate): the system pressure rating fails.
    r = run("simulate", str(d), "--duration", "0.5 s")
    assert r.exit_code == 2 and "no pressurised equilibrium" in r.stderr
    r = run("simulate", str(d), "--duration", "3 s", "--initial", "startup", "--json")
    assert r.exit_code == 1, r.stderr
    out = json.loads(r.stdout)
    checks = {c["name"]: c["passed"] for c in out["checks"]}
    assert checks["system_pressure_rating"] is False
    assert out["metrics"]["system_pressure_max"]["value"] > 500e5


def test_design_with_a_part_lacking_the_rated_value_a_rule_needs(tmp_path: Path) -> None:
    """A user pump with neither q_max nor n_max: no rule can estimate its port areas.  size
    and check still work; simulate names exactly the parameters to add and why (exit 2),
    and works once they are added."""
    user = tmp_path / "pump.toml"
    user.write_text(
        'schema_version = 1\nmanufacturer = "X"\nseries = "P"\nrole = "pump"\n'
        '[source]\ndocument = "test"\nnumber = "T-1"\n'
        '[[parts]]\nid = "x-pump-9"\ntype_code = "P9"\nsource = "test"\nvariable = true\n'
        'displacement = "9.5 cm**3"\nnominal_pressure = "250 bar"\n')
    req = tmp_path / "req.toml"
    req.write_text(example_text("thesis") + '\n[selection]\npump = "x-pump-9"\n')
    d = tmp_path / "d.toml"
    r = run("size", str(req), "--catalog", str(user), "-o", str(d), "--no-custom")
    assert r.exit_code == 1, r.stderr
    assert "simulation.pump.suction_port_area" in r.stdout.replace("\n", "")
    r = run("simulate", str(d))
    assert r.exit_code == 2
    msg = r.stderr.replace("\n", "")
    for key in ("pump.suction_port_area", "pump.outlet_port_area"):
        assert key in msg
    assert "x-pump-9 gives no value and no estimation rule applies" in msg
    assert "maximum flow" in msg
    assert "pump.chamber_volume" not in msg  # estimated from the displacement
    doc = tomllib.loads(d.read_text())
    doc["simulation"]["pump"].update(suction_port_area="7.9 cm**2", outlet_port_area="2.8 cm**2")
    d.write_text(tomli_w.dumps(doc))
    r = run("simulate", str(d), "--duration", "1 s", "--json")
    assert r.exit_code in (0, 1), r.stderr
