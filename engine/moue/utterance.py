"""The Utterance: timed phonemes with stress and words, the input of the lip and face passes.

Every timing source (the built-in rules, Festival, TextGrid, .pho, .lab, TSV) produces one.
"""

from __future__ import annotations

from operator import attrgetter
from functools import cached_property
from typing import NamedTuple

import numpy as np


class Phone(NamedTuple):
    """One timed phoneme (a NamedTuple: an utterance holds one per phone, 50,000 for an hour)."""

    symbol: str          # as written in the phone set (a1, #)
    base: str            # inventory symbol, or "pause"
    stressed: bool
    start: float         # seconds
    end: float
    word: int = -1       # index into Utterance.words, -1 for pauses
    line: int = 0        # source line (1-based) when read from a file


class Word(NamedTuple):
    text: str
    char_start: int      # span in the input text (for APML tag spans)
    char_end: int
    first_phone: int
    last_phone: int      # inclusive


class Utterance:
    """``phones``: a list of Phone. An utterance read from a timing file is held as columns instead
    (Utterance.columns: symbols, bases, stress, times and lines as arrays; an hour is 50,000 phones) and
    its Phone list is made only when something asks for it; the passes read the columns."""

    def __init__(self, lang: str, phones: list[Phone], words: list[Word] | None = None, text: str = "",
                 source: str = "<input>"):
        self.lang, self._phones = lang, phones
        self.words = words if words is not None else []
        self.text, self.source = text, source

    @classmethod
    def columns(cls, lang: str, symbols: list[str], bases: list[str], stressed: np.ndarray, starts: np.ndarray,
                ends: np.ndarray, lines: np.ndarray, source: str = "<input>", pauses=None) -> "Utterance":
        """An utterance without words, from one column per Phone field (the phones made on demand)."""
        u = cls(lang, None, None, "", source)                     # type: ignore[arg-type]
        u.__dict__.update(symbols=symbols, bases=bases, stressed=stressed, starts=starts, ends=ends, lines=lines)
        if pauses is not None:
            u.__dict__["pauses"] = pauses
        return u

    @property
    def phones(self) -> list[Phone]:
        if self._phones is None:
            d = self.__dict__
            self._phones = list(map(Phone, d["symbols"], d["bases"], d["stressed"].tolist(), d["starts"].tolist(),
                                    d["ends"].tolist(), [-1] * len(d["bases"]), d["lines"].tolist()))
        return self._phones

    @property
    def n(self) -> int:
        """The number of phones."""
        return len(self._phones) if self._phones is not None else len(self.__dict__["bases"])

    def __eq__(self, other) -> bool:
        return isinstance(other, Utterance) and (self.lang, self.phones, self.words, self.text, self.source) == (
            other.lang, other.phones, other.words, other.text, other.source)

    __hash__ = None                                               # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Utterance({self.lang!r}, {self.n} phones, {len(self.words)} words, source={self.source!r})"

    @property
    def duration(self) -> float:
        if self._phones is None:
            return float(self.ends[-1]) if self.n else 0.0
        return self._phones[-1].end if self._phones else 0.0

    @cached_property
    def starts(self) -> np.ndarray:
        return np.fromiter(map(attrgetter("start"), self.phones), float, len(self.phones))

    @cached_property
    def ends(self) -> np.ndarray:
        return np.fromiter(map(attrgetter("end"), self.phones), float, len(self.phones))

    @cached_property
    def bases(self) -> list[str]:
        return list(map(attrgetter("base"), self.phones))

    @cached_property
    def stressed(self) -> np.ndarray:
        return np.fromiter(map(attrgetter("stressed"), self.phones), bool, len(self.phones))

    @cached_property
    def pauses(self) -> np.ndarray:
        """(n,) bool: the silent phones."""
        return np.fromiter(map("pause".__eq__, self.bases), bool, self.n)

    @cached_property
    def lines(self) -> np.ndarray:
        return np.fromiter(map(attrgetter("line"), self.phones), np.int64, len(self.phones))

    def speech_rate(self) -> float:
        """Phones per second of speech (pauses excluded), as the speech-rate pass measures it."""
        speech = [(p.end - p.start) for p in self.phones if p.base != "pause"]
        total = sum(speech)
        return len(speech) / total if total > 0 else 0.0

    def at_rate(self, rate: float) -> "Utterance":
        """The same phones at `rate` phones/s (paper §8.1): every duration, pauses too, scaled by the
        measured rate / rate, so a slow utterance is longer in proportion."""
        now = self.speech_rate()
        if not self.phones or now <= 0:
            return self
        k = now / rate
        phones = [p._replace(start=p.start * k, end=p.end * k) for p in self.phones]
        return Utterance(self.lang, phones, self.words, self.text, self.source)

    def padded(self, seconds: float) -> "Utterance":
        """The utterance lasting at least `seconds` (the final pause grows, or one is added), so that the
        animation covers its audio: Festival's WAV runs 20-26 ms past the last segment (docs/sources.md#festival)."""
        if not self.phones or seconds <= self.duration + 1e-9:
            return self
        phones = list(self.phones)
        last = phones[-1]
        if last.base == "pause":
            phones[-1] = last._replace(end=seconds)
        else:
            pause = next((p.symbol for p in phones if p.base == "pause"), None)
            if pause is None:
                return self
            phones.append(Phone(pause, "pause", False, last.end, seconds, -1))
        return Utterance(self.lang, phones, self.words, self.text, self.source)

    def tsv(self) -> str:
        return "".join(f"{p.symbol}\t{p.start:.4f}\t{p.end:.4f}\n" for p in self.phones)
