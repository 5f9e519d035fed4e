"""The GLU tessellator, following libGLU 9.0.2's (SGI's) algorithm file by file: mesh.py (the
half-edge mesh), geom.py, priorityq.py, sweep.py (the plane sweep), tessmono.py (monotone regions
to triangles), normal.py (the projection), render.py (fans, strips, triangles, loops) and
tessellator.py (the object, its state machine and PyOpenGL-shaped calls)."""
from .tessellator import (ERROR_STRINGS, GLUtesselator, gluBeginPolygon, gluDeleteTess, gluEndPolygon,  # noqa: F401
                          gluGetTessProperty, gluNewTess, gluNextContour, gluTessBeginContour,
                          gluTessBeginPolygon, gluTessCallback, gluTessEndContour, gluTessEndPolygon,
                          gluTessNormal, gluTessProperty, gluTessVertex)

__all__ = ["gluBeginPolygon", "gluDeleteTess", "gluEndPolygon", "gluGetTessProperty", "gluNewTess",
           "gluNextContour", "gluTessBeginContour", "gluTessBeginPolygon", "gluTessCallback",
           "gluTessEndContour", "gluTessEndPolygon", "gluTessNormal", "gluTessProperty", "gluTessVertex"]
