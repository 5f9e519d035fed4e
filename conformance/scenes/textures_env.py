"""Texture environments: MODULATE, DECAL, REPLACE, BLEND and ADD with every base format, and
GL_COMBINE: each RGB and alpha function, the sources, the operands, the scales and DOT3.

Every cell is a quad whose vertex colour runs from orange (left) to blue (right) with alpha 1 at
the bottom and 0.25 at the top, textured with gradient_image (red across, green and alpha up), so
each input of an environment varies across the cell. The framebuffer's alpha is compared too.
"""
from __future__ import annotations

from . import scene
from .common import setup_window
from .textures import BACKGROUND, BASE_FORMATS, gradient_image, grid_cells, set_params

FEATURE = "texture_env"
ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD")
ENV_COLOUR = (0.2, 0.5, 1.0, 0.6)
LEFT, RIGHT = (1.0, 0.55, 0.1), (0.1, 0.3, 1.0)


def env_quad(gl, x0, y0, x1, y1):
    """The cell's quad: orange to blue left to right, alpha 1 to 0.25 bottom to top, texture
    coordinates 0..1."""
    for_corner = ((x0, y0, 0, 0, LEFT, 1.0), (x1, y0, 1, 0, RIGHT, 1.0), (x1, y1, 1, 1, RIGHT, 0.25),
                  (x0, y1, 0, 1, LEFT, 0.25))
    gl.glBegin(gl.GL_QUADS)
    for x, y, s, t, colour, alpha in for_corner:
        gl.glColor4f(*colour, alpha)
        gl.glTexCoord2f(float(s), float(t))
        gl.glVertex2f(x, y)
    gl.glEnd()


def format_textures(gl):
    """Objects 1.. with gradient_image (16x16) stored in each of BASE_FORMATS, NEAREST."""
    image = gradient_image(16, 16)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for k, fmt in enumerate(BASE_FORMATS):
        gl.glBindTexture(gl.GL_TEXTURE_2D, k + 1)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), 16, 16, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, image)
        set_params(gl, gl.GL_TEXTURE_2D, gl.GL_NEAREST, gl.GL_NEAREST, gl.GL_CLAMP_TO_EDGE)
    gl.glEnable(gl.GL_TEXTURE_2D)


@scene(feature=FEATURE, width=96, height=80)
def env_modes_by_format(gl, glu, glut):
    """Every environment mode with every base format: columns ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA (left to right), rows MODULATE, DECAL, REPLACE, BLEND (environment colour light blue, alpha 0.6), ADD (bottom to top), over the orange-to-blue, alpha 1-to-0.25 quads; OpenGL's tables decide which of the texture's and fragment's colour and alpha each combination takes (DECAL is defined only for RGB and RGBA; for the other formats Mesa's result is what is compared)."""
    setup_window(gl, 96, 80, BACKGROUND)
    format_textures(gl)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(ENV_COLOUR))
    for k, cell in enumerate(grid_cells(96, 80, 6, 5)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, k % 6 + 1)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, ENV_MODES[k // 6]))
        env_quad(gl, *cell)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)


def combine(gl, rgb=None, alpha=None, sources_rgb=(), operands_rgb=(), sources_alpha=(),
            operands_alpha=(), rgb_scale=None, alpha_scale=None):
    """GL_COMBINE with the functions, per-argument sources and operands and scales given."""
    env = gl.GL_TEXTURE_ENV
    gl.glTexEnvi(env, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    if rgb is not None:
        gl.glTexEnvi(env, gl.GL_COMBINE_RGB, rgb)
    if alpha is not None:
        gl.glTexEnvi(env, gl.GL_COMBINE_ALPHA, alpha)
    for names, values in (((gl.GL_SOURCE0_RGB, gl.GL_SOURCE1_RGB, gl.GL_SOURCE2_RGB), sources_rgb),
                          ((gl.GL_OPERAND0_RGB, gl.GL_OPERAND1_RGB, gl.GL_OPERAND2_RGB), operands_rgb),
                          ((gl.GL_SOURCE0_ALPHA, gl.GL_SOURCE1_ALPHA, gl.GL_SOURCE2_ALPHA), sources_alpha),
                          ((gl.GL_OPERAND0_ALPHA, gl.GL_OPERAND1_ALPHA, gl.GL_OPERAND2_ALPHA),
                           operands_alpha)):
        for pname, value in zip(names, values):
            gl.glTexEnvi(env, pname, value)
    if rgb_scale is not None:
        gl.glTexEnvf(env, gl.GL_RGB_SCALE, rgb_scale)
    if alpha_scale is not None:
        gl.glTexEnvf(env, gl.GL_ALPHA_SCALE, alpha_scale)


def reset_combine(gl):
    """The COMBINE state back to its defaults (sources texture, previous, constant; operands
    colour / alpha; scales 1)."""
    combine(gl, gl.GL_MODULATE, gl.GL_MODULATE,
            (gl.GL_TEXTURE, gl.GL_PREVIOUS, gl.GL_CONSTANT),
            (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, gl.GL_SRC_ALPHA),
            (gl.GL_TEXTURE, gl.GL_PREVIOUS, gl.GL_CONSTANT),
            (gl.GL_SRC_ALPHA, gl.GL_SRC_ALPHA, gl.GL_SRC_ALPHA), 1.0, 1.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)


COMBINE_RGB = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
               "GL_SUBTRACT", "GL_DOT3_RGB", "GL_DOT3_RGBA")
COMBINE_ALPHA = ("GL_REPLACE", "GL_MODULATE", "GL_ADD", "GL_ADD_SIGNED", "GL_INTERPOLATE",
                 "GL_SUBTRACT")


@scene(feature=FEATURE, width=128, height=64)
def env_combine_functions(gl, glu, glut):
    """GL_COMBINE's functions with arguments texture (RGBA gradient), primary colour and constant (light blue, alpha 0.6): bottom row the eight COMBINE_RGB functions REPLACE, MODULATE, ADD, ADD_SIGNED, INTERPOLATE (by the constant's alpha), SUBTRACT, DOT3_RGB, DOT3_RGBA (which also replaces alpha by the dot product), alpha MODULATE; top row the six COMBINE_ALPHA functions (RGB MODULATE) with the alpha as the colour's weight over a background of stripes (blending SRC_ALPHA)."""
    setup_window(gl, 128, 64, BACKGROUND)
    for k in range(8):
        gl.glColor3f(*((0.9, 0.9, 0.9) if k % 2 else (0.1, 0.1, 0.1)))
        gl.glRecti(0, 32 + 4 * k, 128, 34 + 4 * k)
    format_textures(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 6)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(ENV_COLOUR))
    sources = (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR, gl.GL_CONSTANT)
    cells = grid_cells(128, 64, 8, 2)
    for k, name in enumerate(COMBINE_RGB):
        combine(gl, getattr(gl, name), gl.GL_MODULATE, sources, sources_alpha=sources)
        env_quad(gl, *cells[k])
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    for k, name in enumerate(COMBINE_ALPHA):
        combine(gl, gl.GL_MODULATE, getattr(gl, name), sources, sources_alpha=sources)
        env_quad(gl, *cells[8 + k])
    gl.glDisable(gl.GL_BLEND)
    gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA)
    reset_combine(gl)


OPERANDS_RGB = ("GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA")


@scene(feature=FEATURE, width=128, height=64)
def env_combine_operands(gl, glu, glut):
    """COMBINE operands. Bottom two rows, sixteen cells in reading order: COMBINE_RGB MODULATE of the texture (its operand cycling SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA from cell to cell) and the primary colour (its operand the same four, changing every four cells), alpha REPLACE by the texture's. Top two rows, pairs of cells: INTERPOLATE of the primary and constant colours by the texture under each RGB operand, with the texture's alpha as SRC_ALPHA (first four pairs) or ONE_MINUS_SRC_ALPHA (last four); then REPLACE of the texture's colour under that operand, with alpha ADD of the texture's alpha (same operand) and one minus the primary alpha."""
    setup_window(gl, 128, 64, BACKGROUND)
    format_textures(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 6)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(ENV_COLOUR))
    cells = grid_cells(128, 64, 8, 4)
    sources = (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR, gl.GL_CONSTANT)
    for k in range(16):
        op0, op1 = getattr(gl, OPERANDS_RGB[k % 4]), getattr(gl, OPERANDS_RGB[k // 4])
        combine(gl, gl.GL_MODULATE, gl.GL_REPLACE, sources, (op0, op1), sources, (gl.GL_SRC_ALPHA,))
        env_quad(gl, *cells[k])
    for k in range(8):
        alpha_op = (gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)[k // 4]
        combine(gl, gl.GL_INTERPOLATE, gl.GL_REPLACE, (gl.GL_PRIMARY_COLOR, gl.GL_CONSTANT, gl.GL_TEXTURE),
                (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, getattr(gl, OPERANDS_RGB[k % 4])),
                (gl.GL_TEXTURE,), (alpha_op,))
        env_quad(gl, *cells[16 + 2 * k])
        combine(gl, gl.GL_REPLACE, gl.GL_ADD, (gl.GL_TEXTURE,), (getattr(gl, OPERANDS_RGB[k % 4]),),
                (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR), (alpha_op, gl.GL_ONE_MINUS_SRC_ALPHA))
        env_quad(gl, *cells[17 + 2 * k])
    reset_combine(gl)


@scene(feature=FEATURE, width=96, height=64)
def env_combine_sources_scales(gl, glu, glut):
    """COMBINE sources and scales: bottom row REPLACE of each source (texture, constant, primary colour, previous, which on unit 0 is the primary colour) with RGB_SCALE 1 and ALPHA_SCALE 1, then ADD of texture and primary colour under RGB_SCALE 2 and 4 (saturating at 1); top row MODULATE under ALPHA_SCALE 2 and 4 and RGB_SCALE 2 with ALPHA_SCALE 4 together, and SUBTRACT with RGB_SCALE 4 (negative differences clamp to 0 before scaling). The scales are queried."""
    setup_window(gl, 96, 64, BACKGROUND)
    format_textures(gl)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 6)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, list(ENV_COLOUR))
    cells = grid_cells(96, 64, 6, 2)
    for k, source in enumerate((gl.GL_TEXTURE, gl.GL_CONSTANT, gl.GL_PRIMARY_COLOR, gl.GL_PREVIOUS)):
        combine(gl, gl.GL_REPLACE, gl.GL_REPLACE, (source,), (gl.GL_SRC_COLOR,), (source,),
                (gl.GL_SRC_ALPHA,), 1.0, 1.0)
        env_quad(gl, *cells[k])
    both = (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR)
    settings = ((gl.GL_ADD, 2.0, 1.0), (gl.GL_ADD, 4.0, 1.0), (gl.GL_MODULATE, 1.0, 2.0),
                (gl.GL_MODULATE, 1.0, 4.0), (gl.GL_MODULATE, 2.0, 4.0), (gl.GL_SUBTRACT, 4.0, 1.0))
    for k, (function, rgb_scale, alpha_scale) in enumerate(settings):
        combine(gl, function, gl.GL_MODULATE, both, (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR), both,
                (gl.GL_SRC_ALPHA, gl.GL_SRC_ALPHA), rgb_scale, alpha_scale)
        env_quad(gl, *cells[4 + k])
    gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE)
    gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE)
    reset_combine(gl)


@scene(feature=FEATURE, width=96, height=64)
def env_combine_dot3_bump(gl, glu, glut):
    """DOT3 bump mapping: a normal-map texture (bumps of a sine pattern, normals packed as 0.5 + n/2) dotted with a light direction held in the primary colour (left: light from the upper left, (0.3, 0.7, 0.9) packed) or the constant colour (right: from the right), COMBINE_RGB DOT3_RGB; the quads shade as if embossed."""
    import numpy as np
    setup_window(gl, 96, 64, BACKGROUND)
    y, x = np.mgrid[0:32, 0:32] * (2 * np.pi / 16)
    nx, ny = -0.6 * np.cos(x) * np.sin(y), -0.6 * np.sin(x) * np.cos(y)
    nz = np.sqrt(np.maximum(0.0, 1.0 - nx * nx - ny * ny))
    normals = np.stack([nx, ny, nz, np.ones_like(nz)], axis=-1)
    image = np.clip((normals * 0.5 + 0.5) * 255 + 0.5, 0, 255).astype(np.uint8)
    image[..., 3] = 255
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    set_params(gl, gl.GL_TEXTURE_2D, gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_REPEAT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, [0.85, 0.5, 0.75, 1.0])
    for k, light in enumerate((gl.GL_PRIMARY_COLOR, gl.GL_CONSTANT)):
        combine(gl, gl.GL_DOT3_RGB, gl.GL_REPLACE, (gl.GL_TEXTURE, light),
                (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR), (gl.GL_PRIMARY_COLOR,), (gl.GL_SRC_ALPHA,))
        gl.glColor4f(0.35, 0.85, 0.95, 1.0)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(float(s) * 2, float(t) * 2)
            gl.glVertex2f(2.0 + 48 * k + 44 * s, 4.0 + 56 * t)
        gl.glEnd()
    reset_combine(gl)
