/* A freeglut program for tests/test_apitrace.py, traced with `apitrace trace`.
 *
 *   apitrace_glut OUT.rgba [arrayelement]
 *
 * Draws two frames (the second rotated) with client arrays (glDrawArrays, glDrawElements, an
 * interleaved array with a stride), a display list made in frame 0 and called in both, lighting,
 * a depth test and queries; before the second swap it reads its own framebuffer into OUT.rgba
 * (glReadPixels, GL_RGBA, rows bottom-up) and exits. With "arrayelement" it draws with
 * glArrayElement from a client array instead, which apitrace cannot record. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

#define W 64
#define H 48

static const char *out_path;
static int array_element;
static int frame;
static GLuint list;

static const GLfloat tri[] = {-0.9f, -0.8f, 0.2f, 0.7f, -0.9f, -0.1f, -0.2f, 0.9f, 0.0f};
static const GLubyte tri_colours[] = {255, 40, 40, 255, 40, 255, 40, 255, 40, 40, 255, 255};
/* GL_N3F_V3F-like records of 6 floats: a normal, then a position (stride 24 bytes) */
static const GLfloat quad[] = {0, 0, 1, 0.1f, 0.1f, -0.3f,  0, 0, 1, 0.8f, 0.1f, -0.3f,
                               0.3f, 0, 1, 0.8f, 0.8f, -0.3f,  -0.3f, 0, 1, 0.1f, 0.8f, -0.3f};
static const GLushort quad_indices[] = {0, 1, 2, 0, 2, 3};

static void display(void)
{
    GLfloat light[] = {0.3f, 0.5f, 1.0f, 0.0f}, matrix[16];
    unsigned char pixels[W * H * 4];

    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(12.0f * frame, 0, 0, 1);
    if (frame == 0) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glBegin(GL_QUADS);
        glColor3f(1.0f, 0.9f, 0.1f);
        glVertex3f(-0.95f, 0.55f, 0.5f); glVertex3f(-0.55f, 0.55f, 0.5f);
        glVertex3f(-0.55f, 0.95f, 0.5f); glVertex3f(-0.95f, 0.95f, 0.5f);
        glEnd();
        glEndList();
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, tri);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, tri_colours);
    if (array_element) {
        glBegin(GL_TRIANGLES);
        glArrayElement(0); glArrayElement(1); glArrayElement(2);
        glEnd();
    } else {
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisableClientState(GL_COLOR_ARRAY);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(0.3f, 0.6f, 0.9f);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 6 * sizeof(GLfloat), quad);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), quad + 3);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, quad_indices);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisable(GL_LIGHTING);

    glCallList(list);
    glGetFloatv(GL_MODELVIEW_MATRIX, matrix);
    glGetError();
    if (frame == 1) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        FILE *f = fopen(out_path, "wb");
        fwrite(pixels, 1, sizeof pixels, f);
        fclose(f);
    }
    glutSwapBuffers();
    if (++frame == 2)
        glutLeaveMainLoop();
    else
        glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUT.rgba [arrayelement]\n", argv[0]);
        return 2;
    }
    out_path = argv[1];
    array_element = argc > 2 && strcmp(argv[2], "arrayelement") == 0;
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("apitrace_glut");
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
