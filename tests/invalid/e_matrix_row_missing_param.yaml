file: rules/emotions.yaml
old: "      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0.2, UP: 0.1, LP: 0.1, CR: 0.2}"
new: "      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0.2, UP: 0.1, LP: 0.1}"
exit: 1
expected: |
  rules/emotions.yaml:88:17: KB011 missing required key 'CR' in emotions.mild-joy.matrix.neutral
