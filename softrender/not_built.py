"""Stand-ins for the PyOpenGL calls softrender does not implement yet.

Every function PyOpenGL's OpenGL.GL and OpenGL.GLU export (softrender/pyopengl_names.py) exists in
softrender.GL and softrender.GLU: implemented, or as a stand-in that is false (as PyOpenGL's null
functions are: `if glGenBuffers:`) and raises NotBuiltError naming the call and its feature.
"""
import re

from .errors import NotBuiltError

# (pattern of the call's name, the feature it belongs to), first match wins
_FEATURES = (
    (r"gl(NewList|EndList|CallLists?|GenLists|DeleteLists|IsList|ListBase)$", "display lists"),
    (r"gl(Map[12]|MapGrid|EvalCoord|EvalMesh|EvalPoint|Getn?Map[dfi]v)", "evaluators"),
    (r"gl(FeedbackBuffer|SelectBuffer|RenderMode|InitNames|LoadName|PushName|PopName|PassThrough)$",
     "feedback and selection"),
    (r"gl\w*(ColorTable|ColorSubTable|Convolution|SeparableFilter|Histogram|Minmax)", "the imaging subset"),
    (r"gl\w*Compressed", "compressed textures"),
    (r"gl(TexImage[123]D|TexSubImage[123]D|GetTexImage|ReadPixels|DrawPixels)(b|d|f|i|s|ub|ui|us)$",
     "PyOpenGL's typed pixel helpers"),
    (r"gl(SampleCoverage)$", "multisampling"),
    (r"gl(Gen|Delete|Is|Bind|Get)?(Buffers?|BufferData|BufferSubData|MapBuffer|UnmapBuffer|"
     r"BufferParameteriv|BufferPointerv)$", "buffer objects"),
    (r"gl(Gen|Delete|Is|Begin|End)Quer(y|ies)$|glGetQuery(iv|Objectiv|Objectuiv)$", "occlusion queries"),
    (r"glu(NewQuadric|DeleteQuadric|Quadric\w+|Sphere|Cylinder|Disk|PartialDisk)$", "GLU quadrics"),
    (r"glu\w*(Nurbs|Curve|Surface|Trim|PwlCurve|SamplingMatrices)", "GLU NURBS"),
    (r"glu\w*(Tess|Polygon|Contour)", "the GLU tessellator"),
    (r"glu", "GLU"),
    (r"gl", "OpenGL 2.0 and later (beyond the fixed-function pipeline)"),
)


def feature_of(name: str) -> str:
    return next(feature for pattern, feature in _FEATURES if re.match(pattern, name))


class NotBuilt:
    """A PyOpenGL call softrender lacks: false, and calling it raises NotBuiltError."""

    # it raises in every mode, compiling a display list included: no compiling form to give it
    compiled = True

    def __init__(self, name: str):
        self.__name__ = name
        self.feature = feature_of(name)

    def __bool__(self):
        return False

    def __call__(self, *args, **kwargs):
        raise NotBuiltError(f"{self.__name__} is not implemented in softrender yet ({self.feature})")

    def __repr__(self):
        return f"<softrender: {self.__name__} not built ({self.feature})>"


def fill(namespace: dict, names) -> None:
    """A stand-in for each of `names` that `namespace` does not define."""
    for name in names:
        if name not in namespace:
            namespace[name] = NotBuilt(name)


def is_built(function) -> bool:
    return not isinstance(function, NotBuilt)
