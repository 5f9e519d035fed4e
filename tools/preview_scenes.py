"""Render every registered conformance scene directly on Mesa llvmpipe and write upright PNGs.

    python tools/preview_scenes.py OUTDIR [--feature F ...] [--name N ...] [--zoom Z] [--record]

Each scene runs on a fresh OSMesa context (RGBA, 24-bit depth, 8-bit stencil) of the scene's own
size, with gl=OpenGL.GL and glu=OpenGL.GLU, exactly as the scene code is written. PyOpenGL's error
checking is off so that errors reach the scene's own glGetError calls; every non-zero glGetError
result is printed, together with the error still pending after the scene. Images are flipped so
row 0 is at the top. With --zoom the PNG is enlarged by pixel replication for inspection.

--record also records each scene through conformance.trace (the JSON round trip included), which is
how the conformance matrix will see it; if the softrender package cannot be imported yet, the
constants are read straight from softrender/constants.py.

Also prints a short summary per scene: distinct colours in the image and whether it is empty
(all the clear colour), which is a quick check that each scene draws something.
"""
from __future__ import annotations

import argparse
import importlib
import importlib.util
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import OpenGL  # noqa: E402

OpenGL.ERROR_CHECKING = False

from OpenGL import GL, GLU, osmesa  # noqa: E402
from OpenGL import arrays  # noqa: E402


class _ErrorLoggingGL:
    """OpenGL.GL with glGetError results (and, if asked, every query result) written down."""

    def __init__(self, log: list, results: list | None = None):
        self._log = log
        self._results = results

    def __getattr__(self, name):
        target = getattr(GL, name)
        if not callable(target) or not name.startswith("gl"):
            return target
        log, results = self._log, self._results
        if name != "glGetError" and results is None:
            return target

        def call(*args):
            value = target(*args)
            if name == "glGetError":
                log.append(int(value))
            if results is not None and value is not None:
                results.append((name, args, value))
            return value
        return call


def render_on_mesa(scene, results=None):
    """Run one scene on a fresh llvmpipe context; return (rgba upright uint8, error log, pending).

    With a `results` list, every call that returns something is appended to it as (name, args, value).
    """
    w, h = scene.width, scene.height
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    if not ctx:
        raise RuntimeError("OSMesaCreateContextExt failed")
    buf = arrays.GLubyteArray.zeros((h, w, 4))
    try:
        if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, w, h):
            raise RuntimeError("OSMesaMakeCurrent failed")
        log: list[int] = []
        scene.func(_ErrorLoggingGL(log, results), GLU, None)
        pending = int(GL.glGetError())
        GL.glFinish()
        raw = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        image = np.frombuffer(bytes(raw), dtype=np.uint8).reshape(h, w, 4)[::-1].copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)
    return image, log, pending


def _short(value):
    if isinstance(value, np.ndarray):
        if value.size > 16:
            return f"array{value.shape}"
        return np.array2string(value.reshape(-1), precision=9, separator=",").replace("\n", "")
    if isinstance(value, int) and value > 9:
        return hex(value)
    return repr(value)


def _constants_module():
    try:
        importlib.import_module("softrender.GL")      # only whether the engine imports
        return None
    except Exception:
        spec = importlib.util.spec_from_file_location("_softrender_constants",
                                                      ROOT / "softrender" / "constants.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module


def record_scene(scene, constants):
    """Record a scene the way conformance does; returns the number of calls recorded."""
    from conformance import trace as tr
    if constants is None:
        t = tr.record(scene.func, scene.name, scene.feature, scene.width, scene.height)
    else:
        t = tr.Trace(scene.name, scene.feature, scene.width, scene.height)
        scene.func(tr._RecordingNamespace(t, constants), tr._RecordingNamespace(t, constants),
                   tr._RecordingNamespace(t, constants))
        t.calls = [(n, tuple(tr.decode_arg(tr.encode_arg(a)) for a in args)) for n, args in t.calls]
    import json
    for name, args in t.calls:
        json.dumps([tr.encode_arg(a) for a in args], allow_nan=False)
    return len(t.calls)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir")
    parser.add_argument("--feature", action="append", help="only scenes of this feature")
    parser.add_argument("--name", action="append", help="only the scene of this name")
    parser.add_argument("--zoom", type=int, default=1, help="enlarge each PNG by this factor")
    parser.add_argument("--record", action="store_true", help="also check that each scene records")
    parser.add_argument("--outputs", action="store_true",
                        help="print every query result (glGet*, glIsEnabled, glGetError)")
    parser.add_argument("--alpha", action="store_true",
                        help="keep the alpha channel in the PNG (default: RGB, so the picture shows)")
    args = parser.parse_args(argv)

    from PIL import Image
    from conformance.scenes import select

    outdir = Path(args.outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    scenes = select(args.feature, args.name)
    constants = _constants_module() if args.record else None
    if args.record and constants is not None:
        print("note: softrender does not import; recording with softrender/constants.py")
    problems = 0
    for scene in scenes:
        start = time.perf_counter()
        try:
            results = [] if args.outputs else None
            image, log, pending = render_on_mesa(scene, results)
        except Exception as exc:
            print(f"{scene.feature:10s} {scene.name:36s} FAILED: {type(exc).__name__}: {exc}")
            problems += 1
            continue
        ms = (time.perf_counter() - start) * 1000.0
        errors = [e for e in log if e]
        colours = len(np.unique(image.reshape(-1, 4), axis=0))
        note = []
        if colours <= 1:
            note.append("ONE COLOUR")
        if errors:
            note.append("glGetError " + ",".join(hex(e) for e in errors))
        if pending:
            note.append(f"pending {pending:#x}")
        if args.record:
            try:
                note.append(f"{record_scene(scene, constants)} calls")
            except Exception as exc:
                note.append(f"RECORD FAILED {type(exc).__name__}: {exc}")
                problems += 1
        if (errors or pending) and scene.feature != "errors":
            problems += 1
        print(f"{scene.feature:10s} {scene.name:36s} {scene.width}x{scene.height} {ms:7.1f} ms "
              f"{colours:5d} colours  {'; '.join(note)}")
        for name, call_args, value in results or []:
            shown = ", ".join(_short(a) for a in call_args)
            print(f"    {name}({shown}) -> {_short(value)}")
        img = Image.fromarray(image if args.alpha else image[:, :, :3].copy(),
                              "RGBA" if args.alpha else "RGB")
        if args.zoom > 1:
            img = img.resize((scene.width * args.zoom, scene.height * args.zoom), Image.NEAREST)
        img.save(outdir / f"{scene.name}.png")
    print(f"{len(scenes)} scenes, {problems} with problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
