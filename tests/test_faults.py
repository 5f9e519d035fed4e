"""Faults inside softrender's pipeline: a stage that raises drops its batch whole (the framebuffer
is as it was before the batch), the error reaches the program as EngineError (a MemoryError as
GL_OUT_OF_MEMORY, as Mesa reports a failed allocation), and later calls draw what Mesa draws for the
same calls without the failed batch."""
from __future__ import annotations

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
    """raster_triangles writes its triangles, then fails: the pixels of its box come back."""
    _play(_before())
    before = _pixels()
    original = draw.raster_triangles

    def writes_then_fails(*args, **kwargs):
        original(*args, **kwargs)
        raise RuntimeError("after writing")
    monkeypatch.setattr(draw, "raster_triangles", writes_then_fails)
    _play(_failing_batch()[:6])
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
