"""The subcommands of the CLI (argument parsing is in cli.py)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from moue.app import SPEAKERS, job_from_args, lip_emotion, load, output_data
from moue.app import relative_to_kb as _prefix
from moue.errors import NOWHERE, MoueError, Problem
from moue.lifetime import temp_dir


def dispatch(args) -> int:
    name = args.command if args.command != "kb" else f"kb_{(args.kb_command or 'help').replace('-', '_')}"
    fn = globals().get(f"cmd_{name}")
    if fn is None:
        print(f"moue: unknown command '{name}'; see moue --help", file=sys.stderr)
        return 2
    if args.command in ("kb", "init", "schemas"):
        # these commands exist to rewrite KB files they read (a table from its source, a cues block):
        # the read registry guards the outputs of the animation commands, not theirs
        from moue.io.atomic import kb_update
        with kb_update():
            return fn(args)
    return fn(args)


def cmd_validate(args) -> int:
    from moue.kb.load.kbase import default_kb_dir
    from moue.kb.load.verdict import remember, remembered
    root = Path(args.kb_dir) if args.kb_dir is not None else default_kb_dir()
    hit = remembered(root)                       # an unchanged KB validated before: its verdict
    if hit is not None:
        (problems, tables), code = hit, 0
    else:
        problems, code, tables = _validate(args.kb_dir)
        if code == 0:
            remember(root, problems, tables)
    problems = _prefix(problems, args.kb_dir)
    if args.format == "json":
        print(json.dumps([p.as_dict() for p in problems], indent=2, ensure_ascii=False))
    else:
        for p in problems:
            print(p.render())
        errors = sum(p.severity == "error" for p in problems)
        if code == 0:
            print(tables, file=sys.stderr)
        print(f"moue validate: {errors} error(s), {len(problems) - errors} warning(s) in "
              f"{getattr(args, 'kb_how', args.kb_dir)}", file=sys.stderr)
    return code


def _validate(kb_dir):
    """(problems, exit code, tables line) of a full validation: every stage, the lints, the golden cases."""
    from moue.kb.load import load_kb
    try:
        kb = load_kb(kb_dir)
        from moue.kb.tools.golden import check_cases
        cases = check_cases(kb)                  # the golden case files too (issue 33 item 13)
        problems, code = sorted(kb.warnings + cases), 1 if any(p.severity == "error" for p in cases) else 0
    except MoueError as exc:
        if exc.exit_code == 2:
            raise
        return exc.problems, 1, ""
    return problems, code, _tables_line(kb) if code == 0 else ""


def cmd_docs(args) -> int:
    from moue.errors import did_you_mean
    from moue.kb.load.kbase import default_kb_dir, docs_dir  # (not moue.kb.load's: that imports the models)
    topics = {p.stem: p for p in sorted(docs_dir().glob("*.md"))}
    rules = default_kb_dir() / "rules" / "README.md"
    if rules.is_file():
        topics["rules"] = rules                            # the rule language (shipped with the KB)
    if args.topic is None:
        for name, path in sorted(topics.items()):
            first = next((line.lstrip("# ").strip() for line in path.read_text(encoding="utf-8").splitlines()
                          if line.startswith("#")), "")
            print(f"{name:14s} {first}")
        return 0
    if args.topic not in topics:
        raise MoueError(Problem("moue docs", NOWHERE, 0, "IN010", f"no document '{args.topic}'; the documents are "
                                f"{', '.join(sorted(topics))}" + did_you_mean(args.topic, topics)), exit_code=2)
    sys.stdout.write(topics[args.topic].read_text(encoding="utf-8"))
    return 0


def cmd_cache(args) -> int:
    """`moue cache`: where the caches are, how big, their bound; `moue cache clear` removes every entry
    (moue's own files only, never anything else in the folder)."""
    from moue import cachedir
    root = cachedir.cache_root()
    if root is None:
        print("moue cache: off (MOUE_CACHE_DIR is empty)", file=sys.stderr)
        return 0
    found = cachedir.entries(root)
    size = sum(e[1] for e in found)
    if args.action == "clear":
        removed, freed = cachedir.prune(root, limit=0, force=True)
        print(f"moue cache: {root}: removed {removed} entries ({freed / 1e6:.1f} MB)", file=sys.stderr)
        return 0
    per = {sub: sum(e[1] for e in found if e[2].parent.name == sub) for sub in cachedir.FOLDERS}
    print(f"{root}\n  {len(found)} entries, {size / 1e6:.1f} MB of at most {cachedir.budget() / 1e6:g} MB "
          f"(MOUE_CACHE_MB; the least recently used go first)\n"
          f"  yaml/: parsed KB files, {per['yaml'] / 1e6:.1f} MB; kb/: validated KB snapshots and validate verdicts, "
          f"{per['kb'] / 1e6:.1f} MB; lips/: compiled viseme tables, {per['lips'] / 1e6:.1f} MB")
    return 0


def cmd_test(args) -> int:
    from moue.kb.tools.golden import run_cases
    from moue.kb.load import load_kb
    kb = load_kb(args.kb_dir, lints=False)
    if args.test_lang is not None:
        kb.language(args.test_lang)              # an unknown language: the located KB030 with the list
    n, failed, bad = run_cases(kb, args.test_lang)
    for line in bad:
        print(str(Path(args.kb_dir) / line) if args.kb_dir is not None else line)
    print(f"moue test: {n - failed} of {n} case(s) pass in {getattr(args, 'kb_how', args.kb_dir)}",
          file=sys.stderr)
    return 1 if bad else 0


def cmd_init(args) -> int:
    from moue.kb.load.workspace import init
    langs = [x.strip() for x in args.lang.split(",") if x.strip()] if args.lang else None
    written = init(args.dir, langs, args.force)
    print(f"moue init: {args.dir}: a workspace of {len(written)} files (the KB, its schemas, examples/). Next: cd {args.dir} && moue validate; "
          "edit the YAML there (moue finds the workspace from its moue.yaml)", file=sys.stderr)
    return 0


def cmd_schemas(args) -> int:
    from moue.kb.load import default_kb_dir
    from moue.kb.tools.schemas import check_schemas, write_schemas
    out = args.dir or (args.kb or default_kb_dir()) / "schemas"
    if args.check:
        stale = check_schemas(out)
        for name in stale:
            print(f"{out / name}: stale (run `moue schemas`)", file=sys.stderr)
        if not stale:
            _summary(args, f"{out}: every schema is up to date")
        return 1 if stale else 0
    for path in write_schemas(out):
        print(path)
    return 0


def cmd_kb_import_greta(args) -> int:
    from moue.kb.tools.greta import import_greta
    from moue.kb.load import load_manifest_only
    lk = load_manifest_only(args.kb, args.lang)
    out, dropped = import_greta(args.lipdata, lk, args.out, args.emotion)
    print(f"{out}: written ({len(dropped)} symbols not in '{args.lang}' dropped: {', '.join(dropped) or 'none'})")
    return 0


def cmd_kb_derive_emotions(args) -> int:
    from moue.kb.tools.derive import derive, derived_sections
    from moue.kb.load import default_kb_dir, load_manifest_only, neutral_table
    root = args.kb or default_kb_dir()
    out = args.out
    if out is None:
        out = (root / neutral_table(root, load_manifest_only(root, args.lang))).parent
    if not args.write:
        return _tables_said(root, args.lang, list(derived_sections(root, args.lang, args.emotion)),
                            "rules/derive-emotions.yaml", "derive-emotions")
    for path in derive(root, args.lang, out, args.emotion):
        print(f"{path}: written (it takes the derivation's place; delete it to derive again)")
    return 0


def cmd_kb_map_visemes(args) -> int:
    from moue.kb.tools.mapvisemes import map_visemes, mapped_sections
    root = args.kb
    if not args.write:
        from moue.kb.load import default_kb_dir
        root = root or default_kb_dir()
        mapped_sections(root, args.lang)                     # the map is checked: its errors show here
        return _tables_said(root, args.lang, ["neutral"], "its viseme map", "map-visemes")
    print(f"{map_visemes(root, args.lang, args.out)}: written (it takes the mapping's place; delete it to map again)")
    return 0


def _tables_line(kb) -> str:
    """Which viseme tables a KB holds on disk (with their provenance kind) and which it computes."""
    disk, mapped, derived = [], 0, 0
    for rel in sorted({rel for lk in kb.languages.values() for rel in lk.viseme_paths.values()}):
        doc = kb.docs[rel]
        how = doc.derived
        if how.startswith("mapped"):
            mapped += 1
        elif how:
            derived += 1
        else:
            kind = (doc.data.get("provenance") or {}).get("kind", "?") if isinstance(doc.data, dict) else "?"
            disk.append(f"{rel} ({kind})")
    return (f"moue validate: viseme tables on disk: {', '.join(disk) or 'none'}; computed when the KB loads: "
            f"{mapped} mapped by viseme maps, {derived} derived by rules/derive-emotions.yaml")


def _tables_said(root: Path, lang: str, emotions: list[str], how: str, command: str) -> int:
    """What `kb derive-emotions` / `kb map-visemes` say without --write: each table, computed when the KB
    loads or on disk in its place (issue 32 item 1: the tables are not files to regenerate)."""
    from moue.kb.load.derived import table_rel
    for emo in emotions:
        rel = table_rel(root, lang, emo)
        state = ("on disk: it takes the place of the computed one (delete it to compute it again)"
                 if (root / rel).is_file() else f"computed when the KB loads, by {how}")
        print(f"{rel}: {state}")
    print(f"moue kb {command}: --write writes {'them' if len(emotions) > 1 else 'it'} to edit by hand", file=sys.stderr)
    return 0


def _written(paths, out: Path, listed: bool) -> str:
    """The files `kb new` wrote: each path on stdout with --list; a count by folder for the summary."""
    paths = [Path(p) for p in paths]
    if listed:
        for path in paths:
            print(path)
    folders: dict[str, int] = {}
    for path in paths:
        try:
            rel = path.relative_to(out)
        except ValueError:
            rel = path
        key = "/".join(rel.parts[:2]) if len(rel.parts) > 2 else (rel.parts[0] if len(rel.parts) > 1 else ".")
        folders[key] = folders.get(key, 0) + 1
    return f"wrote {len(paths)} files in {out} (" + ", ".join(f"{k}: {n}" for k, n in folders.items()) + ")"


def _sample_text(out: Path, lang: str) -> str:
    """A word the new language's built-in model can read, for the next-step command: the first of a few
    common ones whose letters are all in its speech.yaml alphabet."""
    from moue.kb.load.yamlload import load_file
    try:
        alphabet = set(load_file(out / "rules" / lang / "speech.yaml", "speech.yaml").data["alphabet"])
    except (OSError, MoueError, KeyError, TypeError):
        return "mamma"
    return next((w for w in ("mamma", "mama", "papa", "ama", "nana") if set(w) <= alphabet), "mamma")


def cmd_kb_new(args) -> int:
    if args.espeak:
        from moue.kb.load.kbase import default_kb_dir
        from moue.kb.tools.espeak_new import build
        root = Path(args.kb) if args.kb is not None else default_kb_dir()
        summary = _written(build(root, args.lang, args.voice or args.lang, args.source, args.sample, args.name,
                                 args.out, args.force), args.out, args.list)
        print(f"moue kb new: {summary}; rules/{args.lang} validates and animates:\n"
              f"  moue animate --kb {args.out} --lang {args.lang} --speech espeak --text \"...\" -o out.fap\n"
              f"then refine its files (moue docs new-language)", file=sys.stderr)
        return 0
    from moue.kb.tools.scaffold import scaffold
    summary = _written(scaffold(args.kb, args.source, args.lang, args.name, args.out, args.force), args.out,
                       args.list)
    o, lang = args.out, args.lang
    print(f"moue kb new: {summary}; it animates at once, with the lips of '{args.source}':\n"
          f"  moue animate --kb {o} --lang {lang} --text \"{_sample_text(o, lang)}\" -o out.fap\n"
          f"next steps (moue docs new-language):\n"
          f"  1. edit {o}/rules/{lang}/language.yaml (phonemes, classes) and {o}/rules/{lang}/speech.yaml (letters)\n"
          f"  2. edit {o}/rules/{lang}/visemes-from-{args.source}.yaml: its viseme tables follow from it when the "
          f"KB loads\n"
          f"  3. moue validate {o} && moue test {o}", file=sys.stderr)
    return 0


def cmd_kb_import_lexicon(args) -> int:
    from moue.kb.tools.lexicon_import import import_lexicon
    from moue.kb.load import load_kb
    from moue.speech.builtin import g2p_for
    kb = load_kb(args.kb, lints=False, only=args.lang, lexicons=False)
    lk = kb.language(args.lang)
    if lk.lexicon_import is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "KB003", f"language '{args.lang}' names no "
                                "files.lexicon_import"))
    out = args.out or lk.lexicon_file
    if out is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "KB003", "no files.lexicon and no -o"))
    from moue.kb.tools.lexicon_import import FORMATS, source_format
    fmt = source_format(args.source, args.format)      # told once, from the file's first lines
    kind = "a word<TAB>IPA list, e.g. WikiPron" if fmt == "tsv" else FORMATS[fmt].split(":")[0]
    p = lk.lexicon_import.provenance
    header = [f"Pronunciation lexicon of '{args.lang}' in its phone set: word<TAB>phones.",
              f"Source: {p.source}" if args.source.suffix == ".db" else
              f"Source: {args.source.name} ({kind}); check its licence",
              f"Licence: {p.notes}" if args.source.suffix == ".db" else "Licence: that of the source list",
              f"Written by: moue kb import-lexicon {args.source.name} --lang {args.lang} "
              f"(rules in {lk.files['lexicon_import']})"]
    stats = import_lexicon(args.source, lk, g2p_for(lk), out, header, fmt)
    skipped = ", ".join(f"{r}: {n}" for r, n in sorted(stats.items()) if r != "kept")
    print(f"{out}: written ({stats['kept']} entries; skipped {skipped or 'none'})")
    return 0


def cmd_kb_import_greta_actions(args) -> int:
    from moue.kb.tools.greta_face import import_actions
    print(f"{import_actions(args.aulibrary, args.out)}: written")
    return 0


def cmd_kb_help(args) -> int:
    print("usage: moue kb {new,import-greta,import-greta-actions,import-lexicon,derive-emotions,map-visemes} ...; "
          "see moue kb --help", file=sys.stderr)
    return 2


def _run_lips(args, trace=False):
    from moue.lips.run import run_lips
    from moue.speech.timing import read_timing
    kb = load(args)
    utt = read_timing(kb, args.timing, args.lang, args.tier, args.alphabet)
    from moue.lips.emotion_course import course
    mix = course(kb, utt, None, lip_emotion(args) or "neutral", args.intensity, args.fps, explain=trace)
    st = run_lips(kb, utt, course=mix, tension=args.tension,
                  articulation=args.articulation, fps=args.fps, rate=args.rate, trace=trace)
    return kb, utt, st


def cmd_curves(args) -> int:
    from moue.io.curves import write_curves
    _, _, st = _run_lips(args)
    write_curves(st, args.out, args.format, inputs=[args.timing])
    return 0


def _check_at(args, frames: int) -> None:
    """--at must be a time of the animation (not NaN, not past its end)."""
    import math
    end = (frames - 1) / args.fps if frames else 0.0
    if not math.isfinite(args.at) or not 0 <= args.at <= end + 0.5 / args.fps:
        raise MoueError(Problem("--at", NOWHERE, 0, "IN010", f"{args.at:g} s is not a time of the animation (0 to "
                                f"{end:.2f} s)"), exit_code=2)


def cmd_explain(args) -> int:
    """`moue explain`: a timing file's lips (the lip passes alone), or with --fap / --control any input
    animate takes, prepared by the same application layer (its language, speech, tag checks)."""
    from moue import app
    from moue.lips.explain import explain
    apml = args.timing.suffix.lower() in (".apml", ".xml")
    if args.fap is None and args.control is None and not apml:
        kb, utt, st = _run_lips(args, trace=True)
        _check_at(args, len(st.frames))
        print(explain(kb, utt, st, args.at, args.param))
        return 0
    from moue.face.explain import explain_fap
    job = job_from_args(args)
    if apml:
        job.input, job.timing = args.timing, None
    prepared = app.prepare(job)
    kb, utt = prepared.kb, prepared.utt
    res = app.animate_prepared(prepared, trace=True)
    _check_at(args, res.table.n_frames)
    parts = []
    if args.fap is not None:
        parts.append(explain_fap(kb, res, args.at, args.fap))
    if args.control is not None:
        from moue.targets.export import explain_control
        parts.append(explain_control(kb, res.table, args.fps, args.at, args.control, utt))
    if args.param is not None or (args.fap is None and args.control is None):
        parts.append(explain(kb, utt, res.lips, args.at, args.param))
    print("\n".join(parts))
    return 0


def _wav_output_needs_festival(args) -> None:
    """--wav as an output (animate, phonemes) is the synthesiser's audio: the built-in model has none."""
    if args.wav is not None and args.speech not in SPEAKERS and args.timing is None:
        raise MoueError(Problem("--wav", NOWHERE, 0, "IN010", "--wav needs --speech festival or espeak (the built-in "
                                "model gives timing only, no audio)"), exit_code=2)


def why_words(kb, args, text: str | None, path: str) -> str:
    """`moue phonemes --why`: WORD<TAB>PHONES<TAB>HOW[ (FILE:LINE)] for each distinct word."""
    from moue.speech.builtin import g2p_for, tokens
    if args.timing is not None or args.speech in SPEAKERS or text is None:
        raise MoueError(Problem("--why", NOWHERE, 0, "IN010", "--why explains the built-in model: give a text or "
                                f"--file FILE, without --timing or --speech {args.speech if args.speech in SPEAKERS else 'festival'}"), exit_code=2)
    lk = kb.language(args.lang)
    g2p = g2p_for(lk)
    lines, seen = [], set()
    for kind, word, _, _ in tokens(text, g2p, path):
        if kind != "word" or word in seen:
            continue
        seen.add(word)
        phones, how, where = g2p.explain(word)
        if where is not None and where[0] == "lexicon.tsv":
            how += f" ({lk.lexicon_path}:{where[1]})"
        elif where is not None:
            how += f" ({kb.origin(lk.files['speech'], where)})"
        lines.append(f"{word}\t{' '.join(phones)}\t{how}")
    return "\n".join(lines) + "\n"


def cmd_phonemes(args) -> int:
    from moue.io.atomic import Outputs, write_output
    from moue.speech.timing import read_text
    kb = load(args)
    text, path = args.text, "<text>"
    if args.file is not None:
        text, path = read_text(args.file), str(args.file)
    if args.why:
        write_output(args.out, why_words(kb, args, text, path), inputs=[args.file])
        return 0
    _wav_output_needs_festival(args)
    outputs = Outputs(inputs=[args.file, args.timing])
    out_key = outputs.add(args.out)
    wav_key = outputs.add(args.wav) if args.wav is not None else None
    with temp_dir("run") as tmp:
        wav_tmp = Path(tmp) / "speech.wav" if wav_key is not None else None
        from moue.app import utterance, warn_if_foreign
        job = job_from_args(args)
        utt = utterance(kb, job, text, path, wav_tmp)
        warn_if_foreign(kb, job, text, path)
        audio = wav_tmp.read_bytes() if wav_tmp is not None else None
    if args.format == "tsv":
        data = utt.tsv()
    elif args.format == "json":
        data = json.dumps({"language": utt.lang, "text": utt.text,
                           "phones": [{"symbol": p.symbol, "start": round(p.start, 4), "end": round(p.end, 4),
                                       "stressed": p.stressed, "word": p.word} for p in utt.phones],
                           "words": [{"text": w.text, "chars": [w.char_start, w.char_end],
                                      "phones": [w.first_phone, w.last_phone]} for w in utt.words]},
                          indent=1, ensure_ascii=False) + "\n"
    else:
        from moue.speech.readers import write_textgrid
        data = write_textgrid(utt, args.out)
    with outputs:                        # the timing and the audio together, or neither
        outputs.put(out_key, data)
        if wav_key is not None:
            outputs.put(wav_key, audio)
    return 0


def default_out(args, ending: str) -> None:
    """Without -o, the output is the input's name with ``ending`` in the current folder (issue 34: not a
    usage error); the summary line names it. --text and stdin have no name to take."""
    if args.out is not None:
        return
    source = args.input if args.input is not None else args.timing
    if source is None or str(source) == "-":
        raise MoueError(Problem(f"moue {args.command}", NOWHERE, 0, "IN010", f"-o is needed: with "
                                f"{'--text' if source is None else 'stdin'} there is no input name to take the "
                                f"output's from (-o FILE{', or -o - for stdout' if args.command == 'animate' else ''})"),
                        exit_code=2)
    args.out = Path(source.stem + ending)


def cmd_animate(args) -> int:
    from moue.io.atomic import Outputs

    from moue.targets.formats import EXTENSION, pick_format
    default_out(args, EXTENSION.get(args.format or "fap", ".fap"))
    fmt = pick_format(args.format, args.out)
    _wav_output_needs_festival(args)
    outputs = Outputs(inputs=[args.input, args.timing])     # checked before any work is done
    out_key = outputs.add(args.out)
    wav_key = outputs.add(args.wav) if args.wav is not None else None
    from moue import app
    job = job_from_args(args)
    result, _, audio = app.animate(job, want_audio=wav_key is not None, outputs_only=True)
    name = args.out.stem if str(args.out) != "-" else "moue"
    data = output_data(job, result, fmt, name, args.wav.name if args.wav is not None else "",
                       None if str(args.out) == "-" else args.out)
    with outputs:                       # everything is computed: only now are the outputs written, all or none
        outputs.put(out_key, data)
        if wav_key is not None:
            outputs.put(wav_key, audio)
    n = result.table.n_frames
    emotion = (f"{args.emotion} (face and lips)" if args.emotion else f"{args.lip_emotion} (lips)" if args.lip_emotion
               else _affects(result.instances))
    _summary(args, f"{args.out}: {fmt}, {n} frames at {args.fps:g} fps ({(n - 1) / args.fps:.2f} s), "
             f"{len(result.used)} FAPs; timing {'--timing ' + str(job.timing) if job.timing else args.speech}, "
             f"language {job.lang}, emotion {emotion}" + (f"; audio {args.wav}" if wav_key else ""))
    return 0


def cmd_convert(args) -> int:
    """A .fap stream (moue's or Greta's) -> an avatar format (no phonemes: cues from the lip shapes)."""
    import numpy as np

    from moue.io.atomic import Outputs
    from moue.player.show import from_file
    from moue.targets.export import CONVERT_EXTENSION, FORMATS, avatar, pick_format, render
    fmt = pick_format(args.format, args.out, CONVERT_EXTENSION)
    if fmt not in FORMATS:
        raise MoueError(Problem("--format", NOWHERE, 0, "IN010", f"moue convert writes the avatar formats "
                                f"({', '.join(FORMATS)}); use moue animate for {fmt}"), exit_code=2)
    outputs = Outputs(inputs=[args.input])
    key = outputs.add(args.out)
    kb = _kb_without_languages(args)
    if args.input.suffix.lower() == ".csv":               # a Live Link Face CSV: the FAP-free path
        from moue.speech.timing import read_text
        from moue.targets.export import avatar_from_weights
        from moue.targets.writers import read_livelink
        weights, rotations = read_livelink(read_text(args.input), str(args.input), args.fps)
        a = avatar_from_weights(kb, weights, rotations, args.fps)
    else:
        show = from_file(args.input)
        a = avatar(kb, np.rint(show.values), show.fps)
    with outputs:
        outputs.put(key, render(a, fmt, args.out, args.dat_fps))
    return 0


def _kb_without_languages(args):
    """The KB of convert, which reads no phonemes: the face and the avatar mappings (expressions/), no
    language's files or viseme tables (a first convert: 2.0 s with Italian's, 1.1 s without; issue 32)."""
    from types import SimpleNamespace
    from moue.kb.load.snapshot import NO_LANGUAGE
    return load(SimpleNamespace(kb=args.kb, lang=NO_LANGUAGE))


def _kb_of_one_language(args):
    """The KB of a command that reads no phonemes (convert): its default language only, not every
    language's files and tables (a first convert validated all six: 4.9 s)."""
    from types import SimpleNamespace
    root = Path(args.kb) if args.kb is not None else None
    from moue.kb.load.kbase import default_kb_dir
    lang = getattr(args, "default_language", "it")
    if not ((root or default_kb_dir()) / "rules" / lang / "language.yaml").is_file():
        lang = None
    return load(SimpleNamespace(kb=args.kb, lang=lang))


def _show(args):
    """What `view` and `render` show: an animation (APML, text, timing) or any .fap file, and its audio."""
    from moue.player.show import TIMELINES, check_audio_length, from_file, from_result, read_wav
    audio = None
    if args.wav is not None:
        if args.speech in SPEAKERS:
            raise MoueError(Problem("--wav", NOWHERE, 0, "IN010", f"with --speech {args.speech} the audio is the "
                                    "synthesiser's: leave out --wav (--wav gives the audio of a .fap or a timing "
                                    "file)"), exit_code=2)
        audio, seconds = read_wav(args.wav)
    if args.input is not None and args.input.suffix.lower() in TIMELINES:
        show = from_file(args.input, audio)
    else:
        from moue import app
        job = job_from_args(args)
        result, doc, festival_audio = app.animate(job, want_audio=True)      # (--wav here is an input, read above)
        args.timing = job.timing                 # (a timing file given as INPUT: the summary's _silent says so)
        show = from_result(result, doc, festival_audio or audio)
    if args.wav is not None:
        warning = check_audio_length(show, str(args.wav), seconds)
        if warning:
            print(warning, file=sys.stderr)
    return show


def cmd_view(args) -> int:
    from moue.io.atomic import Outputs
    from moue.player.page import page_data, render_page
    from moue import faps
    default_out(args, ".html")
    if args.out.suffix.lower() not in (".html", ".htm"):
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", "the page is written as .html"), exit_code=2)
    outputs = Outputs(inputs=[args.input, args.timing, args.wav])
    key = outputs.add(args.out)
    show = _show(args)
    names = {faps.BY_NUMBER[n].name: show.values[:, n - 1] for n in show.used if n > 2}
    data, blob = page_data(show.values, show.fps, title=show.title, tiers=show.tiers, faps=names,
                           curves=show.curves)
    three_d = None
    if args.three_d:
        from moue.player.page3d import scene_data
        three_d = scene_data(_kb_of_one_language(args), show.values, show.fps)
    with outputs:
        outputs.put(key, render_page(data, blob, show.wav, three_d))
    _summary(args, f"{args.out}: {show.n_frames} frames at {show.fps:g} fps ({show.duration:.2f} s)"
             + (", with audio" if show.wav else _silent(args)))
    return 0


def _affects(instances) -> str:
    """The emotions of a document's affect tags, in order of appearance, for the summary line."""
    seen = list(dict.fromkeys(i.emotion for i in instances if i.emotion and i.rule is None))
    return ("the document's affects (" + ", ".join(seen) + ")") if seen else "neutral"


def _silent(args, suffix: str = "") -> str:
    """How a page or video without sound is summed up: with the option that gives it a voice (issue 34)."""
    from moue.player.show import TIMELINES
    if suffix == ".gif":
        return ", silent (a GIF has no sound: render .mp4 or .webm for it)"
    if args.input is not None and args.input.suffix.lower() in TIMELINES:
        return ", silent (--wav FILE gives it its audio)"
    if args.timing is not None:                  # (a timing file given as INPUT is --timing by now)
        return ", silent (--wav FILE gives it the recording's audio)"
    return ", silent (--speech espeak or --speech festival gives it a voice)"


def cmd_render(args) -> int:
    from moue.extras import need
    from moue.io.atomic import Outputs
    from moue.limits import MAX_GIF_FRAMES
    default_out(args, ".mp4")
    suffix = args.out.suffix.lower()
    need("PIL", "moue render")
    if suffix != ".gif":
        need("imageio_ffmpeg", "moue render")
    from moue.player.video import CODECS, MAX_WIDTH, Progress, gif_blocks, write_video
    if suffix not in (*CODECS, ".gif"):
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", f"cannot tell the format from '{args.out.suffix}'; "
                                "use .mp4, .webm or .gif"), exit_code=2)
    if not 16 <= args.width <= MAX_WIDTH:
        raise MoueError(Problem("--width", NOWHERE, 0, "IN010", f"the width must be 16 to {MAX_WIDTH} pixels, got "
                                f"{args.width}"), exit_code=2)
    outputs = Outputs(inputs=[args.input, args.timing, args.wav])
    key = outputs.add(args.out)
    show = _show(args)
    if show.n_frames == 0:
        raise MoueError(Problem(str(args.input or "moue render"), NOWHERE, 0, "IN001", "the animation has no frames"))
    if suffix == ".gif" and show.n_frames > MAX_GIF_FRAMES:      # a GIF has the preview's cap (RES5)
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", f"a GIF of {show.n_frames:,} frames is more than the "
                                f"{MAX_GIF_FRAMES:,} of a GIF (MOUE_MAX_GIF_FRAMES): render .mp4 or .webm"),
                        exit_code=2)
    progress = Progress(show.n_frames, args.quiet)
    with outputs, temp_dir("render") as tmp:
        if suffix == ".gif":
            outputs.put(key, gif_blocks(show, args.width, progress, args.caption, args.profile))
        else:
            wav_path = None
            if show.wav is not None:
                wav_path = Path(tmp) / "audio.wav"
                wav_path.write_bytes(show.wav)
            outputs.put_file(key, lambda p: write_video(show, p, args.width, wav_path, progress, suffix, str(args.out),
                                                        args.caption, args.profile))
    _summary(args, f"{args.out}: {show.n_frames} frames at {show.fps:g} fps ({show.duration:.2f} s)"
             + (", with audio" if show.wav is not None and suffix != ".gif" else _silent(args, suffix)))
    return 0


def _summary(args, line: str) -> None:
    """The one summary line on stderr; it names the KB when it is not the shipped one (--kb, $MOUE_KB or
    a workspace found upward), so a KB chosen by where the command ran never changes a result unseen."""
    if not getattr(args, "quiet", False):
        named = getattr(args, "kb", None) is not None and args.command != "schemas"   # (schemas: -o is the KB)
        kb = f"; knowledge base: {args.kb_how}" if named else ""
        from moue.errors import printable
        print(printable(f"moue {args.command}: {line}{kb}"), file=sys.stderr)


def cmd_plot(args) -> int:
    from moue.io.atomic import write_output
    from moue.io.plot import plot_runs
    from moue.kb.model.names import PARAMS
    from moue.lips.run import run_lips
    from moue.speech.timing import read_timing
    if args.out.suffix.lower() not in (".png", ".svg"):
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", "the plot is written as .png or .svg"), exit_code=2)
    if args.param != "opening" and args.param not in PARAMS:
        raise MoueError(Problem("--param", NOWHERE, 0, "IN010", f"unknown parameter '{args.param}'; use opening or one "
                                f"of {', '.join(PARAMS)}"), exit_code=2)
    from moue.extras import need
    need("matplotlib", "moue plot")
    kb = load(args)
    utt = read_timing(kb, args.timing, args.lang, args.tier, args.alphabet)
    runs = []
    for emo in [e.strip() for e in args.emotions.split(",") if e.strip()]:
        runs.append((emo, run_lips(kb, utt, emotion=emo, tension=args.tension, articulation=args.articulation,
                                   fps=args.fps, rate=args.rate)))
    write_output(args.out, plot_runs(utt, runs, args.param, args.out, args.title), inputs=[args.timing])
    _summary(args, f"{args.out}: {args.param} of {len(runs)} emotion(s) over {utt.duration:.2f} s, language {args.lang}")
    return 0


def cmd_preview(args) -> int:
    from moue.io.atomic import write_output
    from moue.io.preview import preview
    from moue.player.show import TIMELINES, from_file
    if args.out.suffix.lower() not in (".png", ".svg", ".gif"):
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", "the preview is written as .png, .svg or .gif"),
                        exit_code=2)
    if args.fap.suffix.lower() not in TIMELINES:
        raise MoueError(Problem(str(args.fap), NOWHERE, 0, "IN010", "moue preview reads a .fap file or moue's .json / "
                                ".csv timeline; for an APML document or a text use moue view or moue render"),
                        exit_code=2)
    if args.out.suffix.lower() != ".svg":
        from moue.extras import need
        need("PIL", "moue preview")
    stream = from_file(args.fap)
    if args.every is not None and args.every < 1:
        raise MoueError(Problem("--every", NOWHERE, 0, "IN010", "--every needs a whole number >= 1"), exit_code=2)
    every = args.every or (1 if args.out.suffix.lower() == ".gif" else max(1, len(stream.values) // 32))
    shown = len(range(0, len(stream.values), every))
    from moue.limits import MAX_GIF_FRAMES
    if args.out.suffix.lower() == ".gif" and shown > MAX_GIF_FRAMES:
        need = -(-len(stream.values) // MAX_GIF_FRAMES)
        raise MoueError(Problem(str(args.fap), NOWHERE, 0, "IN010", f"a GIF of {shown:,} frames is more than the "
                                f"{MAX_GIF_FRAMES:,} of a preview (MOUE_MAX_GIF_FRAMES): give --every {need} or more, "
                                "or `moue render` for a video"), exit_code=2)
    write_output(args.out, preview(stream.values, stream.fps, args.out, every), inputs=[args.fap])
    _summary(args, f"{args.out}: {len(range(0, len(stream.values), every))} of {len(stream.values)} frames")
    return 0


def cmd_avatar(args) -> int:
    """moue's 3-D head as a GLB (docs/avatars.md "The 3-D head")."""
    from moue import __version__
    from moue.avatar import LICENCE, build
    from moue.io.atomic import write_output
    if args.out.suffix.lower() != ".glb":
        raise MoueError(Problem(str(args.out), NOWHERE, 0, "IN010", "the avatar is written as a glTF binary: name "
                                "the output .glb"), exit_code=2)
    kb = _kb_of_one_language(args)
    data = build(kb, __version__, skeleton=args.skeleton)
    write_output(args.out, data)
    _summary(args, f"{args.out}: {len(data) / 1e6:.2f} MB, a head with 52 ARKit and 15 viseme morph targets (licence {LICENCE})")
    return 0


def cmd_batch(args) -> int:
    """`moue batch`: every item of a manifest, in parallel (moue.batch)."""
    import time

    from moue.batch import read_manifest, run, write_report
    if args.jobs < 1:
        raise MoueError(Problem("--jobs", NOWHERE, 0, "IN010", f"at least 1 worker, not {args.jobs}"), exit_code=2)
    items = read_manifest(args.manifest)
    t0 = time.perf_counter()
    from moue.kb.load.kbase import default_kb_dir
    root = Path(args.kb) if args.kb is not None else default_kb_dir()
    try:
        results = run(items, args.out, root, args.jobs, args.backend, args.ray_address,
                      progress=not args.quiet and sys.stderr.isatty())
    except BaseException as exc:             # stopped by a signal: the report of what finished, then exit
        partial = getattr(exc, "partial", None)
        if partial is not None and not isinstance(exc, Exception):
            report = write_report(partial, args.out)
            print(f"moue batch: stopped after {len(partial)} of {len(items)} item(s); report {report}",
                  file=sys.stderr)
        raise
    report = write_report(results, args.out)
    seconds = time.perf_counter() - t0
    count = {s: sum(r["status"] == s for r in results) for s in ("ok", "skipped", "failed")}
    for r in results:
        if r["status"] == "failed":
            print(f"{r['id']}: {r['error']}", file=sys.stderr)
    print(f"moue batch: {len(results)} item(s): {count['ok']} done, {count['skipped']} already done, "
          f"{count['failed']} failed in {seconds:.1f} s ({len(results) / max(seconds, 1e-9):.1f} items/s); "
          f"report {report}", file=sys.stderr)
    return 1 if count["failed"] else 0
