"""Textures: the course's checker, wraps and border colours, 1D and 3D textures, base and internal
formats, source formats and types under glPixelStore, sub-images and copies from the framebuffer,
texgen, projective texturing, a lit textured sphere, textured lines and points, texturing with fog,
blending and alpha test, texture objects and glPushAttrib(GL_TEXTURE_BIT).

Texture names are chosen by the scenes (glBindTexture(target, 1) creates object 1), never taken
from glGenTextures, because a trace is recorded without running anything. Images are numpy uint8
(h, w, 4) arrays, handed to glTexImage* as an array, as bytes or as nested lists (the three forms
PyOpenGL accepts; the trace records and replays each).

The mipmap scenes are in textures_mipmap.py, texture environments and COMBINE in textures_env.py,
multitexture in textures_multi.py; they share the helpers here.
"""
from __future__ import annotations

import math

import numpy as np

from . import scene
from .common import enable_blend, enable_fog, load_frustum, load_ortho, setup_window

FEATURE = "textures"
BACKGROUND = (0.15, 0.15, 0.2, 1.0)
# Distinct texel colours (RGBA, 0..255), used where each texel must be recognisable.
TEXEL_COLOURS = np.array([
    (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255), (255, 255, 0, 255),
    (255, 0, 255, 255), (0, 255, 255, 255), (255, 128, 0, 255), (128, 0, 255, 255),
    (255, 255, 255, 255), (0, 128, 64, 255), (192, 192, 64, 255), (64, 128, 255, 255),
    (128, 64, 0, 255), (0, 0, 0, 255), (128, 128, 128, 255), (255, 160, 192, 255),
], dtype=np.uint8)
WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT")
BORDER = (0.55, 0.25, 0.75, 1.0)    # a purple border colour, distinct from the wrap scenes' texels


# ---------------------------------------------------------------------------------------------
# images

def checker_image(size: int = 64) -> np.ndarray:
    """The course's procedural texture, the OpenGL Red Book's checker.c (makeCheckImage):
    c = ((i & 8 == 0) ^ (j & 8 == 0)) * 255 for row i and column j, RGB = c, alpha 255:
    8x8-texel black and white squares."""
    i = np.arange(size)[:, None]
    j = np.arange(size)[None, :]
    c = (((i & 8) == 0) ^ ((j & 8) == 0)).astype(np.uint8) * 255
    image = np.empty((size, size, 4), np.uint8)
    image[..., :3] = c[..., None]
    image[..., 3] = 255
    return image


def colour_grid(w: int, h: int) -> np.ndarray:
    """A w x h image whose texels all differ in colour (TEXEL_COLOURS in reading order, cycled)."""
    return TEXEL_COLOURS[np.arange(w * h) % len(TEXEL_COLOURS)].reshape(h, w, 4).copy()


def gradient_image(w: int, h: int) -> np.ndarray:
    """Red rises left to right, green bottom to top, blue falls left to right, alpha rises
    bottom to top (each over 0..255): every channel value is visited, which shows quantisation."""
    s = np.linspace(0, 255, w).round().astype(np.uint8)[None, :]
    t = np.linspace(0, 255, h).round().astype(np.uint8)[:, None]
    image = np.empty((h, w, 4), np.uint8)
    image[..., 0] = s
    image[..., 1] = t
    image[..., 2] = 255 - s
    image[..., 3] = t
    return image


def leaf_image(size: int = 32) -> np.ndarray:
    """A green leaf on a transparent background: alpha 255 inside an ellipse, 0 outside, with a
    soft edge of intermediate alphas (which alpha test and blending treat differently)."""
    y, x = np.mgrid[0:size, 0:size] + 0.5
    u, v = (x - size / 2) / (size * 0.22), (y - size / 2) / (size * 0.46)
    r = np.sqrt(u * u + v * v)
    image = np.empty((size, size, 4), np.uint8)
    image[..., 0] = (40 + 60 * (x / size)).astype(np.uint8)
    image[..., 1] = (120 + 120 * (y / size)).astype(np.uint8)
    image[..., 2] = 30
    image[..., 3] = np.clip((1.3 - r) * 400, 0, 255).astype(np.uint8)
    return image


def as_form(image: np.ndarray, form: str):
    """The image as PyOpenGL accepts it: "array" (numpy), "bytes" or "list" (nested lists)."""
    if form == "array":
        return image
    if form == "bytes":
        return image.tobytes()
    if form == "list":
        return image.tolist()
    raise ValueError(form)


# ---------------------------------------------------------------------------------------------
# state

def set_params(gl, target, min_filter=None, mag_filter=None, wrap=None, border=None):
    """glTexParameteri of the filters and wraps given (`wrap`: one name or a tuple for S, T, R)
    and the border colour."""
    if min_filter is not None:
        gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    if mag_filter is not None:
        gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    if wrap is not None:
        wraps = wrap if isinstance(wrap, tuple) else (wrap,) * 3
        axes = (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R)
        count = {gl.GL_TEXTURE_1D: 1, gl.GL_TEXTURE_2D: 2}.get(target, 3)
        for pname, mode in list(zip(axes, wraps))[:count]:
            gl.glTexParameteri(target, pname, mode)
    if border is not None:
        gl.glTexParameterfv(target, gl.GL_TEXTURE_BORDER_COLOR, list(border))


def texture_2d(gl, name, image, min_filter=None, mag_filter=None, wrap=None, border=None,
               internal=None, form="array", env=None):
    """Bind object `name` to GL_TEXTURE_2D, upload `image` (uint8 RGBA, unpack alignment 1) as
    level 0, set the parameters given, glEnable(GL_TEXTURE_2D), and the env mode if given."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    h, w = image.shape[:2]
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA if internal is None else internal, w, h, 0,
                    gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, as_form(image, form))
    set_params(gl, gl.GL_TEXTURE_2D, min_filter, mag_filter, wrap, border)
    gl.glEnable(gl.GL_TEXTURE_2D)
    if env is not None:
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)


def quad(gl, x0, y0, x1, y1, s0=0.0, t0=0.0, s1=1.0, t1=1.0, colours=None, z=0.0):
    """A GL_QUADS rectangle (x0, y0)-(x1, y1) at z with texture coordinates (s0, t0)-(s1, t1);
    `colours`: one glColor4f for all corners or a list of four."""
    corners = ((x0, y0, s0, t0), (x1, y0, s1, t0), (x1, y1, s1, t1), (x0, y1, s0, t1))
    gl.glBegin(gl.GL_QUADS)
    for k, (x, y, s, t) in enumerate(corners):
        if colours is not None:
            colour = colours[k] if isinstance(colours[0], (tuple, list)) else colours
            gl.glColor4f(*colour, *((1.0,) * (4 - len(colour))))
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def grid_cells(w, h, columns, rows, margin=1.0):
    """(x0, y0, x1, y1) of each cell of a columns x rows grid over w x h, row by row from the
    bottom, `margin` pixels inside each cell."""
    cw, ch = w / columns, h / rows
    return [(c * cw + margin, r * ch + margin, (c + 1) * cw - margin, (r + 1) * ch - margin)
            for r in range(rows) for c in range(columns)]


# ---------------------------------------------------------------------------------------------
# the course's checker (Red Book checker.c)

CHECKER_W, CHECKER_H = 96, 64
# checker.c's corners in its order (bottom left, top left, top right, bottom right): red, green,
# cyan, magenta, an affine function of the position, so that either diagonal split of a quad
# interpolates alike (Mesa's drivers split quads differently).
CORNER_COLOURS = [(1.0, 0.2, 0.2), (0.2, 1.0, 0.2), (0.2, 1.0, 1.0), (1.0, 0.2, 1.0)]


def _checker_view(gl, glu):
    """Red Book checker.c's view: gluPerspective(60, w/h, 1, 30), the scene 3.6 in front."""
    gl.glViewport(0, 0, CHECKER_W, CHECKER_H)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(60.0, CHECKER_W / CHECKER_H, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.6)


def _checker_quads(gl, colours=None):
    """checker.c's two quads: one facing the eye, one turned 45 degrees away (receding)."""
    for corners in (((-2.0, -1.0, 0.0), (-2.0, 1.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0)),
                    ((1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (2.41421, 1.0, -1.41421),
                     (2.41421, -1.0, -1.41421))):
        gl.glBegin(gl.GL_QUADS)
        for k, ((x, y, z), (s, t)) in enumerate(zip(corners, ((0, 0), (0, 1), (1, 1), (1, 0)))):
            if colours is not None:
                gl.glColor4f(*colours[k])
            gl.glTexCoord2f(float(s), float(t))
            gl.glVertex3f(x, y, z)
        gl.glEnd()


@scene(feature=FEATURE, width=CHECKER_W, height=CHECKER_H)
def tex_checker_nearest_modulate(gl, glu, glut):
    """The course's 64x64 checker (Red Book checker.c: c = ((i & 8 == 0) ^ (j & 8 == 0)) * 255), NEAREST, REPEAT, GL_MODULATE, on checker.c's two quads, one facing the eye and one receding at 45 degrees: the white squares take the corner colours (red, green, cyan, magenta, interpolated), the black squares stay black; the receding quad's squares shrink with distance."""
    _checker_view(gl, glu)
    texture_2d(gl, 1, checker_image(), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT,
               env=gl.GL_MODULATE)
    _checker_quads(gl, [c + (1.0,) for c in CORNER_COLOURS])


@scene(feature=FEATURE, width=CHECKER_W, height=CHECKER_H)
def tex_checker_decal(gl, glu, glut):
    """The checker with GL_DECAL: left as RGB (internal format GL_RGB: the texture replaces the corner colours outright, black and white), right as RGBA whose black squares have alpha 0.25 (DECAL blends the texture over the interpolated colour by the texel's alpha, so the colours show through the dark squares); the source image is given as bytes."""
    _checker_view(gl, glu)
    image = checker_image()
    image[..., 3] = np.where(image[..., 0] == 0, 64, 255)
    colours = [c + (1.0,) for c in CORNER_COLOURS]
    texture_2d(gl, 1, image, gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, internal=gl.GL_RGB,
               form="bytes", env=gl.GL_DECAL)
    texture_2d(gl, 2, image, gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, form="bytes")
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glBegin(gl.GL_QUADS)
    for k, ((x, y), (s, t)) in enumerate(zip(((-2.0, -1.0), (-2.0, 1.0), (0.0, 1.0), (0.0, -1.0)),
                                             ((0, 0), (0, 1), (1, 1), (1, 0)))):
        gl.glColor4f(*colours[k])
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glBegin(gl.GL_QUADS)
    for k, ((x, y, z), (s, t)) in enumerate(zip(((1.0, -1.0, 0.0), (1.0, 1.0, 0.0),
                                                 (2.41421, 1.0, -1.41421), (2.41421, -1.0, -1.41421)),
                                                ((0, 0), (0, 1), (1, 1), (1, 0)))):
        gl.glColor4f(*colours[k])
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex3f(x, y, z)
    gl.glEnd()


@scene(feature=FEATURE, width=CHECKER_W, height=CHECKER_H)
def tex_checker_replace_nested_lists(gl, glu, glut):
    """The checker given to glTexImage2D as nested Python lists (64 rows of 64 [r, g, b, a] lists), GL_REPLACE on checker.c's quads, texture coordinates 0..3 (REPEAT: three squares of eight per texture repeat along each side, 24 across)."""
    _checker_view(gl, glu)
    texture_2d(gl, 1, checker_image(), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, form="list",
               env=gl.GL_REPLACE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(3.0, 3.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    _checker_quads(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)


# ---------------------------------------------------------------------------------------------
# wraps and border colours

def _wrap_grid(gl, filter_, w, h):
    """A 2x2 texture (red, green / blue, yellow) with the purple BORDER colour in a 5x5
    grid: column = wrap S, row = wrap T (WRAPS order, from the bottom left), coordinates -1..2."""
    setup_window(gl, w, h, BACKGROUND)
    texture_2d(gl, 1, colour_grid(2, 2), filter_, filter_, env=gl.GL_REPLACE, border=BORDER)
    cells = grid_cells(w, h, 5, 5)
    for k, (x0, y0, x1, y1) in enumerate(cells):
        set_params(gl, gl.GL_TEXTURE_2D, wrap=(getattr(gl, WRAPS[k % 5]), getattr(gl, WRAPS[k // 5])))
        quad(gl, x0, y0, x1, y1, -1.0, -1.0, 2.0, 2.0)


@scene(feature=FEATURE, width=128, height=96)
def tex_wrap_pairs_nearest(gl, glu, glut):
    """Every pair of wraps (S by column, T by row: REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, MIRRORED_REPEAT from the bottom left) on a 2x2 texture (red green / blue yellow) with coordinates -1..2, NEAREST: REPEAT shows three copies, MIRRORED_REPEAT alternates the order, CLAMP and CLAMP_TO_EDGE stretch the edge texels (NEAREST never reaches the border), CLAMP_TO_BORDER shows the purple border colour outside [0, 1]."""
    _wrap_grid(gl, gl.GL_NEAREST, 128, 96)


@scene(feature=FEATURE, width=128, height=96)
def tex_wrap_pairs_linear(gl, glu, glut):
    """The wrap grid of tex_wrap_pairs_nearest with LINEAR filtering: CLAMP now blends half the border colour into the texels at the edges of [0, 1] (and gives pure edge texels beyond), CLAMP_TO_EDGE never shows the border, CLAMP_TO_BORDER fades from the edge texels into the border colour over one texel; REPEAT and MIRRORED_REPEAT blend across the seams differently (REPEAT mixes opposite edges, MIRRORED_REPEAT the same texel)."""
    _wrap_grid(gl, gl.GL_LINEAR, 128, 96)


@scene(feature=FEATURE, width=96, height=64)
def tex_border_colour_clamp(gl, glu, glut):
    """GL_CLAMP and GL_CLAMP_TO_BORDER with LINEAR filtering and three border colours (opaque purple, half-transparent blue, and the default transparent black), the result blended over the grey background with SRC_ALPHA: the 4x4 texel grid in the middle of each quad (coordinates -0.5..1.5) is framed by its border colour, faded in at the texture's edge (CLAMP: from the edge texels, half a texel in)."""
    setup_window(gl, 96, 64, (0.5, 0.5, 0.5, 1.0))
    enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    texture_2d(gl, 1, colour_grid(4, 4), gl.GL_LINEAR, gl.GL_LINEAR, env=gl.GL_REPLACE)
    cells = grid_cells(96, 64, 3, 2)
    borders = (BORDER, (0.1, 0.3, 1.0, 0.5), None)
    for k, (x0, y0, x1, y1) in enumerate(cells):
        wrap = (gl.GL_CLAMP, gl.GL_CLAMP_TO_BORDER)[k // 3]
        border = borders[k % 3] or (0.0, 0.0, 0.0, 0.0)
        set_params(gl, gl.GL_TEXTURE_2D, wrap=(wrap, wrap), border=border)
        quad(gl, x0, y0, x1, y1, -0.5, -0.5, 1.5, 1.5)


@scene(feature=FEATURE, width=96, height=48)
def tex_image_with_border(gl, glu, glut):
    """glTexImage2D with border 1: a 6x6 image whose outer ring (the border texels) is magenta around a 4x4 grid, drawn with CLAMP (left) and CLAMP_TO_BORDER (right), LINEAR, coordinates -0.5..1.5, the border colour set to cyan. Mesa strips a texture's border texels at upload (gallium has no texture borders), so the cyan border colour shows, never the magenta texels."""
    setup_window(gl, 96, 48, BACKGROUND)
    image = np.empty((6, 6, 4), np.uint8)
    image[...] = (255, 0, 255, 255)
    image[1:5, 1:5] = colour_grid(4, 4)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 6, 6, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glGetError()
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR, gl.GL_LINEAR, border=(0.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for k, wrap in enumerate((gl.GL_CLAMP, gl.GL_CLAMP_TO_BORDER)):
        set_params(gl, gl.GL_TEXTURE_2D, wrap=(wrap, wrap))
        quad(gl, 4.0 + 48 * k, 4.0, 44.0 + 48 * k, 44.0, -0.5, -0.5, 1.5, 1.5)


@scene(feature=FEATURE, width=128, height=80)
def tex_ramp_filters_wraps(gl, glu, glut):
    """The 4-texel ramp of MESA_RULES (0, 80, 160, 240, grey), a 4x1 texture, in ten rows: NEAREST (top five) and LINEAR (bottom five), each with one wrap (REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER with a mid-blue border, MIRRORED_REPEAT, top to bottom); the left block maps the texture once onto 32 pixels (8 per texel: NEAREST 0,0,...,240; LINEAR+CLAMP ends at 180, LINEAR+CLAMP_TO_EDGE at 240), the right block shows coordinates -1..2 across 96 pixels."""
    setup_window(gl, 128, 80, BACKGROUND)
    ramp = np.array([[[v, v, v, 255] for v in (0, 80, 160, 240)]], dtype=np.uint8)
    texture_2d(gl, 1, ramp, env=gl.GL_REPLACE, border=(0.2, 0.4, 1.0, 1.0))
    for row in range(10):
        filter_ = gl.GL_NEAREST if row >= 5 else gl.GL_LINEAR
        wrap = getattr(gl, WRAPS[4 - row % 5])
        set_params(gl, gl.GL_TEXTURE_2D, filter_, filter_, wrap=(wrap, gl.GL_CLAMP_TO_EDGE))
        y = 8.0 * row
        quad(gl, 0.0, y + 1.0, 32.0, y + 7.0)
        quad(gl, 32.0, y + 1.0, 128.0, y + 7.0, -1.0, 0.0, 2.0, 1.0)


# ---------------------------------------------------------------------------------------------
# 1D and 3D textures

@scene(feature=FEATURE, width=96, height=64)
def tex_1d(gl, glu, glut):
    """A 1D texture of eight distinct colours (glTexImage1D, glTexCoord1f): bottom band NEAREST over coordinates 0..1 (eight equal bars), middle band LINEAR (the bars blend into each other; REPEAT blends the ends together), top band coordinates -0.5..1.5 with MIRRORED_REPEAT, modulated by a vertical white-to-grey ramp."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    TEXEL_COLOURS[:8].copy())
    gl.glEnable(gl.GL_TEXTURE_1D)
    bands = ((gl.GL_NEAREST, gl.GL_REPEAT, 0.0, 1.0), (gl.GL_LINEAR, gl.GL_REPEAT, 0.0, 1.0),
             (gl.GL_LINEAR, gl.GL_MIRRORED_REPEAT, -0.5, 1.5))
    for k, (filter_, wrap, s0, s1) in enumerate(bands):
        set_params(gl, gl.GL_TEXTURE_1D, filter_, filter_, wrap)
        y0, y1 = 2.0 + 21.0 * k, 20.0 + 21.0 * k
        gl.glBegin(gl.GL_QUADS)
        for x, y, s, grey in ((2.0, y0, s0, 0.5), (94.0, y0, s1, 0.5), (94.0, y1, s1, 1.0),
                              (2.0, y1, s0, 1.0)):
            gl.glColor3f(grey, grey, grey)
            gl.glTexCoord1f(s)
            gl.glVertex2f(x, y)
        gl.glEnd()


def _texture_3d(gl, name, size=4):
    """A size^3 RGBA 3D texture: red along s, green along t, blue along r (0..255)."""
    r, t, s = np.meshgrid(*(np.linspace(0, 255, size).round(),) * 3, indexing="ij")
    image = np.stack([s, t, r, np.full_like(s, 255)], axis=-1).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_3D, name)
    gl.glTexImage3D(gl.GL_TEXTURE_3D, 0, gl.GL_RGBA, size, size, size, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, image.tobytes())
    gl.glEnable(gl.GL_TEXTURE_3D)


@scene(feature=FEATURE, width=128, height=64)
def tex_3d_slices(gl, glu, glut):
    """A 4x4x4 3D texture (red along s, green along t, blue along r), drawn as slices with glTexCoord3f: top row NEAREST at r = 0.1, 0.35, 0.6, 0.85 (the four layers of blue), bottom row LINEAR at the same r (blue blends between layers, CLAMP_TO_EDGE); the last quad of each row cuts diagonally through the volume (r from 0 to 1 across it)."""
    setup_window(gl, 128, 64, BACKGROUND)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _texture_3d(gl, 1)
    for row, filter_ in enumerate((gl.GL_LINEAR, gl.GL_NEAREST)):
        set_params(gl, gl.GL_TEXTURE_3D, filter_, filter_, gl.GL_CLAMP_TO_EDGE)
        for k, r in enumerate((0.1, 0.35, 0.6, 0.85, None)):
            x0, y0 = 1.0 + 25.5 * k, 2.0 + 32.0 * row
            rs = (r,) * 4 if r is not None else (0.0, 1.0, 1.0, 0.0)
            gl.glBegin(gl.GL_QUADS)
            for (x, y, s, t), rr in zip(((x0, y0, 0, 0), (x0 + 24, y0, 1, 0), (x0 + 24, y0 + 28, 1, 1),
                                         (x0, y0 + 28, 0, 1)), rs):
                gl.glTexCoord3f(float(s), float(t), rr)
                gl.glVertex2f(x, y)
            gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def tex_target_priority(gl, glu, glut):
    """OpenGL's priority of texture targets: with 1D, 2D and 3D textures all bound, the 3D one is used while GL_TEXTURE_3D is enabled (left), the 2D checker once 3D is disabled (middle), the 1D bars once 2D is disabled too (right); a last strip with only GL_TEXTURE_2D enabled but object 0 (no image) bound draws untextured (the vertex colour)."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    TEXEL_COLOURS[:8].copy())
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    texture_2d(gl, 2, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST)
    _texture_3d(gl, 3)
    set_params(gl, gl.GL_TEXTURE_3D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glColor3f(0.9, 0.4, 0.1)
    for k, disable in enumerate((None, gl.GL_TEXTURE_3D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_1D)):
        if disable is not None:
            gl.glDisable(disable)
        if k == 3:
            gl.glBindTexture(gl.GL_TEXTURE_2D, 0)
            gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBegin(gl.GL_QUADS)
        for x, y, s, t in ((2.0, 2.0, 0, 0), (22.0, 2.0, 1, 0), (22.0, 62.0, 1, 1), (2.0, 62.0, 0, 1)):
            gl.glTexCoord3f(float(s), float(t), 0.5)
            gl.glVertex2f(x + 24.0 * k, y)
        gl.glEnd()


# ---------------------------------------------------------------------------------------------
# formats

BASE_FORMATS = ("GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB", "GL_RGBA")


@scene(feature=FEATURE, width=96, height=64)
def tex_base_formats_modulate(gl, glu, glut):
    """The same gradient image (red left to right, green and alpha bottom to top, blue right to left) stored with each base internal format, left to right ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA, GL_MODULATE over an orange quad, blended (SRC_ALPHA) over a blue and grey striped background: LUMINANCE takes the red channel as L, ALPHA keeps only alpha (the quad colour with the texture's alpha), INTENSITY puts I in every channel, alpha included."""
    setup_window(gl, 96, 64, BACKGROUND)
    for k in range(6):
        gl.glColor3f(*((0.2, 0.3, 0.9) if k % 2 else (0.6, 0.6, 0.6)))
        gl.glRecti(0, 10 * k + 2, 96, 10 * k + 7)
    enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    image = gradient_image(16, 16)
    for k, fmt in enumerate(BASE_FORMATS):
        texture_2d(gl, k + 1, image, gl.GL_NEAREST, gl.GL_NEAREST, internal=getattr(gl, fmt),
                   env=gl.GL_MODULATE)
        quad(gl, 16.0 * k + 1, 2.0, 16.0 * k + 15, 62.0, colours=(1.0, 0.8, 0.5, 1.0))


# Sized internal formats and what Mesa stores them as (its choice of format decides quantisation).
SIZED_FORMATS = ("GL_RGBA4", "GL_RGB5_A1", "GL_R3_G3_B2", "GL_RGBA2", "GL_RGB4", "GL_RGB5",
                 "GL_RGB8", "GL_RGB10_A2", "GL_RGBA8", "GL_LUMINANCE4", "GL_LUMINANCE8_ALPHA8",
                 "GL_LUMINANCE4_ALPHA4", "GL_ALPHA4", "GL_INTENSITY4", "GL_INTENSITY8", "GL_RGBA12")


@scene(feature=FEATURE, width=128, height=64)
def tex_sized_internal_formats(gl, glu, glut):
    """A 32x32 gradient (red, blue across; green, alpha up) stored in 16 sized internal formats, one strip each, left to right: RGBA4, RGB5_A1, R3_G3_B2, RGBA2, RGB4, RGB5, RGB8, RGB10_A2, RGBA8, LUMINANCE4, LUMINANCE8_ALPHA8, LUMINANCE4_ALPHA4, ALPHA4, INTENSITY4, INTENSITY8, RGBA12; GL_REPLACE, so the stored RGBA (alpha included) is the texel as Mesa quantised it: the strips show the bands of each format's bit depth (Mesa picks its own storage: RGBA2 and RGB4 may get more bits than asked)."""
    setup_window(gl, 128, 64, BACKGROUND)
    image = gradient_image(32, 32)
    for k, fmt in enumerate(SIZED_FORMATS):
        texture_2d(gl, k + 1, image, gl.GL_NEAREST, gl.GL_NEAREST, internal=getattr(gl, fmt),
                   env=gl.GL_REPLACE)
        quad(gl, 8.0 * k, 0.0, 8.0 * k + 8, 64.0, 0.0, 0.0, 1.0, 1.0)


def _pack_565(image):
    r, g, b = (image[..., c].astype(np.uint16) for c in range(3))
    return ((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3)


def _source_uploads(gl, image):
    """(internal, format, type, data) uploading `image` (uint8 RGBA h x w) in many client forms."""
    rgba = image
    f = image.astype(np.float32) / 255.0
    r, g, b, a = (image[..., c].astype(np.uint32) for c in range(4))
    u16 = (image.astype(np.uint16) * 257)
    return [
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba),
        (gl.GL_RGB, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(rgba[..., :3]).tobytes()),
        (gl.GL_RGBA, gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(rgba[..., [2, 1, 0, 3]])),
        (gl.GL_RGB, gl.GL_BGR, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(rgba[..., [2, 1, 0]])),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_BYTE, (image // 2).astype(np.int8)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, u16),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_SHORT, (u16 // 2).astype(np.int16)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_INT, image.astype(np.uint32) * 16843009),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_INT, (image.astype(np.int64) * 8421504).astype(np.int32)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_FLOAT, f),
        (gl.GL_RGB, gl.GL_RGB, gl.GL_UNSIGNED_SHORT_5_6_5, _pack_565(image)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_4_4_4_4,
         (((r >> 4) << 12) | ((g >> 4) << 8) | ((b >> 4) << 4) | (a >> 4)).astype(np.uint16)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT_5_5_5_1,
         (((r >> 3) << 11) | ((g >> 3) << 6) | ((b >> 3) << 1) | (a >> 7)).astype(np.uint16)),
        (gl.GL_RGBA, gl.GL_BGRA, gl.GL_UNSIGNED_SHORT_1_5_5_5_REV,
         (((a >> 7) << 15) | ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3)).astype(np.uint16)),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_INT_8_8_8_8, (r << 24) | (g << 16) | (b << 8) | a),
        (gl.GL_RGBA, gl.GL_BGRA, gl.GL_UNSIGNED_INT_8_8_8_8_REV, (a << 24) | (r << 16) | (g << 8) | b),
        (gl.GL_RGBA, gl.GL_RGBA, gl.GL_UNSIGNED_INT_2_10_10_10_REV,
         ((a >> 6) << 30) | ((b * 4) << 20) | ((g * 4) << 10) | (r * 4)),
        (gl.GL_RGB, gl.GL_RGB, gl.GL_UNSIGNED_BYTE_3_3_2,
         (((r >> 5) << 5) | ((g >> 5) << 2) | (b >> 6)).astype(np.uint8)),
        (gl.GL_LUMINANCE, gl.GL_RED, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(image[..., 0])),
        (gl.GL_RGB, gl.GL_GREEN, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(image[..., 1])),
        (gl.GL_RGBA, gl.GL_BLUE, gl.GL_FLOAT, np.ascontiguousarray(f[..., 2])),
        (gl.GL_LUMINANCE_ALPHA, gl.GL_LUMINANCE_ALPHA, gl.GL_UNSIGNED_BYTE,
         np.ascontiguousarray(image[..., [0, 3]]).tolist()),
        (gl.GL_ALPHA, gl.GL_ALPHA, gl.GL_UNSIGNED_SHORT, np.ascontiguousarray(u16[..., 3])),
        (gl.GL_RGBA, gl.GL_LUMINANCE, gl.GL_FLOAT, np.ascontiguousarray(f[..., 1]).tolist()),
    ]


@scene(feature=FEATURE, width=96, height=64)
def tex_source_formats_types(gl, glu, glut):
    """One 8x8 gradient uploaded 24 ways, a 6x4 grid of quads (GL_REPLACE, NEAREST), from the bottom left: RGBA, RGB (as bytes), BGRA, BGR of UNSIGNED_BYTE; RGBA as BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT, FLOAT; the packed types 5_6_5, 4_4_4_4, 5_5_5_1, 1_5_5_5_REV (BGRA), 8_8_8_8, 8_8_8_8_REV (BGRA), 2_10_10_10_REV, 3_3_2; single channels RED into LUMINANCE, GREEN into RGB, BLUE (FLOAT) into RGBA; LUMINANCE_ALPHA as nested lists; ALPHA of UNSIGNED_SHORT; LUMINANCE FLOAT lists into RGBA. The signed types carry the image at half their range (0..127 for BYTE, so 127 is 1); packed types show their bit depth."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_TEXTURE_2D)
    cells = grid_cells(96, 64, 6, 4)
    for k, ((internal, fmt, type_, data), (x0, y0, x1, y1)) in enumerate(
            zip(_source_uploads(gl, gradient_image(8, 8)), cells)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 8, 8, 0, fmt, type_, data)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST, gl.GL_NEAREST)
        quad(gl, x0, y0, x1, y1)
    gl.glGetError()


@scene(feature=FEATURE, width=96, height=64)
def tex_unpack_pixel_store(gl, glu, glut):
    """glPixelStore unpack state on glTexImage2D: from a 16x12 RGB source image (bytes, one 48-byte row after another), six 5x4 textures: alignment 1, 2, 4 and 8 read the 15-byte rows with padding (row starts drift where the padding is wrong for the data, a deliberate shear), then GL_UNPACK_ROW_LENGTH 16 with SKIP_PIXELS 3 and SKIP_ROWS 2 (alignment 1) cuts out the sub-rectangle at (3, 2), and alignment 4 with row length 16 the one at the origin. The state is reset afterwards."""
    setup_window(gl, 96, 64, BACKGROUND)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    source = np.ascontiguousarray(colour_grid(16, 12)[..., :3]).tobytes()
    settings = ({"GL_UNPACK_ALIGNMENT": 1}, {"GL_UNPACK_ALIGNMENT": 2}, {"GL_UNPACK_ALIGNMENT": 4},
                {"GL_UNPACK_ALIGNMENT": 8},
                {"GL_UNPACK_ALIGNMENT": 1, "GL_UNPACK_ROW_LENGTH": 16, "GL_UNPACK_SKIP_PIXELS": 3,
                 "GL_UNPACK_SKIP_ROWS": 2},
                {"GL_UNPACK_ALIGNMENT": 4, "GL_UNPACK_ROW_LENGTH": 16})
    for k, (setting, (x0, y0, x1, y1)) in enumerate(zip(settings, grid_cells(96, 64, 3, 2))):
        for pname, value in setting.items():
            gl.glPixelStorei(getattr(gl, pname), value)
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 5, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, source)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST, gl.GL_NEAREST)
        quad(gl, x0, y0, x1, y1)
        for pname in ("GL_UNPACK_ROW_LENGTH", "GL_UNPACK_SKIP_PIXELS", "GL_UNPACK_SKIP_ROWS"):
            gl.glPixelStorei(getattr(gl, pname), 0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)


@scene(feature=FEATURE, width=96, height=64)
def tex_npot_sizes(gl, glu, glut):
    """Non-power-of-two textures (OpenGL 2.0): a 5x3 and a 7x1 colour grid, NEAREST with REPEAT and coordinates 0..2 (two whole copies each, every texel the same width), and a 13x11 checker-like grid LINEAR with MIRRORED_REPEAT."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, colour_grid(5, 3), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_REPLACE)
    quad(gl, 2.0, 34.0, 46.0, 62.0, 0.0, 0.0, 2.0, 2.0)
    texture_2d(gl, 2, colour_grid(7, 1), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT)
    quad(gl, 50.0, 34.0, 94.0, 62.0, 0.0, 0.0, 2.0, 2.0)
    texture_2d(gl, 3, colour_grid(13, 11), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_MIRRORED_REPEAT)
    quad(gl, 2.0, 2.0, 94.0, 30.0, -0.5, -0.5, 1.5, 1.5)


# ---------------------------------------------------------------------------------------------
# filtering without mipmaps

@scene(feature=FEATURE, width=96, height=64)
def tex_linear_magnification(gl, glu, glut):
    """A 4x4 colour grid magnified onto 44x44 pixels: NEAREST (left: sharp 11-pixel squares) and LINEAR (right: bilinear blends between texel centres, REPEAT blending the opposite edges together at the quad's border), MODULATE with white."""
    setup_window(gl, 96, 64, BACKGROUND)
    for k, filter_ in enumerate((gl.GL_NEAREST, gl.GL_LINEAR)):
        texture_2d(gl, k + 1, colour_grid(4, 4), filter_, filter_, gl.GL_REPEAT, env=gl.GL_MODULATE)
        quad(gl, 2.0 + 48 * k, 10.0, 46.0 + 48 * k, 54.0, colours=(1.0, 1.0, 1.0))


@scene(feature=FEATURE, width=96, height=64)
def tex_linear_minification(gl, glu, glut):
    """The 64x64 checker minified without mipmaps: 20x20 pixels (NEAREST left: a moire of single texels; LINEAR middle: 2x2 averages, still aliased), and a quad receding in perspective on the right with NEAREST magnification near and LINEAR minification far (the filter switches where the texel-to-pixel ratio passes 1)."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, checker_image(), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_REPLACE)
    quad(gl, 4.0, 22.0, 24.0, 42.0)
    texture_2d(gl, 2, checker_image(), gl.GL_LINEAR, gl.GL_LINEAR)
    quad(gl, 34.0, 22.0, 54.0, 42.0)
    texture_2d(gl, 3, checker_image(), gl.GL_LINEAR, gl.GL_NEAREST)
    gl.glViewport(60, 0, 36, 64)
    load_frustum(gl, -0.5, 0.5, -1.0, 1.0, 1.0, 60.0)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0, 0, -1.0, -1.0), (1, 0, 1.0, -1.0), (1, 8, 1.0, -50.0), (0, 8, -1.0, -50.0)):
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    gl.glViewport(0, 0, 96, 64)


@scene(feature=FEATURE, width=96, height=64)
def tex_coords_far_outside(gl, glu, glut):
    """Texture coordinates far outside [0, 1] (REPEAT, an 8x8 colour grid, NEAREST): bottom strip s from 100 to 101 (exactly one copy: float32 still resolves each texel), middle strip 10,000 to 10,001 (float32 steps of 1/1024 of a repeat: still the eight columns), top strip s from 0 to 100 across 96 pixels, and t from 10,000 to 10,000.5 (precision loss in the interpolated coordinate shows as jitter in the bands)."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, colour_grid(8, 8), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_REPLACE)
    quad(gl, 0.0, 0.0, 96.0, 20.0, 100.0, 0.0, 101.0, 1.0)
    quad(gl, 0.0, 22.0, 96.0, 42.0, 10000.0, 0.0, 10001.0, 1.0)
    quad(gl, 0.0, 44.0, 96.0, 64.0, 0.0, 10000.0, 100.0, 10000.5)


# ---------------------------------------------------------------------------------------------
# sub-images and copies

@scene(feature=FEATURE, width=96, height=64)
def tex_sub_image(gl, glu, glut):
    """glTexSubImage2D: the 16x16 checker, then a 6x4 colour grid written at (2, 3), a 3x3 one at (12, 11) given as nested lists with GL_UNPACK_ALIGNMENT 1, and a patch of half-transparent white as RGB bytes at (8, 0) (its alpha stays what the checker had), drawn after each step on quads left to right (the first draw shows the checker alone: each draw uses the texture as it was then); then glTexSubImage1D into a 1D texture (top strip)."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_REPLACE)
    quad(gl, 2.0, 16.0, 22.0, 36.0)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 3, 6, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, colour_grid(6, 4))
    quad(gl, 26.0, 16.0, 46.0, 36.0)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 12, 11, 3, 3, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                       colour_grid(3, 3)[..., :3].tolist())
    quad(gl, 50.0, 16.0, 70.0, 36.0)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 8, 0, 4, 2, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, bytes([200] * 24))
    quad(gl, 74.0, 16.0, 94.0, 36.0)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 2)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    TEXEL_COLOURS[:8].copy())
    gl.glTexSubImage1D(gl.GL_TEXTURE_1D, 0, 3, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, TEXEL_COLOURS[12:14].copy())
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    quad(gl, 2.0, 44.0, 94.0, 60.0)
    gl.glDisable(gl.GL_TEXTURE_1D)


def _draw_copy_source(gl):
    """A colourful 32x32 picture in the bottom-left corner: a smooth-shaded triangle (alpha 1,
    0.6, 0.2 at its corners) on a white square with a blue band of alpha 0.3, for the copy scenes
    to take as their texture."""
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    gl.glRecti(0, 0, 32, 32)
    gl.glColor4f(0.1, 0.2, 0.9, 0.3)
    gl.glRecti(0, 20, 32, 26)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.0, 0.0, 1.0)
    gl.glVertex2f(2.0, 2.0)
    gl.glColor4f(0.0, 1.0, 0.0, 0.6)
    gl.glVertex2f(30.0, 6.0)
    gl.glColor4f(0.0, 0.0, 1.0, 0.2)
    gl.glVertex2f(12.0, 30.0)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def tex_copy_tex_image(gl, glu, glut):
    """glCopyTexImage2D of what was drawn: a 32x32 picture (a shaded triangle on white with a blue band) in the bottom-left corner is copied into texture 1 (GL_RGB), then drawn on a quad turned 30 degrees (middle, LINEAR); glCopyTexSubImage2D then copies the 16x16 framebuffer region at (8, 8) into the texture's corner (10, 12), drawn on the right. The source picture stays in the corner."""
    setup_window(gl, 96, 64, BACKGROUND)
    _draw_copy_source(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, 0, 32, 32, 0)
    set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPushMatrix()
    gl.glTranslatef(52.0, 32.0, 0.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    quad(gl, -12.0, -12.0, 12.0, 12.0)
    gl.glPopMatrix()
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 10, 12, 8, 8, 16, 16)
    quad(gl, 68.0, 18.0, 94.0, 44.0)


@scene(feature=FEATURE, width=96, height=64)
def tex_copy_tex_image_formats(gl, glu, glut):
    """glCopyTexImage2D of the drawn 32x32 picture into textures of other internal formats: LUMINANCE (grey from the red channel), ALPHA (used with MODULATE over white and blended: the picture's alpha, low in the band and towards the triangle's top), RGB5_A1 (quantised), and glCopyTexImage1D of the picture's row 4 into a 1D texture (right strip)."""
    setup_window(gl, 96, 64, BACKGROUND)
    _draw_copy_source(gl)
    enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(1.0, 1.0, 1.0)
    for k, internal in enumerate((gl.GL_LUMINANCE, gl.GL_ALPHA, gl.GL_RGB5_A1)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 0, 0, 32, 32, 0)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
        x0, y0 = ((34.0, 2.0), (34.0, 34.0), (2.0, 34.0))[k]
        quad(gl, x0, y0, x0 + 28, y0 + 28)
        gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 4)
    gl.glCopyTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 0, 4, 32, 0)
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    quad(gl, 66.0, 2.0, 94.0, 62.0)
    gl.glDisable(gl.GL_TEXTURE_1D)


# ---------------------------------------------------------------------------------------------
# texgen and projective texturing

def sphere_quads_uv(dp: float) -> list[tuple[tuple, tuple]]:
    """The course's unit sphere (lighting.sphere_quads' quads) with texture coordinates
    (longitude / 2 pi, (latitude + pi/2) / pi) at each corner: [(position, (s, t)), ...]."""
    n_lat, n_lon = int(round(math.pi / dp)), int(round(2.0 * math.pi / dp))
    out = []
    for i in range(n_lat):
        for j in range(n_lon):
            for a, b in ((i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)):
                t, p = -math.pi / 2 + a * math.pi / n_lat, b * 2.0 * math.pi / n_lon
                position = (math.cos(t) * math.cos(p), math.sin(t), -math.cos(t) * math.sin(p))
                out.append((position, (b / n_lon, a / n_lat)))
    return out


def draw_sphere(gl, dp: float, texcoords: bool = True):
    """The unit sphere as GL_QUADS with normals (= positions) and, if asked, texture coordinates."""
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), (s, t) in sphere_quads_uv(dp):
        gl.glNormal3f(x, y, z)
        if texcoords:
            gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _sphere_view(gl, glu, w=96, h=64, eye_distance=4.0):
    gl.glViewport(0, 0, w, h)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, w / h, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -eye_distance)


def _texgen(gl, mode, planes=None, coords=("S", "T")):
    """glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode) for each coord, the planes given (pname ->
    {coord: plane}), and glEnable(GL_TEXTURE_GEN_<coord>)."""
    for c in coords:
        gl.glTexGeni(getattr(gl, f"GL_{c}"), gl.GL_TEXTURE_GEN_MODE, mode)
        for pname, per_coord in (planes or {}).items():
            gl.glTexGenfv(getattr(gl, f"GL_{c}"), pname, list(per_coord[c]))
        gl.glEnable(getattr(gl, f"GL_TEXTURE_GEN_{c}"))


def _disable_texgen(gl, coords=("S", "T", "R", "Q")):
    for c in coords:
        gl.glDisable(getattr(gl, f"GL_TEXTURE_GEN_{c}"))


@scene(feature=FEATURE, width=96, height=64)
def tex_texgen_sphere_map(gl, glu, glut):
    """GL_SPHERE_MAP texgen for S and T: a colour-grid environment map (8x8, LINEAR) reflected in two spheres, left at the centre of the view, right rotated and placed off-axis (the reflection depends on the eye-space normal and the direction to the eye, not the object's texture coordinates, which are not given)."""
    _sphere_view(gl, glu)
    texture_2d(gl, 1, colour_grid(8, 8), gl.GL_LINEAR, gl.GL_LINEAR, env=gl.GL_REPLACE)
    _texgen(gl, gl.GL_SPHERE_MAP)
    for x, angle in ((-1.1, 0.0), (1.1, 50.0)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glRotatef(angle, 1.0, 1.0, 0.0)
        gl.glScalef(0.9, 0.9, 0.9)
        draw_sphere(gl, math.pi / 12, texcoords=False)
        gl.glPopMatrix()
    _disable_texgen(gl)


@scene(feature=FEATURE, width=96, height=64)
def tex_texgen_object_linear(gl, glu, glut):
    """GL_OBJECT_LINEAR texgen: s = 0.5 x + 0.5 z, t = y / 2 (object coordinates), REPEAT, the 16x16 checker with MODULATE over a lit-looking yellow: on a rotated sphere (left) the checker stays fixed to the object; on a cube face grid (right), translated, the stripes follow the object, not the eye."""
    _sphere_view(gl, glu)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_MODULATE)
    planes = {gl.GL_OBJECT_PLANE: {"S": (0.5, 0.0, 0.5, 0.0), "T": (0.0, 0.5, 0.0, 0.0)}}
    _texgen(gl, gl.GL_OBJECT_LINEAR, planes)
    gl.glColor3f(1.0, 0.9, 0.4)
    gl.glPushMatrix()
    gl.glTranslatef(-1.1, 0.0, 0.0)
    gl.glRotatef(35.0, 0.3, 1.0, 0.0)
    draw_sphere(gl, math.pi / 12, texcoords=False)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0.2, 0.0)
    gl.glRotatef(-30.0, 0.0, 1.0, 0.0)
    quad(gl, -0.8, -0.8, 0.8, 0.8)
    gl.glPopMatrix()
    _disable_texgen(gl)


@scene(feature=FEATURE, width=96, height=64)
def tex_texgen_eye_linear(gl, glu, glut):
    """GL_EYE_LINEAR texgen: the eye planes (s = x, t = y scaled by 0.6) are given while the modelview holds a 20-degree rotation, so OpenGL stores them transformed by its inverse; the checker is then projected from the eye: two spheres and a quad at different depths show the same fixed stripes across the screen (rotated 20 degrees), regardless of where the objects move."""
    _sphere_view(gl, glu)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_MODULATE)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    planes = {gl.GL_EYE_PLANE: {"S": (0.6, 0.0, 0.0, 0.0), "T": (0.0, 0.6, 0.0, 0.0)}}
    _texgen(gl, gl.GL_EYE_LINEAR, planes)
    gl.glPopMatrix()
    gl.glColor3f(0.5, 0.9, 1.0)
    for x, z, scale in ((-1.2, 0.0, 0.8), (1.0, -1.5, 1.0)):
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, z)
        gl.glScalef(scale, scale, scale)
        draw_sphere(gl, math.pi / 12, texcoords=False)
        gl.glPopMatrix()
    quad(gl, -0.4, -1.4, 0.4, -0.9, z=0.5)
    _disable_texgen(gl)


@scene(feature=FEATURE, width=96, height=64)
def tex_texgen_normal_reflection_map(gl, glu, glut):
    """GL_NORMAL_MAP (left) and GL_REFLECTION_MAP (right) texgen for S, T and R into a 3D texture (4x4x4, colour = (s, t, r) as (red, green, blue), LINEAR, CLAMP_TO_EDGE), biased by the texture matrix from [-1, 1] to [0, 1]: the left sphere shows its eye-space normals as colours, the right one its reflection vectors."""
    _sphere_view(gl, glu)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _texture_3d(gl, 1)
    set_params(gl, gl.GL_TEXTURE_3D, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.5)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for x, mode in ((-1.1, gl.GL_NORMAL_MAP), (1.1, gl.GL_REFLECTION_MAP)):
        _texgen(gl, mode, coords=("S", "T", "R"))
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glScalef(0.9, 0.9, 0.9)
        draw_sphere(gl, math.pi / 12, texcoords=False)
        gl.glPopMatrix()
    _disable_texgen(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)


@scene(feature=FEATURE, width=96, height=64)
def tex_projective_q(gl, glu, glut):
    """Projective texture coordinates with q != 1 (glTexCoord4f), the 16x16 checker (REPEAT, 2x2 copies of its four squares): left, a square whose (s, t, q) go from (0, 0, 1) on the left edge to (2, 0..2, 2) on the right, so s/q runs 0..1 and t/q shrinks to the right (the squares narrow and bunch projectively); right, a trapezoid whose q at the top is the ratio of its widths, undoing its keystone: the checker is laid out as on a rectangle, rows evenly spaced by texture, not by pixel."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_REPLACE)
    # (s q, t q, q) affine in the position on both quads, so both triangles of a quad agree
    gl.glBegin(gl.GL_QUADS)
    for x, y, s, t, q in ((2.0, 6.0, 0.0, 0.0, 1.0), (46.0, 6.0, 2.0, 0.0, 2.0),
                          (46.0, 58.0, 2.0, 2.0, 2.0), (2.0, 58.0, 0.0, 2.0, 1.0)):
        gl.glTexCoord4f(s, t, 0.0, q)
        gl.glVertex2f(x, y)
    gl.glEnd()
    top = 24.0 / 44.0      # the trapezoid's top width over its bottom width
    gl.glBegin(gl.GL_QUADS)
    for x, y, s, t, q in ((50.0, 6.0, 0.0, 0.0, 1.0), (94.0, 6.0, 2.0, 0.0, 1.0),
                          (84.0, 58.0, 2.0, 2.0, top), (60.0, 58.0, 0.0, 2.0, top)):
        gl.glTexCoord4f(s * q, t * q, 0.0, q)
        gl.glVertex2f(x, y)
    gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def tex_projective_spotlight(gl, glu, glut):
    """A projected texture (a slide projector): EYE_LINEAR texgen for S, T, R, Q with identity planes gives eye coordinates, and the texture matrix (bias 0.5, scale 0.5, a 30-degree gluPerspective, a gluLookAt from up and to the left) projects the colour grid (CLAMP_TO_BORDER, black border) onto a floor and a back wall drawn in white with MODULATE: the grid lands as a keystoned picture across both surfaces, black outside it."""
    gl.glViewport(0, 0, 96, 64)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    load_frustum(gl, -0.6, 0.6, -0.4, 0.4, 1.0, 30.0)
    texture_2d(gl, 1, colour_grid(8, 8), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_BORDER,
               border=(0.0, 0.0, 0.0, 1.0), env=gl.GL_MODULATE)
    identity = {"S": (1.0, 0, 0, 0), "T": (0, 1.0, 0, 0), "R": (0, 0, 1.0, 0), "Q": (0, 0, 0, 1.0)}
    _texgen(gl, gl.GL_EYE_LINEAR, {gl.GL_EYE_PLANE: identity}, coords=("S", "T", "R", "Q"))
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    glu.gluPerspective(30.0, 1.0, 1.0, 30.0)
    glu.gluLookAt(-2.0, 2.0, 0.0, 0.0, -1.0, -8.0, 0.0, 1.0, 0.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glBegin(gl.GL_QUADS)
    for x, y, z in ((-4.0, -1.0, -3.0), (4.0, -1.0, -3.0), (4.0, -1.0, -12.0), (-4.0, -1.0, -12.0),
                    (-4.0, -1.0, -12.0), (4.0, -1.0, -12.0), (4.0, 4.0, -12.0), (-4.0, 4.0, -12.0)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    _disable_texgen(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)


# ---------------------------------------------------------------------------------------------
# lighting, lines and points, fog, blending, alpha test

@scene(feature=FEATURE, width=128, height=96)
def tex_lit_specular_sphere(gl, glu, glut):
    """A textured, lit, specular sphere (the 16x16 checker, MODULATE, grey material with a white specular colour and shininess 12, one light from the upper right): left with the default GL_SINGLE_COLOR (the highlight is modulated by the texture, so it vanishes on the black squares), right with GL_SEPARATE_SPECULAR_COLOR (the specular colour is added after texturing: the highlight stays white over black squares too)."""
    _sphere_view(gl, glu, 128, 96, eye_distance=4.5)
    texture_2d(gl, 1, checker_image(16), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT, env=gl.GL_MODULATE)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [1.0, 1.0, 1.0, 0.0])
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, [0.7, 0.7, 0.7, 1.0])
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [1.0, 1.0, 1.0, 1.0])
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(4.0, 2.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for x, control in ((-1.05, gl.GL_SINGLE_COLOR), (1.05, gl.GL_SEPARATE_SPECULAR_COLOR)):
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, control)
        gl.glPushMatrix()
        gl.glTranslatef(x, 0.0, 0.0)
        gl.glRotatef(-20.0, 1.0, 0.0, 0.0)
        draw_sphere(gl, math.pi / 16)
        gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)


@scene(feature=FEATURE, width=96, height=64)
def tex_lines_and_points(gl, glu, glut):
    """Textured lines and points (a 1D-like 8x1 colour texture, NEAREST, REPLACE): horizontal lines of width 1 and 3 with s from 0 to 1 (the eight colours along each), a diagonal line with s from 0 to 2 (two repeats), a line loop and a row of size-5 points whose s steps through the texels (each point takes the one texture coordinate of its vertex)."""
    setup_window(gl, 96, 64, BACKGROUND)
    texture_2d(gl, 1, colour_grid(8, 1), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_REPLACE)
    for width, y in ((1.0, 58.5), (3.0, 50.5)):
        gl.glLineWidth(width)
        gl.glBegin(gl.GL_LINES)
        gl.glTexCoord2f(0.0, 0.5)
        gl.glVertex2f(4.0, y)
        gl.glTexCoord2f(1.0, 0.5)
        gl.glVertex2f(92.0, y)
        gl.glEnd()
    gl.glLineWidth(1.0)
    gl.glBegin(gl.GL_LINES)
    gl.glTexCoord2f(0.0, 0.5)
    gl.glVertex2f(4.0, 14.0)
    gl.glTexCoord2f(2.0, 0.5)
    gl.glVertex2f(60.0, 44.0)
    gl.glEnd()
    gl.glBegin(gl.GL_LINE_LOOP)
    for k, (x, y) in enumerate(((66.0, 14.0), (92.0, 14.0), (92.0, 44.0), (66.0, 44.0))):
        gl.glTexCoord2f(k / 4.0 + 0.0625, 0.5)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glPointSize(5.0)
    gl.glBegin(gl.GL_POINTS)
    for k in range(8):
        gl.glTexCoord2f((k + 0.5) / 8.0, 0.5)
        gl.glVertex2f(8.0 + 11.0 * k, 5.0)
    gl.glEnd()
    gl.glPointSize(1.0)


@scene(feature=FEATURE, width=96, height=64)
def tex_alpha_tested_foliage(gl, glu, glut):
    """Alpha-tested foliage: a leaf texture (alpha 1 inside an ellipse, a soft edge, 0 outside; LINEAR, MODULATE with green-tinted vertex colours) on upright quads receding in perspective, depth tested; left half glAlphaFunc(GL_GREATER, 0.5) (hard leaf edges, leaves behind show through the cut-outs), right half blended with SRC_ALPHA instead (soft edges), all under linear fog from 3 to 14."""
    gl.glViewport(0, 0, 96, 64)
    gl.glClearColor(0.7, 0.8, 0.9, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    load_frustum(gl, -0.6, 0.6, -0.4, 0.4, 1.0, 30.0)
    enable_fog(gl, gl.GL_LINEAR, (0.7, 0.8, 0.9, 1.0), start=3.0, end=14.0)
    texture_2d(gl, 1, leaf_image(), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_EDGE, env=gl.GL_MODULATE)
    for half in (0, 1):
        if half == 0:
            gl.glEnable(gl.GL_ALPHA_TEST)
            gl.glAlphaFunc(gl.GL_GREATER, 0.5)
        else:
            gl.glDisable(gl.GL_ALPHA_TEST)
            enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
        sign = -1.0 if half == 0 else 1.0
        # far to near, so blending composes back to front
        for k, z in enumerate((-12.0, -9.0, -6.5, -4.5, -3.0)):
            x = sign * (0.2 + 0.15 * k) * -z * 0.6     # spread from the middle outwards
            gl.glColor3f(0.8 + 0.04 * k, 1.0, 0.7)
            quad(gl, x - 0.5, -1.2, x + 0.5, 1.0 - 0.1 * k, z=z)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_FOG)


@scene(feature=FEATURE, width=96, height=64)
def tex_fog_and_blend(gl, glu, glut):
    """Texturing before fog and blending in the fragment order: a receding textured floor (the 64x64 checker, LINEAR, REPEAT 0..8, MODULATE with orange) under GL_EXP fog (density 0.12) fades to the fog colour with distance, black squares included; a half-transparent textured pane (colour grid, alpha 0.5 from the vertex colour, MODULATE) is blended over it, fogged too."""
    gl.glViewport(0, 0, 96, 64)
    gl.glClearColor(0.6, 0.6, 0.7, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    load_frustum(gl, -0.6, 0.6, -0.4, 0.4, 1.0, 40.0)
    enable_fog(gl, gl.GL_EXP, (0.6, 0.6, 0.7, 1.0), density=0.12)
    texture_2d(gl, 1, checker_image(), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT, env=gl.GL_MODULATE)
    gl.glColor3f(1.0, 0.6, 0.2)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0, 0, -6.0, -1.5), (8, 0, 6.0, -1.5), (8, 8, 6.0, -35.0), (0, 8, -6.0, -35.0)):
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()
    texture_2d(gl, 2, colour_grid(4, 4), gl.GL_NEAREST, gl.GL_NEAREST)
    enable_blend(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    quad(gl, -1.2, -0.6, 1.2, 1.2, colours=(1.0, 1.0, 1.0, 0.5), z=-5.0)
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_FOG)


# ---------------------------------------------------------------------------------------------
# texture objects and the attribute stack

@scene(feature=FEATURE, width=96, height=32)
def tex_objects_delete_rebind(gl, glu, glut):
    """Texture objects: objects 1 (checker) and 2 (colour grid) drawn in turn (first two quads); object 1 deleted while bound, which binds the default object 0 (no image: texturing stops, the quad shows its orange colour, third quad); name 1 re-created by glBindTexture with a new 2x2 image (fourth quad), and object 2 still intact (fifth). glIsTexture of 1 and 2 is queried after the delete."""
    setup_window(gl, 96, 32, BACKGROUND)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_MODULATE)
    texture_2d(gl, 2, colour_grid(4, 4), gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glColor3f(1.0, 0.6, 0.2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    quad(gl, 1.0, 6.0, 18.0, 26.0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    quad(gl, 20.0, 6.0, 37.0, 26.0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glDeleteTextures([1])
    gl.glIsTexture(1)
    gl.glIsTexture(2)
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    quad(gl, 39.0, 6.0, 56.0, 26.0)
    texture_2d(gl, 1, colour_grid(2, 2)[::-1].copy(), gl.GL_NEAREST, gl.GL_NEAREST)
    quad(gl, 58.0, 6.0, 75.0, 26.0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    quad(gl, 77.0, 6.0, 94.0, 26.0)


@scene(feature=FEATURE, width=96, height=32)
def tex_push_attrib_texture_bit(gl, glu, glut):
    """glPushAttrib(GL_TEXTURE_BIT) saves the binding, the bound object's parameters, the env mode and the enables: inside the push object 2 is bound, object 1's filter set to LINEAR before that, the env set to REPLACE and 1D texturing enabled (2D still wins); after glPopAttrib the checker (object 1, NEAREST again, MODULATE) returns. Quads left to right: before, inside, after; the binding and filter are queried after the pop."""
    setup_window(gl, 96, 32, BACKGROUND)
    texture_2d(gl, 2, colour_grid(4, 4), gl.GL_NEAREST, gl.GL_NEAREST)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_MODULATE)
    gl.glColor3f(0.4, 0.9, 1.0)
    quad(gl, 2.0, 4.0, 30.0, 28.0, 0.0, 0.0, 0.7, 0.7)
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_1D)
    quad(gl, 34.0, 4.0, 62.0, 28.0, 0.0, 0.0, 0.7, 0.7)
    gl.glPopAttrib()
    gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER)
    gl.glIsEnabled(gl.GL_TEXTURE_1D)
    quad(gl, 66.0, 4.0, 94.0, 28.0, 0.0, 0.0, 0.7, 0.7)


@scene(feature=FEATURE, width=64, height=32)
def tex_failed_upload_keeps_image(gl, glu, glut):
    """A failed glTexImage2D leaves the texture as it was: after uploading the checker, calls with a bad target, a negative level, a border of 2, an unknown format and a width of -1 each set their error (read by glGetError) and change nothing, so both quads (before and after) show the same checker."""
    setup_window(gl, 64, 32, BACKGROUND)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_REPLACE)
    quad(gl, 2.0, 2.0, 30.0, 30.0)
    image = colour_grid(4, 4)
    for target, level, w, border, fmt in ((gl.GL_TEXTURE_3D, 0, 4, 0, gl.GL_RGBA),
                                          (gl.GL_TEXTURE_2D, -1, 4, 0, gl.GL_RGBA),
                                          (gl.GL_TEXTURE_2D, 0, 4, 2, gl.GL_RGBA),
                                          (gl.GL_TEXTURE_2D, 0, 4, 0, gl.GL_RGBA + 1000),
                                          (gl.GL_TEXTURE_2D, 0, -1, 0, gl.GL_RGBA)):
        gl.glTexImage2D(target, level, gl.GL_RGBA, w, 4, border, fmt, gl.GL_UNSIGNED_BYTE, image)
        gl.glGetError()
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    quad(gl, 34.0, 2.0, 62.0, 30.0)


@scene(feature=FEATURE, width=64, height=32)
def tex_unpack_swap_bytes(gl, glu, glut):
    """GL_UNPACK_SWAP_BYTES: a 4x4 colour grid as GL_UNSIGNED_SHORT RGBA, given once in this machine's byte order (left) and once as big-endian 16-bit values with swap bytes on (right, the array recorded with its byte order): both quads show the same grid. The flag is queried and reset."""
    setup_window(gl, 64, 32, BACKGROUND)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    values = colour_grid(4, 4).astype(np.uint16) * 257
    for k, data in enumerate((values, values.astype(">u2"))):
        gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, int(data.dtype.byteorder == ">"))
        gl.glGetIntegerv(gl.GL_UNPACK_SWAP_BYTES)
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, data)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST, gl.GL_NEAREST)
        quad(gl, 2.0 + 32 * k, 2.0, 30.0 + 32 * k, 30.0)
    gl.glPixelStorei(gl.GL_UNPACK_SWAP_BYTES, 0)


# ---------------------------------------------------------------------------------------------
# the bench (conformance/bench.py)

BENCH_W, BENCH_H = 640, 480


def bench_nearest_quad(gl, glu, glut):
    """The bench's NEAREST-textured quad: 640x480, the 64x64 checker on a quad covering the
    window (coordinates 0..4, REPEAT), MODULATE with per-corner colours."""
    setup_window(gl, BENCH_W, BENCH_H, BACKGROUND)
    texture_2d(gl, 1, checker_image(), gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_REPEAT, env=gl.GL_MODULATE)
    quad(gl, 0.0, 0.0, float(BENCH_W), float(BENCH_H), 0.0, 0.0, 4.0, 3.0,
         colours=[CORNER_COLOURS[k] for k in (0, 3, 2, 1)])


@scene(feature=FEATURE, width=96, height=64)
def tex_copy_sub_image_1d_3d(gl, glu, glut):
    """glCopyTexSubImage1D and glCopyTexSubImage3D: the drawn 32x32 picture's row 10 (16 pixels from x = 8) is copied into the middle of a 1D texture of 32 grey texels (texels 8..23, top strip), and the picture's 4x4 block at (10, 10) into layer 2 of the 4x4x4 volume (slices r = 0.6 drawn on the right, NEAREST, next to the untouched layer 1 at r = 0.35)."""
    setup_window(gl, 96, 64, BACKGROUND)
    _draw_copy_source(gl)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    grey = np.full((32, 4), 128, np.uint8)
    gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, grey)
    gl.glCopyTexSubImage1D(gl.GL_TEXTURE_1D, 0, 8, 8, 10, 16)
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_NEAREST, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    quad(gl, 34.0, 50.0, 94.0, 62.0)
    gl.glDisable(gl.GL_TEXTURE_1D)
    _texture_3d(gl, 2)
    gl.glCopyTexSubImage3D(gl.GL_TEXTURE_3D, 0, 0, 0, 2, 10, 10, 4, 4)
    set_params(gl, gl.GL_TEXTURE_3D, gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_CLAMP_TO_EDGE)
    for x0, r in ((34.0, 0.35), (66.0, 0.6)):
        gl.glBegin(gl.GL_QUADS)
        for x, y, s, t in ((x0, 4.0, 0, 0), (x0 + 28, 4.0, 1, 0), (x0 + 28, 44.0, 1, 1), (x0, 44.0, 0, 1)):
            gl.glTexCoord3f(float(s), float(t), r)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_3D)


@scene(feature=FEATURE, width=64, height=32)
def tex_too_large_and_proxy(gl, glu, glut):
    """Sizes past the limit: GL_MAX_TEXTURE_SIZE and GL_MAX_3D_TEXTURE_SIZE are queried; a glTexImage2D one texel wider than the limit (no data) is GL_INVALID_VALUE and leaves the checker in place (drawn on the left before, on the right after); GL_PROXY_TEXTURE_2D at the limit plus one reports width 0, at 64x64 reports 64, and a proxy query changes nothing drawn."""
    setup_window(gl, 64, 32, BACKGROUND)
    texture_2d(gl, 1, checker_image(16), gl.GL_NEAREST, gl.GL_NEAREST, env=gl.GL_REPLACE)
    quad(gl, 2.0, 2.0, 30.0, 30.0)
    gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE)
    gl.glGetIntegerv(gl.GL_MAX_3D_TEXTURE_SIZE)
    limit = 16384      # llvmpipe's GL_MAX_TEXTURE_SIZE (queried above, so a change shows)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, limit + 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    gl.glGetError()
    for width in (limit + 1, 64):
        gl.glTexImage2D(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_RGBA, width, 64 if width == 64 else 1, 0,
                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
        gl.glGetTexLevelParameteriv(gl.GL_PROXY_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
        gl.glGetError()
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    quad(gl, 34.0, 2.0, 62.0, 30.0)
