"""softrender's GLUT runtime: the main loop's order and clock, the framebuffer a display mode
gives, glutGet values against freeglut's own (freeglut on Xvfb where Xvfb is installed), a GLUT
program run with `softrender run` and compared with Mesa, and programs that must be stopped."""
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import softrender
import softrender.pyopengl
from softrender import GL, GLUT
from softrender import glut_runtime as rt
from softrender.glut_window import translate_event

ROOT = Path(__file__).resolve().parents[1]
PROGRAMS = Path(__file__).parent / "programs"
QUAD = PROGRAMS / "glut_spinning_quad.py"
QUERIES = PROGRAMS / "glut_queries.py"
QUERY_MODE = "GLUT_DOUBLE|GLUT_RGBA|GLUT_DEPTH|GLUT_STENCIL"


@pytest.fixture
def glut():
    """softrender's GLUT, reset, initialised, recording up to 4 frames."""
    GLUT.runtime.reset(rt.RunSettings(frames=4))
    GLUT.glutInit()
    yield GLUT
    GLUT.runtime.reset()


def _window(glut, mode, size=(8, 6)):
    glut.glutInitDisplayMode(mode)
    glut.glutInitWindowSize(*size)
    return glut.glutCreateWindow(b"test")


def test_reshape_and_visibility_come_before_the_first_display(glut):
    events = []
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    glut.glutDisplayFunc(lambda: (events.append("display"), glut.glutSwapBuffers()))
    glut.glutReshapeFunc(lambda w, h: events.append(("reshape", w, h)))
    glut.glutVisibilityFunc(lambda state: events.append(("visibility", state)))
    glut.glutTimerFunc(0, lambda v: events.append(("timer", v)), 7)
    glut.glutSetOption(glut.GLUT_ACTION_ON_WINDOW_CLOSE, glut.GLUT_ACTION_GLUTMAINLOOP_RETURNS)
    with pytest.raises(rt.ProgramStopped, match="waits for input"):
        glut.glutMainLoop()
    # freeglut 3.4 on Xvfb runs these in this order (tests/programs/glut_queries.py records it)
    assert events == [("reshape", 8, 6), ("visibility", glut.GLUT_VISIBLE), ("timer", 7), "display"]


def test_timers_fire_on_the_deterministic_clock(glut):
    fired = []
    _window(glut, glut.GLUT_SINGLE | glut.GLUT_RGB)
    glut.glutDisplayFunc(lambda: None)

    def timer(value):
        fired.append((value, glut.glutGet(glut.GLUT_ELAPSED_TIME)))
        if value < 3:
            glut.glutTimerFunc(100, timer, value + 1)
    glut.glutTimerFunc(250, timer, 1)
    glut.glutTimerFunc(50, lambda v: fired.append((v, glut.glutGet(glut.GLUT_ELAPSED_TIME))), 0)
    with pytest.raises(rt.ProgramStopped):
        glut.glutMainLoop()
    # nothing else to do: the clock jumps to each timer's due time
    assert fired == [(0, 50), (1, 250), (2, 350), (3, 450)]


def test_idle_and_post_redisplay_make_frames_one_tick_apart(glut):
    displays = []
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)

    def display():
        displays.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
        GL.glClearColor(len(displays) / 4.0, 0.0, 0.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
    glut.glutDisplayFunc(display)
    glut.glutIdleFunc(glut.glutPostRedisplay)
    with pytest.raises(rt.ProgramStopped, match=r"frame limit \(4\)"):
        glut.glutMainLoop()
    assert displays == [0, 16, 33, 50]            # ticks of 1000/60 ms
    frames = glut.runtime.frames[1]
    assert [int(f[0, 0, 0]) for f in frames] == [64, 128, 191, 255]   # what each display cleared


def test_frames_swapped_by_the_idle_callback_count(glut):
    """NeHe's lessons draw from the idle callback (glutIdleFunc(DrawGLScene)), not on redisplay."""
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    drawn = []

    def draw():
        drawn.append(glut.glutGet(glut.GLUT_ELAPSED_TIME))
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()
    glut.glutDisplayFunc(draw)
    glut.glutIdleFunc(draw)
    with pytest.raises(rt.ProgramStopped, match=r"frame limit \(4\)"):
        glut.glutMainLoop()
    # the first pass swaps twice (display, then idle): two frames; then one a tick
    assert drawn == [0, 0, 16, 33] and glut.runtime.frame_times[1] == pytest.approx(
        [0, 0, 1000 / 60, 2000 / 60])


def test_single_buffered_frame_is_taken_when_display_returns(glut):
    _window(glut, glut.GLUT_SINGLE | glut.GLUT_RGB)

    def display():
        GL.glClearColor(0.0, 1.0, 0.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        glut.glutSwapBuffers()        # no effect on a single-buffered window
        GL.glClearColor(0.0, 0.0, 1.0, 1.0)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glFlush()
    glut.glutDisplayFunc(display)
    with pytest.raises(rt.ProgramStopped):
        glut.glutMainLoop()
    (frame,) = glut.runtime.frames[1]
    assert tuple(frame[0, 0]) == (0, 0, 255, 255)


@pytest.mark.parametrize("mode, bits", [
    ("GLUT_RGB", dict(alpha=8, depth=0, stencil=0, accum=0)),
    ("GLUT_RGBA|GLUT_DEPTH", dict(alpha=8, depth=24, stencil=0, accum=0)),
    ("GLUT_RGBA|GLUT_DEPTH|GLUT_STENCIL|GLUT_ACCUM|GLUT_ALPHA", dict(alpha=8, depth=24, stencil=8,
                                                                      accum=16)),
])
def test_framebuffer_follows_the_display_mode(glut, mode, bits):
    _window(glut, eval(mode, vars(glut)))
    got = {name: int(GL.glGetIntegerv(pname)) for name, pname in (
        ("alpha", GL.GL_ALPHA_BITS), ("depth", GL.GL_DEPTH_BITS),
        ("stencil", GL.GL_STENCIL_BITS), ("accum", GL.GL_ACCUM_RED_BITS))}
    assert got == bits
    assert glut.glutGet(glut.GLUT_WINDOW_DEPTH_SIZE) == bits["depth"]
    assert glut.glutGet(glut.GLUT_WINDOW_STENCIL_SIZE) == bits["stencil"]
    assert glut.glutGet(glut.GLUT_WINDOW_ACCUM_RED_SIZE) == bits["accum"]


def test_glut_calls_need_glut_init():
    GLUT.runtime.reset()
    with pytest.raises(rt.GlutError, match="without first calling 'glutInit'"):
        GLUT.glutCreateWindow(b"early")


def test_subwindow_is_composited_into_its_parent(glut):
    parent = _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB, size=(8, 8))
    glut.glutDisplayFunc(lambda: (GL.glClearColor(1, 0, 0, 1), GL.glClear(GL.GL_COLOR_BUFFER_BIT),
                                  glut.glutSwapBuffers()))
    glut.glutCreateSubWindow(parent, 1, 2, 3, 2)       # from the top-left corner
    glut.glutDisplayFunc(lambda: (GL.glClearColor(0, 0, 1, 1), GL.glClear(GL.GL_COLOR_BUFFER_BIT),
                                  glut.glutSwapBuffers()))
    assert glut.glutGet(glut.GLUT_WINDOW_PARENT) == parent
    with pytest.raises(rt.ProgramStopped):
        glut.glutMainLoop()
    frame = glut.runtime.frames[parent][0]
    blue = frame[..., 2] == 255
    rows, cols = blue.nonzero()
    # rows 2-3 from the top of 8 are GL rows 4-5; columns 1-3
    assert sorted(set(rows)) == [4, 5] and sorted(set(cols)) == [1, 2, 3]


def _xvfb_display():
    """A fresh Xvfb display for real freeglut, or None where Xvfb is not installed."""
    if not shutil.which("Xvfb"):
        return None, None
    for number in range(140, 160):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1920x1080x24"],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            for _ in range(50):
                if os.path.exists(f"/tmp/.X11-unix/X{number}"):
                    return f":{number}", server
                time.sleep(0.1)
            server.kill()
    return None, None


def _freeglut_queries(tmp_path):
    display, server = _xvfb_display()
    if display is None:
        pytest.skip("Xvfb is not installed: real freeglut needs an X display")
    out = tmp_path / "freeglut.json"
    env = dict(os.environ, DISPLAY=display, PYOPENGL_PLATFORM="glx", LIBGL_ALWAYS_SOFTWARE="1")
    env.pop("PYTHONPATH", None)
    try:
        subprocess.run([sys.executable, str(QUERIES), str(out), QUERY_MODE], env=env,
                       cwd=tmp_path, capture_output=True, timeout=60, check=True)
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(10)
    return json.loads(out.read_text())


# Where softrender's headless GLUT answers differently from freeglut on Xvfb, and why: a window
# without GLUT_ALPHA has 8 alpha bits (see glut_runtime.framebuffer_bits), and there is no X visual.
DOCUMENTED_DIFFERENCES = {"GLUT_WINDOW_ALPHA_SIZE", "GLUT_WINDOW_BUFFER_SIZE",
                          "GLUT_WINDOW_FORMAT_ID"}


def test_queries_match_freeglut_and_mesa(tmp_path):
    """The same program on freeglut (Xvfb), on softrender and on Mesa through the runtime."""
    results = {}
    for engine in ("softrender", "llvmpipe"):
        out = tmp_path / f"{engine}.json"
        run = rt.run_program(QUERIES, [str(out), QUERY_MODE], engine=engine, time_limit=60)
        assert run.ok, run.message + run.output
        results[engine] = json.loads(out.read_text())
    assert results["softrender"] == results["llvmpipe"]
    mine, theirs = results["softrender"], _freeglut_queries(tmp_path)
    assert mine["argv"][1:] == theirs["argv"][1:] == ["keep", "last"]
    assert mine["events"] == theirs["events"]
    assert mine["before window"] == theirs["before window"]
    assert mine["after loop"] == theirs["after loop"] == {"init state": 0, "window": 0}
    for stage in ("after create", "in display"):
        for table in ("get", "device", "layer"):
            differing = {k for k in theirs[stage][table]
                         if theirs[stage][table][k] != mine[stage][table].get(k)}
            assert differing <= DOCUMENTED_DIFFERENCES, (stage, table, differing)
        assert {**mine[stage]["bits"], "alpha": 0} == theirs[stage]["bits"]


def _softrender_run(*args, timeout=400):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "softrender", "run", *map(str, args)], env=env,
                          capture_output=True, text=True, timeout=timeout)


def test_softrender_run_compare_gives_equal_frames(tmp_path):
    done = _softrender_run(QUAD, "--frames", "3", "--out", tmp_path, "--compare")
    assert done.returncode == 0, done.stdout + done.stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["passed"] and summary["first_difference"] is None
    assert summary["softrender"]["frames"] == summary["mesa"]["frames"] == 3
    assert sorted(p.name for p in (tmp_path / "softrender").glob("*.png")) == [
        "frame_000.png", "frame_001.png", "frame_002.png"]
    assert (tmp_path / "index.html").exists()


def test_unsupported_call_is_named_and_fails_the_run(tmp_path):
    done = _softrender_run(PROGRAMS / "glut_game_mode.py", "--out", tmp_path)
    assert done.returncode == 1
    assert "glutEnterGameMode" in done.stdout and "line 9" in done.stdout


@pytest.fixture
def as_pyopengl():
    """softrender standing in for PyOpenGL in this process, the real one put back afterwards."""
    saved = {name: module for name, module in sys.modules.items()
             if name == "OpenGL" or name.startswith("OpenGL.")}
    softrender.pyopengl.install(force=True)
    yield
    softrender.pyopengl.uninstall()
    sys.modules.update(saved)


def test_display_that_never_returns_is_stopped_at_the_time_limit(as_pyopengl):
    runtime = rt.install_engine("softrender", rt.RunSettings(frames=3))
    started = time.monotonic()
    run = rt.execute(PROGRAMS / "glut_stuck_display.py", ["spin"], runtime, time_limit=1.5)
    assert run.status == "timeout" and time.monotonic() - started < 10
    assert "time limit (1.5 s)" in run.message and "display" in run.message
    assert run.frames == []


def test_display_that_swaps_forever_is_stopped_at_the_frame_limit(as_pyopengl):
    runtime = rt.install_engine("softrender", rt.RunSettings(frames=3))
    run = rt.execute(PROGRAMS / "glut_stuck_display.py", ["swap"], runtime, time_limit=60)
    assert run.ok and "frame limit (3)" in run.message
    assert [int(f[0, 0, 0]) for f in run.frames] == [64, 128, 191]


@pytest.mark.parametrize("event, expected", [
    (("KeyPress", dict(keysym="a", char="a", x=3, y=4)), ("Keyboard", (b"a", 3, 4), 0)),
    (("KeyRelease", dict(keysym="Escape", char="\x1b")), ("KeyboardUp", (b"\x1b", 0, 0), 0)),
    (("KeyPress", dict(keysym="a", char="\x01", state=0x4)), ("Keyboard", (b"\x01", 0, 0), 2)),
    (("KeyPress", dict(keysym="F5", x=1, y=2, state=0x1)), ("Special", (5, 1, 2), 1)),
    (("KeyRelease", dict(keysym="Left")), ("SpecialUp", (100, 0, 0), 0)),
    (("KeyPress", dict(keysym="Prior", state=0x8)), ("Special", (104, 0, 0), 4)),
    (("ButtonPress", dict(num=1, x=5, y=6)), ("Mouse", (0, 0, 5, 6), 0)),
    (("ButtonRelease", dict(num=3, x=5, y=6)), ("Mouse", (2, 1, 5, 6), 0)),
    (("ButtonPress", dict(num=4)), ("Mouse", (3, 0, 0, 0), 0)),
    (("Motion", dict(x=7, y=8, state=0x100)), ("Motion", (7, 8), 0)),
    (("Motion", dict(x=7, y=8)), ("PassiveMotion", (7, 8), 0)),
    (("Enter", {}), ("Entry", (1,), 0)),
    (("Configure", dict(width=120, height=90)), ("Reshape", (120, 90), 0)),
    (("KeyPress", dict(keysym="Caps_Lock")), None),
])
def test_tk_events_become_glut_callbacks(event, expected):
    kind, fields = event
    assert translate_event(kind, **fields) == expected


def test_window_mode_without_a_display_says_so(monkeypatch):
    from softrender.glut_window import DisplayUnavailable, open_tk
    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.raises(DisplayUnavailable, match="needs a display"):
        open_tk()


def test_tk_window_shows_frames_and_delivers_events(glut, monkeypatch, tk_display):
    """The window mode on a real X server (Xvfb): a frame is shown at the window's size and a key
    pressed in it reaches the program's keyboard callback."""
    display = tk_display
    if display is None:
        pytest.skip("Xvfb is not installed: the window mode needs an X display")
    monkeypatch.setenv("DISPLAY", display)
    from softrender.glut_window import TkPresenter, open_tk
    tkinter, root = open_tk()
    presenter = TkPresenter(tkinter, root)
    window = _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB, size=(12, 10))
    keys = []
    glut.glutKeyboardFunc(lambda key, x, y: keys.append((key, glut.glutGetModifiers())))
    presenter.show(window, 0, glut.runtime.backend.read_color(glut.runtime.current.surface))
    root.update()
    assert (presenter.photo.width(), presenter.photo.height()) == (12, 10)
    root.focus_force()
    root.event_generate("<KeyPress>", keysym="q", x=3, y=4, state=0x1)
    presenter.pump(glut.runtime)
    assert keys == [(b"Q", glut.GLUT_ACTIVE_SHIFT)]     # shifted, as X gives it
    root.destroy()


def test_input_reaches_the_callbacks_with_modifiers(glut):
    got = []
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    glut.glutMouseFunc(lambda *args: got.append(("mouse", args, glut.glutGetModifiers())))
    glut.glutSpecialFunc(lambda *args: got.append(("special", args, glut.glutGetModifiers())))
    runtime = glut.runtime
    kind, args, mods = translate_event("ButtonPress", num=1, x=2, y=3, state=0x4)
    runtime.deliver(1, kind, *args, modifiers=mods)
    runtime.deliver(1, "Special", glut.GLUT_KEY_UP, 0, 0)
    assert got == [("mouse", (0, 0, 2, 3), glut.GLUT_ACTIVE_CTRL), ("special", (101, 0, 0), 0)]
    glut.glutMouseWheelFunc(lambda *args: got.append(("wheel", args)))
    runtime.deliver(1, "Mouse", 4, glut.GLUT_DOWN, 5, 6)
    assert got[-1] == ("wheel", (0, -1, 5, 6))
    runtime.deliver(1, "Reshape", 20, 10)
    assert (glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT)) == (20, 10)
    assert runtime.backend.read_color(runtime.current.surface).shape == (10, 20, 4)


def test_glut_init_twice_returns_its_arguments(glut):
    assert glut.glutInit(["again", "-display", "x"]) == (["again", "-display", "x"],)


@pytest.mark.parametrize("mode", ["GLUT_INDEX", "GLUT_STEREO"])
def test_modes_mesa_cannot_give_fail_as_in_freeglut(glut, mode):
    # freeglut 3.4 on Xvfb (llvmpipe) ends the program with this error for both modes
    glut.glutInitDisplayMode(glut.GLUT_DOUBLE | getattr(glut, mode))
    with pytest.raises(rt.GlutError, match="FBConfig with necessary capabilities not found"):
        glut.glutCreateWindow(b"x")


def test_menus_are_accepted_and_counted(glut):
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    sub = glut.glutCreateMenu(lambda value: None)
    glut.glutAddMenuEntry(b"one", 1)
    menu = glut.glutCreateMenu(lambda value: None)
    glut.glutAddMenuEntry("two", 2)
    glut.glutAddSubMenu(b"more", sub)
    glut.glutAttachMenu(glut.GLUT_RIGHT_BUTTON)
    assert (glut.glutGetMenu(), glut.glutGet(glut.GLUT_MENU_NUM_ITEMS)) == (menu, 2)
    glut.glutRemoveMenuItem(1)
    assert glut.glutGet(glut.GLUT_MENU_NUM_ITEMS) == 1


def test_a_loop_of_glut_main_loop_event_stops_at_the_frame_limit(glut):
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    glut.glutDisplayFunc(lambda: (glut.glutSwapBuffers(), glut.glutPostRedisplay()))
    passes = 0
    with pytest.raises(rt.ProgramStopped, match="frame limit"):
        while passes < 100:
            glut.glutMainLoopEvent()
            passes += 1
    assert passes == 3 and len(glut.runtime.frames[1]) == 4


def test_destroying_the_last_window_ends_the_loop_with_exit(glut):
    closed = []
    window = _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    glut.glutDisplayFunc(lambda: glut.glutDestroyWindow(window))
    glut.glutCloseFunc(lambda: closed.append(glut.glutGetWindow()))
    with pytest.raises(SystemExit) as stop:     # GLUT_ACTION_EXIT, freeglut's default: exit(0)
        glut.glutMainLoop()
    assert stop.value.code == 0 and closed == [window]


def test_wrong_argument_types_raise_argument_error_naming_the_call(glut):
    import ctypes
    with pytest.raises(ctypes.ArgumentError, match="glutInitWindowSize"):
        glut.glutInitWindowSize("wide", 10)
    with pytest.raises(ctypes.ArgumentError, match="glutTimerFunc"):
        glut.glutTimerFunc(10, "not a function", 0)
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB)
    with pytest.raises(ctypes.ArgumentError, match="glutDisplayFunc"):
        glut.glutDisplayFunc(42)


def test_runs_repeat_exactly_random_numbers_and_time(as_pyopengl, tmp_path):
    """Random generators seeded, time.time() on the runtime's clock, time.sleep() advancing it."""
    seen = []
    for run in range(2):
        out = tmp_path / f"{run}.json"
        runtime = rt.install_engine("softrender", rt.RunSettings(frames=3))
        started = time.monotonic()
        result = rt.execute(PROGRAMS / "glut_random_time.py", [str(out)], runtime, time_limit=30)
        assert result.ok and time.monotonic() - started < 0.4, result.message   # no real sleep
        seen.append(json.loads(out.read_text()))
    assert seen[0] == seen[1]
    assert seen[0]["slept_ms"] == 500 and seen[0]["elapsed_ms"] == 500
    assert time.time() > 1.6e9           # the real clock is back


def test_a_forced_size_holds_and_a_caught_stop_stops_again(glut):
    glut.runtime.settings.size = (10, 8)
    _window(glut, glut.GLUT_DOUBLE | glut.GLUT_RGB, size=(300, 200))
    glut.glutFullScreen()
    assert (glut.glutGet(glut.GLUT_WINDOW_WIDTH), glut.glutGet(glut.GLUT_WINDOW_HEIGHT)) == (10, 8)
    glut.glutDisplayFunc(lambda: (glut.glutSwapBuffers(), glut.glutPostRedisplay()))
    try:
        glut.glutMainLoop()
    except BaseException:       # a program's bare `except:` around its main loop
        pass
    with pytest.raises(rt.ProgramStopped, match="frame limit"):
        glut.glutMainLoopEvent()
    assert glut.runtime.frames[1][0].shape == (8, 10, 4)


def test_glut_constants_are_pyopengls():
    """Every GLUT_ integer PyOpenGL's OpenGL.GLUT has, softrender.GLUT has with the same value."""
    script = ("import json, OpenGL.GLUT as G; print(json.dumps({n: int(getattr(G, n)) for n in "
              "dir(G) if n.startswith('GLUT_') and isinstance(getattr(G, n), int)}))")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "PYTHONPATH")}
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, timeout=60, check=True)
    theirs = json.loads(done.stdout)
    assert len(theirs) > 150
    assert {n: getattr(GLUT, n, None) for n in theirs} == theirs
