"""Timed phonemes as columns: the fast path of the timing-file readers (issue #20: an hour is 50,000
intervals, and one Python object per field costs more than everything the lips do with them).

`tsv_columns` reads the TSV of `moue phonemes` from its bytes with numpy (line and tab positions, symbols
packed into integers, decimal numbers parsed digit column by digit column), and `utterance_of` checks and
assembles intervals given as arrays. Both answer None for anything outside the plain case (a symbol an
alphabet splits, a number in exponent notation, a line with a fourth field, any error): the caller then
takes the general path of moue.speech.timing, which says what is wrong and where. So the fast path never
decides a message, and gives the general path's values bit for bit: a decimal of at most 15 digits is
an exact integer over an exact power of ten, and IEEE division rounds that quotient correctly, as
Python's float() does (tests/test_speech.py compares the two paths).
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from moue.kb.model.symbols import LangSymbols
from moue.limits import MAX_SECONDS
from moue.utterance import Utterance

EPS = 1e-6                  # seconds: closer times are equal (both paths of the readers)
WIDTH = 17                  # longest number field read here (15 digits, a point, a sign)
DIGITS = 15                 # at most 15 digits: the mantissa is an exact double


def _lines(a: np.ndarray):
    """(first byte, end byte, 1-based number) of every non-empty line; None where str.splitlines would
    cut lines differently (a byte other than \\n that it takes for a line end, or any non-ASCII byte)."""
    if a.max() >= 128 or (((a - np.uint8(11)) <= 2) | ((a - np.uint8(28)) <= 2)).any():
        return None
    nl = np.flatnonzero(a == 10)
    ends = nl if a[-1] == 10 else np.append(nl, len(a))
    firsts = np.empty(len(ends), np.int64)
    firsts[0] = 0
    firsts[1:] = nl[:len(ends) - 1] + 1
    full = ends > firsts
    return firsts[full], ends[full], np.flatnonzero(full) + 1


def _column(a: np.ndarray, lo: np.ndarray, k: int) -> np.ndarray:
    """Byte k of every field starting at lo (a field's bytes are read column by column: numpy is fast
    along 50,000 lines, slow along a field's few bytes)."""
    return a[np.minimum(lo + k, len(a) - 1)]


def _symbols(a: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """(distinct symbols, index of each line's symbol): symbols of 1-8 printable bytes, packed into one
    integer each; None otherwise."""
    width = hi - lo
    if len(width) == 0 or width.min() < 1 or width.max() > 8:
        return None
    key = np.zeros(len(lo), np.uint64)
    for k in range(int(width.max())):
        c = _column(a, lo, k)
        inside = k < width
        if (inside & (c <= 32)).any():              # a space, a tab or a control byte: the general path
            return None
        key |= np.where(inside, c, 0).astype(np.uint64) << np.uint64(8 * k)
    distinct, inverse = np.unique(key, return_inverse=True)
    names = [d.tobytes().rstrip(b"\0").decode("ascii") for d in distinct.astype("<u8").view(np.uint8).reshape(-1, 8)]
    return names, inverse.ravel()


POWERS = 10 ** np.arange(DIGITS + 1, dtype=np.int64)


def _decimals(a: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> Optional[np.ndarray]:
    """The numbers written between lo and hi as -?D*.?D* with 1-15 digits, exactly as float() reads
    them; None if any field is written otherwise."""
    width = hi - lo
    if len(width) == 0 or width.min() < 1 or width.max() > WIDTH:
        return None
    n = len(lo)
    mantissa = np.zeros(n, np.int64)
    digits, dots, frac = (np.zeros(n, np.int64) for _ in range(3))
    neg = _column(a, lo, 0) == 45
    for k in range(int(width.max())):
        c = _column(a, lo, k)
        inside = k < width
        d = c - np.uint8(48)                               # a digit is 0-9; anything else wraps past 9
        digit = (d <= 9) & inside
        dot = (c == 46) & inside
        if not (digit | dot | ~inside | (neg if k == 0 else False)).all():
            return None
        mantissa = np.where(digit, mantissa * 10 + d, mantissa)
        digits += digit
        frac += digit & (dots > 0)
        dots += dot
    if digits.min() < 1 or digits.max() > DIGITS or dots.max() > 1:
        return None
    value = mantissa.astype(np.float64) / POWERS[frac].astype(np.float64)
    return np.where(neg, -value, value)


def tsv_columns(data: bytes):
    """(distinct symbols, each line's symbol index, starts, ends, line numbers) of a TSV of exactly three
    fields per non-empty line; None when the general reader must look at it."""
    a = np.frombuffer(data, np.uint8)
    if not len(a):
        return None
    found = _lines(a)
    if found is None:
        return None
    firsts, ends, numbers = found
    tabs = np.flatnonzero(a == 9)
    k = tabs.searchsorted(firsts)
    if ((tabs.searchsorted(ends) - k) != 2).any():
        return None
    t1, t2 = tabs[k], tabs[k + 1]
    names = _symbols(a, firsts, t1)
    starts = _decimals(a, t1 + 1, t2)
    stops = _decimals(a, t2 + 1, ends)
    if names is None or starts is None or stops is None:
        return None
    return names[0], names[1], starts, stops, numbers


def utterance_of(lk, names: Sequence[str], which: np.ndarray, starts: np.ndarray, ends: np.ndarray,
                 lines: np.ndarray, path: str, mapper) -> Optional[Utterance]:
    """The Utterance of intervals (symbol names[which[i]], starts[i] to ends[i], from lines[i]), pauses in
    the gaps, as moue.speech.timing.build makes it; None if any interval needs its checks' messages or a
    symbol maps to several phones."""
    sym = LangSymbols.of(lk.manifest)
    n = len(which)
    if n == 0:
        return None
    table = []
    for s in names:
        mapped = mapper(s)
        if len(mapped) != 1:
            return None
        parsed = sym.parse(mapped[0])
        if parsed is None:
            return None
        base, stressed = parsed
        table.append((mapped[0] if base != "pause" else sym.pause, base, stressed))
    table.append((sym.pause, "pause", False))                       # the pause of a gap
    if not (np.isfinite(starts).all() and np.isfinite(ends).all()):
        return None
    if max(starts.max(), ends.max()) > MAX_SECONDS or min(starts.min(), ends.min()) < -EPS:
        return None
    if (ends <= starts + EPS).any():
        return None
    before = np.empty(n)
    before[0] = 0.0
    before[1:] = ends[:-1]
    if (starts < before - EPS).any():
        return None
    gap = starts > before + EPS
    total = n + int(gap.sum())
    place = np.arange(n) + np.cumsum(gap)                  # each interval's phone, after the pauses so far
    code = np.full(total, len(names), np.int64)
    t0, t1 = np.empty(total), np.empty(total)
    line = np.empty(total, np.int64)
    code[place] = which
    t0[place] = starts + 0.0                               # (-0.0 + 0.0 is 0.0, as there)
    t1[place] = starts + (ends - starts)                   # as the general path computes it: start + step
    line[place] = lines
    g = place[gap] - 1                                     # the pause before each gap's interval
    t0[g], t1[g], line[g] = before[gap], starts[gap], lines[gap]
    symbols, bases, stress = (np.array([row[k] for row in table], object) for k in range(3))
    silent = np.array([row[1] == "pause" for row in table])
    return Utterance.columns(lk.id, symbols[code].tolist(), bases[code].tolist(), stress[code].astype(bool),
                             t0, t1, line, source=path, pauses=silent[code])
