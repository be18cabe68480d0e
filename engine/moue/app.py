"""The application layer: one typed job -> prepare (input, language, KB, speech) -> animate -> outputs.

Every front end runs this same code (issue 32 item 3): the CLI parses its arguments into a `Job`
(`job_from_args`), the Python API builds one from keyword options (`make_job`), a `moue batch` manifest
row is one; `animate`, `view`, `render`, `explain` and the workers of `batch` then call `prepare` /
`animate`. Nothing here imports the CLI: the layers go cli -> commands -> app -> pipeline.

The steps follow the paper's system (§1): the APML front end reads the document and its tags, the speech
source times the phonemes, the document's <pause>s and x-rate retime them, then moue.pipeline builds the
face (§3-5) and the lips (§6-8) and composes them.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Optional, Union

from moue.errors import MoueError, Problem, usage
from moue.lifetime import temp_dir

PathLike = Union[str, Path]
SPEAKERS = ("festival", "espeak")          # the speech sources that make audio


@dataclass
class Job:
    """One animation, with the options of `moue animate` (attribute names as the CLI's)."""

    input: Optional[Path] = None
    text: Optional[str] = None
    timing: Optional[Path] = None
    lang: Optional[str] = None
    speech: str = "builtin"
    emotion: Optional[str] = None
    lip_emotion: Optional[str] = None
    intensity: Optional[float] = None
    tension: Optional[str] = None
    articulation: Optional[str] = None
    rate: Optional[float] = None
    fps: float = 25.0
    tier: Optional[str] = None
    alphabet: Optional[str] = None
    dat_fps: float = 24.0
    style: Optional[str] = None              # expressions/styles/NAME, a style .yaml, or "none"
    seed: int = 0
    kb: Optional[Path] = None
    audio: bool = False                      # with a synthesiser: keep its WAV
    command: str = "animate"
    quiet: bool = True
    lang_given: bool = field(default=False, repr=False)


FIELDS = tuple(f.name for f in fields(Job))


def job_from_args(args) -> Job:
    """The Job of a CLI command: its parsed arguments (the KB and default language already resolved)."""
    from moue.limits import check_options
    values = {name: getattr(args, name) for name in FIELDS if hasattr(args, name)}
    values.setdefault("quiet", False)           # a command without -q says its warnings
    j = Job(**values)
    check_options(j)
    return j


def make_job(input: Optional[PathLike] = None, **options) -> Job:
    """A Job from keyword options (the CLI's names), with the KB and default language resolved: what
    the Python API and a manifest row give."""
    from moue.errors import did_you_mean
    from moue.kb.load.workspace import discover
    from moue.limits import check_options
    kb = options.get("kb")
    if kb is not None and not isinstance(kb, (str, Path)):    # a loaded KB (load_kb): its folder
        if not isinstance(getattr(kb, "root", None), Path):
            raise usage("--kb", f"kb is a folder or a KB from moue.load_kb(), got {kb!r}")
        options["kb"] = kb.root
    unknown = sorted(set(options) - set(FIELDS))
    if unknown:
        raise usage(f"--{unknown[0]}", f"moue.animate has no option '{unknown[0]}'"
                    + did_you_mean(unknown[0], list(FIELDS)))
    j = Job(input=Path(input) if input is not None else None, **options)
    for name in ("timing", "kb"):
        if getattr(j, name) is not None:
            setattr(j, name, Path(getattr(j, name)))
    root, _, manifest = discover(j.kb, "kb")
    j.kb = root
    j.lang_given = j.lang is not None
    if j.lang is None:
        j.lang = (manifest or {}).get("default_language", "it")
    check_options(j)
    return j


# -- the knowledge base -----------------------------------------------------------------------------------
def relative_to_kb(problems, kb_arg):
    """Show KB problems relative to the folder the user named (clickable paths)."""
    if kb_arg is None:
        return problems
    out = []
    for p in problems:
        argument = p.path.startswith(("--", "moue", "<", "$"))        # not a file of the KB
        path = p.path if argument or Path(p.path).is_absolute() else str(Path(kb_arg) / p.path)
        out.append(Problem(path, p.line, p.col, p.code, p.message))
    return out


def load(job):
    """The KB of a job (or of a command that reads it: view, convert, plot, ...): its files are inputs
    of the run, which no output may replace (the KB tools, which write KB files, do not load it here)."""
    from moue.io.atomic import note_read
    from moue.kb.load.snapshot import cached_kb
    try:
        kb = cached_kb(getattr(job, "kb", None), getattr(job, "lang", None))
    except MoueError as exc:
        exc.problems = relative_to_kb(exc.problems, getattr(job, "kb", None))
        raise
    for rel in kb.docs:
        note_read(kb.root / rel, f"{rel} of the knowledge base in use")
    for lk in kb.languages.values():
        if lk.lexicon_file is not None:
            note_read(lk.lexicon_file, f"{lk.lexicon_path} of the knowledge base in use")
    return kb


def lip_emotion(job):
    """The lips' whole-utterance emotion: --emotion or --lip-emotion (not both)."""
    if getattr(job, "lip_emotion", None) is not None and job.emotion is not None:
        raise usage("--lip-emotion", "give --emotion (face and lips) or --lip-emotion (lips alone), not both")
    return job.emotion if job.emotion is not None else getattr(job, "lip_emotion", None)


# -- speech -----------------------------------------------------------------------------------------------
def utterance(kb, job, text: Optional[str], path: str, wav: Optional[Path] = None):
    """The Utterance of a job: --timing FILE, or text through the chosen speech source.

    ``wav``: where a synthesiser writes the audio (None: no audio)."""
    from moue.speech.timing import read_timing
    lk = kb.language(job.lang)
    if job.timing is not None:
        return read_timing(kb, job.timing, job.lang, job.tier, job.alphabet)
    if text is None:
        what = ("give a text, --file FILE or --timing FILE" if job.command == "phonemes" else
                "give INPUT (an APML document or a .txt file), --text TEXT or --timing FILE")
        raise usage(f"moue {job.command}", what)
    from moue.limits import MAX_TEXT_CHARS, too_many
    if len(text) > MAX_TEXT_CHARS:                # refused before any synthesis (about 24 h of speech)
        raise too_many(len(text), MAX_TEXT_CHARS, path, "characters of text", "MOUE_MAX_TEXT_CHARS")
    rate = job.rate                               # paper §8.1: the rate changes the timing, then the lips
    if job.speech == "festival":
        from moue.speech.festival import festival_utterance
        utt = festival_utterance(lk, text, path, wav, rate)
    elif job.speech == "espeak":                  # loaded only here, and only in a child process
        from moue.speech.espeak import espeak_utterance
        utt = espeak_utterance(lk, text, path, wav, rate)
        if not job.quiet:
            for w in getattr(utt, "warnings", []):          # a sound the language's inventory lacks (W110)
                print(w.render(), file=sys.stderr)
    else:
        from moue.speech.builtin import text_to_utterance
        utt = text_to_utterance(lk, text, path)
        utt = utt.at_rate(rate) if rate else utt
    check_duration(utt, path)
    return utt


def check_duration(utt, path: str) -> None:
    """The longest utterance moue animates (MOUE_MAX_DURATION), checked before any frame is allocated."""
    from moue.limits import check_size
    check_size(utt.duration, None, path, "speech")


def warn_if_foreign(kb, job, text: Optional[str], path: str) -> None:
    """A warning when none of a text's words is in the language's lexicon (all read by letter rules):
    most likely the text is in another language than --lang."""
    if text is None or job.timing is not None or job.speech != "builtin" or job.quiet:
        return
    lk = kb.language(job.lang)
    if lk.speech is None or lk.lexicon_file is None:
        return
    from moue.speech.builtin import g2p_for, tokens
    g2p = g2p_for(lk)
    words = list(dict.fromkeys(w.lower() for kind, w, _, _ in tokens(text, g2p, path) if kind == "word"))[:300]
    lex = g2p.file_lexicon
    known = sum(1 for w in words if w in g2p.lexicon or w in g2p.spelled or (lex is not None and
                                                                             lex.line_of(w) is not None))
    if len(words) >= 2 and known == 0:
        print(f"{path}: warning: none of its {len(words)} words is in the '{job.lang}' lexicon (all read by "
              f"letter rules): is the language right? (--lang, or xml:lang on <apml>)", file=sys.stderr)


# -- prepare: the input, its language, the KB, the timed phonemes -----------------------------------------
@dataclass
class Prepared:
    """A job ready to animate: its KB, document (or None), phonemes and audio."""

    job: Job
    kb: object
    doc: object
    utt: object
    audio: Optional[bytes]
    path: str                                # how the input is named in messages


def document_language(job, doc) -> None:
    """An APML document's xml:lang (or lang) picks the language, unless --lang was given."""
    if doc.lang is None or job.lang_given:
        return
    from moue.errors import did_you_mean
    from moue.kb.load.kbase import default_kb_dir
    root = Path(job.kb) if job.kb is not None else default_kb_dir()
    for cand in (doc.lang, doc.lang.split("-")[0].lower()):
        if (root / "rules" / cand / "language.yaml").is_file():
            job.lang = cand
            return
    have = sorted(p.parent.name for p in (root / "rules").glob("*/language.yaml"))
    raise MoueError(Problem(doc.path, 2, 1, "KB030", f"the document's language '{doc.lang}' (xml:lang) is not in "
                            f"the knowledge base ({', '.join(have)}); give --lang" + did_you_mean(doc.lang, have)))


def read_input(job):
    """(document or None, text or None, path): the job's INPUT (an APML document, a .txt file, stdin)
    or --text; a timing file given as INPUT becomes --timing (`moue view rec.TextGrid`)."""
    from moue.speech.timing import TIMED, read_text
    doc, text, path = None, job.text, "<text>"
    if job.input is not None and job.text is not None:
        raise usage(f"moue {job.command}", "give either INPUT or --text, not both")
    if job.input is not None and job.timing is None and job.input.suffix.lower() in TIMED:
        job.input, job.timing = None, job.input           # a recording's phonemes
    if job.input is None:
        return doc, text, path
    if job.timing is not None:
        raise usage(f"moue {job.command}", "--timing gives lips only: leave out INPUT")
    path, data = str(job.input), None
    if path == "-":                               # stdin: an APML document, or plain text
        from moue.io.atomic import note_read
        from moue.limits import MAX_INPUT_BYTES
        note_read(0, "the document read on stdin")
        data, path = sys.stdin.buffer.read(MAX_INPUT_BYTES + 1), "<stdin>"
        if not data.lstrip().startswith(b"<"):
            text = data.decode("utf-8", "replace")
    if job.input.suffix.lower() == ".txt":
        text = read_text(job.input)
    elif text is None:
        from moue.apml.parse import parse_apml
        doc = parse_apml(path, data)
        text = doc.text
        document_language(job, doc)
    return doc, text, path


def prepare(job: Job, want_audio: bool = False) -> Prepared:
    """Everything before the face and the lips: the input read, its language chosen, the KB loaded,
    every tag checked against the library before any synthesis, the phonemes timed by the speech
    source, the document's x-rate and <pause>s applied. The audio is the synthesiser's, with the
    pauses inserted, when ``want_audio`` (and a synthesiser speaks)."""
    doc, text, path = read_input(job)
    kb = load(job)
    if doc is not None:                 # every tag's meaning and emotion exists: fail before synthesis
        from moue.face.expressions import meanings_of
        for tag in doc.tags:
            meanings_of(kb, tag, doc.path, doc)
    warn_intensity(kb, job, doc)
    with temp_dir("run") as tmp:
        # a synthesiser's audio is always made (into the run's temporary folder), saved or not: the
        # animation covers the whole audio either way, so a .fap and a WAV made in separate runs match
        # (issue 34: with --wav one frame more, and frames 33-49 differed)
        wav_tmp = Path(tmp) / "speech.wav" if job.speech in SPEAKERS and job.timing is None else None
        try:
            utt = utterance(kb, job, text, path, wav_tmp)
        except MoueError as exc:
            raise (doc.relocate(exc) if doc is not None else exc) from None
        warn_if_foreign(kb, job, text, path)
        added = []
        if doc is not None:
            from moue.apml.timing import apply_doc_pauses
            check_rates(doc, job)
            utt, added = apply_doc_pauses(utt, doc, kb.language(job.lang))      # x-rate, then pauses
        audio = None
        if wav_tmp is not None:
            from moue.apml.timing import silence_into_wav, wav_seconds
            audio = wav_tmp.read_bytes()
            if added:
                audio = silence_into_wav(audio, added)
            utt = utt.padded(wav_seconds(audio))        # the animation covers the whole audio
            if not want_audio:
                audio = None
    from moue.limits import check_size
    check_size(utt.duration, job.fps, path)        # the final length: pauses and audio padding included
    return Prepared(job, kb, doc, utt, audio, path)


def warn_intensity(kb, job, doc) -> None:
    """A located warning for an intensity above the largest the lips follow (rules/emotions.yaml
    intensity_max): the lips show that one, the face the full intensity."""
    top = kb.emotions.intensity_max
    if top is None or job.quiet:
        return
    where = []
    if job.intensity is not None and job.intensity > top.value:
        where.append(("--intensity", job.intensity))
    for tag in (doc.tags if doc is not None else []):
        x = tag.expressivity.get("intensity")
        if x is not None and x > top.value:
            where.append((f"{doc.path}:{tag.line}:{doc.col(tag.line, 'intensity=')}", x))
    for place, x in where:
        print(f"{place}: warning: intensity {x:g} is above the {top.value:g} the lips follow (rules/emotions.yaml "
              f"intensity_max): the lips show {top.value:g}, the face the full {x:g}", file=sys.stderr)


def check_rates(doc, job) -> None:
    """x-rate retimes the built-in speech only: a synthesiser speaks one rate per text (--rate)."""
    tag = next((t for t in doc.tags if "rate" in t.expressivity), None)
    if tag is not None and job.speech in SPEAKERS:
        raise MoueError(Problem(doc.path, tag.line, doc.col(tag.line, "x-rate="), "IN007",
                                f"<{tag.name} x-rate=\"{tag.attrs['x-rate']}\">: a rate inside the text needs the "
                                f"built-in timing; {'Festival' if job.speech == 'festival' else 'espeak-ng'} speaks "
                                "one rate per text: give --rate"))


# -- animate ----------------------------------------------------------------------------------------------
def animate_prepared(p: Prepared, trace: bool = False, outputs_only: bool = False):
    """The face and the lips of a prepared job (moue.pipeline), as a Result (``outputs_only``: see
    moue.pipeline.animate; a command that only writes outputs, not the API)."""
    from moue.pipeline import animate as run
    job = p.job
    # --rate retimed the built-in or synthesised speech: the lips measure the rate it has (Festival's only
    # approaches the one asked); a timing file keeps its times and the lips take the rate given
    return run(p.kb, p.utt, p.doc, fps=job.fps, emotion=lip_emotion(job), tension=job.tension,
               articulation=job.articulation, rate=job.rate if job.timing is not None else None,
               source=p.path, intensity=job.intensity, face=job.emotion is not None, style=job.style,
               seed=job.seed, trace=trace, outputs_only=outputs_only)


def animate(job: Job, want_audio: bool = False, trace: bool = False, outputs_only: bool = False):
    """The animation of a job: (Result, ApmlDoc or None, WAV bytes or None)."""
    p = prepare(job, want_audio)
    return animate_prepared(p, trace, outputs_only), p.doc, p.audio


def output_data(job, result, fmt: str, name: str, sound: str = "", out=None):
    """The bytes (or text, or blocks of bytes) of one output format of an animation: what `moue animate`,
    the Python API and `moue batch` write."""
    if fmt == "fap":
        from moue.io.fapfile import fap_blocks
        return fap_blocks(result.table, job.fps, name)
    if fmt == "json":
        from moue.io.timeline import timeline_json_blocks
        return timeline_json_blocks(result)
    if fmt == "csv":
        from moue.io.timeline import timeline_csv_blocks
        return timeline_csv_blocks(result)
    from moue.targets.export import avatar, render
    return render(avatar(load(job), None, job.fps, result.utt, sound, table=result.table), fmt,
                  out if out is not None else Path(name + ".json"), job.dat_fps)
