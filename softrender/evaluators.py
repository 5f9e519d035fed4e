"""Evaluators: Bezier maps evaluated as Mesa evaluates them, over whole arrays of parameters.

Mesa's arithmetic (math/m_eval.c) is float32 throughout and is followed operation by operation,
so evaluated vertices match Mesa's bit for bit: values by the Horner scheme (binomial
coefficients built incrementally, each multiplied by a float reciprocal 1/i), a surface as
curves in its lower-order direction first; with GL_AUTO_NORMAL the point and both partial
derivatives by de Casteljau's algorithm, the normal their normalised cross product (for a
rational VERTEX_4 map the derivatives of the projected point, up to the factor 1/w^2).

Which maps act (vbo_exec_eval.c): GL_MAP*_VERTEX_4 over VERTEX_3, the highest enabled
TEXTURE_COORD map, COLOR_4 and NORMAL; INDEX maps are stored but nothing reads them in RGBA
mode. A parameter u is first mapped into the map's domain as (u - u1) * (1 / (u2 - u1)).
"""
from __future__ import annotations

import numpy as np

from . import constants as C
from .state.evaluators import MAX_EVAL_ORDER

f32 = np.float32
_RECIPROCALS = [f32(0.0)] + [f32(1.0) / f32(i) for i in range(1, MAX_EVAL_ORDER + 1)]

# (attribute, [targets by priority]) for each dimension, in the order Mesa sets them up
_ATTRIBUTES = {
    1: (("color", (C.GL_MAP1_COLOR_4,)),
        ("texcoord", (C.GL_MAP1_TEXTURE_COORD_4, C.GL_MAP1_TEXTURE_COORD_3,
                      C.GL_MAP1_TEXTURE_COORD_2, C.GL_MAP1_TEXTURE_COORD_1)),
        ("normal", (C.GL_MAP1_NORMAL,)),
        ("position", (C.GL_MAP1_VERTEX_4, C.GL_MAP1_VERTEX_3))),
    2: (("color", (C.GL_MAP2_COLOR_4,)),
        ("texcoord", (C.GL_MAP2_TEXTURE_COORD_4, C.GL_MAP2_TEXTURE_COORD_3,
                      C.GL_MAP2_TEXTURE_COORD_2, C.GL_MAP2_TEXTURE_COORD_1)),
        ("normal", (C.GL_MAP2_NORMAL,)),
        ("position", (C.GL_MAP2_VERTEX_4, C.GL_MAP2_VERTEX_3))),
}
_PAD = np.array([0.0, 0.0, 0.0, 1.0], dtype=np.float32)   # what a map's missing components read as


def active_maps(state, dimension: int) -> dict:
    """attribute ("color", "texcoord", "normal", "position") -> the map that evaluates it."""
    found = {}
    for attribute, targets in _ATTRIBUTES[dimension]:
        for target in targets:
            if target in state.enabled:
                found[attribute] = state.eval_maps[target]
                break
    return found


def horner(cp, t: np.ndarray) -> np.ndarray:
    """Mesa's _math_horner_bezier_curve for every parameter at once: `cp` holds the `order`
    control points along its first axis (each (k,) or one per parameter, (n, k)), `t` (n,)
    float32; returns (n, k)."""
    order = len(cp)
    t = t[:, None]
    if order < 2:
        return np.broadcast_to(cp[0], np.broadcast_shapes(t.shape, np.shape(cp[0]))).copy()
    s = f32(1.0) - t
    bincoeff = f32(order - 1)
    out = s * cp[0] + bincoeff * t * cp[1]
    powert = t * t
    for i in range(2, order):
        bincoeff = bincoeff * f32(order - i) * _RECIPROCALS[i]
        out = s * out + bincoeff * powert * cp[i]
        powert = powert * t
    return out


def horner_surface(points: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Mesa's _math_horner_bezier_surf: (uorder, vorder, k) control points at (u[i], v[i])."""
    uorder, vorder = points.shape[:2]
    if vorder > uorder:
        if uorder < 2:
            return horner(points[0], v)
        columns = [horner(points[:, j], u) for j in range(vorder)]
        return horner(columns, v)
    if vorder < 2:
        return horner(points[:, 0], u)
    rows = [horner(points[i], v) for i in range(uorder)]
    return horner(rows, u)


def de_casteljau_surface(points: np.ndarray, u: np.ndarray, v: np.ndarray):
    """Mesa's _math_de_casteljau_surf: the point and its derivative directions in u and v, each
    (n, k), with Mesa's operations in its order (each branch of its orders kept)."""
    uorder, vorder, dim = points.shape
    u, v = u[:, None], v[:, None]
    us, vs = f32(1.0) - u, f32(1.0) - v
    minorder = min(uorder, vorder)
    # the control net, padded so that Mesa's reads past an order-1 net give zeros, not an error
    cn = np.zeros((max(uorder, 2), max(vorder, 2), dim), dtype=np.float32)
    cn[:uorder, :vorder] = points
    n = len(u)
    shape = (n, dim)
    dcn = [[np.zeros(shape, dtype=np.float32) for _ in range(max(vorder, 3))]
           for _ in range(max(uorder, 3))]

    def CN(i, j):
        return cn[i, j]

    if minorder < 3:
        if uorder == vorder:
            du = vs * (CN(1, 0) - CN(0, 0)) + v * (CN(1, 1) - CN(0, 1))
            dv = us * (CN(0, 1) - CN(0, 0)) + u * (CN(1, 1) - CN(1, 0))
            out = us * (vs * CN(0, 0) + v * CN(0, 1)) + u * (vs * CN(1, 0) + v * CN(1, 1))
            return out, du, dv
        if minorder == uorder:
            dcn[1][0] = np.broadcast_to(CN(1, 0) - CN(0, 0), shape)
            dcn[0][0] = us * CN(0, 0) + u * CN(1, 0)
            for j in range(vorder - 1):
                dcn[1][j + 1] = np.broadcast_to(CN(1, j + 1) - CN(0, j + 1), shape)
                dcn[1][j] = vs * dcn[1][j] + v * dcn[1][j + 1]
                dcn[0][j + 1] = us * CN(0, j + 1) + u * CN(1, j + 1)
                dcn[0][j] = vs * dcn[0][j] + v * dcn[0][j + 1]
            for h in range(minorder, vorder - 1):
                for j in range(vorder - h):
                    dcn[1][j] = vs * dcn[1][j] + v * dcn[1][j + 1]
                    dcn[0][j] = vs * dcn[0][j] + v * dcn[0][j + 1]
            return (vs * dcn[0][0] + v * dcn[0][1], vs * dcn[1][0] + v * dcn[1][1],
                    dcn[0][1] - dcn[0][0])
        dcn[0][1] = np.broadcast_to(CN(0, 1) - CN(0, 0), shape)
        dcn[0][0] = vs * CN(0, 0) + v * CN(0, 1)
        for i in range(uorder - 1):
            dcn[i + 1][1] = np.broadcast_to(CN(i + 1, 1) - CN(i + 1, 0), shape)
            dcn[i][1] = us * dcn[i][1] + u * dcn[i + 1][1]
            dcn[i + 1][0] = vs * CN(i + 1, 0) + v * CN(i + 1, 1)
            dcn[i][0] = us * dcn[i][0] + u * dcn[i + 1][0]
        for h in range(minorder, uorder - 1):
            for i in range(uorder - h):
                dcn[i][1] = us * dcn[i][1] + u * dcn[i + 1][1]
                dcn[i][0] = us * dcn[i][0] + u * dcn[i + 1][0]
        return (us * dcn[0][0] + u * dcn[1][0], dcn[1][0] - dcn[0][0],
                us * dcn[0][1] + u * dcn[1][1])

    # orders of 3 and more: bilinear steps down to a 2x2 net (or a 2-row / 2-column strip). Mesa
    # runs row i's j loop before row i + 1's, reading row i + 1 as it was: the rows are
    # independent, so they run side by side here, each element with Mesa's operations.
    net = np.empty((uorder, vorder, n, dim), dtype=np.float32)
    points = cn[:, :, None, :]            # (i, j, 1, k): broadcast over the parameters
    rows = uorder - 1
    net[:rows, 0] = us * points[:rows, 0] + u * points[1:uorder, 0]
    for j in range(vorder - 1):
        net[:rows, j + 1] = us * points[:rows, j + 1] + u * points[1:uorder, j + 1]
        net[:rows, j] = vs * net[:rows, j] + v * net[:rows, j + 1]
    for h in range(2, minorder - 1):
        rows = uorder - h
        net[:rows, 0] = us * net[:rows, 0] + u * net[1:rows + 1, 0]
        for j in range(vorder - h):
            net[:rows, j + 1] = us * net[:rows, j + 1] + u * net[1:rows + 1, j + 1]
            net[:rows, j] = vs * net[:rows, j] + v * net[:rows, j + 1]
    for i in range(uorder):
        for j in range(vorder):
            dcn[i][j] = net[i, j]
    if uorder == vorder:
        du = vs * (dcn[1][0] - dcn[0][0]) + v * (dcn[1][1] - dcn[0][1])
        dv = us * (dcn[0][1] - dcn[0][0]) + u * (dcn[1][1] - dcn[1][0])
        out = us * (vs * dcn[0][0] + v * dcn[0][1]) + u * (vs * dcn[1][0] + v * dcn[1][1])
        return out, du, dv
    if minorder == uorder:
        dcn[2][0] = dcn[1][0] - dcn[0][0]
        dcn[0][0] = us * dcn[0][0] + u * dcn[1][0]
        for j in range(vorder - 1):
            dcn[2][j + 1] = dcn[1][j + 1] - dcn[0][j + 1]
            dcn[2][j] = vs * dcn[2][j] + v * dcn[2][j + 1]
            dcn[0][j + 1] = us * dcn[0][j + 1] + u * dcn[1][j + 1]
            dcn[0][j] = vs * dcn[0][j] + v * dcn[0][j + 1]
        for h in range(minorder, vorder - 1):
            for j in range(vorder - h):
                dcn[2][j] = vs * dcn[2][j] + v * dcn[2][j + 1]
                dcn[0][j] = vs * dcn[0][j] + v * dcn[0][j + 1]
        return (vs * dcn[0][0] + v * dcn[0][1], vs * dcn[2][0] + v * dcn[2][1],
                dcn[0][1] - dcn[0][0])
    dcn[0][2] = dcn[0][1] - dcn[0][0]
    dcn[0][0] = vs * dcn[0][0] + v * dcn[0][1]
    for i in range(uorder - 1):
        dcn[i + 1][2] = dcn[i + 1][1] - dcn[i + 1][0]
        dcn[i][2] = us * dcn[i][2] + u * dcn[i + 1][2]
        dcn[i + 1][0] = vs * dcn[i + 1][0] + v * dcn[i + 1][1]
        dcn[i][0] = us * dcn[i][0] + u * dcn[i + 1][0]
    for h in range(minorder, uorder - 1):
        for i in range(uorder - h):
            dcn[i][2] = us * dcn[i][2] + u * dcn[i + 1][2]
            dcn[i][0] = us * dcn[i][0] + u * dcn[i + 1][0]
    return (us * dcn[0][0] + u * dcn[1][0], dcn[1][0] - dcn[0][0],
            us * dcn[0][2] + u * dcn[1][2])


def auto_normals(point: np.ndarray, du: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """GL_AUTO_NORMAL's normal, (n, 3): du x dv normalised (Mesa's CROSS3 and NORMALIZE_3FV; a
    zero vector stays zero); for a VERTEX_4 map the derivatives of x/w first, times w^2."""
    if point.shape[1] == 4:
        w = point[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * point[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * point[:, :3]
    a, b = du[:, :3], dv[:, :3]
    normal = np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                       a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                       a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)
    length = normal[:, 0] * normal[:, 0] + normal[:, 1] * normal[:, 1] + normal[:, 2] * normal[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(length != 0, f32(1.0) / np.sqrt(length), f32(1.0)).astype(np.float32)
    return normal * scale[:, None]


def _padded(values: np.ndarray) -> np.ndarray:
    """(n, k) evaluated components as a 4-vector each, the missing ones (0, 0, 0, 1)."""
    out = np.empty((len(values), 4), dtype=np.float32)
    out[:] = _PAD
    out[:, :values.shape[1]] = values
    return out


def _domain(map_, u, v=None):
    with np.errstate(over="ignore", invalid="ignore"):
        uu = (u - map_.u1) * map_.du
        return uu if v is None else (uu, (v - map_.v1) * map_.dv)


def evaluate1(state, u: np.ndarray) -> dict:
    """The active 1D maps at parameters u (n,) float32: attribute -> (n, 4) float32 (normals
    (n, 3)); "position" only while a vertex map is enabled."""
    values = {}
    with np.errstate(over="ignore", invalid="ignore"):
        for attribute, map_ in active_maps(state, 1).items():
            values[attribute] = _padded(horner(map_.points, _domain(map_, u)))
    if "normal" in values:
        values["normal"] = values["normal"][:, :3]
    return values


def evaluate2(state, u: np.ndarray, v: np.ndarray) -> dict:
    """The active 2D maps at (u, v) (n,) float32, as evaluate1; with GL_AUTO_NORMAL and a vertex
    map the normal is the surface's own (it replaces a NORMAL map's)."""
    values = {}
    with np.errstate(over="ignore", invalid="ignore"):
        for attribute, map_ in active_maps(state, 2).items():
            uu, vv = _domain(map_, u, v)
            if attribute == "position" and C.GL_AUTO_NORMAL in state.enabled:
                point, du, dv = de_casteljau_surface(map_.points, uu, vv)
                values["normal"] = _padded(auto_normals(point, du, dv))
                values[attribute] = _padded(point)
            else:
                values[attribute] = _padded(horner_surface(map_.points, uu, vv))
    if "normal" in values:
        values["normal"] = values["normal"][:, :3]
    return values


def accumulated(start: np.float32, step: np.float32, count: int) -> np.ndarray:
    """Mesa's grid loop `for (u = start; ...; u += step)`: each value the float sum of the one
    before and the step (not start + i * step), as glEvalMesh steps through its grid."""
    values = np.empty(max(count, 0), dtype=np.float32)
    u = f32(start)
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(len(values)):
            values[i] = u
            u = f32(u + step)
    return values
