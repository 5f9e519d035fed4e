"""The reference for Phong shading (reference/phong.py): Mesa replaying glShadeModel(GL_PHONG_WIN)
through a GLSL 1.20 program.

Mesa is driven in a child process (one Mesa driver per process), running this file as a script,
which replays small traces on llvmpipe and prints the pictures as JSON. The tests check that the
program agrees with Mesa's own fixed-function lighting where per-pixel and per-vertex lighting
must agree (a flat quad under a directional light without specular: the same colour everywhere),
that it follows the lighting equation computed here from the spec where they differ (a point
light close above a quad), that without lighting it draws what Mesa's GL_SMOOTH draws, that
GL_SMOOTH after it gives Mesa's fixed function back, and that Mesa itself rejects the mode.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
N = 32
LIGHT = (12.0, 20.0, 6.0, 1.0)


# ---------------------------------------------------------------------------------------------
# the traces (recorded with softrender's constants, replayed on Mesa)

def _setup(gl, glu):
    gl.glViewport(0, 0, N, N)
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, N, 0.0, N, -10.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _quad(gl, colours=None):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for k, (x, y) in enumerate(((0, 0), (N, 0), (N, N), (0, N))):
        if colours:
            gl.glColor4f(*colours[k])
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def directional(mode):
    def draw(gl, glu, glut):
        _setup(gl, glu)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, [0.3, 0.5, 1.0, 0.0])
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, [0.1, 0.2, 0.1, 1.0])
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, [0.7, 0.5, 0.3, 1.0])
        gl.glShadeModel(mode)
        _quad(gl)
    return draw


def point_light(mode):
    def draw(gl, glu, glut):
        _setup(gl, glu)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, list(LIGHT))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.02)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, [0.5, 0.5, 0.5, 1.0])
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
        gl.glShadeModel(mode)
        _quad(gl)
    return draw


def unlit(mode):
    def draw(gl, glu, glut):
        _setup(gl, glu)
        gl.glShadeModel(mode)
        _quad(gl, [(1, 0, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (1, 1, 0, 0.5)])
    return draw


def phong_then_smooth(gl, glu, glut):
    point_light(gl.GL_PHONG_WIN)(gl, glu, glut)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glShadeModel(gl.GL_SMOOTH)
    _quad(gl)


def raw_phong_error(gl, glu, glut):
    gl.glShadeModel(gl.GL_PHONG_WIN)
    gl.glGetError()


GL_PHONG_WIN, GL_SMOOTH = 0x80EA, 0x1D01
CASES = {
    "directional_phong": directional(GL_PHONG_WIN), "directional_gouraud": directional(GL_SMOOTH),
    "point_phong": point_light(GL_PHONG_WIN), "point_gouraud": point_light(GL_SMOOTH),
    "unlit_phong": unlit(GL_PHONG_WIN), "unlit_gouraud": unlit(GL_SMOOTH),
    "phong_then_smooth": phong_then_smooth,
}


# ---------------------------------------------------------------------------------------------
# child side

def probe(engine_name: str) -> dict:
    from reference import mesa
    driver, _, platform = engine_name.partition("-")
    mesa.configure(driver, platform or "osmesa")
    from conformance import engines
    from conformance.trace import Trace, record
    found = {}
    for name, draw in CASES.items():
        engine = engines.open_engine(engine_name, N, N)
        result = engines.render(engine, record(draw, name, "phong", N, N))
        found[name] = {"color": result.color.tolist(), "outputs": result.outputs}
        engine.close()
    # Mesa's own answer to the mode, without the reference's replacement
    engine = engines.open_engine(engine_name, N, N)
    engine.gl.glShadeModel(GL_PHONG_WIN)
    found["raw_error"] = int(engine.gl.glGetError())
    engine.close()
    return found


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    print(json.dumps(probe(sys.argv[1])))
    sys.exit(0)


# ---------------------------------------------------------------------------------------------
# parent side

@pytest.fixture(scope="module")
def llvmpipe():
    env = dict(os.environ, PYTHONPATH=f"{ROOT}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    done = subprocess.run([sys.executable, __file__, "llvmpipe"], capture_output=True, text=True,
                          timeout=300, cwd=ROOT, env=env)
    if done.returncode:
        pytest.fail(f"the llvmpipe probe failed:\n{done.stderr[-3000:]}")
    found = json.loads(done.stdout.strip().splitlines()[-1])
    return {k: (np.array(v["color"], dtype=int) if isinstance(v, dict) else v) for k, v in found.items()}


def _default_rule(a, b):
    from conformance import metrics
    from conformance.scenes import DEFAULT_RULE
    m = metrics.compare(a.astype(np.uint8), b.astype(np.uint8), np.zeros(a.shape[:2], np.uint32),
                        np.zeros(a.shape[:2], np.uint32), 1.0).metrics
    return m["frac_gt1"] <= DEFAULT_RULE["frac_gt1"] and m["frac_gt8"] <= DEFAULT_RULE["frac_gt8"]


def test_flat_quad_agrees_with_mesa_gouraud(llvmpipe):
    """A directional light without specular lights a flat quad evenly: per pixel or per vertex."""
    phong, gouraud = llvmpipe["directional_phong"], llvmpipe["directional_gouraud"]
    assert gouraud[..., :3].max() > 100         # lit
    assert _default_rule(phong, gouraud)
    assert np.abs(phong - gouraud).max() <= 1


def test_point_light_follows_the_equation(llvmpipe):
    """The spec's equation per pixel (as tests/test_phong.py computes it), where Gouraud cannot."""
    from tests.test_phong import _expected_point_light
    expected = _expected_point_light()
    for c in range(3):
        assert np.abs(llvmpipe["point_phong"][..., c] - expected).max() <= 1
    assert np.abs(llvmpipe["point_gouraud"][..., 0] - expected).max() > 40


def test_without_lighting_it_is_mesa_smooth(llvmpipe):
    assert (llvmpipe["unlit_phong"] == llvmpipe["unlit_gouraud"]).all()


def test_smooth_gives_the_fixed_function_back(llvmpipe):
    assert (llvmpipe["phong_then_smooth"] == llvmpipe["point_gouraud"]).all()


def test_mesa_rejects_the_mode_itself(llvmpipe):
    assert llvmpipe["raw_error"] == 0x0500      # GL_INVALID_ENUM: why the reference replaces it
