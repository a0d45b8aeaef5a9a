"""Benchmark of the simulator (issue 4 speed requirement); prints figures, asserts nothing.

Targets on the 2-core reference machine: the 10 s step scenario of thesis-as-built in ≤ 1 s
wall (excluding the one-time JIT compile, reported separately) and the whole 300 s aileron
profile in ≤ 20 s.  Run:  python bench/bench_simulate.py
"""

from __future__ import annotations

import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

from _machine import cpu_name  # bench/_machine.py (scripts run from bench/)

_COLD = (
    "import time; t0 = time.perf_counter();"
    "from hydsize.simulation import simulate, step_train, thesis_as_built_parameters;"
    "simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.05);"
    "print(time.perf_counter() - t0)"
)


def cold_compile_time() -> float:
    """Import + first call in a fresh process with an empty cache [s]: the one-time compile
    (the ahead-of-time module, or numba's JIT where no C compiler is found)."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run([sys.executable, "-c", _COLD], env=env, capture_output=True,
                             text=True, check=True).stdout
    return float(out.strip().splitlines()[-1])


def main() -> None:
    print(f"cold compile (fresh process, empty cache; import + first call): "
          f"{cold_compile_time():.1f} s")
    t0 = time.perf_counter()
    from hydsize.simulation import (
        VerificationLimits,
        aileron,
        simulate,
        step_train,
        thesis_as_built_parameters,
    )
    t_import = time.perf_counter() - t0
    p = thesis_as_built_parameters()
    lim = VerificationLimits.thesis()
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()}")
    print(f"import in this process (compiled model cached): {t_import:.2f} s")

    t0 = time.perf_counter()
    simulate(p, step_train(0.05), duration=0.05, limits=lim)
    from hydsize.simulation import runtime

    print(f"first call (module or cache load + 0.05 s run): {time.perf_counter() - t0:.2f} s; "
          f"compiled model: {runtime.mode()} from {runtime.origin()}")

    from hydsize.simulation.parameters import with_fluid

    # MIL-PRF-5606 at -40 °C through a 1 m suction line: the series port + line solve
    cold = with_fluid(p, "MIL-PRF-5606", 233.15).replace(lines={"suction_line_length": 1.0})
    cases = [("step 10 s, equilibrium", step_train(0.05), "equilibrium", 1.0, p),
             ("step 10 s, startup", step_train(0.05), "startup", 1.0, p),
             ("aileron window 10 s", aileron(0.05, "window"), "equilibrium", 1.0, p),
             ("aileron full 300 s", aileron(0.05, "full"), "equilibrium", 20.0, p),
             ("step 10 s, -40 °C + line", step_train(0.05), "equilibrium", 1.0, cold)]
    from hydsize.simulation.scenarios import bundled_scenario  # failure scenarios (events)

    cases += [(f"{n} (events)", bundled_scenario(n, 0.05), "equilibrium", 1.0, p)
              for n in ("pump-failure", "filter-clogging", "worn-valve")]
    for name, sc, init, budget, p in cases:
        walls, totals = [], []
        r = None
        for _ in range(3):
            t0 = time.perf_counter()
            r = simulate(p, sc, initial=init, limits=lim)
            totals.append(time.perf_counter() - t0)
            walls.append(r.solver.wall_time)
        s = r.solver
        print(f"{name:26s} simulate() wall {statistics.median(totals):.3f} s "
              f"(solver {statistics.median(walls):.3f} s; budget {budget:g} s) "
              f"steps {s.nsteps} rejected {s.nrejected} nfev {s.nfev} njev {s.njev} "
              f"rtol {s.rtol:g} atol {s.atol:g}; settling {r.metrics['settling_time'].value}")


if __name__ == "__main__":
    main()
