"""The sweep's geometry on the projected (s, t) plane, as libGLU's geom.c computes it in double:
the lexicographic vertex order, signed distances of a vertex from an edge, and the numerically
careful intersection of two edges. The same arithmetic in the same order gives libGLU's bits."""


def vert_eq(u, v):
    return u.s == v.s and u.t == v.t


def vert_leq(u, v):
    """u <= v lexicographically: by s, then by t (the sweep's event order)."""
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def trans_leq(u, v):
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def edge_eval(u, v, w):
    """For u <= v <= w: v.t minus the t of edge uw at v.s (0 where uw is vertical)."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        if gap_l < gap_r:
            return (v.t - u.t) + (u.t - w.t) * (gap_l / (gap_l + gap_r))
        return (v.t - w.t) + (w.t - u.t) * (gap_r / (gap_l + gap_r))
    return 0.0


def edge_sign(u, v, w):
    """A number with edge_eval's sign, cheaper to compute."""
    gap_l = v.s - u.s
    gap_r = w.s - v.s
    if gap_l + gap_r > 0:
        return (v.t - w.t) * gap_l + (v.t - u.t) * gap_r
    return 0.0


def trans_eval(u, v, w):
    """edge_eval with s and t exchanged."""
    gap_l = v.t - u.t
    gap_r = w.t - v.t
    if gap_l + gap_r > 0:
        if gap_l < gap_r:
            return (v.s - u.s) + (u.s - w.s) * (gap_l / (gap_l + gap_r))
        return (v.s - w.s) + (w.s - u.s) * (gap_r / (gap_l + gap_r))
    return 0.0


def trans_sign(u, v, w):
    gap_l = v.t - u.t
    gap_r = w.t - v.t
    if gap_l + gap_r > 0:
        return (v.s - w.s) * gap_l + (v.s - u.s) * gap_r
    return 0.0


def vert_l1_dist(u, v):
    return abs(u.s - v.s) + abs(u.t - v.t)


def _interpolate(a, x, b, y):
    """(b*x + a*y) / (a + b) for a, b >= 0 (slightly negative ones clamped), staying within
    [min(x, y), max(x, y)]."""
    a = 0.0 if a < 0 else a
    b = 0.0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def _intersect_axis(o1, d1, o2, d2, leq, evaluate, sign, coord):
    """One coordinate of the intersection of edges (o1, d1) and (o2, d2): ordered along `leq`,
    interpolated between the two middle endpoints. Returns it with the reordered endpoints, which
    libGLU's second coordinate starts from (its swaps reorder the same variables)."""
    if not leq(o1, d1):
        o1, d1 = d1, o1
    if not leq(o2, d2):
        o2, d2 = d2, o2
    if not leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not leq(o2, d1):
        value = (coord(o2) + coord(d1)) / 2      # no overlap: the best guess
    elif leq(d1, d2):
        z1 = evaluate(o1, o2, d1)
        z2 = evaluate(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        value = _interpolate(z1, coord(o2), z2, coord(d1))
    else:
        z1 = sign(o1, o2, d1)
        z2 = -sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        value = _interpolate(z1, coord(o2), z2, coord(d2))
    return value, o1, d1, o2, d2


def _s(v):
    return v.s


def _t(v):
    return v.t


def edge_intersect(o1, d1, o2, d2):
    """(s, t) of the intersection of two edges, within both edges' bounding boxes."""
    s, o1, d1, o2, d2 = _intersect_axis(o1, d1, o2, d2, vert_leq, edge_eval, edge_sign, _s)
    t = _intersect_axis(o1, d1, o2, d2, trans_leq, trans_eval, trans_sign, _t)[0]
    return s, t
