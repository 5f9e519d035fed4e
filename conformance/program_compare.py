"""One GLUT program's frames on softrender against Mesa: metrics per frame and an HTML report.

`softrender run --compare` writes it: the frames side by side, the difference images, the
metrics of conformance.metrics for each frame, judged by the default rule, and the first frame
that differs. Only colour is compared (a program's depth buffer is not read back).
"""
from __future__ import annotations

import html
import json
from dataclasses import dataclass, field
from pathlib import Path

from . import metrics
from .report import diff_heatmap, save_png, scale_factor
from .scenes import DEFAULT_RULE


@dataclass
class ProgramComparison:
    frames: list = field(default_factory=list)     # per frame: {"index", "metrics", "reasons"}
    reasons: list = field(default_factory=list)    # what keeps the program from passing
    first_difference: int | None = None

    @property
    def passed(self) -> bool:
        return not self.reasons

    def summary_line(self) -> str:
        if self.passed:
            worst = max((f["metrics"]["max_diff"] for f in self.frames), default=0)
            return f"{len(self.frames)} frame(s) equal by the default rule (max diff {worst})"
        return "differs: " + "; ".join(self.reasons)


def compare_runs(test, reference, rule: dict | None = None) -> ProgramComparison:
    """Compare two glut_runtime.ProgramRun results frame by frame."""
    rule = rule or {k: v for k, v in DEFAULT_RULE.items() if not k.startswith("depth")}
    result = ProgramComparison()
    if reference.status != "ok":
        result.reasons.append(f"Mesa run: {reference.status}: {reference.message}")
    if test.status != "ok":
        result.reasons.append(f"softrender run: {test.status}: {test.message}")
    if len(test.frames) != len(reference.frames):
        result.reasons.append(f"{len(test.frames)} frame(s) on softrender, "
                              f"{len(reference.frames)} on Mesa")
    for index, (mine, theirs) in enumerate(zip(test.frames, reference.frames)):
        if mine.shape != theirs.shape:
            reasons = [f"size {mine.shape[1]}x{mine.shape[0]} against "
                       f"{theirs.shape[1]}x{theirs.shape[0]}"]
            found = {"index": index, "metrics": {}, "reasons": reasons, "comparison": None}
        else:
            comparison = metrics.compare(mine, theirs)
            reasons = metrics.check_rule(comparison.metrics, rule, compare_depth=False)
            found = {"index": index, "metrics": comparison.metrics, "reasons": reasons,
                     "comparison": comparison}
        result.frames.append(found)
        if reasons and result.first_difference is None:
            result.first_difference = index
            result.reasons.append(f"frame {index}: " + ", ".join(reasons))
    return result


def write_report(name: str, test, reference, comparison: ProgramComparison, out_dir) -> Path:
    """out_dir/index.html and summary.json; images under out_dir/img."""
    out_dir = Path(out_dir)
    img = out_dir / "img"
    img.mkdir(parents=True, exist_ok=True)
    rows = []
    for frame in comparison.frames:
        i = frame["index"]
        mine, theirs = test.frames[i], reference.frames[i]
        factor = scale_factor(*mine.shape[:2])
        cells = [save_png(mine, img / f"softrender_{i:03d}.png", factor),
                 save_png(theirs, img / f"mesa_{i:03d}.png", factor)]
        if frame["comparison"] is not None:
            cells.append(save_png(diff_heatmap(frame["comparison"].diff),
                                  img / f"diff_{i:03d}.png", factor))
        pictures = "".join(f'<td><img src="img/{p.name}"></td>' for p in cells)
        figures = ", ".join(f"{k} {metrics.format_value(v)}" for k, v in frame["metrics"].items()
                            if v is not None)
        verdict = "pass" if not frame["reasons"] else "fail: " + ", ".join(frame["reasons"])
        rows.append(f"<tr><th>frame {i}</th>{pictures}<td>{html.escape(verdict)}<br>"
                    f"<small>{html.escape(figures)}</small></td></tr>")
    status = "pass" if comparison.passed else "fail"
    first = ("none" if comparison.first_difference is None
             else f"frame {comparison.first_difference}")
    page = f"""<!doctype html><meta charset="utf-8"><title>{html.escape(name)}: {status}</title>
<style>body{{font-family:sans-serif}} img{{image-rendering:pixelated}} td,th{{padding:4px;
vertical-align:top}}</style>
<h1>{html.escape(name)}: {status}</h1>
<p>softrender: {html.escape(test.status)}, {html.escape(test.message)}, {len(test.frames)} frame(s).
Mesa ({html.escape(reference.engine)}): {html.escape(reference.status)}, {html.escape(reference.message)},
{len(reference.frames)} frame(s). First frame that differs: {first}.
Rule: {html.escape(metrics.rule_text({k: v for k, v in DEFAULT_RULE.items() if not k.startswith("depth")}))}.</p>
<p>{html.escape("; ".join(comparison.reasons))}</p>
<table><tr><th></th><th>softrender</th><th>Mesa</th><th>difference</th><th>metrics</th></tr>
{"".join(rows)}</table>
"""
    (out_dir / "index.html").write_text(page)
    summary = {"program": name, "passed": comparison.passed, "reasons": comparison.reasons,
               "first_difference": comparison.first_difference,
               "softrender": {"status": test.status, "message": test.message,
                              "frames": len(test.frames)},
               "mesa": {"engine": reference.engine, "status": reference.status,
                        "message": reference.message, "frames": len(reference.frames)},
               "frames": [{"index": f["index"], "reasons": f["reasons"],
                           "metrics": {k: v for k, v in f["metrics"].items()}}
                          for f in comparison.frames]}
    (out_dir / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    return out_dir / "index.html"
