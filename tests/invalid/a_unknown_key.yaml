file: rules/it/correlation.yaml
old: "    comment: \"Lip compression"
new: "    coment: \"Lip compression"
exit: 1
expected: |
  rules/it/correlation.yaml:17:5: KB010 unknown key 'coment' in rules.1; did you mean 'comment'?
