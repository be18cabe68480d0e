"""Draw the geometry of a frame (moue.player.geometry) into an RGB image with Pillow: the renderer behind
`moue render` (MP4, WebM, GIF) and `moue preview`. The page (moue.player.page) draws the same shapes,
in the same order, with the browser's canvas."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from moue.player.geometry import INSET, LAYERS, VIEW, Geometry, lip_colour, profile_box

BACKGROUND = (236, 238, 242)
SS = 2                # supersampling factor (antialiasing)


def _rgb(hex_colour: str) -> tuple[int, int, int]:
    return tuple(int(hex_colour[i:i + 2], 16) for i in (1, 3, 5))


class Painter:
    """Maps mm to pixels for an image ``width`` pixels wide (the face plus the profile inset)."""

    def __init__(self, width: int, profile: bool = True):
        x0, y0, x1, y1 = VIEW
        self.profile = profile                           # the side view of the lips, right of the face
        self.scale = width / (x1 - x0 + (INSET if profile else 0))      # px per mm
        self.width = int(width) // 2 * 2                 # even sizes: video encoders need them
        self.height = int(round((y1 - y0) * self.scale)) // 2 * 2

    def px(self, pts: np.ndarray, k: int = SS) -> list[tuple[float, float]]:
        x0, _, _, y1 = VIEW
        s = self.scale * k
        return [(float((x - x0) * s), float((y1 - y) * s)) for x, y in pts]

    def frame(self, geo: Geometry, f: int, caption: str = "") -> Image.Image:
        W, H = self.width * SS, self.height * SS
        img = Image.new("RGB", (W, H), BACKGROUND)
        draw = ImageDraw.Draw(img)
        lw = max(1, int(round(0.7 * self.scale * SS)))
        clips: dict[str, tuple] = {}

        def clip_of(name: str):
            """The clip polygon's box and mask (drawing inside a clip touches only that box)."""
            if name not in clips:
                pts = self.px(geo.shapes[name][f])
                xs, ys = [p[0] for p in pts], [p[1] for p in pts]
                box = (max(0, int(min(xs)) - 1), max(0, int(min(ys)) - 1),
                       min(W, int(max(xs)) + 2), min(H, int(max(ys)) + 2))
                if box[2] <= box[0] or box[3] <= box[1]:
                    clips[name] = None
                else:
                    m = Image.new("L", (box[2] - box[0], box[3] - box[1]), 0)
                    ImageDraw.Draw(m).polygon([(x - box[0], y - box[1]) for x, y in pts], fill=255)
                    clips[name] = (box, m)
            return clips[name]

        def clipped(clip: str, paint) -> None:
            c = clip_of(clip)
            if c is None:
                return
            box, m = c
            region = img.crop(box)
            paint(ImageDraw.Draw(region), box[0], box[1])
            img.paste(region, box[:2], m)

        for name, kind, fill, stroke in LAYERS:
            if kind == "iris":
                x, y, r = geo.circles[name][f]
                (cx, cy), = self.px(np.array([[x, y]]))
                rr = r * self.scale * SS
                clipped(name.split()[0] + " eye",
                        lambda d, ox, oy: d.ellipse((cx - rr - ox, cy - rr - oy, cx + rr - ox, cy + rr - oy),
                                                    fill=_rgb(fill)))
                continue
            pts = self.px(geo.shapes[name][f])
            if kind == "teeth":
                clipped("mouth", lambda d, ox, oy: d.polygon([(x - ox, y - oy) for x, y in pts], fill=_rgb(fill)))
            elif kind == "fill":
                if name in ("upper lip", "lower lip"):
                    fill = lip_colour(fill, float(geo.protrusion[f]))
                draw.polygon(pts, fill=_rgb(fill))
                if stroke:
                    draw.line(pts + pts[:1], fill=_rgb(stroke), width=lw, joint="curve")
            else:
                draw.line(pts, fill=_rgb(stroke), width=lw, joint="curve")
        if self.profile:
            self._profile(draw, geo, f, lw)
        img = img.reduce(SS)
        if caption:
            ImageDraw.Draw(img).text((6, 4), caption, fill=(40, 40, 48))
        return img

    def _profile(self, draw: ImageDraw.ImageDraw, geo: Geometry, f: int, lw: int) -> None:
        """The side view of the lips (protrusion) in the inset on the right: forward = to the right."""
        (bx0, by0), (bx1, by1) = self.px(np.array(profile_box()))
        draw.rectangle((bx0, by0, bx1, by1), fill=(248, 248, 250), outline=(190, 192, 200), width=lw)
        poly = self.px(geo.shapes["profile"][f])
        draw.polygon(poly, fill=_rgb("#f1c7a3"))
        draw.line(poly[:len(poly) - 2], fill=_rgb("#b9876b"), width=lw, joint="curve")
        lips = self.px(geo.shapes["profile lips"][f])
        draw.line(lips, fill=_rgb(lip_colour("#c4636a", float(geo.protrusion[f]))), width=3 * lw, joint="curve")
        ref = self.px(geo.shapes["profile rest"][f])
        draw.line(ref, fill=(150, 156, 172), width=max(1, lw // 2))       # where the neutral lips are
