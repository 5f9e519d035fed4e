"""The conformance scenes: one module per feature, each scene code written once against a GL namespace.

A scene is ``def name(gl, glu, glut)`` registered with ``@scene(...)``; the declaration beside it gives
its feature, framebuffer size and pass rule. A rule may be tightened freely; loosening one needs a
measured reason, which the report shows.
"""
from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field
from typing import Callable

# The default pass rule (issue 2): fractions of pixels whose largest channel difference exceeds
# 1 and 8, and the largest depth difference in 24-bit units where both engines drew.
DEFAULT_RULE = {"frac_gt1": 0.001, "frac_gt8": 0.0001, "depth_max_diff": 2}

# What a scene's framebuffer has, in bits (RGB colour is always 8 bits a channel): every engine
# gets the same configuration. A scene asks for another with e.g. framebuffer=dict(depth=0).
DEFAULT_FRAMEBUFFER = {"alpha": 8, "depth": 24, "stencil": 8, "accum": 0}


def framebuffer_config(framebuffer: dict | None) -> dict:
    """The full configuration for a scene's `framebuffer` option (the defaults filled in)."""
    unknown = set(framebuffer or {}) - set(DEFAULT_FRAMEBUFFER)
    if unknown:
        raise ValueError(f"unknown framebuffer option(s) {sorted(unknown)}; "
                         f"choose from {sorted(DEFAULT_FRAMEBUFFER)}")
    return {**DEFAULT_FRAMEBUFFER, **(framebuffer or {})}


@dataclass
class Scene:
    name: str
    feature: str
    func: Callable
    width: int = 64
    height: int = 64
    rule: dict = field(default_factory=lambda: dict(DEFAULT_RULE))
    reason: str = ""        # why a rule is looser than the default, with the measurement behind it
    compare_depth: bool = True
    description: str = ""
    # The lighting equation softrender used: "opengl" (what Mesa computes). softrender's course
    # mode (Context(lighting_model="course")) has no Mesa counterpart, so it is tested by
    # tests/test_course_mode.py, not by scenes; the field lets the report say which was used.
    lighting_model: str = "opengl"
    framebuffer: dict = field(default_factory=lambda: dict(DEFAULT_FRAMEBUFFER))
    # The same calls drawn another way (a Phong scene's Gouraud-shaded twin): the engine under test
    # draws it too, and the report shows its difference from the reference's picture of the scene
    # and both timings (what the scene's mode buys). Never part of the verdict.
    twin: Callable | None = None
    known_deviation: str = ""   # why softrender fails this scene today, measured (see `scene`)
    # A scene read from a trace file (an imported apitrace, `run --trace`): its calls are the
    # file's, replayed as they are (conformance.trace.scene_from_file); func is not called.
    trace_file: str | None = None


_REGISTRY: dict[str, Scene] = {}


def scene(feature: str, width: int = 64, height: int = 64, rule: dict | None = None,
          reason: str = "", compare_depth: bool = True, framebuffer: dict | None = None,
          twin: Callable | None = None, known_deviation: str = ""):
    """Register a scene function under its own name; `framebuffer` gives the bits of the buffers
    it needs where they differ from DEFAULT_FRAMEBUFFER (e.g. dict(depth=0, accum=16)).
    `known_deviation`: a measured account of why softrender fails this scene today (a part of GL
    not yet built as Mesa builds it). The rule stays as it is, so the scene fails in the matrix and
    the report shows the account; the test suite expects the failure strictly, so the scene's test
    fails as soon as softrender passes it."""
    def register(func):
        merged = dict(DEFAULT_RULE)
        merged.update(rule or {})
        loosened = [k for k in merged if merged[k] > DEFAULT_RULE.get(k, merged[k])]
        if loosened and not reason:
            raise ValueError(f"scene {func.__name__} loosens {loosened} without a measured reason")
        if func.__name__ in _REGISTRY:
            raise ValueError(f"scene {func.__name__} registered twice")
        _REGISTRY[func.__name__] = Scene(func.__name__, feature, func, width, height, merged, reason,
                                         compare_depth, (func.__doc__ or "").strip(),
                                         framebuffer=framebuffer_config(framebuffer), twin=twin,
                                         known_deviation=known_deviation)
        return func
    return register


def all_scenes() -> list[Scene]:
    """Import every scene module once and return the scenes in registration order."""
    for info in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{info.name}")
    return list(_REGISTRY.values())


def select(features: list[str] | None = None, names: list[str] | None = None) -> list[Scene]:
    chosen = all_scenes()
    if features:
        chosen = [s for s in chosen if s.feature in features]
    if names:
        chosen = [s for s in chosen if s.name in names]
    return chosen
