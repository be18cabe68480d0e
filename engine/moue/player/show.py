"""What `moue view` and `moue render` show: the FAP frames of an animation (or of any .fap file), its
tiers (words, phonemes, APML tags, expressions), its lip curves and its audio."""

from __future__ import annotations

import io
import wave
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from moue.errors import MoueError, Problem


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
    for i in result.instances:
        a = i.start / fps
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
        used = [k + 1 for k in np.flatnonzero(np.abs(values).sum(axis=0) > 0).tolist()]
        return Show(Path(path).name, fps, values, used, wav, tiers)
    stream = read_fap(read_text(path), str(path))
    if not np.isfinite(stream.fps) or stream.fps <= 0:
        raise MoueError(Problem(str(path), 1, 1, "IN002", f"the frame rate must be above 0, got {stream.fps:g}"))
    used = [k + 1 for k in np.flatnonzero(stream.mask.any(axis=0)).tolist()]
    return Show(Path(path).name, float(stream.fps), stream.values.astype(float), used, wav)


def read_wav(path: Path) -> tuple[bytes, float]:
    """A WAV file's bytes and duration (s); anything else is a located error."""
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise MoueError(Problem(str(path), 1, 1, "IN001", f"cannot read file: {exc.strerror}"), exit_code=2) from None
    return raw, wav_duration(raw, str(path))


def wav_duration(raw: bytes, shown: str) -> float:
    try:
        with wave.open(io.BytesIO(raw)) as w:
            return w.getnframes() / float(w.getframerate())
    except (wave.Error, EOFError, ZeroDivisionError) as exc:
        raise MoueError(Problem(shown, 1, 1, "IN001", f"not a WAV file ({exc})")) from None


def check_audio_length(show: Show, shown: str, seconds: float) -> Optional[str]:
    """A warning when the audio and the animation differ by more than a frame, naming both lengths."""
    anim = show.n_frames / show.fps
    if abs(seconds - anim) > 1.0 / show.fps:
        return (f"{shown}:1:1: warning: the audio lasts {seconds:.3f} s, the animation {anim:.3f} s "
                f"({show.n_frames} frames at {show.fps:g} fps)")
    return None
