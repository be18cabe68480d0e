"""The `moue` command line. Every user-facing failure is a located message and a non-zero exit code:
1 = invalid input or knowledge base (a missing input file included), 2 = usage error or an output that
cannot be written (docs/errors.md lists them all). No tracebacks for bad input."""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path

from moue import __version__
from moue.errors import MoueError
from moue.limits import SPEECH

EPILOG = ("Many documents at once: `moue batch MANIFEST -o DIR`. Docs: `moue docs` lists the installed documents "
          "(apml, avatars, batch, errors, new-language, rules, workspace); `moue docs TOPIC` prints one.")


def nonnegative(text: str) -> float:
    x = float(text)
    if not (x >= 0 and x < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, not {text!r}")
    return x


def path_arg(text: str) -> Path:
    """A file or folder name; an empty one ('-o ""') is refused, never read as the current folder."""
    if text == "":
        raise argparse.ArgumentTypeError("an empty name; give a file or folder")
    return Path(text)


def positive(text: str) -> float:
    """A number > 0 (frames per second, phones per second)."""
    try:
        x = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'") from None
    from moue.limits import MAX_FPS
    if not 0 < x <= MAX_FPS:
        raise argparse.ArgumentTypeError(f"must be above 0 (and at most {MAX_FPS:g}), got {text}")
    return x


def _kb_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--kb", metavar="KB_DIR", type=path_arg, default=None,
                   help="knowledge base folder (default: $MOUE_KB, else the nearest workspace moue.yaml upward, "
                        "else the one shipped with moue)")


_NAMES: list = []


def _kb_names() -> tuple[str, str]:
    """(languages, emotions) of the KB the commands would use, for --help only (a glance at its files),
    read once per process (five subcommands show them) with libyaml where PyYAML has it."""
    import sys as _sys
    argv = Parser.argv or _sys.argv[1:]
    if not any(a in ("-h", "--help") for a in argv) or argv[0].startswith("-"):
        return "", ""          # `moue --help` lists the commands: no KB file is read (issue 32, warm --help)
    if not _NAMES:
        _NAMES.append(_read_kb_names())
    return _NAMES[0]


def _read_kb_names() -> tuple[str, str]:
    try:
        import yaml
        from moue.kb.load.kbase import default_kb_dir
        from moue.kb.load.workspace import discover
        root = discover(None)[0] or default_kb_dir()
        langs = ", ".join(sorted(p.parent.name for p in (root / "rules").glob("*/language.yaml")))
        loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
        emotions = ", ".join(yaml.load((root / "rules" / "emotions.yaml").read_text(), Loader=loader)["emotions"])
        return f" (this KB: {langs})", f" (this KB: {emotions})"
    except Exception:                  # help must print, whatever the KB holds
        return "", ""


def _lip_args(p: argparse.ArgumentParser) -> None:
    langs, emotions = _kb_names()
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)"
                   + langs)
    p.add_argument("--fps", type=positive, default=25.0, help="frames per second (default: 25)")
    p.add_argument("--emotion", default=None, help="emotion over the whole utterance: its expression on the "
                   "face (animate, view, render) and on the lips; a pure emotion or a named blend" + emotions)
    p.add_argument("--lip-emotion", default=None, help="the same on the lips alone (the face keeps its tags)")
    p.add_argument("--intensity", type=nonnegative, default=None,
                   help="intensity of --emotion / --lip-emotion (default 1; continuous: 0.5 is the mild blend, "
                   "above 1 exaggerates)")
    p.add_argument("--tension", default=None, help="tension degree: strong | normal | light")
    p.add_argument("--articulation", default=None, help="articulation degree: hyper | medium | hypo")
    p.add_argument("--rate", type=positive, default=None, help="speech rate in phones/s: the built-in and "
                   "Festival timing speak at it and the lips follow (paper §8.1); with --timing, the lips' rate "
                   "(default: measured)")
    _kb_arg(p)


def _behaviour_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--style", default=None, metavar="STYLE",
                   help="the agent's blinks, gaze and head: a style of expressions/styles/ (default: default), a "
                        "style .yaml file, or none")
    p.add_argument("--seed", type=int, default=0, help="the draw of the style's random parts (default: 0; the same "
                   "seed gives the same animation)")


def _timing_args(p: argparse.ArgumentParser, wav_help: str = "with --speech festival or espeak: write the audio here") -> None:
    p.add_argument("--speech", choices=SPEECH, default="builtin",
                   help="timing source for text (default: builtin; festival runs the real synthesiser)")
    p.add_argument("--timing", type=path_arg, default=None, metavar="FILE",
                   help="timed phonemes from a file: TSV, Praat .TextGrid, MBROLA .pho, HTK or xlabel .lab")
    p.add_argument("--tier", default=None, help="TextGrid tier (default: phones/phonemes/segments)")
    p.add_argument("--alphabet", default=None, help="symbols of the timing file are in this alphabet of "
                   "the language's symbols.yaml (ipa, sampa, ...)")
    p.add_argument("--wav", type=path_arg, default=None, help=wav_help)


class Parser(argparse.ArgumentParser):
    """argparse with a did-you-mean for unknown options (`--emotions` -> `--emotion`)."""

    def error(self, message: str):
        import difflib
        import re
        m = re.search(r"unrecognized arguments: (\S+)", message)
        if m and m.group(1).startswith("--"):
            parser = self                                  # the options of the command that was given
            argv = getattr(Parser, "argv", None) or sys.argv[1:]
            for sub in self._actions:
                if isinstance(sub, argparse._SubParsersAction):
                    name = next((a for a in argv if a in sub.choices), None)
                    if name is not None:
                        parser = sub.choices[name]
                        inner = next((a for a in parser._actions if isinstance(a, argparse._SubParsersAction)),
                                     None)
                        if inner is not None:
                            parser = inner.choices.get(next((a for a in argv if a in inner.choices), ""), parser)
            options = sorted({o for a in parser._actions for o in a.option_strings if o.startswith("--")})
            close = difflib.get_close_matches(m.group(1).split("=")[0], options, n=1, cutoff=0.6)
            if close:
                message += f"; did you mean {close[0]}?"
        super().error(message)


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(prog="moue", description="APML / text / timed phonemes -> expressive MPEG-4 "
                                 "FAP timeline, from a YAML knowledge base (Bevacqua & Pelachaud 2004).",
                                 epilog=EPILOG)
    ap.add_argument("--version", action="version", version=f"moue {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)

    p = sub.add_parser("init", help="make an editable knowledge-base workspace (a copy of the shipped KB)")
    p.add_argument("dir", type=path_arg, metavar="DIR", help="the workspace folder (created)")
    p.add_argument("--lang", default=None, help="comma-separated languages to copy (default: all)")
    p.add_argument("--force", action="store_true", help="replace files that exist already")

    p = sub.add_parser("docs", help="the installed documents: `moue docs` lists them, `moue docs TOPIC` prints one")
    p.add_argument("topic", nargs="?", default=None)

    p = sub.add_parser("cache", help="moue's caches: where they are and their size; `moue cache clear` empties them")
    p.add_argument("action", nargs="?", choices=["info", "clear"], default="info")

    p = sub.add_parser("test", help="run a knowledge base's golden cases (rules/<lang>/tests/*.tsv)")
    p.add_argument("kb_dir", nargs="?", type=path_arg, default=None, metavar="KB_DIR",
                   help="the KB folder (default: the one the commands use)")
    p.add_argument("--lang", dest="test_lang", default=None, help="only this language's cases")

    p = sub.add_parser("validate", help="check a knowledge base: syntax, schemas, references, lints")
    p.add_argument("kb_dir", nargs="?", type=path_arg, default=None, metavar="KB_DIR",
                   help="the KB folder (default: the one the commands use: $MOUE_KB, the workspace, the shipped)")
    p.add_argument("--format", choices=("text", "json"), default="text")

    p = sub.add_parser("schemas", help="write schemas/*.schema.json from the models (or --check them)")
    p.add_argument("--check", action="store_true", help="exit 1 when the files are stale")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")
    p.add_argument("--dir", type=path_arg, default=None, help="output folder (default: KB's schemas/)")
    _kb_arg(p)

    kb = sub.add_parser("kb", help="knowledge-base tools (import, derive, scaffold)")
    kbs = kb.add_subparsers(dest="kb_command", metavar="KB_COMMAND")
    p = kbs.add_parser("import-greta", help="convert Greta's LipData.xml into a viseme table")
    p.add_argument("lipdata", type=path_arg, help="Greta's LipData.xml (measured lip targets)")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output folder (e.g. visemes/it)")
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)")
    p.add_argument("--emotion", default="neutral")
    _kb_arg(p)
    p = kbs.add_parser("derive-emotions", help="the emotional viseme tables derived from neutral (rules/derive-emotions.yaml) "
                       "when the KB loads: which, and with --write a file to edit by hand")
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)")
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output folder (default: the folder of the neutral table)")
    p.add_argument("--emotion", action="append", default=None, help="only this emotion (repeatable)")
    p.add_argument("--write", action="store_true", help="write the tables (a table on disk takes the derivation's "
                   "place until it is deleted)")
    _kb_arg(p)
    p = kbs.add_parser("map-visemes", help="a language's neutral table built from another's (files.viseme_map) when "
                       "the KB loads: with --write a file to edit by hand")
    p.add_argument("--lang", required=True)
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output folder (default: the neutral table's)")
    p.add_argument("--write", action="store_true", help="write the table (it then takes the mapping's place)")
    _kb_arg(p)
    p = kbs.add_parser("new", help="scaffold a new language from an existing one")
    p.add_argument("lang", help="the new language id")
    p.add_argument("--from", dest="source", default="it", help="the language to start from (default: it)")
    p.add_argument("--name", default=None, help="the language's name")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="the KB folder to write into")
    p.add_argument("--force", action="store_true", help="replace files of the new KB that exist already")
    p.add_argument("--list", action="store_true", help="print the path of every file written (stdout)")
    p.add_argument("--espeak", action="store_true", help="build the language from espeak-ng (inventory, classes, "
                   "hierarchy and viseme map by phonetic features; timing with --speech espeak)")
    p.add_argument("--voice", default=None, help="with --espeak: the espeak-ng voice (default: the language id)")
    p.add_argument("--sample", type=path_arg, default=None, help="with --espeak: a text in the language whose sounds "
                   "make the inventory (default: rules/espeak-samples.yaml)")
    _kb_arg(p)
    p = kbs.add_parser("import-lexicon", help="convert an IPA pronunciation dictionary into files.lexicon (files.lexicon_import)")
    p.add_argument("source", type=path_arg, help="a pronunciation dictionary: gruut lexicon.db, WikiPron TSV "
                   "(word<TAB>IPA), MFA/Kaldi (word phones) or CMUdict")
    p.add_argument("--format", default=None, choices=("gruut", "tsv", "mfa", "cmudict"),
                   help="the dictionary's format (default: from the suffix and the lines)")
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)")
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output file (default: the manifest's files.lexicon)")
    _kb_arg(p)
    p = kbs.add_parser("import-greta-actions", help="convert Greta's aulibrary.xml into actions.yaml")
    p.add_argument("aulibrary", type=path_arg, help="Greta's aulibrary.xml (action units as FAP sets)")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output file")

    p = sub.add_parser("phonemes", help="timed phonemes of a text (built-in model or Festival) or a timing file")
    p.add_argument("text", nargs="?", default=None, help="the text to speak")
    p.add_argument("--file", type=path_arg, default=None, help="read the text from a file (UTF-8)")
    _timing_args(p)
    p.add_argument("--format", choices=("tsv", "json", "textgrid"), default="tsv")
    p.add_argument("--why", action="store_true",
                   help="instead of timing, each word's phones and what gave them (lexicon line, spelling, "
                        "inflection, suffix, prefix, or the rules applied); built-in model only")
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output file (default: stdout)")
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)")
    p.add_argument("--rate", type=positive, default=None, help="speak at this rate, phones/s (paper §8.1; "
                   "built-in and Festival timing)")
    _kb_arg(p)

    p = sub.add_parser("batch", help="many animations: a CSV/JSONL manifest, a folder or a glob -> OUT_DIR "
                       "(parallel, resumable, with a report; docs/batch.md)")
    p.add_argument("manifest", help="a CSV or JSONL manifest of items, a folder, or a quoted glob of input files")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="the output folder")
    p.add_argument("-j", "--jobs", type=int, default=os.cpu_count() or 1,
                   help="worker processes (default: the number of cores)")
    p.add_argument("--backend", choices=("process", "ray"), default="process",
                   help="process: a local pool; ray: Ray tasks (pip install 'moue[ray]')")
    p.add_argument("--ray-address", default=None, help="the Ray cluster (default: $RAY_ADDRESS, else a local one)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    _kb_arg(p)

    p = sub.add_parser("animate", help="APML, text or timed phonemes -> MPEG-4 FAP timeline (.fap, JSON, CSV)")
    p.add_argument("input", nargs="?", type=path_arg, default=None,
                   help="an APML document (or a plain-text file ending in .txt); - reads stdin")
    p.add_argument("--text", default=None, help="animate this plain text instead of a document")
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output file (- for stdout); its extension picks "
                   "the format (default: the input's name with the format's ending, in the current folder)")
    p.add_argument("--format", default=None, metavar="FORMAT",
                   help="fap, json, csv (the FAP timeline), or an avatar format: livelink, arkit, talkinghead, "
                        "oculus, rhubarb, moho, polly (docs/avatars.md); default: from the extension")
    p.add_argument("--dat-fps", type=positive, default=24.0, help="frame rate of a Moho .dat (default: 24)")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")
    _timing_args(p)
    _lip_args(p)
    _behaviour_args(p)

    p = sub.add_parser("convert", help="a .fap stream (moue's or Greta's) -> an avatar format (ARKit, visemes, "
                       "mouth cues)")
    p.add_argument("input", type=path_arg, help="a .fap file, or a Live Link Face CSV (its cues from the lip shapes)")
    p.add_argument("--fps", type=positive, default=25.0, help="frame rate of a Live Link CSV input (default: 25)")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output file (default format: from its extension)")
    p.add_argument("--format", default=None, metavar="FORMAT",
                   help="livelink, arkit, talkinghead, oculus, rhubarb, moho, polly")
    p.add_argument("--dat-fps", type=positive, default=24.0, help="frame rate of a Moho .dat (default: 24)")
    _kb_arg(p)

    for name, what, out_help in (
            ("view", "an HTML player (face, audio, tiers, curves): one self-contained page that opens from disk",
             "output .html (default: the input's name with .html, in the current folder)"),
            ("render", "a video of the face (MP4 or WebM with the audio, or GIF), frame-exact at the FAP rate",
             "output .mp4, .webm or .gif (default: the input's name with .mp4, in the current folder)")):
        p = sub.add_parser(name, help=what, description=what)
        p.add_argument("input", nargs="?", type=path_arg, default=None,
                       help="an APML document, a plain-text file (.txt), any .fap file (moue's or Greta's), or "
                            "moue's JSON / CSV timeline")
        p.add_argument("--text", default=None, help="show this plain text instead of a document")
        p.add_argument("-o", "--out", type=path_arg, default=None, help=out_help)
        _timing_args(p, wav_help="the audio of a .fap or timing input (a WAV); with --speech festival or "
                     "espeak the audio is the synthesiser's")
        _lip_args(p)
        _behaviour_args(p)
        p.add_argument("-q", "--quiet", action="store_true", help="no summary line, no progress bar")
        if name == "view":
            p.add_argument("--3d", dest="three_d", action="store_true",
                           help="moue's 3-D head (three.js, in the page), driven by the ARKit mapping of the FAPs; "
                                "a switch on the page shows the 2-D face")
        if name == "render":
            p.add_argument("--width", type=int, default=480, help="video width in pixels (default: 480)")
            p.add_argument("--no-caption", dest="caption", action="store_false",
                           help="leave out the time and word drawn in the corner")
            p.add_argument("--no-profile", dest="profile", action="store_false",
                           help="leave out the side view of the lips (the face alone, narrower)")

    p = sub.add_parser("curves", help="the 7 labial curves of timed phonemes, per frame")
    p.add_argument("timing", type=path_arg, help="timed phonemes (TSV: SYMBOL<TAB>START<TAB>END, .TextGrid, .pho, .lab)")
    p.add_argument("--tier", default=None)
    p.add_argument("--alphabet", default=None)
    p.add_argument("--format", choices=("csv", "json"), default="csv")
    p.add_argument("-o", "--out", type=path_arg, default=None, help="output file (default: stdout)")
    _lip_args(p)

    p = sub.add_parser("plot", help="lip-opening curves of one or more emotions, like the paper's Fig. 8-9")
    p.add_argument("timing", type=path_arg, help="timed phonemes (TSV, .TextGrid, .pho, .lab)")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output .png or .svg")
    p.add_argument("--emotions", default="neutral", help="comma-separated emotions, one curve each (default: neutral)")
    p.add_argument("--param", default="opening", help="opening (ULH + LLH, default) or one parameter")
    p.add_argument("--title", default=None)
    p.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")
    p.add_argument("--tier", default=None)
    p.add_argument("--alphabet", default=None)
    p.add_argument("--lang", default=None, help="language id (default: the workspace's default_language, else it)")
    p.add_argument("--fps", type=positive, default=100.0, help="sampling of the curves (default: 100)")
    p.add_argument("--tension", default=None)
    p.add_argument("--articulation", default=None)
    p.add_argument("--rate", type=positive, default=None)
    _kb_arg(p)

    p = sub.add_parser("avatar", help="a free 3-D head (glTF binary, CC0) with the ARKit 52 and Oculus viseme "
                       "morph targets of this KB's mappings")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output .glb")
    p.add_argument("--skeleton", action="store_true", help="the head on a standing body's skeleton nodes "
                   "(Mixamo / Ready Player Me bone names), for full-body players such as TalkingHead")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")
    _kb_arg(p)

    p = sub.add_parser("preview", help="a schematic face drawn from a .fap stream: contact sheet or animated GIF")
    p.add_argument("fap", type=path_arg, help="a .fap file (moue's or Greta's), or moue's JSON / CSV timeline")
    p.add_argument("-o", "--out", type=path_arg, required=True, help="output .png/.svg (contact sheet) or .gif")
    p.add_argument("--every", type=int, default=None, help="every Nth frame (default: 1 for GIF, ~32 frames for a sheet)")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary line on stderr")

    p = sub.add_parser("explain", help="which passes and rules produced a frame's value")
    p.add_argument("timing", type=path_arg, help="timed phonemes (TSV, .TextGrid, .pho, .lab), or an APML document "
                   "with --fap / --control")
    p.add_argument("--tier", default=None)
    p.add_argument("--alphabet", default=None)
    p.add_argument("--at", type=float, required=True, metavar="TIME", help="time in seconds")
    p.add_argument("--param", default=None, help="one lip parameter (default: all)")
    p.add_argument("--fap", default=None, help="explain how this FAP (name or number) was composed from the lips "
                   "and the expressions; the input may then be an APML document (built-in timing)")
    p.add_argument("--control", default=None, help="explain an ARKit blendshape (e.g. mouthSmileLeft): its "
                   "mapping terms (expressions/targets/arkit.yaml) and the frame's mouth cue")
    p.add_argument("--speech", choices=SPEECH, default="builtin",
                   help="timing source of an APML document (default: builtin), as in moue animate")
    _lip_args(p)
    _behaviour_args(p)
    return ap


class Terminated(BaseException):
    """SIGTERM / SIGHUP: unwinds like an error, so staged outputs are removed (moue.io.atomic)."""

    def __init__(self, signum: int):
        super().__init__(signum)
        self.signum = signum


def _terminate(signum, frame):
    raise Terminated(signum)


class _WatchedStdout:
    """sys.stdout, noting whether a write to it failed: an OSError with no file name is then stdout's
    (a full disk, /dev/full), else a temporary file's (UN2)."""

    def __init__(self, inner):
        self._inner, self.failed = inner, False

    def write(self, text):
        try:
            return self._inner.write(text)
        except OSError:
            self.failed = True
            raise

    def flush(self):
        try:
            return self._inner.flush()
        except OSError:
            self.failed = True
            raise

    def __getattr__(self, name):
        return getattr(self._inner, name)


def _stdout_done(finished: bool = False) -> int:
    """Flush stdout; a failed write (a full disk, /dev/full) is a located I/O error, not a traceback.
    ``finished``: the command did its work, so the files it wrote are complete: the message says so."""
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        pass
    except OSError as exc:
        from moue.io.atomic import written
        files = written() if finished else []
        done = (f" ({len(files)} file(s) were written, {files[0]}{' ...' if len(files) > 1 else ''}; only the "
                "text on stdout was lost)") if files else ""
        print(f"<stdout>: IN001 cannot write: {exc.strerror or exc}{done}", file=sys.stderr)
        try:                      # nothing left for the interpreter to flush (and fail on) at exit
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError):
            pass
        return 2
    return 0


def _resolve_kb(args) -> None:
    """The command's KB (--kb, $MOUE_KB, the nearest workspace, the shipped one) and default language."""
    if args.command == "init":
        return
    from moue.kb.load.workspace import discover
    attr = "kb_dir" if args.command in ("validate", "test") else "kb"
    if not hasattr(args, attr):
        return
    root, how, manifest = discover(getattr(args, attr), f"moue {args.command}" if attr == "kb_dir" else "--kb")
    setattr(args, attr, root)
    args.kb_how = how
    args.default_language = (manifest or {}).get("default_language", "it")
    if hasattr(args, "lang"):
        args.lang_given = args.lang is not None          # a document's xml:lang applies only when not given
        if args.lang is None:
            args.lang = (manifest or {}).get("default_language", "it")


def main(argv: list[str] | None = None) -> int:
    Parser.argv = argv
    ap = build_parser()
    args = ap.parse_args(argv)
    if args.command is None:
        ap.print_help()
        return 2
    for sig in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, _terminate)
    from moue.heap import keep_freed_memory
    keep_freed_memory()                          # this process is moue's: freed arrays stay for reuse
    from moue.io.atomic import remove_staged
    real_stdout = sys.stdout
    sys.stdout = _WatchedStdout(real_stdout)
    try:
        from moue import commands
        from moue.io.atomic import begin_run
        from moue.limits import check_environment
        begin_run()
        check_environment()
        _resolve_kb(args)
        code = commands.dispatch(args)
        return _stdout_done(finished=code == 0) or code
    except MoueError as exc:
        for p in exc.problems:
            print(p.render(), file=sys.stderr)
        _stdout_done()
        return exc.exit_code
    except BrokenPipeError:
        _stdout_done()
        return 0
    except KeyboardInterrupt:
        return 130
    except Terminated as exc:
        return 128 + exc.signum
    except OSError as exc:          # an output that fails mid-way (stdout to a full disk, ...)
        if os.environ.get("MOUE_DEBUG"):
            raise
        where = getattr(exc, "filename", None)
        import tempfile

        from moue.io.atomic import written
        files = written()
        # no file named: stdout (after the files were committed) or a temporary file (the temp folder
        # full); never "cannot write" alone when the files were written (UN2)
        stdout_ok = not getattr(sys.stdout, "failed", False)
        if where:
            what = f"{where}: IN001 {exc.strerror or exc}"
        elif not stdout_ok:
            what = f"<stdout>: IN001 cannot write: {exc.strerror or exc}" + (
                f" ({len(files)} file(s) were written, {files[0]}{' ...' if len(files) > 1 else ''}; only the text "
                "on stdout was lost)" if files else "")
        else:
            what = (f"moue: IN001 cannot write: {exc.strerror or exc} (a temporary file in {tempfile.gettempdir()}?); "
                    "nothing was written")
        print(what, file=sys.stderr)
        _stdout_done()
        return 2
    except Exception as exc:  # a bug in moue, not in the input: say so in one line
        if os.environ.get("MOUE_DEBUG"):
            raise
        print(f"moue: internal error: {type(exc).__name__}: {exc} (a bug in moue; please report it with the "
              "command line; MOUE_DEBUG=1 shows the traceback)", file=sys.stderr)
        return 70
    finally:
        remove_staged()
        sys.stdout = real_stdout
        from moue.io.atomic import begin_run
        begin_run()                 # what this run read protects nothing after it (in-process callers)


if __name__ == "__main__":
    raise SystemExit(main())
