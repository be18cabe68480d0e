file: rules/it/speech.yaml
old: "prefixes: [ri, re,"
new: "prefixes: [r\xF6, re,"
exit: 1
expected: |
  rules/it/speech.yaml:456:12: KB020 prefix 'rö' has a letter outside the alphabet
