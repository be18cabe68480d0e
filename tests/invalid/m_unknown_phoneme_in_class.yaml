file: rules/it/language.yaml
old: "  bilabial: [p, b, m]"
new: "  bilabial: [p, b, mm]"
exit: 1
expected: |
  rules/it/language.yaml:52:20: KB020 unknown phoneme 'mm' (language 'it'); did you mean 'm'?
