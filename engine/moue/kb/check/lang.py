"""Cross-references and lints inside one language: manifest, coarticulation, groups, rules, tables."""

from __future__ import annotations

from moue.errors import did_you_mean
from moue.kb.model.names import RECORDED_EMOTIONS
from moue.kb.model.symbols import PAUSE, LangSymbols


def check_language(ck, lang: str) -> None:
    lk = ck.kb.languages[lang]
    m = lk.manifest
    mp = lk.manifest_path
    sym = LangSymbols.of(m)
    for cname, members in m.classes.items():
        for i, s in enumerate(members):
            ck.phoneme(mp, ("classes", cname, i), s, lang)
    if "neutral" not in m.files.visemes:
        ck.add(mp, ("files", "visemes"), "KB027", "files.visemes must name a 'neutral' table")
    for emo in m.files.visemes:
        if emo not in RECORDED_EMOTIONS:
            ck.add(mp, ("files", "visemes", emo), "KB025", f"unknown recorded emotion '{emo}'"
                   + did_you_mean(emo, RECORDED_EMOTIONS), key=True)
    if lk.coarticulation:
        _coarticulation(ck, lang, lk.files["coarticulation"], lk.coarticulation, sym)
    if lk.consonant_groups:
        path = lk.files["consonant_groups"]
        for i, _ in enumerate(lk.consonant_groups.groups):
            ck.match(path, ("groups", i, "consonants"), ck.raw(path, ("groups", i, "consonants")), lang)
    if lk.correlation:
        path = lk.files["correlation"]
        for i, rule in enumerate(lk.correlation.rules):
            ck.when_list(path, ("rules", i, "when"), lang)
            for k in (rule.fap_gain or {}):
                ck.fap(path, ("rules", i, "fap_gain", k), k)
    if lk.speech:
        from moue.kb.check.speech import check_speech
        check_speech(ck, lang, lk.files["speech"], lk.speech, sym)
    if ck.lexicons:
        from moue.kb.check.speech import check_lexicon
        check_lexicon(ck, lang, lk, sym)
    if lk.symbols:
        path = lk.files["symbols"]
        for alpha, amap in lk.symbols.alphabets.items():
            for k, v in amap.map.items():
                for j, s in enumerate(v if isinstance(v, list) else [v]):
                    if sym.parse(s) is None:
                        loc = ("alphabets", alpha, "map", k) + ((j,) if isinstance(v, list) else ())
                        ck.add(path, loc, "KB020", f"'{k}' maps to unknown phone '{s}'"
                               + did_you_mean(s, sym.spoken))
    if lk.viseme_map:
        _viseme_map(ck, lang, lk.files["viseme_map"], lk.viseme_map, sym)
    uncovered: dict[str, list[str]] = {}          # symbol -> the tables with neither targets nor a fallback
    for emo, table in lk.visemes.items():
        for s in _visemes(ck, lang, lk.viseme_paths[emo], emo, table, sym, fallbacks_of(lk, table)):
            uncovered.setdefault(s, []).append(lk.viseme_paths[emo])
    for s, tables in uncovered.items():
        # one root-cause error at the manifest, not one per generated table and context
        kind = sym.type_of(sym.parse(s)[0])
        other = "consonant" if kind == "vowel" else "vowel"
        shown = tables[0] + (f" and {len(tables) - 1} other table(s)" if len(tables) > 1 else "")
        contexts = len(getattr(lk.visemes["neutral"], other + "s")) if "neutral" in lk.visemes else 0
        ck.add(lk.manifest_path, ("viseme_fallbacks",) if "viseme_fallbacks" in ck.raw(lk.manifest_path, ())
               else ("files", "visemes"), "KB027",
               f"'{s}' has no {kind} targets in {shown} and no fallback; {contexts} {other}(s) miss it as a "
               f"context: add '{_yaml_key(s)}: <a measured {kind}>' under viseme_fallbacks"
               + (f", or give it an entry in {lk.files['viseme_map']} (the tables follow from the map when the KB "
                  "loads)" if lk.viseme_map else ""))
    known = set(sym.spoken) | {PAUSE}
    for k, v in m.viseme_fallbacks.items():
        if "*" in k or "*" in v:
            _pattern(ck, mp, k, v, sym, known)
            continue
        for value, key in ((k, True), (v, False)):
            if value not in known:
                ck.add(mp, ("viseme_fallbacks", k), "KB020", f"unknown symbol '{value}' in viseme_fallbacks"
                       + did_you_mean(value, sym.spoken), key=key)


def _yaml_key(s: str) -> str:
    """A symbol as a YAML key a user can paste: quoted when YAML would misread it (a:, 7, on, @)."""
    import json
    import re
    plain = re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", s) and s.lower() not in {"y", "n", "yes", "no", "on", "off",
                                                                          "true", "false", "null"}
    return s if plain else json.dumps(s, ensure_ascii=False)


def _pattern(ck, mp, k: str, v: str, sym, known) -> None:
    """A fallback pattern: one `*` each side, matching at least one symbol, each giving a known one."""
    loc = ("viseme_fallbacks", k)
    if k.count("*") != 1 or v.count("*") != 1:
        ck.add(mp, loc, "KB020", f"a fallback pattern has one '*' on each side ('*:': '*'), not '{k}': '{v}'",
               key=v.count("*") == 1)
        return
    hits = expand_patterns({k: v}, sym.spoken)
    if not hits:
        ck.add(mp, loc, "KB020", f"the pattern '{k}' matches no symbol of the language", key=True)
    for s, target in hits.items():
        if target not in known:
            ck.add(mp, loc, "KB020", f"the pattern '{k}' takes '{s}' to '{target}', which is not a symbol of the "
                   "language" + did_you_mean(target, sym.spoken))
            break


def _viseme_map(ck, lang, path, vm, sym: LangSymbols) -> None:
    src = ck.kb.languages.get(vm.source_language)
    if src is None and ck.kb.partial:
        return                         # the source language was not loaded (one-language load)
    if src is None:
        ck.add(path, ("source_language",), "KB030", f"unknown language '{vm.source_language}'"
               + did_you_mean(vm.source_language, ck.kb.languages))
        return
    ssym = LangSymbols.of(src.manifest)
    for kind, section in (("vowel", vm.vowels), ("consonant", vm.consonants)):
        for s, spec in section.items():
            parsed = sym.parse(s)
            if parsed is None or sym.type_of(parsed[0]) != kind:
                ck.add(path, (kind + "s", s), "KB020", f"'{s}' is not a {kind} of '{lang}'"
                       + did_you_mean(s, sym.spoken), key=True)
            for key in ("source", "to"):
                v = getattr(spec, key)
                if v is not None and ssym.parse(v) is None:
                    ck.add(path, (kind + "s", s, key), "KB020", f"'{v}' is not a phone of '{vm.source_language}'"
                           + did_you_mean(v, ssym.spoken))
    for ctx, sctx in vm.contexts.items():
        if ctx != PAUSE and sym.parse(ctx) is None:
            ck.add(path, ("contexts", ctx), "KB020", f"'{ctx}' is not a phone of '{lang}'", key=True)
        if sctx != PAUSE and ssym.parse(sctx) is None:
            ck.add(path, ("contexts", ctx), "KB020", f"'{sctx}' is not a phone of '{vm.source_language}'")


def _coarticulation(ck, lang, path, co, sym: LangSymbols) -> None:
    seen: set[str] = set()
    for i, level in enumerate(co.hierarchy):
        for j, v in enumerate(level):
            if v not in sym.vowels:
                ck.add(path, ("hierarchy", i, j), "KB020", f"'{v}' is not a vowel of '{lang}'"
                       + did_you_mean(v, sym.vowels))
            seen.add(v)
    for v in sym.vowels:
        if v not in seen:
            ck.add(path, ("hierarchy",), "KB020", f"vowel '{v}' is missing from the hierarchy")
    for v in co.characterises:
        if v not in sym.vowels:
            ck.add(path, ("characterises", v), "KB020", f"'{v}' is not a vowel of '{lang}'"
                   + did_you_mean(v, sym.vowels), key=True)
    if not co.both_characterise:
        ck.add(path, ("both_characterise",), "KB012", "both_characterise needs at least one degree")


def fallbacks_of(lk, table) -> dict[str, str]:
    """The fallbacks in force for a table: the manifest's, extended by the table's own, patterns
    expanded (a symbol named outright wins over a pattern that matches it)."""
    return expand_patterns({**lk.manifest.viseme_fallbacks, **table.fallbacks}, LangSymbols.of(lk.manifest).spoken)


def expand_patterns(fallbacks: dict[str, str], spoken) -> dict[str, str]:
    """{"*:": "*"} -> {"a:": "a", "e:": "e", ...} over the language's symbols (a pattern has one `*`)."""
    if not any("*" in k for k in fallbacks):
        return fallbacks
    out = {}
    for k, v in fallbacks.items():
        if "*" not in k:
            continue
        head, _, tail = k.partition("*")
        for s in spoken:
            if len(s) > len(head) + len(tail) and s.startswith(head) and s.endswith(tail):
                stem = s[len(head):len(s) - len(tail)]
                out.setdefault(s, v.replace("*", stem, 1))
    out.update({k: v for k, v in fallbacks.items() if "*" not in k})
    return out


def resolve(table, kind: str, symbol: str, sym: LangSymbols, fallbacks: dict, seen=None):
    """The symbol whose entries stand for ``symbol`` in a table section, following fallbacks; or None."""
    section = table.vowels if kind == "vowel" else table.consonants
    seen = seen or set()
    if symbol in section:
        return symbol
    if symbol in seen:
        return None
    seen.add(symbol)
    if symbol in fallbacks:
        return resolve(table, kind, fallbacks[symbol], sym, fallbacks, seen)
    base = sym.parse(symbol)
    if base and base[1] and base[0] in section:
        return base[0]
    return None


def resolve_context(entry: dict, ctx: str, fallbacks: dict, seen=None):
    seen = seen or set()
    if ctx in entry:
        return ctx
    if ctx in seen or ctx not in fallbacks:
        return None
    seen.add(ctx)
    return resolve_context(entry, fallbacks[ctx], fallbacks, seen)


def _visemes(ck, lang, path, emo, table, sym: LangSymbols, fallbacks: dict) -> list[str]:
    """Checks one table; returns the symbols it cannot cover (reported once by the caller)."""
    if table.language != lang and table.language not in ancestors(ck.kb, lang):
        ck.add(path, ("language",), "KB030", f"table is for language '{table.language}', named by '{lang}'")
    if table.emotion != emo:
        ck.add(path, ("emotion",), "KB025", f"table says emotion '{table.emotion}' but the manifest "
               f"names it as '{emo}'")
    known = set(sym.spoken) | {PAUSE}
    for k, v in table.fallbacks.items():
        for value, key in ((k, True), (v, False)):
            if value not in known:
                ck.add(path, ("fallbacks", k), "KB020", f"unknown symbol '{value}' in fallbacks"
                       + did_you_mean(value, known), key=key)
    for kind, section, ctx_ok in (("vowel", table.vowels, set(sym.consonants) | {PAUSE}),
                                  ("consonant", table.consonants, set(sym.vowels) | {PAUSE})):
        for s, contexts in section.items():
            parsed = sym.parse(s)
            if parsed is None or sym.type_of(parsed[0]) != kind:
                ck.add(path, (kind + "s", s), "KB020", f"'{s}' is not a {kind} of '{lang}'"
                       + did_you_mean(s, known), key=True)
            for c in contexts:
                if c not in ctx_ok:
                    ck.add(path, (kind + "s", s, c), "KB020", f"context '{c}' of '{s}' is not a "
                           f"{'consonant or pause' if kind == 'vowel' else 'vowel or pause'}"
                           + did_you_mean(c, ctx_ok), key=True)
    # Coverage: every spoken symbol resolves to an entry, and each entry covers every context.
    missing = []
    for s, (base, _) in sym.spoken.items():
        if base == PAUSE:
            continue
        kind = sym.type_of(base)
        if resolve(table, kind, s, sym, fallbacks) is None:
            missing.append(s)
    for kind, section, contexts in (("vowel", table.vowels, sym.consonants + [PAUSE]),
                                    ("consonant", table.consonants, sym.vowels + [PAUSE])):
        for s, entry in section.items():
            for c in contexts:
                if c == PAUSE and kind == "consonant":
                    continue  # a consonant next to a pause takes the other flank's vowel context
                if c in missing:
                    continue  # the root cause, reported once
                if resolve_context(entry, c, fallbacks) is None:
                    ck.add(path, (kind + "s", s), "KB027", f"'{s}' has no targets in context '{c}' "
                           "and no fallback declared")
    return missing


def lint_language(ck, lang: str) -> None:
    lk = ck.kb.languages[lang]
    ids: dict[str, tuple[str, tuple]] = {}
    rule_sets = []
    if lk.correlation:
        rule_sets.append((lk.files["correlation"], "rules", lk.correlation.rules))
    if lk.consonant_groups:
        rule_sets.append((lk.files["consonant_groups"], "groups", lk.consonant_groups.groups))
    if lk.speech:
        rule_sets.append((lk.files["speech"], "rules", lk.speech.rules))
    for path, key, rules in rule_sets:
        for i, rule in enumerate(rules):
            if rule.id in ids:
                first = ck.kb.origin(*ids[rule.id])
                ck.add(path, (key, i, "id"), "W102", f"duplicate rule id '{rule.id}' (first at {first})")
            else:
                ids[rule.id] = (path, (key, i, "id"))
    if lk.speech:
        path = lk.files["speech"]
        seen: dict[tuple, int] = {}
        for i, r in enumerate(lk.speech.rules):
            sig = (r.in_, tuple(r.before), tuple(r.after))
            bare = (r.in_, (), ())
            if sig in seen or bare in seen:
                j = seen.get(sig, seen.get(bare))
                ck.add(path, ("rules", i), "W103", f"rule '{r.id}' is shadowed by rule "
                       f"'{lk.speech.rules[j].id}' (same letters, and its contexts match whenever this one's do)")
            else:
                seen[sig] = i
    sym = LangSymbols.of(lk.manifest)
    mfb = lk.manifest.viseme_fallbacks
    by_manifest: list[str] = []
    for emo, table in lk.visemes.items():
        own = []
        fb = fallbacks_of(lk, table)
        for s in sym.spoken:
            base = sym.parse(s)[0]
            if base == PAUSE:
                continue
            kind = sym.type_of(base)
            section = table.vowels if kind == "vowel" else table.consonants
            if s not in section and s in fb:
                item = f"{s}->{resolve(table, kind, s, sym, fb)}"
                if s in table.fallbacks:
                    own.append(item)
                elif item not in by_manifest:
                    by_manifest.append(item)
        if own:
            ck.add(lk.viseme_paths[emo], ("fallbacks",), "W104", f"{len(own)} symbols have no targets of their "
                   f"own in this table and use its fallbacks: {', '.join(own)}", key=True)
    if by_manifest and mfb:
        ck.add(lk.manifest_path, ("viseme_fallbacks",), "W104", f"{len(by_manifest)} symbols have no viseme targets "
               f"of their own and use these fallbacks: {', '.join(by_manifest)}", key=True)


def ancestors(kb, lang: str) -> list[str]:
    """The languages a dialect extends, nearest first (a dialect shares its language's viseme tables)."""
    out, seen = [], {lang}
    lk = kb.languages.get(lang)
    while lk is not None and getattr(lk.manifest, "extends", None) and lk.manifest.extends not in seen:
        out.append(lk.manifest.extends)
        seen.add(lk.manifest.extends)
        lk = kb.languages.get(lk.manifest.extends)
    return out
