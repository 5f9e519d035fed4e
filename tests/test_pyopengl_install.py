"""An unmodified PyOpenGL program draws with softrender after softrender.pyopengl.install().

The same program file runs twice in fresh processes: once on real PyOpenGL over Mesa's llvmpipe
(OSMesa), once on softrender. Their printed results must agree: the error raised, the return
types, and the pixels (within one unit per channel, the conformance tolerance).
"""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

PROGRAM = Path(__file__).parent / "programs" / "lit_free_scene.py"
ROOT = Path(__file__).resolve().parent.parent

# Real PyOpenGL with its default error checking, on an OSMesa llvmpipe context with a 24-bit
# depth buffer (as the reference always has).
ON_MESA = f"""
import os, runpy
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
os.environ["GALLIUM_DRIVER"] = "llvmpipe"
from OpenGL import GL, osmesa, arrays
context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
buffer = arrays.GLubyteArray.zeros((32, 48, 4))
assert osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, 48, 32)
assert b"llvmpipe" in GL.glGetString(GL.GL_RENDERER)
runpy.run_path({str(PROGRAM)!r}, run_name="__main__")
"""

ON_SOFTRENDER = f"""
import runpy, softrender, softrender.pyopengl
softrender.pyopengl.install()
softrender.Context(48, 32).make_current()
runpy.run_path({str(PROGRAM)!r}, run_name="__main__")
assert "OpenGL.raw" not in __import__("sys").modules   # real PyOpenGL never loaded
"""


def _run(code):
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=ROOT, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    summary, pixels = result.stdout.strip().splitlines()[-2:]
    return summary, np.frombuffer(bytes.fromhex(pixels), dtype=np.uint8).reshape(32, 48, 4)


@pytest.fixture(scope="module")
def both():
    return _run(ON_MESA), _run(ON_SOFTRENDER)


def test_same_errors_and_types(both):
    (mesa_summary, _), (soft_summary, _) = both
    assert mesa_summary.split()[0] == "1280"
    assert soft_summary == mesa_summary


def test_same_pixels(both):
    (_, mesa_pixels), (_, soft_pixels) = both
    diff = np.abs(mesa_pixels.astype(int) - soft_pixels.astype(int)).max(axis=2)
    assert (mesa_pixels != mesa_pixels[0, 0]).any(axis=2).sum() > 300   # the program drew
    assert (diff > 1).sum() == 0


def test_install_refuses_after_real_pyopengl():
    code = ("import OpenGL, softrender.pyopengl\n"
            "try:\n    softrender.pyopengl.install()\nexcept RuntimeError as e:\n    print('refused')\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert "refused" in result.stdout
