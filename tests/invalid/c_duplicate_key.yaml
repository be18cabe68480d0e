file: rules/it/language.yaml
old: "  p:  {type: consonant, ipa: \"p\", example: pane}\n"
new: "  p:  {type: consonant, ipa: \"p\", example: pane}\n  p:  {type: consonant}\n"
exit: 1
expected: |
  rules/it/language.yaml:28:3: KB002 duplicate key 'p' (first defined at line 27)
