"""Evaluator state: the control points of every glMap1/glMap2 target, as Mesa's main/eval.c keeps
them.

The maps themselves (order, domain, control points) belong to no attribute group (OpenGL 1.5,
table 6.27: GL_EVAL_BIT saves the enables, GL_AUTO_NORMAL and the grids, which live in
State.evaluators); they live in State.eval_maps, target -> Map1 or Map2. Control points are
float32, `components` values each, packed without the caller's strides (Mesa copies them at
glMap; a display list copies them when it compiles the call). A map starts as order 1 over
[0, 1] with the attribute's default value as its single point.
"""
from __future__ import annotations

import numpy as np

from .. import constants as C

MAX_EVAL_ORDER = 30            # Mesa's MAX_EVAL_ORDER (main/config.h)

# components per control point (OpenGL 1.5, table 5.1) and the initial single control point
_KINDS = {
    "VERTEX_3": (3, (0.0, 0.0, 0.0)), "VERTEX_4": (4, (0.0, 0.0, 0.0, 1.0)), "INDEX": (1, (1.0,)),
    "COLOR_4": (4, (1.0, 1.0, 1.0, 1.0)), "NORMAL": (3, (0.0, 0.0, 1.0)),
    "TEXTURE_COORD_1": (1, (0.0,)), "TEXTURE_COORD_2": (2, (0.0, 0.0)),
    "TEXTURE_COORD_3": (3, (0.0, 0.0, 0.0)), "TEXTURE_COORD_4": (4, (0.0, 0.0, 0.0, 1.0)),
}
MAP1_TARGETS = {getattr(C, f"GL_MAP1_{kind}"): kind for kind in _KINDS}
MAP2_TARGETS = {getattr(C, f"GL_MAP2_{kind}"): kind for kind in _KINDS}
COMPONENTS = {target: _KINDS[kind][0] for targets in (MAP1_TARGETS, MAP2_TARGETS)
              for target, kind in targets.items()}

f32 = np.float32


def _reciprocal_range(low: float, high: float) -> np.float32:
    """Mesa's map->du = 1.0F / (u2 - u1), in float."""
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        return f32(1.0) / (f32(high) - f32(low))


class Map1:
    """A one-dimensional map: `points` (order, components) float32 over [u1, u2]."""

    __slots__ = ("order", "u1", "u2", "du", "points")

    def __init__(self, u1: float, u2: float, points: np.ndarray):
        self.order = len(points)
        self.u1, self.u2 = f32(u1), f32(u2)
        self.du = _reciprocal_range(u1, u2)
        self.points = points

    @property
    def orders(self) -> tuple:
        return (self.order,)

    @property
    def domain(self) -> tuple:
        return (self.u1, self.u2)


class Map2:
    """A two-dimensional map: `points` (uorder, vorder, components) float32 over [u1, u2] x [v1, v2]."""

    __slots__ = ("uorder", "vorder", "u1", "u2", "du", "v1", "v2", "dv", "points")

    def __init__(self, u1: float, u2: float, v1: float, v2: float, points: np.ndarray):
        self.uorder, self.vorder = points.shape[:2]
        self.u1, self.u2, self.v1, self.v2 = f32(u1), f32(u2), f32(v1), f32(v2)
        self.du, self.dv = _reciprocal_range(u1, u2), _reciprocal_range(v1, v2)
        self.points = points

    @property
    def orders(self) -> tuple:
        return (self.uorder, self.vorder)

    @property
    def domain(self) -> tuple:
        return (self.u1, self.u2, self.v1, self.v2)


def initial_maps() -> dict:
    """target -> the map OpenGL starts with: order 1, domain [0, 1], the attribute's default."""
    maps = {}
    for target, kind in MAP1_TARGETS.items():
        maps[target] = Map1(0.0, 1.0, np.array([_KINDS[kind][1]], dtype=np.float32))
    for target, kind in MAP2_TARGETS.items():
        maps[target] = Map2(0.0, 1.0, 0.0, 1.0, np.array([[_KINDS[kind][1]]], dtype=np.float32))
    return maps


def grid1(state) -> tuple:
    """glMapGrid1's u1 and du = (u2 - u1) / un, in float as Mesa stores them."""
    u1, u2 = state.evaluators.grid1_domain
    un = state.evaluators.grid1_segments[0]
    with np.errstate(over="ignore", invalid="ignore"):
        return f32(u1), (f32(u2) - f32(u1)) / f32(un)


def grid2(state) -> tuple:
    """glMapGrid2's u1, du, v1, dv, in float as Mesa stores them."""
    u1, u2, v1, v2 = state.evaluators.grid2_domain
    un, vn = state.evaluators.grid2_segments
    with np.errstate(over="ignore", invalid="ignore"):
        return f32(u1), (f32(u2) - f32(u1)) / f32(un), f32(v1), (f32(v2) - f32(v1)) / f32(vn)
