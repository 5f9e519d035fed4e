"""The pipeline stages, in the order data flows through them:

vertex.py (transform) -> assemble.py (primitives) -> clip.py -> raster.py (triangles),
raster_lines.py, raster_points.py -> fragment.py (per-fragment operations) -> framebuffer.py.
"""
