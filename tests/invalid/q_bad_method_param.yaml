file: rules/pipeline.yaml
old: "    params: {tangents: monotone, closures: [bilabial]}"
new: "    params: {tangent: monotone, closures: [bilabial]}"
exit: 1
expected: |
  rules/pipeline.yaml:23:14: KB010 unknown key 'tangent' in passes.7.params; did you mean 'tangents'?
