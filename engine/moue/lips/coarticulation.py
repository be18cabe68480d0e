"""Passes `consonant_coarticulation` (paper §8, eq. 1) and `vowel_coarticulation` (paper §8).

The logistic function f(t) = a / (1 + e^(-b t)) + c, with a and c chosen so that it runs from 0 to 1
on t in [0, 1] (paper §8: "the constants a and c force the function to be defined between 0 and 1 both
on the abscissa and on the ordinate"); b is the slope of the degree of influence. With
s(x) = 1 / (1 + e^-x): a = 1 / (s(b) - 1/2), c = -a/2. Greta's carry-over form
a/(1 + e^(-b(t-1))) + c' equals rising(1 - t) (checked algebraically; tests check it numerically).
"""

from __future__ import annotations

import numpy as np

from moue.kb.model.names import PARAMS
from moue.lips.compiled import NP
from moue.lips.state import APEX, OFFSET, ONSET, LipState
from moue.memo import memo

assert (ONSET, APEX, OFFSET) == (0, 1, 2)            # vowel coarticulation writes the slots as one block

BLOCK = 2048          # segments computed at a time (their temporaries fit in cache)


def normaliser(b: np.ndarray) -> np.ndarray:
    """a of the normalised logistic with slope b (b > 0)."""
    return 1.0 / (1.0 / (1.0 + np.exp(-b)) - 0.5)


def rising(t: np.ndarray, b: np.ndarray, a: np.ndarray | None = None) -> np.ndarray:
    """Normalised logistic: 0 at t=0, 1 at t=1, concave for b > 0 (fast early rise). ``a``:
    normaliser(b), when the caller has it (made once per table of slopes)."""
    b = np.asarray(b, float)
    if a is None:
        a = normaliser(b)
    x = np.multiply(-b, t)
    if not isinstance(x, np.ndarray):                     # 0-d inputs give a scalar
        return a / (1.0 + np.exp(x)) - a / 2.0
    np.exp(x, out=x)                                      # the same operations, in place
    x += 1.0
    np.divide(a, x, out=x)
    x -= a / 2.0
    return x


def coefficient(t: np.ndarray, slope: np.ndarray, first_dominates: np.ndarray,
                a: np.ndarray | None = None) -> np.ndarray:
    """k of eq. 1: weight of the first context. slope 0 = linear (1 - t). ``a``: normaliser of the
    slopes (1 where slope is 0), when the caller has it.

    First dominant (carry-over): k = rising(1 - t), stays near 1 then drops late.
    Second dominant (anticipation): k = 1 - rising(t), drops early."""
    t = np.minimum(np.maximum(t, 0.0), 1.0)
    back = 1.0 - t
    logistic = slope > 0
    safe = np.where(logistic, slope, 1.0)
    r = rising(np.where(first_dominates, back, t), safe, a)       # one logistic per value, not two
    if not isinstance(r, np.ndarray):                              # 0-d inputs
        return np.where(logistic, np.where(first_dominates, r, 1.0 - r), back)
    k = 1.0 - r
    np.copyto(k, r, where=first_dominates)
    np.copyto(k, back, where=~logistic)
    return k


def init_keypoints(st: LipState) -> None:
    """Key point slots and times from the targets' apex times (idempotent)."""
    if st.kp_t is not None:
        return
    n = st.n
    dur = (st.end - st.start)[:, None]
    frac = 0.5 * (st.targets[:, 0, :, 2] + st.targets[:, 1, :, 2])       # (n, NP)
    apex = st.start[:, None] + frac * dur
    st.kp_t = np.empty((n, 3, NP))
    st.kp_t[:, APEX] = apex
    st.kp_t[:, ONSET] = 0.5 * (st.start[:, None] + apex)
    st.kp_t[:, OFFSET] = 0.5 * (apex + st.end[:, None])
    st.kp_v = np.zeros((n, 3, NP))
    st.kp_ok = np.zeros((n, 3), bool)
    st.kp_ok[:, APEX] = True
    st.kp_ok[st.is_vowel, ONSET] = True
    st.kp_ok[st.is_vowel, OFFSET] = True
    st.kp_g = np.ones((n, 3, 0))


def _slopes(st: LipState) -> dict:
    return {"linear": 0.0, **st.lang.lk.coarticulation.slopes}


def _edge_time(st, idx, default):
    """Apex time (per parameter) of the context segment idx, or default where idx == -1."""
    t = st.kp_t[np.maximum(idx, 0), APEX]
    return np.where((idx >= 0)[:, None], t, default[:, None])


_PAIRS: dict = {}


def _pair_tables(st: LipState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For every (V1, V2) pair of base symbols and parameter: the logistic slope, whether V1
    dominates (the vowel hierarchy rules of §8) and the slope's normaliser, made once per language
    and then looked up."""
    def make():
        lang, co = st.lang, st.lang.lk.coarticulation
        slopes = _slopes(st)
        nb = len(lang.bases)
        b1, b2 = np.arange(nb).repeat(nb), np.tile(np.arange(nb), nb)
        ch1, ch2 = lang.characterises[b1], lang.characterises[b2]          # (pairs, NP)
        r1, r2 = lang.rank[b1][:, None], lang.rank[b2][:, None]
        gap = np.abs(r1 - r2).astype(int)
        both = np.array([slopes[d] for d in co.both_characterise])
        both_slope = both[np.minimum(gap, len(both) - 1)]
        one = slopes[co.one_characterises]
        none = slopes[co.none_characterises]
        slope = np.where(ch1 & ch2, both_slope, np.where(ch1 | ch2, one, none))
        first = np.where(ch1 & ch2, r1 <= r2, np.where(ch1 | ch2, ch1, True))
        slope = slope.reshape(nb, nb, NP)
        return slope, first.reshape(nb, nb, NP), normaliser(np.where(slope > 0, slope, 1.0))
    return memo(_PAIRS, (st.lang,), None, make)


def logistic_v1(st: LipState, params: dict) -> LipState:
    """Consonants of V1 C1..Cn V2: target = k * V1CiV1 + (1 - k) * V2CiV2 (eq. 1)."""
    init_keypoints(st)
    c = st.is_consonant.nonzero()[0]
    if not len(c):
        return st
    slopes, firsts, norms = _pair_tables(st)
    traced = {name: np.empty((len(c), NP), dtype) for name, dtype in
              (("t", float), ("k", float), ("slope", float), ("first", bool))} if st.trace is not None else None
    for a in range(0, len(c), BLOCK):                 # blocks of consonants: the temporaries stay in cache
        cb = c[a:a + BLOCK]
        i1, i2 = st.left[cb], st.right[cb]
        b1 = np.where(i1 >= 0, st.base[np.maximum(i1, 0)], 0)
        b2 = np.where(i2 >= 0, st.base[np.maximum(i2, 0)], 0)
        t1 = _edge_time(st, i1, st.start[cb])
        t2 = _edge_time(st, i2, st.end[cb])
        tc = st.kp_t[cb, APEX]
        t = (tc - t1) / np.maximum(t2 - t1, 1e-9)
        slope, first = slopes[b1, b2], firsts[b1, b2]                   # (block, NP)
        k = coefficient(t, slope, first, norms[b1, b2])
        apex = st.targets[cb, :, :, 0]                                   # (block, 2 sides, NP)
        st.kp_v[cb, APEX] = k * apex[:, 0] + (1.0 - k) * apex[:, 1]
        if traced is not None:
            for name, x in (("t", t), ("k", k), ("slope", slope), ("first", first)):
                traced[name][a:a + len(cb)] = x
    if traced is not None:
        path = st.lang.lk.files["coarticulation"]
        st.trace.event("consonant_coarticulation", "logistic", st.lang.kb.origin(path, ("characterises",)), c, "all",
                       {**traced, "V1": st.left[c], "V2": st.right[c]})
    st.record("consonant_coarticulation")
    return st


def group_slopes(lang) -> tuple[np.ndarray, np.ndarray]:
    """(n_bases, NP) slope with which each consonant acts on each vowel parameter (0 = not at all),
    and the index of the group that decided it (-1 = none). Compiled once per language."""
    out = np.zeros((len(lang.bases), NP))
    which = np.full((len(lang.bases), NP), -1)
    slopes = {"linear": 0.0, **lang.lk.coarticulation.slopes}
    all_b = np.arange(len(lang.bases))
    for gi, g in enumerate(lang.lk.consonant_groups.groups):
        members = lang.match_mask(g.consonants, all_b, np.zeros(len(all_b), bool))
        for p in g.parameters:
            pi = PARAMS.index(p)
            sel = members & (which[:, pi] < 0)
            out[sel, pi] = slopes[g.degree]
            which[sel, pi] = gi
    return out, which


_GROUP_PAIRS: dict = {}


def _group_pairs(st: LipState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For every (C1, C2) pair and parameter: the slope of the acting group (linear when both or none
    act), whether C1's side is the one acting and the slope's normaliser, made once per language and
    then looked up."""
    def make():
        acts, _ = st.lang.consonant_group_slopes
        sl, sr = acts[:, None, :], acts[None, :, :]                    # (nb, nb, NP) by broadcasting
        slope = np.where((sl > 0) & (sr > 0), 0.0, np.maximum(sl, sr))
        return slope, np.broadcast_to(sl > 0, slope.shape), normaliser(np.where(slope > 0, slope, 1.0))
    return memo(_GROUP_PAIRS, (st.lang,), None, make)


def consonant_groups_v1(st: LipState, params: dict) -> LipState:
    """Vowels between C1 and C2: on each parameter, blend the targets in C1's and C2's contexts with
    the logistic of the group that acts on it (paper §8: 'in a very similar way')."""
    init_keypoints(st)
    v = st.is_vowel.nonzero()[0]
    if not len(v):
        return st
    acts, which = st.lang.consonant_group_slopes
    il, ir = st.left[v], st.right[v]
    bl = np.where(il >= 0, st.base[np.maximum(il, 0)], 0)
    br = np.where(ir >= 0, st.base[np.maximum(ir, 0)], 0)
    tl = _edge_time(st, il, st.start[v])
    tr = _edge_time(st, ir, st.end[v])
    slopes, firsts, norms = _group_pairs(st)
    slope, first, norm = slopes[bl, br], firsts[bl, br], norms[bl, br]      # (nv, NP)
    # the three key point slots, ONSET APEX OFFSET (= 0 1 2), each blend their own target value
    cols = [1, 0, 3]                                      # middle, apex, offset-side value
    k = np.empty((len(v), 3, NP)) if st.trace is not None else None
    for a in range(0, len(v), BLOCK):                     # blocks of vowels: the temporaries stay in cache
        b = min(a + BLOCK, len(v))
        vb = v[a:b]
        tg = st.targets[vb]
        t = (st.kp_t[vb] - tl[a:b, None]) / np.maximum(tr[a:b] - tl[a:b], 1e-9)[:, None]   # (block, 3, NP)
        # the pair values repeated over the three slots: the block arithmetic then runs on whole
        # contiguous blocks (numpy's loops over a broadcast middle axis step 7 values at a time, three
        # times slower); a block at a time (an hour's repeated whole were 9 MB)
        slope3, first3, norm3 = (np.repeat(x[a:b, None], 3, axis=1) for x in (slope, first, norm))
        kk = coefficient(t, slope3, first3, norm3)        # the three slots at once
        c1 = tg[:, 0][..., cols].transpose(0, 2, 1)        # (block, 3, NP): context-1 value of each slot
        c2 = tg[:, 1][..., cols].transpose(0, 2, 1)
        st.kp_v[vb] = kk * c1 + (1.0 - kk) * c2
        if k is not None:
            k[a:b] = kk
    if st.trace is not None:
        path = st.lang.lk.files["consonant_groups"]
        group = np.where(acts[bl] > 0, which[bl], which[br])
        st.trace.event("vowel_coarticulation", "consonant groups", st.lang.kb.origin(path, ("groups",)), v, "all",
                       {"k": k, "slope": slope, "first": first, "C1": il, "C2": ir,
                        "group": group, "path": path})
    st.record("vowel_coarticulation")
    return st
