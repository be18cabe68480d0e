"""Load a knowledge base folder in stages: YAML syntax -> each file's schema -> cross-references -> lints.

A KB folder holds ``rules/``, ``expressions/`` and ``visemes/`` (the repository's top level is one;
the wheel ships a copy as ``moue/_kb``). Languages are the folders ``rules/<id>/`` that hold a
``language.yaml`` manifest; every other file of a language is named by its manifest (lesson L1).
Within a stage every problem is collected; the next stage runs only on a clean stage (lesson L10).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from pydantic import BaseModel

from moue.errors import MoueError, Problem
from moue.kb import model_face as F
from moue.kb import model_lang as L
from moue.kb import model_lips as V
from moue.kb.schema_errors import validate_doc
from moue.kb.speech_model import LexiconImport, Speech
from moue.kb.yamlload import Document, load_file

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
}

TOP_FILES: dict[str, str] = {
    "rules/pipeline.yaml": "pipeline",
    "rules/emotions.yaml": "emotions",
    "rules/qualifiers.yaml": "qualifiers",
    "expressions/actions.yaml": "actions",
    "expressions/library.yaml": "library",
    "expressions/apml.yaml": "apml",
    "expressions/face.yaml": "face",
    "rules/derive-emotions.yaml": "derivation",
}

LANGUAGE_FILE_KINDS = {"coarticulation": "coarticulation", "consonant_groups": "consonant-groups",
                       "correlation": "correlation", "speech": "speech", "symbols": "symbols",
                       "viseme_map": "viseme-map", "lexicon_import": "lexicon-import"}


def default_kb_dir() -> Path:
    """The KB shipped with moue: moue/_kb in a wheel, the repository top level in a checkout."""
    pkg = Path(__file__).resolve().parent.parent
    shipped = pkg / "_kb"
    if (shipped / "rules").is_dir():
        return shipped
    return pkg.parent.parent


@dataclass
class LanguageKB:
    id: str
    manifest: L.Language
    manifest_path: str
    files: dict[str, str] = field(default_factory=dict)          # role -> display path
    coarticulation: Optional[L.Coarticulation] = None
    consonant_groups: Optional[L.ConsonantGroups] = None
    correlation: Optional[L.Correlation] = None
    speech: Optional[Speech] = None
    symbols: Optional[L.Symbols] = None
    viseme_map: Optional[L.VisemeMap] = None
    visemes: dict[str, V.VisemeTable] = field(default_factory=dict)
    viseme_paths: dict[str, str] = field(default_factory=dict)
    lexicon_path: Optional[str] = None                           # display path of files.lexicon
    lexicon_file: Optional[Path] = None
    lexicon_import: Optional[LexiconImport] = None


@dataclass
class KB:
    """A validated knowledge base: the models plus the documents they came from (for positions)."""

    root: Path
    docs: dict[str, Document]
    models: dict[str, Any]
    languages: dict[str, LanguageKB]
    warnings: list[Problem] = field(default_factory=list)
    partial: bool = False          # only some languages were loaded

    @property
    def pipeline(self) -> V.Pipeline: return self.models["rules/pipeline.yaml"]
    @property
    def emotions(self) -> V.Emotions: return self.models["rules/emotions.yaml"]
    @property
    def qualifiers(self) -> V.Qualifiers: return self.models["rules/qualifiers.yaml"]
    @property
    def actions(self) -> F.Actions: return self.models["expressions/actions.yaml"]
    @property
    def library(self) -> F.Library: return self.models["expressions/library.yaml"]
    @property
    def apml(self) -> F.Apml: return self.models["expressions/apml.yaml"]
    @property
    def face(self) -> F.Face: return self.models["expressions/face.yaml"]

    def language(self, lang: str) -> LanguageKB:
        from moue.errors import did_you_mean
        if lang not in self.languages:
            raise MoueError(Problem("--lang", 1, 1, "KB030", f"unknown language '{lang}'; available: "
                                    f"{', '.join(sorted(self.languages))}" + did_you_mean(lang, self.languages)))
        return self.languages[lang]

    def origin(self, path: str, loc: tuple) -> str:
        """'file:line' of a value, for traces."""
        line, _ = self.docs[path].pos.value(loc)
        return f"{path}:{line}"


def _rel(path: Path, root: Path) -> str:
    try:
        return path.resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        return str(path)


def _stage_parse(root: Path, only: Optional[str] = None) -> tuple[dict[str, Document], dict[str, str], list[Problem]]:
    """Stage 1: parse every file. Returns docs, kinds and problems."""
    docs: dict[str, Document] = {}
    kinds: dict[str, str] = {}
    problems: list[Problem] = []
    missing = [d for d in ("rules", "expressions", "visemes") if not (root / d).is_dir()]
    if missing:
        raise MoueError(Problem(str(root), 1, 1, "KB003", "not a knowledge base folder: missing "
                                + ", ".join(f"{m}/" for m in missing)), exit_code=2)

    def parse(rel: str, kind: str) -> Optional[Document]:
        try:
            doc = load_file(root / rel, rel, collect=problems)
        except MoueError as exc:
            problems.extend(exc.problems)
            return None
        docs[rel] = doc
        kinds[rel] = kind
        return doc

    for rel, kind in TOP_FILES.items():
        parse(rel, kind)
    for manifest in sorted((root / "rules").glob("*/language.yaml")):
        if only is not None and manifest.parent.name != only:
            continue
        rel = _rel(manifest, root)
        doc = parse(rel, "language")
        if doc is None or not isinstance(doc.data, dict) or not isinstance(doc.data.get("files"), dict):
            continue
        files = doc.data["files"]
        for role, value in files.items():
            targets = []
            if role in LANGUAGE_FILE_KINDS and isinstance(value, str):
                targets = [((role,), value, LANGUAGE_FILE_KINDS[role])]
            elif role == "visemes" and isinstance(value, dict):
                targets = [((role, emo), v, "visemes") for emo, v in value.items() if isinstance(v, str)]
            elif role == "lexicon" and isinstance(value, str):
                targets = [((role,), value, None)]          # not YAML: read by moue/speech/lexicon.py
            for loc, value_path, kind in targets:
                if kind is None:                    # checked with the cross-references
                    continue
                target = manifest.parent / value_path
                trel = _rel(target, root)
                if not target.is_file():
                    line, col = doc.pos.value(("files",) + loc)
                    problems.append(Problem(rel, line, col, "KB003", f"file '{value_path}' named by "
                                            f"files.{'.'.join(loc)} not found"))
                    continue
                if trel not in docs:
                    parse(trel, kind)
    return docs, kinds, problems


_VALID: dict[tuple[str, str], Any] = {}     # (kind, content hash) -> validated model (models are frozen)


def load_kb(root: Path | None = None, *, lints: bool = True, only: Optional[str] = None,
            lexicons: bool = True) -> KB:
    """Load and validate a KB; raise MoueError with every problem of the first failing stage.

    ``only``: load just this language (and the language-independent files), for commands that need
    one language; `moue validate` loads everything. ``lexicons``: check every entry of the lexicon
    files (the built-in model checks the entries it uses anyway)."""
    from moue.kb.xref import cross_reference, lint

    root = Path(root) if root is not None else default_kb_dir()
    docs, kinds, problems = _stage_parse(root, only)
    if problems:
        raise MoueError(problems)
    models: dict[str, Any] = {}
    for rel, doc in docs.items():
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
        raise MoueError(problems)
    kb = KB(root, docs, models, _languages(root, docs, models, kinds))
    kb.partial = only is not None
    problems = cross_reference(kb, lexicons)
    if problems:
        raise MoueError(problems)
    if lints:
        kb.warnings = lint(kb)
    return kb


def _languages(root: Path, docs, models, kinds) -> dict[str, LanguageKB]:
    out: dict[str, LanguageKB] = {}
    for rel, kind in kinds.items():
        if kind != "language":
            continue
        manifest: L.Language = models[rel]
        lk = LanguageKB(manifest.id, manifest, rel)
        base = (root / rel).parent
        for role in LANGUAGE_FILE_KINDS:
            value = getattr(manifest.files, role)
            if value:
                trel = _rel(base / value, root)
                lk.files[role] = trel
                setattr(lk, role, models[trel])
        if manifest.files.lexicon:
            lk.lexicon_file = base / manifest.files.lexicon
            lk.lexicon_path = _rel(lk.lexicon_file, root)
        for emo, value in manifest.files.visemes.items():
            trel = _rel(base / value, root)
            lk.visemes[emo] = models[trel]
            lk.viseme_paths[emo] = trel
        out[manifest.id] = lk
    return out


_CACHE: dict[tuple, KB] = {}


def cached_kb(root: Path | None = None, lang: Optional[str] = None) -> KB:
    """load_kb (of one language when given), memoised for the lifetime of the process."""
    path = (Path(root) if root is not None else default_kb_dir()).resolve()
    key = (path, lang)
    if key not in _CACHE:
        if lang is not None and not (path / "rules" / lang / "language.yaml").is_file():
            load_kb(path, lints=False).language(lang)     # the full KB names the available languages
        _CACHE[key] = load_kb(path, lints=False, only=lang, lexicons=False)
    return _CACHE[key]


def neutral_table(root: Path, lk: LanguageKB) -> str:
    """KB-relative path of a language's neutral viseme table, as its manifest names it."""
    return _rel((root / lk.manifest_path).parent / lk.manifest.files.visemes["neutral"], root)


def load_manifest_only(root: Path | None, lang: str) -> LanguageKB:
    """A language's manifest and symbols, validated on their own (for importers, which run before the
    language's tables exist)."""
    root = Path(root) if root is not None else default_kb_dir()
    rel = f"rules/{lang}/language.yaml"
    if not (root / rel).is_file():
        raise MoueError(Problem(rel, 1, 1, "KB030", f"unknown language '{lang}': {rel} not found"))
    doc = load_file(root / rel, rel)
    manifest, errs = validate_doc(doc, L.Language)
    if errs:
        raise MoueError(errs)
    lk = LanguageKB(manifest.id, manifest, rel)
    if manifest.files.symbols:
        srel = _rel(root / "rules" / lang / manifest.files.symbols, root)
        sdoc = load_file(root / srel, srel)
        symbols, errs = validate_doc(sdoc, L.Symbols)
        if errs:
            raise MoueError(errs)
        lk.symbols = symbols
    return lk
