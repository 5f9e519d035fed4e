"""The conformance scenes as tests: each scene must pass its rule against llvmpipe.

All selected scenes are recorded and rendered once, together, by a session fixture (the three
engine workers run side by side); each test then checks its own scene's verdict. The run also
writes a report to out/test-report/index.html (CONFORMANCE_TEST_REPORT overrides the place).
"""
from __future__ import annotations

import pytest

from conformance import metrics, report, runner
from conformance.scenes import all_scenes

SCENES = all_scenes()


def _selected(session) -> set[str]:
    names = set()
    for item in session.items:
        callspec = getattr(item, "callspec", None)
        if callspec is not None and "scene_name" in callspec.params:
            names.add(callspec.params["scene_name"])
    return names


@pytest.fixture(scope="session")
def matrix(request, pool, test_engine, report_dir):
    wanted = _selected(request.session)
    chosen = [s for s in SCENES if s.name in wanted]
    results = runner.run_matrix(chosen, report_dir, pool, test_engine=test_engine, repeat=0,
                                progress=False)
    report.write_report(results, report_dir)
    return {r.name: r for r in results}


def failure_message(result: runner.SceneResult) -> str:
    lines = [f"{result.name} [{result.feature}] fails its rule "
             f"({metrics.rule_text(result.scene.rule)}):"]
    lines += [f"  {reason}" for reason in result.reasons]
    if result.comparison is not None:
        shown = ("frac_gt1", "frac_gt8", "max_diff", "depth_max_diff", "ssim", "flip")
        lines.append("  " + ", ".join(f"{k} {metrics.format_value(result.comparison.metrics.get(k))}"
                                      for k in shown))
    if result.spread is not None:
        lines.append(f"  spread ({result.second} vs {result.reference}): " + ", ".join(
            f"{k} {metrics.format_value(result.spread.metrics.get(k))}"
            for k in ("frac_gt1", "frac_gt8", "max_diff", "depth_max_diff")))
    test, ref = result.runs.get(result.test_engine), result.runs.get(result.reference)
    if result.outputs_match is False and test and ref:
        for row in metrics.output_rows(test.outputs, ref.outputs):
            if not row["match"]:
                lines.append(f"  call {row['index']} {row['call']}: {test.engine} "
                             f"{metrics.describe_output(row['test'])}, {ref.engine} "
                             f"{metrics.describe_output(row['ref'])}")
    return "\n".join(lines)


def _params(scene):
    """A scene with a known deviation is expected to fail, strictly: passing it fails the test,
    so the account is removed once softrender matches."""
    if scene.known_deviation:
        return pytest.param(scene.name, marks=pytest.mark.xfail(
            strict=True, reason=f"known deviation: {scene.known_deviation[:200]}"))
    return scene.name


@pytest.mark.parametrize("scene_name", [_params(s) for s in SCENES])
def test_scene(matrix, scene_name):
    result = matrix[scene_name]
    if not result.passed:
        pytest.fail(failure_message(result), pytrace=False)
