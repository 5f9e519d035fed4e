"""Per-vertex lighting: the OpenGL 1.x lighting equation, evaluated as Mesa's fixed-function vertex
program evaluates it (main/ffvertex_prog.c, state from main/light.c and program/prog_statevars.c).

For each vertex, with n the normal and, per enabled light i, VP the unit vector to the light:

    colour = emission + global_ambient * ambient
             + sum_i att_i * spot_i * (ambient_i * ambient + max(n.VP, 0) * diffuse_i * diffuse
                                       + [n.VP > 0] * max(n.h, 0)^shininess * specular_i * specular)

alpha = the material's diffuse alpha; every colour is clamped to [0, 1] before rasterization. The
per-light constants are computed in Python as Mesa's C state code computes them; the per-vertex
program runs as one compiled loop per step over the whole batch (`_light_kernel`), every
operation rounded to float32 as llvmpipe evaluates it (checked against Mesa's lit colours in
feedback mode: equal bit for bit, except through llvmpipe's approximate pow). In Mesa's order:

- Normals go through the inverse transpose of the modelview's upper 3x3. The inverse is computed
  as Mesa's m_matrix.c computes it: the matrix is classified (identity, 2D/3D without rotation,
  2D, 3D, perspective, general) and inverted with the method for that class. A singular matrix
  (a zero scale) has no inverse, and Mesa then uses the identity matrix: normals pass through
  untransformed, so nothing turns into NaN.
- Where nothing needs eye coordinates (only directional lights, infinite viewer, single colour,
  and a modelview that only rotates and translates), Mesa lights in object space: the lights are
  brought into object space instead. This path does the same; both give the same colours up to
  float rounding.
- GL_NORMALIZE scales each normal to unit length (n * rsq(n.n)); GL_RESCALE_NORMAL multiplies by
  1/|row 2 of the inverse| (1 for a length-preserving modelview).
- Directional light (w = 0): VP = normalize(position); positional: VP = normalize(P/w - V) for
  the eye-space vertex V, with attenuation 1 / (k0 + k1 d + k2 d^2) when the factors are not
  (1, 0, 0). Spot: (-VP . s)^exponent where -VP . s > cos(cutoff), else 0.
- Half vector: infinite viewer h = normalize(VP + (0, 0, 1)); local viewer
  h = normalize(VP - normalize(V)). With shininess 0 Mesa's program replicates n.VP into the
  exponent slot: the specular factor is [n.VP > 0] without attenuation and (n.VP)^(n.VP) with it.
- Two-sided lighting: the back colour uses the back material and the flipped normal (-n.VP,
  -n.h); draw.py picks the front or back colour per triangle by its window-space facing.
- GL_SEPARATE_SPECULAR_COLOR: the primary (without specular) and secondary (specular) colours are
  clamped separately. While a texture is on (state/texture.color_sum) they are returned apart,
  the secondary in columns 4-6, for the fragment stage to add after texturing; otherwise their
  sum is returned unclamped. Colour interpolation is linear, so
  interpolating the sum equals summing the interpolated colours, and the fragment stage clamps
  the sum when it converts to 8 bits: what Mesa's fragment colour sum does when nothing is textured.

`lighting_model="course"` (softrender.Context) replaces the equation by the course's simplified
one, see `course_colors`.
"""
from __future__ import annotations

import numpy as np
from numba import prange

from .. import constants as C
from ..state.lighting import AMBIENT, DIFFUSE, EMISSION, SHININESS
from ..state.texture import color_sum, texgen_needs_eye
from .jit import kernel
from .parts import part_bounds, part_count

F32 = np.float32
F64 = np.float64
PART_MIN = 1024     # vertices per part at least (a part costs a thread hand-off); smaller
                    # batches are lit in one piece, without the parallel launch

# ---------------------------------------------------------------------------------------------
# the modelview's inverse, as m_matrix.c computes it

_GENERAL, _IDENTITY, _3D_NO_ROT, _PERSPECTIVE, _2D, _2D_NO_ROT, _3D = range(7)
IDENTITY = _IDENTITY        # classify's type of the identity matrix
_F_GENERAL, _F_ROTATION, _F_TRANSLATION, _F_UNIFORM_SCALE = 0x1, 0x2, 0x4, 0x8
_F_GENERAL_SCALE, _F_GENERAL_3D, _F_PERSPECTIVE = 0x10, 0x20, 0x40
_LENGTH_PRESERVING = _F_ROTATION | _F_TRANSLATION
_ANGLE_PRESERVING = _F_ROTATION | _F_TRANSLATION | _F_UNIFORM_SCALE
_GEOMETRY = 0xFF


def _only(flags: int, allowed: int) -> bool:
    """True when the geometry flags hold nothing outside `allowed` (TEST_MAT_FLAGS)."""
    return (flags & _GEOMETRY & ~allowed) == 0


def _zero(i):
    return 1 << i


def _one(i):
    return 1 << (i + 16)


_NO_TRX = _zero(12) | _zero(13) | _zero(14)
_NO_2D_SCALE = _one(0) | _one(5)
_MASK_IDENTITY = (_one(0) | _zero(4) | _zero(8) | _zero(12) | _zero(1) | _one(5) | _zero(9) | _zero(13)
                  | _zero(2) | _zero(6) | _one(10) | _zero(14) | _zero(3) | _zero(7) | _zero(11) | _one(15))
_MASK_2D_NO_ROT = (_zero(4) | _zero(8) | _zero(1) | _zero(9) | _zero(2) | _zero(6) | _one(10) | _zero(14)
                   | _zero(3) | _zero(7) | _zero(11) | _one(15))
_MASK_2D = _zero(8) | _zero(9) | _zero(2) | _zero(6) | _one(10) | _zero(14) | _zero(3) | _zero(7) | _zero(11) | _one(15)
_MASK_3D_NO_ROT = (_zero(4) | _zero(8) | _zero(1) | _zero(9) | _zero(2) | _zero(6) | _zero(3) | _zero(7)
                   | _zero(11) | _one(15))
_MASK_3D = _zero(3) | _zero(7) | _zero(11) | _one(15)
_MASK_PERSPECTIVE = _zero(4) | _zero(12) | _zero(1) | _zero(13) | _zero(2) | _zero(6) | _zero(3) | _zero(7) | _zero(15)
_EPS2 = F32(1e-6) * F32(1e-6)


def classify(m: np.ndarray) -> tuple[int, int]:
    """Mesa's matrix type and geometry flags of `m` (4x4, v' = m @ v), judged from its values.

    (Mesa also carries flags from the calls that built a matrix; judging from the values gives
    the same class for the matrices glTranslate/glRotate/glScale/glLoadMatrix build.)
    """
    a = [F32(v) for v in np.asarray(m, dtype=F32).T.reshape(16)]    # column-major, as Mesa
    mask = 0
    for i in range(16):
        if a[i] == 0.0:
            mask |= 1 << i
    for i in (0, 5, 10, 15):
        if a[i] == 1.0:
            mask |= 1 << (i + 16)
    flags = 0 if (mask & _NO_TRX) == _NO_TRX else _F_TRANSLATION
    if mask == _MASK_IDENTITY:
        return _IDENTITY, flags
    if (mask & _MASK_2D_NO_ROT) == _MASK_2D_NO_ROT:
        if (mask & _NO_2D_SCALE) != _NO_2D_SCALE:
            flags |= _F_GENERAL_SCALE
        return _2D_NO_ROT, flags
    if (mask & _MASK_2D) == _MASK_2D:
        mm = a[0] * a[0] + a[1] * a[1]
        m4m4 = a[4] * a[4] + a[5] * a[5]
        mm4 = a[0] * a[4] + a[1] * a[5]
        if (mm - F32(1)) ** 2 > _EPS2 or (m4m4 - F32(1)) ** 2 > _EPS2:
            flags |= _F_GENERAL_SCALE
        flags |= _F_GENERAL_3D if mm4 * mm4 > _EPS2 else _F_ROTATION
        return _2D, flags
    if (mask & _MASK_3D_NO_ROT) == _MASK_3D_NO_ROT:
        if (a[0] - a[5]) ** 2 < _EPS2 and (a[0] - a[10]) ** 2 < _EPS2:
            if (a[0] - F32(1)) ** 2 > _EPS2:
                flags |= _F_UNIFORM_SCALE
        else:
            flags |= _F_GENERAL_SCALE
        return _3D_NO_ROT, flags
    if (mask & _MASK_3D) == _MASK_3D:
        c1 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
        c2 = a[4] * a[4] + a[5] * a[5] + a[6] * a[6]
        c3 = a[8] * a[8] + a[9] * a[9] + a[10] * a[10]
        d1 = a[0] * a[4] + a[1] * a[5] + a[2] * a[6]
        if (c1 - c2) ** 2 < _EPS2 and (c1 - c3) ** 2 < _EPS2:
            if (c1 - F32(1)) ** 2 > _EPS2:
                flags |= _F_UNIFORM_SCALE
        else:
            flags |= _F_GENERAL_SCALE
        if d1 * d1 < _EPS2:
            cp = (a[1] * a[6] - a[2] * a[5] - a[8], a[2] * a[4] - a[0] * a[6] - a[9],
                  a[0] * a[5] - a[1] * a[4] - a[10])
            flags |= _F_ROTATION if cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2] < _EPS2 else _F_GENERAL_3D
        else:
            flags |= _F_GENERAL_3D
        return _3D, flags
    if (mask & _MASK_PERSPECTIVE) == _MASK_PERSPECTIVE and a[11] == -1.0:
        return _PERSPECTIVE, flags | _F_GENERAL
    return _GENERAL, flags | _F_GENERAL


def _invert_general(m: np.ndarray):
    """Gaussian elimination with partial pivoting, float32 (invert_matrix_general)."""
    rows = [[F32(v) for v in m[r]] + [F32(1.0 if c == r else 0.0) for c in range(4)] for r in range(4)]
    for col in range(4):
        # choose the pivot among the remaining rows, bottom-up as Mesa's swaps do
        for r in range(3, col, -1):
            if abs(rows[r][col]) > abs(rows[r - 1][col]):
                rows[r], rows[r - 1] = rows[r - 1], rows[r]
        if rows[col][col] == 0.0:
            return None
        for r in range(col + 1, 4):
            f = rows[r][col] / rows[col][col]
            for c in range(col + 1, 8):
                if c >= 4 and rows[col][c] == 0.0:
                    continue
                rows[r][c] = rows[r][c] - f * rows[col][c]
    for col in range(3, -1, -1):
        s = F32(1.0) / rows[col][col]
        for c in range(4, 8):
            rows[col][c] = rows[col][c] * s
        for r in range(col):
            f = rows[r][col]
            for c in range(4, 8):
                rows[r][c] = rows[r][c] - rows[col][c] * f
    return np.array([row[4:] for row in rows], dtype=F32)


def _invert_3d_general(m: np.ndarray):
    """Adjugate over determinant of the upper 3x3, then the translation (invert_matrix_3d_general)."""
    a = [[F32(v) for v in row] for row in m]
    terms = (a[0][0] * a[1][1] * a[2][2], a[1][0] * a[2][1] * a[0][2], a[2][0] * a[0][1] * a[1][2],
             -a[2][0] * a[1][1] * a[0][2], -a[1][0] * a[0][1] * a[2][2], -a[0][0] * a[2][1] * a[1][2])
    pos = F32(0.0)
    neg = F32(0.0)
    for t in terms:
        if t >= 0:
            pos = pos + t
        else:
            neg = neg + t
    det = pos + neg
    if abs(det) < F32(1e-25):
        return None
    det = F32(1.0) / det
    out = np.eye(4, dtype=F32)
    out[0, 0] = (a[1][1] * a[2][2] - a[2][1] * a[1][2]) * det
    out[0, 1] = -(a[0][1] * a[2][2] - a[2][1] * a[0][2]) * det
    out[0, 2] = (a[0][1] * a[1][2] - a[1][1] * a[0][2]) * det
    out[1, 0] = -(a[1][0] * a[2][2] - a[2][0] * a[1][2]) * det
    out[1, 1] = (a[0][0] * a[2][2] - a[2][0] * a[0][2]) * det
    out[1, 2] = -(a[0][0] * a[1][2] - a[1][0] * a[0][2]) * det
    out[2, 0] = (a[1][0] * a[2][1] - a[2][0] * a[1][1]) * det
    out[2, 1] = -(a[0][0] * a[2][1] - a[2][0] * a[0][1]) * det
    out[2, 2] = (a[0][0] * a[1][1] - a[1][0] * a[0][1]) * det
    _inverse_translation(out, a)
    return out


def _inverse_translation(out, a):
    for r in range(3):
        out[r, 3] = -(a[0][3] * out[r, 0] + a[1][3] * out[r, 1] + a[2][3] * out[r, 2])


def _invert_3d(m: np.ndarray, flags: int):
    if not _only(flags, _ANGLE_PRESERVING):
        return _invert_3d_general(m)
    a = [[F32(v) for v in row] for row in m]
    out = np.eye(4, dtype=F32)
    if flags & _F_UNIFORM_SCALE:
        scale = a[0][0] * a[0][0] + a[0][1] * a[0][1] + a[0][2] * a[0][2]
        if scale == 0.0:
            return None
        scale = F32(1.0) / scale
        out[:3, :3] = np.array([[scale * a[c][r] for c in range(3)] for r in range(3)], dtype=F32)
    elif flags & _F_ROTATION:
        out[:3, :3] = np.array([[a[c][r] for c in range(3)] for r in range(3)], dtype=F32)
    else:
        out[:3, 3] = (-a[0][3], -a[1][3], -a[2][3])
        return out
    if flags & _F_TRANSLATION:
        _inverse_translation(out, a)
    return out


def _invert_no_rot(m: np.ndarray, flags: int, dims: int):
    a = np.asarray(m, dtype=F32)
    if any(a[i, i] == 0 for i in range(dims)):
        return None
    out = np.eye(4, dtype=F32)
    for i in range(dims):
        out[i, i] = F32(1.0) / a[i, i]
        if flags & _F_TRANSLATION:
            out[i, 3] = -(a[i, 3] * out[i, i])
    return out


def invert(m: np.ndarray) -> tuple[np.ndarray, int, int]:
    """(inverse, type, flags) as Mesa computes them; the identity when `m` is singular."""
    kind, flags = classify(m)
    if kind == _IDENTITY:
        inv = np.eye(4, dtype=F32)
    elif kind == _3D_NO_ROT:
        inv = _invert_no_rot(m, flags, 3)
    elif kind == _2D_NO_ROT:
        inv = _invert_no_rot(m, flags, 2)
    elif kind in (_2D, _3D):
        inv = _invert_3d(m, flags)
    else:
        inv = _invert_general(np.asarray(m, dtype=F32))
    if inv is None:
        inv = np.eye(4, dtype=F32)
    return inv, kind, flags


class ModelviewInfo:
    """What lighting derives from one modelview matrix, cached by the matrix's bytes."""

    __slots__ = ("matrix", "inverse", "length_preserving", "inv_scale")

    def __init__(self, m: np.ndarray):
        self.matrix = np.asarray(m, dtype=F32)
        self.inverse, _, flags = invert(self.matrix)
        self.length_preserving = _only(flags, _LENGTH_PRESERVING)
        # GL_RESCALE_NORMAL's factor: 1 / |third row of the inverse's upper 3x3| (light.c).
        self.inv_scale = F32(1.0)
        if not self.length_preserving:
            r = self.inverse[2, :3]
            f = r[0] * r[0] + r[1] * r[1] + r[2] * r[2]
            if f < F32(1e-12):
                f = F32(1.0)
            self.inv_scale = F32(1.0) / np.sqrt(f, dtype=F32)


_MV_CACHE: dict[bytes, ModelviewInfo] = {}


def modelview_info(m: np.ndarray) -> ModelviewInfo:
    key = np.asarray(m, dtype=F32).tobytes()
    info = _MV_CACHE.get(key)
    if info is None:
        if len(_MV_CACHE) > 256:
            _MV_CACHE.clear()
        info = _MV_CACHE[key] = ModelviewInfo(m)
    return info


# ---------------------------------------------------------------------------------------------
# float32 helpers

def _normalize_cpu(v) -> np.ndarray:
    """NORMALIZE_3FV: v * (1 / sqrtf(v.v)) in float32, unchanged when v.v is 0."""
    v = np.asarray(v, dtype=F32)[:3].copy()
    length = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    if length:
        v = v * (F32(1.0) / np.sqrt(length, dtype=F32))
    return v


def _transform_point(m, p) -> np.ndarray:
    """m @ p in float32 summed left to right, as Mesa's TRANSFORM_POINT (C, no fused ops)."""
    m, p = np.asarray(m, dtype=F32), np.asarray(p, dtype=F32)
    return np.array([m[r, 0] * p[0] + m[r, 1] * p[1] + m[r, 2] * p[2] + m[r, 3] * p[3] for r in range(4)],
                    dtype=F32)


def _dot3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per-vertex 3-component dot product, (N,) float32 (b may be one (3,) vector)."""
    a64 = a.astype(F64)
    return (a64[..., 0] * b[..., 0] + a64[..., 1] * b[..., 1] + a64[..., 2] * b[..., 2]).astype(F32)


def _rsq(x: np.ndarray) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore"):
        return (F32(1.0) / np.sqrt(x, dtype=F32)).astype(F32)


def _normalize(v: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        return (v * _rsq(_dot3(v, v))[:, None]).astype(F32)




def _saturate(x: np.ndarray) -> np.ndarray:
    """Clamp to [0, 1] as llvmpipe clamps vertex colour outputs (a NaN comes out as 1)."""
    return np.clip(np.nan_to_num(x, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0).astype(F32)




def _eye_positions(positions: np.ndarray, m: np.ndarray) -> np.ndarray:
    """modelview @ position for every vertex, (N, 4) float32."""
    p = positions.astype(F64)
    return (p @ m.astype(F64).T).astype(F32)


# ---------------------------------------------------------------------------------------------
# the lighting stage: per-light constants in Python (float32, as Mesa's state code computes
# them), the per-vertex program in one compiled loop

# rows of the per-light constant table
_L_VP, _L_PPLI, _L_SPOT, _L_HALF, _L_K, _L_AMB, _L_DIF, _L_SPE = 0, 3, 6, 9, 12, 15, 18, 21
_L_COS, _L_EXP = 24, 25
_L_WIDTH = 26
# light flags: positional, spot, distance-attenuated
# material sources: -1 constant, -2 per-vertex colour (colour material), k >= 0 per-vertex array k
_SRC_CONST = -1


def light_vertices(state, positions: np.ndarray, colors: np.ndarray, normals: np.ndarray,
                   per_vertex: dict | None = None):
    """Lit vertex colours: (front (N, 4) float32, back (N, 4) float32 or None).

    `positions` (N, 4) object coordinates, `colors` (N, 4) the per-vertex current colours (for
    GL_COLOR_MATERIAL), `normals` (N, 3) object-space normals, `per_vertex` the materials given
    between glBegin and glEnd ({(face, row): (N, 4)}, see LightingState.take_pending).
    """
    lstate = state.light
    lights = lstate.enabled_lights(state.enabled)
    info = modelview_info(state.stacks[C.GL_MODELVIEW].top)
    normals = np.ascontiguousarray(normals, dtype=F32)
    if lstate.model == "course":
        return course_colors(state, lights, info, positions, colors, normals), None

    n = positions.shape[0]
    two_side = bool(lstate.two_side)
    separate = lstate.color_control == C.GL_SEPARATE_SPECULAR_COLOR
    # Colour material takes the per-vertex colours only when the batch has them; otherwise the
    # stored material (which Mesa updates from the colour, see state/lighting.py) is used.
    tracked = (set(lstate.tracked()) if C.GL_COLOR_MATERIAL in state.enabled and lstate.colors_vary(colors)
               else set())
    per_vertex = per_vertex or {}
    faces = (0, 1) if two_side else (0,)

    # where each material row comes from: -1 the stored material, else a slot of `pv`
    source = np.full((2, 5), _SRC_CONST, dtype=np.int64)
    stacked = []
    if tracked:
        stacked.append(np.asarray(colors, dtype=F32))
        for face, row in tracked:
            source[face, row] = 0
    for (face, row), values in per_vertex.items():
        if (face, row) not in tracked:
            source[face, row] = len(stacked)
            stacked.append(values)
    pv = (np.ascontiguousarray(np.stack(stacked), dtype=F32) if stacked
          else np.zeros((1, 1, 4), dtype=F32))
    fused = np.array([source[f, AMBIENT] != _SRC_CONST or source[f, DIFFUSE] != _SRC_CONST
                      or source[f, EMISSION] != _SRC_CONST for f in range(2)])
    varies = source != _SRC_CONST
    shininess_zero = all(not varies[f, SHININESS] and lstate.material[f, SHININESS, 0] == 0 for f in faces)

    need_eye = bool(separate or lstate.local_viewer or not info.length_preserving
                    or any(l.positional or l.spot for _, l in lights) or texgen_needs_eye(state))
    need_eye_pos = need_eye and bool(lstate.local_viewer or any(l.positional for _, l in lights))
    if need_eye:
        eye_z = EYE_Z
    else:     # the viewer's +z direction in object space: transpose(M) @ (0, 0, 1)
        eye_z = np.asarray(info.matrix[2, :3], dtype=F32).copy()

    table, flags = light_table(lights, info, need_eye, eye_z)
    inv = np.ascontiguousarray(info.inverse[:3, :3], dtype=F32)
    rescale = F32(info.inv_scale) if (need_eye and C.GL_RESCALE_NORMAL in state.enabled) else F32(1.0)
    # with colour sum (textures on), the secondary colour goes apart into columns 4-6
    split = bool(separate and color_sum(state))
    width = 7 if split else 4
    front = np.empty((n, width), dtype=F32)
    back = np.empty((n, width), dtype=F32) if two_side else np.empty((1, width), dtype=F32)
    kernel = _light_parts if n >= 2 * PART_MIN else _light_kernel
    kernel(np.ascontiguousarray(positions, dtype=F32), normals, need_eye, need_eye_pos,
           np.ascontiguousarray(info.matrix, dtype=F32), inv,
           C.GL_NORMALIZE in state.enabled, rescale, bool(lstate.local_viewer), shininess_zero,
           two_side, bool(separate), len(lights), table, flags,
           np.ascontiguousarray(lstate.model_ambient, dtype=F32),
           np.ascontiguousarray(lstate.material, dtype=F32), source, pv, fused, front, back)
    return front, (back if two_side else None)


EYE_Z = np.array([0.0, 0.0, 1.0], dtype=F32)     # the infinite viewer's direction in eye space


def light_table(lights, info, need_eye: bool, eye_z: np.ndarray):
    """The per-light constants of the enabled `lights` ((index, Light) pairs) as Mesa's state code
    computes them, float32: (table (n, _L_WIDTH), flags (n, 3): positional, spot, attenuated).
    In eye space when `need_eye`, else brought into object space through the modelview's inverse;
    `eye_z` the viewer's direction in that space."""
    table = np.zeros((max(len(lights), 1), _L_WIDTH), dtype=F32)
    flags = np.zeros((max(len(lights), 1), 3), dtype=np.int64)
    for k, (_, light) in enumerate(lights):
        position = light.position if need_eye else _transform_point(info.inverse, light.position)
        row = table[k]
        if light.positional:
            row[_L_PPLI:_L_PPLI + 3] = position[:3] * (F32(1.0) / position[3])
        else:
            row[_L_VP:_L_VP + 3] = _normalize_cpu(position)
            row[_L_HALF:_L_HALF + 3] = _normalize_cpu(_normalize_cpu(position) + eye_z)
        if light.spot:
            row[_L_SPOT:_L_SPOT + 3] = _normalize_cpu(_normalize_cpu(light.spot_direction))
        row[_L_K:_L_K + 3] = light.attenuation
        row[_L_AMB:_L_AMB + 3] = light.ambient[:3]
        row[_L_DIF:_L_DIF + 3] = light.diffuse[:3]
        row[_L_SPE:_L_SPE + 3] = light.specular[:3]
        row[_L_COS] = light.cos_cutoff
        row[_L_EXP] = light.spot_exponent
        flags[k] = (light.positional, light.spot, light.attenuated)
    return table, flags


def eye_normals(state, normals, n: int) -> np.ndarray:
    """(n, 3) float32 eye-space normals as the vertex program computes them for texgen (its
    get_transformed_normal, which lighting shares: texgen works in eye space); `normals` (n, 3)
    object-space normals, or None for the current normal."""
    if normals is None:
        normals = np.broadcast_to(np.asarray(state.normal, dtype=F32), (n, 3))
    info = modelview_info(state.stacks[C.GL_MODELVIEW].top)
    rescale = F32(info.inv_scale) if C.GL_RESCALE_NORMAL in state.enabled else F32(1.0)
    out = np.empty((3, n), dtype=F32)
    _transform_normals(np.ascontiguousarray(normals, dtype=F32), True,
                       np.ascontiguousarray(info.inverse[:3, :3], dtype=F32),
                       C.GL_NORMALIZE in state.enabled, rescale, out[0], out[1], out[2])
    return np.ascontiguousarray(out.T)


@kernel()
def _transform_normals(normals, need_eye, inv, normalize, rescale, nx, ny, nz):
    """The normal step of Mesa's vertex program: through the inverse transpose of the modelview
    (`inv`, the inverse's upper 3x3) when working in eye space, then GL_NORMALIZE (n * rsq(n.n))
    or GL_RESCALE_NORMAL (n * rescale), into nx, ny, nz."""
    n = normals.shape[0]
    one = F32(1.0)
    if need_eye:
        i00, i01, i02 = F32(inv[0, 0]), F32(inv[0, 1]), F32(inv[0, 2])
        i10, i11, i12 = F32(inv[1, 0]), F32(inv[1, 1]), F32(inv[1, 2])
        i20, i21, i22 = F32(inv[2, 0]), F32(inv[2, 1]), F32(inv[2, 2])
        for i in range(n):
            a, b, c = F32(normals[i, 0]), F32(normals[i, 1]), F32(normals[i, 2])
            nx[i] = a * i00 + (b * i10 + c * i20)
            ny[i] = a * i01 + (b * i11 + c * i21)
            nz[i] = a * i02 + (b * i12 + c * i22)
    else:
        for i in range(n):
            nx[i] = normals[i, 0]
            ny[i] = normals[i, 1]
            nz[i] = normals[i, 2]
    if normalize:
        for i in range(n):
            d = (nx[i]) * (nx[i]) + ((ny[i]) * (ny[i]) + (nz[i]) * (nz[i]))
            r = one / np.sqrt(d)
            nx[i] = nx[i] * r
            ny[i] = ny[i] * r
            nz[i] = nz[i] * r
    elif rescale != one:
        for i in range(n):
            nx[i] = nx[i] * rescale
            ny[i] = ny[i] * rescale
            nz[i] = nz[i] * rescale


@kernel(parallel=True)
def _light_parts(positions, normals, need_eye, need_eye_pos, mv, inv, normalize, rescale,
                 local_viewer, shininess_zero, two_side, separate, n_lights, table, flags,
                 model_ambient, const, slot, pv, fused, front, back):
    """_light_kernel over consecutive parts of the batch, side by side: every vertex is lit on its
    own, so the parts are independent. Placeholder arrays (pv and back when unused, one row)
    slice to empty parts, which the kernel never reads."""
    n = positions.shape[0]
    parts = part_count(n, PART_MIN)
    for part in prange(parts):
        lo, hi = part_bounds(n, parts, part)
        _light_kernel(positions[lo:hi], normals[lo:hi], need_eye, need_eye_pos, mv, inv, normalize,
                      rescale, local_viewer, shininess_zero, two_side, separate, n_lights, table,
                      flags, model_ambient, const, slot, pv[:, lo:hi], fused, front[lo:hi],
                      back[lo:hi])


@kernel()
def _light_kernel(positions, normals, need_eye, need_eye_pos, mv, inv, normalize, rescale,
                local_viewer, shininess_zero, two_side, separate, n_lights, table, flags,
                model_ambient, const, slot, pv, fused, front, back):
    """Mesa's fixed-function vertex program (build_lighting) over all vertices, in float32: one
    loop per step, so the compiler can vectorise them. Every operation is rounded to float32 as
    llvmpipe evaluates the program: a multiply-add is a multiply, then an add (not fused), and a
    3-component dot product is a.x*b.x + (a.y*b.y + a.z*b.z). (Checked against Mesa's lit
    colours in feedback mode: bit for bit, except where llvmpipe's approximate pow differs.)

    Face f's material row r (ambient, diffuse, specular, emission, shininess) is const[f, r] when
    slot[f, r] < 0, else the per-vertex values pv[slot[f, r]]; fused[f]: whether face f's scene
    colour is computed per vertex (a fused multiply-add) rather than on the CPU."""
    n = positions.shape[0]
    zero = F32(0.0)
    one = F32(1.0)
    n_faces = 2 if two_side else 1
    nx = np.empty(n, np.float32)
    ny = np.empty(n, np.float32)
    nz = np.empty(n, np.float32)
    _transform_normals(normals, need_eye, inv, normalize, rescale, nx, ny, nz)
    vx = np.empty(n, np.float32)        # eye-space position (positional lights, local viewer)
    vy = np.empty(n, np.float32)
    vz = np.empty(n, np.float32)
    hx = np.empty(n, np.float32)        # its unit vector (local viewer)
    hy = np.empty(n, np.float32)
    hz = np.empty(n, np.float32)
    if need_eye_pos:
        m = mv.astype(np.float32)
        for i in range(n):
            a, b, c, w = F32(positions[i, 0]), F32(positions[i, 1]), F32(positions[i, 2]), F32(positions[i, 3])
            vx[i] = F32(a * m[0, 0] + b * m[0, 1] + c * m[0, 2] + w * m[0, 3])
            vy[i] = F32(a * m[1, 0] + b * m[1, 1] + c * m[1, 2] + w * m[1, 3])
            vz[i] = F32(a * m[2, 0] + b * m[2, 1] + c * m[2, 2] + w * m[2, 3])
        if local_viewer and not shininess_zero:
            for i in range(n):
                d = (vx[i]) * (vx[i]) + ((vy[i]) * (vy[i]) + (vz[i]) * (vz[i]))
                r = one / np.sqrt(d)
                hx[i] = vx[i] * r
                hy[i] = vy[i] * r
                hz[i] = vz[i] * r
    col0 = np.empty((2, 3, n), np.float32)
    col1 = np.zeros((2, 3, n if separate else 1), np.float32)
    for f in range(n_faces):
        sa, se = slot[f, 0], slot[f, 3]
        for c in range(3):
            la = model_ambient[c]
            if fused[f]:
                for i in range(n):
                    a = const[f, 0, c] if sa < 0 else pv[sa, i, c]
                    e = const[f, 3, c] if se < 0 else pv[se, i, c]
                    col0[f, c, i] = (la) * (a) + (e)
            else:
                v = la * const[f, 0, c] + const[f, 3, c]
                for i in range(n):
                    col0[f, c, i] = v
    lx = np.empty(n, np.float32)
    ly = np.empty(n, np.float32)
    lz = np.empty(n, np.float32)
    dist = np.empty(n, np.float32)
    att = np.empty(n, np.float32)
    dot_l = np.empty(n, np.float32)
    dot_h = np.empty(n, np.float32)
    lit_y = np.empty(n, np.float32)
    lit_z = np.empty(n, np.float32)
    for k in range(n_lights):
        positional, spot, attenuated = flags[k, 0], flags[k, 1], flags[k, 2]
        if positional:
            px, py, pz = table[k, 3], table[k, 4], table[k, 5]
            for i in range(n):
                ax = px - vx[i]
                ay = py - vy[i]
                az = pz - vz[i]
                r = one / np.sqrt((ax) * (ax) + ((ay) * (ay) + (az) * (az)))
                dist[i] = r
                lx[i] = ax * r
                ly[i] = ay * r
                lz[i] = az * r
        else:
            for i in range(1):
                lx[i] = table[k, 0]
                ly[i] = table[k, 1]
                lz[i] = table[k, 2]
        dlx, dly, dlz = table[k, 0], table[k, 1], table[k, 2]    # a directional light's VP
        has_att = spot or (attenuated and positional)
        if spot:
            sdx, sdy, sdz = F32(table[k, 6]), F32(table[k, 7]), F32(table[k, 8])
            cosc, expo = table[k, 24], table[k, 25]
            if positional:
                for i in range(n):
                    s = (-lx[i]) * sdx + ((-ly[i]) * sdy + (-lz[i]) * sdz)
                    att[i] = s ** expo if cosc < s else zero
            else:
                s = (-dlx) * sdx + ((-dly) * sdy + (-dlz) * sdz)
                v = s ** expo if cosc < s else zero
                for i in range(n):
                    att[i] = v
        else:
            for i in range(n):
                att[i] = one
        if attenuated and positional:
            k0, k1, k2 = F32(table[k, 12]), F32(table[k, 13]), F32(table[k, 14])
            for i in range(n):
                d = one / dist[i]
                factor = one / (k0 + (d * k1 + (d * d) * k2))
                att[i] = factor * att[i] if spot else factor
        if positional:
            for i in range(n):
                dot_l[i] = (nx[i]) * (lx[i]) + ((ny[i]) * (ly[i]) + (nz[i]) * (lz[i]))
        else:
            for i in range(n):
                dot_l[i] = nx[i] * dlx + (ny[i] * dly + nz[i] * dlz)
        if shininess_zero:
            for i in range(n):
                dot_h[i] = dot_l[i]
        else:
            if local_viewer:
                for i in range(n):
                    if positional:
                        ax, ay, az = lx[i] - hx[i], ly[i] - hy[i], lz[i] - hz[i]
                    else:
                        ax, ay, az = dlx - hx[i], dly - hy[i], dlz - hz[i]
                    r = one / np.sqrt((ax) * (ax) + ((ay) * (ay) + (az) * (az)))
                    dot_h[i] = (nx[i]) * (ax * r) + ((ny[i]) * (ay * r) + (nz[i]) * (az * r))
            elif not positional:
                sx, sy, sz = F32(table[k, 9]), F32(table[k, 10]), F32(table[k, 11])
                for i in range(n):
                    dot_h[i] = nx[i] * sx + (ny[i] * sy + nz[i] * sz)
            else:
                for i in range(n):
                    ax, ay, az = lx[i], ly[i], lz[i] + one
                    r = one / np.sqrt((ax) * (ax) + ((ay) * (ay) + (az) * (az)))
                    dot_h[i] = (nx[i]) * (ax * r) + ((ny[i]) * (ay * r) + (nz[i]) * (az * r))
        for f in range(n_faces):
            sign = one if f == 0 else -one
            ss = slot[f, 4]
            shin_c = const[f, 4, 0]
            for i in range(n):
                x = dot_l[i] * sign
                lit_y[i] = x if x > zero else zero
            if shininess_zero and not has_att:
                for i in range(n):
                    lit_z[i] = one if dot_l[i] * sign > zero else zero
            else:
                for i in range(n):
                    x = dot_l[i] * sign
                    y = dot_h[i] * sign
                    e = x if shininess_zero else (shin_c if ss < 0 else pv[ss, i, 0])
                    e = min(max(e, F32(-128.0)), F32(128.0))
                    base = y if y > zero else zero
                    lit_z[i] = base ** e if x > zero else zero
            if has_att:
                for i in range(n):
                    lit_y[i] = lit_y[i] * att[i]
                    lit_z[i] = lit_z[i] * att[i]
            sa, sd, sp = slot[f, 0], slot[f, 1], slot[f, 2]
            for c in range(3):
                la, ld, ls = table[k, 15 + c], table[k, 18 + c], table[k, 21 + c]
                # light colour x material: one float32 product, per vertex only where it varies
                pa, pd, ps = la * const[f, 0, c], ld * const[f, 1, c], ls * const[f, 2, c]
                if sa < 0 and sd < 0:
                    if has_att:
                        for i in range(n):
                            v = (att[i]) * (pa) + (col0[f, c, i])
                            col0[f, c, i] = (lit_y[i]) * (pd) + (v)
                    else:
                        for i in range(n):
                            v = pa + col0[f, c, i]
                            col0[f, c, i] = (lit_y[i]) * (pd) + (v)
                else:
                    for i in range(n):
                        a = pa if sa < 0 else la * pv[sa, i, c]
                        d = pd if sd < 0 else ld * pv[sd, i, c]
                        v = (att[i]) * (a) + (col0[f, c, i]) if has_att else a + col0[f, c, i]
                        col0[f, c, i] = (lit_y[i]) * (d) + (v)
                target = col1 if separate else col0
                if sp < 0:
                    for i in range(n):
                        target[f, c, i] = (lit_z[i]) * (ps) + (target[f, c, i])
                else:
                    for i in range(n):
                        target[f, c, i] = (lit_z[i]) * (ls * pv[sp, i, c]) + (target[f, c, i])
    for f in range(n_faces):
        out = front if f == 0 else back
        sd = slot[f, 1]
        for c in range(3):
            for i in range(n):
                v = col0[f, c, i]
                v = F32(1.0) if v != v else (zero if v < zero else (one if v > one else v))
                if separate:
                    w = col1[f, c, i]
                    w = F32(1.0) if w != w else (zero if w < zero else (one if w > one else w))
                    if out.shape[1] > 4:
                        out[i, 4 + c] = w
                    else:
                        v = v + w
                out[i, c] = v
        for i in range(n):
            a = const[f, 1, 3] if sd < 0 else pv[sd, i, 3]
            out[i, 3] = F32(1.0) if a != a else (zero if a < zero else (one if a > one else a))


# ---------------------------------------------------------------------------------------------
# the course's simplified formulas

COURSE_DIFFUSE = np.array([0.8, 0.8, 0.8], dtype=F32)
COURSE_AMBIENT = np.array([0.2, 0.2, 0.2], dtype=F32)


def course_colors(state, lights, info, positions, colors, normals) -> np.ndarray:
    """The course text's lighting (Context(..., lighting_model="course")).

    With `light` = sum over the enabled lights of max(n . L, 0) * light diffuse colour (rgb), where
    n is the unit eye-space normal (inverse transpose of the modelview, always normalised) and L
    the unit vector to the light (position for w = 0, P/w - V otherwise), and light alpha 1:

        without GL_COLOR_MATERIAL:  colour = light * (0.8, 0.8, 0.8, 1) + (0.2, 0.2, 0.2, 0)
        with GL_COLOR_MATERIAL:     colour = light * current colour

    clamped to [0, 1]. Materials, the light's ambient and specular colours, attenuation, spots,
    the light model and two-sided lighting are not part of the course's formulas and are ignored.
    The computation is float32.
    """
    n = positions.shape[0]
    normal = (normals.astype(F64) @ info.inverse.astype(F64)[:3, :3]).astype(F32)
    normal = _normalize(normal)
    eye = None
    total = np.zeros((n, 3), dtype=F32)
    for _, light in lights:
        if light.positional:
            if eye is None:
                eye = _eye_positions(positions, info.matrix)
            p = (light.position[:3] / light.position[3]).astype(F32)
            direction = _normalize((p - eye[:, :3]).astype(F32))
        else:
            direction = np.broadcast_to(_normalize_cpu(light.position), (n, 3))
        lambert = np.maximum(_dot3(normal, direction), F32(0.0))
        total = (total + lambert[:, None] * light.diffuse[:3]).astype(F32)
    rgba = np.empty((n, 4), dtype=F32)
    if C.GL_COLOR_MATERIAL in state.enabled:
        c = np.asarray(colors, dtype=F32)
        rgba[:, :3] = total * c[:, :3]
        rgba[:, 3] = c[:, 3]
    else:
        rgba[:, :3] = total * COURSE_DIFFUSE + COURSE_AMBIENT
        rgba[:, 3] = 1.0
    return _saturate(rgba)
