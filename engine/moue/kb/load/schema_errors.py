"""Turn pydantic validation errors into located problems (KB010 unknown key, KB011 missing, KB012 value).

A pydantic ``loc`` is a path through the data, interleaved with labels of union members
('list[str]', 'When', ...). We walk the loc against the raw YAML data to drop those labels, keep only
the errors of the union branch that matches the type the user wrote, and look the path up in the
document's position tree (the YAML loader's line and column of every node).
"""

from __future__ import annotations

import types
import typing
from typing import Any

from pydantic import BaseModel, ValidationError

from moue.errors import Problem, did_you_mean
from moue.kb.load.yamlload import Document

_SCALAR_LABELS = {"str": str, "int": int, "float": (int, float), "bool": bool, "none": type(None)}


def _compatible(label: str, value: Any) -> bool:
    base = label.split("[", 1)[0]
    if base in ("list", "tuple", "set"):
        return isinstance(value, list)
    if base in ("dict",):
        return isinstance(value, dict)
    if base in _SCALAR_LABELS:
        return isinstance(value, _SCALAR_LABELS[base]) and not (base != "bool" and isinstance(value, bool))
    if base.startswith("literal") or base.startswith("function"):
        return True
    return isinstance(value, dict)  # a model name


def _walk(loc: tuple, data: Any) -> tuple[tuple, bool, list[str]]:
    """(data path, compatible-with-the-input, labels dropped)."""
    path: list = []
    cur = data
    labels: list[str] = []
    for part in loc:
        if isinstance(cur, dict) and isinstance(part, str) and part in cur:
            path.append(part)
            cur = cur[part]
        elif isinstance(cur, list) and isinstance(part, int) and 0 <= part < len(cur):
            path.append(part)
            cur = cur[part]
        elif isinstance(part, str) and part.startswith("[key]"):
            continue
        elif isinstance(part, str) and (part[:1].isupper() or "[" in part or part in _SCALAR_LABELS
                                        or part.startswith(("literal", "function", "union"))):
            labels.append(part)
            if not _compatible(part, cur):
                return tuple(path), False, labels
        else:
            path.append(part)  # a missing key: stays in the path (the parent has the position)
            cur = None
    return tuple(path), True, labels


def _fields_at(model: type, path: tuple) -> list[str]:
    """Field names (aliases) of the model found at ``path`` below ``model``, for did-you-mean."""
    tp: Any = model
    for part in path:
        tp = _descend(tp, part)
        if tp is None:
            return []
    tp = _unwrap_model(tp)
    if tp is None:
        return []
    return [f.alias or name for name, f in tp.model_fields.items()]


def _unwrap_model(tp: Any):
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return tp
    for arg in typing.get_args(tp):
        found = _unwrap_model(arg)
        if found is not None:
            return found
    return None


def _descend(tp: Any, part: Any):
    origin = typing.get_origin(tp)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        for name, f in tp.model_fields.items():
            if part in (name, f.alias):
                return f.annotation
        return None
    if origin in (list, tuple):
        return typing.get_args(tp)[0]
    if origin is dict:
        return typing.get_args(tp)[1]
    if origin in (typing.Union, types.UnionType):
        for arg in typing.get_args(tp):
            found = _descend(arg, part)
            if found is not None:
                return found
    return None


def _dotted(path: tuple) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def validate_doc(doc: Document, model: type[BaseModel], prefix: tuple = ()):
    """Validate a document against its model: (model instance or None, problems).

    ``prefix``: where the document sits in its file, for the dotted paths of messages."""
    try:
        return model.model_validate(doc.data), []
    except ValidationError as exc:
        errors = exc.errors(include_url=False)
    problems: dict[tuple, Problem] = {}
    unmatched: dict[tuple, list[str]] = {}
    for err in errors:
        loc = tuple(err["loc"])
        if err["type"] == "missing":  # the last part is the missing field's name, never a union label
            path, ok, labels = _walk(loc[:-1], doc.data)
            path = path + (loc[-1],)
        else:
            path, ok, labels = _walk(loc, doc.data)
        if not ok:
            unmatched.setdefault(path, []).append(labels[-1])
            continue
        kind = err["type"]
        if kind == "extra_forbidden":
            key = path[-1]
            line, col = doc.pos.key(path)
            where = _dotted(prefix + path[:-1])
            msg = f"unknown key '{key}' in {where}" + did_you_mean(key, _fields_at(model, path[:-1]))
            code = "KB010"
        elif kind == "missing":
            line, col = doc.pos.value(path[:-1])
            msg = f"missing required key '{path[-1]}' in {_dotted(prefix + path[:-1])}"
            code = "KB011"
        else:
            line, col = doc.pos.value(path)
            got = err.get("input")
            shown = f", got {_excerpt(got)}" if not isinstance(got, (dict, list)) else ""
            if not path:        # not even the shape of the file: quote none of it (issue 29, SEC7)
                shown = f", got {_KIND_OF.get(type(got), 'a value')} (a file of this kind is a mapping of keys)"
            text = err["msg"].removeprefix("Value error, ")      # a validator's own sentence, as written
            msg = f"{_dotted(prefix + path)}: {text}{shown}"
            code = "KB012"
        problems.setdefault((path, code), Problem(doc.pos.origin(path), line, col, code, msg))
    covered = {p for p, _ in problems}
    for path, labels in unmatched.items():
        if path in covered:
            continue
        line, col = doc.pos.value(path)
        kinds = " or ".join(sorted(set(labels)))
        problems[(path, "KB012")] = Problem(doc.pos.origin(path), line, col, "KB012",
                                            f"{_dotted(prefix + path)}: expected {kinds}")
    return None, sorted(problems.values())


_KIND_OF = {str: "text", int: "a number", float: "a number", bool: "a boolean", list: "a list",
            type(None): "an empty document"}


def _excerpt(value, limit: int = 40) -> str:
    """A short, escaped quote of a wrong value (never a whole file's text)."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit - 5] + "...'"
