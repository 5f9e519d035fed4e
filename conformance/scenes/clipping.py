"""Clipping against the six frustum planes, in perspective (glFrustum's matrix written out and
loaded with glLoadMatrixf) and in glOrtho; w < 0, w changing sign, all-outside and huge primitives;
viewports smaller than the window, so that clipping shows at the viewport edge.

Smooth vertex colours everywhere: a clipped primitive must keep the colours the unclipped one
would have had at each pixel.
"""
from __future__ import annotations

from . import scene
from .common import clear, load_frustum, load_ortho, rectangle, reset_point_line_size, set_depth_test

FEATURE = "clipping"

BACKGROUND = (0.1, 0.1, 0.15, 1.0)


def _clear(gl, w, h, viewport=None):
    """Clear the whole w x h window, then set `viewport` (if given), smooth shading, GL_LESS on, sizes 1."""
    gl.glViewport(0, 0, w, h)
    clear(gl, BACKGROUND)
    if viewport is not None:
        gl.glViewport(*viewport)
    gl.glShadeModel(gl.GL_SMOOTH)
    set_depth_test(gl, True, gl.GL_LESS)
    reset_point_line_size(gl)


def _tri(gl, a, b, c, ca=(1.0, 0.0, 0.0), cb=(0.0, 1.0, 0.0), cc=(0.0, 0.0, 1.0)):
    """A smooth triangle of (x, y, z) or (x, y, z, w) vertices with one colour each."""
    gl.glBegin(gl.GL_TRIANGLES)
    for v, col in ((a, ca), (b, cb), (c, cc)):
        gl.glColor3f(*col)
        if len(v) == 4:
            gl.glVertex4f(*v)
        else:
            gl.glVertex3f(*v)
    gl.glEnd()


def _frame(gl, extent, z):
    """A grey frame just inside the visible square |x|,|y| < extent at eye depth z."""
    e = extent * 0.97
    rectangle(gl, gl.GL_LINE_LOOP, -e, -e, e, e, (0.35, 0.35, 0.35), z)


@scene(feature=FEATURE, width=80, height=80)
def clip_frustum_sides(gl, glu, glut):
    """Perspective: four triangles each poking out through one side plane (left, right, bottom, top), cut straight at the border."""
    _clear(gl, 80, 80)
    load_frustum(gl)
    z = -3.0                       # visible |x|, |y| < 3 at this depth
    _tri(gl, (-5.5, -1.0, z), (-1.0, -0.4, z), (-2.5, 1.6, z))                    # left
    _tri(gl, (1.2, 0.3, z - 0.5), (5.0, 1.0, z - 0.5), (2.0, 2.4, z - 0.5),
         (1, 1, 0), (0, 1, 1), (1, 0, 1))                                       # right
    _tri(gl, (-1.5, -6.0, z), (1.0, -1.2, z), (-0.5, -0.8, z),
         (1, 0.5, 0), (0.5, 0, 1), (1, 1, 1))                                   # bottom
    _tri(gl, (-0.2, 1.0, z - 1.0), (1.8, 7.0, z - 1.0), (-1.8, 6.0, z - 1.0),
         (0, 1, 0.5), (1, 0, 0.5), (0.5, 0.5, 1))                               # top
    # One triangle through two side planes at once (corner).
    _tri(gl, (2.0, -2.0, z), (9.0, -1.5, z), (2.5, -9.0, z),
         (1, 1, 1), (1, 0, 0), (0, 0, 1))
    _frame(gl, 3.0, z)


@scene(feature=FEATURE, width=80, height=80)
def clip_frustum_near_far(gl, glu, glut):
    """Perspective, near 1 / far 10: tilted triangles and a floor reaching in front of near and beyond far, cut at both; depth tested."""
    _clear(gl, 80, 80)
    load_frustum(gl, near=1.0, far=10.0)
    # A floor (y = -1.5) from z = -0.2 to z = -25: cut by the near plane at the bottom of the
    # window and by the far plane across its middle.
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glVertex3f(-1.0, -1.5, -0.2)
    gl.glVertex3f(1.2, -1.5, -0.2)
    gl.glColor3f(0.2, 0.0, 1.0)
    gl.glVertex3f(9.0, -1.5, -25.0)
    gl.glVertex3f(-6.0, -1.5, -25.0)
    gl.glEnd()
    # A wall leaning towards the eye: its top edge is in front of the near plane.
    _tri(gl, (-2.5, -0.5, -4.0), (-0.3, -0.6, -4.0), (-0.6, 0.7, -0.4))
    # A wall leaning away: its far corner is beyond the far plane.
    _tri(gl, (0.5, 0.4, -3.0), (2.5, 0.4, -3.0), (8.0, 10.0, -16.0),
         (1, 1, 0), (0, 1, 1), (1, 0, 1))
    # A triangle with one vertex in front of near and one beyond far.
    _tri(gl, (-1.3, 0.3, -0.6), (-14.0, 9.0, -18.0), (-4.0, 0.5, -4.0),
         (1, 1, 1), (0, 0.6, 0), (0.8, 0.2, 0.2))


@scene(feature=FEATURE, width=80, height=80)
def clip_ortho_planes(gl, glu, glut):
    """glOrtho(-2,2,-2,2,-1,1): triangles crossing each of the six planes; near/far cuts show as straight edges along the z ramp."""
    _clear(gl, 80, 80)
    load_ortho(gl, -2.0, 2.0, -2.0, 2.0, -1.0, 1.0)
    _tri(gl, (-3.0, -0.4, 0.0), (-1.0, -0.2, 0.0), (-1.6, 0.6, 0.0))                 # left
    _tri(gl, (1.0, -0.6, 0.0), (3.5, -0.3, 0.0), (1.4, 0.4, 0.0),
         (1, 1, 0), (0, 1, 1), (1, 0, 1))                                           # right
    _tri(gl, (-0.6, -3.0, 0.0), (0.4, -1.2, 0.0), (-0.3, -1.0, 0.0),
         (1, 0.5, 0), (0.5, 0, 1), (1, 1, 1))                                       # bottom
    _tri(gl, (-0.5, 1.1, 0.0), (0.6, 1.2, 0.0), (0.1, 3.2, 0.0),
         (0, 1, 0.5), (1, 0, 0.5), (0.5, 0.5, 1))                                   # top
    # Near and far: eye z runs across x; visible where -1 <= z_eye <= 1.
    _tri(gl, (-1.6, 1.4, 2.5), (-0.2, 1.0, -0.5), (-1.5, 0.4, -0.5),
         (1, 0, 0), (0, 1, 0), (0, 0, 1))                                           # crosses near
    _tri(gl, (0.4, -1.6, 0.5), (1.7, -1.5, -3.0), (0.6, -0.6, 0.5),
         (1, 1, 0), (1, 0, 1), (0, 1, 1))                                           # crosses far
    # A quad ramping from z_eye 3 (left) to -3 (right): only its middle third remains.
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-1.8, -0.15, 3.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(1.8, -0.15, -3.0)
    gl.glVertex3f(1.8, 0.15, -3.0)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-1.8, 0.15, 3.0)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def clip_lines(gl, glu, glut):
    """Lines crossing each plane, ortho (left) and perspective (right), widths 1 and 3: cut at the borders, colours continuous."""
    _clear(gl, 96, 64, viewport=(0, 0, 48, 64))
    load_ortho(gl, -2.0, 2.0, -2.0, 2.0, -1.0, 1.0)
    segments = [((-3.0, -1.5, 0.0), (1.0, -1.2, 0.0)),    # left
                ((-0.5, -1.0, 0.0), (3.0, -0.2, 0.0)),    # right
                ((-1.2, -3.0, 0.0), (-0.6, 1.0, 0.0)),    # bottom
                ((0.3, 0.2, 0.0), (1.3, 3.5, 0.0)),       # top
                ((-1.5, 0.6, 3.0), (1.5, 0.9, -3.0)),     # through near and far
                ((-3.0, 1.6, 0.0), (3.0, 1.4, 0.0))]      # through left and right
    for width in (1.0, 3.0):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        for k, (a, b) in enumerate(segments):
            gl.glColor3f(1.0, 0.2 * k, 0.0)
            gl.glVertex3f(a[0], a[1] - (0.25 if width > 1 else 0.0), a[2])
            gl.glColor3f(0.0, 0.2 * k, 1.0)
            gl.glVertex3f(b[0], b[1] - (0.25 if width > 1 else 0.0), b[2])
        gl.glEnd()
    gl.glViewport(48, 0, 48, 64)
    load_frustum(gl, -0.75, 0.75, -1.0, 1.0, 1.0, 10.0)
    gl.glLineWidth(1.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for k, (x, y, z) in enumerate([(-4.0, -2.0, -3.0), (0.5, -0.5, -0.3), (1.0, 0.5, -2.0),
                                   (2.0, 5.0, -4.0), (-1.0, 1.0, -20.0), (-0.4, -0.8, -2.0),
                                   (6.0, -1.0, -5.0)]):
        gl.glColor3f(*[(1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 1, 1), (0, 0, 1), (1, 0, 1), (1, 1, 1)][k])
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 0.5, 0.0)
    gl.glVertex3f(-2.0, -1.5, -0.2)
    gl.glColor3f(0.0, 0.5, 1.0)
    gl.glVertex3f(1.5, 1.0, -6.0)
    gl.glEnd()
    gl.glLineWidth(1.0)


@scene(feature=FEATURE, width=96, height=64)
def clip_points(gl, glu, glut):
    """Points of size 1 and 7 near the borders: a point whose centre is outside any plane vanishes whole; one just inside shows."""
    _clear(gl, 96, 64)
    load_ortho(gl, 0.0, 96.0, 0.0, 64.0, -1.0, 1.0)
    for size, y0 in ((1.0, 6.5), (7.0, 30.5)):
        gl.glPointSize(size)
        gl.glBegin(gl.GL_POINTS)
        # Left border: centres at x = -0.5 (outside), 0.5, 2.5 (inside).
        for k, x in enumerate((-0.5, 0.5, 2.5)):
            gl.glColor3f(1.0, 0.3 * k, 0.0)
            gl.glVertex3f(x, y0 + 8.0 * k, 0.0)
        # Right border: 95.5 inside, 96.5 outside.
        for k, x in enumerate((93.5, 95.5, 96.5)):
            gl.glColor3f(0.0, 0.3 * k, 1.0)
            gl.glVertex3f(x, y0 + 8.0 * k, 0.0)
        # Near and far: z_eye 0.9 and -0.9 inside, 1.1 and -1.1 outside.
        for k, z in enumerate((0.9, 1.1, -0.9, -1.1)):
            gl.glColor3f(0.3 + 0.2 * k, 1.0, 0.3)
            gl.glVertex3f(20.5 + 14.0 * k, y0, z)
        gl.glEnd()
    # Bottom and top borders with size 7.
    gl.glBegin(gl.GL_POINTS)
    for k, (x, y) in enumerate(((60.5, -0.5), (70.5, 0.5), (60.5, 63.5), (70.5, 64.5))):
        gl.glColor3f(1.0, 1.0, 0.2 * k)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=96, height=64)
def clip_behind_eye(gl, glu, glut):
    """Vertices behind the eye (w < 0): a triangle wholly behind draws nothing; one crossing the eye plane is cut at near (left)."""
    _clear(gl, 96, 64, viewport=(0, 0, 48, 64))
    load_frustum(gl, -0.75, 0.75, -1.0, 1.0, 1.0, 10.0)
    # Wholly behind the eye (z_eye > 0, so w_clip < 0): must not appear, not even mirrored.
    _tri(gl, (-1.0, -1.0, 2.0), (1.0, -1.0, 2.0), (0.0, 1.0, 3.0))
    # Crossing the eye plane: from z_eye = +2 (behind) to -3 (in front).
    _tri(gl, (-2.0, -1.5, 2.0), (1.0, -1.5, -3.0), (-0.5, 1.5, -3.0),
         (1, 1, 0), (0, 1, 1), (1, 0, 1))
    # A line from behind the eye to the front.
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex3f(0.6, 0.8, 1.5)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(0.3, -0.3, -2.0)
    gl.glEnd()
    # Right: the same ideas with glVertex4f in an identity projection.
    gl.glViewport(48, 0, 48, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    # All w negative: -w <= x <= w holds for no point, so nothing is drawn (no mirror image of
    # the equivalent w > 0 triangle).
    _tri(gl, (0.5, 0.5, 0.0, -1.0), (-0.5, 0.5, 0.0, -1.0), (0.0, -0.5, 0.0, -1.0))
    # w changes sign across the triangle: only the part with w > 0 inside the volume shows.
    _tri(gl, (-0.8, -0.8, 0.0, 1.0), (0.8, -0.6, 0.0, 1.0), (0.3, 0.9, 0.0, -0.5),
         (1, 0.5, 0), (0, 0.5, 1), (1, 1, 1))


@scene(feature=FEATURE, width=64, height=64)
def clip_outside(gl, glu, glut):
    """Triangles, lines and a quad wholly outside each plane draw nothing; only the small centre triangle is visible."""
    _clear(gl, 64, 64)
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    _tri(gl, (-0.3, -0.3, 0.0), (0.3, -0.25, 0.0), (0.0, 0.35, 0.0))
    outside = [
        ((-3.0, -0.5, 0.0), (-1.01, 0.0, 0.0), (-2.0, 0.5, 0.0)),      # left
        ((1.01, -0.5, 0.0), (3.0, 0.0, 0.0), (1.5, 0.5, 0.0)),        # right
        ((-0.5, -3.0, 0.0), (0.5, -1.02, 0.0), (0.0, -1.5, 0.0)),     # bottom
        ((-0.5, 1.5, 0.0), (0.5, 1.02, 0.0), (0.0, 3.0, 0.0)),        # top
        ((-0.5, -0.5, 1.5), (0.5, -0.5, 1.2), (0.0, 0.5, 2.0)),       # in front of near
        ((-0.5, -0.5, -1.5), (0.5, -0.5, -1.2), (0.0, 0.5, -2.0)),    # beyond far
        ((2.0, 2.0, 0.0), (5.0, 2.5, 0.0), (2.5, 5.0, 0.0)),          # beyond a corner
    ]
    for a, b, c in outside:
        _tri(gl, a, b, c, (1, 1, 1), (1, 1, 1), (1, 1, 1))
    # A triangle whose vertices are outside different planes but whose edges miss the square.
    _tri(gl, (-1.5, 0.8, 0.0), (-0.8, 1.5, 0.0), (-3.0, 3.0, 0.0), (1, 1, 1), (1, 1, 1), (1, 1, 1))
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex3f(-1.2, -2.0, 0.0)
    gl.glVertex3f(-1.05, 2.0, 0.0)
    gl.glVertex3f(0.0, 0.0, 1.5)
    gl.glVertex3f(0.5, 0.5, 1.1)
    gl.glEnd()
    rectangle(gl, gl.GL_QUADS, 1.2, 1.2, 2.0, 2.0, z=0.0)


@scene(feature=FEATURE, width=96, height=64)
def clip_big_triangle(gl, glu, glut):
    """Triangles far larger than the viewport (ortho, left; perspective floor, right): gradients continue smoothly, edges stay exact."""
    _clear(gl, 96, 64, viewport=(0, 0, 48, 64))
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    # Eight times the viewport: the visible part is a clear gradient.
    _tri(gl, (-8.0, -6.0, -0.5), (8.0, -6.0, -0.5), (0.0, 10.0, -0.5),
         (0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    # 6e5 across, in front: nearly one colour; its lower edge y = 0.2 x + 0.1 crosses the centre.
    _tri(gl, (-3.0e5, -3.0e5 * 0.2 + 0.1, 0.0), (3.0e5, 3.0e5 * 0.2 + 0.1, 0.0), (-3.0e5, 3.0e5, 0.0),
         (1.0, 1.0, 0.0), (1.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    # 2e6 across, nearest (glOrtho looks down -z, so larger z is nearer): its left edge x = 0.6 + 0.1 y runs down the right side.
    _tri(gl, (0.6 - 1.0e5, -1.0e6, 0.5), (0.6 + 1.0e5, 1.0e6, 0.5), (1.0e6, 0.0, 0.5),
         (1.0, 1.0, 1.0), (1.0, 0.5, 1.0), (0.5, 1.0, 1.0))
    gl.glViewport(48, 0, 48, 64)
    load_frustum(gl, -0.75, 0.75, -1.0, 1.0, 1.0, 10.0)
    # A floor 80 wide reaching from behind the eye (z = +3) to beyond far (z = -12).
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-40.0, -1.0, 3.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(40.0, -1.0, 3.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(40.0, -1.0, -12.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glVertex3f(-40.0, -1.0, -12.0)
    gl.glEnd()
    # A back wall 1e4 across at z = -6.
    _tri(gl, (-5.0e3, -5.0e3, -6.0), (5.0e3, -5.0e3, -6.0), (0.0, 5.0e3, -6.0),
         (0.2, 0.2, 0.2), (0.6, 0.6, 0.6), (0.4, 0.4, 1.0))


@scene(feature=FEATURE, width=96, height=72)
def clip_viewport_smaller(gl, glu, glut):
    """Viewport (16,12,64,48) inside a 96x72 window: triangles and thin lines stop at the viewport edge; the outside stays clear."""
    _clear(gl, 96, 72, viewport=(16, 12, 64, 48))
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    # glOrtho looks down -z: larger z is nearer, so the lines (z 0.7, 0.8) lie in front.
    # Fill the viewport corner to corner with a triangle that overshoots it.
    _tri(gl, (-1.6, -1.4, 0.5), (1.5, -1.3, 0.5), (-1.2, 1.6, 0.5),
         (0.6, 0.0, 0.0), (0.0, 0.6, 0.0), (0.0, 0.0, 0.6))
    _tri(gl, (0.2, 0.1, 0.0), (2.0, 0.5, 0.0), (0.9, 2.4, 0.0), (1, 1, 0), (0, 1, 1), (1, 0, 1))
    gl.glBegin(gl.GL_LINES)
    for k in range(5):
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex3f(-1.5, -0.9 + 0.2 * k, 0.7)
        gl.glColor3f(1.0, 0.0, 0.0)
        gl.glVertex3f(1.5, -0.7 + 0.2 * k, 0.7)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(-0.6, -2.0, 0.7)
    gl.glVertex3f(-0.4, 2.0, 0.7)
    gl.glEnd()
    # Lines exactly on the clip boundaries x = +-1 and y = +-1.
    rectangle(gl, gl.GL_LINE_LOOP, -1.0, -1.0, 1.0, 1.0, (1.0, 0.6, 0.0), 0.8)


@scene(feature=FEATURE, width=96, height=72)
def clip_viewport_wide_primitives(gl, glu, glut):
    """Wide lines and big points near the edge of a (16,12,64,48) viewport in a 96x72 window: where their pixels may spill past it."""
    _clear(gl, 96, 72, viewport=(16, 12, 64, 48))
    load_ortho(gl, -1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    # Big points with centres just inside each edge (they may cover pixels outside the viewport),
    # and just outside (culled whole).
    gl.glPointSize(9.0)
    gl.glBegin(gl.GL_POINTS)
    for k, (x, y) in enumerate(((-0.97, 0.0), (0.97, 0.3), (0.2, -0.96), (-0.3, 0.96),
                                (-1.05, -0.5), (1.05, -0.5), (0.6, 1.06), (0.6, -1.06))):
        gl.glColor3f(1.0 - 0.1 * k, 0.15 * k, 0.5)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(1.0)
    # Wide lines: one running along just inside the left edge, one crossing the right edge.
    gl.glLineWidth(5.0)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex2f(-0.98, -0.6)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glVertex2f(-0.98, 0.6)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex2f(0.3, 0.6)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glVertex2f(1.4, 0.7)
    gl.glEnd()
    gl.glLineWidth(1.0)
    # A triangle in the middle so the viewport is easy to find.
    _tri(gl, (-0.4, -0.5, 0.0), (0.4, -0.5, 0.0), (0.0, 0.3, 0.0))


def _quad(gl, corners, colours):
    gl.glBegin(gl.GL_QUADS)
    for v, col in zip(corners, colours):
        gl.glColor3f(*col)
        gl.glVertex3f(*v)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def clip_quad_split(gl, glu, glut):
    """Non-planar smooth quads: left pair in one batch with a quad that needs clipping (the whole
    draw is split along the other diagonal in Mesa), right pair drawn after a state change."""
    _clear(gl, 96, 64)
    load_ortho(gl, -1.5, 1.5, -1.0, 1.0, -1.0, 1.0)
    colours = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (0.1, 0.1, 0.1))
    # Two glBegin(GL_QUADS) blocks back to back: one draw; the second crosses the far plane.
    _quad(gl, ((-1.4, -0.9, 0.0), (-0.8, -0.9, 0.0), (-0.8, 0.9, 0.0), (-1.4, 0.9, 0.6)), colours)
    _quad(gl, ((-0.7, -0.9, 0.0), (-0.1, -0.9, 0.0), (-0.1, 0.9, 0.0), (-0.7, 0.9, -3.0)), colours)
    # A state change between the blocks makes two draws: the inside quad keeps the first diagonal.
    _quad(gl, ((0.1, -0.9, 0.0), (0.7, -0.9, 0.0), (0.7, 0.9, 0.0), (0.1, 0.9, 0.6)), colours)
    gl.glDepthFunc(gl.GL_LEQUAL)
    _quad(gl, ((0.8, -0.9, 0.0), (1.4, -0.9, 0.0), (1.4, 0.9, 0.0), (0.8, 0.9, -3.0)), colours)
