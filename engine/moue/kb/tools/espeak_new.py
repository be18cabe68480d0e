"""``moue kb new LANG --espeak [--from it]``: a complete, valid starting KB for a language espeak-ng speaks.

Every value is derived by a stated rule (provenance `derived`), from espeak-ng and rules/ipa-features.yaml:
- the phone inventory: the segments espeak-ng speaks in the language's sample text (rules/espeak-samples.yaml,
  or --sample FILE; else the voice's number words) and in each of its letters between two of its most
  frequent letter (broad_sample), each phoneme name reduced to IPA segments of the feature table (diacritics and
  length stripped: the table's `strip`; a diphthong or a cluster is split into its segments);
- the classes by features: bilabial = bilabial plosives, nasals and trills (the closures), labiodental,
  protruded = postalveolar fricatives and affricates and the labialised approximants (w, ɥ), as Italian's;
- the coarticulation hierarchy by the paper's ordering of vowel features (§8: u > o > i > e > a): close
  rounded, other rounded, close unrounded, mid unrounded, open; each level characterises the parameters
  the source's level does (rounding: LW UP LP CR; spreading: LW; opening: ULH LLH JAW);
- the consonant groups and correlation rules by class: the source's, which name classes only;
- the viseme map: each phoneme from the source's measured phoneme with the nearest features (vowels:
  height, backness, rounding; consonants: place, manner and its kin, voicing), a front rounded vowel from the back
  rounded one of its height with a declared fronting (protrusion x 0.9); then `map-visemes` builds the
  neutral table and `derive-emotions` the six emotional ones.
The result validates and animates with `--speech espeak` at once; a linguist then refines it.
"""

from __future__ import annotations

import unicodedata
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem

HEIGHTS_CLOSE = (0, 1)
FRONTING = 0.9             # protrusion of a front rounded vowel against its back rounded source (proposed)
PLACES = {"bilabial": 0, "labiodental": 1, "dental": 2, "alveolar": 3, "postalveolar": 4, "retroflex": 4,
          "alveolopalatal": 4.5, "palatal": 5, "velar": 6, "labial-velar": 6, "labial-palatal": 5,
          "uvular": 7, "pharyngeal": 8, "glottal": 9}


def _features(root: Path) -> dict:
    from moue.kb.load.kbase import default_kb_dir
    from moue.kb.load.yamlload import load_file
    path = root / "rules" / "ipa-features.yaml"
    if not path.is_file():
        path = default_kb_dir() / "rules" / "ipa-features.yaml"
    return load_file(path, "rules/ipa-features.yaml").data


def segments(name: str, table: dict) -> list[str]:
    """An espeak-ng phoneme name as IPA segments of the feature table ([] when some part is unknown)."""
    known = {**table["vowels"], **table["consonants"]}
    if name in known:
        return [name]
    aliases = table.get("aliases", {})
    name = aliases.get(name, name)
    if name in known:
        return [name]
    for k in sorted(aliases, key=len, reverse=True):          # an alias inside a longer name (i.ɜ, tS)
        if len(k) > 1 and k in name:
            name = name.replace(k, aliases[k])
    from moue.speech.espeak import split_longest
    strip = set(table["strip"])
    bare = "".join(ch for ch in unicodedata.normalize("NFD", name) if ch not in strip and not unicodedata.combining(ch))
    return split_longest(bare, lambda piece: piece if piece in known else None, longest=2)


def _sample(root: Path, lang: str, sample: Optional[Path]) -> str:
    if sample is not None:
        from moue.speech.timing import read_text
        return read_text(sample)
    from moue.kb.load.kbase import default_kb_dir
    from moue.kb.load.yamlload import load_file
    numbers = None
    for base in (root, default_kb_dir()):
        path = base / "rules" / "espeak-samples.yaml"
        if path.is_file():
            data = load_file(path, "rules/espeak-samples.yaml").data
            if lang in data.get("samples", {}):
                return data["samples"][lang]
            numbers = numbers or data.get("numbers")
    if numbers:
        return numbers                      # the voice's own number words (rules/espeak-samples.yaml)
    raise MoueError(Problem("--sample", NOWHERE, 0, "IN010", f"no sample text of '{lang}' in rules/espeak-samples.yaml: "
                            "give --sample FILE (a few sentences in the language)"), exit_code=2)


def broad_sample(text: str) -> str:
    """The sample, then every letter it uses between two of its most frequent letter ("ara, ada, aza"):
    a sentence or two leaves sounds out (Polish: no r, d or z, so "ogrodu" was spoken with l and t,
    issue 33 item 3), while every letter of the script in a plain context makes the voice speak the
    sound its rules give that letter."""
    from collections import Counter
    letters = [c for c in text.lower() if c.isalpha()]
    if not letters:
        return text
    carrier = Counter(letters).most_common(1)[0][0]
    return text + "\n" + ", ".join(f"{carrier}{x}{carrier}" for x in sorted(set(letters)) if x != carrier) + "."


def _vowel_distance(a: dict, b: dict) -> float:
    return abs(a["height"] - b["height"]) + 2 * abs(a["backness"] - b["backness"]) + 4 * (a["rounded"] != b["rounded"])


RHOTIC = {"trill", "tap", "fricative-trill"}
MANNER_GROUPS = ({"trill", "tap", "approximant", "lateral", "fricative-trill"}, {"plosive", "affricate"},
                 {"fricative", "affricate", "lateral-fricative", "fricative-trill"})


def _manner_distance(a: str, b: str) -> int:
    """0 the same manner, 0.5 another rhotic (trill, tap), 1 a kindred one (liquids; stops and affricates;
    fricatives and affricates), 2 else."""
    if a == b:
        return 0
    if {a, b} <= RHOTIC:
        return 0.5
    return 1 if any(a in g and b in g for g in MANNER_GROUPS) else 2


def _consonant_distance(a: dict, b: dict) -> float:
    return (3 * abs(PLACES[a["place"]] - PLACES[b["place"]]) + 2 * _manner_distance(a["manner"], b["manner"])
            + (a["voiced"] != b["voiced"]))


def _level(f: dict) -> int:
    """The paper's §8 hierarchy u > o > i > e > a as feature levels."""
    if f["rounded"]:
        return 0 if f["height"] in HEIGHTS_CLOSE else 1
    if f["height"] in HEIGHTS_CLOSE:
        return 2
    return 3 if f["height"] <= 4 else 4


def build(root: Path, lang: str, voice: str, source: str, sample: Optional[Path], name: Optional[str],
          out: Path, force: bool = False) -> list[Path]:
    from moue.io.atomic import refuse_existing, write_all
    from moue.kb.load import load_manifest_only
    from moue.kb.tools.scaffold import _plan
    from moue.speech.espeak import is_modifier, run_worker
    if lang == source:
        raise MoueError(Problem("--from", NOWHERE, 0, "IN010", f"'{lang}' is the source language: give another id, or "
                                "--from another language"), exit_code=2)
    table = _features(root)
    text = broad_sample(_sample(root, lang, sample))
    res = run_worker(voice, text, None, None, f"espeak-ng voice '{voice}'", ["espeak-ng"])
    names = sorted({n for n, _, _ in res["phones"] if n} | {t.lstrip("ˈˌ") for w in res.get("ipa", []) for t in w})
    composite: dict[str, list[str]] = {}
    unknown = []
    inventory: set[str] = set()
    unnamed = "??" in names                 # espeak-ng's name for a phoneme it has no IPA for
    names = [n for n in names if "?" not in n and not n.startswith("(")]
    strip = set(table["strip"])
    for n in names:
        if is_modifier(n, strip):
            continue                        # a modifier alone (palatalisation ʲ): part of the phone before it
        segs = segments(n, table)
        if not segs:
            unknown.append(n)
            continue
        inventory.update(segs)
        if segs != [n]:
            composite[n] = segs
    if unknown:
        raise MoueError(Problem("rules/ipa-features.yaml", NOWHERE, 0, "KB020", f"espeak-ng's '{voice}' speaks "
                                f"{', '.join(repr(u) for u in unknown)}, which the IPA feature table does not have: "
                                "add the segments (or their diacritics to `strip`)"))
    vowels = sorted(s for s in inventory if s in table["vowels"])
    if not vowels or not [s for s in inventory if s in table["consonants"]]:
        raise MoueError(Problem(str(sample or "rules/espeak-samples.yaml"), NOWHERE, 0, "IN010", f"espeak-ng's '{voice}' "
                                f"spoke {len(inventory)} segment(s) of its sample, too few for a phone inventory: give "
                                "--sample FILE (a few sentences in the language)"), exit_code=2)
    if unnamed and vowels:                  # given the language's vowel nearest to schwa (declared in symbols.yaml)
        schwa = {"height": 3, "backness": 1, "rounded": False}
        composite["??"] = [min(vowels, key=lambda v: (_vowel_distance(schwa, table["vowels"][v]), v))]
    cons = sorted(s for s in inventory if s in table["consonants"])
    src = load_manifest_only(root, source)
    src_ipa = {sym: p.ipa for sym, p in src.manifest.phonemes.items() if getattr(p, "ipa", None)}
    from moue.lifetime import temp_dir
    with temp_dir("kbnew") as tmp:
        work = Path(tmp) / "kb"
        plan = _plan(root, source, lang, name, work)        # the shared files and the source language
        plan = {p: v for p, v in plan.items() if f"/rules/{lang}/" not in p.as_posix()
                and f"/visemes/{lang}/" not in p.as_posix()}
        write_all(plan)
        d = work / "rules" / lang
        d.mkdir(parents=True, exist_ok=True)
        files = _language_files(root, source, lang, voice, name, vowels, cons, composite, table, src, src_ipa)
        for rel, body in files.items():
            (d / rel).write_text(body, encoding="utf-8")
        # its viseme tables are computed when the KB loads (the neutral one by the map written above, the
        # emotional ones by rules/derive-emotions.yaml): none is written (issue 32 item 1)
        final: dict[Path, bytes] = {}
        cues_rel = Path("expressions/targets/cues.yaml")
        base = out / cues_rel if (out / cues_rel).is_file() else work / cues_rel
        cues = _with_cues(base.read_text(encoding="utf-8"), lang, _cues_entry(lang, vowels, cons, table),
                          keep=(out / "rules" / lang / "language.yaml").is_file())
        if cues is not None:
            final[out / cues_rel] = cues.encode("utf-8")
        for f in sorted(work.rglob("*")):
            if f.is_file():
                rel = f.relative_to(work)
                if rel.parts[:2] in (("rules", lang), ("visemes", lang)) or not (out / rel).exists():
                    final.setdefault(out / rel, f.read_bytes())
    if not force:
        refuse_existing(out, {p: v for p, v in final.items() if lang in p.parts}, "of the new KB ",
                        "choose another folder or language id")
    return write_all(final)


def _language_files(root, source, lang, voice, name, vowels, cons, composite, table, src, src_ipa) -> dict:
    import re
    V, C = table["vowels"], table["consonants"]
    measured = _measured(root, src)
    # -- the viseme map: nearest measured source phoneme by features
    src_v = {s: V[src_ipa[s.rstrip(src.manifest.phone_set.stress_mark or "\0")]] for s in measured["vowels"]
             if src_ipa.get(s.rstrip(src.manifest.phone_set.stress_mark or "\0")) in V}
    src_c = {s: C[src_ipa[s]] for s in measured["consonants"] if src_ipa.get(s) in C}
    mark = src.manifest.phone_set.stress_mark
    stressed = {s: f for s, f in src_v.items() if mark and s.endswith(mark)} or src_v
    vctx = {s: V[src_ipa[s]] for s in measured["vowel_contexts"] if src_ipa.get(s) in V}
    cctx = {s: C[src_ipa[s]] for s in measured["consonant_contexts"] if src_ipa.get(s) in C}

    def nearest(f, pool, dist):
        return min(sorted(pool), key=lambda s: (dist(f, pool[s]), s))

    vlines, clines, ctx = [], [], {}
    for v in vowels:
        f = V[v]
        if f["rounded"] and f["backness"] == 0:
            back = {**f, "backness": 2}
            s = nearest(back, stressed, _vowel_distance)
            vlines.append(f'  "{v}": {{source: "{s}", scale: {{UP: {FRONTING}, LP: {FRONTING}}}, note: "front rounded: '
                          f'the lips of the back rounded vowel of its height ({s}), protrusion x {FRONTING} (fronting, '
                          'proposed)"}')
        else:
            s = nearest(f, stressed, _vowel_distance)
            vlines.append(f'  "{v}": {{source: "{s}", note: "nearest features: height {f["height"]}, backness '
                          f'{f["backness"]}, {"rounded" if f["rounded"] else "unrounded"}"}}')
        # as a context: a vowel the consonants were measured in; a front rounded vowel is the back rounded one
        # of its height here too, so the consonant before it anticipates its rounding (issue 33 item 2: the
        # /s/ of "syö" had the spread lips of /s/ before /i/)
        ctx[v] = nearest({**f, "backness": 2} if f["rounded"] and f["backness"] == 0 else f, vctx, _vowel_distance)
    rounded = set(measured["rounded_consonants"])
    spread_c = {s: f for s, f in src_c.items() if s not in rounded} or src_c
    spread_ctx = {s: f for s, f in cctx.items() if s not in rounded} or cctx
    for c in cons:
        f = C[c]
        free = f["place"] in ROUNDING_PLACES
        s = nearest(f, src_c if free else spread_c, _consonant_distance)
        why = "" if free or s == nearest(f, src_c, _consonant_distance) else \
            f"; not {nearest(f, src_c, _consonant_distance)}, whose lips are rounded in the data (an unrounded consonant)"
        clines.append(f'  "{c}": {{source: "{s}", note: "nearest features: {f["place"]} {f["manner"]}, '
                      f'{"voiced" if f["voiced"] else "voiceless"}{why}"}}')
        # as a context: a consonant the vowels were measured in (rounded ones only for a rounding place)
        ctx[c] = nearest(f, cctx if free else spread_ctx, _consonant_distance)
    ctx["pause"] = "pause"
    vmap = "\n".join([
        "# yaml-language-server: $schema=../../schemas/viseme-map.schema.json",
        f"# The neutral viseme table of '{lang}', built from the measured '{source}' one by nearest phonetic features",
        f"# (moue kb new {lang} --espeak; rules/ipa-features.yaml). Refine a phoneme's `source`, `scale`, `add`, then",
        f"# moue kb map-visemes --lang {lang} && moue kb derive-emotions --lang {lang}.",
        "provenance:", "  kind: derived",
        f"  source: \"the measured {source} table, rules/ipa-features.yaml (IPA chart 2020)\"",
        "  rule: \"each phoneme from the source phoneme with the nearest features (vowels: |height| + 2|backness| + "
        "4 rounding; consonants: 3|place| + 2 manner (1 for a kindred manner: liquids; stops and affricates; fricatives and affricates) + voicing); front rounded vowels from the back rounded one of "
        "their height, protrusion x 0.9\"",
        f"source_language: \"{source}\"", "vowels:", *vlines, "consonants:", *clines, "contexts:",
        *[f'  "{k}": "{v}"' for k, v in sorted(ctx.items())]]) + "\n"
    # -- the manifest
    bil = [c for c in cons if C[c]["place"] == "bilabial" and C[c]["manner"] in ("plosive", "nasal", "trill")]
    lab = [c for c in cons if C[c]["place"] == "labiodental"]
    pro = [c for c in cons if (C[c]["place"] == "postalveolar" and C[c]["manner"] in ("fricative", "affricate"))
           or C[c]["place"] in ("labial-velar", "labial-palatal")]

    def ylist(xs):
        return "[" + ", ".join(f'"{x}"' for x in xs) + "]"

    phon = "\n".join(f'  "{s}": {{type: {"vowel" if s in V else "consonant"}, ipa: "{s}"}}' for s in vowels + cons)
    manifest = f"""# yaml-language-server: $schema=../../schemas/language.schema.json
# '{lang}': a starting KB made by `moue kb new {lang} --espeak --from {source}` from espeak-ng's voice '{voice}'
# and rules/ipa-features.yaml. Phones are IPA segments; timing and audio come from espeak-ng
# (`moue animate --lang {lang} --speech espeak --text "..."`). Refine it: docs/new-language.md.
provenance:
  kind: derived
  source: "espeak-ng voice '{voice}' (the segments it speaks in the sample text and in every letter of it between two of its most frequent letter) and rules/ipa-features.yaml (IPA chart 2020)"
  rule: "moue kb new {lang} --espeak: inventory and classes by features; see the header of each file"
id: "{lang}"
name: {name or lang}
version: "0.1"
authors: ["moue kb new --espeak"]
phone_set:
  name: ipa
  pause: "_"
  pause_aliases: ["#", "sil", "pau", "sp", ""]
phonemes:
{phon}
classes:
  bilabial: {ylist(bil)}                 # closures: bilabial plosives, nasals, trills
  labiodental: {ylist(lab)}
  protruded: {ylist(pro)}                # postalveolar fricatives/affricates, labialised approximants
files:
  coarticulation: coarticulation.yaml
  consonant_groups: consonant-groups.yaml
  correlation: correlation.yaml
  symbols: symbols.yaml
  viseme_map: visemes-from-{source}.yaml
  visemes:
    neutral: ../../visemes/{lang}/neutral.yaml     # derived: moue kb map-visemes
    joy: ../../visemes/{lang}/joy.yaml             # derived: moue kb derive-emotions
    surprise: ../../visemes/{lang}/surprise.yaml
    fear: ../../visemes/{lang}/fear.yaml
    anger: ../../visemes/{lang}/anger.yaml
    disgust: ../../visemes/{lang}/disgust.yaml
    sadness: ../../visemes/{lang}/sadness.yaml
speech_rate:
  normal: {src.manifest.speech_rate.normal}
  source: "proposed: the source language's ({source}) normal rate, to be measured on espeak-ng's '{voice}'"
espeak:
  voice: {voice}
  alphabet: ipa
"""
    # -- coarticulation: the hierarchy by features, the source's numbers
    from moue.kb.load.yamlload import load_file
    co = load_file(root / "rules" / source / src.manifest.files.coarticulation).data
    levels: list[list[str]] = [[], [], [], [], []]
    for v in vowels:
        levels[_level(V[v])].append(v)
    char = {0: ["LW", "UP", "LP", "CR"], 1: ["LW", "UP", "LP", "CR"], 2: ["LW"], 3: ["LW"], 4: ["ULH", "LLH", "JAW"]}
    coart = "\n".join([
        "# yaml-language-server: $schema=../../schemas/coarticulation.schema.json",
        f"# Coarticulation of '{lang}' (paper §8), made by moue kb new --espeak: the hierarchy u > o > i > e > a as",
        "# feature levels (close rounded > other rounded > close unrounded > mid unrounded > open); slopes and",
        f"# degrees copied from '{source}'.",
        "provenance:", "  kind: derived",
        f"  source: \"paper §8 ordering; rules/ipa-features.yaml; slopes of rules/{source}/coarticulation.yaml\"",
        "  rule: \"level by features: rounded and close (0-1) > rounded > unrounded close > unrounded mid (2-4) > open (5-6)\"",
        "hierarchy:", *[f"  - {ylist(lv)}" for lv in levels if lv],
        "slopes: {" + ", ".join(f"{k}: {v}" for k, v in co["slopes"].items()) + "}",
        "characterises:", *[f'  "{v}": [{", ".join(char[_level(V[v])])}]' for v in vowels],
        f"one_characterises: {co['one_characterises']}",
        f"both_characterise: [{', '.join(co['both_characterise'])}]",
        f"none_characterises: {co['none_characterises']}"]) + "\n"
    out = {"language.yaml": manifest, f"visemes-from-{source}.yaml": vmap, "coarticulation.yaml": coart}
    rule_prefix = re.compile(rf"\bid: {re.escape(source)}\.")
    for role, rel in (("consonant_groups", "consonant-groups.yaml"), ("correlation", "correlation.yaml")):
        text = (root / "rules" / source / getattr(src.manifest.files, role)).read_text(encoding="utf-8")
        out[rel] = rule_prefix.sub(f"id: {lang}.", text)
    # every other segment of the feature table, as the phoneme of the inventory with the nearest features:
    # espeak-ng may speak a sound the sample did not show (declared here, never guessed at run time)
    near = dict(composite)
    for seg, f in V.items():
        if seg not in vowels and vowels and seg not in near:
            near[seg] = [min(vowels, key=lambda v: (_vowel_distance(f, V[v]), v))]
    for seg, f in C.items():
        if seg not in cons and cons and seg not in near:
            near[seg] = [min(cons, key=lambda c: (_consonant_distance(f, C[c]), c))]
    comp = ", ".join(f'"{k}": {ylist(v)}' for k, v in sorted(near.items()))
    out["symbols.yaml"] = "\n".join([
        "# yaml-language-server: $schema=../../schemas/symbols.schema.json",
        f"# espeak-ng's phoneme names for '{lang}' that are not one segment of the phone set, as its segments; and the",
        "# IPA segments its sample did not show, as the nearest phoneme of the inventory (edit what is wrong).",
        "provenance:", "  kind: derived",
        "  source: \"rules/ipa-features.yaml\"",
        "  rule: \"diacritics and length stripped (the table's strip), diphthongs and clusters split into segments; "
        "espeak-ng's '??' (a phoneme it has no IPA name for) as the vowel nearest to schwa; every other segment of "
        "the feature table as the phoneme of the inventory with the nearest features (same distances as the viseme map)\"",
        "alphabets:", "  ipa:", "    description: \"espeak-ng's IPA phoneme names\"", f"    map: {{{comp}}}"]) + "\n"
    return out


def _with_cues(cues: str, lang: str, entry: str, keep: bool) -> str | None:
    """cues.yaml with the language's entry added under `languages` (None: unchanged). An entry of that id
    already there stays when the language is this KB's own (``keep``), else it is another KB's and is
    replaced."""
    import re
    section = cues.split("\nlanguages:\n", 1)[-1].split("\nrhubarb:", 1)[0] + "\n"
    found = re.search(rf"(?m)^  {re.escape(lang)}:[^\n]*\n(?:    [^\n]*\n)*", section)
    if found is not None:
        if keep:
            return None
        cues = cues.replace(found.group(0), "", 1)
    return cues.replace("\nrhubarb:", "\n" + entry + "rhubarb:", 1)


def _cues_entry(lang: str, vowels: list[str], cons: list[str], table: dict) -> str:
    """The language's Oculus viseme classes (expressions/targets/cues.yaml), each segment by the first rule of
    rules/ipa-features.yaml `visemes` its features match."""
    V, C = table["vowels"], table["consonants"]
    cls: dict[str, list[str]] = {k: [] for k in table["viseme_order"]}

    def matches(rule: dict, seg: str, f: dict, kind: str) -> bool:
        for key, want in rule.items():
            if key == "viseme":
                continue
            got = seg if key == "segments" else kind if key == "type" else f.get(key)
            if (got not in want) if isinstance(want, list) else (got != want):
                return False
        return True

    for segs, pool, kind in ((cons, C, "consonant"), (vowels, V, "vowel")):
        for seg in segs:
            rule = next(r for r in table["visemes"] if matches(r, seg, pool[seg], kind))
            cls[rule["viseme"]].append(seg)
    lines = [f"  {lang}:                 # by place and manner (moue kb new {lang} --espeak; rules/ipa-features.yaml)"]
    lines += [f"    {k}: [{', '.join(chr(34) + x + chr(34) for x in xs)}]" for k, xs in cls.items()]
    return "\n".join(lines) + "\n"


def _measured(root: Path, src) -> dict:
    from moue.kb.load.derived import table_data_of
    t = table_data_of(root, src.id, "neutral")
    def rounded(contexts: dict) -> bool:
        """Lips rounded in the data: protruded (mean UP apex above ROUND_UP mm) or narrowed (mean LW apex
        below -ROUND_LW mm) over the phoneme's measured contexts."""
        up = [e["UP"]["apex"] for e in contexts.values() if isinstance(e, dict) and "UP" in e]
        lw = [e["LW"]["apex"] for e in contexts.values() if isinstance(e, dict) and "LW" in e]
        return bool(up and lw) and (sum(up) / len(up) > ROUND_UP or sum(lw) / len(lw) < -ROUND_LW)
    return {"vowels": list(t["vowels"]), "consonants": list(t["consonants"]),
            "vowel_contexts": sorted({c for e in t["consonants"].values() for c in e}),
            "consonant_contexts": sorted({c for e in t["vowels"].values() for c in e} - {"pause"}),
            "rounded_consonants": sorted(c for c, e in t["consonants"].items() if rounded(e))}


# A consonant's lips are rounded in the measured data when its mean protrusion passes 1 mm or its width
# falls by 1 mm (Italian: S, tS, w at 1.1-1.8 mm UP and -2.5 to -3.4 mm LW; every other consonant within
# -0.3..0.4 mm UP, -0.1..0.3 mm LW): derived here from visemes/it/neutral.yaml, these bounds proposed.
ROUND_UP, ROUND_LW = 1.0, 1.0
# Places whose lip rounding is the language's own (postalveolars are rounded in Italian, not in every
# language) or the consonant's definition (labial-velar and labial-palatal glides): there the nearest
# features decide alone; every other consonant (a palatal glide /j/, issue 33) takes its lips only from
# a measured consonant whose lips are not rounded.
ROUNDING_PLACES = {"labial-velar", "labial-palatal", "postalveolar", "retroflex", "alveolopalatal"}
