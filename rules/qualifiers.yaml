# yaml-language-server: $schema=../schemas/qualifiers.schema.json
# Expressivity qualifiers of the lips (paper §7.1) and the speech-rate scaling (paper §8.1).
# The paper names the degrees but publishes no numbers (phonetics.md §8, gaps 2 and 6): the values
# below are proposed defaults, to be calibrated on data.
provenance:
  kind: proposed
  source: "paper §7.1 (Tension Degree strong/normal/light, Articulation Degree hyper/medium/hypo), §8.1; phonetics.md §1.5 (stressed/unstressed lip-opening ratio 1.6 bounds the hyper/hypo range), §5 (Lindblom undershoot: at 1.5x normal rate vowel LO reaches 75-85%)"
  rule: "tension scales compression (negative ULH/LLH) and stretching (positive LW); articulation scales every target's distance from rest"
tension:
  strong: {compression: 1.3, stretching: 1.2}
  normal: {compression: 1.0, stretching: 1.0}
  light:  {compression: 0.8, stretching: 0.85}
articulation:
  hyper:  {amplitude: 1.15}
  medium: {amplitude: 1.0}
  hypo:   {amplitude: 0.75}
# An emotion change inside an utterance ramps over 0.25 s (within the 200-500 ms emotion onsets of
# phonetics.md §6.2) instead of jumping at a segment boundary.
emotion_transition: 0.25
default_tension: normal
default_articulation: medium
speech_rate:
  points:
    - {ratio: 1.0, factor: 1.0}    # normal and slow speech: targets fully reached
    - {ratio: 1.5, factor: 0.8}    # phonetics.md §5: 75-85% of the target at 1.5x normal rate
    - {ratio: 2.5, factor: 0.6}
  keep: {class: bilabial}          # bilabial closure is always kept (phonetics.md §5)
  source: "paper §8.1; phonetics.md §5 [proposed default]"
