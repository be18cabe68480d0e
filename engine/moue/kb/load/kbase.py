"""What a loaded knowledge base is (KB, LanguageKB) and how its files are found and parsed (stage 1).

No pydantic here: the runtime (moue/kb/load/snapshot.py) builds a KB from validated data kept on disk,
without importing the models; moue/kb/load/full.py validates (stages 2-4).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional

from moue.errors import NOWHERE, MoueError, Problem

if TYPE_CHECKING:
    from moue.kb.load.yamlload import Document
    from moue.kb.model import face as F
    from moue.kb.model import lang as L
    from moue.kb.model import lips as V
    from moue.kb.model.speech import LexiconImport, Speech


TOP_FILES: dict[str, str] = {
    "rules/pipeline.yaml": "pipeline",
    "rules/emotions.yaml": "emotions",
    "rules/qualifiers.yaml": "qualifiers",
    "expressions/actions.yaml": "actions",
    "expressions/library.yaml": "library",
    "expressions/apml.yaml": "apml",
    "expressions/face.yaml": "face",
    "rules/derive-emotions.yaml": "derivation",
    "expressions/targets/arkit.yaml": "targets-arkit",
    "expressions/targets/cues.yaml": "targets-cues",
}

LANGUAGE_FILE_KINDS = {"coarticulation": "coarticulation", "consonant_groups": "consonant-groups",
                       "correlation": "correlation", "speech": "speech", "symbols": "symbols",
                       "viseme_map": "viseme-map", "lexicon_import": "lexicon-import"}


STYLES = "expressions/styles"


def style_files(root: Path) -> list[Path]:
    """The agent styles of a KB (expressions/styles/*.yaml), sorted."""
    return sorted((root / STYLES).glob("*.yaml"))


def default_kb_dir() -> Path:
    """The KB shipped with moue: moue/_kb in a wheel, the repository top level in a checkout."""
    pkg = Path(__file__).resolve().parents[2]          # moue/ (this file: moue/kb/load/kbase.py)
    shipped = pkg / "_kb"
    if (shipped / "rules").is_dir():
        return shipped
    return pkg.parent.parent


def docs_dir() -> Path:
    """The project's documents: moue/_docs in a wheel, the repository's docs/ in a checkout."""
    pkg = Path(__file__).resolve().parents[2]
    return pkg / "_docs" if (pkg / "_docs").is_dir() else pkg.parent.parent / "docs"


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
    visemes: Mapping[str, V.VisemeTable] = field(default_factory=dict)   # emotion -> table (made on first use)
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
    kinds: dict[str, str] = field(default_factory=dict)        # rel -> its kind (the KINDS of moue.kb.load)
    #: the digest of every file (and computed table) this KB was loaded from, "" when one has none:
    #: what a cache of something computed from the whole KB is keyed by (moue.lips.compiled)
    fingerprint: str = ""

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
    @property
    def arkit(self): return self.models["expressions/targets/arkit.yaml"]
    @property
    def cues(self): return self.models["expressions/targets/cues.yaml"]
    @property
    def styles(self) -> dict[str, str]:
        """style name -> its KB-relative path (expressions/styles/NAME.yaml)."""
        return {rel[len(STYLES) + 1:-5]: rel for rel in self.models if rel.startswith(STYLES + "/")}

    def language(self, lang: str) -> LanguageKB:
        from moue.errors import did_you_mean
        if lang not in self.languages:
            raise MoueError(Problem("--lang", NOWHERE, 0, "KB030", f"unknown language '{lang}'; available: "
                                    f"{', '.join(sorted(self.languages))}" + did_you_mean(lang, self.languages)))
        return self.languages[lang]

    def origin(self, path: str, loc: tuple) -> str:
        """'file:line' of a value, for traces; a table computed when the KB loads says how."""
        doc = self.docs[path]
        if doc.derived:
            return f"{path} ({doc.derived})"
        line, _ = doc.pos.value(loc)
        return f"{doc.pos.origin(loc)}:{line}"


def kb_file(root: Path, base: Path, value: str) -> Optional[Path]:
    """The file a KB value names (``value`` relative to the folder ``base`` of the file that names it),
    or None when it resolves outside the KB folder ``root`` (``../../x``, an absolute path, a symlink out):
    a KB file may only name files of its own KB (issue 29, SEC4). The one check every loader uses."""
    import os
    real_root = os.path.realpath(root)
    real = os.path.realpath(Path(base) / value)
    if os.path.isabs(value) or os.path.commonpath([real_root, real]) != real_root:
        return None
    return Path(base) / value


def outside_kb(rel: str, doc, loc: tuple, value: str) -> Problem:
    """The located problem of a value ``kb_file`` refused."""
    line, col = doc.pos.value(loc)
    return Problem(rel, line, col, "KB003", f"{'.'.join(map(str, loc))} '{value}' is outside the knowledge base "
                   "folder; a KB file names only files inside its own KB")


def _rel(path: Path, root: Path) -> str:
    try:
        return path.resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        return str(path)


def _stage_parse(root: Path, only: Optional[str] = None, pending: Optional[dict] = None
                 ) -> tuple[dict[str, Document], dict[str, str], list[Problem]]:
    """Stage 1: parse every file. Returns docs, kinds and problems; ``pending`` receives the viseme tables
    to compute (rel -> (language, emotion)), which have a kind but no document yet."""
    pending = {} if pending is None else pending
    from moue.kb.load.yamlload import load_file
    docs: dict[str, Document] = {}
    kinds: dict[str, str] = {}
    problems: list[Problem] = []
    missing = [d for d in ("rules", "expressions", "visemes") if not (root / d).is_dir()]
    if missing:
        raise MoueError(Problem(str(root), NOWHERE, 0, "KB003", "not a knowledge base folder: missing "
                                + ", ".join(f"{m}/" for m in missing)), exit_code=2)

    import os
    inside = os.path.realpath(root) + os.sep

    def parse(rel: str, kind: str) -> Optional[Document]:
        real = os.path.realpath(root / rel)
        if os.path.exists(real) and not real.startswith(inside):
            # a KB file is read only from inside the KB folder: a symlink out of it could show any file
            problems.append(Problem(rel, NOWHERE, 0, "KB003", "resolves outside the knowledge base folder (a symlink?); "
                                    "moue reads KB files only from inside it"))
            return None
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
    for path in style_files(root):
        parse(_rel(path, root), "style")
    manifests = sorted((root / "rules").glob("*/language.yaml"))
    if only is not None:
        wanted = set(_lineage(root, only))
        manifests = [m for m in manifests if m.parent.name in wanted]
    raw: dict[str, Document] = {}
    for manifest in manifests:
        rel = _rel(manifest, root)
        doc = parse(rel, "language")
        if doc is not None:
            raw[manifest.parent.name] = doc
    from moue.kb.load.layers import over_language
    for name in _parents_first(raw) + sorted(raw):
        over_language(name, raw, docs, problems)
    dialects = _parents_first(raw)
    order = [m for m in manifests if m.parent.name not in dialects] + \
        [root / "rules" / name / "language.yaml" for name in dialects]
    for manifest in order:
        rel = _rel(manifest, root)
        doc = docs.get(rel)
        if doc is None or not isinstance(doc.data, dict) or not isinstance(doc.data.get("files"), dict):
            continue
        mine = raw[manifest.parent.name]
        parent = docs.get(f"rules/{mine.data.get('extends')}/language.yaml") if isinstance(mine.data, dict) \
            and isinstance(mine.data.get("extends"), str) else None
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
                target = kb_file(root, manifest.parent, value_path)
                if target is None:
                    problems.append(outside_kb(rel, doc, ("files",) + loc, value_path))
                    continue
                if kind is None:                    # checked with the cross-references
                    continue
                trel = _rel(target, root)
                if trel in pending:
                    continue                        # the language's computed table, shared by its dialect
                if not target.is_file() and kind == "visemes" and not os.path.lexists(target) and \
                        _derivable(root, manifest.parent.name, loc[1]):
                    # not on disk: computed from its sources (moue.kb.load.derived) once they are valid
                    # (full.load_kb, after the schemas), so a broken source is reported once, as itself
                    pending[trel] = (manifest.parent.name, loc[1])
                    kinds[trel] = kind
                    continue
                if not target.is_file():
                    line, col = doc.pos.value(("files",) + loc)
                    problems.append(Problem(rel, line, col, "KB003", f"file '{value_path}' named by "
                                            f"files.{'.'.join(loc)} not found" + (
                                                ", and no viseme map or derivation rule computes it"
                                                if kind == "visemes" else "")))
                    continue
                if trel not in docs:
                    own = parse(trel, kind)
                    if own is not None and parent is not None and kind != "visemes":
                        over_role(root, parent, role, own, docs, problems)
    return docs, kinds, problems


def _lineage(root: Path, lang: str) -> list[str]:
    """A language and the languages it extends (read from their manifests), for a one-language load."""
    from moue.kb.load.yamlload import load_file
    out = []
    while lang and lang not in out:
        out.append(lang)
        path = root / "rules" / lang / "language.yaml"
        try:
            data = load_file(path, _rel(path, root)).data if path.is_file() else None
        except MoueError:
            break
        lang = data.get("extends") if isinstance(data, dict) and isinstance(data.get("extends"), str) else None
    return out


def _parents_first(raw: dict) -> list[str]:
    """The dialects among the parsed manifests, each after the language it extends."""
    out: list[str] = []

    def visit(name: str, path: tuple) -> None:
        if name in out or name in path or name not in raw:
            return
        data = raw[name].data
        parent = data.get("extends") if isinstance(data, dict) else None
        if isinstance(parent, str):
            visit(parent, path + (name,))
            out.append(name)
    for name in sorted(raw):
        visit(name, ())
    return out


def over_role(root: Path, parent_manifest, role: str, own, docs: dict, problems: list) -> None:
    """A dialect's file for a role its language also has: registered as the dialect's over the language's."""
    from moue.kb.load.layers import overlay
    files = parent_manifest.data.get("files") if isinstance(parent_manifest.data, dict) else None
    value = files.get(role) if isinstance(files, dict) else None
    if not isinstance(value, str):
        return
    base = docs.get(_rel((root / parent_manifest.path).parent / value, root))
    if base is not None and base.path != own.path:
        docs[own.path] = overlay(base, own, problems)


def _derivable(root: Path, lang: str, emotion: str) -> bool:
    from moue.kb.load.derived import how
    try:
        return how(root, lang, emotion) is not None
    except MoueError:
        return True                  # a manifest with problems: reported as its file's, and nothing computed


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
            lk.viseme_paths[emo] = _rel(base / value, root)
        lk.visemes = OnFirstUse(lk.viseme_paths, lambda emo, lk=lk: models[lk.viseme_paths[emo]])
        out[manifest.id] = lk
    return out


class OnFirstUse(Mapping):
    """A read-only mapping over fixed keys whose values are made on first use and kept (the runtime
    builds a viseme table, a model or a document only when something reads it)."""

    def __init__(self, keys, make):
        self._keys, self._make, self._made = list(keys), make, {}
        self._known = set(self._keys)

    def __getitem__(self, key):
        if key not in self._made:
            if key not in self._known:
                raise KeyError(key)
            self._made[key] = self._make(key)
        return self._made[key]

    def __iter__(self):
        return iter(self._keys)

    def __len__(self) -> int:
        return len(self._keys)


def neutral_table(root: Path, lk: LanguageKB) -> str:
    """KB-relative path of a language's neutral viseme table, as its manifest names it."""
    return _rel((root / lk.manifest_path).parent / lk.manifest.files.visemes["neutral"], root)
