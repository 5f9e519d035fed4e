"""The reference for WIN_phong_shading, which Mesa never implemented.

A trace that calls glShadeModel(GL_PHONG_WIN) is replayed on Mesa through `PhongGL`, a view of
PyOpenGL's OpenGL.GL that replaces that call: Mesa's shade model becomes GL_SMOOTH and, while
GL_LIGHTING is on, a GLSL 1.20 program runs on the same compatibility context. Its fragment stage
evaluates OpenGL's fixed-function lighting equation per pixel from the state the trace's own calls
set (gl_LightSource[], gl_FrontMaterial / gl_BackMaterial, gl_LightModel), so one set of calls
drives both engines. What GLSL cannot read (which lights and features are enabled, the light
model's flags, colour material's face and mode, the texture environment) is read back from Mesa
with glIsEnabled / glGet after every call that can change it, and handed over as uniforms.

The program covers: every light type, attenuation, spot lights, specular, local viewer, two-sided
lighting (gl_FrontFacing picks the back material and the flipped normal), separate specular,
colour material (the interpolated vertex colour in place of the tracked material rows),
GL_NORMALIZE and GL_RESCALE_NORMAL at the vertices, the interpolated normal renormalised per pixel;
texture unit 0 with GL_TEXTURE_2D in GL_MODULATE or GL_REPLACE, then the colour sum. Not covered
(scenes with Phong keep away from them): fog, other texture units, targets and environments,
texgen, glMaterial between glBegin and glEnd, glShadeModel inside display lists or restored by
glPopAttrib, and glGet(GL_SHADE_MODEL) while the mode is on (Mesa answers GL_SMOOTH, softrender
GL_PHONG_WIN as the extension says).
"""
from __future__ import annotations

import ctypes

GL_PHONG_WIN = 0x80EA

VERTEX_SHADER = """#version 120
uniform bool normalize_normals;
uniform bool rescale_normals;
varying vec3 eye_position;
varying vec3 eye_normal;
varying vec4 colour;

void main()
{
    eye_position = (gl_ModelViewMatrix * gl_Vertex).xyz;
    vec3 n = gl_NormalMatrix * gl_Normal;
    if (normalize_normals)
        n = normalize(n);
    else if (rescale_normals)
        n = n * gl_NormalScale;
    eye_normal = n;
    colour = gl_Color;
    gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
    gl_Position = ftransform();
}
"""

FRAGMENT_SHADER = """#version 120
uniform bool light_on[8];
uniform bool two_side;
uniform bool local_viewer;
uniform bool separate_specular;
uniform bool textured;
uniform bool replace;
uniform bvec4 track_front;      // colour material: ambient, diffuse, specular, emission
uniform bvec4 track_back;
uniform sampler2D texture0;
varying vec3 eye_position;
varying vec3 eye_normal;
varying vec4 colour;

void main()
{
    vec3 n = normalize(eye_normal);
    bool back = two_side && !gl_FrontFacing;
    bvec4 track = back ? track_back : track_front;
    vec4 ma = track.x ? colour : (back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient);
    vec4 md = track.y ? colour : (back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse);
    vec4 ms = track.z ? colour : (back ? gl_BackMaterial.specular : gl_FrontMaterial.specular);
    vec4 me = track.w ? colour : (back ? gl_BackMaterial.emission : gl_FrontMaterial.emission);
    float shininess = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;
    if (back)
        n = -n;
    vec3 primary = me.rgb + gl_LightModel.ambient.rgb * ma.rgb;
    vec3 specular_sum = vec3(0.0);
    vec3 to_eye = local_viewer ? -normalize(eye_position) : vec3(0.0, 0.0, 1.0);
    for (int i = 0; i < 8; i++) {
        if (!light_on[i])
            continue;
        vec4 p = gl_LightSource[i].position;
        vec3 l;
        float att = 1.0;
        if (p.w != 0.0) {
            vec3 d = p.xyz * (1.0 / p.w) - eye_position;
            float r = inversesqrt(dot(d, d));
            l = d * r;
            float dist = 1.0 / r;
            att = 1.0 / (gl_LightSource[i].constantAttenuation
                         + (dist * gl_LightSource[i].linearAttenuation
                            + (dist * dist) * gl_LightSource[i].quadraticAttenuation));
        } else {
            l = normalize(p.xyz);
        }
        if (gl_LightSource[i].spotCutoff != 180.0) {
            float s = dot(-l, normalize(gl_LightSource[i].spotDirection));
            att *= s > gl_LightSource[i].spotCosCutoff ? pow(s, gl_LightSource[i].spotExponent) : 0.0;
        }
        float nl = dot(n, l);
        float nh = dot(n, normalize(l + to_eye));
        float diffuse = max(nl, 0.0) * att;
        float specular = 0.0;
        if (nl > 0.0)
            specular = (shininess == 0.0 ? 1.0 : pow(max(nh, 0.0), shininess)) * att;
        primary += att * (gl_LightSource[i].ambient.rgb * ma.rgb)
                   + diffuse * (gl_LightSource[i].diffuse.rgb * md.rgb);
        specular_sum += specular * (gl_LightSource[i].specular.rgb * ms.rgb);
    }
    vec4 c;
    vec3 secondary = vec3(0.0);
    if (separate_specular) {
        c = vec4(clamp(primary, 0.0, 1.0), clamp(md.a, 0.0, 1.0));
        secondary = clamp(specular_sum, 0.0, 1.0);
    } else {
        c = vec4(clamp(primary + specular_sum, 0.0, 1.0), clamp(md.a, 0.0, 1.0));
    }
    if (textured) {
        vec4 t = texture2DProj(texture0, gl_TexCoord[0]);
        c = replace ? t : c * t;
    }
    gl_FragColor = vec4(c.rgb + secondary, c.a);
}
"""

# GL enums (PyOpenGL's constants are not importable before reference.mesa.configure())
_GL_SMOOTH, _GL_LIGHTING, _GL_LIGHT0 = 0x1D01, 0x0B50, 0x4000
_GL_NORMALIZE, _GL_RESCALE_NORMAL, _GL_COLOR_MATERIAL, _GL_TEXTURE_2D = 0x0BA1, 0x803A, 0x0B57, 0x0DE1
_GL_LIGHT_MODEL_LOCAL_VIEWER, _GL_LIGHT_MODEL_TWO_SIDE = 0x0B51, 0x0B52
_GL_LIGHT_MODEL_COLOR_CONTROL, _GL_SEPARATE_SPECULAR_COLOR = 0x81F8, 0x81FA
_GL_COLOR_MATERIAL_FACE, _GL_COLOR_MATERIAL_PARAMETER = 0x0B55, 0x0B56
_GL_FRONT, _GL_BACK, _GL_FRONT_AND_BACK = 0x0404, 0x0405, 0x0408
_GL_AMBIENT, _GL_DIFFUSE, _GL_SPECULAR, _GL_EMISSION, _GL_AMBIENT_AND_DIFFUSE = (
    0x1200, 0x1201, 0x1202, 0x1600, 0x1602)
_GL_TEXTURE_ENV, _GL_TEXTURE_ENV_MODE, _GL_REPLACE = 0x2300, 0x2200, 0x1E01
_GL_ACTIVE_TEXTURE, _GL_TEXTURE0 = 0x84E0, 0x84C0
_GL_VERTEX_SHADER, _GL_FRAGMENT_SHADER = 0x8B31, 0x8B30
_GL_COMPILE_STATUS, _GL_LINK_STATUS = 0x8B81, 0x8B82

# colour material mode -> the material rows it tracks (ambient, diffuse, specular, emission)
_TRACKED_ROWS = {_GL_AMBIENT: (1, 0, 0, 0), _GL_DIFFUSE: (0, 1, 0, 0), _GL_SPECULAR: (0, 0, 1, 0),
                 _GL_EMISSION: (0, 0, 0, 1), _GL_AMBIENT_AND_DIFFUSE: (1, 1, 0, 0)}

# calls after which the uniforms are read from Mesa again
_STATE_CALLS = ("glEnable", "glDisable", "glLightModelf", "glLightModeli", "glLightModelfv",
                "glLightModeliv", "glColorMaterial", "glTexEnvf", "glTexEnvi", "glTexEnvfv",
                "glTexEnviv", "glPopAttrib", "glCallList", "glCallLists", "glActiveTexture")


class ShaderError(RuntimeError):
    """The Phong program did not compile or link on this Mesa (the message is Mesa's log)."""


def asks_for_phong(calls) -> bool:
    """Whether a trace's calls include glShadeModel(GL_PHONG_WIN)."""
    return any(name == "glShadeModel" and args and args[0] == GL_PHONG_WIN for name, args in calls)


class PhongGL:
    """PyOpenGL's OpenGL.GL with glShadeModel(GL_PHONG_WIN) emulated by the GLSL program; every
    other name is PyOpenGL's own."""

    def __init__(self, gl):
        self._gl = gl
        self._phong = False
        self._program = None
        self._uniforms: dict[str, int] = {}
        for name in _STATE_CALLS:
            setattr(self, name, self._resyncing(getattr(gl, name)))

    def __getattr__(self, name):
        return getattr(self._gl, name)

    def glShadeModel(self, mode):
        self._phong = mode == GL_PHONG_WIN
        self._gl.glShadeModel(_GL_SMOOTH if self._phong else mode)
        self._sync()

    def _resyncing(self, call):
        def state_call(*args):
            result = call(*args)
            if self._phong:
                self._sync()
            return result
        state_call.__name__ = call.__name__
        return state_call

    def _sync(self):
        """Use the program while Phong and lighting are on, with uniforms from Mesa's state."""
        gl = self._gl
        if not (self._phong and gl.glIsEnabled(_GL_LIGHTING)):
            if self._program is not None:
                gl.glUseProgram(0)
            return
        program = self._program if self._program is not None else self._build()
        gl.glUseProgram(program)
        u = self._uniforms
        enabled = [int(bool(gl.glIsEnabled(_GL_LIGHT0 + i))) for i in range(8)]
        gl.glUniform1iv(u["light_on"], 8, (ctypes.c_int * 8)(*enabled))
        gl.glUniform1i(u["two_side"], int(bool(gl.glGetIntegerv(_GL_LIGHT_MODEL_TWO_SIDE))))
        gl.glUniform1i(u["local_viewer"], int(bool(gl.glGetIntegerv(_GL_LIGHT_MODEL_LOCAL_VIEWER))))
        gl.glUniform1i(u["separate_specular"],
                       int(gl.glGetIntegerv(_GL_LIGHT_MODEL_COLOR_CONTROL) == _GL_SEPARATE_SPECULAR_COLOR))
        gl.glUniform1i(u["normalize_normals"], int(bool(gl.glIsEnabled(_GL_NORMALIZE))))
        gl.glUniform1i(u["rescale_normals"], int(bool(gl.glIsEnabled(_GL_RESCALE_NORMAL))))
        front = back = (0, 0, 0, 0)
        if gl.glIsEnabled(_GL_COLOR_MATERIAL):
            face = int(gl.glGetIntegerv(_GL_COLOR_MATERIAL_FACE))
            rows = _TRACKED_ROWS.get(int(gl.glGetIntegerv(_GL_COLOR_MATERIAL_PARAMETER)), (0, 0, 0, 0))
            front = rows if face in (_GL_FRONT, _GL_FRONT_AND_BACK) else front
            back = rows if face in (_GL_BACK, _GL_FRONT_AND_BACK) else back
        gl.glUniform4i(u["track_front"], *front)
        gl.glUniform4i(u["track_back"], *back)
        unit = int(gl.glGetIntegerv(_GL_ACTIVE_TEXTURE))
        gl.glActiveTexture(_GL_TEXTURE0)
        textured = bool(gl.glIsEnabled(_GL_TEXTURE_2D))
        replace = int(gl.glGetTexEnviv(_GL_TEXTURE_ENV, _GL_TEXTURE_ENV_MODE)) == _GL_REPLACE
        gl.glActiveTexture(unit)
        gl.glUniform1i(u["textured"], int(textured))
        gl.glUniform1i(u["replace"], int(replace))
        gl.glUniform1i(u["texture0"], 0)

    def _build(self) -> int:
        gl = self._gl
        program = gl.glCreateProgram()
        for kind, source in ((_GL_VERTEX_SHADER, VERTEX_SHADER), (_GL_FRAGMENT_SHADER, FRAGMENT_SHADER)):
            shader = gl.glCreateShader(kind)
            gl.glShaderSource(shader, source)
            gl.glCompileShader(shader)
            if not gl.glGetShaderiv(shader, _GL_COMPILE_STATUS):
                raise ShaderError(gl.glGetShaderInfoLog(shader).decode(errors="replace"))
            gl.glAttachShader(program, shader)
        gl.glLinkProgram(program)
        if not gl.glGetProgramiv(program, _GL_LINK_STATUS):
            raise ShaderError(gl.glGetProgramInfoLog(program).decode(errors="replace"))
        names = ("light_on", "two_side", "local_viewer", "separate_specular", "textured", "replace",
                 "track_front", "track_back", "texture0", "normalize_normals", "rescale_normals")
        self._uniforms = {name: gl.glGetUniformLocation(program, name) for name in names}
        self._program = program
        return program
