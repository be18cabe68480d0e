"""Benchmark of the avatar exports (docs/avatars.md) on about an hour of speech (built-in timing).

    python bench/avatars.py

Prints: `animate` time (after timing) for the hour; per format, the export time and its share of it;
the mouth-cue changes per second on a 1-minute text before and after the minimum hold.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from animate import document  # noqa: E402

from moue.animate import animate  # noqa: E402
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


def main() -> None:
    kb = load_kb()
    with tempfile.TemporaryDirectory() as tmp:
        doc, utt = utterance(kb, 60, tmp)
        t = time.perf_counter()
        res = animate(kb, utt, doc)
        t_anim = time.perf_counter() - t
        print(f"animate (after timing), {utt.duration / 60:.1f} min: {t_anim:.2f} s")
        t = time.perf_counter()
        a = avatar(kb, dense_ints(res.table), 25.0, utt)
        t_av = time.perf_counter() - t
        print(f"controls and cues (shared by every format): {t_av:.2f} s ({t_av / t_anim:.0%} of animate)")
        for fmt, ext in FORMATS:
            t = time.perf_counter()
            text = render(a, fmt, Path("x" + ext))
            dt = time.perf_counter() - t
            print(f"  {fmt:12s} {dt:6.2f} s  ({(dt + t_av) / t_anim:.0%} of animate)  {len(text) / 1e6:7.1f} MB")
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
