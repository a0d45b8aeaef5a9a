"""User catalogues: files and folders, overrides of bundled ids, empty roles, unknown ids.

The user catalogues here are hand-written test data, not reference values.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
from test_selection_thesis import thesis_requirements

from hydsize.catalog import load_catalog
from hydsize.catalog.select import select_design
from hydsize.errors import CatalogError

RESERVOIR = """\
schema_version = 1
manufacturer = "Parker"
series = "bootstrap reservoir"
role = "reservoir"

[source]
document = "user test catalogue"
number = "USER-1"

[[parts]]
id = "parker-3810041"
type_code = "3810041"
source = "user: re-rated part (test data)"
low_pressure_area = "4.8e-2 m**2"
high_pressure_area = "1.9e-3 m**2"
max_reservoir_pressure = "3.5 bar"
"""

CYLINDER_ONLY = """\
schema_version = 1
manufacturer = "Test"
series = "T"
role = "cylinder"

[source]
document = "user test catalogue"
number = "USER-2"

[[parts]]
id = "user-cyl"
type_code = "T 63/28"
source = "test"
double_rod = true
bore = "63 mm"
rod = "28 mm"
stroke_max = "2700 mm"
"""


def test_user_part_overrides_bundled_and_it_is_recorded(tmp_path: Path) -> None:
    f = tmp_path / "mine.toml"
    f.write_text(RESERVOIR, encoding="utf-8")
    cat = load_catalog([f])
    assert cat.get("parker-3810041").get("max_reservoir_pressure") == pytest.approx(3.5e5)
    assert len(cat.overrides) == 1
    pid, bundled, user = cat.overrides[0]
    assert pid == "parker-3810041" and bundled.endswith("parker-bootstrap-reservoirs.toml")
    assert user == str(f)
    assert cat.override_of("parker-3810041") == (bundled, user)
    assert len(cat.parts("reservoir")) == 1  # replaced, not added
    # with the re-rated reservoir the thesis design meets every known criterion
    sel = select_design(thesis_requirements(), cat)
    assert sel.roles["reservoir"].chosen.origin == str(f)
    assert sel.passed is True


def test_folder_adds_every_toml(tmp_path: Path) -> None:
    (tmp_path / "a.toml").write_text(CYLINDER_ONLY, encoding="utf-8")
    (tmp_path / "b.toml").write_text(RESERVOIR.replace("parker-3810041", "user-res"),
                                     encoding="utf-8")
    (tmp_path / "notes.txt").write_text("not a catalogue", encoding="utf-8")
    cat = load_catalog([tmp_path])
    assert "user-cyl" in cat and "user-res" in cat
    assert cat.overrides == []
    assert set(cat.files[-2:]) == {tmp_path / "a.toml", tmp_path / "b.toml"}


def test_series_stroke_max_part_is_selectable(tmp_path: Path) -> None:
    (tmp_path / "a.toml").write_text(CYLINDER_ONLY, encoding="utf-8")
    req = dataclasses.replace(thesis_requirements(stroke=0.6), pins={"cylinder": "user-cyl"})
    sel = select_design(req, load_catalog([tmp_path]))
    # the user's 63/28 family (stroke_max 2700 mm), pinned, is ordered at the required 600 mm
    chosen = sel.roles["cylinder"].chosen
    assert chosen.id == "user-cyl-600" and chosen.family == "user-cyl"
    assert chosen.type_code == "T 63/28, stroke 600 mm" and chosen.get("stroke") == 0.6
    stroke = sel.roles["cylinder"].evaluation.check("cylinder_stroke")
    assert stroke.passed is True and stroke.value == 0.6 and "ordered" in stroke.description
    assert sel.roles["cylinder"].evaluation.check("cylinder_pressure").passed is None  # not given


def test_bundled_family_is_ordered_at_the_required_stroke() -> None:
    """The thesis's CGT3 50/22 is a family (up to 2700 mm, RE 17039/09.05 p.1): at 600 mm
    it is ordered as CGT3 MS2 50/22-600, without the thesis's 500 mm mass and volume."""
    sel = select_design(thesis_requirements(stroke=0.6), load_catalog())
    chosen = sel.roles["cylinder"].chosen
    assert chosen.id == "rexroth-cgt3-ms2-50-22-600"
    assert chosen.type_code == "CGT3 MS2 50/22-600" and chosen.get("stroke") == 0.6
    assert chosen.get("mass") is None and chosen.get("oil_volume") is None
    too_long = select_design(thesis_requirements(stroke=2.8), load_catalog())
    assert too_long.roles["cylinder"].chosen is None  # beyond every family's stroke_max


def test_missing_path_and_empty_folder(tmp_path: Path) -> None:
    with pytest.raises(CatalogError, match="no such catalogue file or folder"):
        load_catalog([tmp_path / "nope.toml"])
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(CatalogError, match="no \\*.toml"):
        load_catalog([empty])


def test_empty_role_is_an_error_when_selecting(tmp_path: Path) -> None:
    f = tmp_path / "only-cylinders.toml"
    f.write_text(CYLINDER_ONLY, encoding="utf-8")
    cat = load_catalog([f], bundled=False)
    assert cat.parts("pump") == []  # listing an empty role is fine
    with pytest.raises(CatalogError, match=r"no pump parts in the catalogues \(files: .*only-cyl"):
        select_design(thesis_requirements(), cat)


def test_unknown_id_suggests_close_ids() -> None:
    cat = load_catalog()
    with pytest.raises(CatalogError, match="did you mean 'moog-760c262a'"):
        cat.get("moog-760c262")
    with pytest.raises(CatalogError, match="unknown role"):
        cat.parts("valve")


def test_bad_user_file_names_the_file(tmp_path: Path) -> None:
    f = tmp_path / "bad.toml"
    f.write_text(RESERVOIR.replace('"3.5 bar"', '"3.5 m"'), encoding="utf-8")
    with pytest.raises(CatalogError, match=r"bad\.toml › parts\[0\] \(parker-3810041\) › "
                                           r"max_reservoir_pressure"):
        load_catalog([f])
