"""What `moue view` and `moue render` show: the FAP frames of an animation (or of any .fap file), its
tiers (words, phonemes, APML tags, the tags' expressions, the style's behaviours), its lip curves and its
audio."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem


@dataclass
class Show:
    title: str
    fps: float
    values: np.ndarray                       # (F, 68) FAPU
    used: list[int]
    wav: Optional[bytes] = None
    tiers: dict = field(default_factory=lambda: {"words": [], "phones": [], "tags": [], "expressions": []})
    curves: dict = field(default_factory=dict)    # lip parameter -> (F,) mm

    @property
    def n_frames(self) -> int:
        return len(self.values)

    @property
    def duration(self) -> float:
        return (self.n_frames - 1) / self.fps if self.n_frames else 0.0

    def caption(self, f: int) -> str:
        t = f / self.fps
        ph = next((p[0] for p in self.tiers["phones"] if p[1] <= t < p[2]), "")
        wd = next((w[0] for w in self.tiers["words"] if w[1] <= t < w[2]), "")
        return f"{t:6.2f} s  {wd}  /{ph}/" if ph else f"{t:6.2f} s"


def from_result(result, doc=None, wav: Optional[bytes] = None, title: str = "") -> Show:
    from moue.kb.model.names import PARAMS
    utt, fps = result.utt, result.fps
    r4 = lambda x: round(float(x), 4)                                     # noqa: E731
    tiers = {"words": [[w.text, r4(utt.phones[w.first_phone].start), r4(utt.phones[w.last_phone].end)]
                       for w in utt.words],
             "phones": [[p.symbol, r4(p.start), r4(p.end)] for p in utt.phones],
             "tags": [], "expressions": []}
    if doc is not None:
        from moue.apml.timing import tag_times
        t0, t1 = tag_times(utt, doc.tags)
        for tag, a, b in zip(doc.tags, t0.tolist(), t1.tolist()):
            attrs = " ".join(f"{k}={v}" for k, v in tag.attrs.items())
            tiers["tags"].append([f"{tag.name} {attrs}".strip(), r4(a), r4(b), min(tag.depth, 3)])
    tiers["behaviour"] = []
    for i in result.instances:
        a = i.start / fps
        if i.rule is not None:          # a style's blink, gaze shift or nod: its own tier (issue 34 item 6)
            tiers["behaviour"].append([i.meaning, r4(a), r4(i.end / fps)])
            continue
        tiers["expressions"].append([i.meaning, r4(a), r4(a + i.onset / fps), r4(a + (i.onset + i.apex) / fps),
                                     r4(i.end / fps), round(i.intensity, 3)])
    curves = {}
    if result.lips is not None and getattr(result.lips, "curves", None) is not None:
        curves = {p: result.lips.curves[:, k] for k, p in enumerate(PARAMS)}
    return Show(title or Path(result.source or "moue").name, fps, result.values, result.used, wav, tiers, curves)


TIMELINES = (".fap", ".json", ".csv")


def from_file(path: Path, wav: Optional[bytes] = None) -> Show:
    """A .fap stream (moue's or Greta's), or moue's own JSON / CSV timeline."""
    from moue.io.fapfile import read_fap
    from moue.speech.timing import read_text
    if Path(path).suffix.lower() in (".json", ".csv"):
        from moue.io.timeline import read_timeline
        fps, values, tiers = read_timeline(path, read_text(path))
        _check_stream(str(path), fps, len(values))
        used = [k + 1 for k in np.flatnonzero(np.abs(values).sum(axis=0) > 0).tolist()]
        return Show(Path(path).name, fps, values, used, wav, tiers)
    stream = read_fap(read_text(path), str(path))
    _check_stream(str(path), float(stream.fps), len(stream.values))
    used = [k + 1 for k in np.flatnonzero(stream.mask.any(axis=0)).tolist()]
    return Show(Path(path).name, float(stream.fps), stream.values.astype(float), used, wav)


def _check_stream(shown: str, fps: float, n_frames: int) -> None:
    """What every reader of an existing stream shares (view, render, convert, preview): a frame rate a
    player can play, at least one frame, and the bounds of an animation (issue 29, CR2, CR4, UN5)."""
    from moue.limits import MAX_FPS, check_size
    if not (np.isfinite(fps) and 1 <= fps <= MAX_FPS):
        raise MoueError(Problem(shown, NOWHERE, 0, "IN002", f"the frame rate must be from 1 to {MAX_FPS:g} fps, got {fps:g}"))
    if n_frames == 0:
        raise MoueError(Problem(shown, NOWHERE, 0, "IN002", "the stream has no frames: nothing to show or convert"))
    check_size((n_frames - 1) / fps, fps, shown)


def read_wav(path: Path) -> tuple[bytes, float]:
    """A WAV file's bytes and duration (s), read within the audio limit (``--wav /dev/zero`` is refused,
    not read forever); anything else is a located error."""
    from moue.limits import MAX_AUDIO_BYTES, read_bounded
    try:
        raw = read_bounded(path, str(path), limit=MAX_AUDIO_BYTES, variable="MOUE_MAX_AUDIO_MB", what="audio")
    except OSError as exc:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", f"cannot read file: {exc.strerror}"), exit_code=2) from None
    return raw, wav_duration(raw, str(path))


# WAVE format tags a browser and ffmpeg play: integer PCM (any width), IEEE float, and the extensible
# header that 24-bit and multichannel files carry (Microsoft's RIFF WAVE specification)
WAV_FORMATS = {1: "PCM", 3: "float", 0xFFFE: "extensible"}


def wav_duration(raw: bytes, shown: str) -> float:
    """The duration of a RIFF WAVE file from its header and data chunk (read here: Python's wave module
    refuses float and extensible files, which are valid WAVs)."""
    import struct

    def bad(why: str) -> MoueError:
        return MoueError(Problem(shown, NOWHERE, 0, "IN001", f"not a WAV file: {why}"))
    if not raw:
        raise bad("the file is empty")
    if len(raw) < 12 or raw[:4] != b"RIFF" or raw[8:12] != b"WAVE":
        raise bad("no RIFF WAVE header")
    pos, fmt = 12, None
    while pos + 8 <= len(raw):
        cid, size = raw[pos:pos + 4], struct.unpack_from("<I", raw, pos + 4)[0]
        body = pos + 8
        if cid == b"fmt ":
            if size < 16 or body + 16 > len(raw):
                raise bad("a fmt chunk too short")
            tag, channels, rate, _, align, _ = struct.unpack_from("<HHIIHH", raw, body)
            if tag not in WAV_FORMATS:
                raise bad(f"format tag {tag} (moue reads PCM and float WAVs)")
            if channels < 1 or rate < 1 or align < 1:
                raise bad(f"{channels} channel(s) at {rate} Hz, {align} bytes a frame")
            fmt = (rate, align)
        elif cid == b"data":
            if fmt is None:
                raise bad("the data chunk comes before the fmt chunk")
            n = min(size, len(raw) - body)           # a streamed file may give 0xFFFFFFFF
            return (n // fmt[1]) / float(fmt[0])
        pos = body + size + (size & 1)
    raise bad("no data chunk")


def check_audio_length(show: Show, shown: str, seconds: float) -> Optional[str]:
    """A warning when the audio and the animation differ by more than a frame, naming both lengths."""
    # the frames cover [0, duration] and a sound up to one frame longer (the last frame shows until the
    # next would start): a WAV of the animation's own length never warns
    anim = show.duration
    if not anim - 1.0 / show.fps <= seconds <= anim + 2.0 / show.fps:
        return (f"{shown}:1:1: warning: the audio lasts {seconds:.3f} s, the animation {anim:.3f} s "
                f"({show.n_frames} frames at {show.fps:g} fps)")
    return None
