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


_FIELDS = {"vowels": ("apex", "middle", "offset"), "consonants": ("apex",)}     # the values a rule changes


_COLUMNS: dict[tuple[int, str], tuple] = {}


def _neutral_columns(neutral, section: str) -> tuple[list, dict]:
    """(rows, {field: array}) of a neutral table's section, once per table (its six emotions share it)."""
    import numpy as np
    hit = _COLUMNS.get((id(neutral), section))
    if hit is not None and hit[0] is neutral:
        return hit[1], hit[2]
    table = getattr(neutral, section)
    rows = [(s, ctx) for s in sorted(table) for ctx in sorted(table[s])]
    cells = [getattr(table[s][ctx], p) for s, ctx in rows for p in ORDER]
    shape = (len(rows), len(ORDER))
    cols = {f: np.array([getattr(t, f) for t in cells], dtype=float).reshape(shape) for f in _FIELDS[section]
            if f != "offset"}
    if "offset" in _FIELDS[section]:
        cols["offset"] = np.array([np.nan if t.offset is None else t.offset for t in cells], dtype=float).reshape(shape)
    cols["time"] = np.array([t.time for t in cells], dtype=float).reshape(shape)
    if len(_COLUMNS) > 64:
        _COLUMNS.clear()
    _COLUMNS[(id(neutral), section)] = (neutral, rows, cols)
    return rows, cols


def _derived_columns(neutral, spec, sym: LangSymbols, classes: dict) -> dict:
    """The rules of one emotion applied to a neutral table, section by section, all targets at once:
    section -> (rows [(symbol, context)] in sorted order, {field: array rows x parameters} (a vowel's
    missing offset is NaN), the rule ids per row and parameter ("" for none)). Rules apply in order,
    each to every value of its parameters (positive values only when ``positive_only``): the same
    arithmetic, value by value, as x * scale + add in Python."""
    import numpy as np
    out = {}
    for section, fields in _FIELDS.items():
        table = getattr(neutral, section)
        rows, base = _neutral_columns(neutral, section)
        cols = {f: c.copy() for f, c in base.items()}
        n = len(rows)
        bits = np.zeros((n, len(ORDER)), dtype=np.int64 if len(spec.rules) < 63 else object)   # the rules
        #                                                              that changed each value, as bits
        symbol_of = [s for s, _ in rows]
        for ri, r in enumerate(spec.rules):
            hit = {s: _matches(r.when, s, sym, classes) for s in table}
            mask = np.array([hit[s] for s in symbol_of], dtype=bool)
            if not mask.any():
                continue
            for pname, ch in r.params.items():
                pi = ORDER.index(pname)
                for f in fields:
                    x = cols[f][:, pi]
                    sel = mask & (x > 0) if ch.positive_only else mask.copy()
                    if f == "offset":
                        sel &= ~np.isnan(x)
                    x[sel] = x[sel] * ch.scale + ch.add
                bits[mask, pi] |= 1 << ri
        label = {m: ",".join(r.id for ri, r in enumerate(spec.rules) if m >> ri & 1) for m in np.unique(bits).tolist()}
        out[section] = (rows, cols, [[label[m] for m in row] for row in bits.tolist()])
    return out


def derived_sections(root: Path, lang: str, only: list[str] | None = None, neutral: VisemeTable | None = None,
                     derivation: Derivation | None = None, rounded: bool = False) -> dict:
    """emotion -> (header lines, provenance, sections, fallbacks) of each table rules/derive-emotions.yaml
    derives from the language's neutral table (``neutral``: that table, when the caller has it).
    ``rounded``: the sections' numbers as a parse of the written table gives them (6 significant
    digits, moue.kb.tools.tablewriter.fmt), the form of a table derived when the KB loads."""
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
        sections: dict = {}
        for section, (rows, cols, ids) in _derived_columns(neutral, spec, sym, lk.manifest.classes).items():
            sections[section] = _section(section, rows, cols, ids, rounded)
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


def _section(section: str, rows: list, cols: dict, ids: list, rounded: bool) -> dict:
    """{symbol: {context: {param: {apex, [middle], [offset], time, [rule]}}}} of one section's columns."""
    from moue.kb.tools.tablewriter import rounded as round6
    arrays = {f: (round6(c) if rounded else c).ravel().tolist() for f, c in cols.items()}
    A, T = arrays["apex"], arrays["time"]
    M, O = arrays.get("middle"), arrays.get("offset")
    vowels = section == "vowels"
    out: dict = {}
    k = 0
    for (s, ctx), row_ids in zip(rows, ids):
        res = {}
        for p, rid in zip(ORDER, row_ids):
            if not vowels:
                values = {"apex": A[k], "time": T[k]}
            elif O[k] != O[k]:                 # NaN: no offset value
                values = {"apex": A[k], "middle": M[k], "time": T[k]}
            else:
                values = {"apex": A[k], "middle": M[k], "offset": O[k], "time": T[k]}
            if rid:
                values["rule"] = rid.strip('"') if rounded else rid
            res[p] = values
            k += 1
        out.setdefault(s, {})[ctx] = res
    return out


def _origin(table) -> str:
    """What a table is, from its own provenance: 'measured: Greta LipData.xml' for the Italian one,
    'derived: visemes/it/neutral.yaml' for a mapped one (a derived table never says measured)."""
    prov = table.provenance
    return f"{prov.kind}: {prov.source.split(' (')[0]}".replace('"', "'")
