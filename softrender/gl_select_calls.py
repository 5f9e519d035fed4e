"""Selection and feedback (OpenGL 1.x sections 5.2 and 5.3): glRenderMode, glSelectBuffer, the name
stack calls, glFeedbackBuffer and glPassThrough, with Mesa 22.3's errors and PyOpenGL's results.
softrender.GL re-exports them; the state is softrender/state/select.py, and what a draw gives in
each mode is pipeline/select.py and pipeline/feedback.py.

As in Mesa (main/feedback.c): glLoadName, glPushName and glPopName do nothing outside GL_SELECT
mode (softrender keeps the stack they build apart, for picking: state/select.py); each of them and
glInitNames first writes the hit pending since the last name change. Errors: every call is
GL_INVALID_OPERATION between glBegin and glEnd; glLoadName on an empty stack GL_INVALID_OPERATION,
glPushName on a full one (64 names) GL_STACK_OVERFLOW, glPopName on an empty one
GL_STACK_UNDERFLOW; glSelectBuffer with a negative size GL_INVALID_VALUE, in GL_SELECT mode
GL_INVALID_OPERATION; glFeedbackBuffer in GL_FEEDBACK mode GL_INVALID_OPERATION, then a negative
size GL_INVALID_VALUE, then its type GL_INVALID_ENUM; glRenderMode of another mode GL_INVALID_ENUM
(after the old mode's results are dropped, as Mesa does), and of GL_SELECT or GL_FEEDBACK before
its buffer was given GL_INVALID_OPERATION (Mesa changes the mode all the same).

PyOpenGL's results: glSelectBuffer and glFeedbackBuffer return the array GL writes into (uint32,
float32); glRenderMode returns 0 from GL_RENDER, and on leaving GL_SELECT a list of SelectRecord
(near, far, names), on leaving GL_FEEDBACK a list of tuples (token, vertex ...) as
OpenGL.GL.feedback.parseFeedback builds them; a buffer that overflowed raises GLError
GL_STACK_OVERFLOW there (PyOpenGL raises it whatever ERROR_CHECKING says).
"""
import numpy as np

from . import arguments as _arguments
from . import constants as C
from .errors import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_STACK_OVERFLOW,
                     GL_STACK_UNDERFLOW, GLError)
from .gl_base import _as_float, _ctx, _error, _outside
from .state.select import FEEDBACK_TYPES, MAX_NAME_STACK_DEPTH

RENDER_MODES = (C.GL_RENDER, C.GL_SELECT, C.GL_FEEDBACK)


def _prologue(func, args):
    """The context, or None after GL_INVALID_OPERATION inside glBegin/glEnd."""
    ctx = _ctx()
    return None if _outside(ctx, func, args) else ctx


# -- the name stack ------------------------------------------------------------------------------

def glInitNames():
    ctx = _prologue(glInitNames, ())
    if ctx is not None:
        select = ctx.state.select
        if select.render_mode == C.GL_SELECT:
            select.write_pending_hit()
        select.init_names()


def _name_call(func, args, op, error_if):
    """glLoadName / glPushName / glPopName: Mesa's order is the mode, the pending hit, the check."""
    ctx = _prologue(func, args)
    if ctx is None:
        return
    select = ctx.state.select
    if select.render_mode != C.GL_SELECT:
        select.change_names(op, *args)
        return
    if op == "load" and not select.names:          # Mesa checks before writing the hit
        return _error(ctx, GL_INVALID_OPERATION, func, args)
    select.write_pending_hit()
    code = error_if(len(select.names))
    if code:
        return _error(ctx, code, func, args)
    select.change_names(op, *args)


def glLoadName(name):
    _name_call(glLoadName, (int(name),), "load", lambda depth: None)


def glPushName(name):
    _name_call(glPushName, (int(name),), "push",
               lambda depth: GL_STACK_OVERFLOW if depth >= MAX_NAME_STACK_DEPTH else None)


def glPopName():
    _name_call(glPopName, (), "pop", lambda depth: GL_STACK_UNDERFLOW if depth == 0 else None)


# -- the buffers ---------------------------------------------------------------------------------

def _client_buffer(buffer, size, dtype):
    """The array GL writes into: PyOpenGL's zeros((size,)) when none is given (numpy's ValueError
    for a negative size, as there), else the caller's own numpy array (other objects convert to a
    copy, as PyOpenGL's array handlers do)."""
    if buffer is None:
        return np.zeros((size,), dtype=dtype)
    if isinstance(buffer, np.ndarray) and buffer.dtype == dtype:
        return buffer
    return _arguments.as_array(buffer, _arguments.GLuint if dtype == np.uint32 else _arguments.GLfloat)


def glSelectBuffer(size, buffer=None):
    size = _arguments.convert(size, _arguments.GLsizei, 1)
    array = _client_buffer(buffer, size, np.uint32)
    ctx = _prologue(glSelectBuffer, (size, array))
    if ctx is None:
        return array
    select = ctx.state.select
    if size < 0:
        _error(ctx, GL_INVALID_VALUE, glSelectBuffer, (size, array))
    elif select.render_mode == C.GL_SELECT:
        _error(ctx, GL_INVALID_OPERATION, glSelectBuffer, (size, array))
    else:
        select.set_select_buffer(array.reshape(-1), size)
    select.client_buffers[C.GL_SELECT] = (array, None)      # unless the error raised
    return array


def glFeedbackBuffer(size, type, buffer=None):
    size = _arguments.convert(size, _arguments.GLsizei, 1)
    type = _arguments.convert(type, _arguments.GLenum, 2)
    array = _client_buffer(buffer, size, np.float32)
    args = (size, type, array)
    ctx = _prologue(glFeedbackBuffer, args)
    if ctx is None:
        return array
    select = ctx.state.select
    if select.render_mode == C.GL_FEEDBACK:
        _error(ctx, GL_INVALID_OPERATION, glFeedbackBuffer, args)
    elif size < 0:
        _error(ctx, GL_INVALID_VALUE, glFeedbackBuffer, args)
    elif type not in FEEDBACK_TYPES:
        _error(ctx, GL_INVALID_ENUM, glFeedbackBuffer, args)
    else:
        select.set_feedback_buffer(array.reshape(-1), size, int(type))
    select.client_buffers[C.GL_FEEDBACK] = (array, int(type))
    return array


def glPassThrough(token):
    token = _as_float(_arguments.convert(token, _arguments.GLfloat, 1))
    ctx = _prologue(glPassThrough, (token,))
    if ctx is not None and ctx.state.select.render_mode == C.GL_FEEDBACK:
        ctx.state.select.feedback((C.GL_PASS_THROUGH_TOKEN, token))


# -- glRenderMode --------------------------------------------------------------------------------

def glRenderMode(mode):
    mode = _arguments.convert(mode, _arguments.GLenum, 1)
    ctx = _prologue(glRenderMode, (mode,))
    if ctx is None:
        return 0
    select = ctx.state.select
    previous = select.render_mode
    count = {C.GL_SELECT: select.leave_select, C.GL_FEEDBACK: select.leave_feedback}.get(
        previous, lambda: 0)()
    if mode not in RENDER_MODES:
        _error(ctx, GL_INVALID_ENUM, glRenderMode, (mode,))
        return _results(select, previous, 0)
    select.render_mode = int(mode)
    ctx.state.touch()
    if (mode == C.GL_SELECT and select.selection_size == 0
            or mode == C.GL_FEEDBACK and select.feedback_size == 0):
        _error(ctx, GL_INVALID_OPERATION, glRenderMode, (mode,))
    if count < 0:
        which = "glSelectBuffer" if previous == C.GL_SELECT else "glFeedbackBuffer"
        raise GLError(GL_STACK_OVERFLOW, f"{which} too small to hold selection results")
    return _results(select, previous, count)


def _results(select, previous, count):
    """What PyOpenGL's glRenderMode returns after leaving `previous` with `count` results. It
    parses the array its own glSelectBuffer / glFeedbackBuffer last handed over (GL refusing it
    or not, while errors do not raise), with the type given there; with none, its fallback
    raises AttributeError (ctypes has no voidp)."""
    if previous == C.GL_RENDER:
        return count
    buffer, type_ = select.client_buffers.get(previous, (None, None))
    if buffer is None:
        raise AttributeError("module 'ctypes' has no attribute 'voidp'")
    if previous == C.GL_SELECT:
        return select_records(buffer, count)
    return feedback_records(buffer, count, type_)


class SelectRecord:
    """One hit, as PyOpenGL's GLSelectRecord: near and far as floats in [0, 1] (the stored
    32-bit values / (2^32 - 1)) and the names; it indexes and unpacks as (near, far, names)
    (without a len(), as there)."""
    DISTANCE_DIVISOR = float(2 ** 32 - 1)
    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names):
        self.near = near / self.DISTANCE_DIVISOR
        self.far = far / self.DISTANCE_DIVISOR
        self.names = names

    def __getitem__(self, key):
        if isinstance(key, int):
            return (self.near, self.far, self.names)[key]
        if key in self.__slots__:
            return getattr(self, key)
        raise KeyError(f"no key {key!r} in a selection record")

    def __repr__(self):
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


def select_records(buffer, hits: int) -> list:
    """The first `hits` records of a selection buffer (GLSelectRecord.fromArray)."""
    records, index = [], 0
    for _ in range(hits):
        if index + 2 >= len(buffer):
            break
        count, near, far = buffer[index:index + 3]
        records.append(SelectRecord(near, far, list(buffer[index + 3:index + 3 + count])))
        index += 3 + int(count)
    return records


class FeedbackVertex:
    """One vertex of a feedback record, as PyOpenGL's feedback.Vertex: slices of the buffer."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"FeedbackVertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


_ONE_VERTEX = (C.GL_BITMAP_TOKEN, C.GL_COPY_PIXEL_TOKEN, C.GL_DRAW_PIXEL_TOKEN, C.GL_POINT_TOKEN)
_TWO_VERTICES = (C.GL_LINE_TOKEN, C.GL_LINE_RESET_TOKEN)


def feedback_records(buffer, count: int, type_: int) -> list:
    """The first `count` values of a feedback buffer as records (PyOpenGL's parseFeedback, which
    reads a type it does not know as GL_4D_COLOR_TEXTURE)."""
    z, w, color, texture = FEEDBACK_TYPES.get(type_, FEEDBACK_TYPES[C.GL_4D_COLOR_TEXTURE])
    position_size = 2 + z + w

    def vertex(at):
        parts, end = [], at + position_size
        parts.append(buffer[at:end])
        for present, size in ((color, 4), (texture, 4)):
            if present:
                parts.append(buffer[end:end + size])
                end += size
        return FeedbackVertex(*parts), end

    records, index = [], 0
    while index < count:
        token = int(buffer[index])
        index += 1
        if token in _ONE_VERTEX or token in _TWO_VERTICES:
            vertices = []
            for _ in range(1 if token in _ONE_VERTEX else 2):
                v, index = vertex(index)
                vertices.append(v)
            records.append((token, *vertices))
        elif token == C.GL_PASS_THROUGH_TOKEN:
            records.append((token, buffer[index]))
            index += 1
        elif token == C.GL_POLYGON_TOKEN:
            n = int(buffer[index])
            index += 1
            vertices = []
            for _ in range(n):
                v, index = vertex(index)
                vertices.append(v)
            records.append((token, *vertices))
        else:
            raise ValueError(f"Unrecognised token {token!r} in feedback stream")
    return records


_A = _arguments
_arguments.apply_signatures(globals(), {
    "glLoadName": (_A.GLuint,), "glPushName": (_A.GLuint,),
})

__all__ = [name for name in globals() if name.startswith(("gl", "GL_"))]
