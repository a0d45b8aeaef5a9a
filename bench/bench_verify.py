"""Benchmark of ``hydsize size --verify`` (issues 10, 18 item 4, 23 item 4); prints figures,
asserts nothing.

1. **Whole command, warm**: ``hydsize size --example NAME --verify --json`` in a fresh
   process for the thesis (bundled catalogues: its reservoir designed to specification; and
   with the illustrative user catalogue, docs/examples/illustrative-reservoir-catalog.toml,
   NOT A REAL PART) and every bundled application example: the search's counts at each stage
   (docs/verify.md §3), the simulations, the wall time (median of ``--runs``, default jobs)
   and the CPU time of one more run with ``--jobs 1`` (every simulation in the process, so
   that the child's CPU time counts them all; the worker processes of a parallel run are
   not the command's children).  Target on the 2-core reference machine: ≤ 30 s warm each.
2. **Growth table**: the thesis's search, in process on one core (``jobs=1``: CPU time is
   the measure), with catalogues of increasing size — each role's bundled parts cut to the
   first ⌈f·n⌉ (f = 1/4, 1/2, 3/4, 1; the parts the whole catalogue's search chooses kept):
   parts, combinations, evaluated, simulated designs, simulations, CPU seconds.  The cost
   should follow the designs simulated, not the product of the catalogues' sizes.

Timings on a loaded machine are not figures; the integrator re-runs this idle.  Run:

    python bench/bench_verify.py [--runs 3] [--skip-growth] [--skip-commands]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

from _machine import cache_bytecode, cpu_name  # bench/_machine.py (scripts run from bench/)

ROOT = Path(__file__).resolve().parents[1]
CATALOG = ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml"
#: (label, example, extra arguments) of the whole-command runs.
COMMANDS = (
    ("thesis", "thesis", ()),
    ("thesis + illustrative reservoir", "thesis", ("--catalog", str(CATALOG))),
    ("spoiler", "spoiler", ()),
    ("light-jet-aileron", "light-jet-aileron", ()),
    ("uav-rudder", "uav-rudder", ()),
    ("nose-wheel-steering", "nose-wheel-steering", ()),
)
STAGES = ("combinations", "evaluated", "pruned_static", "near", "bounded", "simulated",
          "circuits", "shared", "dominated", "not_reached")


def cli_run(example: str, extra: tuple[str, ...] = ()) -> tuple[float, float, int, dict]:
    """The command a user types, in a fresh process: (wall [s], child CPU [s], exit, JSON)."""
    exe = Path(sys.executable).with_name("hydsize")
    cmd = [str(exe), "size", "--example", example, "--verify", "--json", *extra]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if out.returncode not in (0, 1):
        raise SystemExit(out.stderr)
    return wall, cpu, out.returncode, json.loads(out.stdout)


def commands(runs: int) -> None:
    print("1. whole command, warm (numba cache compiled; wall median of "
          f"{runs} with the default jobs; CPU of one run with --jobs 1)")
    for label, example, extra in COMMANDS:
        cli_run(example, extra)  # warm: numba cache, forkserver
        walls, cpus = [], []
        doc: dict = {}
        rc = 0
        for _ in range(runs):
            wall, _cpu, rc, doc = cli_run(example, extra)
            walls.append(wall)
        cpus.append(cli_run(example, (*extra, "--jobs", "1"))[1])
        v = doc["verification"]
        c = v.get("counts", {})
        best = v["designs"][0] if v["designs"] else None
        print(f"  {label}: exit {rc}, {len(v['designs'])} verified; wall median "
              f"{statistics.median(walls):.2f} s (min {min(walls):.2f}, max {max(walls):.2f}), "
              f"CPU (--jobs 1) {cpus[0]:.2f} s; {v['simulations']} simulations")
        print("    " + ", ".join(f"{k} {c.get(k, 0)}" for k in STAGES))
        if best is not None:
            print(f"    best: {', '.join(best['parts'].values())}; K_P "
                  f"{best['controller']['proportional_gain']:.4g} V/m, settling "
                  f"{best['metrics']['step']['settling_time']['value']:.3g} s")


def _subset(fraction: float, keep: set[str]):  # type: ignore[no-untyped-def]
    from hydsize.catalog import load_catalog
    from hydsize.requirements import ROLES

    full = load_catalog()
    cat = load_catalog()
    for role in ROLES:
        parts = sorted(full.parts(role), key=lambda p: p.id)
        n = max(1, math.ceil(fraction * len(parts)))
        kept = {p.id for p in parts[:n]} | (keep & {p.id for p in parts})
        for p in parts:
            if p.id not in kept:
                del cat._parts[p.id]
    return cat


def growth() -> None:
    import hydsize
    from hydsize.search.verify import verify_designs

    req = hydsize.example("thesis").values
    print("2. growth: the thesis's search in process, jobs=1 (CPU time), bundled catalogues "
          "cut per role to the first ⌈f·n⌉ parts")
    print(f"  {'f':>5} {'parts':>6} {'combinations':>13} {'evaluated':>10} {'simulated':>10} "
          f"{'simulations':>12} {'CPU s':>8}")
    whole = verify_designs(req, _subset(1.0, set()), jobs=1)
    # the best design's parts (a cylinder by its family) stay in every cut
    keep = ({p.family or p.id for p in whole.best.candidate.parts.values()}
            if whole.best is not None else set())
    for f in (0.25, 0.5, 0.75, 1.0):
        cat = _subset(f, keep)
        t0 = time.process_time()
        res = verify_designs(req, cat, jobs=1)
        cpu = time.process_time() - t0
        c = res.counts
        print(f"  {f:5.2f} {sum(1 for _ in cat):6d} {c.get('combinations', 0):13d} "
              f"{c.get('evaluated', 0):10d} {c.get('simulated', 0):10d} {res.simulations:12d} "
              f"{cpu:8.2f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--skip-growth", action="store_true")
    ap.add_argument("--skip-commands", action="store_true")
    args = ap.parse_args()
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
          f"load average {os.getloadavg()[0]:.2f}")
    if not args.skip_commands:
        commands(args.runs)
    if not args.skip_growth:
        growth()


if __name__ == "__main__":
    cache_bytecode()
    main()
