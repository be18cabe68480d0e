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
import hashlib
import html
import json
import re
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


# One placeholder syntax, filled in one pass (a value is never scanned for another placeholder), each
# value made safe for its context by one function: markup text (html.escape), or a JSON block whose
# ``<``, ``>`` and ``&`` are JSON escapes, so no data can close the block or open a comment or a tag
# (issue 29, SEC1 and SEC3). The page's script runs by its hash: the CSP has no 'unsafe-inline' for
# scripts, so markup that somehow got in could not run a handler either.
_SLOT = re.compile(r"@@([A-Z]+)@@")
_SCRIPT = re.compile(r"<script>(.*?)</script>", re.S)


def json_block(data) -> str:
    """JSON that can sit inside ``<script type="application/json">`` whatever its strings hold."""
    text = json.dumps(data, separators=(",", ":"), ensure_ascii=True, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def _hash(source: str) -> str:
    return "'sha256-" + base64.b64encode(hashlib.sha256(source.encode("utf-8")).digest()).decode("ascii") + "'"


def fill(template: str, values: dict[str, str]) -> str:
    """The template with every ``@@NAME@@`` replaced by ``values[NAME]`` (already escaped for its place),
    in one pass; ``CSP`` is filled here with the hashes of the template's own inline scripts."""
    scripts = _SCRIPT.findall(template)
    values = {**values, "CSP": " ".join(_hash(s) for s in scripts)}
    unknown = set(_SLOT.findall(template)) - set(values)
    if unknown:
        raise ValueError(f"unfilled page slots: {sorted(unknown)}")
    return _SLOT.sub(lambda m: values[m.group(1)], template)


def render_page(data: dict, wav: bytes | None) -> str:
    tpl = resources.files("moue.player").joinpath("player.html").read_text(encoding="utf-8")
    audio = ""
    if wav is not None:
        audio = f'<audio id="audio" preload="auto" src="data:audio/wav;base64,{base64.b64encode(wav).decode()}"></audio>'
    return fill(tpl, {"TITLE": html.escape(str(data["title"]), quote=True), "AUDIO": audio,
                      "DATA": json_block(data)})
