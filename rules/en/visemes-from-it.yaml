# yaml-language-server: $schema=../../schemas/viseme-map.schema.json
# The English neutral viseme table, built from the measured Italian one (`moue kb map-visemes --lang en`).
# Mapping: Greta's MaryTTSConstants English -> Italian lip targets (docs/sources.md#greta-new-language); adjustments:
# the suggested English targets of docs/sources.md#english-lips [proposed defaults there], and for /ɹ/ and /j/ the
# corrections of Greta's known weaknesses that §7.2 names. Diphthongs are two targets: the second
# vowel's apex is the offset-side value.
provenance:
  kind: derived
  source: "docs/sources.md#greta-new-language (Greta MaryTTSConstants.java mapping) and docs/sources.md#english-lips (suggested English targets)"
  rule: "table value = Italian source value x scale + add; contexts mapped as listed"
source_language: "it"
vowels:
  iy: {source: i1, note: "tense /i/ = stressed Italian i (Greta i -> i1)"}
  ih: {source: i, scale: {ULH: 0.8, LLH: 0.8, LW: 0.8}, note: "§7.3: /ɪ/ = i x 0.8 (LO and LW)"}
  ey: {source: e1, to: i1, note: "§7.3: /eɪ/ = e -> i (Greta EI -> e+i)"}
  eh: {source: E1, note: "§7.3: /ɛ/ = e; Greta E -> E1"}
  ae: {source: a, scale: {ULH: 1.1, LLH: 1.1}, add: {LW: 0.8}, note: "§7.3: /æ/ = a with LW +0.8, LO x 1.1"}
  aa: {source: a1, scale: {ULH: 0.9, LLH: 0.9, JAW: 0.9}, note: "§7.3: /ɑ/ = a1 x 0.9"}
  ah: {source: a, scale: {ULH: 0.9, LLH: 0.9, JAW: 0.9}, note: "§7.3: /ʌ/ = a x 0.9"}
  ao: {source: O1, scale: {ULH: 0.9, LLH: 0.9, JAW: 0.9, UP: 0.9, LP: 0.9}, note: "§7.3: /ɔ/ = o1 x 0.9"}
  ow: {source: o1, to: u1, note: "§7.3: /oʊ/ = o -> u"}
  uh: {source: u, scale: {LW: 0.5, UP: 0.5}, note: "§7.3: /ʊ/ = u with LW x 0.5, ULP x 0.5"}
  uw: {source: u1, note: "§7.3: /u/ = u; tense, as the stressed Italian u"}
  ax: {source: a, scale: {ULH: 0.5, LLH: 0.5, JAW: 0.5, LW: 0.0, UP: 0.0, LP: 0.0},
       note: "§7.3: /ə/ = a x 0.5 (LO and JAW), LW 0, ULP 0 (reduced vowels must not get the full /a/, §7.2)"}
  axr: {source: e, scale: {ULH: 0.7, LLH: 0.7, JAW: 0.7}, add: {UP: 0.5, LP: 0.3},
        note: "§7.3: /ɝ/ = e opening with half the protrusion of w (reduced)"}
  er: {source: e, add: {UP: 0.5, LP: 0.3}, note: "§7.3: /ɝ/ = e opening with half the protrusion of w"}
  aw: {source: a1, to: u1, note: "diphthong a -> u (Greta aU -> a1; §7.2: two successive targets)"}
  ay: {source: a1, to: i1, note: "diphthong a -> i (Greta AI -> a+i)"}
  oy: {source: o1, to: i1, note: "diphthong o -> i (Greta OI -> o+i)"}
consonants:
  p: {source: p}
  b: {source: b}
  m: {source: m}
  f: {source: f}
  v: {source: v}
  t: {source: t}
  d: {source: d}
  s: {source: s}
  z: {source: z}
  sh: {source: S, note: "Greta S -> SS"}
  ch: {source: tS}
  k: {source: k}
  g: {source: g}
  n: {source: n}
  l: {source: l}
  r: {source: r, add: {LW: -1.0, UP: 0.8, LP: 0.5},
      note: "English /ɹ/ has its own lip rounding and protrusion (docs/sources.md#english-lips; §7.2 names its loss as a weakness of the Greta mapping)"}
  w: {source: w}
  y: {source: d, add: {LW: 0.5}, note: "/j/ is spread, not rounded (§7.2: Greta's j -> y wrongly adds rounding); lingual, so the d class"}
contexts:
  pause: pause
  aa: a
  eh: e
  iy: i
  ao: o
  uw: u
  p: p
  b: b
  m: m
  f: f
  v: v
  t: t
  d: d
  s: s
  z: z
  sh: S
  ch: tS
  k: k
  g: g
  n: n
  l: l
  r: r
  w: w
  y: d
