"""`moue animate`: APML (or text, or timed phonemes) -> FAP timeline. The main job, end to end.

front end (APML parse, speech timing, <pause>) -> face (expression instances) -> lips (the declared
passes, with the emotion of the enclosing affect) -> compose -> writers.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from moue.errors import NOWHERE
from moue.face.compose import compose, compose_written
from moue.face.expressions import Instance, instantiate, render_face, tag_spans
from moue.faptable import FapTable
from moue.lips.run import run_lips
from moue.utterance import Utterance


@dataclass
class Result:
    utt: Utterance
    fps: float
    table: FapTable              # or, with outputs_only, a WrittenTable (the values as written)
    instances: list[Instance] = field(default_factory=list)
    source: str = ""
    lips: object = None
    wav: Optional[bytes] = None
    behaviour: object = None          # moue.face.behaviour.Behaviour: the style's blinks, gaze, head

    @property
    def used(self) -> list[int]:
        return self.table.used

    @property
    def values(self) -> np.ndarray:
        """(frames, 68) float FAPU (for inspection; the writers read the table's rows)."""
        return self.table.dense()


def lip_controls(kb, utt: Utterance, doc, spans=None):
    """Per phone, the tension= and articulation= qualifiers of the innermost enclosing tag that sets
    them (paper §7.1); each is None when no tag sets it. (The emotion is moue.lips.emotion_course.)"""
    if doc is None:
        return None, None
    spans = spans if spans is not None else tag_spans(kb, doc, utt)
    n = utt.n
    tensions, articulations = [None] * n, [None] * n
    set_t = set_a = False
    starts = utt.starts
    lo = starts.searchsorted(np.array([s.t0 for s in spans]) - 1e-9, side="left").tolist()
    hi = starts.searchsorted(np.array([s.t1 for s in spans]) - 1e-9, side="left").tolist()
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
    return (tensions if set_t else None, articulations if set_a else None)


def emotion_instance(kb, name: str, intensity: float, utt: Utterance, fps: float) -> Instance:
    """`--emotion NAME`: the emotion's expression over the whole utterance (face), with the library's
    onset and offset. A named blend (mild-joy) is its emotion's expression at the blend's intensity."""
    from moue.errors import MoueError, Problem, did_you_mean
    from moue.face.expressions import fap_values, timing
    lib = kb.library
    emotion, x = name, intensity
    for emo, anchors in kb.emotions.intensity_blends.items():
        for a in anchors:
            if a.emotion == name:
                emotion, x = emo, a.at * intensity
    meaning = next((m for m, ex in lib.expressions.items() if ex.emotion == emotion and m == emotion),
                   next((m for m, ex in lib.expressions.items() if ex.emotion == emotion), None))
    if meaning is None:
        raise MoueError(Problem("--emotion", NOWHERE, 0, "IN010", f"the expression library has no expression of "
                                f"'{emotion}' for the face" + did_you_mean(emotion, lib.expressions)
                                + "; --lip-emotion gives the lips alone"), exit_code=2)
    ex = lib.expressions[meaning]
    start, on, apex, off = timing(utt.duration, 0.0, ex, lib, {}, fps)
    return Instance(meaning, "--emotion", 0, start, on, apex, off, x, fap_values(kb, ex, x), emotion, -1)


def animate(kb, utt: Utterance, doc=None, *, fps: float = 25.0, emotion: Optional[str] = None,
            tension: Optional[str] = None, articulation: Optional[str] = None, rate: Optional[float] = None,
            source: str = "", trace: bool = False, intensity: Optional[float] = None,
            face: bool = False, style: Optional[str] = None, seed: int = 0, outputs_only: bool = False) -> Result:
    """``emotion``: the lips' emotion over the whole utterance, at ``intensity`` (default 1); with
    ``face``, its expression on the face too (the CLI's --emotion; --lip-emotion leaves the face).
    ``style``: the agent style's blinks, gaze and head (a name of expressions/styles/, a .yaml file, or
    "none"; default: "default"), drawn with ``seed``. The Result keeps the composed FAPs as floats
    (``table``, a FapTable) and its lip state the curves and lip FAPs (``lips.curves``,
    ``lips.fap_table``: for inspection, plots and the player). ``outputs_only``: for a caller that only
    writes outputs (`moue animate`, batch items), which all read the values as written: the table is
    a WrittenTable (the integers, composed in blocks of frames), the curves go once the lip FAPs are
    made and the lip FAPs once they are composed (an hour's float table is 25 MB, its curves 7, its
    lip FAPs 8)."""
    from moue.lips.emotion_course import course
    default = emotion or "neutral"
    spans = tag_spans(kb, doc, utt) if doc is not None else None
    tensions, articulations = lip_controls(kb, utt, doc, spans)
    instances = instantiate(kb, doc, utt, fps, spans) if doc is not None else []
    # the lips carry each affect as the face does: the same instances (paper §5 on §7)
    mix = course(kb, utt, instances, default, intensity, fps, explain=trace, path=doc.path if doc else "")
    from moue.apml.timing import segment_rates
    rates = segment_rates(utt, doc) if doc is not None and rate is None else None
    st = run_lips(kb, utt, course=mix, tension=tension, articulation=articulation,
                  fps=fps, rate=rate, tensions=tensions, articulations=articulations, trace=trace,
                  lean=not trace, rates=rates)
    if not trace:                       # the gain curves are in the lip FAPs (explain traces them)
        st.gain_curves = None
        if outputs_only:                # and so are the curves: only the lip FAPs are composed
            st.curves = None
    if face and emotion is not None and emotion != "neutral":
        instances.insert(0, emotion_instance(kb, emotion, intensity if intensity is not None else 1.0, utt, fps))
    from moue.face.behaviour import behave
    n = len(st.frames)
    acts = behave(kb, style, seed, utt, spans or [], instances, fps, n)
    if acts is not None:
        instances = instances + acts.instances
    expr = render_face(kb.face, instances, n)
    extras = acts.extras() if acts is not None else None
    if outputs_only and not trace:      # the lip FAPs go once composed; each block checked, then rounded
        lips, st.fap_table = [st.fap_table], None
        table = compose_written(kb, st, expr, extras, lips, lambda block, a: check_range(block, fps, source, a))
    else:
        table = compose(kb, st, expr, extras=extras)
        check_range(table, fps, source)
    del expr
    return Result(utt, fps, table, instances, source, st, behaviour=acts)


def check_range(table: FapTable, fps: float, source: str, first: int = 0) -> None:
    """Every FAP value must be finite and within its limit (faps.limit_of: +-FAP_LIMIT FAPU, +-ANGLE_LIMIT
    AU for the rotations): a larger one is a wrong animation (a gain or an intensity far too high),
    never written silently. ``first``: the frame number of the table's first frame (a block of frames:
    checked in order, the first block with a bad value names the first bad frame)."""
    from moue import faps
    from moue.errors import MoueError, Problem
    rows = table.rows
    if rows.size == 0:
        return
    limits = np.array([faps.limit_of(n) for n in table.used], float)
    hi, lo = rows.max(axis=1), rows.min(axis=1)
    if (hi <= limits).all() and (lo >= -limits).all():
        return                                         # (NaN fails both comparisons)
    bad = ~np.isfinite(rows) | (np.abs(rows) > limits[:, None])
    f = int(np.flatnonzero(bad.any(axis=0))[0])                    # the first frame, then the first FAP
    c = int(np.flatnonzero(bad[:, f])[0])
    value = rows[c, f]
    f += first
    fap = faps.BY_NUMBER[table.used[c]]
    unit = "AU" if fap.unit == "AU" else "FAPU"
    if not np.isfinite(value):           # no input makes this: a KB value (a style, a rule) that divides by 0
        raise MoueError(Problem(source or "moue animate", NOWHERE, 0, "IN011", f"FAP {fap.number} {fap.name} is not a "
                                f"number at frame {f} ({f / fps:.2f} s): a KB value made it undefined; `moue "
                                f"explain ... --at {f / fps:.2f} --fap {fap.name}` names the rule or style line"))
    raise MoueError(Problem(source or "moue animate", NOWHERE, 0, "IN011", f"FAP {fap.number} {fap.name} reaches "
                            f"{value:.0f} {unit} at frame {f} ({f / fps:.2f} s), beyond the "
                            f"+-{faps.limit_of(fap.number)} {unit} of a face: check the intensity attributes and "
                            "the gains of expressions/face.yaml"))
