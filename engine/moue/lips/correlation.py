"""Pass `correlation` (paper §8): declarative rules for muscular phenomena (lip compression, stretching).

Rules apply in the order written, each to every key point of every segment its condition matches.
Actions: set, scale, add, max, min on the 7 parameters; fap_gain multiplies FAPs around the segment
(gain curves are interpolated like the parameters, then applied by the FAP mapping).
"""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.kb.model.names import PARAMS
from moue.lips.state import APEX, OFFSET, ONSET, LipState
from moue.memo import memo

SLOTS = {"onset": ONSET, "apex": APEX, "offset": OFFSET}


def _shift(mask: np.ndarray, by: int) -> np.ndarray:
    """mask of the neighbour: by=-1 -> previous segment's value at each position (False at edges)."""
    out = np.zeros(mask.shape, mask.dtype)
    if by < 0:
        out[1:] = mask[:-1]
    else:
        out[:-1] = mask[1:]
    return out


def when_mask(st: LipState, when) -> np.ndarray:
    """(n, 3) key points matching one When condition."""
    lang = st.lang
    seg = lang.match_mask(when, st.base, st.stressed_idx)
    if when.prev is not None:
        seg &= _shift(lang.match_mask(when.prev, st.base, st.stressed_idx), -1)
    if when.next is not None:
        seg &= _shift(lang.match_mask(when.next, st.base, st.stressed_idx), +1)
    m = seg[:, None] & st.kp_ok
    if when.keypoint is not None:
        only = np.zeros(3, bool)
        only[SLOTS[when.keypoint]] = True
        m &= only[None, :]
    for p, cmp in (when.params or {}).items():
        x = st.kp_v[:, :, PARAMS.index(p)]
        for op, bound in ((np.greater, cmp.gt), (np.greater_equal, cmp.ge), (np.less, cmp.lt),
                          (np.less_equal, cmp.le)):
            if bound is not None:
                m &= op(x, bound)
    return m


def gain_channels(rules) -> list[int]:
    """The FAP numbers that some rule gives a gain (one gain curve each), in order of appearance."""
    out: list[int] = []
    for rule in rules:
        for ref in rule.fap_gain or {}:
            num = faps.resolve(ref).number
            if num not in out:
                out.append(num)
    return out


def gain_channel(st: LipState, fap_ref) -> int:
    return st.gain_faps.index(faps.resolve(fap_ref).number)


def _gains_by_channel(st: LipState, fap_gain: dict) -> dict[int, float]:
    """gain channel -> factor (two names of one FAP multiply)."""
    out: dict[int, float] = {}
    for ref, x in fap_gain.items():
        c = gain_channel(st, ref)
        out[c] = out.get(c, 1.0) * x
    return out


_ROWS: dict = {}


def _gain_row(st: LipState, rule) -> np.ndarray:
    """(G,) factors of a rule's fap_gain, 1 elsewhere (made once per rule and language)."""
    def make():
        row = np.ones(len(st.gain_faps))
        for c, x in _gains_by_channel(st, rule.fap_gain).items():
            row[c] *= x
        return row
    return memo(_ROWS, (rule, st.lang), None, make)


def apply_rule(st: LipState, rule, mask: np.ndarray) -> None:
    idx = mask.ravel().nonzero()[0]                   # the matching key points, (segment, slot) flat
    v = st.kp_v.reshape(-1, st.kp_v.shape[2])             # views: (key points, parameters)
    for p, x in (rule.set or {}).items():
        v[idx, PARAMS.index(p)] = x
    for p, x in (rule.scale or {}).items():
        v[idx, PARAMS.index(p)] *= x
    for p, x in (rule.add or {}).items():
        v[idx, PARAMS.index(p)] += x
    for p, x in (rule.max or {}).items():
        k = PARAMS.index(p)
        v[idx, k] = np.minimum(v[idx, k], x)
    for p, x in (rule.min or {}).items():
        k = PARAMS.index(p)
        v[idx, k] = np.maximum(v[idx, k], x)
    if rule.fap_gain and st.kp_g is not None:
        g = st.kp_g.reshape(-1, st.kp_g.shape[2])
        for c, x in _gains_by_channel(st, rule.fap_gain).items():
            g[idx, c] *= x


MAX_GAIN_BITS = 62          # gain rules recorded as bits of one int64 signature (more: applied one by one)
COUNTED_BITS = 16           # up to this many, the distinct signatures are found by counting, not sorting


def rules_v1(st: LipState, params: dict) -> LipState:
    lk = st.lang.lk
    path = lk.files["correlation"]
    st.gain_faps = st.lang.gain_faps
    G = len(st.gain_faps)
    # Gains do not change what later rules match (conditions read the parameters), so each key point
    # records which gain rules matched it (one bit each) and the gains are made at the end, once per
    # distinct set of rules: far fewer products than key points x channels.
    signature = np.zeros(st.kp_ok.size, np.int64)
    gain_rules: list[np.ndarray] = []             # factor rows of the gain rules, in order
    direct = sum(bool(r.fap_gain) for r in lk.correlation.rules) > MAX_GAIN_BITS
    st.kp_g = np.ones(st.kp_ok.shape + (G,)) if direct else None         # (else made from gain_rows)
    st.gain_same = None
    for i, rule in enumerate(lk.correlation.rules):
        whens = rule.when if isinstance(rule.when, list) else [rule.when]
        mask = np.zeros(st.kp_ok.shape, bool)
        for w in whens:
            mask |= when_mask(st, w)
        if not mask.any():
            continue
        apply_rule(st, rule, mask)                 # parameters; gains too when `direct`
        if rule.fap_gain and not direct:
            signature |= mask.ravel().astype(np.int64) << len(gain_rules)
            gain_rules.append(_gain_row(st, rule))
        if st.trace is not None:
            touched = [p for d in (rule.set, rule.scale, rule.add, rule.max, rule.min) for p in (d or {})]
            st.trace.event("correlation", rule.id, st.lang.kb.origin(path, ("rules", i)),
                           mask.any(axis=1).nonzero()[0], touched or "faps",
                           {"fap_gain": dict(rule.fap_gain or {})})
    if not direct:
        of, table = _gain_table(signature, gain_rules, G)
        st.gain_rows = (of, table)                 # st.kp_g, made when read
        # channels with equal columns in the (signatures x channels) table are equal everywhere
        first: dict[bytes, int] = {}
        st.gain_same = [first.setdefault(table[:, g].tobytes(), g) for g in range(G)]
    st.record("correlation")
    return st


def _gain_table(signature: np.ndarray, rules: list[np.ndarray], G: int) -> tuple[np.ndarray, np.ndarray]:
    """Each key point's row in the table of the distinct signatures, and that table: for each
    signature, the product of its rules' factor rows (signatures x G)."""
    if len(rules) <= COUNTED_BITS:             # few gain rules: the signatures are small integers
        seen = np.bincount(signature, minlength=1)
        present = np.flatnonzero(seen)         # np.unique's sorted values, by counting (no sort)
        row = np.zeros(len(seen), np.intp)
        row[present] = np.arange(len(present))
        of = row[signature]
    else:
        present, of = np.unique(signature, return_inverse=True)
        of = of.ravel()
    if not rules:
        return of, np.ones((len(present), G))
    bits = (present[:, None] >> np.arange(len(rules))) & 1 == 1            # (signatures, rules)
    # each rule's row where its bit is set, else 1; the product runs over the rules in order
    table = np.where(bits[:, :, None], np.array(rules)[None, :, :], 1.0).prod(axis=1)
    return of, table
