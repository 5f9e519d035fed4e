"""GLUT geometry: freeglut 3.4's glutSolid* and glutWire* shapes, lit and unlit.

softrender draws them from its own Python generation of freeglut's vertices, normals and primitive
order (softrender/glut_geometry.py); the reference calls freeglut itself on Mesa. Each shape is
registered four times, `glut_<shape>_<solid|wire>_<lit|unlit>`: lit scenes use one directional
light, a material with specular highlights and GL_NORMALIZE (the shapes are scaled); unlit ones
draw in a plain colour. A scene draws its shape once per argument set, side by side (for the
shapes with slices and stacks, a coarse and a finer subdivision), each instance tilted so that
its caps and seams face the camera.
"""
from __future__ import annotations

from . import scene
from .lighting import _light, _material, camera

FEATURE = "glut_geometry"
W, H = 64, 48

# shape: (call name without Solid/Wire, argument sets, scale for each instance)
SHAPES = {
    "sphere": ("Sphere", [(1.0, 7, 5), (1.0, 16, 12)], 0.8),
    "cone": ("Cone", [(1.0, 1.8, 8, 3), (1.0, 1.8, 15, 6)], 0.8),
    "cylinder": ("Cylinder", [(0.8, 1.5, 6, 2), (0.8, 1.5, 14, 5)], 0.8),
    "torus": ("Torus", [(0.3, 0.8, 5, 9), (0.25, 0.8, 12, 20)], 0.9),
    "cube": ("Cube", [(1.2,), (1.5,)], 0.9),
    "tetrahedron": ("Tetrahedron", [()], 1.2),
    "octahedron": ("Octahedron", [()], 1.2),
    "dodecahedron": ("Dodecahedron", [()], 0.7),
    "icosahedron": ("Icosahedron", [()], 1.2),
    "rhombic_dodecahedron": ("RhombicDodecahedron", [()], 1.1),
    "sierpinski_sponge": ("SierpinskiSponge", [(1, (0.0, 0.0, 0.0), 1.0), (3, (0.0, 0.2, 0.0), 1.2)],
                          1.0),
    "teapot": ("Teapot", [(0.9,), (0.6,)], 1.0),
    "teacup": ("Teacup", [(1.6,)], 1.0),
    "teaspoon": ("Teaspoon", [(2.2,)], 1.0),
}


def _setup(gl, glu, lit):
    camera(gl, glu, W, H, fovy=34.0, eye=(0.0, 0.0, 6.0))
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_NORMALIZE)
        _light(gl, 0, (0.5, 0.8, 1.0, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))
        _material(gl, ambient=(0.3, 0.2, 0.1, 1.0), diffuse=(0.8, 0.6, 0.3, 1.0),
                  specular=(0.6, 0.6, 0.6, 1.0), shininess=24.0)
    else:
        gl.glColor3f(0.9, 0.7, 0.3)


def _draw_instances(gl, glut, call, argument_sets, scale):
    count = len(argument_sets)
    for i, args in enumerate(argument_sets):
        gl.glPushMatrix()
        gl.glTranslatef((i - (count - 1) / 2.0) * 2.2, 0.0, 0.0)
        gl.glRotatef(-65.0, 1.0, 0.0, 0.0)
        gl.glRotatef(25.0, 0.0, 0.0, 1.0)
        gl.glScalef(scale, scale, scale)
        getattr(glut, call)(*args)
        gl.glPopMatrix()


def _register(shape, call, argument_sets, scale, style, lit):
    def draw(gl, glu, glut):
        _setup(gl, glu, lit)
        _draw_instances(gl, glut, f"glut{style}{call}", argument_sets, scale)
    draw.__name__ = f"glut_{shape}_{style.lower()}_{'lit' if lit else 'unlit'}"
    draw.__doc__ = (f"glut{style}{call} with arguments {', '.join(map(repr, argument_sets))}, "
                    f"{'lit by one directional light (GL_NORMALIZE on)' if lit else 'unlit'}.")
    scene(FEATURE, W * len(argument_sets), H)(draw)


for _shape, (_call, _argument_sets, _scale) in SHAPES.items():
    for _style in ("Solid", "Wire"):
        for _lit in (True, False):
            _register(_shape, _call, _argument_sets, _scale, _style, _lit)


# ---------------------------------------------------------------------------------------------
# the bench: lit solid teapots (conformance/bench.py)

BENCH_W, BENCH_H = 320, 240


def bench_teapots(gl, glu, glut):
    """Four lit glutSolidTeapot(0.5) (3,136 triangles each), each with its own transform and
    diffuse colour, one directional light with specular, depth test, 320x240."""
    camera(gl, glu, BENCH_W, BENCH_H, fovy=34.0, eye=(0.0, 0.5, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    _light(gl, 0, (0.5, 0.8, 1.0, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))
    _material(gl, specular=(0.6, 0.6, 0.6, 1.0), shininess=24.0)
    for i in range(4):
        gl.glPushMatrix()
        gl.glTranslatef(-1.5 + (i % 2) * 3.0, -0.9 + (i // 2) * 1.8, 0.0)
        gl.glRotatef(20.0 + 35.0 * i, 0.3, 1.0, 0.1)
        _material(gl, diffuse=(0.9 - 0.2 * i, 0.4 + 0.1 * i, 0.2 + 0.2 * i, 1.0))
        glut.glutSolidTeapot(0.5)
        gl.glPopMatrix()
