"""Writers of the avatar formats (docs/sources.md#avatar-formats, docs/avatars.md). Each takes an `Avatar` (what
moue.targets.compute found for an animation) and returns the file's text."""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from moue.errors import NOWHERE
from moue.targets.formats import FORMAT_EXTENSIONS
from moue.targets.names import ARKIT, LIVELINK, LIVELINK_ROTATIONS, OCULUS
from moue.targets.names import RHUBARB as SHAPES


def escape(text: str) -> str:
    """XML character data: & < > escaped (xml.sax.saxutils.escape, without its urllib import: 60 ms)."""
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


@dataclass
class Avatar:
    fps: float
    weights: np.ndarray             # (F, 52) ARKit order
    rotations: np.ndarray           # (F, 9) radians, Live Link order
    cues: object                    # moue.targets.compute.CueTrack, contiguous from 0 to duration
    visemes: np.ndarray             # (F, 15) Oculus weights
    cue_kb: object                  # the Cues model (names of the other targets)
    duration: float
    text: str = ""
    words: list = field(default_factory=list)      # (text, start s, end s, char_start, char_end)
    sound: str = ""

    @property
    def n_frames(self) -> int:
        return len(self.weights)


def _timecode(f: int, fps: float) -> str:
    """Live Link Face's HH:MM:SS:FF.fff (frame within the second, then the fraction of a frame)."""
    whole = abs(fps - round(fps)) < 1e-9
    if whole:
        sec, fr = divmod(f, int(round(fps)))
        frac = 0.0
    else:
        t = f / fps
        sec = int(t)
        fr_f = (t - sec) * fps
        fr, frac = int(fr_f), fr_f - int(fr_f)
    h, rem = divmod(sec, 3600)
    m, s = divmod(rem, 60)
    return f"{h:02d}:{m:02d}:{s:02d}:{fr:02d}.{int(round(frac * 1000)):03d}"


def livelink(a: Avatar) -> str:
    """Live Link Face CSV: Timecode, BlendShapeCount (61), the 52 shapes, the 9 rotations; a row a frame."""
    from moue.io.fastfmt import float_rows
    head = ",".join(["Timecode", "BlendShapeCount", *LIVELINK, *LIVELINK_ROTATIONS])
    codes = _timecodes(a.n_frames, a.fps, ",61,")
    body = float_rows([a.weights, a.rotations], [4, 6], ",", row_start=codes)
    return head + "\n" + body.decode()


def _timecodes(n: int, fps: float, after: str) -> np.ndarray:
    """(n, k) uint8: the timecode of each frame, then ``after`` (NUL-padded on the left where the texts
    differ in length)."""
    if abs(fps - round(fps)) < 1e-9 and 0 < round(fps) <= 100 and n and (n - 1) // round(fps) < 100 * 3600:
        per = int(round(fps))                # whole frame rates (under 100 h): the digits by arithmetic
        f = np.arange(n)
        sec, fr = f // per, f % per
        fields = [sec // 3600, sec // 60 % 60, sec % 60, fr]
        out = np.empty((n, 15 + len(after)), np.uint8)
        for k, x in enumerate(fields):
            out[:, 3 * k] = 48 + x // 10 % 10
            out[:, 3 * k + 1] = 48 + x % 10
            out[:, 3 * k + 2] = ord(":")
        out[:, 11] = ord(".")
        out[:, 12:15] = ord("0")
        out[:, 15:] = np.frombuffer(after.encode(), np.uint8)
        return out
    texts = [(_timecode(f, fps) + after).encode() for f in range(n)]
    width = max((len(t) for t in texts), default=0)
    return np.frombuffer(b"".join(t.rjust(width, b"\0") for t in texts), np.uint8).reshape(n, width)


def _json_rows(m: np.ndarray, decimals: int) -> str:
    """A matrix as a JSON array of arrays (numbers written once per distinct value)."""
    from moue.io.fastfmt import float_rows
    if len(m) == 0:
        return "[]"
    return "[" + float_rows(m, decimals, ",", row_start=b"[", row_end=b"],").decode()[:-1] + "]"


def arkit_json(a: Avatar) -> str:
    head = {"format": "moue-arkit", "version": 1, "fps": a.fps, "frames": a.n_frames,
            "duration": round(a.duration, 4), "names": list(ARKIT),
            "units": "blendshape weights 0..1; rotations in radians (MPEG-4 signs)",
            "rotation_names": list(LIVELINK_ROTATIONS)}
    text = json.dumps(head, separators=(",", ":"))[:-1]
    return text + ',"weights":' + _json_rows(a.weights, 4) + ',"rotations":' + _json_rows(a.rotations, 6) + "}\n"


def _ms(t: float) -> int:
    return int(round(t * 1000))


def _ms_all(t: np.ndarray) -> list[int]:
    """_ms of every time (rounded half to even, as round() does)."""
    return np.rint(np.asarray(t) * 1000).astype(np.int64).tolist()


def talkinghead(a: Avatar) -> str:
    """The object TalkingHead's speakAudio takes (without the audio, which the page adds)."""
    th = a.cue_kb.talkinghead
    mouth = a.cue_kb.talkinghead_mouth             # one track moves the mouth (cues.yaml talkinghead_mouth)
    names = [th.get(v) for v in OCULUS]
    used = [k for k in range(len(ARKIT)) if a.weights[:, k].any()
            and (mouth != "visemes" or not ARKIT[k].startswith(("jaw", "mouth", "tongue")))]
    w0, w1 = [w[1] for w in a.words], [w[2] for w in a.words]
    c0, c1 = np.array(_ms_all(a.cues.start)), np.array(_ms_all(a.cues.end))
    wt = np.array(_ms_all(w0), dtype=np.int64)
    cues = mouth != "blendshapes"
    # TalkingHead's animFactory places value k at the sum of dt[0..k]: dt[0] = 0 puts frame k at k x dt
    # (with every dt equal it played one frame late: 40 ms at 25 fps)
    dt = [0.0] + [round(1000 / a.fps, 3)] * (a.n_frames - 1) if a.n_frames else []
    doc = {"words": [w[0] for w in a.words], "wtimes": wt.tolist(),
           "wdurations": (np.array(_ms_all(w1), dtype=np.int64) - wt).tolist(),
           "visemes": [names[i] for i in a.cues.viseme.tolist()] if cues else [], "vtimes": c0.tolist() if cues else [],
           "vdurations": (c1 - c0).tolist() if cues else [],
           "anim": {"name": "moue", "dt": dt}}
    text = json.dumps(doc, separators=(",", ":"), ensure_ascii=False)[:-2]      # open the anim object again
    vs = ",".join(f'"{ARKIT[k]}":' + _json_rows(a.weights[:, k][None, :], 4)[1:-1] for k in used)
    return text + ',"vs":{' + vs + "}}}\n"


def oculus(a: Avatar) -> str:
    doc = {"format": "moue-oculus-visemes", "version": 1, "fps": a.fps, "frames": a.n_frames,
           "visemes": list(OCULUS)}
    c = a.cues
    cues = ",".join(f'{{"start":{round(s, 4)!r},"end":{round(e, 4)!r},"viseme":"{OCULUS[v]}"}}'
                    for s, e, v in zip(c.start.tolist(), c.end.tolist(), c.viseme.tolist()))
    return (json.dumps(doc, separators=(",", ":"))[:-1] + ',"cues":[' + cues + '],"weights":'
            + _json_rows(a.visemes, 3) + "}\n")


def _centis(a: Avatar) -> list[tuple[str, str, str]]:
    """Rhubarb's cues at its 2-decimal times, still contiguous (a cue rounded to nothing is dropped)."""
    out = []
    c = a.cues
    for start, end, k in zip(c.start.tolist(), c.end.tolist(), c.shape.tolist()):
        shape = SHAPES[k]
        s, e = f"{start:.2f}", f"{end:.2f}"
        if out:
            s = out[-1][1]
        if out and shape == out[-1][2]:                  # the same mouth: one cue
            out[-1] = (out[-1][0], e, shape)
        elif float(e) > float(s):
            out.append((s, e, shape))
        elif out:
            out[-1] = (out[-1][0], e, out[-1][2])
    return out


def rhubarb_json(a: Avatar) -> str:
    body = ",\n    ".join(f'{{"start": {s}, "end": {e}, "value": "{v}"}}' for s, e, v in _centis(a))
    return ('{\n  "metadata": {\n    "soundFile": ' + json.dumps(a.sound) + ',\n    "duration": '
            + f"{a.duration:.2f}" + '\n  },\n  "mouthCues": [\n    ' + body + "\n  ]\n}\n")


def rhubarb_tsv(a: Avatar) -> str:
    cues = _centis(a)
    lines = [f"{s}\t{v}" for s, _, v in cues]
    if cues:
        lines.append(f"{cues[-1][1]}\tX")
    return "\n".join(lines) + "\n"


def rhubarb_xml(a: Avatar) -> str:
    lines = ['<?xml version="1.0" encoding="utf-8"?>', "<rhubarbResult>", "  <metadata>",
             f"    <soundFile>{escape(a.sound)}</soundFile>", f"    <duration>{a.duration:.2f}</duration>",
             "  </metadata>", "  <mouthCues>"]
    lines += [f'    <mouthCue start="{s}" end="{e}">{v}</mouthCue>' for s, e, v in _centis(a)]
    lines += ["  </mouthCues>", "</rhubarbResult>"]
    return "\n".join(lines) + "\n"


def moho(a: Avatar, dat_fps: float = 24.0) -> str:
    """Moho switch data: MohoSwitch1, then FRAME SHAPE lines (frames from 1, Preston Blair names)."""
    pb = a.cue_kb.preston_blair
    lines = ["MohoSwitch1"]
    last = None
    c = a.cues
    for start, k in zip(c.start.tolist(), c.shape.tolist()):
        shape = SHAPES[k]
        frame = int(round(start * dat_fps)) + 1
        if last is not None and frame <= last[0]:
            lines[-1] = f"{last[0]} {pb[shape]}"            # two cues on one frame: the later one shows
            last = (last[0], shape)
            continue
        lines.append(f"{frame} {pb[shape]}")
        last = (frame, shape)
    return "\n".join(lines) + "\n"


def _utf8_offsets(text: str) -> np.ndarray:
    """The UTF-8 byte offset of every character position of ``text`` (len + 1 entries)."""
    cp = np.frombuffer(text.encode("utf-32-le"), np.uint32)
    size = 1 + (cp >= 0x80).astype(np.int64) + (cp >= 0x800) + (cp >= 0x10000)
    return np.r_[0, np.cumsum(size)]


def polly(a: Avatar) -> str:
    """Amazon Polly speech marks: JSON lines of word marks (UTF-8 byte offsets) and viseme marks (ms),
    in time order (a word before the viseme starting with it)."""
    at = _utf8_offsets(a.text).tolist()
    wt = _ms_all([w[1] for w in a.words])
    quote = json.encoder.encode_basestring                 # what json.dumps(ensure_ascii=False) quotes with
    words = [f'{{"time":{t},"type":"word","start":{at[c0]},"end":{at[c1]},"value":{quote(text)}}}'
             for (text, _, _, c0, c1), t in zip(a.words, wt)]
    value = [json.dumps(a.cue_kb.polly.get(v), ensure_ascii=False) for v in OCULUS]
    vt = _ms_all(a.cues.start)
    visemes = [f'{{"time":{t},"type":"viseme","value":{value[v]}}}' for t, v in zip(vt, a.cues.viseme.tolist())]
    times = np.array(wt + vt, np.int64)
    kinds = np.r_[np.zeros(len(words), np.int64), np.ones(len(visemes), np.int64)]
    lines = words + visemes
    return "".join(lines[i] + "\n" for i in np.lexsort((kinds, times)).tolist())


# format -> (the extensions it may be written with, the writer)
FORMATS = {name: (FORMAT_EXTENSIONS[name], fn) for name, fn in (
    ("livelink", livelink), ("arkit", arkit_json), ("talkinghead", talkinghead), ("oculus", oculus),
    ("rhubarb", None), ("moho", moho), ("polly", polly))}
RHUBARB = {".json": rhubarb_json, ".tsv": rhubarb_tsv, ".xml": rhubarb_xml}


def read_livelink(text: str, path: str, fps: float):
    """(weights (F, 52) in ARKit order, rotations (F, 9)) of a Live Link Face CSV (the app's recordings,
    or moue's): the columns are found by name, so their order does not matter."""
    from moue.errors import MoueError, Problem
    lines = text.splitlines()
    if not lines or not lines[0].startswith("Timecode"):
        raise MoueError(Problem(path, 1, 1, "IN002", "not a Live Link Face CSV: the header must start with "
                                "'Timecode,BlendShapeCount,'"))
    head = lines[0].split(",")
    missing = [n for n in LIVELINK if n not in head]
    if missing:
        raise MoueError(Problem(path, NOWHERE, 0, "IN002", f"the header has no column {missing[0]}"
                                + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else "")))
    cols = [head.index(n) for n in LIVELINK]
    rcols = [head.index(n) if n in head else None for n in LIVELINK_ROTATIONS]
    weights, rots = [], []
    for k, line in enumerate(lines[1:], 2):
        if not line.strip():
            continue
        cells = line.split(",")
        try:
            row = [float(cells[c]) for c in cols]
            rot = [float(cells[c]) if c is not None else 0.0 for c in rcols]
        except (IndexError, ValueError):
            raise MoueError(Problem(path, k, 1, "IN002", f"expected {len(head)} numbers after the timecode")) from None
        if not all(np.isfinite(row + rot)):
            raise MoueError(Problem(path, k, 1, "IN002", "a value is not a finite number"))
        weights.append(row)
        rots.append(rot)
    if not weights:
        raise MoueError(Problem(path, NOWHERE, 0, "IN001", "no frames"))
    return np.clip(np.array(weights), 0, 1), np.array(rots)
