file: rules/emotions.yaml
old: "  joy: [{at: 0.5, emotion: mild-joy,"
new: "  joy: [{at: 0.5, emotion: mild-jyo,"
exit: 1
expected: |
  rules/emotions.yaml:155:28: KB025 unknown emotion 'mild-jyo'; did you mean 'mild-joy'?
