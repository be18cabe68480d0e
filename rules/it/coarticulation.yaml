# yaml-language-server: $schema=../../schemas/coarticulation.schema.json
# Consonant coarticulation (paper §8, eq. 1): in V1 C1...Cn V2 each consonant's target on a parameter
# is k * (Ci in the context of V1) + (1 - k) * (Ci in the context of V2); k comes from the logistic
# function whose slope is the degree of influence of the dominant vowel on that parameter.
provenance:
  kind: derived
  source: "paper §8 (hierarchy u > o > i > e > a; vowels act on the parameters that characterise them); slopes from Greta LipModel.java (docs/sources.md#greta-logistic); which vowel characterises which parameter from the dominance orders of Greta CalculationCoarticulation.java (docs/sources.md#greta-coarticulation-rules)"
  rule: "E and O rank with e and o (LipData does not distinguish them, docs/sources.md#greta-lipdata); both_characterise indexed by distance in the hierarchy: same level linear, adjacent mild, further strong"
hierarchy:
  - [u]
  - [o, O]
  - [i]
  - [e, E]
  - [a]
slopes:
  strong: 4.5
  mild: 3.5
  weak: 2.5
characterises:
  u: [LW, UP, LP, CR]     # rounding and protrusion (docs/sources.md#greta-coarticulation-rules: rounding u,o > a,e,i)
  o: [LW, UP, LP, CR]
  O: [LW, UP, LP, CR]
  i: [LW]                 # spreading (width: e,i,o,u > a)
  e: [LW]
  E: [LW]
  a: [ULH, LLH, JAW]      # opening (a > e,o > i,u)
one_characterises: strong   # Fig. 7: /'o/ exerts a strong influence on UP of /s t r/ in /'ostra/
both_characterise: [linear, mild, strong]
none_characterises: linear
