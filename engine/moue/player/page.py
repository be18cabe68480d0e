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
import hashlib
import html
import json
import re
import zlib
from importlib import resources

import numpy as np

from moue.player.geometry import INSET, LAYERS, LIP_FILL, VIEW, geometry, lip_colour, profile_box

Q = 64.0        # coordinates are stored as round(mm * Q) in int16


CHUNK = 2048    # frames per block of the blob: the page of an hour is written with a flat memory


def _q(a: np.ndarray, scale: float) -> np.ndarray:
    return np.clip(np.rint(np.nan_to_num(a) * scale), -32767, 32767)


def _chunk_arrays(values: np.ndarray, palette: list) -> list[np.ndarray]:
    """The drawn arrays of frames ``values`` in the page's order (shapes, circles, lip colour index), each
    (frames, per-frame elements) int16; new lip colours are added to ``palette``."""
    geo = geometry(values)
    arrays = [_q(a, Q) for a in geo.shapes.values()] + [_q(c, Q) for c in geo.circles.values()]
    # lip colours per frame (the video's function, once per distinct protrusion): palette + index, the
    # palette growing in the order the colours first appear
    found, first_at, back = np.unique(geo.protrusion, return_index=True, return_inverse=True)
    index = np.empty(len(found), np.int64)
    for k in np.argsort(first_at).tolist():
        pair = (lip_colour(LIP_FILL[0], float(found[k])), lip_colour(LIP_FILL[1], float(found[k])))
        if pair not in palette:
            palette.append(pair)
        index[k] = palette.index(pair)
    arrays.append(index[back])
    m = len(values)
    return [a.reshape(m, -1).astype("<i2") for a in arrays]


def page_data(values: np.ndarray, fps: float, *, title: str, tiers: dict, faps: dict, curves: dict):
    """(data, blob): everything the page needs as JSON-able data, and the frames as a stream of base64
    text. The blob is the gzip (deterministic) of blocks of CHUNK frames; in a block every array is
    frame-major and stored as its difference to the previous frame (int16, wrapping), so what does not
    move costs nothing after compression. Frames are drawn block by block, so the memory to write an
    hour's page does not grow with its length (issue 29, RES4)."""
    values = np.asarray(values, dtype=float)
    F = len(values)
    fap_names, curve_names = list(faps), list(curves)
    probe = geometry(values[:1] if F else np.zeros((1, 68)))
    layout = [{"name": n, "points": int(a.shape[1])} for n, a in probe.shapes.items()]
    per = ([2 * x["points"] for x in layout] + [3] * len(probe.circles) + [1] + [1] * len(fap_names)
           + [1] * len(curve_names))
    palette: list = []
    data = {"title": title, "fps": fps, "frames": F, "view": list(VIEW), "inset": INSET,
            "profile_box": profile_box(), "q": Q, "layers": [list(x) for x in LAYERS], "shapes": layout,
            "circles": [{"name": n} for n in probe.circles], "lip_palette": palette, "faps": fap_names,
            "curves": curve_names, "tiers": tiers, "chunk": CHUNK, "per": per}

    def blocks():
        for a in range(0, F, CHUNK):
            b = min(F, a + CHUNK)
            arrays = _chunk_arrays(values[a:b], palette)
            arrays += [_q(np.asarray(faps[n])[a:b], 1.0).reshape(-1, 1).astype("<i2") for n in fap_names]
            arrays += [_q(np.asarray(curves[n])[a:b], 100.0).reshape(-1, 1).astype("<i2") for n in curve_names]
            for arr in arrays:
                d = arr.copy()
                d[1:] -= arr[:-1]                 # int16 arithmetic wraps; the page undoes it the same way
                yield d.tobytes()
    # the lip palette is complete only once every frame is drawn: the page has the blob before the data
    # block, and the data is written after it (render_page)
    return data, _base64(_gzip(blocks()))


def _gzip(chunks):
    """gzip of a stream of bytes (no file name, mtime 0: deterministic)."""
    z = zlib.compressobj(1, zlib.DEFLATED, 31)     # level 1: the differences compress well already
    for c in chunks:
        out = z.compress(c)
        if out:
            yield out
    yield z.flush()


def _base64(chunks):
    """base64 text of a stream of bytes, in pieces (whole 3-byte groups; the rest carried over)."""
    carry = b""
    for c in chunks:
        c = carry + c
        cut = len(c) - len(c) % 3
        carry = c[cut:]
        if cut:
            yield base64.b64encode(c[:cut]).decode("ascii")
    if carry:
        yield base64.b64encode(carry).decode("ascii")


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


def page(template: str, values: dict[str, str], streams: dict[str, object]):
    """The template with every ``@@NAME@@`` replaced by ``values[NAME]`` (already escaped for its place)
    or by the pieces of ``streams[NAME]`` (safe text: base64), in one pass, as a stream of text;
    ``CSP`` is filled here with the hashes of the template's own inline scripts."""
    scripts = _SCRIPT.findall(template)
    values = {**values, "CSP": " ".join(_hash(s) for s in scripts)}
    parts = _SLOT.split(template)            # text, slot, text, slot, ..., text
    unknown = set(parts[1::2]) - set(values) - set(streams)
    if unknown:
        raise ValueError(f"unfilled page slots: {sorted(unknown)}")
    for i, part in enumerate(parts):
        if i % 2 == 0:
            yield part
        elif part in streams:
            yield from streams[part]
        else:
            yield values[part]


def fill(template: str, values: dict[str, str]) -> str:
    """``page`` as one string (no streamed slots)."""
    return "".join(page(template, values, {}))


THREE_D = "<!-- moue 3-D -->"      # where the 3-D face's scripts and data go in player.html


def render_page(data: dict, blob, wav: bytes | None, three_d=None):
    """The page as a stream of text blocks: the data as an escaped JSON block, the frames (``blob``, base64
    pieces) and the audio (base64, in pieces) streamed into their elements. ``three_d``: the 3-D face's
    (data, GLB base64, frames base64) from moue.player.page3d, with three.js and its viewer as inline
    scripts (hashed into the CSP like the page's own)."""
    tpl = resources.files("moue.player").joinpath("player.html").read_text(encoding="utf-8")
    streams = {}
    if three_d is None:
        tpl = tpl.replace(THREE_D, "")
    else:
        from moue.player.three import bundle
        data3d, glb, frames = three_d
        viewer = resources.files("moue.player").joinpath("player3d.js").read_text(encoding="utf-8")
        tpl = tpl.replace(THREE_D, '<script id="glb" type="application/octet-stream">@@GLB@@</script>\n'
                          '<script id="frames3d" type="application/octet-stream">@@FRAMES@@</script>\n'
                          '<script id="data3d" type="application/json">@@DATATHREE@@</script>\n'
                          f"<script>{bundle()}</script>\n<script>{viewer}</script>")
        streams = {"GLB": iter([glb]), "FRAMES": frames, "DATATHREE": iter([json_block(data3d)])}

    def audio():
        if wav is None:
            return
        yield '<audio id="audio" preload="auto" src="data:audio/wav;base64,'
        step = 3 << 20
        for k in range(0, len(wav), step):
            yield base64.b64encode(wav[k:k + step]).decode("ascii")
        yield '"></audio>'
    def data_block():
        yield json_block(data)               # when reached: after the blob, whose frames fill the palette
    return page(tpl, {"TITLE": html.escape(str(data["title"]), quote=True)},
                {"AUDIO": audio(), "BLOB": blob, "DATA": data_block(), **streams})
