"""A small GLUT program as people write them: double-buffered RGB with depth, a reshape callback
setting the projection, a timer advancing the angle and posting a redisplay, keyboard handling.
The test runs it unmodified on softrender and on Mesa and compares the frames."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLU import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403

angle = 0.0


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(angle, 0.0, 0.0, 1.0)
    glBegin(GL_QUADS)
    glColor3f(1.0, 0.2, 0.2); glVertex3f(-0.8, -0.8, 0.0)
    glColor3f(0.2, 1.0, 0.2); glVertex3f(0.8, -0.8, 0.0)
    glColor3f(0.2, 0.2, 1.0); glVertex3f(0.8, 0.8, 0.0)
    glColor3f(1.0, 1.0, 0.2); glVertex3f(-0.8, 0.8, 0.0)
    glEnd()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / float(height or 1), 0.5, 10.0)
    glMatrixMode(GL_MODELVIEW)


def tick(value):
    global angle
    angle += 15.0
    glutPostRedisplay()
    glutTimerFunc(40, tick, value + 1)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(48, 40)
    glutCreateWindow(b"spinning quad")
    glClearColor(0.1, 0.1, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutTimerFunc(40, tick, 0)
    glutMainLoop()


if __name__ == "__main__":
    main()
