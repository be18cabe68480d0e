"""FAP frames -> the 3-D head's vertex positions (moue.avatar.head), through the 2-D face of
moue.player.geometry: the same feature points, contours and guarantees (the lips never cross, the lids
meet but never cross), with depth. Head rotation (FAPs 48-50) and eyeball rotation (23-26) are not in the
mesh: the avatar turns its head and eye nodes (docs/avatars.md "The 3-D head")."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from moue.avatar import head as h
from moue.player import geometry as g

SIGMA = 9.0          # mm: the reach of a feature point over the skin around it
REST = 0.04          # the weight of rest: far from every feature point the skin does not move
NO_TURN = [22, 23, 24, 25, 47, 48, 49]     # columns of FAPs 23-26 and 48-50: nodes, not the mesh


@dataclass
class Handles:
    """Feature points that move the free skin: neutral 3-D positions, and which side of the mouth."""

    pos: np.ndarray        # (H, 3)
    side: np.ndarray       # (H,) +1 upper lip, -1 lower lip, 0 elsewhere
    weights: np.ndarray    # (V_free, H), normalised with the rest weight


def _frames(values) -> np.ndarray:
    v = np.array(values, dtype=float)
    if v.ndim == 1:
        v = v[None, :]
    v = np.nan_to_num(v)
    v[:, NO_TURN] = 0.0
    return v


def _contours(geo):
    K = g.K
    up, lo = geo.shapes["upper lip"], geo.shapes["lower lip"]
    ox, ou, ol = up[:, :K + 2, 0], up[:, :K + 2, 1], lo[:, :K + 2, 1]
    inner_u = up[:, K + 2:][:, ::-1]
    ix, iu = inner_u[..., 0], inner_u[..., 1]
    il = lo[:, K + 2:][:, ::-1, 1]
    return ix, iu, il, ox, ou, ol


# the feature shapes of the 2-D face that move the free skin, with the side of the mouth they belong to
FEATURES = (("upper lip", 1), ("lower lip", -1), ("left eye", 0), ("right eye", 0), ("left brow", 0),
            ("right brow", 0), ("left cheek", 0), ("right cheek", 0), ("nose", 0), ("chin fold", 0),
            ("head", 0), ("left ear", 0), ("right ear", 0))


def _feature_points(geo) -> tuple[np.ndarray, np.ndarray]:
    """(F, H, 2) feature points and (H,) sides, in FEATURES order."""
    pts, sides = [], []
    for name, s in FEATURES:
        p = geo.shapes[name]
        pts.append(p)
        sides.append(np.full(p.shape[1], s))
    return np.concatenate(pts, axis=1), np.concatenate(sides)


def _handle_z(name_of: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Neutral z of feature points: on the face's front, except the outline and ears (at the side)."""
    x, y = xy[:, 0], xy[:, 1]
    phi = np.arcsin(np.clip(x / np.maximum(h.half_width(y), 1.0), -1, 1))
    z = h.surface_z(x, y, np.cos(phi))
    return np.where(name_of, h.CENTRE_Z, z)


@lru_cache(maxsize=1)
def handles() -> Handles:
    sk = h.skin()
    geo0 = g.geometry(np.zeros(68))
    xy, side = _feature_points(geo0)
    xy = xy[0]
    at_side = np.concatenate([np.full(geo0.shapes[n].shape[1], n in ("head", "left ear", "right ear"))
                              for n, _ in FEATURES])
    # the outline's chin points are at the front, not the side
    at_side &= np.abs(xy[:, 0]) > 20
    pos = np.column_stack([xy, _handle_z(at_side, xy)])
    free = np.flatnonzero(sk.free)
    p = sk.pos[free]
    d2 = ((p[:, None, :] - pos[None, :, :]) ** 2).sum(-1)
    w = np.exp(-d2 / SIGMA ** 2)
    vs = sk.side[free]
    w[(vs[:, None] * side[None, :]) < 0] = 0.0          # the lips do not pull the other lip's skin
    w /= w.sum(axis=1, keepdims=True) + REST
    return Handles(pos, side, w)


@dataclass
class Pose:
    """Vertex positions of one or more frames (mm): skin (F, V, 3) and the parts inside the mouth."""

    skin: np.ndarray
    teeth_upper: np.ndarray
    teeth_lower: np.ndarray
    tongue: np.ndarray
    mouth: np.ndarray
    socket_left: np.ndarray
    socket_right: np.ndarray


def pose(values) -> Pose:
    """The head's vertices at FAP frames ``values`` ((68,) or (F, 68), FAPU, column i = FAP i + 1)."""
    v = _frames(values)
    F = len(v)
    sk = h.skin()
    fr = g.Frames(v)
    geo = g.geometry(v)
    out = np.broadcast_to(sk.pos, (F,) + sk.pos.shape).copy()
    contours = _contours(geo)
    K = g.K
    u = np.linspace(0, 1, K)
    taper = np.sqrt(np.sin(np.pi * u))
    for which, push in (("ul", fr(17)), ("ll", fr(16))):
        ids, k, f = sk.lip[which]
        x, y = h.lip_point(contours, which, k, f)
        out[:, ids, 0], out[:, ids, 1] = x, y
        out[:, ids, 2] = sk.pos[ids, 2] + push[:, None] * taper[k][None, :]
    # the outer corner columns: at the corner, the lip rows a little apart
    ix, iu, il, ox, ou, ol = contours
    for s, col in (("l", -1), ("r", 0)):
        for vid, tag, f in sk.corner[s]:
            out[:, vid, 0] = ox[:, col]
            spread = 0.5 * f if tag == "ul" else -0.5 * f
            out[:, vid, 1] = ou[:, col] + spread
    # lid margins: along the 2-D lid contours; on the eyeball as they close
    for (e, which), (ids, uu) in sk.lid.items():
        name = "left eye" if e == 0 else "right eye"
        shape = geo.shapes[name]                                     # (F, 22, 2): upper lid, lower reversed
        n = shape.shape[1] // 2
        line = shape[:, :n] if which == "up" else shape[:, n:][:, ::-1]
        su = np.linspace(0, 1, n)
        xs = np.stack([np.interp(uu, su, line[i, :, 0]) for i in range(F)])
        ys = np.stack([np.interp(uu, su, line[i, :, 1]) for i in range(F)])
        out[:, ids, 0], out[:, ids, 1] = xs, ys
        x0, y0 = sk.pos[ids, 0], sk.pos[ids, 1]
        out[:, ids, 2] = sk.pos[ids, 2] + h.surface_z(xs, ys, h.front_cos(xs, ys)) - h.surface_z(x0, y0, h.front_cos(x0, y0))
    # the free skin: the feature points' displacements, by the Gaussian weights
    hd = handles()
    xy, _ = _feature_points(geo)
    xy0, _ = _feature_points(g.geometry(np.zeros(68)))
    d = np.zeros((F, xy.shape[1], 3))
    d[..., :2] = xy - xy0
    # depth: protruded lips push their skin forward, puffed cheeks and a thrust jaw too
    sides = hd.side
    d[:, sides > 0, 2] = fr(17)[:, None] * 0.6
    d[:, sides < 0, 2] = fr(16)[:, None] * 0.6
    free = np.flatnonzero(sk.free)
    out[:, free] += np.einsum("vh,fhc->fvc", hd.weights, d)
    puff = np.maximum(fr(39), 0), np.maximum(fr(40), 0)
    thrust = fr(14)
    p0 = sk.pos[free]
    for s, amount in ((1, puff[0]), (-1, puff[1])):
        w = np.exp(-(((p0[:, 0] - s * 42) / 14) ** 2 + ((p0[:, 1] + 55) / 16) ** 2)) * (p0[:, 2] > -20)
        out[:, free, 2] += amount[:, None] * w[None, :] * 0.8
        out[:, free, 0] += s * amount[:, None] * w[None, :] * 0.5
    jaw = _jaw_weight(p0)
    out[:, free, 2] += thrust[:, None] * jaw[None, :]
    # the eyelid skin stays on the eyeball
    for e in (0, 1):
        r2 = (out[0, free, 0] - h.EYE_C[e, 0]) ** 2 + (out[0, free, 1] - h.EYE_C[e, 1]) ** 2
        near = np.flatnonzero((sk.pos[free, 2] > h.CENTRE_Z) & (r2 < (h.EYE_R + 2) ** 2))
        ids = free[near]
        front = h.eyeball_front(out[:, ids, 0], out[:, ids, 1], e) + h.LID
        out[:, ids, 2] = np.maximum(out[:, ids, 2], front)
    jaw_mm = np.maximum(fr(3), 0)
    return Pose(out, *_inside(jaw_mm, thrust, fr(45), fr(46)))


def _jaw_weight(p: np.ndarray) -> np.ndarray:
    """How much of the jaw's motion a point of the skin carries: the chin and the lower face."""
    y = p[:, 1]
    return np.clip((g.MOUTH_Y - 6 - y) / 30, 0, 1) * (p[:, 2] > -30)


# -- inside the mouth ----------------------------------------------------------------------------------
TEETH_R = 22.0
TEETH_FRONT = 27.0        # z of the incisors' front (behind the lips, whose inner surface is near 30)


def _arc(n: int, half: float, r: float, front: float):
    a = np.linspace(-half, half, n)
    return r * np.sin(a), front - r * (1 - np.cos(a))


def _grid(nu: int, nv: int, flip: bool = False) -> np.ndarray:
    """The triangles of a grid of nv rows of nu vertices (row-major), two a cell; ``flip`` winds them the
    other way (the face seen from the other side)."""
    tris = []
    for i in range(nv - 1):
        for j in range(nu - 1):
            a, b = i * nu + j, i * nu + j + 1
            tris += [(a, b, a + nu), (b, b + nu, a + nu)] if flip else [(a, a + nu, b), (b, a + nu, b + nu)]
    return np.array(tris)


@lru_cache(maxsize=1)
def inside_parts() -> dict:
    """Neutral vertices and triangles of the teeth, tongue and the mouth's cavity."""
    parts = {}
    n = 17
    x, z = _arc(n, 1.15, TEETH_R, TEETH_FRONT)
    for name, top, bottom in (("teeth_upper", g.MOUTH_Y + 9, g.MOUTH_Y - 1.2),
                              ("teeth_lower", g.MOUTH_Y - 2.2, g.MOUTH_Y - 12)):
        rows = [top, (top + bottom) / 2, bottom]
        pos = np.array([(xi, yr, zi) for yr in rows for xi, zi in zip(x, z)])
        parts[name] = (pos, _grid(n, len(rows)))
    # tongue: a flattened half-ellipsoid on the floor of the mouth
    nu, nv = 12, 7
    pos = []
    for i in range(nv):
        t = (i / (nv - 1)) * np.pi / 2
        for j in range(nu):
            a = np.pi * j / (nu - 1)
            pos.append((15 * np.cos(t) * np.cos(a), g.MOUTH_Y - 9 + 4.5 * np.sin(t),
                        TEETH_FRONT - 20 + 18 * np.cos(t) * np.sin(a)))
    parts["tongue"] = (np.array(pos), _grid(nu, nv, flip=True))
    # the cavity: a dark bowl behind the lips, seen through them (drawn from both sides)
    nu, nv = 16, 9
    pos = []
    for i in range(nv):
        t = -np.pi / 2 + np.pi * i / (nv - 1)
        for j in range(nu):
            a = np.pi * j / (nu - 1)
            pos.append((22 * np.cos(t) * np.cos(a), g.MOUTH_Y - 1 + 12 * np.sin(t),
                        TEETH_FRONT - 1 - 28 * np.cos(t) * np.sin(a)))
    parts["mouth"] = (np.array(pos), _grid(nu, nv))
    # the eye sockets: a pink shell behind each eyeball, wider than it, seen at the corners of the eye
    # opening (31 mm wide over a 24 mm eyeball, as in a real eye)
    nu, nv = 14, 9
    for e, name in ((0, "socket_left"), (1, "socket_right")):
        c = h.EYE_C[e]
        pos = []
        for i in range(nv):
            t = -np.pi / 2 + np.pi * i / (nv - 1)
            for j in range(nu):
                a = np.pi * j / (nu - 1)
                pos.append((c[0] + 17.5 * np.cos(t) * np.cos(a), c[1] + 1.0 + 8.5 * np.sin(t),
                            c[2] + 6.0 - 9.0 * np.cos(t) * np.sin(a)))
        parts[name] = (np.array(pos), _grid(nu, nv))
    return parts


def _inside(jaw_mm, thrust, tongue_thrust, tongue_raise):
    """Teeth, tongue and cavity: the lower ones ride the jaw; the tongue also moves by FAPs 45 and 46."""
    parts = inside_parts()
    F = len(jaw_mm)
    out = []
    for name, share in (("teeth_upper", 0.0), ("teeth_lower", 0.9), ("tongue", 0.8), ("mouth", None),
                        ("socket_left", 0.0), ("socket_right", 0.0)):
        pos = parts[name][0]
        p = np.broadcast_to(pos, (F,) + pos.shape).copy()
        if share is None:           # the cavity: its floor goes down with the jaw
            share_v = np.clip((g.MOUTH_Y - pos[:, 1]) / 20, 0, 1) * 0.9
            p[:, :, 1] -= jaw_mm[:, None] * share_v[None, :]
        else:
            p[:, :, 1] -= share * jaw_mm[:, None]
            if share:
                p[:, :, 2] += thrust[:, None]
            if name == "tongue":
                tip = np.clip((pos[:, 2] - pos[:, 2].min()) / np.ptp(pos[:, 2]), 0, 1)   # the front moves most
                p[:, :, 2] += tongue_thrust[:, None] * tip[None, :]
                p[:, :, 1] += tongue_raise[:, None] * tip[None, :]
        out.append(p)
    return out
