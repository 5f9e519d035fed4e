"""Run a PyOpenGL program so that `apitrace trace` sees its GL calls.

    apitrace trace -o PROGRAM.trace python -m conformance.apitrace_pyopengl PROGRAM.py [ARGS]

PyOpenGL (3.1.7 and later) takes its GL functions from GLVND's libOpenGL.so.0 when there is one,
and apitrace's GLX wrapper intercepts only libGL: traced as it is, such a program records its
window system calls and none of its own GL calls. This runs the program as __main__ (with ARGS in
sys.argv) after making PyOpenGL load libGL.so.1 instead, the library apitrace intercepts; nothing
else about the program changes.
"""
from __future__ import annotations

import ctypes
import runpy
import sys


def main(argv: list[str]) -> None:
    if not argv:
        sys.exit("usage: python -m conformance.apitrace_pyopengl PROGRAM.py [ARGS]")
    from OpenGL.platform import ctypesloader

    load = ctypesloader.loadLibrary

    def load_libgl(dll_type, name, mode=ctypes.RTLD_GLOBAL):
        if name == "OpenGL":        # PyOpenGL falls back to "GL", which apitrace intercepts
            raise OSError("libOpenGL is skipped so that apitrace sees the GL calls")
        return load(dll_type, name, mode)

    ctypesloader.loadLibrary = load_libgl
    sys.argv = list(argv)
    runpy.run_path(argv[0], run_name="__main__")


if __name__ == "__main__":
    main(sys.argv[1:])
