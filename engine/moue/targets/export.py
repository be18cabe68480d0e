"""An animation (or a .fap stream) -> an avatar format: the controls by the KB's mappings, then the writer."""

from __future__ import annotations

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.targets import compute as C
# the format names and file endings live in moue.targets.formats (`moue animate -o x.fap` does not
# import the avatar writers); re-exported here
from moue.targets.formats import (ALL_FORMATS, BY_EXTENSION, CONVERT_EXTENSION, EXTENSION,  # noqa: F401
                                  TIMELINE, pick_format)
from moue.targets.writers import FORMATS, RHUBARB, Avatar, moho


def dense_ints(table) -> np.ndarray:
    """(F, 68) of the values as a .fap file holds them (integers): a transposed view of FAP-major rows,
    which Sources reads without a copy."""
    out = np.zeros((68, table.n_frames))
    if table.used:
        out[np.array(table.used) - 1] = table.written_rows()
    return out.T


def avatar(kb, values: np.ndarray, fps: float, utt=None, sound: str = "", table=None) -> Avatar:
    """The controls of FAP frames (integers, as written: ``values`` (F, 68), or a FapTable ``table``),
    with the phonemes of ``utt`` when known."""
    src = C.Sources(kb, values, table)
    weights = C.arkit_weights(kb, src)
    n = src.n_frames
    duration = max((n - 1) / fps, utt.duration if utt is not None else 0.0) if n else 0.0
    if utt is not None and utt.phones:
        cues = C.phone_cues(kb, utt, src, fps)
    else:
        cues = C.shape_cues(kb, weights, fps)
    cues = C.contiguous(C.hold(cues, kb.cues.min_hold, set(kb.cues.protected)), duration, kb.cues)
    words = []
    if utt is not None:
        for w in utt.words:
            words.append((w.text, utt.phones[w.first_phone].start, utt.phones[w.last_phone].end, w.char_start,
                          w.char_end))
    return Avatar(fps, weights, C.rotations(src), cues, C.viseme_weights(cues, n, fps), kb.cues, duration,
                  utt.text if utt is not None else "", words, sound)


def render(a: Avatar, fmt: str, out, dat_fps: float = 24.0) -> str:
    suffix = "" if out is None or str(out) == "-" else out.suffix.lower()
    if fmt == "rhubarb":
        return RHUBARB.get(suffix, RHUBARB[".json"])(a)
    if fmt == "moho":
        return moho(a, dat_fps)
    return FORMATS[fmt][1](a)


def avatar_from_weights(kb, weights: np.ndarray, rotations: np.ndarray, fps: float) -> Avatar:
    """The FAP-free path: cues from ARKit weights alone (a Live Link Face recording, or moue's CSV)."""
    n = len(weights)
    duration = (n - 1) / fps if n > 1 else 1 / fps
    cues = C.contiguous(C.hold(C.shape_cues(kb, weights, fps), kb.cues.min_hold, set(kb.cues.protected)),
                        duration, kb.cues)
    return Avatar(fps, weights, rotations, cues, C.viseme_weights(cues, n, fps), kb.cues, duration)


def explain_control(kb, table, fps: float, at: float, name: str, utt=None) -> str:
    """`moue explain DOC --at T --control NAME`: a control's value at a frame, term by term, with the
    mapping entries (file:line) that produced it; and the frame's mouth cue and the rule that chose it."""
    from moue.targets.names import ARKIT
    ark = "expressions/targets/arkit.yaml"
    if name not in ARKIT:
        raise MoueError(Problem("--control", NOWHERE, 0, "IN010", f"unknown ARKit blendshape '{name}'"
                                + did_you_mean(name, ARKIT)), exit_code=2)
    values = dense_ints(table)
    src = C.Sources(kb, values)
    weights, parts = C.arkit_weights(kb, src, explain=name)
    f = int(np.clip(round(at * fps), 0, len(values) - 1))
    k = ARKIT.index(name)
    out = [f"frame {f} at {f / fps:.4f} s: {name} = {weights[f, k]:.4f} (clamped to 0..1)"]
    terms = kb.arkit.controls.get(name, [])
    if not terms:
        out.append(f"  no terms: {name} stays 0 ({ark})")
    for i, (t, x) in enumerate(parts):
        gate = ""
        if t.gate is not None:
            g = float(src(t.gate.source)[f])
            gate = f", gate {t.gate.source} = {g:.3f} ({'open' if x[f] != 0 or t.gain == 0 else 'closed'})"
        out.append(f"  {t.id}: {t.gain:g} x ({t.source} {float(src(t.source)[f]):.3f} - {t.offset:g}) = {x[f]:.4f}"
                   f"{gate} @ {kb.origin(ark, ('controls', name, i))}")
    a = avatar(kb, values, fps, utt)
    cue = a.cues.at(f / fps)
    out.append(f"  mouth cue: {cue.viseme} / Rhubarb {cue.shape} ({cue.start:.3f}-{cue.end:.3f} s) by {cue.rule} "
               "@ expressions/targets/cues.yaml")
    return "\n".join(out)
