"""The avatar controls of an animation, by the mappings of expressions/targets/ (docs/avatars.md):
ARKit weights from the FAP frames, and visemes / mouth cues from the phonemes (or, without phonemes,
from the lip shapes). Everything reads the integer FAP frames as written to a .fap file, so a run from
APML and a run from its .fap give the same controls."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from moue import faps
from moue.targets.names import ARKIT, OCULUS, RHUBARB

AU = 1e-5


class Sources:
    """The sources a mapping term may name, per frame (F,): FAPs (FAPU), lip parameters (mm, the FAP
    face.yaml drives with them, divided by its gain), opening and protrusion (mm)."""

    def __init__(self, kb, values: Optional[np.ndarray] = None, table=None):
        """``values``: (F, 68), column i = FAP i + 1 (a .fap file's frames); or ``table``: a FapTable
        or a WrittenTable, whose FAP-major rows are read as written (rounded), without a dense (68, F)
        copy."""
        if table is not None:
            self.rows = table.written_rows()                     # (used, F), a new array
            self._row = {num: k for k, num in enumerate(table.used)}
        else:
            # kept FAP-major (a row per FAP: contiguous, fast to compute on), without a copy when
            # ``values`` is a transposed FAP-major array (export.dense_ints)
            self.rows = np.ascontiguousarray(np.asarray(values, dtype=np.float64).T)
            self._row = {num: num - 1 for num in range(1, 69)}
        self.n_frames = self.rows.shape[1]
        self._param: dict[str, tuple[int, float]] = {}
        for entry in kb.face.lips:
            if entry.param not in self._param:
                fap = faps.resolve(entry.faps[0])
                self._param[entry.param] = (fap.number, float(entry.gain))
        self._cache: dict[str, np.ndarray] = {}

    def frames(self, a: int, b: int) -> "Sources":
        """The same sources over frames a..b-1 (a view)."""
        part = object.__new__(Sources)
        part.rows, part._row, part._param, part._cache = self.rows[:, a:b], self._row, self._param, {}
        part.n_frames = part.rows.shape[1]
        return part

    def fap(self, num: int) -> np.ndarray:
        k = self._row.get(num)
        return self.rows[k] if k is not None else np.zeros(self.n_frames)

    def __call__(self, name: str) -> np.ndarray:
        hit = self._cache.get(name)
        if hit is not None:
            return hit
        if name == "opening":
            out = self("ULH") + self("LLH")
        elif name == "protrusion":
            out = (self("UP") + self("LP")) / 2
        elif name in self._param:
            num, gain = self._param[name]
            out = self.fap(num) / gain
        else:
            out = self.fap(faps.BY_NAME[name].number)
        self._cache[name] = out
        return out


def arkit_weights(kb, src: Sources, explain: Optional[str] = None):
    """(F, 52) weights in 0..1, in ARKit order (a transposed view: each control's frames contiguous).
    With ``explain`` (a control): also its terms' values. Computed a block of frames at a time (the
    temporaries stay in cache)."""
    out = np.zeros((len(ARKIT), src.n_frames))
    if explain is not None:
        return out.T, _weights(kb, src, out, explain)
    for a in range(0, src.n_frames, BLOCK):
        _weights(kb, src.frames(a, a + BLOCK), out[:, a:a + BLOCK], None)
    return out.T


BLOCK = 4096


def _weights(kb, src: Sources, out: np.ndarray, explain: Optional[str]) -> list:
    parts = []
    for control, terms in kb.arkit.controls.items():
        total = out[ARKIT.index(control)]
        for t in terms:
            x = src(t.source) - t.offset
            x *= t.gain
            if t.gate is not None:
                g = src(t.gate.source)
                keep = np.ones(src.n_frames, bool)
                if t.gate.below is not None:
                    keep &= g < t.gate.below
                if t.gate.above is not None:
                    keep &= g > t.gate.above
                x = np.where(keep, x, 0.0)
            total += x
            if control == explain:
                parts.append((t, x))
        np.clip(total, 0.0, 1.0, out=total)
    return parts


def rotations(src: Sources) -> np.ndarray:
    """(F, 9) radians in Live Link Face's order: head yaw, pitch, roll; left eye yaw, pitch, roll; right eye
    yaw, pitch, roll (MPEG-4 signs: yaw + to the face's left, pitch + down, roll + to its right)."""
    z = np.zeros(src.n_frames)
    cols = [src("head_yaw"), src("head_pitch"), src("head_roll"), src("yaw_l_eyeball"), src("pitch_l_eyeball"), z,
            src("yaw_r_eyeball"), src("pitch_r_eyeball"), z]
    return np.stack(cols, axis=1) * AU


@dataclass(frozen=True)
class Cue:
    start: float
    end: float
    viseme: str           # Oculus
    shape: str            # Rhubarb
    rule: str             # what chose it: the language table entry, or a from_shapes rule id


class CueTrack:
    """Cues as parallel arrays (an hour of speech holds ~50,000 of them): start and end (s), the Oculus
    viseme and Rhubarb shape as indices into OCULUS and RHUBARB, the rule as an index into ``rules``.
    Indexing gives `Cue`s (a slice, a list of them), for explain and for tests."""

    def __init__(self, start, end, viseme, shape, rule, rules: list[str]):
        self.start = np.asarray(start, dtype=np.float64)
        self.end = np.asarray(end, dtype=np.float64)
        self.viseme = np.asarray(viseme, dtype=np.int64)
        self.shape = np.asarray(shape, dtype=np.int64)
        self.rule = np.asarray(rule, dtype=np.int64)
        self.rules = rules

    def __len__(self) -> int:
        return len(self.start)

    def cue(self, i: int) -> Cue:
        return Cue(float(self.start[i]), float(self.end[i]), OCULUS[self.viseme[i]], RHUBARB[self.shape[i]],
                   self.rules[self.rule[i]])

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self.cue(k) for k in range(len(self))[i]]
        return self.cue(range(len(self))[i])

    def __iter__(self):
        return (self.cue(k) for k in range(len(self)))

    def take(self, idx) -> "CueTrack":
        return CueTrack(self.start[idx], self.end[idx], self.viseme[idx], self.shape[idx], self.rule[idx], self.rules)

    def at(self, t: float) -> Cue:
        """The cue showing at time t (the last one from its end on)."""
        i = int(np.searchsorted(self.start, t, side="right")) - 1
        return self.cue(min(max(i, 0), len(self) - 1))


def _empty(rules=None) -> CueTrack:
    z = np.zeros(0)
    return CueTrack(z, z, z, z, z, rules or [])


def phone_cues(kb, utt, src: Sources, fps: float) -> CueTrack:
    """One cue per phone by its language's viseme table; Rhubarb's open-vowel variants by the lip opening
    at the phone's widest frame. Without a table for the language: the cues of the lip shapes."""
    cues_kb = kb.cues
    table = cues_kb.languages.get(utt.lang)
    if table is None and kb is not None:                 # a dialect's cues are its language's (issue 33)
        from moue.kb.check.lang import ancestors
        table = next((cues_kb.languages[a] for a in ancestors(kb, utt.lang) if a in cues_kb.languages), None)
    if table is None:
        return shape_cues(kb, arkit_weights(kb, src), fps)
    if not utt.n:
        return _empty()
    of = {ph: OCULUS.index(v) for v, phones in table.items() for ph in phones}
    pause = OCULUS.index(cues_kb.pause)       # a pause (or an unlisted phone): the pause viseme
    viseme = np.fromiter((of.get(b, pause) for b in utt.bases), np.int64, utt.n)
    opening = src("opening")
    n = src.n_frames
    starts, ends = utt.starts, utt.ends
    f0 = np.minimum(n - 1, np.floor(starts * fps).astype(np.int64))
    f1 = np.minimum(n, np.maximum(f0 + 1, np.ceil(ends * fps).astype(np.int64) + 1))
    # the widest opening of each phone's frames: a running maximum over [f0, f1) per phone
    widest = _window_max(opening, f0, f1)
    shape = np.zeros(len(viseme), np.int64)
    for v in np.unique(viseme).tolist():
        sel = viseme == v
        entry = cues_kb.rhubarb[OCULUS[v]]
        if isinstance(entry, str):
            shape[sel] = RHUBARB.index(entry)
        else:                                 # the first variant whose `min` the opening reaches
            w = widest[sel]
            pick = np.full(len(w), RHUBARB.index(entry[-1].cue))
            for variant in reversed(entry):
                pick[w >= variant.min] = RHUBARB.index(variant.cue)
            shape[sel] = pick
    rules = [f"languages.{utt.lang}.{v}" for v in OCULUS]
    return CueTrack(starts, ends, viseme, shape, viseme, rules)


def _window_max(x: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """max(x[a_i:b_i]) for every window (windows of a few frames: a sparse table of maxima)."""
    span = int((b - a).max())
    levels = [x]
    k = 1
    while 2 * k <= span:
        prev = levels[-1]
        levels.append(np.maximum(prev[:-k], prev[k:]) if len(prev) > k else prev)
        k *= 2
    length = b - a
    j = np.floor(np.log2(np.maximum(length, 1))).astype(np.int64)
    out = np.empty(len(a))
    for level in np.unique(j).tolist():
        sel = j == level
        t = levels[level]
        lo = a[sel]
        hi = b[sel] - (1 << level)
        out[sel] = np.maximum(t[np.minimum(lo, len(t) - 1)], t[np.minimum(hi, len(t) - 1)])
    return out


def _shape(entry, opening: float) -> str:
    if isinstance(entry, str):
        return entry
    return next((v.cue for v in entry if opening >= v.min), entry[-1].cue)


def shape_cues(kb, weights: np.ndarray, fps: float) -> CueTrack:
    """Cues from the ARKit weights alone (a .fap input): the first from_shapes rule each frame matches;
    a run of frames with one rule is one cue, from its first frame to the next run's (the last one ends
    at the last frame)."""
    rules = kb.cues.from_shapes
    F = len(weights)
    if F == 0:
        return _empty([r.id for r in rules])
    choice = np.full(F, len(rules) - 1)
    undecided = np.ones(F, bool)
    for i, rule in enumerate(rules):
        ok = undecided.copy()
        for control, cmp in rule.when.items():
            w = weights[:, ARKIT.index(control)]
            for op, bound in (("gt", cmp.gt), ("ge", cmp.ge), ("lt", cmp.lt), ("le", cmp.le)):
                if bound is not None:
                    ok &= {"gt": w > bound, "ge": w >= bound, "lt": w < bound, "le": w <= bound}[op]
        choice[ok] = i
        undecided &= ~ok
    first = np.flatnonzero(np.r_[True, choice[1:] != choice[:-1]])
    start = first / fps
    end = np.r_[first[1:] / fps, (F - 1) / fps if F > 1 else 1 / fps]
    end = np.maximum(end, start)
    shapes = np.array([RHUBARB.index(r.cue) for r in rules])
    visemes = np.array([OCULUS.index(kb.cues.oculus_of_shape[r.cue]) for r in rules])
    c = choice[first]
    track = CueTrack(start, end, visemes[c], shapes[c], c, [r.id for r in rules])
    keep = np.flatnonzero(track.end > track.start)
    return track.take(keep) if len(keep) else track.take(slice(0, 1))


def hold(cues: CueTrack, min_hold: float, protected) -> CueTrack:
    """Merge cues shorter than ``min_hold`` into their neighbour (the previous one, or the next at the
    start), except protected visemes; then merge equal neighbours. Arrays throughout: the cues kept are
    the long (or protected) ones, each absorbing the short ones after it; a run of kept cues with one
    viseme and shape is one cue, with its first cue's start and rule, up to where the next run starts."""
    n = len(cues)
    if n == 0:
        return cues
    eps = 1e-9
    prot = np.isin(cues.viseme, [OCULUS.index(v) for v in protected])
    s0 = cues.start[0]
    # at the start, short cues gather into the first cue whose end is min_hold past the first start
    lead = np.flatnonzero((cues.end - s0 >= min_hold - eps) | prot)
    if len(lead) == 0:
        return _empty(cues.rules)
    k = int(lead[0])
    keep = (cues.end - cues.start >= min_hold - eps) | prot
    keep[:k + 1] = False
    keep[k] = True
    kept = np.flatnonzero(keep)
    key = cues.viseme[kept] * len(RHUBARB) + cues.shape[kept]
    heads = kept[np.r_[True, key[1:] != key[:-1]]]        # the first kept cue of each run
    last = np.r_[heads[1:] - 1, n - 1]                      # the last cue (kept or short) each run takes in
    start = cues.start[heads].copy()
    start[0] = s0
    return CueTrack(start, cues.end[last], cues.viseme[heads], cues.shape[heads], cues.rule[heads], cues.rules)


def contiguous(cues: CueTrack, duration: float, cues_kb) -> CueTrack:
    """Cues that start at 0, touch each other and end at ``duration`` (the pause viseme fills the gaps)."""
    pause = OCULUS.index(cues_kb.pause)
    shape = RHUBARB.index(_shape(cues_kb.rhubarb[cues_kb.pause], 0.0))
    rules = list(cues.rules) + ["gap"]
    gap_rule = len(rules) - 1
    n = len(cues)
    prev = np.r_[0.0, cues.end[:-1]] if n else np.zeros(0)  # where the previous cue ended
    gap = cues.start > prev + 1e-9
    s = np.maximum(prev, cues.start)
    tail = duration > (cues.end[-1] if n else 0.0) + 1e-9
    # interleave: before cue i its gap (if any); after the last cue, the tail gap
    start = np.empty(2 * n + 1)
    end = np.empty(2 * n + 1)
    vis = np.empty(2 * n + 1, np.int64)
    shp = np.empty(2 * n + 1, np.int64)
    rule = np.empty(2 * n + 1, np.int64)
    present = np.zeros(2 * n + 1, bool)
    start[0:2 * n:2], end[0:2 * n:2], present[0:2 * n:2] = prev, cues.start, gap
    vis[0::2], shp[0::2], rule[0::2] = pause, shape, gap_rule
    start[1::2], end[1::2], present[1::2] = s, cues.end, True
    vis[1::2], shp[1::2], rule[1::2] = cues.viseme, cues.shape, cues.rule
    start[2 * n], end[2 * n], present[2 * n] = (cues.end[-1] if n else 0.0), duration, tail
    keep = present & (end > start)
    return CueTrack(start[keep], end[keep], vis[keep], shp[keep], rule[keep], rules)


def viseme_weights(cues: CueTrack, n_frames: int, fps: float) -> np.ndarray:
    """(F, 15) Oculus weights: the frame's cue at 1, softened over 3 frames (1/4, 1/2, 1/4): rows sum to 1."""
    w = np.zeros((n_frames, len(OCULUS)))
    t = np.arange(n_frames) / fps
    idx = np.clip(np.searchsorted(cues.start, t + 1e-9, side="right") - 1, 0, len(cues) - 1)
    w[np.arange(n_frames), cues.viseme[idx]] = 1.0
    if n_frames > 2:
        pad = np.vstack([w[:1], w, w[-1:]])
        # 0.25 x before + 0.5 x this + 0.25 x after, in that order, in two buffers (an hour's is 11 MB)
        np.multiply(pad[:-2], 0.25, out=w)
        part = np.multiply(pad[1:-1], 0.5)
        w += part
        np.multiply(pad[2:], 0.25, out=part)
        w += part
    return w
