"""The batch engine (issue 9): same numbers as simulate, order independence, failures as rows,
Ctrl-C keeps what finished, bad executors are bad input."""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import random

import pytest

from hydsize.batch import (
    BAD_INPUT,
    ERROR,
    OK,
    SOLVER_FAILURE,
    BatchInterrupted,
    DaskExecutor,
    InlineExecutor,
    Run,
    RunResult,
    default_chunksize,
    make_executor,
    run_batch,
)
from hydsize.errors import InputError
from hydsize.simulation import (
    VerificationLimits,
    simulate,
    step_train,
    thesis_as_built_parameters,
)

KEY = "simulation.fluid.bulk_modulus"


@pytest.fixture(scope="module")
def runs() -> list[Run]:
    """Six thesis-as-built step runs, bulk modulus 1.0…1.5 GPa (docs/model.md §3.9: 1–1.5 GPa)."""
    p = thesis_as_built_parameters()
    sc = step_train(0.05)
    lim = VerificationLimits.thesis()
    out = []
    for i in range(6):
        beta = 1.0e9 + 1.0e8 * i
        out.append(Run(i, p.replace(fluid={"bulk_modulus": beta}), sc, limits=lim,
                       values={KEY: beta}, tag=f"b{i}"))
    return out


def _table(results: list[RunResult]) -> list[tuple]:
    """Everything but the wall time (which depends on the machine's load)."""
    return [(r.run_id, dict(r.values), r.tag, r.status, r.message, dict(r.metrics),
             dict(r.checks), r.passed) for r in results]


def test_inline_batch_reproduces_simulate_exactly(runs: list[Run]) -> None:
    res = run_batch(runs[:2], jobs=1)
    for run, row in zip(runs[:2], res, strict=True):
        direct = simulate(run.params, run.scenario, limits=run.limits)
        assert row.status == OK and row.message == ""
        assert row.values == {KEY: run.values[KEY]} and row.tag == run.tag
        for name, m in direct.metrics.items():
            want = None if m.value is None else float(m.value)
            assert row.metrics[name] == want, name
        assert row.checks == {c.name: c.passed for c in direct.checks}
        assert row.passed is direct.passed
        assert row.wall_time > 0


def test_process_pool_gives_the_same_table_in_any_order(runs: list[Run]) -> None:
    inline = run_batch(runs, jobs=1)
    shuffled = list(runs)
    random.Random(3).shuffle(shuffled)
    seen: list[int] = []
    pooled = run_batch(shuffled, jobs=2, chunksize=2, on_result=lambda r: seen.append(r.run_id))
    assert [r.run_id for r in pooled] == list(range(6))
    assert _table(pooled) == _table(inline)
    assert sorted(seen) == list(range(6))  # on_result saw each run once


def test_an_executor_passed_in_is_used_and_left_open(runs: list[Run]) -> None:
    inline = run_batch(runs[:3], jobs=1)
    with cf.ThreadPoolExecutor(max_workers=2) as ex:
        first = run_batch(runs[:3], executor=ex, chunksize=1)
        second = run_batch(runs[:3], executor=ex)  # still usable: run_batch did not shut it
    assert _table(first) == _table(second) == _table(inline)


def test_failing_runs_are_rows_not_a_crashed_batch(runs: list[Run]) -> None:
    good = runs[0]
    bad = [
        # 1 MN against a 1.58e-3 m² piston at 70 bar (11 kN): no pressurised equilibrium
        dataclasses.replace(good, run_id=10, load_force=1.0e6),
        dataclasses.replace(good, run_id=11, initial="sideways"),
        dataclasses.replace(good, run_id=12, params=None),  # a bug in the caller
    ]
    for jobs in (1, 2):
        res = run_batch([good, *bad], jobs=jobs, chunksize=4)
        by_id = {r.run_id: r for r in res}
        assert by_id[0].status == OK
        assert by_id[10].status == SOLVER_FAILURE
        assert "equilibrium" in by_id[10].message
        assert by_id[11].status == BAD_INPUT and "initial" in by_id[11].message
        assert by_id[12].status == ERROR and "AttributeError" in by_id[12].message
        for r in bad:
            row = by_id[r.run_id]
            assert row.passed is None and row.metrics == {} and row.checks == {}
            assert row.values == dict(r.values)


def _interrupt_after(n: int):
    count = []

    def on_result(r: RunResult) -> None:
        count.append(r.run_id)
        if len(count) == n:
            raise KeyboardInterrupt  # as Ctrl-C would, in the parent between results

    return on_result


@pytest.mark.parametrize("jobs", [1, 2])
def test_ctrl_c_stops_and_keeps_what_finished(runs: list[Run], jobs: int) -> None:
    with pytest.raises(BatchInterrupted) as info:
        run_batch(runs, jobs=jobs, chunksize=1, on_result=_interrupt_after(2))
    kept = info.value.results
    assert info.value.total == len(runs)
    assert 2 <= len(kept) < len(runs)
    assert [r.run_id for r in kept] == sorted(r.run_id for r in kept)
    assert all(r.status == OK for r in kept)
    assert isinstance(info.value, KeyboardInterrupt)


def test_bad_arguments() -> None:
    p = thesis_as_built_parameters()
    sc = step_train(0.05)
    with pytest.raises(ValueError, match="unique"):
        run_batch([Run(1, p, sc), Run(1, p, sc)], jobs=1)
    with pytest.raises(ValueError, match="chunksize"):
        run_batch([Run(1, p, sc)], jobs=1, chunksize=0)
    for jobs in (0, -2):
        with pytest.raises(InputError, match="^jobs: "):
            make_executor(jobs)
    assert run_batch([], jobs=2) == []


def test_make_executor_kinds() -> None:
    assert isinstance(make_executor(1), InlineExecutor)
    ex = make_executor(2)
    try:
        assert isinstance(ex, cf.ProcessPoolExecutor)
    finally:
        ex.shutdown()


def test_default_chunks_are_small_and_cover_the_workers() -> None:
    assert default_chunksize(1000, 2) == 16
    assert default_chunksize(8, 2) == 1
    assert default_chunksize(0, 2) == 1


def test_unreachable_scheduler_is_bad_input_naming_the_address() -> None:
    pytest.importorskip("distributed")
    # port 9 (discard) on the loopback: nothing listens there on a test machine
    with pytest.raises(InputError, match=r"^scheduler: .*tcp://127\.0\.0\.1:9"):
        DaskExecutor.connect("tcp://127.0.0.1:9", timeout=1.0)
