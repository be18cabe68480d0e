"""The temporal course of the lips' emotion (paper §5 on §7): an affect is one event, on the face and
on the lips.

Each segment's emotion weights (the 7x7 matrices of §7, per parameter) are the envelope-weighted mix
of the tag's emotion at its intensity and the emotion around the tag:

    w = (1 - env) * w_outer + env * w(emotion, intensity)

where env is the face expression's onset/apex/offset envelope (moue.face.expressions.timing: the
tag's delay, duration, onset, offset) at the segment's centre. So speech under a smile starts
neutral and becomes the smile as the smile appears, and lets it go as it fades.

Intensity is continuous (§5 "intensity"): w(emotion, x) interpolates linearly between neutral at 0,
the blends of rules/emotions.yaml `intensity_blends` at their declared intensities (Table 1's
mild-joy at 0.5) and the pure emotion at 1; beyond 1 it continues along neutral -> pure (anger at 1.5,
Fig. 4: tighter lips, teeth clenched). The FAP range check of moue.pipeline keeps it within a face.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from moue.kb.model.names import PARAMS
from moue.lips.run import emotion_weights
from moue.memo import memo


@dataclass
class Course:
    """Per segment, the coefficients of a few named weight sets (rows sum to 1)."""

    keys: list[str]                          # names of the weight sets; keys[0] is the outer default
    weights: dict[str, dict]                 # key -> recorded emotion -> (NP,) weights
    emotion: dict[str, str]                  # key -> the emotion whose tension/articulation it takes
    coef: np.ndarray                         # (n, K)
    sources: Optional[list] = field(default=None)    # per segment: [(key, coefficient, why)] (explain)
    strength: dict = field(default_factory=dict)      # key -> the intensity of its emotion (default 1)


def key_of(kb, emotion: str, intensity: Optional[float]) -> str:
    """The name of an emotion at an intensity: the emotion itself at 1 (or None), a declared blend at its
    intensity (joy at 0.5: mild-joy), else 'joy@0.3'."""
    if intensity is None or intensity == 1.0:
        return emotion
    for a in kb.emotions.intensity_blends.get(emotion, []):
        if a.at == intensity:
            return a.emotion
    return f"{emotion}@{intensity:g}"


_AT: dict = {}


def weights_at(kb, emotion: str, intensity: Optional[float], where: str = "--emotion") -> dict[str, np.ndarray]:
    """Recorded emotion -> (NP,) weights of an emotion at an intensity (see the module docstring)."""
    if intensity is None or intensity == 1.0:
        return emotion_weights(kb, emotion, where)
    return memo(_AT, (kb.emotions,), (emotion, float(intensity)), lambda: _at(kb, emotion, float(intensity), where))


def _at(kb, emotion: str, x: float, where: str) -> dict[str, np.ndarray]:
    top = kb.emotions.intensity_max
    if top is not None:
        x = min(x, top.value)                 # beyond it the lips show the largest declared intensity
    pure = emotion_weights(kb, emotion, where)
    anchors = [(0.0, emotion_weights(kb, "neutral", where))]
    anchors += [(a.at, emotion_weights(kb, a.emotion, where)) for a in kb.emotions.intensity_blends.get(emotion, [])]
    anchors.append((1.0, pure))
    if x >= 1.0:                        # beyond the pure emotion: on along neutral -> pure
        (_, lo), (hi_x, hi) = anchors[0], anchors[-1]
        t = x
    else:
        k = next(i for i in range(1, len(anchors)) if x <= anchors[i][0])
        (lo_x, lo), (hi_x, hi) = anchors[k - 1], anchors[k]
        t = (x - lo_x) / (hi_x - lo_x)
    names = list(dict.fromkeys([*lo, *hi]))
    zero = np.zeros(len(PARAMS))
    return {r: (1 - t) * lo.get(r, zero) + t * hi.get(r, zero) for r in names}


def envelope_at(t: np.ndarray, start: int, on: int, apex: int, off: int, fps: float) -> np.ndarray:
    """The expression envelope of moue.face.expressions.Instance (frames) at times t (s): a linear rise
    over the onset, 1 over the apex, a linear fall over the offset, 0 outside."""
    a = start / fps
    b, c, d = a + on / fps, a + (on + apex) / fps, a + (on + apex + off) / fps
    env = np.zeros(len(t))
    rise = (t >= a) & (t < b)
    env[rise] = (t[rise] - a) / (b - a)
    env[(t >= b) & (t <= c)] = 1.0
    fall = (t > c) & (t < d)
    env[fall] = 1.0 - (t[fall] - c) / (d - c)
    return env


def phase(env: float, t: float, start: int, on: int, apex: int, fps: float) -> str:
    if env <= 0:
        return "outside"
    if env >= 1:
        return "apex"
    return "onset" if t < (start + on) / fps else "offset"


def course(kb, utt, instances, default: str, intensity: Optional[float], fps: float,
           explain: bool = False, path: str = "") -> Course:
    """The lips' emotion of every segment of ``utt``: the outer ``default`` (at ``intensity``), and each
    affect of the document: the face's own expression instances (moue.face.expressions.instantiate:
    the same event, timing and intensity), outer tags first. ``path``: the document (for errors)."""
    n = utt.n
    outer = key_of(kb, default, intensity)
    keys = [outer]
    weights = {outer: weights_at(kb, default, intensity)}
    emotion = {outer: default}
    strength = {outer: 1.0 if intensity is None else float(intensity)}
    coef = np.zeros((n, 1))
    coef[:, 0] = 1.0
    sources = [[(outer, 1.0, "--emotion" if default != "neutral" or intensity not in (None, 1.0) else "default")]
               for _ in range(n)] if explain else None
    affects = [i for i in instances or () if i.emotion is not None and i.depth >= 0]
    if not affects:
        return Course(keys, weights, emotion, coef, sources, strength)
    centres = 0.5 * (utt.starts + utt.ends)
    for inst in sorted(affects, key=lambda i: i.depth):
        start, on, apex, off = inst.start, inst.onset, inst.apex, inst.offset
        a, d = start / fps, (start + on + apex + off) / fps
        lo, hi = int(centres.searchsorted(a, "left")), int(centres.searchsorted(d, "right"))
        if hi <= lo:
            continue
        env = envelope_at(centres[lo:hi], start, on, apex, off, fps)
        x = None if inst.intensity == 1.0 else inst.intensity
        where = f"{path}:{inst.line}"
        key = key_of(kb, inst.emotion, x)
        if key not in weights:
            weights[key] = weights_at(kb, inst.emotion, x, where)
            emotion[key] = inst.emotion
            strength[key] = float(inst.intensity)
            keys.append(key)
            coef = np.concatenate([coef, np.zeros((n, 1))], axis=1)
        k = keys.index(key)
        part = coef[lo:hi]
        part *= (1.0 - env)[:, None]
        part[:, k] += env
        if sources is not None:
            for i, e in zip(range(lo, hi), env.tolist()):
                if e > 0:
                    why = (f"<{inst.tag}> {where} affect {inst.emotion}, intensity {inst.intensity:g}, "
                           f"{phase(e, centres[i], start, on, apex, fps)} (envelope {e:.2f})")
                    sources[i] = [(kk, c * (1 - e), w) for kk, c, w in sources[i]] + [(key, e, why)]
    return Course(keys, weights, emotion, coef, sources, strength)
