"""`moue explain DOC.apml --at TIME --fap NAME`: how one FAP's value at one frame was composed from the
lip model and the facial expressions (computed by the same `animate` run, nothing recomputed apart)."""

from __future__ import annotations

import numpy as np

from moue import faps
from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.face.compose import priority_curve, speaking_curve
from moue.face.expressions import region_rank

FACE = "expressions/face.yaml"


def explain_fap(kb, res, at: float, ref: str) -> str:
    fap = faps.resolve(int(ref) if ref.isdigit() else ref)
    if fap is None:
        hint = did_you_mean(ref, faps.NAMES)
        if not hint:                # no close name: the names that share a part with it, or a few examples
            parts = [p for p in str(ref).lower().split("_") if len(p) > 2]
            near = [n for n in faps.NAMES if any(p in n for p in parts)][:6]
            hint = f"; FAPs are numbers 3-68 or MPEG-4 names such as {', '.join(near or faps.NAMES[2:8])}"
        raise MoueError(Problem("--fap", NOWHERE, 0, "IN010", f"unknown FAP '{ref}'" + hint))
    st = res.lips
    f = int(np.clip(round(at * res.fps), 0, res.table.n_frames - 1))
    value = float(res.table.row(fap.number)[f])
    unit = "AU" if fap.unit == "AU" else "FAPU"
    out = [f"frame {f} at {f / res.fps:.4f} s: FAP {fap.number} {fap.name} = {value:.1f} {unit} "
           f"(written {int(np.rint(value))})"]
    lips = float(st.fap_table.row(fap.number)[f])
    drivers = [f"{lf.param} x {lf.gain:g}" for lf in kb.face.lips for r in lf.faps if faps.resolve(r) is fap]
    where = next((kb.origin(FACE, ("lips", i)) for i, lf in enumerate(kb.face.lips)
                  if any(faps.resolve(r) is fap for r in lf.faps)), None)
    if drivers:
        gain = (f"; gain curve x{st.gain(st.gain_faps.index(fap.number))[f]:.3f} from the correlation rules"
                if fap.number in st.gain_faps else "")
        out.append(f"  lips: {lips:.1f} FAPU = {' + '.join(drivers)} (mm -> FAPU) @ {where}{gain}")
    else:
        out.append("  lips: this FAP is not driven by the lip model")
    active = []
    for inst in res.instances:
        if fap.number in inst.values:
            w = _weight_at(inst, f)
            if w > 0:
                active.append((inst, w, w * inst.values[fap.number]))
    if active:
        out.append(f"  expressions at this frame (overlap policy '{kb.face.overlap}' @ {kb.origin(FACE, ('overlap',))}):")
        for inst, w, v in active:
            lib = kb.origin('expressions/library.yaml', ('expressions', inst.meaning))
            if inst.rule is not None:          # a behaviour of the agent style
                why = f"behaviour {inst.tag}" + (f", at the tag of line {inst.line}" if inst.line else "")
                where = f"{res.behaviour.origin(inst.rule)}; expression @ {lib}"
            else:
                why, where = f"<{inst.tag}> line {inst.line}", lib
            out.append(f"    {inst.meaning} ({why}, intensity {inst.intensity:g}): envelope "
                       f"{w:.2f} x {inst.values[fap.number]:.1f} = {v:.1f} {unit}; frames {inst.start}..{inst.end} "
                       f"(onset {inst.onset}, apex {inst.apex}, offset {inst.offset}) @ {where}")
    else:
        out.append("  expressions at this frame: none on this FAP")
    acts = getattr(res, "behaviour", None)
    if acts is not None and acts.idle is not None and fap.number in acts.idle.used:
        v = float(acts.idle.row(fap.number)[f])
        out.append(f"  idle head motion (style {acts.style}): {v:+.1f} {unit}, added @ {acts.origin(('head', 'idle'))}")
    if acts is not None and acts.gaze_head is not None and fap.number in acts.gaze_head.used:
        v = float(acts.gaze_head.row(fap.number)[f])
        what = "the head's part of a wide look" if fap.number in (48, 49) else "the eyes' return as the head turns"
        out.append(f"  gaze.head, {what} (style {acts.style}): {v:+.1f} {unit}, added @ {acts.origin(('gaze', 'head'))}")
    region = next((name for name, reg in kb.face.regions.items()
                   if any(faps.resolve(r) is fap for r in reg.faps)), None)
    if region is not None and active:
        out.append(_region_line(kb, region, res.instances, f))
    policy = kb.face.mouth.get(fap.name, kb.face.default)
    loc = ("mouth", fap.name) if fap.name in kb.face.mouth else ("default",)
    rule = {"speech": "lips + (1 - s) x expression", "lips": "lips + (1 - w) x expression", "add": "lips + expression",
            "max": "the larger magnitude", "expression": "the expression alone"}[policy]
    if policy == "speech":
        s = float(speaking_curve(st, kb.face)[f])
        why = f"speaking s = {s:.2f} @ {kb.origin(FACE, ('speaking',))}"
    elif policy == "lips":
        why = f"speech priority w = {float(priority_curve(st, kb.face)[f]):.2f} @ {kb.origin(FACE, ('priority',))}"
    else:
        why = ""
    out.append(f"  composition: policy '{policy}' = {rule} @ {kb.origin(FACE, loc)}" + (f"; {why}" if why else ""))
    tension = kb.face.speaking.tension if kb.face.speaking is not None else None
    named = next((k for k in (tension.faps if tension is not None else {}) if faps.resolve(k) is fap), None)
    if named is not None:
        s = float(speaking_curve(st, kb.face)[f])
        out.append(f"  base tension while speaking: {tension.faps[named]:+g} x s {s:.2f} = "
                   f"{tension.faps[named] * s:+.1f} {unit} @ {kb.origin(FACE, ('speaking', 'tension', 'faps', named))}")
    if kb.face.contours is not None and any(faps.resolve(p.outer) is fap for p in kb.face.contours.pairs):
        out.append(f"  then the contour rule: the outer point kept outside the inner one @ "
                   f"{kb.origin(FACE, ('contours',))}")
    return "\n".join(out)


def _weight_at(inst, f: int) -> float:
    """An expression's envelope at frame f (0 outside it)."""
    env = inst.envelope()
    i = f - inst.start
    return float(env[i]) if 0 <= i < len(env) else 0.0


def _region_line(kb, region: str, instances, f: int) -> str:
    """Which function decided a region's FAP at frame f: the ranks present, each with what the stronger
    ones left free (render_face's rule)."""
    reg = kb.face.regions[region]
    nums = {faps.resolve(r).number for r in reg.faps}
    ranks: dict[int, list] = {}
    for inst in instances:
        if nums & set(inst.values):
            w = _weight_at(inst, f)
            if w > 0:
                ranks.setdefault(region_rank(reg, inst), []).append((inst, w))
    stronger, parts = 0.0, []
    for rank in sorted(ranks):
        group = ranks[rank]
        env = max(w for _, w in group)
        shown = max(0.0, env - stronger) / env
        parts.append(f"{group[0][0].role} x {shown:.2f} ({', '.join(i.meaning for i, _ in group)}, envelope "
                     f"{env:.2f})")
        stronger = max(stronger, env)
    return (f"  region '{region}' @ {kb.origin(FACE, ('regions', region, 'order'))}: ranked by function, each "
            f"shown by as much as its envelope exceeds the stronger ones': {'; '.join(parts)}")
