"""Vertex stage of texturing: each texturing unit's (s, t, r, q) per vertex, after texture
coordinate generation and the unit's texture matrix, as Mesa's fixed-function vertex program
computes them (main/ffvertex_prog.c, build_texture_transform), in float32 with its operations:

- a matrix times a vector is MUL then MAD per column (x*col0, + y*col1, + z*col2, + w*col3), each
  product and each sum rounded: the eye position for EYE_LINEAR, SPHERE_MAP and REFLECTION_MAP,
  and the texture matrix (skipped while it is the identity, as Mesa's _TexMatEnabled does);
- a plane (OBJECT_LINEAR, EYE_LINEAR) is a DP4, summed w first: x*px + (y*py + (z*pz + w*pw));
  a DP3 likewise: x*x' + (y*y' + z*z');
- normalising is v * (1 / sqrt(v.v));
- the normal is lighting's eye-space normal (pipeline/lighting.py: the inverse transpose of the
  modelview, then GL_NORMALIZE or GL_RESCALE_NORMAL);
- SPHERE_MAP: u = the unit eye position, r = u - 2 (n.u) n, m = 1 / sqrt(r.x^2 + r.y^2 +
  (r.z + 1)^2), coordinate = r * (m / 2) + 1/2; REFLECTION_MAP: r; NORMAL_MAP: n. (The compiler
  of the program reassociates r.z + 1, see _Inputs.sphere.)

Coordinates a unit does not generate are its texture coordinates as given (glTexCoord, the
array), missing components (0, 0, 0, 1).
"""
from __future__ import annotations

import numpy as np

from .. import constants as C
from ..state.texture import TEXGEN_COORDS
from .lighting import classify, eye_normals, IDENTITY

F32 = np.float32
_HALF = F32(0.5)
def transform(m: np.ndarray, v: np.ndarray) -> np.ndarray:
    """m @ v for every row v of (N, 4) float32: MUL then MAD per column, each step rounded."""
    m = np.asarray(m, dtype=F32)
    out = v[:, 0:1] * m[:, 0]
    for c in range(1, 4):
        out = v[:, c:c + 1] * m[:, c] + out
    return out


def _dot(a: np.ndarray, b: np.ndarray, n: int) -> np.ndarray:
    """DP3 / DP4 of rows (b may be one vector): the last product first, summed towards x."""
    total = a[:, n - 1] * b[..., n - 1]
    for c in range(n - 2, -1, -1):
        total = a[:, c] * b[..., c] + total
    return total


def _normalized(v: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore"):
        return v[:, :3] * (F32(1.0) / np.sqrt(_dot(v, v, 3)))[:, None]


class _Inputs:
    """What texgen reads, each computed once per draw when first needed."""

    def __init__(self, state, positions, normals):
        self.state, self.positions, self.normals = state, positions, normals
        self._eye = self._eye_hat = self._normal = self._reflection = None

    def eye(self):
        if self._eye is None:
            self._eye = transform(self.state.stacks[C.GL_MODELVIEW].top, self.positions)
        return self._eye

    def eye_hat(self):
        if self._eye_hat is None:
            self._eye_hat = _normalized(self.eye())
        return self._eye_hat

    def normal(self):
        if self._normal is None:
            self._normal = eye_normals(self.state, self.normals, len(self.positions))
        return self._normal

    def reflection(self):
        """u - 2 (n.u) n, as MAD(-(2 n.u), n, u); and the products -(2 n.u) n alone."""
        if self._reflection is None:
            n, u = self.normal(), self.eye_hat()
            twice = _dot(n, u, 3)
            twice = twice + twice
            products = (-twice)[:, None] * n
            self._reflection = (products, products + u)
        return self._reflection

    def sphere(self):
        products, r = self.reflection()
        shifted = r.copy()
        # r.z + 1 as NIR reassociates the constant: (-(2 n.u) n.z + 1) + u.z (measured: bit for
        # bit, where (r.z) + 1 differs in 5% of the vertices by a few ulps)
        shifted[:, 2] = (products[:, 2] + F32(1.0)) + self.eye_hat()[:, 2]
        with np.errstate(divide="ignore"):
            inv_m = (F32(1.0) / np.sqrt(_dot(shifted, shifted, 3))) * _HALF
        return r * inv_m[:, None] + _HALF


def _texgen(unit, coords: np.ndarray, inputs: _Inputs) -> np.ndarray:
    out = np.array(coords, dtype=F32)       # a copy: the given coordinates stay where not generated
    for j, mode in unit.generated():
        plane = None
        if mode == C.GL_OBJECT_LINEAR:
            plane, source = unit.texgen[TEXGEN_COORDS[j]].object_plane, inputs.positions
        elif mode == C.GL_EYE_LINEAR:
            plane, source = unit.texgen[TEXGEN_COORDS[j]].eye_plane, inputs.eye()
        if plane is not None:
            out[:, j] = _dot(source, np.asarray(plane, dtype=F32), 4)
        elif mode == C.GL_SPHERE_MAP:
            out[:, j] = inputs.sphere()[:, j]
        elif mode == C.GL_REFLECTION_MAP:
            out[:, j] = inputs.reflection()[1][:, j]
        elif mode == C.GL_NORMAL_MAP:
            out[:, j] = inputs.normal()[:, j]
    return out


def texture_coordinates(state, units, positions: np.ndarray, normals, given: dict) -> np.ndarray:
    """(N, 4 * len(units)) float32: the texture coordinates of each unit of `units`
    (state/texture.enabled_units) in order. `positions` (N, 4) object coordinates; `normals`
    (N, 3) object-space normals or None for the current normal; `given`: unit index -> (N, 4)
    coordinates per vertex, where a unit's are not the current ones."""
    n = len(positions)
    inputs = _Inputs(state, np.ascontiguousarray(positions, dtype=F32), normals)
    out = np.empty((n, 4 * len(units)), dtype=F32)
    with np.errstate(over="ignore", invalid="ignore"):
        for k, (index, _, _) in enumerate(units):
            unit = state.textures.units[index]
            coords = given.get(index)
            if coords is None:
                coords = np.broadcast_to(np.asarray(unit.current_texcoord, dtype=F32), (n, 4))
            if unit.texgen_enabled:
                coords = _texgen(unit, coords, inputs)
            matrix = unit.matrix_stack.top
            if classify(matrix)[0] != IDENTITY:
                coords = transform(matrix, np.asarray(coords, dtype=F32))
            out[:, 4 * k:4 * k + 4] = coords
    return out
