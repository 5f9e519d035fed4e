"""Speed against error: every scene under each of softrender's speed/accuracy settings.

`python -m conformance run --sweep` runs the matrix, then this: per scene, one after another so
that every timing of the scene is taken under the same load, llvmpipe (the reference: its picture
and its time), softpipe (the other real implementation) and softrender under each setting of
SETTINGS (Context options, softrender/state/accuracy.py). Each render is compared with llvmpipe's
picture by conformance.metrics.compare, the matrix's own comparison, and timed as the matrix times
(median of `repeat` replays after the compared one). A point is (scene, setting): the time ratio
to llvmpipe and the error metrics. Per setting the points aggregate to the median ratio and the
mean error over the scenes; the Pareto front is softrender's settings that no other setting is
at least as fast and as exact as, with one of the two strictly (softpipe is shown beside it, not
in it: it is another implementation, not a choice softrender offers).
"""
from __future__ import annotations

import math
import statistics
from pathlib import Path
from typing import Callable, Iterable

from . import metrics, runner

# name -> softrender Context options; "exact" (the defaults) first
SETTINGS: dict[str, dict] = {
    "exact": {},
    "affine": {"perspective": False},
    "float64-planes": {"color_planes": "float64"},
    "per-pixel-lighting": {"lighting_rate": "pixel"},
    "affine+float64": {"perspective": False, "color_planes": "float64"},
}
SECOND = "softpipe"          # the second real implementation's points, under its own name
METRICS = ("frac_gt1", "flip", "max_diff")   # the error axes of the chart


def choose(names: Iterable[str] | None) -> dict[str, dict]:
    """The settings named (all by default); "exact" is always kept: the others are read against it."""
    if not names:
        return dict(SETTINGS)
    unknown = [n for n in names if n not in SETTINGS]
    if unknown:
        raise ValueError(f"unknown sweep setting(s) {', '.join(unknown)}; known: {', '.join(SETTINGS)}")
    return {n: SETTINGS[n] for n in SETTINGS if n == "exact" or n in names}


def point(result: runner.SceneResult, setting: str, run: runner.EngineRun, ref: runner.EngineRun) -> dict:
    """One (scene, setting) point: time ratio to the reference and the errors against its picture."""
    out = {"scene": result.name, "feature": result.feature, "setting": setting, "engine": run.engine,
           "ms": run.median_ms, "reference_ms": ref.median_ms, "ratio": None, "error": None}
    if run.median_ms is not None and ref.median_ms:
        out["ratio"] = run.median_ms / ref.median_ms
    if not run.ok:
        out["error"] = run.error
    elif run.color.shape != ref.color.shape:
        out["error"] = f"read back {run.color.shape}, the reference {ref.color.shape}"
    else:
        compared = metrics.compare(run.color, ref.color, run.depth, ref.depth, result.clear_depth)
        out.update({k: _finite(compared.metrics[k]) for k in METRICS + ("frac_gt8", "depth_max_diff")})
    return out


def _finite(value):
    """JSON has no NaN: a metric that is not a finite number is None (not measured)."""
    return value if value is None or math.isfinite(value) else None


def sweep_scene(result: runner.SceneResult, pool, out_dir: Path, settings: dict[str, dict],
                repeat: int) -> list[dict]:
    """The scene's points: its reference and softpipe rendered again and every setting, in turn."""
    raw = out_dir / "raw"
    name, path = result.name, result.trace_path

    def rendered(engine, tag, options=None):
        return runner.render(pool, engine, path, raw / f"{name}.sweep-{tag}.npz", repeat, options)

    ref = rendered(result.reference, result.reference)
    if not ref.ok:
        return []
    points = [point(result, SECOND, rendered(result.second, result.second), ref)]
    for setting, options in settings.items():
        points.append(point(result, setting, rendered(result.test_engine, setting, options), ref))
    return points


def run_sweep(results: list[runner.SceneResult], out_dir: str | Path, pool, settings: dict[str, dict] | None = None,
              repeat: int = 3, progress: Callable[[str], None] | None = None) -> dict:
    """Every scene that was recorded and drawn by the reference, under every setting: summary()."""
    settings = dict(SETTINGS) if settings is None else settings
    out_dir = Path(out_dir)
    points: list[dict] = []
    chosen = [r for r in results if r.trace_path is not None and r.reference_fault is None
              and r.runs.get(r.reference) is not None and r.runs[r.reference].ok]
    for k, result in enumerate(chosen):
        if progress:
            progress(f"sweep {k + 1}/{len(chosen)}: {result.name}")
        points.extend(sweep_scene(result, pool, out_dir, settings, repeat))
    return summary(points, settings)


# ---------------------------------------------------------------------------------------------
# the numbers

def aggregate(points: list[dict], setting: str) -> dict:
    """A setting's points summed up: the median time ratio, the mean of each error metric (the
    largest max_diff too), and how many scenes differ from the exact setting's picture."""
    mine = [p for p in points if p["setting"] == setting]
    ratios = [p["ratio"] for p in mine if p.get("ratio")]
    row = {"setting": setting, "scenes": len(mine), "failed": sum(1 for p in mine if p.get("error")),
           "median_ratio": statistics.median(ratios) if ratios else None,
           "geomean_ratio": math.exp(statistics.fmean(math.log(r) for r in ratios)) if ratios else None}
    for key in METRICS:
        values = [p[key] for p in mine if p.get(key) is not None]
        row[f"mean_{key}"] = statistics.fmean(values) if values else None
    diffs = [p["max_diff"] for p in mine if p.get("max_diff") is not None]
    row["worst_max_diff"] = max(diffs) if diffs else None
    return row


def pareto(rows: list[dict], error_key: str, ratio_key: str = "median_ratio") -> list[str]:
    """The settings on the Pareto front of (time ratio, error), fastest first: no other row is at
    least as fast and as exact with one of the two strictly."""
    usable = [r for r in rows if r.get(ratio_key) is not None and r.get(error_key) is not None]

    def dominated(a):
        return any(b[ratio_key] <= a[ratio_key] and b[error_key] <= a[error_key]
                   and (b[ratio_key] < a[ratio_key] or b[error_key] < a[error_key]) for b in usable)
    front = [r for r in usable if not dominated(r)]
    return [r["setting"] for r in sorted(front, key=lambda r: (r[ratio_key], r[error_key]))]


def summary(points: list[dict], settings: dict[str, dict]) -> dict:
    """What summary.json carries under "sweep" and the report draws."""
    names = list(settings) + [SECOND]
    rows = [aggregate(points, name) for name in names]
    features = {}
    for feature in sorted({p["feature"] for p in points}):
        mine = [p for p in points if p["feature"] == feature]
        frows = [aggregate(mine, name) for name in names]
        features[feature] = {"rows": frows, "front": _fronts(frows)}
    return {"settings": settings, "second": SECOND, "metrics": list(METRICS), "points": points,
            "aggregate": rows, "front": _fronts(rows), "features": features}


def _fronts(rows: list[dict]) -> dict[str, list[str]]:
    """Per error metric, the front of softrender's settings (softpipe's row left out)."""
    own = [r for r in rows if r["setting"] != SECOND]
    return {m: pareto(own, f"mean_{m}") for m in METRICS}
