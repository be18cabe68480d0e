"""Pass `speech_rate` (paper §8.1): at a fast rate targets are pulled toward the rest position; at a
slow rate lips fully reach them. The rate is measured (phones per second of speech, pauses excluded)
or given, against the language's normal rate; the scaling curve is rules/qualifiers.yaml."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from moue.lips.state import LipState


def measured_rate(st: LipState) -> float:
    speech = ~st.is_pause
    total = float(np.sum((st.end - st.start)[speech]))
    return float(speech.sum()) / total if total > 0 else 0.0


def factor_for(curve, ratio: float) -> float:
    xs = [p.ratio for p in curve.points]
    ys = [p.factor for p in curve.points]
    return float(np.interp(ratio, xs, ys))


def undershoot_v1(st: LipState, params: dict) -> LipState:
    curve = st.lang.kb.qualifiers.speech_rate
    normal = st.lang.lk.manifest.speech_rate.normal
    if st.rates is not None and st.rate is None:       # per segment: a document's x-rate tags
        return _per_segment(st, curve, normal)
    rate = st.rate if st.rate is not None else measured_rate(st)
    ratio = rate / normal
    f = factor_for(curve, ratio)
    st.rate_used = (rate, ratio, f)
    fc = factor_for(SimpleNamespace(points=curve.compression), ratio) if curve.compression else 1.0
    if f != 1.0 or fc != 1.0:
        keep = st.lang.match_mask(curve.keep, st.base, st.stressed_idx)
        if f != 1.0:
            st.kp_v[~keep] *= f
        if fc != 1.0 and keep.any():           # compression (below rest) of the kept closures
            lips = st.kp_v[keep][:, :, :2]      # ULH, LLH
            np.multiply(lips, fc, out=lips, where=lips < 0)
            st.kp_v[keep, :, :2] = lips
    if st.trace is not None:
        st.trace.event("speech_rate", "undershoot", st.lang.kb.origin("rules/qualifiers.yaml", ("speech_rate",)),
                       np.arange(st.n), "all",
                       {"rate": rate, "ratio": ratio, "factor": f, "compression": fc})
    st.record("speech_rate")
    return st


def _per_segment(st: LipState, curve, normal: float) -> LipState:
    """The same scaling with each segment's own rate (st.rates)."""
    ratio = st.rates / normal
    f = np.interp(ratio, [p.ratio for p in curve.points], [p.factor for p in curve.points])
    fc = (np.interp(ratio, [p.ratio for p in curve.compression], [p.factor for p in curve.compression])
          if curve.compression else np.ones(st.n))
    keep = st.lang.match_mask(curve.keep, st.base, st.stressed_idx)
    st.kp_v[~keep] *= f[~keep, None, None]
    lips = st.kp_v[keep][:, :, :2]
    np.multiply(lips, fc[keep, None, None], out=lips, where=lips < 0)
    st.kp_v[keep, :, :2] = lips
    rate = measured_rate(st)
    st.rate_used = (rate, rate / normal, float(np.interp(rate / normal, [p.ratio for p in curve.points],
                                                         [p.factor for p in curve.points])))
    if st.trace is not None:
        st.trace.event("speech_rate", "undershoot", st.lang.kb.origin("rules/qualifiers.yaml", ("speech_rate",)),
                       np.arange(st.n), "all", {"rate": st.rates, "ratio": ratio, "factor": f, "compression": fc})
    st.record("speech_rate")
    return st
