"""An ordinary PyOpenGL program (no softrender in it): draws a few primitives and prints the
framebuffer as hex. tests/test_pyopengl_install.py runs it on real PyOpenGL (Mesa) and on
softrender through softrender.pyopengl.install(), and compares the two."""
import sys

import numpy as np
import OpenGL

OpenGL.ERROR_CHECKING = True
from OpenGL.GL import *  # noqa: E402,F403
from OpenGL.GLU import *  # noqa: E402,F403
from OpenGL.error import GLError  # noqa: E402

W, H = 48, 32


def draw():
    glViewport(0, 0, W, H)
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, W, 0, H)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(2.0, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex2f(1.5, 2.2)
    glColor3f(0, 1, 0); glVertex2f(40.3, 4.1)
    glColor3f(0, 0, 1); glVertex2f(20.7, 27.9)
    glEnd()
    glShadeModel(GL_FLAT)
    glBegin(GL_QUADS)
    glColor3ub(255, 255, 0); glVertex3f(30, 15, 0.5); glVertex3f(44, 15, 0.5)
    glColor3ub(0, 255, 255); glVertex3f(44, 29, 0.5); glVertex3f(30, 29, 0.5)
    glEnd()
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, np.array([[3, 28], [12, 22], [5, 20]], dtype=np.float32))
    glDrawArrays(GL_LINE_LOOP, 0, 3)
    glFinish()
    try:
        glMatrixMode(GL_LINE)                 # a bad call: PyOpenGL raises, the flag is consumed
        error = "none"
    except GLError as exc:
        error = f"{exc.err}"
    pixels = glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE)
    matrix = glGetFloatv(GL_MODELVIEW_MATRIX)
    print(error, glGetError(), type(pixels).__name__, matrix.shape, float(matrix[3][0]))
    print(bytes(pixels).hex())


if __name__ == "__main__":
    draw()
    sys.stdout.flush()
