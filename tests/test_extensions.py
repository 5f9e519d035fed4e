"""glGetString(GL_EXTENSIONS) lists only extensions softrender implements: each listed name must
have a check here that exercises it (a name without one fails the test)."""
import softrender
from softrender import GL


def _separate_specular_color():
    GL.glLightModeli(GL.GL_LIGHT_MODEL_COLOR_CONTROL, GL.GL_SEPARATE_SPECULAR_COLOR)
    assert GL.glGetIntegerv(GL.GL_LIGHT_MODEL_COLOR_CONTROL) == GL.GL_SEPARATE_SPECULAR_COLOR


def _texture_env(mode, *combine):
    def check():
        GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, mode)
        assert GL.glGetTexEnviv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE) == mode
        for value in combine:
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB, value)
            assert GL.glGetTexEnviv(GL.GL_TEXTURE_ENV, GL.GL_COMBINE_RGB) == value
    return check


def _multitexture():
    GL.glActiveTexture(GL.GL_TEXTURE1)
    GL.glMultiTexCoord2f(GL.GL_TEXTURE1, 0.25, 0.5)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_TEXTURE_COORDS)) == [0.25, 0.5, 0.0, 1.0]
    assert GL.glGetIntegerv(GL.GL_MAX_TEXTURE_UNITS) >= 2
    GL.glActiveTexture(GL.GL_TEXTURE0)


def _enable(cap):
    def check():
        GL.glEnable(cap)
        assert GL.glIsEnabled(cap)
        GL.glDisable(cap)
    return check


def _wrap(mode):
    def check():
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, mode)
        assert GL.glGetTexParameteriv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S) == mode
    return check


def _transpose_matrix():
    GL.glLoadTransposeMatrixf([1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1])
    assert list(GL.glGetFloatv(GL.GL_MODELVIEW_MATRIX)[3]) == [5, 6, 7, 1]
    GL.glLoadIdentity()


def _point_parameters():
    GL.glPointParameterf(GL.GL_POINT_SIZE_MIN, 2.0)
    assert GL.glGetFloatv(GL.GL_POINT_SIZE_MIN) == 2.0


def _window_pos():
    GL.glWindowPos2i(3, 2)
    assert list(GL.glGetFloatv(GL.GL_CURRENT_RASTER_POSITION))[:2] == [3.0, 2.0]


def _texture3d():
    GL.glTexImage3D(GL.GL_TEXTURE_3D, 0, GL.GL_RGBA, 2, 2, 2, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes(32))
    assert GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_3D, 0, GL.GL_TEXTURE_DEPTH) == 2


def _blend_color():
    GL.glBlendColor(0.5, 0.25, 0.0, 1.0)
    assert list(GL.glGetFloatv(GL.GL_BLEND_COLOR)) == [0.5, 0.25, 0.0, 1.0]


def _blend_equation(equation):
    def check():
        GL.glBlendEquation(equation)
        assert GL.glGetIntegerv(GL.GL_BLEND_EQUATION) == equation
        GL.glBlendEquation(GL.GL_FUNC_ADD)
    return check


def _blend_func_separate():
    GL.glBlendFuncSeparate(GL.GL_ONE, GL.GL_ZERO, GL.GL_ZERO, GL.GL_ONE)
    assert GL.glGetIntegerv(GL.GL_BLEND_DST_ALPHA) == GL.GL_ONE


def _stencil_wrap():
    GL.glStencilOp(GL.GL_INCR_WRAP, GL.GL_DECR_WRAP, GL.GL_KEEP)
    assert GL.glGetIntegerv(GL.GL_STENCIL_FAIL) == GL.GL_INCR_WRAP


def _secondary_color():
    GL.glSecondaryColor3f(0.5, 0.25, 1.0)
    # PyOpenGL's size table lacks this pname: it reads (and softrender gives) the first value
    assert GL.glGetFloatv(GL.GL_CURRENT_SECONDARY_COLOR) == 0.5


def _fog_coord():
    GL.glFogCoordf(0.5)
    assert GL.glGetFloatv(GL.GL_CURRENT_FOG_COORD) == 0.5


def _draw(call):
    """A triangle drawn with `call` covers the middle of the framebuffer."""
    def check():
        import numpy as np
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glVertexPointerf(np.array([[-1, -1, 0], [3, -1, 0], [-1, 3, 0]], np.float32))
        call()
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        assert GL.glReadPixels(2, 2, 1, 1, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE) == b"\xff" * 4
    return check


def _generate_mipmap():
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_GENERATE_MIPMAP, GL.GL_TRUE)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, bytes(64))
    assert GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 2, GL.GL_TEXTURE_WIDTH) == 1


def _phong_shading():
    """The mode is accepted and read back (tests/test_phong.py checks what it draws)."""
    GL.glShadeModel(GL.GL_PHONG_WIN)
    assert GL.glGetIntegerv(GL.GL_SHADE_MODEL) == GL.GL_PHONG_WIN
    GL.glShadeModel(GL.GL_SMOOTH)


CHECKS = {"GL_EXT_separate_specular_color": _separate_specular_color,
          "GL_ARB_multitexture": _multitexture,
          "GL_ARB_texture_env_combine": _texture_env(GL.GL_COMBINE, GL.GL_INTERPOLATE, GL.GL_SUBTRACT),
          "GL_EXT_texture_env_combine": _texture_env(GL.GL_COMBINE, GL.GL_INTERPOLATE),
          "GL_ARB_texture_env_add": _texture_env(GL.GL_ADD),
          "GL_EXT_texture_env_add": _texture_env(GL.GL_ADD),
          "GL_ARB_texture_env_dot3": _texture_env(GL.GL_COMBINE, GL.GL_DOT3_RGB, GL.GL_DOT3_RGBA),
          "GL_ARB_texture_cube_map": _enable(GL.GL_TEXTURE_CUBE_MAP),
          "GL_ARB_texture_border_clamp": _wrap(GL.GL_CLAMP_TO_BORDER),
          "GL_ARB_texture_mirrored_repeat": _wrap(GL.GL_MIRRORED_REPEAT),
          "GL_ARB_transpose_matrix": _transpose_matrix,
          "GL_ARB_point_parameters": _point_parameters,
          "GL_ARB_window_pos": _window_pos,
          "GL_EXT_texture3D": _texture3d,
          "GL_EXT_blend_color": _blend_color,
          "GL_EXT_blend_minmax": _blend_equation(GL.GL_MAX),
          "GL_EXT_blend_subtract": _blend_equation(GL.GL_FUNC_REVERSE_SUBTRACT),
          "GL_EXT_blend_func_separate": _blend_func_separate,
          "GL_EXT_stencil_wrap": _stencil_wrap,
          "GL_EXT_secondary_color": _secondary_color,
          "GL_EXT_fog_coord": _fog_coord,
          "GL_EXT_draw_range_elements": _draw(lambda: GL.glDrawRangeElements(
              GL.GL_TRIANGLES, 0, 2, 3, GL.GL_UNSIGNED_SHORT, [0, 1, 2])),
          "GL_EXT_multi_draw_arrays": _draw(lambda: GL.glMultiDrawArrays(GL.GL_TRIANGLES, [0, 0], [0, 3], 2)),
          "GL_SGIS_generate_mipmap": _generate_mipmap,
          "GL_WIN_phong_shading": _phong_shading}


def test_listed_extensions_are_implemented():
    softrender.Context(4, 4).make_current()
    listed = GL.glGetString(GL.GL_EXTENSIONS).decode().split()
    for name in listed:
        assert name in CHECKS, f"{name} is listed but nothing checks that it works"
        CHECKS[name]()
        assert GL.glGetError() == 0
