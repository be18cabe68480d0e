"""The knowledge base as the runtime uses it: one frozen form, whoever loaded it (issue 32 item 2).

Validation (moue.kb.load.full) checks every file with its pydantic model; then the models are compiled
into `Record`s: attribute access, read only, compared by value, no pydantic. Every command, the Python
API, `moue validate`'s golden cases and the tests read these Records, so a value or an attribute works
the same on the first run and on every later one. The compiled form is plain data with class names, so
it is also what the snapshot holds: written, after a KB has passed every stage, to the cache folder
(MOUE_CACHE_DIR, default ~/.cache/moue; "" turns it off) under a key made of moue's version and the
models' source code, and checked against the content hash of every file the load read. A later run that
reads the same bytes rebuilds the same Records without importing pydantic or yaml. Any change to any
file, or to the models, means a full validation again. marshal holds plain data only (never pickle).
"""

from __future__ import annotations

import hashlib
import marshal
import os
import stat
from pathlib import Path
from collections.abc import Mapping
from typing import Any, Optional

from moue import __version__
from moue.cachedir import cache_root, code_digest, digest, unseal, write_entry
from moue.errors import MoueError
from moue.kb.load.kbase import KB, OnFirstUse, _languages, default_kb_dir

SNAPSHOT_VERSION = "moue-kb-6"       # bump when the snapshot's layout or Record trees change meaning
_MODEL, _TUPLE = "\0m", "\0t"       # node tags: (_MODEL, class index, values), (_TUPLE, items)


class Record:
    """A validated model's values, read only: the runtime form of every KB model."""

    __slots__ = ("_name", "__dict__")

    def __init__(self, name: str, fields: dict):
        object.__setattr__(self, "_name", name)
        self.__dict__.update(fields)

    def __setattr__(self, key, value):
        raise AttributeError(f"{self._name} is read only")

    def __eq__(self, other):
        return isinstance(other, Record) and self._name == other._name and self.__dict__ == other.__dict__

    __hash__ = None            # like the models with dict fields: compared by value, never hashed

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={v!r}" for k, v in self.__dict__.items())
        return f"{self._name}({inner})"

    def replace(self, **changes) -> "Record":
        """A copy with some fields changed (the Record itself never changes)."""
        unknown = set(changes) - set(self.__dict__)
        if unknown:
            raise AttributeError(f"{self._name} has no field {sorted(unknown)[0]!r}")
        return Record(self._name, {**self.__dict__, **changes})


_PLAIN = (str, int, float, bool, type(None))


class _Freezer:
    """Validated models (or Records) -> plain data marshal can hold; each class's field names are stored once."""

    def __init__(self):
        from pydantic import BaseModel
        self._base = BaseModel
        self.classes: list[tuple[str, tuple[str, ...]]] = []
        self._index: dict[type, int] = {}
        self._records: dict[tuple, int] = {}

    def __call__(self, value) -> Any:
        t = type(value)
        if t in _PLAIN:
            return value
        if t is dict:
            return {key: self(v) for key, v in value.items()}
        if t is list:
            return [self(v) for v in value]
        if t is tuple:
            return (_TUPLE, [self(v) for v in value])
        if t is Record:
            d = value.__dict__
            shape = (value._name, tuple(d))
            k = self._records.get(shape)
            if k is None:
                k = self._records[shape] = len(self.classes)
                self.classes.append(shape)
            return (_MODEL, k, tuple([self(v) for v in d.values()]))
        k = self._index.get(t)
        if k is None:
            if not isinstance(value, self._base):
                return value
            k = self._index[t] = len(self.classes)
            self.classes.append((t.__name__, tuple(t.model_fields)))
        d = value.__dict__                     # a pydantic model keeps its field values here
        return (_MODEL, k, tuple([self(d[f]) for f in self.classes[k][1]]))


def thaw(value, classes) -> Any:
    t = type(value)
    if t is tuple:
        if value[0] == _MODEL:
            name, fields = classes[value[1]]
            return Record(name, {f: thaw(v, classes) for f, v in zip(fields, value[2])})
        if value[0] == _TUPLE:
            return tuple(thaw(v, classes) for v in value[1])
    if t is dict:
        return {k: thaw(v, classes) for k, v in value.items()}
    if t is list:
        return [thaw(v, classes) for v in value]
    return value


_COMPILED: dict[tuple[str, str], Record] = {}      # (kind, content digest) -> its Record, in this process


class Compiled(Mapping):
    """The runtime models of a validated KB: each model compiled into Records on first use (the same
    bytes of the same kind give the same Record objects, so what is derived from one is kept)."""

    def __init__(self, validated: dict, keys: dict):
        self.validated, self._keys = validated, keys          # rel -> pydantic model, rel -> (kind, digest)
        self.freezer: Optional[_Freezer] = None
        self._frozen: dict[str, Any] = {}
        self._made: dict[str, Any] = {}

    def frozen(self, rel: str):
        if rel not in self._frozen:
            if self.freezer is None:
                self.freezer = _Freezer()
            self._frozen[rel] = self.freezer(self.validated[rel])
        return self._frozen[rel]

    def __getitem__(self, rel: str):
        made = self._made.get(rel)
        if made is None and type(self.validated[rel]) is Record:      # a computed table (table_record)
            made = self._made[rel] = self.validated[rel]
        if made is None:
            key = self._keys.get(rel)
            made = _COMPILED.get(key) if key is not None and key[1] else None
            if made is None:
                made = thaw(self.frozen(rel), self.freezer.classes)
                if key is not None and key[1] and len(_COMPILED) < 10_000:
                    _COMPILED[key] = made
            self._made[rel] = made
        return made

    def __iter__(self):
        return iter(self.validated)

    def __len__(self) -> int:
        return len(self.validated)


def compile_kb(kb: KB, kinds: dict) -> KB:
    """The runtime KB of a validated one: the same documents, its models as Records (`Compiled`)."""
    models = Compiled(kb.models, {rel: (kinds[rel], kb.docs[rel].digest) for rel in kb.models})
    out = KB(kb.root, kb.docs, models, _languages(kb.root, kb.docs, models, kinds), kb.warnings, kb.partial)
    out.kinds = kinds
    digests = [(rel, d.digest) for rel, d in kb.docs.items()]
    out.fingerprint = fingerprint(digests) if all(d for _, d in digests) else ""
    return out


def fingerprint(digests) -> str:
    """One digest of (rel, digest) pairs, in any order."""
    return hashlib.sha256("\n".join(sorted(f"{rel}\0{d}" for rel, d in digests)).encode()).hexdigest()


_MISSING = object()


def _maker(cls, nested: dict):
    """data -> Record of model ``cls``, for data whose shape the code that made it guarantees: the field
    names, aliases and defaults are the model's; ``nested``: field -> maker of its value. (Unknown keys
    are not looked for: tests/test_snapshot.py checks every computed table against its validation.)"""
    spec = [(name, f.alias or name, f.is_required(), None if f.is_required() else f.default, nested.get(name))
            for name, f in cls.model_fields.items()]
    cname = cls.__name__

    def make(data: dict) -> Record:
        out = {}
        for name, key, required, default, sub in spec:
            v = data.get(key, _MISSING)
            if v is _MISSING:
                if required:
                    raise KeyError(f"{cname}: no {key}")
                v = dict(default) if type(default) is dict else default
            elif sub is not None:
                v = sub(v)
            out[name] = v
        return Record(cname, out)
    return make


_TABLE: list = []


def table_record(data: dict) -> Record:
    """A computed viseme table's runtime form, built from its data without a pydantic validation (41
    tables: 1.3 s of a first `moue validate`). The data comes from validated tables through moue's own
    derivation or mapping (moue.kb.load.derived), so its shape is the model's; tests/test_snapshot.py
    checks that the Record equals the validated model's for every computed table of the shipped KB."""
    if not _TABLE:
        from moue.kb.model import base as B, lips as V
        vowel, consonant = _maker(V.VowelTarget, {}), _maker(V.ConsonantTarget, {})
        vt = _maker(V.VowelTargets, {p: vowel for p in V.VowelTargets.model_fields})
        ct = _maker(V.ConsonantTargets, {p: consonant for p in V.ConsonantTargets.model_fields})
        _TABLE.append(_maker(V.VisemeTable, {
            "provenance": _maker(B.Provenance, {}),
            "vowels": lambda d: {s: {c: vt(x) for c, x in ctx.items()} for s, ctx in d.items()},
            "consonants": lambda d: {s: {c: ct(x) for c, x in ctx.items()} for s, ctx in d.items()}}))
    return _TABLE[0](data)


def runtime_model(model) -> Any:
    """One validated model (a style file named on the command line) in the runtime form."""
    freeze = _Freezer()
    return thaw(freeze(model), freeze.classes)


def _load_file(path: Path, rel: str):
    from moue.kb.load.yamlload import load_file           # yaml is imported only when a position is needed
    return load_file(path, rel)


#: ``only`` for a KB without languages: what a command needs that reads no phonemes (convert: the face and
#: the avatar mappings, no language's files or tables)
NO_LANGUAGE = ""


def _manifests(root: Path, only: Optional[str]) -> list[str]:
    """The files found by listing folders (language manifests, styles): one added or removed means a
    new load."""
    from moue.kb.load.kbase import style_files
    styles = [p.relative_to(root).as_posix() for p in style_files(root)]
    if only == NO_LANGUAGE:
        return styles
    if only is not None:
        return [f"rules/{only}/language.yaml"] + styles
    return sorted(p.relative_to(root).as_posix() for p in (root / "rules").glob("*/language.yaml")) + styles


#: The code whose meaning a snapshot depends on: an edited model (a development install keeps its
#: version number) must not be served an old snapshot.
_CODE = ("model/base.py", "model/lang.py", "model/lips.py", "model/face.py", "model/speech.py",
         "model/behaviour.py", "model/targets.py", "load/kbase.py", "load/derived.py",
         "load/full.py", "load/snapshot.py")
_CODE_HASH: list[str] = []               # (set by a test to stand for edited code)


def _code_hash() -> str:
    if _CODE_HASH:
        return _CODE_HASH[0]
    here = Path(__file__).resolve().parents[1]           # moue/kb
    return code_digest(here / name for name in _CODE)


def _slot(root: Path, only: Optional[str]) -> Optional[Path]:
    base = cache_root()
    if base is None:
        return None
    key = hashlib.sha256(f"{SNAPSHOT_VERSION}\0{__version__}\0{_code_hash()}\0{root}\0{only}".encode()).hexdigest()
    return base / "kb" / key


def _from_snapshot(root: Path, only: Optional[str], snap: dict) -> Optional[KB]:
    """The KB the snapshot describes, if every file it was made from still has the same bytes."""
    if snap.get("manifests") != _manifests(root, only):
        return None                              # a language folder was added or removed
    kinds = {}
    for rel, kind, dig in snap["files"]:
        try:
            if not stat.S_ISREG(os.stat(root / rel).st_mode):
                return None                      # a FIFO or a device in the KB: validation says so
            raw = (root / rel).read_bytes()
        except OSError:
            return None
        if digest(raw) != dig:
            return None
        kinds[rel] = kind
    derived = {}
    from moue.kb.load.derived import derived_digest, derived_document
    for rel, lang, emotion, dig, srcs in snap.get("derived", []):
        if os.path.lexists(root / rel):
            return None                          # a table written since: it takes the derivation's place
        try:
            if derived_digest(root, lang, emotion, list(srcs)) != dig:
                return None                      # a source of the derivation changed
        except (OSError, MoueError):
            return None
        kinds[rel] = "visemes"
        derived[rel] = (lang, emotion)
    frozen, classes = snap["models"], snap["classes"]
    models = OnFirstUse(frozen, lambda rel: thaw(marshal.loads(frozen[rel]), classes))     # read when used
    docs = OnFirstUse(kinds, lambda rel: derived_document(root, *derived[rel]) if rel in derived
                      else _load_file(root / rel, rel))
    kb = KB(root, docs, models, _languages(root, docs, models, kinds))
    kb.partial = only is not None
    kb.kinds = kinds
    kb.fingerprint = fingerprint([(rel, dig) for rel, _, dig in snap["files"]]
                                 + [(rel, dig) for rel, _, _, dig, _ in snap.get("derived", [])])
    return kb


def _write(slot: Path, root: Path, only: Optional[str], kb: KB) -> None:
    from moue.kb.load.derived import sources
    if any(not d.digest for d in kb.docs.values()):
        return
    models = kb.models
    if not isinstance(models, Compiled):
        return                   # (a KB read from a snapshot is not written again)
    try:
        snap = {"manifests": _manifests(root, only),
                "files": [(rel, kb.kinds[rel], d.digest) for rel, d in kb.docs.items() if not d.derived],
                "derived": [(rel, d.data["language"], d.data["emotion"], d.digest,
                             sources(root, d.data["language"], d.data["emotion"])) for rel, d in kb.docs.items()
                            if d.derived],
                "models": {rel: marshal.dumps(models.frozen(rel)) for rel in models}}     # each decoded when used
        snap["classes"] = models.freezer.classes if models.freezer is not None else []
        blob = marshal.dumps(snap)
        write_entry("kb", slot.name, blob)   # sealed, atomic, the whole cache within MOUE_CACHE_MB
        _prune(slot.parent)
    except (OSError, ValueError):
        pass                     # a read-only home, or a value marshal cannot hold: no snapshot


KEEP = 16        # snapshots kept (one per KB folder and language set; the least recently used go)


def _prune(folder: Path) -> None:
    files = sorted((p for p in folder.iterdir() if not p.name.startswith(".")),
                   key=lambda p: p.stat().st_mtime, reverse=True)
    for old in files[KEEP:]:
        try:
            old.unlink()
        except OSError:
            pass


def runtime_kb(root: Path, only: Optional[str]) -> KB:
    """The KB of `root` (one language when `only`), from its snapshot when the files are unchanged."""
    from moue.gcpause import paused
    with paused():                         # (moue.gcpause)
        return _runtime_kb(root, only)


def _runtime_kb(root: Path, only: Optional[str]) -> KB:
    slot = _slot(root, only)
    if slot is not None:
        try:
            if not stat.S_ISREG(os.lstat(slot).st_mode):     # a FIFO or a link there is not an entry
                raise OSError("not a regular file")
            blob = unseal(slot.read_bytes())
            snap = marshal.loads(blob) if blob is not None else None      # damaged: validate again
        except (OSError, ValueError, EOFError, TypeError):
            snap = None
        if isinstance(snap, dict):
            try:
                kb = _from_snapshot(root, only, snap)
            except (KeyError, TypeError, ValueError, IndexError):
                kb = None                            # a damaged snapshot: validate again
            if kb is not None:
                try:
                    os.utime(slot)                   # recently used: kept by _prune
                except OSError:
                    pass
                return kb
    from moue.kb.load import load_kb
    kb = load_kb(root, lints=False, only=only, lexicons=False)
    if slot is not None:
        _write(slot, root, only, kb)
    return kb


_CACHE: dict[tuple, tuple[KB, tuple]] = {}


def _signature(root: Path, only: Optional[str], rels) -> tuple:
    """What the files of a loaded KB look like on disk now (size, modification time, inode of each, and
    the language and style files found by listing): any edit, addition or removal changes it."""
    out = [tuple(_manifests(root, only))]
    for rel in rels:
        try:
            st = os.stat(root / rel)
            out.append((rel, st.st_size, st.st_mtime_ns, st.st_ino))
        except OSError:
            out.append((rel, None))
    return tuple(out)


def cached_kb(root: Path | None = None, lang: Optional[str] = None) -> KB:
    """The validated KB (of one language when given), memoised in the process by its files: a file
    edited since (issue 32 item 4: `moue.load_kb(path)` after an edit returned the old KB), added or
    removed loads it again, through the snapshot, which compares every file's bytes."""
    path = (Path(root) if root is not None else default_kb_dir()).resolve()
    key = (path, lang)
    hit = _CACHE.get(key)
    if hit is not None and _signature(path, lang, hit[0].docs.keys()) == hit[1]:
        return hit[0]
    if lang not in (None, NO_LANGUAGE) and not (path / "rules" / lang / "language.yaml").is_file():
        from moue.kb.load import load_kb
        load_kb(path, lints=False).language(lang)     # the full KB names the available languages
    kb = runtime_kb(path, lang)
    _CACHE[key] = (kb, _signature(path, lang, kb.docs.keys()))
    return kb
