"""Let an unmodified PyOpenGL program draw with softrender.

    import softrender, softrender.pyopengl
    softrender.pyopengl.install()
    softrender.Context(640, 480).make_current()
    from OpenGL.GL import *          # softrender's GL from here on

install() puts modules named OpenGL, OpenGL.GL, OpenGL.GLU, OpenGL.GLUT and OpenGL.error into
sys.modules. `OpenGL.ERROR_CHECKING` is softrender.ERROR_CHECKING, as a PyOpenGL program expects.
"""
import sys
import types

import softrender

from . import GL, GLU, GLUT
from .errors import GLError

MODULE_NAMES = ("OpenGL", "OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT", "OpenGL.error")


class _OpenGLPackage(types.ModuleType):
    """The `OpenGL` package: its ERROR_CHECKING reads and writes softrender.ERROR_CHECKING."""

    def __getattr__(self, name):
        if name == "ERROR_CHECKING":
            return softrender.ERROR_CHECKING
        raise AttributeError(f"module 'OpenGL' (softrender) has no attribute {name!r}")

    def __setattr__(self, name, value):
        if name == "ERROR_CHECKING":
            softrender.ERROR_CHECKING = bool(value)
        else:
            super().__setattr__(name, value)


def _error_module():
    module = types.ModuleType("OpenGL.error", "GL errors, as PyOpenGL's OpenGL.error names them.")
    module.GLError = GLError
    module.Error = GLError
    return module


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
    error = _error_module()
    for attr, module in (("GL", GL), ("GLU", GLU), ("GLUT", GLUT), ("error", error)):
        setattr(package, attr, module)
        sys.modules["OpenGL." + attr] = module
    sys.modules["OpenGL"] = package


def uninstall() -> None:
    """Remove the stand-in modules (those install() put there) from sys.modules."""
    if isinstance(sys.modules.get("OpenGL"), _OpenGLPackage):
        for name in MODULE_NAMES:
            sys.modules.pop(name, None)
