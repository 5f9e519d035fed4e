"""The first call after which two engines part: ``python -m conformance bisect TRACE``.

The state at cut k is what the trace's first k calls leave: the colour, depth and stencil buffers
and the output records of those calls (query results, GL errors read by the trace's glGetError,
exceptions). Two engines agree at a cut when their buffers differ by at most the tolerance and
their records are equal (metrics.output_rows). The answer is the call k - 1 of the first cut k
where they disagree, while they agree at cut k - 1.

A prefix is replayed as a trace of its own in the pool's workers, both engines at once. A prefix
cut inside glBegin/glEnd or a display-list compile is closed there (glEnd, glEndList), then read.
The search goes in rounds: a replay reads the framebuffer (engines.snapshot) at up to
`checkpoints` evenly spaced cuts of the window that are outside any glBegin/glEnd or list compile,
and the window becomes the gap before the first cut that differs: each round divides it by about
that many. Records accumulate (a query's differing answer stays in every
longer prefix's records), but a picture can be overdrawn or cleared: a difference that appears
and is hidden again between two checkpoints of the first round is not seen; one that something
later hides is found as long as a checkpoint falls between (with --checkpoints at least the
trace's length the first round checks every cut). A mid-replay read cannot see the pending GL
error without taking it away from the trace, so the last steps replay each candidate prefix to its
end, where the replay's own final glGetError shows it: a binary search over the calls left in the
window (a glBegin/glEnd's vertices: the one that completes a differing triangle) or, where the
difference at its start was only a pending error, over the calls since the trace's last glGetError.
A buffer is compared once the trace has cleared it (a new context's contents are undefined).

At the call found, both engines replay the prefix again followed by the glGet queries of the state
groups the call touches (STATE_GROUPS, call_groups), and the values that differ are printed.
"""
from __future__ import annotations

import json
import os
import re
import sys
import tempfile
from concurrent.futures import Future
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import metrics
from .trace import Trace, TraceError, load

DEFAULT_CHECKPOINTS = 16
TIMEOUT_S = 300.0
GL_COMPILE, GL_COMPILE_AND_EXECUTE = 0x1300, 0x1301

Call = tuple[str, tuple]


# ---------------------------------------------------------------------------------------------
# where a prefix may be cut

def open_blocks(calls: list[Call]) -> list[tuple[bool, bool]]:
    """For each cut 0..len(calls): (inside glBegin/glEnd, inside a display-list compile). A glBegin
    with a mode that is no primitive, or inside another, opens nothing (GL_INVALID_ENUM or
    _OPERATION); likewise a glNewList with a bad mode or list 0, or inside another."""
    begin = compiling = False
    out = []
    for name, args in calls:
        out.append((begin, compiling))
        if name == "glBegin" and not begin and args and _int(args[0]) in range(10):
            begin = True
        elif name == "glEnd" and begin:
            begin = False
        elif name == "glNewList" and not begin and not compiling and len(args) >= 2 and \
                _int(args[0]) not in (None, 0) and _int(args[1]) in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
            compiling = True
        elif name == "glEndList" and compiling and not begin:
            compiling = False
    out.append((begin, compiling))
    return out


def _int(value):
    return int(value) if isinstance(value, (int, np.integer)) and not isinstance(value, bool) else None


def prefix_trace(trace: Trace, k: int, blocks: list[tuple[bool, bool]], tail: list[Call] = ()) -> Trace:
    """The first k calls as a trace, closed where they leave a glBegin or a list open, then `tail`."""
    begin, compiling = blocks[k]
    closers = [("glEnd", ())] * begin + [("glEndList", ())] * compiling
    return Trace(trace.scene, trace.feature, trace.width, trace.height,
                 list(trace.calls[:k]) + closers + list(tail), dict(trace.framebuffer))


def spread(cuts: list[int], count: int) -> list[int]:
    """`count` of `cuts` (sorted) evenly spaced, the last included (all when there are fewer)."""
    if count <= 0:
        return []
    if len(cuts) <= count:
        return list(cuts)
    step = len(cuts) / count
    return sorted({cuts[min(len(cuts) - 1, round((i + 1) * step) - 1)] for i in range(count)})


# ---------------------------------------------------------------------------------------------
# comparing two engines at a cut

@dataclass
class Difference:
    """How two engines' states at one cut differ (false when they agree)."""
    colour: int = 0              # pixels whose largest channel difference exceeds the tolerance
    colour_max: int = 0
    depth: int = 0               # pixels whose depths (24-bit units) differ by more than it
    depth_max: int = 0
    stencil: int = 0             # pixels whose stencil values differ
    output: dict | None = None   # the first differing output row (metrics.output_rows)
    failure: str | None = None   # an engine's replay failed
    pending_at: int | None = None    # the index of the replay's own closing glGetError

    def __bool__(self) -> bool:
        return bool(self.colour or self.depth or self.stencil or self.output or self.failure)

    def describe(self, engine: str, against: str) -> str:
        parts = []
        if self.failure:
            parts.append(self.failure)
        if self.colour:
            parts.append(f"colour differs in {self.colour} pixels (largest channel difference {self.colour_max})")
        if self.depth:
            parts.append(f"depth in {self.depth} pixels (largest {self.depth_max} units of 2^-24)")
        if self.stencil:
            parts.append(f"stencil in {self.stencil} pixels")
        if self.output and self.output["index"] == self.pending_at:
            from .fuzz import ERROR_NAMES
            row = self.output
            names = [ERROR_NAMES.get(r.get("value"), metrics.describe_output(r)) for r in (row["test"], row["ref"])]
            parts.append(f"pending GL error {engine} {names[0]}, {against} {names[1]}")
        elif self.output:
            row = self.output
            parts.append(f"output of call {row['index']} {row['call']}: {engine} "
                         f"{metrics.describe_output(row['test'])}, {against} {metrics.describe_output(row['ref'])}")
        return "; ".join(parts) or "no difference"


GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT = 0x4000, 0x100, 0x400
BUFFER_BITS = {"colour": GL_COLOR_BUFFER_BIT, "depth": GL_DEPTH_BUFFER_BIT, "stencil": GL_STENCIL_BUFFER_BIT}


def cleared_buffers(calls: list[Call]) -> list[int]:
    """For each cut, the glClear bits of the calls before it: a buffer is compared only once the
    trace has cleared it (a new context's contents are undefined, and engines differ there)."""
    out, mask = [0], 0
    for name, args in calls:
        if name == "glClear" and args and _int(args[0]) is not None:
            mask |= _int(args[0])
        out.append(mask)
    return out


@dataclass(frozen=True)
class Tolerance:
    """What counts as agreement: colour channels and depths (24-bit units) within these, and the
    buffers (glClear bits) compared at all."""
    colour: int = 0
    depth: int = 0
    buffers: int = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT


def compare_state(test: tuple, ref: tuple, test_outputs: list, ref_outputs: list, tolerance: Tolerance,
                  before: int | None, cleared: int = ~0) -> Difference:
    """Two snapshots (colour, depth, stencil) of the `cleared` buffers (glClear bits) and the
    records of calls before `before` (None: all)."""
    cleared &= tolerance.buffers
    diff = Difference()
    if cleared & GL_COLOR_BUFFER_BIT:
        colour = metrics.channel_diff(test[0], ref[0]).astype(np.int32)
        diff.colour, diff.colour_max = int((colour > tolerance.colour).sum()), int(colour.max(initial=0))
    if cleared & GL_DEPTH_BUFFER_BIT:
        depth = np.abs(test[1].astype(np.int64) - ref[1].astype(np.int64))
        diff.depth, diff.depth_max = int((depth > tolerance.depth).sum()), int(depth.max(initial=0))
    if cleared & GL_STENCIL_BUFFER_BIT:
        diff.stencil = int((test[2] != ref[2]).sum())
    keep = (lambda r: True) if before is None else (lambda r: (r.get("index") or 0) < before)
    rows = metrics.output_rows([r for r in test_outputs if keep(r)], [r for r in ref_outputs if keep(r)])
    diff.output = next((row for row in rows if not row["match"]), None)
    return diff


class Inconclusive(RuntimeError):
    """The search cannot go on: a prefix that differed on one replay agreed on another, or a
    replay ran past the timeout (a hang, or a first replay still compiling kernels)."""


@dataclass
class Point:
    """One cut as both engines left it."""
    cut: int
    difference: Difference
    snapshots: tuple = ()        # (the engine's, the other's) (colour, depth, stencil)


# ---------------------------------------------------------------------------------------------
# the search

@dataclass
class Result:
    trace: Trace
    engine: str
    against: str
    cut: int | None = None                 # None: the engines agree at every cut looked at
    point: Point | None = None             # the state at that cut
    replays: int = 0                       # prefix replays per engine
    checked: int = 0                       # cuts compared
    cuts: int = 0                          # cuts outside glBegin/glEnd and list compiles
    state: list[dict] = field(default_factory=list)    # the queried state after the call
    groups: list[str] = field(default_factory=list)
    state_error: str | None = None         # why the state could not be read

    @property
    def index(self) -> int | None:
        return None if self.cut is None else self.cut - 1


class Bisector:
    def __init__(self, pool, trace: Trace, engine: str, against: str, work_dir: Path,
                 tolerance: Tolerance = Tolerance(), checkpoints: int = DEFAULT_CHECKPOINTS,
                 timeout_s: float = TIMEOUT_S):
        self.pool, self.trace, self.engine, self.against = pool, trace, engine, against
        self.work_dir, self.tolerance = Path(work_dir), tolerance
        # at least one mid-replay read besides the end, or a round could not narrow the window
        self.checkpoints, self.timeout_s = max(2, checkpoints), timeout_s
        self.blocks = open_blocks(trace.calls)
        self.cleared = cleared_buffers(trace.calls)
        # a new context's buffers are undefined (engines differ there): the search starts after call 0
        self.cuts = [k for k, (begin, compiling) in enumerate(self.blocks) if k and not begin and not compiling]
        self.replays = 0
        self.checked: set[int] = set()      # the cuts compared so far

    # -- replays ----------------------------------------------------------------------------------

    def replay(self, k: int, checkpoints: list[int] = (), tail: list[Call] = ()) -> tuple:
        """Both engines' EngineRuns of the first k calls (closed, then `tail`), each with its
        snapshots at `checkpoints` (cuts below k outside any block) and at the end, and the marks."""
        from .runner import engine_run

        prefix = prefix_trace(self.trace, k, self.blocks, tail)
        self.replays += 1
        path = self.work_dir / f"prefix{self.replays}.jsonl"
        prefix.save(path)
        marks = sorted(set(checkpoints)) + [len(prefix.calls)]
        futures = {e: self.pool.submit(e, str(path), str(self.work_dir / f"prefix{self.replays}.{e}.npz"), 0,
                                       self.timeout_s, marks) for e in (self.engine, self.against)}
        runs = []
        for engine, future in futures.items():
            try:
                reply = future.result()
            except Exception as exc:
                reply = {"ok": False, "error": f"{type(exc).__name__}: {exc}"}
            runs.append((engine_run(engine, reply), reply.get("snapshots") or []))
        return runs[0], runs[1], marks

    def points(self, k: int, checkpoints: list[int] = ()) -> list[Point]:
        """The state at each checkpoint and at cut k (the last point), compared. A replay that
        fails on one engine only (a crash, an exception outside any call) differs at cut k, and
        says nothing about its checkpoints: it gives only that point."""
        (test, test_snaps), (ref, ref_snaps), marks = self.replay(k, checkpoints)
        for run in (test, ref):
            if run.failure == "timeout":
                raise Inconclusive(f"{run.engine} ran past the {self.timeout_s:g} s timeout replaying the first {k} "
                                   "calls (raise --timeout: a first replay compiles kernels)")
        if not (test.ok and ref.ok):
            same = not test.ok and not ref.ok and test.failure == ref.failure
            failed = "; ".join(f"{r.engine} failed ({r.failure}): {(r.error or '').strip().splitlines()[-1][:200]}"
                               for r in (test, ref) if not r.ok)
            return [Point(k, Difference() if same else Difference(failure=failed))]
        out = []
        for j, mark in enumerate(marks):
            terminal = j == len(marks) - 1
            pair = (test_snaps[j], ref_snaps[j])
            difference = compare_state(*pair, test.outputs, ref.outputs, self.tolerance,
                                       None if terminal else mark, self.cleared[k if terminal else mark])
            difference.pending_at = mark if terminal else None
            out.append(Point(k if terminal else mark, difference, pair))
        return out

    def at(self, k: int) -> Point:
        """The state at cut k from a replay that ends there (pending errors included)."""
        return self.points(k)[-1]

    # -- search -----------------------------------------------------------------------------------

    def run(self) -> Result:
        result = Result(self.trace, self.engine, self.against, cuts=len(self.cuts))
        n = len(self.trace.calls)
        lo, hi, hi_point = 0, n, None
        while True:
            inner = [c for c in self.cuts if lo < c < hi]
            if hi_point is not None and not inner:
                break
            sample = spread(inner, self.checkpoints - 1)
            self.checked.update(sample + [hi])
            points = self.points(hi, sample)
            found = next((j for j, p in enumerate(points) if p.difference), None)
            if found is None:
                if hi_point is None:         # the whole trace, every checkpoint: no difference
                    result.replays, result.checked = self.replays, len(self.checked)
                    return result
                raise Inconclusive(f"cut {hi} differed once and not on a second replay: "
                                       "an engine is not deterministic")
            hi_point = points[found]
            hi = hi_point.cut
            lo = points[found - 1].cut if found else lo
            if hi_point.difference.failure:      # no checkpoints from a failed replay: bisect by ends
                break
        if lo > 0:
            lo_point = self.at(lo)
            if lo_point.difference:
                # only a pending error differed there: the flag was clear after the last glGetError
                hi, hi_point = lo, lo_point
                lo = self._last_error_read(lo)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            point = self.at(mid)
            self.checked.add(mid)
            if point.difference:
                hi, hi_point = mid, point
            else:
                lo = mid
        result.cut, result.point, result.replays, result.checked = hi, hi_point, self.replays, len(self.checked)
        return result

    def _last_error_read(self, before: int) -> int:
        """The cut just after the last glGetError among the calls before cut `before` (0: none)."""
        for i in range(before - 1, -1, -1):
            if self.trace.calls[i][0] == "glGetError":
                return i + 1
        return 0

    # -- the state at the call --------------------------------------------------------------------

    def state(self, result: Result) -> None:
        """Replay the prefix through the call found, then the glGet queries of the state groups the
        call touches, and keep each query's two answers."""
        name, args = self.trace.calls[result.index]
        result.groups = call_groups(name, args)
        queries = [query for group in result.groups for query in group_queries(group)]
        if not queries:
            return
        tail = [("glGetError", ())] + [(call, qargs) for _, call, qargs, _ in queries]
        (test, _), (ref, _), _ = self.replay(result.cut, tail=tail)
        if not (test.ok and ref.ok):
            result.state_error = "; ".join(f"{r.engine} failed ({r.failure})" for r in (test, ref) if not r.ok)
            return
        first = len(prefix_trace(self.trace, result.cut, self.blocks).calls) + 1
        answers = {}
        for side, run in (("test", test), ("ref", ref)):
            for record in run.outputs:
                if first <= (record.get("index") or 0) < first + len(queries):
                    answers.setdefault(record["index"], {})[side] = record
        for i, (group, _, _, label) in enumerate(queries):
            pair = answers.get(first + i, {})
            t, r = pair.get("test"), pair.get("ref")
            equal = t is not None and r is not None and metrics.output_key(t) == metrics.output_key(r)
            result.state.append({"group": group, "query": label, "equal": equal,
                                 "test": metrics.describe_output(t), "ref": metrics.describe_output(r)})


# ---------------------------------------------------------------------------------------------
# state groups: which glGet queries describe the state a call touches

# Each entry: "f:NAME" glGetFloatv, "i:NAME" glGetIntegerv, "e:NAME" glIsEnabled,
# "light:PNAME" glGetLightfv of every light, "material:PNAME" glGetMaterialfv of both faces,
# "tex:PNAME" glGetTexParameteriv(GL_TEXTURE_2D), "env:PNAME" glGetTexEnviv(GL_TEXTURE_ENV).
STATE_GROUPS = {
    "current": ("f:GL_CURRENT_COLOR", "f:GL_CURRENT_SECONDARY_COLOR", "f:GL_CURRENT_NORMAL",
                "f:GL_CURRENT_TEXTURE_COORDS", "f:GL_CURRENT_FOG_COORD", "i:GL_EDGE_FLAG",
                "f:GL_CURRENT_RASTER_POSITION", "i:GL_CURRENT_RASTER_POSITION_VALID",
                "f:GL_CURRENT_RASTER_COLOR", "f:GL_CURRENT_RASTER_DISTANCE"),
    "transform": ("i:GL_MATRIX_MODE", "f:GL_MODELVIEW_MATRIX", "f:GL_PROJECTION_MATRIX",
                  "f:GL_TEXTURE_MATRIX", "i:GL_MODELVIEW_STACK_DEPTH", "i:GL_PROJECTION_STACK_DEPTH",
                  "e:GL_NORMALIZE", "e:GL_RESCALE_NORMAL", *(f"e:GL_CLIP_PLANE{i}" for i in range(6))),
    "viewport": ("i:GL_VIEWPORT", "f:GL_DEPTH_RANGE"),
    "colour buffer": ("f:GL_COLOR_CLEAR_VALUE", "i:GL_COLOR_WRITEMASK", "i:GL_DRAW_BUFFER",
                      "e:GL_ALPHA_TEST", "i:GL_ALPHA_TEST_FUNC", "f:GL_ALPHA_TEST_REF", "e:GL_BLEND",
                      "i:GL_BLEND_SRC_RGB", "i:GL_BLEND_DST_RGB", "i:GL_BLEND_SRC_ALPHA",
                      "i:GL_BLEND_DST_ALPHA", "i:GL_BLEND_EQUATION_RGB", "f:GL_BLEND_COLOR",
                      "e:GL_COLOR_LOGIC_OP", "i:GL_LOGIC_OP_MODE", "e:GL_DITHER"),
    "depth": ("e:GL_DEPTH_TEST", "i:GL_DEPTH_FUNC", "i:GL_DEPTH_WRITEMASK", "f:GL_DEPTH_CLEAR_VALUE"),
    "stencil": ("e:GL_STENCIL_TEST", "i:GL_STENCIL_FUNC", "i:GL_STENCIL_REF", "i:GL_STENCIL_VALUE_MASK",
                "i:GL_STENCIL_WRITEMASK", "i:GL_STENCIL_FAIL", "i:GL_STENCIL_PASS_DEPTH_FAIL",
                "i:GL_STENCIL_PASS_DEPTH_PASS", "i:GL_STENCIL_CLEAR_VALUE"),
    "lighting": ("e:GL_LIGHTING", "i:GL_SHADE_MODEL", "f:GL_LIGHT_MODEL_AMBIENT", "i:GL_LIGHT_MODEL_TWO_SIDE",
                 "i:GL_LIGHT_MODEL_LOCAL_VIEWER", "i:GL_LIGHT_MODEL_COLOR_CONTROL", "e:GL_COLOR_MATERIAL",
                 "i:GL_COLOR_MATERIAL_FACE", "i:GL_COLOR_MATERIAL_PARAMETER",
                 *(f"e:GL_LIGHT{i}" for i in range(8)), "light:GL_AMBIENT", "light:GL_DIFFUSE",
                 "light:GL_SPECULAR", "light:GL_POSITION", "material:GL_AMBIENT", "material:GL_DIFFUSE",
                 "material:GL_SPECULAR", "material:GL_EMISSION", "material:GL_SHININESS"),
    "fog": ("e:GL_FOG", "i:GL_FOG_MODE", "f:GL_FOG_DENSITY", "f:GL_FOG_START", "f:GL_FOG_END",
            "f:GL_FOG_COLOR", "i:GL_FOG_COORD_SRC"),
    "polygon": ("i:GL_POLYGON_MODE", "e:GL_CULL_FACE", "i:GL_CULL_FACE_MODE", "i:GL_FRONT_FACE",
                "f:GL_POLYGON_OFFSET_FACTOR", "f:GL_POLYGON_OFFSET_UNITS", "e:GL_POLYGON_OFFSET_FILL",
                "e:GL_POLYGON_OFFSET_LINE", "e:GL_POLYGON_OFFSET_POINT", "e:GL_POLYGON_STIPPLE",
                "e:GL_POLYGON_SMOOTH"),
    "line": ("f:GL_LINE_WIDTH", "e:GL_LINE_SMOOTH", "e:GL_LINE_STIPPLE", "i:GL_LINE_STIPPLE_PATTERN",
             "i:GL_LINE_STIPPLE_REPEAT"),
    "point": ("f:GL_POINT_SIZE", "e:GL_POINT_SMOOTH", "f:GL_POINT_SIZE_MIN", "f:GL_POINT_SIZE_MAX",
              "f:GL_POINT_DISTANCE_ATTENUATION"),
    "scissor": ("e:GL_SCISSOR_TEST", "i:GL_SCISSOR_BOX"),
    "pixels": ("i:GL_READ_BUFFER", "i:GL_UNPACK_ALIGNMENT", "i:GL_UNPACK_ROW_LENGTH", "i:GL_UNPACK_SKIP_ROWS",
               "i:GL_UNPACK_SKIP_PIXELS", "i:GL_UNPACK_SWAP_BYTES", "i:GL_UNPACK_LSB_FIRST",
               "i:GL_PACK_ALIGNMENT", "i:GL_PACK_ROW_LENGTH", "i:GL_MAP_COLOR", "i:GL_MAP_STENCIL",
               "i:GL_INDEX_SHIFT", "i:GL_INDEX_OFFSET", "f:GL_RED_SCALE", "f:GL_RED_BIAS", "f:GL_GREEN_SCALE",
               "f:GL_GREEN_BIAS", "f:GL_BLUE_SCALE", "f:GL_BLUE_BIAS", "f:GL_ALPHA_SCALE", "f:GL_ALPHA_BIAS",
               "f:GL_DEPTH_SCALE", "f:GL_DEPTH_BIAS", "f:GL_ZOOM_X", "f:GL_ZOOM_Y"),
    "texture": ("i:GL_ACTIVE_TEXTURE", "e:GL_TEXTURE_1D", "e:GL_TEXTURE_2D", "e:GL_TEXTURE_3D",
                "e:GL_TEXTURE_CUBE_MAP", "i:GL_TEXTURE_BINDING_2D", "tex:GL_TEXTURE_MIN_FILTER",
                "tex:GL_TEXTURE_MAG_FILTER", "tex:GL_TEXTURE_WRAP_S", "tex:GL_TEXTURE_WRAP_T",
                "env:GL_TEXTURE_ENV_MODE", "e:GL_TEXTURE_GEN_S", "e:GL_TEXTURE_GEN_T", "e:GL_TEXTURE_GEN_R",
                "e:GL_TEXTURE_GEN_Q"),
    "arrays": ("i:GL_CLIENT_ACTIVE_TEXTURE", "e:GL_VERTEX_ARRAY", "i:GL_VERTEX_ARRAY_SIZE",
               "i:GL_VERTEX_ARRAY_TYPE", "i:GL_VERTEX_ARRAY_STRIDE", "e:GL_COLOR_ARRAY", "i:GL_COLOR_ARRAY_SIZE",
               "i:GL_COLOR_ARRAY_TYPE", "i:GL_COLOR_ARRAY_STRIDE", "e:GL_NORMAL_ARRAY", "i:GL_NORMAL_ARRAY_TYPE",
               "i:GL_NORMAL_ARRAY_STRIDE", "e:GL_TEXTURE_COORD_ARRAY", "i:GL_TEXTURE_COORD_ARRAY_SIZE",
               "i:GL_TEXTURE_COORD_ARRAY_TYPE", "e:GL_EDGE_FLAG_ARRAY"),
    "lists": ("i:GL_LIST_BASE", "i:GL_LIST_INDEX", "i:GL_LIST_MODE"),
    "render mode": ("i:GL_RENDER_MODE", "i:GL_NAME_STACK_DEPTH"),
    "stacks": ("i:GL_ATTRIB_STACK_DEPTH", "i:GL_CLIENT_ATTRIB_STACK_DEPTH", "i:GL_MODELVIEW_STACK_DEPTH",
               "i:GL_PROJECTION_STACK_DEPTH"),
    "hints": ("i:GL_PERSPECTIVE_CORRECTION_HINT", "i:GL_POINT_SMOOTH_HINT", "i:GL_LINE_SMOOTH_HINT",
              "i:GL_POLYGON_SMOOTH_HINT", "i:GL_FOG_HINT", "i:GL_GENERATE_MIPMAP_HINT"),
}
# What a draw reads: the groups a difference in drawing comes from.
DRAW_GROUPS = ("current", "transform", "viewport", "colour buffer", "depth", "stencil", "lighting", "fog",
               "polygon", "line", "point", "scissor", "texture")
CALL_GROUPS = (   # (regular expression over the call name, groups), the first match wins
    (r"glVertex|glEnd$|glBegin$|glDraw(Arrays|Elements|RangeElements)|glMultiDraw|glArrayElement|glRect"
     r"|glCallLists?$|glEval(Mesh|Point|Coord)|glu(Sphere|Cylinder|Disk|PartialDisk|Tess|NurbsSurface|NurbsCurve"
     r"|EndSurface|EndCurve)|glut(Solid|Wire|Bitmap|Stroke)", DRAW_GROUPS),
    (r"glBitmap|glDrawPixels|glCopyPixels", ("current", "pixels", *DRAW_GROUPS[3:])),
    (r"glClear$|glAccum$", ("colour buffer", "depth", "stencil", "scissor")),
    (r"glColor(?!Mask|Material|Pointer)|glNormal(?!Pointer)|glTexCoord(?!Pointer)|glMultiTexCoord"
     r"|glSecondaryColor(?!Pointer)|glRasterPos|glWindowPos|glEdgeFlag(?!Pointer)|glFogCoord(?!Pointer)|glIndex",
     ("current",)),
    (r"glMatrixMode|glLoadIdentity|glLoadMatrix|glMultMatrix|glLoadTranspose|glMultTranspose|glRotate"
     r"|glTranslate|glScale|glOrtho|glFrustum|glPushMatrix|glPopMatrix|glClipPlane|gluPerspective|gluLookAt"
     r"|gluOrtho2D|gluPickMatrix", ("transform",)),
    (r"glViewport|glDepthRange", ("viewport",)),
    (r"glLight|glMaterial|glColorMaterial|glShadeModel", ("lighting",)),
    (r"glFog", ("fog",)),
    (r"glBlend|glAlphaFunc|glLogicOp|glColorMask|glClearColor|glDrawBuffer", ("colour buffer",)),
    (r"glDepthFunc|glDepthMask|glClearDepth", ("depth",)),
    (r"glStencil|glClearStencil", ("stencil",)),
    (r"glPolygon|glCullFace|glFrontFace", ("polygon",)),
    (r"glLine", ("line",)),
    (r"glPoint", ("point",)),
    (r"glScissor", ("scissor",)),
    (r"glPixel|glReadBuffer|glReadPixels", ("pixels",)),
    (r"glTex|glBindTexture|glActiveTexture|glCopyTex|glDeleteTextures|gluBuild", ("texture",)),
    (r"Pointer$|ClientState|glInterleavedArrays|glClientActiveTexture", ("arrays",)),
    (r"glPushClientAttrib|glPopClientAttrib", ("arrays", "pixels", "stacks")),
    (r"glNewList|glEndList|glListBase|glDeleteLists|glGenLists", ("lists",)),
    (r"glRenderMode|glSelectBuffer|glFeedbackBuffer|glInitNames|glPushName|glPopName|glLoadName|glPassThrough",
     ("render mode",)),
    (r"glHint", ("hints",)),
)
# glPushAttrib/glPopAttrib: mask bit -> groups
ATTRIB_BITS = {0x1: ("current",), 0x2: ("point",), 0x4: ("line",), 0x8: ("polygon",), 0x10: ("polygon",),
               0x20: ("pixels",), 0x40: ("lighting",), 0x80: ("fog",), 0x100: ("depth",), 0x400: ("stencil",),
               0x800: ("viewport",), 0x1000: ("transform",), 0x2000: ("enables",), 0x4000: ("colour buffer",),
               0x8000: ("hints",), 0x20000: ("lists",), 0x40000: ("texture",), 0x80000: ("scissor",)}


def _constants():
    from softrender import constants
    return constants


def _enum_value(name: str) -> int | None:
    return getattr(_constants(), name, None)


def call_groups(name: str, args: tuple) -> list[str]:
    """The state groups call `name(args)` sets or reads."""
    value = _int(args[0]) if args else None
    if name in ("glEnable", "glDisable", "glIsEnabled", "glEnableClientState", "glDisableClientState"):
        groups = [g for g, entries in STATE_GROUPS.items()
                  if any(e.startswith("e:") and _enum_value(e[2:]) == value for e in entries)]
        return groups or ["enables"]
    if name.startswith("glGet") and value is not None:
        groups = [g for g, entries in STATE_GROUPS.items() if any(_enum_value(e.partition(":")[2]) == value
                                                                   for e in entries)]
        if groups:
            return groups
    if name in ("glPushAttrib", "glPopAttrib"):
        mask = value if value is not None else 0
        groups = [g for bit, gs in ATTRIB_BITS.items() if mask & bit for g in gs]
        return list(dict.fromkeys(groups + ["stacks"]))
    for pattern, groups in CALL_GROUPS:
        if re.match(pattern, name):
            return list(groups)
    return []


def group_queries(group: str) -> list[tuple[str, str, tuple, str]]:
    """(group, call, args, label) of every query in `group`; "enables" is every glIsEnabled of
    them all."""
    C = _constants()
    entries = STATE_GROUPS.get(group, ())
    if group == "enables":
        entries = [e for es in STATE_GROUPS.values() for e in es if e.startswith("e:")]
    out = []
    for entry in dict.fromkeys(entries):
        kind, _, pname = entry.partition(":")
        value = getattr(C, pname, None)
        if value is None:
            continue
        if kind == "light":
            out += [(group, "glGetLightfv", (C.GL_LIGHT0 + i, value), f"glGetLightfv(GL_LIGHT{i}, {pname})")
                    for i in range(8)]
        elif kind == "material":
            out += [(group, "glGetMaterialfv", (getattr(C, face), value), f"glGetMaterialfv({face}, {pname})")
                    for face in ("GL_FRONT", "GL_BACK")]
        elif kind == "tex":
            out.append((group, "glGetTexParameteriv", (C.GL_TEXTURE_2D, value),
                        f"glGetTexParameteriv(GL_TEXTURE_2D, {pname})"))
        elif kind == "env":
            out.append((group, "glGetTexEnviv", (C.GL_TEXTURE_ENV, value), f"glGetTexEnviv(GL_TEXTURE_ENV, {pname})"))
        else:
            call = {"f": "glGetFloatv", "i": "glGetIntegerv", "e": "glIsEnabled"}[kind]
            out.append((group, call, (value,), f"{call}({pname})"))
    return out


def call_text(name: str, args: tuple, limit: int = 100) -> str:
    """A call as a person reads it: enumerants by name where the fuzzer's reproducers name them,
    arrays and byte strings by their size."""
    from .fuzz import _enum_literal

    parts = []
    for position, a in enumerate(args):
        if isinstance(a, np.ndarray):
            parts.append(f"<{a.dtype} array {'x'.join(map(str, a.shape))}>")
        elif isinstance(a, (bytes, bytearray)):
            parts.append(f"<{len(a)} bytes>")
        else:
            parts.append(_enum_literal(name, position, a).removeprefix("gl."))
    text = f"{name}({', '.join(parts)})"
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ---------------------------------------------------------------------------------------------
# the command

def line_numbers(path: Path) -> list[int]:
    """The file line (1-based) of each call: the header is line 1, blank lines hold no call."""
    numbers = []
    with open(path) as f:
        for number, line in enumerate(f, start=1):
            if number > 1 and line.strip():
                numbers.append(number)
    return numbers


def bisect(pool, trace_path: str | Path, engine: str = "softrender", against: str = "llvmpipe",
           tolerance: Tolerance = Tolerance(), checkpoints: int = DEFAULT_CHECKPOINTS, timeout_s: float = TIMEOUT_S,
           with_state: bool = True) -> Result:
    """Load `trace_path` (TraceError when damaged) and find its first divergent call."""
    trace = load(trace_path)
    with tempfile.TemporaryDirectory(prefix="conformance-bisect-") as tmp:
        bisector = Bisector(pool, trace, engine, against, Path(tmp), tolerance, checkpoints, timeout_s)
        result = bisector.run()
        if result.cut and with_state:
            bisector.state(result)
    return result


def report_lines(result: Result, trace_path: Path) -> list[str]:
    """What the command prints."""
    trace, engine, against = result.trace, result.engine, result.against
    n = len(trace.calls)
    if result.cut is None:
        looked = ("every cut" if result.checked >= result.cuts else
                  f"{result.checked} of the {result.cuts} cuts")
        cleared = cleared_buffers(trace.calls)[-1]
        never = [name for name, bit in BUFFER_BITS.items() if not cleared & bit]
        replays = f"{result.replays} replay{'s' if result.replays != 1 else ''} each"
        return [f"{trace_path}: {engine} and {against} never differ: at {looked} outside glBegin/glEnd and list "
                f"compiles ({n} calls, {replays}), colour, depth and stencil within the tolerance and errors and "
                "query results equal" + (f" ({' and '.join(never)} not compared: the trace never clears it)"
                                         if never else "")]
    difference = result.point.difference.describe(engine, against)
    index = result.index
    name, args = trace.calls[index]
    line = line_numbers(trace_path)[index]
    lines = [f"{trace_path}:{line}: first divergent call #{index} {call_text(name, args)}"]
    blocks = open_blocks(trace.calls)
    begin, compiling = blocks[index + 1]
    if begin or (name == "glEnd" and blocks[index][0]):
        start = max(i for i in range(index + 1) if trace.calls[i][0] == "glBegin" and not blocks[i][0])
        lines.append(f"  inside the glBegin/glEnd of call #{start}" +
                     (" (the prefix is closed with glEnd after it)" if begin else ""))
    if compiling:
        start = max(i for i in range(index + 1) if trace.calls[i][0] == "glNewList" and not blocks[i][1])
        lines.append(f"  inside the display list compiled from call #{start} (closed with glEndList after it)")
    lines.append(f"  after it: {difference}")
    lines.append(f"  before it the engines agree; {result.replays} prefix replays each, of {n} calls")
    if result.state_error:
        lines.append(f"  state after it ({', '.join(result.groups)}) not read: {result.state_error}")
    elif result.groups:
        differing = [row for row in result.state if not row["equal"]]
        lines.append(f"  state after it ({', '.join(result.groups)}): {len(differing)} of {len(result.state)} "
                     f"queried values differ")
        for row in differing:
            lines.append(f"    {row['query']}: {engine} {row['test']}, {against} {row['ref']}")
    return lines


def write_outputs(result: Result, out: Path) -> dict[str, str]:
    """The two images at the divergent cut, their difference (PNG) and bisect.json."""
    from . import report

    out.mkdir(parents=True, exist_ok=True)
    files = {}
    if result.point is not None and result.point.snapshots:
        (test_colour, test_depth, _), (ref_colour, ref_depth, _) = result.point.snapshots
        factor = report.scale_factor(*test_colour.shape[:2])
        for engine, image in ((result.engine, test_colour), (result.against, ref_colour)):
            files[engine] = str(report.save_png(image, out / f"{engine}.png", factor))
        files["diff"] = str(report.save_png(report.diff_heatmap(metrics.channel_diff(test_colour, ref_colour)),
                                            out / "diff.png", factor))
        if result.point.difference.depth:
            depth = np.minimum(np.abs(test_depth.astype(np.int64) - ref_depth.astype(np.int64)), 255)
            files["depth_diff"] = str(report.save_png(report.diff_heatmap(depth.astype(np.uint8)),
                                                      out / "depth-diff.png", factor))
    (out / "bisect.json").write_text(json.dumps(summary(result, files), indent=1, default=str))
    files["json"] = str(out / "bisect.json")
    return files


def summary(result: Result, files: dict[str, str], relative_to: Path | None = None) -> dict:
    """The result as bisect.json holds it (file paths relative to `relative_to` when given)."""
    def rel(path: str) -> str:
        return os.path.relpath(path, relative_to) if relative_to else path

    index = result.index
    return {"engine": result.engine, "against": result.against, "calls": len(result.trace.calls),
            "replays": result.replays, "index": index,
            "call": call_text(*result.trace.calls[index]) if index is not None and index >= 0 else None,
            "difference": result.point.difference.describe(result.engine, result.against) if result.point else None,
            "groups": result.groups, "state_queried": len(result.state),
            "state": [row for row in result.state if not row["equal"]],       # the values that differ
            "images": {kind: rel(path) for kind, path in files.items() if kind != "json"}}


def main(args) -> int:
    """Exit status 0: the engines agree; 1: they part (the call is printed); 2: bad usage or trace."""
    from .cli import UsageError
    from .pool import EnginePool

    if args.engine == args.against:
        raise UsageError("--engine and --against name the same engine")
    if min(args.tolerance, args.depth_tolerance) < 0 or args.checkpoints < 2:
        raise UsageError("tolerances must not be negative and --checkpoints must be at least 2")
    ignored = sum(BUFFER_BITS[b] for b in set(args.ignore))
    tolerance = Tolerance(args.tolerance, args.depth_tolerance, Tolerance().buffers & ~ignored)
    path = Path(args.trace)
    try:
        load(path)                  # a damaged trace is reported before any worker starts
    except TraceError as exc:
        raise UsageError(str(exc)) from None
    with EnginePool([args.engine, args.against], timeout_s=args.timeout) as pool:
        try:
            result = bisect(pool, path, args.engine, args.against, tolerance, args.checkpoints, args.timeout)
        except Inconclusive as exc:
            print(f"error: {path}: {exc}", file=sys.stderr)
            return 1
    for line in report_lines(result, path):
        print(line)
    if result.cut is None:
        return 0
    files = write_outputs(result, Path(args.out))
    images = [files[k] for k in files if k != "json"]
    print(f"  images: {', '.join(images)}; summary: {files['json']}" if images else f"  summary: {files['json']}")
    return 1


def scene_tolerance(scene) -> tuple[Tolerance, tuple[str, ...]]:
    """Agreement as a scene's default pass rule sees it: channel differences of 1 (the rule counts
    only larger ones), the rule's depth difference, depth left out where the scene does not compare
    it; and the buffers left out, by name."""
    ignore = () if scene.compare_depth else ("depth",)
    depth = int(scene.rule.get("depth_max_diff", 0)) if scene.compare_depth else 0
    buffers = Tolerance().buffers & ~sum(BUFFER_BITS[b] for b in ignore)
    return Tolerance(1, depth, buffers), ignore


def command(trace_path: str, engine: str = "softrender", against: str = "llvmpipe",
            tolerance: Tolerance = Tolerance(), ignore: tuple[str, ...] = ()) -> str:
    """The command line that bisects a trace with these settings (what a report shows)."""
    words = ["python -m conformance bisect", str(trace_path)]
    words += [f"--engine {engine}"] * (engine != "softrender") + [f"--against {against}"] * (against != "llvmpipe")
    words += [f"--tolerance {tolerance.colour}"] * bool(tolerance.colour)
    words += [f"--depth-tolerance {tolerance.depth}"] * bool(tolerance.depth)
    words += [f"--ignore {buffer}" for buffer in ignore]
    return " ".join(words)


def bisect_failing(results, pool, out_dir: Path, checkpoints: int = DEFAULT_CHECKPOINTS) -> None:
    """For each failing scene whose engines both rendered, the bisect result (`result.bisect`: the
    call, the difference, the differing state and the images under out_dir/bisect/SCENE/)."""
    for scene_result in results:
        runs = [scene_result.runs.get(e) for e in (scene_result.test_engine, scene_result.reference)]
        if scene_result.passed or scene_result.trace_path is None or not all(r is not None and r.ok for r in runs):
            continue
        tolerance, _ = scene_tolerance(scene_result.scene)
        try:
            found = bisect(pool, scene_result.trace_path, scene_result.test_engine, scene_result.reference,
                           tolerance, checkpoints)
        except Exception as exc:           # the matrix's report must not be lost to one scene
            scene_result.bisect = {"error": f"{type(exc).__name__}: {exc}"}
            continue
        scene_result.bisect = summary(found, write_outputs(found, Path(out_dir) / "bisect" / scene_result.name)
                                      if found.cut else {}, Path(out_dir))
