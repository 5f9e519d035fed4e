"""Texture sampling, level of detail and the texture environments against llvmpipe in the same
run: tools/probe_texture.py (in a child process, as PyOpenGL on Mesa runs apart from softrender's
tests) draws a share of its probes on both engines: random textures magnified and minified under
every wrap mode and both filters (1D, 2D, 3D, a size that is not a power of two), a plane
receding to the horizon under the mipmap filters with LOD bias, clamps and base/max level,
projective coordinates, every environment mode on every base format, COMBINE recipes, two
units, and textured points. Every pixel must be equal."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROBES = ("magnify", "minify", "env", "multi", "points", "lerp")


def test_texturing_bit_identical_to_llvmpipe():
    done = subprocess.run([sys.executable, "tools/probe_texture.py", *PROBES, "--quick"],
                          cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert done.stdout.count(" identical of ") == len(PROBES)
