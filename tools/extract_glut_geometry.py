"""Write softrender/glut_geometry_data.py from freeglut's sources.

    python tools/extract_glut_geometry.py FREEGLUT_TREE > softrender/glut_geometry_data.py

FREEGLUT_TREE is a checkout of freeglut at tag v3.4.0 (the version Debian bookworm's libglut3.12
ships, which the reference runs). The tables are copied as numbers: the polyhedra's vertices,
face normals and face indices from src/fg_geometry.c, the teaset's control points and patches from
src/fg_teapot_data.h. Float literals are kept as freeglut writes them (without the f suffix), so
float32 of each is the value freeglut compiles in.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

POLYHEDRA = (("cube", 4), ("dodecahedron", 5), ("icosahedron", 3), ("octahedron", 3),
             ("rhombicdodecahedron", 4), ("tetrahedron", 3))
TEASET = ("teapot", "teacup", "teaspoon")

HEADER = '''"""freeglut 3.4.0's shape data, carried over as numbers.

Provenance: freeglut 3.4.0 (tag v3.4.0 of github.com/freeglut/freeglut), src/fg_geometry.c (the
polyhedra: vertices, per-face normals, face vertex indices) and src/fg_teapot_data.h (the teaset's
Bezier control points and patch indices; freeglut credits that data to an archive by Juhana Kouhia,
ftp.funet.fi teasetorig.gz, rescaled by freeglut). The decimal strings are freeglut's float
literals unchanged, so float32 of each is the value freeglut compiles in. Index tables are flat,
one face (or one 4x4 patch) per row. Written by tools/extract_glut_geometry.py."""
'''


def table(source: str, name: str) -> list[str]:
    """The numbers of C array `name` (one or two dimensions), comments and braces dropped."""
    declaration = r"static\s+\w+\s+" + name + r"\s*\[[^\]]*\](?:\s*\[[^\]]*\])?\s*=\s*"
    match = re.search(declaration + r"\{(.*?)\n\};", source, re.S)
    if match is None:
        raise SystemExit(f"no table {name} in the source")
    text = re.sub(r"/\*.*?\*/", "", match.group(1), flags=re.S)
    text = re.sub(r"-\s+", "-", text.replace("{", " ").replace("}", " "))
    return [token.rstrip("f") for token in text.replace(",", " ").split()]


def python_tuple(name: str, tokens: list[str], per_row: int) -> str:
    width = max(len(t) for t in tokens)
    rows = [tokens[i:i + per_row] for i in range(0, len(tokens), per_row)]
    return "\n".join([f"{name} = ("] + ["    " + ", ".join(t.rjust(width) for t in row) + ","
                                        for row in rows] + [")"])


def main(tree: Path) -> str:
    geometry = (tree / "src" / "fg_geometry.c").read_text(encoding="latin-1")
    teapot = (tree / "src" / "fg_teapot_data.h").read_text(encoding="latin-1")
    parts = [HEADER]
    for shape, per_face in POLYHEDRA:
        name = shape.upper()
        parts.append(f"# -- {shape}")
        parts.append(python_tuple(f"{name}_VERTICES", table(geometry, shape + "_v"), 3))
        parts.append(python_tuple(f"{name}_FACE_NORMALS", table(geometry, shape + "_n"), 3))
        parts.append(python_tuple(f"{name}_FACES", table(geometry, shape + "_vi"), per_face))
    for part in TEASET:
        name = part.upper()
        parts.append(f"# -- {part}: control points (x, y, z), then patches of 16 indices into them")
        parts.append(python_tuple(f"{name}_CONTROL_POINTS", table(teapot, "cpdata_" + part), 3))
        parts.append(python_tuple(f"{name}_PATCHES", table(teapot, "patchdata_" + part), 16))
    return "\n\n".join(parts)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    print(main(Path(sys.argv[1])))
