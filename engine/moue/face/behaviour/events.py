"""Behaviour events: moments of the speech that blinks, gaze and head respond to.

From the document: expressions/apml.yaml `events` (turn allocation, theme/rheme, the pitch accent of an
emphasis, boundaries and pauses), each at its tag's start, end or accent (the first stressed vowel in
the tag, its midpoint: where the pitch accent falls). From the speech itself: `pause`, every silent
phone inside the utterance (a phrase boundary of the timing, whatever the input).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Event(NamedTuple):
    name: str
    t: float              # seconds: when the event happens
    anchor: str           # start | end | accent (which time of the tag t is)
    t0: float             # the tag's speech time
    t1: float
    tag: str              # the tag (or "speech")
    line: int


def apml_events(kb, spans, utt) -> list[Event]:
    rules: dict[str, list] = {}
    for ev in kb.apml.events:
        rules.setdefault(ev.tag, []).append(ev)
    if not rules:
        return []
    stressed = np.flatnonzero(utt.stressed) if utt.n else np.array([], int)
    starts = utt.starts[stressed] if len(stressed) else np.array([])
    out = []
    for span in spans:
        for ev in rules.get(span.tag.name, ()):
            if ev.attribute is None:
                name = ev.event
            else:
                value = span.tag.attrs.get(ev.attribute)
                name = ev.values.get(value) if value is not None else None
            if not name:
                continue
            t0, t1 = span.t0, span.t1
            if ev.at == "end":
                t = t1
            elif ev.at == "accent":
                k = int(starts.searchsorted(t0 - 1e-9)) if len(starts) else 0
                if k < len(starts) and starts[k] < t1:
                    s = int(stressed[k])
                    t = 0.5 * (float(utt.starts[s]) + float(utt.ends[s]))
                else:
                    t = 0.5 * (t0 + t1)              # no stressed vowel in the tag: its middle
            else:
                t = t0
            out.append(Event(name, t, ev.at, t0, t1, span.tag.name, span.tag.line))
    return out


def speech_events(utt) -> list[Event]:
    """`pause`: each silent phone between two spoken ones, at its start."""
    if utt.n < 3:
        return []
    silent = utt.pauses[1:-1]
    out = []
    k = np.flatnonzero(silent) + 1
    starts, ends, lines = utt.starts[k].tolist(), utt.ends[k].tolist(), utt.lines[k].tolist()
    for t0, t1, line in zip(starts, ends, lines):
        if t1 > t0:
            out.append(Event("pause", t0, "start", t0, t1, "speech", line))
    return out


def all_events(kb, spans, utt) -> list[Event]:
    out = (apml_events(kb, spans, utt) if spans else []) + speech_events(utt)
    out.sort(key=lambda e: (e.t, e.name))
    return out
