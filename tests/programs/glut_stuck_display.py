"""A GLUT program whose display callback never returns: argv[1] "spin" loops without drawing,
"swap" draws and swaps frame after frame without returning. softrender run must stop both."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403

MODE = sys.argv[1]


def display():
    shade = 0.0
    while True:
        if MODE == "swap":
            shade = (shade + 0.25) % 1.0
            glClearColor(shade, 0.5, 0.0, 1.0)
            glClear(GL_COLOR_BUFFER_BIT)
            glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(16, 16)
glutCreateWindow(b"stuck")
glutDisplayFunc(display)
glutMainLoop()
