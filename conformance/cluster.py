"""The matrix's renders on a Dask distributed cluster instead of the local worker pool.

    with ClusterPool("tcp://scheduler:8786", ["softrender", "llvmpipe", "softpipe"]) as pool:
        answer = pool.render("llvmpipe", "out/traces/fog.jsonl", "out/raw/fog.llvmpipe.npz")

ClusterPool answers render() exactly as conformance.pool.EnginePool does, so run_matrix drives
either. Each render is one task, a work unit of one trace on one engine: the trace's text travels
with the task (the cluster's machines need not share a file system), the Dask worker replays it in
an EnginePool of its own (worker processes, so a Mesa crash or hang costs that unit and its engine
worker, never the Dask worker), and the colour and depth come back to be saved where the local
pool would have saved them. Every machine of the cluster needs the project installed (`pip install
-e '.[conformance,cluster]'`) with the same Mesa libraries.
"""
from __future__ import annotations

import os
import shutil
import tempfile
import threading
from pathlib import Path

import numpy as np

# Renders in flight per engine: the cluster queues what its workers cannot take yet.
JOBS_PER_ENGINE = 32
CONNECT_TIMEOUT_S = 30.0       # seconds to reach the scheduler

_worker_pools: dict = {}
_worker_pools_lock = threading.Lock()


def _pool_for(engine: str, timeout_s: float):
    """The EnginePool of this Dask worker process for `engine` (one per engine, started once)."""
    from .pool import EnginePool
    with _worker_pools_lock:
        pool = _worker_pools.get(engine)
        if pool is None:
            pool = _worker_pools[engine] = EnginePool([engine], timeout_s=timeout_s).start()
        return pool


def render_unit(engine: str, trace_name: str, trace_data: bytes, repeat: int, timeout_s: float,
                profile: bool = False) -> dict:
    """One work unit, run on a Dask worker: the pool's answer with its colour and depth arrays, or
    ok:false with the pool's failure kind. `trace_data`: the trace file's bytes (plain or gzip)."""
    folder = tempfile.mkdtemp(prefix="conformance-unit-")
    try:
        trace = Path(folder) / trace_name
        trace.write_bytes(trace_data)
        answer = _pool_for(engine, timeout_s).render(engine, trace, Path(folder) / "out.npz", repeat, timeout_s,
                                                     profile=profile)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    answer.pop("out", None)
    answer.setdefault("info", {})["cluster_worker"] = f"{os.uname().nodename}:{os.getpid()}"
    return answer


class ClusterPool:
    """render() through a Dask scheduler at `address`; safe to call from many threads."""

    def __init__(self, address: str, engines, timeout_s: float = 300.0, connect_timeout_s: float | None = None):
        try:
            from distributed import Client
        except ImportError:
            raise RuntimeError("--cluster needs Dask: pip install -e '.[cluster]'") from None
        self.engines = list(dict.fromkeys(engines))
        self.timeout_s = timeout_s
        self.jobs_per_engine = JOBS_PER_ENGINE
        self.address = address
        self._client = Client(address, timeout=connect_timeout_s or CONNECT_TIMEOUT_S, set_as_default=False)

    def worker_count(self, engine: str) -> int:
        """How many renders of `engine` the run may have in flight at once."""
        return self.jobs_per_engine

    def __enter__(self) -> "ClusterPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self._client.close()

    def workers(self) -> int:
        return len(self._client.scheduler_info().get("workers", {}))

    def render(self, engine: str, trace_path, out_npz, repeat: int = 0, timeout_s: float | None = None,
               checkpoints=None, options: dict | None = None, profile: bool = False) -> dict:
        """As EnginePool.render: the answer with `color` and `depth`, both saved to `out_npz`
        (checkpoints and options are the local pool's alone: refused here)."""
        if checkpoints or options:
            raise ValueError("a cluster render takes no checkpoints or engine options")
        if engine not in self.engines:
            raise ValueError(f"engine {engine!r} is not in this pool ({', '.join(self.engines)})")
        trace_path, out_npz = os.path.abspath(trace_path), os.path.abspath(out_npz)
        timeout = self.timeout_s if timeout_s is None else timeout_s
        try:
            data = Path(trace_path).read_bytes()
        except OSError as exc:
            return {"ok": False, "engine": engine, "trace": trace_path, "failure": "exception",
                    "error": f"{trace_path}: cannot read trace: {exc}"}
        future = self._client.submit(render_unit, engine, Path(trace_path).name, data, int(repeat), timeout,
                                     bool(profile), pure=False)
        try:
            answer = future.result()
        except Exception as exc:            # the Dask worker itself died or the cluster went away
            return {"ok": False, "engine": engine, "trace": trace_path, "failure": "cluster",
                    "error": f"{engine} on the cluster at {self.address} failed: {type(exc).__name__}: {exc}"}
        answer["engine"], answer["trace"] = engine, trace_path
        if answer.get("ok"):
            np.savez(out_npz, color=answer["color"], depth=answer["depth"])
            answer["out"] = out_npz
        return answer
