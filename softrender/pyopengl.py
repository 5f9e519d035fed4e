"""Let an unmodified PyOpenGL program draw with softrender.

    import softrender, softrender.pyopengl
    softrender.pyopengl.install()
    softrender.Context(640, 480).make_current()
    from OpenGL.GL import *          # softrender's GL from here on

install() puts modules named as PyOpenGL's into sys.modules: OpenGL (with its configuration flags),
OpenGL.GL, OpenGL.GLU, OpenGL.GLUT, OpenGL.error, OpenGL.constants, OpenGL._bytes, OpenGL.arrays
and the extension modules OpenGL.GL.ARB.*, OpenGL.GL.EXT.*, OpenGL.GL.SGIS.*, OpenGL.GL.WIN.*. An extension module
softrender implements (softrender/extensions.py) holds PyOpenGL's names for it, bound to the core
calls; any other answers its glInit...() check with False and has not-built stand-ins.

`OpenGL.ERROR_CHECKING` and `OpenGL.ERROR_ON_COPY` are softrender's flags of those names. The other
flags keep PyOpenGL's defaults and are stored for programs that read or set them; softrender does
not consult them.
"""
import ctypes
import importlib.abc
import importlib.machinery
import re
import sys
import types

import numpy as np

import softrender

from . import GL, GLU, GLUT
from . import arguments as _arguments
from . import extensions as _extensions
from . import pyopengl_names as _names
from .errors import CopyError, Error, GLError, NotBuiltError, NotBuiltImportError, NullFunctionError
from .not_built import NotBuilt

# PyOpenGL 3.1's configuration flags and their defaults (ERROR_CHECKING is softrender's own)
FLAGS = {"ERROR_LOGGING": False, "FULL_LOGGING": False,
         "CONTEXT_CHECKING": False, "STORE_POINTERS": True, "ARRAY_SIZE_CHECKING": True,
         "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
         "USE_ACCELERATE": True, "FORWARD_COMPATIBLE_ONLY": False, "SIZE_1_ARRAY_UNPACK": True,
         "MODULE_ANNOTATIONS": False, "TYPE_ANNOTATIONS": False, "WARN_ON_FORMAT_UNAVAILABLE": False}
VENDORS = ("ARB", "EXT", "SGIS", "WIN")
_EXTENSION_MODULE = re.compile(r"OpenGL\.GL\.(%s)\.(\w+)$" % "|".join(VENDORS))


_LIVE_FLAGS = ("ERROR_CHECKING", "ERROR_ON_COPY")      # softrender's own, read where they apply


class _OpenGLPackage(types.ModuleType):
    """The `OpenGL` package: its ERROR_CHECKING and ERROR_ON_COPY read and write softrender's."""

    def __getattr__(self, name):
        if name in _LIVE_FLAGS:
            return getattr(softrender, name)
        raise AttributeError(f"module 'OpenGL' (softrender) has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name in _LIVE_FLAGS:
            setattr(softrender, name, bool(value))
        else:
            super().__setattr__(name, value)


def _module(name, doc, **attributes):
    module = types.ModuleType(name, doc)
    module.__dict__.update(attributes)
    return module


def _error_module():
    return _module("OpenGL.error", "GL errors, as PyOpenGL's OpenGL.error names them.",
                   Error=Error, GLError=GLError, GLUError=GLError, GLUTError=Error,
                   GLerror=GLError, GLUerror=GLError, GLUTerror=Error,
                   NullFunctionError=NullFunctionError, NotBuiltError=NotBuiltError,
                   CopyError=CopyError, NoContext=type("NoContext", (Error,), {}),
                   ArgumentError=ctypes.ArgumentError)


# -- OpenGL.constants: the GL scalar types as ctypes types, and GLfloat_3 and the other arrays --

CTYPES = {"GLbyte": ctypes.c_byte, "GLubyte": ctypes.c_ubyte, "GLshort": ctypes.c_short,
          "GLushort": ctypes.c_ushort, "GLint": ctypes.c_int, "GLuint": ctypes.c_uint,
          "GLfloat": ctypes.c_float, "GLdouble": ctypes.c_double, "GLclampf": ctypes.c_float,
          "GLclampd": ctypes.c_double, "GLenum": ctypes.c_uint, "GLbitfield": ctypes.c_uint,
          "GLboolean": ctypes.c_ubyte, "GLsizei": ctypes.c_int, "GLchar": ctypes.c_char,
          "GLcharARB": ctypes.c_char, "GLvoid": None, "GLvoidp": ctypes.c_void_p,
          "GLint64": ctypes.c_int64, "GLuint64": ctypes.c_uint64, "GLhalfARB": ctypes.c_ushort,
          "GLhalfNV": ctypes.c_ushort, "GLfixed": ctypes.c_int, "GLclampx": ctypes.c_int,
          "GLintptr": ctypes.c_ssize_t, "GLsizeiptr": ctypes.c_ssize_t, "GLhandleARB": ctypes.c_uint}
SIZED_CTYPES = {"GLfloat_2": ctypes.c_float * 2, "GLfloat_3": ctypes.c_float * 3,
                "GLfloat_4": ctypes.c_float * 4, "GLdouble_2": ctypes.c_double * 2,
                "GLdouble_3": ctypes.c_double * 3, "GLdouble_4": ctypes.c_double * 4,
                "GLubyte_3": ctypes.c_ubyte * 3}
_TYPE_ENUMERANTS = ("GL_BYTE", "GL_UNSIGNED_BYTE", "GL_SHORT", "GL_UNSIGNED_SHORT", "GL_INT",
                    "GL_UNSIGNED_INT", "GL_FLOAT", "GL_DOUBLE", "GL_HALF_FLOAT", "GL_FIXED",
                    "GL_TRUE", "GL_FALSE")


def _constants_module(bytes_module):
    module = _module("OpenGL.constants", "GL's scalar types (ctypes) and type enumerants.",
                     **CTYPES, **SIZED_CTYPES, as_8_bit=bytes_module.as_8_bit,
                     **{name: getattr(GL, name) for name in _TYPE_ENUMERANTS})
    return module


# -- OpenGL._bytes ---------------------------------------------------------------------------

def as_8_bit(value, encoding="utf-8"):
    """Text as bytes (PyOpenGL's as_8_bit); bytes pass, anything else through str()."""
    if isinstance(value, bytes):
        return value
    return (value if isinstance(value, str) else str(value)).encode(encoding)


def as_str(value, encoding="utf-8"):
    return value.decode(encoding) if isinstance(value, bytes) else str(value)


def _bytes_module():
    return _module("OpenGL._bytes", "PyOpenGL's text and bytes helpers.", as_8_bit=as_8_bit,
                   as_str=as_str, as_unicode=as_str, bytes=bytes, unicode=str, long=int,
                   integer_types=(int,), maxsize=sys.maxsize, STR_IS_BYTES=False,
                   STR_IS_UNICODE=True)


# -- OpenGL.arrays: GLfloatArray and friends over numpy ----------------------------------------

_ARRAY_TYPES = {"GLbyte": (_arguments.GLbyte, "GL_BYTE"), "GLubyte": (_arguments.GLubyte, "GL_UNSIGNED_BYTE"),
                "GLshort": (_arguments.GLshort, "GL_SHORT"),
                "GLushort": (_arguments.GLushort, "GL_UNSIGNED_SHORT"),
                "GLint": (_arguments.GLint, "GL_INT"), "GLuint": (_arguments.GLuint, "GL_UNSIGNED_INT"),
                "GLfloat": (_arguments.GLfloat, "GL_FLOAT"), "GLdouble": (_arguments.GLdouble, "GL_DOUBLE"),
                "GLclampf": (_arguments.GLfloat, "GL_FLOAT"), "GLclampd": (_arguments.GLdouble, "GL_DOUBLE"),
                "GLenum": (_arguments.GLuint, "GL_UNSIGNED_INT"),
                "GLsizei": (_arguments.GLint, "GL_INT"),
                "GLboolean": (_arguments.GLubyte, "GL_UNSIGNED_BYTE"),
                "GLfloat16": (_arguments.GLhalf, "GL_HALF_FLOAT")}


def _as_numpy(value):
    """A view of a ctypes array (or the value of a ctypes scalar) as numpy sees it."""
    if isinstance(value, ctypes.Array):
        return np.ctypeslib.as_array(value)
    if isinstance(value, ctypes._SimpleCData):
        return np.asarray(value.value)
    return np.asarray(value)


class ArrayDatatype:
    """PyOpenGL's array type of one GL type (class methods only). As PyOpenGL's handlers give
    them: a list becomes a ctypes array of the type (nested as the list), a number a ctypes
    scalar, a numpy array is cast to the type's dtype, a ctypes array passes as it is; zeros()
    is a numpy array."""
    ctype = _arguments.GLubyte
    base = ctypes.c_ubyte
    typeConstant = GL.GL_UNSIGNED_BYTE

    @classmethod
    def asArray(cls, value, typeCode=None):
        if isinstance(value, np.ndarray):
            return value.astype(cls.ctype.dtype, copy=False)
        if isinstance(value, ctypes.Array):
            return value
        if isinstance(value, (list, tuple)):
            flat = _arguments.as_array(value, cls.ctype)
            array_type = cls.base
            for length in reversed(np.shape(value)):
                array_type = array_type * length
            result = array_type()
            ctypes.memmove(result, flat.ctypes.data, flat.nbytes)
            return result
        if isinstance(value, (bytes, bytearray, np.generic)):
            return _arguments.as_array(value, cls.ctype)
        return cls.base(value)

    @classmethod
    def zeros(cls, dims, typeCode=None):
        return np.zeros(dims, dtype=cls.ctype.dtype)

    @classmethod
    def dimensions(cls, value):
        return tuple(np.shape(_as_numpy(cls.asArray(value))))

    @classmethod
    def arraySize(cls, value, typeCode=None):
        return int(np.size(_as_numpy(cls.asArray(value))))

    @classmethod
    def arrayByteCount(cls, value):
        return int(_as_numpy(cls.asArray(value)).nbytes)

    @classmethod
    def unitSize(cls, value, typeCode=None):
        shape = np.shape(_as_numpy(cls.asArray(value)))
        return shape[-1] if shape else 1

    @classmethod
    def arrayToGLType(cls, value):
        return cls.typeConstant


def _array_classes():
    return {f"{name}Array": type(f"{name}Array", (ArrayDatatype,),
                                 {"ctype": ctype, "typeConstant": getattr(GL, constant),
                                  "base": CTYPES.get(name, CTYPES["GLushort"])})
            for name, (ctype, constant) in _ARRAY_TYPES.items()}


def _arrays_module():
    classes = _array_classes()
    by_constant = {}
    for cls in classes.values():
        by_constant.setdefault(cls.typeConstant, cls)
    return _module("OpenGL.arrays", "PyOpenGL's array types, as numpy arrays.", **classes, __path__=[],
                   ArrayDatatype=ArrayDatatype, GL_CONSTANT_TO_ARRAY_TYPE=by_constant)


# -- the extension modules -------------------------------------------------------------------

_SUFFIX = re.compile(r"(ARB|EXT|SGIS|WIN)$")


def _implemented_extension(path):
    """OpenGL.GL.<path>: PyOpenGL's names for the extension, bound to softrender's core calls
    (glActiveTextureARB is glActiveTexture), its enumerants and its glInit...() check."""
    functions, enumerants = _names.EXTENSION_NAMES[path]
    module = _module("OpenGL.GL." + path, f"{_extensions.IMPLEMENTED[path]} (softrender)", **enumerants)
    for name in functions:
        if _extensions.is_check(name):
            value = _extensions.check_function(name, _extensions.IMPLEMENTED[path])
        else:
            value = getattr(GL, _SUFFIX.sub("", name), None) or NotBuilt(name)
        setattr(module, name, value)
    module.__all__ = [name for name in vars(module) if name.startswith(("gl", "GL_"))]
    return module


class _MissingExtension(types.ModuleType):
    """An extension module softrender does not implement: its check is false and its calls are
    not-built stand-ins."""

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        if _extensions.is_check(name):
            return _extensions.check_function(name)
        if name.startswith("gl"):
            return NotBuilt(name)
        raise AttributeError(f"module {self.__name__!r} (softrender) has no attribute {name!r}")


def _check_name(vendor, name):
    """PyOpenGL's availability check of OpenGL.GL.<vendor>.<name>: vertex_buffer_object ->
    glInitVertexBufferObjectARB (each run of letters capitalised, digits kept)."""
    runs = re.findall(r"[a-z]+|[0-9]+", name.lower())      # texture_rgb10_a2ui: TextureRgb10A2Ui
    return "glInit" + "".join(run.capitalize() for run in runs) + vendor


# PyOpenGL modules of features softrender does not implement: importing one raises
# NotBuiltImportError naming it (other unknown names are ModuleNotFoundError, as in PyOpenGL)
NOT_BUILT_MODULES = {
    "OpenGL.GL.shaders": "GLSL shaders, OpenGL 2.0",
    "OpenGL.GL.framebufferobjects": "framebuffer objects",
    "OpenGL.arrays.vbo": "buffer objects",
    "OpenGL.GLE": "GLE, the extrusion library",
    "OpenGL.GLX": "window-system bindings; softrender draws off screen",
    "OpenGL.WGL": "window-system bindings; softrender draws off screen",
    "OpenGL.EGL": "window-system bindings; softrender draws off screen",
    "OpenGL.osmesa": "window-system bindings; softrender draws off screen",
}


class _ExtensionFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Imports OpenGL.GL.ARB.*, OpenGL.GL.EXT.*, OpenGL.GL.SGIS.*, OpenGL.GL.WIN.* while installed, and refuses
    the modules of NOT_BUILT_MODULES with a message naming their feature."""

    def find_spec(self, fullname, path, target=None):
        if _EXTENSION_MODULE.match(fullname) or fullname in NOT_BUILT_MODULES:
            return importlib.machinery.ModuleSpec(fullname, self)
        return None

    def create_module(self, spec):
        if spec.name in NOT_BUILT_MODULES:
            raise NotBuiltImportError(f"{spec.name} is not implemented in softrender yet "
                                      f"({NOT_BUILT_MODULES[spec.name]})")
        vendor, name = _EXTENSION_MODULE.match(spec.name).groups()
        path = f"{vendor}.{name}"
        if path in _extensions.IMPLEMENTED:
            return _implemented_extension(path)
        module = _MissingExtension(spec.name, "an extension softrender does not implement")
        # `import *` gives its check and PyOpenGL's functions of it, as not-built stand-ins
        module.__all__ = [_check_name(vendor, name), *_names.MISSING_EXTENSION_FUNCTIONS.get(path, ())]
        return module

    def exec_module(self, module):
        pass


_FINDER = _ExtensionFinder()


def _modules():
    """name -> module, every module install() provides up front."""
    bytes_module = _bytes_module()
    modules = {"OpenGL.GL": GL, "OpenGL.GLU": GLU, "OpenGL.GLUT": GLUT,
               "OpenGL.error": _error_module(), "OpenGL._bytes": bytes_module,
               "OpenGL.constants": _constants_module(bytes_module), "OpenGL.arrays": _arrays_module()}
    for vendor in VENDORS:
        modules[f"OpenGL.GL.{vendor}"] = _module(f"OpenGL.GL.{vendor}", f"{vendor} extensions",
                                                 __path__=[])
    return modules


def _star_names(error_module, arrays_module):
    """What PyOpenGL's `from OpenGL.GL import *` and `from OpenGL.GLU import *` give besides the
    calls and enumerants (neither module has an __all__): the ctypes types (GLfloat_4 ...), the
    error classes, and for OpenGL.GL the array types and as_8_bit."""
    errors = {name: getattr(error_module, name) for name in (
        "Error", "GLError", "GLUError", "GLUTError", "GLerror", "GLUerror", "GLUTerror", "ArgumentError")}
    common = {**CTYPES, **SIZED_CTYPES, **errors, "ctypes": ctypes}
    gl = {**common, "ArrayDatatype": ArrayDatatype, "GLenumArray": arrays_module.GLenumArray,
          "GLintArray": arrays_module.GLintArray, "as_8_bit": as_8_bit, "sizeof": ctypes.sizeof,
          "c_int": ctypes.c_int, "c_char_p": ctypes.c_char_p}
    return gl, common


def _extend(module, names: dict) -> None:
    """Add `names` to a softrender module and to what its `import *` gives."""
    for name, value in names.items():
        module.__dict__.setdefault(name, value)
    module.__all__ = list(dict.fromkeys([*module.__all__, *names]))


def install(force: bool = False) -> None:
    """Make `import OpenGL...` resolve to softrender. Raises RuntimeError if the real PyOpenGL is
    already imported (its modules would stay bound in the importers), unless `force`."""
    present = sys.modules.get("OpenGL")
    if present is not None and not isinstance(present, _OpenGLPackage) and not force:
        raise RuntimeError("PyOpenGL is already imported; call softrender.pyopengl.install() "
                           "before the program's first `import OpenGL`")
    package = _OpenGLPackage("OpenGL", "softrender standing in for PyOpenGL")
    package.__path__ = []                    # a package, so `import OpenGL.GL` looks in sys.modules
    package.__version__ = "softrender-" + softrender.__version__
    for flag, default in FLAGS.items():
        setattr(package, flag, default)
    GL.__path__ = []          # OpenGL.GL holds modules (OpenGL.GL.shaders ...): the finder's
    modules = _modules()
    gl_names, glu_names = _star_names(modules["OpenGL.error"], modules["OpenGL.arrays"])
    _extend(GL, gl_names)
    _extend(GLU, glu_names)
    for name, module in modules.items():
        sys.modules[name] = module
        parent, _, attr = name.rpartition(".")
        setattr(package if parent == "OpenGL" else sys.modules[parent], attr, module)
    sys.modules["OpenGL"] = package
    if _FINDER not in sys.meta_path:
        sys.meta_path.insert(0, _FINDER)


def uninstall() -> None:
    """Remove the stand-in modules (those install() put there) from sys.modules."""
    if isinstance(sys.modules.get("OpenGL"), _OpenGLPackage):
        for name in [name for name in sys.modules if name == "OpenGL" or name.startswith("OpenGL.")]:
            sys.modules.pop(name, None)
    if _FINDER in sys.meta_path:
        sys.meta_path.remove(_FINDER)
