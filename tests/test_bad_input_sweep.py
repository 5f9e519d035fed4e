"""Every public entry point fed arguments of the wrong type, one argument at a time: softrender
raises what PyOpenGL raises on Mesa (the exception's type; a GLError's code), never an exception
from the engine's insides.

The sweep: each implemented function of softrender.GL and softrender.GLU (not the NotBuilt
stand-ins), each of its required positional arguments in turn replaced by three of BAD_VALUES
(None, a string, nested lists of the wrong depth, arrays of the wrong dtype or shape; a different
three for each function and argument), the other arguments 0. PyOpenGL over OSMesa llvmpipe runs the same cases in a child process (this file as a script),
one fresh context per function, writing one JSON line per case; where Mesa or libGLU crashes on a
case (a NULL pointer PyOpenGL passed on), the child is started again after that case, and that
case is only required to raise one of ALLOWED. softrender.GLUT (freeglut's errors without a
window are GlutError) is swept on softrender alone and held to ALLOWED.

The other arguments are 0, so where PyOpenGL looks an argument up before it converts the others
(an image call's type, a pointer's data) the two may differ over which argument fails first; the
functions that still differ in some case are listed in tests/bad_input_known_GL.txt and
bad_input_known_GLU.txt (measured; the README says where they stand).
"""
from __future__ import annotations

import ctypes
import inspect
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
W = H = 8

BAD_VALUES = {
    "None": lambda: None,
    "str": lambda: "abc",
    "ragged": lambda: [[1.0, [2.0]], 3.0],
    "deep": lambda: [[[1.0, 2.0], [3.0, 4.0]]],
    "complex": lambda: np.zeros(4, np.complex64),
    "strings": lambda: np.array(["a", "b", "c", "d"]),
    "shape": lambda: np.zeros((2, 3, 5), np.float32),
    "object": lambda: object(),
}
PER_ARGUMENT = 3      # bad values tried per argument (bad_values_for)
# What a wrong argument may raise, whatever PyOpenGL did with it: ctypes' and PyOpenGL's own
# conversion errors and GL's.
ALLOWED = ("GLError", "ArgumentError", "TypeError", "ValueError", "NullFunctionError",
           "CopyError", "ImageDataError", "OverflowError", "GlutError")
# Calls left out: they wait for events, end the process, or swap contexts under the sweep.
SKIPPED = {"glutMainLoop", "glutMainLoopEvent", "glutLeaveMainLoop", "glutExit", "glutInit",
           "glutCreateWindow", "glutCreateSubWindow", "glutDestroyWindow", "glutSetWindow",
           "glutEnterGameMode", "glutLeaveGameMode", "glutFullScreen", "glutFullScreenToggle"}


MARK = "@case "     # the child's result lines
OBJECT_PARAMETERS = {"quad": "gluNewQuadric", "tess": "gluNewTess", "nurb": "gluNewNurbsRenderer"}


def _parameters(function) -> list[str] | None:
    """The names of the function's required positional parameters."""
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return None
    return [p.name for p in signature.parameters.values()
            if p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]


def cases(module) -> list[tuple[str, list[str], int, str]]:
    """(function, its parameters, argument position, bad value name) for every implemented
    function of `module`."""
    found = []
    for name in sorted(n for n in dir(module) if n.startswith("gl") and n not in SKIPPED):
        function = getattr(module, name)
        if not callable(function) or not function:      # NotBuilt stand-ins are false
            continue
        parameters = _parameters(function) or []
        for position in range(len(parameters)):
            found.extend((name, parameters, position, bad) for bad in bad_values_for(name, position))
    return found


def bad_values_for(name: str, position: int) -> list[str]:
    """PER_ARGUMENT of BAD_VALUES for one argument, a different run of them for each function and
    position (a fixed rule: sum of the name's characters), so that the sweep meets every bad value
    across the functions at a third of the cost of all of them everywhere."""
    names = list(BAD_VALUES)
    start = (sum(map(ord, name)) + 3 * position) % len(names)
    return [names[(start + k) % len(names)] for k in range(PER_ARGUMENT)]


def outcome(function, arguments: list, position: int, bad: str) -> str:
    """What one call did: "ok", "GLError 1280", or the exception type's name."""
    args = list(arguments)
    args[position] = BAD_VALUES[bad]()
    try:
        function(*args)
    except Exception as exc:     # noqa: BLE001 -- the type is what is compared
        if type(exc).__name__ == "GLError":
            return f"GLError {int(getattr(exc, 'err', 0) or 0)}"
        return type(exc).__name__
    return "ok"


def neutral_arguments(parameters: list[str], glu) -> list:
    """0 for every argument, a new GLU object for a quadric, tessellator or NURBS renderer."""
    return [getattr(glu, OBJECT_PARAMETERS[p])() if p in OBJECT_PARAMETERS else 0 for p in parameters]


def run_cases(case_list, gl, glu, new_context, out=None) -> list[str]:
    """Each case's outcome; a fresh context for each function's cases."""
    results, current = [], None
    for index, (name, parameters, position, bad) in enumerate(case_list):
        if name != current:
            new_context()
            current = name
        function = getattr(glu if name.startswith("glu") and not name.startswith("glut") else gl, name, None)
        if function is None or not bool(function):
            result = "absent"
        else:
            result = outcome(function, neutral_arguments(parameters, glu), position, bad)
        results.append(result)
        if out is not None:
            out.write(json.dumps([index, result]) + "\n")
            out.flush()
    return results


# ---------------------------------------------------------------------------------------------
# child side: PyOpenGL over OSMesa llvmpipe

def _mesa_child(cases_path: str, start: int) -> None:
    os.environ["PYOPENGL_PLATFORM"] = "osmesa"
    os.environ["GALLIUM_DRIVER"] = "llvmpipe"
    import OpenGL
    OpenGL.ERROR_CHECKING = True
    from OpenGL import GL, GLU, osmesa
    kept = []

    def new_context():
        context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
        buffer = np.zeros((H, W, 4), dtype=np.uint8)
        if not context or not osmesa.OSMesaMakeCurrent(context, buffer, GL.GL_UNSIGNED_BYTE, W, H):
            raise RuntimeError("cannot make an OSMesa llvmpipe context")
        kept.append((context, buffer))     # never destroyed: Mesa 22.3 can crash destroying them

    case_list = [tuple(c) for c in json.loads(Path(cases_path).read_text())]
    # the first case's function gets its context even when the run starts inside its cases
    run_cases(case_list[start:], GL, GLU, new_context, _Offset(sys.stdout, start))
    sys.stdout.write(MARK + json.dumps(["done"]) + "\n")


class _Offset:
    """Writes run_cases' lines with indices counted from `start`."""

    def __init__(self, out, start):
        self.out, self.start = out, start

    def write(self, line):
        index, result = json.loads(line)
        self.out.write(MARK + json.dumps([index + self.start, result]) + "\n")

    def flush(self):
        self.out.flush()


def mesa_outcomes(case_list, folder: Path) -> list[str]:
    """PyOpenGL's outcome of each case, "crash" where the child died in it (then it starts again
    after that case)."""
    path = folder / "cases.json"
    path.write_text(json.dumps(case_list))
    found: list[str] = ["missing"] * len(case_list)
    start = 0
    while start < len(case_list):
        child = subprocess.run([sys.executable, __file__, str(path), str(start)], capture_output=True,
                               text=True, cwd=str(ROOT), timeout=600)
        last, finished = start - 1, False
        for line in child.stdout.splitlines():
            if not line.startswith(MARK):
                continue        # PyOpenGL prints now and then
            record = json.loads(line[len(MARK):])
            if record == ["done"]:
                finished = True
            else:
                last, found[record[0]] = record[0], record[1]
        if finished:
            break
        found[last + 1] = "crash"
        start = last + 2
    return found


# ---------------------------------------------------------------------------------------------
# parent side

def softrender_outcomes(case_list, gl=None) -> list[str]:
    import softrender
    from softrender import GL, GLU, gl_base
    softrender.ERROR_CHECKING = True
    try:
        return run_cases(case_list, gl or GL, GLU, lambda: softrender.Context(W, H).make_current())
    finally:
        # A glBegin whose argument fails to convert leaves error checking paused until a glEnd,
        # as PyOpenGL's does (process-wide, in both): the tests after this one expect it on.
        gl_base.checking_paused = False


def _differences(case_list, expected, got) -> list[str]:
    problems = []
    for (name, _, position, bad), mesa, ours in zip(case_list, expected, got):
        if mesa in ("crash", "absent", "missing"):
            if ours != "ok" and ours.split()[0] not in ALLOWED:
                problems.append(f"{name} argument {position} = {bad}: softrender raises {ours} "
                                f"(PyOpenGL on Mesa: {mesa})")
        elif mesa != ours:
            problems.append(f"{name} argument {position} = {bad}: PyOpenGL on Mesa {mesa}, softrender {ours}")
    return problems


def _known(module_name: str) -> set[str]:
    return set((ROOT / "tests" / f"bad_input_known_{module_name}.txt").read_text().split())


@pytest.mark.parametrize("module_name", ("GL", "GLU"))
def test_wrong_types_raise_what_pyopengl_raises(module_name, tmp_path):
    """Every case the same as PyOpenGL on Mesa, but for the functions still listed in
    tests/bad_input_known_{GL,GLU}.txt (work not done: each still differs in some case, and the
    test fails when one no longer does, so that the list only shrinks)."""
    import importlib
    case_list = cases(importlib.import_module(f"softrender.{module_name}"))
    assert len(case_list) > (2000 if module_name == "GL" else 400)
    got = softrender_outcomes(case_list)
    expected = mesa_outcomes(case_list, tmp_path)
    known = _known(module_name)
    problems = _differences(case_list, expected, got)
    new = [p for p in problems if p.split()[0] not in known]
    fixed = sorted(known - {p.split()[0] for p in problems})
    crashes = sum(1 for e in expected if e == "crash")
    assert not new, (f"{len(new)} of {len(case_list)} cases differ outside the known list ({crashes} crash "
                     f"PyOpenGL on Mesa):\n" + "\n".join(new[:80]))
    assert not fixed, f"these functions now agree with PyOpenGL; take them off the known list: {fixed}"


def test_glut_wrong_types_raise_conversion_errors():
    from softrender import GLUT
    case_list = cases(GLUT)
    got = softrender_outcomes(case_list, GLUT)
    problems = [f"{name} argument {position} = {bad}: {ours}"
                for (name, _, position, bad), ours in zip(case_list, got)
                if ours != "ok" and ours.split()[0] not in ALLOWED]
    assert not problems, "\n".join(problems[:60])


def test_the_sweep_tells_outcomes_apart():
    """A conversion error, a GL error and success are three outcomes, and a difference shows."""
    import softrender
    from softrender import GL
    softrender.ERROR_CHECKING = True
    softrender.Context(W, H).make_current()
    assert outcome(GL.glColor3f, [0, 0, 0], 1, "str") == "ArgumentError"
    assert outcome(lambda x: GL.glEnable(0x1234), [0], 0, "None") == "GLError 1280"
    assert outcome(lambda x: None, [0], 0, "None") == "ok"
    assert _differences([("f", ["x"], 0, "None")], ["GLError 1280"], ["IndexError"])
    assert _differences([("f", ["x"], 0, "None")], ["crash"], ["IndexError"])
    assert not _differences([("f", ["x"], 0, "None")], ["crash"], ["TypeError"])


if __name__ == "__main__":
    _mesa_child(sys.argv[1], int(sys.argv[2]))
