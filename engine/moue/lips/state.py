"""The arrays that flow through the lip passes (one row per segment, vectorised with numpy).

Key points: each segment has 3 slots (onset-side middle, apex, offset-side middle; paper §6). Vowels use
all three; consonants and pauses only the apex slot. Times and values are per parameter, because the
measured apex time differs per parameter.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Optional

import numpy as np

from moue.lips.compiled import CONSONANT_CODE, PAUSE_CODE, VOWEL_CODE, CompiledLanguage

ONSET, APEX, OFFSET = 0, 1, 2


@dataclass
class Trace:
    """What the passes did, recorded when explain asks (same code path as a normal run)."""

    snapshots: list[tuple[str, np.ndarray]] = field(default_factory=list)    # (pass, kp_v copy)
    events: list[dict] = field(default_factory=list)                        # rule applications

    def event(self, pass_name: str, rule: str, origin: str, segs: np.ndarray, params, detail: Any = None):
        self.events.append({"pass": pass_name, "rule": rule, "origin": origin, "segs": segs,
                            "params": params, "detail": detail})


class TableRows:
    """The targets (n, 2 sides, NP, 4) while they are rows of a viseme table, as the table's rows
    (R, NP, 4) and each segment's two row numbers (n, 2), not gathered (an hour's would be 21.5 MB).
    Indexed as the gathered array: ``x[segs, side, p, k]`` takes ``rows[:, p, k]`` first, then its rows
    of ``keys[segs, side]``, so a read makes only what it returns (the same values, bit for bit). It
    cannot be written: a pass that changes targets takes `array()` (qualifiers, emotion mixes)."""

    def __init__(self, rows: np.ndarray, keys: np.ndarray):
        self.rows, self.keys = rows, keys
        self.shape = keys.shape + rows.shape[1:]
        self.dtype = rows.dtype

    def __len__(self) -> int:
        return len(self.keys)

    def __getitem__(self, index):
        index = index if isinstance(index, tuple) else (index,)
        if any(i is Ellipsis for i in index):
            raise TypeError("TableRows takes [segments, side, parameter, column], without '...'")
        table = self.rows[(slice(None),) + index[2:]] if len(index) > 2 else self.rows
        return table[self.keys[index[:2]]]

    def array(self) -> np.ndarray:
        """The gathered (n, 2, NP, 4) array (a new one)."""
        return self.rows[self.keys]

    copy = array

    def __array__(self, dtype=None, copy=None):
        out = self.array()
        return out if dtype is None else out.astype(dtype)


def writable_targets(st: "LipState") -> np.ndarray:
    """st.targets as an array a pass may change in place (gathered once if they are TableRows)."""
    if isinstance(st.targets, TableRows):
        st.targets = st.targets.array()
    return st.targets


@dataclass
class LipState:
    lang: CompiledLanguage
    base: np.ndarray            # (n,) base index (0 = pause)
    stressed: np.ndarray        # (n,) bool
    start: np.ndarray           # (n,) s
    end: np.ndarray             # (n,) s
    emotion_weights: dict[str, np.ndarray]   # recorded emotion -> (n, NP) weights (columns sum to 1)
    tension: np.ndarray         # (n,) index into qualifier names
    articulation: np.ndarray
    fps: float = 25.0
    rate: Optional[float] = None          # given speech rate (phones/s); None: measured
    rates: Optional[np.ndarray] = None    # (n,) per segment (a document's x-rate tags), else None
    trace: Optional[Trace] = None
    emotion_names: list = field(default_factory=list)    # the named emotions in use
    emotion_of: Optional[np.ndarray] = None   # (n,) index into emotion_names
    steady: Optional[np.ndarray] = None       # (n,) bool: outside every emotion change (None: one emotion)
    named_weights: dict = field(default_factory=dict)    # name -> {recorded emotion: (NP,) weights}
    emotion_sources: Optional[list] = None    # per segment [(name, coefficient, why)] (explain only)
    # per segment (compression, stretching, amplitude) factors of the emotions present, each weighed by
    # its coefficient x intensity (issue 30: no step at dominance); None: the named qualifiers above
    qualifier_factors: Optional[np.ndarray] = None
    # produced by passes
    left: Optional[np.ndarray] = None      # (n,) context segment index (-1 none)
    right: Optional[np.ndarray] = None
    targets: Optional[Any] = None          # (n, 2 sides, NP, 4: apex, middle, time, offset-side value):
                                           # an array, or TableRows while they are a table's rows
    kp_t: Optional[np.ndarray] = None      # (n, 3, NP) key point times
    kp_v: Optional[np.ndarray] = None      # (n, 3, NP) key point values
    kp_ok: Optional[np.ndarray] = None     # (n, 3) slot used
    gain_faps: list[int] = field(default_factory=list)   # FAP numbers with gain channels
    _kp_g: Optional[np.ndarray] = None     # (n, 3, G) gains: see kp_g
    gain_rows: Optional[tuple] = None      # (per key point a row of `table`, table (signatures, G)): kp_g as made
    gain_same: Optional[list] = None       # per gain channel, the first channel equal to it (None: unknown)
    frames: Optional[np.ndarray] = None    # (F,) frame times
    curves: Optional[np.ndarray] = None    # (F, NP)
    gain_curves: Optional[np.ndarray] = None   # (distinct gain curves, F): each once (see gains)
    gain_column: list = field(default_factory=list)   # per gain FAP, its row of gain_curves
    fap_table: Optional[Any] = None        # FapTable of the lip FAPs (FAP-major rows, float32 FAPU)
    tables: dict = field(default_factory=dict)               # recorded emotion -> compiled Table
    lookup: Optional[object] = None        # table -> targets, in this utterance's contexts (targets pass)
    rate_used: Optional[tuple] = None      # (phones/s, ratio to normal, factor)
    lip_faps: list = field(default_factory=list)             # FAP numbers the lips drive

    @property
    def n(self) -> int:
        return len(self.base)

    @property
    def kp_g(self) -> Optional[np.ndarray]:
        """(n, 3, G) gains at the key points. The correlation pass makes them as one row per distinct
        set of matching rules (gain_rows); the (n, 3, G) array is made only when something reads it
        (interpolation reads the distinct channels alone: gains_at)."""
        if self._kp_g is None and self.gain_rows is not None:
            of, table = self.gain_rows
            self._kp_g = table[of].reshape(self.kp_ok.shape + (table.shape[1],))
        return self._kp_g

    @kp_g.setter
    def kp_g(self, value: Optional[np.ndarray]) -> None:
        self._kp_g, self.gain_rows = value, None

    def gains_at(self, channels: list[int]) -> np.ndarray:
        """(n x 3, len(channels)) gains of some channels at every key point slot."""
        if self._kp_g is None and self.gain_rows is not None:
            of, table = self.gain_rows
            return table[:, channels][of]
        g = self.kp_g
        return g.reshape(-1, g.shape[2])[:, channels]

    @property
    def gains(self) -> Optional[np.ndarray]:
        """(F, G) the gain curve of each gain FAP (for inspection: FAPs that always get the same gain
        share one row of gain_curves, read by `gain`)."""
        return None if self.gain_curves is None else self.gain_curves[self.gain_column].T

    def gain(self, g: int) -> np.ndarray:
        """(F,) the gain curve of gain FAP g (st.gain_faps[g]): a row of gain_curves, not a copy."""
        return self.gain_curves[self.gain_column[g]]

    @property
    def faps(self) -> Optional[np.ndarray]:
        """(F, 68) lip FAPs (for inspection; the composition reads fap_table's rows)."""
        return None if self.fap_table is None else self.fap_table.dense()

    @cached_property
    def code(self) -> np.ndarray:
        """(n,) phoneme type code of each segment (base never changes: computed once)."""
        return self.lang.type_code[self.base]

    @cached_property
    def stressed_idx(self) -> np.ndarray:
        """(n,) stress as an index (0/1) into per-stress tables."""
        return self.stressed.astype(np.intp)

    @cached_property
    def is_vowel(self) -> np.ndarray:
        return self.code == VOWEL_CODE

    @cached_property
    def is_consonant(self) -> np.ndarray:
        return self.code == CONSONANT_CODE

    @cached_property
    def is_pause(self) -> np.ndarray:
        return self.code == PAUSE_CODE

    @property
    def duration(self) -> float:
        return float(self.end[-1]) if self.n else 0.0

    def record(self, pass_name: str) -> None:
        if self.trace is not None and self.kp_v is not None:
            self.trace.snapshots.append((pass_name, self.kp_v.copy()))


def prev_index(mask: np.ndarray) -> np.ndarray:
    """For each position, the index of the nearest earlier position where mask is true (-1 if none)."""
    n = len(mask)
    idx = np.where(mask, np.arange(n), -1)
    acc = np.maximum.accumulate(idx)
    out = np.empty(n, dtype=np.int64)
    out[0] = -1
    out[1:] = acc[:-1]
    return out


def next_index(mask: np.ndarray) -> np.ndarray:
    """For each position, the index of the nearest later position where mask is true (-1 if none)."""
    rev = prev_index(mask[::-1])[::-1]
    n = len(mask)
    return np.where(rev >= 0, n - 1 - rev, -1)
