file: rules/qualifiers.yaml
old: "strong: {compression: 1.3,"
new: "strong: {compression: \"1.3\","
exit: 1
expected: |
  rules/qualifiers.yaml:10:25: KB012 tension.strong.compression: Input should be a valid number, got '1.3'
