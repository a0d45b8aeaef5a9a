"""CLI details of issue 11: catalogue JSON, full part ids when piped, choices in --help,
shell completion."""

from __future__ import annotations

import json
import re

import pytest
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.cli import _complete_scenario, app
from hydsize.requirements import ROLES

runner = CliRunner()


def test_catalog_list_json_has_every_part_in_si() -> None:
    r = runner.invoke(app, ["catalog", "list", "--json"])
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    cat = load_catalog()
    assert [p["id"] for p in doc["parts"]] == [p.id for p in cat.parts()]
    valve = next(p for p in doc["parts"] if p["id"] == "moog-760c262a")
    # 10 US gpm = 10 × 3.785411784 L / 60 s (thesis Table 4.3: Q_n 6.31e-4 m³/s)
    assert valve["fields"]["rated_flow"] == {
        "value": pytest.approx(6.30901964e-4, rel=1e-9), "unit": "m**3/s",
        "as_written": "10 gpm", "source": valve["fields"]["rated_flow"]["source"]}
    assert "derived" in valve["fields"]["flow_coefficient"]
    assert valve["bundled"] is True and valve["overrides"] is None
    assert doc["overrides"] == []


@pytest.mark.parametrize("role", ROLES)
def test_catalog_list_json_by_role(role: str) -> None:
    r = runner.invoke(app, ["catalog", "list", role, "--json"])
    doc = json.loads(r.stdout)
    assert doc["parts"] and {p["role"] for p in doc["parts"]} == {role}


def test_catalog_show_json() -> None:
    r = runner.invoke(app, ["catalog", "show", "parker-3810041", "--json"])
    assert r.exit_code == 0, r.stderr
    doc = json.loads(r.stdout)
    part = load_catalog().get("parker-3810041")
    assert doc["id"] == part.id and doc["role"] == "reservoir"
    for name, entry in doc["fields"].items():
        assert entry["value"] == part.data[name]
    # thesis Table 4.7: maximum reservoir pressure 2.75 bar (gauge)
    assert doc["fields"]["max_reservoir_pressure"]["value"] == pytest.approx(2.75e5)
    assert doc["fields"]["max_reservoir_pressure"]["unit"] == "Pa"
    r = runner.invoke(app, ["catalog", "show", "parker-381004", "--json"])
    assert r.exit_code == 2 and "parker-3810041" in r.stderr


@pytest.mark.parametrize("args", [("catalog", "list"),
                                  ("size", "--example", "thesis", "--details", "full"),
                                  ("check", "--example", "thesis"),
                                  ("check", "--example", "thesis-as-built")])
def test_part_ids_are_never_cut_when_piped(args: tuple[str, ...]) -> None:
    r = runner.invoke(app, list(args))  # CliRunner's stdout is not a terminal: piped
    assert r.exit_code in (0, 1), r.stderr
    cat = load_catalog()
    shown = r.stdout
    if args[0] == "catalog":
        expected = list(cat.ids)
    elif args[0] == "size":  # every candidate of every role is listed
        expected = list(cat.ids)
    else:
        # the part's id under its role, in the first column
        expected = [cell for line in shown.splitlines() if line.startswith("│")
                    for cell in [line.split("│")[1].strip()]
                    if cell in cat or cell.startswith("custom-")]  # designed to specification
        assert len(expected) == len(ROLES)
    for pid in expected:
        assert pid in cat or pid.startswith("custom-")  # a part designed to specification
        assert pid in shown, f"{pid} is cut or missing"


def test_help_lists_the_choices() -> None:
    r = runner.invoke(app, ["simulate", "--help"])
    # the help is wrapped to the terminal, possibly at a hyphen ("aileron-" / "full:")
    text = re.sub(r"(?<=\w-) (?=\w)", "", " ".join(r.stdout.split()))
    assert ("step|aileron|aileron-full|pump-failure|filter-clogging|worn-valve|FILE.toml|FILE.csv"
            in text)
    assert "equilibrium|startup" in text
    for name in ("step:", "aileron:", "aileron-full:"):
        assert name in text


def test_shell_completion_is_enabled() -> None:
    r = runner.invoke(app, ["--help"])
    assert "--install-completion" in r.stdout and "--show-completion" in r.stdout
    assert _complete_scenario("ail") == ["aileron", "aileron-full"]
    assert _complete_scenario("")[:3] == ["step", "aileron", "aileron-full"]
