"""The pronunciation lexicon (files.lexicon): lookup order, the importer's conversion and filters,
located errors in a hand-edited lexicon, and byte-exact regeneration from gruut-lang-it."""

from __future__ import annotations

import os
import sqlite3
from pathlib import Path

import pytest

from conftest import ROOT
from moue.kb.load import load_kb
from moue.speech.builtin import g2p_for, text_to_utterance


def phones(lk, text):
    return " ".join(p.symbol for p in text_to_utterance(lk, text).phones if p.base != "pause")


def test_lexicon_gives_what_spelling_does_not_show(kb):
    """Antepenultimate stress and e/E, o/O come from lexicon.tsv; the rules alone get them wrong."""
    it = kb.language("it")
    g2p = g2p_for(it)
    cases = {"camera": "k a1 m e r a", "numero": "n u1 m e r o", "bocca": "b o1 k k a",
             "farmacia": "f a r m a tS i1 a", "corte": "k o1 r t e", "sposa": "s p O1 z a",
             "gola": "g o1 l a", "pera": "p e1 r a", "nome": "n o1 m e", "specchio": "s p E1 k k j o"}
    for word, expected in cases.items():
        assert phones(it, word) == expected, word
        assert " ".join(g2p.by_rules(word)) != expected, word     # else the case proves nothing


def test_speech_yaml_exceptions_win_over_the_lexicon_file(kb_copy):
    sp = kb_copy / "rules/it/speech.yaml"
    sp.write_text(sp.read_text(encoding="utf-8").replace("lexicon:\n", "lexicon:\n  medico: m e1 d i k o\n", 1),
                  encoding="utf-8")
    it = load_kb(kb_copy, lints=False, only="it", lexicons=False).language("it")
    assert phones(it, "medico") == "m e1 d i k o"
    assert phones(it, "numero") == "n u1 m e r o"            # still from lexicon.tsv


def _append(kb_copy, lines):
    lex = kb_copy / "rules/it/lexicon.tsv"
    before = lex.read_text(encoding="utf-8").count("\n")
    lex.write_text(lex.read_text(encoding="utf-8") + "".join(f"{x}\n" for x in lines), encoding="utf-8")
    return before


def test_validate_locates_every_bad_lexicon_line(kb_copy, run):
    n = _append(kb_copy, ["zzfoo\tf o1 o1", "zzbar\tb a1 X", "medico\tm e1 d i k o", "zznotab",
                          "Zzcap\tk a1 p"])
    r = run("validate", kb_copy)
    assert r.code == 1
    errs = [line.replace(f"{kb_copy}/", "") for line in r.out.splitlines() if "lexicon.tsv" in line]
    assert errs == [
        f"rules/it/lexicon.tsv:{n + 1}:7: KB031 'zzfoo': 2 stressed vowels (a word has at most one)",
        f"rules/it/lexicon.tsv:{n + 2}:12: KB020 'zzbar': unknown phone 'X'",
        f"rules/it/lexicon.tsv:{n + 3}:1: KB029 word 'medico' is already listed at line "
        f"{_line_of(kb_copy, 'medico')}",
        f"rules/it/lexicon.tsv:{n + 4}:1: KB031 expected 'word<TAB>phones'",
        f"rules/it/lexicon.tsv:{n + 5}:1: KB031 'Zzcap': letter 'Z' is not in the alphabet of the speech model "
        "(words are written in lower case)",
    ]


def _line_of(kb_copy, word):
    for n, line in enumerate((kb_copy / "rules/it/lexicon.tsv").read_text(encoding="utf-8").splitlines(), 1):
        if line.startswith(word + "\t"):
            return n


def test_a_bad_entry_stops_the_built_in_model_with_its_position(kb_copy, run, tmp_path):
    n = _append(kb_copy, ["zzbar\tb a1 X"])
    out = tmp_path / "p.tsv"
    r = run("phonemes", "zzbar", "--kb", kb_copy, "-o", out)
    assert r.code == 1 and not out.exists()
    assert r.err.strip() == f"{kb_copy}/rules/it/lexicon.tsv:{n + 1}:12: KB020 'zzbar': unknown phone 'X'"


def test_a_missing_lexicon_file_is_located_in_the_manifest(kb_copy, run):
    (kb_copy / "rules/it/lexicon.tsv").unlink()
    r = run("validate", kb_copy)
    line = next(n for n, t in enumerate((kb_copy / "rules/it/language.yaml").read_text().splitlines(), 1)
                if t.startswith("  lexicon: "))
    assert r.code == 1
    assert f"rules/it/language.yaml:{line}:12: KB003 file 'lexicon.tsv' named by files.lexicon not found" in r.out


SOURCE = {                       # WikiPron-style IPA -> what the importer must make of it
    "pizza": ("ˈp i t t͡s a", "p i1 ts ts a"),                # geminate affricate: two segments
    "legna": ("ˈl e ɲ a", "l e1 J J a"),                      # gn long between vowels
    "medico": ("ˈm ɛ d i k o", "m E1 d i k o"),
    "energia": ("e n e r ˈd͡ʒ i a", "e n e r dZ i1 a"),       # stressed i the rules silence
    "banca": ("ˈb a n k a", "b a1 ng k a"),                   # allophone: the rules' ng
    "città": ("t͡ʃ i t ˈt a", "tS i t t a1"),                  # final stress with a written accent
    "viaggio": ("v j a d ˈd͡ʒ o", None),                      # final stress without one: skipped
    "passaggio": ("p a s ˈs a d d͡ʒ i o", None),              # an extra i: differs from the spelling
    "per": ("p e r", None),                                   # no primary stress
    "naïve": ("n a ˈi v e", None),                            # letters outside the alphabet
    "rosa": ("ˈr ɔ θ a", None),                               # a symbol outside the alphabet map
    "benvenuto": ("b ɛ n v e ˈn u t o", "b e nf v e n u1 t o"),  # unstressed open e is e; n before v is nf
    "stomaco": ("s t ɔ m a k o", "s t O1 m a k o"),           # no stress mark: the one open vowel is stressed
    "pentola": ("p ɛ n t ɔ l a", None),                       # two open vowels: no primary stress
    "perciò": ("p e r t͡ʃ ɛ", None),                          # a written accent decides, not the open vowel
    "aerostato": ("a ˌɛ r o s t a t o", None),                # a secondary stress: stress marked in part
    "lezione": ("l e t ˈt͡s i o n e", None),               # -zione is always j o1 n e: a source error
    "stazione": ("s t a t ˈt͡s j o n e", "s t a ts ts j o1 n e"),  # said as the regular ending is
    "scelta": ("ʃ ˈʃ e l t a", "S e1 l t a"),                # an initial sc is not long: rewrite initial-S
    "famoso": ("f a ˈm o z o", "f a m o1 s o"),              # -óso: the standard's voiceless s (ending_rewrites)
    "prosa": ("ˈp r ɔ z a", "p r O1 z a"),                  # not after an open o: another word
    "spesa": ("ˈs p e z a", "s p e1 s a"),                  # -ésa: the standard's voiceless s too
    "chiesa": ("ˈk j ɛ z a", "k j E1 z a"),                 # not after an open e
    "riunire": ("r j u ˈn i r e", "r i u n i1 r e"),          # ri- + vowel: a hiatus (rewrite prefix-ri)
    "manuale": ("m a ˈn w a l e", "m a n u a1 l e"),          # u after a consonant before a: a vowel (hiatus-u)
    "nuovo": ("ˈn w ɔ v o", "n w O1 v o"),                   # not before o: the diphthong uo
    "continuo": ("k o n ˈt i n w o", "k o n t i1 n u o"),    # but a final unstressed -uo is two syllables
    "lanciare": ("l a n ˈt͡ʃ i a r e", None),                # -are, even with a stressed hidden i: a source error
    "valenza": ("v a ˈl e n t͡s a", "v a l E1 n ts a"),      # -ènza is open (ending_rewrites)
    "cantanti": ("ˈk a n t a n t i", None),                  # -ànti is stressed on its a: a source error
    "cantante": ("k a n ˈt a n t e", "k a n t a1 n t e"),      # said as the regular ending is
    "automatico": ("a w t o ˈm a t i k o", "a u t o m a1 t i k o"),  # a falling diphthong's u is a vowel
    "assai": ("a s ˈs a j", "a s s a1 i"),                   # and its i: so the stress is not final
}


def test_import_lexicon_converts_and_filters(tmp_path, run):
    src = tmp_path / "words.tsv"
    src.write_text("".join(f"{w}\t{ipa}\n" for w, (ipa, _) in SOURCE.items()), encoding="utf-8")
    out = tmp_path / "lexicon.tsv"
    r = run("kb", "import-lexicon", src, "--lang", "it", "-o", out)
    assert r.code == 0, r.err
    assert r.out == (f"{out}: written (22 entries; skipped a regular ending said otherwise: 3, "
                     "differs from the spelling beyond the lexical groups: 1, "
                     "final stress without a written accent: 1, letters outside the alphabet: 1, no primary "
                     "stress: 4, symbols outside the alphabet map: 1)\n")
    body = [line for line in out.read_text(encoding="utf-8").splitlines() if not line.startswith("#")]
    assert body == sorted(f"{w}\t{p}" for w, (_, p) in SOURCE.items() if p)


def test_import_lexicon_reads_gruut_sqlite_and_takes_the_first_pronunciation(tmp_path, run):
    db = tmp_path / "lexicon.db"
    con = sqlite3.connect(db)
    con.execute("CREATE TABLE word_phonemes (id INTEGER PRIMARY KEY, word TEXT, pron_order INTEGER, "
                "phonemes TEXT, role TEXT)")
    con.executemany("INSERT INTO word_phonemes (word, pron_order, phonemes, role) VALUES (?, ?, ?, '')",
                    [("pelle", 1, "ˈp ɛ l l e"), ("pelle", 0, "ˈp e l l e"), ("medico", 0, "ˈm ɛ d i k o")])
    con.commit()
    con.close()
    out = tmp_path / "lex.tsv"
    assert run("kb", "import-lexicon", db, "--lang", "it", "-o", out).code == 0
    body = [line for line in out.read_text(encoding="utf-8").splitlines() if not line.startswith("#")]
    assert body == ["medico\tm E1 d i k o", "pelle\tp e1 l l e"]


def test_import_lexicon_bad_source(tmp_path, run):
    bad = tmp_path / "x.tsv"
    bad.write_text("ciao ˈt͡ʃ a o\n", encoding="utf-8")
    out = tmp_path / "lex.tsv"
    r = run("kb", "import-lexicon", bad, "--lang", "it", "-o", out)
    assert r.code == 1 and not out.exists()
    assert r.err.strip() == (f"{bad}:1:1: IN002 expected 'word<TAB>IPA' (--format tsv; a dictionary separated "
                             "by spaces is --format mfa)")


@pytest.mark.skipif(not os.environ.get("MOUE_GRUUT_LEXICON"),
                    reason="set MOUE_GRUUT_LEXICON to gruut-lang-it 2.0.1's lexicon.db (.ci/run does)")
def test_shipped_lexicon_regenerates_byte_for_byte(tmp_path, run):
    out = tmp_path / "lexicon.tsv"
    src = Path(os.environ["MOUE_GRUUT_LEXICON"])
    assert run("kb", "import-lexicon", src, "--lang", "it", "-o", out).code == 0
    assert out.read_bytes() == (ROOT / "rules/it/lexicon.tsv").read_bytes()


def test_scanning_and_indexing_agree(kb):
    """The first lookups scan the text, later ones use the index: the same entries and line numbers."""
    from moue.speech.lexicon import Lexicon
    it = kb.language("it")
    words = [line.split("\t")[0] for line in it.lexicon_file.read_text(encoding="utf-8").splitlines()
             if line and not line.startswith("#")][::400]
    scan = Lexicon("x", it.lexicon_file)
    scanned = [scan._find(w) for w in words[:Lexicon.SCAN_LOOKUPS]] + [scan._find("zzzz")]
    index = Lexicon("x", it.lexicon_file)
    assert len(index) == 27120
    assert scanned == [index.entries.get(w) for w in words[:Lexicon.SCAN_LOOKUPS]] + [None]
    assert all(s is not None for s in scanned[:-1]) and len(words) > Lexicon.SCAN_LOOKUPS
    assert [scan._find(w) for w in words] == [index.entries[w] for w in words]     # past the scans


def test_the_rules_alone_read_most_of_the_lexicon_as_listed(kb):
    """bench/rules_vs_lexicon.py: the stress and quality rules are counted on lexicon.tsv; a rule edit
    that makes them read fewer of its entries as listed (84.84 % on 2026-12-13) reads unlisted words
    worse too. The kinds of difference are counted, and sum to the rest."""
    import sys
    sys.path.insert(0, str(ROOT / "bench"))
    from rules_vs_lexicon import compare, kind
    it = kb.language("it")
    n, same, kinds, shown = compare(it, g2p_for(it), show="e/o", limit=3)
    assert n == 27120 and same / n > 0.845
    assert sum(kinds.values()) == n - same and kinds["e/o"] > 0 and len(shown) == 3
    assert kind("t e1 m a".split(), "t E1 m a".split()) == "e/o"
    assert kind("a1 b a k o".split(), "a b a1 k o".split()) == "stress"
    assert kind("d e1 l e g a".split(), "d E1 l e g a".split()) == "e/o"
    assert kind("k a z a1".split(), "k a1 s a".split()) == "stress+quality or glide"


def test_dictionaries_in_the_common_formats_are_read_by_name(tmp_path, run):
    """Issue 33 item 15: an MFA/Kaldi dictionary (spaces, probability columns), CMUdict (stress digits,
    ;;; comments, alternates) and WikiPron TSV are read by --format or by their lines."""
    from moue.kb.tools.lexicon_import import read_source, source_format
    mfa = tmp_path / "it.dict"
    mfa.write_text("casa\t0.99\t0.1\t1.0\t1.0\tk ˈa z a\ncane  ˈk a n e\n", encoding="utf-8")
    out = tmp_path / "lex.tsv"
    r = run("kb", "import-lexicon", mfa, "--lang", "it", "-o", out)
    assert r.code == 0 and out.read_text().splitlines()[1] == ("# Source: it.dict (Montreal Forced Aligner / Kaldi "
                                                               "dictionary); check its licence")
    assert [x for x in out.read_text().splitlines() if not x.startswith("#")] == ["cane\tk a1 n e", "casa\tk a1 z a"]
    cmu = tmp_path / "cmudict.dict"
    cmu.write_text(";;; a comment\nHELLO  HH AH0 L OW1\nHELLO(1)  HH EH0 L OW1\nREAD  R EH1 D\n", encoding="utf-8")
    assert source_format(cmu) == "cmudict"
    assert list(read_source(cmu)) == [("hello", "hh ah l ˈow"), ("read", "r ˈeh d")]
    wiki = tmp_path / "w.tsv"
    wiki.write_text("casa\tˈk a z a\n", encoding="utf-8")
    assert source_format(wiki) == "tsv" and list(read_source(wiki)) == [("casa", "ˈk a z a")]
    bad = tmp_path / "bad.dict"
    bad.write_text("casa k a z a\nparola\n", encoding="utf-8")
    r = run("kb", "import-lexicon", bad, "--lang", "it", "-o", tmp_path / "x.tsv", "--format", "mfa")
    assert (r.code, r.err) == (1, f"{bad}:2:1: IN002 expected a word and its phones (--format mfa)\n")
    assert not (tmp_path / "x.tsv").exists()
    r = run("kb", "import-lexicon", mfa, "--lang", "it", "-o", tmp_path / "y.tsv", "--format", "tsv")
    assert r.code == 1 and f"{mfa}:2:1: IN002 expected 'word<TAB>IPA' (--format tsv" in r.err


def test_the_lexicon_check_is_kept_by_content(kb_copy, run, tmp_path, monkeypatch):
    """A validate after an edit elsewhere reads the lexicon's check from the cache folder; an edit of the
    lexicon itself is checked again and its typo located."""
    from moue.kb.check import speech
    from moue.speech.lexicon import Lexicon
    monkeypatch.setenv("MOUE_CACHE_DIR", str(tmp_path / "cache"))
    assert run("validate", kb_copy).code == 0
    speech._LEXICON_CHECKS.clear()
    calls = []
    real = Lexicon.check
    monkeypatch.setattr(Lexicon, "check", lambda self, *a: calls.append(self.display) or real(self, *a))
    qual = kb_copy / "rules" / "qualifiers.yaml"
    qual.write_text(qual.read_text(encoding="utf-8") + "\n# an edit elsewhere\n", encoding="utf-8")
    assert run("validate", kb_copy).code == 0 and calls == []
    lex = kb_copy / "rules" / "it" / "lexicon.tsv"
    lines = lex.read_text(encoding="utf-8").split("\n")
    k = next(i for i, line in enumerate(lines) if line and not line.startswith("#"))
    lines[k] = lines[k].split("\t")[0] + "\tk a1 QQ a"
    lex.write_text("\n".join(lines), encoding="utf-8")
    speech._LEXICON_CHECKS.clear()
    r = run("validate", kb_copy)
    assert r.code == 1 and calls == ["rules/it/lexicon.tsv"] and f"{lex}:{k + 1}:" in r.out and "'QQ'" in r.out
