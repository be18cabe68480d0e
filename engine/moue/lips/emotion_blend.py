"""Pass `emotion_blend` (paper §7): targets = per-parameter interpolation among the recorded emotions.

Each segment carries the weights of its emotion's 7x7 matrix (columns normalised to sum 1): for the
paper's mild-joy, LW of /b/ in /'aba/ = 0.2 * N_aba + 0.8 * J_aba.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from moue.lips.state import LipState, TableRows
from moue.memo import memo


def _blend(tables: dict, weights: dict[str, np.ndarray]):
    """The tables mixed by per-parameter weights (a recorded emotion alone is its own table)."""
    if len(weights) == 1:
        (emo, w), = weights.items()
        if (w == 1.0).all():
            return tables[emo]
    vowel = sum(weights[e][None, None, None, :, None] * t.vowel for e, t in tables.items() if e in weights)
    cons = sum(weights[e][None, None, :, None] * t.consonant for e, t in tables.items() if e in weights)
    return SimpleNamespace(vowel=vowel, consonant=cons)


_BLENDS: dict = {}


def _named(st: LipState, name: str):
    """The blended table of a named emotion (made once per language and emotion)."""
    weights = st.named_weights[name]
    owners = tuple(st.tables[e] for e in weights) + (st.lang,)
    return memo(_BLENDS, owners, name, lambda: _blend(st.tables, weights), limit=1024)


def matrix_v1(st: LipState, params: dict) -> LipState:
    if list(st.tables) == ["neutral"]:
        return st
    weights = st.emotion_weights
    if all((w == w[0]).all() for w in weights.values()):
        # one emotion for the whole utterance: blend the (small) tables once, then look up once
        table = (_named(st, st.emotion_names[0]) if len(st.emotion_names) == 1
                 else _blend(st.tables, {e: w[0] for e, w in weights.items()}))
        st.targets = st.lookup(table)
    else:
        # outside the emotion changes a segment has its named emotion's weights: its rows of that
        # emotion's blended table; in the ramps every recorded table that weighs in is looked up and
        # mixed, each ramp segment getting rows of its own. Requests for the same table are served by
        # one lookup. The targets stay rows (TableRows: the tables' and the ramps' rows, an hour's
        # gathered targets being 21.5 MB).
        wanted: dict[int, list] = {}                 # id(table) -> [table, [(segments, weights or None)]]
        rest = np.arange(st.n)
        if st.steady is not None:
            for k, name in enumerate(st.emotion_names):
                idx = (st.steady & (st.emotion_of == k)).nonzero()[0]
                if len(idx):
                    t = _named(st, name)
                    wanted.setdefault(id(t), [t, []])[1].append((idx, None))
            rest = (~st.steady).nonzero()[0]
        for order, (emo, table) in enumerate(st.tables.items()):      # the ramps
            if not len(rest):
                break
            w = weights[emo][rest]                   # (m, NP)
            sub = w.any(axis=1).nonzero()[0]
            if len(sub):
                wanted.setdefault(id(table), [table, []])[1].append((rest[sub], (order, w[sub])))
        keys = np.empty((st.n, 2), np.intp)
        blocks, start = [], 0                        # the rows of the TableRows, and the next block's first
        mixes = []
        for table, parts in wanted.values():
            segs = np.concatenate([p[0] for p in parts]) if len(parts) > 1 else parts[0][0]
            rows, got = st.lookup(table, segs, keyed=True)
            at = 0
            for idx, w in parts:
                part = got[at:at + len(idx)]
                at += len(idx)
                if w is None:
                    keys[idx] = part + start
                else:
                    mixes.append((w[0], idx, w[1], rows[part]))
            if any(w is None for _, w in parts):
                blocks.append(rows)
                start += len(rows)
        if len(rest):
            at = np.empty(st.n, np.intp)             # each ramp segment's place among the ramps
            at[rest] = np.arange(len(rest))
            mixed = np.zeros((len(rest), 2) + st.targets.shape[2:])
            for _, idx, w, part in sorted(mixes, key=lambda m: m[0]):     # summed in the order of st.tables
                mixed[at[idx]] += w[:, None, :, None] * part
            keys[rest] = start + np.arange(2 * len(rest)).reshape(-1, 2)
            blocks.append(mixed.reshape((-1,) + mixed.shape[2:]))
        st.targets = TableRows(np.concatenate(blocks) if len(blocks) > 1 else blocks[0], keys)
    if st.trace is None:
        st.lookup = None          # the kept per-table targets are not needed by later passes
    if st.trace is not None:
        st.trace.event("emotion_blend", "matrix", st.lang.kb.origin("rules/emotions.yaml", ("emotions",)),
                       np.arange(st.n), "all",
                       {k: v for k, v in st.emotion_weights.items()})
    return st
