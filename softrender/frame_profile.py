"""What a frame ran through the pipeline, and where its time went: kept only while asked for.

`Context.profile` is None unless a FrameProfile is set there (`profile_frame`). The pipeline's
entry points (pipeline/draw.py's batches and rasterizer calls, pixel_path.py's rectangles) test
that one attribute per call and do nothing more while it is None: no counter, no clock.

While set, it counts per rasterizer path (triangles, lines, points, pixels, select, feedback) the
calls and primitives (pixels for images), the fragment keys each path drew with (for triangles
the compiled kernel variant: pipeline/raster.band_kernel), how the batches were lit, textured and
fogged, how many needed the clipper and went through the polygon-mode stages; and it splits the
frame's wall time into four stages by laps of one clock: each lap gives the time since the
previous lap to the stage that just ended.
"""
from __future__ import annotations

import time
from collections import Counter

STAGES = ("vertex", "clip_assembly", "raster_fragment", "api_other")


class FrameProfile:
    def __init__(self):
        self.seconds = dict.fromkeys(STAGES, 0.0)
        self.calls: Counter = Counter()          # path -> rasterizer calls
        self.primitives: Counter = Counter()     # path -> primitives (pixels for "pixels")
        self.keys: dict[str, Counter] = {}       # path -> fragment key text -> calls
        self.batches: Counter = Counter()        # batch features: lighting, texturing, fog, ...
        self.vertices = 0
        self._last = time.perf_counter()

    def lap(self, stage: str) -> None:
        """The time since the previous lap went to `stage`."""
        now = time.perf_counter()
        self.seconds[stage] += now - self._last
        self._last = now

    def batch(self, vertices: int, lighting: str, texture_units: int, fog: bool, clipped: bool,
              polygon_mode: bool) -> None:
        """One batch through the vertex stage (pipeline/draw.run)."""
        self.vertices += vertices
        self.batches["batches"] += 1
        self.batches[f"lighting_{lighting}"] += 1
        for name, ran in (("textured", texture_units), ("fog", fog), ("clipped", clipped),
                          ("polygon_mode", polygon_mode)):
            if ran:
                self.batches[name] += 1
        if texture_units:
            self.batches[f"texture_units_{texture_units}"] += 1

    def drawn(self, path: str, count: int, key=None) -> None:
        """One rasterizer (or select/feedback slot) call of `count` primitives under `key`."""
        self.calls[path] += 1
        self.primitives[path] += int(count)
        if key is not None:
            self.keys.setdefault(path, Counter())[key_text(key)] += 1

    def finish(self) -> dict:
        """The frame's figures as plain JSON-able values (the last lap goes to api_other)."""
        self.lap("api_other")
        total = sum(self.seconds.values())
        return {
            "ms": {stage: round(s * 1000.0, 3) for stage, s in self.seconds.items()},
            "total_ms": round(total * 1000.0, 3),
            "paths": {path: {"calls": self.calls[path], "primitives": self.primitives[path]}
                      for path in self.calls},
            "fragment_keys": {path: dict(keys) for path, keys in self.keys.items()},
            "batches": dict(self.batches),
            "vertices": self.vertices,
        }


def key_text(key) -> str:
    """A fragment key as the operations it turns on: "depth_test depth_write fog=2" ("none")."""
    fields = key._asdict().items() if hasattr(key, "_asdict") else ()
    text = " ".join(name if value == 1 else f"{name}={value}" for name, value in fields if value)
    return text or "none"


def profile_frame(ctx, frame) -> dict:
    """Run `frame()` (one frame's calls, finished) with a FrameProfile on `ctx`; its figures."""
    profile = FrameProfile()
    ctx.profile = profile
    try:
        frame()
    finally:
        ctx.profile = None
    return profile.finish()
