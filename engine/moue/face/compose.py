"""Composition of the lip FAPs and the expression FAPs (paper §6-8 with §5), by declared policies.

Per FAP (expressions/face.yaml `mouth`, else `default`): `speech` = lips + (1 - s) x expression, where s
is 1 while speaking and fades over `speaking.crossfade` beyond speech (speaking_curve); `lips` = lips +
(1 - w) x expression, where
w is the speech priority of the moment (Greta's viseme-blend rule: bilabials and labiodentals 1,
other phones 0.5, pauses 0; interpolated between segment centres, and 1 on every frame inside a
`closure_classes` segment), so a closure is never lost under a smile; `add` = lips + expression;
`max` = the larger magnitude; `expression` = the expression alone. Then the idle head motion, the lips'
base tension while speaking (`speaking.tension`) and the contour rule (`contours`).
"""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.face.expressions import combine_rows
from moue.faptable import FapTable
from moue.lips.interpolation import frames_within
from moue.memo import memo


_PRIORITY: dict = {}


def _priority_table(lang, face) -> tuple[np.ndarray, np.ndarray]:
    """Per (base, stress): the speech priority (the first matching rule's value, else 0) and whether
    the phoneme is in a closure class, compiled once per language and face file."""
    def make():
        bases = np.arange(len(lang.bases)).repeat(2)
        stress = np.tile(np.arange(2, dtype=np.intp), len(lang.bases))
        w = np.zeros(len(bases))
        decided = np.zeros(len(bases), bool)
        for pr in face.priority:
            m = lang.match_mask(pr.when, bases, stress) & ~decided
            w[m] = pr.value
            decided |= m
        closing = np.zeros(len(lang.bases), bool)
        for c in face.closure_classes:
            closing |= lang.classes[c]
        return w.reshape(-1, 2), closing
    return memo(_PRIORITY, (lang, face), None, make)


def priority_curve(st, face) -> np.ndarray:
    table, closes = _priority_table(st.lang, face)
    w = table[st.base, st.stressed_idx]
    centres = 0.5 * (st.start + st.end)
    curve = np.interp(st.frames, centres, w, left=0.0, right=0.0)
    segs = closes[st.base].nonzero()[0]
    lo, hi = frames_within(st.frames, st.start[segs], st.end[segs])
    inside = np.zeros(len(st.frames) + 1, np.int64)     # +1 at each closure start, -1 after its end
    np.add.at(inside, lo, 1)
    np.add.at(inside, hi, -1)
    curve[inside.cumsum()[:-1] > 0] = 1.0
    return curve


def speaking_curve(st, face) -> np.ndarray:
    """Per frame, how much the lip model owns the mouth (the `speech` policy, issue 30): 1 on every frame
    inside a speech segment (any segment but a pause), falling linearly to 0 over `speaking.crossfade`
    seconds beyond the speech, so an expression's mouth shows fully outside speech and never doubles the
    emotion the lips already carry (paper §7: the emotion of the lips is in the lip model)."""
    n = len(st.frames)
    on = np.zeros(n + 1, np.int64)
    segs = (st.base != 0).nonzero()[0]
    lo, hi = frames_within(st.frames, st.start[segs], st.end[segs])
    np.add.at(on, lo, 1)
    np.add.at(on, hi, -1)
    inside = on.cumsum()[:-1] > 0
    fade = face.speaking.crossfade if face.speaking is not None else 0.0
    if fade <= 0 or not inside.any():
        return inside.astype(float)
    idx = np.arange(n, dtype=float)
    last = np.maximum.accumulate(np.where(inside, idx, -np.inf))                # the speech frame before
    nxt = np.minimum.accumulate(np.where(inside, idx, np.inf)[::-1])[::-1]     # the one after
    dist = np.minimum(idx - last, nxt - idx) / st.fps
    return np.clip(1.0 - dist / fade, 0.0, 1.0)


def compose(kb, st, expr: FapTable, extras: list | None = None, lips: list | None = None) -> FapTable:
    """The FAP timeline: lips and expressions by the declared policies, then ``extras`` (the agent
    style's tables, Behaviour.extras: the idle head motion and the gaze's head part, summed FAP by FAP
    as Behaviour.added sums them) added. ``lips``: [the lip FAP table] when the caller hands it over
    instead of st.fap_table: it is let go as soon as it is placed (an hour's is 8 MB)."""
    face = kb.face
    extras = extras or []
    table = lips.pop() if lips else st.fap_table
    lips_used = table.used
    used = sorted(set(lips_used) | set(expr.used) | {n for t in extras for n in t.used})
    index = {n: k for k, n in enumerate(used)}
    out = np.zeros((len(used), len(st.frames)))
    out[[index[n] for n in lips_used]] = table.rows
    del table
    by_policy: dict[str, list[int]] = {}
    for k, num in enumerate(expr.used):
        by_policy.setdefault(face.mouth.get(faps.BY_NUMBER[num].name, face.default), []).append(k)
    rests = {}
    if "lips" in by_policy:
        rests["lips"] = 1.0 - priority_curve(st, face)
    tension = face.speaking.tension if face.speaking is not None else None
    speaking = speaking_curve(st, face) if "speech" in by_policy or tension is not None else None
    if "speech" in by_policy:
        rests["speech"] = 1.0 - speaking
    for policy, ks in by_policy.items():           # the FAPs of one policy together
        def block(sel, ks=ks):
            picked = ks[sel]
            return expr.rows[picked[0]:picked[0] + 1] if len(picked) == 1 else expr.rows[picked]
        # `speech` and `lips` both add (1 - w) x expression to the lips, with their own w
        combine_rows(out, [index[expr.used[k]] for k in ks], block, "lips" if policy == "speech" else policy,
                     rests.get(policy))
    for num in sorted({n for t in extras for n in t.used}):
        row = extras[0].row(num)
        for t in extras[1:]:
            row = row + t.row(num)                 # (behaviour.added's sum, one FAP at a time)
        out[index[num]] += row
    if tension is not None:
        add_tension(out, index, tension, speaking)
    if face.contours is not None:
        keep_contours(out, index, face.contours)
    return FapTable(used, out)


def add_tension(out: np.ndarray, index: dict, tension, speaking: np.ndarray) -> None:
    """The lips' base tension while speaking (expressions/face.yaml `speaking.tension`): each FAP's FAPU
    times the speaking curve, added in place to the FAPs the lip model drives (the outer lips follow the
    inner ones by the lip model's gains, plus this offset while speaking: issue 30 item 3)."""
    for name, value in tension.faps.items():
        n = faps.resolve(name).number
        if n in index:
            out[index[n]] += value * speaking


def keep_contours(out: np.ndarray, index: dict, contours) -> None:
    """The declared rule that keeps each outer lip point outside its inner one (expressions/face.yaml
    `contours`): outer <= inner + (thickness - min_lip) / MNS, in place."""
    mns = contours.mns_mm / 1024.0
    for pair in contours.pairs:
        i, o = faps.resolve(pair.inner).number, faps.resolve(pair.outer).number
        if o not in index:
            continue
        inner = out[index[i]] if i in index else 0.0
        np.minimum(out[index[o]], inner + (pair.thickness - contours.min_lip) / mns, out=out[index[o]])
