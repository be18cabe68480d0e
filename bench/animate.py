"""Benchmark of `moue animate`: APML -> .fap end to end on about an hour of speech (built-in timing).

    python bench/animate.py

Prints: speech timing time; everything after speech timing (tag spans, expressions, lips, composition,
.fap text) and its x real time; traced peak memory; one 3-second sentence warm; and the wall time of
the `moue animate` command, cold, on a short sentence.
"""

from __future__ import annotations

import gc
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

from moue.pipeline import animate
from moue.apml.parse import parse_apml
from moue.apml.timing import apply_doc_pauses
from moue.io.fapfile import fap_blocks
from moue.kb.load import load_kb
from moue.speech.builtin import text_to_utterance

SENTENCES = [
    ('<theme affect="joy">la mamma mostra il quadro nuovo</theme>', '<rheme><emphasis>bello</emphasis>, davvero.</rheme>'),
    ('<theme affect="anger" delay="40%" duration="40%" onset="4" offset="4" intensity="1.5">il gatto ha rotto '
     'la bottiglia</theme>', '<rheme affect="sadness">e adesso piango</rheme>'),
    ('<theme>domani andiamo al mare</theme>', '<rheme affect="surprise" intensity="0.5">con tutta la famiglia!</rheme>'),
]


def document(minutes: float) -> str:
    parts, n = ["<apml>"], 0
    while n < minutes * 60 / 2.6:          # a performative of two tags lasts about 2.6 s
        theme, rheme = SENTENCES[n % len(SENTENCES)]
        parts.append(f'<performative type="inform">{theme} {rheme}</performative>\n')
        n += 1
    parts.append("</apml>")
    return "".join(parts)


def after_timing(kb, doc, utt):
    """What `moue animate` does after speech timing, up to the bytes of the .fap file (streamed to
    the writer block by block, as the command does; here they are only counted)."""
    res = animate(kb, utt, doc)
    return sum(len(b) for b in fap_blocks(res.table, 25.0))


def main() -> None:
    kb = load_kb()
    lk = kb.language("it")
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "long.apml"
        path.write_text(document(60), encoding="utf-8")
        doc = parse_apml(path)
        t0 = time.perf_counter()
        utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
        t_speech = time.perf_counter() - t0
        after_timing(kb, doc, utt)
        walls = []
        for _ in range(3):
            gc.collect()
            t0 = time.perf_counter()
            after_timing(kb, doc, utt)
            walls.append(time.perf_counter() - t0)
        gc.collect()
        tracemalloc.start()
        after_timing(kb, doc, utt)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        w = min(walls)
        print(f"long document: {len(doc.tags)} tags, {len(utt.phones)} phonemes, {utt.duration / 60:.1f} min of speech")
        print(f"  built-in speech timing: {t_speech * 1000:.0f} ms")
        print(f"  after speech timing (expressions, lips, composition, .fap text): {w * 1000:.0f} ms = "
              f"{utt.duration / w:,.0f}x real time; traced peak {peak / 2**20:.0f} MB; "
              f"process max RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
        short = Path(tmp) / "short.apml"
        short.write_text("<apml>" + "".join(f"<performative>{a} {b}</performative>" for a, b in SENTENCES[:1]) + "</apml>")
        sdoc = parse_apml(short)
        sutt, _ = apply_doc_pauses(text_to_utterance(lk, sdoc.text), sdoc, lk)
        times = []
        for _ in range(50):
            t0 = time.perf_counter()
            d = parse_apml(short)
            u, _ = apply_doc_pauses(text_to_utterance(lk, d.text), d, lk)
            after_timing(kb, d, u)
            times.append(time.perf_counter() - t0)
        print(f"one {sutt.duration:.1f} s sentence, warm, APML -> .fap text: median {statistics.median(times) * 1000:.1f} ms")
        cmd = [sys.executable, "-m", "moue", "animate", str(short), "-o", str(Path(tmp) / "o.fap"), "-q"]
        env = {**os.environ, "MOUE_CACHE_DIR": str(Path(tmp) / "cache")}
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, env=env)                 # no caches: parse, validate, snapshot
        first = time.perf_counter() - t0
        cold = []
        for _ in range(5):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, env=env)
            cold.append(time.perf_counter() - t0)
        base = []
        for _ in range(5):
            t0 = time.perf_counter()
            subprocess.run([sys.executable, "-c", "pass"], check=True)
            base.append(time.perf_counter() - t0)
        print(f"`moue animate` on that sentence, new process: median {statistics.median(cold):.2f} s wall "
              f"(the very first run, with no cache: {first:.2f} s; `python -c pass` alone: "
              f"{statistics.median(base):.2f} s)")


if __name__ == "__main__":
    main()
