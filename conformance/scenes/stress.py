"""Stress scenes at 640x480: many small triangles, a few huge overlapping ones, many lines and points,
an indexed mesh and a long immediate-mode stream. All depth tested, per-vertex colour.

The data generators are plain functions of a seed so the benchmark can draw exactly the same
geometry: positions are window coordinates (x in [0, 640], y in [0, 480]) with z in [-1, 1], for
glOrtho(0, 640, 0, 480, -1, 1) and an identity modelview.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import (clear, enable_blend, enable_fog, load_frustum, set_depth_test, setup_window,
                     vertex_colour_arrays)

FEATURE = "stress"
WIDTH, HEIGHT = 640, 480


def small_triangles_data(seed=1, count=10000, size=6.0, width=WIDTH, height=HEIGHT):
    """`count` small triangles (vertices within +-size px of a random centre), random depth and colours.

    Returns (positions float32 (3*count, 3), colours float32 (3*count, 4)); alpha is 1.
    """
    rng = np.random.default_rng(seed)
    centres = rng.uniform([0.0, 0.0, -0.95], [width, height, 0.95], size=(count, 3))
    positions = np.empty((count, 3, 3), dtype=np.float64)
    positions[:, :, :2] = centres[:, None, :2] + rng.uniform(-size, size, size=(count, 3, 2))
    positions[:, :, 2] = centres[:, None, 2] + rng.uniform(-0.03, 0.03, size=(count, 3))
    colours = np.ones((count, 3, 4), dtype=np.float64)
    colours[:, :, :3] = rng.uniform(0.0, 1.0, size=(count, 3, 3))
    return positions.reshape(-1, 3).astype(np.float32), colours.reshape(-1, 4).astype(np.float32)


def large_triangles_data(seed=2, count=200, radius=300.0, width=WIDTH, height=HEIGHT):
    """`count` big, roughly equilateral triangles (circumradius ~radius px) centred on the window.

    With the defaults about 15 million fragments land inside the 640x480 window in total (an
    average of ~75,000 per triangle, a quarter of the window each). Depths are random planes.
    Returns (positions float32 (3*count, 3), colours float32 (3*count, 4)); alpha is 1.
    """
    rng = np.random.default_rng(seed)
    centres = rng.uniform([0.0, 0.0], [width, height], size=(count, 2))
    base = rng.uniform(0.0, 2.0 * np.pi, size=(count, 1))
    angles = base + np.array([0.0, 2.0 * np.pi / 3.0, 4.0 * np.pi / 3.0]) \
        + rng.uniform(-0.35, 0.35, size=(count, 3))
    radii = radius * rng.uniform(0.7, 1.3, size=(count, 3))
    positions = np.empty((count, 3, 3), dtype=np.float64)
    positions[:, :, 0] = centres[:, None, 0] + radii * np.cos(angles)
    positions[:, :, 1] = centres[:, None, 1] + radii * np.sin(angles)
    positions[:, :, 2] = rng.uniform(-0.95, 0.95, size=(count, 3))
    colours = np.ones((count, 3, 4), dtype=np.float64)
    colours[:, :, :3] = rng.uniform(0.0, 1.0, size=(count, 3, 3))
    return positions.reshape(-1, 3).astype(np.float32), colours.reshape(-1, 4).astype(np.float32)


def _setup(gl):
    """The WIDTH x HEIGHT window in window coordinates, depth writes and GL_LESS test on, smooth shading."""
    setup_window(gl, WIDTH, HEIGHT, (0.05, 0.05, 0.08, 1.0), depth_test=True, depth_func=gl.GL_LESS,
                 unmask_depth=True)


def _draw_arrays(gl, mode, positions, colours):
    """glDrawArrays(mode) over all of `positions` with per-vertex `colours`."""
    with vertex_colour_arrays(gl, positions, colours):
        gl.glDrawArrays(mode, 0, len(positions))


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_small_triangles(gl, glu, glut):
    """10,000 small random smooth triangles, depth tested, one glDrawArrays: a dense confetti over the whole window."""
    _setup(gl)
    positions, colours = small_triangles_data(1)
    _draw_arrays(gl, gl.GL_TRIANGLES, positions, colours)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_large_triangles(gl, glu, glut):
    """200 huge overlapping smooth triangles (~15 M fragments) at random tilted depths: interpenetrating facets fill the window."""
    _setup(gl)
    positions, colours = large_triangles_data(2)
    _draw_arrays(gl, gl.GL_TRIANGLES, positions, colours)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_lines(gl, glu, glut):
    """5,000 random smooth lines (widths 1 and 2), depth tested: a tangle of coloured strokes."""
    _setup(gl)
    rng = np.random.default_rng(3)
    count = 5000
    starts = rng.uniform([0.0, 0.0, -0.95], [WIDTH, HEIGHT, 0.95], size=(count, 3))
    ends = starts + rng.uniform([-60.0, -60.0, -0.05], [60.0, 60.0, 0.05], size=(count, 3))
    positions = np.stack([starts, ends], axis=1).reshape(-1, 3).astype(np.float32)
    colours = np.ones((2 * count, 4), dtype=np.float32)
    colours[:, :3] = rng.uniform(0.0, 1.0, size=(2 * count, 3))
    half = count  # vertices in the first half of the lines
    with vertex_colour_arrays(gl, positions, colours):
        gl.glDrawArrays(gl.GL_LINES, 0, half)
        gl.glLineWidth(2.0)
        gl.glDrawArrays(gl.GL_LINES, half, 2 * count - half)
        gl.glLineWidth(1.0)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_points(gl, glu, glut):
    """20,000 random points of sizes 1, 2 and 4 in three batches, depth tested: a starfield."""
    _setup(gl)
    rng = np.random.default_rng(4)
    count = 20000
    positions = rng.uniform([0.0, 0.0, -0.95], [WIDTH, HEIGHT, 0.95], size=(count, 3)).astype(np.float32)
    colours = np.ones((count, 4), dtype=np.float32)
    colours[:, :3] = rng.uniform(0.2, 1.0, size=(count, 3))
    with vertex_colour_arrays(gl, positions, colours):
        for k, size in enumerate((1.0, 2.0, 4.0)):
            first = k * count // 3
            last = (k + 1) * count // 3
            gl.glPointSize(size)
            gl.glDrawArrays(gl.GL_POINTS, first, last - first)
        gl.glPointSize(1.0)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_mesh_elements(gl, glu, glut):
    """An 80x60-cell wavy height-field mesh (9,600 triangles) through glDrawElements with uint indices: smooth rolling bands."""
    _setup(gl)
    nx, ny = 80, 60
    xs = np.linspace(-4.0, WIDTH + 4.0, nx + 1)
    ys = np.linspace(-4.0, HEIGHT + 4.0, ny + 1)
    gx, gy = np.meshgrid(xs, ys)
    gz = 0.8 * np.sin(gx / 57.0) * np.cos(gy / 43.0)
    positions = np.stack([gx, gy, gz], axis=-1).reshape(-1, 3).astype(np.float32)
    colours = np.ones((positions.shape[0], 4), dtype=np.float32)
    colours[:, 0] = 0.5 + 0.5 * np.sin(gx / 31.0).reshape(-1)
    colours[:, 1] = 0.5 + 0.5 * gz.reshape(-1) / 0.8
    colours[:, 2] = 0.5 + 0.5 * np.cos(gy / 23.0).reshape(-1)
    i, j = np.meshgrid(np.arange(nx), np.arange(ny))
    a = (j * (nx + 1) + i).reshape(-1)
    b, c, d = a + 1, a + nx + 2, a + nx + 1
    indices = np.stack([a, b, c, a, c, d], axis=1).reshape(-1).astype(np.uint32)
    with vertex_colour_arrays(gl, positions, colours):
        gl.glDrawElements(gl.GL_TRIANGLES, len(indices), gl.GL_UNSIGNED_INT, indices)
        # A second, tilted mesh cutting through the first (depth test decides), 16-bit indices.
        gz2 = (gx / WIDTH - 0.5) * 1.6
        positions2 = np.stack([gx, gy, gz2], axis=-1).reshape(-1, 3).astype(np.float32)
        colours2 = np.ones_like(colours)
        colours2[:, :3] = 0.9 * colours[:, ::-1][:, 1:4]
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions2)
        gl.glColorPointer(4, gl.GL_FLOAT, 0, colours2)
        gl.glDrawElements(gl.GL_TRIANGLES, len(indices), gl.GL_UNSIGNED_SHORT,
                          indices.astype(np.uint16))


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_immediate(gl, glu, glut):
    """3,000 triangles through glBegin/glColor4f/glVertex3f immediate mode (18,000 calls), depth tested: medium confetti."""
    _setup(gl)
    positions, colours = small_triangles_data(5, count=3000, size=14.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for p, c in zip(positions.tolist(), colours.tolist()):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()


# ---------------------------------------------------------------------------------------------
# the fragment stage under load (issue 8's bench cases)

def _with_alpha(colours, alpha):
    """A copy of `colours` (float32, N x 4) with alpha set to `alpha` (a number or an N-array)."""
    out = colours.copy()
    out[:, 3] = alpha
    return out


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_blended_large_triangles(gl, glu, glut):
    """The 200 huge triangles of stress_large_triangles at alpha 0.5, SRC_ALPHA/ONE_MINUS_SRC_ALPHA blended in order, depth test off (~15 M blended fragments): translucent layers of colour."""
    _setup(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    positions, colours = large_triangles_data(2)
    _draw_arrays(gl, gl.GL_TRIANGLES, positions, _with_alpha(colours, 0.5))
    gl.glDisable(gl.GL_BLEND)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_alpha_tested_triangles(gl, glu, glut):
    """The 200 huge triangles with a random alpha per vertex, glAlphaFunc(GL_GREATER, 0.5), depth tested: each triangle keeps the part of it where the interpolated alpha exceeds one half, cut along a straight line. softpipe interpolates alpha a little differently: 1.2% of the pixels, along the cuts, differ from llvmpipe."""
    _setup(gl)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    positions, colours = large_triangles_data(2)
    alpha = np.random.default_rng(7).uniform(0.0, 1.0, size=len(colours)).astype(np.float32)
    _draw_arrays(gl, gl.GL_TRIANGLES, positions, _with_alpha(colours, alpha))
    gl.glDisable(gl.GL_ALPHA_TEST)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_stencil_pass(gl, glu, glut):
    """A stencil pass: 60 huge triangles write the stencil (GL_INVERT, colour and depth writes off, so each pixel holds the parity of its coverage), then the 200 huge triangles of stress_large_triangles are drawn depth tested where the parity is odd (glStencilFunc(GL_EQUAL, 1, 1)): a pattern of cut-out facets."""
    _setup(gl)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INVERT)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glDepthMask(gl.GL_FALSE)
    masks, mask_colours = large_triangles_data(6, count=60)
    _draw_arrays(gl, gl.GL_TRIANGLES, masks, mask_colours)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 1)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    positions, colours = large_triangles_data(2)
    _draw_arrays(gl, gl.GL_TRIANGLES, positions, colours)
    gl.glDisable(gl.GL_STENCIL_TEST)


def lit_mesh_data(nx=96, ny=72):
    """A wavy height field y = h(x, z) over x in [-8, 8], z in [-2, -26], as indexed triangles.

    Returns (positions float32 (V, 3), normals float32 (V, 3), indices uint32 (6 nx ny,)); the
    normals are the height field's analytic normals, unit length.
    """
    xs = np.linspace(-8.0, 8.0, nx + 1)
    zs = np.linspace(-2.0, -26.0, ny + 1)
    gx, gz = np.meshgrid(xs, zs)
    gy = -1.5 + 0.4 * np.sin(gx * 1.3) * np.cos(gz * 0.7)
    dydx = 0.4 * 1.3 * np.cos(gx * 1.3) * np.cos(gz * 0.7)
    dydz = -0.4 * 0.7 * np.sin(gx * 1.3) * np.sin(gz * 0.7)
    normals = np.stack([-dydx, np.ones_like(gx), -dydz], axis=-1)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    positions = np.stack([gx, gy, gz], axis=-1)
    i, j = np.meshgrid(np.arange(nx), np.arange(ny))
    a = (j * (nx + 1) + i).reshape(-1)
    b, c, d = a + 1, a + nx + 2, a + nx + 1
    # a near left, b near right, c far right, d far left: both triangles counter-clockwise from above
    indices = np.stack([a, b, c, a, c, d], axis=1).reshape(-1).astype(np.uint32)
    return (positions.reshape(-1, 3).astype(np.float32), normals.reshape(-1, 3).astype(np.float32),
            indices)


@scene(feature=FEATURE, width=WIDTH, height=HEIGHT)
def stress_fogged_lit_mesh(gl, glu, glut):
    """A 96x72-cell wavy terrain (13,824 triangles, glDrawElements with vertex and normal arrays) in perspective, one directional light with specular highlights, GL_EXP fog (density 0.06) towards a grey horizon, depth tested."""
    gl.glViewport(0, 0, WIDTH, HEIGHT)
    clear(gl, (0.7, 0.72, 0.75, 1.0), unmask_depth=True)
    load_frustum(gl, -0.8, 0.8, -0.6, 0.6, 1.0, 40.0)
    set_depth_test(gl, True, gl.GL_LESS)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 1.0, -0.6, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.25, 0.5, 0.2, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.9, 0.9, 0.8, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 16.0)
    enable_fog(gl, gl.GL_EXP, (0.7, 0.72, 0.75, 1.0), density=0.06)
    positions, normals, indices = lit_mesh_data()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    gl.glDrawElements(gl.GL_TRIANGLES, len(indices), gl.GL_UNSIGNED_INT, indices)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisable(gl.GL_FOG)
    gl.glDisable(gl.GL_LIGHTING)
