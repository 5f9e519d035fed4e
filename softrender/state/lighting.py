"""Lighting state: eight lights, the front and back materials, the light model and colour material.

Everything is float32, as Mesa keeps it (main/light.c). Initial values are OpenGL's:

- every light: ambient (0, 0, 0, 1), position (0, 0, 1, 0) (a directional light along +z in eye
  space), spot direction (0, 0, -1), spot exponent 0, cutoff 180 (no spot), attenuation 1, 0, 0;
  GL_LIGHT0's diffuse and specular are (1, 1, 1, 1), the other lights' (0, 0, 0, 1);
- both materials: ambient (0.2, 0.2, 0.2, 1), diffuse (0.8, 0.8, 0.8, 1), specular and emission
  (0, 0, 0, 1), shininess 0;
- light model: ambient (0.2, 0.2, 0.2, 1), infinite viewer, one-sided, GL_SINGLE_COLOR;
- glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE), GL_COLOR_MATERIAL disabled.

Positions and spot directions are stored in eye coordinates: glLight transforms them by the
modelview matrix current at the call (GL.py does that before calling `Light.set`).

Materials set between glBegin and glEnd are per-vertex attributes. They are queued in `pending`
with the index of the next vertex and turned into per-vertex arrays when the batch is drawn
(`take_pending`), so a batch without such calls costs nothing extra.
"""
from __future__ import annotations

import numpy as np

from .. import constants as C

N_LIGHTS = 8
MAX_SHININESS = 128.0       # Mesa's Const.MaxShininess
MAX_SPOT_EXPONENT = 128.0   # Mesa's Const.MaxSpotExponent

# Material attribute rows of `LightingState.material[face]`; faces are 0 front, 1 back.
AMBIENT, DIFFUSE, SPECULAR, EMISSION, SHININESS = range(5)
MATERIAL_ROWS = {C.GL_AMBIENT: (AMBIENT,), C.GL_DIFFUSE: (DIFFUSE,), C.GL_SPECULAR: (SPECULAR,),
                 C.GL_EMISSION: (EMISSION,), C.GL_SHININESS: (SHININESS,),
                 C.GL_AMBIENT_AND_DIFFUSE: (AMBIENT, DIFFUSE)}
FACES = {C.GL_FRONT: (0,), C.GL_BACK: (1,), C.GL_FRONT_AND_BACK: (0, 1)}
# glColorMaterial modes (GL_SHININESS cannot track the colour).
COLOR_MATERIAL_MODES = (C.GL_EMISSION, C.GL_AMBIENT, C.GL_DIFFUSE, C.GL_SPECULAR,
                        C.GL_AMBIENT_AND_DIFFUSE)

LIGHTING_MODELS = ("opengl", "course")

_F32 = np.float32


def _vec(*values) -> np.ndarray:
    return np.array(values, dtype=_F32)


class Light:
    """One light source's parameters (GL_LIGHTi), with OpenGL's defaults."""

    __slots__ = ("ambient", "diffuse", "specular", "position", "spot_direction", "spot_exponent",
                 "spot_cutoff", "cos_cutoff", "attenuation")

    def __init__(self, index: int):
        self.ambient = _vec(0, 0, 0, 1)
        white = 1.0 if index == 0 else 0.0
        self.diffuse = _vec(white, white, white, 1)
        self.specular = _vec(white, white, white, 1)
        self.position = _vec(0, 0, 1, 0)          # eye coordinates
        self.spot_direction = _vec(0, 0, -1)      # eye coordinates
        self.spot_exponent = _F32(0.0)
        self.spot_cutoff = _F32(180.0)
        self.cos_cutoff = _F32(0.0)
        self.attenuation = _vec(1, 0, 0)          # constant, linear, quadratic

    @property
    def positional(self) -> bool:
        return bool(self.position[3] != 0.0)

    @property
    def spot(self) -> bool:
        return bool(self.spot_cutoff != 180.0)

    @property
    def attenuated(self) -> bool:
        """Mesa skips distance attenuation unless the factors differ from (1, 0, 0)."""
        k = self.attenuation
        return bool(k[0] != 1.0 or k[1] != 0.0 or k[2] != 0.0)

    def copy(self) -> "Light":
        other = Light.__new__(Light)
        for name in Light.__slots__:
            value = getattr(self, name)
            setattr(other, name, value.copy() if isinstance(value, np.ndarray) else value)
        return other


class LightingState:
    """GL_LIGHTING_BIT state besides the enable flags (those live in State.enabled)."""

    def __init__(self, model: str = "opengl"):
        self.set_model(model)
        self.lights = [Light(i) for i in range(N_LIGHTS)]
        self.model_ambient = _vec(0.2, 0.2, 0.2, 1.0)
        self.local_viewer = 0
        self.two_side = 0
        self.color_control = C.GL_SINGLE_COLOR
        # material[face, row] with rows AMBIENT .. SHININESS (shininess in column 0).
        self.material = np.zeros((2, 5, 4), dtype=_F32)
        self.material[:, AMBIENT] = (0.2, 0.2, 0.2, 1.0)
        self.material[:, DIFFUSE] = (0.8, 0.8, 0.8, 1.0)
        self.material[:, SPECULAR] = (0.0, 0.0, 0.0, 1.0)
        self.material[:, EMISSION] = (0.0, 0.0, 0.0, 1.0)
        self.indexes = np.array([[0, 1, 1], [0, 1, 1]], dtype=_F32)   # GL_COLOR_INDEXES
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_mode = C.GL_AMBIENT_AND_DIFFUSE
        self.color_material_on = False
        # glMaterial calls made between glBegin and glEnd: (vertex index, face, row, values).
        self.pending: list[tuple[int, int, int, np.ndarray]] = []
        # Mesa's vertex-buffer current values (see "colour material" below)
        self.slots: dict[tuple[int, int], np.ndarray] = {}
        self.current_color = (1.0, 1.0, 1.0, 1.0)
        self._current_given = self.current_color    # the colour value last copied, as given
        self.stored = False

    def set_model(self, model: str) -> None:
        """"opengl" (OpenGL's equation, as Mesa computes it) or "course" (pipeline/lighting.py's
        course_colors)."""
        if model not in LIGHTING_MODELS:
            raise ValueError(f"lighting_model must be one of {LIGHTING_MODELS}, got {model!r}")
        self.model = model

    # -- colour material and when materials reach the state ----------------------------------------
    #
    # Mesa (22.3) keeps glMaterial and glColor values given outside glBegin/glEnd in its vertex
    # buffer's "current vertex" and copies them to the GL state only at certain points (vbo's
    # copy_to_current): when stored vertices are flushed, when a call needs the current values
    # (glGetMaterial, glEnable/glDisable(GL_COLOR_MATERIAL), glColorMaterial), and at a glBegin
    # that starts a new batch. Each copy writes every material kept there, and then, only if the
    # colour changed, copies the colour into the materials GL_COLOR_MATERIAL tracks. So a
    # material given before colour material is enabled can overwrite a tracked value later, and
    # a batch that ends on the colour it started with leaves a tracked value alone. The fixed-
    # function program uses the colour for tracked materials only when the batch has per-vertex
    # colours; otherwise it uses the stored material. This class reproduces those rules, because
    # they decide both glGetMaterial's answers and the colours of later draws.

    def tracked(self) -> list[tuple[int, int]]:
        """(face, row) pairs that follow the colour under GL_COLOR_MATERIAL."""
        return [(f, r) for f in FACES[self.color_material_face]
                for r in MATERIAL_ROWS[self.color_material_mode]]

    def _copy_current(self, color) -> None:
        for (face, row), values in self.slots.items():
            self.material[face, row, :len(values)] = values
        self._current_given = color
        color = tuple(float(v) for v in np.asarray(color, dtype=_F32))
        if color != self.current_color:
            self.current_color = color
            if self.color_material_on:
                for face, row in self.tracked():
                    self.material[face, row] = color

    def _dirty(self, color) -> bool:
        if self.slots:
            return True
        if color is self._current_given or color == self._current_given:   # the cheap common case
            return False
        return tuple(float(v) for v in np.asarray(color, dtype=_F32)) != self.current_color

    def flush_vertices(self, color) -> None:
        """FLUSH_VERTICES (every state-changing call): after stored vertices, copy and reset."""
        if self.stored:
            self._copy_current(color)
            self.slots.clear()
            self.stored = False

    def flush_current(self, color) -> None:
        """FLUSH_CURRENT: copy the current values now; Mesa then also marks stored vertices, so
        the next FLUSH_VERTICES copies once more (this is how a stale material comes back)."""
        if self._dirty(color):
            self._copy_current(color)
            self.stored = True

    def flush_for_draw(self, color) -> None:
        """A vertex-array draw flushes everything pending first."""
        if self.stored or self._dirty(color):
            self._copy_current(color)
            self.slots.clear()
            self.stored = False

    def begin(self, color, batch_empty: bool) -> None:
        """glBegin: current values given outside glBegin/glEnd are copied when a new batch starts."""
        if batch_empty and self._dirty(color):
            self._copy_current(color)
            self.slots.clear()
        self.stored = True

    def colors_vary(self, colors: np.ndarray) -> bool:
        """Whether a batch's colours are per-vertex (some differ from the current colour)."""
        return bool(np.any(np.asarray(colors, dtype=_F32) != np.asarray(self.current_color, dtype=_F32)))

    def set_color_material_enabled(self, on: bool, color) -> None:
        self.flush_current(color)
        self.color_material_on = bool(on)
        if on:
            for face, row in self.tracked():
                self.material[face, row] = self.current_color

    def set_color_material(self, face: int, mode: int, color) -> None:
        self.color_material_face, self.color_material_mode = int(face), int(mode)
        if self.color_material_on:
            self.flush_current(color)
            for f, row in self.tracked():
                self.material[f, row] = self.current_color

    # -- materials --------------------------------------------------------------------------------
    def set_material(self, face: int, pname: int, values: np.ndarray, vertex_index=None) -> None:
        """glMaterial: the value waits in the current vertex (see above); between glBegin and glEnd
        it is also a per-vertex attribute from `vertex_index` on. Attributes GL_COLOR_MATERIAL
        tracks are left alone, as Mesa does."""
        skip = set(self.tracked()) if self.color_material_on else set()
        for f in FACES[face]:
            for row in MATERIAL_ROWS[pname]:
                if (f, row) in skip:
                    continue
                if vertex_index is not None:
                    self.pending.append((vertex_index, f, row, values))
                self.slots[(f, row)] = values

    def take_pending(self, n_vertices: int):
        """The per-vertex materials of a batch of `n_vertices` given between glBegin and glEnd:
        {(face, row): (n, 4) float32 array} for the attributes that change inside the batch, or
        None. (The state gets the last values when the batch's current values are copied.)"""
        if not self.pending:
            return None
        changes, self.pending = self.pending, []
        arrays = {}
        for index, face, row, values in changes:
            if index < n_vertices:
                if (face, row) not in arrays:
                    arrays[(face, row)] = np.broadcast_to(self.material[face, row],
                                                          (n_vertices, 4)).copy()
                arrays[(face, row)][index:, :len(values)] = values
        return arrays or None

    # -- derived ----------------------------------------------------------------------------------
    def enabled_lights(self, enabled: set) -> list[tuple[int, Light]]:
        return [(i, self.lights[i]) for i in range(N_LIGHTS) if C.GL_LIGHT0 + i in enabled]
