"""GLUT fonts: softrender's widths, lengths and heights against freeglut's own functions (the
installed libglut.so.3, called through ctypes), the generated glyph data's integrity, the argument
forms PyOpenGL's signatures accept, and what the drawing calls leave behind."""
from __future__ import annotations

import ctypes
import ctypes.util
import math
import warnings

import numpy as np
import pytest

from reference.mesa import mark_freeglut_initialised
from softrender import GLUT, glut_fonts
from softrender.glut_font_data import BITMAP_FONTS, STROKE_FONTS

# GLUT constant -> freeglut's exported symbol, whose address is the font "pointer" on X11.
FREEGLUT_SYMBOLS = {
    "GLUT_STROKE_ROMAN": "glutStrokeRoman", "GLUT_STROKE_MONO_ROMAN": "glutStrokeMonoRoman",
    "GLUT_BITMAP_9_BY_15": "glutBitmap9By15", "GLUT_BITMAP_8_BY_13": "glutBitmap8By13",
    "GLUT_BITMAP_TIMES_ROMAN_10": "glutBitmapTimesRoman10",
    "GLUT_BITMAP_TIMES_ROMAN_24": "glutBitmapTimesRoman24",
    "GLUT_BITMAP_HELVETICA_10": "glutBitmapHelvetica10",
    "GLUT_BITMAP_HELVETICA_12": "glutBitmapHelvetica12",
    "GLUT_BITMAP_HELVETICA_18": "glutBitmapHelvetica18",
}
UBYTE_P = ctypes.POINTER(ctypes.c_ubyte)
# freeglut's signatures, with the argument types PyOpenGL 3.1.10 declares for them.
SIGNATURES = {
    "glutBitmapWidth": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_int]),
    "glutBitmapLength": (ctypes.c_int, [ctypes.c_void_p, UBYTE_P]),
    "glutBitmapHeight": (ctypes.c_int, [ctypes.c_void_p]),
    "glutStrokeWidth": (ctypes.c_int, [ctypes.c_void_p, ctypes.c_int]),
    "glutStrokeWidthf": (ctypes.c_float, [ctypes.c_void_p, ctypes.c_int]),
    "glutStrokeLength": (ctypes.c_int, [ctypes.c_void_p, UBYTE_P]),
    "glutStrokeLengthf": (ctypes.c_float, [ctypes.c_void_p, UBYTE_P]),
    "glutStrokeHeight": (ctypes.c_float, [ctypes.c_void_p]),
}
STRINGS = [b"", b"A", b"Hello, world", b"ab\nabcd\nx", b"\n\n", b"caf\xe9\xff", b"\x01\x1f~",
           bytes(range(1, 256))]


class Freeglut:
    """The installed freeglut's font queries, callable without a display."""

    def __init__(self):
        path = ctypes.util.find_library("glut")
        if path is None:
            pytest.skip("freeglut (libglut.so.3) is not installed")
        self.library = ctypes.CDLL(path)
        if not mark_freeglut_initialised(self.library):
            pytest.skip("the installed libglut's state structure is not freeglut 3.x's")
        self.fonts = {name: ctypes.c_void_p(ctypes.addressof(ctypes.c_char.in_dll(self.library, symbol)))
                      for name, symbol in FREEGLUT_SYMBOLS.items()}
        for call, (restype, argtypes) in SIGNATURES.items():
            function = getattr(self.library, call)
            function.restype, function.argtypes = restype, argtypes
            setattr(self, call, function)


@pytest.fixture(scope="module")
def freeglut():
    return Freeglut()


def c_string(data: bytes):
    return (ctypes.c_ubyte * (len(data) + 1)).from_buffer_copy(data + b"\0")


@pytest.fixture(autouse=True)
def quiet_unknown_fonts():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        yield


# ---------------------------------------------------------------------------------------------
# the generated data

@pytest.mark.parametrize("name", BITMAP_FONTS)
def test_bitmap_font_data_is_complete(name):
    x_name, height, xorig, yorig, faces = BITMAP_FONTS[name]
    assert x_name.startswith("-") and x_name.endswith("-iso8859-1")
    assert len(faces) == 256 and 0 < height < 40 and xorig == 0.0 and 0 < yorig < height
    for face in map(bytes.fromhex, faces):
        width = face[0]
        assert len(face) == 1 + height * math.ceil(width / 8)
    widths = [bytes.fromhex(face)[0] for face in faces]
    assert all(w > 0 for w in widths[32:127])       # printable ASCII all have glyphs


@pytest.mark.parametrize("name", STROKE_FONTS)
def test_stroke_font_data_is_complete(name):
    font_name, height, table = STROKE_FONTS[name]
    assert font_name in ("Roman", "MonoRoman") and float(height) > 100
    assert len(table) == 128
    assert all(entry is None for entry in table[:32])
    assert all(entry is not None for entry in table[32:])
    for advance, strips in table[32:]:
        assert float(advance) > 0
        for strip in strips:
            assert len(strip) >= 2 and all(len(vertex) == 2 for vertex in strip)
            assert all(-60 < float(v) < 200 for vertex in strip for v in vertex)
    assert sum(len(strips) for _, strips in table[33:]) > 0


# ---------------------------------------------------------------------------------------------
# metrics against freeglut

@pytest.mark.parametrize("name", BITMAP_FONTS)
def test_bitmap_metrics_match_freeglut(freeglut, name):
    ours, theirs = getattr(GLUT, name), freeglut.fonts[name]
    for code in range(-2, 260):
        assert GLUT.glutBitmapWidth(ours, code) == freeglut.glutBitmapWidth(theirs, code), code
    for text in STRINGS:
        assert GLUT.glutBitmapLength(ours, text) == freeglut.glutBitmapLength(theirs, c_string(text))
    assert GLUT.glutBitmapHeight(ours) == freeglut.glutBitmapHeight(theirs)


@pytest.mark.parametrize("name", STROKE_FONTS)
def test_stroke_metrics_match_freeglut(freeglut, name):
    ours, theirs = getattr(GLUT, name), freeglut.fonts[name]
    for code in range(-2, 260):
        assert GLUT.glutStrokeWidthf(ours, code) == freeglut.glutStrokeWidthf(theirs, code), code
        assert GLUT.glutStrokeWidth(ours, code) == freeglut.glutStrokeWidth(theirs, code), code
    for text in STRINGS:
        assert GLUT.glutStrokeLengthf(ours, text) == freeglut.glutStrokeLengthf(theirs, c_string(text))
        assert GLUT.glutStrokeLength(ours, text) == freeglut.glutStrokeLength(theirs, c_string(text))
    assert GLUT.glutStrokeHeight(ours) == freeglut.glutStrokeHeight(theirs)


def test_fonts_of_the_wrong_kind_answer_zero_as_freeglut(freeglut):
    cases = [("glutBitmapWidth", "GLUT_STROKE_ROMAN", (65,)), ("glutBitmapHeight", "GLUT_STROKE_MONO_ROMAN", ()),
             ("glutStrokeWidth", "GLUT_BITMAP_8_BY_13", (65,)), ("glutStrokeHeight", "GLUT_BITMAP_9_BY_15", ()),
             ("glutBitmapLength", "GLUT_STROKE_ROMAN", (b"abc",)), ("glutStrokeLengthf", "GLUT_BITMAP_HELVETICA_10", (b"abc",))]
    for call, name, args in cases:
        theirs = getattr(freeglut, call)(freeglut.fonts[name], *[c_string(a) if isinstance(a, bytes) else a for a in args])
        assert getattr(GLUT, call)(getattr(GLUT, name), *args) == theirs == 0, call
    with pytest.warns(RuntimeWarning, match="not a GLUT bitmap font"):
        warnings.simplefilter("always", RuntimeWarning)
        GLUT.glutBitmapWidth(GLUT.GLUT_STROKE_ROMAN, 65)


# ---------------------------------------------------------------------------------------------
# argument forms

def test_font_constants_and_the_forms_a_trace_uses():
    assert [int(getattr(GLUT, name)) for name in FREEGLUT_SYMBOLS] == list(range(9))
    assert repr(GLUT.GLUT_BITMAP_8_BY_13) == "GLUT_BITMAP_8_BY_13"
    assert bool(GLUT.GLUT_STROKE_ROMAN)                     # a pointer in GLUT, never NULL
    for form in (GLUT.GLUT_BITMAP_8_BY_13, 3, "GLUT_BITMAP_8_BY_13"):
        assert GLUT.glutBitmapWidth(form, ord("W")) == 8
    assert GLUT.glutStrokeHeight(0) == GLUT.glutStrokeHeight("GLUT_STROKE_ROMAN") > 152


def test_font_arguments_are_converted_as_pyopengl_converts_them():
    for refused in (99, -1, True, 2.5):
        with pytest.raises(ctypes.ArgumentError):
            GLUT.glutBitmapWidth(refused, 65)
    # values PyOpenGL passes on as pointers freeglut has no font at
    for unknown in (None, ctypes.c_void_p(3), np.int64(3), b"GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_7"):
        assert GLUT.glutBitmapWidth(unknown, 65) == 0
        assert GLUT.glutStrokeLength(unknown, b"A") == 0


@pytest.mark.parametrize("character", [65, np.int32(65), True, ctypes.c_int(65), 2**32 + 65, -5,
                                       "A", b"A", 65.0, None])
def test_characters_are_c_ints_as_in_pyopengl(freeglut, character):
    font = freeglut.fonts["GLUT_BITMAP_HELVETICA_12"]
    try:
        expected = freeglut.glutBitmapWidth(font, character)
    except ctypes.ArgumentError:
        with pytest.raises(ctypes.ArgumentError):
            GLUT.glutBitmapWidth(GLUT.GLUT_BITMAP_HELVETICA_12, character)
    else:
        assert GLUT.glutBitmapWidth(GLUT.GLUT_BITMAP_HELVETICA_12, character) == expected


def test_measured_strings_take_pyopengl_forms_and_bytes(freeglut):
    font, theirs = GLUT.GLUT_BITMAP_TIMES_ROMAN_24, freeglut.fonts["GLUT_BITMAP_TIMES_ROMAN_24"]
    text = b"Ab\nxyz"
    expected = freeglut.glutBitmapLength(theirs, c_string(text))
    pointer = ctypes.cast(ctypes.c_char_p(text), UBYTE_P)
    for form in (c_string(text), pointer, text, text + b"\0ignored"):
        assert GLUT.glutBitmapLength(font, form) == expected
    assert GLUT.glutBitmapLength(font, None) == freeglut.glutBitmapLength(theirs, None) == 0
    for refused in ("Ab", [65, 66], bytearray(b"Ab")):
        with pytest.raises(ctypes.ArgumentError):
            freeglut.glutBitmapLength(theirs, refused)
        with pytest.raises(ctypes.ArgumentError):
            GLUT.glutBitmapLength(font, refused)


def test_drawn_strings_are_c_char_p_as_in_pyopengl():
    for refused in ("text", bytearray(b"text"), c_string(b"text"), 12345):
        with pytest.raises(ctypes.ArgumentError):
            glut_fonts._string(refused)
    assert glut_fonts._string(b"ab\0cd") == b"ab"
    assert glut_fonts._string(None) == glut_fonts._string(ctypes.c_char_p(None)) == b""


# ---------------------------------------------------------------------------------------------
# drawing: what the calls leave behind

def test_bitmap_strings_advance_and_restore_the_unpack_state():
    import softrender
    from softrender import GL
    ctx = softrender.Context(32, 32)
    ctx.make_current()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glOrtho(0, 32, 0, 32, -1, 1)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 8)
    GL.glPixelStorei(GL.GL_UNPACK_ROW_LENGTH, 3)
    GL.glRasterPos2f(2, 20)
    GLUT.glutBitmapString(GLUT.GLUT_BITMAP_8_BY_13, b"ab\nc")     # each glyph advances 8
    assert list(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2]) == [10.0, 20.0 - 14]
    GLUT.glutBitmapCharacter(GLUT.GLUT_BITMAP_8_BY_13, 0)          # out of range: nothing
    GLUT.glutBitmapCharacter(GLUT.GLUT_BITMAP_8_BY_13, 256)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION)[:2]) == [10.0, 6.0]
    assert GL.glGetIntegerv(GL.GL_UNPACK_ALIGNMENT) == 8
    assert GL.glGetIntegerv(GL.GL_UNPACK_ROW_LENGTH) == 3
    assert GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH) == 0
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GLUT.glutStrokeString(GLUT.GLUT_STROKE_ROMAN, b"AB\nA")
    advance = np.float32(GLUT.glutStrokeWidthf(GLUT.GLUT_STROKE_ROMAN, ord("A")))
    matrix = np.asarray(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX), dtype=np.float32)
    assert matrix[3, 0] == pytest.approx(advance, abs=1e-3)
    assert matrix[3, 1] == np.float32(-GLUT.glutStrokeHeight(GLUT.GLUT_STROKE_ROMAN))
    assert GL.glGetError() == 0


# ---------------------------------------------------------------------------------------------
# stroke vertices against freeglut's own glutStrokeCharacter, read back through Mesa's feedback

FREEGLUT_PROBE = r"""
import json
import numpy as np
from reference import mesa
mesa.configure("llvmpipe", "osmesa")
engine = mesa.MesaEngine(8, 8)     # (a taller framebuffer moves feedback y by an ulp)
gl, glut = engine.gl, engine.glut
# Window coordinates equal object coordinates exactly: a scale by 2^-8, then a viewport of half
# size 256 centred on the origin.
gl.glViewport(-256, -256, 512, 512)
gl.glMatrixMode(gl.GL_MODELVIEW)
BITMAP_FONTS = %r
found = {}
for name in ("GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN"):
    for code in range(128):
        buffer = np.zeros(4096, np.float32)
        gl.glFeedbackBuffer(4096, gl.GL_2D, buffer)
        gl.glRenderMode(gl.GL_FEEDBACK)
        gl.glLoadIdentity()
        gl.glScalef(1 / 256, 1 / 256, 1.0)
        glut.glutStrokeCharacter(getattr(glut, name), code)
        gl.glRenderMode(gl.GL_RENDER)
        used = 0
        while used < buffer.size and buffer[used] != 0:     # a record: its token, then 2 vertices
            used += 5
        found[f"{name} {code}"] = buffer[:used].tolist()
# Bitmap glyphs: each drawn alone at raster position (8, 8), read back as a mask of lit pixels.
engine = mesa.MesaEngine(64, 64)
gl.glViewport(0, 0, 64, 64)
gl.glMatrixMode(gl.GL_MODELVIEW)
gl.glLoadIdentity()
gl.glMatrixMode(gl.GL_PROJECTION)
gl.glOrtho(0, 64, 0, 64, -1, 1)
gl.glColor3f(1.0, 1.0, 1.0)
for name in BITMAP_FONTS:
    for code in range(1, 256):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glRasterPos2i(8, 8)
        glut.glutBitmapCharacter(getattr(glut, name), code)
        pixels = np.frombuffer(gl.glReadPixels(0, 0, 64, 64, gl.GL_RED, gl.GL_UNSIGNED_BYTE), np.uint8)
        found[f"{name} {code}"] = np.packbits(pixels > 127).tobytes().hex()
print(json.dumps(found))
""" % (tuple(BITMAP_FONTS),)


def _segments(feedback):
    """(x0, y0, x1, y1) of each GL_LINE_TOKEN / GL_LINE_RESET_TOKEN record of a GL_2D buffer."""
    records = np.asarray(feedback, dtype=np.float32).reshape(-1, 5)
    assert set(records[:, 0].tolist()) <= {0x0702, 0x0707}
    return [tuple(row) for row in records[:, 1:]]


@pytest.fixture(scope="module")
def drawn_by_freeglut():
    """freeglut's own glutStrokeCharacter (as feedback) and glutBitmapCharacter (as pixels) for
    every character of every font, run on Mesa in a process of their own."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path
    root = Path(__file__).resolve().parents[1]
    run = subprocess.run([sys.executable, "-c", FREEGLUT_PROBE], cwd=root, capture_output=True,
                         text=True, timeout=120, env={**os.environ, "PYTHONPATH": str(root)})
    assert run.returncode == 0, run.stderr[-2000:]
    return json.loads(run.stdout.strip().splitlines()[-1])


def test_stroke_vertices_match_freeglut_through_mesa_feedback(drawn_by_freeglut):
    for name in STROKE_FONTS:
        characters = glut_fonts._stroke_font(name).characters
        for code in range(128):
            glyph = characters[code]
            expected = [] if glyph is None else [
                tuple(strip[i].tolist() + strip[i + 1].tolist())
                for strip in glyph[1] for i in range(len(strip) - 1)]
            assert _segments(drawn_by_freeglut[f"{name} {code}"]) == expected, (name, code)


def test_bitmap_glyphs_match_freeglut_drawn_on_mesa(drawn_by_freeglut):
    for name in BITMAP_FONTS:
        font = glut_fonts._bitmap_font(name)
        for code in range(1, 256):
            width, rows = font.glyphs[code]
            stride = math.ceil(width / 8)
            expected = np.zeros((64, 64), bool)
            for row in range(font.height):
                bits = np.unpackbits(np.frombuffer(rows[row * stride:(row + 1) * stride], np.uint8))
                y = 8 - int(font.yorig) + row
                expected[y, 8 - int(font.xorig):8 - int(font.xorig) + width] = bits[:width] == 1
            mask = np.frombuffer(bytes.fromhex(drawn_by_freeglut[f"{name} {code}"]), np.uint8)
            assert np.array_equal(np.unpackbits(mask).reshape(64, 64) == 1, expected), (name, code)


def test_errors_of_the_font_calls_surface_as_pyopengl_shows_freeglut_s():
    import softrender
    from softrender import GL
    assert softrender.ERROR_CHECKING
    softrender.Context(16, 16).make_current()
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glBegin(GL.GL_LINES)
    GLUT.glutStrokeCharacter(GLUT.GLUT_STROKE_ROMAN, ord("A"))     # its glBegin fails, unraised
    with pytest.raises(softrender.GLError) as raised:
        GL.glEnd()                                                   # the program's glEnd raises it
    assert raised.value.err == GL.GL_INVALID_OPERATION
    advance = GLUT.glutStrokeWidthf(GLUT.GLUT_STROKE_ROMAN, ord("A"))
    assert GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)[3][0] == pytest.approx(advance)   # drawn on
    assert GL.glGetError() == 0
    GL.glBegin(GL.GL_POINTS)
    GLUT.glutBitmapCharacter(GLUT.GLUT_BITMAP_8_BY_13, ord("A"))
    with pytest.raises(softrender.GLError):
        GL.glEnd()
    assert GL.glGetIntegerv(GL.GL_CLIENT_ATTRIB_STACK_DEPTH) == 0
