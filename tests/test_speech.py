"""Speech timing: the built-in model (golden cases), the real Festival, and timing-file readers."""

from __future__ import annotations

import json
import os
import shutil
import wave

import pytest

from conftest import DATA
from moue.errors import MoueError
from moue.speech.builtin import g2p_for, text_to_utterance
from moue.speech.festival import festival_utterance
from moue.speech.timing import read_timing

needs_festival = pytest.mark.skipif(shutil.which("festival") is None and not os.environ.get("CI"),
                                    reason="festival not installed (CI installs it)")


@pytest.fixture(scope="module")
def it(kb):
    return kb.language("it")


# -- built-in model -----------------------------------------------------------------------------
def test_g2p_golden_cases(it):
    """Every case of tests/data/it_g2p_cases.tsv (the rewrite rules alone), reported all at once."""
    g2p = g2p_for(it)
    mismatches, n = [], 0
    for line in (DATA / "it_g2p_cases.tsv").read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        word, expected = line.split("\t")
        got = " ".join(g2p.by_rules(word))
        n += 1
        if got != expected:
            mismatches.append(f"it_g2p_cases.tsv: {word}: expected '{expected}', got '{got}'")
    assert n > 150 and mismatches == []


@pytest.mark.parametrize("word,phones", [
    ("cena", "tS e1 n a"), ("chi", "k i"), ("ghiro", "g i1 r o"), ("legna", "l e1 J J a"),
    ("figlio", "f i1 L L o"), ("gli", "L i1"), ("pizza", "p i1 ts ts a"), ("ciao", "tS a1 o"),
    ("quando", "k w a1 n d o"), ("acqua", "a1 k k w a"), ("banca", "b a1 ng k a"), ("anfora", "a1 nf f o r a"),
    ("caffè", "k a f f E1"), ("città", "tS i t t a1"), ("perché", "p e r k e1"), ("però", "p e r O1"),
    ("sbaglio", "z b a1 L L o"), ("piano", "p j a1 n o"), ("uomo", "w O1 m o"), ("azione", "a ts ts j o1 n e"),
])
def test_phonetics_table_examples(it, word, phones):
    assert " ".join(p.symbol for p in text_to_utterance(it, word).phones if p.base != "pause") == phones


@pytest.mark.parametrize("word,phones", [
    ("volte", "v O1 l t e"),        # volta (speech.yaml): the other number of the same gender
    ("mesi", "m e1 s i"),           # mese
    ("stessa", "s t e1 s s a"),     # stesso: the other gender
    ("quelle", "k w e1 l l e"),     # quello, two steps away: quella is not listed, so not quella's
    ("amici", "a m i1 tS i"),       # amico: the alternation ci/co, each c read by its own rules
    ("pubblici", "p u1 b b l i tS i"),   # pubblico: its stress, not the rules' penultimate
    ("tecniche", "t E1 k n i k e"),     # tecnica: the alternation che/ca
    ("psicologi", "p s i k O1 l o dZ i"),  # psicologo: gi/go
    ("episodi", "e p i z O1 d i"),      # episodio: the plural of -io is -i
    ("pubbliche", "p u1 b b l i k e"),   # pubblico: the feminine plural of -co
    ("colleghi", "k o l l E1 g i"),      # collega: -ga, -ghi
    ("buon", "b w O1 n"),           # the two vowels do not end the word: u is a glide
    ("pia", "p i1 a"),              # they do: hiatus, the i stressed
    ("aver", "a v e1 r"),           # troncamento: avere without its e, the stress kept
    ("signor", "s i J J o1 r"),     # signore
])
def test_inflected_forms_and_final_hiatus(it, word, phones):
    """A word in no lexicon reads like its listed other form (speech.yaml inflection) or its full form
    (apocope); a word whose only two vowels are i/u + vowel at its end keeps the hiatus (final_hiatus)."""
    g2p = g2p_for(it)
    assert g2p._listed(word) is None
    assert " ".join(g2p.word(word)) == phones


@pytest.mark.parametrize("word,phones", [
    ("cantano", "k a1 n t a n o"),          # canta (inflected from canto) + unstressed -no; cantare listed
    ("lavorano", "l a v o1 r a n o"),       # lavora + -no
    ("americano", "a m e r i k a1 n o"),    # america is listed but americare is not: no plural of it
    ("aspettano", "a s p E1 t t a n o"),    # aspetta, inflected from the listed aspetto (aspettare is not)
    ("esistono", "e z i1 s t o n o"),       # -ono of 4+ vowels: stem stress
    ("cantavano", "k a n t a1 v a n o"),    # imperfect third plural
    ("cantassero", "k a n t a1 s s e r o"),
    ("canterebbero", "k a n t e r E1 b b e r o"),
    ("benissimo", "b e n i1 s s i m o"),    # -issimo
    ("temesse", "t e m e1 s s e"),          # close -ésse (not the open e of a closed syllable)
    ("temessero", "t e m e1 s s e r o"),
    ("canterei", "k a n t e r E1 i"),       # open -rèi
    ("canteremmo", "k a n t e r e1 m m o"),  # close -émmo
    ("permette", "p e r m e1 t t e"),       # mettere's compounds keep its close e
    ("servizi", "s e r v i1 ts ts i"),      # final -zi after a vowel: ts ts, like servizio
    ("esserci", "E1 s s e r tS i"),         # clitic after esser (essere truncated): its stress kept
    ("prenderla", "p r E1 n d e r l a"),    # prendere
    ("parlarne", "p a r l a1 r n e"),       # parlare is not listed: the rules read it, alike
    ("andarsene", "a n d a1 r s e n e"),    # two clitics after andar (andare truncated): its stress kept
    ("datemi", "d a1 t e m i"),             # imperative + clitic: the imperative's stress (rules)
    ("stanotte", "s t a n O1 t t e"),       # prefix sta- + notte: its open o
    ("prosegue", "p r o s e1 g w e"),       # pro- + segue: its s stays voiceless
    ("riesco", "r i E1 s k o"),             # ri- read alone: its i is not a glide before esco
    ("intervenuto", "i n t e r v e n u1 t o"),   # inter- unstressed: not the E of a closed final syllable
    ("scendono", "S e1 n d o n o"),         # scendo, read from scéndere (its stem stressed), + -no
    ("gode", "g O1 d e"),                   # not from godére, stressed on its ending: the rules (o before d open, as Festival says)
    ("nervosi", "n e r v o1 s i"),          # -óso keeps its s (nervoso is listed with it)
    ("ecografia", "e k o g r a f i1 a"),    # stress.accented_endings: read as ecografìa
    ("videoterapie", "v i d e o t e r a p i1 e"),
])
def test_verb_endings_suffix_and_stress_positions(it, word, phones):
    """Words in no lexicon, read by speech.yaml suffixes, stress positions, accented endings and quality
    rules."""
    g2p = g2p_for(it)
    assert g2p._listed(word) is None
    assert " ".join(g2p.word(word)) == phones


@pytest.mark.parametrize("word,spelled,phones", [
    ("possono", "pòssono", "p O1 s s o n o"),   # stress and open o from the accent
    ("dovrebbero", "dovrèbbero", "d o v r E1 b b e r o"),
    ("siano", "sìano", "s i1 a n o"),           # the accent keeps the hiatus: not s j a1 n o
    ("suoi", "suòi", "s w O1 i"),               # overrides lexicon.tsv's s u O1 i
    ("perché", "perché", "p e r k e1"),         # a final accent stays in the word (as a test form)
    ("meravigliosa", "meravigliósa", "m e r a v i L L o1 s a"),  # the s of -óso after the accented ó too
])
def test_spellings_are_read_with_their_accent(it, word, spelled, phones):
    from moue.speech.g2p import unaccented
    g2p = g2p_for(it)
    assert unaccented(spelled) == word
    assert g2p.spelled.get(word, spelled) == spelled
    assert " ".join(g2p.word(word)) == phones


def test_derivations_are_tried_in_the_order_speech_yaml_gives(kb_copy):
    """speech.yaml derivations: the order is data; a way left out is off (prosegue read by the rules)."""
    from moue.kb.load import load_kb
    sp = kb_copy / "rules/it/speech.yaml"
    text = sp.read_text(encoding="utf-8")
    assert "derivations: [inflection, suffixes, apocope, prefixes]" in text
    sp.write_text(text.replace("derivations: [inflection, suffixes, apocope, prefixes]",
                               "derivations: [inflection, suffixes, apocope]"), encoding="utf-8")
    g2p = g2p_for(load_kb(kb_copy, lints=False, only="it", lexicons=False).language("it"))
    assert " ".join(g2p.word("prosegue")) == "p r o z e1 g w e"         # the rules' voiced s, not segue's
    assert " ".join(g2p.word("volte")) == "v O1 l t e"                  # inflection still on


def test_phonemes_why_says_what_gave_each_word(run):
    """`moue phonemes --why`: one line per distinct word, naming the entry (with its line) or the way
    the word was derived, or the rules applied."""
    r = run("phonemes", "Possono, le volte: stanotte parlano esserci, festa festa.", "--why")
    assert r.code == 0, r.err
    lines = r.out.splitlines()
    assert len(lines) == 7
    assert lines[0].startswith("possono\tp O1 s s o n o\tspelling 'pòssono' (potere) (rules/it/speech.yaml:")
    assert lines[1:6] == [
        "le\tl e1\trules (letter by letter)",
        "volte\tv O1 l t e\tinflection: like 'volta'",
        "stanotte\ts t a n O1 t t e\tprefix 'sta' + 'notte'",
        "parlano\tp a1 r l a n o\trules it.s.plural_3",
        "esserci\tE1 s s e r tS i\tsuffix it.sfx.enclitic: 'esser' + 'ci'",
    ]
    assert lines[6] == "festa\tf E1 s t a\trules it.q.e_closed"
    bad = run("phonemes", "ciao", "--why", "--speech", "festival")
    assert bad.code == 2 and "--why explains the built-in model" in bad.err


def test_sentence_words_pauses_and_spans(it):
    text = "La mamma, mostra. Il gatto!"
    utt = text_to_utterance(it, text)
    assert " ".join(p.symbol for p in utt.phones) == "# l a1 m a1 m m a # m o1 s t r a # i1 l g a1 t t o #"
    assert [text[w.char_start:w.char_end] for w in utt.words] == ["La", "mamma", "mostra", "Il", "gatto"]
    pauses = [round(p.end - p.start, 3) for p in utt.phones if p.base == "pause"]
    assert pauses == [0.3, 0.3, 0.4, 0.4]
    assert all(b.start == a.end for a, b in zip(utt.phones, utt.phones[1:]))
    m = utt.words[1]
    assert [utt.phones[i].symbol for i in range(m.first_phone, m.last_phone + 1)] == ["m", "a1", "m", "m", "a"]


def test_durations_follow_the_klatt_formula(it):
    utt = text_to_utterance(it, "pane")
    d = {p.symbol: round((p.end - p.start) * 1000, 3) for p in utt.phones if p.base != "pause"}
    inh = it.speech.durations.inherent
    assert d["p"] == inh["p"] and d["a1"] == inh["a1"]
    lo = 0.45 * inh["e"]
    assert d["e"] == pytest.approx((inh["e"] - lo) * 1.2 + lo)   # phrase-final vowel x1.2


@pytest.mark.parametrize("text,expected", [
    ("", "<text>: IN001 no words to speak in the text"),
    ("  ... !", "<text>: IN001 no words to speak in the text"),
    ("ciao 42 gatti", "<text>:1:6: IN005 digits '42' are not read by the built-in model; write the number in words"),
    ("ciao\nmondo ж", "<text>:2:7: IN005 character 'ж' (U+0436) is outside the 'it' alphabet and has no safe transliteration"),
])
def test_bad_text(it, text, expected):
    with pytest.raises(MoueError) as exc:
        text_to_utterance(it, text)
    assert [p.render() for p in exc.value.problems] == [expected]


@pytest.mark.parametrize("word,phones", [
    ("srl", "E1 s s e E1 r r e E1 l l e"),          # no vowel letter: its letters' names, each stressed
    ("bmw", "b i1 E1 m m e v u1 d o1 p p i a"),
    ("fly", "E1 f f e E1 l l e i1 p s i l o n"),     # y is no vowel letter (Festival spells it so too)
    ("tv", "t i1 v u1"),
])
def test_acronyms_are_read_as_letter_names(it, word, phones):
    assert " ".join(p.symbol for p in text_to_utterance(it, word).phones if p.base != "pause") == phones
    assert g2p_for(it).explain(word)[1] == "letter names"


def test_elided_words_are_not_spelled_out(it):
    # a single letter before an apostrophe is an elided word, not an acronym (letter_names.min_letters)
    got = " ".join(p.symbol for p in text_to_utterance(it, "l'amico c'è d'oro").phones if p.base != "pause")
    assert got == "l a m i1 k o tS E1 d O1 r o"


def test_transliteration_is_applied(it):
    # ü -> u, then the rules: a consonant-final word is stressed on its last vowel, -er close
    assert [p.symbol for p in text_to_utterance(it, "Müller").phones][1:-1] == "m u l l e1 r".split()


# -- Festival ------------------------------------------------------------------------------------
@needs_festival
def test_builtin_agrees_with_festival_on_the_heldout_words(it):
    """The built-in model against the real Festival on tests/data/it_words_heldout.txt (255 words):
    at least 97 % identical phoneme strings and 98 % identical stress (measured 97.3 % and 99.2 % on
    2026-12-13), durations within 25 ms per phone on average (9.7 ms): a guard against G2P changes
    that help one list and hurt another (bench/speech_agreement.py measures more lists)."""
    import sys
    sys.path.insert(0, str(DATA.parent.parent / "bench"))
    from speech_agreement import agreement, festival_words
    words = (DATA / "it_words_heldout.txt").read_text(encoding="utf-8").split()
    same, stress, diffs, _ = agreement(it, words, festival_words(words))
    assert len(words) == 255
    assert same / len(words) >= 0.97 and stress / len(words) >= 0.98
    assert sum(diffs) / len(diffs) <= 25


@needs_festival
def test_festival_italian_segments_words_and_wav(it, tmp_path):
    wav = tmp_path / "out.wav"
    utt = festival_utterance(it, "la mamma mostra", wav=wav)
    assert " ".join(p.symbol for p in utt.phones) == "# l a1 m a1 m m a m o1 s t r a #"
    assert [(round(p.start, 4), round(p.end, 4)) for p in utt.phones[:3]] == [(0.0, 0.3), (0.3, 0.3481), (0.3481, 0.4244)]
    assert [w.text for w in utt.words] == ["la", "mamma", "mostra"]
    assert [utt.phones[i].symbol for i in range(utt.words[2].first_phone, utt.words[2].last_phone + 1)] == \
        ["m", "o1", "s", "t", "r", "a"]
    with wave.open(str(wav)) as w:
        assert w.getframerate() == 16000 and w.getnchannels() == 1
        assert abs(w.getnframes() / 16000 - utt.duration) < 0.1


@needs_festival
def test_festival_latin1_and_punctuation(it):
    utt = festival_utterance(it, "Perché sì, città.")
    syms = [p.symbol for p in utt.phones]
    assert syms[:6] == ["#", "p", "e", "r", "k", "e1"] and "a1" in syms and syms.count("#") >= 3


@needs_festival
def test_builtin_and_festival_are_interchangeable(kb, run, tmp_path):
    out = tmp_path / "f.tsv"
    assert run("phonemes", "la mamma", "--speech", "festival", "-o", out).code == 0
    assert run("curves", out).code == 0


def test_festival_missing_names_the_packages(tmp_path):
    env_path = tmp_path / "bin"
    env_path.mkdir()
    import subprocess
    import sys
    proc = subprocess.run([sys.executable, "-m", "moue", "phonemes", "ciao", "--speech", "festival"],
                          capture_output=True, text=True, env={"PATH": str(env_path)})
    assert proc.returncode == 1
    assert proc.stderr.strip() == ("--speech festival: IN009 Festival is not installed; install the Debian "
                                   "packages: apt-get install festival festvox-italp16k")


# -- readers -------------------------------------------------------------------------------------
def _utt_symbols(utt):
    return [(p.symbol, round(p.start, 4), round(p.end, 4)) for p in utt.phones]


@pytest.mark.parametrize("fmt", ["long_textgrid", "short_textgrid"])
def test_textgrid_written_by_praatio_reads_back(kb, tmp_path, fmt):
    from praatio import textgrid
    from praatio.data_classes.interval_tier import IntervalTier
    tg = textgrid.Textgrid()
    tg.addTier(IntervalTier("words", [(0.3, 0.7883, "mamma")], 0, 1.0))
    tg.addTier(IntervalTier("phones", [(0.3, 0.4, "m"), (0.4, 0.5, "a1"), (0.5, 0.6, "m"), (0.6, 0.7, "a")], 0, 1.0))
    path = tmp_path / "x.TextGrid"
    tg.save(str(path), format=fmt, includeBlankSpaces=True)
    utt = read_timing(kb, path, "it")
    assert _utt_symbols(utt) == [("#", 0.0, 0.3), ("m", 0.3, 0.4), ("a1", 0.4, 0.5), ("m", 0.5, 0.6), ("a", 0.6, 0.7)]


def test_textgrid_export_round_trip(kb, run, tmp_path):
    out = tmp_path / "m.TextGrid"
    assert run("phonemes", "la mamma", "--format", "textgrid", "-o", out).code == 0
    assert 'name = "phones"' in out.read_text() and 'name = "words"' in out.read_text()
    r = run("phonemes", "--timing", out)
    assert r.out == run("phonemes", "la mamma").out


def test_textgrid_tier_errors(kb, tmp_path):
    from praatio import textgrid
    from praatio.data_classes.interval_tier import IntervalTier
    tg = textgrid.Textgrid()
    tg.addTier(IntervalTier("segs", [(0.0, 0.1, "m"), (0.1, 0.2, "qq")], 0, 0.2))
    path = tmp_path / "t.TextGrid"
    tg.save(str(path), format="long_textgrid", includeBlankSpaces=True)
    with pytest.raises(MoueError) as exc:
        read_timing(kb, path, "it")
    assert exc.value.problems[0].render() == (f"{path}: IN008 no tier named phones/phonemes/phone; tiers: "
                                              "segs; choose one with --tier")
    with pytest.raises(MoueError) as exc:
        read_timing(kb, path, "it", tier="seg")
    assert exc.value.problems[0].message == "no tier 'seg'; tiers: segs; did you mean 'segs'?"
    with pytest.raises(MoueError) as exc:
        read_timing(kb, path, "it", tier="segs")
    assert exc.value.problems[0].message == ("tier 'segs', interval 2 at 0.1 s: unknown phoneme 'qq' for "
                                             "language 'it'")


def test_pho_reader(kb, tmp_path):
    path = tmp_path / "x.pho"
    path.write_text("; MBROLA\n_ 300\nm 71\na1 115 0 110 50 120\n\nm 51\na 73\n_ 400\n")
    assert _utt_symbols(read_timing(kb, path, "it")) == [
        ("#", 0.0, 0.3), ("m", 0.3, 0.371), ("a1", 0.371, 0.486), ("m", 0.486, 0.537), ("a", 0.537, 0.61),
        ("#", 0.61, 1.01)]


def test_htk_and_xlabel_lab(kb, tmp_path):
    htk = tmp_path / "h.lab"
    htk.write_text("0 3000000 #\n3000000 3481000 l\n3481000 4244000 a1\n")
    assert _utt_symbols(read_timing(kb, htk, "it")) == [("#", 0.0, 0.3), ("l", 0.3, 0.3481), ("a1", 0.3481, 0.4244)]
    xl = tmp_path / "x.lab"
    xl.write_text("separator ;\nnfields 1\n#\n0.3000 100 #\n0.3481 100 l\n0.4244 100 a1\n")
    assert _utt_symbols(read_timing(kb, xl, "it")) == [("#", 0.0, 0.3), ("l", 0.3, 0.3481), ("a1", 0.3481, 0.4244)]


def test_alphabet_mapping(kb, tmp_path):
    path = tmp_path / "ipa.tsv"
    path.write_text("ʎ\t0\t0.1\nˈa\t0.1\t0.2\n")
    assert [p.symbol for p in read_timing(kb, path, "it", alphabet="ipa").phones] == ["L", "a1"]
    with pytest.raises(MoueError) as exc:
        read_timing(kb, path, "it", alphabet="ipaa")
    assert exc.value.problems[0].message == "language 'it' has no alphabet 'ipaa'; did you mean 'ipa'?"


def test_bad_lab_and_pho_lines(kb, tmp_path):
    p = tmp_path / "b.lab"
    p.write_text("0 3000000 #\n3000000 x l\n")
    with pytest.raises(MoueError) as exc:
        read_timing(kb, p, "it")
    assert exc.value.problems[0].render() == f"{p}:2:1: IN002 expected HTK 'START END LABEL' (100 ns units), got '3000000 x l'"
    p = tmp_path / "b.pho"
    p.write_text("a 10\nb\n")
    with pytest.raises(MoueError) as exc:
        read_timing(kb, p, "it")
    assert exc.value.problems[0].line == 2


def _general(kb, path):
    """The general (interval by interval) path of the TSV reader, for comparison with the fast one."""
    from moue.speech import timing
    lk = kb.language("it")
    intervals = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if line.strip():
            f = line.split("\t")
            intervals.append((f[0].strip(), float(f[1]), float(f[2]), n, 1))
    return timing._checked(intervals, lk, str(path), lambda i: f"interval {i + 1}", timing.symbol_mapper(lk, None))


def test_the_fast_tsv_reader_gives_the_general_paths_phones_bit_for_bit(kb, tmp_path):
    """Issue #20: a TSV is read as columns by numpy (decimals parsed digit column by digit column). Its
    phones must be exactly those of the interval-by-interval path: times as float() reads them (every
    way of writing a decimal), pauses in the gaps with the next line's number, aliases of the pause."""
    import random
    rng = random.Random(7)
    symbols = ["a", "a1", "m", "tS", "#", "sil", "e1", "L", "_"]
    lines, end = ["m\t-0.0\t.5", "a\t0.5\t0.75", "a1\t0.75\t1."], "1."    # -0.0, a leading, a trailing point
    for i in range(3000):
        fmt = rng.choice(["{:.4f}", "{:.6f}", "{:.1f}", "{:.12f}", "{:g}"])   # at most 15 digits
        start = end
        if rng.random() < 0.1:                              # a gap: a pause (or none, under 1 us)
            start = fmt.format(float(end) + rng.choice([0.5, 0.0125, 1e-7]))
            if float(start) < float(end):
                start = end
        end = fmt.format(float(start) + rng.uniform(0.01, 0.3))
        if float(end) <= float(start) + 1e-6:
            end = start
            continue
        lines.append(f"{rng.choice(symbols)}\t{start}\t{end}")
        if rng.random() < 0.02:
            lines.append("")                                # blank lines keep the numbering
    path = tmp_path / "x.tsv"
    path.write_text("\n".join(lines) + "\n")
    from moue.speech.columns import tsv_columns
    assert tsv_columns(path.read_bytes()) is not None       # read as columns: the fast path is taken
    fast = read_timing(kb, path, "it")
    assert fast._phones is None                             # (and its phones are made on demand)
    assert fast.phones == _general(kb, path).phones
    assert fast.phones[0].start == 0.0 and str(fast.phones[0].start) == "0.0"     # not -0.0
    assert fast.duration == fast.phones[-1].end and fast.n == len(fast.phones)
    assert (fast.starts == [p.start for p in fast.phones]).all()
    assert sum(p.base == "pause" and p.symbol == "#" for p in fast.phones) > 300


@pytest.mark.parametrize("text", ["a\t0\t1e-1\n", "a\t 0\t0.1\n", "a\t0\t0.1\textra\n", "a \t0\t0.1\n",
                                  "a\t0\t0.1\r\nm\t0.1\t0.2\r\n", "a\t0\t0.12345678901234567\n", "a\t0\t+0.1\n"])
def test_inputs_outside_the_fast_path_are_read_by_the_general_one(kb, tmp_path, text):
    """Exponents, spaces, a fourth field, CRLF, 17 digits, a plus sign: read as float() reads them."""
    path = tmp_path / "x.tsv"
    path.write_text(text, newline="")
    from moue.speech.columns import tsv_columns
    assert tsv_columns(path.read_bytes()) is None           # the numpy reader declines it
    utt = read_timing(kb, path, "it")
    first = text.splitlines()[0].split("\t")
    assert utt.phones[0] == ("a", "a", False, float(first[1]), float(first[2]), -1, 1)


def test_a_bad_line_is_located_whichever_path_reads_the_rest(kb, tmp_path):
    path = tmp_path / "x.tsv"
    path.write_text("".join(f"a\t{i / 10:.4f}\t{(i + 1) / 10:.4f}\n" for i in range(500)) + "a\t50.0\t49.0\n")
    with pytest.raises(MoueError) as exc:
        read_timing(kb, path, "it")
    assert exc.value.problems[0].render() == f"{path}:501:1: IN004 interval 501: empty or reversed interval (50 to 49 s)"


def test_phonemes_json_output(run):
    r = run("phonemes", "la mamma", "--format", "json")
    doc = json.loads(r.out)
    assert doc["words"][1] == {"text": "mamma", "chars": [3, 8], "phones": [3, 7]}
    assert doc["phones"][2] == {"symbol": "a1", "start": 0.344, "end": 0.446, "stressed": True, "word": 0}


def test_wav_without_festival_is_a_usage_error(run):
    r = run("phonemes", "ciao", "--wav", "x.wav")
    assert r.code == 2 and "IN010 --wav needs --speech festival" in r.err


@needs_festival
def test_festival_without_the_voice(kb_copy, run):
    lang = kb_copy / "rules/it/language.yaml"
    lang.write_text(lang.read_text().replace("voice: voice_lp_diphone", "voice: voice_zz_diphone"))
    r = run("phonemes", "ciao", "--speech", "festival", "--kb", kb_copy)
    assert r.code == 1
    assert r.err.strip() == ("--speech festival: IN009 Festival has no voice voice_zz_diphone; install the "
                             "Debian packages: apt-get install festival festvox-italp16k")


@needs_festival
def test_festival_failure_is_summarised(it, monkeypatch, tmp_path):
    from moue.speech import festival as fest
    real_run = fest.subprocess.run

    def broken(cmd, **kw):       # the real Festival, given a script with a Scheme error
        script = cmd[-1]
        with open(script, "a", encoding="latin-1") as fh:
            fh.write("(this_is_not_a_function)\n")
        return real_run(cmd, **kw)

    monkeypatch.setattr(fest.subprocess, "run", broken)
    with pytest.raises(MoueError) as exc:
        festival_utterance(it, "ciao")
    msg = exc.value.problems[0].render()
    assert msg.startswith("--speech festival: IN009 Festival failed (exit 255): ")
    assert "this_is_not_a_function" in msg


def test_accented_endings_give_way_to_a_written_accent_and_say_their_rule(it, run):
    """An unaccented word in an accented ending is read with its accent, and --why names the rule; a word
    that writes an accent of its own keeps it (ecografiè is no word, but the accent decides)."""
    g2p = g2p_for(it)
    assert " ".join(g2p.by_rules("ecografiè")) == "e k o g r a f j E1"
    assert " ".join(g2p.by_rules("seria")) == "s E1 r j a"                 # one letter before -erìa: not it
    assert " ".join(g2p.by_rules("galleria")) == "g a l l e r i1 a"
    r = run("phonemes", "ecografia", "--why")
    assert r.code == 0 and r.out == "ecografia\te k o g r a f i1 a\trules it.s.greek_ia it.g2p.c it.g2p.i_acc\n"


@needs_festival
def test_festival_speaks_at_the_rate_asked(run, tmp_path, kb):
    """--rate stretches Festival's durations (Duration_Stretch = normal / rate): twice as slow, about
    twice as long, and the WAV with it."""
    import wave
    lengths = {}
    for rate in (8.0, 16.0):
        out, wav = tmp_path / f"f{rate}.tsv", tmp_path / f"f{rate}.wav"
        assert run("phonemes", "la mamma mostra il quadro", "--speech", "festival", "--rate", str(rate),
                   "-o", out, "--wav", wav).code == 0
        with wave.open(str(wav)) as w:
            lengths[rate] = (read_timing(kb, out, "it").speech_rate(), w.getnframes() / w.getframerate())
    assert lengths[8.0][0] * 2 == pytest.approx(lengths[16.0][0], rel=0.1)
    assert lengths[8.0][1] > 1.6 * lengths[16.0][1]


@pytest.mark.skipif(shutil.which("festival") is None, reason="needs Festival (.ci/run installs it)")
def test_saving_the_audio_does_not_change_the_animation(tmp_path):
    """Issue 34: the timing never depends on whether the audio is saved (with --wav one frame more, and
    frames 33-49 differed): the animation covers the synthesiser's whole audio either way."""
    import subprocess
    import sys
    text = "The quick brown fox jumps over the lazy dog."
    for speech in ("festival", "espeak"):
        if speech == "espeak" and shutil.which("espeak-ng") is None:
            continue
        a, b = tmp_path / f"a_{speech}.fap", tmp_path / f"b_{speech}.fap"
        for out, extra in ((a, []), (b, ["--wav", str(tmp_path / f"{speech}.wav")])):
            p = subprocess.run([sys.executable, "-m", "moue", "animate", "--lang", "en", "--speech", speech, "--text",
                                text, "-o", str(out), "-q", *extra], capture_output=True, text=True, timeout=180)
            assert p.returncode == 0, p.stderr
        assert a.read_text().splitlines()[2:] == b.read_text().splitlines()[2:], speech
