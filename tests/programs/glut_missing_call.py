"""A GLUT program that calls an OpenGL 1.x entry point softrender does not draw yet (an evaluator,
issue 12) inside its display callback: the real-client harness must report the call by name."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403

CONTROL = [[[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0]], [[-1.0, 1.0, 0.0], [1.0, 1.0, 0.0]]]


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CONTROL)
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
    glEvalMesh2(GL_FILL, 0, 4, 0, 4)
    glFlush()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"evaluator")
glutDisplayFunc(display)
glutMainLoop()
