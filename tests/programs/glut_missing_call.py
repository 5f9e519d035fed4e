"""A GLUT program that calls an OpenGL 1.x entry point softrender does not build yet
(glGenQueries, OpenGL 1.5 occlusion queries) inside its display callback: the real-client harness
must report the call by name."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glGenQueries(1)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"missing call")
glutDisplayFunc(display)
glutMainLoop()
