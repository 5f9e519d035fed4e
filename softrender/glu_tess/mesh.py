"""The tessellator's mesh: libGLU's half-edge structure (mesh.c), Guibas and Stolfi's quad-edge
reduced to its primal half.

Each edge is two half-edges, `e` and `e.sym`, pointing opposite ways. A half-edge knows its origin
vertex (`org`), the face on its left (`lface`), the next half-edge counter-clockwise about its origin
(`onext`) and about its left face (`lnext`). Vertices, faces and edges also sit on circular lists
headed by dummy nodes; new vertices and faces go in *before* the one they split from, so that a walk
of a list does not meet what it created. The order of those lists decides libGLU's output order, so
every operation here keeps libGLU's.
"""


class Vertex:
    __slots__ = ("next", "prev", "an_edge", "data", "coords", "s", "t", "pq_handle")

    def __init__(self):
        self.next = self.prev = self
        self.an_edge = None
        self.data = None
        self.coords = (0.0, 0.0, 0.0)
        self.s = self.t = 0.0
        self.pq_handle = 0


class Face:
    __slots__ = ("next", "prev", "an_edge", "data", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self
        self.an_edge = None
        self.data = None
        self.trail = None
        self.marked = False
        self.inside = False


class HalfEdge:
    # `first`: the half of the pair libGLU allocates first (the lower address): edge-list links
    # are kept on that half, as libGLU's pointer comparison `e->Sym < e` chooses.
    __slots__ = ("next", "sym", "onext", "lnext", "org", "lface", "active_region", "winding", "first")

    def __init__(self, first):
        self.next = self.sym = self.onext = self.lnext = None
        self.org = self.lface = self.active_region = None
        self.winding = 0
        self.first = first

    # the derived links of mesh.h
    @property
    def dst(self):
        return self.sym.org

    @property
    def rface(self):
        return self.sym.lface

    @property
    def oprev(self):
        return self.sym.lnext

    @property
    def lprev(self):
        return self.onext.sym

    @property
    def dprev(self):
        return self.lnext.sym

    @property
    def rprev(self):
        return self.sym.onext

    @property
    def dnext(self):
        return self.sym.onext.sym

    @property
    def rnext(self):
        return self.sym.lnext.sym


class Mesh:
    def __init__(self):
        self.v_head = Vertex()
        self.f_head = Face()
        self.e_head = HalfEdge(True)
        e_head_sym = HalfEdge(False)
        self.e_head.next = self.e_head
        self.e_head.sym = e_head_sym
        e_head_sym.next = e_head_sym
        e_head_sym.sym = self.e_head

    def vertices(self):
        v = self.v_head.next
        while v is not self.v_head:
            yield v
            v = v.next

    def faces(self):
        f = self.f_head.next
        while f is not self.f_head:
            yield f
            f = f.next


# -- the primitive operations ---------------------------------------------------------------------

def _make_edge(e_next):
    """A new edge pair forming its own loop, inserted in the edge list before e_next."""
    e = HalfEdge(True)
    e_sym = HalfEdge(False)
    if not e_next.first:
        e_next = e_next.sym
    e_prev = e_next.sym.next          # the list's prev link lives in sym.next
    e_sym.next = e_prev
    e_prev.sym.next = e
    e.next = e_next
    e_next.sym.next = e_sym
    e.sym = e_sym
    e.onext = e
    e.lnext = e_sym
    e_sym.sym = e
    e_sym.onext = e_sym
    e_sym.lnext = e
    return e


def _splice(a, b):
    """Exchange a.onext and b.onext (and fix the lnext links that follow from it)."""
    a_onext = a.onext
    b_onext = b.onext
    a_onext.sym.lnext = b
    b_onext.sym.lnext = a
    a.onext = b_onext
    b.onext = a_onext


def _make_vertex(e_orig, v_next):
    """A new vertex, the origin of e_orig's vertex loop, inserted before v_next."""
    v = Vertex()
    v_prev = v_next.prev
    v.prev = v_prev
    v_prev.next = v
    v.next = v_next
    v_next.prev = v
    v.an_edge = e_orig
    e = e_orig
    while True:
        e.org = v
        e = e.onext
        if e is e_orig:
            break
    return v


def _make_face(e_orig, f_next):
    """A new face, the left face of e_orig's loop, inserted before f_next (whose `inside` it takes)."""
    f = Face()
    f_prev = f_next.prev
    f.prev = f_prev
    f_prev.next = f
    f.next = f_next
    f_next.prev = f
    f.an_edge = e_orig
    f.inside = f_next.inside
    e = e_orig
    while True:
        e.lface = f
        e = e.lnext
        if e is e_orig:
            break
    return f


def _split_face(e_new, e_old, f_old):
    """libGLU's MakeFace for a loop split in two: e_new's loop gets a new face, inserted in the
    face list before f_old, and e_old's loop keeps f_old. libGLU relabels e_new's loop, which in
    its sweep is often the long unprocessed contour; Python pays for every step, so the shorter
    loop is found first (walking both, 2x the shorter) and relabelled instead, the two face
    objects trading places and fields. The list order, each loop's fields and so the output
    are libGLU's; only which Python object stands for which loop differs, and nothing holds a
    face across a split."""
    a, b = e_new.lnext, e_old.lnext
    while a is not e_new and b is not e_old:
        a, b = a.lnext, b.lnext
    if a is e_new:
        _make_face(e_new, f_old)
        return
    kept = Face()                    # takes f_old's place, fields and loop; f_old takes the new role
    kept.an_edge, kept.data, kept.trail, kept.marked = f_old.an_edge, f_old.data, f_old.trail, f_old.marked
    kept.inside = f_old.inside
    f_old.an_edge, f_old.data, f_old.trail, f_old.marked = e_new, None, None, False
    after = f_old.next
    kept.prev, kept.next = f_old, after
    f_old.next = kept
    after.prev = kept
    e = e_old
    while True:
        e.lface = kept
        e = e.lnext
        if e is e_old:
            break


def _kill_edge(e_del):
    if not e_del.first:
        e_del = e_del.sym
    e_next = e_del.next
    e_prev = e_del.sym.next
    e_next.sym.next = e_prev
    e_prev.sym.next = e_next


def _kill_vertex(v_del, new_org):
    e_start = e = v_del.an_edge
    while True:
        e.org = new_org
        e = e.onext
        if e is e_start:
            break
    v_prev = v_del.prev
    v_next = v_del.next
    v_next.prev = v_prev
    v_prev.next = v_next


def _kill_face(f_del, new_lface):
    e_start = e = f_del.an_edge
    while True:
        e.lface = new_lface
        e = e.lnext
        if e is e_start:
            break
    f_prev = f_del.prev
    f_next = f_del.next
    f_next.prev = f_prev
    f_prev.next = f_next


# -- the mesh operations of mesh.h ----------------------------------------------------------------

def make_edge(mesh):
    """One edge, two vertices and a loop."""
    e = _make_edge(mesh.e_head)
    _make_vertex(e, mesh.v_head)
    _make_vertex(e.sym, mesh.v_head)
    _make_face(e, mesh.f_head)
    return e


def splice(e_org, e_dst):
    """Exchange e_org.onext and e_dst.onext: merges or splits vertices and loops. e_dst's vertex
    and face change, e_org's stay."""
    if e_org is e_dst:
        return
    joining_vertices = e_dst.org is not e_org.org
    if joining_vertices:
        _kill_vertex(e_dst.org, e_org.org)
    joining_loops = e_dst.lface is not e_org.lface
    if joining_loops:
        _kill_face(e_dst.lface, e_org.lface)
    _splice(e_dst, e_org)
    if not joining_vertices:
        _make_vertex(e_dst, e_org.org)
        e_org.org.an_edge = e_org
    if not joining_loops:
        _split_face(e_dst, e_org, e_org.lface)
        e_org.lface.an_edge = e_org


def delete(e_del):
    """Remove e_del: joins its two loops, or splits one loop (the new loop holds e_del's
    destination); vertices left without edges go too."""
    e_del_sym = e_del.sym
    joining_loops = e_del.lface is not e_del_sym.lface
    if joining_loops:
        _kill_face(e_del.lface, e_del_sym.lface)
    if e_del.onext is e_del:
        _kill_vertex(e_del.org, None)
    else:
        e_del_sym.lface.an_edge = e_del.sym.lnext
        e_del.org.an_edge = e_del.onext
        _splice(e_del, e_del.sym.lnext)
        if not joining_loops:
            _make_face(e_del, e_del.lface)
    if e_del_sym.onext is e_del_sym:
        _kill_vertex(e_del_sym.org, None)
        _kill_face(e_del_sym.lface, None)
    else:
        e_del.lface.an_edge = e_del_sym.sym.lnext
        e_del_sym.org.an_edge = e_del_sym.onext
        _splice(e_del_sym, e_del_sym.sym.lnext)
    _kill_edge(e_del)


def add_edge_vertex(e_org):
    """A new edge e_new == e_org.lnext whose destination is a new vertex; same left face."""
    e_new = _make_edge(e_org)
    e_new_sym = e_new.sym
    _splice(e_new, e_org.lnext)
    e_new.org = e_org.sym.org
    _make_vertex(e_new_sym, e_new.org)
    e_new.lface = e_new_sym.lface = e_org.lface
    return e_new


def split_edge(e_org):
    """Split e_org in two at a new vertex: e_org, then e_new == e_org.lnext."""
    e_new = add_edge_vertex(e_org).sym
    _splice(e_org.sym, e_org.sym.sym.lnext)
    _splice(e_org.sym, e_new)
    e_org.sym.org = e_new.org
    e_new.sym.org.an_edge = e_new.sym
    e_new.sym.lface = e_org.sym.lface
    e_new.winding = e_org.winding
    e_new.sym.winding = e_org.sym.winding
    return e_new


def connect(e_org, e_dst):
    """A new edge from e_org's destination to e_dst's origin. One loop splits (the new loop is
    e_new.lface) or two join (e_dst's loop goes)."""
    e_new = _make_edge(e_org)
    e_new_sym = e_new.sym
    joining_loops = e_dst.lface is not e_org.lface
    if joining_loops:
        _kill_face(e_dst.lface, e_org.lface)
    _splice(e_new, e_org.lnext)
    _splice(e_new_sym, e_dst)
    e_new.org = e_org.sym.org
    e_new_sym.org = e_dst.org
    e_new.lface = e_new_sym.lface = e_org.lface
    e_org.lface.an_edge = e_new_sym
    if not joining_loops:
        _split_face(e_new, e_new_sym, e_org.lface)
    return e_new


def zap_face(f_zap):
    """Remove a face: its edges get no left face, and edges with no face either side go."""
    e_start = f_zap.an_edge
    e_next = e_start.lnext
    while True:
        e = e_next
        e_next = e.lnext
        e.lface = None
        if e.sym.lface is None:
            if e.onext is e:
                _kill_vertex(e.org, None)
            else:
                e.org.an_edge = e.onext
                _splice(e, e.sym.lnext)
            e_sym = e.sym
            if e_sym.onext is e_sym:
                _kill_vertex(e_sym.org, None)
            else:
                e_sym.org.an_edge = e_sym.onext
                _splice(e_sym, e_sym.sym.lnext)
            _kill_edge(e)
        if e is e_start:
            break
    f_prev = f_zap.prev
    f_next = f_zap.next
    f_next.prev = f_prev
    f_prev.next = f_next


def dismantle(mesh):
    """Break the mesh's reference cycles so that it is freed at once, by reference counting,
    rather than left to Python's cycle collector (thousands of objects per polygon)."""
    e = mesh.e_head.next
    while e is not mesh.e_head:
        e_next = e.next
        for half in (e, e.sym):
            half.next = half.sym = half.onext = half.lnext = half.org = half.lface = half.active_region = None
        e = e_next
    for head in (mesh.v_head, mesh.f_head):
        node = head.next
        while node is not head:
            node_next = node.next
            node.next = node.prev = node.an_edge = None
            node = node_next
        head.next = head.prev = head.an_edge = None
    mesh.e_head.next = mesh.e_head.sym = None
