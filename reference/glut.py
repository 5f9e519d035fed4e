"""GLUT programs on Mesa, headless: softrender's GLUT runtime driving Mesa contexts.

freeglut itself cannot run here (glutInit needs an X display), so `install(engine)` puts a module
standing for OpenGL.GLUT into sys.modules: PyOpenGL's GLUT constants, freeglut's own geometry and
font calls (through reference.mesa.HeadlessGlut, which lets them run without glutInit), and for
every other call softrender.glut_runtime's windows, callbacks and main loop, each window an
OSMesa context. The same program, unmodified, then runs on softrender (softrender.GLUT) and on
Mesa with one main loop and one clock.
"""
from __future__ import annotations

import sys
import types

import numpy as np

from softrender import glut_runtime
from . import mesa

_GL_UNSIGNED_BYTE = 0x1401


class MesaBackend(glut_runtime.Backend):
    """glut_runtime's engine interface over reference.mesa.MesaEngine (OSMesa)."""

    def __init__(self, driver: str):
        self.driver = driver
        self.current = None

    def create(self, width, height, bits):
        engine = mesa.MesaEngine(width, height, driver=self.driver, platform="osmesa",
                                 alpha_bits=bits["alpha"], depth_bits=bits["depth"],
                                 stencil_bits=bits["stencil"], accum_bits=bits["accum"])
        self.current = engine
        return engine

    def make_current(self, surface):
        surface.make_current()
        self.current = surface

    def viewport(self, surface, width, height):
        self.make_current(surface)
        surface.gl.glViewport(0, 0, width, height)

    def resize(self, surface, width, height):
        surface.gl.glFinish()
        surface.resize(width, height)
        if self.current is not None and self.current is not surface:
            self.current.make_current()
        return surface

    def read_color(self, surface):
        surface.make_current()
        surface.gl.glFinish()
        image = surface.color_buffer()
        if self.current is not None and self.current is not surface:
            self.current.make_current()
        return image

    def destroy(self, surface):
        if self.current is surface:
            self.current = None
        surface.close()


def glut_module(runtime: glut_runtime.GlutRuntime, glut) -> types.ModuleType:
    """The module a program gets for OpenGL.GLUT: PyOpenGL's names, with freeglut drawing the
    geometry and fonts and `runtime` doing the rest."""
    module = types.ModuleType("OpenGL.GLUT", __doc__)
    names = {name: getattr(glut, name) for name in dir(glut) if not name.startswith("_")}
    for name, value in glut_runtime.FREEGLUT_CONSTANTS.items():
        names.setdefault(name, value)
    drawing = mesa.HeadlessGlut(glut)
    for name in names:
        if name.startswith(mesa._GLUT_DRAWING_CALLS) and callable(names[name]):
            names[name] = getattr(drawing, name)
    names.update(runtime.functions())
    module.__dict__.update(names)      # no __all__, as PyOpenGL's: `import *` takes every name
    return module


def install(engine: str = "llvmpipe") -> glut_runtime.GlutRuntime:
    """Configure this process for Mesa `engine` (llvmpipe or softpipe, OSMesa) and make
    `import OpenGL.GLUT` give the runtime's module; returns the runtime."""
    mesa.configure(engine, "osmesa")
    import OpenGL
    from OpenGL import GLUT
    if not mesa._enable_glut_geometry(GLUT):
        raise mesa.ReferenceSetupError("freeglut's geometry cannot run without glutInit here "
                                       "(is libglut3.12 installed?)")
    runtime = glut_runtime.GlutRuntime(MesaBackend(engine))
    module = glut_module(runtime, GLUT)
    sys.modules["OpenGL.GLUT"] = module
    OpenGL.GLUT = module
    return runtime


def install_engine(engine: str, settings: glut_runtime.RunSettings) -> glut_runtime.GlutRuntime:
    runtime = install(engine)
    runtime.reset(settings)
    return runtime


if __name__ == "__main__":
    # `python -m reference.glut --engine llvmpipe ... -- PROGRAM ARGS`: what
    # softrender.glut_runtime.run_program starts for a Mesa engine.
    sys.exit(glut_runtime.child_main(sys.argv[1:], install=install_engine))
