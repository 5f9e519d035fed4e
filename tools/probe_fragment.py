"""Probes of the fragment stage's arithmetic: the same draws on softrender and on Mesa's llvmpipe
(OSMesa, in this process), read back and compared pixel for pixel.

    python tools/probe_fragment.py [convert] [blend] [alpha] [fog] [interpolation] [--quick]

- convert: float colours at and around every 8-bit rounding tie (60 float32 steps either side)
  and random floats, as constant-colour 1x1 quads: the float to unorm8 conversion.
- blend: every source factor against every destination factor (FUNC_ADD), and three factor
  pairs under each of the five equations, over random 8-bit sources and destinations and a
  random blend colour per pair (4096 pixels each).
- alpha: the eight alpha functions, fragment alphas at and near rounding ties and random ones,
  references at ties and random.
- fog: GL_LINEAR, GL_EXP and GL_EXP2 on random colours at random eye distances (0 to 40,
  linear start 12, end 30, density 0.07).
- interpolation: smooth random triangles (orthographic and perspective); perspective quads,
  strips, fans and polygons in a colour on rounding ties, as the current colour and per vertex
  in one batch; the blending scenes' destination gradient split along either diagonal.

Prints the fraction of identical pixels per probe; exits 1 when one differs. --quick runs a
small share of each (the test suite runs `interpolation --quick`).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

F32 = np.float32
_mesa_engines = {}


def _mesa(w, h):
    from reference.mesa import MesaEngine
    if (w, h) not in _mesa_engines:
        _mesa_engines[(w, h)] = MesaEngine(w, h)
    engine = _mesa_engines[(w, h)]
    engine.make_current()
    return engine.gl


def _softrender(w, h):
    import softrender
    from softrender import GL
    softrender.Context(w, h).make_current()
    return GL


def _read(gl, w, h):
    data = gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    if not isinstance(data, np.ndarray):
        data = np.frombuffer(bytes(data), dtype=np.uint8)
    return np.asarray(data, dtype=np.uint8).reshape(h, w, 4).copy()


def render_both(draw, w, h):
    """draw(gl) on softrender and on llvmpipe from the same start (glOrtho over the window,
    everything that draws differently disabled, cleared to 0): the two RGBA8 images."""
    images = []
    for make in (_softrender, _mesa):
        gl = make(w, h)
        gl.glViewport(0, 0, w, h)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, w, 0, h, -1, 1)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        for cap in (gl.GL_DITHER, gl.GL_BLEND, gl.GL_FOG, gl.GL_ALPHA_TEST, gl.GL_DEPTH_TEST,
                    gl.GL_COLOR_LOGIC_OP):
            gl.glDisable(cap)
        gl.glBlendEquation(gl.GL_FUNC_ADD)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ZERO)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glClearColor(0, 0, 0, 0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        draw(gl)
        gl.glFinish()
        images.append(_read(gl, w, h))
    return images


def pixel_grid(w, h):
    ys, xs = np.mgrid[0:h, 0:w]
    return np.stack([xs.ravel(), ys.ravel()], 1)


def pixel_quads(gl, xy, rgba, z=None):
    """A 1x1 quad of constant colour rgba[i] (and eye z[i]) over each pixel xy[i], as one array draw."""
    xy = np.asarray(xy, F32)
    corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], F32)
    v = (xy[:, None, :] + corners[None]).reshape(-1, 2)
    if z is not None:
        v = np.concatenate([v, np.repeat(np.asarray(z, F32), 4)[:, None]], 1)
    v = np.ascontiguousarray(v, F32)
    c = np.ascontiguousarray(np.repeat(np.asarray(rgba, F32), 4, axis=0))
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(v.shape[1], gl.GL_FLOAT, 0, v)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, c)
    gl.glDrawArrays(gl.GL_QUADS, 0, len(v))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


class Tally:
    def __init__(self, name):
        self.name, self.pixels, self.different = name, 0, 0

    def add(self, soft, mesa, where=None):
        differs = (soft != mesa).any(-1)
        if where is not None:
            differs, count = differs & where, int(where.sum())
        else:
            count = differs.size
        self.pixels += count
        self.different += int(differs.sum())
        return differs

    def report(self) -> bool:
        same = 1.0 - self.different / max(self.pixels, 1)
        print(f"{self.name:14s} {same:.6f} identical of {self.pixels} pixels")
        return self.different == 0


def _near_ties(rng, count, steps):
    """float32 values up to `steps` ulps either side of random 8-bit rounding ties (n + 0.5)/255."""
    values = ((rng.integers(0, 255, count) + 0.5) / 255.0).astype(F32)
    offsets = rng.integers(-steps, steps + 1, count)
    for k in range(1, steps + 1):
        values = np.where(offsets >= k, np.nextafter(values, F32(2)), values)
        values = np.where(offsets <= -k, np.nextafter(values, F32(-1)), values)
    return values.astype(F32)


def probe_convert(rng, quick):
    w = h = 64 if quick else 256
    n = w * h
    ties = ((np.arange(255) + 0.5) / 255.0).astype(F32)
    values, up, down = [ties], ties.copy(), ties.copy()
    for _ in range(60):
        up, down = np.nextafter(up, F32(2)), np.nextafter(down, F32(-1))
        values += [up, down]
    values = np.concatenate(values + [rng.random(4 * n, dtype=F32)])[:4 * n].astype(F32)
    tally = Tally("convert")
    soft, mesa = render_both(lambda gl: pixel_quads(gl, pixel_grid(w, h), values.reshape(n, 4)), w, h)
    tally.add(soft, mesa)
    return tally


FACTORS = ("GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_DST_COLOR",
           "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA",
           "GL_ONE_MINUS_DST_ALPHA", "GL_CONSTANT_COLOR", "GL_ONE_MINUS_CONSTANT_COLOR",
           "GL_CONSTANT_ALPHA", "GL_ONE_MINUS_CONSTANT_ALPHA", "GL_SRC_ALPHA_SATURATE")
EQUATIONS = ("GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_FUNC_REVERSE_SUBTRACT", "GL_MIN", "GL_MAX")


def probe_blend(rng, quick):
    w = h = 64
    n = w * h
    pairs = [(s, d, "GL_FUNC_ADD") for s in FACTORS for d in FACTORS[:-1]]
    pairs += [(s, d, e) for e in EQUATIONS for s, d in (
        ("GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"), ("GL_CONSTANT_COLOR", "GL_DST_COLOR"),
        ("GL_SRC_ALPHA_SATURATE", "GL_ONE"))]
    if quick:
        pairs = pairs[::15]
    tally = Tally("blend")
    for src_factor, dst_factor, equation in pairs:
        src = rng.integers(0, 256, (n, 4)) / 255.0
        dst = rng.integers(0, 256, (n, 4)) / 255.0
        constant = rng.random(4)

        def draw(gl):
            pixel_quads(gl, pixel_grid(w, h), dst)
            gl.glEnable(gl.GL_BLEND)
            gl.glBlendColor(*constant)
            gl.glBlendFunc(getattr(gl, src_factor), getattr(gl, dst_factor))
            gl.glBlendEquation(getattr(gl, equation))
            pixel_quads(gl, pixel_grid(w, h), src)
        if tally.add(*render_both(draw, w, h)).any():
            print("  differs:", src_factor, dst_factor, equation)
    return tally


def probe_alpha(rng, quick):
    w = h = 64
    n = w * h
    tally = Tally("alpha")
    functions = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
                 "GL_GEQUAL", "GL_ALWAYS")
    for function in functions:
        for trial in range(1 if quick else 4):
            alpha = np.concatenate([_near_ties(rng, n // 2, 3), rng.random(n - n // 2, dtype=F32)])
            ref = float(_near_ties(rng, 1, 3)[0]) if trial % 2 == 0 else float(rng.random())
            rgba = np.ones((n, 4), F32)
            rgba[:, 3] = alpha

            def draw(gl):
                gl.glEnable(gl.GL_ALPHA_TEST)
                gl.glAlphaFunc(getattr(gl, function), ref)
                pixel_quads(gl, pixel_grid(w, h), rgba)
            if tally.add(*render_both(draw, w, h)).any():
                print("  differs:", function, ref)
    return tally


def probe_fog(rng, quick):
    w = h = 32 if quick else 64
    n = w * h
    tally = Tally("fog")
    for mode in ("GL_LINEAR", "GL_EXP", "GL_EXP2"):
        rgba = rng.random((n, 4), dtype=F32)
        z = -rng.uniform(0, 40, n).astype(F32)

        def draw(gl):
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glOrtho(0, w, 0, h, 0, 50)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glEnable(gl.GL_FOG)
            gl.glFogfv(gl.GL_FOG_COLOR, (0.7, 0.75, 0.8, 1.0))
            gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
            gl.glFogf(gl.GL_FOG_START, 12.0)
            gl.glFogf(gl.GL_FOG_END, 30.0)
            gl.glFogf(gl.GL_FOG_DENSITY, 0.07)
            pixel_quads(gl, pixel_grid(w, h), rgba, z)
        if tally.add(*render_both(draw, w, h)).any():
            print("  differs:", mode)
    return tally


def _triangle_draw(positions, colours, perspective):
    def draw(gl):
        if perspective:
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glFrustum(-1, 1, -1, 1, 1, 10)
            gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glBegin(gl.GL_TRIANGLES)
        for p, c in zip(positions, colours):
            gl.glColor4f(*c)
            gl.glVertex3f(*p)
        gl.glEnd()
    return draw


def _tie_colour_draw(primitive, positions):
    def draw(gl):
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glColor4f(0.9, 0.4, 0.2, 1.0)
        gl.glBegin(getattr(gl, primitive))      # the current colour
        for p in positions[:, :3] * [0.5, 0.5, 1.0]:
            gl.glVertex3f(*p)
        gl.glEnd()
        gl.glBegin(getattr(gl, primitive))      # the same colour per vertex, further right
        for p in positions[:, :3] * [0.5, 0.5, 1.0] + [0.5 * -positions[0, 2], 0.0, 0.0]:
            gl.glColor4f(0.9, 0.4, 0.2, 1.0)
            gl.glVertex3f(*p)
        gl.glEnd()
    return draw


def probe_interpolation(rng, quick):
    w = h = 64
    tally = Tally("interpolation")
    for trial in range(4 if quick else 40):
        perspective = trial % 2 == 1
        if perspective:       # eye space, 1.5 to 9 in front of the eye
            z = -rng.uniform(1.5, 9.0, 3)
            positions = np.stack([rng.uniform(-1.2, 1.2, 3) * -z, rng.uniform(-1.2, 1.2, 3) * -z, z], 1)
        else:
            positions = np.concatenate([rng.uniform(-8, w + 8, (3, 2)), np.zeros((3, 1))], 1)
        colours = rng.random((3, 4))
        soft, mesa = render_both(_triangle_draw(positions, colours, perspective), w, h)
        # alpha is never 0 exactly where drawn (random colours): what is 0 in both was not drawn
        if tally.add(soft, mesa, (soft != 0).any(-1) | (mesa != 0).any(-1)).any():
            print("  differs: triangle", trial, positions.tolist(), colours.tolist())
    # perspective quads, strips, fans and polygons in a colour on rounding ties (0.9 * 255 = 229.5):
    # the current colour set before glBegin (one block; then a block with glColor per vertex
    # after it in the same batch), where llvmpipe keeps the colour constant, and per vertex
    for trial in range(4 if quick else 20):
        primitive = ("GL_QUADS", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_POLYGON")[trial % 4]
        z = -rng.uniform(2, 6, 4)
        corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * 0.8 + rng.uniform(-0.15, 0.15, (4, 2))
        if primitive == "GL_TRIANGLE_STRIP":
            corners = corners[[0, 1, 3, 2]]
        soft, mesa = render_both(_tie_colour_draw(primitive, np.concatenate(
            [corners * -z[:, None], z[:, None]], 1)), w, h)
        if tally.add(soft, mesa, (soft != 0).any(-1) | (mesa != 0).any(-1)).any():
            print("  differs: tie colour", primitive, trial)
    # the blending scenes' destination gradient, split along either diagonal
    from conformance.scenes.blending import DST_DX, DST_DY, DST_ORIGIN, H, W
    corners = [(fx * W, fy * H, 0.0) for fx, fy in ((0, 0), (1, 0), (1, 1), (0, 1))]
    colour = [[o + fx * dx + fy * dy for o, dx, dy in zip(DST_ORIGIN, DST_DX, DST_DY)]
              for fx, fy in ((0, 0), (1, 0), (1, 1), (0, 1))]
    for split in ((0, 1, 2, 0, 2, 3), (0, 1, 3, 1, 2, 3)):
        draw = _triangle_draw([corners[k] for k in split], [colour[k] for k in split], False)
        if tally.add(*render_both(draw, W, H)).any():
            print("  differs: gradient split", split)
    return tally


PROBES = {"convert": probe_convert, "blend": probe_blend, "alpha": probe_alpha, "fog": probe_fog,
          "interpolation": probe_interpolation}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("probes", nargs="*", help=" ".join(PROBES) + " (default: all)")
    parser.add_argument("--quick", action="store_true", help="a small share of each probe")
    args = parser.parse_args(argv)
    unknown = set(args.probes) - set(PROBES)
    if unknown:
        parser.error(f"unknown probe {sorted(unknown)}")
    rng = np.random.default_rng(8)
    exact = True
    for name in args.probes or list(PROBES):
        exact &= PROBES[name](rng, args.quick).report()
    return 0 if exact else 1


if __name__ == "__main__":
    status = main()
    sys.stdout.flush()
    os._exit(status)      # skip interpreter teardown (PyOpenGL's context cleanup)
