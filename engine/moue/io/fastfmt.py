"""Vectorised text formatting of integer tables (the .fap and CSV writers' hot path).

An hour of animation is ~90,000 frames x ~40 FAPs: formatting 4 million integers one by one in Python
takes seconds, so the digits are computed with numpy and the bytes assembled in one pass.
"""

from __future__ import annotations

import numpy as np

WIDTH = 7          # '-' + 5 digits + separator
CHUNK = 4096       # rows formatted at a time


def int_rows(values: np.ndarray, sep: str = " ", prefix: bytes = b"") -> bytes:
    """Each row of an integer matrix as `v1<sep>v2...\\n`, each row preceded by `prefix` (bytes).

    Values must lie within +-99999 (FAP values are bounded far below that)."""
    v = np.asarray(values, dtype=np.int64)
    if v.ndim != 2:
        raise ValueError("a 2-D table")
    if v.shape[0] > CHUNK:     # a block of rows at a time: bounded memory, cache-friendly
        return b"".join(int_rows(v[i:i + CHUNK], sep, prefix) for i in range(0, v.shape[0], CHUNK))
    n, m = v.shape
    if n == 0:
        return b""
    if m == 0:
        return (prefix + b"\n") * n
    if np.abs(v).max() > 99999:
        raise ValueError("values beyond +-99999")
    cells = n * m
    neg = (v < 0).ravel()
    a = np.abs(v).astype(np.int32).ravel()
    nd = 1 + (a >= 10).astype(np.int8) + (a >= 100) + (a >= 1000) + (a >= 10000)
    planes = np.zeros((WIDTH, cells), np.uint8)         # one contiguous plane per character position
    ok = np.zeros((WIDTH, cells), bool)
    rest = a.copy()
    for k in range(5):                                   # digit k (units = 0) sits at position 5 - k
        planes[5 - k] = 48 + rest % 10
        ok[5 - k] = k < nd
        rest //= 10
    idx = np.flatnonzero(neg)
    planes[5 - nd[idx], idx] = ord("-")                  # '-' just before the first digit
    ok[5 - nd[idx], idx] = True
    planes[6] = ord(sep)
    planes[6, m - 1::m] = ord("\n")
    ok[6] = True
    text = planes.T[ok.T].tobytes()
    if prefix:       # bytes.replace runs in C: one pass over the text
        text = prefix + text[:-1].replace(b"\n", b"\n" + prefix) + b"\n"
    return text
