"""The differential fuzzer (conformance/fuzz.py) against real Mesa, and Mesa crashes in the matrix.

Every test runs real engines through the session's worker pool: softpipe in softrender's place
shows that the comparison finds a real difference (the two Mesa rasterizers' fill rules differ), the
glArrayElement crash of Mesa 22.3 shows that a crash costs one sequence or scene and nothing more.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conformance import fuzz, runner
from conformance import scenes as scenes_module
from conformance.scenes import Scene
from conformance.trace import encode_arg, load, record

ROOT = Path(__file__).resolve().parents[1]
GL_COLOR_ARRAY = 0x8076
GL_TRIANGLES, GL_POINTS = 0x0004, 0x0000

# The seed range of the softrender budget below (sequences 0..99 of seed 0: every call family,
# textures, lists, select/feedback and GLU included).
BUDGET_SEED, BUDGET_N = 0, 100


def _encoded(calls):
    return json.dumps([[name, [encode_arg(a) for a in args]] for name, args in calls])


def _needs(pool, *engines):
    missing = [e for e in engines if e not in pool.engines]
    if missing:
        pytest.skip(f"the session pool has no {', '.join(missing)} worker")


def _triangle():
    """A plain triangle that every engine draws alike."""
    return [("glClearColor", (0.2, 0.2, 0.2, 1.0)), ("glClear", (0x4100,)), ("glColor3f", (1.0, 0.0, 0.0)),
            ("glBegin", (GL_TRIANGLES,)), ("glVertex2f", (-0.8, -0.8)), ("glVertex2f", (0.8, -0.8)),
            ("glVertex2f", (0.0, 0.8)), ("glEnd", ())]


def _mesa_crash():
    """GL_COLOR_ARRAY enabled with no pointer, then glArrayElement: Mesa 22.3 dereferences NULL."""
    return [("glLoadIdentity", ()), ("glPointSize", (2.0,)), ("glEnableClientState", (GL_COLOR_ARRAY,)),
            ("glShadeModel", (0x1D00,)), ("glBegin", (GL_POINTS,)), ("glArrayElement", (0,)), ("glEnd", ()),
            ("glGetIntegerv", (0x0BA0,))]


def test_sequences_are_a_function_of_seed_and_index():
    first = [_encoded(fuzz.generate(11, i)) for i in range(15)]
    assert first == [_encoded(fuzz.generate(11, i)) for i in range(15)]
    assert len(set(first)) == 15                                   # indices give different sequences
    assert _encoded(fuzz.generate(12, 0)) != first[0]              # and so do seeds
    # Another process with another hash seed writes the same sequences.
    code = ("import json, sys; from conformance import fuzz; from conformance.trace import encode_arg; "
            "print(json.dumps([json.dumps([[n, [encode_arg(a) for a in args]] for n, args in fuzz.generate(11, i)]) "
            "for i in range(15)]))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONHASHSEED": "123", "PYTHONPATH": str(ROOT)})
    assert json.loads(out.stdout) == first


def test_trace_checks_errors_after_every_call_outside_begin_end():
    calls = [("glEnable", (0x0B71,)), ("glBegin", (GL_TRIANGLES,)), ("glVertex2f", (0.0, 0.0)),
             ("glEnd", ()), ("glBegin", (0x1234,)), ("glVertex2f", (0.0, 0.0)), ("glBegin", (GL_POINTS,)),
             ("glVertex2f", (0.5, 0.5))]
    names = [name for name, _ in fuzz.to_trace(calls).calls]
    assert names == ["glClear", "glGetError", "glEnable", "glGetError", "glBegin", "glVertex2f", "glEnd",
                     "glGetError", "glBegin", "glGetError", "glVertex2f", "glGetError", "glBegin",
                     "glVertex2f", "glEnd", "glGetError"]                 # a bad mode opens nothing


def test_shrink_keeps_begin_with_its_end():
    calls = [("glLoadIdentity", ()), ("glBegin", (GL_TRIANGLES,)), ("glVertex2f", (0.0, 0.0)),
             ("glVertex2f", (1.0, 0.0)), ("glEnd", ()), ("glFlush", ())]
    seen = []

    def fails(candidate):
        seen.append(candidate)
        names = [name for name, _ in candidate]
        return "glBegin" in names and ("glVertex2f", (1.0, 0.0)) in candidate
    reduced, tried = fuzz.shrink(calls, fails)
    assert [name for name, _ in reduced] == ["glBegin", "glVertex2f", "glEnd"]
    assert reduced[1] == ("glVertex2f", (1.0, 0.0)) and tried == len(seen)
    for candidate in seen:                                     # never a glBegin without its glEnd
        names = [name for name, _ in candidate]
        assert names.count("glBegin") == names.count("glEnd")


def test_softpipe_in_softrenders_place_differs_and_shrinks(pool, tmp_path):
    _needs(pool, "softpipe", "llvmpipe")
    # the core call families: softpipe replays textured and listed sequences slowly
    sequences = [(i, fuzz.generate(5, i, wide=False)) for i in range(20)]
    summary = fuzz.fuzz(pool, tmp_path, seed=5, sequences=sequences, test_engine="softpipe", shrink_budget=120)
    pictures = [c for c in summary["classes"] if c["kind"] in ("image", "depth")]
    assert pictures, f"softpipe and llvmpipe differ in their fill rule, yet no picture differed: {summary}"
    found = pictures[0]
    assert found["count"] >= 1 and found["shrunk_calls"] <= 8 < found["original_calls"]
    assert summary["internal_exceptions"] == []
    assert json.loads((tmp_path / "fuzz.json").read_text())["classes"][0]["class"] == summary["classes"][0]["class"]

    # The written reproducer still differs the same way when replayed from its file.
    trace = load(tmp_path / found["trace"])
    differ = fuzz.Differ(pool, tmp_path / "replay", "softpipe", "llvmpipe")
    mismatch, _ = differ.compare(trace)
    assert mismatch is not None and mismatch.key == found["class"]

    # The scene written beside it records exactly the reproducer's calls.
    namespace: dict = {}
    registry = {}
    original, scenes_module._REGISTRY = scenes_module._REGISTRY, registry
    try:
        exec(compile((tmp_path / found["scene"]).read_text(), found["scene"], "exec"), namespace)
    finally:
        scenes_module._REGISTRY = original
    (scene,) = registry.values()
    assert scene.feature == "fuzz" and (scene.width, scene.height) == (trace.width, trace.height)
    recorded = record(scene.func, scene.name, scene.feature, scene.width, scene.height)
    assert _encoded(recorded.calls) == _encoded(trace.calls)


def test_a_mesa_crash_costs_one_sequence(pool, tmp_path):
    _needs(pool, "softrender", "llvmpipe")
    sequences = [(0, _triangle()), (1, _mesa_crash()), (2, _triangle())]
    before = pool.pids("llvmpipe")
    summary = fuzz.fuzz(pool, tmp_path, sequences=sequences, shrink_budget=40)
    assert summary["sequences"] == 3 and summary["mismatching"] == 1, summary
    (crash,) = summary["classes"]
    assert crash["kind"] == "mesa-crash" and crash["detail"] == "SIGSEGV" and crash["sequences"] == [1]
    assert crash["shrunk_calls"] <= 4       # glEnableClientState, glBegin, glArrayElement, glEnd
    assert any(c.startswith("glArrayElement") for c in crash["reproducer"])
    assert pool.pids("llvmpipe") != before   # the crashed worker was replaced


def _scene(name, calls):
    def func(gl, glu, glut):
        for call, args in calls:
            getattr(gl, call)(*args)
    return Scene(name, "mesa_crash_test", func, 16, 16)


def test_matrix_reports_mesa_crash_and_goes_on(pool, tmp_path):
    _needs(pool, "softrender", "llvmpipe")
    crash = _scene("crash_clean", _triangle() + _mesa_crash())
    # With nothing to compare against, any exception softrender raises is its own failure.
    crash_raising = _scene("crash_raising", _triangle() + [("glVertex3fv", ([0.5, 0.5],))] + _mesa_crash())
    after = _scene("after_crash", _triangle())
    results = {r.name: r for r in runner.run_matrix([crash, crash_raising, after], tmp_path, pool,
                                                    repeat=0, progress=False)}
    assert results["crash_clean"].verdict == "mesa-crash" and results["crash_clean"].passed
    assert results["crash_raising"].verdict == "fail"
    assert any("raised" in reason for reason in results["crash_raising"].reasons)
    assert results["after_crash"].verdict == "pass"
    from conformance import report
    data = report.write_report(list(results.values()), tmp_path)
    verdicts = {s["scene"]: s["verdict"] for s in data["scenes"]}
    assert verdicts == {"crash_clean": "mesa-crash", "crash_raising": "fail", "after_crash": "pass"}
    assert data["totals"]["reference_faults"] == 2
    assert "MESA CRASH" in (tmp_path / "index.html").read_text()


def test_softrender_raises_only_what_pyopengl_raises(pool, tmp_path):
    _needs(pool, "softrender", "llvmpipe")
    summary = fuzz.fuzz(pool, tmp_path, seed=BUDGET_SEED, n=BUDGET_N, shrink_classes=False)
    found = summary["internal_classes"]
    assert not found, "softrender raised exceptions PyOpenGL does not:\n" + "\n".join(
        f"  {c['class']}: {c['count']} sequences ({c['sequences'][:8]}), e.g. sequence {c['sequences'][0]}"
        for c in found)


def test_a_mesa_hang_costs_one_sequence(pool, tmp_path, monkeypatch):
    """A reference worker past its time limit is killed and the sequence reported as a hang. Mesa
    does not hang on demand, so the limit is made shorter than a long sequence's replay takes."""
    _needs(pool, "softrender", "llvmpipe")
    long_sequence = [("glBegin", (GL_POINTS,))] + [("glVertex2f", (0.25, 0.25))] * 30000 + [("glEnd", ())]
    monkeypatch.setattr(fuzz, "REFERENCE_TIMEOUT_S", 0.05)
    summary = fuzz.fuzz(pool, tmp_path, sequences=[(0, long_sequence)], shrink_classes=False)
    assert [c["kind"] for c in summary["classes"]] == ["mesa-hang"]
    monkeypatch.setattr(fuzz, "REFERENCE_TIMEOUT_S", 60.0)
    after = fuzz.fuzz(pool, tmp_path / "after", sequences=[(1, _triangle())], shrink_classes=False)
    assert after["mismatching"] == 0, after["classes"]


def test_fuzz_command_rejects_bad_arguments():
    from conformance import cli
    assert cli.main(["fuzz", "--n", "-1"]) == 2
    assert cli.main(["fuzz", "--engine", "llvmpipe", "--n", "1"]) == 2
    assert cli.main(["fuzz", "--jobs", "0", "--n", "1"]) == 2
    assert cli.main(["fuzz", "--timeout", "0", "--n", "1"]) == 2
