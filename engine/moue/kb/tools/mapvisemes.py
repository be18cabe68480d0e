"""``moue kb map-visemes``: build a language's neutral viseme table from another language's measured
one, by the declared phoneme-to-phoneme mapping of rules/<lang>/<viseme_map file> (the path Greta uses
for non-Italian voices, docs/sources.md#greta-new-language, with the adjustments of §7.3)."""

from __future__ import annotations

from pathlib import Path

from moue.errors import NOWHERE, MoueError, Problem
from moue.kb.tools.derive import _load, _origin
from moue.kb.load import default_kb_dir, load_manifest_only, neutral_table
from moue.kb.model.lang import VisemeMap
from moue.kb.model.lips import VisemeTable
from moue.kb.model.symbols import PAUSE, LangSymbols
from moue.kb.tools.tablewriter import ORDER, render_table, write_tables
from moue.kb.check.lang import fallbacks_of, resolve, resolve_context


def _adjust(values: dict, spec) -> dict:
    for p, keys in values.items():
        for k in ("apex", "middle", "offset"):
            if k in keys:
                keys[k] = keys[k] * spec.scale.get(p, 1.0) + spec.add.get(p, 0.0)
    return values


def map_visemes(root: Path | None, lang: str, out_dir: Path | None = None) -> Path:
    """Write the mapped neutral table of ``lang`` (moue kb map-visemes --write): a table on disk takes
    the place of the one mapped when the KB loads."""
    root = Path(root) if root is not None else default_kb_dir()
    lk = load_manifest_only(root, lang)
    header, _, sections = mapped_sections(root, lang)
    out = Path(out_dir or (root / neutral_table(root, lk)).parent) / "neutral.yaml"
    write_tables({out: render_table(header, lang, "neutral", sections)})
    return out


def mapped_sections(root: Path, lang: str) -> tuple[list[str], dict, dict]:
    """(header lines, provenance, sections) of the neutral table of ``lang`` built by its viseme map
    from the source language's neutral table."""
    lk = load_manifest_only(root, lang)
    rel = lk.manifest.files.viseme_map
    if rel is None:
        raise MoueError(Problem(lk.manifest_path, NOWHERE, 0, "KB003", f"language '{lang}' declares no files.viseme_map"))
    map_rel = (Path("rules") / lang / rel).as_posix()
    vm: VisemeMap = _load(root, map_rel, VisemeMap)
    src_lk = load_manifest_only(root, vm.source_language)
    src_rel = neutral_table(root, src_lk)
    from moue.kb.load.derived import table_model
    src: VisemeTable = table_model(root, vm.source_language, "neutral")
    src_sym = LangSymbols.of(src_lk.manifest)
    fb = fallbacks_of(src_lk, src)
    sym = LangSymbols.of(lk.manifest)
    vowel_ctx = {c: s for c, s in vm.contexts.items() if c != PAUSE and sym.type_of(sym.parse(c)[0]) == "vowel"}
    cons_ctx = {c: s for c, s in vm.contexts.items() if c not in vowel_ctx}
    sections: dict = {"vowels": {}, "consonants": {}}
    for v, spec in vm.vowels.items():
        key = resolve(src, "vowel", spec.source, src_sym, fb)
        second = resolve(src, "vowel", spec.to, src_sym, fb) if spec.to else None
        entry = sections["vowels"].setdefault(v, {})
        for ctx, sctx in cons_ctx.items():
            t = src.vowels[key][resolve_context(src.vowels[key], sctx, fb)]
            values = {}
            for p in ORDER:
                x = getattr(t, p)
                values[p] = {"apex": x.apex, "middle": x.middle, "time": x.time}
                if second is not None:
                    y = getattr(src.vowels[second][resolve_context(src.vowels[second], sctx, fb)], p)
                    values[p]["offset"] = y.apex
            entry[ctx] = _adjust(values, spec)
    for c, spec in vm.consonants.items():
        key = resolve(src, "consonant", spec.source, src_sym, fb)
        entry = sections["consonants"].setdefault(c, {})
        for ctx, sctx in vowel_ctx.items():
            t = src.consonants[key][resolve_context(src.consonants[key], sctx, fb)]
            entry[ctx] = _adjust({p: {"apex": getattr(t, p).apex, "time": getattr(t, p).time} for p in ORDER}, spec)
    prov = {"kind": "derived", "source": f"{src_rel} ({_origin(src)})",
            "rule": f"phoneme-to-phoneme mapping and adjustments of {map_rel}",
            "notes": "Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."}
    header = [
        f"# Viseme targets (neutral) of '{lang}', BUILT from the {src.provenance.kind} {vm.source_language} table by",
        f"# the mapping of {map_rel}: moue builds it when the KB loads; this file, written by",
        f"# `moue kb map-visemes --lang {lang} --write`, takes its place (delete it to map again).",
        "provenance:",
        "  kind: derived",
        f"  source: \"{prov['source']}\"",
        f"  rule: \"{prov['rule']}\"",
        f"  notes: \"{prov['notes']}\"",
    ]
    return header, prov, sections
