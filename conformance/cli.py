"""Command line: ``python -m conformance run | clients | replay | bench | fuzz | bisect | import-apitrace | list``.

Exit status: 0 success; 1 a scene failed (run) or the engine failed (replay); 2 bad usage or a
damaged trace file.
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from . import runner

ENGINE_CHOICES = ("softrender", "llvmpipe", "softpipe", "llvmpipe-egl", "softpipe-egl")


class UsageError(Exception):
    """A problem with what was asked for, reported in one line with exit status 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m conformance",
                                     description="softrender against Mesa llvmpipe, scene by scene.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run the conformance matrix and write the HTML report")
    run.add_argument("--feature", action="extend", nargs="+", default=[], metavar="F",
                     help="only scenes of these features")
    run.add_argument("--scene", action="extend", nargs="+", default=[], metavar="S",
                     help="only these scenes")
    run.add_argument("--out", default="report", help="report directory (default: ./report)")
    run.add_argument("--repeat", type=int, default=3,
                     help="timed replays per scene and engine after the compared one (default 3)")
    run.add_argument("--timeout", type=float, default=runner.DEFAULT_TIMEOUT_S,
                     help="seconds one render may take before its worker is stopped")
    run.add_argument("--engine", default=None, choices=ENGINE_CHOICES,
                     help="engine under test (default softrender; softpipe checks the harness alone)")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--bisect", action="store_true",
                     help="for each failing scene, find the first call where the engines part (into the report)")
    run.add_argument("--cluster", default=None, metavar="ADDRESS",
                     help="render on the Dask scheduler at ADDRESS (tcp://host:8786) instead of local workers")
    run.add_argument("--sweep", action="store_true",
                     help="also render every scene under each of softrender's speed/accuracy settings: "
                          "the report's speed-against-error chart")
    run.add_argument("--sweep-settings", nargs="+", default=None, metavar="NAME",
                     help="only these sweep settings (default all; exact is always included)")
    run.add_argument("--trace", action="extend", nargs="+", default=[], metavar="FILE",
                     help="trace files (.jsonl: an imported apitrace, a replay's input) run as scenes "
                          "with the default rule; alone, only these")
    run.add_argument("--keep-arrays", action="store_true",
                     help="keep every scene's colour and depth arrays in DIR/raw (default: failing scenes only)")

    clients = sub.add_parser("clients", help="run PyOpenGL-Demo's GLUT programs on softrender and Mesa: "
                             "DIR/clients.html")
    clients.add_argument("program", nargs="*", help="programs (paths under OpenGL_Demo/; default: all)")
    clients.add_argument("--out", default="report", help="report directory (default: ./report)")
    clients.add_argument("--timeout", type=float, default=None,
                         help="seconds one program may run on one engine before it is stopped")
    clients.add_argument("--list", action="store_true", help="list the programs and what each is expected to need")

    replay = sub.add_parser("replay", help="replay one trace on one engine and write a PNG")
    replay.add_argument("trace", help="a trace file (.jsonl or .jsonl.gz)")
    replay.add_argument("--engine", default="softrender", choices=ENGINE_CHOICES)
    replay.add_argument("--out", required=True, help="PNG file to write (upright)")
    replay.add_argument("--scale", type=int, default=1, help="enlarge by this whole factor (nearest)")
    replay.add_argument("--outputs", action="store_true",
                        help="print the query results and errors as JSON lines")
    replay.add_argument("--timeout", type=float, default=runner.DEFAULT_TIMEOUT_S)

    bench = sub.add_parser("bench", help="time steady-state frames of softrender, llvmpipe, softpipe")
    bench.add_argument("--out", default="report", help="directory for bench.json (default: ./report)")
    bench.add_argument("--case", action="extend", nargs="+", default=[], metavar="NAME",
                       help="only these bench cases")
    bench.add_argument("--repeat", type=int, default=None,
                       help="timed frames per engine in each of the 9 rounds (default 5)")
    bench.add_argument("--no-startup", action="store_true",
                       help="skip timing a new process's import and first frame")
    bench.add_argument("--timeout", type=float, default=900.0)

    fuzz = sub.add_parser("fuzz", help="random call sequences on softrender and llvmpipe, compared call by call")
    fuzz.add_argument("--n", type=int, default=100, help="sequences to generate (default 100)")
    fuzz.add_argument("--seed", type=int, default=0, help="run seed: sequence i is a function of (seed, i)")
    fuzz.add_argument("--first", type=int, default=0, help="index of the first sequence (default 0)")
    fuzz.add_argument("--out", default="fuzz", help="directory for fuzz.json and reproducers (default ./fuzz)")
    fuzz.add_argument("--shrink", action=argparse.BooleanOptionalAction, default=True,
                      help="shrink one sequence per mismatch class to a minimal reproducer (default on)")
    fuzz.add_argument("--shrink-budget", type=int, default=None, metavar="N",
                      help="candidate sequences tried per shrink (default 250)")
    fuzz.add_argument("--examples", type=int, default=1, metavar="K",
                      help="shrink up to K sequences of each class, keeping the distinct reductions (default 1)")
    fuzz.add_argument("--engine", default=None, choices=ENGINE_CHOICES,
                      help="engine under test (default softrender; softpipe checks the fuzzer with Mesa alone)")
    fuzz.add_argument("--timeout", type=float, default=None, metavar="S",
                      help="seconds a softrender replay may take before it counts as a hang (default 300: "
                           "a cold kernel cache compiles inside the first renders)")
    fuzz.add_argument("--jobs", type=int, default=1, metavar="J",
                      help="worker processes per engine, sequences compared in parallel (default 1)")

    add_bisect_parser(sub)
    imported = sub.add_parser("import-apitrace", help="convert an apitrace trace of any OpenGL program "
                              "into a trace that replay and run take")
    imported.add_argument("apitrace", help="a .trace file written by `apitrace trace`")
    imported.add_argument("--frames", default=None, metavar="A-B",
                          help="keep the calls up to the end of frame B and time frames A..B "
                               "(0-based; default: all frames, the last timed)")
    imported.add_argument("--out", required=True, help="the .jsonl trace to write")

    sub.add_parser("list", help="list the scenes by feature")
    return parser


def add_bisect_parser(sub) -> None:
    from .bisect import DEFAULT_CHECKPOINTS, TIMEOUT_S

    bisect = sub.add_parser("bisect", help="find the first call after which two engines differ")
    bisect.add_argument("trace", help="a .jsonl trace file")
    bisect.add_argument("--engine", default="softrender", choices=ENGINE_CHOICES, help="default softrender")
    bisect.add_argument("--against", default="llvmpipe", choices=ENGINE_CHOICES, help="default llvmpipe")
    bisect.add_argument("--tolerance", type=int, default=0,
                        help="colour channel differences up to this count as agreement (default 0)")
    bisect.add_argument("--depth-tolerance", type=int, default=0, metavar="UNITS",
                        help="depth differences (24-bit units) up to this count as agreement (default 0)")
    bisect.add_argument("--ignore", action="append", default=[], choices=("colour", "depth", "stencil"),
                        help="leave a buffer out of the comparison (repeatable)")
    bisect.add_argument("--checkpoints", type=int, default=DEFAULT_CHECKPOINTS, metavar="K",
                        help="framebuffer reads per replay while narrowing the window, at least 2 (default 16)")
    bisect.add_argument("--out", default="bisect", help="directory for the PNGs and bisect.json (default ./bisect)")
    bisect.add_argument("--timeout", type=float, default=TIMEOUT_S, help="seconds one prefix replay may take")


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            return cmd_run(args)
        if args.command == "clients":
            return cmd_clients(args)
        if args.command == "replay":
            return cmd_replay(args)
        if args.command == "bench":
            from . import bench
            return bench.main(args)
        if args.command == "fuzz":
            return cmd_fuzz(args)
        if args.command == "bisect":
            from . import bisect
            return bisect.main(args)
        if args.command == "import-apitrace":
            return cmd_import_apitrace(args)
        if args.command == "list":
            return cmd_list(args)
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    parser.error(f"unknown command {args.command}")
    return 2


def cmd_clients(args) -> int:
    """Exit status 1 when a program that renders on Mesa does not render the same on softrender."""
    from . import client_report, clients

    if args.list:
        for client in clients.PROGRAMS.values():
            print(f"{client.path:46} {client.expected}")
        return 0
    unknown = [p for p in args.program if p not in clients.PROGRAMS]
    if unknown:
        raise UsageError(f"unknown programs {', '.join(unknown)} (see --list)")
    if not clients.demo_available():
        print(f"PyOpenGL-Demo {clients.DEMO_VERSION} is not at {clients.demo_dir()}: run `bash run.sh setup` "
              "to fetch it (or set SOFTRENDER_DEMO_DIR); every program is reported as not available",
              file=sys.stderr)
    timeout = args.timeout or clients.DEFAULT_TIMEOUT_S
    results = clients.run_suite(args.program or None, timeout,
                                progress=lambda r: print(f"  {r.client.path}: {r.verdict}", file=sys.stderr))
    print(client_report.table(results))
    print(f"report: {client_report.write(results, args.out)}")
    return 1 if any(r.failed for r in results) else 0


def select_scenes(features: list[str], names: list[str]):
    from .scenes import all_scenes, select

    everything = all_scenes()
    known_features = sorted({s.feature for s in everything})
    known_names = {s.name for s in everything}
    unknown = [f for f in features if f not in known_features]
    if unknown:
        raise UsageError(f"unknown feature(s) {', '.join(unknown)}; known: {', '.join(known_features) or 'none'}")
    unknown = [n for n in names if n not in known_names]
    if unknown:
        raise UsageError(f"unknown scene(s) {', '.join(unknown)}; `python -m conformance list` shows them")
    chosen = select(features or None, names or None)
    if not chosen:
        raise UsageError("no scenes selected" if everything else "no scenes are registered")
    return chosen


def trace_scenes(paths: list[str]):
    from .trace import TraceError, scene_from_file
    try:
        return [scene_from_file(path) for path in paths]
    except TraceError as exc:
        raise UsageError(str(exc)) from None


def cmd_run(args) -> int:
    from . import report

    chosen = select_scenes(args.feature, args.scene) if args.feature or args.scene or not args.trace else []
    scenes = chosen + trace_scenes(args.trace)
    test_engine = args.engine or runner.test_engine_from_env()
    settings = _sweep_settings(args, test_engine)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    engines = runner.pool_engines(test_engine)
    where = f" (cluster {args.cluster})" if args.cluster else ""
    print(f"{len(scenes)} scenes on {', '.join(engines)}{where} -> {out}/index.html", file=sys.stderr)
    try:
        pool = runner.open_pool(engines, args.timeout, runner.matrix_workers(), args.cluster)
    except (OSError, RuntimeError) as exc:      # no scheduler there, or Dask missing
        raise UsageError(f"cannot use the cluster at {args.cluster}: {exc}") from None
    with pool:
        results = runner.run_matrix(scenes, out, pool, test_engine=test_engine, repeat=max(0, args.repeat),
                                    progress=not args.no_progress, keep_arrays=args.keep_arrays)
        if args.bisect:
            from .bisect import bisect_failing
            bisect_failing(results, pool, out)
        swept = None
        if settings is not None:
            from . import sweep
            swept = sweep.run_sweep(results, out, pool, settings, max(1, args.repeat),
                                    progress=None if args.no_progress else lambda m: print(m, file=sys.stderr))
    elapsed = time.perf_counter() - started
    data = report.write_report(results, out, {"elapsed_s": round(elapsed, 1), "cluster": args.cluster,
                                              "command": " ".join(["python -m conformance"] + sys.argv[1:])},
                               sweep=swept)
    mesa = data["mesa"]
    print(f"reference: {mesa.get('renderer')}, Mesa {mesa.get('version')}")
    print(report.table(results))
    if swept is not None:
        from . import sweep_report
        print("\nspeed against error (time ratio to llvmpipe, error against its picture):")
        print(sweep_report.text(swept))
    print(f"\nreport: {out / 'index.html'}  ({elapsed:.0f} s; {report.size_text(report.report_size(out))})")
    return 0 if all(r.passed for r in results) else 1


def _sweep_settings(args, test_engine: str) -> dict | None:
    """The sweep's settings, or None without --sweep."""
    if not args.sweep:
        if args.sweep_settings:
            raise UsageError("--sweep-settings needs --sweep")
        return None
    if test_engine != runner.TEST_ENGINE:
        raise UsageError(f"--sweep sweeps softrender's settings; the engine under test is {test_engine}")
    if args.repeat < 1:
        raise UsageError("--sweep times every setting: --repeat must be at least 1")
    from . import sweep
    try:
        return sweep.choose(args.sweep_settings)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def cmd_replay(args) -> int:
    from . import report
    from .trace import TraceError, load

    try:
        trace = load(args.trace)
    except TraceError as exc:
        raise UsageError(str(exc)) from None
    if args.scale < 1:
        raise UsageError("--scale must be a whole number of at least 1")
    with tempfile.TemporaryDirectory(prefix="conformance-replay-") as tmp:
        npz = Path(tmp) / "replay.npz"
        with runner.open_pool([args.engine], args.timeout) as pool:
            run = runner.render(pool, args.engine, Path(args.trace).resolve(), npz, 0)
    if not run.ok:
        print(f"error: {args.engine} failed on {args.trace}: {run.error}", file=sys.stderr)
        return 1
    report.save_png(run.color, args.out, args.scale)
    if args.outputs:
        for record in run.outputs:
            print(json.dumps(record))
    print(f"{args.out}: {trace.width}x{trace.height} from {args.engine}, {len(trace.calls)} calls, "
          f"{len(run.outputs)} outputs")
    return 0


def cmd_fuzz(args) -> int:
    """Exit status 0 when every sequence agrees with llvmpipe, 1 when some differ."""
    from . import fuzz
    from .pool import EnginePool

    if args.n < 0 or args.first < 0:
        raise UsageError("--n and --first must not be negative")
    if args.jobs < 1:
        raise UsageError("--jobs must be at least 1")
    if args.timeout is not None:
        if not args.timeout > 0:
            raise UsageError("--timeout must be positive")
        fuzz.TEST_TIMEOUT_S = args.timeout
    budget = fuzz.SHRINK_EVALUATIONS if args.shrink_budget is None else args.shrink_budget
    if budget < 0:
        raise UsageError("--shrink-budget must not be negative")
    test_engine = args.engine or runner.test_engine_from_env()
    if test_engine == runner.REFERENCE:
        raise UsageError(f"the engine under test cannot be the reference ({runner.REFERENCE})")
    print(f"{args.n} sequences, seed {args.seed}, {test_engine} against {runner.REFERENCE}, {args.jobs} "
          f"worker(s) each -> {args.out}/fuzz.json", file=sys.stderr)
    sequences = ((i, fuzz.generate(args.seed, i)) for i in range(args.first, args.first + args.n))
    with EnginePool([test_engine, runner.REFERENCE], timeout_s=fuzz.TEST_TIMEOUT_S,
                    workers_per_engine=args.jobs) as pool:
        summary = fuzz.fuzz(pool, args.out, seed=args.seed, shrink_classes=args.shrink, test_engine=test_engine,
                            sequences=sequences, total=args.n, shrink_budget=budget, progress=True,
                            examples=max(1, args.examples))
    print(fuzz.table(summary))
    print(f"\nsummary: {Path(args.out) / 'fuzz.json'}")
    return 0 if summary["mismatching"] == 0 and not summary["internal_exceptions"] else 1


def cmd_import_apitrace(args) -> int:
    from .apitrace import import_trace, parse_frames
    from .trace import TraceError

    try:
        imported = import_trace(args.apitrace, parse_frames(args.frames))
    except (TraceError, ValueError) as exc:
        raise UsageError(str(exc)) from None
    trace = imported.trace
    trace.save(args.out)
    dropped = sum(imported.dropped.values())
    print(f"{args.out}: {len(trace.calls)} calls, {len(imported.frames)} frame(s) "
          f"(timed from call {trace.frame_from}), {trace.width}x{trace.height}, framebuffer "
          f"{trace.framebuffer}; {dropped} calls of the file dropped (window system, apitrace's own, "
          f"glGetString)")
    return 0


def cmd_list(args) -> int:
    from .scenes import all_scenes

    by_feature: dict[str, list] = {}
    for s in all_scenes():
        by_feature.setdefault(s.feature, []).append(s)
    for feature in sorted(by_feature):
        print(f"{feature}:")
        for s in by_feature[feature]:
            print(f"  {s.name}  {s.width}x{s.height}  {s.description.splitlines()[0] if s.description else ''}".rstrip())
    return 0
