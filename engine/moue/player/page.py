"""`moue view`: one self-contained HTML page (no network, no CDN; opens from disk) that plays an
animation with its audio: the face drawn from moue.player.geometry, play/pause, a scrub bar, speed
0.25-1x, frame stepping, and below the face a Praat-like stack of tiers (words, phonemes, APML tags,
each expression's onset/apex/offset, the seven lip curves, one chosen FAP) with a cursor; a click on a
tier jumps there. ``#t=1.23`` opens the page paused at that time.

The page follows ``audio.currentTime`` when there is audio (so sound and face never drift), a clock at
real speed otherwise. The shapes of every frame are computed here, in Python, by the same geometry the
video renderer draws: the page only draws them. They travel as gzip-compressed int16 arrays (1/64 mm),
decoded by the browser's own DecompressionStream.
"""

from __future__ import annotations

import base64
import gzip
import html
import json
from importlib import resources

import numpy as np

from moue.player.geometry import INSET, LAYERS, LIP_FILL, VIEW, Geometry, lip_colour, profile_box

Q = 64.0        # coordinates are stored as round(mm * Q) in int16


def _blob(arrays: list[np.ndarray]) -> tuple[str, list[int]]:
    """One gzip (mtime 0: deterministic) of int16 arrays; returns base64 and each array's length."""
    parts = [np.ascontiguousarray(a, dtype="<i2") for a in arrays]
    raw = b"".join(p.tobytes() for p in parts)
    return base64.b64encode(gzip.compress(raw, 6, mtime=0)).decode("ascii"), [int(p.size) for p in parts]


def _q(a: np.ndarray, scale: float) -> np.ndarray:
    return np.clip(np.rint(np.nan_to_num(a) * scale), -32767, 32767)


def page_data(geo: Geometry, fps: float, *, title: str, tiers: dict, faps: dict, curves: dict) -> dict:
    """Everything the page needs, as JSON-able data plus one compressed blob."""
    shape_names = [n for n in geo.shapes]
    arrays, layout = [], []
    for name in shape_names:
        a = geo.shapes[name]                                    # (F, n, 2)
        arrays.append(_q(a, Q))
        layout.append({"name": name, "points": int(a.shape[1])})
    circles = [{"name": n} for n in geo.circles]
    arrays += [_q(geo.circles[n], Q) for n in geo.circles]
    # lip colours per frame (the same function as the video's): a palette and an index per frame
    palette, index = [], []
    for p in geo.protrusion.tolist():
        pair = (lip_colour(LIP_FILL[0], p), lip_colour(LIP_FILL[1], p))
        if pair not in palette:
            palette.append(pair)
        index.append(palette.index(pair))
    arrays.append(np.array(index))
    fap_names = list(faps)
    arrays += [_q(faps[n], 1.0) for n in fap_names]
    curve_names = list(curves)
    arrays += [_q(curves[n], 100.0) for n in curve_names]
    blob, sizes = _blob(arrays)
    return {"title": title, "fps": fps, "frames": geo.n_frames, "view": list(VIEW), "inset": INSET,
            "profile_box": profile_box(), "q": Q, "layers": [list(x) for x in LAYERS], "shapes": layout,
            "circles": circles, "lip_palette": palette, "faps": fap_names, "curves": curve_names,
            "tiers": tiers, "sizes": sizes, "blob": blob}


def render_page(data: dict, wav: bytes | None) -> str:
    tpl = resources.files("moue.player").joinpath("player.html").read_text(encoding="utf-8")
    audio = ""
    if wav is not None:
        audio = f'<audio id="audio" preload="auto" src="data:audio/wav;base64,{base64.b64encode(wav).decode()}"></audio>'
    payload = json.dumps(data, separators=(",", ":"), ensure_ascii=True).replace("</", "<\\/")
    return (tpl.replace("@@TITLE@@", html.escape(data["title"]))
               .replace("@@AUDIO@@", audio)
               .replace("@@DATA@@", payload))
