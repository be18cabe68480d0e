# yaml-language-server: $schema=../../schemas/viseme-map.schema.json
# The neutral viseme table of 'es', built from the measured 'it' one by nearest phonetic features
# (moue kb new es --espeak; rules/ipa-features.yaml). Refine a phoneme's `source`, `scale`, `add`, then
# moue kb map-visemes --lang es && moue kb derive-emotions --lang es.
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
  "ɛ": {source: "E1", note: "nearest features: height 4, backness 0, unrounded"}
  "ɪ": {source: "e1", note: "nearest features: height 1, backness 0, unrounded"}
consonants:
  "b": {source: "b", note: "nearest features: bilabial plosive, voiced"}
  "d": {source: "d", note: "nearest features: alveolar plosive, voiced"}
  "f": {source: "f", note: "nearest features: labiodental fricative, voiceless"}
  "j": {source: "g", note: "nearest features: palatal approximant, voiced; not w, whose lips are rounded in the data (an unrounded consonant)"}
  "k": {source: "k", note: "nearest features: velar plosive, voiceless"}
  "l": {source: "l", note: "nearest features: alveolar lateral, voiced"}
  "m": {source: "m", note: "nearest features: bilabial nasal, voiced"}
  "n": {source: "n", note: "nearest features: alveolar nasal, voiced"}
  "p": {source: "p", note: "nearest features: bilabial plosive, voiceless"}
  "s": {source: "s", note: "nearest features: alveolar fricative, voiceless"}
  "t": {source: "t", note: "nearest features: alveolar plosive, voiceless"}
  "tʃ": {source: "tS", note: "nearest features: postalveolar affricate, voiceless"}
  "w": {source: "w", note: "nearest features: labial-velar approximant, voiced"}
  "x": {source: "k", note: "nearest features: velar fricative, voiceless"}
  "ð": {source: "v", note: "nearest features: dental fricative, voiced"}
  "ɣ": {source: "g", note: "nearest features: velar fricative, voiced"}
  "ɲ": {source: "n", note: "nearest features: palatal nasal, voiced"}
  "ɾ": {source: "r", note: "nearest features: alveolar tap, voiced"}
  "ʎ": {source: "l", note: "nearest features: palatal lateral, voiced; not w, whose lips are rounded in the data (an unrounded consonant)"}
  "ʝ": {source: "z", note: "nearest features: palatal fricative, voiced; not S, whose lips are rounded in the data (an unrounded consonant)"}
  "β": {source: "v", note: "nearest features: bilabial fricative, voiced"}
  "θ": {source: "f", note: "nearest features: dental fricative, voiceless"}
contexts:
  "a": "a"
  "b": "b"
  "d": "d"
  "e": "e"
  "f": "f"
  "i": "i"
  "j": "g"
  "k": "k"
  "l": "l"
  "m": "m"
  "n": "n"
  "o": "o"
  "p": "p"
  "pause": "pause"
  "s": "s"
  "t": "t"
  "tʃ": "tS"
  "u": "u"
  "w": "w"
  "x": "k"
  "ð": "v"
  "ɛ": "a"
  "ɣ": "g"
  "ɪ": "e"
  "ɲ": "n"
  "ɾ": "r"
  "ʎ": "l"
  "ʝ": "z"
  "β": "v"
  "θ": "f"
