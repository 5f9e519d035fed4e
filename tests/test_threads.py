"""Contexts current in several threads at once (PyOpenGL's current context is per thread): each
thread replays its own scene into its own softrender context while the others draw, and every
picture is compared with llvmpipe's render of the same trace under the scene's own rule."""
from __future__ import annotations

import threading

import pytest

import softrender
from conformance import engines, metrics, runner
from conformance.scenes import all_scenes
from softrender import GL

# Scenes of different kinds (filled triangles, lines, a depth mask, display lists) whose kernels
# the matrix compiles anyway.
SCENES = ("prim_triangles", "shade_flat_lines", "depth_mask", "dl_geometry")
ROUNDS = 2          # fresh contexts per thread, one after the other


def _reference(pool, scene, tmp_path):
    trace = runner.record_scene(scene)
    path = tmp_path / f"{scene.name}.jsonl"
    trace.save(path)
    answer = pool.render(runner.REFERENCE, path, tmp_path / f"{scene.name}.npz")
    assert answer["ok"], answer.get("error")
    return trace, answer


def test_contexts_in_threads_render_as_mesa(pool, tmp_path):
    if runner.REFERENCE not in pool.engines:
        pytest.skip("the session pool has no llvmpipe worker")
    chosen = {s.name: s for s in all_scenes() if s.name in SCENES}
    references = {name: _reference(pool, scene, tmp_path) for name, scene in chosen.items()}
    # The main thread's context, current before the others start, stays current in this thread.
    main = softrender.Context(4, 4)
    main.make_current()
    start = threading.Barrier(len(chosen))
    results, failures = {}, []

    def draw(name):
        try:
            trace = references[name][0]
            start.wait()
            results[name] = []
            for _ in range(ROUNDS):
                engine = engines.open_engine("softrender", trace.width, trace.height, trace.framebuffer)
                results[name].append(engines.render(engine, trace))
                assert softrender.current_context() is engine.context
        except Exception as exc:            # reported by the main thread
            failures.append(f"{name}: {type(exc).__name__}: {exc}")

    threads = [threading.Thread(target=draw, args=(name,)) for name in chosen]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(600)
    assert not failures, failures
    for name, (trace, mesa) in references.items():
        scene = chosen[name]
        for result in results[name]:
            compared = metrics.compare(result.color, mesa["color"], result.depth, mesa["depth"],
                                       metrics.clear_depth_value(trace.calls))
            assert not metrics.check_rule(compared.metrics, scene.rule, scene.compare_depth), (name, compared.metrics)
            assert metrics.outputs_match(result.outputs, mesa["outputs"]), name
    assert softrender.current_context() is main
    GL.glClearColor(0.0, 1.0, 0.0, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    assert bytes(GL.glReadPixels(0, 0, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)) == b"\x00\xff\x00\xff"


def test_a_thread_sees_only_the_context_it_made_current():
    mine = softrender.Context(4, 4).make_current()
    seen = []

    def other():
        seen.append(softrender.current_context())
        softrender.Context(2, 2).make_current()
        seen.append(softrender.current_context())
    thread = threading.Thread(target=other)
    thread.start()
    thread.join(60)
    assert seen[0] is None and seen[1] is not mine and seen[1].framebuffer.width == 2
    assert softrender.current_context() is mine
