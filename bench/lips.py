"""Benchmark: one hour of Italian speech through every lip pass to FAP frames at 25 fps, on one core.

    python bench/lips.py [--minutes 60] [--emotion mild-joy]

Prints wall time, x real time, and peak memory (tracemalloc for Python + numpy allocations, and the
process's max RSS). The utterance is a generated sequence of CV/CVC syllables with Festival-Italian
mean durations (docs/sources.md#festival-italian-durations) and a pause every ~12 syllables.
"""

from __future__ import annotations

import argparse
import gc
import resource
import time
import tracemalloc

import numpy as np

from moue.kb.load import load_kb
from moue.kb.model.symbols import LangSymbols
from moue.lips.run import run_lips
from moue.utterance import Phone, Utterance

DUR = {"a": .064, "a1": .102, "e": .063, "e1": .065, "i": .060, "i1": .069, "o": .067, "o1": .081, "u": .061,
       "u1": .087, "p": .078, "t": .080, "k": .087, "b": .066, "d": .069, "g": .066, "f": .088, "s": .081,
       "v": .055, "m": .054, "n": .053, "l": .044, "r": .042, "tS": .101, "S": .080, "#": .300}


def utterance(kb, seconds: float, seed: int = 1) -> Utterance:
    rng = np.random.default_rng(seed)
    sym = LangSymbols.of(kb.language("it").manifest)
    cons = ["p", "t", "k", "b", "d", "g", "f", "s", "v", "m", "n", "l", "r", "tS", "S"]
    vows = ["a", "e", "i", "o", "u"]
    phones, t = [], 0.0
    phones.append(Phone("#", "pause", False, 0.0, 0.3)); t = 0.3
    n = 0
    while t < seconds:
        for s in (cons[rng.integers(len(cons))], vows[rng.integers(len(vows))] + ("1" if rng.random() < .35 else "")):
            d = DUR[s] * rng.uniform(0.7, 1.3)
            base, stressed = sym.parse(s)
            phones.append(Phone(s, base, stressed, t, t + d)); t += d
        n += 1
        if n % 12 == 0:
            phones.append(Phone("#", "pause", False, t, t + 0.3)); t += 0.3
    return Utterance("it", phones)


def measure(kb, utt, emotion, repeat=5):
    """(best wall time of `repeat` runs, traced peak of one more run with tracemalloc on, state)."""
    walls = []
    for _ in range(repeat):
        gc.collect()
        t0 = time.perf_counter()
        st = run_lips(kb, utt, emotion=emotion)
        walls.append(time.perf_counter() - t0)
    del st
    gc.collect()
    tracemalloc.start()
    st = run_lips(kb, utt, emotion=emotion)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return min(walls), peak, st


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=60)
    ap.add_argument("--emotion", default="neutral")
    args = ap.parse_args()
    kb = load_kb()
    run_lips(kb, utterance(kb, 5), emotion=args.emotion)           # warm: compile tables
    for minutes in sorted({1.0, args.minutes}):
        utt = utterance(kb, minutes * 60)
        wall, peak, st = measure(kb, utt, args.emotion)
        print(f"{minutes:g} min ({len(utt.phones)} phonemes, {len(st.frames)} frames, emotion {args.emotion}): "
              f"{wall * 1000:.1f} ms = {utt.duration / wall:,.0f}x real time; traced peak {peak / 2**20:.1f} MB")
    print(f"process max RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
