"""The tessellator object and its calls (libGLU's tess.c), in PyOpenGL's shape.

State machine: dormant -> in polygon -> in contour. A call made in the wrong state reports the
missing begin or end through the error callback and moves the state there itself, as libGLU
does. Vertices of a polygon's first contour are cached (up to 100) so that a simple polygon can
be drawn by render_cache without building a mesh.

Callbacks take PyOpenGL's forms: the vertex callback gets the Python object given to
gluTessVertex, combine(coords, vertex_data, weights[, polygon_data]) returns the new vertex's
object; exceptions raised by a callback are printed and ignored, as ctypes does for PyOpenGL.
"""
import gc
import sys
import traceback

import numpy as np

from .. import arguments
from .. import constants as C
from . import render, tessmono
from .mesh import Mesh, dismantle, make_edge, splice, split_edge
from .normal import project_polygon
from .sweep import MAX_COORD, Sweep

_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2

# gluErrorString's texts for the tessellator's codes (libGLU's glue.c)
ERROR_STRINGS = {
    C.GLU_TESS_MISSING_BEGIN_POLYGON: b"gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    C.GLU_TESS_MISSING_BEGIN_CONTOUR: b"gluTessBeginContour() must precede a gluTessEndContour()",
    C.GLU_TESS_MISSING_END_POLYGON: b"gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    C.GLU_TESS_MISSING_END_CONTOUR: b"gluTessEndContour() must follow a gluTessBeginContour()",
    C.GLU_TESS_COORD_TOO_LARGE: b"a coordinate is too large",
    C.GLU_TESS_NEED_COMBINE_CALLBACK: b"need combine callback",
}
_MAX_CACHE = 100
_NO_POLYGON_DATA = object()          # gluBeginPolygon's NULL polygon data

# which -> (name, takes polygon data, PyOpenGL wraps it in Python: None and any callable accepted)
_CALLBACKS = {
    C.GLU_TESS_BEGIN: ("begin", False, False), C.GLU_TESS_BEGIN_DATA: ("begin", True, True),
    C.GLU_TESS_EDGE_FLAG: ("edge_flag", False, False), C.GLU_TESS_EDGE_FLAG_DATA: ("edge_flag", True, True),
    C.GLU_TESS_VERTEX: ("vertex", False, True), C.GLU_TESS_VERTEX_DATA: ("vertex", True, True),
    C.GLU_TESS_END: ("end", False, False), C.GLU_TESS_END_DATA: ("end", True, True),
    C.GLU_TESS_ERROR: ("error", False, False), C.GLU_TESS_ERROR_DATA: ("error", True, True),
    C.GLU_TESS_COMBINE: ("combine", False, True), C.GLU_TESS_COMBINE_DATA: ("combine", True, True),
}


def _report(function):
    """A callback's exception is printed and dropped, as ctypes does with PyOpenGL's callbacks."""
    print(f"Exception ignored on calling tessellator callback function: {function!r}", file=sys.stderr)
    traceback.print_exc()


class _Output:
    """The rendering callbacks as render.py calls them (begin, edge_flag, vertex, end), each
    resolved once per polygon: the _DATA form where one is set."""

    def __init__(self, tess):
        self.begin = tess._caller("begin")
        self.edge_flag = tess._caller("edge_flag")
        self.vertex = tess._caller("vertex")
        self.end = tess._caller("end")


class GLUtesselator:
    """What gluNewTess returns: the properties, the callbacks and the polygon being given."""

    def __init__(self):
        self.state = _DORMANT
        self.normal = (0.0, 0.0, 0.0)
        self.tolerance = 0.0
        self.winding_rule = C.GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.flag_boundary = False
        self.plain = {}                 # callback name -> function (the plain forms)
        self.with_data = {}             # callback name -> function (the _DATA forms)
        self.polygon_data = _NO_POLYGON_DATA
        self.mesh = None
        self.last_edge = None
        self.cache = []
        self.empty_cache = False

    # -- callbacks ----------------------------------------------------------------------------------

    def _caller(self, name):
        """A function calling callback `name`: its _DATA form (with the polygon data) where one
        is set, else the plain form, else nothing; an exception it raises is reported."""
        function = self.with_data.get(name)
        if function is not None:
            if self.polygon_data is _NO_POLYGON_DATA and name == "vertex":
                extra = ()          # PyOpenGL calls VERTEX_DATA without a NULL polygon data
            else:
                extra = (None if self.polygon_data is _NO_POLYGON_DATA else self.polygon_data,)
        else:
            function = self.plain.get(name)
            extra = ()
            if function is None:
                return _ignore

        def call(*args):
            try:
                function(*args, *extra)
            except Exception:
                _report(function)
        return call

    def _has(self, name):
        return name in self.with_data or name in self.plain

    def error(self, code):
        self._caller("error")(int(code))

    def _combine(self, coords, data, weights):
        """(given, data): PyOpenGL hands back whatever the callback returns, None included; a
        callback that raises (or none) gives the NULL that libGLU treats as no data."""
        function = self.with_data.get("combine")
        args = (np.array(coords, dtype=np.float64), list(data), np.array(weights, dtype=np.float32))
        if function is not None:
            args += (None if self.polygon_data is _NO_POLYGON_DATA else self.polygon_data,)
        else:
            function = self.plain.get("combine")
            if function is None:
                return False, None
        try:
            return True, function(*args)
        except Exception:
            _report(function)
            return False, None

    def set_callback(self, which, function):
        entry = _CALLBACKS.get(which)
        if entry is None:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        name, takes_data, wrapped = entry
        if wrapped:
            if function is not None and not callable(function):
                raise TypeError(f"Require a callable callback, got:  {function}")
            function = function if function is not None else _none_callback
        elif isinstance(function, int) and not isinstance(function, bool):
            # ctypes takes an integer as a function address: 0 is libGLU's NULL (no callback);
            # another one would be called (there: a crash; here: reported when called)
            if function == 0:
                (self.with_data if takes_data else self.plain).pop(name, None)
                if name == "edge_flag":
                    self.flag_boundary = False
                return
        elif not callable(function):
            raise TypeError("argument must be callable or integer function address")
        (self.with_data if takes_data else self.plain)[name] = function
        if name == "edge_flag":
            self.flag_boundary = True

    # -- the state machine --------------------------------------------------------------------------

    def require(self, state):
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(C.GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(_NO_POLYGON_DATA)
                else:
                    self.error(C.GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(C.GLU_TESS_MISSING_END_CONTOUR)
                self.end_contour()
            else:
                self.error(C.GLU_TESS_MISSING_END_POLYGON)
                self._make_dormant()         # gluTessEndPolygon would be too much work

    def _make_dormant(self):
        self.state = _DORMANT
        self.last_edge = None
        self.mesh = None

    def begin_polygon(self, data):
        self.require(_DORMANT)
        self.state = _IN_POLYGON
        self.cache = []
        self.empty_cache = False
        self.mesh = None
        self.polygon_data = data

    def begin_contour(self):
        self.require(_IN_POLYGON)
        self.state = _IN_CONTOUR
        self.last_edge = None
        if self.cache:
            self.empty_cache = True      # a second contour: the cache goes to a mesh first

    def end_contour(self):
        self.require(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def _add_vertex(self, coords, data):
        e = self.last_edge
        if e is None:
            e = make_edge(self.mesh)         # a self-loop: one vertex, one edge
            splice(e, e.sym)
        else:
            split_edge(e)
            e = e.lnext
        e.org.data = data
        e.org.coords = coords
        # counter-clockwise contours add +1 to the winding number inside them
        e.winding = 1
        e.sym.winding = -1
        self.last_edge = e

    def _empty_cache(self):
        self.mesh = Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.empty_cache = False

    def vertex(self, coords, data):
        self.require(_IN_CONTOUR)
        if self.empty_cache:
            self._empty_cache()
            self.last_edge = None
        x, y, z = coords
        clamped = coords
        if not (-MAX_COORD <= x <= MAX_COORD and -MAX_COORD <= y <= MAX_COORD and -MAX_COORD <= z <= MAX_COORD):
            clamped = tuple(-MAX_COORD if c < -MAX_COORD else MAX_COORD if c > MAX_COORD else c for c in coords)
            if any(c < -MAX_COORD or c > MAX_COORD for c in coords):     # NaN passes, as in libGLU
                self.error(C.GLU_TESS_COORD_TOO_LARGE)
        if self.mesh is None:
            if len(self.cache) < _MAX_CACHE:
                self.cache.append((clamped, data))
                return
            self._empty_cache()
        self._add_vertex(clamped, data)

    def end_polygon(self):
        """The sweep makes thousands of objects in reference cycles: the cycle collector is held
        off meanwhile (it would walk them again and again) and the mesh taken apart after."""
        collecting = gc.isenabled()
        gc.disable()
        try:
            self._end_polygon()
        except MemoryError:
            self.error(C.GLU_OUT_OF_MEMORY)
        finally:
            if self.mesh is not None:
                dismantle(self.mesh)
                self.mesh = None
            if collecting:
                gc.enable()

    def _end_polygon(self):
        self.require(_IN_POLYGON)
        self.state = _DORMANT
        out = _Output(self)
        if self.mesh is None:
            if not self.flag_boundary and render.render_cache(out, self.cache, self.normal,
                                                              self.winding_rule, self.boundary_only):
                self.polygon_data = _NO_POLYGON_DATA
                return
            self._empty_cache()
        mesh = self.mesh
        project_polygon(mesh, self.normal)
        sweep = Sweep(mesh, self.winding_rule, self._combine, self.error)
        sweep.compute_interior()
        if not sweep.fatal_error:
            if self.boundary_only:
                tessmono.set_winding_number(mesh, 1, True)
            else:
                tessmono.tessellate_interior(mesh)
            if any(self._has(name) for name in ("begin", "end", "vertex", "edge_flag")):
                if self.boundary_only:
                    render.render_boundary(out, mesh)
                else:
                    render.render_mesh(out, mesh, self.flag_boundary)
        self.polygon_data = _NO_POLYGON_DATA      # the mesh goes in end_polygon


def _ignore(*args):
    pass


def _none_callback(*args):
    raise TypeError("'NoneType' object is not callable")


def _tess(tess):
    if not isinstance(tess, GLUtesselator):
        raise arguments.wrong_type(1)       # ctypes refuses anything but a GLUtesselator pointer
    return tess


# -- the GLU calls --------------------------------------------------------------------------------

def gluNewTess():
    return GLUtesselator()


def gluDeleteTess(tess):
    _tess(tess).require(_DORMANT)


def gluTessCallback(tess, which, function):
    _tess(tess).set_callback(which, function)


def gluTessProperty(tess, which, data):
    """libGLU's checks, its fall-through included: a winding rule that is an integer but not a
    rule sets boundary-only from the value, with no error."""
    tess = _tess(tess)
    value = float(data)
    if which == C.GLU_TESS_TOLERANCE:
        if 0.0 <= value <= 1.0:
            tess.tolerance = value
            return
    elif which == C.GLU_TESS_WINDING_RULE:
        rule = int(value) if value == value and abs(value) < 2 ** 63 else None
        if rule is not None and (rule & 0xFFFFFFFF) == value:
            if rule in (C.GLU_TESS_WINDING_ODD, C.GLU_TESS_WINDING_NONZERO, C.GLU_TESS_WINDING_POSITIVE,
                        C.GLU_TESS_WINDING_NEGATIVE, C.GLU_TESS_WINDING_ABS_GEQ_TWO):
                tess.winding_rule = rule
                return
            tess.boundary_only = value != 0
            return
    elif which == C.GLU_TESS_BOUNDARY_ONLY:
        tess.boundary_only = value != 0
        return
    else:
        tess.error(C.GLU_INVALID_ENUM)
        return
    tess.error(C.GLU_INVALID_VALUE)


def gluGetTessProperty(tess, which, data=None):
    tess = _tess(tess)
    if which == C.GLU_TESS_TOLERANCE:
        value = tess.tolerance
    elif which == C.GLU_TESS_WINDING_RULE:
        value = float(tess.winding_rule)
    elif which == C.GLU_TESS_BOUNDARY_ONLY:
        value = float(tess.boundary_only)
    else:
        value = 0.0
        tess.error(C.GLU_INVALID_ENUM)
    if data is not None:
        np.asarray(data).reshape(-1)[0] = value
        return None
    return value


def gluTessNormal(tess, valueX, valueY, valueZ):
    _tess(tess).normal = (float(valueX), float(valueY), float(valueZ))


def gluTessBeginPolygon(tess, data):
    _tess(tess).begin_polygon(data)


def gluTessBeginContour(tess):
    _tess(tess).begin_contour()


def gluTessVertex(tess, location, data=None):
    """location: three coordinates (PyOpenGL: 'Require 3 doubles' otherwise); data: any object,
    handed back to the vertex and combine callbacks."""
    tess = _tess(tess)
    if type(location) in (list, tuple) and len(location) == 3:
        coords = (float(location[0]), float(location[1]), float(location[2]))
    else:
        location = np.asarray(location, dtype=np.float64)
        if location.size != 3:
            raise ValueError(f"Require 3 doubles for array location, got: {location}")
        coords = tuple(float(c) for c in location.reshape(-1))
    tess.vertex(coords, data)


def gluTessEndContour(tess):
    _tess(tess).end_contour()


def gluTessEndPolygon(tess):
    _tess(tess).end_polygon()


def gluBeginPolygon(tess):
    tess = _tess(tess)
    tess.begin_polygon(_NO_POLYGON_DATA)
    tess.begin_contour()


def gluNextContour(tess, type):
    tess = _tess(tess)
    tess.end_contour()
    tess.begin_contour()


def gluEndPolygon(tess):
    tess = _tess(tess)
    tess.end_contour()
    tess.end_polygon()
