"""Blinks (expressions/styles/*.yaml `blink`): periodic blinks with log-normal intervals around the
style's rate, plus blinks on events (accents, boundaries, pauses), each one instance of the library's
blink expression whose onset, apex and offset are its closing, closed and opening phases.

Rules, in time order: no blink sooner than `min_interval` after the previous one; none that overlaps
an expression closing the upper lids by `suppress_above` of a blink's closure (a closed-eyes
expression is not blinked through, from its onset to the end of its offset); every blink restarts the periodic clock (an event blink takes
the place of the periodic one that would have followed)."""

from __future__ import annotations

import numpy as np

from moue.face.behaviour.draws import Draws
from moue.face.expressions import Instance, frames_of, shared_values

LIDS = (19, 20)          # close_t_l_eyelid, close_t_r_eyelid


def closed_eyes(instances, n_frames: int, threshold: float) -> np.ndarray:
    """Per frame, whether a closed-eyes expression is under way: an instance whose upper-lid closure
    reaches `threshold` (FAPU), over its whole course (onset, apex and offset)."""
    out = np.zeros(n_frames + 1, np.int64)
    for inst in instances:
        if max((inst.values.get(n, 0.0) for n in LIDS), default=0.0) >= threshold and inst.start < n_frames:
            out[inst.start] += 1
            out[min(inst.end + 1, n_frames)] -= 1
    return out.cumsum()[:-1] > 0


def blinks(kb, style, utt, events, instances, fps: float, n_frames: int, seed: int) -> list[Instance]:
    b = style.blink
    if b is None or utt.duration <= 0:
        return []
    ex = kb.library.expressions[b.expression]
    values = shared_values(kb, ex, 1.0)
    full = max(values.get(n, 0.0) for n in LIDS)
    closed = closed_eyes(instances, n_frames, b.suppress_above * full) if full > 0 else np.zeros(n_frames, bool)
    duration = utt.duration
    closing, closed_for, opening = ((r.min, r.max) for r in (b.closing, b.closed, b.opening))
    shut = bool(closed.any())                 # (most documents close no eyes: no check per blink)
    rng = Draws(seed, "blink")
    mean = 60.0 / b.rate.mean

    def interval() -> float:
        return rng.lognormal(mean, b.spread)

    wanted = [(e.t, e.name, e.line) for e in events if e.name in b.on and rng.chance(b.on[e.name])]
    out: list[Instance] = []
    last = -np.inf
    nxt = rng.uniform(0.0, mean)              # the first periodic blink: a random phase of the interval
    i = 0
    while True:
        if i < len(wanted) and wanted[i][0] < nxt:
            t, kind, line = wanted[i]
            i += 1
        else:
            t, kind, line = nxt, "periodic", 0
            nxt = t + interval()
        if t >= duration:
            if kind == "periodic":
                break
            continue
        start = frames_of(t, fps)
        if t - last < b.min_interval:
            continue
        on = max(1, frames_of(rng.uniform(*closing), fps))
        apex = frames_of(rng.uniform(*closed_for), fps)
        off = max(1, frames_of(rng.uniform(*opening), fps))
        if shut and closed[start:start + on + apex + off + 1].any():
            continue                              # inside (or overlapping) a closed-eyes expression
        out.append(Instance(b.expression, f"blink.{kind}", line, start, on, apex, off, 1.0, values,
                            None, -2, rule=("blink", "rate") if kind == "periodic" else ("blink", "on", kind)))
        last = t
        if kind != "periodic":
            nxt = t + interval()                  # an event blink restarts the periodic clock
    return out
