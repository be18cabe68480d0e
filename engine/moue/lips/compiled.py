"""A language's lip knowledge compiled to numpy arrays (lesson L12: load -> validate -> compile).

Symbols become indices (index 0 is the pause); viseme tables become dense arrays with every
fallback already resolved, so the passes are vectorised over all segments of an utterance.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from moue.kb.model.match import matches
from moue.kb.model.names import PARAMS
from moue.kb.model.symbols import PAUSE, LangSymbols
from moue.kb.check.lang import fallbacks_of, resolve, resolve_context
from moue.memo import memo

NP = len(PARAMS)
PAUSE_CODE, VOWEL_CODE, CONSONANT_CODE = 0, 1, 2


@dataclass
class Table:
    """One emotion's targets. vowel[b, stressed, ctx, p, (apex, middle, time)]; consonant[b, ctx, p, (apex, time)].
    NaN = no entry (a consonant's pause context: the other flank's vowel is used)."""

    emotion: str
    path: str
    vowel: np.ndarray
    consonant: np.ndarray
    # (symbol used, context used) per (base, stressed, ctx), for explain's provenance
    vowel_keys: dict = field(default_factory=dict)
    consonant_keys: dict = field(default_factory=dict)


class CompiledLanguage:
    def __init__(self, kb, lang: str):
        lk = kb.language(lang)
        self.kb = kb
        self.lk = lk
        self.id = lang
        self.sym = LangSymbols.of(lk.manifest)
        self.bases: list[str] = [PAUSE] + self.sym.inventory
        self.index: dict[str, int] = {b: i for i, b in enumerate(self.bases)}
        nb = len(self.bases)
        self.type_code = np.array([PAUSE_CODE] + [VOWEL_CODE if self.sym.type_of(b) == "vowel" else CONSONANT_CODE
                                                  for b in self.bases[1:]], dtype=np.int8)
        self.classes: dict[str, np.ndarray] = {}
        for cname, members in lk.manifest.classes.items():
            mask = np.zeros(nb, bool)
            mask[[self.index[m] for m in members]] = True
            self.classes[cname] = mask
        self._tables: dict[str, Table] = {}
        self._masks: dict = {}
        co = lk.coarticulation
        self.rank = np.full(nb, len(co.hierarchy), dtype=float)
        for level, vowels in enumerate(co.hierarchy):
            for v in vowels:
                self.rank[self.index[v]] = level
        self.characterises = np.zeros((nb, NP), bool)
        for v, params in co.characterises.items():
            for p in params:
                self.characterises[self.index[v], PARAMS.index(p)] = True

    @cached_property
    def gain_faps(self) -> list[int]:
        """FAP numbers that the correlation rules give gain curves, in order of appearance."""
        from moue.lips.correlation import gain_channels
        return gain_channels(self.lk.correlation.rules)

    @cached_property
    def fap_matrix(self) -> tuple[list[int], np.ndarray]:
        """(the FAPs the lips drive, mm -> FAPU weights: parameters x those FAPs), from face.yaml."""
        from moue.lips.fap_mapping import fap_weights
        return fap_weights(self.kb.face)

    @cached_property
    def consonant_group_slopes(self) -> tuple[np.ndarray, np.ndarray]:
        from moue.lips.coarticulation import group_slopes
        return group_slopes(self)

    def table(self, emotion: str) -> Table:
        """The compiled viseme table of a recorded emotion (compiled once, on first use)."""
        if emotion not in self._tables:
            vt = self.lk.visemes.get(emotion)
            if vt is None:
                return None
            self._tables[emotion] = self._compile(emotion, vt)
        return self._tables[emotion]

    def _compile(self, emotion, vt) -> Table:
        nb = len(self.bases)
        fb = fallbacks_of(self.lk, vt)
        vowel = np.full((nb, 2, nb, NP, 4), np.nan)         # apex, middle, time, offset-side value
        cons = np.full((nb, nb, NP, 2), np.nan)
        t = Table(emotion, self.lk.viseme_paths[emotion], vowel, cons)
        for bi, b in enumerate(self.bases):
            if self.type_code[bi] == VOWEL_CODE:
                for stressed in (0, 1):
                    s = self.sym.write(b, bool(stressed))
                    key = resolve(vt, "vowel", s, self.sym, fb)
                    entry = vt.vowels[key]
                    for ci, c in enumerate(self.bases):
                        if self.type_code[ci] == VOWEL_CODE:
                            continue
                        ckey = resolve_context(entry, c, fb)
                        tg = entry[ckey]
                        for pi, p in enumerate(PARAMS):
                            x = getattr(tg, p)
                            vowel[bi, stressed, ci, pi] = (x.apex, x.middle, x.time,
                                                           x.middle if x.offset is None else x.offset)
                        t.vowel_keys[(bi, stressed, ci)] = (key, ckey)
            elif self.type_code[bi] == CONSONANT_CODE:
                key = resolve(vt, "consonant", b, self.sym, fb)
                entry = vt.consonants[key]
                for ci, c in enumerate(self.bases):
                    if self.type_code[ci] == CONSONANT_CODE:
                        continue
                    ckey = resolve_context(entry, c, fb)
                    if ckey is None:
                        continue  # pause context without entry: resolved per segment
                    tg = entry[ckey]
                    for pi, p in enumerate(PARAMS):
                        x = getattr(tg, p)
                        cons[bi, ci, pi] = (x.apex, x.time)
                    t.consonant_keys[(bi, ci)] = (key, ckey)
        return t

    def match_mask(self, match, base_idx: np.ndarray, stressed: np.ndarray) -> np.ndarray:
        """Segments (by base index and stress) matching a Match model (kb/model/match.py semantics)."""
        if match is None:
            return np.ones(base_idx.shape, bool)
        classes = self.lk.manifest.classes
        table = memo(self._masks, (match,), None, lambda: np.array(
            [[matches(match, b, bool(s), self.sym, classes) for s in (0, 1)] for b in self.bases]))
        return table[base_idx, stressed if stressed.dtype == np.intp else stressed.astype(np.intp)]


_CACHE: dict = {}


def compiled(kb, lang: str) -> CompiledLanguage:
    return memo(_CACHE, (kb,), lang, lambda: CompiledLanguage(kb, lang))
