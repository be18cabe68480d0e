"""W108: every source a KB file cites can be followed (issue 32 item 6).

A `source:`, `rule:` or `notes:` text may cite the paper, a standard or a dataset by its reference,
a project document (`docs/sources.md#greta-correlation`: the file must exist, among moue's documents
or in the KB folder's own docs/, and hold that section),
or a file of the KB (`rules/derive-emotions.yaml`, `visemes/it/neutral.yaml`: it must exist, on disk
or computed). A `.md` document named without its folder is not one a user can open,
so it is flagged too (a bare `notes.md`).
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

CITED_KEYS = ("source", "rule", "notes")
PROJECT_FILE = re.compile(r"(?<![\w/.-])((?:docs|rules|expressions|visemes|schemas)/[\w./-]*?[\w-]\.(?:md|yaml|tsv|json))"
                          r"(?:#([\w-]+))?")
BARE_DOC = re.compile(r"(?<![\w/.-])([\w-]+\.md)\b")


def slug(heading: str) -> str:
    """A heading's anchor as Markdown renderers make it: lower case, punctuation dropped, spaces -> -."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


@lru_cache(maxsize=16)
def _anchors(path: Path, mtime: float) -> frozenset:
    lines = path.read_text(encoding="utf-8").splitlines()
    return frozenset(slug(line.lstrip("#")) for line in lines if line.startswith("#"))


def anchors(path: Path) -> frozenset:
    return _anchors(path, path.stat().st_mtime)


def problems_of(text: str, kb_root: Path, known: set, docs: Path) -> list[str]:
    """What in ``text`` names a document or file that does not exist (one message each)."""
    out = []
    for m in PROJECT_FILE.finditer(text):
        name, anchor = m.group(1), m.group(2)
        if name.startswith("docs/"):
            doc = docs / name[len("docs/"):]
            if not doc.is_file() and (kb_root / name).is_file():
                doc = kb_root / name                     # a workspace's own document
            if not doc.is_file():
                out.append(f"cites {name}, which is not a document of the project (moue docs lists them)")
            elif anchor is not None and anchor not in anchors(doc):
                out.append(f"cites {name}#{anchor}, but {name} has no section '{anchor}'")
        elif name not in known and not (kb_root / name).is_file():
            out.append(f"cites {name}, which is not a file of this knowledge base")
    rest = PROJECT_FILE.sub("", text)
    for m in BARE_DOC.finditer(rest):
        out.append(f"cites {m.group(1)}, which names no document of the project: cite a primary source or "
                   "docs/NAME.md#SECTION")
    return out


def lint_sources(ck) -> None:
    from moue.kb.load.kbase import docs_dir
    kb, docs = ck.kb, docs_dir()
    known = set(kb.docs)
    for rel in sorted(kb.docs):
        doc = kb.docs[rel]
        if doc.derived:
            continue                     # a computed table: its provenance is written by the derivation
        data = doc.data
        if not isinstance(data, (dict, list)):
            continue
        if kb.kinds.get(rel) == "visemes" or "/visemes/" in f"/{rel}":
            # a table cites its sources in its provenance; the thousands of targets cite nothing
            data = {"provenance": data.get("provenance")} if isinstance(data, dict) else []
        stack = [((), data)]
        while stack:
            loc, node = stack.pop()
            items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
            for k, v in items:
                if isinstance(v, (dict, list)):
                    stack.append((loc + (k,), v))
                elif k in CITED_KEYS and isinstance(v, str):
                    for msg in problems_of(v, kb.root, known, docs):
                        ck.add(rel, loc + (k,), "W108", f"{k}: {msg}")
