"""Context: owns the GL state, the framebuffer and the vertices waiting to be drawn.

Vertices given between glBegin and glEnd accumulate packed as float64 (with their normals while
lighting is on), their colours in a list; whole batches go through the
pipeline (pipeline/draw.py) when something needs the result: a state change that affects drawing,
a read-back, glFinish/glFlush, or a vertex-array draw.
"""
import struct
import threading
from itertools import chain

import numpy as np

from . import arguments
from . import constants as C
from . import pixel_path
from .errors import GL_NO_ERROR, GL_OUT_OF_MEMORY, EngineError, GLError
from .pipeline import draw
from .pipeline.assemble import Primitives
from .pipeline.framebuffer import Framebuffer
from .state.gl_state import State
from .state.accuracy import Accuracy
from .state.texture import enabled_units, texgen_needs_normals

# The current context. PyOpenGL's is per thread. While one thread alone makes contexts current it
# is this global (and what it publishes goes to the listeners below, so glVertex costs two calls);
# the first make_current from another thread switches to per-thread storage for good (_threads):
# then _current stays None, the listeners get dispatchers that read the calling thread's values,
# and current_context() reads the thread's own.
_current = None
_owner = None           # the thread that made contexts current before any other did
_threads = None         # _PerThread, once a second thread has made a context current
_owner_values = None    # the owner's context, sink and targets at the switch
# Functions to tell which callable receives glVertex* now (softrender.GL registers one): the
# current context's appender between glBegin and glEnd, else `ignore_vertex`. Rebinding one name
# at glBegin keeps the per-vertex path to two calls and two list appends.
vertex_sink_listeners = []
# Likewise told where glColor* and glNormal* store the current colour and normal: the current
# context's State, or between glBegin and glEnd, until the batch's first such call, a
# FirstCallWatch that notes where that call came and then hands the attribute back to the State.
state_listeners = []


_published = (None, None)
_published_sink = None


def _publish_state(color_target, normal_target):
    global _published
    if _threads is not None:
        _threads.targets = (color_target, normal_target)
    elif (color_target, normal_target) != _published:   # glBegin/glEnd pairs mostly change nothing
        _published = (color_target, normal_target)
        for listener in state_listeners:
            listener(color_target, normal_target)


class FirstCallWatch:
    """Stands for the State as the target of glColor* (or glNormal*) inside glBegin/glEnd until
    the batch's first such call: Mesa's vbo grows its vertex format there and draws the
    vertices before it as a draw of their own. The call is seen once, so watching costs nothing
    per vertex."""

    __slots__ = ("ctx", "attribute", "first_vertex_field")

    def __init__(self, ctx, attribute, first_vertex_field):
        object.__setattr__(self, "ctx", ctx)
        object.__setattr__(self, "attribute", attribute)
        object.__setattr__(self, "first_vertex_field", first_vertex_field)

    def __getattr__(self, name):
        return getattr(self.ctx.state, name)

    def __setattr__(self, name, value):
        ctx = self.ctx
        setattr(ctx.state, name, value)
        if name == self.attribute:
            setattr(ctx, self.first_vertex_field, ctx.batch_count())
            ctx.publish_attribute_targets()


def current_context():
    """The calling thread's current context (None when it has none)."""
    if _threads is None:
        return _current if threading.get_ident() == _owner else None
    return _threads.ctx


def _no_context(*args):
    from .gl_base import _ctx
    _ctx()          # raises NoContextError


class _NoContextState:
    """The colour and normal target of a thread with no current context: using it raises."""

    def __getattr__(self, name):
        _no_context()

    def __setattr__(self, name, value):
        _no_context()


class _PerThread(threading.local):
    """Each thread's current context and what it published; the thread that made contexts current
    before the switch starts from the values it had."""

    def __init__(self):
        if threading.get_ident() == _owner:
            self.ctx, self.sink, self.targets = _owner_values
        else:
            self.ctx, self.sink, self.targets = None, _no_context, (_NoContextState(),) * 2


class _ThreadTarget:
    """Stands for the calling thread's colour (0) or normal (1) target."""

    __slots__ = ("which",)

    def __init__(self, which):
        object.__setattr__(self, "which", which)

    def __getattr__(self, name):
        return getattr(_threads.targets[self.which], name)

    def __setattr__(self, name, value):
        setattr(_threads.targets[self.which], name, value)


def _thread_vertex(x, y, z, w):
    _threads.sink(x, y, z, w)


def _switch_to_threads():
    """A second thread makes a context current: from now on each thread has its own."""
    global _threads, _current, _owner_values
    _owner_values = (_current, _published_sink or _no_context, _published)
    _threads = _PerThread()
    _current = None
    for listener in vertex_sink_listeners:
        listener(_thread_vertex)
    for listener in state_listeners:
        listener(_ThreadTarget(0), _ThreadTarget(1))


_TEXCOORD_PAD = (0.0, 0.0, 0.0, 1.0)     # what a short texture coordinate or colour is completed with
_VERTEX = struct.Struct("4d")          # an unlit immediate-mode vertex: x, y, z, w
_LIT_VERTEX = struct.Struct("7d")      # a lit immediate-mode vertex: x, y, z, w, nx, ny, nz
# Packing is the argument check: struct's "d" takes exactly what ctypes' GLdouble takes (anything
# with __float__ or __index__ but text; OverflowError for ints past a double), and a packed batch
# converts to an array faster than a list of tuples, which pays for the check.
_PACK_ERRORS = (struct.error, TypeError, ValueError, OverflowError)


def ignore_vertex(x, y, z, w):
    """glVertex outside glBegin/glEnd: no vertex (Mesa ignores it, with no error), but PyOpenGL
    still converts the arguments."""
    try:
        _VERTEX.pack(x, y, z, w)
    except _PACK_ERRORS:
        raise arguments.first_wrong((x, y, z, w)) from None


def _publish_sink(sink):
    global _published_sink
    if _threads is not None:
        _threads.sink = sink
        return
    _published_sink = sink
    for listener in vertex_sink_listeners:
        listener(sink)


def _rows(rows: list, width: int, constant_check: bool = False) -> np.ndarray:
    """float32 (n, width) from a list of tuples: np.fromiter over the flattened values is about
    twice as fast as np.array on a list of tuples; a list holding one value throughout (a colour
    or normal set once for many vertices) becomes a broadcast view."""
    try:
        if constant_check and rows.count(rows[0]) == len(rows):
            return np.broadcast_to(np.asarray(rows[0], dtype=np.float32), (len(rows), width))
        return np.fromiter(chain.from_iterable(rows), dtype=np.float32,
                           count=len(rows) * width).reshape(-1, width)
    except (TypeError, ValueError):
        bad = next(r for r in rows if not all(isinstance(v, (int, float, np.number)) for v in r))
        raise BatchValueError(bad) from None


def _gather(elements, indices):
    """elements[indices] for a slice or an index array (indices >= 0), or None when an index is
    past the end (or there are no elements)."""
    if elements is None:
        return None
    if isinstance(indices, slice):
        return elements[indices] if indices.stop <= len(elements) else None
    return elements[indices] if not len(indices) or indices.max() < len(elements) else None


class BatchValueError(TypeError):
    """A glNormal3f/3d call was given something that is not a number yet passed the call's cheap
    check (`value * 1.0`: ctypes.ArgumentError for text, None, lists, huge ints, as PyOpenGL raises
    it; glVertex* and glColor* check exactly): a numpy array of several values. It shows at the
    next lit vertex or at the draw that reads the normal; the batch is dropped."""

    def __init__(self, values):
        super().__init__(f"softrender: a vertex attribute call (glVertex*, glColor*, glNormal*) was "
                         f"given {values!r}; its arguments must be numbers. The pending vertices "
                         f"were dropped.")


class AttributeChanges:
    """A vertex attribute that costs nothing per vertex: its value at the batch's start and each
    change as (first vertex, value), expanded to one value per vertex only at the flush."""

    def __init__(self, start):
        self.start, self.changes = start, []

    def change(self, vertex: int, value):
        self.changes.append((vertex, value))

    def per_vertex(self, count: int, dtype):
        """One value per vertex, or None when the value never changed."""
        if not self.changes:
            return None
        firsts = [0] + [vertex for vertex, _ in self.changes] + [count]
        values = [self.start] + [value for _, value in self.changes]
        return np.repeat(np.array(values, dtype=dtype), np.diff(firsts), axis=0)


class Context:
    """A framebuffer of width x height pixels and its GL state.

    The framebuffer has what an OSMesa context can be given: 8-bit RGB colour with (`alpha_bits=8`,
    the default) or without (0) alpha, a 24-bit depth buffer (`depth_bits=24`, or 0 for none), an
    8-bit stencil buffer (`stencil_bits=8`, or 0) and an accumulation buffer of 16 bits per
    channel (`accum_bits=16`; the default 0 is none). The GL_*_BITS queries answer from these.

    `lighting_model` chooses the lighting equation: "opengl" (the default: OpenGL's, computed as
    Mesa computes it) or "course" (the course text's simplified formulas, see
    softrender.pipeline.lighting.course_colors). `texture_model` likewise chooses the nearest
    texel: "opengl" (floor(u * size)) or "course" (the course text's round(u * size); see
    softrender.pipeline.texture).

    `perspective`, `color_planes` and `lighting_rate` trade exactness for time (see
    softrender.state.accuracy): the defaults (True, "float32", "shade-model") are llvmpipe's
    arithmetic; False / "float64" / "vertex" or "pixel" are cheaper or other forms.
    """

    def __init__(self, width: int, height: int, lighting_model: str = "opengl", *,
                 alpha_bits: int = 8, depth_bits: int = 24, stencil_bits: int = 8,
                 accum_bits: int = 0, texture_model: str = "opengl", perspective: bool = True,
                 color_planes: str = "float32", lighting_rate: str = "shade-model"):
        if not (isinstance(width, int) and isinstance(height, int) and 0 < width <= 16384
                and 0 < height <= 16384):
            raise ValueError(f"Context size must be positive integers up to 16384, got {width}x{height}")
        self.width, self.height = width, height
        self.framebuffer = Framebuffer(width, height, alpha_bits, depth_bits, stencil_bits, accum_bits)
        self.state = State(width, height)
        self.state.light.set_model(lighting_model)
        self.state.textures.set_model(texture_model)
        self.state.accuracy = Accuracy(perspective, color_planes, lighting_rate)
        self.state.visual.update(alpha_bits=alpha_bits, depth_bits=depth_bits,
                                 stencil_bits=stencil_bits, accum_bits=accum_bits)
        self.error = GL_NO_ERROR
        self.begin_mode = None          # the glBegin mode while inside glBegin/glEnd
        self.bitmap_cache = None        # glBitmap's waiting bitmaps (pixel_path.BitmapCache)
        self._color_watch = FirstCallWatch(self, "color", "per_vertex_colors_from")
        self._normal_watch = FirstCallWatch(self, "normal", "per_vertex_normals_from")
        # The display list being compiled (display_lists.Compilation), which wraps the vertex sink
        # and the attribute targets published while it records.
        self.recorder = None
        # Lists running (glCallList depth): Mesa draws a list's glBegin/glEnd blocks through its
        # display-list vertex store, which makes GL_QUADS indexed triangles (their split differs)
        self.list_depth = 0
        # softrender.pick's FrameRecorder while picking is enabled (None: nothing is kept)
        self.pick_recorder = None
        # softrender.frame_profile's FrameProfile while a frame is profiled (None: nothing counted)
        self.profile = None
        self._sink_layout = (False, True)
        self._reset_batch()

    def make_current(self):
        """Make this the calling thread's current context."""
        global _current, _owner
        if _threads is None:
            me = threading.get_ident()
            if _owner is None or _owner == me:
                _owner, _current = me, self
            else:
                _switch_to_threads()
        if _threads is not None:
            _threads.ctx = self
        self.republish()
        return self

    def republish(self):
        """Publish the vertex sink and attribute targets again (a list's compilation began or
        ended)."""
        self.publish_attribute_targets()
        self.publish_sink(self._sink if self.begin_mode is not None else ignore_vertex)

    def publish_sink(self, sink):
        if self.recorder is not None:
            sink = self.recorder.vertex_sink(sink)
        _publish_sink(sink)

    # -- errors --------------------------------------------------------------------------------
    def set_error(self, code: int):
        """Record an error; like Mesa, only the first stays until glGetError reads it."""
        if self.error == GL_NO_ERROR:
            self.error = code

    def take_error(self) -> int:
        code, self.error = self.error, GL_NO_ERROR
        return code

    # -- immediate mode --------------------------------------------------------------------------
    def _reset_batch(self):
        self.batch_positions = bytearray()    # unlit batches: x, y, z, w per vertex, packed
        self.batch_colors = []
        # Lit batches (lighting cannot change within a batch: enabling it flushes): x, y, z, w and
        # the normal nx, ny, nz per vertex, packed as float64 (struct is cheaper per vertex than a
        # tuple in a list plus its conversion to an array).
        self.batch_lit = bytearray()
        self.batch_prims = Primitives()
        self.block_start = 0
        # The first vertex whose colour is a per-vertex attribute: Mesa's vbo stores the colour
        # with each vertex only from the glBegin/glEnd block in which glColor is first called
        # (it draws the vertices before that with the colour as a constant); None: never.
        self.per_vertex_colors_from = None
        # Likewise the first vertex after the batch's first glNormal inside glBegin/glEnd: the
        # vbo's vertex format grows there too, whether or not lighting reads the normal.
        self.per_vertex_normals_from = None
        # Edge flags (read by polygon mode LINE and POINT only) and fog coordinates (read by fog
        # with GL_FOG_COORD_SRC = GL_FOG_COORD) cost nothing per vertex: changes are noted.
        self.edge_flags = AttributeChanges(bool(self.state.current.edge_flag[0]))
        self.fog_coords = AttributeChanges(float(self.state.current.fog_coord[0]))
        self.per_vertex_edge_flags_from = None     # the first glEdgeFlag inside glBegin/glEnd: a cut
        # Texture coordinates (per unit) and the secondary colour likewise: changes noted, made
        # at the first change; the first call inside glBegin/glEnd grows Mesa's vertex format
        # (a cut, as for glColor), noted per attribute (a unit index, or "secondary").
        self.texcoords = {}
        self.secondary_colors = None
        self.attribute_cuts = {}

    def batch_count(self) -> int:
        """Vertices in the current batch."""
        return len(self.batch_positions) // _VERTEX.size or len(self.batch_lit) // _LIT_VERTEX.size

    def begin(self, mode: int):
        count = self.batch_count()
        self.state.light.begin(self.state.color, not count)
        self.begin_mode = mode
        self.block_start = count
        self._sink = self._make_sink()
        self.publish_sink(self._sink)
        self.publish_attribute_targets()

    def end(self):
        mode, self.begin_mode = self.begin_mode, None
        self.batch_prims.add(mode, self.block_start, self.batch_count() - self.block_start,
                             self.list_depth > 0)
        cuts = (self.per_vertex_colors_from, self.per_vertex_normals_from, self.per_vertex_edge_flags_from,
                *self.attribute_cuts.values())
        for vertex in sorted(v for v in cuts if v is not None and v >= self.block_start):
            self.batch_prims.cut(vertex)
        self.publish_sink(ignore_vertex)
        self.publish_attribute_targets()

    def publish_attribute_targets(self):
        """Where glColor*/glNormal* store: the State, or a FirstCallWatch inside glBegin/glEnd
        while the batch has not yet had that call there."""
        state, inside = self.state, self.begin_mode is not None
        color = self._color_watch if inside and self.per_vertex_colors_from is None else state
        normal = self._normal_watch if inside and self.per_vertex_normals_from is None else state
        if self.recorder is not None:
            color, normal = self.recorder.targets(color, normal)
        _publish_state(color, normal)

    def _make_sink(self):
        """The vertex appender for this glBegin/glEnd: the position with what the batch needs of
        the current attributes (neither lighting nor colour material can change inside, and
        enabling either flushes the batch): the colour unless lighting is on, the normal while
        it is, and both under colour material."""
        state = self.state
        add_color = self.batch_colors.append
        if not (state.lighting or texgen_needs_normals(state)):
            self._sink_layout = (False, True)
            positions = self.batch_positions
            pack_position = _VERTEX.pack

            def sink(x, y, z, w):
                nonlocal positions
                try:
                    positions += pack_position(x, y, z, w)
                except _PACK_ERRORS:
                    raise arguments.first_wrong((x, y, z, w)) from None
                add_color(state.color)
            return sink
        lit = self.batch_lit
        pack = _LIT_VERTEX.pack
        # unlit vertices carry normals for texgen (sphere, normal and reflection maps) and colours
        track_color = C.GL_COLOR_MATERIAL in state.enabled or not state.lighting
        self._sink_layout = (True, track_color)

        def lit_sink(x, y, z, w):
            nonlocal lit
            try:
                nx, ny, nz = state.normal
                lit += pack(x, y, z, w, nx, ny, nz)
            except _PACK_ERRORS:
                raise (arguments.first_wrong((x, y, z, w), missing=None)
                       or BatchValueError((x, y, z, w, state.normal))) from None
            if track_color:
                add_color(state.color)
        return lit_sink

    def append_block(self, block):
        """A display list's glBegin/glEnd block (display_lists.Block) added to the batch in one
        step, as its glVertex, glColor and glNormal calls would add it through the sink: the
        vertices before the block's first glColor (glNormal) take the current colour (normal),
        and that first call is where the vertex format grows (FirstCallWatch)."""
        state, start, n = self.state, self.batch_count(), block.count
        if block.color_from is not None and self.per_vertex_colors_from is None:
            self.per_vertex_colors_from = start + block.color_from
        if block.normal_from is not None and self.per_vertex_normals_from is None:
            self.per_vertex_normals_from = start + block.normal_from
        lit, track_color = self._sink_layout
        if lit and block.packed_lit is not None:
            self.batch_lit += block.packed_lit
        elif lit:
            rows = np.empty((n, 7), dtype=np.float64)
            rows[:, :4] = block.positions
            first = n if block.normal_from is None else block.normal_from
            rows[:first, 4:] = state.normal
            if first < n:
                rows[first:, 4:] = block.normals
            self.batch_lit += rows.tobytes()
        else:
            self.batch_positions += block.packed
        if track_color:
            if block.color_from is None:
                self.batch_colors.extend([state.color] * n)
            else:
                self.batch_colors.extend([state.color] * block.color_from)
                self.batch_colors.extend(block.colors)
        if block.last_color is not None:
            state.color = block.last_color
        if block.last_normal is not None:
            state.normal = block.last_normal
        self.publish_attribute_targets()

    def set_edge_flag(self, flag: bool):
        """glEdgeFlag: the current edge flag, for the vertices given from now on."""
        if self.recorder is not None and self.recorder.compiles("set_edge_flag", (flag,)):
            return
        if self.begin_mode is not None and self.per_vertex_edge_flags_from is None:
            self.per_vertex_edge_flags_from = self.batch_count()
        if flag != bool(self.state.current.edge_flag[0]):
            self.state.current.edge_flag = (int(flag),)
            self.edge_flags.change(self.batch_count(), flag)

    def set_fog_coord(self, value: float):
        """glFogCoord: the current fog coordinate, for the vertices given from now on."""
        if self.recorder is not None and self.recorder.compiles("set_fog_coord", (value,)):
            return
        if value != self.state.current.fog_coord[0]:
            self.state.current.fog_coord = (value,)
            self.fog_coords.change(self.batch_count(), value)

    def set_texcoord(self, unit: int, value: tuple):
        """glTexCoord / glMultiTexCoord: unit's current (s, t, r, q), for the vertices given from
        now on. Nothing per vertex: the batch notes the change (see flush)."""
        if self.recorder is not None and self.recorder.compiles("set_texcoord", (unit, value)):
            return
        texture_unit = self.state.textures.units[unit]
        count = self.batch_count()
        if self.begin_mode is not None and unit not in self.attribute_cuts:
            self.attribute_cuts[unit] = count
        if value != texture_unit.current_texcoord:
            if count:       # (before the batch's first vertex the value is just the current one)
                changes = self.texcoords.get(unit)
                if changes is None:
                    changes = self.texcoords[unit] = AttributeChanges(texture_unit.current_texcoord)
                changes.change(count, value)
            texture_unit.current_texcoord = value

    def set_secondary_color(self, value: tuple):
        """glSecondaryColor: the current secondary colour (r, g, b, 1), for the vertices given
        from now on."""
        if self.recorder is not None and self.recorder.compiles("set_secondary_color", (value,)):
            return
        current = self.state.current
        count = self.batch_count()
        if self.begin_mode is not None and "secondary" not in self.attribute_cuts:
            self.attribute_cuts["secondary"] = count
        if value != current.secondary_color:
            if count:
                if self.secondary_colors is None:
                    self.secondary_colors = AttributeChanges(current.secondary_color)
                self.secondary_colors.change(count, value)
            current.secondary_color = value

    def _batch_texcoords(self, count: int) -> dict:
        """unit -> (count, 4) float32 texture coordinates of the batch's vertices, for the
        texturing units whose coordinates changed within it (the others: the current ones)."""
        if not self.texcoords:
            return {}
        wanted = [index for index, _, _ in enabled_units(self.state)]
        if self.state.select.render_mode == C.GL_FEEDBACK:
            wanted.append(0)        # feedback reports unit 0's, texturing or not
        with np.errstate(over="ignore", invalid="ignore"):
            return {index: changes.per_vertex(count, np.float32) for index in wanted
                    if (changes := self.texcoords.get(index)) is not None and changes.changes}

    def _batch_edge_flags(self, count: int):
        """One bool per batched vertex, or None when every flag is set."""
        flags = self.edge_flags.per_vertex(count, bool)
        if flags is None and not self.edge_flags.start:
            return np.zeros(count, dtype=bool)
        return flags

    @staticmethod
    def _hidden_edges(edge_flags, count: int, start: int):
        """Mesa's select and feedback draws read per-vertex edge flags (glEdgeFlag inside
        glBegin/glEnd, the edge flag array) as all clear (measured: such polygons give no edges
        or corners in polygon mode LINE or POINT, set flags or not)."""
        flags = np.ones(count, dtype=bool) if edge_flags is None else np.array(edge_flags, dtype=bool)
        flags[start:] = False
        return flags

    def vertex(self, x, y, z, w):
        if self.begin_mode is not None:
            self._sink(x, y, z, w)

    def flush(self):
        """Draw the batched vertices with the current state."""
        light = self.state.light
        count = self.batch_count()
        if not count:
            light.pending.clear()
            light.flush_vertices(self.state.color)
            return
        # glMaterial calls made between glBegin and glEnd become per-vertex materials
        materials = light.take_pending(count) if light.pending else None
        prims = self.batch_prims
        constant_colors = count if self.per_vertex_colors_from is None else self.per_vertex_colors_from
        edge_flags = self._batch_edge_flags(count)
        if self.per_vertex_edge_flags_from is not None and self.state.select.render_mode != C.GL_RENDER:
            edge_flags = self._hidden_edges(edge_flags, count, self.per_vertex_edge_flags_from)
        fog_coords = self.fog_coords.per_vertex(count, np.float32)
        texcoords = self._batch_texcoords(count)
        secondary = None
        if self.secondary_colors is not None and draw.reads_secondary_color(self.state):
            with np.errstate(over="ignore", invalid="ignore"):
                secondary = self.secondary_colors.per_vertex(count, np.float32)
        try:
            # to float32 as C converts: a double beyond float32's range becomes infinite
            with np.errstate(over="ignore", invalid="ignore"):
                if self.batch_lit:
                    packed = np.frombuffer(self.batch_lit, dtype=np.float64).reshape(count, 7)
                    positions = packed[:, :4].astype(np.float32)
                    normals = packed[:, 4:].astype(np.float32)
                else:
                    positions = np.frombuffer(self.batch_positions, dtype=np.float64).reshape(
                        count, 4).astype(np.float32)
                    normals = None
                # lit batches without colour material record no colour: lighting does not read it
                colors = (_rows(self.batch_colors, 4, constant_check=True) if self.batch_colors else
                          np.broadcast_to(np.asarray(self.state.color, dtype=np.float32), (count, 4)))
        finally:
            self._reset_batch()
        pixel_path.flush_bitmaps(self)        # Mesa draws the waiting bitmaps before a draw
        try:
            self._draw(positions, colors, normals, prims, materials, constant_colors, edge_flags,
                       fog_coords, texcoords, secondary)
        finally:
            light.flush_vertices(self.state.color)

    def _draw(self, positions, *args, **kwargs):
        """draw.run, whose failure a program can handle: the batch is dropped (draw.run has put
        back its pixels), a MemoryError is GL_OUT_OF_MEMORY as Mesa's failed allocations are, any
        other exception an EngineError naming it; the context works on."""
        try:
            draw.run(self, positions, *args, **kwargs)
        except MemoryError as exc:
            import softrender
            from . import gl_base
            self.set_error(GL_OUT_OF_MEMORY)
            if softrender.ERROR_CHECKING and not gl_base.checking_paused:
                raise GLError(self.take_error()) from exc
        except (GLError, EngineError):
            raise
        except Exception as exc:
            raise EngineError(f"softrender's pipeline failed drawing a batch of {len(positions)} vertices "
                              f"({type(exc).__name__}: {exc}); the batch was dropped and the framebuffer "
                              "is as it was before it") from exc

    # -- vertex arrays ---------------------------------------------------------------------------
    def draw_arrays(self, mode: int, indices, indexed: bool = False):
        """Draw the array elements `indices` (in order) as primitives of `mode`: a slice of
        consecutive elements (glDrawArrays) or an index array (glDrawElements, whose quads Mesa
        splits differently: `indexed`)."""
        self.flush()
        self.state.light.flush_for_draw(self.state.color)
        with np.errstate(over="ignore", invalid="ignore"):    # doubles to float32, as C converts
            positions, colors, normals = self.array_elements(indices)
        if positions is None:
            return
        edge_flags = self._array_edge_flags(indices, len(positions))
        if edge_flags is False:
            return
        prims = Primitives()
        prims.add(mode, 0, len(positions), indexed)
        # without a colour array the current colour is a constant of the draw
        constant_colors = 0 if C.GL_COLOR_ARRAY in self.state.client_enabled else len(positions)
        texcoords, secondary = self._array_texture_attributes(indices, len(positions))
        if texcoords is None:
            return
        pixel_path.flush_bitmaps(self)
        self._draw(positions, colors, normals, prims, constant_colors=constant_colors,
                   edge_flags=edge_flags, fog_coords=self._array_fog_coords(indices, len(positions)),
                   texcoords=texcoords, secondary_colors=secondary)

    def _array_attribute(self, key, indices, n: int, width: int, pad):
        """(n, width) float32 elements of the enabled array `key` at `indices`, short elements
        completed from `pad`; zeros for an array without a pointer (as Mesa reads it); None
        when not enabled; False when an index is past its end."""
        state = self.state
        if key not in state.client_enabled:
            return None
        pointer = state.pointers[key]
        if pointer.data is None:
            return np.zeros((n, width), dtype=np.float32)
        elements = _gather(pointer.elements(), indices)
        if elements is None or len(elements) < n:
            return False
        values = np.empty((n, width), dtype=np.float32)
        size = min(elements.shape[1], width)
        values[:, size:] = pad[size:]
        values[:, :size] = elements[:n, :size]
        return values

    def _array_texture_attributes(self, indices, n: int):
        """The texture coordinates of an array draw, unit -> (n, 4), for the texturing units
        whose client array is enabled, and the secondary colours (n, 4) while the draw reads
        them (None: the current one); (None, None) when an index is past an array's end."""
        state = self.state
        texcoords, secondary = {}, None
        for index, _, _ in enabled_units(state):
            values = self._array_attribute((C.GL_TEXTURE_COORD_ARRAY, index), indices, n, 4, _TEXCOORD_PAD)
            if values is False:
                return None, None
            if values is not None:
                texcoords[index] = values
        if draw.reads_secondary_color(state):
            secondary = self._array_attribute(C.GL_SECONDARY_COLOR_ARRAY, indices, n, 4, _TEXCOORD_PAD)
            if secondary is False:
                return None, None
        return texcoords, secondary

    def _array_fog_coords(self, indices, n: int):
        """The fog coordinates of an array draw from GL_FOG_COORD_ARRAY (zeros without a
        pointer), or None for the current one."""
        state = self.state
        if C.GL_FOG_COORD_ARRAY not in state.client_enabled:
            return None
        elements = state.pointers[C.GL_FOG_COORD_ARRAY].elements()
        if elements is None:
            return np.zeros(n, dtype=np.float32)
        gathered = _gather(elements, indices)
        if gathered is None or len(gathered) < n:
            return np.zeros(n, dtype=np.float32)
        return np.ascontiguousarray(gathered[:n, 0], dtype=np.float32)

    def _array_edge_flags(self, indices, n: int):
        """The edge flags of an array draw: from GL_EDGE_FLAG_ARRAY (a flag is set where the
        element is 1, as for glEdgeFlag; an array without a pointer reads as zeros), else all set
        (measured: Mesa's array draws do not take the current flag, glBegin/glEnd blocks do); None when all are set, False when an
        index is past the array's end."""
        state = self.state
        if C.GL_EDGE_FLAG_ARRAY not in state.client_enabled:
            return None
        if state.select.render_mode != C.GL_RENDER:
            return self._hidden_edges(None, n, 0)
        pointer = state.pointers[C.GL_EDGE_FLAG_ARRAY]
        if pointer.data is None:
            return np.zeros(n, dtype=bool)
        elements = _gather(pointer.elements(), indices)
        if elements is None or len(elements) < n:
            return False
        flags = elements[:n, 0] == 1
        return None if flags.all() else flags

    # Vertices of a draw without the vertex array that stand for all of them (see below): one
    # primitive of any mode.
    SAME_VERTEX_DRAWS = 6

    def _without_vertex_array(self, indices):
        """A draw with the vertex array disabled: Mesa draws every vertex at the position
        attribute's current value, (0, 0, 0, 1) (glVertex never changes it): measured, a point at
        the viewport's centre. While no other array varies the vertices they are all alike, and
        drawing a few gives the same pixels as drawing all `indices` (after the first, each
        repeats a fragment that already passed or failed); so a huge count costs nothing."""
        state = self.state
        varying = (C.GL_COLOR_ARRAY, C.GL_NORMAL_ARRAY) if state.lighting else (C.GL_COLOR_ARRAY,)
        if any(a in state.client_enabled and state.pointers[a].data is not None for a in varying):
            return indices     # bounded by those arrays: an index past their end draws nothing
        if isinstance(indices, slice):
            return slice(indices.start, min(indices.stop, indices.start + self.SAME_VERTEX_DRAWS))
        return indices[:self.SAME_VERTEX_DRAWS]

    def array_elements(self, indices):
        """Gather positions (n, 4), colours (n, 4) and, while lighting is on, normals (n, 3) of the
        enabled client arrays at `indices`, a slice or an index array (current attributes where an
        array is disabled). (None, None, None) when nothing is drawn: no indices, or an index past
        the end of an enabled array."""
        state = self.state
        if C.GL_VERTEX_ARRAY in state.client_enabled:
            pointer = state.pointers[C.GL_VERTEX_ARRAY]
            elements = _gather(pointer.elements(), indices)
            if elements is None or len(elements) == 0:
                return None, None, None
            n = len(elements)
            positions = np.empty((n, 4), dtype=np.float32)
            positions[:, pointer.size:] = (0.0, 0.0, 0.0, 1.0)[pointer.size:]
            positions[:, :pointer.size] = elements
        else:
            indices = self._without_vertex_array(indices)
            n = indices.stop - indices.start if isinstance(indices, slice) else len(indices)
            if n <= 0:
                return None, None, None
            positions = None      # made last, once the other arrays are known to cover n
        # An enabled array whose pointer was never set reads as zeros on Mesa (measured: colour
        # (0, 0, 0, 0), and a zero normal, which lights with the ambient terms alone).
        if C.GL_COLOR_ARRAY not in state.client_enabled:
            colors = np.broadcast_to(np.asarray(state.color, dtype=np.float32), (n, 4))
        elif state.pointers[C.GL_COLOR_ARRAY].data is None:
            colors = np.zeros((n, 4), dtype=np.float32)
        else:
            color_elements = _gather(state.pointers[C.GL_COLOR_ARRAY].elements(), indices)
            if color_elements is None:
                return None, None, None
            colors = np.ones((n, 4), dtype=np.float32)
            colors[:, :color_elements.shape[1]] = color_elements
        normals = None
        if state.lighting or texgen_needs_normals(state):
            if C.GL_NORMAL_ARRAY not in state.client_enabled:
                normals = np.broadcast_to(np.asarray(state.normal, dtype=np.float32), (n, 3))
            elif state.pointers[C.GL_NORMAL_ARRAY].data is None:
                normals = np.zeros((n, 3), dtype=np.float32)
            else:
                normals = _gather(state.pointers[C.GL_NORMAL_ARRAY].elements(), indices)
                if normals is None:
                    return None, None, None
        if positions is None:
            positions = np.tile(np.float32((0.0, 0.0, 0.0, 1.0)), (n, 1))
        return positions, colors, normals
