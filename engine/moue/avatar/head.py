"""moue's 3-D head (issue 35): the neutral face of moue.player.geometry given depth, and moved by FAPs.

The skin is one grid of rows (top of the head to the neck) and columns (around the vertical axis). Its
front columns are placed so that the mouth's columns are the 15 samples of the 2-D face's lip contours,
and the lip line and the eye lines are split rows (slits): the upper and lower lips and lids are
separate vertex rows over the openings and share their corners. The vertices of the lips are placed by
their lip coordinates (a sample along the contour, a fraction from the inner to the outer contour), the
lid margins by a sample along the lid contour, so the mouth and the eyes open exactly as the 2-D face of
`moue view` does, from the same FAPs (docs/avatars.md "The 3-D head"). Every other skin vertex follows the
face's feature points (lip contours, lids, brows, cheeks, nose, chin, jaw line) by normalised Gaussian
weights that fade to rest away from them.

Coordinates are millimetres in the frame of moue.player.geometry: x to the face's left, y up, z
towards the viewer (glTF's +Z forward); the glTF writer scales them to metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from moue.player import geometry as g

# -- the skin grid -------------------------------------------------------------------------------------
INNER = g.INNER_CORNER              # 24: inner lip corners
OUTER = g.OUTER_CORNER              # 26: outer lip corners
# front columns (x at the lip line): the 15 inner-lip samples, the outer corners, then the cheeks
_MOUTH_X = INNER * np.arange(-7, 8) / 7.0
_CHEEK_X = OUTER + 3.6 * np.arange(1, 10)
FRONT_X = np.concatenate([-_CHEEK_X[::-1], [-OUTER], _MOUTH_X, [OUTER], _CHEEK_X])
A_REF = 64.0                        # the half-width at which FRONT_X are exact (the lip line's, rounded up)
N_BACK = 12                         # columns on each side behind the cheeks
EYE_SPLIT = (g.EYE_IN, g.EYE_OUT)   # the eye slit spans these |x| (eye corners)

# rows, top to bottom: (neutral y at the face's middle, tag). Tags: "" a plain row, "eye" the lid line
# (split over the eyes), "ul"/"ll" a lip row (with its fraction from the inner to the outer contour).
ROWS: list[tuple[float, str, float]] = (
    [(y, "", 0.0) for y in (104, 98, 90, 80, 68, 56, 45, 36, 29, 24, 20, 16.5, 13, 10, 7)]
    + [(0.0, "eye", 0.0)]
    + [(y, "", 0.0) for y in (-7, -10, -13, -16.5, -20, -24, -28, -32, -36, -40, -43.5, -47, -51, -55, -58.5)]
    + [(None, "ul", f) for f in (1.0, 0.66, 0.33, 0.0)]
    + [(None, "ll", f) for f in (0.0, 0.33, 0.66, 1.0)]
    + [(y, "", 0.0) for y in (-88, -92, -96, -100, -104, -108, -112, -116)]
)
NECK = [(-121.0, 40.0, 38.0, -40.0), (-128.0, 46.0, 44.0, -46.0), (-140.0, 48.0, 46.0, -50.0),
        (-155.0, 48.0, 47.0, -52.0), (-168.0, 49.0, 48.0, -53.0)]     # (y, half-width, front, centre z)

# the 2-D face's outline (half-width by height), the head's silhouette from the front
_OUT_Y = np.array([108, 104, 90, 66, 36, 6, -22, -50, -76, -98, -112, -117.5, -119.0])
_OUT_X = np.array([0, 28, 52, 67, 73, 74, 72, 68, 62, 52, 34, 16, 0.0])


def half_width(y):
    return np.interp(-np.asarray(y, float), -_OUT_Y, _OUT_X)


def front_depth(y):
    """Depth of the head's front from its centre line (z = CENTRE_Z), by height."""
    return 85.0 * np.sqrt(np.clip(1 - ((np.asarray(y, float) + 10) / 135) ** 2, 0.08, 1))


CENTRE_Z = -45.0


def back_depth(y):
    y = np.asarray(y, float)
    return np.interp(-y, -np.array([108, 80, 40, 0, -40, -80, -100, -119.0]),
                     np.array([40, 85, 105, 104, 95, 70, 55, 45.0]))


# eyeballs: centres and radius (the 2-D face's eye positions; the cornea just behind the lid margins)
EYE_R = 12.0
EYE_C = np.array([[g.ES0 / 2, g.EYE_Y + 0.6, 0.0], [-g.ES0 / 2, g.EYE_Y + 0.6, 0.0]])


def _bumps(x, y):
    """The face's relief added to the head's front (mm): nose, brow ridge, cheeks, lips, chin, and the
    eye sockets (cut to the eyeballs below)."""
    e = lambda cx, cy, sx, sy: np.exp(-(((x - cx) / sx) ** 2 + ((y - cy) / sy) ** 2))   # noqa: E731
    z = 21.0 * e(0, g.NOSE_Y + 3, 7.5, 12) * np.clip((y - g.NOSE_Y + 8) / 10, 0, 1)
    z += 7.0 * e(0, g.NOSE_Y + 22, 5.5, 18)                    # the bridge
    z += 4.0 * (e(16, g.NOSE_Y + 2, 5, 4) + e(-16, g.NOSE_Y + 2, 5, 4))   # the nostril wings
    z += 4.0 * (e(30, 15, 14, 5) + e(-30, 15, 14, 5))          # brow ridge
    z += 3.0 * (e(40, -30, 14, 12) + e(-40, -30, 14, 12))      # cheek bones
    z += 9.0 * e(0, g.MOUTH_Y + 1, 24, 11)                     # the mouth's mound
    z += 2.0 * e(0, g.MOUTH_Y + 4, 18, 4)                      # the upper lip's roll
    z += 3.0 * e(0, g.MOUTH_Y - 5, 16, 4)                      # the lower lip's roll
    z -= 2.5 * e(0, g.MOUTH_Y - 18, 14, 4)                     # the mentolabial fold
    z += 5.0 * e(0, g.CHIN_Y + 12, 16, 10)                     # the chin
    z -= 7.0 * (e(32, 0, 16, 10) + e(-32, 0, 16, 10))          # the eye sockets
    return z


def eyeball_front(x, y, side: int):
    c = EYE_C[side]
    r2 = EYE_R ** 2 - (x - c[0]) ** 2 - (y - c[1]) ** 2
    return np.where(r2 > 0, c[2] + np.sqrt(np.clip(r2, 0, None)), -1e9)


LID = 1.0          # lid thickness over the eyeball (mm)


def surface_z(x, y, cphi):
    """z of the skin at (x, y) on the side of the head given by cos(phi) (the front for cphi > 0)."""
    y = np.asarray(y, float)
    front = cphi > 0
    depth = np.where(front, front_depth(y), back_depth(y))
    sgn = np.sign(cphi)
    z = CENTRE_Z + depth * sgn * np.abs(cphi) ** 0.8
    w = np.clip(cphi, 0, 1) ** 3
    z = z + w * _bumps(x, y)
    for side in (0, 1):
        z = np.where(front, np.maximum(z, eyeball_front(x, y, side) + LID), z)
    return z


def place_eyes_z() -> None:
    """Sit each eyeball so that its front is 1 mm proud of the socket's floor at its centre."""
    for side in (0, 1):
        cx, cy = EYE_C[side, :2]
        phi = np.arcsin(np.clip(cx / half_width(cy), -1, 1))
        base = CENTRE_Z + front_depth(cy) * np.cos(phi) ** 0.8 + np.cos(phi) ** 3 * _bumps(cx, cy)
        EYE_C[side, 2] = base - EYE_R + 1.0


place_eyes_z()


@dataclass
class Skin:
    """The neutral skin: positions (V, 3), triangles (T, 3), and each vertex's role."""

    pos: np.ndarray
    tris: np.ndarray
    colour: np.ndarray              # (V, 3) linear RGB 0..1
    side: np.ndarray                # (V,) +1 above the lip line, -1 below, 0 elsewhere
    lip: dict = field(default_factory=dict)    # "ul"/"ll" -> (vertex ids, sample index k, fraction)
    lid: dict = field(default_factory=dict)    # (eye, "up"/"lo") -> (vertex ids, u along the lid)
    corner: dict = field(default_factory=dict)   # "l"/"r" -> vertex ids of the outer-corner column
    free: np.ndarray = None         # vertices moved by the Gaussian weights


def _phis() -> np.ndarray:
    front = np.arcsin(np.clip(FRONT_X / A_REF, -1, 1))
    last = front[-1]
    back = last + (np.pi - last) * np.arange(1, N_BACK + 1) / (N_BACK + 1)
    return np.concatenate([-np.pi + 0 * back[:1], -back[::-1], front, back])   # one column at the back (-pi)


def _neutral_lips():
    """The neutral 2-D lip contours: inner (K,) x, upper and lower outer y above each sample."""
    geo = g.geometry(np.zeros(68))
    up = geo.shapes["upper lip"][0]
    lo = geo.shapes["lower lip"][0]
    K = g.K
    ox, ou = up[:K + 2, 0], up[:K + 2, 1]
    ol = lo[:K + 2, 1]
    ix, iu = up[K + 2:][::-1, 0], up[K + 2:][::-1, 1]
    il = lo[K + 2:][::-1, 1]
    return ix, iu, il, ox, ou, ol


def lip_point(contours, which: str, k: np.ndarray, f: np.ndarray):
    """(x, y) of lip vertices at sample k (0..K-1) and fraction f (0 inner .. 1 outer), from contours
    (ix, iu, il, ox, ou, ol), each (..., K) or (..., K+2) for the outer ones."""
    ix, iu, il, ox, ou, ol = contours
    inner = iu if which == "ul" else il
    outer = (ou if which == "ul" else ol)[..., 1:-1]
    x = ix[..., k]
    y = inner[..., k] + f * (outer[..., k] - inner[..., k])
    return x, y


def _lid_y(u, which: str) -> np.ndarray:
    """The neutral lid margin's height at fraction u from the inner corner (the 2-D face's lid contour,
    sampled as moue.avatar.deform samples it)."""
    line = _neutral_lid(which)
    return np.interp(u, np.linspace(0, 1, len(line)), line)


@lru_cache(maxsize=2)
def _neutral_lid(which: str) -> np.ndarray:
    shape = g.geometry(np.zeros(68)).shapes["left eye"][0]
    n = len(shape) // 2
    return (shape[:n] if which == "up" else shape[n:][::-1])[:, 1].copy()


def front_cos(x, y):
    """cos(phi) of a point of the head's front at (x, y)."""
    return np.cos(np.arcsin(np.clip(np.asarray(x, float) / np.maximum(half_width(y), 1.0), -1, 1)))


@lru_cache(maxsize=1)
def skin() -> Skin:
    phis = _phis()
    C = len(phis)
    contours = _neutral_lips()
    ix, iu, il, ox, ou, ol = contours
    col_x = A_REF * np.sin(phis)                   # the columns' x at the lip line (front columns: FRONT_X)
    mouth_cols = {int(j): int(round((col_x[j] + INNER) / (2 * INNER) * (g.K - 1)))
                  for j in range(C) if abs(col_x[j]) <= INNER + 1e-6 and np.cos(phis[j]) > 0}
    inner_open = [j for j, k in mouth_cols.items() if 0 < k < g.K - 1]
    pts: list = []
    side: list = []
    rows_idx: list = []           # per row: (C,) vertex ids
    lip: dict = {"ul": ([], [], []), "ll": ([], [], [])}
    lid: dict = {}
    corner: dict = {"l": [], "r": []}
    is_free: list = []

    def add(x, y, z, s, free=True):
        pts.append((x, y, z))
        side.append(s)
        is_free.append(free)
        return len(pts) - 1

    def _outside(x):
        return np.clip(np.abs(x) - OUTER, 0, None)

    def band(x, which, f):
        """Neutral y of a lip row outside the lips (beyond the corners): thin, thickening outwards."""
        t = 0.6 + 0.22 * _outside(x)
        return g.MOUTH_Y + (f * t if which == "ul" else -f * t)

    def squeeze(y0, lo_y, hi_y, lo_ref, hi_ref):
        """Map a row's y0 in [lo_ref, hi_ref] (at the middle) to [lo_y, hi_y] (at its column)."""
        a = (y0 - lo_ref) / (hi_ref - lo_ref)
        return lo_y + a * (hi_y - lo_y)

    def eye_shift(x, y0):
        """Rows near the eyes bend around the lid margins: rows in (-16.5, 16.5) are squeezed between the
        lid margin and +-16.5."""
        out = y0
        for s in (1, -1):
            u = (s * x - EYE_SPLIT[0]) / (EYE_SPLIT[1] - EYE_SPLIT[0])
            inside = (u > 0) & (u < 1)
            if not inside:
                continue
            if y0 > 0:
                m = _lid_y(u, "up")
                out = m + (y0 / 16.5) * (16.5 - m) if y0 < 16.5 else y0
            elif y0 < 0:
                m = _lid_y(u, "lo")
                out = m + (y0 / -16.5) * (-16.5 - m) if y0 > -16.5 else y0
        return out

    top_ref = -58.5          # the last plain row above the lips (at the middle)
    bottom_ref = -88.0       # the first plain row below them
    for y0, tag, f in ROWS:
        ids = np.empty(C, int)
        ids_lo = None
        for j, phi in enumerate(phis):
            cphi = np.cos(phi)
            if tag in ("ul", "ll"):
                x_l = col_x[j]
                if j in mouth_cols:
                    k = mouth_cols[j]
                    x, y = lip_point(contours, tag, np.array(k), np.array(f))
                    x, y = float(x), float(y)
                elif abs(x_l) <= OUTER + 1e-6 and cphi > 0:          # the outer corner columns
                    x = float(np.sign(x_l) * OUTER)
                    y = g.MOUTH_Y + (0.5 * f if tag == "ul" else -0.5 * f)
                else:                                # beyond the corners, and round the back
                    y = band(x_l, tag, f) if cphi > 0 else g.MOUTH_Y + (1 if tag == "ul" else -1) * 4 * f
                    x = half_width(y) * np.sin(phi)
                z = float(surface_z(x, y, cphi))
                s = 1 if tag == "ul" else -1
                vid = add(x, y, z, s, free=not (j in mouth_cols or (abs(x_l) <= OUTER + 1e-6 and cphi > 0)))
                if j in mouth_cols:
                    k = mouth_cols[j]
                    # the inner row's corners and the slit: shared between the lips at the corners
                    lip[tag][0].append(vid)
                    lip[tag][1].append(k)
                    lip[tag][2].append(f)
                elif abs(x_l) <= OUTER + 1e-6 and cphi > 0:
                    corner["l" if x_l > 0 else "r"].append((vid, tag, f))
                ids[j] = vid
                continue
            if y0 is None:
                continue
            # the rows above the mouth squeeze into the space between the nose and the upper lip's outer
            # contour (and below it, between the lower lip and the chin), so no row crosses a lip
            y = y0
            x = half_width(y) * np.sin(phi)
            if cphi > 0 and -60 < y0 < -40:
                # between the nose and the upper lip: the rows come down to 2 mm above its outer contour
                lip_y = np.interp(x, ox, ou) if abs(x) <= OUTER else band(x, "ul", 1.0)
                y = squeeze(y0, lip_y + 2.0, -40.0, top_ref, -40.0)
            elif cphi > 0 and -112 < y0 <= -60:
                # between the lower lip and the chin: up to 2 mm below its outer contour
                lip_y = np.interp(x, ox, ol) if abs(x) <= OUTER else band(x, "ll", 1.0)
                y = squeeze(y0, -112.0, lip_y - 2.0, -112.0, bottom_ref)
            if cphi > 0 and tag != "eye":
                y = eye_shift(x, y)
            if tag == "eye" and cphi > 0:
                # the lid line: over each eye two margins (upper and lower), shared at the corners
                hit = None
                for e, s in ((0, 1), (1, -1)):
                    u = (s * x - EYE_SPLIT[0]) / (EYE_SPLIT[1] - EYE_SPLIT[0])
                    if 0 < u < 1:
                        hit = (e, u)
                if hit is not None:
                    e, u = hit
                    yu, yl = float(_lid_y(u, "up")), float(_lid_y(u, "lo"))
                    vu = add(x, yu, float(surface_z(x, yu, cphi)), 0, free=False)
                    vl = add(x, yl, float(surface_z(x, yl, cphi)), 0, free=False)
                    for which, v in (("up", vu), ("lo", vl)):
                        lid.setdefault((e, which), ([], []))
                        lid[(e, which)][0].append(v)
                        lid[(e, which)][1].append(u)
                    ids[j] = vu
                    if ids_lo is None:
                        ids_lo = {}
                    ids_lo[j] = vl
                    continue
            x = half_width(y) * np.sin(phi)
            z = float(surface_z(x, y, cphi))
            ids[j] = add(x, y, z, 0)
        rows_idx.append((tag, f, ids, ids_lo))
    # the neck: rings of its own below the chin
    for y, a, fr, cz in NECK:
        ids = np.empty(C, int)
        for j, phi in enumerate(phis):
            cphi = np.cos(phi)
            depth = fr if cphi > 0 else fr + 4
            ids[j] = add(a * np.sin(phi), y, cz + depth * np.sign(cphi) * abs(cphi) ** 0.9, 0)
        rows_idx.append(("", 0.0, ids, None))
    # triangles: each pair of neighbouring rows, the lower row's split copies used below a slit
    tris: list = []
    for r in range(len(rows_idx) - 1):
        tag_a, f_a, a_ids, a_lo = rows_idx[r]
        tag_b, f_b, b_ids, _ = rows_idx[r + 1]
        top = a_ids.copy()
        if a_lo:                                   # below the eye line: the lower margins
            for j, v in a_lo.items():
                top[j] = v
        if tag_a == "ul" and f_a == 0.0 and tag_b == "ll":
            # the slit: the upper lip's inner row and the lower lip's inner row join only at the corners
            for j in range(C):
                jn = (j + 1) % C
                if j in inner_open or jn in inner_open:
                    continue
                _quad(tris, top[j], top[jn], b_ids[j], b_ids[jn])
            continue
        for j in range(C):
            jn = (j + 1) % C
            _quad(tris, top[j], top[jn], b_ids[j], b_ids[jn])
    # the top: a fan to a pole
    pole = add(0.0, 108.0, CENTRE_Z + 6.0, 0)
    first = rows_idx[0][2]
    for j in range(C):
        tris.append((pole, first[(j + 1) % C], first[j]))
    pos = np.array(pts, float)
    tris_a = np.array(tris, np.int64)
    # the shared inner corners: the slit's end columns (k = 0, K-1) of the two inner rows are one point
    # in the neutral face; they stay separate vertices but both follow the corner
    sk = Skin(pos, tris_a, np.zeros((len(pos), 3)), np.array(side), {}, {}, {}, np.array(is_free))
    sk.lip = {t: (np.array(v), np.array(k), np.array(f)) for t, (v, k, f) in lip.items()}
    sk.lid = {key: (np.array(v), np.array(u)) for key, (v, u) in lid.items()}
    sk.corner = {s: v for s, v in corner.items()}
    sk.colour = _colours(sk, contours)
    return sk


def _quad(tris, a, b, c, d):
    """Two triangles of the quad a-b (upper row, left to right in column order) c-d (lower row),
    wound counter-clockwise seen from outside."""
    if a != b:
        tris.append((a, c, b))
    if c != d:
        tris.append((b, c, d))


SKIN = np.array([0.93, 0.70, 0.55])
LIPS = np.array([0.74, 0.36, 0.38])
BROW = np.array([0.22, 0.15, 0.11])
HAIR = np.array([0.20, 0.13, 0.09])


def _colours(sk: Skin, contours) -> np.ndarray:
    x, y, z = sk.pos.T
    col = np.tile(SKIN, (len(x), 1))
    # lips: every lip-row vertex of the mouth columns
    for which in ("ul", "ll"):
        ids = sk.lip[which][0]
        col[ids] = LIPS
    for s, items in sk.corner.items():
        for vid, tag, f in items:
            col[vid] = SKIN + (LIPS - SKIN) * 0.5
    # brows: a band over each brow (the 2-D face's brow line)
    bx = np.array([b[0] for b in g.BROW])
    by = np.array([b[1] for b in g.BROW])
    front = z > CENTRE_Z + 20
    for s in (1, -1):
        xs = s * x
        line = np.interp(xs, bx, by)
        k = np.clip(1 - (np.abs(y - line) - 2.2) / 3.0, 0, 1) ** 1.5 * np.clip((xs - bx[0] + 3) / 4, 0, 1) \
            * np.clip((bx[-1] + 3 - xs) / 6, 0, 1) * front
        col += (BROW - col) * k[:, None]
    # hair: the top and back of the head, a soft edge over a few millimetres
    edge = 56 + 24 * np.clip(z / 60, -1, 1)                   # the hairline rises towards the forehead
    k = np.clip((y - edge) / 18, 0, 1)
    k = np.maximum(k, np.clip((CENTRE_Z - 20 - z) / 30, 0, 1) * np.clip((y + 55) / 25, 0, 1))
    k = k * k * (3 - 2 * k)                                   # a soft edge: the grid's steps do not show
    col += (HAIR - col) * k[:, None]
    return col
