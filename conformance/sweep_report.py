"""The sweep's part of the report (conformance/sweep.py's numbers): a speed-against-error chart as
inline SVG, one panel per error metric (small multiples), and a table per feature.

In each panel a dot is one scene under one setting (time ratio to llvmpipe across, on a log
scale; error up, on a log scale with its own row for 0), a large marker each setting's median
ratio and mean error over the scenes, and the dashed line the Pareto front of softrender's
markers.
softpipe, the other real implementation, is drawn the same way as a diamond. index.html gets the
section; sweep.html holds it alone.
"""
from __future__ import annotations

import html
import json
import math
from pathlib import Path

COLOURS = {"exact": "#1f77b4", "affine": "#ff7f0e", "float64-planes": "#2ca02c",
           "per-pixel-lighting": "#d62728", "affine+float64": "#9467bd", "softpipe": "#555555"}
SPARE = ("#8c564b", "#e377c2", "#17becf", "#bcbd22")
# y axes: value v is drawn at log10(v + FLOOR): 0 gets a row of its own below the smallest tick
FLOOR = {"frac_gt1": 1e-5, "flip": 1e-5, "max_diff": 1.0}
TICKS = {"frac_gt1": (0, 1e-4, 1e-3, 1e-2, 0.1, 1), "flip": (0, 1e-4, 1e-3, 1e-2, 0.1, 1),
         "max_diff": (0, 1, 3, 10, 30, 100, 255)}
LABELS = {"frac_gt1": "frac_gt1 (pixels off by more than 1)", "flip": "FLIP (mean)",
          "max_diff": "max difference (8-bit units)"}
W, H = 400, 300
LEFT, RIGHT, TOP, BOTTOM = 58, 14, 26, 42

CSS = """
.sweep-panels{display:flex;flex-wrap:wrap;gap:12px}
.sweep-panels svg{background:#fff;border:1px solid #ccc}
.sweep-legend span{display:inline-block;margin-right:14px}
.sweep-legend i{display:inline-block;width:12px;height:12px;border-radius:6px;margin-right:4px;vertical-align:middle}
"""
# Counts the drawn dots (each with a box on the page) into the section's data-points-drawn:
# the browser test reads it back
CHECK_JS = """
addEventListener('load', function () {
  var s = document.getElementById('sweep'); if (!s) return;
  var n = 0; s.querySelectorAll('svg .pt').forEach(function (c) {
    var b = c.getBoundingClientRect(); if (b.width > 0 && b.height > 0) n++; });
  s.setAttribute('data-points-drawn', String(n));
});
"""


def colour(setting: str, order: list[str]) -> str:
    return COLOURS.get(setting) or SPARE[order.index(setting) % len(SPARE)]


def _e(value) -> str:
    return html.escape(str(value), quote=True)


def _num(value, digits: int = 3) -> str:
    if value is None:
        return "-"
    if isinstance(value, int):
        return str(value)
    return f"{value:.{digits}g}"


class _Axes:
    """Pixel positions of a panel: x = log2 of the time ratio, y = log10(error + FLOOR)."""

    def __init__(self, ratios: list[float], metric: str):
        lo = min(ratios + [1.0]) if ratios else 0.5
        hi = max(ratios + [1.0]) if ratios else 2.0
        self.x0, self.x1 = math.floor(math.log2(lo)) - 0.2, math.ceil(math.log2(hi)) + 0.2
        self.metric = metric
        self.y0 = math.log10(FLOOR[metric]) - 0.3
        self.y1 = math.log10(TICKS[metric][-1] + FLOOR[metric]) + 0.1

    def x(self, ratio: float) -> float:
        t = (math.log2(max(ratio, 1e-9)) - self.x0) / (self.x1 - self.x0)
        return LEFT + t * (W - LEFT - RIGHT)

    def y(self, value: float) -> float:
        t = (math.log10(max(value, 0.0) + FLOOR[self.metric]) - self.y0) / (self.y1 - self.y0)
        return H - BOTTOM - t * (H - TOP - BOTTOM)


def panel(sweep: dict, metric: str) -> str:
    """One metric's SVG panel."""
    order = list(sweep["settings"]) + [sweep["second"]]
    points = [p for p in sweep["points"] if p.get("ratio") and p.get(metric) is not None]
    rows = [r for r in sweep["aggregate"] if r.get("median_ratio") and r.get(f"mean_{metric}") is not None]
    axes = _Axes([p["ratio"] for p in points], metric)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           f'role="img" data-metric="{metric}"><title>time ratio against {_e(LABELS[metric])}</title>',
           f'<text x="{W / 2:.0f}" y="16" text-anchor="middle" font-size="13" font-weight="bold">'
           f'{_e(LABELS[metric])}</text>']
    powers = range(math.ceil(axes.x0), math.floor(axes.x1) + 1)      # x grid: powers of two
    step = max(1, math.ceil(len(powers) / 7))                         # at most 7 labels
    for k in powers:
        x = axes.x(2.0 ** k)
        out.append(f'<line x1="{x:.1f}" y1="{TOP}" x2="{x:.1f}" y2="{H - BOTTOM}" stroke="'
                   f'{"#999" if k == 0 else "#eee"}"/>')
        if k % step == 0:
            out.append(f'<text x="{x:.1f}" y="{H - BOTTOM + 14}" text-anchor="middle" font-size="10">'
                       f'{2.0 ** k:g}x</text>')
    for tick in TICKS[metric]:
        y = axes.y(tick)
        out.append(f'<line x1="{LEFT}" y1="{y:.1f}" x2="{W - RIGHT}" y2="{y:.1f}" stroke="#eee"/>')
        out.append(f'<text x="{LEFT - 4}" y="{y + 3:.1f}" text-anchor="end" font-size="10">{tick:g}</text>')
    out.append(f'<text x="{(LEFT + W - RIGHT) / 2:.0f}" y="{H - 8}" text-anchor="middle" font-size="11">'
               'time / llvmpipe\'s time (log; 1x: as fast)</text>')
    out.append(f'<rect x="{LEFT}" y="{TOP}" width="{W - LEFT - RIGHT}" height="{H - TOP - BOTTOM}" '
               'fill="none" stroke="#888"/>')
    for p in points:
        x, y, c = axes.x(p["ratio"]), axes.y(p[metric]), colour(p["setting"], order)
        tip = f'{p["scene"]} ({p["feature"]}), {p["setting"]}: {p["ratio"]:.2f}x, {metric} {_num(p[metric])}'
        shape = (f'<rect class="pt" x="{x - 2.6:.1f}" y="{y - 2.6:.1f}" width="5.2" height="5.2" '
                 f'transform="rotate(45 {x:.1f} {y:.1f})"' if p["setting"] == sweep["second"]
                 else f'<circle class="pt" cx="{x:.1f}" cy="{y:.1f}" r="2.8"')
        out.append(f'{shape} fill="{c}" fill-opacity="0.45"><title>{_e(tip)}</title>'
                   f'{"</rect>" if p["setting"] == sweep["second"] else "</circle>"}')
    front = [r for name in sweep["front"].get(metric, []) for r in rows if r["setting"] == name]
    if len(front) > 1:          # the front as steps: each setting covers what is slower and worse
        path = []
        for a, b in zip(front, front[1:]):
            ax, ay = axes.x(a["median_ratio"]), axes.y(a[f"mean_{metric}"])
            bx, by = axes.x(b["median_ratio"]), axes.y(b[f"mean_{metric}"])
            path.append(f"M{ax:.1f},{ay:.1f} H{bx:.1f} V{by:.1f}")
        out.append(f'<path d="{" ".join(path)}" fill="none" stroke="#000" stroke-width="1.5" '
                   'stroke-dasharray="5,3"><title>Pareto front</title></path>')
    on_front = {r["setting"] for r in front}
    for r in rows:
        x, y, c = axes.x(r["median_ratio"]), axes.y(r[f"mean_{metric}"]), colour(r["setting"], order)
        tip = (f'{r["setting"]}: median {r["median_ratio"]:.2f}x, mean {metric} {_num(r[f"mean_{metric}"])}'
               f' over {r["scenes"]} scenes{" (on the Pareto front)" if r["setting"] in on_front else ""}')
        width = 2.5 if r["setting"] in on_front else 1.0
        if r["setting"] == sweep["second"]:
            out.append(f'<rect class="agg" x="{x - 6:.1f}" y="{y - 6:.1f}" width="12" height="12" fill="{c}" '
                       f'stroke="#000" stroke-width="{width}" transform="rotate(45 {x:.1f} {y:.1f})">'
                       f'<title>{_e(tip)}</title></rect>')
        else:
            out.append(f'<circle class="agg" cx="{x:.1f}" cy="{y:.1f}" r="7" fill="{c}" stroke="#000" '
                       f'stroke-width="{width}"><title>{_e(tip)}</title></circle>')
        out.append(f'<text x="{x + 9:.1f}" y="{y - 6:.1f}" font-size="10" fill="#222">{_e(r["setting"])}</text>')
    out.append("</svg>")
    return "".join(out)


def _table(rows: list[dict], front: dict, order: list[str]) -> str:
    head = ("<table><tr><th class=\"l\">setting</th><th>scenes</th><th>median ratio</th><th>geomean ratio</th>"
            "<th>mean frac_gt1</th><th>mean flip</th><th>mean max_diff</th><th>worst max_diff</th>"
            "<th class=\"l\">on the front of</th></tr>")
    body = []
    for r in rows:
        fronts = ", ".join(m for m in front if r["setting"] in front[m]) or "-"
        body.append(f'<tr><td class="l"><i style="color:{colour(r["setting"], order)}">&#9679;</i> '
                    f'{_e(r["setting"])}</td><td>{r["scenes"]}</td><td>{_num(r["median_ratio"])}</td>'
                    f'<td>{_num(r["geomean_ratio"])}</td><td>{_num(r["mean_frac_gt1"])}</td>'
                    f'<td>{_num(r["mean_flip"])}</td><td>{_num(r["mean_max_diff"])}</td>'
                    f'<td>{_num(r["worst_max_diff"])}</td><td class="l">{_e(fronts)}</td></tr>')
    return head + "".join(body) + "</table>"


def section(sweep: dict) -> str:
    """The report's "Speed against error" section."""
    order = list(sweep["settings"]) + [sweep["second"]]
    settings = "; ".join(f"<b>{_e(n)}</b>: {_e(json.dumps(o)) if o else 'the defaults (llvmpipe arithmetic)'}"
                         for n, o in sweep["settings"].items())
    legend = "".join(f'<span><i style="background:{colour(n, order)}"></i>{_e(n)}</span>' for n in order)
    fronts = "".join(
        f"<li>{_e(m)}: " + ", ".join(
            f'{_e(r["setting"])} ({_num(r["median_ratio"])}x, {_num(r[f"mean_{m}"])})'
            for name in sweep["front"][m] for r in sweep["aggregate"] if r["setting"] == name) + "</li>"
        for m in sweep["metrics"])
    features = "".join(
        f"<h3>{_e(feature)}</h3>" + _table(data["rows"], data["front"], order)
        for feature, data in sweep["features"].items())
    return "\n".join([
        f'<section id="sweep" data-points="{len(sweep["points"])}"><h2>Speed against error</h2>',
        "<p>Every scene under each of softrender's speed/accuracy settings (Context options), and "
        "softpipe, each against llvmpipe's picture: time ratio to llvmpipe (median of the timed "
        "replays, all renders of a scene one after another) across, error up. Dots are scenes; "
        "large markers the median ratio and mean error over all scenes; the dashed line the Pareto "
        "front of softrender's settings (thick outline: on it; softpipe, a diamond, is shown beside "
        "it). Hover a dot for its scene.</p>",
        f"<p>{settings}</p>", f'<p class="sweep-legend">{legend}</p>',
        '<div class="sweep-panels">' + "".join(panel(sweep, m) for m in sweep["metrics"]) + "</div>",
        f"<p>Pareto front (median ratio, mean error), fastest first:</p><ul>{fronts}</ul>",
        "<h3>All scenes</h3>" + _table(sweep["aggregate"], sweep["front"], order),
        features, "</section>"])


def page(sweep: dict, css: str = "") -> str:
    """sweep.html: the section alone."""
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>softrender: speed "
            f"against error</title><style>{css}{CSS}</style><script>{CHECK_JS}</script></head><body>\n"
            f"{section(sweep)}\n</body></html>\n")


def write(sweep: dict, out_dir: str | Path, css: str = "") -> Path:
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    path = Path(out_dir) / "sweep.html"
    path.write_text(page(sweep, css))
    return path


def text(sweep: dict) -> str:
    """The terminal's lines: each setting's aggregate and the fronts."""
    lines = [f"{'setting':20} {'scenes':>6} {'median ratio':>12} {'mean frac_gt1':>13} {'mean flip':>9} "
             f"{'worst max_diff':>14}"]
    for r in sweep["aggregate"]:
        lines.append(f"{r['setting']:20} {r['scenes']:>6} {_num(r['median_ratio']):>12} "
                     f"{_num(r['mean_frac_gt1']):>13} {_num(r['mean_flip']):>9} {_num(r['worst_max_diff']):>14}")
    for metric in sweep["metrics"]:
        lines.append(f"Pareto front ({metric}): {', '.join(sweep['front'][metric]) or '-'}")
    return "\n".join(lines)
