"""The simulator compiled when hydsize is built or installed (hatch_build.py; issue 23 item 1).

Evidence: a wheel built here carries the ahead-of-time module for these sources (named by
their hash and NumPy's version) and a platform tag, and a fresh environment with empty
caches runs its first simulation on it without compiling (tests/test_wheel.py runs the
installed wheel's commands); a wheel built where the compile fails (``CC=/bin/false``) is
still built, pure Python, with the reason in ``hydsize/_compiled/unavailable.txt``, which
the first run then names while it compiles.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

from hydsize.simulation import runtime

ROOT = Path(__file__).resolve().parents[1]


def _wheel(out: Path, root: Path = ROOT, **env: str) -> Path:
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out),
                        str(root)], capture_output=True, text=True,
                       env=dict(os.environ, **env))
    if r.returncode != 0 and "No matching distribution" in r.stderr:
        pytest.skip(f"no build backend reachable: {r.stderr[-300:]}")
    assert r.returncode == 0, r.stderr  # never fails, whatever the compile does
    (wheel,) = out.glob("hydsize-*.whl")
    return wheel


_FIRST_RUN = """
import sys
from hydsize.simulation import runtime, simulate, step_train, thesis_as_built_parameters
simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.2)
print(runtime.mode(), runtime.origin(), "numba" in sys.modules)
"""


def _install(wheel: Path, tmp: Path) -> tuple[Path, dict[str, str]]:
    """A fresh environment with the wheel (no dependencies: this environment's, by path)."""
    env_dir = tmp / "venv"
    venv.EnvBuilder(with_pip=False).create(env_dir)
    py = env_dir / "bin" / "python"
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                                "['purelib'])"], capture_output=True, text=True,
                               check=True).stdout.strip())
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target",
                    str(site), str(wheel)], check=True)
    import numpy

    (site / "zz_test_dependencies.pth").write_text(str(Path(numpy.__file__).resolve()
                                                       .parents[1]) + "\n")
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "VIRTUAL_ENV", "HYDSIZE_COMPILE")}
    env.update(NUMBA_CACHE_DIR=str(tmp / "numba"), XDG_CACHE_HOME=str(tmp / "xdg"),
               HYDSIZE_CACHE_DIR=str(tmp / "hydsize"))
    return py, env


def _can_compile() -> bool:
    """A C compiler on PATH and the Python headers installed (what numba.pycc needs)."""
    import sysconfig

    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    headers = Path(sysconfig.get_paths()["include"]) / "Python.h"
    return bool(compiler) and headers.exists()


@pytest.mark.slow
def test_wheel_carries_the_compiled_simulator(tmp_path: Path) -> None:
    wheel = _wheel(tmp_path / "dist")
    names = zipfile.ZipFile(wheel).namelist()
    compiled = [n for n in names if n.startswith("hydsize/_compiled/")]
    if any(n.endswith("unavailable.txt") for n in compiled):
        why = zipfile.ZipFile(wheel).read("hydsize/_compiled/unavailable.txt").decode()
        if _can_compile():  # a compiler and the headers are here: the build hook must work
            raise AssertionError(f"the build could not compile the simulator: {why}")
        pytest.skip(f"this machine cannot compile the simulator ({why.strip()})")
    assert "-none-any" not in wheel.name  # an extension module: a platform wheel
    (module,) = compiled
    assert Path(module).name == Path(runtime.module_file("x")).name  # these sources, this NumPy
    py, env = _install(wheel, tmp_path)
    r = subprocess.run([str(py), "-c", _FIRST_RUN], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["aot", "package", "False"]
    assert "compil" not in r.stderr  # nothing compiled at the first run


def _clean_copy(dest: Path) -> Path:
    """The tracked files of the checkout, without the module an editable install compiled
    into ``src/hydsize/_compiled/`` (the build would reuse it instead of compiling)."""
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                           check=True).stdout.decode().split("\0")
    for name in filter(None, files):
        if (ROOT / name).is_file():
            target = dest / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target)
    return dest


@pytest.mark.slow
def test_a_failed_compile_never_fails_the_build(tmp_path: Path) -> None:
    if not (ROOT / ".git").exists():
        pytest.skip("needs the git checkout to copy its tracked files")
    wheel = _wheel(tmp_path / "dist", _clean_copy(tmp_path / "src"), CC="/bin/false")
    assert wheel.name.endswith("-py3-none-any.whl")
    with zipfile.ZipFile(wheel) as z:
        compiled = [n for n in z.namelist() if n.startswith("hydsize/_compiled/")]
        assert compiled == ["hydsize/_compiled/unavailable.txt"]
        assert z.read(compiled[0]).decode().strip()  # the reason
    py, env = _install(wheel, tmp_path)
    env.update(CC="/bin/false")  # nor can the first run: it says both, then runs on the JIT
    r = subprocess.run([str(py), "-c", _FIRST_RUN], capture_output=True, text=True, env=env,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["jit", "jit", "True"]
    assert r.stderr.count("could not be compiled when hydsize was installed") == 1
    assert r.stderr.count("could not be compiled ahead of time") == 1
