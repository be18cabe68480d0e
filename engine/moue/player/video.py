"""`moue render`: the face of every FAP frame (moue.player.raster, the same drawing as the page), frame-exact
at the FAP frame rate, as MP4 (H.264 + AAC), WebM (VP9 + Opus) or GIF. Video goes through the ffmpeg that
the imageio-ffmpeg package ships, so it works after `pip install` with no system ffmpeg."""

from __future__ import annotations

import io
import os
import sys
import time
from pathlib import Path
from typing import Callable, Optional

from moue.errors import NOWHERE, MoueError, Problem
from moue.player.geometry import geometry
from moue.player.raster import Painter

CODECS = {".mp4": ("libx264", "aac", ["-movflags", "+faststart", "-crf", "20", "-preset", "veryfast"]),
          ".webm": ("libvpx-vp9", "libopus", ["-b:v", "0", "-crf", "34", "-deadline", "realtime", "-cpu-used", "8"])}


class Progress:
    """A one-line progress bar on stderr (only when stderr is a terminal, and for renders over 2 s)."""

    def __init__(self, total: int, quiet: bool = False):
        self.total, self.t0, self.shown = total, time.perf_counter(), False
        self.on = not quiet and sys.stderr.isatty()

    def __call__(self, done: int) -> None:
        if not self.on or (done % 10 and done != self.total):
            return
        dt = time.perf_counter() - self.t0
        if dt < 2 and not self.shown:
            return
        rate = done / dt if dt > 0 else 0
        eta = (self.total - done) / rate if rate > 0 else 0
        bar = "#" * int(30 * done / max(1, self.total))
        sys.stderr.write(f"\rmoue render [{bar:<30}] {done}/{self.total} frames  {rate:5.0f} fps  ETA {eta:4.0f} s")
        self.shown = True
        if done == self.total:
            sys.stderr.write("\n")


def frames(show, width: int, caption: bool = True, profile: bool = True):
    """The RGB images of every frame: the face, with the time and word in the corner (``caption``) and the
    side view of the lips on the right (``profile``)."""
    geo = geometry(show.values)
    painter = Painter(width, profile)
    for f in range(show.n_frames):
        yield painter.frame(geo, f, show.caption(f) if caption else "")


MAX_WIDTH = 1920        # pixels of a rendered frame (a 4096-wide GIF took 2 GB for 62 frames)


def gif_delay(fps: float) -> int:
    """GIF delays are in centiseconds: 25 fps = 4 cs exactly; other rates are rounded (said in the docs),
    never below 2 cs (browsers slow faster GIFs down)."""
    return max(2, int(round(100 / fps)))


def gif_blocks(show, width: int, progress: Callable[[int], None], caption: bool = True, profile: bool = True):
    """An animated GIF as a stream of bytes, one frame at a time (memory flat however long: issue 29,
    RES5): each frame is quantised alone (128 colours, its own local colour table) by Pillow, and its
    image block is taken from Pillow's one-frame GIF (GIF89a: Graphics Control Extension with the delay,
    Image Descriptor with the local table flag, LZW data)."""
    import struct
    delay = gif_delay(show.fps)
    for k, img in enumerate(frames(show, width, caption, profile), 1):
        buf = io.BytesIO()
        img.convert("P", palette=1, colors=128).save(buf, format="GIF")     # ADAPTIVE palette
        one = buf.getvalue()
        w, h, packed = struct.unpack_from("<HHB", one, 6)
        table = 3 << ((packed & 7) + 1) if packed & 0x80 else 0
        colours = one[13:13 + table]
        pos = 13 + table
        while one[pos] == 0x21:                     # extensions of the one-frame file: skipped
            pos += 2
            while one[pos]:
                pos += one[pos] + 1
            pos += 1
        assert one[pos] == 0x2C and one[-1] == 0x3B, "Pillow wrote an unexpected GIF"
        if k == 1:
            yield (b"GIF89a" + struct.pack("<HHBBB", w, h, 0, 0, 0)
                   + b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00")            # no global table; loop forever
        desc = bytearray(one[pos:pos + 10])
        desc[9] = (desc[9] & 0x40) | 0x80 | (packed & 7)                              # the frame's own table
        yield b"\x21\xf9\x04\x00" + struct.pack("<H", delay) + b"\x00\x00" + bytes(desc) + colours + one[pos + 10:-1]
        progress(k)
    yield b"\x3b"


def write_video(show, path: Path, width: int, wav_path: Optional[Path], progress: Callable[[int], None],
                suffix: str, shown: Optional[str] = None, caption: bool = True, profile: bool = True) -> None:
    """Encode to ``path`` (a staged temporary file: moue.io.atomic commits it); ``shown``: the output's
    name as the user gave it (messages never name the staged file)."""
    shown = shown or str(path)
    import imageio_ffmpeg
    vcodec, acodec, extra = CODECS[suffix]
    painter = Painter(width, profile)
    size = (painter.width, painter.height)
    out = [*extra, "-f", suffix[1:]]            # the staged file's name ends in .tmp: say the container
    writer = imageio_ffmpeg.write_frames(str(path), size, fps=show.fps, codec=vcodec, macro_block_size=2,
                                         pix_fmt_out="yuv420p", output_params=out,
                                         # quiet: an interrupted render prints no ffmpeg noise naming the
                                         # staged file (UN14); a failure is reported by the read-back
                                         # below (MOUE_DEBUG=1 shows ffmpeg's own errors)
                                         ffmpeg_log_level="error" if os.environ.get("MOUE_DEBUG") else "quiet",
                                         audio_path=str(wav_path) if wav_path is not None else None,
                                         audio_codec=acodec if wav_path is not None else None)
    try:
        writer.send(None)
        for k, img in enumerate(frames(show, width, caption, profile), 1):
            writer.send(img.tobytes())
            progress(k)
        writer.close()
    except (OSError, RuntimeError) as exc:
        raise MoueError(Problem(shown, NOWHERE, 0, "IN009", "ffmpeg failed: "
                                + str(exc).replace(str(path), shown).splitlines()[0]),
                        exit_code=2) from None
    # imageio-ffmpeg's close() does not report an ffmpeg that could not finish its file (a full disk, a
    # file size limit): the staged video is read back before it may replace anything (issue 29, DL1)
    try:
        frames_read, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
    except (OSError, RuntimeError, ValueError):
        frames_read = None
    if frames_read != show.n_frames:
        got = "an undecodable file" if frames_read is None else f"{frames_read} of {show.n_frames} frames"
        raise MoueError(Problem(shown, NOWHERE, 0, "IN009", f"ffmpeg did not finish the video ({got}; a full disk "
                                "or a file size limit?); nothing written"), exit_code=2)


def probe(path: Path) -> dict:
    """What a player sees in a video file: frames, frame rate, duration, and the audio's duration (or None).
    Read with the ffmpeg of imageio-ffmpeg (an ffprobe equivalent)."""
    import re
    import subprocess

    import imageio_ffmpeg
    exe = imageio_ffmpeg.get_ffmpeg_exe()
    nframes, secs = imageio_ffmpeg.count_frames_and_secs(str(path))
    info = subprocess.run([exe, "-hide_banner", "-i", str(path)], capture_output=True, text=True).stderr
    fps = re.search(r"Video: .*?, ([0-9.]+) fps", info)
    audio = None
    if re.search(r"Stream #\S+: Audio:", info):
        run = subprocess.run([exe, "-hide_banner", "-i", str(path), "-map", "0:a", "-f", "null", "-"],
                             capture_output=True, text=True).stderr
        stamps = re.findall(r"time=(\d+):(\d+):([0-9.]+)", run)
        if stamps:
            h, m, s = stamps[-1]
            audio = int(h) * 3600 + int(m) * 60 + float(s)
    return {"frames": nframes, "seconds": secs, "fps": float(fps.group(1)) if fps else None, "audio": audio}
