"""``moue kb derive-emotions``: derive emotional viseme tables from a language's neutral table by the
rules of rules/derive-emotions.yaml. Each written value carries the ids of the rules that changed it."""

from __future__ import annotations

from pathlib import Path

from moue.errors import NOWHERE, MoueError
from moue.kb.load import load_manifest_only, neutral_table
from moue.kb.model.match import matches
from moue.kb.model.lips import Derivation, VisemeTable
from moue.kb.load.schema_errors import validate_doc
from moue.kb.model.symbols import LangSymbols
from moue.kb.tools.tablewriter import ORDER, render_table, write_tables
from moue.kb.load.yamlload import load_file


def _load(root: Path, rel: str, model):
    doc = load_file(root / rel, rel)
    m, errs = validate_doc(doc, model)
    if errs:
        raise MoueError(errs)
    return m


def _matches(when, symbol: str, sym: LangSymbols, classes: dict) -> bool:
    base, stressed = sym.parse(symbol)
    return matches(when, base, stressed, sym, classes)


def derive(root: Path, lang: str, out_dir: Path, only: list[str] | None = None) -> list[Path]:
    """Write the derived emotional tables of ``lang`` into ``out_dir`` (moue kb derive-emotions --write):
    a table on disk takes the place of the one derived when the KB loads."""
    from moue.kb.load import default_kb_dir
    root = Path(root) if root is not None else default_kb_dir()
    tables: dict[Path, str] = {}
    for emotion, (header, prov, sections, fallbacks) in derived_sections(root, lang, only).items():
        tables[Path(out_dir) / f"{emotion}.yaml"] = render_table(header, lang, emotion, sections, fallbacks)
    return write_tables(tables)


def derived_sections(root: Path, lang: str, only: list[str] | None = None, neutral: VisemeTable | None = None,
                     derivation: Derivation | None = None) -> dict:
    """emotion -> (header lines, provenance, sections, fallbacks) of each table rules/derive-emotions.yaml
    derives from the language's neutral table (``neutral``: that table, when the caller has it)."""
    lk = load_manifest_only(root, lang)
    sym = LangSymbols.of(lk.manifest)
    neutral_path = neutral_table(root, lk)
    if neutral is None:
        from moue.kb.load.derived import table_model
        neutral = table_model(root, lang, "neutral")
    if derivation is None:
        derivation = _load(root, "rules/derive-emotions.yaml", Derivation)
    unknown = [e for e in (only or []) if e not in derivation.emotions]
    if unknown:
        from moue.errors import Problem, did_you_mean
        raise MoueError(Problem("--emotion", NOWHERE, 0, "IN010", f"rules/derive-emotions.yaml derives no emotion "
                                f"'{unknown[0]}' (it derives {', '.join(derivation.emotions)})"
                                f"{did_you_mean(unknown[0], derivation.emotions)}"), exit_code=2)
    out: dict = {}
    for emotion, spec in derivation.emotions.items():
        if only and emotion not in only:
            continue
        sections: dict = {"vowels": {}, "consonants": {}}
        for section in ("vowels", "consonants"):
            for s, contexts in getattr(neutral, section).items():
                rules = [r for r in spec.rules if _matches(r.when, s, sym, lk.manifest.classes)]
                entry = sections[section].setdefault(s, {})
                for ctx, targets in contexts.items():
                    res = {}
                    for p in ORDER:
                        t = getattr(targets, p)
                        values = {"apex": t.apex}
                        if section == "vowels":
                            values["middle"] = t.middle
                            if t.offset is not None:
                                values["offset"] = t.offset
                        ids = []
                        for r in rules:
                            ch = r.params.get(p)
                            if ch is None:
                                continue
                            for k in list(values):
                                x = values[k]
                                if ch.positive_only and x <= 0:
                                    continue
                                values[k] = x * ch.scale + ch.add
                            ids.append(r.id)
                        values["time"] = t.time
                        if ids:
                            values["rule"] = ",".join(ids)
                        res[p] = values
                    entry[ctx] = res
        prov = {"kind": "derived",
                "source": f"{neutral_path} ({_origin(neutral)}) transformed by rules/derive-emotions.yaml",
                "rule": f"moue kb derive-emotions --lang {lang}: rules " + ", ".join(r.id for r in spec.rules),
                "notes": "Directions from published findings (docs/sources.md#padova-emotions); magnitudes proposed. Greta data: "
                         "LGPL-3.0 / GPL-3.0, keep the attribution."}
        header = [
            f"# Viseme targets ({emotion}), DERIVED from {Path(neutral_path).name} by `moue kb derive-emotions`",
            "# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).",
            "# moue derives this table when the KB loads; this file, written by --write, takes its place",
            "# (delete it to derive again).",
            "provenance:",
            *(f"  {k}: \"{v}\"" if k != "kind" else f"  {k}: {v}" for k, v in prov.items()),
        ]
        out[emotion] = (header, prov, sections, neutral.fallbacks)
    return out


def _origin(table) -> str:
    """What a table is, from its own provenance: 'measured: Greta LipData.xml' for the Italian one,
    'derived: visemes/it/neutral.yaml' for a mapped one (a derived table never says measured)."""
    prov = table.provenance
    return f"{prov.kind}: {prov.source.split(' (')[0]}".replace('"', "'")
