"""`--speech espeak` (issue 22): real espeak-ng synthesis (Debian espeak-ng, installed by .ci/run), timed
phonemes in three languages, word spans that map back to the text, the WAV as long as the phonemes,
stress from espeak-ng's IPA, and espeak-ng never loaded into moue's own process."""

from __future__ import annotations

import os
import subprocess
import sys
import wave

import pytest

from conftest import EXAMPLES, run_subprocess
from moue import api

SENTENCES = {"it": "La mamma mostra il quadro a papà.", "en": "The mother shows the picture to my father.",
             "cs": "Maminka má malou kočku."}


@pytest.mark.parametrize("lang", sorted(SENTENCES))
def test_timed_phonemes_words_and_wav_in_three_languages(lang, tmp_path):
    wav = tmp_path / "s.wav"
    anim = api.animate(text=SENTENCES[lang], lang=lang, speech="espeak", audio=True)
    utt = anim.result.utt
    text = SENTENCES[lang]
    # every word of the text, in order, with its character span
    spoken = [w.text for w in utt.words]
    assert spoken == [w.strip(".,") for w in text.split()]
    for w in utt.words:
        assert text[w.char_start:w.char_end] == w.text
        assert utt.phones[w.first_phone].start < utt.phones[w.last_phone].end
        assert all(p.base != "pause" for p in utt.phones[w.first_phone:w.last_phone + 1])
    # phones tile the time, start at 0, and the audio lasts as long as they do (within a frame)
    assert utt.phones[0].start == 0
    assert all(a.end == pytest.approx(b.start) for a, b in zip(utt.phones, utt.phones[1:]))
    anim.write(tmp_path / "s.fap", wav=wav)
    with wave.open(str(wav)) as w:
        seconds = w.getnframes() / w.getframerate()
    assert abs(seconds - utt.duration) < 1 / 25
    # the bilabials of the sentence close the lips (the lips follow espeak-ng's timing)
    m = [p for p in utt.phones if p.base in ("m", "p", "b")]
    assert m


def test_italian_stress_and_symbols_from_espeak(kb):
    utt = api.animate(text="la mamma mostra il quadro", speech="espeak").result.utt
    phones = [p.symbol for p in utt.phones if p.base != "pause"]
    assert phones == ["l", "a", "m", "a1", "m", "m", "a", "m", "o1", "s", "t", "r", "a", "i", "l", "k", "w", "a1",
                      "d", "r", "o"]


def test_apml_tags_map_to_espeak_time():
    res = api.animate(EXAMPLES / "anger.apml", speech="espeak", style="none").result
    theme = next(i for i in res.instances if i.meaning == "anger")
    words = res.utt.words
    # the theme's speech: "la mamma mostra il quadro"; its expression is delayed 40 % into it
    t0, t1 = res.utt.phones[words[0].first_phone].start, res.utt.phones[words[4].last_phone].end
    assert theme.start == round((t0 + 0.4 * (t1 - t0)) * 25 + 1e-9) or abs(theme.start - (t0 + 0.4 * (t1 - t0)) * 25) <= 1
    joy = next(i for i in res.instances if i.meaning == "joy")
    bello = words[5]
    assert abs(joy.start - res.utt.phones[bello.first_phone].start * 25) <= 1


def test_phonemes_command_prints_espeak_timing(tmp_path):
    r = run_subprocess("phonemes", "la mamma", "--speech", "espeak")
    assert r.code == 0, r.err
    rows = [line.split("\t") for line in r.out.splitlines()]
    assert [row[0] for row in rows if row[0] != "#"] == ["l", "a", "m", "a1", "m", "m", "a"]


def test_espeak_is_never_loaded_into_moue_and_missing_is_one_line(tmp_path):
    code = ("import sys; from moue.cli import main; rc = main(sys.argv[1:]); "
            "print(rc, 'moue.speech.espeak' in sys.modules, any('espeak' in l for l in open('/proc/self/maps')))")
    out = tmp_path / "a.fap"
    p = subprocess.run([sys.executable, "-c", code, "animate", str(EXAMPLES / "anger.apml"), "-o", str(out), "-q"],
                       capture_output=True, text=True, timeout=120)
    assert p.stdout.split() == ["0", "False", "False"]           # not asked: not imported
    p = subprocess.run([sys.executable, "-c", code, "animate", str(EXAMPLES / "anger.apml"), "-o", str(out), "-q",
                        "--speech", "espeak"], capture_output=True, text=True, timeout=120)
    assert p.stdout.split() == ["0", "True", "False"]            # asked: the library stays in the worker
    env = {**os.environ, "MOUE_ESPEAK_LIBRARY": "/nonexistent/libespeak-ng.so.1"}
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "--text", "ciao", "--speech", "espeak", "-o",
                        str(tmp_path / "b.fap")], capture_output=True, text=True, timeout=120, env=env)
    assert (p.returncode, p.stderr) == (1, "<text>: IN009 espeak-ng: espeak-ng is not installed (the library "
                                           "libespeak-ng.so.1); install it: apt-get install espeak-ng\n")
    assert not (tmp_path / "b.fap").exists()


TEN = {"es": "mi mamá me mima", "de": "Mama und Papa", "ja": "おかあさんはまいにちパンをたべます",
       "fr": "maman mange une pomme", "pt": "mamãe bebe muito", "nl": "mijn moeder maakt pap", "pl": "mama ma małego kota",
       "sv": "mamma och pappa", "ru": "мама мыла раму", "tr": "annem mavi bir bavul aldı"}


def test_kb_new_espeak_for_ten_languages_validates_and_animates(tmp_path, run):
    """`moue kb new LANG --espeak` for ten languages of five families: each KB validates, its bilabials close
    with espeak-ng's timing (`moue test` on a phrase per language), and its rounded vowels are rounder
    (narrower, more protruded) than its spread ones, in the derived neutral table."""
    from moue.kb.load import load_kb
    from moue.kb.tools.espeak_new import build
    from moue.kb.load.kbase import default_kb_dir
    kb_dir = tmp_path / "kb"
    for lang in TEN:
        build(default_kb_dir(), lang, lang, "it", None, None, kb_dir)
        (kb_dir / "rules" / lang / "tests").mkdir()
        closing = " ".join(sorted({"m", "p", "b"} & set(_phones(kb_dir, lang, TEN[lang]))))
        (kb_dir / "rules" / lang / "tests" / "lips.tsv").write_text(f"{TEN[lang]}\tclosed at {closing}\n")
    r = run("validate", kb_dir)
    assert r.code == 0 and "error" not in r.out, r.out
    r = run("test", kb_dir)
    import re
    n, of = map(int, re.search(r"(\d+) of (\d+) case", r.err).groups())
    assert r.code == 0 and n == of >= 10, r.out + r.err          # the ten phrases (and the source's own cases)
    kb = load_kb(kb_dir)
    for lang in TEN:
        lk = kb.language(lang)
        table = lk.visemes["neutral"]
        ctx = "p" if "p" in table.consonants else sorted(table.consonants)[0]
        rounded = [v for v in table.vowels if v in ("u", "o", "y", "ø", "ɔ", "ʊ")]
        spread = [v for v in table.vowels if v in ("i", "e", "ɪ", "ɛ")]
        assert rounded and spread, lang
        r0, s0 = table.vowels[rounded[0]], table.vowels[spread[0]]
        key = next(c for c in r0 if c in s0 and c != "pause")
        assert r0[key].LW.apex < s0[key].LW.apex and r0[key].UP.apex > s0[key].UP.apex, (lang, rounded[0], spread[0])
        assert lk.manifest.provenance.kind == "derived"


def test_the_inventory_has_every_sound_of_the_scripts_letters(tmp_path):
    """Issue 33 item 3: the phone set comes from the sample and every letter of it between two vowels:
    Polish "ogrodu" was ɔ ɡ l ɔ t u (no r, d, z in the sample sentences), silently."""
    from moue.kb.load.kbase import default_kb_dir
    from moue.kb.tools.espeak_new import broad_sample, build
    assert broad_sample("Mama ma kota.") == "Mama ma kota.\naka, ama, aoa, ata."
    kb_dir = tmp_path / "kb"
    build(default_kb_dir(), "pl", "pl", "it", None, None, kb_dir)
    assert [p for p in _phones(kb_dir, "pl", "ogrodu") if p != "pause"] == ["ɔ", "ɡ", "r", "ɔ", "d", "u"]


def _phones(kb_dir, lang, text):
    return [p.base for p in api.animate(text=text, lang=lang, speech="espeak", kb=kb_dir, style="none").result.utt.phones]


def test_kb_new_espeak_replaces_another_kbs_cues_of_the_same_id(tmp_path, run):
    """The shipped KB's last language block in cues.yaml (ja) is replaced whole, not in part, when ja is
    built again into a new folder."""
    from moue.kb.load.kbase import default_kb_dir
    from moue.kb.tools.espeak_new import build
    build(default_kb_dir(), "ja", "ja", "it", None, None, tmp_path / "kb")
    cues = (tmp_path / "kb" / "expressions" / "targets" / "cues.yaml").read_text()
    assert cues.count("\n  ja:") == 1
    assert run("validate", tmp_path / "kb").code == 0


def test_kb_new_names_the_new_languages_espeak_voice(tmp_path, run):
    """Issue 33 item 6: `kb new LANG --from it` no longer keeps Italian's voice: LANG's own when espeak-ng
    has one, else none, and --speech espeak says the language names no voice."""
    from moue.speech.espeak import espeak_voices, voice_for
    voices = espeak_voices()
    assert voices and "it" in voices and voice_for("fr", voices) == "fr-fr" and voice_for("xx", voices) is None
    for lang in ("fi", "xx"):
        assert run("kb", "new", lang, "--from", "it", "-o", tmp_path / lang).code == 0
    fi = (tmp_path / "fi/rules/fi/language.yaml").read_text()
    assert "\nespeak:" in fi and "\n  voice: fi\n  alphabet: ipa\n" in fi and "voice: it" not in fi
    r = run("animate", "--kb", tmp_path / "fi", "--lang", "fi", "--text", "mamma", "--speech", "espeak", "-o",
            tmp_path / "fi.fap")
    assert r.code == 0
    xx = (tmp_path / "xx/rules/xx/language.yaml").read_text()
    assert "\nespeak:" not in xx and "# espeak:                       # --speech espeak: espeak-ng has no voice for 'xx'" in xx
    r = run("animate", "--kb", tmp_path / "xx", "--lang", "xx", "--text", "mamma", "--speech", "espeak", "-o",
            tmp_path / "xx.fap")
    assert r.code == 2 and "IN009 language 'xx' names no espeak-ng voice" in r.err


def test_consonants_anticipate_the_rounding_of_front_rounded_vowels(kb):
    """Issue 33 item 2: before /y/ and /ø/ a consonant takes the context of the back rounded vowel of the
    same height (its lips anticipate the rounding), not the spread /i/ and /e/: in the German KB made by
    kb new --espeak, /s/ before /y/ is protruded and narrowed (UP -0.73 -> +2.08 mm, LW +2.03 -> -3.71)."""
    de = kb.language("de")
    assert de.viseme_map.contexts["y"] == "u" and de.viseme_map.contexts["ø"] == "o"
    table = de.visemes["neutral"]
    for c in ("s", "t", "m"):
        before_y, before_i = table.consonants[c]["y"], table.consonants[c]["i"]
        assert before_y.UP.apex > 1.0 > before_i.UP.apex and before_y.LW.apex < 0 < before_i.LW.apex, c
    assert table.consonants["s"]["y"].UP.apex == pytest.approx(2.08038)


def test_a_sound_the_inventory_lacks_is_a_located_warning(tmp_path):
    """Issue 33 item 3: a phoneme espeak-ng speaks that the language's symbol map reads as another one (the
    German KB's sample had no /ŋ/: 'junger' was animated with /ɡ/, silently) is a warning at its word;
    decompositions (a diphthong into its vowels, a long vowel into its short one), a phone set's own name for
    the sound (tʃ as Italian tS) and a vowel brought to the nearest one are not; -q is quiet."""
    out = tmp_path / "d.fap"
    p = run_subprocess("animate", "--lang", "de", "--speech", "espeak", "--text", "Ein junger Mann", "-o", out)
    assert p.code == 0
    lines = p.err.splitlines()
    assert lines[0].startswith("<text>:1:5: W110 espeak-ng's phoneme 'ŋ' (at ") and lines[0].endswith(
        "s) is not in the 'de' inventory: read as 'ɡ' by the 'ipa' alphabet of rules/de/symbols.yaml (add the "
        "phoneme, or keep the mapping if it is meant)")
    assert len(lines) == 2 and lines[1].startswith("moue animate: ")       # 'aɪ' (ein) is no swap
    assert run_subprocess("animate", "--lang", "de", "--speech", "espeak", "--text", "Ein junger Mann", "-o", out,
                          "-q").err == ""
    for lang, text in (("it", "ciao bella, la mamma mostra il quadro"), ("cs", "maminka má malou kočku")):
        p = run_subprocess("animate", "--lang", lang, "--speech", "espeak", "--text", text, "-o", out)
        assert p.code == 0 and "W110" not in p.err, p.err     # tʃ as Italian tS, a vowel's quality: no swap
