"""The relief valve's static p–Q characteristic as the simulation uses it (docs/model.md §3.5).

A reviewer should see the characteristic that decides the system pressure, and so the
reservoir pressure p_S·A_S/A_T (3.38): :func:`relief_characteristic` tabulates the closed-form
static curve of :func:`hydsize.components.relief_valve.static_pressure` for the circuit's
valve (its area law, flow force and any data-sheet calibration), up to the pump's geometric
flow, and records the law and the fit.  Pressures gauge, tank at 0 bar.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hydsize.components.relief_valve import (
    AREA_LAWS,
    FLOW_FORCE_OPTIONS,
    SPRING_CHAMBER_OPTIONS,
    static_pressure,
)
from hydsize.simulation.parameters import CircuitParameters

#: Number of points of the tabulated curve (0 … the pump's geometric flow).
CURVE_POINTS = 11


def relief_characteristic(p: CircuitParameters, points: int = CURVE_POINTS) -> dict[str, Any]:
    """JSON-ready summary of the relief valve's static characteristic (SI).

    Keys: ``area_law``, ``flow_force``, ``spring_chamber`` (option names), ``cracking_pressure`` [Pa],
    ``spring_stiffness`` [N/m], ``slope`` [Pa/(m³/s)] (secant from cracking to the pump
    flow), ``curve`` (``flow`` [m³/s] and ``pressure`` [Pa gauge] lists) and
    ``calibration`` (None, or the data-sheet points, the fitted values, the catalogue spring
    rate and each point's relative error).
    """
    rv, f = p.relief_valve, p.fluid
    q_max = p.pump.displacement * p.pump.speed
    flows = np.linspace(0.0, q_max, points)
    pressures = [static_pressure(rv, float(q), f.discharge_coefficient, f.density)
                 for q in flows]
    cal = p.relief_calibration
    calibration = None if cal is None else {
        "points": [{"flow": q, "pressure": pr} for q, pr in cal.points],
        "cracking_pressure": cal.cracking_pressure,
        "spring_stiffness": cal.spring_stiffness,
        "catalogue_spring_stiffness": cal.catalogue_spring_stiffness,
        "model_pressures": list(cal.model_pressures),
        "relative_errors": list(cal.relative_errors),
        "flow_force_coefficient": cal.flow_force_coefficient,
        "fitted": list(cal.fitted),
    }
    return {
        "area_law": AREA_LAWS[int(rv.area_law)],
        "flow_force": FLOW_FORCE_OPTIONS[int(rv.flow_force)],
        "spring_chamber": SPRING_CHAMBER_OPTIONS[int(rv.spring_chamber)],
        "cracking_pressure": rv.cracking_pressure,
        "spring_stiffness": rv.spring_stiffness,
        "slope": (pressures[-1] - pressures[0]) / q_max if q_max > 0.0 else None,
        "curve": {"flow": [float(q) for q in flows], "pressure": [float(v) for v in pressures]},
        "calibration": calibration,
    }
