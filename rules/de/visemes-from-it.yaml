# yaml-language-server: $schema=../../schemas/viseme-map.schema.json
# The neutral viseme table of 'de', built from the measured 'it' one by nearest phonetic features
# (moue kb new de --espeak; rules/ipa-features.yaml). Refine a phoneme's `source`, `scale`, `add`, then
# moue kb map-visemes --lang de && moue kb derive-emotions --lang de.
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
  "y": {source: "u1", scale: {UP: 0.9, LP: 0.9}, note: "front rounded: the lips of the back rounded vowel of its height (u1), protrusion x 0.9 (fronting, proposed)"}
  "ø": {source: "o1", scale: {UP: 0.9, LP: 0.9}, note: "front rounded: the lips of the back rounded vowel of its height (o1), protrusion x 0.9 (fronting, proposed)"}
  "œ": {source: "O1", scale: {UP: 0.9, LP: 0.9}, note: "front rounded: the lips of the back rounded vowel of its height (O1), protrusion x 0.9 (fronting, proposed)"}
  "ɑ": {source: "a1", note: "nearest features: height 6, backness 2, unrounded"}
  "ɔ": {source: "O1", note: "nearest features: height 4, backness 2, rounded"}
  "ə": {source: "E1", note: "nearest features: height 3, backness 1, unrounded"}
  "ɛ": {source: "E1", note: "nearest features: height 4, backness 0, unrounded"}
  "ɜ": {source: "E1", note: "nearest features: height 4, backness 1, unrounded"}
  "ɪ": {source: "e1", note: "nearest features: height 1, backness 0, unrounded"}
  "ʊ": {source: "o1", note: "nearest features: height 1, backness 2, rounded"}
consonants:
  "b": {source: "b", note: "nearest features: bilabial plosive, voiced"}
  "d": {source: "d", note: "nearest features: alveolar plosive, voiced"}
  "f": {source: "f", note: "nearest features: labiodental fricative, voiceless"}
  "h": {source: "k", note: "nearest features: glottal fricative, voiceless"}
  "j": {source: "g", note: "nearest features: palatal approximant, voiced; not w, whose lips are rounded in the data (an unrounded consonant)"}
  "k": {source: "k", note: "nearest features: velar plosive, voiceless"}
  "l": {source: "l", note: "nearest features: alveolar lateral, voiced"}
  "m": {source: "m", note: "nearest features: bilabial nasal, voiced"}
  "n": {source: "n", note: "nearest features: alveolar nasal, voiced"}
  "p": {source: "p", note: "nearest features: bilabial plosive, voiceless"}
  "r": {source: "r", note: "nearest features: alveolar trill, voiced"}
  "s": {source: "s", note: "nearest features: alveolar fricative, voiceless"}
  "t": {source: "t", note: "nearest features: alveolar plosive, voiceless"}
  "ts": {source: "s", note: "nearest features: alveolar affricate, voiceless"}
  "v": {source: "v", note: "nearest features: labiodental fricative, voiced"}
  "z": {source: "z", note: "nearest features: alveolar fricative, voiced"}
  "ç": {source: "s", note: "nearest features: palatal fricative, voiceless; not S, whose lips are rounded in the data (an unrounded consonant)"}
  "ɡ": {source: "g", note: "nearest features: velar plosive, voiced"}
  "ɾ": {source: "r", note: "nearest features: alveolar tap, voiced"}
  "ʃ": {source: "S", note: "nearest features: postalveolar fricative, voiceless"}
contexts:
  "a": "a"
  "b": "b"
  "d": "d"
  "e": "e"
  "f": "f"
  "h": "k"
  "i": "i"
  "j": "g"
  "k": "k"
  "l": "l"
  "m": "m"
  "n": "n"
  "o": "o"
  "p": "p"
  "pause": "pause"
  "r": "r"
  "s": "s"
  "t": "t"
  "ts": "s"
  "v": "v"
  "y": "u"
  "z": "z"
  "ç": "s"
  "ø": "o"
  "œ": "o"
  "ɑ": "a"
  "ɔ": "o"
  "ə": "e"
  "ɛ": "a"
  "ɜ": "a"
  "ɡ": "g"
  "ɪ": "e"
  "ɾ": "r"
  "ʃ": "S"
  "ʊ": "o"
