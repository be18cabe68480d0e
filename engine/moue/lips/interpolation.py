"""Pass `interpolation` (paper §8): Hermite interpolation through the key points, sampled at the fps.

Tangents `monotone` (Fritsch-Carlson, as PCHIP: no overshoot, so every value stays between its
neighbouring key points) or `zero` (Greta's TCB spline with tension 1, docs/sources.md#greta-keypoints). The curves
start and end at the rest position (paper §9: "the generated curves always start at the neutral
position"). Frames: n = ceil(duration * fps) + 1, frame i at i / fps.

Sampling must never lose a constraint (docs/sources.md#sampling-constraints): for every segment of a `closures` class that
contains at least one frame, if no frame shows closed lips (ULH + LLH <= 0), the frame nearest the
segment's key point takes the key point's closed values. This is exact in the curve (the key point
is closed), so it only undoes the sampling error.
"""

from __future__ import annotations

import math

import numpy as np

from moue.kb.model.names import PARAMS
from moue.lips.state import APEX, LipState

ULH, LLH = PARAMS.index("ULH"), PARAMS.index("LLH")
SHORT = 200_000         # curves x frames up to this: every curve in one pass (_end_to_end)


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


def _with_rest(x: np.ndarray, y: np.ndarray, duration: float):
    """_points of every row of (rows, knots + 2) arrays whose inner columns hold the key points: the
    rest points go in the first and last columns (in place), and the arrays are returned when no row
    has times to merge (the usual case, in one operation), else a list of (x, y)."""
    x[:, 0], x[:, -1] = 0.0, duration
    y[:, 0] = y[:, -1] = 0.0
    if len(x) and ((x[:, 1:] - x[:, :-1]) > 1e-9).all():
        return x, y
    return [_points(x[p, 1:-1], y[p, 1:-1], duration) for p in range(len(x))]


def _secants(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Interval widths and slopes of the polyline through the knots."""
    h = x[1:] - x[:-1]
    return h, (y[1:] - y[:-1]) / h


def tangents(x: np.ndarray, y: np.ndarray, kind: str, secants=None, weights=None) -> np.ndarray:
    """Knot tangents: 0 for `zero`; Fritsch-Carlson (PCHIP's weighted harmonic mean, 0 at a local
    extremum) for `monotone`; 0 at both ends. ``secants``: `_secants(x, y)` when already made;
    ``weights``: `_weights(h)` of these knots, when already made."""
    d = np.zeros(y.shape)
    if kind != "zero" and len(x) > 2:
        h, delta = secants if secants is not None else _secants(x, y)
        w1, w2, wsum = weights if weights is not None else _weights(h)
        d0, d1 = delta[:-1], delta[1:]
        with np.errstate(divide="ignore", invalid="ignore"):
            hm = wsum / (w1 / d0 + w2 / d1)
        d[1:-1] = np.where(d0 * d1 > 0, hm, 0.0)
    return d


def _weights(h: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fritsch-Carlson's weights of the two secants at each inner knot, and their sum."""
    h0, h1 = h[:-1], h[1:]
    w1, w2 = 2 * h1 + h0, h1 + 2 * h0
    return w1, w2, w1 + w2


def _offsets(x: np.ndarray, h: np.ndarray, t: np.ndarray, i: np.ndarray) -> np.ndarray:
    """Each time's offset into its interval i, clipped to the interval."""
    u = t - x[i]
    np.maximum(u, 0.0, out=u)
    np.minimum(u, h[i], out=u)
    return u


def _sample(x: np.ndarray, y: np.ndarray, d: np.ndarray, t: np.ndarray, i: np.ndarray, secants=None,
            hh: np.ndarray | None = None, u: np.ndarray | None = None) -> np.ndarray:
    """The cubic of interval i (knots x, values y, tangents d) at times t, in powers of u = t - x_i
    (coefficients from the end values and tangents, per interval; then one Horner evaluation).
    ``hh`` (the widths squared) and ``u`` (`_offsets`): when already made for these knots and times."""
    h, delta = secants if secants is not None else _secants(x, y)
    c2 = (3 * delta - 2 * d[:-1] - d[1:]) / h
    c3 = (d[:-1] + d[1:] - 2 * delta) / (hh if hh is not None else h * h)
    if u is None:
        u = _offsets(x, h, t, i)
    out = c3[i] * u
    out += c2[i]
    out *= u
    out += d[i]
    out *= u
    out += y[i]
    return out


def hermite(x: np.ndarray, y: np.ndarray, tf: np.ndarray, kind: str, i: np.ndarray | None = None) -> np.ndarray:
    """One channel's cubic Hermite curve through (x, y), sampled at the ascending times tf (``i``: the
    interval of each frame, when already known for these knot times)."""
    if len(x) < 2:
        return np.full(len(tf), y[0] if len(y) else 0.0)
    if i is None:
        i = interval_of(x, tf)
    secants = _secants(x, y)
    out = _sample(x, y, tangents(x, y, kind, secants), tf, i, secants)
    out[tf.searchsorted(x[-1]):] = y[-1]    # from the last knot on (tf ascending): exactly its value
    return out


def interval_of(x: np.ndarray, tf: np.ndarray, fps: float | None = None) -> np.ndarray:
    """The knot interval of each frame time. With ``fps`` (tf = frame_times: i / fps), without a
    binary search: each knot's first frame is ceil(x * fps), corrected by one against tf itself so
    the comparisons are exactly searchsorted's, then counted (tested equal to searchsorted)."""
    if fps is None:
        i = x.searchsorted(tf, side="right") - 1
    else:
        F = len(tf)
        j = np.ceil(x * fps).astype(np.int64)              # first frame at or after each knot
        np.clip(j, 0, F, out=j)
        j -= (j > 0) & (tf[np.maximum(j - 1, 0)] >= x)
        j += (j < F) & (tf[np.minimum(j, F - 1)] < x)
        i = np.cumsum(np.bincount(j, minlength=F + 1)[:F]) - 1   # knots at or before each frame, - 1
    np.maximum(i, 0, out=i)
    np.minimum(i, len(x) - 2, out=i)
    return i


def hermite_channels(channels, tf: np.ndarray, kind: str, fps: float | None = None,
                     shares: list | None = None, count: int | None = None) -> np.ndarray:
    """(channels, frames): each channel's (times, values) interpolated at tf, channel by channel
    (contiguous rows). ``shares[c]``: an earlier channel on the same knot times, whose knot work is
    reused (the interval of each frame, the widths and their weights, the frame's offset into its
    interval): the arithmetic of `hermite`, bit for bit (tested), with what depends on the times alone
    done once per set of times. Short utterances with equal-length channels use `_end_to_end` instead.
    ``channels``: a list, or an iterable of ``count`` channels (made one at a time by the caller)."""
    out = np.empty((len(channels) if count is None else count, len(tf)))
    found: dict[int, _Knots] = {}
    shared = set(shares or ()) - {None}          # the channels whose knot work a later one reuses: kept
    for c, (x, y) in enumerate(channels):
        if len(x) < 2:
            out[c] = hermite(x, y, tf, kind)
            continue
        s = shares[c] if shares else None
        knots = found.get(s) if s is not None else None
        if knots is None:
            knots = _Knots(x, tf, fps)
        if c in shared:
            found[c] = knots                     # (the others' go with the loop: an hour's are 4 MB each)
        out[c] = knots.curve(y, kind)
    return out


class _Knots:
    """What sampling a Hermite curve needs of its knot times alone, made once for the channels on
    them; the arithmetic is tangents' and _sample's, given these pieces."""

    def __init__(self, x: np.ndarray, tf: np.ndarray, fps: float | None):
        self.x = x
        self.i = interval_of(x, tf, fps)
        self.h = x[1:] - x[:-1]
        self.hh = self.h * self.h
        self.u = _offsets(x, self.h, tf, self.i)
        self.past = int(tf.searchsorted(x[-1]))
        self._w = None

    def curve(self, y: np.ndarray, kind: str) -> np.ndarray:
        """hermite(x, y, tf, kind, i), bit for bit."""
        secants = (self.h, (y[1:] - y[:-1]) / self.h)              # _secants(x, y)
        if kind != "zero" and len(self.x) > 2 and self._w is None:
            self._w = _weights(self.h)
        d = tangents(self.x, y, kind, secants, self._w)
        out = _sample(self.x, y, d, None, self.i, secants, self.hh, self.u)
        out[self.past:] = y[-1]
        return out


def _end_to_end(x: np.ndarray, y: np.ndarray, tf: np.ndarray, kind: str) -> np.ndarray:
    """Channels of equal length, as (C, K) rows, laid end to end on one time axis (channel c shifted
    by c x span): one search and one set of array operations for all (short utterances, where the
    per-call cost dominates). The intervals and the arithmetic are the channel-by-channel ones (tested
    bit for bit, with knots on frame times)."""
    C, K = x.shape
    F = len(tf)
    xs, ys = x.ravel(), y.ravel()
    d = tangents(xs, ys, kind)
    d[::K] = 0.0                         # tangents never mix two channels: 0 at each channel's ends
    d[K - 1::K] = 0.0
    span = float(xs.max() - xs.min() + tf[-1] + 1.0)
    shift = np.arange(C) * span
    i = (x + shift[:, None]).ravel().searchsorted((tf[None, :] + shift[:, None]).ravel(), side="right") - 1
    i = i.reshape(C, F)
    first = (np.arange(C) * K)[:, None]
    np.maximum(i, first, out=i)
    np.minimum(i, first + (K - 2), out=i)
    t = np.empty((C, F))
    t[:] = tf
    # the shifted times are rounded: a knot on a frame's time can fall on either side of it there, so
    # each interval is corrected by one against the channel's own knots (x_i <= t < x_i+1, clipped to
    # the channel's intervals), as searchsorted on the channel alone finds it
    i -= (i > first) & (xs[i] > t)
    i += (i < first + (K - 2)) & (xs[i + 1] <= t)
    out = _sample(xs, ys, d, t.ravel(), i.ravel()).reshape(C, F)
    past = t >= x[:, -1:]
    out[past] = np.broadcast_to(y[:, -1:], (C, F))[past]
    return out


def _fill_knots(st: LipState, used: np.ndarray, c: int, firsts: list[int], x: np.ndarray, y: np.ndarray) -> None:
    """Write the key points of curve c into x (times) and y (values): a parameter's, or after them
    gain channel firsts[c - NP]'s minus 1, on the ULH times; of the slots in use (``used``: their
    flat indices), gathered straight into x and y."""
    NP = len(PARAMS)
    at = used * NP + (c if c < NP else ULH)
    np.take(st.kp_t.reshape(-1), at, out=x)
    if c < NP:
        np.take(st.kp_v.reshape(-1), at, out=y)
    else:
        y[...] = st.gains_at([firsts[c - NP]])[used, 0]
        y -= 1.0


def _channels(st: LipState, used: np.ndarray, firsts: list[int]):
    """Each curve's knots with the rest points (_points), one curve at a time."""
    for c in range(len(PARAMS) + len(firsts)):
        x, y = np.empty(len(used) + 2), np.empty(len(used) + 2)
        _fill_knots(st, used, c, firsts, x[1:-1], y[1:-1])
        points = _with_rest(x[None], y[None], st.duration)
        yield (points[0][0], points[1][0]) if isinstance(points, tuple) else points[0]


def hermite_v1(st: LipState, params: dict) -> LipState:
    kind = params.get("tangents", "monotone")
    tf = frame_times(st.duration, st.fps)
    ok = st.kp_ok.ravel()
    G = len(st.gain_faps) if st.gain_rows is not None else st.kp_g.shape[2]
    column_of, firsts = [], []                   # FAPs that always get the same gain share one curve
    if G:
        flat = st.kp_g.reshape(-1, G)[ok].T if st.gain_same is None else None      # (G, K)
        for g in range(G):
            if st.gain_same is not None:                         # known from the correlation pass
                same = firsts.index(st.gain_same[g]) if st.gain_same[g] in firsts else None
            else:
                same = next((u for u, f in enumerate(firsts) if np.array_equal(flat[f], flat[g])), None)
            if same is None:
                same = len(firsts)
                firsts.append(g)
            column_of.append(same)
    shares = [None] * len(PARAMS) + [ULH] * len(firsts)        # gain curves search like ULH's
    used = np.flatnonzero(ok)                                   # the key point slots in use
    if (len(PARAMS) + len(firsts)) * len(tf) <= SHORT:
        # short: the knots of every curve written once into (curves, knots + 2) arrays (one row per
        # parameter, then the gain curves, which run through the ULH key point times), one pass for all
        x, y = np.empty((2, len(PARAMS) + len(firsts), len(used) + 2))
        for c in range(len(x)):
            _fill_knots(st, used, c, firsts, x[c, 1:-1], y[c, 1:-1])
        points = _with_rest(x, y, st.duration)
        if isinstance(points, tuple):
            rows = _end_to_end(points[0], points[1], tf, kind)
        else:
            rows = hermite_channels(points, tf, kind, st.fps, shares)
    else:
        # long: one curve's knots at a time (an hour's knots of every curve are 15 MB); the same
        # arithmetic (tested bit for bit)
        rows = hermite_channels(_channels(st, used, firsts), tf, kind, st.fps, shares, len(shares))
    st.frames = tf
    st.curves = rows[:len(PARAMS)].T                            # (frames, NP) view of contiguous rows
    st.gain_curves = rows[len(PARAMS):]                         # (distinct gain curves, frames), in place:
    st.gain_curves += 1.0                                       # 1 + the interpolated gain - 1
    st.gain_column = column_of
    fixed = keep_closures(st, params.get("closures", []))
    if st.trace is not None:
        st.trace.event("interpolation", f"hermite ({kind})", "rules/pipeline.yaml", np.arange(st.n), "all",
                       {"closures_fixed": fixed})
    return st


def frames_within(frames: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each segment, the frame index range [lo, hi) of the frames with start <= t < end."""
    return frames.searchsorted(starts - 1e-9, side="left"), frames.searchsorted(ends - 1e-9, side="left")


def keep_closures(st: LipState, classes: list[str]) -> np.ndarray:
    """Enforce closed lips on at least one frame of every closure segment that holds a frame."""
    if not classes:
        return np.zeros(0, int)
    mask = np.zeros(st.n, bool)
    for c in classes:
        mask |= st.lang.classes[c][st.base]
    segs = mask.nonzero()[0]
    if not len(segs):
        return segs
    fps = st.fps
    lo, hi = frames_within(st.frames, st.start[segs], st.end[segs])
    has = hi > lo
    segs, lo, hi = segs[has], lo[has], hi[has]
    if not len(segs):
        return segs
    opening = np.empty(len(st.frames) + 1)
    opening[:-1] = st.curves[:, ULH] + st.curves[:, LLH]
    opening[-1] = np.inf
    idx = np.empty(2 * len(segs), int)
    idx[0::2], idx[1::2] = lo, hi
    mins = np.minimum.reduceat(opening, idx)[0::2]
    bad = mins > 0
    if not bad.any():
        return segs[bad]
    s, a, b = segs[bad], lo[bad], hi[bad]
    f = np.minimum(np.maximum(np.rint(st.kp_t[s, APEX, ULH] * fps).astype(np.int64), a), b - 1)   # one per segment
    st.curves[f, ULH] = np.minimum(st.kp_v[s, APEX, ULH], 0.0)
    st.curves[f, LLH] = np.minimum(st.kp_v[s, APEX, LLH], 0.0)
    return s
