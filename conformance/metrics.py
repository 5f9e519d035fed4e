"""How far one engine's picture is from the reference's, and whether that is close enough.

Everything here works on what ``engines.read_back`` returns: colour as (H, W, 4) uint8 and depth as
(H, W) uint32 in 24-bit units, both with row 0 at the bottom as GL reads them. Nothing here needs a
GL context, so the numbers can be checked on synthetic arrays (tests/test_metrics.py).

Metrics of a test image against a reference image:

``ssim``            structural similarity over the RGB channels (skimage, data_range 255)
``flip``            mean FLIP error (flip_evaluator, LDR, 67 pixels per degree)
``frac_gt1``        fraction of pixels whose largest channel difference (RGBA) exceeds 1
``frac_gt8``        the same, exceeding 8
``frac_exact``      fraction of pixels bit-identical in every channel (RGBA); ``exact_pixels`` and
                    ``pixels`` count them, so a report can add scenes up
``max_diff``        the largest channel difference anywhere (RGBA)
``alpha_max_diff``  the largest difference in the alpha channel alone (shows an alpha-only failure)
``depth_max_diff``  the largest depth difference, in 24-bit units, where both engines drew
``depth_covered``   how many pixels both engines drew (depth differs from the cleared value)
``depth_coverage_mismatch``  pixels one engine drew and the other did not
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

DEPTH_MAX = (1 << 24) - 1          # a 24-bit depth buffer stores round(z * DEPTH_MAX)
GL_DEPTH_BUFFER_BIT = 0x00000100

# Metrics whose pass threshold is a lower bound; every other rule key is an upper bound.
LOWER_BOUND = frozenset({"ssim"})

# FLIP's widest spatial filter (the contrast-sensitivity Gaussian of the blue-yellow channel, b = 0.04
# degrees squared) reaches ceil(3 * sqrt(b / (2 pi^2)) * ppd) = 10 pixels from its centre at 67 pixels
# per degree. An image smaller than one filter footprint (21 pixels) is padded by repeating its edge
# pixels before FLIP runs, and the map is cropped back afterwards, so the result does not depend on
# how the FLIP library treats borders it cannot fit a filter into.
FLIP_PPD = 67.0
FLIP_MIN_SIZE = 2 * int(math.ceil(3 * math.sqrt(0.04 / (2 * math.pi ** 2)) * FLIP_PPD)) + 1


@dataclass
class Comparison:
    """Metrics of one engine against the reference, plus the per-pixel maps behind them."""
    metrics: dict[str, Any]
    diff: np.ndarray               # (H, W) uint8: largest channel difference per pixel
    flip_map: np.ndarray           # (H, W) float32 in [0, 1]
    depth_diff: np.ndarray | None = None   # (H, W) int64, 0 where not both covered
    extra: dict[str, Any] = field(default_factory=dict)


# ---------------------------------------------------------------------------------------------
# colour

def channel_diff(test: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Largest absolute difference over the colour channels, per pixel, as (H, W) uint8."""
    _check_pair(test, ref)
    delta = np.abs(test.astype(np.int16) - ref.astype(np.int16))
    return delta.max(axis=-1).astype(np.uint8) if delta.ndim == 3 else delta.astype(np.uint8)


def ssim(test: np.ndarray, ref: np.ndarray) -> float:
    """SSIM over the RGB channels with skimage's defaults (7x7 window), shrinking it for tiny images."""
    from skimage.metrics import structural_similarity

    a, b = _rgb(test), _rgb(ref)
    if np.array_equal(a, b):
        return 1.0
    side = min(a.shape[0], a.shape[1])
    if side >= 3:
        win = min(7, side if side % 2 else side - 1)
        return float(structural_similarity(a, b, data_range=255, channel_axis=-1, win_size=win))
    # Too small for any sliding window: the SSIM formula over the whole image, per channel.
    return float(np.mean([_global_ssim(a[..., c], b[..., c]) for c in range(a.shape[-1])]))


def _global_ssim(x: np.ndarray, y: np.ndarray) -> float:
    x, y = x.astype(np.float64).ravel(), y.astype(np.float64).ravel()
    c1, c2 = (0.01 * 255) ** 2, (0.03 * 255) ** 2
    mx, my = x.mean(), y.mean()
    vx, vy, cxy = x.var(), y.var(), ((x - mx) * (y - my)).mean()
    return ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2))


def flip(test: np.ndarray, ref: np.ndarray) -> tuple[float, np.ndarray]:
    """Mean FLIP error of `test` against `ref` and the (H, W) error map."""
    import flip_evaluator

    a, b = _rgb(test), _rgb(ref)
    h, w = a.shape[:2]
    if np.array_equal(a, b):
        return 0.0, np.zeros((h, w), np.float32)
    pad_y, pad_x = max(0, FLIP_MIN_SIZE - h), max(0, FLIP_MIN_SIZE - w)
    pads = ((pad_y // 2, pad_y - pad_y // 2), (pad_x // 2, pad_x - pad_x // 2), (0, 0))
    ref_f = np.pad(b, pads, mode="edge").astype(np.float32) / 255.0
    test_f = np.pad(a, pads, mode="edge").astype(np.float32) / 255.0
    error_map, _, _ = flip_evaluator.evaluate(np.ascontiguousarray(ref_f), np.ascontiguousarray(test_f),
                                              "LDR", applyMagma=False, parameters={"ppd": FLIP_PPD})
    error_map = np.asarray(error_map, dtype=np.float32).reshape(ref_f.shape[0], ref_f.shape[1], -1)[..., 0]
    error_map = error_map[pads[0][0]:pads[0][0] + h, pads[1][0]:pads[1][0] + w]
    return float(error_map.mean()), np.ascontiguousarray(error_map)


# ---------------------------------------------------------------------------------------------
# depth

def clear_depth_value(calls: Iterable[tuple[str, tuple]]) -> float:
    """The depth value (in [0, 1]) the most recent glClear(GL_DEPTH_BUFFER_BIT) wrote.

    Scans the trace's calls in order, following glClearDepth and glDepthMask (a masked clear leaves
    depth alone). A trace that never clears depth leaves the buffer at its initial 1.0.
    """
    current, written, mask = 1.0, 1.0, True
    for name, args in calls:
        if name in ("glClearDepth", "glClearDepthf") and args:
            current = min(1.0, max(0.0, float(args[0])))
        elif name == "glDepthMask" and args:
            mask = bool(args[0])
        elif name == "glClear" and args and mask and int(args[0]) & GL_DEPTH_BUFFER_BIT:
            written = current
    return written


def cleared_depth_units(clear: float) -> tuple[int, ...]:
    """The 24-bit values a clear to `clear` may leave: llvmpipe rounds, softpipe truncates."""
    exact = clear * DEPTH_MAX
    return tuple(sorted({int(math.floor(exact)), int(math.ceil(exact))}))


def covered(depth: np.ndarray, clear: float) -> np.ndarray:
    """Pixels an engine drew into: its depth differs from what the last depth clear wrote."""
    return ~np.isin(depth, cleared_depth_units(clear))


def depth_compare(test: np.ndarray, ref: np.ndarray, clear: float = 1.0) -> dict[str, Any]:
    """Depth metrics where both engines drew, and the (H, W) difference map."""
    _check_pair(test, ref)
    test64, ref64 = test.astype(np.int64), ref.astype(np.int64)
    cov_t, cov_r = covered(test, clear), covered(ref, clear)
    both = cov_t & cov_r
    delta = np.where(both, np.abs(test64 - ref64), 0)
    return {"depth_max_diff": int(delta.max()) if both.any() else 0,
            "depth_covered": int(both.sum()),
            "depth_coverage_mismatch": int((cov_t ^ cov_r).sum()),
            "map": delta}


# ---------------------------------------------------------------------------------------------
# one engine against the reference

def compare(test_color: np.ndarray, ref_color: np.ndarray, test_depth: np.ndarray | None = None,
            ref_depth: np.ndarray | None = None, clear_depth: float = 1.0,
            with_flip: bool = True) -> Comparison:
    """All image metrics of `test` against `ref`; depth ones only when both depth buffers are given."""
    diff = channel_diff(test_color, ref_color)
    n = diff.size
    metrics: dict[str, Any] = {
        "ssim": ssim(test_color, ref_color),
        "flip": None,
        "frac_gt1": float(np.count_nonzero(diff > 1)) / n,
        "frac_gt8": float(np.count_nonzero(diff > 8)) / n,
        "frac_exact": float(np.count_nonzero(diff == 0)) / n,
        "exact_pixels": int(np.count_nonzero(diff == 0)),
        "pixels": int(n),
        "max_diff": int(diff.max()),
        "alpha_max_diff": int(np.abs(test_color[..., 3].astype(np.int16)
                                     - ref_color[..., 3].astype(np.int16)).max())
        if test_color.ndim == 3 and test_color.shape[-1] == 4 else 0,
        "depth_max_diff": None,
        "depth_covered": None,
        "depth_coverage_mismatch": None,
    }
    flip_map = np.zeros(diff.shape, np.float32)
    if with_flip:
        metrics["flip"], flip_map = flip(test_color, ref_color)
    depth_map = None
    if test_depth is not None and ref_depth is not None:
        d = depth_compare(test_depth, ref_depth, clear_depth)
        depth_map = d.pop("map")
        metrics.update(d)
    return Comparison(metrics, diff, flip_map, depth_map)


# ---------------------------------------------------------------------------------------------
# outputs: query results and errors

# Only queries have results to compare. PyOpenGL returns something from some other calls too (the
# array given to glVertexPointer or glDrawElements, kept alive for the driver; a GLUquadric object),
# which says nothing about the engine, so those values are left out. An exception raised by any call
# still counts.
from .trace import QUERY_PREFIXES  # noqa: E402  (the calls whose results are outputs)


def is_query(call: str) -> bool:
    return str(call).startswith(QUERY_PREFIXES)


def comparable(records: Iterable[dict]) -> list[dict]:
    """The output records that must agree: every exception, and the results of queries."""
    return [r for r in records if "raised" in r or is_query(r.get("call", ""))]


def output_key(record: dict) -> tuple:
    """What must agree in an output record: where it came from and its value or exception type.
    Of glRenderMode's hit records and feedback values only the structure (names, tokens, counts):
    their numbers are compared by render_mode_comparison, within the second engine's spread."""
    if "raised" in record:
        return (record.get("index"), record.get("call"), "raised", record["raised"])
    value = record.get("value")
    if record.get("call") == "glRenderMode":
        value = _record_structure(value)
    return (record.get("index"), record.get("call"), "value", _freeze(value))


def _freeze(value: Any) -> Any:
    if isinstance(value, list):
        return tuple(_freeze(v) for v in value)
    if isinstance(value, dict):
        return tuple(sorted((k, _freeze(v)) for k, v in value.items()))
    return value


# -- glRenderMode's results: hit records and feedback buffers --------------------------------------
# A hit record is {"names", "near", "far"} (near and far as the 32-bit values GL stored); a feedback
# record a list of its token (an int) and its vertices {"vertex", "color", "texture"} (floats) or
# GL_PASS_THROUGH_TOKEN's value (a float). Names, tokens and counts must be equal; the numbers
# (depths, coordinates, colours) equal, or within what the second implementation differs by.

def _record_structure(value: Any) -> Any:
    """`value` with its numbers (hit depths, feedback floats) replaced by "#"."""
    if isinstance(value, dict):
        return {k: ("#" if k in ("near", "far") else _record_structure(v)) for k, v in value.items()}
    if isinstance(value, list):
        return [_record_structure(v) for v in value]
    return "#" if isinstance(value, float) else value


def _record_numbers(value: Any, out: dict) -> dict:
    """The numbers of `value` by kind: "depth" (hit depths, in units of 2^-32), "feedback"."""
    if isinstance(value, dict):
        for k, v in value.items():
            if k in ("near", "far") and isinstance(v, int):
                out["depth"].append(v)
            else:
                _record_numbers(v, out)
    elif isinstance(value, list):
        for v in value:
            _record_numbers(v, out)
    elif isinstance(value, float):
        out["feedback"].append(value)
    return out


def render_mode_records(outputs: list[dict]) -> list[dict]:
    """The glRenderMode results that carry hit records or feedback values."""
    return [r for r in outputs if r.get("call") == "glRenderMode" and isinstance(r.get("value"), list)]


def render_mode_difference(test: list[dict], ref: list[dict]) -> dict[str, Any] | None:
    """{"depth": largest hit-depth difference (2^-32 units), "feedback": largest feedback value
    difference} between two engines' glRenderMode records, or None when their structures differ
    (names, tokens or counts) or neither has any."""
    a, b = render_mode_records(test), render_mode_records(ref)
    if not a and not b:
        return None
    if [(r["index"], _freeze(_record_structure(r["value"]))) for r in a] != \
            [(r["index"], _freeze(_record_structure(r["value"]))) for r in b]:
        return None
    diff = {"depth": 0, "feedback": 0.0}
    for ra, rb in zip(a, b):
        na = _record_numbers(ra["value"], {"depth": [], "feedback": []})
        nb = _record_numbers(rb["value"], {"depth": [], "feedback": []})
        for kind in diff:
            for x, y in zip(na[kind], nb[kind]):
                if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
                    continue
                diff[kind] = max(diff[kind], abs(x - y)) if not (math.isnan(x) or math.isnan(y)) \
                    else math.inf
    return diff


def render_mode_comparison(test: list[dict], ref: list[dict], second: list[dict] | None) -> dict | None:
    """The hit records and feedback values of the engine under test against the reference, with
    the second engine's spread: {"records", "diff", "spread", "within"} (None: no records). `within`
    is False where the test's numbers differ by more than the spread (0 without a second engine)."""
    records = len(render_mode_records(ref))
    if not records and not render_mode_records(test):
        return None
    diff = render_mode_difference(test, ref)
    spread = render_mode_difference(second, ref) if second is not None else None
    allowed = spread or {"depth": 0, "feedback": 0.0}
    within = diff is not None and all(diff[k] <= allowed[k] for k in diff)
    return {"records": records, "diff": diff, "spread": spread, "within": within}


def outputs_match(test: list[dict], ref: list[dict]) -> bool:
    return [output_key(r) for r in comparable(test)] == [output_key(r) for r in comparable(ref)]


def output_rows(test: list[dict], ref: list[dict]) -> list[dict]:
    """The two output sequences aligned by call index, for showing side by side."""
    by_index: dict[Any, dict] = {}
    for side, records in (("test", test), ("ref", ref)):
        for r in comparable(records):
            row = by_index.setdefault(r.get("index"), {"index": r.get("index"), "call": r.get("call"),
                                                       "test": None, "ref": None})
            row[side] = r
    rows = sorted(by_index.values(), key=lambda r: (r["index"] is None, r["index"] or 0))
    for row in rows:
        t, f = row["test"], row["ref"]
        row["match"] = t is not None and f is not None and output_key(t) == output_key(f)
    return rows


def describe_output(record: dict | None) -> str:
    if record is None:
        return "(nothing)"
    if "raised" in record:
        message = record.get("message")
        return f"raised {record['raised']}" + (f": {message}" if message else "")
    return repr(record.get("value"))


# ---------------------------------------------------------------------------------------------
# the pass rule

def check_rule(metrics: dict[str, Any], rule: dict[str, float], compare_depth: bool = True) -> list[str]:
    """Reasons `metrics` breaks `rule` (empty when it passes).

    A rule maps metric names to thresholds: upper bounds, except for the metrics in LOWER_BOUND.
    The depth threshold applies only where the scene compares depth and both engines drew.
    """
    reasons = []
    for key, limit in rule.items():
        if key.startswith("depth") and not compare_depth:
            continue
        value = metrics.get(key)
        if value is None:
            if key.startswith("depth"):
                continue      # no depth read back, or nothing drawn by both: nothing to compare
            reasons.append(f"{key} not measured")
            continue
        if isinstance(value, float) and math.isnan(value):
            reasons.append(f"{key} is NaN")
        elif key in LOWER_BOUND and value < limit:
            reasons.append(f"{key} {format_value(value)} < {format_value(limit)}")
        elif key not in LOWER_BOUND and value > limit:
            reasons.append(f"{key} {format_value(value)} > {format_value(limit)}")
    return reasons


def rule_text(rule: dict[str, float]) -> str:
    parts = []
    for key, limit in rule.items():
        parts.append(f"{key} {'>=' if key in LOWER_BOUND else '<='} {format_value(limit)}")
    return ", ".join(parts)


def format_value(value: Any) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        value = float(value)
        if math.isnan(value):
            return "nan"
        if value == 0:
            return "0"
        if abs(value) < 0.001:
            return f"{value:.2e}"
        return f"{value:.4f}".rstrip("0").rstrip(".")
    return str(value)


# ---------------------------------------------------------------------------------------------
# helpers

def _rgb(image: np.ndarray) -> np.ndarray:
    image = np.asarray(image)
    if image.ndim == 2:
        image = image[..., None]
    if image.shape[-1] == 1:
        image = np.repeat(image, 3, axis=-1)
    return np.ascontiguousarray(image[..., :3])


def _check_pair(a: np.ndarray, b: np.ndarray) -> None:
    if a.shape != b.shape:
        raise ValueError(f"images differ in shape: {a.shape} against {b.shape}")
