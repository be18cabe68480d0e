# yaml-language-server: $schema=../../schemas/viseme-map.schema.json
# Czech: no measured Czech lip targets are available (docs/sources.md#gaps), so the table is built from the
# measured Italian one. Czech vowels keep their quality in unstressed syllables and differ by length:
# a long vowel takes the Italian stressed vowel (longer and fully articulated: LO about 1.6 times the
# unstressed one, docs/sources.md#greta-lipdata), a short one the Italian unstressed vowel of the same quality
# (similar durations: Czech short 77-99 ms, Italian unstressed 60-67 ms, stressed 65-102 ms;
# speech.yaml, docs/sources.md#festival-italian-durations). Consonants take the Italian consonant of the same place and manner;
# the palatal, velar and glottal ones take the lingual class whose lips come from the vowel
# (docs/sources.md#greta-lipdata: n=r=k=g, lingual consonants take LW and protrusion from the vowel).
provenance:
  kind: derived
  source: "the measured Italian table (Greta LipData.xml, visemes/it/neutral.yaml); docs/sources.md#greta-lipdata, docs/sources.md#greta-lipdata, docs/sources.md#festival-italian-durations"
  rule: "Czech long vowel = Italian stressed vowel of the same quality, short = Italian unstressed; consonants by place and manner; contexts likewise"
source_language: "it"
vowels:
  a: {source: a}
  "a:": {source: a1}
  e: {source: e}
  "e:": {source: e1}
  i: {source: i}
  "i:": {source: i1}
  o: {source: o}
  "o:": {source: o1}
  u: {source: u}
  "u:": {source: u1}
consonants:
  p: {source: p}
  b: {source: b}
  m: {source: m}
  f: {source: f}
  v: {source: v}
  t: {source: t}
  d: {source: d}
  n: {source: n}
  s: {source: s}
  z: {source: z}
  l: {source: l}
  r: {source: r}
  k: {source: k}
  g: {source: g}
  j: {source: j, note: "lingual glide (Italian j: the d class)"}
  c: {source: ts, note: "alveolar affricate, Italian ts"}
  dz: {source: dz}
  "c~": {source: tS, note: "postalveolar affricate: protruded, as Italian tS"}
  "dz~": {source: dZ}
  "s~": {source: S, note: "postalveolar fricative: protruded, as Italian S"}
  "z~": {source: Z}
  "t~": {source: t, note: "palatal stop: the tongue, not the lips; Italian t"}
  "d~": {source: d, note: "palatal stop: Italian d"}
  "n~": {source: J, note: "palatal nasal: Italian J"}
  "n*": {source: ng, note: "velar nasal: Italian ng"}
  ch: {source: k, note: "velar fricative: the lips of the vowel, as k"}
  h: {source: k, note: "glottal fricative: the lips of the vowel, as k"}
  "_": {source: k, note: "glottal stroke between vowels: the lips of the vowels, as k"}
  "r~": {source: r, note: "raised alveolar trill: Italian r"}
  "r~*": {source: r, note: "its voiceless variant: the same lips"}
contexts:
  pause: pause
  a: a
  "a:": a
  e: e
  "e:": e
  i: i
  "i:": i
  o: o
  "o:": o
  u: u
  "u:": u
  p: p
  b: b
  m: m
  f: f
  v: v
  t: t
  d: d
  n: n
  s: s
  z: z
  l: l
  r: r
  k: k
  g: g
  j: d
  c: t
  dz: d
  "c~": tS
  "dz~": tS
  "s~": S
  "z~": S
  "t~": t
  "d~": d
  "n~": n
  "n*": g
  ch: k
  h: k
  "_": pause
  "r~": r
  "r~*": r
