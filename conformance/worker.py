"""A long-lived process that replays traces into one engine.

    python -m conformance.worker ENGINE        (softrender, llvmpipe, softpipe, llvmpipe-egl, softpipe-egl)

Mesa's Gallium driver and PyOpenGL's platform are fixed per process, and a driver bug may take the
process down, so each engine lives in workers of its own (conformance/pool.py runs them).

Protocol, one JSON object per line:
  on start the worker writes  {"ready": true, "engine": ..., "pid": ...}
                           or {"ready": false, "error": "..."} and exits;
  request  (stdin)   {"trace": "path.jsonl", "out": "path.npz", "repeat": 0, "checkpoints": [k, ...],
                      "options": {...}, "profile": false}
                      (checkpoints, options: softrender's Context settings, profile: all optional)
  answer   (stdout)  {"ok": true, "out": ..., "outputs": [...], "ms": [...], "info": {...},
                      "profile": {...} or null}
                  or {"ok": false, "error": "..."}
Each request replays the trace into a fresh context of the trace's size and framebuffer
configuration (engines.render) and saves
`color` (H, W, 4) uint8 and `depth` (H, W) uint32 into the npz; with "checkpoints" (optional: call
counts at which to read the framebuffer mid-replay, engines.snapshot) also `snap_color` (K, H, W, 4),
`snap_depth` (K, H, W) and `snap_stencil` (K, H, W) uint8. An exception becomes ok:false
and the worker waits for the next request. End of input ends the worker.

The protocol has the process's real stdout to itself: file descriptor 1 is pointed at stderr
before any engine loads, so whatever a driver or library prints cannot corrupt an answer.
"""
from __future__ import annotations

import json
import os
import sys
import traceback

ENGINES = ("softrender", "llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")
# Traces larger than this replay streamed from their file (CONFORMANCE_STREAM_FROM_BYTES sets it)
STREAM_FROM_BYTES = int(os.environ.get("CONFORMANCE_STREAM_FROM_BYTES", 16 << 20))


def _protocol_channel():
    """Keep the real stdout for answers; send everything else written to fd 1 to stderr."""
    channel = os.fdopen(os.dup(1), "w", buffering=1, encoding="utf-8")
    sys.stdout.flush()
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    return channel


def _send(channel, message: dict) -> None:
    channel.write(json.dumps(message, default=_jsonable) + "\n")
    channel.flush()


def _jsonable(value):
    """Last resort for values json cannot write (numpy scalars in engine info, for example)."""
    try:
        import numpy as np
        if isinstance(value, np.generic):
            return value.item()
        if isinstance(value, np.ndarray):
            return value.tolist()
    except ImportError:
        pass
    return repr(value)


def _error_text(exc: BaseException, limit: int = 6) -> str:
    lines = traceback.format_exception(type(exc), exc, exc.__traceback__)
    text = "".join(lines).rstrip().splitlines()
    return "\n".join(text[-limit:])


def _imported_pyopengl() -> bool:
    """Whether the real PyOpenGL is loaded in this process (softrender must never need it)."""
    module = sys.modules.get("OpenGL")
    path = getattr(module, "__file__", None) or ""
    return module is not None and "softrender" not in path and "OpenGL" in path


class Worker:
    def __init__(self, engine: str):
        if engine not in ENGINES:
            raise ValueError(f"unknown engine {engine!r}; choose from {', '.join(ENGINES)}")
        self.engine = engine
        if engine != "softrender":
            # Before anything imports OpenGL: chooses PyOpenGL's platform and the Gallium driver.
            from reference.mesa import configure
            driver, _, platform = engine.partition("-")
            configure(driver, platform or "osmesa")
        from conformance import engines, trace
        self.engines, self.trace = engines, trace

    def handle(self, request: dict) -> dict:
        import numpy as np
        if not isinstance(request, dict) or "trace" not in request or "out" not in request:
            return {"ok": False, "error": 'request needs "trace" and "out" (and optionally "repeat")'}
        trace_path, out = str(request["trace"]), str(request["out"])
        repeat = request.get("repeat", 0)
        if not isinstance(repeat, int) or isinstance(repeat, bool) or repeat < 0:
            return {"ok": False, "error": f"repeat must be a non-negative integer, not {repeat!r}"}
        options = request.get("options") or {}
        if not isinstance(options, dict):
            return {"ok": False, "error": f"options must be an object, not {options!r}"}
        profile = request.get("profile", False)
        if not isinstance(profile, bool):
            return {"ok": False, "error": f"profile must be true or false, not {profile!r}"}
        try:
            # a long trace is streamed from its file, so its length does not cost memory
            big = os.path.getsize(trace_path) > STREAM_FROM_BYTES if os.path.exists(trace_path) else False
            trace = (self.trace.open_streamed if big else self.trace.load)(trace_path)
        except self.trace.TraceError as exc:
            return {"ok": False, "error": str(exc)}
        checkpoints = request.get("checkpoints") or []
        if not isinstance(checkpoints, list) or not all(
                isinstance(k, int) and not isinstance(k, bool) and 0 <= k <= len(trace.calls) for k in checkpoints):
            return {"ok": False, "error": f"checkpoints must be call counts 0..{len(trace.calls)}"}
        engine = None
        try:
            engine = self.engines.open_engine(self.engine, trace.width, trace.height,
                                              trace.framebuffer, options)
            result = self.engines.render(engine, trace, repeat, checkpoints, profile)
        except Exception as exc:
            return {"ok": False, "error": f"{self.engine} failed replaying {trace_path}:\n"
                                          f"{_error_text(exc)}"}
        finally:
            if engine is not None:
                try:
                    engine.close()
                except Exception:
                    pass
        if self.engine == "softrender" and _imported_pyopengl():
            return {"ok": False, "error": "the softrender engine imported PyOpenGL while replaying "
                                          f"{trace_path}; softrender must stand alone"}
        try:
            snapshots = {}
            if result.snapshots:
                snapshots = {f"snap_{kind}": np.stack([s[i] for s in result.snapshots])
                             for i, kind in enumerate(("color", "depth", "stencil"))}
            np.savez(out, color=result.color, depth=result.depth, **snapshots)
        except OSError as exc:
            return {"ok": False, "error": f"cannot write {out}: {exc}"}
        return {"ok": True, "out": out, "outputs": result.outputs, "ms": result.ms,
                "info": result.info, "profile": result.profile}


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    channel = _protocol_channel()
    if len(argv) != 1:
        _send(channel, {"ready": False,
                        "error": f"usage: python -m conformance.worker ENGINE ({', '.join(ENGINES)})"})
        return 2
    try:
        worker = Worker(argv[0])
    except Exception as exc:
        _send(channel, {"ready": False, "error": f"{argv[0]} worker cannot start:\n{_error_text(exc)}"})
        return 1
    _send(channel, {"ready": True, "engine": worker.engine, "pid": os.getpid()})
    for line in sys.stdin:
        if not line.strip():
            continue
        try:
            request = json.loads(line)
        except json.JSONDecodeError as exc:
            _send(channel, {"ok": False, "error": f"request is not JSON: {exc.msg}: {line[:80]!r}"})
            continue
        try:
            answer = worker.handle(request)
        except Exception as exc:   # a bug here must not take the worker down
            answer = {"ok": False, "error": f"{worker.engine} worker error:\n{_error_text(exc)}"}
        _send(channel, answer)
    return 0


if __name__ == "__main__":
    sys.exit(main())
