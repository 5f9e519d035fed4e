"""Lighting: normals, the eight lights, materials, the light model, colour material, two-sided
lighting, GL_NORMALIZE / GL_RESCALE_NORMAL, Gouraud and flat shading of lit primitives.

Most scenes draw the course's unit sphere: GL_QUADS in latitude/longitude steps dp, each vertex's
normal equal to its position (`sphere_quads`). The camera is gluPerspective + gluLookAt from +z.
Every lit scene is registered twice: `<name>` with glShadeModel(GL_SMOOTH) (Gouraud: colours
interpolated from the lit vertices) and `<name>_flat` with GL_FLAT (each primitive in its
provoking vertex's lit colour: the last vertex of a quad, strip or fan triangle).

All scenes use OpenGL's lighting equation (lighting_model "opengl"): the course mode of
softrender.Context has no Mesa counterpart and is tested by tests/test_course_mode.py.

The bench uses `sphere_quads`, `draw_sphere_immediate` and `draw_sphere_arrays`.
"""
from __future__ import annotations

import math

import numpy as np

from . import scene

FEATURE = "lighting"
W, H = 128, 96
FLOOR = (0.6, 0.7, 0.6, 1.0)


# ---------------------------------------------------------------------------------------------
# geometry

def sphere_quads(dp: float, radius: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """The course's unit sphere as GL_QUADS: latitude t in [-pi/2, pi/2) and longitude p in
    [0, 2 pi) in steps dp, each quad (t, p), (t, p + dp), (t + dp, p + dp), (t + dp, p),
    counter-clockwise seen from outside. Returns (positions (4Q, 3), normals (4Q, 3)) float64;
    the normals are the unit positions. dp = pi/16 gives 512 quads, pi/64 8,192."""
    n_lat = int(round(math.pi / dp))
    n_lon = int(round(2.0 * math.pi / dp))
    t = -math.pi / 2 + np.arange(n_lat + 1) * (math.pi / n_lat)
    p = np.arange(n_lon + 1) * (2.0 * math.pi / n_lon)
    ti, pj = np.meshgrid(np.arange(n_lat), np.arange(n_lon), indexing="ij")
    corners = [(ti, pj), (ti, pj + 1), (ti + 1, pj + 1), (ti + 1, pj)]
    quads = np.empty((n_lat, n_lon, 4, 3))
    for k, (a, b) in enumerate(corners):
        ct, st = np.cos(t[a]), np.sin(t[a])
        quads[:, :, k, 0] = ct * np.cos(p[b])
        quads[:, :, k, 1] = st
        quads[:, :, k, 2] = -ct * np.sin(p[b])
    normals = quads.reshape(-1, 3)
    return normals * radius, normals.copy()


def draw_sphere_immediate(gl, dp: float, radius: float = 1.0, normal_scale: float = 1.0):
    """glBegin(GL_QUADS) with glNormal3f + glVertex3f per vertex."""
    positions, normals = sphere_quads(dp, radius)
    normals = normals * normal_scale
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), (nx, ny, nz) in zip(positions.tolist(), normals.tolist()):
        gl.glNormal3f(nx, ny, nz)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def draw_sphere_arrays(gl, dp: float, radius: float = 1.0):
    """The same sphere through glVertexPointer/glNormalPointer and one glDrawArrays."""
    positions, normals = sphere_quads(dp, radius)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions.astype(np.float32))
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals.astype(np.float32))
    gl.glDrawArrays(gl.GL_QUADS, 0, len(positions))
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def camera(gl, glu, w=W, h=H, fovy=30.0, eye=(0.0, 0.0, 7.0), center=(0.0, 0.0, 0.0), up=(0.0, 1.0, 0.0),
           clear=(0.05, 0.05, 0.1, 1.0)):
    """Viewport, clear (depth too), gluPerspective and gluLookAt; depth test on, lighting off."""
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(*clear)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, w / h, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, *center, *up)


def lit_scene(name: str, width: int = W, height: int = H, feature: str = FEATURE):
    """Register `func(gl, glu, glut, shade)` twice: `name` (GL_SMOOTH) and `name_flat` (GL_FLAT)."""
    def register(func):
        doc = (func.__doc__ or "").strip()
        for suffix, mode, words in (("", "GL_SMOOTH", "Gouraud"), ("_flat", "GL_FLAT", "flat")):
            def bound(gl, glu, glut, _mode=mode):
                gl.glShadeModel(getattr(gl, _mode))
                func(gl, glu, glut)
            bound.__name__ = name + suffix
            bound.__doc__ = f"{doc} ({words} shading.)"
            scene(feature=feature, width=width, height=height)(bound)
        return func
    return register


def _light(gl, index, position, diffuse=(1.0, 1.0, 1.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0),
           specular=(1.0, 1.0, 1.0, 1.0)):
    light = gl.GL_LIGHT0 + index
    gl.glLightfv(light, gl.GL_POSITION, list(position))
    gl.glLightfv(light, gl.GL_DIFFUSE, list(diffuse))
    gl.glLightfv(light, gl.GL_AMBIENT, list(ambient))
    gl.glLightfv(light, gl.GL_SPECULAR, list(specular))
    gl.glEnable(light)


# ---------------------------------------------------------------------------------------------
# the sphere at three resolutions

def _one_light_sphere(gl, glu, dp):
    camera(gl, glu)
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0.0, 0.0)
    gl.glRotatef(30.0, 1.0, 0.0, 0.0)
    draw_sphere_immediate(gl, dp)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0.0, 0.0)
    gl.glRotatef(-20.0, 0.0, 1.0, 0.0)
    draw_sphere_arrays(gl, dp)
    gl.glPopMatrix()


@lit_scene("lit_sphere_pi16")
def _sphere_pi16(gl, glu, glut):
    """The course's unit sphere of GL_QUADS at dp = pi/16 (512 quads), default material, one white directional light from the upper right front: left immediate mode, right vertex arrays."""
    _one_light_sphere(gl, glu, math.pi / 16)


@lit_scene("lit_sphere_pi8")
def _sphere_pi8(gl, glu, glut):
    """The unit sphere at dp = pi/8 (128 quads): facets visible, lit at the vertices only."""
    _one_light_sphere(gl, glu, math.pi / 8)


@lit_scene("lit_sphere_pi32")
def _sphere_pi32(gl, glu, glut):
    """The unit sphere at dp = pi/32 (2,048 quads): nearly smooth shading."""
    _one_light_sphere(gl, glu, math.pi / 32)


def _spheres_row(gl, n, spacing, dp=math.pi / 16, radius=0.8, per_sphere=None, arrays=False):
    """n spheres in a row along x, centred; per_sphere(i) runs before sphere i is drawn."""
    for i in range(n):
        gl.glPushMatrix()
        gl.glTranslatef((i - (n - 1) / 2) * spacing, 0.0, 0.0)
        if per_sphere is not None:
            per_sphere(i)
        if arrays:
            draw_sphere_arrays(gl, dp, radius)
        else:
            draw_sphere_immediate(gl, dp, radius)
        gl.glPopMatrix()


def grid(gl, x0, x1, z0, z1, n, y=0.0, normal=(0.0, 1.0, 0.0)):
    """A floor of n x n GL_QUADS at height y (counter-clockwise seen from above), one normal."""
    gl.glNormal3f(*normal)
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        xa, xb = x0 + (x1 - x0) * i / n, x0 + (x1 - x0) * (i + 1) / n
        for j in range(n):
            za, zb = z0 + (z1 - z0) * j / n, z0 + (z1 - z0) * (j + 1) / n
            gl.glVertex3f(xa, y, za)
            gl.glVertex3f(xa, y, zb)
            gl.glVertex3f(xb, y, zb)
            gl.glVertex3f(xb, y, za)
    gl.glEnd()


def _material(gl, face=None, ambient=None, diffuse=None, specular=None, emission=None, shininess=None):
    face = gl.GL_FRONT_AND_BACK if face is None else face
    for pname, value in ((gl.GL_AMBIENT, ambient), (gl.GL_DIFFUSE, diffuse), (gl.GL_SPECULAR, specular),
                         (gl.GL_EMISSION, emission)):
        if value is not None:
            gl.glMaterialfv(face, pname, list(value))
    if shininess is not None:
        gl.glMaterialf(face, gl.GL_SHININESS, shininess)


# ---------------------------------------------------------------------------------------------
# lights of each kind

@lit_scene("lit_sun_and_lamp", 160, 96)
def _sun_and_lamp(gl, glu, glut):
    """The course's two lights: a warm sun, directional from (0, 1, 0.2, 0), and a blue lamp, positional at (11, -2, 3, 1), on three spheres and a floor; the lamp lights the right sides from below."""
    camera(gl, glu, 160, 96, fovy=35.0, eye=(0.0, 2.0, 9.0), center=(0.0, -0.3, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.0, 1.0, 0.2, 0.0), diffuse=(1.0, 0.9, 0.7, 1.0), ambient=(0.1, 0.1, 0.1, 1.0))
    _light(gl, 1, (11.0, -2.0, 3.0, 1.0), diffuse=(0.3, 0.5, 1.0, 1.0))
    _spheres_row(gl, 3, 2.6, radius=1.0)
    _material(gl, diffuse=FLOOR, ambient=FLOOR)   # the floor's own material (a new draw, as in Mesa)
    grid(gl, -5.0, 5.0, -4.0, 3.0, 10, y=-1.0)


@lit_scene("lit_directional")
def _directional(gl, glu, glut):
    """Three directional lights (red from the left, green from above, blue from the front-right) on a sphere and a floor: colours add where the lights overlap."""
    camera(gl, glu, eye=(0.0, 2.5, 7.0), center=(0.0, -0.3, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (-1.0, 0.2, 0.3, 0.0), diffuse=(0.9, 0.2, 0.1, 1.0))
    _light(gl, 1, (0.0, 1.0, 0.0, 0.0), diffuse=(0.1, 0.7, 0.2, 1.0))
    _light(gl, 2, (0.7, 0.3, 1.0, 0.0), diffuse=(0.2, 0.3, 0.9, 1.0))
    draw_sphere_immediate(gl, math.pi / 16, 1.0)
    _material(gl, diffuse=FLOOR, ambient=FLOOR)   # the floor's own material (a new draw, as in Mesa)
    grid(gl, -4.0, 4.0, -4.0, 3.0, 8, y=-1.0)


@lit_scene("lit_positional")
def _positional(gl, glu, glut):
    """A positional light (w = 1) just above a finely tessellated floor and beside a sphere: a bright pool under it, the sphere lit from the near side only; a second one with w = 2 (the same point, homogeneous)."""
    camera(gl, glu, eye=(0.0, 3.0, 7.0), center=(0.0, -0.5, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (-1.5, 0.2, 0.5, 1.0), diffuse=(1.0, 0.8, 0.5, 1.0))
    _light(gl, 1, (3.0, 1.0, -1.0, 2.0), diffuse=(0.3, 0.5, 1.0, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(0.8, 0.0, 0.0)
    draw_sphere_immediate(gl, math.pi / 16, 0.8)
    gl.glPopMatrix()
    _material(gl, diffuse=FLOOR, ambient=FLOOR)   # the floor's own material (a new draw, as in Mesa)
    grid(gl, -4.0, 4.0, -3.0, 3.0, 24, y=-0.8)


def _spot_panels(gl, glu, settings, w=160, h=64):
    """One panel per (cutoff, exponent): a floor lit by a spot pointing down from above."""
    n = len(settings)
    pw = w // n
    for i, (cutoff, exponent) in enumerate(settings):
        gl.glViewport(i * pw, 0, pw, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50.0, pw / h, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(0.0, 4.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.1, 2.0, 0.15, 1.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.0, -1.0, 0.05])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
        grid(gl, -3.0, 3.0, -3.0, 3.0, 30)


def _spot_setup(gl, glu, w=160, h=64):
    camera(gl, glu, w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1.0, 1.0, 0.8, 1.0])
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])


@lit_scene("lit_spot_cutoff", 160, 64)
def _spot_cutoff(gl, glu, glut):
    """A spot light over a tessellated floor with cutoff 10, 25, 45 and 90 degrees (exponent 0): discs of light with vertex-stepped edges, wider from left to right."""
    _spot_setup(gl, glu)
    _spot_panels(gl, glu, [(10.0, 0.0), (25.0, 0.0), (45.0, 0.0), (90.0, 0.0)])


@lit_scene("lit_spot_exponent", 160, 64)
def _spot_exponent(gl, glu, glut):
    """The same spot at cutoff 60 with exponent 0, 2, 16 and 128: the pool narrows and softens to a hot spot from left to right."""
    _spot_setup(gl, glu)
    _spot_panels(gl, glu, [(60.0, 0.0), (60.0, 2.0), (60.0, 16.0), (60.0, 128.0)])


@lit_scene("lit_attenuation", 160, 64)
def _attenuation(gl, glu, glut):
    """A positional light over a floor with attenuation (k0, k1, k2) = (2, 0, 0), (0.5, 0.5, 0), (0.3, 0, 0.4), (1, 0.2, 0.1): dimmer with distance; ambient attenuates too."""
    camera(gl, glu, 160, 64)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.2, 0.1, 0.1, 1.0])
    settings = [(2.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.3, 0.0, 0.4), (1.0, 0.2, 0.1)]
    for i, (k0, k1, k2) in enumerate(settings):
        gl.glViewport(i * 40, 0, 40, 64)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        glu.gluPerspective(50.0, 40 / 64, 1.0, 20.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        glu.gluLookAt(0.0, 4.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.2, 1.0, 0.3, 1.0])
        gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, k0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, k1)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, k2)
        grid(gl, -3.0, 3.0, -3.0, 3.0, 24)


@lit_scene("lit_spot_attenuated", 96, 96)
def _spot_attenuated(gl, glu, glut):
    """A spot (cutoff 40, exponent 4) that is also attenuated, with a specular material (shininess 0, so Mesa's program raises n.L to itself), on a floor and a sphere."""
    camera(gl, glu, 96, 96, eye=(0.0, 3.5, 5.0), center=(0.0, -0.5, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (-0.5, 2.5, 1.0, 1.0), diffuse=(1.0, 0.9, 0.6, 1.0), specular=(0.6, 0.6, 0.6, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, [0.3, -1.0, -0.4])
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 4.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.3)
    _material(gl, specular=(0.5, 0.5, 0.5, 1.0), shininess=0.0)
    draw_sphere_immediate(gl, math.pi / 16, 0.7)
    _material(gl, diffuse=FLOOR, ambient=FLOOR)   # the floor's own material (a new draw, as in Mesa)
    grid(gl, -3.0, 3.0, -3.0, 3.0, 24, y=-0.7)


@lit_scene("lit_eight_lights", 128, 96)
def _eight_lights(gl, glu, glut):
    """All eight lights at once, each a different colour and kind (directional, positional, spot, attenuated), on a sphere over a floor."""
    camera(gl, glu, 128, 96, eye=(0.0, 3.0, 7.0), center=(0.0, -0.3, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    colours = [(0.5, 0.0, 0.0), (0.0, 0.5, 0.0), (0.0, 0.0, 0.5), (0.4, 0.4, 0.0),
               (0.4, 0.0, 0.4), (0.0, 0.4, 0.4), (0.3, 0.3, 0.3), (0.5, 0.25, 0.0)]
    positions = [(1.0, 0.0, 0.5, 0.0), (-1.0, 0.5, 0.5, 0.0), (0.0, 1.0, 0.0, 0.0), (2.0, 1.0, 1.0, 1.0),
                 (-2.0, 0.5, 1.5, 1.0), (0.0, 2.0, -2.0, 1.0), (0.5, 3.0, 0.5, 1.0), (-1.0, -0.5, 2.0, 1.0)]
    for i in range(8):
        _light(gl, i, positions[i], diffuse=colours[i] + (1.0,), specular=(0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT6, gl.GL_SPOT_DIRECTION, [0.0, -1.0, 0.0])
    gl.glLightf(gl.GL_LIGHT6, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glLightf(gl.GL_LIGHT6, gl.GL_SPOT_EXPONENT, 2.0)
    gl.glLightf(gl.GL_LIGHT7, gl.GL_QUADRATIC_ATTENUATION, 0.2)
    gl.glLightf(gl.GL_LIGHT4, gl.GL_LINEAR_ATTENUATION, 0.3)
    draw_sphere_immediate(gl, math.pi / 16, 1.0)
    _material(gl, diffuse=FLOOR, ambient=FLOOR)   # the floor's own material (a new draw, as in Mesa)
    grid(gl, -4.0, 4.0, -4.0, 3.0, 16, y=-1.0)


# ---------------------------------------------------------------------------------------------
# materials

@lit_scene("lit_material_cases", 144, 64)
def _material_cases(gl, glu, glut):
    """The course's three cases with one glColor3f(0.9, 0.4, 0.2): lighting off (flat orange disc), lighting on without colour material (the grey default material), on with GL_COLOR_MATERIAL (lit orange)."""
    camera(gl, glu, 144, 64, fovy=22.0, eye=(0.0, 0.0, 9.0))
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    gl.glColor3f(0.9, 0.4, 0.2)

    def case(i):
        if i == 0:
            gl.glDisable(gl.GL_LIGHTING)
        elif i == 1:
            gl.glEnable(gl.GL_LIGHTING)
        else:
            gl.glEnable(gl.GL_COLOR_MATERIAL)
    _spheres_row(gl, 3, 2.4, radius=1.0, per_sphere=case)


@lit_scene("lit_color_material_modes", 160, 64)
def _color_material_modes(gl, glu, glut):
    """glColorMaterial(GL_FRONT_AND_BACK, mode) for GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE (left to right), the colour changing per vertex; then the tracked material queried."""
    camera(gl, glu, 160, 64, fovy=20.0, eye=(0.0, 0.0, 12.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0), ambient=(0.3, 0.3, 0.3, 1.0))
    _material(gl, ambient=(0.2, 0.2, 0.3, 1.0), diffuse=(0.5, 0.5, 0.5, 1.0),
              specular=(0.6, 0.6, 0.6, 1.0), emission=(0.0, 0.0, 0.0, 1.0), shininess=20.0)
    modes = [gl.GL_EMISSION, gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_AMBIENT_AND_DIFFUSE]
    positions, normals = sphere_quads(math.pi / 16, 0.9)
    for i, mode in enumerate(modes):
        gl.glPushMatrix()
        gl.glTranslatef((i - 2) * 2.0, 0.0, 0.0)
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, mode)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_QUADS)
        for (x, y, z), (nx, ny, nz) in zip(positions.tolist(), normals.tolist()):
            gl.glColor3f(0.5 + 0.5 * nx, 0.5 + 0.4 * ny, 0.3 + 0.3 * nz)
            gl.glNormal3f(nx, ny, nz)
            gl.glVertex3f(x, y, z)
        gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glPopMatrix()
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_EMISSION)
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)
        gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE)
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR)
        _material(gl, ambient=(0.2, 0.2, 0.3, 1.0), diffuse=(0.5, 0.5, 0.5, 1.0),
                  specular=(0.6, 0.6, 0.6, 1.0), emission=(0.0, 0.0, 0.0, 1.0))
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE)


@lit_scene("lit_color_material_faces", 144, 64)
def _color_material_faces(gl, glu, glut):
    """Colour material on GL_FRONT only, GL_BACK only and both, with two-sided lighting on a bowl seen from above (inside = back faces): only the tracked side takes the colour; glMaterial on a tracked attribute is ignored."""
    camera(gl, glu, 144, 64, fovy=24.0, eye=(0.0, 6.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light(gl, 0, (0.3, 1.0, 0.5, 0.0))
    faces = [gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK]
    for i, face in enumerate(faces):
        gl.glPushMatrix()
        gl.glTranslatef((i - 1) * 2.6, 0.0, 0.0)
        gl.glColorMaterial(face, gl.GL_DIFFUSE)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.2, 0.9, 0.2, 1.0])  # ignored where tracked
        gl.glColor3f(0.9, 0.3, 0.6)
        bowl(gl, 1.1)
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, [0.8, 0.8, 0.8, 1.0])
        gl.glPopMatrix()


def bowl(gl, radius, dp=math.pi / 12, top=math.pi / 6):
    """The lower part of a sphere (latitude -pi/2 .. top) as GL_QUADS, open at the top, outward normals."""
    positions, normals = sphere_quads(dp, radius)
    keep = positions.reshape(-1, 4, 3)[:, :, 1].max(axis=1) <= radius * math.sin(top) + 1e-9
    gl.glBegin(gl.GL_QUADS)
    for quad, quad_n in zip(positions.reshape(-1, 4, 3)[keep].tolist(), normals.reshape(-1, 4, 3)[keep].tolist()):
        for (x, y, z), (nx, ny, nz) in zip(quad, quad_n):
            gl.glNormal3f(nx, ny, nz)
            gl.glVertex3f(x, y, z)
    gl.glEnd()


@lit_scene("lit_emission_ambient", 128, 64)
def _emission_ambient(gl, glu, glut):
    """Lighting on with no light enabled: emission + global ambient x material ambient only (flat discs); then one light added to each; global ambient changed per sphere."""
    camera(gl, glu, 128, 64, fovy=22.0, eye=(0.0, 0.0, 9.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 0.5, 1.0, 0.0])

    def case(i):
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.2 + 0.3 * i, 0.2, 0.5 - 0.2 * i, 1.0])
        _material(gl, emission=(0.1 * i, 0.2, 0.0, 1.0), ambient=(0.8, 0.6, 0.9, 0.5))
        if i == 2:
            gl.glEnable(gl.GL_LIGHT0)
    _spheres_row(gl, 3, 2.3, radius=1.0, per_sphere=case)
    gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_AMBIENT)


@lit_scene("lit_specular_infinite", 160, 48)
def _specular_infinite(gl, glu, glut):
    """Specular spheres, shininess 1, 8, 32, 128 from left to right, infinite viewer: the highlight tightens; white light and specular material, blue diffuse."""
    _specular_row(gl, glu, local=False)


@lit_scene("lit_specular_local", 160, 48)
def _specular_local(gl, glu, glut):
    """The same spheres with GL_LIGHT_MODEL_LOCAL_VIEWER: each highlight moves towards the viewer's direction of that sphere."""
    _specular_row(gl, glu, local=True)


def _specular_row(gl, glu, local):
    camera(gl, glu, 160, 48, fovy=18.0, eye=(0.0, 0.0, 12.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1 if local else 0)
    _light(gl, 0, (-1.0, 1.0, 1.5, 0.0))
    _light(gl, 1, (3.0, 2.0, 4.0, 1.0), diffuse=(0.2, 0.2, 0.2, 1.0), specular=(0.5, 0.4, 0.3, 1.0))
    _material(gl, diffuse=(0.2, 0.3, 0.8, 1.0), specular=(1.0, 1.0, 1.0, 1.0))
    shininess = [1.0, 8.0, 32.0, 128.0]
    _spheres_row(gl, 4, 2.1, dp=math.pi / 24, radius=0.95,
                 per_sphere=lambda i: gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess[i]))


@lit_scene("lit_separate_specular", 128, 64)
def _separate_specular(gl, glu, glut):
    """Bright red diffuse plus white specular that saturate together: left GL_SINGLE_COLOR (the sum clamped per vertex), right GL_SEPARATE_SPECULAR_COLOR (primary and specular clamped apart, summed per fragment)."""
    camera(gl, glu, 128, 64, fovy=22.0, eye=(0.0, 0.0, 8.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.5, 0.8, 1.0, 0.0), ambient=(0.2, 0.2, 0.2, 1.0))
    _material(gl, diffuse=(1.0, 0.35, 0.2, 1.0), specular=(0.9, 0.9, 0.9, 1.0), shininess=6.0)

    def case(i):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                         gl.GL_SINGLE_COLOR if i == 0 else gl.GL_SEPARATE_SPECULAR_COLOR)
    _spheres_row(gl, 2, 2.6, dp=math.pi / 10, radius=1.2, per_sphere=case)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL)


@lit_scene("lit_per_vertex_material", 128, 64)
def _per_vertex_material(gl, glu, glut):
    """glMaterialfv between glBegin and glEnd: a lit quad strip whose diffuse colour changes every vertex pair and whose shininess changes halfway; a fan whose emission changes per vertex; the material after glEnd is the last one given."""
    camera(gl, glu, 128, 64, fovy=30.0, eye=(0.0, 0.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.2, 0.5, 1.0, 0.0))
    _material(gl, specular=(0.8, 0.8, 0.8, 1.0), shininess=10.0)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(9):
        x = -3.0 + i * 0.35
        angle = (i - 4) * 0.25
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.2 + 0.1 * i, 0.8 - 0.08 * i, 0.3, 1.0])
        if i == 5:
            gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 80.0)
        gl.glNormal3f(math.sin(angle), 0.0, math.cos(angle))
        gl.glVertex3f(x, -1.0, 0.0)
        gl.glVertex3f(x, 1.0, 0.0)
    gl.glEnd()
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(1.6, 0.0, 0.0)
    for i in range(9):
        a = i * math.pi / 4
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_EMISSION, [0.05 * i, 0.0, 0.3 - 0.03 * i, 1.0])
        gl.glNormal3f(0.4 * math.cos(a), 0.4 * math.sin(a), 0.9)
        gl.glVertex3f(1.6 + math.cos(a), math.sin(a), 0.0)
    gl.glEnd()
    gl.glGetMaterialfv(gl.GL_BACK, gl.GL_EMISSION)


# ---------------------------------------------------------------------------------------------
# two-sided lighting, normal scaling, singular matrices

@lit_scene("lit_two_sided", 144, 72)
def _two_sided(gl, glu, glut):
    """An open bowl seen from above and a wavy sheet tilted past edge-on: left one-sided (the inside, a back face, lit with the front material and the outward normal), right GL_LIGHT_MODEL_TWO_SIDE (back faces: the back material and the flipped normal; back shininess 0)."""
    camera(gl, glu, 144, 72, fovy=30.0, eye=(0.0, 5.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.3, 1.0, 0.6, 0.0), specular=(0.8, 0.8, 0.8, 1.0))
    _material(gl, gl.GL_FRONT, diffuse=(0.9, 0.6, 0.2, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    _material(gl, gl.GL_BACK, diffuse=(0.2, 0.5, 0.9, 1.0), specular=(0.6, 0.6, 0.6, 1.0), shininess=0.0)
    for i in range(2):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, i)
        gl.glPushMatrix()
        gl.glTranslatef(-1.6 + 3.2 * i, 0.3, -1.0)
        bowl(gl, 1.0)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(-1.6 + 3.2 * i, -0.2, 1.4)
        gl.glRotatef(-75.0, 1.0, 0.0, 0.0)
        _wavy_sheet(gl)
        gl.glPopMatrix()
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)


def _wavy_sheet(gl, n=8):
    """A 2 x 1 sheet in the xy plane, rippled in z, as a GL_TRIANGLE_STRIP per row."""
    for j in range(n // 2):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for i in range(n + 1):
            x = -1.0 + 2.0 * i / n
            for y in (-0.5 + j / (n // 2), -0.5 + (j + 1) / (n // 2)):
                z = 0.25 * math.sin(3.0 * x)
                slope = 0.75 * math.cos(3.0 * x)
                gl.glNormal3f(-slope, 0.0, 1.0)
                gl.glVertex3f(x, y, z)
        gl.glEnd()


@lit_scene("lit_normal_scaling", 160, 96)
def _normal_scaling(gl, glu, glut):
    """Scaled normals, top row glScalef(0.5) (uniform): neither (too bright), GL_RESCALE_NORMAL, GL_NORMALIZE; bottom row non-uniform glScalef(1, 0.5, 0.7) with neither, rescale, normalize, and unit-length problems from normals of length 2.5 given directly."""
    camera(gl, glu, 160, 96, fovy=30.0, eye=(0.0, 0.0, 8.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.5, 0.5, 1.0, 0.0))
    cases = [((0.5, 0.5, 0.5), None, 1.0), ((0.5, 0.5, 0.5), gl.GL_RESCALE_NORMAL, 1.0),
             ((0.5, 0.5, 0.5), gl.GL_NORMALIZE, 1.0), ((1.0, 0.5, 0.7), None, 1.0),
             ((1.0, 0.5, 0.7), gl.GL_RESCALE_NORMAL, 1.0), ((1.0, 0.5, 0.7), gl.GL_NORMALIZE, 1.0),
             ((1.0, 1.0, 1.0), None, 2.5), ((1.0, 1.0, 1.0), gl.GL_NORMALIZE, 2.5)]
    for k, (scale, cap, length) in enumerate(cases):
        row, col = divmod(k, 4)
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 1.6 * col, 0.9 - 1.8 * row, 0.0)
        gl.glScalef(*scale)
        if scale[0] == 1.0 and scale[1] == 1.0:
            gl.glScalef(0.65, 0.65, 0.65)   # the last two: a plain uniform scale, rescaled
            gl.glEnable(gl.GL_RESCALE_NORMAL)
        if cap is not None:
            gl.glEnable(cap)
        draw_sphere_immediate(gl, math.pi / 12, 1.0, normal_scale=length)
        gl.glDisable(gl.GL_RESCALE_NORMAL)
        gl.glDisable(gl.GL_NORMALIZE)
        gl.glPopMatrix()


@lit_scene("lit_singular_modelview", 128, 64)
def _singular_modelview(gl, glu, glut):
    """A modelview with a zero scale has no inverse; Mesa then transforms normals by the identity: spheres flattened by glScalef(1, 0, 1) after a tilt, without and with GL_NORMALIZE and GL_RESCALE_NORMAL, and one squashed to a point by glScalef(0, 0, 0): no NaN, no crash. Depth test off: the flattened halves are coplanar, so drawing order decides."""
    camera(gl, glu, 128, 64, fovy=30.0, eye=(0.0, 0.0, 7.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.6, 0.7, 1.0, 0.0))
    _light(gl, 1, (-2.0, 1.0, 3.0, 1.0), diffuse=(0.4, 0.2, 0.1, 1.0))
    gl.glDisable(gl.GL_DEPTH_TEST)   # the flattened halves are coplanar: draw order decides
    caps = [None, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL]
    for i, cap in enumerate(caps):
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 2.4 * i, 0.0, 0.0)
        gl.glRotatef(55.0, 1.0, 0.0, 0.2)
        gl.glScalef(1.0, 0.0, 1.0)
        if cap is not None:
            gl.glEnable(cap)
        draw_sphere_immediate(gl, math.pi / 12, 1.0)
        if cap is not None:
            gl.glDisable(cap)
        gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glScalef(0.0, 0.0, 0.0)
    draw_sphere_immediate(gl, math.pi / 8, 1.0)
    gl.glPopMatrix()


# ---------------------------------------------------------------------------------------------
# Gouraud's limits, primitives, arrays, normal types

@lit_scene("lit_point_light_big_quad", 128, 64)
def _point_light_big_quad(gl, glu, glut):
    """A point light just in front of the centre of one large quad: Gouraud lights only the four corners, so the quad is dim (left); the same quad as a 16 x 16 grid shows the bright centre (right)."""
    camera(gl, glu, 128, 64, fovy=30.0, eye=(0.0, 0.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(2):
        gl.glPushMatrix()
        gl.glTranslatef(-1.7 + 3.4 * i, 0.0, 0.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 0.3, 1.0])
        gl.glEnable(gl.GL_LIGHT0)
        gl.glRotatef(90.0, 1.0, 0.0, 0.0)
        grid(gl, -1.5, 1.5, -1.5, 1.5, 1 if i == 0 else 16, normal=(0.0, 1.0, 0.0))
        gl.glPopMatrix()


@lit_scene("lit_strips_fans", 160, 64)
def _strips_fans(gl, glu, glut):
    """Lit GL_TRIANGLE_STRIP (a cylinder band), GL_TRIANGLE_FAN (a cone), GL_QUAD_STRIP, GL_TRIANGLES and GL_POLYGON with per-vertex normals: flat shading takes the provoking vertex's lit colour (the last; the first for GL_POLYGON)."""
    camera(gl, glu, 160, 64, fovy=24.0, eye=(0.0, 1.5, 9.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (-0.5, 0.6, 1.0, 0.0), specular=(0.5, 0.5, 0.5, 1.0))
    _material(gl, diffuse=(0.3, 0.8, 0.5, 1.0), specular=(0.4, 0.4, 0.4, 1.0), shininess=16.0)
    n = 10
    # cylinder band
    gl.glPushMatrix()
    gl.glTranslatef(-3.6, 0.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(n + 1):
        a = -math.pi / 2 + math.pi * i / n
        gl.glNormal3f(math.sin(a), 0.0, math.cos(a))
        gl.glVertex3f(0.8 * math.sin(a), -0.8, 0.8 * math.cos(a))
        gl.glVertex3f(0.8 * math.sin(a), 0.8, 0.8 * math.cos(a))
    gl.glEnd()
    gl.glPopMatrix()
    # cone
    gl.glPushMatrix()
    gl.glTranslatef(-1.5, -0.6, 0.0)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glVertex3f(0.0, 1.4, 0.0)
    for i in range(n + 1):
        a = -math.pi / 2 + math.pi * i / n
        gl.glNormal3f(0.8 * math.sin(a), 0.5, 0.8 * math.cos(a))
        gl.glVertex3f(0.9 * math.sin(a), 0.0, 0.9 * math.cos(a))
    gl.glEnd()
    gl.glPopMatrix()
    # quad strip
    gl.glPushMatrix()
    gl.glTranslatef(0.5, 0.0, 0.0)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for i in range(7):
        y = -0.9 + 0.3 * i
        gl.glNormal3f(0.0, 0.6 * math.sin(2.0 * y), 1.0)
        gl.glVertex3f(-0.5, y, 0.2 * math.cos(2.0 * y))
        gl.glVertex3f(0.5, y, 0.2 * math.cos(2.0 * y))
    gl.glEnd()
    gl.glPopMatrix()
    # triangles and a polygon
    gl.glPushMatrix()
    gl.glTranslatef(2.2, 0.0, 0.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(3):
        y = -0.9 + 0.6 * k
        gl.glNormal3f(-0.6, 0.0, 1.0)
        gl.glVertex3f(-0.5, y, 0.0)
        gl.glNormal3f(0.6, 0.3, 1.0)
        gl.glVertex3f(0.5, y, 0.0)
        gl.glNormal3f(0.0, -0.7, 1.0)
        gl.glVertex3f(0.0, y + 0.5, 0.0)
    gl.glEnd()
    gl.glTranslatef(1.3, 0.0, 0.0)
    gl.glBegin(gl.GL_POLYGON)
    for i in range(6):
        a = i * math.pi / 3
        gl.glNormal3f(0.7 * math.cos(a), 0.7 * math.sin(a), 1.0)
        gl.glVertex3f(0.6 * math.cos(a), 0.6 * math.sin(a), 0.0)
    gl.glEnd()
    gl.glPopMatrix()


@lit_scene("lit_lines_points", 96, 64)
def _lines_points(gl, glu, glut):
    """Lit lines (a wire circle whose normals point outwards) and points of size 3 (a ring): lines and points are lit like any vertex and always take the front colour."""
    camera(gl, glu, 96, 64, fovy=30.0, eye=(0.0, 0.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    _light(gl, 0, (1.0, 0.5, 0.8, 0.0))
    _material(gl, gl.GL_BACK, diffuse=(0.0, 0.0, 1.0, 1.0))
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINE_LOOP)
    for i in range(24):
        a = i * math.pi / 12
        gl.glNormal3f(math.cos(a), math.sin(a), 0.3)
        gl.glVertex3f(-1.2 + math.cos(a), math.sin(a), 0.0)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(16):
        a = i * math.pi / 8
        gl.glNormal3f(math.cos(a), math.sin(a), 0.5)
        gl.glVertex3f(1.3 + 0.9 * math.cos(a), 0.9 * math.sin(a), 0.0)
    gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(1.0)


@lit_scene("lit_normal_arrays", 128, 64)
def _normal_arrays(gl, glu, glut):
    """Normals from glNormalPointer: float with a stride, GL_BYTE, GL_SHORT and GL_DOUBLE arrays, glDrawElements, and colour material from a colour array; the same ring of quads each time."""
    camera(gl, glu, 128, 64, fovy=30.0, eye=(0.0, 0.0, 7.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.3, 0.6, 1.0, 0.0))
    positions, normals = sphere_quads(math.pi / 8, 0.8)
    n = len(positions)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    interleaved = np.zeros((n, 7), dtype=np.float32)
    interleaved[:, 0:3] = positions
    interleaved[:, 4:7] = normals
    panels = [
        (gl.GL_FLOAT, 28, None, "strided"),
        (gl.GL_BYTE, 0, np.round(normals * 127).astype(np.int8), "byte"),
        (gl.GL_SHORT, 0, np.round(normals * 32767).astype(np.int16), "short"),
        (gl.GL_DOUBLE, 0, normals.astype(np.float64), "double"),
    ]
    for i, (kind, stride, data, label) in enumerate(panels):
        gl.glPushMatrix()
        gl.glTranslatef(-2.7 + 1.8 * i, 0.0, 0.0)
        if label == "strided":      # one interleaved array: position, a pad float, normal
            gl.glVertexPointer(3, gl.GL_FLOAT, 28, interleaved)
            gl.glNormalPointer(gl.GL_FLOAT, 28, interleaved.reshape(-1)[4:].copy())
        else:
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions.astype(np.float32))
            gl.glNormalPointer(kind, stride, data)
        if i == 3:
            gl.glDrawElements(gl.GL_QUADS, n, gl.GL_UNSIGNED_INT, np.arange(n, dtype=np.uint32))
        else:
            gl.glDrawArrays(gl.GL_QUADS, 0, n)
        gl.glPopMatrix()
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_STRIDE)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@scene(feature=FEATURE, width=64, height=32)
def lit_normal_calls(gl, glu, glut):
    """glNormal3{f,d,b,s,i}[v] set the current normal (integers map (2c + 1) / (2^b - 1)), queried with glGetFloatv and glGetIntegerv(GL_CURRENT_NORMAL); each used for a lit quad."""
    camera(gl, glu, 64, 32, fovy=30.0, eye=(0.0, 0.0, 5.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    calls = [("glNormal3f", (0.3, 0.4, 0.8)), ("glNormal3d", (-0.5, 0.2, 0.7)),
             ("glNormal3b", (40, -90, 100)), ("glNormal3s", (-9000, 12000, 25000)),
             ("glNormal3i", (700000000, 300000000, 1900000000)), ("glNormal3fv", ([0.1, -0.6, 0.7],)),
             ("glNormal3dv", ([0.6, 0.6, 0.4],)), ("glNormal3bv", ([-127, 0, 127],)),
             ("glNormal3sv", ([32767, -32768, 0],)), ("glNormal3iv", ([0, 0, -2147483648],))]
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    for i, (name, args) in enumerate(calls):
        getattr(gl, name)(*args)
        gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
        gl.glGetIntegerv(gl.GL_CURRENT_NORMAL)
        x = -1.6 + 0.34 * i
        gl.glBegin(gl.GL_QUADS)
        gl.glVertex3f(x, -0.6, 0.0)
        gl.glVertex3f(x + 0.3, -0.6, 0.0)
        gl.glVertex3f(x + 0.3, 0.6, 0.0)
        gl.glVertex3f(x, 0.6, 0.0)
        gl.glEnd()
    gl.glNormal(0.0, 1.0, 0.0)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)


@scene(feature=FEATURE, width=32, height=32)
def lit_color_material_state(gl, glu, glut):
    """When glColor reaches the materials GL_COLOR_MATERIAL tracks: at glEnable, after a batch whose last colour differs from the colour it started with, at glGetMaterial; a material given before colour material is enabled comes back at the next copy. Queried with glGetMaterialfv after each step; small lit triangles drawn."""
    camera(gl, glu, 32, 32, fovy=40.0, eye=(0.0, 0.0, 4.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)

    def tri(c, n=3):
        gl.glBegin(gl.GL_TRIANGLES)
        for k in range(n):
            gl.glColor3f(0.1, 0.2, c + 0.1 * k)
            gl.glNormal3f(0.0, 0.3, 1.0)
            gl.glVertex3f(-1.0 + 0.9 * k, -0.8 + 0.4 * (k % 2) + 0.2 * c, 0.0)
        gl.glEnd()

    def query():
        gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT)
        gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE)

    query()
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    query()
    tri(0.1)
    query()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    # a material given first, then colour material: the stale value returns
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [0.5, 0.6, 0.7, 1.0])
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    query()
    tri(0.4)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    # the same again, the batch ending on the colour it started with
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [0.2, 0.2, 0.3, 1.0])
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    tri(0.4)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    # colour given outside glBegin/glEnd, before and after enabling
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, [0.2, 0.2, 0.3, 1.0])
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0.7, 0.1, 0.1)
    query()
    gl.glColor3f(0.6, 0.1, 0.1)
    query()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(0.2, 0.2, 0.0)
    gl.glVertex3f(0.9, 0.2, 0.0)
    gl.glVertex3f(0.5, 0.9, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    # mode and face changes while enabled
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_BACK, gl.GL_DIFFUSE)
    gl.glColor3f(0.3, 0.8, 0.3)
    query()
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT)
    query()
    tri(0.7, 6)
    query()
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, [0.9, 0.9, 0.9, 1.0])   # tracked: ignored
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, [0.4, 0.4, 0.9, 1.0])
    query()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    # vertex arrays: a colour array is per-vertex; the current colour otherwise
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.array([[-0.9, 0.3, 0], [-0.2, 0.3, 0], [-0.5, 0.9, 0]], np.float32))
    gl.glColor3f(0.2, 0.5, 0.9)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    query()
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32))
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    query()
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    query()
    gl.glGetFloatv(gl.GL_CURRENT_COLOR)


# ---------------------------------------------------------------------------------------------
# state queries and errors

@scene(feature=FEATURE, width=32, height=32)
def lit_state_queries(gl, glu, glut):
    """glGetLightfv/iv for every parameter of GL_LIGHT0 and GL_LIGHT5 (their defaults differ), then after setting each (position and spot direction transformed by the modelview current at the call); glGetMaterialfv/iv; light-model, colour-material and enable queries; GL_MAX_LIGHTS."""
    camera(gl, glu, 32, 32)
    pnames = [gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_POSITION, gl.GL_SPOT_DIRECTION,
              gl.GL_SPOT_EXPONENT, gl.GL_SPOT_CUTOFF, gl.GL_CONSTANT_ATTENUATION,
              gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION]
    for light in (gl.GL_LIGHT0, gl.GL_LIGHT5):
        for pname in pnames:
            gl.glGetLightfv(light, pname)
            gl.glGetLightiv(light, pname)
    gl.glPushMatrix()
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glScalef(2.0, 1.0, 0.5)
    gl.glLightfv(gl.GL_LIGHT5, gl.GL_AMBIENT, [0.1, 0.2, 0.3, 0.4])
    gl.glLightfv(gl.GL_LIGHT5, gl.GL_DIFFUSE, (0.9, 0.8, 0.7, 0.6))
    gl.glLightiv(gl.GL_LIGHT5, gl.GL_SPECULAR, [2147483647, 1073741824, 0, -2147483647])
    gl.glLightfv(gl.GL_LIGHT5, gl.GL_POSITION, [1.0, 2.0, 3.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 1.0, 0.5, 0.0])
    gl.glLightiv(gl.GL_LIGHT5, gl.GL_SPOT_DIRECTION, [1, -2, -1])
    gl.glLightf(gl.GL_LIGHT5, gl.GL_SPOT_EXPONENT, 12.5)
    gl.glLighti(gl.GL_LIGHT5, gl.GL_SPOT_CUTOFF, 33)
    gl.glLightf(gl.GL_LIGHT5, gl.GL_CONSTANT_ATTENUATION, 0.5)
    gl.glLightf(gl.GL_LIGHT5, gl.GL_LINEAR_ATTENUATION, 0.25)
    gl.glLightfv(gl.GL_LIGHT5, gl.GL_QUADRATIC_ATTENUATION, [0.125])
    gl.glPopMatrix()
    for light in (gl.GL_LIGHT0, gl.GL_LIGHT5):
        for pname in pnames:
            gl.glGetLightfv(light, pname)
            gl.glGetLightiv(light, pname)
    for face in (gl.GL_FRONT, gl.GL_BACK):
        for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION, gl.GL_SHININESS,
                      gl.GL_COLOR_INDEXES):
            gl.glGetMaterialfv(face, pname)
            gl.glGetMaterialiv(face, pname)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.3, 0.4, 0.5, 0.6])
    gl.glMateriali(gl.GL_BACK, gl.GL_SHININESS, 77)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.5)
    gl.glMaterialiv(gl.GL_BACK, gl.GL_EMISSION, [1073741824, 0, 2147483647, 2147483647])
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_COLOR_INDEXES, [1.0, 5.0, 9.0])
    for face in (gl.GL_FRONT, gl.GL_BACK):
        for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION, gl.GL_SHININESS,
                      gl.GL_COLOR_INDEXES):
            gl.glGetMaterialfv(face, pname)
            gl.glGetMaterialiv(face, pname)
    model = [gl.GL_LIGHT_MODEL_AMBIENT, gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_LIGHT_MODEL_TWO_SIDE,
             gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_COLOR_MATERIAL_FACE, gl.GL_COLOR_MATERIAL_PARAMETER,
             gl.GL_MAX_LIGHTS, gl.GL_CURRENT_NORMAL]
    for pname in model:
        gl.glGetFloatv(pname)
        gl.glGetIntegerv(pname)
        gl.glGetBooleanv(pname)
    gl.glLightModeliv(gl.GL_LIGHT_MODEL_AMBIENT, [1073741824, 0, 2147483647, 2147483647])
    gl.glLightModelf(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 5)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_COLOR_CONTROL, [float(gl.GL_SEPARATE_SPECULAR_COLOR)])
    gl.glColorMaterial(gl.GL_BACK, gl.GL_SPECULAR)
    for pname in model:
        gl.glGetFloatv(pname)
        gl.glGetIntegerv(pname)
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT0, gl.GL_LIGHT7, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL,
                gl.GL_COLOR_MATERIAL):
        gl.glIsEnabled(cap)
        gl.glEnable(cap)
        gl.glIsEnabled(cap)
        gl.glGetBooleanv(cap)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.5, -0.5, 0.0)
    gl.glVertex3f(0.5, -0.5, 0.0)
    gl.glVertex3f(0.0, 0.5, 0.0)
    gl.glEnd()
    gl.glGetError()


@scene(feature="errors", width=16, height=16)
def err_lighting_calls(gl, glu, glut):
    """Bad lighting calls, each followed by glGetError: light GL_LIGHT0 + 8 (INVALID_ENUM), bad pnames (INVALID_ENUM), cutoff 91 / -1 (INVALID_VALUE; 180 is fine), exponent 129, negative attenuation, shininess 129 / -1 (INVALID_VALUE, also between glBegin and glEnd), bad faces, glColorMaterial(GL_FRONT, GL_SHININESS), glGetMaterialfv(GL_FRONT_AND_BACK), glLight/glLightModel/glColorMaterial between glBegin and glEnd (INVALID_OPERATION), glNormalPointer bad type and stride; the state they must leave alone is queried."""
    gl.glViewport(0, 0, 16, 16)
    gl.glClearColor(0.0, 0.0, 0.2, 1.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glGetError()
    bad = [
        lambda: gl.glLightfv(gl.GL_LIGHT0 + 8, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glLightfv(gl.GL_LIGHT0 - 1, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_SHININESS, [5.0]),
        lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_EMISSION, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 91.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, -1.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 180.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 90.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 179.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 129.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, -0.5),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 128.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION, -1.0),
        lambda: gl.glLightf(gl.GL_LIGHT1, gl.GL_LINEAR_ATTENUATION, -0.1),
        lambda: gl.glLighti(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, -3),
        lambda: gl.glLightModelf(gl.GL_LIGHT_MODEL_COLOR_CONTROL, 5.0),
        lambda: gl.glLightModeli(0x1234, 1),
        lambda: gl.glLightModelfv(gl.GL_SHININESS, [1.0]),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 129.0),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, -1.0),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 128.0),
        lambda: gl.glMaterialfv(gl.GL_LEFT, gl.GL_DIFFUSE, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_POSITION, [1.0, 0.0, 0.0, 1.0]),
        lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPOT_CUTOFF, [1.0]),
        lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SHININESS),
        lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_COLOR_INDEXES),
        lambda: gl.glColorMaterial(gl.GL_LEFT, gl.GL_AMBIENT),
        lambda: gl.glColorMaterial(gl.GL_BACK, gl.GL_POSITION),
        lambda: gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE),
        lambda: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_POSITION),
        lambda: gl.glGetLightfv(gl.GL_LIGHT0 + 8, gl.GL_AMBIENT),
        lambda: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SHININESS),
        lambda: gl.glGetLightiv(gl.GL_LIGHT2, gl.GL_EMISSION),
        lambda: gl.glNormalPointer(gl.GL_UNSIGNED_BYTE, 0, np.zeros(3, np.uint8)),
        lambda: gl.glNormalPointer(gl.GL_FLOAT, -4, np.zeros(3, np.float32)),
        lambda: gl.glNormalPointer(gl.GL_FLOAT, 0, np.zeros(3, np.float32)),
    ]
    for call in bad:
        call()
        gl.glGetError()
    # between glBegin and glEnd: glMaterial and glNormal are allowed, the rest is not
    for call in (lambda: gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.5, 0.5, 0.5, 1.0]),
                 lambda: gl.glLightModelf(gl.GL_LIGHT_MODEL_TWO_SIDE, 1.0),
                 lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT),
                 lambda: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT),
                 lambda: gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT),
                 lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0),
                 lambda: gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.1, 0.2, 0.3, 1.0]),
                 lambda: gl.glNormal3f(0.0, 1.0, 0.0)):
        gl.glBegin(gl.GL_POINTS)
        call()
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        gl.glGetError()
    gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT)
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF)
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT)
    gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_CONSTANT_ATTENUATION)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)
    gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_TWO_SIDE)
    gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL)
    gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER)
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_TYPE)
    gl.glGetIntegerv(gl.GL_NORMAL_ARRAY_STRIDE)
    gl.glGetFloatv(gl.GL_CURRENT_NORMAL)
    gl.glGetError()


# ---------------------------------------------------------------------------------------------
# the bench's lit spheres (conformance/bench.py): one frame each, drawn immediately or with arrays

BENCH_W, BENCH_H = 320, 240


def _bench_sphere(gl, glu, dp, two_lights, arrays):
    camera(gl, glu, BENCH_W, BENCH_H, fovy=40.0, eye=(0.0, 0.0, 4.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (1.0, 1.0, 1.0, 0.0))
    if two_lights:
        _light(gl, 1, (-2.0, 1.0, 3.0, 1.0), diffuse=(0.3, 0.4, 0.8, 1.0), specular=(0.6, 0.6, 0.6, 1.0))
        _material(gl, specular=(0.8, 0.8, 0.8, 1.0), shininess=30.0)
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    if arrays:
        draw_sphere_arrays(gl, dp)
    else:
        draw_sphere_immediate(gl, dp)


def bench_sphere_pi16_immediate(gl, glu, glut):
    """The unit sphere at dp = pi/16 (512 quads), one light, glBegin/glNormal3f/glVertex3f."""
    _bench_sphere(gl, glu, math.pi / 16, False, False)


def bench_sphere_pi16_arrays(gl, glu, glut):
    """The unit sphere at dp = pi/16 (512 quads), one light, glVertexPointer/glNormalPointer."""
    _bench_sphere(gl, glu, math.pi / 16, False, True)


def bench_sphere_pi64_immediate(gl, glu, glut):
    """The unit sphere at dp = pi/64 (8,192 quads), two lights (one positional), specular, immediate mode."""
    _bench_sphere(gl, glu, math.pi / 64, True, False)


def bench_sphere_pi64_arrays(gl, glu, glut):
    """The unit sphere at dp = pi/64 (8,192 quads), two lights (one positional), specular, vertex arrays."""
    _bench_sphere(gl, glu, math.pi / 64, True, True)
