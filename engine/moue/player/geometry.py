"""FAP frames -> the 2-D shapes of a face: the one geometry behind `moue view`, `moue render` and
`moue preview` (so the page, the video and the contact sheet always agree).

The face is an MPEG-4 neutral face (ISO/IEC 14496-2 FBA; docs/sources.md#mpeg4-fba): mouth closed with the lips
touching, eyelids tangent to the iris, gaze and head straight. Its feature points (FDP groups 2 jaw/inner
lips, 3 eyes, 4 brows, 5 cheeks, 8 outer lips, 9 nose, 10 ears, 11 head outline) sit at the proportions
of an average adult face, rounded (proposed, from published averages: interpupillary distance 63-64 mm,
Dodgson 2004; horizontal iris diameter 11.7 mm, Rüfer et al. 2005; mouth width, nose and lower-face
heights from Farkas 1994). The FAPUs follow from them: each is the neutral distance / 1024.

Every FAP moves its feature point in its MPEG-4 direction by value x FAPU (docs/sources.md#mpeg4-fba). Coordinates
are millimetres, x towards the viewer's right (the face's own left), y up, z towards the viewer. moue's
lip FAPs (Greta's lipToFap, expressions/face.yaml) carry each lip point's own displacement, the jaw's
share included, so FAP 3 moves the chin and the lower teeth, not the lips again.

Guarantees, tested: lip contours are graphs over x on shared corners and never cross (the lower inner lip
is clamped to the upper one, so the lips touch at a closure and are compressed, not overlapped); the
outer contours stay outside the inner ones; the eyelids meet but never cross; head rotation (FAPs 48-50)
turns every point about the neck.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# -- the neutral face (mm) and its FAPUs ---------------------------------------------------------------
ES0 = 64.0          # eye separation: pupil to pupil (3.5-3.6)
IRISD0 = 11.5       # iris diameter = the neutral lid opening (3.1-3.3)
ENS0 = 45.0         # eye-nose separation: the eye line to the bottom of the nose (9.15)
MNS0 = 28.0         # mouth-nose separation: 9.15 to the lip line (2.2)
MW0 = 52.0          # mouth width: outer corner to outer corner (8.3-8.4)
AU = 1e-5           # angle unit, radians

FAPU = {"ES": ES0 / 1024, "IRISD": IRISD0 / 1024, "ENS": ENS0 / 1024, "MNS": MNS0 / 1024, "MW": MW0 / 1024,
        "AU": AU}

EYE_Y = 0.0
NOSE_Y = -ENS0                  # 9.15
MOUTH_Y = -ENS0 - MNS0          # the lip line, 2.2 = 2.3 in the neutral face
CHIN_Y = MOUTH_Y - 46.0         # 2.1
INNER_CORNER = 24.0             # 2.4 / 2.5 (x, the face's left positive)
OUTER_CORNER = MW0 / 2          # 8.3 / 8.4
UPPER_LIP = (8.0, 9.5)          # outer upper lip above the lip line: at 8.1 (middle), at 8.5/8.6 (bow)
LOWER_LIP = (10.5, 9.0)         # outer lower lip below it: at 8.2, at 8.7/8.8
MIN_LIP = 1.2                   # a lip is never thinner than this (mm), however hard it is pressed
EYE_IN, EYE_OUT, EYE_R = 16.5, 47.5, 12.0     # eye corners (x), eyeball radius
PUPIL0 = 4.0                    # neutral pupil diameter
BROW = ((14.0, 14.5), (30.0, 19.5), (46.0, 15.5))    # 4.1 / 4.3 / 4.5: (x, y) of the face's left brow
PIVOT = np.array([0.0, -95.0, -55.0])                # the neck: head rotation turns about it
K = 15                          # samples per lip contour


@dataclass
class Frames:
    """(F, 68) FAP values (FAPU), column i = FAP i + 1."""

    v: np.ndarray

    def __call__(self, n: int, unit: str | None = None) -> np.ndarray:
        from moue import faps
        x = self.v[:, n - 1]
        return x * FAPU[unit or faps.BY_NUMBER[n].unit]


def _span(xs: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Positions at fractions u of each row's x span."""
    return xs[:, :1] + (xs[:, -1:] - xs[:, :1]) * u[None, :]


def _curve(xs: np.ndarray, ys: np.ndarray, u: np.ndarray, x: np.ndarray | None = None):
    """A smooth graph y(x) through control points with increasing x (F, m), sampled at fractions u of
    the x span (or at positions x). Piecewise cubic Hermite on x with the harmonic-mean (monotone)
    tangents, so it never overshoots between control points and is a function of x: it cannot cross
    itself."""
    F, m = xs.shape
    x = _span(xs, u) if x is None else np.clip(x, xs[:, :1], xs[:, -1:])
    h = np.maximum(np.diff(xs, axis=1), 1e-6)
    d = np.diff(ys, axis=1) / h
    t = np.zeros_like(ys)
    same = d[:, :-1] * d[:, 1:] > 0
    hm = np.where(same, 2 * d[:, :-1] * d[:, 1:] / np.where(same, d[:, :-1] + d[:, 1:], 1), 0.0)
    t[:, 1:-1] = hm
    seg = np.clip((x[:, :, None] >= xs[:, None, 1:-1]).sum(axis=2), 0, m - 2)
    rows = np.arange(F)[:, None]
    x0, x1 = xs[rows, seg], xs[rows, seg + 1]
    y0, y1 = ys[rows, seg], ys[rows, seg + 1]
    t0, t1 = t[rows, seg], t[rows, seg + 1]
    hh = np.maximum(x1 - x0, 1e-6)
    s = np.clip((x - x0) / hh, 0, 1)
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    y = h00 * y0 + h10 * hh * t0 + h01 * y1 + h11 * hh * t1
    return x, y


def _lips(fr: Frames, shapes: dict) -> None:
    u = np.linspace(0, 1, K)
    # corners: the inner ones inside the outer ones, each side of the middle
    xil = np.maximum(INNER_CORNER + fr(6), 3.0)
    xir = np.minimum(-INNER_CORNER - fr(7), -3.0)
    xol = np.maximum(OUTER_CORNER + fr(53), xil + 0.8)
    xor = np.minimum(-OUTER_CORNER - fr(54), xir - 0.8)
    # a corner's height: inner and outer together (Xface adjustFAPs pairs 12->59, 13->60, docs/sources.md#mpeg4-fba)
    ycl = MOUTH_Y + np.where(fr.v[:, 58] != 0, (fr(12) + fr(59)) / 2, fr(12))
    ycr = MOUTH_Y + np.where(fr.v[:, 59] != 0, (fr(13) + fr(60)) / 2, fr(13))

    def ctrl(xr, xl, yr, ym_r, ym, ym_l, yl):
        xs = np.stack([xr, xr / 2, np.zeros_like(xr), xl / 2, xl], axis=1)
        return xs, np.stack([yr, ym_r, ym, ym_l, yl], axis=1)

    # inner contour (2.2-2.9): the same x samples for both lips, the lower one never above the upper
    xs, ys = ctrl(xir, xil, ycr, MOUTH_Y - fr(9), MOUTH_Y - fr(4), MOUTH_Y - fr(8), ycl)
    ix, iu = _curve(xs, ys, u)
    xs, ys = ctrl(xir, xil, ycr, MOUTH_Y + fr(11), MOUTH_Y + fr(5), MOUTH_Y + fr(10), ycl)
    _, il = _curve(xs, ys, u)
    gap = il > iu
    mid = (il + iu) / 2
    iu = np.where(gap, mid, iu)          # pressed together: they meet halfway (compression)
    il = np.where(gap, mid, il)
    # outer contour (8.1-8.8), sampled above the inner samples (and at its own corners), at least
    # MIN_LIP outside the inner one: between samples both are straight, so they cannot cross
    ox = np.concatenate([xor[:, None], ix, xol[:, None]], axis=1)
    xs, ys = ctrl(xor, xol, ycr, MOUTH_Y + UPPER_LIP[1] - fr(56), MOUTH_Y + UPPER_LIP[0] - fr(51),
                  MOUTH_Y + UPPER_LIP[1] - fr(55), ycl)
    _, ou = _curve(xs, ys, u, ox)
    xs, ys = ctrl(xor, xol, ycr, MOUTH_Y - LOWER_LIP[1] + fr(58), MOUTH_Y - LOWER_LIP[0] + fr(52),
                  MOUTH_Y - LOWER_LIP[1] + fr(57), ycl)
    _, ol = _curve(xs, ys, u, ox)
    taper = np.pad(MIN_LIP * np.sin(np.pi * u), 1)[None, :]
    ou[:, 1:-1] = np.maximum(ou[:, 1:-1], iu + taper[:, 1:-1])
    ol[:, 1:-1] = np.minimum(ol[:, 1:-1], il - taper[:, 1:-1])
    ou[:, 0], ou[:, -1], ol[:, 0], ol[:, -1] = ycr, ycl, ycr, ycl
    shapes["mouth"] = np.concatenate([np.stack([ix, iu], -1), np.stack([ix, il], -1)[:, ::-1]], axis=1)
    shapes["upper lip"] = np.concatenate([np.stack([ox, ou], -1), np.stack([ix, iu], -1)[:, ::-1]], axis=1)
    shapes["lower lip"] = np.concatenate([np.stack([ox, ol], -1), np.stack([ix, il], -1)[:, ::-1]], axis=1)
    shapes["lip line"] = np.stack([ix, (iu + il) / 2], -1)
    # teeth: the upper row fixed to the skull, the lower one on the jaw (FAP 3 at the incisors ~ 0.9 of the chin)
    jaw = np.maximum(fr(3), 0)
    F = len(jaw)
    tx = np.linspace(-19, 19, 9)
    top = np.broadcast_to(MOUTH_Y + 12, (F, 9))
    edge = np.broadcast_to(MOUTH_Y - 1.5 - 0.5 * np.cos(tx / 19 * np.pi / 2) ** 2, (F, 9))
    shapes["upper teeth"] = _band(tx, top, edge)
    ledge = MOUTH_Y - 2.5 - 0.9 * jaw[:, None] + 0.0 * tx[None, :]
    shapes["lower teeth"] = _band(tx, ledge, ledge - 14)
    shapes["tongue"] = _ellipse(np.zeros(F), MOUTH_Y - 8 - 0.8 * jaw, 15.0, 5.0, 13)
    # protrusion: the profile inset (side view of the lips) and a scalar for shading
    shapes.update(_profile(fr, iu[:, K // 2], il[:, K // 2], ou[:, K // 2 + 1], ol[:, K // 2 + 1], jaw))


def _pts(F: int, points) -> np.ndarray:
    """(F, n, 2) from n (x, y) pairs whose members are numbers or (F,) arrays."""
    return np.stack([np.stack([np.broadcast_to(np.asarray(x, float), (F,)), np.broadcast_to(np.asarray(y, float), (F,))],
                              -1) for x, y in points], axis=1)


def _band(tx, top, bottom):
    F = top.shape[0]
    x = np.broadcast_to(tx, (F, len(tx)))
    return np.concatenate([np.stack([x, top], -1), np.stack([x, bottom], -1)[:, ::-1]], axis=1)


def _ellipse(cx, cy, rx, ry, n):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([cx[:, None] + rx * np.cos(t), cy[:, None] + ry * np.sin(t)], -1)


INSET = 46.0          # mm of width on the right of VIEW for the profile inset
PROFILE_ZOOM = 1.7    # the inset magnifies the side view of the mouth


def profile_box() -> list[list[float]]:
    """The inset's rectangle in drawing coordinates (mm): [[x0, y_top], [x1, y_bottom]]."""
    x1 = VIEW[2]
    return [[x1 + 2, MOUTH_Y + 30], [x1 + INSET - 2, MOUTH_Y - 62]]


def _profile(fr: Frames, iu, il, ou, ol, jaw) -> dict:
    """The face's right side from the nose to the chin (x = forward): upper lip pushed by FAP 17, lower
    lip by FAP 16, the jaw by FAPs 3 and 14; drawn magnified in the inset right of the face."""
    F = len(iu)
    up, lp, thrust = fr(17), fr(16), fr(14)
    curve = [(22, NOSE_Y + 4), (16, NOSE_Y - 1), (10, NOSE_Y - 3),
             (11 + up * 0.6, (NOSE_Y + ou) / 2), (13 + up, ou - 1.5), (12 + up, iu + 0.6), (6, iu),
             (6, il), (11 + lp, il - 0.6), (12 + lp, ol + 1.5), (6 + 0.4 * thrust, ol - 9 - 0.5 * jaw),
             (9 + thrust, CHIN_Y + 6 - jaw), (4 + thrust, CHIN_Y - jaw), (-14 + thrust, CHIN_Y - 4 - jaw)]
    (bx0, top), (bx1, bottom) = profile_box()
    ox, oy = bx0 + 0.45 * (bx1 - bx0), MOUTH_Y

    def place(points):
        p = _pts(F, points)
        p[..., 0] = ox + (p[..., 0] - 8) * PROFILE_ZOOM
        p[..., 1] = oy + (p[..., 1] - MOUTH_Y) * PROFILE_ZOOM
        return np.clip(p, [bx0, bottom], [bx1, top])

    back = [(-30 / PROFILE_ZOOM - 8, CHIN_Y - 4), (-30 / PROFILE_ZOOM - 8, NOSE_Y + 4)]
    return {"profile": place(curve + back), "profile lips": place(curve[3:10]),
            "profile rest": place([(13, MOUTH_Y + 10), (13, MOUTH_Y - 12)])}


def _eyes(fr: Frames, shapes: dict, circles: dict) -> None:
    u = np.linspace(0, 1, 11)
    bump = np.sin(np.pi * u) ** 0.9
    for side, s, top, bot, yaw, pitch, pupil in (("left", 1, 19, 21, 23, 25, 29), ("right", -1, 20, 22, 24, 26, 30)):
        cx = s * ES0 / 2
        xin, xout = s * EYE_IN, s * EYE_OUT
        x = xin + (xout - xin) * u
        F = fr.v.shape[0]
        x = np.broadcast_to(x, (F, len(u)))
        tilt = 1.2 * u                                    # the outer corner a little higher
        up = EYE_Y + tilt + (IRISD0 / 2 - fr(top))[:, None] * bump
        lo = EYE_Y + tilt - (IRISD0 / 2 - fr(bot))[:, None] * bump
        cross = lo > up
        mid = (up + lo) / 2
        up, lo = np.where(cross, mid, up), np.where(cross, mid, lo)
        shapes[f"{side} eye"] = np.concatenate([np.stack([x, up], -1), np.stack([x, lo], -1)[:, ::-1]], axis=1)
        shapes[f"{side} upper lid"] = np.stack([x, up], -1)
        # the eyeball turns: the iris centre moves by R sin(angle); yaw positive = to the face's left (+x)
        ix = cx + EYE_R * np.sin(fr(yaw, "AU"))
        iy = EYE_Y + 0.6 - EYE_R * np.sin(fr(pitch, "AU"))
        circles[f"{side} iris"] = np.stack([ix, iy, np.full(F, IRISD0 / 2)], -1)
        circles[f"{side} pupil"] = np.stack([ix, iy, np.clip(PUPIL0 / 2 + fr(pupil) / 2, 0.5, IRISD0 / 2 - 0.5)], -1)


def _brows(fr: Frames, shapes: dict) -> None:
    u = np.linspace(0, 1, 9)
    for side, s, nums, squeeze in (("left", 1, (31, 33, 35), 37), ("right", -1, (32, 34, 36), 38)):
        # squeeze moves the inner point towards the middle: FAP 37 "right" is -x for the left brow
        xi = s * BROW[0][0] - s * fr(squeeze)
        xi = np.minimum(xi, BROW[1][0] - 3) if s > 0 else np.maximum(xi, -BROW[1][0] + 3)
        xs = np.stack([xi, np.full_like(xi, s * BROW[1][0]), np.full_like(xi, s * BROW[2][0])], axis=1)
        ys = np.stack([BROW[k][1] + fr(n) for k, n in enumerate(nums)], axis=1)
        if s < 0:
            xs, ys = xs[:, ::-1], ys[:, ::-1]
        x, y = _curve(xs, ys, u)
        thick = 1.0 + 2.2 * np.sin(np.pi * (u if s < 0 else u[::-1]) ** 0.7)   # thicker at the inner end
        shapes[f"{side} brow"] = np.concatenate([np.stack([x, y + thick / 2], -1),
                                                 np.stack([x, y - thick / 2], -1)[:, ::-1]], axis=1)


def _head(fr: Frames, shapes: dict) -> None:
    """Head outline (11.x), cheeks (5.x, puff and lift), jaw and chin (2.1, 2.10), nose (9.x), ears (10.x)."""
    F = fr.v.shape[0]
    jaw = np.maximum(fr(3), 0)
    shift = -fr(15)                                   # shift_jaw: + towards the face's right (-x)
    puff_l, puff_r = fr(39), fr(40)
    # one side of the outline, top of the head to the chin, mirrored; w = how much the jaw moves a point
    side = [(0, 108, 0), (28, 104, 0), (52, 90, 0), (67, 66, 0), (73, 36, 0), (74, 6, 0), (72, -22, 0),
            (68, -50, 0), (62, -76, 0.15), (52, -98, 0.55), (34, -112, 0.85), (16, -117.5, 1)]
    outline = [(x + (puff_l * 0.6 if -60 < y < -10 else 0) + w * shift, y - w * jaw) for x, y, w in side]
    outline.append((shift, CHIN_Y - jaw))                                   # 2.1, the bottom of the chin
    outline += [(-x - (puff_r * 0.6 if -60 < y < -10 else 0) + w * shift, y - w * jaw)
                for x, y, w in reversed(side[1:])]
    shapes["head"] = _pts(F, outline)
    # hair: a cap over the top of the outline
    hair_top = [(-76, 20), (-74, 60), (-60, 92), (-36, 112), (0, 120), (36, 112), (60, 92), (74, 60), (76, 20),
                (68, 40), (58, 62), (34, 74), (0, 78), (-34, 74), (-58, 62), (-68, 40)]
    shapes["hair"] = np.broadcast_to(np.array(hair_top, float), (F, len(hair_top), 2)).copy()
    for s, lift, name in ((1, fr(41), "left cheek"), (-1, fr(42), "right cheek")):
        xs = np.array([26, 36, 48, 56], float) * s
        ys = np.array([-26, -30, -29, -24], float)
        shapes[name] = np.stack([np.broadcast_to(xs, (F, 4)), ys[None, :] + lift[:, None]], -1)
        ear = np.array([(74, 8), (82, 12), (84, -4), (80, -26), (73, -32)], float) * np.array([s, 1])
        up = fr(65 if s > 0 else 66)[:, None, None] * np.array([0, 1]) + \
            fr(67 if s > 0 else 68)[:, None, None] * np.array([s, 0])
        shapes[f"{name.split()[0]} ear"] = ear[None] + up
    # nose: the bridge, the tip (9.3: raise, bend) and the wings (9.1, 9.2: stretch)
    tip_x, tip_y = -fr(64), NOSE_Y + 4 + fr(63)
    wl, wr = 15 + fr(61), -15 - fr(62)
    z = np.zeros(F)
    shapes["nose"] = _pts(F, (
        (z - 6, z - 8), (z - 7 + tip_x / 3, z - 24), (wr + 2, NOSE_Y + 6), (wr, NOSE_Y + 1),
        (wr + 4, NOSE_Y - 1.5), (tip_x - 4, tip_y - 5), (tip_x, tip_y - 4), (tip_x + 4, tip_y - 5),
        (wl - 4, NOSE_Y - 1.5), (wl, NOSE_Y + 1), (wl - 2, NOSE_Y + 6)))
    # chin: the mentolabial fold, raised by depress_chin (2.10, FAP 18)
    shapes["chin fold"] = _pts(F, (
        (z - 9 + shift * 0.7, MOUTH_Y - 20 - jaw * 0.8 + fr(18) * 0.8), (shift * 0.7, MOUTH_Y - 22 - jaw * 0.8 + fr(18)),
        (z + 9 + shift * 0.7, MOUTH_Y - 20 - jaw * 0.8 + fr(18) * 0.8)))


def _depth(p: np.ndarray) -> np.ndarray:
    """z of each point on a head-shaped surface (an ellipsoid, the nose and the lips forward)."""
    x, y = p[..., 0], p[..., 1]
    z = 85 * np.sqrt(np.clip(1 - (x / 80) ** 2 - ((y + 10) / 135) ** 2, 0.05, 1)) - 45
    z += 22 * np.exp(-((x / 12) ** 2 + ((y - NOSE_Y) / 14) ** 2))
    z += 8 * np.exp(-((x / 25) ** 2 + ((y - MOUTH_Y) / 12) ** 2))
    return z


def _rotate(fr: Frames, pts: np.ndarray) -> np.ndarray:
    """Head pitch (48, + down), yaw (49, + to the face's left), roll (50, + to its right) about the neck,
    orthographic projection. pts: (F, n, 2) -> (F, n, 2)."""
    pitch, yaw, roll = fr(48, "AU"), fr(49, "AU"), fr(50, "AU")
    if not (pitch.any() or yaw.any() or roll.any()):
        return pts
    p = np.concatenate([pts, _depth(pts)[..., None]], -1) - PIVOT
    c, s = np.cos(roll)[:, None], np.sin(roll)[:, None]
    x, y, z = p[..., 0] * c - p[..., 1] * s, p[..., 0] * s + p[..., 1] * c, p[..., 2]
    c, s = np.cos(pitch)[:, None], np.sin(pitch)[:, None]
    y, z = y * c - z * s, y * s + z * c
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    x, z = x * c + z * s, -x * s + z * c
    return np.stack([x + PIVOT[0], y + PIVOT[1]], -1)


# What is drawn, in order: (shape, kind, fill, stroke). Both renderers read this table.
LAYERS = (
    ("left ear", "fill", "#e9b994", "#b9876b"), ("right ear", "fill", "#e9b994", "#b9876b"),
    ("head", "fill", "#f1c7a3", "#b9876b"),
    ("hair", "fill", "#4a3426", None),
    ("left cheek", "line", None, "#e0a288"), ("right cheek", "line", None, "#e0a288"),
    ("left eye", "fill", "#fbfaf6", "#6e4b3a"), ("right eye", "fill", "#fbfaf6", "#6e4b3a"),
    ("left iris", "iris", "#5b7a4c", None), ("right iris", "iris", "#5b7a4c", None),
    ("left pupil", "iris", "#161210", None), ("right pupil", "iris", "#161210", None),
    ("left upper lid", "line", None, "#3b2a22"), ("right upper lid", "line", None, "#3b2a22"),
    ("left brow", "fill", "#4a3426", None), ("right brow", "fill", "#4a3426", None),
    ("nose", "line", None, "#a9765c"),
    ("mouth", "fill", "#3d1016", None),
    ("upper teeth", "teeth", "#f5f2e9", None), ("lower teeth", "teeth", "#ece7da", None),
    ("tongue", "teeth", "#b4505a", None),
    ("upper lip", "fill", "#c4636a", "#8e3d45"), ("lower lip", "fill", "#cf6f74", "#8e3d45"),
    ("lip line", "line", None, "#5a1e25"),
    ("chin fold", "line", None, "#d19b80"),
)
# kinds: fill = closed polygon; line = open polyline; iris = circle clipped to its eye; teeth = polygon
# clipped to the mouth. The profile inset is drawn by each renderer in its own corner, from "profile".
VIEW = (-92.0, -142.0, 92.0, 124.0)     # x0, y0, x1, y1 (mm): the drawing area of the face


LIP_FILL = ("#c4636a", "#cf6f74")      # upper, lower lip at rest
PROTRUDED = "#a83f52"                   # the colour lips take towards 4 mm of protrusion (FAPs 16, 17)


def lip_colour(base: str, protrusion: float) -> str:
    """Lip shading by protrusion (mm): pushed-forward lips darken towards PROTRUDED, spread ones lighten,
    so /u/ reads differently from /i/ in the front view too. Shared by both renderers."""
    k = max(-1.0, min(1.0, protrusion / 4.0))
    a = np.array([int(base[i:i + 2], 16) for i in (1, 3, 5)], float)
    b = np.array([int(PROTRUDED[i:i + 2], 16) for i in (1, 3, 5)], float) if k > 0 else np.array([232, 150, 150.0])
    c = a + (b - a) * abs(k)
    return "#" + "".join(f"{int(round(x)):02x}" for x in c)


@dataclass
class Geometry:
    shapes: dict            # name -> (F, n, 2) mm
    circles: dict           # name -> (F, 3): x, y, r (mm)
    protrusion: np.ndarray  # (F,) mm: mean of FAPs 16, 17 (lip shading)

    @property
    def n_frames(self) -> int:
        return len(self.protrusion)


def geometry(values: np.ndarray) -> Geometry:
    """The face of every frame. values: (F, 68) FAP values in FAPU (column i = FAP i + 1)."""
    v = np.asarray(values, dtype=float)
    if v.ndim == 1:
        v = v[None, :]
    fr = Frames(np.nan_to_num(v))
    shapes: dict = {}
    circles: dict = {}
    _head(fr, shapes)
    _eyes(fr, shapes, circles)
    _brows(fr, shapes)
    _lips(fr, shapes)
    for name in list(shapes):
        if not name.startswith("profile"):       # the inset is a side view: it does not turn with the head
            shapes[name] = _rotate(fr, shapes[name])
    for name, c in circles.items():
        xy = _rotate(fr, c[:, None, :2])[:, 0]
        circles[name] = np.concatenate([xy, c[:, 2:]], axis=1)
    return Geometry(shapes, circles, (fr(16) + fr(17)) / 2)
