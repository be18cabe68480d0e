"""Fuzz: whatever the bytes, the readers answer with located problems, never a traceback."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as hs

from moue.apml.parse import parse_apml
from moue.errors import NOWHERE, MoueError
from moue.kb.load.yamlload import load_text
from moue.speech.timing import read_tsv

PIECES = ["<apml>", "</apml>", "<theme affect=\"joy\">", "</theme>", "<rheme delay=\"40%\">", "</rheme>",
          "<emphasis>", "</emphasis>", "<pause sec=\"0.5\"/>", "<boundary/>", "ciao ", "la mamma ", "&amp;",
          "<!ENTITY x \"y\">", "<!DOCTYPE apml>", "<?xml version=\"1.0\"?>", "<", ">", "\"", "&x;", "\n"]


def _located(exc: MoueError) -> None:
    """Every problem names its line and column, or (a fault of the file as a whole: empty, no phonemes,
    too large) none: never a made-up 1:1."""
    assert exc.problems
    for p in exc.problems:
        assert p.code[:2] in ("IN", "KB")
        assert (p.line >= 1 and p.col >= 1) or (p.line == NOWHERE and p.code in ("IN001", "IN004", "IN006")), p


@given(hs.lists(hs.sampled_from(PIECES), max_size=30))
def test_fuzz_apml_never_tracebacks(tmp_path_factory, pieces):
    path = tmp_path_factory.mktemp("fz") / "d.apml"
    path.write_text("".join(pieces), encoding="utf-8")
    try:
        parse_apml(path)
    except MoueError as exc:
        _located(exc)


NUMBERS = ["0", "0.1", "1e9", "1e308", "-1e308", "inf", "-inf", "nan", "NaN", "1e-320", "99999999999999999999",
           "0x10", "1_0", "", "\t", "\n", "a", "#", " "]


@given(hs.lists(hs.sampled_from(NUMBERS), max_size=40))
def test_fuzz_tsv_numbers_never_traceback(kb, tmp_path_factory, pieces):
    """Non-finite, huge and odd numbers in every field: refused at their line, never a crash or a hang."""
    path = tmp_path_factory.mktemp("fz") / "t.tsv"
    path.write_text("\t".join(pieces), encoding="utf-8")
    try:
        utt = read_tsv(path, kb.language("it"))
        assert all(p.end > p.start for p in utt.phones) and utt.duration <= 24 * 3600
    except MoueError as exc:
        _located(exc)


@given(hs.lists(hs.sampled_from(NUMBERS + ["m", "a1", "_", "; c", "50 120"]), max_size=30))
def test_fuzz_pho_and_lab_numbers_never_traceback(kb, tmp_path_factory, pieces):
    from moue.speech.readers import read_lab, read_pho
    d = tmp_path_factory.mktemp("fz")
    for name, reader in (("t.pho", read_pho), ("t.lab", read_lab), ("x.lab", read_lab)):
        body = " ".join(pieces).replace("\t", "\n")
        (d / name).write_text(("#\n" if name == "x.lab" else "") + body, encoding="utf-8")
        try:
            utt = reader(d / name, kb.language("it"))
            assert utt.duration <= 24 * 3600
        except MoueError as exc:
            _located(exc)


@given(hs.integers(1, 12), hs.integers(1, 12))
def test_fuzz_yaml_aliases_are_bounded(width, depth):
    """Alias trees of any shape load within the bounds or fail with a located KB001, in bounded time."""
    lines = ["a0: &a0 [" + ",".join(["x"] * width) + "]"]
    for d in range(1, depth):
        lines.append(f"a{d}: &a{d} [" + ",".join([f"*a{d - 1}"] * width) + "]")
    try:
        load_text("\n".join(lines) + "\n", "bomb.yaml")
        assert width ** depth <= 2_000_000 * 2
    except MoueError as exc:
        _located(exc)
        assert exc.problems[0].code == "KB001"


@given(hs.text(alphabet="ab1#\t.0-9e\n ", max_size=200))
def test_fuzz_tsv_never_tracebacks(kb, tmp_path_factory, text):
    path = tmp_path_factory.mktemp("fz") / "t.tsv"
    path.write_text(text, encoding="utf-8")
    try:
        utt = read_tsv(path, kb.language("it"))
        assert all(p.end > p.start for p in utt.phones)
    except MoueError as exc:
        _located(exc)


@given(hs.text(alphabet="ab: -[]{}\n\"'#&*!|>%@`,?", max_size=120))
def test_fuzz_yaml_never_tracebacks(text):
    try:
        load_text(text, "f.yaml")
    except MoueError as exc:
        _located(exc)


@pytest.mark.parametrize("text", ["a: &x 1\nb: *x\n", "? [a]\n: 1\n", "!!python/object:os.system x\n",
                                  "<<: {a: 1}\n", "a: !!binary aGk=\n"])
def test_yaml_oddities_are_handled(text):
    try:
        load_text(text, "o.yaml")
    except MoueError as exc:
        _located(exc)


def test_unsupported_tags_are_located():
    with pytest.raises(MoueError) as exc:
        load_text("a: 1\nb: !!python/object:os.system x\n<<: {c: 1}\n", "t.yaml")
    assert [p.render() for p in exc.value.problems] == [
        "t.yaml:2:4: KB001 unsupported YAML tag 'tag:yaml.org,2002:python/object:os.system' (plain data only)",
        "t.yaml:3:1: KB001 merge keys ('<<') are not supported",
    ]
