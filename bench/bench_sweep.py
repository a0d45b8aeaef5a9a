"""Benchmark of `hydsize sweep` (issue 9 speed requirement); prints figures, asserts nothing.

1 000 runs of the 10 s step train of thesis-as-built, bulk modulus, servo-valve leakage and
load varied (Latin hypercube), on the local process pool (2 workers) and on a local Dask
cluster (2 worker processes, 1 thread each, on the loopback).  Targets on the idle 2-core
reference machine (issue 23 item 3): ≤ 15 s wall for the process pool, start-up, the workers'
load of the compiled model, summary and plots included (the command run as a fresh process);
Dask within 1.5× of it.

Where the time goes: the fixed cost (a 2-run sweep: start-up, workers loading the model,
summary, plots), the solver and simulate's own work per run (measured in this process), and
the whole sweep's processor time over every process it starts (``perf stat -e task-clock``,
which follows the workers; where perf is missing, wall times only).  On a shared machine the
wall time depends on the other load; the CPU figures much less, and give an estimate of the
idle machine's wall time: the fixed part's CPU (mostly serial) plus the runs' CPU shared by
the workers.  Run:  python bench/bench_sweep.py [RUNS [REPEAT]]
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import cache_bytecode, cpu_name  # bench/_machine.py (scripts run from bench/)

SPEC = """
[sweep]
method = "lhs"
samples = {runs}
seed = 1
scenario = "step"

[vary]
"simulation.fluid.bulk_modulus" = {{low = "1.0 GPa", high = "1.6 GPa"}}
"simulation.servo_valve.internal_leakage_coefficient" = {{factor = [0.5, 3.0]}}
"simulation.load.external_force" = {{nominal = "6880 N", tolerance = "20 %"}}
"""




def _perf() -> list[str] | None:
    """``perf stat`` counting task-clock over the command and every process it starts, or
    None where perf is missing or not allowed to count."""
    perf = shutil.which("perf")
    if perf is None:
        return None
    probe = subprocess.run([perf, "stat", "-x,", "-e", "task-clock", "true"],
                           capture_output=True, text=True, check=False)
    return [perf, "stat", "-x,", "-e", "task-clock"] if probe.returncode == 0 else None


_PERF = _perf()


def _sweep(spec: Path, out: Path, *extra: str) -> tuple[float, dict, float | None]:
    """Run the command as a fresh process (start-up included): (wall [s], its --json, CPU of
    the command and its workers [s] or None)."""
    hydsize = Path(sys.executable).with_name("hydsize")
    cmd = [str(hydsize), "sweep", "--example", "thesis-as-built", str(spec), "--out", str(out),
           "--json", *extra]
    counts = out.with_name(out.name + ".perf")
    if _PERF is not None:
        cmd = [*_PERF, "-o", str(counts), "--", *cmd]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    if proc.returncode not in (0, 1):
        raise SystemExit(f"sweep failed ({proc.returncode}): {proc.stderr}")
    cpu = None
    if _PERF is not None:
        for line in counts.read_text(encoding="utf-8").splitlines():
            fields = line.split(",")
            if len(fields) > 2 and fields[2].startswith("task-clock"):
                cpu = float(fields[0]) / 1e3  # msec
    return wall, json.loads(proc.stdout), cpu


def _solver_time(out: Path) -> tuple[float, int]:
    import csv

    with open(out / "runs.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    return sum(float(r["wall_time [s]"]) for r in rows), len(rows)


def _report(label: str, wall: float, out: Path, workers: int, cpu: float | None = None,
            fixed_cpu: float | None = None) -> None:
    solver, n = _solver_time(out)
    overhead = (wall * workers - solver) / n
    print(f"{label}: {n} runs in {wall:.1f} s wall (start-up included) = {n / wall:.1f} runs/s; "
          f"mean solver time {1e3 * solver / n:.1f} ms/run (wall); per-run overhead beyond the "
          f"solver {1e3 * overhead:.1f} ms·worker (wall: equilibrium, signals, metrics, "
          f"transport, start-up, plots)")
    if cpu is not None and fixed_cpu is not None:
        per_run = (cpu - fixed_cpu) / max(1, n - 2)
        print(f"  CPU over every process: {cpu:.1f} s; beyond the fixed cost "
              f"{1e3 * per_run:.1f} ms/run; idle-machine estimate {fixed_cpu:.1f} s + "
              f"{n} × {1e3 * per_run:.1f} ms / {workers} = "
              f"{fixed_cpu + n * per_run / workers:.1f} s wall")


def _simulate_costs(n: int = 20) -> tuple[float, float, float]:
    """(solver CPU, simulate CPU, simulate's wall beyond the solver) [s/run], medians over
    ``n`` runs in this process: simulate's own work is the equilibrium search, signals and
    metrics; the batch layer's overhead is what comes on top."""
    from hydsize.simulation import VerificationLimits, simulate, step_train
    from hydsize.simulation import thesis_as_built_parameters as as_built

    p, sc, lim = as_built(), step_train(0.05), VerificationLimits.thesis()
    simulate(p, sc, limits=lim)
    solver, total, extra = [], [], []
    for _ in range(n):
        t0 = time.perf_counter()
        c0 = time.process_time()
        r = simulate(p, sc, limits=lim)
        total.append(time.process_time() - c0)
        extra.append(time.perf_counter() - t0 - r.solver.wall_time)
        solver.append(r.solver.cpu_time)
    return statistics.median(solver), statistics.median(total), statistics.median(extra)


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    repeat = int(sys.argv[2]) if len(sys.argv) > 2 else 2
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()}; "
          f"load average {os.getloadavg()[0]:.1f} (other processes share these cores)")
    try:
        from distributed import LocalCluster
    except ImportError:
        LocalCluster = None  # noqa: N806
        print("dask: not installed (pip install 'hydsize[dask]'); process pool only")
    solver_cpu, simulate_cpu, extra = _simulate_costs()
    print(f"one process, median of 20 runs of the 10 s step: solver {1e3 * solver_cpu:.1f} ms "
          f"CPU, simulate() {1e3 * simulate_cpu:.1f} ms CPU; simulate's own work beyond the "
          f"solver {1e3 * extra:.1f} ms/run wall")
    if _PERF is None:
        print("perf: not available; wall times only")
    ratios = []
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        spec = d / "bench.toml"
        spec.write_text(SPEC.format(runs=runs), encoding="utf-8")
        tiny = d / "tiny.toml"
        tiny.write_text(SPEC.format(runs=2), encoding="utf-8")
        fixed, _, fixed_cpu = _sweep(tiny, d / "tiny", "--jobs", "2")
        cpu_note = f", {fixed_cpu:.1f} s CPU" if fixed_cpu is not None else ""
        print(f"fixed cost (a 2-run sweep: start-up, workers loading the model, summary, "
              f"plots): {fixed:.1f} s wall{cpu_note}")
        # pool and Dask alternate, so that both see the same background load
        for k in range(repeat):
            wall, summary, cpu = _sweep(spec, d / f"pool{k}", "--jobs", "2")
            _report("process pool, 2 workers", wall, d / f"pool{k}", 2, cpu, fixed_cpu)
            if LocalCluster is None:
                continue
            t0 = time.perf_counter()
            with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                              host="127.0.0.1", dashboard_address="127.0.0.1:0") as cluster:
                t_cluster = time.perf_counter() - t0
                wall_d, _, _ = _sweep(spec, d / f"dask{k}", "--scheduler",
                                      cluster.scheduler_address)
            _report("local Dask cluster, 2 workers", wall_d, d / f"dask{k}", 2)
            ratios.append(wall_d / wall)
            print(f"  cluster start-up (not in the sweep's wall) {t_cluster:.1f} s; "
                  f"Dask / process pool = {wall_d / wall:.2f}×")
        print(f"pass rate {summary['pass_rate']:.3f}; load average at the end "
              f"{os.getloadavg()[0]:.1f}")
        if ratios:
            print(f"Dask / process pool, each pair: {', '.join(f'{r:.2f}×' for r in ratios)}")


if __name__ == "__main__":
    cache_bytecode()
    main()
