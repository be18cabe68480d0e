"""Pass `fap_mapping`: the 7 labial parameters -> MPEG-4 lip and jaw FAPs (expressions/face.yaml).

FAP value (FAPU) = gain x parameter (mm), summed over the parameters driving it, then multiplied by
the FAP's gain curve from the correlation rules (lip compression and stretching)."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.kb.model.names import PARAMS
from moue.faptable import FapTable
from moue.lips.state import LipState


def lip_faps(face) -> list[int]:
    return sorted({faps.resolve(r).number for lf in face.lips for r in lf.faps})


def fap_weights(face) -> tuple[list[int], np.ndarray]:
    used = lip_faps(face)
    weights = np.zeros((len(PARAMS), len(used)))          # mm -> FAPU, one column per driven FAP
    for lf in face.lips:
        for ref in lf.faps:
            weights[PARAMS.index(lf.param), used.index(faps.resolve(ref).number)] += lf.gain
    return used, weights


def linear_v1(st: LipState, params: dict) -> LipState:
    used, weights = st.lang.fap_matrix
    rows = (weights.T @ st.curves.T).astype(np.float32)          # (FAPs, frames) FAPU, contiguous rows
    for g, num in enumerate(st.gain_faps):
        if num in used:
            rows[used.index(num)] *= st.gain(g)
    st.fap_table = FapTable(used, rows)
    st.lip_faps = used
    return st
