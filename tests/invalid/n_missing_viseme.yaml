file: rules/it/language.yaml
old: "  nf: f          # labiodental nasal: lower lip under the teeth, as f\n"
new: ""
exit: 1
expected: |
  rules/it/language.yaml:82:3: KB027 'nf' has no consonant targets in visemes/it/neutral.yaml and 6 other table(s) and no fallback; 12 vowel(s) miss it as a context: add 'nf: <a measured consonant>' under viseme_fallbacks
