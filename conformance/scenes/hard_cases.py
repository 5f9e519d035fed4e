"""Numerically hard cases: scenes built to break a renderer's arithmetic.

Depth precision at near/far ratios of 1e-4 and 1e4 with intersecting surfaces; object coordinates
near 1e7 brought back by the modelview; slivers a pixel wide and a thousand long; triangles
smaller than the 1/256-pixel snapping grid; primitives crossing w = 0 or lying on the eye plane;
vertices exactly on the clip planes; singular and near-singular modelviews under lighting with
GL_NORMALIZE; one zero, denormal, huge, NaN or infinite vertex among valid ones; reversed and
degenerate depth ranges; viewports far larger than the framebuffer; a texture repeated 10,000
times. Every scene uses the fragment state the other features already use (depth test on or
off, no blending; one textured state), so the group adds no fragment-kernel variant of its own.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import (PALETTE, clear, load_frustum, load_ortho, palette_colour, unit_view,
                     vertex_colour_arrays)

FEATURE = "hard_cases"
BACKGROUND = (0.1, 0.1, 0.15, 1.0)
NAN, INF = float("nan"), float("inf")
DENORMAL = 1e-40            # below float32's smallest normal (1.2e-38)
HUGE = 3e38                 # finite in float32, infinite once transformed


def _start(gl, depth_test=True):
    """The 64x64 window cleared, identity matrices, smooth shading, depth test LESS (or off)."""
    unit_view(gl, 64, 64, BACKGROUND, depth_test)


def _triangles(gl, vertices, first_colour=0, form="3f"):
    """One GL_TRIANGLES block of `vertices` (3 or 4 components), vertex i in palette colour i."""
    gl.glBegin(gl.GL_TRIANGLES)
    for i, v in enumerate(vertices):
        palette_colour(gl, first_colour + i)
        _vertex(gl, v, form)
    gl.glEnd()


def _vertex(gl, v, form="3f"):
    """glVertex{3,4}{f,d} of v."""
    name = f"glVertex{len(v)}{form[-1]}"
    getattr(gl, name)(*v)


def _intersecting_planes(gl, z_near, z_far):
    """Two quads that cut through each other along x = 0: one tilted from z_near (left) to z_far
    (right), the other the other way round, in two colours, with a colour ramp along y."""
    for k, (za, zb) in enumerate(((z_near, z_far), (z_far, z_near))):
        gl.glBegin(gl.GL_QUADS)
        for x, y, z in ((-1.0, -1.0, za), (1.0, -1.0, zb), (1.0, 1.0, zb), (-1.0, 1.0, za)):
            c = PALETTE[2 * k + (y > 0)]
            gl.glColor3f(*c)
            gl.glVertex3f(x * -z, y * -z * 0.9, z)
        gl.glEnd()


# -- depth precision -----------------------------------------------------------------------------

@scene(feature=FEATURE)
def hard_near_1e4_ratio_intersecting(gl, glu, glut):
    """glFrustum with near 1e-4 and far 1e4 (a ratio of 1e8): two quads that cut through each
    other between z = -0.5 and z = -5000, where 24-bit depth has only a few hundred steps left;
    the crossing line and the z-fighting on either side of it are decided by the last bits of
    the depth planes, which must match llvmpipe's bit for bit."""
    _start(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1e-4, 1e-4, -1e-4, 1e-4, 1e-4, 1e4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _intersecting_planes(gl, -0.5, -5000.0)


@scene(feature=FEATURE)
def hard_near_1e4_ratio_shallow_crossing(gl, glu, glut):
    """The same 1e-4/1e4 frustum: two quads 600 to 1400 units away crossing at a shallow angle
    (their depths differ by under a unit per pixel, a handful of 24-bit steps), the second drawn
    with LESS, then a third coplanar with the first drawn again with LEQUAL: which surface wins
    each pixel is decided by one or two 24-bit steps of depth computed from w near 1000."""
    _start(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1e-4, 1e-4, -1e-4, 1e-4, 1e-4, 1e4)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for k, (za, zb) in enumerate(((-600.0, -1400.0), (-640.0, -1360.0))):
        gl.glBegin(gl.GL_QUADS)
        for x, y, z in ((-1.0, -1.0, za), (1.0, -1.0, zb), (1.0, 1.0, zb), (-1.0, 1.0, za)):
            palette_colour(gl, 3 * k + (y > 0))
            gl.glVertex3f(x * -z, y * -z * 0.9, z)
        gl.glEnd()
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1.0, -0.3), (1.0, -0.3), (1.0, 0.3), (-1.0, 0.3)):
        z = -600.0 if x < 0 else -1400.0
        palette_colour(gl, 9)
        gl.glVertex3f(x * -z, y * -z * 0.9, z)
    gl.glEnd()
    gl.glDepthFunc(gl.GL_LESS)


@scene(feature=FEATURE)
def hard_near_far_close_ratio(gl, glu, glut):
    """The other extreme: near 1 and far 1.0001 (far/near - 1 = 1e-4), two quads crossing
    inside that thin slab, and near 1e-4 with far 1 (1e-4) beside them through a second
    viewport: depth values spread over the whole 24-bit range from a z range of 1e-4."""
    _start(gl)
    gl.glViewport(0, 0, 32, 64)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 1.0001)
    _intersecting_planes(gl, -1.00001, -1.00009)
    gl.glViewport(32, 0, 32, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1e-4, 1e-4, -1e-4, 1e-4, 1e-4, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _intersecting_planes(gl, -0.001, -0.9)
    gl.glViewport(0, 0, 64, 64)


@scene(feature=FEATURE)
def hard_coordinates_near_1e7(gl, glu, glut):
    """Object coordinates near 1e7 (float32 spacing 1 there) brought back by glTranslated(-1e7)
    and glScalef(0.05): a fan of triangles whose vertices are 1e7 + k + 0.3 (rounded to whole
    units in float32, as Mesa stores them), and intersecting quads at z near 1e7 brought to the
    view volume the same way; the modelview itself holds 5e5 in float32."""
    _start(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glScalef(0.05, 0.05, 0.05)
    gl.glTranslated(-1.0e7, -1.0e7, 1.0e7)
    base = 1.0e7
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex3d(base, base, -base)
    for k in range(13):
        angle = k * np.pi / 6.0
        palette_colour(gl, k)
        gl.glVertex3d(base + 17.3 * np.cos(angle) + 0.3, base + 17.3 * np.sin(angle) + 0.3,
                      -base + 0.4 * k - 2.0)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for x, y, z, c in ((-19.0, -19.0, -15.0, 0), (19.0, -19.0, 15.0, 1), (19.0, -5.0, 15.0, 1),
                       (-19.0, -5.0, -15.0, 0)):
        palette_colour(gl, c + 6)
        gl.glVertex3f(base + x, base + y, -base + z)
    gl.glEnd()


@scene(feature=FEATURE)
def hard_depth_range_reversed_degenerate(gl, glu, glut):
    """glDepthRange(1, 0) on intersecting surfaces under a perspective frustum (the depth test
    LESS keeps the farther surface), then glDepthRange(0.5, 0.5) (every fragment at 0.5: LEQUAL
    lets the later surface win everywhere), then glDepthRange(0.9999999, 0.9999998) (a range
    thinner than one 24-bit step, reversed), each in its own third of the window."""
    _start(gl)
    for k, (n, f, func) in enumerate(((1.0, 0.0, gl.GL_LESS), (0.5, 0.5, gl.GL_LEQUAL),
                                      (0.9999999, 0.9999998, gl.GL_LESS))):
        gl.glViewport(0, 21 * k, 64, 21)
        gl.glDepthRange(n, f)
        gl.glDepthFunc(func)
        load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
        _intersecting_planes(gl, -1.5, -8.0)
    gl.glDepthRange(0.0, 1.0)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glViewport(0, 0, 64, 64)


# -- tiny and thin primitives ---------------------------------------------------------------------

SLIVER_W, SLIVER_H = 1024, 24


@scene(feature=FEATURE, width=SLIVER_W, height=SLIVER_H)
def hard_slivers_thousand_pixels(gl, glu, glut):
    """Slivers a thousand pixels long in a 1024x24 window: triangles one pixel tall (on pixel
    centres and between them), half and a quarter of a pixel tall, one rising one pixel over its
    thousand, a needle whose far end is 1/256 pixel wide, and one-pixel lines of slope 1/1000;
    colour and depth ramp along each, so the planes are evaluated a thousand pixels from their
    set-up vertex."""
    gl.glViewport(0, 0, SLIVER_W, SLIVER_H)
    clear(gl, BACKGROUND)
    load_ortho(gl, 0.0, float(SLIVER_W), 0.0, float(SLIVER_H), -1.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glShadeModel(gl.GL_SMOOTH)
    x0, x1 = 10.0, 1010.0
    tris = [
        ((x0, 1.0), (x1, 1.0), (x0, 2.0)),            # a pixel tall, edges between centres
        ((x0, 3.5), (x1, 3.5), (x1, 4.5)),            # a pixel tall, edges on centres
        ((x0, 6.25), (x1, 6.25), (x0, 6.75)),         # half a pixel
        ((x0, 8.4), (x1, 8.4), (x1, 8.65)),           # a quarter
        ((x0, 10.0), (x1, 11.0), (x0, 11.0)),         # rising one pixel over the thousand
        ((x0, 12.2), (x1, 13.2), (x1, 12.2 + 1.0 / 256.0 + 1.0)),   # needle, far end 1/256 wide
    ]
    gl.glBegin(gl.GL_TRIANGLES)
    for k, tri in enumerate(tris):
        for j, (x, y) in enumerate(tri):
            palette_colour(gl, k + (x > 500))
            gl.glVertex3f(x, y, -0.9 + 1.8 * (x - x0) / (x1 - x0) - 0.01 * j)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for k, (ya, yb) in enumerate(((15.5, 16.5), (18.0, 19.0), (21.3, 20.3))):
        palette_colour(gl, k + 3)
        gl.glVertex3f(2.0, ya, 0.5)
        palette_colour(gl, k + 7)
        gl.glVertex3f(1022.0, yb, -0.5)
    gl.glEnd()


@scene(feature=FEATURE)
def hard_subpixel_triangles(gl, glu, glut):
    """Triangles below 1/256 of a pixel (the snapping grid) around pixel centres, on them and
    between them: 1/512-pixel triangles that snapping collapses to nothing or to one grid step,
    1/300-pixel ones that straddle a grid line, and a fan of 256 tiny triangles around one
    centre; a pixel lights only where llvmpipe's snapped edges cover its centre."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    load_ortho(gl, 0.0, 64.0, 0.0, 64.0, -1.0, 1.0)
    gl.glDisable(gl.GL_DEPTH_TEST)
    sizes = (1.0 / 512.0, 1.0 / 300.0, 1.0 / 257.0, 1.0 / 256.0, 1.5 / 256.0)
    offsets = ((0.0, 0.0), (-0.5 / 256.0, -0.5 / 256.0), (-1.0 / 256.0, 0.0), (0.3 / 256.0, -0.7 / 256.0))
    gl.glBegin(gl.GL_TRIANGLES)
    for i, size in enumerate(sizes):
        for j, (ox, oy) in enumerate(offsets):
            for k, orientation in enumerate((1.0, -1.0)):
                cx, cy = 4.5 + 6.0 * i + 3.0 * k, 4.5 + 6.0 * j
                x, y = cx + ox, cy + oy
                palette_colour(gl, i + j + k)
                gl.glVertex2f(x - size, y - size)
                gl.glVertex2f(x + orientation * size, y + orientation * -size)
                gl.glVertex2f(x, y + size)
    gl.glEnd()
    # a fan of tiny triangles around the centre (40.5, 40.5): together they cover it once
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex2f(40.5 + 0.1 / 256.0, 40.5 + 0.2 / 256.0)
    for k in range(257):
        angle = 2.0 * np.pi * k / 256.0
        palette_colour(gl, k)
        gl.glVertex2f(40.5 + 1.7 / 256.0 * np.cos(angle), 40.5 + 1.7 / 256.0 * np.sin(angle))
    gl.glEnd()
    # the same tiny triangles under a perspective projection, far away (w about 1000)
    gl.glViewport(32, 32, 32, 32)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 5000.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(12):
        z = -200.0 * (k + 1)
        x, y = -0.6 * z * (k % 4 - 1.5) / 2.0, -0.6 * z * (k // 4 - 1.0) / 2.0
        palette_colour(gl, k)
        for dx, dy in ((0.0, 0.0), (0.05, 0.0), (0.0, 0.05)):
            gl.glVertex3f(x + dx, y + dy, z)
    gl.glEnd()
    gl.glViewport(0, 0, 64, 64)


# -- w = 0, the eye plane and the clip planes -----------------------------------------------------

@scene(feature=FEATURE)
def hard_crossing_w0(gl, glu, glut):
    """A perspective frustum (near 0.5): triangles, a quad, lines and points with vertices behind
    the eye, exactly on the eye plane (eye z = 0, so w = 0) and given with w = 0 directly
    (glVertex4f: points at infinity), clipped at the near plane; colour interpolated across."""
    _start(gl)
    load_frustum(gl, -0.5, 0.5, -0.5, 0.5, 0.5, 20.0)
    _triangles(gl, [(-1.0, -0.8, -2.0), (0.2, -0.8, 1.0), (-0.4, 0.6, 0.0)])       # behind, on
    _triangles(gl, [(0.3, -1.0, -1.5), (1.5, -1.2, -1.5), (0.0, 0.0, 0.0)], 3)     # apex at the eye
    _triangles(gl, [(0.2, 0.2, -2.0, 1.0), (1.0, 0.9, -1.0, 0.0), (-0.6, 1.0, -3.0, 1.0)], 6)
    gl.glBegin(gl.GL_QUADS)
    for k, v in enumerate(((-1.2, 0.2, -3.0), (-0.2, 0.2, 0.5), (-0.2, 0.5, 0.5), (-1.2, 0.5, -3.0))):
        palette_colour(gl, k + 2)
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for k, (a, b) in enumerate((((-0.8, -0.3, -1.0), (0.8, 0.4, 0.0)),
                                ((-0.5, -0.9, -2.0), (0.5, 0.9, 2.0)),
                                ((0.0, -0.5, -1.0, 1.0), (0.3, -0.2, -1.0, 0.0)))):
        palette_colour(gl, k)
        _vertex(gl, a)
        palette_colour(gl, k + 4)
        _vertex(gl, b)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k, v in enumerate(((0.0, 0.0, 0.0), (0.1, 0.1, -1.0, 0.0), (0.2, -0.3, -1.0))):
        palette_colour(gl, k + 8)
        _vertex(gl, v)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE)
def hard_on_the_eye_plane(gl, glu, glut):
    """Primitives lying in the eye plane (every vertex at eye z = 0, so every w is 0), and ones
    whose plane contains the eye (edge-on: zero area in the window), under a perspective
    frustum: the first are clipped away whole, the second cover no pixel; a triangle drawn
    normally beside them shows the frame is live."""
    _start(gl)
    load_frustum(gl, -0.5, 0.5, -0.5, 0.5, 0.5, 20.0)
    _triangles(gl, [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (0.0, 1.0, 0.0)])          # in the eye plane
    _triangles(gl, [(-1.0, 0.0, -1.0), (1.0, 0.0, -4.0), (0.5, 0.0, -2.0)], 3)      # contains the eye
    _triangles(gl, [(0.0, -1.0, -1.0), (0.0, 1.0, -4.0), (0.0, 0.3, -9.0)], 5)      # edge-on, x = 0
    gl.glBegin(gl.GL_LINES)
    palette_colour(gl, 1)
    gl.glVertex3f(-1.0, 0.5, 0.0)
    gl.glVertex3f(1.0, 0.5, 0.0)
    gl.glEnd()
    _triangles(gl, [(-0.9, -0.9, -2.0), (-0.2, -0.9, -2.0), (-0.5, -0.2, -2.0)], 7)


@scene(feature=FEATURE)
def hard_vertices_on_clip_planes(gl, glu, glut):
    """glOrtho(-1, 1, -1, 1, -1, 1): triangles, lines and points with vertices exactly on
    x = +-w, y = +-w and z = +-w, edges along the planes, a triangle touching all four sides,
    and one just outside by one float32 ulp; then the same on the near and far planes of a
    frustum (z = -1 and z = -8 exactly, w = 1 and 8)."""
    _start(gl)
    _triangles(gl, [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.5), (0.0, 1.0, -0.5)])
    _triangles(gl, [(-1.0, 0.2, 1.0), (-0.2, 0.2, -1.0), (-1.0, 1.0, 1.0)], 3)
    ulp = float(np.nextafter(np.float32(1.0), np.float32(2.0)))
    _triangles(gl, [(ulp, -0.3, 0.0), (0.3, -0.3, 0.0), (0.6, 0.3, 0.0)], 6)
    gl.glBegin(gl.GL_LINES)
    for k, (a, b) in enumerate((((-1.0, -1.0, 0.0), (1.0, -1.0, 0.0)), ((1.0, -1.0, 0.0), (1.0, 1.0, 0.0)),
                                ((-1.0, 1.0, 1.0), (1.0, 1.0, -1.0)), ((-1.0, -1.0, 0.2), (-1.0, 1.0, 0.2)))):
        palette_colour(gl, k)
        gl.glVertex3f(*a)
        palette_colour(gl, k + 5)
        gl.glVertex3f(*b)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for k, v in enumerate(((1.0, 0.0, 0.0), (-1.0, 0.5, 0.0), (0.5, 1.0, 0.0), (0.0, -1.0, 0.0),
                           (0.5, 0.5, 1.0), (-0.5, -0.5, -1.0), (0.3, 0.3, ulp))):
        palette_colour(gl, k)
        gl.glVertex3f(*v)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glViewport(32, 0, 32, 32)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 8.0)
    _triangles(gl, [(-1.0, -1.0, -1.0), (8.0, -8.0, -8.0), (-8.0, 8.0, -8.0)], 2)
    _triangles(gl, [(0.0, 0.0, -1.0), (1.0, 0.0, -1.0), (0.0, 1.0, -1.0)], 9)
    gl.glViewport(0, 0, 64, 64)


@scene(feature=FEATURE)
def hard_user_plane_through_vertices(gl, glu, glut):
    """A user clip plane (x - y = 0) through vertices exactly, a triangle with an edge lying in
    it, one touching it at a vertex from outside, and a strip crossing it at every vertex."""
    _start(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, -1.0, 0.0, 0.0))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    _triangles(gl, [(-0.8, -0.8, 0.0), (0.2, 0.2, 0.0), (0.6, -0.8, 0.0)])        # edge in the plane
    _triangles(gl, [(-0.9, -0.5, 0.0), (-0.5, -0.5, 0.0), (-0.5, -0.9, 0.0)], 3)  # touches from inside
    _triangles(gl, [(0.3, 0.3, 0.0), (-0.5, 0.6, 0.0), (-0.2, 0.9, 0.0)], 5)      # touches from outside
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(8):
        t = -0.9 + 0.25 * k
        palette_colour(gl, k)
        gl.glVertex3f(t, t, 0.3) if k % 2 else gl.glVertex3f(t + 0.3, t - 0.2, -0.3)
    gl.glEnd()
    gl.glDisable(gl.GL_CLIP_PLANE0)


# -- singular modelviews under lighting ----------------------------------------------------------

def _lighting_on(gl):
    """Lighting on with GL_NORMALIZE, GL_LIGHT0 from the upper left, a specular material."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)


def _lit_quad(gl, x, y, size):
    """A GL_QUADS square of side `size` at (x, y) with one normal per corner, tilted outwards."""
    gl.glBegin(gl.GL_QUADS)
    for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glNormal3f(dx - 0.5, dy - 0.5, 0.7)
        gl.glVertex3f(x + dx * size, y + dy * size, 0.0)
    gl.glEnd()


@scene(feature=FEATURE)
def hard_singular_modelview_lit(gl, glu, glut):
    """Lighting with GL_NORMALIZE under singular modelviews: glScalef(1, 1, 0) (flattened z),
    glScalef(0, 1, 1), a rank-one matrix, and the zero matrix, each drawing a lit quad with four
    normals (Mesa's inverse of a singular matrix decides the normals' eye-space direction)."""
    _start(gl, depth_test=False)
    _lighting_on(gl)
    mats = ([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, -0.5, -0.5, 0, 1],      # scale(1, 1, 0)
            [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, -0.5, 0, 1],       # scale(0, 1, 1)
            [0.5, 0.5, 0, 0, 0.5, 0.5, 0, 0, 0, 0, 0, 0, -0.5, 0.5, 0, 1],   # rank one
            [0] * 15 + [1])
    for k, m in enumerate(mats):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf(np.array(m, dtype=np.float32))
        _lit_quad(gl, -0.4, -0.4, 0.8)
    # the zero matrix drew at the origin only; a quad under the identity shows the lights
    gl.glLoadIdentity()
    _lit_quad(gl, 0.1, 0.1, 0.3)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)


@scene(feature=FEATURE)
def hard_near_singular_modelview_lit(gl, glu, glut):
    """Lighting with GL_NORMALIZE under nearly singular modelviews: scales of 1e-6 and 1e-20 in
    z (the determinant 1e-60 underflows float32), a shear of 1e7 and a rotation times
    scale(1, 1e-7, 1), each with lit quads and a GLU sphere; normals through the inverse are
    huge or tiny before GL_NORMALIZE brings them back; then GL_RESCALE_NORMAL on a uniform
    scale of 1e-19."""
    _start(gl, depth_test=False)
    _lighting_on(gl)
    placements = (((-0.5, -0.5), (1.0, 1.0, 1e-6)), ((0.5, -0.5), (1.0, 1.0, 1e-20)),
                  ((-0.5, 0.5), (1.0, 1e-7, 1.0)), ((0.5, 0.5), (1e-19, 1e-19, 1e-19)))
    for k, ((x, y), (sx, sy, sz)) in enumerate(placements):
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glTranslatef(x, y, 0.0)
        if k == 2:
            gl.glRotatef(30.0, 0.3, 0.5, 0.8)
        if k == 3:
            gl.glDisable(gl.GL_NORMALIZE)
            gl.glEnable(gl.GL_RESCALE_NORMAL)
            gl.glScalef(sx, sy, sz)
            gl.glScalef(3e18, 3e18, 3e18)
        else:
            gl.glScalef(sx, sy, sz)
        _lit_quad(gl, -0.4, -0.4, 0.35)
        glu.gluSphere(glu.gluNewQuadric(), 0.2, 10, 6)
    gl.glLoadIdentity()
    gl.glDisable(gl.GL_RESCALE_NORMAL)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)


# -- one bad vertex among valid ones --------------------------------------------------------------

BAD_VALUES = (0.0, DENORMAL, -DENORMAL, HUGE, -HUGE, NAN, INF, -INF)


@scene(feature=FEATURE)
def hard_bad_vertex_among_valid(gl, glu, glut):
    """One batch of eight triangles, each with one vertex whose x is 0, a denormal (+-1e-40),
    huge (+-3e38), NaN, +inf or -inf, the other two valid; then lines and points the same way,
    and a valid triangle last: the bad ones draw what Mesa draws (a NaN or infinite vertex takes
    its primitive away), the valid ones around them are untouched."""
    _start(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    for k, bad in enumerate(BAD_VALUES):
        cx, cy = -0.75 + 0.5 * (k % 4), -0.75 + 0.5 * (k // 4)
        palette_colour(gl, k)
        gl.glVertex3f(cx - 0.2, cy - 0.2, 0.0)
        gl.glVertex3f(cx + 0.2, cy - 0.2, 0.1)
        gl.glVertex3f(bad, cy + 0.2, -0.1)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    for k, bad in enumerate(BAD_VALUES):
        palette_colour(gl, k + 3)
        gl.glVertex3f(-0.95, 0.2 + 0.03 * k, 0.5)
        gl.glVertex3f(0.95, bad, 0.5)
    gl.glEnd()
    gl.glPointSize(2.0)
    gl.glBegin(gl.GL_POINTS)
    for k, bad in enumerate(BAD_VALUES):
        palette_colour(gl, k + 5)
        gl.glVertex3f(-0.9 + 0.1 * k, 0.9, bad)
    gl.glEnd()
    gl.glPointSize(1.0)
    _triangles(gl, [(0.5, 0.5, 0.0), (0.9, 0.5, 0.0), (0.7, 0.9, 0.0)], 8)


@scene(feature=FEATURE)
def hard_bad_w_and_z(gl, glu, glut):
    """glVertex4f with one bad w (0, denormal, huge, NaN, +-inf) or z (NaN, inf) among valid
    vertices, under a perspective frustum: a denormal w puts the vertex ~1e40 times out (clipped),
    a NaN anywhere takes the triangle away; vertex arrays of the same with glDrawArrays; then a
    triangle, a line and a point through (0, 0, 0, 0), inside every clip plane with no window
    position."""
    _start(gl)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for k, bad in enumerate(BAD_VALUES):
        cx, cy = -1.5 + 1.0 * (k % 4), -1.0 + 1.6 * (k // 4)
        palette_colour(gl, k)
        gl.glVertex4f(cx - 0.4, cy - 0.4, -2.0, 1.0)
        gl.glVertex4f(cx + 0.4, cy - 0.4, -2.0, 1.0)
        gl.glVertex4f(cx, cy + 0.4, -2.0, bad)
    gl.glEnd()
    positions = np.array([[-0.5, -0.5, -3.0], [0.5, -0.5, -3.0], [0.0, 0.5, NAN],
                          [-0.5, -0.5, -3.0], [0.5, -0.5, INF], [0.0, 0.5, -3.0],
                          [-0.2, -0.2, -1.5], [0.2, -0.2, -1.5], [0.0, 0.2, -1.5]], dtype=np.float32)
    colours = np.array([PALETTE[k % len(PALETTE)] for k in range(9)], dtype=np.float32)
    with vertex_colour_arrays(gl):
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, colours)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 9)
    # (0, 0, 0, 0) passes every clip test (-0 <= 0 <= 0) and has no window position (0/0)
    _triangles(gl, [(0.0, 0.0, 0.0, 0.0), (0.6, -0.8, -2.0, 1.0), (0.9, 0.0, -2.0, 1.0)], 4)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex4f(0.0, 0.0, 0.0, 0.0)
    gl.glVertex4f(-0.9, 0.9, -2.0, 1.0)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex4f(0.0, 0.0, 0.0, 0.0)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE)
def hard_bad_normal_lit(gl, glu, glut):
    """Lighting with GL_NORMALIZE: eight lit triangles, each with one vertex's normal zero,
    denormal, huge, NaN or infinite (the others valid), a local viewer and a specular term:
    a NaN normal's vertex colour comes out as Mesa's clamp of NaN makes it."""
    _start(gl)
    _lighting_on(gl)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glBegin(gl.GL_TRIANGLES)
    for k, bad in enumerate(BAD_VALUES):
        cx, cy = -0.75 + 0.5 * (k % 4), -0.5 + 1.0 * (k // 4)
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glVertex3f(cx - 0.22, cy - 0.4, 0.0)
        gl.glNormal3f(0.3, 0.2, 1.0)
        gl.glVertex3f(cx + 0.22, cy - 0.4, 0.0)
        gl.glNormal3f(bad, 0.5, bad)
        gl.glVertex3f(cx, cy + 0.4, 0.0)
    gl.glEnd()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_FALSE)
    gl.glDisable(gl.GL_NORMALIZE)
    gl.glDisable(gl.GL_LIGHTING)


@scene(feature=FEATURE)
def hard_denormal_and_huge_scales(gl, glu, glut):
    """Valid geometry through matrices with extreme entries: glScalef(1e-30) then glScalef(1e30)
    (the product rounds in float32 as Mesa multiplies), glScalef(1e20) on vertices of 1e-20,
    a projection with a 1e-38 entry, and vertices of 1e-38 (near denormal) scaled by 1e38."""
    _start(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for k, (scales, coord) in enumerate((((1e-30, 1e30), 0.35), (((1e20,), 0.35e-20)),
                                         (((1e38,), 0.35e-38)), (((1e19, 1e19), 0.35e-38)))):
        gl.glLoadIdentity()
        gl.glTranslatef(-0.5 + (k % 2), -0.5 + (k // 2), 0.0)
        for s in scales:
            gl.glScalef(s, s, 1.0)
        _triangles(gl, [(-coord, -coord, 0.0), (coord, -coord, 0.2), (0.0, coord, -0.2)], 3 * k)
    gl.glLoadIdentity()


@scene(feature=FEATURE)
def hard_homogeneous_w_scaled(gl, glu, glut):
    """The same triangles given with their homogeneous coordinates multiplied by 1e-30, 1e-19,
    1e19 and 1e30 (glVertex4f: the same points in space), under a perspective frustum: clip
    coordinates near float32's range ends, 1/w near 1e30, and perspective-correct colour
    interpolation from 1/w values far from 1 (w = 1e30 times the usual)."""
    _start(gl)
    load_frustum(gl, -1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
    tri = ((-0.9, -0.9, -2.0), (0.0, -0.9, -4.0), (-0.9, 0.3, -3.0))
    for k, scale in enumerate((1e-30, 1e-19, 1e19, 1e30)):
        dx, dy = 0.9 * (k % 2), 1.0 * (k // 2)
        gl.glBegin(gl.GL_TRIANGLES)
        for j, (x, y, z) in enumerate(tri):
            palette_colour(gl, k + j)
            gl.glVertex4f((x + dx * -z / 2.0) * scale, (y + dy * -z / 2.0) * scale, z * scale, scale)
        gl.glEnd()


# -- viewports and textures ----------------------------------------------------------------------

@scene(feature=FEATURE)
def hard_viewport_far_larger(gl, glu, glut):
    """Viewports far larger than the 64x64 framebuffer: glViewport(-8000, -8000, 16064, 16064)
    (Mesa's largest width is 16384), one of 1e6 (clamped to the limit), and one offset far
    outside (x = -16000) so that only its edge reaches the window: triangles and lines that span
    the viewport are clipped to it and rasterized with window coordinates in the thousands."""
    gl.glViewport(0, 0, 64, 64)
    clear(gl, BACKGROUND)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glViewport(-8000, -8000, 16064, 16064)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    _triangles(gl, [(-1.0, -1.0, 0.5), (1.0, -1.0, -0.5), (-1.0, 1.0, 0.0)])
    _triangles(gl, [(0.0038, -0.0002, -0.6), (0.0042, 0.004, 0.6), (-0.001, 0.0041, 0.0)], 3)
    gl.glViewport(0, 0, 1000000, 1000000)
    gl.glGetIntegerv(gl.GL_VIEWPORT)
    _triangles(gl, [(-1.0, -1.0, -0.9), (-0.9961, -1.0, -0.9), (-1.0, -0.9961, -0.9)], 6)
    gl.glViewport(-16000, 20, 16040, 40)
    gl.glBegin(gl.GL_LINES)
    for k in range(4):
        palette_colour(gl, k + 8)
        gl.glVertex3f(-1.0, -0.9 + 0.5 * k, -0.95)
        gl.glVertex3f(1.0, -0.7 + 0.5 * k, -0.95)
    gl.glEnd()
    gl.glViewport(0, 0, 64, 64)


def _texture(gl, filter_min, filter_mag=None):
    """An 8x8 texture of distinct colours (object 1), REPEAT, GL_MODULATE, GL_TEXTURE_2D on."""
    from .textures import colour_grid, texture_2d
    texture_2d(gl, 1, colour_grid(8, 8), filter_min, filter_mag or gl.GL_NEAREST, gl.GL_REPEAT,
               env=gl.GL_MODULATE)


@scene(feature=FEATURE)
def hard_texture_repeated_10000_times(gl, glu, glut):
    """An 8x8 colour grid (NEAREST, REPEAT) over quads whose coordinates run 0 to 10,000 (each
    pixel spans 156 repeats: the sampled texel follows the float32 interpolated coordinate's
    last bits), 10,000 to 10,000 + 1/64 (magnified, where float32 steps are 1/1024), and a
    perspective floor repeating it 10,000 times into the distance."""
    _start(gl)
    _texture(gl, gl.GL_NEAREST)
    from .textures import quad
    quad(gl, -1.0, -1.0, 0.0, 0.0, 0.0, 0.0, 10000.0, 10000.0, colours=(1.0, 1.0, 1.0))
    quad(gl, 0.0, -1.0, 1.0, 0.0, 10000.0, -10000.0, 10000.0 + 1.0 / 64.0, -10000.0 + 1.0 / 8.0,
         colours=(1.0, 1.0, 1.0))
    gl.glViewport(0, 32, 64, 32)
    load_frustum(gl, -1.0, 1.0, -0.5, 0.5, 1.0, 1000.0)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0.0, 0.0, -2.0, -1.0), (4.0, 0.0, 2.0, -1.0), (4.0, 10000.0, 2.0, -900.0),
                       (0.0, 10000.0, -2.0, -900.0)):
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glViewport(0, 0, 64, 64)
