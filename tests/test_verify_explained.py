"""``size --verify`` explains its ranking (issue 20): the objective and the settling margin
in words, and a plain note when a design ranked by the objective misses the asked margin;
its table fits 80 columns like every other (tests/test_table_widths.py's check)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from rich.table import Table
from test_table_widths import check_output  # tests/ is on sys.path (rootdir conftest)
from typer.testing import CliRunner

import hydsize.report.tables as tables
from hydsize.cli import app
from hydsize.search.objective import OBJECTIVES

ROOT = Path(__file__).resolve().parents[1]
ILLUSTRATIVE = str(ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml")
runner = CliRunner()


@pytest.fixture(scope="module")
def verified(tmp_path_factory: pytest.TempPathFactory) -> tuple[str, list[Table], dict]:
    seen: list[Table] = []
    real = tables.fit
    mp = pytest.MonkeyPatch()
    mp.setattr(tables, "fit", lambda t, c: seen.append(out := real(t, c)) or out)
    try:
        r = runner.invoke(app, ["size", "--example", "thesis", "--verify", "--catalog",
                                ILLUSTRATIVE, "--jobs", "1"], env={"COLUMNS": "80"})
    finally:
        mp.undo()
    assert r.exit_code == 0, r.stderr + r.stdout
    doc = json.loads(runner.invoke(app, ["size", "--example", "thesis", "--verify",
                                         "--catalog", ILLUSTRATIVE, "--jobs", "1",
                                         "--json"]).stdout)
    return r.stdout, seen, doc


def test_the_objective_and_the_margin_are_explained(verified) -> None:  # type: ignore[no-untyped-def]
    text = " ".join(verified[0].split())
    assert f"objective power: ranks the verified designs by {OBJECTIVES['power']}"[:60] in text
    assert "settling margin 20%: each design's gain K_P is designed to settle" in text


def test_a_design_short_of_the_margin_is_said_plainly(verified) -> None:  # type: ignore[no-untyped-def]
    text = " ".join(verified[0].split())
    designs = verified[2]["verification"]["designs"]
    t_s, target = 1.0, 0.2  # the thesis's t_s (docs/model.md §2); the default margin
    margins = [1 - d["metrics"]["step"]["settling_time"]["value"] / t_s for d in designs]
    noted = "miss the asked 20% margin" in text
    if margins[0] < target - 1e-9:  # rank 1 heads the table: the note must name it
        after = text.split("note: the rank is by the objective alone: ")[1]
        assert re.match(r"ranks? 1\b", after)
    if noted:
        assert any(m < target - 1e-9 for m in margins)


def test_the_verify_tables_fit_80_columns(verified) -> None:  # type: ignore[no-untyped-def]
    stdout, seen, _doc = verified
    assert check_output(stdout, seen, 80) > 0
