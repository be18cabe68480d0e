"""Pass `speech_rate` (paper §8.1): at a fast rate targets are pulled toward the rest position; at a
slow rate they are well pronounced (reached and slightly beyond; bilabials pressed harder). The rate
is measured (phones per second of speech, pauses excluded), given, or per segment (x-rate), against
the language's normal rate; the curves are rules/qualifiers.yaml `speech_rate`."""

from __future__ import annotations

import numpy as np

from moue.lips.state import LipState


def measured_rate(st: LipState) -> float:
    speech = ~st.is_pause
    total = float(np.sum((st.end - st.start)[speech]))
    return float(speech.sum()) / total if total > 0 else 0.0


def factor_at(points, ratio):
    """The curve's factor at a ratio (or at each of an array of ratios); no points: 1."""
    if not points:
        return np.ones_like(ratio) if isinstance(ratio, np.ndarray) else 1.0
    return np.interp(ratio, [p.ratio for p in points], [p.factor for p in points])


def undershoot_v1(st: LipState, params: dict) -> LipState:
    """One rate for the utterance (given, or measured), or each segment's own (st.rates: a document's
    x-rate tags): the targets scaled by the curve's factor, the kept closures' compression by its
    compression factor."""
    curve = st.lang.kb.qualifiers.speech_rate
    normal = st.lang.lk.manifest.speech_rate.normal
    measured = measured_rate(st)
    rate = st.rate if st.rate is not None else measured
    per_segment = st.rates is not None and st.rate is None
    ratio = st.rates / normal if per_segment else rate / normal
    f, fc = factor_at(curve.points, ratio), factor_at(curve.compression, ratio)
    st.rate_used = (rate, rate / normal, float(factor_at(curve.points, rate / normal)))
    if per_segment or f != 1.0 or fc != 1.0:
        keep = st.lang.match_mask(curve.keep, st.base, st.stressed_idx)
        # the others scaled in one pass: x 1.0 where kept is exact, so it is the masked product's bits
        st.kp_v *= np.where(keep, 1.0, np.broadcast_to(f, st.n))[:, None, None]
        lips = st.kp_v[keep][:, :, :2]                # the kept closures' ULH, LLH below rest: compression
        np.multiply(lips, np.broadcast_to(fc, st.n)[keep, None, None], out=lips, where=lips < 0)
        st.kp_v[keep, :, :2] = lips
    if st.trace is not None:
        st.trace.event("speech_rate", "undershoot", st.lang.kb.origin("rules/qualifiers.yaml", ("speech_rate",)),
                       np.arange(st.n), "all", {"rate": st.rates if per_segment else rate, "ratio": ratio,
                                                "factor": f, "compression": fc})
    st.record("speech_rate")
    return st
