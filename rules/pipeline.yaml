# yaml-language-server: $schema=../schemas/pipeline.schema.json
# The lip model (paper §6.1): the ordered passes from timed phonemes to lip FAPs. Order is data:
# `moue validate` checks that every pass's inputs are produced by an earlier pass.
# Each pass is {pass: NAME, method: NAME.vN, params: {...}}; see rules/README.md for every method.
comment: "paper §6.1: targets -> emotion -> qualifiers -> coarticulation -> correlation -> speech rate -> Hermite interpolation"
passes:
  - pass: targets                  # §6: target points of each viseme in its context
    method: lookup.v1
  - pass: emotion_blend            # §7: 7x7 emotion matrices
    method: matrix.v1
  - pass: qualifiers               # §7.1: tension and articulation degrees
    method: tension_articulation.v1
  - pass: consonant_coarticulation # §8, eq. 1: logistic influence of the vowel hierarchy
    method: logistic.v1
  - pass: vowel_coarticulation     # §8: consonant groups act on vowel targets
    method: consonant_groups.v1
  - pass: correlation              # §8: lip compression, stretching
    method: rules.v1
  - pass: speech_rate              # §8.1: fast speech pulls targets toward rest
    method: undershoot.v1
  - pass: interpolation            # §8: Hermite interpolation through the key points
    method: hermite.v1
    params: {tangents: monotone, closures: [bilabial]}
  - pass: fap_mapping              # the 7 parameters -> MPEG-4 lip and jaw FAPs
    method: linear.v1
