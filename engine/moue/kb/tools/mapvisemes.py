"""``moue kb map-visemes``: build a language's neutral viseme table from another language's measured
one, by the declared phoneme-to-phoneme mapping of rules/<lang>/<viseme_map file> (the path Greta uses
for non-Italian voices, phonetics.md §7.2, with the adjustments of §7.3)."""

from __future__ import annotations

from pathlib import Path

from moue.errors import MoueError, Problem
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
    root = Path(root) if root is not None else default_kb_dir()
    lk = load_manifest_only(root, lang)
    rel = lk.manifest.files.viseme_map
    if rel is None:
        raise MoueError(Problem(lk.manifest_path, 1, 1, "KB003", f"language '{lang}' declares no files.viseme_map"))
    map_rel = (Path("rules") / lang / rel).as_posix()
    vm: VisemeMap = _load(root, map_rel, VisemeMap)
    src_lk = load_manifest_only(root, vm.source_language)
    src_rel = neutral_table(root, src_lk)
    src: VisemeTable = _load(root, src_rel, VisemeTable)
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
    out_dir = out_dir or (root / neutral_table(root, lk)).parent
    header = [
        f"# Viseme targets (neutral) of '{lang}', BUILT from the {src.provenance.kind} {vm.source_language} table by",
        f"# `moue kb map-visemes --lang {lang}` with the mapping of {map_rel}. Do not edit by hand.",
        "provenance:",
        "  kind: derived",
        f"  source: \"{src_rel} ({_origin(src)})\"",
        f"  rule: \"phoneme-to-phoneme mapping and adjustments of {map_rel}\"",
        "  notes: \"Greta data: LGPL-3.0 / GPL-3.0, keep the attribution.\"",
    ]
    out = Path(out_dir) / "neutral.yaml"
    write_tables({out: render_table(header, lang, "neutral", sections)})
    return out
