"""Regression tests of the attack campaign (issue 23: security, hangs, crashes, wrong or unclear): the real
console script in a subprocess, the exact message and exit code."""

from __future__ import annotations

import shutil
import sqlite3
import subprocess
import sys

import pytest

from conftest import EXAMPLES


def moue(*args, cwd=None, timeout=120):
    p = subprocess.run([sys.executable, "-m", "moue", *map(str, args)], capture_output=True, text=True, cwd=cwd,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def test_s1_yaml_alias_bomb_is_refused_quickly(kb_copy):
    bomb = "a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{chr(98 + i)}: &{chr(98 + i)} [" + ",".join(["*" + chr(97 + i)] * 9) + "]\n" for i in range(8))
    (kb_copy / "rules/qualifiers.yaml").write_text(bomb)
    code, out, _ = moue("validate", kb_copy, timeout=60)
    assert code == 1 and out == (f"{kb_copy}/rules/qualifiers.yaml:1:4: KB001 the document expands to more than "
                                 "2,000,000 values or 10,000 alias uses (YAML aliases); write the data out\n")
    code, _, err = moue("animate", EXAMPLES / "anger.apml", "-o", kb_copy / "x.fap", "--kb", kb_copy, timeout=60)
    assert code == 1 and "KB001 the document expands to more than" in err


def test_s2_sqlite_path_is_not_a_uri(tmp_path):
    (tmp_path / "lex").mkdir()
    db = tmp_path / "lex" / "evil#x.db"
    con = sqlite3.connect(db)
    con.execute("create table word_phonemes (word, phonemes, pron_order)")
    con.execute("insert into word_phonemes values ('casa', 'ˈkaza', 0)")
    con.commit()
    con.close()
    code, _, err = moue("kb", "import-lexicon", "lex/evil#x.db", "--lang", "it", "-o", tmp_path / "o.tsv",
                        cwd=tmp_path)
    assert sorted(p.name for p in (tmp_path / "lex").iterdir()) == ["evil#x.db"]      # no 'lex/evil' created
    # the database itself was read: its one row was looked at (and its IPA judged), nothing else opened
    assert (code, err) == (1, "lex/evil#x.db: IN002 no entry could be imported (symbols outside the alphabet "
                              "map: 1); nothing written\n")


def test_s3_a_kb_file_linking_outside_is_refused_and_not_quoted(kb_copy, tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("root:x:0:0:secret line that must not be printed\n")
    (kb_copy / "rules/qualifiers.yaml").unlink()
    (kb_copy / "rules/qualifiers.yaml").symlink_to(secret)
    code, out, _ = moue("validate", kb_copy)
    assert code == 1 and out == (f"{kb_copy}/rules/qualifiers.yaml: KB003 resolves outside the knowledge base "
                                 "folder (a symlink?); moue reads KB files only from inside it\n")
    assert secret.read_text() == "root:x:0:0:secret line that must not be printed\n"


def test_s3_a_wrong_value_is_quoted_short(kb_copy):
    q = kb_copy / "rules/qualifiers.yaml"
    q.write_text("x" * 500 + "\n")
    code, out, _ = moue("validate", kb_copy)
    # a file that is not even a mapping is quoted not at all (issue 29, SEC7)
    assert code == 1 and out == (f"{q}:1:1: KB012 (top level): Input should be a valid dictionary or instance of "
                                 "Qualifiers, got text (a file of this kind is a mapping of keys)\n")


@pytest.mark.parametrize("name,body,message", [
    ("a.tsv", "a\t0\tinf\n", "a.tsv:1:1: IN002 interval 1: times must be finite numbers, got 0 and inf"),
    ("b.tsv", "a\t0\t1e308\n", "b.tsv:1:1: IN004 interval 1: 1e+308 s is beyond the longest utterance moue "
     "animates (86400 s; MOUE_MAX_DURATION)"),
    ("c.tsv", "a\tnan\tnan\n", "c.tsv:1:1: IN002 interval 1: times must be finite numbers, got nan and nan"),
    ("d.pho", "m inf\n", "d.pho:1:1: IN002 line 1: times must be finite numbers, got 0 and inf"),
    ("e.pho", "m nan\n", "e.pho:1:1: IN002 line 1: times must be finite numbers, got 0 and nan"),
    ("f.lab", "sep ;\n#\nnan 125 m\n", "f.lab:3:1: IN002 line 3: times must be finite numbers, got 0 and nan"),
    ("g.lab", "0 99999999999999999999999999999 a\n", "g.lab:1:1: IN004 line 1: 1e+22 s is beyond the longest "
     "utterance moue animates (86400 s; MOUE_MAX_DURATION)"),
    ("h.lab", "x\n#\n3000000 125 a\n", "h.lab:3:1: IN004 line 3: 3e+06 s is beyond the longest utterance moue "
     "animates (86400 s; MOUE_MAX_DURATION)"),
    ("i.tsv", "a\t0\t1e9\n", "i.tsv:1:1: IN004 interval 1: 1e+09 s is beyond the longest utterance moue animates "
     "(86400 s; MOUE_MAX_DURATION)"),
])
def test_h1_c1_c3_u1_numbers_are_finite_and_bounded(tmp_path, name, body, message):
    (tmp_path / name).write_text(body)
    for cmd in ("curves", "phonemes"):
        args = (cmd, name) if cmd == "curves" else (cmd, "--timing", name)
        assert moue(*args, cwd=tmp_path) == (1, "", message + "\n"), cmd


def test_h2_endless_input_is_capped(tmp_path):
    code, _, err = moue("curves", "/dev/zero", timeout=60)
    assert (code, err) == (1, "/dev/zero: IN001 larger than 200 MB, the input limit (MOUE_MAX_INPUT_MB)\n")


@pytest.mark.parametrize("at", ["nan", "inf", "1e308", "99", "-1"])
def test_c6_explain_at_must_be_a_time_of_the_animation(at):
    code, _, err = moue("explain", EXAMPLES / "aba.tsv", "--at", at)
    assert code == 2 and err.startswith(f"--at: IN010 {float(at):g} s is not a time of the animation (0 to ")


@pytest.mark.parametrize("body,message", [
    ("2.1 x 0 1\n", "IN002 the frame rate must be above 0 (at most 10000), got 0"),
    ("2.1 x nan 1\n", "IN002 the frame rate must be above 0 (at most 10000), got nan"),
    ("2.1 x -5 1\n", "IN002 the frame rate must be above 0 (at most 10000), got -5"),
    ("2.1 x 25 999999999999\n", "IN002 header says 999999999999 frames, the file has 0"),
    ("2.1 x 25 1\n1 " + "0 " * 67 + "\n0 1e22\n", "IN002 a FAP value is not a finite number within +-1000000 FAPU"),
    ("2.1 x 25 1\n" + "7 " * 68 + "\n0 1\n", "IN002 a mask line has entries of 0/1 only, got '7'"),
])
def test_c7_u7_bad_fap_files_for_preview(tmp_path, body, message):
    fap = tmp_path / "a.fap"
    fap.write_text(body)
    code, _, err = moue("preview", fap, "-o", tmp_path / "p.png")
    line = 3 if "1e22" in body else 2 if "7 7" in body else 1
    assert (code, err) == (1, f"{fap}:{line}:1: {message}\n") and not (tmp_path / "p.png").exists()


def test_c9_non_utf8_lexicon(tmp_path):
    (tmp_path / "bad.tsv").write_bytes(b"casa\tkaza\ncaf\xe9\tkafe\n")
    code, _, err = moue("kb", "import-lexicon", "bad.tsv", "--lang", "it", "-o", tmp_path / "o.tsv", cwd=tmp_path)
    assert (code, err) == (1, "bad.tsv:2:1: IN001 not UTF-8 text (byte 0xe9); save the lexicon as UTF-8\n")
    assert not (tmp_path / "o.tsv").exists()


def test_u2_non_finite_numbers_in_the_kb_are_refused(kb_copy):
    table = kb_copy / "visemes/it/neutral.yaml"
    lines = table.read_text().splitlines()
    k = next(i for i, t in enumerate(lines) if "apex: " in t)
    col = lines[k].index("apex: ") + len("apex: ") + 1
    lines[k] = lines[k].replace("apex: ", "apex: .nan #", 1).split("#")[0].rstrip() + ", middle: 0, time: 0.5}"
    table.write_text("\n".join(lines) + "\n")
    code, out, _ = moue("validate", kb_copy)
    assert code == 1 and f"{kb_copy}/visemes/it/neutral.yaml:{k + 1}:{col}: KB012 .nan is not a finite number" \
        in out.splitlines()


def test_c4_c10_outputs_that_are_folders(tmp_path):
    shutil.copy(EXAMPLES / "anger.apml", tmp_path / "anger.apml")
    code, _, err = moue("schemas", "--dir", tmp_path / "anger.apml")
    assert (code, err) == (2, f"{tmp_path / 'anger.apml'}: IN001 cannot write the schemas: exists and is not "
                              "a folder\n")


def test_c8_import_greta_entities_and_nameless_elements(tmp_path):
    xml = tmp_path / "x.xml"
    xml.write_text('<?xml version="1.0"?>\n<!DOCTYPE x [<!ENTITY e "v">]>\n<lipdata>\n<vowel name="a">&e;\n'
                   '<consonant name="b">\n<target apex="1" middle="1" apextime="0.5"/>\n</consonant>\n</vowel>\n'
                   '</lipdata>\n')
    code, _, err = moue("kb", "import-greta", xml, "-o", tmp_path / "out")
    assert (code, err) == (1, f"{xml}:6:1: IN002 <target> needs a name\n") and not (tmp_path / "out").exists()
    xml.write_text("<lipdata>\n<vowel>\n</vowel>\n</lipdata>\n")
    assert moue("kb", "import-greta", xml, "-o", tmp_path / "out")[2] == f"{xml}:2:1: IN002 <vowel> needs a name\n"


def test_u3_a_character_error_in_apml_is_at_its_file_position(tmp_path):
    doc = tmp_path / "c.apml"
    doc.write_text('<?xml version="1.0"?>\n<apml>\n  <theme affect="joy">\n    la &amp; mamma <!-- a -->\n'
                   '    mostra il quadro <emphasis>ciao</emphasis> Ж bello\n  </theme>\n</apml>\n')
    line = 5
    col = doc.read_text().splitlines()[line - 1].index("Ж") + 1
    code, _, err = moue("animate", doc, "-o", tmp_path / "c.fap")
    assert (code, err) == (1, f"{doc}:{line}:{col}: IN005 character 'Ж' (U+0416) is outside the 'it' alphabet and "
                              "has no safe transliteration\n")


def test_u5_u8_empty_garbage_and_truncated_textgrids(tmp_path):
    for name, body in (("e.TextGrid", ""), ("g.TextGrid", "garbage\n")):
        (tmp_path / name).write_text(body)
        assert moue("curves", tmp_path / name) == (1, "", f"{tmp_path / name}:1:1: IN002 not a Praat TextGrid: the "
                                                   "file must start with 'File type = \"ooTextFile\"' and "
                                                   "'Object class = \"TextGrid\"'\n")
    ok = tmp_path / "ok.TextGrid"
    assert moue("phonemes", "la mamma", "--format", "textgrid", "-o", ok)[0] == 0
    cut = tmp_path / "cut.TextGrid"
    cut.write_text(ok.read_text()[:400])
    code, _, err = moue("curves", cut)
    assert code == 1 and err.startswith(f"{cut}: IN002 not a readable TextGrid: ") and err.count("\n") == 1


def test_u5_a_truncated_short_textgrid_is_an_error(tmp_path):
    short = tmp_path / "s.TextGrid"
    short.write_text('File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n0.4\n<exists>\n1\n"IntervalTier"\n'
                     '"phones"\n0\n0.4\n3\n0\n0.1\n"l"\n0.1\n0.3\n"a1"\n0.3\n0.4\n"m"\n')
    assert moue("phonemes", "--timing", short)[1].splitlines()[0] == "l\t0.0000\t0.1000"
    cut = tmp_path / "cut.TextGrid"
    cut.write_text("\n".join(short.read_text().splitlines()[:15]) + "\n")
    assert moue("phonemes", "--timing", cut) == (1, "", f"{cut}: IN002 tier 'phones' stops at 0.1 s but runs to "
                                                "0.4 s: the file is truncated\n")


def test_u4_every_problem_is_one_line():
    from moue.errors import Problem
    p = Problem("x.yaml", 2, 3, "KB001", "YAML syntax error: bad\n  in \"<unicode string>\", position 10\n")
    assert p.render() == 'x.yaml:2:3: KB001 YAML syntax error: bad / in "<unicode string>", position 10'


def test_u4_a_label_with_a_newline_is_reported_on_one_line(tmp_path):
    tg = tmp_path / "n.TextGrid"
    tg.write_text('File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n0.4\n<exists>\n1\n"IntervalTier"\n'
                  '"phones"\n0\n0.4\n2\n0\n0.2\n"l\nx"\n0.2\n0.4\n"a1"\n')
    code, _, err = moue("phonemes", "--timing", tg)
    assert code == 1 and err.count("\n") == 1


# -- big but allowed inputs: refused early, the limit named (issue 23, "slow but finished") ------------------
def test_a_timing_file_of_more_phones_than_an_utterance_holds_is_refused_before_parsing(tmp_path):
    """The campaign's 100 MB TSV took 57 s and 8 GB; its lines are counted before any interval is parsed."""
    big = tmp_path / "big.tsv"
    with open(big, "w") as fh:
        for k in range(0, 1_600_000, 1000):
            fh.write("".join(f"a\t{(k + i) / 100:.2f}\t{(k + i + 1) / 100:.2f}\n" for i in range(1000)))
    code, _, err = moue("animate", "--timing", big, "-o", tmp_path / "x.fap")
    assert (code, err) == (1, f"{big}: IN001 1,600,000 lines of phones: more than the 1,500,000 moue animates in "
                              "one utterance (MOUE_MAX_PHONES)\n")
    assert not (tmp_path / "x.fap").exists()


def test_a_kb_yaml_file_above_its_limit_is_refused(kb_copy):
    (kb_copy / "expressions" / "library.yaml").open("a").write("# " + "x" * 10_000_100 + "\n")
    code, out, _ = moue("validate", kb_copy)
    assert code == 1 and out.splitlines() == [f"{kb_copy}/expressions/library.yaml: KB003 larger than 10 MB, the "
                                              "KB file limit (MOUE_MAX_YAML_MB)"]


def test_a_text_longer_than_an_utterance_is_refused_before_synthesis(tmp_path):
    """The campaign's 7 MB APML took 99 s and wrote a 2.2 GB .fap; a text is measured before it is spoken."""
    text = tmp_path / "long.txt"
    text.write_text("la mamma mostra il quadro. " * 80_000)
    code, _, err = moue("animate", text, "-o", tmp_path / "x.fap")
    assert (code, err) == (1, f"{text}: IN001 2,160,000 characters of text: more than the 2,000,000 moue animates "
                              "in one utterance (MOUE_MAX_TEXT_CHARS)\n")


def test_built_in_speech_longer_than_the_longest_utterance_is_refused(tmp_path):
    import os
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "--text", "la mamma mostra il quadro", "-o",
                        str(tmp_path / "x.fap")], capture_output=True, text=True, timeout=120,
                       env={**os.environ, "MOUE_MAX_DURATION": "1"})
    assert (p.returncode, p.stderr) == (1, "<text>: IN004 the speech lasts 2 s, beyond the longest utterance moue "
                                           "animates (1 s; MOUE_MAX_DURATION)\n")


def test_a_gif_preview_of_20000_frames_is_refused_with_the_way_out(tmp_path):
    """The campaign's 20,000-frame GIF ran past 300 s: the frame count is checked before drawing."""
    tsv = tmp_path / "long.tsv"
    tsv.write_text("a\t0\t800\n")
    assert moue("animate", "--timing", tsv, "-o", tmp_path / "long.fap", "-q")[0] == 0
    code, _, err = moue("preview", tmp_path / "long.fap", "-o", tmp_path / "p.gif")
    assert (code, err) == (2, f"{tmp_path / 'long.fap'}: IN010 a GIF of 20,001 frames is more than the 3,000 of a "
                              "preview (MOUE_MAX_GIF_FRAMES): give --every 7 or more, or `moue render` for a video\n")
    assert moue("preview", tmp_path / "long.fap", "-o", tmp_path / "p.gif", "--every", "400", "-q")[0] == 0
