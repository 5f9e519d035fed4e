"""Multitexture: two and four units at once (glActiveTexture, glMultiTexCoord*), texture
coordinate arrays per unit (glClientActiveTexture), per-unit texture matrices and texgen, COMBINE
reading another unit's texture (crossbar), and a gap of disabled units.

Units take their inputs in order: unit n's "previous" is unit n-1's result (the primary colour for
unit 0, or after disabled units).
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window
from .textures import BACKGROUND, TEXEL_COLOURS, checker_image, colour_grid, set_params
from .textures_env import combine

FEATURE = "multitexture"


def unit_texture(gl, unit, name, image, env, filter_=None, wrap=None, internal=None):
    """On texture unit `unit` (glActiveTexture): object `name` with `image` (uint8 RGBA) on
    GL_TEXTURE_2D, the filter and wrap given, env mode `env`, GL_TEXTURE_2D enabled."""
    gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    h, w = image.shape[:2]
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA if internal is None else internal, w, h, 0,
                    gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    set_params(gl, gl.GL_TEXTURE_2D, filter_ or gl.GL_LINEAR, filter_ or gl.GL_LINEAR,
               wrap or gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)
    gl.glEnable(gl.GL_TEXTURE_2D)


def light_map(size=16):
    """A luminance spot: bright in the middle, dark at the edges (RGBA, grey, alpha 255)."""
    y, x = (np.mgrid[0:size, 0:size] + 0.5) / size - 0.5
    v = np.clip(1.0 - 2.2 * np.sqrt(x * x + y * y), 0.1, 1.0)
    image = np.empty((size, size, 4), np.uint8)
    image[..., :3] = (v * 255).round().astype(np.uint8)[..., None]
    image[..., 3] = 255
    return image


def disable_units(gl, units):
    """GL_TEXTURE_2D off on each of `units`, then unit 0 active again."""
    for unit in units:
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)


def multi_quad(gl, x0, y0, x1, y1, coords_per_unit):
    """A GL_QUADS rectangle; `coords_per_unit[u]` = (s0, t0, s1, t1) of unit u, given with
    glMultiTexCoord2f at each corner."""
    gl.glBegin(gl.GL_QUADS)
    for cx, cy in ((0, 0), (1, 0), (1, 1), (0, 1)):
        for unit, (s0, t0, s1, t1) in enumerate(coords_per_unit):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, (s0, s1)[cx], (t0, t1)[cy])
        gl.glVertex2f((x0, x1)[cx], (y0, y1)[cy])
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def multi_two_units_light_map(gl, glu, glut):
    """Two units: unit 0 the 64x64 checker (REPLACE, NEAREST, coordinates 0..2), unit 1 a light map (a bright spot, LINEAR, MODULATE, coordinates 0..1 on the left quad, 0..2 on the right quad: two spots) given with glMultiTexCoord2f: the checker lit by the spots."""
    setup_window(gl, 96, 64, BACKGROUND)
    unit_texture(gl, 0, 1, checker_image(), gl.GL_REPLACE, gl.GL_NEAREST)
    unit_texture(gl, 1, 2, light_map(), gl.GL_MODULATE, wrap=gl.GL_REPEAT)
    multi_quad(gl, 2.0, 4.0, 46.0, 60.0, [(0.0, 0.0, 2.0, 2.0), (0.0, 0.0, 1.0, 1.0)])
    multi_quad(gl, 50.0, 4.0, 94.0, 60.0, [(0.0, 0.0, 2.0, 2.0), (0.0, 0.0, 2.0, 1.0)])
    disable_units(gl, (1, 0))


@scene(feature=FEATURE, width=96, height=64)
def multi_four_units(gl, glu, glut):
    """Four units at once, each with its own environment: unit 0 a colour grid (MODULATE with the yellow-to-white vertex colour), unit 1 the checker (ADD: its white squares saturate), unit 2 a light map (MODULATE), unit 3 half-dark colour stripes by BLEND with a green environment colour (the stripes weigh the green against the result so far); GL_MAX_TEXTURE_UNITS is queried. Left quad all four units, right quad with unit 1 disabled."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glGetIntegerv(gl.GL_MAX_TEXTURE_UNITS)
    unit_texture(gl, 0, 1, colour_grid(4, 4), gl.GL_MODULATE, gl.GL_NEAREST)
    dim_checker = checker_image(16)
    dim_checker[..., :3] //= 3
    unit_texture(gl, 1, 2, dim_checker, gl.GL_ADD, gl.GL_NEAREST)
    unit_texture(gl, 2, 3, light_map(), gl.GL_MODULATE)
    stripes = colour_grid(8, 1)
    stripes[..., :3] //= 2
    unit_texture(gl, 3, 4, stripes, gl.GL_BLEND, gl.GL_NEAREST)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.1, 0.9, 0.2, 1.0])
    coords = [(0.0, 0.0, 1.0, 1.0), (0.0, 0.0, 2.0, 2.0), (0.0, 0.0, 1.0, 1.0), (0.0, 0.0, 1.0, 0.0)]
    for k in range(2):
        if k == 1:
            disable_units(gl, (1,))
        gl.glBegin(gl.GL_QUADS)
        for cx, cy in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glColor3f(1.0, 1.0, 0.3 + 0.7 * cy)
            for unit, (s0, t0, s1, t1) in enumerate(coords):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + unit, (s0, s1)[cx], (t0, t1)[cy])
            gl.glVertex2f(2.0 + 48 * k + 44 * cx, 4.0 + 56 * cy)
        gl.glEnd()
    disable_units(gl, (3, 2, 0))


@scene(feature=FEATURE, width=96, height=64)
def multi_coordinate_arrays(gl, glu, glut):
    """Texture coordinate arrays per unit: glClientActiveTexture selects the unit for glTexCoordPointer and glEnableClientState(GL_TEXTURE_COORD_ARRAY); unit 0's coordinates (0..1) and unit 1's (rotated 90 degrees, 0..3) come from two arrays, drawn by one glDrawArrays of two quads; unit 0 colour grid REPLACE, unit 1 checker MODULATE. The client active unit is queried."""
    setup_window(gl, 96, 64, BACKGROUND)
    unit_texture(gl, 0, 1, colour_grid(4, 4), gl.GL_REPLACE, gl.GL_NEAREST)
    unit_texture(gl, 1, 2, checker_image(16), gl.GL_MODULATE, gl.GL_NEAREST)
    positions = np.array([(2, 4), (46, 4), (46, 60), (2, 60), (50, 4), (94, 4), (94, 60), (50, 60)],
                         dtype=np.float32)
    unit0 = np.array([(0, 0), (1, 0), (1, 1), (0, 1)] * 2, dtype=np.float32)
    unit1 = np.array([(0, 0), (0, 3), (3, 3), (3, 0), (0, 0), (0, 1), (1, 1), (1, 0)], dtype=np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, positions)
    for unit, coords in ((0, unit0), (1, unit1)):
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, coords)
    gl.glGetIntegerv(gl.GL_CLIENT_ACTIVE_TEXTURE)
    gl.glDrawArrays(gl.GL_QUADS, 0, 8)
    for unit in (1, 0):
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    disable_units(gl, (1, 0))


@scene(feature=FEATURE, width=96, height=64)
def multi_unit_matrices_and_texgen(gl, glu, glut):
    """Per-unit state: unit 0's texture matrix rotates its checker by 30 degrees and scales it by 2 (glMatrixMode(GL_TEXTURE) while unit 0 is active), unit 1 has no matrix but OBJECT_LINEAR texgen (s = x / 24, t = y / 24) with the colour grid on MODULATE; only unit 0 has texture coordinates. The two matrix stacks are independent: unit 1's matrix is pushed, changed and popped without affecting unit 0. The texture stack depth of unit 0 is queried."""
    setup_window(gl, 96, 64, BACKGROUND)
    unit_texture(gl, 0, 1, checker_image(16), gl.GL_REPLACE, gl.GL_NEAREST)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(2.0, 2.0, 1.0)
    gl.glPushMatrix()
    unit_texture(gl, 1, 2, colour_grid(4, 4), gl.GL_MODULATE, gl.GL_NEAREST)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glPushMatrix()
    gl.glScalef(5.0, 5.0, 1.0)
    gl.glPopMatrix()
    for coord, plane in ((gl.GL_S, [1.0 / 24, 0.0, 0.0, 0.0]), (gl.GL_T, [0.0, 1.0 / 24, 0.0, 0.0])):
        gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glGetIntegerv(gl.GL_TEXTURE_STACK_DEPTH)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((0, 0, 4.0, 4.0), (1, 0, 92.0, 4.0), (1, 1, 92.0, 60.0), (0, 1, 4.0, 60.0)):
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glDisable(gl.GL_TEXTURE_GEN_T)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    disable_units(gl, (1, 0))


@scene(feature=FEATURE, width=96, height=64)
def multi_combine_crossbar(gl, glu, glut):
    """COMBINE reading another unit's texture (GL_TEXTUREn sources, ARB_texture_env_crossbar): unit 0 the colour grid (REPLACE), unit 1 the checker with COMBINE INTERPOLATE of GL_TEXTURE0 and the primary colour (orange) by GL_TEXTURE1 (the checker): the white squares show unit 0's texture, the black ones orange. Right quad: unit 1 SUBTRACT of PREVIOUS minus GL_TEXTURE0 (black) then ADD of TEXTURE1 in a third unit (GL_TEXTURE2 source from unit 2's own binding of the light map)."""
    setup_window(gl, 96, 64, BACKGROUND)
    unit_texture(gl, 0, 1, colour_grid(4, 4), gl.GL_REPLACE, gl.GL_NEAREST)
    unit_texture(gl, 1, 2, checker_image(16), gl.GL_COMBINE, gl.GL_NEAREST)
    combine(gl, gl.GL_INTERPOLATE, gl.GL_REPLACE, (gl.GL_TEXTURE0, gl.GL_PRIMARY_COLOR, gl.GL_TEXTURE1),
            (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, gl.GL_SRC_COLOR), (gl.GL_PRIMARY_COLOR,), (gl.GL_SRC_ALPHA,))
    gl.glColor3f(1.0, 0.55, 0.1)
    coords = [(0.0, 0.0, 1.0, 1.0), (0.0, 0.0, 2.0, 2.0)]
    multi_quad(gl, 2.0, 4.0, 46.0, 60.0, coords)
    combine(gl, gl.GL_SUBTRACT, None, (gl.GL_PREVIOUS, gl.GL_TEXTURE0), (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR))
    unit_texture(gl, 2, 3, light_map(), gl.GL_COMBINE)
    combine(gl, gl.GL_ADD, gl.GL_REPLACE, (gl.GL_PREVIOUS, gl.GL_TEXTURE2), (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR),
            (gl.GL_PREVIOUS,), (gl.GL_SRC_ALPHA,))
    multi_quad(gl, 50.0, 4.0, 94.0, 60.0, coords + [(0.0, 0.0, 1.0, 1.0)])
    for unit in (2, 1):
        gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    disable_units(gl, (2, 1, 0))


@scene(feature=FEATURE, width=96, height=64)
def multi_disabled_gap(gl, glu, glut):
    """Disabled units in between: unit 0 off, unit 2 the checker (MODULATE) and unit 3 a stripe texture (ADD, dimmed), units 1 off: the enabled units take the primary colour (a red-to-blue ramp) as their first 'previous'; the right quad enables unit 0's 1D texture too (GL_TEXTURE_1D on unit 0, REPLACE), which then feeds unit 2."""
    setup_window(gl, 96, 64, BACKGROUND)
    unit_texture(gl, 2, 1, checker_image(16), gl.GL_MODULATE, gl.GL_NEAREST)
    stripes = colour_grid(8, 1)
    stripes[..., :3] //= 2
    unit_texture(gl, 3, 2, stripes, gl.GL_ADD, gl.GL_NEAREST)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 3)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    TEXEL_COLOURS[8:16].copy())
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for k in range(2):
        if k == 1:
            gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glBegin(gl.GL_QUADS)
        for cx, cy in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glColor3f(1.0 - cx, 0.2, float(cx))
            gl.glMultiTexCoord1f(gl.GL_TEXTURE0, float(cy))
            gl.glMultiTexCoord2f(gl.GL_TEXTURE2, float(cx), float(cy))
            gl.glMultiTexCoord2f(gl.GL_TEXTURE3, float(cx), 0.5)
            gl.glVertex2f(2.0 + 48 * k + 44 * cx, 4.0 + 56 * cy)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_1D)
    disable_units(gl, (3, 2))


# ---------------------------------------------------------------------------------------------
# the bench (conformance/bench.py)

BENCH_W, BENCH_H = 640, 480


def bench_two_unit_quad(gl, glu, glut):
    """The bench's multitextured quad: 640x480, a quad covering the window with two units, the
    64x64 checker (NEAREST, REPLACE, coordinates 0..4) and a 16x16 light map (LINEAR, MODULATE,
    coordinates 0..2), glMultiTexCoord2f per corner."""
    setup_window(gl, BENCH_W, BENCH_H, BACKGROUND)
    unit_texture(gl, 0, 1, checker_image(), gl.GL_REPLACE, gl.GL_NEAREST)
    unit_texture(gl, 1, 2, light_map(), gl.GL_MODULATE)
    multi_quad(gl, 0.0, 0.0, float(BENCH_W), float(BENCH_H), [(0.0, 0.0, 4.0, 3.0), (0.0, 0.0, 2.0, 1.5)])
    disable_units(gl, (1, 0))
