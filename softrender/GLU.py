"""softrender.GLU: the GLU utility calls, built as libGLU builds them (double precision, then
multiplied into the current matrix as glMultMatrixd does)."""
from . import GL
from .constants import *  # noqa: F401,F403


def gluOrtho2D(left, right, bottom, top):
    GL.glOrtho(left, right, bottom, top, -1.0, 1.0)


# -- viewing: gluPerspective, gluLookAt ----------------------------------------------------------

def gluPerspective(fovy, aspect, zNear, zFar):
    """libGLU's matrix, built in double and multiplied in with glMultMatrixd (which rounds it to
    float as Mesa does). A zero depth range, field of view or aspect leaves the matrix alone."""
    import math
    radians = float(fovy) / 2 * math.pi / 180
    delta_z = float(zFar) - float(zNear)
    sine = math.sin(radians)
    if delta_z == 0 or sine == 0 or aspect == 0:
        return
    cotangent = math.cos(radians) / sine
    m = [0.0] * 16                      # column-major, as GL takes it
    m[0] = cotangent / aspect
    m[5] = cotangent
    m[10] = -(float(zFar) + float(zNear)) / delta_z
    m[11] = -1.0
    m[14] = -2 * float(zNear) * float(zFar) / delta_z
    GL.glMultMatrixd(m)


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    """libGLU's gluLookAt: the basis in float (forward, side = forward x up, up = side x forward),
    multiplied in with glMultMatrixf, then glTranslated(-eye)."""
    import numpy as np
    f32 = np.float32
    forward = [f32(float(centerx) - float(eyex)), f32(float(centery) - float(eyey)),
               f32(float(centerz) - float(eyez))]
    up = [f32(upx), f32(upy), f32(upz)]

    def normalize(v):
        r = f32(np.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
        if r == 0.0:
            return v
        return [v[0] / r, v[1] / r, v[2] / r]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    forward = normalize(forward)
    side = normalize(cross(forward, up))
    up = cross(side, forward)
    m = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    for k in range(3):                  # rows: side, up, -forward (column-major storage)
        m[4 * k + 0] = float(side[k])
        m[4 * k + 1] = float(up[k])
        m[4 * k + 2] = float(-forward[k])
    GL.glMultMatrixf(m)
    GL.glTranslated(-float(eyex), -float(eyey), -float(eyez))


__all__ = [name for name in globals() if name.startswith(("glu", "GLU_"))]
