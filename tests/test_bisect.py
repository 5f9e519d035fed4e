"""`python -m conformance bisect`: the first call after which two engines part.

The planted deviations are real ones between real implementations:
- llvmpipe and softpipe break the tie of a pixel centre exactly on an edge in opposite ways
  (../shared MESA_RULES: a quad spanning 0.5..2.5 covers pixels {0, 1} on llvmpipe, {1, 2} on
  softpipe), so a quad with half-pixel corners is the one call of a trace where they differ;
- Mesa's glPopAttrib leaves the GL_LIGHTi enables as they are (tests/test_mesa_deviations.py),
  softrender restores them, so the first query of such an enable is where the two part.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conformance import bisect
from conformance.trace import Trace, TraceError, load

ROOT = Path(__file__).resolve().parents[1]
GL_QUADS, GL_PROJECTION, GL_MODELVIEW = 7, 0x1701, 0x1700
CLEAR_ALL = 0x4500


def _quad(x0, y0, x1, y1):
    return [("glVertex2f", (x0, y0)), ("glVertex2f", (x1, y0)), ("glVertex2f", (x1, y1)), ("glVertex2f", (x0, y1))]


def _pixel_space(size=16):
    return [("glClearColor", (0.0, 0.0, 0.0, 1.0)), ("glClear", (CLEAR_ALL,)),
            ("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()), ("glOrtho", (0, size, 0, size, -1, 1)),
            ("glMatrixMode", (GL_MODELVIEW,))]


def _save(tmp_path, calls, name="t"):
    trace = Trace(name, "bisect", 16, 16)
    trace.calls = calls
    path = tmp_path / f"{name}.jsonl"
    trace.save(path)
    return path


def _need(pool, *engines):
    missing = [e for e in engines if e not in pool.engines]
    if missing:
        pytest.skip(f"the session pool has no {', '.join(missing)} worker")


# aligned quads agree on every implementation; the half-pixel one is call HALF_PIXEL_VERTEX's quad
ALIGNED = [("glColor3f", (1.0, 0.0, 0.0)), ("glBegin", (GL_QUADS,)), *_quad(1, 1, 5, 5), ("glEnd", ()),
           ("glGetError", ()), ("glColor3f", (0.0, 1.0, 0.0)), ("glBegin", (GL_QUADS,)), *_quad(8, 8, 12, 12)]
HALF_PIXEL = _quad(10.5, 1.5, 12.5, 3.5)


def test_finds_the_vertex_that_completes_the_differing_quad(pool, tmp_path):
    """The half-pixel quad is the second of one glBegin/glEnd: its fourth vertex is the first call
    after which llvmpipe and softpipe differ (a prefix cut inside is closed with glEnd); a full
    overdraw afterwards hides it from the final picture, a checkpoint between still sees it."""
    _need(pool, "llvmpipe", "softpipe")
    calls = _pixel_space() + ALIGNED + HALF_PIXEL + [("glEnd", ()), ("glGetError", ()),
                                                     ("glColor3f", (0.0, 0.0, 1.0)), ("glRectf", (0, 0, 16, 16)),
                                                     ("glGetError", ())]
    planted = len(_pixel_space()) + len(ALIGNED) + 3
    result = bisect.bisect(pool, _save(tmp_path, calls), "llvmpipe", "softpipe", checkpoints=64)
    assert result.index == planted, (result.index, result.point)
    difference = result.point.difference
    # the two coverings of a 2x2 quad overlap in one pixel: 3 + 3 pixels differ
    assert (difference.colour, difference.depth, difference.stencil, difference.output) == (6, 0, 0, None)
    assert result.replays < len(calls) / 2
    assert result.groups[0] == "current" and all(row["equal"] for row in result.state)
    files = bisect.write_outputs(result, tmp_path / "out")
    assert {"llvmpipe", "softpipe", "diff", "json"} <= set(files)
    assert json.loads(Path(files["json"]).read_text())["index"] == planted


def test_a_difference_in_stencil_alone(pool, tmp_path):
    """Colour writes off, the half-pixel quad only replaces stencil values: found by the stencil."""
    _need(pool, "llvmpipe", "softpipe")
    calls = _pixel_space() + [("glEnable", (0x0B90,)), ("glStencilFunc", (0x0207, 1, 0xFF)),
                              ("glStencilOp", (0x1E00, 0x1E00, 0x1E01)), ("glColorMask", (0, 0, 0, 0)),
                              ("glBegin", (GL_QUADS,)), *_quad(1, 1, 5, 5), ("glEnd", ()),
                              ("glBegin", (GL_QUADS,)), *HALF_PIXEL, ("glEnd", ()), ("glGetError", ())]
    result = bisect.bisect(pool, _save(tmp_path, calls), "llvmpipe", "softpipe")
    assert calls[result.index] == HALF_PIXEL[-1] and result.index == len(calls) - 3
    assert (result.point.difference.colour, result.point.difference.stencil) == (0, 6)


def test_a_display_list_differs_where_it_is_called(pool, tmp_path):
    """Cuts inside the list's compile are not taken (nothing is drawn there): the glCallList is found."""
    _need(pool, "llvmpipe", "softpipe")
    calls = _pixel_space() + [("glNewList", (1, 0x1300)), *ALIGNED[8:], *HALF_PIXEL, ("glEnd", ()),
                              ("glEndList", ()), ("glGetError", ()), ("glCallList", (1,)), ("glGetError", ())]
    result = bisect.bisect(pool, _save(tmp_path, calls), "llvmpipe", "softpipe")
    assert calls[result.index] == ("glCallList", (1,)) and result.point.difference.colour == 6


def test_a_gl_error_read_only_later(pool, tmp_path):
    """softpipe's cube maps stop at 4096 (GL_INVALID_VALUE for 1024 at level 3), llvmpipe takes the
    size but cannot lay out the whole chain (GL_OUT_OF_MEMORY): the glTexImage2D is found, not the
    glGetError four calls later that first shows it."""
    _need(pool, "llvmpipe", "softpipe")
    calls = [("glClear", (CLEAR_ALL,)), ("glColor3f", (1.0, 0.0, 0.0)),
             ("glTexImage2D", (0x8515, 3, 0x1908, 1024, 1024, 0, 0x1908, 0x1401, None)),
             ("glColor3f", (0.0, 1.0, 0.0)), ("glMatrixMode", (GL_MODELVIEW,)), ("glLoadIdentity", ()),
             ("glGetError", ()), ("glGetError", ())]
    result = bisect.bisect(pool, _save(tmp_path, calls), "llvmpipe", "softpipe")
    assert result.index == 2
    row = result.point.difference.output
    assert (row["test"]["value"], row["ref"]["value"]) == (0x0505, 0x0501)
    assert result.groups == ["texture"]


def test_engines_that_never_differ(pool, tmp_path):
    _need(pool, "llvmpipe", "softpipe")
    path = _save(tmp_path, _pixel_space() + ALIGNED + [("glEnd", ()), ("glGetError", ())])
    result = bisect.bisect(pool, path, "llvmpipe", "softpipe")
    assert result.cut is None and result.replays == 1
    (line,) = bisect.report_lines(result, path)
    assert "never differ" in line and "every cut" in line


def test_a_query_after_mesa_s_pop_attrib(pool, tmp_path):
    """The pop itself changes nothing either engine shows; the first glIsEnabled(GL_LIGHT3) after
    it answers 1 on llvmpipe and 0 on softrender, and the lighting group's state says so."""
    _need(pool, "softrender", "llvmpipe")
    calls = [("glClear", (CLEAR_ALL,)), ("glPushAttrib", (0x2000,)), ("glEnable", (0x4003,)), ("glPopAttrib", ()),
             ("glGetError", ()), ("glGetIntegerv", (0x0B74,)), ("glIsEnabled", (0x4003,)), ("glGetError", ())]
    result = bisect.bisect(pool, _save(tmp_path, calls), "softrender", "llvmpipe")
    assert result.index == 6
    row = result.point.difference.output
    assert (row["test"]["value"], row["ref"]["value"]) == (0, 1)
    assert "lighting" in result.groups
    differing = [r["query"] for r in result.state if not r["equal"]]
    assert differing == ["glIsEnabled(GL_LIGHT3)"]


def test_cuts_avoid_open_blocks():
    calls = [("glNewList", (1, 0x1300)), ("glBegin", (4,)), ("glVertex2f", (0, 0)), ("glEnd", ()),
             ("glEndList", ()), ("glBegin", (0x1234,)), ("glBegin", (1,)), ("glVertex2f", (0, 0))]
    blocks = bisect.open_blocks(calls)
    assert blocks == [(False, False), (False, True), (True, True), (True, True), (False, True), (False, False),
                      (False, False), (True, False), (True, False)]
    closed = bisect.prefix_trace(Trace("t", "t", 4, 4, calls), 3, blocks).calls
    assert closed[-2:] == [("glEnd", ()), ("glEndList", ())]
    assert bisect.spread(list(range(1, 101)), 4) == [25, 50, 75, 100]


# --------------------------------------------------------------------------------------------
# damaged traces: one line naming the file, the line and the call

HEADER = '{"format": "softrender-trace", "version": 1, "width": 8, "height": 8}\n'


@pytest.mark.parametrize("body, expect", [
    ('{"call": "glClear", "args": [16384]}\n{"call": "glBegin", "args": [\n', ":3: not JSON"),
    ('{"call": "glClear", "args": [16384]}\n[1, 2]\n', ":3: not a call record"),
    ('{"args": [1]}\n', ":2: not a call record"),
    ('{"call": "glColor3f", "args": 1.0}\n', ":2: args of glColor3f must be a list"),
    ('{"call": "glVertexPointer", "args": [3, 5126, 0, {"ndarray": {"dtype": "float32", "shape": [3, 3], '
     '"data": [1, 2]}}]}\n', ":2: bad argument to glVertexPointer"),
    ('{"call": "gl-Clear", "args": []}\n', ":2: call name 'gl-Clear' is not an identifier"),
])
def test_damaged_trace_names_the_line_and_call(tmp_path, body, expect):
    bad = tmp_path / "damaged.jsonl"
    bad.write_text(HEADER + body)
    with pytest.raises(TraceError) as caught:
        load(bad)
    message = str(caught.value)
    assert message.startswith(str(bad)) and expect in message and "(call " in message
    assert "\n" not in message


def test_bisect_command_on_a_damaged_trace(tmp_path):
    bad = tmp_path / "damaged.jsonl"
    bad.write_text(HEADER + '{"call": "glClear", "args": [16384]}\n{"call": "glBeg')
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    run = subprocess.run([sys.executable, "-m", "conformance", "bisect", str(bad), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True, cwd=ROOT, env=env, timeout=120)
    assert run.returncode == 2
    assert run.stderr.strip().count("\n") == 0, run.stderr
    assert f"{bad}:3: not JSON" in run.stderr and "(call 1; a truncated file?)" in run.stderr
    assert not (tmp_path / "o").exists()


# --------------------------------------------------------------------------------------------
# the snapshot leaves GL as the trace left it; the report links failing scenes to bisect

def test_a_snapshot_changes_nothing_the_trace_sees(pool, tmp_path):
    """Pack alignment and row length, a red scale and a pending error survive a mid-replay read,
    and the read itself is unscaled: the queries after it answer as in a replay without it."""
    _need(pool, "softrender", "llvmpipe")
    calls = [("glClearColor", (1.0, 0.0, 0.0, 1.0)), ("glClear", (CLEAR_ALL,)), ("glPixelStorei", (0x0D05, 8)),
             ("glPixelStorei", (0x0D02, 3)), ("glPixelTransferf", (0x0D14, 0.5)), ("glEnable", (0x1234,)),
             ("glGetError", ()), ("glEnable", (0x1234,)),
             ("glGetIntegerv", (0x0D05,)), ("glGetIntegerv", (0x0D02,)), ("glGetFloatv", (0x0D14,)),
             ("glGetError", ())]
    path = _save(tmp_path, calls)
    for engine in ("softrender", "llvmpipe"):
        plain = pool.render(engine, path, tmp_path / f"{engine}.npz")
        read = pool.render(engine, path, tmp_path / f"{engine}-snap.npz", checkpoints=[8])
        assert plain["ok"] and read["ok"], (plain.get("error"), read.get("error"))
        assert read["outputs"] == plain["outputs"]
        assert [o["value"] for o in read["outputs"]][-4:] == [8, 3, 0.5, 0x0500]
        colour, depth, stencil = read["snapshots"][0]
        assert (colour[..., 0] == 255).all() and (depth == (1 << 24) - 1).all() and (stencil == 0).all()


def test_report_shows_the_bisect_command_for_a_failing_scene():
    from conformance import report, runner
    from conformance.runner import EngineRun, SceneResult
    from conformance.scenes import DEFAULT_RULE, Scene

    scene = Scene("broken", "t", lambda gl, glu, glut: None, 4, 4, dict(DEFAULT_RULE), "", True, "")
    black, white = np.zeros((4, 4, 4), np.uint8), np.full((4, 4, 4), 255, np.uint8)
    depth = np.zeros((4, 4), np.uint32)
    result = SceneResult(scene, Path("traces/broken.jsonl"))
    for engine, colour in (("softrender", black), ("llvmpipe", white), ("softpipe", white)):
        result.runs[engine] = EngineRun(engine, True, None, [], [1.0], {}, colour, depth)
    runner.evaluate(result, None)
    assert not result.passed
    expected = "python -m conformance bisect traces/broken.jsonl --tolerance 1 --depth-tolerance 2"
    assert report.scene_summary(result)["bisect"] == expected
    assert "bisect out/traces/broken.jsonl --tolerance 1" in report._scene_html(result, {}, "out")


def test_run_bisect_fills_in_failing_scenes(pool, tmp_path):
    """`run --bisect`: a failing scene (softpipe in the engine's place, the half-pixel quad) gets its
    bisect result, images under the report's bisect/ folder, shown on its section of the page."""
    _need(pool, "llvmpipe", "softpipe")
    from conformance import report
    from conformance.runner import EngineRun, SceneResult
    from conformance.scenes import DEFAULT_RULE, Scene

    calls = _pixel_space() + ALIGNED + HALF_PIXEL + [("glEnd", ()), ("glGetError", ())]
    (tmp_path / "traces").mkdir()
    path = _save(tmp_path / "traces", calls, "half_pixel")
    scene = Scene("half_pixel", "t", lambda gl, glu, glut: None, 16, 16, dict(DEFAULT_RULE), "", True, "")
    result = SceneResult(scene, path, test_engine="softpipe")
    for engine in ("softpipe", "llvmpipe"):
        result.runs[engine] = EngineRun(engine, True)
    bisect.bisect_failing([result], pool, tmp_path)
    found = result.bisect
    assert found["index"] == len(calls) - 3 and found["images"]["diff"] == "bisect/half_pixel/diff.png"
    assert (tmp_path / found["images"]["softpipe"]).exists()
    assert "First divergent call: <b>#" in report._scene_html(result, {}, str(tmp_path))
