"""``moue kb new LANG --from SRC -o DIR``: a complete, valid language skeleton to edit.

The new language starts as a copy of SRC's files (comments kept) with its own id, rule ids and a header
in every file saying what the file is for and what to change. If DIR is not yet a knowledge base, the
language-independent files (pipeline, emotions, qualifiers, expressions, schemas) are copied too, so
`moue validate DIR` passes as written; from there the user edits and follows the located messages.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Optional

from moue.errors import MoueError, Problem
from moue.kb.load import TOP_FILES, default_kb_dir, load_manifest_only

GUIDE = {
    "language": ["The manifest: phone set (stress mark, pause symbol), the phoneme inventory, the classes",
                 "that rules use, and the files that make the language. Change the phonemes to your",
                 "language's phone set (the symbols of your timing source: Festival, your aligner), then fix",
                 "what `moue validate` reports."],
    "coarticulation": ["The vowel influence hierarchy (paper §8) and the parameters each vowel characterises.",
                       "List every vowel of your inventory in the hierarchy, strongest (most rounded) first."],
    "consonant-groups": ["Which consonants act on which vowel parameters (paper §8). Keep the classes you",
                         "declared in the manifest; each group names a class."],
    "correlation": ["Correlation rules: lip compression for closures, thinning when the lips spread (paper §8).",
                    "These are physiology and usually carry over; check the class names."],
    "speech": ["The built-in text -> timed phonemes model: rewrite rules from letters to phones, stress,",
               "lexicon, durations. Rewrite it for your orthography, or delete it from the manifest's",
               "files and take timing from Festival (--speech festival) or a TextGrid (--timing)."],
    "lexicon-import": ["How `moue kb import-lexicon` turns an IPA pronunciation dictionary (gruut's lexicon.db,",
                       "a WikiPron TSV) into your files.lexicon. The source language's lexicon is not copied:",
                       "import your own, then add `lexicon: lexicon.tsv` to the manifest's files."],
    "symbols": ["How other alphabets (IPA, ARPAbet, ...) map to your phone set, for timing files."],
    "visemes": ["Viseme targets COPIED from the source language as a starting point. Replace them with",
                "measurements (a table in mm, or `moue kb import-greta`), or build them from the source",
                "language by a declared mapping (files.viseme_map, `moue kb map-visemes`)."],
}


def _header(kind: str, lang: str, source: str) -> str:
    lines = [f"# SCAFFOLD of '{lang}' (moue kb new {lang} --from {source}): EDIT THIS FILE."]
    lines += [f"# {line}" for line in GUIDE[kind]]
    return "\n".join(lines) + "\n"


def _with_header(text: str, header: str) -> str:
    first, _, rest = text.partition("\n")
    if first.startswith("# yaml-language-server:"):
        return first + "\n" + header + rest
    return header + text


def scaffold(root: Optional[Path], source: str, lang: str, name: Optional[str], out: Path) -> list[Path]:
    root = Path(root) if root is not None else default_kb_dir()
    if not re.fullmatch(r"[a-z]{2,3}(-[A-Za-z0-9]{2,8})*", lang):
        raise MoueError(Problem("moue kb new", 1, 1, "IN010", f"'{lang}' is not a language id (BCP-47, e.g. 'fr', "
                                "'pt-BR')"), exit_code=2)
    out = Path(out)
    if (out / "rules" / lang).exists():
        raise MoueError(Problem(str(out / "rules" / lang), 1, 1, "IN010", "already exists; choose another "
                                "language id or folder"), exit_code=2)
    src = load_manifest_only(root, source)
    written: list[Path] = []
    if not (out / "rules" / "pipeline.yaml").is_file():
        for rel in list(TOP_FILES):
            (out / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(root / rel, out / rel)
            written.append(out / rel)
        if (root / "schemas").is_dir():
            shutil.copytree(root / "schemas", out / "schemas", dirs_exist_ok=True)
    src_dir = root / "rules" / source
    dst_dir = out / "rules" / lang
    dst_dir.mkdir(parents=True)
    rule_prefix = re.compile(rf"\bid: {re.escape(source)}\.")
    manifest = (src_dir / "language.yaml").read_text(encoding="utf-8")
    manifest = re.sub(r'(?m)^id: .*$', f'id: "{lang}"', manifest, count=1)
    manifest = re.sub(r'(?m)^name: .*$', f"name: {name or lang}", manifest, count=1)
    manifest = re.sub(r"(?m)^  (viseme_map|lexicon): .*\n", "", manifest)
    manifest = re.sub(rf"\.\./\.\./visemes/{re.escape(source)}/", f"../../visemes/{lang}/", manifest)
    files = src.manifest.files
    (dst_dir / "language.yaml").write_text(_with_header(manifest, _header("language", lang, source)), encoding="utf-8")
    written.append(dst_dir / "language.yaml")
    for role, kind in (("coarticulation", "coarticulation"), ("consonant_groups", "consonant-groups"),
                       ("correlation", "correlation"), ("speech", "speech"), ("symbols", "symbols"),
                       ("lexicon_import", "lexicon-import")):
        rel = getattr(files, role)
        if rel is None:
            continue
        text = (src_dir / rel).read_text(encoding="utf-8")
        text = rule_prefix.sub(f"id: {lang}.", text)
        (dst_dir / rel).write_text(_with_header(text, _header(kind, lang, source)), encoding="utf-8")
        written.append(dst_dir / rel)
    vis = out / "visemes" / lang
    vis.mkdir(parents=True, exist_ok=True)
    for emo, rel in files.visemes.items():
        text = (src_dir / rel).read_text(encoding="utf-8")
        text = re.sub(r'(?m)^language: .*$', f'language: "{lang}"', text, count=1)
        text = re.sub(r"(?m)^  kind: (measured|published)$", "  kind: derived", text, count=1)
        text = re.sub(r'(?m)^  rule: (.*)$', f'  rule: "copied from {source} by moue kb new as a starting point"', text,
                      count=1)
        (vis / f"{emo}.yaml").write_text(_with_header(text, _header("visemes", lang, source)), encoding="utf-8")
        written.append(vis / f"{emo}.yaml")
    return written
