"""Matrix stacks and the matrix builders, in float32 as Mesa keeps them (main/matrix.c, math/m_matrix.c).

Matrices are stored the mathematical way round (v' = M @ v); OpenGL's column-major memory layout is
the transpose, so glLoadMatrix(m) stores reshape(m, (4, 4)).T and glGet returns M.T.
"""
import ctypes
import ctypes.util
import math

import numpy as np

from .. import constants as C

# Mesa's glRotate takes the C library's sinf and cosf; numpy's float32 sin and cos differ from them
# by one ulp for about a quarter of the angles, which a thin triangle's depth plane turns into
# tens of depth units.
_LIBM = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
for _f in (_LIBM.sinf, _LIBM.cosf):
    _f.restype, _f.argtypes = ctypes.c_float, [ctypes.c_float]


def sinf(x) -> np.float32:
    """The C library's sinf (of x rounded to float), as Mesa calls it."""
    return np.float32(_LIBM.sinf(float(x)))


def cosf(x) -> np.float32:
    return np.float32(_LIBM.cosf(float(x)))

# Mesa's stack depths (main/config.h): MAX_MODELVIEW_STACK_DEPTH, MAX_PROJECTION_STACK_DEPTH,
# MAX_TEXTURE_STACK_DEPTH; the colour matrix stack of the imaging subset is not provided.
STACK_DEPTHS = {C.GL_MODELVIEW: 32, C.GL_PROJECTION: 32, C.GL_TEXTURE: 10}
IDENTITY = np.eye(4, dtype=np.float32)


class MatrixStack:
    def __init__(self, depth: int):
        self.max_depth = depth
        self.matrices = [IDENTITY.copy()]
        self.serial = 0          # bumped on every change, so derived matrices know when to rebuild

    @property
    def top(self) -> np.ndarray:
        return self.matrices[-1]

    def load(self, m: np.ndarray):
        self.matrices[-1] = np.ascontiguousarray(m, dtype=np.float32)
        self.serial += 1

    def multiply(self, m: np.ndarray):
        self.load(multiply(self.matrices[-1], np.asarray(m, dtype=np.float32)))

    def push(self) -> bool:
        if len(self.matrices) >= self.max_depth:
            return False
        self.matrices.append(self.matrices[-1].copy())
        return True

    def pop(self) -> bool:
        if len(self.matrices) <= 1:
            return False
        self.matrices.pop()
        self.serial += 1
        return True


def multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b in float32 summed left to right, term by term, as Mesa's matmul4 does (numpy's
    matmul may reorder or fuse the sums, which changes the last bit)."""
    a = np.asarray(a, dtype=np.float32)
    b = np.asarray(b, dtype=np.float32)
    product = a[:, 0, None] * b[0]
    for k in range(1, 4):
        product = product + a[:, k, None] * b[k]
    return product


def from_gl(values) -> np.ndarray | None:
    """16 values in OpenGL's column-major order -> matrix; None when there are not 16."""
    flat = np.asarray(values, dtype=np.float64).reshape(-1)
    if flat.size < 16:
        return None
    return flat[:16].reshape(4, 4).T.astype(np.float32)


def translation(x, y, z) -> np.ndarray:
    m = IDENTITY.copy()
    m[:3, 3] = np.float32(x), np.float32(y), np.float32(z)
    return m


def scaling(x, y, z) -> np.ndarray:
    return np.diag(np.array([x, y, z, 1.0], dtype=np.float32))


def rotation(angle, x, y, z) -> np.ndarray | None:
    """glRotate's matrix; None (no change) for an axis too short to normalise, as Mesa does."""
    # Mesa: sinf/cosf of the angle in radians, computed in double and rounded to float.
    radians = np.float32(float(np.float32(angle)) * math.pi / 180.0)
    s, c = sinf(radians), cosf(radians)
    x, y, z = np.float32(x), np.float32(y), np.float32(z)
    m = IDENTITY.copy()
    # Rotations about one coordinate axis keep exact zeros and ones, as Mesa's special cases do.
    if x == 0 and y == 0 and z != 0:
        if z < 0:
            s = -s
        m[0, 0], m[0, 1], m[1, 0], m[1, 1] = c, -s, s, c
        return m
    if x == 0 and z == 0 and y != 0:
        if y < 0:
            s = -s
        m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
        return m
    if y == 0 and z == 0 and x != 0:
        if x < 0:
            s = -s
        m[1, 1], m[1, 2], m[2, 1], m[2, 2] = c, -s, s, c
        return m
    mag = np.sqrt(x * x + y * y + z * z, dtype=np.float32)
    if mag <= np.float32(1.0e-4):
        return None
    x, y, z = x / mag, y / mag, z / mag
    one_c = np.float32(1.0) - c
    xx, yy, zz, xy, yz, zx = x * x, y * y, z * z, x * y, y * z, z * x
    xs, ys, zs = x * s, y * s, z * s
    m[:3, :3] = np.array([[one_c * xx + c, one_c * xy - zs, one_c * zx + ys],
                          [one_c * xy + zs, one_c * yy + c, one_c * yz - xs],
                          [one_c * zx - ys, one_c * yz + xs, one_c * zz + c]], dtype=np.float32)
    return m


def ortho(left, right, bottom, top, near, far) -> np.ndarray:
    l, r, b, t, n, f = (np.float32(v) for v in (left, right, bottom, top, near, far))
    m = IDENTITY.copy()
    m[0, 0] = np.float32(2.0) / (r - l)
    m[0, 3] = -(r + l) / (r - l)
    m[1, 1] = np.float32(2.0) / (t - b)
    m[1, 3] = -(t + b) / (t - b)
    m[2, 2] = np.float32(-2.0) / (f - n)
    m[2, 3] = -(f + n) / (f - n)
    return m


def frustum(left, right, bottom, top, near, far) -> np.ndarray:
    l, r, b, t, n, f = (np.float32(v) for v in (left, right, bottom, top, near, far))
    m = np.zeros((4, 4), dtype=np.float32)
    m[0, 0] = np.float32(2.0) * n / (r - l)
    m[0, 2] = (r + l) / (r - l)
    m[1, 1] = np.float32(2.0) * n / (t - b)
    m[1, 2] = (t + b) / (t - b)
    m[2, 2] = -(f + n) / (f - n)
    m[2, 3] = -(np.float32(2.0) * f * n) / (f - n)
    m[3, 2] = -1.0
    return m
