# yaml-language-server: $schema=../../schemas/language.schema.json
# English, as Festival's English voice speaks it (voice_kal_diphone, phone set `radio`: ARPAbet-like,
# lower case, `pau` = silence). Phones carry no stress: it comes from the syllable (Festival's
# `R:SylStructure.parent.stress`). No measured English lip targets exist in a form we can use
# (docs/sources.md#gaps gap 5), so the viseme tables are built from the measured Italian ones by the mapping
# of visemes-from-it.yaml (Greta's own path for non-Italian voices, docs/sources.md#greta-new-language).
provenance:
  kind: published
  source: "Festival radio_phones.scm (phone set, features vc/vrnd/cplace); classes after Fisher 1968 and the MPEG-4 visemes (docs/sources.md#viseme-classes)"
id: "en"
name: English
version: "0.1.0"
authors: [moue developers]
phone_set:
  name: radio
  pause: pau
  pause_aliases: ["h#", "brth", "sil", "sp", "#", ""]
phonemes:
  iy: {type: vowel, ipa: "i", example: beet}
  ih: {type: vowel, ipa: "ɪ", example: bit}
  ey: {type: vowel, ipa: "eɪ", example: gate}
  eh: {type: vowel, ipa: "ɛ", example: get}
  ae: {type: vowel, ipa: "æ", example: fat}
  aa: {type: vowel, ipa: "ɑ", example: father}
  ah: {type: vowel, ipa: "ʌ", example: but}
  ao: {type: vowel, ipa: "ɔ", example: lawn}
  ow: {type: vowel, ipa: "oʊ", example: lone}
  uh: {type: vowel, ipa: "ʊ", example: full}
  uw: {type: vowel, ipa: "u", example: fool}
  ax: {type: vowel, ipa: "ə", example: about}
  axr: {type: vowel, ipa: "ɚ", example: butter}
  er: {type: vowel, ipa: "ɝ", example: bird}
  aw: {type: vowel, ipa: "aʊ", example: how}
  ay: {type: vowel, ipa: "aɪ", example: hide}
  oy: {type: vowel, ipa: "ɔɪ", example: toy}
  p:  {type: consonant, ipa: "p", example: pat}
  b:  {type: consonant, ipa: "b", example: bat}
  m:  {type: consonant, ipa: "m", example: mat}
  em: {type: consonant, ipa: "m̩", example: rhythm}
  f:  {type: consonant, ipa: "f", example: fat}
  v:  {type: consonant, ipa: "v", example: vat}
  th: {type: consonant, ipa: "θ", example: thin}
  dh: {type: consonant, ipa: "ð", example: this}
  t:  {type: consonant, ipa: "t", example: tap}
  d:  {type: consonant, ipa: "d", example: dog}
  dx: {type: consonant, ipa: "ɾ", example: butter}
  s:  {type: consonant, ipa: "s", example: sip}
  z:  {type: consonant, ipa: "z", example: zip}
  sh: {type: consonant, ipa: "ʃ", example: ship}
  zh: {type: consonant, ipa: "ʒ", example: measure}
  ch: {type: consonant, ipa: "tʃ", example: chip}
  jh: {type: consonant, ipa: "dʒ", example: joy}
  k:  {type: consonant, ipa: "k", example: cat}
  g:  {type: consonant, ipa: "ɡ", example: go}
  ng: {type: consonant, ipa: "ŋ", example: sing}
  n:  {type: consonant, ipa: "n", example: net}
  en: {type: consonant, ipa: "n̩", example: button}
  nx: {type: consonant, ipa: "ɾ̃", example: winner}
  l:  {type: consonant, ipa: "l", example: let}
  el: {type: consonant, ipa: "l̩", example: bottle}
  r:  {type: consonant, ipa: "ɹ", example: red}
  w:  {type: consonant, ipa: "w", example: wet}
  y:  {type: consonant, ipa: "j", example: yes}
  hh: {type: consonant, ipa: "h", example: hat}
  hv: {type: consonant, ipa: "ɦ", example: ahead}
classes:
  bilabial: [p, b, m, em]            # MPEG-4 viseme 1 (PP), Fisher's /p b m/
  labiodental: [f, v]                # viseme 2 (FF)
  protruded: [sh, zh, ch, jh, w, r]  # /ʃ ʒ tʃ dʒ/ protruded (viseme 6), /w/, and /ɹ/'s own rounding (docs/sources.md#english-lips)
files:
  coarticulation: coarticulation.yaml
  consonant_groups: consonant-groups.yaml
  correlation: correlation.yaml
  symbols: symbols.yaml
  viseme_map: visemes-from-it.yaml
  visemes:
    neutral: ../../visemes/en/neutral.yaml     # built: moue kb map-visemes --lang en
    joy: ../../visemes/en/joy.yaml             # derived: moue kb derive-emotions --lang en
    surprise: ../../visemes/en/surprise.yaml
    fear: ../../visemes/en/fear.yaml
    anger: ../../visemes/en/anger.yaml
    disgust: ../../visemes/en/disgust.yaml
    sadness: ../../visemes/en/sadness.yaml
festival:
  voice: voice_kal_diphone
  encoding: latin-1
  packages: [festival, festvox-kallpc16k]
speech_rate:
  normal: 12.5
  source: "observed: voice_kal_diphone reads a 58-word paragraph at 211 phones in 16.8 s of speech (pauses excluded) = 12.5 phones/s"
# The tables hold contexts for one representative of each Italian measurement class; the other
# symbols use that representative's entries (as contexts, and as phonemes when they have no entry).
viseme_fallbacks:
  # vowel contexts of consonants: the Italian a e i o u
  ae: aa
  ah: aa
  ax: aa
  aw: aa
  ay: aa
  ih: iy
  ey: iy
  er: eh
  axr: eh
  ow: ao
  oy: ao
  uh: uw
  # consonant contexts of vowels, and consonants without targets of their own
  em: m
  th: d            # dental fricatives: the d=s=z=th class of the Greta data; the tongue shows, the lips do not differ
  dh: d
  dx: d
  zh: sh
  jh: ch
  ng: g            # the n=k=g class
  hh: g            # /h/ takes the lips of the next vowel, as the open lingual class does
  hv: g
  en: n
  nx: n
  el: l
espeak:                         # --speech espeak: espeak-ng (GPL-3, Debian espeak-ng), its IPA through symbols.yaml's ipa
  voice: en-us
  alphabet: ipa
