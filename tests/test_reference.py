"""The Mesa reference engines render what the OpenGL spec says, through the trace/engine path.

A process hosts one Mesa driver and platform, so every configuration is probed in a child process
running this file as a script (`python tests/test_reference.py ENGINE`), which prints its findings
as JSON; the tests compare them with the spec.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MESA_CONFIGS = ("llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")
W, H = 16, 12    # not square, so a transposed read-back cannot pass

GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT = 0x4000, 0x0100
GL_DEPTH_TEST, GL_QUADS, GL_TRIANGLES = 0x0B71, 0x0007, 0x0004
GL_SELECT, GL_RENDER = 0x1C02, 0x1C00
GL_DEPTH_BITS, GL_STENCIL_BITS = 0x0D56, 0x0D57
GL_MODELVIEW_MATRIX, GL_PROJECTION = 0x0BA6, 0x1701


# ---------------------------------------------------------------------------------------------
# child side: runs inside a process configured for one Mesa engine

def _scene_trace():
    """Clear to grey 0.5, then a red quad at z = 0 over the lower half only (identity matrices)."""
    from conformance.trace import Trace
    trace = Trace("reference-basics", "reference", W, H)
    trace.calls += [
        ("glClearColor", (0.5, 0.5, 0.5, 1.0)),
        ("glEnable", (GL_DEPTH_TEST,)),
        ("glClear", (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,)),
        ("glBegin", (GL_QUADS,)),
        ("glColor3f", (1.0, 0.0, 0.0)),
        ("glVertex2f", (-1.0, -1.0)),
        ("glVertex2f", (1.0, -1.0)),
        ("glVertex2f", (1.0, 0.0)),
        ("glVertex2f", (-1.0, 0.0)),
        ("glEnd", ()),
        ("glGetError", ()),
    ]
    return trace


def probe(name: str) -> dict:
    from reference import mesa
    driver, _, platform = name.partition("-")
    platform = platform or "osmesa"
    mesa.configure(driver, platform)
    from conformance import engines

    found: dict = {}
    engine = engines.open_engine(name, W, H)
    gl, glu, glut = engine.gl, engine.glu, engine.glut
    found["name"] = engine.name
    found["info"] = engine.info()
    found["depth_bits"] = int(gl.glGetIntegerv(GL_DEPTH_BITS))
    found["stencil_bits"] = int(gl.glGetIntegerv(GL_STENCIL_BITS))
    found["buffers"] = [int(gl.glGetIntegerv(0x0C01)), int(gl.glGetIntegerv(0x0C02)),   # draw, read
                        int(gl.glGetBooleanv(0x0C32))]                              # doublebuffer

    result = engines.render(engine, _scene_trace(), repeat=2)
    found["color"] = result.color.tolist()
    found["color_dtype"] = str(result.color.dtype)
    found["depth"] = result.depth.tolist()
    found["depth_dtype"] = str(result.depth.dtype)
    found["outputs"] = result.outputs
    found["ms"] = result.ms

    # Selection: PyOpenGL parses the hit records only if it finds the select buffer it stored
    # for this context, which on OSMesa needs the context-pointer workaround.
    select_buffer = gl.glSelectBuffer(64)
    gl.glRenderMode(GL_SELECT)
    gl.glInitNames()
    gl.glPushName(7)
    gl.glBegin(GL_TRIANGLES)
    gl.glVertex3f(-1.0, -1.0, 0.0)
    gl.glVertex3f(1.0, -1.0, 0.0)
    gl.glVertex3f(0.0, 1.0, 0.0)
    gl.glEnd()
    try:
        records = gl.glRenderMode(GL_RENDER)
        found["select"] = [[float(r.near), float(r.far), [int(n) for n in r.names]] for r in records]
    except Exception as exc:
        found["select"] = f"{type(exc).__name__}: {exc}"
    found["select_raw"] = [int(v) for v in select_buffer[:4]]
    found["render_mode_again"] = int(gl.glRenderMode(GL_RENDER))

    # GLU reaches the same context.
    gl.glMatrixMode(GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(90.0, 1.0, 1.0, 3.0)
    found["perspective"] = gl.glGetFloatv(0x0BA7).tolist()   # GL_PROJECTION_MATRIX
    gl.glLoadIdentity()

    # freeglut geometry runs without glutInit.
    if glut is not None:
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glut.glutSolidSphere(0.8, 12, 8)
        color, _ = engines.read_back(engine)
        found["glut_pixels"] = int((color[..., 1] < 64).sum())   # red on grey
        found["glut_font_widths"] = [int(glut.glutBitmapWidth("GLUT_BITMAP_8_BY_13", ord("H"))),
                                     int(glut.glutBitmapWidth(3, ord("H")))]
        try:
            glut.glutSwapBuffers()
            found["glut_window_call"] = "accepted"
        except NotImplementedError as exc:
            found["glut_window_call"] = str(exc)
    found["error_at_end"] = int(gl.glGetError())
    engine.close()

    # A second, fresh context in the same process works; a different driver is refused.
    again = engines.open_engine(name, 3, 5)
    found["second_viewport"] = again.gl.glGetIntegerv(0x0BA2).tolist()
    again.close()
    other = "softpipe" if driver == "llvmpipe" else "llvmpipe"
    try:
        mesa.configure(other, platform)
        found["reconfigure"] = "accepted"
    except mesa.ReferenceSetupError as exc:
        found["reconfigure"] = str(exc)
    return found


def probe_early_import() -> dict:
    """OpenGL imported (with error checking on) before configure(): configure must refuse."""
    import OpenGL.GL  # noqa: F401
    from reference import mesa
    try:
        mesa.configure("llvmpipe", "osmesa")
        return {"refused": ""}
    except mesa.ReferenceSetupError as exc:
        return {"refused": str(exc)}


# ---------------------------------------------------------------------------------------------
# parent side

def _run_children(names):
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    for key in ("PYOPENGL_PLATFORM", "GALLIUM_DRIVER"):
        env.pop(key, None)
    children = {name: subprocess.Popen([sys.executable, __file__, name], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, env=env, cwd=str(ROOT))
                for name in names}
    results = {}
    for name, child in children.items():
        out, err = child.communicate(timeout=120)
        if child.returncode != 0:
            results[name] = {"failed": f"exit {child.returncode}: {err.decode()[-2000:]}"}
        else:
            results[name] = json.loads(out.decode().strip().splitlines()[-1])
    return results


@pytest.fixture(scope="module")
def probes():
    return _run_children(MESA_CONFIGS + ("early-import",))


@pytest.fixture(params=MESA_CONFIGS)
def found(request, probes):
    result = probes[request.param]
    assert "failed" not in result, result.get("failed")
    return result


def test_context_has_24_bit_depth_and_the_asked_driver(found):
    driver = found["name"].split("-")[0]
    platform = "egl" if found["name"].endswith("-egl") else "osmesa"
    info = found["info"]
    assert found["depth_bits"] == 24
    assert found["stencil_bits"] == 8
    assert driver in info["renderer"]
    assert info["platform"] == platform
    assert "Compatibility Profile" in info["version"] or float(info["version"].split()[0]) < 3.2
    assert re.fullmatch(r"\d+\.\d+\.\d+", info["mesa"])
    assert f"Mesa {info['mesa']}" in info["version"]


def test_single_front_buffer_on_every_platform(found):
    assert found["buffers"] == [0x0404, 0x0404, 0]     # GL_FRONT, GL_FRONT, not double-buffered


def test_clear_colour_and_row_zero_at_the_bottom(found):
    color = found["color"]
    assert found["color_dtype"] == "uint8"
    assert (len(color), len(color[0]), len(color[0][0])) == (H, W, 4)
    for y in range(H):
        expected = [255, 0, 0, 255] if y < H // 2 else [128, 128, 128, 255]   # 0.5 -> 128
        assert all(pixel == expected for pixel in color[y]), (y, color[y][:2])


def test_depth_of_a_quad_at_z0_is_half_range(found):
    depth = found["depth"]
    assert found["depth_dtype"] == "uint32"
    assert (len(depth), len(depth[0])) == (H, W)
    half = round(0.5 * (2 ** 24 - 1))     # 8388608: llvmpipe rounds
    # softpipe truncates z * (2^24 - 1) (MESA_RULES.md), one unit lower.
    allowed = {half} if found["name"].startswith("llvmpipe") else {half, half - 1}
    for y in range(H):
        values = set(depth[y])
        assert values <= (allowed if y < H // 2 else {2 ** 24 - 1}), (y, values)


def test_replay_outputs_and_timing(found):
    assert found["outputs"] == [{"index": 10, "call": "glGetError", "value": 0}]
    assert len(found["ms"]) == 2 and all(ms > 0 for ms in found["ms"])
    assert found["error_at_end"] == 0


def test_select_mode_returns_hit_records(found):
    near = 2147483648 / (2 ** 32 - 1)    # z_window 0.5 stored as (GLuint)(0.5 * 0xffffffff)
    assert found["select"] == [[near, near, [7]]]
    assert found["select_raw"] == [1, 2147483648, 2147483648, 7]
    assert found["render_mode_again"] == 0


def test_glu_and_glut_work_on_the_reference(found):
    perspective = found["perspective"]
    assert perspective[0][0] == pytest.approx(1.0)        # cot(45 deg) / aspect 1
    assert perspective[2][3] == pytest.approx(-1.0)       # GL column-major, read row by row
    assert perspective[3][2] == pytest.approx(-3.0)       # -2 f n / (f - n)
    assert found.get("glut_pixels", 0) > 20               # a sphere of radius 0.8 drew
    assert found["glut_font_widths"] == [8, 8]             # fonts by name or Windows-style id
    assert "needs a window" in found["glut_window_call"]   # refused, not a process exit


def test_fresh_context_and_one_driver_per_process(found):
    assert found["second_viewport"] == [0, 0, 3, 5]
    assert "already hosts" in found["reconfigure"]


def test_configure_refuses_after_opengl_was_imported(probes):
    refused = probes["early-import"]
    assert "failed" not in refused, refused.get("failed")
    assert "before reference.mesa.configure()" in refused["refused"]
    assert "ERROR_CHECKING" in refused["refused"]


def test_debian_packages_are_listed_and_installed():
    from reference.mesa import DEBIAN_PACKAGES
    for package in ("libosmesa6", "libegl1", "libegl-mesa0", "libgl1-mesa-dri", "libglu1-mesa"):
        assert package in DEBIAN_PACKAGES
    if shutil.which("dpkg-query") is None:
        pytest.skip("not a Debian system")
    listed = subprocess.run(["dpkg-query", "-W", "-f", "${Package} ${db:Status-Status}\\n",
                             *DEBIAN_PACKAGES], capture_output=True, text=True)
    installed = {line.split()[0].split(":")[0] for line in listed.stdout.splitlines()
                 if line.endswith(" installed")}
    assert set(DEBIAN_PACKAGES) <= installed, set(DEBIAN_PACKAGES) - installed


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    target = sys.argv[1]
    findings = probe_early_import() if target == "early-import" else probe(target)
    sys.stdout.write(json.dumps(findings) + "\n")
