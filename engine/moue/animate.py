"""`moue animate`: APML (or text, or timed phonemes) -> FAP timeline. The main job, end to end.

front end (APML parse, speech timing, <pause>) -> face (expression instances) -> lips (the declared
passes, with the emotion of the enclosing affect) -> compose -> writers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from moue.face.compose import compose
from moue.face.expressions import Instance, instantiate, render
from moue.lips.run import emotion_weights, run_lips
from moue.utterance import Utterance


@dataclass
class Result:
    utt: Utterance
    fps: float
    values: np.ndarray
    used: list[int]
    instances: list[Instance] = field(default_factory=list)
    source: str = ""
    lips: object = None
    wav: Optional[bytes] = None


def lip_emotions(kb, utt: Utterance, doc, default: str) -> Optional[list[str]]:
    """Per phone, the emotion handed to the lip model: that of the innermost tag with an affect."""
    from moue.apml.timing import tag_time
    from moue.face.expressions import meanings_of
    if doc is None:
        return None
    names = [default] * len(utt.phones)
    starts = utt.starts
    changed = False
    for tag in sorted(doc.tags, key=lambda t: t.depth):
        for meaning in meanings_of(kb, tag, doc.path, doc):
            emo = kb.library.expressions[meaning].emotion
            if emo is None:
                continue
            steps = kb.emotions.intensity_blends.get(emo)
            if steps and "intensity" in tag.expressivity:
                x = tag.expressivity["intensity"]
                emo = next((s.emotion for s in steps if x <= s.up_to), emo)
            emotion_weights(kb, emo, f"{doc.path}:{tag.line}")
            t0, t1 = tag_time(utt, tag.char_start, tag.char_end)
            a = int(np.searchsorted(starts, t0 - 1e-9, side="left"))
            b = int(np.searchsorted(starts, t1 - 1e-9, side="left"))
            if b > a:
                names[a:b] = [emo] * (b - a)
                changed = True
    return names if changed else None


def animate(kb, utt: Utterance, doc=None, *, fps: float = 25.0, emotion: Optional[str] = None,
            tension: Optional[str] = None, articulation: Optional[str] = None, rate: Optional[float] = None,
            source: str = "") -> Result:
    default = emotion or "neutral"
    per_phone = lip_emotions(kb, utt, doc, default)
    st = run_lips(kb, utt, emotion=default, emotions=per_phone, tension=tension, articulation=articulation,
                  fps=fps, rate=rate)
    instances = instantiate(kb, doc, utt, fps) if doc is not None else []
    expr, used_expr = render(instances, len(st.frames), kb.face.overlap)
    values, used = compose(kb, st, expr, used_expr)
    return Result(utt, fps, values, used, instances, source, st)
