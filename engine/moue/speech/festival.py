"""The Festival backend: run the real `festival` binary in batch mode and read back its segments.

Recipe (docs/sources.md#festival): a generated Scheme file run with `festival -b` (exit 255 on the first
Scheme error; `--pipe` and `--script` return 0 even after a SIOD ERROR, so they are not used), writing
a TSV through fopen/format, and the WAV from the same run. Italian voices need Latin-1 text (§1.4).
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem
from moue.kb.model.symbols import LangSymbols
from moue.speech.builtin import TOKEN
from moue.utterance import Phone, Utterance, Word

TIMEOUT = 120


def _missing(lk, what: str) -> MoueError:
    pkgs = " ".join(lk.manifest.festival.packages) if lk.manifest.festival else "festival"
    return MoueError(Problem("--speech festival", NOWHERE, 0, "IN009", f"{what}; install the Debian packages: "
                             f"apt-get install {pkgs}"))


def _scheme_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def festival_utterance(lk, text: str, path: str = "<text>", wav: Optional[Path] = None,
                       rate: Optional[float] = None) -> Utterance:
    """Timed phonemes (and optionally the WAV) of a text from Festival; ``rate`` (phones/s): spoken at
    that rate, by Festival's Duration_Stretch = the language's normal rate / rate (paper §8.1)."""
    fest = lk.manifest.festival
    if fest is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "IN009", f"language '{lk.id}' declares no Festival voice"))
    # the voice is called by name in Scheme and the encoding writes the job: both must be the plain
    # names the schema allows (moue.kb.model.external), whatever path the manifest took to get here
    from moue.kb.model.external import require
    require("festival_voice", fest.voice, lk.manifest_path, "festival.voice")
    require("encoding", fest.encoding, lk.manifest_path, "festival.encoding")
    exe = shutil.which("festival")
    if exe is None:
        raise _missing(lk, "Festival is not installed")
    flat = " ".join(text.split())
    try:
        flat.encode(fest.encoding)
    except UnicodeEncodeError as exc:
        ch = flat[exc.start]
        raise MoueError(Problem(path, 1, exc.start + 1, "IN005", f"character '{ch}' cannot be written in "
                                f"{fest.encoding} for Festival's {fest.voice}")) from None
    from moue.lifetime import temp_dir
    with temp_dir("festival") as tmp:
        tmpd = Path(tmp)
        segs, words, out_wav = tmpd / "segs.tsv", tmpd / "words.tsv", tmpd / "out.wav"
        stretch = lk.manifest.speech_rate.normal / rate if rate else None
        job = [
            f"({fest.voice})",
            *([f"(Parameter.set 'Duration_Stretch {stretch:.6f})"] if stretch else []),
            f"(set! u (SynthText {_scheme_string(flat)}))",
            f'(set! fd (fopen {_scheme_string(str(segs))} "w"))',
            "(mapcar (lambda (s) (format fd \"%s\\t%.4f\\t%.4f\\t%s\\n\" (item.name s) (item.feat s \"segment_start\") "
            "(item.feat s \"end\") (item.feat s \"R:SylStructure.parent.stress\"))) (utt.relation.items u 'Segment))",
            "(fclose fd)",
            f'(set! fd (fopen {_scheme_string(str(words))} "w"))',
            "(mapcar (lambda (w) (format fd \"%s\\t%.4f\\t%.4f\\n\" (item.name w) (item.feat w \"word_start\") "
            "(item.feat w \"word_end\"))) (utt.relation.items u 'Word))",
            "(fclose fd)",
        ]
        if wav is not None:
            job.append(f"(utt.save.wave u {_scheme_string(str(out_wav))} 'riff)")
        script = tmpd / "job.scm"
        script.write_bytes(("\n".join(job) + "\n").encode(fest.encoding))
        try:
            proc = subprocess.run([exe, "-b", str(script)], capture_output=True, timeout=TIMEOUT, cwd=tmp)
        except subprocess.TimeoutExpired:
            raise MoueError(Problem("--speech festival", NOWHERE, 0, "IN009", f"Festival did not finish in {TIMEOUT} s")) from None
        err = proc.stderr.decode("latin-1", "replace")
        if f"unbound variable : {fest.voice}" in err:
            raise _missing(lk, f"Festival has no voice {fest.voice}")
        if proc.returncode != 0 or "SIOD ERROR" in err or not segs.is_file():
            summary = next((line for line in err.splitlines() if "ERROR" in line or "rror" in line), err.strip()[:200])
            raise MoueError(Problem("--speech festival", NOWHERE, 0, "IN009", f"Festival failed (exit {proc.returncode}): "
                                    f"{summary or 'no output'}"))
        utt = _read(lk, segs.read_text(encoding=fest.encoding), words.read_text(encoding=fest.encoding),
                    text, path)
        if wav is not None:
            from moue.io.atomic import write_output
            write_output(Path(wav), out_wav.read_bytes())
    return utt


def _read(lk, segs_text: str, words_text: str, text: str, path: str) -> Utterance:
    sym = LangSymbols.of(lk.manifest)
    fwords = []
    for line in words_text.splitlines():
        name, a, b = line.split("\t")
        fwords.append((name, float(a), float(b)))
    # map Festival's words back to the text's character spans, in order
    spans = [(m.group(), m.start(), m.end()) for m in TOKEN.finditer(text) if m.group()[0].isalpha()]
    words = []
    k = 0
    for name, _, _ in fwords:
        j = next((i for i in range(k, len(spans)) if spans[i][0].lower() == name.lower()), None)
        if j is None:
            a, b = (spans[k][1], spans[k][2]) if k < len(spans) else (len(text), len(text))
        else:
            a, b = spans[j][1], spans[j][2]
            k = j + 1
        words.append([name, a, b, None, None])
    phones: list[Phone] = []
    # where the voice marks stress (language.yaml festival.stress): on the phones, or on the syllables
    by_syllable = (lk.manifest.festival.stress or ("phone" if sym.mark else "syllable")) == "syllable"
    for n, line in enumerate(segs_text.splitlines(), 1):
        name, a, b, stress = line.split("\t")
        start, end = float(a), float(b)
        parsed = sym.parse(name)
        if parsed is None:
            raise MoueError(Problem("--speech festival", n, 1, "IN003", f"Festival produced phone '{name}', which "
                                    f"the '{lk.id}' phone set does not have"))
        base, stressed = parsed
        if base != "pause" and by_syllable and sym.type_of(base) == "vowel":
            stressed = stressed or stress.strip() == "1"      # the syllable carries it (English 'radio')
        w = -1
        if base != "pause":
            for i, (_, ws, we) in enumerate(fwords):
                if ws - 1e-4 <= start < we - 1e-4:
                    w = i
                    break
        if end <= start:
            continue
        phones.append(Phone(sym.write(base, stressed) if base != "pause" else sym.pause, base, stressed,
                            start, end, w))
        if w >= 0:
            if words[w][3] is None:
                words[w][3] = len(phones) - 1
            words[w][4] = len(phones) - 1
    out_words = [Word(n, a, b, f if f is not None else -1, l if l is not None else -1) for n, a, b, f, l in words]
    return Utterance(lk.id, phones, out_words, text, path)
