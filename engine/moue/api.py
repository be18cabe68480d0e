"""The Python API: what `moue animate` does, without a shell (docs/batch.md "Python").

    import moue
    kb = moue.load_kb()                                  # the KB a command would use (or a folder)
    anim = moue.animate("examples/anger.apml", kb=kb)    # or text="...", timing="rec.TextGrid"
    anim.data("fap")                                     # bytes of the .fap file; "json", "csv", "livelink", ...
    anim.write("anger.fap")                              # all-or-nothing, as the CLI writes

The options are the CLI's, by the same names (lang, speech, emotion, lip_emotion, intensity, tension,
articulation, rate, fps, tier, alphabet, dat_fps, style, seed). The CLI and `moue batch` run this same code:
the application layer moue.app does the work for all three.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Union

from moue.app import Job, make_job
from moue.errors import NOWHERE, MoueError, Problem

PathLike = Union[str, Path]
job = make_job                       # a Job from keyword options (the CLI's names), KB and language resolved
__all__ = ["Animation", "Job", "animate", "job", "load_kb"]


@dataclass
class Animation:
    """The result of an animation: the FAP timeline (``result.table``), its phonemes (``result.utt``),
    the expression instances, and Festival's audio (WAV bytes) when asked for."""

    job: Job
    result: object
    audio: Optional[bytes] = None
    reads: dict = field(default_factory=dict)      # the files the animation read: write() never replaces them

    def data(self, fmt: str = "fap", name: str = "moue", sound: str = "") -> bytes | str:
        """The text (or bytes) of an output format: fap, json, csv, or an avatar format (docs/avatars.md)."""
        from moue.app import output_data
        from moue.targets.formats import pick_format
        fmt = pick_format(fmt, None)                 # an unknown format: the CLI's message
        out = output_data(self.job, self.result, fmt, name, sound)
        if isinstance(out, (bytes, str)):
            return out
        blocks = list(out)                           # blocks of bytes (.fap) or of text (JSON, CSV)
        return "".join(blocks) if blocks and isinstance(blocks[0], str) else b"".join(blocks)

    def write(self, path: PathLike, fmt: Optional[str] = None, wav: Optional[PathLike] = None) -> None:
        """Write the output (format from ``fmt`` or the extension), and the audio to ``wav``: all or none."""
        from moue.io.atomic import Outputs
        from moue.targets.formats import pick_format
        path = Path(path)
        fmt = pick_format(fmt, path)
        if wav is not None and not self.audio:
            # never an empty WAV in place of an existing one (issue 29, DL5)
            raise MoueError(Problem(str(wav), NOWHERE, 0, "IN010", "this animation has no audio to write: animate it "
                                    "with speech='festival' or 'espeak' and audio=True; nothing written"),
                            exit_code=2)
        from moue.io.atomic import begin_run, give_reads
        give_reads(self.reads)
        try:
            outputs = Outputs(inputs=[self.job.input, self.job.timing])
            key = outputs.add(path)
            wkey = outputs.add(Path(wav)) if wav is not None else None
            data = self.data(fmt, path.stem, Path(wav).name if wav is not None else "")
            with outputs:
                outputs.put(key, data)
                if wkey is not None:
                    outputs.put(wkey, self.audio)
        finally:
            begin_run()

    @property
    def table(self):
        return self.result.table


def load_kb(path: Optional[PathLike] = None, lang: Optional[str] = None):
    """The knowledge base a command would use: ``path``, else $MOUE_KB, the nearest workspace, the
    shipped one (validated once, then read from its snapshot). ``lang``: load only that language."""
    from moue.kb.load.snapshot import cached_kb
    from moue.kb.load.workspace import discover
    root, _, _ = discover(Path(path) if path is not None else None, "load_kb")
    return cached_kb(root, lang)              # (root None: the shipped KB)


def animate(input: Optional[PathLike] = None, **options) -> Animation:
    """Animate an APML document, a .txt file, ``text=`` or ``timing=`` (see the module docstring)."""
    from moue import app
    from moue.io.atomic import begin_run, take_reads
    begin_run()
    try:
        j = make_job(input, **options)
        result, _, audio = app.animate(j, want_audio=j.audio)
    finally:
        reads = take_reads()          # this call's inputs: its own write() checks them, nothing else does
    return Animation(j, result, audio, reads)
