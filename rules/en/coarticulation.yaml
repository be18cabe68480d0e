# yaml-language-server: $schema=../../schemas/coarticulation.schema.json
# English vowel influence over consonants (paper §8 for Italian: u > o > i > e > a). Argued from the
# literature: rounding is the strongest and longest-reaching labial gesture (protrusion starts as early
# as the first consonant of a cluster, docs/sources.md#gestural-coarticulation), English rounds only its back vowels
# /u ʊ ɔ oʊ/ (§7.3), spreading ranks next and opening last (the Italian orders of §2.2). English vowels
# rank with the Italian vowel their targets come from (visemes-from-it.yaml).
provenance:
  kind: derived
  source: "paper §8 hierarchy, transferred through the vowel mapping of visemes-from-it.yaml; docs/sources.md#greta-coarticulation-rules, docs/sources.md#gestural-coarticulation, docs/sources.md#english-lips"
  rule: "each English vowel takes the level of its Italian source vowel; diphthongs that of their first vowel"
hierarchy:
  - [uw, uh]
  - [ow, ao, oy]
  - [iy, ih, ey]
  - [eh, ae, er, axr]
  - [aa, ah, ax, aw, ay]
slopes:
  strong: 4.5
  mild: 3.5
  weak: 2.5
characterises:
  uw: [LW, UP, LP, CR]
  uh: [LW, UP, LP, CR]
  ow: [LW, UP, LP, CR]
  ao: [LW, UP, LP, CR]
  oy: [LW, UP, LP, CR]
  iy: [LW]
  ih: [LW]
  ey: [LW]
  eh: [LW]
  ae: [LW]
  er: [UP, LP]
  axr: [UP, LP]
  aa: [ULH, LLH, JAW]
  ah: [ULH, LLH, JAW]
  aw: [ULH, LLH, JAW]
  ay: [ULH, LLH, JAW]
  ax: []
one_characterises: strong
both_characterise: [linear, mild, strong]
none_characterises: linear
