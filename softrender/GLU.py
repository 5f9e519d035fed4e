"""softrender.GLU: the GLU utility calls, built as libGLU builds them (double precision, then
multiplied into the current matrix as glMultMatrixd does)."""
from . import GL
from .constants import *  # noqa: F401,F403


def gluOrtho2D(left, right, bottom, top):
    GL.glOrtho(left, right, bottom, top, -1.0, 1.0)


__all__ = [name for name in globals() if name.startswith(("glu", "GLU_"))]
