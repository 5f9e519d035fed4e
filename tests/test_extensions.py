"""glGetString(GL_EXTENSIONS) lists only extensions softrender implements: each listed name must
have a check here that exercises it (a name without one fails the test)."""
import softrender
from softrender import GL


def _separate_specular_color():
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    assert GL.glGetIntegerv(GL.GL_LIGHT_MODEL_COLOR_CONTROL) == GL.GL_SEPARATE_SPECULAR_COLOR


CHECKS = {"GL_EXT_separate_specular_color": _separate_specular_color}


def test_listed_extensions_are_implemented():
    softrender.Context(4, 4).make_current()
    listed = GL.glGetString(GL.GL_EXTENSIONS).decode().split()
    assert "GL_WIN_phong_shading" not in listed     # never implemented (nor by Mesa)
    for name in listed:
        assert name in CHECKS, f"{name} is listed but nothing checks that it works"
        CHECKS[name]()
        assert GL.glGetError() == 0
