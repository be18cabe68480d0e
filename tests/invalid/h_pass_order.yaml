file: rules/pipeline.yaml
old: "  - pass: emotion_blend            # \xA77: 7x7 emotion matrices\n    method: matrix.v1\n  - pass: qualifiers               # \xA77.1: tension and articulation degrees\n    method: tension_articulation.v1\n  - pass: consonant_coarticulation # \xA78, eq. 1: logistic influence of the vowel hierarchy\n    method: logistic.v1\n"
new: "  - pass: qualifiers               # \xA77.1: tension and articulation degrees\n    method: tension_articulation.v1\n  - pass: consonant_coarticulation # \xA78, eq. 1: logistic influence of the vowel hierarchy\n    method: logistic.v1\n  - pass: emotion_blend            # \xA77: 7x7 emotion matrices\n    method: matrix.v1\n"
exit: 1
expected: |
  rules/pipeline.yaml:13:11: KB024 pass 'emotion_blend' changes 'targets' after 'consonant_coarticulation' has used it; move it before 'consonant_coarticulation'
