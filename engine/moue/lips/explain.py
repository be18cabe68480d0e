"""`moue explain`: for one frame (and parameter), the chain of passes and rules that produced the value.

It reads the Trace recorded by the normal run (same code path, recording on: lesson L13), so what it
says is what the run did.
"""

from __future__ import annotations

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.kb.model.names import PARAMS
from moue.lips.state import APEX, OFFSET, ONSET

SLOT_NAMES = {ONSET: "onset key point", APEX: "apex", OFFSET: "offset key point"}


def _seg_label(utt, st, s: int) -> str:
    p = utt.phones[s]
    where = f"{utt.source}:{p.line}" if p.line else utt.source
    return f"segment {s + 1} '{p.symbol}' [{p.start:.4f}, {p.end:.4f}] s ({where})"


def _target_origin(kb, st, s: int, side: int) -> str:
    """The table entries the segment's targets come from: one per recorded emotion weighing on it."""
    lang = st.lang
    ctx_seg = (st.left if side == 0 else st.right)[s]
    ctx = st.base[ctx_seg] if ctx_seg >= 0 else 0
    parts = []
    for emo, table in (st.tables or {"neutral": lang.table("neutral")}).items():
        weights = st.emotion_weights.get(emo)
        if weights is not None and not weights[s].any():
            continue
        if st.is_vowel[s]:
            key = table.vowel_keys.get((st.base[s], int(st.stressed[s]), ctx))
            section = "vowels"
        else:
            key = table.consonant_keys.get((st.base[s], ctx))
            section = "consonants"
        if key is None:
            parts.append(f"{table.path} (context '{lang.bases[ctx]}' taken from the other flank)")
        else:
            parts.append(f"'{key[0]}' in context '{key[1]}' @ {kb.origin(table.path, (section, key[0], key[1]))}")
    return "; ".join(parts)


def _keypoint_chain(kb, st, s: int, slot: int, pi: int) -> list[str]:
    lines = []
    tr = st.trace
    t = st.targets[s]
    col = {APEX: 0, ONSET: 1, OFFSET: 3}[slot]
    if st.is_pause[s]:
        lines.append("      targets: pause = rest position (0)")
    else:
        lines.append(f"      targets: left context {t[0, pi, col]:.4f}, right context {t[1, pi, col]:.4f} "
                     f"({ {0: 'apex', 1: 'middle', 3: 'offset-side'}[col]} values)")
        for side in (0, 1):
            lines.append(f"        {'left ' if side == 0 else 'right'}: {_target_origin(kb, st, s, side)}")
    for ev in tr.events:
        segs = ev["segs"]
        if ev["pass"] in ("targets", "interpolation"):
            continue
        idx = np.flatnonzero(segs == s)
        if not len(idx):
            continue
        j = int(idx[0])
        d = ev["detail"]
        if ev["pass"] == "emotion_blend":
            ws = ", ".join(f"{r} {w[s, pi]:.2f}" for r, w in d.items() if w[s, pi] != 0)
            lines.append(f"      emotion_blend: weights {ws} @ {ev['origin']}")
            for name, c, why in (st.emotion_sources[s] if st.emotion_sources else []):
                if c:                         # where each weight set comes from (paper §5 on §7)
                    lines.append(f"        {c:.2f} x {name}: {why}")
        elif ev["pass"] == "qualifiers":
            lines.append(f"      qualifiers: compression x{d['compression'][s]:.2f}, stretching "
                         f"x{d['stretching'][s]:.2f}, amplitude x{d['amplitude'][s]:.2f} @ {ev['origin']}")
        elif ev["pass"] == "consonant_coarticulation":
            slope, k = d["slope"][j, pi], d["k"][j, pi]
            how = "linear" if slope == 0 else f"logistic b={slope:g}, {'V1' if d['first'][j, pi] else 'V2'} dominant"
            lines.append(f"      consonant_coarticulation (eq. 1): t={d['t'][j, pi]:.3f}, k={k:.3f} ({how}) "
                         f"@ {ev['origin']}")
        elif ev["pass"] == "vowel_coarticulation":
            slope = d["slope"][j, pi]
            g = int(d["group"][j, pi])
            if slope == 0 or g < 0:
                how, where = "linear", ev["origin"]
            else:
                group = st.lang.lk.consonant_groups.groups[g]
                how = (f"logistic b={slope:g}: group {group.id} of the {'left' if d['first'][j, pi] else 'right'} "
                       "consonant")
                where = kb.origin(d["path"], ("groups", g))
            lines.append(f"      vowel_coarticulation: k={d['k'][j, slot, pi]:.3f} ({how}) @ {where}")
        elif ev["pass"] == "correlation":
            if ev["params"] == "faps" or PARAMS[pi] in ev["params"]:
                lines.append(f"      correlation: rule {ev['rule']} @ {ev['origin']}")
        elif ev["pass"] == "speech_rate":
            d = {k: (v[s] if isinstance(v, np.ndarray) else v) for k, v in d.items()}   # per segment (x-rate)
            comp = f", bilabial compression x{d['compression']:.3f}" if d.get("compression", 1.0) != 1.0 else ""
            lines.append(f"      speech_rate: {d['rate']:.2f} phones/s = {d['ratio']:.2f} x normal, factor "
                         f"{d['factor']:.3f}{comp} @ {ev['origin']}")
    steps, prev = [], None
    for name, snap in tr.snapshots:          # the passes that changed this key point's value
        value = float(snap[s, slot, pi])
        if prev is None and value == 0.0 and not st.is_pause[s]:
            continue                         # not computed yet by this pass (the other coarticulation pass)
        if value != prev:
            steps.append(f"{name} {value:.4f}")
        prev = value
    lines.append(f"      value after the passes that changed it: {' -> '.join(steps) or 'rest position 0'}")
    return lines


def explain(kb, utt, st, at: float, param: str | None) -> str:
    if param is not None and param not in PARAMS:
        raise MoueError(Problem("--param", NOWHERE, 0, "IN010", f"unknown lip parameter '{param}'"
                                + did_you_mean(param, PARAMS) + f"; available: {', '.join(PARAMS)}"))
    f = int(np.clip(round(at * st.fps), 0, len(st.frames) - 1))
    t = st.frames[f]
    seg = int(np.clip(np.searchsorted(st.end, t, side="right"), 0, st.n - 1))
    out = [f"frame {f} at {t:.4f} s (fps {st.fps:g}); inside {_seg_label(utt, st, seg)}"]
    params = [param] if param else list(PARAMS)
    fixed = next((ev["detail"]["closures_fixed"] for ev in st.trace.events if ev["pass"] == "interpolation"), [])
    for p in params:
        pi = PARAMS.index(p)
        out.append(f"{p} = {st.curves[f, pi]:.4f} mm")
        ok = st.kp_ok.ravel()
        times = st.kp_t[:, :, pi].ravel()
        order = np.flatnonzero(ok)
        k = np.searchsorted(times[order], t, side="right")
        around = [order[i] for i in (k - 1, k) if 0 <= i < len(order)]
        if seg in fixed and p in ("ULH", "LLH"):
            out.append("  interpolation: closure kept: this frame takes the bilabial's closed key point "
                       "(pipeline interpolation.params.closures)")
        step = next((i for i, p in enumerate(kb.pipeline.passes) if p.pass_ == "interpolation"), None)
        where = kb.origin("rules/pipeline.yaml", ("passes", step) if step is not None else ("passes",))
        out.append(f"  interpolation (hermite) between {len(around)} key point(s) @ {where}:")
        for flat in around:
            s, slot = divmod(int(flat), 3)
            out.append(f"    {SLOT_NAMES[slot]} of {_seg_label(utt, st, s)} at {times[flat]:.4f} s = "
                       f"{st.kp_v[s, slot, pi]:.4f}")
            out.extend(_keypoint_chain(kb, st, s, slot, pi))
    return "\n".join(out)
