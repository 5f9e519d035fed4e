"""freeglut 3.4's solid and wire shapes, drawn through softrender.GL.

freeglut's own code would draw into the driver, not into softrender, so each shape is generated
here as freeglut 3.4.0 generates it (src/fg_geometry.c, src/fg_teapot.c) and drawn with the calls
its OpenGL 1.1 path makes (the path taken without shader attributes): enable the vertex and normal
arrays (and, for the solid teaset, the texture coordinate array), point them at float32 arrays,
draw with glDrawArrays / glDrawElements (GLushort indices, so they wrap past 65535 as freeglut's
do), then disable the same arrays. The one liberty: freeglut's many short draws become one draw
of the same primitives, for speed: triangle strips as their triangles (`_strips`), a wire shape's
loops and strips as their segments while line stipple is off and no list is being compiled
(`_segments`).

The numbers are freeglut's to the bit where its arithmetic allows: float32 throughout, with sin
and cos evaluated in double on a float angle and rounded to float, sums accumulated in freeglut's
order. Shapes are cached by their arguments (freeglut regenerates all but the polyhedra and the
teaset on each call; the result is the same). Argument conversion is PyOpenGL's ctypes layer
(double and int parameters). Where freeglut would exit the process (fgError: an allocation of a
negative size, from negative slices) a ValueError names the call instead.
"""
from __future__ import annotations

import functools
import math
import warnings

import numpy as np

from . import GL
from . import arguments as _arguments
from . import glut_geometry_data as _data
from .pipeline.assemble import LINE_MODES, line_segments, triangles
from .constants import (GL_FLOAT, GL_LINE_LOOP, GL_LINE_STIPPLE, GL_LINE_STRIP, GL_LINES,
                        GL_LIST_INDEX, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_TRIANGLE_STRIP,
                        GL_TRIANGLES, GL_UNSIGNED_SHORT, GL_VERTEX_ARRAY)

f32 = np.float32


# ---------------------------------------------------------------------------------------------
# drawing: freeglut's fghDrawGeometrySolid11 / fghDrawGeometryWire11

class Mesh:
    """Vertices and normals (float32, N x 3), optional texture coordinates (N x 2), and the draw
    calls over them: (mode, first, count) for glDrawArrays or (mode, uint16 indices) for
    glDrawElements, in freeglut's order."""

    __slots__ = ("vertices", "normals", "texcoords", "draws", "segments")

    def __init__(self, vertices, normals, draws, texcoords=None):
        self.vertices, self.normals, self.texcoords = vertices, normals, texcoords
        self.draws = draws
        self.segments = _segments(draws) if all(c[0] in LINE_MODES for c in draws) else None

    def draw(self):
        GL.glEnableClientState(GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL_NORMAL_ARRAY)
        GL.glVertexPointer(3, GL_FLOAT, 0, self.vertices)
        GL.glNormalPointer(GL_FLOAT, 0, self.normals)
        if self.texcoords is not None:
            GL.glEnableClientState(GL_TEXTURE_COORD_ARRAY)
            GL.glTexCoordPointer(2, GL_FLOAT, 0, self.texcoords)
        if self.segments is not None and _segments_look_the_same():
            GL.glDrawElements(GL_LINES, len(self.segments), GL_UNSIGNED_SHORT, self.segments)
        else:
            for call in self.draws:
                if len(call) == 3:
                    GL.glDrawArrays(*call)
                else:
                    GL.glDrawElements(call[0], len(call[1]), GL_UNSIGNED_SHORT, call[1])
        GL.glDisableClientState(GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL_NORMAL_ARRAY)
        if self.texcoords is not None:
            GL.glDisableClientState(GL_TEXTURE_COORD_ARRAY)


def _segments(draws):
    """A wire shape's loops and strips (freeglut draws each with a call of its own) as the index
    pairs of their segments, in order: one GL_LINES draw gives the same pixels, as long as no
    line stipple restarts its pattern at each strip (Mesa's draw module and softrender rasterize a
    strip segment by segment). Saves softrender's cost per draw: 640 draws for a wire teapot."""
    pairs = []
    for call in draws:
        indices = (np.arange(call[1], call[1] + call[2]) if len(call) == 3 else call[1])
        pairs.append(indices[line_segments(call[0], len(indices))].reshape(-1))
    return np.concatenate(pairs).astype(np.uint16) if pairs else None


def _segments_look_the_same():
    """No stipple now, and no display list being compiled (it may be called with stipple on)."""
    return not GL.glIsEnabled(GL_LINE_STIPPLE) and not GL.glGetIntegerv(GL_LIST_INDEX)


def _parts(mode, indices, count_per_part):
    """One glDrawElements per run of `count_per_part` indices, as freeglut loops over parts."""
    indices = np.asarray(indices, dtype=np.int64).astype(np.uint16)    # GLushort wraps
    return [(mode, indices[i:i + count_per_part])
            for i in range(0, len(indices), count_per_part)] if count_per_part > 0 else []


def _strips(indices, count_per_part):
    """freeglut's triangle strips, one glDrawElements each, as one GL_TRIANGLES draw of the same
    triangles in the same order, each with the vertex order GL gives it in a strip
    (assemble.triangles): the same picture without softrender's cost per draw call, which
    dominates a shape of many short strips (a 32x32 sphere: 284 ms as 32 draws, measured)."""
    indices = np.asarray(indices, dtype=np.int64).astype(np.uint16)    # GLushort wraps
    if count_per_part <= 0:
        return []
    in_strip, _ = triangles(GL_TRIANGLE_STRIP, count_per_part)
    starts = np.arange(0, len(indices), count_per_part)
    return [(GL_TRIANGLES, indices[(starts[:, None, None] + in_strip).reshape(-1)])]


def _arrays_per_face(mode, n_faces, per_face):
    return [(mode, face * per_face, per_face) for face in range(n_faces)]


def _check_vertex_count(count, generator):
    if count > 65535:
        warnings.warn(f"freeglut: {generator}: too many slices or stacks requested, indices will "
                      "wrap", stacklevel=5)


def _refuse(call, generator):
    raise ValueError(f"{call}: freeglut ends the program here (fgError \"Failed to allocate "
                     f"memory in {generator}\"): slices must not be negative")


# ---------------------------------------------------------------------------------------------
# polyhedra: one normal per face; triangle faces drawn with glDrawArrays, quads and pentagons
# split into triangles (freeglut's vert4Decomp / vert5Decomp) and drawn with glDrawElements

_DECOMPOSE = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def _per_face(vertices, normals, faces, per_face):
    """Each face's own copy of its vertices, all carrying the face normal."""
    vertices = np.asarray(vertices, dtype=f32).reshape(-1, 3)
    face_normals = np.asarray(normals, dtype=f32).reshape(-1, 3)
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, per_face)
    return vertices[faces.reshape(-1)], np.repeat(face_normals, per_face, axis=0)


def _polyhedron_draws(n_faces, per_face, wire):
    if wire:
        return _arrays_per_face(GL_LINE_LOOP, n_faces, per_face)
    if per_face == 3:
        return [(GL_TRIANGLES, 0, n_faces * 3)]
    split = np.asarray(_DECOMPOSE[per_face])
    indices = (np.arange(n_faces)[:, None] * per_face + split).reshape(-1)
    return _parts(GL_TRIANGLES, indices, len(indices))


@functools.lru_cache(maxsize=64)       # a program may animate the cube's size
def _polyhedron(name, per_face, wire, size=1.0):
    vertices, normals = _per_face(getattr(_data, name + "_VERTICES"),
                                  getattr(_data, name + "_FACE_NORMALS"),
                                  getattr(_data, name + "_FACES"), per_face)
    if size != 1.0:
        vertices = f32(size) * vertices
    return Mesh(vertices, normals, _polyhedron_draws(len(vertices) // per_face, per_face, wire))


def _sponge_tetrahedra(levels, offset, scale, out):
    """fghSierpinskiSpongeGenerate: the offsets (double) and scales (float) of the 4^levels
    tetrahedra, depth first in vertex order."""
    if levels == 0:
        out.append((offset, scale))
        return
    scale = f32(scale / 2.0)
    corners = np.asarray(_data.TETRAHEDRON_VERTICES, dtype=f32).reshape(-1, 3)
    for corner in corners:
        _sponge_tetrahedra(levels - 1, offset + (scale * corner).astype(np.float64), scale, out)


@functools.lru_cache(maxsize=64)
def _sponge(levels, offset, scale, wire):
    if levels < 0:
        return None
    unit, normals = _per_face(_data.TETRAHEDRON_VERTICES, _data.TETRAHEDRON_FACE_NORMALS,
                              _data.TETRAHEDRON_FACES, 3)
    tetrahedra = []
    _sponge_tetrahedra(levels, np.asarray(offset, dtype=np.float64), f32(scale), tetrahedra)
    vertices = np.concatenate([corner.astype(f32) + size * unit for corner, size in tetrahedra])
    normals = np.tile(normals, (len(tetrahedra), 1))
    n_faces = len(vertices) // 3
    draws = (_arrays_per_face(GL_LINE_LOOP, n_faces, 3) if wire
             else [(GL_TRIANGLES, 0, len(vertices))])
    return Mesh(vertices, normals, draws)


# ---------------------------------------------------------------------------------------------
# shapes of revolution: freeglut's fghCircleTable and fghGenerate{Sphere,Cone,Cylinder,Torus}

def _circle(n, half=False):
    """sin and cos at |n|+1 steps of (half ? pi : 2 pi)/n (a negative n runs backwards): the
    angle is a float, each sample sin/cos in double of a float product, rounded to float; the
    last sample is exact (the first again, or pi for a half circle)."""
    size = abs(n)
    angle = f32(f32((1 if half else 2) * f32(math.pi)) / f32(n if n else 1))
    steps = [float(angle * f32(i)) for i in range(1, size)]
    sin = np.array([0.0] + [math.sin(a) for a in steps] + [0.0], dtype=f32)
    cos = np.array([1.0] + [math.cos(a) for a in steps] + [-1.0 if half else 1.0], dtype=f32)
    return sin, cos


def _ring(cos, sin, slices, radius, z):
    """One ring of `slices` points at height z (float32)."""
    return np.stack([cos[:slices] * radius, sin[:slices] * radius,
                     np.full(slices, z, dtype=f32)], axis=1)


def _loop_indices(start, count, n_loops):
    return (start + np.arange(n_loops)[:, None] * count + np.arange(count)).reshape(-1)


def _strip(a, b):
    """Triangle-strip indices alternating a[j], b[j], closed by repeating the first pair."""
    a, b = np.append(a, a[0]), np.append(b, b[0])
    return np.stack([a, b], axis=1).reshape(-1)


@functools.lru_cache(maxsize=64)
def _sphere(radius, slices, stacks, wire):
    if slices == 0 or stacks < 2:
        return None
    if slices < 0:
        _refuse("glutWireSphere" if wire else "glutSolidSphere", "fghSphere")
    n_vert = slices * (stacks - 1) + 2
    _check_vertex_count(n_vert, "fghGenerateSphere")
    sin1, cos1 = _circle(-slices)
    sin2, cos2 = _circle(stacks, half=True)
    x = cos1[None, :slices] * sin2[1:stacks, None]
    y = sin1[None, :slices] * sin2[1:stacks, None]
    z = np.broadcast_to(cos2[1:stacks, None], x.shape)
    unit = np.stack([x, y, z], axis=2).reshape(-1, 3)
    normals = np.concatenate([[[0, 0, 1]], unit, [[0, 0, -1]]]).astype(f32)
    vertices = np.concatenate([[[0, 0, radius]], unit * radius, [[0, 0, -radius]]]).astype(f32)
    last = n_vert - 1
    if wire:
        slice_idx = np.concatenate([[0, *(1 + i + np.arange(stacks - 1) * slices), last]
                                    for i in range(slices)])
        draws = (_parts(GL_LINE_STRIP, slice_idx, stacks + 1)
                 + _parts(GL_LINE_LOOP, _loop_indices(1, slices, stacks - 1), slices))
    else:
        ring = lambda i: 1 + i * slices + np.arange(slices)            # noqa: E731
        strips = [_strip(ring(0), np.zeros(slices, np.int64))]
        strips += [_strip(ring(i + 1), ring(i)) for i in range(stacks - 2)]
        strips.append(_strip(np.full(slices, last), ring(stacks - 2)))
        draws = _strips(np.concatenate(strips), (slices + 1) * 2)
    return Mesh(vertices, normals, draws)


def _side_rings(sin, cos, slices, n_rings, radius, z_step, r_step):
    """Rings of the side, z growing by z_step and the radius shrinking by r_step, accumulated
    in float as freeglut does; returns the rings and the last z reached."""
    z, r, rings = f32(0), f32(radius), []
    for _ in range(n_rings):
        rings.append(_ring(cos, sin, slices, r, z))
        z, r = f32(z + z_step), f32(r - r_step)
    return rings, z


def _caps_and_side_draws(slices, stacks, side_rings, n_vert, wire, closed_top):
    """Cone (one cap) and cylinder (two caps): freeglut's index order."""
    if wire:
        first = 1 + slices
        slice_idx = np.stack([first + np.arange(slices),
                              first + np.arange(slices) + stacks * slices], axis=1).reshape(-1)
        return ([(GL_LINES, slice_idx.astype(np.uint16))]
                + _parts(GL_LINE_LOOP, _loop_indices(first, slices, side_rings), slices))
    ring = lambda i: 1 + i * slices + np.arange(slices)                 # noqa: E731
    strips = [_strip(np.zeros(slices, np.int64), ring(0))]
    strips += [_strip(ring(i + 1), ring(i + 2)) for i in range(stacks)]
    if closed_top:
        strips.append(_strip(ring(stacks + 2), np.full(slices, n_vert - 1)))
    return _strips(np.concatenate(strips), (slices + 1) * 2)


@functools.lru_cache(maxsize=64)
def _cone(base, height, slices, stacks, wire):
    if slices == 0 or stacks < 1:
        return None
    if slices < 0:
        _refuse("glutWireCone" if wire else "glutSolidCone", "fghGenerateCone")
    n_vert = slices * (stacks + 2) + 1
    _check_vertex_count(n_vert, "fghGenerateCone")
    sin, cos = _circle(-slices)
    base, height = f32(base), f32(height)
    z_step, r_step = f32(height / f32(stacks)), f32(base / f32(stacks))
    length = math.sqrt(float(f32(f32(height * height) + f32(base * base))))
    cosn, sinn = f32(float(height) / length), f32(float(base) / length)
    rings, _ = _side_rings(sin, cos, slices, stacks + 1, base, z_step, r_step)
    side_normals = np.stack([cos[:slices] * cosn, sin[:slices] * cosn,
                             np.full(slices, sinn, dtype=f32)], axis=1)
    down = np.tile(f32([0, 0, -1]), (slices + 1, 1))
    vertices = np.concatenate([[[0, 0, 0]], rings[0], *rings]).astype(f32)
    normals = np.concatenate([down, np.tile(side_normals, (stacks + 1, 1))]).astype(f32)
    return Mesh(vertices, normals,
                _caps_and_side_draws(slices, stacks, stacks, n_vert, wire, closed_top=False))


@functools.lru_cache(maxsize=64)
def _cylinder(radius, height, slices, stacks, wire):
    if slices == 0 or stacks < 1:
        return None
    if slices < 0:
        _refuse("glutWireCylinder" if wire else "glutSolidCylinder", "fghGenerateCylinder")
    n_vert = slices * (stacks + 3) + 2
    _check_vertex_count(n_vert, "fghGenerateCylinder")
    sin, cos = _circle(-slices)
    radius, height = f32(radius), f32(height)
    z_step = f32(height / f32(stacks))
    rings, z = _side_rings(sin, cos, slices, stacks + 1, radius, z_step, f32(0))
    top = _ring(cos, sin, slices, radius, f32(z - z_step))
    side_normals = np.stack([cos[:slices], sin[:slices], np.zeros(slices, f32)], axis=1)
    vertices = np.concatenate([[[0, 0, 0]], rings[0], *rings, top, [[0, 0, height]]]).astype(f32)
    normals = np.concatenate([np.tile(f32([0, 0, -1]), (slices + 1, 1)),
                              np.tile(side_normals, (stacks + 1, 1)),
                              np.tile(f32([0, 0, 1]), (slices + 1, 1))]).astype(f32)
    return Mesh(vertices, normals,
                _caps_and_side_draws(slices, stacks, stacks + 1, n_vert, wire, closed_top=True))


@functools.lru_cache(maxsize=64)
def _torus(inner, outer, sides, rings, wire):
    if sides < 2 or rings < 2:
        return None
    _check_vertex_count(sides * rings, "fghGenerateTorus")
    inner, outer = f32(inner), f32(outer)
    spsi, cpsi = _circle(rings)
    sphi, cphi = _circle(-sides)
    reach = outer + cphi[None, :sides] * inner                      # (1, sides), float
    vertices = np.stack([cpsi[:rings, None] * reach, spsi[:rings, None] * reach,
                         np.broadcast_to(sphi[None, :sides] * inner, (rings, sides))], axis=2)
    normals = np.stack([cpsi[:rings, None] * cphi[None, :sides],
                        spsi[:rings, None] * cphi[None, :sides],
                        np.broadcast_to(sphi[None, :sides], (rings, sides))], axis=2)
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)     # [ring, side]
    if wire:
        draws = (_parts(GL_LINE_LOOP, grid.reshape(-1), sides)
                 + _parts(GL_LINE_LOOP, grid.T.reshape(-1), rings))
    else:
        nxt = np.roll(grid, -1, axis=1)                              # the next side, wrapping
        draws = _strips(np.concatenate([_strip(grid[:, i], nxt[:, i]) for i in range(sides)]),
                        (rings + 1) * 2)
    return Mesh(vertices.reshape(-1, 3).astype(f32), normals.reshape(-1, 3).astype(f32), draws)


# ---------------------------------------------------------------------------------------------
# the teaset: bicubic Bezier patches evaluated on an 8 x 8 (solid) or 10 x 10 (wire) grid

def _bernstein(n):
    """Cubic Bernstein values and first derivatives at s/(n-1), float, freeglut's expressions."""
    x = (np.arange(n, dtype=f32) / f32(n - 1.0)).astype(f32)
    inv = f32(1) - x
    inv2, x2 = inv * inv, x * x
    value = np.stack([inv * inv2, f32(3) * x * inv2, f32(3) * x2 * inv, x * x2], axis=1)
    slope = np.stack([f32(-3) * inv2, f32(3) * inv2 - f32(6) * x * inv,
                      f32(6) * x * inv - f32(3) * x2, f32(3) * x2], axis=1)
    return value, slope


def _eval_patch(cp, b0, b1):
    """Points and (unnormalised) tangents over the grid, accumulated in freeglut's order:
    over j within a row of control points, then over the rows i."""
    n = len(b0)
    point = np.zeros((n, n, 3), f32)
    tan_u = np.zeros((n, n, 3), f32)
    tan_v = np.zeros((n, n, 3), f32)
    for i in range(4):
        row0 = np.zeros((n, 3), f32)                  # over v
        row1 = np.zeros((n, 3), f32)
        for j in range(4):
            row0 = row0 + b0[:, j, None] * cp[i, j]
            row1 = row1 + b1[:, j, None] * cp[i, j]
        point = point + b0[:, None, i, None] * row0[None]
        tan_u = tan_u + b0[:, None, i, None] * row1[None]
        tan_v = tan_v + b1[:, None, i, None] * row0[None]
    return point.reshape(-1, 3), tan_u.reshape(-1, 3), tan_v.reshape(-1, 3)


def _unit_normals(t1, t2):
    n = np.stack([t1[:, 1] * t2[:, 2] - t1[:, 2] * t2[:, 1],
                  t1[:, 2] * t2[:, 0] - t1[:, 0] * t2[:, 2],
                  t1[:, 0] * t2[:, 1] - t1[:, 1] * t2[:, 0]], axis=1)
    squares = n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2]
    length = np.sqrt(squares.astype(np.float64)).astype(f32)
    with np.errstate(invalid="ignore", divide="ignore"):
        return n / length[:, None]          # 0/0 stays NaN, as in freeglut


def _copies(values, flag, n):
    """freeglut's rotOrReflect: flag 4 adds the patch rotated into the other three quadrants
    about y, flag 2 the patch mirrored in z with its rows reversed (to keep the winding)."""
    x, y, z = values[:, 0], values[:, 1], values[:, 2]
    if flag == 4:
        return [values, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1), np.stack([-z, y, x], 1)]
    if flag == 2:
        mirrored = values.reshape(n, n, 3)[::-1].reshape(-1, 3) * f32([1, 1, -1])
        return [values, mirrored]
    return [values]


_TEASET = {  # control points, patches, normal fix, rotate and flip, z offset
    "teapot": (_data.TEAPOT_CONTROL_POINTS, _data.TEAPOT_PATCHES, True, True, 1.575),
    "teacup": (_data.TEACUP_CONTROL_POINTS, _data.TEACUP_PATCHES, False, True, 1.5121),
    "teaspoon": (_data.TEASPOON_CONTROL_POINTS, _data.TEASPOON_PATCHES, False, False, -0.0315),
}


def _teaset_surface(part, scale, n, with_normals):
    """All patches' grid points (and normals), in freeglut's patch and copy order."""
    points, patches, normal_fix, rot_flip, z_offset = _TEASET[part]
    points = np.asarray(points, dtype=f32).reshape(-1, 3)
    patches = np.asarray(patches, dtype=np.int64).reshape(-1, 16)
    b0, b1 = _bernstein(n)
    half = f32(2)
    # freeglut folds glRotate(270, x), glScale(scale/2) and the z offset into the control points
    cps = np.stack([points[:, 0] * scale / half,
                    (points[:, 2] - f32(z_offset)) * scale / half,
                    -points[:, 1] * scale / half], axis=1).astype(f32)
    vertices, normals = [], []
    for p, patch in enumerate(patches):
        flag = (4 if p < 6 else 2) if rot_flip else 1
        point, t1, t2 = _eval_patch(cps[patch].reshape(4, 4, 3), b0, b1)
        vertices += _copies(point, flag, n)
        if with_normals:
            normal = _unit_normals(t1, t2)
            if normal_fix and p in (3, 5):      # the lid's top and the bottom's centre
                normal[:n] = f32([0, 1 if p == 3 else -1, 0])
            normals += _copies(normal, flag, n)
    return np.concatenate(vertices), (np.concatenate(normals) if with_normals else None)


def _teaset_draws(n_patches, n, wire):
    grid = np.arange(n * n).reshape(n, n)       # [u row, v column]
    if wire:
        per_patch_u = grid.T.reshape(-1)        # strips along u, one per column
        per_patch_v = grid.reshape(-1)          # strips along v, one per row
        indices = np.concatenate([p * n * n + per_patch_u for p in range(n_patches)]
                                 + [p * n * n + per_patch_v for p in range(n_patches)])
        return _parts(GL_LINE_STRIP, indices, n)
    row1 = grid[:-1, :-1].reshape(-1)
    row2 = row1 + n
    quad = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1).reshape(-1)
    indices = np.concatenate([p * n * n + quad for p in range(n_patches)])
    return _parts(GL_TRIANGLES, indices, len(indices))


class _Teaset:
    """freeglut's cache for one part drawn solid or wire: the normals come from the first scale
    drawn, the vertices are regenerated whenever the scale changes."""

    def __init__(self, part, wire):
        self.part, self.wire, self.n = part, wire, 10 if wire else 8
        self.scale, self.mesh = None, None

    def mesh_for(self, scale):
        if self.mesh is None:
            vertices, normals = _teaset_surface(self.part, scale, self.n, True)
            n_patches = len(vertices) // (self.n * self.n)
            texcoords = None
            if not self.wire:
                steps = (np.arange(self.n, dtype=f32) / f32(self.n - 1.0)).astype(f32)
                u, v = np.meshgrid(steps, steps, indexing="ij")
                texcoords = np.tile(np.stack([u, v], axis=2).reshape(-1, 2), (n_patches, 1))
            self.mesh = Mesh(vertices, normals, _teaset_draws(n_patches, self.n, self.wire),
                             texcoords)
        elif scale != self.scale:
            self.mesh.vertices = _teaset_surface(self.part, scale, self.n, False)[0]
        self.scale = scale
        return self.mesh


_TEASET_CACHE = {(part, wire): _Teaset(part, wire) for part in _TEASET for wire in (False, True)}


def _teaset(part, wire, size):
    scale = f32(size) if part == "teapot" else f32(f32(size) / f32(2.5))
    _TEASET_CACHE[part, wire].mesh_for(scale).draw()


# ---------------------------------------------------------------------------------------------
# the GLUT calls

def _draw(mesh):
    if mesh is not None:
        mesh.draw()


def glutSolidSphere(radius, slices, stacks):
    _draw(_sphere(f32(radius), slices, stacks, False))


def glutWireSphere(radius, slices, stacks):
    _draw(_sphere(f32(radius), slices, stacks, True))


def glutSolidCone(base, height, slices, stacks):
    _draw(_cone(f32(base), f32(height), slices, stacks, False))


def glutWireCone(base, height, slices, stacks):
    _draw(_cone(f32(base), f32(height), slices, stacks, True))


def glutSolidCylinder(radius, height, slices, stacks):
    _draw(_cylinder(f32(radius), f32(height), slices, stacks, False))


def glutWireCylinder(radius, height, slices, stacks):
    _draw(_cylinder(f32(radius), f32(height), slices, stacks, True))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _draw(_torus(f32(innerRadius), f32(outerRadius), nsides, rings, False))


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _draw(_torus(f32(innerRadius), f32(outerRadius), nsides, rings, True))


def glutSolidCube(size):
    _draw(_polyhedron("CUBE", 4, False, f32(size)))


def glutWireCube(size):
    _draw(_polyhedron("CUBE", 4, True, f32(size)))


def _polyhedron_calls(name, per_face):
    def solid():
        _draw(_polyhedron(name.upper(), per_face, False))

    def wire():
        _draw(_polyhedron(name.upper(), per_face, True))
    solid.__name__, wire.__name__ = "glutSolid" + name, "glutWire" + name
    solid.__doc__ = wire.__doc__ = f"freeglut's {name.lower()}, centred at the origin."
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron_calls("Tetrahedron", 3)
glutSolidOctahedron, glutWireOctahedron = _polyhedron_calls("Octahedron", 3)
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron_calls("Icosahedron", 3)
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron_calls("Dodecahedron", 5)
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron_calls(
    "RhombicDodecahedron", 4)


def _sponge_offset(offset, call):
    """freeglut reads three doubles from `offset` (PyOpenGL passes it as a GLdouble array)."""
    values = _arguments.as_array(offset, _arguments.GLdouble).reshape(-1)
    if len(values) < 3:
        raise ValueError(f"{call}: offset needs 3 values, got {len(values)}")
    return tuple(float(v) for v in values[:3])


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    offset = _sponge_offset(offset, "glutSolidSierpinskiSponge")
    _draw(_sponge(num_levels, offset, f32(scale), False))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    offset = _sponge_offset(offset, "glutWireSierpinskiSponge")
    _draw(_sponge(num_levels, offset, f32(scale), True))


def glutSolidTeapot(size):
    _teaset("teapot", False, size)


def glutWireTeapot(size):
    _teaset("teapot", True, size)


def glutSolidTeacup(size):
    _teaset("teacup", False, size)


def glutWireTeacup(size):
    _teaset("teacup", True, size)


def glutSolidTeaspoon(size):
    _teaset("teaspoon", False, size)


def glutWireTeaspoon(size):
    _teaset("teaspoon", True, size)


_D, _I = _arguments.GLdouble, _arguments.GLint
_arguments.apply_signatures(globals(), {
    "glutSolidSphere": (_D, _I, _I), "glutWireSphere": (_D, _I, _I),
    "glutSolidCone": (_D, _D, _I, _I), "glutWireCone": (_D, _D, _I, _I),
    "glutSolidCylinder": (_D, _D, _I, _I), "glutWireCylinder": (_D, _D, _I, _I),
    "glutSolidTorus": (_D, _D, _I, _I), "glutWireTorus": (_D, _D, _I, _I),
    "glutSolidCube": (_D,), "glutWireCube": (_D,),
    "glutSolidSierpinskiSponge": (_I, None, _D), "glutWireSierpinskiSponge": (_I, None, _D),
    **{f"glut{style}{part}": (_D,) for style in ("Solid", "Wire")
       for part in ("Teapot", "Teacup", "Teaspoon")},
    **{f"glut{style}{shape}": () for style in ("Solid", "Wire")
       for shape in ("Tetrahedron", "Octahedron", "Icosahedron", "Dodecahedron",
                     "RhombicDodecahedron")},
})

__all__ = [name for name in globals() if name.startswith(("glutSolid", "glutWire"))]
