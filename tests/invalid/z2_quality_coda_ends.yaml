file: rules/it/speech.yaml
old: "coda_ends: [j],"
new: "coda_ends: [jj],"
exit: 1
expected: |
  rules/it/speech.yaml:397:67: KB020 quality rule 'it.q.o_before_glide': coda_ends 'jj' is not a consonant phoneme; did you mean 'j'?
