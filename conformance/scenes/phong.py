"""Phong shading: glShadeModel(GL_PHONG_WIN) of WIN_phong_shading, the lighting equation evaluated
at every pixel from the interpolated normal and eye position (softrender/pipeline/phong.py).

Mesa has no such extension: the reference replays the same calls with glShadeModel(GL_PHONG_WIN)
replaced by a GLSL 1.20 program on the same Mesa context (reference/phong.py), whose fragment
stage evaluates the fixed-function equation from the state those calls set. The scenes keep to
what that program covers (no fog, texture unit 0 only). Each scene draws coarse meshes, where
per-pixel lighting differs most from Gouraud's: the report shows, per scene, the same calls drawn
with GL_SMOOTH against the Phong reference (each scene's `twin`).
"""
from __future__ import annotations

import numpy as np

from . import scene
from .lighting import sphere_quads

FEATURE = "phong"
W = H = 64
CLEAR = (0.05, 0.05, 0.1, 1.0)


def _camera(gl, glu, fovy=30.0, eye=(0.0, 0.0, 7.0), w=W, h=H):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(*CLEAR)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(fovy, w / h, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(*eye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _sphere(gl, dp, colours=False):
    positions, normals = sphere_quads(dp)
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), (nx, ny, nz) in zip(positions.tolist(), normals.tolist()):
        if colours:
            gl.glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.5 - 0.5 * z)
        gl.glNormal3f(nx, ny, nz)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _plane(gl, n, size=2.0, z=0.0, texcoords=False):
    """An n x n grid of quads over [-size, size]^2 at height z, normal +z."""
    step = 2.0 * size / n
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for i in range(n):
        for j in range(n):
            x0, y0 = -size + i * step, -size + j * step
            for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1)):
                x, y = x0 + dx * step, y0 + dy * step
                if texcoords:
                    gl.glTexCoord2f((x + size) / (2 * size), (y + size) / (2 * size))
                gl.glVertex3f(x, y, z)
    gl.glEnd()


def _material(gl, face, diffuse, specular=(0.0, 0.0, 0.0, 1.0), shininess=0.0, ambient=None):
    gl.glMaterialfv(face, gl.GL_DIFFUSE, list(diffuse))
    gl.glMaterialfv(face, gl.GL_SPECULAR, list(specular))
    gl.glMaterialf(face, gl.GL_SHININESS, shininess)
    if ambient is not None:
        gl.glMaterialfv(face, gl.GL_AMBIENT, list(ambient))


# Each scene's body takes the shade model, so the report can draw the same calls Gouraud-shaded.

def specular_sphere(gl, glu, glut, mode, w=W, h=H):
    _camera(gl, glu, w=w, h=h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [-1.0, 1.5, 2.0, 0.0])
    _material(gl, gl.GL_FRONT, (0.7, 0.2, 0.2, 1.0), (1.0, 1.0, 1.0, 1.0), 40.0)
    gl.glShadeModel(mode)
    gl.glRotatef(20.0, 1.0, 0.3, 0.0)
    _sphere(gl, np.pi / 6)


def point_light_quad(gl, glu, glut, mode):
    _camera(gl, glu, eye=(0.0, -3.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.2, 0.6, 1.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, [1.0, 0.9, 0.6, 1.0])
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.4)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.2)
    _material(gl, gl.GL_FRONT, (0.8, 0.8, 0.8, 1.0), (0.6, 0.6, 0.6, 1.0), 20.0)
    gl.glShadeModel(mode)
    _plane(gl, 1, size=2.5)


def spotlights(gl, glu, glut, mode):
    _camera(gl, glu, eye=(0.0, -4.0, 5.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.1, 0.1, 1.0])
    for light, position, colour, direction, cutoff, exponent in (
            (gl.GL_LIGHT1, (-1.0, 0.5, 2.0, 1.0), (1.0, 0.3, 0.2, 1.0), (0.2, -0.3, -1.0), 30.0, 8.0),
            (gl.GL_LIGHT2, (1.2, -0.5, 1.5, 1.0), (0.2, 0.5, 1.0, 1.0), (-0.3, 0.2, -1.0), 40.0, 2.0)):
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, list(position))
        gl.glLightfv(light, gl.GL_DIFFUSE, list(colour))
        gl.glLightfv(light, gl.GL_SPECULAR, list(colour))
        gl.glLightfv(light, gl.GL_SPOT_DIRECTION, list(direction))
        gl.glLightf(light, gl.GL_SPOT_CUTOFF, cutoff)
        gl.glLightf(light, gl.GL_SPOT_EXPONENT, exponent)
    _material(gl, gl.GL_FRONT, (0.9, 0.9, 0.9, 1.0), (0.5, 0.5, 0.5, 1.0), 30.0)
    gl.glShadeModel(mode)
    _plane(gl, 3, size=2.5)


def two_sided(gl, glu, glut, mode):
    _camera(gl, glu, eye=(0.0, 1.0, 7.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.5, 1.0, 1.5, 1.0])
    gl.glEnable(gl.GL_LIGHT1)           # on the outside's side
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [3.0, -0.5, 1.0, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.9, 0.9, 0.9, 1.0])
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    _material(gl, gl.GL_FRONT, (0.2, 0.8, 0.3, 1.0), (1.0, 1.0, 1.0, 1.0), 25.0)
    _material(gl, gl.GL_BACK, (0.8, 0.3, 0.7, 1.0), (0.8, 0.8, 0.2, 1.0), 10.0)
    gl.glShadeModel(mode)
    # a half cylinder turned sideways: its inside (back faces, normals pointing away) and its
    # outside (front faces) are seen
    gl.glRotatef(20.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-80.0, 0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUAD_STRIP)
    for k in range(7):
        a = np.pi * k / 6
        x, z = float(np.cos(a)), float(-np.sin(a))
        gl.glNormal3f(x, 0.0, z)
        gl.glVertex3f(1.5 * x, 1.2, 1.5 * z)
        gl.glVertex3f(1.5 * x, -1.2, 1.5 * z)
    gl.glEnd()


def color_material(gl, glu, glut, mode):
    _camera(gl, glu)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT3)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 2.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, [-2.0, -1.0, 1.5, 1.0])
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_DIFFUSE, [0.3, 0.3, 0.6, 1.0])
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    _material(gl, gl.GL_FRONT, (0.8, 0.8, 0.8, 1.0), (0.9, 0.9, 0.9, 1.0), 60.0)
    gl.glShadeModel(mode)
    gl.glRotatef(-30.0, 0.0, 1.0, 0.0)
    _sphere(gl, np.pi / 5, colours=True)


def textured_specular(gl, glu, glut, mode):
    _camera(gl, glu, eye=(0.0, -2.5, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [-0.5, 0.3, 1.2, 1.0])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    _material(gl, gl.GL_FRONT, (1.0, 1.0, 1.0, 1.0), (0.8, 0.8, 0.8, 1.0), 30.0)
    checker = np.zeros((8, 8, 4), np.uint8)
    checker[...] = (230, 200, 40, 255)
    checker[(np.add.outer(np.arange(8), np.arange(8)) % 2) == 1] = (40, 90, 200, 255)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, checker)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glShadeModel(mode)
    _plane(gl, 2, size=2.0, texcoords=True)


def switches(gl, glu, glut, mode):
    _camera(gl, glu)
    # without lighting the mode draws as GL_SMOOTH: a colour ramp
    gl.glShadeModel(mode)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex3f(-1.8, 0.2, 0.0)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(-0.2, 0.2, 0.0)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-1.0, 1.8, 0.0)
    gl.glEnd()
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.0, 0.0, 1.0, 1.0])
    _material(gl, gl.GL_FRONT, (0.8, 0.6, 0.2, 1.0), (1.0, 1.0, 1.0, 1.0), 15.0)
    _plane_at(gl, 1.0, 1.0)             # lit with the mode
    gl.glShadeModel(gl.GL_FLAT)         # GL_FLAT and GL_SMOOTH turn per-pixel lighting off
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    _plane_at(gl, -1.0, -1.0)
    gl.glShadeModel(gl.GL_SMOOTH)
    _plane_at(gl, 1.0, -1.0)
    gl.glGetIntegerv(gl.GL_SHADE_MODEL)
    # back to the mode, with lighting off again: smooth colours
    gl.glShadeModel(mode)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glVertex3f(-1.8, -1.8, 0.5)
    gl.glColor3f(0.0, 1.0, 1.0)
    gl.glVertex3f(-0.2, -1.8, 0.5)
    gl.glColor3f(1.0, 0.0, 1.0)
    gl.glVertex3f(-1.8, -0.2, 0.5)
    gl.glEnd()


def _plane_at(gl, cx, cy):
    gl.glPushMatrix()
    gl.glTranslatef(cx, cy, 0.0)
    _plane(gl, 1, size=0.8)
    gl.glPopMatrix()


BODIES = {"specular_sphere": (specular_sphere, "the specular sphere: a coarse latitude/longitude sphere (72 quads) under a directional light with shininess 40; per pixel the highlight is round, per vertex it follows the mesh"),
          "point_light_quad": (point_light_quad, "one large quad (4 vertices) with an attenuated point light close above its middle: lit in the middle per pixel, where Gouraud only interpolates its four dim corners"),
          "spotlights": (spotlights, "two coloured spotlights (cutoffs 30 and 40 degrees, exponents 8 and 2) on a coarse 3x3 plane: per pixel their cones are round"),
          "two_sided": (two_sided, "two-sided lighting with a local viewer on a coarse half cylinder seen inside and out: back faces take the back material and the flipped normal per pixel"),
          "color_material": (color_material, "colour material (GL_AMBIENT_AND_DIFFUSE from per-vertex colours) on a coarse sphere, a directional and a positional light, separate specular"),
          "textured_specular": (textured_specular, "a checker texture (GL_MODULATE, unit 0) on a coarse plane under a point light with separate specular: the texture combines per pixel after the lit colour, then the specular is added"),
          "switches": (switches, "GL_PHONG_WIN without lighting draws as GL_SMOOTH; GL_FLAT and GL_SMOOTH turn per-pixel lighting off (queried in between); back to GL_PHONG_WIN with lighting off")}

def _register(name, body, text):
    def phong_scene(gl, glu, glut):
        body(gl, glu, glut, gl.GL_PHONG_WIN)

    def gouraud(gl, glu, glut):
        body(gl, glu, glut, gl.GL_SMOOTH)
    phong_scene.__name__ = f"phong_{name}"
    phong_scene.__doc__ = text[0].upper() + text[1:] + "."
    gouraud.__name__ = f"phong_{name}_gouraud"
    scene(feature=FEATURE, width=W, height=H, twin=gouraud)(phong_scene)


for _name, (_body, _text) in BODIES.items():
    _register(_name, _body, _text)


# The bench (conformance/bench.py): the specular sphere at 320x240, Phong on both engines
BENCH_W, BENCH_H = 320, 240


def bench_specular_sphere(gl, glu, glut):
    specular_sphere(gl, glu, glut, gl.GL_PHONG_WIN, BENCH_W, BENCH_H)
