"""A GLUT program whose display callback never returns: the harness stops it (the runtime at its
frame limit, or the per-program timeout) and reports it; the run goes on with the next program."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403


def display():
    while True:
        glClear(GL_COLOR_BUFFER_BIT)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(32, 32)
glutCreateWindow(b"endless")
glutDisplayFunc(display)
glutMainLoop()
