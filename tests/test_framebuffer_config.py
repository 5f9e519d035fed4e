"""softrender.Context's framebuffer options: what an OSMesa context can be given, nothing else.

Measured on Mesa 22.3 (OSMesaCreateContextExt): depth 24 or none (16 gives a Z16 buffer, which
softrender does not model), stencil 8 or none, accumulation 16 bits a channel or none, and alpha
8 or none. The scenes of conformance/scenes/buffers.py compare each configuration with llvmpipe;
this checks that an unsupported request is refused at once instead of drawing something else.
"""
import pytest

import softrender


@pytest.mark.parametrize("option, value", [
    ("depth_bits", 16), ("depth_bits", 32), ("stencil_bits", 4), ("accum_bits", 8),
    ("alpha_bits", 1), ("alpha_bits", True), ("depth_bits", 24.0)])
def test_unsupported_bits_are_refused(option, value):
    with pytest.raises(ValueError, match=option):
        softrender.Context(4, 4, **{option: value})


def test_framebuffer_has_what_was_asked_for():
    fb = softrender.Context(4, 4, alpha_bits=0, depth_bits=0, stencil_bits=0, accum_bits=16).framebuffer
    assert (fb.has_alpha, fb.has_depth, fb.has_stencil) == (False, False, False)
    assert fb.accum.shape == (4, 4, 4) and fb.accum.dtype.name == "int16"
    assert fb.depth.shape == fb.stencil.shape == (4, 4)      # kept for branch-free kernels
    fb = softrender.Context(4, 4).framebuffer
    assert (fb.has_alpha, fb.has_depth, fb.has_stencil, fb.accum) == (True, True, True, None)
