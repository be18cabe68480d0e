"""Composition of the lip FAPs and the expression FAPs (paper §6-8 with §5), by declared policies.

Per FAP (expressions/face.yaml `mouth`, else `default`): `lips` = lips + (1 - w) x expression, where
w is the speech priority of the moment (Greta's viseme-blend rule: bilabials and labiodentals 1,
other phones 0.5, pauses 0; interpolated between segment centres, and 1 on every frame inside a
`closure_classes` segment), so a closure is never lost under a smile; `add` = lips + expression;
`max` = the larger magnitude; `expression` = the expression alone.
"""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.lips.interpolation import frames_within


def priority_curve(st, face) -> np.ndarray:
    lang = st.lang
    w = np.zeros(st.n)
    decided = np.zeros(st.n, bool)
    for pr in face.priority:
        m = lang.match_mask(pr.when, st.base, st.stressed) & ~decided
        w[m] = pr.value
        decided |= m
    centres = 0.5 * (st.start + st.end)
    curve = np.interp(st.frames, centres, w, left=0.0, right=0.0)
    closing = np.zeros(st.n, bool)
    for c in face.closure_classes:
        closing |= lang.classes[c][st.base]
    segs = np.flatnonzero(closing)
    lo, hi = frames_within(st.frames, st.start[segs], st.end[segs])
    inside = np.zeros(len(st.frames) + 1, np.int64)     # +1 at each closure start, -1 after its end
    np.add.at(inside, lo, 1)
    np.add.at(inside, hi, -1)
    curve[np.cumsum(inside)[:-1] > 0] = 1.0
    return curve


def compose(kb, st, expr: np.ndarray, expr_used: set[int]) -> tuple[np.ndarray, list[int]]:
    face = kb.face
    out = st.faps.astype(np.float64)
    w = priority_curve(st, face)
    for num in sorted(expr_used):
        name = faps.BY_NUMBER[num].name
        policy = face.mouth.get(name, face.default)
        lips, e = out[:, num - 1], expr[:, num - 1]
        if policy == "lips":
            out[:, num - 1] = lips + (1.0 - w) * e
        elif policy == "add":
            out[:, num - 1] = lips + e
        elif policy == "max":
            out[:, num - 1] = np.where(np.abs(e) > np.abs(lips), e, lips)
        else:
            out[:, num - 1] = e
    used = sorted(set(st.lip_faps) | expr_used)
    return out, used
