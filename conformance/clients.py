"""The real-client suite: the GLUT programs of PyOpenGL-Demo 3.1.1, unmodified, on softrender and
on Mesa, frame against frame.

run.sh fetches the demo's sdist from PyPI into ``.cache/pyopengl-demo`` (outside git); nothing of
it is vendored. Each program runs once per engine through ``softrender.glut_runtime.run_program``,
which gives every run a process of its own and a time limit, so a program that hangs or crashes
costs only itself; the two engines run side by side. Frames are compared by the default pass rule
of the scenes (``program_compare.compare_runs``).

``PROGRAMS`` is what a reading of each program says it needs; the runner does not trust it. A
program is judged by what happens: it passes when every frame matches Mesa's; when Mesa itself
cannot run it, it is reported as such; when softrender fails, the report names the first missing
call or feature from the error, and says whether the table expected that (an open issue) or not.
"""
from __future__ import annotations

import os
import re
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from softrender.glut_runtime import run_program

from .program_compare import compare_runs

DEMO_VERSION = "3.1.1"
DEMO_DIR_NAME = f"PyOpenGL-Demo-{DEMO_VERSION}"
REPO_ROOT = Path(__file__).resolve().parent.parent
# run.sh extracts the sdist here; SOFTRENDER_DEMO_DIR points elsewhere (the folder holding OpenGL_Demo/).
DEFAULT_DEMO_DIR = REPO_ROOT / ".cache" / "pyopengl-demo" / DEMO_DIR_NAME

TEST_ENGINE = "softrender"
REFERENCE = "llvmpipe"
DEFAULT_TIMEOUT_S = 240.0     # per program and engine: a cold numba cache compiles for a minute or more

# What a program can need beyond issue 10, as the report words it. The key is what PROGRAMS lists.
NEEDS = {
    "quadrics": "issue 12 (GLU quadrics: gluNewQuadric, gluSphere, gluCylinder, gluDisk)",
    "evaluators": "issue 12 (evaluators: glMap2f, glMapGrid2f, glEvalMesh2)",
    "nurbs": "issue 12 (GLU NURBS: gluNewNurbsRenderer, gluNurbsSurface, gluNurbsCurve)",
    "glsl": "GLSL shaders: outside OpenGL 1.x, which softrender implements (no issue)",
    "gle": "OpenGL.GLE (the GLE tubing library, libgle): not OpenGL 1.x, and not installed for Mesa either",
    "vbo": "buffer objects (ARB_vertex_buffer_object, OpenGL 1.5): no open issue covers them",
    "wgl": "Windows only (OpenGL.WGL, win32ui fonts): runs on neither engine here",
    "stereo": "quad-buffered stereo (GLUT_STEREO, glDrawBuffer(GL_BACK_LEFT)): llvmpipe has no stereo visual",
    "wall_clock": "a rotation from time.perf_counter (wall time): the headless runtime's clock stands in for time.time and time.sleep only",
}


@dataclass(frozen=True)
class Client:
    """One program of the demo: how long and how large to run it, and what reading it says it needs."""
    path: str                       # relative to OpenGL_Demo/ (or the sdist root for py2exe-example/)
    frames: int = 2
    size: tuple[int, int] = (64, 64)
    notes: str = ""
    needs: tuple[str, ...] = ()     # keys of NEEDS; empty: issue 10 alone should make it run

    @property
    def name(self) -> str:
        return self.path[:-3] if self.path.endswith(".py") else self.path

    @property
    def expected(self) -> str:
        return "; ".join(NEEDS[n] for n in self.needs) if self.needs else "issue 10"


def _c(path: str, frames: int = 2, size: tuple[int, int] = (64, 64), notes: str = "",
       needs: tuple[str, ...] = ()) -> tuple[str, Client]:
    return path, Client(path, frames, size, notes, needs)


# The 59 programs of the sdist that call glutMainLoop. Four draw random numbers (glutplane, lesson19,
# dots, texturedQuad): their frames match only where both engines' runs seed random and numpy.random
# alike, which the GLUT runtime's child process does not do yet. frames: single-buffered programs
# draw once (a frame is the display callback's glFlush); animated ones run a few idle or timer steps.
PROGRAMS: dict[str, Client] = dict([
    # redbook: the OpenGL Programming Guide's examples
    _c("redbook/hello.py", 1, notes="white rectangle, glOrtho"),
    _c("redbook/cube.py", 1, notes="glutWireCube under gluLookAt and glScalef"),
    _c("redbook/double.py", 3, notes="glRectf spun by the idle callback (after a mouse click: still at first)"),
    _c("redbook/drawf.py", 1, notes="glBitmap of an F from a ctypes-free byte string"),
    _c("redbook/fog.py", 1, notes="fog modes, glutSolidSphere, lighting"),
    _c("redbook/lines.py", 1, (96, 48), notes="line stipple and width"),
    _c("redbook/movelight.py", 1, notes="glutSolidTorus, glutWireCube, a light moved by the modelview"),
    _c("redbook/scene.py", 1, notes="glutSolidTorus, Cone, Sphere, lit"),
    _c("redbook/smooth.py", 1, notes="a smooth-shaded triangle"),
    _c("redbook/teapots.py", 1, (60, 72), notes="12 materials on glutSolidTeapot, display list"),
    # NeHe tutorials (GLUT ports)
    _c("NeHe/lesson1.py", 2, notes="clear only"),
    _c("NeHe/lesson2.py", 2, notes="a triangle and a quad"),
    _c("NeHe/lesson3.py", 2, notes="colours"),
    _c("NeHe/lesson4.py", 3, notes="rotation from the idle callback"),
    _c("NeHe/lesson5.py", 3, notes="a pyramid and a cube, depth"),
    _c("NeHe/lesson6.py", 2, notes="texture from NeHe.bmp (PIL)"),
    _c("NeHe/lesson6-multi.py", 2, notes="OpenGL.GL.ARB.multitexture, glMultiTexCoord2fARB"),
    _c("NeHe/lesson11.py", 2, notes="waving flag: glPolygonMode, a texture, numpy"),
    _c("NeHe/lesson12.py", 2, notes="glGenLists, glNewList, glCallList"),
    _c("NeHe/lesson13.py", 1, notes="wglUseFontBitmaps", needs=("wgl",)),
    _c("NeHe/lesson16.py", 2, notes="fog on a textured cube"),
    _c("NeHe/lesson18.py", 2, notes="quadrics and glutSolidTeapot"),
    _c("NeHe/lesson19.py", 2, notes="particles from random(): blending, glTexCoord2d, myfire.jpg"),
    _c("NeHe/lesson23.py", 2, notes="sphere mapping on quadrics"),
    _c("NeHe/lesson26.py", 2, notes="stencil reflection, clip plane, gluSphere"),
    _c("NeHe/lesson41.py", 2, notes="OpenGL.GL.EXT.fog_coord, glFogCoordfEXT"),
    _c("NeHe/lesson42.py", 2, notes="a maze in glTexSubImage2D, gluSphere and gluCylinder; stops on Mesa too (ndarray.tostring, gone from numpy 2)"),
    _c("NeHe/lesson43/lesson43.py", 2, notes="FreeType text through PIL.ImageFont, display lists, Test.ttf"),
    _c("NeHe/lesson44/lesson44.py", 2, notes="lens flares: glCamera, glFont, gluCylinder",
       needs=("wall_clock",)),
    _c("NeHe/lesson45.py", 2, notes="terrain in vertex buffer objects", needs=("vbo",)),
    _c("NeHe/lesson48/NeHeGL.py", 2, notes="ArcBall: gluSphere, gluCylinder"),
    # GLUT examples
    _c("GLUT/gears.py", 3, notes="display lists of glBegin quads; rotation from time.time()"),
    _c("GLUT/glutplane.py", 3, notes="menus, planes placed by random()"),
    _c("GLUT/gluttimerfunc_testCase.py", 3, notes="glutTimerFunc, glutBitmapCharacter, OpenGL._bytes"),
    _c("GLUT/molehill.py", 1, notes="gluNurbsSurface in a display list"),
    _c("GLUT/shader_test.py", 2, notes="OpenGL.GL.shaders", needs=("glsl",)),
    _c("GLUT/tom/arraytest.py", 2, notes="glVertexPointerd, glColorPointerd, glDrawArrays"),
    _c("GLUT/tom/checker.py", 2, notes="glRectf checkerboard, glutSolidSphere, glGetDoublev"),
    _c("GLUT/tom/cone.py", 2, notes="glutSolidCone, lit"),
    _c("GLUT/tom/conechecker.py", 2, notes="imports cone.py: two windows"),
    _c("GLUT/tom/conesave.py", 1, notes="imports cone.py; glReadPixels on a mouse click"),
    _c("GLUT/tom/lorentz.py", 2, notes="a display list of a line strip"),
    _c("GLUT/tom/text.py", 2, notes="logo.py's display list, lit"),
    # da, proesch
    _c("da/dots.py", 2, notes="glVertexPointerd, glDrawArrays of points from numpy.random"),
    _c("proesch/bezier/bezier.py", 2, notes="a Bezier patch: glMap2f, glEvalMesh2, GL_AUTO_NORMAL, lit"),
    _c("proesch/colorCube/colorCube.py", 2, notes="glVertexPointer, glColorPointer, glDrawElements from array.array"),
    _c("proesch/interactionMatrix/interactionPot.py", 1, notes="glutSolidTeapot, glRasterPos3f, glutBitmapCharacter"),
    _c("proesch/nurbs/nurbs.py", 2, notes="trimmed NURBS surface of 144 patches: over the time limit on "
       "softrender (about 50,000 glEvalCoord2f at about 1 ms each), its trim boundary approximated",
       needs=("nurbs",)),
    _c("proesch/nurbsCurve/nurbsCircle.py", 2, notes="a NURBS circle"),
    _c("proesch/nurbsCurve/nurbsCurve.py", 2, notes="a NURBS curve"),
    _c("proesch/shaderProg/textureShader.py", 2, notes="ARB shader objects", needs=("glsl",)),
    _c("proesch/shaderProg/torusShader.py", 2, notes="ARB shader objects, glutSolidTorus", needs=("glsl",)),
    _c("proesch/simple/simpleAnimation.py", 3, notes="idle rotation, time.sleep"),
    _c("proesch/simple/simpleInteraction.py", 1, notes="menus and sub-menus, mouse and motion callbacks"),
    _c("proesch/simple/simpleQuad.py", 1, notes="one quad, glFlush"),
    _c("proesch/simpleTexture/texturedQuad.py", 1, notes="a texture of random() values from array.array"),
    _c("proesch/stereo/stereoDemo.py", 2, notes="stereo camera, glutSolidTeapot", needs=("stereo",)),
    _c("GLE/maintest.py", 1, notes="GLE extrusions", needs=("gle",)),
    _c("../py2exe-example/shader_test.py", 2, notes="a copy of GLUT/shader_test.py", needs=("glsl",)),
])


# ---------------------------------------------------------------------------------------------
# the demo on disk

def demo_dir() -> Path:
    return Path(os.environ.get("SOFTRENDER_DEMO_DIR") or DEFAULT_DEMO_DIR)


def demo_available() -> bool:
    return (demo_dir() / "OpenGL_Demo").is_dir()


def program_path(client: Client) -> Path:
    """The program's file: a path in the demo, or an absolute path (the test suite's own programs)."""
    return (demo_dir() / "OpenGL_Demo" / client.path).resolve()


def discover() -> list[str]:
    """The programs of the fetched demo that enter glutMainLoop, as PROGRAMS keys (sorted)."""
    base = demo_dir() / "OpenGL_Demo"
    found = []
    for path in sorted(demo_dir().rglob("*.py")):
        if "glutMainLoop" in path.read_text(errors="replace"):
            found.append(os.path.relpath(path, base))
    return found


# ---------------------------------------------------------------------------------------------
# running one program on one engine

@dataclass
class ClientRun:
    """What one engine made of one program (the runtime's ProgramRun, timed)."""
    engine: str
    status: str                           # the runtime's: "ok", "error" or "timeout"
    frames: list = field(default_factory=list)   # (H, W, 4) uint8 each, rows bottom-up as GL reads them
    error: str = ""                       # why it stopped, when not "ok" (the program's line included)
    seconds: float = 0.0
    ended: str = ""                       # how the run ended, in the runtime's words

    @property
    def message(self) -> str:
        return self.error or self.status


def run_client(client: Client, engine: str, timeout_s: float = DEFAULT_TIMEOUT_S) -> ClientRun:
    """Run `client` on `engine` through the GLUT runtime, which gives each run a process of its own
    (its directory as cwd and sys.path[0], as the program's file names and imports assume)."""
    start = time.monotonic()
    run = run_program(program_path(client), [], client.frames, client.size, engine=engine,
                      time_limit=timeout_s)
    error = run.error or (run.message if run.status != "ok" else "")
    return ClientRun(engine, run.status, list(run.frames), error, time.monotonic() - start, run.message)


# ---------------------------------------------------------------------------------------------
# judging

IMPORT_NAME = re.compile(r"cannot import name '(\w+)' from '([\w.]+)'")
UNDEFINED_NAME = re.compile(r"(?:name|module named) '([\w.]+)'")
CALL_NAME = re.compile(r"\b(?:glut|glu|gl|wgl|glX)[A-Z][A-Za-z0-9_]*\b|\bOpenGL(?:\.[A-Za-z_][A-Za-z0-9_]*)+")


def missing_call(error: str) -> str:
    """The first GL/GLU/GLUT call or OpenGL module an error message names ('' when none)."""
    imported = IMPORT_NAME.search(error)
    if imported:
        return f"{imported.group(2)}.{imported.group(1)}"
    undefined = UNDEFINED_NAME.search(error)
    if undefined:
        return undefined.group(1)
    match = CALL_NAME.search(error)
    return match.group(0) if match else ""


@dataclass
class ClientResult:
    client: Client
    verdict: str            # pass | differs | softrender-error | needs | mesa-failed | not-available
    reason: str = ""
    test: ClientRun | None = None
    ref: ClientRun | None = None
    frame_metrics: list[dict] = field(default_factory=list)
    first_diff: int | None = None         # index of the first frame that breaks the rule
    call: str = ""                        # the first missing call or module softrender's error names

    @property
    def failed(self) -> bool:
        """A failure of softrender: Mesa rendered the program and softrender did not match it."""
        return self.verdict in ("differs", "softrender-error")


def judge(client: Client, test: ClientRun, ref: ClientRun) -> ClientResult:
    if ref.status != "ok" or not ref.frames:
        return ClientResult(client, "mesa-failed", f"Mesa: {ref.error or 'no frame: ' + ref.ended}", test, ref)
    if test.status != "ok" or not test.frames:
        text = f"softrender: {test.error or 'no frame: ' + test.ended}"
        call = missing_call(test.error)
        if client.needs:
            return ClientResult(client, "needs", f"needs {client.expected}; {text}", test, ref, call=call)
        return ClientResult(client, "softrender-error", text, test, ref, call=call)
    comparison = compare_runs(test, ref)
    rows = [{k: f["metrics"].get(k) for k in ("ssim", "flip", "frac_gt1", "frac_gt8", "max_diff")}
            for f in comparison.frames]
    reason = "; ".join(comparison.reasons)
    if comparison.passed and client.needs:
        reason = f"runs although the table expected it to need {client.expected}"
    return ClientResult(client, "pass" if comparison.passed else "differs", reason, test, ref, rows,
                        comparison.first_difference)


def run_suite(names: list[str] | None = None, timeout_s: float = DEFAULT_TIMEOUT_S, progress=None) -> list[ClientResult]:
    """Run the programs named (default: all of PROGRAMS) on both engines and judge each."""
    return run_clients([PROGRAMS[n] for n in (names or list(PROGRAMS))], timeout_s, progress)


def run_clients(clients: list[Client], timeout_s: float = DEFAULT_TIMEOUT_S, progress=None) -> list[ClientResult]:
    """Each client on both engines at once (two processes), then judged."""
    results = []
    for client in clients:
        if not Path(client.path).is_absolute() and not demo_available():
            results.append(ClientResult(client, "not-available",
                                        f"PyOpenGL-Demo {DEMO_VERSION} not found at {demo_dir()} "
                                        "(bash run.sh setup fetches it from PyPI)"))
            continue
        with ThreadPoolExecutor(2) as pool:
            test, ref = pool.map(lambda engine: run_client(client, engine, timeout_s),
                                 (TEST_ENGINE, REFERENCE))
        results.append(judge(client, test, ref))
        if progress:
            progress(results[-1])
    return results


def slug_of(client: Client) -> str:
    name = Path(client.name).name if Path(client.path).is_absolute() else client.name
    return re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")
