"""Primitive assembly: a glBegin mode and a vertex count -> point, line and triangle index lists.

Each primitive also names its provoking vertex, whose colour a flat-shaded primitive takes: the
last vertex of each line, triangle and quad; the first vertex of a GL_POLYGON. Quads and polygons
are split into triangles fanned from their first vertex, as Mesa splits them (this decides how a
smooth colour runs across a non-planar quad). Mesa splits GL_QUADS the other way, (a, b, d) and
(b, c, d), for every quad of a draw in which any vertex needs clipping (its draw module decomposes
quads differently there), for every glDrawElements of GL_QUADS and for all quads under flat
shading (where both halves must end on the quad's provoking vertex); `Primitives.resplit_quads`
does the same. In a draw that needs clipping, a GL_QUAD_STRIP quad v0 v1 v2 v3 keeps its diagonal
but its halves come as (v2, v0, v3) then (v0, v1, v3) (draw_decompose_tmp.h): the second half is
drawn last, which decides the pixels where the two clipped halves overlap.

In polygon mode LINE or POINT a triangle shows only its edges (corners) that are polygon edges and
whose starting vertex has its edge flag set (`Primitives.edge_masks`): Mesa's draw module marks a
triangle's edges by its primitive (draw_decompose_tmp.h: a quad's or polygon's inner diagonals
are not edges; the halves are split as for clipping) and honours glEdgeFlag in every triangle
mode, strips and fans included (measured on llvmpipe; OpenGL itself ignores it there).

GL draws primitives in the order they were given, whatever their type. A batch keeps that order as
a list of runs: consecutive primitives of one kind (points, line segments or triangles), each a
range of that kind's index list; the batch is drawn run after run.
"""
import numpy as np

from .. import constants as C

PRIMITIVE_MODES = (C.GL_POINTS, C.GL_LINES, C.GL_LINE_LOOP, C.GL_LINE_STRIP, C.GL_TRIANGLES,
                   C.GL_TRIANGLE_STRIP, C.GL_TRIANGLE_FAN, C.GL_QUADS, C.GL_QUAD_STRIP, C.GL_POLYGON)
# The adjacency modes (GL 3.2; Mesa's compatibility profile takes them in glBegin and in array
# draws): without a geometry shader each draws its base primitives, the adjacent vertices unused.
LINES_ADJACENCY, LINE_STRIP_ADJACENCY, TRIANGLES_ADJACENCY, TRIANGLE_STRIP_ADJACENCY = range(0x0A, 0x0E)
ADJACENCY_MODES = (LINES_ADJACENCY, LINE_STRIP_ADJACENCY, TRIANGLES_ADJACENCY, TRIANGLE_STRIP_ADJACENCY)
DRAW_MODES = PRIMITIVE_MODES + ADJACENCY_MODES
POINT_MODES = (C.GL_POINTS,)
LINE_MODES = (C.GL_LINES, C.GL_LINE_LOOP, C.GL_LINE_STRIP, LINES_ADJACENCY, LINE_STRIP_ADJACENCY)
POINTS, LINES, TRIANGLES = "points", "lines", "triangles"     # the kinds of a run


class Primitives:
    """Index lists into one vertex batch. `*_provoking` holds each primitive's provoking vertex;
    `runs` the submission order, as [kind, first, end) ranges of the kind's primitives."""

    def __init__(self):
        self.points = []
        self.lines, self.lines_provoking = [], []
        self.tris, self.tris_provoking = [], []
        self.n_points = self.n_lines = self.n_tris = 0
        self.runs = []
        self.cut_at = None      # see cut()
        # (first triangle, first vertex, vertex count, indexed) of each GL_QUADS draw
        self.quad_blocks = []
        self.strip_blocks = []  # (first triangle, first vertex, vertex count) of each GL_QUAD_STRIP
        self.tri_blocks = []    # (first triangle, triangle count, mode) of each triangle draw

    def add(self, mode: int, first: int, count: int, indexed: bool = False):
        if count <= 0:
            return
        if mode == C.GL_POINTS:
            self.points.append(np.arange(first, first + count, dtype=np.int32))
            self._extend_run(POINTS, self.n_points, count)
            self.n_points += count
        elif mode in LINE_MODES:
            segments = line_segments(mode, count)
            if len(segments):
                self.lines.append(segments + first)
                self.lines_provoking.append(segments[:, 1] + first)
                self._extend_run(LINES, self.n_lines, len(segments))
                self.n_lines += len(segments)
        else:
            tris, provoking = triangles(mode, count)
            if len(tris):
                if mode == C.GL_QUADS:
                    self._add_quad_block(first, count, indexed)
                elif mode == C.GL_QUAD_STRIP:
                    self.strip_blocks.append((self.n_tris, first, count))
                self.tri_blocks.append((self.n_tris, len(tris), mode))
                self.tris.append(tris + first)
                self.tris_provoking.append(provoking + first)
                self._extend_run(TRIANGLES, self.n_tris, len(tris))
                self.n_tris += len(tris)

    def _extend_run(self, kind, first, count):
        """Primitives first..first+count-1 of `kind` come next in submission order."""
        if self.runs and self.runs[-1][0] == kind:
            self.runs[-1][2] = first + count
        else:
            self.runs.append([kind, first, first + count])

    @staticmethod
    def _join(parts, shape):
        return np.concatenate(parts) if parts else np.empty(shape, dtype=np.int32)

    def _add_quad_block(self, first, count, indexed):
        """Mesa's vbo merges consecutive glBegin(GL_QUADS)..glEnd blocks of one batch into one draw,
        so they share one decision on the quad split: extend the previous block when this one
        follows it directly."""
        if self.quad_blocks and not indexed:
            first_tri, prev_first, prev_count, prev_indexed = self.quad_blocks[-1]
            cut_between = self.cut_at is not None and prev_first < self.cut_at <= first
            if (not prev_indexed and prev_first + prev_count == first and prev_count % 4 == 0
                    and first_tri + prev_count // 2 == self.n_tris and not cut_between):
                self.quad_blocks[-1] = (first_tri, prev_first, prev_count + count, False)
                return
        self.quad_blocks.append((self.n_tris, first, count, indexed))

    def cut(self, vertex: int):
        """Mesa's vbo draws the batch's vertices before `vertex` as a draw of their own (it does
        where its vertex format grows: at the first glColor or glNormal inside glBegin/glEnd).
        Quad blocks are not merged across the cut, and the last GL_QUADS or GL_QUAD_STRIP block,
        if it spans it, splits at a quad boundary there, so each side takes its own quad-split
        decision."""
        self.cut_at = vertex
        if self.quad_blocks:
            first_tri, first, count, indexed = self.quad_blocks[-1]
            head = (vertex - first) // 4 * 4
            if 0 < head < count:
                self.quad_blocks[-1] = (first_tri, first, head, indexed)
                self.quad_blocks.append((first_tri + head // 2, first + head, count - head, indexed))
        if self.strip_blocks:
            # A strip goes on in the next draw from the last two vertices before the cut (three
            # when their count is odd): the quads that end before it stay in the first draw.
            first_tri, first, count = self.strip_blocks[-1]
            quads = (vertex - first) // 2 - 1
            if 0 < quads < count // 2 - 1:
                self.strip_blocks[-1] = (first_tri, first, 2 * quads + 2)
                self.strip_blocks.append((first_tri + 2 * quads, first + 2 * quads, count - 2 * quads))

    def resplit_quads(self, tris: np.ndarray, vertex_codes: np.ndarray, flat: bool,
                      through_pipeline: bool = False):
        """Re-split, in place, the quads of every indexed GL_QUADS draw, of every one that has a
        vertex to clip, and of all of them when shading is flat; reorder the halves of every
        GL_QUAD_STRIP that has a vertex to clip. Only vertices of whole quads count: Mesa trims
        an incomplete quad's vertices from the draw before it tests them. `through_pipeline`
        (polygon mode LINE or POINT: every draw goes through Mesa's draw stages) does both for all."""
        for first_tri, first, count, indexed in self.quad_blocks:
            if flat or indexed or through_pipeline or vertex_codes[first:first + count // 4 * 4].any():
                q = first + np.arange(count // 4, dtype=np.int32) * 4
                alternate = np.stack([np.stack([q, q + 1, q + 3], axis=1),
                                      np.stack([q + 1, q + 2, q + 3], axis=1)], axis=1).reshape(-1, 3)
                tris[first_tri:first_tri + len(alternate)] = alternate
        for first_tri, first, count in self.strip_blocks:
            if through_pipeline or vertex_codes[first:first + count // 2 * 2].any():
                q = first + np.arange(count // 2 - 1, dtype=np.int32) * 2
                halves = np.stack([np.stack([q + 2, q, q + 3], axis=1),
                                   np.stack([q, q + 1, q + 3], axis=1)], axis=1).reshape(-1, 3)
                tris[first_tri:first_tri + len(halves)] = halves

    def edge_masks(self, tris: np.ndarray, edge_flags) -> np.ndarray:
        """Each triangle's edge mask (bit k: the edge from its vertex k to vertex k + 1 is shown
        in polygon mode LINE), with quads and quad strips split as `resplit_quads` does through
        the pipeline: the polygon's own edges, where the starting vertex's edge flag is set
        (`edge_flags`: one bool per vertex of the batch, or None when all are set)."""
        masks = np.full(len(tris), 7, dtype=np.uint8)
        for first, count, mode in self.tri_blocks:
            if mode in (C.GL_QUADS, C.GL_QUAD_STRIP):
                # (a, b, d): edges a-b and d-a; (b, c, d): b-c and c-d
                masks[first:first + count] = np.resize(np.array([5, 3], dtype=np.uint8), count)
            elif mode == C.GL_POLYGON:
                # (v[i], v[i+1], v0): the outer edge v[i]-v[i+1], the first also v0-v1, the last
                # also v[n-1]-v0
                polygon = np.ones(count, dtype=np.uint8)
                polygon[0] |= 4
                polygon[-1] |= 2
                masks[first:first + count] = polygon
        if edge_flags is not None:
            flags = edge_flags[tris].astype(np.uint8)
            masks &= flags[:, 0] | (flags[:, 1] << 1) | (flags[:, 2] << 2)
        return masks

    def through(self, table: np.ndarray):
        """The primitives of a draw whose vertex i is vertex table[i] of a smaller batch (each
        distinct vertex transformed and lit once: glEvalMesh's grid points). Only for modes with
        no quad split to decide (points, lines, triangles, strips and fans)."""
        assert not (self.quad_blocks or self.strip_blocks)
        table = np.asarray(table, dtype=np.int32)
        for parts in (self.points, self.lines, self.lines_provoking, self.tris, self.tris_provoking):
            parts[:] = [table[part] for part in parts]
        return self

    def arrays(self):
        return (self._join(self.points, (0,)),
                self._join(self.lines, (0, 2)), self._join(self.lines_provoking, (0,)),
                self._join(self.tris, (0, 3)), self._join(self.tris_provoking, (0,)))


def line_segments(mode: int, count: int) -> np.ndarray:
    if mode == C.GL_LINES:
        n = count // 2
        return np.arange(2 * n, dtype=np.int32).reshape(n, 2)
    if mode == LINES_ADJACENCY:          # the middle two of each four
        return np.arange(4 * (count // 4), dtype=np.int32).reshape(-1, 4)[:, 1:3].copy()
    if mode == LINE_STRIP_ADJACENCY:     # the strip without its two end vertices
        return line_segments(C.GL_LINE_STRIP, max(count - 2, 0)) + 1
    if count < 2:
        return np.empty((0, 2), dtype=np.int32)
    starts = np.arange(count - 1, dtype=np.int32)
    segments = np.stack([starts, starts + 1], axis=1)
    if mode == C.GL_LINE_LOOP:
        segments = np.vstack([segments, np.array([[count - 1, 0]], dtype=np.int32)])
    return segments


def triangles(mode: int, count: int) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3) vertex indices and (T,) provoking vertices for a triangle-producing mode."""
    if mode == C.GL_TRIANGLES:
        n = count // 3
        tris = np.arange(3 * n, dtype=np.int32).reshape(n, 3)
        return tris, tris[:, 2].copy()
    if mode == C.GL_TRIANGLE_STRIP:
        i = np.arange(max(count - 2, 0), dtype=np.int32)
        odd = (i & 1).astype(bool)
        # Odd triangles swap their first two vertices so every triangle keeps the strip's winding.
        tris = np.stack([np.where(odd, i + 1, i), np.where(odd, i, i + 1), i + 2], axis=1)
        return tris, i + 2
    if mode == C.GL_TRIANGLE_FAN:
        i = np.arange(1, max(count - 1, 1), dtype=np.int32)
        return np.stack([np.zeros_like(i), i, i + 1], axis=1), i + 1
    if mode == C.GL_POLYGON:
        # Mesa's draw module lists a polygon's triangles as (v[i], v[i+1], v0): the order decides
        # where the clipper starts each one's polygon, and so the depth of clipped pieces.
        i = np.arange(1, max(count - 1, 1), dtype=np.int32)
        return np.stack([i, i + 1, np.zeros_like(i)], axis=1), np.zeros_like(i)
    if mode == TRIANGLES_ADJACENCY:      # the even vertices of each six
        tris = np.arange(6 * (count // 6), dtype=np.int32).reshape(-1, 6)[:, 0::2].copy()
        return tris, tris[:, 2].copy()
    if mode == TRIANGLE_STRIP_ADJACENCY:  # a strip of the even vertices that have a neighbour
        tris, provoking = triangles(C.GL_TRIANGLE_STRIP, count // 2)
        return tris * 2, provoking * 2
    if mode == C.GL_QUADS:
        q = np.arange(count // 4, dtype=np.int32) * 4
        return _split_quads(q, q + 1, q + 2, q + 3)
    if mode == C.GL_QUAD_STRIP:
        q = np.arange(max(count // 2 - 1, 0), dtype=np.int32) * 2
        # Quad i of a strip is v(2i), v(2i+1), v(2i+3), v(2i+2) in boundary order.
        return _split_quads(q, q + 1, q + 3, q + 2)
    raise ValueError(mode)


def _split_quads(a, b, c, d):
    first = np.stack([a, b, c], axis=1)
    second = np.stack([a, c, d], axis=1)
    tris = np.stack([first, second], axis=1).reshape(-1, 3)
    # A quad's provoking vertex is its last in specification order: 4q+3 for GL_QUADS (d here),
    # 2i+3 for GL_QUAD_STRIP (c here); in both it is the larger index.
    return tris, np.repeat(np.maximum(c, d), 2)
