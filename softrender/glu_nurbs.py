"""GLU NURBS as libGLU 9.0.2's libnurbs draws them.

A NURBS curve or surface is cut into Bezier segments at its distinct knots (knot insertion, here
by blossoming each span); each segment is loaded with glMap1f/glMap2f and drawn through GL's
evaluators, exactly as libGLU's renderer does:

- sampling: the step sizes come from the segment's control points in the sampling space (the
  current modelview x projection scaled to pixels, read at gluBeginSurface/gluBeginCurve while
  GLU_AUTO_LOAD_MATRIX is on), by libGLU's formulas for PATH_LENGTH, PARAMETRIC_ERROR,
  DOMAIN_DISTANCE and the object-space methods, in float as libGLU computes them;
- curves: glMapGrid1f and glEvalMesh1(GL_LINE) per segment;
- surfaces: each Bezier patch is a rectangle of the domain whose sides are sampled at the patch's
  side rates; libGLU's slicer fills it with triangle fans along the sides (glEvalCoord2f) and a
  glMapGrid2d/glEvalMesh2 grid inside (triangulateRectGen), or with fans and a quad strip when
  the grid would be empty (triangulateRectAux); GLU_OUTLINE_PATCH draws the sides as line strips,
  GLU_OUTLINE_POLYGON the same triangles with glPolygonMode GL_LINE;
- GLU_NURBS_TESSELLATOR hands the same primitives to the callbacks instead, patches in libGLU's
  order (its list is built by prepending), each vertex evaluated here.

Trimmed surfaces: libGLU splits the trim loops at the patch and sampling lines and triangulates
each monotone piece (its slicer and nurbtess). softrender draws the patches no trim loop crosses as
untrimmed ones (libGLU's bins for them are their rectangles), cuts the others at libGLU's
irregular s values and grids each piece as its slicer does, drawing the same glMapGrid2d and
glEvalMesh2 blocks inside; the boundary cells, which libGLU fills with fans (sampleMonoPoly, not
ported), are filled with sub-cells kept by their centres (the trimmed scene's reason in
conformance/scenes/nurbs.py gives the measured difference).

Errors are reported as libGLU reports them: GLU_NURBS_ERRORn through the GLU_ERROR callback
(nothing without one); PyOpenGL's own argument checks (order, knot count, decreasing knots) raise
GLError before that while softrender.ERROR_CHECKING is on.
"""
from __future__ import annotations

import functools
import math

import numpy as np

from . import GL
from . import arguments
from . import constants as C
from .errors import GLError

F = np.float32
MAXORDER = 24

GLU_NURBS_ERROR1 = 100251

# Map types: (rational, ncoords), as GLUnurbs' constructor defines them; trim curves as libGLU's
# maplist (N_P2D, N_P2DR are what GLU_MAP1_TRIM_2/3 become).
_MAPS = {
    C.GL_MAP2_NORMAL: (0, 3), C.GL_MAP1_NORMAL: (0, 3),
    C.GL_MAP2_TEXTURE_COORD_1: (0, 1), C.GL_MAP1_TEXTURE_COORD_1: (0, 1),
    C.GL_MAP2_TEXTURE_COORD_2: (0, 2), C.GL_MAP1_TEXTURE_COORD_2: (0, 2),
    C.GL_MAP2_TEXTURE_COORD_3: (0, 3), C.GL_MAP1_TEXTURE_COORD_3: (0, 3),
    C.GL_MAP2_TEXTURE_COORD_4: (1, 4), C.GL_MAP1_TEXTURE_COORD_4: (1, 4),
    C.GL_MAP2_VERTEX_4: (1, 4), C.GL_MAP1_VERTEX_4: (1, 4),
    C.GL_MAP2_VERTEX_3: (0, 3), C.GL_MAP1_VERTEX_3: (0, 3),
    C.GL_MAP2_COLOR_4: (0, 4), C.GL_MAP1_COLOR_4: (0, 4),
    C.GL_MAP2_INDEX: (0, 1), C.GL_MAP1_INDEX: (0, 1),
}
_TRIM_2, _TRIM_3 = 100210, 100211           # GLU_MAP1_TRIM_2, GLU_MAP1_TRIM_3
_TRIM_MAPS = {_TRIM_2: (0, 2), _TRIM_3: (1, 3)}
_VERTEX_MAPS = (C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4, C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4)

# libGLU's internal sampling method values (nurbsconsts.h) for each GLU_SAMPLING_METHOD.
_PATH, _PARAM, _DOMAIN, _OBJ_PARAM, _OBJ_PATH = 6.0, 5.0, 2.0, 8.0, 9.0
_METHODS = {C.GLU_PATH_LENGTH: _PATH, C.GLU_PARAMETRIC_ERROR: _PARAM, C.GLU_DOMAIN_DISTANCE: _DOMAIN,
            C.GLU_OBJECT_PARAMETRIC_ERROR: _OBJ_PARAM, C.GLU_OBJECT_PATH_LENGTH: _OBJ_PATH}
_DISPLAY_MODES = (C.GLU_FILL, C.GLU_OUTLINE_POLYGON, C.GLU_OUTLINE_PATCH)


class GLUnurbs:
    """One NURBS object: its properties, callbacks and the surface or curve being described."""

    def __init__(self):
        self.sampling_method = _PATH
        self.pixel_tolerance = F(50.0)
        self.error_tolerance = F(0.5)
        self.s_steps = F(100.0)
        self.t_steps = F(100.0)
        self.domain_distance = False         # libGLU's optimised untrimmed case, once chosen
        self.u_rate = F(100.0)               # its grid lines per unit of u and v (GLU_U/V_STEP)
        self.v_rate = F(100.0)
        self.culling = False
        self.display = C.GLU_FILL
        self.auto_load = True
        self.tessellator = False
        self.callbacks = {}
        self.user_data = None
        identity = np.eye(4, dtype=F)
        self.sampling_matrix = identity.copy()
        self.culling_matrix = identity.copy()
        self.surface = None                  # the surface or curve being described
        self.curve = None
        self.trim = None

    def post_error(self, code):
        callback = self.callbacks.get(C.GLU_NURBS_ERROR)
        if callback is not None:
            callback(code)

    def nurbs_error(self, number):
        self.post_error(GLU_NURBS_ERROR1 + number - 1)


# -- the object and its properties ------------------------------------------------------------------

def gluNewNurbsRenderer():
    return GLUnurbs()


gluNewNurbsTessellatorEXT = gluNewNurbsRenderer


def gluDeleteNurbsRenderer(nurb):
    if nurb.trim is not None:
        nurb.nurbs_error(12)
    nurb.surface = nurb.curve = nurb.trim = None


gluDeleteNurbsTessellatorEXT = gluDeleteNurbsRenderer


def gluNurbsProperty(nurb, property, value):
    value = F(value)
    if property == C.GLU_AUTO_LOAD_MATRIX:
        nurb.auto_load = bool(value != 0)
    elif property == C.GLU_CULLING:
        nurb.culling = bool(value != 0)
    elif property == C.GLU_SAMPLING_METHOD:
        method = _METHODS.get(float(value)) if float(value).is_integer() else None
        if method is None:
            nurb.post_error(C.GLU_INVALID_VALUE)
            return
        if method == _DOMAIN:
            nurb.domain_distance = True
        if method in (_OBJ_PARAM, _OBJ_PATH):
            nurb.auto_load = False
            nurb.sampling_matrix = np.eye(4, dtype=F)
        nurb.sampling_method = method
    elif property == C.GLU_SAMPLING_TOLERANCE:
        nurb.pixel_tolerance = value
    elif property == C.GLU_PARAMETRIC_TOLERANCE:
        nurb.error_tolerance = value
    elif property == C.GLU_DISPLAY_MODE:
        if float(value) not in [float(m) for m in _DISPLAY_MODES]:
            nurb.post_error(C.GLU_INVALID_VALUE)
            return
        nurb.display = int(value)
    elif property in (C.GLU_U_STEP, C.GLU_V_STEP):
        steps = F(0.0) if value < 0 else value
        if property == C.GLU_U_STEP:
            nurb.s_steps = steps
        else:
            nurb.t_steps = steps
        setattr(nurb, "u_rate" if property == C.GLU_U_STEP else "v_rate", value)
    elif property == C.GLU_NURBS_MODE:
        if value == C.GLU_NURBS_RENDERER:
            nurb.tessellator = False
        elif value == C.GLU_NURBS_TESSELLATOR:
            nurb.tessellator = True
        else:
            nurb.post_error(C.GLU_INVALID_ENUM)
    else:
        nurb.post_error(C.GLU_INVALID_ENUM)


def _property_value(nurb, property):
    if property == C.GLU_AUTO_LOAD_MATRIX:
        return float(nurb.auto_load)
    if property == C.GLU_CULLING:
        return float(nurb.culling)
    if property == C.GLU_SAMPLING_METHOD:
        return float({v: k for k, v in _METHODS.items()}[nurb.sampling_method])
    if property == C.GLU_SAMPLING_TOLERANCE:
        return float(nurb.pixel_tolerance)
    if property == C.GLU_PARAMETRIC_TOLERANCE:
        return float(nurb.error_tolerance)
    if property == C.GLU_U_STEP:
        return float(nurb.s_steps)
    if property == C.GLU_V_STEP:
        return float(nurb.t_steps)
    if property == C.GLU_DISPLAY_MODE:
        return float(nurb.display)
    if property == C.GLU_NURBS_MODE:
        return float(C.GLU_NURBS_TESSELLATOR if nurb.tessellator else C.GLU_NURBS_RENDERER)
    return None


def gluGetNurbsProperty(nurb, property, data=None):
    """libGLU writes the value into `data` (PyOpenGL passes an array); also returned here. An
    unknown property is GLU_INVALID_ENUM through the error callback, `data` untouched."""
    value = _property_value(nurb, property)
    if value is None:
        nurb.post_error(C.GLU_INVALID_ENUM)
        return None
    if data is not None:
        np.asarray(data).reshape(-1)[0] = value
    return value


def _sampling_from(vmat, viewport):
    """loadSamplingMatrix: the combined matrix's x and y columns scaled to pixels, z zeroed."""
    smat = vmat.copy()
    smat[:, 0] = vmat[:, 0] * F(0.5 * float(viewport[2]))
    smat[:, 1] = vmat[:, 1] * F(0.5 * float(viewport[3]))
    smat[:, 2] = 0
    return smat


def _multiply(left, right):
    """multmatrix4d in float, each row a left-to-right sum, as libGLU's transform4d."""
    out = np.zeros((4, 4), dtype=F)
    for i in range(4):
        for j in range(4):
            out[i, j] = ((left[i, 0] * right[0, j] + left[i, 1] * right[1, j]) + left[i, 2] * right[2, j]) \
                + left[i, 3] * right[3, j]
    return out


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    vmat = _multiply(np.asarray(model, dtype=F).reshape(4, 4), np.asarray(perspective, dtype=F).reshape(4, 4))
    nurb.culling_matrix = vmat
    nurb.sampling_matrix = _sampling_from(vmat, [int(v) for v in np.asarray(view).reshape(-1)[:4]])


def _load_gl_matrices(nurb):
    """bgnrender with GLU_AUTO_LOAD_MATRIX: the current modelview x projection and viewport."""
    with _gl_calls():
        model = np.asarray(GL.glGetFloatv(C.GL_MODELVIEW_MATRIX), dtype=F).reshape(4, 4)
        proj = np.asarray(GL.glGetFloatv(C.GL_PROJECTION_MATRIX), dtype=F).reshape(4, 4)
        viewport = [int(v) for v in np.asarray(GL.glGetIntegerv(C.GL_VIEWPORT)).reshape(-1)]
    vmat = _multiply(model, proj)
    nurb.culling_matrix = vmat
    nurb.sampling_matrix = _sampling_from(vmat, viewport)


def gluNurbsCallback(nurb, which, function):
    """PyOpenGL refuses a `which` it has no callback type for (ValueError) before libGLU could
    report GLU_INVALID_ENUM."""
    if which != C.GLU_NURBS_ERROR and which not in _TESS_CALLBACKS:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is None:
        nurb.callbacks.pop(which, None)
    else:
        nurb.callbacks[which] = function


def gluNurbsCallbackData(nurb, userData):
    nurb.user_data = userData


gluNurbsCallbackDataEXT = gluNurbsCallbackData

_TESS_CALLBACKS = (C.GLU_NURBS_BEGIN, C.GLU_NURBS_VERTEX, C.GLU_NURBS_NORMAL, C.GLU_NURBS_COLOR,
                   C.GLU_NURBS_TEXTURE_COORD, C.GLU_NURBS_END, C.GLU_NURBS_BEGIN_DATA,
                   C.GLU_NURBS_VERTEX_DATA, C.GLU_NURBS_NORMAL_DATA, C.GLU_NURBS_COLOR_DATA,
                   C.GLU_NURBS_TEXTURE_COORD_DATA, C.GLU_NURBS_END_DATA)


# -- PyOpenGL's argument forms and checks ---------------------------------------------------------

def _pyopengl_error(message):
    return GLError(C.GLU_INVALID_VALUE, result=message)


def _checked(order, knot_count, knots, name):
    """PyOpenGL's checkOrder and checkKnots, made while ERROR_CHECKING is on."""
    import softrender
    if not softrender.ERROR_CHECKING:
        return
    if order < 1:
        raise _pyopengl_error(f"{name} should be 1 or more, is {order}")
    if order > 8:
        raise _pyopengl_error(f"{name} should be 8 or less, is {order}")
    if knot_count < 2 * order:
        raise _pyopengl_error(f"Knotcount must be at least 2x {name} is {knot_count} should be at least {2 * order}")
    for before, after in zip(knots[:-1], knots[1:]):
        if after < before:
            raise _pyopengl_error(f"knots of {name} has decreasing knot {after} after {before}")


def _float_array(data, dims, what):
    array = np.asarray(data, dtype=F)
    if array.ndim != dims:
        raise _pyopengl_error(f"Need a {dims}-dimensional control array" if what else "bad array")
    return array


def _knot_error(knots, order):
    """Knotvector::validate: 1 bad order, 2 too few knots, 3 empty range, 4 decreasing knots,
    5 multiplicity above the order."""
    count = len(knots)
    if order < 1 or order > MAXORDER:
        return 1
    if count < 2 * order:
        return 2
    last = count - 1
    if abs(float(knots[last - (order - 1)]) - float(knots[order - 1])) < 1e-5:
        return 3
    if any(knots[i] > knots[i + 1] for i in range(last)):
        return 4
    multiplicity = 1
    for k in range(last, 0, -1):
        if knots[k] - knots[k - 1] < F(1e-5):
            multiplicity += 1
            continue
        if multiplicity > order:
            return 5
        multiplicity = 1
    return 5 if multiplicity > order else 0


def gluNurbsCurve(nurb, knots, control, type):
    knots = np.asarray(knots, dtype=F).reshape(-1)
    control = _float_array(control, 2, "control")
    order = len(knots) - control.shape[0]
    _checked(order, len(knots), knots, "order of NURBS curve")
    _nurbs_curve(nurb, knots, control, order, type)


def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    s_knots = np.asarray(sKnots, dtype=F).reshape(-1)
    t_knots = np.asarray(tKnots, dtype=F).reshape(-1)
    control = _float_array(control, 3, "control")
    s_order = len(s_knots) - control.shape[0]
    t_order = len(t_knots) - control.shape[1]
    _checked(s_order, len(s_knots), s_knots, "sOrder of NURBS surface")
    _checked(t_order, len(t_knots), t_knots, "tOrder of NURBS surface")
    _nurbs_surface(nurb, s_knots, t_knots, control, s_order, t_order, type)


def gluPwlCurve(nurb, data, type):
    if type == _TRIM_2:
        divisor = 2
    elif type == _TRIM_3:
        divisor = 3
    else:
        raise ValueError(f"Unrecognised type constant: {type}")
    data = np.asarray(data, dtype=F).reshape(-1)
    points = data[:len(data) // divisor * divisor].reshape(-1, divisor)
    _pwl_curve(nurb, points, type)


# -- begin/end: libGLU's NurbsTessellator state machine --------------------------------------------

class _Surface:
    def __init__(self):
        self.quilts = []          # Bezier quilts, in the order given
        self.trims = []           # loops: lists of curves (("pwl", points) or ("nurbs", quilt))
        self.valid = True


class _Curve:
    def __init__(self):
        self.kind = None          # "pwl" or "nurbs"
        self.pieces = []


def gluBeginSurface(nurb):
    if nurb.surface is not None:
        nurb.nurbs_error(27)
        gluEndSurface(nurb)
    nurb.surface = _Surface()
    if nurb.auto_load:
        _load_gl_matrices(nurb)


def gluEndSurface(nurb):
    if nurb.trim is not None:
        nurb.nurbs_error(12)
        gluEndTrim(nurb)
    surface = nurb.surface
    if surface is None:
        nurb.nurbs_error(13)
        return
    nurb.surface = None
    if not surface.valid or not surface.quilts:
        return
    try:
        _draw_surface(nurb, surface)
    except _NurbsAbort as abort:
        nurb.nurbs_error(abort.number)


def gluBeginTrim(nurb):
    if nurb.surface is None:
        nurb.nurbs_error(15)
        gluBeginSurface(nurb)
    if nurb.trim is not None:
        nurb.nurbs_error(16)
        gluEndTrim(nurb)
    nurb.trim = []


def gluEndTrim(nurb):
    if nurb.trim is None:
        nurb.nurbs_error(17)
        return
    loop, nurb.trim = nurb.trim, None
    if not loop:
        nurb.nurbs_error(18)
        nurb.surface.valid = False
    nurb.surface.trims.append(loop)


def gluBeginCurve(nurb):
    if nurb.curve is not None:
        nurb.nurbs_error(6)
        gluEndCurve(nurb)
    nurb.curve = _Curve()
    nurb.curve_valid = True
    if nurb.trim is None and nurb.auto_load:
        _load_gl_matrices(nurb)


def gluEndCurve(nurb):
    curve = nurb.curve
    if curve is None:
        nurb.nurbs_error(7)
        return
    nurb.curve = None
    if nurb.trim is not None:
        if curve.pieces:
            nurb.trim.append(curve)
        return
    if not nurb.curve_valid:
        return
    if curve.kind != "nurbs":                 # a pwl curve, or none, outside a trim
        nurb.nurbs_error(9)
        return
    try:
        _draw_curve(nurb, curve.pieces)
    except _NurbsAbort as abort:
        nurb.nurbs_error(abort.number)


def _invalidate(nurb):
    if nurb.surface is not None:
        nurb.surface.valid = False
    nurb.curve_valid = False


def _add_curve_piece(nurb, kind, piece):
    """do_nurbscurve / do_pwlcurve: a piece joins the open curve (one of its own kind)."""
    implicit = nurb.curve is None
    if implicit:
        gluBeginCurve(nurb)
    curve = nurb.curve
    if curve.kind is None:
        curve.kind = kind
    elif curve.kind != kind:
        nurb.nurbs_error(24 if kind == "nurbs" else 21)
        _invalidate(nurb)
        return
    curve.pieces.append(piece)
    if implicit:
        gluEndCurve(nurb)


def _nurbs_curve(nurb, knots, control, order, type):
    maps = _TRIM_MAPS if type in _TRIM_MAPS else _MAPS
    if type not in _MAPS and type not in _TRIM_MAPS:
        nurb.nurbs_error(35)
        _invalidate(nurb)
        return
    error = _knot_error(knots, order)
    if error:
        nurb.nurbs_error(error)
        return
    rational, ncoords = maps[type]
    points = _points(control, ncoords)
    _add_curve_piece(nurb, "nurbs", _Quilt(type, rational, ncoords, [_bezier_1d(knots, order, points)]))


def _pwl_curve(nurb, points, type):
    if nurb.trim is None:
        nurb.nurbs_error(19)
        return
    if len(points) < 0:
        nurb.nurbs_error(33)
        return
    if type == _TRIM_3:
        points = points[:, :2] / points[:, 2:3]
    _add_curve_piece(nurb, "pwl", points.astype(F))


def _nurbs_surface(nurb, s_knots, t_knots, control, s_order, t_order, type):
    if type not in _MAPS or type in _TRIM_MAPS:
        nurb.nurbs_error(35)
        _invalidate(nurb)
        return
    for knots, order in ((s_knots, s_order), (t_knots, t_order)):
        error = _knot_error(knots, order)
        if error:
            nurb.nurbs_error(error)
            return
    rational, ncoords = _MAPS[type]
    points = _points(control, ncoords)
    implicit = nurb.surface is None
    if implicit:
        gluBeginSurface(nurb)
    nurb.surface.quilts.append(_Quilt(type, rational, ncoords, _bezier_2d(s_knots, t_knots, s_order, t_order, points)))
    if implicit:
        gluEndSurface(nurb)


def _points(control, ncoords):
    """The first ncoords of each control point (libGLU reads ncoords floats at each stride)."""
    if control.shape[-1] < ncoords:
        raise _pyopengl_error(f"control points have {control.shape[-1]} coordinates, the map needs {ncoords}")
    return control[..., :ncoords].astype(np.float64)


class _NurbsAbort(Exception):
    """libGLU's mylongjmp out of a surface or curve: the error number it reports."""

    def __init__(self, number):
        super().__init__(number)
        self.number = number


# -- knot insertion: NURBS to Bezier (libGLU's Knotspec, in its float arithmetic) ---------------

def _identical(x, y):
    return float(F(F(x) - F(y))) < 1e-5


class _KnotSpec:
    """Knotspec::preselect, breakpoints, knots and factors for one direction: the breakpoints
    (value, multiplicity, deficiency), the input points used and the insertion factors."""

    def __init__(self, knots, order):
        knots = [F(k) for k in knots]
        end = len(knots)
        klast = end - order
        kval = knots[klast]
        while klast != end and _identical(knots[klast], kval):
            klast += 1
        kfirst = order - 1
        kval = knots[kfirst]
        while kfirst != end and _identical(knots[kfirst], kval):
            kfirst += 1
        k = kfirst - 1
        while k >= 0 and _identical(kval, knots[k]):
            k -= 1
        breaks = [[kval, kfirst - (k + 1), 0]]          # value, multi, def
        for kright in range(kfirst, klast):
            if _identical(knots[kright], breaks[-1][0]):
                breaks[-1][1] += 1
            else:
                breaks[-1][2] = order - breaks[-1][1]
                breaks.append([knots[kright], 1, 0])
        breaks[-1][2] = order - breaks[-1][1]
        outk = knots[kfirst - order:klast + breaks[-1][2]]
        self.factors = self._factors(outk, order, breaks)
        self.order = order
        self.breaks = breaks
        self.preoffset = kfirst - order
        self.prewidth = len(outk) - order
        self.postwidth = (len(breaks) - 1) * order
        self.postoffset = breaks[0][2] - 1 if breaks[0][2] > 1 else 0

    @staticmethod
    def _factors(outk, order, breaks):
        factors = []
        mid = (len(outk) - 1) - order + breaks[-1][1]
        for value, multi, deficiency in reversed(breaks):
            mid -= multi
            d = deficiency - 1
            if d <= 0:
                continue
            kf = (mid - d) + (order - 1)
            for kl in range(kf + d, kf, -1):
                kt, kh = kl, mid
                while kt != kf:
                    factors.append(F(F(value - outk[kh]) / F(outk[kt] - outk[kh])))
                    kh -= 1
                    kt -= 1
                outk[kl] = value
        return factors

    def insert(self, points):
        """Knotspec::insert along axis 0 of `points` (the spec's input points): every Bezier
        control point, (postoffset + postwidth, ...)."""
        size = max(self.prewidth, self.postwidth + self.postoffset)
        p = [None] * size
        for i in range(self.prewidth):
            p[i] = points[i].astype(F)
        factors = iter(self.factors)

        def blend(p1, p2):
            f = next(factors)
            p[p1] = (f * p[p1] + F(1.0 - float(f)) * p[p2]).astype(F)

        src = self.prewidth - 1
        dst = self.postwidth + self.postoffset - 1
        pend = src - self.breaks[-1][2]
        while src != pend:
            p1, p2 = src, src - 1
            while p2 != pend:
                blend(p1, p2)
                p1, p2 = p2, p2 - 1
            pend += 1
        for value, multi, deficiency in reversed(self.breaks[:-1]):
            for _ in range(multi):
                p[dst] = p[src].copy()
                dst -= 1
                src -= 1
            pend = src - deficiency
            while src != pend:
                p[dst] = p[src].copy()
                p1, p2 = src, src - 1
                while p2 != pend:
                    blend(p1, p2)
                    p1, p2 = p2, p2 - 1
                pend += 1
                dst -= 1
        return np.array(p[:self.postwidth + self.postoffset])

    def segments(self, converted):
        """The Bezier segments of converted points: (segments, order, ...)."""
        body = converted[self.postoffset:self.postoffset + self.postwidth]
        return body.reshape((len(self.breaks) - 1, self.order) + body.shape[1:])

    def direction(self):
        return _Direction(self.order, np.array([b[0] for b in self.breaks], dtype=F))


def _bezier_1d(knots, order, points):
    spec = _KnotSpec(knots, order)
    used = points[spec.preoffset:spec.preoffset + spec.prewidth]
    return spec.direction(), list(spec.segments(spec.insert(used)))


def _bezier_2d(s_knots, t_knots, s_order, t_order, points):
    """Splinespec::transform: along s for every t row of the points used, then along t for every
    s row of the result: patches [si][ti] -> (s_order, t_order, k)."""
    s_spec, t_spec = _KnotSpec(s_knots, s_order), _KnotSpec(t_knots, t_order)
    used = points[s_spec.preoffset:s_spec.preoffset + s_spec.prewidth,
                  t_spec.preoffset:t_spec.preoffset + t_spec.prewidth].astype(F)
    along_s = s_spec.insert(used)
    rows = along_s[s_spec.postoffset:s_spec.postoffset + s_spec.postwidth]
    along_t = np.swapaxes(t_spec.insert(np.swapaxes(rows, 0, 1)), 0, 1)   # (s points, t points, k)
    s_segments = len(s_spec.breaks) - 1
    t_segments = len(t_spec.breaks) - 1
    body = along_t[:, t_spec.postoffset:t_spec.postoffset + t_spec.postwidth]
    grid = body.reshape(s_segments, s_order, t_segments, t_order, -1)
    patches = [[grid[si, :, ti] for ti in range(t_segments)] for si in range(s_segments)]
    return (s_spec.direction(), t_spec.direction()), patches


class _Direction:
    def __init__(self, order, breaks):
        self.order = order
        self.breaks = breaks


class _Quilt:
    """A converted curve or surface: its map type and Bezier segments (libGLU's Quilt)."""

    def __init__(self, type, rational, ncoords, converted):
        self.type = type
        self.rational = rational
        self.ncoords = ncoords
        if len(converted) == 1:                      # a curve: [(direction, segments)]
            self.dirs, self.segments = (converted[0][0],), converted[0][1]
        else:
            self.dirs, self.segments = converted

    @property
    def hcoords(self):
        return self.ncoords + (0 if self.rational else 1)

    @property
    def inhcoords(self):
        return self.ncoords - (1 if self.rational else 0)

    def segment_at(self, pta, ptb):
        """Quilt::select: the segment whose range holds [pta, ptb], per direction."""
        index = []
        for d, direction in enumerate(self.dirs):
            breaks = direction.breaks
            for j in range(len(breaks) - 2, -1, -1):
                if breaks[j] <= pta[d] and ptb[d] <= breaks[j + 1]:
                    break
            index.append(j)
        return index


# -- sampling: libGLU's step sizes ------------------------------------------------------------------

def _is_vertex_sampled(nurb, quilt):
    return quilt.type in _VERTEX_MAPS and nurb.sampling_method in (_PATH, _PARAM, _OBJ_PARAM, _OBJ_PATH)


def _transform(nurb, quilt, points, matrix=None):
    """xformSampling (xformCulling with the culling matrix): control points (..., ncoords) to
    homogeneous sampling (culling) space, in float."""
    m = nurb.sampling_matrix if matrix is None else matrix
    pts = points.astype(F)
    out = np.zeros(pts.shape[:-1] + (4,), dtype=F)
    inh = quilt.inhcoords
    for c in range(4):
        if quilt.rational:
            acc = pts[..., 0] * m[0, c]
            for r in range(1, quilt.hcoords):
                acc = acc + pts[..., r] * m[r, c]
        else:
            acc = pts[..., 0] * m[0, c]
            for r in range(1, inh):
                acc = acc + pts[..., r] * m[r, c]
            acc = acc + m[inh, c]
        out[..., c] = acc
    return out


def _culled(nurb, quilt, points):
    """Mapdesc::cullCheck's trivial reject, for the vertex maps while GLU_CULLING is on: every
    control point outside one plane of the culling space (-w <= x, y, z <= w; w == 0 counts as
    inside all). Each point's bits say which planes it is inside."""
    if not nurb.culling or quilt.type not in _VERTEX_MAPS:
        return False
    cpts = _transform(nurb, quilt, points, nurb.culling_matrix).reshape(-1, 4)
    inh = quilt.inhcoords
    w = cpts[:, inh:inh + 1]
    coords = cpts[:, :inh]
    sign = np.where(w > 0, F(1), F(-1))
    inside = np.concatenate([coords * sign <= w * sign, coords * sign >= -w * sign], axis=1)
    inside[w[:, 0] == 0] = True
    return not inside.any(axis=0).all()


def _project(spts, inh):
    """Mapdesc::project: divide by w; None when w changes sign (the points cross infinity)."""
    w = spts[..., inh]
    s = np.sign(w.reshape(-1)[0])
    if np.any(np.sign(w) != s):
        return None
    return spts[..., :inh] / w[..., None]


def _diff(a, axis, times):
    for _ in range(times):
        a = np.diff(a, axis=axis).astype(F)
    return a


def _partial_velocity(tmp, sp, tp, srange, trange, side):
    """calcPartialVelocity for a patch: the largest (s^sp t^tp)-partial and, for side 0 or 1, the
    largest on the first and last column (row) of the difference net."""
    d = _diff(_diff(tmp, 0, sp), 1, tp)
    mag = np.zeros(d.shape[:2], dtype=F)
    for k in range(d.shape[2]):
        mag = (mag + d[..., k] * d[..., k]).astype(F)
    fac = F(1.0)
    invs, invt = F(1.0 / float(srange)), F(1.0 / float(trange))
    for s in range(tmp.shape[0] - 1, tmp.shape[0] - 1 - sp, -1):
        fac = F(fac * F(F(s) * invs))
    for t in range(tmp.shape[1] - 1, tmp.shape[1] - 1 - tp, -1):
        fac = F(fac * F(F(t) * invt))
    dist = None
    if side == 0:
        dist = (F(fac * np.sqrt(F(mag[:, 0].max()))), F(fac * np.sqrt(F(mag[:, -1].max()))))
    elif side == 1:
        dist = (F(fac * np.sqrt(F(mag[0, :].max()))), F(fac * np.sqrt(F(mag[-1, :].max()))))
    return F(fac * np.sqrt(F(mag.max()))), dist


def _curve_velocity(tmp, partial, range_):
    d = _diff(tmp, 0, partial)
    mag = np.zeros(d.shape[0], dtype=F)
    for k in range(d.shape[1]):
        mag = (mag + d[:, k] * d[:, k]).astype(F)
    fac = F(1.0)
    inv = F(1.0 / float(range_))
    for t in range(tmp.shape[0] - 1, tmp.shape[0] - 1 - partial, -1):
        fac = F(fac * F(F(t) * inv))
    return F(fac * np.sqrt(F(mag.max())))


class _Spec:
    """One direction of a patch: its range and step sizes (libGLU's Patchspec)."""

    def __init__(self, low, high):
        self.range = (F(low), F(high), F(F(high) - F(low)))
        self.single_step()
        self.min_step = F(0)
        self.subdivide = False

    def single_step(self):
        self.step = self.side0 = self.side1 = F(abs(self.range[2]))

    def step_for(self, samples):
        step = self.range[2] / samples if samples >= 1.0 else self.range[2]
        self.step = self.side0 = self.side1 = self.min_step = F(abs(step))


def _f(x):
    return F(x)


def _patch_steps(nurb, quilt, patch, specs):
    """Patch::getstepsize for one quilt's Bezier patch over the specs' ranges."""
    s, t = _Spec(*specs[0].range[:2]), _Spec(*specs[1].range[:2])
    method = nurb.sampling_method if quilt.type in _VERTEX_MAPS else 0.0
    maxs, maxt = nurb.s_steps, nurb.t_steps
    if method == _DOMAIN:
        s.step_for(maxs * s.range[2])
        t.step_for(maxt * t.range[2])
        return s, t
    if method not in (_PATH, _PARAM, _OBJ_PARAM, _OBJ_PATH):
        return s, t
    tmp = _project(_transform(nurb, quilt, patch), quilt.inhcoords)
    if tmp is None:
        s.step_for(maxs)
        t.step_for(maxt)
        return s, t
    t1 = nurb.pixel_tolerance
    s.min_step = F(s.range[2] / maxs) if maxs > 0 else F(0)
    t.min_step = F(t.range[2] / maxt) if maxt > 0 else F(0)
    sr, tr = s.range[2], t.range[2]
    if method in (_PARAM, _OBJ_PARAM):
        _parametric_steps(nurb.error_tolerance, tmp, s, t)
    else:
        ms, msv = _partial_velocity(tmp, 1, 0, sr, tr, 0)
        mt, mtv = _partial_velocity(tmp, 0, 1, sr, tr, 1)
        if ms != 0 and mt != 0:
            ds, dt = _f(float(t1) / (2.0 * float(ms))), _f(float(t1) / (2.0 * float(mt)))
            s.step = ds if ds < sr else sr
            t.step = dt if dt < tr else tr
            s.side0 = _f(t1 / msv[0]) if msv[0] * sr > t1 else sr
            s.side1 = _f(t1 / msv[1]) if msv[1] * sr > t1 else sr
            t.side0 = _f(t1 / mtv[0]) if mtv[0] * tr > t1 else tr
            t.side1 = _f(t1 / mtv[1]) if mtv[1] * tr > t1 else tr
        elif ms != 0:
            s.step = _f(t1 / ms) if t1 < ms * sr else sr
            s.side0 = _f(t1 / msv[0]) if msv[0] * sr > t1 else sr
            s.side1 = _f(t1 / msv[1]) if msv[1] * sr > t1 else sr
            t.single_step()
        elif mt != 0:
            s.single_step()
            t.step = _f(t1 / mt) if t1 < mt * tr else tr
            t.side0 = _f(t1 / mtv[0]) if mtv[0] * tr > t1 else tr
            t.side1 = _f(t1 / mtv[1]) if mtv[1] * tr > t1 else tr
        else:
            s.single_step()
            t.single_step()
    if s.step < s.min_step:
        s.subdivide = True
    if t.step < t.min_step:
        t.subdivide = True
    return s, t


def _parametric_steps(t2, tmp, s, t):
    """Patch::getstepsize's PARAMETRIC_ERROR branch: second partials bound the chord error."""
    sr, tr = s.range[2], t.range[2]
    ss, ssv = _partial_velocity(tmp, 2, 0, sr, tr, 0)
    st, _ = _partial_velocity(tmp, 1, 1, sr, tr, -1)
    tt, ttv = _partial_velocity(tmp, 0, 2, sr, tr, 1)
    ss, st, tt = abs(ss), abs(st), abs(tt)
    t2d = float(t2)

    def side(v, cutoff, r):
        return _f(math.sqrt(float(_f(2.0 * t2d / float(v))))) if v > cutoff else r

    if ss != 0 and tt != 0:
        ttq, ssq = F(np.sqrt(ss)), F(np.sqrt(tt))
        ds = F(np.sqrt(F(F(F(4 * t2) * ttq) / F(F(ss * ttq) + F(st * ssq)))))
        dt = F(np.sqrt(F(F(F(4 * t2) * ssq) / F(F(tt * ssq) + F(st * ttq)))))
        s.step = ds if ds < sr else sr
        scut = _f(2.0 * t2d / float(F(sr * sr)))
        s.side0, s.side1 = side(ssv[0], scut, sr), side(ssv[1], scut, sr)
        t.step = dt if dt < tr else tr
        tcut = _f(2.0 * t2d / float(F(tr * tr)))
        t.side0, t.side1 = side(ttv[0], tcut, tr), side(ttv[1], tcut, tr)
    elif ss != 0:
        x = F(tr * st)
        ds = _f((math.sqrt(float(_f(float(x) * float(x) + 8.0 * t2d * float(ss)))) - float(x)) / float(ss))
        s.step = ds if ds < sr else sr
        scut = _f(2.0 * t2d / float(F(sr * sr)))
        s.side0, s.side1 = side(ssv[0], scut, sr), side(ssv[1], scut, sr)
        t.single_step()
    elif tt != 0:
        x = F(sr * st)
        dt = _f((math.sqrt(float(_f(float(x) * float(x) + 8.0 * t2d * float(tt)))) - float(x)) / float(tt))
        s.single_step()
        tcut = _f(2.0 * t2d / float(F(tr * tr)))
        t.step = dt if dt < tr else tr
        t.side0, t.side1 = side(ttv[0], tcut, tr), side(ttv[1], tcut, tr)
    elif 4.0 * t2d > float(st) * float(sr) * float(tr):
        s.single_step()
        t.single_step()
    else:
        area = _f(4.0 * t2d / float(st))
        ds = _f(math.sqrt(float(area * sr / tr)))
        dt = _f(math.sqrt(float(area * tr / sr)))
        s.step = ds if ds < sr else sr
        s.side0 = s.side1 = sr
        t.step = dt if dt < tr else tr
        t.side0 = t.side1 = tr


def _patchlist_steps(nurb, quilts, pta, ptb, sub=None):
    """Patchlist::getstepsize: the smallest step of every quilt's patch over [pta, ptb]."""
    specs = (_Spec(pta[0], ptb[0]), _Spec(pta[1], ptb[1]))
    subdivide = [False, False]
    for quilt in quilts:
        si, ti = quilt.segment_at(pta, ptb)
        patch = _sub_patch(quilt, si, ti, pta, ptb)
        s, t = _patch_steps(nurb, quilt, patch, specs)
        for spec, own in ((specs[0], s), (specs[1], t)):
            spec.step = min(spec.step, own.step)
            spec.side0 = min(spec.side0, own.side0)
            spec.side1 = min(spec.side1, own.side1)
        subdivide[0] |= s.subdivide
        subdivide[1] |= s.subdivide           # libGLU ORs the s flag into both
    return specs, subdivide


def _sub_patch(quilt, si, ti, pta, ptb):
    """The Bezier patch restricted to [pta, ptb] (de Casteljau), as libGLU's Patch subdivides."""
    patch = quilt.segments[si][ti]
    sb, tb = quilt.dirs[0].breaks, quilt.dirs[1].breaks
    return _restrict(_restrict(patch, 0, sb[si], sb[si + 1], pta[0], ptb[0]), 1, tb[ti], tb[ti + 1], pta[1], ptb[1])


def _restrict(points, axis, low, high, a, b):
    if a == low and b == high:
        return points
    p = np.moveaxis(points.astype(np.float64), axis, 0)
    span = float(high) - float(low)
    p = _split(p, (float(b) - float(low)) / span)[0]
    p = _split(p, (float(a) - float(low)) / (float(b) - float(low)))[1]
    return np.moveaxis(p, 0, axis).astype(F)


def _split(p, u):
    n = p.shape[0]
    left, right = [p[0]], [p[-1]]
    work = p.copy()
    for r in range(1, n):
        work = (1 - u) * work[:-1] + u * work[1:]
        left.append(work[0])
        right.append(work[-1])
    return np.array(left), np.array(right[::-1])


# -- output: GL evaluator calls, or the tessellator's callbacks -----------------------------------

class _gl_calls:
    """GL calls from inside GLU run unchecked, as libGLU's C calls do under PyOpenGL."""

    def __enter__(self):
        import softrender
        self.checking = softrender.ERROR_CHECKING
        softrender.ERROR_CHECKING = False
        return self

    def __exit__(self, *exc):
        import softrender
        softrender.ERROR_CHECKING = self.checking


class _GLOutput:
    """libGLU's OpenGLSurfaceEvaluator and OpenGLCurveEvaluator in renderer mode."""

    def begin_surface(self, line_mode):
        GL.glPushAttrib(C.GL_EVAL_BIT)
        self.polygon_mode = [int(m) for m in np.asarray(GL.glGetIntegerv(C.GL_POLYGON_MODE)).reshape(-1)[:2]]
        GL.glPolygonMode(C.GL_FRONT_AND_BACK, C.GL_LINE if line_mode else C.GL_FILL)
        self.mesh_mode = C.GL_LINE if line_mode else C.GL_FILL     # Backend::surfmesh's wire quads

    def end_surface(self):
        GL.glPopAttrib()
        GL.glPolygonMode(C.GL_FRONT, self.polygon_mode[0])
        GL.glPolygonMode(C.GL_BACK, self.polygon_mode[1])

    def map2(self, quilt, patch, s_range, t_range):
        GL.glMap2f(quilt.type, float(s_range[0]), float(s_range[1]), float(t_range[0]), float(t_range[1]),
                   np.ascontiguousarray(patch, dtype=F))
        GL.glEnable(quilt.type)

    def grid2(self, nu, u0, u1, nv, v0, v1):
        GL.glMapGrid2d(int(nu), float(u0), float(u1), int(nv), float(v0), float(v1))

    def mesh2(self, umin, umax, vmin, vmax):
        GL.glEvalMesh2(self.mesh_mode, int(umin), int(umax), int(vmin), int(vmax))

    def begin(self, mode):
        GL.glBegin(mode)

    def end(self):
        GL.glEnd()

    def coord2(self, u, v):
        GL.glEvalCoord2f(float(u), float(v))

    def begin_curve(self):
        GL.glPushAttrib(C.GL_EVAL_BIT)

    def end_curve(self):
        GL.glPopAttrib()

    def map1(self, quilt, segment, low, high):
        GL.glMap1f(quilt.type, float(low), float(high), np.ascontiguousarray(segment, dtype=F))
        GL.glEnable(quilt.type)

    def grid1(self, n, u0, u1):
        GL.glMapGrid1f(int(n), float(u0), float(u1))

    def mesh1(self, low, high):
        GL.glEvalMesh1(C.GL_LINE, int(low), int(high))


class _TessOutput:
    """GLU_NURBS_TESSELLATOR: the same primitives collected per patch (libGLU's bezierPatchMesh)
    and handed to the callbacks at the end, patches in libGLU's list order (last loaded first)."""

    def __init__(self, nurb):
        self.nurb = nurb
        self.meshes = []

    def _callback(self, plain, with_data):
        data_cb = self.nurb.callbacks.get(with_data)
        if data_cb is not None:
            return lambda *args: data_cb(*args, self.nurb.user_data)
        return self.nurb.callbacks.get(plain)

    def begin_surface(self, line_mode):
        self.meshes = []
        GL.glPushAttrib(C.GL_EVAL_BIT)        # libGLU pushes and enables the maps here too


    def map2(self, quilt, patch, s_range, t_range):
        kind = _map_kind(quilt.type)
        if not self.meshes or kind in self.meshes[0]["maps"]:
            self.meshes.insert(0, {"maps": {}, "strips": []})
        self.meshes[0]["maps"][kind] = (quilt, patch.astype(np.float64), s_range, t_range)
        GL.glEnable(quilt.type)

    def grid2(self, nu, u0, u1, nv, v0, v1):
        self.grid = (int(nu), F(u0), F(u1), int(nv), F(v0), F(v1))

    def mesh2(self, umin, umax, vmin, vmax):
        nu, u0, u1, nv, v0, v1 = self.grid
        if nu == 0 or nv == 0:
            return
        du, dv = F((u1 - u0) / F(nu)), F((v1 - v0) / F(nv))

        def at(i, n, a, b, d):
            return b if i == n else F(a + F(F(i) * d))
        if nu >= nv:
            for i in range(umin, umax):
                self.begin(C.GL_QUAD_STRIP)
                for j in range(vmax, vmin - 1, -1):
                    v = at(j, nv, v0, v1, dv)
                    self.coord2(at(i, nu, u0, u1, du), v)
                    self.coord2(at(i + 1, nu, u0, u1, du), v)
                self.end()
        else:
            for i in range(vmin, vmax):
                self.begin(C.GL_QUAD_STRIP)
                for j in range(umax, umin - 1, -1):
                    u = at(j, nu, u0, u1, du)
                    self.coord2(u, at(i + 1, nv, v0, v1, dv))
                    self.coord2(u, at(i, nv, v0, v1, dv))
                self.end()

    def begin(self, mode):
        self.meshes[0]["strips"].append((mode, []))

    def end(self):
        pass

    def coord2(self, u, v):
        self.meshes[0]["strips"][-1][1].append((F(u), F(v)))

    def end_surface(self):
        begin = self._callback(C.GLU_NURBS_BEGIN, C.GLU_NURBS_BEGIN_DATA)
        end = self._callback(C.GLU_NURBS_END, C.GLU_NURBS_END_DATA)
        vertex = self._callback(C.GLU_NURBS_VERTEX, C.GLU_NURBS_VERTEX_DATA)
        normal = self._callback(C.GLU_NURBS_NORMAL, C.GLU_NURBS_NORMAL_DATA)
        color = self._callback(C.GLU_NURBS_COLOR, C.GLU_NURBS_COLOR_DATA)
        texcoord = self._callback(C.GLU_NURBS_TEXTURE_COORD, C.GLU_NURBS_TEXTURE_COORD_DATA)
        for mesh in self.meshes:
            maps = mesh["maps"]
            for mode, coords in mesh["strips"]:
                if begin:
                    begin(mode)
                for u, v in coords:
                    if texcoord and "texcoord" in maps:
                        texcoord(_eval2(maps["texcoord"], u, v)[0].astype(F))
                    if color and "color" in maps:
                        color(_eval2(maps["color"], u, v)[0].astype(F))
                    if "normal" in maps:
                        if normal:
                            normal(_eval2(maps["normal"], u, v)[0].astype(F))
                    elif normal and "vertex" in maps:
                        normal(_auto_normal(maps["vertex"], u, v))
                    if vertex and "vertex" in maps:
                        point = _eval2(maps["vertex"], u, v)[0]
                        if maps["vertex"][0].ncoords == 4:
                            point = point[:3] / point[3]
                        vertex(np.array([point[0], point[1], point[2]], dtype=F))
                if end:
                    end()
        self.meshes = []
        GL.glPopAttrib()

    def begin_curve(self):
        self.curve_maps = {}

    def map1(self, quilt, segment, low, high):
        self.curve_maps[_map_kind(quilt.type)] = (segment.astype(np.float64), low, high)
        GL.glEnable(quilt.type)               # libGLU enables the map, with no attribute push

    def grid1(self, n, u0, u1):
        self.curve_grid = (int(n), F(u0), F(u1))

    def mesh1(self, low, high):
        """inMapMesh1f: a line strip of the grid's points, each map's value to its callback (the
        vertex as the map gives it: homogeneous for GL_MAP1_VERTEX_4, as libGLU hands it over)."""
        n, u0, u1 = self.curve_grid
        if n == 0:
            return
        calls = [(kind, self._callback(plain, with_data)) for kind, plain, with_data in (
            ("texcoord", C.GLU_NURBS_TEXTURE_COORD, C.GLU_NURBS_TEXTURE_COORD_DATA),
            ("color", C.GLU_NURBS_COLOR, C.GLU_NURBS_COLOR_DATA),
            ("normal", C.GLU_NURBS_NORMAL, C.GLU_NURBS_NORMAL_DATA),
            ("vertex", C.GLU_NURBS_VERTEX, C.GLU_NURBS_VERTEX_DATA))]
        begin = self._callback(C.GLU_NURBS_BEGIN, C.GLU_NURBS_BEGIN_DATA)
        end = self._callback(C.GLU_NURBS_END, C.GLU_NURBS_END_DATA)
        du = F((u1 - u0) / F(n))
        if begin:
            begin(C.GL_LINE_STRIP)
        for i in range(low, high + 1):
            u = u1 if i == n else F(u0 + F(F(i) * du))
            for kind, callback in calls:
                if callback and kind in self.curve_maps:
                    callback(_eval1(*self.curve_maps[kind], u).astype(F))
        if end:
            end()

    def end_curve(self):
        pass


def _map_kind(type_):
    if type_ in (C.GL_MAP2_VERTEX_3, C.GL_MAP2_VERTEX_4, C.GL_MAP1_VERTEX_3, C.GL_MAP1_VERTEX_4):
        return "vertex"
    if type_ in (C.GL_MAP2_NORMAL, C.GL_MAP1_NORMAL):
        return "normal"
    if type_ in (C.GL_MAP2_COLOR_4, C.GL_MAP2_INDEX, C.GL_MAP1_COLOR_4, C.GL_MAP1_INDEX):
        return "color"
    return "texcoord"


def _bernstein(n, t):
    """Bernstein values of degree n-1 at t, and their derivatives."""
    values = np.zeros(n)
    derivs = np.zeros(n)
    from math import comb
    for i in range(n):
        values[i] = comb(n - 1, i) * t ** i * (1 - t) ** (n - 1 - i)
    if n > 1:
        lower = [comb(n - 2, i) * t ** i * (1 - t) ** (n - 2 - i) for i in range(n - 1)]
        for i in range(n):
            derivs[i] = (n - 1) * ((lower[i - 1] if i > 0 else 0.0) - (lower[i] if i < n - 1 else 0.0))
    return values, derivs


def _eval2(entry, u, v):
    """A Bezier patch at (u, v): the point and its u and v partials (per unit of the domain)."""
    quilt, patch, s_range, t_range = entry
    su = (float(u) - float(s_range[0])) / (float(s_range[1]) - float(s_range[0]))
    tv = (float(v) - float(t_range[0])) / (float(t_range[1]) - float(t_range[0]))
    bu, du = _bernstein(patch.shape[0], su)
    bv, dv = _bernstein(patch.shape[1], tv)
    point = np.einsum("i,j,ijk->k", bu, bv, patch)
    pu = np.einsum("i,j,ijk->k", du, bv, patch) / (float(s_range[1]) - float(s_range[0]))
    pv = np.einsum("i,j,ijk->k", bu, dv, patch) / (float(t_range[1]) - float(t_range[0]))
    return point, pu, pv


def _auto_normal(entry, u, v):
    """The normalised cross product of the partials (of the projected point when rational)."""
    point, pu, pv = _eval2(entry, u, v)
    if len(point) == 4:
        w = point[3]
        pu = (pu[:3] - point[:3] * pu[3] / w) / w
        pv = (pv[:3] - point[:3] * pv[3] / w) / w
    n = np.cross(pu[:3], pv[:3])
    length = np.sqrt(np.dot(n, n))
    return (n / length if length != 0 else n).astype(F)


def _eval1(segment, low, high, u):
    t = (float(u) - float(low)) / (float(high) - float(low))
    b, _ = _bernstein(segment.shape[0], t)
    return b @ np.asarray(segment, dtype=np.float64)


# -- curves: Subdivider::drawCurves ------------------------------------------------------------------

def _curve_step(nurb, quilt, segment, low, high):
    """Curve::getstepsize: (stepsize, minstepsize)."""
    range_ = F(F(high) - F(low))
    vertex = quilt.type in _VERTEX_MAPS        # the other maps keep libGLU's map defaults
    method = nurb.sampling_method if vertex else 0.0
    maxrate = nurb.s_steps if vertex else F(0.0)

    def fixed(samples):
        step = F(range_ / samples) if samples >= 1.0 else range_
        return step, step
    if method == _DOMAIN:
        return fixed(F(maxrate * range_))
    if method not in (_PATH, _PARAM, _OBJ_PATH, _OBJ_PARAM):
        return fixed(maxrate)
    tmp = _project(_transform(nurb, quilt, segment), quilt.inhcoords)
    if tmp is None:
        return fixed(maxrate)
    t = nurb.pixel_tolerance
    minimum = F(range_ / maxrate) if maxrate > 0 else F(0)
    if method == _PARAM:
        d = _curve_velocity(tmp, 2, range_)
        return (_f(math.sqrt(float(_f(8.0 * float(t) / float(d))))) if d > 0 else range_), minimum
    if method == _PATH:
        d = _curve_velocity(tmp, 1, range_)
        return (F(t / d) if d > 0 else range_), minimum
    return fixed(maxrate)


def _draw_curve(nurb, quilts):
    """drawCurves: per span of the breakpoints, each quilt's segment loaded, then sampled."""
    output = _TessOutput(nurb) if nurb.tessellator else _GLOutput()
    quilts = quilts[::-1]                     # libGLU's qlist: the last added first
    breaks = _common_breaks([q.dirs[0].breaks for q in quilts])
    with _gl_calls():
        output.begin_curve()
        for low, high in zip(breaks[:-1], breaks[1:]):
            for quilt in quilts:
                (index,) = quilt.segment_at((low,), (high,))
                bounds = quilt.dirs[0].breaks[index], quilt.dirs[0].breaks[index + 1]
                output.map1(quilt, quilt.segments[index], *bounds)
            _sample_curve(nurb, output, quilts, low, high, 6)
        output.end_curve()


def _sample_curve(nurb, output, quilts, low, high, subdivisions):
    """Subdivider::samplingSplit for curves: Curvelist::getstepsize (the smallest step, stopping
    at the first curve that needs subdividing), halved while one does; nothing where one curve
    is culled."""
    if any(_culled(nurb, quilt, _curve_piece(quilt, low, high)) for quilt in quilts):
        return
    step, needs = F(high - low), False
    for quilt in quilts:
        segment = _curve_piece(quilt, low, high)
        own, minimum = _curve_step(nurb, quilt, segment, low, high)
        if own < minimum:
            own = F(0.0)                      # Curve::clamp with libGLU's clamp factor, 0
        step = min(step, own)
        if own < minimum:
            needs = True
            break
    if needs and subdivisions > 0:
        mid = F(F(low + high) * F(0.5))
        _sample_curve(nurb, output, quilts, low, mid, subdivisions - 1)
        _sample_curve(nurb, output, quilts, mid, high, subdivisions - 1)
        return
    if step <= 0:
        return                                # libGLU's grid count overflows: nothing is drawn
    nu = 1 + int(F(F(high - low) / step))
    output.grid1(nu, low, high)
    output.mesh1(0, nu)


def _curve_piece(quilt, low, high):
    """The quilt's Bezier segment over [low, high] (de Casteljau), as libGLU's Curve splits it."""
    (index,) = quilt.segment_at((low,), (high,))
    bounds = quilt.dirs[0].breaks[index], quilt.dirs[0].breaks[index + 1]
    return _restrict(quilt.segments[index], 0, bounds[0], bounds[1], low, high)


def _common_breaks(lists):
    """Quilt::getRange: every quilt's breakpoints, sorted and unique, within the common range."""
    low = max(b[0] for b in lists)
    high = min(b[-1] for b in lists)
    values = sorted(set(float(x) for b in lists for x in b if low <= x <= high))
    return np.array(values, dtype=F)


# -- surfaces: Subdivider::drawSurfaces for the rectangular (untrimmed) case ----------------------

def _draw_surface(nurb, surface):
    quilts = surface.quilts[::-1]            # libGLU's qlist: the last added first
    s_breaks = _common_breaks([q.dirs[0].breaks for q in quilts])
    t_breaks = _common_breaks([q.dirs[1].breaks for q in quilts])
    output = _TessOutput(nurb) if nurb.tessellator else _GLOutput()
    trims = _trim_polygons(nurb, surface.trims) if surface.trims else None
    if any(_culled(nurb, q, np.asarray(q.segments)) for q in quilts):
        return                                # Quilt::isCulled: the whole surface is outside
    line_mode = nurb.display != C.GLU_FILL
    optimise = nurb.domain_distance and nurb.display != C.GLU_OUTLINE_PATCH and trims is None
    with _gl_calls():
        output.begin_surface(line_mode)
        for si in range(len(s_breaks) - 1):
            for ti in range(len(t_breaks) - 1):
                pta = (s_breaks[si], t_breaks[ti])
                ptb = (s_breaks[si + 1], t_breaks[ti + 1])
                _download(output, quilts, pta, ptb)
                if optimise:
                    _domain_grid(nurb, output, pta, ptb)
                else:
                    _sample_patch(nurb, output, quilts, _border(pta, ptb), trims, 6, 0, ti == 0)
        output.end_surface()


def _download(output, quilts, pta, ptb):
    for quilt in quilts:
        si, ti = quilt.segment_at(pta, ptb)
        sb, tb = quilt.dirs[0].breaks, quilt.dirs[1].breaks
        output.map2(quilt, quilt.segments[si][ti], (sb[si], sb[si + 1]), (tb[ti], tb[ti + 1]))


def _domain_grid(nurb, output, pta, ptb):
    """The untrimmed DOMAIN_DISTANCE shortcut: one grid of GLU_U_STEP x GLU_V_STEP per unit."""
    nu = max(int(F(nurb.u_rate * F(ptb[0] - pta[0]))), 1)
    nv = max(int(F(nurb.v_rate * F(ptb[1] - pta[1]))), 1)
    output.grid2(nu, pta[0], ptb[0], nv, ptb[1], pta[1])
    output.mesh2(0, nu, 0, nv)


def _border(pta, ptb):
    """makeBorderTrim: the patch's sides, counterclockwise (bottom, right, top, left), each still
    a two-point Bezier arc that the first tessellation samples."""
    smin, tmin = F(pta[0]), F(pta[1])
    smax, tmax = F(ptb[0]), F(ptb[1])
    return [_Side([(smin, tmin), (smax, tmin)]), _Side([(smax, tmin), (smax, tmax)]),
            _Side([(smax, tmax), (smin, tmax)]), _Side([(smin, tmax), (smin, tmin)])]


class _Side:
    """One side of a rectangle of the domain: its points in the loop's direction; `bezier` while
    it is the unsampled two-point arc."""

    def __init__(self, points, bezier=True):
        self.points = points
        self.bezier = bezier


def _sample_patch(nurb, output, quilts, sides, trims, subdivisions, param, first_row=True):
    """samplingSplit: sample the rectangle's unsampled sides at its rates, then halve it while a
    direction needs more than GLU_U/V_STEP samples (alternating directions, as libGLU's flags
    make it; the halves keep the sampled sides, cut at the split line), then slice it."""
    pta, ptb = sides[0].points[0], sides[2].points[0]
    if any(_culled(nurb, q, _sub_patch(q, *q.segment_at(pta, ptb), pta, ptb)) for q in quilts):
        return                                # Patchlist::cullCheck: nothing drawn
    specs, subdivide = _patchlist_steps(nurb, quilts, pta, ptb)
    s, t = specs
    _tessellate(sides, s, t)
    if nurb.display == C.GLU_OUTLINE_PATCH:
        _outline_rect(output, [side.points for side in sides], first_row)
        return
    if any(subdivide) and subdivisions > 0:
        param = 1 if not subdivide[0] else (0 if not subdivide[1] else 1 - param)
        mid = F((specs[param].range[0] + specs[param].range[1]) * F(0.5))
        for half in _halves(sides, param, mid, output):
            _sample_patch(nurb, output, quilts, half, trims, subdivisions - 1, param, first_row)
        return
    points = [side.points for side in sides]
    crossed = trims is not None and _trim_crosses(trims, pta, ptb)
    if trims is not None and not crossed and not _inside(trims, (pta[0] + ptb[0]) / 2, (pta[1] + ptb[1]) / 2):
        return                                # trimmed away whole
    if crossed:
        _slice_trimmed(output, points, s.step, t.step, trims)
    else:                                     # libGLU's bin for the patch is its rectangle
        _slice_rect(output, points, s.step, t.step, quilts)


def _tessellate(sides, s, t):
    """Subdivider::tessellate: each unsampled side at its side rate (libGLU's pwl_bottom,
    pwl_right, pwl_top, pwl_left)."""
    bottom, right, top, left = sides
    (smin, tmin), (smax, tmax) = bottom.points[0], top.points[0]
    if bottom.bezier:
        bottom.points = [(x, tmin) for x in _forward(smin, smax, s.side0)]
    if right.bezier:
        right.points = [(smax, y) for y in _forward(tmin, tmax, t.side1)]
    if top.bezier:
        top.points = [(x, tmax) for x in _backward(smax, smin, s.side1)]
    if left.bezier:
        left.points = [(smin, y) for y in _backward(tmax, tmin, t.side0)]
    for side in sides:
        side.bezier = False


def _forward(a, b, rate):
    """a, a + step, ..., b (accumulated in float), a < b."""
    n = _steps(b, a, rate)
    step = F(F(b - a) / F(n))
    values, x = [], a
    for _ in range(n):
        values.append(x)
        x = F(x + step)
    return values + [b]


def _backward(a, b, rate):
    """a, ..., b with b < a: accumulated upwards from b, as libGLU fills it from the end."""
    n = _steps(a, b, rate)
    step = F(F(a - b) / F(n))
    values, x = [None] * (n + 1), b
    for i in range(n, 0, -1):
        values[i] = x
        x = F(x + step)
    values[0] = a
    return values


def _cut(points, param, mid, output):
    """A sampled side cut where it crosses the line param = mid: (before, after), sharing the
    point on the line. Where the line crosses an edge, arc_split puts a vertex there and, in a
    sampling split, draws the degenerate triangle it makes with the edge's ends."""
    for k in range(len(points) - 1):
        a, b = points[k][param], points[k + 1][param]
        if (a - mid) * (b - mid) <= 0 and a != b:
            if b == mid:
                k += 1
            if points[k][param] == mid:
                return points[:k + 1], points[k:]
            on_line = tuple(mid if p == param else points[k][p] for p in (0, 1))
            _fan(output, [points[k + 1], on_line, points[k]])
            return points[:k + 1] + [on_line], [on_line] + points[k + 1:]
    raise ValueError("the side does not cross the split line")


def _halves(sides, param, mid, output):
    """Subdivider::split of a rectangle: the two halves (lower first), the new sides along the
    split line unsampled."""
    bottom, right, top, left = (side.points for side in sides)
    (smin, tmin), (smax, tmax) = bottom[0], top[0]
    if param == 1:
        left_high, left_low = _cut(left, 1, mid, output)
        right_low, right_high = _cut(right, 1, mid, output)
        lower = [_Side(bottom, False), _Side(right_low, False), _Side([(smax, mid), (smin, mid)]), _Side(left_low, False)]
        upper = [_Side([(smin, mid), (smax, mid)]), _Side(right_high, False), _Side(top, False), _Side(left_high, False)]
    else:
        bottom_left, bottom_right = _cut(bottom, 0, mid, output)
        top_right, top_left = _cut(top, 0, mid, output)
        lower = [_Side(bottom_left, False), _Side([(mid, tmin), (mid, tmax)]), _Side(top_left, False), _Side(left, False)]
        upper = [_Side(bottom_right, False), _Side(right, False), _Side(top_right, False), _Side([(mid, tmax), (mid, tmin)])]
    return lower, upper


def _steps(large, small, rate):
    """libGLU's steps_function, in float."""
    return max(1, 1 + int(F(F(large - small) / F(rate))))


def _outline_rect(output, sides, first_row):
    """GLU_OUTLINE_PATCH: each side a line strip, walked as libGLU's outline walks the loop
    backwards from its first arc: the left side in the patches of the first t span, the right
    side in the others, as libGLU's bins come out of its splits, as traced); each strip's points
    reversed."""
    bottom, right, top, left = sides
    order = (left, top, right, bottom) if first_row else (right, bottom, left, top)
    for side in order:
        output.begin(C.GL_LINE_STRIP)
        for u, v in reversed(side):
            output.coord2(u, v)
        output.end()


def _slice_rect(output, sides, du, dv, quilts):
    """Slicer::slice_new for a rectangle: triangulateRectGen where the grid has inner lines in
    both directions, else triangulateRect."""
    bottom, right, top, left = sides
    umin, vmin = bottom[0]
    umax, vmax = top[0]
    du, dv = abs(du), abs(dv)
    if umax == umin:
        return
    num_u = 2 if du > F(umax - umin) else 3 + int(F(F(umax - umin) / du))
    num_v = 2 if dv >= F(vmax - vmin) else 2 + int(F(F(vmax - vmin) / dv))
    if num_u <= 2 or num_v <= 2:
        ulinear = quilts[-1].dirs[0].order == 2      # the orders of the patch list's head
        vlinear = quilts[-1].dirs[1].order == 2
        _triangulate_rect(output, sides, 1 if vlinear else (-1 if ulinear else 0))
    else:
        _triangulate_rect_gen(output, sides, num_u - 2, num_v - 2)


def _fan(output, points):
    output.begin(C.GL_TRIANGLE_FAN)
    for u, v in points:
        output.coord2(u, v)
    output.end()


def _triangulate_rect(output, sides, tb_or_lr):
    bottom, right, top, left = sides
    if tb_or_lr == 1:
        _rect_aux(output, top, bottom, left, right)
    elif tb_or_lr == -1:
        _rect_aux(output, left, right, bottom, top)
    elif len(top) + len(bottom) < len(left) + len(right):
        _rect_aux(output, left, right, bottom, top)
    else:
        _rect_aux(output, top, bottom, left, right)


def _rect_aux(output, top, bot, left, right):
    """triangulateRectAux: fans from the corners, then a quad strip between top and bottom."""
    if len(top) == 2:
        _fan(output, [top[0]] + left + bot[1:len(bot) - 1])
        _fan(output, [bot[-2]] + right)
        return
    if len(bot) == 2:
        _fan(output, [bot[0]] + right + top[1:len(top) - 1])
        _fan(output, [top[-2]] + left)
        return
    d = len(left) // 2
    _fan(output, [top[-2]] + left[:d + 1])
    _fan(output, [bot[1], top[-2]] + left[d:])
    d = len(right) // 2
    if d < len(right) - 1:
        _fan(output, [top[1]] + right[d:])
    _fan(output, [bot[-2]] + right[:d + 1] + [top[1]])
    topd_left, topd_right = len(top) - 2, 1
    botd_left, botd_right = 1, len(bot) - 2
    if len(top) < len(bot):
        delta = len(bot) - len(top)
        u = delta // 2
        botd_left = 1 + u
        botd_right = len(bot) - 2 - (delta - u)
        if botd_left > 1:
            _fan(output, [top[-2]] + bot[1:botd_left + 1])
        if botd_right < len(bot) - 2:
            _fan(output, [top[1]] + bot[botd_right:len(bot) - 1])
    elif len(top) > len(bot):
        delta = len(top) - len(bot)
        u = delta // 2
        topd_left = len(top) - 2 - u
        topd_right = 1 + delta - u
        if topd_left < len(top) - 2:
            _fan(output, [bot[1]] + top[topd_left:len(top) - 1])
        if topd_right > 1:
            _fan(output, [bot[-2]] + top[1:topd_right + 1])
    if topd_left <= topd_right:
        return
    output.begin(C.GL_QUAD_STRIP)
    j = botd_left
    for i in range(topd_left, topd_right - 1, -1):
        output.coord2(*top[i])
        output.coord2(*bot[j])
        j += 1
    output.end()


def _triangulate_rect_gen(output, sides, n_u, n_v):
    """triangulateRectGen: inner grid lines at equal steps, strips between each side and the
    nearest inner line (evalUStrip/evalVStrip), the inner grid by glEvalMesh2."""
    bottom, right, top, left = sides
    u_left, u_right = left[0][0], right[0][0]
    v_top, v_bot = top[0][1], bottom[0][1]
    u_step = F(F(u_right - u_left) / F(F(n_u) + F(1)))
    v_step = F(F(v_top - v_bot) / F(F(n_v) + F(1)))
    u_val, x = [], F(u_left + u_step)
    for _ in range(n_u):
        u_val.append(x)
        x = F(x + u_step)
    v_val, x = [], F(v_bot + v_step)
    for _ in range(n_v):
        v_val.append(x)
        x = F(x + v_step)
    _eval_u_strip(output, [p[0] for p in reversed(top)], top[0][1], u_val, v_val[-1])
    _eval_u_strip(output, u_val, v_val[0], [p[0] for p in bottom], bottom[0][1])
    _eval_v_strip(output, [p[1] for p in reversed(left)], left[0][0], v_val, u_val[0])
    _eval_v_strip(output, v_val, u_val[-1], [p[1] for p in right], right[0][0])
    if n_u > 1 and n_v > 1:
        output.grid2(n_u - 1, u_val[0], u_val[-1], n_v - 1, v_val[-1], v_val[0])
        output.mesh2(0, n_u - 1, 0, n_v - 1)


def _eval_u_strip(output, upper, v_upper, lower, v_lower):
    """OpenGLSurfaceEvaluator::evalUStrip: fans between two rows of u values, left to right."""
    _strip(output, upper, lower, lambda a: (a, v_upper), lambda b: (b, v_lower))


def _eval_v_strip(output, left, u_left, right, u_right):
    """evalVStrip: the same between two columns of v values, bottom to top."""
    _strip(output, left, right, lambda a: (u_left, a), lambda b: (u_right, b))


def _strip(output, upper, lower, up, low):
    n_upper, n_lower = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j, most = 1, 0, up(upper[0])
    else:
        i, j, most = 0, 1, low(lower[0])
    while True:
        if i >= n_upper:
            if j < n_lower - 1:
                _fan(output, [most] + [low(x) for x in lower[j:]])
            break
        if j >= n_lower:
            if i < n_upper - 1:
                _fan(output, [most] + [up(x) for x in reversed(upper[i:])])
            break
        if upper[i] <= lower[j]:
            k = i
            while k < n_upper and not upper[k] > lower[j]:
                k += 1
            k -= 1
            _fan(output, [low(lower[j])] + [up(x) for x in reversed(upper[i:k + 1])] + [most])
            i = k + 1
            most = up(upper[k])
        else:
            points = [up(upper[i]), most]
            k = j
            while k < n_lower and not lower[k] >= upper[i]:
                points.append(low(lower[k]))
                k += 1
            _fan(output, points)
            j = k
            most = low(lower[j - 1])


# -- trimmed surfaces -----------------------------------------------------------------------------

def _trim_polygons(nurb, loops):
    """Each trim loop as a closed polygon in the domain: pwl points as given, NURBS trim curves
    sampled at their parametric length (libGLU samples them in the domain too)."""
    polygons = []
    for loop in loops:
        points = []
        for curve in loop:
            for piece in curve.pieces:
                if curve.kind == "pwl":
                    points.extend(tuple(p) for p in np.asarray(piece, dtype=F))
                else:
                    points.extend(_sample_trim_curve(piece))
        polygons.append(np.array(points, dtype=np.float64))
    return polygons


def _sample_trim_curve(quilt):
    points = []
    breaks = quilt.dirs[0].breaks
    for k, segment in enumerate(quilt.segments):
        seg = segment.astype(np.float64)
        n = 24
        for i in range(n + 1):
            p = _eval1(seg, breaks[k], breaks[k + 1], F(breaks[k] + (breaks[k + 1] - breaks[k]) * i / n))
            if quilt.rational:
                p = p[:2] / p[2]
            points.append((float(p[0]), float(p[1])))
    return points


def _inside(polygons, u, v):
    """Non-zero winding of the trim loops at (u, v): libGLU keeps what lies left of each loop."""
    winding = 0
    for poly in polygons:
        x0, y0 = poly[:, 0], poly[:, 1]
        x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
        cross = (x1 - x0) * (v - y0) - (u - x0) * (y1 - y0)
        up = (y0 <= v) & (y1 > v) & (cross > 0)
        down = (y0 > v) & (y1 <= v) & (cross < 0)
        winding = winding + up.sum(axis=-1) - down.sum(axis=-1)
    return winding != 0


def _irregular_s(polygons, low, high):
    """findIrregularS: the s of each trim vertex that is a t-extreme turning clockwise (libGLU
    cuts the region there into monotone pieces), inside (low, high)."""
    values = set()
    for poly in polygons:
        n = len(poly)
        for k in range(n):
            a, b, c = poly[k - 1], poly[k], poly[(k + 1) % n]
            if b[1] == a[1] and b[1] == c[1]:
                continue
            extreme = (b[1] <= a[1] and b[1] <= c[1]) or (b[1] >= a[1] and b[1] >= c[1])
            area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
            if extreme and area < 0 and low < b[0] < high:
                values.add(float(b[0]))
    return sorted(values)


def _trim_crosses(polygons, pta, ptb):
    """Whether a trim loop has a vertex inside the rectangle or an edge through it (Liang-Barsky
    on each edge, the rectangle's sides included)."""
    (u0, v0), (u1, v1) = [float(x) for x in pta], [float(x) for x in ptb]
    for poly in polygons:
        a, b = poly, np.roll(poly, -1, axis=0)
        d = b - a
        low, high = np.zeros(len(a)), np.ones(len(a))
        ok = np.ones(len(a), bool)
        for p, q in ((-d[:, 0], a[:, 0] - u0), (d[:, 0], u1 - a[:, 0]),
                     (-d[:, 1], a[:, 1] - v0), (d[:, 1], v1 - a[:, 1])):
            parallel = p == 0
            ok &= ~(parallel & (q < 0))
            with np.errstate(divide="ignore", invalid="ignore"):
                r = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
            low = np.where(~parallel & (p < 0), np.maximum(low, r), low)
            high = np.where(~parallel & (p > 0), np.minimum(high, r), high)
        if np.any(ok & (low <= high)):
            return True
    return False


def _slice_trimmed(output, sides, du, dv, trims):
    """The trimmed region of a patch: cut at the irregular s values into pieces as libGLU's
    monosplitInS does, each piece gridded as its slicer grids it (num_ulines x num_vlines lines
    over the piece's extent); the grid cells wholly inside are drawn as libGLU's rectangle blocks
    are (glMapGrid2d and one glEvalMesh2 per run of a row), the cells the boundary crosses as
    4x4 sub-cells kept by their centres, each row's run of them one quad (glEvalCoord2f
    triangles), where libGLU fits fans."""
    bottom, right, top, left = sides
    umin, vmin = bottom[0]
    umax, vmax = top[0]
    cuts = [float(umin)] + _irregular_s(trims, float(umin), float(umax)) + [float(umax)]
    for a, b in zip(cuts[:-1], cuts[1:]):
        _slice_piece(output, F(a), F(b), vmin, vmax, abs(du), abs(dv), trims)


def _slice_piece(output, umin, umax, vmin, vmax, du, dv, trims):
    vertices = np.concatenate(trims)
    in_piece = vertices[(vertices[:, 0] >= umin) & (vertices[:, 0] <= umax)]
    if len(in_piece):
        vmin, vmax = F(max(float(vmin), in_piece[:, 1].min())), F(min(float(vmax), in_piece[:, 1].max()))
    n_u = 2 if du > F(umax - umin) else 3 + int(F(F(umax - umin) / du))
    n_v = 2 if dv >= F(vmax - vmin) else 2 + int(F(F(vmax - vmin) / dv))
    us = np.array([float(umin) + i * float(umax - umin) / (n_u - 1) for i in range(n_u)])
    vs = np.array([float(vmax) - j * float(vmax - vmin) / (n_v - 1) for j in range(n_v)])   # top down
    corners = _inside(trims, *[g[..., None] for g in np.meshgrid(us, vs, indexing="ij")])
    whole = corners[:-1, :-1] & corners[1:, :-1] & corners[:-1, 1:] & corners[1:, 1:]
    whole[0, :] = whole[-1, :] = whole[:, 0] = whole[:, -1] = False   # fans along the piece's sides
    for x, y in vertices:
        i, j = np.searchsorted(us, x), np.searchsorted(-vs, -y)
        if 0 < i < n_u and 0 < j < n_v and us[i - 1] < x < us[i] and vs[j] < y < vs[j - 1]:
            whole[i - 1, j - 1] = False
    fine = 4
    output.begin(C.GL_TRIANGLES)
    for j in range(n_v - 1):
        for i in range(n_u - 1):
            if whole[i, j]:
                continue
            fu = np.linspace(us[i], us[i + 1], fine + 1)
            fv = np.linspace(vs[j + 1], vs[j], fine + 1)
            cu, cv = np.meshgrid((fu[:-1] + fu[1:]) / 2, (fv[:-1] + fv[1:]) / 2, indexing="ij")
            keep = _inside(trims, cu[..., None], cv[..., None])
            for b in range(fine):             # each run of kept sub-cells of a row as one quad
                a = 0
                while a < fine:
                    if keep[a, b]:
                        k = a
                        while k < fine and keep[k, b]:
                            k += 1
                        _cell(output, fu[a], fu[k], fv[b], fv[b + 1])
                        a = k
                    else:
                        a += 1
    output.end()
    if not whole.any():
        return
    output.grid2(n_u - 1, us[0], us[-1], n_v - 1, vs[0], vs[-1])
    for j in range(n_v - 1):
        i = 0
        while i < n_u - 1:
            if whole[i, j]:
                k = i
                while k < n_u - 1 and whole[k, j]:
                    k += 1
                output.mesh2(i, k, j, j + 1)
                i = k
            else:
                i += 1


def _cell(output, u0, u1, v0, v1):
    for u, v in ((u0, v0), (u1, v0), (u1, v1), (u0, v0), (u1, v1), (u0, v1)):
        output.coord2(u, v)


def _checks_renderer(function):
    """The call refuses anything but a GLUnurbs as ctypes refuses it for PyOpenGL (ArgumentError),
    before libGLU would read through it."""
    @functools.wraps(function)
    def checked(nurb, *args, **kwargs):
        if not isinstance(nurb, GLUnurbs):
            raise arguments.wrong_type(1)
        return function(nurb, *args, **kwargs)
    return checked


for _name in ("gluDeleteNurbsRenderer", "gluNurbsProperty", "gluGetNurbsProperty", "gluLoadSamplingMatrices",
              "gluNurbsCallback", "gluNurbsCallbackData", "gluBeginCurve", "gluEndCurve", "gluBeginSurface",
              "gluEndSurface", "gluBeginTrim", "gluEndTrim", "gluNurbsCurve", "gluNurbsSurface", "gluPwlCurve"):
    globals()[_name] = _checks_renderer(globals()[_name])
gluDeleteNurbsTessellatorEXT = gluDeleteNurbsRenderer
gluNurbsCallbackDataEXT = gluNurbsCallbackData

__all__ = ["GLUnurbs", "gluNewNurbsRenderer", "gluNewNurbsTessellatorEXT", "gluDeleteNurbsRenderer",
           "gluDeleteNurbsTessellatorEXT", "gluNurbsProperty", "gluGetNurbsProperty",
           "gluLoadSamplingMatrices", "gluNurbsCallback", "gluNurbsCallbackData", "gluNurbsCallbackDataEXT",
           "gluBeginCurve", "gluEndCurve", "gluBeginSurface", "gluEndSurface", "gluBeginTrim", "gluEndTrim",
           "gluNurbsCurve", "gluNurbsSurface", "gluPwlCurve"]
