"""The results table of a sweep (or any batch) on disk: ``runs.csv`` streamed row by row
(docs/sweep.md §3).

One row per run: ``run_id``, ``tag``, every varied value in SI with its unit in the header
(``simulation.fluid.bulk_modulus [Pa]``), ``status``, ``passed``, every scalar metric
(``settling_time [s]``; pressures gauge unless the name says absolute), every verdict
(``check.settling_time``), ``wall_time [s]`` (solver) and ``message`` (on one line: a row
is one line, so a row torn by an interruption is recognised).  Floats are written
with ``repr`` (they read back exactly); an undefined value is an empty cell; booleans are
``true`` / ``false``.  Parquet (``runs.parquet``) is written as well when pyarrow is
installed.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

from hydsize.atomic import write_text_atomic
from hydsize.batch import RunResult
from hydsize.errors import InputError

RUNS_CSV = "runs.csv"
RUNS_PARQUET = "runs.parquet"


@dataclass(frozen=True)
class Columns:
    """The layout of a results table."""

    keys: tuple[str, ...]            # varied parameter paths
    key_units: tuple[str, ...]
    metrics: tuple[str, ...]
    metric_units: tuple[str, ...]
    checks: tuple[str, ...]

    @classmethod
    def make(cls, keys: Sequence[str], key_units: Sequence[str],
             metric_units: Mapping[str, str], checks: Sequence[str]) -> Columns:
        return cls(tuple(keys), tuple(key_units), tuple(metric_units),
                   tuple(metric_units.values()), tuple(checks))

    def header(self) -> list[str]:
        return (["run_id", "tag"]
                + [f"{k} [{u}]" for k, u in zip(self.keys, self.key_units, strict=True)]
                + ["status", "passed"]
                + [f"{m} [{u}]" for m, u in zip(self.metrics, self.metric_units, strict=True)]
                + [f"check.{c}" for c in self.checks]
                + ["wall_time [s]", "message"])

    def row(self, r: RunResult) -> list[str]:
        return ([str(r.run_id), r.tag]
                + [_num(r.values.get(k)) for k in self.keys]
                + [r.status, _bool(r.passed)]
                + [_num(r.metrics.get(m)) for m in self.metrics]
                + [_bool(r.checks.get(c)) for c in self.checks]
                + [repr(float(r.wall_time)), " ".join(r.message.split())])  # one line a row

    def parse(self, cells: Sequence[str]) -> RunResult:
        k, m, c = len(self.keys), len(self.metrics), len(self.checks)
        i = 2
        values = {key: _unnum(cells[i + j]) for j, key in enumerate(self.keys)}
        i += k
        status, passed = cells[i], _unbool(cells[i + 1])
        i += 2
        metrics = {name: _unnum(cells[i + j]) for j, name in enumerate(self.metrics)}
        i += m
        checks = {name: _unbool(cells[i + j]) for j, name in enumerate(self.checks)}
        i += c
        ok = status == "ok"
        return RunResult(int(cells[0]), {kk: v for kk, v in values.items() if v is not None},
                         cells[1], status, cells[i + 1], metrics if ok else {},
                         checks if ok else {}, passed, float(cells[i]))


def _num(v: float | None) -> str:
    return "" if v is None else repr(float(v))


def _unnum(s: str) -> float | None:
    return None if s == "" else float(s)


def _bool(v: bool | None) -> str:
    return "" if v is None else "true" if v else "false"


def _unbool(s: str) -> bool | None:
    return None if s == "" else s == "true"


class CsvStream:
    """Appends rows to ``runs.csv`` as results arrive, flushed after each row."""

    def __init__(self, path: Path, columns: Columns, *, new: bool) -> None:
        self.path = path
        self.columns = columns
        self._fh: IO[str] = open(path, "w" if new else "a", newline="", encoding="utf-8")
        self._w = csv.writer(self._fh, lineterminator="\n")
        if new:
            self._w.writerow(columns.header())
            self._fh.flush()

    def write(self, r: RunResult) -> None:
        self._w.writerow(self.columns.row(r))
        self._fh.flush()

    def close(self) -> None:
        self._fh.close()


def read_results(path: Path, columns: Columns) -> list[RunResult]:
    """The complete rows of an interrupted ``runs.csv`` (a torn last line is dropped)."""
    text = path.read_text(encoding="utf-8")
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]  # the row being written when the sweep stopped
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or rows[0] != columns.header():
        raise InputError("the results file does not match this sweep's columns", file=str(path),
                         hint="Resume with the same design, spec and `vary`, or start a new "
                              "folder")
    width = len(rows[0])
    out: dict[int, RunResult] = {}
    for cells in rows[1:]:
        if len(cells) != width:
            continue
        try:
            r = columns.parse(cells)
        except ValueError:
            continue
        out[r.run_id] = r
    return [out[i] for i in sorted(out)]


def table_text(results: Sequence[RunResult], columns: Columns) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns.header())
    for r in results:
        w.writerow(columns.row(r))
    return buf.getvalue()


def write_table(path: Path, results: Sequence[RunResult], columns: Columns) -> None:
    """The final table, sorted by run_id, written atomically over the streamed file."""
    write_text_atomic(path, table_text(sorted(results, key=lambda r: r.run_id), columns))


def write_parquet(path: Path, results: Sequence[RunResult], columns: Columns) -> bool:
    """``runs.parquet`` (same columns, typed) when pyarrow is installed; False otherwise."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return False
    header = columns.header()
    rows = [columns.row(r) for r in sorted(results, key=lambda r: r.run_id)]
    nk, nm, nc = len(columns.keys), len(columns.metrics), len(columns.checks)
    kinds = (["int", "str"] + ["float"] * nk + ["str", "bool"] + ["float"] * nm + ["bool"] * nc
             + ["float", "str"])
    data: dict[str, Any] = {}
    for j, (name, kind) in enumerate(zip(header, kinds, strict=True)):
        col = [row[j] for row in rows]
        if kind == "int":
            data[name] = pa.array([int(v) for v in col], pa.int64())
        elif kind == "float":
            data[name] = pa.array([None if v == "" else float(v) for v in col], pa.float64())
        elif kind == "bool":
            data[name] = pa.array([_unbool(v) for v in col], pa.bool_())
        else:
            data[name] = pa.array(col, pa.string())
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        pq.write_table(pa.table(data), tmp)
        tmp.replace(path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return True
