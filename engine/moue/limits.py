"""The bounds on inputs (docs/errors.md, "Limits"), each adjustable by an environment variable. They are
checked before anything is allocated for an input, so a huge or endless input is refused, named."""

from __future__ import annotations

import os
import stat

from moue.errors import NOWHERE

LIMIT_VARIABLES: list[str] = []          # every MOUE_MAX_* variable, as _limit declares it


def _valid(text: str):
    """A limit variable's value: a finite number above 0, else None."""
    import math
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) and value > 0 else None


def _limit(name: str, default: float) -> float:
    """The variable's value; a bad one gives the default here, and the commands refuse it at their start
    (check_environment), so it is never silently ignored."""
    LIMIT_VARIABLES.append(name)
    text = os.environ.get(name)
    value = _valid(text) if text is not None else None
    return default if value is None else value


MAX_SECONDS = _limit("MOUE_MAX_DURATION", 24 * 3600.0)          # an utterance lasts at most this (s)
MAX_INPUT_BYTES = int(_limit("MOUE_MAX_INPUT_MB", 200) * 1e6)   # a text, timing, FAP, YAML or lexicon file
MAX_AUDIO_BYTES = int(_limit("MOUE_MAX_AUDIO_MB", 500) * 1e6)   # a WAV given with --wav (1 h at 48 kHz, 16-bit mono: 0.35 GB)
MAX_YAML_BYTES = int(_limit("MOUE_MAX_YAML_MB", 10) * 1e6)      # one KB YAML file (the largest shipped: 0.2 MB)
MAX_PHONES = int(_limit("MOUE_MAX_PHONES", 1_500_000))           # phones of one utterance (24 h at 17/s)
MAX_TEXT_CHARS = int(_limit("MOUE_MAX_TEXT_CHARS", 2_000_000))   # characters of a text to speak (24 h at 23/s)
MAX_GIF_FRAMES = int(_limit("MOUE_MAX_GIF_FRAMES", 3000))        # frames of a GIF preview (2 min at 25 fps)


def too_many(count: int, limit: int, shown: str, what: str, variable: str, code: str = "IN001"):
    """A located error: `count` things of an input exceed a named limit (checked before the work)."""
    from moue.errors import MoueError, Problem
    return MoueError(Problem(shown, NOWHERE, 0, code, f"{count:,} {what}: more than the {limit:,} moue animates in one "
                             f"utterance ({variable})"))


def check_lines(text: str, shown: str, per_phone: float = 1.0) -> None:
    """A timing file's lines bound its phones: a file of more than MAX_PHONES x `per_phone` lines is
    refused before any interval is parsed (a 100 MB TSV would otherwise take gigabytes to read)."""
    lines = text.count("\n") + (not text.endswith("\n"))
    if lines > MAX_PHONES * per_phone:
        raise too_many(lines, int(MAX_PHONES * per_phone), shown, "lines of phones" if per_phone == 1 else "lines",
                       "MOUE_MAX_PHONES")


def read_bounded(path, shown: str, code: str = "IN001", limit: int | None = None,
                 variable: str = "MOUE_MAX_INPUT_MB", what: str = "input") -> bytes:
    """A file's bytes, read at most to the limit (a device such as /dev/zero is never read forever); a
    larger file is a located error. OSErrors are the caller's to word."""
    from moue.errors import MoueError, Problem
    limit = MAX_INPUT_BYTES if limit is None else limit
    from moue.io.atomic import note_read
    with open(path, "rb") as fh:
        st = os.fstat(fh.fileno())
        note_read(fh.fileno(), shown)
        if stat.S_ISREG(st.st_mode) and st.st_size <= limit:
            data = fh.read(st.st_size + 1)     # sized by the file: read(limit + 1) allocates the limit
            if len(data) > st.st_size:         # it grew while being read: the rest, up to the limit
                data += fh.read(limit + 1 - len(data))
        else:
            data = fh.read(limit + 1)
    if len(data) > limit:
        raise MoueError(Problem(shown, NOWHERE, 0, code, f"larger than {limit / 1e6:g} MB, the {what} limit ({variable})"))
    return data


# -- the bounds of an animation and the options of a job (one check for the CLI, `moue batch` and the API)

MAX_FPS = 1000.0                                                  # frames per second (MPEG-4 players: 25-60)
MAX_FRAMES = int(_limit("MOUE_MAX_FRAMES", 24 * 3600 * 25))      # frames of one animation (24 h at 25 fps)


def check_size(seconds: float, fps: float | None, shown: str, what: str = "animation") -> None:
    """The length of an animation (the speech, or the final one after the document's pauses and the
    audio's padding), in seconds and, with ``fps``, in frames, before any frame is allocated (issue 29,
    RES1 and RES2)."""
    from moue.errors import MoueError, Problem
    if not seconds <= MAX_SECONDS:
        raise MoueError(Problem(shown, NOWHERE, 0, "IN004", f"the {what} lasts {seconds:,.0f} s, beyond the longest "
                                f"utterance moue animates ({MAX_SECONDS:g} s; MOUE_MAX_DURATION)"))
    if fps is None:
        return
    frames = int(seconds * fps) + 1
    if frames > MAX_FRAMES:
        raise MoueError(Problem(shown, NOWHERE, 0, "IN004", f"{seconds:,.0f} s at {fps:g} fps are {frames:,} frames, more "
                                f"than the {MAX_FRAMES:,} of one animation (MOUE_MAX_FRAMES); lower the frame rate"))


SPEECH = ("builtin", "festival", "espeak")     # the timing sources (the CLI's --speech choices)
# (tension and articulation degrees are the KB's own: rules/qualifiers.yaml, checked where they are used)


def _number(value) -> bool:
    import numbers
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def check_options(job) -> None:
    """The options of one animation, whoever made them (argparse, a manifest row, a Python call): every
    value of the right type and in range, or a located error naming the option (issue 29, CR6, CR10)."""
    import math

    from moue.errors import usage

    def bad(name: str, text: str):
        return usage(f"--{name.replace('_', '-')}", f"{text}, got {getattr(job, name)!r}")
    for name, top in (("fps", MAX_FPS), ("dat_fps", MAX_FPS)):
        v = getattr(job, name, None)
        if v is None and name == "dat_fps":
            continue
        if not _number(v) or not math.isfinite(v) or not 0 < v <= top:
            raise bad(name, f"frames per second: a number above 0 and at most {top:g}")
    v = getattr(job, "intensity", None)
    if v is not None and (not _number(v) or not math.isfinite(v) or not 0 <= v <= 10):
        raise bad("intensity", "an intensity: a number from 0 to 10 (1 is the expression as the library defines it)")
    v = getattr(job, "rate", None)
    if v is not None and (not _number(v) or not math.isfinite(v) or not 0 < v <= 100):
        raise bad("rate", "a speech rate: phones per second, above 0 and at most 100")
    v = getattr(job, "seed", 0)
    if not isinstance(v, int) or isinstance(v, bool) or v < 0:
        raise bad("seed", "a seed: a whole number >= 0")
    if getattr(job, "speech", None) not in (None, *SPEECH):
        raise bad("speech", f"one of {', '.join(SPEECH)}")
    for name in ("lang", "emotion", "lip_emotion", "style"):
        v = getattr(job, name, None)
        if v is not None and not isinstance(v, str):
            raise bad(name, "a name (text)")


# -- the limit variables themselves: a bad value is a usage error, never ignored (issue 29, CR9) ----------

def check_environment() -> None:
    """Every MOUE_MAX_* variable set is a finite number above 0; else a located error naming it."""
    from moue.errors import MoueError, Problem
    for name in LIMIT_VARIABLES:
        text = os.environ.get(name)
        if text is not None and _valid(text) is None:
            raise MoueError(Problem(f"${name}", NOWHERE, 0, "IN010", f"a limit is a number above 0, got {text!r} "
                                    f"(unset it for the default)"), exit_code=2)
