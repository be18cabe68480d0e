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
        """The compiled viseme table of a recorded emotion (compiled once, on first use, and kept in the
        cache folder under the KB's fingerprint: a later run reads its arrays, not the table)."""
        if emotion not in self._tables:
            if emotion not in self.lk.viseme_paths:
                return None
            key = self._cache_key(emotion)
            t = _read_table(key) if key else None
            if t is None:
                t = self._compile(emotion, self.lk.visemes[emotion])
                if key:
                    _write_table(key, t)
            self._tables[emotion] = t
        return self._tables[emotion]

    def _cache_key(self, emotion: str) -> str:
        """What a compiled table depends on: every file of the KB (its fingerprint), the language, the
        emotion and the code that compiles it; "" (no cache) for a KB without a fingerprint."""
        fp = getattr(self.kb, "fingerprint", "")
        if not fp:
            return ""
        import hashlib
        from pathlib import Path
        from moue import __version__
        from moue.cachedir import code_digest
        here = Path(__file__).resolve().parents[1]
        code = code_digest([here / "lips" / "compiled.py", here / "kb" / "check" / "lang.py",
                            here / "kb" / "model" / "symbols.py"])         # _compile, resolve, fallbacks_of
        key = f"{_TABLE_FORMAT}\0{__version__}\0{fp}\0{self.id}\0{emotion}\0{code}"
        return hashlib.sha256(key.encode()).hexdigest()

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


_TABLE_FORMAT = "moue-lips-2"      # bump when Table's fields or their encoding change


def _read_table(key: str):
    """A compiled Table from the cache folder (a damaged entry is compiled again), or None."""
    from moue.cachedir import read_value
    try:
        emotion, path, vshape, vbytes, cshape, cbytes, vkeys, ckeys = read_value("lips", key, compressed=True)
        vowel = np.frombuffer(vbytes, dtype=np.float64).reshape(vshape).copy()
        cons = np.frombuffer(cbytes, dtype=np.float64).reshape(cshape).copy()
        return Table(emotion, path, vowel, cons, dict(vkeys), dict(ckeys))
    except (ValueError, TypeError):                  # none (None does not unpack), or not a Table's shape
        return None


def _write_table(key: str, t: Table) -> None:
    """Compressed: the arrays are mostly NaN (a vowel's entries in vowel contexts), 0.66 MB -> 22 KB."""
    from moue.cachedir import write_value
    write_value("lips", key, (t.emotion, t.path, t.vowel.shape, t.vowel.tobytes(), t.consonant.shape,
                              t.consonant.tobytes(), list(t.vowel_keys.items()), list(t.consonant_keys.items())),
                compressed=True)


_CACHE: dict = {}


def compiled(kb, lang: str) -> CompiledLanguage:
    return memo(_CACHE, (kb,), lang, lambda: CompiledLanguage(kb, lang))
