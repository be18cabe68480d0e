"""Benchmark: install time and venv size of moue, core and with every extra (issue 34).

    python bench/install.py [--runs 3] [--no-cache]

Each run makes a new venv, times `pip install <repo>` (core) or `pip install '<repo>[all]'`, and measures
the venv's size on disk (du), with and without the empty venv's own pip and setuptools. pip's wheel cache
is used unless --no-cache (then everything is downloaded, as on a fresh machine). Prints the median.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def size(path: Path) -> int:
    return int(subprocess.run(["du", "-sb", str(path)], capture_output=True, text=True, check=True).stdout.split()[0])


def one(spec: str, cache: bool) -> tuple[float, int, int]:
    with tempfile.TemporaryDirectory() as tmp:
        venv = Path(tmp) / "v"
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        empty = size(venv)
        cmd = [str(venv / "bin" / "pip"), "install", "-q", "--disable-pip-version-check", spec]
        if not cache:
            cmd.insert(3, "--no-cache-dir")
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True)
        return time.perf_counter() - t0, size(venv), empty


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--no-cache", action="store_true")
    args = ap.parse_args()
    for name, spec in (("core", str(ROOT)), ("all", f"{ROOT}[all]")):
        runs = [one(spec, not args.no_cache) for _ in range(args.runs)]
        t = statistics.median(r[0] for r in runs)
        total = statistics.median(r[1] for r in runs)
        empty = statistics.median(r[2] for r in runs)
        print(f"{name:5s} install {t:5.1f} s (median of {args.runs})   venv {total / 1e6:6.1f} MB "
              f"({(total - empty) / 1e6:6.1f} MB beyond an empty venv of {empty / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
