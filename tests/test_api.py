"""The public Python API (hydsize.api, re-exported by hydsize; docs/api.md; issue 11).

The API wraps the functions the CLI uses, so the tests compare it with the CLI's own
JSON output, and run docs/api.md's worked example.
"""

from __future__ import annotations

import importlib
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

import hydsize
from hydsize.cli import app
from hydsize.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
API_DOC = ROOT / "docs" / "api.md"


@pytest.fixture(scope="module")
def thesis() -> hydsize.Design:
    # catalogue parts only: the library's view of the CLI's --no-custom
    return hydsize.size(hydsize.example("thesis"), custom=False)


def _doc_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", API_DOC.read_text(encoding="utf-8"), flags=re.S)


def test_api_doc_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                              capsys: pytest.CaptureFixture[str]) -> None:
    """Every python block of docs/api.md, in order, in one namespace, in a temp folder."""
    blocks = _doc_blocks()
    assert len(blocks) >= 4
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {}
    for block in blocks:
        exec(compile(block, str(API_DOC), "exec"), namespace)
    out = capsys.readouterr().out
    # the printed lines the page shows as comments: what a fresh run prints (regression
    # values of this version, not typed into the test)
    assert "moog-g772-19lpm\n" in out
    assert "A_e = 14.98 cm²" in out
    shown = [line[2:] for line in API_DOC.read_text(encoding="utf-8").splitlines()
             if line.startswith("# moog-760")]
    assert len(shown) == 2
    for line in shown:
        assert line in out, (line, out)
    t_s = next(line for line in out.splitlines() if line.startswith("settling time "))
    assert f"≈ {t_s.split()[2]} s" in API_DOC.read_text(encoding="utf-8")
    assert (tmp_path / "design.toml").is_file()
    assert (tmp_path / "reservoir_pressure.png").stat().st_size > 1000


@pytest.mark.slow
def test_api_doc_example_type_checks(tmp_path: Path) -> None:
    """mypy --strict accepts the worked example as user code (py.typed, typed API)."""
    script = tmp_path / "example.py"
    script.write_text("\n".join(_doc_blocks()), encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                          "--ignore-missing-imports", str(script)],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr


def test_public_names_and_lazy_loading() -> None:
    """``import hydsize`` loads none of the layers; the names load on first use."""
    code = ("import sys, hydsize\n"
            "heavy = [m for m in ('hydsize.api', 'hydsize.catalog', 'hydsize.simulation', "
            "'numpy', 'pint', 'numba', 'scipy') if m in sys.modules]\n"
            "assert not heavy, heavy\n"
            "assert callable(hydsize.size) and 'hydsize.api' in sys.modules\n"
            "assert 'numba' not in sys.modules\n")
    subprocess.run([sys.executable, "-c", code], check=True)
    assert set(hydsize.__all__) == set(hydsize._LAZY) | {"__version__"}
    for name in hydsize.__all__:
        assert getattr(hydsize, name) is not None
    assert set(hydsize.__all__) <= set(dir(hydsize))
    importlib.import_module("hydsize.design_check")  # the module behind hydsize check
    assert callable(hydsize.check) and hydsize.check is hydsize.api.check
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        hydsize.nope  # noqa: B018


def test_size_matches_the_cli_json(thesis: hydsize.Design) -> None:
    cli = CliRunner().invoke(app, ["size", "--example", "thesis", "--json", "--no-custom"])
    assert cli.exit_code == 1, cli.output  # the selection fails on the reservoir (issue 7: 1)
    expected = json.loads(cli.stdout)
    # the CLI's exit-status keys (issue 7) are not part of the library's Design
    expected = {k: v for k, v in expected.items() if k not in ("unknown", "strict")}
    got = json.loads(json.dumps(thesis.to_json(), default=str))
    assert got == expected | {"design_file": None}
    # the Design holds its document's values, stored to 7 significant digits
    # (hydsize.io.design_file.STORED_DIGITS); --json prints the computed ones
    assert {k: v.value for k, v in thesis.sizing.items()} == pytest.approx(
        {k: v["value"] for k, v in expected["sizing"].items()}, rel=5e-7, abs=1e-300)


def test_thesis_sizing_values(thesis: hydsize.Design) -> None:
    """Thesis §4 example (docs/model.md §2 table): ω_n 6 rad/s, v_max 0.111 m/s, A_e 1.50e-3."""
    s = thesis.sizing
    assert s["omega_n"].value == pytest.approx(6.0, rel=1e-12)
    assert s["omega_n"].unit == "rad/s"
    assert s["v_max"].value == pytest.approx(0.111, rel=1e-12)  # 0.37 · 0.05 m · 6 rad/s
    assert s["area_required"].to("cm**2") == pytest.approx(15.0, abs=0.05)
    assert s["p_load"].to("bar") == pytest.approx(46.67, abs=0.01)  # 2/3 · 70 bar
    assert thesis.part_ids["servo_valve"] == "moog-g772-19lpm"  # K_v closest (4.9)
    assert thesis.unmet_roles == ["reservoir"]
    assert thesis.passed is False
    assert thesis.criterion("servo_valve", "kv_band").passed is True
    assert thesis.criterion("reservoir", "reservoir_rating").passed is False
    with pytest.raises(KeyError, match="no criterion 'nope'"):
        thesis.criterion("pump", "nope")
    with pytest.raises(InputError, match="unknown role"):
        thesis.criteria("valve")


def test_with_values_accepts_strings_and_pint_quantities() -> None:
    import pint

    req = hydsize.example("thesis")
    faster = req.with_values({"motion.settling_time": "0.5 s"})
    assert faster.values.settling_time == 0.5
    assert req.values.settling_time == 1.0  # the original is unchanged
    other_registry = pint.UnitRegistry()
    q = req.with_values(motion={"settling_time": other_registry.Quantity(800, "ms")})
    assert q.values.settling_time == pytest.approx(0.8, rel=1e-15)
    assert q["motion.settling_time"] == "800.0 millisecond"
    with pytest.raises(InputError, match="bare number"):
        req.with_values({"motion.settling_time": 0.5})
    with pytest.raises(InputError, match="section.key"):
        req.with_values({"settling_time": "1 s"})
    with pytest.raises(KeyError, match="not set"):
        req["motion.nope"]


def test_requirements_round_trip(tmp_path: Path) -> None:
    req = hydsize.example("thesis-as-built")
    path = req.write(tmp_path / "req.toml")
    again = hydsize.read_requirements(path)
    assert again.values == req.values
    assert hydsize.size(path).part_ids == hydsize.size(req).part_ids
    with pytest.raises(InputError, match="file not found"):
        hydsize.read_requirements(tmp_path / "missing.toml")


def test_simulate_matches_the_cli_and_conserves_volume(thesis: hydsize.Design,
                                                      tmp_path: Path) -> None:
    run = thesis.simulate("step")
    path = thesis.write(tmp_path / "design.toml")
    cli = CliRunner().invoke(app, ["simulate", str(path), "--json"])
    doc = json.loads(cli.stdout)
    assert cli.exit_code == (0 if run.passed else 1)
    assert run.to_json()["metrics"]["settling_time"] == doc["metrics"]["settling_time"]
    assert [c.to_json() for c in run.checks] == doc["checks"]
    assert run.metrics["volume_balance_residual"].value < 1e-6
    assert run.metrics["pump_inlet_pressure_min"].note.startswith("ABSOLUTE")
    ts = run.timeseries
    assert ts.unit("p_T") == "Pa" and ts.unit("time") == "s"
    assert len(ts["time"]) == len(ts["p_T"]) == len(ts["x_ref"])
    assert ts["time"][-1] == pytest.approx(10.0)
    assert "p_S" in ts and "q_relief" in ts and len(ts) == len(list(ts))
    with pytest.raises(KeyError, match="did you mean 'p_T'"):
        ts["p_t"]
    # the reference after the last change (8 s) is back at 0; the cylinder follows
    assert abs(ts["x_c"][-1]) < 0.02 * 0.05


def test_simulate_quantities_in(thesis: hydsize.Design) -> None:
    import pint

    ureg = pint.UnitRegistry()
    a = thesis.simulate("step", duration="3 s", load="0 N")
    b = thesis.simulate("step", duration=ureg.Quantity(3000, "ms"), load=0.0)
    assert a.timeseries["time"][-1] == pytest.approx(3.0)
    assert a.metrics["settling_time"].value == b.metrics["settling_time"].value
    assert a.timeseries["F_L"].max() == 0.0
    with pytest.raises(InputError, match="wrong dimension"):
        thesis.simulate("step", duration="3 bar")
    with pytest.raises(InputError, match="unknown scenario.*Did you mean 'step'"):
        thesis.simulate("stpe")
    with pytest.raises(InputError, match="unknown initial state"):
        thesis.simulate("step", initial="rest")  # type: ignore[arg-type]


def test_plot_returns_figures(thesis: hydsize.Design) -> None:
    from matplotlib.figure import Figure

    run = thesis.simulate("step", duration="3 s")
    fig = run.plot()
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    assert [line.get_label() for line in ax.get_lines()] == ["reference x_ref", "position x_c"]
    assert ax.get_ylabel() == "[mm]"
    x_c = ax.get_lines()[1].get_ydata()
    assert x_c[-1] == pytest.approx(run.timeseries["x_c"][-1] * 1e3)  # m → mm
    fig2 = run.plot("p_S", "p_T", unit="bar")
    assert fig2.axes[0].get_lines()[0].get_ydata()[0] == pytest.approx(
        run.timeseries["p_S"][0] / 1e5)
    with pytest.raises(InputError, match="different units"):
        run.plot("p_S", "x_c")


def test_to_frame_needs_pandas(thesis: hydsize.Design, monkeypatch: pytest.MonkeyPatch) -> None:
    run = thesis.simulate("step", duration="1 s")
    monkeypatch.setitem(sys.modules, "pandas", None)  # as if pandas were not installed
    with pytest.raises(ImportError, match="pip install pandas"):
        run.to_frame()


def test_to_frame_with_pandas(thesis: hydsize.Design) -> None:
    pytest.importorskip("pandas")
    run = thesis.simulate("step", duration="1 s")
    frame = run.to_frame()
    assert frame.index.name == "time"
    assert frame.attrs["units"]["p_T"] == "Pa"
    assert list(frame["p_T"]) == list(run.timeseries["p_T"])


def test_load_design_and_check(thesis: hydsize.Design, tmp_path: Path) -> None:
    path = thesis.write(tmp_path / "d.toml")
    loaded = hydsize.load_design(path)
    assert loaded.part_ids == thesis.part_ids
    assert loaded.selection is None
    assert loaded.sizing == thesis.sizing
    report = hydsize.check(path)
    cli = CliRunner().invoke(app, ["check", str(path), "--json"])
    doc = json.loads(cli.stdout)
    assert report.passed == doc["passed"] is False
    assert cli.exit_code == 1
    assert [f"{r}.{c.name}" for r, c in report.failures()] == ["reservoir.reservoir_rating"]
    assert loaded.check().passed is False
    with pytest.raises(InputError, match="a file already"):
        loaded.write(tmp_path / "again.toml")


def test_user_catalogue(tmp_path: Path) -> None:
    """A user catalogue path is added to the bundled ones (as --catalog)."""
    cat = hydsize.load_catalog()
    assert "moog-760c262a" in cat
    user = tmp_path / "valves.toml"
    text = (ROOT / "catalogs" / "moog-g77x-d661-servo-valves.toml").read_text(encoding="utf-8")
    user.write_text(text.replace('id = "moog-g772-19lpm"', 'id = "my-19lpm"'), encoding="utf-8")
    design = hydsize.size(hydsize.example("thesis"), catalogs=[user])
    assert "my-19lpm" in hydsize.load_catalog(user)
    # the copy and the bundled G772 19 L/min rank equal; either is chosen, never a worse one
    assert design.part_ids["servo_valve"] in {"moog-g772-19lpm", "my-19lpm"}
    assert math.isfinite(float(design.sizing["kv_required"]))


def test_analyze_matches_the_cli_json(tmp_path: Path) -> None:
    design = hydsize.size(hydsize.example("thesis-as-built"))
    result = design.analyze(position="0 mm")
    path = design.write(tmp_path / "d.toml")
    cli = CliRunner().invoke(app, ["analyze", str(path), "--json"])
    assert cli.exit_code == (0 if result.passed else 1), cli.stderr
    doc = json.loads(cli.stdout)
    mine = json.loads(json.dumps(result.to_json(), default=str))
    assert mine["checks"] == doc["checks"]
    with pytest.raises(InputError, match="outside the stroke"):
        design.analyze(position="300 mm")  # the CGT3 stroke is 500 mm: ±250 mm


def test_simulate_takes_every_scenario_the_cli_takes() -> None:
    """Design.simulate resolves names as hydsize simulate --scenario does: the bundled
    failure scenarios (with their events) and scenario TOML files too."""
    from hydsize.simulation.scenarios import BUNDLED
    from hydsize.workflows.simulate import scenario_for

    for name in BUNDLED:
        sc = scenario_for(name, 0.05)
        assert sc.events, name
    with pytest.raises(InputError, match="Did you mean 'worn-valve'"):
        scenario_for("worn-valv", 0.05)
