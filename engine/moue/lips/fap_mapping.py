"""Pass `fap_mapping`: the 7 labial parameters -> MPEG-4 lip and jaw FAPs (expressions/face.yaml).

FAP value (FAPU) = gain x parameter (mm), summed over the parameters driving it, then multiplied by
the FAP's gain curve from the correlation rules (lip compression and stretching)."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.kb.model_base import PARAMS
from moue.lips.state import LipState


def lip_faps(face) -> list[int]:
    return sorted({faps.resolve(r).number for lf in face.lips for r in lf.faps})


def linear_v1(st: LipState, params: dict) -> LipState:
    face = st.lang.kb.face
    out = np.zeros((len(st.frames), faps.N_FAPS))
    for lf in face.lips:
        col = st.curves[:, PARAMS.index(lf.param)] * lf.gain
        for ref in lf.faps:
            out[:, faps.resolve(ref).number - 1] += col
    for g, num in enumerate(st.gain_faps):
        out[:, num - 1] *= st.gains[:, g]
    st.faps = out
    st.lip_faps = lip_faps(face)
    return st
