"""The report: a few scenes' results into index.html, summary.json and PNGs, checked in Chromium.

Also the command line's handling of bad input (damaged traces, unknown scenes) and a replay of a
hand-written trace on llvmpipe, which checks that PNGs come out upright.
"""
from __future__ import annotations

import gzip
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from conformance import report, runner
from conformance.runner import EngineRun, SceneResult
from conformance.scenes import DEFAULT_RULE, Scene

ROOT = Path(__file__).resolve().parents[1]
FULL = (1 << 24) - 1


def _noop(gl, glu, glut):
    pass


def _gradient(h, w):
    """Red rises with x, green with the GL row (y up); blue marks the bottom row."""
    img = np.zeros((h, w, 4), np.uint8)
    img[..., 0] = (np.arange(w) * 255 // max(1, w - 1))[None, :]
    img[..., 1] = (np.arange(h) * 255 // max(1, h - 1))[:, None]
    img[0, :, 2] = 255
    img[..., 3] = 255
    return img


def _result(name, feature, test_color, ref_color, second_color=None, test_outputs=(), ref_outputs=(),
            test_error=None, depth=None, rule=None, reason=""):
    h, w = ref_color.shape[:2]
    scene = Scene(name, feature, _noop, w, h, dict(rule or DEFAULT_RULE), reason, True, f"{name} scene")
    depth = np.full((h, w), FULL, np.uint32) if depth is None else depth
    result = SceneResult(scene, Path(f"traces/{name}.jsonl"))
    info = {"renderer": "llvmpipe (LLVM 15.0.6, 256 bits)", "version": "4.5 (Compatibility Profile) Mesa 22.3.6"}
    if test_error:
        result.runs["softrender"] = EngineRun("softrender", False, test_error)
    else:
        result.runs["softrender"] = EngineRun("softrender", True, None, list(test_outputs), [5.0, 4.0, 6.0],
                                              {"renderer": "softrender"}, test_color, depth)
    result.runs["llvmpipe"] = EngineRun("llvmpipe", True, None, list(ref_outputs), [1.0, 2.0], info,
                                        ref_color, depth)
    second = ref_color if second_color is None else second_color
    result.runs["softpipe"] = EngineRun("softpipe", True, None, list(ref_outputs), [3.0], {}, second, depth)
    return runner.evaluate(result, None)


@pytest.fixture(scope="module")
def results():
    ref = _gradient(64, 64)
    close = ref.copy()
    close[5, 5, 0] ^= 1                                 # off by one: passes
    broken = ref.copy()
    broken[20:40, 10:30, :3] = 0                        # a black hole: fails
    spread = ref.copy()
    spread[0:3, :, 1] += 3
    wide = _gradient(48, 80)
    errors = [{"index": 4, "call": "glGetError", "value": 1280}]
    return [
        _result("tri_close", "triangles", close, ref, spread),
        _result("tri_broken", "triangles", broken, ref),
        _result("err_mismatch", "errors", ref, ref, test_outputs=[{"index": 4, "call": "glGetError", "value": 0}],
                ref_outputs=errors),
        _result("wide_crash", "errors", None, wide, test_error="ZeroDivisionError: division by zero"),
        _result("loose_rule", "lines", close, ref, rule={"frac_gt1": 0.01}, reason="measured: 0.8% on edges"),
    ]


def _sweep(results):
    """Sweep numbers (conformance/sweep.py) from the fixture's renders: softrender's picture as the
    exact setting, a copy with every other pixel's red channel off by 4 drawn 0.4 times as long
    as a cheaper one, softpipe's as the other implementation."""
    from conformance import sweep
    points = []
    for result in results:
        test, ref = result.runs["softrender"], result.runs["llvmpipe"]
        if not test.ok:
            continue
        rough = test.color.copy()
        rough[:, ::2, 0] = np.clip(rough[:, ::2, 0].astype(int) + 4, 0, 255).astype(np.uint8)
        cheap = EngineRun("softrender", True, None, [], [t * 0.4 for t in test.ms], {}, rough, test.depth)
        points += [sweep.point(result, "exact", test, ref), sweep.point(result, "affine", cheap, ref),
                   sweep.point(result, "softpipe", result.runs["softpipe"], ref)]
    return sweep.summary(points, {"exact": {}, "affine": {"perspective": False}})


@pytest.fixture(scope="module")
def built(results, tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    data = report.write_report(results, out, sweep=_sweep(results))
    return out, data


def test_sweep_section(built):
    out, data = built
    swept = data["sweep"]
    assert len(swept["points"]) == 4 * 3 and swept["front"]["frac_gt1"] == ["affine", "exact"]
    page = (out / "index.html").read_text()
    assert '<section id="sweep" data-points="12">' in page and page.count("<svg ") == 3
    assert (out / "sweep.html").read_text().count('class="pt"') == 3 * 12


def test_verdicts(results):
    by = {r.name: r for r in results}
    assert by["tri_close"].passed and by["loose_rule"].passed
    assert not by["tri_broken"].passed and any("frac_gt1" in r for r in by["tri_broken"].reasons)
    assert not by["err_mismatch"].passed and by["err_mismatch"].outputs_match is False
    assert not by["wide_crash"].passed
    assert any("ZeroDivisionError" in r for r in by["wide_crash"].reasons)
    assert by["tri_close"].spread.metrics["max_diff"] == 3


def test_summary_json_shape(built):
    out, data = built
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == json.loads(json.dumps(data))
    assert on_disk["mesa"] == {"version": "22.3.6", "renderer": "llvmpipe (LLVM 15.0.6, 256 bits)",
                               "gl_version": "4.5 (Compatibility Profile) Mesa 22.3.6"}
    keys = {"scene", "feature", "pass", "ssim", "flip", "frac_gt1", "frac_gt8", "max_diff",
            "depth_max_diff", "spread", "softrender_ms", "llvmpipe_ms"}
    for entry in on_disk["scenes"]:
        assert keys <= set(entry)
        assert {"ssim", "frac_gt1", "max_diff"} <= set(entry["spread"])
    by = {e["scene"]: e for e in on_disk["scenes"]}
    assert by["tri_close"]["pass"] is True and by["tri_close"]["frac_gt1"] == 0.0
    assert by["tri_close"]["softrender_ms"] == 5.0 and by["tri_close"]["llvmpipe_ms"] == 1.5
    assert by["wide_crash"]["pass"] is False and by["wide_crash"]["ssim"] is None
    assert "ZeroDivisionError" in by["wide_crash"]["errors"]["softrender"]
    assert by["loose_rule"]["rule_reason"] == "measured: 0.8% on edges"
    # bit-identical pixels, as the fixture made them: one pixel off in tri_close, a 20x20 hole
    assert by["tri_close"]["frac_exact"] == 4095 / 4096 and by["err_mismatch"]["frac_exact"] == 1.0
    assert by["tri_broken"]["frac_exact"] == (4096 - 400) / 4096 and by["wide_crash"]["frac_exact"] is None
    assert on_disk["exactness"] == {"pixels": 4 * 4096, "exact_pixels": 4095 + 3696 + 4096 + 4095,
                                    "frac_exact_pixels": (4095 + 3696 + 4096 + 4095) / (4 * 4096),
                                    "scenes_compared": 4, "scenes_exact": 1, "frac_exact_scenes": 0.25}
    # worst first: the failures lead
    assert [e["pass"] for e in on_disk["scenes"]][:3] == [False, False, False]


def test_images_are_upright_and_shown_enlarged(built):
    out, data = built
    png = Image.open(out / "img" / "tri_close.llvmpipe.png")
    assert png.size == (64, 64)                          # the framebuffer's own size
    pixels = np.asarray(png)
    assert pixels[-1, 10, 2] == 255 and pixels[0, 10, 2] == 0   # GL's bottom row is at the bottom
    assert pixels[0, 0, 1] == 255 and pixels[-1, 0, 1] == 0     # green rises upwards
    wide = Image.open(out / "img" / "wide_crash.llvmpipe.png")
    assert wide.size == (80, 48)
    page = (out / "index.html").read_text()
    # shown enlarged 4x, nearest neighbour (img.px is pixelated)
    assert '<img class="px" src="img/tri_close.llvmpipe.png" alt="llvmpipe" width="256" height="256">' in page
    assert 'src="img/wide_crash.llvmpipe.png" alt="llvmpipe" width="320" height="192">' in page
    assert "image-rendering: pixelated" in report.CSS
    for kind in ("softrender", "llvmpipe", "diff", "flip"):
        assert (out / "img" / f"tri_broken.{kind}.png").exists()
    # softpipe drew llvmpipe's picture there: one file serves both
    images = {e["scene"]: e["images"] for e in data["scenes"]}
    assert images["tri_broken"]["softpipe"] == "img/tri_broken.llvmpipe.png"
    assert not (out / "img" / "tri_broken.softpipe.png").exists()
    assert images["tri_close"]["softpipe"] == "img/tri_close.softpipe.png"
    assert "(the same picture as llvmpipe" in (out / "index.html").read_text()
    diff = np.asarray(Image.open(out / "img" / "tri_broken.diff.png"))
    assert diff[0, 0].tolist() == [0, 0, 0]               # equal pixels are black
    assert diff[64 - 30, 20].max() > 100                  # the hole stands out


def test_index_html_content(built, results):
    out, _ = built
    page = (out / "index.html").read_text()
    for r in results:
        assert f'id="{r.name}"' in page
    assert page.index('id="tri_broken"') < page.index('id="tri_close"')
    assert 'href="traces/tri_close.jsonl"' in page
    assert "Mesa 22.3.6" in page and "llvmpipe (LLVM 15.0.6" in page
    assert "measured: 0.8% on edges" in page
    assert "ZeroDivisionError" in page
    assert "Outputs differ" in page and "1280" in page


def test_table(results):
    text = report.table(results)
    lines = text.splitlines()
    assert lines[0].split()[:3] == ["feature", "scenes", "passed"]
    body = [line.split()[0] for line in lines[2:5]]
    assert body[0] == "errors" and set(body) == {"errors", "triangles", "lines"}
    assert "tri_broken" in text and "3 scene(s) failed" in text


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--disable-dev-shm-usage", "--virtual-time-budget=5000"]


@pytest.mark.skipif(_chromium() is None, reason="chromium is not installed (`bash run.sh test` installs it)")
def test_report_renders_in_chromium(built, tmp_path):
    out, _ = built
    url = (out / "index.html").resolve().as_uri()
    browser = _chromium()
    profile = tmp_path / "profile"
    dom = subprocess.run([browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
                         capture_output=True, text=True, timeout=120)
    assert dom.returncode == 0, dom.stderr[-2000:]
    expected = (out / "index.html").read_text().count("<img ")
    assert expected >= 15
    assert f'data-images="{expected}"' in dom.stdout, dom.stdout[:500]
    assert 'data-images-checked="ok"' in dom.stdout, "broken images: " + dom.stdout[:500]
    # every dot of the three speed-against-error panels drawn with a box on the page
    assert 'data-points-drawn="36"' in dom.stdout, dom.stdout[:500]

    # The page is mostly white text; rendered scene images add strongly coloured pixels. On a
    # loaded machine headless Chromium can take its screenshot before the images are painted
    # (seen once in a clean-clone run under load: 0.6% coloured pixels): up to three tries. The
    # window is tall enough to reach the first scenes' images below the summary tables.
    for attempt in range(3):
        shot = tmp_path / f"shot{attempt}.png"
        run = subprocess.run([browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", f"--screenshot={shot}",
                              "--window-size=1200,2400", url], capture_output=True, text=True, timeout=120)
        assert run.returncode == 0 and shot.exists(), run.stderr[-2000:]
        pixels = np.asarray(Image.open(shot).convert("RGB")).astype(int)
        assert pixels.shape[:2] == (2400, 1200)
        saturation = pixels.max(axis=-1) - pixels.min(axis=-1)
        if (saturation > 128).mean() > 0.01:
            break
    assert (saturation > 128).mean() > 0.01

    # the chart alone (sweep.html): each setting's colour is on the screen
    from conformance.sweep_report import COLOURS
    shot = tmp_path / "sweep.png"
    run = subprocess.run([browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", f"--screenshot={shot}",
                          "--window-size=1300,900", (out / "sweep.html").resolve().as_uri()],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and shot.exists(), run.stderr[-2000:]
    pixels = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    for setting in ("exact", "affine", "softpipe"):
        rgb = np.array([int(COLOURS[setting][k:k + 2], 16) for k in (1, 3, 5)])
        near = (np.abs(pixels - rgb).max(axis=-1) <= 6).sum()
        assert near > 100, (setting, near)        # the markers: a few hundred pixels each


# --------------------------------------------------------------------------------------------
# the command line

def _cli(*args, timeout=120):
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "conformance", *args], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=timeout)


@pytest.mark.parametrize("content, expect", [
    ('{"format": "softrender-trace", "version": 1, "width": 8, "height": 8}\n{"call": "glClear", "args": [\n',
     ":2: not JSON"),
    ("", "empty file"),
    ("hello\n", "header is not JSON"),
])
def test_replay_damaged_trace(tmp_path, content, expect):
    bad = tmp_path / "damaged.jsonl"
    bad.write_text(content)
    run = _cli("replay", str(bad), "--engine", "llvmpipe", "--out", str(tmp_path / "x.png"))
    assert run.returncode == 2, run.stderr
    assert str(bad) in run.stderr and expect in run.stderr
    assert "Traceback" not in run.stderr
    assert not (tmp_path / "x.png").exists()


def test_replay_damaged_compressed_trace(tmp_path):
    whole = gzip.compress(b'{"format": "softrender-trace", "version": 1, "width": 8, "height": 8}\n' * 50)
    bad = tmp_path / "cut.jsonl.gz"
    bad.write_bytes(whole[: len(whole) // 2])
    run = _cli("replay", str(bad), "--engine", "llvmpipe", "--out", str(tmp_path / "x.png"))
    assert run.returncode == 2 and str(bad) in run.stderr and "damaged gzip data" in run.stderr
    assert "Traceback" not in run.stderr and not (tmp_path / "x.png").exists()


def test_replay_missing_trace(tmp_path):
    run = _cli("replay", str(tmp_path / "nope.jsonl"), "--out", str(tmp_path / "x.png"))
    assert run.returncode == 2 and "nope.jsonl" in run.stderr and "Traceback" not in run.stderr


def test_run_unknown_scene(tmp_path):
    run = _cli("run", "--scene", "no_such_scene_anywhere", "--out", str(tmp_path))
    assert run.returncode == 2 and "no_such_scene_anywhere" in run.stderr
    assert "Traceback" not in run.stderr


@pytest.mark.parametrize("suffix", [".jsonl", ".jsonl.gz"])
def test_replay_writes_an_upright_png(tmp_path, suffix):
    # By hand: clear to black, then a red quad over the bottom half of the window (NDC y -1..0).
    lines = [{"format": "softrender-trace", "version": 1, "scene": "half", "feature": "test",
              "width": 8, "height": 6},
             {"call": "glClearColor", "args": [0.0, 0.0, 0.0, 1.0]},
             {"call": "glClear", "args": [0x4100]},
             {"call": "glColor3f", "args": [1.0, 0.0, 0.0]},
             {"call": "glBegin", "args": [7]},
             {"call": "glVertex2f", "args": [-1.0, -1.0]}, {"call": "glVertex2f", "args": [1.0, -1.0]},
             {"call": "glVertex2f", "args": [1.0, 0.0]}, {"call": "glVertex2f", "args": [-1.0, 0.0]},
             {"call": "glEnd", "args": []},
             {"call": "glGetError", "args": []}]
    trace = tmp_path / f"half{suffix}"
    text = "".join(json.dumps(line) + "\n" for line in lines).encode()
    trace.write_bytes(gzip.compress(text) if suffix.endswith(".gz") else text)
    png = tmp_path / "half.png"
    run = _cli("replay", str(trace), "--engine", "llvmpipe", "--out", str(png), "--outputs")
    assert run.returncode == 0, run.stderr[-3000:]
    pixels = np.asarray(Image.open(png))
    assert pixels.shape == (6, 8, 3)
    assert pixels[:3, :, 0].max() == 0           # top half black
    assert pixels[3:, :, 0].min() == 255         # bottom half red
    assert '"value": 0' in run.stdout            # the recorded glGetError


def test_run_command_end_to_end(tmp_path):
    from conformance.scenes import all_scenes

    scenes = all_scenes()
    if not scenes:
        pytest.skip("no scenes registered")
    chosen = scenes[0]
    out = tmp_path / "rep"
    run = _cli("run", "--scene", chosen.name, "--out", str(out), "--repeat", "1", "--no-progress", timeout=600)
    assert run.returncode in (0, 1), run.stderr[-3000:]
    data = json.loads((out / "summary.json").read_text())
    assert [s["scene"] for s in data["scenes"]] == [chosen.name]
    entry = data["scenes"][0]
    assert run.returncode == (0 if entry["pass"] else 1)
    assert data["mesa"]["version"] and "llvmpipe" in data["mesa"]["renderer"]
    assert (out / "traces" / f"{chosen.name}.jsonl.gz").exists() and entry["trace"].endswith(".jsonl.gz")
    assert (out / "index.html").exists()
    assert chosen.feature in run.stdout and "worst frac_gt1" in run.stdout


def test_twin_section(tmp_path):
    """A scene's twin (a Phong scene drawn Gouraud-shaded) in summary.json and index.html."""
    from conformance import metrics
    ref = _gradient(16, 16)
    result = _result("phong_like", "phong", ref, ref)
    gouraud = ref.copy()
    gouraud[..., 0] = 0
    result.twin = {"name": "phong_like_gouraud", "ms": 3.0, "trace": "traces/phong_like.twin.jsonl",
                   "metrics": metrics.compare(gouraud, ref).metrics}
    data = report.write_report([result], tmp_path)
    twin = data["scenes"][0]["twin"]
    assert twin["max_diff"] == 255 and twin["ms"] == 3.0 and twin["frac_gt8"] > 0.9
    html = (tmp_path / "index.html").read_text()
    assert "<h2>Phong beside Gouraud</h2>" in html and '<a href="#phong_like">' in html
