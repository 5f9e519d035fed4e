"""Traces: a scene's GL calls written down once, replayed into any engine.

A trace is a JSON-lines file a person can read, plain (.jsonl) or gzip-compressed (.jsonl.gz, as
the matrix writes them: `zcat` reads them); every reader takes both forms:

    {"format": "softrender-trace", "version": 1, "scene": "...", "feature": "...", "width": 64, "height": 64,
     "framebuffer": {"alpha": 8, "depth": 24, "stencil": 8, "accum": 0}}
    {"call": "glClearColor", "args": [0.0, 0.0, 0.0, 1.0]}
    {"call": "glVertexPointer", "args": [3, 5126, 0, {"ndarray": {"dtype": "float32", "shape": [3, 3], "data": [...]}}]}

Arguments are JSON numbers, strings, lists, or one of five tagged objects:
``{"ndarray": {dtype, shape, data}}`` for numpy arrays, ``{"bytes": base64}`` for byte strings,
``{"float": "nan" | "inf" | "-inf"}`` for the floats JSON cannot spell, ``{"handle": k}`` for the
object the k-th object-making call of the trace returned (gluNewQuadric, gluNewTess,
gluNewNurbsRenderer: OBJECT_MAKERS) and ``{"callback": name}`` for a function handed to a
callback-taking call (gluTessCallback...): a GL/GLU/GLUT function of the replaying engine by its
name, or a callback registered in conformance/callbacks.py.

The header's "framebuffer" gives the bits of the buffers every engine's context gets (absent: the
default, conformance.scenes.DEFAULT_FRAMEBUFFER).

Recording runs the scene against a namespace that writes each call down and executes nothing, so a
scene must not depend on what a call returns. Queries (glGet*, glGetError, glIsEnabled, ...) are
recorded like any call; on replay their results are collected as the trace's *outputs*, which is how
error sequences and state queries are compared between engines.
"""
from __future__ import annotations

import base64
import gzip
import io
import json
import math
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .scenes import DEFAULT_FRAMEBUFFER, framebuffer_config

FORMAT = "softrender-trace"
VERSION = 1


# Calls that return an object later calls take (a handle in the trace).
OBJECT_MAKERS = frozenset({"gluNewQuadric", "gluNewTess", "gluNewNurbsRenderer"})


@dataclass(frozen=True)
class Handle:
    """The object returned by the trace's k-th OBJECT_MAKERS call (counted from 0)."""
    index: int


@dataclass(frozen=True)
class CallbackRef:
    """A callback by name: an engine function (glVertex3dv) or one of conformance/callbacks.py."""
    name: str


class TraceError(ValueError):
    """A trace file that cannot be read: the message names the file and the problem."""


@dataclass
class Trace:
    scene: str
    feature: str
    width: int
    height: int
    calls: list[tuple[str, tuple]] = field(default_factory=list)
    framebuffer: dict = field(default_factory=lambda: dict(DEFAULT_FRAMEBUFFER))
    # The calls before this index set up what every frame uses (a display list compiled once):
    # the first replay runs them, timed frames (engines.render) start after them.
    frame_from: int = 0
    # Where the calls came from, when not from a scene (an imported apitrace file: its frames,
    # the calls the import dropped); written to the header as it is.
    origin: dict = field(default_factory=dict)

    def save(self, path: str | Path) -> None:
        header = {"format": FORMAT, "version": VERSION, "scene": self.scene,
                  "feature": self.feature, "width": self.width, "height": self.height,
                  "framebuffer": self.framebuffer, "frame_from": self.frame_from}
        if self.origin:
            header["origin"] = self.origin
        # written call by call (a long trace never sits in memory as text); gzip with mtime 0:
        # the same trace gives the same bytes
        raw = (gzip.GzipFile(path, "wb", compresslevel=9, mtime=0) if str(path).endswith(".gz")
               else open(path, "wb"))
        with io.TextIOWrapper(raw, encoding="utf-8") as f:
            f.write(json.dumps(header) + "\n")
            for name, args in self.calls:
                f.write(json.dumps({"call": name, "args": [encode_arg(a) for a in args]},
                                   allow_nan=False) + "\n")


# ---------------------------------------------------------------------------------------------
# argument encoding

def encode_arg(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        if value.dtype == np.float32:
            data = _float32_values(value.reshape(-1))
        else:
            data = [encode_arg(float(v)) if value.dtype.kind == "f" else v.item()
                    for v in value.reshape(-1)]
        # a non-native byte order (">u2" data for GL_UNPACK_SWAP_BYTES) keeps its order: dtype.str
        dtype = value.dtype.name if value.dtype.isnative else value.dtype.str
        return {"ndarray": {"dtype": dtype, "shape": list(value.shape), "data": data}}
    if isinstance(value, np.generic):
        return encode_arg(value.item())
    if isinstance(value, (bytes, bytearray, memoryview)):
        return {"bytes": base64.b64encode(bytes(value)).decode("ascii")}
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return int(value)  # GL constants may be int subclasses
    if isinstance(value, float):
        if math.isnan(value):
            return {"float": "nan"}
        if math.isinf(value):
            return {"float": "inf" if value > 0 else "-inf"}
        return value
    if isinstance(value, (list, tuple)):
        return [encode_arg(v) for v in value]
    if isinstance(value, Handle):
        return {"handle": value.index}
    if isinstance(value, CallbackRef):
        return {"callback": value.name}
    callback_name = getattr(value, "trace_callback", None)
    if callback_name is not None:       # a recording namespace's function handed over as a callback
        return {"callback": callback_name}
    raise TypeError(f"cannot record an argument of type {type(value).__name__}")


def _float32_values(flat: np.ndarray) -> list:
    """float32 values as the shortest decimals that read back as the same float32 (half the text
    of their float64 digits), checked: a value that would not reads back keeps its float64 form."""
    data = [float(text) for text in flat.astype(str)]
    back = np.array(data, dtype=np.float32)
    differs = (back.view(np.uint32) != flat.view(np.uint32)) & ~(np.isnan(back) & np.isnan(flat))
    for i in np.flatnonzero(differs):
        data[i] = float(flat[i])
    if not np.isfinite(flat).all():
        data = [encode_arg(v) for v in data]
    return data


def decode_arg(value: Any) -> Any:
    if isinstance(value, list):
        return [decode_arg(v) for v in value]
    if isinstance(value, dict):
        if "ndarray" in value:
            spec = value["ndarray"]
            data = [decode_arg(v) for v in spec["data"]]
            return np.array(data, dtype=np.dtype(spec["dtype"])).reshape(spec["shape"])
        if "bytes" in value:
            return base64.b64decode(value["bytes"])
        if "float" in value:
            return float(value["float"])
        if "handle" in value:
            return Handle(int(value["handle"]))
        if "callback" in value:
            if not isinstance(value["callback"], str) or not value["callback"].isidentifier():
                raise ValueError(f"callback name {value['callback']!r} is not an identifier")
            return CallbackRef(value["callback"])
        raise ValueError(f"unknown tagged argument {sorted(value)}")
    return value


GZIP_MAGIC = b"\x1f\x8b"


DAMAGED_GZIP = (EOFError, gzip.BadGzipFile, zlib.error)


def open_text(path: Path):
    """The file as a text stream, gunzipped when it is gzip data (by its first bytes, whatever its
    name); read line by line, a long trace never sits in memory whole."""
    with open(path, "rb") as f:
        magic = f.read(2)
    if magic == GZIP_MAGIC:
        return gzip.open(path, "rt", encoding="utf-8")
    return open(path, encoding="utf-8")


def load(path: str | Path) -> Trace:
    """Read a trace file; a damaged file raises TraceError naming the file, line and problem."""
    trace = open_streamed(path)
    trace.calls = list(trace.calls)
    return trace


class StreamedCalls:
    """A trace file's calls, read from the file again each time they are iterated: a trace too
    long to hold (a million calls) replays in the memory of one call. A damaged line raises
    TraceError when the iteration reaches it."""

    def __init__(self, path: Path):
        self.path = path

    def __iter__(self):
        path = self.path
        try:
            with open_text(path) as f:
                f.readline()                                # the header
                index = 0
                for number, line in enumerate(f, start=2):
                    if line.strip():
                        yield _call_record(path, number, line, index)
                        index += 1
        except (OSError, UnicodeDecodeError) as exc:
            raise TraceError(f"{path}: cannot read trace: {exc}") from None
        except DAMAGED_GZIP as exc:
            raise TraceError(f"{path}: cannot read trace: damaged gzip data: "
                             f"{exc or type(exc).__name__}") from None


def open_streamed(path: str | Path) -> Trace:
    """The trace with its header read and its calls a StreamedCalls of the file."""
    path = Path(path)
    try:
        with open_text(path) as f:
            first = f.readline().rstrip("\n")
    except (OSError, UnicodeDecodeError) as exc:
        raise TraceError(f"{path}: cannot read trace: {exc}") from None
    except DAMAGED_GZIP as exc:
        raise TraceError(f"{path}: cannot read trace: damaged gzip data: {exc or type(exc).__name__}") from None
    if not first:
        raise TraceError(f"{path}: empty file, expected a {FORMAT} header line")
    try:
        header = json.loads(first)
    except json.JSONDecodeError as exc:
        raise TraceError(f"{path}:1: header is not JSON: {exc.msg}") from None
    if not isinstance(header, dict) or header.get("format") != FORMAT:
        raise TraceError(f"{path}:1: not a {FORMAT} file (header {first[:80]!r})")
    if header.get("version") != VERSION:
        raise TraceError(f"{path}:1: unsupported trace version {header.get('version')!r}")
    try:
        width, height = int(header["width"]), int(header["height"])
    except (KeyError, TypeError, ValueError):
        raise TraceError(f"{path}:1: header needs integer width and height") from None
    if not (0 < width <= 4096 and 0 < height <= 4096):
        raise TraceError(f"{path}:1: framebuffer size {width}x{height} out of range 1..4096")
    try:
        framebuffer = framebuffer_config(header.get("framebuffer"))
    except (TypeError, ValueError) as exc:
        raise TraceError(f"{path}:1: bad framebuffer {header.get('framebuffer')!r}: {exc}") from None
    frame_from = header.get("frame_from", 0)
    if not isinstance(frame_from, int) or isinstance(frame_from, bool) or frame_from < 0:
        raise TraceError(f"{path}:1: frame_from {frame_from!r} is not a call count")
    return Trace(str(header.get("scene", path.stem)), str(header.get("feature", "")), width, height,
                 calls=StreamedCalls(path), framebuffer=framebuffer, frame_from=frame_from,
                 origin=dict(header.get("origin") or {}))


def _call_record(path: Path, number: int, line: str, index: int) -> tuple[str, tuple]:
    """One call line as (name, args); a damaged one raises TraceError naming the line and call."""
    try:
        record = json.loads(line)
    except json.JSONDecodeError as exc:
        raise TraceError(f"{path}:{number}: not JSON: {exc.msg} (call {index}; a truncated file?)") from None
    if not isinstance(record, dict) or "call" not in record:
        raise TraceError(f'{path}:{number}: not a call record {{"call": NAME, "args": [...]}} '
                         f"(call {index}): {line[:60]!r}")
    name, args = record["call"], record.get("args", [])
    if not isinstance(name, str) or not name.isidentifier():
        raise TraceError(f"{path}:{number}: call name {name!r} is not an identifier (call {index})")
    if not isinstance(args, list):
        raise TraceError(f"{path}:{number}: args of {name} must be a list, not {type(args).__name__} "
                         f"(call {index})")
    try:
        return name, tuple(decode_arg(a) for a in args)
    except (KeyError, TypeError, ValueError) as exc:
        raise TraceError(f"{path}:{number}: bad argument to {name}: {exc} (call {index})") from None


def scene_from_file(path: str | Path) -> "Scene":
    """A trace file as a matrix scene (`run --trace`): the default rule, its own size and
    framebuffer; a damaged file raises TraceError."""
    from .scenes import Scene

    trace = load(path)
    return Scene(trace.scene, trace.feature or "trace", lambda gl, glu, glut: None, trace.width,
                 trace.height, framebuffer=trace.framebuffer, trace_file=str(path),
                 description=f"calls of {path}")


# ---------------------------------------------------------------------------------------------
# recording

class _RecordingNamespace:
    """Stands in for a GL/GLU/GLUT module: constants come from `constants`, calls are written down."""

    def __init__(self, trace: Trace, constants: Any):
        self._trace = trace
        self._constants = constants

    def __getattr__(self, name: str) -> Any:
        if name[:1].isupper() or name.startswith("GL"):
            return getattr(self._constants, name)
        calls = self._trace.calls

        def record(*args):
            calls.append((name, args))
            if name in OBJECT_MAKERS:
                return Handle(sum(1 for call, _ in calls if call in OBJECT_MAKERS) - 1)

        record.__name__ = name
        record.trace_callback = name    # handed to a callback-taking call, it is recorded by name
        return record


def record(scene_func: Callable, scene: str, feature: str, width: int, height: int,
           framebuffer: dict | None = None) -> Trace:
    """Run `scene_func(gl, glu, glut)` against recording namespaces and return its trace."""
    from softrender import GL, GLU, GLUT

    trace = Trace(scene, feature, width, height, framebuffer=framebuffer_config(framebuffer))
    scene_func(_RecordingNamespace(trace, GL), _RecordingNamespace(trace, GLU),
               _RecordingNamespace(trace, GLUT))
    # Round-trip through the file encoding so every engine replays exactly what a file would hold.
    trace.calls = [(name, tuple(decode_arg(encode_arg(a)) for a in args)) for name, args in trace.calls]
    return trace


# ---------------------------------------------------------------------------------------------
# replay

def _namespace_for(name: str, gl: Any, glu: Any, glut: Any) -> Any:
    return glut if name.startswith("glut") else glu if name.startswith("glu") else gl


def bind(trace: Trace, gl: Any, glu: Any, glut: Any = None) -> list[tuple[int, str, Callable | None, tuple]]:
    """Resolve each call to a function of the engine's namespaces (None where it has none).

    Objects (Handle) are this replay's own: a maker call's result is kept, and the calls that take
    it get it when they run. Callbacks (CallbackRef) become the engine's function of that name or
    the registered callback made for this engine."""
    return list(bind_each(trace.calls, gl, glu, glut))


def bind_each(calls, gl: Any, glu: Any, glut: Any = None):
    """bind() one call at a time, for calls streamed from a file (StreamedCalls)."""
    from . import callbacks

    made: dict[int, Any] = {}            # the objects of the latest replay, by maker position
    makers = 0
    for index, (name, args) in enumerate(calls):
        func = getattr(_namespace_for(name, gl, glu, glut), name, None)
        args = tuple(callbacks.resolve(a.name, gl, glu, glut) if isinstance(a, CallbackRef) else a
                     for a in args)
        if name in OBJECT_MAKERS:
            if func:
                func = _keeping_result(func, made, makers)
            makers += 1
        if func and any(isinstance(a, Handle) for a in args):
            func = _with_objects(func, made)
        yield index, name, func, args


def _keeping_result(func: Callable, made: dict, position: int) -> Callable:
    """A maker that keeps its result as object `position`: a replay of the same bound calls
    (the timed frames) replaces its objects, so later calls never reach a deleted one."""
    def make(*args):
        made[position] = func(*args)
    return make


def _with_objects(func: Callable, made: dict) -> Callable:
    def call(*args):
        return func(*(made[a.index] if isinstance(a, Handle) else a for a in args))
    return call


def to_jsonable(value: Any) -> Any:
    """Normalise a query result so that two engines' answers compare with ==."""
    if isinstance(value, np.ndarray):
        return [to_jsonable(v) for v in value.tolist()] if value.ndim else to_jsonable(value.item())
    if isinstance(value, np.generic):
        return to_jsonable(value.item())
    if isinstance(value, (bytes, bytearray)):
        return list(bytes(value))
    if isinstance(value, (list, tuple)):
        return [to_jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (int, float, str)) or value is None:
        return value if not isinstance(value, int) else int(value)
    if all(hasattr(value, a) for a in ("near", "far", "names")):
        # a selection record (PyOpenGL's GLSelectRecord, softrender's SelectRecord): the depths
        # as the 32-bit values GL stored, which near and far are divided from
        return {"names": to_jsonable(list(value.names)), "near": round(float(value.near) * 4294967295),
                "far": round(float(value.far) * 4294967295)}
    if all(hasattr(value, a) for a in ("vertex", "color", "texture")):     # a feedback vertex
        return {"vertex": to_jsonable(value.vertex), "color": to_jsonable(value.color),
                "texture": to_jsonable(value.texture)}
    return repr(value)


# Calls whose results are compared between engines. Other calls' return values (PyOpenGL returns
# the array given to glVertexPointer, for example) are not outputs.
QUERY_PREFIXES = ("glGet", "glIs", "glAreTexturesResident", "glRenderMode", "glGen", "glReadPixels",
                  "glCheck", "gluGet", "gluProject", "gluUnProject", "gluErrorString", "gluCheckExtension",
                  "gluBuild", "gluScaleImage", "glutGet", "glutDeviceGet", "glutLayerGet",
                  "glutExtensionSupported", "glutBitmapWidth", "glutBitmapLength",
                  "glutBitmapHeight", "glutStrokeWidth", "glutStrokeLength", "glutStrokeHeight")


def is_query(name: str) -> bool:
    return name.startswith(QUERY_PREFIXES)


def run_bound(bound) -> list[dict]:
    """Execute bound calls; each query's result and every exception becomes an output record."""
    outputs = []
    for index, name, func, args in bound:
        if func is None:
            outputs.append({"index": index, "call": name, "raised": "missing"})
            continue
        try:
            result = func(*args)
        except Exception as exc:  # an engine's exception is a result to compare, not a crash
            outputs.append({"index": index, "call": name, "raised": type(exc).__name__,
                            "message": str(exc)[:200]})
            continue
        if result is not None and is_query(name):
            outputs.append({"index": index, "call": name, "value": to_jsonable(result)})
    return outputs


def run_timed(bound) -> None:
    """Execute bound calls for timing: no outputs kept, exceptions ignored (the untimed replay
    already recorded them)."""
    for _, _, func, args in bound:
        if func is not None:
            try:
                func(*args)
            except Exception:
                pass


def compile_program(bound):
    """The trace as one straight-line Python function, the program a person would have written
    (`glVertex3f(0.5, 1.0, 0.0)` line after line), so that timing measures the engine's calls and
    not a replay loop's. Numbers are written as literals (repr round-trips floats exactly); other
    arguments (arrays) are passed in. Returns None when a call has no function in this engine
    (none, or a false stand-in such as softrender's for a call not built yet)."""
    lines = ["def program():"]
    namespace = {}
    for n, (_, name, func, args) in enumerate(bound):
        if not func:
            return None
        namespace[f"f{n}"] = func
        parts = []
        for k, arg in enumerate(args):
            if type(arg) in (int, float, bool) and (type(arg) is not float or math.isfinite(arg)):
                parts.append(repr(arg))
            else:
                namespace[f"a{n}_{k}"] = arg
                parts.append(f"a{n}_{k}")
        lines.append(f"    f{n}({', '.join(parts)})")
    if len(lines) == 1:
        lines.append("    pass")
    exec(compile("\n".join(lines), "<trace program>", "exec"), namespace)
    return namespace["program"]
