"""Vertex attributes of texturing: glTexCoord*, glMultiTexCoord*, glSecondaryColor* and their
arrays (glTexCoordPointer for the client-active unit, glSecondaryColorPointer). softrender.GL
re-exports them under PyOpenGL's names.

Each is a current value the batch notes where it changes (Context.set_texcoord,
set_secondary_color), allowed between glBegin and glEnd. Arguments convert as PyOpenGL's ctypes
layer converts them (softrender/arguments.py); values are kept as Python floats and become
float32 at the draw, as Mesa converts them.
"""
from . import arguments as _arguments
from .gl_base import _byte_to_float, _ctx, _int_to_float, _short_to_float

_F = (_arguments.GLfloat, _arguments.GLdouble)
_PADDING = (0.0, 0.0, 0.0, 1.0)      # t, r, q where fewer coordinates are given


def _floats(values: tuple) -> tuple:
    """Float arguments as ctypes' GLfloat/GLdouble take them (float(v * 1.0): text, None and
    arrays are refused, as glColor3f refuses them)."""
    try:
        return tuple(float(v * 1.0) for v in values)
    except (TypeError, OverflowError):
        raise _arguments.first_wrong(values) from None


def _texcoord(unit: int, values: tuple):
    _ctx().set_texcoord(unit, values + _PADDING[len(values):])


def _unit(target) -> int:
    """The unit glMultiTexCoord sets: Mesa's vbo takes target & 7 (measured: any enum is
    accepted without an error, GL_TEXTURE9 sets unit 1)."""
    return target & 7


def _make_texcoord(count: int, ctype, multi: bool, vector: bool):
    """glTexCoord{count}{f,d,i,s}[v] or glMultiTexCoord{count}{f,d,i,s}[v]."""
    if vector:
        def read(v):
            return tuple(float(x) for x in _arguments.vector(v, ctype, count))
    elif ctype in _F:
        def read(*values):
            return _floats(values)
    else:
        def read(*values):
            return tuple(float(v) for v in values)    # converted by the signature below
    if multi and vector:
        def call(target, v):        # PyOpenGL converts the array before the target
            values = read(v)
            _texcoord(_unit(_arguments.convert(target, _arguments.GLenum, 1)), values)
    elif multi:
        def call(target, *values):
            _texcoord(_unit(target), read(*values))
    elif vector:
        def call(v):
            _texcoord(0, read(v))
    else:
        def call(*values):
            _texcoord(0, read(*values))
    if vector:
        signature = ((None,) if multi else ()) + (None,)
    elif ctype in _F:
        signature = ((_arguments.GLenum,) if multi else ()) + (None,) * count
    else:
        signature = ((_arguments.GLenum,) if multi else ()) + (ctype,) * count
    return _arguments.with_signature(call, signature)


_SUFFIXES = (("f", _arguments.GLfloat), ("d", _arguments.GLdouble), ("i", _arguments.GLint),
             ("s", _arguments.GLshort))
for _count in (1, 2, 3, 4):
    for _suffix, _ctype in _SUFFIXES:
        for _multi, _prefix in ((False, "glTexCoord"), (True, "glMultiTexCoord")):
            for _vector in (False, True):
                _name = f"{_prefix}{_count}{_suffix}{'v' if _vector else ''}"
                globals()[_name] = _make_texcoord(_count, _ctype, _multi, _vector)
                globals()[_name].__name__ = _name


def glTexCoord2f(s, t, *extra):
    """The common form, spelt out: the hottest texture call of immediate-mode programs. Arguments
    past two are checked as ctypes checks them (a float is an ArgumentError) and dropped."""
    if extra:
        _arguments.check_extra(extra, 3)
    try:
        value = (float(s * 1.0), float(t * 1.0), 0.0, 1.0)
    except (TypeError, OverflowError):
        raise _arguments.first_wrong((s, t)) from None
    _ctx().set_texcoord(0, value)


glTexCoord2d = glTexCoord2f
glTexCoord = glTexCoord2d          # as PyOpenGL


# ---------------------------------------------------------------------------------------------
# the secondary colour (OpenGL 1.4): Mesa's conversions of integer components to float

_SECONDARY_FORMS = {
    "b": (_arguments.GLbyte, _byte_to_float), "s": (_arguments.GLshort, _short_to_float),
    "i": (_arguments.GLint, _int_to_float),
    "ub": (_arguments.GLubyte, lambda c: c / 255.0), "us": (_arguments.GLushort, lambda c: c / 65535.0),
    "ui": (_arguments.GLuint, lambda c: c * (1.0 / 4294967295.0)),
}


def _secondary(values: tuple):
    _ctx().set_secondary_color(values + (1.0,))


def glSecondaryColor3f(red, green, blue):
    _secondary(_floats((red, green, blue)))


glSecondaryColor3d = glSecondaryColor3f


def glSecondaryColor3fv(v):
    _secondary(tuple(float(x) for x in _arguments.vector(v, _arguments.GLfloat, 3)))


def glSecondaryColor3dv(v):
    _secondary(tuple(float(x) for x in _arguments.vector(v, _arguments.GLdouble, 3)))


def _make_secondary(name: str, ctype, convert, vector: bool):
    if vector:
        def call(v):
            _secondary(tuple(convert(c) for c in _arguments.vector(v, ctype, 3)))
    else:
        def call(red, green, blue):
            _secondary((convert(red), convert(green), convert(blue)))
        call = _arguments.with_signature(call, (ctype,) * 3)
    call.__name__ = name
    return call


for _suffix, (_ctype, _convert) in _SECONDARY_FORMS.items():
    for _vector in (False, True):
        _name = f"glSecondaryColor3{_suffix}{'v' if _vector else ''}"
        globals()[_name] = _make_secondary(_name, _ctype, _convert, _vector)


__all__ = [name for name in globals() if name.startswith("gl")]
