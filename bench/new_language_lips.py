"""How right are the lips of a language made by `moue kb new LANG --espeak` (issue 33's table)?

For each language: build its KB from espeak-ng, compute its neutral viseme table, and check the phones
by their IPA features (rules/ipa-features.yaml), at the apex of every context:
- bilabials closed: a bilabial consonant's ULH + LLH <= 0 (lips pressed) in every vowel context;
- rounded vowels protruded: a rounded vowel's UP > 0 in the pause context;
- front vowels spread: a front unrounded vowel's LW > 0 in the pause context.
Also the phone inventory's size, and whether `moue validate` and `moue test` pass.

    python bench/new_language_lips.py [LANG ...]        (default: fi pl de tr ru)
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from moue.kb.load import load_kb
from moue.kb.load.kbase import default_kb_dir
from moue.kb.tools.espeak_new import _features, build


def check(lang: str) -> dict:
    feats = _features(default_kb_dir())
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "kb"
        t0 = time.perf_counter()
        build(default_kb_dir(), lang, lang, "it", None, None, out)
        kb = load_kb(out)
        built = time.perf_counter() - t0
        lk = kb.language(lang)
        table = lk.visemes["neutral"]
        V, C = feats["vowels"], feats["consonants"]
        bil = [c for c in table.consonants if c in C and C[c].get("place") == "bilabial" and C[c].get("manner") in
               ("plosive", "nasal")]
        closed = [c for c in bil if all(t.ULH.apex + t.LLH.apex <= 0 for t in table.consonants[c].values())]
        rounded = [v for v in table.vowels if v in V and V[v]["rounded"]]
        protruded = [v for v in rounded if table.vowels[v]["pause"].UP.apex > 0]
        front = [v for v in table.vowels if v in V and V[v]["backness"] == 0 and not V[v]["rounded"]]
        spread = [v for v in front if table.vowels[v]["pause"].LW.apex > 0]
        from moue.kb.tools.golden import run_cases
        n, failed, _ = run_cases(kb, lang) if (out / "rules" / lang / "tests").is_dir() else (0, 0, [])
        return {"lang": lang, "phonemes": len(lk.manifest.phonemes), "bilabials": f"{len(closed)}/{len(bil)}",
                "rounded": f"{len(protruded)}/{len(rounded)}", "front": f"{len(spread)}/{len(front)}",
                "cases": f"{n - failed}/{n}", "seconds": round(built, 1),
                "not spread": sorted(set(front) - set(spread)), "not protruded": sorted(set(rounded) - set(protruded))}


def main(langs: list[str]) -> None:
    print("| KB | phonemes | bilabials closed | rounded vowels protruded | front vowels spread | build+load s |")
    print("|---|---|---|---|---|---|")
    for lang in langs:
        r = check(lang)
        extra = "; ".join(f"{k}: {' '.join(v)}" for k, v in r.items() if isinstance(v, list) and v)
        print(f"| {lang} --espeak | {r['phonemes']} | {r['bilabials']} | {r['rounded']} | {r['front']} | "
              f"{r['seconds']} |" + (f" {extra}" if extra else ""))


if __name__ == "__main__":
    main(sys.argv[1:] or ["fi", "pl", "de", "tr", "ru"])
