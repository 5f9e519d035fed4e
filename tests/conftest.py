"""Shared fixtures: one pool of engine workers for the whole session.

The pool holds one worker per Mesa engine (llvmpipe, softpipe) and one per core for the engine
under test (runner.matrix_workers). It starts the first time a
test asks for it and is shut down at the end of the session, so numba's and llvmpipe's compiled
code is reused by every scene. CONFORMANCE_TEST_ENGINE=softpipe puts softpipe in softrender's
place, which checks the harness itself with Mesa alone.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from conformance import runner  # noqa: E402

# Per render; a cold numba cache compiles the engine's kernels inside the first few renders.
POOL_TIMEOUT_S = float(os.environ.get("CONFORMANCE_TIMEOUT_S", "300"))


@pytest.fixture(scope="session")
def test_engine() -> str:
    return runner.test_engine_from_env()


@pytest.fixture(scope="session")
def pool(test_engine):
    with runner.open_pool(runner.pool_engines(test_engine), POOL_TIMEOUT_S,
                          runner.matrix_workers()) as engine_pool:
        yield engine_pool


@pytest.fixture(scope="session")
def report_dir() -> Path:
    """Where the test run leaves its conformance report (index.html and friends)."""
    path = Path(os.environ.get("CONFORMANCE_TEST_REPORT", ROOT / "out" / "test-report"))
    path.mkdir(parents=True, exist_ok=True)
    return path


@pytest.fixture(scope="session")
def tk_display():
    """One Xvfb display for every test that opens Tk windows in this process, or None without
    Xvfb. Tk keeps its connection to a display after its windows are destroyed, and exits the
    whole process (status 1) when that X server goes away: so the server lives as long as the
    session, and the Tk tests share it."""
    import signal
    from test_glut_runtime import _xvfb_display
    display, server = _xvfb_display()
    yield display
    if server is not None:
        server.send_signal(signal.SIGTERM)
        server.wait(10)
