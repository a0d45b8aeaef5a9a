"""One name per quantity (issue 22 item 5): the relief valve's cracking pressure is
``relief_cracking_pressure`` in the requirements, the sizing, the settings and (as
``relief_valve.cracking_pressure``) the simulator.  Files written under the old name,
``relief_setting``, still read — the same value, with a warning — and both names at once
are bad input."""

from __future__ import annotations

import subprocess
import sys
import tomllib
import warnings
from pathlib import Path

import pytest
import tomli_w

from hydsize.errors import InputError, InputWarning
from hydsize.examples import example_text
from hydsize.io.design_file import SCHEMA_VERSION, load_design
from hydsize.io.requirements_file import parse_requirements


def _thesis(**supply: str) -> dict:
    raw = tomllib.loads(example_text("thesis"))
    raw["supply"].update(supply)
    return raw


def test_the_old_requirement_key_reads_the_same_value_with_a_warning() -> None:
    new = parse_requirements(_thesis(relief_cracking_pressure="75 bar"), file="r.toml")
    with pytest.warns(InputWarning, match=r"r\.toml: supply\.relief_setting is now called "
                                          r"supply\.relief_cracking_pressure"):
        old = parse_requirements(_thesis(relief_setting="75 bar"), file="r.toml")
    assert old == new
    assert old.relief_cracking_pressure == 75e5 == old.given_relief_cracking_pressure
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the current name: no warning
        parse_requirements(_thesis(relief_cracking_pressure="75 bar"), file="r.toml")


def test_both_names_at_once_are_bad_input() -> None:
    raw = _thesis(relief_setting="75 bar", relief_cracking_pressure="75 bar")
    with pytest.raises(InputError, match=r"r\.toml.*supply\.relief_setting.*its old and its "
                                         r"new name.*only supply\.relief_cracking_pressure"):
        parse_requirements(raw, file="r.toml")


def _run(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "hydsize.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def designs(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A design written now, and the same design as an earlier hydsize wrote it: schema 1,
    ``relief_setting`` in [sizing], [settings] and [requirements.supply]."""
    tmp = tmp_path_factory.mktemp("renamed")
    req = tmp / "r.toml"
    req.write_text(example_text("thesis-as-built"), encoding="utf-8")
    new = tmp / "new.toml"
    r = _run("size", str(req), "-o", str(new), cwd=tmp)
    assert r.returncode in (0, 1) and new.exists(), r.stderr
    doc = tomllib.loads(new.read_text(encoding="utf-8"))
    assert doc["design"]["schema_version"] == SCHEMA_VERSION == 2
    assert "relief_cracking_pressure" in doc["settings"]
    assert "relief_cracking_pressure" in doc["sizing"]
    doc["design"]["schema_version"] = 1
    for table in (doc["sizing"], doc["settings"]):
        table["relief_setting"] = table.pop("relief_cracking_pressure")
    if "relief_cracking_pressure" in doc["requirements"]["supply"]:
        doc["requirements"]["supply"]["relief_setting"] = \
            doc["requirements"]["supply"].pop("relief_cracking_pressure")
    old = tmp / "old.toml"
    old.write_text(tomli_w.dumps(doc), encoding="utf-8")
    return new, old


def test_a_schema_1_design_reads_as_the_current_one(designs: tuple[Path, Path]) -> None:
    new, old = designs
    with pytest.warns(InputWarning, match=r"old\.toml: a design file of schema_version 1"):
        was = load_design(old)
    now = load_design(new)
    assert was.settings == now.settings and was.sizing == now.sizing
    assert was.requirements == now.requirements
    assert was.circuit() == now.circuit()


def test_the_command_line_shows_the_warning_and_the_same_verdict(
        designs: tuple[Path, Path]) -> None:
    new, old = designs
    a = _run("check", str(new), "--json", cwd=new.parent)
    b = _run("check", str(old), "--json", cwd=old.parent)
    assert a.returncode == b.returncode and a.stdout == b.stdout.replace("old.toml", "new.toml")
    assert "warning:" not in a.stderr
    assert "warning:" in b.stderr and "schema_version 1" in b.stderr
    assert "Traceback" not in b.stderr


def test_a_requirements_file_under_the_old_name_writes_the_new_one(tmp_path: Path) -> None:
    req = tmp_path / "r.toml"
    req.write_text(example_text("thesis").replace(
        "[supply]\n", '[supply]\nrelief_setting = "72 bar"\n', 1), encoding="utf-8")
    out = tmp_path / "d.toml"
    r = _run("size", str(req), "-o", str(out), cwd=tmp_path)
    assert r.returncode in (0, 1), r.stderr
    assert "warning:" in r.stderr and "relief_cracking_pressure" in r.stderr
    doc = tomllib.loads(out.read_text(encoding="utf-8"))
    assert doc["requirements"]["supply"]["relief_cracking_pressure"] == "72 bar"
    assert "relief_setting" not in doc["requirements"]["supply"]
    assert doc["simulation"]["relief_valve"]["cracking_pressure"] == "72 bar"
