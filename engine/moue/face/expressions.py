"""The facial-expression model (paper §3-5): meanings -> expressions with onset/apex/offset and intensity.

Temporal course, in frames at the animation's fps (paper §5):
- default: the expression starts at the tag's start and lasts the tag's speech time T; onset and
  offset are the library constants (per expression, else the library default); apex = rest;
- delay="P%": the start is delayed by P% of T;
- duration="P%": the total length is P% of T; the apex absorbs the change, onset and offset stay;
- onset="N" / offset="N": N animation frames (0 = the default constant);
- intensity="F": every FAP of the expression is multiplied by F.
Rounding (half up, never to even): start = round((tag start + P% x T) x fps); length = round(T x
duration x fps); onset/offset given in seconds are rounded to frames, at least 1 frame when non-zero. Too short: when
onset + offset exceed the length, both shrink in proportion (rounded, onset first) and the apex is 0.
Envelope: linear rise over the onset, 1 over the apex, linear fall over the offset (paper Fig. 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from moue import faps
from moue.apml.timing import tag_times
from moue.faptable import FapTable
from moue.errors import MoueError, Problem, did_you_mean
from moue.memo import memo


@dataclass
class Instance:
    meaning: str
    tag: str
    line: int
    start: int            # frame
    onset: int            # frames
    apex: int
    offset: int
    intensity: float
    values: dict[int, float] = field(default_factory=dict)   # FAP number -> FAPU at full envelope
    emotion: str | None = None
    depth: int = 0
    rule: tuple | None = None         # a behaviour's key path in its style (Behaviour.origin); None for a tag's
    function: str = ""                # the communicative function (affect, belief-relation, ...; blink, gaze, head)

    @property
    def role(self) -> str:
        """The function that ranks this expression in a face region (expressions/face.yaml `regions`):
        a tag's function, or a behaviour's kind (blink.periodic -> blink)."""
        return self.function or self.tag.split(".", 1)[0]

    @property
    def end(self) -> int:
        return self.start + self.onset + self.apex + self.offset

    @property
    def n_envelope(self) -> int:
        """The number of frames of `envelope`: the rise's onset + 1 (0, 1/on, ..., 1), the apex, the fall."""
        return (self.onset + 1 if self.onset else 0) + self.apex + self.offset

    def envelope(self) -> np.ndarray:
        """Weights of the frames start .. end (inclusive of the last offset frame, which is 0)."""
        on, apex, off = self.onset, self.apex, self.offset
        k = on + 1 if on else 0
        env = np.empty(self.n_envelope)
        if on:
            env[:k] = _ramp(on)
        env[k:k + apex] = 1.0
        if off:
            env[k + apex:] = _fall(off)
        return env

    def as_dict(self, fps: float) -> dict:
        return {"meaning": self.meaning, "tag": self.tag, "line": self.line, "start_frame": self.start,
                "onset_frames": self.onset, "apex_frames": self.apex, "offset_frames": self.offset,
                "start": round(self.start / fps, 4), "end": round(self.end / fps, 4),
                "intensity": self.intensity, "emotion": self.emotion}


_RAMPS: dict[int, np.ndarray] = {}


def _ramp(n: int) -> np.ndarray:
    """0, 1/n, ..., 1 (read only; shared)."""
    r = _RAMPS.get(n)
    if r is None:
        r = np.concatenate([[0.0], np.arange(1, n + 1) / n])
        r.flags.writeable = False
        if len(_RAMPS) < 4096:
            _RAMPS[n] = r
    return r


_FALLS: dict[int, np.ndarray] = {}


def _fall(n: int) -> np.ndarray:
    """1 - 1/n, ..., 0 (read only; shared): the offset of an envelope."""
    r = _FALLS.get(n)
    if r is None:
        r = 1.0 - _ramp(n)[1:]
        r.flags.writeable = False
        if len(_FALLS) < 4096:
            _FALLS[n] = r
    return r


_MEANINGS: dict[tuple, tuple] = {}


def meanings_of(kb, tag, path: str, doc=None) -> list[str]:
    """The library meanings an APML tag selects (expressions/apml.yaml); memoised per tag name and
    attributes (a long document repeats the same few tags)."""
    return [m for m, _ in functions_of(kb, tag, path, doc)]


def functions_of(kb, tag, path: str, doc=None) -> list[tuple[str, str]]:
    """(meaning, communicative function) of each meaning an APML tag selects: the function is the
    attribute that selected it (affect, certainty, belief-relation), or the tag's own name (performative
    type=, emphasis, adjectival, ...); expressions/face.yaml `regions` rank them."""
    return memo(_MEANINGS, (kb.apml, kb.library), (tag.name, tuple(sorted(tag.attrs.items()))),
                lambda: _meanings(kb, tag, path, doc), limit=10_000)


def function_name(tag: str, attribute) -> str:
    return attribute if attribute not in (None, "type") else tag


def _meanings(kb, tag, path: str, doc) -> list[tuple[str, str]]:
    out = []
    for m in kb.apml.meanings:
        if m.tag != tag.name:
            continue
        if m.attribute is None:
            if m.meaning:
                out.append((m.meaning, function_name(m.tag, None)))
            continue
        value = tag.attrs.get(m.attribute)
        if value is None:
            continue
        if m.values:
            meaning = m.values.get(value)
        else:
            meaning = value
            if meaning not in kb.library.expressions:
                col = doc.col(tag.line, f"{m.attribute}=") if doc is not None else 1
                raise MoueError(Problem(path, tag.line, col, "IN007", f"<{tag.name} {m.attribute}=\"{value}\">: "
                                        "no such expression in the library"
                                        + did_you_mean(value, kb.library.expressions)))
        if meaning:
            out.append((meaning, function_name(m.tag, m.attribute)))
    return out


def frames_of(seconds: float, fps: float) -> int:
    """Seconds to frames, rounding half up (deterministic; Python's round() would round half to even)."""
    return int(math.floor(seconds * fps + 0.5 + 1e-9))


def timing(T: float, start: float, ex, lib, expr: dict, fps: float) -> tuple[int, int, int, int]:
    """(start frame, onset, apex, offset) of an expression over a tag (see the module docstring)."""
    delay = expr.get("delay", 0.0)
    duration = expr.get("duration", 1.0)
    start_f = frames_of(start + delay * T, fps)
    total = frames_of(T * duration, fps)

    def frames(key, default_s):
        n = expr.get(key, 0)
        if n:
            return n
        return max(1, frames_of(default_s, fps)) if default_s > 0 else 0

    on = frames("onset", ex.onset if ex.onset is not None else lib.default_onset)
    off = frames("offset", ex.offset if ex.offset is not None else lib.default_offset)
    if on + off > total:
        s = on + off
        on = frames_of(total * on / s, 1.0) if s else 0
        off = total - on
    return start_f, on, total - on - off, off


def fap_values(kb, ex, intensity: float) -> dict[int, float]:
    """FAP values of an expression at an intensity, with the display thresholds of paper §4."""
    out: dict[int, float] = {}
    actions = kb.actions.actions
    for au, weight in ex.actions.items():
        act = actions[au]
        thr = ex.thresholds.get(au, ex.thresholds.get(act.region, 0.0))
        if intensity < thr:
            continue            # too lightly felt: this movement is not displayed
        for name, v in act.faps.items():
            num = faps.resolve(name).number
            out[num] = out.get(num, 0.0) + v * weight * intensity
    for name, v in ex.faps.items():
        num = faps.resolve(name).number
        out[num] = out.get(num, 0.0) + v * intensity
    return out


class TagSpan(NamedTuple):
    """A tag with the time of the speech inside it and the library meanings it selects."""

    tag: object
    t0: float
    t1: float
    meanings: list[str]
    functions: tuple = ()          # the communicative function of each meaning (empty: unknown)


def tag_spans(kb, doc, utt) -> list[TagSpan]:
    """Every tag of a document, in document order (tag times vectorised, meanings looked up once per
    distinct tag name and attributes)."""
    t0, t1 = tag_times(utt, doc.tags)
    seen: dict[tuple, tuple[list[str], list[str]]] = {}
    out = []
    for tag, a, b in zip(doc.tags, t0.tolist(), t1.tolist()):
        key = (tag.name, tuple(sorted(tag.attrs.items())))
        m = seen.get(key)
        if m is None:
            pairs = functions_of(kb, tag, doc.path, doc)
            m = seen[key] = ([x for x, _ in pairs], tuple(f for _, f in pairs))
        out.append(TagSpan(tag, a, b, m[0], m[1]))
    return out


_VALUES: dict = {}      # (expression, action library, intensity) -> FAP values (shared, never modified)


def shared_values(kb, ex, intensity: float) -> dict[int, float]:
    """fap_values, memoised: one dict per expression and intensity, shared by every instance (render
    scales one envelope track per shared dict)."""
    return memo(_VALUES, (ex, kb.actions), intensity, lambda: fap_values(kb, ex, intensity), limit=4096)


def instantiate(kb, doc, utt, fps: float, spans: list[TagSpan] | None = None) -> list[Instance]:
    lib = kb.library
    out: list[Instance] = []
    for span in (spans if spans is not None else tag_spans(kb, doc, utt)):
        tag, t0, t1 = span.tag, span.t0, span.t1
        functions = span.functions or [""] * len(span.meanings)
        for meaning, function in zip(span.meanings, functions):
            ex = lib.expressions[meaning]
            intensity = tag.expressivity.get("intensity", 1.0)
            start, on, apex, off = timing(t1 - t0, t0, ex, lib, tag.expressivity, fps)
            if on + apex + off == 0:
                continue
            values = shared_values(kb, ex, intensity)
            inst = Instance(meaning, tag.name, tag.line, start, on, apex, off, intensity,
                            values, ex.emotion, tag.depth, function=function)
            out.append(inst)
    return out


BLOCK = 50_000      # values up to which rows are combined as one block (per-call cost) rather than one by one
FEW = 8             # instances up to which envelopes are placed one by one rather than all at once


def combine_rows(out: np.ndarray, rows: list[int], block, policy: str, rest: np.ndarray | None = None) -> None:
    """Combine values into rows of `out` by a composition policy: `add`, `max` (the larger magnitude),
    `lips` (out + rest x values), or anything else (the values replace the row). ``block(sel)`` gives
    the values of the rows ``rows[sel]`` (``sel`` a slice). Long timelines go row by
    row, in place; short ones as one block of rows (the per-call cost dominates there)."""
    if len(rows) * out.shape[1] > BLOCK:
        for j, r in enumerate(rows):
            _combine(out[r:r + 1], block(slice(j, j + 1)), policy, rest)     # a view: in place
        return
    idx = np.array(rows)
    cur = out[idx]
    _combine(cur, block(slice(None)), policy, rest)
    out[idx] = cur


def _combine(cur: np.ndarray, e: np.ndarray, policy: str, rest) -> None:
    if policy == "lips":
        cur += rest * e
    elif policy == "add":
        cur += e
    elif policy == "max":
        np.copyto(cur, e, where=np.abs(e) > np.abs(cur))
    else:
        cur[...] = e


def _spans(live: list[Instance], which: np.ndarray, n_groups: int, n_frames: int) -> tuple[np.ndarray, np.ndarray]:
    """(first frame, end frame) of each group's envelopes: a group's track covers only its own frames.
    (A track of every group over the whole timeline cost an hour's render 386 MB: each gaze shift of
    its own amount is a group of its own.)"""
    start = np.array([i.start for i in live])
    end = np.minimum(np.array([i.start + i.n_envelope for i in live]), n_frames)
    lo = np.full(n_groups, n_frames)
    hi = np.zeros(n_groups, dtype=lo.dtype)
    np.minimum.at(lo, which, start)
    np.maximum.at(hi, which, end)
    return lo, hi


def _tracks(live: list[Instance], which: np.ndarray, lo: np.ndarray, hi: np.ndarray, add: bool) -> list[np.ndarray]:
    """Each group's track over its frames lo .. hi: every instance's envelope (the numbers of
    Instance.envelope), combined into its group's track by max (or sum), all instances at once."""
    start = np.array([i.start for i in live])
    on = np.array([i.onset for i in live])
    apex = np.array([i.apex for i in live])
    off = np.array([i.offset for i in live])
    k = np.where(on > 0, on + 1, 0)                      # rise frames: 0, 1/on, ..., 1
    length = k + apex + off
    of = np.arange(len(live)).repeat(length)             # instance of each envelope frame
    pos = np.arange(len(of)) - (length.cumsum() - length).repeat(length)
    value = np.ones(len(of))
    kk, aa = k[of], k[of] + apex[of]
    rise, fall = pos < kk, pos >= aa
    value[rise] = pos[rise] / on[of][rise]
    value[fall] = 1.0 - (pos[fall] - aa[fall] + 1) / off[of][fall]
    size = hi - lo
    base = size.cumsum() - size                          # each group's place in one buffer
    g = which[of]
    frame = start[of] + pos
    keep = frame < hi[g]
    flat = np.zeros(int(size.sum()))
    (np.add if add else np.maximum).at(flat, (base[g] + frame - lo[g])[keep], value[keep])
    return [flat[b:b + n] for b, n in zip(base.tolist(), size.tolist())]


def render(instances: list[Instance], n_frames: int, policy: str, extra=()) -> FapTable:
    """The expression FAPs (FAP-major rows); overlapping expressions combine by `policy` (max | add | last).

    Instances that share their FAP values (same meaning and intensity) scale one envelope track: for
    `max` and `add` the envelopes of such instances combine on the track (they are >= 0, so the max,
    or the sum, of the blocks is the values times the max, or the sum, of the envelopes), then the
    tracks combine FAP by FAP in order of first appearance. A track covers its group's frames only:
    elsewhere its values times 0 would change no row. ``extra``: FAPs to give a row of zeros too (the
    face regions' rows, added in place by render_face)."""
    live = [i for i in instances
            if i.values and i.start < n_frames and i.onset + i.apex + i.offset > 0]
    groups: dict[int, tuple[dict, int, np.ndarray]] = {}     # id(values) -> (values, first frame, track)
    if policy == "last":
        for inst in sorted(live, key=lambda i: (i.depth, i.start)):
            groups[len(groups)] = (inst.values, inst.start, inst.envelope()[: n_frames - inst.start])
    elif live:
        index: dict[int, tuple[dict, int]] = {}
        which = []
        for inst in live:
            g = index.get(id(inst.values))
            if g is None or g[0] is not inst.values:
                index[id(inst.values)] = (inst.values, len(index))
            which.append(index[id(inst.values)][1])
        which = np.array(which)
        lo, hi = _spans(live, which, len(index), n_frames)
        if len(live) <= FEW:                          # a few instances: one by one costs less
            tracks = [np.zeros(h - l) for l, h in zip(lo.tolist(), hi.tolist())]
            for inst, g in zip(live, which.tolist()):
                env = inst.envelope()[: n_frames - inst.start]
                seg = tracks[g][inst.start - lo[g]:inst.start - lo[g] + len(env)]
                if policy == "add":
                    seg += env
                else:
                    np.maximum(seg, env, out=seg)
        else:
            tracks = _tracks(live, which, lo, hi, policy == "add")
        groups = {key: (values, int(lo[k]), tracks[k]) for key, (values, k) in index.items()}
    nums = sorted({n for values, _, _ in groups.values() for n in values} | set(extra))
    index_of = {n: k for k, n in enumerate(nums)}
    out = np.zeros((len(nums), n_frames))
    for values, a, track in groups.values():
        rows = [index_of[n] for n in values]
        vals = np.array(list(values.values()))[:, None]
        if policy == "last":
            seg = out[np.array(rows), a:a + len(track)]
            out[np.array(rows), a:a + len(track)] = np.where(track > 0, vals * track, seg)
            continue
        span = out[:, a:a + len(track)]                  # a view: combined in place
        # on a long timeline an envelope is mostly 0 (an expression lasts its tag): where it is 0 the
        # values times it are +-0, which neither `max` nor `add` lets change a row, so only the frames
        # where it is > 0 are combined, row by row, when they are fewer than half
        long = len(rows) * len(track) > BLOCK and policy in ("max", "add")
        frames_on = track.nonzero()[0] if long else None
        if frames_on is not None and 2 * len(frames_on) < len(track):
            e = vals * track[frames_on]
            for j, r in enumerate(rows):
                row = span[r]
                cur = row[frames_on]
                _combine(cur, e[j], policy, None)
                row[frames_on] = cur
        else:
            combine_rows(span, rows, lambda sel: vals[sel] * track, policy)
    return FapTable(nums, out)


def region_rank(region, inst: Instance) -> int:
    """An expression's rank in a face region (0 the strongest): its function's place in the region's
    `order`; unlisted functions rank last, together."""
    return region.order.index(inst.role) if inst.role in region.order else len(region.order)


def render_face(face, instances: list[Instance], n_frames: int) -> FapTable:
    """The expression FAPs with face regions (expressions/face.yaml `regions`, issue 30): outside the
    regions, expressions combine by `overlap` (render); inside a region, the expressions of each
    communicative function combine by `overlap`, and the functions by rank, strongest first: a weaker
    rank shows by as much as its envelope exceeds the stronger ranks' (its values x max(0, envelope -
    the stronger envelopes)), so at an affect's apex the region shows the affect alone (its sign, and
    its Fig. 3 course frame by frame when both start together), and a belief relation's raise shows fully
    where no affect is on, giving way smoothly as the affect's onset rises."""
    if not face.regions:
        return render(instances, n_frames, face.overlap)
    from dataclasses import replace

    from moue import faps as F
    owner: dict[int, str] = {}
    for name, reg in face.regions.items():
        for ref in reg.faps:
            owner[F.resolve(ref).number] = name
    splits: dict[int, dict] = {}                 # id(values) -> {region or None: values}; shared dicts stay shared
    plain: list[Instance] = []
    ranked: dict[str, dict[int, list[Instance]]] = {}
    for inst in instances:
        parts = splits.get(id(inst.values))
        if parts is None:
            parts = {}
            for n, v in inst.values.items():
                parts.setdefault(owner.get(n), {})[n] = v
            splits[id(inst.values)] = parts
        for region, values in parts.items():
            part = inst if len(parts) == 1 else replace(inst, values=values)
            if region is None:
                plain.append(part)
                continue
            ranked.setdefault(region, {}).setdefault(region_rank(face.regions[region], inst), []).append(part)
    parts = []                                   # (the share it shows, its table) of each region's ranks
    for region, by_rank in ranked.items():
        stronger = np.zeros(n_frames)            # the largest envelope of the stronger ranks
        for rank in sorted(by_rank):
            group = by_rank[rank]
            env = np.zeros(n_frames)
            for inst in group:
                e = inst.envelope()[: max(0, n_frames - inst.start)]
                seg = env[inst.start:inst.start + len(e)]
                np.maximum(seg, e, out=seg)
            # a rank shows by as much as its envelope exceeds the stronger ones': its values times
            # max(0, env - stronger) (render applied env: scaled by that over env)
            left = np.divide(np.maximum(env - stronger, 0.0), env, out=np.zeros(n_frames), where=env > 0)
            parts.append((left, render(group, n_frames, face.overlap)))
            np.maximum(stronger, env, out=stronger)
    # the regions' FAPs get their rows in the table of the rest (a FAP is in one region or in none), and
    # the ranks are added there in place: no second table of the whole face (an hour's is 25 MB)
    base = render(plain, n_frames, face.overlap, extra={n for _, t in parts for n in t.used})
    row_of = {n: k for k, n in enumerate(base.used)}
    for left, t in parts:
        for k, n in enumerate(t.used):
            base.rows[row_of[n]] += left * t.rows[k]
    return base
