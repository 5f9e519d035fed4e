"""Random immediate-mode batches drawn by softrender and by Mesa's llvmpipe, compared.

    python tools/random_batches.py [--first 0] [--count 300] [--modelview]

Each seed makes one 32x32 scene: a projection (identity, glOrtho or glFrustum), depth test off,
GL_LESS or GL_ALWAYS, smooth or flat shading, lighting on or off, then one to five glBegin/glEnd
blocks of random modes whose vertices, colours and normals are mostly ordinary and sometimes
extreme (0, +-1e30, 1e-30, NaN, +-inf, 3.5e38, w = 0, w < 0, w = 2). Every scene is recorded
as a trace and replayed on both engines in worker processes (conformance.pool.EnginePool); a seed
is reported when it breaks the default pass rule (conformance.scenes.DEFAULT_RULE) or an engine
fails. Rerun one seed with --first SEED --count 1. With --modelview each scene's modelview is
also one to three random glRotatef, glTranslatef and gluLookAt calls (drawn from their own random
stream, so a seed's other choices stay as without the option).
"""
from __future__ import annotations

import argparse
import random
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from conformance import metrics  # noqa: E402
from conformance.pool import EnginePool  # noqa: E402
from conformance.scenes import DEFAULT_RULE  # noqa: E402
from conformance.trace import record  # noqa: E402

SIZE = 32
ODD = [0.0, 1e30, -1e30, 1e-30, float("nan"), float("inf"), 3.5e38, 2.0, -0.5]


def _value(r: random.Random) -> float:
    return r.choice(ODD) if r.random() < 0.08 else r.uniform(-1.3, 1.3)


def _modelview(seed: int) -> list:
    """Random matrix calls, as (module, function, arguments)."""
    r = random.Random(f"modelview-{seed}")
    calls = []
    for _ in range(r.randint(1, 3)):
        kind = r.choice(["rotate", "translate", "look"])
        if kind == "rotate":
            calls.append(("gl", "glRotatef", (r.uniform(-360, 360),) + tuple(r.uniform(-1, 1) for _ in range(3))))
        elif kind == "translate":
            calls.append(("gl", "glTranslatef", (r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-2, 0))))
        else:
            calls.append(("glu", "gluLookAt", tuple(r.uniform(-2, 2) for _ in range(6)) + (0.0, 1.0, 0.0)))
    return calls


def batch(seed: int, modelview: bool = False) -> dict:
    """The random choices of one scene."""
    r = random.Random(seed)
    proj = r.choice(["ortho", "frustum", "identity"])
    spread = 3.0 if proj == "frustum" else 1.0
    blocks = []
    for _ in range(r.randint(1, 5)):
        vertices = []
        for _ in range(r.randint(1, 8)):
            colour = tuple(_value(r) if r.random() < 0.3 else r.random() for _ in range(4)) if r.random() < 0.6 else None
            w = r.choice([1.0] * 6 + [2.0, 0.5, -0.5, 0.0, _value(r)])
            z = r.uniform(-3, -0.5) if proj == "frustum" else r.uniform(-1, 1)
            position = (_value(r) * spread, _value(r) * spread, z if r.random() > 0.1 else _value(r), w)
            normal = (_value(r), _value(r), _value(r)) if r.random() < 0.5 else None
            vertices.append((colour, position, normal))
        blocks.append((r.randrange(10), r.random() < 0.4, tuple(r.random() for _ in range(3)), vertices))
    return dict(proj=proj, lit=r.random() < 0.3, depth=r.choice([None, "GL_LESS", "GL_ALWAYS"]),
                flat=r.random() < 0.3, blocks=blocks, normalize=r.random() < 0.5,
                point_size=r.choice([1.0, 3.0]), modelview=_modelview(seed) if modelview else [])


def scene_for(choices: dict):
    def scene(gl, glu, glut):
        gl.glViewport(0, 0, SIZE, SIZE)
        gl.glClearColor(0.1, 0.1, 0.15, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        if choices["proj"] == "ortho":
            gl.glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0)
        elif choices["proj"] == "frustum":
            gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for module, name, args in choices["modelview"]:
            getattr(gl if module == "gl" else glu, name)(*args)
        if choices["depth"]:
            gl.glEnable(gl.GL_DEPTH_TEST)
            gl.glDepthFunc(getattr(gl, choices["depth"]))
        if choices["flat"]:
            gl.glShadeModel(gl.GL_FLAT)
        gl.glPointSize(choices["point_size"])
        if choices["lit"]:
            gl.glEnable(gl.GL_LIGHTING)
            gl.glEnable(gl.GL_LIGHT0)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 1.0))
            if choices["normalize"]:
                gl.glEnable(gl.GL_NORMALIZE)
        for mode, colour_first, colour, vertices in choices["blocks"]:
            if colour_first:
                gl.glColor3f(*colour)
            gl.glBegin(mode)
            for vertex_colour, position, normal in vertices:
                if vertex_colour is not None:
                    gl.glColor4f(*vertex_colour)
                if normal is not None:
                    gl.glNormal3f(*normal)
                gl.glVertex4f(*position)
            gl.glEnd()
    return scene


def compare(pool: EnginePool, seed: int, folder: Path, modelview: bool = False) -> list[str]:
    """What breaks the pass rule for this seed (empty when it passes)."""
    trace = record(scene_for(batch(seed, modelview)), f"random-{seed}", "random", SIZE, SIZE)
    path = folder / f"{seed}.jsonl"
    trace.save(path)
    futures = {e: pool.submit(e, path, folder / f"{seed}-{e}.npz") for e in ("softrender", "llvmpipe")}
    soft, mesa = futures["softrender"].result(), futures["llvmpipe"].result()
    if not (soft.get("ok") and mesa.get("ok")):
        return [f"engine failed: {soft.get('error') or mesa.get('error')}"]
    m = metrics.compare(soft["color"], mesa["color"], soft["depth"], mesa["depth"],
                        metrics.clear_depth_value(trace.calls), with_flip=False).metrics
    m["outputs_match"] = metrics.outputs_match(soft.get("outputs") or [], mesa.get("outputs") or [])
    problems = metrics.check_rule(m, DEFAULT_RULE)
    if problems:
        problems.append(f"max_diff {m['max_diff']}, alpha_max_diff {m['alpha_max_diff']}")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--first", type=int, default=0)
    parser.add_argument("--count", type=int, default=300)
    parser.add_argument("--modelview", action="store_true", help="random rotations, translations, gluLookAt")
    args = parser.parse_args()
    failed = 0
    with EnginePool(["softrender", "llvmpipe"], timeout_s=120) as pool, tempfile.TemporaryDirectory() as tmp:
        for seed in range(args.first, args.first + args.count):
            problems = compare(pool, seed, Path(tmp), args.modelview)
            if problems:
                failed += 1
                print(seed, "; ".join(problems), flush=True)
    print(f"{failed} of {args.count} seeds differ from llvmpipe")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
