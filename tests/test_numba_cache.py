"""Installed use: no writable home folder → a cache fallback, said once, never a crash.

Before issue 7, numba's ``cache=True`` raised "cannot cache function …: no locator
available" at import when neither the package folder nor the home folder could be written,
and size, check and simulate crashed with a traceback.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from hydsize.simulation import runtime
from hydsize.simulation.runtime import choose_cache


def test_the_usual_folder_here() -> None:
    assert choose_cache() == (runtime.default_cache_dir(), None)


def test_falls_back_to_a_private_temporary_folder(tmp_path: Path) -> None:
    folder, note = choose_cache("/home/ro/.cache/hydsize/numba/x", temp_base=lambda: str(tmp_path),
                                writable=lambda p: not p.startswith("/home/ro"))
    assert folder == str(tmp_path / runtime.source_hash())
    assert note is not None and "/home/ro" in note and folder in note


def test_no_cache_when_nothing_is_writable(tmp_path: Path) -> None:
    folder, note = choose_cache("/ro/x", temp_base=lambda: str(tmp_path),
                                writable=lambda p: False)
    assert folder is None and note is not None and "not cached" in note
    folder, note = choose_cache("/ro/x", temp_base=lambda: None, writable=lambda p: False)
    assert folder is None and note is not None


def test_kernel_compiles_without_a_cache(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(runtime._State, "cache_dir", None)
    monkeypatch.setattr(runtime._State, "cache_chosen", True)

    def twice(x: float) -> float:
        return 2.0 * x

    compiled = runtime._njit_cached(twice, None)
    assert compiled(1.5) == 3.0 and hasattr(compiled, "py_func")  # a numba dispatcher


def test_shared_temp_folder_of_another_user_is_not_used(tmp_path: Path,
                                                        monkeypatch: pytest.MonkeyPatch) -> None:
    """A pre-created, group/world-writable folder could hold someone else's code."""
    monkeypatch.setattr(runtime.tempfile, "gettempdir", lambda: str(tmp_path))
    monkeypatch.setattr(runtime.tempfile, "tempdir", str(tmp_path))
    planted = tmp_path / f"hydsize-numba-cache-{os.getuid()}"
    planted.mkdir()
    planted.chmod(0o777)
    chosen = runtime._temp_base()
    assert chosen is not None and Path(chosen) != planted and Path(chosen).parent == tmp_path
    assert Path(chosen).stat().st_mode & 0o077 == 0


_SIMULATE = """
import numba.core.caching as c
# site-packages read-only: numba cannot cache next to the sources (running as root, file
# modes cannot make the package folder unwritable, so its locator is switched off)
c.InTreeCacheLocator.from_function = classmethod(lambda cls, f, s: None)
import sys
from hydsize.cli import app
sys.argv = ["hydsize", "simulate", "--example", "thesis-as-built", "--duration", "0.2 s"]
app()
"""


@pytest.mark.slow
def test_simulate_runs_installed_read_only_without_a_writable_home(tmp_path: Path) -> None:
    """End to end in a fresh interpreter (compiles once, ≈ 10 s).  HOME is a file, so no
    folder can be made in it (whoever runs the test, root included); the package folder is
    treated as read-only."""
    home = tmp_path / "home-is-a-file"
    home.write_text("")
    temp = tmp_path / "tmp"
    temp.mkdir()
    env = dict(os.environ, TMPDIR=str(temp), HOME=str(home), HYDSIZE_COMPILE="cache")
    for var in ("NUMBA_CACHE_DIR", "XDG_CACHE_HOME"):
        env.pop(var, None)
    r = subprocess.run([sys.executable, "-c", _SIMULATE], env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode in (0, 1), r.stderr
    assert "Traceback" not in r.stderr
    assert r.stderr.count("compiled code is cached in") == 1
    cache = temp / f"hydsize-numba-cache-{os.getuid()}" / runtime.source_hash()
    # the ahead-of-time module, or numba's JIT cache where no C compiler is found
    assert (any(cache.rglob("hydsize_simulator_*")) or any(cache.rglob("*.nbi"))), \
        list(temp.rglob("*"))
