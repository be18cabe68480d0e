"""Pass `emotion_blend` (paper §7): targets = per-parameter interpolation among the recorded emotions.

Each segment carries the weights of its emotion's 7x7 matrix (columns normalised to sum 1): for the
paper's mild-joy, LW of /b/ in /'aba/ = 0.2 * N_aba + 0.8 * J_aba.
"""

from __future__ import annotations

import numpy as np

from moue.lips.state import LipState


def matrix_v1(st: LipState, params: dict) -> LipState:
    if len(st.targets_by_emotion) == 1:
        return st
    out = np.zeros_like(st.targets)
    for emo, t in st.targets_by_emotion.items():
        w = st.emotion_weights[emo]                  # (n, NP)
        out[..., :2] += w[:, None, :, None] * t[..., :2]
        out[..., 2] += w[:, None, :] * t[..., 2]
    st.targets = out
    if st.trace is not None:
        st.trace.event("emotion_blend", "matrix", "rules/emotions.yaml", np.arange(st.n), "all",
                       {k: v for k, v in st.emotion_weights.items()})
    return st
