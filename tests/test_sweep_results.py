"""runs.csv round trip (docs/sweep.md §3): every value reads back exactly; a torn last row is
dropped."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hydsize.batch import RunResult
from hydsize.errors import InputError
from hydsize.io.runs import Columns, CsvStream, read_results, table_text

COLS = Columns.make(["simulation.fluid.bulk_modulus"], ["Pa"],
                    {"settling_time": "s", "reservoir_pressure_max": "Pa"},
                    ["settling_time", "reservoir_pressure_rating"])
floats = st.floats(allow_nan=False, allow_infinity=True, width=64)
maybe = st.one_of(st.none(), floats)
verdict = st.one_of(st.none(), st.booleans())


@st.composite
def results(draw: st.DrawFn) -> RunResult:
    ok = draw(st.booleans())
    return RunResult(
        run_id=draw(st.integers(0, 10**9)),
        values={"simulation.fluid.bulk_modulus": draw(floats)},
        tag=draw(st.text(max_size=10)),
        status="ok" if ok else draw(st.sampled_from(["solver-failure", "bad-input", "error"])),
        message="" if ok else " ".join(draw(st.text(max_size=40)).split()),
        metrics={"settling_time": draw(maybe), "reservoir_pressure_max": draw(maybe)} if ok
        else {},
        checks={"settling_time": draw(verdict), "reservoir_pressure_rating": draw(verdict)}
        if ok else {},
        passed=draw(verdict) if ok else None,
        wall_time=draw(st.floats(0, 10)),
    )


@settings(max_examples=200, deadline=None)
@given(results())
def test_every_row_reads_back_exactly(r: RunResult) -> None:
    back = COLS.parse(COLS.row(r))
    assert back == r


def test_torn_last_row_is_dropped_and_header_checked(tmp_path: Path) -> None:
    rows = [RunResult(i, {"simulation.fluid.bulk_modulus": 1e9 + i}, "", "ok", "",
                      {"settling_time": 0.7, "reservoir_pressure_max": 4e5},
                      {"settling_time": True, "reservoir_pressure_rating": False}, False, 0.04)
            for i in range(3)]
    path = tmp_path / "runs.csv"
    stream = CsvStream(path, COLS, new=True)
    for r in rows:
        stream.write(r)
    stream.close()
    assert path.read_text() == table_text(rows, COLS)
    text = path.read_text()
    path.write_text(text[:-7])  # the last row cut mid-line
    assert read_results(path, COLS) == rows[:2]
    other = Columns.make(["simulation.load.external_force"], ["N"], {}, [])
    with pytest.raises(InputError, match="columns"):
        read_results(path, other)


def test_messages_are_kept_on_one_line() -> None:
    r = RunResult(1, {}, "", "error", "ValueError: two\nlines,\t\"quoted\"", {}, {}, None, 0.0)
    back = COLS.parse(COLS.row(r))
    assert back.message == 'ValueError: two lines, "quoted"'
    assert "\n" not in table_text([r], COLS).rstrip("\n").split("\n", 1)[1]
