"""One real-client program on one engine, in a process of its own (conformance/clients.py starts it).

    python -m conformance.client_worker PROGRAM ENGINE FRAMES WIDTH HEIGHT OUT.npz STATUS.json

Writes the frames to OUT.npz (``frames``: (N, H, W, 4) uint8, rows bottom-up) and the outcome to
STATUS.json: {"status": "ok" | "error", "error": "...", "where": "file:line"}. An exception from the
program or the engine is an outcome, not a crash of this process.
"""
from __future__ import annotations

import json
import os
import random
import sys
import traceback

import numpy as np


def _where(exc: BaseException, program: str) -> str:
    """The deepest line of the program itself (or a module beside it) that the error passed through."""
    folder = os.path.dirname(os.path.abspath(program))
    where = ""
    for frame in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(frame.filename).startswith(folder + os.sep):
            where = f"{os.path.relpath(frame.filename, folder)}:{frame.lineno}"
    return where


def _frames_and_status(result) -> tuple[list, str, str]:
    """run_program's result as (frames, status, error), whether an object, a mapping or a pair."""
    if isinstance(result, tuple):
        frames, status = result[0], result[1]
        error = ""
    elif isinstance(result, dict):
        frames, status, error = result.get("frames"), result.get("status", "ok"), result.get("error", "")
    else:
        frames = getattr(result, "frames", None)
        status = getattr(result, "status", "ok")
        error = getattr(result, "error", "") or ""
    return list(frames or []), str(status), str(error or "")


def _as_rgba(frame) -> np.ndarray:
    frame = np.asarray(getattr(frame, "color", frame), dtype=np.uint8)
    if frame.ndim == 3 and frame.shape[-1] == 3:
        frame = np.concatenate([frame, np.full(frame.shape[:2] + (1,), 255, np.uint8)], axis=-1)
    return frame


def main(argv: list[str]) -> int:
    program, engine, frames, width, height, out, status_file = argv
    # Programs that draw random scenes (glutplane, texturedQuad) draw the same ones on both engines.
    random.seed(0)
    np.random.seed(0)
    sys.argv = [program]
    sys.path.insert(0, os.path.dirname(os.path.abspath(program)))
    outcome = {"status": "ok", "error": "", "where": ""}
    images: list = []
    try:
        try:
            from softrender.glut_runtime import run_program
        except ImportError as exc:
            raise RuntimeError("softrender.glut_runtime.run_program is missing (the GLUT runtime of "
                               f"issue 10): {exc}") from None
        result = run_program(program, [], int(frames), (int(width), int(height)), engine=engine)
        images, status, error = _frames_and_status(result)
        if error or status not in ("ok", "done", "frames", "finished"):
            outcome.update(status="error" if not images else "ok", error=error or status)
    except BaseException as exc:  # noqa: BLE001  (SystemExit from sys.exit() in a program included)
        if isinstance(exc, KeyboardInterrupt):
            raise
        outcome.update(status="error", error=f"{type(exc).__name__}: {exc}", where=_where(exc, program))
    if images:
        np.savez_compressed(out, frames=np.stack([_as_rgba(f) for f in images]))
    with open(status_file, "w") as f:
        json.dump(outcome, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
