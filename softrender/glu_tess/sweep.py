"""The plane sweep (libGLU's sweep.c, Eric Veach's algorithm): vertices are events taken left to
right (by s, then t); the edges crossing the sweep line are kept in a dictionary ordered bottom to
top, each with the region above it (an ActiveRegion: winding number, inside or not). At each event
the regions that close there are finished (their face learns whether it is inside), the edges that
leave it to the right are inserted, and neighbouring edges are checked for intersections, which
become new vertices (their data from the combine callback). The result: the arrangement of the
contours, split into monotone regions each marked inside or outside by the winding rule.

Every tie-break, test and mesh operation follows libGLU's order: they decide the output.
"""
import math
from bisect import bisect_left

from numpy import float32

from . import mesh as M
from .geom import edge_intersect, edge_sign, vert_eq, vert_l1_dist, vert_leq
from .priorityq import PriorityQueue

MAX_COORD = 1.0e150                      # GLU_TESS_MAX_COORD
SENTINEL_COORD = 4 * MAX_COORD
NEED_COMBINE_CALLBACK = 0x1873c          # GLU_TESS_NEED_COMBINE_CALLBACK

ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO = 0x18722, 0x18723, 0x18724, 0x18725, 0x18726


def is_winding_inside(rule, n):
    if rule == ODD:
        return bool(n & 1)
    if rule == NONZERO:
        return n != 0
    if rule == POSITIVE:
        return n > 0
    if rule == NEGATIVE:
        return n < 0
    return n >= 2 or n <= -2


class DictNode:
    __slots__ = ("key", "next", "prev", "rank")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self
        self.rank = 0.0


class ActiveRegion:
    __slots__ = ("e_up", "node_up", "winding_number", "inside", "sentinel", "dirty", "fix_upper_edge")

    def __init__(self, e_up):
        self.e_up = e_up
        self.node_up = None
        self.winding_number = 0
        self.inside = False
        self.sentinel = False
        self.dirty = False
        self.fix_upper_edge = False


def region_below(reg):
    return reg.node_up.prev.key


def region_above(reg):
    return reg.node_up.next.key


def add_winding(e_dst, e_src):
    e_dst.winding += e_src.winding
    e_dst.sym.winding += e_src.sym.winding


class Sweep:
    """One run of the sweep over a tessellator's mesh. `combine(coords, data, weights)` returns
    (whether the callback gave data, the data); `error(code)` reports an error."""

    def __init__(self, mesh, winding_rule, combine, error):
        self.mesh = mesh
        self.rule = winding_rule
        self.combine = combine
        self.error = error
        self.fatal_error = False
        self.event = None
        self.dict_head = DictNode(None)
        self.dict_nodes = []                 # the list's nodes bottom to top, for bisection
        self.dict_ranks = []                 # their ranks, increasing: a node's place in O(log n)
        self.pq = None

    # -- the edge dictionary (dict.c, a sorted linked list) --------------------------------------
    # libGLU walks the list; the same list is also kept as an array ordered bottom to top, so
    # that dict_search bisects it: the dictionary is sorted at every event (the sweep's
    # invariant), so the first node at or above a key is the one the walk finds.

    def edge_leq(self, reg1, reg2):
        """Whether reg1's upper edge is at or below reg2's at the sweep event (both edges directed
        right to left); edges meeting at the event are ordered by slope."""
        event = self.event
        e1 = reg1.e_up
        e2 = reg2.e_up
        e1_dst = e1.sym.org
        e2_dst = e2.sym.org
        if e1_dst is event:
            if e2_dst is event:
                if vert_leq(e1.org, e2.org):
                    return edge_sign(e2_dst, e1.org, e2.org) <= 0
                return edge_sign(e1_dst, e2.org, e1.org) >= 0
            # edge_sign(e2_dst, event, e2.org) <= 0, inlined: the search for a new vertex's
            # region compares this way every edge below it
            o2 = e2.org
            gap_l = event.s - e2_dst.s
            gap_r = o2.s - event.s
            if gap_l + gap_r > 0:
                return (event.t - o2.t) * gap_l + (event.t - e2_dst.t) * gap_r <= 0
            return True
        if e2_dst is event:
            return edge_sign(e1_dst, event, e1.org) >= 0
        # edge_eval(e1_dst, event, e1.org) >= edge_eval(e2_dst, event, e2.org), inlined (the
        # dictionary's searches call this most)
        s, t = event.s, event.t
        o1 = e1.org
        gap_l = s - e1_dst.s
        gap_r = o1.s - s
        if gap_l + gap_r > 0:
            if gap_l < gap_r:
                t1 = (t - e1_dst.t) + (e1_dst.t - o1.t) * (gap_l / (gap_l + gap_r))
            else:
                t1 = (t - o1.t) + (o1.t - e1_dst.t) * (gap_r / (gap_l + gap_r))
        else:
            t1 = 0.0
        o2 = e2.org
        gap_l = s - e2_dst.s
        gap_r = o2.s - s
        if gap_l + gap_r > 0:
            if gap_l < gap_r:
                t2 = (t - e2_dst.t) + (e2_dst.t - o2.t) * (gap_l / (gap_l + gap_r))
            else:
                t2 = (t - o2.t) + (o2.t - e2_dst.t) * (gap_r / (gap_l + gap_r))
        else:
            t2 = 0.0
        return t1 >= t2

    def dict_insert_before(self, node, key):
        while True:
            node = node.prev
            if node.key is None or self.edge_leq(node.key, key):
                break
        new = DictNode(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        self._rank_after(node, new)
        return new

    def _rank_after(self, node, new):
        """Place `new` in the array just above `node` (the head: at the bottom), ranked between
        its neighbours; the ranks are renumbered when halving runs out of precision."""
        ranks = self.dict_ranks
        at = 0 if node is self.dict_head else bisect_left(ranks, node.rank) + 1
        low = ranks[at - 1] if at > 0 else None
        high = ranks[at] if at < len(ranks) else None
        if low is None:
            rank = 0.0 if high is None else high - 1.0
        elif high is None:
            rank = low + 1.0
        else:
            rank = (low + high) * 0.5
            if not low < rank < high:
                for index, other in enumerate(self.dict_nodes):
                    other.rank = ranks[index] = float(index)
                rank = at - 0.5
        new.rank = rank
        ranks.insert(at, rank)
        self.dict_nodes.insert(at, new)

    def dict_search(self, key):
        """The first node from the bottom whose region is at or above `key`'s (the head when
        none is), found by bisection. The key's edge ends at the event (connect_left_vertex's
        probe): edge_leq's branch for that is inlined for the edges that do not."""
        event = self.event
        nodes = self.dict_nodes
        low, high = 0, len(nodes)
        if key.e_up.sym.org is not event:
            while low < high:
                mid = (low + high) // 2
                if self.edge_leq(key, nodes[mid].key):
                    high = mid
                else:
                    low = mid + 1
            return nodes[low] if low < len(nodes) else self.dict_head
        s, t = event.s, event.t
        while low < high:
            mid = (low + high) // 2
            reg = nodes[mid].key
            e2 = reg.e_up
            e2_dst = e2.sym.org
            if e2_dst is event:
                at_or_above = self.edge_leq(key, reg)
            else:
                o2 = e2.org
                gap_l = s - e2_dst.s
                gap_r = o2.s - s
                at_or_above = gap_l + gap_r <= 0 or (t - o2.t) * gap_l + (t - e2_dst.t) * gap_r <= 0
            if at_or_above:
                high = mid
            else:
                low = mid + 1
        return nodes[low] if low < len(nodes) else self.dict_head

    def dict_delete(self, node):
        node.next.prev = node.prev
        node.prev.next = node.next
        at = bisect_left(self.dict_ranks, node.rank)
        del self.dict_ranks[at]
        del self.dict_nodes[at]

    # -- regions ----------------------------------------------------------------------------------

    def delete_region(self, reg):
        reg.e_up.active_region = None
        self.dict_delete(reg.node_up)

    @staticmethod
    def fix_upper_edge(reg, new_edge):
        """Replace a temporary upper edge (see connect_right_vertex) by new_edge."""
        M.delete(reg.e_up)
        reg.fix_upper_edge = False
        reg.e_up = new_edge
        new_edge.active_region = reg

    def top_left_region(self, reg):
        org = reg.e_up.org
        while True:
            reg = region_above(reg)
            if reg.e_up.org is not org:
                break
        if reg.fix_upper_edge:
            e = M.connect(region_below(reg).e_up.sym, reg.e_up.lnext)
            self.fix_upper_edge(reg, e)
            reg = region_above(reg)
        return reg

    @staticmethod
    def top_right_region(reg):
        dst = reg.e_up.sym.org
        while True:
            reg = region_above(reg)
            if reg.e_up.sym.org is not dst:
                return reg

    def add_region_below(self, reg_above, e_new_up):
        reg = ActiveRegion(e_new_up)
        reg.node_up = self.dict_insert_before(reg_above.node_up, reg)
        e_new_up.active_region = reg
        return reg

    def compute_winding(self, reg):
        reg.winding_number = region_above(reg).winding_number + reg.e_up.winding
        reg.inside = is_winding_inside(self.rule, reg.winding_number)

    def finish_region(self, reg):
        """The region closes: its face learns whether it is inside."""
        e = reg.e_up
        f = e.lface
        f.inside = reg.inside
        f.an_edge = e
        self.delete_region(reg)

    def finish_left_regions(self, reg_first, reg_last):
        """Finish the regions below reg_first whose edges share its origin, down to reg_last (or
        as far as they go), relinking the mesh about that vertex to the dictionary's order."""
        reg_prev = reg_first
        e_prev = reg_first.e_up
        while reg_prev is not reg_last:
            reg_prev.fix_upper_edge = False
            reg = region_below(reg_prev)
            e = reg.e_up
            if e.org is not e_prev.org:
                if not reg.fix_upper_edge:
                    self.finish_region(reg_prev)
                    break
                e = M.connect(e_prev.onext.sym, e.sym)
                self.fix_upper_edge(reg, e)
            if e_prev.onext is not e:
                M.splice(e.sym.lnext, e)
                M.splice(e_prev, e)
            self.finish_region(reg_prev)
            e_prev = reg.e_up
            reg_prev = reg
        return e_prev

    def add_right_edges(self, reg_up, e_first, e_last, e_top_left, clean_up):
        """Insert the right-going edges e_first .. (before) e_last of one vertex below reg_up,
        set their regions' winding numbers and relink the mesh to the dictionary's order."""
        e = e_first
        while True:
            self.add_region_below(reg_up, e.sym)
            e = e.onext
            if e is e_last:
                break
        if e_top_left is None:
            e_top_left = region_below(reg_up).e_up.sym.onext
        reg_prev = reg_up
        e_prev = e_top_left
        first_time = True
        rule = self.rule
        while True:
            reg = region_below(reg_prev)
            e = reg.e_up.sym
            if e.org is not e_prev.org:
                break
            if e.onext is not e_prev:
                M.splice(e.sym.lnext, e)
                M.splice(e_prev.sym.lnext, e)
            reg.winding_number = reg_prev.winding_number - e.winding
            reg.inside = is_winding_inside(rule, reg.winding_number)
            reg_prev.dirty = True
            if not first_time and self.check_for_right_splice(reg_prev):
                add_winding(e, e_prev)
                self.delete_region(reg_prev)
                M.delete(e_prev)
            first_time = False
            reg_prev = reg
            e_prev = e
        reg_prev.dirty = True
        if clean_up:
            self.walk_dirty_regions(reg_prev)

    # -- new vertices and their data ---------------------------------------------------------------

    def call_combine(self, isect, data, weights, needed):
        given, isect.data = self.combine(tuple(isect.coords), data, weights)
        if not given:
            isect.data = None
            if not needed:
                isect.data = data[0]
            elif not self.fatal_error:
                self.error(NEED_COMBINE_CALLBACK)
                self.fatal_error = True

    def splice_merge_vertices(self, e1, e2):
        """Two vertices at one position become e1.org (e2.org goes)."""
        data = [e1.org.data, e2.org.data, None, None]
        self.call_combine(e1.org, data, [0.5, 0.5, 0.0, 0.0], False)
        M.splice(e1, e2)

    @staticmethod
    def _vertex_weights(isect_st, org, dst, coords):
        """Each edge gives half the weight, split between its ends by L1 distance; the weights
        are GLfloat, as libGLU's, and the coordinates accumulate them rounded so."""
        t1 = vert_l1_dist(org, isect_st)
        t2 = vert_l1_dist(dst, isect_st)
        total = t1 + t2
        w0 = float(float32(0.5 * t2 / total)) if total else math.nan
        w1 = float(float32(0.5 * t1 / total)) if total else math.nan
        for k in range(3):
            coords[k] += w0 * org.coords[k] + w1 * dst.coords[k]
        return w0, w1

    def get_intersect_data(self, isect, org_up, dst_up, org_lo, dst_lo):
        coords = [0.0, 0.0, 0.0]
        w = self._vertex_weights(isect, org_up, dst_up, coords)
        w += self._vertex_weights(isect, org_lo, dst_lo, coords)
        isect.coords = tuple(coords)
        self.call_combine(isect, [org_up.data, dst_up.data, org_lo.data, dst_lo.data], list(w), True)

    # -- keeping the dictionary's invariants --------------------------------------------------------

    def check_for_right_splice(self, reg_up):
        """Make sure reg_up's upper edge origin is above its lower edge (or the lower one's below
        the upper), splicing the offending vertex into the other edge where it is not."""
        reg_lo = region_below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if vert_leq(e_up.org, e_lo.org):
            if edge_sign(e_lo.sym.org, e_up.org, e_lo.org) > 0:
                return False
            if not vert_eq(e_up.org, e_lo.org):
                M.split_edge(e_lo.sym)
                M.splice(e_up, e_lo.sym.lnext)
                reg_up.dirty = reg_lo.dirty = True
            elif e_up.org is not e_lo.org:
                self.pq.delete(e_up.org.pq_handle)
                self.splice_merge_vertices(e_lo.sym.lnext, e_up)
        else:
            if edge_sign(e_up.sym.org, e_lo.org, e_up.org) < 0:
                return False
            reg_up.dirty = True
            above = region_above(reg_up)
            if above is not None:
                above.dirty = True
            M.split_edge(e_up.sym)
            M.splice(e_lo.sym.lnext, e_up)
        return True

    def check_for_left_splice(self, reg_up):
        """The same for the destinations."""
        reg_lo = region_below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if vert_leq(e_up.sym.org, e_lo.sym.org):
            if edge_sign(e_up.sym.org, e_lo.sym.org, e_up.org) < 0:
                return False
            reg_up.dirty = True
            above = region_above(reg_up)
            if above is not None:
                above.dirty = True
            e = M.split_edge(e_up)
            M.splice(e_lo.sym, e)
            e.lface.inside = reg_up.inside
        else:
            if edge_sign(e_lo.sym.org, e_up.sym.org, e_lo.org) > 0:
                return False
            reg_up.dirty = reg_lo.dirty = True
            e = M.split_edge(e_lo)
            M.splice(e_up.lnext, e_lo.sym)
            e.sym.lface.inside = reg_up.inside
        return True

    def check_for_intersect(self, reg_up):
        """Whether reg_up's two edges cross; if they do, add the crossing as a vertex. Returns
        True where that recursed into add_right_edges (the dirty regions are all walked then)."""
        reg_lo = region_below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        org_up = e_up.org
        org_lo = e_lo.org
        dst_up = e_up.sym.org
        dst_lo = e_lo.sym.org
        event = self.event
        if org_up is org_lo:
            return False
        if min(org_up.t, dst_up.t) > max(org_lo.t, dst_lo.t):
            return False
        if vert_leq(org_up, org_lo):
            if edge_sign(dst_lo, org_up, org_lo) > 0:
                return False
        elif edge_sign(dst_up, org_lo, org_up) < 0:
            return False

        isect = M.Vertex()
        isect.s, isect.t = edge_intersect(dst_up, org_up, dst_lo, org_lo)
        if vert_leq(isect, event):
            isect.s, isect.t = event.s, event.t          # left of the sweep line: use the event
        org_min = org_up if vert_leq(org_up, org_lo) else org_lo
        if vert_leq(org_min, isect):
            isect.s, isect.t = org_min.s, org_min.t      # right of the rightmost origin
        if vert_eq(isect, org_up) or vert_eq(isect, org_lo):
            self.check_for_right_splice(reg_up)
            return False

        if ((not vert_eq(dst_up, event) and edge_sign(dst_up, event, isect) >= 0)
                or (not vert_eq(dst_lo, event) and edge_sign(dst_lo, event, isect) <= 0)):
            # the new edges would pass on the wrong side of the event (rounding)
            if dst_lo is event:
                M.split_edge(e_up.sym)
                M.splice(e_lo.sym, e_up)
                reg_up = self.top_left_region(reg_up)
                e_up = region_below(reg_up).e_up
                self.finish_left_regions(region_below(reg_up), reg_lo)
                self.add_right_edges(reg_up, e_up.sym.lnext, e_up, e_up, True)
                return True
            if dst_up is event:
                M.split_edge(e_lo.sym)
                M.splice(e_up.lnext, e_lo.sym.lnext)
                reg_lo = reg_up
                reg_up = self.top_right_region(reg_up)
                e = region_below(reg_up).e_up.sym.onext
                reg_lo.e_up = e_lo.sym.lnext
                e_lo = self.finish_left_regions(reg_lo, None)
                self.add_right_edges(reg_up, e_lo.onext, e_up.sym.onext, e, True)
                return True
            if edge_sign(dst_up, event, isect) >= 0:
                region_above(reg_up).dirty = reg_up.dirty = True
                M.split_edge(e_up.sym)
                e_up.org.s, e_up.org.t = event.s, event.t
            if edge_sign(dst_lo, event, isect) <= 0:
                reg_up.dirty = reg_lo.dirty = True
                M.split_edge(e_lo.sym)
                e_lo.org.s, e_lo.org.t = event.s, event.t
            return False

        # the general case: split both edges and splice them at the new vertex
        M.split_edge(e_up.sym)
        M.split_edge(e_lo.sym)
        M.splice(e_lo.sym.lnext, e_up)
        v = e_up.org
        v.s, v.t = isect.s, isect.t
        v.pq_handle = self.pq.insert(v)
        self.get_intersect_data(v, org_up, dst_up, org_lo, dst_lo)
        region_above(reg_up).dirty = reg_up.dirty = reg_lo.dirty = True
        return False

    def walk_dirty_regions(self, reg_up):
        """Restore the dictionary's invariants in every dirty region, from the bottom up."""
        reg_lo = region_below(reg_up)
        while True:
            while reg_lo.dirty:
                reg_up = reg_lo
                reg_lo = region_below(reg_lo)
            if not reg_up.dirty:
                reg_lo = reg_up
                reg_up = region_above(reg_up)
                if reg_up is None or not reg_up.dirty:
                    return
            reg_up.dirty = False
            e_up = reg_up.e_up
            e_lo = reg_lo.e_up
            if e_up.sym.org is not e_lo.sym.org:
                if self.check_for_left_splice(reg_up):
                    if reg_lo.fix_upper_edge:
                        self.delete_region(reg_lo)
                        M.delete(e_lo)
                        reg_lo = region_below(reg_up)
                        e_lo = reg_lo.e_up
                    elif reg_up.fix_upper_edge:
                        self.delete_region(reg_up)
                        M.delete(e_up)
                        reg_up = region_above(reg_lo)
                        e_up = reg_up.e_up
            if e_up.org is not e_lo.org:
                if (e_up.sym.org is not e_lo.sym.org and not reg_up.fix_upper_edge
                        and not reg_lo.fix_upper_edge
                        and (e_up.sym.org is self.event or e_lo.sym.org is self.event)):
                    if self.check_for_intersect(reg_up):
                        return
                else:
                    self.check_for_right_splice(reg_up)
            if e_up.org is e_lo.org and e_up.sym.org is e_lo.sym.org:
                add_winding(e_lo, e_up)           # a loop of two edges: delete it
                self.delete_region(reg_up)
                M.delete(e_up)
                reg_up = region_above(reg_lo)

    # -- events -------------------------------------------------------------------------------------

    def connect_right_vertex(self, reg_up, e_bottom_left):
        """The event has only left-going edges: the regions above and below it merge. Connect it
        to the nearer chain with a temporary edge (fix_upper_edge) unless it is degenerate."""
        e_top_left = e_bottom_left.onext
        reg_lo = region_below(reg_up)
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        degenerate = False
        if e_up.sym.org is not e_lo.sym.org:
            self.check_for_intersect(reg_up)
        if vert_eq(e_up.org, self.event):
            M.splice(e_top_left.sym.lnext, e_up)
            reg_up = self.top_left_region(reg_up)
            e_top_left = region_below(reg_up).e_up
            self.finish_left_regions(region_below(reg_up), reg_lo)
            degenerate = True
        if vert_eq(e_lo.org, self.event):
            M.splice(e_bottom_left, e_lo.sym.lnext)
            e_bottom_left = self.finish_left_regions(reg_lo, None)
            degenerate = True
        if degenerate:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)
            return
        e_new = e_lo.sym.lnext if vert_leq(e_lo.org, e_up.org) else e_up
        e_new = M.connect(e_bottom_left.onext.sym, e_new)
        self.add_right_edges(reg_up, e_new, e_new.onext, e_new.onext, False)
        e_new.sym.active_region.fix_upper_edge = True
        self.walk_dirty_regions(reg_up)

    def connect_left_degenerate(self, reg_up, v_event):
        """The event lies on an edge already in the dictionary: splice it in."""
        e = reg_up.e_up
        if vert_eq(e.org, v_event):
            self.splice_merge_vertices(e, v_event.an_edge)
            return
        if not vert_eq(e.sym.org, v_event):
            M.split_edge(e.sym)
            if reg_up.fix_upper_edge:
                M.delete(e.onext)
                reg_up.fix_upper_edge = False
            M.splice(v_event.an_edge, e)
            self.sweep_event(v_event)
            return
        reg_up = self.top_right_region(reg_up)
        reg = region_below(reg_up)
        e_top_right = reg.e_up.sym
        e_top_left = e_last = e_top_right.onext
        if reg.fix_upper_edge:
            self.delete_region(reg)
            M.delete(e_top_right)
            e_top_right = e_top_left.sym.lnext
        M.splice(v_event.an_edge, e_top_right)
        if not vert_leq(e_top_left.sym.org, e_top_left.org):
            e_top_left = None
        self.add_right_edges(reg_up, e_top_right.onext, e_last, e_top_left, True)

    def connect_left_vertex(self, v_event):
        """The event has only right-going edges: find the region it lies in and connect it to
        that region's rightmost processed vertex (where the region is inside)."""
        probe = ActiveRegion(v_event.an_edge.sym)
        reg_up = self.dict_search(probe).key
        if reg_up is None:
            return
        reg_lo = region_below(reg_up)
        if reg_lo is None:
            return
        e_up = reg_up.e_up
        e_lo = reg_lo.e_up
        if edge_sign(e_up.sym.org, v_event, e_up.org) == 0:
            self.connect_left_degenerate(reg_up, v_event)
            return
        reg = reg_up if vert_leq(e_lo.sym.org, e_up.sym.org) else reg_lo
        if reg_up.inside or reg.fix_upper_edge:
            if reg is reg_up:
                e_new = M.connect(v_event.an_edge.sym, e_up.lnext)
            else:
                e_new = M.connect(e_lo.sym.onext.sym, v_event.an_edge).sym
            if reg.fix_upper_edge:
                self.fix_upper_edge(reg, e_new)
            else:
                self.compute_winding(self.add_region_below(reg_up, e_new))
            self.sweep_event(v_event)
        else:
            self.add_right_edges(reg_up, v_event.an_edge, v_event.an_edge, None, True)

    def sweep_event(self, v_event):
        self.event = v_event
        e = v_event.an_edge
        while e.active_region is None:
            e = e.onext
            if e is v_event.an_edge:
                self.connect_left_vertex(v_event)      # all its edges go right
                return
        reg_up = self.top_left_region(e.active_region)
        reg = region_below(reg_up)
        e_top_left = reg.e_up
        e_bottom_left = self.finish_left_regions(reg, None)
        if e_bottom_left.onext is e_top_left:
            self.connect_right_vertex(reg_up, e_bottom_left)
        else:
            self.add_right_edges(reg_up, e_bottom_left.onext, e_top_left, e_top_left, True)

    # -- the whole sweep -----------------------------------------------------------------------------

    def add_sentinel(self, t):
        e = M.make_edge(self.mesh)
        e.org.s = SENTINEL_COORD
        e.org.t = t
        e.sym.org.s = -SENTINEL_COORD
        e.sym.org.t = t
        self.event = e.sym.org
        reg = ActiveRegion(e)
        reg.sentinel = True
        reg.node_up = self.dict_insert_before(self.dict_head, reg)

    def remove_degenerate_edges(self):
        """Zero-length edges go, and contours of fewer than three vertices."""
        e_head = self.mesh.e_head
        e = e_head.next
        while e is not e_head:
            e_next = e.next
            e_lnext = e.lnext
            if vert_eq(e.org, e.sym.org) and e.lnext.lnext is not e:
                self.splice_merge_vertices(e_lnext, e)
                M.delete(e)
                e = e_lnext
                e_lnext = e.lnext
            if e_lnext.lnext is e:
                if e_lnext is not e:
                    if e_lnext is e_next or e_lnext is e_next.sym:
                        e_next = e_next.next
                    M.delete(e_lnext)
                if e is e_next or e is e_next.sym:
                    e_next = e_next.next
                M.delete(e)
            e = e_next

    def init_priority_queue(self):
        pq = self.pq = PriorityQueue()
        for v in self.mesh.vertices():
            v.pq_handle = pq.insert(v)
        pq.init()

    def remove_degenerate_faces(self):
        """Faces of two edges that the walk of dirty regions could not delete safely."""
        f_head = self.mesh.f_head
        f = f_head.next
        while f is not f_head:
            f_next = f.next
            e = f.an_edge
            if e.lnext.lnext is e:
                add_winding(e.onext, e)
                M.delete(e)
            f = f_next

    def compute_interior(self):
        """libGLU's __gl_computeInterior."""
        self.fatal_error = False
        self.remove_degenerate_edges()
        self.init_priority_queue()
        self.add_sentinel(-SENTINEL_COORD)
        self.add_sentinel(SENTINEL_COORD)
        pq = self.pq
        while True:
            v = pq.extract_min()
            if v is None:
                break
            while True:
                v_next = pq.minimum()
                if v_next is None or not vert_eq(v_next, v):
                    break
                v_next = pq.extract_min()          # vertices at one position merge first
                self.splice_merge_vertices(v.an_edge, v_next.an_edge)
            self.sweep_event(v)
        while True:
            reg = self.dict_head.next.key
            if reg is None:
                break
            self.delete_region(reg)
        self.remove_degenerate_faces()
