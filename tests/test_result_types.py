"""What glGet* and glReadPixels return, as Python objects: the type, dtype and shape PyOpenGL gives
on Mesa for every OpenGL 1.x pname in every form and every format and type pair of glReadPixels,
compared with softrender's. (The conformance scenes compare the values; their outputs do not keep
dtypes, so np.int32 against np.int64 or float32 against float64 would pass there.)

PyOpenGL on Mesa runs in a child process (`python tests/test_result_types.py`), which prints what
it got as JSON.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SIZE = 8


def _describe(value):
    """type name, dtype and shape (len for bytes) of a result; an exception's type name."""
    import numpy as np
    if isinstance(value, np.ndarray):
        return [type(value).__name__, value.dtype.name, list(value.shape)]
    if isinstance(value, np.generic):
        return [type(value).__name__, value.dtype.name, []]
    if isinstance(value, (bytes, bytearray)):
        return [type(value).__name__, None, [len(value)]]
    return [type(value).__name__, None, None]


def _calls(gl):
    """(label, thunk) for every query compared."""
    from conformance.scenes.state import BASIC_TYPES, PACKED_TYPES, PNAMES, READ_FORMATS, _gl_enum
    calls = []
    for name in PNAMES:
        for form in ("glGetBooleanv", "glGetIntegerv", "glGetFloatv", "glGetDoublev"):
            calls.append((f"{form}({name})", (lambda f=getattr(gl, form), p=getattr(gl, "GL_" + name): f(p))))
    for fmt in READ_FORMATS:
        for typ in BASIC_TYPES + PACKED_TYPES + ["DOUBLE"]:
            calls.append((f"glReadPixels({fmt}, {typ})",
                          (lambda f=_gl_enum(gl, fmt), t=_gl_enum(gl, typ): gl.glReadPixels(1, 2, 3, 2, f, t))))
    calls.append(("glIsEnabled(GL_LIGHTING)", lambda: gl.glIsEnabled(gl.GL_LIGHTING)))
    calls.append(("glGetLightfv(POSITION)", lambda: gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)))
    calls.append(("glGetMaterialiv(SHININESS)", lambda: gl.glGetMaterialiv(gl.GL_FRONT, gl.GL_SHININESS)))
    return calls


def _run(gl) -> dict:
    out = {}
    for label, thunk in _calls(gl):
        try:
            out[label] = _describe(thunk())
        except Exception as exc:       # the exception type is part of the answer
            out[label] = ["raised", type(exc).__name__, None]
        gl.glGetError()
    return out


def _mesa_results() -> dict:
    done = subprocess.run([sys.executable, __file__], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_result_types_match_pyopengl_on_mesa():
    import softrender
    from softrender import GL
    mesa = _mesa_results()
    checking = softrender.ERROR_CHECKING
    softrender.ERROR_CHECKING = False       # as the reference runs PyOpenGL
    try:
        softrender.Context(SIZE, SIZE).make_current()
        ours = _run(GL)
    finally:
        softrender.ERROR_CHECKING = checking
    assert ours.keys() == mesa.keys()
    differ = {k: (ours[k], mesa[k]) for k in mesa if ours[k] != mesa[k]}
    assert not differ, f"{len(differ)} of {len(mesa)} differ (softrender, PyOpenGL on Mesa): " + \
        "; ".join(f"{k}: {v}" for k, v in list(differ.items())[:10])
    assert len(mesa) > 1400      # every pname and format-type pair was compared


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    from reference.mesa import MesaEngine
    engine = MesaEngine(SIZE, SIZE)
    print(json.dumps(_run(engine.gl)))
    sys.stdout.flush()
    import os
    os._exit(0)      # skip interpreter teardown (PyOpenGL's context cleanup)
