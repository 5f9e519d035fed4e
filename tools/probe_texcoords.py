"""Probe of the vertex stage's texture coordinates against Mesa's llvmpipe (OSMesa, in this
process): random vertices drawn as points in feedback mode (glFeedbackBuffer with
GL_3D_COLOR_TEXTURE returns each vertex's texture coordinates after texgen and the texture
matrix, and its colour after lighting), compared bit for bit with softrender's
pipeline/texcoord.py (and pipeline/lighting.py for the lit cases) on the same state.

    python tools/probe_texcoords.py [--quick] [--case NAME]

First every form of glTexCoord*, glMultiTexCoord* and glSecondaryColor* on both engines, with
extreme values: the current value each sets and the GL error must be equal; then the cut Mesa's
vbo makes where one of them is first called inside glBegin/glEnd (two quads, pixels equal); and
unlit GL_COLOR_SUM without textures (pixels equal). Then the cases:
the given coordinates passed through; a general texture matrix; OBJECT_LINEAR and
EYE_LINEAR planes on all four coordinates; SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP under
modelviews that rotate, scale and translate, with GL_NORMALIZE, GL_RESCALE_NORMAL or neither;
modes mixed per coordinate under a texture matrix; and lighting with a texgen that works in eye
space (Mesa's vertex program then lights in eye space too). Prints the identical share per case;
exits 1 when a value differs.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

F32 = np.float32
SIZE = 16
GL_S, GL_T, GL_R, GL_Q = 0x2000, 0x2001, 0x2002, 0x2003
COORDS = (GL_S, GL_T, GL_R, GL_Q)
GEN_ENABLES = (0x0C60, 0x0C61, 0x0C62, 0x0C63)
OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP, REFLECTION_MAP = 0x2401, 0x2400, 0x2402, 0x8511, 0x8512


def _rotation(rng) -> np.ndarray:
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q


def _modelview(rng, kind: str) -> np.ndarray:
    m = np.eye(4)
    if kind != "identity":
        m[:3, :3] = _rotation(rng)
        m[:3, 3] = rng.uniform(-2, 2, 3)
    if kind == "scaled":
        m[:3, :3] = m[:3, :3] @ np.diag(rng.uniform(0.3, 3.0, 3))
    return m.astype(F32)


CASES = {
    # name: (texgen modes per coordinate or None, texture matrix?, modelview kind, normal mode, lit)
    "passthrough": ((None,) * 4, False, "rigid", None, False),
    "texture_matrix": ((None,) * 4, True, "rigid", None, False),
    "object_linear": ((OBJECT_LINEAR,) * 4, False, "scaled", None, False),
    "eye_linear": ((EYE_LINEAR,) * 4, False, "scaled", None, False),
    "sphere_map": ((SPHERE_MAP, SPHERE_MAP, None, None), False, "rigid", None, False),
    "sphere_map_normalize": ((SPHERE_MAP, SPHERE_MAP, None, None), False, "scaled", "normalize", False),
    "sphere_map_rescale": ((SPHERE_MAP, SPHERE_MAP, None, None), False, "scaled", "rescale", False),
    "reflection_map": ((REFLECTION_MAP,) * 3 + (None,), False, "scaled", None, False),
    "normal_map": ((NORMAL_MAP,) * 3 + (None,), False, "scaled", "normalize", False),
    "mixed_with_matrix": ((OBJECT_LINEAR, EYE_LINEAR, REFLECTION_MAP, None), True, "scaled", "normalize", False),
    "lit_sphere_map": ((SPHERE_MAP, SPHERE_MAP, None, None), False, "rigid", None, "separate"),
    # lit in object space without the texgen (single colour, a directional light, a rigid
    # modelview): the eye-space texgen moves lighting to eye space
    "lit_eye_linear": ((EYE_LINEAR, EYE_LINEAR, None, None), False, "rigid", None, "single"),
}


def _case_data(rng, n, spec):
    modes, texmat, mv_kind, normal_mode, lit = spec
    return dict(
        modes=modes, lit=lit, normal_mode=normal_mode,
        positions=rng.uniform(-1, 1, (n, 3)).astype(F32),
        normals=rng.normal(size=(n, 3)).astype(F32),
        texcoords=rng.uniform(-3, 3, (n, 4)).astype(F32),
        planes=rng.uniform(-2, 2, (4, 4)).astype(F32),
        modelview=_modelview(rng, mv_kind),
        texture_matrix=(rng.uniform(-2, 2, (4, 4)).astype(F32) if texmat else None))


def _set_up(gl, data):
    """The same state through the same GL calls on either engine."""
    gl.glViewport(0, 0, SIZE, SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-8, 8, -8, 8, -8, 8)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for cap, on in ((gl.GL_NORMALIZE, data["normal_mode"] == "normalize"),
                    (gl.GL_RESCALE_NORMAL, data["normal_mode"] == "rescale"),
                    (gl.GL_LIGHTING, bool(data["lit"])), (gl.GL_LIGHT0, bool(data["lit"]))):
        (gl.glEnable if on else gl.glDisable)(cap)
    if data["lit"]:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR
                         if data["lit"] == "separate" else gl.GL_SINGLE_COLOR)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 0.8, 0.0))
        # shininess 0: llvmpipe's pow differs from an exact one (pipeline/lighting.py)
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 0.0)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.5, 0.4, 1.0))
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 4)
    gl.glEnable(gl.GL_TEXTURE_2D)
    for j, mode in enumerate(data["modes"]):       # planes set under the identity modelview
        if mode is None:
            continue
        gl.glTexGeni(COORDS[j], gl.GL_TEXTURE_GEN_MODE, mode)
        gl.glTexGenfv(COORDS[j], gl.GL_OBJECT_PLANE if mode == OBJECT_LINEAR else gl.GL_EYE_PLANE,
                      data["planes"][j])
        gl.glEnable(GEN_ENABLES[j])
    if data["texture_matrix"] is not None:
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadMatrixf(np.ascontiguousarray(data["texture_matrix"].T))
        gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixf(np.ascontiguousarray(data["modelview"].T))


def mesa_feedback(gl, data):
    """(texture coordinates (n, 4), colours (n, 4)) of each point as Mesa's feedback gives them."""
    n = len(data["positions"])
    buffer = gl.glFeedbackBuffer(n * 12 + 16, gl.GL_3D_COLOR_TEXTURE)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_POINTS)
    for p, nrm, tc in zip(data["positions"], data["normals"], data["texcoords"]):
        gl.glNormal3f(*(float(v) for v in nrm))
        gl.glTexCoord4f(*(float(v) for v in tc))
        gl.glVertex3f(*(float(v) for v in p))
    gl.glEnd()
    gl.glRenderMode(gl.GL_RENDER)
    values = np.asarray(buffer, dtype=F32)[:n * 12].reshape(n, 12)
    assert (values[:, 0] == gl.GL_POINT_TOKEN).all(), "a point was clipped away"
    return values[:, 8:12].copy(), values[:, 4:8].copy()


def softrender_values(data):
    """The same values from softrender's vertex stage."""
    import softrender
    from softrender import GL
    from softrender.pipeline.lighting import light_vertices
    from softrender.pipeline.texcoord import texture_coordinates
    from softrender.state.texture import enabled_units
    ctx = softrender.Context(SIZE, SIZE).make_current()
    _set_up(GL, data)
    n = len(data["positions"])
    positions = np.concatenate([data["positions"], np.ones((n, 1), F32)], axis=1)
    state = ctx.state
    coords = texture_coordinates(state, enabled_units(state), positions, data["normals"], {0: data["texcoords"]})
    colours = None
    if data["lit"]:
        state.light.flush_for_draw(state.color)     # the materials set, as a draw takes them
        colours, _ = light_vertices(state, positions, np.ones((n, 4), F32), data["normals"])
    return coords, colours


def run_case(name, n, seed):
    from reference.mesa import MesaEngine
    rng = np.random.default_rng(seed)
    data = _case_data(rng, n, CASES[name])
    engine = MesaEngine(SIZE, SIZE)
    try:
        _set_up(engine.gl, data)
        mesa_coords, mesa_colours = mesa_feedback(engine.gl, data)
    finally:
        engine.close()
    coords, colours = softrender_values(data)
    same = (coords.view(np.uint32) == mesa_coords.view(np.uint32)) | (np.isnan(coords) & np.isnan(mesa_coords))
    result = [(f"{name} texcoords", int(same.sum()), same.size, float(np.nanmax(np.abs(coords - mesa_coords))))]
    if colours is not None:
        # feedback gives the primary colour: lighting returns it apart from the secondary
        # (columns 4-6) while a texture is on
        lit = colours[:, :4]
        same_c = lit.view(np.uint32) == mesa_colours.view(np.uint32)
        result.append((f"{name} lit colours", int(same_c.sum()), same_c.size,
                       float(np.max(np.abs(lit - mesa_colours)))))
    return result


# -- the current values set by every form of the calls ------------------------------------------

_INTS = {"s": (32767, -32768, 7), "i": (2147483647, -2147483648, -3), "b": (127, -128, 5),
         "ub": (255, 0, 77), "us": (65535, 0, 1234), "ui": (4294967295, 0, 99)}
_FLOATS = (0.1, -2.5, 1e30, 3.0)


def attribute_calls():
    """(name, args, what it sets: a unit or "secondary") for every form, with extreme values."""
    calls = []
    for count in (1, 2, 3, 4):
        for suffix in ("f", "d", "i", "s"):
            values = tuple(_FLOATS[:count] if suffix in "fd" else _INTS[suffix][:count] + (1,) * (count - 3))[:count]
            if suffix == "d":
                values = (1e300,) + values[1:]          # beyond float: infinite, as C converts
            for vector in (False, True):
                args = (list(values),) if vector else values
                v = "v" if vector else ""
                calls.append((f"glTexCoord{count}{suffix}{v}", args, 0))
                for target in (0x84C0 + 3, 0x84C0 + 9, 0x1234):    # GL_TEXTURE3, beyond 7, no unit enum
                    calls.append((f"glMultiTexCoord{count}{suffix}{v}", (target,) + args, target & 7))
    for suffix in ("b", "s", "i", "f", "d", "ub", "us", "ui"):
        values = _FLOATS[:3] if suffix in ("f", "d") else _INTS[suffix]
        calls.append((f"glSecondaryColor3{suffix}", values, "secondary"))
        calls.append((f"glSecondaryColor3{suffix}v", (list(values),), "secondary"))
    return calls


def _mesa_current(gl, what):
    import ctypes
    from OpenGL import raw
    out = (ctypes.c_float * 16)()
    if what == "secondary":
        raw.GL.VERSION.GL_1_0.glGetFloatv(0x8459, out)
    else:
        gl.glActiveTexture(gl.GL_TEXTURE0 + what)
        raw.GL.VERSION.GL_1_0.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS, out)
        gl.glActiveTexture(gl.GL_TEXTURE0)
    return np.array(out[:4], dtype=F32)


def _softrender_current(gl, state, what):
    """As the query answers it; the secondary colour from the state, whole (PyOpenGL sizes
    GL_CURRENT_SECONDARY_COLOR's result 1)."""
    if what == "secondary":
        with np.errstate(over="ignore"):
            return np.array(state.current.secondary_color, dtype=F32)
    gl.glActiveTexture(gl.GL_TEXTURE0 + what)
    value = np.asarray(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), dtype=F32)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    return value


def run_queries():
    """Each call on both engines: the value it sets and the GL error, compared."""
    import softrender
    from softrender import GL
    from reference.mesa import MesaEngine
    engine = MesaEngine(SIZE, SIZE)
    mesa = []
    try:
        for name, args, what in attribute_calls():
            getattr(engine.gl, name)(*args)
            mesa.append((engine.gl.glGetError(), _mesa_current(engine.gl, what)))
    finally:
        engine.close()
    softrender.ERROR_CHECKING = False
    ctx = softrender.Context(SIZE, SIZE).make_current()
    same = total = 0
    for (name, args, what), (mesa_error, mesa_value) in zip(attribute_calls(), mesa):
        getattr(GL, name)(*args)
        error, value = GL.glGetError(), _softrender_current(GL, ctx.state, what)
        ok = error == mesa_error and (value.view(np.uint32) == mesa_value.view(np.uint32)).all()
        if not ok:
            print(f"  {name}{args}: softrender {value} error {error}, llvmpipe {mesa_value} error {mesa_error}")
        same, total = same + ok, total + 1
    return [("current values of every form", same, total, 0.0)]


# -- the cut where an attribute first appears inside glBegin/glEnd -------------------------------

CUT_ATTRIBUTES = {"glTexCoord2f": (0.5, 0.5), "glMultiTexCoord2f": (0x84C1, 0.5, 0.5),
                  "glSecondaryColor3f": (0.5, 0.5, 0.5)}


def _two_quads(gl, call):
    """Two smooth quads in one GL_QUADS block, the second clipped (which makes Mesa re-split the
    quads of its draw); `call` made between them, inside glBegin/glEnd."""
    gl.glViewport(0, 0, SIZE * 2, SIZE * 2)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)]
    gl.glBegin(gl.GL_QUADS)
    for corners in ([(-0.9, -0.9), (0.0, -0.9), (0.0, 0.9), (-0.9, 0.9)],
                    [(0.1, -0.5), (1.5, -0.5), (0.9, 0.5), (0.1, 0.5)]):
        for colour, corner in zip(colours, corners):
            gl.glColor3f(*colour)
            gl.glVertex2f(*corner)
        if call:
            getattr(gl, call)(*CUT_ATTRIBUTES[call])
            call = None
    gl.glEnd()
    data = gl.glReadPixels(0, 0, SIZE * 2, SIZE * 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data if isinstance(data, bytes) else np.asarray(data).tobytes(), np.uint8).copy()


def run_cuts():
    """Mesa's vbo draws the vertices before an attribute's first call inside glBegin/glEnd as a
    draw of their own: here the first quad then keeps its own split. Each attribute on both
    engines; the rows fail also when Mesa no longer shows the cut (softrender should follow)."""
    import softrender
    from softrender import GL
    from reference.mesa import MesaEngine
    rows = []
    pictures = {}
    for call in (None, *CUT_ATTRIBUTES):
        engine = MesaEngine(SIZE * 2, SIZE * 2)
        try:
            pictures["mesa", call] = _two_quads(engine.gl, call)
        finally:
            engine.close()
        softrender.Context(SIZE * 2, SIZE * 2).make_current()
        pictures["softrender", call] = _two_quads(GL, call)
    for call in CUT_ATTRIBUTES:
        cut_shows = bool((pictures["mesa", call] != pictures["mesa", None]).any())
        same = pictures["softrender", call] == pictures["mesa", call]
        rows.append((f"cut at the first {call}" + ("" if cut_shows else " (llvmpipe shows no cut)"),
                     int(same.sum()) if cut_shows else 0, same.size, 0.0))
    return rows


# -- unlit GL_COLOR_SUM without textures --------------------------------------------------------

_SUM_POINTS = [(-2, -2, -2), (2, -1.5, -4), (0, 2, -1.5), (-1, 1, -1.5), (1.5, 1.5, -3), (-1.5, 0, -2.5)]


def _color_sum_scene(gl, variant):
    """Two perspective triangles with GL_COLOR_SUM: the secondary colour per vertex (smooth or
    flat), the current one, or from a GL_UNSIGNED_BYTE array; sums past 1 included."""
    size = SIZE * 2
    gl.glViewport(0, 0, size, size)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_COLOR_SUM)
    gl.glShadeModel(gl.GL_FLAT if variant == "flat" else gl.GL_SMOOTH)
    colours = [(0.9 - 0.15 * i, 0.1 * i, 0.5, 1.0) for i in range(6)]
    secondary = [(0.07 * i, 0.5 - 0.05 * i, 0.9 if i % 2 else 0.1) for i in range(6)]
    if variant == "array":
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array(_SUM_POINTS, F32))
        gl.glColorPointer(4, gl.GL_FLOAT, 0, np.array(colours, F32))
        gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, (np.array(secondary) * 255).astype(np.uint8))
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 6)
    else:
        if variant == "current":
            gl.glSecondaryColor3f(0.3, 0.6, 0.9)
        gl.glBegin(gl.GL_TRIANGLES)
        for point, colour, second in zip(_SUM_POINTS, colours, secondary):
            gl.glColor4f(*colour)
            if variant != "current":
                gl.glSecondaryColor3f(*second)
            gl.glVertex3f(*point)
        gl.glEnd()
    data = gl.glReadPixels(0, 0, size, size, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data if isinstance(data, bytes) else np.asarray(data).tobytes(), np.uint8).copy()


def run_color_sum():
    """Unlit GL_COLOR_SUM without textures (the sum taken per vertex) against llvmpipe's
    fragment-stage sum: pixels equal."""
    import softrender
    from softrender import GL
    from reference.mesa import MesaEngine
    rows = []
    for variant in ("smooth", "flat", "current", "array"):
        engine = MesaEngine(SIZE * 2, SIZE * 2)
        try:
            mesa = _color_sum_scene(engine.gl, variant)
        finally:
            engine.close()
        softrender.Context(SIZE * 2, SIZE * 2).make_current()
        same = _color_sum_scene(GL, variant) == mesa
        drawn = bool(mesa.reshape(-1, 4)[:, :3].any(axis=1).sum() > 100)
        rows.append((f"colour sum, {variant} secondary colour" + ("" if drawn else " (nothing drawn)"),
                     int(same.sum()) if drawn else 0, same.size, 0.0))
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--case", action="append", choices=sorted(CASES))
    args = parser.parse_args(argv)
    from reference.mesa import configure
    configure("llvmpipe", "osmesa")
    n = 64 if args.quick else 1024
    failed = False
    results = [] if args.case else run_queries() + run_cuts() + run_color_sum()
    for seed, name in enumerate(args.case or CASES):
        results += run_case(name, n, seed)
    for label, same, total, worst in results:
        if True:
            print(f"{label}: {same} identical of {total} (max difference {worst:.3g})")
            failed |= same != total
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
