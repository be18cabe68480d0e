"""Load a knowledge base folder in stages: YAML syntax -> each file's schema -> cross-references -> lints.

A KB folder holds ``rules/``, ``expressions/`` and ``visemes/`` (the repository's top level is one;
the wheel ships a copy as ``moue/_kb``). Languages are the folders ``rules/<id>/`` that hold a
``language.yaml`` manifest; every other file of a language is named by its manifest (lesson L1).
Within a stage every problem is collected; the next stage runs only on a clean stage (lesson L10).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from pydantic import BaseModel

from moue.errors import NOWHERE, MoueError, Problem
from moue.kb.model import behaviour as B
from moue.kb.model import face as F
from moue.kb.model import lang as L
from moue.kb.model import lips as V
from moue.kb.model import targets as T
from moue.kb.load.schema_errors import validate_doc
from moue.kb.load.kbase import (KB, LANGUAGE_FILE_KINDS, TOP_FILES, LanguageKB, _languages, _rel,  # noqa: F401
                           _stage_parse, default_kb_dir, neutral_table)
from moue.kb.model.speech import LexiconImport, Speech
from moue.kb.load.yamlload import load_file

#: file kind -> model; the JSON Schemas are named after the kind.
KINDS: dict[str, type[BaseModel]] = {
    "pipeline": V.Pipeline,
    "emotions": V.Emotions,
    "qualifiers": V.Qualifiers,
    "language": L.Language,
    "coarticulation": L.Coarticulation,
    "consonant-groups": L.ConsonantGroups,
    "correlation": L.Correlation,
    "speech": Speech,
    "symbols": L.Symbols,
    "visemes": V.VisemeTable,
    "actions": F.Actions,
    "library": F.Library,
    "apml": F.Apml,
    "face": F.Face,
    "derivation": V.Derivation,
    "viseme-map": L.VisemeMap,
    "lexicon-import": LexiconImport,
    "targets-arkit": T.Arkit,
    "targets-cues": T.Cues,
    "style": B.Style,
}

_VALID: dict[tuple[str, str], Any] = {}     # (kind, content hash) -> validated model (models are frozen)


def load_kb(root: Path | None = None, *, lints: bool = True, only: Optional[str] = None,
            lexicons: bool = True) -> KB:
    """Load and validate a KB; raise MoueError with every problem of the first failing stage.

    ``only``: load just this language (and the language-independent files), for commands that need
    one language; `moue validate` loads everything. ``lexicons``: check every entry of the lexicon
    files (the built-in model checks the entries it uses anyway)."""
    from moue.gcpause import paused
    with paused():                         # objects made, none freed: no collection to run (moue.gcpause)
        return _load_kb(root, lints, only, lexicons)


def _load_kb(root: Path | None, lints: bool, only: Optional[str], lexicons: bool) -> KB:
    from moue.kb.check.xref import cross_reference, lint

    root = Path(root) if root is not None else default_kb_dir()
    pending: dict[str, tuple[str, str]] = {}
    docs, kinds, problems = _stage_parse(root, only, pending)
    # every independent problem in one run (issue 33 item 8): a file that does not parse leaves the
    # others' schemas to check, and schema errors leave the lexicons of the languages they do not touch
    computed = _computed(root, docs, kinds, pending) if not problems else []
    models: dict[str, Any] = {}
    from moue.kb.load.snapshot import table_record
    for rel, doc in computed:              # made by moue from validated tables: built, not re-validated
        try:
            models[rel] = table_record(doc.data)
        except (KeyError, TypeError, AttributeError) as exc:
            problems.append(Problem(rel, NOWHERE, 0, "KB003", f"computed with a shape its schema does not have ({exc})"))
    for rel, doc in docs.items():
        if rel in models:
            continue
        memo = (kinds[rel], doc.digest)
        if doc.digest and memo in _VALID:            # same bytes, same schema: the same model
            models[rel] = _VALID[memo]
            continue
        model, errs = validate_doc(doc, KINDS[kinds[rel]])
        problems.extend(errs)
        models[rel] = model
        if model is not None and doc.digest:
            _VALID[memo] = model
    if problems:
        if lexicons:
            problems += _independent_lexicons(root, docs, models, kinds, {p.path for p in problems})
        raise MoueError(sorted(set(problems)))
    kb = KB(root, docs, models, _languages(root, docs, models, kinds))
    kb.partial, kb.kinds = only is not None, kinds
    # a dialect's inherited values are checked again with it, and located in its language's file: the
    # same problem twice (issue 33 item 14) is said once
    problems = list(dict.fromkeys(cross_reference(kb, lexicons)))
    if problems:
        raise MoueError(problems)
    if lints:
        kb.warnings = list(dict.fromkeys(lint(kb)))
    from moue.kb.load.snapshot import compile_kb
    return compile_kb(kb, kinds)           # the one runtime form: every caller reads Records (item 2)


class _Known(dict):
    """The models that validated; a file that did not (or did not parse) is None."""

    def __missing__(self, key):
        return None


def _independent_lexicons(root: Path, docs: dict, models: dict, kinds: dict, faulty: set) -> list:
    """The lexicon problems of every language whose manifest, speech model and lexicon_import have no
    problem (``faulty``: the files that have one), when other files do: they do not depend on those
    files, so they are reported in the same run. A lexicon outside the KB folder is never read."""
    from moue.kb.check.speech import check_lexicon
    from moue.kb.check.xref import Checker
    from moue.kb.load.kbase import kb_file
    from moue.kb.model.symbols import LangSymbols
    known = _Known((rel, models.get(rel)) for rel in kinds)
    manifests = {rel: m for rel, m in known.items() if kinds[rel] == "language" and m is not None}
    kb = KB(root, docs, known, _languages(root, docs, known, {rel: kinds[rel] for rel in manifests}))
    ck = Checker(kb)
    for lang, lk in kb.languages.items():
        needed = [lk.manifest_path] + [lk.files[role] for role in ("speech", "lexicon_import", "symbols")
                                       if role in lk.files]
        if any(rel in faulty or known.get(rel) is None for rel in needed):
            continue
        if lk.lexicon_file is not None and kb_file(root, (root / lk.manifest_path).parent,
                                                   lk.manifest.files.lexicon) is None:
            continue                                      # (outside the KB: the parse stage said so)
        check_lexicon(ck, lang, lk, LangSymbols.of(lk.manifest))
    return ck.problems


def _computed(root: Path, docs: dict, kinds: dict, pending: dict) -> list:
    """The viseme tables computed when the KB loads (moue.kb.load.derived), once the files they come from
    parsed: (rel, Document) of each. While a manifest or a viseme map has schema problems nothing is
    computed (the validation reports those files, and stops the load)."""
    if not pending:
        return []
    from moue.kb.load.derived import derived_document
    from moue.kb.load.schema_errors import validate_doc
    for rel in sorted(r for r, k in kinds.items() if k in ("language", "viseme-map") and r in docs):
        doc = docs[rel]
        model, errs = validate_doc(doc, KINDS[kinds[rel]])
        if errs:
            return []            # an input with schema problems: the validation below reports it as itself
        if doc.digest:
            _VALID[(kinds[rel], doc.digest)] = model     # validated once: the loop below reuses it
    out = []
    for rel, (lang, emotion) in sorted(pending.items()):
        try:
            doc = derived_document(root, lang, emotion)
        except MoueError as exc:
            raise MoueError([Problem(p.path, p.line, p.col, p.code, f"{p.message} (computing {rel})")
                             for p in exc.problems]) from None
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise MoueError(Problem(rel, NOWHERE, 0, "KB003", f"cannot be computed from its sources ({type(exc).__name__}: "
                                    f"{exc}): check its viseme map with moue kb map-visemes")) from None
        docs[rel] = doc
        out.append((rel, doc))
    return out


def load_manifest_only(root: Path | None, lang: str) -> LanguageKB:
    """A language's manifest and symbols, validated on their own (for importers, which run before the
    language's tables exist)."""
    root = Path(root) if root is not None else default_kb_dir()
    rel = f"rules/{lang}/language.yaml"
    if not (root / rel).is_file():
        raise MoueError(Problem(rel, NOWHERE, 0, "KB030", f"unknown language '{lang}': {rel} not found"))
    doc = load_file(root / rel, rel)
    manifest, errs = validate_doc(doc, L.Language)
    if errs:
        raise MoueError(errs)
    lk = LanguageKB(manifest.id, manifest, rel)
    if manifest.files.symbols:
        from moue.kb.load.kbase import kb_file, outside_kb
        if kb_file(root, root / "rules" / lang, manifest.files.symbols) is None:
            raise MoueError(outside_kb(rel, doc, ("files", "symbols"), manifest.files.symbols))
        srel = _rel(root / "rules" / lang / manifest.files.symbols, root)
        sdoc = load_file(root / srel, srel)
        symbols, errs = validate_doc(sdoc, L.Symbols)
        if errs:
            raise MoueError(errs)
        lk.symbols = symbols
    return lk


from moue.kb.load.snapshot import cached_kb  # noqa: E402,F401  (re-exported)
