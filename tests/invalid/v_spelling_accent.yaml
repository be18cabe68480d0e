file: rules/it/speech.yaml
old: "potere: [p\xF2sso, pu\xF2i,"
new: "potere: [posso, pu\xF2i,"
exit: 1
expected: |
  rules/it/speech.yaml:597:12: KB020 spellings: 'posso' must mark its stressed vowel with one accent (it has 0)
