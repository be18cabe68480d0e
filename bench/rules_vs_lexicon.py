"""How many words of a language's lexicon file the rules alone read as the lexicon lists them.

    python bench/rules_vs_lexicon.py [--lang it] [--kb DIR] [--show KIND [--limit N]]

The lexicon (rules/it/lexicon.tsv) is the data a linguist counts a new stress or quality rule on:
a rule that raises this share reads the words no lexicon lists better too. Prints the share of
entries whose phones `G2P.by_rules` (the rewrite, stress and quality rules of speech.yaml, no
lexicon and no derivation) gives exactly, then the differing entries by kind: e/o (or s/z, ts/dz)
only, the stress position only, stress with its vowel's quality or a glide (one mistake of stress
usually brings the other), or other. --show KIND lists the words of one kind with both readings.

On 2026-12-13 (sixth session) the Italian rules read 74.91 % of lexicon.tsv as listed before
the stress and quality rules counted on it, and 84.84 % after them.
"""

from __future__ import annotations

import argparse
from collections import Counter
from pathlib import Path

from moue.errors import MoueError
from moue.kb.load import load_kb
from moue.speech.builtin import g2p_for

NORMAL = {"E": "e", "O": "o", "z": "s", "dz": "ts", "j": "i", "w": "u"}


def kind(ours: list[str], listed: list[str]) -> str:
    """The kind of difference between the rules' phones and the lexicon's."""
    strip = [p.rstrip("1") for p in ours], [p.rstrip("1") for p in listed]
    if len(ours) == len(listed) and [p.endswith("1") for p in ours] == [p.endswith("1") for p in listed]:
        pairs = {frozenset((a, b)) for a, b in zip(*strip) if a != b}
        names = {frozenset("eE"): "e/o", frozenset("oO"): "e/o", frozenset("sz"): "s/z",
                 frozenset(("ts", "dz")): "ts/dz"}
        return "+".join(sorted({names.get(p, "other") for p in pairs}))
    if strip[0] == strip[1]:
        return "stress"
    if [NORMAL.get(p, p) for p in strip[0]] == [NORMAL.get(p, p) for p in strip[1]]:
        return "stress+quality or glide"
    return "other"


def compare(lk, g2p, show: str | None = None, limit: int = 50) -> tuple[int, int, Counter, list[str]]:
    """(entries, entries the rules read as listed, differences by kind, lines of the kind `show`)."""
    kinds, shown, n, same = Counter(), [], 0, 0
    for line in lk.lexicon_file.read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        word, phones = line.split("\t")
        listed, ours = phones.split(), g2p.by_rules(word)
        n += 1
        if ours == listed:
            same += 1
            continue
        k = kind(ours, listed)
        kinds[k] += 1
        if show == k and len(shown) < limit:
            shown.append(f"  {word:20s} rules {' '.join(ours):32s} lexicon {' '.join(listed)}")
    return n, same, kinds, shown


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lang", default="it")
    ap.add_argument("--kb", default=None, help="knowledge-base directory (default: the shipped one)")
    ap.add_argument("--show", metavar="KIND", help="list the words of this kind of difference")
    ap.add_argument("--limit", type=int, default=50)
    a = ap.parse_args()
    try:
        lk = load_kb(Path(a.kb) if a.kb else None).language(a.lang)
        g2p = g2p_for(lk)
    except MoueError as e:
        raise SystemExit(str(e)) from None
    if lk.lexicon_file is None:
        raise SystemExit(f"{lk.manifest_path}: language '{a.lang}' has no lexicon file (files.lexicon)")
    n, same, kinds, shown = compare(lk, g2p, a.show, a.limit)
    print(f"{lk.lexicon_path}: the rules alone read {same} of {n} entries as listed ({100 * same / n:.2f} %)")
    for k, v in kinds.most_common():
        print(f"  {v:6d}  {k}")
    print("\n".join(shown))


if __name__ == "__main__":
    main()
