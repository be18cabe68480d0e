file: rules/emotions.yaml
old: "  joy:\n    matrix:\n      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}\n      joy:      {ULH: 1,"
new: "  joy:\n    matrix:\n      neutral:  {ULH: 0, LLH: 0, JAW: 0, LW: 0, UP: 0, LP: 0, CR: 0}\n      joy:      {ULH: 0.5,"
exit: 1
expected: |
  rules/emotions.yaml:30:17: KB028 recorded emotion 'joy' must have 1 in its own row for every parameter (paper §7)
