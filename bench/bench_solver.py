"""Per-run cost of the solver (issue 23 item 2); prints figures, asserts nothing.

For every bundled scenario and the model variants of the convergence study
(docs/simulation.md §5), at the default tolerance: accepted and rejected steps, right-hand-side
evaluations (nfev), Jacobians (njev), LU factorisations, the solver's CPU time and the whole
simulate() call's CPU time (process CPU time, minimum of REPEAT runs: the machine is shared,
wall time is noisy; CPU time is much less so).  ``--case NAME`` runs one case only (e.g. under
``valgrind --tool=callgrind`` for an instruction count).

Run:  python bench/bench_solver.py [REPEAT] [--case NAME]
"""

from __future__ import annotations

import os
import platform
import sys
import time

from _machine import cpu_name  # bench/_machine.py (scripts run from bench/)


def cases() -> dict[str, tuple]:
    """name → (parameters, scenario, initial); the convergence study's cases and the full
    aileron profile."""
    from hydsize.simulation import aileron, step_train, thesis_as_built_parameters
    from hydsize.simulation.parameters import with_fluid
    from hydsize.simulation.scenarios import bundled_scenario

    p = thesis_as_built_parameters()
    cold = with_fluid(p, "MIL-PRF-5606", 233.15).replace(lines={"suction_line_length": 1.0})
    comp = p.replace(pump={"control": "pressure-compensated", "compensator_setting": 75e5},
                     relief_valve={"cracking_pressure": 82.5e5})
    out = {"step, equilibrium": (p, step_train(0.05), "equilibrium"),
           "step, startup": (p, step_train(0.05), "startup"),
           "aileron window": (p, aileron(0.05, "window"), "equilibrium"),
           "aileron full 300 s": (p, aileron(0.05, "full"), "equilibrium"),
           "-40 °C + suction line": (cold, step_train(0.05), "equilibrium"),
           "compensated pump": (comp, step_train(0.05), "startup")}
    for n in ("pump-failure", "filter-clogging", "worn-valve"):
        out[n] = (p, bundled_scenario(n, 0.05), "equilibrium")
    return out


def measure(p, sc, init, repeat: int) -> tuple:
    """(SolverInfo, solver CPU [s], simulate() CPU [s]), minima over ``repeat`` runs."""
    from hydsize.simulation import VerificationLimits, simulate

    lim = VerificationLimits.thesis()
    r = simulate(p, sc, initial=init, limits=lim)  # warm: the compiled model loaded
    cpu, total = [], []
    for _ in range(repeat):
        t0 = time.process_time()
        r = simulate(p, sc, initial=init, limits=lim)
        total.append(time.process_time() - t0)
        cpu.append(r.solver.cpu_time)
    return r.solver, min(cpu), min(total)


def main() -> None:
    args = sys.argv[1:]
    only = None
    if "--case" in args:
        i = args.index("--case")
        only = args[i + 1]
        del args[i:i + 2]
    repeat = int(args[0]) if args else 5
    from hydsize.simulation import runtime, simulate, step_train, thesis_as_built_parameters

    simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.05)
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, Python {platform.python_version()}; "
          f"load average {os.getloadavg()[0]:.1f}; compiled model: {runtime.mode()} from "
          f"{runtime.origin()}; CPU times: minimum of {repeat}")
    print(f"{'case':24s} {'steps':>7s} {'rejected':>8s} {'nfev':>8s} {'njev':>6s} "
          f"{'LU':>6s} {'dense':>5s} {'nfev/step':>9s} {'solver CPU':>10s} {'simulate CPU':>12s}")
    for name, (p, sc, init) in cases().items():
        if only is not None and name != only:
            continue
        s, cpu, total = measure(p, sc, init, repeat)
        print(f"{name:24s} {s.nsteps:7d} {s.nrejected:8d} {s.nfev:8d} {s.njev:6d} {s.nlu:6d} "
              f"{s.nlu_dense:5d} "
              f"{s.nfev / s.nsteps:9.1f} {1e3 * cpu:8.1f} ms {1e3 * total:10.1f} ms")


if __name__ == "__main__":
    main()
