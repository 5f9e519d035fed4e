"""softrender.GLU: the GLU utility calls, built as libGLU builds them (double precision, then
multiplied into the current matrix as glMultMatrixd does)."""
import numpy as np

from . import GL
from . import arguments as _arguments
from . import constants as C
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
    GL.glMultMatrixd(np.array(m, dtype=np.float64))   # an array: no copy under ERROR_ON_COPY


def gluLookAt(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz):
    """libGLU's gluLookAt: the basis in float (forward, side = forward x up, up = side x forward),
    multiplied in with glMultMatrixf, then glTranslated(-eye)."""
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
    GL.glMultMatrixf(np.array(m, dtype=np.float32))   # an array: no copy under ERROR_ON_COPY
    GL.glTranslated(-float(eyex), -float(eyey), -float(eyez))


# -- images and mipmaps: libGLU's mipmap.c (the filters are in softrender/mipmap.py) -------------

def _glu_bytes(data, position):
    """A GLU image pointer (c_void_p) as PyOpenGL passes it: bytes and arrays as their memory
    (a numpy array's own dtype, not converted); a list is ctypes' ArgumentError; None, which
    libGLU would dereference, a clear error."""
    import ctypes
    import numpy as np
    if data is None:
        raise ValueError(f"argument {position}: the image data is None (libGLU would read a null pointer)")
    if isinstance(data, (list, tuple)):
        raise ctypes.ArgumentError(f"argument {position}: NotImplementedError: Haven't implemented "
                                   f"type-inference for lists yet")
    if isinstance(data, str):
        return data.encode("utf-8")
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).tobytes()
    return bytes(memoryview(data).cast("B"))


class _GLCalls:
    """GL calls made from inside GLU: as libGLU's C calls, they leave GL errors pending for the
    application's glGetError (PyOpenGL checks none of them), and restore the unpack state."""

    def __enter__(self):
        import softrender
        self.checking = softrender.ERROR_CHECKING
        softrender.ERROR_CHECKING = False
        self.unpack = dict(vars(GL._ctx().state.unpack))
        return self

    def __exit__(self, *exc):
        import softrender
        vars(GL._ctx().state.unpack).update(self.unpack)
        softrender.ERROR_CHECKING = self.checking

    @staticmethod
    def store(**values):
        """glPixelStorei of the named unpack parameters (row_length=0, alignment=1, ...)."""
        vars(GL._ctx().state.unpack).update(values)


_PROXIES = {C.GL_TEXTURE_1D: C.GL_PROXY_TEXTURE_1D, C.GL_TEXTURE_2D: C.GL_PROXY_TEXTURE_2D,
            C.GL_PROXY_TEXTURE_1D: C.GL_PROXY_TEXTURE_1D, C.GL_PROXY_TEXTURE_2D: C.GL_PROXY_TEXTURE_2D,
            C.GL_TEXTURE_3D: C.GL_PROXY_TEXTURE_3D, C.GL_PROXY_TEXTURE_3D: C.GL_PROXY_TEXTURE_3D}


def _closest_fit(target, sizes, internal_format, format_, type_):
    """libGLU's closestFit: each size's nearestPower, halved together while a proxy texture of
    their level 1 does not fit (1x1 that does not fit: clamped to GL_MAX_TEXTURE_SIZE)."""
    from .mipmap import nearest_power
    powers = [nearest_power(s) for s in sizes]
    proxy = _PROXIES.get(target, C.GL_PROXY_TEXTURE_2D)
    while True:
        level_one = [p >> 1 if p > 1 else p for p in powers]
        if len(sizes) == 1:
            GL.glTexImage1D(proxy, 1, internal_format, level_one[0], 0, format_, type_, None)
        elif len(sizes) == 2:
            GL.glTexImage2D(proxy, 1, internal_format, *level_one, 0, format_, type_, None)
        else:
            GL.glTexImage3D(proxy, 1, internal_format, *level_one, 0, format_, type_, None)
        if int(GL.glGetTexLevelParameteriv(proxy, 1, C.GL_TEXTURE_WIDTH)) != 0:
            return powers
        if all(p == 1 for p in powers):
            limit = int(GL.glGetIntegerv(C.GL_MAX_TEXTURE_SIZE if len(sizes) < 3 else C.GL_MAX_3D_TEXTURE_SIZE))
            return [min(nearest_power(s), limit) for s in sizes]
        powers = level_one


def _upload(dims, target, level, internal_format, sizes, format_, type_, elements):
    data = elements.tobytes()
    if dims == 1:
        GL.glTexImage1D(target, level, internal_format, sizes[0], 0, format_, type_, data)
    elif dims == 2:
        GL.glTexImage2D(target, level, internal_format, sizes[0], sizes[1], 0, format_, type_, data)
    else:
        GL.glTexImage3D(target, level, internal_format, *sizes, 0, format_, type_, data)


def gluScaleImage(format, wIn, hIn, typeIn, dataIn, wOut, hOut, typeOut, dataOut):
    """libGLU's gluScaleImage into `dataOut` (a writable array): the image through its 16-bit
    intermediate, scaled by scale_internal's box filter, written under the pack state."""
    import numpy as np
    from . import mipmap
    if 0 in (wIn, hIn, wOut, hOut):
        return 0
    if min(wIn, hIn, wOut, hOut) < 0:
        return GLU_INVALID_VALUE
    for type_ in (typeIn, typeOut):
        code = mipmap.check_args(format, type_)
        if code:
            return code
    if typeIn == C.GL_BITMAP or typeOut == C.GL_BITMAP:
        raise NotImplementedError("gluScaleImage of GL_BITMAP images")
    raw = _glu_bytes(dataIn, 5)
    state = GL._ctx().state
    index = format in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
    cmpts = mipmap.components(format, 0)
    before = mipmap.fill_image(mipmap.user_image(raw, state.unpack, wIn, hIn, format, typeIn), typeIn, index)
    after = mipmap.scale_internal(before, cmpts, wIn, hIn, wOut, hOut)
    elements = mipmap.empty_image(after, typeOut, index)
    packed = mipmap.pack_user_image(elements, state.pack, wOut, hOut, mipmap.components(format, typeOut))
    target = np.frombuffer(dataOut, dtype=np.uint8) if not isinstance(dataOut, np.ndarray) else dataOut.reshape(-1).view(np.uint8)
    if target.size < len(packed):
        raise ValueError(f"gluScaleImage: the output needs {len(packed)} bytes, dataOut holds {target.size}")
    target[:len(packed)] = np.frombuffer(packed, dtype=np.uint8)
    return 0


def _mipmap_args(format_, type_) -> int:
    """checkMipmapArgs: GLU_INVALID_ENUM also for GL_STENCIL_INDEX."""
    from . import mipmap
    return mipmap.check_args(format_, type_) or (GLU_INVALID_ENUM if format_ == C.GL_STENCIL_INDEX else 0)


def _legal_levels(user_level, base_level, max_level, total) -> bool:
    return not (base_level < 0 or base_level < user_level or max_level < base_level or total < max_level)


def _build_1d(target, internal_format, width, power, format_, type_, user_level, base_level, max_level, data):
    """gluBuild1DMipmapLevelsCore: the image as libGLU's 16-bit intermediate, each level
    scale_internal of the one before, uploaded as GL_UNSIGNED_SHORT."""
    from . import mipmap
    if type_ == C.GL_BITMAP:
        raise NotImplementedError("gluBuild1DMipmaps of GL_BITMAP images")
    levels = mipmap.compute_log(power) + user_level
    raw = _glu_bytes(data, 6)
    with _GLCalls() as calls:
        state = GL._ctx().state
        index = format_ in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
        cmpts = mipmap.components(format_, 0)
        image = mipmap.fill_image(mipmap.user_image(raw, state.unpack, width, 1, format_, type_), type_, index)
        calls.store(alignment=2, skip_rows=0, skip_pixels=0, row_length=0, swap_bytes=0)
        image_width, size = width, power
        for level in range(user_level, levels + 1):
            if image_width != size:
                image = mipmap.scale_internal(image, cmpts, image_width, 1, size, 1)
                image_width = size
            if base_level <= level <= max_level:
                _upload(1, target, level, internal_format, (size,), format_, C.GL_UNSIGNED_SHORT, image)
            size = max(size // 2, 1)
    return 0


def gluBuild1DMipmapLevels(target, internalFormat, width, format, type, level, base, max, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1:
        return GLU_INVALID_VALUE
    from .mipmap import compute_log
    if not _legal_levels(level, base, max, compute_log(width) + level):
        return GLU_INVALID_VALUE
    return _build_1d(target, internalFormat, width, width, format, type, level, base, max, data)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1:
        return GLU_INVALID_VALUE
    with _GLCalls():
        power = _closest_fit(target, (width,), internalFormat, format, type)[0]
    from .mipmap import compute_log
    return _build_1d(target, internalFormat, width, power, format, type, 0, 0, compute_log(power), data)


def _build_2d(target, internal_format, width, height, powers, format_, type_, user_level, base_level,
              max_level, data):
    """gluBuild2DMipmapLevelsCore: the image scaled to `powers` by the type's own box filter
    where it is not that size already, then halved level by level."""
    from . import mipmap
    if type_ == C.GL_BITMAP or type_ in mipmap.PACKED_TYPES:
        raise NotImplementedError("gluBuild2DMipmaps of GL_BITMAP and packed-pixel images")
    levels = max(mipmap.compute_log(powers[0]), mipmap.compute_log(powers[1])) + user_level
    raw = _glu_bytes(data, 7 if user_level == 0 and max_level == levels else 10)
    with _GLCalls() as calls:
        state = GL._ctx().state
        cmpts = mipmap.components(format_, type_)
        image = mipmap.user_image(raw, state.unpack, width, height, format_, type_)
        calls.store(alignment=1, skip_rows=0, skip_pixels=0, row_length=0, swap_bytes=0)
        if (width, height) != tuple(powers):
            image = mipmap.scale_typed(image, cmpts, powers[0], powers[1])
        w, h = powers
        for level in range(user_level, levels + 1):
            if level > user_level:
                image = mipmap.halve_typed(image, cmpts)
                w, h = max(w // 2, 1), max(h // 2, 1)
            if base_level <= level <= max_level:
                _upload(2, target, level, internal_format, (w, h), format_, type_, image)
    return 0


def gluBuild2DMipmapLevels(target, internalFormat, width, height, format, type, level, base, max, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    from .mipmap import compute_log
    levels = max(compute_log(width), compute_log(height)) + level
    if not _legal_levels(level, base, max, levels):
        return GLU_INVALID_VALUE
    return _build_2d(target, internalFormat, width, height, (width, height), format, type, level, base, max, data)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if width < 1 or height < 1:
        return GLU_INVALID_VALUE
    with _GLCalls():
        powers = _closest_fit(target, (width, height), internalFormat, format, type)
    from .mipmap import compute_log
    levels = max(compute_log(powers[0]), compute_log(powers[1]))
    return _build_2d(target, internalFormat, width, height, powers, format, type, 0, 0, levels, data)


def _build_3d(target, internal_format, sizes, powers, format_, type_, user_level, base_level, max_level, data):
    """gluBuild3DMipmapLevelsCore: the image scaled to `powers` through the 16-bit intermediate
    (gluScaleImage3D) where it is not that size, then halved in double level by level."""
    import numpy as np
    from . import mipmap
    if type_ == C.GL_BITMAP or type_ in mipmap.PACKED_TYPES:
        raise NotImplementedError("gluBuild3DMipmaps of GL_BITMAP and packed-pixel images")
    levels = max(mipmap.compute_log(p) for p in powers) + user_level
    raw = _glu_bytes(data, 8 if user_level == 0 and max_level == levels else 11)
    w, h, d = sizes
    with _GLCalls() as calls:
        state = GL._ctx().state
        store = state.unpack
        cmpts = mipmap.components(format_, type_)
        image_rows = store.image_height if store.image_height > 0 else h
        per_line = store.row_length if store.row_length > 0 else w
        dtype = np.dtype(mipmap.element_type(type_))
        row = per_line * cmpts * dtype.itemsize
        if row % store.alignment:
            row += store.alignment - row % store.alignment
        slices = [mipmap.user_image(raw[(store.skip_images + k) * image_rows * row:], store, w, h, format_, type_)
                  for k in range(d)]
        image = np.stack(slices)
        calls.store(alignment=1, skip_rows=0, skip_pixels=0, row_length=0, swap_bytes=0, skip_images=0,
                    image_height=0)
        if tuple(sizes) != tuple(powers):
            index = format_ in (C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX)
            filled = mipmap.fill_image(image.reshape(d * h, -1), type_, index).reshape(d, h, -1)
            scaled = mipmap.scale_internal_3d(filled, cmpts, sizes, powers)
            image = mipmap.empty_image(scaled.reshape(powers[2] * powers[1], -1), type_, index).reshape(
                powers[2], powers[1], -1)
        w, h, d = powers
        for level in range(user_level, levels + 1):
            if level > user_level:
                image = mipmap.halve_3d(image.reshape(d, h, w, cmpts)).reshape(max(d // 2, 1), max(h // 2, 1), -1)
                w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
            if base_level <= level <= max_level:
                _upload(3, target, level, internal_format, (w, h, d), format_, type_, image)
    return 0


def gluBuild3DMipmapLevels(target, internalFormat, width, height, depth, format, type, level, base, max, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if min(width, height, depth) < 1:
        return GLU_INVALID_VALUE
    from .mipmap import compute_log
    levels = max(compute_log(width), compute_log(height), compute_log(depth)) + level
    if not _legal_levels(level, base, max, levels):
        return GLU_INVALID_VALUE
    return _build_3d(target, internalFormat, (width, height, depth), (width, height, depth), format, type,
                     level, base, max, data)


def gluBuild3DMipmaps(target, internalFormat, width, height, depth, format, type, data):
    code = _mipmap_args(format, type)
    if code:
        return code
    if min(width, height, depth) < 1:
        return GLU_INVALID_VALUE
    with _GLCalls():
        powers = _closest_fit(target, (width, height, depth), internalFormat, format, type)
    from .mipmap import compute_log
    levels = max(compute_log(p) for p in powers)
    return _build_3d(target, internalFormat, (width, height, depth), powers, format, type, 0, 0, levels, data)


# -- projection: gluProject, gluUnProject, gluPickMatrix -----------------------------------------

def _matrices(model, proj, view):
    """PyOpenGL's defaults: the current modelview, projection and viewport. The matrices as
    column-major 4x4 doubles (M @ v transforms), the viewport as four ints."""
    import numpy as np
    model = GL.glGetDoublev(C.GL_MODELVIEW_MATRIX) if model is None else model
    proj = GL.glGetDoublev(C.GL_PROJECTION_MATRIX) if proj is None else proj
    view = GL.glGetIntegerv(C.GL_VIEWPORT) if view is None else view
    as_matrix = lambda m: np.asarray(m, dtype=np.float64).reshape(4, 4).T     # noqa: E731
    return as_matrix(model), as_matrix(proj), [int(v) for v in np.asarray(view).reshape(-1)[:4]]


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """(winX, winY, winZ) as libGLU computes them in double; ValueError where the clip w is 0
    (PyOpenGL's 'Projection failed!')."""
    import numpy as np
    model, proj, view = _matrices(model, proj, view)
    clip = proj @ (model @ np.array([objX, objY, objZ, 1.0], dtype=np.float64))
    if clip[3] == 0.0:
        raise ValueError("Projection failed!")
    ndc = clip[:3] / clip[3] * 0.5 + 0.5
    return (float(ndc[0] * view[2] + view[0]), float(ndc[1] * view[3] + view[1]), float(ndc[2]))


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """(objX, objY, objZ): the window point through the inverse of projection x modelview, as
    libGLU; ValueError where that is singular or w comes out 0."""
    import numpy as np
    model, proj, view = _matrices(model, proj, view)
    try:
        inverse = np.linalg.inv(proj @ model)
    except np.linalg.LinAlgError:
        raise ValueError("Projection failed!") from None
    ndc = np.array([(winX - view[0]) / view[2], (winY - view[1]) / view[3], winZ, 1.0], dtype=np.float64)
    ndc[:3] = ndc[:3] * 2 - 1
    obj = inverse @ ndc
    if obj[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(v) for v in obj[:3] / obj[3])


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0, far=1.0):
    """(objX, objY, objZ, objW): the window point with clip w `clipW` and depth range near..far
    through the inverse of projection x modelview, as libGLU; ValueError where that is singular
    or w comes out 0. (PyOpenGL 3.1.10's wrapper of this call hands libGLU too few arguments and
    always raises TypeError; this is the call it means to make.)"""
    import numpy as np
    model, proj, view = _matrices(model, proj, view)
    try:
        inverse = np.linalg.inv(proj @ model)
    except np.linalg.LinAlgError:
        raise ValueError("Projection failed!") from None
    window = np.array([(winX - view[0]) / view[2], (winY - view[1]) / view[3],
                       (winZ - near) / (far - near), clipW], dtype=np.float64)
    window[:3] = window[:3] * 2 - 1
    obj = inverse @ window
    if obj[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(v) for v in obj)


def gluPickMatrix(x, y, delX, delY, viewport):
    """Restricts drawing to a delX x delY region about (x, y): libGLU's translate and scale
    (nothing for a non-positive size)."""
    if delX <= 0 or delY <= 0:
        return
    view = [int(v) for v in viewport][:4]
    GL.glTranslatef((view[2] - 2 * (x - view[0])) / delX, (view[3] - 2 * (y - view[1])) / delY, 0)
    GL.glScalef(view[2] / delX, view[3] / delY, 1.0)


# -- strings --------------------------------------------------------------------------------------

_ERROR_STRINGS = {
    C.GL_NO_ERROR: b"no error", C.GL_INVALID_ENUM: b"invalid enumerant",
    C.GL_INVALID_VALUE: b"invalid value", C.GL_INVALID_OPERATION: b"invalid operation",
    C.GL_STACK_OVERFLOW: b"stack overflow", C.GL_STACK_UNDERFLOW: b"stack underflow",
    C.GL_OUT_OF_MEMORY: b"out of memory", C.GL_TABLE_TOO_LARGE: b"table too large",
    0x0506: b"invalid framebuffer operation",      # GL_INVALID_FRAMEBUFFER_OPERATION
    C.GLU_INVALID_ENUM: b"invalid enumerant", C.GLU_INVALID_VALUE: b"invalid value",
    C.GLU_OUT_OF_MEMORY: b"out of memory", C.GLU_INCOMPATIBLE_GL_VERSION: b"incompatible gl version",
    C.GLU_INVALID_OPERATION: b"invalid operation",
}


# libGLU's texts for NURBS's codes (GLU_NURBS_ERROR1..37); the tessellator's come from glu_tess
_ERROR_STRINGS.update({
    100251: b'spline order un-supported',
    100252: b'too few knots',
    100253: b'valid knot range is empty',
    100254: b'decreasing knot sequence knot',
    100255: b'knot multiplicity greater than order of spline',
    100256: b'gluEndCurve() must follow gluBeginCurve()',
    100257: b'gluBeginCurve() must precede gluEndCurve()',
    100258: b'missing or extra geometric data',
    100259: b"can't draw piecewise linear trimming curves",
    100260: b'missing or extra domain data',
    100261: b'missing or extra domain data',
    100262: b'gluEndTrim() must precede gluEndSurface()',
    100263: b'gluBeginSurface() must precede gluEndSurface()',
    100264: b'curve of improper type passed as trim curve',
    100265: b'gluBeginSurface() must precede gluBeginTrim()',
    100266: b'gluEndTrim() must follow gluBeginTrim()',
    100267: b'gluBeginTrim() must precede gluEndTrim()',
    100268: b'invalid or missing trim curve',
    100269: b'gluBeginTrim() must precede gluPwlCurve()',
    100270: b'piecewise linear trimming curve referenced twice',
    100271: b'piecewise linear trimming curve and nurbs curve mixed',
    100272: b'improper usage of trim data type',
    100273: b'nurbs curve referenced twice',
    100274: b'nurbs curve and piecewise linear trimming curve mixed',
    100275: b'nurbs surface referenced twice',
    100276: b'invalid property',
    100277: b'gluEndSurface() must follow gluBeginSurface()',
    100278: b'intersecting or misoriented trim curves',
    100279: b'intersecting trim curves',
    100280: b'UNUSED',
    100281: b'unconnected trim curves',
    100282: b'unknown knot error',
    100283: b'negative vertex count encountered',
    100284: b'negative byte-stride encounteed',
    100285: b'unknown type descriptor',
    100286: b'null control point reference',
    100287: b'duplicate point on piecewise linear trimming curve',
})


def gluErrorString(errCode):
    """libGLU's text for a GL or GLU error code, the tessellator's and NURBS's included (unknown
    codes give None)."""
    return _ERROR_STRINGS.get(errCode)


def gluGetString(name):
    """libGLU 9.0.2's answers: GLU_VERSION 1.3; GLU_EXTENSIONS the NURBS tessellator callbacks
    (GLU_NURBS_MODE) and the object-space sampling methods, both built (softrender/glu_nurbs.py).
    Another name gives None."""
    return {C.GLU_VERSION: b"1.3",
            C.GLU_EXTENSIONS: b"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess "}.get(name)


def gluCheckExtension(extName, extString):
    """Whether extName is one of the space-separated names of extString."""
    as_bytes = lambda s: s.encode() if isinstance(s, str) else bytes(s)     # noqa: E731
    return as_bytes(extName) in as_bytes(extString).split()


# Arguments as PyOpenGL's ctypes layer converts them (ctypes.ArgumentError for a wrong type),
# None where PyOpenGL converts a parameter itself (image data, viewports).
_D, _E, _I, _S = _arguments.GLdouble, _arguments.GLenum, _arguments.GLint, _arguments.GLsizei
_arguments.apply_signatures(globals(), {
    "gluOrtho2D": (_D,) * 4, "gluPerspective": (_D,) * 4, "gluLookAt": (_D,) * 9,
    "gluPickMatrix": (_D,) * 4 + (None,), "gluErrorString": (_E,), "gluGetString": (_E,),
    "gluScaleImage": (_E, _S, _S, _E, None, _S, _S, _E, None),
    "gluBuild1DMipmaps": (_E, _I, _S, _E, _E, None),
    "gluBuild2DMipmaps": (_E, _I, _S, _S, _E, _E, None),
    "gluBuild3DMipmaps": (_E, _I, _S, _S, _S, _E, _E, None),
    "gluBuild1DMipmapLevels": (_E, _I, _S, _E, _E, _I, _I, _I, None),
    "gluBuild2DMipmapLevels": (_E, _I, _S, _S, _E, _E, _I, _I, _I, None),
    "gluBuild3DMipmapLevels": (_E, _I, _S, _S, _S, _E, _E, _I, _I, _I, None),
})

from .glu_nurbs import *  # noqa: E402,F401,F403
from .glu_quadrics import *  # noqa: F401,F403,E402
from .glu_tess import *  # noqa: E402,F401,F403  (the tessellator: softrender/glu_tess/)
from .glu_tess import ERROR_STRINGS as _TESS_ERROR_STRINGS  # noqa: E402
_ERROR_STRINGS.update(_TESS_ERROR_STRINGS)
_arguments.apply_signatures(globals(), {       # the object itself is checked by each call
    "gluTessNormal": (None, _D, _D, _D), "gluTessProperty": (None, _E, _D), "gluNextContour": (None, _E),
    "gluNurbsProperty": (None, _E, _arguments.GLfloat),
})


# The rest of PyOpenGL's OpenGL.GLU: its enumerants, and a not-built stand-in for each other call
from . import pyopengl_names as _names  # noqa: E402
from . import not_built as _not_built  # noqa: E402
for _name, _value in _names.GLU_ENUMERANTS.items():
    globals().setdefault(_name, _value)
_not_built.fill(globals(), _names.GLU_FUNCTIONS)

__all__ = [name for name in globals() if name.startswith(("glu", "GLU_"))]
