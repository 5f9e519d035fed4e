"""GLU quadrics: gluSphere, gluCylinder, gluDisk and gluPartialDisk in every draw style, normal
mode and orientation, textured, degenerate, and their errors through the GLU_ERROR callback.

softrender generates libGLU 9.0.2's calls itself (softrender/glu_quadrics.py); the reference is
the system's libGLU on Mesa. Most scenes draw the same four shapes in a 2x2 grid: a sphere
(top left), a cone-like cylinder (top right), a disk with a hole (bottom left) and a partial disk
without one (bottom right), each tilted so that its sides and caps face the camera.
"""
from __future__ import annotations

from . import scene
from .lighting import _light, _material, camera
from .textures import checker_image, texture_2d
from ..trace import CallbackRef

FEATURE = "quadrics"
W = H = 64


def _view(gl, glu, lit=True, w=W, h=H):
    camera(gl, glu, w, h, fovy=30.0, eye=(0.0, 0.0, 8.0))
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        _light(gl, 0, (0.4, 0.7, 1.0, 0.0), ambient=(0.15, 0.15, 0.15, 1.0))
        _material(gl, ambient=(0.3, 0.2, 0.1, 1.0), diffuse=(0.8, 0.6, 0.3, 1.0),
                  specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    else:
        gl.glColor3f(0.9, 0.7, 0.3)


def _quadric(glu, style, normals, orientation=None, texture=False):
    q = glu.gluNewQuadric()
    glu.gluQuadricDrawStyle(q, style)
    glu.gluQuadricNormals(q, normals)
    if orientation is not None:
        glu.gluQuadricOrientation(q, orientation)
    if texture:
        glu.gluQuadricTexture(q, True)
    return q


def _at(gl, x, y, tilt=-60.0, spin=20.0):
    gl.glPushMatrix()
    gl.glTranslatef(x, y, 0.0)
    gl.glRotatef(tilt, 1.0, 0.0, 0.0)
    gl.glRotatef(spin, 0.0, 0.0, 1.0)


def _four(gl, glu, q, colours=None):
    """The four shapes in the grid; `colours`: one glColor3f before each (unlit scenes)."""
    shapes = [
        (-1.0, 1.0, lambda: glu.gluSphere(q, 0.8, 12, 8)),
        (1.0, 1.0, lambda: (gl.glTranslatef(0.0, 0.0, -0.6), glu.gluCylinder(q, 0.7, 0.25, 1.2, 10, 3))),
        (-1.0, -1.0, lambda: glu.gluDisk(q, 0.3, 0.85, 12, 3)),
        (1.0, -1.0, lambda: glu.gluPartialDisk(q, 0.0, 0.85, 10, 3, 30.0, 250.0)),
    ]
    for k, (x, y, draw) in enumerate(shapes):
        if colours is not None:
            gl.glColor3f(*colours[k])
        _at(gl, x, y)
        draw()
        gl.glPopMatrix()


COLOURS = [(0.9, 0.3, 0.2), (0.3, 0.8, 0.3), (0.3, 0.5, 0.9), (0.9, 0.8, 0.2)]


def _styled(name, style_name, normals_name, lit, doc):
    def draw(gl, glu, glut):
        _view(gl, glu, lit)
        q = _quadric(glu, getattr(glu, style_name), getattr(glu, normals_name))
        _four(gl, glu, q, None if lit else COLOURS)
        glu.gluDeleteQuadric(q)
    draw.__name__ = name
    draw.__doc__ = doc
    scene(FEATURE, W, H)(draw)


_styled("quadrics_fill_smooth_lit", "GLU_FILL", "GLU_SMOOTH", True,
        "The four quadrics filled with GLU_SMOOTH normals, lit by one directional light: a sphere "
        "(12 slices, 8 stacks, its poles as triangle fans), a cylinder narrowing to a top radius "
        "of 0.25, a disk with a hole (3 loops of quad strips) and a partial disk from 30 degrees "
        "sweeping 250 (a centre fan, then quad strips).")
_styled("quadrics_fill_flat_lit", "GLU_FILL", "GLU_FLAT", True,
        "The four quadrics filled with GLU_FLAT normals (one per face, libGLU's half-slice "
        "angles) under smooth shading: where libGLU sets no normal before a vertex (the first of "
        "each sphere strip pair, a fan's apex) that vertex keeps the previous normal.")
_styled("quadrics_fill_none_unlit", "GLU_FILL", "GLU_NONE", False,
        "The four quadrics filled with GLU_NONE normals, unlit, one colour each.")
_styled("quadrics_line_smooth_lit", "GLU_LINE", "GLU_SMOOTH", True,
        "GLU_LINE, lit with smooth normals: the sphere's latitude and longitude line strips, the "
        "cylinder's stack rings (inner ones, then both ends) and slice lines (their normal set "
        "before glBegin), the disks' loops and spokes (the partial disk's last spoke too).")
_styled("quadrics_line_flat_lit", "GLU_LINE", "GLU_FLAT", True,
        "GLU_LINE with GLU_FLAT normals, lit: the rings take the face normals, the sphere's "
        "meridians the half-stack ones.")
_styled("quadrics_silhouette_smooth_lit", "GLU_SILHOUETTE", "GLU_SMOOTH", True,
        "GLU_SILHOUETTE, lit with smooth normals: as GLU_LINE for the sphere, only the end rings "
        "and slice lines for the cylinder, the outer and inner edge of the disk, and the outline "
        "of the partial disk (its two radial edges, then both arcs).")


@scene(FEATURE, W, H)
def quadrics_points(gl, glu, glut):
    """GLU_POINT with 2-pixel points, lit with smooth normals (left column) and unlit with
    GLU_NONE in colour (right column): each shape's vertices as GL_POINTS in libGLU's order
    (the sphere stack by stack, the cylinder and disks slice by slice)."""
    _view(gl, glu, True)
    gl.glPointSize(2.0)
    q = _quadric(glu, glu.GLU_POINT, glu.GLU_SMOOTH)
    _at(gl, -1.0, 1.0)
    glu.gluSphere(q, 0.8, 10, 6)
    gl.glPopMatrix()
    _at(gl, -1.0, -1.0)
    glu.gluCylinder(q, 0.6, 0.6, 1.0, 9, 3)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    glu.gluQuadricNormals(q, glu.GLU_NONE)
    gl.glColor3f(0.4, 0.9, 0.9)
    _at(gl, 1.0, 1.0)
    glu.gluDisk(q, 0.2, 0.85, 10, 3)
    gl.glPopMatrix()
    _at(gl, 1.0, -1.0)
    glu.gluPartialDisk(q, 0.0, 0.85, 8, 2, -20.0, 200.0)
    gl.glPopMatrix()


def _checker(gl):
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT,
               env=gl.GL_MODULATE)


@scene(FEATURE, W, H)
def quadrics_textured_fill(gl, glu, glut):
    """gluQuadricTexture on, filled, lit with smooth normals, a 16x16 checker (8-texel squares)
    modulating the lit colour: the sphere as quad strips only (libGLU draws no pole fans while
    texturing; s runs 1 to 0 around, t 1 to 0 down), the cylinder (t up its height), the disks'
    coordinates about (0.5, 0.5) scaled by radius / outer radius."""
    _view(gl, glu, True)
    _checker(gl)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_SMOOTH, texture=True)
    _four(gl, glu, q)


@scene(FEATURE, W, H)
def quadrics_textured_lines(gl, glu, glut):
    """gluQuadricTexture with GLU_LINE (sphere, partial disk) and GLU_SILHOUETTE (cylinder, disk
    with inner radius equal to the outer: one circle), unlit, the checker modulating white: each
    line's texture coordinates as libGLU gives them per vertex."""
    _view(gl, glu, False)
    gl.glColor3f(1.0, 1.0, 1.0)
    _checker(gl)
    q = _quadric(glu, glu.GLU_LINE, glu.GLU_NONE, texture=True)
    _at(gl, -1.0, 1.0)
    glu.gluSphere(q, 0.8, 12, 8)
    gl.glPopMatrix()
    _at(gl, 1.0, -1.0)
    glu.gluPartialDisk(q, 0.2, 0.85, 10, 3, 30.0, 250.0)
    gl.glPopMatrix()
    glu.gluQuadricDrawStyle(q, glu.GLU_SILHOUETTE)
    _at(gl, 1.0, 1.0)
    glu.gluCylinder(q, 0.6, 0.3, 1.0, 10, 3)
    gl.glPopMatrix()
    _at(gl, -1.0, -1.0)
    glu.gluDisk(q, 0.7, 0.7, 12, 2)
    gl.glPopMatrix()


@scene(FEATURE, W, H)
def quadrics_inside(gl, glu, glut):
    """GLU_INSIDE orientation with back faces culled: the shapes' windings and normals reversed,
    so the far, inner half of the sphere and cylinder shows, lit from inside; the disks face
    away (culled) except where tilted past the edge. Sphere and cylinder smooth, disks flat;
    the sphere textured (its inside strips swap vertex and texture order)."""
    _view(gl, glu, True)
    gl.glEnable(gl.GL_CULL_FACE)
    _checker(gl)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_SMOOTH, glu.GLU_INSIDE, texture=True)
    _at(gl, -1.0, 1.0)
    glu.gluSphere(q, 0.8, 12, 8)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_TEXTURE_2D)
    glu.gluQuadricTexture(q, False)
    _at(gl, 1.0, 1.0)
    glu.gluCylinder(q, 0.7, 0.25, 1.2, 10, 3)
    gl.glPopMatrix()
    _at(gl, -1.0, -1.0, tilt=110.0)
    glu.gluSphere(q, 0.8, 12, 8)        # untextured: with its pole fans, reversed inside
    gl.glPopMatrix()
    glu.gluQuadricNormals(q, glu.GLU_FLAT)
    _at(gl, 1.0, -1.0, tilt=150.0)
    glu.gluPartialDisk(q, 0.0, 0.85, 10, 3, 30.0, 250.0)
    gl.glPopMatrix()


@scene(FEATURE, 96, H)
def quadrics_partial_disk_sweeps(gl, glu, glut):
    """gluPartialDisk's angle rules, filled and outlined, flat on the screen, 3 x 2: a sweep of
    90 from 0; of -90 from 45 (negative: start += sweep, sweep = -sweep); of 400 (clamped to
    360, a whole disk: no radial edges); of -400 (libGLU turns a sweep below -360 into +360);
    of 270 from -45 with an inner radius, outlined (GLU_SILHOUETTE: both radial edges and both
    arcs); and of 360 as GLU_LINE (slices2 = slices: no repeated last spoke)."""
    _view(gl, glu, False, w=96, h=H)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_NONE)
    cases = [(0.0, 0.0, 90.0, glu.GLU_FILL), (0.0, 45.0, -90.0, glu.GLU_FILL),
             (0.2, 10.0, 400.0, glu.GLU_FILL), (0.0, 10.0, -400.0, glu.GLU_FILL),
             (0.3, -45.0, 270.0, glu.GLU_SILHOUETTE), (0.3, 0.0, 360.0, glu.GLU_LINE)]
    for k, (inner, start, sweep, style) in enumerate(cases):
        gl.glColor3f(*COLOURS[k % 4])
        glu.gluQuadricDrawStyle(q, style)
        gl.glPushMatrix()
        gl.glTranslatef(-2.0 + 2.0 * (k % 3), 0.9 - 1.8 * (k // 3), 0.0)
        glu.gluPartialDisk(q, inner, 0.8, 9, 2, start, sweep)
        gl.glPopMatrix()


@scene(FEATURE, 32, 32)
def quadrics_partial_disk_infinite_angles(gl, glu, glut):
    """Found by the fuzzer (seed 1, sequence 448): gluPartialDisk with a start angle of 1e300
    (inf as a float) and with an infinite sweep: libm's sin and cos of inf are NaN, so libGLU
    issues NaN vertices and nothing draws, no error; then a quarter disk that draws."""
    _view(gl, glu, False, w=32, h=32)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_NONE)
    gl.glColor3f(*COLOURS[0])
    glu.gluPartialDisk(q, 0.058, 0.542, 8, 1, 1e300, 51.346)
    glu.gluPartialDisk(q, 0.1, 0.8, 8, 1, 10.0, float("inf"))
    gl.glGetError()
    gl.glColor3f(*COLOURS[1])
    glu.gluPartialDisk(q, 0.0, 0.8, 9, 2, 0.0, 90.0)


@scene(FEATURE, 96, H)
def quadrics_degenerate(gl, glu, glut):
    """Degenerate arguments, lit (smooth normals), 3 x 2: a cylinder with base radius 0 (a cone
    standing on its apex) and one with top radius 0 (zero-area quads at the apex); a sphere of
    2 slices and 1 stack (its fans alone); a sphere of 300 slices (clamped to 239) and 3
    stacks; a disk whose inner radius equals its outer (nothing filled); a zero radius sphere
    (every vertex at the centre)."""
    _view(gl, glu, True, w=96, h=H)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_SMOOTH)
    calls = [lambda: glu.gluCylinder(q, 0.0, 0.7, 1.2, 8, 2),
             lambda: glu.gluCylinder(q, 0.7, 0.0, 1.2, 8, 2),
             lambda: glu.gluSphere(q, 0.8, 2, 1),
             lambda: glu.gluSphere(q, 0.8, 300, 3),
             lambda: glu.gluDisk(q, 0.6, 0.6, 10, 2),
             lambda: glu.gluSphere(q, 0.0, 8, 4)]
    for k, call in enumerate(calls):
        _at(gl, -2.0 + 2.0 * (k % 3), 0.9 - 1.8 * (k // 3), tilt=-70.0)
        gl.glScalef(0.8, 0.8, 0.8)          # (each shape whole in the view: none clipped)
        gl.glTranslatef(0.0, 0.0, -0.5 if k < 2 else 0.0)
        call()
        gl.glPopMatrix()


@scene(FEATURE, 32, 32)
def quadrics_errors(gl, glu, glut):
    """Errors through the GLU_ERROR callback (a registered callback that stores the code it
    receives as GL_FOG_START, queried after each call): negative slices, zero stacks, a negative
    radius, a cylinder of zero height and equal radii (zero length), a partial disk whose inner
    radius exceeds its outer and one of zero outer radius give GLU_INVALID_VALUE; bad draw style,
    normals and orientation enums give GLU_INVALID_ENUM and leave the state alone (the sphere
    drawn last is still filled). None of them is a GL error."""
    gl.glViewport(0, 0, 32, 32)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    q = glu.gluNewQuadric()
    glu.gluQuadricCallback(q, glu.GLU_ERROR, CallbackRef("glu_error_to_fog_start"))
    calls = [lambda: glu.gluSphere(q, 0.5, -3, 4), lambda: glu.gluSphere(q, 0.5, 6, 0),
             lambda: glu.gluSphere(q, -1.0, 6, 4), lambda: glu.gluCylinder(q, 0.5, 0.5, 0.0, 6, 2),
             lambda: glu.gluCylinder(q, 0.5, -0.5, 1.0, 6, 2),
             lambda: glu.gluPartialDisk(q, 0.9, 0.5, 6, 2, 0.0, 90.0),
             lambda: glu.gluDisk(q, 0.0, 0.0, 6, 2), lambda: glu.gluDisk(q, 0.0, 0.5, 1, 2),
             lambda: glu.gluQuadricDrawStyle(q, 0x1234), lambda: glu.gluQuadricNormals(q, glu.GLU_FILL),
             lambda: glu.gluQuadricOrientation(q, glu.GLU_SMOOTH)]
    for call in calls:
        gl.glFogf(gl.GL_FOG_START, 0.0)
        call()
        gl.glGetFloatv(gl.GL_FOG_START)
    gl.glGetError()
    gl.glColor3f(0.9, 0.9, 0.2)
    glu.gluSphere(q, 0.7, 10, 6)
    glu.gluQuadricCallback(q, glu.GLU_ERROR, None)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    glu.gluSphere(q, 0.5, 1, 4)              # no callback: nothing reported, nothing drawn
    gl.glGetFloatv(gl.GL_FOG_START)
    glu.gluDeleteQuadric(q)


@scene(FEATURE, W, H)
def quadrics_display_list(gl, glu, glut):
    """Quadrics compiled into a display list (GL_COMPILE): a smooth sphere, a flat cylinder and
    a textured disk, called three times with different translations and colour-material
    colours; the list holds libGLU's calls, replayed through the list's vertex store."""
    _view(gl, glu, True)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glNewList(1, gl.GL_COMPILE)
    q = _quadric(glu, glu.GLU_FILL, glu.GLU_SMOOTH)
    glu.gluSphere(q, 0.5, 10, 6)
    glu.gluQuadricNormals(q, glu.GLU_FLAT)
    gl.glTranslatef(0.0, 0.0, -0.9)
    glu.gluCylinder(q, 0.3, 0.3, 0.6, 8, 1)
    gl.glTranslatef(0.0, 0.0, 0.9)
    glu.gluDisk(q, 0.55, 0.7, 10, 1)
    gl.glEndList()
    for k, (x, y) in enumerate(((-1.0, 1.0), (1.0, 0.5), (0.0, -1.0))):
        gl.glColor3f(*COLOURS[k])
        _at(gl, x, y)
        gl.glCallList(1)
        gl.glPopMatrix()
