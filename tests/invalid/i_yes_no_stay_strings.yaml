file: rules/qualifiers.yaml
old: "default_tension: normal"
new: "default_tension: no"
exit: 1
expected: |
  rules/qualifiers.yaml:17:18: KB012 default_tension: 'no' is not one of the degrees defined above (strong, normal, light)
