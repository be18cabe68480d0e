"""Vectorised text formatting of integer tables (the .fap and CSV writers' hot path).

An hour of animation is ~90,000 frames x ~40 FAPs: formatting 4 million integers one by one in Python
takes seconds. Here the text of every integer between the table's minimum and maximum is built once
(right-aligned in a fixed-width cell, padded with NUL bytes), each block of rows gathers its cells
from that table with one numpy indexing operation (intp positions), and the padding is removed by
bytes.translate (C). Wider ranges are encoded block by block. A prefix repeated before every row (the
.fap mask line) is put in afterwards by bytes.replace on the newlines, not carried through translate.
"""

from __future__ import annotations

import sys
from typing import Iterator

import numpy as np

HI, LO = 9_999_999, -999_999     # 7 characters at most
LITTLE = sys.byteorder == "little"
CHUNK = 8192                     # rows formatted at a time (bounded memory: CHUNK x columns x 8 bytes)
TABLE = 1 << 18                  # value ranges up to this size are formatted through a table


def _encode(v: np.ndarray, sep: int) -> np.ndarray:
    """uint64 cells of the same shape: each integer's text right-aligned in 7 bytes, NUL-padded,
    then `sep`. Whole arrays per digit place (uint32 digits, the remainder from the quotient: numpy's
    division by a constant is fast, its remainder is not), each byte shifted into its place of the cell."""
    v = np.asarray(v, dtype=np.int64)
    shape = v.shape
    v = v.ravel()

    def at(byte):                                           # bit offset of byte k of a cell in memory
        return np.uint64(8 * byte) if LITTLE else np.uint64(56) - np.uint64(8 * byte)
    rest = np.abs(v).astype(np.uint32)
    nd = np.ones(len(v), np.uint32)                         # digits of each integer
    for k in range(1, 7):
        nd += rest >= 10 ** k
    out = np.full(len(v), np.uint64(sep) << at(7), np.uint64)
    for k in range(7):                                      # digit k (units = 0) sits at byte 6 - k
        q = rest // 10
        d = rest - q * np.uint32(10)
        rest = q
        d += 48
        d *= nd > k                                         # NUL before the first digit
        out |= d.astype(np.uint64) << at(6 - k)
    neg = np.flatnonzero(v < 0)
    if len(neg):
        byte = 6 - nd[neg].astype(np.int64)
        shift = (8 * byte if LITTLE else 56 - 8 * byte).astype(np.uint64)
        out[neg] |= np.uint64(ord("-")) << shift
    return out.reshape(shape)


_TABLES: dict = {}


def _table(lo: int, hi: int, sep: str) -> tuple[int, np.ndarray, np.ndarray]:
    """(start, cells, cells ending in a newline) covering lo..hi: a range rounded out to powers of two,
    built once and kept (a few small tables serve every sentence)."""
    a = -(1 << max(0, -lo - 1).bit_length()) if lo < 0 else 0
    b = (1 << (hi + 1).bit_length()) - 1
    key = (a, b, sep)
    hit = _TABLES.get(key)
    if hit is None:
        cells = _encode(np.arange(a, b + 1), ord(sep))
        last = cells.view(np.uint8).reshape(-1, 8).copy()
        last[:, 7] = ord("\n")
        hit = (a, cells, last.view(np.uint64).ravel())
        if b - a < TABLE and len(_TABLES) < 16:
            _TABLES[key] = hit
    return hit


def int_rows(values: np.ndarray, sep: str = " ", prefix: bytes = b"", index: bool = False) -> bytes:
    """Each row of a matrix as `v1<sep>v2...\\n`, each row preceded by `prefix` (bytes)."""
    return b"".join(int_row_blocks(values, sep, prefix, index))


def int_row_blocks(values, sep: str = " ", prefix: bytes = b"", index: bool = False) -> Iterator[bytes]:
    """int_rows, CHUNK rows at a time (a writer streams them: the whole text never sits in memory).

    Float values are rounded half to even (np.rint). ``index``: each row starts with its number.
    Values must lie within -999,999..9,999,999 (frame numbers of 111 hours at 25 fps; FAP values are
    bounded far below). Any 2-D layout works (a transposed view of a FAP-major table is fine), and so
    does a list of 2-D blocks of rows of one width, read one after the other (a WrittenTable's)."""
    parts = [np.asarray(v) for v in values] if isinstance(values, list) else [np.asarray(values)]
    if any(v.ndim != 2 for v in parts):
        raise ValueError("a 2-D table")
    n = sum(len(v) for v in parts)
    m = parts[0].shape[1] if parts else 0
    width = m + int(index)
    if n == 0:
        return
    if width == 0:
        yield (prefix + b"\n") * n
        return
    full = [v for v in parts if v.size]
    lo = min((int(np.rint(v.min())) for v in full), default=0)
    hi = max((int(np.rint(v.max())) for v in full), default=0)
    if index:
        lo, hi = min(lo, 0), max(hi, n - 1)
    if lo < LO or hi > HI:
        raise ValueError(f"values beyond {LO}..{HI}")
    use_table = hi - lo < TABLE
    if use_table:
        lo, cells, last = _table(lo, hi, sep)
    # the prefix goes in after the padding is dropped: every row's newline becomes newline + prefix
    # (bytes.replace finds the newlines with memchr), so the constant mask line of a .fap frame is
    # not pushed through translate 90,000 times; a block's trailing prefix starts the next block's
    # first row
    after = b"\n" + prefix
    if prefix:
        yield prefix
    first = 0                                                # the row number of the part's first row
    for v in parts:
        for i in range(0, len(v), CHUNK):
            rows = v[i:i + CHUNK]
            k = len(rows)
            # intp positions (numpy gathers with intp indices several times faster than with int32)
            idx = np.empty((k, width), np.intp)
            if index:
                idx[:, 0] = np.arange(first + i, first + i + k)
            dst = idx[:, int(index):]
            if rows.dtype.kind == "f":
                np.rint(rows, out=dst, casting="unsafe")         # rounded half to even, then exact ints
            else:
                dst[...] = rows
            if use_table:
                idx -= lo                                        # table positions: value - lo
                block = cells[idx]
                block[:, -1] = last[idx[:, -1]]
            else:
                block = _encode(idx, ord(sep))
                block[:, -1] = _encode(idx[:, -1], ord("\n"))
            text = block.tobytes().translate(None, b"\0")               # drop the padding (C loop)
            if not prefix:
                yield text
            elif first + i + k < n:
                yield text.replace(b"\n", after)
            else:
                yield text[:-1].replace(b"\n", after) + b"\n"
        first += len(v)


def float_rows(values, decimals, sep: str = ",", row_start=b"", row_end: bytes = b"\n", fmt=None) -> bytes:
    """Each row of a float matrix as ``row_start v1<sep>v2... row_end``, every value rounded to ``decimals``
    and written by ``fmt`` (default: fixed decimals, trailing zeros dropped).

    ``values`` may be a list of matrices with the same rows (and ``decimals`` a list): their columns are
    written one after the other, each matrix with its own rounding. ``row_start`` may be an (n, k) uint8
    array: a text per row (NUL bytes in it are dropped, so texts of unequal length can be padded).

    Each distinct value is formatted once (an hour of blendshape weights holds a few thousand distinct
    values among millions) into a cell of 8 or 16 bytes (NUL-padded), and each block of rows gathers its
    cells as uint64 words with one numpy indexing operation per matrix; bytes.translate drops the padding."""
    parts = list(values) if isinstance(values, (list, tuple)) else [values]
    places = list(decimals) if isinstance(decimals, (list, tuple)) else [decimals] * len(parts)
    parts = [(np.asarray(v, dtype=np.float64), d) for v, d in zip(parts, places) if np.asarray(v).shape[1]]
    n = len(parts[0][0]) if parts else 0
    if n == 0:
        return b""
    if fmt is None:
        def fmt(x: float, decimals: int) -> str:
            s = f"{x:.{decimals}f}".rstrip("0").rstrip(".")
            return "0" if s in ("-0", "") else s
    else:
        fmt = (lambda f: lambda x, d: f(x))(fmt)
    # the columns in runs: a run of columns whose value never changes is one constant text (half the
    # columns of an avatar file are constant), a run of changing ones is gathered from a table of texts
    runs = []                                 # ("text", bytes) | ("cells", inv, cells, last, first, stop)
    for v, d in parts:
        const = (v == v[:1]).all(axis=0) if v.shape[1] <= 256 else np.zeros(v.shape[1], bool)
        varying = np.flatnonzero(~const)
        table = None if not len(varying) else _cells(v if len(varying) == v.shape[1] else v[:, varying], d, sep, fmt)
        k = 0
        if not const.any():
            runs.append(("cells", *table, 0, v.shape[1]))
            continue
        for col in range(v.shape[1]):
            if const[col]:
                text = (fmt(float(np.rint(v[0, col] * 10.0 ** d)) / 10.0 ** d, d) + sep).encode()
                if runs and runs[-1][0] == "text":
                    runs[-1] = ("text", runs[-1][1] + text)
                else:
                    runs.append(("text", text))
            else:
                if runs and runs[-1][0] == "cells" and runs[-1][1] is table[0]:
                    runs[-1] = runs[-1][:5] + (k + 1,)
                else:
                    runs.append(("cells", *table, k, k + 1))
                k += 1
    if runs[-1][0] == "text":                 # no separator after the row's last value
        runs[-1] = ("text", runs[-1][1][:-len(sep.encode())])
    per_row = isinstance(row_start, np.ndarray)
    start = None if per_row else np.frombuffer(row_start, np.uint8)
    end = np.frombuffer(row_end, np.uint8)
    chunks = []
    for a in range(0, n, CHUNK):
        r = min(CHUNK, n - a)
        pieces = [row_start[a:a + r] if per_row else np.broadcast_to(start, (r, len(start)))]
        for i, run in enumerate(runs):
            if run[0] == "text":
                pieces.append(np.broadcast_to(np.frombuffer(run[1], np.uint8), (r, len(run[1]))))
                continue
            _, inv, cells, last, first, stop = run
            rows = inv[a:a + r, first:stop]
            block = cells[rows]                                           # (r, m, words) uint64
            if i == len(runs) - 1:
                block[:, -1] = last[rows[:, -1]]                          # no separator after the row's last value
            pieces.append(block.view(np.uint8).reshape(r, -1))
        pieces.append(np.broadcast_to(end, (r, len(end))))
        chunks.append(np.concatenate(pieces, axis=1).tobytes().translate(None, b"\0"))
    return b"".join(chunks)


def _cells(v: np.ndarray, decimals: int, sep: str, fmt):
    """(index of each value's text, the texts with a separator, the texts without one), the texts as
    rows of uint64 words (8 or 16 bytes, NUL-padded)."""
    n, m = v.shape
    scale = 10.0 ** decimals
    # rounded, row-major whatever the layout of v (rows are gathered), a block of rows at a time (a
    # block stays in cache: whole-matrix temporaries cost more in page faults than in arithmetic)
    q = np.empty((n, m), np.int64)
    for a in range(0, n, CHUNK):
        block = v[a:a + CHUNK] * scale
        np.rint(block, out=block)
        q[a:a + CHUNK] = block
    lo, hi = int(q.min()), int(q.max())
    if hi - lo < 1 << 24:                     # the distinct values by counting, not sorting (linear)
        q -= lo
        seen = np.bincount(q.ravel(), minlength=hi - lo + 1) > 0
        uniq = np.flatnonzero(seen) + lo
        inv = np.take(np.cumsum(seen) - 1, q, out=q)
    else:
        uniq, inv = np.unique(q, return_inverse=True)
        inv = inv.reshape(n, m)
    texts = [fmt(u / scale, decimals).encode() for u in uniq.tolist()]
    width = -(-(max(len(t) for t in texts) + 1) // 8) * 8
    last = np.zeros((len(texts), width), np.uint8)
    for k, t in enumerate(texts):
        last[k, :len(t)] = np.frombuffer(t, np.uint8)
    cells = last.copy()
    cells[np.arange(len(texts)), [len(t) for t in texts]] = ord(sep)
    words = width // 8
    return inv, cells.view(np.uint64).reshape(-1, words), last.view(np.uint64).reshape(-1, words)
