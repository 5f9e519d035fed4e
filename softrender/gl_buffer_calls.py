"""glDrawBuffer and glReadBuffer: which colour buffer draws and reads go to.

softrender's framebuffer is what Mesa's OSMesa context has: one colour buffer that serves as
both front and back (Mesa accepts GL_BACK there and draws and reads the same pixels), no right
or auxiliary buffers. So every accepted buffer but GL_NONE is that one buffer; GL_NONE as the
draw buffer writes no colour (through the colour write mask: fragment.py, glClear, glAccum), as
the read buffer it makes colour reads (glReadPixels, glCopyPixels) GL_INVALID_OPERATION.
"""
from . import arguments as _arguments
from . import constants as C
from .errors import GL_INVALID_ENUM, GL_INVALID_OPERATION
from .gl_state_calls import _setter, _store
from .gl_base import _error

# what Mesa accepts for this framebuffer (measured on OSMesa, llvmpipe, Mesa 22.3)
SELECTABLE = frozenset({C.GL_NONE, C.GL_FRONT_LEFT, C.GL_BACK_LEFT, C.GL_FRONT, C.GL_BACK, C.GL_LEFT,
                        C.GL_FRONT_AND_BACK})
# buffers OpenGL names that this framebuffer lacks: GL_INVALID_OPERATION (other values: GL_INVALID_ENUM)
ABSENT = frozenset({C.GL_FRONT_RIGHT, C.GL_BACK_RIGHT, C.GL_RIGHT, *range(C.GL_AUX0, C.GL_AUX0 + 4),
                    *range(0x8CE0, 0x8D00)})       # GL_COLOR_ATTACHMENT0..31


def _select(func, mode, field):
    ctx = _setter(func, (mode,))
    if ctx is None:
        return
    if mode not in SELECTABLE:
        return _error(ctx, GL_INVALID_OPERATION if mode in ABSENT else GL_INVALID_ENUM, func, (mode,))
    _store(ctx, ctx.state.buffers, **{field: (int(mode),)})


def glDrawBuffer(mode):
    _select(glDrawBuffer, mode, "draw")


def glReadBuffer(mode):
    _select(glReadBuffer, mode, "read")


_arguments.apply_signatures(globals(), {"glDrawBuffer": (_arguments.GLenum,),
                                        "glReadBuffer": (_arguments.GLenum,)})

__all__ = ["glDrawBuffer", "glReadBuffer"]
