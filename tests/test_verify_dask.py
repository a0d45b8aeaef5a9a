"""`hydsize size --verify --scheduler` on a local Dask cluster on the loopback: the same
verification (designs, gains, metrics, robustness) as in one process.  Needs hydsize[dask];
marked cluster and slow."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from hydsize.cli import app

distributed = pytest.importorskip("distributed")
pytestmark = [pytest.mark.cluster, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]
ILLUSTRATIVE = str(ROOT / "docs" / "examples" / "illustrative-reservoir-catalog.toml")


def _without_times(doc: Any) -> Any:
    """The document without wall times (the one thing the executor may change)."""
    if isinstance(doc, dict):
        return {k: _without_times(v) for k, v in doc.items() if "wall_time" not in k}
    if isinstance(doc, list):
        return [_without_times(v) for v in doc]
    return doc


def test_verify_on_a_local_dask_cluster_equals_one_process() -> None:
    runner = CliRunner()
    args = ["size", "--example", "thesis", "--verify", "--catalog", ILLUSTRATIVE, "--json"]
    local = runner.invoke(app, [*args, "--jobs", "1"])
    assert local.exit_code == 0, local.stderr
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address="127.0.0.1:0") as cluster:
        dask = runner.invoke(app, [*args, "--scheduler", cluster.scheduler_address])
    assert dask.exit_code == 0, dask.stderr
    a = _without_times(json.loads(local.stdout)["verification"])
    b = _without_times(json.loads(dask.stdout)["verification"])
    assert a == b
    assert a["verified"] and len(a["designs"]) >= 1  # the same designs, whatever their count
