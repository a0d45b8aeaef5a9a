"""Build hook: the simulator compiled ahead of time when hydsize is built or installed.

``pip install .``, ``pip install -e .`` and ``pip wheel .`` run this hook (hatchling's custom
build hook, ``[tool.hatch.build.hooks.custom]`` in pyproject.toml).  It compiles the
simulator's entry points with numba.pycc (:func:`hydsize.simulation.runtime.build_ahead_of_time`,
in a child process of the build environment, from this source tree) into
``hydsize/_compiled/hydsize_simulator_<source hash>_np<NumPy version><suffix>``: inside the
wheel (which then carries the interpreter's and platform's tag), or, for an editable
install, into ``src/hydsize/_compiled/`` of the checkout.  The first ``hydsize simulate``
then loads it instead of compiling for about 10 s.  The runtime uses it only while the
sources' hash and NumPy's version match (an edited checkout or another NumPy falls back to
the cache folder and the JIT, docs/simulation.md §5).

It never fails the install: without a C compiler, the Python headers or numba, the wheel is
built without the module, ``hydsize/_compiled/unavailable.txt`` records why, and the first
run compiles as before and says why it must.  ``HYDSIZE_BUILD_AOT=0`` skips the step (a
pure-Python wheel, about 10–20 s less per build).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from hatchling.builders.hooks.plugin.interface import BuildHookInterface

_BUILD = """
import os, shutil, sys
sys.path.insert(0, sys.argv[3])  # these sources (not an installed hydsize)
from hydsize.simulation import runtime
path = runtime.module_file(sys.argv[1])
reuse = runtime.module_file(sys.argv[2])  # the checkout's module (an editable install's)
if os.path.exists(path):
    pass
elif os.path.exists(reuse):  # the same sources and NumPy: the same module
    shutil.copy2(reuse, path)
else:
    runtime.build_ahead_of_time(path)
print(path)
"""
_PREFIX = "hydsize_simulator_"
_NOTE = "unavailable.txt"


def _enabled() -> bool:
    return os.environ.get("HYDSIZE_BUILD_AOT", "1").strip() != "0"


class CustomBuildHook(BuildHookInterface):
    PLUGIN_NAME = "custom"

    def dependencies(self) -> list[str]:
        """What the build environment needs for the compile (numba.pycc drives the C compiler
        through setuptools); nothing with ``HYDSIZE_BUILD_AOT=0``."""
        return ["numba>=0.59", "numpy>=1.26", "setuptools"] if _enabled() else []

    def initialize(self, version: str, build_data: dict[str, Any]) -> None:
        if self.target_name != "wheel" or not _enabled():
            return
        root = Path(self.root)
        checkout = root / "src" / "hydsize" / "_compiled"
        editable = version == "editable"
        self._work = Path(tempfile.mkdtemp(prefix="hydsize-aot-"))
        out = checkout if editable else self._work
        out.mkdir(parents=True, exist_ok=True)
        # the sources go on sys.path inside the child (_BUILD): pip's isolated build
        # environment reaches its own packages (numba, NumPy) through PYTHONPATH, which must
        # stay as it is, and its sitecustomize drops the paths an installed hydsize's .pth adds
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", HYDSIZE_COMPILE="")
        try:
            r = subprocess.run([sys.executable, "-c", _BUILD, str(out), str(checkout),
                                str(root / "src")],
                               env=env, capture_output=True, text=True, timeout=1800,
                               cwd=self._work)
            built = Path(r.stdout.strip().splitlines()[-1]) if r.returncode == 0 else None
            why = _reason(r.stderr) if built is None else ""
        except (OSError, subprocess.SubprocessError, IndexError) as exc:
            built, why = None, f"{type(exc).__name__}: {exc}"
        note = out / _NOTE
        if built is not None and built.exists():
            if editable:  # modules of earlier sources are never loaded: tidy them away
                for old in checkout.glob(_PREFIX + "*"):
                    if old != built:
                        old.unlink()
                note.unlink(missing_ok=True)
            else:
                build_data["force_include"][str(built)] = f"hydsize/_compiled/{built.name}"
                build_data["pure_python"] = False
                build_data["infer_tag"] = True
            self.app.display_info(f"hydsize: the simulator compiled ahead of time ({built.name})")
            return
        note.write_text(why + "\n", encoding="utf-8")
        if not editable:
            build_data["force_include"][str(note)] = f"hydsize/_compiled/{_NOTE}"
        self.app.display_warning(
            "hydsize: the simulator could not be compiled ahead of time at install ("
            f"{why}); the first simulation compiles it instead (about 10 s, once)")

    def finalize(self, version: str, build_data: dict[str, Any], artifact_path: str) -> None:
        work = getattr(self, "_work", None)
        if work is not None:
            shutil.rmtree(work, ignore_errors=True)


def _reason(stderr: str) -> str:
    """The last line of a failed build's error output (the exception), shortened."""
    lines = [ln.strip() for ln in stderr.strip().splitlines() if ln.strip()]
    return (lines[-1] if lines else "the build exited with an error")[:300]
