"""``moue kb new LANG --from SRC -o DIR``: a complete, valid language skeleton to edit.

The new language starts as a copy of SRC's files (comments kept) with its own id, rule ids and a header
in every file saying what the file is for and what to change. If DIR is not yet a knowledge base, the
language-independent files (pipeline, emotions, qualifiers, expressions, schemas) are copied too, so
`moue validate DIR` passes as written; from there the user edits and follows the located messages.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Optional

from moue.errors import NOWHERE, MoueError, Problem
from moue.io.atomic import refuse_existing, write_all
from moue.kb.load import TOP_FILES, default_kb_dir, load_manifest_only
from moue.kb.tools.speech_skeleton import speech_skeleton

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


def scaffold(root: Optional[Path], source: str, lang: str, name: Optional[str], out: Path,
             force: bool = False) -> list[Path]:
    """Write the new language's files (and, into a folder that is not yet a KB, the shared ones) together:
    all of them or none. Existing files are replaced only with ``force``."""
    root = Path(root) if root is not None else default_kb_dir()
    if not re.fullmatch(r"[a-z]{2,3}(-[A-Za-z0-9]{2,8})*", lang):
        raise MoueError(Problem("moue kb new", NOWHERE, 0, "IN010", f"'{lang}' is not a language id (BCP-47, e.g. 'fr', "
                                "'pt-BR')"), exit_code=2)
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise MoueError(Problem(str(out), NOWHERE, 0, "IN001", "cannot write: exists and is not a folder"), exit_code=2)
    plan = _plan(root, source, lang, name, out)
    if not force:
        refuse_existing(out, plan, "of the new KB ", "choose another folder or language id")
    return write_all(plan)


def _plan(root: Path, source: str, lang: str, name: Optional[str], out: Path) -> dict[Path, bytes | str]:
    src = load_manifest_only(root, source)
    plan: dict[Path, bytes | str] = {}
    if not (out / "rules" / "pipeline.yaml").is_file():
        for rel in list(TOP_FILES):
            plan[out / rel] = (root / rel).read_bytes()
        # the schemas, and the agent styles (blinks, gaze, head: without them a new language's agent never
        # blinked, and --style default did nothing; issue 33 item 12)
        for shared in ("schemas", "expressions/styles"):
            if (root / shared).is_dir():
                for f in sorted((root / shared).rglob("*")):
                    if f.is_file() and "__pycache__" not in f.parts:
                        plan[out / shared / f.relative_to(root / shared)] = f.read_bytes()
    src_dir = root / "rules" / source
    dst_dir = out / "rules" / lang
    # the source language comes along (unless the KB has it), so `moue kb map-visemes --lang LANG` can read
    # its table through the viseme map written below; and so does the language its own table is mapped
    # from (Czech's from Italian), or the copy would not validate
    for along in _sources(root, source):
        if (out / "rules" / along / "language.yaml").is_file():
            continue
        for top in ("rules", "visemes"):
            for f in sorted((root / top / along).rglob("*")):
                if f.is_file() and "__pycache__" not in f.parts:
                    plan[out / top / along / f.relative_to(root / top / along)] = f.read_bytes()
    rule_prefix = re.compile(rf"\bid: {re.escape(source)}\.")
    manifest = (src_dir / "language.yaml").read_text(encoding="utf-8")
    manifest = re.sub(r'(?m)^id: .*$', f'id: "{lang}"', manifest, count=1)
    manifest = re.sub(r'(?m)^name: .*$', f"name: {name or lang}", manifest, count=1)
    manifest = re.sub(r"(?m)^  (viseme_map|lexicon): .*\n", "", manifest)
    manifest = re.sub(rf"\.\./\.\./visemes/{re.escape(source)}/", f"../../visemes/{lang}/", manifest)
    map_name = f"visemes-from-{source}.yaml"
    manifest = re.sub(r"(?m)^files:\n", f"files:\n  viseme_map: {map_name}             # moue kb map-visemes --lang "
                      f"{lang}\n", manifest, count=1)
    manifest = _festival_template(manifest, source)
    manifest = _espeak_block(manifest, lang)
    files = src.manifest.files
    plan[dst_dir / "language.yaml"] = _with_header(manifest, _header("language", lang, source))
    plan[dst_dir / map_name] = _identity_map(root, source, lang, files.visemes["neutral"])
    for role, kind in (("coarticulation", "coarticulation"), ("consonant_groups", "consonant-groups"),
                       ("correlation", "correlation"), ("speech", "speech"), ("symbols", "symbols"),
                       ("lexicon_import", "lexicon-import")):
        rel = getattr(files, role)
        if rel is None:
            continue
        if role == "speech":            # not the source's grammar: a neutral skeleton of every knob
            plan[dst_dir / rel] = speech_skeleton(root, source, lang, src.manifest, rel, _header(kind, lang, source))
            continue
        text = (src_dir / rel).read_text(encoding="utf-8")
        text = rule_prefix.sub(f"id: {lang}.", text)
        plan[dst_dir / rel] = _with_header(text, _header(kind, lang, source))
    # no viseme table is written: the manifest names them, and the KB computes them when it loads (the
    # neutral one by the identity viseme map above, the emotional ones by rules/derive-emotions.yaml);
    # `moue kb map-visemes --write` / `derive-emotions --write` write one to edit by hand (issue 32 item 1)
    return plan


def _sources(root: Path, lang: str) -> list[str]:
    """``lang`` and the languages its viseme table is mapped from, in turn (files.viseme_map)."""
    from moue.kb.load.yamlload import load_file
    chain = [lang]
    while True:
        rel = load_manifest_only(root, chain[-1]).manifest.files.viseme_map
        if rel is None:
            return chain
        nxt = load_file(root / "rules" / chain[-1] / rel).data.get("source_language")
        if not nxt or nxt in chain:
            return chain
        chain.append(nxt)


def _festival_template(manifest: str, source: str) -> str:
    """The source's festival: block (its voice speaks the source language) becomes a commented template."""
    template = ("# festival:                       # when Festival has a voice for the language (--speech festival):\n"
                "#   voice: voice_NAME             # the voice's Scheme function: festival -b '(print (voice.list))'\n"
                "#   encoding: utf-8               # the text encoding the voice reads (Italian latin-1, Czech iso-8859-2)\n"
                "#   packages: [festival, festvox-NAME]   # Debian packages, named in the error when missing\n"
                "#   stress: phone                 # phone: stress marks on Festival's phones; syllable: on its syllables\n"
                "#                                 # (R:SylStructure.parent.stress), turned into the stress mark\n")
    return re.sub(r"(?m)^festival:\n(?:  .*\n)*", template, manifest, count=1)


def _espeak_block(manifest: str, lang: str) -> str:
    """The source's espeak: block names the source's voice (issue 33 item 6: --speech espeak then spoke the
    new language with the Italian voice): the new language's voice when espeak-ng has one, else a
    commented template (and `--speech espeak` says the language names no voice)."""
    import re as _re
    block = _re.search(r"(?m)^espeak:.*\n(?:  .*\n)*", manifest)
    if block is None:
        return manifest
    from moue.speech.espeak import espeak_voices, voice_for
    voices = espeak_voices()
    voice = voice_for(lang, voices) if voices else None
    if voice is not None:
        new = (f"espeak:                         # --speech espeak: espeak-ng's voice '{voice}'; its IPA through "
               f"symbols.yaml's ipa\n  voice: {voice}\n  alphabet: ipa\n")
    else:
        why = "espeak-ng is not installed here" if voices is None else f"espeak-ng has no voice for '{lang}'"
        new = (f"# espeak:                       # --speech espeak: {why} (espeak-ng --voices lists them)\n"
               f"#   voice: NAME\n#   alphabet: ipa\n")
    return manifest[:block.start()] + new + manifest[block.end():]


def _identity_map(root: Path, source: str, lang: str, neutral_rel: str) -> str:
    """A viseme map that takes every entry of the source's measured table unchanged: the starting point
    of a new language's own mapping (edit `source:`, `scale:`, `add:` per phoneme, then map-visemes)."""
    from moue.kb.load.derived import table_data_of
    table = table_data_of(root, source, "neutral")           # on disk, or mapped when the KB loads
    contexts = sorted({c for section in ("vowels", "consonants") for entry in table[section].values() for c in entry})
    lines = ["# yaml-language-server: $schema=../../schemas/viseme-map.schema.json",
             f"# SCAFFOLD of '{lang}' (moue kb new {lang} --from {source}): how the neutral table of '{lang}' is built",
             f"# from the measured '{source}' one by `moue kb map-visemes --lang {lang}`. It starts as the identity:",
             "# change each phoneme's `source:` to the measured phoneme whose lips it shares, and `scale:` / `add:`",
             "# what differs (mm), with a `note:` saying why (docs/new-language.md).",
             "provenance:", "  kind: derived",
             f"  source: \"the measured {source} table ({neutral_rel})\"",
             f"  rule: \"identity mapping written by moue kb new {lang} --from {source}; edit it\"",
             f"source_language: \"{source}\""]
    for section in ("vowels", "consonants"):
        lines.append(f"{section}:")
        lines += [f"  \"{s}\": {{source: \"{s}\"}}" for s in sorted(table[section])]
    lines.append("contexts:")
    lines += [f"  \"{c}\": \"{c}\"" for c in contexts]
    return "\n".join(lines) + "\n"
