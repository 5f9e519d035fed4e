"""A GLUT program that records what GLUT tells it: glutInit's remaining argv, glutGet,
glutDeviceGet and glutLayerGet values, the framebuffer's GL_*_BITS, and the order of its
callbacks up to the first display. Writes them as JSON to argv[1]; argv[2] is the display mode
as an expression of GLUT_* names. Runs unmodified on freeglut (with an X display), on softrender
and on Mesa through softrender's GLUT runtime (tests/test_glut_runtime.py compares them)."""
import json
import sys

from OpenGL.GL import *  # noqa: F403
from OpenGL.GLUT import *  # noqa: F403
import OpenGL.GLUT as GLUT_MODULE

OUT, MODE = sys.argv[1], sys.argv[2]
PREFIXES = ("GLUT_WINDOW_", "GLUT_SCREEN", "GLUT_INIT_", "GLUT_DISPLAY_MODE_POSSIBLE",
            "GLUT_MENU_NUM", "GLUT_ACTION_ON")
DEVICE = ("GLUT_HAS_", "GLUT_NUM_", "GLUT_DEVICE_", "GLUT_OWNS", "GLUT_JOYSTICK_AXES",
          "GLUT_JOYSTICK_BUTTONS", "GLUT_JOYSTICK_POLL_RATE")
LAYER = ("GLUT_OVERLAY_POSSIBLE", "GLUT_LAYER_IN_USE", "GLUT_HAS_OVERLAY",
         "GLUT_TRANSPARENT_INDEX", "GLUT_NORMAL_DAMAGED", "GLUT_OVERLAY_DAMAGED")
record = {"events": []}


def names(prefixes):
    return sorted(n for n in dir(GLUT_MODULE) if n.startswith(prefixes)
                  and isinstance(getattr(GLUT_MODULE, n), int))


def queries():
    return {"get": {n: glutGet(getattr(GLUT_MODULE, n)) for n in names(PREFIXES)},
            "device": {n: glutDeviceGet(getattr(GLUT_MODULE, n)) for n in names(DEVICE)},
            "layer": {n: glutLayerGet(getattr(GLUT_MODULE, n)) for n in LAYER},
            "bits": {name: int(glGetIntegerv(pname)) for name, pname in (
                ("alpha", GL_ALPHA_BITS), ("depth", GL_DEPTH_BITS), ("stencil", GL_STENCIL_BITS),
                ("accum", GL_ACCUM_RED_BITS))}}


def display():
    record["events"].append(["display"])
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()
    if record["events"].count(["display"]) == 1:
        record["in display"] = queries()
        record["events"].append(["done"])
        glutLeaveMainLoop()


def main():
    record["argv"] = [a.decode() for a in glutInit(
        [sys.argv[0], "-geometry", "40x30+5+7", "keep", "-iconic", "-direct", "-sync", "last"])]
    glutInitDisplayMode(eval(MODE, vars(GLUT_MODULE)))
    record["before window"] = {n: glutGet(getattr(GLUT_MODULE, n))
                               for n in names(("GLUT_INIT_",))}
    glutCreateWindow(b"queries")
    record["after create"] = queries()
    glutDisplayFunc(display)
    glutReshapeFunc(lambda w, h: record["events"].append(["reshape", w, h]))
    glutVisibilityFunc(lambda state: record["events"].append(["visibility", state]))
    glutTimerFunc(0, lambda value: record["events"].append(["timer", value]), 1)
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    glutMainLoop()
    record["after loop"] = {"init state": glutGet(GLUT_INIT_STATE), "window": glutGetWindow()}
    with open(OUT, "w") as f:
        json.dump(record, f)


main()
