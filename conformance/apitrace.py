"""Importing a trace recorded with apitrace (any OpenGL program) into the project's trace format.

    python -m conformance import-apitrace PROGRAM.trace [--frames A-B] --out TRACE.jsonl

The trace is read through `apitrace pickle` (/usr/bin/apitrace of Debian's apitrace package, a C++
program that needs no Python), which writes every call exactly, as a stream of Python pickles
(protocol 3), one per call: apitrace's own format, read here with the standard library's pickle,
nothing but the one class below allowed to load:

    (number, name, [(argument name, value), ...], return value, flags)

Values are None, bool, int, float, str, bytes (a blob: memory apitrace copied, such as a client
array or an image), lists (C arrays, output parameters included) and dicts (C structures); a
pointer apitrace did not follow is an int of the class `unpickle.Pointer`, the only global a
stream names. `flags` are apitrace's call flags (CALL_FLAG_* below).

What the import does with the calls:
- GLX, EGL and WGL calls are dropped; the framebuffer's configuration comes from the attributes the
  program asked for (glXChooseFBConfig, glXChooseVisual, eglChooseConfig: any depth, stencil,
  alpha or accumulation size asked for gives the project's 24, 8, 8 and 16 bits, none gives 0), its
  size from the viewport apitrace records when the context is first made current (a "fake" call,
  also dropped: every engine's context starts with that viewport and scissor box).
- Client arrays: a program's glVertexPointer into its own memory is not recorded; before each
  draw apitrace writes fake pointer calls whose blob holds the elements the draw reads. Those
  become numpy arrays of the call's type, one row per element (a stride is resolved into a packed
  array, which reads the same elements). glDrawElements' index blob becomes an index array.
- Display lists are kept as recorded (glNewList ... glEndList, glCallList(s)).
- Queries (glGet*, glGetError, glReadPixels, glGenTextures, ...) keep their inputs only: the
  results apitrace recorded are not replayed, each engine answers them and the answers are the
  replay's outputs, compared between engines. glGetString is dropped (its answer names the
  implementation, not a rendering result).
- Frames end at each call apitrace flags as ending a frame (glXSwapBuffers, eglSwapBuffers).
  `--frames A-B` (0-based, inclusive) keeps the calls up to the end of frame B and starts the timed
  part of the trace (its frame_from) at frame A; by default every frame is kept and the timed part
  is the last frame. The calls before frame A still run once: they make the state frame A starts
  from.

Refused, with a one-line message naming the file and the call: glArrayElement while a client array
is enabled (apitrace records no data for it), a data pointer apitrace did not record (memory it
could not see, or a buffer object's offset), more than one context, and a file that apitrace cannot
read to its end (damaged, truncated, not a trace).
"""
from __future__ import annotations

import inspect
import io
import pickle
import shutil
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from .scenes import DEFAULT_FRAMEBUFFER
from .trace import Trace, TraceError

# apitrace's call flags (lib/trace/trace_model.hpp)
CALL_FLAG_FAKE = 1 << 0
CALL_FLAG_END_FRAME = 1 << 5
CALL_FLAG_INCOMPLETE = 1 << 6
CALL_FLAG_MARKER = 1 << 8

PLATFORM_PREFIXES = ("glX", "egl", "wgl", "CGL")

# Requested framebuffer attributes: GLX (glxtokens.h) and EGL (egl.h) numbers -> the project's bits
GLX_BOOLEANS = {1, 4, 5, 6}    # GLX_USE_GL, GLX_RGBA, GLX_DOUBLEBUFFER, GLX_STEREO: no value in glXChooseVisual
GLX_DOUBLEBUFFER = 5
GLX_SIZES = {11: "alpha", 12: "depth", 13: "stencil", 14: "accum", 15: "accum", 16: "accum", 17: "accum"}
EGL_SIZES = {0x3021: "alpha", 0x3025: "depth", 0x3026: "stencil"}
EGL_NONE = 0x3038
PROJECT_BITS = {"alpha": 8, "depth": 24, "stencil": 8, "accum": 16}

# GL type numbers -> numpy dtypes, for client arrays and indices
GL_DTYPES = {0x1400: np.int8, 0x1401: np.uint8, 0x1402: np.int16, 0x1403: np.uint16,
             0x1404: np.int32, 0x1405: np.uint32, 0x1406: np.float32, 0x140A: np.float64}
GL_BGRA = 0x80E1

# pointer call -> (index of size or None for a fixed size, fixed size, index of type or None: GLboolean)
ARRAY_POINTERS = {
    "glVertexPointer": (0, None, 1), "glColorPointer": (0, None, 1), "glTexCoordPointer": (0, None, 1),
    "glSecondaryColorPointer": (0, None, 1), "glNormalPointer": (None, 3, 0),
    "glFogCoordPointer": (None, 1, 0), "glIndexPointer": (None, 1, 0), "glEdgeFlagPointer": (None, 1, None),
}
# draw call -> (index of the index type, index of the indices)
INDEXED_DRAWS = {"glDrawElements": (2, 3), "glDrawRangeElements": (4, 5)}
# the client arrays, as glEnableClientState names them
CLIENT_ARRAYS = {0x8074, 0x8075, 0x8076, 0x8077, 0x8078, 0x8079, 0x845E, 0x8457}
# Calls whose trailing arguments are results: only the inputs the engine's signature requires stay.
RESULT_CALLS = ("glGet", "glReadPixels", "glGen", "glSelectBuffer", "glFeedbackBuffer",
                "glAreTexturesResident")
DROPPED_QUERIES = ("glGetString",)
# glCallLists' list types (GL_2_BYTES .. GL_4_BYTES read big-endian groups of bytes)
LIST_BYTES = {0x1407: 2, 0x1408: 3, 0x1409: 4}


# The data pointers of OpenGL 1.x calls, by apitrace's argument names: a NULL among them arrives
# as a plain 0 (and becomes None, PyOpenGL's NULL); other memory arrives as a blob or a list.
DATA_POINTERS = frozenset({"pixels", "pointer", "indices", "bitmap", "lists", "points", "image",
                           "row", "column", "span", "table", "data"})


def is_null(value: Any) -> bool:
    return type(value) in (int, Pointer) and value == 0


class ApitraceError(TraceError):
    """An apitrace file that cannot be imported: one line naming the file (and call) and why."""


class Pointer(int):
    """An address apitrace recorded without the memory behind it (its pickles' unpickle.Pointer)."""


class _CallUnpickler(pickle.Unpickler):
    def find_class(self, module: str, name: str):
        if (module, name) == ("unpickle", "Pointer"):
            return Pointer
        raise pickle.UnpicklingError(f"unexpected global {module}.{name}")


@dataclass
class Call:
    number: int
    name: str
    args: list                 # [(name, value), ...]
    ret: Any
    flags: int

    def values(self) -> list:
        return [value for _, value in self.args]


def apitrace_binary() -> str | None:
    return shutil.which("apitrace")


def read_calls(path: str | Path) -> list[Call]:
    """Every call of the trace, through `apitrace pickle`; a file it cannot read to its end raises
    ApitraceError."""
    path = Path(path)
    if not path.is_file():
        raise ApitraceError(f"{path}: no such file")
    binary = apitrace_binary()
    if binary is None:
        raise ApitraceError(f"{path}: cannot read it: `apitrace` is not installed (Debian: apt-get install apitrace)")
    try:
        done = subprocess.run([binary, "pickle", str(path)], capture_output=True, timeout=600)
    except subprocess.TimeoutExpired:
        raise ApitraceError(f"{path}: apitrace pickle did not finish in 600 s") from None
    messages = [line.strip() for line in done.stderr.decode(errors="replace").splitlines() if line.strip()]
    if any("unexpected end of file" in line for line in messages):
        raise ApitraceError(f"{path}: truncated apitrace file (apitrace: unexpected end of file)")
    if done.returncode != 0:
        why = messages[-1][:160] if messages else f"exit status {done.returncode}"
        raise ApitraceError(f"{path}: not a readable apitrace file (apitrace pickle: {why})")
    calls = list(_unpickle(path, done.stdout))
    if not calls:
        raise ApitraceError(f"{path}: not an apitrace trace (apitrace pickle found no calls)")
    return calls


def _unpickle(path: Path, data: bytes) -> Iterator[Call]:
    stream = io.BytesIO(data)
    while stream.tell() < len(data):
        try:
            record = _CallUnpickler(stream).load()
            number, name, args, ret, flags = record
            args = [(str(arg_name), value) for arg_name, value in args]
        except Exception as exc:
            raise ApitraceError(f"{path}: apitrace pickle wrote a record this import cannot read "
                                f"at byte {stream.tell()}: {type(exc).__name__}: {exc}") from None
        yield Call(int(number), str(name), args, ret, int(flags))


# ---------------------------------------------------------------------------------------------
# conversion

@dataclass
class Imported:
    trace: Trace
    frames: list[int]                       # index of each frame's first call in trace.calls
    dropped: dict[str, int] = field(default_factory=dict)     # call name -> how many were dropped
    double_buffer: bool = False


def parse_frames(text: str | None) -> tuple[int, int] | None:
    """"A-B" or "A" (0-based, inclusive) -> (A, B); None -> None."""
    if text is None:
        return None
    first, _, last = text.partition("-")
    try:
        a, b = int(first), int(last or first)
    except ValueError:
        raise ValueError(f"--frames takes A-B or A (frame numbers from 0), not {text!r}") from None
    if a < 0 or b < a:
        raise ValueError(f"--frames {text}: needs 0 <= A <= B")
    return a, b


class _Converter:
    def __init__(self, path: Path):
        from softrender import GL
        self.path, self.gl = path, GL
        self.calls: list[tuple[str, tuple]] = []
        self.frame_starts = [0]
        self.dropped: dict[str, int] = {}
        self.framebuffer = {k: 0 for k in PROJECT_BITS}
        self.configured = False
        self.double_buffer = False
        self.size: tuple[int, int] | None = None
        self.contexts: set[int] = set()
        self.enabled_arrays: set[int] = set()

    def fail(self, call: Call, why: str):
        raise ApitraceError(f"{self.path}: call {call.number} {call.name}: {why}")

    def drop(self, name: str):
        self.dropped[name] = self.dropped.get(name, 0) + 1

    def add(self, call: Call) -> None:
        if call.flags & CALL_FLAG_INCOMPLETE:
            self.drop(call.name)            # the program stopped inside it: it never returned
        elif call.name.startswith(PLATFORM_PREFIXES):
            self.platform(call)
            self.drop(call.name)
        elif call.flags & CALL_FLAG_MARKER or call.name.endswith("GREMEDY"):
            self.drop(call.name)
        elif call.flags & CALL_FLAG_FAKE and call.name in ("glViewport", "glScissor"):
            if self.size is None:
                self.size = (int(call.values()[2]), int(call.values()[3]))
            self.drop(call.name)
        elif call.name.startswith(DROPPED_QUERIES):
            self.drop(call.name)
        else:
            self.gl_call(call)
        if call.flags & CALL_FLAG_END_FRAME and len(self.calls) > self.frame_starts[-1]:
            self.frame_starts.append(len(self.calls))

    # -- the window system's calls: configuration, contexts ---------------------------------
    def platform(self, call: Call) -> None:
        args = dict(call.args)
        if call.name in ("glXChooseFBConfig", "glXChooseFBConfigSGIX", "glXChooseVisual"):
            self.requested(args.get("attribList"), visual=call.name == "glXChooseVisual")
        elif call.name == "eglChooseConfig":
            self.requested_egl(args.get("attrib_list"))
        elif call.name.startswith("eglCreateWindowSurface"):
            self.double_buffer = True       # an EGL window surface is back-buffered, a pbuffer not
        elif call.name.startswith(("glXCreate", "eglCreateContext")) and "Context" in call.name:
            if call.ret:
                self.contexts.add(int(call.ret))
            if len(self.contexts) > 1:
                self.fail(call, "a second GL context: an imported trace replays into one context")

    def requested(self, attribs, visual: bool) -> None:
        if not isinstance(attribs, list):
            return
        self.configured = True
        i = 0
        while i < len(attribs) and attribs[i] != 0:
            key = attribs[i]
            if visual and key in GLX_BOOLEANS:
                self.double_buffer |= key == GLX_DOUBLEBUFFER
                i += 1
                continue
            value = attribs[i + 1] if i + 1 < len(attribs) else 0
            if key == GLX_DOUBLEBUFFER:
                self.double_buffer = bool(value)
            elif key in GLX_SIZES and value:
                self.framebuffer[GLX_SIZES[key]] = PROJECT_BITS[GLX_SIZES[key]]
            i += 2

    def requested_egl(self, attribs) -> None:
        if not isinstance(attribs, list):
            return
        self.configured = True
        for key, value in zip(attribs[0::2], attribs[1::2]):
            if key == EGL_NONE:
                break
            if key in EGL_SIZES and value:
                self.framebuffer[EGL_SIZES[key]] = PROJECT_BITS[EGL_SIZES[key]]

    # -- GL calls ----------------------------------------------------------------------------
    def gl_call(self, call: Call) -> None:
        name = self.engine_name(call.name)
        values = call.values()
        if name in ("glEnableClientState", "glDisableClientState") and values:
            (self.enabled_arrays.add if name == "glEnableClientState" else self.enabled_arrays.discard)(values[0])
        if name == "glArrayElement" and self.enabled_arrays & CLIENT_ARRAYS:
            self.fail(call, "glArrayElement with client arrays enabled: apitrace records no array data "
                            "for it (it warns 'user arrays with glArrayElement not supported'), so the "
                            "trace cannot be replayed; draw with glDrawArrays or glDrawElements")
        if name in ARRAY_POINTERS:
            args = self.array_pointer(call, name, values)
        elif name in INDEXED_DRAWS:
            args = self.indexed_draw(call, name, values)
        elif name == "glCallLists":
            args = self.call_lists(call, values)
        else:
            args = tuple(self.value(call, arg_name, v) for arg_name, v in call.args)
        self.calls.append((name, self.engine_arguments(call, name, args)))

    def engine_name(self, name: str) -> str:
        """The engine's name of a call: an ARB/EXT alias of a core call is the core call."""
        if hasattr(self.gl, name):
            return name
        for suffix in ("ARB", "EXT"):
            if name.endswith(suffix) and hasattr(self.gl, name[: -len(suffix)]):
                return name[: -len(suffix)]
        return name

    def engine_arguments(self, call: Call, name: str, args: tuple) -> tuple:
        """Drop the result parameters apitrace recorded (glGetFloatv's params, glReadPixels'
        pixels): the engine's PyOpenGL-shaped call returns them instead."""
        if not name.startswith(RESULT_CALLS):
            return args
        func = getattr(self.gl, name, None)
        try:
            parameters = inspect.signature(func).parameters.values()
        except (TypeError, ValueError):
            return args
        if any(p.kind is p.VAR_POSITIONAL for p in parameters):
            return args[:-1]        # C or Python forms (glAreTexturesResident): all but the result
        required = [p for p in parameters if p.default is p.empty
                    and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
        return args[: len(required)]

    def value(self, call: Call, arg_name: str, value: Any) -> Any:
        if arg_name in DATA_POINTERS and is_null(value):
            return None
        if isinstance(value, Pointer):
            if value == 0:
                return None
            if call.name.startswith(RESULT_CALLS):
                return value          # an output buffer: dropped with the results
            self.fail(call, f"argument {arg_name} points into memory apitrace did not record "
                            f"({value:#x}): buffer objects and unrecorded pointers cannot be replayed")
        if isinstance(value, list):
            return [self.value(call, arg_name, v) for v in value]
        if isinstance(value, dict):
            self.fail(call, f"argument {arg_name} is a structure, which no OpenGL 1.x call takes")
        return value

    def array_pointer(self, call: Call, name: str, values: list) -> tuple:
        size_at, fixed, type_at = ARRAY_POINTERS[name]
        pointer = values[-1]
        if is_null(pointer):
            return tuple(values[:-1]) + (None,)
        if not isinstance(pointer, bytes):
            self.fail(call, "the array's memory was not recorded (a buffer object's offset or a pointer "
                            "apitrace did not follow): only client arrays recorded as blobs replay")
        size = values[size_at] if size_at is not None else fixed
        gl_type = values[type_at] if type_at is not None else 0x1401
        stride = values[-2]
        dtype = np.dtype(GL_DTYPES.get(gl_type, np.uint8))
        if gl_type not in GL_DTYPES or not (1 <= (4 if size == GL_BGRA else size) <= 4) or stride < 0:
            return tuple(values[:-1]) + (pointer,)  # invalid: the engines raise the GL error
        components = 4 if size == GL_BGRA else size
        element = components * dtype.itemsize
        step = stride or element
        count = (len(pointer) - element) // step + 1 if len(pointer) >= element else 0
        raw = np.frombuffer(pointer, dtype=np.uint8)
        rows = [raw[i * step: i * step + element] for i in range(count)]
        packed = (np.concatenate(rows) if rows else np.zeros(0, np.uint8)).view(dtype).reshape(count, components)
        if name == "glEdgeFlagPointer":
            return (0, packed.reshape(-1).copy())
        return tuple(values[:-2]) + (0, packed.copy())

    def indexed_draw(self, call: Call, name: str, values: list) -> tuple:
        type_at, indices_at = INDEXED_DRAWS[name]
        indices = values[indices_at]
        if is_null(indices):
            return tuple(values[:indices_at]) + (None,)
        if isinstance(indices, Pointer):
            self.fail(call, "the indices were not recorded (an element buffer's offset): cannot replay")
        if isinstance(indices, bytes) and values[type_at] in (0x1401, 0x1403, 0x1405):
            indices = np.frombuffer(indices, dtype=GL_DTYPES[values[type_at]]).copy()
        return tuple(values[:indices_at]) + (indices,)

    def call_lists(self, call: Call, values: list) -> tuple:
        n, gl_type, lists = values
        if isinstance(lists, bytes) and gl_type in GL_DTYPES:
            names = np.frombuffer(lists, dtype=GL_DTYPES[gl_type])[:max(n, 0)]
            return (names.astype(np.uint32) if names.dtype.kind != "f" else names.astype(np.int64).astype(np.uint32),)
        if isinstance(lists, bytes) and gl_type in LIST_BYTES:
            width = LIST_BYTES[gl_type]
            groups = np.frombuffer(lists, dtype=np.uint8)[: max(n, 0) * width].reshape(-1, width).astype(np.uint32)
            names = np.zeros(len(groups), np.uint32)
            for column in range(width):
                names = names * 256 + groups[:, column]
            return (names,)
        return (n, gl_type, self.value(call, "lists", lists))

    def finish(self, frames: tuple[int, int] | None) -> Imported:
        if self.size is None:
            raise ApitraceError(f"{self.path}: no context was made current (no window size recorded): "
                                "nothing to replay")
        width, height = self.size
        if not (0 < width <= 4096 and 0 < height <= 4096):
            raise ApitraceError(f"{self.path}: window size {width}x{height} out of range 1..4096")
        starts = [s for s in self.frame_starts if s < len(self.calls)] or [0]
        ends = starts[1:] + [len(self.calls)]
        if frames is None:
            first, last = len(starts) - 1, len(starts) - 1
            keep_from, keep_to = starts[-1], len(self.calls)
        else:
            first, last = frames
            if last >= len(starts):
                raise ApitraceError(f"{self.path}: --frames {first}-{last}: the trace has {len(starts)} "
                                    f"frame(s), 0-{len(starts) - 1}")
            keep_from, keep_to = starts[first], ends[last]
        framebuffer = self.framebuffer if self.configured else dict(DEFAULT_FRAMEBUFFER)
        kept = [s for s in starts if s < keep_to]
        origin = {"apitrace": str(self.path), "frames": kept, "timed_frames": [first, last],
                  "double_buffer": self.double_buffer, "dropped": dict(sorted(self.dropped.items()))}
        trace = Trace(self.path.stem, "apitrace", width, height, calls=self.calls[:keep_to],
                      framebuffer=framebuffer, frame_from=keep_from, origin=origin)
        return Imported(trace, kept, dict(self.dropped), self.double_buffer)


def import_trace(path: str | Path, frames: tuple[int, int] | None = None) -> Imported:
    """The apitrace file at `path` as a project trace (see the module's description)."""
    path = Path(path)
    converter = _Converter(path)
    for call in read_calls(path):
        converter.add(call)
    return converter.finish(frames)
