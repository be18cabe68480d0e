"""A new language with no code changes: English through Festival, the scaffold, an invented language,
and the tutorial's commands."""

from __future__ import annotations

import ast
import json
import re
import shlex
import wave

import numpy as np
import pytest

from conftest import EXAMPLES, ROOT, run_subprocess
from moue.kb.load import load_kb
from moue.kb.model.base import PARAMS
from moue.kb.model.symbols import LangSymbols
from moue.lips.run import run_lips
from moue.speech.timing import read_timing
from test_speech import needs_festival

P = {p: i for i, p in enumerate(PARAMS)}


def test_english_kb_is_valid_and_complete(kb):
    en = kb.language("en")
    assert en.manifest.phone_set.pause == "pau" and en.manifest.phone_set.stress_mark is None
    assert en.visemes["neutral"].provenance.kind == "derived"
    # diphthongs carry a second target on the offset side: ay goes from a toward i
    ay = en.visemes["neutral"].vowels["ay"]["t"]
    it = kb.language("it").visemes["neutral"]
    assert ay.LW.apex == it.vowels["a1"]["t"].LW.apex and ay.LW.offset == it.vowels["i1"]["t"].LW.apex


def test_english_rounded_vowels_protrude_more_than_spread_ones(kb, tmp_path):
    path = tmp_path / "e.tsv"
    path.write_text("pau\t0\t0.2\nb\t0.2\t0.27\nuw\t0.27\t0.45\nt\t0.45\t0.52\nb\t0.52\t0.59\niy\t0.59\t0.77\n"
                    "t\t0.77\t0.84\npau\t0.84\t1.1\n")
    st = run_lips(kb, read_timing(kb, path, "en"))
    assert st.kp_v[2, 1, P["UP"]] > st.kp_v[5, 1, P["UP"]] + 1.0
    assert st.kp_v[2, 1, P["LW"]] < st.kp_v[5, 1, P["LW"]]
    opening = st.curves[:, P["ULH"]] + st.curves[:, P["LLH"]]
    for a, b in ((0.2, 0.27), (0.52, 0.59)):
        frames = (st.frames >= a) & (st.frames < b)
        assert opening[frames].min() <= 0


@needs_festival
def test_english_animate_with_festival_gives_fap_and_wav(run, tmp_path, kb):
    out, wav = tmp_path / "hello.fap", tmp_path / "hello.wav"
    r = run("animate", EXAMPLES / "hello.apml", "--lang", "en", "--speech", "festival", "--wav", wav, "-o", out)
    assert r.code == 0, r.err
    from moue.io.fapfile import read_fap
    stream = read_fap(out.read_text())
    with wave.open(str(wav)) as w:
        seconds = w.getnframes() / w.getframerate()
    import math
    assert len(stream.values) == math.ceil(seconds * 25 - 1e-9) + 1        # the animation covers the audio
    assert stream.values[:, 30].min() != 0 or stream.values[:, 11].max() > 0    # the expressions are there
    # bilabials close: in "my name", FAP 4 and 5 press the lips at the m frames
    from moue.speech.festival import festival_utterance
    utt = festival_utterance(kb.language("en"), "my name is Greta")
    m = [p for p in utt.phones if p.base == "m"]
    st = run_lips(kb, utt)
    for p in m:
        f = (st.frames >= p.start) & (st.frames < p.end)
        assert (st.curves[f, P["ULH"]] + st.curves[f, P["LLH"]]).min() <= 0


def test_english_textgrid_in_arpabet(kb, tmp_path):
    from praatio import textgrid
    from praatio.data_classes.interval_tier import IntervalTier
    tg = textgrid.Textgrid()
    tg.addTier(IntervalTier("phones", [(0.1, 0.2, "M"), (0.2, 0.4, "AY1"), (0.45, 0.5, "SP")], 0, 0.6))
    path = tmp_path / "a.TextGrid"
    tg.save(str(path), format="long_textgrid", includeBlankSpaces=True)
    utt = read_timing(kb, path, "en", alphabet="arpabet")
    assert [p.symbol for p in utt.phones] == ["pau", "m", "ay", "pau", "pau"]


# -- zero code ---------------------------------------------------------------------------------------
def test_scaffold_is_valid_as_written(run, tmp_path):
    r = run("kb", "new", "fr", "--from", "it", "--name", "French", "-o", tmp_path / "kb")
    assert r.code == 0
    r = run("validate", tmp_path / "kb")
    assert r.code == 0 and "0 error(s)" in r.err
    manifest = (tmp_path / "kb/rules/fr/language.yaml").read_text()
    assert 'id: "fr"' in manifest and "name: French" in manifest and "SCAFFOLD of 'fr'" in manifest
    assert "id: fr.corr.bilabial_closure" in (tmp_path / "kb/rules/fr/correlation.yaml").read_text()
    r = run("kb", "new", "fr", "--from", "it", "-o", tmp_path / "kb")
    assert r.code == 2 and r.err == (f"{tmp_path / 'kb'}: IN001 8 file(s) of the new KB exist already "
                                     "(rules/fr/language.yaml, rules/fr/visemes-from-it.yaml, "
                                     "rules/fr/coarticulation.yaml and 5 more); nothing written: choose another "
                                     "folder or language id, or --force to replace them\n")


def test_an_invented_language_from_yaml_only(run, tmp_path):
    """Zedish: Italian-like, but its pause is written '_', it has a click 'q' closing the lips like a
    bilabial, and its hierarchy puts /a/ first. Built, validated and animated without any code."""
    kb_dir = tmp_path / "kb"
    assert run("kb", "new", "zz", "--from", "it", "--name", "Zedish", "-o", kb_dir).code == 0
    lang = kb_dir / "rules/zz/language.yaml"
    text = lang.read_text()
    text = text.replace('pause: "#"', 'pause: "_"').replace('pause_aliases: ["_", ', 'pause_aliases: ["#", ')
    text = text.replace("  r:  {type: consonant", "  q:  {type: consonant, ipa: \"ʘ\", example: qaqa}\n  r:  {type: consonant")
    text = text.replace("bilabial: [p, b, m]", "bilabial: [p, b, m, q]")
    text = text.replace("  nf: f          #", "  q: p\n  nf: f          #")
    lang.write_text(text)
    speech = kb_dir / "rules/zz/speech.yaml"            # the skeleton: one letter, one phone; q added
    s = speech.read_text().replace('alphabet: "aeiou', 'alphabet: "qaeiou')
    s = s.replace('rules:\n', 'rules:\n  - {id: zz.g2p.q, in: q, out: q}\n')
    s = s.replace('"w": 39, "p": 78,', '"w": 39, "q": 60, "p": 78,')
    speech.write_text(s)
    co = kb_dir / "rules/zz/coarticulation.yaml"
    co.write_text(co.read_text().replace("  - [u]\n  - [o, O]\n  - [i]\n  - [e, E]\n  - [a]",
                                         "  - [a]\n  - [u]\n  - [o, O]\n  - [i]\n  - [e, E]"))
    r = run("validate", kb_dir)
    assert r.code == 0, r.out
    out = tmp_path / "z.tsv"
    assert run("phonemes", "la qaqa", "--kb", kb_dir, "--lang", "zz", "-o", out).code == 0
    symbols = [line.split("\t")[0] for line in out.read_text().splitlines()]
    assert symbols == ["_", "l", "a1", "q", "a1", "q", "a", "_"]
    assert run("animate", "--kb", kb_dir, "--lang", "zz", "--text", "la qaqa", "-o", tmp_path / "z.fap").code == 0
    kb = load_kb(kb_dir)
    utt = read_timing(kb, out, "zz")
    st = run_lips(kb, utt)
    for p in utt.phones:
        if p.base == "q":
            f = (st.frames >= p.start) & (st.frames < p.end)
            assert (st.curves[f, P["ULH"]] + st.curves[f, P["LLH"]]).min() <= 0     # the click closes


def test_engine_holds_no_language_specific_phoneme_symbols():
    kb = load_kb()
    symbols = set()
    for lk in kb.languages.values():
        symbols |= {s for s in LangSymbols.of(lk.manifest).spoken if len(s) >= 2}
    found = []
    for path in sorted((ROOT / "engine" / "moue").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value in symbols:
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: {node.value!r}")
    assert found == []


# -- the tutorial ----------------------------------------------------------------------------------------
def tutorial_commands() -> list[str]:
    text = (ROOT / "docs" / "new-language.md").read_text()
    blocks = re.findall(r"```sh\n(.*?)```", text, re.S)
    return [line for block in blocks for line in block.splitlines() if line.strip()]


def test_tutorial_commands_run_in_order(tmp_path):
    commands = tutorial_commands()
    assert len(commands) >= 10
    for line in commands:
        argv = shlex.split(line)
        assert argv[0] == "moue", line
        r = run_subprocess(*argv[1:], cwd=tmp_path)
        assert r.code == 0, f"{line}\n{r.err}"
    assert (tmp_path / "mamma.fap").is_file() and (tmp_path / "mamma.png").is_file()
    assert (tmp_path / "mamma.TextGrid").read_text().startswith('File type = "ooTextFile"')


def test_readme_links_the_tutorial():
    assert "docs/new-language.md" in (ROOT / "README.md").read_text()


def test_scaffold_speech_is_a_neutral_skeleton_of_every_knob(run, tmp_path):
    from moue.kb.model.speech import Speech, StressModel
    from moue.kb.load.yamlload import load_file
    assert run("kb", "new", "xx", "--from", "it", "-o", tmp_path / "kb").code == 0
    path = tmp_path / "kb/rules/xx/speech.yaml"
    data = load_file(path).data
    for name, field in Speech.model_fields.items():
        if name != "provenance":
            assert (field.alias or name) in data, name            # every field present...
    for name in StressModel.model_fields:
        assert name in data["stress"], name
    text = path.read_text()
    commented = [k for k in data if not re.search(rf"(?m)^# .*\n(?:# .*\n)*{k}:|^{k}: .*#", text)]
    assert commented in ([], ["provenance"]), commented           # ...and commented
    # ...with neutral values: no Italian morphology, no transliteration erasing other letters
    assert data["transliterate"] == {} and data["inflection"] == {} and data["suffixes"] == []
    assert data["lexicon"] == {} and data["derivations"] == [] and data["glides"] == {}
    assert [r["in"] for r in data["rules"]] == [r["out"] for r in data["rules"]]   # one letter, one phone
    assert data["durations"]["source"].startswith("COPIED from it")
    # the Italian voice is not the new language's: its festival block is a commented template
    manifest = (tmp_path / "kb/rules/xx/language.yaml").read_text()
    assert "\nfestival:" not in manifest and "# festival:" in manifest and "#   stress: phone" in manifest
    # and the skeleton reads text as written
    out = tmp_path / "x.tsv"
    assert run("phonemes", "pane", "--kb", tmp_path / "kb", "--lang", "xx", "-o", out).code == 0
    assert [line.split("\t")[0] for line in out.read_text().splitlines()] == ["#", "p", "a1", "n", "e", "#"]


def test_festival_stress_on_syllables_becomes_the_stress_mark(kb):
    """A voice that marks stress on the syllable (festival.stress: syllable): its vowels get the phone
    set's stress mark, so Festival timing picks the stressed targets the built-in model picks."""
    from moue.speech.festival import _read
    lk = kb.language("it")
    segs = "#\t0\t0.1\t0\np\t0.1\t0.2\t1\na\t0.2\t0.3\t1\nn\t0.3\t0.4\t0\ne\t0.4\t0.5\t0\n#\t0.5\t0.6\t0\n"
    words = "pane\t0.1\t0.5\n"
    assert [p.symbol for p in _read(lk, segs, words, "pane", "<t>").phones] == ["#", "p", "a", "n", "e", "#"]
    syll = lk.manifest.replace(festival=lk.manifest.festival.replace(stress="syllable"))
    lk2 = type(lk).__new__(type(lk))
    lk2.__dict__.update(lk.__dict__, manifest=syll)
    assert [p.symbol for p in _read(lk2, segs, words, "pane", "<t>").phones] == ["#", "p", "a1", "n", "e", "#"]


@needs_festival
def test_italian_festival_syllable_stress_agrees_with_its_phone_marks(kb):
    """Italian lp_diphone marks stress both ways: reading it from the syllables gives the same phones."""
    from moue.speech.festival import festival_utterance
    lk = kb.language("it")
    text = "la mamma mostra il quadro nuovo alla bambina"
    by_phone = [p.symbol for p in festival_utterance(lk, text).phones]
    syll = lk.manifest.replace(festival=lk.manifest.festival.replace(stress="syllable"))
    lk2 = type(lk).__new__(type(lk))
    lk2.__dict__.update(lk.__dict__, manifest=syll)
    assert [p.symbol for p in festival_utterance(lk2, text).phones] == by_phone
    assert sum(s.endswith("1") for s in by_phone) == 8


# -- Czech: the third language, built by the tutorial ------------------------------------------------
def _closed_at(kb, utt, symbols):
    st = run_lips(kb, utt)
    opening = st.curves[:, P["ULH"]] + st.curves[:, P["LLH"]]
    found = 0
    for p in utt.phones:
        if p.base in symbols:
            f = (st.frames >= p.start) & (st.frames < p.end)
            assert opening[f].min() <= 0, p
            found += 1
    return found


def test_czech_reads_text_and_closes_its_bilabials(kb):
    from moue.speech.builtin import text_to_utterance
    cs = kb.language("cs")
    utt = text_to_utterance(cs, "Babička peče chleba, maminka má malou kočku.")
    assert [p.symbol for p in utt.phones][:13] == ["#", "b", "a", "b", "i", "c~", "k", "a", "p", "e", "c~", "e", "ch"]
    assert _closed_at(kb, utt, {"p", "b", "m"}) == 8
    dur = {p.symbol: p.end - p.start for p in utt.phones}
    assert dur["a:"] > dur["a"] * 1.3                           # length is what tells Czech vowels apart


def test_czech_long_vowels_take_the_fuller_targets(kb):
    neutral = kb.language("cs").visemes["neutral"]
    for short in "aeiou":
        long_, s = neutral.vowels[short + ":"]["p"], neutral.vowels[short]["p"]
        assert long_.ULH.apex + long_.LLH.apex > s.ULH.apex + s.LLH.apex, short
    # and /u:/ protrudes, /i:/ spreads
    assert neutral.vowels["u:"]["t"].UP.apex > neutral.vowels["i:"]["t"].UP.apex + 1.0
    assert neutral.vowels["u:"]["t"].LW.apex < neutral.vowels["i:"]["t"].LW.apex


@needs_festival
def test_czech_festival_gives_the_built_in_phones_and_closures(kb):
    from moue.speech.builtin import text_to_utterance
    from moue.speech.festival import festival_utterance
    cs = kb.language("cs")
    text = "Maminka má malou kočku a velkého psa."
    fest = festival_utterance(cs, text)
    ours = text_to_utterance(cs, text)
    assert [p.symbol for p in fest.phones if p.base != "pause"] == [p.symbol for p in ours.phones if p.base != "pause"]
    assert _closed_at(kb, fest, {"p", "b", "m"}) == 5
    assert [w.text.lower() for w in fest.words][:3] == ["maminka", "má", "malou"]   # iso-8859-2 both ways


def test_fallback_patterns_give_long_vowels_their_short_ones(run, tmp_path):
    """A Czech KB whose viseme map has no long vowels: one KB027 per long vowel at the manifest, until a
    pattern "*:": "*" gives each its short vowel's targets."""
    import shutil
    kb_dir = tmp_path / "kb"
    assert run("kb", "new", "zz", "--from", "cs", "-o", kb_dir).code == 0
    vm = kb_dir / "rules/zz/visemes-from-cs.yaml"
    vm.write_text("".join(line for line in vm.read_text().splitlines(True) if not re.match(r'  "[aeiou]:": ', line)))
    assert run("kb", "map-visemes", "--kb", kb_dir, "--lang", "zz").code == 0
    assert run("kb", "derive-emotions", "--kb", kb_dir, "--lang", "zz").code == 0
    r = run("validate", kb_dir)
    errors = [line for line in r.out.splitlines() if " KB027 " in line]
    assert r.code == 1 and len(errors) == 5, r.out
    assert errors[0].endswith("KB027 'a:' has no vowel targets in visemes/zz/neutral.yaml and 6 other table(s) and "
                              "no fallback; 30 consonant(s) miss it as a context: add '\"a:\": <a measured vowel>' "
                              "under viseme_fallbacks, or give it an entry in rules/zz/visemes-from-cs.yaml (the "
                              "tables follow from the map when the KB loads)")
    manifest = kb_dir / "rules/zz/language.yaml"
    manifest.write_text(manifest.read_text() + 'viseme_fallbacks:\n  "*:": "*"        # a long vowel: its short one\n')
    r = run("validate", kb_dir)
    assert r.code == 0, r.out
    assert "5 symbols have no viseme targets of their own and use these fallbacks: a:->a, e:->e" in r.out
    kb = load_kb(kb_dir)
    timing = tmp_path / "mama.tsv"
    timing.write_text("#\t0\t0.1\nm\t0.1\t0.17\na:\t0.17\t0.31\nm\t0.31\t0.38\na\t0.38\t0.48\n#\t0.48\t0.7\n")
    utt = read_timing(kb, timing, "zz")
    assert _closed_at(kb, utt, {"m"}) == 2
    st = run_lips(kb, utt)
    assert st.kp_v[2, 1, P["ULH"]] == pytest.approx(st.kp_v[4, 1, P["ULH"]], abs=1.0)    # a: has a's targets
    # a pattern that names nothing, or has no '*' on one side, is a located error
    manifest.write_text(manifest.read_text().replace('"*:": "*"', '"*;": "*"\n  "x*": "y"'))
    r = run("validate", kb_dir)
    assert r.code == 1
    assert "KB020 the pattern '*;' matches no symbol of the language" in r.out
    assert "KB020 a fallback pattern has one '*' on each side ('*:': '*'), not 'x*': 'y'" in r.out
    shutil.rmtree(kb_dir)


@pytest.mark.parametrize("lang", ["es", "de", "ja"])
def test_a_palatal_glide_is_spread_not_rounded(kb, lang):
    """Issue 33: /j/ took Italian /w/'s rounded lips (the nearest features, w being labial-velar); an
    unrounded consonant now takes its lips from a measured consonant whose lips are not rounded in the data
    (moue kb new --espeak, ROUNDING_PLACES), so the palatal glide, /ʎ/ and /ç/ are not protruded."""
    import numpy as np
    table = kb.language(lang).visemes["neutral"]
    for c in ("j", "ʎ", "ʝ", "ç"):
        if c not in table.consonants:
            continue
        up = np.mean([e.UP.apex for e in table.consonants[c].values()])
        lw = np.mean([e.LW.apex for e in table.consonants[c].values()])
        assert up < 1.0 and lw > -1.0, (lang, c, up, lw)


def test_kb_new_says_what_it_wrote_and_its_next_command_works(run, tmp_path):
    """Issue 34 item 7 / issue 33 items 7, 12: a summary instead of 67 paths (--list prints them), a first
    command that runs as printed, the steps in the order that works, and the agent styles copied (a new
    language's agent blinks and moves its head)."""
    kb = tmp_path / "kb"
    r = run("kb", "new", "xx", "--from", "it", "-o", kb)
    assert r.code == 0 and r.out == ""
    assert r.err == (
        f"moue kb new: wrote 54 files in {kb} (rules: 4, expressions: 4, expressions/targets: 2, schemas: 22, "
        f"expressions/styles: 2, rules/it: 11, visemes/it: 1, rules/xx: 8); it animates at once, "
        f"with the lips of 'it':\n"
        f"  moue animate --kb {kb} --lang xx --text \"mamma\" -o out.fap\n"
        f"next steps (moue docs new-language):\n"
        f"  1. edit {kb}/rules/xx/language.yaml (phonemes, classes) and {kb}/rules/xx/speech.yaml (letters)\n"
        f"  2. edit {kb}/rules/xx/visemes-from-it.yaml: its viseme tables follow from it when the KB loads\n"
        f"  3. moue validate {kb} && moue test {kb}\n")
    command = r.err.splitlines()[1].split()
    assert command[:2] == ["moue", "animate"]
    out = tmp_path / "out.fap"
    assert run(*[c.strip('"') for c in command[1:-1]], out).code == 0
    values = np.array([list(map(float, line.split())) for line in out.read_text().splitlines()[3::2]])
    assert values.shape[0] > 10
    blink = run("animate", "--kb", kb, "--lang", "xx", "--text", "mamma mamma mamma mamma mamma mamma mamma mamma",
                "-o", tmp_path / "b.json", "--seed", "1")
    assert blink.code == 0
    data = json.loads((tmp_path / "b.json").read_text())
    assert "close_t_l_eyelid" in data["names"]                    # the default style's blinks
    listed = run("kb", "new", "yy", "--from", "it", "-o", tmp_path / "kb2", "--list")
    assert len(listed.out.splitlines()) == 54 and listed.out.splitlines()[0].startswith(str(tmp_path / "kb2"))


def test_golden_files_are_validated_and_a_bad_line_does_not_stop_the_rest(run, tmp_path):
    """Issue 33 item 13: validate reads the golden case files (a line with spaces for its TAB, an unknown
    phone, each located); moue test reports those lines and still runs the others; --lang picks one
    language; every path is shown as the KB folder given plus the file, as validate shows them."""
    kb = tmp_path / "kb"
    assert run("kb", "new", "xx", "--from", "it", "-o", kb).code == 0
    tests = kb / "rules/xx/tests"
    tests.mkdir()
    (tests / "words.tsv").write_text("mamma\tm a1 m m a\npapa    p a1 p a\nmela\tm e1 l q\nmamma mia\tclosed at m\n")
    r = run("validate", kb)
    assert r.code == 1
    assert [line for line in r.out.splitlines() if " W10" not in line] == [
        f"{kb}/rules/xx/tests/words.tsv:2:1: IN002 expected TEXT<TAB>PHONES or TEXT<TAB>closed at SYMBOLS, got 1 "
        "field(s) (spaces where a TAB should be?)",
        f"{kb}/rules/xx/tests/words.tsv:3:13: KB020 'q' is not a phone of language 'xx'"]
    r = run("test", kb, "--lang", "xx")
    assert r.code == 1 and r.err.endswith(f"moue test: 2 of 4 case(s) pass in {kb}\n")
    assert [line.split(": ")[0].rsplit(":", 2)[0] for line in r.out.splitlines()] == [
        f"{kb}/rules/xx/tests/words.tsv"] * 2
    assert run("test", kb, "--lang", "it").code == 0


def test_word_joiners_keep_a_word_whole(run, tmp_path):
    """Issue 33 item 9: an apostrophe between letters splits a word unless speech.yaml lists it in
    word_joiners (Finnish vaa'an is one word; Italian l'amico stays l + amico)."""
    kb = tmp_path / "kb"
    assert run("kb", "new", "fi", "--from", "it", "-o", kb).code == 0
    speech = kb / "rules/fi/speech.yaml"
    assert '\nword_joiners: ""\n' in speech.read_text()
    split = run("phonemes", "--kb", kb, "--lang", "fi", "vaa'an", "--format", "json")
    speech.write_text(speech.read_text().replace('\nword_joiners: ""\n', "\nword_joiners: \"'\"\n"))
    whole = run("phonemes", "--kb", kb, "--lang", "fi", "vaa'an", "--format", "json")
    assert split.code == whole.code == 0
    assert [w["text"] for w in json.loads(split.out)["words"]] == ["vaa", "an"]
    assert [w["text"] for w in json.loads(whole.out)["words"]] == ["vaa'an"]
    italian = run("phonemes", "l'amico", "--format", "json")
    assert [w["text"] for w in json.loads(italian.out)["words"]] == ["l", "amico"]


def test_a_golden_closure_fails_when_the_class_targets_are_wrong(run, tmp_path):
    """Issue 33 item 5: giving /m/ the lips of /n/ passed validate and test (the interpolation pass keeps
    one closed frame of every bilabial whatever its targets); now the closure case checks the phoneme's
    own targets in every table and fails, naming the entry."""
    import re as _re
    kb = tmp_path / "kb"
    assert run("kb", "new", "xx", "--from", "it", "-o", kb).code == 0
    tests = kb / "rules/xx/tests"
    tests.mkdir()
    (tests / "lips.tsv").write_text("mamma\tclosed at m\n")
    assert run("test", kb, "--lang", "xx").code == 0
    assert run("kb", "map-visemes", "--kb", kb, "--lang", "xx", "--write").code == 0      # to edit by hand
    table = kb / "visemes/xx/neutral.yaml"
    text = table.read_text()

    def block(sym):
        return _re.search(rf'(?m)^  "{sym}":\n(?:    .*\n)+', text).group(0)
    table.write_text(text.replace(block("m"), block("n").replace('  "n":', '  "m":', 1)))
    assert run("validate", kb).code == 0                        # a valid table: only the test can tell
    r = run("test", kb, "--lang", "xx")
    assert r.code == 1
    first = r.out.splitlines()[0]
    assert first.startswith(f"{kb}/rules/xx/tests/lips.tsv:1: mamma: expected /m/ closed, but its neutral targets "
                            "open the lips: ULH + LLH = "), first
    assert first.endswith("(visemes/xx/neutral.yaml)")


# -- dialects (issue 33 item 14) ------------------------------------------------------------------------

DIALECT = """provenance: {kind: proposed, source: "a test dialect"}
id: "it-ve"
extends: it
name: Italian (Veneto)
files:
  speech: speech.yaml
"""
DIALECT_SPEECH = """rules:
  - {id: it.g2p.e_acute, in: "é", out: E, stressed: true}
  - {id: it.g2p.x, in: x, out: s}
  - {id: ve.g2p.s_final, in: s, out: z, after: ["#"], insert_before: it.g2p.s}
remove: [it.g2p.i_acute]
"""


def _dialect(kb_dir, speech: str = DIALECT_SPEECH, manifest: str = DIALECT):
    d = kb_dir / "rules" / "it-ve"
    d.mkdir(exist_ok=True)
    (d / "language.yaml").write_text(manifest)
    (d / "speech.yaml").write_text(speech)
    return d


def _phones(run, kb_dir, text, lang="it-ve"):
    r = run("phonemes", text, "--kb", kb_dir, "--lang", lang)
    assert r.code == 0, r.err
    return [line.split("\t")[0] for line in r.out.splitlines()]


def test_a_dialect_states_only_what_differs_and_takes_the_rest_from_its_language(run, kb_copy, tmp_path):
    _dialect(kb_copy)
    r = run("validate", kb_copy)
    assert r.code == 0, r.err
    assert "error" not in r.err.split("moue validate:")[0]
    kb = load_kb(kb_copy)
    ve, it = kb.language("it-ve"), kb.language("it")
    assert ve.manifest.extends == "it" and ve.manifest.name == "Italian (Veneto)"
    assert ve.manifest.phonemes == it.manifest.phonemes and ve.manifest.classes == it.manifest.classes
    assert ve.viseme_paths == it.viseme_paths                       # the language's tables, shared
    assert ve.lexicon_path == it.lexicon_path and ve.files["coarticulation"] == it.files["coarticulation"]
    ids = [rule.id for rule in ve.speech.rules]
    parent = [rule.id for rule in it.speech.rules]
    assert "it.g2p.i_acute" in parent and "it.g2p.i_acute" not in ids                 # removed
    assert ids.index("ve.g2p.s_final") == ids.index("it.g2p.s") - 1                  # inserted where asked
    x, px = ids.index("it.g2p.x"), parent.index("it.g2p.x")
    assert ids[x - 1:x + 2] == parent[px - 1:px + 2]                                 # replaced in place
    assert next(r for r in ve.speech.rules if r.id == "it.g2p.x").out == "s"
    assert ve.speech.stress == it.speech.stress and ve.speech.durations == it.speech.durations
    # what a person gets: the dialect's rules where it has its own, Italian's elsewhere
    assert _phones(run, kb_copy, "xe sé bes") == ["#", "s", "e1", "s", "E1", "b", "E1", "z", "#"]
    assert _phones(run, kb_copy, "xe sé bes", "it") == ["#", "k", "s", "e1", "s", "e1", "b", "E1", "s", "#"]
    frames = {}
    for lang in ("it-ve", "it"):                     # no dialect rule in these words: Italian's lips, exactly
        out = tmp_path / f"{lang}.fap"
        assert run("animate", "--kb", kb_copy, "--lang", lang, "--text", "la mamma", "-o", out).code == 0
        frames[lang] = [line for line in out.read_text().splitlines() if not line.startswith("#")]
    assert len(frames["it"]) > 40 and frames["it-ve"][1:] == frames["it"][1:]       # (the header names the language)
    # a later fix to Italian reaches the dialect (a rule the dialect does not touch)
    speech = kb_copy / "rules" / "it" / "speech.yaml"
    text = speech.read_text()
    assert "  - {id: it.g2p.k, in: k, out: k}\n" in text
    speech.write_text(text.replace("  - {id: it.g2p.k, in: k, out: k}\n", "  - {id: it.g2p.k, in: k, out: g}\n"))
    assert _phones(run, kb_copy, "kaki")[1] == "g"


def test_a_dialect_s_errors_are_located_in_the_file_that_wrote_them_once(run, kb_copy):
    _dialect(kb_copy, DIALECT_SPEECH.replace("out: z,", "out: Q,"))
    r = run("validate", kb_copy)
    assert r.code == 1
    assert f"{kb_copy}/rules/it-ve/speech.yaml:4:38: KB020 rule 've.g2p.s_final': unknown phoneme 'Q'" in r.out
    # an error in what the dialect inherits: in Italian's file, at Italian's line, said once
    speech = kb_copy / "rules" / "it" / "speech.yaml"
    lines = speech.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("  - {id: it.g2p.k,"))
    lines[k] = "  - {id: it.g2p.k, in: k, out: QQ}"
    speech.write_text("\n".join(lines) + "\n")
    _dialect(kb_copy)
    r = run("validate", kb_copy)
    assert r.code == 1
    want = f"{kb_copy}/rules/it/speech.yaml:{k + 1}:32: KB020 rule 'it.g2p.k': unknown phoneme 'QQ'"
    assert r.out.count(want) == 1 and "rules/it-ve/" not in r.out


def test_a_dialect_s_extends_and_remove_are_checked(run, kb_copy):
    _dialect(kb_copy, DIALECT_SPEECH.replace("remove: [it.g2p.i_acute]", "remove: [it.g2p.i_acute, it.g2p.nope]"))
    r = run("validate", kb_copy)
    assert r.code == 1
    assert f"{kb_copy}/rules/it-ve/speech.yaml:5:26: KB033 remove: no rule 'it.g2p.nope' in rules/it/speech.yaml " \
           "to remove" in r.out
    _dialect(kb_copy, manifest=DIALECT.replace("extends: it", "extends: itt"))
    r = run("validate", kb_copy)
    assert r.code == 1
    assert f"{kb_copy}/rules/it-ve/language.yaml:3:10: KB033 extends: no language 'itt' in this knowledge base" in r.out
    _dialect(kb_copy, manifest=DIALECT.replace('id: "it-ve"\n', ""))
    assert "KB011 missing required key 'id': a dialect names itself" in run("validate", kb_copy).out
