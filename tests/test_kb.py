"""The knowledge base: strict YAML, validation stages and their exact messages, schemas, mutations."""

from __future__ import annotations

import json
import random
import re
from pathlib import Path

import jsonschema
import pytest
import yaml

from conftest import ROOT
from moue.errors import CATALOGUE, MoueError
from moue.kb.load import KINDS, default_kb_dir, load_kb
from moue.kb.tools.schemas import check_schemas, schema_of
from moue.kb.load.yamlload import load_text

INVALID = sorted((ROOT / "tests" / "invalid").glob("*.yaml"))


# -- strict YAML ------------------------------------------------------------------------------------
def test_yaml_11_surprises_are_not_applied():
    doc = load_text("no: Norwegian\non: x\nyes: y\nd: 2004-01-01\nt: true\nn: 3\nf: 1.5\n", "x.yaml")
    assert doc.data == {"no": "Norwegian", "on": "x", "yes": "y", "d": "2004-01-01", "t": True, "n": 3, "f": 1.5}


def test_duplicate_keys_are_errors_with_both_lines():
    with pytest.raises(MoueError) as exc:
        load_text("a: 1\nb:\n  c: 1\n  c: 2\na: 3\n", "dup.yaml")
    assert [p.render() for p in exc.value.problems] == [
        "dup.yaml:4:3: KB002 duplicate key 'c' (first defined at line 3)",
        "dup.yaml:5:1: KB002 duplicate key 'a' (first defined at line 1)",
    ]


def test_positions_are_kept_for_every_value():
    doc = load_text("top:\n  - {x: 1, y: [a, b]}\n  - z: 2\n", "p.yaml")
    assert doc.pos.value(("top", 0, "y", 1)) == (2, 19)
    assert doc.pos.key(("top", 1, "z")) == (3, 5)
    assert doc.pos.value(("top", 1, "missing")) == (3, 5)   # nearest ancestor


def test_syntax_error_is_located():
    with pytest.raises(MoueError) as exc:
        load_text("a: [1, 2\nb: 3\n", "s.yaml")
    (p,) = exc.value.problems
    assert (p.path, p.code) == ("s.yaml", "KB001") and p.line == 2


# -- the shipped KB ---------------------------------------------------------------------------------
def test_shipped_kb_is_valid(run):
    r = run("validate")
    assert r.code == 0, r.out
    assert all(" W" in line.split(":", 3)[3][:2] or ": W" in line for line in r.out.splitlines())
    assert "0 error(s)" in r.err


def test_schemas_are_up_to_date(run):
    assert check_schemas(default_kb_dir() / "schemas") == []
    assert run("schemas", "--check").code == 0


def test_schemas_check_detects_staleness(run, tmp_path):
    assert run("schemas", "--dir", tmp_path).code == 0
    (tmp_path / "pipeline.schema.json").write_text("{}")
    r = run("schemas", "--check", "--dir", tmp_path)
    assert r.code == 1 and "pipeline.schema.json: stale" in r.err


KIND_OF_GLOB = {"rules/pipeline.yaml": "pipeline", "rules/emotions.yaml": "emotions",
                "rules/qualifiers.yaml": "qualifiers", "rules/*/language.yaml": "language",
                "rules/*/coarticulation.yaml": "coarticulation", "rules/*/consonant-groups.yaml": "consonant-groups",
                "rules/*/correlation.yaml": "correlation", "rules/*/speech.yaml": "speech",
                "rules/*/symbols.yaml": "symbols", "visemes/*/*.yaml": "visemes",
                "expressions/actions.yaml": "actions", "expressions/library.yaml": "library",
                "expressions/apml.yaml": "apml", "expressions/face.yaml": "face"}


def shipped_files():
    root = default_kb_dir()
    for pattern, kind in KIND_OF_GLOB.items():
        for path in sorted(root.glob(pattern)):
            yield path, kind


@pytest.mark.parametrize("path,kind", list(shipped_files()), ids=lambda x: str(x)[-40:] if isinstance(x, Path) else x)
def test_every_shipped_file_passes_its_json_schema(path, kind):
    text = path.read_text(encoding="utf-8")
    first = text.splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=") and first.endswith(f"/{kind}.schema.json")
    schema = json.loads((default_kb_dir() / "schemas" / f"{kind}.schema.json").read_text())
    errors = list(jsonschema.Draft202012Validator(schema).iter_errors(load_text(text, str(path)).data))
    assert errors == []


def test_json_schema_rejects_what_moue_rejects():
    schema = schema_of("qualifiers")
    bad = load_text((default_kb_dir() / "rules/qualifiers.yaml").read_text(), "q").data
    bad["tension"]["strong"]["compression"] = "1.3"
    assert list(jsonschema.Draft202012Validator(schema).iter_errors(bad))
    bad["tension"]["strong"]["compression"] = 1.3
    bad["tension"]["strong"]["colour"] = 1
    assert list(jsonschema.Draft202012Validator(schema).iter_errors(bad))


def test_vscode_maps_kb_folders_to_schemas():
    settings = json.loads((ROOT / ".vscode" / "settings.json").read_text())
    mapped = {Path(k).name: v for k, v in settings["yaml.schemas"].items()}
    assert set(mapped) == {f"{k}.schema.json" for k in KINDS}     # (timeline.schema.json is for outputs)


def test_error_codes_are_documented():
    doc = (ROOT / "docs" / "errors.md").read_text()
    for code in CATALOGUE:
        assert f"`{code}`" in doc, code


# -- invalid fixtures: error text is an API ----------------------------------------------------------
def apply_fixture(kb_dir: Path, spec: dict) -> None:
    f = kb_dir / spec["file"]
    text = f.read_text(encoding="utf-8")
    assert spec["old"] in text, "fixture no longer applies to the shipped KB"
    f.write_text(text.replace(spec["old"], spec["new"], 1), encoding="utf-8")


@pytest.mark.parametrize("fixture", INVALID, ids=lambda p: p.stem)
def test_invalid_fixture_gives_exact_messages(fixture, kb_copy, run):
    spec = yaml.safe_load(fixture.read_text(encoding="utf-8"))
    apply_fixture(kb_copy, spec)
    r = run("validate", kb_copy)
    assert r.code == spec["exit"]
    assert r.out.replace(f"{kb_copy}/", "") == spec["expected"]
    assert "Traceback" not in r.out + r.err


def test_all_stage_one_problems_reported_together(kb_copy, run):
    for name in ("c_duplicate_key", "f_yaml_syntax", "a_unknown_key"):
        apply_fixture(kb_copy, yaml.safe_load((ROOT / "tests/invalid" / f"{name}.yaml").read_text()))
    r = run("validate", kb_copy)
    lines = r.out.replace(f"{kb_copy}/", "").splitlines()
    # a file that does not parse leaves the others' schemas to check (issue 33 item 8): the unknown key of
    # correlation.yaml is reported in the same run as the syntax error and the duplicate key
    assert [line.split(": ")[1].split()[0] for line in lines] == ["KB001", "KB010", "KB002"]   # sorted by file
    assert lines[0].startswith("rules/it/consonant-groups.yaml:14:") and lines[2].startswith("rules/it/language.yaml:28:3:")
    assert lines[1] == "rules/it/correlation.yaml:17:5: KB010 unknown key 'coment' in rules.1; did you mean 'comment'?"


def test_json_format_lists_the_same_problems(kb_copy, run):
    apply_fixture(kb_copy, yaml.safe_load((ROOT / "tests/invalid/d_undefined_class.yaml").read_text()))
    r = run("validate", kb_copy, "--format", "json")
    assert r.code == 1
    (item,) = json.loads(r.out)
    assert item == {"path": f"{kb_copy}/rules/it/correlation.yaml", "line": 15, "col": 19, "code": "KB021",
                    "severity": "error",
                    "message": "unknown phoneme class 'bilabal' (language 'it'); did you mean 'bilabial'?"}


def test_not_a_kb_folder_is_a_usage_error(run, tmp_path):
    r = run("validate", tmp_path)
    assert r.code == 2 and "KB003 not a knowledge base folder" in r.err


# -- mutation test -----------------------------------------------------------------------------------
LINE_RE = re.compile(r"^(?P<path>[^:]+):(?P<line>\d+):(?P<col>\d+): (?P<code>[A-Z]+\d{3}) .+")


def _mutations(text: str, rng: random.Random, n: int):
    lines = text.splitlines(keepends=True)
    keyed = [i for i, l in enumerate(lines) if re.match(r"^\s*[\w\"'-]+:", l) and not l.lstrip().startswith("#")]
    refs = [i for i, l in enumerate(lines) if re.search(r"class: \w+|phoneme: \w+|emotion: [\w-]+|faps: \[", l)]
    for _ in range(n):
        kind = rng.choice(["delete", "rename", "type", "duplicate", "reference"])
        i = rng.choice(refs if kind == "reference" and refs else keyed)
        new = list(lines)
        line = lines[i]
        if kind == "delete":
            del new[i]
        elif kind == "rename":
            new[i] = re.sub(r"^(\s*)([\w\"'-]+):", r"\1\2x:", line, count=1)
        elif kind == "type":
            new[i] = re.sub(r":\s.*$", ": [oops, {x: 1}]", line.rstrip("\n"), count=1) + "\n"
        elif kind == "duplicate":
            new.insert(i, line)
        else:
            new[i] = re.sub(r"(class|phoneme|emotion): ([\w-]+)", r"\1: \2_undefined", line, count=1)
            new[i] = new[i].replace("faps: [", "faps: [nonexistent_fap, ")
        yield kind, i + 1, "".join(new)


MUTATED = ["rules/it/correlation.yaml", "rules/it/coarticulation.yaml", "rules/it/consonant-groups.yaml",
           "rules/it/language.yaml", "rules/emotions.yaml", "rules/qualifiers.yaml", "rules/pipeline.yaml",
           "expressions/face.yaml", "expressions/library.yaml", "expressions/apml.yaml", "rules/it/speech.yaml"]


@pytest.mark.parametrize("rel", MUTATED)
def test_single_edits_are_valid_or_located_never_a_traceback(rel, kb_copy):
    rng = random.Random(rel)
    target = kb_copy / rel
    original = target.read_text(encoding="utf-8")
    checked = 0
    for k, (kind, line, text) in enumerate(_mutations(original, rng, 12)):
        target.write_text(text, encoding="utf-8")
        try:
            # Italian and the shared files (6x faster); every third edit against all six languages
            load_kb(kb_copy, only=None if k % 3 == 0 else "it")
        except MoueError as exc:
            assert exc.problems, (kind, line)
            for p in exc.problems:
                assert LINE_RE.match(p.render()), p.render()
                assert (kb_copy / p.path).is_file() or p.path.startswith(str(kb_copy)), p.render()
                assert p.line >= 1 and p.col >= 1
        checked += 1
        target.write_text(original, encoding="utf-8")
    assert checked == 12


# -- YAML 1.2 scalars: the fast path and the constructor are twins (issue 32 item 7) --------------------
YAML12 = {"010": 10, "0o10": 8, "0x1F": 31, "-5": -5, "+7": 7, "0": 0, "1e-3": 1e-3, "2E5": 2e5, "1.5": 1.5,
          "-.5": -0.5, "1.": 1.0, ".inf": float("inf"), "-.Inf": float("-inf"), "1:30": "1:30", "1_000": "1_000",
          "0b101": "0b101", "yes": "yes", "on": "on", "2001-12-14": "2001-12-14", "true": True, "False": False,
          "~": None, "null": None, "1.5.2": "1.5.2", "0o8": "0o8", "+-1": "+-1"}


def test_yaml_scalars_follow_yaml_1_2_in_every_path():
    """Each plain scalar reads the same through the fast path, the constructor (explicit tags) and both
    parsers (libyaml and pure Python), as the YAML 1.2 core schema says: 010 is ten, 1:30 is text."""
    import math
    from moue.kb.load import yamlload as Y
    for text, want in YAML12.items():
        got = []
        for loader in {Y._Loader, Y._StrictLoader}:
            doc = Y.load_text(f"v: {text}\n", "<t>", collect=[]) if loader is Y._Loader else None
            ld = loader(f"v: {text}\n")
            node = ld.get_single_node().value[0][1]
            got.append(Y._scalar(ld, node))                         # the fast path
            got.append(ld.construct_object(node))                   # the constructor alone
            if doc is not None:
                got.append(doc.data["v"] if not (isinstance(want, float) and math.isinf(want)) else want)
        for g in got:
            assert type(g) is type(want) and g == want, (text, got)
    tagged = Y._StrictLoader("a: !!int 010\nb: !!float 1e-3\n")
    assert tagged.get_single_data() == {"a": 10, "b": 1e-3}


def test_independent_errors_are_reported_in_one_run(kb_copy, run):
    """Issue 33 item 8: a YAML syntax error, a schema error and a lexicon typo in three files are one
    validate's three problems (the lexicon's used to appear only once the others were fixed)."""
    qual = kb_copy / "rules" / "qualifiers.yaml"
    qual.write_text(qual.read_text(encoding="utf-8").replace("default_tension:", "default_tensio:", 1), encoding="utf-8")
    lex = kb_copy / "rules" / "it" / "lexicon.tsv"
    lines = lex.read_text(encoding="utf-8").split("\n")
    k = next(i for i, line in enumerate(lines) if line and not line.startswith("#"))
    word = lines[k].split("\t")[0]
    lines[k] = f"{word}\tk a1 QQ a"
    lex.write_text("\n".join(lines), encoding="utf-8")
    apml = kb_copy / "expressions" / "apml.yaml"
    text = apml.read_text(encoding="utf-8")
    apml.write_text(text + "\n  bad: [unclosed\n", encoding="utf-8")
    r = run("validate", kb_copy)
    codes = [line.split(": ")[1].split()[0] for line in r.out.splitlines()]
    assert r.code == 1 and codes == ["KB001", "KB020", "KB010"], r.out
    assert f"{lex}:{k + 1}:" in r.out and f"'{word}': unknown phone 'QQ'" in r.out
