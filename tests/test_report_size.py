"""A report people can keep: compressed traces that every reader takes, raw arrays only for failing
scenes (or --keep-arrays), the bit-identical share of pixels against llvmpipe, and softrender's
profiled frame (pipeline paths, fragment keys, time per stage) in summary.json and the page.

The matrix here is three small scenes of default state (kernels the other scenes compile anyway).
"""
from __future__ import annotations

import gzip
import json
from pathlib import Path

import numpy as np
import pytest

from conformance import report, runner
from conformance.scenes import DEFAULT_RULE, Scene
from conformance.trace import Trace, TraceError, load

GL_TRIANGLES, GL_LINES, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT = 0x0004, 0x0001, 0x4000, 0x0100


def _quad(gl, glu, glut):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gl.glColor3f(1.0, 0.5, 0.25)
    gl.glRectf(-0.5, -0.5, 0.5, 0.5)


def _gradient(gl, glu, glut):
    """A smooth triangle in perspective, partly outside the frustum (clipped), and a line."""
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()                 # each replay of the frame starts from the same matrices
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-3.0, -1.0, -2.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(1.5, -1.5, -5.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(0.3, 2.0, -3.0)
    gl.glEnd()
    gl.glBegin(GL_LINES)
    gl.glVertex3f(-1.0, 0.9, -2.0)
    gl.glVertex3f(1.0, 0.7, -2.0)
    gl.glEnd()


SCENES = [
    Scene("size_quad", "report_size", _quad, 24, 16),
    Scene("size_gradient", "report_size", _gradient, 32, 24),
    # A rule no picture meets (SSIM is at most 1), so this scene fails whatever the engines draw.
    Scene("size_failing", "report_size", _gradient, 32, 24, dict(DEFAULT_RULE, ssim=1.5)),
]


@pytest.fixture(scope="module")
def matrix(pool, tmp_path_factory):
    if not {"softrender", "llvmpipe"} <= set(pool.engines):
        pytest.skip("the session pool has no softrender or llvmpipe worker")
    out = tmp_path_factory.mktemp("size-report")
    stale = out / "raw" / "size_quad.softrender.npz"      # an earlier run's arrays of a passing scene
    stale.parent.mkdir()
    stale.write_bytes(b"old")
    (out / "traces").mkdir()
    (out / "traces" / "size_quad.jsonl").write_text("old")
    results = runner.run_matrix(SCENES, out, pool, repeat=1, progress=False)
    data = report.write_report(results, out)
    return out, {r.name: r for r in results}, data


def test_traces_are_compressed_and_replayable(matrix):
    out, results, data = matrix
    names = sorted(p.name for p in (out / "traces").iterdir())
    assert names == [f"{s.name}.jsonl.gz" for s in sorted(SCENES, key=lambda s: s.name)]
    for entry in data["scenes"]:
        path = out / entry["trace"]
        assert entry["trace"].endswith(".jsonl.gz") and path.read_bytes()[:2] == b"\x1f\x8b"
        assert json.loads(gzip.decompress(path.read_bytes()).splitlines()[0])["scene"] == entry["scene"]
        assert load(path).calls and f'href="{entry["trace"]}"' in (out / "index.html").read_text()


def test_arrays_kept_only_for_the_failing_scene(matrix):
    out, results, data = matrix
    assert results["size_quad"].passed and results["size_gradient"].passed
    assert not results["size_failing"].passed
    kept = sorted(p.name for p in (out / "raw").iterdir())
    assert kept == [f"size_failing.{e}.npz" for e in sorted(results["size_failing"].runs)]
    by = {e["scene"]: e for e in data["scenes"]}
    assert sorted(by["size_failing"]["arrays"].values()) == [f"raw/{name}" for name in kept]
    assert by["size_quad"]["arrays"] == {}
    for path in (out / "raw").iterdir():
        run = results["size_failing"].runs[path.name.split(".")[1]]
        with np.load(path) as arrays:
            assert np.array_equal(arrays["color"], run.color) and np.array_equal(arrays["depth"], run.depth)


def test_report_size(matrix):
    out, _, _ = matrix
    sizes = report.report_size(out)
    assert sizes["total"] == sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    # The goal is the whole matrix (578 scenes) under 20 MB: 35 KB a scene. These small scenes
    # take less, the failing one's arrays included: compressed, below the 8 bytes per pixel and
    # engine of its colour and depth as read back.
    assert sizes["total"] < 3 * 35_000, sizes
    assert 0 < sizes["raw"] < 3 * 8 * 32 * 24, sizes


def test_exact_fraction_against_the_images(matrix):
    _, results, data = matrix
    by = {e["scene"]: e for e in data["scenes"]}
    pixels = exact = exact_scenes = 0
    for name, result in results.items():
        test, ref = result.runs["softrender"].color, result.runs["llvmpipe"].color
        same = np.all(test == ref, axis=-1)
        assert by[name]["frac_exact"] == pytest.approx(same.mean(), abs=0, rel=1e-12)
        pixels, exact, exact_scenes = pixels + same.size, exact + same.sum(), exact_scenes + same.all()
    overall = data["exactness"]
    assert overall["pixels"] == pixels and overall["exact_pixels"] == exact
    assert overall["frac_exact_pixels"] == pytest.approx(exact / pixels, rel=1e-12)
    assert overall["scenes_compared"] == 3 and overall["scenes_exact"] == exact_scenes


def test_profile_of_a_frame(matrix):
    out, results, data = matrix
    by = {e["scene"]: e for e in data["scenes"]}
    quad, gradient = by["size_quad"]["profile"], by["size_gradient"]["profile"]
    assert set(quad["ms"]) == {"vertex", "clip_assembly", "raster_fragment", "api_other"}
    assert quad["total_ms"] == pytest.approx(sum(quad["ms"].values()), abs=0.01)
    assert quad["paths"] == {"triangles": {"calls": 1, "primitives": 2}}       # glRectf: one quad
    assert gradient["paths"]["lines"] == {"calls": 1, "primitives": 1}
    assert gradient["paths"]["triangles"]["primitives"] >= 2       # clipped into a polygon's fan
    assert gradient["batches"].get("clipped", 0) >= 1 and not quad["batches"].get("clipped")
    assert quad["batches"]["lighting_off"] == quad["batches"]["batches"] == 1
    # The depth test is off: the default state's key writes colour and nothing else
    assert quad["fragment_keys"] == {"triangles": {"color_write=2": 1}}
    assert sorted(data["fragment_keys"]["triangles"]["color_write=2"]) == sorted(s.name for s in SCENES)
    page = (out / "index.html").read_text()
    assert "Pipeline variants" in page and 'class="profile"' in page and "bit-identical" in page


def test_float32_arrays_read_back_exactly(tmp_path):
    """float32 arrays are written as their shortest decimals; every value reads back bit for bit
    (NaN as NaN), the extremes and the sub-normals too."""
    bits = np.random.default_rng(1).integers(0, 1 << 32, 20000, dtype=np.uint64).astype(np.uint32)
    values = bits.view(np.float32)
    values = values[np.isfinite(values)]           # every exponent, sub-normals included
    edges = np.array([0.0, -0.0, 1e-45, -1e-45, 1.1754942e-38, 3.4028235e38, -3.4028235e38, 0.1, 1 / 3,
                      16777217.0, np.inf, -np.inf, np.nan], np.float32)
    array = np.concatenate([values, edges]).reshape(-1, 1)
    Trace("f", "f", 8, 8, [("glVertexPointer", (1, 0x1406, 0, array))]).save(tmp_path / "f.jsonl")
    back = load(tmp_path / "f.jsonl").calls[0][1][3]
    assert back.dtype == np.float32 and back.shape == array.shape
    finite = ~np.isnan(array)
    assert np.array_equal(back[finite].view(np.uint32), array[finite].view(np.uint32))
    assert np.isnan(back[~finite]).all() and (~finite).sum() == 1 and len(values) > 19000
    text = (tmp_path / "f.jsonl").read_text()
    assert '"0.1"' not in text and "0.1," in text            # 0.1, not 0.10000000149011612


def test_compressed_trace_round_trip_and_damage(tmp_path):
    trace = Trace("t", "f", 8, 8, [("glClearColor", (0.0, 0.5, float("nan"), 1.0)),
                                   ("glVertexPointer", (3, 0x1406, 0, np.arange(6, dtype=np.float32)))])
    trace.save(tmp_path / "t.jsonl.gz")
    trace.save(tmp_path / "t.jsonl")
    packed, plain = load(tmp_path / "t.jsonl.gz"), load(tmp_path / "t.jsonl")
    assert gzip.decompress((tmp_path / "t.jsonl.gz").read_bytes()) == (tmp_path / "t.jsonl").read_bytes()
    assert [c for c, _ in packed.calls] == [c for c, _ in plain.calls]
    assert np.array_equal(packed.calls[1][1][3], plain.calls[1][1][3])
    data = (tmp_path / "t.jsonl.gz").read_bytes()
    (tmp_path / "cut.jsonl.gz").write_bytes(data[: len(data) // 2])
    with pytest.raises(TraceError, match=r"cut\.jsonl\.gz: cannot read trace: damaged gzip data"):
        load(tmp_path / "cut.jsonl.gz")
    (tmp_path / "bad.jsonl.gz").write_bytes(data[:10] + b"\x00" * 20 + data[30:])
    with pytest.raises(TraceError, match=r"bad\.jsonl\.gz"):
        load(tmp_path / "bad.jsonl.gz")


def test_keep_arrays_on_request(matrix, tmp_path):
    _, results, _ = matrix
    passing = results["size_quad"]
    kept = runner.keep_raw_arrays(passing, tmp_path / "raw", keep_all=True)    # --keep-arrays
    assert sorted(kept) == sorted(passing.runs) and len(list((tmp_path / "raw").iterdir())) == len(kept)
    assert runner.keep_raw_arrays(passing, tmp_path / "raw") == {}      # a later run without it
    assert not list((tmp_path / "raw").iterdir())
