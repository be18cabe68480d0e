"""The embedded default timing source: text -> words -> phones (g2p.py) -> durations (Klatt-style).

Durations follow DUR = (INH - MIN) * PRCNT + MIN (Klatt 1976; docs/sources.md#durations) with inherent
durations and factors from rules/<lang>/speech.yaml; pauses at the start, at punctuation and at the
end, as Festival inserts them.
"""

from __future__ import annotations

import re
from moue.errors import NOWHERE, MoueError, Problem, line_col
from moue.kb.model.match import matches
from moue.kb.model.symbols import LangSymbols
from moue.memo import memo
from moue.speech.g2p import G2P
from moue.utterance import Phone, Utterance, Word

TOKEN = re.compile(r"[^\W\d_]+|\d+|[^\w\s]", re.UNICODE)
_G2P: dict = {}


def g2p_for(lk) -> G2P:
    if lk.speech is None:
        ways = [w for w, on in (("--speech espeak", lk.manifest.espeak is not None),
                                ("--speech festival", lk.manifest.festival is not None), ("--timing FILE", True)) if on]
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "KB003", f"language '{lk.id}' has no built-in speech "
                                f"model (files.speech); use {' or '.join(ways)}"))
    return memo(_G2P, (lk.speech, lk.manifest), str(lk.lexicon_file), lambda: G2P(lk))


_TOKENS: dict[str, re.Pattern] = {"": TOKEN}


def token_pattern(joiners: str) -> re.Pattern:
    """TOKEN, with a word going on across any of ``joiners`` between two letters (speech.yaml
    word_joiners: vaa'an is one word in Finnish, two in Italian)."""
    if joiners not in _TOKENS:
        j = "".join(re.escape(c) for c in joiners)
        _TOKENS[joiners] = re.compile(rf"[^\W\d_]+(?:[{j}][^\W\d_]+)*|\d+|[^\w\s]", re.UNICODE)
    return _TOKENS[joiners]


def tokens(text: str, g2p: G2P, path: str):
    """(kind, value, start, end): kind word | pause | skip; digits are an error (write them out)."""
    norm = g2p.normalise(text, path)
    pauses = g2p.sp.durations.pauses
    joiners = g2p.sp.word_joiners
    silent = [j for j in joiners if not any(j in r.in_ for r in g2p.sp.rules)] if joiners else []
    for m in token_pattern(joiners).finditer(norm):
        tok, a, b = m.group(), m.start(), m.end()
        if tok.isdigit():
            raise MoueError(Problem(path, *line_col(text, a), "IN005", f"digits '{tok}' are not read by the built-in "
                                    "model; write the number in words"))
        if tok[0].isalpha():
            for j in silent:
                tok = tok.replace(j, "")          # a joiner no rule reads keeps the word whole, silently
            yield "word", tok, a, b
        elif tok in pauses:
            yield "pause", tok, a, b


def text_to_utterance(lk, text: str, path: str = "<text>", stretch: float = 1.0) -> Utterance:
    """Timed phonemes of a text with the built-in model."""
    g2p = g2p_for(lk)
    sym = LangSymbols.of(lk.manifest)
    dur = lk.speech.durations
    words: list[Word] = []
    seq: list[tuple[str, int]] = [(sym.pause, -1)]       # (symbol, word index); pauses: -1
    pause_len = [dur.initial_pause]
    for kind, tok, a, b in tokens(text, g2p, path):
        if kind == "pause":
            if seq[-1][1] == -1:
                pause_len[-1] = max(pause_len[-1], dur.pauses[tok])
            else:
                seq.append((sym.pause, -1))
                pause_len.append(dur.pauses[tok])
            continue
        try:
            phones = g2p.word(tok)
        except ValueError as exc:
            raise MoueError(Problem(path, *line_col(text, a), "IN005", str(exc))) from None
        first = len(seq)
        for ph in phones:
            seq.append((ph, len(words)))
            pause_len.append(0.0)
        if len(seq) > first:
            words.append(Word(text[a:b], a, b, first, len(seq) - 1))
    if not words:
        raise MoueError(Problem(path, NOWHERE, 0, "IN001", "no words to speak in the text"))
    if seq[-1][1] == -1:
        pause_len[-1] = max(pause_len[-1], dur.final_pause)
    else:
        seq.append((sym.pause, -1))
        pause_len.append(dur.final_pause)
    ms = durations(lk, [s for s, _ in seq], [w for _, w in seq], pause_len)
    out, t = [], 0.0
    for (s, w), d in zip(seq, ms):
        base, stressed = sym.parse(s)
        end = t + d * stretch / 1000.0
        out.append(Phone(s, base, stressed, t, end, w))
        t = end
    return Utterance(lk.id, out, words, text, path)


_STATIC: dict = {}
_KINDS: dict = {}
_FEATURES = ("phrase_final", "word_final", "closed_syllable", "geminate", "before_geminate")


def durations(lk, symbols: list[str], word_of: list[int], pause_len: list[float]) -> list[float]:
    """Milliseconds per phone (pauses: their given length)."""
    sym = LangSymbols.of(lk.manifest)
    dur = lk.speech.durations
    kinds = memo(_KINDS, (lk.manifest,), None, dict)      # symbol -> ((base, stressed), vowel, pause)
    for s in set(symbols) - kinds.keys():
        b, st = sym.parse(s)
        kinds[s] = ((b, st), b != "pause" and sym.type_of(b) == "vowel", b == "pause")
    info = [kinds[s] for s in symbols]
    parsed = [k[0] for k in info]
    n = len(symbols)
    is_v = [k[1] for k in info]
    is_p = [k[2] for k in info]
    # phrase-final: the last vowel before each pause, and what follows it
    final = [False] * n
    seen_vowel = False
    for i in range(n - 1, -1, -1):
        if is_p[i]:
            seen_vowel = False
        elif not seen_vowel:
            final[i] = True
            seen_vowel = is_v[i]
    # symbol -> (INH, MIN, [(factor, {feature: wanted})]): what depends on the symbol alone, kept per language
    static: dict[str, tuple] = memo(_STATIC, (lk.speech, lk.manifest), None, dict)
    feats = {k: [_feature(k, i, symbols, word_of, is_v, is_p, final) for i in range(n)]
             for k in {k for f in dur.factors for k in _FEATURES if getattr(f.when, k) is not None}}
    out = []
    for i, s in enumerate(symbols):
        if is_p[i]:
            out.append(pause_len[i])
            continue
        if s not in static:
            base, stressed = parsed[i]
            inh = dur.inherent[s]
            applicable = [(f.factor, {k: getattr(f.when, k) for k in _FEATURES if getattr(f.when, k) is not None})
                          for f in dur.factors if _holds(lk, sym, f.when, base, stressed)]
            static[s] = (inh, dur.minimum_ratio * inh, applicable)
        inh, lo, applicable = static[s]
        pct = 1.0
        for factor, wanted in applicable:
            if all(feats[k][i] == v for k, v in wanted.items()):
                pct *= factor
        out.append((inh - lo) * pct + lo)
    return out


def _feature(name, i, symbols, word_of, is_v, is_p, final) -> bool:
    n = len(symbols)
    if name == "phrase_final":
        return final[i]
    if name == "word_final":
        return i + 1 >= n or word_of[i + 1] != word_of[i]
    if name == "closed_syllable":
        return (is_v[i] and i + 2 < n and not (is_v[i + 1] or is_p[i + 1] or is_v[i + 2] or is_p[i + 2])
                and word_of[i + 2] == word_of[i])
    if name == "geminate":
        return not is_v[i] and ((i + 1 < n and symbols[i + 1] == symbols[i]) or (i > 0 and symbols[i - 1] == symbols[i]))
    return is_v[i] and i + 2 < n and symbols[i + 1] == symbols[i + 2] and not is_v[i + 1]   # before_geminate


def _holds(lk, sym, when, base, stressed) -> bool:
    """The static part of a condition (phoneme, class, type, stress, not)."""
    return matches(when, base, stressed, sym, lk.manifest.classes)
