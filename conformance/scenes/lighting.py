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
