"""Conformance: softrender measured against Mesa's llvmpipe, scene by scene.

    python -m conformance run [--feature F ...] [--scene S ...] [--out DIR]
    python -m conformance replay TRACE --engine softrender|llvmpipe|softpipe --out PNG
    python -m conformance bench [--out DIR]
    python -m conformance list

Modules: trace (recording and replaying GL call streams), engines (the common engine interface),
worker and pool (engines in their own processes), scenes (the scenes, one module per feature),
metrics (image, depth and output comparison; the pass rule), runner (the matrix), report (HTML,
summary.json, the terminal table), bench (timings), cli (the commands above).
"""
