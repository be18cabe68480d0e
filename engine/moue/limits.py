"""The bounds on inputs (docs/errors.md, "Limits"), each adjustable by an environment variable. They are
checked before anything is allocated for an input, so a huge or endless input is refused, named."""

from __future__ import annotations

import os


def _limit(name: str, default: float) -> float:
    try:
        return float(os.environ.get(name, default))
    except ValueError:
        return default


MAX_SECONDS = _limit("MOUE_MAX_DURATION", 24 * 3600.0)          # an utterance lasts at most this (s)
MAX_INPUT_BYTES = int(_limit("MOUE_MAX_INPUT_MB", 200) * 1e6)   # a text, timing, FAP, YAML or lexicon file


def read_bounded(path, shown: str, code: str = "IN001") -> bytes:
    """A file's bytes, read at most to the limit (a device such as /dev/zero is never read forever); a
    larger file is a located error. OSErrors are the caller's to word."""
    from moue.errors import MoueError, Problem
    with open(path, "rb") as fh:
        data = fh.read(MAX_INPUT_BYTES + 1)
    if len(data) > MAX_INPUT_BYTES:
        raise MoueError(Problem(shown, 1, 1, code, f"larger than {MAX_INPUT_BYTES / 1e6:g} MB, the input limit "
                                "(MOUE_MAX_INPUT_MB)"))
    return data
