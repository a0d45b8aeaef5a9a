"""Catalogue schema validated at load: every bad catalogue fails with file › part › field.

The part tables here are small hand-written catalogues (not reference data); the numbers
in them only need to be valid or invalid in the way each test says.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize.catalog import FIELDS, load_catalog, parse_part
from hydsize.catalog.loader import load_catalog_file
from hydsize.errors import CatalogError, InputError

HEADER = """\
schema_version = 1
manufacturer = "Test"
series = "T"
role = "{role}"

[source]
document = "hand-written test catalogue"
number = "TEST-1"
"""

CYLINDER = """
[[parts]]
id = "cyl-a"
type_code = "T 50/22"
source = "test"
double_rod = true
bore = "50 mm"
rod = "22 mm"
stroke = "500 mm"
rated_pressure = "160 bar"
"""


def write(tmp_path: Path, body: str, role: str = "cylinder", name: str = "cat.toml") -> Path:
    p = tmp_path / name
    p.write_text(HEADER.format(role=role) + textwrap.dedent(body), encoding="utf-8")
    return p


def load_error(path: Path) -> CatalogError:
    with pytest.raises(CatalogError) as info:
        load_catalog([path], bundled=False)
    return info.value


def test_valid_cylinder_loads_to_si(tmp_path: Path) -> None:
    cat = load_catalog([write(tmp_path, CYLINDER)], bundled=False)
    p = cat.get("cyl-a")
    assert p.get("bore") == pytest.approx(0.050)
    assert p.get("rated_pressure") == pytest.approx(160e5)
    assert p.manufacturer == "Test" and p.role == "cylinder"
    assert p.get("area") is None  # not given, so missing (selection derives it)


def test_missing_field_names_file_part_field(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('rod = "22 mm"\n', "")))
    msg = str(err)
    assert "cat.toml" in msg and "parts[0] (cyl-a) › rod" in msg
    assert "missing field" in msg and "expected" in msg


def test_missing_source_of_an_entry(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('source = "test"\n', "")))
    assert "parts[0] (cyl-a) › source" in str(err)


def test_bad_unit_says_what_dimension_was_expected(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('"50 mm"', '"50 bar"')))
    assert "› bore" in str(err)
    assert "wrong dimension" in str(err) and "[length]" in str(err)


def test_bare_number_is_rejected(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('"50 mm"', "50")))
    assert "bare number" in str(err) and "› bore" in str(err)


def test_unparsable_quantity(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('"50 mm"', '"fifty mm"')))
    assert "› bore" in str(err) and "cannot read" in str(err)


def test_duplicate_id_in_one_file(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER + CYLINDER))
    assert "duplicate id" in str(err) and "parts[1] (cyl-a) › id" in str(err)


def test_duplicate_id_across_user_files(tmp_path: Path) -> None:
    a = write(tmp_path, CYLINDER, name="a.toml")
    b = write(tmp_path, CYLINDER, name="b.toml")
    with pytest.raises(CatalogError, match="duplicate id across user catalogues"):
        load_catalog([a, b], bundled=False)


def test_rod_not_smaller_than_bore(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('"22 mm"', '"50 mm"')))
    assert "› rod" in str(err) and "smaller than the bore" in str(err)
    assert "< bore 50 mm" in str(err)


@pytest.mark.parametrize("value", ['"-160 bar"', '"0 bar"'])
def test_negative_or_zero_rating(tmp_path: Path, value: str) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace('"160 bar"', value)))
    assert "› rated_pressure" in str(err)
    assert "negative" in str(err) or "zero" in str(err)


def test_unknown_field_suggests_the_closest_name(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER.replace("rated_pressure", "rated_presure")))
    assert "› rated_presure" in str(err) and "unknown field" in str(err)
    assert "did you mean 'rated_pressure'" in str(err)


def test_unknown_top_level_key_suggests(tmp_path: Path) -> None:
    err = load_error(_rewrite(write(tmp_path, CYLINDER), "series =", "seris ="))
    assert "seris" in str(err) and "did you mean 'series'" in str(err)


def _rewrite(path: Path, old: str, new: str) -> Path:
    path.write_text(path.read_text().replace(old, new, 1))
    return path


def test_schema_version_required_and_checked(tmp_path: Path) -> None:
    p = _rewrite(write(tmp_path, CYLINDER), "schema_version = 1", "schema_version = 7")
    assert "unsupported schema version" in str(load_error(p))
    p = _rewrite(write(tmp_path, CYLINDER), "schema_version = 1\n", "")
    assert "schema_version" in str(load_error(p))


def test_file_source_document_and_number_required(tmp_path: Path) -> None:
    p = _rewrite(write(tmp_path, CYLINDER), 'number = "TEST-1"\n', "")
    assert "source › number" in str(load_error(p))


def test_not_toml(tmp_path: Path) -> None:
    p = tmp_path / "broken.toml"
    p.write_text("schema_version = 1\n[[parts]\nid = ", encoding="utf-8")
    err = load_error(p)
    assert "broken.toml" in str(err) and "not valid TOML" in str(err)


def test_part_role_differs_from_file_role(tmp_path: Path) -> None:
    body = CYLINDER.replace('source = "test"', 'source = "test"\nrole = "pump"')
    err = load_error(write(tmp_path, body))
    assert "part is a pump, but it stands where a cylinder is expected" in str(err)


def test_unknown_role(tmp_path: Path) -> None:
    err = load_error(write(tmp_path, CYLINDER, role="cylindre"))
    assert "unknown role" in str(err) and "did you mean 'cylinder'" in str(err)


def test_derived_value_inconsistent_with_inputs(tmp_path: Path) -> None:
    body = CYLINDER + 'area = "19.6 cm**2"\n[parts.derived]\narea = "π/4·(bore² − rod²)"\n'
    err = load_error(write(tmp_path, body))
    assert "› area" in str(err) and "inconsistent" in str(err)
    assert "15.83" in str(err)  # π/4 (50² − 22²) mm² = 15.83 cm², what was expected


def test_derived_note_for_a_field_not_given(tmp_path: Path) -> None:
    body = CYLINDER + '[parts.derived]\narea = "π/4·(bore² − rod²)"\n'
    err = load_error(write(tmp_path, body))
    assert "derived.area" in str(err) and "does not give" in str(err)


def test_reservoir_high_pressure_area_must_be_smaller(tmp_path: Path) -> None:
    body = """
    [[parts]]
    id = "res-x"
    type_code = "R"
    source = "test"
    low_pressure_area = "1 cm**2"
    high_pressure_area = "2 cm**2"
    """
    err = load_error(write(tmp_path, body, role="reservoir"))
    assert "› high_pressure_area" in str(err)


def test_catalog_error_is_an_input_error() -> None:
    # the CLI maps InputError (and so CatalogError) to exit status 2
    assert issubclass(CatalogError, InputError) and issubclass(CatalogError, ValueError)


def test_parse_part_role_mismatch() -> None:
    table = {"id": "x", "role": "pump", "manufacturer": "M", "series": "S", "type_code": "T",
             "source": "s", "displacement": "18 cm**3", "variable": True}
    with pytest.raises(CatalogError, match="part is a pump, but it stands where a servo_valve"):
        parse_part(table, role="servo_valve", file="design.toml", where="parts.servo_valve")


def test_parse_part_requires_a_role_somewhere() -> None:
    table = {"id": "x", "manufacturer": "M", "series": "S", "type_code": "T", "source": "s"}
    with pytest.raises(CatalogError, match="role"):
        parse_part(table, role=None, file="design.toml", where="parts.x")


def test_displacement_per_rev_is_not_divided_by_two_pi() -> None:
    # pint's revolution is 2π rad; "cm³/rev" must still mean cm³ per revolution
    table = {"id": "x", "role": "pump", "manufacturer": "M", "series": "S", "type_code": "T",
             "source": "s", "displacement": "18 cm**3/rev", "variable": True}
    p = parse_part(table, role="pump", file="f", where="w")
    assert p.get("displacement") == pytest.approx(18e-6)


def test_get_rejects_a_field_that_is_not_a_quantity(tmp_path: Path) -> None:
    p = load_catalog([write(tmp_path, CYLINDER)], bundled=False).get("cyl-a")
    with pytest.raises(KeyError):
        p.get("boer")
    with pytest.raises(KeyError):
        p.get("double_rod")  # a bool field, read with Part.flag


@settings(max_examples=60, deadline=None)
@given(bore=st.floats(10.0, 300.0), frac=st.floats(0.05, 1.5))
def test_cylinder_area_consistency_property(bore: float, frac: float) -> None:
    """Any bore/rod: rod ≥ bore is refused; otherwise a stated area = π/4(D² − d²) loads."""
    rod = bore * frac
    area = math.pi / 4 * (bore**2 - rod**2)  # mm²
    table = {"id": "c", "role": "cylinder", "manufacturer": "M", "series": "S",
             "type_code": "T", "source": "s", "bore": f"{bore!r} mm", "rod": f"{rod!r} mm",
             "double_rod": True,
             "stroke": "100 mm"}
    if rod >= bore:
        with pytest.raises(CatalogError, match="smaller than the bore"):
            parse_part(table, role=None, file="f", where="w")
        return
    table["area"] = f"{area!r} mm**2"
    table["derived"] = {"area": "π/4·(bore² − rod²)"}
    p = parse_part(table, role=None, file="f", where="w")
    assert p.get("area") == pytest.approx(area * 1e-6, rel=1e-12)
    table["area"] = f"{area * 1.05!r} mm**2"  # 5 % off: beyond the 1 % load tolerance
    with pytest.raises(CatalogError, match="inconsistent"):
        parse_part(table, role=None, file="f", where="w")


def test_every_field_has_a_unit_or_kind() -> None:
    for role, specs in FIELDS.items():
        for name, spec in specs.items():
            assert spec.kind in ("quantity", "bool", "text"), (role, name)
            assert (spec.kind == "quantity") == bool(spec.unit), (role, name)
            assert spec.description, (role, name)


def test_load_catalog_file_reports_file_metadata(tmp_path: Path) -> None:
    info, parts = load_catalog_file(write(tmp_path, CYLINDER))
    assert info.schema_version == 1 and info.source["number"] == "TEST-1"
    assert [p.id for p in parts] == ["cyl-a"]


def test_docs_describe_every_field_and_criterion() -> None:
    """Meta-test: docs/catalogs.md names every schema field and every criterion."""
    from hydsize.catalog.select import CHECK_OPS

    doc = (Path(__file__).resolve().parents[1] / "docs" / "catalogs.md").read_text()
    for role, specs in FIELDS.items():
        assert f"`{role}`" in doc
        for name in specs:
            assert f"`{name}`" in doc, (role, name)
    for name in CHECK_OPS:
        assert f"`{name}`" in doc, name
