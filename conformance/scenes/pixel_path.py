"""The pixel path: the raster position (glRasterPos, glWindowPos) and its queries, glBitmap text,
glDrawPixels of colour, depth and stencil images with glPixelZoom and glPixelTransfer, and
glCopyPixels, all through the fragment stage.

Every scene works in window coordinates (glOrtho(0, W, 0, H, -1, 1)) unless it says otherwise.
The images are made here from formulas (a colour ramp, digit glyphs drawn as seven segments), so
nothing depends on files.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import load_frustum, setup_window

FEATURE = "pixel_path"
W, H = 96, 64
BACKGROUND = (0.1, 0.1, 0.2, 1.0)
RASTER_QUERIES = ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_POSITION_VALID",
                  "GL_CURRENT_RASTER_COLOR", "GL_CURRENT_RASTER_DISTANCE",
                  "GL_CURRENT_RASTER_TEXTURE_COORDS")

# Seven-segment digits: segments a (top), b (top right), c (bottom right), d (bottom),
# e (bottom left), f (top left), g (middle)
SEGMENTS = {0: "abcdef", 1: "bc", 2: "abged", 3: "abgcd", 4: "fgbc", 5: "afgcd", 6: "afgedc",
            7: "abc", 8: "abcdefg", 9: "abcdfg"}
GLYPH_W, GLYPH_H = 8, 13


def _glyph_rows(digit: int) -> np.ndarray:
    """An 8 x 13 glyph of `digit` (1 bits drawn), row 0 at the bottom, as glBitmap reads it."""
    on = SEGMENTS[digit]
    g = np.zeros((GLYPH_H, GLYPH_W), dtype=np.uint8)
    if "d" in on:
        g[1, 2:6] = 1
    if "g" in on:
        g[6, 2:6] = 1
    if "a" in on:
        g[11, 2:6] = 1
    if "e" in on:
        g[2:6, 1] = 1
    if "c" in on:
        g[2:6, 6] = 1
    if "f" in on:
        g[7:11, 1] = 1
    if "b" in on:
        g[7:11, 6] = 1
    return g


def _glyph_bytes(digit: int, lsb_first: bool = False) -> bytes:
    """The glyph packed one byte per row (alignment 1), MSB first unless lsb_first."""
    return np.packbits(_glyph_rows(digit), axis=1, bitorder="little" if lsb_first else "big").tobytes()


def _ramp_image(w: int, h: int, alpha: bool = False) -> bytes:
    """A w x h RGB(A) UNSIGNED_BYTE image: red across, green up, blue in a checker of 2 x 2
    cells, so every texel of a zoomed draw can be told apart."""
    img = np.zeros((h, w, 4 if alpha else 3), dtype=np.uint8)
    for j in range(h):
        for i in range(w):
            img[j, i, :3] = (20 + (235 * i) // max(w - 1, 1), 20 + (235 * j) // max(h - 1, 1),
                             200 if ((i // 2) + (j // 2)) % 2 else 40)
            if alpha:
                img[j, i, 3] = (255 * (i + j)) // (w + h - 2)
    return img.tobytes()


def _setup(gl, depth_test=False):
    setup_window(gl, W, H, BACKGROUND, depth_test=depth_test, depth_func=gl.GL_LESS)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)


def _query_raster(gl):
    for name in RASTER_QUERIES:
        gl.glGetFloatv(getattr(gl, name))


def _text(gl, x, y, digits, colour, lsb_first=False):
    gl.glColor3f(*colour)
    gl.glRasterPos2f(x, y)
    for d in digits:
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, GLYPH_W + 1.0, 0.0, _glyph_bytes(d, lsb_first))


@scene(feature=FEATURE, width=W, height=H)
def pixel_bitmap_text(gl, glu, glut):
    """Bitmap text: the digits 0-9 as 8x13 seven-segment glyphs in three lines and colours (the middle line LSB first, the last with a fractional raster position and origin); each glyph advances the raster position by 9."""
    _setup(gl)
    _text(gl, 2, 48, range(10), (1.0, 1.0, 0.3))
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    _text(gl, 4, 28, (9, 8, 7, 6, 5, 4, 3, 2, 1), (0.3, 1.0, 0.5), lsb_first=True)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    gl.glColor3f(1.0, 0.4, 0.8)
    gl.glRasterPos2f(10.6, 9.4)
    for d in (3, 1, 4, 1, 5):
        gl.glBitmap(GLYPH_W, GLYPH_H, 2.5, 1.5, 9.5, 0.25, _glyph_bytes(d))
    _query_raster(gl)


@scene(feature=FEATURE, width=W, height=H)
def pixel_bitmap_unpack_and_fragments(gl, glu, glut):
    """glBitmap with unpack state: a 12-pixel wide bitmap with alignment 2 (rows of 20 pixels, 4 bytes), skip pixels and rows; then bitmaps through blending, the alpha test, a logic op and the scissor box."""
    _setup(gl)
    bits = np.zeros((10, 20), dtype=np.uint8)
    for j in range(10):
        for i in range(20):
            bits[j, i] = (i * j + i + j) % 3 == 0
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 20)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 3)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    data = np.packbits(np.pad(bits, ((0, 0), (0, 12))), axis=1).tobytes()    # rows of 4 bytes
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRasterPos2i(4, 4)
    gl.glBitmap(12, 7, 0.0, 0.0, 14.0, 0.0, data)
    gl.glColor4f(0.2, 0.9, 0.3, 0.5)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    for k in range(4):
        gl.glRasterPos2i(10 + 3 * k, 20 + 2 * k)
        gl.glBitmap(12, 7, 0.0, 0.0, 0.0, 0.0, data)
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.6)
    gl.glColor4f(1.0, 0.0, 0.0, 0.5)                       # rejected
    gl.glRasterPos2i(40, 4)
    gl.glBitmap(12, 7, 0.0, 0.0, 0.0, 0.0, data)
    gl.glColor4f(1.0, 0.5, 0.0, 0.7)                       # passes
    gl.glRasterPos2i(40, 14)
    gl.glBitmap(12, 7, 0.0, 0.0, 0.0, 0.0, data)
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRasterPos2i(60, 4)
    for k in range(3):
        gl.glBitmap(12, 7, 0.0, 0.0, 4.0, 3.0, data)
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(64, 36, 10, 12)
    gl.glColor3f(0.4, 0.6, 1.0)
    gl.glRasterPos2i(60, 34)
    gl.glBitmap(12, 7, 0.0, 0.0, 0.0, 7.0, data)
    gl.glBitmap(12, 7, 0.0, 0.0, 0.0, 0.0, data)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    _query_raster(gl)


@scene(feature=FEATURE, width=W, height=H)
def pixel_drawpixels_zoom(gl, glu, glut):
    """glDrawPixels of a 10 x 6 RGB ramp (red across, green up, a blue checker) at zoom (1, 1), (2, 2), (-1, 1), (1.5, -0.75), (0.5, 0.5) and (-2, -1.25): each texel covers the window pixels whose centres its zoomed rectangle covers; negative factors mirror."""
    _setup(gl)
    image = _ramp_image(10, 6)
    for (zx, zy), (x, y) in (((1.0, 1.0), (2, 2)), ((2.0, 2.0), (14, 2)), ((-1.0, 1.0), (46, 2)),
                             ((1.5, -0.75), (50.5, 20.5)), ((0.5, 0.5), (70, 3)),
                             ((-2.0, -1.25), (94, 62)), ((1.5, 1.5), (2.4, 30.6))):
        gl.glPixelZoom(zx, zy)
        gl.glRasterPos2f(x, y)
        gl.glDrawPixels(10, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glPixelZoom(1.0, 1.0)
    gl.glGetFloatv(gl.GL_ZOOM_X)
    gl.glGetFloatv(gl.GL_ZOOM_Y)


@scene(feature=FEATURE, width=W, height=H)
def pixel_drawpixels_transfer(gl, glu, glut):
    """glDrawPixels with glPixelTransfer: the RGBA ramp as it is, then with red scale 0.5 and green bias 0.3, with every scale 1.5 and blue bias -0.2 (clamped), and alpha scale 0 with alpha bias 0.6 drawn with blending."""
    _setup(gl)
    image = _ramp_image(20, 14, alpha=True)
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.3)
    gl.glRasterPos2i(26, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    for name in ("GL_RED_SCALE", "GL_GREEN_SCALE", "GL_BLUE_SCALE"):
        gl.glPixelTransferf(getattr(gl, name), 1.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, -0.2)
    gl.glRasterPos2i(50, 2)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    for name in ("GL_RED_SCALE", "GL_GREEN_SCALE", "GL_BLUE_SCALE"):
        gl.glPixelTransferf(getattr(gl, name), 1.0)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 0.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, 0.6)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos2i(20, 30)
    gl.glPixelZoom(2.0, 2.0)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glPixelZoom(1.0, 1.0)
    gl.glDisable(gl.GL_BLEND)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, 0.0)


@scene(feature=FEATURE, width=W, height=H)
def pixel_drawpixels_depth_test(gl, glu, glut):
    """A triangle whose depth runs from near (left) to far (right), then images drawn over it at raster depths 0.3, 0.5 and 0.7 with GL_LESS: each image shows only where it is nearer than the triangle."""
    _setup(gl, depth_test=True)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(0.9, 0.8, 0.2)
    gl.glVertex3f(2.0, 2.0, 0.9)
    gl.glVertex3f(94.0, 10.0, -0.9)
    gl.glVertex3f(30.0, 62.0, 0.0)
    gl.glEnd()
    image = _ramp_image(24, 20)
    for k, z in enumerate((0.3, 0.5, 0.7)):
        gl.glRasterPos3f(6.0 + 30.0 * k, 14.0 + 4.0 * k, 1.0 - 2.0 * z)    # window depth z
        gl.glDrawPixels(24, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    _query_raster(gl)


@scene(feature=FEATURE, width=W, height=H)
def pixel_depth_and_stencil_images(gl, glu, glut):
    """glDrawPixels of a GL_DEPTH_COMPONENT ramp (float) zoomed 2x, in the raster colour, then a quad at depth 0.5 that the test hides where the ramp is nearer; a GL_STENCIL_INDEX image (zoom 1.5, write mask 0x0F, the stencil test ignored by the draw) that a full-window quad drawn with GL_EQUAL 5 reveals."""
    _setup(gl, depth_test=True)
    gl.glClearStencil(0)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)
    ramp = np.array([[(i + 2 * j) / 40.0 for i in range(20)] for j in range(10)], dtype=np.float32)
    gl.glColor4f(0.3, 0.9, 0.9, 1.0)
    gl.glRasterPos2i(4, 4)
    gl.glPixelZoom(2.0, 2.0)
    gl.glDrawPixels(20, 10, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, ramp.tobytes())
    gl.glPixelZoom(1.0, 1.0)
    gl.glColor3f(0.9, 0.3, 0.2)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.0, 0.0), (60.0, 0.0), (60.0, 30.0), (0.0, 30.0)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    indices = bytes((i + j) % 8 for j in range(12) for i in range(16))
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_NEVER, 0, 0xFF)       # glDrawPixels of stencil ignores the test
    gl.glStencilMask(0x0F)
    gl.glRasterPos2i(50, 30)
    gl.glPixelZoom(1.5, 1.5)
    gl.glDrawPixels(16, 12, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, indices)
    gl.glPixelZoom(1.0, 1.0)
    gl.glStencilMask(0xFF)
    gl.glStencilFunc(gl.GL_EQUAL, 5, 0xFF)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.0, 0.0), (96.0, 0.0), (96.0, 64.0), (0.0, 64.0)):
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glReadPixels(50, 30, 24, 18, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE)


@scene(feature=FEATURE, width=W, height=H)
def pixel_copy_zoom_overlap(gl, glu, glut):
    """glCopyPixels: a shaded triangle copied onto an overlapping place (the source is read first), copied again with zoom (2, 0.5) and (-1, 1), with a red scale of 0.5, and its depth copied (GL_DEPTH) under a quad drawn with GL_LESS."""
    _setup(gl, depth_test=True)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1.0, 0.2, 0.2)
    gl.glVertex3f(2.0, 2.0, 0.5)
    gl.glColor3f(0.2, 1.0, 0.2)
    gl.glVertex3f(26.0, 4.0, -0.5)
    gl.glColor3f(0.2, 0.2, 1.0)
    gl.glVertex3f(10.0, 24.0, 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glRasterPos2i(12, 8)
    gl.glCopyPixels(0, 0, 28, 26, gl.GL_COLOR)
    gl.glPixelZoom(2.0, 0.5)
    gl.glRasterPos2i(40, 2)
    gl.glCopyPixels(0, 0, 28, 26, gl.GL_COLOR)
    gl.glPixelZoom(-1.0, 1.0)
    gl.glRasterPos2i(94, 20)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glCopyPixels(0, 0, 28, 26, gl.GL_COLOR)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glRasterPos2i(2, 36)
    gl.glCopyPixels(0, 0, 28, 26, gl.GL_DEPTH)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0.0, 34.0), (36.0, 34.0), (36.0, 64.0), (0.0, 64.0)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


@scene(feature=FEATURE, width=W, height=H)
def pixel_raster_invalid(gl, glu, glut):
    """Raster positions outside the view volume (beside it, behind the near plane, beyond far, cut by a user clip plane) are invalid: the bitmaps and images after them draw nothing and glBitmap does not move them; glWindowPos makes the position valid again; the queries after each."""
    _setup(gl)
    image = _ramp_image(8, 8)
    glyph = _glyph_bytes(8)
    gl.glColor3f(1.0, 1.0, 1.0)
    for x, y, z in ((-5.0, 10.0, 0.0), (10.0, 70.0, 0.0), (10.0, 10.0, 1.5), (10.0, 10.0, -1.5)):
        gl.glRasterPos3f(x, y, z)
        gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION_VALID)
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 5.0, 5.0, glyph)
        gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
        _query_raster(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.0, 0.0, -40.0))      # keeps x >= 40
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glRasterPos2f(30.0, 20.0)
    gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION_VALID)
    gl.glRasterPos2f(50.0, 20.0)
    gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glRasterPos2f(-20.0, -20.0)
    gl.glWindowPos2i(4, 40)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION_VALID)
    gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 10.0, 0.0, glyph)
    gl.glWindowPos3f(20.5, 40.25, 0.75)
    gl.glDrawPixels(8, 8, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    _query_raster(gl)


@scene(feature=FEATURE, width=W, height=H)
def pixel_raster_lit_fogged(gl, glu, glut):
    """The raster colour lit (a white light on a red material, two normals) and drawn by bitmaps; glRasterPos under a perspective projection; bitmaps and an image under linear fog (llvmpipe gives pixel fragments a fog coordinate of 0) and with glWindowPos; the raster colour, distance and position queried."""
    _setup(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.2, 0.2, 0.4, 1.0))
    glyph = _glyph_bytes(0)
    for k, normal in enumerate(((0.0, 0.0, 1.0), (0.7, 0.0, 0.7), (0.0, -1.0, 0.0))):
        gl.glNormal3f(*normal)
        gl.glRasterPos2i(4 + 10 * k, 4)
        gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR)
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, glyph)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, -10.0)
    gl.glFogf(gl.GL_FOG_END, 30.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.0, 1.0, 0.0, 1.0))
    gl.glColor3f(1.0, 0.0, 0.5)
    gl.glRasterPos3f(40.0, 4.0, 0.5)
    gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, glyph)
    gl.glWindowPos3f(50.0, 4.0, 0.2)
    gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, glyph)
    gl.glRasterPos2i(60, 4)
    gl.glDrawPixels(10, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _ramp_image(10, 6))
    _query_raster(gl)
    gl.glDisable(gl.GL_FOG)
    load_frustum(gl, -1.0, 1.0, -0.75, 0.75, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.3, -0.1, -3.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glColor3f(0.6, 0.8, 1.0)
    for k in range(4):
        gl.glRasterPos4f(-1.0 + 0.6 * k, 0.5, 0.2 * k, 1.0 + 0.25 * k)
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, _glyph_bytes(k + 1))
        _query_raster(gl)
    gl.glLoadIdentity()


@scene(feature=FEATURE, width=W, height=H)
def pixel_raster_queries(gl, glu, glut):
    """The raster state in every glGet form after glRasterPos (2, 3, 4 components; s, i, f, d; vector forms) and glWindowPos (z clamped into the depth range), with a depth range of (0.2, 0.8) and an offset viewport."""
    _setup(gl)
    gl.glViewport(8, 4, 80, 56)
    gl.glDepthRange(0.2, 0.8)
    gl.glColor4f(0.25, 0.5, 0.75, 0.6)
    forms = ("glGetFloatv", "glGetIntegerv", "glGetDoublev", "glGetBooleanv")
    calls = ((gl.glRasterPos2s, (3, 4)), (gl.glRasterPos3i, (10, 20, 0)),
             (gl.glRasterPos4f, (12.5, 30.25, 0.5, 2.0)), (gl.glRasterPos3d, (40.1, 50.2, -0.3)),
             (gl.glRasterPos2fv, ((60.5, 10.5),)), (gl.glRasterPos3iv, ((7, 8, 0),)),
             (gl.glWindowPos2i, (5, 6)), (gl.glWindowPos3f, (70.5, 60.25, 1.5)),
             (gl.glWindowPos3dv, ((1.0, 2.0, -0.5),)), (gl.glWindowPos2sv, ((9, 10),)))
    for func, args in calls:
        func(*args)
        for form in forms:
            for name in RASTER_QUERIES:
                getattr(gl, form)(getattr(gl, name))
    gl.glGetError()
    gl.glViewport(0, 0, W, H)
    gl.glDepthRange(0.0, 1.0)
    gl.glRasterPos2i(40, 30)
    gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, _glyph_bytes(7))


@scene(feature=FEATURE, width=32, height=32)
def pixel_errors(gl, glu, glut):
    """Mesa's errors of the pixel path: every call inside glBegin/glEnd, negative sizes (GL_INVALID_VALUE before an enum is checked), unknown formats and types, GL_BITMAP with a colour format, a packed type that does not fit, an integer format, glCopyPixels of a bad type; each followed by glGetError; a bitmap drawn at the end."""
    setup_window(gl, 32, 32, BACKGROUND)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glGetError()
    px = bytes(64)
    for call in (lambda: gl.glRasterPos2f(1.0, 1.0), lambda: gl.glWindowPos2f(1.0, 1.0),
                 lambda: gl.glBitmap(1, 1, 0.0, 0.0, 0.0, 0.0, px),
                 lambda: gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, px),
                 lambda: gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR), lambda: gl.glPixelZoom(1.0, 1.0)):
        gl.glBegin(gl.GL_POINTS)
        call()
        gl.glEnd()
        gl.glGetError()
    for fmt, typ, w in ((gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, -1), (0x1234, gl.GL_UNSIGNED_BYTE, -1),
                        (0x1234, gl.GL_UNSIGNED_BYTE, 1), (gl.GL_RGBA, gl.GL_BITMAP, 1),
                        (gl.GL_COLOR_INDEX, gl.GL_BITMAP, 1),
                        (gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_6_5, 1), (gl.GL_RGBA, gl.GL_DOUBLE, 1),
                        (0x8D99, gl.GL_UNSIGNED_BYTE, 1),
                        (gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_BYTE_3_3_2, 1),
                        (gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, 1), (gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, 1)):
        gl.glRasterPos2i(2, 2)
        gl.glDrawPixels(w, 1, fmt, typ, px)
        gl.glGetError()
    gl.glBitmap(-1, 2, 0.0, 0.0, 0.0, 0.0, px)
    gl.glGetError()
    for typ, w in ((gl.GL_RGBA, 1), (gl.GL_COLOR, -1), (gl.GL_RGBA, -1), (gl.GL_DEPTH, 1), (gl.GL_STENCIL, 1)):
        gl.glCopyPixels(0, 0, w, 1, typ)
        gl.glGetError()
    gl.glPixelZoom(float("nan"), -1e30)
    gl.glGetFloatv(gl.GL_ZOOM_X)
    gl.glGetFloatv(gl.GL_ZOOM_Y)
    gl.glPixelZoom(1.0, 1.0)
    gl.glRasterPos2i(4, 4)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, _glyph_bytes(2))
    gl.glGetError()


@scene(feature=FEATURE, width=32, height=32, framebuffer=dict(stencil=0))
def pixel_errors_no_stencil(gl, glu, glut):
    """Without a stencil buffer glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL) are GL_INVALID_OPERATION; depth still works."""
    setup_window(gl, 32, 32, BACKGROUND, depth_test=True, depth_func=gl.GL_ALWAYS)
    gl.glGetError()
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(2, 1, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, bytes(2))
    gl.glGetError()
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_STENCIL)
    gl.glGetError()
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glDrawPixels(4, 2, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, np.full(8, 0.25, np.float32).tobytes())
    gl.glGetError()


def _checker_texture(gl):
    """A 2 x 2 NEAREST texture on unit 0: red, green / blue, yellow, GL_MODULATE."""
    texels = bytes([255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255])
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    for pname in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, texels)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)


@scene(feature=FEATURE, width=W, height=H)
def pixel_textured_rectangles(gl, glu, glut):
    """Texturing of pixel fragments: with a 2x2 texture enabled every glDrawPixels image and bitmap takes the texel at the current texture coordinates (one colour per image, modulated; llvmpipe reads the current coordinates, not the raster position's, and a cached bitmap those of its flush); the raster position's coordinates set by glTexCoord, through the texture matrix, generated (GL_OBJECT_LINEAR, texgen off again for the bitmap) and kept by glWindowPos, queried each time."""
    _setup(gl)
    _checker_texture(gl)
    image = _ramp_image(10, 6)
    glyph = _glyph_bytes(8)
    gl.glColor3f(1.0, 1.0, 1.0)
    for k, (s, t) in enumerate(((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75))):
        gl.glTexCoord2f(s, t)
        gl.glRasterPos2i(2 + 12 * k, 4)
        gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)
        gl.glDrawPixels(10, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
        gl.glRasterPos2i(2 + 12 * k, 14)
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, glyph)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.0, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTexCoord2f(0.25, 0.25)
    gl.glRasterPos2i(2, 32)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)
    gl.glDrawPixels(10, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.0 / 96.0, 0.0, 0.0, 0.0))
    for k in range(4):
        # generated at glRasterPos; drawn with texgen off (with it on, llvmpipe textures pixel
        # fragments from other coordinates: see the pixel path's report)
        gl.glEnable(gl.GL_TEXTURE_GEN_S)
        gl.glRasterPos2i(14 + 20 * k, 44)
        gl.glDisable(gl.GL_TEXTURE_GEN_S)
        gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)
        gl.glBitmap(GLYPH_W, GLYPH_H, 0.0, 0.0, 0.0, 0.0, glyph)
    gl.glTexCoord2f(0.75, 0.75)
    gl.glWindowPos2i(60, 30)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_TEXTURE_COORDS)
    gl.glDrawPixels(10, 6, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
    gl.glDisable(gl.GL_TEXTURE_2D)
