"""Timings: softrender against llvmpipe and softpipe on the same programs, in the same run.

    python -m conformance bench [--out DIR] [--case NAME ...] [--repeat N]

Each case is a program recorded once as a trace, then replayed by each engine in turn (never two
at once, so they do not disturb each other's timings), in nine rounds of rotating order. In each
round an engine first replays the trace untimed (absorbing llvmpipe's per-state JIT compilation
and numba's kernel compilation or cache load), then runs it as a straight-line program 10 untimed
times (CPython specialises a function's bytecode only after 8 runs; engines.render), then times
`repeat` frames (default 5; calls + glFinish). Reported: each engine's median frame time over all
rounds, and each ratio as the median over rounds of the ratio within the round. This machine's
speed varies by up to 2x, over times from tens of milliseconds to seconds: the quotient within a
round cancels the slow part (engines in one round ran moments apart), and the median over nine
rounds damps the rest.

Also timed: a new process that imports softrender, makes a 640x480 context, draws one small scene
and reads it back, with a warm numba cache (one untimed run first warms it), median of 3.

To add a case, append to CASES: a TraceCase names a registered scene (or gives any function of
(gl, glu, glut) with a size); another kind of measurement subclasses Case and fills in `measure`
(for example "PyOpenGL immediate mode on llvmpipe running the same program").
"""
from __future__ import annotations

import json
import platform
import statistics
import subprocess
import sys
import tempfile
import textwrap
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable


from . import metrics, runner
from .scenes import Scene, all_scenes
from .engines import WARMUP_FRAMES
from .trace import Trace, record

ENGINES = ("softrender", "llvmpipe", "softpipe")
ROUNDS = 9              # turns per engine; each turn times FRAMES_PER_ROUND frames
FRAMES_PER_ROUND = 5
STARTUP_RUNS = 3
ROOT = Path(__file__).resolve().parent.parent


@dataclass
class CaseResult:
    name: str
    description: str
    rounds: dict[str, list[list[float]]] = field(default_factory=dict)   # engine -> ms per frame, per round
    errors: dict[str, str] = field(default_factory=dict)
    extra: dict = field(default_factory=dict)

    def samples(self, engine: str) -> list[float]:
        return [t for turn in self.rounds.get(engine, []) for t in turn]

    def median(self, engine: str) -> float | None:
        values = self.samples(engine)
        return float(statistics.median(values)) if values else None

    def ratio(self, engine: str, other: str) -> float | None:
        """The median over rounds of (engine's median / other's median) in that round: engines in
        the same round ran seconds apart, so a slow drift of the machine cancels in each quotient."""
        quotients = [statistics.median(a) / statistics.median(b)
                     for a, b in zip(self.rounds.get(engine, []), self.rounds.get(other, []))
                     if a and b and statistics.median(b) > 0]
        return float(statistics.median(quotients)) if quotients else None

    def to_json(self) -> dict:
        return {"name": self.name, "description": self.description,
                "ms": {e: self.median(e) for e in self.rounds},
                "samples_ms": {e: self.samples(e) for e in self.rounds},
                "rounds_ms": self.rounds,
                "ratios": {"softrender/llvmpipe": self.ratio("softrender", "llvmpipe"),
                           "softrender/softpipe": self.ratio("softrender", "softpipe")},
                "errors": self.errors, **self.extra}


@dataclass
class Case:
    name: str
    description: str

    def measure(self, pool, work_dir: Path, repeat: int | None) -> CaseResult:
        raise NotImplementedError


@dataclass
class TraceCase(Case):
    """A program recorded once, replayed by each engine: `scene` is a registered scene's name, or a
    keyword matched against the names of the stress scenes; or `func` with `width` x `height`."""
    scene: str | None = None
    func: Callable | None = None
    width: int = 640
    height: int = 480
    engines: tuple[str, ...] = ENGINES
    setup: Callable | None = None     # with func: calls run once before the timed frames

    def trace(self) -> Trace:
        if self.func is not None and self.setup is not None:
            setup, func = self.setup, self.func
            trace = record(lambda gl, glu, glut: (setup(gl, glu, glut), func(gl, glu, glut)),
                           self.name, "bench", self.width, self.height)
            trace.frame_from = len(record(setup, self.name, "bench", self.width, self.height).calls)
            return trace
        if self.func is not None:
            return record(self.func, self.name, "bench", self.width, self.height)
        return runner.record_scene(find_scene(self.scene))

    def measure(self, pool, work_dir: Path, repeat: int | None) -> CaseResult:
        result = CaseResult(self.name, self.description)
        trace = self.trace()
        path = work_dir / f"{self.name}.jsonl"
        trace.save(path)
        result.extra["size"] = [trace.width, trace.height]
        result.extra["calls"] = len(trace.calls)
        colors = {}
        frames = FRAMES_PER_ROUND if repeat is None else repeat
        for r in range(ROUNDS if frames else 1):
            # Engines take turns, one at a time (never side by side), in a rotating order: this
            # machine's speed drifts over seconds, and a drift should fall on every engine alike.
            order = self.engines[r % len(self.engines):] + self.engines[:r % len(self.engines)]
            for engine in order:
                if engine in result.errors:
                    continue
                run = runner.render(pool, engine, path, work_dir / f"{self.name}.{engine}.npz", frames)
                if not run.ok:
                    result.errors[engine] = run.error
                    result.rounds.pop(engine, None)
                    continue
                result.rounds.setdefault(engine, []).append(run.ms)
                colors.setdefault(engine, run.color)
                if engine == "llvmpipe" and run.info:
                    result.extra["mesa"] = runner.describe_mesa(run.info)
        # The same picture? A timing means little if the work differs.
        if "llvmpipe" in colors:
            for engine in ("softrender", "softpipe"):
                if engine in colors and colors[engine].shape == colors["llvmpipe"].shape:
                    m = metrics.compare(colors[engine], colors["llvmpipe"], with_flip=False).metrics
                    result.extra.setdefault("frac_gt1_vs_llvmpipe", {})[engine] = m["frac_gt1"]
        return result


def stress_scenes() -> list[Scene]:
    return [s for s in all_scenes() if s.func.__module__.endswith(".stress")]


def find_scene(key: str) -> Scene:
    """A scene by exact name, else the one stress scene whose name contains `key`."""
    everything = all_scenes()
    for s in everything:
        if s.name == key:
            return s
    matches = [s for s in stress_scenes() if key in s.name]
    if len(matches) == 1:
        return matches[0]
    names = ", ".join(s.name for s in stress_scenes()) or "none"
    raise LookupError(f"no single stress scene matches {key!r} (stress scenes: {names})")


CASES: list[Case] = [
    TraceCase("small_triangles", "10,000 small random triangles, per-vertex colour, depth test, "
              "vertex arrays, 640x480", scene="stress_small_triangles"),
    TraceCase("large_triangles", "200 large overlapping triangles (about 15 M fragments), 640x480",
              scene="stress_large_triangles"),
]

# Lit spheres (issue 3): the course's unit sphere of GL_QUADS with normals, 320x240. The immediate-
# mode cases replay glBegin/glNormal3f/glVertex3f calls, so their llvmpipe figure is PyOpenGL's
# immediate mode on llvmpipe running the same program; the array cases draw with one glDrawArrays.
from .scenes import lighting as _lit  # noqa: E402

CASES += [
    TraceCase("lit_sphere_pi16_immediate", "unit sphere dp = pi/16 (512 quads), one light, "
              "glBegin/glNormal3f/glVertex3f, 320x240", func=_lit.bench_sphere_pi16_immediate,
              width=_lit.BENCH_W, height=_lit.BENCH_H),
    TraceCase("lit_sphere_pi16_arrays", "unit sphere dp = pi/16 (512 quads), one light, vertex and "
              "normal arrays, 320x240", func=_lit.bench_sphere_pi16_arrays,
              width=_lit.BENCH_W, height=_lit.BENCH_H),
    TraceCase("lit_sphere_pi64_immediate", "unit sphere dp = pi/64 (8,192 quads), two lights, "
              "specular, glBegin/glNormal3f/glVertex3f, 320x240", func=_lit.bench_sphere_pi64_immediate,
              width=_lit.BENCH_W, height=_lit.BENCH_H),
    TraceCase("lit_sphere_pi64_arrays", "unit sphere dp = pi/64 (8,192 quads), two lights, "
              "specular, vertex and normal arrays, 320x240", func=_lit.bench_sphere_pi64_arrays,
              width=_lit.BENCH_W, height=_lit.BENCH_H),
]


# The fragment stage (issue 8), 640x480: blending, alpha test, a stencil pass, fog on a lit mesh.
CASES += [
    TraceCase("blended_large_triangles", "200 large triangles at alpha 0.5 (about 15 M fragments), "
              "SRC_ALPHA/ONE_MINUS_SRC_ALPHA, depth test off, 640x480",
              scene="stress_blended_large_triangles"),
    TraceCase("alpha_tested_triangles", "200 large triangles with per-vertex alpha, "
              "glAlphaFunc(GL_GREATER, 0.5), depth test, 640x480", scene="stress_alpha_tested_triangles"),
    TraceCase("stencil_pass", "60 large triangles writing stencil parity (colour writes off), then 200 "
              "large triangles drawn where it is odd, depth test, 640x480", scene="stress_stencil_pass"),
    TraceCase("fogged_lit_mesh", "96x72-cell terrain (13,824 triangles, glDrawElements), one light with "
              "specular, GL_EXP fog, depth test, 640x480", scene="stress_fogged_lit_mesh"),
]

# Texturing (issue 9), 640x480: a trilinear floor, a NEAREST quad, a two-unit quad.
from .scenes import textures as _tex, textures_mipmap as _mip, textures_multi as _multi  # noqa: E402

CASES += [
    TraceCase("trilinear_floor", "full-screen perspective floor, 256x256 texture with 9 explicit "
              "levels, LINEAR_MIPMAP_LINEAR, REPLACE, 640x480", func=_mip.bench_trilinear_floor,
              width=_mip.BENCH_W, height=_mip.BENCH_H),
    TraceCase("nearest_textured_quad", "full-window quad, 64x64 checker, NEAREST, REPEAT, MODULATE, "
              "640x480", func=_tex.bench_nearest_quad, width=_tex.BENCH_W, height=_tex.BENCH_H),
    TraceCase("two_unit_quad", "full-window quad, two units: 64x64 checker NEAREST REPLACE and a "
              "16x16 light map LINEAR MODULATE, 640x480", func=_multi.bench_two_unit_quad,
              width=_multi.BENCH_W, height=_multi.BENCH_H),
]

# GLUT geometry (issue 10): freeglut's teapot, generated by softrender in Python (cached, as
# freeglut caches it) against freeglut's own on llvmpipe.
from .scenes import glut_geometry as _glut_geometry  # noqa: E402

CASES += [
    TraceCase("glut_solid_teapot", "four lit glutSolidTeapot(0.5) (3,136 triangles each, "
              "glDrawElements), own transform and material each, one light with specular, 320x240",
              func=_glut_geometry.bench_teapots, width=_glut_geometry.BENCH_W,
              height=_glut_geometry.BENCH_H),
]

# Display lists (issue 10): the list compiled once (set-up), called 16 times a frame; llvmpipe's
# figure is PyOpenGL's glCallList on Mesa.
from .scenes import display_lists as _dl  # noqa: E402

CASES += [
    TraceCase("lit_sphere_list_x16", "unit sphere dp = pi/40 (3,200 quads) compiled once into a display "
              "list, called 16 times a frame with different transforms and materials, one light, 320x240",
              func=_dl.bench_sphere_list_frame, setup=_dl.bench_sphere_list_setup,
              width=_dl.BENCH_W, height=_dl.BENCH_H),
    TraceCase("lit_sphere_arrays_x16", "the same frame drawing the sphere from vertex and normal arrays "
              "(glDrawArrays) in place of the list: what the list's replay is measured against",
              func=_dl.bench_sphere_arrays_frame, setup=_dl.bench_sphere_arrays_setup,
              width=_dl.BENCH_W, height=_dl.BENCH_H),
]

# Selection (issue 11): one select pass with gluPickMatrix over 20 named meshes, 10,000 triangles
# from a vertex array; llvmpipe's figure is Mesa's own select mode (its draw module) via PyOpenGL.
from .scenes import picking as _picking  # noqa: E402

CASES += [
    TraceCase("select_10k_triangles", "a select pass (gluPickMatrix 9x9 at the centre) over 20 named "
              "meshes of 500 triangles (10,000), glDrawArrays each, glRenderMode's records, 320x240",
              func=_picking.bench_select_frame, setup=_picking.bench_select_setup,
              width=_picking.BENCH_W, height=_picking.BENCH_H),
]


# ---------------------------------------------------------------------------------------------
# a new process: import, context, first frame

STARTUP_PROGRAM = textwrap.dedent("""
    import time
    start = time.perf_counter()
    import softrender
    from softrender import GL
    ctx = softrender.Context(640, 480)
    ctx.make_current()
    GL.glViewport(0, 0, 640, 480)
    GL.glClearColor(0.1, 0.1, 0.1, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glBegin(GL.GL_TRIANGLES)
    for i in range(8):
        x = -0.9 + 0.22 * i
        GL.glColor3f(1.0, 0.1 * i, 0.0); GL.glVertex3f(x, -0.5, 0.1 * i - 0.4)
        GL.glColor3f(0.0, 1.0, 0.1 * i); GL.glVertex3f(x + 0.3, -0.4, 0.2)
        GL.glColor3f(0.1 * i, 0.0, 1.0); GL.glVertex3f(x + 0.1, 0.6, -0.3)
    GL.glEnd()
    pixels = GL.glReadPixels(0, 0, 640, 480, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    assert len(bytes(pixels)) == 640 * 480 * 4
    print(time.perf_counter() - start)
""")


def measure_startup(runs: int = STARTUP_RUNS) -> dict:
    """Wall time of `python -c STARTUP_PROGRAM` (interpreter start included), warm numba cache."""
    import time

    def once():
        start = time.perf_counter()
        done = subprocess.run([sys.executable, "-c", STARTUP_PROGRAM], cwd=ROOT, capture_output=True,
                              text=True, timeout=900)
        wall = time.perf_counter() - start
        if done.returncode != 0:
            raise RuntimeError(done.stderr.strip().splitlines()[-1] if done.stderr.strip() else
                               f"exit status {done.returncode}")
        return wall, float(done.stdout.strip().splitlines()[-1])

    try:
        once()                                   # warms numba's on-disk cache
        samples = [once() for _ in range(runs)]
    except Exception as exc:
        return {"error": f"{type(exc).__name__}: {exc}"}
    return {"description": "new process: import softrender, 640x480 context, one small scene drawn "
                           "and read back, warm numba cache",
            "median_s": statistics.median(s[0] for s in samples),
            "in_process_median_s": statistics.median(s[1] for s in samples),
            "samples_s": [s[0] for s in samples]}


# ---------------------------------------------------------------------------------------------

def _fmt_ms(value):
    return "-" if value is None else f"{value:.1f}"


def _fmt_ratio(value):
    return "-" if value is None else f"{value:.2f}x"


def table(results: list[CaseResult], startup: dict | None) -> str:
    header = ("case", "softrender ms", "llvmpipe ms", "softpipe ms", "sr/llvmpipe", "sr/softpipe")
    rows = [header]
    for r in results:
        rows.append((r.name, _fmt_ms(r.median("softrender")), _fmt_ms(r.median("llvmpipe")),
                     _fmt_ms(r.median("softpipe")), _fmt_ratio(r.ratio("softrender", "llvmpipe")),
                     _fmt_ratio(r.ratio("softrender", "softpipe"))))
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    lines = ["  ".join(c.ljust(widths[i]) if i == 0 else c.rjust(widths[i]) for i, c in enumerate(row))
             for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    for r in results:
        for engine, error in r.errors.items():
            lines.append(f"  {r.name}: {engine} failed: {' '.join(str(error).split())[:200]}")
    if startup:
        if "error" in startup:
            lines.append(f"new process, import + first frame: failed: {startup['error']}")
        else:
            lines.append(f"new process, import + first frame (warm numba cache): "
                         f"{startup['median_s']:.2f} s median of {len(startup['samples_s'])} "
                         f"({startup['in_process_median_s']:.2f} s after interpreter start)")
    return "\n".join(lines)


def run_bench(cases: list[Case], out_dir: Path, repeat: int | None = None, startup: bool = True,
              timeout_s: float = 900.0, progress: Callable[[str], None] | None = None) -> dict:
    out_dir.mkdir(parents=True, exist_ok=True)
    results: list[CaseResult] = []
    with tempfile.TemporaryDirectory(prefix="conformance-bench-") as tmp:
        with runner.open_pool(ENGINES, timeout_s) as pool:
            for case in cases:
                if progress:
                    progress(f"bench: {case.name}")
                try:
                    results.append(case.measure(pool, Path(tmp), repeat))
                except Exception as exc:
                    failed = CaseResult(case.name, case.description)
                    failed.errors["case"] = f"{type(exc).__name__}: {exc}"
                    results.append(failed)
    startup_result = None
    if startup:
        if progress:
            progress("bench: new process, import + first frame")
        startup_result = measure_startup()
    mesa = next((r.extra["mesa"] for r in results if "mesa" in r.extra), {"version": None, "renderer": None})
    data = {"mesa": mesa,
            "host": {"python": platform.python_version(), "machine": platform.machine(),
                     "system": platform.platform(), "processor": platform.processor()},
            "method": (f"{ROUNDS} rounds; in each, the engines one after another in rotating order, each "
                       f"timing {FRAMES_PER_ROUND} frames (unless --repeat) after one untimed replay and "
                       f"{WARMUP_FRAMES} untimed frames. ms: median of all timed frames; ratio: median "
                       f"over rounds of the ratio of the two engines' medians in that round"),
            "cases": [r.to_json() for r in results],
            "startup": startup_result}
    (out_dir / "bench.json").write_text(json.dumps(data, indent=1) + "\n")
    data["_table"] = table(results, startup_result)
    return data


def main(args) -> int:
    cases = CASES
    if args.case:
        known = {c.name for c in CASES}
        unknown = [c for c in args.case if c not in known]
        if unknown:
            from .cli import UsageError
            raise UsageError(f"unknown bench case(s) {', '.join(unknown)}; known: {', '.join(sorted(known))}")
        cases = [c for c in CASES if c.name in args.case]
    out = Path(args.out)
    data = run_bench(cases, out, args.repeat, not args.no_startup, args.timeout,
                     progress=lambda text: print(text, file=sys.stderr, flush=True))
    mesa = data["mesa"]
    print(f"reference: {mesa.get('renderer')}, Mesa {mesa.get('version')}")
    print(data.pop("_table"))
    print(f"\nwrote {out / 'bench.json'}")
    failed = any(c["errors"] for c in data["cases"]) or (data["startup"] or {}).get("error")
    return 1 if failed else 0
