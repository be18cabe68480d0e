file: rules/it/language.yaml
old: "  correlation: correlation.yaml"
new: "  correlation: correlations.yaml"
exit: 1
expected: |
  rules/it/language.yaml:58:16: KB003 file 'correlations.yaml' named by files.correlation not found
