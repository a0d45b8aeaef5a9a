"""The simulator compiled ahead of time (simulation/runtime.py, issue 11 start-up).

Evidence: a run on the ahead-of-time module equals the same run on numba's JIT bit for bit
(states of three scenarios: steps, a linear reference, events); a process on that module
never imports numba; a machine that cannot build it (no C compiler) says so once and runs
on the JIT, and does not try again.  Each fresh process here uses the usual cache folder,
so the module is built at most once per source version.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

_RUNS = """
import sys
import numpy as np
from hydsize.simulation import aileron, runtime, simulate, step_train, thesis_as_built_parameters
from hydsize.simulation.scenarios import bundled_scenario
p = thesis_as_built_parameters()
out = {}
for name, sc in (("step", step_train(0.05)), ("aileron", aileron(0.05, "window")),
                 ("pump-failure", bundled_scenario("pump-failure", 0.05))):
    r = simulate(p, sc, duration=3.0)
    out[name] = r.states
    out[name + "-signals"] = r.signals
np.savez(sys.argv[1], **out)
print(runtime.mode(), "numba" in sys.modules)
"""


def _run(path: Path, **env: str) -> str:
    e = dict(os.environ, **env)
    r = subprocess.run([sys.executable, "-c", _RUNS, str(path)], env=e, capture_output=True,
                       text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    return r.stdout.split("\n")[-2]


@pytest.fixture(scope="module")
def aot_available(tmp_path_factory) -> bool:
    """Build the module if need be (the usual cache folder); False on a machine that
    cannot (no C compiler), where the fallback test below covers the behaviour."""
    probe = tmp_path_factory.mktemp("aot") / "probe.npz"
    mode = _run(probe)
    return mode.startswith("aot")


def test_ahead_of_time_equals_jit_bit_for_bit(aot_available, tmp_path: Path) -> None:
    if not aot_available:
        pytest.skip("this machine cannot build the ahead-of-time module (no C compiler)")
    assert _run(tmp_path / "aot.npz") == "aot False"  # and numba never imported
    assert _run(tmp_path / "jit.npz", HYDSIZE_COMPILE="jit") == "jit True"
    a, b = np.load(tmp_path / "aot.npz"), np.load(tmp_path / "jit.npz")
    assert sorted(a.files) == sorted(b.files)
    for key in a.files:
        assert np.array_equal(a[key], b[key]), key


@pytest.mark.slow
def test_no_compiler_falls_back_to_the_jit_once(tmp_path: Path) -> None:
    """CC=/bin/false: the build fails at once; the note says why, once; the run completes
    on the JIT; the next process does not try again and says nothing."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), CC="/bin/false", HYDSIZE_COMPILE="cache")
    cmd = [sys.executable, "-m", "hydsize.cli", "simulate", "--example", "thesis-as-built",
           "--duration", "0.2 s"]
    first = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    assert first.returncode in (0, 1), first.stderr
    assert first.stderr.count("could not be compiled ahead of time") == 1
    assert "Traceback" not in first.stderr
    assert list(tmp_path.rglob("unavailable.txt"))
    assert not list(tmp_path.rglob("hydsize_simulator_*"))
    again = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
    assert again.returncode == first.returncode
    assert "ahead of time" not in again.stderr and "compiling" not in again.stderr
    assert again.stdout == first.stdout.replace(_wall(first.stdout), _wall(again.stdout))


def _wall(text: str) -> str:
    """The solver wall-time phrase of a simulate report (the one line that may differ)."""
    import re

    m = re.search(r"wall time [0-9.]+ s", text)
    return m.group(0) if m else ""


_THREADS = """
import threading
import numpy as np
from hydsize.simulation import simulate, step_train, thesis_as_built_parameters
p = thesis_as_built_parameters()
out = [None, None]
def run(i):
    out[i] = simulate(p, step_train(0.05), duration=1.0).states
threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
for t in threads:
    t.start()
for t in threads:
    t.join()
assert np.array_equal(out[0], out[1])
print("ok")
"""


@pytest.mark.slow
def test_two_threads_first_use_build_once(tmp_path: Path) -> None:
    """A library user's two threads simulating at once on a new machine: one builds (or
    falls back), the other waits; both runs complete and agree."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path), HYDSIZE_COMPILE="cache")
    r = subprocess.run([sys.executable, "-c", _THREADS], env=env, capture_output=True,
                       text=True, timeout=900)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
    assert len(list(tmp_path.rglob("hydsize_simulator_*"))) <= 1
    assert "Traceback" not in r.stderr
