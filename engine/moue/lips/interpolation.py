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
    """Knot tangents: 0 for `zero`; Fritsch-Carlson (PCHIP's weighted harmonic mean, 0 at a local
    extremum) for `monotone`; 0 at both ends."""
    d = np.zeros_like(y)
    if kind != "zero" and len(x) > 2:
        h = np.diff(x)
        delta = np.diff(y) / h
        h0, h1, d0, d1 = h[:-1], h[1:], delta[:-1], delta[1:]
        w1, w2 = 2 * h1 + h0, h1 + 2 * h0
        with np.errstate(divide="ignore", invalid="ignore"):
            hm = (w1 + w2) / (w1 / d0 + w2 / d1)
        d[1:-1] = np.where(d0 * d1 > 0, hm, 0.0)
    return d


def hermite(x: np.ndarray, y: np.ndarray, tf: np.ndarray, kind: str, out: np.ndarray) -> np.ndarray:
    """One channel's cubic Hermite curve through (x, y), sampled at the times tf, into ``out``.

    Per interval the cubic is written in powers of u = t - x_k (coefficients from the end values and
    tangents), so sampling costs one search, four gathers and a Horner evaluation."""
    if len(x) < 2:
        out[:] = y[0] if len(y) else 0.0
        return out
    d = tangents(x, y, kind)
    h = np.diff(x)
    delta = np.diff(y) / h
    c2 = (3 * delta - 2 * d[:-1] - d[1:]) / h
    c3 = (d[:-1] + d[1:] - 2 * delta) / (h * h)
    i = np.searchsorted(x, tf, side="right") - 1
    np.clip(i, 0, len(x) - 2, out=i)
    u = tf - x[i]
    np.clip(u, 0.0, h[i], out=u)
    np.multiply(c3[i], u, out=out)
    out += c2[i]
    out *= u
    out += d[:-1][i]
    out *= u
    out += y[:-1][i]
    out[tf >= x[-1]] = y[-1]           # past the last knot: exactly its value (the rest position)
    return out


def hermite_channels(channels: list[tuple[np.ndarray, np.ndarray]], tf: np.ndarray, kind: str) -> np.ndarray:
    """(channels, frames): each channel's (times, values) interpolated at tf (contiguous rows)."""
    out = np.empty((len(channels), len(tf)))
    for c, (x, y) in enumerate(channels):
        hermite(x, y, tf, kind, out[c])
    return out


def hermite_v1(st: LipState, params: dict) -> LipState:
    kind = params.get("tangents", "monotone")
    tf = frame_times(st.duration, st.fps)
    ok = st.kp_ok.ravel()
    times = st.kp_t.reshape(-1, len(PARAMS))[ok].T            # (NP, K): one row per parameter
    values = st.kp_v.reshape(-1, len(PARAMS))[ok].T
    channels = [_points(times[p], values[p], st.duration) for p in range(len(PARAMS))]
    G = st.kp_g.shape[2]
    unique: dict[bytes, int] = {}          # FAPs that always get the same gain share one curve
    column_of = []
    if G:
        flat = st.kp_g.reshape(-1, G)[ok].T                      # (G, K)
        for g in range(G):
            key = flat[g].tobytes()
            if key not in unique:
                unique[key] = len(channels)
                channels.append(_points(times[ULH], flat[g] - 1.0, st.duration))
            column_of.append(unique[key])
    rows = hermite_channels(channels, tf, kind)                 # (channels, frames)
    st.frames = tf
    st.curves = rows[:len(PARAMS)].T                            # (frames, NP) view of contiguous rows
    st.gains = (1.0 + rows[column_of]).T if G else np.ones((len(tf), 0))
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
