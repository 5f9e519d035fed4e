"""The hard-case scenes (conformance/scenes/hard_cases.py) never write a pixel derived from a NaN
or infinite value, and replay without an exception.

The matrix compares what they draw with Mesa; this checks what a comparison of 8-bit pixels
cannot see: whether a pixel came from non-finite arithmetic. Every primitive that reaches a
rasterizer with a non-finite window coordinate, 1/w or varying at one of its vertices is drawn
alone first, into the framebuffer as it is at that moment: it must leave colour, depth and
stencil untouched (Mesa drops such primitives; a softrender kernel that let them through would
write whatever the float-to-integer conversion of NaN gives). Then the whole call runs as usual.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from conformance import engines, runner  # noqa: E402
from conformance.scenes import select  # noqa: E402
from softrender.pipeline import draw  # noqa: E402

SCENES = select(features=["hard_cases"])


def _non_finite(win, vary, prims):
    """Which primitives (rows of vertex indices) have a non-finite value at a vertex."""
    bad_vertex = ~(np.isfinite(win).all(axis=1) & np.isfinite(vary).all(axis=1))
    return bad_vertex[prims].reshape(len(prims), -1).any(axis=1)


class NonFiniteWatch:
    """Wraps draw's three rasterizer entry points; `writes` lists the calls whose non-finite
    primitives, drawn alone, changed the framebuffer, and `seen` counts such primitives."""

    def __init__(self, monkeypatch, fb_of):
        self.fb_of, self.writes, self.seen = fb_of, [], 0
        for name, wrap in (("raster_triangles", self._triangles), ("raster_lines", self._lines),
                           ("raster_points", self._points)):
            monkeypatch.setattr(draw, name, wrap(getattr(draw, name)))

    def _check(self, kind, draw_alone):
        fb = self.fb_of()
        before = (fb.color.copy(), fb.depth.copy(), fb.stencil.copy())
        draw_alone()
        after = (fb.color, fb.depth, fb.stencil)
        if any(not np.array_equal(a, b) for a, b in zip(before, after)):
            self.writes.append(kind)
            for target, saved in zip(after, before):
                target[...] = saved

    def _triangles(self, original):
        def wrapped(tris, win, vary, *args, **kwargs):
            bad = _non_finite(win, vary, tris)
            if bad.any():
                self.seen += int(bad.sum())
                self._check("triangle", lambda: original(np.ascontiguousarray(tris[bad]), win, vary,
                                                         *args, **kwargs))
            return original(tris, win, vary, *args, **kwargs)
        return wrapped

    def _lines(self, original):
        def wrapped(win, vary, segs, *args):
            bad = _non_finite(win, vary, segs)
            if bad.any():
                self.seen += int(bad.sum())
                # stippled lines read one reset flag per segment (argument 5)
                alone = list(args)
                if len(alone[4]):
                    alone[4] = np.ascontiguousarray(alone[4][bad])
                self._check("line", lambda: original(win, vary, np.ascontiguousarray(segs[bad]), *alone))
            return original(win, vary, segs, *args)
        return wrapped

    def _points(self, original):
        def wrapped(win, vary, sizes, *args):
            bad = _non_finite(win, vary, np.arange(len(win))[:, None])
            if bad.any():
                self.seen += int(bad.sum())
                alone = np.concatenate([sizes[:1], sizes[1:][bad]]) if len(sizes) > 1 else sizes
                self._check("point", lambda: original(np.ascontiguousarray(win[bad]),
                                                      np.ascontiguousarray(vary[bad]), alone, *args))
            return original(win, vary, sizes, *args)
        return wrapped


@pytest.mark.parametrize("scene", SCENES, ids=[s.name for s in SCENES])
def test_no_pixel_from_non_finite_values(scene, monkeypatch):
    engine = engines.open_engine("softrender", scene.width, scene.height, scene.framebuffer)
    watch = NonFiniteWatch(monkeypatch, lambda: engine.context.framebuffer)
    result = engines.render(engine, runner.record_scene(scene))
    raised = [o for o in result.outputs if "raised" in o]
    assert not raised, f"{scene.name} raised: {raised[:3]}"
    assert not watch.writes, (f"{scene.name}: {len(watch.writes)} rasterizer calls wrote pixels from "
                              f"non-finite primitives ({sorted(set(watch.writes))})")


def test_the_watch_sees_non_finite_primitives(monkeypatch):
    """The check can fail: a scene with a vertex at (0, 0, 0, 0), which no clip plane removes,
    sends primitives with NaN window coordinates to the rasterizers (which must drop them), and
    a planted write is caught and undone."""
    scene = next(s for s in SCENES if s.name == "hard_bad_w_and_z")
    engine = engines.open_engine("softrender", scene.width, scene.height, scene.framebuffer)
    watch = NonFiniteWatch(monkeypatch, lambda: engine.context.framebuffer)
    engines.render(engine, runner.record_scene(scene))
    assert watch.seen > 0

    planted = NonFiniteWatch(monkeypatch, lambda: engine.context.framebuffer)
    fb = engine.context.framebuffer
    planted._check("planted", lambda: fb.color.__setitem__((0, 0), 7))
    assert planted.writes == ["planted"] and fb.color[0, 0, 0] != 7
