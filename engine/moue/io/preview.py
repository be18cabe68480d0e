"""`moue preview`: look at a FAP stream without a 3D player: a schematic 2D face (lip contours, jaw,
brows, eyelids) drawn from the FAP values of every frame, as a contact sheet (PNG/SVG) or an animated
GIF. It reads any .fap file (moue's or Greta's), so it also shows what another tool produced.

Geometry (schematic, not a face model): the neutral mouth is 1 unit wide; FAPU = the neutral face's
reference distance / 1024 (MW = mouth width 1.0, MNS = mouth-nose 0.45, ENS = eye-nose 0.5, ES = eye
separation 1.2, IRISD = 0.12); each FAP moves its feature point in its MPEG-4 direction (formats.md §4).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

MW, MNS, ENS, ES, IRISD = 1.0 / 1024, 0.45 / 1024, 0.5 / 1024, 1.2 / 1024, 0.12 / 1024


def _f(v: np.ndarray, n: int) -> float:
    return float(v[n - 1])


def contours(v: np.ndarray) -> dict[str, np.ndarray]:
    """Polylines (x, y) of the schematic face for one frame of 68 FAP values."""
    jaw = _f(v, 3) * MNS
    lo = -jaw * 0.6                               # the lower lip rides on the jaw

    def lip(up_mid, up_l, up_r, lo_mid, lo_l, lo_r, st_l, st_r, cr_l, cr_r, thick):
        xl, xr = -0.5 - _f(v, st_l) * MW, 0.5 + _f(v, st_r) * MW
        yl, yr = _f(v, cr_l) * MNS + lo * 0.5, _f(v, cr_r) * MNS + lo * 0.5
        upper = [(xl, yl), (-0.25, thick - _f(v, up_l) * MNS), (0, thick - _f(v, up_mid) * MNS),
                 (0.25, thick - _f(v, up_r) * MNS), (xr, yr)]
        lower = [(xr, yr), (0.25, -thick + _f(v, lo_r) * MNS + lo), (0, -thick + _f(v, lo_mid) * MNS + lo),
                 (-0.25, -thick + _f(v, lo_l) * MNS + lo), (xl, yl)]
        return np.array(upper + lower)

    out = {
        "inner lips": lip(4, 8, 9, 5, 10, 11, 6, 7, 12, 13, 0.0),
        "outer lips": lip(51, 55, 56, 52, 57, 58, 53, 54, 59, 60, 0.12),
        "chin": np.array([(-0.45, -0.75 - jaw), (0, -0.85 - jaw), (0.45, -0.75 - jaw)]),
    }
    for side, sx, brows, lid_t, lid_b in (("left", -1, (31, 33, 35), 19, 21), ("right", 1, (32, 34, 36), 20, 22)):
        xs = [sx * 0.35, sx * 0.6, sx * 0.85]
        out[f"{side} brow"] = np.array([(x, 1.55 + _f(v, b) * ENS) for x, b in zip(xs, brows)])
        cx, cy, r = sx * 0.6, 1.2, 0.12
        t = np.linspace(0, np.pi, 12)
        k_top = np.clip(1 - _f(v, lid_t) * IRISD / r, -1, 1)      # closing moves the upper lid down
        k_bot = np.clip(1 - _f(v, lid_b) * IRISD / r, -1, 1)      # and the lower lid up
        upper = np.c_[cx + 1.4 * r * np.cos(t), cy + k_top * r * np.sin(t)]
        lower = np.c_[cx + 1.4 * r * np.cos(t[::-1]), cy - k_bot * r * np.sin(t[::-1])]
        out[f"{side} eye"] = np.concatenate([upper, lower])
    return out


def _draw(ax, v: np.ndarray, label: str) -> None:
    for name, pts in contours(v).items():
        closed = "lips" in name or "eye" in name
        p = np.vstack([pts, pts[:1]]) if closed else pts
        ax.plot(p[:, 0], p[:, 1], color="tab:red" if "lips" in name else "0.2", linewidth=1.2)
    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.3, 1.9)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title(label, fontsize=8)


def preview(values: np.ndarray, fps: float, out: Path, every: int = 1, columns: int = 8) -> bytes:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frames = list(range(0, len(values), max(1, every)))
    suffix = Path(out).suffix.lower()
    buf = io.BytesIO()
    if suffix == ".gif":
        from PIL import Image
        images = []
        fig, ax = plt.subplots(figsize=(2.4, 3.0), dpi=60)
        for f in frames:
            ax.clear()
            _draw(ax, values[f], f"frame {f}  {f / fps:.2f} s")
            fig.canvas.draw()
            images.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())[:, :, :3]).convert("P"))
        plt.close(fig)
        images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                       duration=int(round(1000 * max(1, every) / fps)), loop=0)
        return buf.getvalue()
    rows = (len(frames) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(columns * 1.3, rows * 1.7), dpi=90, squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for ax, f in zip(axes.ravel(), frames):
        _draw(ax, values[f], f"{f / fps:.2f} s")
    fig.tight_layout()
    fig.savefig(buf, format="svg" if suffix == ".svg" else "png",
                metadata={"Date": None} if suffix == ".svg" else {"Software": "moue"})
    plt.close(fig)
    return buf.getvalue()
