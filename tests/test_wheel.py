"""Smoke tests, run against this install and against the wheel in a fresh venv (issue 11).

The same commands run twice: with the hydsize the test suite imports (usually the
editable install), and — marked slow — with a wheel built from this checkout and installed
into a new virtual environment, from a folder outside the repository, so nothing can come
from the source tree.  The fresh environment gets hydsize's dependencies from the test's
own environment (a path entry, no download); the wheel itself is installed ``--no-deps``
and its declared requirements are checked against what is importable.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: (arguments of `hydsize`, allowed exit codes, a check on the JSON output or None)
SMOKE: list[tuple[list[str], set[int], str | None]] = [
    (["--version"], {0}, None),
    # the thesis's selection fails on the reservoir rating: exit 1 (issue 7's scheme)
    (["size", "--example", "thesis", "--json"], {1}, "size"),
    (["check", "--example", "thesis-as-built", "--json"], {1}, "check"),
    (["catalog", "list", "--json"], {0}, "catalog"),
    (["catalog", "show", "moog-760c262a"], {0}, None),
    (["example", "thesis"], {0}, None),
    (["simulate", "--example", "thesis-as-built", "--duration", "0.5 s", "--json"], {0, 1},
     "simulate"),
]

#: Python run in the environment under test: where hydsize lives and what it ships.
_PROBE = r"""
import json, sys
from importlib import metadata, resources
from pathlib import Path
import hydsize
from hydsize.catalog import bundled_catalog_dir
pkg = Path(hydsize.__file__).parent
design = hydsize.size(hydsize.example("thesis"))
print(json.dumps({
    "file": hydsize.__file__, "version": hydsize.__version__,
    "metadata_version": metadata.version("hydsize"),
    "py_typed": (pkg / "py.typed").is_file(),
    "catalogs": sorted(p.name for p in bundled_catalog_dir().glob("*.toml")),
    "catalog_dir": str(bundled_catalog_dir()),
    "docs": sorted(p.name for p in (pkg / "docs").glob("*.md")) if (pkg / "docs").is_dir() else [],
    "scenarios": sorted(p.name for p in (pkg / "data" / "scenarios").glob("*")),
    "servo_valve": design.part_ids["servo_valve"],
    "requires": metadata.requires("hydsize") or [],
}))
"""


def _check_json(kind: str | None, stdout: str) -> None:
    if kind is None:
        assert stdout.strip()
        return
    doc = json.loads(stdout)
    if kind == "size":
        assert doc["selection"]["servo_valve"]["id"] == "moog-g772-19lpm"
        assert doc["sizing"]["omega_n"]["value"] == pytest.approx(6.0)  # (4.1): 6 / 1 s
    elif kind == "check":
        failed = {(r, c["name"]) for r, v in doc["selection"].items() for c in v["checks"]
                  if c["passed"] is False}
        assert ("servo_valve", "kv_band") in failed  # 10 gpm outside (4.9), docs/model.md §2
    elif kind == "catalog":
        assert len(doc["parts"]) >= 20
    elif kind == "simulate":
        assert doc["solver"]["success"] is True
        assert doc["metrics"]["volume_balance_residual"]["value"] < 1e-6


def _run_smoke(hydsize: list[str], cwd: Path, env: dict[str, str] | None = None) -> None:
    for args, codes, kind in SMOKE:
        r = subprocess.run([*hydsize, *args], capture_output=True, text=True, cwd=cwd, env=env)
        assert r.returncode in codes, (args, r.returncode, r.stderr)
        assert "Traceback" not in r.stderr, (args, r.stderr)
        _check_json(kind, r.stdout)


def test_smoke_this_install(tmp_path: Path) -> None:
    _run_smoke([sys.executable, "-m", "hydsize.cli"], tmp_path)


def _build_wheel(out: Path) -> Path:
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out),
                        str(ROOT)], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot build the wheel here (no build backend reachable): {r.stderr[-300:]}")
    (wheel,) = out.glob("hydsize-*.whl")
    return wheel


def _dependency_paths() -> list[str]:
    """site-packages folders of this environment, where hydsize's dependencies live."""
    import numpy

    return [str(Path(numpy.__file__).resolve().parents[1])]


@pytest.mark.slow
def test_wheel_in_a_fresh_venv(tmp_path: Path) -> None:
    wheel = _build_wheel(tmp_path / "dist")
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    py = env_dir / ("Scripts" if os.name == "nt" else "bin") / "python"
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                "['purelib'])"], capture_output=True, text=True,
                               check=True).stdout.strip())
    # the wheel, unpacked by pip into the fresh environment without its dependencies
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q",
                    "--target", str(site), str(wheel)], check=True)
    # the dependencies from this environment, after the fresh site-packages on sys.path
    (site / "zz_test_dependencies.pth").write_text("\n".join(_dependency_paths()) + "\n")
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba-cache")
    probe = subprocess.run([str(py), "-c", _PROBE], capture_output=True, text=True, cwd=work,
                           env=env)
    assert probe.returncode == 0, probe.stderr
    info = json.loads(probe.stdout)
    assert Path(info["file"]).resolve().is_relative_to(site.resolve())  # not the source tree
    assert Path(info["catalog_dir"]).resolve().is_relative_to(site.resolve())
    assert info["version"] == info["metadata_version"]
    assert info["py_typed"]
    assert info["catalogs"] == sorted(p.name for p in (ROOT / "catalogs").glob("*.toml"))
    assert {"model.md", "api.md", "simulation.md"} <= set(info["docs"])
    assert {"aileron_window.csv", "aileron_full.csv"} <= set(info["scenarios"])
    assert info["servo_valve"] == "moog-g772-19lpm"
    _check_requirements(py, info["requires"], env, work)
    # the console script the wheel declares, and the smoke commands through it
    script = shutil.which("hydsize", path=str(site / "bin")) or str(site / "bin" / "hydsize")
    hydsize = [script] if Path(script).exists() else [str(py), "-m", "hydsize.cli"]
    if hydsize[0] == script:  # pip --target writes scripts for the target's interpreter
        hydsize = [str(py), script]
    _run_smoke(hydsize, work, env)
    # docs/api.md's worked example, read from the installed package's own copy
    example = Path(info["file"]).parent / "docs" / "api.md"
    code = ("import re, pathlib\n"
            f"text = pathlib.Path({str(example)!r}).read_text(encoding='utf-8')\n"
            "ns = {}\n"
            "for block in re.findall(r'```python\\n(.*?)```', text, flags=re.S):\n"
            "    exec(block, ns)\n")
    r = subprocess.run([str(py), "-c", code], capture_output=True, text=True, cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    assert "moog-760c262a: K_v band (4.9) fails" in r.stdout


def _check_requirements(py: Path, requires: list[str], env: dict[str, str], cwd: Path) -> None:
    """Every requirement the wheel declares (outside extras) is importable there."""
    names = [r.split(";")[0].split(">")[0].split("=")[0].split("<")[0].strip()
             for r in requires if "extra ==" not in r]
    assert {"typer", "numpy", "scipy", "pint", "numba"} <= set(names)
    modules = {"tomli-w": "tomli_w"}
    code = "import importlib\n" + "".join(
        f"importlib.import_module({modules.get(n, n)!r})\n" for n in names)
    subprocess.run([str(py), "-c", code], check=True, env=env, cwd=cwd)
