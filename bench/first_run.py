"""Benchmark: issue 32's targets, the times a user waits for on a fresh install and afterwards.

    python bench/first_run.py [--runs 5]

Each command runs in a new process of this interpreter (`python -m moue`, no shell or version-manager
shim in front of it), the median of --runs runs, with its peak memory (max RSS):
- first run: an empty cache folder every run (MOUE_CACHE_DIR), so the KB is parsed, validated and its
  viseme tables computed: `moue validate`, `moue animate --text ciao`, `moue convert x.fap --format livelink`;
- warm: the cache filled by the run before: `moue --help`, `moue animate --text ciao`, `moue validate`.
Also the floor under all of them: the interpreter alone and `import numpy`; and the same without
`site` (python -S): no .pth file runs at start, as on a machine without this sandbox's hooks.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(args: list[str], env: dict, cwd: str) -> tuple[float, float]:
    """(seconds, peak MB) of one process."""
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, *args], env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    seconds = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"failed: {' '.join(args)}")
    return seconds, usage.ru_maxrss / 1024


def _no_site_path() -> str:
    """PYTHONPATH for `python -S`: this interpreter's site-packages and the folder moue is imported from."""
    import sysconfig
    import moue
    return os.pathsep.join([str(Path(moue.__file__).resolve().parents[1]), sysconfig.get_paths()["purelib"],
                            sysconfig.get_paths()["platlib"]])


def median(args: list[str], runs: int, cache: Path, fresh: bool, cwd: str) -> tuple[float, float]:
    times, mems = [], []
    env = {**os.environ, "MOUE_CACHE_DIR": str(cache)}
    if args[0] == "-S":
        env["PYTHONPATH"] = _no_site_path()
    for _ in range(runs):
        if fresh:
            shutil.rmtree(cache, ignore_errors=True)
        s, m = run(args, env, cwd)
        times.append(s)
        mems.append(m)
    return statistics.median(times), max(mems)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    runs = ap.parse_args().runs
    # an installed wheel has its modules compiled (pip writes the .pyc); a checkout run with
    # PYTHONDONTWRITEBYTECODE would compile every edited module in every process measured
    import compileall
    import moue
    compileall.compile_dir(str(Path(moue.__file__).parent), quiet=1)
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "cache"
        fap = Path(tmp) / "anger.fap"
        subprocess.run([sys.executable, "-m", "moue", "animate", str(ROOT / "examples" / "anger.apml"), "-o", str(fap),
                        "-q"], check=True, env={**os.environ, "MOUE_CACHE_DIR": ""})
        out = str(Path(tmp) / "o")
        rows = [
            ("interpreter alone", ["-c", "pass"], False, None),
            ("import numpy", ["-c", "import numpy"], False, None),
            ("first moue validate", ["-m", "moue", "validate"], True, (3.0, 200)),
            ("first moue animate --text ciao", ["-m", "moue", "animate", "--text", "ciao", "-o", out + ".fap"], True,
             (1.5, None)),
            ("first moue convert x.fap --format livelink", ["-m", "moue", "convert", str(fap), "--format", "livelink",
                                                           "-o", out + ".csv"], True, (1.5, None)),
            ("warm moue --help", ["-m", "moue", "--help"], False, (0.15, None)),
            ("warm moue animate --text ciao", ["-m", "moue", "animate", "--text", "ciao", "-o", out + ".fap"], False,
             (0.25, None)),
            ("warm moue validate", ["-m", "moue", "validate"], False, (1.0, None)),
            # without `site` (python -S, the packages on PYTHONPATH): no .pth file runs, as on a machine
            # whose site-packages has none of this sandbox's (its certifi hook costs every start 50 ms)
            ("no site: interpreter alone", ["-S", "-c", "pass"], False, None),
            ("no site: import numpy", ["-S", "-c", "import numpy"], False, None),
            ("no site: warm moue animate --text ciao", ["-S", "-m", "moue", "animate", "--text", "ciao", "-o",
                                                        out + ".fap"], False, (0.25, None)),
        ]
        print(f"| command (median of {runs}, this interpreter) | seconds | peak MB | target |")
        print("|---|---|---|---|")
        for name, args, fresh, target in rows:
            if not fresh:
                env = {**os.environ, "MOUE_CACHE_DIR": str(cache)}
                if args[0] == "-S":
                    env["PYTHONPATH"] = _no_site_path()
                run(args, env, tmp)      # fill the cache first
            s, m = median(args, runs, cache, fresh, tmp)
            want = "" if target is None else f"<= {target[0]:g} s" + (f", <= {target[1]} MB" if target[1] else "")
            print(f"| {name} | {s:.2f} | {m:.0f} | {want} |")


if __name__ == "__main__":
    main()
