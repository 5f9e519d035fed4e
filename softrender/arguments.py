"""Arguments as PyOpenGL hands them to GL: the conversions and exceptions of its ctypes layer.

A PyOpenGL program sees these before the driver does, so softrender raises the same exception
types at the same calls (measured with PyOpenGL 3.1.10 over Mesa; tests/test_argument_handling.py
compares them call by call):

- a scalar parameter converts as a ctypes argument of its C type: an integer type takes anything
  with __index__ (int, bool, numpy integers) and wraps it to the type's width (glColor3ub(300)
  is 44, glVertex3s(2147483647) is -1), but refuses floats, even 3.0; a float type takes
  anything float() takes except text. Otherwise ctypes.ArgumentError ("argument N: TypeError:
  wrong type");
- an array parameter converts as PyOpenGL's array handlers convert it: numpy and ctypes arrays
  are cast to the C type, bytes are the raw memory, lists and tuples (nested or not) convert element by
  element (TypeError for an element of the wrong kind), a number is a one-element array;
- a fixed-size array parameter (glVertex3fv, glLoadMatrixf) must then hold exactly that many bytes:
  ValueError "Expected 12 byte array, got 8 byte array"; a bare number has no byte count there
  (AttributeError, as PyOpenGL's number handler).
"""
from __future__ import annotations

import ctypes
import functools
import operator
from typing import NamedTuple

import numpy as np

import softrender as _softrender
from .errors import CopyError

ArgumentError = ctypes.ArgumentError


class CType(NamedTuple):
    name: str
    dtype: type
    bits: int           # 0 for the float types
    signed: bool


GLbyte = CType("GLbyte", np.int8, 8, True)
GLubyte = CType("GLubyte", np.uint8, 8, False)
GLshort = CType("GLshort", np.int16, 16, True)
GLushort = CType("GLushort", np.uint16, 16, False)
GLint = CType("GLint", np.int32, 32, True)
GLuint = CType("GLuint", np.uint32, 32, False)
GLfloat = CType("GLfloat", np.float32, 0, True)
GLdouble = CType("GLdouble", np.float64, 0, True)
GLhalf = CType("GLhalf", np.float16, 0, True)
GLenum = GLbitfield = GLuint
GLsizei = GLint
GLboolean = GLubyte


def wrong_type(position: int) -> ArgumentError:
    """What ctypes raises for argument `position` (1-based) that its C type cannot take."""
    return ArgumentError(f"argument {position}: TypeError: wrong type")


def wrap(value: int, ctype: CType) -> int:
    """A Python int cut to the C integer type's width, as ctypes stores it."""
    value &= (1 << ctype.bits) - 1
    if ctype.signed and value >> (ctype.bits - 1):
        value -= 1 << ctype.bits
    return value


def to_int(value, ctype: CType, position: int) -> int:
    if isinstance(value, float):
        raise wrong_type(position)
    try:
        return wrap(operator.index(value), ctype)
    except TypeError:
        raise wrong_type(position) from None


def to_float(value, position: int) -> float:
    if isinstance(value, (str, bytes, bytearray)):
        raise wrong_type(position)
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise wrong_type(position) from None


def convert(value, ctype: CType, position: int):
    """One scalar argument as its C type receives it (float types: the double ctypes passes)."""
    return to_int(value, ctype, position) if ctype.bits else to_float(value, position)


_FIRST = object()


def convert_all(values, ctypes_) -> list:
    return [convert(value, ctype, position)
            for position, (value, ctype) in enumerate(zip(values, ctypes_), 1)]


def first_wrong(values, ctype: CType = GLdouble, missing=_FIRST):
    """The ArgumentError for the first of `values` that `ctype` refuses, called once a fast
    check has failed; `missing` (by default the error for argument 1) when it takes them all."""
    for position, value in enumerate(values, 1):
        try:
            convert(value, ctype, position)
        except ArgumentError as error:
            return error
    return wrong_type(1) if missing is _FIRST else missing


# ---------------------------------------------------------------------------------------------
# arrays

def _flatten(values, out: list) -> list:
    """Nested lists' numbers in order. A level that mixes lists and numbers is a TypeError, as
    PyOpenGL's ctypes array refuses a list where a number goes (or a number where a row goes)."""
    nested = [isinstance(value, (list, tuple)) for value in values]
    if any(nested) and not all(nested):
        raise TypeError("must be real number, not list")
    for value in values:
        if isinstance(value, (list, tuple)):
            _flatten(value, out)
        else:
            out.append(value)
    return out


def _element(value, ctype: CType):
    """One element of a list as a ctypes array stores it: TypeError, not ArgumentError."""
    if ctype.bits:
        if isinstance(value, float):
            raise TypeError("'float' object cannot be interpreted as an integer")
        return wrap(operator.index(value), ctype)
    if isinstance(value, (str, bytes, bytearray)) or value is None:
        raise TypeError(f"must be real number, not {type(value).__name__}")
    return float(value)


def refuse_copy(value, ctype: CType, cast_arrays: bool):
    """PyOpenGL's ERROR_ON_COPY: raise CopyError where `value` would be copied (the typed pointer
    helpers, `cast_arrays`, convert numpy arrays all the same)."""
    if isinstance(value, (list, tuple)):
        raise CopyError(f"{type(value).__name__} passed, cannot copy with ERROR_ON_COPY set, please "
                        "use an array type which has native data-pointer support (e.g. numpy or ctypes arrays)")
    if isinstance(value, np.ndarray) and value.dtype != ctype.dtype and not cast_arrays:
        raise CopyError(f"Array of type {value.dtype.char!r} passed, required array of type "
                        f"{np.dtype(ctype.dtype)!r}")


def as_array(value, ctype: CType, cast_arrays: bool = False) -> np.ndarray:
    """A parameter array as PyOpenGL builds it for a C pointer of `ctype`, flat."""
    if _softrender.ERROR_ON_COPY:
        refuse_copy(value, ctype, cast_arrays)
    if isinstance(value, (np.ndarray, np.generic)):
        return np.asarray(value).astype(ctype.dtype, copy=False).reshape(-1)
    if isinstance(value, ctypes.Array):      # GLfloat_4(...), OpenGL.arrays' results for lists
        return np.ctypeslib.as_array(value).astype(ctype.dtype, copy=False).reshape(-1)
    if isinstance(value, ctypes._SimpleCData):
        return np.array([value.value], dtype=ctype.dtype)
    if isinstance(value, (bytes, bytearray, memoryview, str)):
        raw = value.encode("utf-8") if isinstance(value, str) else bytes(value)
        usable = len(raw) - len(raw) % np.dtype(ctype.dtype).itemsize
        return np.frombuffer(raw[:usable], dtype=ctype.dtype)
    if value is None:
        return np.empty(0, dtype=ctype.dtype)
    if isinstance(value, (list, tuple)):
        return np.array([_element(v, ctype) for v in _flatten(value, [])], dtype=ctype.dtype)
    return np.array([_element(value, ctype)], dtype=ctype.dtype)


def fixed_array(value, ctype: CType, count: int) -> np.ndarray:
    """A fixed-size array parameter (glVertex3fv: 3 GLfloat), converted and its size checked.
    As PyOpenGL: the value converts first (TypeError, OverflowError), then its bytes are counted,
    as given for bytes and text; a Python number has no byte count there (AttributeError), a
    numpy scalar is one element."""
    itemsize = np.dtype(ctype.dtype).itemsize
    array = as_array(value, ctype)
    if isinstance(value, (int, float)):
        raise AttributeError("'NumberHandler' object has no attribute 'arrayByteCount'")
    got = len(value) if isinstance(value, (bytes, bytearray, str)) else array.size * itemsize
    if got != count * itemsize:
        raise ValueError(f"Expected {count * itemsize} byte array, got {got} byte array")
    return array


def vector(value, ctype: CType, count: int) -> tuple:
    """A fixed-size vector parameter (glVertex3fv, glColor4ubv...) as a tuple of Python numbers.
    A list or tuple of plain floats (float types) or ints (integer types, in range) passes as it
    is: the common case in immediate-mode programs."""
    if type(value) in (tuple, list) and len(value) == count and not _softrender.ERROR_ON_COPY:
        kind = float if not ctype.bits else int
        if all(type(v) is kind or (kind is float and type(v) is int) for v in value):
            if not ctype.bits or all(wrap(v, ctype) == v for v in value):
                return tuple(value)
    return tuple(fixed_array(value, ctype, count).tolist())


# ---------------------------------------------------------------------------------------------
# signatures: scalar parameters converted before the GL function runs

def _check_count(given: int, wanted: int):
    if given < wanted:
        plural = "" if wanted == 1 else "s"
        raise TypeError(f"this function takes at least {wanted} argument{plural} ({given} given)")


def check_extra(values, first_position: int):
    """Arguments past a ctypes function's declared ones go through ctypes' default conversion:
    int, None, bytes and str pass (C ignores them), anything else is an ArgumentError."""
    for position, value in enumerate(values, first_position):
        if not (value is None or isinstance(value, (int, bytes, str))):
            raise ArgumentError(f"argument {position}: TypeError: Don't know how to convert "
                                f"parameter {position}")


def with_signature(func, ctypes_: tuple):
    """`func` taking its arguments as ctypes converts them to `ctypes_` (None: a parameter that
    PyOpenGL itself converts, passed as given). Arguments past the declared ones are checked as
    ctypes checks them and dropped, as C ignores them."""
    wanted = len(ctypes_)

    def convert_arguments(args) -> list:
        _check_count(len(args), wanted)
        if len(args) > wanted:
            check_extra(args[wanted:], wanted + 1)
            args = args[:wanted]
        return [value if ctype is None else convert(value, ctype, position)
                for position, (value, ctype) in enumerate(zip(args, ctypes_), 1)]

    @functools.wraps(func)
    def converting(*args):
        return func(*convert_arguments(args))
    # a display list being compiled keeps the converted arguments and the function they go to
    converting.convert_arguments, converting.unconverted = convert_arguments, func
    return converting


def apply_signatures(namespace: dict, signatures: dict) -> None:
    """Replace each named function of `namespace` by its converting form (with_signature)."""
    for name, ctypes_ in signatures.items():
        namespace[name] = with_signature(namespace[name], ctypes_)
