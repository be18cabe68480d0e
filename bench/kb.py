"""Benchmark: load + validate the full knowledge base (all stages, lints included).

    python bench/kb.py

Prints the warm time in one process (best of 20: the parse cache holds every file's data), the time of
a new process with the on-disk parse cache (MOUE_CACHE_DIR, default ~/.cache/moue), and the time with
no cache at all (every file parsed from YAML).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

from moue.kb.load import load_kb


def main() -> None:
    load_kb()
    warm = []
    for _ in range(20):
        t0 = time.perf_counter()
        kb = load_kb()
        warm.append(time.perf_counter() - t0)
    n_docs = len(kb.docs)
    lines = sum(d.text.count("\n") for d in kb.docs.values())
    print(f"full KB: {n_docs} files, {lines} lines, {len(kb.languages)} languages, {len(kb.warnings)} warnings")
    print(f"load + validate, warm (same process): {min(warm) * 1000:.0f} ms (median {sorted(warm)[10] * 1000:.0f} ms)")
    code = "import time; t=time.perf_counter(); from moue.kb.load import load_kb; load_kb(); print(time.perf_counter()-t)"
    disk = float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
    print(f"new process, imports + load + validate, disk parse cache: {disk * 1000:.0f} ms")
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "MOUE_CACHE_DIR": ""}
        cold = float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                                    env=env, cwd=tmp).stdout)
    print(f"new process, no cache (every file parsed from YAML): {cold * 1000:.0f} ms")


if __name__ == "__main__":
    main()
