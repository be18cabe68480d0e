"""Run the lip model on an Utterance: build the per-segment state, then the declared passes."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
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
        raise MoueError(Problem(where, NOWHERE, 0, "IN010", f"unknown emotion '{name}'"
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
        raise MoueError(Problem(where, NOWHERE, 0, "IN010", f"unknown {kind} degree '{value}'"
                                + did_you_mean(value, table) + f"; available: {', '.join(table)}"))
    return list(table).index(value)


def build_state(kb, utt: Utterance, *, emotion: str = "neutral", tension: Optional[str] = None,
                articulation: Optional[str] = None, fps: float = 25.0, rate: Optional[float] = None,
                trace: bool = False, tensions: Optional[Sequence[Optional[str]]] = None,
                articulations: Optional[Sequence[Optional[str]]] = None, course=None,
                rates: Optional[np.ndarray] = None) -> LipState:
    """emotion: for every segment; course: the temporal course of the emotion instead
    (moue.lips.emotion_course.Course: per segment a mix of named weights, the envelopes being the
    transitions). tension/articulation: for every segment (else each emotion's default);
    tensions/articulations: per segment, None = default. rates: per segment speech rates."""
    lang = compiled(kb, utt.lang)
    n = utt.n
    index = lang.index
    base = np.fromiter(map(index.__getitem__, utt.bases), np.int64, n)
    stressed = utt.stressed.copy()
    if course is None:
        from moue.lips.emotion_course import course as course_of
        course = course_of(kb, utt, None, emotion, None, fps)
    distinct = course.weights
    order = list(course.keys)
    which = course.coef.argmax(axis=1) if len(order) > 1 else np.zeros(n, np.int64)
    recorded = sorted({r for w in distinct.values() for r in w}, key=kb.emotions.recorded.index)
    # per segment, every recorded emotion's weights side by side: (n, recorded x NP), one gather
    table = np.array([np.concatenate([distinct[e].get(r, np.zeros(len(PARAMS))) for r in recorded])
                      for e in order])                                   # (E, recorded x NP)
    if len(order) > 1:
        w = course.coef @ table
        pure = course.coef.max(axis=1) == 1.0            # one named weight set, not a mix
    else:
        w, pure = table[which], None
    weights = {r: w[:, k * len(PARAMS):(k + 1) * len(PARAMS)] for k, r in enumerate(recorded)}
    q = kb.qualifiers
    t_default = qualifier_index(kb, "tension", tension, "--tension")
    a_default = qualifier_index(kb, "articulation", articulation, "--articulation")
    t_of = np.array([t_default if t_default is not None else list(q.tension).index(
        kb.emotions.emotions[course.emotion[e]].tension or q.default_tension) for e in order])
    a_of = np.array([a_default if a_default is not None else list(q.articulation).index(
        kb.emotions.emotions[course.emotion[e]].articulation or q.default_articulation) for e in order])
    tens, arts = t_of[which], a_of[which]
    factors = None
    if len(order) > 1 or course.strength.get(order[0], 1.0) != 1.0:
        # every emotion present moves the qualifiers by its coefficient x intensity (paper §4: a mild
        # emotion shows fewer movements): factor = 1 + sum_k coef_k x intensity_k x (factor_k - 1), so
        # there is no step where another emotion becomes the dominant one, and intensity 0 changes nothing
        tn, an = list(q.tension), list(q.articulation)
        per_key = np.array([[q.tension[tn[t]].compression, q.tension[tn[t]].stretching,
                             q.articulation[an[a]].amplitude] for t, a in zip(t_of, a_of)])      # (K, 3)
        s = np.array([course.strength.get(k, 1.0) for k in order])
        factors = 1.0 + (course.coef * s[None, :]) @ (per_key - 1.0)                              # (n, 3)
        factors = np.maximum(factors, 0.0)
        if t_default is not None:
            factors[:, :2] = per_key[0, :2]
        if a_default is not None:
            factors[:, 2] = per_key[0, 2]
    for given, arr, kind in ((tensions, tens, "tension"), (articulations, arts, "articulation")):
        if given is not None:
            for i, value in enumerate(given):
                if value is not None:
                    arr[i] = qualifier_index(kb, kind, value, f"{kind}=")
                    if factors is not None:              # a tag's own degree is taken as it is
                        if kind == "tension":
                            named = q.tension[list(q.tension)[arr[i]]]
                            factors[i, :2] = (named.compression, named.stretching)
                        else:
                            factors[i, 2] = q.articulation[list(q.articulation)[arr[i]]].amplitude
    return LipState(lang=lang, base=base, stressed=stressed, start=utt.starts.copy(), end=utt.ends.copy(),
                    emotion_weights=weights, tension=tens, articulation=arts, fps=fps, rate=rate,
                    trace=Trace() if trace else None, emotion_names=order, emotion_of=which, steady=pure,
                    named_weights=distinct, rates=rates, qualifier_factors=factors,
                    emotion_sources=course.sources if course is not None and trace else None)


def run_lips(kb, utt: Utterance, lean: bool = False, **kw) -> LipState:
    """build_state + the declared passes; ``lean``: intermediates freed as soon as no pass needs them."""
    st = build_state(kb, utt, **kw)
    return run_passes(kb, st, lean)
