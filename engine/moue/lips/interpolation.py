"""Pass `interpolation` (paper §8): Hermite interpolation through the key points, sampled at the fps.

Tangents `monotone` (Fritsch-Carlson, as PCHIP: no overshoot, so every value stays between its
neighbouring key points) or `zero` (Greta's TCB spline with tension 1, phonetics.md §2.3). The curves
start and end at the rest position (paper §9: "the generated curves always start at the neutral
position"). Frames: n = ceil(duration * fps) + 1, frame i at i / fps.

Sampling must never lose a constraint (formats.md §11): for every segment of a `closures` class that
contains at least one frame, if no frame shows closed lips (ULH + LLH <= 0), the frame nearest the
segment's key point takes the key point's closed values. This is exact in the curve (the key point
is closed), so it only undoes the sampling error.
"""

from __future__ import annotations

import math

import numpy as np

from moue.kb.model_base import PARAMS
from moue.lips.state import APEX, LipState

ULH, LLH = PARAMS.index("ULH"), PARAMS.index("LLH")


def frame_times(duration: float, fps: float) -> np.ndarray:
    n = int(math.ceil(duration * fps - 1e-9)) + 1
    return np.arange(n) / fps


def _points(t: np.ndarray, v: np.ndarray, duration: float):
    """Key points with rest points at both ends, strictly increasing in time."""
    x = np.concatenate([[0.0], t, [duration]])
    y = np.concatenate([np.zeros((1,) + v.shape[1:]), v, np.zeros((1,) + v.shape[1:])])
    keep = np.ones(len(x), bool)
    keep[1:] = np.diff(x) > 1e-9
    keep[-1] = x[-1] - x[keep][:-1][-1] > 1e-9 if keep.sum() > 1 else True
    return x[keep], y[keep]


def hermite_channels(channels: list[tuple[np.ndarray, np.ndarray]], tf: np.ndarray, kind: str) -> np.ndarray:
    """(frames, channels): each channel's (times, values) interpolated at tf, all channels in one pass.

    The channels are laid end to end on one time axis (channel c shifted by c x span), so one
    searchsorted and one set of array operations serve them all; tangents are zero at each channel's
    ends, and never mix two channels."""
    span = float(max(x[-1] for x, _ in channels) - min(x[0] for x, _ in channels) + tf[-1] + 1.0)
    X = np.concatenate([x + c * span for c, (x, _) in enumerate(channels)])
    Y = np.concatenate([y for _, y in channels])
    D = np.zeros_like(Y)
    if kind != "zero":
        h = np.diff(X)
        delta = np.diff(Y) / h
        h0, h1, d0, d1 = h[:-1], h[1:], delta[:-1], delta[1:]
        w1, w2 = 2 * h1 + h0, h1 + 2 * h0
        with np.errstate(divide="ignore", invalid="ignore"):
            hm = (w1 + w2) / (w1 / d0 + w2 / d1)
        D[1:-1] = np.where(d0 * d1 > 0, hm, 0.0)
        ends = np.cumsum([len(x) for x, _ in channels])
        D[ends - 1] = 0.0
        D[np.concatenate([[0], ends[:-1]])] = 0.0
    lens = np.array([len(x) for x, _ in channels])
    first = np.concatenate([[0], np.cumsum(lens)[:-1]])
    C, F = len(channels), len(tf)
    TF = (tf[None, :] + (np.arange(C) * span)[:, None]).ravel()
    lo = np.repeat(first, F)
    hi = np.repeat(first + lens - 2, F)
    i = np.clip(np.searchsorted(X, TF, side="right") - 1, lo, hi)
    hx = X[i + 1] - X[i]
    s = np.clip((TF - X[i]) / hx, 0.0, 1.0)
    s2, s3 = s * s, s * s * s
    out = ((2 * s3 - 3 * s2 + 1) * Y[i] + (s3 - 2 * s2 + s) * hx * D[i]
           + (-2 * s3 + 3 * s2) * Y[i + 1] + (s3 - s2) * hx * D[i + 1])
    return out.reshape(C, F).T


def hermite_v1(st: LipState, params: dict) -> LipState:
    kind = params.get("tangents", "monotone")
    tf = frame_times(st.duration, st.fps)
    ok = st.kp_ok.ravel()
    channels = [_points(st.kp_t[:, :, p].ravel()[ok], st.kp_v[:, :, p].ravel()[ok], st.duration)
                for p in range(len(PARAMS))]
    G = st.kp_g.shape[2]
    unique: dict[bytes, int] = {}          # FAPs that always get the same gain share one curve
    column_of = []
    if G:
        flat = st.kp_g.reshape(-1, G)[ok]
        times = st.kp_t[:, :, ULH].ravel()[ok]
        for g in range(G):
            col = np.ascontiguousarray(flat[:, g])
            key = col.tobytes()
            if key not in unique:
                unique[key] = len(channels)
                channels.append(_points(times, col - 1.0, st.duration))
            column_of.append(unique[key])
    if len(channels) * len(tf) <= 200_000:     # short utterances: all channels in one pass
        out = hermite_channels(channels, tf, kind)
    else:                                        # long ones: one channel at a time (less memory)
        out = np.column_stack([hermite_channels([ch], tf, kind)[:, 0] for ch in channels])
    curves = np.ascontiguousarray(out[:, :len(PARAMS)])
    gains = 1.0 + out[:, column_of] if G else np.ones((len(tf), 0))
    st.frames, st.curves, st.gains = tf, curves, gains
    fixed = keep_closures(st, params.get("closures", []))
    if st.trace is not None:
        st.trace.event("interpolation", f"hermite ({kind})", "rules/pipeline.yaml", np.arange(st.n), "all",
                       {"closures_fixed": fixed})
    return st


def frames_within(frames: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each segment, the frame index range [lo, hi) of the frames with start <= t < end."""
    return (np.searchsorted(frames, starts - 1e-9, side="left"),
            np.searchsorted(frames, ends - 1e-9, side="left"))


def keep_closures(st: LipState, classes: list[str]) -> np.ndarray:
    """Enforce closed lips on at least one frame of every closure segment that holds a frame."""
    if not classes:
        return np.zeros(0, int)
    mask = np.zeros(st.n, bool)
    for c in classes:
        mask |= st.lang.classes[c][st.base]
    segs = np.flatnonzero(mask)
    if not len(segs):
        return segs
    fps = st.fps
    lo, hi = frames_within(st.frames, st.start[segs], st.end[segs])
    has = hi > lo
    segs, lo, hi = segs[has], lo[has], hi[has]
    if not len(segs):
        return segs
    opening = np.append(st.curves[:, ULH] + st.curves[:, LLH], np.inf)
    idx = np.empty(2 * len(segs), int)
    idx[0::2], idx[1::2] = lo, hi
    mins = np.minimum.reduceat(opening, idx)[0::2]
    bad = mins > 0
    for s, a, b in zip(segs[bad], lo[bad], hi[bad]):
        f = int(np.clip(round(st.kp_t[s, APEX, ULH] * fps), a, b - 1))
        st.curves[f, ULH] = min(st.kp_v[s, APEX, ULH], 0.0)
        st.curves[f, LLH] = min(st.kp_v[s, APEX, LLH], 0.0)
    return segs[bad]
