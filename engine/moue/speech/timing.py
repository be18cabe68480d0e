"""Timed phonemes from files: the TSV format of `moue phonemes` and the readers of other tools' files.

All readers produce the same Utterance and report bad input as `file:line:col: CODE message`.
Gaps between intervals become pauses; overlapping, negative or empty intervals are errors.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Optional

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.limits import MAX_PHONES, MAX_SECONDS, check_lines, read_bounded, too_many
from moue.kb.model.symbols import LangSymbols
from moue.speech.columns import EPS, tsv_columns, utterance_of
from moue.utterance import Phone, Utterance


def read_text(path: Path) -> str:
    try:
        data = read_bounded(path, str(path))
    except FileNotFoundError:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", "file not found")) from None
    except IsADirectoryError:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", "is a folder, not a file")) from None
    except OSError as exc:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", f"cannot read file: {exc.strerror}")) from None
    for enc in ("utf-8", "utf-16") if data[:2] in (b"\xff\xfe", b"\xfe\xff") else ("utf-8", "latin-1"):
        try:
            return data.decode(enc).lstrip("\ufeff")
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1")


def symbol_mapper(lk, alphabet: Optional[str]):
    """symbol -> list of phone-set symbols, through the language's alphabet map (None: identity)."""
    if alphabet is None:
        return lambda s: [s]
    amap = lk.symbols.alphabets.get(alphabet) if lk.symbols else None
    if amap is None:
        options = list(lk.symbols.alphabets) if lk.symbols else []
        raise MoueError(Problem("--alphabet", NOWHERE, 0, "IN010", f"language '{lk.id}' has no alphabet '{alphabet}'"
                                + did_you_mean(alphabet, options)))
    return lambda s: (lambda v: v if isinstance(v, list) else [v])(amap.map.get(s, s))


def build(intervals, lk, path: str, where, alphabet: Optional[str] = None) -> Utterance:
    """intervals: [(symbol, start, end, line, col)] -> Utterance, checked.

    ``where(i)`` names interval i in messages (e.g. "tier 'phones', interval 3")."""
    mapper = symbol_mapper(lk, alphabet)
    if not intervals:
        raise MoueError(Problem(path, NOWHERE, 0, "IN001", "no phonemes in the input"))
    if len(intervals) > MAX_PHONES:
        raise too_many(len(intervals), MAX_PHONES, path, "intervals", "MOUE_MAX_PHONES")
    symbols, starts, ends, lines, _ = zip(*intervals)
    names = list(dict.fromkeys(symbols))
    code = dict(zip(names, range(len(names))))
    fast = utterance_of(lk, names, np.fromiter(map(code.__getitem__, symbols), np.int64, len(symbols)),
                        np.array(starts, float), np.array(ends, float), np.array(lines, np.int64), path, mapper)
    return fast if fast is not None else _checked(intervals, lk, path, where, mapper)


def _checked(intervals, lk, path: str, where, mapper) -> Utterance:
    """build, interval by interval: every problem located (and a symbol an alphabet maps to several
    phones split evenly)."""
    sym = LangSymbols.of(lk.manifest)
    phones: list[Phone] = []
    problems: list[Problem] = []
    prev_end = 0.0
    for i, (symbol, start, end, line, col) in enumerate(intervals):
        if not (math.isfinite(start) and math.isfinite(end)):
            raise MoueError(Problem(path, line, col, "IN002", f"{where(i)}: times must be finite numbers, got "
                                    f"{start:g} and {end:g}"))
        if max(start, end) > MAX_SECONDS:
            raise MoueError(Problem(path, line, col, "IN004", f"{where(i)}: {max(start, end):g} s is beyond the "
                                    f"longest utterance moue animates ({MAX_SECONDS:g} s; MOUE_MAX_DURATION)"))
        if start < -EPS or end < -EPS:
            problems.append(Problem(path, line, col, "IN004", f"{where(i)}: negative time ({start:g}, {end:g})"))
            continue
        if end <= start + EPS:
            problems.append(Problem(path, line, col, "IN004", f"{where(i)}: empty or reversed interval "
                                    f"({start:g} to {end:g} s)"))
            continue
        if start < prev_end - EPS:
            problems.append(Problem(path, line, col, "IN004", f"{where(i)}: starts at {start:g} s, before the "
                                    f"previous interval ends ({prev_end:g} s)"))
            continue
        mapped = mapper(symbol)
        parsed = [sym.parse(s) for s in mapped]
        if any(p is None for p in parsed):
            problems.append(Problem(path, line, col, "IN003", f"{where(i)} at {start:g} s: unknown phoneme "
                                    f"'{symbol}' for language '{lk.id}'" + did_you_mean(symbol, sym.spoken)))
            continue
        if start > prev_end + EPS and phones:
            phones.append(Phone(sym.pause, "pause", False, prev_end, start, -1, line))
        elif start > prev_end + EPS:
            phones.append(Phone(sym.pause, "pause", False, 0.0, start, -1, line))
        step = (end - start) / len(mapped)
        for j, (s, (base, stressed)) in enumerate(zip(mapped, parsed)):
            phones.append(Phone(s if base != "pause" else sym.pause, base, stressed, start + j * step,
                                start + (j + 1) * step, -1, line))
        prev_end = end
    if problems:
        raise MoueError(problems)
    return Utterance(lk.id, phones, source=path)


def read_tsv(path: Path, lk, alphabet: Optional[str] = None) -> Utterance:
    """SYMBOL<TAB>START<TAB>END per line (seconds); blank lines ignored; no comment syntax ('#' is a
    phone: Festival's Italian pause)."""
    text = read_text(path)
    check_lines(text, str(path))
    found = tsv_columns(text.encode("ascii")) if text.isascii() and text else None
    if found is not None and len(found[1]) <= MAX_PHONES:
        fast = utterance_of(lk, *found, str(path), symbol_mapper(lk, alphabet))
        if fast is not None:
            return fast
    intervals = []
    problems = []
    for n, raw in enumerate(text.splitlines(), 1):
        if not raw.strip():
            continue
        fields = raw.split("\t")
        if len(fields) < 3:
            problems.append(Problem(str(path), n, 1, "IN002", f"expected SYMBOL<TAB>START<TAB>END, got "
                                    f"{len(fields)} field(s): {raw.strip()!r}"))
            continue
        try:
            start, end = float(fields[1]), float(fields[2])
        except ValueError:
            col = len(fields[0]) + 2
            problems.append(Problem(str(path), n, col, "IN002", f"start and end must be numbers (seconds), got "
                                    f"{fields[1]!r} and {fields[2]!r}"))
            continue
        intervals.append((fields[0].strip(), start, end, n, 1))
    if problems:
        raise MoueError(problems)
    return build(intervals, lk, str(path), lambda i: f"interval {i + 1}", alphabet)


# the suffixes of a recording's timed phonemes, as read_timing tells them apart (the rest is read as TSV)
TIMED = (".textgrid", ".pho", ".lab", ".segs", ".mlf", ".tsv")


def read_timing(kb, path: Path, lang: str, tier: Optional[str] = None, alphabet: Optional[str] = None) -> Utterance:
    """Read timed phonemes from a file; the format follows the extension (.TextGrid, .pho, .lab, else TSV)."""
    lk = kb.language(lang)
    suffix = Path(path).suffix.lower()
    if suffix in (".textgrid",):
        from moue.speech.readers import read_textgrid
        return read_textgrid(path, lk, tier, alphabet)
    if suffix == ".pho":
        from moue.speech.readers import read_pho
        return read_pho(path, lk, alphabet)
    if suffix in (".lab", ".segs", ".mlf"):
        from moue.speech.readers import read_lab
        return read_lab(path, lk, alphabet)
    return read_tsv(path, lk, alphabet)
