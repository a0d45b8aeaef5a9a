"""Every table of every command fits 80 and 120 columns, piped (issue 20): no line wider
than the output (a table's lines), no value cut short ("…" truncation), no column lost.

Each command runs through the command line with ``COLUMNS`` set (piped output honours it,
``hydsize.cli.base.output_width``).  Every table it prints is recorded as it goes to the
screen (:func:`hydsize.report.tables.fit`); its drawing must be part of the command's
output, and each of its cells — header included — must be found whole in its column of the
drawing (the column's text read down the lines, whitespace removed: a value wrapped or
folded over lines is still whole; one cut with "…", or a column cropped off, is not)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from rich.console import Console
from rich.table import Table
from rich.text import Text
from typer.testing import CliRunner

import hydsize.report.tables as tables
from hydsize.cli import app

runner = CliRunner()
WIDTHS = (80, 120)
SEP = re.compile("[│┃]")
BOX = re.compile("[│┃┏┗┡└┌┐┘╇┳┻━─]")


def _plain(cell: object) -> str:
    if isinstance(cell, Text):
        return cell.plain
    return Text.from_markup(str(cell)).plain if cell is not None else ""


def _compact(s: str) -> str:
    return re.sub(r"\s+", "", s)


def _columns(drawing: str, n: int) -> list[str]:
    """The text of each of the ``n`` columns of a drawn table, read down its lines."""
    cols = [""] * n
    for line in drawing.splitlines():
        if not SEP.search(line):
            continue  # a title, a caption or a rule
        parts = SEP.split(line)[1:-1]
        assert len(parts) == n, f"{len(parts)} cells where the table has {n}:\n{line}"
        for i, p in enumerate(parts):
            cols[i] += p
    return [_compact(c) for c in cols]


def check_output(stdout: str, recorded: list[Table], width: int) -> int:
    """Assert the width rules for one command's output; the number of tables checked."""
    for line in stdout.splitlines():  # a table's lines (prose may be soft-wrapped)
        if BOX.search(line):
            assert len(line) <= width, f"line of {len(line)} > {width} characters:\n{line}"
    for table in recorded:
        con = Console(width=width, record=True, file=open("/dev/null", "w"))  # noqa: SIM115
        con.print(table)
        drawing = con.export_text()
        assert _compact(drawing) in _compact(stdout), "the table drawn is not in the output"
        cols = _columns(drawing, len(table.columns))
        for col, text in zip(table.columns, cols, strict=True):
            for cell in ((col.header,) if table.show_header else ()) + tuple(col.cells):
                want = _compact(_plain(cell))
                assert want in text, f"cell {want!r} cut in column {_plain(col.header)!r}"
    return len(recorded)


@pytest.fixture
def record(monkeypatch: pytest.MonkeyPatch) -> list[Table]:
    seen: list[Table] = []
    real = tables.fit

    def fit(table: Table, console: Console) -> Table:
        out = real(table, console)
        seen.append(out)
        return out

    monkeypatch.setattr(tables, "fit", fit)
    return seen


@pytest.fixture(scope="module")
def design(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("widths") / "as-built.toml"
    r = runner.invoke(app, ["size", "--example", "thesis-as-built", "-o", str(path)])
    assert r.exit_code == 1, r.stderr
    return path


SPEC = """
[sweep]
method = "grid"
scenario = "step"
duration = "3 s"

[vary]
"simulation.fluid.bulk_modulus" = {low = "1.0 GPa", high = "1.6 GPa", steps = 3}
"""

COMMANDS = {
    "size": ["size", "--example", "thesis"],
    "size-full": ["size", "--example", "thesis", "--details", "full"],
    "size-as-built": ["size", "--example", "thesis-as-built", "--details", "full"],
    "size-summary": ["size", "--example", "thesis", "--details", "summary"],
    "check": ["check", "{design}"],
    "simulate": ["simulate", "{design}", "--duration", "3 s"],
    "simulate-failure": ["simulate", "{design}", "-s", "pump-failure", "--duration", "3 s"],
    "analyze": ["analyze", "{design}"],
    "envelope": ["simulate", "--example", "thesis-envelope", "--envelope", "--duration", "3 s"],
    "sweep": ["sweep", "{design}", "{spec}", "--out", "{tmp}/sweep", "--no-plots"],
    "catalog-list": ["catalog", "list"],
    "catalog-show": ["catalog", "show", "moog-760c262a"],
    "catalog-show-reservoir": ["catalog", "show", "parker-3810041"],
    "export": ["export", "{design}", "--hopsan", "{tmp}/model.hmf"],
}


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("name", list(COMMANDS))
def test_every_table_fits(name: str, width: int, design: Path, tmp_path: Path,
                          record: list[Table]) -> None:
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC, encoding="utf-8")
    args = [a.format(design=design, spec=spec, tmp=tmp_path) for a in COMMANDS[name]]
    r = runner.invoke(app, args, env={"COLUMNS": str(width)})
    assert r.exit_code in (0, 1), r.stderr
    n = check_output(r.stdout, record, width)
    if name not in ("export", "size-summary"):
        assert n > 0, "no table recorded"


def test_a_table_too_wide_is_stacked_whole() -> None:
    t = Table(title="wide")
    for i in range(12):
        t.add_column(f"column_{i}")
    t.add_row(*[f"value-{i}-" + "x" * 8 for i in range(12)])
    con = Console(width=80)
    out = tables.fit(t, con)
    assert out is not t and len(out.columns) == 2  # stacked: header, value
    rec = Console(width=80, record=True, file=open("/dev/null", "w"))  # noqa: SIM115
    rec.print(out)
    text = rec.export_text()
    assert all(f"value-{i}-" + "x" * 8 in text for i in range(12))
    assert all(len(line) <= 80 for line in text.splitlines())


def test_a_table_that_fits_is_kept() -> None:
    t = Table()
    t.add_column("a")
    t.add_column("b")
    t.add_row("1", "2")
    assert tables.fit(t, Console(width=80)) is t
