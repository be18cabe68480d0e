"""Fuzz: whatever the bytes, the readers answer with located problems, never a traceback."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as hs

from moue.apml.parse import parse_apml
from moue.errors import MoueError
from moue.kb.yamlload import load_text
from moue.speech.timing import read_tsv

PIECES = ["<apml>", "</apml>", "<theme affect=\"joy\">", "</theme>", "<rheme delay=\"40%\">", "</rheme>",
          "<emphasis>", "</emphasis>", "<pause sec=\"0.5\"/>", "<boundary/>", "ciao ", "la mamma ", "&amp;",
          "<!ENTITY x \"y\">", "<!DOCTYPE apml>", "<?xml version=\"1.0\"?>", "<", ">", "\"", "&x;", "\n"]


def _located(exc: MoueError) -> None:
    assert exc.problems
    for p in exc.problems:
        assert p.line >= 1 and p.col >= 1 and p.code[:2] in ("IN", "KB")


@given(hs.lists(hs.sampled_from(PIECES), max_size=30))
def test_fuzz_apml_never_tracebacks(tmp_path_factory, pieces):
    path = tmp_path_factory.mktemp("fz") / "d.apml"
    path.write_text("".join(pieces), encoding="utf-8")
    try:
        parse_apml(path)
    except MoueError as exc:
        _located(exc)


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
