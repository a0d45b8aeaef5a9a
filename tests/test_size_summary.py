"""The plain-language summary at the end of ``hydsize size`` and ``--details`` (issue 20):
derived from the result (what passes, what fails with its fix, custom parts, the next
command), the tables folded without losing anything in ``--json``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.catalog import load_catalog
from hydsize.catalog.select import DesignSelection
from hydsize.cli import app
from hydsize.report.summary import summary_lines
from hydsize.workflows.inputs import catalog_of, example_requirements
from hydsize.workflows.size import size

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args), env={"COLUMNS": "200"})


def summary(stdout: str) -> str:
    """The summary, each of its items on one line (the console wraps them)."""
    text = stdout[stdout.rindex("Summary"):]
    return "\n  ".join(" ".join(item.split()) for item in text.split("\n  "))


def test_the_quick_start_ends_with_what_was_found_and_what_to_do() -> None:
    r = run("size", "--example", "thesis", "--no-custom")  # catalogue parts only
    assert r.exit_code == 1
    text = summary(r.stdout)
    # the thesis's own parts: every role but the reservoir passes (thesis Table 4.7: the
    # Parker 3810041 is rated 2.75 bar; p_S·A_S/A_T = 70 bar × 0.03958 = 2.771 bar)
    passes = next(line for line in text.splitlines() if "passes:" in line)
    for role in ("cylinder", "pump", "servo valve", "relief valve", "accumulator"):
        assert role in passes
    fails = [line for line in text.splitlines() if "fails:" in line]
    assert len(fails) == 1 and "reservoir" in fails[0] and "reservoir_rating" in fails[0]
    assert "area ratio ≤ 0.03929" in fails[0] and "parker-3810041" in fails[0]
    assert "verdict: FAIL (exit 1)" in text
    assert "next: hydsize example thesis -o req.toml" in text
    assert " ".join(r.stdout.split()).endswith(" ".join(text.split()))  # the output's end


def test_the_summary_follows_the_result_not_the_example(tmp_path: Path) -> None:
    # the same requirements with a reservoir rated 3.5 bar: everything passes (unknowns
    # aside), and the summary says so and points on to check and simulate
    user = tmp_path / "user.toml"
    user.write_text(Path(load_catalog().get("parker-3810041").origin).read_text()
                    .replace('max_reservoir_pressure = "2.75 bar"',
                             'max_reservoir_pressure = "3.5 bar"'))
    r = run("size", "--example", "thesis", "--catalog", str(user), "-o",
            str(tmp_path / "d.toml"))
    assert r.exit_code == 0, r.stdout[-2000:]
    text = summary(r.stdout)
    assert "fails:" not in text and "reservoir (parker-3810041)" in text
    assert "verdict: PASS (exit 0)" in text
    assert f"hydsize check {tmp_path / 'd.toml'}" in text
    n = len(json.loads(run("size", "--example", "thesis", "--catalog", str(user),
                           "--json").stdout)["unknown"])
    assert f"unknown: {n} criteria have no catalogue data" in text


def test_a_custom_part_is_named_generically(monkeypatch: pytest.MonkeyPatch) -> None:
    res = size(example_requirements("thesis"), catalog_of(None))
    sel = res.selection
    real = DesignSelection.to_json

    def with_custom(self: DesignSelection) -> dict:
        doc = real(self)
        doc["reservoir"] |= {"custom": True, "id": "custom-reservoir",
                             "specification": {"max_reservoir_pressure": "2.9 bar"},
                             "custom_reason": "no catalogue part meets reservoir_rating"}
        return doc

    monkeypatch.setattr(DesignSelection, "to_json", with_custom)
    lines = [t.plain for t in summary_lines(sel, source=res.requirements.source, output=None,
                                            unknown=res.unknown, strict=False,
                                            accepted=res.accepted)]
    (line,) = [x for x in lines if "designed to specification" in x]
    assert "reservoir" in line and "custom-reservoir" in line
    assert "max_reservoir_pressure 2.9 bar" in line and "no catalogue part meets" in line


def test_details_fold_the_tables_and_json_keeps_everything() -> None:
    full = run("size", "--example", "thesis", "--details", "full").stdout
    parts = run("size", "--example", "thesis").stdout
    short = run("size", "--example", "thesis", "--details", "summary").stdout
    assert len(short) < len(parts) < len(full)
    cat = load_catalog()
    assert all(pid in full for pid in cat.ids)
    assert "rexroth-cdt3-mp1-63-28-500" not in parts and "other candidates" in parts
    assert "(4.4)" in parts and "(4.4)" not in short  # the sizing table
    assert summary(short) == summary(parts) == summary(full)
    a = json.loads(run("size", "--example", "thesis", "--json").stdout)
    b = json.loads(run("size", "--example", "thesis", "--json", "--details", "summary").stdout)
    assert a == b and len(a["selection"]["cylinder"]["candidates"]) > 1


def test_an_unknown_details_level_is_refused(tmp_path: Path) -> None:
    out = tmp_path / "d.toml"
    r = run("size", "--example", "thesis", "--details", "everything", "-o", str(out))
    assert r.exit_code == 2
    assert "--details" in r.stderr and "summary | parts | full" in r.stderr
    assert "Traceback" not in r.stderr and not out.exists()


def test_the_real_custom_reservoir_is_summarised_by_its_defining_values() -> None:
    """The thesis's reservoir designed to specification (SAE AS5586 Type A): the summary names
    the standard and the specification's area ratio p_T/p_S = 2.8/70 = 0.04 (3.38), its bores,
    stroke and rating in engineering units, never a raw table."""
    r = run("size", "--example", "thesis")
    assert r.exit_code == 0, r.output
    (line,) = [x for x in summary(r.stdout).splitlines() if "designed to specification" in x]
    assert "SAE AS5586 Type A" in line and "area_ratio 0.04" in line
    assert "high_pressure_bore 49.18 mm" in line and "low_pressure_rated_pressure 3.5 bar" in line
    assert "{" not in line and "**" not in line
