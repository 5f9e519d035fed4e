"""Points and lines against Mesa's llvmpipe, rendered in the same test run.

Every case is drawn alone on llvmpipe (OSMesa, 24-bit depth, glOrtho over the viewport and an
identity modelview, so vertex coordinates are window coordinates) and through raster_points /
raster_lines with the same window coordinates. The set of pixels written must be identical,
colours within 1 per channel and depth within 2 (24-bit units).

Mesa runs in a subprocess (this file, run as a script) so that PyOpenGL's platform choice and the
Gallium driver stay out of the test process. Coordinates are multiples of 1/4096 in a 64x64
framebuffer, so Mesa's float32 transform reproduces them exactly.
"""
import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

W = H = 64
GRID = 4096.0           # coordinates are multiples of 1/GRID
CLEAR_DEPTH = 0xFFFFFF

POINTS, LINES, LINE_STRIP, LINE_LOOP = "points", "lines", "line_strip", "line_loop"
NO_RESETS = np.zeros(0, np.uint8)      # no stipple


def case(mode, xyzw, colors, size=1.0, flat=False, viewport=None, scissor=None, name="",
         fb=(W, H), fbo=False, smooth=False, stipple=None):
    """xyzw: (n, 4) window x, y, z in [0, 1] and clip w (the colour interpolation weight).
    x, y and z are rounded to multiples of 1/GRID. fb: framebuffer (width, height); fbo: draw
    into a GL framebuffer object instead of OSMesa's own buffer; smooth: GL_POINT_SMOOTH /
    GL_LINE_SMOOTH; stipple: (factor, pattern) with GL_LINE_STIPPLE on."""
    xyzw = np.array(xyzw, np.float64).reshape(-1, 4)
    xyzw[:, :3] = np.round(xyzw[:, :3] * GRID) / GRID
    return dict(mode=mode, xyzw=xyzw,
                colors=np.asarray(colors, np.float32), size=float(size), flat=bool(flat),
                viewport=viewport or (0, 0) + tuple(fb), scissor=scissor, name=name,
                fb=tuple(fb), fbo=bool(fbo), smooth=bool(smooth), stipple=stipple)


# ---------------------------------------------------------------------------------------------
# Mesa side (subprocess)

def _mesa_render(cases):
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")
    from OpenGL import GL as gl, osmesa
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    buffers = {}
    fbos = {}
    info = None
    prims = {POINTS: gl.GL_POINTS, LINES: gl.GL_LINES, LINE_STRIP: gl.GL_LINE_STRIP,
             LINE_LOOP: gl.GL_LINE_LOOP}
    out = []
    current = None
    for c in cases:
        fw, fh = c["fb"]
        if current != (fw, fh):
            buffers[fw, fh] = np.zeros((fh, fw, 4), np.uint8)
            assert osmesa.OSMesaMakeCurrent(ctx, buffers[fw, fh], gl.GL_UNSIGNED_BYTE, fw, fh)
            current = (fw, fh)
            fbos.clear()
        if info is None:
            info = {"renderer": gl.glGetString(gl.GL_RENDERER).decode(),
                    "version": gl.glGetString(gl.GL_VERSION).decode()}
        if c["fbo"]:
            if (fw, fh) not in fbos:
                fbo = gl.glGenFramebuffers(1)
                gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
                for fmt, att in ((gl.GL_RGBA8, gl.GL_COLOR_ATTACHMENT0),
                                 (gl.GL_DEPTH24_STENCIL8, gl.GL_DEPTH_STENCIL_ATTACHMENT)):
                    rb = gl.glGenRenderbuffers(1)
                    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rb)
                    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, fmt, fw, fh)
                    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, att, gl.GL_RENDERBUFFER, rb)
                assert (gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER)
                        == gl.GL_FRAMEBUFFER_COMPLETE)
                fbos[fw, fh] = fbo
            gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbos[fw, fh])
        else:
            gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glDepthFunc(gl.GL_LESS)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClearDepth(1.0)
        vx, vy, vw, vh = c["viewport"]
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glViewport(0, 0, fw, fh)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glViewport(vx, vy, vw, vh)
        if c["scissor"] is not None:
            gl.glEnable(gl.GL_SCISSOR_TEST)
            gl.glScissor(*c["scissor"])
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(vx, vx + vw, vy, vy + vh, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glShadeModel(gl.GL_FLAT if c["flat"] else gl.GL_SMOOTH)
        for cap in (gl.GL_POINT_SMOOTH, gl.GL_LINE_SMOOTH):
            (gl.glEnable if c.get("smooth") else gl.glDisable)(cap)
        if c.get("stipple"):
            gl.glEnable(gl.GL_LINE_STIPPLE)
            gl.glLineStipple(*c["stipple"])
        else:
            gl.glDisable(gl.GL_LINE_STIPPLE)
        gl.glPointSize(c["size"])
        gl.glLineWidth(c["size"])
        gl.glBegin(prims[c["mode"]])
        for (x, y, z, w), col in zip(c["xyzw"], c["colors"]):
            gl.glColor4f(*[float(v) for v in col])
            # glOrtho(-1, 1) in z: eye z = 1 - 2 * window z. Scaling by w keeps the window
            # position and gives the vertex clip w = w.
            gl.glVertex4f(x * w, y * w, (1.0 - 2.0 * z) * w, w)
        gl.glEnd()
        gl.glFinish()
        col = np.frombuffer(bytes(gl.glReadPixels(0, 0, fw, fh, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)),
                            np.uint8).reshape(fh, fw, 4).copy()
        dep = np.asarray(gl.glReadPixels(0, 0, fw, fh, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT),
                         dtype=np.uint32).reshape(fh, fw) >> 8
        out.append((col, dep))
    osmesa.OSMesaDestroyContext(ctx)
    return info, out


def mesa_render(cases):
    env = dict(os.environ, PYOPENGL_PLATFORM="osmesa")
    r = subprocess.run([sys.executable, os.path.abspath(__file__), "--mesa"],
                       input=pickle.dumps(cases), capture_output=True, env=env, timeout=120)
    if r.returncode != 0:
        pytest.skip("Mesa/OSMesa reference unavailable: " + r.stderr.decode()[-500:])
    return pickle.loads(r.stdout)


# ---------------------------------------------------------------------------------------------
# softrender side

def _fragment_target(color):
    """The colour buffer view and fragment state that fragment.write_fragment takes: one uint32
    per pixel (R in the low byte); depth test on, GL_LESS, depth writes on."""
    from softrender.pipeline.fragment import fragment_state, line_point_ops
    from softrender.pipeline.framebuffer import Framebuffer
    from softrender.state.gl_state import State
    height, width = color.shape[:2]
    state, fb = State(width, height), Framebuffer(width, height)
    state.set_enabled(0x0B71, True)      # GL_DEPTH_TEST
    return color.view(np.uint32).reshape(color.shape[:2]), line_point_ops(fragment_state(state, fb), fb)


def soft_render(c):
    from softrender.pipeline.raster_lines import raster_lines
    from softrender.pipeline.raster_points import raster_points
    from softrender.pipeline.stipple import segment_resets
    fw, fh = c["fb"]
    y_down = 0 if c["fbo"] else 1
    color = np.zeros((fh, fw, 4), np.uint8)
    depth = np.full((fh, fw), CLEAR_DEPTH, np.uint32)
    target, fops = _fragment_target(color)
    xyzw = c["xyzw"]
    win = np.empty((len(xyzw), 4), np.float64)
    win[:, :3] = xyzw[:, :3]
    win[:, 3] = 1.0 / xyzw[:, 3]
    if c["scissor"] is not None:
        sx, sy, sw, sh = c["scissor"]
        bounds = np.array([max(sx, 0), max(sy, 0), min(sx + sw, fw), min(sy + sh, fh)],
                          np.int32)
    else:
        bounds = np.array([0, 0, fw, fh], np.int32)
    n = len(xyzw)
    if c["mode"] == POINTS:
        raster_points(win, c["colors"], np.array([c["size"]], np.float32),
                      int(c.get("smooth", False)), target, depth, fops, bounds, y_down)
    else:
        if c["mode"] == LINES:
            seg = [(i, i + 1) for i in range(0, n - 1, 2)]
        else:
            seg = [(i, i + 1) for i in range(n - 1)]
            if c["mode"] == LINE_LOOP and n > 1:
                seg.append((n - 1, 0))
        seg = np.array(seg, np.int32).reshape(-1, 2)
        stipple = c.get("stipple") or (0, 0xFFFF)
        raster_lines(win, c["colors"], seg, 1 if c["flat"] else 0, c["size"],
                     int(c.get("smooth", False)), stipple,
                     segment_resets([seg]) if stipple[0] else NO_RESETS, target, depth, fops,
                     bounds, y_down)
    return color, depth


def compare(c, mesa):
    mcol, mdep = mesa
    scol, sdep = soft_render(c)
    mcov = mdep != CLEAR_DEPTH
    scov = sdep != CLEAR_DEPTH
    problems = []
    if not np.array_equal(mcov, scov):
        only_m = np.argwhere(mcov & ~scov)[:, ::-1].tolist()
        only_s = np.argwhere(scov & ~mcov)[:, ::-1].tolist()
        problems.append(f"coverage: only Mesa {only_m[:8]}, only softrender {only_s[:8]}")
    both = mcov & scov
    if both.any():
        dc = np.abs(mcol[both].astype(int) - scol[both].astype(int)).max()
        dd = np.abs(mdep[both].astype(np.int64) - sdep[both].astype(np.int64)).max()
        if dc > 1:
            problems.append(f"colour differs by {dc}")
        if dd > 2:
            problems.append(f"depth differs by {dd}")
    return problems


def check(cases):
    info, results = mesa_render(cases)
    failures = []
    for i, (c, m) in enumerate(zip(cases, results)):
        p = compare(c, m)
        if p:
            failures.append(f"case {i} {c['name']} {c['mode']} size={c['size']} "
                            f"flat={c['flat']} xyzw={c['xyzw'].tolist()}: " + "; ".join(p))
    assert not failures, f"{len(failures)}/{len(cases)} cases differ from {info}:\n" + \
        "\n".join(failures[:15])
    return info


# ---------------------------------------------------------------------------------------------
# Cases

def _rng(seed=0):
    return np.random.default_rng(20240601 + seed)


def _q(v):
    return np.round(np.asarray(v, np.float64) * GRID) / GRID


def _white(n):
    return np.ones((n, 4), np.float32)


def named_line_cases():
    cs = []
    L = lambda p, q, w=1.0, name="", zw=(0.5, 0.5), cols=None, flat=False: case(  # noqa: E731
        LINES, [(p[0], p[1], zw[0], 1.0), (q[0], q[1], zw[1], 1.0)],
        cols if cols is not None else [(1, 0, 0, 1), (0, 1, 0, 1)], w, flat, name=name)
    cs.append(L((0.5, 0.5), (4.5, 0.5), name="diamond exit x=0..3"))
    cs.append(L((4.5, 0.5), (0.5, 0.5), name="reversed"))
    cs.append(L((0.5, 1.0), (8.5, 1.0), name="on y=1.0"))
    cs.append(L((1.0, 0.5), (1.0, 8.5), name="on x=1.0"))
    # llvmpipe's end tests are not symmetric: reversed, these light 7 and 8 (FBO: 9) pixels
    cs.append(L((8.5, 1.0), (0.5, 1.0), name="on y=1.0 reversed"))
    cs.append(L((1.0, 8.5), (1.0, 0.5), name="on x=1.0 reversed"))
    cs.append(L((0.5, 4.5), (0.5, 0.5), name="vertical through centres reversed"))
    cs.append(L((2.0, 2.0), (10.0, 2.0), name="pixel corners"))
    cs.append(L((2.0, 2.0), (10.0, 10.0), name="diagonal through corners"))
    cs.append(L((2.5, 2.5), (10.5, 10.5), name="diagonal through centres"))
    cs.append(L((10.5, 2.5), (2.5, 10.5), name="anti-diagonal"))
    cs.append(L((3.25, 3.25), (3.75, 3.4), name="shorter than a pixel"))
    cs.append(L((3.5, 3.5), (3.5, 3.5), name="zero length"))
    cs.append(L((3.2, 3.7), (3.2, 3.7), name="zero length off centre"))
    cs.append(L((3.4, 5.5), (3.6, 5.5), name="inside one diamond"))
    cs.append(L((3.0, 5.5), (4.0, 5.5), name="one pixel long"))
    for w in (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 0.3, 5.5):
        cs.append(L((5.5, 20.5), (40.5, 20.5), w, name=f"horizontal w={w}"))
        cs.append(L((20.5, 5.5), (20.5, 40.5), w, name=f"vertical w={w}"))
        cs.append(L((5.3, 7.1), (50.7, 30.2), w, name=f"x-major w={w}"))
        cs.append(L((7.1, 5.3), (30.2, 50.7), w, name=f"y-major w={w}"))
        cs.append(L((5.0, 5.0), (40.0, 40.0), w, name=f"45 degrees w={w}"))
        cs.append(L((6.0, 6.0), (40.0, 6.0), w, name=f"on a pixel edge w={w}"))
    # depth and colour along the line, perspective-correct colour (clip w differs at the ends)
    cs.append(L((2.5, 30.5), (60.5, 30.5), name="depth ramp", zw=(0.0, 1.0)))
    cs.append(case(LINES, [(2.5, 33.5, 0.2, 1.0), (60.5, 36.5, 0.8, 4.0)],
                   [(1, 0, 0, 1), (0, 0, 1, 0)], name="perspective colour"))
    cs.append(case(LINES, [(30.5, 2.5, 0.2, 0.5), (33.5, 60.5, 0.8, 2.0)],
                   [(0, 1, 0, 1), (1, 0, 1, 0.5)], 3.0, name="perspective colour wide"))
    cs.append(L((2.5, 40.5), (60.5, 44.5), 1.0, name="flat", cols=[(1, 0, 0, 1), (0, 0, 1, 1)],
                flat=True))
    cs.append(L((40.5, 2.5), (44.5, 60.5), 3.0, name="flat wide",
                cols=[(1, 0, 0, 1), (0, 0.5, 1, 1)], flat=True))
    # strips and loops: the shared vertex is lit once (diamond exit)
    for name, pts in (("strip axis", [(5.5, 5.5), (20.5, 5.5), (20.5, 20.5), (5.5, 20.5)]),
                      ("strip corners", [(5, 5), (20, 5), (20, 20), (30, 40)]),
                      ("strip zigzag", [(5.3, 5.7), (12.2, 30.1), (19.9, 6.6), (27.4, 31.3),
                                        (35.1, 4.8)])):
        n = len(pts)
        xyzw = [(x, y, 0.5, 1.0) for x, y in pts]
        cols = np.linspace(0, 1, n)[:, None] * np.ones((1, 4), np.float32)
        cs.append(case(LINE_STRIP, xyzw, cols, name=name))
        cs.append(case(LINE_LOOP, xyzw, cols, name=name + " loop"))
        cs.append(case(LINE_STRIP, xyzw, cols, 3.0, name=name + " wide"))
    return cs


def random_line_cases(n=300, fb=(W, H), fbo=False, seed=0):
    rng = _rng(seed)
    cs = []
    widths = (1.0, 2.0, 3.0, 1.5)
    fb = np.array(fb, np.float64)
    for i in range(n):
        p = _q(rng.uniform(1.0, fb - 1.0))
        length = rng.choice([0.3, 1.0, 3.0, 10.0, 40.0])
        ang = rng.uniform(0, 2 * np.pi)
        q = _q(p + length * np.array([np.cos(ang), np.sin(ang)]))
        q = np.clip(q, 0.0, fb)      # ends may lie on the framebuffer's edge
        if i % 5 == 0:          # ends on half-pixel positions: pixel centres, edges, corners
            p = np.round(p * 2) / 2
            q = np.round(q * 2) / 2
        z = _q(rng.uniform(0.05, 0.95, 2))
        w = rng.choice([0.5, 1.0, 2.0, 4.0], 2) if i % 3 == 0 else (1.0, 1.0)
        cols = rng.uniform(0, 1, (2, 4)).astype(np.float32)
        cs.append(case(LINES, [(p[0], p[1], z[0], w[0]), (q[0], q[1], z[1], w[1])], cols,
                       widths[i % 4], flat=(i % 7 == 0), name=f"random {i}", fb=fb.astype(int),
                       fbo=fbo))
    return cs


def random_strip_cases(n=30):
    rng = _rng()
    cs = []
    for i in range(n):
        k = int(rng.integers(3, 8))
        pts = _q(rng.uniform(2, W - 2, (k, 2)))
        if i % 3 == 0:
            pts = np.round(pts * 2) / 2
        xyzw = [(x, y, float(_q(rng.uniform(0.1, 0.9))), 1.0) for x, y in pts]
        cols = rng.uniform(0, 1, (k, 4)).astype(np.float32)
        mode = LINE_LOOP if i % 4 == 0 else LINE_STRIP
        cs.append(case(mode, xyzw, cols, (1.0, 2.0, 3.0)[i % 3], name=f"random strip {i}"))
    return cs


def named_point_cases():
    cs = []
    for s in (1.0, 2.0, 3.0, 4.0, 4.5, 4.51, 0.3, 1.49, 1.5, 2.5, 5.0, 6.0, 7.5):
        for x, y, where in ((20.0, 20.0, "corner"), (20.5, 20.5, "centre"),
                            (20.25, 20.75, "subpixel"), (20.5, 20.0, "edge x"),
                            (20.0, 20.5, "edge y"), (20.49, 20.51, "near centre")):
            cs.append(case(POINTS, [(x, y, 0.25, 1.0)], [(0.2, 0.4, 0.6, 0.8)], s,
                           name=f"size {s} at {where}"))
    cs.append(case(POINTS, [(2.0, 2.0, 0.5, 1.0)], [(1, 1, 1, 1)], 1.0, name="(2,2)"))
    # the framebuffer edge cuts a wide point; so does the scissor rectangle
    cs.append(case(POINTS, [(0.5, 0.5, 0.5, 1.0), (63.5, 63.5, 0.5, 1.0), (0.2, 40.0, 0.5, 1.0)],
                   _white(3), 5.0, name="framebuffer edge"))
    cs.append(case(POINTS, [(10.5, 10.5, 0.5, 1.0), (30.0, 30.0, 0.5, 1.0)], _white(2), 6.0,
                   scissor=(8, 9, 20, 20), name="scissor edge"))
    return cs


def random_point_cases(n=200, fb=(W, H), fbo=False, seed=0):
    rng = _rng(seed)
    cs = []
    sizes = [1.0, 2.0, 3.0, 4.0, 5.0, 0.3, 1.5, 2.5, 3.7, 4.5, 2.2]
    for i in range(n):
        k = 3
        xy = _q(rng.uniform(0.0, 1.0, (k, 2)) * np.array(fb))
        if i % 4 == 0:
            xy = np.round(xy * 2) / 2
        z = _q(rng.uniform(0.05, 0.95, k))
        w = rng.choice([0.5, 1.0, 2.0], k)
        xyzw = np.column_stack([xy, z, w])
        cols = rng.uniform(0, 1, (k, 4)).astype(np.float32)
        cs.append(case(POINTS, xyzw, cols, sizes[i % len(sizes)], name=f"random points {i}",
                       fb=fb, fbo=fbo))
    return cs


# ---------------------------------------------------------------------------------------------
# Tests

def test_lines_named_cases():
    check(named_line_cases())


def test_lines_random():
    check(random_line_cases() + random_strip_cases())


def test_points_named_cases():
    check(named_point_cases())


def test_points_random():
    check(random_point_cases())


def test_other_framebuffer_shapes_and_fbo():
    """Gallium's y axis points down for a window-system surface (y_gallium = H - y_gl) but not for
    a framebuffer object; llvmpipe's rounding follows Gallium's axes, so both are checked."""
    cs = []
    for k, (fb, fbo) in enumerate((((32, 128), False), ((128, 32), False), ((64, 64), True),
                                   ((32, 128), True))):
        cs += random_line_cases(60, fb, fbo, seed=k + 1)
        cs += random_point_cases(40, fb, fbo, seed=k + 1)
    cs += [dict(c, fbo=True) for c in named_line_cases() + named_point_cases()]
    check(cs)


def test_smooth_and_stippled_on_both_surfaces():
    """Smooth points, smooth lines and stippled (smooth or aliased) lines on a framebuffer object
    as on a window-system surface: their triangles' orientation, set-up order and fill rule follow
    Gallium's axes, and the scenes show only the window surface."""
    rng = _rng(7)
    # one Mesa context per surface: Mesa's draw module caches the rasterizer state of its smooth
    # primitives' triangles (draw_get_rasterizer_no_cull) with the bottom-edge rule of the surface
    # of the first draw that needed it, and keeps it for the other surface
    for k, (fb, fbo) in enumerate((((64, 64), True), ((32, 128), True), ((32, 128), False))):
        cs = []
        for c in random_line_cases(40, fb, fbo, seed=k + 11):
            stipple = (int(rng.integers(1, 4)), int(rng.integers(0, 0x10000))) if rng.random() < 0.6 else None
            smooth = bool(rng.random() < 0.7)
            # not flat when smooth and stippled: after such a draw Mesa 22.3 shades the next
            # stippled aliased line wrongly (a state leak in its draw module, measured)
            flat = c["flat"] and not (smooth and stipple)
            cs.append(dict(c, smooth=smooth, stipple=stipple, flat=flat))
        cs += [dict(c, smooth=True) for c in random_point_cases(30, fb, fbo, seed=k + 11)]
        check(cs)


def test_mesa_rules_lines():
    """The two line facts in MESA_RULES.md, on both implementations."""
    cs = [case(LINES, [(0.5, 0.5, 0.5, 1), (4.5, 0.5, 0.5, 1)], _white(2)),
          case(LINES, [(0.5, 1.0, 0.5, 1), (8.5, 1.0, 0.5, 1)], _white(2))]
    info, res = mesa_render(cs)
    assert np.argwhere(res[0][1] != CLEAR_DEPTH)[:, ::-1].tolist() == [[0, 0], [1, 0], [2, 0], [3, 0]]
    assert set(np.argwhere(res[1][1] != CLEAR_DEPTH)[:, 0].tolist()) == {0}
    for c, m in zip(cs, res):
        assert not compare(c, m)


def test_points_and_lines_at_the_viewport_edge():
    """llvmpipe cuts points and lines to the framebuffer and scissor only, not the viewport: a
    wide point whose centre is inside the viewport spills out of it, and so does the width of a
    wide line. (A point whose centre is outside is removed by clipping; see
    test_point_centre_outside_viewport_is_culled.)"""
    vp = (16, 16, 32, 32)
    cs = [case(POINTS, [(16.5, 30.5, 0.5, 1.0), (47.0, 47.0, 0.5, 1.0)], _white(2), 7.0,
               viewport=vp, name="wide points at the viewport edge"),
          case(LINES, [(18.5, 47.5, 0.5, 1.0), (40.5, 46.0, 0.5, 1.0)], _white(2), 5.0,
               viewport=vp, name="wide line at the viewport edge")]
    info, res = mesa_render(cs)
    for c, m in zip(cs, res):
        cov = m[1] != CLEAR_DEPTH
        inside = np.zeros_like(cov)
        inside[16:48, 16:48] = True
        assert (cov & ~inside).any(), "expected pixels outside the viewport"
        assert not compare(c, m)


def test_point_centre_outside_viewport_is_culled():
    vp = (16, 16, 32, 32)
    cs = [case(POINTS, [(15.5, 30.5, 0.5, 1.0)], _white(1), 7.0, viewport=vp)]
    info, res = mesa_render(cs)
    assert (res[0][1] == CLEAR_DEPTH).all()


if __name__ == "__main__" and sys.argv[1:] == ["--mesa"]:
    cases_in = pickle.loads(sys.stdin.buffer.read())
    result = _mesa_render(cases_in)
    sys.stdout.buffer.write(pickle.dumps(result))
