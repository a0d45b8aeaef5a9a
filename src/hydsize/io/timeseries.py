"""A simulation's time series as CSV: SI, the unit of each column in its header.

``time [s], x_c [m], ..., p_T [Pa], ..., q_relief [m**3/s], ...``: time, every state, every
signal (docs/simulation.md §3); floats with ``repr`` (the shortest text that reads back
exactly), rows ending in CRLF (RFC 4180).
"""

from __future__ import annotations

import csv
import io

import numpy as np

from hydsize.simulation.result import SimulationResult

CSV_NAME = "timeseries.csv"


def timeseries_csv(result: SimulationResult) -> str:
    """The CSV text of ``result``'s time series."""
    names = ["time"] + list(result.state_names()) + list(result.signal_names())
    units = ["s"] + list(result.state_units()) + list(result.signal_units())
    header = [f"{n} [{u}]" for n, u in zip(names, units, strict=True)]
    data = np.column_stack([result.time, result.states, result.signals])
    buf = io.StringIO(newline="")
    csv.writer(buf).writerow(header)
    for row in data.tolist():
        buf.write(",".join(map(repr, row)))
        buf.write("\r\n")
    return buf.getvalue()
