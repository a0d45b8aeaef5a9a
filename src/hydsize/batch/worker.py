"""What runs inside a worker process: one chunk of runs, each turned into a result row.

The compiled model is loaded once per process (numba's on-disk cache, then one short warm-up
simulation) by :func:`warm_up`, not once per run.  Nothing here raises for a bad run: every
run gives a :class:`RunResult`, failed ones with their status and message.
"""

from __future__ import annotations

import signal
import time
from collections.abc import Sequence

from hydsize.batch.runs import BAD_INPUT, ERROR, OK, SOLVER_FAILURE, Run, RunResult, failed_result
from hydsize.errors import HydsizeError, SimulationError

_probe: tuple[dict[str, str], tuple[str, ...]] | None = None


def warm_up() -> float:
    """Load the compiled model in this process (once): a 0.05 s simulation [returns s taken].

    The first call of a numba dispatcher in a process loads its machine code from the cache
    (or compiles it on a new machine); doing it here keeps that cost out of the first run's
    solver wall time.
    """
    global _probe
    if _probe is not None:
        return 0.0
    t0 = time.perf_counter()
    from hydsize.simulation import simulate, step_train, thesis_as_built_parameters

    res = simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.05)
    _probe = ({n: m.unit for n, m in res.metrics.items()}, tuple(c.name for c in res.checks))
    return time.perf_counter() - t0


def result_fields() -> tuple[dict[str, str], tuple[str, ...]]:
    """(metric name → SI unit, check names) of every :class:`RunResult`, in simulate's order.

    Known before any run completes (a results file's header is written first): the metrics
    from this process's warm-up simulation, the checks every verdict a run may give
    (:data:`hydsize.simulation.metrics.CHECK_NAMES`; a run judges those that apply to it).
    """
    from hydsize.simulation.metrics import CHECK_NAMES

    warm_up()
    assert _probe is not None
    return dict(_probe[0]), tuple(CHECK_NAMES)


def init_process_worker() -> None:
    """Initializer of the local process pool: ignore Ctrl-C (the parent stops the batch
    cleanly) and load the compiled model."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    warm_up()


def execute_run(run: Run) -> RunResult:
    """Simulate one run; a failure becomes a row, never an exception (except Ctrl-C)."""
    from hydsize.simulation import simulate

    t0 = time.perf_counter()
    try:
        result = simulate(run.params, run.scenario, rtol=run.rtol,
                          initial=run.initial,  # type: ignore[arg-type]  # checked by simulate
                          duration=run.duration, load_force=run.load_force, limits=run.limits)
    except SimulationError as exc:
        return failed_result(run, SOLVER_FAILURE, str(exc), time.perf_counter() - t0)
    except (HydsizeError, ValueError) as exc:
        return failed_result(run, BAD_INPUT, str(exc), time.perf_counter() - t0)
    except Exception as exc:  # a bug must not crash the batch; it is reported in the row
        return failed_result(run, ERROR, f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
    metrics: dict[str, float | None] = {}
    for name, m in result.metrics.items():
        v = m.value
        metrics[name] = None if v is None else float(v)  # booleans as 0.0 / 1.0
    checks = {c.name: c.passed for c in result.checks}
    return RunResult(run.run_id, dict(run.values), run.tag, OK, "", metrics, checks,
                     result.passed, float(result.solver.wall_time), tuple(result.unknown))


def run_chunk(runs: Sequence[Run]) -> list[RunResult]:
    """Run a chunk of runs in this process, in order (the unit sent to a worker)."""
    warm_up()
    return [execute_run(r) for r in runs]
