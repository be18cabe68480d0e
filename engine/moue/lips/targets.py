"""Pass `targets` (paper §6): the target points of each viseme in its context.

Vowels take their targets in the context of the nearest non-vowel on each side (consonant or pause);
consonants in the context of the flanking vowels, V1 and V2 of paper §8 (a pause counts as a context:
when the table has no pause context, the consonant takes the other flank's vowel, and with pauses on
both sides the vowel of the weakest level of the hierarchy).
"""

from __future__ import annotations

import numpy as np

from moue.errors import MoueError, Problem
from moue.lips.compiled import CONSONANT_CODE, NP, PAUSE_CODE, VOWEL_CODE
from moue.lips.state import LipState, next_index, prev_index


def contexts(st: LipState) -> tuple[np.ndarray, np.ndarray]:
    """Context segment index on each side (-1 = utterance edge, read as a pause)."""
    vowel = st.is_vowel
    non_vowel = ~vowel
    v_or_p = vowel | st.is_pause
    left = np.where(vowel, prev_index(non_vowel), prev_index(v_or_p))
    right = np.where(vowel, next_index(non_vowel), next_index(v_or_p))
    return left, right


def lookup_v1(st: LipState, params: dict) -> LipState:
    st.left, st.right = contexts(st)
    lang = st.lang
    ctx_l = np.where(st.left >= 0, st.base[np.maximum(st.left, 0)], 0)
    ctx_r = np.where(st.right >= 0, st.base[np.maximum(st.right, 0)], 0)
    weakest = _weakest_vowel(lang)
    st.tables = {}
    for emo in st.emotion_weights:
        table = lang.table(emo)
        if table is None:
            raise MoueError(Problem(lang.lk.manifest_path, 1, 1, "KB025",
                                    f"language '{lang.id}' has no viseme table for the recorded emotion '{emo}'; "
                                    f"add files.visemes.{emo} (or run `moue kb derive-emotions`)"))
        st.tables[emo] = table
    first = "neutral" if "neutral" in st.tables else next(iter(st.tables))
    st.targets = _targets(st, st.tables[first], ctx_l, ctx_r, weakest)   # without emotion_blend: neutral
    kept = {id(st.tables[first]): st.targets.copy()} if len(st.tables) > 1 else {}

    def lookup(table, idx=None):
        """Targets from a table (of the segments ``idx``, default all); the first table's were computed
        above (callers must not modify them)."""
        hit = kept.get(id(table))
        if hit is not None:
            return hit if idx is None else hit[idx]
        return _targets(st, table, ctx_l, ctx_r, weakest, idx)

    st.lookup = lookup
    if st.trace is not None:
        st.trace.event("targets", "table", lang.lk.viseme_paths.get("neutral", ""), np.arange(st.n), "all",
                       {"ctx_l": ctx_l, "ctx_r": ctx_r})
    return st


def _weakest_vowel(lang) -> int:
    levels = lang.lk.coarticulation.hierarchy
    return lang.index[levels[-1][0]]


def _targets(st, table, ctx_l, ctx_r, weakest, idx=None) -> np.ndarray:
    base = st.base if idx is None else st.base[idx]
    code = st.lang.type_code[base]
    if idx is not None:
        ctx_l, ctx_r = ctx_l[idx], ctx_r[idx]
    out = np.zeros((len(base), 2, NP, 4))         # apex, onset-side middle, apex time, offset-side value
    vi = (code == VOWEL_CODE).nonzero()[0]
    if len(vi):
        b = base[vi]
        s = (st.stressed if idx is None else st.stressed[idx])[vi].astype(np.intp)
        out[vi, 0] = table.vowel[b, s, ctx_l[vi]]
        out[vi, 1] = table.vowel[b, s, ctx_r[vi]]
    ci = (code == CONSONANT_CODE).nonzero()[0]
    if len(ci):
        b = base[ci]
        t1 = table.consonant[b, ctx_l[ci]]
        t2 = table.consonant[b, ctx_r[ci]]
        miss1 = np.isnan(t1[:, 0, 0])
        miss2 = np.isnan(t2[:, 0, 0])
        t1 = np.where(miss1[:, None, None], t2, t1)
        t2 = np.where(miss2[:, None, None], t1, t2)
        both = np.isnan(t1[:, 0, 0])
        if both.any():
            t1[both] = t2[both] = table.consonant[b[both], weakest]
        # (apex, time) -> (apex, middle = apex, time, offset-side value = apex), both sides at once
        both = np.empty((len(ci), 2) + t1.shape[1:])
        both[:, 0], both[:, 1] = t1, t2
        out[ci] = both[..., [0, 0, 1, 0]]
    out[code == PAUSE_CODE, :, :, 2] = 0.5
    return out
