"""What a vertex carries to the rasterizers besides its position: the columns of the `vary`
array (N, K) float32 that pipeline/draw.py builds, the clipper interpolates and the rasterizers
turn into planes (one plane per column, perspective-correct).

The layout depends on the state only through three facts, in this order:
- columns 0-3: the primary colour r, g, b, a (flat-shaded with glShadeModel(GL_FLAT));
- colour sum (state/texture.color_sum): columns 4-6, the secondary colour r, g, b (flat-shaded
  with GL_FLAT, as the primary);
- fog on: one column, the fog coordinate (never flat);
- then 4 columns (s, t, r, q) per texturing unit (state/texture.enabled_units, in unit order),
  the texture coordinates after texgen and the texture matrix (never flat; s/q, t/q, r/q are
  taken per fragment).

Triangles lit per pixel (glShadeModel(GL_PHONG_WIN), pipeline/phong.py) carry instead of the lit
colours: columns 0-3 the vertex colour (colour material's input), 4-6 the eye-space normal, 7-9
the eye-space position (no secondary colour: the separate specular is computed per pixel); then
the fog coordinate and the texture coordinates as above.
"""
from typing import NamedTuple


class Layout(NamedTuple):
    secondary: int      # first column of the secondary colour (4), or -1
    fog: int            # column of the fog coordinate, or -1
    texcoords: int      # first column of the first texturing unit's (s, t, r, q), or -1
    n_units: int        # texturing units
    width: int          # columns in all
    flat_columns: int   # the leading columns a flat-shaded primitive keeps constant (colours)


def layout(has_secondary: bool, has_fog: bool, n_units: int) -> Layout:
    column = 4
    fog = secondary = texcoords = -1
    if has_secondary:
        secondary, column = column, column + 3
    flat_columns = column
    if has_fog:
        fog, column = column, column + 1
    if n_units:
        texcoords, column = column, column + 4 * n_units
    return Layout(secondary, fog, texcoords, n_units, column, flat_columns)
