"""A GLUT program that asks for something softrender's GLUT does not have (game mode)."""
import sys

from OpenGL.GLUT import *  # noqa: F403

glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutGameModeString(b"640x480:32@60")
glutEnterGameMode()
glutMainLoop()
