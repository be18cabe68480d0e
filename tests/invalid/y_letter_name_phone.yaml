file: rules/it/speech.yaml
old: "names: {b: b i1, c: tS i1,"
new: "names: {b: b i1, c: ch i1,"
exit: 1
expected: |
  rules/it/speech.yaml:468:23: KB020 letter_names: 'c': unknown phone 'ch'
