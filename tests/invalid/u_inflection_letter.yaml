file: rules/it/speech.yaml
old: "inflection: {a: [e, o, i, ere],"
new: "inflection: {a: [e, \xF6, i, ere],"
exit: 1
expected: |
  rules/it/speech.yaml:431:21: KB020 inflection: 'ö' is not a letter of the alphabet
