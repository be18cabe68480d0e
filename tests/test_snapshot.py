"""The runtime KB snapshot (moue/kb/load/snapshot.py): same values as a full validation, never stale, never
hiding an error, and no pydantic in a `moue animate` that finds it."""

from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import EXAMPLES
from moue.kb.load import snapshot
from moue.kb.load import load_kb


@pytest.fixture
def cache(tmp_path, monkeypatch):
    d = tmp_path / "cache"
    monkeypatch.setenv("MOUE_CACHE_DIR", str(d))
    return d


def same(model, record, where="") -> None:
    """A pydantic model and its Record hold the same values, field by field, all the way down."""
    from pydantic import BaseModel
    if isinstance(model, BaseModel):
        assert isinstance(record, snapshot.Record) and record._name == type(model).__name__, where
        for f in type(model).model_fields:
            same(getattr(model, f), getattr(record, f), f"{where}.{f}")
    elif isinstance(model, dict):
        assert isinstance(record, dict) and list(model) == list(record), where
        for k in model:
            same(model[k], record[k], f"{where}[{k!r}]")
    elif isinstance(model, (list, tuple)):
        assert type(record) is type(model) and len(record) == len(model), where
        for i, (a, b) in enumerate(zip(model, record)):
            same(a, b, f"{where}[{i}]")
    else:
        assert type(record) is type(model) and record == model, where


def test_snapshot_holds_the_validated_values(kb_copy, cache):
    first = snapshot.runtime_kb(kb_copy, "it")                     # validates, writes the snapshot
    assert list((cache / "kb").iterdir())
    again = snapshot.runtime_kb(kb_copy, "it")                     # rebuilt from it
    assert isinstance(again.pipeline, snapshot.Record)
    full = load_kb(kb_copy, lints=False, only="it", lexicons=False)
    for rel in full.models:
        same(full.models.validated[rel], again.models[rel], rel)      # the pydantic model and the Record
        assert full.models[rel] == again.models[rel], rel               # one runtime form, however loaded
    assert first.languages.keys() == again.languages.keys()
    lk = again.language("it")
    assert lk.viseme_paths == full.language("it").viseme_paths and set(lk.visemes) == set(full.language("it").visemes)
    assert again.origin("rules/pipeline.yaml", ("passes", 0)) == full.origin("rules/pipeline.yaml", ("passes", 0))
    with pytest.raises(AttributeError, match="read only"):
        again.pipeline.passes = []


def test_every_caller_reads_one_runtime_form(kb_copy, cache):
    """Issue 32 item 2: validation, the API, the snapshot and the style files give Records, never pydantic
    models, so an attribute that works in one works in all (a property on a model used to pass the tests,
    which read models, and fail in `moue animate`, which read Records)."""
    import moue
    from moue.face.behaviour import resolve_style
    validated = load_kb(kb_copy)
    api = moue.load_kb(kb_copy, "it")
    snap = snapshot.runtime_kb(kb_copy, "it")
    for kb in (validated, api, snap):
        lk = kb.language("it")
        for model in (kb.pipeline, kb.library, kb.emotions, lk.manifest, lk.speech, lk.visemes["joy"],
                      lk.speech.rules[0], kb.library.expressions["joy"]):
            assert type(model) is snapshot.Record, model
    assert validated.library == api.library == snap.library
    style = kb_copy / "expressions" / "styles" / "default.yaml"
    _, model, _ = resolve_style(validated, str(style))
    assert type(model) is snapshot.Record
    with pytest.raises(AttributeError, match="read only"):
        validated.library.expressions = {}
    changed = validated.pipeline.replace(comment="x")
    assert changed.comment == "x" and validated.pipeline.comment != "x"


def test_a_changed_file_is_validated_again_and_its_error_reported(kb_copy, cache, run, tmp_path):
    snapshot.runtime_kb(kb_copy, "it")
    qual = kb_copy / "rules/qualifiers.yaml"
    qual.write_text(qual.read_text(encoding="utf-8").replace("default_tension:", "default_tensio:", 1),
                    encoding="utf-8")
    snapshot._CACHE.clear()
    out = tmp_path / "x.fap"
    r = run("animate", EXAMPLES / "anger.apml", "-o", out, "--kb", kb_copy)
    assert r.code == 1 and not out.exists()
    assert "rules/qualifiers.yaml" in r.err and "KB010" in r.err


def test_a_changed_value_is_used(kb_copy, cache):
    before = snapshot.runtime_kb(kb_copy, "it").qualifiers.default_tension
    qual = kb_copy / "rules/qualifiers.yaml"
    text = qual.read_text(encoding="utf-8")
    line = next(l for l in text.splitlines() if l.startswith("default_tension:"))
    qual.write_text(text.replace(line, "default_tension: strong", 1), encoding="utf-8")
    after = snapshot.runtime_kb(kb_copy, "it")
    assert before != "strong" and after.qualifiers.default_tension == "strong"


def test_a_new_language_folder_is_seen(kb_copy, cache, run):
    assert set(snapshot.runtime_kb(kb_copy, None).languages) == {"it", "en", "cs", "es", "de", "ja"}
    assert run("kb", "new", "xx", "--from", "it", "-o", kb_copy).code == 0
    assert set(snapshot.runtime_kb(kb_copy, None).languages) == {"it", "en", "cs", "es", "de", "ja", "xx"}


def test_a_damaged_snapshot_is_ignored(kb_copy, cache):
    snapshot.runtime_kb(kb_copy, "it")
    (slot,) = list((cache / "kb").iterdir())
    slot.write_bytes(b"\x00not marshal")
    assert snapshot.runtime_kb(kb_copy, "it").language("it").id == "it"
    slot.write_bytes(__import__("marshal").dumps({"manifests": ["rules/it/language.yaml"], "files": [("x", 1)]}))
    assert snapshot.runtime_kb(kb_copy, "it").language("it").id == "it"


def test_no_cache_folder_no_snapshot(kb_copy, monkeypatch, tmp_path):
    monkeypatch.setenv("MOUE_CACHE_DIR", "")
    kb = snapshot.runtime_kb(kb_copy, "it")
    assert isinstance(kb.models, snapshot.Compiled) and isinstance(kb.pipeline, snapshot.Record)   # validated
    assert isinstance(snapshot.runtime_kb(kb_copy, "it").models, snapshot.Compiled)   # and again: nothing kept


def test_animate_from_a_snapshot_imports_no_pydantic_and_writes_the_same_bytes(kb_copy, cache, tmp_path):
    outs = []
    for k in range(2):
        out = tmp_path / f"o{k}.fap"
        code = ("import sys; from moue.cli import main; "
                f"rc = main(['animate', {str(EXAMPLES / 'anger.apml')!r}, '-o', {str(out)!r}, '--kb', {str(kb_copy)!r}]); "
                "print(rc, 'pydantic' in sys.modules, 'yaml' in sys.modules)")
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                           env={**__import__("os").environ, "MOUE_CACHE_DIR": str(cache)})
        outs.append((p.stdout.split(), out.read_bytes().split(b"\n", 2)[2]))
    assert outs[0][0] == ["0", "True", "True"]          # first run: validated (and snapshot written)
    assert outs[1][0] == ["0", "False", "False"]        # second run: from the snapshot
    assert outs[0][1] == outs[1][1]


def test_a_compiled_table_is_read_back_and_follows_every_edit(kb_copy, cache):
    """The compiled lip table (numpy arrays) is kept in the cache folder under the KB's fingerprint: a
    later process reads it, not the viseme table; an edit of any KB file compiles it again."""
    import numpy as np
    from moue.lips import compiled as C
    kb = snapshot.runtime_kb(kb_copy, "it")
    fresh = C.CompiledLanguage(kb, "it").table("neutral")
    assert kb.fingerprint and len(list((cache / "lips").iterdir())) == 1
    kb2 = snapshot.runtime_kb(kb_copy, "it")                   # as a later run: from the snapshot
    assert kb2.fingerprint == kb.fingerprint and type(kb2.models) is not snapshot.Compiled
    read = C.CompiledLanguage(kb2, "it").table("neutral")
    assert "visemes/it/neutral.yaml" not in kb2.models._made           # the table itself was not read
    assert np.array_equal(read.vowel, fresh.vowel, equal_nan=True)
    assert np.array_equal(read.consonant, fresh.consonant, equal_nan=True)
    assert read.vowel_keys == fresh.vowel_keys and read.consonant_keys == fresh.consonant_keys
    assert read.vowel.flags.writeable and read.path == fresh.path == "visemes/it/neutral.yaml"
    (entry,) = list((cache / "lips").iterdir())
    entry.write_bytes(entry.read_bytes()[:-9] + b"damaged!!")          # a damaged entry: compiled again
    again = C.CompiledLanguage(kb2, "it").table("neutral")
    assert np.array_equal(again.vowel, fresh.vowel, equal_nan=True) and again.vowel_keys == fresh.vowel_keys
    table = kb_copy / "visemes/it/neutral.yaml"
    text = table.read_text(encoding="utf-8")
    assert text.count("ULH: {apex: ") > 10
    table.write_text(text.replace("ULH: {apex: ", "ULH: {apex: 1", 1), encoding="utf-8")
    kb3 = snapshot.runtime_kb(kb_copy, "it")
    assert kb3.fingerprint != kb.fingerprint
    edited = C.CompiledLanguage(kb3, "it").table("neutral")
    assert not np.array_equal(edited.vowel, fresh.vowel, equal_nan=True)
    assert len(list((cache / "lips").iterdir())) == 2


def test_the_snapshot_folder_stays_small(kb_copy, cache, monkeypatch):
    monkeypatch.setattr(snapshot, "KEEP", 2)
    for only in ("it", "en", None):
        snapshot.runtime_kb(kb_copy, only)
    assert len(list((cache / "kb").iterdir())) == 2


def test_edited_models_do_not_get_an_old_snapshot(kb_copy, cache, monkeypatch):
    """A development install keeps its version number: the models' source is part of the key."""
    snapshot.runtime_kb(kb_copy, "it")
    monkeypatch.setattr(snapshot, "_CODE_HASH", ["edited"])
    assert isinstance(snapshot.runtime_kb(kb_copy, "it").models, snapshot.Compiled)       # validated again
    assert not isinstance(snapshot.runtime_kb(kb_copy, "it").models, snapshot.Compiled)   # from the snapshot


@pytest.mark.parametrize("n_owners", [1, 2])
def test_memo_checks_the_owners_are_the_same_objects(n_owners):
    """memo keys by ids; Python reuses the id of a freed object, so a slot whose owners are other
    objects (with those ids) is a miss, made again."""
    from moue.memo import memo
    owners = tuple(object() for _ in range(n_owners))
    store: dict = {}
    assert memo(store, owners, "k", lambda: 1) == 1
    assert memo(store, owners, "k", lambda: 2) == 1                      # a hit
    (slot, (kept, value)), = store.items()
    store[slot] = (tuple(object() for _ in kept), value)                  # the ids now name other objects
    assert memo(store, owners, "k", lambda: 3) == 3
    assert memo(store, owners, "other key", lambda: 4) == 4


def test_load_kb_after_an_edit_returns_the_new_kb(kb_copy, cache):
    """Issue 32 item 4: the process's KB is keyed by its files, not its path: moue.load_kb after an edit
    (or an added style) gives the edited KB, and an unchanged KB is the same object."""
    import moue
    first = moue.load_kb(kb_copy, lang="it")
    assert moue.load_kb(kb_copy, lang="it") is first
    manifest = kb_copy / "rules/it/language.yaml"
    text = manifest.read_text()
    assert "  normal: 14.1\n" in text
    manifest.write_text(text.replace("  normal: 14.1\n", "  normal: 13.0\n"))
    edited = moue.load_kb(kb_copy, lang="it")
    assert edited is not first and edited.language("it").manifest.speech_rate.normal == 13.0
    styles = kb_copy / "expressions/styles"
    (styles / "calm.yaml").write_bytes((styles / "default.yaml").read_bytes())
    added = moue.load_kb(kb_copy, lang="it")
    assert added is not edited and "expressions/styles/calm.yaml" in added.docs


def test_the_cache_is_bounded_and_can_be_cleared(tmp_path, monkeypatch):
    """Issue 32 item 9: MOUE_CACHE_MB bounds the caches (the least recently used entries go first, what a
    run reads is marked used), `moue cache` says where and how big, `moue cache clear` empties moue's
    folders and nothing else."""
    import os
    import time
    from moue import cachedir
    root = tmp_path / "cache"
    env = {**os.environ, "MOUE_CACHE_DIR": str(root), "MOUE_CACHE_MB": "1000"}
    env.pop("MOUE_KB", None)
    p = subprocess.run([sys.executable, "-m", "moue", "animate", "--text", "ciao", "-o", str(tmp_path / "a.fap"),
                        "-q"], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    found = cachedir.entries(root)
    total = sum(e[1] for e in found)
    assert len(found) > 10 and {e[2].parent.name for e in found} == {"yaml", "kb", "lips"}
    (root / "mine.txt").write_text("not moue's")
    _, size, old = sorted(found, key=lambda e: e[1])[-1]           # the largest entry, made the oldest
    os.utime(old, (time.time() - 3600, time.time() - 3600))
    assert cachedir.prune(root, limit=total - 1, force=True) == (1, size) and not old.exists()
    p = subprocess.run([sys.executable, "-m", "moue", "cache"], env=env, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and p.stdout.startswith(f"{root}\n  {len(found) - 1} entries, ")
    assert "of at most 1000 MB (MOUE_CACHE_MB" in p.stdout
    assert "; lips/: compiled viseme tables, " in p.stdout and p.stdout.rstrip().endswith(" MB")
    p = subprocess.run([sys.executable, "-m", "moue", "cache", "clear"], env=env, capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0 and p.stderr.startswith(f"moue cache: {root}: removed {len(found) - 1} entries (")
    assert cachedir.entries(root) == [] and (root / "mine.txt").read_text() == "not moue's"


def test_validate_of_an_unchanged_kb_prints_its_remembered_verdict(kb_copy, cache, run, monkeypatch):
    """A warm `moue validate` (issue 32: 3 s) reads the verdict of the same files and code; any edit, or
    a file added, is validated again, and an invalid KB is never remembered."""
    from moue import commands
    first = run("validate", kb_copy)
    assert first.code == 0 and "W104" in first.out
    calls = []
    real = commands._validate
    monkeypatch.setattr(commands, "_validate", lambda d: calls.append(d) or real(d))
    again = run("validate", kb_copy)
    assert (again.code, again.out, again.err) == (first.code, first.out, first.err) and calls == []
    classes = kb_copy / "rules" / "it" / "language.yaml"
    text = classes.read_text(encoding="utf-8")
    classes.write_text(text.replace("classes:\n", "classes:\n  UNUSED_CLASS: [a]\n", 1), encoding="utf-8")
    edited = run("validate", kb_copy)
    assert len(calls) == 1 and "W101 class 'UNUSED_CLASS' is never used" in edited.out
    (kb_copy / "rules" / "it" / "tests" / "extra.tsv").write_text("ciao\tnot a phone\n", encoding="utf-8")
    for _ in range(2):
        broken = run("validate", kb_copy)
        assert broken.code == 1 and "extra.tsv" in broken.out
    assert len(calls) == 3                              # the invalid KB was validated both times


def test_computed_tables_are_built_as_their_validation_would_give_them(kb):
    """The 41 computed viseme tables skip pydantic (snapshot.table_record): each Record equals the
    runtime form of the same data validated by the VisemeTable model, field for field."""
    from moue.kb.load.schema_errors import validate_doc
    from moue.kb.model.lips import VisemeTable
    computed = [rel for rel, doc in kb.docs.items() if doc.derived]
    assert len(computed) == 41
    for rel in computed:
        model, errs = validate_doc(kb.docs[rel], VisemeTable)
        assert errs == [] and kb.models[rel] == snapshot.runtime_model(model), rel
        same(model, kb.models[rel], rel)


def test_the_collector_is_paused_during_a_load_and_back_after_it_even_when_it_fails(kb_copy, cache, monkeypatch):
    """moue.gcpause: no automatic collection while a KB is built, and the collector is on again after
    the load, whether it succeeded or raised its problems."""
    import gc

    from moue.kb.load import full
    from moue.errors import MoueError
    seen = []
    real = full._stage_parse

    def watched(*a, **k):
        seen.append(gc.isenabled())
        return real(*a, **k)
    monkeypatch.setattr(full, "_stage_parse", watched)
    assert gc.isenabled()
    load_kb(kb_copy, only="it")
    assert seen == [False] and gc.isenabled()
    qual = kb_copy / "rules/qualifiers.yaml"
    qual.write_text(qual.read_text(encoding="utf-8").replace("default_tension:", "default_tensio:", 1),
                    encoding="utf-8")
    with pytest.raises(MoueError):
        load_kb(kb_copy, only="it")
    assert seen == [False, False] and gc.isenabled()
