"""Figures (matplotlib), one module per result: simulation, analysis, sweep.

matplotlib is imported only here, inside the functions (the command line imports it only
for the commands that draw).  Each function returns :class:`matplotlib.figure.Figure`
objects, never registered with pyplot; :func:`figure_bytes` renders one to PNG or SVG for
:mod:`hydsize.io` to write or the calculation sheet to inline.
"""

from __future__ import annotations

import io
from typing import Any

#: Resolution of every PNG figure [dots per inch]: a 7 in wide figure (a document's text
#: width, lettered at 7–10 pt) is 1400 px wide, sharp in print and on a review screen.
#: SVG (the HTML sheet) is resolution-free.
DPI = 200
#: Width [in] of a one-panel figure: a document's text width at full scale.
WIDTH = 7.0


def new_figure(figsize: tuple[float, float], dpi: int = DPI) -> Any:
    """A matplotlib Figure on the Agg backend (no display, no pyplot state), at :data:`DPI`
    (what :func:`figure_bytes` renders a PNG at unless told otherwise)."""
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
