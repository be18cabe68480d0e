"""A language's phone symbols as the engine sees them: base symbols, stress marks, the pause, classes.

Nothing here knows any particular language: the stress mark, the pause symbol, the inventory and the
classes all come from the manifest (rules/<lang>/language.yaml).
"""

from __future__ import annotations

from functools import cached_property

from moue.memo import memo

PAUSE = "pause"  # the language-independent name of silence in tables and rules


class LangSymbols:
    _cache: dict = {}

    def __init__(self, manifest):
        self.m = manifest
        self.mark = manifest.phone_set.stress_mark or ""
        self.pause = manifest.phone_set.pause

    @classmethod
    def of(cls, manifest) -> "LangSymbols":
        return memo(cls._cache, (manifest,), None, lambda: cls(manifest))

    @cached_property
    def vowels(self) -> list[str]:
        return [s for s, p in self.m.phonemes.items() if p.type == "vowel"]

    @cached_property
    def consonants(self) -> list[str]:
        return [s for s, p in self.m.phonemes.items() if p.type == "consonant"]

    @cached_property
    def inventory(self) -> list[str]:
        """Base symbols of the inventory (what rules and classes name)."""
        return list(self.m.phonemes)

    @cached_property
    def spoken(self) -> dict[str, tuple[str, bool]]:
        """Every symbol that may appear in a timing file -> (base symbol, stressed)."""
        out: dict[str, tuple[str, bool]] = {}
        for s in self.inventory:
            out[s] = (s, False)
            if self.mark and self.m.phonemes[s].type == "vowel":
                out[s + self.mark] = (s, True)
        out[self.pause] = (PAUSE, False)
        for alias in self.m.phone_set.pause_aliases:
            out[alias] = (PAUSE, False)
        return out

    def parse(self, symbol: str) -> tuple[str, bool] | None:
        """(base, stressed) of a phone-set symbol, or None when the symbol is unknown."""
        return self.spoken.get(symbol)

    def write(self, base: str, stressed: bool) -> str:
        """The phone-set symbol of a base phoneme (the pause symbol for silence)."""
        if base == PAUSE:
            return self.pause
        if stressed and self.mark and self.m.phonemes[base].type == "vowel":
            return base + self.mark
        return base

    def type_of(self, base: str) -> str:
        return "pause" if base == PAUSE else self.m.phonemes[base].type

    def members(self, klass: str) -> set[str]:
        return set(self.m.classes.get(klass, ()))
