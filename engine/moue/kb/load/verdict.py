"""A `moue validate` verdict, remembered: the same knowledge-base files checked by the same moue give
the same problems, so validating an unchanged KB again prints them from the cache (issue 32: a warm
`moue validate` in well under a second instead of 3 s).

The entry's name is a digest of everything the verdict depends on: moue's version and the bytes of
every module of the package (the checks, the golden-case reader and the engine they use), the KB's
folder, the limit variables (MOUE_MAX_*), and the name and bytes of every file under the KB's
rules/, expressions/ and visemes/ (its YAML, lexicons, golden cases, the sources of its computed
tables). Any edit, addition or removal is another name, so a miss: the KB is validated again. Only the
verdict of a valid KB (warnings, no error) is kept, and a KB holding a symlink or a file that is not a
regular file is never remembered (the validation has things to say about those).
"""

from __future__ import annotations

import hashlib
import os
import stat
from pathlib import Path
from typing import Optional

from moue import __version__
from moue.cachedir import code_digest, read_value, write_value
from moue.errors import Problem

VERSION = "moue-verdict-1"
FOLDERS = ("rules", "expressions", "visemes")


def _code_digest() -> str:
    pkg = Path(__file__).resolve().parents[2]            # moue/: every module of the package
    return code_digest(p for p in sorted(pkg.rglob("*.py")) if "__pycache__" not in p.parts)


def _tree_digest(root: Path) -> Optional[str]:
    """The digest of every file's name and bytes under the KB's folders, or None when one is a symlink
    or not a regular file."""
    h = hashlib.sha256()
    for folder in FOLDERS:
        base = root / folder
        if not base.is_dir() or base.is_symlink():
            return None
        for dirpath, dirnames, filenames in os.walk(base):
            dirnames.sort()
            if any(os.path.islink(os.path.join(dirpath, d)) for d in dirnames):
                return None
            for name in sorted(filenames):
                path = os.path.join(dirpath, name)
                st = os.lstat(path)
                if not stat.S_ISREG(st.st_mode):
                    return None
                with open(path, "rb") as f:
                    data = f.read()
                h.update(os.path.relpath(path, root).encode("utf-8", "surrogateescape") + b"\0"
                         + str(len(data)).encode() + b"\0" + data)
    return h.hexdigest()


def _name(root: Path) -> Optional[str]:
    tree = _tree_digest(root)
    if tree is None:
        return None
    limits = sorted((k, v) for k, v in os.environ.items() if k.startswith("MOUE_MAX_"))
    key = f"{VERSION}\0{__version__}\0{_code_digest()}\0{root}\0{limits}\0{tree}"
    return "verdict-" + hashlib.sha256(key.encode("utf-8", "surrogateescape")).hexdigest()


def remembered(root: Path) -> Optional[tuple[list[Problem], str]]:
    """(problems, the validation's tables line) of an unchanged KB validated before, or None."""
    try:
        name = _name(root)
    except OSError:
        return None
    got = read_value("kb", name) if name is not None else None
    try:
        problems, tables = got
        return [Problem(*p) for p in problems], tables
    except (ValueError, TypeError):
        return None                                 # none, or a damaged entry: validate again


def remember(root: Path, problems: list[Problem], tables: str) -> None:
    """Keep the verdict of a valid KB (no error among ``problems``)."""
    if any(p.severity == "error" for p in problems):
        return
    try:
        name = _name(root)
    except OSError:
        return
    if name is not None:
        write_value("kb", name, ([(p.path, p.line, p.col, p.code, p.message) for p in problems], tables))
