"""Readers of timing files from real recordings: Praat TextGrid (praatio), MBROLA .pho, HTK .lab
(100 ns units) and Festival/ESPS xlabel .lab (end times). Symbols can be mapped from another alphabet
(IPA, X-SAMPA, ARPAbet, ...) through the language's symbols.yaml (`--alphabet`)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Optional

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.limits import check_lines
from moue.speech.timing import build, read_text

DEFAULT_TIERS = ("phones", "phonemes", "phone", "phoneme", "segments", "segment")


_EXPONENT = re.compile(r"(?m)^(\s*(?:xmin|xmax|number|time)\s*=\s*)([-+]?(?:\d+\.?\d*|\.\d+)[eE][-+]?\d+)(?=\s*$)")


def read_textgrid(path: Path, lk, tier: Optional[str] = None, alphabet: Optional[str] = None):
    from praatio import textgrid
    from praatio.utilities import errors as perr

    text = read_text(path)  # located IN001 for a missing or unreadable file
    check_lines(text, str(path), per_phone=8)     # long format: 4 lines an interval, phones and words tiers
    if "TextGrid" not in text[:200] or "ooTextFile" not in text[:200]:
        raise MoueError(Problem(str(path), 1, 1, "IN002", "not a Praat TextGrid: the file must start with "
                                "'File type = \"ooTextFile\"' and 'Object class = \"TextGrid\"'"))
    # Praat writes plain decimals, but a number such as 1e9 is a valid one that praatio's reader
    # misreads as a missing field (UN7): such numbers are written out as decimals first
    plain = _EXPONENT.sub(lambda m: m.group(1) + np.format_float_positional(float(m.group(2)), trim="-"), text)
    try:
        if plain == text:
            tg = textgrid.openTextgrid(str(path), includeEmptyIntervals=True, duplicateNamesMode="rename")
        else:
            from moue.lifetime import temp_dir
            with temp_dir("textgrid") as tmp:
                copy = Path(tmp) / "in.TextGrid"
                copy.write_text(plain, encoding="utf-8")
                tg = textgrid.openTextgrid(str(copy), includeEmptyIntervals=True, duplicateNamesMode="rename")
    except (perr.PraatioException, ValueError, IndexError, KeyError) as exc:
        why = str(exc).splitlines()[0] if str(exc).strip() else type(exc).__name__
        if isinstance(exc, (IndexError, KeyError)):
            why = "it ends before its tiers do (truncated?)"
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN002", f"not a readable TextGrid: {why}")) from None
    names = list(tg.tierNames)
    if tier is None:
        tier = next((n for n in names if n.lower() in DEFAULT_TIERS), None)
        if tier is None:
            raise MoueError(Problem(str(path), NOWHERE, 0, "IN008", f"no tier named {'/'.join(DEFAULT_TIERS[:3])}; "
                                    f"tiers: {', '.join(names)}; choose one with --tier"))
    elif tier not in names:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN008", f"no tier '{tier}'; tiers: {', '.join(names)}"
                                + did_you_mean(tier, names)))
    t = tg.getTier(tier)
    if not hasattr(t, "entries") or t.entryType.__name__ != "Interval":
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN008", f"tier '{tier}' is a point tier, not an interval tier"))
    entries = list(t.entries)
    # Praat's interval tiers tile xmin..xmax: a tier that stops short was cut off (a truncated file)
    if entries and float(entries[-1].end) < float(t.maxTimestamp) - 1e-6:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN002", f"tier '{tier}' stops at {float(entries[-1].end):g} s but "
                                f"runs to {float(t.maxTimestamp):g} s: the file is truncated"))
    intervals = [(e.label.strip(), float(e.start), float(e.end), 1, 1) for e in entries if e.label.strip()]
    return build(intervals, lk, str(path), lambda i: f"tier '{tier}', interval {i + 1}", alphabet)


def read_pho(path: Path, lk, alphabet: Optional[str] = None):
    """MBROLA: `name duration_ms [position% pitch_Hz]...`, ';' comments, '_' silence."""
    text = read_text(path)
    check_lines(text, str(path))
    intervals, problems, t = [], [], 0.0
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split(";", 1)[0].strip()
        if not line:
            continue
        fields = line.split()
        try:
            ms = float(fields[1])
        except (IndexError, ValueError):
            problems.append(Problem(str(path), n, 1, "IN002", f"expected 'PHONE DURATION_MS [POS PITCH]...', got {raw.strip()!r}"))
            continue
        intervals.append((fields[0], t, t + ms / 1000.0, n, 1))
        t += ms / 1000.0
    if problems:
        raise MoueError(problems)
    return build(intervals, lk, str(path), lambda i: f"line {intervals[i][3]}", alphabet)


def read_lab(path: Path, lk, alphabet: Optional[str] = None):
    """HTK (`start end label`, 100 ns integers) or Festival/ESPS xlabel (header, '#', `end colour label`)."""
    text = read_text(path)
    check_lines(text, str(path))
    lines = text.splitlines()
    if any(line.strip() == "#" for line in lines[:50]):
        return _read_xlabel(path, lines, lk, alphabet)
    intervals, problems = [], []
    for n, raw in enumerate(lines, 1):
        fields = raw.split()
        if not fields or raw.startswith(("#!MLF!#", '"')) or raw.strip() == ".":
            continue
        try:
            start, end = int(fields[0]) / 1e7, int(fields[1]) / 1e7
            label = fields[2]
        except (IndexError, ValueError):
            problems.append(Problem(str(path), n, 1, "IN002", f"expected HTK 'START END LABEL' (100 ns units), got "
                                    f"{raw.strip()!r}"))
            continue
        intervals.append((label, start, end, n, 1))
    if problems:
        raise MoueError(problems)
    return build(intervals, lk, str(path), lambda i: f"line {intervals[i][3]}", alphabet)


def _read_xlabel(path, lines, lk, alphabet):
    body = next(i for i, line in enumerate(lines) if line.strip() == "#") + 1
    intervals, problems, prev = [], [], 0.0
    for n in range(body, len(lines)):
        raw = lines[n]
        fields = raw.split()
        if not fields:
            continue
        try:
            end = float(fields[0])
            label = fields[2] if len(fields) >= 3 else ""
        except ValueError:
            problems.append(Problem(str(path), n + 1, 1, "IN002", f"expected xlabel 'END COLOUR LABEL', got {raw.strip()!r}"))
            continue
        intervals.append((label, prev, end, n + 1, 1))
        prev = end
    if problems:
        raise MoueError(problems)
    return build(intervals, lk, str(path), lambda i: f"line {intervals[i][3]}", alphabet)


def write_textgrid(utt, path: Optional[Path]) -> str:
    """A long-form TextGrid with tiers 'words' and 'phones' (via praatio), as text."""
    from praatio import textgrid
    from praatio.data_classes.interval_tier import IntervalTier

    def us(t: float) -> float:
        return round(t, 6)                 # times to the microsecond: no float noise in the file

    end = us(utt.duration)
    phones = [(us(p.start), us(p.end), p.symbol) for p in utt.phones]
    words = []
    for w in utt.words:
        if w.first_phone >= 0:
            words.append((us(utt.phones[w.first_phone].start), us(utt.phones[w.last_phone].end), w.text))
    tg = textgrid.Textgrid()
    tg.addTier(IntervalTier("words", words, 0, end))
    tg.addTier(IntervalTier("phones", phones, 0, end))
    from moue.lifetime import temp_dir
    with temp_dir("textgrid") as tmp:
        out = Path(tmp) / "x.TextGrid"
        tg.save(str(out), format="long_textgrid", includeBlankSpaces=True)
        return out.read_text(encoding="utf-8")
