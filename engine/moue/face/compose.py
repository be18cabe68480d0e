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
from moue.faptable import FapTable, WrittenTable
from moue.lips.interpolation import frames_within
from moue.memo import memo


BLOCK = 8192            # frames composed at a time by compose_written (an hour's are 12 blocks)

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
    parts = _Parts(kb, st, expr, extras, lips)
    out = np.zeros((len(parts.used), len(st.frames)))
    parts.fill(out, 0)
    return FapTable(parts.used, out)


def compose_written(kb, st, expr: FapTable, extras: list | None, lips: list | None, check) -> WrittenTable:
    """compose's timeline as written (integers, rounded half to even), made BLOCK frames at a time:
    ``check(FapTable of the block, its first frame)`` sees each block's values before they are
    rounded (pipeline.check_range). Every operation of the composition is frame by frame, so each
    block's values are compose's, bit for bit (tested); an hour's whole float table (25 MB) and its
    temporaries are never made."""
    parts = _Parts(kb, st, expr, extras, lips)
    n = len(st.frames)
    blocks = []
    for a in range(0, n, BLOCK):
        out = np.zeros((len(parts.used), min(a + BLOCK, n) - a))
        parts.fill(out, a)
        check(FapTable(parts.used, out), a)
        blocks.append(np.rint(out.T).astype(np.int32))
    return WrittenTable(parts.used, blocks, n)


class _Parts:
    """What the composition combines, over the whole timeline; `fill` composes frames a.. of it."""

    def __init__(self, kb, st, expr: FapTable, extras: list | None, lips: list | None):
        face = kb.face
        self.extras = extras or []
        self.lips = lips.pop() if lips else st.fap_table
        self.expr = expr
        self.used = sorted(set(self.lips.used) | set(expr.used) | {n for t in self.extras for n in t.used})
        self.index = {n: k for k, n in enumerate(self.used)}
        by_policy: dict[str, list[int]] = {}
        for k, num in enumerate(expr.used):
            by_policy.setdefault(face.mouth.get(faps.BY_NUMBER[num].name, face.default), []).append(k)
        self.by_policy = by_policy
        self.rests = {}
        if "lips" in by_policy:
            self.rests["lips"] = 1.0 - priority_curve(st, face)
        self.tension = face.speaking.tension if face.speaking is not None else None
        self.speaking = speaking_curve(st, face) if "speech" in by_policy or self.tension is not None else None
        if "speech" in by_policy:
            self.rests["speech"] = 1.0 - self.speaking
        self.contours = face.contours

    def fill(self, out: np.ndarray, a: int) -> None:
        """Compose frames a .. a + out.shape[1] into ``out`` (zeros). Composing the whole timeline at
        once lets the lip table go once it is placed."""
        b = a + out.shape[1]
        whole = a == 0 and b == self.lips.n_frames
        index, expr = self.index, self.expr
        out[[index[n] for n in self.lips.used]] = self.lips.rows[:, a:b]
        if whole:
            self.lips = None
        for policy, ks in self.by_policy.items():           # the FAPs of one policy together
            def block(sel, ks=ks):
                picked = ks[sel]
                return expr.rows[picked[0]:picked[0] + 1, a:b] if len(picked) == 1 else expr.rows[picked, a:b]
            # `speech` and `lips` both add (1 - w) x expression to the lips, with their own w
            rest = self.rests.get(policy)
            combine_rows(out, [index[expr.used[k]] for k in ks], block, "lips" if policy == "speech" else policy,
                         None if rest is None else rest[a:b])
        extras = self.extras
        for num in sorted({n for t in extras for n in t.used}):
            row = extras[0].row(num)[a:b]
            for t in extras[1:]:
                row = row + t.row(num)[a:b]                 # (behaviour.added's sum, one FAP at a time)
            out[index[num]] += row
        if self.tension is not None:
            add_tension(out, index, self.tension, self.speaking[a:b])
        if self.contours is not None:
            keep_contours(out, index, self.contours)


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
