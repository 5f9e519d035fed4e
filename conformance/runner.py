"""Running the conformance matrix: record each scene, replay it on every engine, compare.

The engines live in worker processes (conformance.pool.EnginePool: one per Mesa engine, so Mesa's
driver choice and PyOpenGL's platform stay inside their own process, and one per core for the
engine under test, see matrix_workers). Per engine, an executor with one thread per worker feeds
the workers the scenes, so all workers stay busy at once and no worker is ever asked for two
renders together. Comparison happens here, in the parent, as soon as the three
renders of a scene are in.
"""
from __future__ import annotations

import glob
import math
import os
import statistics
import tempfile
import threading
import traceback
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable

import numpy as np

from . import metrics
from .scenes import Scene
from .trace import Trace, record

TEST_ENGINE = "softrender"     # the engine under test
REFERENCE = "llvmpipe"         # the target
SECOND = "softpipe"            # a second real implementation: measures the spread, never the target

DEFAULT_TIMEOUT_S = 300.0


def test_engine_from_env() -> str:
    """The engine under test; CONFORMANCE_TEST_ENGINE=softpipe exercises the harness with Mesa alone."""
    return os.environ.get("CONFORMANCE_TEST_ENGINE", TEST_ENGINE)


@dataclass
class EngineRun:
    """One engine's replay of one trace, as the pool reported it."""
    engine: str
    ok: bool
    error: str | None = None
    outputs: list = field(default_factory=list)
    ms: list = field(default_factory=list)
    info: dict = field(default_factory=dict)
    color: np.ndarray | None = None
    depth: np.ndarray | None = None
    failure: str | None = None     # when not ok: the pool's kind ("crash", "timeout", "exception", ...)
    profile: dict | None = None    # softrender.frame_profile's figures of one frame, when asked for

    @property
    def median_ms(self) -> float | None:
        return float(statistics.median(self.ms)) if self.ms else None


@dataclass
class SceneResult:
    scene: Scene
    trace_path: Path | None
    test_engine: str = TEST_ENGINE
    reference: str = REFERENCE
    second: str = SECOND
    runs: dict[str, EngineRun] = field(default_factory=dict)
    comparison: metrics.Comparison | None = None    # test engine against the reference
    spread: metrics.Comparison | None = None        # second implementation against the reference
    outputs_match: bool | None = None
    render_mode: dict | None = None     # hit records and feedback values: metrics.render_mode_comparison
    clear_depth: float = 1.0
    passed: bool = False
    reasons: list[str] = field(default_factory=list)
    error: str | None = None                        # the scene could not be recorded
    # "mesa-crash" or "mesa-hang" when the reference's worker died or hung on this scene: nothing
    # could be compared, and the scene passes only if the engine under test ran it cleanly.
    reference_fault: str | None = None
    # the scene's twin (Scene.twin) drawn by the engine under test: its metrics against the
    # reference's picture of the scene and its timing (render_twins)
    twin: dict | None = None
    # where the engine under test and the reference part (conformance.bisect.bisect_failing: run --bisect)
    bisect: dict | None = None
    # engine -> its colour and depth arrays kept in the report (raw/<scene>.<engine>.npz), written
    # for failing scenes or on request (keep_raw_arrays)
    arrays: dict = field(default_factory=dict)

    @property
    def verdict(self) -> str:
        """pass, fail, or the reference's fault (mesa-crash, mesa-hang) for a scene that does not
        fail the matrix although it could not be compared."""
        if self.reference_fault and self.passed:
            return self.reference_fault
        return "pass" if self.passed else "fail"

    @property
    def name(self) -> str:
        return self.scene.name

    @property
    def feature(self) -> str:
        return self.scene.feature

    def metric(self, key: str) -> Any:
        return self.comparison.metrics.get(key) if self.comparison else None

    def severity(self) -> tuple:
        """Sort key, worst first: failures, then the largest fraction of differing pixels."""
        def neg(value):
            return -value if isinstance(value, (int, float)) and not math.isnan(value) else -math.inf
        return (self.passed, self.comparison is not None, neg(self.metric("frac_gt1")),
                neg(self.metric("max_diff")), self.name)


# ---------------------------------------------------------------------------------------------

def pool_engines(test_engine: str = TEST_ENGINE) -> list[str]:
    return list(dict.fromkeys([test_engine, REFERENCE, SECOND]))


def open_pool(engines: Iterable[str], timeout_s: float = DEFAULT_TIMEOUT_S, test_workers: int = 1,
              cluster: str | None = None):
    """The local worker pool: one worker per engine, and `test_workers` for the engine under test
    (the first of `engines`); or with `cluster` (a Dask scheduler's address) the cluster's."""
    if cluster:
        from .cluster import ClusterPool
        return ClusterPool(cluster, list(engines), timeout_s=timeout_s)
    from .pool import EnginePool
    engines = list(engines)
    return EnginePool(engines, timeout_s=timeout_s, workers_per_engine={engines[0]: test_workers})


def matrix_workers() -> int:
    """Workers for the engine under test in a matrix run: one per core (at most 4), or
    CONFORMANCE_WORKERS. softrender's first run on a machine is mostly numba compiling kernel
    variants, one core's work per worker, while the Mesa workers mostly wait; several softrender
    workers keep every core busy (each scene still runs whole in one worker)."""
    wanted = os.environ.get("CONFORMANCE_WORKERS")
    if wanted:
        return max(1, int(wanted))
    return max(1, min(4, len(os.sched_getaffinity(0))))


def spread_out(items: list, ways: int) -> list:
    """`items` reordered so that `ways` workers taking them in turn work on parts of the list
    far apart (neighbouring scenes share kernel variants: side by side, two workers would compile
    the same one at once)."""
    if ways <= 1:
        return list(items)
    step = -(-len(items) // ways)
    parts = [items[i:i + step] for i in range(0, len(items), step)]
    return [part[i] for i in range(step) for part in parts if i < len(part)]


def record_scene(scene: Scene) -> Trace:
    if scene.trace_file is not None:
        from .trace import load
        return load(scene.trace_file)
    return record(scene.func, scene.name, scene.feature, scene.width, scene.height, scene.framebuffer)


def render(pool, engine: str, trace_path: Path, out_npz: Path, repeat: int = 0,
           options: dict | None = None, profile: bool = False) -> EngineRun:
    """One pool render, with whatever went wrong turned into a failed EngineRun. `options`: the
    engine's speed/accuracy settings (softrender's; see conformance/sweep.py); `profile`: the
    engine's frame profile too (softrender; engines.render)."""
    try:
        reply = pool.render(engine, str(trace_path), str(out_npz), repeat, options=options, profile=profile)
    except Exception as exc:                       # the pool itself broke: report, don't crash the run
        return EngineRun(engine, False, f"{type(exc).__name__}: {exc}", failure="pool")
    return engine_run(engine, reply, out_npz)


def engine_run(engine: str, reply: dict, out_npz: Path | None = None) -> EngineRun:
    reply = reply or {}
    color, depth = reply.get("color"), reply.get("depth")
    if reply.get("ok") and (color is None or depth is None) and out_npz and Path(out_npz).exists():
        with np.load(out_npz) as data:
            color = data["color"] if color is None and "color" in data else color
            depth = data["depth"] if depth is None and "depth" in data else depth
    run = EngineRun(engine, bool(reply.get("ok")), reply.get("error"), list(reply.get("outputs") or []),
                    [float(t) for t in reply.get("ms") or []], dict(reply.get("info") or {}),
                    None if color is None else np.asarray(color, dtype=np.uint8),
                    None if depth is None else np.asarray(depth, dtype=np.uint32),
                    None if reply.get("ok") else reply.get("failure", "exception"), reply.get("profile"))
    if run.ok and run.color is None:
        run.ok, run.error = False, run.error or "the engine returned no colour buffer"
    if not run.ok and not run.error:
        run.error = "the engine failed without a message"
    return run


def evaluate(result: SceneResult, trace: Trace | None) -> SceneResult:
    """Fill in the comparisons and the verdict of a scene whose renders are all in."""
    scene = result.scene
    reasons = result.reasons
    if trace is not None:
        result.clear_depth = metrics.clear_depth_value(trace.calls)
    test, ref = result.runs.get(result.test_engine), result.runs.get(result.reference)
    second = result.runs.get(result.second)
    if result.error:
        reasons.append(result.error)
    if ref is not None and not ref.ok and ref.failure in REFERENCE_FAULTS and ref.engine in MESA_ENGINES:
        return _evaluate_reference_fault(result, test, ref)
    for run, role in ((test, "engine under test"), (ref, "reference")):
        if run is not None and not run.ok:
            reasons.append(f"{run.engine} ({role}) failed: {run.error}")
    if test is not None and ref is not None and test.ok and ref.ok:
        if test.color.shape != ref.color.shape:
            reasons.append(f"{test.engine} read back {test.color.shape}, {ref.engine} {ref.color.shape}")
        else:
            try:
                result.comparison = metrics.compare(test.color, ref.color, test.depth, ref.depth,
                                                    result.clear_depth)
            except Exception as exc:
                reasons.append(f"comparison failed: {type(exc).__name__}: {exc}")
            result.outputs_match = metrics.outputs_match(test.outputs, ref.outputs)
            if not result.outputs_match:
                rows = metrics.output_rows(test.outputs, ref.outputs)
                bad = sum(1 for r in rows if not r["match"])
                reasons.append(f"outputs differ from {ref.engine}: {bad} of {len(rows)} records")
            if result.comparison is not None:
                reasons.extend(metrics.check_rule(result.comparison.metrics, scene.rule,
                                                  scene.compare_depth))
            result.render_mode = metrics.render_mode_comparison(
                test.outputs, ref.outputs, second.outputs if second is not None and second.ok else None)
            if result.render_mode is not None and result.outputs_match and not result.render_mode["within"]:
                reasons.append(f"hit records or feedback values differ from {ref.engine}'s by "
                               f"{result.render_mode['diff']}, more than {result.second}'s spread "
                               f"{result.render_mode['spread']}")
    if second is not None and ref is not None and second.ok and ref.ok and second is not test:
        if second.color.shape == ref.color.shape:
            result.spread = metrics.compare(second.color, ref.color, second.depth, ref.depth,
                                            result.clear_depth)
    elif second is not None and second is test:
        result.spread = result.comparison
    result.passed = not reasons and result.comparison is not None
    if not result.passed and not reasons:
        reasons.append("no comparison could be made")
    return result


REFERENCE_FAULTS = {"crash": "mesa-crash", "timeout": "mesa-hang"}
MESA_ENGINES = ("llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")


def _evaluate_reference_fault(result: SceneResult, test: EngineRun | None, ref: EngineRun) -> SceneResult:
    """A scene whose Mesa worker crashed or hung: Mesa's bug, not the engine's, so it does not fail
    the matrix by itself. It fails when the engine under test failed too or raised any exception
    (with nothing to compare against, every exception counts as the engine's own)."""
    result.reference_fault = REFERENCE_FAULTS[ref.failure]
    if test is None:
        result.reasons.append(f"{result.test_engine} (engine under test) did not run")
    elif not test.ok:
        result.reasons.append(f"{test.engine} (engine under test) failed: {test.error}")
    else:
        for output in test.outputs:
            if "raised" in output:
                result.reasons.append(f"{test.engine} raised {output['raised']} at call {output.get('index')} "
                                      f"{output.get('call')}: {output.get('message', '')}")
    if result.reasons:
        result.reasons.append(f"{ref.engine} (reference): {result.reference_fault}: {ref.error}")
    result.passed = not result.reasons
    return result


# ---------------------------------------------------------------------------------------------

TRACE_SUFFIX = ".jsonl.gz"      # the matrix's traces, compressed (trace.load reads both forms)


def trace_file(name: str) -> str:
    """A trace's path inside a report directory."""
    return f"traces/{name}{TRACE_SUFFIX}"


def run_matrix(scenes: list[Scene], out_dir: str | Path, pool, test_engine: str = TEST_ENGINE,
               repeat: int = 1, progress: bool = True,
               on_result: Callable[[SceneResult], None] | None = None,
               keep_arrays: bool = False) -> list[SceneResult]:
    """Record every scene into out_dir/traces, render it on all engines, return results worst first.

    `repeat` timed replays follow the compared one on each engine (0: no timings), and then one
    profiled frame on the engine under test (EngineRun.profile). The workers'
    colour and depth arrays are kept in out_dir/raw only for the scenes that fail, or for every
    scene with `keep_arrays` (keep_raw_arrays).
    """
    out_dir = Path(out_dir)
    (out_dir / "traces").mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="conformance-arrays-") as scratch:
        return _run_matrix(scenes, out_dir, Path(scratch), pool, test_engine, repeat, progress,
                           on_result, keep_arrays)


def keep_raw_arrays(result: SceneResult, raw_dir: Path, keep_all: bool = False) -> dict[str, str]:
    """raw/<scene>.<engine>.npz (colour and depth, compressed) for a failing scene or `keep_all`;
    a passing scene's arrays from an earlier run into the same directory are removed."""
    for path in raw_dir.glob(f"{glob.escape(result.name)}.*.npz") if raw_dir.is_dir() else ():
        path.unlink()
    result.arrays = {}
    if result.passed and not keep_all:
        return result.arrays
    for engine, run in result.runs.items():
        if run.ok and run.color is not None:
            raw_dir.mkdir(parents=True, exist_ok=True)
            path = raw_dir / f"{result.name}.{engine}.npz"
            np.savez_compressed(path, color=run.color, depth=run.depth)
            result.arrays[engine] = f"{raw_dir.name}/{path.name}"
    return result.arrays


def _run_matrix(scenes, out_dir: Path, scratch: Path, pool, test_engine, repeat, progress,
                on_result, keep_arrays) -> list[SceneResult]:
    engines = pool_engines(test_engine)
    results: dict[str, SceneResult] = {}
    traces: dict[str, Trace | None] = {}
    for scene in scenes:
        result = SceneResult(scene, None, test_engine=test_engine)
        results[scene.name] = result
        try:
            trace = record_scene(scene)
            path = out_dir / trace_file(scene.name)
            trace.save(path)
            _remove_plain_trace(path)
            result.trace_path = path
            traces[scene.name] = trace
        except Exception as exc:
            where = traceback.extract_tb(exc.__traceback__)[-1]
            result.error = (f"recording failed: {type(exc).__name__}: {exc} "
                            f"({Path(where.filename).name}:{where.lineno})")
            traces[scene.name] = None

    to_render = [s for s in scenes if traces[s.name] is not None]
    total = len(to_render) * len(engines)
    bar = _progress(total, progress)
    lock = threading.Lock()
    pending = {s.name: len(engines) for s in to_render}
    done: list[str] = []

    def finished(scene_name: str, run: EngineRun) -> None:
        with lock:
            result = results[scene_name]
            result.runs[run.engine] = run
            pending[scene_name] -= 1
            ready = pending[scene_name] == 0
            bar.update(1)
        if ready:
            try:
                evaluate(result, traces[scene_name])
            except Exception as exc:                # a bug here must not hide the other scenes
                result.passed = False
                result.reasons.append(f"evaluation failed: {type(exc).__name__}: {exc}")
            keep_raw_arrays(result, out_dir / "raw", keep_arrays)
            with lock:
                done.append(scene_name)
                failed = sum(1 for n in done if not results[n].passed)
                bar.set_postfix_str(f"{len(done)} scenes, {failed} failed", refresh=False)
            if on_result:
                on_result(result)

    # As many renders of an engine at once as the pool has workers for it (a cluster: many).
    counts = {e: getattr(pool, "worker_count", lambda _: 1)(e) for e in engines}
    executors = {e: ThreadPoolExecutor(max_workers=counts[e], thread_name_prefix=f"render-{e}")
                 for e in engines}
    futures: list[Future] = []
    try:
        for engine in engines:
            for scene in spread_out(to_render, counts[engine]):
                path = results[scene.name].trace_path
                npz = scratch / f"{scene.name}.{engine}.npz"

                def job(scene_name=scene.name, engine=engine, path=path, npz=npz):
                    run = render(pool, engine, path, npz, repeat, profile=bool(repeat) and engine == test_engine)
                    npz.unlink(missing_ok=True)        # the arrays are in the run now
                    finished(scene_name, run)
                futures.append(executors[engine].submit(job))
        for future in futures:
            future.result()
    finally:
        for executor in executors.values():
            executor.shutdown(wait=True, cancel_futures=True)
        bar.close()
    for scene in scenes:
        if traces[scene.name] is None:
            evaluate(results[scene.name], None)
            keep_raw_arrays(results[scene.name], out_dir / "raw", keep_arrays)
    render_twins([r for r in results.values() if r.scene.twin is not None], out_dir, pool, repeat, scratch)
    return sorted(results.values(), key=SceneResult.severity)


def _remove_plain_trace(path: Path) -> None:
    """An uncompressed trace of the same scene left by an older run into the same directory."""
    plain = path.with_name(path.name[: -len(".gz")])
    if plain.name.endswith(".jsonl"):
        plain.unlink(missing_ok=True)


def render_twins(results: list[SceneResult], out_dir: Path, pool, repeat: int, scratch: Path) -> None:
    """Each scene's twin drawn by the engine under test and compared with the reference's picture
    of the scene itself (a Phong scene drawn Gouraud-shaded against the Phong reference)."""
    for result in results:
        ref = result.runs.get(result.reference)
        if ref is None or not ref.ok:
            continue
        scene = result.scene
        name = f"{scene.name}.twin"
        try:
            trace = record(scene.twin, name, scene.feature, scene.width, scene.height, scene.framebuffer)
            path = out_dir / trace_file(name)
            trace.save(path)
            _remove_plain_trace(path)
        except Exception as exc:
            result.twin = {"error": f"recording failed: {type(exc).__name__}: {exc}"}
            continue
        npz = scratch / f"{name}.{result.test_engine}.npz"
        run = render(pool, result.test_engine, path, npz, repeat)
        npz.unlink(missing_ok=True)
        if not run.ok:
            result.twin = {"name": scene.twin.__name__, "error": run.error}
            continue
        compared = metrics.compare(run.color, ref.color, with_flip=True) if run.color.shape == ref.color.shape else None
        result.twin = {"name": scene.twin.__name__, "ms": run.median_ms, "trace": trace_file(name),
                       "metrics": compared.metrics if compared else None}


def mesa_info(results: Iterable[SceneResult], reference: str = REFERENCE) -> dict:
    """Mesa's version and renderer string, as the reference worker reported them."""
    for result in results:
        run = result.runs.get(reference)
        if run is not None and run.info:
            return describe_mesa(run.info)
    return {"version": None, "renderer": None}


def describe_mesa(info: dict) -> dict:
    """{"version": "22.3.6", "renderer": ..., "gl_version": ..., "platform": ...} from a worker's info()."""
    import re
    gl_version = str(info.get("version") or "") or None
    version = info.get("mesa")
    if not version:
        match = re.search(r"Mesa\s+(\S+)", gl_version or "")
        version = match.group(1) if match else gl_version
    out = {"version": version, "renderer": info.get("renderer")}
    if gl_version and gl_version != version:
        out["gl_version"] = gl_version
    if info.get("platform"):
        out["platform"] = info["platform"]
    return out


class _NoBar:
    def update(self, n=1): pass
    def set_postfix_str(self, s="", refresh=True): pass
    def close(self): pass


def _progress(total: int, enabled: bool):
    if not enabled or total == 0:
        return _NoBar()
    from tqdm import tqdm
    return tqdm(total=total, desc="rendering", unit="render", dynamic_ncols=True)
