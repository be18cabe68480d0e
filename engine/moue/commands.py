"""The subcommands of the CLI (argument parsing is in cli.py)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from moue.errors import MoueError, Problem


def dispatch(args) -> int:
    name = args.command if args.command != "kb" else f"kb_{(args.kb_command or 'help').replace('-', '_')}"
    fn = globals().get(f"cmd_{name}")
    if fn is None:
        print(f"moue: unknown command '{name}'; see moue --help", file=sys.stderr)
        return 2
    return fn(args)


def _prefix(problems, kb_arg):
    """Show KB problems relative to the folder the user named (clickable paths)."""
    if kb_arg is None:
        return problems
    out = []
    for p in problems:
        path = p.path if Path(p.path).is_absolute() else str(Path(kb_arg) / p.path)
        out.append(Problem(path, p.line, p.col, p.code, p.message))
    return out


def load(args):
    from moue.kb.load import cached_kb
    try:
        return cached_kb(getattr(args, "kb", None))
    except MoueError as exc:
        exc.problems = _prefix(exc.problems, getattr(args, "kb", None))
        raise


def cmd_validate(args) -> int:
    from moue.kb.load import load_kb
    try:
        kb = load_kb(args.kb_dir)
        problems, code = kb.warnings, 0
    except MoueError as exc:
        if exc.exit_code == 2:
            raise
        problems, code = exc.problems, 1
    problems = _prefix(problems, args.kb_dir)
    if args.format == "json":
        print(json.dumps([p.as_dict() for p in problems], indent=2, ensure_ascii=False))
    else:
        for p in problems:
            print(p.render())
        errors = sum(p.severity == "error" for p in problems)
        print(f"moue validate: {errors} error(s), {len(problems) - errors} warning(s)", file=sys.stderr)
    return code


def cmd_schemas(args) -> int:
    from moue.kb.load import default_kb_dir
    from moue.kb.schemas import check_schemas, write_schemas
    out = args.dir or default_kb_dir() / "schemas"
    if args.check:
        stale = check_schemas(out)
        for name in stale:
            print(f"{out / name}: stale (run `moue schemas`)", file=sys.stderr)
        return 1 if stale else 0
    for path in write_schemas(out):
        print(path)
    return 0


def cmd_kb_import_greta(args) -> int:
    from moue.kb.greta import import_greta
    from moue.kb.load import load_manifest_only
    lk = load_manifest_only(args.kb, args.lang)
    out, dropped = import_greta(args.lipdata, lk, args.out, args.emotion)
    print(f"{out}: written ({len(dropped)} symbols not in '{args.lang}' dropped: {', '.join(dropped) or 'none'})")
    return 0


def cmd_kb_import_greta_actions(args) -> int:
    from moue.kb.greta_face import import_actions
    print(f"{import_actions(args.aulibrary, args.out)}: written")
    return 0


def cmd_kb_help(args) -> int:
    print("usage: moue kb {import-greta,import-greta-actions} ...; see moue kb --help", file=sys.stderr)
    return 2


def _run_lips(args, trace=False):
    from moue.lips.run import run_lips
    from moue.speech.timing import read_timing
    kb = load(args)
    utt = read_timing(kb, args.timing, args.lang)
    st = run_lips(kb, utt, emotion=args.emotion or "neutral", tension=args.tension,
                  articulation=args.articulation, fps=args.fps, rate=args.rate, trace=trace)
    return kb, utt, st


def cmd_curves(args) -> int:
    from moue.io.curves import write_curves
    _, _, st = _run_lips(args)
    write_curves(st, args.out, args.format)
    return 0


def cmd_explain(args) -> int:
    from moue.lips.explain import explain
    kb, utt, st = _run_lips(args, trace=True)
    print(explain(kb, utt, st, args.at, args.param))
    return 0
