"""Physically inconsistent requirements are bad input (issue 7): exit 2 naming the rule.

Each field below is valid on its own (inside its sensible range); only the combination is
impossible.  Before issue 7 all but the step/stroke rule were sized with exit 0.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.cli import app
from hydsize.errors import InputError
from hydsize.examples import example_text
from hydsize.io.requirements_file import parse_requirements
from hydsize.requirements import requirement_inconsistencies

runner = CliRunner()


def thesis_with(**edits: dict[str, str]) -> dict:
    data = tomllib.loads(example_text("thesis"))
    for section, values in edits.items():
        data.setdefault(section, {}).update(values)
    return data


CASES = [
    # (edits, key named, words of the rule)
    ({"reservoir": {"pressure": "70 bar"}}, "reservoir.pressure", "area ratio"),
    ({"reservoir": {"pressure": "80 bar"}}, "reservoir.pressure", "not below the supply"),
    ({"motion": {"max_step": "300 mm"}}, "motion.max_step", "does not fit in the stroke"),
    ({"motion": {"max_step": "251 mm"}}, "motion.max_step", "half the stroke"),
    ({"supply": {"relief_cracking_pressure": "60 bar"}}, "supply.relief_cracking_pressure",
     "opens below the supply"),
    ({"accumulator": {"working_pressure": "80 bar"}}, "accumulator.working_pressure",
     "pre-charge"),  # 0.9 × 80 = 72 bar ≥ 70 bar
    ({"pump": {"min_inlet_pressure_abs": "5 bar"}}, "pump.min_inlet_pressure_abs",
     "cannot give the pump"),  # 2.8 bar + 1.013 bar ISA sea level = 3.81 bar < 5 bar
    ({"environment": {"altitude": "11000 m"}, "pump": {"min_inlet_pressure_abs": "3.1 bar"}},
     "pump.min_inlet_pressure_abs", "cannot give the pump"),  # 2.8 + 0.226 (ISA 11 km) < 3.1
]


@pytest.mark.parametrize(("edits", "key", "words"), CASES)
def test_inconsistent_requirements_are_refused(edits: dict, key: str, words: str) -> None:
    with pytest.raises(InputError, match=words) as info:
        parse_requirements(thesis_with(**edits), file="req.toml")
    assert f"req.toml › {key}" in str(info.value)


@pytest.mark.parametrize(("edits", "key", "words"), CASES)
def test_cli_size_exit_2_naming_the_rule(tmp_path: Path, edits: dict, key: str,
                                         words: str) -> None:
    import tomli_w

    req = tmp_path / "req.toml"
    req.write_text(tomli_w.dumps(thesis_with(**edits)))
    out = tmp_path / "d.toml"
    r = runner.invoke(app, ["size", str(req), "-o", str(out)])
    assert r.exit_code == 2, r.stdout
    msg = r.stderr.replace("\n", "")
    assert key in msg and words in msg and "Traceback" not in msg
    assert not out.exists()


def test_limits_themselves_are_consistent() -> None:
    """On the boundaries: x_st = stroke/2, relief = p_S, 3.81 bar absolute available."""
    ok = thesis_with(motion={"max_step": "250 mm"},
                     supply={"relief_cracking_pressure": "70 bar"},
                     pump={"min_inlet_pressure_abs": "3.8 bar"},
                     accumulator={"working_pressure": "77.7 bar"})  # 0.9 × 77.7 = 69.93 bar
    assert requirement_inconsistencies(parse_requirements(ok)) == []


def test_every_broken_rule_is_listed() -> None:
    data = thesis_with(reservoir={"pressure": "75 bar"},
                       supply={"relief_cracking_pressure": "60 bar"})
    with pytest.raises(InputError, match=r"Also inconsistent: supply\.relief_cracking_pressure"):
        parse_requirements(data)


def test_design_file_requirements_get_the_same_rules(tmp_path: Path) -> None:
    import tomli_w

    d = tmp_path / "d.toml"
    assert runner.invoke(app, ["size", "--example", "thesis", "-o", str(d)]).exit_code == 0
    doc = tomllib.loads(d.read_text())
    doc["requirements"]["reservoir"]["pressure"] = "70 bar"
    d.write_text(tomli_w.dumps(doc))
    for cmd in ("check", "simulate"):
        r = runner.invoke(app, [cmd, str(d)])
        assert r.exit_code == 2 and "area ratio" in r.stderr.replace("\n", ""), (cmd, r.stderr)
