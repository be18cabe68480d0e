"""The MPEG-4 FAP text format (Xface FAPFile, docs/sources.md#fap-file): writer and reader.

    2.1 NAME FPS NFRAMES
    <68 mask ints: 1 = FAP present; entry i is FAP i+1>
    <frame number> <the masked FAPs' values, integers in FAPU, in FAP order>
    ... (mask + data line per frame)

The reader accepts '#' comments, 68- or 69-entry masks (Greta writes 69) and both conventions for the
high-level FAPs 1 and 2 (4 and 6 values, or Greta's single value), by comparing counts.
"""

from __future__ import annotations

from dataclasses import dataclass
from operator import methodcaller
from typing import Iterator, Optional

import numpy as np

from moue.errors import NOWHERE, MoueError, Problem
from moue.faptable import FapTable
from moue.io.fastfmt import int_row_blocks


@dataclass
class FapStream:
    name: str
    fps: float
    values: np.ndarray        # (frames, 68) int
    mask: np.ndarray          # (frames, 68) bool


def write_fap(table: FapTable, fps: float, name: str = "moue") -> bytes:
    """The .fap text (ASCII bytes) of a timeline."""
    return b"".join(fap_blocks(table, fps, name))


def header_name(name: str) -> str:
    """The sequence name of the header line: one token of printable ASCII (the format is ASCII and its
    fields are separated by white space), every other character an underscore: 'café' -> 'caf_'."""
    import re
    return re.sub(r"[^\x21-\x7e]", "_", name) or "moue"


def fap_blocks(table, fps: float, name: str = "moue") -> Iterator[bytes]:
    """The .fap text in blocks of frames (for streaming to a file), of a FapTable or a WrittenTable."""
    used = table.used
    present = set(used)
    mask_line = " ".join("1" if k in present else "0" for k in range(1, 69))
    n = table.n_frames
    fps_text = f"{fps:g}"
    head = (f"# moue FAP stream: {n} frames at {fps_text} fps, FAPs {','.join(map(str, used))}\n"
            f"2.1 {header_name(name)} {fps_text} {n}\n")
    yield head.encode("ascii")
    yield from int_row_blocks(table.by_frame(), " ", (mask_line + "\n").encode(), index=True)


def read_fap(text: str, path: str = "<fap>") -> FapStream:
    fast = _read_regular(text)
    if fast is not None:
        return fast
    lines = [(n, l.split()) for n, l in enumerate(text.splitlines(), 1) if l.strip() and not l.lstrip().startswith("#")]
    if not lines:
        raise MoueError(Problem(path, NOWHERE, 0, "IN001", "empty FAP file"))
    n0, head = lines[0]
    try:
        name, fps, nframes = head[1], float(head[2]), int(head[3])
    except (IndexError, ValueError):
        raise MoueError(Problem(path, n0, 1, "IN002", "expected the header 'VERSION NAME FPS NFRAMES'")) from None
    if not (np.isfinite(fps) and 0 < fps <= 10_000):
        raise MoueError(Problem(path, n0, 1, "IN002", f"the frame rate must be above 0 (at most 10000), got {head[2]}"))
    body = lines[1:]
    if nframes < 0 or len(body) < 2 * nframes:         # checked before anything is allocated for the frames
        raise MoueError(Problem(path, n0, 1, "IN002", f"header says {nframes} frames, the file has {len(body) // 2}"))
    values = np.zeros((nframes, 68), np.int64)
    mask = np.zeros((nframes, 68), bool)
    for f in range(nframes):
        (nm, m), (nd, d) = body[2 * f], body[2 * f + 1]
        if len(m) not in (68, 69):
            raise MoueError(Problem(path, nm, 1, "IN002", f"a mask line has 68 (or 69) entries of 0/1, got {len(m)} "
                                    "entries"))
        bad = next((x for x in m if x not in ("0", "1")), None)
        if bad is not None:
            raise MoueError(Problem(path, nm, 1, "IN002", f"a mask line has entries of 0/1 only, got '{bad[:10]}'"))
        bits = np.array([x == "1" for x in m[:68]])
        try:
            floats = [float(x) for x in d]
        except ValueError:
            raise MoueError(Problem(path, nd, 1, "IN002", "FAP values must be integers")) from None
        if not all(abs(x) <= 1e6 for x in floats):        # (NaN fails too)
            raise MoueError(Problem(path, nd, 1, "IN002", "a FAP value is not a finite number within +-1000000 FAPU"))
        nums = [int(x) for x in floats]
        data = nums[1:]
        present = np.flatnonzero(bits)
        sizes, wide = _sizes(present)
        if len(data) == len(present) != wide:
            sizes = [1] * len(present)                   # Greta's single values for FAPs 1 and 2
        elif len(data) != wide:
            raise MoueError(Problem(path, nd, 1, "IN002", f"frame {f}: the mask selects {len(present)} FAPs but the "
                                    f"line has {len(data)} values"))
        k = 0
        for i, size in zip(present, sizes):
            values[f, i] = data[k]
            k += size
        mask[f] = bits
    return FapStream(name, fps, values, mask)


def _sizes(present) -> tuple[list[int], int]:
    """Values per present FAP in the wide convention (FAPs 1 and 2 take 4 and 6), and their sum."""
    sizes = [4 if i == 0 else 6 if i == 1 else 1 for i in present]
    return sizes, sum(sizes)


def _read_regular(text: str) -> Optional[FapStream]:
    """The common file, read by numpy: one mask for every frame (moue writes one; an hour is 92,000
    frames, which read_fap's line-by-line path takes 14 s for), plain integers, one value count per data
    line, no comment or blank line after the header. None for anything else: read_fap's general path
    reads it and words every problem, so this path decides no message and no value of its own."""
    raw = text.splitlines()
    i = 0
    while i < len(raw) and (not raw[i].strip() or raw[i].lstrip().startswith("#")):
        i += 1
    head = raw[i].split() if i < len(raw) else []
    try:
        name, fps, nframes = head[1], float(head[2]), int(head[3])
    except (IndexError, ValueError):
        return None
    body = raw[i + 1:]
    while body and not body[-1].strip():
        body.pop()
    if not (np.isfinite(fps) and 0 < fps <= 10_000) or nframes < 1 or len(body) != 2 * nframes:
        return None
    masks, data = body[0::2], body[1::2]
    if len(set(masks)) != 1:
        return None
    m = masks[0].split()
    if len(m) not in (68, 69) or any(x not in ("0", "1") for x in m):
        return None
    bits = np.array([x == "1" for x in m[:68]])
    present = np.flatnonzero(bits)
    sizes, wide = _sizes(present)
    spaces = set(map(methodcaller("count", " "), data))
    if len(spaces) != 1:
        return None
    count = spaces.pop() + 1                     # values per line, frame number first, single spaces
    if count - 1 == wide:
        offsets = np.cumsum([0] + sizes[:-1])
    elif count - 1 == len(present):
        offsets = np.arange(len(present))
    else:
        return None
    joined = "\n".join(data)
    del raw, body, masks, data                  # an hour's lines: about 30 MB of small strings
    if "#" in joined:
        return None
    try:
        ints = np.fromstring(joined, dtype=np.int64, sep=" ")     # text mode: strtol's integers
    except ValueError:                                              # a float, an exponent, a stray character
        return None
    del joined
    if len(ints) != nframes * count or (len(ints) and max(ints.max(), -ints.min()) > 1_000_000):
        return None
    values = np.zeros((nframes, 68), np.int64)
    values[:, present] = ints.reshape(nframes, count)[:, 1:][:, offsets]
    return FapStream(name, fps, values, np.repeat(bits[None, :], nframes, axis=0))
