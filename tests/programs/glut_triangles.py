"""An ordinary GLUT program in PyOpenGL (no softrender in it), written against what softrender's GL
already draws: tests/test_real_clients.py runs it through the real-client harness on softrender and
on Mesa and expects the same frames. Double-buffered, animated by the idle callback."""
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLU import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403

angle = 0.0


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h or 1), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClearColor(0.1, 0.1, 0.2, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(angle, 0.3, 1.0, 0.0)
    glBegin(GL_TRIANGLES)
    glColor3f(1, 0, 0); glVertex3f(-1.0, -1.0, 0.0)
    glColor3f(0, 1, 0); glVertex3f(1.0, -1.0, 0.0)
    glColor3f(0, 0, 1); glVertex3f(0.0, 1.0, 0.0)
    glColor3f(1, 1, 0); glVertex3f(-1.0, 0.5, -0.5)
    glColor3f(0, 1, 1); glVertex3f(1.0, 0.5, 0.5)
    glColor3f(1, 0, 1); glVertex3f(0.0, -1.2, 0.0)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle
    angle += 17.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(b"triangles")
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
