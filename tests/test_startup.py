"""Start-up structure (issue 11): what each command imports, deferred kernels, root finders.

The timings themselves are measured by bench/bench_startup.py (not timed tests); these
tests pin the import structure the timings depend on.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

_PROBE = """
import sys
sys.argv = ["hydsize", *{args!r}]
import hydsize.cli
try:
    hydsize.cli.app()
except SystemExit:
    pass
print("\\nLOADED", " ".join(m for m in ("numpy", "scipy", "scipy.optimize", "numba", "pint",
                                        "matplotlib", "dask") if m in sys.modules))
"""


def _loaded(*args: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", _PROBE.format(args=list(args))],
                         capture_output=True, text=True, check=True).stdout
    return set(out.rsplit("LOADED", 1)[1].split())


def test_help_imports_no_layer() -> None:
    assert _loaded("--help") == set()


@pytest.mark.parametrize("command", [("size", "--example", "thesis"),
                                     ("check", "--example", "thesis"),
                                     ("catalog", "list")])
def test_size_and_check_import_neither_numba_nor_scipy_nor_numpy_nor_pint(
        command: tuple[str, ...]) -> None:
    """The bundled data's units are in hydsize.units_table: pint is not imported."""
    assert _loaded(*command) == set()


def test_simulate_imports_neither_pint_nor_scipy_optimize_nor_linalg() -> None:
    """The equilibrium is found by hydsize.roots (Newton) for the thesis design; the units by
    hydsize.units_table."""
    args = ("simulate", "--example", "thesis-as-built", "--duration", "0.2 s")
    _loaded(*args)  # builds the ahead-of-time module if this machine can and has none yet
    loaded = _loaded(*args)
    from hydsize.simulation import runtime

    # on the ahead-of-time module numba is never imported; without it, on the JIT, it is
    assert ("numba" in loaded) == (runtime.aot_module() is None)
    assert not loaded & {"pint", "scipy.optimize", "scipy.linalg", "matplotlib", "dask"}


def test_pint_is_imported_for_a_unit_outside_the_table() -> None:
    """A spelling hydsize's table lacks is read by pint, with the same float."""
    code = (
        "import sys\n"
        "from hydsize.units import parse_quantity\n"
        "assert parse_quantity('3 bar', 'Pa') == 3e5 and 'pint' not in sys.modules\n"
        "assert parse_quantity('3 hectopascal', 'Pa') == 300.0 and 'pint' in sys.modules\n"
        "from hydsize.units import ureg\n"
        "assert ureg.Quantity(2.0, 'bar').to('Pa').magnitude == 2e5\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_kernels_stay_python_functions_once_the_simulator_runs() -> None:
    """No rebinding: after a simulation (JIT or ahead of time) every module's kernels are the
    Python functions they were, and the compiled copies give the same floats."""
    code = (
        "from hydsize.components import orifice, servo_valve, relief_valve\n"
        "before = (orifice.regularised_sqrt, servo_valve.regularised_sqrt)\n"
        "plain = [orifice.regularised_sqrt(x, 1e4) for x in (-3e5, -1.0, 0.0, 2.5, 7e6)]\n"
        "from hydsize.simulation import simulate, step_train, thesis_as_built_parameters\n"
        "from hydsize.simulation import runtime\n"
        "simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.05)\n"
        "assert (orifice.regularised_sqrt, servo_valve.regularised_sqrt) == before\n"
        "assert type(orifice.regularised_sqrt).__name__ == 'function'\n"
        "jit = runtime.jit(orifice.regularised_sqrt)\n"
        "assert [jit(x, 1e4) for x in (-3e5, -1.0, 0.0, 2.5, 7e6)] == plain\n"
    )
    for mode in ("jit", ""):
        subprocess.run([sys.executable, "-c", code], check=True,
                       env=dict(os.environ, HYDSIZE_COMPILE=mode))


def test_simulator_on_the_ahead_of_time_module_imports_no_numba() -> None:
    """Ahead-of-time mode: a simulation imports no numba; the component kernels stay Python
    functions (the module carries compiled copies of them)."""
    from hydsize.simulation import runtime

    if runtime.aot_module() is None:
        pytest.skip("no ahead-of-time module on this machine (built by the simulate tests)")
    code = ("import sys\n"
            "from hydsize.simulation import simulate, step_train, thesis_as_built_parameters\n"
            "from hydsize.simulation import runtime\n"
            "from hydsize.components import orifice\n"
            "simulate(thesis_as_built_parameters(), step_train(0.05), duration=0.05)\n"
            "assert runtime.mode() == 'aot', runtime.mode()\n"
            "assert type(orifice.regularised_sqrt).__name__ == 'function'\n"
            "assert 'numba' not in sys.modules\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_brentq_follows_scipy_step_for_step() -> None:
    from scipy import optimize

    from hydsize.roots import brentq

    cases = [(lambda x: x**3 - 2 * x - 5, 2.0, 3.0), (lambda x: math.cos(x) - x, 0.0, 1.0),
             (lambda x: math.exp(x) - 10.0, 0.0, 5.0), (lambda x: (x - 1e-7) * 1e5, -1.0, 1.0),
             (lambda x: math.tanh(50 * (x - 0.3)), 0.0, 1.0)]
    for f, a, b in cases:
        assert brentq(f, a, b) == optimize.brentq(f, a, b)
    with pytest.raises(ValueError, match="different signs"):
        brentq(lambda x: x * x + 1.0, -1.0, 1.0)


def test_newton_root_and_fallback(monkeypatch: pytest.MonkeyPatch) -> None:
    import hydsize.roots as roots
    from hydsize.roots import newton, solve_root

    def f(z: np.ndarray) -> np.ndarray:  # x² + y² = 4, x = y: root (√2, √2)
        return np.array([z[0] ** 2 + z[1] ** 2 - 4.0, z[0] - z[1]])

    sol = newton(f, np.array([1.0, 0.5]))
    assert sol.success and sol.x == pytest.approx([math.sqrt(2), math.sqrt(2)], rel=1e-14)

    def g(z: np.ndarray) -> np.ndarray:  # singular Jacobian at 0: Newton gives up
        return np.array([z[0] ** 3 - 8.0])

    assert not newton(g, np.array([0.0])).success
    sol = solve_root(g, np.array([1.0]))
    assert sol.method == "newton" and sol.x[0] == pytest.approx(2.0, rel=1e-12)
    monkeypatch.setattr(roots, "newton", lambda fun, x0: roots.RootResult(
        x0, False, "forced failure", "newton"))
    sol = solve_root(g, np.array([1.0]))  # scipy's MINPACK hybr takes over
    assert sol.method == "hybr" and sol.x[0] == pytest.approx(2.0, rel=1e-10)


def test_equilibrium_matches_scipy_hybr() -> None:
    """The Newton equilibrium is the one scipy's MINPACK hybr finds (thesis-as-built)."""
    from scipy import optimize

    import hydsize.roots as roots
    from hydsize.simulation import run, step_train, thesis_as_built_parameters

    p = thesis_as_built_parameters()
    hybr: list[np.ndarray] = []

    def via_hybr(fun, x0, jac=None):  # type: ignore[no-untyped-def]
        s = optimize.root(fun, x0, method="hybr", options={"xtol": 1e-13})
        hybr.append(s.x)
        return roots.RootResult(s.x, True, str(s.message), "hybr")

    a = run.simulate(p, step_train(0.05), duration=0.5)
    orig = run.solve_root
    run.solve_root = via_hybr
    run._EQUILIBRIA.clear()  # solve it again, not the one kept from the first run
    try:
        b = run.simulate(p, step_train(0.05), duration=0.5)
    finally:
        run.solve_root = orig
    assert hybr
    for name, va in a.initial_state.items():
        assert va == pytest.approx(b.initial_state[name], rel=1e-7, abs=1e-9), name


def test_pint_cache_folder_fallback(tmp_path: Path) -> None:
    """An unusable cache folder does not stop hydsize; a usable one is filled."""
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code = ("from hydsize.units import registry\n"  # built at first use (a unit outside the table)
            "print(registry().Quantity(1.0, 'gpm').to('m**3/s').magnitude)")
    for folder, filled in ((blocker, False), (tmp_path / "cache", True)):
        env = dict(os.environ, HYDSIZE_CACHE_DIR=str(folder))
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                             text=True, check=True).stdout
        assert float(out) == pytest.approx(6.309019640e-05, rel=1e-9)  # 1 US gal = 3.785411784 L
        assert any((tmp_path / "cache" / "pint").glob("*")) is filled


def test_solver_reports_compile_time_apart_from_wall_time() -> None:
    import hydsize

    run = hydsize.size(hydsize.example("thesis-as-built")).simulate("step", duration="0.2 s")
    assert run.solver.compile_time >= 0.0 and run.solver.wall_time > 0.0
    assert set(run.to_json()["solver"]) >= {"wall_time", "compile_time"}


@pytest.mark.slow
def test_first_run_says_it_compiles(tmp_path: Path) -> None:
    """With an empty numba cache the CLI says on stderr that it compiles, and how long."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), HYDSIZE_COMPILE="cache")
    r = subprocess.run([sys.executable, "-m", "hydsize.cli", "simulate", "--example",
                        "thesis-as-built", "--duration", "0.2 s", "--json"],
                       env=env, capture_output=True, text=True)
    assert r.returncode in (0, 1), r.stderr
    assert "compiling the simulation model" in r.stderr and "compiled in" in r.stderr
    solver = json.loads(r.stdout)["solver"]
    assert solver["compile_time"] > 1.0 > solver["wall_time"]
    again = subprocess.run([sys.executable, "-m", "hydsize.cli", "simulate", "--example",
                            "thesis-as-built", "--duration", "0.2 s"],
                           env=env, capture_output=True, text=True)
    assert "compiling" not in again.stderr  # cached now


@pytest.mark.slow
def test_first_api_simulation_says_it_compiles(tmp_path: Path) -> None:
    """The Python API says it too (once per process), on stderr."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), HYDSIZE_COMPILE="cache")
    code = ("import hydsize\n"
            "d = hydsize.size(hydsize.example('thesis-as-built'))\n"
            "a = d.simulate('step', duration='0.2 s')\n"
            "b = d.simulate('step', duration='0.2 s')\n"
            "print(a.solver.compile_time, b.solver.compile_time)\n")
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("compiling the simulation model") == 1
    assert r.stderr.count("compiled in") == 1
    first, second = map(float, r.stdout.split())
    assert first > 1.0 and second < first
