"""A FAP timeline in memory: the FAPs in use, one contiguous row of values per FAP (FAP-major).

An hour at 25 fps is ~90,000 frames; a frames x 68 table would be mostly zeros and every per-FAP
operation would stride across it. Rows are what the composition works on and what the writers read
(transposed once, as integers).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from moue.faps import N_FAPS


@dataclass
class FapTable:
    used: list[int]            # FAP numbers (1-68), sorted
    rows: np.ndarray           # (len(used), frames) values in FAPU

    @property
    def n_frames(self) -> int:
        return self.rows.shape[1]

    def row(self, num: int) -> np.ndarray:
        """The values of one FAP (zeros when it is not in use)."""
        if num in self.used:
            return self.rows[self.used.index(num)]
        return np.zeros(self.n_frames, self.rows.dtype)

    def dense(self) -> np.ndarray:
        """(frames, 68) float64, column i = FAP i + 1 (for inspection and tests; the writers use rows)."""
        out = np.zeros((self.n_frames, N_FAPS))
        if self.used:
            out[:, np.array(self.used) - 1] = self.rows.T
        return out

    def ints(self) -> np.ndarray:
        """(frames, len(used)) int32: the values as written (rounded half to even)."""
        return np.rint(self.rows.T).astype(np.int32)

    def by_frame(self) -> np.ndarray:
        """(frames, len(used)) the values, a transposed view (what the .fap writer reads)."""
        return self.rows.T

    def written_rows(self) -> np.ndarray:
        """(len(used), frames) float64 of the values as written (rounded half to even): a new array."""
        return np.rint(self.rows)

    @classmethod
    def from_dense(cls, values: np.ndarray, used: list[int]) -> "FapTable":
        used = sorted(used)
        return cls(used, np.ascontiguousarray(np.asarray(values)[:, np.array(used, int) - 1].T, dtype=np.float64))


class WrittenTable:
    """A composed timeline as written: the integer values (rounded half to even, as FapTable.ints),
    kept in blocks of frames (frames, used) int32, so an hour is 12 small arrays, not one of 12 MB
    (moue.face.compose.compose_written; what `moue animate` and batch items write). Read as a
    FapTable of those values: ``rows`` and ``row`` give them as floats."""

    def __init__(self, used: list[int], blocks: list[np.ndarray], n_frames: int):
        self.used, self.blocks, self.n_frames = used, blocks, n_frames

    def ints(self) -> np.ndarray:
        """(frames, len(used)) int32, as FapTable.ints."""
        if not self.blocks:
            return np.zeros((self.n_frames, len(self.used)), np.int32)
        return np.concatenate(self.blocks) if len(self.blocks) > 1 else self.blocks[0]

    def by_frame(self) -> list[np.ndarray]:
        """The blocks of (frames, len(used)) integers, in order (what the .fap writer reads)."""
        return self.blocks

    @property
    def rows(self) -> np.ndarray:
        """(len(used), frames) the written values as floats (FAP-major, as FapTable.rows)."""
        return np.ascontiguousarray(self.ints().T, dtype=np.float64)

    def written_rows(self) -> np.ndarray:
        """FapTable.written_rows: the rows, which are the values as written already (a new array)."""
        return self.rows

    def row(self, num: int) -> np.ndarray:
        return self.rows[self.used.index(num)] if num in self.used else np.zeros(self.n_frames)

    def dense(self) -> np.ndarray:
        return FapTable(self.used, self.rows).dense()
