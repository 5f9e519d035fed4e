"""Evaluator calls: glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh and glGetMap,
with PyOpenGL's signatures and Mesa 22.3's checks (main/eval.c, main/draw.c, vbo_exec_eval.c).
softrender.GL re-exports them.

PyOpenGL's glMap1f(target, u1, u2, points) and glMap2f(target, u1, u2, v1, v2, points) take the
control points as one array and derive the orders and strides from its shape ((order, stride)
and (uorder, vorder, vstride)); `map1` and `map2` are the C forms behind them, with explicit
strides over a flat array. glGetMap*v(target, query, v) fill the array `v` given, as PyOpenGL's
(it returns None).

An evaluated vertex enters the batch through the vertex sink, as glVertex does, with the
evaluated colour, normal and texture coordinate as its attributes; the current values are left as
they were (vbo saves and restores its vertex template around each glEvalCoord), and the first
evaluated attribute of a glBegin/glEnd grows the vertex format where glColor would. glEvalMesh
evaluates its whole grid at once (softrender/evaluators.py) and draws the primitives Mesa's
_mesa_EvalMesh issues: per row of the grid a GL_TRIANGLE_STRIP (FILL), GL_LINE_STRIPs along
each row then each column (LINE), or one GL_POINTS; the grid steps by float addition, as Mesa's
loop does.
"""
from __future__ import annotations

import ctypes
import functools

import numpy as np

import softrender as _softrender

from . import arguments as _arguments
from . import constants as C
from . import evaluators as _eval
from . import pixel_path
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE
from .gl_base import _as_float, _ctx, _error, _outside
from .pipeline import draw as _draw
from .pipeline.assemble import Primitives
from .state.evaluators import COMPONENTS, MAP1_TARGETS, MAP2_TARGETS, MAX_EVAL_ORDER, Map1, Map2, grid1, grid2
from .state.texture import texgen_needs_normals

f32 = np.float32
_MESH1_MODES = {C.GL_POINT: C.GL_POINTS, C.GL_LINE: C.GL_LINE_STRIP}
_MESH2_MODES = (C.GL_POINT, C.GL_LINE, C.GL_FILL)


# ---------------------------------------------------------------------------------------------
# glMap1 / glMap2

def _with_conversion(func, convert):
    """`func` called on `convert(args)`; a display list keeps the converted arguments (and so a
    copy of the control points as they were at compilation) and calls `func` on them."""
    @functools.wraps(func)
    def converting(*args):
        return func(*convert(args))
    converting.convert_arguments, converting.unconverted = convert, func
    return converting


def _control_array(points, ctype) -> np.ndarray:
    """The control points as PyOpenGL's array handler sees them: an array of `ctype`, with its
    shape (PyOpenGL reads the orders and strides off it)."""
    if isinstance(points, (str, bytes)):
        raise TypeError("Cannot calculate dimensions for a String data-type")
    if points is None:
        return np.empty(0, dtype=ctype.dtype)
    if _softrender.ERROR_ON_COPY:
        _arguments.refuse_copy(points, ctype, False)
    try:
        if isinstance(points, ctypes.Array):
            points = np.ctypeslib.as_array(points)
        return np.asarray(points, dtype=ctype.dtype)
    except (TypeError, ValueError):
        raise TypeError("incompatible types: the control points are not a regular array of numbers") from None


def _map1_arguments(ctype):
    def convert(args):
        target, u1, u2, points = _exactly(args, 4, "glMap1")
        array = _control_array(points, ctype)
        order, stride = array.shape[0], array.shape[1]      # IndexError for fewer than 2 axes, as PyOpenGL
        return (_arguments.convert(target, _arguments.GLenum, 1), _arguments.convert(u1, ctype, 2),
                _arguments.convert(u2, ctype, 3), stride, order, array.reshape(-1).copy())
    return convert


def _map2_arguments(ctype):
    def convert(args):
        target, u1, u2, v1, v2, points = _exactly(args, 6, "glMap2")
        array = _control_array(points, ctype)
        uorder, vorder, vstride = array.shape               # ValueError unless 3 axes, as PyOpenGL
        return (_arguments.convert(target, _arguments.GLenum, 1), _arguments.convert(u1, ctype, 2),
                _arguments.convert(u2, ctype, 3), vstride * vorder, uorder,
                _arguments.convert(v1, ctype, 6), _arguments.convert(v2, ctype, 7), vstride, vorder,
                array.reshape(-1).copy())
    return convert


def _exactly(args, count: int, name: str):
    if len(args) != count:
        raise TypeError(f"{name}() takes {count} positional arguments but {len(args)} were given")
    return args


def _gathered(points: np.ndarray, indices: np.ndarray) -> np.ndarray:
    """points[indices] as float32 (as Mesa converts doubles), zeros past the end of `points`."""
    flat = np.zeros(max(int(indices.max()) + 1, len(points)), dtype=points.dtype)
    flat[:len(points)] = points
    with np.errstate(over="ignore", invalid="ignore"):
        return flat[indices].astype(np.float32)


def map1(target, u1, u2, stride, order, points):
    """glMap1f/glMap1d's C form: `order` control points `stride` values apart in the flat
    array `points` (float32 or float64)."""
    ctx = _ctx()
    args = (target, u1, u2, stride, order)
    if _outside(ctx, glMap1f, args):
        return
    u1, u2 = _as_float(u1), _as_float(u2)
    components = COMPONENTS.get(target, 0)
    code = (GL_INVALID_VALUE if u1 == u2 or not 1 <= order <= MAX_EVAL_ORDER else
            GL_INVALID_ENUM if not components else
            GL_INVALID_VALUE if stride < components else
            GL_INVALID_OPERATION if ctx.state.textures.active != 0 else
            GL_INVALID_ENUM if target not in MAP1_TARGETS else None)
    if code:
        return _error(ctx, code, glMap1f, args)
    indices = np.arange(order)[:, None] * stride + np.arange(components)
    ctx.state.eval_maps[target] = Map1(u1, u2, _gathered(np.asarray(points), indices))


def map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points):
    """glMap2f/glMap2d's C form: control point (i, j) at i * ustride + j * vstride of `points`."""
    ctx = _ctx()
    args = (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder)
    if _outside(ctx, glMap2f, args):
        return
    u1, u2, v1, v2 = (_as_float(value) for value in (u1, u2, v1, v2))
    components = COMPONENTS.get(target, 0)
    code = (GL_INVALID_VALUE if u1 == u2 or v1 == v2 or not 1 <= uorder <= MAX_EVAL_ORDER
            or not 1 <= vorder <= MAX_EVAL_ORDER else
            GL_INVALID_ENUM if not components else
            GL_INVALID_VALUE if ustride < components or vstride < components else
            GL_INVALID_OPERATION if ctx.state.textures.active != 0 else
            GL_INVALID_ENUM if target not in MAP2_TARGETS else None)
    if code:
        return _error(ctx, code, glMap2f, args)
    indices = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
               + np.arange(components))
    ctx.state.eval_maps[target] = Map2(u1, u2, v1, v2, _gathered(np.asarray(points), indices))


glMap1f = _with_conversion(map1, _map1_arguments(_arguments.GLfloat))
glMap1d = _with_conversion(map1, _map1_arguments(_arguments.GLdouble))
glMap2f = _with_conversion(map2, _map2_arguments(_arguments.GLfloat))
glMap2d = _with_conversion(map2, _map2_arguments(_arguments.GLdouble))
for _name in ("glMap1f", "glMap1d", "glMap2f", "glMap2d"):
    globals()[_name].__name__ = globals()[_name].__qualname__ = _name


# ---------------------------------------------------------------------------------------------
# glGetMap

def _lround(values) -> np.ndarray:
    """Mesa's glGetMapiv: lroundf (halves away from zero) to a long, kept to its low 32 bits
    (1e10 -> 1410065408); NaN, infinities and values past a long give LONG_MIN, whose low bits
    are 0."""
    values = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        rounded = np.sign(values) * np.floor(np.abs(values) + 0.5)
        fits = np.isfinite(rounded) & (np.abs(rounded) < 2.0 ** 63)
        return np.where(fits, rounded, 0.0).astype(np.int64).astype(np.int32)


def _write(v, values: np.ndarray, dtype, position: int = 3):
    """Fill the output array `v` as the C call fills the memory PyOpenGL passes for it: a numpy
    or ctypes array of the call's type is written; a list or tuple is converted into a temporary
    (PyOpenGL's), which nothing reads back; an array of another type is PyOpenGL's CopyError."""
    if isinstance(v, np.ndarray):
        if v.dtype != dtype:
            raise _arguments.ArgumentError(
                f"argument {position}: CopyError: ('Array of type %r passed, required array of type %r', "
                f"'{v.dtype.char}', '{np.dtype(dtype).char}')")
        flat = v.reshape(-1)
    elif isinstance(v, ctypes.Array):
        flat = np.ctypeslib.as_array(v).reshape(-1)
        if flat.dtype != dtype:
            raise _arguments.ArgumentError(f"argument {position}: TypeError: wrong type")
    else:
        if _softrender.ERROR_ON_COPY and isinstance(v, (list, tuple)):
            _arguments.refuse_copy(v, _arguments.GLfloat, False)
        return
    count = min(len(flat), len(values))
    flat[:count] = values[:count]


def _get_map(func, dtype, convert):
    def get(target, query, v):
        ctx = _ctx()
        if _outside(ctx, func, (target, query)):
            return None
        map_ = ctx.state.eval_maps.get(target)
        if map_ is None or query not in (C.GL_COEFF, C.GL_ORDER, C.GL_DOMAIN):
            return _error(ctx, GL_INVALID_ENUM, func, (target, query))
        if query == C.GL_COEFF:
            values = map_.points.reshape(-1)
        elif query == C.GL_ORDER:
            values = np.array(map_.orders, dtype=np.float64)
        else:
            values = np.array(map_.domain, dtype=np.float32)
        _write(v, convert(values, query), dtype)
        return None
    return get


def _as_ints(values, query):
    return values.astype(np.int32) if query == C.GL_ORDER else _lround(values)


def glGetMapdv(target, query, v):
    return _get_mapdv(target, query, v)


def glGetMapfv(target, query, v):
    return _get_mapfv(target, query, v)


def glGetMapiv(target, query, v):
    return _get_mapiv(target, query, v)


_get_mapdv = _get_map(glGetMapdv, np.float64, lambda values, _: values.astype(np.float64))
_get_mapfv = _get_map(glGetMapfv, np.float32, lambda values, _: values.astype(np.float32))
_get_mapiv = _get_map(glGetMapiv, np.int32, _as_ints)


# ---------------------------------------------------------------------------------------------
# grids

def glMapGrid1f(un, u1, u2):
    ctx = _ctx()
    if _outside(ctx, glMapGrid1f, (un, u1, u2)):
        return
    if un < 1:
        return _error(ctx, GL_INVALID_VALUE, glMapGrid1f, (un, u1, u2))
    ctx.state.evaluators.grid1_domain = (_as_float(u1), _as_float(u2))
    ctx.state.evaluators.grid1_segments = (int(un),)


def glMapGrid2f(un, u1, u2, vn, v1, v2):
    ctx = _ctx()
    args = (un, u1, u2, vn, v1, v2)
    if _outside(ctx, glMapGrid2f, args):
        return
    if un < 1 or vn < 1:
        return _error(ctx, GL_INVALID_VALUE, glMapGrid2f, args)
    ctx.state.evaluators.grid2_domain = tuple(_as_float(value) for value in (u1, u2, v1, v2))
    ctx.state.evaluators.grid2_segments = (int(un), int(vn))


glMapGrid1d, glMapGrid2d = glMapGrid1f, glMapGrid2f


# ---------------------------------------------------------------------------------------------
# evaluating one point: glEvalCoord, glEvalPoint

def _emit(ctx, values: dict):
    """One evaluated vertex into the batch, with its evaluated attributes; the current values
    come back afterwards. Without an enabled vertex map (or outside glBegin/glEnd) no vertex."""
    position = values.get("position")
    if position is None or ctx.begin_mode is None:
        return
    state = ctx.state
    saved_color, saved_normal = state.color, state.normal
    saved_texcoord = state.textures.units[0].current_texcoord
    if "color" in values:
        if ctx.per_vertex_colors_from is None:
            ctx.per_vertex_colors_from = ctx.batch_count()
            ctx.publish_attribute_targets()
        state.color = tuple(values["color"][0].tolist())
    if "normal" in values:
        if ctx.per_vertex_normals_from is None:
            ctx.per_vertex_normals_from = ctx.batch_count()
            ctx.publish_attribute_targets()
        state.normal = tuple(values["normal"][0].tolist())
    if "texcoord" in values:
        ctx.set_texcoord(0, tuple(values["texcoord"][0].tolist()))
    try:
        ctx.vertex(*position[0].tolist())
    finally:
        state.color, state.normal = saved_color, saved_normal
        if "texcoord" in values:
            ctx.set_texcoord(0, saved_texcoord)


def glEvalCoord1f(u):
    ctx = _ctx()
    _emit(ctx, _eval.evaluate1(ctx.state, np.array([u], dtype=np.float32)))


def glEvalCoord2f(u, v):
    ctx = _ctx()
    _emit(ctx, _eval.evaluate2(ctx.state, np.array([u], dtype=np.float32), np.array([v], dtype=np.float32)))


glEvalCoord1d, glEvalCoord2d = glEvalCoord1f, glEvalCoord2f


def glEvalCoord1fv(u):
    glEvalCoord1f(*_arguments.vector(u, _arguments.GLfloat, 1))


def glEvalCoord1dv(u):
    glEvalCoord1f(*_arguments.vector(u, _arguments.GLdouble, 1))


def glEvalCoord2fv(u):
    glEvalCoord2f(*_arguments.vector(u, _arguments.GLfloat, 2))


def glEvalCoord2dv(u):
    glEvalCoord2f(*_arguments.vector(u, _arguments.GLdouble, 2))


def glEvalPoint1(i):
    """Mesa's vbo_exec_EvalPoint1: u = i * du + u1, in float."""
    ctx = _ctx()
    u1, du = grid1(ctx.state)
    with np.errstate(over="ignore", invalid="ignore"):
        glEvalCoord1f(f32(i) * du + u1)


def glEvalPoint2(i, j):
    ctx = _ctx()
    u1, du, v1, dv = grid2(ctx.state)
    with np.errstate(over="ignore", invalid="ignore"):
        glEvalCoord2f(f32(i) * du + u1, f32(j) * dv + v1)


# ---------------------------------------------------------------------------------------------
# meshes: the whole grid evaluated at once, drawn as Mesa's glBegin/glEnd blocks

def _draw_mesh(ctx, values: dict, order: np.ndarray, blocks):
    """Draw the evaluated grid `values` (attribute -> per grid point) in emission order `order`
    (indices into the grid) as the primitives `blocks`, (mode, first, count) each. The grid goes
    through the vertex stages once, each point transformed and lit once however many strips
    share it; the primitives index it through `order`."""
    state = ctx.state
    prims = Primitives()
    for mode, first, count in blocks:
        prims.add(mode, first, count)
    prims.through(order)
    positions = values["position"]
    n = len(positions)
    if "color" in values:
        colors, constant_colors = values["color"], 0
    else:
        colors, constant_colors = np.broadcast_to(np.asarray(state.color, dtype=np.float32), (n, 4)), n
    normals = None
    if state.lighting or texgen_needs_normals(state):
        normals = (values["normal"] if "normal" in values else
                   np.broadcast_to(np.asarray(state.normal, dtype=np.float32), (n, 3)))
    texcoords = {0: values["texcoord"]} if "texcoord" in values else {}
    # glBegin/glEnd blocks take the current edge flag (array draws do not)
    edge_flags = None if state.current.edge_flag[0] else np.zeros(n, dtype=bool)
    state.light.begin(state.color, True)
    pixel_path.flush_bitmaps(ctx)
    _draw.run(ctx, positions, colors, normals, prims, constant_colors=constant_colors,
              edge_flags=edge_flags, texcoords=texcoords)
    state.light.flush_vertices(state.color)


def _grid_values(start, step, first: int, last: int) -> np.ndarray:
    """The grid parameters of indices first..last: start + first * step, then stepping by +step."""
    with np.errstate(over="ignore", invalid="ignore"):
        return _eval.accumulated(f32(start) + f32(first) * step, step, last - first + 1)


def glEvalMesh1(mode, i1, i2):
    ctx = _ctx()
    if _outside(ctx, glEvalMesh1, (mode, i1, i2)):
        return
    if mode not in _MESH1_MODES:
        return _error(ctx, GL_INVALID_ENUM, glEvalMesh1, (mode, i1, i2))
    if C.GL_MAP1_VERTEX_3 not in ctx.state.enabled and C.GL_MAP1_VERTEX_4 not in ctx.state.enabled:
        return
    u1, du = grid1(ctx.state)
    u = _grid_values(u1, du, i1, i2)
    if not len(u):
        return
    values = _eval.evaluate1(ctx.state, u)
    _draw_mesh(ctx, values, np.arange(len(u)), [(_MESH1_MODES[mode], 0, len(u))])


def glEvalMesh2(mode, i1, i2, j1, j2):
    ctx = _ctx()
    args = (mode, i1, i2, j1, j2)
    if _outside(ctx, glEvalMesh2, args):
        return
    if mode not in _MESH2_MODES:
        return _error(ctx, GL_INVALID_ENUM, glEvalMesh2, args)
    if C.GL_MAP2_VERTEX_3 not in ctx.state.enabled and C.GL_MAP2_VERTEX_4 not in ctx.state.enabled:
        return
    u1, du, v1, dv = grid2(ctx.state)
    u = _grid_values(u1, du, i1, i2)
    # a FILL mesh's last row of strips reaches v + dv past j2 - 1, which is the next grid value
    v = _grid_values(v1, dv, j1, j2)
    nu, nv = len(u), len(v)
    if not nu or not nv or (mode == C.GL_FILL and nv < 2):
        return
    grid_u, grid_v = np.tile(u, nv), np.repeat(v, nu)          # point (i, j) at j * nu + i
    values = _eval.evaluate2(ctx.state, grid_u, grid_v)
    index = np.arange(nu * nv).reshape(nv, nu)
    if mode == C.GL_POINT:
        order, blocks = index.reshape(-1), [(C.GL_POINTS, 0, nu * nv)]
    elif mode == C.GL_LINE:
        order = np.concatenate([index.reshape(-1), index.T.reshape(-1)])
        blocks = ([(C.GL_LINE_STRIP, j * nu, nu) for j in range(nv)]
                  + [(C.GL_LINE_STRIP, nu * nv + i * nv, nv) for i in range(nu)])
    else:
        strips = np.stack([index[:-1], index[1:]], axis=2)        # (row, i, (v, v + dv))
        order = strips.reshape(-1)
        blocks = [(C.GL_TRIANGLE_STRIP, row * 2 * nu, 2 * nu) for row in range(nv - 1)]
    _draw_mesh(ctx, values, order, blocks)


_A = _arguments
_arguments.apply_signatures(globals(), {
    "glMapGrid1f": (_A.GLint, _A.GLfloat, _A.GLfloat), "glMapGrid1d": (_A.GLint, _A.GLdouble, _A.GLdouble),
    "glMapGrid2f": (_A.GLint, _A.GLfloat, _A.GLfloat, _A.GLint, _A.GLfloat, _A.GLfloat),
    "glMapGrid2d": (_A.GLint, _A.GLdouble, _A.GLdouble, _A.GLint, _A.GLdouble, _A.GLdouble),
    "glEvalCoord1f": (_A.GLfloat,), "glEvalCoord1d": (_A.GLdouble,),
    "glEvalCoord2f": (_A.GLfloat, _A.GLfloat), "glEvalCoord2d": (_A.GLdouble, _A.GLdouble),
    "glEvalPoint1": (_A.GLint,), "glEvalPoint2": (_A.GLint, _A.GLint),
    "glEvalMesh1": (_A.GLenum, _A.GLint, _A.GLint),
    "glEvalMesh2": (_A.GLenum, _A.GLint, _A.GLint, _A.GLint, _A.GLint),
    "glGetMapdv": (_A.GLenum, _A.GLenum, None), "glGetMapfv": (_A.GLenum, _A.GLenum, None),
    "glGetMapiv": (_A.GLenum, _A.GLenum, None),
})
__all__ = [name for name in globals() if name.startswith("gl")]
