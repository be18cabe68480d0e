"""Viseme tables computed when the knowledge base loads (issue 32 item 1).

The KB on disk holds what people measured or wrote: the measured Italian neutral table, the rules that
derive the emotional tables (rules/derive-emotions.yaml), the viseme maps that build another language's
neutral table from a measured one (rules/<lang>/visemes-from-it.yaml). A table the manifest names under
`files.visemes` that is not on disk is computed here: a neutral table by its language's viseme map, an
emotional one by the derivation rules from its language's neutral table (itself measured, hand-written
or mapped). A table on disk always takes the place of the derivation (`moue kb derive-emotions --write`
and `moue kb map-visemes --write` write one to edit by hand).

A derived table is a Document like a file's, with the data a parse of the written table would give
(moue.kb.tools.tablewriter.table_data: the same rounding), no positions, and a digest made of the bytes
of every file it was computed from and of the code that computes it: the validation memo and the KB
snapshot reuse it while none of those changed."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem

_CODE = ("derive.py", "mapvisemes.py", "tablewriter.py")
_DONE: dict[tuple, object] = {}          # (root, lang, emotion, digest) -> Document, for the process


def _code_hash() -> str:
    from moue.cachedir import code_digest
    here = Path(__file__).resolve().parent.parent / "tools"
    return code_digest(here / name for name in _CODE)


def _manifest_data(root: Path, lang: str) -> dict:
    """A language manifest as plain data (the parse, cached; no models: the snapshot path checks the
    sources of its derived tables without importing pydantic)."""
    from moue.kb.load.yamlload import load_file
    rel = f"rules/{lang}/language.yaml"
    if not (root / rel).is_file():
        raise MoueError(Problem(rel, NOWHERE, 0, "KB030", f"unknown language '{lang}': {rel} not found"))
    data = load_file(root / rel, rel).data
    return data if isinstance(data, dict) else {}


def _files(root: Path, lang: str) -> dict:
    files = _manifest_data(root, lang).get("files")
    return files if isinstance(files, dict) else {}


def table_rel(root: Path, lang: str, emotion: str) -> Optional[str]:
    """The KB-relative path of a language's table for ``emotion``, as its manifest names it."""
    from moue.kb.load.kbase import _rel
    visemes = _files(root, lang).get("visemes")
    name = visemes.get(emotion) if isinstance(visemes, dict) else None
    return _rel(root / "rules" / lang / name, root) if isinstance(name, str) else None


def how(root: Path, lang: str, emotion: str) -> Optional[str]:
    """How a missing table is computed: 'mapped' (a neutral table, by the viseme map), 'derived' (by
    rules/derive-emotions.yaml), or None when it cannot be."""
    if emotion == "neutral":
        return "mapped" if isinstance(_files(root, lang).get("viseme_map"), str) else None
    rules = root / "rules" / "derive-emotions.yaml"
    if not rules.is_file():
        return None
    from moue.kb.load.yamlload import load_file
    data = load_file(rules, "rules/derive-emotions.yaml").data
    emotions = data.get("emotions") if isinstance(data, dict) else None
    return "derived" if isinstance(emotions, dict) and emotion in emotions else None


def sources(root: Path, lang: str, emotion: str, seen: frozenset = frozenset()) -> list[str]:
    """The KB files a table is computed from (the table itself when it is on disk)."""
    rel = table_rel(root, lang, emotion)
    if rel is not None and (root / rel).is_file():
        return [rel]
    if (lang, emotion) in seen:
        raise MoueError(Problem(f"rules/{lang}/language.yaml", NOWHERE, 0, "KB029", f"the {emotion} viseme table of "
                                f"'{lang}' is derived from itself (a viseme map's source_language loop?)"))
    seen = seen | {(lang, emotion)}
    manifest = f"rules/{lang}/language.yaml"
    kind = how(root, lang, emotion)
    if kind == "mapped":
        from moue.kb.load.yamlload import load_file
        map_rel = f"rules/{lang}/{_files(root, lang)['viseme_map']}"
        data = load_file(root / map_rel, map_rel).data
        src = str(data.get("source_language")) if isinstance(data, dict) else ""
        return [manifest, map_rel, f"rules/{src}/language.yaml", *sources(root, src, "neutral", seen)]
    if kind == "derived":
        return [manifest, "rules/derive-emotions.yaml", *sources(root, lang, "neutral", seen)]
    return []


def derived_digest(root: Path, lang: str, emotion: str, srcs: Optional[list[str]] = None) -> str:
    """The digest of a computed table: its language, emotion, the code and the bytes of its sources
    (``srcs``: the list sources() gave, as the snapshot keeps it: then no YAML is read)."""
    from moue.cachedir import digest
    h = hashlib.sha256(f"derived\0{lang}\0{emotion}\0".encode() + _code_hash().encode())
    for rel in (srcs if srcs is not None else sources(root, lang, emotion)):
        h.update(rel.encode() + b"\0" + digest((root / rel).read_bytes()).encode())
    return h.hexdigest()


def derived_document(root: Path, lang: str, emotion: str):
    """The Document of a table the manifest names but the disk does not hold, computed from its sources;
    None when it cannot be computed (no viseme map for a neutral table, no rule for the emotion)."""
    from moue.kb.load.yamlload import Document, Positions
    from moue.kb.tools.tablewriter import table_data
    kind = how(root, lang, emotion)
    if kind is None:
        return None
    dig = derived_digest(root, lang, emotion)
    key = (str(root), lang, emotion, dig)
    if key in _DONE:
        return _DONE[key]
    rel = table_rel(root, lang, emotion)
    cached = _disk_get(dig)
    if cached is not None:                  # computed by an earlier process from the same sources
        data, said = cached
        doc = Document(rel, data, Positions(rel), "", digest=dig, derived=said)
        _DONE[key] = doc
        return doc
    if kind == "mapped":
        from moue.kb.tools.mapvisemes import mapped_sections
        _, prov, sections = mapped_sections(root, lang)
        data = table_data(prov, lang, emotion, sections)
        said = f"mapped by rules/{lang}/{_files(root, lang)['viseme_map']}"
    else:
        from moue.kb.tools.derive import derived_sections
        _, prov, sections, fallbacks = derived_sections(root, lang, [emotion], rounded=True)[emotion]
        data = table_data(prov, lang, emotion, sections, fallbacks, rounded=True)
        said = f"derived by rules/derive-emotions.yaml from {table_rel(root, lang, 'neutral')}"
    doc = Document(rel, data, Positions(rel), "", digest=dig, derived=said)
    _DONE[key] = doc
    _disk_put(dig, data, said)
    return doc


def _disk_get(dig: str):
    """(data, how) of a computed table from the cache folder (MOUE_CACHE_DIR/yaml, keyed by the digest of
    its sources and code; sealed: a damaged entry is computed again), or None."""
    from moue.cachedir import read_value
    got = read_value("yaml", f"derived-{dig}")
    return got if isinstance(got, tuple) and len(got) == 2 and isinstance(got[0], dict) else None


def _disk_put(dig: str, data: dict, said: str) -> None:
    from moue.cachedir import write_value
    write_value("yaml", f"derived-{dig}", (data, said))


def table_data_of(root: Path, lang: str, emotion: str) -> dict:
    """A language's viseme table as plain data: the file's when it is on disk, else the derived one's."""
    from moue.kb.load.yamlload import load_file
    rel = table_rel(root, lang, emotion)
    if rel is not None and (root / rel).is_file():
        return load_file(root / rel, rel).data
    doc = derived_document(root, lang, emotion) if rel is not None else None
    if doc is None:
        raise MoueError(Problem(rel or f"rules/{lang}/language.yaml", NOWHERE, 0, "KB003", f"no {emotion} viseme table of "
                                f"'{lang}' on disk, and no viseme map or derivation rule computes it"))
    return doc.data


_MODELS: dict[tuple, object] = {}


def table_model(root: Path, lang: str, emotion: str):
    """A language's viseme table as a validated model (its runtime Record when computed): the file when
    it is on disk, else derived (memoised by the digest of its sources: the six derivations of a
    language share its neutral one)."""
    key = (str(root), lang, emotion, derived_digest(root, lang, emotion))
    if key not in _MODELS:
        _MODELS[key] = _table_model(root, lang, emotion)
    return _MODELS[key]


def _table_model(root: Path, lang: str, emotion: str):
    from moue.kb.load.schema_errors import validate_doc
    from moue.kb.load.yamlload import load_file
    from moue.kb.model.lips import VisemeTable
    rel = table_rel(root, lang, emotion)
    if rel is None:
        raise MoueError(Problem(f"rules/{lang}/language.yaml", NOWHERE, 0, "KB003", f"language '{lang}' names no "
                                f"{emotion} viseme table"))
    if (root / rel).is_file():
        doc = load_file(root / rel, rel)
    else:
        doc = derived_document(root, lang, emotion)
        if doc is None:
            raise MoueError(Problem(rel, NOWHERE, 0, "KB003", "file not found, and no viseme map or derivation rule "
                                    "computes it"))
        from moue.kb.load.snapshot import table_record
        return table_record(doc.data)          # computed by moue from validated tables: built, as the load does
    model, errs = validate_doc(doc, VisemeTable)
    if errs:
        raise MoueError(errs)
    return model
