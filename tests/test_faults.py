"""Faults inside softrender's pipeline: a stage that raises drops its batch whole (the framebuffer
is as it was before the batch), the error reaches the program as EngineError (a MemoryError as
GL_OUT_OF_MEMORY, as Mesa reports a failed allocation), and later calls draw what Mesa draws for the
same calls without the failed batch."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

import softrender
from conformance import metrics, runner
from conformance.scenes import DEFAULT_RULE
from conformance.trace import Trace
from softrender import GL
from softrender.pipeline import draw

W = H = 24
GL_TRIANGLES, GL_LINES, GL_QUADS = 0x0004, 0x0001, 0x0007


def _before():
    return [("glClearColor", (0.1, 0.1, 0.3, 1.0)), ("glClear", (0x4100,)), ("glEnable", (0x0B71,)),
            ("glColor3f", (1.0, 0.5, 0.0)), ("glBegin", (GL_TRIANGLES,)), ("glVertex2f", (-0.9, -0.9)),
            ("glVertex2f", (0.2, -0.9)), ("glVertex2f", (-0.9, 0.3)), ("glEnd", ()), ("glFinish", ())]


def _failing_batch():
    """A triangle, then lines, in one batch: the triangles' run is drawn before the lines' fails."""
    return [("glColor3f", (0.0, 1.0, 0.0)), ("glBegin", (GL_TRIANGLES,)), ("glVertex2f", (-0.5, -0.5)),
            ("glVertex2f", (0.9, -0.5)), ("glVertex2f", (0.2, 0.9)), ("glEnd", ()),
            ("glBegin", (GL_LINES,)), ("glVertex2f", (-1.0, 0.0)), ("glVertex2f", (1.0, 0.5)), ("glEnd", ())]


def _after():
    return [("glColor3f", (0.2, 0.6, 1.0)), ("glBegin", (GL_QUADS,)), ("glVertex2f", (0.0, 0.0)),
            ("glVertex2f", (0.8, 0.1)), ("glVertex2f", (0.9, 0.9)), ("glVertex2f", (0.1, 0.8)), ("glEnd", ()),
            ("glBegin", (GL_LINES,)), ("glVertex2f", (-1.0, 0.7)), ("glVertex2f", (1.0, -0.7)), ("glEnd", ()),
            ("glFinish", ())]


def _play(calls):
    for name, args in calls:
        getattr(GL, name)(*args)


def _pixels():
    color = np.frombuffer(bytes(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)), np.uint8)
    depth = np.asarray(GL.glReadPixels(0, 0, W, H, GL.GL_DEPTH_COMPONENT, GL.GL_UNSIGNED_INT), np.uint32)
    return color.reshape(H, W, 4).copy(), depth.reshape(H, W) >> 8


@pytest.fixture
def ctx():
    checking = softrender.ERROR_CHECKING
    softrender.ERROR_CHECKING = True        # PyOpenGL's default (engines.SoftrenderEngine turns it off)
    context = softrender.Context(W, H).make_current()
    yield context
    softrender.ERROR_CHECKING = checking


def _raising_after_the_first(original):
    """A stage that draws its first call, then raises in every later one."""
    calls = []

    def stage(*args, **kwargs):
        calls.append(1)
        if len(calls) > 1:
            raise ValueError("a stage failing on purpose")
        return original(*args, **kwargs)
    return stage


def _mesa(pool, tmp_path, calls):
    trace = Trace("faults", "faults", W, H)
    trace.calls += calls
    trace.save(tmp_path / "faults.jsonl")
    answer = pool.render(runner.REFERENCE, tmp_path / "faults.jsonl", tmp_path / "faults.npz")
    assert answer["ok"], answer.get("error")
    return answer


def test_a_failing_stage_drops_its_batch_and_later_draws_match_mesa(ctx, pool, tmp_path, monkeypatch):
    if runner.REFERENCE not in pool.engines:
        pytest.skip("the session pool has no llvmpipe worker")
    _play(_before())
    before = _pixels()
    drawn = []
    original = draw.raster_triangles

    def triangles(*args, **kwargs):
        drawn.append(1)
        return original(*args, **kwargs)

    def lines(*args, **kwargs):
        raise ValueError("a stage failing on purpose")
    monkeypatch.setattr(draw, "raster_triangles", triangles)
    monkeypatch.setattr(draw, "_draw_lines", lines)
    _play(_failing_batch())
    with pytest.raises(softrender.EngineError, match="a stage failing on purpose") as raised:
        GL.glFinish()        # the triangles' run is drawn, then the lines' stage raises: none of it stays
    assert drawn and isinstance(raised.value.__cause__, ValueError)
    after_failure = _pixels()
    assert (after_failure[0] == before[0]).all() and (after_failure[1] == before[1]).all()
    monkeypatch.undo()
    assert GL.glGetError() == GL.GL_NO_ERROR
    _play(_after())
    color, depth = _pixels()
    mesa = _mesa(pool, tmp_path, _before() + _after())
    compared = metrics.compare(color, mesa["color"], depth, mesa["depth"])
    assert not metrics.check_rule(compared.metrics, DEFAULT_RULE, True), compared.metrics
    assert not (color == before[0]).all()        # the later draws drew


def test_a_partly_written_triangle_run_is_put_back(ctx, monkeypatch):
    """raster_triangles writes its triangles, then fails, in a batch that writes in two steps
    (triangles, then lines): the pixels of its box come back. (A batch of one rasterizer call
    keeps none: its kernels write after every step of it that can raise.)"""
    _play(_before())
    before = _pixels()
    original = draw.raster_triangles

    def writes_then_fails(*args, **kwargs):
        original(*args, **kwargs)
        raise RuntimeError("after writing")
    monkeypatch.setattr(draw, "raster_triangles", writes_then_fails)
    _play(_failing_batch())
    with pytest.raises(softrender.EngineError):
        GL.glFinish()
    after = _pixels()
    assert (after[0] == before[0]).all() and (after[1] == before[1]).all()


def test_memory_error_in_a_stage_is_gl_out_of_memory(ctx, monkeypatch):
    def no_memory(*args, **kwargs):
        raise MemoryError
    _play(_before())
    before = _pixels()
    monkeypatch.setattr(draw, "raster_triangles", no_memory)
    softrender.ERROR_CHECKING = False
    _play(_failing_batch()[:6] + [("glFinish", ())])
    assert GL.glGetError() == GL.GL_OUT_OF_MEMORY
    softrender.ERROR_CHECKING = True
    _play(_failing_batch()[:6])
    with pytest.raises(softrender.GLError) as raised:
        GL.glFinish()
    assert raised.value.err == GL.GL_OUT_OF_MEMORY
    monkeypatch.undo()
    assert (_pixels()[0] == before[0]).all()
    _play(_failing_batch()[:6] + [("glFinish", ())])
    assert not (_pixels()[0] == before[0]).all()        # drawing works again


def _million_call_trace(path, blocks=250_000):
    """A trace of over a million calls: short GL_LINES blocks, a glFlush after every 200. Returns
    the path and the number of calls."""
    header = {"format": "softrender-trace", "version": 1, "scene": "million", "feature": "faults",
              "width": W, "height": H}
    calls = 0
    with open(path, "w") as f:
        f.write(json.dumps(header) + "\n")
        f.write('{"call": "glClear", "args": [16640]}\n')
        for i in range(blocks):
            x = (i % 97) / 48.5 - 1.0
            f.write('{"call": "glBegin", "args": [1]}\n'
                    f'{{"call": "glVertex2f", "args": [{x}, -1.0]}}\n'
                    f'{{"call": "glVertex2f", "args": [{-x}, 1.0]}}\n'
                    '{"call": "glEnd", "args": []}\n' + ('{"call": "glFlush", "args": []}\n' if i % 200 == 199 else ""))
            calls += 4 + (i % 200 == 199)
        f.write('{"call": "glGetError", "args": []}\n')
    return path, calls + 2


def _peak_rss(pid) -> int:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    raise AssertionError("no VmHWM")


# Calls of the long trace: a million takes minutes on a loaded 2-core machine (README quotes that
# run); the suite streams 50,000 with the streaming threshold lowered to match.
LONG_TRACE_BLOCKS = int(os.environ.get("FAULTS_LONG_TRACE_BLOCKS", 12_500))


def test_a_long_trace_replays_in_bounded_memory(tmp_path):
    """The workers stream a long trace from its file: their peak memory grows by far less than the
    file's size (loaded whole, a worker's peak grows by about 8.5 times its file's size: 369 MiB
    for a million calls, 43 MiB, on softrender and on llvmpipe, measured; streamed, by 1 MiB)."""
    from conformance.pool import EnginePool
    from conformance.trace import Trace
    small = Trace("small", "faults", W, H)
    small.calls += [("glClear", (0x4100,)), ("glBegin", (GL_LINES,)), ("glVertex2f", (-1.0, -1.0)),
                    ("glVertex2f", (1.0, 1.0)), ("glEnd", ())]
    small.save(tmp_path / "small.jsonl")
    big, calls = _million_call_trace(tmp_path / "million.jsonl", LONG_TRACE_BLOCKS)
    size = big.stat().st_size
    growth = {}
    env = {**os.environ, "CONFORMANCE_STREAM_FROM_BYTES": str(1 << 20)}
    with EnginePool(["softrender", runner.REFERENCE], timeout_s=900, env=env) as pool:
        for engine in pool.engines:
            assert pool.render(engine, tmp_path / "small.jsonl", tmp_path / f"small.{engine}.npz")["ok"]
            (pid,) = pool.pids(engine)
            before = _peak_rss(pid)
            answer = pool.render(engine, big, tmp_path / f"million.{engine}.npz")
            assert answer["ok"], answer.get("error")
            assert answer["outputs"] == [{"index": calls - 1, "call": "glGetError", "value": 0}]
            assert (answer["color"] != answer["color"][0, 0]).any()       # lines were drawn
            growth[engine] = _peak_rss(pid) - before
    print(f"{calls}-call trace: {size / 2**20:.1f} MiB file; peak RSS growth "
          + ", ".join(f"{e} {g / 2**20:.1f} MiB" for e, g in growth.items()))
    for engine, grown in growth.items():
        assert grown < size, (engine, grown, size)


def test_reads_past_the_framebuffer_match_mesa(pool, tmp_path):
    """glReadPixels clips to the framebuffer as Mesa does (the rest of PyOpenGL's zeroed array is
    left alone, pixel transfer or not), so softrender packs only the part inside."""
    if runner.REFERENCE not in pool.engines or "softrender" not in pool.engines:
        pytest.skip("the session pool has no softrender or llvmpipe worker")
    trace = Trace("reads", "faults", W, H)
    trace.calls += [("glClearColor", (0.25, 0.5, 0.75, 1.0)), ("glClear", (0x4100,)),
                    ("glReadPixels", (-3, 20, 8, 9, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)),
                    ("glReadPixels", (-40, -40, 100, 90, GL.GL_RGB, GL.GL_FLOAT)),
                    ("glPixelTransferf", (GL.GL_RED_BIAS, 0.5)),
                    ("glReadPixels", (20, -2, 6, 5, GL.GL_RGBA, GL.GL_FLOAT)),
                    ("glReadPixels", (-1, -1, 3, 3, GL.GL_DEPTH_COMPONENT, GL.GL_FLOAT)),
                    ("glGetError", ())]
    trace.save(tmp_path / "reads.jsonl")
    answers = {e: pool.render(e, tmp_path / "reads.jsonl", tmp_path / f"reads.{e}.npz")
               for e in ("softrender", runner.REFERENCE)}
    for answer in answers.values():
        assert answer["ok"], answer.get("error")
    assert metrics.outputs_match(answers["softrender"]["outputs"], answers[runner.REFERENCE]["outputs"])
    assert len(answers["softrender"]["outputs"]) == 5


def test_a_read_larger_than_memory_is_gl_out_of_memory(ctx):
    """PyOpenGL would allocate the array (numpy's MemoryError, or a lazily zeroed array whose copy
    into bytes ends in an out-of-memory kill); softrender refuses it first."""
    huge = 1 << 20                                     # 4 TiB of RGBA
    with pytest.raises(softrender.GLError) as raised:
        GL.glReadPixels(0, 0, huge, huge, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert raised.value.err == GL.GL_OUT_OF_MEMORY
    assert GL.glGetError() == GL.GL_NO_ERROR
    softrender.ERROR_CHECKING = False
    assert GL.glReadPixels(0, 0, huge, huge, GL.GL_RGBA, GL.GL_FLOAT) is None
    assert GL.glGetError() == GL.GL_OUT_OF_MEMORY
    assert len(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)) == W * H * 4
