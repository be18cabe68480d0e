file: expressions/face.yaml
old: "  - {param: JAW, faps: [open_jaw], gain: 11}"
new: "  - {param: JAW, faps: [open_jwa], gain: 11}"
exit: 1
expected: |
  expressions/face.yaml:11:25: KB023 unknown FAP 'open_jwa'; did you mean 'open_jaw'?
