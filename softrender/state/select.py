"""Render mode, the name stack, and the selection and feedback buffers (OpenGL 1.x section 5.2-5.3).

The name stack is kept twice, because two users read it:
- `names`: GL's own stack, as Mesa keeps it: glLoadName, glPushName and glPopName change it only
  in GL_SELECT mode (Mesa returns at once otherwise), glInitNames in every mode, and leaving
  GL_SELECT empties it. Hit records and GL_NAME_STACK_DEPTH read it.
- `drawn_names`: the stack as the program's name calls build it in every render mode (the same
  operations, never an error). A picking step that looks at what GL_RENDER drew (a raycast
  against the last frame) tags each primitive with it: in GL_SELECT mode the two are equal.
Both are tuples of ints, bottom of the stack first; a change makes a new tuple, so `is` tells
whether the stack changed since a primitive was tagged.
"""
import numpy as np

from .. import constants as C

MAX_NAME_STACK_DEPTH = 64          # Mesa's MAX_NAME_STACK_DEPTH (main/config.h)
# glFeedbackBuffer's types -> (window z, clip w, colour, texture coordinates) in each vertex
FEEDBACK_TYPES = {C.GL_2D: (False, False, False, False), C.GL_3D: (True, False, False, False),
                  C.GL_3D_COLOR: (True, False, True, False),
                  C.GL_3D_COLOR_TEXTURE: (True, False, True, True),
                  C.GL_4D_COLOR_TEXTURE: (True, True, True, True)}


def _stack_op(names: tuple, op: str, name: int = 0) -> tuple:
    """The name stack after glPushName / glPopName / glLoadName(name), as Mesa changes it: a push
    onto a full stack and a pop or load on an empty one leave it as it was (their errors are the
    caller's); a load on a full stack replaces the top."""
    if op == "push":
        return names + (name,) if len(names) < MAX_NAME_STACK_DEPTH else names
    if op == "pop":
        return names[:-1]
    return names[:-1] + (name,) if names else names



def _length(buffer) -> int:
    """Room in a client buffer: none before glSelectBuffer/glFeedbackBuffer took one (Mesa enters
    the mode anyway, with GL_INVALID_OPERATION, and writes nothing)."""
    return 0 if buffer is None else len(buffer)

class SelectState:
    def __init__(self):
        self.render_mode = C.GL_RENDER
        self.names: tuple = ()
        self.drawn_names: tuple = ()
        # glSelectBuffer: the uint32 array handed back to the program, its size, the words written
        # so far (beyond the size while overflowing, as Mesa counts them) and the hits
        self.select_buffer = None
        self.selection_size = 0
        self.select_count = 0
        self.hits = 0
        # the hit being gathered since the last record: any primitive drawn, its depth range
        self.hit = False
        self.hit_min_z, self.hit_max_z = 1.0, 0.0
        # glFeedbackBuffer: the float32 array, its size and type, the values written so far
        self.feedback_buffer = None
        self.feedback_size = 0
        self.feedback_type = C.GL_2D
        self.feedback_count = 0
        # Mesa's feedback stage marks the next line GL_LINE_RESET_TOKEN after a stipple reset
        # that no line followed yet (pipeline/feedback.py); it keeps that from draw to draw
        self.line_reset_pending = False
        # what PyOpenGL keeps per context for glRenderMode's results: render mode -> (the array
        # its glSelectBuffer / glFeedbackBuffer last handed to GL, the feedback type given)
        self.client_buffers = {}

    @property
    def name_stack_depth(self) -> int:
        return len(self.names)

    def change_names(self, op: str, name: int = 0):
        """Apply a name call (`op`: "push", "pop", "load") to both stacks; GL's own only in
        GL_SELECT mode (the caller checked Mesa's errors and wrote the pending hit)."""
        self.drawn_names = _stack_op(self.drawn_names, op, name)
        if self.render_mode == C.GL_SELECT:
            self.names = _stack_op(self.names, op, name)

    def init_names(self):
        """glInitNames: both stacks empty, and the pending hit dropped (after it was written)."""
        self.names = self.drawn_names = ()
        self.reset_hit()

    def reset_hit(self, max_z: float = 0.0):
        """No hit pending; Mesa starts the maximum at 0 (glSelectBuffer, glInitNames) or at -1
        (after writing a record)."""
        self.hit = False
        self.hit_min_z, self.hit_max_z = 1.0, max_z

    def record_depth(self, z_min: float, z_max: float):
        """A primitive (or raster position) reached selection with window depths in
        [z_min, z_max]: Mesa's _mesa_update_hitflag, in float32 as Mesa keeps HitMinZ/HitMaxZ."""
        self.hit = True
        self.hit_min_z = min(self.hit_min_z, float(np.float32(z_min)))
        self.hit_max_z = max(self.hit_max_z, float(np.float32(z_max)))

    # -- the selection buffer ------------------------------------------------------------------------
    def set_select_buffer(self, buffer: np.ndarray, size: int):
        self.select_buffer, self.selection_size = buffer, size
        self.select_count = 0
        self.reset_hit()

    def _write_words(self, words):
        """Mesa's write_record: words past the buffer's size are counted, not stored."""
        room = min(self.selection_size, _length(self.select_buffer)) - self.select_count
        if room > 0:
            stored = words[:room]
            self.select_buffer[self.select_count:self.select_count + len(stored)] = stored
        self.select_count += len(words)

    def write_hit(self):
        """The pending hit as a record: the stack depth, the minimum and maximum depth scaled to
        32 bits, the names (Mesa's write_hit_record)."""
        self._write_words([len(self.names), depth_word(self.hit_min_z), depth_word(self.hit_max_z),
                           *self.names])
        self.hits += 1
        self.reset_hit(-1.0)

    def write_pending_hit(self):
        if self.hit:
            self.write_hit()

    def leave_select(self) -> int:
        """glRenderMode leaving GL_SELECT: the pending hit written, then the number of hits, or
        -1 when the records did not fit; the counts and the name stack start again."""
        self.write_pending_hit()
        result = -1 if self.select_count > self.selection_size else self.hits
        self.select_count = self.hits = 0
        self.names = ()
        return result

    # -- the feedback buffer -------------------------------------------------------------------------
    def set_feedback_buffer(self, buffer: np.ndarray, size: int, type_: int):
        self.feedback_buffer, self.feedback_size, self.feedback_type = buffer, size, type_
        self.feedback_count = 0

    def feedback(self, values):
        """Append values (tokens and vertex data) to the feedback buffer; those past its size are
        counted, not stored (Mesa's _mesa_feedback_token)."""
        values = np.asarray(values, dtype=np.float32).reshape(-1)
        room = min(self.feedback_size, _length(self.feedback_buffer)) - self.feedback_count
        if room > 0:
            stored = values[:room]
            self.feedback_buffer[self.feedback_count:self.feedback_count + len(stored)] = stored
        self.feedback_count += len(values)

    def leave_feedback(self) -> int:
        """glRenderMode leaving GL_FEEDBACK: the number of values written, or -1 on overflow."""
        result = -1 if self.feedback_count > self.feedback_size else self.feedback_count
        self.feedback_count = 0
        return result


# Mesa scales a hit depth z in [0, 1] by (GLfloat)0xffffffff, which is 2^32 in float32, and
# converts the float32 product to GLuint the way x86-64 code does (through a 64-bit integer,
# keeping the low 32 bits): z = 1.0 wraps to 0.
_DEPTH_SCALE = np.float32(4294967295.0)


def depth_word(z: float) -> int:
    product = float(_DEPTH_SCALE * np.float32(z))
    if product != product:           # NaN converts to 0x8000000000000000: low bits 0
        return 0
    return int(product) & 0xFFFFFFFF
