# yaml-language-server: $schema=../../schemas/viseme-map.schema.json
# The neutral viseme table of 'ja', built from the measured 'it' one by nearest phonetic features
# (moue kb new ja --espeak; rules/ipa-features.yaml). Refine a phoneme's `source`, `scale`, `add`, then
# moue kb map-visemes --lang ja && moue kb derive-emotions --lang ja.
provenance:
  kind: derived
  source: "the measured it table, rules/ipa-features.yaml (IPA chart 2020)"
  rule: "each phoneme from the source phoneme with the nearest features (vowels: |height| + 2|backness| + 4 rounding; consonants: 3|place| + 2 manner (1 for a kindred manner: liquids; stops and affricates; fricatives and affricates) + voicing); front rounded vowels from the back rounded one of their height, protrusion x 0.9"
source_language: "it"
vowels:
  "a": {source: "a1", note: "nearest features: height 6, backness 0, unrounded"}
  "e": {source: "e1", note: "nearest features: height 2, backness 0, unrounded"}
  "i": {source: "i1", note: "nearest features: height 0, backness 0, unrounded"}
  "o": {source: "o1", note: "nearest features: height 2, backness 2, rounded"}
  "u": {source: "u1", note: "nearest features: height 0, backness 2, rounded"}
  "ɯ": {source: "i1", note: "nearest features: height 0, backness 2, unrounded"}
consonants:
  "b": {source: "b", note: "nearest features: bilabial plosive, voiced"}
  "d": {source: "d", note: "nearest features: alveolar plosive, voiced"}
  "h": {source: "k", note: "nearest features: glottal fricative, voiceless"}
  "j": {source: "g", note: "nearest features: palatal approximant, voiced; not w, whose lips are rounded in the data (an unrounded consonant)"}
  "k": {source: "k", note: "nearest features: velar plosive, voiceless"}
  "m": {source: "m", note: "nearest features: bilabial nasal, voiced"}
  "n": {source: "n", note: "nearest features: alveolar nasal, voiced"}
  "p": {source: "p", note: "nearest features: bilabial plosive, voiceless"}
  "s": {source: "s", note: "nearest features: alveolar fricative, voiceless"}
  "t": {source: "t", note: "nearest features: alveolar plosive, voiceless"}
  "ts": {source: "s", note: "nearest features: alveolar affricate, voiceless"}
  "tɕ": {source: "tS", note: "nearest features: alveolopalatal affricate, voiceless"}
  "w": {source: "w", note: "nearest features: labial-velar approximant, voiced"}
  "ç": {source: "s", note: "nearest features: palatal fricative, voiceless; not S, whose lips are rounded in the data (an unrounded consonant)"}
  "ɕ": {source: "S", note: "nearest features: alveolopalatal fricative, voiceless"}
  "ɡ": {source: "g", note: "nearest features: velar plosive, voiced"}
  "ɸ": {source: "f", note: "nearest features: bilabial fricative, voiceless"}
  "ɽ": {source: "r", note: "nearest features: retroflex tap, voiced"}
contexts:
  "a": "a"
  "b": "b"
  "d": "d"
  "e": "e"
  "h": "k"
  "i": "i"
  "j": "g"
  "k": "k"
  "m": "m"
  "n": "n"
  "o": "o"
  "p": "p"
  "pause": "pause"
  "s": "s"
  "t": "t"
  "ts": "s"
  "tɕ": "tS"
  "u": "u"
  "w": "w"
  "ç": "s"
  "ɕ": "S"
  "ɡ": "g"
  "ɯ": "i"
  "ɸ": "f"
  "ɽ": "r"
