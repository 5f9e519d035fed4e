"""GLUT's bitmap and stroke fonts: freeglut's glyphs drawn through glBitmap and GL_LINE_STRIPs, and
the fonts' widths, lengths and heights.

The reference runs freeglut 3.4.0's own font calls on Mesa; softrender draws the same glyph data
(softrender/glut_font_data.py) with the same GL calls. Queries (glutBitmapWidth, glutStrokeLength,
the raster position after a string, the unpack state freeglut restores) are outputs compared
exactly with Mesa's.
"""
from __future__ import annotations

from . import scene
from .common import setup_window

FEATURE = "glut_fonts"
W = H = 64
BACKGROUND = (0.1, 0.1, 0.2, 1.0)
BITMAP_FONTS = ("GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
                "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18")
STROKE_FONTS = ("GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN")
UNPACK_STATE = ("GL_UNPACK_SWAP_BYTES", "GL_UNPACK_LSB_FIRST", "GL_UNPACK_ROW_LENGTH",
                "GL_UNPACK_SKIP_ROWS", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_ALIGNMENT")


def _text(gl, glut, font, x, y, text, colour):
    gl.glColor3f(*colour)
    gl.glRasterPos2f(x, y)
    glut.glutBitmapString(getattr(glut, font), text)
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)


@scene(feature=FEATURE, width=W, height=H)
def glut_bitmap_fixed_and_helvetica(gl, glu, glut):
    """glutBitmapString in 8x13, 9x15, Helvetica 10 and 12, each in its colour from a glRasterPos, one string with a newline and one with a Latin-1 letter (0xE9); the raster position after each string is an output."""
    setup_window(gl, W, H, BACKGROUND)
    _text(gl, glut, "GLUT_BITMAP_8_BY_13", 1, 52, b"Ab1\nq\xe9", (1.0, 1.0, 0.3))
    _text(gl, glut, "GLUT_BITMAP_9_BY_15", 30, 50, b"Wy", (0.3, 1.0, 0.5))
    _text(gl, glut, "GLUT_BITMAP_HELVETICA_10", 2, 14, b"Hello,", (1.0, 0.5, 0.8))
    _text(gl, glut, "GLUT_BITMAP_HELVETICA_12", 30.5, 3.5, b"gj%&", (0.5, 0.8, 1.0))


@scene(feature=FEATURE, width=W, height=H)
def glut_bitmap_times_and_helvetica_18(gl, glu, glut):
    """Times Roman 10 and 24 and Helvetica 18: glutBitmapCharacter letter by letter (the raster position advancing by each glyph's width), then glutBitmapString with a newline that returns to the line's start; raster positions are outputs."""
    setup_window(gl, W, H, BACKGROUND)
    gl.glColor3f(1.0, 0.8, 0.2)
    gl.glRasterPos2i(1, 42)
    for letter in b"Rag":
        glut.glutBitmapCharacter(glut.GLUT_BITMAP_TIMES_ROMAN_24, letter)
        gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    _text(gl, glut, "GLUT_BITMAP_TIMES_ROMAN_10", 40, 54, b"Tm\nxy", (0.4, 1.0, 1.0))
    _text(gl, glut, "GLUT_BITMAP_HELVETICA_18", 3, 8, b"Kw@", (1.0, 0.3, 0.3))


@scene(feature=FEATURE, width=W, height=H)
def glut_bitmap_state_and_bad_input(gl, glu, glut):
    """freeglut's client-attribute save: unusual unpack state (alignment 8, LSB first, row length, skips) does not reach the glyphs and is restored after them; characters out of range (0, 256, -1), an empty string, and a stroke font given to the bitmap calls draw nothing; queries of the unpack state and the raster position are outputs."""
    setup_window(gl, W, H, BACKGROUND)
    for pname, value in (("GL_UNPACK_ALIGNMENT", 8), ("GL_UNPACK_LSB_FIRST", 1),
                         ("GL_UNPACK_ROW_LENGTH", 5), ("GL_UNPACK_SKIP_ROWS", 2),
                         ("GL_UNPACK_SKIP_PIXELS", 3)):
        gl.glPixelStorei(getattr(gl, pname), value)
    gl.glColor3f(0.9, 0.9, 0.9)
    gl.glRasterPos2i(4, 40)
    for character in (ord("M"), 0, 256, -1, ord("e")):
        glut.glutBitmapCharacter(glut.GLUT_BITMAP_9_BY_15, character)
    glut.glutBitmapCharacter(glut.GLUT_STROKE_ROMAN, ord("X"))
    glut.glutBitmapString(glut.GLUT_BITMAP_8_BY_13, b"")
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    for pname in UNPACK_STATE:
        gl.glGetIntegerv(getattr(gl, pname))
    gl.glRasterPos2i(4, 10)
    glut.glutBitmapString(glut.GLUT_BITMAP_HELVETICA_12, b"ok")
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    gl.glGetError()


@scene(feature=FEATURE, width=W, height=H)
def glut_stroke_fonts(gl, glu, glut):
    """Roman and Mono Roman strokes under scales, a rotation and line widths 1 and 2: glutStrokeCharacter (each advancing the modelview by the glyph's width) and glutStrokeString with a newline and a byte past the font (0xE9, skipped); the modelview matrix after each is an output."""
    setup_window(gl, W, H, BACKGROUND)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glColor3f(1.0, 1.0, 0.4)
    gl.glPushMatrix()
    gl.glTranslatef(2.0, 44.0, 0.0)
    gl.glScalef(0.11, 0.11, 1.0)
    for letter in b"R&8":
        glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, letter)
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glPopMatrix()
    gl.glLineWidth(2.0)
    gl.glColor3f(0.3, 0.9, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(4.0, 26.0, 0.0)
    gl.glRotatef(-12.0, 0.0, 0.0, 1.0)
    gl.glScalef(0.09, 0.08, 1.0)
    glut.glutStrokeString(glut.GLUT_STROKE_MONO_ROMAN, b"Mk\xe9\nw?")
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glPopMatrix()
    gl.glLineWidth(1.0)
    gl.glColor3f(1.0, 0.4, 0.7)
    gl.glPushMatrix()
    gl.glTranslatef(40.0, 4.0, 0.0)
    gl.glScalef(0.1, 0.12, 1.0)
    glut.glutStrokeString(glut.GLUT_STROKE_ROMAN, b"Qz")
    glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, 7)      # below the font's first glyph
    glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, 200)    # past its last
    glut.glutStrokeCharacter(glut.GLUT_BITMAP_8_BY_13, ord("A"))
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glPopMatrix()


@scene(feature=FEATURE, width=16, height=16)
def glut_font_metrics(gl, glu, glut):
    """Every font's widths for every character code (and codes out of range), string lengths with newlines and bytes past the stroke fonts, heights, fonts of the wrong kind or unknown and arguments of the wrong type, all compared with freeglut's answers; nothing is drawn."""
    setup_window(gl, 16, 16, BACKGROUND)
    strings = (b"", b"A", b"Hello, world", b"ab\nabcd\nx", b"\n\n", b"caf\xe9\xff", b"\x01\x1f~")
    for name in BITMAP_FONTS:
        font = getattr(glut, name)
        for code in range(-1, 258):
            glut.glutBitmapWidth(font, code)
        for text in strings:
            glut.glutBitmapLength(font, text)
        glut.glutBitmapHeight(font)
    for name in STROKE_FONTS:
        font = getattr(glut, name)
        for code in range(-1, 130):
            glut.glutStrokeWidth(font, code)
            glut.glutStrokeWidthf(font, code)
        for text in strings:
            glut.glutStrokeLength(font, text)
            glut.glutStrokeLengthf(font, text)
        glut.glutStrokeHeight(font)
    glut.glutBitmapWidth(glut.GLUT_STROKE_ROMAN, ord("A"))
    glut.glutBitmapHeight(glut.GLUT_STROKE_MONO_ROMAN)
    glut.glutStrokeWidth(glut.GLUT_BITMAP_HELVETICA_12, ord("A"))
    glut.glutStrokeHeight(glut.GLUT_BITMAP_8_BY_13)
    glut.glutBitmapLength(99, b"abc")                     # an int PyOpenGL refuses
    glut.glutBitmapWidth(2.5, ord("A"))
    glut.glutStrokeWidth(True, ord("A"))
    glut.glutBitmapHeight(None)                           # NULL: no font
    glut.glutStrokeLength("GLUT_NOT_A_FONT", b"abc")
    glut.glutBitmapWidth(glut.GLUT_BITMAP_8_BY_13, "A")   # a character is a C int


@scene(feature=FEATURE, width=W, height=H)
def glut_fonts_between_begin_and_end(gl, glu, glut):
    """Font calls made inside the program's glBegin/glEnd, as freeglut makes them: a stroke character's first glBegin fails (its vertices join the program's GL_LINES, its glEnd ends that primitive, its later strips draw), and a bitmap character's client-attribute and glBitmap calls fail; the glGetError results are outputs."""
    setup_window(gl, W, H, BACKGROUND)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(6.0, 10.0, 0.0)
    gl.glScalef(0.3, 0.3, 1.0)
    gl.glColor3f(1.0, 0.9, 0.3)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex2f(0.0, 0.0)
    glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, ord("B"))
    gl.glVertex2f(30.0, 150.0)
    gl.glEnd()
    gl.glGetError()
    gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    gl.glColor3f(0.4, 1.0, 1.0)
    gl.glRasterPos2f(0.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    glut.glutBitmapCharacter(glut.GLUT_BITMAP_9_BY_15, ord("Z"))
    gl.glEnd()
    gl.glGetError()
    gl.glGetFloatv(gl.GL_CURRENT_RASTER_POSITION)
    gl.glGetIntegerv(gl.GL_CLIENT_ATTRIB_STACK_DEPTH)
