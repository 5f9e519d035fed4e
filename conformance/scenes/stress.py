"""Stress scenes at 640x480: many small triangles, a few huge overlapping ones, many lines and points,
an indexed mesh and a long immediate-mode stream. All depth tested, per-vertex colour.

The data generators are plain functions of a seed so the benchmark can draw exactly the same
geometry: positions are window coordinates (x in [0, 640], y in [0, 480]) with z in [-1, 1], for
glOrtho(0, 640, 0, 480, -1, 1) and an identity modelview.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import setup_window, vertex_colour_arrays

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
