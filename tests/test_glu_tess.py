"""The GLU tessellator against libGLU itself: the same programs run through PyOpenGL's real libGLU
in a child process and through softrender.GLU, and their callback streams (primitive types,
vertex order, edge flags, combine calls with their coordinates and weights, errors) must be
identical. That is the strongest test of libGLU's algorithm: every winding rule, holes,
self-intersections with combine, degenerate input, and a few hundred seeded random polygons.

A program is a list of operations (run_program below), JSON so that it can cross to the child.
"""
from __future__ import annotations

import json
import math
import random
import subprocess
import sys
from pathlib import Path

import pytest

from softrender import GLU

ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO = (GLU.GLU_TESS_WINDING_ODD, GLU.GLU_TESS_WINDING_NONZERO,
                                                  GLU.GLU_TESS_WINDING_POSITIVE, GLU.GLU_TESS_WINDING_NEGATIVE,
                                                  GLU.GLU_TESS_WINDING_ABS_GEQ_TWO)
RULES = (ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO)


# -- the program runner (also run in the child, against PyOpenGL's GLU) ---------------------------

def run_program(GLU, program):
    """Run `program` against the module GLU; returns the callbacks' stream as JSON-able lists.
    Vertex data are the vertices' indices; combine returns "c<k>" for its k-th call (or what the
    operation asks: "none" returns None, "raise" raises)."""
    stream = []
    tess = GLU.gluNewTess()
    counter = {"vertex": 0, "combine": 0}
    combine_mode = {"mode": "name"}

    def combine(coords, data, weights, *polygon):
        stream.append(["combine", [repr(float(c)) for c in coords], list(data),
                       [repr(float(w)) for w in weights]] + list(polygon))
        counter["combine"] += 1
        if combine_mode["mode"] == "raise":
            raise RuntimeError("combine refuses")
        return None if combine_mode["mode"] == "none" else f"c{counter['combine']}"

    plain = {
        GLU.GLU_TESS_BEGIN: lambda type_: stream.append(["begin", int(type_)]),
        GLU.GLU_TESS_VERTEX: lambda data: stream.append(data),
        GLU.GLU_TESS_END: lambda: stream.append(["end"]),
        GLU.GLU_TESS_ERROR: lambda code: stream.append(["error", int(code)]),
        GLU.GLU_TESS_EDGE_FLAG: lambda flag: stream.append(["flag", int(flag)]),
        GLU.GLU_TESS_COMBINE: combine,
    }
    with_data = {
        GLU.GLU_TESS_BEGIN_DATA: lambda type_, p: stream.append(["begin", int(type_), p]),
        GLU.GLU_TESS_VERTEX_DATA: lambda data, *p: stream.append(["v", data] + list(p)),
        GLU.GLU_TESS_END_DATA: lambda p: stream.append(["end", p]),
        GLU.GLU_TESS_ERROR_DATA: lambda code, p: stream.append(["error", int(code), p]),
        GLU.GLU_TESS_EDGE_FLAG_DATA: lambda flag, p: stream.append(["flag", int(flag), p]),
        GLU.GLU_TESS_COMBINE_DATA: combine,
    }
    for op, *args in program:
        try:
            if op == "callbacks":        # args: list of callback names to set, e.g. "BEGIN", "VERTEX_DATA"
                for name in args[0]:
                    which = getattr(GLU, "GLU_TESS_" + name)
                    GLU.gluTessCallback(tess, which, plain.get(which) or with_data[which])
            elif op == "callback_raw":   # which, a bad callback value
                GLU.gluTessCallback(tess, args[0], args[1])
            elif op == "combine_mode":
                combine_mode["mode"] = args[0]
            elif op == "property":
                GLU.gluTessProperty(tess, args[0], args[1])
            elif op == "get":
                stream.append(["get", GLU.gluGetTessProperty(tess, args[0])])
            elif op == "normal":
                GLU.gluTessNormal(tess, *args[0])
            elif op == "polygon":        # args: polygon data
                GLU.gluTessBeginPolygon(tess, args[0])
            elif op == "contour":
                GLU.gluTessBeginContour(tess)
            elif op == "vertex":
                GLU.gluTessVertex(tess, args[0], counter["vertex"])
                counter["vertex"] += 1
            elif op == "vertex_raw":
                GLU.gluTessVertex(tess, *args)
            elif op == "end_contour":
                GLU.gluTessEndContour(tess)
            elif op == "end_polygon":
                GLU.gluTessEndPolygon(tess)
            elif op == "begin_polygon":  # the obsolete calls
                GLU.gluBeginPolygon(tess)
            elif op == "next_contour":
                GLU.gluNextContour(tess, args[0])
            elif op == "old_end_polygon":
                GLU.gluEndPolygon(tess)
            elif op == "delete":
                GLU.gluDeleteTess(tess)
                tess = GLU.gluNewTess()
            else:
                raise KeyError(op)
        except (ValueError, TypeError) as error:
            # PyOpenGL names the location by its ctypes array's address: compare up to there
            stream.append(["raised", type(error).__name__, str(error).split(" got: ")[0]])
    return stream


def polygon_program(contours, rule=None, callbacks=("BEGIN", "VERTEX", "END", "ERROR", "COMBINE"),
                    boundary=False, normal=None, polygon_data=None):
    program = [["callbacks", list(callbacks)]]
    if rule is not None:
        program.append(["property", GLU.GLU_TESS_WINDING_RULE, rule])
    if boundary:
        program.append(["property", GLU.GLU_TESS_BOUNDARY_ONLY, 1])
    if normal is not None:
        program.append(["normal", list(normal)])
    program.append(["polygon", polygon_data])
    for contour in contours:
        program.append(["contour"])
        program.extend(["vertex", [float(c) for c in p]] for p in contour)
        program.append(["end_contour"])
    program.append(["end_polygon"])
    return program


def libglu_streams(programs):
    """Each program through PyOpenGL's real libGLU, in a child process (no GL context needed)."""
    child = (
        "import json, sys, importlib.util\n"
        "spec = importlib.util.spec_from_file_location('tess_programs', sys.argv[1])\n"
        "module = importlib.util.module_from_spec(spec); spec.loader.exec_module(module)\n"
        "from OpenGL import GLU\n"
        "programs = json.load(open(sys.argv[2]))\n"
        "print(json.dumps([module.run_program(GLU, p) for p in programs]))\n")
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(programs, f)
    done = subprocess.run([sys.executable, "-c", child, str(Path(__file__)), f.name],
                          capture_output=True, text=True, timeout=300)
    Path(f.name).unlink()
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.splitlines()[-1])


PROGRAM_SETS = {}


def program_set(make):
    """Register `make() -> [program]` as one test's programs (all run in one child process)."""
    PROGRAM_SETS[make.__name__] = make
    return make


# -- the polygons ------------------------------------------------------------------------------------

def star(n=5, step=2, radius=1.0, center=(0.0, 0.0)):
    return [(center[0] + radius * math.cos(2 * math.pi * k * step / n + 0.3),
             center[1] + radius * math.sin(2 * math.pi * k * step / n + 0.3), 0.0) for k in range(n)]


def square(x0, y0, x1, y1, clockwise=False):
    points = [(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)]
    return points[::-1] if clockwise else points


CONCAVE = [(0, 0, 0), (4, 0, 0), (4, 3, 0), (2, 1, 0), (0, 3, 0)]
SHAPES = {
    "concave": [CONCAVE],
    "pentagram": [star()],
    "heptagram": [star(7, 3)],
    "hole_ccw": [square(0, 0, 4, 4), square(1, 1, 3, 3)],
    "hole_cw": [square(0, 0, 4, 4), square(1, 1, 3, 3, clockwise=True)],
    "overlapping": [square(0, 0, 3, 3), square(1, 1, 4, 4), square(2, -1, 5, 2, clockwise=True)],
    "nested": [square(0, 0, 6, 6), square(1, 1, 5, 5), square(2, 2, 4, 4)],
    "bowtie": [[(0, 0, 0), (2, 2, 0), (2, 0, 0), (0, 2, 0)]],
    "clockwise_convex": [square(0, 0, 2, 1, clockwise=True)],
    "triangle": [[(0, 0, 0), (1, 0, 0), (0, 1, 0)]],
}
DEGENERATE = {
    "collinear": [[(0, 0, 0), (1, 1, 0), (2, 2, 0), (3, 3, 0)]],
    "one_point": [[(1, 1, 0)] * 4],
    "two_vertices": [[(0, 0, 0), (1, 0, 0)], square(0, 0, 1, 1)],
    "repeated_vertices": [[(0, 0, 0), (0, 0, 0), (2, 0, 0), (2, 0, 0), (2, 2, 0), (1, 3, 0), (0, 2, 0)]],
    "spike": [[(0, 0, 0), (2, 0, 0), (2, 2, 0), (1, 2, 0), (1, 4, 0), (1, 2, 0), (0, 2, 0)]],
    "t_junction": [[(0, 0, 0), (2, 0, 0), (2, 2, 0), (0, 2, 0)], [(2, 1, 0), (3, 0, 0), (3, 2, 0)]],
    "shared_vertices": [square(0, 0, 2, 2), square(2, 2, 4, 4)],
    "vertical_edges": [[(0, 0, 0), (0, 1, 0), (0, 2, 0), (1, 2, 0), (1, 0, 0)],
                       [(0, 0.5, 0), (1, 0.5, 0), (0.5, 1.5, 0)]],
    "identical_contours": [square(0, 0, 2, 2), square(0, 0, 2, 2), [(1, -1, 0), (3, 1, 0), (-1, 1, 0)]],
    "many_vertices": [[(math.cos(k / 60 * math.tau), math.sin(k / 60 * math.tau), 0) for k in range(120)]],
}
PLANES = {
    "xz_plane": [[(0, 0, 0), (2, 0, 0), (2, 0, 2), (1, 0, 0.5), (0, 0, 2)]],
    "tilted": [[(1, 0, 0), (0, 1, 0), (0, 0, 1), (0.4, 0.4, 0.2), (0.7, -0.2, 0.5)]],
}


@program_set
def shapes_under_every_winding_rule():
    programs = [polygon_program(contours, rule) for contours in SHAPES.values() for rule in RULES]
    return programs


@program_set
def boundary_only_and_edge_flags():
    programs = []
    for contours in SHAPES.values():
        programs.append(polygon_program(contours, NONZERO, boundary=True))
        programs.append(polygon_program(contours, ODD, callbacks=("BEGIN", "VERTEX", "END", "COMBINE", "EDGE_FLAG")))
    return programs


@program_set
def degenerate_input():
    programs = [polygon_program(contours, rule) for contours in DEGENERATE.values() for rule in (ODD, POSITIVE)]
    programs += [polygon_program(contours, ODD, boundary=True) for contours in DEGENERATE.values()]
    return programs


@program_set
def normals_and_planes():
    programs = [polygon_program(contours, ODD) for contours in PLANES.values()]
    for normal in ((0, 0, 1), (0, 0, -1), (1, 1, 1), (0, 1, 0)):
        programs += [polygon_program(SHAPES["concave"], ODD, normal=normal),
                     polygon_program(SHAPES["clockwise_convex"], POSITIVE, normal=normal),
                     polygon_program(PLANES["tilted"], NONZERO, normal=normal)]
    return programs


@program_set
def combine_forms_and_missing_combine():
    """Combine's coordinates and GLfloat weights; no combine callback at a crossing is
    GLU_TESS_NEED_COMBINE_CALLBACK (and nothing drawn); a combine returning None is data."""
    no_combine = ("BEGIN", "VERTEX", "END", "ERROR")
    programs = [polygon_program(SHAPES["pentagram"], ODD, callbacks=no_combine),
                polygon_program(DEGENERATE["repeated_vertices"], ODD, callbacks=no_combine),
                [["combine_mode", "none"]] + polygon_program(SHAPES["bowtie"], ODD),
                [["combine_mode", "raise"]] + polygon_program(SHAPES["bowtie"], ODD)]
    return programs


@program_set
def data_forms_and_polygon_data():
    data_forms = ("BEGIN_DATA", "VERTEX_DATA", "END_DATA", "ERROR_DATA", "COMBINE_DATA")
    programs = [polygon_program(SHAPES["overlapping"], NONZERO, callbacks=data_forms, polygon_data="poly"),
                polygon_program(SHAPES["concave"], ODD, callbacks=data_forms + ("EDGE_FLAG_DATA",),
                                polygon_data=[1, 2]),
                polygon_program(SHAPES["triangle"], ODD, callbacks=data_forms, polygon_data=None),
                # the obsolete calls pass no polygon data: PyOpenGL calls VERTEX_DATA with one argument
                [["callbacks", list(data_forms)], ["begin_polygon"]]
                + [["vertex", list(p)] for p in CONCAVE] + [["old_end_polygon"]]]
    return programs


@program_set
def obsolete_calls():
    program = [["callbacks", ["BEGIN", "VERTEX", "END", "ERROR", "COMBINE"]], ["begin_polygon"]]
    program += [["vertex", list(p)] for p in square(0, 0, 4, 4)]
    program += [["next_contour", GLU.GLU_INTERIOR]] + [["vertex", list(p)] for p in square(1, 1, 3, 3)]
    program += [["next_contour", GLU.GLU_EXTERIOR], ["next_contour", GLU.GLU_UNKNOWN]]   # an empty contour
    program += [["vertex", list(p)] for p in star(center=(2, 2))] + [["old_end_polygon"]]
    return [program]


@program_set
def misuse_is_reported_through_the_error_callback():
    """libGLU reports the missing begin or end and carries on in the state it needed."""
    cb = ["callbacks", ["BEGIN", "VERTEX", "END", "ERROR", "COMBINE"]]
    v = [["vertex", list(p)] for p in CONCAVE]
    programs = [
        [cb] + v + [["end_polygon"]],                                          # vertex outside a polygon
        [cb, ["polygon", None]] + v + [["end_contour"], ["end_polygon"]],       # outside a contour
        [cb, ["polygon", None], ["contour"]] + v + [["polygon", None]] + v + [["end_polygon"]],   # nested
        [cb, ["polygon", None], ["contour"]] + v + [["end_polygon"]],           # missing end contour
        [cb, ["end_contour"], ["end_polygon"]],
        [cb, ["polygon", None], ["contour"]] + v + [["delete"]],                # deleted mid-polygon
        [cb, ["contour"], ["vertex", [1e151, 0, 0]], ["vertex", [0, -1e200, 0]], ["vertex", [1, 1, 0]],
         ["end_polygon"]],                                                     # coordinates too large
        [cb, ["polygon", None], ["contour"]] + [["vertex", p] for p in                # NaN passes unclamped
                                                ([0, 0, 0], [1, 0, 0], [math.nan, 1, 0], [0, 1, 0], [0.5, 0.5, 0])]
        + [["end_contour"], ["end_polygon"], ["polygon", None], ["contour"]]
        + [["vertex", p] for p in ([0, 0, 0], [math.inf, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 0.2, 0])]
        + [["end_contour"], ["end_polygon"]],
    ]
    return programs


@program_set
def properties_and_bad_values():
    cb = ["callbacks", ["ERROR"]]
    T = GLU
    programs = [[cb, ["get", T.GLU_TESS_WINDING_RULE], ["get", T.GLU_TESS_BOUNDARY_ONLY],
                 ["get", T.GLU_TESS_TOLERANCE], ["get", 12345],
                 ["property", T.GLU_TESS_WINDING_RULE, T.GLU_TESS_WINDING_ABS_GEQ_TWO],
                 ["get", T.GLU_TESS_WINDING_RULE],
                 ["property", T.GLU_TESS_WINDING_RULE, 100130.5], ["get", T.GLU_TESS_WINDING_RULE],
                 ["property", T.GLU_TESS_WINDING_RULE, 7], ["get", T.GLU_TESS_BOUNDARY_ONLY],
                 ["property", T.GLU_TESS_WINDING_RULE, 0], ["get", T.GLU_TESS_BOUNDARY_ONLY],
                 ["property", T.GLU_TESS_WINDING_RULE, -3], ["get", T.GLU_TESS_WINDING_RULE],
                 ["property", T.GLU_TESS_TOLERANCE, 0.25], ["get", T.GLU_TESS_TOLERANCE],
                 ["property", T.GLU_TESS_TOLERANCE, 1.5], ["property", T.GLU_TESS_TOLERANCE, -0.1],
                 ["get", T.GLU_TESS_TOLERANCE],
                 ["property", T.GLU_TESS_BOUNDARY_ONLY, 2], ["get", T.GLU_TESS_BOUNDARY_ONLY],
                 ["property", 12345, 1]]]
    return programs


@program_set
def pyopengl_argument_forms():
    """PyOpenGL's own checks: callback kinds it does not know, callbacks that are not callable,
    a location that is not three doubles, vertex data of any type."""
    cb = ["callbacks", ["BEGIN", "VERTEX", "END", "ERROR"]]
    programs = [[cb, ["callback_raw", 5, None], ["callback_raw", GLU.GLU_TESS_BEGIN, None],
                 ["callback_raw", GLU.GLU_TESS_BEGIN, 3], ["callback_raw", GLU.GLU_TESS_VERTEX, "x"],
                 ["callback_raw", 100112, None],
                 ["polygon", {"name": "p"}], ["contour"], ["vertex_raw", [0, 0], 1],
                 ["vertex_raw", [0, 0, 0, 0], 1], ["vertex_raw", [0, 0, 0], "a"],
                 ["vertex_raw", [1, 0, 0], [1, 2]], ["vertex_raw", [0, 1, 0], {"k": 3}],
                 ["vertex_raw", (1, 1, 0), None], ["end_contour"], ["end_polygon"]]]
    return programs


def random_programs(count, seed):
    rnd = random.Random(seed)
    programs = []
    for n in range(count):
        grid = n % 3 == 0                 # integer coordinates: many exact ties and collinear runs
        contours = []
        for _ in range(rnd.randint(1, 3)):
            size = rnd.randint(3, 12)
            if grid:
                contours.append([(float(rnd.randint(0, 4)), float(rnd.randint(0, 4)), 0.0) for _ in range(size)])
            else:
                z = rnd.random() < 0.2
                contours.append([(rnd.uniform(-1, 1), rnd.uniform(-1, 1), rnd.uniform(-0.1, 0.1) if z else 0.0)
                                 for _ in range(size)])
        callbacks = ["BEGIN", "VERTEX", "END", "ERROR", "COMBINE"] + (["EDGE_FLAG"] if n % 7 == 3 else [])
        programs.append(polygon_program(contours, RULES[n % 5], callbacks=callbacks, boundary=n % 11 == 5))
    return programs


@program_set
def random_polygons():
    return random_programs(300, seed=12)


@pytest.fixture(scope="module")
def libglu():
    """Every program set's streams from libGLU, in one child process: name -> (programs, streams)."""
    pytest.importorskip("OpenGL.GLU")
    sets = {name: make() for name, make in PROGRAM_SETS.items()}
    streams = iter(libglu_streams([program for programs in sets.values() for program in programs]))
    return {name: (programs, [next(streams) for _ in programs]) for name, programs in sets.items()}


@pytest.mark.parametrize("name", list(PROGRAM_SETS))
def test_same_stream_as_libglu(libglu, name):
    """softrender.GLU gives each program's callback stream exactly as libGLU does."""
    programs, expected = libglu[name]
    for program, want in zip(programs, expected):
        got = json.loads(json.dumps(run_program(GLU, program)))
        assert got == want, f"program {program}"


def test_error_strings_match_libglu():
    pytest.importorskip("OpenGL.GLU")
    codes = list(range(GLU.GLU_TESS_ERROR1, GLU.GLU_TESS_ERROR8 + 1))
    child = ("import json, sys\nfrom OpenGL import GLU\n"
             "print(json.dumps([(GLU.gluErrorString(c) or b'').decode() for c in json.loads(sys.argv[1])]))")
    done = subprocess.run([sys.executable, "-c", child, json.dumps(codes)], capture_output=True, text=True,
                          timeout=120)
    assert [(GLU.gluErrorString(c) or b"").decode() for c in codes] == json.loads(done.stdout)
