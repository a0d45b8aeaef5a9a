"""The numpydoc docstring gate (issue 22 item 6): ruff's pydocstyle rules, numpy convention.

pyproject.toml selects ruff's "D" rules with the numpy convention and exempts, by one negated
per-file-ignores pattern, every file except the physics (``components/``), sizing and
public API modules.  These tests run ruff (installed by the ``test`` extra) from the
repository root, so that the pyproject.toml settings apply: the three scopes are clean, a
bad docstring in one of them is caught, and the same text elsewhere is exempt.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("ruff", reason="ruff is installed by the test extra")

ROOT = Path(__file__).resolve().parents[1]
#: The files the gate covers (the per-file-ignores pattern of pyproject.toml).
GATED = ("src/hydsize/components", "src/hydsize/sizing.py", "src/hydsize/api.py")
#: A module whose one function breaks D403 (lower-case first word) and D400 (no period).
BAD = 'def f() -> int:\n    """returns one"""\n    return 1\n'


def _ruff(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache",
                           "--output-format", "concise", *args],
                          cwd=ROOT, input=stdin, capture_output=True, text=True, timeout=120)


def test_gated_modules_have_clean_numpydoc_docstrings() -> None:
    run = _ruff("--select", "D", *GATED)
    assert run.returncode == 0, run.stdout + run.stderr


@pytest.mark.parametrize("path", ["src/hydsize/sizing.py", "src/hydsize/api.py",
                                  "src/hydsize/components/servo_valve.py"])
def test_the_project_settings_catch_a_bad_docstring_in_a_gated_module(path: str) -> None:
    # no --select: pyproject.toml's own extend-select = ["D"] must apply to these paths
    run = _ruff("--stdin-filename", path, "-", stdin=BAD)
    assert run.returncode == 1, run.stdout + run.stderr
    assert "D403" in run.stdout and "D400" in run.stdout, run.stdout


@pytest.mark.parametrize("path", ["src/hydsize/cli/size.py", "tests/test_sizing.py"])
def test_other_files_are_exempt(path: str) -> None:
    run = _ruff("--stdin-filename", path, "-", stdin=BAD)
    assert run.returncode == 0, run.stdout + run.stderr
