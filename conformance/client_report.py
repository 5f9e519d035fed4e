"""The real-client section of the report: DIR/clients.html, DIR/clients.json and the frames as PNGs.

One row per program, failures first: what it gave on each engine, the first frame that breaks the
default rule, and for a program that cannot run, why (Mesa failed too, the open issue it needs, or
softrender's error naming the call). The table is the to-do list of what remains.
"""
from __future__ import annotations

import json
import time
from pathlib import Path

from . import metrics
from .clients import DEMO_VERSION, NEEDS, ClientResult, slug_of
from .report import CSS, IMAGE_CHECK_JS, _e, _fmt, diff_heatmap, save_png, scale_factor
from .scenes import DEFAULT_RULE

ORDER = {"differs": 0, "softrender-error": 1, "needs": 2, "mesa-failed": 3, "not-available": 4, "pass": 5}
LABEL = {"pass": "pass", "differs": "FAIL: differs", "softrender-error": "FAIL: softrender error",
         "needs": "needs another issue", "mesa-failed": "Mesa failed too", "not-available": "not available"}


def ordered(results: list[ClientResult]) -> list[ClientResult]:
    return sorted(results, key=lambda r: (ORDER[r.verdict], r.client.path))


def summary(results: list[ClientResult]) -> dict:
    counts: dict[str, int] = {}
    for r in results:
        counts[r.verdict] = counts.get(r.verdict, 0) + 1
    return {
        "demo": f"PyOpenGL-Demo {DEMO_VERSION}",
        "rule": DEFAULT_RULE,
        "counts": counts,
        "programs": [{
            "program": r.client.path, "verdict": r.verdict, "reason": r.reason, "call": r.call,
            "expected": r.client.expected, "first_diff": r.first_diff,
            "frames": [{k: metrics.format_value(v) for k, v in row.items()} for row in r.frame_metrics],
            "seconds": {run.engine: round(run.seconds, 1) for run in (r.test, r.ref) if run},
        } for r in ordered(results)],
    }


def write_frames(result: ClientResult, img_dir: Path, rel: str) -> list[dict[str, str]]:
    """PNGs of each frame on both engines and their difference; paths relative to the report."""
    out = []
    test = result.test.frames if result.test is not None else []
    ref = result.ref.frames if result.ref is not None else []
    count = max(len(test), len(ref))
    for i in range(count):
        row: dict[str, str] = {}
        for kind, frames in (("softrender", test), ("llvmpipe", ref)):
            if i < len(frames):
                f = scale_factor(*frames[i].shape[:2])
                save_png(frames[i], img_dir / f"{i}_{kind}.png", f)
                row[kind] = f"{rel}/{i}_{kind}.png"
        if i < min(len(test), len(ref)) and test[i].shape == ref[i].shape:
            diff = metrics.channel_diff(test[i], ref[i])
            save_png(diff_heatmap(diff), img_dir / f"{i}_diff.png", scale_factor(*diff.shape))
            row["difference"] = f"{rel}/{i}_diff.png"
        out.append(row)
    return out


def _program_html(r: ClientResult, frames: list[dict[str, str]]) -> str:
    slug = slug_of(r.client)
    cls = "fail" if r.failed else ("pass" if r.verdict == "pass" else "fault")
    parts = [f'<section class="scene" id="{_e(slug)}"><h2>{_e(r.client.path)} '
             f'<span class="{cls}">{_e(LABEL[r.verdict])}</span></h2>',
             f'<p class="muted">{_e(r.client.notes)}; expected to need: {_e(r.client.expected)}; '
             f'{r.client.frames} frame(s) at {r.client.size[0]}x{r.client.size[1]}</p>']
    if r.reason:
        parts.append(f'<p class="reasons">{_e(r.reason)}</p>')
    for run in (r.test, r.ref):
        if run is not None and run.error:
            parts.append(f"<pre>{_e(run.engine)} ({_e(run.status)}, {run.seconds:.1f} s): {_e(run.error)}</pre>")
    for i, row in enumerate(frames):
        marker = " (first that differs)" if r.first_diff == i else ""
        figs = "".join(f'<figure><img class="px" src="{_e(src)}" alt="{_e(kind)} frame {i}">'
                       f"<figcaption>{_e(kind)}</figcaption></figure>" for kind, src in row.items())
        m = r.frame_metrics[i] if i < len(r.frame_metrics) else {}
        values = ", ".join(f"{k} {_fmt(v)}" for k, v in m.items())
        parts.append(f"<h3>frame {i}{marker}</h3><p>{values}</p><div class=\"images\">{figs}</div>")
    parts.append("</section>")
    return "\n".join(parts)


def write(results: list[ClientResult], out_dir: str | Path) -> Path:
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    results = ordered(results)
    data = summary(results)
    (out_dir / "clients.json").write_text(json.dumps(data, indent=1) + "\n")
    counts = data["counts"]
    rows = ['<table><tr><th>program</th><th class="l">result</th><th class="l">first missing call</th>'
            '<th>first differing frame</th><th>worst frac_gt1</th><th>worst max_diff</th>'
            '<th class="l">expected to need</th><th class="l">reason</th></tr>']
    sections = []
    for r in results:
        slug = slug_of(r.client)
        frames = write_frames(r, out_dir / "clients" / slug, f"clients/{slug}") if r.ref or r.test else []
        worst = lambda key: max((m[key] for m in r.frame_metrics), default=None)  # noqa: E731
        cls = ' class="bad"' if r.failed else ""
        rows.append(f'<tr{cls}><td><a href="#{_e(slug)}">{_e(r.client.path)}</a></td>'
                    f'<td class="l">{_e(LABEL[r.verdict])}</td><td class="l">{_e(r.call)}</td>'
                    f'<td>{_fmt(r.first_diff)}</td><td>{_fmt(worst("frac_gt1"))}</td>'
                    f'<td>{_fmt(worst("max_diff"))}</td><td class="l">{_e(r.client.expected)}</td>'
                    f'<td class="l">{_e(r.reason)}</td></tr>')
        sections.append(_program_html(r, frames))
    rows.append("</table>")
    needs = "".join(f"<li><b>{_e(k)}</b>: {_e(v)}</li>" for k, v in NEEDS.items())
    page = [
        "<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
        "<title>softrender: real clients</title>", f"<style>{CSS}</style>",
        f"<script>{IMAGE_CHECK_JS}</script>", "</head><body>",
        f"<h1>Real clients: the GLUT programs of PyOpenGL-Demo {DEMO_VERSION}</h1>",
        f"<p>Each program runs unmodified on softrender and on Mesa llvmpipe; frames are compared by the "
        f"default rule ({_e(metrics.rule_text({k: v for k, v in DEFAULT_RULE.items() if not k.startswith('depth')}))}). "
        f"Generated {_e(time.strftime('%Y-%m-%d %H:%M:%S'))}. "
        + ", ".join(f"{n} {_e(LABEL[k])}" for k, n in sorted(counts.items(), key=lambda kv: ORDER[kv[0]]))
        + '. <a href="index.html">The scene matrix</a>.</p>',
        f"<p>What programs can need beyond issue 10:</p><ul>{needs}</ul>",
    ] + rows + sections + ["</body></html>"]
    path = out_dir / "clients.html"
    path.write_text("\n".join(page) + "\n")
    return path


def table(results: list[ClientResult]) -> str:
    """The terminal table: one line per program."""
    lines = [f"{'program':44} {'result':24} {'frame':>5} {'frac_gt1':>9}  reason"]
    for r in ordered(results):
        worst = max((m["frac_gt1"] for m in r.frame_metrics), default=None)
        lines.append(f"{r.client.path:44} {LABEL[r.verdict]:24} {metrics.format_value(r.first_diff):>5} "
                     f"{metrics.format_value(worst):>9}  {r.reason[:110]}")
    return "\n".join(lines)

