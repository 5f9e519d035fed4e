"""`softrender run --window`: a GLUT program in a real window (Tk), drawing with softrender.

Each frame the runtime records is shown in a Tk window; Tk's key, mouse, motion, enter/leave and
resize events become GLUT callbacks (translate_event, which needs no display). The clock is
wall time and there is no frame limit: the run ends when the window is closed or the program
leaves its main loop.
"""
from __future__ import annotations

from . import constants as C
from .glut_runtime import FREEGLUT_CONSTANTS as FC

# Tk keysyms of the keys freeglut reports through the special callback (keys with no character).
SPECIAL_KEYS = {
    **{f"F{n}": getattr(C, f"GLUT_KEY_F{n}") for n in range(1, 13)},
    "Left": C.GLUT_KEY_LEFT, "Up": C.GLUT_KEY_UP, "Right": C.GLUT_KEY_RIGHT,
    "Down": C.GLUT_KEY_DOWN, "Prior": C.GLUT_KEY_PAGE_UP, "Next": C.GLUT_KEY_PAGE_DOWN,
    "Home": C.GLUT_KEY_HOME, "End": C.GLUT_KEY_END, "Insert": C.GLUT_KEY_INSERT,
    "Num_Lock": FC["GLUT_KEY_NUM_LOCK"], "Begin": FC["GLUT_KEY_BEGIN"],
    "Shift_L": FC["GLUT_KEY_SHIFT_L"], "Shift_R": FC["GLUT_KEY_SHIFT_R"],
    "Control_L": FC["GLUT_KEY_CTRL_L"], "Control_R": FC["GLUT_KEY_CTRL_R"],
    "Alt_L": FC["GLUT_KEY_ALT_L"], "Alt_R": FC["GLUT_KEY_ALT_R"],
    "Super_L": FC["GLUT_KEY_SUPER_L"], "Super_R": FC["GLUT_KEY_SUPER_R"],
}
# Tk (X11) modifier state bits.
TK_SHIFT, TK_CONTROL, TK_ALT = 0x0001, 0x0004, 0x0008
TK_BUTTONS = 0x0100 | 0x0200 | 0x0400


def modifiers(state: int) -> int:
    return ((C.GLUT_ACTIVE_SHIFT if state & TK_SHIFT else 0)
            | (C.GLUT_ACTIVE_CTRL if state & TK_CONTROL else 0)
            | (C.GLUT_ACTIVE_ALT if state & TK_ALT else 0))


def translate_event(kind: str, *, keysym: str = "", char: str = "", num: int = 0, x: int = 0,
                    y: int = 0, state: int = 0, width: int = 0, height: int = 0):
    """A Tk event as the GLUT callback freeglut would run for it: (callback kind, args,
    modifiers), or None. kind: KeyPress, KeyRelease, ButtonPress, ButtonRelease, Motion, Enter,
    Leave, Configure. As freeglut on X11: a key with a character goes to the keyboard callback
    (Escape b'\\x1b', Delete b'\\x7f', Ctrl+A b'\\x01'), one without to the special callback;
    mouse buttons 1, 2, 3 are GLUT's left, middle, right and 4, 5 (the wheel) come as buttons 3, 4;
    motion with a button held is Motion, without PassiveMotion."""
    mods = modifiers(state)
    if kind in ("KeyPress", "KeyRelease"):
        up = "Up" if kind == "KeyRelease" else ""
        if char:
            return f"Keyboard{up}", (char.encode("latin-1", "replace")[:1], x, y), mods
        if keysym in SPECIAL_KEYS:
            return f"Special{up}", (SPECIAL_KEYS[keysym], x, y), mods
        return None
    if kind in ("ButtonPress", "ButtonRelease"):
        if num < 1:
            return None
        pressed = C.GLUT_DOWN if kind == "ButtonPress" else C.GLUT_UP
        return "Mouse", (num - 1, pressed, x, y), mods
    if kind == "Motion":
        return ("Motion" if state & TK_BUTTONS else "PassiveMotion"), (x, y), mods
    if kind in ("Enter", "Leave"):
        return "Entry", (C.GLUT_ENTERED if kind == "Enter" else C.GLUT_LEFT,), mods
    if kind == "Configure" and width > 0 and height > 0:
        return "Reshape", (width, height), mods
    return None


class DisplayUnavailable(RuntimeError):
    pass


def open_tk():
    try:
        import tkinter
    except ImportError as exc:
        raise DisplayUnavailable(f"--window needs tkinter ({exc}); install python3-tk") from None
    try:
        root = tkinter.Tk()
    except tkinter.TclError as exc:
        raise DisplayUnavailable(f"--window needs a display and there is none ({exc}); run "
                                 f"without --window to write the frames as PNG files") from None
    return tkinter, root


class TkPresenter:
    """Shows the first window's frames and feeds Tk's events to the runtime."""

    def __init__(self, tkinter, root):
        self.tk, self.root = tkinter, root
        self.label = tkinter.Label(root, borderwidth=0)
        self.label.pack(fill="both", expand=True)
        self.photo = None
        self.events = []
        self.closed = False
        self.size = None
        self.settled = False
        root.protocol("WM_DELETE_WINDOW", self._close)
        for kind in ("KeyPress", "KeyRelease", "ButtonPress", "ButtonRelease", "Motion",
                     "Enter", "Leave", "Configure"):
            root.bind(f"<{kind}>", lambda event, kind=kind: self.events.append((kind, event)),
                      add="+")

    def _close(self):
        self.closed = True

    def show(self, window_id, index, image):
        height, width = image.shape[:2]
        rows = image[::-1, :, :3].tobytes()
        header = f"P6 {width} {height} 255 ".encode()
        self.photo = self.tk.PhotoImage(data=header + rows, format="PPM")
        self.label.configure(image=self.photo)
        if self.size is None:
            self.size = (width, height)
            self.root.geometry(f"{width}x{height}")

    def pump(self, runtime):
        from .glut_runtime import ProgramStopped
        self.root.update()
        if self.closed:
            raise ProgramStopped("the window was closed")
        windows = sorted(runtime.windows)
        if not windows:
            return
        target = windows[0]
        runtime.glutSetWindow(target) if runtime.current is None else None
        events, self.events = self.events, []
        for kind, event in events:
            fields = dict(keysym=getattr(event, "keysym", "") or "",
                          char=getattr(event, "char", "") or "", x=_int(event, "x"),
                          y=_int(event, "y"), state=_int(event, "state"))
            if kind in ("ButtonPress", "ButtonRelease"):
                fields["num"] = _int(event, "num")
            if kind == "Configure":
                if event.widget is not self.root:
                    continue
                fields.update(width=_int(event, "width"), height=_int(event, "height"))
                size = (fields["width"], fields["height"])
                if not self.settled:     # Tk's own sizes until the first frame's geometry holds
                    self.settled = size == self.size
                    continue
                if size == self.size:
                    continue
                self.size = size
            translated = translate_event(kind, **fields)
            if translated:
                callback, args, mods = translated
                runtime.deliver(target, callback, *args, modifiers=mods)


def _int(event, name: str) -> int:
    value = getattr(event, name, 0)
    return value if isinstance(value, int) else 0


def run_in_window(program, args=(), size=None) -> int:
    """Run `program` with softrender in a Tk window; 0 when it ran and ended cleanly."""
    import sys
    from .glut_runtime import RunSettings, execute, install_engine
    try:
        tkinter, root = open_tk()
    except DisplayUnavailable as exc:
        print(f"softrender run: {exc}", file=sys.stderr)
        return 1
    presenter = TkPresenter(tkinter, root)
    settings = RunSettings(size=size, realtime=True, on_frame=presenter.show,
                           pump=presenter.pump)
    runtime = install_engine("softrender", settings)
    run = execute(program, args, runtime, time_limit=24 * 3600.0)
    root.destroy()
    print(f"softrender: {run.status}: {run.message}")
    return 0 if run.ok else 1
