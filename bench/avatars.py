"""Benchmark of the avatar exports (docs/avatars.md) on about an hour of speech (built-in timing).

    python bench/avatars.py

Prints: the time of `moue animate -o x.fap` for the hour (speech timing, then everything up to the .fap
text; best of 3); per format, the export time (the controls and cues every format shares, then the
writer; best of 3) and its share of that; the mouth-cue changes per second on a 1-minute text before
and after the minimum hold.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from animate import after_timing, document  # noqa: E402

from moue.pipeline import animate  # noqa: E402
from moue.apml.parse import parse_apml  # noqa: E402
from moue.apml.timing import apply_doc_pauses  # noqa: E402
from moue.kb.load import load_kb  # noqa: E402
from moue.speech.builtin import text_to_utterance  # noqa: E402
from moue.targets import compute as C  # noqa: E402
from moue.targets.export import avatar, dense_ints, render  # noqa: E402

FORMATS = [("livelink", ".csv"), ("arkit", ".json"), ("talkinghead", ".json"), ("oculus", ".json"),
           ("rhubarb", ".json"), ("moho", ".dat"), ("polly", ".jsonl")]


def utterance(kb, minutes, tmp):
    path = Path(tmp) / f"d{minutes}.apml"
    path.write_text(document(minutes), encoding="utf-8")
    doc = parse_apml(path)
    lk = kb.language("it")
    utt, _ = apply_doc_pauses(text_to_utterance(lk, doc.text, str(path)), doc, lk)
    return doc, utt


def best(f, n=3):
    walls = []
    for _ in range(n):
        t = time.perf_counter()
        out = f()
        walls.append(time.perf_counter() - t)
    return min(walls), out


def main() -> None:
    kb = load_kb()
    with tempfile.TemporaryDirectory() as tmp:
        t_timing, (doc, utt) = best(lambda: utterance(kb, 60, tmp))
        t_after, _ = best(lambda: after_timing(kb, doc, utt))
        t_fap = t_timing + t_after
        print(f"moue animate -o x.fap, {utt.duration / 60:.1f} min of speech: {t_fap:.2f} s (speech timing "
              f"{t_timing:.2f} s, the rest {t_after:.2f} s)")
        res = animate(kb, utt, doc)
        t_av, a = best(lambda: avatar(kb, None, 25.0, utt, table=res.table))
        print(f"controls and cues (shared by every format): {t_av:.2f} s ({t_av / t_fap:.0%} of animate)")
        for fmt, ext in FORMATS:
            dt, text = best(lambda: render(a, fmt, Path("x" + ext)))
            print(f"  {fmt:12s} writer {dt:5.2f} s, export {t_av + dt:5.2f} s = {(dt + t_av) / t_fap:4.0%} of animate"
                  f"  {len(text) / 1e6:7.1f} MB")
        doc, utt = utterance(kb, 1, tmp)
        res = animate(kb, utt, doc)
        src = C.Sources(kb, dense_ints(res.table))
        raw = C.phone_cues(kb, utt, src, 25.0)

        def changes(cues):
            return sum(1 for x, y in zip(cues, cues[1:]) if (x.viseme, x.shape) != (y.viseme, y.shape))
        merged = C.hold(raw, 1e-9, set())
        held = C.hold(raw, kb.cues.min_hold, set(kb.cues.protected))
        print(f"1-min text ({utt.duration:.1f} s): cue changes/s {changes(merged) / utt.duration:.1f} without the "
              f"hold, {changes(held) / utt.duration:.1f} with min_hold {kb.cues.min_hold} s")


if __name__ == "__main__":
    main()
