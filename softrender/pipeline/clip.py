"""Homogeneous clipping against the six frustum planes and the enabled user clip planes, with
attribute interpolation.

A vertex is inside plane p when its distance d_p >= 0. The planes go in Mesa's order (its clip
mask bits, which is also the order it clips in): w-x (right), w+x (left), w-y (top), w+y (bottom),
w+z (near), w-z (far). Primitives wholly inside pass untouched; wholly outside one plane are
dropped; the rest are clipped in place (the output keeps the primitives' order, the order GL
draws them in) in clip space (before the divide by w, so a triangle crossing the eye plane is cut,
not lost), and every varying is interpolated linearly in clip space, which is what
perspective-correct shading needs.
New points are interpolated from the outside vertex towards the inside one, in float32, as
draw_pipe_clip.c does (new = out + t * (in - out), t = d_out / (d_out - d_in)); the rounding of
the new vertices then matches Mesa's, and two triangles sharing an edge get identical points on it.

User clip planes (glClipPlane) come after the frustum planes, as Mesa's clip mask bits 6..13: the
eye-space plane is carried into clip space by the inverse projection (main/clip.c's
_ClipUserPlane) and a vertex's distance is dot(clip position, plane). Mesa's draw module finds
which vertices are outside in its compiled vertex code (multiply-adds fused, `user_outcodes`) and
clips with the distance computed in C (plain float products and sums, `_distance`). A batch
without enabled user planes loops over the six frustum planes only (`n_planes`).

Triangles may carry edge masks (polygon mode LINE or POINT, pipeline/unfilled.py): bit k is the
edge from vertex k to vertex k+1. Clipping keeps the mask of each edge it keeps, gives an edge
along a user plane a visible edge and one along a frustum plane an invisible one, and spreads a
polygon's edges over its fan as Mesa's emit_poly does.
"""
import numpy as np

from ..constants import GL_CLIP_PLANE0
from .jit import kernel
from .lighting import invert

N_PLANES = 6              # the frustum's
MAX_USER_PLANES = 8       # GL_MAX_CLIP_PLANES as Mesa answers it
ALL_PLANES = N_PLANES + MAX_USER_PLANES
NO_PLANES = np.zeros((MAX_USER_PLANES, 4), dtype=np.float32)   # the user planes of a batch without any
NO_EDGES = np.zeros(0, dtype=np.uint8)                           # triangles without edge masks


@kernel(inline="always")
def _distance(pos, plane, planes):
    if plane >= N_PLANES:       # a user plane: Mesa's dot4 in C, product by product
        p = planes[plane - N_PLANES]
        return np.float32(np.float32(np.float32(np.float32(pos[0] * p[0]) + np.float32(pos[1] * p[1]))
                                     + np.float32(pos[2] * p[2])) + np.float32(pos[3] * p[3]))
    w = pos[3]
    if plane == 0:
        return w - pos[0]
    if plane == 1:
        return w + pos[0]
    if plane == 2:
        return w - pos[1]
    if plane == 3:
        return w + pos[1]
    if plane == 4:
        return w + pos[2]
    return w - pos[2]


@kernel(inline="always")
def outcode(pos):
    """One bit per frustum plane the vertex lies outside of (NaN coordinates count as outside)."""
    code = 0
    for plane in range(N_PLANES):
        if not (_distance(pos, plane, NO_PLANES) >= 0):
            code |= 1 << plane
    return code


@kernel()
def user_outcodes(clip, planes, enabled, codes):
    """Add bit 6 + i to the outcode of each vertex outside enabled user plane i: the plane's
    distance below 0, from multiply-adds fused as in draw's compiled vertex code (measured: points
    lying on a plane, scene clip_plane_points_on_the_plane; a NaN distance is not outside there)."""
    for v in range(clip.shape[0]):
        x = np.float64(clip[v, 0])
        y = np.float64(clip[v, 1])
        z = np.float64(clip[v, 2])
        w = np.float64(clip[v, 3])
        for i in enabled:
            p = planes[i]
            d = np.float32(x * p[0])
            d = np.float32(y * p[1] + d)
            d = np.float32(z * p[2] + d)
            d = np.float32(w * p[3] + d)
            if d < 0:
                codes[v] |= 1 << (N_PLANES + i)


@kernel(inline="always")
def _interpolate(dst_pos, dst_att, t, out_pos, out_att, in_pos, in_att):
    """dst = out + t * (in - out), component by component, in float32 (Mesa's LINTERP)."""
    t = np.float32(t)
    for c in range(4):
        dst_pos[c] = out_pos[c] + t * (in_pos[c] - out_pos[c])
    for c in range(out_att.shape[0]):
        dst_att[c] = out_att[c] + t * (in_att[c] - out_att[c])


@kernel(inline="always")
def _crossing_count(prims, codes):
    """How many of the primitives have a vertex outside some plane."""
    count = 0
    for p in range(prims.shape[0]):
        code = 0
        for j in range(prims.shape[1]):
            code |= codes[prims[p, j]]
        if code:
            count += 1
    return count


@kernel()
def clip_triangles(clip, vary, tris, codes, base, planes, n_planes, edges):
    """Clip the triangles `tris` against the frustum and user planes, keeping their order.

    Returns new vertices (positions, varyings) to append after the batch's own `base` vertices,
    the triangles, in the order of `tris`, that index into the union: a triangle inside every
    plane as it was, a clipped one as its polygon fanned around its first vertex, each triangle
    listed as (p[i-1], p[i], p[0]) as Mesa emits them (emit_poly), since the first vertex of a
    triangle decides how the rasterizer rounds its planes; triangles wholly outside are dropped;
    and each output triangle's edge mask (empty when `edges` is: see the module docstring).
    `planes` holds the user planes (clip space) and `n_planes` is 6 or 6 + 8.
    """
    k = vary.shape[1]
    n = tris.shape[0]
    track = edges.shape[0] > 0
    max_poly = 3 + n_planes         # each plane adds at most one vertex to a convex polygon
    crossing = _crossing_count(tris, codes)
    out_pos = np.empty((crossing * max_poly, 4), dtype=np.float32)
    out_vary = np.empty((crossing * max_poly, k), dtype=np.float32)
    n_out = n - crossing + crossing * (max_poly - 2)
    out_tris = np.empty((n_out, 3), dtype=np.int32)
    out_edges = np.empty(n_out if track else 0, dtype=np.uint8)
    pos = np.empty((2, max_poly + 1, 4), dtype=np.float32)
    att = np.empty((2, max_poly + 1, k), dtype=np.float32)
    src_id = np.empty((2, max_poly + 1), dtype=np.int64)   # original vertex, or -1 for a new one
    edge = np.zeros((2, max_poly + 1), dtype=np.uint8)     # edge j -> j+1 drawn in LINE mode
    dist = np.empty(max_poly + 1, dtype=np.float32)
    ids = np.empty(max_poly + 1, dtype=np.int64)
    nv = 0
    nt = 0
    for t in range(n):
        a, b, c = tris[t, 0], tris[t, 1], tris[t, 2]
        if not (codes[a] | codes[b] | codes[c]):
            out_tris[nt, 0] = a
            out_tris[nt, 1] = b
            out_tris[nt, 2] = c
            if track:
                out_edges[nt] = edges[t]
            nt += 1
            continue
        if codes[a] & codes[b] & codes[c]:
            continue
        if not (np.all(np.isfinite(clip[a])) and np.all(np.isfinite(clip[b]))
                and np.all(np.isfinite(clip[c]))):
            continue   # Mesa discards a primitive whose plane distances are NaN or infinite
        for j in range(3):
            v = tris[t, j]
            pos[0, j, :] = clip[v, :]
            att[0, j, :] = vary[v, :]
            src_id[0, j] = v
            if track:
                edge[0, j] = (edges[t] >> j) & 1
        count = 3
        src = 0
        discard = False
        for plane in range(n_planes):
            if not ((codes[a] | codes[b] | codes[c]) & (1 << plane)):
                continue
            dst = 1 - src
            out = 0
            for j in range(count):
                dist[j] = _distance(pos[src, j], plane, planes)
                if not np.isfinite(dist[j]):
                    discard = True
            if discard:
                break
            for j in range(count):
                jn = (j + 1) % count
                d0 = dist[j]
                d1 = dist[jn]
                if d0 >= 0:
                    pos[dst, out, :] = pos[src, j, :]
                    att[dst, out, :] = att[src, j, :]
                    src_id[dst, out] = src_id[src, j]
                    edge[dst, out] = edge[src, j]
                    out += 1
                if (d0 >= 0) != (d1 >= 0):
                    # Start from whichever end is nearer the plane, so t stays small (Mesa's
                    # do_clip_tri): new = start + t * (other - start).
                    denom = d1 - d0
                    if -d1 < d0 if d1 < 0 else not (-d0 < d1):
                        _interpolate(pos[dst, out], att[dst, out], d1 / denom,
                                     pos[src, jn], att[src, jn], pos[src, j], att[src, j])
                    else:
                        _interpolate(pos[dst, out], att[dst, out], -d0 / denom,
                                     pos[src, j], att[src, j], pos[src, jn], att[src, jn])
                    src_id[dst, out] = -1
                    # Leaving: the new edge runs along the plane, visible on a user plane only;
                    # entering: the rest of the cut edge keeps its flag.
                    if d0 >= 0:
                        edge[dst, out] = 1 if plane >= N_PLANES else 0
                    else:
                        edge[dst, out] = edge[src, j]
                    out += 1
            count = out
            src = dst
            if count < 3:
                break
        if discard or count < 3:
            continue
        # Vertices the clipper kept stay the batch's own (with their own window coordinates);
        # only the new ones are appended.
        for j in range(count):
            if src_id[src, j] >= 0:
                ids[j] = src_id[src, j]
            else:
                out_pos[nv, :] = pos[src, j, :]
                out_vary[nv, :] = att[src, j, :]
                ids[j] = base + nv
                nv += 1
        for j in range(2, count):
            out_tris[nt, 0] = ids[j - 1]
            out_tris[nt, 1] = ids[j]
            out_tris[nt, 2] = ids[0]
            if track:
                # (p[j-1], p[j], p[0]): its edge 0 is the polygon's edge j-1; the first triangle
                # also has the polygon's edge 0 (its edge 2), the last the closing edge (its edge 1)
                mask = edge[src, j - 1]
                if j == count - 1:
                    mask |= edge[src, j] << 1
                if j == 2:
                    # and bit 3, the stipple reset Mesa's emit_poly gives its first triangle
                    # (unfilled.RESET_BIT, read in feedback mode only)
                    mask |= (edge[src, 0] << 2) | 8
                out_edges[nt] = mask
            nt += 1
    return out_pos[:nv], out_vary[:nv], out_tris[:nt], out_edges[:nt if track else 0]


@kernel()
def clip_lines(clip, vary, segs, codes, base, planes, n_planes):
    """Clip line segments against the frustum and user planes, keeping their order. Same
    contract as clip_triangles (without edge masks).

    As draw_pipe_clip.c: each end that is outside is moved in from its own side,
    v0' = v0 + t0 (v1 - v0) and v1' = v1 + t1 (v0 - v1), with the largest t over the planes.
    """
    k = vary.shape[1]
    n = segs.shape[0]
    crossing = _crossing_count(segs, codes)
    out_pos = np.empty((2 * crossing, 4), dtype=np.float32)
    out_vary = np.empty((2 * crossing, k), dtype=np.float32)
    out_segs = np.empty((n, 2), dtype=np.int32)
    nv = 0
    ns = 0
    for s in range(n):
        a, b = segs[s, 0], segs[s, 1]
        if not (codes[a] | codes[b]):
            out_segs[ns, 0] = a
            out_segs[ns, 1] = b
            ns += 1
            continue
        if codes[a] & codes[b]:
            continue
        if not (np.all(np.isfinite(clip[a])) and np.all(np.isfinite(clip[b]))):
            continue
        t0 = np.float32(0.0)
        t1 = np.float32(0.0)
        finite = True
        for plane in range(n_planes):
            if not ((codes[a] | codes[b]) & (1 << plane)):
                continue
            da = _distance(clip[a], plane, planes)
            db = _distance(clip[b], plane, planes)
            if not (np.isfinite(da) and np.isfinite(db)):
                finite = False
                break
            if db < 0:
                t1 = max(t1, db / (db - da))
            if da < 0:
                t0 = max(t0, da / (da - db))
        if not finite or t0 + t1 >= 1.0:
            continue   # clipped away entirely
        # An end inside the frustum stays the batch's own vertex; a clipped end is a new one.
        if codes[a]:
            _interpolate(out_pos[nv], out_vary[nv], t0, clip[a], vary[a], clip[b], vary[b])
            out_segs[ns, 0] = base + nv
            nv += 1
        else:
            out_segs[ns, 0] = a
        if codes[b]:
            _interpolate(out_pos[nv], out_vary[nv], t1, clip[b], vary[b], clip[a], vary[a])
            out_segs[ns, 1] = base + nv
            nv += 1
        else:
            out_segs[ns, 1] = b
        ns += 1
    return out_pos[:nv], out_vary[:nv], out_segs[:ns]


def transform_plane(plane, m) -> np.ndarray:
    """The row vector `plane` times the 4x4 `m`, in float32 as main/m_matrix.c's
    _mesa_transform_vector sums it (term after term, no fused multiply-add)."""
    v = np.asarray(plane, dtype=np.float32)
    m = np.asarray(m, dtype=np.float32)
    with np.errstate(over="ignore", invalid="ignore"):
        u = v[0] * m[0]
        for i in range(1, 4):
            u = u + v[i] * m[i]
    return u


def user_planes(state, projection):
    """The enabled user clip planes in clip space, as Mesa's _ClipUserPlane: each eye-space plane
    times the projection's inverse (computed as m_matrix.c inverts it). (planes (8, 4) float32,
    indices of the enabled planes), or None when none is enabled."""
    enabled = [i for i in range(MAX_USER_PLANES) if GL_CLIP_PLANE0 + i in state.enabled]
    if not enabled:
        return None
    inverse = invert(np.asarray(projection, dtype=np.float32))[0]
    planes = np.zeros((MAX_USER_PLANES, 4), dtype=np.float32)
    for i in enabled:
        planes[i] = transform_plane(state.clip_planes[i], inverse)
    return planes, np.array(enabled, dtype=np.int64)
