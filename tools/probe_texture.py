"""Probes of texture sampling and the texture environments: the same textured draws on
softrender and on Mesa's llvmpipe (OSMesa, in this process), read back and compared pixel for pixel.

    python tools/probe_texture.py [magnify] [minify] [env] [multi] [points] [lerp] [--quick]

- magnify: random 8x8, 5x3 (not a power of two) and 4x4x4 textures on screen-aligned quads with
  coordinates from -0.6 to 1.7 and off the texel grid, under every wrap mode (with a random
  border colour), both filters, 1D, 2D and 3D, magnified and slightly minified.
- minify: a plane receding to the horizon with a random 64x64 texture whose levels differ in
  colour, under each mipmap filter, with LOD bias (object and unit), MIN_LOD/MAX_LOD,
  BASE_LEVEL/MAX_LEVEL, and projective coordinates (q varying over the plane).
- env: every environment mode (MODULATE, DECAL, REPLACE, BLEND, ADD) on every base format, and
  COMBINE recipes (every mode, sources, operands, scales), over a smoothly coloured quad.
- multi: two and four units at once, each with its own environment, and the crossbar.
- points: textured points (constant coordinates).
- lerp: INTERPOLATE (GL_BLEND on an intensity ramp) on exactly known inputs, every weight value
  against many colours: llvmpipe computes a0 a2 + a1 (1 - a2) unfused (a fused form missed
  2 to 4 of 393216 values).

Prints the fraction of identical pixels and the largest channel difference per probe; exits 1
when a probe is not identical. --quick runs a share of each (the test suite uses it).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

import probe_fragment  # noqa: E402


def render_both(draw, w, h):
    """probe_fragment.render_both with the texture defaults applied first."""
    return probe_fragment.render_both(_from_defaults(draw), w, h)

F32 = np.float32
BASE_FORMATS = ("GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_INTENSITY", "GL_RGB", "GL_RGBA")
SOURCE_OF = {"GL_ALPHA": ("GL_ALPHA", 1), "GL_LUMINANCE": ("GL_LUMINANCE", 1),
             "GL_LUMINANCE_ALPHA": ("GL_LUMINANCE_ALPHA", 2), "GL_INTENSITY": ("GL_LUMINANCE", 1),
             "GL_RGB": ("GL_RGB", 3), "GL_RGBA": ("GL_RGBA", 4)}


def _from_defaults(draw):
    """draw, after putting back the texture state the previous probe left on the reused Mesa
    context: every target disabled and every environment at its defaults on units 0-3."""
    def fresh(gl):
        for unit in range(4):
            gl.glActiveTexture(gl.GL_TEXTURE0 + unit)
            for target in (gl.GL_TEXTURE_1D, gl.GL_TEXTURE_2D, gl.GL_TEXTURE_3D):
                gl.glDisable(target)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
            gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 0.0)
            for pname, value in DEFAULT_COMBINE.items():
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, pname), getattr(gl, value))
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, 1.0)
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_ALPHA_SCALE, 1.0)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glPointSize(1.0)
        draw(gl)
    return fresh


DEFAULT_COMBINE = dict(GL_COMBINE_RGB="GL_MODULATE", GL_COMBINE_ALPHA="GL_MODULATE",
                       GL_SOURCE0_RGB="GL_TEXTURE", GL_SOURCE1_RGB="GL_PREVIOUS", GL_SOURCE2_RGB="GL_CONSTANT",
                       GL_SOURCE0_ALPHA="GL_TEXTURE", GL_SOURCE1_ALPHA="GL_PREVIOUS",
                       GL_SOURCE2_ALPHA="GL_CONSTANT", GL_OPERAND0_RGB="GL_SRC_COLOR",
                       GL_OPERAND1_RGB="GL_SRC_COLOR", GL_OPERAND2_RGB="GL_SRC_ALPHA",
                       GL_OPERAND0_ALPHA="GL_SRC_ALPHA", GL_OPERAND1_ALPHA="GL_SRC_ALPHA",
                       GL_OPERAND2_ALPHA="GL_SRC_ALPHA")


def upload(gl, target, levels, base_format="GL_RGBA", **params):
    """Bind a new texture object to `target` of the active unit and give it `levels` (uint8
    arrays (d, h, w, channels) of the base format's source format) and parameters
    (GL_TEXTURE_MIN_FILTER=..., by name), through the GL calls on either engine."""
    name = gl.glGenTextures(1)
    name = int(np.asarray(name).reshape(-1)[0])
    tgt = getattr(gl, target)
    gl.glBindTexture(tgt, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    fmt = getattr(gl, SOURCE_OF[base_format][0])
    internal = getattr(gl, base_format)
    for level, data in enumerate(levels):
        d, h, w = data.shape[:3]
        data = np.ascontiguousarray(data, dtype=np.uint8)
        if target == "GL_TEXTURE_1D":
            gl.glTexImage1D(tgt, level, internal, w, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
        elif target == "GL_TEXTURE_2D":
            gl.glTexImage2D(tgt, level, internal, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
        else:
            gl.glTexImage3D(tgt, level, internal, w, h, d, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
    for pname, value in params.items():
        if isinstance(value, str):
            gl.glTexParameteri(tgt, getattr(gl, pname), getattr(gl, value))
        elif isinstance(value, tuple):
            gl.glTexParameterfv(tgt, getattr(gl, pname), np.asarray(value, F32))
        elif isinstance(value, float):
            gl.glTexParameterf(tgt, getattr(gl, pname), value)
        else:
            gl.glTexParameteri(tgt, getattr(gl, pname), value)
    gl.glEnable(tgt)
    return name


def random_levels(rng, w, h, d, channels, count=1):
    """`count` mipmap levels of random texels, each level halving the size."""
    levels = []
    for _ in range(count):
        levels.append(rng.integers(0, 256, (d, h, w, channels), dtype=np.uint8))
        w, h, d = max(w // 2, 1), max(h // 2, 1), max(d // 2, 1)
    return levels


def quad(gl, corners, texcoords, colors=None, units=1):
    """One GL_QUADS quad: corners (4, 2 or 3 or 4), texcoords (4, 4) for every unit (or a list
    per unit), colours (4, 4) or white."""
    gl.glBegin(gl.GL_QUADS)
    for i in range(4):
        if colors is not None:
            gl.glColor4f(*(float(c) for c in colors[i]))
        for u in range(units):
            tc = texcoords[u][i] if isinstance(texcoords, list) else texcoords[i]
            gl.glMultiTexCoord4f(gl.GL_TEXTURE0 + u, *(float(c) for c in tc))
        v = [float(c) for c in corners[i]]
        (gl.glVertex2f if len(v) == 2 else gl.glVertex3f if len(v) == 3 else gl.glVertex4f)(*v)
    gl.glEnd()


class Tally:
    def __init__(self, name):
        self.name, self.pixels, self.different, self.max_diff = name, 0, 0, 0

    def add(self, soft, mesa, label=""):
        diff = np.abs(soft.astype(int) - mesa.astype(int)).max(-1)
        self.pixels += diff.size
        self.different += int((diff > 0).sum())
        self.max_diff = max(self.max_diff, int(diff.max()))
        if diff.any():
            ys, xs = np.nonzero(diff)
            print(f"  {self.name} {label}: {int((diff > 0).sum())} px differ (max {int(diff.max())}), "
                  f"first at x={xs[0]} y={ys[0]}: soft {soft[ys[0], xs[0]]} mesa {mesa[ys[0], xs[0]]}")
        return diff

    def report(self) -> bool:
        same = 1.0 - self.different / max(self.pixels, 1)
        print(f"{self.name:10s} {same:.6f} identical of {self.pixels} pixels, max difference {self.max_diff}")
        return self.different == 0


WRAPS = ("GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER", "GL_MIRRORED_REPEAT")
FILTERS = ("GL_NEAREST", "GL_LINEAR")
W = H = 64


def probe_magnify(rng, quick):
    tally = Tally("magnify")
    shapes = (("GL_TEXTURE_2D", (8, 8, 1)), ("GL_TEXTURE_2D", (5, 3, 1)), ("GL_TEXTURE_1D", (8, 1, 1)),
              ("GL_TEXTURE_3D", (4, 4, 4)))
    for target, (w, h, d) in shapes:
        for wrap_s in WRAPS:
            for filt in FILTERS:
                wrap_t = WRAPS[rng.integers(len(WRAPS))] if not quick else wrap_s
                levels = random_levels(rng, w, h, d, 4)
                border = tuple(float(c) for c in rng.random(4))
                lo, hi = -0.6 + rng.random() * 0.1, 1.7 - rng.random() * 0.1
                r = rng.random()
                tc = np.array([[lo, lo, r, 1], [hi, lo, 1 - r, 1], [hi, hi, r, 1], [lo, hi, 1 - r, 1]], F32)
                if target == "GL_TEXTURE_3D":
                    tc[:, 2] = [lo, hi, hi, lo]
                for size in (W, 0.7 * W):     # magnified, then a little minified on a smaller quad

                    def draw(gl):
                        upload(gl, target, levels, GL_TEXTURE_MIN_FILTER=filt, GL_TEXTURE_MAG_FILTER=filt,
                               GL_TEXTURE_WRAP_S=wrap_s, GL_TEXTURE_WRAP_T=wrap_t, GL_TEXTURE_WRAP_R=wrap_s,
                               GL_TEXTURE_BORDER_COLOR=border)
                        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
                        quad(gl, [[0.3, 0.2], [size - 0.1, 0.2], [size - 0.1, size], [0.3, size]], tc)
                    tally.add(*render_both(draw, W, H), f"{target} {w}x{h}x{d} {wrap_s}/{wrap_t} {filt} {size}")
                if quick:
                    break
    return tally


MIN_FILTERS = ("GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_NEAREST",
               "GL_NEAREST_MIPMAP_LINEAR", "GL_LINEAR_MIPMAP_LINEAR")


def _floor(gl, repeats, q_tilt=False, units=1):
    """A plane receding to the horizon under a perspective projection, `repeats` texture
    repeats along each axis; with q_tilt the far edge's coordinates carry q = 2."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 60)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    q = 2.0 if q_tilt else 1.0
    tc = np.array([[0, 0, 0, 1], [repeats, 0, 0, 1], [repeats * q, repeats * q, 0, q], [0, repeats * q, 0, q]], F32)
    quad(gl, [[-3, -1, -1.2], [3, -1, -1.2], [3, -1, -50], [-3, -1, -50]], tc, units=units)


def probe_minify(rng, quick):
    tally = Tally("minify")
    levels = random_levels(rng, 64, 64, 1, 4, count=7)
    cases = [dict(GL_TEXTURE_MIN_FILTER=f, GL_TEXTURE_MAG_FILTER=m) for f in MIN_FILTERS for m in FILTERS]
    cases += [dict(GL_TEXTURE_MIN_FILTER="GL_LINEAR_MIPMAP_LINEAR", GL_TEXTURE_LOD_BIAS=0.7),
              dict(GL_TEXTURE_MIN_FILTER="GL_NEAREST_MIPMAP_NEAREST", GL_TEXTURE_LOD_BIAS=-1.3),
              dict(GL_TEXTURE_MIN_FILTER="GL_LINEAR_MIPMAP_LINEAR", GL_TEXTURE_MIN_LOD=1.5, GL_TEXTURE_MAX_LOD=3.25),
              dict(GL_TEXTURE_MIN_FILTER="GL_NEAREST_MIPMAP_LINEAR", GL_TEXTURE_MAX_LOD=2.0),
              dict(GL_TEXTURE_MIN_FILTER="GL_LINEAR_MIPMAP_NEAREST", GL_TEXTURE_BASE_LEVEL=1, GL_TEXTURE_MAX_LEVEL=4),
              dict(GL_TEXTURE_MIN_FILTER="GL_LINEAR_MIPMAP_LINEAR", GL_TEXTURE_MIN_LOD=2.0, GL_TEXTURE_MAX_LOD=2.0),
              dict(GL_TEXTURE_MIN_FILTER="GL_LINEAR_MIPMAP_LINEAR", GL_TEXTURE_WRAP_S="GL_CLAMP",
                   GL_TEXTURE_WRAP_T="GL_MIRRORED_REPEAT")]
    if quick:
        cases = cases[::5]
    for case in cases:
        for repeats, tilt, unit_bias in ((8, False, 0.0), (3, True, 0.5)):
            def draw(gl):
                upload(gl, "GL_TEXTURE_2D", levels, **case)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
                if unit_bias:
                    gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, unit_bias)
                _floor(gl, repeats, tilt)
            tally.add(*render_both(draw, W, H), f"{case} repeats {repeats} tilt {tilt}")
    return tally


ENV_MODES = ("GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD")
COMBINE_RECIPES = [
    dict(GL_COMBINE_RGB="GL_MODULATE", GL_COMBINE_ALPHA="GL_ADD", GL_RGB_SCALE=2.0),
    dict(GL_COMBINE_RGB="GL_ADD_SIGNED", GL_COMBINE_ALPHA="GL_SUBTRACT", GL_SOURCE1_RGB="GL_CONSTANT",
         GL_OPERAND1_RGB="GL_ONE_MINUS_SRC_COLOR", GL_ALPHA_SCALE=4.0),
    dict(GL_COMBINE_RGB="GL_INTERPOLATE", GL_COMBINE_ALPHA="GL_INTERPOLATE", GL_SOURCE2_RGB="GL_PRIMARY_COLOR",
         GL_OPERAND2_RGB="GL_SRC_ALPHA", GL_SOURCE2_ALPHA="GL_TEXTURE", GL_OPERAND2_ALPHA="GL_ONE_MINUS_SRC_ALPHA"),
    dict(GL_COMBINE_RGB="GL_SUBTRACT", GL_COMBINE_ALPHA="GL_REPLACE", GL_SOURCE0_RGB="GL_CONSTANT",
         GL_SOURCE0_ALPHA="GL_PRIMARY_COLOR", GL_OPERAND0_ALPHA="GL_ONE_MINUS_SRC_ALPHA"),
    dict(GL_COMBINE_RGB="GL_DOT3_RGB", GL_COMBINE_ALPHA="GL_MODULATE", GL_SOURCE1_RGB="GL_PRIMARY_COLOR"),
    dict(GL_COMBINE_RGB="GL_DOT3_RGBA", GL_SOURCE1_RGB="GL_CONSTANT", GL_RGB_SCALE=2.0),
    dict(GL_COMBINE_RGB="GL_REPLACE", GL_COMBINE_ALPHA="GL_MODULATE", GL_OPERAND0_RGB="GL_SRC_ALPHA",
         GL_OPERAND1_ALPHA="GL_ONE_MINUS_SRC_ALPHA"),
]


def _env(gl, mode, color, recipe=None):
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, mode))
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, np.asarray(color, F32))
    for pname, value in (recipe or {}).items():
        if isinstance(value, float):
            gl.glTexEnvf(gl.GL_TEXTURE_ENV, getattr(gl, pname), value)
        else:
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, getattr(gl, pname), getattr(gl, value))


def _colored_quad(gl, rng, units=1):
    colors = rng.random((4, 4)).astype(F32)
    tc = np.array([[0, 0, 0, 1], [1, 0, 0, 1], [1, 1, 0, 1], [0, 1, 0, 1]], F32)
    quad(gl, [[0, 0], [W, 0], [W, H], [0, H]], tc, colors, units=units)


def probe_env(rng, quick):
    tally = Tally("env")
    cases = [(m, f, None) for m in ENV_MODES for f in BASE_FORMATS]
    cases += [("GL_COMBINE", f, r) for r in COMBINE_RECIPES for f in ("GL_RGBA", "GL_LUMINANCE_ALPHA")]
    if quick:
        cases = cases[::4]
    for mode, fmt, recipe in cases:
        levels = random_levels(rng, 16, 16, 1, SOURCE_OF[fmt][1])
        env_color = rng.random(4)
        seed = int(rng.integers(1 << 30))

        def draw(gl):
            upload(gl, "GL_TEXTURE_2D", levels, fmt, GL_TEXTURE_MIN_FILTER="GL_LINEAR",
                   GL_TEXTURE_MAG_FILTER="GL_LINEAR")
            _env(gl, mode, env_color, recipe)
            _colored_quad(gl, np.random.default_rng(seed))
        tally.add(*render_both(draw, W, H), f"{mode} {fmt} {recipe}")
    return tally


def probe_multi(rng, quick):
    tally = Tally("multi")
    for n_units in ((2,) if quick else (2, 4)):
        setups = []
        for u in range(n_units):
            fmt = BASE_FORMATS[rng.integers(len(BASE_FORMATS))]
            mode = ENV_MODES[rng.integers(len(ENV_MODES))]
            setups.append((fmt, mode, random_levels(rng, 8 << u, 8, 1, SOURCE_OF[fmt][1]), rng.random(4)))
        crossbar = dict(GL_COMBINE_RGB="GL_MODULATE", GL_SOURCE0_RGB="GL_TEXTURE0", GL_SOURCE1_RGB="GL_PREVIOUS",
                        GL_COMBINE_ALPHA="GL_REPLACE", GL_SOURCE0_ALPHA="GL_TEXTURE1")
        seed = int(rng.integers(1 << 30))
        for last_combine in (False, True):
            def draw(gl):
                for u, (fmt, mode, levels, color) in enumerate(setups):
                    gl.glActiveTexture(gl.GL_TEXTURE0 + u)
                    upload(gl, "GL_TEXTURE_2D", levels, fmt, GL_TEXTURE_MIN_FILTER="GL_NEAREST",
                           GL_TEXTURE_MAG_FILTER="GL_LINEAR")
                    if last_combine and u == n_units - 1:
                        _env(gl, "GL_COMBINE", color, crossbar)
                    else:
                        _env(gl, mode, color)
                gl.glActiveTexture(gl.GL_TEXTURE0)
                _colored_quad(gl, np.random.default_rng(seed), units=n_units)
            tally.add(*render_both(draw, W, H), f"{n_units} units {setups[0][:2]} crossbar {last_combine}")
    return tally


def probe_points(rng, quick):
    tally = Tally("points")
    levels = random_levels(rng, 8, 8, 1, 4, count=4)
    colors = rng.random((100, 4))
    coords = rng.random((100, 2)) * 3 - 1
    for size, min_filter in ((3.0, "GL_LINEAR_MIPMAP_LINEAR"), (1.0, "GL_LINEAR")):
        def draw(gl):
            upload(gl, "GL_TEXTURE_2D", levels, GL_TEXTURE_MIN_FILTER=min_filter,
                   GL_TEXTURE_MAG_FILTER="GL_NEAREST")
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
            gl.glPointSize(size)
            gl.glBegin(gl.GL_POINTS)
            for i in range(100):
                gl.glColor4f(*(float(c) for c in colors[i]))
                gl.glTexCoord2f(float(coords[i, 0]), float(coords[i, 1]))
                gl.glVertex2f(float(2 + (i % 10) * 6), float(2 + (i // 10) * 6))
            gl.glEnd()
        tally.add(*render_both(draw, W, H), f"size {size} {min_filter}")
    return tally


def probe_lerp(rng, quick):
    """The environments' INTERPOLATE on exactly known inputs: a 256-texel intensity ramp
    (NEAREST, one texel per pixel column) under GL_BLEND, flat-shaded rows of random colours and
    a random environment colour: every value of the interpolation weight against many colours."""
    tally = Tally("lerp")
    ramp = np.arange(256, dtype=np.uint8).reshape(1, 1, 256, 1)
    for trial in range(2 if quick else 6):
        env_color = rng.random(4)
        rows = rng.random((H, 4))

        def draw(gl):
            upload(gl, "GL_TEXTURE_2D", [ramp], "GL_INTENSITY", GL_TEXTURE_MIN_FILTER="GL_NEAREST",
                   GL_TEXTURE_MAG_FILTER="GL_NEAREST")
            _env(gl, "GL_BLEND", env_color)
            gl.glShadeModel(gl.GL_FLAT)
            for y in range(H):
                quad(gl, [[0, y], [256, y], [256, y + 1], [0, y + 1]],
                     np.array([[0, 0.5, 0, 1], [1, 0.5, 0, 1], [1, 0.5, 0, 1], [0, 0.5, 0, 1]], F32),
                     np.repeat(rows[y:y + 1], 4, axis=0))
            gl.glShadeModel(gl.GL_SMOOTH)
        tally.add(*render_both(draw, 256, H), f"trial {trial}")
    return tally


PROBES = {"magnify": probe_magnify, "minify": probe_minify, "env": probe_env, "multi": probe_multi,
          "points": probe_points, "lerp": probe_lerp}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("probes", nargs="*", choices=[[]] + list(PROBES), default=[])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--seed", type=int, default=9)
    args = parser.parse_args(argv)
    ok = True
    for name in args.probes or PROBES:
        ok &= PROBES[name](np.random.default_rng(args.seed), args.quick).report()
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
