"""The extensions softrender implements: the GL_EXTENSIONS string, the availability checks
PyOpenGL's extension modules give (glInitMultitextureARB() ...) and the names each module holds.

An extension is listed only where the engine does what it specifies (tests/test_extensions.py
exercises each). PyOpenGL's check for extension GL_ARB_texture_env_add is
glInitTextureEnvAddARB(); for a GL version, glInitGl14VERSION() is true up to softrender's 1.5.
"""
import re

VERSION = (1, 5)

# module path under OpenGL.GL (as PyOpenGL names it) -> the extension string
IMPLEMENTED = {
    "ARB.multitexture": "GL_ARB_multitexture",
    "ARB.texture_env_combine": "GL_ARB_texture_env_combine",
    "ARB.texture_env_add": "GL_ARB_texture_env_add",
    "ARB.texture_env_dot3": "GL_ARB_texture_env_dot3",
    "ARB.texture_cube_map": "GL_ARB_texture_cube_map",
    "ARB.texture_border_clamp": "GL_ARB_texture_border_clamp",
    "ARB.texture_mirrored_repeat": "GL_ARB_texture_mirrored_repeat",
    "ARB.transpose_matrix": "GL_ARB_transpose_matrix",
    "ARB.point_parameters": "GL_ARB_point_parameters",
    "ARB.window_pos": "GL_ARB_window_pos",
    "EXT.texture_env_combine": "GL_EXT_texture_env_combine",
    "EXT.texture_env_add": "GL_EXT_texture_env_add",
    "EXT.texture3D": "GL_EXT_texture3D",
    "EXT.blend_color": "GL_EXT_blend_color",
    "EXT.blend_minmax": "GL_EXT_blend_minmax",
    "EXT.blend_subtract": "GL_EXT_blend_subtract",
    "EXT.blend_func_separate": "GL_EXT_blend_func_separate",
    "EXT.stencil_wrap": "GL_EXT_stencil_wrap",
    "EXT.secondary_color": "GL_EXT_secondary_color",
    "EXT.fog_coord": "GL_EXT_fog_coord",
    "EXT.separate_specular_color": "GL_EXT_separate_specular_color",
    "EXT.draw_range_elements": "GL_EXT_draw_range_elements",
    "EXT.multi_draw_arrays": "GL_EXT_multi_draw_arrays",
    "SGIS.generate_mipmap": "GL_SGIS_generate_mipmap",
    "WIN.phong_shading": "GL_WIN_phong_shading",     # glShadeModel(GL_PHONG_WIN): pipeline/phong.py
}

EXTENSIONS_STRING = " ".join(sorted(IMPLEMENTED.values())).encode()


def has_extension(name: str) -> bool:
    """PyOpenGL's hasGLExtension: GL_VERSION_x_y up to softrender's version, or a listed name."""
    version = re.fullmatch(r"GL_VERSION_(\d)_(\d)", name)
    if version:
        return (int(version[1]), int(version[2])) <= VERSION
    return name in IMPLEMENTED.values()


def is_check(name: str) -> bool:
    """Whether a PyOpenGL name is an availability check (glInitGl14VERSION), not glInitNames."""
    return re.fullmatch(r"glInit\w*[a-z0-9][A-Z]{2,}", name) is not None


def extension_of_check(check: str) -> str:
    """The extension string a PyOpenGL check tests: glInitGl14VERSION -> GL_VERSION_1_4,
    glInitTextureEnvAddARB -> GL_ARB_texture_env_add."""
    version = re.fullmatch(r"glInitGl(\d)(\d)VERSION", check)
    if version:
        return f"GL_VERSION_{version[1]}_{version[2]}"
    body, vendor = re.fullmatch(r"glInit(\w+?)([A-Z]{2,})", check).groups()
    words = re.findall(r"[A-Z][a-z0-9]*|[0-9]+[A-Za-z]*", body)
    return f"GL_{vendor}_" + "_".join(word.lower() for word in words)


def check_function(check: str, extension: str = None):
    """glInit...(): whether the extension or version it names is available."""
    extension = extension or extension_of_check(check)

    def available():
        return has_extension(extension)
    available.__name__ = check
    available.__doc__ = f"Whether {extension} is available (softrender implements it: " \
                        f"{has_extension(extension)})."
    return available
