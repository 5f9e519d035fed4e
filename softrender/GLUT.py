"""softrender.GLUT: GLUT's enumerants. The GLUT calls (windows, callbacks and freeglut's solid and
wire geometry drawn in Python) are not implemented yet; this module only carries the constants."""
from .constants import *  # noqa: F401,F403
from .glut_fonts import *  # noqa: F401,F403


__all__ = [name for name in globals() if name.startswith(("glut", "GLUT_"))]
