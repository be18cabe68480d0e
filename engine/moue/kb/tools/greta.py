"""``moue kb import-greta``: convert Greta's LipData.xml into a moue viseme table (neutral.yaml).

LipData.xml (isir/greta, bin/BehaviorRealizer/LipModel/) stores, for each vowel, its target in each
consonant context (apex, middle, apextime) and for each consonant its target in each vowel context
(apex, apextime). Parameters are renamed to the paper's names (§6): ULO->ULH, LLO->LLH, ULP->UP,
LLP->LP. Symbols are renamed through the language's ``symbols.yaml`` alphabet ``greta`` (e.g. SS->S)
and symbols outside the language's inventory are dropped (and listed in the header).
"""

from __future__ import annotations

from pathlib import Path

from lxml import etree

from moue.errors import NOWHERE, MoueError, Problem, did_you_mean
from moue.kb.model.symbols import PAUSE, LangSymbols
from moue.kb.tools.tablewriter import render_table, write_tables

PARAM_NAMES = {"ULO": "ULH", "LLO": "LLH", "JAW": "JAW", "LW": "LW", "ULP": "UP", "LLP": "LP", "CR": "CR"}
def _safe_parse(path: Path):
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)
    try:
        return etree.parse(str(path), parser)
    except OSError as exc:
        raise MoueError(Problem(str(path), NOWHERE, 0, "IN001", f"cannot read file: {exc}"), exit_code=2) from None
    except etree.XMLSyntaxError as exc:
        line, col = exc.position
        raise MoueError(Problem(str(path), line, col, "IN006", f"malformed XML: {exc.msg}")) from None


def _num(el, attr, path):
    try:
        value = float(el.get(attr))
        if not abs(value) <= 1000:           # mm and segment fractions; inf, nan and 1e300 are no data
            raise ValueError(value)
        return value
    except (TypeError, ValueError):
        raise MoueError(Problem(str(path), el.sourceline or 1, 1, "IN002",
                                f"<{el.tag} name={el.get('name')!r}> needs a number within +-1000 for "
                                f"'{attr}'")) from None


def import_greta(xml_path: Path, lang_kb, out_dir: Path, emotion: str = "neutral") -> tuple[Path, list[str]]:
    """Write ``out_dir/<emotion>.yaml``; return its path and the dropped symbols."""
    from moue.kb.model.names import RECORDED_EMOTIONS
    if emotion not in RECORDED_EMOTIONS:                 # a file name inside out_dir, never a path
        raise MoueError(Problem("--emotion", NOWHERE, 0, "IN010", f"unknown emotion {emotion!r}; a viseme table is "
                                f"one of {', '.join(RECORDED_EMOTIONS)}" + did_you_mean(emotion, RECORDED_EMOTIONS)),
                        exit_code=2)
    tree = _safe_parse(xml_path)
    sym = LangSymbols.of(lang_kb.manifest)
    rename: dict[str, str] = {}
    if lang_kb.symbols and "greta" in lang_kb.symbols.alphabets:
        rename = {k: v for k, v in lang_kb.symbols.alphabets["greta"].map.items() if isinstance(v, str)}

    def named(el) -> str:
        raw = el.get("name")
        if raw is None:
            raise MoueError(Problem(str(xml_path), el.sourceline or 1, 1, "IN002", f"<{el.tag}> needs a name"))
        return raw

    def name(raw: str) -> str | None:
        if raw == "pause":
            return PAUSE
        s = rename.get(raw, raw)
        return s if sym.parse(s) is not None else None

    dropped: set[str] = set()
    sections: dict[str, dict] = {"vowels": {}, "consonants": {}}
    for kind, inner in (("vowel", "consonant"), ("consonant", "vowel")):
        for el in tree.getroot().findall(kind):
            s = name(named(el))
            if s == PAUSE:
                continue  # the rest position (all zeros) is implicit in moue
            if s is None or sym.type_of(sym.parse(s)[0]) != kind:
                dropped.add(el.get("name"))
                continue
            entry = sections[kind + "s"].setdefault(s, {})
            for ctx_el in el.findall(inner):
                ctx = name(named(ctx_el))
                if ctx is None:
                    dropped.add(ctx_el.get("name"))
                    continue
                if ctx != PAUSE:
                    ctx = sym.parse(ctx)[0]
                targets = {}
                for t in ctx_el.findall("target"):
                    p = PARAM_NAMES.get(named(t))
                    if p is None:
                        raise MoueError(Problem(str(xml_path), t.sourceline or 1, 1, "IN002",
                                                f"unknown parameter '{t.get('name')}'"))
                    values = {"apex": _num(t, "apex", xml_path)}
                    if kind == "vowel":
                        values["middle"] = _num(t, "middle", xml_path)
                    values["time"] = _num(t, "apextime", xml_path)
                    targets[p] = values
                missing = [q for q in PARAM_NAMES.values() if q not in targets]
                if missing:
                    raise MoueError(Problem(str(xml_path), ctx_el.sourceline or 1, 1, "IN002", f"<{ctx_el.tag} "
                                            f"name={ctx_el.get('name')!r}> of <{el.tag} name={el.get('name')!r}> "
                                            f"has no target for {', '.join(missing)} (a context gives all seven)"))
                entry[ctx] = targets
    header = [
        f"# Viseme targets ({emotion}), imported from {xml_path.name} by `moue kb import-greta`.",
        "# Do not edit by hand: re-run the importer (see README). Values in mm, times as segment fractions.",
        f"# Dropped (not in the '{lang_kb.id}' inventory): {', '.join(sorted(dropped)) or 'none'}.",
        "provenance:",
        "  kind: measured",
        "  source: \"Greta LipData.xml (isir/greta bin/BehaviorRealizer/LipModel/LipData.xml): targets from ELITE "
        "optoelectronic recordings of Italian 'VCV triphones (Padova; Magno Caldognetto et al.), the data of "
        "Bevacqua & Pelachaud 2004 (paper §6)\"",
        "  rule: \"moue kb import-greta LipData.xml --lang " + lang_kb.id + "; parameters renamed ULO->ULH LLO->LLH "
        "ULP->UP LLP->LP; symbols renamed by symbols.yaml alphabet 'greta'\"",
        "  notes: \"Greta project, LGPL-3.0 / GPL-3.0; keep this attribution with any values derived from it.\"",
    ]
    for section in sections.values():            # a phoneme with no context of targets is not imported
        for k in [k for k, v in section.items() if not any(v.values())]:
            del section[k]
    kept = sum(len(v) for v in sections.values())
    if kept == 0:       # nothing importable: the table on disk stays as it is
        raise MoueError(Problem(str(xml_path), NOWHERE, 0, "IN002", f"no viseme of the '{lang_kb.id}' inventory found "
                                "(expected Greta's LipData.xml: <vowel>/<consonant> elements with <target>s); "
                                "nothing written"))
    out = Path(out_dir) / f"{emotion}.yaml"
    write_tables({out: render_table(header, lang_kb.id, emotion, sections)})
    return out, sorted(dropped)
