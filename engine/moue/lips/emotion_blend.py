"""Pass `emotion_blend` (paper §7): targets = per-parameter interpolation among the recorded emotions.

Each segment carries the weights of its emotion's 7x7 matrix (columns normalised to sum 1): for the
paper's mild-joy, LW of /b/ in /'aba/ = 0.2 * N_aba + 0.8 * J_aba.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from moue.lips.state import LipState


def matrix_v1(st: LipState, params: dict) -> LipState:
    if list(st.tables) == ["neutral"]:
        return st
    weights = st.emotion_weights
    if all(np.all(w == w[0]) for w in weights.values()):
        # one emotion for the whole utterance: blend the (small) tables once, then look up once
        vowel = sum(weights[e][0][None, None, None, :, None] * t.vowel for e, t in st.tables.items())
        cons = sum(weights[e][0][None, None, :, None] * t.consonant for e, t in st.tables.items())
        st.targets = st.lookup(SimpleNamespace(vowel=vowel, consonant=cons))
    else:
        out = np.zeros_like(st.targets)
        for emo, table in st.tables.items():
            w = weights[emo]                         # (n, NP)
            idx = np.flatnonzero(w.any(axis=1))      # only the segments this table weighs in
            if len(idx) == len(w):
                out += w[:, None, :, None] * st.lookup(table)
            elif len(idx):
                out[idx] += w[idx, None, :, None] * st.lookup(table, idx)
        st.targets = out
    if st.trace is not None:
        st.trace.event("emotion_blend", "matrix", st.lang.kb.origin("rules/emotions.yaml", ("emotions",)),
                       np.arange(st.n), "all",
                       {k: v for k, v in st.emotion_weights.items()})
    return st
