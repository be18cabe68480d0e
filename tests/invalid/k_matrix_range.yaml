file: rules/emotions.yaml
old: "      joy:      {ULH: 1, LLH: 1, JAW: 1, LW: 0.8, UP: 0.9, LP: 0.9, CR: 0.8}"
new: "      joy:      {ULH: 1, LLH: 1, JAW: 1, LW: 1.8, UP: 0.9, LP: 0.9, CR: 0.8}"
exit: 1
expected: |
  rules/emotions.yaml:89:46: KB012 emotions.mild-joy.matrix.joy.LW: Input should be less than or equal to 1, got 1.8
