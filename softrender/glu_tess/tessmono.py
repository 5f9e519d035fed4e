"""After the sweep (libGLU's tessmono.c): triangulate each monotone inside region, or keep only
the edges between inside and outside (boundary only)."""
from . import mesh as M
from .geom import edge_sign, vert_leq


def tessellate_mono_region(face):
    """Triangulate one monotone region (one loop, counter-clockwise), right to left: the upper
    and lower chains are walked together, each new vertex fanning triangles off the chain
    endpoint while they stay counter-clockwise."""
    up = face.an_edge
    while vert_leq(up.sym.org, up.org):
        up = up.onext.sym
    while vert_leq(up.org, up.sym.org):
        up = up.lnext
    lo = up.onext.sym
    while up.lnext is not lo:
        if vert_leq(up.sym.org, lo.org):
            # up.dst is on the left: triangles from lo.org are safe
            while lo.lnext is not up and (vert_leq(lo.lnext.sym.org, lo.lnext.org)
                                          or edge_sign(lo.org, lo.sym.org, lo.lnext.sym.org) <= 0):
                lo = M.connect(lo.lnext, lo).sym
            lo = lo.onext.sym
        else:
            # lo.org is on the left: triangles from up.dst
            while lo.lnext is not up and (vert_leq(up.onext.sym.org, up.onext.sym.sym.org)
                                          or edge_sign(up.sym.org, up.org, up.onext.sym.org) >= 0):
                up = M.connect(up, up.onext.sym).sym
            up = up.lnext
    # lo.org == up.dst is the leftmost vertex: the rest is a fan from it
    while lo.lnext.lnext is not up:
        lo = M.connect(lo.lnext, lo).sym


def tessellate_interior(mesh):
    f = mesh.f_head.next
    while f is not mesh.f_head:
        f_next = f.next                  # not the triangles made from f
        if f.inside:
            tessellate_mono_region(f)
        f = f_next


def discard_exterior(mesh):
    f = mesh.f_head.next
    while f is not mesh.f_head:
        f_next = f.next
        if not f.inside:
            M.zap_face(f)
        f = f_next


def set_winding_number(mesh, value, keep_only_boundary):
    """Boundary edges get winding +-value; the others 0, or deleted when keeping the boundary."""
    e = mesh.e_head.next
    while e is not mesh.e_head:
        e_next = e.next
        if e.sym.lface.inside != e.lface.inside:
            e.winding = value if e.lface.inside else -value
        elif not keep_only_boundary:
            e.winding = 0
        else:
            M.delete(e)
        e = e_next
