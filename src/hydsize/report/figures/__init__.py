"""Figures (matplotlib), one module per result: simulation, analysis, sweep.

matplotlib is imported only here, inside the functions (the command line imports it only
for the commands that draw).  Each function returns :class:`matplotlib.figure.Figure`
objects, never registered with pyplot; :func:`figure_bytes` renders one to PNG or SVG for
:mod:`hydsize.io` to write or the calculation sheet to inline.
"""

from __future__ import annotations

import io
from typing import Any


def new_figure(figsize: tuple[float, float], dpi: int = 100) -> Any:
    """A matplotlib Figure on the Agg backend (no display, no pyplot state)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, dpi=dpi)


def figure_bytes(fig: Any, fmt: str, dpi: float | None = None) -> bytes:
    """``fig`` as PNG or SVG bytes (SVG text without the XML prolog, for inlining)."""
    buf = io.BytesIO()
    # no creation date in the file: the same analysis gives the same bytes
    fig.savefig(buf, format=fmt, metadata={"Date": None} if fmt == "svg" else None,
                **({"dpi": dpi} if dpi is not None else {}))
    data = buf.getvalue()
    if fmt == "svg":
        i = data.find(b"<svg")
        data = data[i:] if i >= 0 else data
    return data
