"""The normal speech rate of a language, measured as the lip model measures an utterance's rate
(moue.lips.speech_rate.measured_rate: phones per second of speech, pauses left out), on Festival's
speech of fixed Italian sentences: the paper's §5 example, the /'aba/ and /mamma/ words, and 60 sentences
of 4-11 held-out words (tests/data/it_words_heldout.txt, seed 20, as bench/pipeline.py draws them).
Prints the rate per source and overall, and the speech-rate factor that Festival's normal speech and
the built-in timing then get (issue 30 item 4: 1.00 +- 0.02 for normal speech).

    python bench/normal_rate.py            # needs Festival (apt-get install festival festvox-italp16k)
"""

from __future__ import annotations

import random
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

from moue.apml.parse import parse_apml  # noqa: E402
from moue.kb.load import load_kb  # noqa: E402
from moue.lips.speech_rate import factor_at  # noqa: E402
from moue.speech.builtin import text_to_utterance  # noqa: E402
from moue.speech.festival import festival_utterance  # noqa: E402


def sentences() -> list[str]:
    words = (ROOT / "tests" / "data" / "it_words_heldout.txt").read_text(encoding="utf-8").split()
    rng = random.Random(20)
    out = [parse_apml(ROOT / "examples" / "anger.apml").text, "aba", "mamma"]
    out += [" ".join(rng.choice(words) for _ in range(rng.randint(4, 11))) + "." for _ in range(60)]
    return out


def speech(utt) -> tuple[int, float]:
    phones = [p for p in utt.phones if p.base != "pause"]
    return len(phones), sum(p.end - p.start for p in phones)


def main() -> None:
    kb = load_kb()
    lk = kb.language("it")
    normal = lk.manifest.speech_rate.normal
    curve = kb.qualifiers.speech_rate.points
    for name, make in (("festival", lambda t: festival_utterance(lk, t)), ("builtin", lambda t: text_to_utterance(lk, t))):
        n = secs = 0.0
        ratios = []
        for text in sentences():
            k, s = speech(make(text))
            n, secs = n + k, secs + s
            ratios.append(k / s / normal)
        rate = n / secs
        print(f"{name}: {int(n)} phones in {secs:.1f} s of speech = {rate:.2f} phones/s; against the normal "
              f"{normal:g}: ratio {rate / normal:.3f}, factor {float(factor_at(curve, rate / normal)):.3f} "
              f"(per sentence: median ratio {np.median(ratios):.3f})")


if __name__ == "__main__":
    sys.exit(main())
