file: rules/it/speech.yaml
old: "inflection: {a: [e, o, i],"
new: "inflection: {a: [e, \xF6, i],"
exit: 1
expected: |
  rules/it/speech.yaml:178:21: KB020 inflection: 'ö' is not a letter of the alphabet
