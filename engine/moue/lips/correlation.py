"""Pass `correlation` (paper §8): declarative rules for muscular phenomena (lip compression, stretching).

Rules apply in the order written, each to every key point of every segment its condition matches.
Actions: set, scale, add, max, min on the 7 parameters; fap_gain multiplies FAPs around the segment
(gain curves are interpolated like the parameters, then applied by the FAP mapping).
"""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.kb.names import PARAMS
from moue.lips.state import APEX, OFFSET, ONSET, LipState

SLOTS = {"onset": ONSET, "apex": APEX, "offset": OFFSET}


def _shift(mask: np.ndarray, by: int) -> np.ndarray:
    """mask of the neighbour: by=-1 -> previous segment's value at each position (False at edges)."""
    out = np.zeros_like(mask)
    if by < 0:
        out[1:] = mask[:-1]
    else:
        out[:-1] = mask[1:]
    return out


def when_mask(st: LipState, when) -> np.ndarray:
    """(n, 3) key points matching one When condition."""
    lang = st.lang
    seg = lang.match_mask(when, st.base, st.stressed)
    if when.prev is not None:
        seg &= _shift(lang.match_mask(when.prev, st.base, st.stressed), -1)
    if when.next is not None:
        seg &= _shift(lang.match_mask(when.next, st.base, st.stressed), +1)
    m = np.repeat(seg[:, None], 3, axis=1) & st.kp_ok
    if when.keypoint is not None:
        only = np.zeros(3, bool)
        only[SLOTS[when.keypoint]] = True
        m &= only[None, :]
    for p, cmp in (when.params or {}).items():
        x = st.kp_v[:, :, PARAMS.index(p)]
        for op, bound in (("gt", cmp.gt), ("ge", cmp.ge), ("lt", cmp.lt), ("le", cmp.le)):
            if bound is not None:
                m &= {"gt": x > bound, "ge": x >= bound, "lt": x < bound, "le": x <= bound}[op]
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


def apply_rule(st: LipState, rule, mask: np.ndarray) -> None:
    v = st.kp_v
    for p, x in (rule.set or {}).items():
        v[:, :, PARAMS.index(p)][mask] = x
    for p, x in (rule.scale or {}).items():
        v[:, :, PARAMS.index(p)][mask] *= x
    for p, x in (rule.add or {}).items():
        v[:, :, PARAMS.index(p)][mask] += x
    for p, x in (rule.max or {}).items():
        col = v[:, :, PARAMS.index(p)]
        col[mask] = np.minimum(col[mask], x)
    for p, x in (rule.min or {}).items():
        col = v[:, :, PARAMS.index(p)]
        col[mask] = np.maximum(col[mask], x)
    for ref, x in (rule.fap_gain or {}).items():
        g = gain_channel(st, ref)
        st.kp_g[:, :, g][mask] *= x


def rules_v1(st: LipState, params: dict) -> LipState:
    lk = st.lang.lk
    path = lk.files["correlation"]
    st.gain_faps = st.lang.gain_faps
    st.kp_g = np.ones(st.kp_ok.shape + (len(st.gain_faps),))
    for i, rule in enumerate(lk.correlation.rules):
        whens = rule.when if isinstance(rule.when, list) else [rule.when]
        mask = np.zeros(st.kp_ok.shape, bool)
        for w in whens:
            mask |= when_mask(st, w)
        if not mask.any():
            continue
        apply_rule(st, rule, mask)
        if st.trace is not None:
            touched = [p for d in (rule.set, rule.scale, rule.add, rule.max, rule.min) for p in (d or {})]
            st.trace.event("correlation", rule.id, st.lang.kb.origin(path, ("rules", i)),
                           np.flatnonzero(mask.any(axis=1)), touched or "faps",
                           {"fap_gain": dict(rule.fap_gain or {})})
    st.record("correlation")
    return st
