"""The real-client suite: unmodified GLUT programs on softrender and on Mesa, frames compared by the
default rule (conformance/clients.py).

The programs of PyOpenGL-Demo 3.1.1 come from PyPI through run.sh's set-up; without them those
tests skip and say so. The harness itself is checked with this suite's own programs
(tests/programs/glut_*.py) through the GLUT runtime (softrender.glut_runtime.run_program, with
reference/glut.py for Mesa).
"""
from __future__ import annotations

from pathlib import Path

import pytest

from conformance import clients
from conformance.clients import Client

PROGRAMS_DIR = Path(__file__).resolve().parent / "programs"

# Need nothing of another issue: each part of issue 10 is in one of them (GLUT/gears.py: display
# lists; redbook/teapots.py: the teapot, in lists; GLUT/tom/text.py: bitmap fonts in lists;
# GLUT/tom/cone.py: OpenGL.ERROR_ON_COPY, GLfloat_4 and glutSolidCone; NeHe/lesson6.py: a texture
# loaded from the program's own folder; NeHe/lesson18.py: GLU quadrics of issue 12, every shape,
# with texture coordinates).
PASSING = ["redbook/hello.py", "redbook/cube.py", "NeHe/lesson1.py", "NeHe/lesson2.py",
           "NeHe/lesson3.py", "NeHe/lesson4.py", "NeHe/lesson5.py", "NeHe/lesson6.py",
           "GLUT/gears.py", "redbook/teapots.py", "GLUT/tom/text.py", "GLUT/tom/cone.py",
           "proesch/bezier/bezier.py", "NeHe/lesson18.py"]
# Needs what no issue covers (GLSL): softrender must stop on the import by name, not crash.
NEED_OTHER_ISSUE = {"GLUT/shader_test.py": ("OpenGL.GL.shaders",)}

needs_demo = pytest.mark.skipif(
    not clients.demo_available(),
    reason=f"PyOpenGL-Demo {clients.DEMO_VERSION} not fetched ({clients.demo_dir()}): bash run.sh setup")


def own(name: str, frames: int = 2, size=(48, 40)) -> Client:
    return Client(str(PROGRAMS_DIR / name), frames, size, "this suite's own program")


@needs_demo
def test_table_lists_every_glut_program_of_the_demo():
    assert sorted(clients.discover()) == sorted(clients.PROGRAMS)
    assert len(clients.PROGRAMS) == 59


def test_missing_demo_is_reported_not_raised(tmp_path, monkeypatch, capsys):
    from conformance import cli

    monkeypatch.setenv("SOFTRENDER_DEMO_DIR", str(tmp_path / "absent"))
    results = clients.run_suite(["redbook/hello.py", "NeHe/lesson1.py"])
    assert [r.verdict for r in results] == ["not-available"] * 2
    assert not any(r.failed for r in results)
    assert cli.main(["clients", "redbook/hello.py", "--out", str(tmp_path)]) == 0
    assert "bash run.sh setup" in capsys.readouterr().err
    assert "not available" in (tmp_path / "clients.html").read_text()


def test_missing_call_names_what_softrender_lacks():
    from softrender import GL

    try:                       # whatever softrender does with a call it lacks, its message names it
        GL.glUseProgram(0)
    except Exception as exc:  # noqa: BLE001
        message = f"{type(exc).__name__}: {exc}"
    else:
        pytest.skip("softrender implements glUseProgram now: pick another missing call")
    assert clients.missing_call(message) == "glUseProgram"
    assert clients.missing_call("ImportError: cannot import name 'GLfloat_3' from 'OpenGL.arrays' "
                                "(/x/y.py)") == "OpenGL.arrays.GLfloat_3"
    assert clients.missing_call("ModuleNotFoundError: No module named 'OpenGL.GLE'") == "OpenGL.GLE"
    assert clients.missing_call("NameError: name 'GLfloat_3' is not defined (at checker.py line 28)") \
        == "GLfloat_3"


def test_own_program_matches_mesa():
    [result] = clients.run_clients([own("glut_triangles.py", frames=3)])
    assert result.verdict == "pass", result.reason
    assert len(result.ref.frames) == 3 and result.ref.frames[0].shape == (40, 48, 4)
    # The idle callback turns the triangles between frames: the frames show an animation.
    assert (result.ref.frames[0] != result.ref.frames[2]).any()


def test_own_program_missing_call_is_named():
    [result] = clients.run_clients([own("glut_missing_call.py", frames=1)])
    assert result.ref.status == "ok", result.ref.error        # Mesa draws the square
    if result.verdict == "pass":
        pytest.skip("softrender builds glGenQueries now: pick another missing call")
    assert result.verdict == "softrender-error" and result.test.status == "error", result.reason
    assert result.call == "glGenQueries", result.reason


def test_endless_display_callback_is_stopped():
    [result] = clients.run_clients([own("glut_endless.py", frames=1)], timeout_s=8)
    for run in (result.test, result.ref):
        assert run.status == "timeout", run
        assert "never returns" in run.error or "time limit" in run.error, run.error
        assert run.seconds < 60


@pytest.fixture(scope="module")
def demo_results():
    results = clients.run_suite(PASSING + list(NEED_OTHER_ISSUE))
    return {r.client.path: r for r in results}


@needs_demo
@pytest.mark.parametrize("program", PASSING)
def test_demo_program_matches_mesa(demo_results, program):
    result = demo_results[program]
    assert result.verdict == "pass", result.reason


@needs_demo
@pytest.mark.parametrize("program", list(NEED_OTHER_ISSUE))
def test_demo_program_needing_another_issue_names_the_call(demo_results, program):
    result = demo_results[program]
    assert result.ref.status == "ok", result.ref.error
    assert result.verdict == "needs", result.reason
    assert result.test.status == "error", result.reason          # an error, not a crash or a hang
    assert result.call in NEED_OTHER_ISSUE[program], result.reason

