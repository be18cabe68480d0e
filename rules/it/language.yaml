# yaml-language-server: $schema=../../schemas/language.schema.json
# Italian: the language of the paper's data (Bevacqua & Pelachaud 2004, §6) and of Festival's Italian
# voices. Phone set = Festival's `italian` (IFD/ISTC Padova SAMPA): a stressed vowel carries the suffix
# "1" (a1), geminates are two identical segments, "#" is silence.
provenance:
  kind: published
  source: "Festival festlex-ifd italian_phoneset.scm (IFD-CNR Padova), docs/sources.md#festival; classes from docs/sources.md#greta-lipdata, docs/sources.md#greta-coarticulation-rules, docs/sources.md#italian-sampa"
id: "it"
name: Italian
version: "0.1.0"
authors: [moue developers]
phone_set:
  name: italian
  stress_mark: "1"
  pause: "#"
  pause_aliases: ["_", "sil", "sp", "pau", ""]
phonemes:
  i:  {type: vowel, ipa: "i", example: vino}
  e:  {type: vowel, ipa: "e", example: pera}
  E:  {type: vowel, ipa: "ɛ", example: bene}
  a:  {type: vowel, ipa: "a", example: casa}
  o:  {type: vowel, ipa: "o", example: sole}
  O:  {type: vowel, ipa: "ɔ", example: cosa}
  u:  {type: vowel, ipa: "u", example: luna}
  j:  {type: consonant, ipa: "j", example: piede}
  w:  {type: consonant, ipa: "w", example: uomo}
  p:  {type: consonant, ipa: "p", example: pane}
  b:  {type: consonant, ipa: "b", example: bene}
  t:  {type: consonant, ipa: "t", example: tetto}
  d:  {type: consonant, ipa: "d", example: dado}
  k:  {type: consonant, ipa: "k", example: casa}
  g:  {type: consonant, ipa: "ɡ", example: gatto}
  f:  {type: consonant, ipa: "f", example: fare}
  v:  {type: consonant, ipa: "v", example: vino}
  s:  {type: consonant, ipa: "s", example: sole}
  z:  {type: consonant, ipa: "z", example: rosa}
  S:  {type: consonant, ipa: "ʃ", example: scena}
  Z:  {type: consonant, ipa: "ʒ", example: garage}
  ts: {type: consonant, ipa: "ts", example: pizza}
  dz: {type: consonant, ipa: "dz", example: zero}
  tS: {type: consonant, ipa: "tʃ", example: cena}
  dZ: {type: consonant, ipa: "dʒ", example: gente}
  m:  {type: consonant, ipa: "m", example: mamma}
  n:  {type: consonant, ipa: "n", example: nonno}
  J:  {type: consonant, ipa: "ɲ", example: legna}
  ng: {type: consonant, ipa: "ŋ", example: banca}
  nf: {type: consonant, ipa: "ɱ", example: anfora}
  l:  {type: consonant, ipa: "l", example: luna}
  L:  {type: consonant, ipa: "ʎ", example: figlio}
  r:  {type: consonant, ipa: "r", example: rana}
classes:
  bilabial: [p, b, m]                      # closure: ULH + LLH <= 0 (paper §8 lip compression)
  labiodental: [f, v, nf]                  # lower lip under the upper teeth
  protruded: [tS, dZ, S, Z, w]             # inherently rounded/protruded (docs/sources.md#greta-lipdata)
files:
  coarticulation: coarticulation.yaml
  consonant_groups: consonant-groups.yaml
  correlation: correlation.yaml
  speech: speech.yaml
  lexicon: lexicon.tsv                  # CC BY-SA 4.0 (Wiktionary via gruut-lang-it): see LEXICON-LICENSE
  lexicon_import: lexicon-import.yaml
  symbols: symbols.yaml
  visemes:
    neutral: ../../visemes/it/neutral.yaml      # measured (Greta LipData.xml)
    joy: ../../visemes/it/joy.yaml              # derived: moue kb derive-emotions
    surprise: ../../visemes/it/surprise.yaml
    fear: ../../visemes/it/fear.yaml
    anger: ../../visemes/it/anger.yaml
    disgust: ../../visemes/it/disgust.yaml
    sadness: ../../visemes/it/sadness.yaml
festival:
  voice: voice_lp_diphone
  encoding: latin-1
  packages: [festival, festvox-italp16k]
speech_rate:
  normal: 14.1
  source: "derived: python bench/normal_rate.py: Festival lp_diphone on 63 Italian sentences (the paper's §5 example, aba, mamma, 60 sentences of held-out words), 2557 phones in 181.2 s of speech, pauses left out as the lip model measures an utterance's rate = 14.11 phones/s (the earlier 12.3 counted the pauses: Festival's normal speech read as 1.15x fast)"
# Festival phones that the Greta data has no entry for, and the measured phoneme whose targets stand
# in for them (derived here; docs/sources.md#greta-lipdata shows LipData stores consonants by viseme class:
# n=r=k=g, d=s=z, f=v). Greta's own English mapping uses dZ->tS and N->g (docs/sources.md#greta-new-language).
viseme_fallbacks:
  ts: t          # same place of articulation, stop onset
  dz: d
  dZ: tS         # Greta MaryTTSConstants: dZ -> tS
  Z: S
  J: n           # palatal nasal: lingual, takes the lips of the context
  L: l
  ng: g          # velar nasal: the n=k=g class
  nf: f          # labiodental nasal: lower lip under the teeth, as f
  j: d           # lingual glide: LW and protrusion from the vowel (docs/sources.md#greta-lipdata)
  E: e           # LipData has E1 but no unstressed E (E occurs only stressed)
  O: o
espeak:                         # --speech espeak: espeak-ng (GPL-3, Debian espeak-ng), its IPA through symbols.yaml's ipa
  voice: it
  alphabet: ipa
