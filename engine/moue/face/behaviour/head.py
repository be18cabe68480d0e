"""Head movement (expressions/styles/*.yaml `head`): nods on events (the pitch accent of an emphasis),
each an instance of the library's nod expression with its apex at the event; other movements on events
(`moves`: the head down at a low boundary tone, up at a high one, turned aside on an accent); and a small idle motion
while speaking: per axis (head pitch, yaw, roll), a sum of slow sinusoids of random period and phase
whose peaks stay within the style's amplitude, faded in and out at the ends of the utterance."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.face.behaviour.draws import Draws
from moue.face.expressions import Instance, frames_of, shared_values
from moue.faptable import FapTable


def nods(kb, style, events, fps: float, seed: int) -> list[Instance]:
    h = style.head
    if h is None or h.nod is None:
        return []
    n = h.nod
    rng = Draws(seed, "head")
    ex = kb.library.expressions[n.expression]
    values = shared_values(kb, ex, n.amount)
    on, apex, off = max(1, frames_of(n.onset, fps)), frames_of(n.apex, fps), max(1, frames_of(n.offset, fps))
    out = []
    last_end = -1
    for e in events:
        if e.name not in n.on or not rng.chance(n.on[e.name]):
            continue
        start = max(0, frames_of(e.t, fps) - on)
        if start <= last_end:
            continue                                  # the previous nod is still moving
        out.append(Instance(n.expression, f"head.nod.{e.name}", e.line, start, on, apex, off, n.amount, values,
                            None, -2, rule=("head", "nod", "on", e.name)))
        last_end = start + on + apex + off
    return out


def moves(kb, style, events, fps: float, seed: int) -> list[Instance]:
    """The style's head movements on events (`head.moves`): for each, at each event it names (with its
    chance), an instance of one of its expressions (drawn by weight), the apex at the event's time; a
    movement does not start while its previous one is still moving."""
    h = style.head
    if h is None or not h.moves:
        return []
    out = []
    for name, mv in h.moves.items():
        rng = Draws(seed + 101 + sum(map(ord, name)), "head")
        on, apex, off = max(1, frames_of(mv.onset, fps)), frames_of(mv.apex, fps), max(1, frames_of(mv.offset, fps))
        last_end = -1
        for e in events:
            if e.name not in mv.on or not rng.chance(mv.on[e.name]):
                continue
            meaning = rng.pick(mv.expressions)
            start = max(0, frames_of(e.t, fps) - on)
            if start <= last_end:
                continue
            values = shared_values(kb, kb.library.expressions[meaning], mv.amount)
            out.append(Instance(meaning, f"head.{name}.{e.name}", e.line, start, on, apex, off, mv.amount, values,
                                None, -2, rule=("head", "moves", name, "on", e.name)))
            last_end = start + on + apex + off
    return out


def idle(style, n_frames: int, fps: float, seed: int, duration: float) -> FapTable | None:
    h = style.head
    if h is None or h.idle is None or n_frames == 0:
        return None
    i = h.idle
    rng = Draws(seed + 7, "head")
    t = np.arange(n_frames) / fps
    fade = np.ones(n_frames)
    if i.fade > 0:
        fade = np.clip(np.minimum(t, duration - t) / i.fade, 0.0, 1.0)
    nums, rows = [], []
    for axis in ("head_pitch", "head_yaw", "head_roll"):
        amp = i.amplitude.get(axis, 0.0)
        if not amp:
            continue
        row = np.zeros(n_frames)
        for _ in range(i.components):
            period = rng.uniform(i.period.min, i.period.max)
            phase = rng.uniform(0.0, 2.0 * np.pi)
            row += np.sin(2.0 * np.pi * t / period + phase)
        nums.append(faps.BY_NAME[axis].number)
        rows.append(row * (amp / i.components) * fade)
    if not nums:
        return None
    order = np.argsort(nums)
    return FapTable([nums[k] for k in order], np.array([rows[k] for k in order]))
