"""GLU quadrics as libGLU 9.0.2 draws them (its quad.c): gluSphere, gluCylinder, gluDisk and
gluPartialDisk issue the same glBegin/glNormal3f/glTexCoord2f/glVertex3f/glEnd calls, with the
same values, in the same order.

Each shape is built in numpy as a list of primitives, in libGLU's arithmetic: its caches are
GLfloat, angles are rounded to float and their sine and cosine taken in double (libm's sincos),
products of two floats are float products, and a double times a float is rounded once. The
primitives are then issued call by call, as libGLU's C code calls GL (errors stay pending for
glGetError: PyOpenGL checks none of libGLU's calls), so display lists and every other mode
see libGLU's own calls.

libGLU reads a few caches it never filled (GLU_FLAT normals with GLU_POINT, the side lines of
a GLU_FLAT GLU_SILHOUETTE cylinder or sphere, a sphere's south-pole smooth normal when stacks >
slices): stack garbage there, the smooth normals here.
"""
import math
from typing import NamedTuple

import numpy as np

import softrender as _softrender

from . import GL
from . import arguments
from . import constants as C

_CACHE_SIZE = 240          # libGLU's caches: slices (and a sphere's stacks) are clamped below it
_PI = 3.14159265358979323846
f32 = np.float32


class GLUQuadric:
    """A quadric's drawing state, as gluNewQuadric makes it. PyOpenGL hands out a pointer to the
    structure; `contents` is the structure itself, and every quadric call takes either."""

    def __init__(self):
        self.normals = C.GLU_SMOOTH
        self.texture_coords = False
        self.orientation = C.GLU_OUTSIDE
        self.draw_style = C.GLU_FILL
        self.error_callback = None

    @property
    def contents(self):
        return self

    def error(self, code: int):
        if self.error_callback is not None:
            self.error_callback(code)


GLUquadric = GLUQuadric


def _quadric(value) -> GLUQuadric:
    if not isinstance(value, GLUQuadric):
        raise arguments.wrong_type(1)
    return value


# -- the quadric's state -------------------------------------------------------------------------

def gluNewQuadric():
    return GLUQuadric()


def gluDeleteQuadric(quad):
    _quadric(quad)


def gluQuadricCallback(quad, which=C.GLU_ERROR, function=None):
    """GLU_ERROR's callback, called with the error code (GLU_INVALID_ENUM, GLU_INVALID_VALUE);
    None removes it. PyOpenGL knows no other `which` (ValueError, before libGLU sees it)."""
    quad = _quadric(quad)
    if which != C.GLU_ERROR:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    quad.error_callback = function
    return function


def _enum_setter(attribute, allowed):
    def setter(quad, value):
        quad = _quadric(quad)
        value = arguments.convert(value, arguments.GLenum, 2)
        if value not in allowed:
            quad.error(C.GLU_INVALID_ENUM)
            return
        setattr(quad, attribute, value)
    return setter


gluQuadricNormals = _enum_setter("normals", (C.GLU_SMOOTH, C.GLU_FLAT, C.GLU_NONE))
gluQuadricOrientation = _enum_setter("orientation", (C.GLU_OUTSIDE, C.GLU_INSIDE))
gluQuadricDrawStyle = _enum_setter("draw_style", (C.GLU_POINT, C.GLU_LINE, C.GLU_FILL, C.GLU_SILHOUETTE))
gluQuadricNormals.__name__, gluQuadricOrientation.__name__, gluQuadricDrawStyle.__name__ = (
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricDrawStyle")


def gluQuadricTexture(quad, texture):
    _quadric(quad).texture_coords = bool(arguments.convert(texture, arguments.GLboolean, 2))


# -- primitives and how they reach GL ------------------------------------------------------------

class Primitive(NamedTuple):
    """One glBegin/glEnd: (n, 3) float32 vertices; normals (n, 3) with `normal_set` (n,) telling
    before which vertices glNormal3f is called (None: every one), or None for no call inside;
    (n, 2) texture coordinates, or None; a normal set before glBegin, or None."""
    mode: int
    vertices: np.ndarray
    normals: np.ndarray | None = None
    normal_set: np.ndarray | None = None
    texcoords: np.ndarray | None = None
    normal_before: tuple | None = None


def _issue(primitives, normal_first=None):
    """The primitives' calls (after a glNormal3f of `normal_first`, if given), unchecked as
    libGLU's C calls are. (Appending each untextured primitive to the batch as one block
    instead measured no faster: a 32 x 32 sphere's generation costs as much as its calls.)"""
    checking = _softrender.ERROR_CHECKING
    _softrender.ERROR_CHECKING = False
    try:
        if normal_first is not None:
            GL.glNormal3f(*normal_first)
        for prim in primitives:
            _issue_calls(prim)
    finally:
        _softrender.ERROR_CHECKING = checking


def _issue_calls(prim: Primitive):
    glNormal3f, glTexCoord2f, glVertex3f = GL.glNormal3f, GL.glTexCoord2f, GL.glVertex3f
    if prim.normal_before is not None:
        glNormal3f(*prim.normal_before)
    GL.glBegin(prim.mode)
    vertices = prim.vertices.tolist()
    n = len(vertices)
    normals = prim.normals.tolist() if prim.normals is not None else None
    normal_set = prim.normal_set.tolist() if prim.normal_set is not None else [True] * n
    texcoords = prim.texcoords.tolist() if prim.texcoords is not None else None
    for k in range(n):
        if normals is not None and normal_set[k]:
            glNormal3f(*normals[k])
        if texcoords is not None:
            glTexCoord2f(*texcoords[k])
        glVertex3f(*vertices[k])
    GL.glEnd()


# -- libGLU's arithmetic -------------------------------------------------------------------------

def _sincos(angles):
    """sin and cos in double of float angles (libm's sincos of the float promoted): NaN of an
    infinite angle, as libm gives (math.sin raises there)."""
    with np.errstate(over="ignore"):
        values = [float(a) for a in np.asarray(angles, dtype=np.float32)]
    return (np.array([_libm(math.sin, a) for a in values], dtype=np.float64),
            np.array([_libm(math.cos, a) for a in values], dtype=np.float64))


def _libm(function, angle: float) -> float:
    return function(angle) if math.isfinite(angle) else math.nan


def _fraction(k, n):
    """(float) k / n: a float division."""
    return f32(np.asarray(k, dtype=np.float32) / f32(n))


def _one_minus_fraction(k, n):
    return f32(f32(1) - _fraction(k, n))


def _radius(start, delta, k, n):
    """start - delta * ((float) k / n): the float product, subtracted from the double start."""
    return f32(float(start) - (f32(delta) * _fraction(k, n)).astype(np.float64))


def _times(a, b):
    """A float times a float: a float."""
    return (np.asarray(a, dtype=np.float32) * np.asarray(b, dtype=np.float32)).astype(np.float32)


def _stack3(x, y, z):
    """(..., 3) float32 of three broadcast float32 components."""
    out = np.empty(np.broadcast_shapes(np.shape(x), np.shape(y), np.shape(z)) + (3,), np.float32)
    out[..., 0], out[..., 1], out[..., 2] = x, y, z
    return out


def _strip_pairs(first, second):
    """Interleave (..., k, c) arrays as first[0], second[0], first[1], ... along axis -2."""
    return np.stack([first, second], axis=-2).reshape(*first.shape[:-2], -1, first.shape[-1])


def _args(values, ctypes_):
    return arguments.convert_all(values, ctypes_)


# -- gluCylinder ---------------------------------------------------------------------------------

def gluCylinder(quad, base, top, height, slices, stacks):
    quad = _quadric(quad)
    base, top, height, slices, stacks = _args(
        (base, top, height, slices, stacks),
        (arguments.GLdouble,) * 3 + (arguments.GLint,) * 2)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        quad.error(C.GLU_INVALID_VALUE)
        return
    delta = f32(base - top)
    length = f32(math.sqrt(float(delta * delta) + height * height))
    if length == 0.0:
        quad.error(C.GLU_INVALID_VALUE)
        return
    _issue(_cylinder(quad, base, delta, height, slices, stacks, length))


def _cylinder(quad, base, delta, height, slices, stacks, length):
    outside = quad.orientation == C.GLU_OUTSIDE
    z_normal = f32(delta / length)
    ratio = f32(height / float(length))
    ratio = ratio if outside else -ratio
    i = np.arange(slices + 1)
    sin, cos = _sincos((2 * _PI * i[:-1]) / slices)
    sin_cache = np.append(f32(sin), f32(sin[0]))
    cos_cache = np.append(f32(cos), f32(cos[0]))
    sin2 = f32(float(ratio) * sin)
    cos2 = f32(float(ratio) * cos)
    sin2, cos2 = np.append(sin2, sin2[0]), np.append(cos2, cos2[0])
    sin3, cos3 = _sincos((2 * _PI * (i[:-1] - 0.5)) / slices)
    sin3, cos3 = f32(float(ratio) * sin3), f32(float(ratio) * cos3)
    sin3, cos3 = np.append(sin3, sin3[0]), np.append(cos3, cos3[0])
    smooth = _stack3(sin2, cos2, z_normal)              # (slices + 1, 3)
    flat = _stack3(sin3, cos3, z_normal)
    normals = {C.GLU_SMOOTH: smooth, C.GLU_FLAT: flat}.get(quad.normals)
    texture = quad.texture_coords
    j = np.arange(stacks + 1)
    z = f32(j * height / stacks)
    radius = _radius(base, delta, j, stacks)
    tex_s = _one_minus_fraction(i, slices)
    tex_t = _fraction(j, stacks)

    def ring(jj):
        """Vertices (slices + 1, 3) and texture coordinates of stack line jj."""
        verts = _stack3(_times(radius[jj], sin_cache), _times(radius[jj], cos_cache), z[jj])
        return verts, _stack3(tex_s, tex_t[jj], 0)[:, :2]

    style = quad.draw_style
    prims = []
    if style == C.GLU_FILL:
        pair_set = np.tile([True, False], slices + 1)
        for jj in range(stacks):
            low, low_tex = ring(jj)
            high, high_tex = ring(jj + 1)
            if not outside:
                low, high, low_tex, high_tex = high, low, high_tex, low_tex
            prims.append(Primitive(
                C.GL_QUAD_STRIP, _strip_pairs(low, high),
                None if normals is None else np.repeat(normals, 2, axis=0), pair_set,
                _strip_pairs(low_tex, high_tex) if texture else None))
        return prims
    if style == C.GLU_POINT:
        verts = _stack3(_times(radius[None, :], sin_cache[:slices, None]),
                        _times(radius[None, :], cos_cache[:slices, None]), z[None, :]).reshape(-1, 3)
        tex = _stack3(tex_s[:slices, None], tex_t[None, :], 0)[..., :2].reshape(-1, 2)
        first = np.zeros((slices, stacks + 1), dtype=bool)
        first[:, 0] = True
        prims.append(Primitive(
            C.GL_POINTS, verts,
            None if normals is None else np.repeat(smooth[:slices], stacks + 1, axis=0),
            first.reshape(-1), tex if texture else None))
        return prims
    lines = list(range(1, stacks)) if style == C.GLU_LINE else []
    lines += list(range(0, stacks + 1, stacks))
    for jj in lines:
        verts, tex = ring(jj)
        prims.append(Primitive(C.GL_LINE_STRIP, verts, normals, None, tex if texture else None))
    for ii in range(slices):
        verts = _stack3(_times(radius, sin_cache[ii]), _times(radius, cos_cache[ii]), z)
        prims.append(Primitive(
            C.GL_LINE_STRIP, verts, None, None,
            _stack3(tex_s[ii], tex_t, 0)[:, :2] if texture else None,
            None if normals is None else (float(sin2[ii]), float(cos2[ii]), 0.0)))
    return prims


# -- gluDisk, gluPartialDisk ---------------------------------------------------------------------

def gluDisk(quad, inner, outer, slices, loops):
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    quad = _quadric(quad)
    inner, outer, slices, loops, start, sweep = _args(
        (inner, outer, slices, loops, start, sweep),
        (arguments.GLdouble,) * 2 + (arguments.GLint,) * 2 + (arguments.GLdouble,) * 2)
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        quad.error(C.GLU_INVALID_VALUE)
        return
    if sweep < -360.0:
        sweep = 360.0              # (libGLU's: a sweep below -360 becomes a full positive turn)
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    normal = None           # set before any drawing, whatever the style
    if quad.normals in (C.GLU_FLAT, C.GLU_SMOOTH):
        normal = (0.0, 0.0, 1.0) if quad.orientation == C.GLU_OUTSIDE else (0.0, 0.0, -1.0)
    _issue(_disk(quad, inner, outer, slices, loops, start, sweep), normal)


def _disk(quad, inner, outer, slices, loops, start, sweep):
    outside = quad.orientation == C.GLU_OUTSIDE
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = f32(outer - inner)
    offset = float(f32(start / 180.0 * _PI))
    i = np.arange(slices + 1)
    sin, cos = _sincos(((_PI * sweep) / 180.0) * i / slices + offset)
    sin_cache, cos_cache = f32(sin), f32(cos)
    if full:
        sin_cache[slices], cos_cache[slices] = sin_cache[0], cos_cache[0]
    texture = quad.texture_coords
    j = np.arange(loops + 1)
    radius = _radius(outer, delta, j, loops)
    tex_radius = f32(radius.astype(np.float64) / outer / 2)

    def around(r, tr, order=slice(None)):
        """A loop of radius r (float32) at every slice angle, in `order`."""
        verts = _stack3(_times(r, sin_cache), _times(r, cos_cache), 0)[order]
        tex = _stack3(_half_plus(_times(tr, sin_cache)), _half_plus(_times(tr, cos_cache)), 0)
        return verts, tex[order, :2]

    def along(ii, js=slice(None)):
        """The radial line at slice ii over loops js."""
        verts = _stack3(_times(radius[js], sin_cache[ii]), _times(radius[js], cos_cache[ii]), 0)
        tex = _stack3(_half_plus(_times(tex_radius[js], sin_cache[ii])),
                      _half_plus(_times(tex_radius[js], cos_cache[ii])), 0)[:, :2]
        return verts, tex

    prims = []

    def add(mode, verts, tex):
        prims.append(Primitive(mode, verts, None, None, tex if texture else None))

    style = quad.draw_style
    if style == C.GLU_FILL:
        finish = loops
        if inner == 0.0:
            finish = loops - 1
            order = slice(None, None, -1) if outside else slice(None)
            rim, rim_tex = around(radius[loops - 1], tex_radius[loops - 1], order)
            add(C.GL_TRIANGLE_FAN, np.vstack([np.zeros((1, 3), np.float32), rim]),
                np.vstack([np.full((1, 2), 0.5, np.float32), rim_tex]))
        for jj in range(finish):
            low, low_tex = around(radius[jj], tex_radius[jj])
            high, high_tex = around(radius[jj + 1], tex_radius[jj + 1])
            if not outside:
                low, high, low_tex, high_tex = high, low, high_tex, low_tex
            add(C.GL_QUAD_STRIP, _strip_pairs(low, high), _strip_pairs(low_tex, high_tex))
    elif style == C.GLU_POINT:
        parts = [along(ii) for ii in range(slices2)]
        add(C.GL_POINTS, np.vstack([v for v, _ in parts]), np.vstack([t for _, t in parts]))
    elif style == C.GLU_LINE:
        if inner == outer:
            verts = _stack3(f32(inner * sin_cache.astype(np.float64)),
                            f32(inner * cos_cache.astype(np.float64)), 0)
            tex = _stack3(_half_plus(sin_cache / f32(2)), _half_plus(cos_cache / f32(2)), 0)[:, :2]
            add(C.GL_LINE_STRIP, verts, tex)
        else:
            for jj in range(loops + 1):
                add(C.GL_LINE_STRIP, *around(radius[jj], tex_radius[jj]))
            for ii in range(slices2):
                add(C.GL_LINE_STRIP, *along(ii))
    elif style == C.GLU_SILHOUETTE:
        if sweep < 360.0:
            for ii in (0, slices):
                add(C.GL_LINE_STRIP, *along(ii))
        for jj in (0, loops):
            add(C.GL_LINE_STRIP, *around(radius[jj], tex_radius[jj]))
            if inner == outer:
                break
    return prims


def _half_plus(values):
    """value + 0.5 in double, rounded to float (libGLU's texture coordinates about the centre)."""
    return f32(np.asarray(values, dtype=np.float32).astype(np.float64) + 0.5)


# -- gluSphere -----------------------------------------------------------------------------------

def gluSphere(quad, radius, slices, stacks):
    quad = _quadric(quad)
    radius, slices, stacks = _args((radius, slices, stacks),
                                   (arguments.GLdouble, arguments.GLint, arguments.GLint))
    if slices >= _CACHE_SIZE:
        slices = _CACHE_SIZE - 1
    if stacks >= _CACHE_SIZE:
        stacks = _CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        quad.error(C.GLU_INVALID_VALUE)
        return
    _issue(_sphere(quad, radius, slices, stacks))


def _sphere(quad, radius, slices, stacks):
    outside = quad.orientation == C.GLU_OUTSIDE
    sign = f32(1) if outside else f32(-1)
    i = np.arange(slices + 1)
    j = np.arange(stacks + 1)
    sin, cos = _sincos((2 * _PI * i[:-1]) / slices)
    sin1a, cos1a = np.append(f32(sin), f32(sin[0])), np.append(f32(cos), f32(cos[0]))
    sin2a, cos2a = sin1a, cos1a
    sin, cos = _sincos((_PI * j) / stacks)
    sin2b, cos2b = sign * f32(sin), sign * f32(cos)
    sin1b, cos1b = f32(radius * sin), f32(radius * cos)
    sin1b[0] = sin1b[stacks] = 0          # "make sure it comes to a point"
    sin, cos = _sincos((2 * _PI * (i[:-1] - 0.5)) / slices)
    sin3a, cos3a = np.append(f32(sin), f32(sin[0])), np.append(f32(cos), f32(cos[0]))
    sin, cos = _sincos((_PI * (j - 0.5)) / stacks)
    sin3b, cos3b = sign * f32(sin), sign * f32(cos)
    normals, texture, style = quad.normals, quad.texture_coords, quad.draw_style
    tex_s = _one_minus_fraction(i, slices)
    tex_t = _one_minus_fraction(j, stacks)

    def ring_normals(sa, ca, s, c):
        return _stack3(_times(sa, s), _times(ca, s), c)

    def ring(jj):
        verts = _stack3(_times(sin1b[jj], sin1a), _times(sin1b[jj], cos1a), cos1b[jj])
        return verts, _stack3(tex_s, tex_t[jj], 0)[:, :2]

    prims = []
    if style == C.GLU_FILL:
        start, finish = 0, stacks
        if not texture:
            start, finish = 1, stacks - 1
            prims += _sphere_caps(quad, radius, slices, stacks, sin1a, cos1a, sin1b, cos1b,
                                  sin2a, cos2a, sin2b, cos2b, sin3a, cos3a, sin3b, cos3b)
        # every stack line's vertices, texture coordinates and normals at once: (stacks + 1, slices + 1, .)
        rings = _stack3(_times(sin1b[:, None], sin1a), _times(sin1b[:, None], cos1a), cos1b[:, None])
        ring_tex = _stack3(tex_s, tex_t[:, None], 0)[..., :2]
        smooth = ring_normals(sin2a, cos2a, sin2b[:, None], cos2b[:, None])
        flat = ring_normals(sin3a, cos3a, sin3b[:, None], cos3b[:, None])
        for jj in range(start, finish):
            # outside: the upper vertex (stack jj + 1) first in each pair; inside: the lower
            a, b = (jj + 1, jj) if outside else (jj, jj + 1)
            verts = _strip_pairs(rings[a], rings[b])
            tex = _strip_pairs(ring_tex[a], ring_tex[b]) if texture else None
            if normals == C.GLU_NONE:
                prims.append(Primitive(C.GL_QUAD_STRIP, verts, None, None, tex))
            elif normals == C.GLU_FLAT:       # one normal per pair, before its second vertex
                prims.append(Primitive(C.GL_QUAD_STRIP, verts, np.repeat(flat[jj + 1], 2, axis=0),
                                       np.tile([False, True], slices + 1), tex))
            else:
                prims.append(Primitive(C.GL_QUAD_STRIP, verts, _strip_pairs(smooth[a], smooth[b]),
                                       None, tex))
        return prims
    smooth_or_flat = normals in (C.GLU_FLAT, C.GLU_SMOOTH)
    if style == C.GLU_POINT:
        verts = _stack3(_times(sin1b[:, None], sin1a[None, :slices]),
                        _times(sin1b[:, None], cos1a[None, :slices]), cos1b[:, None]).reshape(-1, 3)
        norms = _stack3(_times(sin2a[None, :slices], sin2b[:, None]),
                        _times(cos2a[None, :slices], sin2b[:, None]), cos2b[:, None]).reshape(-1, 3)
        tex = _stack3(tex_s[None, :slices], tex_t[:, None], 0)[..., :2].reshape(-1, 2)
        prims.append(Primitive(C.GL_POINTS, verts, norms if smooth_or_flat else None, None,
                               tex if texture else None))
        return prims
    for jj in range(1, stacks):
        verts, tex = ring(jj)
        sa, ca = (sin3a, cos3a) if normals == C.GLU_FLAT else (sin2a, cos2a)
        prims.append(Primitive(C.GL_LINE_STRIP, verts,
                               ring_normals(sa, ca, sin2b[jj], cos2b[jj]) if smooth_or_flat else None,
                               None, tex if texture else None))
    sb, cb = (sin3b, cos3b) if normals == C.GLU_FLAT else (sin2b, cos2b)
    for ii in range(slices):
        verts = _stack3(_times(sin1a[ii], sin1b), _times(cos1a[ii], sin1b), cos1b)
        norms = _stack3(_times(sin2a[ii], sb), _times(cos2a[ii], sb), cb)
        prims.append(Primitive(C.GL_LINE_STRIP, verts, norms if smooth_or_flat else None, None,
                               _stack3(tex_s[ii], tex_t, 0)[:, :2] if texture else None))
    return prims


def _sphere_caps(quad, radius, slices, stacks, sin1a, cos1a, sin1b, cos1b,
                 sin2a, cos2a, sin2b, cos2b, sin3a, cos3a, sin3b, cos3b):
    """The untextured sphere's two triangle fans about the poles."""
    outside = quad.orientation == C.GLU_OUTSIDE
    normals = quad.normals
    prims = []
    for pole, ring_j in ((1, 1), (-1, stacks - 1)):
        north = pole == 1
        ring_r, z = sin1b[ring_j], cos1b[ring_j]
        before = None
        if normals == C.GLU_FLAT:
            s3, c3 = (sin3b[1], cos3b[1]) if north else (sin3b[stacks], cos3b[stacks])
        elif normals == C.GLU_SMOOTH:
            s3, c3 = sin2b[ring_j], cos2b[ring_j]
            pole_j = 0 if north else stacks
            # libGLU indexes the slice cache with the stack count here (garbage past slices)
            k = pole_j if pole_j <= slices else 0
            before = (float(_times(sin2a[k], sin2b[pole_j])), float(_times(cos2a[k], sin2b[pole_j])),
                      float(cos2b[pole_j]))
        reverse = outside == north            # the north fan runs backwards outside, the south inside
        order = np.arange(slices, -1, -1) if reverse else np.arange(slices + 1)
        rim = _stack3(_times(ring_r, sin1a[order]), _times(ring_r, cos1a[order]), z)
        verts = np.vstack([np.array([[0.0, 0.0, pole * radius]], dtype=np.float32), rim])
        norms = normal_set = None
        if normals == C.GLU_SMOOTH:
            norms = _stack3(_times(sin2a[order], s3), _times(cos2a[order], s3), c3)
        elif normals == C.GLU_FLAT:
            if reverse:        # (i + 1) for i = slices..0, none at i == slices
                shifted = np.minimum(order + 1, slices)
                norms = _stack3(_times(sin3a[shifted], s3), _times(cos3a[shifted], s3), c3)
                normal_set = order != slices
            else:
                norms = _stack3(_times(sin3a[order], s3), _times(cos3a[order], s3), c3)
        if norms is not None:
            norms = np.vstack([np.zeros((1, 3), np.float32), norms])
            normal_set = np.concatenate([[False], np.ones(slices + 1, bool) if normal_set is None
                                         else normal_set])
        prims.append(Primitive(C.GL_TRIANGLE_FAN, verts, norms, normal_set, None, before))
    return prims


__all__ = [name for name in globals() if name.startswith(("glu", "GLU"))]
