"""Fog: GL_LINEAR (start, end), GL_EXP and GL_EXP2 (density), the fog colour, GL_FOG_COORD_SRC.

OpenGL blends each fragment's colour towards the fog colour by a factor f of its distance: Mesa
takes |z_eye| per vertex and evaluates f per fragment (clamped to [0, 1]), so a large receding plane
shows per-fragment values, not interpolated per-vertex factors. Fog changes RGB only, never alpha.

Perspective scenes look down -z from the origin (glFrustum near 1, far 40) at a floor at y = -1 and
rows of upright quads at growing distances. The sweep scenes use glOrtho(0, W, 0, H, 0, 20) and a
quad whose eye distance runs from 0 (bottom) to 20 (top), cut into strips with their own parameters.
"""
from __future__ import annotations

import math

from . import scene
from .common import enable_blend, enable_fog, load_frustum, load_ortho, setup_window
from .lighting import draw_sphere_immediate

FEATURE = "fog"
SKY = (0.1, 0.1, 0.15, 1.0)
FOG = (0.7, 0.75, 0.8, 1.0)
W, H = 96, 64
FAR = 20.0          # the sweep scenes' eye distance at the top row


def _perspective(gl):
    """The W x H window cleared to SKY, depth test on, glFrustum(-0.5, 0.5, -1/3, 1/3, 1, 40)
    looking down -z: the floor at y = -1 enters the view at distance 3."""
    setup_window(gl, W, H, SKY, depth_test=True, depth_func=gl.GL_LESS, unmask_depth=True)
    load_frustum(gl, -0.5, 0.5, -1.0 / 3.0, 1.0 / 3.0, 1.0, 40.0)


def _floor_and_rows(gl):
    """A checker floor at y = -1 (cells 4 wide, 3 deep, distance 2 to 38) below the horizon, and
    above it a row of upright quads at distances 3, 6, 12, 24 and 36, blue at the foot, yellow on top."""
    gl.glBegin(gl.GL_QUADS)
    for i in range(12):
        z0, z1 = -2.0 - 3.0 * i, -2.0 - 3.0 * (i + 1)
        for j in range(6):
            x0 = -12.0 + 4.0 * j
            gl.glColor3f(*((0.9, 0.3, 0.2) if (i + j) % 2 else (0.2, 0.6, 0.3)))
            for x, z in ((x0, z0), (x0 + 4.0, z0), (x0 + 4.0, z1), (x0, z1)):
                gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for k, d in enumerate((3.0, 6.0, 12.0, 24.0, 36.0)):
        # placed in normalised device units: x from -0.8 to 0.8, y from 0.1 to 0.7
        x, half = (-0.8 + 0.4 * k) * d / 2.0, 0.07 * d
        y0, y1 = 0.1 * d / 3.0, 0.7 * d / 3.0
        gl.glColor3f(0.2, 0.4, 1.0)
        gl.glVertex3f(x - half, y0, -d)
        gl.glVertex3f(x + half, y0, -d)
        gl.glColor3f(1.0, 1.0, 0.3)
        gl.glVertex3f(x + half, y1, -d)
        gl.glVertex3f(x - half, y1, -d)
    gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def fog_linear_plane_and_rows(gl, glu, glut):
    """GL_LINEAR fog, start 2, end 30: the receding checker floor and the rows of blue-yellow quads fade into the grey fog linearly with eye depth; beyond 30 everything is fog coloured."""
    _perspective(gl)
    enable_fog(gl, gl.GL_LINEAR, FOG, start=2.0, end=30.0)
    _floor_and_rows(gl)


@scene(feature=FEATURE, width=W, height=H)
def fog_exp_plane_and_rows(gl, glu, glut):
    """GL_EXP fog, density 0.08: f = exp(-0.08 z) per fragment on the receding floor and the rows of quads (the floor's big quads show the per-fragment curve, not a per-vertex interpolation)."""
    _perspective(gl)
    enable_fog(gl, gl.GL_EXP, FOG, density=0.08)
    _floor_and_rows(gl)


@scene(feature=FEATURE, width=W, height=H)
def fog_exp2_plane_and_rows(gl, glu, glut):
    """GL_EXP2 fog, density 0.06: f = exp(-(0.06 z)^2): near objects nearly clear, a fast fall-off further away."""
    _perspective(gl)
    enable_fog(gl, gl.GL_EXP2, FOG, density=0.06)
    _floor_and_rows(gl)


def _sweep_window(gl):
    """The W x H window cleared to SKY, glOrtho(0, W, 0, H, 0, FAR): eye distance = z_eye negated."""
    setup_window(gl, W, H, SKY)
    load_ortho(gl, 0.0, float(W), 0.0, float(H), 0.0, FAR)


def _receding_strip(gl, x0, x1):
    """A quad over x0..x1, the full height, eye distance 0 at the bottom to FAR at the top, red to blue."""
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.2, 0.1)
    gl.glVertex3f(x0, 0.0, 0.0)
    gl.glVertex3f(x1, 0.0, 0.0)
    gl.glColor3f(0.1, 0.3, 1.0)
    gl.glVertex3f(x1, float(H), -FAR)
    gl.glVertex3f(x0, float(H), -FAR)
    gl.glEnd()


def _sweep(gl, mode, settings):
    """One strip per setting: `settings` are dicts of glFogf pnames to values, applied in turn."""
    _sweep_window(gl)
    enable_fog(gl, mode, FOG)
    width = W / len(settings)
    for i, setting in enumerate(settings):
        for pname, value in setting.items():
            gl.glFogf(getattr(gl, pname), value)
        _receding_strip(gl, i * width, (i + 1) * width)


@scene(feature=FEATURE, width=W, height=H)
def fog_linear_start_end_sweep(gl, glu, glut):
    """GL_LINEAR strips, left to right: start/end 0/20, 5/15, 0/5, -10/10 (fogged at the eye already), 15/5 (start past end: the ramp reversed), 12/12 (start == end: Mesa's scale 1 gives a one-unit step)."""
    _sweep(gl, gl.GL_LINEAR, [{"GL_FOG_START": s, "GL_FOG_END": e}
                              for s, e in ((0.0, 20.0), (5.0, 15.0), (0.0, 5.0), (-10.0, 10.0),
                                           (15.0, 5.0), (12.0, 12.0))])


@scene(feature=FEATURE, width=W, height=H)
def fog_exp_density_sweep(gl, glu, glut):
    """GL_EXP strips with densities 0, 0.02, 0.05, 0.1, 0.25, 1: from no fog at all to fog from the first row on."""
    _sweep(gl, gl.GL_EXP, [{"GL_FOG_DENSITY": d} for d in (0.0, 0.02, 0.05, 0.1, 0.25, 1.0)])


@scene(feature=FEATURE, width=W, height=H)
def fog_exp2_density_sweep(gl, glu, glut):
    """GL_EXP2 strips with densities 0, 0.02, 0.05, 0.1, 0.25, 1: the Gaussian fall-off at each scale."""
    _sweep(gl, gl.GL_EXP2, [{"GL_FOG_DENSITY": d} for d in (0.0, 0.02, 0.05, 0.1, 0.25, 1.0)])


@scene(feature=FEATURE, width=64, height=64)
def fog_start_equals_end(gl, glu, glut):
    """GL_LINEAR with start == end (8 and 8, then 0 and 0) on two receding strips (eye distance d from 0 at the bottom to 20 at the top). Mesa measured: f = d - end, clamped, so the fog is reversed: the 8/8 strip is fog coloured below distance 8, blends over one unit, and is clear beyond 9; the 0/0 strip is clear everywhere."""
    setup_window(gl, 64, 64, SKY)
    load_ortho(gl, 0.0, 64.0, 0.0, 64.0, 0.0, FAR)
    enable_fog(gl, gl.GL_LINEAR, FOG, start=8.0, end=8.0)
    _receding_strip(gl, 2.0, 30.0)
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 0.0)
    _receding_strip(gl, 34.0, 62.0)


@scene(feature=FEATURE, width=64, height=64)
def fog_colour_alpha(gl, glu, glut):
    """A fog colour with alpha 0.25 over fragments of alpha 0.8: fog blends RGB only, so the stored alpha stays 0.8 at every depth (left strip, blending off); the right strip is drawn with SRC_ALPHA blending over white, so the unchanged alpha shows in its colour too. Linear fog 0..20."""
    setup_window(gl, 64, 64, (1.0, 1.0, 1.0, 1.0))
    load_ortho(gl, 0.0, 64.0, 0.0, 64.0, 0.0, FAR)
    enable_fog(gl, gl.GL_LINEAR, (0.1, 0.8, 0.3, 0.25), start=0.0, end=FAR)
    for x0, blended in ((2.0, False), (34.0, True)):
        if blended:
            enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor4f(0.9, 0.1, 0.6, 0.8)
        gl.glVertex3f(x0, 0.0, 0.0)
        gl.glVertex3f(x0 + 28.0, 0.0, 0.0)
        gl.glVertex3f(x0 + 28.0, 64.0, -FAR)
        gl.glVertex3f(x0, 64.0, -FAR)
        gl.glEnd()
    gl.glDisable(gl.GL_BLEND)
    gl.glGetFloatv(gl.GL_FOG_COLOR)


@scene(feature=FEATURE, width=W, height=H)
def fog_lines_and_points(gl, glu, glut):
    """GL_EXP fog (density 0.1) on lines and points in perspective: receding white lines (width 1 and 3) and a receding row of yellow points (size 4) fade with distance, per fragment along each line. softpipe builds lines differently (about 2% of pixels differ from llvmpipe)."""
    setup_window(gl, W, H, SKY)
    load_frustum(gl, -1.0, 1.0, -2.0 / 3.0, 2.0 / 3.0, 1.0, 40.0)
    enable_fog(gl, gl.GL_EXP, FOG, density=0.1)
    gl.glColor3f(1.0, 1.0, 1.0)
    for width, x in ((1.0, -1.3), (3.0, 1.3)):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        gl.glVertex3f(x, -0.5, -1.2)
        gl.glVertex3f(x, -0.5, -35.0)
        gl.glVertex3f(-x, 0.6, -1.5)
        gl.glVertex3f(0.0, 0.6, -30.0)
        gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glPointSize(4.0)
    gl.glColor3f(1.0, 1.0, 0.2)
    gl.glBegin(gl.GL_POINTS)
    for k in range(8):
        z = -1.5 - 4.0 * k
        gl.glVertex3f(0.02 * z, 0.1 * z / 4.0 - 0.1, z)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=W, height=H)
def fog_eye_inside_and_before_range(gl, glu, glut):
    """GL_LINEAR fog on the receding floor, two viewports: left start -10, end 25 (the eye is inside the fog range, so even the nearest floor is partly fogged); right start 12, end 30 (the eye is before the range: the near floor has no fog until distance 12)."""
    gl.glClearColor(*SKY)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    load_frustum(gl, -0.25, 0.25, -1.0 / 3.0, 1.0 / 3.0, 1.0, 40.0)
    enable_fog(gl, gl.GL_LINEAR, FOG)
    for i, (start, end) in enumerate(((-10.0, 25.0), (12.0, 30.0))):
        gl.glViewport(48 * i, 0, 48, 64)
        gl.glFogf(gl.GL_FOG_START, start)
        gl.glFogf(gl.GL_FOG_END, end)
        _floor_and_rows(gl)
    gl.glViewport(0, 0, W, H)


def _fog_coord_quad(gl, colour, coords, y0, y1):
    """A quad over x 2..62, y0..y1 at eye distance 15, glFogCoordf(coords[i]) at each corner."""
    gl.glColor3f(*colour)
    gl.glBegin(gl.GL_QUADS)
    for coord, (x, y) in zip(coords, ((2.0, y0), (62.0, y0), (62.0, y1), (2.0, y1))):
        gl.glFogCoordf(coord)
        gl.glVertex3f(x, y, -15.0)
    gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def fog_coord_source(gl, glu, glut):
    """GL_FOG_COORD_SRC = GL_FOG_COORD: the fog distance comes from glFogCoordf per vertex, not from depth (every quad is at distance 15). Linear fog 0..10: bottom quad coordinates 0 -> 10 left to right, top quad 10, 1, 7, 16 at its corners (a plane, so that either diagonal split of the quad interpolates alike); then GL_FRAGMENT_DEPTH again for the receding strip at the right. The source is queried."""
    _sweep_window(gl)
    enable_fog(gl, gl.GL_LINEAR, FOG, start=0.0, end=10.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    gl.glGetIntegerv(gl.GL_FOG_COORD_SRC)
    _fog_coord_quad(gl, (1.0, 0.2, 0.1), (0.0, 10.0, 10.0, 0.0), 2.0, 30.0)
    _fog_coord_quad(gl, (0.2, 0.3, 1.0), (10.0, 1.0, 7.0, 16.0), 34.0, 62.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FRAGMENT_DEPTH)
    _receding_strip(gl, 66.0, 94.0)


@scene(feature=FEATURE, width=W, height=H)
def fog_coord_negative(gl, glu, glut):
    """Negative fog coordinates (GL_FOG_COORD source, linear fog 0..10): a quad whose corners have -10, 10, 5, -5 (bottom left, bottom right, top right, top left). Mesa takes the absolute value per vertex, before interpolation: the quad fogs as if its corners had 10, 10, 5, 5, a vertical ramp from full fog at the bottom to half fog at the top."""
    _sweep_window(gl)
    enable_fog(gl, gl.GL_LINEAR, FOG, start=0.0, end=10.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    _fog_coord_quad(gl, (1.0, 0.2, 0.1), (-10.0, 10.0, 5.0, -5.0), 2.0, 62.0)


@scene(feature=FEATURE, width=64, height=16)
def fog_bad_values(gl, glu, glut):
    """glFogf(GL_FOG_DENSITY, -1) and a negative GL_FOG_DENSITY through glFogfv are GL_INVALID_VALUE and keep the density; a GL_FOG_MODE that is no fog mode and an unknown pname are GL_INVALID_ENUM; GL_FOG_MODE given as a float through glFogf works. The density and mode are queried, and the strip drawn with what stayed (EXP, density 0.2)."""
    _sweep_window(gl)
    gl.glEnable(gl.GL_FOG)
    gl.glFogf(gl.GL_FOG_MODE, float(gl.GL_EXP))
    gl.glFogf(gl.GL_FOG_DENSITY, 0.2)
    gl.glFogf(gl.GL_FOG_DENSITY, -1.0)
    gl.glGetError()
    gl.glFogfv(gl.GL_FOG_DENSITY, [-0.5])
    gl.glGetError()
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINE)
    gl.glGetError()
    gl.glFogf(gl.GL_FOG_COLOR + 100, 1.0)
    gl.glGetError()
    gl.glFogf(gl.GL_FOG_START, -3.0)
    gl.glGetError()
    gl.glGetFloatv(gl.GL_FOG_DENSITY)
    gl.glGetIntegerv(gl.GL_FOG_MODE)
    gl.glGetFloatv(gl.GL_FOG_START)
    _receding_strip(gl, 0.0, 64.0)


def _specular_sphere(gl, x, z):
    gl.glPushMatrix()
    gl.glTranslatef(x, 0.0, z)
    draw_sphere_immediate(gl, math.pi / 12)
    gl.glPopMatrix()


@scene(feature=FEATURE, width=W, height=H)
def fog_lit_specular_spheres(gl, glu, glut):
    """Three lit spheres with a bright specular highlight (shininess 20) at distances 4, 9 and 18, under GL_EXP fog (density 0.09): fog applies to the summed lit colour, highlight included, so the far sphere's highlight is fogged as much as its body. softpipe differs from llvmpipe on 1.2% of the pixels (up to 19 levels, on the sphere outlines and highlights)."""
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(*FOG)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_SMOOTH)
    load_frustum(gl, -0.6, 0.6, -0.4, 0.4, 1.0, 40.0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.8, 0.2, 0.2, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20.0)
    enable_fog(gl, gl.GL_EXP, FOG, density=0.09)
    for x, z in ((-1.6, -4.0), (0.9, -9.0), (4.5, -18.0)):
        _specular_sphere(gl, x, z)


@scene(feature=FEATURE, width=W, height=H)
def fog_distance_is_eye_z(gl, glu, glut):
    """The fog distance is |z_eye|, not the radial distance: under a wide frustum (about 110 degrees across) a flat wall at z = -8 facing the eye is fogged uniformly (GL_EXP, density 0.15), although its top corners lie nearly twice as far from the eye as its nearest point; a second wall turned 60 degrees about y, whose z varies, fades across."""
    setup_window(gl, W, H, SKY, depth_test=True, depth_func=gl.GL_LESS, unmask_depth=True)
    load_frustum(gl, -1.4, 1.4, -0.95, 0.95, 1.0, 40.0)
    enable_fog(gl, gl.GL_EXP, FOG, density=0.15)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(1.0, 0.3, 0.2)
    for x, y in ((-12.0, 0.5), (12.0, 0.5), (12.0, 8.0), (-12.0, 8.0)):
        gl.glVertex3f(x, y, -8.0)
    gl.glEnd()
    gl.glTranslatef(0.0, -3.0, -8.0)
    gl.glRotatef(60.0, 0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.2, 0.5, 1.0)
    for x, y in ((-10.0, -4.0), (10.0, -4.0), (10.0, 2.5), (-10.0, 2.5)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
