"""A PyOpenGL GLUT program for tests/test_apitrace.py, traced with `apitrace trace`:

    python -m conformance.apitrace_pyopengl apitrace_pyopengl.py OUT.rgba

One frame: numpy client arrays (a lit, colour-material triangle), an immediate-mode line strip,
a texture object through glGenTextures, queries; it reads its own framebuffer into OUT.rgba
(glReadPixels, GL_RGBA, rows bottom-up), swaps and leaves the main loop."""
import sys

import numpy as np
from OpenGL.GL import *        # noqa: F401,F403 (a program as people write them)
from OpenGL.GLUT import *      # noqa: F401,F403

W, H = 48, 40
VERTICES = np.array([[-0.8, -0.8, 0.0], [0.8, -0.6, 0.0], [0.1, 0.8, 0.0]], dtype=np.float32)
COLOURS = np.array([[1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.2, 1.0]], dtype=np.float32)
CHECKER = np.array([[255, 255, 255, 255, 0, 0, 0, 255], [0, 0, 0, 255, 255, 255, 255, 255]], dtype=np.uint8)


def display():
    glClearColor(0.2, 0.2, 0.25, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    glEnable(GL_COLOR_MATERIAL)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, VERTICES)
    glColorPointer(3, GL_FLOAT, 0, COLOURS)
    glNormal3f(0.0, 0.0, 1.0)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisable(GL_LIGHTING)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, CHECKER)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, 0.3, 0.3), (1, 0, 0.9, 0.3), (1, 1, 0.9, 0.9), (0, 1, 0.3, 0.9)):
        glTexCoord2f(s, t)
        glVertex2f(x, y)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_LINE_STRIP)
    glVertex2f(-1.0, 0.0)
    glVertex2f(0.2, 0.3)
    glVertex2f(1.0, -0.2)
    glEnd()
    glGetIntegerv(GL_VIEWPORT)
    pixels = glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE)
    with open(sys.argv[1], "wb") as f:
        f.write(pixels)
    glutSwapBuffers()
    glutLeaveMainLoop()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(W, H)
glutCreateWindow(b"apitrace_pyopengl")
glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION)
glutDisplayFunc(display)
glutMainLoop()
