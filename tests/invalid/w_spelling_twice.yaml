file: rules/it/speech.yaml
old: "dov\xE9vano,\n           dovr\xE8i"
new: "dov\xE9vano,\n           potr\xE9i"
exit: 1
expected: |
  rules/it/speech.yaml:603:12: KB020 spellings: 'potrei' is spelled both 'potrèi' and 'potréi'
