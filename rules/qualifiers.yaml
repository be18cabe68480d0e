# yaml-language-server: $schema=../schemas/qualifiers.schema.json
# Expressivity qualifiers of the lips (paper §7.1) and the speech-rate scaling (paper §8.1).
# The paper names the degrees but publishes no numbers (docs/sources.md#gaps, gaps 2 and 6): the values
# below are proposed defaults, to be calibrated on data.
provenance:
  kind: proposed
  source: "paper §7.1 (Tension Degree strong/normal/light, Articulation Degree hyper/medium/hypo), §8.1; docs/sources.md#greta-lipdata (stressed/unstressed lip-opening ratio 1.6 bounds the hyper/hypo range), docs/sources.md#speech-rate (Lindblom undershoot: at 1.5x normal rate vowel LO reaches 75-85%)"
  rule: "tension scales compression (negative ULH/LLH) and stretching (positive LW); articulation scales every target's distance from rest"
tension:
  strong: {compression: 1.3, stretching: 1.2}
  normal: {compression: 1.0, stretching: 1.0}
  light:  {compression: 0.8, stretching: 0.85}
articulation:
  hyper:  {amplitude: 1.15}
  medium: {amplitude: 1.0}
  hypo:   {amplitude: 0.75}
default_tension: normal
default_articulation: medium
# Paper §8.1: "at a fast speech rate, lip movement amplitude is reduced while at a slow rate it is
# well pronounced (lip height is wider when an open vowel occurs or lip compression is stronger when a
# bilabial consonant is uttered)". No published percentage was found (docs/sources.md#speech-rate): the slow-side
# points are proposed, symmetric in spirit to the fast side's 75-85 % at 1.5x.
speech_rate:
  points:
    - {ratio: 0.5, factor: 1.0}    # slow: the targets fully reached, never passed (issue 30: the
    - {ratio: 1.0, factor: 1.0}    #   measured targets are the data's; normal: reached as well)
    - {ratio: 1.5, factor: 0.8}    # docs/sources.md#speech-rate: 75-85% of the target at 1.5x normal rate
    - {ratio: 2.5, factor: 0.6}
  keep: {class: bilabial}          # bilabial closure is always kept (docs/sources.md#speech-rate)
  compression:                     # bilabial compression: stronger when slow, weaker when fast [proposed]
    - {ratio: 0.5, factor: 1.3}
    - {ratio: 1.0, factor: 1.0}
    - {ratio: 1.5, factor: 0.8}
    - {ratio: 2.5, factor: 0.6}
  source: "paper §8.1; docs/sources.md#speech-rate [proposed default]"
