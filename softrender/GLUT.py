"""softrender.GLUT: freeglut's calls and enumerants, drawing into softrender contexts.

The windows, callbacks and main loop are softrender.glut_runtime's, run headless on a
deterministic clock (see that module); each window is a softrender.Context.
"""
from .constants import *  # noqa: F401,F403
from . import glut_runtime as _runtime
from .context import Context as _Context, current_context as _current_context


class SoftrenderBackend(_runtime.Backend):
    """glut_runtime's engine interface over softrender.Context."""

    def create(self, width, height, bits):
        return _Context(width, height, alpha_bits=bits["alpha"], depth_bits=bits["depth"],
                        stencil_bits=bits["stencil"], accum_bits=bits["accum"]).make_current()

    def make_current(self, surface):
        surface.make_current()

    def viewport(self, surface, width, height):
        from . import GL
        surface.make_current()
        GL.glViewport(0, 0, width, height)

    def resize(self, surface, width, height):
        from .pipeline.framebuffer import Framebuffer
        from . import GL
        previous = _current_context()
        surface.make_current()
        GL.glFinish()
        old = surface.framebuffer
        surface.framebuffer = Framebuffer(width, height, old.alpha_bits, old.depth_bits,
                                          old.stencil_bits, old.accum_bits)
        surface.width, surface.height = width, height
        (previous or surface).make_current()
        return surface

    def read_color(self, surface):
        from . import GL
        previous = _current_context()
        surface.make_current()
        GL.glFinish()
        image = surface.framebuffer.color.copy()
        if previous is not None:
            previous.make_current()
        return image


runtime = _runtime.GlutRuntime(SoftrenderBackend())
globals().update(_runtime.FREEGLUT_CONSTANTS)
globals().update(runtime.functions())
HAVE_FREEGLUT = True          # PyOpenGL's flag: freeglut's extensions are there

__all__ = [name for name in globals() if name.startswith(("glut", "GLUT_"))] + ["HAVE_FREEGLUT"]
