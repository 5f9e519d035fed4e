"""The engine's speed/accuracy settings: softrender.Context(..., perspective=, color_planes=,
lighting_rate=). The defaults are the exact ones (llvmpipe's arithmetic, bit for bit) and run the
same code as a context without them; each other value trades a stated exactness for time.

- perspective: True interpolates every varying of a filled triangle perspective-correctly (v/w
  and 1/w planes, then a division per pixel), as OpenGL asks; False interpolates them affinely in
  window space (no 1/w plane, no division: textures and colours swim on surfaces seen at an
  angle). Depth is affine in window space either way; lines and points keep their own
  interpolation.
- color_planes: "float32" builds and evaluates a filled triangle's primary-colour planes in
  llvmpipe's float32 arithmetic (its set-up rounding, fused multiply-adds per pixel); "float64"
  builds them in double and evaluates them without float32 rounding: simpler arithmetic, which
  puts a pixel one unit off wherever a value sits near an 8-bit rounding tie (the sweep: max
  difference 1). Texture coordinates, fog and depth stay exact.
- lighting_rate: "shade-model" lights per vertex (Gouraud) except under glShadeModel(GL_PHONG_WIN)
  (per pixel, pipeline/phong.py); "vertex" lights per vertex always (GL_PHONG_WIN draws as
  GL_SMOOTH); "pixel" lights every smooth-shaded filled triangle per pixel (the program's
  GL_SMOOTH drawn as GL_PHONG_WIN). glGet(GL_SHADE_MODEL) returns what the program set.
"""
from dataclasses import asdict, dataclass

COLOR_PLANES = ("float32", "float64")
LIGHTING_RATES = ("shade-model", "vertex", "pixel")


@dataclass(frozen=True)
class Accuracy:
    perspective: bool = True
    color_planes: str = "float32"
    lighting_rate: str = "shade-model"

    def __post_init__(self):
        if not isinstance(self.perspective, bool):
            raise ValueError(f"perspective must be True or False, got {self.perspective!r}")
        if self.color_planes not in COLOR_PLANES:
            raise ValueError(f"color_planes must be one of {COLOR_PLANES}, got {self.color_planes!r}")
        if self.lighting_rate not in LIGHTING_RATES:
            raise ValueError(f"lighting_rate must be one of {LIGHTING_RATES}, got {self.lighting_rate!r}")

    def changed(self) -> dict:
        """The settings that differ from the defaults (the exact ones)."""
        default = asdict(Accuracy())
        return {k: v for k, v in asdict(self).items() if v != default[k]}


EXACT = Accuracy()
