"""Traces of real programs, recorded with apitrace and imported (conformance/apitrace.py).

A freeglut program in C (tests/programs/apitrace_glut.c, built here with gcc), a PyOpenGL
program (tests/programs/apitrace_pyopengl.py) and an EGL program in C (apitrace_egl.c, a pbuffer on Mesa's surfaceless platform)
run under Xvfb inside `apitrace trace`; each reads
its own framebuffer back into a file before its last swap. The imported trace replayed on llvmpipe
must give that picture exactly (both are llvmpipe: the program drew through GLX on Xvfb), and
softrender's replay must pass the matrix's verdict against llvmpipe's (runner.evaluate: the
default rule, the outputs). Refusals and damaged files are checked through the command line.
"""
from __future__ import annotations

import os
import random
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from conformance import apitrace, cli, runner
from conformance.trace import load, scene_from_file

PROGRAMS = Path(__file__).resolve().parent / "programs"
ROOT = PROGRAMS.parents[1]

TOOLS = ("apitrace", "gcc", "Xvfb")


def _trace(display: str, out: Path, *command: str, api: str = "gl") -> None:
    env = dict(os.environ, DISPLAY=display, PYOPENGL_PLATFORM="glx",
               PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    env.pop("LD_PRELOAD", None)
    done = subprocess.run(["apitrace", "trace", "-a", api, "-o", str(out), *command], env=env,
                          capture_output=True, text=True, timeout=180)
    assert done.returncode == 0 and out.exists(), done.stderr[-2000:]


@pytest.fixture(scope="module")
def xvfb():
    """An Xvfb display of this module's own, at a random number well away from the ones other
    runs on this machine use (they may share its abstract socket names), that a client has opened."""
    missing = [tool for tool in TOOLS if not shutil.which(tool)]
    if missing:
        pytest.skip(f"needs {', '.join(missing)} (apitrace, gcc with freeglut3-dev, Xvfb: "
                    "`bash run.sh setup` installs them)")
    for number in random.Random().sample(range(300, 900), 8):
        if os.path.exists(f"/tmp/.X{number}-lock") or os.path.exists(f"/tmp/.X11-unix/X{number}"):
            continue
        server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "320x240x24", "-nolisten", "tcp"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if _display_opens(f":{number}", server):
            yield f":{number}"
            server.terminate()
            server.wait(10)
            return
        server.kill()
        server.wait(10)
    pytest.fail("no Xvfb display could be opened in 8 tries")


def _display_opens(display: str, server: subprocess.Popen) -> bool:
    import ctypes
    xlib = ctypes.CDLL("libX11.so.6")
    xlib.XOpenDisplay.restype = ctypes.c_void_p
    xlib.XCloseDisplay.argtypes = [ctypes.c_void_p]
    for _ in range(100):
        if server.poll() is not None:
            return False
        connection = xlib.XOpenDisplay(display.encode())
        if connection:
            xlib.XCloseDisplay(connection)
            return True
        time.sleep(0.1)
    return False


@pytest.fixture(scope="module")
def traced(xvfb, tmp_path_factory):
    """The programs' traces and their own pictures: {name: (trace, picture, (width, height))}."""
    tmp = tmp_path_factory.mktemp("apitrace")
    binary = tmp / "apitrace_glut"
    built = subprocess.run(["gcc", "-O1", "-o", str(binary), str(PROGRAMS / "apitrace_glut.c"), "-lglut", "-lGL"],
                           capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    _trace(xvfb, tmp / "glut.trace", str(binary), str(tmp / "glut.rgba"))
    _trace(xvfb, tmp / "arrayelement.trace", str(binary), str(tmp / "arrayelement.rgba"), "arrayelement")
    egl = tmp / "apitrace_egl"
    built = subprocess.run(["gcc", "-O1", "-o", str(egl), str(PROGRAMS / "apitrace_egl.c"), "-lEGL", "-lGL"],
                           capture_output=True, text=True)
    assert built.returncode == 0, built.stderr
    _trace(xvfb, tmp / "egl.trace", str(egl), str(tmp / "egl.rgba"), api="egl")
    _trace(xvfb, tmp / "pyopengl.trace", sys.executable, "-m", "conformance.apitrace_pyopengl",
           str(PROGRAMS / "apitrace_pyopengl.py"), str(tmp / "pyopengl.rgba"))
    return {"glut": (tmp / "glut.trace", tmp / "glut.rgba", (64, 48)),
            "arrayelement": (tmp / "arrayelement.trace", None, None),
            "egl": (tmp / "egl.trace", tmp / "egl.rgba", (40, 30)),
            "pyopengl": (tmp / "pyopengl.trace", tmp / "pyopengl.rgba", (48, 40))}


def _compare(pool, trace_path: Path, picture: Path, size: tuple[int, int]):
    """Replay on the engine under test and llvmpipe; the matrix's verdict and llvmpipe's colour."""
    scene = scene_from_file(trace_path)
    result = runner.SceneResult(scene, trace_path, test_engine=runner.test_engine_from_env())
    for engine in (result.test_engine, runner.REFERENCE):
        result.runs[engine] = runner.render(pool, engine, trace_path, trace_path.with_suffix(f".{engine}.npz"))
    runner.evaluate(result, load(trace_path))
    width, height = size
    own = np.fromfile(picture, dtype=np.uint8).reshape(height, width, 4)
    return result, own


@pytest.mark.parametrize("program", ["glut", "pyopengl", "egl"])
def test_traced_program_replays_as_it_drew(traced, pool, tmp_path, program):
    source, picture, size = traced[program]
    out = tmp_path / f"{program}.jsonl"
    assert cli.main(["import-apitrace", str(source), "--out", str(out)]) == 0
    result, own = _compare(pool, out, picture, size)
    reference = result.runs[runner.REFERENCE]
    assert reference.ok, reference.error
    # the program's own glReadPixels, against llvmpipe replaying the imported calls: identical
    assert reference.color.shape == own.shape
    assert np.array_equal(reference.color, own), np.abs(reference.color.astype(int) - own).max()
    assert result.passed, result.reasons
    assert result.outputs_match


def test_c_trace_keeps_frames_arrays_and_display_lists(traced):
    imported = apitrace.import_trace(traced["glut"][0])
    trace = imported.trace
    names = [name for name, _ in trace.calls]
    assert (trace.width, trace.height) == (64, 48)
    assert trace.framebuffer == {"alpha": 0, "depth": 24, "stencil": 0, "accum": 0}   # GLUT_DEPTH, no alpha
    assert imported.double_buffer
    assert len(imported.frames) == 2 and trace.frame_from == imported.frames[1]
    assert not any(name.startswith("glX") for name in names)
    assert names.count("glNewList") == 1 and names.count("glCallList") == 2
    # the interleaved normals and positions (stride 24) arrive as packed arrays of 4 elements
    normals = [args[-1] for name, args in trace.calls if name == "glNormalPointer"]
    vertices = [args[-1] for name, args in trace.calls if name == "glVertexPointer"]
    assert all(name not in ("glNormalPointer", "glVertexPointer") or args[-2] == 0 for name, args in trace.calls)
    assert normals[0].dtype == np.float32 and normals[0][:, 0].tolist() == pytest.approx([0, 0, 0.3, -0.3])
    assert vertices[1].shape == (4, 3) and vertices[1][:, 2].tolist() == pytest.approx([-0.3] * 4)
    # glGetFloatv keeps its input only: the engines answer it
    assert [args for name, args in trace.calls if name == "glGetFloatv"] == [(0x0BA6,), (0x0BA6,)]

    egl = apitrace.import_trace(traced["egl"][0])
    assert (egl.trace.width, egl.trace.height) == (40, 30) and not egl.double_buffer
    assert egl.trace.framebuffer == {"alpha": 0, "depth": 24, "stencil": 8, "accum": 0}

    first = apitrace.import_trace(traced["glut"][0], frames=(0, 0)).trace
    assert len(first.calls) == imported.frames[1] and first.frame_from == 0
    with pytest.raises(apitrace.ApitraceError, match="has 2 frame"):
        apitrace.import_trace(traced["glut"][0], frames=(2, 2))


def test_run_takes_an_imported_trace_as_a_scene(traced, tmp_path):
    out = tmp_path / "glut.jsonl"
    apitrace.import_trace(traced["glut"][0]).trace.save(out)
    scene = scene_from_file(out)
    recorded = runner.record_scene(scene)
    assert (scene.feature, scene.width, scene.height) == ("apitrace", 64, 48)
    assert recorded.frame_from == load(out).frame_from > 0 and len(recorded.calls) == len(load(out).calls)


def test_glarrayelement_with_client_arrays_is_refused(traced, tmp_path, capsys):
    source = traced["arrayelement"][0]
    assert cli.main(["import-apitrace", str(source), "--out", str(tmp_path / "x.jsonl")]) == 2
    message = capsys.readouterr().err.strip()
    assert len(message.splitlines()) == 1
    assert str(source) in message and "glArrayElement" in message and "records no array data" in message
    assert not (tmp_path / "x.jsonl").exists()


@pytest.mark.parametrize("damage", ["truncated", "garbage", "empty", "missing"])
def test_damaged_apitrace_file_gets_one_line_naming_it(traced, tmp_path, capsys, damage):
    data = traced["glut"][0].read_bytes()
    bad = tmp_path / f"{damage}.trace"
    if damage == "truncated":
        bad.write_bytes(data[: len(data) // 2])
    elif damage == "garbage":
        bad.write_bytes(bytes(range(256)) * 4)
    elif damage == "empty":
        bad.write_bytes(b"")
    assert cli.main(["import-apitrace", str(bad), "--out", str(tmp_path / "x.jsonl")]) == 2
    message = capsys.readouterr().err.strip()
    assert len(message.splitlines()) == 1 and message.startswith(f"error: {bad}: "), message
    assert {"truncated": "truncated", "garbage": "not a readable apitrace file",
            "empty": "not an apitrace trace", "missing": "no such file"}[damage] in message


# -- the conversion alone, on calls as `apitrace pickle` writes them (no apitrace needed) --------

def _converted(*records):
    converter = apitrace._Converter(Path("hand.trace"))
    for number, (name, args, flags) in enumerate(records):
        converter.add(apitrace.Call(number, name, args, None, flags))
    return converter.calls


def test_strided_blob_becomes_packed_rows_and_lists_decode_by_type():
    floats = np.arange(12, dtype=np.float32)           # records of 4 floats, the first 2 a position
    blob = floats.tobytes()[: 4 * 4 * 2 + 8]           # apitrace stops after the last element read
    calls = _converted(("glVertexPointer", [("size", 2), ("type", 0x1406), ("stride", 16), ("pointer", blob)], 1),
                       ("glCallLists", [("n", 2), ("type", 0x1407), ("lists", bytes([1, 2, 0, 3]))], 0),
                       ("glCallLists", [("n", 3), ("type", 0x1401), ("lists", bytes([4, 5, 6]))], 0))
    name, (size, gl_type, stride, rows) = calls[0]
    assert (name, size, stride) == ("glVertexPointer", 2, 0)
    assert rows.tolist() == [[0, 1], [4, 5], [8, 9]]
    assert calls[1][1][0].tolist() == [258, 3] and calls[2][1][0].tolist() == [4, 5, 6]


def test_pickle_stream_may_name_no_other_global(tmp_path):
    import pickle

    class Evil:
        def __reduce__(self):
            return (os.system, ("true",))
    stream = pickle.dumps((0, "glFlush", [("x", Evil())], None, 0), protocol=3)
    with pytest.raises(apitrace.ApitraceError, match="cannot read"):
        list(apitrace._unpickle(tmp_path / "evil.trace", stream))


def test_run_refuses_a_damaged_trace_file_in_one_line(tmp_path, capsys):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"format": "softrender-trace", "version": 1, "width": 8, "height": 8}\n{"call": \n')
    assert cli.main(["run", "--trace", str(bad), "--out", str(tmp_path / "report")]) == 2
    message = capsys.readouterr().err.strip()
    assert message == f"error: {bad}:2: not JSON: Expecting value (call 0; a truncated file?)"


def test_null_data_pointer_is_none():
    """apitrace pickles NULL as a plain 0: gluBuild2DMipmaps' proxy glTexImage2D(..., NULL)."""
    proxy = [("target", 0x8064), ("level", 1), ("internalformat", 3), ("width", 32), ("height", 32),
             ("border", 0), ("format", 0x1908), ("type", 0x1401), ("pixels", 0)]
    (name, args), = _converted(("glTexImage2D", proxy, 0))
    assert args[-1] is None and args[5] == 0
