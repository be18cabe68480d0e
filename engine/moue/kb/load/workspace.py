"""Where a command's knowledge base is (docs/workspace.md), and `moue init`, which makes an editable one.

The KB of a command is, in order: ``--kb DIR``; else ``$MOUE_KB``; else the nearest workspace manifest
(``moue.yaml``) from the current folder upward, taken only from a folder that is safe (``unsafe``);
else the KB shipped with moue, which is read-only when moue is installed (the commands that write KB
files refuse to write into it). ``--kb shipped``, ``MOUE_KB=shipped`` or an empty ``MOUE_KB=`` stop the
search and take the shipped KB.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean

MANIFEST = "moue.yaml"
FORMAT = 1


def installed_kb() -> Optional[Path]:
    """The KB inside the installed package (moue/_kb), when moue runs from a wheel; None in a checkout."""
    shipped = Path(__file__).resolve().parents[2] / "_kb"        # moue/_kb
    return shipped if (shipped / "rules").is_dir() else None


def inside_installed(path: Path) -> bool:
    kb = installed_kb()
    if kb is None:
        return False
    try:
        Path(os.path.realpath(path)).relative_to(kb)
        return True
    except ValueError:
        return False


SHIPPED = "shipped"          # `--kb shipped`, `MOUE_KB=shipped` (or `MOUE_KB=`): the shipped KB, no search


def unsafe(folder: Path) -> Optional[str]:
    """Why a workspace in ``folder`` must not be taken on its own (None when it may): as git refuses a
    repository another user owns, moue takes a ``moue.yaml`` only from a folder owned by the user (or by
    root) that no one else can write, and only when the manifest itself is the same (issue 29: a
    ``moue.yaml`` dropped into a shared /tmp changed every result below it)."""
    import stat
    me = os.geteuid()
    for what, path in (("folder", folder), ("file", folder / MANIFEST)):
        st = os.stat(path)
        if st.st_uid not in (me, 0):
            return f"the {what} {path} belongs to another user"
        if st.st_mode & stat.S_IWOTH:
            return f"the {what} {path} can be written by every user"
    return None


def find_manifest(start: Path, warn=None) -> Optional[Path]:
    """The nearest safe ``moue.yaml`` from ``start`` upward; an unsafe one is skipped, with ``warn(text)``."""
    for d in [start, *start.parents]:
        if (d / MANIFEST).is_file():
            why = unsafe(d)
            if why is None:
                return d / MANIFEST
            if warn is not None:
                warn(f"moue: ignoring the workspace {d / MANIFEST}: {why}; give --kb {d} to use it anyway, or "
                     f"--kb {SHIPPED} for the shipped knowledge base")
    return None


def read_manifest(path: Path) -> dict:
    """The workspace manifest: format, languages, default_language (strict: unknown keys are errors)."""
    from moue.kb.load.yamlload import load_file
    doc = load_file(path, str(path))
    data = doc.data if isinstance(doc.data, dict) else None
    if data is None:
        raise MoueError(Problem(str(path), NOWHERE, 0, "KB012", "a workspace manifest is a mapping: format, languages, "
                                "default_language"))
    for key in data:
        if key not in ("format", "languages", "default_language"):
            line, col = doc.pos.key((key,))
            raise MoueError(Problem(str(path), line, col, "KB010", f"unknown key '{key}'"
                                    + did_you_mean(key, ("format", "languages", "default_language"))))
    if data.get("format") != FORMAT:
        line, col = doc.pos.value(("format",)) if "format" in data else (1, 1)
        raise MoueError(Problem(str(path), line, col, "KB012", f"format must be {FORMAT} (this moue reads "
                                f"workspace format {FORMAT}), got {data.get('format')!r}"))
    return data


def discover(explicit: Optional[Path], option: str = "--kb") -> tuple[Optional[Path], str, Optional[dict]]:
    """(KB folder or None for the shipped one, how it was found, the workspace manifest or None)."""
    if explicit is not None and str(explicit) == SHIPPED:
        explicit, shipped = None, True
    else:
        shipped = explicit is None and os.environ.get("MOUE_KB") in ("", SHIPPED)
    if shipped:
        return _shipped()
    if explicit is not None:
        if not Path(explicit).exists():
            raise MoueError(Problem(option, NOWHERE, 0, "IN001", f"the folder '{explicit}' does not exist"), exit_code=2)
        manifest = Path(explicit) / MANIFEST
        how = f"--kb {explicit}" if option == "--kb" else str(explicit)
        return Path(explicit), how, read_manifest(manifest) if manifest.is_file() else None
    env = os.environ.get("MOUE_KB")
    if env:
        if not Path(env).is_dir():
            raise MoueError(Problem("$MOUE_KB", NOWHERE, 0, "IN001", f"the folder '{env}' does not exist"), exit_code=2)
        manifest = Path(env) / MANIFEST
        return Path(env), f"$MOUE_KB ({env})", read_manifest(manifest) if manifest.is_file() else None
    import sys
    found = find_manifest(Path.cwd(), warn=lambda text: print(text, file=sys.stderr))
    if found is not None:
        return found.parent, f"the workspace {found.parent} ({MANIFEST})", read_manifest(found)
    return _shipped()


def _shipped() -> tuple[Optional[Path], str, None]:
    if installed_kb() is None:
        from moue.kb.load.kbase import default_kb_dir
        return None, f"the knowledge base of this moue checkout ({default_kb_dir()})", None
    return None, "the knowledge base shipped with moue (read-only: `moue init DIR` makes an editable copy)", None


def shipped_examples() -> Optional[Path]:
    """The example documents: moue/_examples in a wheel, the repository's examples/ in a checkout."""
    pkg = Path(__file__).resolve().parents[2]
    for d in (pkg / "_examples", pkg.parent.parent / "examples"):
        if d.is_dir():
            return d
    return None


def init(target: Path, langs: Optional[list[str]], force: bool = False) -> list[Path]:
    """Copy the shipped KB (or the chosen languages of it) into ``target`` with a manifest, editor
    settings and the schemas; all files together, or none."""
    import json
    from moue.io.atomic import refuse_existing, write_all
    from moue.kb.load.kbase import TOP_FILES, default_kb_dir
    src = default_kb_dir()
    available = sorted(p.parent.name for p in (src / "rules").glob("*/language.yaml"))
    chosen = langs or available
    for lang in chosen:
        if lang not in available:
            raise MoueError(Problem("--lang", NOWHERE, 0, "KB030", f"unknown language '{lang}'; the shipped languages are "
                                    f"{', '.join(available)}" + did_you_mean(lang, available)), exit_code=2)
    # the shipped default language stays the default of a copy that has it (not the first by name, which
    # read Italian documents with Czech rules)
    default = "it" if "it" in chosen else chosen[0]
    plan: dict[Path, bytes | str] = {}
    for rel in TOP_FILES:
        plan[target / rel] = (src / rel).read_bytes()
    folders = [src / "schemas", src / "expressions" / "styles"] + [src / top / lang for lang in chosen for top in ("rules", "visemes")]
    for folder in folders:
        for f in sorted(folder.rglob("*")):
            if f.is_file() and "__pycache__" not in f.parts:
                plan[target / f.relative_to(src)] = f.read_bytes()
    examples = shipped_examples()        # the README's examples/anger.apml, aba.tsv, ...: its commands work here
    if examples is not None:
        for f in sorted(examples.glob("*")):
            if f.is_file():
                plan[target / "examples" / f.name] = f.read_bytes()
    plan[target / MANIFEST] = (
        "# moue workspace: the knowledge base moue commands use in this folder and below (docs/workspace.md).\n"
        "# Edit the YAML here; `moue validate` checks it, `moue test` runs its golden cases.\n"
        f"format: {FORMAT}\nlanguages: [{', '.join(chosen)}]\ndefault_language: {default}\n")
    settings = {"yaml.schemas": {}}
    from moue.kb.load import KINDS
    from moue.kb.load.kbase import LANGUAGE_FILE_KINDS
    for rel, kind in TOP_FILES.items():
        settings["yaml.schemas"].setdefault(f"./schemas/{kind}.schema.json", []).append(rel)
    for kind in sorted(set(LANGUAGE_FILE_KINDS.values()) | {"language"}):
        pattern = {"language": "language.yaml", "viseme-map": "visemes-from-*.yaml"}.get(kind, f"{kind}.yaml")
        settings["yaml.schemas"].setdefault(f"./schemas/{kind}.schema.json", []).append(f"rules/*/{pattern}")
    settings["yaml.schemas"]["./schemas/visemes.schema.json"] = ["visemes/*/*.yaml"]
    settings["yaml.schemas"]["./schemas/style.schema.json"] = ["expressions/styles/*.yaml"]
    assert set(Path(k).stem.replace(".schema", "") for k in settings["yaml.schemas"]) <= set(KINDS)
    plan[target / ".vscode" / "settings.json"] = json.dumps(settings, indent=2) + "\n"
    if not force:
        refuse_existing(target, plan, "", "choose an empty folder")
    return write_all(plan)
