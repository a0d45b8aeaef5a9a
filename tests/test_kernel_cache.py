"""The compiled-code cache is keyed on every source the compiled model depends on."""

from __future__ import annotations

import shutil
from pathlib import Path

import hydsize
from hydsize.simulation import runtime


def test_cache_dir_is_keyed_on_the_sources(tmp_path: Path) -> None:
    pkg = Path(hydsize.__file__).parent
    assert runtime.default_cache_dir().endswith(runtime.source_hash())
    for sub in ("components", "simulation"):
        shutil.copytree(pkg / sub, tmp_path / sub, ignore=shutil.ignore_patterns("__pycache__"))
    assert runtime.source_hash(tmp_path) == runtime.source_hash()
    # a change in a called component (not in model.py) or in the state layout changes the key
    for f in ("components/orifice.py", "simulation/states.py"):
        copy = tmp_path / "copy"
        shutil.copytree(tmp_path, copy, ignore=shutil.ignore_patterns("copy"))
        (copy / f).write_text((copy / f).read_text() + "\n# edited\n")
        assert runtime.source_hash(copy) != runtime.source_hash()
        shutil.rmtree(copy)
