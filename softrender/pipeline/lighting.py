"""Per-vertex lighting: the OpenGL 1.x lighting equation, evaluated as Mesa's fixed-function vertex
program evaluates it (main/ffvertex_prog.c, state from main/light.c and program/prog_statevars.c).

For each vertex, with n the normal and, per enabled light i, VP the unit vector to the light:

    colour = emission + global_ambient * ambient
             + sum_i att_i * spot_i * (ambient_i * ambient + max(n.VP, 0) * diffuse_i * diffuse
                                       + [n.VP > 0] * max(n.h, 0)^shininess * specular_i * specular)

alpha = the material's diffuse alpha; every colour is clamped to [0, 1] before rasterization. The
numbers are float32 per vertex, over the whole batch at once (numpy), in Mesa's order:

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
  clamped separately; their sum is returned unclamped. Colour interpolation is linear, so
  interpolating the sum equals summing the interpolated colours, and the fragment stage clamps
  the sum when it converts to 8 bits: what Mesa's fragment colour sum does when nothing is textured.

`lighting_model="course"` (softrender.Context) replaces the equation by the course's simplified
one, see `course_colors`.
"""
from __future__ import annotations

import numpy as np

from .. import constants as C
from ..state.lighting import AMBIENT, DIFFUSE, EMISSION, SHININESS, SPECULAR

F32 = np.float32
F64 = np.float64

# ---------------------------------------------------------------------------------------------
# the modelview's inverse, as m_matrix.c computes it

_GENERAL, _IDENTITY, _3D_NO_ROT, _PERSPECTIVE, _2D, _2D_NO_ROT, _3D = range(7)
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


def _fma(a, b, c) -> np.ndarray:
    """a * b + c rounded once to float32 (the shader's fused multiply-add)."""
    return (np.asarray(a, dtype=F64) * np.asarray(b, dtype=F64) + np.asarray(c, dtype=F64)).astype(F32)


def _saturate(x: np.ndarray) -> np.ndarray:
    """Clamp to [0, 1] as llvmpipe clamps vertex colour outputs (a NaN comes out as 1)."""
    return np.clip(np.nan_to_num(x, nan=1.0, posinf=1.0, neginf=0.0), 0.0, 1.0).astype(F32)


def _pow(base: np.ndarray, exponent) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return np.power(base.astype(F32), np.asarray(exponent, dtype=F32)).astype(F32)


def _eye_positions(positions: np.ndarray, m: np.ndarray) -> np.ndarray:
    """modelview @ position for every vertex, (N, 4) float32."""
    p = positions.astype(F64)
    return (p @ m.astype(F64).T).astype(F32)


# ---------------------------------------------------------------------------------------------
# the lighting stage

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
    normals = np.asarray(normals, dtype=F32)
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

    def material(face, row):
        if (face, row) in tracked:
            return np.asarray(colors, dtype=F32)
        if (face, row) in per_vertex:
            return per_vertex[(face, row)]
        return lstate.material[face, row]

    def varies(face, row):
        return (face, row) in tracked or (face, row) in per_vertex

    faces = (0, 1) if two_side else (0,)
    shininess = {f: material(f, SHININESS)[..., 0] for f in faces}
    shininess_zero = all(not varies(f, SHININESS) and shininess[f] == 0 for f in faces)

    need_eye = (separate or lstate.local_viewer or not info.length_preserving
                or any(l.positional or l.spot for _, l in lights))

    # The normal, in eye space (or object space where Mesa lights there).
    if need_eye:
        inv = info.inverse.astype(F64)
        normal = (normals.astype(F64) @ inv[:3, :3]).astype(F32)
    else:
        normal = normals.astype(F32, copy=True)
    if C.GL_NORMALIZE in state.enabled:
        normal = _normalize(normal)
    elif need_eye and C.GL_RESCALE_NORMAL in state.enabled and info.inv_scale != 1.0:
        normal = (normal * info.inv_scale).astype(F32)

    eye = None
    if need_eye and (lstate.local_viewer or any(l.positional for _, l in lights)):
        eye = _eye_positions(positions, info.matrix)
    eye_hat = _normalize(eye[:, :3]) if (eye is not None and lstate.local_viewer
                                         and not shininess_zero) else None
    if need_eye:
        eye_z = np.array([0.0, 0.0, 1.0], dtype=F32)
    else:     # the viewer's +z direction in object space: transpose(M) @ (0, 0, 1)
        eye_z = np.asarray(info.matrix[2, :3], dtype=F32).copy()

    out = {}
    for f in faces:
        emission, ambient, diffuse = material(f, EMISSION), material(f, AMBIENT), material(f, DIFFUSE)
        if varies(f, EMISSION) or varies(f, AMBIENT) or varies(f, DIFFUSE):
            base = _fma(lstate.model_ambient[:3], np.asarray(ambient)[..., :3], np.asarray(emission)[..., :3])
        else:
            base = lstate.model_ambient[:3] * ambient[:3] + emission[:3]
        col0 = np.broadcast_to(base.astype(F32), (n, 3)).copy()
        alpha = np.broadcast_to(np.asarray(diffuse, dtype=F32)[..., 3], (n,)).copy()
        col1 = np.zeros((n, 3), dtype=F32) if separate else None
        out[f] = [col0, col1, alpha]

    for _, light in lights:
        # VP: the unit vector from the vertex to the light; dist: 1/|VP| before normalising.
        position = light.position if need_eye else (info.inverse @ light.position).astype(F32)
        dist = None
        if not light.positional:
            vp = np.broadcast_to(_normalize_cpu(position), (n, 3))
        else:
            p = (position[:3] * (F32(1.0) / position[3])).astype(F32)
            vp = (p - eye[:, :3]).astype(F32)
            dist = _rsq(_dot3(vp, vp))
            vp = (vp * dist[:, None]).astype(F32)

        att = None
        if light.spot:
            spot_dir = _normalize_cpu(_normalize_cpu(light.spot_direction))
            spot = _dot3(-vp, spot_dir)
            att = np.where(light.cos_cutoff < spot, _pow(spot, light.spot_exponent), F32(0.0)).astype(F32)
        if light.attenuated and dist is not None:
            with np.errstate(divide="ignore"):
                d = (F32(1.0) / dist).astype(F32)
                k = light.attenuation.astype(F64)
                denom = (k[0] + d.astype(F64) * k[1] + (d * d).astype(F64) * k[2]).astype(F32)
                factor = (F32(1.0) / denom).astype(F32)
            att = factor if att is None else (factor * att).astype(F32)

        half = None
        if not shininess_zero:
            if lstate.local_viewer:
                half = _normalize((vp - eye_hat).astype(F32))
            elif not light.positional:
                half = _normalize_cpu(_normalize_cpu(position) + eye_z)
            else:
                half = _normalize((vp + np.array([0.0, 0.0, 1.0], dtype=F32)).astype(F32))

        n_dot_vp = _dot3(normal, vp)
        n_dot_h = n_dot_vp if shininess_zero else _dot3(normal, np.broadcast_to(half, (n, 3)))
        for f in faces:
            sign = F32(1.0) if f == 0 else F32(-1.0)
            x = n_dot_vp * sign
            y = n_dot_h * sign
            col0, col1, _ = out[f]
            amb = _light_product(light.ambient, material(f, AMBIENT))
            dif = _light_product(light.diffuse, material(f, DIFFUSE))
            spe = _light_product(light.specular, material(f, SPECULAR))
            if shininess_zero and att is None:
                lit_y = np.maximum(x, F32(0.0))
                lit_z = (x > 0).astype(F32)
            else:
                exponent = x if shininess_zero else shininess[f]
                exponent = np.clip(exponent, F32(-128.0), F32(128.0))
                lit_y = np.maximum(x, F32(0.0))
                lit_z = np.where(x > 0, _pow(np.maximum(y, F32(0.0)), exponent), F32(0.0)).astype(F32)
            if att is not None:
                lit_y = (lit_y * att).astype(F32)
                lit_z = (lit_z * att).astype(F32)
                col0 = _fma(att[:, None], amb, col0)
            else:
                col0 = (amb + col0).astype(F32)
            col0 = _fma(lit_y[:, None], dif, col0)
            if separate:
                out[f][1] = _fma(lit_z[:, None], spe, col1)
            else:
                col0 = _fma(lit_z[:, None], spe, col0)
            out[f][0] = col0

    results = []
    for f in faces:
        col0, col1, alpha = out[f]
        rgba = np.empty((n, 4), dtype=F32)
        rgba[:, :3] = _saturate(col0)
        rgba[:, 3] = _saturate(alpha)
        if separate:
            rgba[:, :3] += _saturate(col1)
        results.append(rgba)
    return results[0], (results[1] if two_side else None)


def _light_product(light_color: np.ndarray, material) -> np.ndarray:
    """light colour * material colour, rgb: (3,) for a constant material, (N, 3) per vertex."""
    return (light_color[:3] * np.asarray(material, dtype=F32)[..., :3]).astype(F32)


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
