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
