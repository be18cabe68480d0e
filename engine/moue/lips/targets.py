"""Pass `targets` (paper §6): the target points of each viseme in its context.

Vowels take their targets in the context of the nearest non-vowel on each side (consonant or pause);
consonants in the context of the flanking vowels, V1 and V2 of paper §8 (a pause counts as a context:
when the table has no pause context, the consonant takes the other flank's vowel, and with pauses on
both sides the vowel of the weakest level of the hierarchy).
"""

from __future__ import annotations

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem
from moue.lips.compiled import CONSONANT_CODE, NP, PAUSE_CODE, VOWEL_CODE
from moue.lips.state import LipState, TableRows, next_index, prev_index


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
            raise MoueError(Problem(lang.lk.manifest_path, NOWHERE, 0, "KB025",
                                    f"language '{lang.id}' has no viseme table for the recorded emotion '{emo}'; "
                                    f"add files.visemes.{emo} (or run `moue kb derive-emotions`)"))
        st.tables[emo] = table
    first = "neutral" if "neutral" in st.tables else next(iter(st.tables))
    keys = _keys(st, ctx_l, ctx_r)

    def lookup(table, idx=None, keyed=False):
        """Targets from a table: of the segments ``idx``, a new array; of all (default), TableRows;
        ``keyed``: (the table's rows, the segments' row numbers in them) instead."""
        rows, k = _rows_and_keys(st, table, keys, weakest, idx)
        if keyed:
            return rows, k
        return TableRows(rows, k) if idx is None else rows[k]

    st.targets = lookup(st.tables[first])              # without emotion_blend: neutral
    st.lookup = lookup
    if st.trace is not None:
        st.trace.event("targets", "table", lang.lk.viseme_paths.get("neutral", ""), np.arange(st.n), "all",
                       {"ctx_l": ctx_l, "ctx_r": ctx_r})
    return st


def _weakest_vowel(lang) -> int:
    levels = lang.lk.coarticulation.hierarchy
    return lang.index[levels[-1][0]]


def rows_of(table) -> tuple[np.ndarray, np.ndarray, int]:
    """A table as one array of target rows (R, NP, 4), made once per table: the vowels by (base,
    stressed, context), then the consonants by (base, context) with (apex, time) spread to (apex,
    middle = apex, time, offset-side value = apex), then the pause row (0, apex time 0.5). Also the
    consonant rows without an entry (a pause context) and where the consonant rows start. Kept on the
    table object itself, so a blend made for one utterance takes its rows with it."""
    hit = getattr(table, "rows_", None)
    if hit is None:
        vowel = table.vowel.reshape(-1, NP, 4)
        cons = table.consonant[..., [0, 0, 1, 0]].reshape(-1, NP, 4)
        pause = np.zeros((1, NP, 4))
        pause[..., 2] = 0.5
        hit = (np.concatenate([vowel, cons, pause]), np.isnan(table.consonant[:, :, 0, 0]).ravel(), len(vowel))
        table.rows_ = hit
    return hit


def _keys(st, ctx_l, ctx_r) -> np.ndarray:
    """(n, 2): the row of each segment's two sides in `rows_of` (the same for every table of the
    language, before a table's missing consonant contexts are resolved)."""
    nb = len(st.lang.bases)
    code = st.lang.type_code[st.base]
    nv = nb * 2 * nb                                  # rows of vowels
    vowel = code == VOWEL_CODE
    cons = code == CONSONANT_CODE
    keys = np.empty((st.n, 2), np.intp)
    vrow = (st.base * 2 + st.stressed) * nb
    crow = nv + st.base * nb
    pause_row = nv + nb * nb
    for side, ctx in enumerate((ctx_l, ctx_r)):
        keys[:, side] = np.where(vowel, vrow + ctx, np.where(cons, crow + ctx, pause_row))
    return keys


def _rows_and_keys(st, table, keys, weakest, idx=None) -> tuple[np.ndarray, np.ndarray]:
    """A table's rows and the row of each side of the segments (``idx``: an array of them; default
    all): vowels in the context of each side; consonants in the flanking vowels' contexts, a missing
    (pause) context taking the other side's, and both missing the weakest vowel's; pauses the pause
    row."""
    rows, miss, nv = rows_of(table)
    k = keys if idx is None else keys[idx]
    c = (k[:, 0] >= nv) & (k[:, 0] < len(rows) - 1)
    if miss.any() and c.any():
        ci = c.nonzero()[0]
        k1, k2 = k[ci, 0], k[ci, 1]
        m1, m2 = miss[k1 - nv], miss[k2 - nv]
        if m1.any() or m2.any():
            k = k.copy()
            k1 = np.where(m1, k2, k1)
            k2 = np.where(m2, k1, k2)
            both = miss[k1 - nv]
            if both.any():
                segs = ci[both] if idx is None else idx[ci[both]]
                k1[both] = k2[both] = nv + st.base[segs] * len(st.lang.bases) + weakest
            k[ci, 0], k[ci, 1] = k1, k2
    return rows, k
