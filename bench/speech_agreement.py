"""Agreement of a language's built-in model with its Festival voice (Italian: voice_lp_diphone), word
by word.

    python bench/speech_agreement.py [WORDS.txt]   (default: tests/data/it_words_heldout.txt)
    python bench/speech_agreement.py --lexicon tests/data/it_words.txt   (print lexicon entries)
    python bench/speech_agreement.py --lang cs --frequent 1:1000   (any language whose manifest names a
                                                                    Festival voice; --kb DIR for another KB)

Prints: share of words with an identical phoneme string, share with the stress on the same phone,
mean absolute duration difference per phone (ms, over words with identical strings, pauses excluded),
and the built-in model's throughput (phonemes per second). --lexicon prints the YAML lexicon entries
(Festival's phones) of the words where the rules differ from Festival.

Word lists (tests/data/): it_words.txt (246 words; speech.yaml's exception lexicon was written from
Festival's output on them, so agreement there is inflated), it_words_heldout.txt (255 words, never used
to write an exception), it_words_fresh.txt (370 words written on 2026-12-13 before lexicon.tsv was
measured; its first measurement was 93.2 % strings / 97.6 % stress, before the importer learnt the
n allophones and the hidden stressed i and the rules learnt sci between vowels), it_words_third.txt
(350 words written after all of that and measured once untouched: 92.9 % / 97.4 %; then the importer
learnt that E and O are only stressed and the rules that the diphthong ie is open: 94.0 % / 97.4 %).
On 2026-12-13 (third session) the importer also read the stress of an entry without a stress mark from
its one open e/o (the same docs/sources.md#italian-stress fact; found reading the skipped entries, not a word list):
held-out 96.1 %, fresh 94.6 %, third 94.0 % identical strings.

    python bench/speech_agreement.py --frequent 1:300   (needs `pip install wordfreq==3.1.1`)

measures the most frequent words instead of a hand-made list: function words and inflected forms,
which the hand-made lists lacked and gruut's lexicon mostly lacks too. At the start of the session
(commit 3a12986): ranks 1-300 82.7 % strings / 96.0 % stress, 301-600 84.3 % / 93.7 %, 601-900
86.3 % / 95.0 %. Ranks 1-300 were then read for errors (301-900 were not) and the rules learnt gl+i
between vowels (L L), the final hiatus (due, cui; not può), the close e before L, inflected forms
(4+ letters) read from their listed other form, truncated ones from their full form (aver, ben),
six function words (dello, nello, quello, come, loro, con), and antepenultimate stress for unlisted
three-syllable words in -ano/-ono (verb plurals: dicono): 90.7 %, 89.7 %, 90.0 % strings, 97.7 %,
97.0 %, 97.0 % stress (the hand-made lists: 95.7 %, 94.6 %, 94.0 % strings; 98.4 %, 98.6 %, 97.7 %
stress).

Fourth session (2026-12-13, from commit 2058155): ranks 1-1500 and 3901-5400 were read for errors
against Festival, ranks 1501-2400 and 2701-3000 were reviewed by reading moue's output only (against
the standard, not Festival), and ranks 2401-2700, 3001-3900 and 5401-6300 were never read. The KB
learnt spellings (forms written with the dictionary's accent), the -no plural and clitic suffixes,
prefixes, inflection alternations (ci/co, i/io, -ere stems), verb-ending stress and quality rules,
the hiatus u, -óso with s, and import checks (-zione, -are, initial sc). Identical strings, start ->
end of the session: never read 2401-2700 84.7 -> 89.0 %, 3001-3300 86.0 -> 90.7 %, 3301-3600
81.7 -> 87.7 %, 3601-3900 85.0 -> 89.3 %, 5401-5700 83.3 -> 88.7 %, 5701-6000 84.0 -> 88.3 %,
6001-6300 83.0 -> 89.7 %; read 1-300 90.7 -> 96.0 %; the hand-made lists 97.3 %, 95.9 %, 94.6 %.

Fifth session (2026-12-13, from commit d702671): ranks 1-2400, 2701-3000, 3901-5400, 6301-7900 and
9401-14000 were read for errors against Festival (Festival's output cached; the rules were counted on
them), and ranks 2401-2700, 3001-3900, 5401-6300 and 7901-9400 were never read (totals only; ranks
7901-9400 measured once at the start, before any change). The KB learnt to read loans and names as
Festival's letter-to-sound rules do (a consonant-final word stressed on its last vowel, its closed final
syllable open but before a single r; -ing, -ent, -ard unstressed; consonant + y antepenultimate,
vowel + y on the vowel, y never a glide, n before a final g or c ng), acronyms as letter names,
a final w after a vowel the u of a diphthong, imperative + clitic with the imperative's stress,
-ico antepenultimate, e and o open before a vowel and o in an open proparoxytone, s voiceless in
-ése/-éso and after ri-, the hiatus of ri- and vio-, two clitics after an infinitive; the importer
learnt -ése with s, the hiatus u, and ri-/vio-. Identical strings / stress, start -> end: never read
2401-2700 89.0 -> 93.0 %, 3001-3900 89.8 -> 91.7 %, 5401-6300 89.3 -> 92.4 %, 7901-9400
84.3 -> 89.9 % (94.6 -> 95.9 % stress pooled); read 1-1500 95.5 -> 96.6 %; the hand-made lists
97.6 %, 96.8 %, 95.7 %.

Sixth session (2026-12-13, from commit 18f5afb): the same read and never-read ranks. Most rules were
counted on lexicon.tsv itself (bench/rules_vs_lexicon.py: the rules alone read 74.91 -> 84.84 % of its
entries as listed), then checked on the read ranks: e/o by the consonants after the stressed vowel
(coda, coda_ends), learned suffixes' stress (-ide, -ologo, -metro, -ìfero, -àggine, -olo/-ola after
v c d p f), infinitives stressed on the stem, -iano, -ìa endings written with their accent
(accented_endings: -logìa, -grafìa, -erìa), loans ending in two consonant letters penultimate with
open e/o, the hiatus of final -uo and of avviare/inviare; the importer learnt -ànte, -àndo, -atìvo
as regular endings and -ènza open. Identical strings / stress, start -> end: never read 2401-2700
93.0 -> 93.3 %, 3001-3900 91.7 -> 92.4 %, 5401-6300 92.3 -> 93.2 %, 7901-9400 89.9 -> 92.1 %
(pooled 91.2 -> 92.6 %, stress 95.9 -> 96.6 %); a sample no session had measured, ranks 14001-15500,
measured once at the start and once at the end: 88.9 -> 91.2 % (stress 94.1 -> 95.7 %); read ranks
92.1 -> 93.5 %; the hand-made lists 97.6 %, 96.8 %, 96.6 %.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from moue.kb.load import load_kb
from moue.speech.builtin import g2p_for, text_to_utterance

ROOT = Path(__file__).resolve().parent.parent


def festival_words(words: list[str], lk=None) -> dict[str, list[tuple[str, float]]]:
    """Festival's segments of each word (in batches: one long session can crash the Czech voice)."""
    out: dict = {}
    for i in range(0, len(words), 400):
        out.update(_safe_batch(words[i:i + 400], lk))
    return out


CRASHED: list[str] = []


def _safe_batch(words: list[str], lk) -> dict:
    """A batch; when Festival crashes on one of its words, halves until that word is found and left out
    (listed in CRASHED, not counted)."""
    try:
        return _festival_batch(words, lk)
    except subprocess.CalledProcessError:
        if len(words) == 1:
            CRASHED.append(words[0])
            return {}
        mid = len(words) // 2
        return {**_safe_batch(words[:mid], lk), **_safe_batch(words[mid:], lk)}


def _festival_batch(words: list[str], lk=None) -> dict[str, list[tuple[str, float]]]:
    fest = lk.manifest.festival if lk is not None else None
    voice, encoding = (fest.voice, fest.encoding) if fest is not None else ("voice_lp_diphone", "latin-1")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "w.tsv"
        lines = [f"({voice})", f'(set! fd (fopen "{out}" "w"))']
        for w in words:
            lines.append(f'(set! u (SynthText "{w}"))')
            lines.append(f'(format fd "WORD\\t{w}\\n")')
            lines.append('(mapcar (lambda (s) (format fd "%s\\t%.4f\\n" (item.name s) (item.feat s "segment_duration"))) '
                         "(utt.relation.items u 'Segment))")
        lines.append("(fclose fd)")
        job = Path(tmp) / "job.scm"
        job.write_bytes("\n".join(lines).encode(encoding))
        subprocess.run(["festival", "-b", str(job)], check=True, capture_output=True)
        res: dict[str, list] = {}
        cur = None
        for line in out.read_text(encoding=encoding).splitlines():
            f = line.split("\t")
            if f[0] == "WORD":
                cur = res.setdefault(f[1], [])
                cur.clear()
            elif f[0] != "#":
                cur.append((f[0], float(f[1]) * 1000))
        return res


def frequent_words(lk, first: int, last: int) -> list[str]:
    """The language's words by frequency (wordfreq's top list: an objective sample of common words, function
    words and inflected forms included), keeping those of 3+ letters of the G2P alphabet (not elided
    forms such as all'interno: two words)."""
    from wordfreq import top_n_list          # optional: only this mode needs it
    alphabet = set(g2p_for(lk).sp.alphabet)
    out = [w for w in top_n_list(lk.id, 20_000) if len(w) >= 3 and w.isalpha() and all(c in alphabet for c in w)]
    return out[first - 1:last]


def agreement(lk, words: list[str], fest: dict) -> tuple[int, int, list[float], list[tuple[str, str, str]]]:
    """(words with identical phone strings, words with the stress on the same phone, the absolute
    duration differences (ms) of the phones of identical strings, the mismatches (word, moue's,
    Festival's)) of the built-in model against Festival's segments `fest` (festival_words)."""
    same = stress = 0
    diffs: list[float] = []
    mismatches = []
    for w in words:
        utt = text_to_utterance(lk, w)
        ours = [(p.symbol, (p.end - p.start) * 1000) for p in utt.phones if p.base != "pause"]
        theirs = fest[w]
        a, b = [s for s, _ in ours], [s for s, _ in theirs]
        if a == b:
            same += 1
            diffs += [abs(x - y) for (_, x), (_, y) in zip(ours, theirs)]
        else:
            mismatches.append((w, " ".join(a), " ".join(b)))
        mark = lk.manifest.phone_set.stress_mark or "\0"
        stress += [i for i, s in enumerate(a) if s.endswith(mark)] == [i for i, s in enumerate(b) if s.endswith(mark)]
    return same, stress, diffs, mismatches


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("words", nargs="?", type=Path, default=ROOT / "tests/data/it_words_heldout.txt")
    ap.add_argument("--lexicon", action="store_true")
    ap.add_argument("--lang", default="it")
    ap.add_argument("--kb", type=Path, default=None)
    ap.add_argument("--frequent", metavar="FROM:TO",
                    help="instead of a file, the words of ranks FROM..TO (1-based) among those of 3 or "
                         "more letters of the alphabet, by frequency (needs `pip install wordfreq==3.1.1`)")
    args = ap.parse_args()
    lk = load_kb(args.kb).language(args.lang)
    if args.frequent:
        words = frequent_words(lk, *map(int, args.frequent.split(":")))
        args.words = Path(f"wordfreq ranks {args.frequent}")
    else:
        words = [w.strip() for w in args.words.read_text(encoding="utf-8").splitlines() if w.strip()]
    fest = festival_words(words, lk)
    if CRASHED:
        print(f"left out: Festival crashed on {len(CRASHED)} word(s): {', '.join(CRASHED)}")
        words = [w for w in words if w in fest]
    same, stress, diffs, mismatches = agreement(lk, words, fest)
    g2p = g2p_for(lk)
    covered = sum(w in g2p.lexicon or (g2p.file_lexicon is not None and w in g2p.file_lexicon) for w in words)
    if args.lexicon:
        for w, _, theirs in mismatches:
            print(f"  {w}: {theirs}")
        return
    n = len(words)
    print(f"{n} words from {args.words.name} ({covered} in a lexicon, {n - covered} from the rules alone)")
    print(f"identical phoneme strings: {same}/{n} = {100 * same / n:.1f}%")
    print(f"identical stress position: {stress}/{n} = {100 * stress / n:.1f}%")
    print(f"duration MAE per phone (identical strings, pauses excluded): {sum(diffs) / max(len(diffs), 1):.1f} ms "
          f"over {len(diffs)} phones")
    text = " ".join(words * 20)
    t0 = time.perf_counter()
    utt = text_to_utterance(lk, text)
    dt = time.perf_counter() - t0
    print(f"built-in throughput: {len(utt.phones) / dt:,.0f} phonemes/s ({len(utt.phones)} phonemes, "
          f"{utt.duration / 60:.1f} min of speech in {dt * 1000:.0f} ms)")
    from moue.speech.g2p import G2P
    fresh = G2P(lk)                       # nothing cached: every word read for the first time
    if fresh.file_lexicon is not None:
        len(fresh.file_lexicon)           # (the lexicon file indexed first: a long text's case)
    distinct = list(dict.fromkeys(words))
    t0 = time.perf_counter()
    for w in distinct:
        fresh.word(w)
    dt = time.perf_counter() - t0
    print(f"built-in G2P, each word read for the first time: {len(distinct) / dt:,.0f} words/s")
    for w, a, b in mismatches[:40]:
        print(f"  {w}: moue '{a}' festival '{b}'", file=sys.stderr)


if __name__ == "__main__":
    main()
