# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (fear), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/en/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang en: rules fear.width, fear.opening"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: fear
vowels:
  "aa":
    "b":
      ULH: {apex: 5.76106, middle: 4.8195, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2419, middle: 8.568, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 8.10411, middle: 7.00245, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 14.4073, middle: 12.4488, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 7.67608, middle: 6.43545, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.6463, middle: 11.4408, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 6.94891, middle: 5.46616, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 12.3536, middle: 9.71762, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 8.12198, middle: 7.0875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 14.4391, middle: 12.6, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 8.12198, middle: 7.0875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 14.4391, middle: 12.6, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 8.59005, middle: 7.85295, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 15.2712, middle: 13.9608, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 24.6917, middle: 17.9957, time: 0.5}
      LW: {apex: 1.90257, middle: 2.0184, time: 0.435, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.76106, middle: 4.8195, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2419, middle: 8.568, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 8.12198, middle: 7.0875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 14.4391, middle: 12.6, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 5.76106, middle: 4.8195, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2419, middle: 8.568, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.32806, middle: 4.2525, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.2498, middle: 7.56, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.6231, middle: 16.4117, time: 0.5}
      LW: {apex: 1.59, middle: 1.5666, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 8.12198, middle: 7.0875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 14.4391, middle: 12.6, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 7.67608, middle: 6.43545, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.6463, middle: 11.4408, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 8.10411, middle: 7.00245, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 14.4073, middle: 12.4488, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 7.67608, middle: 6.43545, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.6463, middle: 11.4408, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 6.94891, middle: 5.46616, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 12.3536, middle: 9.71762, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.94891, middle: 5.46616, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 12.3536, middle: 9.71762, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: -1.828, middle: -2.0766, time: 0.32, rule: "fear.width"}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 7.67608, middle: 6.43545, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.6463, middle: 11.4408, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 7.67608, middle: 6.43545, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.6463, middle: 11.4408, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ae":
    "b":
      ULH: {apex: 3.78543, middle: 2.94525, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.72965, middle: 5.23599, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.4454, middle: 5.0352, time: 0.5}
      LW: {apex: 2.30443, middle: 2.4566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.54727, middle: 4.52321, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.08404, middle: 8.04126, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.5354, middle: 14.2352, time: 0.5}
      LW: {apex: 0.29482, middle: 0.1184, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 5.22118, middle: 4.851, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.28208, middle: 8.62401, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 2.41431, middle: 2.5034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 4.74815, middle: 4.19265, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.44114, middle: 7.45359, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: 2.71403, middle: 2.5934, time: 0.556, rule: "fear.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.76965, middle: 5.57865, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2571, middle: 9.91761, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 2.21443, middle: 2.3666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.76965, middle: 5.57865, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2571, middle: 9.91761, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 2.21443, middle: 2.3666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.34095, middle: 6.27165, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.2728, middle: 11.1496, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, middle: 17.9152, time: 0.5}
      LW: {apex: 2.5934, middle: 2.6834, time: 0.35, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.78543, middle: 2.94525, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.72965, middle: 5.23599, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.4454, middle: 5.0352, time: 0.5}
      LW: {apex: 2.30443, middle: 2.4566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.76965, middle: 5.57865, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2571, middle: 9.91761, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 2.21443, middle: 2.3666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.47843, middle: 3.63825, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.96165, middle: 6.468, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.2454, middle: 10.6352, time: 0.5}
      LW: {apex: 2.30443, middle: 2.4566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.47843, middle: 3.63825, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.96165, middle: 6.468, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.0454, middle: 6.6352, time: 0.5}
      LW: {apex: 2.30443, middle: 2.0966, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.76965, middle: 5.57865, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.2571, middle: 9.91761, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 2.21443, middle: 2.3666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.22118, middle: 4.851, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.28208, middle: 8.62401, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 2.41431, middle: 2.5034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.54727, middle: 4.52321, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.08404, middle: 8.04126, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.5354, middle: 14.2352, time: 0.5}
      LW: {apex: 0.29482, middle: 0.1184, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 5.22118, middle: 4.851, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.28208, middle: 8.62401, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 2.41431, middle: 2.5034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.74815, middle: 4.19265, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.44114, middle: 7.45359, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: 2.71403, middle: 2.5934, time: 0.556, rule: "fear.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.74815, middle: 4.19265, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.44114, middle: 7.45359, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: -0.63403, middle: -1.0066, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.22118, middle: 4.851, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.28208, middle: 8.62401, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 2.41431, middle: 2.5034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 5.22118, middle: 4.851, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.28208, middle: 8.62401, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 2.41431, middle: 2.5034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ah":
    "b":
      ULH: {apex: 3.09717, middle: 2.40975, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.50608, middle: 4.284, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.7205, middle: 3.70081, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.61421, middle: 6.57922, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5}
      LW: {apex: -0.50518, middle: -0.6816, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 4.27187, middle: 3.969, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 7.59444, middle: 7.056, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.88484, middle: 3.43035, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.9064, middle: 6.0984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: 1.91403, middle: 1.7934, time: 0.556, rule: "fear.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.72061, middle: 4.56435, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.39221, middle: 8.1144, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.72061, middle: 4.56435, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.39221, middle: 8.1144, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 5.18805, middle: 5.13135, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.2232, middle: 9.1224, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.2677, middle: 16.1237, time: 0.5}
      LW: {apex: 1.7934, middle: 1.8834, time: 0.35, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.09717, middle: 2.40975, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.50608, middle: 4.284, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.72061, middle: 4.56435, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.39221, middle: 8.1144, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.66417, middle: 2.97675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.51407, middle: 5.292, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.9209, middle: 9.57168, time: 0.5}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.66417, middle: 2.97675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.51407, middle: 5.292, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.6409, middle: 5.97168, time: 0.5}
      LW: {apex: 1.50443, middle: 1.2966, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.72061, middle: 4.56435, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.39221, middle: 8.1144, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.27187, middle: 3.969, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 7.59444, middle: 7.056, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.7205, middle: 3.70081, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.61421, middle: 6.57922, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5}
      LW: {apex: -0.50518, middle: -0.6816, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.27187, middle: 3.969, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 7.59444, middle: 7.056, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.88484, middle: 3.43035, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.9064, middle: 6.0984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: 1.91403, middle: 1.7934, time: 0.556, rule: "fear.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.88484, middle: 3.43035, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.9064, middle: 6.0984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: -1.43403, middle: -1.8066, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.27187, middle: 3.969, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 7.59444, middle: 7.056, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.27187, middle: 3.969, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 7.59444, middle: 7.056, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "fear.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ao":
    "b":
      ULH: {apex: 4.35408, middle: 4.13201, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.74059, middle: 7.3458, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 5.98143, middle: 4.81808, time: 0.294, rule: "fear.opening"}
      LLH: {apex: 10.6337, middle: 8.56548, time: 0.294, rule: "fear.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.235}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 1.4079, middle: 1.32174, time: 0.235}
      LP: {apex: 0.939483, middle: 1.01565, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 5.51196, middle: 4.77698, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 9.79908, middle: 8.4924, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 5.49074, middle: 4.40573, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 9.76128, middle: 7.83241, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 6.06702, middle: 4.69901, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.7858, middle: 8.3538, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.06702, middle: 4.69901, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.7858, middle: 8.3538, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.40235, middle: 5.85428, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 11.382, middle: 10.4076, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 18.5749, middle: 14.0357, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.569411, middle: 0.575192, time: 0.714}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.35408, middle: 4.13201, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.74059, middle: 7.3458, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.06702, middle: 4.69901, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.7858, middle: 8.3538, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.35408, middle: 4.13201, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.74059, middle: 7.3458, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.34633, middle: 4.13201, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 9.50462, middle: 7.3458, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 16.8826, middle: 13.6757, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.675981, middle: 0.55314, time: 0.614}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.06702, middle: 4.69901, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.7858, middle: 8.3538, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.51196, middle: 4.77698, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 9.79908, middle: 8.4924, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 5.98143, middle: 4.81808, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 10.6337, middle: 8.56548, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.7149, middle: 1.03824, time: 0.235}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 5.51196, middle: 4.77698, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 9.79908, middle: 8.4924, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 5.49074, middle: 4.40573, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 9.76128, middle: 7.83241, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.49074, middle: 4.40573, time: 0.2, rule: "fear.opening"}
      LLH: {apex: 9.76128, middle: 7.83241, time: 0.2, rule: "fear.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.2}
      LW: {apex: -2.51208, middle: -2.7066, time: 0.45, rule: "fear.width"}
      UP: {apex: 1.06387, middle: 1.19259, time: 0.8}
      LP: {apex: 0.720266, middle: 0.876149, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.51196, middle: 4.77698, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 9.79908, middle: 8.4924, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 5.51196, middle: 4.77698, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 9.79908, middle: 8.4924, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "aw":
    "b":
      ULH: {apex: 6.40118, middle: 5.355, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 13.0022, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: -3.00514, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 9.00457, middle: 7.7805, offset: 4.28748, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, offset: 7.62217, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, offset: 12.7706, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, offset: -2.33632, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 2.81045, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 1.8692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 3.71984, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 6.61305, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 9.52565, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: -3.01887, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 4.48064, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 7.96559, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 12.9186, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, offset: -3.01615, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: 0.915876, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 9.02442, middle: 7.875, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 13.7138, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: -2.83887, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 9.02442, middle: 7.875, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 13.7138, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: -2.83887, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 9.5445, middle: 8.7255, offset: 4.68295, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.968, middle: 15.512, offset: 8.32524, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 27.4352, middle: 19.9952, offset: 13.8423, time: 0.5}
      LW: {apex: 1.90257, middle: 2.0184, offset: -2.96561, time: 0.435, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.5281, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.0185, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 6.40118, middle: 5.355, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 13.0022, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: -3.00514, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 9.02442, middle: 7.875, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 13.7138, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: -2.83887, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 6.40118, middle: 5.355, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 13.0022, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: -3.00514, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 7.03118, middle: 4.725, offset: 4.84955, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 12.4998, middle: 8.4, offset: 8.62142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 22.9146, middle: 18.2352, offset: 14.6022, time: 0.5}
      LW: {apex: 1.59, middle: 1.5666, offset: -2.19514, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.65235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.03468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 9.02442, middle: 7.875, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 13.7138, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: -2.83887, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 3.71984, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 6.61305, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 9.52565, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: -3.01887, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 9.00457, middle: 7.7805, offset: 4.28748, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, offset: 7.62217, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, offset: 12.7706, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, offset: -2.33632, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 1.27045, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.9692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 3.71984, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 6.61305, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 9.52565, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: -3.01887, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 4.48064, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 7.96559, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 12.9186, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, offset: -3.01615, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: 0.915876, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 4.48064, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 7.96559, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 12.9186, time: 0.6}
      LW: {apex: -1.828, middle: -2.0766, offset: -3.19615, time: 0.32, rule: "fear.width"}
      UP: {apex: 0.258281, middle: 0.422103, offset: 2.10588, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, offset: 1.46428, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 3.71984, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 6.61305, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 9.52565, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: -3.01887, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 3.71984, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 6.61305, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 9.52565, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: -3.01887, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "ax":
    "b":
      ULH: {apex: 1.72065, middle: 1.33875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.05893, middle: 2.38, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.2227, middle: 2.5176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.4, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.06695, middle: 2.056, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.67457, middle: 3.65512, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.2677, middle: 7.1176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 2.37326, middle: 2.205, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 4.21913, middle: 3.92, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.6, middle: 0.6, time: 0.833, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.15824, middle: 1.90575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.83688, middle: 3.388, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 2.62256, middle: 2.53575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.66234, middle: 4.508, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 2.62256, middle: 2.53575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.66234, middle: 4.508, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 2.88225, middle: 2.85075, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.124, middle: 5.068, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.0376, middle: 8.9576, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.35, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 1.72065, middle: 1.33875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.05893, middle: 2.38, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.2227, middle: 2.5176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.4, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.62256, middle: 2.53575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.66234, middle: 4.508, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 2.03565, middle: 1.65375, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.61893, middle: 2.94, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.6227, middle: 5.3176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.4, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.03565, middle: 1.65375, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.61893, middle: 2.94, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.0227, middle: 3.3176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.4, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.62256, middle: 2.53575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.66234, middle: 4.508, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 2.37326, middle: 2.205, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 4.21913, middle: 3.92, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.6, middle: 0.6, time: 0.833, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.06695, middle: 2.056, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.67457, middle: 3.65512, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.2677, middle: 7.1176, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.37326, middle: 2.205, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 4.21913, middle: 3.92, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.6, middle: 0.6, time: 0.833, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.15824, middle: 1.90575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.83688, middle: 3.388, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.15824, middle: 1.90575, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.83688, middle: 3.388, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.6, middle: 0.6, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.37326, middle: 2.205, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 4.21913, middle: 3.92, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.6, middle: 0.6, time: 0.833, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.37326, middle: 2.205, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 4.21913, middle: 3.92, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.6, middle: 0.6, time: 0.833, rule: "fear.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "axr":
    "b":
      ULH: {apex: 2.36119, middle: 1.95143, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.19767, middle: 3.4692, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.50661, middle: 5.61064, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.97272, middle: 2.8945, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 5.28483, middle: 5.14579, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 8.84464, middle: 8.36864, time: 0.667}
      LW: {apex: -0.46202, middle: -0.7041, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.91289, middle: 2.71766, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.17846, middle: 4.8314, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.53897, middle: 2.2491, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51373, middle: 3.9984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: 2.21532, middle: 2.1984, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.45756, middle: 3.38468, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.14676, middle: 6.0172, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.45756, middle: 3.38468, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.14676, middle: 6.0172, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.72374, middle: 3.68456, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.62, middle: 6.55032, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.5038, middle: 11.4626, time: 0.5}
      LW: {apex: 2.34266, middle: 2.4234, time: 0.45, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.36119, middle: 1.95143, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.19767, middle: 3.4692, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.50661, middle: 5.61064, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.45756, middle: 3.38468, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.14676, middle: 6.0172, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.58169, middle: 2.17192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.58967, middle: 3.8612, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.78661, middle: 7.57064, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.69194, middle: 2.17192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.78567, middle: 3.8612, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.20661, middle: 6.17064, time: 0.5}
      LW: {apex: 1.83656, middle: 1.7106, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.45756, middle: 3.38468, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.14676, middle: 6.0172, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.91289, middle: 2.71766, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.17846, middle: 4.8314, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.97272, middle: 2.8945, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 5.28483, middle: 5.14579, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 8.84464, middle: 8.36864, time: 0.667}
      LW: {apex: -0.46202, middle: -0.7041, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.91289, middle: 2.71766, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.17846, middle: 4.8314, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.53897, middle: 2.2491, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51373, middle: 3.9984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: 2.21532, middle: 2.1984, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.53897, middle: 2.2491, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51373, middle: 3.9984, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: -1.10532, middle: -1.7616, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.91289, middle: 2.71766, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.17846, middle: 4.8314, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.91289, middle: 2.71766, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.17846, middle: 4.8314, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ay":
    "b":
      ULH: {apex: 6.40118, middle: 5.355, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 15.1945, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: 2.44953, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 9.00457, middle: 7.7805, offset: 6.04666, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, offset: 10.7496, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, offset: 19.249, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, offset: -0.68887, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 0.14521, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 5.53428, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 9.83871, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 17.0346, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: 2.52447, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 5.23434, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 9.30551, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 15.675, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, offset: 2.68788, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: -1.09403, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 9.02442, middle: 7.875, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 16.8205, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: 2.90041, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 9.02442, middle: 7.875, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 16.8205, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: 2.90041, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 9.5445, middle: 8.7255, offset: 6.86862, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.968, middle: 15.512, offset: 12.2109, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 27.4352, middle: 19.9952, offset: 20.1527, time: 0.5}
      LW: {apex: 1.90257, middle: 2.0184, offset: 2.99041, time: 0.435, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 6.40118, middle: 5.355, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 15.1945, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: 2.44953, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 9.02442, middle: 7.875, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 16.8205, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: 2.90041, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 6.40118, middle: 5.355, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, offset: 15.1945, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, offset: 2.44953, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 7.03118, middle: 4.725, offset: 5.4002, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 12.4998, middle: 8.4, offset: 9.60035, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 22.9146, middle: 18.2352, offset: 16.7945, time: 0.5}
      LW: {apex: 1.59, middle: 1.5666, offset: 2.26047, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.697442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.312538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 9.02442, middle: 7.875, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, offset: 16.8205, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, offset: 2.90041, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 5.53428, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 9.83871, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 17.0346, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: 2.52447, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 9.00457, middle: 7.7805, offset: 6.04666, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, offset: 10.7496, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, offset: 19.249, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, offset: -0.68887, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 0.14521, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 5.53428, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 9.83871, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 17.0346, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: 2.52447, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 5.23434, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 9.30551, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 15.675, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, offset: 2.68788, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: -1.09403, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 7.72101, middle: 6.07352, offset: 5.23434, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, offset: 9.30551, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, offset: 15.675, time: 0.6}
      LW: {apex: -1.828, middle: -2.0766, offset: -1.12788, time: 0.32, rule: "fear.width"}
      UP: {apex: 0.258281, middle: 0.422103, offset: 0.165974, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, offset: 0.402748, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 5.53428, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 9.83871, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 17.0346, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: 2.52447, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 8.52897, middle: 7.1505, offset: 5.53428, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, offset: 9.83871, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, offset: 17.0346, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, offset: 1.62447, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "eh":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 6.47768, middle: 4.48576, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 2.36494, middle: 2.3784, time: 0.25, rule: "fear.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 8.20656, middle: 7.19775, time: 0.42, rule: "fear.opening"}
      LLH: {apex: 14.5894, middle: 12.796, time: 0.42, rule: "fear.opening"}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 2.44649, middle: 2.5584, time: 0.36, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.21568, middle: 4.70925, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 11.0501, middle: 8.372, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 19.8546, middle: 17.0352, time: 0.75}
      LW: {apex: 1.92523, middle: 1.8456, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 6.47768, middle: 4.48576, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 2.36494, middle: 2.3784, time: 0.25, rule: "fear.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.47768, middle: 4.48576, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: -1.47794, middle: -1.6716, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "er":
    "b":
      ULH: {apex: 3.37312, middle: 2.78775, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.99667, middle: 4.956, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.1523, middle: 8.0152, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.24674, middle: 4.13501, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 7.54976, middle: 7.35112, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 12.6352, middle: 11.9552, time: 0.667}
      LW: {apex: -0.46202, middle: -0.7041, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 4.16127, middle: 3.88238, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 7.39781, middle: 6.902, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.62711, middle: 3.213, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.44819, middle: 5.712, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: 2.21532, middle: 2.1984, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.93936, middle: 4.83525, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 8.78109, middle: 8.596, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 4.93936, middle: 4.83525, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 8.78109, middle: 8.596, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 5.31964, middle: 5.26365, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.45714, middle: 9.3576, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.434, middle: 16.3752, time: 0.5}
      LW: {apex: 2.34266, middle: 2.4234, time: 0.45, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.37312, middle: 2.78775, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.99667, middle: 4.956, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.1523, middle: 8.0152, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.93936, middle: 4.83525, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 8.78109, middle: 8.596, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 3.68813, middle: 3.10275, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.55666, middle: 5.516, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.5523, middle: 10.8152, time: 0.5}
      LW: {apex: 1.88787, middle: 2.031, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.84563, middle: 3.10275, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.83667, middle: 5.516, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.1523, middle: 8.8152, time: 0.5}
      LW: {apex: 1.83656, middle: 1.7106, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.93936, middle: 4.83525, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 8.78109, middle: 8.596, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 2.10818, middle: 2.22, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 4.16127, middle: 3.88238, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 7.39781, middle: 6.902, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.24674, middle: 4.13501, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 7.54976, middle: 7.35112, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 12.6352, middle: 11.9552, time: 0.667}
      LW: {apex: -0.46202, middle: -0.7041, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 4.16127, middle: 3.88238, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 7.39781, middle: 6.902, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.62711, middle: 3.213, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.44819, middle: 5.712, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: 2.21532, middle: 2.1984, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.62711, middle: 3.213, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.44819, middle: 5.712, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: -1.10532, middle: -1.7616, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.16127, middle: 3.88238, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 7.39781, middle: 6.902, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.16127, middle: 3.88238, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 7.39781, middle: 6.902, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.97108, middle: 1.9455, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ey":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, offset: 15.1945, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, offset: 2.44953, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 7.52561, middle: 6.78825, offset: 6.04666, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, offset: 10.7496, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, offset: 19.249, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, offset: -0.68887, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, offset: 0.14521, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 7.03162, middle: 6.22125, offset: 5.53428, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, offset: 9.83871, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, offset: 17.0346, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, offset: 2.52447, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "f":
      ULH: {apex: 6.47768, middle: 4.48576, offset: 5.23434, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, offset: 9.30551, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, offset: 15.675, time: 0.583}
      LW: {apex: 2.36494, middle: 2.3784, offset: 2.68788, time: 0.25, rule: "fear.width"}
      UP: {apex: -0.676153, middle: -0.648896, offset: -1.09403, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 7.19265, middle: 6.552, offset: 5.36087, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, offset: 9.53044, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, offset: 16.8205, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, offset: 2.90041, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "k":
      ULH: {apex: 7.19265, middle: 6.552, offset: 5.36087, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, offset: 9.53044, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, offset: 16.8205, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, offset: 2.90041, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "l":
      ULH: {apex: 8.20656, middle: 7.19775, offset: 6.86862, time: 0.42, rule: "fear.opening"}
      LLH: {apex: 14.5894, middle: 12.796, offset: 12.2109, time: 0.42, rule: "fear.opening"}
      JAW: {apex: 23.794, middle: 18.4752, offset: 20.1527, time: 0.42}
      LW: {apex: 2.44649, middle: 2.5584, offset: 2.99041, time: 0.36, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 5.58569, middle: 4.86675, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, offset: 15.1945, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, offset: 2.44953, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 7.19265, middle: 6.552, offset: 5.36087, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, offset: 9.53044, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, offset: 16.8205, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, offset: 2.90041, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "p":
      ULH: {apex: 5.58569, middle: 4.86675, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, offset: 15.1945, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, offset: 2.44953, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 6.21568, middle: 4.70925, offset: 5.4002, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 11.0501, middle: 8.372, offset: 9.60035, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 19.8546, middle: 17.0352, offset: 16.7945, time: 0.75}
      LW: {apex: 1.92523, middle: 1.8456, offset: 2.26047, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.423807, middle: -0.330399, offset: -0.697442, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, offset: -0.312538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 7.19265, middle: 6.552, offset: 5.36087, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, offset: 9.53044, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, offset: 16.8205, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, offset: 2.90041, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "s":
      ULH: {apex: 7.03162, middle: 6.22125, offset: 5.53428, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, offset: 9.83871, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, offset: 17.0346, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, offset: 2.52447, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "sh":
      ULH: {apex: 7.52561, middle: 6.78825, offset: 6.04666, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, offset: 10.7496, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, offset: 19.249, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, offset: -0.68887, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, offset: 0.14521, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, offset: 5.53428, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, offset: 9.83871, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, offset: 17.0346, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, offset: 2.52447, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "v":
      ULH: {apex: 6.47768, middle: 4.48576, offset: 5.23434, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, offset: 9.30551, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, offset: 15.675, time: 0.583}
      LW: {apex: 2.36494, middle: 2.3784, offset: 2.68788, time: 0.25, rule: "fear.width"}
      UP: {apex: -0.676153, middle: -0.648896, offset: -1.09403, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 6.47768, middle: 4.48576, offset: 5.23434, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 11.5159, middle: 7.97468, offset: 9.30551, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 18.9827, middle: 15.5108, offset: 15.675, time: 0.583}
      LW: {apex: -1.47794, middle: -1.6716, offset: -1.12788, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.212127, middle: 0.450101, offset: 0.165974, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, offset: 0.402748, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 7.03162, middle: 6.22125, offset: 5.53428, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, offset: 9.83871, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, offset: 17.0346, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, offset: 2.52447, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, offset: 5.53428, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, offset: 9.83871, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, offset: 17.0346, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, offset: 1.62447, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
  "ih":
    "b":
      ULH: {apex: 2.64396, middle: 2.3184, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.70038, middle: 4.12161, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.93705, middle: 2.04432, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.48768, middle: 3.3264, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 6.20031, middle: 5.9136, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 10.7349, middle: 9.6752, time: 0.667}
      LW: {apex: -0.215096, middle: -0.46128, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.86081, middle: 2.6838, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.08589, middle: 4.7712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.98227, middle: 1.87008, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.35017, middle: 2.0916, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.17809, middle: 3.71841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: 2.13329, middle: 2.20272, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.70688, middle: 3.6792, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.59, middle: 6.54081, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 2.36154, middle: 2.41872, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.70688, middle: 3.6792, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.59, middle: 6.54081, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 2.36154, middle: 2.41872, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.89983, middle: 3.86064, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 6.93301, middle: 6.86337, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 14.7928, middle: 14.8352, time: 0.5}
      LW: {apex: 2.43354, middle: 2.49072, time: 0.45, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.55}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.64396, middle: 2.3184, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.70038, middle: 4.12161, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.93705, middle: 2.04432, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.70688, middle: 3.6792, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.59, middle: 6.54081, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 2.36154, middle: 2.41872, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.64396, middle: 2.3184, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.70038, middle: 4.12161, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.93705, middle: 2.04432, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.89596, middle: 2.3184, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.14838, middle: 4.12161, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.2592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.85495, middle: 1.81968, time: 0.643, rule: "fear.width"}
      UP: {apex: -0.602771, middle: -0.4669, time: 0.143}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.70688, middle: 3.6792, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 6.59, middle: 6.54081, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 2.36154, middle: 2.41872, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.86081, middle: 2.6838, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.08589, middle: 4.7712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.98227, middle: 1.87008, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.48768, middle: 3.3264, time: 0.667, rule: "fear.opening"}
      LLH: {apex: 6.20031, middle: 5.9136, time: 0.667, rule: "fear.opening"}
      JAW: {apex: 10.7349, middle: 9.6752, time: 0.667}
      LW: {apex: -0.215096, middle: -0.46128, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.86081, middle: 2.6838, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.08589, middle: 4.7712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.98227, middle: 1.87008, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.35017, middle: 2.0916, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.17809, middle: 3.71841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: 2.13329, middle: 2.20272, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.35017, middle: 2.0916, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.17809, middle: 3.71841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: -0.50129, middle: -1.25328, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.310373, middle: 0.387101, time: 0.333}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.86081, middle: 2.6838, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.08589, middle: 4.7712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.98227, middle: 1.87008, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.86081, middle: 2.6838, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.08589, middle: 4.7712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.98227, middle: 1.87008, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "iy":
    "b":
      ULH: {apex: 4.7702, middle: 4.3785, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.48036, middle: 7.784, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 2.44953, middle: 2.5854, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 6.04666, middle: 5.796, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 10.7496, middle: 10.304, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -0.68887, middle: -1.1766, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 5.23434, middle: 2.898, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.30551, middle: 5.152, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.68788, middle: 2.7834, time: 0.25, rule: "fear.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 6.86862, middle: 5.67, time: 0.42, rule: "fear.opening"}
      LLH: {apex: 12.2109, middle: 10.08, time: 0.42, rule: "fear.opening"}
      JAW: {apex: 20.1527, middle: 16.9552, time: 0.42}
      LW: {apex: 2.99041, middle: 3.0984, time: 0.36, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.4}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.7702, middle: 4.3785, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.48036, middle: 7.784, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 2.44953, middle: 2.5854, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 4.7702, middle: 4.3785, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.48036, middle: 7.784, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 2.44953, middle: 2.5854, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.4002, middle: 4.6935, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 9.60035, middle: 8.344, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 16.7945, middle: 15.8352, time: 0.75}
      LW: {apex: 2.26047, middle: 2.1246, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.697442, middle: -0.536899, time: 0.5}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 6.04666, middle: 5.796, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 10.7496, middle: 10.304, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -0.68887, middle: -1.1766, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 5.23434, middle: 2.898, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.30551, middle: 5.152, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.68788, middle: 2.7834, time: 0.25, rule: "fear.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.23434, middle: 2.898, time: 0.583, rule: "fear.opening"}
      LLH: {apex: 9.30551, middle: 5.152, time: 0.583, rule: "fear.opening"}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: -1.12788, middle: -1.2666, time: 0.25, rule: "fear.width"}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ow":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 13.0022, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: -3.00514, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 6.64603, middle: 5.35342, offset: 4.28748, time: 0.294, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, offset: 7.62217, time: 0.294, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, offset: 12.7706, time: 0.235}
      LW: {apex: -1.52001, middle: -1.8291, offset: -2.33632, time: 0.294, rule: "fear.width"}
      UP: {apex: 1.56433, middle: 1.4686, offset: 2.81045, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, offset: 1.8692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 3.71984, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 6.61305, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 9.52565, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: -3.01887, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 4.48064, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 7.96559, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 12.9186, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, offset: -3.01615, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: 0.915876, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 13.7138, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: -2.83887, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 13.7138, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: -2.83887, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, offset: 4.68295, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, offset: 8.32524, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, offset: 13.8423, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, offset: -2.96561, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.632679, middle: 0.639102, offset: 1.5281, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, offset: 1.0185, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 13.0022, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: -3.00514, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 13.7138, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: -2.83887, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 3.27455, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 5.82142, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 13.0022, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: -3.00514, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, offset: 4.84955, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, offset: 8.62142, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, offset: 14.6022, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, offset: -2.19514, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.75109, middle: 0.6146, offset: 1.65235, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, offset: 1.03468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 4.45783, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 7.92502, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 13.7138, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: -2.83887, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 3.71984, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 6.61305, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 9.52565, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: -3.01887, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 6.64603, middle: 5.35342, offset: 4.28748, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, offset: 7.62217, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, offset: 12.7706, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, offset: -2.33632, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.794333, middle: 1.1536, offset: 1.27045, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.9692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 3.71984, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 6.61305, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 9.52565, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: -3.01887, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 4.48064, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 7.96559, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 12.9186, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, offset: -3.01615, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: 0.915876, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 4.48064, time: 0.2, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 7.96559, time: 0.2, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 12.9186, time: 0.2}
      LW: {apex: -2.51208, middle: -2.7066, offset: -3.19615, time: 0.45, rule: "fear.width"}
      UP: {apex: 1.18208, middle: 1.3251, offset: 2.10588, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, offset: 1.46428, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 3.71984, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 6.61305, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 9.52565, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: -3.01887, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 3.71984, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 6.61305, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 9.52565, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: -3.01887, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "oy":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 15.1945, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: 2.44953, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 6.64603, middle: 5.35342, offset: 6.04666, time: 0.294, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, offset: 10.7496, time: 0.294, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, offset: 19.249, time: 0.235}
      LW: {apex: -1.52001, middle: -1.8291, offset: -0.68887, time: 0.294, rule: "fear.width"}
      UP: {apex: 1.56433, middle: 1.4686, offset: 0.14521, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 5.53428, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 9.83871, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 17.0346, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: 2.52447, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 5.23434, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 9.30551, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 15.675, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, offset: 2.68788, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: -1.09403, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 16.8205, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: 2.90041, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 16.8205, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: 2.90041, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, offset: 6.86862, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, offset: 12.2109, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, offset: 20.1527, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, offset: 2.99041, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.632679, middle: 0.639102, offset: -1.05099, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, offset: -0.692533, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 15.1945, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: 2.44953, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 16.8205, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: 2.90041, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, offset: 4.7702, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, offset: 8.48036, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, offset: 15.1945, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, offset: 2.44953, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, offset: 5.4002, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, offset: 9.60035, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, offset: 16.7945, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, offset: 2.26047, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.75109, middle: 0.6146, offset: -0.697442, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, offset: -0.312538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, offset: 5.36087, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, offset: 9.53044, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, offset: 16.8205, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, offset: 2.90041, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 5.53428, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 9.83871, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 17.0346, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: 2.52447, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 6.64603, middle: 5.35342, offset: 6.04666, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, offset: 10.7496, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, offset: 19.249, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, offset: -0.68887, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.794333, middle: 1.1536, offset: 0.14521, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 5.53428, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 9.83871, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 17.0346, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: 2.52447, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 5.23434, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 9.30551, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 15.675, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, offset: 2.68788, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: -1.09403, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 6.10083, middle: 4.89526, offset: 5.23434, time: 0.2, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, offset: 9.30551, time: 0.2, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, offset: 15.675, time: 0.2}
      LW: {apex: -2.51208, middle: -2.7066, offset: -1.12788, time: 0.45, rule: "fear.width"}
      UP: {apex: 1.18208, middle: 1.3251, offset: 0.165974, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, offset: 0.402748, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 5.53428, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 9.83871, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 17.0346, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: 2.52447, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, offset: 5.53428, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, offset: 9.83871, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, offset: 17.0346, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, offset: 1.62447, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "uh":
    "b":
      ULH: {apex: 3.12795, middle: 2.772, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.56081, middle: 4.928, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.07291, middle: -1.1208, time: 0.562, rule: "fear.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.05311, middle: 2.9862, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.42775, middle: 5.3088, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.1502, middle: 5.6032, time: 0.5}
      LW: {apex: -0.62125, middle: -0.8508, time: 0.75, rule: "fear.width"}
      UP: {apex: 1.23704, middle: 1.27155, time: 0.5}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.4272, middle: 3.37365, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 6.0928, middle: 5.9976, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.28341, middle: 3.1185, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.83718, middle: 5.544, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.6}
      LW: {apex: -1.03165, middle: -1.1658, time: 0.667, rule: "fear.width"}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 3.37217, middle: 3.36735, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 5.99496, middle: 5.9864, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.6, rule: "fear.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.37217, middle: 3.36735, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 5.99496, middle: 5.9864, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.6, rule: "fear.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.05241, middle: 4.032, time: 0.267, rule: "fear.opening"}
      LLH: {apex: 7.20429, middle: 7.168, time: 0.267, rule: "fear.opening"}
      JAW: {apex: 10.7361, middle: 10.5232, time: 0.4}
      LW: {apex: -1.09853, middle: -1.1883, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.730095, middle: 0.73955, time: 0.333}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.12795, middle: 2.772, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.56081, middle: 4.928, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.07291, middle: -1.1208, time: 0.562, rule: "fear.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.37217, middle: 3.36735, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 5.99496, middle: 5.9864, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.6, rule: "fear.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 3.12795, middle: 2.772, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.56081, middle: 4.928, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.07291, middle: -1.1208, time: 0.562, rule: "fear.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.12795, middle: 2.772, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.56081, middle: 4.928, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.625}
      LW: {apex: -0.57791, middle: -0.4458, time: 0.562, rule: "fear.width"}
      UP: {apex: 0.69856, middle: 0.64155, time: 0.625}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.37217, middle: 3.36735, time: 0.467, rule: "fear.opening"}
      LLH: {apex: 5.99496, middle: 5.9864, time: 0.467, rule: "fear.opening"}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.6, rule: "fear.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.4272, middle: 3.37365, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 6.0928, middle: 5.9976, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.05311, middle: 2.9862, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.42775, middle: 5.3088, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.1502, middle: 5.6032, time: 0.5}
      LW: {apex: -0.62125, middle: -0.8508, time: 0.75, rule: "fear.width"}
      UP: {apex: 1.34204, middle: 1.20155, time: 0.5}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.4272, middle: 3.37365, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 6.0928, middle: 5.9976, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.28341, middle: 3.1185, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 5.83718, middle: 5.544, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.6}
      LW: {apex: -1.03165, middle: -1.1658, time: 0.667, rule: "fear.width"}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 3.28341, middle: 3.1185, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.83718, middle: 5.544, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.733}
      LW: {apex: -1.25665, middle: -1.3008, time: 0.667, rule: "fear.width"}
      UP: {apex: 1.01902, middle: 1.07905, time: 0.533}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "y":
      ULH: {apex: 3.4272, middle: 3.37365, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 6.0928, middle: 5.9976, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.4272, middle: 3.37365, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 6.0928, middle: 5.9976, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -0.8283, middle: -0.9633, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "uw":
    "b":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.28748, middle: 2.92635, time: 0.294, rule: "fear.opening"}
      LLH: {apex: 7.62217, middle: 5.2024, time: 0.294, rule: "fear.opening"}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.235}
      LW: {apex: -2.33632, middle: -2.7066, time: 0.294, rule: "fear.width"}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 4.48064, middle: 3.717, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 7.96559, middle: 6.608, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.01615, middle: -3.1566, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.68295, middle: 4.284, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 8.32524, middle: 7.616, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 13.8423, middle: 11.1952, time: 0.286}
      LW: {apex: -2.96561, middle: -3.0666, time: 0.486, rule: "fear.width"}
      UP: {apex: 1.5281, middle: 1.5631, time: 0.714}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.84955, middle: 4.45725, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 8.62142, middle: 7.924, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 14.6022, middle: 12.1552, time: 0.364}
      LW: {apex: -2.19514, middle: -1.9866, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.65235, middle: 1.3531, time: 0.614}
      LP: {apex: 1.03468, middle: 0.8685, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 4.28748, middle: 2.92635, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 7.62217, middle: 5.2024, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.588}
      LW: {apex: -2.33632, middle: -2.7066, time: 0.294, rule: "fear.width"}
      UP: {apex: 1.27045, middle: 2.2631, time: 0.235}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 4.48064, middle: 3.717, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 7.96559, middle: 6.608, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.01615, middle: -3.1566, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.48064, middle: 3.717, time: 0.2, rule: "fear.opening"}
      LLH: {apex: 7.96559, middle: 6.608, time: 0.2, rule: "fear.opening"}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.2}
      LW: {apex: -3.19615, middle: -3.3366, time: 0.45, rule: "fear.width"}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.855997, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -0.56877, time: 0.625, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "eh":
      ULH: {apex: -1.29512, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 2.50049, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.24024, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.55636, time: 0.5}
      LW: {apex: 2.79538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.361993, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.97867, time: 0.5}
      LW: {apex: -3.34314, time: 0.625, rule: "fear.width"}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
  "ch":
    "aa":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61737, time: 0.4, rule: "fear.opening"}
      LLH: {apex: 4.65309, time: 0.4, rule: "fear.opening"}
      JAW: {apex: 7.03463, time: 0.4}
      LW: {apex: -2.22289, time: 0.5, rule: "fear.width"}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.68056, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 4.76543, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 7.50499, time: 0.429}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.81961, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 5.01264, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 7.08719, time: 0.429}
      LW: {apex: -1.54604, time: 0.571, rule: "fear.width"}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.69323, time: 0.4, rule: "fear.opening"}
      LLH: {apex: 4.78796, time: 0.4, rule: "fear.opening"}
      JAW: {apex: 6.14648, time: 0.4}
      LW: {apex: -2.9766, time: 0.5, rule: "fear.width"}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "aa":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.74907, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.57443, time: 0.824, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.90994, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 5.17323, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.10758, time: 0.824, rule: "fear.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "f":
    "aa":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.28405, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 2.28274, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.34314, time: 0.733, rule: "fear.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "g":
    "aa":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.67537, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 4.75621, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.04063, time: 0.267, rule: "fear.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "k":
    "aa":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.67537, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 4.75621, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.04063, time: 0.267, rule: "fear.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "l":
    "aa":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 5.03387, time: 0.556, rule: "fear.opening"}
      LLH: {apex: 8.94911, time: 0.556, rule: "fear.opening"}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -0.51592, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 5.47612, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 9.73532, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.6256, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "iy":
      ULH: {apex: 4.84124, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 8.60664, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 3.1524, time: 0.4, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "uw":
      ULH: {apex: 3.95675, time: 0.556, rule: "fear.opening"}
      LLH: {apex: 7.03421, time: 0.556, rule: "fear.opening"}
      JAW: {apex: 12.2352, time: 0.556}
      LW: {apex: -3.13063, time: 0.556, rule: "fear.width"}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.817093, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.123738, time: 0.688, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.18388, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 1.3428, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.13723, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.93942, time: 0.5}
      LW: {apex: 1.89538, time: 0.5, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.403656, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.21734, time: 0.5}
      LW: {apex: -1.03769, time: 0.688, rule: "fear.width"}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "aa":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.67537, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 4.75621, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.04063, time: 0.267, rule: "fear.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -1.01083, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: 0.246918, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.40347, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 1.36041, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.31356, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.36416, time: 0.5}
      LW: {apex: 1.89538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.528283, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.35035, time: 0.5}
      LW: {apex: -0.331599, time: 0.875, rule: "fear.width"}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
  "r":
    "aa":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 0.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.393613, time: 0.375}
      LP: {apex: 0.259594, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 1.19469, time: 0.8}
      LP: {apex: 0.879409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 1.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.07849, time: 0.875}
      LP: {apex: -0.064156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "iy":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.55059, time: 0.7}
      LP: {apex: -0.387905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.67537, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 4.75621, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -4.04063, time: 0.267, rule: "fear.width"}
      UP: {apex: 1.99577, time: 0.8}
      LP: {apex: 1.49923, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "s":
    "aa":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.90994, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 5.17323, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.10758, time: 0.824, rule: "fear.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "sh":
    "aa":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61737, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.65309, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.03463, time: 0.5}
      LW: {apex: -2.22289, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.52288, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.48513, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.50426, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.45203, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.71839, time: 0.5}
      LW: {apex: -1.54604, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.69323, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.78796, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.14648, time: 0.5}
      LW: {apex: -2.9766, time: 0.5, rule: "fear.width"}
      UP: {apex: 2.38979, time: 0.5}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "aa":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.06407, time: 0.438, rule: "fear.opening"}
      LLH: {apex: 5.44724, time: 0.438, rule: "fear.opening"}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -0.57443, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.5649, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.55982, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.20679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.90994, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 5.17323, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.10758, time: 0.824, rule: "fear.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "v":
    "aa":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.28405, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 2.28274, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.34314, time: 0.733, rule: "fear.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "w":
    "aa":
      ULH: {apex: 2.48102, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.4107, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.21911, time: 0.5}
      LW: {apex: -2.70515, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 1.94068, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 3.45009, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.61002, time: 0.533}
      LW: {apex: -3.12057, time: 0.733, rule: "fear.width"}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 1.92262, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.418, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.65921, time: 0.5}
      LW: {apex: -2.4462, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.36423, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 2.42531, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.09931, time: 0.5}
      LW: {apex: -2.18724, time: 0.643, rule: "fear.width"}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.40033, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 2.48949, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.00093, time: 0.533}
      LW: {apex: -3.53599, time: 0.733, rule: "fear.width"}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
  "y":
    "aa":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 2.45873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.74907, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.07443, time: 0.824, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.79559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 3.13246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.90994, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 5.17323, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -2.60758, time: 0.824, rule: "fear.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "z":
    "aa":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.90994, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 5.17323, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.10758, time: 0.824, rule: "fear.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
