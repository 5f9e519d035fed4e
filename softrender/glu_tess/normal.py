"""The projection onto the sweep plane (libGLU's normal.c). With no normal given, libGLU takes
the largest triangle spanned by the two vertices furthest apart along the widest axis, and then
orients the plane so that the contours' signed area is not negative. The projection drops the
normal's longest axis (no rotation: better numerically), so s and t are two of x, y, z."""
from .sweep import MAX_COORD


def _long_axis(v):
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def compute_normal(mesh):
    vertices = list(mesh.vertices())
    max_val = [-2 * MAX_COORD] * 3
    min_val = [2 * MAX_COORD] * 3
    max_vert = [None] * 3
    min_vert = [None] * 3
    for v in vertices:
        for i in range(3):
            c = v.coords[i]
            if c < min_val[i]:
                min_val[i] = c
                min_vert[i] = v
            if c > max_val[i]:
                max_val[i] = c
                max_vert[i] = v
    i = 0
    if max_val[1] - min_val[1] > max_val[0] - min_val[0]:
        i = 1
    if max_val[2] - min_val[2] > max_val[i] - min_val[i]:
        i = 2
    if min_val[i] >= max_val[i]:
        return [0.0, 0.0, 1.0]          # all vertices coincide
    v1 = min_vert[i].coords
    v2 = max_vert[i].coords
    d1 = (v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2])
    max_len2 = 0.0
    norm = [0.0, 0.0, 0.0]
    for v in vertices:
        c = v.coords
        d2 = (c[0] - v2[0], c[1] - v2[1], c[2] - v2[2])
        n = (d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0])
        len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if len2 > max_len2:
            max_len2 = len2
            norm = list(n)
    if max_len2 <= 0:
        norm = [0.0, 0.0, 0.0]           # all on a line: any normal across it will do
        norm[_long_axis(d1)] = 1.0
    return norm


def _check_orientation(mesh):
    """Flip t where the contours' summed signed area (counted on edges of positive winding, the
    faces' first edges) is negative."""
    area = 0.0
    for f in mesh.faces():
        e = f.an_edge
        if e.winding <= 0:
            continue
        while True:
            area += (e.org.s - e.sym.org.s) * (e.org.t + e.sym.org.t)
            e = e.lnext
            if e is f.an_edge:
                break
    if area < 0:
        for v in mesh.vertices():
            v.t = -v.t


def project_polygon(mesh, normal):
    norm = list(normal)
    computed = norm[0] == 0 and norm[1] == 0 and norm[2] == 0
    if computed:
        norm = compute_normal(mesh)
    i = _long_axis(norm)
    s_unit = [0.0, 0.0, 0.0]
    t_unit = [0.0, 0.0, 0.0]
    s_unit[(i + 1) % 3] = 1.0
    s_unit[(i + 2) % 3] = 0.0
    t_unit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    t_unit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    for v in mesh.vertices():
        c = v.coords
        v.s = c[0] * s_unit[0] + c[1] * s_unit[1] + c[2] * s_unit[2]
        v.t = c[0] * t_unit[0] + c[1] * t_unit[1] + c[2] * t_unit[2]
    if computed:
        _check_orientation(mesh)
