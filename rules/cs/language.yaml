# yaml-language-server: $schema=../../schemas/language.schema.json
# Czech, as Festival's Czech voice speaks it (festival-czech, voice_czech_ph): its phone set `czech`,
# long vowels written with a colon (a:), "~" for the palatal and postalveolar consonants (t~ = ť,
# s~ = š), "#" is silence and "_" the short glottal stroke Festival puts between some vowels. Stress
# is fixed on the first syllable and weak, and Czech keeps its vowel qualities in unstressed
# syllables; length, not stress, tells vowels apart, so phones carry no stress mark. No measured
# Czech lip targets are available here (docs/sources.md#gaps): the viseme tables are built from the
# measured Italian ones by visemes-from-it.yaml.
provenance:
  kind: published
  source: "festival-czech 0.3 czech.scm (Brailcom, GPL-2+): the defPhoneSet czech inventory and its features (vc, vlng, cvox, partner); IPA values and examples: standard Czech phonology (Palková, Fonetika a fonologie češtiny, 1994)"
  rule: "classes: bilabial and labiodental by place; protruded = the postalveolar affricates and fricatives, as for Italian tS dZ S Z (docs/sources.md#greta-lipdata: inherently protruded)"
id: "cs"
name: Czech
version: "0.1.0"
authors: [moue developers]
phone_set:
  name: czech
  pause: "#"
  pause_aliases: ["sil", "sp", "pau", ""]
phonemes:
  a:     {type: vowel, ipa: "a", example: mama}
  "a:":  {type: vowel, ipa: "aː", example: máma}
  e:     {type: vowel, ipa: "ɛ", example: pes}
  "e:":  {type: vowel, ipa: "ɛː", example: lépe}
  i:     {type: vowel, ipa: "ɪ", example: pivo}
  "i:":  {type: vowel, ipa: "iː", example: bílý}
  o:     {type: vowel, ipa: "o", example: oko}
  "o:":  {type: vowel, ipa: "oː", example: gól}
  u:     {type: vowel, ipa: "u", example: ruka}
  "u:":  {type: vowel, ipa: "uː", example: dům}
  j:     {type: consonant, ipa: "j", example: jak}
  p:     {type: consonant, ipa: "p", example: pes}
  b:     {type: consonant, ipa: "b", example: byt}
  m:     {type: consonant, ipa: "m", example: máma}
  f:     {type: consonant, ipa: "f", example: fakt}
  v:     {type: consonant, ipa: "v", example: voda}
  t:     {type: consonant, ipa: "t", example: ten}
  d:     {type: consonant, ipa: "d", example: dům}
  n:     {type: consonant, ipa: "n", example: noc}
  "t~":  {type: consonant, ipa: "c", example: tělo}
  "d~":  {type: consonant, ipa: "ɟ", example: děti}
  "n~":  {type: consonant, ipa: "ɲ", example: někdo}
  c:     {type: consonant, ipa: "ts", example: cesta}
  dz:    {type: consonant, ipa: "dz", example: leckdo}
  "c~":  {type: consonant, ipa: "tʃ", example: čas}
  "dz~": {type: consonant, ipa: "dʒ", example: džus}
  s:     {type: consonant, ipa: "s", example: sám}
  z:     {type: consonant, ipa: "z", example: zima}
  "s~":  {type: consonant, ipa: "ʃ", example: škola}
  "z~":  {type: consonant, ipa: "ʒ", example: žena}
  k:     {type: consonant, ipa: "k", example: kolo}
  g:     {type: consonant, ipa: "ɡ", example: guma}
  ch:    {type: consonant, ipa: "x", example: chata}
  h:     {type: consonant, ipa: "ɦ", example: hora}
  "n*":  {type: consonant, ipa: "ŋ", example: banka}
  l:     {type: consonant, ipa: "l", example: les}
  r:     {type: consonant, ipa: "r", example: ruka}
  "r~":  {type: consonant, ipa: "r̝", example: řeka}
  "r~*": {type: consonant, ipa: "r̝̊", example: tři}
  "_":   {type: consonant, ipa: "ʔ", example: "na_okně"}
classes:
  bilabial: [p, b, m]                      # closure: ULH + LLH <= 0 (paper §8 lip compression)
  labiodental: [f, v]                      # lower lip under the upper teeth
  protruded: ["c~", "dz~", "s~", "z~"]     # postalveolars: inherently rounded/protruded (docs/sources.md#greta-lipdata)
files:
  viseme_map: visemes-from-it.yaml             # moue kb map-visemes --lang cs
  coarticulation: coarticulation.yaml
  consonant_groups: consonant-groups.yaml
  correlation: correlation.yaml
  speech: speech.yaml
  symbols: symbols.yaml
  visemes:
    neutral: ../../visemes/cs/neutral.yaml      # built: moue kb map-visemes --lang cs
    joy: ../../visemes/cs/joy.yaml              # derived: moue kb derive-emotions
    surprise: ../../visemes/cs/surprise.yaml
    fear: ../../visemes/cs/fear.yaml
    anger: ../../visemes/cs/anger.yaml
    disgust: ../../visemes/cs/disgust.yaml
    sadness: ../../visemes/cs/sadness.yaml
festival:
  voice: voice_czech_ph
  encoding: iso-8859-2
  packages: [festival, festival-czech, festvox-czech-ph]
  stress: syllable                 # the voice marks no stress (every syllable 0): the phones stay unmarked
speech_rate:
  normal: 12.2
  source: "derived: 599 Festival voice_czech_ph segments (pauses excluded) in 49.2 s of 20 Czech sentences (docs/new-language.md, worked example) = 12.2 phones/s"
espeak:                         # --speech espeak: espeak-ng (GPL-3, Debian espeak-ng), its IPA through symbols.yaml's ipa
  voice: cs
  alphabet: ipa
