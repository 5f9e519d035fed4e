"""Per-pixel (Phong) lighting: glShadeModel(GL_PHONG_WIN) of WIN_phong_shading, with lighting on.

Triangles then carry, instead of lit colours, what the lighting equation needs
(pipeline/varyings.py's Phong layout): the vertex colour (colour material's input), the eye-space
normal as lighting computes it (the modelview's inverse transpose, then GL_NORMALIZE or
GL_RESCALE_NORMAL) and the eye-space position. The rasterizer interpolates them as it does every
varying (perspective-correct), and `lit_fragment` evaluates pipeline/lighting.py's equation at
each pixel, with the interpolated normal renormalised: every light type, attenuation, spot,
specular, local viewer, two-sided lighting (the triangle's window-space facing picks the back
material and the flipped normal), separate specular, colour material; or the course's formulas
with `lighting_model="course"`. The lit colour then goes through texturing, the colour sum (the
separate specular, added after the texture) and fog, in OpenGL's order.

The light parameters are lighting.py's per-light table in eye space, values apart from the
fragment key: one compiled function serves every set of lights (it is called from the band loops,
not inlined: inlining a loop over lights into every Phong variant would multiply compile time).

Without lighting GL_PHONG_WIN draws as GL_SMOOTH. Lines and points, and polygons drawn as lines or
points (glPolygonMode), are lit per vertex as with GL_SMOOTH.
"""
import numpy as np

from .. import constants as C
from .jit import kernel
from ..state.lighting import AMBIENT, DIFFUSE, EMISSION, SHININESS, SPECULAR
from .lighting import (EYE_Z, _eye_positions,
                       eye_normals, light_table, modelview_info)

F32 = np.float32
WIDTH = 10          # colour (4), eye normal (3), eye position (3)

# lit_fragment's integer parameters
(P_LIGHTS, P_TWO_SIDE, P_LOCAL_VIEWER, P_SEPARATE, P_FRONT_CCW, P_COURSE, P_TRACK_FRONT,
 P_TRACK_BACK, N_PARAMS) = range(9)


def active(state) -> bool:
    """Whether triangles are lit per pixel: under GL_PHONG_WIN, or every smooth-shaded one with
    the context's lighting_rate "pixel" (never with "vertex"; state/accuracy.py)."""
    if not state.lighting:
        return False
    rate = state.accuracy.lighting_rate
    if rate == "shade-model":
        return state.shade_model == C.GL_PHONG_WIN
    return rate == "pixel" and state.shade_model != C.GL_FLAT


def vertex_varyings(state, positions: np.ndarray, colors: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """(N, WIDTH) float32: each vertex's colour, eye-space normal and eye-space position."""
    n = positions.shape[0]
    out = np.empty((n, WIDTH), dtype=F32)
    out[:, :4] = colors
    out[:, 4:7] = eye_normals(state, normals, n)
    out[:, 7:10] = _eye_positions(positions, modelview_info(state.stacks[C.GL_MODELVIEW].top).matrix)[:, :3]
    return out


def light_parameters(state):
    """(light table, light flags, params, material, model ambient): lit_fragment's arguments."""
    lstate = state.light
    lights = lstate.enabled_lights(state.enabled)
    table, flags = light_table(lights, None, True, EYE_Z)
    params = np.zeros(N_PARAMS, dtype=np.int64)
    params[P_LIGHTS] = len(lights)
    params[P_TWO_SIDE] = bool(lstate.two_side)
    params[P_LOCAL_VIEWER] = bool(lstate.local_viewer)
    params[P_SEPARATE] = lstate.color_control == C.GL_SEPARATE_SPECULAR_COLOR
    params[P_FRONT_CCW] = state.polygon.front_face[0] == C.GL_CCW
    params[P_COURSE] = lstate.model == "course"
    if C.GL_COLOR_MATERIAL in state.enabled:     # the rows that take the interpolated colour
        for face, row in lstate.tracked():
            params[P_TRACK_FRONT + face] |= 1 << row
    return (table, flags, params, np.ascontiguousarray(lstate.material, dtype=F32),
            np.ascontiguousarray(lstate.model_ambient, dtype=F32))


# Placeholders a band kernel without Phong takes in their place (never read)
NO_LIGHTS = (np.zeros((1, 26), dtype=F32), np.zeros((1, 3), dtype=np.int64),
             np.zeros(N_PARAMS, dtype=np.int64), np.zeros((2, 5, 4), dtype=F32), np.zeros(4, dtype=F32))


@kernel(inline="always")
def _clamp(v):
    zero, one = F32(0.0), F32(1.0)
    return F32(1.0) if v != v else (zero if v < zero else (one if v > one else v))


@kernel(inline="always")
def _material(material, face, row, track, cr, cg, cb, ca):
    """Material row `row` of `face`: the interpolated colour where colour material tracks it."""
    if track & (1 << row):
        return F32(cr), F32(cg), F32(cb), F32(ca)
    m = material[face, row]
    return F32(m[0]), F32(m[1]), F32(m[2]), F32(m[3])


@kernel()
def lit_fragment(nx, ny, nz, vx, vy, vz, cr, cg, cb, ca, ccw, table, flags, params, material, ambient):
    """The lit colour at one pixel: (r, g, b, a) clamped, and the separate specular (r, g, b)
    clamped (zeros unless GL_SEPARATE_SPECULAR_COLOR). (nx, ny, nz): the interpolated eye normal,
    (vx, vy, vz) the eye position, (cr, cg, cb, ca) the colour, ccw: the triangle's facing."""
    zero, one = F32(0.0), F32(1.0)
    nx, ny, nz = F32(nx), F32(ny), F32(nz)
    r = one / np.sqrt(nx * nx + (ny * ny + nz * nz))
    nx, ny, nz = nx * r, ny * r, nz * r
    vx, vy, vz = F32(vx), F32(vy), F32(vz)
    if params[P_COURSE]:        # one-sided: the course's formulas know no back material
        return _course(nx, ny, nz, vx, vy, vz, cr, cg, cb, ca, table, flags, params)
    face = 1 if params[P_TWO_SIDE] and ccw != params[P_FRONT_CCW] else 0
    if face:
        nx, ny, nz = -nx, -ny, -nz
    track = params[P_TRACK_FRONT + face]
    ar, ag, ab, _ = _material(material, face, AMBIENT, track, cr, cg, cb, ca)
    dr, dg, db, da = _material(material, face, DIFFUSE, track, cr, cg, cb, ca)
    sr, sg, sb, _ = _material(material, face, SPECULAR, track, cr, cg, cb, ca)
    er, eg, eb, _ = _material(material, face, EMISSION, track, cr, cg, cb, ca)
    shininess = F32(material[face, SHININESS, 0])
    # the scene colour: emission + global ambient x ambient
    pr = er + F32(ambient[0]) * ar
    pg = eg + F32(ambient[1]) * ag
    pb = eb + F32(ambient[2]) * ab
    qr = qg = qb = zero         # specular sum
    local = params[P_LOCAL_VIEWER]
    if local:                   # the unit vector to the eye
        r = one / np.sqrt(vx * vx + (vy * vy + vz * vz))
        ux, uy, uz = -vx * r, -vy * r, -vz * r
    else:
        ux, uy, uz = zero, zero, one
    for k in range(params[P_LIGHTS]):
        lt = table[k]
        positional, spot, attenuated = flags[k, 0], flags[k, 1], flags[k, 2]
        att = one
        if positional:
            ax, ay, az = F32(lt[3]) - vx, F32(lt[4]) - vy, F32(lt[5]) - vz
            r = one / np.sqrt(ax * ax + (ay * ay + az * az))
            lx, ly, lz = ax * r, ay * r, az * r
            if attenuated:
                d = one / r
                att = one / (F32(lt[12]) + (d * F32(lt[13]) + (d * d) * F32(lt[14])))
        else:
            lx, ly, lz = F32(lt[0]), F32(lt[1]), F32(lt[2])
        if spot:
            s = (-lx) * F32(lt[6]) + ((-ly) * F32(lt[7]) + (-lz) * F32(lt[8]))
            att = att * (F32(s ** F32(lt[25])) if F32(lt[24]) < s else zero)
        nl = nx * lx + (ny * ly + nz * lz)
        hx, hy, hz = lx + ux, ly + uy, lz + uz
        r = one / np.sqrt(hx * hx + (hy * hy + hz * hz))
        nh = (nx * hx + (ny * hy + nz * hz)) * r
        diffuse = (nl if nl > zero else zero) * att
        specular = zero
        if nl > zero:
            specular = one if shininess == zero else F32((nh if nh > zero else zero) ** shininess)
            specular = specular * att
        pr = pr + att * (F32(lt[15]) * ar) + diffuse * (F32(lt[18]) * dr)
        pg = pg + att * (F32(lt[16]) * ag) + diffuse * (F32(lt[19]) * dg)
        pb = pb + att * (F32(lt[17]) * ab) + diffuse * (F32(lt[20]) * db)
        qr = qr + specular * (F32(lt[21]) * sr)
        qg = qg + specular * (F32(lt[22]) * sg)
        qb = qb + specular * (F32(lt[23]) * sb)
    if params[P_SEPARATE]:
        return _clamp(pr), _clamp(pg), _clamp(pb), _clamp(da), _clamp(qr), _clamp(qg), _clamp(qb)
    return _clamp(pr + qr), _clamp(pg + qg), _clamp(pb + qb), _clamp(da), zero, zero, zero


@kernel(inline="always")
def _course(nx, ny, nz, vx, vy, vz, cr, cg, cb, ca, table, flags, params):
    """The course's formulas (lighting.course_colors) at one pixel."""
    zero, one = F32(0.0), F32(1.0)
    tr = tg = tb = zero
    for k in range(params[P_LIGHTS]):
        lt = table[k]
        if flags[k, 0]:
            ax, ay, az = F32(lt[3]) - vx, F32(lt[4]) - vy, F32(lt[5]) - vz
            r = one / np.sqrt(ax * ax + (ay * ay + az * az))
            lx, ly, lz = ax * r, ay * r, az * r
        else:
            lx, ly, lz = F32(lt[0]), F32(lt[1]), F32(lt[2])
        nl = nx * lx + (ny * ly + nz * lz)
        lam = nl if nl > zero else zero
        tr, tg, tb = tr + lam * F32(lt[18]), tg + lam * F32(lt[19]), tb + lam * F32(lt[20])
    if params[P_TRACK_FRONT] or params[P_TRACK_BACK]:       # GL_COLOR_MATERIAL: light x colour
        return (_clamp(tr * F32(cr)), _clamp(tg * F32(cg)), _clamp(tb * F32(cb)), _clamp(F32(ca)),
                zero, zero, zero)
    d, a = F32(0.8), F32(0.2)
    return _clamp(tr * d + a), _clamp(tg * d + a), _clamp(tb * d + a), one, zero, zero, zero
