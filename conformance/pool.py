"""Worker processes for every engine, kept alive between traces and replaced when they fail.

    with EnginePool(["softrender", "llvmpipe", "softpipe"]) as pool:
        answer = pool.render("llvmpipe", "out/traces/fog.jsonl", "out/fog-llvmpipe.npz", repeat=5)
        if answer["ok"]:
            color, depth = answer["color"], answer["depth"]

        futures = [pool.submit(engine, trace, out) for engine, trace, out in jobs]

A worker (conformance/worker.py) hosts one engine. A trace whose framebuffer OSMesa cannot give
(no alpha: OSMesa's RGB formats draw wrong on Mesa 22.3, see mesa_engine_for) goes to a worker of
the same driver on EGL, started when first needed; its answer keeps the engine name asked for.
 A request that crashes it (a driver segfault)
or runs past the timeout does not take the run down: the worker is killed, the request answers
{"ok": false, "error": "llvmpipe worker crashed (signal 11) while replaying ..."} and the next
request starts a fresh worker. `render` may be called from many threads at once: each worker
serves one request at a time, and requests for an engine wait for the next idle worker.
"""
from __future__ import annotations

import collections
import json
import os
import queue
import select
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent   # the directory holding conformance/ and reference/
ENGINES = ("softrender", "llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")


class WorkerFailure(Exception):
    """The worker process died, hung or broke the protocol; its message is the answer's error.

    `kind` says which, for callers that report a driver crash apart from other failures: "crash"
    (killed by a signal), "exit" (exited or closed its output), "timeout" (hung: killed),
    "start" (could not start) or "protocol" (wrote something that is not an answer).
    """

    def __init__(self, message: str, kind: str, signal_number: int | None = None):
        super().__init__(message)
        self.kind = kind
        self.signal_number = signal_number


def _signal_name(number: int) -> str:
    try:
        return f"signal {number}, {signal.Signals(number).name}"
    except ValueError:
        return f"signal {number}"


class _Worker:
    """One worker process and the pipe protocol to it. Not thread-safe: the pool hands a worker
    to one thread at a time."""

    def __init__(self, engine: str, startup_timeout_s: float, env: dict):
        self.engine = engine
        self.startup_timeout_s = startup_timeout_s
        self.env = env
        self.proc: subprocess.Popen | None = None
        self._buffer = b""
        self._stderr_tail: collections.deque[str] = collections.deque(maxlen=20)
        self._ready = False
        self.requests = 0

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    # -- process -------------------------------------------------------------------------------

    def start(self) -> None:
        self._buffer = b""
        self._ready = False
        self._stderr_tail = collections.deque(maxlen=20)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "conformance.worker", self.engine],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            env=self.env, cwd=str(ROOT), start_new_session=True)
        # Drain stderr continuously (a full pipe would block the worker) and keep its tail for
        # error messages.
        threading.Thread(target=self._drain_stderr, args=(self.proc, self._stderr_tail),
                         name=f"{self.engine}-stderr", daemon=True).start()

    @staticmethod
    def _drain_stderr(proc: subprocess.Popen, tail: collections.deque) -> None:
        for raw in iter(proc.stderr.readline, b""):
            line = raw.decode("utf-8", "replace").rstrip()
            if line:
                tail.append(line)
        proc.stderr.close()

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill(self) -> None:
        proc, self.proc = self.proc, None
        if proc is None:
            return
        if proc.poll() is None:
            proc.kill()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        for stream in (proc.stdin, proc.stdout):
            try:
                stream.close()
            except OSError:
                pass

    def stop(self, grace_s: float = 5.0) -> None:
        """End the worker politely (end of input), then by force."""
        proc = self.proc
        if proc is None:
            return
        try:
            proc.stdin.close()
            proc.wait(timeout=grace_s)
        except (OSError, subprocess.TimeoutExpired):
            pass
        self.kill()

    def stderr_tail(self, lines: int = 3) -> str:
        tail = list(self._stderr_tail)[-lines:]
        return " | ".join(tail)

    # -- protocol ------------------------------------------------------------------------------

    def _read_line(self, deadline: float) -> dict:
        fd = self.proc.stdout.fileno()
        while b"\n" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError
            readable, _, _ = select.select([fd], [], [], remaining)
            if not readable:
                continue
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                raise EOFError
            self._buffer += chunk
        line, _, self._buffer = self._buffer.partition(b"\n")
        try:
            message = json.loads(line)
        except json.JSONDecodeError:
            raise WorkerFailure(f"{self.engine} worker broke the protocol with {line[:120]!r}",
                                "protocol") from None
        if not isinstance(message, dict):
            raise WorkerFailure(f"{self.engine} worker broke the protocol with {line[:120]!r}", "protocol")
        return message

    def _death(self, doing: str) -> WorkerFailure:
        """Describe why the worker is gone (waiting briefly for its exit status), then reap it."""
        proc = self.proc
        try:
            code = proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            code = None
        kind, number = "exit", None
        if code is None:
            how = "closed its output"
        elif code < 0:
            how = f"crashed ({_signal_name(-code)})"
            kind, number = "crash", -code
        else:
            how = f"exited with status {code}"
        time.sleep(0.05)   # let the stderr thread catch the last words
        tail = self.stderr_tail()
        self.kill()
        return WorkerFailure(f"{self.engine} worker {how} while {doing}"
                             + (f"; its stderr ended: {tail}" if tail else ""), kind, number)

    def _ensure_started(self) -> None:
        if self.alive() and self._ready:
            return
        if self.proc is not None:
            self.kill()
        self.start()
        try:
            hello = self._read_line(time.monotonic() + self.startup_timeout_s)
        except TimeoutError:
            self.kill()
            raise WorkerFailure(f"{self.engine} worker did not start within "
                                f"{self.startup_timeout_s:g} s", "start") from None
        except EOFError:
            raise self._death("starting") from None
        if not hello.get("ready"):
            self.kill()
            raise WorkerFailure(hello.get("error") or f"{self.engine} worker refused to start", "start")
        self._ready = True

    def request(self, message: dict, timeout_s: float, doing: str) -> dict:
        self._ensure_started()
        self.requests += 1
        try:
            self.proc.stdin.write((json.dumps(message) + "\n").encode("utf-8"))
            self.proc.stdin.flush()
        except (BrokenPipeError, OSError):
            raise self._death(doing) from None
        try:
            return self._read_line(time.monotonic() + timeout_s)
        except TimeoutError:
            self.kill()
            raise WorkerFailure(f"{self.engine} worker timed out after {timeout_s:g} s while "
                                f"{doing}; killed it", "timeout") from None
        except EOFError:
            raise self._death(doing) from None
        except WorkerFailure:
            self.kill()
            raise


def mesa_engine_for(engine: str, framebuffer: dict) -> str:
    """The engine that renders a trace with `framebuffer` in `engine`'s place: an OSMesa engine's
    EGL twin for a context without alpha. OSMesa makes one only with OSMESA_RGB or OSMESA_BGR,
    and llvmpipe draws those wrong (measured: a flat quad comes out in stripes with red and blue
    swapped); EGL's XRGB8888 configs have no alpha and draw right."""
    if engine in ("llvmpipe", "softpipe") and not framebuffer.get("alpha", 8):
        return f"{engine}-egl"
    return engine


def _trace_framebuffer(trace_path: str) -> dict:
    """The framebuffer of a trace's header ({} when it has none or cannot be read: the worker
    reports a damaged trace itself). A plain or a gzip trace."""
    from .trace import DAMAGED_GZIP, open_text
    try:
        with open_text(trace_path) as f:
            header = json.loads(f.readline())
    except (OSError, ValueError, *DAMAGED_GZIP):
        return {}
    framebuffer = header.get("framebuffer") if isinstance(header, dict) else None
    return framebuffer if isinstance(framebuffer, dict) else {}


class EnginePool:
    """Worker processes for `engines`, `workers_per_engine` of each (an int, or a dict of engine
    name to count, 1 for an engine it leaves out), started on entry.

    render() blocks until an idle worker of that engine takes the request; it is safe to call
    from several threads. submit() does the same on the pool's own thread pool and returns a
    Future. Leaving the `with` block ends every worker.
    """

    def __init__(self, engines, timeout_s: float = 60, workers_per_engine: int | dict = 1,
                 startup_timeout_s: float = 60, env: dict | None = None):
        engines = list(dict.fromkeys(engines))
        for name in engines:
            if name not in ENGINES:
                raise ValueError(f"unknown engine {name!r}; choose from {', '.join(ENGINES)}")
        counts = workers_per_engine if isinstance(workers_per_engine, dict) else {
            name: workers_per_engine for name in engines}
        if any(n < 1 for n in counts.values()):
            raise ValueError("workers_per_engine must be at least 1")
        self.engines = engines
        self.timeout_s = timeout_s
        self._counts = counts
        worker_env = dict(os.environ if env is None else env)
        # The worker runs with -m from the project root whatever the caller's directory.
        path = worker_env.get("PYTHONPATH", "")
        worker_env["PYTHONPATH"] = str(ROOT) + (os.pathsep + path if path else "")
        worker_env.setdefault("PYTHONUNBUFFERED", "1")
        self._startup_timeout_s, self._worker_env = startup_timeout_s, worker_env
        self._workers: dict[str, list[_Worker]] = {}
        self._idle: dict[str, queue.Queue] = {}
        for name in engines:
            self._add_workers(name)
        self._executors: dict[str, ThreadPoolExecutor] = {}
        self._lock = threading.Lock()
        self._closed = False

    def _add_workers(self, name: str) -> queue.Queue:
        workers = [_Worker(name, self._startup_timeout_s, self._worker_env)
                   for _ in range(self.worker_count(name))]
        idle = queue.Queue()
        for worker in workers:
            idle.put(worker)
        self._workers[name], self._idle[name] = workers, idle
        return idle

    def _idle_workers(self, engine: str, trace_path: str) -> queue.Queue:
        """The idle queue of the worker engine that renders `trace_path` for `engine`."""
        substitute = mesa_engine_for(engine, _trace_framebuffer(trace_path))
        if substitute == engine:
            return self._idle[engine]
        with self._lock:
            return self._idle.get(substitute) or self._add_workers(substitute)

    # -- lifetime --------------------------------------------------------------------------------

    def start(self) -> "EnginePool":
        """Start every worker process now (they load their engines in parallel)."""
        for workers in self._workers.values():
            for worker in workers:
                if worker.proc is None:
                    worker.start()
        return self

    def close(self) -> None:
        with self._lock:
            if self._closed:
                return
            self._closed = True
            executors, self._executors = self._executors, {}
        for executor in executors.values():
            executor.shutdown(wait=True, cancel_futures=True)
        for workers in list(self._workers.values()):
            for worker in workers:
                worker.stop()

    def __enter__(self) -> "EnginePool":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()

    def worker_count(self, engine: str) -> int:
        """How many workers serve `engine` (requests for it run that many at once)."""
        return self._counts.get(engine, 1)

    def pids(self, engine: str) -> list[int | None]:
        """Process ids of the engine's workers (None for one not running)."""
        return [worker.pid for worker in self._workers[engine]]

    # -- requests --------------------------------------------------------------------------------

    def render(self, engine: str, trace_path, out_npz, repeat: int = 0,
               timeout_s: float | None = None, checkpoints=None, options: dict | None = None,
               profile: bool = False) -> dict:
        """Replay `trace_path` on `engine`, save colour and depth to `out_npz`, return the answer.

        The answer is the worker's (ok, out, outputs, ms, info, or ok:false with error) with
        `color` and `depth` arrays added when ok, and `engine` and `trace` always; with
        `checkpoints` (call counts) also `snapshots`, a (colour, depth, stencil) per checkpoint. A failed answer
        has `failure`: "exception" when the engine raised outside any call (the worker lives on),
        else the WorkerFailure kind ("crash", with `signal`; "timeout"; "exit"; "start";
        "protocol"). `options`: softrender's speed/accuracy settings for this render.
        """
        if self._closed:
            raise RuntimeError("EnginePool is closed")
        if engine not in self._idle:
            raise ValueError(f"engine {engine!r} is not in this pool ({', '.join(self.engines)})")
        trace_path, out_npz = os.path.abspath(trace_path), os.path.abspath(out_npz)
        timeout = self.timeout_s if timeout_s is None else timeout_s
        doing = f"replaying {trace_path}"
        request = {"trace": trace_path, "out": out_npz, "repeat": int(repeat), "profile": bool(profile)}
        if checkpoints:
            request["checkpoints"] = sorted(int(k) for k in checkpoints)
        if options:
            request["options"] = dict(options)
        idle = self._idle_workers(engine, trace_path)
        worker = idle.get()
        try:
            answer = worker.request(request, timeout, doing)
        except WorkerFailure as exc:
            answer = {"ok": False, "error": str(exc), "failure": exc.kind}
            if exc.signal_number is not None:
                answer["signal"] = exc.signal_number
        finally:
            idle.put(worker)
        answer["engine"] = engine
        answer["trace"] = trace_path
        if not answer.get("ok"):
            answer.setdefault("failure", "exception")
        if answer.get("ok"):
            try:
                with np.load(answer.get("out", out_npz)) as data:
                    answer["color"], answer["depth"] = data["color"], data["depth"]
                    if checkpoints:
                        answer["snapshots"] = list(zip(data["snap_color"], data["snap_depth"],
                                                       data["snap_stencil"]))
            except (OSError, KeyError, ValueError) as exc:
                answer = {"ok": False, "engine": engine, "trace": trace_path, "failure": "exception",
                          "error": f"{engine} worker answered ok but {out_npz} cannot be read: {exc}"}
        return answer

    def submit(self, engine: str, trace_path, out_npz, repeat: int = 0,
               timeout_s: float | None = None, checkpoints=None) -> Future:
        """render() on a thread of the engine's own thread pool (one thread per worker, so a
        queue of one engine's jobs never holds up another's); returns a Future."""
        if engine not in self._idle:
            raise ValueError(f"engine {engine!r} is not in this pool ({', '.join(self.engines)})")
        with self._lock:
            if self._closed:
                raise RuntimeError("EnginePool is closed")
            executor = self._executors.get(engine)
            if executor is None:
                executor = self._executors[engine] = ThreadPoolExecutor(
                    max_workers=self.worker_count(engine), thread_name_prefix=f"{engine}-job")
        return executor.submit(self.render, engine, trace_path, out_npz, repeat, timeout_s, checkpoints)
