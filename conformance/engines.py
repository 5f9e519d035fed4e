"""The one interface through which conformance sees every implementation.

An engine context owns a framebuffer of a given size and exposes PyOpenGL-shaped ``gl``, ``glu``
and ``glut`` namespaces. ``render`` replays a trace into it and reads the framebuffer back through
the engine's own glReadPixels, so softrender's read-back is exercised exactly as Mesa's is.

Engine names: ``softrender``; ``llvmpipe`` and ``softpipe`` (Mesa through OSMesa);
``llvmpipe-egl`` and ``softpipe-egl`` (Mesa through EGL surfaceless). A Mesa engine must be
opened in a process of its own: the Gallium driver and PyOpenGL's platform are chosen at import
time (see conformance/worker.py).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .scenes import framebuffer_config
from .trace import StreamedCalls, Trace, bind, bind_each, compile_program, run_bound, run_timed, to_jsonable

ENGINES = ("softrender", "llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")
MESA_ENGINES = ENGINES[1:]

GL_RGBA = 0x1908
GL_UNSIGNED_BYTE = 0x1401
GL_UNSIGNED_INT = 0x1405
GL_DEPTH_COMPONENT = 0x1902
GL_STENCIL_INDEX = 0x1901
GL_READ_BUFFER = 0x0C02
# What glReadPixels reads through: PyOpenGL sets the first five before every read, the transfer
# state scales, offsets and maps what it reads. A snapshot sets them to these defaults and back.
PACK_DEFAULTS = {0x0D00: 0, 0x0D01: 0, 0x806B: 0, 0x806C: 0, 0x0D05: 1,    # swap, lsb, images, height, align
                 0x0D02: 0, 0x0D03: 0, 0x0D04: 0}                          # row length, skip rows, pixels
TRANSFER_DEFAULTS = {0x0D10: 0, 0x0D11: 0, 0x0D12: 0, 0x0D13: 0,            # map colour, stencil, index shift, offset
                     0x0D14: 1.0, 0x0D15: 0.0, 0x0D18: 1.0, 0x0D19: 0.0,    # red, green scale and bias
                     0x0D1A: 1.0, 0x0D1B: 0.0, 0x0D1C: 1.0, 0x0D1D: 0.0,    # blue, alpha
                     0x0D1E: 1.0, 0x0D1F: 0.0}                              # depth

WARMUP_FRAMES = 10      # untimed frames before the timed ones (see render)


@dataclass
class EngineResult:
    color: np.ndarray            # (H, W, 4) uint8, row 0 at the bottom as GL reads it
    depth: np.ndarray            # (H, W) uint32 in 24-bit depth units
    outputs: list                # query results and exceptions, see trace.run_bound
    ms: list[float]              # wall time of each timed replay (calls + glFinish)
    info: dict = field(default_factory=dict)   # renderer, version
    # (colour, depth, stencil) read at each checkpoint of render(checkpoints=...), in order
    snapshots: list = field(default_factory=list)
    # softrender.frame_profile's figures of one more frame, when asked for (softrender only)
    profile: dict | None = None


class SoftrenderEngine:
    name = "softrender"

    def __init__(self, width: int, height: int, framebuffer: dict | None = None, options: dict | None = None):
        """`options`: the context's speed/accuracy settings (softrender.state.accuracy), if any."""
        import softrender
        from softrender import GL, GLU, GLUT
        softrender.ERROR_CHECKING = False   # errors go to the trace's glGetError calls
        self.width, self.height = width, height
        self.framebuffer = framebuffer_config(framebuffer)
        bits = self.framebuffer
        self.context = softrender.Context(width, height, alpha_bits=bits["alpha"],
                                          depth_bits=bits["depth"], stencil_bits=bits["stencil"],
                                          accum_bits=bits["accum"], **(options or {}))
        self.context.make_current()
        self.gl, self.glu, self.glut = GL, GLU, GLUT

    def info(self) -> dict:
        import softrender
        return {"renderer": self.gl.glGetString(self.gl.GL_RENDERER).decode(),
                "version": softrender.__version__}

    def make_current(self):
        self.context.make_current()

    def profile_frame(self, program) -> dict:
        """softrender.frame_profile's figures of one frame of `program`, finished."""
        from softrender.frame_profile import profile_frame

        def frame():
            program()
            self.gl.glFinish()
        return profile_frame(self.context, frame)

    def close(self):
        pass


def open_engine(name: str, width: int, height: int, framebuffer: dict | None = None,
                options: dict | None = None):
    """A context of `name` with the framebuffer configuration `framebuffer` (bits of alpha,
    depth, stencil and accum; None: conformance.scenes.DEFAULT_FRAMEBUFFER) and, for
    softrender, the speed/accuracy `options` (Mesa has none)."""
    if name == "softrender":
        return SoftrenderEngine(width, height, framebuffer, options)
    if options:
        raise ValueError(f"{name} takes no engine options (given {options})")
    if name in MESA_ENGINES:
        from reference.mesa import MesaEngine
        driver, _, platform = name.partition("-")
        bits = framebuffer_config(framebuffer)
        return MesaEngine(width, height, driver=driver, platform=platform or "osmesa",
                          alpha_bits=bits["alpha"], depth_bits=bits["depth"],
                          stencil_bits=bits["stencil"], accum_bits=bits["accum"])
    raise ValueError(f"unknown engine {name!r}; choose from {', '.join(ENGINES)}")


def read_back(engine, framebuffer: dict | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Colour and depth; a context without a depth buffer gives zeros for depth (reading it
    would be GL_INVALID_OPERATION)."""
    gl, w, h = engine.gl, engine.width, engine.height
    color = np.frombuffer(bytes(gl.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)),
                          dtype=np.uint8).reshape(h, w, 4).copy()
    if not framebuffer_config(framebuffer)["depth"]:
        return color, np.zeros((h, w), dtype=np.uint32)
    raw = gl.glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)
    depth = np.asarray(raw, dtype=np.uint32).reshape(-1)[: w * h].reshape(h, w) >> 8
    return color, depth


def snapshot(engine, framebuffer: dict | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Colour, depth and stencil in the middle of a replay, leaving GL as the trace left it: the
    pack and transfer state are set to their defaults for the reads and put back, a colour read
    buffer of GL_NONE reads as zeros, absent buffers as zeros, so no read sets a GL error. Take it
    only outside glBegin/glEnd and display-list compiles (where a glReadPixels is itself an error
    or glPixelTransfer is compiled instead of run)."""
    gl, w, h = engine.gl, engine.width, engine.height
    bits = framebuffer_config(framebuffer)
    pack = {p: int(gl.glGetIntegerv(p)) for p in PACK_DEFAULTS}
    transfer = {p: (float(gl.glGetFloatv(p)) if isinstance(d, float) else int(gl.glGetIntegerv(p)))
                for p, d in TRANSFER_DEFAULTS.items()}
    for pname, value in PACK_DEFAULTS.items():
        gl.glPixelStorei(pname, value)
    changed = {p: v for p, v in transfer.items() if v != TRANSFER_DEFAULTS[p]}
    for pname in changed:
        _pixel_transfer(gl, pname, TRANSFER_DEFAULTS[pname])
    color = np.zeros((h, w, 4), dtype=np.uint8)
    if int(gl.glGetIntegerv(GL_READ_BUFFER)):
        color = np.frombuffer(bytes(gl.glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)),
                              dtype=np.uint8).reshape(h, w, 4).copy()
    depth = np.zeros((h, w), dtype=np.uint32)
    if bits["depth"]:
        raw = gl.glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT)
        depth = np.asarray(raw, dtype=np.uint32).reshape(-1)[: w * h].reshape(h, w) >> 8
    stencil = np.zeros((h, w), dtype=np.uint8)
    if bits["stencil"]:
        raw = gl.glReadPixels(0, 0, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE)
        stencil = np.frombuffer(bytes(raw), dtype=np.uint8)[: w * h].reshape(h, w).copy()
    for pname, value in pack.items():
        gl.glPixelStorei(pname, value)
    for pname, value in changed.items():
        _pixel_transfer(gl, pname, value)
    return color, depth, stencil


def _pixel_transfer(gl, pname: int, value) -> None:
    (gl.glPixelTransferf if isinstance(value, float) else gl.glPixelTransferi)(pname, value)


def render(engine, trace: Trace, repeat: int = 0, checkpoints=(), profile: bool = False) -> EngineResult:
    """Replay `trace` on a fresh context, read it back, then time `repeat` further replays.

    The compared image and outputs come from the first replay; the timed replays run on the same
    context after it, so JIT compilation (llvmpipe, numba) is out of the figures. `checkpoints`
    (call counts, 0 to len(trace.calls)) take a `snapshot` after that many calls of the first
    replay, for finding where two engines part (conformance/bisect.py). `profile`: one more
    frame after the timed ones with softrender's frame profile on (its pipeline paths, kernel
    variants and time per stage); engines without one ignore it.
    """
    engine.make_current()
    # Mesa replays GL_PHONG_WIN through a GLSL program (reference/phong.py)
    gl = engine.replay_gl(trace.calls) if hasattr(engine, "replay_gl") else engine.gl
    if isinstance(trace.calls, StreamedCalls):
        return _render_streamed(engine, trace, gl, repeat)
    bound = bind(trace, gl, engine.glu, engine.glut)
    outputs, snapshots, done = [], [], 0
    for cut in sorted(checkpoints):
        outputs += run_bound(bound[done:cut])
        snapshots.append(snapshot(engine, trace.framebuffer))
        done = cut
    outputs += run_bound(bound[done:])
    color, depth = _finish(engine, trace, outputs, len(trace.calls))
    # Timed replays run the trace as a straight-line program (what a person would have written);
    # a trace whose calls raise (the error scenes) keeps the replay loop, which goes on past them.
    raised = any("raised" in record for record in outputs)
    frame = bound[trace.frame_from:]       # the set-up before it ran once, above
    program = (None if raised or not (repeat or profile) else compile_program(frame)) or (lambda: run_timed(frame))
    # Untimed warm-up frames: CPython (3.11+) specialises a function's bytecode only once it has
    # run 8 times, and a straight-line program runs once a frame. Without these, the first 8 timed
    # frames run unspecialised (about 1.2-2x slower, for every engine) and the median lands on the
    # step. A program drawn every frame is past this after its first frames.
    for _ in range(WARMUP_FRAMES if repeat else 0):
        program()
        engine.gl.glFinish()
        engine.gl.glGetError()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        program()
        engine.gl.glFinish()
        times.append((time.perf_counter() - start) * 1000.0)
        engine.gl.glGetError()
    profiled = None
    if profile and hasattr(engine, "profile_frame"):
        profiled = engine.profile_frame(program)
        engine.gl.glGetError()
    return EngineResult(color, depth, outputs, times, engine.info(), snapshots, profiled)


def _finish(engine, trace: Trace, outputs: list, count: int):
    """The error left at the end as an output, then the framebuffer read back."""
    final_error = engine.gl.glGetError()
    if final_error:
        outputs.append({"index": count, "call": "glGetError", "value": to_jsonable(final_error)})
    engine.gl.glFinish()
    return read_back(engine, trace.framebuffer)


def _render_streamed(engine, trace: Trace, gl, repeat: int) -> EngineResult:
    """render() of a trace streamed from its file (trace.open_streamed): each replay reads the
    calls again, one at a time, so memory does not grow with the trace's length; a timed frame
    replays the whole trace through the replay loop."""
    count = 0

    def counted(bound):
        nonlocal count
        for item in bound:
            count = item[0] + 1
            yield item
    outputs = run_bound(counted(bind_each(trace.calls, gl, engine.glu, engine.glut)))
    color, depth = _finish(engine, trace, outputs, count)
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run_timed(bind_each(trace.calls, gl, engine.glu, engine.glut))
        engine.gl.glFinish()
        times.append((time.perf_counter() - start) * 1000.0)
        engine.gl.glGetError()
    return EngineResult(color, depth, outputs, times, engine.info())
