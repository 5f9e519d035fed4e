"""The matrix's results as one HTML page, a summary.json for tools, and a table for the terminal.

Layout of a report directory:

    index.html                 summary by feature (worst first), then every scene (worst first)
    summary.json               the numbers, in the shape documented in README.md
    img/<scene>.<kind>.png     llvmpipe, softrender, softpipe (each distinct picture once), diff
                               (heat map), flip (FLIP map)
    traces/<scene>.jsonl.gz    the recorded trace, compressed (written by the runner)
    raw/<scene>.<engine>.npz   the read-back colour and depth of failing scenes (all with
                               --keep-arrays; written by the runner)

Images are stored upright (GL's row 0 is the bottom row) at the framebuffer's own size; the page
shows them enlarged by a whole factor to at least IMAGE_MIN_PX, pixelated (nearest neighbour), so
a 64x64 framebuffer is big enough to see single pixels. (Enlarged files took 2-3 times the bytes.)
"""
from __future__ import annotations

import datetime as _dt
import html
import json
import math
import platform
from pathlib import Path
from typing import Any, Iterable

import numpy as np

from . import metrics, sweep_report
from .runner import SceneResult, mesa_info
from .scenes import DEFAULT_FRAMEBUFFER

IMAGE_MIN_PX = 256
DIFF_TICKS = (0, 1, 2, 4, 8, 16, 32, 64, 128, 255)


# ---------------------------------------------------------------------------------------------
# images

def scale_factor(height: int, width: int, min_px: int = IMAGE_MIN_PX) -> int:
    """Whole-number enlargement that brings the larger side to at least `min_px`."""
    return max(1, math.ceil(min_px / max(1, height, width)))


def upright(image: np.ndarray) -> np.ndarray:
    """GL reads rows bottom-up; image files list them top-down."""
    return np.ascontiguousarray(image[::-1])


def enlarge(image: np.ndarray, factor: int) -> np.ndarray:
    if factor <= 1:
        return image
    return np.repeat(np.repeat(image, factor, axis=0), factor, axis=1)


def save_png(image: np.ndarray, path: str | Path, factor: int = 1, flip_rows: bool = True) -> Path:
    """Write an (H, W, 3|4) uint8 GL-order image as an upright RGB PNG."""
    from PIL import Image

    image = np.asarray(image)
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=-1)
    image = image[..., :3].astype(np.uint8)
    if flip_rows:
        image = upright(image)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(enlarge(image, factor)), "RGB").save(path)
    return path


def _colormap(name: str, values: np.ndarray) -> np.ndarray:
    from matplotlib import colormaps

    rgba = colormaps[name](np.clip(values, 0.0, 1.0))
    return (rgba[..., :3] * 255.0 + 0.5).astype(np.uint8)


def diff_level(diff: np.ndarray | int) -> np.ndarray:
    """Heat-map position of a channel difference: logarithmic, so 1 and 2 stand out from 0."""
    return np.log2(1.0 + np.asarray(diff, dtype=np.float64)) / 8.0


def diff_heatmap(diff: np.ndarray) -> np.ndarray:
    """(H, W) channel differences -> (H, W, 3) inferno colours; exactly equal pixels are black."""
    out = _colormap("inferno", diff_level(diff))
    out[diff == 0] = 0
    return out


def flip_heatmap(flip_map: np.ndarray) -> np.ndarray:
    return _colormap("magma", flip_map)


def diff_colour_hex(value: int) -> str:
    if value == 0:
        return "#000000"
    r, g, b = _colormap("inferno", diff_level(np.array([value])))[0]
    return f"#{r:02x}{g:02x}{b:02x}"


def write_images(result: SceneResult, img_dir: Path) -> dict[str, str]:
    """Write the scene's PNGs; returns kind -> path relative to the report directory."""
    written: dict[str, str] = {}
    runs = result.runs
    shapes = [r.color.shape for r in runs.values() if r.ok and r.color is not None]
    if not shapes:
        return written
    # the reference first: an engine whose picture is the same (RGB: what a PNG shows) takes its
    # file instead of a copy of it
    saved: list[tuple[np.ndarray, str]] = []
    for engine in dict.fromkeys([result.reference, result.test_engine, result.second]):
        run = runs.get(engine)
        if run is not None and run.ok and run.color is not None:
            rgb = run.color[..., :3]
            same = [path for image, path in saved if image.shape == rgb.shape and np.array_equal(image, rgb)]
            if same:
                written[engine] = same[0]
                continue
            name = f"{result.name}.{engine}.png"
            save_png(run.color, img_dir / name)
            written[engine] = f"img/{name}"
            saved.append((rgb, written[engine]))
    if result.comparison is not None:
        save_png(diff_heatmap(result.comparison.diff), img_dir / f"{result.name}.diff.png")
        written["diff"] = f"img/{result.name}.diff.png"
        save_png(flip_heatmap(result.comparison.flip_map), img_dir / f"{result.name}.flip.png")
        written["flip"] = f"img/{result.name}.flip.png"
    return written


# ---------------------------------------------------------------------------------------------
# summary.json

def _num(value: Any) -> Any:
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        value = float(value)
        return value if math.isfinite(value) else None
    return value


def scene_summary(result: SceneResult, images: dict[str, str] | None = None) -> dict:
    m = result.comparison.metrics if result.comparison else {}
    s = result.spread.metrics if result.spread else {}
    test, ref, second = (result.runs.get(e) for e in (result.test_engine, result.reference, result.second))
    errors = {}
    if result.error:
        errors["record"] = result.error
    for run in result.runs.values():
        if not run.ok:
            errors[run.engine] = run.error
    return {
        "scene": result.name,
        "feature": result.feature,
        "pass": bool(result.passed),
        "verdict": result.verdict,
        "ssim": _num(m.get("ssim")),
        "flip": _num(m.get("flip")),
        "frac_gt1": _num(m.get("frac_gt1")),
        "frac_gt8": _num(m.get("frac_gt8")),
        "frac_exact": _num(m.get("frac_exact")),
        "max_diff": _num(m.get("max_diff")),
        "alpha_max_diff": _num(m.get("alpha_max_diff")),
        "depth_max_diff": _num(m.get("depth_max_diff")) if result.scene.compare_depth else None,
        "depth_covered": _num(m.get("depth_covered")),
        "spread": {"ssim": _num(s.get("ssim")), "frac_gt1": _num(s.get("frac_gt1")),
                   "frac_gt8": _num(s.get("frac_gt8")), "max_diff": _num(s.get("max_diff")),
                   "depth_max_diff": _num(s.get("depth_max_diff"))},
        "softrender_ms": test.median_ms if test else None,
        "llvmpipe_ms": ref.median_ms if ref else None,
        "softpipe_ms": second.median_ms if second else None,
        "outputs_match": result.outputs_match,
        "render_mode": getattr(result, "render_mode", None),
        "rule": dict(result.scene.rule),
        "compare_depth": result.scene.compare_depth,
        "rule_reason": result.scene.reason or None,
        "known_deviation": result.scene.known_deviation or None,
        "lighting_model": getattr(result.scene, "lighting_model", "opengl"),
        "framebuffer": dict(getattr(result.scene, "framebuffer", DEFAULT_FRAMEBUFFER)),
        "reference_platform": ref.info.get("platform") if ref else None,
        "reasons": list(result.reasons),
        "errors": errors,
        "size": [result.scene.width, result.scene.height],
        "trace": trace_link(result),
        "images": images or {},
        "twin": _twin_summary(result),
        "bisect": bisect_command(result, "."),
        "bisect_result": result.bisect,
        "profile": test.profile if test else None,
        "arrays": dict(result.arrays),
    }


def bisect_command(result: SceneResult, out_dir: str = "report") -> str | None:
    """For a failing scene, the command that finds the first call after which the engine under
    test and the reference part, judged as the default rule judges (channel differences of 1 and the
    rule's depth difference agree; depth left out where the scene does not compare it)."""
    if result.passed or result.trace_path is None:
        return None
    from .bisect import command, scene_tolerance

    trace = trace_link(result) if out_dir == "." else f"{out_dir}/{trace_link(result)}"
    return command(trace, result.test_engine, result.reference, *scene_tolerance(result.scene))


def _bisect_html(result: SceneResult, out_dir: str) -> str:
    """Where a failing scene's engines part: the bisect command, and its result under run --bisect."""
    found = result.bisect
    text = (f"<p>Where it starts: <code>{_e(bisect_command(result, out_dir))}</code> prints the first call "
            f"after which {_e(result.test_engine)} and {_e(result.reference)} differ and the state the call "
            "touches, and writes both images at that call.</p>")
    if not found:
        return text
    if found.get("error"):
        return text + f"<p>Bisect failed: {_e(found['error'])}</p>"
    if found.get("index") is None:
        return text + ("<p>Bisect: the engines never differ at the cuts it looked at (with the default rule's "
                       "tolerances).</p>")
    rows = "".join(f"<li><code>{_e(r['query'])}</code>: {_e(result.test_engine)} {_e(r['test'])}, "
                   f"{_e(result.reference)} {_e(r['ref'])}</li>" for r in found.get("state", []) if not r["equal"])
    figures = "".join(f'<figure><img class="px" src="{_e(path)}" alt="{_e(kind)}">'
                      f"<figcaption>{_e(kind)} at the call</figcaption></figure>"
                      for kind, path in found.get("images", {}).items())
    return (text + f"<p>First divergent call: <b>#{found['index']} <code>{_e(found['call'])}</code></b>; after it "
            f"{_e(found['difference'])} ({found['replays']} prefix replays).</p>"
            + (f"<ul>{rows}</ul>" if rows else "") + (f'<div class="images">{figures}</div>' if figures else ""))


def trace_link(result: SceneResult) -> str | None:
    """The scene's trace relative to the report directory (traces/<scene>.jsonl.gz)."""
    if not result.trace_path:
        return None
    return f"traces/{Path(result.trace_path).name}"


def _twin_summary(result: SceneResult) -> dict | None:
    """The scene's twin (Scene.twin: a Phong scene drawn Gouraud-shaded) against the reference's
    picture of the scene, with its timing; None for a scene without one."""
    if result.twin is None:
        return None
    m = result.twin.get("metrics") or {}
    return {"name": result.twin.get("name"), "error": result.twin.get("error"),
            "ms": _num(result.twin.get("ms")), "trace": result.twin.get("trace"),
            **{k: _num(m.get(k)) for k in ("ssim", "flip", "frac_gt1", "frac_gt8", "max_diff")}}


def _twins_html(results: list[SceneResult]) -> list[str]:
    """Phong beside Gouraud: per scene with a twin, the twin's error against the reference's
    picture of the scene (what the scene's mode buys) and the timings of both."""
    rows = [r for r in results if r.twin is not None]
    if not rows:
        return []
    out = ['<h2>Phong beside Gouraud</h2><p>Each scene with a twin (the same calls with GL_SMOOTH in '
           'place of GL_PHONG_WIN), drawn by the engine under test, against the reference\'s Phong '
           'picture (Mesa running the GLSL reference program): the error per-vertex lighting makes, '
           'and what each costs.</p>',
           '<table><tr><th>scene</th><th>Phong frac_gt1</th><th>Phong max_diff</th>'
           '<th>Gouraud frac_gt1</th><th>Gouraud frac_gt8</th><th>Gouraud max_diff</th><th>Gouraud flip</th>'
           f'<th>{_e(rows[0].test_engine)} Phong ms</th><th>{_e(rows[0].test_engine)} Gouraud ms</th>'
           f'<th>{_e(rows[0].reference)} Phong ms</th></tr>']
    for r in rows:
        t = _twin_summary(r)
        test, ref = r.runs.get(r.test_engine), r.runs.get(r.reference)
        if t["error"]:
            out.append(f'<tr class="bad"><td><a href="#{_e(r.name)}">{_e(r.name)}</a></td>'
                       f'<td colspan="9" class="l">twin failed: {_e(_shorten(t["error"], 200))}</td></tr>')
            continue
        out.append(f'<tr><td><a href="#{_e(r.name)}">{_e(r.name)}</a></td><td>{_fmt(r.metric("frac_gt1"))}</td>'
                   f'<td>{_fmt(r.metric("max_diff"))}</td><td>{_fmt(t["frac_gt1"])}</td>'
                   f'<td>{_fmt(t["frac_gt8"])}</td><td>{_fmt(t["max_diff"])}</td><td>{_fmt(t["flip"])}</td>'
                   f'<td>{_fmt(test.median_ms if test else None)}</td><td>{_fmt(t["ms"])}</td>'
                   f'<td>{_fmt(ref.median_ms if ref else None)}</td></tr>')
    out.append("</table>")
    return out


def summary(results: list[SceneResult], extra: dict | None = None,
            images: dict[str, dict] | None = None) -> dict:
    images = images or {}
    first = results[0] if results else None
    out = {
        "mesa": mesa_info(results),
        "test_engine": first.test_engine if first else None,
        "reference": first.reference if first else None,
        "second": first.second if first else None,
        "generated": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "host": {"python": platform.python_version(), "machine": platform.machine(),
                 "system": platform.platform()},
        "totals": {"scenes": len(results), "passed": sum(r.passed for r in results),
                   "failed": sum(not r.passed for r in results),
                   "reference_faults": sum(r.reference_fault is not None for r in results)},
        "scenes": [scene_summary(r, images.get(r.name)) for r in results],
        "exactness": exactness(results),
        "fragment_keys": fragment_key_use(results),
    }
    test_infos = [r.runs[r.test_engine].info for r in results
                  if r.test_engine in r.runs and r.runs[r.test_engine].info]
    if test_infos:
        out["test_engine_info"] = test_infos[0]
    out.update(extra or {})
    return out


# ---------------------------------------------------------------------------------------------
# exactness: bit-identical pixels against the reference

def exactness(results: Iterable[SceneResult]) -> dict:
    """Of every scene compared with the reference: the pixels bit-identical in all channels,
    overall, and the scenes where every pixel is."""
    compared = [r.comparison.metrics for r in results if r.comparison is not None]
    pixels = sum(m["pixels"] for m in compared)
    exact = sum(m["exact_pixels"] for m in compared)
    exact_scenes = sum(m["exact_pixels"] == m["pixels"] for m in compared)
    return {"pixels": pixels, "exact_pixels": exact, "frac_exact_pixels": exact / pixels if pixels else None,
            "scenes_compared": len(compared), "scenes_exact": exact_scenes,
            "frac_exact_scenes": exact_scenes / len(compared) if compared else None}


def _exactness_text(data: dict) -> str:
    if not data.get("scenes_compared"):
        return "no scene compared"
    return (f"{100.0 * data['frac_exact_pixels']:.3f}% of {data['pixels']:,} compared pixels bit-identical "
            f"(every channel); {data['scenes_exact']} of {data['scenes_compared']} scenes bit-identical "
            f"({100.0 * data['frac_exact_scenes']:.1f}%)")


def _exact_cell(result: SceneResult) -> str:
    """A scene's bit-identical share as a percentage; "all" when every pixel is."""
    m = result.comparison.metrics if result.comparison else None
    if m is None:
        return "-"
    if m["exact_pixels"] == m["pixels"]:
        return "all"
    return f"{100.0 * m['frac_exact']:.2f}%"


# ---------------------------------------------------------------------------------------------
# the pipeline a scene ran: softrender.frame_profile's figures of one frame

STAGE_LABELS = {"vertex": "vertex", "clip_assembly": "clip/assembly", "raster_fragment": "raster+fragment",
                "api_other": "API/other"}


def fragment_key_use(results: Iterable[SceneResult]) -> dict:
    """Per rasterizer path, each fragment key (for triangles: a compiled kernel variant) and the
    scenes whose profiled frame used it."""
    use: dict[str, dict[str, list[str]]] = {}
    for r in results:
        test = r.runs.get(r.test_engine)
        for path, keys in ((test.profile or {}).get("fragment_keys", {}) if test else {}).items():
            for key in keys:
                use.setdefault(path, {}).setdefault(key, []).append(r.name)
    return {path: dict(sorted(keys.items(), key=lambda item: (-len(item[1]), item[0])))
            for path, keys in use.items()}


def _split_cell(result: SceneResult) -> str:
    """The profiled frame's time per stage, compact: "V 12 C 3 R 61 A 24 % / 4.1 ms"."""
    test = result.runs.get(result.test_engine)
    profile = test.profile if test else None
    total = (profile or {}).get("total_ms") or 0.0
    if total <= 0:
        return ""
    shares = " ".join(f"{stage[0].upper()} {100.0 * ms / total:.0f}" for stage, ms in profile["ms"].items())
    return f"{shares} % / {total:.1f} ms"


def stage_split_text(profile: dict) -> str:
    """"vertex 12%, clip/assembly 3%, raster+fragment 61%, API/other 24% of 4.10 ms"."""
    total = profile.get("total_ms") or 0.0
    if total <= 0:
        return "no time measured"
    parts = [f"{STAGE_LABELS.get(stage, stage)} {100.0 * ms / total:.0f}%" for stage, ms in profile["ms"].items()]
    return ", ".join(parts) + f" of {total:.2f} ms"


def _profile_summary_text(profile: dict) -> str:
    paths = profile.get("paths") or {}
    drawn = ", ".join(f"{path}: {v['primitives']:,}" for path, v in paths.items()) or "nothing drawn"
    batches = profile.get("batches") or {}
    n = batches.get("batches", 0)
    lit = [f"{name[len('lighting_'):].replace('_', ' ')} {count}" for name, count in batches.items()
           if name.startswith("lighting_")]
    ran = [f"{name.replace('_', ' ')} {batches[name]}" for name in ("textured", "fog", "clipped", "polygon_mode")
           if batches.get(name)]
    kernels = len((profile.get("fragment_keys") or {}).get("triangles", {}))
    return (f"{drawn}; {n} batches (lighting: {', '.join(lit) or '-'}"
            f"{'; ' + ', '.join(ran) if ran else ''}); {kernels} triangle kernel variant(s)")


def _profile_html(result: SceneResult) -> str:
    """The scene's profiled frame on the engine under test: what ran and how its time split."""
    test = result.runs.get(result.test_engine)
    profile = test.profile if test else None
    if not profile:
        return ""
    rows = ['<table class="profile"><tr><th class="l">path</th><th>calls</th><th>primitives</th>'
            '<th class="l">fragment keys (calls)</th></tr>']
    keys = profile.get("fragment_keys") or {}
    for path, v in (profile.get("paths") or {}).items():
        key_text = "; ".join(f"{k} ({n})" for k, n in (keys.get(path) or {}).items())
        rows.append(f'<tr><td class="l">{_e(path)}</td><td>{v["calls"]}</td><td>{v["primitives"]:,}</td>'
                    f'<td class="l"><code>{_e(key_text)}</code></td></tr>')
    rows.append("</table>")
    stages = "".join(f"<tr><td>{_e(STAGE_LABELS.get(stage, stage))}</td><td>{ms:.3f}</td></tr>"
                     for stage, ms in profile["ms"].items())
    return (f'<details class="profile"><summary>Pipeline ({_e(result.test_engine)}, one profiled frame): '
            f"{_e(_profile_summary_text(profile))}; time: {_e(stage_split_text(profile))}</summary>"
            + "".join(rows) + f'<table class="profile"><tr><th>stage</th><th>ms</th></tr>{stages}</table>'
            f"<p>{profile.get('vertices', 0):,} vertices; batches: "
            f"<code>{_e(json.dumps(profile.get('batches') or {}))}</code></p></details>")


def _fragment_keys_html(results: list[SceneResult]) -> list[str]:
    """Every fragment key the profiled frames used, per path, with the scenes that used it."""
    use = fragment_key_use(results)
    if not use:
        return []
    out = ["<h2>Pipeline variants</h2><p>The fragment keys the engine under test drew with in each scene's "
           "profiled frame (a triangle key is a compiled kernel variant: only the operations it names are in "
           "its loop; lines, points and pixels take the key as values).</p>",
           '<table><tr><th class="l">path</th><th class="l">fragment key</th><th>scenes</th>'
           '<th class="l">first scenes</th></tr>']
    for path, keys in use.items():
        for key, scenes in keys.items():
            shown = ", ".join(f'<a href="#{_e(n)}">{_e(n)}</a>' for n in scenes[:4])
            out.append(f'<tr><td class="l">{_e(path)}</td><td class="l"><code>{_e(key)}</code></td>'
                       f'<td>{len(scenes)}</td><td class="l">{shown}{" ..." if len(scenes) > 4 else ""}</td></tr>')
    out.append("</table>")
    return out


# ---------------------------------------------------------------------------------------------
# by feature

def features(results: Iterable[SceneResult]) -> list[dict]:
    """One row per feature, worst first: most failures, then the largest frac_gt1."""
    groups: dict[str, list[SceneResult]] = {}
    for r in results:
        groups.setdefault(r.feature, []).append(r)
    rows = []
    for feature, group in groups.items():
        worst = min(group, key=SceneResult.severity)
        fracs = [r.metric("frac_gt1") for r in group if r.metric("frac_gt1") is not None]
        diffs = [r.metric("max_diff") for r in group if r.metric("max_diff") is not None]
        spreads = [r.spread.metrics["frac_gt1"] for r in group if r.spread is not None]
        rows.append({"feature": feature, "scenes": len(group), "passed": sum(r.passed for r in group),
                     "worst_frac_gt1": max(fracs) if fracs else None,
                     "worst_max_diff": max(diffs) if diffs else None,
                     "worst_spread_frac_gt1": max(spreads) if spreads else None,
                     "worst_scene": worst.name, "complete": len(fracs) == len(group)})
    rows.sort(key=lambda r: (-(r["scenes"] - r["passed"]), -(r["worst_frac_gt1"] or 0.0), r["feature"]))
    return rows


def table(results: list[SceneResult]) -> str:
    """The summary table printed at the end of a run."""
    header = ("feature", "scenes", "passed", "worst frac_gt1", "worst max_diff", "spread frac_gt1",
              "worst scene")
    lines = [header]
    for row in features(results):
        lines.append((row["feature"], str(row["scenes"]), str(row["passed"]),
                      metrics.format_value(row["worst_frac_gt1"]),
                      metrics.format_value(row["worst_max_diff"]),
                      metrics.format_value(row["worst_spread_frac_gt1"]), row["worst_scene"]))
    passed = sum(r.passed for r in results)
    lines.append(("total", str(len(results)), str(passed), "", "", "", ""))
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    numeric = {1, 2, 3, 4, 5}

    def fmt(line):
        return "  ".join(cell.rjust(widths[i]) if i in numeric else cell.ljust(widths[i])
                         for i, cell in enumerate(line)).rstrip()
    out = [fmt(lines[0]), "  ".join("-" * w for w in widths)]
    out += [fmt(line) for line in lines[1:-1]]
    out += ["  ".join("-" * w for w in widths), fmt(lines[-1])]
    out += ["", f"exactness against {results[0].reference if results else 'the reference'}: "
                f"{_exactness_text(exactness(results))}"]
    faulted = [r for r in results if r.passed and r.reference_fault]
    if faulted:
        out.append("")
        out.append(f"{len(faulted)} scene(s) not compared: the reference crashed or hung on them "
                   f"({', '.join(f'{r.name}: {r.reference_fault}' for r in faulted)}); "
                   "the engine under test ran them without an exception")
    failed = [r for r in results if not r.passed]
    if failed:
        out.append("")
        out.append(f"{len(failed)} scene(s) failed:")
        for r in failed:
            reason = "; ".join(r.reasons) or "failed"
            out.append(f"  {r.name} [{r.feature}]: {_shorten(reason, 160)}")
    return "\n".join(out)


def _shorten(text: str, limit: int) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ---------------------------------------------------------------------------------------------
# index.html

CSS = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { margin: 0 0 .3em; } h2 { margin: 0; font-size: 1.15em; }
table { border-collapse: collapse; margin: .4em 0; }
th, td { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
th:first-child, td:first-child { text-align: left; }
td.l, th.l { text-align: left; }
.pass { color: #176317; font-weight: bold; } .fail { color: #b00020; font-weight: bold; }
.fault { color: #8a5a00; font-weight: bold; }
tr.bad td { background: #fde8ea; }
section.scene { border-top: 2px solid #999; padding: .8em 0; }
.images { display: flex; flex-wrap: wrap; gap: 10px; margin: .5em 0; }
figure { margin: 0; } figcaption { font-size: 12px; color: #555; }
img.px { image-rendering: pixelated; border: 1px solid #888; background: #777; }
.reasons { color: #b00020; } pre { background: #f4f4f4; padding: .4em; white-space: pre-wrap; }
.legend span { display: inline-block; min-width: 2.2em; text-align: center; color: #fff;
               font-size: 11px; padding: 1px 2px; }
.meta td { text-align: left; } .muted { color: #666; }
tr.mismatch td { background: #fde8ea; }
"""

# Marks the page once every image has loaded, so a headless browser can check that they render.
IMAGE_CHECK_JS = """
window.addEventListener('load', function () {
  var bad = [];
  for (var i = 0; i < document.images.length; i++) {
    var im = document.images[i];
    if (!im.complete || im.naturalWidth === 0) bad.push(im.getAttribute('src'));
  }
  document.body.setAttribute('data-images', String(document.images.length));
  document.body.setAttribute('data-broken-images', bad.join(' '));
  document.body.setAttribute('data-images-checked', bad.length ? 'broken' : 'ok');
});
"""


def _e(value: Any) -> str:
    return html.escape(str(value), quote=True)


def _fmt(value: Any) -> str:
    return _e(metrics.format_value(value))


METRIC_ROWS = ("ssim", "flip", "frac_exact", "frac_gt1", "frac_gt8", "max_diff", "alpha_max_diff", "depth_max_diff",
               "depth_covered", "depth_coverage_mismatch")


def _scene_html(result: SceneResult, images: dict[str, str], out_dir: str = "report") -> str:
    scene = result.scene
    status = _status_html(result)
    parts = [f'<section class="scene" id="{_e(result.name)}">',
             f'<h2>{status} {_e(result.name)} <span class="muted">[{_e(result.feature)}, '
             f'{scene.width}x{scene.height}]</span></h2>']
    if scene.description:
        parts.append(f"<p>{_e(scene.description)}</p>")
    parts.append(f"<p>Framebuffer: {_e(framebuffer_text(getattr(scene, 'framebuffer', DEFAULT_FRAMEBUFFER)))}"
                 f"{_reference_platform_note(result)}</p>")
    if scene.feature == "lighting":
        parts.append(f"<p>Lighting model: {_e(getattr(scene, 'lighting_model', 'opengl'))} "
                     "(OpenGL's equation, as Mesa computes it).</p>")
    if result.reasons:
        parts.append('<ul class="reasons">' + "".join(f"<li>{_e(r)}</li>" for r in result.reasons) + "</ul>")

    captions = {result.test_engine: result.test_engine, result.reference: result.reference,
                "diff": "difference (largest channel, log scale)", "flip": "FLIP error map",
                result.second: f"{result.second} (spread)"}
    figures = []
    size = _shown_size(result)
    for kind in dict.fromkeys([result.test_engine, result.reference, "diff", "flip", result.second]):
        if kind in images:
            caption = captions[kind]
            owner = [e for e in images if e != kind and images[e] == images[kind]
                     and images[e].endswith(f".{e}.png")]
            if owner:
                caption += f" (the same picture as {owner[0]}'s)"
            figures.append(f'<figure><img class="px" src="{_e(images[kind])}" alt="{_e(kind)}"{size}>'
                           f"<figcaption>{_e(caption)}</figcaption></figure>")
    if figures:
        parts.append('<div class="images">' + "".join(figures) + "</div>")

    test_m = result.comparison.metrics if result.comparison else {}
    spread_m = result.spread.metrics if result.spread else {}
    rows = [f'<tr><th>metric</th><th>{_e(result.test_engine)} vs {_e(result.reference)}</th>'
            f'<th>{_e(result.second)} vs {_e(result.reference)}</th><th class="l">rule</th></tr>']
    for key in METRIC_ROWS:
        limit = scene.rule.get(key)
        rule = ""
        if limit is not None and not (key.startswith("depth") and not scene.compare_depth):
            rule = f"{'&ge;' if key in metrics.LOWER_BOUND else '&le;'} {_fmt(limit)}"
        elif key == "depth_max_diff" and not scene.compare_depth:
            rule = "not compared"
        rows.append(f'<tr><td>{key}</td><td>{_fmt(test_m.get(key))}</td><td>{_fmt(spread_m.get(key))}</td>'
                    f'<td class="l">{rule}</td></tr>')
    for engine in dict.fromkeys([result.test_engine, result.reference, result.second]):
        run = result.runs.get(engine)
        ms = run.median_ms if run else None
        rows.append(f"<tr><td>{_e(engine)} ms (median of {len(run.ms) if run else 0})</td>"
                    f"<td>{_e('-' if ms is None else f'{ms:.2f}')}</td><td></td><td></td></tr>")
    parts.append("<table>" + "".join(rows) + "</table>")

    rule_line = f"Pass rule: {_e(metrics.rule_text(scene.rule))}"
    if not scene.compare_depth:
        rule_line += " (depth not compared)"
    rule_line += f"; outputs must equal {_e(result.reference)}'s."
    parts.append(f"<p>{rule_line}</p>")
    if scene.reason:
        parts.append(f"<p><b>Why the rule is loosened:</b> {_e(scene.reason)}</p>")
    if scene.known_deviation:
        parts.append(f"<p><b>Known deviation (not built as Mesa builds it):</b> {_e(scene.known_deviation)}</p>")
    trace = trace_link(result)
    if trace:
        parts.append(f'<p>Trace: <a href="{_e(trace)}">{_e(trace)}</a>'
                     f' (replay: <code>python -m conformance replay {_e(out_dir)}/{_e(trace)}'
                     f' --engine softrender --out {_e(result.name)}.png</code>)</p>')
    if not result.passed and result.trace_path:
        parts.append(_bisect_html(result, out_dir))
    if result.arrays:
        parts.append("<p>Arrays (colour and depth as read back, <code>numpy.load</code>): "
                     + ", ".join(f'<a href="{_e(p)}">{_e(p)}</a>' for p in result.arrays.values()) + "</p>")
    parts.append(_profile_html(result))
    parts.append(_render_mode_html(result))
    parts.append(_outputs_html(result))
    for run in result.runs.values():
        if not run.ok:
            parts.append(f"<p><b>{_e(run.engine)} failed:</b></p><pre>{_e(run.error)}</pre>")
    if result.error:
        parts.append(f"<pre>{_e(result.error)}</pre>")
    parts.append("</section>")
    return "\n".join(parts)


def _shown_size(result: SceneResult) -> str:
    """The width and height attributes that show a scene's images enlarged (scale_factor)."""
    shapes = [r.color.shape for r in result.runs.values() if r.ok and r.color is not None]
    if not shapes:
        return ""
    height, width = shapes[0][:2]
    factor = scale_factor(height, width)
    return f' width="{width * factor}" height="{height * factor}"'


def framebuffer_text(bits: dict) -> str:
    """A scene's framebuffer in words: "RGBA8, depth 24, stencil 8, no accumulation"."""
    parts = ["RGBA8" if bits.get("alpha") else "RGB8 (no alpha)"]
    for name, label in (("depth", "depth"), ("stencil", "stencil"), ("accum", "accumulation")):
        parts.append(f"{label} {bits[name]}" if bits.get(name) else f"no {label}")
    return ", ".join(parts)


def _reference_platform_note(result: SceneResult) -> str:
    """Where the reference context did not come from OSMesa (a framebuffer only EGL gives)."""
    ref = result.runs.get(result.reference)
    platform_ = ref.info.get("platform") if ref and ref.ok else None
    return f" (the reference context made on {_e(platform_)})" if platform_ and platform_ != "osmesa" else ""


def _status_html(result: SceneResult) -> str:
    verdict = result.verdict
    if verdict == "pass":
        return '<span class="pass">PASS</span>'
    if verdict == "fail":
        return '<span class="fail">FAIL</span>'
    return (f'<span class="fault">{_e(verdict.upper().replace("-", " "))}</span> '
            '<span class="muted">(the reference failed; the engine under test ran it cleanly)</span>')


def _render_mode_html(result: SceneResult) -> str:
    """Each glRenderMode's hit records or feedback values, engine beside engine (the reference,
    the engine under test, the second implementation), with the largest differences."""
    found = getattr(result, "render_mode", None)
    if not found:
        return ""
    engines = [e for e in (result.reference, result.test_engine, result.second) if e in result.runs]
    by_engine = {e: {r["index"]: r for r in metrics.render_mode_records(result.runs[e].outputs)}
                 for e in engines}
    indices = sorted({i for records in by_engine.values() for i in records})

    def shown(record):
        return "(nothing)" if record is None else _e(json.dumps(record.get("value"))[:4000])
    head = "".join(f'<th class="l">{_e(e)}</th>' for e in engines)
    lines = [f'<table class="records"><tr><th>call #</th>{head}</tr>']
    for index in indices:
        cells = "".join(f'<td class="l"><code>{shown(by_engine[e].get(index))}</code></td>' for e in engines)
        lines.append(f"<tr><td>{_e(index)}</td>{cells}</tr>")
    lines.append("</table>")

    def text(diff):
        return "structure differs" if diff is None else (
            f"hit depths {diff['depth']} (units of 2^-32), feedback values {diff['feedback']:g}")
    verdict = "within the spread" if found["within"] else "<b>beyond the spread</b>"
    return (f"<p>Hit records and feedback ({found['records']} glRenderMode results): "
            f"{_e(result.test_engine)} against {_e(result.reference)}: {_e(text(found['diff']))}; "
            f"{_e(result.second)} against {_e(result.reference)} (the spread): "
            f"{_e(text(found['spread']))}; {verdict}.</p>" + "".join(lines))


def _outputs_html(result: SceneResult) -> str:
    test, ref = result.runs.get(result.test_engine), result.runs.get(result.reference)
    if test is None or ref is None or not (test.outputs or ref.outputs):
        return ""
    rows = metrics.output_rows(test.outputs, ref.outputs)
    if not rows:
        return ""
    if result.outputs_match:
        return f"<p>Outputs: {len(rows)} query results and errors, all equal to {_e(ref.engine)}'s.</p>"
    lines = [f'<table><tr><th>call #</th><th class="l">call</th><th class="l">{_e(test.engine)}</th>'
             f'<th class="l">{_e(ref.engine)}</th></tr>']
    for row in rows:
        cls = "" if row["match"] else ' class="mismatch"'
        lines.append(f"<tr{cls}><td>{_e(row['index'])}</td><td class=\"l\">{_e(row['call'])}</td>"
                     f"<td class=\"l\">{_e(metrics.describe_output(row['test']))}</td>"
                     f"<td class=\"l\">{_e(metrics.describe_output(row['ref']))}</td></tr>")
    lines.append("</table>")
    return "<p><b>Outputs differ</b> (query results and glGetError values, side by side):</p>" + "".join(lines)


def _engine_info_text(engine_info: dict | None) -> str:
    if not engine_info:
        return ""
    return " (" + _e(", ".join(f"{k}: {v}" for k, v in engine_info.items())) + ")"


def _faults_text(totals: dict) -> str:
    faults = totals.get("reference_faults") or 0
    return (f" ({faults} of them not compared: the reference crashed or hung; see each scene)"
            if faults else "")


def index_html(results: list[SceneResult], images: dict[str, dict], info: dict,
               out_dir: str = "report", sections: tuple[str, ...] = ()) -> str:
    """The page; `sections`: further HTML sections after the scenes (the sweep's), linked from the top."""
    mesa = info.get("mesa") or {}
    totals = info.get("totals") or {}
    first = results[0] if results else None
    head = [
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
        "<title>softrender conformance report</title>",
        f"<style>{CSS}{sweep_report.CSS}</style>", f"<script>{IMAGE_CHECK_JS}{sweep_report.CHECK_JS}</script>",
        "</head><body>",
        "<h1>softrender conformance report</h1>",
        '<table class="meta">',
        f"<tr><th>reference</th><td>{_e(first.reference if first else '')}: "
        f"{_e(mesa.get('renderer') or 'unknown renderer')}, Mesa {_e(mesa.get('version') or 'unknown')}"
        f"{' (' + _e(mesa['gl_version']) + ')' if mesa.get('gl_version') else ''}"
        f"{', ' + _e(mesa['platform']) if mesa.get('platform') else ''}</td></tr>",
        f"<tr><th>engine under test</th><td>{_e(first.test_engine if first else '')}"
        f"{_engine_info_text(info.get('test_engine_info'))}</td></tr>",
        f"<tr><th>second implementation</th><td>{_e(first.second if first else '')} "
        "(spread between two real implementations; not a target)</td></tr>",
        f"<tr><th>generated</th><td>{_e(info.get('generated', ''))} on {_e((info.get('host') or {}).get('system', ''))}</td></tr>",
        f"<tr><th>result</th><td>{totals.get('passed', 0)} of {totals.get('scenes', 0)} scenes pass"
        f"{_faults_text(totals)}</td></tr>",
        f"<tr><th>exactness</th><td>{_e(_exactness_text(info.get('exactness') or {}))}</td></tr>",
        '<tr><th>real clients</th><td><a href="clients.html">clients.html</a>: PyOpenGL-Demo\'s GLUT programs '
        "(written by <code>python -m conformance clients</code>)</td></tr>",
        "</table>",
        "<p>Default pass rule: fraction of pixels whose largest channel difference exceeds 1 at most 0.001, "
        "exceeds 8 at most 0.0001, depth within 2 units (24-bit) where both engines drew, and every query "
        "result and glGetError value equal to the reference's. A scene may tighten the rule; a looser rule "
        "states its measured reason.</p>",
        '<p class="legend">Difference heat map: ' + "".join(
            f'<span style="background:{diff_colour_hex(v)};color:{"#000" if v >= 64 else "#fff"}">{v}</span>'
            for v in DIFF_TICKS)
        + " (largest channel difference; black: equal)</p>",
    ]
    feature_rows = ['<h2>By feature (worst first)</h2><table><tr><th>feature</th><th>scenes</th><th>passed</th>'
                    '<th>worst frac_gt1</th><th>worst max_diff</th><th>spread frac_gt1</th>'
                    '<th class="l">worst scene</th></tr>']
    for row in features(results):
        cls = ' class="bad"' if row["passed"] < row["scenes"] else ""
        feature_rows.append(
            f"<tr{cls}><td>{_e(row['feature'])}</td><td>{row['scenes']}</td><td>{row['passed']}</td>"
            f"<td>{_fmt(row['worst_frac_gt1'])}</td><td>{_fmt(row['worst_max_diff'])}</td>"
            f"<td>{_fmt(row['worst_spread_frac_gt1'])}</td>"
            f'<td class="l"><a href="#{_e(row["worst_scene"])}">{_e(row["worst_scene"])}</a></td></tr>')
    feature_rows.append("</table>")
    scene_rows = ['<h2>Scenes (worst first)</h2><p class="muted">bit-identical: the share of pixels equal to the '
                  'reference in every channel. Time split: the engine under test\'s profiled frame by stage, '
                  'V vertex (transform, lighting, texture coordinates, fog), C clip/assembly, R raster+fragment, '
                  'A API/other (the calls, state, batching, clears), in percent of the frame.</p>'
                  '<table><tr><th>scene</th><th class="l">feature</th>'
                  '<th class="l">result</th><th>bit-identical</th><th>frac_gt1</th><th>frac_gt8</th><th>max_diff</th>'
                  '<th>depth_max_diff</th><th>ssim</th><th>flip</th><th class="l">time split</th></tr>']
    for r in results:
        cls = ' class="bad"' if not r.passed else ""
        scene_rows.append(
            f'<tr{cls}><td><a href="#{_e(r.name)}">{_e(r.name)}</a></td><td class="l">{_e(r.feature)}</td>'
            f'<td class="l">{ {"pass": "pass", "fail": "FAIL"}.get(r.verdict, r.verdict)}</td>'
            f'<td>{_e(_exact_cell(r))}</td><td>{_fmt(r.metric("frac_gt1"))}</td>'
            f'<td>{_fmt(r.metric("frac_gt8"))}</td><td>{_fmt(r.metric("max_diff"))}</td>'
            f'<td>{_fmt(r.metric("depth_max_diff"))}</td><td>{_fmt(r.metric("ssim"))}</td>'
            f'<td>{_fmt(r.metric("flip"))}</td><td class="l">{_e(_split_cell(r))}</td></tr>')
    scene_rows.append("</table>")
    body = [_scene_html(r, images.get(r.name, {}), out_dir) for r in results]
    links = ['<p class="legend">Further down: <a href="#sweep">speed against error</a> '
             '(alone: <a href="sweep.html">sweep.html</a>)</p>'] if sections else []
    return "\n".join(head + links + feature_rows + scene_rows + _twins_html(results) + _fragment_keys_html(results)
                     + body + list(sections) + ["</body></html>"]) + "\n"


def report_size(out_dir: str | Path) -> dict[str, int]:
    """Bytes in a report directory by part: img, traces, raw, and the rest (the page, summary.json,
    other commands' files), with the total."""
    out_dir = Path(out_dir)
    sizes = dict.fromkeys(("img", "traces", "raw", "other"), 0)
    for path in out_dir.rglob("*"):
        if path.is_file():
            part = path.relative_to(out_dir).parts[0]
            sizes[part if part in sizes and part != "other" else "other"] += path.stat().st_size
    sizes["total"] = sum(sizes.values())
    return sizes


def size_text(sizes: dict[str, int]) -> str:
    """"3.20 MB: images 2.10, traces 0.90, arrays 0.10, page and the rest 0.10"."""
    mb = {k: v / 1e6 for k, v in sizes.items()}
    return (f"{mb['total']:.2f} MB: images {mb['img']:.2f}, traces {mb['traces']:.2f}, "
            f"arrays {mb['raw']:.2f}, page and the rest {mb['other']:.2f}")


def write_report(results: list[SceneResult], out_dir: str | Path, extra: dict | None = None,
                 sweep: dict | None = None) -> dict:
    """Write index.html, summary.json and the images; returns the summary. `sweep`: the numbers
    of conformance.sweep.run_sweep, which summary.json carries as "sweep", index.html draws and
    sweep.html holds alone."""
    out_dir = Path(out_dir)
    img_dir = out_dir / "img"
    img_dir.mkdir(parents=True, exist_ok=True)
    results = sorted(results, key=SceneResult.severity)
    images = {r.name: write_images(r, img_dir) for r in results}
    data = summary(results, extra, images)
    sections = ()
    if sweep is not None:
        data["sweep"] = sweep
        sections = (sweep_report.section(sweep),)
        sweep_report.write(sweep, out_dir, CSS)
    (out_dir / "summary.json").write_text(json.dumps(data, indent=1, allow_nan=False) + "\n")
    (out_dir / "index.html").write_text(index_html(results, images, data, str(out_dir), sections))
    return data
