"""`python -m conformance run --cluster ADDRESS`: the matrix's work units on a local Dask cluster
of several worker processes, gathered back into one report."""
from __future__ import annotations

import json

import pytest

pytest.importorskip("distributed")

from distributed import LocalCluster  # noqa: E402

from conformance import cli, report, runner  # noqa: E402

SCENES = ["prim_triangles", "depth_mask"]


def test_matrix_on_a_local_dask_cluster(tmp_path):
    scenes = cli.select_scenes([], SCENES)
    engines = runner.pool_engines()
    with LocalCluster(n_workers=3, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=40) as cluster:
        with runner.open_pool(engines, 300, cluster=cluster.scheduler_address) as pool:
            assert pool.workers() == 3
            results = runner.run_matrix(scenes, tmp_path, pool, repeat=0, progress=False, keep_arrays=True)
    data = report.write_report(results, tmp_path)
    assert {s["scene"]: s["verdict"] for s in data["scenes"]} == {name: "pass" for name in SCENES}
    # The units were spread over the cluster's worker processes and came back into the report.
    where = {run.info.get("cluster_worker") for r in results for run in r.runs.values()}
    assert None not in where and len(where) >= 2, where
    for name in SCENES:
        for engine in engines:
            assert (tmp_path / "raw" / f"{name}.{engine}.npz").exists()
    assert (tmp_path / "index.html").exists()


def test_an_unreachable_scheduler_is_a_usage_error(tmp_path, capsys, monkeypatch):
    from conformance import cluster
    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 2.0)
    status = cli.main(["run", "--scene", SCENES[0], "--cluster", "tcp://127.0.0.1:9", "--out", str(tmp_path),
                       "--no-progress"])
    assert status == 2 and "cannot use the cluster at tcp://127.0.0.1:9" in capsys.readouterr().err
