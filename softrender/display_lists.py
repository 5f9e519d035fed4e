"""Display lists: one record of calls with two sinks, execute and compile.

Every GL entry point of softrender.GL passes through `compiling_form` (installed over the whole
module by `install`, so an entry point added later is compiled by default), and the hot per-vertex
calls store through the vertex sink and the attribute targets that context.py publishes: while a
list is compiled, the Context wraps those in `Compilation.vertex_sink` / `Compilation.targets`. A
compiled call is appended to the list with its arguments converted as ctypes converts them (so
PyOpenGL's argument errors still come at the call) and its arrays copied (GL reads them by value);
GL_COMPILE_AND_EXECUTE also runs it. Replaying a list calls the same functions as immediate mode.

Two things are kept in the engine's own form instead of as calls:
- a glBegin/glEnd block made of glVertex, glColor and glNormal calls becomes a `Block`: its
  vertices as one packed array, appended to the context's batch in one step at replay
  (Context.append_block), never re-parsed call by call;
- a call that reads the client arrays (glDrawArrays, glDrawElements, glArrayElement, ...) is kept
  with a copy of the arrays as they were when it was compiled (GL dereferences them then).

What GL executes at once instead of compiling is `executes_at_once` (OpenGL 1.5 section 5.4,
"Commands not compiled", as Mesa's dlist.c lists them). Mesa's behaviour (dlist.c): glCallList of
a name that is no list does nothing, calls nest to MAX_LIST_NESTING and deeper ones are skipped
silently, errors of compiled calls are raised when the list runs, the list replaces an older one
of its name at glEndList.
"""
from __future__ import annotations

import copy
import ctypes
import functools
import re
import struct

import numpy as np

import softrender as _softrender

from . import arguments as _arguments
from . import constants as C
from . import context as _context
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GLError
from . import gl_base as _base

MAX_LIST_NESTING = 64          # Mesa's MAX_LIST_NESTING (main/config.h)
GL_2_BYTES, GL_3_BYTES, GL_4_BYTES = 0x1407, 0x1408, 0x1409

# Calls not compiled: run when called, even while a list is compiled.
_AT_ONCE_NAMES = frozenset({
    "glNewList", "glEndList", "glFeedbackBuffer", "glSelectBuffer", "glRenderMode", "glReadPixels",
    "glPixelStoref", "glPixelStorei", "glEnableClientState", "glDisableClientState",
    "glInterleavedArrays", "glClientActiveTexture", "glClientActiveTextureARB", "glPushClientAttrib",
    "glPopClientAttrib", "glFlush", "glFinish", "glAreTexturesResident", "glAreTexturesResidentEXT",
    "glBindBuffer", "glBufferData", "glBufferSubData", "glMapBuffer", "glUnmapBuffer"})
_AT_ONCE_PREFIXES = ("glGet", "glIs", "glGen", "glDelete", "glInit")   # glInit*: availability checks
# Calls that only store through the vertex sink and the attribute targets, or end in a Context
# method that records itself (Compilation.compiles): the per-vertex calls, which pay nothing for
# display lists while none is compiled.
_BY_SINKS = re.compile(r"glVertex([234][dfis]v?)?$|glColor([34](d|f|ub)v?)?$|glNormal(3[bdfis]v?)?$"
                       r"|gl(Multi)?TexCoord([1-4]|$)|glSecondaryColor3|glEdgeFlagv?$|glFogCoord[fd]v?$")
# Calls that read the client arrays: compiled with a copy of them.
_READS_ARRAYS = frozenset({"glDrawArrays", "glDrawElements", "glDrawRangeElements", "glArrayElement",
                           "glMultiDrawArrays", "glMultiDrawElements"})
# Calls that unpack client pixels: GL unpacks them when the list is compiled (Mesa stores the
# unpacked image and replays it with default unpacking), so they replay under the glPixelStore
# unpack state of their compilation; pixel transfer still applies when the list runs, as in Mesa.
_UNPACKS_PIXELS = re.compile(r"gl(Bitmap|DrawPixels|PolygonStipple|TexImage[123]D|TexSubImage[123]D)")


def executes_at_once(name: str) -> bool:
    return name in _AT_ONCE_NAMES or name.startswith(_AT_ONCE_PREFIXES) or "Pointer" in name


_VERTEX = struct.Struct("4d")
_PACK_ERRORS = (struct.error, TypeError, ValueError, OverflowError)

# What the context publishes now (context.py's listeners): where a replayed vertex, colour or
# normal goes, exactly as an immediate call's.
_sink = _context.ignore_vertex
_targets = (None, None)


def _track_sink(sink):
    global _sink
    _sink = sink


def _track_targets(color, normal):
    global _targets
    _targets = (color, normal)


_context.vertex_sink_listeners.append(_track_sink)
_context.state_listeners.append(_track_targets)


def _emit_vertex(x, y, z, w):
    _sink(x, y, z, w)


def _set_color(value):
    _targets[0].color = value


def _set_normal(value):
    _targets[1].normal = value


def _on_context(method, args):
    getattr(_context.current_context(), method)(*args)


# The compilation in progress on the current context, or None (also while a compiled call or a
# called list runs, so that what they call is not recorded again).
_active = None


class DisplayList:
    __slots__ = ("ops",)

    def __init__(self, ops=()):
        self.ops = list(ops)       # (function, arguments) in call order


class ListStore:
    """A context's lists: name -> DisplayList (glGenLists reserves names with empty lists, as
    Mesa does), the compilation in progress and the nesting depth of glCallList."""

    def __init__(self):
        self.lists: dict[int, DisplayList] = {}
        self.max_name = 0          # Mesa hands out names above the largest ever used
        self.compilation: Compilation | None = None
        self.depth = 0


def store(ctx) -> ListStore:
    lists = ctx.__dict__.get("display_lists")
    if lists is None:
        lists = ctx.display_lists = ListStore()
    return lists


def _snapshot(value):
    """An argument as the list keeps it: arrays copied (GL reads them at the call)."""
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, (list, bytearray, dict)):
        return copy.deepcopy(value)
    if isinstance(value, ctypes.Array):
        return type(value).from_buffer_copy(value)
    return value


class Compilation:
    """The list being compiled: the calls recorded so far, and whether they also run."""

    def __init__(self, ctx, name: int, mode: int):
        self.ctx, self.name, self.mode = ctx, name, mode
        self.execute = mode == C.GL_COMPILE_AND_EXECUTE
        self.ops = []
        self.begin_at = None       # where the ops of an open glBegin/glEnd block start

    # -- the vertex sink and attribute targets while compiling ---------------------------------
    def vertex_sink(self, sink):
        """`sink` (what immediate mode would publish) with the vertex recorded first."""
        ops = self.ops

        def recording_sink(x, y, z, w):
            if _active is not self:
                return sink(x, y, z, w)
            try:
                _VERTEX.pack(x, y, z, w)         # ctypes' GLdouble check, as immediate mode
            except _PACK_ERRORS:
                raise _arguments.first_wrong((x, y, z, w)) from None
            ops.append((_emit_vertex, (x, y, z, w)))
            if self.execute:
                sink(x, y, z, w)
        return recording_sink

    def targets(self, color, normal):
        return RecordingTarget(self, color, "color", _set_color), RecordingTarget(self, normal, "normal", _set_normal)

    def compiles(self, method, args) -> bool:
        """A per-vertex attribute reaching Context.`method` (glTexCoord, glSecondaryColor,
        glEdgeFlag, glFogCoord): recorded while this list compiles; True when it must not run."""
        if _active is not self:
            return False
        self.ops.append((_on_context, (method, args)))
        return not self.execute

    # -- calls -----------------------------------------------------------------------------------
    def record(self, name, func, args):
        global _active
        convert = getattr(func, "convert_arguments", None)
        if convert is not None:        # with_signature: convert now, keep the function it wraps
            args = convert(args)
            func = func.unconverted
        args = tuple(_snapshot(a) for a in args)
        if name in _READS_ARRAYS:
            op = (_with_state, (_client_arrays(self.ctx.state), func, args))
        elif _UNPACKS_PIXELS.match(name):
            op = (_with_state, ({"unpack": copy.copy(self.ctx.state.unpack)}, func, args))
        else:
            op = (func, args)
        self.ops.append(op)
        if name == "glBegin":
            self.begin_at = len(self.ops)
        elif name == "glEnd" and self.begin_at is not None:
            self._keep_block()
        if self.execute:
            _active = None
            try:
                return op[0](*op[1])
            finally:
                _active = self

    def _keep_block(self):
        """The ops of the glBegin/glEnd block just closed, as one Block where they are only
        vertices, colours and normals."""
        start, end = self.begin_at, len(self.ops) - 1
        self.begin_at = None
        block = Block.of(self.ops[start:end])
        if block is not None:
            self.ops[start:end] = [(block.replay, ())]


class RecordingTarget:
    """Stands for the attribute target (the State or a FirstCallWatch) while compiling: glColor*
    or glNormal* is recorded, and stored there too under GL_COMPILE_AND_EXECUTE."""

    __slots__ = ("compilation", "target", "attribute", "setter")

    def __init__(self, compilation, target, attribute, setter):
        for field, value in (("compilation", compilation), ("target", target),
                             ("attribute", attribute), ("setter", setter)):
            object.__setattr__(self, field, value)

    def __getattr__(self, name):
        return getattr(self.target, name)

    def __setattr__(self, name, value):
        compilation = self.compilation
        if _active is not compilation or name != self.attribute:
            return setattr(self.target, name, value)
        compilation.ops.append((self.setter, (value,)))
        if compilation.execute:
            setattr(self.target, name, value)


class Block:
    """The vertices of a compiled glBegin/glEnd block in the form the context batches them:
    positions (n, 4) float64 packed; the colours and normals given from the first glColor /
    glNormal of the block on (those before it are the current ones when the list runs)."""

    __slots__ = ("count", "positions", "color_from", "colors", "last_color", "normal_from",
                 "normals", "last_normal", "packed", "packed_lit")

    @classmethod
    def of(cls, ops):
        positions, colors, normals = [], [], []
        color = normal = color_from = normal_from = None
        for func, args in ops:
            if func is _emit_vertex:
                positions.append(args)
                colors.append(color)
                normals.append(normal)
            elif func is _set_color:
                color = args[0]
                color_from = len(positions) if color_from is None else color_from
            elif func is _set_normal:
                normal = args[0]
                normal_from = len(positions) if normal_from is None else normal_from
            else:
                return None
        if not positions:
            return None
        block = cls()
        try:
            block.positions = np.array(positions, dtype=np.float64).reshape(-1, 4)
            block.normals = (None if normal_from is None else
                             np.array(normals[normal_from:], dtype=np.float64).reshape(-1, 3))
            block.colors = None if color_from is None else [tuple(c) for c in colors[color_from:]]
        except (TypeError, ValueError):
            return None        # something not a number: replayed call by call, to fail as immediate
        block.count = len(positions)
        block.color_from, block.last_color = color_from, color
        block.normal_from, block.last_normal = normal_from, normal
        # the batch's byte layouts (context.py), made once: unlit x, y, z, w; lit with the normal
        # where every vertex has its own (the block's first glNormal comes before its first vertex)
        block.packed = block.positions.tobytes()
        block.packed_lit = (np.hstack([block.positions, block.normals]).tobytes()
                            if normal_from == 0 else None)
        return block

    def replay(self):
        ctx = _context.current_context()
        if ctx.begin_mode is not None:
            ctx.append_block(self)


def _client_arrays(state):
    """The client arrays as a vertex-array call reads them now: what is enabled and a copy of
    each pointer with its data."""
    pointers = {}
    for key, pointer in state.pointers.items():
        kept = copy.copy(pointer)
        if pointer.data is not None:
            kept.data = _snapshot(pointer.data)
        pointers[key] = kept
    return {"client_enabled": set(state.client_enabled), "pointers": pointers}


def _with_state(kept: dict, func, args):
    """Run a compiled call on the state it was compiled with (State fields: the client arrays of
    a vertex-array call, the glPixelStore unpack state of a pixel-unpacking one), then put the
    current values back."""
    state = _context.current_context().state
    saved = {name: getattr(state, name) for name in kept}
    for name, value in kept.items():
        setattr(state, name, copy.copy(value))     # a copy: the call may change it
    try:
        return func(*args)
    finally:
        for name, value in saved.items():
            setattr(state, name, value)


def compiling_form(name, func):
    """`func` recorded instead of run while a list is compiled (run as well in
    GL_COMPILE_AND_EXECUTE); outside compilation one test of a global."""
    @functools.wraps(func)
    def call(*args):
        compilation = _active
        if compilation is None or compilation.ctx is not _context.current_context():
            return func(*args)
        return compilation.record(name, func, args)
    call.__name__ = call.__qualname__ = name
    call.compiled = True
    return call


def install(namespace: dict, names) -> None:
    """Give every GL call in `names` of `namespace` its compiling form, but those executed at once
    and those the sinks record (table-driven: a call added later is compiled by default)."""
    for name in names:
        func = namespace.get(name)
        if (not name.startswith("gl") or not callable(func) or isinstance(func, type)
                or getattr(func, "compiled", False) or executes_at_once(name) or _BY_SINKS.match(name)):
            continue
        namespace[name] = compiling_form(name, func)


# ---------------------------------------------------------------------------------------------
# the list calls

def _begin_compiling(ctx, compilation):
    global _active
    store(ctx).compilation = compilation
    _active = compilation
    ctx.recorder = compilation
    ctx.state.lists.index = (compilation.name,)
    ctx.state.lists.mode = (compilation.mode,)
    ctx.republish()


def _stop_compiling(ctx):
    global _active
    store(ctx).compilation = None
    _active = None
    ctx.recorder = None
    ctx.state.lists.index = ctx.state.lists.mode = (0,)
    ctx.republish()


def glNewList(list, mode):
    ctx = _base._ctx()
    args = (list, mode)
    if _base._outside(ctx, glNewList, args):
        return
    if list == 0:
        return _base._error(ctx, GL_INVALID_VALUE, glNewList, args)
    if mode not in (C.GL_COMPILE, C.GL_COMPILE_AND_EXECUTE):
        return _base._error(ctx, GL_INVALID_ENUM, glNewList, args)
    if store(ctx).compilation is not None:
        return _base._error(ctx, GL_INVALID_OPERATION, glNewList, args)
    _begin_compiling(ctx, Compilation(ctx, int(list), int(mode)))


def glEndList():
    ctx = _base._ctx()
    lists = store(ctx)
    compilation = lists.compilation
    if compilation is None:
        return _base._error(ctx, GL_INVALID_OPERATION, glEndList, ())
    if compilation.execute and ctx.begin_mode is not None:
        ctx.set_error(GL_INVALID_OPERATION)      # Mesa: glEndList inside glBegin/glEnd, still ends
    _stop_compiling(ctx)
    lists.lists[compilation.name] = DisplayList(compilation.ops)
    lists.max_name = max(lists.max_name, compilation.name)
    if _softrender.ERROR_CHECKING and ctx.error and not _base.checking_paused:
        raise GLError(ctx.take_error(), None, (), glEndList)


def glGenLists(range):
    ctx = _base._ctx()
    if _base._outside(ctx, glGenLists, (range,)):
        return 0
    if range < 0:
        _base._error(ctx, GL_INVALID_VALUE, glGenLists, (range,))
        return 0
    lists = store(ctx)
    if range == 0 or lists.max_name + range > 0xFFFFFFFE:
        return 0
    base = lists.max_name + 1
    for name in np.arange(base, base + range).tolist():
        lists.lists[name] = DisplayList()
    lists.max_name = base + range - 1
    return base


def glDeleteLists(list, range):
    ctx = _base._ctx()
    if _base._outside(ctx, glDeleteLists, (list, range)):
        return
    if range < 0:
        return _base._error(ctx, GL_INVALID_VALUE, glDeleteLists, (list, range))
    lists = store(ctx).lists
    if range > len(lists):
        doomed = [name for name in lists if list <= name < list + range]
    else:
        doomed = [name for name in np.arange(list, list + range, dtype=np.int64).tolist() if name in lists]
    for name in doomed:
        del lists[name]


def glIsList(list):
    ctx = _base._ctx()
    if ctx.begin_mode is not None:
        _base._error(ctx, GL_INVALID_OPERATION, glIsList, (list,))
        return 0
    return int(list in store(ctx).lists)


def glListBase(base):
    ctx = _base._ctx()
    if not _base._outside(ctx, glListBase, (base,)):
        ctx.state.lists.base = (int(base),)


def _execute(ctx, name):
    lists = store(ctx)
    display_list = lists.lists.get(name)
    if display_list is None or lists.depth >= MAX_LIST_NESTING:
        return
    lists.depth += 1
    ctx.list_depth += 1
    try:
        for func, args in display_list.ops:
            func(*args)
    finally:
        lists.depth -= 1
        ctx.list_depth -= 1


def _run_lists(ctx, func, args, names):
    """Run the lists `names` in turn. Their errors are recorded as they come and raised after the
    last (with error checking on), as PyOpenGL checks glGetError after the glCallList call; a
    compilation in progress records none of what they call."""
    global _active
    outermost = store(ctx).depth == 0
    compiling, checking = _active, _softrender.ERROR_CHECKING
    paused = _base.checking_paused
    _active = None
    _softrender.ERROR_CHECKING = False
    try:
        for name in names:
            _execute(ctx, name)
    finally:
        _active, _softrender.ERROR_CHECKING = compiling, checking
        _base.checking_paused = paused
    if outermost and checking and not paused and ctx.begin_mode is None and ctx.error:
        raise GLError(ctx.take_error(), None, args, func)


def _call_list(list):
    """Allowed between glBegin and glEnd (the list then may only hold what is allowed there).
    Mesa: list 0 is GL_INVALID_VALUE when called directly, nothing when a list calls it."""
    ctx = _base._ctx()
    if list == 0 and store(ctx).depth == 0:
        return _base._error(ctx, GL_INVALID_VALUE, glCallList, (list,))
    _run_lists(ctx, glCallList, (list,), (int(list),))



_ID_TYPES = {C.GL_BYTE: np.int8, C.GL_UNSIGNED_BYTE: np.uint8, C.GL_SHORT: np.int16,
             C.GL_UNSIGNED_SHORT: np.uint16, C.GL_INT: np.int32, C.GL_UNSIGNED_INT: np.uint32,
             C.GL_FLOAT: np.float32}
_MULTI_BYTE = {GL_2_BYTES: 2, GL_3_BYTES: 3, GL_4_BYTES: 4}


def _raw_bytes(data, dtype) -> bytes:
    """The memory a void* argument points at, as PyOpenGL passes it: bytes and text as they are
    (text UTF-8 encoded), arrays their own memory; a list or tuple has no void* form in PyOpenGL
    (measured: NotImplementedError)."""
    if isinstance(data, str):
        return data.encode("utf-8")
    if isinstance(data, (bytes, bytearray, memoryview)):
        return bytes(data)
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).tobytes()
    if isinstance(data, ctypes.Array):
        return bytes(data)
    if isinstance(data, (list, tuple)):
        raise NotImplementedError("glCallLists(n, type, lists): PyOpenGL passes no list or tuple as a "
                                  "void pointer; give bytes or a numpy array")
    return np.asarray(data).astype(dtype).tobytes()


def _decode_ids(count, type_, data):
    """The n list offsets glCallLists reads from `data` as GLint (Mesa's translate_id), or None
    for a type Mesa refuses (reported when the call runs)."""
    if type_ in _ID_TYPES:
        dtype, width = _ID_TYPES[type_], np.dtype(_ID_TYPES[type_]).itemsize
    elif type_ in _MULTI_BYTE:
        dtype, width = np.uint8, _MULTI_BYTE[type_]
    else:
        return None
    if count <= 0 or data is None:
        return np.zeros(0, dtype=np.int64)
    raw = _raw_bytes(data, dtype)
    if len(raw) < count * width:
        raise ValueError(f"glCallLists: {count} ids of {width} bytes asked for, the data holds {len(raw)} bytes")
    if type_ in _MULTI_BYTE:
        digits = np.frombuffer(raw[:count * width], dtype=np.uint8).reshape(count, width).astype(np.int64)
        return digits @ (256 ** np.arange(width - 1, -1, -1, dtype=np.int64))
    values = np.frombuffer(raw[:count * width], dtype=dtype)
    if type_ == C.GL_FLOAT:
        with np.errstate(invalid="ignore"):
            return np.where(np.isfinite(values), values, 0).astype(np.int64)    # (GLint) of the float
    return values.astype(np.int64)


def _call_lists(n, type, ids):
    """glCallLists once its data is read: Mesa's checks (type, then n), then each list at
    GL_LIST_BASE + id, the base read once."""
    ctx = _base._ctx()
    if ids is None:
        return _base._error(ctx, GL_INVALID_ENUM, glCallLists, (n, type))
    if n < 0:
        return _base._error(ctx, GL_INVALID_VALUE, glCallLists, (n, type))
    base = ctx.state.lists.base[0]
    names = ((base + ids) & 0xFFFFFFFF).tolist()
    _run_lists(ctx, glCallLists, (n, type), names)


_call_lists_compiled = compiling_form("glCallLists", _call_lists)


def glCallLists(lists, *args):
    """PyOpenGL's two forms: glCallLists(n, type, lists), and glCallLists(lists) with bytes (as
    GL_UNSIGNED_BYTE) or a sequence of GLuint."""
    if not args:
        if isinstance(lists, bytes):
            n, type_, data = len(lists), C.GL_UNSIGNED_BYTE, lists
        else:
            data = _arguments.as_array(lists, _arguments.GLuint)
            n, type_ = data.size, C.GL_UNSIGNED_INT
    elif len(args) == 2:
        n = _arguments.convert(lists, _arguments.GLsizei, 1)
        type_ = _arguments.convert(args[0], _arguments.GLenum, 2)
        data = args[1]
    else:
        raise TypeError(f"glCallLists() takes 1 or 3 arguments ({len(args) + 1} given)")
    _call_lists_compiled(n, type_, _decode_ids(n, type_, data))


glCallLists.compiled = True
_arguments.apply_signatures(globals(), {
    "glNewList": (_arguments.GLuint, _arguments.GLenum), "glEndList": (),
    "glGenLists": (_arguments.GLsizei,), "glDeleteLists": (_arguments.GLuint, _arguments.GLsizei),
    "glIsList": (_arguments.GLuint,), "glListBase": (_arguments.GLuint,),
})
_call_list = _arguments.with_signature(_call_list, (_arguments.GLuint,))
glCallList = compiling_form("glCallList", _call_list)

__all__ = ["glNewList", "glEndList", "glGenLists", "glDeleteLists", "glIsList", "glListBase",
           "glCallList", "glCallLists", "MAX_LIST_NESTING", "GL_2_BYTES", "GL_3_BYTES", "GL_4_BYTES"]
