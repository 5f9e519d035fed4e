"""The conformance reference: real Mesa (llvmpipe, softpipe) reached through PyOpenGL.

`reference.mesa.MesaEngine` opens an OSMesa or EGL-surfaceless context and exposes PyOpenGL's
GL/GLU/GLUT modules as an engine (see conformance/engines.py). The Gallium driver and PyOpenGL's
platform are fixed when OpenGL is first imported, so one process hosts one (driver, platform):
call `reference.mesa.configure(driver, platform)` before anything imports OpenGL.

Importing this package imports nothing from OpenGL.
"""
