"""softrender.pick.raycast against select mode with gluPickMatrix at the same position.

The select side is Mesa's (llvmpipe through PyOpenGL, in a subprocess: this file run as a script
renders every pick of a scene in one process). Each scene draws named objects that overlap, cross
the near plane and the viewport's edges, face away under GL_CULL_FACE, are cut by a user clip
plane, drawn as outlines (polygon mode GL_LINE), lines and points, under rotations and scales.
softrender draws the scene once with picking enabled and casts a ray per position; Mesa draws it
once per position in GL_SELECT mode with gluPickMatrix(x, y, 1, 1) before the projection. Both
must give the same names, in the same depth order, with the same depths up to the rounding of
clipping (Mesa clips in clip space, in float32; raycast clips in window space, in float64).
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import numpy as np
import pytest

W, H = 48, 48
# Mesa clips against the pick frustum in float32 clip space, raycast against the pixel in window
# space: a clipped vertex's z differs by float32 rounding, magnified where a triangle is steep
# (its z changes fast across the pixel): a few float32 units in the last place (6e-8 at 0.5..1).
DEPTH_TOLERANCE = 2.5e-7


def _quad(gl, half, z=0.0, clockwise=False):
    corners = [(-half, -half), (half, -half), (half, half), (-half, half)]
    gl.glBegin(gl.GL_QUADS)
    for x, y in (corners[::-1] if clockwise else corners):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _projection(gl, glu, pick, viewport, perspective):
    gl.glViewport(*viewport)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if pick is not None:
        glu.gluPickMatrix(pick[0], pick[1], 1.0, 1.0, viewport)
    if perspective:
        glu.gluPerspective(50.0, viewport[2] / viewport[3], 1.0, 20.0)
    else:
        gl.glOrtho(-2.0, 2.0, -2.0, 2.0, -3.0, 3.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def scene_perspective(gl, glu, pick=None):
    """Overlapping tilted quads, a triangle through the near plane, a quad past the viewport's
    left edge, a back face under culling beside a front face, nested names (push/pop)."""
    _projection(gl, glu, pick, (0, 0, W, H), perspective=True)
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glPushMatrix()
    gl.glRotatef(35.0, 1.0, 0.4, 0.0)
    _quad(gl, 1.2)
    gl.glPopMatrix()
    gl.glLoadName(2)                      # crosses the near plane (eye z -1) and the top edge
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-0.8, -0.6, 1.0)
    gl.glVertex3f(0.9, 0.1, 4.6)
    gl.glVertex3f(0.2, 2.5, -1.0)
    gl.glEnd()
    gl.glLoadName(3)                      # past the left edge, behind
    gl.glPushMatrix()
    gl.glTranslatef(-2.3, -0.4, -2.0)
    gl.glRotatef(-25.0, 0.0, 1.0, 0.0)
    gl.glScalef(1.5, 0.8, 1.0)
    _quad(gl, 1.0)
    gl.glPopMatrix()
    gl.glPushName(31)                     # nested: names [3, 31]
    gl.glPushMatrix()
    gl.glTranslatef(0.7, -1.0, 0.5)
    gl.glRotatef(60.0, 0.0, 0.0, 1.0)
    _quad(gl, 0.5)
    gl.glPopMatrix()
    gl.glPopName()
    gl.glPopName()
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glPushName(4)                      # faces away: culled
    gl.glPushMatrix()
    gl.glTranslatef(1.0, 1.0, 0.3)
    _quad(gl, 0.6, clockwise=True)
    gl.glPopMatrix()
    gl.glLoadName(5)                      # faces the eye: kept
    gl.glPushMatrix()
    gl.glTranslatef(-1.0, 1.1, 0.3)
    _quad(gl, 0.6)
    gl.glPopMatrix()
    gl.glPopName()
    gl.glDisable(gl.GL_CULL_FACE)


def scene_ortho(gl, glu, pick=None):
    """In a viewport that leaves a margin: an outline triangle (polygon mode GL_LINE), lines (one
    leaving the viewport), points of size 3, a quad cut by a user clip plane, a rotated square
    under all of them; names loaded, pushed and popped."""
    viewport = (6, 4, 36, 40)
    _projection(gl, glu, pick, viewport, perspective=False)
    gl.glInitNames()
    gl.glPushName(10)
    gl.glPushMatrix()
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glRotatef(40.0, 0.0, 1.0, 0.0)
    _quad(gl, 1.3, z=-0.5)
    gl.glPopMatrix()
    gl.glLoadName(11)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(-1.7, -1.6, 0.4)
    gl.glVertex3f(1.5, -1.2, 1.2)
    gl.glVertex3f(-0.3, 1.7, 0.8)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glLoadName(12)
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-1.93, 0.31, 1.0)      # (ends off the pixel grid: on an aperture's side,
    gl.glVertex3f(2.6, 1.13, -1.0)       # the rounding of each side decides)
    gl.glVertex3f(0.52, -1.87, 0.2)
    gl.glVertex3f(0.91, 1.88, 0.6)
    gl.glEnd()
    gl.glPushName(13)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(5):
        for j in range(5):
            gl.glVertex3f(-1.6 + 0.77 * i, -1.55 + 0.74 * j, 1.5 - 0.1 * i)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glPopName()
    gl.glLoadName(14)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, -0.5, 0.0, 0.2))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-1.2, -0.2, 2.0)
    gl.glVertex3f(1.4, -0.9, -2.0)
    gl.glVertex3f(1.0, 1.3, -1.0)
    gl.glVertex3f(-1.5, 0.9, 1.0)
    gl.glEnd()
    gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glPopName()


SCENES = {"perspective": scene_perspective, "ortho": scene_ortho}
VIEWPORTS = {"perspective": (0, 0, W, H), "ortho": (6, 4, 36, 40)}


def pick_positions(scene: str, count: int = 1200, seed: int = 11) -> list:
    """Random window positions whose 1x1 aperture lies in the viewport, with the viewport's corner
    and edge pixels' centres."""
    vx, vy, vw, vh = VIEWPORTS[scene]
    rng = np.random.default_rng(seed)
    xs = rng.uniform(vx + 0.5, vx + vw - 0.5, count)
    ys = rng.uniform(vy + 0.5, vy + vh - 0.5, count)
    positions = [(float(x), float(y)) for x, y in zip(xs, ys)]
    for i in range(vw):
        positions += [(vx + i + 0.5, vy + 0.5), (vx + i + 0.5, vy + vh - 0.5)]
    for j in range(1, vh - 1):
        positions += [(vx + 0.5, vy + j + 0.5), (vx + vw - 0.5, vy + j + 0.5)]
    return positions


# -- the two sides --------------------------------------------------------------------------------

def _records(records) -> list:
    return [(float(r.near), float(r.far), [int(n) for n in r.names]) for r in records]


def _mesa_picks(jobs: dict) -> dict:
    """In this process: Mesa's select records for each scene's positions."""
    from reference.mesa import MesaEngine
    engine = MesaEngine(W, H)
    gl, glu = engine.gl, engine.glu
    results = {}
    for scene, positions in jobs.items():
        draw = SCENES[scene]
        out = []
        for x, y in positions:
            gl.glSelectBuffer(512)
            gl.glRenderMode(gl.GL_SELECT)
            draw(gl, glu, pick=(x, y))
            out.append(_records(gl.glRenderMode(gl.GL_RENDER)))
        results[scene] = out
    engine.close()
    return results


def mesa_picks(jobs: dict) -> dict:
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, PYTHONPATH=root)
    run = subprocess.run([sys.executable, os.path.abspath(__file__), "--mesa"], input=json.dumps(jobs),
                         capture_output=True, text=True, env=env, timeout=300, cwd=root)
    assert run.returncode == 0, run.stderr[-3000:]
    return json.loads(run.stdout)


def softrender_select_picks(scene: str, positions) -> list:
    """softrender's own select mode with gluPickMatrix, position by position."""
    import softrender
    from softrender import GL, GLU
    softrender.Context(W, H).make_current()
    out = []
    for x, y in positions:
        GL.glSelectBuffer(512)
        GL.glRenderMode(GL.GL_SELECT)
        SCENES[scene](GL, GLU, pick=(x, y))
        out.append(_records(GL.glRenderMode(GL.GL_RENDER)))
    return out


def softrender_picks(scene: str, positions) -> list:
    import softrender
    from softrender import GL, GLU, pick
    ctx = softrender.Context(W, H)
    ctx.make_current()
    pick.enable(ctx)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    SCENES[scene](GL, GLU)
    return [_records(pick.raycast(x, y)) for x, y in positions]


# -- comparing ------------------------------------------------------------------------------------

def differences(ours: list, mesa: list, tolerance: float = DEPTH_TOLERANCE):
    """What differs between two hit lists: names (as sets of name stacks), depths beyond the
    tolerance, or an order by near depth that Mesa's depths contradict. Returns (problems, largest
    depth difference)."""
    mine = {tuple(names): (near, far) for near, far, names in ours}
    theirs = {tuple(names): (near, far) for near, far, names in mesa}
    if set(mine) != set(theirs):
        return [f"names {sorted(mine)} != Mesa's {sorted(theirs)}"], 0.0
    worst, problems = 0.0, []
    for names, (near, far) in mine.items():
        d = max(abs(near - theirs[names][0]), abs(far - theirs[names][1]))
        worst = max(worst, d)
        if d > tolerance:
            problems.append(f"{names}: depths {near, far} != Mesa's {theirs[names]}")
    order = [theirs[tuple(names)][0] for _, _, names in ours]     # Mesa's nears in our order
    if any(b < a - tolerance for a, b in zip(order, order[1:])):
        problems.append(f"order {[n for _, _, n in ours]} is not Mesa's by depth {order}")
    return problems, worst


@pytest.fixture(scope="module")
def picks():
    jobs = {scene: pick_positions(scene) for scene in SCENES}
    mesa = mesa_picks(jobs)
    return {scene: (jobs[scene], softrender_picks(scene, jobs[scene]), mesa[scene]) for scene in SCENES}


@pytest.mark.parametrize("scene", list(SCENES))
def test_raycast_agrees_with_mesa_select(picks, scene):
    positions, ours, mesa = picks[scene]
    failures, worst = [], 0.0
    for (x, y), mine, theirs in zip(positions, ours, mesa):
        problems, d = differences(mine, theirs)
        worst = max(worst, d)
        if problems:
            failures.append(f"({x:.3f}, {y:.3f}): {'; '.join(problems)}")
    assert not failures, f"{len(failures)} of {len(positions)} positions differ:\n" + "\n".join(failures[:10])
    hit = sum(1 for m in mesa if m)
    several = sum(1 for m in mesa if len(m) > 1)
    names = {tuple(n) for m in mesa for _, _, n in m}
    # the scene exercises what it claims: many positions hit, some several objects, every name
    assert hit > len(positions) / 3 and several > len(positions) / 10, (hit, several)
    assert names == EXPECTED_NAMES[scene], names
    print(f"{scene}: {len(positions)} positions, {hit} hit, {several} several; largest depth "
          f"difference {worst:.3g}")


# softrender's select mode costs a draw of the scene per position: a share of the positions,
# the viewport's corners among them
SELECT_SHARE = 6


@pytest.mark.parametrize("scene", list(SCENES))
def test_raycast_agrees_with_softrender_select(picks, scene):
    positions, ours, _ = picks[scene]
    chosen = list(range(0, len(positions), SELECT_SHARE)) + [len(positions) - 1]
    selected = softrender_select_picks(scene, [positions[i] for i in chosen])
    failures = []
    for i, theirs in zip(chosen, selected):
        problems, _ = differences(ours[i], theirs)
        if problems:
            failures.append(f"{positions[i]}: {'; '.join(problems)}")
    assert not failures, f"{len(failures)} of {len(chosen)} positions differ:\n" + "\n".join(failures[:10])
    assert sum(1 for m in selected if len(m) > 1) > len(chosen) / 10


EXPECTED_NAMES = {"perspective": {(1,), (2,), (3,), (3, 31), (5,)},
                  "ortho": {(10,), (11,), (12,), (12, 13), (14,)}}


# -- without Mesa ---------------------------------------------------------------------------------

@pytest.fixture
def ctx():
    import softrender
    from softrender import GL
    context = softrender.Context(16, 16)
    context.make_current()
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return context


def _square(GL, x0, y0, x1, y1, z=0.0):
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
        GL.glVertex3f(x, y, z)
    GL.glEnd()


def test_picking_is_off_until_enabled(ctx):
    from softrender import GL, pick
    assert ctx.pick_recorder is None
    _square(GL, 0, 0, 16, 16)
    GL.glFinish()
    with pytest.raises(pick.PickingDisabled, match="enable"):
        pick.raycast(8, 8)


def test_outside_the_viewport_hits_nothing(ctx):
    from softrender import GL, pick
    pick.enable(ctx)
    GL.glViewport(4, 4, 8, 8)
    GL.glPushName(7)
    _square(GL, -5, -5, 25, 25)        # covers the whole viewport (and beyond, clipped)
    assert [list(r.names) for r in pick.raycast(8, 8)] == [[7]]
    for x, y in ((3.9, 8), (12.1, 8), (8, 3.9), (8, 12.1), (-1, -1), (100, 8)):
        assert pick.raycast(x, y) == [], (x, y)
    assert pick.raycast(float("nan"), 8) == [] and pick.raycast(8, float("inf")) == []
    with pytest.raises(TypeError):
        pick.raycast("8", None)


def test_depths_are_window_z_as_select_records_store_them(ctx):
    from softrender import GL, pick
    from softrender.state.select import depth_word
    pick.enable(ctx)
    GL.glPushName(1)
    _square(GL, 2, 2, 14, 14, z=-0.5)         # glOrtho(-1, 1): window z = (1 - z) / 2... of -z
    GL.glLoadName(2)
    GL.glBegin(GL.GL_TRIANGLES)               # z from 0.5 at x = 0 to -0.5 at x = 16: a slope
    GL.glVertex3f(0, 0, 0.5)
    GL.glVertex3f(16, 0, -0.5)
    GL.glVertex3f(0, 16, 0.5)
    GL.glEnd()
    hits = pick.raycast(4.5, 4.5)
    assert [list(r.names) for r in hits] == [[2], [1]]    # nearest first
    near, far, names = hits[1]
    assert near == far == depth_word(0.75) / (2 ** 32 - 1)
    # the triangle within the pixel x in [4, 5]: z = 0.5 - x / 16, window z = (1 - z) / 2
    assert hits[0].near == depth_word((1 - (0.5 - 4 / 16)) / 2) / (2 ** 32 - 1)
    assert hits[0].far == depth_word((1 - (0.5 - 5 / 16)) / 2) / (2 ** 32 - 1)
    assert isinstance(names[0], np.uint32)


def test_a_clear_starts_a_new_frame_and_select_mode_draws_are_not_kept(ctx):
    from softrender import GL, pick
    pick.enable(ctx)
    GL.glPushName(1)
    _square(GL, 0, 0, 16, 16)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    assert pick.raycast(8, 8) == []
    GL.glLoadName(2)
    _square(GL, 0, 0, 16, 16)             # no glFinish: raycast flushes the batch
    assert [list(r.names) for r in pick.raycast(8, 8)] == [[2]]
    GL.glSelectBuffer(64)
    GL.glRenderMode(GL.GL_SELECT)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)    # no new frame in select mode
    GL.glInitNames()
    GL.glPushName(3)
    _square(GL, 0, 0, 16, 16)
    GL.glRenderMode(GL.GL_RENDER)
    assert [list(r.names) for r in pick.raycast(8, 8)] == [[2]]
    pick.disable(ctx)
    assert ctx.pick_recorder is None


def test_each_name_call_starts_a_record_as_in_select_mode(ctx):
    """Two runs under equal stacks are two records (select mode writes one at each name call)."""
    from softrender import GL, pick
    pick.enable(ctx)
    GL.glPushName(5)
    _square(GL, 0, 0, 16, 16, z=0.5)
    GL.glLoadName(5)
    _square(GL, 0, 0, 16, 16, z=-0.5)
    hits = pick.raycast(8, 8)
    assert [list(r.names) for r in hits] == [[5], [5]]
    assert hits[0].near < hits[1].near


def test_wider_aperture_finds_a_thin_line(ctx):
    from softrender import GL, pick
    pick.enable(ctx)
    GL.glPushName(9)
    GL.glBegin(GL.GL_LINES)
    GL.glVertex3f(0, 8.2, 0)
    GL.glVertex3f(16, 8.2, 0)
    GL.glEnd()
    assert pick.raycast(8, 9.5) == []
    assert [list(r.names) for r in pick.raycast(8, 9.5, width=3, height=3)] == [[9]]


# -- the interactive example ----------------------------------------------------------------------

EXAMPLE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples", "picking.py")
YELLOW = (255, 255, 0)
FRAME_WAIT_S = 20.0       # for the frame that answers an event (the first draws compile kernels)


def _rgb(colour) -> tuple:
    """A colour as llvmpipe (and softrender) store it in 8 bits: x * 255 rounded half to even."""
    return tuple(int(np.round(np.float32(c) * 255)) for c in colour)


class MouseScript:
    """Drives examples/picking.py in its Tk window from the GLUT runtime's pump: each step sends Tk
    events to the window, waits for the frame that answers them and reads the window's picture
    (the Tk image it shows) where the mouse is."""

    def __init__(self, tkinter, root):
        from softrender.glut_window import TkPresenter
        self.root = root
        self.presenter = TkPresenter(tkinter, root)
        self.frames = []
        self.checks = []
        self.steps = self.script()
        self.wait_for, self.deadline = 1, None

    def on_frame(self, window_id, index, image):
        self.presenter.show(window_id, index, image)
        self.frames.append(image)

    def pump(self, runtime):
        from softrender.glut_runtime import ProgramStopped
        self.presenter.pump(runtime)
        waited_enough = self.deadline is not None and time.monotonic() > self.deadline
        if len(self.frames) >= self.wait_for or waited_enough:   # (a frame that never comes
            try:                                                   # fails the check after it)
                self.wait_for = len(self.frames) + next(self.steps)
            except StopIteration:
                raise ProgramStopped("the script is done") from None
            self.deadline = time.monotonic() + FRAME_WAIT_S

    def shown(self, x, y) -> tuple:
        return tuple(int(v) for v in self.presenter.photo.get(x, y))[:3]

    def where(self, colour) -> tuple:
        """A window pixel (GLUT's, from the top left) inside a region of `colour` on the frame."""
        image = self.frames[-1][::-1, :, :3].astype(int)
        same = (image == colour).all(axis=2)
        inner = same[1:-1, 1:-1] & same[:-2, 1:-1] & same[2:, 1:-1] & same[1:-1, :-2] & same[1:-1, 2:]
        ys, xs = np.nonzero(inner)
        assert len(xs), f"no region of colour {colour} on the frame"
        i = len(xs) // 2
        return int(xs[i]) + 1, int(ys[i]) + 1

    def move(self, x, y):
        self.root.event_generate("<Motion>", x=x, y=y)
        return 1            # the redisplay that the new highlight asks for

    def script(self):
        from examples_picking import METHODS, OBJECTS
        green, blue = _rgb(OBJECTS[2][0]), _rgb(OBJECTS[3][0])
        self.checks.append(("raycast marker", self.shown(6, 6), _rgb(METHODS["raycast"])))
        at_green, at_blue = self.where(green), self.where(blue)
        yield self.move(*at_green)
        self.checks.append(("raycast: green highlighted", self.shown(*at_green), YELLOW))
        self.root.focus_force()
        self.root.event_generate("<KeyPress>", keysym="m", x=0, y=0)
        yield 1
        self.checks.append(("select marker", self.shown(6, 6), _rgb(METHODS["select"])))
        yield self.move(*at_blue)
        self.checks.append(("select: blue highlighted", self.shown(*at_blue), YELLOW))
        self.checks.append(("select: green back", self.shown(*at_green), green))
        self.root.focus_force()
        self.root.event_generate("<KeyPress>", keysym="m", x=0, y=0)
        yield 1
        yield self.move(*at_green)
        self.checks.append(("raycast: green highlighted again", self.shown(*at_green), YELLOW))
        self.checks.append(("raycast: blue back", self.shown(*at_blue), blue))


def test_example_highlights_the_object_under_the_mouse(monkeypatch, tk_display):
    """examples/picking.py in a Tk window on Xvfb: synthetic mouse motion over an object turns it
    yellow in the window, by raycast and, after the m key, by select mode."""
    display = tk_display
    if display is None:
        pytest.skip("Xvfb is not installed: the example's window needs an X display")
    monkeypatch.setenv("DISPLAY", display)
    import importlib.util
    from softrender import GLUT
    from softrender.glut_runtime import RunSettings, execute
    from softrender.glut_window import open_tk
    spec = importlib.util.spec_from_file_location("examples_picking", EXAMPLE)
    monkeypatch.setitem(sys.modules, "examples_picking", importlib.util.module_from_spec(spec))
    spec.loader.exec_module(sys.modules["examples_picking"])
    try:
        tkinter, root = open_tk()
        script = MouseScript(tkinter, root)
        GLUT.runtime.reset(RunSettings(realtime=True, on_frame=script.on_frame, pump=script.pump))
        run = execute(EXAMPLE, runtime=GLUT.runtime, time_limit=240.0)
        root.destroy()
    finally:
        GLUT.runtime.reset()
    assert run.ok and run.message == "the script is done", run.message
    wrong = [(what, got, wanted) for what, got, wanted in script.checks if got != wanted]
    assert len(script.checks) == 7 and not wrong, wrong


if __name__ == "__main__" and sys.argv[1:] == ["--mesa"]:
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    json.dump(_mesa_picks(json.load(sys.stdin)), sys.stdout)
