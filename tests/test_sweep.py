"""softrender's speed/accuracy settings (Context options) against Mesa, and the sweep's numbers.

The settings change what they say: affine interpolation (perspective=False) draws a receding
textured quad differently from llvmpipe and a quad facing the eye exactly as llvmpipe;
lighting_rate="vertex" draws a GL_PHONG_WIN scene as llvmpipe's own Gouraud shading of the same
scene under GL_SMOOTH, and lighting_rate="pixel" a GL_SMOOTH scene as Mesa running the Phong
program of the scene's GL_PHONG_WIN form; a default context is llvmpipe's bit for bit. The sweep
(conformance/sweep.py) on two scenes and two settings: each point's metrics are what
metrics.compare gives for the pictures it saved, its ratio the two medians' quotient, and the
aggregates and fronts follow from the points.
"""
from __future__ import annotations

import statistics
from pathlib import Path

import numpy as np
import pytest

from conformance import metrics, runner, sweep
from conformance.scenes import select
from conformance.trace import record
from softrender.state.accuracy import Accuracy

CHECKER = "tex_checker_nearest_modulate"      # a quad facing the eye (left), one receding (right)
FACING_COLUMNS = slice(0, 56)                 # window columns of the facing quad (it spans 17-47)
PHONG = "phong_specular_sphere"


@pytest.fixture(scope="module")
def pool():
    with runner.open_pool(["softrender", "llvmpipe", "softpipe"]) as engines:
        yield engines


@pytest.fixture(scope="module")
def traces(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep-traces")
    paths = {}
    for scene in select(None, [CHECKER, PHONG]):
        paths[scene.name] = _saved(runner.record_scene(scene), out / f"{scene.name}.jsonl")
        if scene.twin is not None:
            twin = record(scene.twin, f"{scene.name}.twin", scene.feature, scene.width, scene.height,
                          scene.framebuffer)
            paths[f"{scene.name}.twin"] = _saved(twin, out / f"{scene.name}.twin.jsonl")
    return paths


def _saved(trace, path: Path) -> Path:
    trace.save(path)
    return path


def _color(pool, engine, trace, tmp_path, options=None):
    run = runner.render(pool, engine, trace, tmp_path / f"{engine}-{len(list(tmp_path.iterdir()))}.npz", 0,
                        options)
    assert run.ok, run.error
    return run.color


def test_options_are_checked():
    assert Accuracy().changed() == {}
    assert Accuracy(perspective=False).changed() == {"perspective": False}
    for bad in ({"perspective": 0}, {"color_planes": "float16"}, {"lighting_rate": "face"}):
        with pytest.raises(ValueError):
            Accuracy(**bad)


def test_affine_differs_on_a_receding_quad_only(pool, traces, tmp_path):
    ref = _color(pool, "llvmpipe", traces[CHECKER], tmp_path)
    exact = _color(pool, "softrender", traces[CHECKER], tmp_path)
    affine = _color(pool, "softrender", traces[CHECKER], tmp_path, {"perspective": False})
    assert metrics.channel_diff(exact, ref).max() == 0
    diff = metrics.channel_diff(affine, ref)
    assert diff[:, FACING_COLUMNS].max() == 0                 # facing the eye: w is constant
    receding = diff[:, FACING_COLUMNS.stop:]
    assert (receding > 8).mean() > 0.05, (receding > 8).mean()  # measured: 0.073 of the right part


def test_lighting_rate(pool, traces, tmp_path):
    twin = traces[f"{PHONG}.twin"]                    # the same calls under GL_SMOOTH
    phong_ref = _color(pool, "llvmpipe", traces[PHONG], tmp_path)       # Mesa running the Phong program
    gouraud_ref = _color(pool, "llvmpipe", twin, tmp_path)              # Mesa's fixed function
    vertex = _color(pool, "softrender", traces[PHONG], tmp_path, {"lighting_rate": "vertex"})
    pixel = _color(pool, "softrender", twin, tmp_path, {"lighting_rate": "pixel"})
    assert metrics.channel_diff(vertex, gouraud_ref).max() == 0
    assert metrics.channel_diff(pixel, phong_ref).max() == 0
    assert metrics.channel_diff(gouraud_ref, phong_ref).max() > 8      # the two really differ here


def test_sweep_numbers_are_the_comparisons(pool, traces, tmp_path):
    out = tmp_path / "rep"
    (out / "raw").mkdir(parents=True)
    results = []
    for scene in select(None, [CHECKER, "shade_ramp_8px"]):
        result = runner.SceneResult(scene, None)
        result.trace_path = _saved(runner.record_scene(scene), out / f"{scene.name}.jsonl")
        result.runs["llvmpipe"] = runner.EngineRun("llvmpipe", True)
        results.append(result)
    settings = sweep.choose(["affine"])
    assert list(settings) == ["exact", "affine"]
    data = sweep.run_sweep(results, out, pool, settings, repeat=2)
    assert len(data["points"]) == 2 * 3                  # softpipe, exact, affine per scene
    for p in data["points"]:
        tag = "softpipe" if p["setting"] == "softpipe" else p["setting"]
        with np.load(out / "raw" / f"{p['scene']}.sweep-{tag}.npz") as got, \
                np.load(out / "raw" / f"{p['scene']}.sweep-llvmpipe.npz") as ref:
            expected = metrics.compare(got["color"], ref["color"], got["depth"], ref["depth"]).metrics
        for key in sweep.METRICS:
            assert p[key] == pytest.approx(expected[key]), (p, key)
        assert p["ratio"] == pytest.approx(p["ms"] / p["reference_ms"])
    by = {(p["scene"], p["setting"]): p for p in data["points"]}
    assert by[(CHECKER, "exact")]["max_diff"] == 0 and by[(CHECKER, "affine")]["frac_gt1"] > 0.01
    for row in data["aggregate"]:
        mine = [p for p in data["points"] if p["setting"] == row["setting"]]
        assert row["median_ratio"] == pytest.approx(statistics.median(p["ratio"] for p in mine))
        assert row["mean_frac_gt1"] == pytest.approx(statistics.fmean(p["frac_gt1"] for p in mine))
    front = data["front"]["frac_gt1"]
    assert front[-1] == "exact" and "softpipe" not in front  # the most exact; softpipe is beside it
    assert set(data["features"]) == {"textures", "shading"}


def test_pareto_front():
    rows = [{"setting": "a", "median_ratio": 1.0, "mean_e": 0.5}, {"setting": "b", "median_ratio": 2.0, "mean_e": 0.1},
            {"setting": "c", "median_ratio": 3.0, "mean_e": 0.2}, {"setting": "d", "median_ratio": 0.5, "mean_e": 0.5}]
    assert sweep.pareto(rows, "mean_e") == ["d", "b"]
