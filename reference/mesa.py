"""Mesa as an engine: an OSMesa or EGL-surfaceless context driven through PyOpenGL.

    from reference.mesa import configure, MesaEngine
    configure("llvmpipe", "osmesa")          # before anything imports OpenGL
    engine = MesaEngine(64, 64)              # current on return
    engine.gl.glClear(engine.gl.GL_COLOR_BUFFER_BIT)
    engine.close()

One process hosts one (driver, platform): PyOpenGL picks its platform (OSMesa or EGL) when
OpenGL.platform is first imported, its error checking is frozen when OpenGL._configflags is first
imported, and Mesa reads GALLIUM_DRIVER once, when it creates its screen. `configure` sets all
three up front and refuses to change them later.

A context has by default an RGBA8 colour buffer, a 24-bit depth buffer and an 8-bit stencil
buffer, no accumulation buffer and no multisampling. A scene may ask for another configuration
(MesaEngine's alpha_bits, depth_bits, stencil_bits, accum_bits: what OSMesaCreateContextExt takes;
no alpha only on EGL, whose XRGB8888 configs draw right where OSMesa's RGB formats do not).
Without depth and stencil buffers llvmpipe switches to its "linear" rasterizer, which interpolates
differently (see shared/MESA_RULES.md), so scenes keep one of the two. EGL configs have no
accumulation buffer.

PyOpenGL runs with OpenGL.ERROR_CHECKING = False, so a GL error never raises: it stays pending in
the driver until the trace's own glGetError call reads it, exactly as in C.
"""
from __future__ import annotations

import ctypes
import os
import re
import sys
from pathlib import Path

# Debian (bookworm) packages the reference needs at run time:
#   libosmesa6      OSMesa (removed from Mesa in 25.1: the EGL path is the way forward)
#   libegl1         libglvnd's EGL loader;  libegl-mesa0: Mesa's EGL vendor (surfaceless platform)
#   libgl1-mesa-dri the Gallium software drivers llvmpipe and softpipe (swrast_dri.so)
#   libopengl0      libglvnd's libOpenGL.so.0, the GL entry points PyOpenGL uses with EGL
#   libgl1          libGL.so.1, which freeglut links against
#   libglu1-mesa    libGLU (gluPerspective, gluLookAt, quadrics, tessellators)
#   libglut3.12     freeglut, for glutSolid*/glutWire* geometry on the reference side
DEBIAN_PACKAGES = (
    "libosmesa6",
    "libegl1",
    "libegl-mesa0",
    "libgl1-mesa-dri",
    "libopengl0",
    "libgl1",
    "libglu1-mesa",
    "libglut3.12",
)

DRIVERS = ("llvmpipe", "softpipe")
PLATFORMS = ("osmesa", "egl")

DEPTH_BITS = 24
STENCIL_BITS = 8
ALPHA_BITS = 8
ACCUM_BITS = 0

# GL enums used here (PyOpenGL's constants are not importable before configure()).
_GL_UNSIGNED_BYTE = 0x1401
_GL_FRONT = 0x0404
_GL_RENDERER = 0x1F01
_GL_VERSION = 0x1F02
_GL_STENCIL_BITS = 0x0D57
_GL_DEPTH_BITS = 0x0D56
_GL_SAMPLE_BUFFERS = 0x80A8
_GL_ALPHA_BITS = 0x0D55
_GL_ACCUM_RED_BITS = 0x0D58

# EGL enums.
_EGL_PLATFORM_SURFACELESS_MESA = 0x31DD
_EGL_CONTEXT_OPENGL_PROFILE_MASK = 0x30FD
_EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT = 0x2

_MESA_EGL_VENDOR = Path("/usr/share/glvnd/egl_vendor.d/50_mesa.json")


class ReferenceSetupError(RuntimeError):
    """The reference context cannot be set up as conformance needs it."""


_configured: tuple[str, str] | None = None


def configured() -> tuple[str, str] | None:
    """The (driver, platform) this process was configured for, or None."""
    return _configured


def configure(driver: str = "llvmpipe", platform: str = "osmesa") -> None:
    """Choose the Gallium driver and PyOpenGL platform for this process, then import OpenGL.

    Must run before anything else imports OpenGL (OpenGL.GL, OpenGL.GLU, ...). Calling it again
    with the same arguments does nothing; with different ones it raises ReferenceSetupError.
    """
    global _configured
    if driver not in DRIVERS:
        raise ValueError(f"unknown Mesa driver {driver!r}; choose from {', '.join(DRIVERS)}")
    if platform not in PLATFORMS:
        raise ValueError(f"unknown platform {platform!r}; choose from {', '.join(PLATFORMS)}")
    wanted = (driver, platform)
    if _configured is not None:
        if _configured != wanted:
            raise ReferenceSetupError(
                f"this process already hosts Mesa {_configured[0]} via {_configured[1]}; it cannot "
                f"switch to {driver} via {platform} (one driver and platform per process: use "
                f"another worker process)")
        return

    if "OpenGL._configflags" in sys.modules or "OpenGL.platform" in sys.modules:
        _check_early_import(driver, platform)
    else:
        os.environ["PYOPENGL_PLATFORM"] = platform
        os.environ["GALLIUM_DRIVER"] = driver
        # Never a hardware driver, even where a render node exists.
        os.environ["LIBGL_ALWAYS_SOFTWARE"] = "1"
        if platform == "egl" and _MESA_EGL_VENDOR.exists():
            # libglvnd would otherwise offer the display to any vendor installed (e.g. NVIDIA's).
            os.environ.setdefault("__EGL_VENDOR_LIBRARY_FILENAMES", str(_MESA_EGL_VENDOR))
        import OpenGL
        OpenGL.ERROR_CHECKING = False

    if platform == "egl":
        _patch_egl_error_module()
    else:
        _patch_osmesa_context_pointer()
    import OpenGL.GL  # noqa: F401  (loads the driver library and freezes the configuration)
    _patch_glu_quadric_callback()
    _configured = wanted


def _check_early_import(driver: str, platform: str) -> None:
    """OpenGL was imported before configure(): accept it only if it is already set up our way."""
    from OpenGL import _configflags
    problems = []
    if _configflags.ERROR_CHECKING:
        problems.append("OpenGL.ERROR_CHECKING was True at import (errors would raise instead of "
                        "reaching the trace's glGetError calls)")
    current = os.environ.get("PYOPENGL_PLATFORM", "")
    if "OpenGL.platform" in sys.modules:
        from OpenGL import platform as gl_platform
        current = type(gl_platform.PLATFORM).__name__.lower().replace("platform", "")
    if current != platform:
        problems.append(f"its platform is {current or 'the default'!r}, not {platform!r}")
    if os.environ.get("GALLIUM_DRIVER") != driver:
        problems.append(f"GALLIUM_DRIVER is {os.environ.get('GALLIUM_DRIVER')!r}, not {driver!r}")
    if problems:
        raise ReferenceSetupError(
            "OpenGL was imported before reference.mesa.configure() and cannot be reconfigured: "
            + "; ".join(problems)
            + ". Call configure() first, before anything imports OpenGL.")


def _patch_osmesa_context_pointer() -> None:
    """Make OSMesa context pointers compare by address (PyOpenGL 3.1.10 bug).

    OSMesaGetCurrentContext returns a new pointer object on each call. PyOpenGL keys the select and
    feedback buffers it keeps per context by that object; the objects hash by address but compare
    by identity, so the lookup in glRenderMode(GL_RENDER) never finds the buffer and falls into a
    code path that raises AttributeError (ctypes.voidp).
    """
    from OpenGL.raw.osmesa import _types

    cls = _types.OSMesaContext
    if getattr(cls, "_compares_by_address", False):
        return

    def address(pointer) -> int:
        return ctypes.cast(pointer, ctypes.c_void_p).value or 0

    def __eq__(self, other):
        if isinstance(other, ctypes._Pointer):
            return address(self) == address(other)
        return NotImplemented

    def __ne__(self, other):
        result = __eq__(self, other)
        return result if result is NotImplemented else not result

    def __hash__(self):
        return address(self)

    cls.__eq__, cls.__ne__, cls.__hash__ = __eq__, __ne__, __hash__
    cls._compares_by_address = True


def _patch_egl_error_module() -> None:
    """PyOpenGL 3.1.10's OpenGL.raw.EGL._errors defines no `_error_checker` when ERROR_CHECKING is
    off (its else branch assigns the wrong name), so `import OpenGL.EGL` fails. Supply it."""
    from OpenGL.raw.EGL import _errors
    if not hasattr(_errors, "_error_checker"):
        _errors._error_checker = None


def _patch_glu_quadric_callback() -> None:
    """PyOpenGL 3.1.10's gluQuadricCallback registers nothing: it calls addCallback on the
    pointer gluNewQuadric returns (AttributeError), and the structure's own addCallback hands
    libGLU the structure by value (ctypes: "ffi_prep_cif failed"). Register through libGLU's
    entry point instead, keeping each ctypes callback alive while its quadric may call it."""
    from OpenGL import GLU
    from OpenGL.GLU import quadrics
    from OpenGL.raw import GLU as raw
    if getattr(GLU.gluQuadricCallback, "registers_through_libglu", False):
        return
    kept = {}

    def gluQuadricCallback(quadric, which=raw.GLU_ERROR, function=None):
        function_type = quadrics.GLUQuadric.CALLBACK_TYPES.get(which)
        if function_type is None:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        c_function = function_type() if function is None else function_type(function)
        kept[ctypes.cast(quadric, ctypes.c_void_p).value] = c_function
        raw.gluQuadricCallback(quadric, which, ctypes.cast(c_function, raw._GLUfuncptr))
        return c_function

    gluQuadricCallback.registers_through_libglu = True
    GLU.gluQuadricCallback = quadrics.gluQuadricCallback = gluQuadricCallback


def _enable_glut_geometry(glut_module) -> bool:
    """Let freeglut's geometry calls (glutSolidSphere, glutWireTeapot, ...) run without glutInit.

    freeglut refuses every call, geometry included, until glutInit has run, and then exits the
    process; glutInit needs an X display, which a headless reference does not have. The geometry
    itself needs no window: it draws with client vertex arrays into the current context. So set
    freeglut's "initialised" flag directly, after checking that its state structure looks as
    freeglut 3.x lays it out (Position {-1,-1,false}, Size {300,300,true}, DisplayMode, Initialised).
    Returns whether the flag is set.
    """
    from OpenGL import platform as gl_platform
    library = getattr(gl_platform.PLATFORM, "GLUT", None)
    if library is None or glut_module is None:
        return False
    return mark_freeglut_initialised(library)


def mark_freeglut_initialised(library: ctypes.CDLL) -> bool:
    """Set freeglut's "initialised" flag in the loaded libglut `library` (see
    _enable_glut_geometry); returns whether its state structure had freeglut 3.x's layout."""
    try:
        words = (ctypes.c_int32 * 8).in_dll(library, "fgState")
    except (ValueError, AttributeError):
        return False
    raw = (ctypes.c_uint8 * 32).from_address(ctypes.addressof(words))
    if list(words[:2]) != [-1, -1] or list(words[3:5]) != [300, 300] or raw[28] not in (0, 1):
        return False
    raw[28] = 1
    return True


# GLUT fonts are pointers into freeglut, meaningless in a trace. A trace names a font by its
# constant's name ("GLUT_BITMAP_8_BY_13") or by the small integer GLUT uses for it on Windows.
_GLUT_FONT_IDS = {
    0: "GLUT_STROKE_ROMAN", 1: "GLUT_STROKE_MONO_ROMAN", 2: "GLUT_BITMAP_9_BY_15",
    3: "GLUT_BITMAP_8_BY_13", 4: "GLUT_BITMAP_TIMES_ROMAN_10", 5: "GLUT_BITMAP_TIMES_ROMAN_24",
    6: "GLUT_BITMAP_HELVETICA_10", 7: "GLUT_BITMAP_HELVETICA_12", 8: "GLUT_BITMAP_HELVETICA_18",
}
_GLUT_FONT_CALLS = ("glutBitmap", "glutStroke")
# PyOpenGL declares these strings POINTER(c_ubyte), which a trace cannot hold: it spells them as
# bytes, handed to freeglut as a NUL-terminated c_ubyte array.
_GLUT_MEASURED_STRING_CALLS = ("glutBitmapLength", "glutStrokeLength", "glutStrokeLengthf")
_GLUT_DRAWING_CALLS = ("glutSolid", "glutWire") + _GLUT_FONT_CALLS


# freeglut calls that PyOpenGL 3.1 does not wrap, bound from the library itself:
# (result type, argument types).
_FREEGLUT_ONLY = {
    **{f"glut{style}{part}": (None, [ctypes.c_double])
       for style in ("Solid", "Wire") for part in ("Teacup", "Teaspoon")},
    "glutStrokeWidthf": (ctypes.c_float, [ctypes.c_void_p, ctypes.c_int]),
    "glutStrokeLengthf": (ctypes.c_float, [ctypes.c_void_p, ctypes.POINTER(ctypes.c_ubyte)]),
}


def _freeglut_call(name: str):
    from OpenGL import platform as gl_platform
    library = getattr(gl_platform.PLATFORM, "GLUT", None)
    if name not in _FREEGLUT_ONLY or library is None or not hasattr(library, name):
        raise AttributeError(name)
    function = getattr(library, name)
    function.restype, function.argtypes = _FREEGLUT_ONLY[name]
    return function


class HeadlessGlut:
    """PyOpenGL's GLUT limited to what draws into the current context without a window.

    Constants pass through. glutSolid*/glutWire* and the font calls go to freeglut (font arguments
    given by name or Windows-style number are translated to freeglut's pointers). Every other
    call (glutInit, windows, callbacks, glutSwapBuffers, ...) raises NotImplementedError instead of
    letting freeglut end the process for want of a display.
    """

    def __init__(self, glut_module):
        self._glut = glut_module

    def _font(self, font):
        if isinstance(font, bool):
            return font
        if isinstance(font, int) and int(font) in _GLUT_FONT_IDS:
            return getattr(self._glut, _GLUT_FONT_IDS[int(font)])
        if isinstance(font, str) and font.startswith("GLUT_") and hasattr(self._glut, font):
            return getattr(self._glut, font)
        return font

    @staticmethod
    def _measured_string(string):
        if not isinstance(string, bytes):
            return string
        return (ctypes.c_ubyte * (len(string) + 1)).from_buffer_copy(string + b"\0")

    def __getattr__(self, name: str):
        value = getattr(self._glut, name, None)
        if value is None:
            value = _freeglut_call(name)
        if not name.startswith("glut") or not callable(value):
            return value
        if not name.startswith(_GLUT_DRAWING_CALLS):
            def refused(*args, **kwargs):
                raise NotImplementedError(
                    f"{name} needs a window or display; the headless reference draws only GLUT "
                    f"geometry and fonts")
            refused.__name__ = name
            return refused
        if name.startswith(_GLUT_FONT_CALLS):
            def with_font(font, *args):
                if name in _GLUT_MEASURED_STRING_CALLS:
                    args = tuple(self._measured_string(arg) for arg in args)
                return value(self._font(font), *args)
            with_font.__name__ = name
            return with_font
        return value


def _mesa_version(version: str) -> str:
    match = re.search(r"Mesa (\d+\.\d+(?:\.\d+)?)", version)
    return match.group(1) if match else ""


class _EGLDisplay:
    """The process's one surfaceless EGL display, initialised on first use and kept."""

    _display = None

    @classmethod
    def get(cls):
        if cls._display is None:
            from OpenGL import EGL
            from OpenGL.EGL.EXT.platform_base import eglGetPlatformDisplayEXT
            display = eglGetPlatformDisplayEXT(_EGL_PLATFORM_SURFACELESS_MESA, None, None)
            if not display:
                raise ReferenceSetupError(
                    "eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA) gave no display: is "
                    "Mesa's EGL (libegl-mesa0) installed?")
            major, minor = EGL.EGLint(), EGL.EGLint()
            if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
                raise ReferenceSetupError(
                    f"eglInitialize failed on the surfaceless display (EGL error "
                    f"0x{EGL.eglGetError():04x})")
            cls._display = display
        return cls._display


class MesaEngine:
    """A Mesa context of a fixed size, current after construction.

    Attributes: name ("llvmpipe", "softpipe-egl", ...), width, height, driver, platform, and the
    PyOpenGL modules gl (OpenGL.GL), glu (OpenGL.GLU) and glut (OpenGL.GLUT seen through
    HeadlessGlut, or None where freeglut is missing).
    """

    def __init__(self, width: int, height: int, driver: str = "llvmpipe", platform: str = "osmesa",
                 alpha_bits: int = ALPHA_BITS, depth_bits: int = DEPTH_BITS,
                 stencil_bits: int = STENCIL_BITS, accum_bits: int = ACCUM_BITS):
        configure(driver, platform)
        if not (isinstance(width, int) and isinstance(height, int) and width > 0 and height > 0):
            raise ValueError(f"framebuffer size must be positive integers, not {width}x{height}")
        from OpenGL import GL, GLU
        try:
            from OpenGL import GLUT
        except Exception:   # PyOpenGL without a usable freeglut
            GLUT = None
        if GLUT is not None:
            # Without glutInit freeglut would exit the process on the first geometry call.
            GLUT = HeadlessGlut(GLUT) if _enable_glut_geometry(GLUT) else None
        self.gl, self.glu, self.glut = GL, GLU, GLUT
        self.driver, self.platform = driver, platform
        self.name = driver if platform == "osmesa" else f"{driver}-{platform}"
        self.width, self.height = width, height
        self.bits = {"alpha": alpha_bits, "depth": depth_bits, "stencil": stencil_bits,
                     "accum": accum_bits}
        self._closed = False
        self._info = None
        if platform == "osmesa":
            self._open_osmesa()
        else:
            self._open_egl()
        try:
            self._verify()
        except BaseException:
            self.close()
            raise

    # -- OSMesa ----------------------------------------------------------------------------------

    def _open_osmesa(self):
        import numpy as np
        from OpenGL import osmesa
        bits = self.bits
        if not bits["alpha"]:
            # Measured on Mesa 22.3: with OSMESA_RGB or OSMESA_BGR llvmpipe draws a flat quad in
            # stripes with red and blue swapped (clears come out right). EGL has XRGB8888.
            raise ReferenceSetupError("OSMesa's RGB formats draw wrong; a context without alpha "
                                      "is made on EGL (conformance.pool.mesa_engine_for)")
        format_, channels = osmesa.OSMESA_RGBA, 4
        self._context = osmesa.OSMesaCreateContextExt(format_, bits["depth"], bits["stencil"],
                                                      bits["accum"], None)
        if not self._context:
            raise ReferenceSetupError(
                f"OSMesaCreateContextExt({'RGBA' if bits['alpha'] else 'RGB'}, depth {bits['depth']}, "
                f"stencil {bits['stencil']}, accum {bits['accum']}) failed for "
                f"GALLIUM_DRIVER={self.driver}")
        # OSMesa renders into memory we own; it must live as long as the context.
        self._buffer = np.zeros((self.height, self.width, channels), dtype=np.uint8)
        self.make_current()

    # -- EGL -------------------------------------------------------------------------------------

    def _open_egl(self):
        from OpenGL import EGL
        if self.bits["accum"]:
            raise ReferenceSetupError("EGL configs have no accumulation buffer; use OSMesa")
        display = _EGLDisplay.get()
        attributes = [
            EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
            EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
            EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
            EGL.EGL_ALPHA_SIZE, self.bits["alpha"],
            EGL.EGL_DEPTH_SIZE, self.bits["depth"], EGL.EGL_STENCIL_SIZE, self.bits["stencil"],
            EGL.EGL_SAMPLE_BUFFERS, 0,
            EGL.EGL_NONE,
        ]
        configs = (EGL.EGLConfig * 32)()
        count = EGL.EGLint()
        if not EGL.eglChooseConfig(display, (EGL.EGLint * len(attributes))(*attributes),
                                   configs, len(configs), ctypes.pointer(count)):
            raise ReferenceSetupError(f"eglChooseConfig failed (EGL error 0x{EGL.eglGetError():04x})")
        config = self._pick_egl_config(display, configs[: count.value], self.bits)
        if config is None:
            raise ReferenceSetupError(
                f"no EGL config with RGB8, {self.bits}, pbuffer and desktop OpenGL support "
                f"on the surfaceless display")
        if not EGL.eglBindAPI(EGL.EGL_OPENGL_API):
            raise ReferenceSetupError("eglBindAPI(EGL_OPENGL_API) failed: Mesa's EGL has no desktop GL")
        size = (EGL.EGLint * 5)(EGL.EGL_WIDTH, self.width, EGL.EGL_HEIGHT, self.height, EGL.EGL_NONE)
        self._display = display
        self._surface = EGL.eglCreatePbufferSurface(display, config, size)
        if not self._surface:
            raise ReferenceSetupError(
                f"eglCreatePbufferSurface {self.width}x{self.height} failed "
                f"(EGL error 0x{EGL.eglGetError():04x})")
        context_attributes = (EGL.EGLint * 3)(
            _EGL_CONTEXT_OPENGL_PROFILE_MASK, _EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
            EGL.EGL_NONE)
        self._context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, context_attributes)
        if not self._context:
            error = EGL.eglGetError()
            EGL.eglDestroySurface(display, self._surface)
            self._surface = None
            raise ReferenceSetupError(
                f"eglCreateContext (compatibility profile) failed (EGL error 0x{error:04x})")
        self.make_current()
        # Mesa starts an EGL pbuffer context drawing to GL_BACK, an OSMesa one to GL_FRONT; both
        # name the same single buffer. Start from OSMesa's state so queries agree across platforms.
        self.gl.glDrawBuffer(_GL_FRONT)

    @staticmethod
    def _pick_egl_config(display, configs, bits):
        from OpenGL import EGL
        wanted = {EGL.EGL_RED_SIZE: 8, EGL.EGL_GREEN_SIZE: 8, EGL.EGL_BLUE_SIZE: 8,
                  EGL.EGL_ALPHA_SIZE: bits["alpha"], EGL.EGL_DEPTH_SIZE: bits["depth"],
                  EGL.EGL_STENCIL_SIZE: bits["stencil"], EGL.EGL_SAMPLES: 0}
        value = EGL.EGLint()
        for config in configs:
            if all(EGL.eglGetConfigAttrib(display, config, key, ctypes.pointer(value))
                   and value.value == expected for key, expected in wanted.items()):
                return config
        return None

    # -- common ----------------------------------------------------------------------------------

    def _verify(self):
        gl = self.gl
        renderer = gl.glGetString(_GL_RENDERER).decode("ascii", "replace")
        version = gl.glGetString(_GL_VERSION).decode("ascii", "replace")
        if self.driver not in renderer.lower():
            raise ReferenceSetupError(
                f"asked Mesa for {self.driver} via {self.platform} but GL_RENDERER is "
                f"{renderer!r}; GALLIUM_DRIVER={os.environ.get('GALLIUM_DRIVER')!r}")
        got = {name: int(gl.glGetIntegerv(pname)) for name, pname in (
            ("alpha", _GL_ALPHA_BITS), ("depth", _GL_DEPTH_BITS), ("stencil", _GL_STENCIL_BITS),
            ("accum", _GL_ACCUM_RED_BITS))}
        sample_buffers = int(gl.glGetIntegerv(_GL_SAMPLE_BUFFERS))
        if got != self.bits or sample_buffers:
            raise ReferenceSetupError(
                f"{self.name} context has {got} bits and {sample_buffers} sample buffers; the "
                f"reference asked for {self.bits} and none")
        # Start the trace with no error pending.
        for _ in range(8):
            if not gl.glGetError():
                break
        self._info = {"renderer": renderer, "version": version, "mesa": _mesa_version(version),
                      "platform": self.platform}

    def info(self) -> dict:
        return dict(self._info)

    def replay_gl(self, calls):
        """The GL namespace a trace's `calls` replay into: PyOpenGL's, with glShadeModel(
        GL_PHONG_WIN) emulated by a GLSL program (reference/phong.py) when the trace asks for it."""
        from . import phong
        return phong.PhongGL(self.gl) if phong.asks_for_phong(calls) else self.gl

    def make_current(self) -> None:
        if self._closed:
            raise ReferenceSetupError(f"{self.name} context is closed")
        if self.platform == "osmesa":
            from OpenGL import osmesa
            pointer = self._buffer.ctypes.data_as(ctypes.c_void_p)
            if not osmesa.OSMesaMakeCurrent(self._context, pointer, _GL_UNSIGNED_BYTE,
                                            self.width, self.height):
                raise ReferenceSetupError(
                    f"OSMesaMakeCurrent {self.width}x{self.height} failed")
        else:
            from OpenGL import EGL
            if not EGL.eglMakeCurrent(self._display, self._surface, self._surface, self._context):
                raise ReferenceSetupError(
                    f"eglMakeCurrent failed (EGL error 0x{EGL.eglGetError():04x})")

    def color_buffer(self):
        """A copy of the colour buffer, (H, W, 4) uint8 with row 0 at the bottom (OSMesa renders
        into memory this engine owns; reading it leaves the context's pixel-pack state alone)."""
        if self.platform != "osmesa":
            raise ReferenceSetupError("color_buffer reads OSMesa's buffer; use glReadPixels on EGL")
        return self._buffer.copy()

    def resize(self, width: int, height: int) -> None:
        """Give the OSMesa context a new colour buffer of `width` x `height` (a window resized)."""
        import numpy as np
        if self.platform != "osmesa":
            raise ReferenceSetupError("only OSMesa contexts resize")
        self._buffer = np.zeros((height, width, self._buffer.shape[2]), dtype=np.uint8)
        self.width, self.height = width, height
        self.make_current()

    def close(self) -> None:
        """Destroy the context (and surface); the engine is unusable afterwards. Idempotent."""
        if self._closed:
            return
        self._closed = True
        from OpenGL import contextdata
        from OpenGL import platform as gl_platform
        if self.platform == "osmesa":
            from OpenGL import osmesa
            if not getattr(self, "_context", None):
                return
            key = self._context
            self._forget_pyopengl_storage(contextdata, key)
            if gl_platform.GetCurrentContext() == self._context:
                osmesa.OSMesaMakeCurrent(None, None, _GL_UNSIGNED_BYTE, 0, 0)
            osmesa.OSMesaDestroyContext(self._context)
            self._context = None
        else:
            from OpenGL import EGL
            context = getattr(self, "_context", None)
            if context:
                self._forget_pyopengl_storage(contextdata, ctypes.cast(context, ctypes.c_void_p).value)
                EGL.eglMakeCurrent(self._display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE,
                                   EGL.EGL_NO_CONTEXT)
                EGL.eglDestroyContext(self._display, context)
            if getattr(self, "_surface", None):
                EGL.eglDestroySurface(self._display, self._surface)
            self._context = self._surface = None

    @staticmethod
    def _forget_pyopengl_storage(contextdata, key) -> None:
        # PyOpenGL keeps arrays handed to GL (select/feedback buffers, client vertex arrays) per
        # context; drop them so a later context at the same address does not inherit them.
        for storage in contextdata.STORAGES:
            storage.pop(key, None)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"MesaEngine({self.width}x{self.height}, {self.name})"
