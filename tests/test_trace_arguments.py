"""Texture images in a trace: bytes, numpy arrays (any byte order) and nested lists are written to
a trace file and read back as the same data, so every engine is handed the image the scene gave."""
from __future__ import annotations

import numpy as np

from conformance.trace import CallbackRef, load, record


def _upload_forms(gl, glu, glut):
    image = np.arange(2 * 3 * 4, dtype=np.uint8).reshape(2, 3, 4)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    image.tobytes())
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    image.tolist())
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT,
                    (image.astype(np.uint16) * 257 + 1).astype(">u2"))
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 3, 2, 0, gl.GL_RGBA, gl.GL_FLOAT,
                    (image / 255.0).astype(np.float32)[:, ::2])


def test_texture_image_forms_round_trip(tmp_path):
    recorded = record(_upload_forms, "forms", "textures", 8, 8)
    recorded.save(tmp_path / "forms.jsonl")
    calls = load(tmp_path / "forms.jsonl").calls
    image = np.arange(24, dtype=np.uint8).reshape(2, 3, 4)
    array, raw, nested, big_endian, strided = (args[-1] for _, args in calls)
    assert array.dtype == np.uint8 and array.shape == (2, 3, 4) and np.array_equal(array, image)
    assert raw == image.tobytes()
    assert nested == image.tolist()
    # the byte order survives: the same bytes as the big-endian array the scene gave
    assert big_endian.dtype.str == ">u2"
    assert big_endian.tobytes() == (image.astype(np.uint16) * 257 + 1).astype(">u2").tobytes()
    assert strided.dtype == np.float32 and strided.shape == (2, 2, 4)
    assert np.array_equal(strided, (image / 255.0).astype(np.float32)[:, ::2])


def _objects_and_callbacks(gl, glu, glut):
    first, second = glu.gluNewQuadric(), glu.gluNewTess()
    glu.gluQuadricDrawStyle(first, glu.GLU_LINE)
    glu.gluTessCallback(second, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(second, glu.GLU_TESS_COMBINE, CallbackRef("nowhere_registered"))


def test_objects_and_callbacks_bind_per_replay(tmp_path):
    """A maker call's result reaches the calls that take it as a handle, in each replay anew; an
    engine function handed over as a callback comes back as that engine's own function."""
    import types
    import pytest
    from conformance.trace import Handle, bind, run_bound

    recorded = record(_objects_and_callbacks, "objects", "glu", 8, 8)
    recorded.save(tmp_path / "objects.jsonl")
    calls = load(tmp_path / "objects.jsonl").calls
    assert calls[2] == ("gluQuadricDrawStyle", (Handle(0), 100011))
    assert calls[3][1][0] == Handle(1) and calls[3][1][2] == CallbackRef("glVertex3dv")

    received = []
    gl = types.SimpleNamespace(glVertex3dv=lambda v: None)
    glu = types.SimpleNamespace(gluNewQuadric=object, gluNewTess=object,
                                gluQuadricDrawStyle=lambda q, s: received.append(q),
                                gluTessCallback=lambda t, w, f: received.append((t, f)))
    with pytest.raises(ValueError, match="nowhere_registered"):
        bind(load(tmp_path / "objects.jsonl"), gl, glu)
    calls.pop()
    replay = type(recorded)("objects", "glu", 8, 8, calls=calls)
    for _ in range(2):
        received.clear()
        assert run_bound(bind(replay, gl, glu)) == []
        quadric, (tess, vertex) = received
        assert type(quadric) is object and type(tess) is object and quadric is not tess
        assert vertex is gl.glVertex3dv


def test_replaying_bound_calls_again_uses_that_replay_objects():
    """The timed frames replay the same bound calls: each replay's calls take the objects its own
    makers made (the first replay's tessellator is deleted by then; libGLU would use freed memory)."""
    import types
    from conformance.trace import bind, run_bound

    def scene(gl, glu, glut):
        tess = glu.gluNewTess()
        glu.gluTessBeginPolygon(tess, None)
        glu.gluDeleteTess(tess)

    made, used = [], []
    glu = types.SimpleNamespace(gluNewTess=lambda: made.append(object()) or made[-1],
                                gluTessBeginPolygon=lambda t, d: used.append(t),
                                gluDeleteTess=lambda t: used.append(t))
    bound = bind(record(scene, "objects", "glu", 8, 8), types.SimpleNamespace(), glu)
    run_bound(bound)
    run_bound(bound)
    assert used == [made[0], made[0], made[1], made[1]]
