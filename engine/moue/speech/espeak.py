"""Timed phonemes (and the WAV) from espeak-ng: `--speech espeak`.

espeak-ng speaks about a hundred languages; its library reports each phoneme's start in the audio
(ms) and each word's character span (docs/sources.md#espeak-ng). It is GPL-3, so moue loads it only in a child
process (moue/speech/espeak_worker.py), only when `--speech espeak` asks for it: moue itself never
links or imports it. The language's manifest names the voice (`espeak: {voice: it}`) and the
alphabet of its symbols.yaml that maps espeak-ng's IPA phoneme names to the phone set (default `ipa`).

From the events to an Utterance: a phoneme lasts until the next one starts (the last, to the end of the
audio); an event without an IPA name is a pause where words part and is given to the previous phone
inside a word; a stressed vowel (espeak_TextToPhonemes' primary stress mark, in context) takes the phone
set's stress mark; an IPA name the alphabet does not map is tried without its length mark, then as is,
then without its diacritics, modifier letters and tone digits, split into the phone set's symbols.
"""

from __future__ import annotations

import json
import os
import unicodedata
import subprocess
import sys
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean, line_col
from moue.kb.model.symbols import LangSymbols
from moue.utterance import Phone, Utterance, Word

WPM = 175            # espeak-ng's default rate (words per minute)
MIN_PAUSE = 0.03     # a nameless event shorter than this between words is not a pause (s)
STRESS, SECONDARY, LONG = "ˈ", "ˌ", "ː"


def split_longest(text: str, lookup, longest: int = 3) -> list:
    """``text`` cut into the longest known pieces, left to right: ``lookup(piece)`` gives a piece's value or
    None; [] when some part is unknown."""
    out, i = [], 0
    while i < len(text):
        for n in range(min(longest, len(text) - i), 0, -1):
            got = lookup(text[i:i + n])
            if got is not None:
                out.append(got)
                i += n
                break
        else:
            return []
    return out


def is_modifier(name: str, also: frozenset | set = frozenset()) -> bool:
    """A name made only of combining marks and modifier letters (palatalisation ʲ alone), or of ``also``:
    part of the phone before it, not a phone."""
    return all(ch in also or unicodedata.combining(ch) or unicodedata.category(ch) == "Lm" for ch in name)


def _bare(name: str) -> str:
    """An IPA name without its diacritics, modifiers (length, stress) and tone digits."""
    return "".join(ch for ch in unicodedata.normalize("NFD", name)
                   if not unicodedata.combining(ch) and unicodedata.category(ch) not in ("Lm", "Sk", "Nd"))


def segments(name: str, sym) -> list[str]:
    """An IPA name without its diacritics, modifiers and tone digits (Unicode combining marks, modifier
    letters), split into the phone set's base symbols, longest first; [] when some part is unknown."""
    bare = _bare(name)

    def base(piece: str):
        got = sym.parse(piece)
        return got[0] if got is not None and got[0] != "pause" else None
    return split_longest(bare, base)


def _worker(req: dict, timeout: float) -> subprocess.CompletedProcess:
    """One request to the espeak-ng worker process (the library MOUE_ESPEAK_LIBRARY names, and this
    process as its parent: it dies with moue)."""
    req = {**req, "library": os.environ.get("MOUE_ESPEAK_LIBRARY"), "parent": os.getpid()}
    return subprocess.run([sys.executable, "-m", "moue.speech.espeak_worker"], input=json.dumps(req),
                          capture_output=True, text=True, timeout=timeout)


def run_worker(voice: str, text: str, wav: Optional[Path], wpm: Optional[int], path: str,
               packages: list[str]) -> dict:
    from moue.kb.model.external import require
    require("espeak_voice", voice, path, "espeak-ng voice")       # every caller's voice, whatever its origin
    try:
        p = _worker({"voice": voice, "text": text, "wav": str(wav) if wav else None, "wpm": wpm}, 600)
    except subprocess.TimeoutExpired:
        raise MoueError(Problem(path, NOWHERE, 0, "IN009", "espeak-ng did not finish within 600 s")) from None
    if p.returncode != 0:
        why = (p.stderr.strip().splitlines() or ["failed"])[-1]
        hint = f"; install it: apt-get install {' '.join(packages)}" if "not installed" in why else ""
        raise MoueError(Problem(path, NOWHERE, 0, "IN009", f"espeak-ng: {why}{hint}"))      # exit 1, as Festival's (UN1)
    return json.loads(p.stdout)


def espeak_voices() -> list[str] | None:
    """The languages espeak-ng has voices for (the library the worker would load), or None when there is
    no espeak-ng at all."""
    try:
        p = _worker({"list_voices": True}, 60)
    except subprocess.TimeoutExpired:
        return None
    if p.returncode != 0:
        return None
    return json.loads(p.stdout)["voices"]


def voice_for(lang: str, voices: list[str]) -> str | None:
    """The espeak-ng voice of a language id: the id itself when a voice has it as its language, else its
    home variety (fr: fr-fr), else the first variety (pt: pt-br), else None."""
    low = lang.lower()
    if low in voices:
        return lang
    if f"{low}-{low}" in voices:
        return f"{low}-{low}"                     # the language's home variety (fr-fr, not fr-be)
    return next((v for v in voices if v.startswith(low + "-")), None)


def espeak_utterance(lk, text: str, path: str = "<text>", wav: Optional[Path] = None,
                     rate: Optional[float] = None) -> Utterance:
    spec = lk.manifest.espeak
    if spec is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "IN009", f"language '{lk.id}' names no espeak-ng voice "
                                "(add `espeak: {voice: ...}` to its manifest)"), exit_code=2)
    from moue.kb.model.external import require
    require("espeak_voice", spec.voice, lk.manifest_path, "espeak.voice")
    wpm = round(WPM * rate / lk.manifest.speech_rate.normal) if rate else None
    # every whitespace character as a space, one for one (the events' character positions still index
    # ``text``): espeak-ng 1.52 makes a blank line a paragraph pause, and the layout of a document is not
    # speech (its <pause>s are inserted by moue.apml.timing)
    spoken = "".join(" " if ch.isspace() else ch for ch in text)
    res = run_worker(spec.voice, spoken, wav, wpm, path, spec.packages)
    return from_events(lk, text, res, path, spec.alphabet)


def _mapper(lk, alphabet: str):
    amap = lk.symbols.alphabets.get(alphabet) if lk.symbols else None
    if amap is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "KB030", f"espeak.alphabet '{alphabet}' is not an alphabet "
                                f"of the language's symbols.yaml"), exit_code=2)
    return amap.map


def from_events(lk, text: str, res: dict, path: str, alphabet: str = "ipa") -> Utterance:
    sym = LangSymbols.of(lk.manifest)
    amap = _mapper(lk, alphabet)
    end_ms = res["ms"]
    events = [(name, ms / 1000.0, pos) for name, ms, pos in res["phones"]]
    words = res["words"]
    problems: list[Problem] = []

    swaps: dict[str, tuple] = {}                   # espeak-ng name -> (the phones it is read as, time, position)

    def mapped(name: str, t: float | None = None, pos: int = 0) -> list[tuple[str, bool]]:
        """(base, stressed by the symbol itself) of each phone an espeak-ng name stands for; a name the
        symbol map reads as consonants whose IPA (the manifest's `ipa`) is another sound (one the inventory
        lacks: ŋ as ɡ; not tʃ as Italian tS; vowel qualities a map brings to the nearest vowel, ɪ as i,
        are the map's choice) is noted in ``swaps`` (issue 33 item 3: a swapped sound used to pass unseen)."""
        bare = name.lstrip(STRESS + SECONDARY)        # espeak-ng 1.52 marks stress on some events (ˌʊ)
        for t_ in dict.fromkeys((name, name.replace(LONG, ""), bare, bare.replace(LONG, ""))):
            value = amap.get(t_, t_ if t_ in sym.spoken else None)
            if value is None:
                continue
            out = []
            for v in (value if isinstance(value, list) else [value]):
                got = sym.parse(v)
                if got is None:
                    break
                out.append(got)
            else:
                bases = [b for b, _ in out]
                if t is not None and t_ in amap and name not in swaps and \
                        any(sym.type_of(b) == "consonant" for b in bases) and _bare(t_) != _bare(
                        "".join(lk.manifest.phonemes[b].ipa or b for b in bases)):
                    swaps[name] = (bases, t, pos)
                return out
        return [(b, False) for b in segments(name, sym)]     # diacritics off, split into phone-set symbols

    # per word: which of its vowels is stressed, in order (from the IPA of espeak_TextToPhonemes)
    def vowel_stress(tokens: list[str]) -> list[bool]:
        marks = []
        for t in tokens:
            bare = t.lstrip(STRESS + SECONDARY)
            got = mapped(bare)
            if got and sym.type_of(got[0][0]) == "vowel":
                marks.append(t[:1] if t[:1] in (STRESS, SECONDARY) else "")
        primary = STRESS in marks
        return [m == STRESS or (not primary and m == SECONDARY) for m in marks]

    stress = [vowel_stress(tokens) for tokens in res.get("ipa", [])]
    word_at = {}                                   # character position (1-based) -> word index
    for k, (pos, length, _) in enumerate(words):
        word_at[pos] = k
    phones: list[Phone] = []
    vowel_k: dict[int, int] = {}
    for i, (name, t, pos) in enumerate(events):
        t1 = events[i + 1][1] if i + 1 < len(events) else end_ms / 1000.0
        if t1 <= t:
            continue
        k = word_at.get(pos)
        if not name:
            inside = k is not None and i + 1 < len(events) and events[i + 1][2] == pos and phones and \
                phones[-1].word == k
            if inside or (t1 - t < MIN_PAUSE and phones):
                p = phones[-1]
                phones[-1] = p._replace(end=t1)       # a nameless sound inside a word: the previous phone's
                continue
            if phones and phones[-1].base == "pause":
                phones[-1] = phones[-1]._replace(end=t1)
            else:
                phones.append(Phone(sym.pause, "pause", False, t, t1, -1, 0))
            continue
        if phones and is_modifier(name):
            phones[-1] = phones[-1]._replace(end=t1)     # a modifier alone (ʲ): part of the phone before it
            continue
        flags = stress[k] if k is not None and k < len(stress) else []
        got = mapped(name, t, pos)
        if not got:
            problems.append(Problem(path, NOWHERE, 0, "IN003", f"espeak-ng phoneme '{name}' at {t:.3f} s has no symbol of "
                                    f"language '{lk.id}' (add it to the '{alphabet}' alphabet of its symbols.yaml)"
                                    + did_you_mean(name, list(amap))))
            continue
        step = (t1 - t) / len(got)
        for j, (base, s) in enumerate(got):
            if sym.type_of(base) == "vowel" and k is not None:
                n = vowel_k.get(k, 0)
                vowel_k[k] = n + 1
                s = s or (n < len(flags) and flags[n])
            w = k if k is not None else (phones[-1].word if phones else -1)
            phones.append(Phone(sym.write(base, s), base, s and sym.type_of(base) == "vowel", t + j * step,
                                t + (j + 1) * step, w, 0))
    if problems:
        raise MoueError(problems[:20])
    if not phones:
        raise MoueError(Problem(path, NOWHERE, 0, "IN001", "espeak-ng gave no phonemes for the text"))
    if phones[0].start > 0:
        phones.insert(0, Phone(sym.pause, "pause", False, 0.0, phones[0].start, -1, 0))
    first: dict[int, int] = {}
    last: dict[int, int] = {}
    for i, p in enumerate(phones):                 # each word's first and last phone
        if p.word >= 0:
            first.setdefault(p.word, i)
            last[p.word] = i
    out_words = []
    index = {}
    for k, (pos, length, _) in enumerate(words):
        if k in first:
            index[k] = len(out_words)
            out_words.append(Word(text[pos - 1:pos - 1 + length], pos - 1, pos - 1 + length, first[k], last[k]))
    phones = [p._replace(word=index.get(p.word, -1)) if p.word >= 0 else p for p in phones]
    utt = Utterance(lk.id, phones, out_words, text, source=path)
    utt.warnings = []
    for name, (bases, t, pos) in swaps.items():
        utt.warnings.append(Problem(path, *line_col(text, max(0, pos - 1)), "W110", f"espeak-ng's phoneme '{name}' (at {t:.3f} s) is not "
                                    f"in the '{lk.id}' inventory: read as '{' '.join(bases)}' by the '{alphabet}' "
                                    f"alphabet of {lk.files.get('symbols', 'its symbols.yaml')} (add the phoneme, or "
                                    "keep the mapping if it is meant)"))
    return utt

