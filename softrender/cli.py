"""`python -m softrender run PROGRAM.py [ARGS] [options]`: run an unmodified GLUT program.

Options (anywhere after `run`; everything after `--` goes to the program):
  --frames N        frames to record before stopping (default 5)
  --size WxH        force the window size (default: what the program asks for)
  --out DIR         where the PNG frames (and the --compare report) go (default softrender-run)
  --engine E        softrender (default), llvmpipe or softpipe
  --time-limit S    seconds the program may run, whatever it does (default 120)
  --compare         also run it on Mesa (llvmpipe) and write DIR/index.html comparing the frames
  --window          run it on screen (Tk), with keyboard, mouse and reshape events
Exit status: 0 when the run (and the comparison) succeeded, 1 otherwise, 2 for bad usage.
"""
from __future__ import annotations

import sys
from pathlib import Path

VALUE_OPTIONS = ("--frames", "--size", "--out", "--engine", "--time-limit")
FLAG_OPTIONS = ("--compare", "--window")


def split_arguments(argv: list[str]) -> tuple[dict, str | None, list[str]]:
    """(options, program, program arguments): our options may come anywhere; the first other
    word is the program; `--` passes the rest to the program untouched."""
    options, program, rest = {}, None, []
    i = 0
    while i < len(argv):
        word = argv[i]
        if word == "--":
            rest += argv[i + 1:]
            break
        name, eq, value = word.partition("=")
        if name in VALUE_OPTIONS:
            if not eq:
                if i + 1 >= len(argv):
                    raise SystemExit(f"softrender run: {name} needs a value")
                value, i = argv[i + 1], i + 1
            options[name[2:].replace("-", "_")] = value
        elif word in FLAG_OPTIONS:
            options[word[2:]] = True
        elif program is None:
            program = word
        else:
            rest.append(word)
        i += 1
    return options, program, rest


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help", "help"):
        print(__doc__)
        return 0 if argv else 2
    command, argv = argv[0], argv[1:]
    if command == "run-child":
        from .glut_runtime import child_main
        return child_main(argv)
    if command != "run":
        print(f"softrender: unknown command {command!r} (try: python -m softrender run PROGRAM.py)",
              file=sys.stderr)
        return 2
    return run_command(argv)


def entry() -> None:
    """The `softrender` console command."""
    sys.exit(main(sys.argv[1:]))


def run_command(argv: list[str]) -> int:
    from .glut_runtime import ENGINE_NAMES, parse_size, run_program
    try:
        options, program, args = split_arguments(argv)
        frames = int(options.get("frames", 5))
        size = parse_size(options["size"]) if "size" in options else None
        time_limit = float(options.get("time_limit", 120.0))
    except (ValueError, TypeError) as exc:
        print(f"softrender run: {exc}", file=sys.stderr)
        return 2
    engine = options.get("engine", "softrender")
    if program is None or engine not in ENGINE_NAMES or frames < 1:
        print("usage: python -m softrender run PROGRAM.py [ARGS] [--frames N] [--size WxH] "
              f"[--out DIR] [--engine {'|'.join(ENGINE_NAMES)}] [--compare] [--window]",
              file=sys.stderr)
        return 2
    if not Path(program).is_file():
        print(f"softrender run: no such program {program!r}", file=sys.stderr)
        return 2
    if options.get("window"):
        from .glut_window import run_in_window
        return run_in_window(program, args, size=size)
    out = Path(options.get("out", "softrender-run"))
    run = run_program(program, args, frames=frames, size=size, engine=engine, time_limit=time_limit)
    write_frames(run.frames, out / engine)
    print(f"{engine}: {len(run.frames)} frame(s) -> {out / engine}; {run.status}: {run.message}")
    if run.status != "ok" and run.output.strip():
        print(run.output.strip()[-1500:], file=sys.stderr)
    if not options.get("compare"):
        return 0 if run.ok else 1
    reference = run_program(program, args, frames=frames, size=size, engine="llvmpipe",
                            time_limit=time_limit)
    write_frames(reference.frames, out / "llvmpipe")
    print(f"llvmpipe: {len(reference.frames)} frame(s); {reference.status}: {reference.message}")
    from conformance.program_compare import compare_runs, write_report
    comparison = compare_runs(run, reference)
    write_report(Path(program).name, run, reference, comparison, out)
    print(comparison.summary_line() + f"; report: {out / 'index.html'}")
    return 0 if run.ok and reference.ok and comparison.passed else 1


def write_frames(frames, directory: Path) -> None:
    from conformance.report import save_png
    directory.mkdir(parents=True, exist_ok=True)
    for old in directory.glob("frame_*.png"):
        old.unlink()
    for index, image in enumerate(frames):
        save_png(image, directory / f"frame_{index:03d}.png")
