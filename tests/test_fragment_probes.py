"""The fragment stage's colour arithmetic against llvmpipe in the same run: tools/probe_fragment.py
(in a child process, as PyOpenGL on Mesa runs apart from softrender's tests) draws smooth random
triangles, orthographic and perspective, and the blending scenes' destination gradient split along
either diagonal, perspective quads, strips, fans and polygons in a colour on rounding ties (as
the current colour and per vertex), and a small share of every blend factor pair, on both; every
pixel must be equal.
The former float64 colour planes left 10.7% of the full interpolation probe one unit off (rounding ties)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_interpolation_and_blending_bit_identical_to_llvmpipe():
    done = subprocess.run([sys.executable, "tools/probe_fragment.py", "interpolation", "blend", "--quick"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert done.stdout.count(" identical of ") == 2
