file: rules/pipeline.yaml
old: "  - pass: correlation "
new: "  - pass: corelation "
exit: 1
expected: |
  rules/pipeline.yaml:17:11: KB024 unknown pass 'corelation'; available: targets, emotion_blend, qualifiers, consonant_coarticulation, vowel_coarticulation, correlation, speech_rate, interpolation, fap_mapping; did you mean 'correlation'?
