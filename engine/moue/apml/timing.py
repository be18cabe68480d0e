"""Tag spans to time (paper §5: "the time of the speech embedded in the tag") and <pause>/<boundary>.

A tag's time span runs from the start of the first word inside it to the end of the last one. An
empty tag, or a tag with no word, sits at the word boundary where it occurs (zero length).
`<pause sec="S"/>` makes the silence at that point at least S seconds (a pause is inserted, and the
rest of the utterance shifted, when there is none); `<boundary/>` makes it at least the language's
minor-phrase pause (the ',' pause of the built-in model, else 0.3 s).
"""

from __future__ import annotations

from typing import Optional

import bisect

import numpy as np

from moue.utterance import Phone, Utterance, Word


def boundary_time(utt: Utterance, pos: int) -> tuple[float, int]:
    """(time, index of the first phone after it) of the word boundary at text position pos."""
    before = [w for w in utt.words if w.first_phone >= 0 and w.char_end <= pos]
    if not before:
        first = next((w for w in utt.words if w.first_phone >= 0), None)
        i = first.first_phone if first else 0
        return utt.phones[i].start, i
    w = before[-1]
    i = w.last_phone + 1
    return utt.phones[w.last_phone].end, i


def insert_pauses(utt: Utterance, events: list[tuple[int, float]]) -> tuple[Utterance, list[tuple[float, float]]]:
    """Make the silence at each (text position, seconds) at least that long. Returns the new utterance
    and the (time, seconds) of silence added (for the audio).

    Each event's boundary is found on the original utterance (bisect over the spoken words); the pause
    it lengthens is a slot: an existing pause phone, or a new one before a phone. Every slot's growth is
    applied in one pass at the end, so 1,500 pauses cost one pass, not 1,500 (issue 29, RES1)."""
    phones = utt.phones
    spoken = [w for w in utt.words if w.first_phone >= 0]
    ends = [w.char_end for w in spoken]
    pause = next((p.symbol for p in phones if p.base == "pause"), "#")
    grow: dict[int, float] = {}            # existing pause phone -> seconds added
    new: dict[int, float] = {}             # a new pause before this phone (len(phones): at the end) -> seconds
    for pos, sec in sorted(events):
        k = bisect.bisect_right(ends, pos) - 1
        i = (spoken[k].last_phone + 1) if k >= 0 else (spoken[0].first_phone if spoken else 0)
        if i < len(phones) and phones[i].base == "pause":
            slot, table, have = i, grow, phones[i].end - phones[i].start
        elif i > 0 and phones[i - 1].base == "pause":
            slot, table, have = i - 1, grow, phones[i - 1].end - phones[i - 1].start
        else:
            slot, table, have = i, new, 0.0
        extra = sec - (have + table.get(slot, 0.0))
        if extra > 1e-9:
            table[slot] = table.get(slot, 0.0) + extra
    if not grow and not new:
        return utt, []
    out: list[Phone] = []
    added: list[tuple[float, float]] = []
    index: list[int] = []                  # original phone index -> its index in the new list
    shift = 0.0
    for k in range(len(phones) + 1):
        if k in new:                       # a new pause at the boundary before phone k
            t = (phones[k - 1].end if k > 0 else phones[0].start if phones else 0.0) + shift
            out.append(Phone(pause, "pause", False, t, t + new[k], -1))
            added.append((t, new[k]))
            shift += new[k]
        if k == len(phones):
            break
        p = phones[k]
        index.append(len(out))
        g = grow.get(k, 0.0)
        out.append(p._replace(start=p.start + shift, end=p.end + shift + g))
        if g:
            added.append((p.end + shift, g))
            shift += g
    words = [w if w.first_phone < 0 else Word(w.text, w.char_start, w.char_end, index[w.first_phone],
                                               index[w.last_phone]) for w in utt.words]
    return Utterance(utt.lang, out, words, utt.text, utt.source), added


class WordIndex:
    """The spoken words of an utterance sorted by text position, for fast span lookups."""

    def __init__(self, utt: Utterance):
        self.words = [w for w in utt.words if w.first_phone >= 0]
        self.starts = [w.char_start for w in self.words]
        self.ends = [w.char_end for w in self.words]
        self.utt = utt

    def time(self, char_start: int, char_end: int) -> tuple[float, float]:
        i = bisect.bisect_right(self.ends, char_start)        # first word ending after the span starts
        j = bisect.bisect_left(self.starts, char_end) - 1     # last word starting before it ends
        if i > j:
            t, _ = boundary_time(self.utt, char_start)
            return t, t
        return self.utt.phones[self.words[i].first_phone].start, self.utt.phones[self.words[j].last_phone].end


    def spans(self, char_start: np.ndarray, char_end: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """time() of many spans at once."""
        phones = self.utt.phones
        first = np.array([phones[w.first_phone].start for w in self.words] or [0.0])
        last = np.array([phones[w.last_phone].end for w in self.words] or [0.0])
        i = np.array(self.ends).searchsorted(char_start, side="right")
        j = np.array(self.starts).searchsorted(char_end, side="left") - 1
        ok = i <= j
        t0 = np.where(ok, first[np.minimum(i, len(first) - 1)], 0.0)
        t1 = np.where(ok, last[np.maximum(j, 0)], 0.0)
        for k in (~ok).nonzero()[0]:                      # spans with no word: a boundary time
            t0[k] = t1[k] = boundary_time(self.utt, int(char_start[k]))[0]
        return t0, t1


_INDEX: dict[int, WordIndex] = {}


def word_index(utt: Utterance) -> WordIndex:
    index = _INDEX.get(id(utt))
    if index is None or index.utt is not utt:
        _INDEX.clear()
        index = _INDEX[id(utt)] = WordIndex(utt)
    return index


def tag_time(utt: Utterance, char_start: int, char_end: int) -> tuple[float, float]:
    """Start and end time of the speech inside a character span."""
    return word_index(utt).time(char_start, char_end)


def tag_times(utt: Utterance, tags) -> tuple[np.ndarray, np.ndarray]:
    """tag_time of every tag, vectorised."""
    cs = np.fromiter((t.char_start for t in tags), np.int64, len(tags))
    ce = np.fromiter((t.char_end for t in tags), np.int64, len(tags))
    return word_index(utt).spans(cs, ce)


def _rate_tags(utt: Utterance, doc):
    tags = [t for t in doc.tags if "rate" in t.expressivity]
    if not tags or not utt.phones:
        return []
    t0, t1 = tag_times(utt, tags)
    mids = 0.5 * (utt.starts + utt.ends)
    return [(tag, (mids >= a) & (mids < b)) for tag, a, b in
            sorted(zip(tags, t0.tolist(), t1.tolist()), key=lambda x: x[0].depth)]


def apply_doc_rates(utt: Utterance, doc) -> Utterance:
    """The document's x-rate tags (paper §8.1): the phones inside each (the innermost tag wins) spoken at
    its rate, every later phone shifted."""
    tagged = _rate_tags(utt, doc)
    if not tagged:
        return utt
    starts, ends = utt.starts, utt.ends
    dur = ends - starts
    speech = ~utt.pauses
    scale = np.ones(len(dur))
    for tag, inside in tagged:
        spoken = inside & speech
        total = float(dur[spoken].sum())
        if spoken.any() and total > 0:
            scale[inside] = (spoken.sum() / total) / tag.expressivity["rate"]
    new = dur * scale
    ends2 = starts[0] + np.cumsum(new)
    starts2 = ends2 - new
    phones = [p._replace(start=float(s0), end=float(e0)) for p, s0, e0 in zip(utt.phones, starts2, ends2)]
    return Utterance(utt.lang, phones, utt.words, utt.text, utt.source)


def segment_rates(utt: Utterance, doc) -> Optional[np.ndarray]:
    """Per phone, the rate the lips take (paper §8.1): its x-rate tag's, else the rate of the speech
    outside every such tag; None when no tag sets a rate."""
    tagged = _rate_tags(utt, doc)
    if not tagged:
        return None
    out = np.full(utt.n, np.nan)
    for tag, inside in tagged:
        out[inside] = tag.expressivity["rate"]
    speech = ~utt.pauses
    rest = speech & np.isnan(out)
    total = float((utt.ends - utt.starts)[rest].sum())
    own = rest.sum() / total if total > 0 else utt.speech_rate()
    return np.where(np.isnan(out), own, out)


def minor_pause(lk) -> float:
    sp = lk.speech
    if sp is not None and "," in sp.durations.pauses:
        return sp.durations.pauses[","] / 1000.0
    return 0.3


def apply_doc_pauses(utt: Utterance, doc, lk) -> tuple[Utterance, list]:
    """The document's own timing on the speech: its x-rate tags (apply_doc_rates; the CLI refuses them
    with Festival, whose audio they would not match), then its <pause>s and <boundary>s."""
    utt = apply_doc_rates(utt, doc)
    events = list(doc.pauses) + [(p, minor_pause(lk)) for p in doc.boundaries]
    return insert_pauses(utt, events) if events else (utt, [])


def wav_seconds(wav_bytes: bytes) -> float:
    import io
    import wave
    with wave.open(io.BytesIO(wav_bytes)) as w:
        return w.getnframes() / w.getframerate()


def silence_into_wav(wav_bytes: bytes, added: list[tuple[float, float]]) -> bytes:
    """Insert silence into RIFF PCM audio at the given (time, seconds), latest first."""
    import io
    import wave
    with wave.open(io.BytesIO(wav_bytes)) as w:
        params = w.getparams()
        frames = w.readframes(w.getnframes())
    width = params.sampwidth * params.nchannels
    for at, sec in sorted(added, reverse=True):
        k = int(round(at * params.framerate)) * width
        frames = frames[:k] + b"\x00" * (int(round(sec * params.framerate)) * width) + frames[k:]
    out = io.BytesIO()
    with wave.open(out, "wb") as w:
        w.setparams(params)
        w.writeframes(frames)
    return out.getvalue()

