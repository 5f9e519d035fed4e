"""A GLUT program whose output depends on random numbers and the time, as demos' often do
(random dots, angles from time.time(), time.sleep() in the idle callback). Writes what it saw
to argv[1] as JSON."""
import json
import random
import sys
import time

import numpy
from OpenGL.GLUT import *  # noqa: F403

seen = {}
glutInit(sys.argv)
glutCreateWindow(b"random")
seen["random"] = [random.random(), float(numpy.random.random())]
start = time.time()
time.sleep(0.5)
seen["slept_ms"] = round((time.time() - start) * 1000)
seen["elapsed_ms"] = glutGet(GLUT_ELAPSED_TIME)
with open(sys.argv[1], "w") as f:
    json.dump(seen, f)
