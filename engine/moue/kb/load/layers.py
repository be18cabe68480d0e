"""Dialects (issue 33 item 14): a language folder whose manifest says `extends: LANG` states only what differs
from LANG. Its manifest and each YAML file it names for a role its language also has (speech, symbols,
coarticulation, consonant groups, correlation) lie over the language's own file of that role; what it
does not name (files, viseme tables, the lexicon) is the language's, so a later fix to the language
reaches the dialect. docs/new-language.md#8-dialects.

Over, for the data of two documents (`overlay`): a mapping merges key by key (the dialect's value wins,
mappings recursively); a list whose items all carry an `id` merges by id (an item with a known id
replaces that item where it stands, a new one is added at the end, or before the item its
`insert_before: ID` names: rules are tried in order); any other value is the dialect's.
A top-level `remove: [ID, ...]` takes items out of the id lists by id. The merged document keeps, for
every value, the line, column and file it was written in (yamlload.Layered), so an error is located in
the dialect's file when the dialect wrote the value and in the language's when it is inherited.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import PurePosixPath
from typing import Any

from moue.errors import Problem
from moue.kb.load.yamlload import Document, Layered

REMOVE = "remove"
INSERT_BEFORE = "insert_before"     # a new item's place in an id list (rules are tried in order)


def _bare(item: dict) -> dict:
    return {k: v for k, v in item.items() if k != INSERT_BEFORE} if INSERT_BEFORE in item else item


def _id_list(x) -> bool:
    return isinstance(x, list) and bool(x) and all(isinstance(i, dict) and isinstance(i.get("id"), str) for i in x)


def overlay(base: Document, top: Document, problems: list[Problem], rebase=None) -> Document:
    """``top`` over ``base`` (see the module's docstring): a document named as ``top``. ``rebase``: a function
    (path, value) -> value applied to every inherited scalar (the manifest's file paths, relative to the
    language's folder, become relative to the dialect's)."""
    base.pos._decode()
    top.pos._decode()
    pos = Layered(top.path)
    removed = set()
    if isinstance(top.data, dict) and isinstance(top.data.get(REMOVE), list):
        removed = {x for x in top.data[REMOVE] if isinstance(x, str)}
    seen_removed: set[str] = set()

    def take(doc: Document, src: tuple, dst: tuple) -> None:
        n = len(src)
        for table, out in ((doc.pos.values, pos.values), (doc.pos.keys, pos.keys)):
            for p, v in table.items():
                if p[:n] == src:
                    out[dst + p[n:]] = v
        pos.origins[dst] = doc.path

    def _shift(dst: tuple, at: int) -> None:
        n = len(dst)
        for table in (pos.values, pos.keys, pos.origins):
            moved = {}
            for p in list(table):
                if len(p) > n and p[:n] == dst and isinstance(p[n], int) and p[n] >= at:
                    moved[dst + (p[n] + 1,) + p[n + 1:]] = table.pop(p)
            table.update(moved)

    def inherit(value, src: tuple, dst: tuple):
        take(base, src, dst)
        if rebase is None:
            return value
        return _map_scalars(value, dst, rebase)

    def merge(b: Any, t: Any, bp: tuple, tp: tuple, dst: tuple):
        if isinstance(b, dict) and isinstance(t, dict):
            take(top, tp, dst)                           # the mapping itself: where the dialect wrote it
            out = {}
            for k, v in b.items():
                if k not in t:
                    out[k] = inherit(v, bp + (k,), dst + (k,))
            for k, v in t.items():
                if not dst and k == REMOVE:
                    continue
                out[k] = merge(b[k], v, bp + (k,), tp + (k,), dst + (k,)) if k in b else _own(v, tp + (k,), dst + (k,))
            return out
        if _id_list(b) and (_id_list(t) or t == []):
            take(top, tp, dst)
            mine = {item["id"]: j for j, item in enumerate(t)}
            out, used = [], set()
            for j, item in enumerate(b):
                if item["id"] in removed:
                    seen_removed.add(item["id"])
                    continue
                if item["id"] in mine:
                    k = mine[item["id"]]
                    used.add(k)
                    out.append(_own(t[k], tp + (k,), dst + (len(out),)))
                else:
                    out.append(inherit(item, bp + (j,), dst + (len(out),)))
            for k, item in enumerate(t):
                if k in used:
                    continue
                where = item.get(INSERT_BEFORE)
                if where is None:
                    out.append(_own(_bare(item), tp + (k,), dst + (len(out),)))
                    continue
                at = next((i for i, x in enumerate(out) if x.get("id") == where), None)
                if at is None:
                    line, col = top.pos.value(tp + (k, INSERT_BEFORE))
                    problems.append(Problem(top.path, line, col, "KB033", f"{INSERT_BEFORE}: no rule '{where}' "
                                            f"in {base.path} (or in this file) to insert before"))
                    at = len(out)
                out.insert(at, None)
                out[at] = _bare(item)
                _shift(dst, at)                          # the items after it move one place down
                take(top, tp + (k,), dst + (at,))
            return out
        return _own(t, tp, dst)

    def _own(v, src: tuple, dst: tuple):
        take(top, src, dst)
        if _id_list(v) and removed:
            kept = []
            for k, item in enumerate(v):
                if item["id"] in removed:
                    seen_removed.add(item["id"])
                    continue
                take(top, src + (k,), dst + (len(kept),))
                kept.append(item)
            return kept
        return v

    data = merge(base.data, top.data, (), (), ())
    for k, rid in enumerate(top.data.get(REMOVE, []) if isinstance(top.data, dict) else []):
        if isinstance(rid, str) and rid not in seen_removed:
            line, col = top.pos.value((REMOVE, k))
            problems.append(Problem(top.path, line, col, "KB033", f"remove: no rule '{rid}' in {base.path} to remove"))
    digest = hashlib.sha256(f"{base.digest}\0{top.digest}\0overlay".encode()).hexdigest()
    return Document(top.path, data, pos, top.text, digest)


def _map_scalars(value, path: tuple, fn):
    if isinstance(value, dict):
        return {k: _map_scalars(v, path + (k,), fn) for k, v in value.items()}
    if isinstance(value, list):
        return [_map_scalars(v, path + (i,), fn) for i, v in enumerate(value)]
    return fn(path, value)


def file_rebase(parent_dir: str, child_dir: str):
    """The manifest's inherited `files` paths (relative to the language's folder) made relative to the
    dialect's folder (rules/fi/speech.yaml seen from rules/fi-savo: ../fi/speech.yaml)."""
    def fn(path: tuple, value):
        if path and path[0] == "files" and isinstance(value, str):
            full = PurePosixPath(parent_dir) / value
            return os.path.relpath(str(full), child_dir).replace(os.sep, "/")
        return value
    return fn


def over_language(name: str, raw: dict, docs: dict, problems: list) -> None:
    """The manifest of dialect ``name`` (raw: language folder -> its manifest as written), over the manifest
    of the language it extends (already merged when that is a dialect too), into ``docs``. Once per
    dialect; a language that extends nothing is left as it is."""
    doc = raw[name]
    data = doc.data if isinstance(doc.data, dict) else {}
    parent = data.get("extends")
    if not isinstance(parent, str) or isinstance(docs.get(doc.path), Document) and docs[doc.path] is not doc:
        return
    chain, cur = [name], parent
    while isinstance(cur, str) and cur in raw and cur not in chain:
        chain.append(cur)
        nxt = raw[cur].data.get("extends") if isinstance(raw[cur].data, dict) else None
        cur = nxt if isinstance(nxt, str) else None
    line, col = doc.pos.value(("extends",))
    if isinstance(cur, str) and cur in chain:
        problems.append(Problem(doc.path, line, col, "KB033", "extends: a loop (" + " -> ".join(chain + [cur]) + ")"))
        return
    if parent not in raw:
        from moue.errors import did_you_mean
        problems.append(Problem(doc.path, line, col, "KB033", f"extends: no language '{parent}' in this knowledge base"
                                + did_you_mean(parent, [k for k in raw if k != name])))
        return
    for key in ("id", "name"):
        if key not in data:
            problems.append(Problem(doc.path, 1, 1, "KB011", f"missing required key '{key}': a dialect names itself "
                                    f"(the rest it may take from '{parent}')"))
    base = docs.get(raw[parent].path, raw[parent])
    child_dir = str(PurePosixPath(doc.path).parent)
    parent_dir = str(PurePosixPath(base.path).parent)
    docs[doc.path] = overlay(base, doc, problems, rebase=file_rebase(parent_dir, child_dir))
