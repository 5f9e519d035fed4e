"""Metrics on small synthetic images whose right answers can be worked out by hand."""
from __future__ import annotations

import numpy as np
import pytest

from conformance import metrics
from conformance.scenes import DEFAULT_RULE

GL_COLOR_BUFFER_BIT = 0x4000
GL_DEPTH_BUFFER_BIT = 0x0100
FULL = (1 << 24) - 1


def image(h=16, w=16, seed=0):
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 256, size=(h, w, 4), dtype=np.uint8)
    img[..., 3] = 255
    return img


def test_identical_images():
    a = image()
    m = metrics.compare(a.copy(), a).metrics
    assert m["ssim"] == 1.0
    assert m["flip"] == 0.0
    assert m["frac_gt1"] == 0.0 and m["frac_gt8"] == 0.0
    assert m["max_diff"] == 0 and m["alpha_max_diff"] == 0


def test_one_pixel_off_by_nine():
    ref = image(16, 16)
    ref[3, 5, 1] = 100
    test = ref.copy()
    test[3, 5, 1] = 109                    # one channel of one pixel, 9 too high
    m = metrics.compare(test, ref).metrics
    n = 16 * 16
    assert m["frac_gt8"] == pytest.approx(1 / n)
    assert m["frac_gt1"] == pytest.approx(1 / n)
    assert m["max_diff"] == 9
    assert m["alpha_max_diff"] == 0
    assert 0.0 < m["ssim"] < 1.0
    assert m["flip"] > 0.0


def test_thresholds_are_strictly_greater():
    ref = np.full((10, 10, 4), 100, np.uint8)
    test = ref.copy()
    test[0, 0, 0] = 101                    # off by 1: not counted
    test[1, 1, 2] = 98                     # off by 2 (below): counted in frac_gt1 only
    test[2, 2, 0] = 108                    # off by 8: counted in frac_gt1, not in frac_gt8
    m = metrics.compare(test, ref).metrics
    assert m["frac_gt1"] == pytest.approx(2 / 100)
    assert m["frac_gt8"] == 0.0
    assert m["max_diff"] == 8


def test_largest_channel_counts_once_per_pixel():
    ref = np.zeros((4, 5, 4), np.uint8)
    test = ref.copy()
    test[1, 2] = (20, 30, 40, 0)           # three channels off, still one pixel
    m = metrics.compare(test, ref).metrics
    assert m["frac_gt8"] == pytest.approx(1 / 20)
    assert m["max_diff"] == 40
    assert metrics.channel_diff(test, ref)[1, 2] == 40


def test_alpha_channel_is_compared():
    ref = np.full((8, 8, 4), 200, np.uint8)
    test = ref.copy()
    test[..., 3] = 100
    m = metrics.compare(test, ref).metrics
    assert m["frac_gt1"] == 1.0 and m["max_diff"] == 100 and m["alpha_max_diff"] == 100
    assert m["ssim"] == 1.0                # SSIM looks at RGB only


def test_ssim_of_flat_images_is_the_luminance_term():
    # Both images flat: variances and covariance are 0, so SSIM = (2 mx my + C1) / (mx^2 + my^2 + C1)
    # with C1 = (0.01 * 255)^2.
    ref = np.full((16, 16, 4), 100, np.uint8)
    test = np.full((16, 16, 4), 110, np.uint8)
    c1 = (0.01 * 255) ** 2
    expected = (2 * 100 * 110 + c1) / (100 ** 2 + 110 ** 2 + c1)
    assert metrics.ssim(test, ref) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("size", [(1, 1), (2, 3), (5, 4), (7, 7)])
def test_tiny_images(size):
    h, w = size
    ref = np.zeros((h, w, 4), np.uint8)
    test = ref.copy()
    test[0, 0, 0] = 200
    comparison = metrics.compare(test, ref)
    m = comparison.metrics
    assert comparison.flip_map.shape == (h, w)
    assert comparison.diff.shape == (h, w)
    assert 0.0 < m["flip"] <= 1.0
    assert m["ssim"] < 1.0
    assert m["frac_gt8"] == pytest.approx(1 / (h * w))


def test_flip_map_is_cropped_to_the_image_and_finds_the_pixel():
    ref = np.full((6, 9, 4), 40, np.uint8)
    test = ref.copy()
    test[4, 7, :3] = 250
    mean, fmap = metrics.flip(test, ref)
    assert fmap.shape == (6, 9)
    assert np.unravel_index(np.argmax(fmap), fmap.shape) == (4, 7)
    assert mean == pytest.approx(float(fmap.mean()))


def test_shapes_must_agree():
    with pytest.raises(ValueError):
        metrics.compare(np.zeros((4, 4, 4), np.uint8), np.zeros((4, 5, 4), np.uint8))


# --------------------------------------------------------------------------------------------
# depth

def test_cleared_values():
    assert metrics.cleared_depth_units(1.0) == (FULL,)
    assert metrics.cleared_depth_units(0.0) == (0,)
    # 0.5 * (2^24 - 1) = 8388607.5: llvmpipe rounds to ...608, softpipe truncates to ...607
    assert metrics.cleared_depth_units(0.5) == (8388607, 8388608)


def test_clear_value_follows_the_last_depth_clear():
    assert metrics.clear_depth_value([]) == 1.0
    calls = [("glClearDepth", (0.5,)), ("glClear", (GL_COLOR_BUFFER_BIT,))]
    assert metrics.clear_depth_value(calls) == 1.0        # colour-only clear leaves depth at 1.0
    calls.append(("glClear", (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,)))
    assert metrics.clear_depth_value(calls) == 0.5
    calls.append(("glClearDepth", (0.25,)))               # set but never used by a clear
    assert metrics.clear_depth_value(calls) == 0.5
    calls += [("glDepthMask", (0,)), ("glClear", (GL_DEPTH_BUFFER_BIT,))]
    assert metrics.clear_depth_value(calls) == 0.5        # masked: the clear writes no depth
    calls += [("glDepthMask", (1,)), ("glClearDepth", (2.0,)), ("glClear", (GL_DEPTH_BUFFER_BIT,))]
    assert metrics.clear_depth_value(calls) == 1.0        # glClearDepth clamps to [0, 1]


def test_depth_compared_only_where_both_drew():
    ref = np.full((4, 4), FULL, np.uint32)
    test = ref.copy()
    ref[0, 0], test[0, 0] = 1000, 1003          # both drew: differs by 3
    ref[1, 1], test[1, 1] = 5000, 5000          # both drew, equal
    ref[2, 2] = 9                               # only the reference drew: not compared
    test[3, 3] = 77                             # only the test engine drew: not compared
    d = metrics.depth_compare(test, ref, 1.0)
    assert d["depth_max_diff"] == 3
    assert d["depth_covered"] == 2
    assert d["depth_coverage_mismatch"] == 2
    assert d["map"][0, 0] == 3 and d["map"][2, 2] == 0


def test_depth_clear_value_tolerates_round_or_truncate():
    # Cleared to 0.5: one engine stores 8388608, the other 8388607; neither counts as drawn.
    ref = np.full((2, 2), 8388608, np.uint32)
    test = np.full((2, 2), 8388607, np.uint32)
    ref[0, 0], test[0, 0] = 100, 102
    d = metrics.depth_compare(test, ref, 0.5)
    assert d["depth_max_diff"] == 2 and d["depth_covered"] == 1 and d["depth_coverage_mismatch"] == 0


def test_nothing_drawn_means_no_depth_difference():
    cleared = np.full((3, 3), FULL, np.uint32)
    d = metrics.depth_compare(cleared, cleared.copy(), 1.0)
    assert d["depth_max_diff"] == 0 and d["depth_covered"] == 0


# --------------------------------------------------------------------------------------------
# outputs and the rule

def test_outputs_compare_values_and_exception_types_not_messages():
    ref = [{"index": 3, "call": "glGetError", "value": 1280},
           {"index": 5, "call": "glGetFloatv", "value": [1.0, 0.0]},
           {"index": 7, "call": "glFoo", "raised": "GLError", "message": "invalid enum"}]
    same = [dict(r) for r in ref]
    same[2]["message"] = "worded differently"
    assert metrics.outputs_match(same, ref)
    other = [dict(r) for r in ref]
    other[0]["value"] = 0
    assert not metrics.outputs_match(other, ref)
    assert not metrics.outputs_match(ref[:2], ref)
    other = [dict(r) for r in ref]
    other[2] = {"index": 7, "call": "glFoo", "raised": "AttributeError"}
    assert not metrics.outputs_match(other, ref)
    rows = metrics.output_rows(ref[:2], ref)
    assert [r["match"] for r in rows] == [True, True, False]
    assert rows[2]["test"] is None


def _passing_metrics(**changes):
    m = {"ssim": 1.0, "flip": 0.0, "frac_gt1": 0.0, "frac_gt8": 0.0, "max_diff": 0,
         "depth_max_diff": 0}
    m.update(changes)
    return m


def test_default_rule():
    rule = DEFAULT_RULE
    assert metrics.check_rule(_passing_metrics(), rule) == []
    assert metrics.check_rule(_passing_metrics(frac_gt1=0.001, frac_gt8=0.0001, depth_max_diff=2), rule) == []
    assert metrics.check_rule(_passing_metrics(frac_gt1=0.0011), rule) == ["frac_gt1 0.0011 > 0.001"]
    assert len(metrics.check_rule(_passing_metrics(frac_gt8=0.0002), rule)) == 1
    assert len(metrics.check_rule(_passing_metrics(depth_max_diff=3), rule)) == 1
    assert metrics.check_rule(_passing_metrics(depth_max_diff=3), rule, compare_depth=False) == []
    assert metrics.check_rule(_passing_metrics(depth_max_diff=None), rule) == []


def test_one_pixel_in_64x64_passes_only_below_frac_gt8_limit():
    # 1 of 4096 pixels is 2.4e-4: over frac_gt8 <= 1e-4 when off by 9, within frac_gt1 <= 1e-3.
    ref = np.zeros((64, 64, 4), np.uint8)
    test = ref.copy()
    test[10, 10, 0] = 9
    reasons = metrics.check_rule(metrics.compare(test, ref, with_flip=False).metrics, DEFAULT_RULE)
    assert [r.split()[0] for r in reasons] == ["frac_gt8"]
    test[10, 10, 0] = 8
    assert metrics.check_rule(metrics.compare(test, ref, with_flip=False).metrics, DEFAULT_RULE) == []


def test_ssim_rule_is_a_lower_bound():
    assert metrics.check_rule({"ssim": 0.99}, {"ssim": 0.995}) == ["ssim 0.99 < 0.995"]
    assert metrics.check_rule({"ssim": 0.999}, {"ssim": 0.995}) == []
    assert metrics.check_rule({}, {"max_diff": 4}) == ["max_diff not measured"]


def test_only_query_results_are_compared():
    # PyOpenGL's glVertexPointer and glDrawElements return the array they were given; that is no
    # query result, and softrender need not copy it.
    ref = [{"index": 2, "call": "glVertexPointer", "value": [[0.0, 1.0]]},
           {"index": 3, "call": "glDrawElements", "value": [0, 1, 2]},
           {"index": 4, "call": "gluNewQuadric", "value": "<GLUQuadric object at 0x7f00>"},
           {"index": 9, "call": "glGetError", "value": 0}]
    test = [{"index": 9, "call": "glGetError", "value": 0}]
    assert metrics.outputs_match(test, ref)
    assert [r["index"] for r in metrics.output_rows(test, ref)] == [9]
    # but an exception from one of them is a difference
    raised = [{"index": 2, "call": "glVertexPointer", "raised": "TypeError"}] + test
    assert not metrics.outputs_match(raised, ref)
