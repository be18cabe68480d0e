file: rules/it/speech.yaml
old: "endings: [log\xECa, log\xECe,"
new: "endings: [l\xF2g\xECa, log\xECe,"
exit: 1
expected: |
  rules/it/speech.yaml:289:37: KB020 accented ending 'lògìa' must mark its stressed vowel with one accent (it has 2)
