"""Gaze (expressions/styles/*.yaml `gaze`): looks at the listener and away from them, alternating with
log-normal lengths whose means are the style's mutual gaze length and the length its aversion ratio
implies (paper §5: "length of mutual gaze, ratio of gaze aversion and looking at"); events turn the
gaze (turn-take: away; turn-give: at the listener up to the end of the tag; theme: away; rheme: at). A look away is one instance of
a gaze expression of the library (look_left, look_down, ...), drawn by the style's direction weights at
its amount, with the saccade as onset and offset; looking at the listener is the neutral gaze."""

from __future__ import annotations

import numpy as np

from moue.face.behaviour.draws import Draws
from moue.face.expressions import Instance, frames_of, shared_values
from moue.faptable import FapTable


def gaze_plan(g, events, duration: float, seed: int, spoken: float) -> list[tuple[float, float, str, object]]:
    """The gaze over the utterance as (t0, t1, state, event or None) intervals that tile [0, duration].

    Looks at the listener and away alternate with lengths drawn around their means. An event the style
    responds to (with its chance) turns the gaze to its state at its time, unless it is there already
    or another event's hold is not over, for at least `for` seconds (the look's length is drawn as any other). An event at a tag's end (the
    turn given) turns it `for` seconds before that end, and when nothing is spoken after it the look
    lasts to the end of the utterance. Events decide when the gaze moves; the lengths keep the style's
    means, so the share of time away stays near the aversion ratio."""
    rng = Draws(seed, "gaze")
    means = {"at": g.mutual_gaze, "away": g.mutual_gaze * g.aversion_ratio / (1.0 - g.aversion_ratio)}

    def length(state: str) -> float:
        return max(g.min_look, rng.lognormal(means[state], g.spread)) if means[state] > 0 else float("inf")

    turns = []                                     # (time, state, minimum hold, event)
    for e in events:
        rule = g.on.get(e.name)
        if rule is None or not rng.chance(rule.p):
            continue
        if e.anchor == "end":
            hold = duration if e.t >= spoken - 1e-6 else e.t
            t = max(0.0, e.t - rule.for_)
            turns.append((t, rule.look, hold - t, e))
        else:
            turns.append((e.t, rule.look, rule.for_, e))
    turns.sort(key=lambda x: (x[0], not x[3].name.startswith("turn-")))   # at one time, the turn's own event
    plan: list[tuple[float, float, str, object]] = []
    t0, state, ev = 0.0, "at", None                # a speaker starts by looking at the listener
    t1 = length(state)
    held = 0.0                                     # an event's look is not turned back before this time
    for when, look, hold, e in turns:
        while t1 <= when:                          # the looks that end before this event
            plan.append((t0, t1, state, ev))
            t0, state, ev = t1, ("away" if state == "at" else "at"), None
            t1 = t0 + length(state)
        if look == state:
            t1 = max(t1, when + hold)              # already there: it holds at least as long as asked
            held = max(held, when + hold)
            continue
        if when < held - 1e-9:
            continue                               # inside another event's hold
        if when > t0:
            plan.append((t0, when, state, ev))
        t0, state, ev = when, look, e
        t1 = when + max(hold, length(state))
        held = when + hold
    while t0 < duration - 1e-9:
        end = min(t1, duration)
        plan.append((t0, end, state, ev))
        t0, state, ev = end, ("away" if state == "at" else "at"), None
        t1 = t0 + length(state)
    return [(a, min(b, duration), st, e) for a, b, st, e in plan if a < duration]


def looks(kb, style, utt, events, fps: float, seed: int, joins: list | None = None) -> list[Instance]:
    """The looks away of the gaze plan, as instances of the style's directions; with ``joins`` (a list), the
    looks wide enough for the head to join are appended to it as (look, degrees) for `coordination`."""
    g = style.gaze
    if g is None or utt.duration <= 0:
        return []
    said = np.flatnonzero(~utt.pauses)
    spoken = float(utt.ends[said[-1]]) if len(said) else 0.0
    plan = gaze_plan(g, events, utt.duration, seed, spoken)
    pick = Draws(seed + 1_000_003, "gaze")           # directions: their own stream, so the plan stays put
    out = []
    for t0, t1, state, ev in plan:
        if state != "away":
            continue
        meaning = pick.pick(g.directions)
        amount = g.amount if isinstance(g.amount, (int, float)) else pick.uniform(g.amount.min, g.amount.max)
        values = shared_values(kb, kb.library.expressions[meaning], amount)   # one dict per direction and amount
        angle = turn_degrees(values)
        seconds = max(g.shift, angle / g.eye_speed) if g.eye_speed else g.shift
        shift = max(1, frames_of(seconds, fps))
        start, total = frames_of(t0, fps), frames_of(t1, fps) - frames_of(t0, fps)
        if total < 2 * shift:
            continue                                  # too short to turn the eyes and back
        rule = ("gaze", "on", ev.name) if ev is not None else ("gaze", "aversion_ratio")
        tag, line = (f"gaze.{ev.name}" if ev is not None else "gaze.aversion"), (ev.line if ev is not None else 0)
        look = Instance(meaning, tag, line, start, shift, total - 2 * shift, shift, amount, values, None, -2, rule=rule)
        out.append(look)
        if g.head is not None and angle > g.head.beyond and joins is not None:
            joins.append((look, angle))
    return out


EYEBALLS = (23, 24, 25, 26)          # yaw_l, yaw_r, pitch_l, pitch_r (AU)
AU_DEG = 1e-5 * 180.0 / np.pi


def turn_degrees(values: dict[int, float]) -> float:
    """The widest eyeball turn of a look's FAP values, in degrees (yaw and pitch together)."""
    yaw = max(abs(values.get(23, 0.0)), abs(values.get(24, 0.0)))
    pitch = max(abs(values.get(25, 0.0)), abs(values.get(26, 0.0)))
    return float(np.hypot(yaw, pitch)) * AU_DEG


def coordination(style, joins: list, n_frames: int, fps: float) -> FapTable | None:
    """Eye-head coordination (style gaze.head) for the looks wider than `beyond` degrees: the head turns the
    part beyond (yaw and pitch in the look's direction: head_yaw and the eyeballs' yaw share a sign, and so
    do the pitches), starting `lag` after the eyes at `speed`, and goes back when the eyes go back (`lag`
    later); the eyes turn back in the head as much as it turns, so the gaze stays where the look put it
    (eye in head = gaze - head). Added to the face, like the idle motion: the looks' own instances keep
    the gaze, and the face's overlap policy never takes the larger of a look and its correction."""
    h = style.gaze.head if style.gaze is not None else None
    if h is None or not joins or n_frames == 0:
        return None
    rows: dict[int, np.ndarray] = {}
    lag = frames_of(h.lag, fps)
    for look, angle in joins:
        if angle <= h.beyond:
            continue                               # the eyes alone cover it
        share = (angle - h.beyond) / angle
        onset = max(1, frames_of((angle - h.beyond) / h.speed, fps))
        apex = look.onset + look.apex - onset
        if apex < 0:
            continue                               # the look is over before the head would arrive
        env = Instance(look.meaning, "gaze.head", look.line, look.start + lag, onset, apex, onset, 1.0).envelope()
        a = look.start + lag
        env = env[: max(0, n_frames - a)]
        v = look.values
        for n, x in ((48, v.get(25, 0.0) * share), (49, v.get(23, 0.0) * share),
                     *((e, -v.get(e, 0.0) * share) for e in EYEBALLS)):
            if x:
                row = rows.get(n)
                if row is None:                    # (a whole timeline of zeros, made once per FAP)
                    row = rows[n] = np.zeros(n_frames)
                row[a:a + len(env)] += x * env
    if not rows:
        return None
    nums = sorted(rows)
    return FapTable(nums, np.array([rows[n] for n in nums]))
