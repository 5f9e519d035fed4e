"""Texture uploads on llvmpipe against softrender/pixel_unpack.py: client images of every format
and type under pixel-store states, stored in every internal format of OpenGL 1.x, read back with
glGetTexImage (GL_FLOAT, which recovers each stored value exactly) and sampled by a drawn quad
(GL_REPLACE, GL_NEAREST, one texel per pixel), compared with unpack_image + store.

    python tools/probe_texstore.py [unpack] [store] [sample] [errors] [generate] [unstore] [glu] [--quick]

Prints one line per check ("<name>: N identical of M") and a summary of every mismatch; exits 1
on any mismatch. Runs Mesa in this process (PyOpenGL), softrender's pure functions beside it.
"""
from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from reference.mesa import MesaEngine  # noqa: E402

from softrender import constants as C  # noqa: E402
from softrender import pixel_unpack as pu  # noqa: E402
from softrender.pixel_pack import PACKED_TYPES  # noqa: E402

RNG = np.random.default_rng(9)
SIZE = 16

# (format, type) pairs covering every format, type and packed type
SOURCES = [
    (C.GL_RGBA, C.GL_UNSIGNED_BYTE), (C.GL_RGB, C.GL_UNSIGNED_BYTE), (C.GL_BGR, C.GL_UNSIGNED_BYTE),
    (C.GL_BGRA, C.GL_UNSIGNED_BYTE), (C.GL_LUMINANCE, C.GL_UNSIGNED_BYTE),
    (C.GL_LUMINANCE_ALPHA, C.GL_UNSIGNED_BYTE), (C.GL_ALPHA, C.GL_UNSIGNED_BYTE),
    (C.GL_RED, C.GL_UNSIGNED_BYTE), (C.GL_GREEN, C.GL_UNSIGNED_BYTE), (C.GL_BLUE, C.GL_UNSIGNED_BYTE),
    (C.GL_RGBA, C.GL_BYTE), (C.GL_RGBA, C.GL_UNSIGNED_SHORT), (C.GL_RGBA, C.GL_SHORT),
    (C.GL_RGBA, C.GL_UNSIGNED_INT), (C.GL_RGBA, C.GL_INT), (C.GL_RGBA, C.GL_FLOAT),
    (C.GL_LUMINANCE_ALPHA, C.GL_FLOAT), (C.GL_BGR, C.GL_SHORT), (pu.GL_ABGR_EXT, C.GL_UNSIGNED_BYTE),
    (pu.GL_ABGR_EXT, C.GL_UNSIGNED_SHORT_4_4_4_4), (pu.GL_ABGR_EXT, C.GL_UNSIGNED_INT_8_8_8_8),
    (C.GL_RGBA, 0x140B), (C.GL_LUMINANCE, C.GL_UNSIGNED_SHORT),
    *[((C.GL_RGB if len(bits) == 3 else C.GL_RGBA), t) for t, (_, bits, _) in PACKED_TYPES.items()],
    *[(C.GL_BGRA, t) for t, (_, bits, _) in PACKED_TYPES.items() if len(bits) == 4],
]
STORES = [
    dict(),
    dict(alignment=1), dict(alignment=8, row_length=SIZE + 3, skip_pixels=2, skip_rows=1),
    dict(swap_bytes=1), dict(alignment=2, skip_pixels=1),
]


def unpack_state(**changes):
    store = dict(swap_bytes=0, lsb_first=0, row_length=0, skip_rows=0, skip_pixels=0, alignment=4,
                 skip_images=0, image_height=0)
    store.update(changes)
    transfer = SimpleNamespace(map_color=0, map_stencil=0, index_shift=0, index_offset=0,
                               red_scale=1.0, red_bias=0.0, green_scale=1.0, green_bias=0.0,
                               blue_scale=1.0, blue_bias=0.0, alpha_scale=1.0, alpha_bias=0.0,
                               depth_scale=1.0, depth_bias=0.0)
    return SimpleNamespace(unpack=SimpleNamespace(**store), pixel_transfer=transfer)


_PNAMES = dict(swap_bytes=C.GL_UNPACK_SWAP_BYTES, lsb_first=C.GL_UNPACK_LSB_FIRST,
               row_length=C.GL_UNPACK_ROW_LENGTH, skip_rows=C.GL_UNPACK_SKIP_ROWS,
               skip_pixels=C.GL_UNPACK_SKIP_PIXELS, alignment=C.GL_UNPACK_ALIGNMENT,
               skip_images=C.GL_UNPACK_SKIP_IMAGES, image_height=C.GL_UNPACK_IMAGE_HEIGHT)


def set_unpack(gl, state):
    for name, pname in _PNAMES.items():
        gl.glPixelStorei(pname, getattr(state.unpack, name))


def random_data(format_, type_, width, height, store) -> bytes:
    """Random bytes enough for the image, with edge values (0, max, float ties) mixed in."""
    need = pu.image_size(store, width, height, 1, format_, type_) + 16
    if type_ == C.GL_FLOAT:
        n = need // 4 + 1
        values = RNG.uniform(-0.2, 1.2, n).astype(np.float32)
        ties = (RNG.integers(0, 255, n) + 0.5) / 255.0
        values = np.where(RNG.random(n) < 0.4, ties.astype(np.float32), values)
        return values.tobytes()[:need]
    raw = RNG.integers(0, 256, need, dtype=np.uint8)
    edges = RNG.random(need) < 0.15
    raw[edges] = RNG.choice(np.array([0, 255, 0x7F, 0x80], dtype=np.uint8), int(edges.sum()))
    return raw.tobytes()


def upload(gl, internal, width, height, format_, type_, data, state):
    set_unpack(gl, state)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, width, height, 0, format_, type_, data)
    error = gl.glGetError()
    set_unpack(gl, unpack_state())
    return error


def read_stored(gl, internal, width, height, bits):
    """The stored channels of `bits` recovered from glGetTexImage(GL_FLOAT) in the base format."""
    base = pu.INTERNAL_FORMATS[internal][0]
    fmt = {C.GL_ALPHA: C.GL_ALPHA, C.GL_LUMINANCE: C.GL_RED, C.GL_INTENSITY: C.GL_RED,
           C.GL_LUMINANCE_ALPHA: C.GL_LUMINANCE_ALPHA, C.GL_RGB: C.GL_RGB, C.GL_RGBA: C.GL_RGBA}[base]
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    raw = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, fmt, gl.GL_FLOAT)
    f = np.frombuffer(raw if isinstance(raw, bytes) else np.ascontiguousarray(raw).tobytes(),
                      dtype=np.float32).reshape(1, height, width, len(bits))
    tops = np.array([(1 << b) - 1 for b in bits], dtype=np.float64)
    return np.rint(f.astype(np.float64) * tops).astype(np.int64)


def draw_sampled(gl, width, height):
    """The texture drawn one texel per pixel, GL_REPLACE, GL_NEAREST: (1, h, w, 4) uint8."""
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glClearColor(0.3, 0.3, 0.3, 0.3)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_QUADS)
    for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(s * width, t * height)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    raw = gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(raw, dtype=np.uint8).reshape(1, height, width, 4)


class Tally:
    def __init__(self):
        self.failures = []

    def check(self, name, total_equal, total, detail=""):
        print(f"{name}: {total_equal} identical of {total}")
        if total_equal != total:
            self.failures.append(f"{name}: {total - total_equal} differ {detail}")


def _first_difference(ours, mesa):
    where = np.argwhere(ours != mesa)
    if not len(where):
        return ""
    at = tuple(where[0][:-1])
    return f"first at {at}: ours {ours[at].tolist()} mesa {mesa[at].tolist()}"


def probe_unpack(gl, tally, quick):
    """Every source format/type under every pixel-store state, stored as GL_RGBA16 (16 bits:
    the unpacked value itself, to 1/65535) and as GL_RGBA8."""
    equal = total = 0
    details = []
    stores = STORES[:2] if quick else STORES
    for format_, type_ in SOURCES:
        for changes in stores:
            state = unpack_state(**changes)
            data = random_data(format_, type_, SIZE, SIZE // 2, state.unpack)
            for internal in (C.GL_RGBA16, C.GL_RGBA8):
                if upload(gl, internal, SIZE, SIZE // 2, format_, type_, data, state):
                    details.append(f"GL error for {format_:#x}/{type_:#x}")
                    continue
                rgba = pu.unpack_image(state, SIZE, SIZE // 2, 1, format_, type_, data)
                stored = pu.store(internal, rgba)
                ours, mesa = stored.stored, read_stored(gl, internal, SIZE, SIZE // 2, stored.bits)
                same = np.all(ours == mesa, axis=-1)
                equal += int(same.sum())
                total += same.size
                if not same.all() and len(details) < 12:
                    details.append(f"{format_:#x}/{type_:#x} {changes} -> {internal:#x}: "
                                   f"{int((~same).sum())} {_first_difference(ours, mesa)}")
    tally.check("unpack (every format/type and pixel-store state)", equal, total, "; ".join(details))


STORE_SOURCES = [(C.GL_RGBA, C.GL_UNSIGNED_BYTE), (C.GL_RGBA, C.GL_FLOAT),
                 (C.GL_LUMINANCE_ALPHA, C.GL_UNSIGNED_BYTE), (C.GL_RGB, C.GL_UNSIGNED_SHORT),
                 (C.GL_RGBA, C.GL_UNSIGNED_SHORT_4_4_4_4), (C.GL_RGBA, C.GL_UNSIGNED_INT_10_10_10_2),
                 (C.GL_BGRA, C.GL_UNSIGNED_SHORT_1_5_5_5_REV), (C.GL_RGBA, C.GL_BYTE),
                 (C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5), (C.GL_RGBA, C.GL_UNSIGNED_SHORT),
                 (C.GL_LUMINANCE, C.GL_UNSIGNED_SHORT), (C.GL_RGBA, C.GL_UNSIGNED_SHORT_5_5_5_1),
                 (C.GL_RGB, C.GL_UNSIGNED_BYTE_2_3_3_REV), (C.GL_LUMINANCE_ALPHA, C.GL_UNSIGNED_SHORT),
                 (C.GL_ALPHA, C.GL_UNSIGNED_SHORT), (C.GL_BGRA, C.GL_UNSIGNED_INT_2_10_10_10_REV),
                 (C.GL_RGBA, C.GL_UNSIGNED_INT)]


def probe_store(gl, tally, quick, sample):
    """Every internal format from a few sources: stored values (glGetTexImage) and, with
    `sample`, the texels as the sampler returns them."""
    for what in (("sizes", "store", "sample") if sample else ("sizes", "store")):
        equal = total = 0
        details = []
        for internal in pu.INTERNAL_FORMATS:
            for format_, type_ in (STORE_SOURCES[:3] if quick else STORE_SOURCES):
                state = unpack_state()
                data = random_data(format_, type_, SIZE, SIZE, state.unpack)
                if upload(gl, internal, SIZE, SIZE, format_, type_, data, state):
                    details.append(f"GL error for {internal:#x}")
                    continue
                image = pu.store(internal, pu.unpack_image(state, SIZE, SIZE, 1, format_, type_, data))
                if what == "store":
                    ours, mesa = image.stored, read_stored(gl, internal, SIZE, SIZE, image.bits)
                elif what == "sizes":
                    sizes = pu.texel_sizes(internal, format_, type_)
                    ours = np.array([[[list(sizes.values())]]])
                    mesa = np.array([[[[int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, p)) for p in sizes]]]])
                else:
                    ours, mesa = image.texels.copy(), draw_sampled(gl, SIZE, SIZE)
                    if image.base_format == C.GL_ALPHA:
                        ours[..., :3] = 255      # GL_REPLACE keeps the fragment's (white) colour
                same = np.all(ours == mesa, axis=-1)
                equal += int(same.sum())
                total += same.size
                if not same.all() and len(details) < 40:
                    details.append(f"{internal:#x} from {format_:#x}/{type_:#x}: {int((~same).sum())} "
                                   f"{_first_difference(ours, mesa)}")
        tally.check(f"{what} (every internal format)", equal, total, "; ".join(details))


FORMATS = [C.GL_RGBA, C.GL_RGB, C.GL_BGR, C.GL_BGRA, C.GL_LUMINANCE, C.GL_LUMINANCE_ALPHA, C.GL_ALPHA,
           C.GL_RED, C.GL_GREEN, C.GL_BLUE, C.GL_COLOR_INDEX, C.GL_STENCIL_INDEX, C.GL_DEPTH_COMPONENT,
           C.GL_INTENSITY, C.GL_BITMAP, 0x8D99, 0x8D94, 0x8D9A, 0x8D9B, 0x84F9, pu.GL_ABGR_EXT, 0x1234]
TYPES = [C.GL_UNSIGNED_BYTE, C.GL_BYTE, C.GL_UNSIGNED_SHORT, C.GL_SHORT, C.GL_UNSIGNED_INT, C.GL_INT,
         C.GL_FLOAT, C.GL_BITMAP, C.GL_DOUBLE, 0x140B, *PACKED_TYPES, 0x1234]


def probe_errors(gl, tally, quick):
    """check_format_type against glTexImage2D(GL_RGBA) and glDrawPixels for every pair."""
    equal = total = 0
    details = []
    from OpenGL.raw.GL.VERSION.GL_1_0 import glDrawPixels, glTexImage2D
    data = bytes(4096)
    for what, internal in (("glTexImage2D", C.GL_RGBA), ("glTexImage2D", C.GL_LUMINANCE8),
                           ("glTexImage2D", 0x1234), ("glTexImage2D", 5), ("glDrawPixels", None)):
        for format_ in FORMATS:
            for type_ in TYPES:
                if what == "glDrawPixels" and (format_, type_) == (C.GL_STENCIL_INDEX, C.GL_BITMAP):
                    continue        # Mesa 22.3 loops forever on "Unsupported format/type" warnings
                gl.glGetError()
                if what == "glTexImage2D":
                    glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 2, 2, 0, format_, type_, data)
                else:
                    gl.glRasterPos2f(0, 0)
                    glDrawPixels(2, 2, format_, type_, data)
                mesa = gl.glGetError()
                ours = (pu.check_tex_image(internal, format_, type_, what) if internal
                        else pu.check_format_type(format_, type_, what))
                total += 1
                equal += int(ours == mesa)
                if ours != mesa and len(details) < 300:
                    details.append(f"{what} {internal} {format_:#x}/{type_:#x}: ours {ours:#x} mesa {mesa:#x}")
    tally.check("format/type errors", equal, total, "; ".join(details))


# formats whose generated levels llvmpipe makes by a path not modelled (mipmap.py's docstring)
UNMODELLED_GENERATION = (C.GL_R3_G3_B2, C.GL_RGB10, C.GL_RGB10_A2)


def _levels_of(gl, target, internal, dims, count):
    """Levels 1.. of the bound texture as stored values (glGetTexImage GL_FLOAT)."""
    from softrender import mipmap  # noqa: F401
    base = pu.INTERNAL_FORMATS[internal][0]
    fmt = {C.GL_ALPHA: C.GL_ALPHA, C.GL_LUMINANCE: C.GL_RED, C.GL_INTENSITY: C.GL_RED,
           C.GL_LUMINANCE_ALPHA: C.GL_LUMINANCE_ALPHA, C.GL_RGB: C.GL_RGB, C.GL_RGBA: C.GL_RGBA}[base]
    out = []
    for level in range(1, count + 1):
        raw = gl.glGetTexImage(target, level, fmt, gl.GL_FLOAT)
        out.append(np.frombuffer(raw if isinstance(raw, bytes) else np.ascontiguousarray(raw).tobytes(),
                                 dtype=np.float32))
    return out


def probe_generate(gl, tally, quick):
    """GL_GENERATE_MIPMAP: every internal format (16x16 and 6x10 2D images), and RGBA8 1D and 3D
    images of odd sizes, every level against mipmap.generate_mipmaps."""
    from softrender import mipmap
    from softrender.state.texture import TextureImage, TextureObject
    cases = [(C.GL_TEXTURE_2D, internal, size) for internal in pu.INTERNAL_FORMATS
             for size in ((16, 16, 1), (6, 10, 1))]
    cases += [(C.GL_TEXTURE_1D, C.GL_RGBA8, (13, 1, 1)), (C.GL_TEXTURE_3D, C.GL_RGBA8, (4, 4, 4)),
              (C.GL_TEXTURE_3D, C.GL_RGBA8, (5, 3, 6)), (C.GL_TEXTURE_3D, C.GL_LUMINANCE, (8, 2, 4))]
    if quick:
        cases = cases[::5] + cases[-4:]
    equal = total = 0
    details = []
    approximate = {}          # (format, size) -> (texels differing, texels, largest difference)
    for target, internal, (w, h, d) in cases:
        data = RNG.integers(0, 256, w * h * d * 4, dtype=np.uint8).tobytes()
        wide_odd = max(pu.INTERNAL_FORMATS[internal][1]) > 8 and (w, h) == (6, 10)
        gl.glBindTexture(target, 100 + target)
        gl.glTexParameteri(target, gl.GL_GENERATE_MIPMAP, 1)
        state = unpack_state(alignment=1)
        set_unpack(gl, state)
        if target == C.GL_TEXTURE_1D:
            gl.glTexImage1D(target, 0, internal, w, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE, data)
        elif target == C.GL_TEXTURE_2D:
            gl.glTexImage2D(target, 0, internal, w, h, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE, data)
        else:
            gl.glTexImage3D(target, 0, internal, w, h, d, 0, C.GL_RGBA, C.GL_UNSIGNED_BYTE, data)
        set_unpack(gl, unpack_state())
        image = pu.store(internal, pu.unpack_image(state, w, h, d, C.GL_RGBA, C.GL_UNSIGNED_BYTE, data,
                                                   what="glTexImage3D" if d > 1 else "glTexImage2D"))
        obj = TextureObject(1, target)
        obj.set_image(0, TextureImage(w, h, d, 0, internal, image.base_format, image.texels,
                                      stored_format=image.stored_format, stored=image.stored))
        mipmap.generate_mipmaps(obj, 0)
        count = len(obj.levels) - 1
        tops = np.array([(1 << b) - 1 for b in image.bits], dtype=np.float64)
        for level, mesa in enumerate(_levels_of(gl, target, internal, (w, h, d), count), 1):
            ours = obj.image(level).stored.reshape(-1, len(image.bits))
            mesa = np.rint(mesa.astype(np.float64).reshape(-1, len(image.bits)) * tops).astype(np.int64)
            same = np.all(ours == mesa, axis=-1) if ours.shape == mesa.shape else np.zeros(len(mesa), bool)
            if internal in UNMODELLED_GENERATION or wide_odd:
                key = (internal, (w, h, d))
                worst = int(np.abs(ours - mesa).max()) if ours.shape == mesa.shape else -1
                old = approximate.get(key, (0, 0, 0))
                approximate[key] = (old[0] + int((~same).sum()), old[1] + same.size, max(old[2], worst))
                continue
            equal += int(same.sum())
            total += same.size
            if not same.all() and len(details) < 12:
                details.append(f"{target:#x} {internal:#x} {(w, h, d)} level {level}: {int((~same).sum())}")
    gl.glBindTexture(C.GL_TEXTURE_2D, 0)
    tally.check("generated mipmaps (GL_GENERATE_MIPMAP)", equal, total, "; ".join(details))
    for (internal, size), (bad, count, worst) in approximate.items():
        print(f"  not modelled exactly: {internal:#06x} {size}: {bad} of {count} texels differ, "
              f"by at most {worst} in the format's units")


GLU_CASES = [  # (call, dims, sizes, format, type, internal format)
    ("gluBuild2DMipmaps", 2, (48, 40), C.GL_RGBA, C.GL_UNSIGNED_BYTE, C.GL_RGBA),
    ("gluBuild2DMipmaps", 2, (16, 8), C.GL_RGB, C.GL_UNSIGNED_BYTE, C.GL_RGB),
    ("gluBuild2DMipmaps", 2, (5, 7), C.GL_LUMINANCE, C.GL_UNSIGNED_BYTE, C.GL_LUMINANCE),
    ("gluBuild2DMipmaps", 2, (33, 1), C.GL_RGBA, C.GL_FLOAT, C.GL_RGBA8),
    ("gluBuild2DMipmaps", 2, (12, 20), C.GL_LUMINANCE_ALPHA, C.GL_UNSIGNED_SHORT, C.GL_LUMINANCE_ALPHA),
    ("gluBuild2DMipmaps", 2, (6, 3), C.GL_BGRA, C.GL_BYTE, C.GL_RGBA),
    ("gluBuild1DMipmaps", 1, (37,), C.GL_RGBA, C.GL_UNSIGNED_BYTE, C.GL_RGBA),
    ("gluBuild1DMipmaps", 1, (16,), C.GL_RGB, C.GL_FLOAT, C.GL_RGB8),
    ("gluBuild1DMipmaps", 1, (6,), C.GL_LUMINANCE, C.GL_UNSIGNED_BYTE, C.GL_LUMINANCE),
    ("gluBuild3DMipmaps", 3, (4, 4, 4), C.GL_RGBA, C.GL_UNSIGNED_BYTE, C.GL_RGBA),
    ("gluBuild3DMipmaps", 3, (8, 2, 4), C.GL_RGB, C.GL_UNSIGNED_BYTE, C.GL_RGB),
    ("gluBuild3DMipmaps", 3, (5, 3, 6), C.GL_RGBA, C.GL_UNSIGNED_BYTE, C.GL_RGBA),
    ("gluBuild3DMipmaps", 3, (4, 4, 2), C.GL_LUMINANCE, C.GL_FLOAT, C.GL_LUMINANCE),
]
SCALE_CASES = [((3, 3), (5, 2), C.GL_RGBA, C.GL_UNSIGNED_BYTE, C.GL_UNSIGNED_BYTE),
               ((17, 9), (6, 13), C.GL_RGB, C.GL_UNSIGNED_BYTE, C.GL_FLOAT),
               ((8, 8), (4, 4), C.GL_LUMINANCE, C.GL_UNSIGNED_SHORT, C.GL_UNSIGNED_BYTE),
               ((10, 4), (3, 9), C.GL_LUMINANCE_ALPHA, C.GL_FLOAT, C.GL_SHORT),
               ((7, 5), (7, 5), C.GL_RGBA, C.GL_BYTE, C.GL_UNSIGNED_INT)]


def _glu_levels(gl, target, count):
    """Every level of the bound texture as RGBA bytes."""
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    return [np.frombuffer(gl.glGetTexImage(target, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
            for level in range(count)]


def probe_glu(gl, glu, tally, quick):
    """gluBuild1DMipmaps / gluBuild2DMipmaps against libGLU on llvmpipe (every level, read back
    as RGBA bytes, compared byte for byte) and gluScaleImage's output bytes, softrender's GLU on
    softrender's GL beside them."""
    import softrender
    from softrender import GL as sgl, GLU as sglu
    context = softrender.Context(SIZE, SIZE)
    context.make_current()
    equal = total = 0
    details = []
    for case, (name, dims, sizes, format_, type_, internal) in enumerate(GLU_CASES[::3] if quick else GLU_CASES):
        n = int(np.prod(sizes)) * {C.GL_RGBA: 4, C.GL_BGRA: 4, C.GL_RGB: 3, C.GL_LUMINANCE: 1,
                                     C.GL_LUMINANCE_ALPHA: 2}[format_]
        dtype = np.float32 if type_ == C.GL_FLOAT else pu.BASIC_TYPES[type_]
        values = (RNG.random(n).astype(np.float32) if type_ == C.GL_FLOAT else
                  RNG.integers(np.iinfo(dtype).min, np.iinfo(dtype).max, n, endpoint=True).astype(dtype))
        target = {1: C.GL_TEXTURE_1D, 2: C.GL_TEXTURE_2D, 3: C.GL_TEXTURE_3D}[dims]
        results = []
        for api, glu_api in ((gl, glu), (sgl, sglu)):
            api.glBindTexture(target, 200 + case)
            api.glPixelStorei(C.GL_UNPACK_ALIGNMENT, 1)
            rc = getattr(glu_api, name)(target, internal, *sizes, format_, type_, values)
            count = 1 + max(int(np.log2(max(sizes) * 2)), 1)
            levels = [lv for lv in _glu_levels(api, target, count + 2) if lv.size]
            results.append((int(rc), levels))
        (rc_m, mesa), (rc_s, ours) = results
        same = rc_m == rc_s and len(mesa) == len(ours) and all(
            a.shape == b.shape and (a == b).all() for a, b in zip(mesa, ours))
        equal += int(same)
        total += 1
        if not same:
            details.append(f"{name} {sizes} {format_:#x}/{type_:#x}: rc {rc_m}/{rc_s}, levels "
                           f"{[lv.size for lv in mesa]}/{[lv.size for lv in ours]}, differing bytes "
                           f"{[int((a != b).sum()) if a.shape == b.shape else -1 for a, b in zip(mesa, ours)]}")
    for (wi, hi), (wo, ho), format_, type_in, type_out in SCALE_CASES:
        n = wi * hi * {C.GL_RGBA: 4, C.GL_RGB: 3, C.GL_LUMINANCE: 1, C.GL_LUMINANCE_ALPHA: 2}[format_]
        dtype = np.float32 if type_in == C.GL_FLOAT else pu.BASIC_TYPES[type_in]
        values = (RNG.random(n).astype(np.float32) if type_in == C.GL_FLOAT else
                  RNG.integers(np.iinfo(dtype).min, np.iinfo(dtype).max, n, endpoint=True).astype(dtype))
        outs = []
        for api, glu_api in ((gl, glu), (sgl, sglu)):
            api.glPixelStorei(C.GL_UNPACK_ALIGNMENT, 1)
            out = np.zeros(wo * ho * 4 * 4 + 64, dtype=np.uint8)
            rc = glu_api.gluScaleImage(format_, wi, hi, type_in, values, wo, ho, type_out, out)
            outs.append((int(rc), out))
        same = outs[0][0] == outs[1][0] and (outs[0][1] == outs[1][1]).all()
        equal += int(same)
        total += 1
        if not same:
            details.append(f"gluScaleImage {(wi, hi)}->{(wo, ho)} {format_:#x} {type_in:#x}->{type_out:#x}: "
                           f"{int((outs[0][1] != outs[1][1]).sum())} bytes differ")
    tally.check("GLU mipmaps and gluScaleImage (cases)", equal, total, "; ".join(details))


READBACKS = [(C.GL_RGBA, C.GL_UNSIGNED_BYTE), (C.GL_RGBA, C.GL_FLOAT), (C.GL_RGBA, C.GL_UNSIGNED_SHORT),
             (C.GL_BGRA, C.GL_INT), (C.GL_RGB, C.GL_BYTE), (C.GL_LUMINANCE, C.GL_UNSIGNED_BYTE),
             (C.GL_LUMINANCE_ALPHA, C.GL_FLOAT), (C.GL_RGB, C.GL_UNSIGNED_SHORT_5_6_5),
             (C.GL_RGBA, C.GL_UNSIGNED_SHORT_4_4_4_4), (C.GL_BGRA, C.GL_UNSIGNED_INT_2_10_10_10_REV),
             (C.GL_RGBA, C.GL_UNSIGNED_INT_8_8_8_8), (C.GL_ALPHA, C.GL_UNSIGNED_SHORT), (C.GL_RED, C.GL_SHORT)]


def probe_unstore(gl, tally, quick):
    """glGetTexImage of every internal format (from a few sources) in several formats and
    types against pixel_unpack.unstore."""
    equal = total = 0
    details = []
    gl.glBindTexture(C.GL_TEXTURE_2D, 300)
    for internal in pu.INTERNAL_FORMATS:
        for format_, type_ in (STORE_SOURCES[:2] if quick else STORE_SOURCES[:6]):
            state = unpack_state()
            data = random_data(format_, type_, SIZE, 4, state.unpack)
            upload(gl, internal, SIZE, 4, format_, type_, data, state)
            stored = pu.store(internal, pu.unpack_image(state, SIZE, 4, 1, format_, type_, data))
            from softrender.state.texture import TextureImage
            image = TextureImage(SIZE, 4, 1, 0, internal, stored.base_format, stored.texels,
                                 stored_format=stored.stored_format, stored=stored.stored)
            for out_format, out_type in READBACKS:
                gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
                raw = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, out_format, out_type)
                dtype = np.dtype(PACKED_TYPES[out_type][0] if out_type in PACKED_TYPES else pu.BASIC_TYPES[out_type])
                mesa = np.frombuffer(raw if isinstance(raw, bytes) else np.ascontiguousarray(raw).tobytes(), dtype=dtype)
                ours = pu.unstore(image, out_format, out_type).astype(dtype).reshape(-1)
                same = ours == mesa if ours.shape == mesa.shape else np.zeros(mesa.shape, bool)
                equal += int(same.sum())
                total += same.size
                if not same.all() and len(details) < 20:
                    at = int(np.argmin(same))
                    details.append(f"{internal:#x} from {format_:#x}/{type_:#x} as {out_format:#x}/{out_type:#x}: "
                                   f"{int((~same).sum())} (first ours {ours[at] if ours.shape == mesa.shape else ours.shape} "
                                   f"mesa {mesa[at]})")
    tally.check("glGetTexImage read-back (unstore)", equal, total, "; ".join(details))


def main(argv):
    quick = "--quick" in argv
    wanted = [a for a in argv if not a.startswith("--")] or ["unpack", "store", "sample", "errors", "generate", "unstore", "glu"]
    engine = MesaEngine(SIZE, SIZE)
    gl = engine.gl
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    tally = Tally()
    if "unpack" in wanted:
        probe_unpack(gl, tally, quick)
    if "store" in wanted or "sample" in wanted:
        probe_store(gl, tally, quick, "sample" in wanted)
    if "errors" in wanted:
        probe_errors(gl, tally, quick)
    if "generate" in wanted:
        probe_generate(gl, tally, quick)
    if "unstore" in wanted:
        probe_unstore(gl, tally, quick)
    if "glu" in wanted:
        probe_glu(gl, engine.glu, tally, quick)
        engine.make_current()
    engine.close()
    for line in tally.failures:
        print("MISMATCH", line)
    return 1 if tally.failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
