"""GLUT geometry: freeglut 3.4's glutSolid* and glutWire* shapes, lit and unlit.

softrender draws them from its own Python generation of freeglut's vertices, normals and primitive
order (softrender/glut_geometry.py); the reference calls freeglut itself on Mesa. Each shape is
registered four times, `glut_<shape>_<solid|wire>_<lit|unlit>`: lit scenes use one directional
light, a material with specular highlights and GL_NORMALIZE (the shapes are scaled); unlit ones
draw in a plain colour. A scene draws its shape once per argument set, side by side (for the
shapes with slices and stacks, a coarse and a finer subdivision), each instance tilted so that
its caps and seams face the camera. `glut_edge_arguments_*` draw freeglut's argument edges (one
slice, the fewest stacks, negative sizes, calls that draw nothing) in one frame.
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
    "sierpinski_sponge": ("SierpinskiSponge",
                          [(1, (0.0, 0.0, 0.0), 1.0), (3, (0.0, 0.2, 0.0), 1.2)], 1.0),
    "teapot": ("Teapot", [(0.9,), (0.6,)], 1.0),
    "teacup": ("Teacup", [(1.6,)], 1.0),
    "teaspoon": ("Teaspoon", [(2.2,)], 1.0),
}


def _setup(gl, glu, lit, width):
    camera(gl, glu, width, H, fovy=34.0, eye=(0.0, 0.0, 6.0))
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_NORMALIZE)
        _light(gl, 0, (0.5, 0.8, 1.0, 0.0), ambient=(0.1, 0.1, 0.1, 1.0))
        _material(gl, ambient=(0.3, 0.2, 0.1, 1.0), diffuse=(0.8, 0.6, 0.3, 1.0),
                  specular=(0.6, 0.6, 0.6, 1.0), shininess=24.0)
    else:
        gl.glColor3f(0.9, 0.7, 0.3)


def _draw_instances(gl, glut, calls, scale):
    """`calls`: (GLUT call name, arguments) drawn left to right, 2.2 units apart."""
    for i, (call, args) in enumerate(calls):
        gl.glPushMatrix()
        gl.glTranslatef((i - (len(calls) - 1) / 2.0) * 2.2, 0.0, 0.0)
        gl.glRotatef(-65.0, 1.0, 0.0, 0.0)
        gl.glRotatef(25.0, 0.0, 0.0, 1.0)
        gl.glScalef(scale, scale, scale)
        getattr(glut, call)(*args)
        gl.glPopMatrix()


def _register(shape, call, argument_sets, scale, style, lit):
    def draw(gl, glu, glut):
        _setup(gl, glu, lit, W * len(argument_sets))
        _draw_instances(gl, glut, [(f"glut{style}{call}", args) for args in argument_sets], scale)
    draw.__name__ = f"glut_{shape}_{style.lower()}_{'lit' if lit else 'unlit'}"
    draw.__doc__ = (f"glut{style}{call} with arguments {', '.join(map(repr, argument_sets))}, "
                    f"{'lit by one directional light (GL_NORMALIZE on)' if lit else 'unlit'}.")
    scene(FEATURE, W * len(argument_sets), H)(draw)


for _shape, (_call, _argument_sets, _scale) in SHAPES.items():
    for _style in ("Solid", "Wire"):
        for _lit in (True, False):
            _register(_shape, _call, _argument_sets, _scale, _style, _lit)


# Arguments at freeglut's edges: one slice, the fewest stacks, sides or rings it draws, a two-sided
# torus, negative sizes (the winding and the normals' relation reversed), and calls that draw
# nothing (no slices, too few stacks, a negative sponge level) among them.
EDGE_CALLS = [("Sphere", (0.9, 1, 2)), ("Sphere", (-0.9, 3, 2)), ("Cone", (0.9, 1.5, 3, 1)),
              ("Cylinder", (0.7, -1.2, 3, 1)), ("Torus", (0.3, 0.8, 2, 3)), ("Cube", (-1.3,)),
              ("Sphere", (1.0, 0, 6)), ("Cone", (1.0, 1.0, 5, 0)),
              ("SierpinskiSponge", (-1, (0.0, 0.0, 0.0), 1.0))]
EDGE_W = 256        # 2.2 units apart: room for all nine (the last three draw nothing)


def _register_edges(style, lit):
    def draw(gl, glu, glut):
        _setup(gl, glu, lit, EDGE_W)
        _draw_instances(gl, glut, [(f"glut{style}{call}", args) for call, args in EDGE_CALLS], 0.8)
    draw.__name__ = f"glut_edge_arguments_{style.lower()}_{'lit' if lit else 'unlit'}"
    calls = ", ".join(f"{call}{args}" for call, args in EDGE_CALLS)
    draw.__doc__ = (f"glut{style}* at freeglut's argument edges ({calls}), "
                    f"{'lit' if lit else 'unlit'}; the last three draw nothing.")
    scene(FEATURE, EDGE_W, H)(draw)


for _style in ("Solid", "Wire"):
    for _lit in (True, False):
        _register_edges(_style, _lit)


@scene(FEATURE, W * 3, H)
def glut_wire_stippled(gl, glu, glut):
    """glutWireSphere(1, 10, 6), glutWireTorus(0.3, 0.8, 6, 10) and glutWireTeapot(0.8) with line
    stipple (factor 1, 0x3F3F) and width 2: the pattern restarts at each of freeglut's loops and
    strips."""
    _setup(gl, glu, False, W * 3)
    gl.glEnable(gl.GL_LINE_STIPPLE)
    gl.glLineStipple(1, 0x3F3F)
    gl.glLineWidth(2.0)
    _draw_instances(gl, glut, [("glutWireSphere", (1.0, 10, 6)),
                               ("glutWireTorus", (0.3, 0.8, 6, 10)),
                               ("glutWireTeapot", (0.8,))], 0.9)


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
