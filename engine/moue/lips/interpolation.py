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


def tangents(x: np.ndarray, y: np.ndarray, kind: str) -> np.ndarray:
    d = np.zeros_like(y)
    if kind == "zero" or len(x) < 3:
        return d
    h = np.diff(x)[:, None] if y.ndim == 2 else np.diff(x)
    delta = np.diff(y, axis=0) / h
    h0, h1 = h[:-1], h[1:]
    d0, d1 = delta[:-1], delta[1:]
    w1, w2 = 2 * h1 + h0, h1 + 2 * h0
    with np.errstate(divide="ignore", invalid="ignore"):
        hm = (w1 + w2) / (w1 / d0 + w2 / d1)
    d[1:-1] = np.where(d0 * d1 > 0, hm, 0.0)
    return d


def hermite(x: np.ndarray, y: np.ndarray, d: np.ndarray, tf: np.ndarray) -> np.ndarray:
    i = np.clip(np.searchsorted(x, tf, side="right") - 1, 0, len(x) - 2)
    h = x[i + 1] - x[i]
    s = np.clip((tf - x[i]) / h, 0.0, 1.0)
    if y.ndim == 2:
        s, h = s[:, None], h[:, None]
    s2, s3 = s * s, s * s * s
    return ((2 * s3 - 3 * s2 + 1) * y[i] + (s3 - 2 * s2 + s) * h * d[i]
            + (-2 * s3 + 3 * s2) * y[i + 1] + (s3 - s2) * h * d[i + 1])


def hermite_v1(st: LipState, params: dict) -> LipState:
    kind = params.get("tangents", "monotone")
    tf = frame_times(st.duration, st.fps)
    ok = st.kp_ok.ravel()
    curves = np.empty((len(tf), len(PARAMS)))
    for p in range(len(PARAMS)):
        x, y = _points(st.kp_t[:, :, p].ravel()[ok], st.kp_v[:, :, p].ravel()[ok], st.duration)
        curves[:, p] = hermite(x, y, tangents(x, y, kind), tf)
    G = st.kp_g.shape[2]
    gains = np.ones((len(tf), G))
    if G:
        # FAPs that always get the same gain share one curve (e.g. 51, 55, 56): interpolate each once
        flat = st.kp_g.reshape(-1, G)[ok]
        times = st.kp_t[:, :, ULH].ravel()[ok]
        done: dict[bytes, int] = {}
        for g in range(G):
            col = np.ascontiguousarray(flat[:, g])
            key = col.tobytes()
            if key in done:
                gains[:, g] = gains[:, done[key]]
                continue
            x, y = _points(times, col - 1.0, st.duration)
            gains[:, g] = 1.0 + hermite(x, y, tangents(x, y, kind), tf)
            done[key] = g
    st.frames, st.curves, st.gains = tf, curves, gains
    fixed = keep_closures(st, params.get("closures", []))
    if st.trace is not None:
        st.trace.event("interpolation", f"hermite ({kind})", "rules/pipeline.yaml", np.arange(st.n), "all",
                       {"closures_fixed": fixed})
    return st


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
    fps, nf = st.fps, len(st.frames)
    lo = np.ceil(st.start[segs] * fps - 1e-9).astype(int)
    hi = np.minimum(np.ceil(st.end[segs] * fps - 1e-9).astype(int), nf)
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
