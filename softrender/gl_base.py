"""What every GL entry point module shares: the current context, GL errors as PyOpenGL raises
them, the prologue of state-changing calls, Mesa's conversions of float arguments, and planes
given in object coordinates stored in eye coordinates.

softrender.GL and the modules whose calls it re-exports (gl_state_calls.py) import these.
"""
import numpy as np

import softrender as _softrender

from . import constants as _C
from . import context as _context
from .errors import GL_INVALID_OPERATION, GLError


class NoContextError(RuntimeError):
    pass


def _ctx():
    ctx = _context._current
    if ctx is None:
        ctx = _context.current_context()     # contexts current in several threads
    if ctx is None:
        raise NoContextError("softrender: no current context; create softrender.Context(width, height) "
                             "and call its make_current()")
    return ctx


def available_memory() -> float:
    """Bytes this machine can still give (Linux's MemAvailable; unbounded where it cannot tell):
    what an allocation larger than this would end in an out-of-memory kill instead of an error."""
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return float(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return float("inf")


# PyOpenGL stops checking for errors at glBegin, even one that fails, and checks again at glEnd:
# errors made in between (glBegin's own included) are raised by glEnd. glBegin and glEnd set it.
checking_paused = False


def _error(ctx, code, func, args):
    """Record GL error `code` for `func(*args)`; raise it now when error checking is on."""
    ctx.set_error(code)
    if _softrender.ERROR_CHECKING and not checking_paused:
        raise GLError(ctx.take_error(), None, args, func)


def _outside(ctx, func, args):
    """The common prologue of state-changing calls: not allowed between glBegin and glEnd.

    Returns True (after recording GL_INVALID_OPERATION) when inside; else flushes pending vertices,
    because the change must not affect what was given before it.
    """
    if ctx.begin_mode is not None:
        _error(ctx, GL_INVALID_OPERATION, func, args)
        return True
    ctx.flush()
    return False


def _clamp01(value) -> float:
    """CLAMP(value, 0, 1) as Mesa computes it: NaN becomes 0."""
    value = float(value)
    return min(value, 1.0) if value > 0.0 else 0.0


def _as_float(value) -> float:
    """A GLfloat argument: the value rounded to float32, as the C call converts it (1e300 -> inf)."""
    with np.errstate(over="ignore"):
        return float(np.float32(value))


def _int_to_float(c):
    """Mesa's INT_TO_FLOAT: (2c + 1) / (2^32 - 2), the sum in float, the scale in double."""
    f32 = np.float32
    return float(f32(float(f32(f32(2.0) * f32(c) + f32(1.0))) * (1.0 / 4294967294.0)))


def eye_plane(state, plane) -> tuple:
    """A plane (a, b, c, d) given in object coordinates, in eye coordinates as glClipPlane and
    glTexGen(GL_EYE_PLANE) store it: Mesa converts it to float and multiplies the row vector by
    its inverse of the modelview matrix current at the call."""
    from .pipeline.clip import transform_plane
    from .pipeline.lighting import invert
    with np.errstate(over="ignore", invalid="ignore"):
        inverse = invert(state.stacks[_C.GL_MODELVIEW].top)[0]
        eye = transform_plane(np.asarray(plane, dtype=np.float32), inverse)
    return tuple(float(v) for v in eye)


def _byte_to_float(c):
    """Mesa's BYTE_TO_FLOAT: (2c + 1) / 255, in float."""
    f32 = np.float32
    return float(f32(f32(2.0) * f32(c) + f32(1.0)) * f32(1.0 / 255.0))


def _short_to_float(c):
    f32 = np.float32
    return float(f32(f32(2.0) * f32(c) + f32(1.0)) * f32(1.0 / 65535.0))
