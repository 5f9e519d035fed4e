"""EnginePool and its workers: answers, crashes, hangs, damaged traces, threads."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:   # plain `pytest` without the project installed
    sys.path.insert(0, str(ROOT))

from conformance.pool import EnginePool  # noqa: E402
from conformance.trace import Trace  # noqa: E402
W, H = 8, 6


def _simple(path: Path, grey: float = 0.5) -> Path:
    trace = Trace("pool-simple", "pool", W, H)
    trace.calls += [
        ("glClearColor", (grey, grey, grey, 1.0)),
        ("glClear", (0x4000 | 0x0100,)),
        ("glBegin", (0x0007,)),                     # GL_QUADS over the lower half
        ("glColor3f", (0.0, 1.0, 0.0)),
        ("glVertex2f", (-1.0, -1.0)), ("glVertex2f", (1.0, -1.0)),
        ("glVertex2f", (1.0, 0.0)), ("glVertex2f", (-1.0, 0.0)),
        ("glEnd", ()),
        ("glGetError", ()),
    ]
    trace.save(path)
    return path


def _crashing(path: Path) -> Path:
    """A client vertex array of one vertex drawn as 30 million: Mesa reads far past the array's
    end and the worker dies of SIGSEGV, as a driver bug would take it down."""
    trace = Trace("pool-crash", "pool", W, H)
    trace.calls += [
        ("glEnableClientState", (0x8074,)),          # GL_VERTEX_ARRAY
        ("glVertexPointer", (3, 0x1406, 0, np.zeros((1, 3), np.float32))),
        ("glDrawArrays", (0x0004, 0, 30_000_000)),
        ("glFinish", ()),
    ]
    trace.save(path)
    return path


@pytest.fixture(scope="module")
def traces(tmp_path_factory):
    folder = tmp_path_factory.mktemp("traces")
    damaged = folder / "damaged.jsonl"
    damaged.write_text('{"format": "softrender-trace", "version": 1, "width": 8, "height": 6}\n'
                       '{"call": "glClear", "args": [16640\n')
    return {"simple": _simple(folder / "simple.jsonl"), "dark": _simple(folder / "dark.jsonl", 0.2),
            "crash": _crashing(folder / "crash.jsonl"), "damaged": damaged}


@pytest.fixture(scope="module")
def pool():
    with EnginePool(["llvmpipe"], timeout_s=30) as pool:
        yield pool


def _check_simple(answer, grey=128):
    assert answer["ok"], answer.get("error")
    color, depth = answer["color"], answer["depth"]
    assert color.shape == (H, W, 4) and color.dtype == np.uint8
    assert depth.shape == (H, W) and depth.dtype == np.uint32
    assert (color[: H // 2] == [0, 255, 0, 255]).all()          # row 0 at the bottom
    assert (color[H // 2:] == [grey, grey, grey, 255]).all()
    assert answer["outputs"] == [{"index": 9, "call": "glGetError", "value": 0}]


def test_render_answers_with_arrays_and_info(pool, traces, tmp_path):
    answer = pool.render("llvmpipe", traces["simple"], tmp_path / "simple.npz", repeat=2)
    _check_simple(answer)
    assert len(answer["ms"]) == 2
    assert "llvmpipe" in answer["info"]["renderer"] and answer["info"]["platform"] == "osmesa"
    assert Path(answer["out"]) == tmp_path / "simple.npz"
    assert answer["engine"] == "llvmpipe" and answer["trace"] == str(traces["simple"])


def test_crash_gives_a_clear_error_and_a_fresh_worker(pool, traces, tmp_path):
    pool.render("llvmpipe", traces["simple"], tmp_path / "warm.npz")
    before = pool.pids("llvmpipe")
    answer = pool.render("llvmpipe", traces["crash"], tmp_path / "crash.npz")
    assert not answer["ok"]
    assert answer["error"].startswith("llvmpipe worker crashed (signal 11"), answer["error"]
    assert f"while replaying {traces['crash']}" in answer["error"]
    _check_simple(pool.render("llvmpipe", traces["simple"], tmp_path / "after.npz"))
    assert pool.pids("llvmpipe") != before


def test_damaged_trace_names_the_file_and_keeps_the_worker(pool, traces, tmp_path):
    pool.render("llvmpipe", traces["simple"], tmp_path / "warm.npz")
    before = pool.pids("llvmpipe")
    answer = pool.render("llvmpipe", traces["damaged"], tmp_path / "damaged.npz")
    assert not answer["ok"]
    assert str(traces["damaged"]) in answer["error"] and ":2:" in answer["error"]
    missing = pool.render("llvmpipe", tmp_path / "missing.jsonl", tmp_path / "missing.npz")
    assert not missing["ok"] and "missing.jsonl" in missing["error"]
    assert pool.pids("llvmpipe") == before
    _check_simple(pool.render("llvmpipe", traces["simple"], tmp_path / "after.npz"))


def test_hang_hits_the_timeout_then_the_pool_recovers(traces, tmp_path):
    with EnginePool(["llvmpipe"], timeout_s=1.5) as pool:
        # A billion timed replays stands in for a replay that never ends.
        answer = pool.render("llvmpipe", traces["simple"], tmp_path / "hang.npz", repeat=10 ** 9)
        assert not answer["ok"]
        assert answer["error"].startswith("llvmpipe worker timed out after 1.5 s while replaying "
                                          f"{traces['simple']}"), answer["error"]
        _check_simple(pool.render("llvmpipe", traces["simple"], tmp_path / "after.npz"))


def test_a_worker_killed_while_idle_is_replaced(pool, traces, tmp_path):
    pool.render("llvmpipe", traces["simple"], tmp_path / "warm.npz")
    (pid,) = pool.pids("llvmpipe")
    os.kill(pid, signal.SIGKILL)
    time.sleep(0.1)
    _check_simple(pool.render("llvmpipe", traces["simple"], tmp_path / "after.npz"))
    assert pool.pids("llvmpipe") != [pid]


def test_threads_keep_several_engines_busy(traces, tmp_path):
    engines = ["llvmpipe", "softpipe", "llvmpipe-egl"]
    with EnginePool(engines, timeout_s=30, workers_per_engine=2) as pool:
        futures = [(engine, name, pool.submit(engine, traces[name], tmp_path / f"{engine}-{name}-{i}.npz"))
                   for i in range(3) for engine in engines for name in ("simple", "dark")]
        for engine, name, future in futures:
            answer = future.result(timeout=60)
            _check_simple(answer, grey=128 if name == "simple" else 51)
            assert answer["engine"] == engine
        for engine in engines:
            assert len(pool.pids(engine)) == 2 and None not in pool.pids(engine)
        assert "softpipe" == pool.render("softpipe", traces["simple"],
                                         tmp_path / "sp.npz")["info"]["renderer"]


def test_unknown_engines_are_refused():
    with pytest.raises(ValueError, match="unknown engine"):
        EnginePool(["llvmpipe", "directx"])
    with EnginePool(["softpipe"]) as pool:
        with pytest.raises(ValueError, match="not in this pool"):
            pool.render("llvmpipe", "x.jsonl", "x.npz")


def test_worker_keeps_stdout_for_the_protocol(traces, tmp_path):
    """Whatever the engine writes to fd 1 goes to stderr; stdout carries only JSON lines."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    request = json.dumps({"trace": str(traces["simple"]), "out": str(tmp_path / "w.npz")})
    script = ("import os, sys; sys.argv = ['worker', 'llvmpipe'];"
              "import conformance.worker as w; original = w.Worker.handle\n"
              "def noisy(self, request):\n"
              "    os.write(1, b'driver chatter\\n'); print('python chatter'); "
              "return original(self, request)\n"
              "w.Worker.handle = noisy; sys.exit(w.main())")
    done = subprocess.run([sys.executable, "-c", script], input=request + "\n", env=env,
                          capture_output=True, text=True, timeout=60, cwd=str(tmp_path))
    lines = done.stdout.splitlines()
    assert [json.loads(line).get("ready", json.loads(line).get("ok")) for line in lines] == [True, True]
    assert "driver chatter" in done.stderr and "python chatter" in done.stderr


def test_softrender_worker_never_loads_pyopengl(traces, tmp_path):
    with EnginePool(["softrender"], timeout_s=60) as pool:
        answer = pool.render("softrender", traces["simple"], tmp_path / "sr.npz")
    assert "imported PyOpenGL" not in answer.get("error", "")
    if not answer["ok"]:
        pytest.skip(f"softrender cannot replay this trace yet: {answer['error'].splitlines()[-1]}")
    _check_simple(answer)
