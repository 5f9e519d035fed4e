"""Callbacks a trace can name: what a scene hands to a callback-taking GLU call (the tessellator's
combine, a NURBS or quadric error callback) when no engine function of that name will do.

A trace stores a callback by name ({"callback": name}). On replay, `resolve` turns the name into a
function for that engine: first an engine function of that name (glVertex3dv, glBegin), else a
factory registered here with @callback(name), called with the engine's namespaces. Scenes pass
`CallbackRef(name)` (conformance.trace) for a registered one, or `gl.glVertex3dv` for an engine's.
"""
from __future__ import annotations

from typing import Any, Callable

_FACTORIES: dict[str, Callable[..., Callable]] = {}


def callback(name: str):
    """Register `factory(gl, glu, glut) -> function` as the callback called `name`."""
    def register(factory):
        if name in _FACTORIES:
            raise ValueError(f"callback {name!r} registered twice")
        _FACTORIES[name] = factory
        return factory
    return register


def resolve(name: str, gl: Any, glu: Any, glut: Any) -> Callable:
    if name in _FACTORIES:
        return _FACTORIES[name](gl, glu, glut)
    namespace = glut if name.startswith("glut") else glu if name.startswith("glu") else gl
    func = getattr(namespace, name, None) if name.startswith("gl") else None
    if func is None:
        raise ValueError(f"the trace names callback {name!r}, which is neither an engine function "
                         f"nor registered in conformance/callbacks.py")
    return func


@callback("nurbs_error_bars")
def _nurbs_error_bars(gl, glu, glut):
    """A GLU_NURBS_ERROR callback that draws each error it is given as a bar, left to right, in
    the scene's -5..5 ortho view: GLU_NURBS_ERRORn n/4 units tall in red, GLU_INVALID_ENUM and
    GLU_INVALID_VALUE full height in green and blue."""
    count = [0]

    def bar(code):
        x = -4.9 + 0.45 * count[0]
        count[0] += 1
        number = code - glu.GLU_NURBS_ERROR1 + 1
        if 1 <= number <= 37:
            gl.glColor3f(1.0, 0.3, 0.2)
            height = number / 4.0
        else:
            gl.glColor3f(0.2, 1.0, 0.3) if code == glu.GLU_INVALID_ENUM else gl.glColor3f(0.3, 0.3, 1.0)
            height = 9.8
        gl.glRectf(x, -4.9, x + 0.3, -4.9 + height)
    return bar
@callback("glu_error_to_fog_start")
def _glu_error_to_fog_start(gl, glu, glut):
    """A GLU error callback that makes the code it receives observable: it becomes GL_FOG_START,
    which the scene then queries (an output both engines produce)."""
    def record(code):
        gl.glFogf(gl.GL_FOG_START, float(code))
    return record
# -- the GLU tessellator's callbacks (conformance/scenes/tessellation.py) ---------------------------
# A vertex's data there is [x, y, z] or [x, y, z, r, g, b]; combine's new vertices are built the
# same way on every engine, from the weights libGLU (or softrender) hands over.

@callback("tess_vertex_color")
def _tess_vertex_color(gl, glu, glut):
    def vertex(data):
        gl.glColor3dv(data[3:6])
        gl.glVertex3dv(data[:3])
    return vertex


def _weighted(coords, data, weights):
    """combine's new vertex: its coordinates, and the colours of the (up to four) vertices
    mixed by their weights where they carry colours."""
    vertex = [float(c) for c in coords]
    if all(d is None or len(d) >= 6 for d in data) and any(d is not None for d in data):
        vertex += [sum(float(w) * d[3 + k] for d, w in zip(data, weights) if d is not None)
                   for k in range(3)]
    return vertex


@callback("tess_combine")
def _tess_combine(gl, glu, glut):
    return _weighted


@callback("tess_combine_data")
def _tess_combine_data(gl, glu, glut):
    return lambda coords, data, weights, polygon_data: _weighted(coords, data, weights)


@callback("tess_begin_data_color")
def _tess_begin_data_color(gl, glu, glut):
    """BEGIN_DATA: the polygon's data is its colour."""
    def begin(type_, polygon_data):
        gl.glColor3dv(polygon_data)
        gl.glBegin(type_)
    return begin


@callback("tess_vertex_data")
def _tess_vertex_data(gl, glu, glut):
    return lambda data, polygon_data: gl.glVertex3dv(data[:3])


@callback("tess_end_data")
def _tess_end_data(gl, glu, glut):
    return lambda polygon_data: gl.glEnd()
