"""Outputs: time-series CSV with units, PNG plots, atomic writes; the rich summary."""

import csv
import io
import json
from pathlib import Path

import numpy as np
import pytest
from rich.console import Console

from hydsize.report.simulation import render_simulation
from hydsize.simulation import (
    VerificationLimits,
    simulate,
    step_train,
    thesis_as_built_parameters,
)
from hydsize.units import ureg
from hydsize.workflows import simulate as output


@pytest.fixture(scope="module")
def result():
    return simulate(thesis_as_built_parameters(), step_train(0.05), duration=3.0,
                    limits=VerificationLimits.thesis())


def test_write_outputs(tmp_path, result):
    out = tmp_path / "run"
    paths = output.write_outputs(result, out)
    names = {p.name for p in paths}
    assert {"timeseries.csv", "summary.json", "position.png", "system_pressure.png",
            "reservoir_pressure.png", "chamber_pressures.png", "valve_command.png",
            "reservoir_piston.png", "flows.png"} <= names
    for p in paths:
        assert p.exists() and p.stat().st_size > 0
        if p.suffix == ".png":
            assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = list(csv.reader((out / "timeseries.csv").open()))
    header = rows[0]
    assert header[0] == "time [s]" and "p_T [Pa]" in header and "q_relief [m**3/s]" in header
    for h in header:  # every unit parses
        ureg.Unit(h[h.index("[") + 1:-1])
    assert len(rows) - 1 == result.time.size
    col = header.index("p_S [Pa]")
    assert float(rows[-1][col]) == pytest.approx(result.state("p_S")[-1], rel=1e-15)
    assert json.loads((out / "summary.json").read_text())["passed"] == result.passed
    # nothing else left next to it
    assert [p.name for p in tmp_path.iterdir()] == ["run"]


def test_write_outputs_is_atomic_on_failure(tmp_path, result, monkeypatch):
    out = tmp_path / "run"

    real = Path.write_bytes

    def boom(self, data):  # the first PNG is written, then the disk is full
        if any(p.suffix == ".png" for p in self.parent.iterdir()):
            raise RuntimeError("disk full")
        return real(self, data)

    monkeypatch.setattr(Path, "write_bytes", boom)
    with pytest.raises(RuntimeError, match="disk full"):
        output.write_outputs(result, out)
    assert list(tmp_path.iterdir()) == []


def test_write_outputs_replaces_existing_only_when_complete(tmp_path, result, monkeypatch):
    out = tmp_path / "run"
    out.mkdir()
    (out / "old.txt").write_text("old")
    monkeypatch.setattr(Path, "write_bytes", lambda *a: (_ for _ in ()).throw(OSError("x")))
    with pytest.raises(OSError):
        output.write_outputs(result, out)
    assert [p.name for p in out.iterdir()] == ["old.txt"]
    assert [p.name for p in tmp_path.iterdir()] == ["run"]


def test_render_simulation(result):
    buf = io.StringIO()
    render_simulation(result, Console(file=buf, width=200, color_system=None))
    text = buf.getvalue()
    assert "bar" in text and "L/min" in text and "mm" in text
    assert "FAIL" in text and "pass" in text and "unknown" in text
    assert "RODAS3" in text and "nfev" in text and "rtol" in text
    assert "settling time per step [s]" in text
    assert np.isfinite(result.solver.wall_time)


def test_the_apis_plot_names_are_the_standard_plots():
    """hydsize.api.PLOTS (kept light to import) names the plots report.figures draws."""
    import hydsize.api
    from hydsize.report.figures.simulation import PLOT_NAMES

    assert hydsize.api.PLOTS == PLOT_NAMES
