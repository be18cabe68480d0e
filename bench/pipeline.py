"""Benchmark of issue #20 item 4: the 1-hour pipeline from a timing file, on one core.

    python bench/pipeline.py [--profile | --stages]

The input is a held-out phoneme sequence: the 255 words of tests/data/it_words_heldout.txt (never used to
tune the built-in model), in sentences of 4-11 words drawn with a fixed seed, timed by the built-in model
and written as the TSV of `moue phonemes` (SYMBOL, START, END). The first minute of it is the short file.

What is timed is `moue animate --timing long.tsv -o long.fap` run in this process (moue.cli.main: the KB
from its snapshot, read the file, build the utterance, the face's behaviours, the lips, compose, write the
.fap atomically). t(1 h) - t(1 min) cancels start-up, the KB and the first calls' caches.
Prints both times, the difference as x real time, the traced peak (tracemalloc) of the 1-hour run, and the
peak RSS of a fresh process that runs it (`moue animate` itself), and the same of the hour as an APML
document (half of it in a joyful theme, the built-in speech). `--stages`: the 1-hour run stage by stage
(best of 5 each); `--profile`: cProfile of one 1-hour run.
"""

from __future__ import annotations

import gc
import random
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import moue
from moue.cli import main as main_cli
from moue.speech.builtin import text_to_utterance

ROOT = Path(__file__).resolve().parents[1]
RUNS = 5


def heldout_text(minutes: float) -> str:
    words = (ROOT / "tests" / "data" / "it_words_heldout.txt").read_text(encoding="utf-8").split()
    rng = random.Random(20)
    sentences = []
    while len(sentences) * 3.45 < minutes * 60:       # a sentence of 4-11 words lasts about 3.45 s
        sentences.append(" ".join(rng.choice(words) for _ in range(rng.randint(4, 11))) + ".")
    return " ".join(sentences)


def write_inputs(kb, tmp: Path) -> tuple[Path, Path, float, float]:
    utt = text_to_utterance(kb.language("it"), heldout_text(61))
    long_ = tmp / "long.tsv"
    long_.write_text(utt.tsv(), encoding="utf-8")
    lines = [line for line in utt.tsv().splitlines(keepends=True) if float(line.split("\t")[2]) <= 60.0]
    short = tmp / "short.tsv"
    short.write_text("".join(lines), encoding="utf-8")
    return long_, short, utt.duration, float(lines[-1].split("\t")[2])


def pipeline(kb, path: Path, out: Path) -> None:
    if main_cli(["animate", "--timing", str(path), "--lang", "it", "-o", str(out), "-q"]) != 0:
        raise SystemExit("moue animate failed")


def best(kb, path: Path, out: Path) -> float:
    walls = []
    for _ in range(RUNS):
        gc.collect()
        t0 = time.perf_counter()
        pipeline(kb, path, out)
        walls.append(time.perf_counter() - t0)
    return min(walls)


def stages(kb, path: Path) -> None:
    """The stages of `moue animate` on the hour, each timed alone (best of RUNS), as pipeline.animate runs them."""
    from moue.face.behaviour import behave
    from moue.face.compose import compose_written
    from moue.face.expressions import render
    from moue.heap import keep_freed_memory
    from moue.io.fapfile import fap_blocks
    from moue.lips.emotion_course import course
    from moue.lips.registry import _drops, plan
    from moue.lips.run import build_state
    from moue.pipeline import check_range
    from moue.speech.timing import read_timing
    keep_freed_memory()                                      # as the command does
    best: dict[str, float] = {}
    for _ in range(RUNS):
        def timed(name, f, *a, **k):
            gc.collect()
            t0 = time.perf_counter()
            r = f(*a, **k)
            best[name] = min(best.get(name, 1e9), time.perf_counter() - t0)
            return r
        utt = timed("read the timing file", read_timing, kb, path, "it")
        mix = timed("emotion course", course, kb, utt, [], "neutral", None, 25.0, explain=False, path="")
        st = timed("lip state", build_state, kb, utt, course=mix, fps=25.0)
        for k, (m, params) in enumerate(plan(kb.pipeline)):
            st = timed(f"pass {m.run.__name__}", m.run, st, params)
            for name in _drops(kb.pipeline)[k]:
                setattr(st, name, None)
        st.gains = st.curves = None                          # as an outputs-only run lets them go
        n = len(st.frames)
        acts = timed("blinks, gaze, head", behave, kb, None, 0, utt, [], [], 25.0, n)
        expr = timed("render expressions", render, acts.instances, n, kb.face.overlap)
        table = timed("compose, range check, rounding", compose_written, kb, st, expr, acts.extras(),
                      [st.fap_table], lambda block, a: check_range(block, 25.0, "", a))
        timed(".fap text", lambda: sum(len(b) for b in fap_blocks(table, 25.0, "long")))
    for name, t in best.items():
        print(f"{t * 1000:8.1f} ms  {name}")
    print(f"{sum(best.values()) * 1000:8.1f} ms  sum (the file's write not included)")


def main() -> None:
    kb = moue.load_kb()
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        long_, short, d_long, d_short = write_inputs(kb, tmp)
        out = tmp / "o.fap"
        pipeline(kb, short, out)                                   # warm: caches, first imports
        if "--stages" in sys.argv:
            stages(kb, long_)
            return
        if "--profile" in sys.argv:
            import cProfile
            import pstats
            prof = cProfile.Profile()
            prof.enable()
            pipeline(kb, long_, out)
            prof.disable()
            pstats.Stats(prof).sort_stats("cumulative").print_stats(45)
            pstats.Stats(prof).sort_stats("tottime").print_stats(30)
            return
        t_short = best(kb, short, out)
        t_long = best(kb, long_, out)
        speech = d_long - d_short
        diff = t_long - t_short
        gc.collect()
        tracemalloc.start()
        pipeline(kb, long_, out)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        n = sum(1 for _ in long_.open())
        print(f"input: {n} phonemes, {d_long / 60:.1f} min ({long_.stat().st_size / 2**20:.1f} MB TSV); "
              f"short: the first {d_short:.1f} s; output {out.stat().st_size / 2**20:.1f} MB .fap")
        print(f"t(1 h) = {t_long * 1000:.0f} ms, t(1 min) = {t_short * 1000:.0f} ms (best of {RUNS})")
        print(f"t(1 h) - t(1 min) = {diff * 1000:.0f} ms for {speech / 60:.1f} min = {speech / diff:,.0f}x real time")
        print(f"traced peak of the 1-hour run: {peak / 2**20:.0f} MB")
        rss = []
        for path in (short, long_):
            # VmHWM: the peak of this process's own memory (ru_maxrss would carry this bench's over exec)
            cmd = [sys.executable, "-c", "import sys; from moue.cli import main; rc = main(sys.argv[1:]); "
                   "print([l for l in open('/proc/self/status') if l.startswith('VmHWM')][0].split()[1])",
                   "animate", "--timing", str(path), "-o", str(tmp / "c.fap"), "-q", "--lang", "it"]
            run = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=tmp)     # the installed KB
            rss.append(int(run.stdout.split()[-1]) / 1024)
        print(f"`moue animate` peak RSS: {rss[1]:.0f} MB for 1 h, {rss[0]:.0f} MB for 1 min "
              f"(difference {rss[1] - rss[0]:.0f} MB)")
        # the same hour as an APML document read by the built-in speech, half of it in an affect (the
        # emotion's transitions, the face regions, the text's utterance): one run, its wall time and RSS
        text = heldout_text(61)
        half = text.rfind(". ", 0, len(text) // 2) + 1
        apml = tmp / "long.apml"
        apml.write_text(f'<?xml version="1.0"?>\n<apml xml:lang="it"><performative type="inform"><theme '
                        f'affect="joy">{text[:half]}</theme><rheme>{text[half:]}</rheme></performative></apml>\n',
                        encoding="utf-8")
        cmd[cmd.index("--timing"):cmd.index("--timing") + 2] = [str(apml)]
        t0 = time.perf_counter()
        run = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=tmp)
        print(f"an hour of APML with an affect (built-in speech): {time.perf_counter() - t0:.2f} s whole "
              f"process, peak RSS {int(run.stdout.split()[-1]) / 1024:.0f} MB")


if __name__ == "__main__":
    main()
