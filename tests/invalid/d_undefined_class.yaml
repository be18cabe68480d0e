file: rules/it/correlation.yaml
old: "  - id: it.corr.bilabial_compression\n    when: {class: bilabial}"
new: "  - id: it.corr.bilabial_compression\n    when: {class: bilabal}"
exit: 1
expected: |
  rules/it/correlation.yaml:15:19: KB021 unknown phoneme class 'bilabal' (language 'it'); did you mean 'bilabial'?
