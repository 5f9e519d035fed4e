"""GL errors as PyOpenGL reports them: a GLError carrying .err, .baseOperation and .cArguments."""

from .constants import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE,  # noqa: F401
                        GL_NO_ERROR, GL_OUT_OF_MEMORY, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW)

DESCRIPTIONS = {
    GL_INVALID_ENUM: b"invalid enumerant",
    GL_INVALID_VALUE: b"invalid value",
    GL_INVALID_OPERATION: b"invalid operation",
    GL_STACK_OVERFLOW: b"stack overflow",
    GL_STACK_UNDERFLOW: b"stack underflow",
    GL_OUT_OF_MEMORY: b"out of memory",
}


class Error(Exception):
    """OpenGL.error.Error: the base of PyOpenGL's errors, raised itself where PyOpenGL's wrapper
    fails before calling GL (glGetPolygonStipple)."""


class GLError(Error):
    """Raised by a call that set a GL error while softrender.ERROR_CHECKING is true."""

    def __init__(self, err, result=None, cArguments=None, baseOperation=None):
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.description = DESCRIPTIONS.get(err, b"unknown error")
        super().__init__(err)

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return (f"GLError(\n\terr = {self.err},\n\tdescription = {self.description!r},\n"
                f"\tbaseOperation = {name},\n\tcArguments = {self.cArguments!r}\n)")

    __repr__ = __str__


class EngineError(RuntimeError):
    """softrender's pipeline failed on a batch (a bug, not a GL error): the batch was dropped and the
    framebuffer left as it was before it; the context goes on working. The cause is chained."""


class CopyError(Error):
    """Raised while ERROR_ON_COPY is true for an array parameter that would need a copy."""


class NullFunctionError(Error):
    """OpenGL.error.NullFunctionError: PyOpenGL raises it for a call the GL it loaded lacks."""


class NotBuiltError(NullFunctionError, NotImplementedError):
    """A PyOpenGL call softrender does not implement yet; the message names the call and its
    feature."""


class NotBuiltImportError(NotBuiltError, ImportError):
    """Importing a PyOpenGL module whose feature softrender does not implement (OpenGL.GL.shaders):
    an ImportError, so that a program's fallback for a missing module still runs."""
