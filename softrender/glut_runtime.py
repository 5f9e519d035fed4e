"""GLUT's windows, callbacks and main loop, independent of the engine that draws.

A `GlutRuntime` holds what freeglut holds (windows, callbacks, timers, menus, options) and drives
a `Backend`: something that makes a context of a size and framebuffer configuration, makes it
current, resizes it and reads its colour back. softrender.GLUT binds it to softrender.Context;
reference/glut.py binds it to a Mesa context, so one unmodified program runs on either.

Headless, the main loop runs on a deterministic clock: each pass fires the timers that are due,
does each window's pending work (reshape, visibility and window status, display), runs the idle
callback, then advances the clock by one tick (1000/60 ms); with nothing to do but wait for a
timer, the clock jumps to it. GLUT_ELAPSED_TIME reads this clock.

A frame is what a top-level window shows after one pass: it is recorded when the window (or one of
its sub-windows) was swapped (glutSwapBuffers, double-buffered) or displayed (the display callback
returned, single-buffered: the picture is whatever it drew, flushed or not) during that pass.
Sub-windows are composited into their parent's frame at their position. A second swap of one
window in the same pass (a display callback that loops) records the frame before it.

The run stops, raising ProgramStopped, when the frame limit is reached, and ends quietly when the
program has nothing left to do but wait for input (no idle callback, no timer, no redisplay).
"""
from __future__ import annotations

import os
import re
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from . import constants as C

TICK_MS = 1000.0 / 60.0
DEFAULT_WINDOW_SIZE = (300, 300)       # freeglut's initial window size and position
DEFAULT_WINDOW_POSITION = (-1, -1)
# The headless "screen" glutGet(GLUT_SCREEN_*) reports: freeglut's values on a 1920x1080 Xvfb.
SCREEN_SIZE = (1920, 1080)
SCREEN_SIZE_MM = (488, 274)
FREEGLUT_VERSION = 30400               # glutGet(GLUT_VERSION) of freeglut 3.4.0
CLOCK_EPSILON = 1e-6                   # ticks of 1000/60 ms add up to whole milliseconds
MAX_CLOCK_MS = 600_000.0               # simulated time after which a run with no end stops

# freeglut's own enumerants (freeglut_ext.h) that the GLUT 3.7 constants lack.
FREEGLUT_CONSTANTS = {
    "GLUT_ACTION_EXIT": 0, "GLUT_ACTION_GLUTMAINLOOP_RETURNS": 1,
    "GLUT_ACTION_CONTINUE_EXECUTION": 2, "GLUT_CREATE_NEW_CONTEXT": 0,
    "GLUT_USE_CURRENT_CONTEXT": 1, "GLUT_FORCE_INDIRECT_CONTEXT": 0,
    "GLUT_ALLOW_DIRECT_CONTEXT": 1, "GLUT_TRY_DIRECT_CONTEXT": 2, "GLUT_FORCE_DIRECT_CONTEXT": 3,
    "GLUT_INIT_STATE": 0x007C, "GLUT_WINDOW_SRGB": 0x007D,
    "GLUT_ACTION_ON_WINDOW_CLOSE": 0x01F9, "GLUT_WINDOW_BORDER_WIDTH": 0x01FA,
    "GLUT_WINDOW_BORDER_HEIGHT": 0x01FB, "GLUT_WINDOW_HEADER_HEIGHT": 0x01FB,
    "GLUT_VERSION": 0x01FC, "GLUT_RENDERING_CONTEXT": 0x01FD, "GLUT_DIRECT_RENDERING": 0x01FE,
    "GLUT_FULL_SCREEN": 0x01FF, "GLUT_SKIP_STALE_MOTION_EVENTS": 0x0204,
    "GLUT_GEOMETRY_VISUALIZE_NORMALS": 0x0205, "GLUT_STROKE_FONT_DRAW_JOIN_DOTS": 0x0206,
    "GLUT_ALLOW_NEGATIVE_WINDOW_POSITION": 0x0207,
    "GLUT_INIT_MAJOR_VERSION": 0x0200, "GLUT_INIT_MINOR_VERSION": 0x0201,
    "GLUT_INIT_FLAGS": 0x0202, "GLUT_INIT_PROFILE": 0x0203,
    "GLUT_CORE_PROFILE": 0x0001, "GLUT_COMPATIBILITY_PROFILE": 0x0002,
    "GLUT_DEBUG": 0x0001, "GLUT_FORWARD_COMPATIBLE": 0x0002,
    "GLUT_AUX": 0x1000, "GLUT_AUX1": 0x1000, "GLUT_AUX2": 0x2000, "GLUT_AUX3": 0x4000,
    "GLUT_AUX4": 0x8000, "GLUT_CAPTIONLESS": 0x0400, "GLUT_BORDERLESS": 0x0800,
    "GLUT_SRGB": 0x1000,
    "GLUT_KEY_NUM_LOCK": 0x006D, "GLUT_KEY_BEGIN": 0x006E, "GLUT_KEY_DELETE": 0x006F,
    "GLUT_KEY_SHIFT_L": 0x0070, "GLUT_KEY_SHIFT_R": 0x0071, "GLUT_KEY_CTRL_L": 0x0072,
    "GLUT_KEY_CTRL_R": 0x0073, "GLUT_KEY_ALT_L": 0x0074, "GLUT_KEY_ALT_R": 0x0075,
    "GLUT_KEY_SUPER_L": 0x0076, "GLUT_KEY_SUPER_R": 0x0077, "GLUT_ACTIVE_SUPER": 0x0008,
}

FC = FREEGLUT_CONSTANTS

# Every callback a window (or GLUT as a whole) can have, by its registration function.
WINDOW_CALLBACKS = (
    "Display", "Reshape", "Position", "Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse",
    "MouseWheel", "Motion", "PassiveMotion", "Entry", "Visibility", "WindowStatus", "Close",
    "WMClose", "OverlayDisplay", "Joystick", "SpaceballMotion", "SpaceballRotate",
    "SpaceballButton", "ButtonBox", "Dials", "TabletMotion", "TabletButton", "MenuDestroy",
    "InitContext", "AppStatus",
)
GLOBAL_CALLBACKS = ("Idle", "MenuStatus", "MenuState")


class GlutError(RuntimeError):
    """What freeglut reports with fgError (and then ends the process with exit status 1)."""


class ProgramStopped(BaseException):
    """The run's frame limit or time limit was reached; ends the program wherever it is."""

    def __init__(self, reason: str, timed_out: bool = False):
        super().__init__(reason)
        self.reason, self.timed_out = reason, timed_out


@dataclass
class RunSettings:
    frames: int = 5                   # frames of the first top-level window before stopping
    size: tuple[int, int] | None = None   # force every top-level window to this size
    tick_ms: float = TICK_MS
    on_frame: Callable | None = None  # on_frame(window_id, index, image) after each frame
    realtime: bool = False            # window mode: the clock is wall time, no frame limit
    pump: Callable | None = None      # pump(runtime) at the start of each pass: delivers input


class Backend:
    """What the runtime needs from an engine. A surface is whatever `create` returns."""

    def create(self, width: int, height: int, bits: dict) -> Any:
        """A context `width` x `height` with `bits` (alpha, depth, stencil, accum), current."""
        raise NotImplementedError

    def make_current(self, surface) -> None:
        raise NotImplementedError

    def resize(self, surface, width: int, height: int) -> Any:
        """The surface at the new size, keeping its GL state where the engine can."""
        raise NotImplementedError

    def read_color(self, surface) -> np.ndarray:
        """(H, W, 4) uint8, row 0 at the bottom, after everything drawn is finished; the
        current context stays current."""
        raise NotImplementedError

    def viewport(self, surface, width: int, height: int) -> None:
        """glViewport(0, 0, width, height) in `surface` (freeglut's default reshape)."""
        raise NotImplementedError

    def destroy(self, surface) -> None:
        pass


@dataclass
class Window:
    id: int
    parent: "Window | None"
    title: str
    x: int
    y: int
    width: int
    height: int
    mode: int
    bits: dict
    surface: Any
    callbacks: dict = field(default_factory=dict)
    children: list = field(default_factory=list)
    needs_reshape: bool = True
    needs_status: bool = True
    redisplay: bool = True
    visible: bool = True
    cursor: int = C.GLUT_CURSOR_INHERIT
    full_screen: bool = False
    ignore_key_repeat: bool = False
    data: Any = None
    image: np.ndarray | None = None     # the last picture swapped or displayed
    menus: dict = field(default_factory=dict)   # mouse button -> menu id

    @property
    def double_buffered(self) -> bool:
        return bool(self.mode & C.GLUT_DOUBLE)

    def top(self) -> "Window":
        return self if self.parent is None else self.parent.top()


@dataclass
class Menu:
    id: int
    callback: Callable
    entries: list = field(default_factory=list)    # (label, value or submenu id, is_submenu)
    data: Any = None


def framebuffer_bits(mode: int) -> dict:
    """The buffers a display mode gives, as Mesa's headless contexts have them.

    Depth 24, stencil 8 and accumulation 16 bits a channel when asked for, none otherwise (GLX
    ranks the configs with the smallest unrequested buffers first). Alpha is always 8 bits: OSMesa,
    the one headless Mesa with accumulation buffers, draws wrong in its alpha-less formats (see
    reference/mesa.py), so both engines get an RGBA8 colour buffer.
    """
    return {"alpha": 8, "depth": 24 if mode & C.GLUT_DEPTH else 0,
            "stencil": 8 if mode & C.GLUT_STENCIL else 0,
            "accum": 16 if mode & C.GLUT_ACCUM else 0}


def _text(value) -> str:
    return value.decode("utf-8", "replace") if isinstance(value, (bytes, bytearray)) else str(value)


class GlutRuntime:
    """freeglut's state and calls, drawing through `backend`. The glut* methods are the calls."""

    def __init__(self, backend: Backend, settings: RunSettings | None = None):
        self.backend = backend
        self.reset(settings)

    def reset(self, settings: RunSettings | None = None) -> None:
        """Forget every window, timer and callback (a fresh program run)."""
        for window in list(getattr(self, "windows", {}).values()):
            self.backend.destroy(window.surface)
        self.settings = settings or RunSettings()
        self.initialised = False
        self.init_mode = C.GLUT_RGBA | C.GLUT_SINGLE
        self.init_size = DEFAULT_WINDOW_SIZE
        self.init_position = DEFAULT_WINDOW_POSITION
        self.windows: dict[int, Window] = {}
        self.window_order: list[int] = []
        self.current: Window | None = None
        self.next_window_id = 1
        self.menus: dict[int, Menu] = {}
        self.current_menu: Menu | None = None
        self.next_menu_id = 1
        self.global_callbacks: dict[str, Callable] = {}
        self.timers: list[tuple[float, int, Callable, Any]] = []   # (due, order, func, value)
        self.timer_order = 0
        self.clock_ms = 0.0
        self.started = 0.0
        self.options = {"GLUT_ACTION_ON_WINDOW_CLOSE": 0, "GLUT_RENDERING_CONTEXT": 0,
                        "GLUT_DIRECT_RENDERING": FC["GLUT_TRY_DIRECT_CONTEXT"],
                        "GLUT_MULTISAMPLE": 4, "GLUT_SKIP_STALE_MOTION_EVENTS": 0,
                        "GLUT_GEOMETRY_VISUALIZE_NORMALS": 0}
        self.key_repeat = C.GLUT_KEY_REPEAT_ON
        self.modifiers: int | None = None
        self.leave_requested = False
        self.in_main_loop = False
        self.frames: dict[int, list[np.ndarray]] = {}
        self.swapped_this_pass: set[int] = set()
        self.activity = ""          # what the program is doing now, for the time-limit message
        self.frame_times: dict[int, list[float]] = {}

    # -- initialisation --------------------------------------------------------------------------
    def glutInit(self, *args):
        """PyOpenGL's forms: glutInit(), glutInit(sys.argv), glutInit(argc, argv), glutInit('a', 'b').
        Returns the arguments freeglut leaves (its own options removed), as bytes as PyOpenGL does;
        called again, it returns its arguments untouched (PyOpenGL's guard)."""
        if self.initialised:
            return args
        if args and isinstance(args[0], int) and not isinstance(args[0], bool):
            argv = list(args[1]) if len(args) == 2 and not isinstance(args[1], (str, bytes)) \
                else list(args[1:])
        elif args and isinstance(args[0], (str, bytes)):
            argv = list(args)
        elif args:
            argv = list(args[0])
        else:
            argv = []
        argv = [_text(a) for a in argv] or ["foo"]
        remaining = self._take_options(argv)
        self.initialised = True
        self.clock_ms = 0.0
        self.started = time.monotonic()
        return [a.encode() for a in remaining]

    def _take_options(self, argv: list[str]) -> list[str]:
        """freeglut's command-line options (-display, -geometry, -direct, -indirect, -iconic,
        -gldebug, -sync), as fgPlatformInitialize and glutInit read them."""
        remaining, i = [argv[0]], 1
        while i < len(argv):
            arg = argv[i]
            if arg in ("-display", "-geometry"):
                if i + 1 >= len(argv):
                    raise GlutError(f"{arg} parameter must be followed by a "
                                    f"{'display name' if arg == '-display' else 'geometry'}")
                if arg == "-geometry":
                    self._geometry(argv[i + 1])
                i += 2
                continue
            if arg in ("-direct", "-indirect"):
                wanted, other = ((FC["GLUT_FORCE_DIRECT_CONTEXT"], FC["GLUT_FORCE_INDIRECT_CONTEXT"])
                                 if arg == "-direct" else
                                 (FC["GLUT_FORCE_INDIRECT_CONTEXT"], FC["GLUT_FORCE_DIRECT_CONTEXT"]))
                if self.options["GLUT_DIRECT_RENDERING"] == other:
                    raise GlutError("parameters ambiguity, -direct and -indirect cannot be both "
                                    "specified")
                self.options["GLUT_DIRECT_RENDERING"] = wanted
            if arg not in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
                remaining.append(arg)
            i += 1
        return remaining

    def _geometry(self, text: str) -> None:
        match = re.fullmatch(r"(?:(\d+)x(\d+))?([+-]\d+)?([+-]\d+)?", text.strip())
        if not match:
            return
        w, h, x, y = match.groups()
        if w and h:
            self.init_size = (int(w), int(h))
        if x and y:
            self.init_position = (int(x), int(y))

    def _require_init(self, name: str) -> None:
        if not self.initialised:
            raise GlutError(f"Function <{name}> called without first calling 'glutInit'.")

    def glutInitDisplayMode(self, mode):
        self.init_mode = int(mode)

    def glutInitDisplayString(self, string):
        """Accepted; the display mode bits stay what glutInitDisplayMode gave."""

    def glutInitWindowSize(self, width, height):
        # freeglut ignores a size that is not positive: windows keep the default
        width, height = int(width), int(height)
        self.init_size = (width, height) if width > 0 and height > 0 else DEFAULT_WINDOW_SIZE

    def glutInitWindowPosition(self, x, y):
        self.init_position = (int(x), int(y))

    def glutInitContextVersion(self, major, minor):
        pass

    def glutInitContextFlags(self, flags):
        pass

    def glutInitContextProfile(self, profile):
        pass

    def glutInitErrorFunc(self, func):
        pass

    def glutInitWarningFunc(self, func):
        pass

    def glutSetOption(self, what, value):
        name = self._enum_name(what)
        if name == "GLUT_INIT_WINDOW_X":
            self.init_position = (int(value), self.init_position[1])
        elif name == "GLUT_INIT_WINDOW_Y":
            self.init_position = (self.init_position[0], int(value))
        elif name == "GLUT_INIT_WINDOW_WIDTH":
            self.init_size = (int(value), self.init_size[1])
        elif name == "GLUT_INIT_WINDOW_HEIGHT":
            self.init_size = (self.init_size[0], int(value))
        elif name == "GLUT_INIT_DISPLAY_MODE":
            self.init_mode = int(value)
        elif name:
            self.options[name] = int(value)

    # -- windows ---------------------------------------------------------------------------------
    def glutCreateWindow(self, title):
        self._require_init("glutCreateWindow")
        width, height = self.settings.size or self.init_size
        x, y = self.init_position
        return self._create(None, _text(title), x, y, width, height).id

    def glutCreateSubWindow(self, window, x, y, width, height):
        self._require_init("glutCreateSubWindow")
        parent = self._window(window, "glutCreateSubWindow")
        child = self._create(parent, "", int(x), int(y), max(int(width), 1), max(int(height), 1))
        parent.children.append(child)
        return child.id

    def _create(self, parent, title, x, y, width, height) -> Window:
        if width <= 0 or height <= 0:
            raise GlutError(f"window size {width}x{height} must be positive")
        if self.init_mode & (C.GLUT_INDEX | C.GLUT_STEREO):
            # Mesa has neither colour-index nor stereo configs: freeglut 3.4 gives up here
            raise GlutError("Internal error <FBConfig with necessary capabilities not found> in "
                            "function fgOpenWindow")
        bits = framebuffer_bits(self.init_mode)
        surface = self.backend.create(width, height, bits)
        window = Window(self.next_window_id, parent, title, x, y, width, height, self.init_mode,
                        bits, surface)
        self.next_window_id += 1
        self.windows[window.id] = window
        self.window_order.append(window.id)
        self.current = window
        return window

    def _window(self, window_id=None, name="glut") -> Window:
        if window_id is None:
            if self.current is None:
                raise GlutError(f" ERROR:  Function <{name}> called with no current window defined.")
            return self.current
        window = self.windows.get(int(window_id))
        if window is None:
            raise GlutError(f" ERROR:  Function <{name}> called with invalid window {window_id}")
        return window

    def glutGetWindow(self):
        return self.current.id if self.current else 0

    def glutSetWindow(self, window):
        self.current = self._window(window, "glutSetWindow")
        self.backend.make_current(self.current.surface)

    def glutDestroyWindow(self, window):
        target = self._window(window, "glutDestroyWindow")
        for child in list(target.children):
            self.glutDestroyWindow(child.id)
        close = target.callbacks.get("Close") or target.callbacks.get("WMClose")
        if close:
            self._call(target, close)
        if target.parent:
            target.parent.children.remove(target)
        self.backend.destroy(target.surface)
        del self.windows[target.id]
        self.window_order.remove(target.id)
        if self.current is target:
            self.current = None

    def glutReshapeWindow(self, width, height):
        window = self._window(None, "glutReshapeWindow")
        width, height = int(width), int(height)
        if width <= 0 or height <= 0:
            raise GlutError(f"glutReshapeWindow: size {width}x{height} must be positive")
        if (width, height) != (window.width, window.height):
            window.surface = self.backend.resize(window.surface, width, height)
            window.width, window.height = width, height
            window.needs_reshape = window.redisplay = True

    def glutPositionWindow(self, x, y):
        window = self._window(None, "glutPositionWindow")
        window.x, window.y = int(x), int(y)
        window.full_screen = False

    def glutFullScreen(self):
        window = self._window(None, "glutFullScreen")
        if window.parent is None and not window.full_screen:
            self.glutReshapeWindow(*SCREEN_SIZE)
            window.x = window.y = 0
            window.full_screen = True

    def glutLeaveFullScreen(self):
        self._window(None, "glutLeaveFullScreen").full_screen = False

    def glutFullScreenToggle(self):
        window = self._window(None, "glutFullScreenToggle")
        if window.full_screen:
            window.full_screen = False
        else:
            self.glutFullScreen()

    def glutSetWindowTitle(self, title):
        self._window(None, "glutSetWindowTitle").title = _text(title)

    def glutSetIconTitle(self, title):
        self._window(None, "glutSetIconTitle")

    def glutShowWindow(self):
        window = self._window(None, "glutShowWindow")
        window.visible = window.needs_status = window.redisplay = True

    def glutHideWindow(self):
        window = self._window(None, "glutHideWindow")
        window.visible, window.needs_status = False, True

    def glutIconifyWindow(self):
        self.glutHideWindow()

    def glutPushWindow(self):
        self._window(None, "glutPushWindow")

    def glutPopWindow(self):
        self._window(None, "glutPopWindow")

    def glutSetCursor(self, cursor):
        self._window(None, "glutSetCursor").cursor = int(cursor)

    def glutWarpPointer(self, x, y):
        self._window(None, "glutWarpPointer")

    def glutSetWindowData(self, data):
        self._window(None, "glutSetWindowData").data = data

    def glutGetWindowData(self):
        return self._window(None, "glutGetWindowData").data

    def glutPostRedisplay(self):
        self._window(None, "glutPostRedisplay").redisplay = True

    def glutPostWindowRedisplay(self, window):
        self._window(window, "glutPostWindowRedisplay").redisplay = True

    def glutPostOverlayRedisplay(self):
        pass

    def glutPostWindowOverlayRedisplay(self, window):
        pass

    def glutSwapBuffers(self):
        window = self._window(None, "glutSwapBuffers")
        if not window.double_buffered:
            return          # freeglut flushes; the frame is taken when display returns
        self._capture(window)

    def glutReportErrors(self):
        pass

    def glutIgnoreKeyRepeat(self, ignore):
        self._window(None, "glutIgnoreKeyRepeat").ignore_key_repeat = bool(ignore)

    def glutSetKeyRepeat(self, mode):
        self.key_repeat = int(mode)

    def glutGetModifiers(self):
        if self.modifiers is None:
            sys.stderr.write("freeglut: glutGetModifiers() called outside an input callback\n")
            return 0
        return self.modifiers

    def glutExtensionSupported(self, name):
        from . import GL
        extensions = GL.glGetString(GL.GL_EXTENSIONS) or b""
        return int(_text(name).encode() in extensions.split())

    # -- overlays, colour maps, layers (none on these contexts) -----------------------------------
    def glutEstablishOverlay(self):
        raise GlutError("glutEstablishOverlay: overlays are not supported (glutLayerGet("
                        "GLUT_OVERLAY_POSSIBLE) is 0)")

    def glutRemoveOverlay(self):
        pass

    def glutUseLayer(self, layer):
        pass

    def glutShowOverlay(self):
        pass

    def glutHideOverlay(self):
        pass

    def glutSetColor(self, index, red, green, blue):
        pass

    def glutGetColor(self, index, component):
        return -1.0

    def glutCopyColormap(self, window):
        pass

    # -- menus (accepted; nothing is shown) -------------------------------------------------------
    def glutCreateMenu(self, func):
        self._require_init("glutCreateMenu")
        menu = Menu(self.next_menu_id, func)
        self.next_menu_id += 1
        self.menus[menu.id] = menu
        self.current_menu = menu
        return menu.id

    def _menu(self, name) -> Menu:
        if self.current_menu is None:
            raise GlutError(f" ERROR:  Function <{name}> called with no current menu defined.")
        return self.current_menu

    def glutDestroyMenu(self, menu):
        removed = self.menus.pop(int(menu), None)
        if removed is self.current_menu:
            self.current_menu = None

    def glutGetMenu(self):
        return self.current_menu.id if self.current_menu else 0

    def glutSetMenu(self, menu):
        if int(menu) in self.menus:
            self.current_menu = self.menus[int(menu)]

    def glutAddMenuEntry(self, label, value):
        self._menu("glutAddMenuEntry").entries.append((_text(label), int(value), False))

    def glutAddSubMenu(self, label, submenu):
        self._menu("glutAddSubMenu").entries.append((_text(label), int(submenu), True))

    def glutChangeToMenuEntry(self, item, label, value):
        self._change_entry("glutChangeToMenuEntry", item, (_text(label), int(value), False))

    def glutChangeToSubMenu(self, item, label, submenu):
        self._change_entry("glutChangeToSubMenu", item, (_text(label), int(submenu), True))

    def _change_entry(self, name, item, entry):
        entries = self._menu(name).entries
        if not 1 <= int(item) <= len(entries):
            raise GlutError(f"{name}: menu item {item} out of range (1..{len(entries)})")
        entries[int(item) - 1] = entry

    def glutRemoveMenuItem(self, item):
        entries = self._menu("glutRemoveMenuItem").entries
        if 1 <= int(item) <= len(entries):
            del entries[int(item) - 1]

    def glutAttachMenu(self, button):
        menu = self._menu("glutAttachMenu")
        self._window(None, "glutAttachMenu").menus[int(button)] = menu.id

    def glutDetachMenu(self, button):
        self._window(None, "glutDetachMenu").menus.pop(int(button), None)

    def glutSetMenuData(self, data):
        self._menu("glutSetMenuData").data = data

    def glutGetMenuData(self):
        return self._menu("glutGetMenuData").data

    # -- callbacks -------------------------------------------------------------------------------
    def _register(self, kind: str, func) -> None:
        if kind in GLOBAL_CALLBACKS:
            target = self.global_callbacks
        else:
            target = self._window(None, f"glut{kind}Func").callbacks
        if func is None or func == 0:
            target.pop(kind, None)
        elif not callable(func):
            raise TypeError(f"glut{kind}Func: {func!r} is not callable")
        else:
            target[kind] = func

    def glutTimerFunc(self, milliseconds, func, value):
        if not callable(func):
            raise TypeError(f"glutTimerFunc: {func!r} is not callable")
        self.timer_order += 1
        due = self.clock_ms + max(int(milliseconds), 0)
        self.timers.append((due, self.timer_order, func, value))

    # -- queries ---------------------------------------------------------------------------------
    def _enum_name(self, value) -> str:
        value = int(value)
        names = GET_NAMES.get(value, ())
        return names[0] if names else ""

    def glutGet(self, what):
        what = int(what)
        window = self.current
        bits = window.bits if window else framebuffer_bits(self.init_mode)
        simple = {
            C.GLUT_INIT_WINDOW_X: self.init_position[0], C.GLUT_INIT_WINDOW_Y: self.init_position[1],
            C.GLUT_INIT_WINDOW_WIDTH: self.init_size[0], C.GLUT_INIT_WINDOW_HEIGHT: self.init_size[1],
            C.GLUT_INIT_DISPLAY_MODE: self.init_mode, FC["GLUT_INIT_STATE"]: int(self.initialised),
            FC["GLUT_INIT_MAJOR_VERSION"]: 1, FC["GLUT_INIT_MINOR_VERSION"]: 0,
            FC["GLUT_INIT_FLAGS"]: 0, FC["GLUT_INIT_PROFILE"]: 0,
            C.GLUT_ELAPSED_TIME: int(self.clock_ms + CLOCK_EPSILON), C.GLUT_SCREEN_WIDTH: SCREEN_SIZE[0],
            C.GLUT_SCREEN_HEIGHT: SCREEN_SIZE[1], C.GLUT_SCREEN_WIDTH_MM: SCREEN_SIZE_MM[0],
            C.GLUT_SCREEN_HEIGHT_MM: SCREEN_SIZE_MM[1], C.GLUT_DISPLAY_MODE_POSSIBLE: 1,
            FC["GLUT_VERSION"]: FREEGLUT_VERSION, C.GLUT_MENU_NUM_ITEMS:
                len(self.current_menu.entries) if self.current_menu else 0,
            FC["GLUT_ACTION_ON_WINDOW_CLOSE"]: self.options["GLUT_ACTION_ON_WINDOW_CLOSE"],
            FC["GLUT_RENDERING_CONTEXT"]: self.options["GLUT_RENDERING_CONTEXT"],
            FC["GLUT_DIRECT_RENDERING"]: self.options["GLUT_DIRECT_RENDERING"],
            C.GLUT_MULTISAMPLE: self.options["GLUT_MULTISAMPLE"],
            FC["GLUT_SKIP_STALE_MOTION_EVENTS"]: self.options["GLUT_SKIP_STALE_MOTION_EVENTS"],
            FC["GLUT_GEOMETRY_VISUALIZE_NORMALS"]: self.options["GLUT_GEOMETRY_VISUALIZE_NORMALS"],
        }
        if what in simple:
            return simple[what]
        per_window = {
            C.GLUT_WINDOW_RED_SIZE: 8, C.GLUT_WINDOW_GREEN_SIZE: 8, C.GLUT_WINDOW_BLUE_SIZE: 8,
            C.GLUT_WINDOW_ALPHA_SIZE: bits["alpha"], C.GLUT_WINDOW_DEPTH_SIZE: bits["depth"],
            C.GLUT_WINDOW_STENCIL_SIZE: bits["stencil"],
            C.GLUT_WINDOW_BUFFER_SIZE: 24 + bits["alpha"],
            C.GLUT_WINDOW_ACCUM_RED_SIZE: bits["accum"], C.GLUT_WINDOW_ACCUM_GREEN_SIZE: bits["accum"],
            C.GLUT_WINDOW_ACCUM_BLUE_SIZE: bits["accum"], C.GLUT_WINDOW_ACCUM_ALPHA_SIZE: bits["accum"],
            C.GLUT_WINDOW_DOUBLEBUFFER: int(bool(window and window.double_buffered)),
            C.GLUT_WINDOW_RGBA: 1, C.GLUT_WINDOW_COLORMAP_SIZE: 0,
            C.GLUT_WINDOW_NUM_SAMPLES: 0, C.GLUT_WINDOW_STEREO: 0, FC["GLUT_WINDOW_SRGB"]: 0,
            C.GLUT_WINDOW_FORMAT_ID: 0,
        }
        if window is None:
            return 0 if what in per_window or what in WINDOW_GEOMETRY else -1
        if what in per_window:
            return per_window[what]
        geometry = {
            C.GLUT_WINDOW_X: window.x, C.GLUT_WINDOW_Y: window.y,
            C.GLUT_WINDOW_WIDTH: window.width, C.GLUT_WINDOW_HEIGHT: window.height,
            C.GLUT_WINDOW_PARENT: window.parent.id if window.parent else 0,
            C.GLUT_WINDOW_NUM_CHILDREN: len(window.children), C.GLUT_WINDOW_CURSOR: window.cursor,
            FC["GLUT_WINDOW_BORDER_WIDTH"]: 0, FC["GLUT_WINDOW_HEADER_HEIGHT"]: 0,
            FC["GLUT_FULL_SCREEN"]: int(window.full_screen),
        }
        if what in geometry:
            return geometry[what]
        sys.stderr.write(f"freeglut: glutGet(): missing enum handle {what}\n")
        return -1

    def glutDeviceGet(self, what):
        what = int(what)
        values = {
            # freeglut 3.4's answers on Xvfb, its joystick and spaceball defaults included
            C.GLUT_HAS_KEYBOARD: 1, C.GLUT_HAS_MOUSE: 1, C.GLUT_NUM_MOUSE_BUTTONS: 10,
            C.GLUT_HAS_SPACEBALL: 0, C.GLUT_HAS_DIAL_AND_BUTTON_BOX: 0, C.GLUT_HAS_TABLET: 0,
            C.GLUT_NUM_SPACEBALL_BUTTONS: 2, C.GLUT_NUM_BUTTON_BOX_BUTTONS: 0, C.GLUT_NUM_DIALS: 0,
            C.GLUT_NUM_TABLET_BUTTONS: 0, C.GLUT_HAS_JOYSTICK: 0, C.GLUT_OWNS_JOYSTICK: 1,
            C.GLUT_JOYSTICK_BUTTONS: 32, C.GLUT_JOYSTICK_AXES: 2, C.GLUT_JOYSTICK_POLL_RATE: 0,
            C.GLUT_DEVICE_IGNORE_KEY_REPEAT: int(bool(self.current and self.current.ignore_key_repeat)),
            C.GLUT_DEVICE_KEY_REPEAT: self.key_repeat,
        }
        if what in values:
            return values[what]
        sys.stderr.write(f"freeglut: glutDeviceGet(): missing enum handle {what}\n")
        return -1

    def glutLayerGet(self, what):
        values = {C.GLUT_OVERLAY_POSSIBLE: 0, C.GLUT_LAYER_IN_USE: C.GLUT_NORMAL,
                  C.GLUT_HAS_OVERLAY: 0, C.GLUT_TRANSPARENT_INDEX: 0,
                  C.GLUT_NORMAL_DAMAGED: 0, C.GLUT_OVERLAY_DAMAGED: -1}
        if int(what) in values:
            return values[int(what)]
        sys.stderr.write(f"freeglut: glutLayerGet(): missing enum handle {int(what)}\n")
        return -1

    def glutGetProcAddress(self, name):
        return None

    # -- game mode and video resize (not available) -----------------------------------------------
    def glutGameModeString(self, string):
        pass

    def glutGameModeGet(self, what):
        return 0 if int(what) in (C.GLUT_GAME_MODE_ACTIVE, C.GLUT_GAME_MODE_POSSIBLE) else -1

    def glutVideoResizeGet(self, what):
        return 0

    # -- the main loop ---------------------------------------------------------------------------
    def glutMainLoop(self):
        self._require_init("glutMainLoop")
        self.in_main_loop, self.leave_requested = True, False
        try:
            while not self.leave_requested:
                if not self.windows:
                    break
                if not self._pass(with_idle=True):
                    return self._end_waiting()
        finally:
            self.in_main_loop = False
        action = self.options["GLUT_ACTION_ON_WINDOW_CLOSE"]
        self._deinitialise()
        if action == FC["GLUT_ACTION_EXIT"]:
            raise SystemExit(0)     # freeglut calls exit(0) when the loop ends this way

    def _deinitialise(self) -> None:
        """What freeglut's loop does on the way out: windows, menus, timers and options go, and
        glutInit may run again. The frames recorded stay."""
        frames, frame_times, settings = self.frames, self.frame_times, self.settings
        self.reset(settings)
        self.frames, self.frame_times = frames, frame_times

    def glutMainLoopEvent(self):
        self._require_init("glutMainLoopEvent")
        if not self._pass(with_idle=False) and not self.settings.realtime:
            self._end_waiting()

    def glutLeaveMainLoop(self):
        self.leave_requested = True

    def glutExit(self):
        self._deinitialise()

    def _end_waiting(self):
        raise ProgramStopped("the program waits for input: no idle callback, timer or redisplay left")

    def _pass(self, with_idle: bool) -> bool:
        """One pass of the loop; False when nothing happened and nothing ever will."""
        if self.settings.realtime:
            self.clock_ms = (time.monotonic() - self.started) * 1000.0
        if self.settings.pump:
            self.settings.pump(self)
        worked = self._window_events()
        fired = self._fire_timers()
        worked = self._window_display() or worked
        idle = self.global_callbacks.get("Idle") if with_idle else None
        if idle is not None:
            self._call(None, idle)
        self._record_frames()        # what the displays and the idle callback swapped
        if self.settings.realtime:
            if not (idle or worked or fired):
                    time.sleep(0.005)        # waiting for input: do not spin
            return True
        if idle is not None or worked or fired or any(w.redisplay for w in self.windows.values()):
            self.clock_ms += self.settings.tick_ms
        elif self.timers:
            self.clock_ms = max(self.clock_ms, min(t[0] for t in self.timers))
        else:
            return False
        if self.clock_ms > MAX_CLOCK_MS:
            raise ProgramStopped(f"{MAX_CLOCK_MS / 1000:.0f} s of program time passed")
        return True

    def _fire_timers(self) -> bool:
        due = sorted(t for t in self.timers if t[0] <= self.clock_ms + CLOCK_EPSILON)
        for timer in due:
            self.timers.remove(timer)
        for _, _, func, value in due:
            self._call(None, func, value)
        return bool(due)

    def _live_windows(self):
        return [self.windows[w] for w in list(self.window_order) if w in self.windows]

    def _window_events(self) -> bool:
        """Reshape, then visibility or window status: as freeglut runs them on the window's
        first map, before the timers that are due and the first display (measured on Xvfb)."""
        worked = False
        for window in self._live_windows():
            if window.needs_reshape:
                window.needs_reshape = False
                self._make_current(window)
                reshape = window.callbacks.get("Reshape")
                if reshape:
                    self._call(window, reshape, window.width, window.height)
                else:
                    self._default_reshape(window)
                worked = True
            if window.needs_status:
                window.needs_status = False
                state = C.GLUT_VISIBLE if window.visible else C.GLUT_NOT_VISIBLE
                if "WindowStatus" in window.callbacks:
                    status = C.GLUT_FULLY_RETAINED if window.visible else C.GLUT_HIDDEN
                    self._call(window, window.callbacks["WindowStatus"], status)
                elif "Visibility" in window.callbacks:
                    self._call(window, window.callbacks["Visibility"], state)
        return worked

    def _window_display(self) -> bool:
        worked = False
        for window in self._live_windows():
            if window.redisplay and window.visible and window.id in self.windows:
                window.redisplay = False
                display = window.callbacks.get("Display")
                if display is None:
                    raise GlutError(f"ERROR:  No display callback registered for window {window.id}")
                self._make_current(window)
                self._call(window, display)
                if not window.double_buffered and window.id in self.windows:
                    self._capture(window)
                worked = True
        return worked

    def _default_reshape(self, window: Window) -> None:
        """freeglut's reshape when none is registered: the viewport covers the window."""
        self.backend.viewport(window.surface, window.width, window.height)

    def _make_current(self, window: Window) -> None:
        self.current = window
        self.backend.make_current(window.surface)

    def _call(self, window, func, *args):
        """Run a callback with `window` current, as freeglut does."""
        if window is not None:
            self._make_current(window)
        self.activity = f"{getattr(func, '__name__', 'callback')}{args!r}"
        try:
            return func(*args)
        finally:
            self.activity = ""

    # -- frames ----------------------------------------------------------------------------------
    def _capture(self, window: Window) -> None:
        if window.id in self.swapped_this_pass:
            self._record_frames()         # a display callback drawing frame after frame
        window.image = self.backend.read_color(window.surface)
        self.swapped_this_pass.add(window.id)
        if not self.in_main_loop:
            self._record_frames()

    def _record_frames(self) -> None:
        tops = {self.windows[w].top().id for w in self.swapped_this_pass if w in self.windows}
        self.swapped_this_pass.clear()
        for top_id in sorted(tops):
            window = self.windows[top_id]
            image = self._composite(window)
            frames = self.frames.setdefault(top_id, [])
            frames.append(image)
            self.frame_times.setdefault(top_id, []).append(self.clock_ms)
            if self.settings.on_frame:
                self.settings.on_frame(top_id, len(frames) - 1, image)
            if (not self.settings.realtime and top_id == self.first_window_id()
                    and len(frames) >= self.settings.frames):
                raise ProgramStopped(f"frame limit ({self.settings.frames}) reached")

    def first_window_id(self) -> int:
        return min(self.frames) if self.frames else 0

    def _composite(self, window: Window) -> np.ndarray:
        if window.image is None:
            window.image = self.backend.read_color(window.surface)
        image = window.image.copy()
        for child in window.children:
            sub = self._composite(child)
            # GLUT positions from the parent's top-left corner; image rows run bottom-up.
            top = window.height - child.y - child.height
            y0, x0 = max(top, 0), max(child.x, 0)
            y1, x1 = min(top + child.height, window.height), min(child.x + child.width, window.width)
            if y1 > y0 and x1 > x0:
                image[y0:y1, x0:x1] = sub[y0 - top:y1 - top, x0 - child.x:x1 - child.x]
        return image

    # -- input events (window mode) ---------------------------------------------------------------
    def deliver(self, window_id: int, kind: str, *args, modifiers: int = 0) -> None:
        """Run `window_id`'s callback `kind` (Keyboard, Special, Mouse, Motion, ...) with `args`,
        with glutGetModifiers answering `modifiers` during input callbacks."""
        window = self.windows.get(window_id)
        if window is None:
            return
        if kind == "Reshape":
            self.current = window
            self.glutReshapeWindow(*args)
            return
        if kind == "Mouse" and args[0] >= 3 and "MouseWheel" in window.callbacks:
            if args[1] != C.GLUT_DOWN:
                return
            # freeglut: wheel steps go to the wheel callback where there is one (button 3 is up)
            kind, args = "MouseWheel", (0, 1 if args[0] == 3 else -1, args[2], args[3])
        func = window.callbacks.get(kind)
        if func is None:
            return
        self.modifiers = modifiers if kind in INPUT_CALLBACKS else None
        try:
            self._call(window, func, *args)
        finally:
            self.modifiers = None

    # -- the module a program sees ----------------------------------------------------------------
    def functions(self) -> dict[str, Callable]:
        """Every glut* call, bound to this runtime; the unsupported ones raise naming themselves."""
        names = {}
        for name in dir(self):
            if name.startswith("glut"):
                method = getattr(self, name)
                names[name] = method if name in RUNS_CALLBACKS else _checked_arguments(method)
        for kind in WINDOW_CALLBACKS + GLOBAL_CALLBACKS:
            names[f"glut{kind}Func"] = _checked_arguments(self._registration(kind))
        for name in UNSUPPORTED:
            names.setdefault(name, _unsupported(name))
        return names

    def _registration(self, kind):
        def register(func, *args):
            self._register(kind, func)
        register.__name__ = f"glut{kind}Func"
        return register


INPUT_CALLBACKS = ("Keyboard", "KeyboardUp", "Special", "SpecialUp", "Mouse", "MouseWheel",
                   "Motion", "PassiveMotion")
UNSUPPORTED = ("glutEnterGameMode", "glutLeaveGameMode", "glutSetupVideoResizing",
               "glutStopVideoResizing", "glutVideoResize", "glutVideoPan", "glutForceJoystickFunc",
               "glutGetModeValues")
GET_NAMES: dict[int, tuple] = {}
for _name, _value in list(vars(C).items()) + list(FC.items()):
    if _name.startswith(("GLUT_INIT_", "GLUT_MULTISAMPLE", "GLUT_ACTION_ON", "GLUT_RENDERING", "GLUT_DIRECT_RENDERING",
                         "GLUT_SKIP", "GLUT_GEOMETRY")) and isinstance(_value, int):
        GET_NAMES.setdefault(_value, ())
        GET_NAMES[_value] += (_name,)
WINDOW_GEOMETRY = {C.GLUT_WINDOW_X, C.GLUT_WINDOW_Y, C.GLUT_WINDOW_WIDTH, C.GLUT_WINDOW_HEIGHT,
                   C.GLUT_WINDOW_PARENT, C.GLUT_WINDOW_NUM_CHILDREN, C.GLUT_WINDOW_CURSOR}


# The calls that run the program's callbacks: errors from those must pass through untouched.
RUNS_CALLBACKS = frozenset({"glutMainLoop", "glutMainLoopEvent", "glutDestroyWindow", "glutExit",
                            "glutInit"})


def _checked_arguments(method):
    """`method`, raising ctypes.ArgumentError naming the call for arguments of the wrong type
    (what PyOpenGL's ctypes wrappers raise), instead of an error from inside the runtime."""
    import ctypes
    import functools

    @functools.wraps(method)
    def call(*args):
        try:
            return method(*args)
        except (TypeError, ValueError) as exc:
            raise ctypes.ArgumentError(f"{method.__name__}{args!r}: {exc}") from None
    return call


def _unsupported(name: str):
    def call(*args, **kwargs):
        raise NotImplementedError(f"{name} is not supported by softrender's GLUT (no game mode, "
                                  f"video resizing or joystick on a headless context)")
    call.__name__ = name
    return call


# ---------------------------------------------------------------------------------------------
# running a program

ENGINE_NAMES = ("softrender", "llvmpipe", "softpipe")
STARTUP_ALLOWANCE_S = 180.0     # imports and first numba compiles before the program's clock


@dataclass
class ProgramRun:
    """What running a program gave: its frames and how it ended.

    status: "ok" (frame limit reached, the program ended, or it waits for input), "error" (an
    exception, a freeglut error or a non-zero exit) or "timeout" (stopped at the time limit).
    frames: the first top-level window's frames, (H, W, 4) uint8 with row 0 at the bottom.
    """
    engine: str
    status: str
    message: str
    frames: list = field(default_factory=list)
    frame_times_ms: list = field(default_factory=list)
    error: str | None = None
    output: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def _program_line(exc: BaseException, path: str) -> str:
    import traceback
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if f.filename == path]
    return f" (at {os.path.basename(path)} line {frames[-1].lineno})" if frames else ""


def execute(path, args=(), runtime: GlutRuntime | None = None, time_limit: float = 120.0,
            engine: str = "softrender") -> ProgramRun:
    """Run the program at `path` in this process as `__main__`, with its own directory as cwd and
    sys.path[0] and argv [path, *args]. `runtime` (already bound into the OpenGL.GLUT the program
    imports) has its settings; `time_limit` seconds of wall time stop it wherever it is."""
    import runpy
    import signal
    import threading

    path = os.path.abspath(str(path))
    runtime = runtime or _softrender_runtime()
    saved = (os.getcwd(), list(sys.argv), list(sys.path))
    os.chdir(os.path.dirname(path))
    sys.argv = [path, *map(str, args)]
    sys.path.insert(0, os.path.dirname(path))
    alarm = threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer")

    def out_of_time(signum, frame):
        doing = f" while running {runtime.activity}" if runtime.activity else ""
        count = len(runtime.frames.get(runtime.first_window_id(), []))
        raise ProgramStopped(f"time limit ({time_limit:g} s) reached{doing}, after {count} "
                             f"frame(s): a callback that never returns?", timed_out=True)

    if alarm:
        previous = signal.signal(signal.SIGALRM, out_of_time)
        signal.setitimer(signal.ITIMER_REAL, time_limit)
    status, message, error = "ok", "the program ended", None
    try:
        runpy.run_path(path, run_name="__main__")
    except ProgramStopped as stop:
        status, message = ("timeout" if stop.timed_out else "ok"), stop.reason
    except SystemExit as stop:
        code = stop.code
        if code in (None, 0):
            message = "the program exited"
        else:
            status, message = "error", f"the program exited with status {code}"
            error = message
    except GlutError as exc:
        status, message = "error", f"freeglut: {exc}{_program_line(exc, path)}"
        error = message
    except Exception as exc:     # the program's own error, or a call softrender lacks
        status = "error"
        message = error = f"{type(exc).__name__}: {exc}{_program_line(exc, path)}"
    finally:
        if alarm:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)
        os.chdir(saved[0])
        sys.argv[:] = saved[1]
        sys.path[:] = saved[2]
    first = runtime.first_window_id()
    return ProgramRun(engine, status, message, runtime.frames.get(first, []),
                      runtime.frame_times.get(first, []), error)


def _softrender_runtime() -> GlutRuntime:
    from . import GLUT
    return GLUT.runtime


def run_program(path, args=(), frames: int = 5, size: tuple[int, int] | None = None,
                engine: str = "softrender", time_limit: float = 120.0) -> ProgramRun:
    """Run an unmodified GLUT program headless on `engine` ("softrender", "llvmpipe" or
    "softpipe") in a process of its own, and return its frames and how it ended.

    `frames`: frames of the first window to record before stopping; `size`: (width, height)
    forced on every top-level window (None: what the program asks for); `time_limit`: seconds
    the program may run (after the imports), whatever it is doing. The child process is killed
    if it outlives that by STARTUP_ALLOWANCE_S.
    """
    import json
    import subprocess
    import tempfile
    from pathlib import Path

    if engine not in ENGINE_NAMES:
        raise ValueError(f"unknown engine {engine!r}; choose from {', '.join(ENGINE_NAMES)}")
    root = str(Path(__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [root] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    with tempfile.TemporaryDirectory(prefix="softrender-run-") as scratch:
        result = os.path.join(scratch, "result.npz")
        entry = ["softrender", "run-child"] if engine == "softrender" else ["reference.glut"]
        command = [sys.executable, "-m", *entry, "--engine", engine,
                   "--frames", str(int(frames)), "--time-limit", str(float(time_limit)),
                   "--result", result]
        if size:
            command += ["--size", f"{int(size[0])}x{int(size[1])}"]
        command += ["--", os.path.abspath(str(path)), *map(str, args)]
        try:
            child = subprocess.run(command, env=env, capture_output=True, text=True,
                                   timeout=time_limit + STARTUP_ALLOWANCE_S)
        except subprocess.TimeoutExpired as expired:
            output = "".join(part.decode("utf-8", "replace") if isinstance(part, bytes)
                             else part for part in (expired.stdout or "", expired.stderr or ""))
            return ProgramRun(engine, "timeout", f"killed after {expired.timeout:g} s (the "
                              f"program did not stop at its time limit)", output=output[-4000:])
        output = (child.stdout + child.stderr)[-4000:]
        if not os.path.exists(result):
            return ProgramRun(engine, "error", f"the run ended with exit status "
                              f"{child.returncode} and no result", error=output[-600:],
                              output=output)
        with np.load(result, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
            images = [data[f"frame{i}"] for i in range(meta["frames"])]
    return ProgramRun(engine, meta["status"], meta["message"], images, meta["frame_times_ms"],
                      meta["error"], output)


def child_main(argv: list[str], install: Callable | None = None) -> int:
    """One run of a program, written to --result: `python -m softrender run-child ...`, or for
    Mesa `python -m reference.glut ...` (which passes its own `install`)."""
    import argparse
    import json

    parser = argparse.ArgumentParser(prog="softrender run-child")
    parser.add_argument("--engine", default="softrender", choices=ENGINE_NAMES)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--size", type=parse_size, default=None)
    parser.add_argument("--time-limit", type=float, default=120.0)
    parser.add_argument("--result", required=True)
    parser.add_argument("program")
    parser.add_argument("args", nargs=argparse.REMAINDER)
    options = parser.parse_args(argv)
    settings = RunSettings(frames=options.frames, size=options.size)
    runtime = (install or install_engine)(options.engine, settings)
    run = execute(options.program, options.args, runtime, options.time_limit, options.engine)
    meta = {"status": run.status, "message": run.message, "error": run.error,
            "frames": len(run.frames), "frame_times_ms": run.frame_times_ms}
    np.savez(options.result, meta=np.array(json.dumps(meta)),
             **{f"frame{i}": image for i, image in enumerate(run.frames)})
    return 0 if run.ok else 1


def install_engine(engine: str, settings: RunSettings) -> GlutRuntime:
    """Make `import OpenGL...` reach softrender in this process (softrender.pyopengl.install())
    and return its GLUT runtime with `settings`. (Mesa's twin is reference.glut.install_engine.)"""
    if engine != "softrender":
        raise ValueError(f"{engine} runs through reference.glut, in a process of its own")
    from . import pyopengl
    pyopengl.install()
    runtime = _softrender_runtime()
    runtime.reset(settings)
    return runtime


def parse_size(text: str) -> tuple[int, int]:
    import argparse
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must be WIDTHxHEIGHT, not {text!r}") from None
    if width <= 0 or height <= 0:
        raise argparse.ArgumentTypeError(f"size must be positive, not {text!r}")
    return width, height
