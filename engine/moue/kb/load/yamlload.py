"""Strict YAML loading with source positions.

- Duplicate keys are errors (KB002), not "last one wins" as in PyYAML's safe_load.
- YAML 1.1 surprises are not applied: ``no``, ``on``, ``yes``, ``off`` stay strings (only
  ``true``/``false`` are booleans, as in YAML 1.2), ``2004-01-01`` stays a string.
- Every value keeps its position: :class:`Positions` maps a path (tuple of keys and list indices)
  to the 1-based (line, column) of the value, and of the key for mapping entries.
"""

from __future__ import annotations

import marshal
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from moue.errors import NOWHERE, MoueError, Problem, line_col


class _StrictResolver(yaml.resolver.BaseResolver):
    pass


# The YAML 1.2 core schema for plain scalars (yaml.org/spec/1.2.2, 10.3.2), not PyYAML's YAML 1.1: no
# yes/no/on/off booleans, no timestamps, no sexagesimal numbers (1:30 is text, not 90), no 1.1 octal
# (010 is ten, 0o10 eight), no underscores in numbers; 1e-3 is a float (1.1 wanted 1.0e-3: issue 29, UN7).
# Null and merge keys as SafeLoader has them. The fast path (_scalar) and the constructor read the same
# texts alike (issue 32 item 7; tests/test_kb.py checks them as twins, and libyaml against pure Python).
_StrictResolver.yaml_implicit_resolvers = {}
for _first, _resolvers in yaml.resolver.Resolver.yaml_implicit_resolvers.items():
    kept = [(tag, rx) for tag, rx in _resolvers
            if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:timestamp", "tag:yaml.org,2002:int",
                           "tag:yaml.org,2002:float")]
    if kept:
        _StrictResolver.yaml_implicit_resolvers[_first] = kept
_StrictResolver.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))
_INT12 = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_FLOAT12 = re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|"
                      r"\.(?:nan|NaN|NAN))$")
_StrictResolver.add_implicit_resolver("tag:yaml.org,2002:int", _INT12, list("-+0123456789"))
_StrictResolver.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT12, list("-+0123456789."))


def yaml12_int(text: str) -> int:
    """A YAML 1.2 core int: decimal (leading zeros allowed: 010 is ten), 0o octal, 0x hexadecimal."""
    if text.startswith("0o"):
        return int(text[2:], 8)
    if text.startswith("0x"):
        return int(text[2:], 16)
    if not _INT12.match(text):
        raise ValueError(f"not a YAML 1.2 integer: {text!r}")
    return int(text, 10)


def yaml12_float(text: str) -> float:
    """A YAML 1.2 core float: decimal with an optional exponent, .inf, -.inf, .nan."""
    if not _FLOAT12.match(text):
        raise ValueError(f"not a YAML 1.2 float: {text!r}")
    low = text.lower()
    if low.endswith(".inf"):
        return float("-inf") if low.startswith("-") else float("inf")
    if low == ".nan":
        return float("nan")
    return float(text)


class _Yaml12Constructor(yaml.constructor.SafeConstructor):
    """SafeConstructor with YAML 1.2 ints and floats (an explicit !!int or !!float tag too)."""

    def construct_yaml_int(self, node):
        return yaml12_int(self.construct_scalar(node))

    def construct_yaml_float(self, node):
        return yaml12_float(self.construct_scalar(node))


_Yaml12Constructor.add_constructor("tag:yaml.org,2002:int", _Yaml12Constructor.construct_yaml_int)
_Yaml12Constructor.add_constructor("tag:yaml.org,2002:float", _Yaml12Constructor.construct_yaml_float)


_RESOLVED: dict[str, str] = {}
_base_resolve = _StrictResolver.resolve


def _cached_resolve(self, kind, value, implicit):
    """Plain scalars resolve by their text alone (no path resolvers here): memoise it."""
    if kind is yaml.ScalarNode and implicit[0]:
        tag = _RESOLVED.get(value)
        if tag is None:
            tag = _base_resolve(self, kind, value, implicit)
            if len(_RESOLVED) < 200_000:
                _RESOLVED[value] = tag
        return tag
    return _base_resolve(self, kind, value, implicit)


_StrictResolver.resolve = _cached_resolve


class _StrictLoader(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser,
                    yaml.composer.Composer, _Yaml12Constructor, _StrictResolver):
    def __init__(self, stream):
        yaml.reader.Reader.__init__(self, stream)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        yaml.composer.Composer.__init__(self)
        _Yaml12Constructor.__init__(self)
        _StrictResolver.__init__(self)


try:  # libyaml's C parser is ~15x faster; the strict resolver and constructor are the same
    from yaml._yaml import CParser as _CParser

    class _CStrictLoader(_CParser, _Yaml12Constructor, _StrictResolver):
        def __init__(self, stream):
            _CParser.__init__(self, stream)
            _Yaml12Constructor.__init__(self)
            _StrictResolver.__init__(self)

    _Loader = _CStrictLoader
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    _Loader = _StrictLoader


@dataclass
class Positions:
    """Source positions of a loaded document, keyed by path."""

    path: str
    values: dict[tuple, tuple[int, int]] = field(default_factory=dict)
    keys: dict[tuple, tuple[int, int]] = field(default_factory=dict)
    _blob: bytes | None = None       # positions from the parse cache, decoded on first use

    def _decode(self) -> None:
        if self._blob is not None:
            self.values, self.keys = marshal.loads(self._blob)
            self._blob = None

    def value(self, loc: tuple) -> tuple[int, int]:
        """Position of the value at ``loc``, or of its nearest ancestor."""
        self._decode()
        loc = tuple(loc)
        while loc and loc not in self.values:
            loc = loc[:-1]
        return self.values.get(loc, (1, 1))

    def key(self, loc: tuple) -> tuple[int, int]:
        """Position of the key of the mapping entry at ``loc`` (falls back to the value)."""
        self._decode()
        loc = tuple(loc)
        return self.keys.get(loc) or self.value(loc)

    def origin(self, loc: tuple) -> str:
        """The file the value at ``loc`` was written in (a layered document's values come from two)."""
        return self.path


@dataclass
class Layered(Positions):
    """Positions of a document made of two (a dialect's file over its language's, moue.kb.load.layers):
    every path keeps the line and column of the file it came from, and that file's name."""

    origins: dict[tuple, str] = field(default_factory=dict)

    def origin(self, loc: tuple) -> str:
        loc = tuple(loc)
        while loc and loc not in self.origins:
            loc = loc[:-1]
        return self.origins.get(loc, self.path)


@dataclass
class Document:
    """A loaded YAML file: plain data (dicts, lists, scalars) plus positions."""

    path: str
    data: Any
    pos: Positions
    text: str
    digest: str = ""      # content hash (the parse cache key)
    derived: str = ""     # for a table computed when the KB loads: how (moue.kb.load.derived)


def _mark(node) -> tuple[int, int]:
    return node.start_mark.line + 1, node.start_mark.column + 1


_STR, _INT, _FLOAT = "tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float"
_BOOL, _NULL = "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null"
_PLAIN_TAGS = frozenset({_STR, _INT, _FLOAT, _BOOL, _NULL, "tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"})


def _scalar(loader, n):
    """Fast path for the common scalar tags; the SafeConstructor for the rest (0x1F, .inf, ...)."""
    tag, value = n.tag, n.value
    if tag == _STR:
        return value
    try:
        if tag == _FLOAT:
            return float(value)                  # (what yaml12_float gives for the resolver's texts)
        if tag == _INT and value.isdigit():
            return int(value)
    except ValueError:
        pass
    if tag == _BOOL:
        return value.lower() == "true"
    if tag == _NULL:
        return None
    try:
        return loader.construct_object(n)    # 0x1F, 0o17, .inf, -5 and the other spellings of the plain types
    except (yaml.YAMLError, ValueError) as exc:
        raise ValueError(f"cannot read the value {n.value!r}: {exc}") from None


MAX_NODES = 2_000_000       # values in one KB file (the largest shipped table has about 60,000)
MAX_ALIASES = 10_000        # alias uses in one file


MAX_DEPTH = 200             # levels of nesting (the shipped files use fewer than 10)


class _Bomb(Exception):
    def __init__(self, node, why: str | None = None):
        self.node, self.why = node, why


_DEEP_BLOCK = re.compile(r"^[ \t\-?:]{%d,}" % (2 * MAX_DEPTH), re.M)


def _check_nesting(text: str, path: str) -> None:
    """Refuse a document nested deeper than MAX_DEPTH before the parser sees it: libyaml's composer
    recurses on the C stack and a 100,000-deep document crashes the process (seen here, PyYAML 6)."""
    import numpy as np
    raw = np.frombuffer(text.encode("utf-8", "surrogatepass"), dtype=np.uint8)
    step = (np.isin(raw, (0x5B, 0x7B)).astype(np.int32) - np.isin(raw, (0x5D, 0x7D)).astype(np.int32))
    depth = np.cumsum(step) if len(step) else step
    deep = bool(len(depth) and depth.max() > MAX_DEPTH)
    block = _DEEP_BLOCK.search(text)
    if deep or block:
        at = int(np.argmax(depth > MAX_DEPTH)) if deep else block.start()
        raise MoueError(Problem(path, *line_col(text, at), "KB001", f"the values nest more than {MAX_DEPTH} levels deep"))


def load_text(text: str, path: str, collect: list | None = None) -> Document:
    """Parse ``text`` strictly; raise :class:`MoueError` (KB001/KB002) with every problem found.

    With ``collect``, problems that leave a usable document (duplicate keys: the first value is kept)
    are appended to it instead, and the document is returned."""
    pos = Positions(path)
    _check_nesting(text, path)
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        msg = exc.problem or str(exc)
        if exc.context:
            msg = f"{exc.context}: {msg}"
        raise MoueError(Problem(path, line, col, "KB001", f"YAML syntax error: {msg}")) from None
    except yaml.YAMLError as exc:  # reader errors (bad characters)
        raise MoueError(Problem(path, NOWHERE, 0, "KB001", f"YAML syntax error: {exc}")) from None
    finally:
        loader.dispose()
    problems: list[Problem] = []
    seen: set[int] = set()
    count = [0, 0]                  # nodes built, alias reuses

    building: set[int] = set()       # the nodes being built now (an alias back to one is a cycle)

    def build(n, loc: tuple):
        # YAML aliases share nodes: expanding them is bounded, so an alias bomb is an error, not 5 GB;
        # an alias inside its own anchor (a: &a [*a]) and very deep nesting are errors, not a RecursionError
        if id(n) in building:
            raise _Bomb(n, "a YAML alias refers to the value that contains it (a cycle); write the data out")
        if len(loc) > MAX_DEPTH:
            raise _Bomb(n, f"the values nest more than {MAX_DEPTH} levels deep")
        count[0] += 1
        if id(n) in seen and not isinstance(n, yaml.ScalarNode):
            count[1] += 1
        seen.add(id(n))
        if count[1] > MAX_ALIASES or count[0] > MAX_NODES:
            raise _Bomb(n)
        pos.values[loc] = _mark(n)
        if n.tag not in _PLAIN_TAGS:
            problems.append(Problem(path, *_mark(n), "KB001", f"unsupported YAML tag '{n.tag}' (plain data only)"))
            return None
        if isinstance(n, (yaml.MappingNode, yaml.SequenceNode)):
            building.add(id(n))
            try:
                return build_collection(n, loc)
            finally:
                building.discard(id(n))
        return build_scalar(n)

    def build_collection(n, loc: tuple):
        if isinstance(n, yaml.MappingNode):
            out: dict = {}
            for knode, vnode in n.value:
                if not isinstance(knode, yaml.ScalarNode):
                    problems.append(Problem(path, *_mark(knode), "KB001", "a mapping key must be a plain scalar"))
                    continue
                if knode.tag == "tag:yaml.org,2002:merge":
                    problems.append(Problem(path, *_mark(knode), "KB001", "merge keys ('<<') are not supported"))
                    continue
                if knode.tag not in _PLAIN_TAGS:
                    problems.append(Problem(path, *_mark(knode), "KB001", f"unsupported YAML tag '{knode.tag}' "
                                            "(plain data only)"))
                    continue
                key = knode.value      # keys are text: 1: and true: stay the text the user wrote
                if key in out:
                    first = pos.keys[loc + (key,)]
                    problems.append(Problem(path, *_mark(knode), "KB002",
                                            f"duplicate key '{key}' (first defined at line {first[0]})"))
                    continue
                pos.keys[loc + (key,)] = _mark(knode)
                out[key] = build(vnode, loc + (key,))
            return out
        return [build(item, loc + (i,)) for i, item in enumerate(n.value)]

    def build_scalar(n):
        try:
            value = _scalar(loader, n)
        except ValueError as exc:
            problems.append(Problem(path, *_mark(n), "KB001", str(exc)))
            return None
        if isinstance(value, float) and not math.isfinite(value):
            problems.append(Problem(path, *_mark(n), "KB012", f"{n.value} is not a finite number"))
            return None
        return value

    try:
        data = build(node, ()) if node is not None else None
    except _Bomb as bomb:
        raise MoueError(Problem(path, *_mark(bomb.node), "KB001", bomb.why or f"the document expands to more "
                                f"than {MAX_NODES:,} values or {MAX_ALIASES:,} alias uses (YAML aliases); "
                                "write the data out")) from None
    if problems and collect is None:
        raise MoueError(problems)
    if collect is not None:
        collect.extend(problems)
    return Document(path, data, pos, text)


# Parse cache: a file's plain data and positions depend only on its bytes, so they are cached by content
# hash (marshal: plain data only, nothing executable), in memory and in MOUE_CACHE_DIR (default
# ~/.cache/moue; set it to "" to disable). Validation always runs on the cached data.
from moue.cachedir import CACHE_VERSION, digest, read_value, write_value  # noqa: E402,F401
_MEMORY: dict[str, tuple[bytes, bytes]] = {}


def _cached(key: str):
    if key in _MEMORY:
        return _MEMORY[key]
    try:
        data_blob, pos_blob = read_value("yaml", key)
    except (ValueError, TypeError):
        return None                        # none, or a damaged entry: parsed again and stored anew
    _MEMORY[key] = (data_blob, pos_blob)
    return data_blob, pos_blob


def _store(key: str, doc: Document) -> None:
    entry = (marshal.dumps(doc.data), marshal.dumps((doc.pos.values, doc.pos.keys)))
    _MEMORY[key] = entry
    write_value("yaml", key, entry)


def load_file(path: Path, display: str | None = None, collect: list | None = None) -> Document:
    """Read and parse a YAML file; an unreadable file is KB003."""
    shown = display or str(path)
    from moue.limits import MAX_YAML_BYTES, read_bounded
    try:
        raw = read_bounded(path, shown, "KB003", MAX_YAML_BYTES, "MOUE_MAX_YAML_MB", "KB file")
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise MoueError(Problem(shown, NOWHERE, 0, "KB003", "file not found")) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MoueError(Problem(shown, NOWHERE, 0, "KB003", f"cannot read file: {exc}")) from None
    key = digest(raw)
    hit = _cached(key)
    if hit is not None:
        return Document(shown, marshal.loads(hit[0]), Positions(shown, _blob=hit[1]), text, key)
    problems: list[Problem] = []
    doc = load_text(text, shown, problems if collect is not None else None)
    if problems:
        collect.extend(problems)
    else:
        _store(key, doc)
        doc.digest = key
    return doc
