"""The bounds on inputs (docs/errors.md, "Limits"), each adjustable by an environment variable. They are
checked before anything is allocated for an input, so a huge or endless input is refused, named."""

from __future__ import annotations

import os
import stat


def _limit(name: str, default: float) -> float:
    try:
        return float(os.environ.get(name, default))
    except ValueError:
        return default


MAX_SECONDS = _limit("MOUE_MAX_DURATION", 24 * 3600.0)          # an utterance lasts at most this (s)
MAX_INPUT_BYTES = int(_limit("MOUE_MAX_INPUT_MB", 200) * 1e6)   # a text, timing, FAP, YAML or lexicon file
MAX_YAML_BYTES = int(_limit("MOUE_MAX_YAML_MB", 10) * 1e6)      # one KB YAML file (the largest shipped: 0.2 MB)
MAX_PHONES = int(_limit("MOUE_MAX_PHONES", 1_500_000))           # phones of one utterance (24 h at 17/s)
MAX_TEXT_CHARS = int(_limit("MOUE_MAX_TEXT_CHARS", 2_000_000))   # characters of a text to speak (24 h at 23/s)
MAX_GIF_FRAMES = int(_limit("MOUE_MAX_GIF_FRAMES", 3000))        # frames of a GIF preview (2 min at 25 fps)


def too_many(count: int, limit: int, shown: str, what: str, variable: str, code: str = "IN001"):
    """A located error: `count` things of an input exceed a named limit (checked before the work)."""
    from moue.errors import MoueError, Problem
    return MoueError(Problem(shown, 1, 1, code, f"{count:,} {what}: more than the {limit:,} moue animates in one "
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
    with open(path, "rb") as fh:
        st = os.fstat(fh.fileno())
        if stat.S_ISREG(st.st_mode) and st.st_size <= limit:
            data = fh.read(st.st_size + 1)     # sized by the file: read(limit + 1) allocates the limit
            if len(data) > st.st_size:         # it grew while being read: the rest, up to the limit
                data += fh.read(limit + 1 - len(data))
        else:
            data = fh.read(limit + 1)
    if len(data) > limit:
        raise MoueError(Problem(shown, 1, 1, code, f"larger than {limit / 1e6:g} MB, the {what} limit ({variable})"))
    return data
