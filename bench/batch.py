"""Benchmark of `moue batch` (docs/batch.md): 1,000 short sentences with -j 1 and -j 2 against a shell
loop of `moue animate` (measured on 30 sentences, per document), and the memory of a worker.

    python bench/batch.py [N]

Prints documents per second for each, and the largest child process's peak RSS (a -j 1 worker).
"""

from __future__ import annotations

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

WORDS = "la mamma mostra il quadro nuovo al gatto che dorme sul divano rosso domani andiamo al mare".split()


def sentence(i: int) -> str:
    return " ".join(WORDS[(i * 7 + k) % len(WORDS)] for k in range(6 + i % 5))


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        m = tmp / "m.csv"
        m.write_text("id,text\n" + "".join(f"s{i},{sentence(i)}\n" for i in range(n)))
        for jobs in (1, 2):
            t = time.perf_counter()
            subprocess.run([sys.executable, "-m", "moue", "batch", str(m), "-o", str(tmp / f"o{jobs}"), "-j",
                            str(jobs), "-q"], check=True, capture_output=True)
            dt = time.perf_counter() - t
            print(f"moue batch -j {jobs}: {n} documents in {dt:.1f} s = {n / dt:.1f} documents/s")
        rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        k = 30
        t = time.perf_counter()
        for i in range(k):
            subprocess.run(["moue", "animate", "--text", sentence(i), "-o", str(tmp / f"loop{i}.fap"), "-q"],
                           check=True, capture_output=True)
        dt = (time.perf_counter() - t) / k
        print(f"shell loop of moue animate: {1 / dt:.1f} documents/s ({dt:.2f} s each, measured on {k})")
        print(f"largest child process peak RSS: {rss:.0f} MB")


if __name__ == "__main__":
    main()
