file: rules/it/speech.yaml
old: "coda: [\"r t\", \"s s\","
new: "coda: [\"r a\", \"s s\","
exit: 1
expected: |
  rules/it/speech.yaml:414:59: KB020 quality rule 'it.q.o_coda_open': coda 'r a': 'a' is a vowel: a coda holds the consonants before the next vowel
