"""The output (libGLU's render.c): a mesh's inside triangles as triangle fans and strips, each
the largest one found through a not-yet-drawn triangle (greedy), the rest as one GL_TRIANGLES;
with an edge-flag callback, everything as GL_TRIANGLES with the boundary flagged; boundary only:
a GL_LINE_LOOP per inside face. And the fast path for a single contour: one fan if its
triangles from the first vertex all turn the same way."""
GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 0x0002, 0x0004, 0x0005, 0x0006
POSITIVE, NEGATIVE, ABS_GEQ_TWO = 0x18724, 0x18725, 0x18726


def _marked(f):
    return not f.inside or f.marked


class _Trail:
    """Faces marked for a trial primitive, unmarked again afterwards."""

    def __init__(self):
        self.faces = []

    def add(self, f):
        f.marked = True
        self.faces.append(f)

    def free(self):
        for f in self.faces:
            f.marked = False


def _maximum_fan(e_orig):
    size = 0
    trail = _Trail()
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        size += 1
        e = e.onext
    e = e_orig
    while not _marked(e.sym.lface):
        trail.add(e.sym.lface)
        size += 1
        e = e.sym.lnext
    trail.free()
    return size, e, _render_fan


def _maximum_strip(e_orig):
    head_size = tail_size = 0
    trail = _Trail()
    e = e_orig
    while not _marked(e.lface):
        trail.add(e.lface)
        tail_size += 1
        e = e.lnext.sym
        if _marked(e.lface):
            break
        trail.add(e.lface)
        tail_size += 1
        e = e.onext
    e_tail = e
    e = e_orig
    while not _marked(e.sym.lface):
        trail.add(e.sym.lface)
        head_size += 1
        e = e.sym.lnext
        if _marked(e.sym.lface):
            break
        trail.add(e.sym.lface)
        head_size += 1
        e = e.sym.onext.sym
    e_head = e
    size = tail_size + head_size
    if tail_size % 2 == 0:
        start = e_tail.sym
    elif head_size % 2 == 0:
        start = e_head
    else:
        size -= 1                    # both odd: shorten, starting from the head side
        start = e_head.onext
    trail.free()
    return size, start, _render_strip


def _render_fan(out, e, size):
    out.begin(GL_TRIANGLE_FAN)
    out.vertex(e.org.data)
    out.vertex(e.sym.org.data)
    while not _marked(e.lface):
        e.lface.marked = True
        e = e.onext
        out.vertex(e.sym.org.data)
    out.end()


def _render_strip(out, e, size):
    out.begin(GL_TRIANGLE_STRIP)
    out.vertex(e.org.data)
    out.vertex(e.sym.org.data)
    while not _marked(e.lface):
        e.lface.marked = True
        e = e.lnext.sym
        out.vertex(e.org.data)
        if _marked(e.lface):
            break
        e.lface.marked = True
        e = e.onext
        out.vertex(e.sym.org.data)
    out.end()


def _render_lonely_triangles(out, faces, flag_boundary):
    out.begin(GL_TRIANGLES)
    edge_state = -1                  # the first vertex always sets the flag
    for f in faces:
        e = f.an_edge
        while True:
            if flag_boundary:
                new_state = int(not e.sym.lface.inside)
                if edge_state != new_state:
                    edge_state = new_state
                    out.edge_flag(edge_state)
            out.vertex(e.org.data)
            e = e.lnext
            if e is f.an_edge:
                break
    out.end()


def render_mesh(out, mesh, flag_boundary):
    lonely = []
    for f in mesh.faces():
        f.marked = False
    for f in mesh.faces():
        if f.inside and not f.marked:
            e = f.an_edge
            best = (1, e, None)
            if not flag_boundary:
                for candidate in (_maximum_fan(e), _maximum_fan(e.lnext), _maximum_fan(e.onext.sym),
                                  _maximum_strip(e), _maximum_strip(e.lnext), _maximum_strip(e.onext.sym)):
                    if candidate[0] > best[0]:
                        best = candidate
            size, start, render = best
            if render is None:
                start.lface.marked = True        # a lonely triangle, drawn with the others
                lonely.append(start.lface)
            else:
                render(out, start, size)
    if lonely:
        # libGLU's list is a stack: the last triangle found is drawn first
        _render_lonely_triangles(out, reversed(lonely), flag_boundary)


def render_boundary(out, mesh):
    for f in mesh.faces():
        if f.inside:
            out.begin(GL_LINE_LOOP)
            e = f.an_edge
            while True:
                out.vertex(e.org.data)
                e = e.lnext
                if e is f.an_edge:
                    break
            out.end()


_INCONSISTENT = 2


def _fan_normal(cache, norm, check):
    """Sum of the fan's triangle normals from the first vertex (back-facing ones reversed), or
    with `check` the fan's orientation against norm: 1, -1, 0 (all degenerate), or _INCONSISTENT."""
    x0, y0, z0 = cache[0][0]
    sign = 0
    xc = cache[1][0][0] - x0
    yc = cache[1][0][1] - y0
    zc = cache[1][0][2] - z0
    for coords, _ in cache[2:]:
        xp, yp, zp = xc, yc, zc
        xc = coords[0] - x0
        yc = coords[1] - y0
        zc = coords[2] - z0
        n0 = yp * zc - zp * yc
        n1 = zp * xc - xp * zc
        n2 = xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return _INCONSISTENT
                sign = 1
            else:
                if sign > 0:
                    return _INCONSISTENT
                sign = -1
    return sign


def render_cache(out, cache, normal, winding_rule, boundary_only):
    """libGLU's __gl_renderCache over [(coords, data)]: True where it drew the polygon (or
    found nothing to draw), False where the full sweep must do it."""
    if len(cache) < 3:
        return True
    norm = list(normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        norm = [0.0, 0.0, 0.0]
        _fan_normal(cache, norm, False)
    sign = _fan_normal(cache, norm, True)
    if sign == _INCONSISTENT:
        return False
    if sign == 0:
        return True
    if winding_rule == POSITIVE and sign < 0 or winding_rule == NEGATIVE and sign > 0:
        return True
    if winding_rule == ABS_GEQ_TWO:
        return True
    out.begin(GL_LINE_LOOP if boundary_only else GL_TRIANGLE_FAN if len(cache) > 3 else GL_TRIANGLES)
    out.vertex(cache[0][1])
    rest = cache[1:] if sign > 0 else cache[:0:-1]
    for _, data in rest:
        out.vertex(data)
    out.end()
    return True
