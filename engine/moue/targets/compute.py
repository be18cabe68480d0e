"""The avatar controls of an animation, by the mappings of expressions/targets/ (docs/avatars.md):
ARKit weights from the FAP frames, and visemes / mouth cues from the phonemes (or, without phonemes,
from the lip shapes). Everything reads the integer FAP frames as written to a .fap file, so a run from
APML and a run from its .fap give the same controls."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from moue import faps
from moue.targets.names import ARKIT, OCULUS

AU = 1e-5


class Sources:
    """The sources a mapping term may name, per frame (F,): FAPs (FAPU), lip parameters (mm, the FAP
    face.yaml drives with them, divided by its gain), opening and protrusion (mm)."""

    def __init__(self, kb, values: np.ndarray):
        self.v = np.asarray(values, dtype=np.float64)          # (F, 68), column i = FAP i + 1
        self.n_frames = len(self.v)
        self._param: dict[str, tuple[int, float]] = {}
        for entry in kb.face.lips:
            if entry.param not in self._param:
                fap = faps.resolve(entry.faps[0])
                self._param[entry.param] = (fap.number, float(entry.gain))
        self._cache: dict[str, np.ndarray] = {}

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
            out = self.v[:, num - 1] / gain
        else:
            out = self.v[:, faps.BY_NAME[name].number - 1]
        self._cache[name] = out
        return out


def arkit_weights(kb, src: Sources, explain: Optional[str] = None):
    """(F, 52) weights in 0..1, in ARKit order. With ``explain`` (a control): also its terms' values."""
    out = np.zeros((src.n_frames, len(ARKIT)))
    parts = []
    for control, terms in kb.arkit.controls.items():
        k = ARKIT.index(control)
        total = np.zeros(src.n_frames)
        for t in terms:
            x = t.gain * (src(t.source) - t.offset)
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
        out[:, k] = np.clip(total, 0.0, 1.0)
    return (out, parts) if explain is not None else out


def rotations(src: Sources) -> np.ndarray:
    """(F, 9) radians in Live Link Face's order: head yaw, pitch, roll; left eye yaw, pitch, roll; right eye
    yaw, pitch, roll (MPEG-4 signs: yaw + to the face's left, pitch + down, roll + to its right)."""
    z = np.zeros(src.n_frames)
    cols = [src("head_yaw"), src("head_pitch"), src("head_roll"), src("yaw_l_eyeball"), src("pitch_l_eyeball"), z,
            src("yaw_r_eyeball"), src("pitch_r_eyeball"), z]
    return np.stack(cols, axis=1) * AU


@dataclass
class Cue:
    start: float
    end: float
    viseme: str           # Oculus
    shape: str            # Rhubarb
    rule: str             # what chose it: the language table entry, or a from_shapes rule id


def phone_cues(kb, utt, src: Sources, fps: float) -> list[Cue]:
    """One cue per phone by its language's viseme table; Rhubarb's open-vowel variants by the lip opening
    at the phone's widest frame. Without a table for the language: the cues of the lip shapes."""
    cues_kb = kb.cues
    table = cues_kb.languages.get(utt.lang)
    if table is None:
        return shape_cues(kb, arkit_weights(kb, src), fps)
    of = {ph: v for v, phones in table.items() for ph in phones}
    opening = src("opening")
    if not utt.phones:
        return []
    n = src.n_frames
    starts, ends = utt.starts, utt.ends
    f0 = np.minimum(n - 1, np.floor(starts * fps).astype(np.int64))
    f1 = np.minimum(n, np.maximum(f0 + 1, np.ceil(ends * fps).astype(np.int64) + 1))
    # the widest opening of each phone's frames: a running maximum over [f0, f1) per phone
    widest = _window_max(opening, f0, f1)
    out = []
    memo: dict = {}
    for p, w in zip(utt.phones, widest.tolist()):
        viseme = of.get(p.base, cues_kb.pause)                # a pause (or an unlisted phone): the pause viseme
        entry = cues_kb.rhubarb[viseme]
        shape = entry if isinstance(entry, str) else _shape(entry, w)
        rule = memo.get(viseme) or memo.setdefault(viseme, f"languages.{utt.lang}.{viseme}")
        out.append(Cue(p.start, p.end, viseme, shape, rule))
    return out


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


def shape_cues(kb, weights: np.ndarray, fps: float) -> list[Cue]:
    """Cues from the ARKit weights alone (a .fap input): the first from_shapes rule each frame matches."""
    rules = kb.cues.from_shapes
    F = len(weights)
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
    out = []
    start = 0
    for f in range(1, F + 1):
        if f == F or choice[f] != choice[start]:
            rule = rules[int(choice[start])]
            end = f / fps if f < F else (F - 1) / fps if F > 1 else 1 / fps
            out.append(Cue(start / fps, max(end, start / fps), kb.cues.oculus_of_shape[rule.cue], rule.cue, rule.id))
            start = f
    return [c for c in out if c.end > c.start] or out[:1]


def hold(cues: list[Cue], min_hold: float, protected) -> list[Cue]:
    """Merge cues shorter than ``min_hold`` into their neighbour (the previous one, or the next at the
    start), except protected visemes; then merge equal neighbours. One pass: linear in the cues."""
    out: list[Cue] = []
    pending_start = None
    for c in cues:
        if pending_start is not None:
            c = Cue(pending_start, c.end, c.viseme, c.shape, c.rule)
            pending_start = None
        short = c.end - c.start < min_hold - 1e-9 and c.viseme not in protected
        if short and out:
            out[-1] = Cue(out[-1].start, c.end, out[-1].viseme, out[-1].shape, out[-1].rule)
        elif short:
            pending_start = c.start
        elif out and (out[-1].viseme, out[-1].shape) == (c.viseme, c.shape):
            out[-1] = Cue(out[-1].start, c.end, c.viseme, c.shape, out[-1].rule)
        else:
            out.append(c)
    if pending_start is not None and out:
        out[-1] = Cue(out[-1].start, max(out[-1].end, pending_start), out[-1].viseme, out[-1].shape, out[-1].rule)
    return out


def contiguous(cues: list[Cue], duration: float, cues_kb) -> list[Cue]:
    """Cues that start at 0, touch each other and end at ``duration`` (the pause viseme fills the gaps)."""
    pause = cues_kb.pause
    shape = _shape(cues_kb.rhubarb[pause], 0.0)
    out: list[Cue] = []
    t = 0.0
    for c in cues:
        if c.start > t + 1e-9:
            out.append(Cue(t, c.start, pause, shape, "gap"))
        out.append(Cue(max(t, c.start), c.end, c.viseme, c.shape, c.rule))
        t = c.end
    if duration > t + 1e-9:
        out.append(Cue(t, duration, pause, shape, "gap"))
    return [c for c in out if c.end > c.start]


def viseme_weights(cues: list[Cue], n_frames: int, fps: float) -> np.ndarray:
    """(F, 15) Oculus weights: the frame's cue at 1, softened over 3 frames (1/4, 1/2, 1/4): rows sum to 1."""
    w = np.zeros((n_frames, len(OCULUS)))
    starts = np.array([c.start for c in cues])
    t = np.arange(n_frames) / fps
    idx = np.clip(np.searchsorted(starts, t + 1e-9, side="right") - 1, 0, len(cues) - 1)
    w[np.arange(n_frames), [OCULUS.index(cues[i].viseme) for i in idx]] = 1.0
    if n_frames > 2:
        pad = np.vstack([w[:1], w, w[-1:]])
        w = 0.25 * pad[:-2] + 0.5 * pad[1:-1] + 0.25 * pad[2:]
    return w
