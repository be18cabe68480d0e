file: rules/emotions.yaml
old: "  joy: [{up_to: 0.6, emotion: mild-joy}"
new: "  joy: [{up_to: 0.6, emotion: mild-jyo}"
exit: 1
expected: |
  rules/emotions.yaml:145:31: KB025 unknown emotion 'mild-jyo'; did you mean 'mild-joy'?
