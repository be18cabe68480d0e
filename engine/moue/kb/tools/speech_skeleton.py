"""The speech.yaml that `moue kb new` writes: every field of the built-in model (moue.kb.model.speech)
present, commented, and set to a neutral default — one letter, one phone; no morphology, no lexicon —
so a new language starts from what it has to decide, not from the source language's grammar. Only
the durations are the source's (numbers nobody should invent), marked as copied. The source's own
speech.yaml comes along in the new KB, as a worked example to copy from."""

from __future__ import annotations

import json

from moue.kb.load.yamlload import load_file


def _q(s: str) -> str:
    """A YAML scalar in double quotes (symbols such as @, 7, a: need them)."""
    return json.dumps(s, ensure_ascii=False)


def _flow(d: dict) -> str:
    return "{" + ", ".join(f"{_q(k)}: {v if isinstance(v, (int, float)) else _q(v)}" for k, v in d.items()) + "}"


def speech_skeleton(root, source: str, lang: str, manifest, speech_rel: str, header: str) -> str:
    """The text of rules/<lang>/speech.yaml for a language scaffolded from ``source`` (its manifest is
    copied as the new one's, so the phones named here exist)."""
    src = load_file(root / "rules" / source / speech_rel).data
    mark = manifest.phone_set.stress_mark or ""
    vowels = sorted(s for s, p in manifest.phonemes.items() if p.type == "vowel")
    consonants = sorted(s for s, p in manifest.phonemes.items() if p.type == "consonant")
    letters = [s for s in vowels + consonants if len(s) == 1 and s.isalpha() and s == s.lower()]
    v_letters = [s for s in letters if s in vowels]
    c_letters = [s for s in letters if s in consonants]
    others = [s for s in sorted(manifest.phonemes) if s not in letters and manifest.phonemes[s].type != "pause"]
    dur = src["durations"]
    out = ["# yaml-language-server: $schema=../../schemas/speech.schema.json", header.rstrip("\n"),
           "# Every field of the built-in model is below, commented and set to a neutral default: one letter",
           "# one phone, no morphology. docs/new-language.md §4 walks through them; the schema",
           "# (schemas/speech.schema.json) has each field's full description. A finished model to learn from:",
           f"# rules/{source}/speech.yaml (the source language, brought along in this KB).",
           "# Quote symbols YAML would misread: \"@\", \"7\", \"a:\", \"yes\", \"no\", \"on\", \"off\".",
           "provenance:",
           "  kind: proposed",
           f"  source: \"moue kb new {lang} --from {source}: a skeleton; the durations are copied from "
           f"rules/{source}/speech.yaml\"",
           "  rule: \"one letter, one phone, for the letters that are phonemes of the inventory\"",
           "",
           "# Every letter a text may contain, lower case. A text with another letter is an error, unless",
           "# `transliterate` rewrites it first. Add your orthography's letters (with their diacritics).",
           f"alphabet: {_q(''.join(letters) + chr(39))}",
           "# Letters rewritten before the rules, for foreign letters only: a letter of your own alphabet",
           "# must never be rewritten (a {ä: a} inherited from another language erases your ä).",
           "transliterate: {}",
           "# Characters that keep a word whole between two letters and reach the rules as its letters",
           "# (Finnish vaa'an: \"'\"); any other splits words (Italian l'amico: l + amico). Default none.",
           "word_joiners: \"\"",
           "# Named letter classes, used in the rules' contexts (before/after) and by `letter_names`.",
           "letter_classes:",
           f"  V: [{', '.join(v_letters)}]            # vowel letters",
           f"  C: [{', '.join(c_letters)}]",
           "# Vowel letter -> the glide it becomes when unstressed before another vowel (Italian {i: j, u: w});",
           "# {} = vowels in a row stay vowels (hiatus).",
           "glides: {}",
           "# true: a word whose only two vowels are a glide vowel and a final vowel keeps the glide vowel a",
           "# stressed vowel (Italian due, mio). Only meaningful with glides.",
           "final_hiatus: false",
           "# Rewrite rules from letters to phones, tried in order at each position; the first whose `in`,",
           "# `before` and `after` match wins (longer spellings first: 'ch' before 'c'). `out` is phones",
           "# without stress marks, separated by spaces; [] = silent. `stressed: true` marks a written accent.",
           "# A context item is a letter, a class of letter_classes, or '#' (the word's edge).",
           "rules:"]
    out += [f"  - {{id: {lang}.g2p.{s}, in: {_q(s)}, out: {_q(s)}}}" for s in letters]
    if others:
        out.append(f"  # phonemes no single letter writes yet: {', '.join(others)} (write their spellings above)")
    out += ["# Word stress where no lexicon entry and no written accent says (the vowels are counted).",
            "stress:",
            "  default: penultimate        # penultimate | final | initial",
            "  monosyllables: true         # a word of one vowel is stressed",
            "  quality: []                 # the quality of a default-stressed vowel (Italian: e -> E in a closed syllable)",
            "  positions: []               # words whose stress another position fits, by ending and vowel count",
            "  accented_endings: []        # endings read as if written with their accent (Italian -grafìa)",
            "# word -> phones with stress marks" + (f" (the mark '{mark}' after a stressed vowel)" if mark else "")
            + ", for the words the rules get wrong.",
            "lexicon: {}",
            "# Words written with their accents as a dictionary prints them, read by the rules (Italian pòsso).",
            "spellings: {}",
            "# How a word in no lexicon is read as another form of a listed one, tried in this order (each is",
            "# the field of that name below; an empty list turns them all off). Needs a lexicon to matter.",
            "derivations: []",
            "inflection: {}                # final letter -> the final letters of its other forms (Italian a: [o, e, i])",
            "suffixes: []                  # unstressed endings that keep the stress (Italian -no: parlano from parla)",
            "apocope: {}                   # final letter -> vowels a word may have lost after it (Italian n: [e, o])",
            "prefixes: []                  # prefixes that leave the word after them as it is (Italian ri-)",
            "prefix_alike: []              # groups of phones the rules may read differently after a prefix",
            "# A word with none of the letters of `without` (an acronym) is spelled out by its letters' names,",
            "# e.g. {without: V, names: {b: \"b i" + mark + "\"}, min_letters: 2}; null: read by the rules.",
            "letter_names: null",
            "# Klatt-style durations: DUR = (inherent - MIN) x the product of the matching factors + MIN,",
            "# MIN = minimum_ratio x inherent. Phones are written with their stress mark. COPIED from the source",
            "# language: replace them with your language's means (a Festival voice's duration model, or",
            "# measured segments), and say where they come from in `source`.",
            "durations:",
            f"  source: {_q('COPIED from ' + source + ' by moue kb new (' + str(dur['source']) + ')')}",
            f"  inherent: {_flow(dur['inherent'])}",
            f"  minimum_ratio: {dur['minimum_ratio']}",
            "  factors: []                 # e.g. - {id: x.dur.final, when: {type: vowel, phrase_final: true}, factor: 1.2}",
            f"  pauses: {_flow(dur['pauses'])}   # punctuation -> pause (ms)",
            f"  initial_pause: {dur['initial_pause']}",
            f"  final_pause: {dur['final_pause']}"]
    return "\n".join(out) + "\n"
