"""Start-up benchmark of the command line (issues 11 and 23); prints figures, asserts nothing.

Whole process, warm (caches filled: the compiled model, Python's bytecode), median of
several runs, on this machine:

* ``hydsize --help`` (target ≤ 0.2 s)
* ``hydsize size --example thesis`` (target ≤ 0.5 s)
* ``hydsize simulate --example thesis-as-built`` (the 10 s step; target ≤ 0.35 s, issue 23)

and, for reference, ``python -c pass``, ``import hydsize``, ``check``, the solver's own
``wall_time``, a sweep of ten runs in one process (the start-up is paid once) and the
one-time compile of a first run without an install-time module (``HYDSIZE_COMPILE=cache``,
fresh cache; bench/bench_firstrun.py measures the real first run after an install).

Side by side with HopsanCLI when it is built (environment variable ``HOPSANCLI``: its
executable; ``HOPSAN_LIB``: the default component library, default
``<build>/componentLibraries/defaultLibrary/libdefaultcomponentlibrary.so``;
``HOPSAN_MODEL``: default ``shared/data/hopsan/bootstrap_servo.hmf`` beside the repository):
the hand-written model of the same circuit, 10 s at a 1e-4 s step, three logged variables
(cylinder position, reservoir and system pressures), and the ratio.

Wall and CPU (user + system) times are both printed with the load average: on a shared
machine the wall time includes waiting for a core, the CPU time does not.
Run: ``python bench/bench_startup.py [--runs N] [--no-cold]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import cache_bytecode, cpu_name  # bench/_machine.py (scripts run from bench/)

TARGETS = {"hydsize --help": 0.2, "hydsize size --example thesis": 0.5,
           "hydsize simulate --example thesis-as-built": 0.35}
#: the variables HopsanCLI logs (its README's names): position, p_T, p_S
HOPSAN_LOGGED = ("External_load#P1#Position,Bootstrap_reservoir#P1#Pressure,"
                 "Servo_valve#PP#Pressure")


def _hydsize() -> list[str]:
    exe = Path(sys.executable).with_name("hydsize")
    return [str(exe)] if exe.exists() else [sys.executable, "-m", "hydsize.cli"]




def _hopsan() -> tuple[list[str] | None, str]:
    """The HopsanCLI command of the side-by-side run, or None and why not."""
    exe = os.environ.get("HOPSANCLI")
    if not exe:
        return None, "HOPSANCLI not set (the path of a built hopsancli)"
    exe_path = Path(exe)
    lib = Path(os.environ.get("HOPSAN_LIB") or exe_path.resolve().parents[1] / "componentLibraries"
               / "defaultLibrary" / "libdefaultcomponentlibrary.so")
    here = Path(__file__).resolve()
    models = [Path(os.environ["HOPSAN_MODEL"])] if os.environ.get("HOPSAN_MODEL") else [
        p / "shared" / "data" / "hopsan" / "bootstrap_servo.hmf" for p in here.parents[1:4]]
    model = next((m for m in models if m.is_file()), None)
    missing = [str(p) for p, ok in ((exe_path, exe_path.is_file()), (lib, lib.is_file()))
               if not ok]
    if model is None:
        missing.append(" or ".join(map(str, models)))
    if missing:
        return None, f"not found: {', '.join(missing)}"
    out = Path(tempfile.mkdtemp(prefix="hydsize-bench-hopsan-")) / "out.csv"
    return [str(exe_path), "-e", str(lib), "-m", str(model), "-s", "0,1e-4,10", "-l", "10001",
            "--logonly", HOPSAN_LOGGED, "--resultsFullCSV", str(out), "--silent"], ""


def _memory() -> str:
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                return f"{int(line.split()[1]) / 2**20:.0f} GiB"
    except OSError:
        pass
    return "?"


def timed(cmd: list[str], runs: int) -> tuple[list[float], list[float]]:
    """Wall and CPU (user + system) times [s] of ``runs`` whole-process runs of ``cmd``.

    On a shared machine the wall time includes waiting for a core; the CPU time does not.
    """
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        walls.append(time.perf_counter() - t0)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return walls, cpus


def _row(name: str, walls: list[float], cpus: list[float]) -> str:
    med = statistics.median(walls)
    target = TARGETS.get(name)
    verdict = "" if target is None else (f"  target ≤ {target:g} s: "
                                         + ("met" if med <= target else "NOT met"))
    return (f"{name:<44} wall median {med:5.2f} s (min {min(walls):.2f}, max "
            f"{max(walls):.2f}); CPU median {statistics.median(cpus):.2f} s{verdict}")


#: ten simulations of the 10 s step in one process: the start-up is paid once
_SWEEP = """
import time
t0 = time.perf_counter()
import hydsize
design = hydsize.size(hydsize.example("thesis-as-built"))
design.simulate("step")
t1 = time.perf_counter()
for _ in range(9):
    design.simulate("step")
t2 = time.perf_counter()
print(t2 - t0, t1 - t0, (t2 - t1) / 9)
"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--no-cold", action="store_true", help="skip the first-run compile")
    args = ap.parse_args()
    hyd = _hydsize()
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, {_memory()}, Python "
          f"{platform.python_version()}, {platform.system()}")
    # warm every cache once: numba's compiled model, pint's definitions, bytecode
    subprocess.run([*hyd, "simulate", "--example", "thesis-as-built"],
                   capture_output=True, check=False)
    rows = [
        ("python -c pass", [sys.executable, "-c", "pass"]),
        ("python -c 'import hydsize'", [sys.executable, "-c", "import hydsize"]),
        ("hydsize --help", [*hyd, "--help"]),
        ("hydsize size --example thesis", [*hyd, "size", "--example", "thesis"]),
        ("hydsize check --example thesis", [*hyd, "check", "--example", "thesis"]),
        ("hydsize simulate --example thesis-as-built",
         [*hyd, "simulate", "--example", "thesis-as-built"]),
    ]
    print(f"{args.runs} runs each; load average before: {os.getloadavg()[0]:.1f}")
    medians = {}
    for name, cmd in rows:
        walls, cpus = timed(cmd, args.runs)
        medians[name] = (statistics.median(walls), statistics.median(cpus))
        print(_row(name, walls, cpus), flush=True)
    hopsan, why = _hopsan()
    if hopsan is None:
        print(f"HopsanCLI side by side: skipped ({why})")
    else:
        walls, cpus = timed(hopsan, args.runs)
        print(_row("HopsanCLI (same circuit, 1e-4 s, 3 logged)", walls, cpus))
        wall, cpu = medians["hydsize simulate --example thesis-as-built"]
        print(f"{'  ratio hydsize simulate / HopsanCLI':<44} wall "
              f"{wall / statistics.median(walls):.2f}, CPU {cpu / statistics.median(cpus):.2f}")
    out = subprocess.run([*hyd, "simulate", "--example", "thesis-as-built", "--json"],
                         capture_output=True, text=True, check=False).stdout
    solver = json.loads(out)["solver"]
    print(f"{'  simulate: the solver alone (wall_time)':<44} {solver['wall_time']:.3f} s; "
          f"loading the compiled model (compile_time) {solver.get('compile_time', float('nan')):.3f} s")
    sweep = subprocess.run([sys.executable, "-c", _SWEEP], capture_output=True, text=True,
                           check=False).stdout.split()
    if len(sweep) == 3:
        print(f"{'sweep: 10 step runs in one process (API)':<44} whole {float(sweep[0]):5.2f} s;"
              f" start-up + first run {float(sweep[1]):.2f} s, then "
              f"{float(sweep[2]):.3f} s per run")
    if not args.no_cold:
        cache = tempfile.mkdtemp(prefix="hydsize-bench-numba-")
        try:
            env = dict(os.environ, NUMBA_CACHE_DIR=cache, HYDSIZE_COMPILE="cache")
            t0 = time.perf_counter()
            run = subprocess.run([*hyd, "simulate", "--example", "thesis-as-built", "--json"],
                                 capture_output=True, text=True, env=env, check=False)
            whole = time.perf_counter() - t0
            cold = json.loads(run.stdout)["solver"]
            print(f"{'first simulate, no install-time module':<44} whole {whole:5.2f} s; "
                  f"compile_time {cold.get('compile_time', float('nan')):.2f} s, solver {cold['wall_time']:.3f} s")
        finally:
            shutil.rmtree(cache, ignore_errors=True)
    print(f"load average after: {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    cache_bytecode()
    main()
