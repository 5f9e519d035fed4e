"""softrender: the OpenGL 1.x fixed-function pipeline in software.

    import softrender
    from softrender import GL
    ctx = softrender.Context(640, 480); ctx.make_current()
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)

`softrender.pyopengl.install()` lets an unmodified PyOpenGL program draw with it.
"""
__version__ = "0.1.0"

# As in PyOpenGL: while true, a call that sets a GL error raises GLError (the flag is consumed).
ERROR_CHECKING = True
# As in PyOpenGL: while true, an array parameter that would have to be copied to reach GL (a list,
# a numpy array of another dtype) raises OpenGL.error.CopyError instead.
ERROR_ON_COPY = False

from .errors import EngineError, GLError  # noqa: E402
from .context import Context, current_context  # noqa: E402
from . import GL, GLU, GLUT  # noqa: E402

__all__ = ["Context", "current_context", "EngineError", "GLError", "GL", "GLU", "GLUT", "ERROR_CHECKING"]
