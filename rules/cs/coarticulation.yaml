# yaml-language-server: $schema=../../schemas/coarticulation.schema.json
# Consonant coarticulation (paper §8, eq. 1): in V1 C1...Cn V2 each consonant's target on a parameter
# is k * (Ci in the context of V1) + (1 - k) * (Ci in the context of V2); k comes from the logistic
# function whose slope is the degree of influence of the dominant vowel on that parameter.
provenance:
  kind: derived
  source: "paper §8 (hierarchy u > o > i > e > a; vowels act on the parameters that characterise them); slopes from Greta LipModel.java (docs/sources.md#greta-logistic); which vowel characterises which parameter from the dominance orders of Greta CalculationCoarticulation.java (docs/sources.md#greta-coarticulation-rules)"
  rule: "a long vowel ranks with its short one (same quality; the paper's order is by vowel quality); both_characterise indexed by distance in the hierarchy: same level linear, adjacent mild, further strong"
hierarchy:
  - [u, "u:"]
  - [o, "o:"]
  - [i, "i:"]
  - [e, "e:"]
  - [a, "a:"]
slopes:
  strong: 4.5
  mild: 3.5
  weak: 2.5
characterises:
  u: [LW, UP, LP, CR]     # rounding and protrusion (docs/sources.md#greta-coarticulation-rules: rounding u,o > a,e,i)
  "u:": [LW, UP, LP, CR]
  o: [LW, UP, LP, CR]
  "o:": [LW, UP, LP, CR]
  i: [LW]                 # spreading (width: e,i,o,u > a)
  "i:": [LW]
  e: [LW]
  "e:": [LW]
  a: [ULH, LLH, JAW]      # opening (a > e,o > i,u)
  "a:": [ULH, LLH, JAW]
one_characterises: strong   # Fig. 7: /'o/ exerts a strong influence on UP of /s t r/ in /'ostra/
both_characterise: [linear, mild, strong]
none_characterises: linear
