"""`hydsize size` and `hydsize example` end to end (typer's CliRunner, in process)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.cli import app

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args))


def test_size_example_json_has_public_keys() -> None:
    r = run("size", "--example", "thesis", "--json", "--no-custom")
    assert r.exit_code == 1, r.stderr  # no bundled reservoir is rated for 2.77 bar (README)
    out = json.loads(r.stdout)
    assert out["passed"] is False
    keys = {"omega_n", "v_max", "p_load", "area_required", "flow_required", "pump_flow",
            "p_load_vmax", "dp_valve", "kv_required", "kv_min", "kv_max", "area_ratio",
            "accumulator_precharge", "relief_cracking_pressure", "omega_h"}
    assert keys <= set(out["sizing"])
    assert out["sizing"]["omega_n"] == {"value": 6.0, "unit": "rad/s"}  # (4.1), thesis 6 rad/s
    assert out["sizing"]["p_load"]["unit"] == "Pa"


def test_size_table_shows_formula_numbers() -> None:
    r = run("size", "--example", "thesis")
    assert r.exit_code == 0, r.stderr  # a reservoir designed to specification
    for eq in ("(4.1)", "(4.4)", "(4.8)", "(4.9)", "(3.38)"):
        assert eq in r.stdout


def test_example_round_trip(tmp_path: Path) -> None:
    f = tmp_path / "req.toml"
    assert run("example", "thesis", "-o", str(f)).exit_code == 0
    a = json.loads(run("size", str(f), "--json").stdout)
    b = json.loads(run("size", "--example", "thesis", "--json").stdout)
    assert a["sizing"] == b["sizing"]


@pytest.mark.parametrize(
    ("content", "pattern"),
    [
        ('[motion]\nmax_step = "50 kg"\n', "wrong dimension [mass]"),
        ("[motion\n", "TOML syntax error"),
    ],
)
def test_bad_file_exit_2_no_traceback(tmp_path: Path, content: str, pattern: str) -> None:
    f = tmp_path / "bad.toml"
    f.write_text(content)
    r = run("size", str(f))
    assert r.exit_code == 2
    assert pattern in r.stderr
    assert str(f) in r.stderr.replace("\n", "")
    assert "Traceback" not in r.stderr + r.stdout


def test_missing_file_and_unknown_example() -> None:
    r = run("size", "does-not-exist.toml")
    assert r.exit_code == 2 and "file not found" in r.stderr
    r = run("size", "--example", "thesys")
    assert r.exit_code == 2 and "Did you mean 'thesis'" in r.stderr


def test_help_mentions_units() -> None:
    r = run("size", "--help")
    assert r.exit_code == 0
    assert "bar" in r.stdout and "L/min" in r.stdout
