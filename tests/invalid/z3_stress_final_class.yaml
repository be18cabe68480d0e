file: rules/it/speech.yaml
old: "final_class: C, min_final: 2, min_vowels: 2,"
new: "final_class: CONS, min_final: 2, min_vowels: 2,"
exit: 1
expected: |
  rules/it/speech.yaml:191:21: KB021 stress rule 'it.s.consonant_cluster_final': 'CONS' is not a letter class
