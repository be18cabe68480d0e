"""Run the lip model on an Utterance: build the per-segment state, then the declared passes."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from moue.errors import MoueError, Problem, did_you_mean
from moue.kb.model.names import PARAMS
from moue.lips.compiled import compiled
from moue.memo import memo
from moue.lips.registry import run_passes
from moue.lips.state import LipState, Trace
from moue.utterance import Utterance


_WEIGHTS: dict = {}


def emotion_weights(kb, name: str, where: str = "--emotion") -> dict[str, np.ndarray]:
    """Recorded emotion -> (7,) weights of a named emotion (columns normalised to sum 1, paper §7)."""
    return memo(_WEIGHTS, (kb.emotions,), name, lambda: _weights(kb, name, where))


def _weights(kb, name: str, where: str) -> dict[str, np.ndarray]:
    emos = kb.emotions.emotions
    if name not in emos:
        raise MoueError(Problem(where, 1, 1, "IN010", f"unknown emotion '{name}'"
                                + did_you_mean(name, emos) + f"; available: {', '.join(emos)}"))
    m = emos[name].matrix
    rows = {r: np.array([getattr(m[r], p) for p in PARAMS], float) for r in kb.emotions.recorded}
    total = sum(rows.values())
    return {r: w / total for r, w in rows.items() if w.any()}


def qualifier_index(kb, kind: str, value: Optional[str], where: str) -> Optional[int]:
    table = kb.qualifiers.tension if kind == "tension" else kb.qualifiers.articulation
    if value is None:
        return None
    if value not in table:
        raise MoueError(Problem(where, 1, 1, "IN010", f"unknown {kind} degree '{value}'"
                                + did_you_mean(value, table) + f"; available: {', '.join(table)}"))
    return list(table).index(value)


def build_state(kb, utt: Utterance, *, emotion: str = "neutral", emotions: Optional[Sequence[str]] = None,
                tension: Optional[str] = None, articulation: Optional[str] = None, fps: float = 25.0,
                rate: Optional[float] = None, trace: bool = False,
                tensions: Optional[Sequence[Optional[str]]] = None,
                articulations: Optional[Sequence[Optional[str]]] = None, course=None,
                rates: Optional[np.ndarray] = None) -> LipState:
    """emotion: for every segment; emotions: one name per segment (overrides); course: the temporal
    course of the emotion (moue.lips.emotion_course.Course: per segment a mix of named weights; the
    envelopes are the transitions). tension/articulation: for every segment (else each emotion's
    default); tensions/articulations: per segment, None = default."""
    lang = compiled(kb, utt.lang)
    n = len(utt.phones)
    index = lang.index
    base = np.fromiter(map(index.__getitem__, utt.bases), np.int64, n)
    stressed = utt.stressed.copy()
    if course is not None:
        distinct = course.weights
        order = list(course.keys)
        which = course.coef.argmax(axis=1) if len(order) > 1 else np.zeros(n, np.int64)
        qualifier_of = course.emotion
    else:
        names = list(emotions) if emotions is not None else [emotion] * n
        distinct = {e: emotion_weights(kb, e) for e in dict.fromkeys(names)}
        order = list(distinct)
        position = {e: i for i, e in enumerate(order)}
        which = (np.fromiter(map(position.__getitem__, names), np.int64, n) if len(order) > 1
                 else np.zeros(n, np.int64))
        qualifier_of = {e: e for e in order}
    recorded = sorted({r for w in distinct.values() for r in w}, key=kb.emotions.recorded.index)
    # per segment, every recorded emotion's weights side by side: (n, recorded x NP), one gather
    table = np.array([np.concatenate([distinct[e].get(r, np.zeros(len(PARAMS))) for r in recorded])
                      for e in order])                                   # (E, recorded x NP)
    pure = None
    if course is not None:
        w = course.coef @ table if len(order) > 1 else table[which]
        if len(order) > 1:
            pure = course.coef.max(axis=1) == 1.0            # one named weight set, not a mix
    else:
        w = table[which]
    if course is None and len(order) > 1:
        seconds = kb.qualifiers.emotion_transition
        windows = _windows(utt.starts, utt.ends, seconds) if seconds > 0 else None
        pure = steady(which, utt.starts, utt.ends, seconds, windows)
        if seconds > 0:
            window_means(w, *windows, (~pure).nonzero()[0])   # the ramps
    weights = {r: w[:, k * len(PARAMS):(k + 1) * len(PARAMS)] for k, r in enumerate(recorded)}
    q = kb.qualifiers
    t_default = qualifier_index(kb, "tension", tension, "--tension")
    a_default = qualifier_index(kb, "articulation", articulation, "--articulation")
    t_of = np.array([t_default if t_default is not None else list(q.tension).index(
        kb.emotions.emotions[qualifier_of[e]].tension or q.default_tension) for e in order])
    a_of = np.array([a_default if a_default is not None else list(q.articulation).index(
        kb.emotions.emotions[qualifier_of[e]].articulation or q.default_articulation) for e in order])
    tens, arts = t_of[which], a_of[which]
    for given, arr, kind in ((tensions, tens, "tension"), (articulations, arts, "articulation")):
        if given is not None:
            for i, value in enumerate(given):
                if value is not None:
                    arr[i] = qualifier_index(kb, kind, value, f"{kind}=")
    return LipState(lang=lang, base=base, stressed=stressed, start=utt.starts.copy(), end=utt.ends.copy(),
                    emotion_weights=weights, tension=tens, articulation=arts, fps=fps, rate=rate,
                    trace=Trace() if trace else None, emotion_names=order, emotion_of=which, steady=pure,
                    named_weights=distinct, rates=rates,
                    emotion_sources=course.sources if course is not None and trace else None)


def _windows(starts, ends, seconds: float) -> tuple[np.ndarray, np.ndarray]:
    """Per segment, the segments [lo, hi) whose centres lie within +-seconds/2 of its centre."""
    centres = 0.5 * (np.asarray(starts) + np.asarray(ends))
    return centres.searchsorted(centres - seconds / 2, side="left"), centres.searchsorted(centres + seconds / 2, side="right")


def steady(which: np.ndarray, starts, ends, seconds: float, windows=None) -> np.ndarray:
    """Segments whose whole smoothing window has their own emotion: their weights are that emotion's."""
    if seconds <= 0:
        return np.ones(len(which), bool)
    lo, hi = windows if windows is not None else _windows(starts, ends, seconds)
    runs = np.concatenate([[0], (which[1:] != which[:-1]).cumsum()])    # run number of each segment
    return runs[hi - 1] == runs[lo]


def window_means(w: np.ndarray, lo: np.ndarray, hi: np.ndarray, idx: np.ndarray) -> None:
    """A change of emotion is a ramp, not a step (paper §7 weights, rules/qualifiers.yaml
    emotion_transition): rows idx of w (in place) become the mean of rows lo..hi-1 of w, the segments
    whose centres lie within +-seconds/2 of theirs (`_windows`). Columns still sum to 1. Each window
    is summed directly, in order (windows are a few segments long), so a segment's weights do not
    depend on how far into the document it lies; all the means are taken before any row is written."""
    lo, hi = lo[idx], hi[idx]
    size = hi - lo
    total = w[lo]
    for d in range(1, int(size.max(initial=0))):
        more = (d < size).nonzero()[0]
        total[more] += w[lo[more] + d]
    w[idx] = total / size[:, None]


def run_lips(kb, utt: Utterance, lean: bool = False, **kw) -> LipState:
    """build_state + the declared passes; ``lean``: intermediates freed as soon as no pass needs them."""
    st = build_state(kb, utt, **kw)
    return run_passes(kb, st, lean)
