"""First run after install (issue 23 item 1); prints figures, asserts nothing.

In a fresh virtual environment, from a copy of this checkout (its tracked and untracked,
not ignored files: nothing built is carried over):

* ``pip install --no-deps -e .`` without (``HYDSIZE_BUILD_AOT=0``) and with the install-time
  compile of the simulator (hatch_build.py): how much slower the install gets;
* the first ``hydsize simulate --example thesis-as-built`` (the 10 s step) with every cache
  empty (numba's, pint's, ``~/.cache``; Python's bytecode is written then, as after any
  install), then a second run (target: first run ≤ 5 s whole, or no compile at all);
* for comparison, the first run when the install-time module is not used
  (``HYDSIZE_COMPILE=cache``: it compiles into the cache folder, as after a failed install-time
  compile) and with the JIT (``HYDSIZE_COMPILE=jit``).

hydsize's dependencies come from this environment (a path entry in the new one, as
tests/test_wheel.py does), so nothing is downloaded but what pip's isolated build environment
needs (hatchling, and numba, NumPy and setuptools for the compile; from pip's cache when it
has them).  ``--full`` installs the dependencies into the new environment too (network).
Wall and CPU (user + system, children included) times are printed with the load average: on
a shared machine the wall time includes waiting for a core.

Run: ``python bench/bench_firstrun.py [--full] [--keep]``.
"""

from __future__ import annotations

import argparse
import os
import platform
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import cache_bytecode, cpu_name  # bench/_machine.py (scripts run from bench/)

ROOT = Path(__file__).resolve().parents[1]
TARGET_FIRST_RUN = 5.0
SIMULATE = ["simulate", "--example", "thesis-as-built"]


def timed(cmd: list[str], env: dict[str, str], cwd: Path | None = None
          ) -> tuple[float, float, subprocess.CompletedProcess[str]]:
    """(wall [s], CPU user + system of the process and its children [s], the result)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    r = subprocess.run(cmd, env=env, cwd=cwd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return wall, cpu, r


def copy_checkout(dest: Path) -> None:
    """The checkout's files that git does not ignore (no .venv, no built module)."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT,
                           capture_output=True, text=True, check=True).stdout.split("\0")
    for rel in filter(None, files):
        src = ROOT / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)


def fresh_caches(base: Path, name: str) -> dict[str, str]:
    """Environment variables pointing every cache hydsize uses at a new empty folder."""
    folder = base / name
    folder.mkdir()
    return {"NUMBA_CACHE_DIR": str(folder / "numba"), "XDG_CACHE_HOME": str(folder / "xdg"),
            "HYDSIZE_CACHE_DIR": str(folder / "hydsize")}


def line(name: str, wall: float, cpu: float, note: str = "") -> None:
    print(f"{name:<58} wall {wall:6.2f} s, CPU {cpu:6.2f} s{note}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--full", action="store_true",
                    help="install the dependencies into the new environment too (network)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    args = ap.parse_args()
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()},"
          f" {platform.system()}; load average before: {os.getloadavg()[0]:.1f}")
    tmp = Path(tempfile.mkdtemp(prefix="hydsize-firstrun-"))
    try:
        project = tmp / "project"
        copy_checkout(project)
        env_dir = tmp / "venv"
        subprocess.run([sys.executable, "-m", "venv", str(env_dir)], check=True)
        py = env_dir / "bin" / "python"
        base_env = {k: v for k, v in os.environ.items()
                    if k not in ("PYTHONPATH", "VIRTUAL_ENV", "HYDSIZE_COMPILE",
                                 "HYDSIZE_BUILD_AOT")}
        if args.full:
            wall, cpu, r = timed([str(py), "-m", "pip", "install", "-q", "-e", str(project)],
                                 dict(base_env, HYDSIZE_BUILD_AOT="0"))
            assert r.returncode == 0, r.stderr
            line("pip install -e . (dependencies, no compile)", wall, cpu)
        else:
            site = Path(subprocess.run(
                [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                capture_output=True, text=True, check=True).stdout.strip())
            import numpy

            (site / "zz_bench_dependencies.pth").write_text(
                str(Path(numpy.__file__).resolve().parents[1]) + "\n")
        install = [str(py), "-m", "pip", "install", "-q", "--no-deps", "--force-reinstall",
                   "-e", str(project)]
        wall0, cpu0, r = timed(install, dict(base_env, HYDSIZE_BUILD_AOT="0"))
        assert r.returncode == 0, r.stderr
        line("pip install --no-deps -e . (HYDSIZE_BUILD_AOT=0)", wall0, cpu0)
        wall1, cpu1, r = timed(install, base_env)
        assert r.returncode == 0, r.stderr
        line("pip install --no-deps -e . (compiles the simulator)", wall1, cpu1,
             f"; slower by {wall1 - wall0:.1f} s wall, {cpu1 - cpu0:.1f} s CPU")
        built = sorted(p.name for p in (project / "src" / "hydsize" / "_compiled").glob("*"))
        print(f"  hydsize/_compiled: {', '.join(built) or 'empty'}")
        hyd = [str(env_dir / "bin" / "hydsize")]
        for label, extra in (("", {}), (" (HYDSIZE_COMPILE=cache)", {"HYDSIZE_COMPILE": "cache"}),
                             (" (HYDSIZE_COMPILE=jit)", {"HYDSIZE_COMPILE": "jit"})):
            env = dict(base_env, **fresh_caches(tmp, f"cache{len(label)}"), **extra)
            wall, cpu, r = timed([*hyd, *SIMULATE], env, cwd=tmp)
            assert r.returncode in (0, 1), r.stderr
            compiled = "compil" in r.stderr
            verdict = ""
            if not label:
                verdict = (f"; target ≤ {TARGET_FIRST_RUN:g} s whole: "
                           + ("met" if wall <= TARGET_FIRST_RUN else "NOT met"))
            line(f"first simulate, empty caches{label}", wall, cpu,
                 f"; {'compiled' if compiled else 'no compile'}{verdict}")
            wall, cpu, r = timed([*hyd, *SIMULATE], env, cwd=tmp)
            line(f"  second simulate{label}", wall, cpu)
        print(f"load average after: {os.getloadavg()[0]:.1f}")
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    cache_bytecode()
    main()
