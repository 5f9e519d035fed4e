"""State vectors of a context, grouped as OpenGL groups them."""
