"""python -m softrender run PROGRAM.py [ARGS] [--frames N] [--size WxH] [--out DIR] [--compare]
[--window]: see softrender.cli."""
import sys

from .cli import main

sys.exit(main(sys.argv[1:]))
