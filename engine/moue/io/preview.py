"""`moue preview`: look at a FAP stream as a contact sheet (PNG, SVG) or an animated GIF, drawn with the
face of moue.player (the same geometry as `moue view` and `moue render`). It reads any .fap file (moue's
or Greta's), so it also shows what another tool produced."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from moue.player.geometry import INSET, LAYERS, VIEW, geometry, lip_colour


def preview(values: np.ndarray, fps: float, out: Path, every: int = 1, columns: int = 8) -> bytes:
    frames = list(range(0, len(values), max(1, every)))
    geo = geometry(values)
    suffix = Path(out).suffix.lower()
    if suffix == ".svg":
        return _svg(geo, frames, fps, columns)               # no Pillow needed
    from moue.player.raster import Painter
    buf = io.BytesIO()
    if suffix == ".gif":
        painter = Painter(200)
        images = [painter.frame(geo, f, f"{f / fps:.2f} s").convert("P", palette=1, colors=96) for f in frames]
        images[0].save(buf, format="GIF", save_all=True, append_images=images[1:], loop=0,
                       duration=max(20, int(round(1000 * max(1, every) / fps / 10)) * 10))
        return buf.getvalue()
    from PIL import Image
    painter = Painter(150)
    tiles = [painter.frame(geo, f, f"{f / fps:.2f} s") for f in frames]
    rows = (len(tiles) + columns - 1) // columns
    w, h = tiles[0].size
    sheet = Image.new("RGB", (w * min(columns, len(tiles)), h * rows), (255, 255, 255))
    for k, tile in enumerate(tiles):
        sheet.paste(tile, ((k % columns) * w, (k // columns) * h))
    sheet.save(buf, format="PNG")
    return buf.getvalue()


def _svg(geo, frames: list[int], fps: float, columns: int) -> bytes:
    """The contact sheet as SVG: the same layers, as paths (the profile inset is left out)."""
    x0, y0, x1, y1 = VIEW
    w, h = x1 - x0 + INSET, y1 - y0
    rows = (len(frames) + columns - 1) // columns
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w * columns:.0f} {h * rows:.0f}">']
    for k, f in enumerate(frames):
        ox, oy = (k % columns) * w - x0, (k // columns) * h + y1
        out.append(f'<g transform="translate({ox:.1f},{oy:.1f}) scale(1,-1)">')
        for name, kind, fill, stroke in LAYERS:
            if kind == "iris":
                x, y, r = geo.circles[name][f]
                out.append(f'<circle cx="{x:.2f}" cy="{y:.2f}" r="{r:.2f}" fill="{fill}"/>')
                continue
            d = "M" + " L".join(f"{x:.2f},{y:.2f}" for x, y in geo.shapes[name][f])
            if name in ("upper lip", "lower lip"):
                fill = lip_colour(fill, float(geo.protrusion[f]))
            if kind in ("fill", "teeth"):
                out.append(f'<path d="{d} Z" fill="{fill}"' + (f' stroke="{stroke}" stroke-width="0.7"/>'
                                                                if stroke else "/>"))
            else:
                out.append(f'<path d="{d}" fill="none" stroke="{stroke}" stroke-width="0.7"/>')
        out.append(f'</g><text x="{(k % columns) * w + 4:.0f}" y="{(k // columns) * h + 12:.0f}" '
                   f'font-size="10">{f / fps:.2f} s</text>')
    out.append("</svg>\n")
    return "\n".join(out).encode()
