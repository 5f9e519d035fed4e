"""The sweep's event queue, as libGLU keeps it (priorityq.c, priorityq-heap.c): the input vertices
sorted once (libGLU's randomised quicksort with its fixed seed, so that vertices at equal
positions come out in libGLU's order), and a binary heap for the intersection vertices the sweep
adds. Handles: negative ones index the sorted array, positive ones the heap."""
from .geom import vert_leq

_MASK64 = (1 << 64) - 1          # libGLU's seed is an unsigned long (64 bits on the reference)


class _Heap:
    """priorityq-heap.c: nodes[i] holds a handle, handles[h] = [key, node]; slot 0 unused."""

    def __init__(self):
        self.nodes = [0, 1]
        self.keys = [None, None]         # by handle
        self.node_of = [0, 0]            # by handle
        self.size = 0
        self.free_list = 0
        self.initialized = False

    def _float_down(self, curr):
        nodes, keys, node_of, size = self.nodes, self.keys, self.node_of, self.size
        h_curr = nodes[curr]
        while True:
            child = curr << 1
            if child < size and vert_leq(keys[nodes[child + 1]], keys[nodes[child]]):
                child += 1
            if child > size or vert_leq(keys[h_curr], keys[nodes[child]]):
                nodes[curr] = h_curr
                node_of[h_curr] = curr
                return
            h_child = nodes[child]
            nodes[curr] = h_child
            node_of[h_child] = curr
            curr = child

    def _float_up(self, curr):
        nodes, keys, node_of = self.nodes, self.keys, self.node_of
        h_curr = nodes[curr]
        while True:
            parent = curr >> 1
            h_parent = nodes[parent]
            if parent == 0 or vert_leq(keys[h_parent], keys[h_curr]):
                nodes[curr] = h_curr
                node_of[h_curr] = curr
                return
            nodes[curr] = h_parent
            node_of[h_parent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, key):
        self.size += 1
        curr = self.size
        while len(self.nodes) <= curr:
            self.nodes.append(0)
        if self.free_list == 0:
            handle = curr
            while len(self.keys) <= handle:
                self.keys.append(None)
                self.node_of.append(0)
        else:
            handle = self.free_list
            self.free_list = self.node_of[handle]
        self.nodes[curr] = handle
        self.node_of[handle] = curr
        self.keys[handle] = key
        if self.initialized:
            self._float_up(curr)
        return handle

    def minimum(self):
        return self.keys[self.nodes[1]] if self.size > 0 else None

    def extract_min(self):
        if self.size == 0:
            return None
        nodes = self.nodes
        h_min = nodes[1]
        key = self.keys[h_min]
        nodes[1] = nodes[self.size]
        self.node_of[nodes[1]] = 1
        self.keys[h_min] = None
        self.node_of[h_min] = self.free_list
        self.free_list = h_min
        self.size -= 1
        if self.size > 0:
            self._float_down(1)
        return key

    def delete(self, handle):
        nodes, node_of = self.nodes, self.node_of
        curr = node_of[handle]
        nodes[curr] = nodes[self.size]
        node_of[nodes[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or vert_leq(self.keys[nodes[curr >> 1]], self.keys[nodes[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        self.keys[handle] = None
        node_of[handle] = self.free_list
        self.free_list = handle


class PriorityQueue:
    """priorityq.c: the sort queue in front of the heap."""

    def __init__(self):
        self.heap = _Heap()
        self.keys = []
        self.order = []
        self.size = 0
        self.initialized = False

    def insert(self, key):
        if self.initialized:
            return self.heap.insert(key)
        self.keys.append(key)
        self.size += 1
        return -len(self.keys)

    def init(self):
        """Sort the keys into descending order, as libGLU's quicksort leaves them."""
        keys = self.keys
        order = list(range(self.size))
        seed = 2016473283
        stack = [(0, self.size - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _MASK64
                i = p + seed % (r - p + 1)
                pivot = order[i]
                order[i] = order[p]
                order[p] = pivot
                pivot_key = keys[pivot]
                i = p - 1
                j = r + 1
                while True:
                    i += 1
                    while not vert_leq(keys[order[i]], pivot_key):
                        i += 1
                    j -= 1
                    while not vert_leq(pivot_key, keys[order[j]]):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if i >= j:
                        break
                order[i], order[j] = order[j], order[i]     # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):              # insertion sort of the short runs
                pivot = order[i]
                pivot_key = keys[pivot]
                j = i
                while j > p and not vert_leq(pivot_key, keys[order[j - 1]]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = pivot
        self.order = order
        self.initialized = True
        self.heap.init()

    def _sort_min(self):
        return self.keys[self.order[self.size - 1]]

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sort_min = self._sort_min()
        if self.heap.size > 0:
            heap_min = self.heap.minimum()
            if vert_leq(heap_min, sort_min):
                return heap_min
        return sort_min

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        sort_min = self._sort_min()
        if self.heap.size > 0 and vert_leq(self.heap.minimum(), sort_min):
            return self.heap.extract_min()
        self.size -= 1
        while self.size > 0 and self._sort_min() is None:
            self.size -= 1
        return sort_min

    def delete(self, handle):
        if handle >= 0:
            self.heap.delete(handle)
            return
        self.keys[-(handle + 1)] = None
        while self.size > 0 and self._sort_min() is None:
            self.size -= 1
