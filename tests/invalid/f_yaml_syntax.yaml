file: rules/it/consonant-groups.yaml
old: "    parameters: [ULH, LLH, JAW]\n"
new: "    parameters: [ULH, LLH, JAW\n"
exit: 1
expected: |
  rules/it/consonant-groups.yaml:14:11: KB001 YAML syntax error: while parsing a flow sequence: did not find expected ',' or ']'
