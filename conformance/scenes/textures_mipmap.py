"""Mipmaps: the four mipmap filters, MIN_LOD / MAX_LOD, BASE_LEVEL / MAX_LEVEL, the object's and
the unit's LOD bias, completeness, gluBuild2DMipmaps and GL_GENERATE_MIPMAP.

Most scenes look at a floor receding to the horizon (96x64, glFrustum near 1, far 200; the floor at
y = -1 from distance 1 to 150, 8 texture repeats across it and 20 deep), so the level of detail
grows from below 0 at the bottom row to past the last level near the horizon. The explicit
levels are of distinct colours (level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6
magenta), each a two-shade checker of four squares across, so a wrong level shows as a wrong
band of colour and a wrong filter as hard or soft band edges.
"""
from __future__ import annotations

import numpy as np

from . import scene
from .common import load_frustum, load_ortho
from .textures import BACKGROUND, checker_image, colour_grid, set_params

FEATURE = "mipmaps"
W, H = 96, 64
LEVEL_COLOURS = np.array([(255, 40, 40), (255, 150, 0), (240, 230, 0), (40, 200, 40),
                          (0, 220, 230), (40, 60, 255), (230, 40, 230)], dtype=np.uint8)
MIPMAP_FILTERS = ("GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
                  "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")


def level_image(level: int, base_size: int = 64) -> np.ndarray:
    """Mipmap level `level` of a base_size square: LEVEL_COLOURS[level] in a checker of 4x4
    squares with the same colour at 60% (a single colour from the 2x2 level on)."""
    size = max(base_size >> level, 1)
    colour = LEVEL_COLOURS[level % len(LEVEL_COLOURS)].astype(np.float32)
    i, j = np.mgrid[0:size, 0:size]
    cell = max(size // 4, 1)
    dark = (((i // cell) + (j // cell)) % 2 == 1) & (size >= 4)
    image = np.empty((size, size, 4), np.uint8)
    image[..., :3] = np.where(dark[..., None], colour * 0.6, colour).round().astype(np.uint8)
    image[..., 3] = 255
    return image


def upload_levels(gl, name, base_size=64, levels=None, min_filter=None):
    """Object `name` on GL_TEXTURE_2D with levels 0.. of level_image (all of them down to 1x1
    unless `levels` says how many), REPEAT, mag LINEAR, GL_REPLACE, GL_TEXTURE_2D enabled."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    count = base_size.bit_length() if levels is None else levels
    for level in range(count):
        image = level_image(level, base_size)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, image.shape[1], image.shape[0], 0,
                        gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    set_params(gl, gl.GL_TEXTURE_2D, min_filter, gl.GL_LINEAR, gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)


def horizon_view(gl, x=0, width=W):
    """Clear, then the viewport (x, 0, width, H) with a frustum of matching aspect looking at
    the horizon: near 1, far 200."""
    gl.glViewport(0, 0, W, H)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    strip_view(gl, x, width)


def strip_view(gl, x, width):
    """The viewport (x, 0, width, H), a frustum of its aspect (height 0.4 at distance 1)."""
    gl.glViewport(x, 0, width, H)
    half = 0.4 * width / H
    load_frustum(gl, -half, half, -0.4, 0.4, 1.0, 200.0)


def floor(gl, repeats_s=8.0, repeats_t=20.0, half_width=40.0, far=150.0, near=1.0):
    """The floor at y = -1 from distance `near` (negative: behind the eye) to `far`, 2 *
    half_width wide, texture coordinates 0..repeats_s across and 0..repeats_t deep."""
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, z in ((0.0, 0.0, -half_width, -near), (repeats_s, 0.0, half_width, -near),
                       (repeats_s, repeats_t, half_width, -far), (0.0, repeats_t, -half_width, -far)):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, -1.0, z)
    gl.glEnd()


def _filter_scene(gl, filter_name):
    horizon_view(gl)
    upload_levels(gl, 1, min_filter=getattr(gl, filter_name))
    floor(gl)


@scene(feature=FEATURE, width=W, height=H)
def mip_nearest_mipmap_nearest(gl, glu, glut):
    """GL_NEAREST_MIPMAP_NEAREST on the receding floor (64x64 base, seven levels of distinct colours, LINEAR magnification near the eye): hard-edged bands of one level each (red, orange, yellow, green, ...) towards the horizon, each band's checker sampled without filtering."""
    _filter_scene(gl, "GL_NEAREST_MIPMAP_NEAREST")


@scene(feature=FEATURE, width=W, height=H)
def mip_linear_mipmap_nearest(gl, glu, glut):
    """GL_LINEAR_MIPMAP_NEAREST on the receding floor: the same hard-edged level bands as NEAREST_MIPMAP_NEAREST, each filtered bilinearly within its level (soft checker edges)."""
    _filter_scene(gl, "GL_LINEAR_MIPMAP_NEAREST")


@scene(feature=FEATURE, width=W, height=H)
def mip_nearest_mipmap_linear(gl, glu, glut):
    """GL_NEAREST_MIPMAP_LINEAR on the receding floor: nearest texels of the two nearest levels blended by the fractional level of detail, so the level colours fade into each other (red to orange to yellow ...) while the checker stays hard-edged."""
    _filter_scene(gl, "GL_NEAREST_MIPMAP_LINEAR")


@scene(feature=FEATURE, width=W, height=H)
def mip_linear_mipmap_linear(gl, glu, glut):
    """GL_LINEAR_MIPMAP_LINEAR (trilinear) on the receding floor: bilinear samples of the two nearest levels blended, smooth in both the checker and the level colours."""
    _filter_scene(gl, "GL_LINEAR_MIPMAP_LINEAR")


@scene(feature=FEATURE, width=W, height=H)
def mip_floor_without_mipmaps(gl, glu, glut):
    """The floor with the mipmapped texture but MIN_FILTER NEAREST (left) and LINEAR (right): only level 0 (red) is used at every distance, aliasing towards the horizon; the other levels are present but ignored."""
    horizon_view(gl, 0, W // 2)
    upload_levels(gl, 1, min_filter=gl.GL_NEAREST)
    floor(gl)
    strip_view(gl, W // 2, W // 2)
    set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR)
    floor(gl)
    gl.glViewport(0, 0, W, H)


def _strips(gl, settings, min_filter="GL_LINEAR_MIPMAP_LINEAR", pname_call=None):
    """The floor in len(settings) side-by-side viewports, each after its glTexParameterf settings
    (pname -> value) on object 1."""
    horizon_view(gl, 0, W // len(settings))
    upload_levels(gl, 1, min_filter=getattr(gl, min_filter))
    width = W // len(settings)
    for k, setting in enumerate(settings):
        strip_view(gl, k * width, width)
        for pname, value in setting.items():
            (pname_call or gl.glTexParameterf)(gl.GL_TEXTURE_2D, getattr(gl, pname), value)
        floor(gl)
    gl.glViewport(0, 0, W, H)


@scene(feature=FEATURE, width=W, height=H)
def mip_min_max_lod(gl, glu, glut):
    """GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD (LINEAR_MIPMAP_LINEAR) in four strips: MIN_LOD 2 (no red or orange: yellow even at the bottom), MAX_LOD 1.5 (the horizon stops between orange and yellow), MIN_LOD = MAX_LOD = 3 (all green), MIN_LOD -4 and MAX_LOD 0.5 (red blending a little orange at most)."""
    _strips(gl, [{"GL_TEXTURE_MIN_LOD": 2.0, "GL_TEXTURE_MAX_LOD": 1000.0},
                 {"GL_TEXTURE_MIN_LOD": -1000.0, "GL_TEXTURE_MAX_LOD": 1.5},
                 {"GL_TEXTURE_MIN_LOD": 3.0, "GL_TEXTURE_MAX_LOD": 3.0},
                 {"GL_TEXTURE_MIN_LOD": -4.0, "GL_TEXTURE_MAX_LOD": 0.5}])


@scene(feature=FEATURE, width=W, height=H)
def mip_base_max_level(gl, glu, glut):
    """GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL (NEAREST_MIPMAP_LINEAR) in four strips: BASE_LEVEL 2 (yellow is the finest level, also under magnification at the bottom), MAX_LEVEL 2 (the horizon stays yellow), BASE = MAX = 4 (cyan only), BASE 1 and MAX 3 (orange to green). The levels are queried after the last strip."""
    _strips(gl, [{"GL_TEXTURE_BASE_LEVEL": 2, "GL_TEXTURE_MAX_LEVEL": 1000},
                 {"GL_TEXTURE_BASE_LEVEL": 0, "GL_TEXTURE_MAX_LEVEL": 2},
                 {"GL_TEXTURE_BASE_LEVEL": 4, "GL_TEXTURE_MAX_LEVEL": 4},
                 {"GL_TEXTURE_BASE_LEVEL": 1, "GL_TEXTURE_MAX_LEVEL": 3}],
            min_filter="GL_NEAREST_MIPMAP_LINEAR", pname_call=lambda t, p, v: gl.glTexParameteri(t, p, v))
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL)


@scene(feature=FEATURE, width=W, height=H)
def mip_lod_bias_object(gl, glu, glut):
    """The texture object's GL_TEXTURE_LOD_BIAS (glTexParameterf, LINEAR_MIPMAP_LINEAR) in four strips: -1.5 (sharper: red reaches further), 0, 1 (one level coarser everywhere: orange at the bottom) and 2.5 (yellow-green)."""
    _strips(gl, [{"GL_TEXTURE_LOD_BIAS": b} for b in (-1.5, 0.0, 1.0, 2.5)])


@scene(feature=FEATURE, width=W, height=H)
def mip_lod_bias_unit(gl, glu, glut):
    """The texture unit's GL_TEXTURE_LOD_BIAS (glTexEnvf(GL_TEXTURE_FILTER_CONTROL, ...), LINEAR_MIPMAP_NEAREST) in four strips: 1, -1, 2 with the object's bias -2 (they add up to 0: like no bias), and 0.5; the unit bias is queried."""
    horizon_view(gl, 0, W // 4)
    upload_levels(gl, 1, min_filter=gl.GL_LINEAR_MIPMAP_NEAREST)
    for k, (unit_bias, object_bias) in enumerate(((1.0, 0.0), (-1.0, 0.0), (2.0, -2.0), (0.5, 0.0))):
        strip_view(gl, k * (W // 4), W // 4)
        gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, unit_bias)
        gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_LOD_BIAS, object_bias)
        floor(gl)
    gl.glGetTexEnvfv(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS)
    gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 0.0)
    gl.glViewport(0, 0, W, H)


@scene(feature=FEATURE, width=W, height=H)
def mip_incomplete(gl, glu, glut):
    """Mipmap completeness (the vertex colour is orange, GL_MODULATE): left, a mipmap filter with only level 0 given (incomplete: texturing is off for the unit, the floor is plain orange); middle, all levels but level 2 given the wrong size (8x8 instead of 16x16: incomplete, orange); right, the same texture with MAX_LEVEL 1 (levels 0 and 1 are consistent: complete, red and orange levels)."""
    horizon_view(gl, 0, W // 3)
    gl.glColor3f(1.0, 0.6, 0.2)
    upload_levels(gl, 1, levels=1, min_filter=gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    floor(gl)
    upload_levels(gl, 2, min_filter=gl.GL_LINEAR_MIPMAP_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 2, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    level_image(3))
    for k in (1, 2):
        strip_view(gl, k * (W // 3), W // 3)
        if k == 2:
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LEVEL, 1)
        floor(gl)
    gl.glViewport(0, 0, W, H)


@scene(feature=FEATURE, width=W, height=H)
def mip_glu_build2d(gl, glu, glut):
    """gluBuild2DMipmaps of a 48x40 colour-grid image (not a power of two: libGLU scales it to 64x32 with its box filter, then halves it down to 1x1), LINEAR_MIPMAP_LINEAR on the floor (left) and a facing quad minified to 12x12 pixels (right, where the averaged colours show); gluBuild2DMipmaps' result (0) is an output."""
    horizon_view(gl, 0, 64)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    image = np.repeat(np.repeat(colour_grid(6, 5), 8, axis=0), 8, axis=1)
    glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, 48, 40, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    floor(gl, 4.0, 10.0)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)
    gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_HEIGHT)
    gl.glViewport(64, 0, 32, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 32.0, 0.0, 64.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for y, size in ((4.0, 12.0), (24.0, 6.0), (40.0, 20.0)):
        gl.glBegin(gl.GL_QUADS)
        for s, t, dx, dy in ((0, 0, 0, 0), (1, 0, 1, 0), (1, 1, 1, 1), (0, 1, 0, 1)):
            gl.glTexCoord2f(float(s), float(t))
            gl.glVertex2f(6.0 + dx * size, y + dy * size)
        gl.glEnd()
    gl.glViewport(0, 0, W, H)


@scene(feature=FEATURE, width=W, height=H)
def mip_generate_mipmap(gl, glu, glut):
    """GL_GENERATE_MIPMAP: with the parameter on, uploading level 0 (the 64x64 checker, left; a 32x32 colour grid, right) makes Mesa build every level from it, and a later glTexSubImage2D of level 0 (a red square at the checker's corner) rebuilds them; both floors LINEAR_MIPMAP_LINEAR: the checker fades to grey towards the horizon as the levels average it."""
    horizon_view(gl, 0, W // 2)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    for k, image in enumerate((checker_image(64), np.repeat(np.repeat(colour_grid(4, 4), 8, 0), 8, 1))):
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, image.shape[1], image.shape[0], 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, image)
        if k == 0:
            red = np.zeros((16, 16, 4), np.uint8)
            red[..., 0] = red[..., 3] = 255
            gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 16, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, red)
        strip_view(gl, k * (W // 2), W // 2)
        floor(gl, 4.0, 10.0)
    gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP)
    gl.glViewport(0, 0, W, H)


@scene(feature=FEATURE, width=W, height=H)
def mip_levels_replaced(gl, glu, glut):
    """Mipmap levels replaced after use (NEAREST_MIPMAP_NEAREST): the floor drawn in the left strip, then level 1 re-uploaded as white and level 3 changed with glTexSubImage2D to black, and the floor drawn again in the right strip: the orange and green bands turn white and black there, the left strip keeps the old levels."""
    horizon_view(gl, 0, W // 2)
    upload_levels(gl, 1, min_filter=gl.GL_NEAREST_MIPMAP_NEAREST)
    floor(gl)
    white = np.full((32, 32, 4), 255, np.uint8)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 1, gl.GL_RGBA, 32, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, white)
    black = bytes([0, 0, 0, 255] * 64)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 3, 0, 0, 8, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, black)
    strip_view(gl, W // 2, W // 2)
    floor(gl)
    gl.glViewport(0, 0, W, H)


# ---------------------------------------------------------------------------------------------
# the bench (conformance/bench.py)

BENCH_W, BENCH_H = 640, 480


def bench_trilinear_floor(gl, glu, glut):
    """The bench's full-screen floor: 640x480, looking 40 degrees down at a floor (y = -1,
    from behind the eye to distance 500) that fills the whole view, a 256x256 texture with all nine levels of
    distinct colours given explicitly, LINEAR_MIPMAP_LINEAR, GL_REPLACE."""
    gl.glViewport(0, 0, BENCH_W, BENCH_H)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    load_frustum(gl, -0.5, 0.5, -0.375, 0.375, 0.5, 400.0)
    gl.glRotatef(40.0, 1.0, 0.0, 0.0)
    upload_levels(gl, 1, base_size=256, min_filter=gl.GL_LINEAR_MIPMAP_LINEAR)
    floor(gl, 160.0, 100.0, half_width=400.0, far=500.0, near=-10.0)


@scene(feature=FEATURE, width=96, height=64)
def mip_ramp_every_filter(gl, glu, glut):
    """The 4-texel ramp of MESA_RULES (0, 80, 160, 240) with explicit levels 2x1 (40, 200) and 1x1 (120, grey), under each of the six minification filters (rows, bottom to top: NEAREST, LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR), drawn with 1.5, 2 and 4 texels to a pixel (REPEAT, 9, 12 and 24 copies over a 24-pixel strip, left to right, a quarter pixel off the texel grid): the level of detail 0.58, 1 and 2 blends or picks levels 0 and 1, 1, and 2."""
    gl.glViewport(0, 0, 96, 64)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    load_ortho(gl, 0.0, 96.0, 0.0, 64.0, -1.0, 1.0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    for level, values in enumerate(((0, 80, 160, 240), (40, 200), (120,))):
        texels = np.array([[[v, v, v, 255] for v in values]], dtype=np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, len(values), 1, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, texels)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    filters = ("GL_NEAREST", "GL_LINEAR") + MIPMAP_FILTERS
    for row, name in enumerate(filters):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, getattr(gl, name))
        for column, copies in enumerate((9.0, 12.0, 24.0)):
            x0, y0 = 4.25 + 31.0 * column, 2.0 + 10.5 * row
            gl.glBegin(gl.GL_QUADS)
            for s, t, x, y in ((0.0, 0.0, x0, y0), (copies, 0.0, x0 + 24, y0), (copies, 1.0, x0 + 24, y0 + 8),
                               (0.0, 1.0, x0, y0 + 8)):
                gl.glTexCoord2f(s, t)
                gl.glVertex2f(x, y)
            gl.glEnd()


@scene(feature=FEATURE, width=96, height=64)
def mip_glu_build_1d_3d(gl, glu, glut):
    """gluBuild1DMipmaps of a 24-texel colour strip (scaled to 32, then halved to 1) on bars minified to 32, 12 and 5 pixels (left, LINEAR_MIPMAP_NEAREST: each bar averages more), and gluBuild3DMipmaps of a 4x4x4 volume (red along s, green along t, blue along r; levels 2x2x2 and 1x1x1) drawn as slices at r = 0.5 on quads of 16, 4 and 2 pixels (right, NEAREST_MIPMAP_NEAREST). Their results (0) are outputs."""
    from .textures import _texture_3d
    gl.glViewport(0, 0, 96, 64)
    gl.glClearColor(*BACKGROUND)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    load_ortho(gl, 0.0, 96.0, 0.0, 64.0, -1.0, 1.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBindTexture(gl.GL_TEXTURE_1D, 1)
    strip = np.repeat(colour_grid(6, 1), 4, axis=1)[0]
    glu.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGBA, 24, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, strip)
    set_params(gl, gl.GL_TEXTURE_1D, gl.GL_LINEAR_MIPMAP_NEAREST, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_1D)
    for k, width in enumerate((32.0, 12.0, 5.0)):
        gl.glBegin(gl.GL_QUADS)
        for s, x, y in ((0.0, 4.0, 4.0 + 20 * k), (1.0, 4.0 + width, 4.0 + 20 * k),
                        (1.0, 4.0 + width, 18.0 + 20 * k), (0.0, 4.0, 18.0 + 20 * k)):
            gl.glTexCoord1f(s)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_1D)
    r, t, s = np.meshgrid(*(np.linspace(0, 255, 4).round(),) * 3, indexing="ij")
    volume = np.stack([s, t, r, np.full_like(s, 255)], axis=-1).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_3D, 2)
    glu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, volume)
    set_params(gl, gl.GL_TEXTURE_3D, gl.GL_NEAREST_MIPMAP_NEAREST, gl.GL_NEAREST, gl.GL_CLAMP_TO_EDGE)
    gl.glEnable(gl.GL_TEXTURE_3D)
    for k, size in enumerate((16.0, 4.0, 2.0)):
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord3f(float(s), float(t), 0.5)
            gl.glVertex2f(50.0 + 20 * k + s * size, 24.0 + t * size)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_3D)
