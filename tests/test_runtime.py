"""The compiled-kernel runtime (simulation/runtime.py; issue 22 item 4).

Evidence: the marker in components/ only marks (no numba, no file, nothing printed); the
compiled copy of every scalar component kernel gives the Python function's floats bit for
bit; every entry kernel is exported; a function that is not an entry is refused.  The
ahead-of-time module against the JIT, the no-compiler fallback and threads are in
tests/test_compiled_ahead.py.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import math
import pkgutil
import random
import subprocess
import sys
from pathlib import Path

import pytest

import hydsize.components
import hydsize.simulation
from hydsize.components import _kernel
from hydsize.simulation import runtime

_SAMPLES = (-7e6, -1e5, -3.0, -1.0, -1e-3, -1e-9, 0.0, 1e-9, 1e-6, 1e-3, 0.25, 0.5, 1.0, 2.0,
            3.0, 45.0, 1e3, 1e5, 7e6, 2e9)


def _component_kernels() -> list[tuple[str, object]]:
    out = []
    for info in pkgutil.iter_modules(hydsize.components.__path__):
        mod = importlib.import_module(f"hydsize.components.{info.name}")
        for name, value in vars(mod).items():
            if _kernel.is_kernel(value) and value.__module__ == mod.__name__:
                out.append((f"{info.name}.{name}", value))
    return out


def test_the_marker_only_marks() -> None:
    """components/_kernel.py imports nothing of hydsize, numba or the file system, and
    ``@kernel`` returns the function itself."""
    tree = ast.parse(Path(_kernel.__file__).read_text(encoding="utf-8"))
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert imported <= {"__future__", "collections.abc", "typing"}

    def f(x: float) -> float:
        return x

    assert _kernel.kernel(f) is f and _kernel.is_kernel(f) and _kernel.entry_signature(f) is None
    g = _kernel.kernel(entry="f8(f8)")(lambda x: x)
    assert _kernel.entry_signature(g) == "f8(f8)"
    code = ("import sys\nimport hydsize.simulation.model, hydsize.simulation.solver\n"
            "assert 'numba' not in sys.modules\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and not r.stderr, r.stderr


@pytest.mark.parametrize("name,fn", _component_kernels(), ids=lambda v: v if isinstance(v, str) else "")
def test_compiled_copy_equals_python(name: str, fn) -> None:  # type: ignore[no-untyped-def]
    """Random arguments over 18 orders of magnitude and both signs; where Python returns
    floats (no ZeroDivisionError, math domain error or complex power), the compiled copy
    returns the same floats (nan where Python gives nan): bit for bit, except that a power
    ``x ** c`` may round differently (LLVM's ``pow`` with a constant exponent against the C
    library's), by a few units in the last place — Churchill's friction factor in line.py
    and its derivatives are the only kernels where it shows."""
    params = inspect.signature(fn).parameters
    if not all(p.annotation in ("float", float) for p in params.values()):
        pytest.skip(f"{name} takes non-float arguments")
    compiled = runtime.jit(fn)
    rng = random.Random(name)
    compared = 0
    for _ in range(300):
        args = [rng.choice(_SAMPLES) for _ in params]
        try:
            expected = fn(*args)
        except (ArithmeticError, ValueError, TypeError):  # TypeError: math of a complex
            continue
        want = expected if isinstance(expected, tuple) else (expected,)
        if not all(isinstance(v, float) for v in want):
            continue  # a complex power
        got = compiled(*args)
        got = got if isinstance(got, tuple) else (got,)
        ulps = _POWERS.get(name, 0)
        assert all(_same(a, b, ulps) for a, b in zip(got, want, strict=True)), (args, got, want)
        compared += 1
    assert compared >= 50, compared


#: Kernels whose compiled copy may differ from Python in the last places (powers, see above):
#: units in the last place allowed (series_flow iterates on Churchill's factor, so its stopping
#: point moves with it).
_POWERS = {"line.churchill_friction_factor": 4, "line.line_pressure_loss": 4,
           "line.series_flow": 64, "line.churchill_friction_factor_slope": 16,
           "line.line_pressure_loss_slope": 16, "line.series_flow_slope": 16}


def _same(a: float, b: float, ulps: int = 0) -> bool:
    """Equal with the same sign (0.0 and -0.0 differ), within ``ulps`` units in the last
    place, or both nan."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b) or ulps == 0:
        return a == b and math.copysign(1.0, a) == math.copysign(1.0, b)
    return abs(a - b) <= ulps * math.ulp(max(abs(a), abs(b)))


def test_every_entry_kernel_is_exported() -> None:
    """Entry kernels live in ENTRY_MODULES only (the ahead-of-time module exports those)."""
    stray = []
    for info in pkgutil.iter_modules(hydsize.simulation.__path__):
        name = f"hydsize.simulation.{info.name}"
        if name in runtime.ENTRY_MODULES:
            continue
        mod = importlib.import_module(name)
        stray += [f"{name}.{k}" for k, v in vars(mod).items()
                  if _kernel.entry_signature(v) is not None and v.__module__ == name]
    assert not stray
    names = {fn.__name__ for fn, _sig in runtime.entries()}
    assert {"evaluate", "integrate", "signals_along", "event_terms", "load_at"} <= names


def test_compiled_refuses_a_function_that_is_not_an_entry() -> None:
    from hydsize.components import orifice

    with pytest.raises(TypeError, match="not an entry kernel"):
        runtime.compiled(orifice.regularised_sqrt)
    with pytest.raises(TypeError, match="not marked"):
        runtime.jit(math.sqrt)


def test_module_name_carries_hash_and_numpy_version() -> None:
    name = runtime.module_name("2.4.6")
    assert name == f"hydsize_simulator_{runtime.source_hash()}_np2_4_6"
    assert runtime.module_file("/x", "2.4.6").startswith(f"/x/{name}.")
