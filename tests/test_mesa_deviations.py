"""Where Mesa 22.3 deviates from the OpenGL specification, softrender follows the specification.

Each case draws on llvmpipe and on softrender and checks both against a value derived from the
spec: llvmpipe must still show its deviation (so the test notices when a Mesa update fixes it and
softrender should follow), and softrender must show the specified value. The random-sequence
comparison (`python -m conformance fuzz`) meets these cases as its "image | alpha only" class.

Mesa's vbo keeps a "size" per vertex attribute, the number of components the vertex buffer stores:
- when glColor3* is the first colour call inside glBegin/glEnd, the vertices of the primitive in
  progress that the vbo copies into its new vertex layout get the current colour with three
  components, so their alpha reads as 1.0 instead of the current alpha (OpenGL: a vertex takes the
  current colour, all four components, when it is given);
- after glColor4*, glColor3*, glColor4* inside one glBegin/glEnd, a later glColor3* keeps the last
  alpha instead of setting it to 1.0 (vbo_exec_fixup_vertex lowers the active size to 3 and never
  raises it again, so the alpha is no longer reset). OpenGL: glColor3 sets alpha to 1.0;
- a GL_LINE_LOOP whose vertex format grows twice inside one glBegin/glEnd (each first glColor or
  glNormal inside, and a glVertex with more components than before, grows it) loses a segment.

Mesa's glPopAttrib restores only the groups whose state changed since the matching glPushAttrib
(ctx->PopAttribState, reset to 0 at each push and set back to the value before the push at each
pop), and some groups only in part. OpenGL restores every group the push saved, whole:
- an outer glPopAttrib misses the changes made after a nested glPushAttrib;
- popping GL_ENABLE_BIT leaves the GL_LIGHTi enables as they are;
- popping GL_HINT_BIT leaves GL_GENERATE_MIPMAP_HINT and GL_FRAGMENT_SHADER_DERIVATIVE_HINT;
- popping GL_FOG_BIT leaves GL_FOG_COORD_SRC.

Mesa's edge flag array (glEdgeFlagPointer) is read wrongly by llvmpipe's draw path: in polygon
mode GL_POINT or GL_LINE the flags it finds are not the array's (measured: with all ones, only
some corners or none show, the pattern changing from one context to the next, with glDrawArrays,
glDrawElements and any stride). OpenGL: vertex v takes element v.

Mesa's glCopyTexImage1D/2D with glReadBuffer(GL_NONE) dereferences the missing read renderbuffer
and crashes (signal 11); OpenGL, and Mesa's own glCopyTexSubImage, give GL_INVALID_OPERATION.
"""
from __future__ import annotations

import numpy as np
import pytest

from conformance.trace import Trace

GL_POINTS, GL_LINE_STRIP, GL_TRIANGLES = 0x0000, 0x0003, 0x0004
SIZE = 32


def _draw(pool, tmp_path, calls):
    """Colour (upright, RGBA) of `calls` on softrender and llvmpipe, after a clear to (0, 0, 0, 0)."""
    missing = [e for e in ("softrender", "llvmpipe") if e not in pool.engines]
    if missing:
        pytest.skip(f"the session pool has no {', '.join(missing)} worker")
    trace = Trace("mesa-deviation", "mesa-deviation", SIZE, SIZE)
    trace.calls = [("glClearColor", (0.0, 0.0, 0.0, 0.0)), ("glClear", (0x4100,))] + calls
    path = tmp_path / "trace.jsonl"
    trace.save(path)
    colours = {}
    for engine in ("softrender", "llvmpipe"):
        answer = pool.render(engine, path, tmp_path / f"{engine}.npz")
        assert answer.get("ok"), answer.get("error")
        colours[engine] = answer["color"]
    return colours


def _alphas_along_row(colour):
    """The alpha of every drawn pixel, left to right (the cases draw on one row)."""
    drawn = np.argwhere(colour[..., :3].max(axis=-1) > 0)
    return [int(colour[y, x, 3]) for y, x in sorted(map(tuple, drawn), key=lambda p: p[1])]


def test_first_colour3_inside_begin_end_drops_the_copied_vertex_alpha(pool, tmp_path):
    """A line strip from a vertex with the current colour (alpha 0.2) to one after glColor3f:
    OpenGL interpolates alpha from 0.2 to 1.0 along the line; llvmpipe draws alpha 1.0 all along."""
    calls = [("glColor4f", (1.0, 1.0, 1.0, 0.2)), ("glBegin", (GL_LINE_STRIP,)),
             ("glVertex2f", (-0.9, 0.1)), ("glColor3f", (1.0, 1.0, 1.0)), ("glVertex2f", (0.9, 0.1)),
             ("glEnd", ())]
    colours = _draw(pool, tmp_path, calls)
    mesa, ours = _alphas_along_row(colours["llvmpipe"]), _alphas_along_row(colours["softrender"])
    assert mesa and set(mesa) == {255}, f"llvmpipe no longer shows the deviation: {mesa}"
    # the spec: alpha runs from 0.2 (51) towards 1.0 (255), rising pixel by pixel
    assert len(ours) == len(mesa) and ours == sorted(ours) and ours[0] < 80 and ours[-1] > 200, ours


def test_colour3_after_colour4_keeps_the_stale_alpha(pool, tmp_path):
    """Four points given with glColor4f(alpha 0.2), glColor3f, glColor4f(alpha 0.6), glColor3f:
    OpenGL gives alphas 0.2, 1.0, 0.6, 1.0 (51, 255, 153, 255); llvmpipe gives the last point 153."""
    calls = [("glBegin", (GL_POINTS,))]
    for x, colour in ((-0.75, ("glColor4f", (1.0, 1.0, 1.0, 0.2))), (-0.25, ("glColor3f", (1.0, 1.0, 1.0))),
                      (0.25, ("glColor4f", (1.0, 1.0, 1.0, 0.6))), (0.75, ("glColor3f", (1.0, 1.0, 1.0)))):
        calls += [colour, ("glVertex2f", (x, 0.0))]
    calls.append(("glEnd", ()))
    colours = _draw(pool, tmp_path, calls)
    spec = [round(a * 255) for a in (0.2, 1.0, 0.6, 1.0)]
    assert _alphas_along_row(colours["llvmpipe"]) == spec[:3] + [spec[2]], "llvmpipe no longer deviates"
    assert _alphas_along_row(colours["softrender"]) == spec


def test_line_loop_loses_a_segment_when_its_vertex_format_grows_twice(pool, tmp_path):
    """A GL_LINE_LOOP whose vertex format grows twice inside glBegin/glEnd (a first glNormal, then
    a glVertex4 after glVertex3 calls): llvmpipe leaves out the segment drawn across the second
    growth. With lighting off neither call changes what OpenGL draws, so the picture must be that
    of the same loop given with glVertex4f alone, which llvmpipe draws whole."""
    corners = [(0.0, -1.0, -1.0), (0.251, -0.792, 0.0), (-0.81, -0.181, 0.415), (0.926, -0.088, 0.365)]
    grows = [("glBegin", (0x0002,)), ("glVertex3f", corners[0]), ("glVertex3f", corners[1]),
             ("glVertex3f", corners[2]), ("glNormal3f", (-1.0, 0.0, 0.0)),
             ("glVertex4f", corners[3] + (1.0,)), ("glEnd", ())]
    plain = [("glBegin", (0x0002,))] + [("glVertex4f", c + (1.0,)) for c in corners] + [("glEnd", ())]
    grown = _draw(pool, tmp_path, grows)
    (tmp_path / "plain").mkdir()
    whole = _draw(pool, tmp_path / "plain", plain)
    drawn = lambda colour: colour[..., :3].max(axis=-1) > 0   # noqa: E731
    assert drawn(grown["llvmpipe"]).sum() < drawn(whole["llvmpipe"]).sum(), "llvmpipe no longer deviates"
    assert np.array_equal(grown["softrender"], whole["llvmpipe"])


def test_listed_line_loop_differs_when_its_vertex_format_grows(pool, tmp_path):
    """Found by the fuzzer (seed 1, sequence 106 shrunk; 118, 137, 168, 200, 228 of the same class): a two-vertex
    GL_LINE_LOOP compiled into a display list, its second vertex a glVertex4f after a glVertex3f
    (the saved vertex format grows), then called: llvmpipe's picture differs from that of the same
    list given with glVertex4f alone. OpenGL: the w of 1.0 changes nothing, so the two pictures
    are the same, which softrender draws."""
    v0, v1 = (-0.517, -0.165, -0.068), (0.32, 0.507, 0.812)

    def listed(first):
        return [("glNewList", (1, 0x1300)), ("glBegin", (0x0002,)), first, ("glVertex4f", v1 + (1.0,)),
                ("glEnd", ()), ("glEndList", ()), ("glCallList", (1,))]
    grown = _draw(pool, tmp_path, listed(("glVertex3f", v0)))
    (tmp_path / "plain").mkdir()
    whole = _draw(pool, tmp_path / "plain", listed(("glVertex4f", v0 + (1.0,))))
    assert not np.array_equal(grown["llvmpipe"], whole["llvmpipe"]), "llvmpipe no longer deviates"
    assert np.array_equal(grown["softrender"], whole["llvmpipe"])


GL_ALL_ATTRIB_BITS, GL_CURRENT_BIT, GL_ENABLE_BIT, GL_HINT_BIT, GL_FOG_BIT = 0xFFFFFFFF, 0x1, 0x2000, 0x8000, 0x80


def _outputs(pool, tmp_path, calls):
    """The outputs (query results, errors) of replaying `calls` on softrender and on llvmpipe."""
    missing = [e for e in ("softrender", "llvmpipe") if e not in pool.engines]
    if missing:
        pytest.skip(f"the session pool has no {', '.join(missing)} worker")
    trace = Trace("mesa-deviation", "mesa-deviation", SIZE, SIZE)
    trace.calls = calls
    path = tmp_path / "trace.jsonl"
    trace.save(path)
    outputs = {}
    for engine in ("softrender", "llvmpipe"):
        answer = pool.render(engine, path, tmp_path / f"{engine}.npz")
        assert answer.get("ok"), answer.get("error")
        outputs[engine] = answer["outputs"]
    return outputs


def _query(pool, tmp_path, calls):
    """The value of the last query of `calls` on softrender and on llvmpipe."""
    return {engine: [o["value"] for o in out if "value" in o][-1]
            for engine, out in _outputs(pool, tmp_path, calls).items()}


@pytest.mark.parametrize("calls, query, spec, mesa", [
    # GL_DEPTH_FUNC changed inside a nested push of GL_CURRENT_BIT: the outer pop must restore GL_LESS
    ([("glPushAttrib", (GL_ALL_ATTRIB_BITS,)), ("glPushAttrib", (GL_CURRENT_BIT,)),
      ("glDepthFunc", (0x0204,)), ("glPopAttrib", ()), ("glPopAttrib", ())],
     ("glGetIntegerv", (0x0B74,)), 0x0201, 0x0204),
    ([("glPushAttrib", (GL_ENABLE_BIT,)), ("glEnable", (0x4003,)), ("glPopAttrib", ())],
     ("glIsEnabled", (0x4003,)), 0, 1),
    ([("glPushAttrib", (GL_HINT_BIT,)), ("glHint", (0x8192, 0x1102)), ("glPopAttrib", ())],
     ("glGetIntegerv", (0x8192,)), 0x1100, 0x1102),
    ([("glPushAttrib", (GL_HINT_BIT,)), ("glHint", (0x8B8B, 0x1101)), ("glPopAttrib", ())],
     ("glGetIntegerv", (0x8B8B,)), 0x1100, 0x1101),
    ([("glPushAttrib", (GL_FOG_BIT,)), ("glFogi", (0x8450, 0x8451)), ("glPopAttrib", ())],
     ("glGetIntegerv", (0x8450,)), 0x8452, 0x8451),
], ids=["nested-push", "enable-bit-lights", "hint-bit-mipmap", "hint-bit-derivative", "fog-bit-coord-src"])
def test_pop_attrib_restores_what_the_push_saved(pool, tmp_path, calls, query, spec, mesa):
    """The state after the pop, read back: the value before the push (spec) on softrender, the
    value set inside (Mesa's deviation) on llvmpipe."""
    values = _query(pool, tmp_path, calls + [query])
    assert values["llvmpipe"] == mesa, f"llvmpipe no longer deviates: {values['llvmpipe']}"
    assert values["softrender"] == spec

def test_edge_flag_array_flags_only_even_vertices(pool, tmp_path):
    """Two triangles from glDrawArrays in GL_POINT mode with an edge flag array of all ones:
    OpenGL draws all six corners; llvmpipe leaves some or all of them out."""
    GL_FRONT_AND_BACK, GL_POINT, GL_FLOAT, GL_UNSIGNED_BYTE = 0x0408, 0x1B00, 0x1406, 0x1401
    GL_VERTEX_ARRAY, GL_EDGE_FLAG_ARRAY, GL_PROJECTION, GL_MODELVIEW = 0x8074, 0x8079, 0x1701, 0x1700
    corners = np.array([(2.5, 2.5), (26.5, 2.5), (2.5, 26.5), (10.5, 10.5), (28.5, 12.5), (12.5, 28.5)],
                       dtype=np.float32)
    calls = [("glMatrixMode", (GL_PROJECTION,)), ("glLoadIdentity", ()),
             ("glOrtho", (0.0, float(SIZE), 0.0, float(SIZE), -1.0, 1.0)),
             ("glMatrixMode", (GL_MODELVIEW,)), ("glLoadIdentity", ()),
             ("glPolygonMode", (GL_FRONT_AND_BACK, GL_POINT)), ("glColor3f", (1.0, 0.0, 0.0)),
             ("glEnableClientState", (GL_VERTEX_ARRAY,)), ("glVertexPointer", (2, GL_FLOAT, 0, corners)),
             ("glEnableClientState", (GL_EDGE_FLAG_ARRAY,)),
             ("glEdgeFlagPointer", (0, np.ones(6, dtype=np.uint8))),
             ("glDrawArrays", (GL_TRIANGLES, 0, 6))]
    colours = _draw(pool, tmp_path, calls)

    def shown(colour):     # rows bottom-up, as GL counts them
        return [int(colour[int(y), int(x), 0] > 0) for x, y in corners]
    assert shown(colours["llvmpipe"]) != [1] * 6, "llvmpipe no longer deviates"
    assert shown(colours["softrender"]) == [1] * 6


@pytest.mark.parametrize("copy", [("glCopyTexImage2D", (0x0DE1, 0, 0x1907, 0, 0, 4, 4, 0)),
                                  ("glCopyTexImage1D", (0x0DE0, 0, 0x1908, 0, 0, 4, 0))],
                         ids=["2d", "1d"])
def test_copy_tex_image_without_a_read_buffer(pool, tmp_path, copy):
    """glCopyTexImage after glReadBuffer(GL_NONE): OpenGL gives GL_INVALID_OPERATION (no colour
    buffer to read, as Mesa itself gives for glCopyTexSubImage, tested in the buffers scene);
    Mesa 22.3 reads the missing renderbuffer and its process dies (signal 11)."""
    missing = [e for e in ("softrender", "llvmpipe") if e not in pool.engines]
    if missing:
        pytest.skip(f"the session pool has no {', '.join(missing)} worker")
    trace = Trace("mesa-deviation", "mesa-deviation", SIZE, SIZE)
    trace.calls = [("glReadBuffer", (0,)), copy, ("glGetError", ())]
    path = tmp_path / "trace.jsonl"
    trace.save(path)
    mesa = pool.render("llvmpipe", path, tmp_path / "llvmpipe.npz")
    assert not mesa["ok"] and mesa.get("failure") == "crash", f"llvmpipe no longer crashes: {mesa}"
    ours = pool.render("softrender", path, tmp_path / "softrender.npz")
    assert ours.get("ok"), ours.get("error")
    assert [o["value"] for o in ours["outputs"] if "value" in o] == [0x0502]


def _errors(pool, tmp_path, calls):
    """The glGetError values of `calls` on softrender and llvmpipe, in order."""
    return {engine: [r.get("value") for r in out if r.get("call") == "glGetError"]
            for engine, out in _outputs(pool, tmp_path, calls).items()}


def test_end_list_after_a_compiled_primitive_whose_format_grew(pool, tmp_path):
    """Found by the fuzzer (seed 1, sequence 9, shrunk): in GL_COMPILE_AND_EXECUTE, a glColor4f
    after the first vertex of a primitive (the saved vertex format grows) leaves Mesa believing the
    primitive open after its glEnd, so glEndList is GL_INVALID_OPERATION ("inside glBegin/End"),
    and so is a glCallList there (sequence 88). OpenGL: glEnd closed it; glEndList ends the list
    with no error."""
    GL_POLYGON, GL_COMPILE_AND_EXECUTE = 0x0009, 0x1301
    calls = [("glNewList", (1, GL_COMPILE_AND_EXECUTE)), ("glGetError", ()), ("glBegin", (GL_POLYGON,)),
             ("glVertex3s", (-1, 0, -1)), ("glColor4f", (0.066, 0.986, 0.903, 0.162)), ("glEnd", ()),
             ("glGetError", ()), ("glEndList", ()), ("glGetError", ())]
    errors = _errors(pool, tmp_path, calls)
    assert errors["llvmpipe"] == [0, 0, 0x0502], f"llvmpipe no longer deviates: {errors['llvmpipe']}"
    assert errors["softrender"] == [0, 0, 0]


COPY_DEPTH_TRIGGERS = {      # calls before glCopyPixels(GL_DEPTH) after which llvmpipe uses the current colour
    "colour_inside_begin_end": [("glBegin", (0x0009,)), ("glColor3f", (1.0, 0.0, 0.0)),
                                ("glVertex2d", (0.367, 0.558)), ("glEnd", ()), ("glGetError", ())],
    "compile_and_execute": [("glColor3f", (1.0, 0.0, 0.0)), ("glNewList", (2, 0x1301)), ("glGetError", ())],
}


@pytest.mark.parametrize("trigger", list(COPY_DEPTH_TRIGGERS))
def test_copy_pixels_of_depth_take_the_current_colour(pool, tmp_path, trigger):
    """Found by the fuzzer (seed 1, sequences 41 and 53 shrunk; 82, 87 of the same class): glCopyPixels(GL_DEPTH)
    fragments take the current raster colour (OpenGL 2.1 4.3.3, as glDrawPixels of
    GL_DEPTH_COMPONENT); after a colour given inside glBegin/glEnd (a one-vertex polygon, which
    draws nothing), or a glColor then glNewList(GL_COMPILE_AND_EXECUTE), llvmpipe gives them the
    current colour. The raster position is never set, so the raster colour is its initial
    (1, 1, 1, 1) while the current colour is red."""
    calls = COPY_DEPTH_TRIGGERS[trigger] + [("glCopyPixels", (0, 0, 8, 8, 0x1801)), ("glGetError", ())]
    colours = _draw(pool, tmp_path, calls)
    for engine, expected in (("llvmpipe", (255, 0, 0)), ("softrender", (255, 255, 255))):
        drawn = colours[engine][..., :3].reshape(-1, 3)
        drawn = {tuple(int(c) for c in p) for p in drawn if p.any()}
        assert drawn == {expected}, f"{engine}: {drawn}"
