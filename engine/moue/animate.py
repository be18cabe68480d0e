"""`moue animate`: APML (or text, or timed phonemes) -> FAP timeline. The main job, end to end.

front end (APML parse, speech timing, <pause>) -> face (expression instances) -> lips (the declared
passes, with the emotion of the enclosing affect) -> compose -> writers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from moue.face.compose import compose
from moue.face.expressions import Instance, instantiate, render, tag_spans
from moue.faptable import FapTable
from moue.lips.run import emotion_weights, run_lips
from moue.utterance import Utterance


@dataclass
class Result:
    utt: Utterance
    fps: float
    table: FapTable
    instances: list[Instance] = field(default_factory=list)
    source: str = ""
    lips: object = None
    wav: Optional[bytes] = None

    @property
    def used(self) -> list[int]:
        return self.table.used

    @property
    def values(self) -> np.ndarray:
        """(frames, 68) float FAPU (for inspection; the writers read the table's rows)."""
        return self.table.dense()


def lip_controls(kb, utt: Utterance, doc, default: str, spans=None):
    """Per phone, what the lip model gets from the innermost enclosing tag: the emotion of its affect
    (an intensity picks a blend through emotions.yaml intensity_blends) and the tension= and
    articulation= qualifiers (paper §7.1). Each is None when no tag sets it."""
    if doc is None:
        return None, None, None
    spans = spans if spans is not None else tag_spans(kb, doc, utt)
    n = len(utt.phones)
    emotions, tensions, articulations = [default] * n, [None] * n, [None] * n
    set_e = set_t = set_a = False
    starts = utt.starts
    lo = starts.searchsorted(np.array([s.t0 for s in spans]) - 1e-9, side="left").tolist()
    hi = starts.searchsorted(np.array([s.t1 for s in spans]) - 1e-9, side="left").tolist()
    blends = kb.emotions.intensity_blends
    expressions = kb.library.expressions
    checked: set[str] = set()
    for k in sorted(range(len(spans)), key=lambda k: spans[k].tag.depth):
        a, b = lo[k], hi[k]
        if b <= a:
            continue
        tag = spans[k].tag
        for key, target in (("tension", tensions), ("articulation", articulations)):
            if key in tag.expressivity:
                target[a:b] = [tag.expressivity[key]] * (b - a)
                set_t |= key == "tension"
                set_a |= key == "articulation"
        for meaning in spans[k].meanings:
            emo = expressions[meaning].emotion
            if emo is None:
                continue
            steps = blends.get(emo)
            if steps and "intensity" in tag.expressivity:
                x = tag.expressivity["intensity"]
                emo = next((s.emotion for s in steps if x <= s.up_to), emo)
            if emo not in checked:
                emotion_weights(kb, emo, f"{doc.path}:{tag.line}")
                checked.add(emo)
            emotions[a:b] = [emo] * (b - a)
            set_e = True
    return (emotions if set_e else None, tensions if set_t else None, articulations if set_a else None)


def animate(kb, utt: Utterance, doc=None, *, fps: float = 25.0, emotion: Optional[str] = None,
            tension: Optional[str] = None, articulation: Optional[str] = None, rate: Optional[float] = None,
            source: str = "", trace: bool = False) -> Result:
    default = emotion or "neutral"
    spans = tag_spans(kb, doc, utt) if doc is not None else None
    emotions, tensions, articulations = lip_controls(kb, utt, doc, default, spans)
    st = run_lips(kb, utt, emotion=default, emotions=emotions, tension=tension, articulation=articulation,
                  fps=fps, rate=rate, tensions=tensions, articulations=articulations, trace=trace,
                  lean=not trace)
    instances = instantiate(kb, doc, utt, fps, spans) if doc is not None else []
    table = compose(kb, st, render(instances, len(st.frames), kb.face.overlap))
    check_range(table, fps, source)
    return Result(utt, fps, table, instances, source, st)


def check_range(table: FapTable, fps: float, source: str) -> None:
    """Every FAP value must be finite and within +-FAP_LIMIT FAPU: a larger one is a wrong animation
    (a gain or an intensity far too high), never written silently."""
    from moue import faps
    from moue.errors import MoueError, Problem
    rows = table.rows
    if rows.size == 0 or (rows.max() <= faps.FAP_LIMIT and rows.min() >= -faps.FAP_LIMIT):
        return                                         # (NaN fails both comparisons)
    bad = ~np.isfinite(rows) | (np.abs(rows) > faps.FAP_LIMIT)
    f = int(np.flatnonzero(bad.any(axis=0))[0])                    # the first frame, then the first FAP
    c = int(np.flatnonzero(bad[:, f])[0])
    fap = faps.BY_NUMBER[table.used[c]]
    raise MoueError(Problem(source or "moue animate", 1, 1, "IN010", f"FAP {fap.number} {fap.name} reaches "
                            f"{rows[c, f]:.0f} FAPU at frame {f} ({f / fps:.2f} s), beyond the +-{faps.FAP_LIMIT} "
                            "FAPU of a face: check the intensity attributes and the gains of expressions/face.yaml"))
