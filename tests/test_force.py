"""One overwrite rule for every writer (issue 20): an existing output is refused (exit 2,
left as it was) unless ``--force``, which replaces it; ``--force`` never makes a folder of a
file path or deletes a folder that is not the command's own results; a report into a
missing folder is refused; ``report`` names the verdicts it fails by."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hydsize.cli import app

runner = CliRunner()


def run(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, list(args), env={"COLUMNS": "200"})


def flat(text: str) -> str:
    return " ".join(text.split())


@pytest.fixture(scope="module")
def design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("force") / "as-built.toml"
    assert run("size", "--example", "thesis-as-built", "-o", str(path)).exit_code == 1
    return path


@pytest.mark.parametrize("writer", ["report", "size", "export"])
def test_an_existing_file_is_refused_and_kept(writer: str, design: Path, tmp_path: Path) -> None:
    target = tmp_path / {"report": "r.html", "size": "d.toml", "export": "m.hmf"}[writer]
    target.write_text("keep me")
    args = {"report": ["report", str(design), "-o", str(target)],
            "size": ["size", "--example", "thesis", "-o", str(target)],
            "export": ["export", str(design), "--hopsan", str(target)]}[writer]
    r = run(*args)
    assert r.exit_code == 2
    assert "exists already" in r.stderr and "--force" in r.stderr
    assert target.read_text() == "keep me"
    # a folder in the file's place: refused even with --force
    folder = tmp_path / "folder.out"
    folder.mkdir()
    args[args.index(str(target))] = str(folder)
    r = run(*args, "--force")
    assert r.exit_code == 2 and "is a folder, not a file" in r.stderr
    assert list(folder.iterdir()) == []


def test_force_replaces_a_file(design: Path, tmp_path: Path) -> None:
    target = tmp_path / "d.toml"
    target.write_text("old")
    r = run("size", "--example", "thesis", "-o", str(target), "--force", "--no-custom")
    assert r.exit_code == 1  # catalogue parts only: the thesis's reservoir fails its rating
    assert "[sizing]" in target.read_text()
    hmf = tmp_path / "m.hmf"
    hmf.write_text("old")
    assert run("export", str(design), "--hopsan", str(hmf), "--force").exit_code == 0
    assert hmf.read_text().startswith("<?xml")


def test_report_into_a_missing_folder_writes_nothing(design: Path, tmp_path: Path) -> None:
    out = tmp_path / "missing" / "r.html"
    r = run("report", str(design), "-o", str(out), "--force")
    assert r.exit_code == 2 and "does not exist" in r.stderr
    assert not (tmp_path / "missing").exists()


def test_report_force_replaces_and_names_the_failing_verdicts(design: Path,
                                                             tmp_path: Path) -> None:
    out = tmp_path / "r.md"
    out.write_text("old")
    r = run("report", str(design), "-o", str(out), "--format", "md", "--force")
    assert r.exit_code == 1
    assert out.read_text().startswith("# hydsize calculation sheet")
    verdict = next(line for line in flat(r.stderr).split("verdict: ")[1:])
    # the thesis's parts: the 10 gpm valve fails the K_v band (4.9), the reservoir its
    # 2.75 bar rating (docs/model.md §2, inconsistency 6)
    assert verdict.startswith("FAIL (")
    assert "servo_valve.kv_band" in verdict and "reservoir.reservoir_rating" in verdict
    assert "simulation.reservoir_pressure_rating" in verdict
    # the Markdown sheet's folder of plots is output too: refused without --force
    again = run("report", str(design), "-o", str(tmp_path / "r.md"), "--format", "md")
    assert again.exit_code == 2


def test_out_folders_follow_the_same_rule(design: Path, tmp_path: Path) -> None:
    out = tmp_path / "run"
    assert run("simulate", str(design), "--duration", "1 s", "--out", str(out)).exit_code == 1
    first = json.loads((out / "summary.json").read_text())
    r = run("simulate", str(design), "--duration", "1 s", "--out", str(out))
    assert r.exit_code == 2 and "exists already" in r.stderr
    r = run("simulate", str(design), "--duration", "2 s", "--out", str(out), "--force")
    assert r.exit_code == 1
    second = json.loads((out / "summary.json").read_text())
    assert first["solver"]["nsteps"] != second["solver"]["nsteps"]  # replaced: 2 s now
    # --force never deletes a folder that is not the command's results
    other = tmp_path / "mine"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    r = run("simulate", str(design), "--duration", "1 s", "--out", str(other), "--force")
    assert r.exit_code == 2 and "only a folder of this command's results" in flat(r.stderr)
    assert (other / "notes.txt").read_text() == "mine"
    # analyze --out alike
    a = tmp_path / "lin"
    assert run("analyze", str(design), "--out", str(a)).exit_code in (0, 1)
    assert run("analyze", str(design), "--out", str(a)).exit_code == 2
    assert run("analyze", str(design), "--out", str(a), "--force").exit_code in (0, 1)


def test_sweep_force_starts_anew_and_is_not_resume(design: Path, tmp_path: Path) -> None:
    spec = tmp_path / "spec.toml"
    spec.write_text('[sweep]\nmethod = "grid"\nscenario = "step"\nduration = "1 s"\n\n[vary]\n'
                    '"simulation.fluid.bulk_modulus" = {low = "1.0 GPa", high = "1.6 GPa", '
                    'steps = 2}\n')
    out = tmp_path / "sw"
    args = ["sweep", str(design), str(spec), "--out", str(out), "--no-plots", "--jobs", "1"]
    assert run(*args).exit_code == 1
    assert run(*args).exit_code == 2
    r = run(*args, "--force", "--resume")
    assert r.exit_code == 2 and "--resume" in r.stderr
    assert run(*args, "--force").exit_code == 1
    assert len((out / "runs.csv").read_text().splitlines()) == 3  # header + 2 runs, anew
