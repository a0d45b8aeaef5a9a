"""Tables that fit the output's width (issue 20): nothing cut, no column lost.

rich shrinks a table to the console's width by wrapping its cells at spaces; a word longer
than its column is then cut short with "…", and a table whose columns cannot shrink enough
is cropped at the right edge (its last columns lost).  :func:`fit` prevents both:

* a table wider than the output gets column widths that fit it, each at least its longest
  word (a word is never folded or cut), the widest (prose) columns wrapping first;
* a table whose narrowest layout (each column as wide as its longest word) is still wider
  than the output is *stacked*: one block per row, each cell on its own line after its
  column's header, so every value is shown whole at any width of 40 columns or more.

:class:`FittingConsole` applies :func:`fit` to every table it prints (the command line's
output console), so a table added by any command fits without its author doing anything.
"""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.measure import Measurement
from rich.table import Column, Table
from rich.text import Text


def _plain(cell: Any) -> Any:
    return cell if cell is not None else ""


def stacked(table: Table) -> Table:
    """``table`` as one block per row: (header, cell) lines, a rule between rows; its
    title and caption kept."""
    out = Table(title=table.title, title_justify=table.title_justify, caption=table.caption,
                show_header=False, show_lines=False, header_style=table.header_style)
    out.add_column("column", style="bold", overflow="fold")
    out.add_column("value", overflow="fold")
    columns = table.columns
    rows = [[_plain(c) for c in col.cells] for col in columns]
    n = max((len(r) for r in rows), default=0)
    for i in range(n):
        for col, cells in zip(columns, rows, strict=True):
            cell = cells[i] if i < len(cells) else ""
            if isinstance(cell, str) and not cell.strip():
                continue
            if isinstance(cell, Text) and not cell.plain.strip():
                continue
            head = col.header
            out.add_row(head if isinstance(head, Text) else str(head), cell)
        if i < n - 1:
            out.add_section()
    return out


#: A word longer than this (a file path) may be folded over lines rather than widen its
#: column [characters]; it is shown whole, only broken.
LONG_WORD = 30


def _column_range(col: Column, console: Console) -> tuple[int, int]:
    """(longest word, at most :data:`LONG_WORD`, or the column's ``min_width``; longest
    line) of a column's header and cells [characters], or its fixed width."""
    if col.width is not None:
        return col.width, col.width
    options = console.options.update(width=10_000)
    ms = [Measurement.get(console, options, c)
          for c in (col.header, *col.cells) if c is not None and c != ""]
    high = max([m.maximum for m in ms] + [col.min_width or 0, 1])
    low = max([min(m.minimum, LONG_WORD) for m in ms] + [col.min_width or 0, 1])
    return low, max(high, low)


def _overhead(table: Table) -> int:
    """Characters of a drawn row that are not cell content: two of padding per column and
    the borders (counted whole even where a table drops the edge padding: conservative)."""
    return 3 * len(table.columns) + 1


def minimum_width(table: Table, console: Console) -> int:
    """The narrowest ``table`` can be drawn without folding a word [characters]."""
    return sum(_column_range(c, console)[0] for c in table.columns) + _overhead(table)


def fit(table: Table, console: Console) -> Table:
    """``table`` ready to print at ``console``'s width, nothing cut:

    * as it is when every column fits at its natural width;
    * else the widest columns give way first: each column is as wide as it needs up to a
      common cap, the largest the width allows, and never narrower than its longest word
      (rich's own shrinking can leave a table wider than the output, which is then
      cropped);
    * else stacked (:func:`stacked`)."""
    ranges = [_column_range(c, console) for c in table.columns]
    room = console.width - _overhead(table)
    if sum(high for _low, high in ranges) <= room:
        return table
    if sum(low for low, _high in ranges) > room:
        return stacked(table)
    # the widest columns (prose) give way first: every column gets min(its natural width,
    # a cap), the cap as large as the room allows, but never below its longest word
    def used(cap: int) -> int:
        return sum(min(high, max(low, cap)) for low, high in ranges)

    cap = max(high for _low, high in ranges)
    lo_cap = 0
    while lo_cap < cap:  # the largest cap with used(cap) <= room
        mid = (lo_cap + cap + 1) // 2
        if used(mid) <= room:
            lo_cap = mid
        else:
            cap = mid - 1
    for col, (low, high) in zip(table.columns, ranges, strict=True):
        col.width = min(high, max(low, lo_cap))
        col.overflow = "fold"
        col.no_wrap = False
    return table


class FittingConsole(Console):
    """A rich Console that prints every :class:`~rich.table.Table` through :func:`fit`."""

    def print(self, *objects: Any, **kwargs: Any) -> None:
        super().print(*(fit(o, self) if isinstance(o, Table) else o for o in objects),
                      **kwargs)
