"""Picking: the object under the mouse is highlighted, drawn by softrender in a Tk window.

    python -m softrender run --window examples/picking.py

Five named objects overlap at different depths. Move the mouse over them: the nearest one under
the pointer turns yellow. The key m switches how it is found, and the square in the top-left
corner shows which method is on:
- raycast (cyan): softrender.pick.raycast against the frame on screen; nothing is drawn again.
- select (magenta): OpenGL's select mode, the scene drawn once more in GL_SELECT mode through
  gluPickMatrix around the pointer, the nearest hit record chosen.
Both look at the pixel under the pointer and agree (tests/test_raycast.py checks it on Mesa).
q or Escape quits.
"""
from softrender import GL, GLU, GLUT, current_context, pick

SIZE = (160, 120)
HIGHLIGHT = (1.0, 1.0, 0.0)
# name: (colour, position x y z, rotation about z, half size, shape)
OBJECTS = {
    1: ((0.8, 0.2, 0.2), (-0.9, 0.3, -0.6), 10.0, 0.8, "square"),
    2: ((0.2, 0.7, 0.3), (-0.1, -0.2, 0.0), 35.0, 0.7, "square"),
    3: ((0.2, 0.3, 0.9), (0.8, 0.35, 0.3), -20.0, 0.6, "triangle"),
    4: ((0.9, 0.5, 0.1), (1.2, -0.55, -0.3), 0.0, 0.45, "square"),
    5: ((0.6, 0.2, 0.8), (-1.35, -0.6, 0.5), 45.0, 0.35, "triangle"),
}
METHODS = {"raycast": (0.0, 0.9, 0.9), "select": (0.9, 0.0, 0.9)}

state = {"method": "raycast", "picked": None, "mouse": None}


def projection(width, height, pick_at=None):
    """The view: gluPickMatrix first when picking by select mode around `pick_at`."""
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    if pick_at is not None:
        GLU.gluPickMatrix(pick_at[0], pick_at[1], 1.0, 1.0, (0, 0, width, height))
    GL.glOrtho(-2.0 * width / height, 2.0 * width / height, -2.0, 2.0, -2.0, 2.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def draw_objects():
    """Each object under its own name (glLoadName), nearer ones at larger z."""
    GL.glInitNames()
    GL.glPushName(0)
    for name, (colour, (x, y, z), angle, half, shape) in OBJECTS.items():
        GL.glLoadName(name)
        GL.glColor3f(*(HIGHLIGHT if name == state["picked"] else colour))
        GL.glPushMatrix()
        GL.glTranslatef(x, y, z)
        GL.glRotatef(angle, 0.0, 0.0, 1.0)
        if shape == "square":
            GL.glBegin(GL.GL_QUADS)
            for cx, cy in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                GL.glVertex2f(cx * half, cy * half)
        else:
            GL.glBegin(GL.GL_TRIANGLES)
            for cx, cy in ((-1, -0.8), (1, -0.8), (0, 1)):
                GL.glVertex2f(cx * half, cy * half)
        GL.glEnd()
        GL.glPopMatrix()
    GL.glPopName()


def draw_method_marker(width, height):
    """A small square in the top-left corner in the colour of the picking method (drawn with
    the name stack empty: a hit without names, which is nothing to pick)."""
    GL.glColor3f(*METHODS[state["method"]])
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, width, 0, height, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glRectf(2, height - 12, 12, height - 2)


def display():
    width, height = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
    GL.glClearColor(0.1, 0.1, 0.12, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    projection(width, height)
    draw_objects()
    GL.glDisable(GL.GL_DEPTH_TEST)
    draw_method_marker(width, height)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GLUT.glutSwapBuffers()


def nearest_name(records):
    """The first name of the nearest hit record that has one (0 names nothing)."""
    records = sorted(records, key=lambda record: record.near)
    names = [int(record.names[0]) for record in records if len(record.names) and record.names[0]]
    return names[0] if names else None


def pick_under(x, y):
    """The object at window pixel (x, y) (GLUT's: from the top left), by the current method."""
    width, height = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH), GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT)
    centre = (x + 0.5, height - y - 0.5)            # the pixel's centre in GL window coordinates
    if state["method"] == "raycast":
        return nearest_name(pick.raycast(*centre))
    GL.glSelectBuffer(256)
    GL.glRenderMode(GL.GL_SELECT)
    projection(width, height, pick_at=centre)
    draw_objects()
    return nearest_name(GL.glRenderMode(GL.GL_RENDER))


def motion(x, y):
    state["mouse"] = (x, y)
    picked = pick_under(x, y)
    if picked != state["picked"]:
        state["picked"] = picked
        GLUT.glutPostRedisplay()


def keyboard(key, x, y):
    if key in (b"q", b"\x1b"):
        GLUT.glutLeaveMainLoop()
    elif key == b"m":
        state["method"] = "select" if state["method"] == "raycast" else "raycast"
        print(f"picking by {state['method']}", flush=True)
        GLUT.glutPostRedisplay()


def reshape(width, height):
    GL.glViewport(0, 0, width, height)


def main():
    GLUT.glutInit()
    GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
    GLUT.glutInitWindowSize(*SIZE)
    GLUT.glutCreateWindow(b"softrender picking")
    pick.enable(current_context())        # the frames keep their primitives for raycast
    GL.glEnable(GL.GL_DEPTH_TEST)
    GLUT.glutDisplayFunc(display)
    GLUT.glutReshapeFunc(reshape)
    GLUT.glutPassiveMotionFunc(motion)
    GLUT.glutMotionFunc(motion)
    GLUT.glutKeyboardFunc(keyboard)
    GLUT.glutMainLoop()


if __name__ == "__main__":
    main()
