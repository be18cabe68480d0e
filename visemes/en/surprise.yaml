# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (surprise), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/en/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang en: rules surprise.opening, surprise.width"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: surprise
vowels:
  "aa":
    "b":
      ULH: {apex: 6.58406, middle: 5.508, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.705, middle: 9.792, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.2917, middle: 18.83, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 9.26184, middle: 8.0028, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 16.4654, middle: 14.2272, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 27.4259, middle: 24.7052, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 8.77266, middle: 7.3548, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.5958, middle: 13.0752, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 27.413, middle: 23.3228, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 7.94161, middle: 6.24704, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 14.1184, middle: 11.1059, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 24.0737, middle: 20.3758, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 9.28226, middle: 8.1, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 16.5018, middle: 14.4, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 28.6835, middle: 25.742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 9.28226, middle: 8.1, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 16.5018, middle: 14.4, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 28.6835, middle: 25.742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 9.8172, middle: 8.9748, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 17.4528, middle: 15.9552, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 29.63, middle: 21.5948, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.00257, middle: 1.1184, time: 0.435, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 6.58406, middle: 5.508, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.705, middle: 9.792, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.2917, middle: 18.83, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 9.28226, middle: 8.1, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 16.5018, middle: 14.4, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 28.6835, middle: 25.742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 6.58406, middle: 5.508, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.705, middle: 9.792, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.2917, middle: 18.83, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 7.23206, middle: 4.86, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.8569, middle: 8.64, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.7477, middle: 19.694, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.69, middle: 0.666599, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 9.28226, middle: 8.1, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 16.5018, middle: 14.4, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 28.6835, middle: 25.742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 8.77266, middle: 7.3548, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.5958, middle: 13.0752, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 27.413, middle: 23.3228, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 9.26184, middle: 8.0028, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 16.4654, middle: 14.2272, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 27.4259, middle: 24.7052, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 8.77266, middle: 7.3548, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.5958, middle: 13.0752, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 27.413, middle: 23.3228, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 7.94161, middle: 6.24704, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 14.1184, middle: 11.1059, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 24.0737, middle: 20.3758, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 7.94161, middle: 6.24704, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 14.1184, middle: 11.1059, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 24.0737, middle: 20.3758, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -2.728, middle: -2.9766, time: 0.32, rule: "surprise.width"}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 8.77266, middle: 7.3548, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.5958, middle: 13.0752, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 27.413, middle: 23.3228, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 8.77266, middle: 7.3548, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.5958, middle: 13.0752, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 27.413, middle: 23.3228, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ae":
    "b":
      ULH: {apex: 4.3262, middle: 3.366, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.69103, middle: 5.98399, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.9345, middle: 6.04224, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.40443, middle: 1.5566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 5.19688, middle: 5.16938, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.23891, middle: 9.19001, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.4425, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.60518, middle: -0.7816, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 5.96706, middle: 5.544, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6081, middle: 9.85601, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.4106, middle: 17.4662, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.51431, middle: 1.6034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 5.42646, middle: 4.7916, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.64702, middle: 8.51839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.808, middle: 17.8502, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.81403, middle: 1.6934, time: 0.556, rule: "surprise.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 6.59388, middle: 6.3756, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.7224, middle: 11.3344, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9594, middle: 19.7702, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31443, middle: 1.4666, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.59388, middle: 6.3756, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.7224, middle: 11.3344, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9594, middle: 19.7702, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31443, middle: 1.4666, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.2468, middle: 7.1676, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.8832, middle: 12.7424, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, middle: 21.4982, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.6934, middle: 1.7834, time: 0.35, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.3262, middle: 3.366, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.69103, middle: 5.98399, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.9345, middle: 6.04224, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.40443, middle: 1.5566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.59388, middle: 6.3756, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.7224, middle: 11.3344, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9594, middle: 19.7702, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31443, middle: 1.4666, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 5.1182, middle: 4.158, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.09902, middle: 7.392, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.8945, middle: 12.7622, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.40443, middle: 1.5566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.1182, middle: 4.158, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.09902, middle: 7.392, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.8545, middle: 7.96224, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.40443, middle: 1.1966, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.59388, middle: 6.3756, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.7224, middle: 11.3344, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9594, middle: 19.7702, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31443, middle: 1.4666, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.96706, middle: 5.544, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6081, middle: 9.85601, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.4106, middle: 17.4662, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.51431, middle: 1.6034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 5.19688, middle: 5.16938, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.23891, middle: 9.19001, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.4425, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.60518, middle: -0.7816, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 5.96706, middle: 5.544, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6081, middle: 9.85601, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.4106, middle: 17.4662, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.51431, middle: 1.6034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 5.42646, middle: 4.7916, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.64702, middle: 8.51839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.808, middle: 17.8502, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.81403, middle: 1.6934, time: 0.556, rule: "surprise.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.42646, middle: 4.7916, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.64702, middle: 8.51839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.808, middle: 17.8502, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53403, middle: -1.9066, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.96706, middle: 5.544, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6081, middle: 9.85601, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.4106, middle: 17.4662, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.51431, middle: 1.6034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 5.96706, middle: 5.544, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6081, middle: 9.85601, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.4106, middle: 17.4662, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.51431, middle: 1.6034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ah":
    "b":
      ULH: {apex: 3.53963, middle: 2.754, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.29267, middle: 4.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 13.4411, middle: 5.43802, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.604429, middle: 0.7566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.252, middle: 4.2295, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.5591, middle: 7.5191, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6983, middle: 15.374, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.40518, middle: -1.5816, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 4.88214, middle: 4.536, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 8.67936, middle: 8.064, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 16.5696, middle: 15.7196, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 0.71431, middle: 0.8034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 4.43982, middle: 3.9204, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.89302, middle: 6.9696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.9272, middle: 16.0652, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.01403, middle: 0.8934, time: 0.556, rule: "surprise.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.39498, middle: 5.2164, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.5911, middle: 9.2736, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.8635, middle: 17.7932, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.514429, middle: 0.666598, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.39498, middle: 5.2164, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.5911, middle: 9.2736, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.8635, middle: 17.7932, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.514429, middle: 0.666598, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 5.9292, middle: 5.8644, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 10.5408, middle: 10.4256, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.5212, middle: 19.3484, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.8934, middle: 0.9834, time: 0.35, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.53963, middle: 2.754, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.29267, middle: 4.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 13.4411, middle: 5.43802, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.604429, middle: 0.7566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.39498, middle: 5.2164, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.5911, middle: 9.2736, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.8635, middle: 17.7932, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.514429, middle: 0.666598, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.18763, middle: 3.402, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.44466, middle: 6.048, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.3051, middle: 11.486, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.604429, middle: 0.7566, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.18763, middle: 3.402, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.44466, middle: 6.048, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.1691, middle: 7.16602, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.604429, middle: 0.396598, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.39498, middle: 5.2164, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.5911, middle: 9.2736, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.8635, middle: 17.7932, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.514429, middle: 0.666598, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.88214, middle: 4.536, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 8.67936, middle: 8.064, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 16.5696, middle: 15.7196, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 0.71431, middle: 0.8034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.252, middle: 4.2295, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.5591, middle: 7.5191, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6983, middle: 15.374, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.40518, middle: -1.5816, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.88214, middle: 4.536, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 8.67936, middle: 8.064, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 16.5696, middle: 15.7196, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 0.71431, middle: 0.8034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.43982, middle: 3.9204, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.89302, middle: 6.9696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.9272, middle: 16.0652, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.01403, middle: 0.8934, time: 0.556, rule: "surprise.width"}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.43982, middle: 3.9204, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.89302, middle: 6.9696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.9272, middle: 16.0652, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.33403, middle: -2.7066, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.88214, middle: 4.536, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 8.67936, middle: 8.064, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 16.5696, middle: 15.7196, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 0.71431, middle: 0.8034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.88214, middle: 4.536, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 8.67936, middle: 8.064, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 16.5696, middle: 15.7196, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 0.71431, middle: 0.8034, time: 0.833, rule: "surprise.width"}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ao":
    "b":
      ULH: {apex: 4.97609, middle: 4.7223, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.84639, middle: 8.3952, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.6671, middle: 15.5468, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 6.83592, middle: 5.50638, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 12.1528, middle: 9.78912, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 20.609, middle: 17.318, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, time: 0.294, rule: "surprise.width"}
      UP: {apex: 1.4079, middle: 1.32174, time: 0.235}
      LP: {apex: 0.939483, middle: 1.01565, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.29939, middle: 5.4594, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 11.199, middle: 9.7056, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 18.8503, middle: 16.4756, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.27514, middle: 5.03512, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 11.1558, middle: 8.95133, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 19.0129, middle: 15.6716, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 6.93373, middle: 5.3703, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.3266, middle: 9.5472, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.7472, middle: 18.0524, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.93373, middle: 5.3703, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.3266, middle: 9.5472, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.7472, middle: 18.0524, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.31698, middle: 6.6906, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 13.008, middle: 11.8944, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 22.2899, middle: 16.8428, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -1.43152, middle: -1.4241, time: 0.486, rule: "surprise.width"}
      UP: {apex: 0.569411, middle: 0.575192, time: 0.714}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.97609, middle: 4.7223, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.84639, middle: 8.3952, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.6671, middle: 15.5468, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.93373, middle: 5.3703, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.3266, middle: 9.5472, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.7472, middle: 18.0524, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.97609, middle: 4.7223, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.84639, middle: 8.3952, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.6671, middle: 15.5468, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.11009, middle: 4.7223, time: 0.364, rule: "surprise.opening"}
      LLH: {apex: 10.8624, middle: 8.3952, time: 0.364, rule: "surprise.opening"}
      JAW: {apex: 20.2591, middle: 16.4108, time: 0.364, rule: "surprise.opening"}
      LW: {apex: -1.20257, middle: -1.11, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.675981, middle: 0.55314, time: 0.614}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.93373, middle: 5.3703, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.3266, middle: 9.5472, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.7472, middle: 18.0524, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.29939, middle: 5.4594, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 11.199, middle: 9.7056, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 18.8503, middle: 16.4756, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 6.83592, middle: 5.50638, time: 0.588, rule: "surprise.opening"}
      LLH: {apex: 12.1528, middle: 9.78912, time: 0.588, rule: "surprise.opening"}
      JAW: {apex: 20.609, middle: 17.318, time: 0.588, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, time: 0.294, rule: "surprise.width"}
      UP: {apex: 0.7149, middle: 1.03824, time: 0.235}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 6.29939, middle: 5.4594, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 11.199, middle: 9.7056, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 18.8503, middle: 16.4756, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.27514, middle: 5.03512, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 11.1558, middle: 8.95133, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 19.0129, middle: 15.6716, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.27514, middle: 5.03512, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 11.1558, middle: 8.95133, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 19.0129, middle: 15.6716, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -3.41208, middle: -3.6066, time: 0.45, rule: "surprise.width"}
      UP: {apex: 1.06387, middle: 1.19259, time: 0.8}
      LP: {apex: 0.720266, middle: 0.876149, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 6.29939, middle: 5.4594, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 11.199, middle: 9.7056, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 18.8503, middle: 16.4756, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 6.29939, middle: 5.4594, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 11.199, middle: 9.7056, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 18.8503, middle: 16.4756, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "aw":
    "b":
      ULH: {apex: 7.31563, middle: 6.12, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: -3.90514, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 10.2909, middle: 8.892, offset: 4.89997, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 18.295, middle: 15.808, offset: 8.71105, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 30.4732, middle: 27.4502, offset: 15.3247, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, offset: -3.23632, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 2.81045, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 1.8692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 9.7474, middle: 8.172, offset: 4.25124, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 7.55777, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 11.4308, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: -3.91887, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.12074, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 9.10354, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 15.5023, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, offset: -3.91615, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: 0.915876, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 10.3136, middle: 9.0, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: -3.73887, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 10.3136, middle: 9.0, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: -3.73887, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 10.908, middle: 9.972, offset: 5.35194, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 19.392, middle: 17.728, offset: 9.51456, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 32.9222, middle: 23.9942, offset: 16.6108, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.00257, middle: 1.1184, offset: -3.86561, time: 0.435, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.5281, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.0185, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 7.31563, middle: 6.12, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: -3.90514, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 10.3136, middle: 9.0, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: -3.73887, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 7.31563, middle: 6.12, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: -3.90514, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.79235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 8.03563, middle: 5.4, offset: 5.54234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 14.2855, middle: 9.6, offset: 9.85306, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 27.4975, middle: 21.8822, offset: 17.5226, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.69, middle: 0.666599, offset: -3.09514, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: 1.65235, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.03468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 10.3136, middle: 9.0, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: -3.73887, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: 1.46748, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 9.7474, middle: 8.172, offset: 4.25124, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 7.55777, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 11.4308, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: -3.91887, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 10.2909, middle: 8.892, offset: 4.89997, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 18.295, middle: 15.808, offset: 8.71105, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 30.4732, middle: 27.4502, offset: 15.3247, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, offset: -3.23632, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 1.27045, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.9692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 9.7474, middle: 8.172, offset: 4.25124, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 7.55777, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 11.4308, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: -3.91887, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.12074, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 9.10354, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 15.5023, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, offset: -3.91615, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: 0.915876, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.12074, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 9.10354, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 15.5023, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -2.728, middle: -2.9766, offset: -4.09615, time: 0.32, rule: "surprise.width"}
      UP: {apex: 0.258281, middle: 0.422103, offset: 2.10588, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, offset: 1.46428, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 9.7474, middle: 8.172, offset: 4.25124, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 7.55777, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 11.4308, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: -3.91887, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 9.7474, middle: 8.172, offset: 4.25124, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 7.55777, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 11.4308, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: -3.91887, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: 1.90753, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "ax":
    "b":
      ULH: {apex: 1.96645, middle: 1.53, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.49592, middle: 2.72, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.46724, middle: 3.02112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.4, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.36222, middle: 2.34972, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.19951, middle: 4.17728, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.72124, middle: 8.54112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 2.7123, middle: 2.52, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 4.82186, middle: 4.48, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 9.20532, middle: 8.73312, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.833, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.46656, middle: 2.178, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.385, middle: 3.872, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.40398, middle: 8.92512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 2.99722, middle: 2.898, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.32838, middle: 5.152, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.4797, middle: 9.88512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 2.99722, middle: 2.898, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.32838, middle: 5.152, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.4797, middle: 9.88512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 3.294, middle: 3.258, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.856, middle: 5.792, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.8451, middle: 10.7491, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.35, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 1.96645, middle: 1.53, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.49592, middle: 2.72, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.46724, middle: 3.02112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.4, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.99722, middle: 2.898, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.32838, middle: 5.152, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.4797, middle: 9.88512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 2.32645, middle: 1.89, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.13592, middle: 3.36, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.94724, middle: 6.38112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.4, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.32645, middle: 1.89, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.13592, middle: 3.36, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.42724, middle: 3.98112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.4, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.99722, middle: 2.898, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.32838, middle: 5.152, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.4797, middle: 9.88512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 2.7123, middle: 2.52, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 4.82186, middle: 4.48, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 9.20532, middle: 8.73312, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.833, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.36222, middle: 2.34972, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.19951, middle: 4.17728, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.72124, middle: 8.54112, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.7123, middle: 2.52, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 4.82186, middle: 4.48, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 9.20532, middle: 8.73312, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.833, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.46656, middle: 2.178, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.385, middle: 3.872, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.40398, middle: 8.92512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.46656, middle: 2.178, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.385, middle: 3.872, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.40398, middle: 8.92512, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.7123, middle: 2.52, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 4.82186, middle: 4.48, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 9.20532, middle: 8.73312, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.833, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.7123, middle: 2.52, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 4.82186, middle: 4.48, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 9.20532, middle: 8.73312, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -0.3, middle: -0.3, time: 0.833, rule: "surprise.width"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "axr":
    "b":
      ULH: {apex: 2.6985, middle: 2.2302, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.79734, middle: 3.9648, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.2079, middle: 6.73277, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.39739, middle: 3.308, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 6.0398, middle: 5.8809, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 10.6136, middle: 10.0424, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.36202, middle: -1.6041, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 3.32902, middle: 3.1059, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.91824, middle: 5.5216, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 11.9461, middle: 11.4704, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.90168, middle: 2.5704, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.15855, middle: 4.5696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.6861, middle: 11.0504, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31532, middle: 1.2984, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.95149, middle: 3.8682, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.02487, middle: 6.8768, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 13.8139, middle: 13.3351, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.95149, middle: 3.8682, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.02487, middle: 6.8768, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 13.8139, middle: 13.3351, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.2557, middle: 4.21092, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.56571, middle: 7.48608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 13.8046, middle: 13.7551, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.44266, middle: 1.5234, time: 0.45, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.6985, middle: 2.2302, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.79734, middle: 3.9648, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.2079, middle: 6.73277, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.95149, middle: 3.8682, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.02487, middle: 6.8768, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 13.8139, middle: 13.3351, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.9505, middle: 2.4822, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.24533, middle: 4.4128, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.5439, middle: 9.08477, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.0765, middle: 2.4822, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.46934, middle: 4.4128, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.0479, middle: 7.40477, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.93656, middle: 0.8106, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.95149, middle: 3.8682, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.02487, middle: 6.8768, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 13.8139, middle: 13.3351, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.32902, middle: 3.1059, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.91824, middle: 5.5216, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 11.9461, middle: 11.4704, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.39739, middle: 3.308, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 6.0398, middle: 5.8809, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 10.6136, middle: 10.0424, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.36202, middle: -1.6041, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 3.32902, middle: 3.1059, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.91824, middle: 5.5216, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 11.9461, middle: 11.4704, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.90168, middle: 2.5704, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.15855, middle: 4.5696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.6861, middle: 11.0504, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31532, middle: 1.2984, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.90168, middle: 2.5704, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.15855, middle: 4.5696, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.6861, middle: 11.0504, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.00532, middle: -2.6616, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.32902, middle: 3.1059, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.91824, middle: 5.5216, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 11.9461, middle: 11.4704, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.32902, middle: 3.1059, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.91824, middle: 5.5216, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 11.9461, middle: 11.4704, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ay":
    "b":
      ULH: {apex: 7.31563, middle: 6.12, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: 1.54953, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 10.2909, middle: 8.892, offset: 6.91046, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 18.295, middle: 15.808, offset: 12.2852, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 30.4732, middle: 27.4502, offset: 23.0988, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, offset: -1.58887, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 0.14521, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 9.7474, middle: 8.172, offset: 6.32489, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 11.2442, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 20.4415, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: 1.62447, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.98211, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 10.6349, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 18.81, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, offset: 1.78788, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: -1.09403, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 10.3136, middle: 9.0, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: 2.00041, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 10.3136, middle: 9.0, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: 2.00041, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 10.908, middle: 9.972, offset: 7.84985, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 19.392, middle: 17.728, offset: 13.9553, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 32.9222, middle: 23.9942, offset: 24.1832, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.00257, middle: 1.1184, offset: 2.09041, time: 0.435, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 7.31563, middle: 6.12, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: 1.54953, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 10.3136, middle: 9.0, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: 2.00041, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 7.31563, middle: 6.12, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, offset: 1.54953, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.494442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 8.03563, middle: 5.4, offset: 6.17166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 14.2855, middle: 9.6, offset: 10.9718, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 27.4975, middle: 21.8822, offset: 20.1534, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.69, middle: 0.666599, offset: 1.36047, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, offset: -0.697442, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.312538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 10.3136, middle: 9.0, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, offset: 2.00041, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, offset: -1.05099, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 9.7474, middle: 8.172, offset: 6.32489, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 11.2442, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 20.4415, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: 1.62447, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 10.2909, middle: 8.892, offset: 6.91046, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 18.295, middle: 15.808, offset: 12.2852, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 30.4732, middle: 27.4502, offset: 23.0988, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, offset: -1.58887, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, offset: 0.14521, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 9.7474, middle: 8.172, offset: 6.32489, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 11.2442, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 20.4415, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: 1.62447, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.98211, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 10.6349, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 18.81, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, offset: 1.78788, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, offset: -1.09403, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 8.82401, middle: 6.94116, offset: 5.98211, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, offset: 10.6349, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, offset: 18.81, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -2.728, middle: -2.9766, offset: -2.02788, time: 0.32, rule: "surprise.width"}
      UP: {apex: 0.258281, middle: 0.422103, offset: 0.165974, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, offset: 0.402748, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 9.7474, middle: 8.172, offset: 6.32489, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 11.2442, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 20.4415, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: 1.62447, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 9.7474, middle: 8.172, offset: 6.32489, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, offset: 11.2442, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, offset: 20.4415, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, offset: 0.72447, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, offset: -1.05099, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "eh":
    "b":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 8.6007, middle: 7.758, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 9.37892, middle: 8.226, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 16.6736, middle: 14.624, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 28.5528, middle: 22.1702, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 1.54649, middle: 1.6584, time: 0.36, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 7.10364, middle: 5.382, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 12.6287, middle: 9.568, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 23.8255, middle: 20.4422, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 1.02523, middle: 0.9456, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 8.6007, middle: 7.758, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.37794, middle: -2.5716, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.81852, middle: 0.7809, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "er":
    "b":
      ULH: {apex: 3.855, middle: 3.186, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.85333, middle: 5.664, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.5828, middle: 9.61824, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.85341, middle: 4.72572, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 8.6283, middle: 8.40128, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 15.1622, middle: 14.3462, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.36202, middle: -1.6041, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 4.75573, middle: 4.437, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 8.45464, middle: 7.888, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 17.0659, middle: 16.3862, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 4.14527, middle: 3.672, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.36936, middle: 6.528, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.6944, middle: 15.7862, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31532, middle: 1.2984, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.64498, middle: 5.526, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 10.0355, middle: 9.824, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 19.7342, middle: 19.0502, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 5.64498, middle: 5.526, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 10.0355, middle: 9.824, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 19.7342, middle: 19.0502, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 6.07958, middle: 6.0156, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 10.8082, middle: 10.6944, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.7208, middle: 19.6502, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.44266, middle: 1.5234, time: 0.45, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.855, middle: 3.186, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.85333, middle: 5.664, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.5828, middle: 9.61824, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.64498, middle: 5.526, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 10.0355, middle: 9.824, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 19.7342, middle: 19.0502, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 4.215, middle: 3.546, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.49333, middle: 6.304, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.0628, middle: 12.9782, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.98787, middle: 1.131, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.395, middle: 3.546, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.81333, middle: 6.304, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.7828, middle: 10.5782, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.93656, middle: 0.8106, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.64498, middle: 5.526, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 10.0355, middle: 9.824, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 19.7342, middle: 19.0502, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.20818, middle: 1.32, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 4.75573, middle: 4.437, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 8.45464, middle: 7.888, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 17.0659, middle: 16.3862, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.85341, middle: 4.72572, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 8.6283, middle: 8.40128, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 15.1622, middle: 14.3462, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.36202, middle: -1.6041, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 4.75573, middle: 4.437, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 8.45464, middle: 7.888, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 17.0659, middle: 16.3862, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.14527, middle: 3.672, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.36936, middle: 6.528, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.6944, middle: 15.7862, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.31532, middle: 1.2984, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.14527, middle: 3.672, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.36936, middle: 6.528, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.6944, middle: 15.7862, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.00532, middle: -2.6616, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.75573, middle: 4.437, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 8.45464, middle: 7.888, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 17.0659, middle: 16.3862, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.75573, middle: 4.437, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 8.45464, middle: 7.888, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 17.0659, middle: 16.3862, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.07108, middle: 1.0455, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ey":
    "b":
      ULH: {apex: 6.38364, middle: 5.562, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, offset: 1.54953, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 8.6007, middle: 7.758, offset: 6.91046, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, offset: 12.2852, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, offset: 23.0988, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, offset: -1.58887, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, offset: 0.14521, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 8.03614, middle: 7.11, offset: 6.32489, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, offset: 11.2442, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, offset: 20.4415, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, offset: 1.62447, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "f":
      ULH: {apex: 7.40306, middle: 5.12658, offset: 5.98211, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, offset: 10.6349, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, offset: 18.81, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, offset: 1.78788, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, offset: -1.09403, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 8.22017, middle: 7.488, offset: 6.12671, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, offset: 10.8919, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, offset: 20.1846, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, offset: 2.00041, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "k":
      ULH: {apex: 8.22017, middle: 7.488, offset: 6.12671, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, offset: 10.8919, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, offset: 20.1846, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, offset: 2.00041, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "l":
      ULH: {apex: 9.37892, middle: 8.226, offset: 7.84985, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 16.6736, middle: 14.624, offset: 13.9553, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 28.5528, middle: 22.1702, offset: 24.1832, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 1.54649, middle: 1.6584, offset: 2.09041, time: 0.36, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 6.38364, middle: 5.562, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, offset: 1.54953, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 8.22017, middle: 7.488, offset: 6.12671, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, offset: 10.8919, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, offset: 20.1846, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, offset: 2.00041, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "p":
      ULH: {apex: 6.38364, middle: 5.562, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, offset: 1.54953, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, offset: -0.494442, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 7.10364, middle: 5.382, offset: 6.17166, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 12.6287, middle: 9.568, offset: 10.9718, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 23.8255, middle: 20.4422, offset: 20.1534, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 1.02523, middle: 0.9456, offset: 1.36047, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.423807, middle: -0.330399, offset: -0.697442, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, offset: -0.312538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 8.22017, middle: 7.488, offset: 6.12671, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, offset: 10.8919, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, offset: 20.1846, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, offset: 2.00041, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, offset: -1.05099, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "s":
      ULH: {apex: 8.03614, middle: 7.11, offset: 6.32489, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, offset: 11.2442, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, offset: 20.4415, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, offset: 1.62447, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "sh":
      ULH: {apex: 8.6007, middle: 7.758, offset: 6.91046, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, offset: 12.2852, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, offset: 23.0988, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, offset: -1.58887, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, offset: 0.14521, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 8.03614, middle: 7.11, offset: 6.32489, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, offset: 11.2442, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, offset: 20.4415, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, offset: 1.62447, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "v":
      ULH: {apex: 7.40306, middle: 5.12658, offset: 5.98211, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, offset: 10.6349, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, offset: 18.81, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, offset: 1.78788, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, offset: -1.09403, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 7.40306, middle: 5.12658, offset: 5.98211, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, offset: 10.6349, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, offset: 18.81, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.37794, middle: -2.5716, offset: -2.02788, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.212127, middle: 0.450101, offset: 0.165974, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, offset: 0.402748, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 8.03614, middle: 7.11, offset: 6.32489, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, offset: 11.2442, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, offset: 20.4415, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, offset: 1.62447, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "z":
      ULH: {apex: 8.03614, middle: 7.11, offset: 6.32489, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, offset: 11.2442, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, offset: 20.4415, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.81852, middle: 0.7809, offset: 0.72447, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, offset: -1.05099, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
  "ih":
    "b":
      ULH: {apex: 3.02167, middle: 2.6496, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.37186, middle: 4.71041, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.231, middle: 13.1942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.03705, middle: 1.14432, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.98592, middle: 3.8016, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 7.08607, middle: 6.7584, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 12.8819, middle: 11.6102, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.1151, middle: -1.36128, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 3.2695, middle: 3.0672, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.81244, middle: 5.4528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.7213, middle: 15.3062, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.08227, middle: 0.97008, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.68591, middle: 2.3904, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.77496, middle: 4.24961, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.5808, middle: 13.7222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.23329, middle: 1.30272, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.23643, middle: 4.2048, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.53143, middle: 7.47521, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 18.509, middle: 18.3302, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.46154, middle: 1.51872, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 4.23643, middle: 4.2048, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.53143, middle: 7.47521, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 18.509, middle: 18.3302, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.46154, middle: 1.51872, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.45694, middle: 4.41216, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 7.92344, middle: 7.84385, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 17.7514, middle: 17.8022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.53354, middle: 1.59072, time: 0.45, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.55}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.02167, middle: 2.6496, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.37186, middle: 4.71041, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.231, middle: 13.1942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.03705, middle: 1.14432, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.23643, middle: 4.2048, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.53143, middle: 7.47521, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 18.509, middle: 18.3302, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.46154, middle: 1.51872, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 3.02167, middle: 2.6496, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.37186, middle: 4.71041, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.231, middle: 13.1942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.03705, middle: 1.14432, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.30967, middle: 2.6496, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.88386, middle: 4.71041, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.711, middle: 13.1942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.95495, middle: 0.91968, time: 0.643, rule: "surprise.width"}
      UP: {apex: -0.602771, middle: -0.4669, time: 0.143}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.23643, middle: 4.2048, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 7.53143, middle: 7.47521, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 18.509, middle: 18.3302, time: 0.467, rule: "surprise.opening"}
      LW: {apex: 1.46154, middle: 1.51872, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.2695, middle: 3.0672, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.81244, middle: 5.4528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.7213, middle: 15.3062, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.08227, middle: 0.97008, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.98592, middle: 3.8016, time: 0.667, rule: "surprise.opening"}
      LLH: {apex: 7.08607, middle: 6.7584, time: 0.667, rule: "surprise.opening"}
      JAW: {apex: 12.8819, middle: 11.6102, time: 0.667, rule: "surprise.opening"}
      LW: {apex: -1.1151, middle: -1.36128, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 3.2695, middle: 3.0672, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.81244, middle: 5.4528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.7213, middle: 15.3062, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.08227, middle: 0.97008, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.68591, middle: 2.3904, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.77496, middle: 4.24961, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.5808, middle: 13.7222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.23329, middle: 1.30272, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.68591, middle: 2.3904, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.77496, middle: 4.24961, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 14.5808, middle: 13.7222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.40129, middle: -2.15328, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.310373, middle: 0.387101, time: 0.333}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.2695, middle: 3.0672, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.81244, middle: 5.4528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.7213, middle: 15.3062, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.08227, middle: 0.97008, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.2695, middle: 3.0672, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 5.81244, middle: 5.4528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.7213, middle: 15.3062, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.08227, middle: 0.97008, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "iy":
    "b":
      ULH: {apex: 5.45166, middle: 5.004, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.69184, middle: 8.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.2334, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.54953, middle: 1.6854, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 6.91046, middle: 6.624, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 12.2852, middle: 11.776, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 23.0988, middle: 21.0182, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.58887, middle: -2.0766, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.78788, middle: 1.8834, time: 0.25, rule: "surprise.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 7.84985, middle: 6.48, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 13.9553, middle: 11.52, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 24.1832, middle: 20.3462, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 2.09041, middle: 2.1984, time: 0.36, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.4}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.45166, middle: 5.004, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.69184, middle: 8.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.2334, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.54953, middle: 1.6854, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 5.45166, middle: 5.004, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.69184, middle: 8.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.2334, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.54953, middle: 1.6854, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.17166, middle: 5.364, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 10.9718, middle: 9.536, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 20.1534, middle: 19.0022, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 1.36047, middle: 1.2246, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.697442, middle: -0.536899, time: 0.5}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 6.91046, middle: 6.624, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 12.2852, middle: 11.776, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 23.0988, middle: 21.0182, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.58887, middle: -2.0766, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.78788, middle: 1.8834, time: 0.25, rule: "surprise.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.02788, middle: -2.1666, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.72447, middle: 0.5334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ow":
    "b":
      ULH: {apex: 5.52899, middle: 5.247, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: -3.90514, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 7.59546, middle: 6.1182, offset: 4.89997, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 13.503, middle: 10.8768, offset: 8.71105, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 22.8989, middle: 19.2422, offset: 15.3247, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, offset: -3.23632, time: 0.294, rule: "surprise.width"}
      UP: {apex: 1.56433, middle: 1.4686, offset: 2.81045, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, offset: 1.8692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 6.99932, middle: 6.066, offset: 4.25124, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 7.55777, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 11.4308, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: -3.91887, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.12074, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 9.10354, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 15.5023, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, offset: -3.91615, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: 0.915876, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 7.70414, middle: 5.967, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: -3.73887, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 7.70414, middle: 5.967, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: -3.73887, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 8.12998, middle: 7.434, offset: 5.35194, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 14.4533, middle: 13.216, offset: 9.51456, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 24.7666, middle: 18.7142, offset: 16.6108, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -1.43152, middle: -1.4241, offset: -3.86561, time: 0.486, rule: "surprise.width"}
      UP: {apex: 0.632679, middle: 0.639102, offset: 1.5281, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, offset: 1.0185, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 5.52899, middle: 5.247, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: -3.90514, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 7.70414, middle: 5.967, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: -3.73887, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 5.52899, middle: 5.247, offset: 3.74234, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 6.65305, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 15.6026, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: -3.90514, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: 1.79235, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 6.78899, middle: 5.247, offset: 5.54234, time: 0.364, rule: "surprise.opening"}
      LLH: {apex: 12.0694, middle: 9.328, offset: 9.85306, time: 0.364, rule: "surprise.opening"}
      JAW: {apex: 22.5101, middle: 18.2342, offset: 17.5226, time: 0.364, rule: "surprise.opening"}
      LW: {apex: -1.20257, middle: -1.11, offset: -3.09514, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.75109, middle: 0.6146, offset: 1.65235, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, offset: 1.03468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 7.70414, middle: 5.967, offset: 5.09466, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 9.05717, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 16.4566, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: -3.73887, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: 1.46748, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.99932, middle: 6.066, offset: 4.25124, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 7.55777, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 11.4308, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: -3.91887, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 7.59546, middle: 6.1182, offset: 4.89997, time: 0.588, rule: "surprise.opening"}
      LLH: {apex: 13.503, middle: 10.8768, offset: 8.71105, time: 0.588, rule: "surprise.opening"}
      JAW: {apex: 22.8989, middle: 19.2422, offset: 15.3247, time: 0.588, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, offset: -3.23632, time: 0.294, rule: "surprise.width"}
      UP: {apex: 0.794333, middle: 1.1536, offset: 1.27045, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.9692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 6.99932, middle: 6.066, offset: 4.25124, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 7.55777, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 11.4308, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: -3.91887, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.12074, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 9.10354, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 15.5023, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, offset: -3.91615, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: 0.915876, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.12074, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 9.10354, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 15.5023, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -3.41208, middle: -3.6066, offset: -4.09615, time: 0.45, rule: "surprise.width"}
      UP: {apex: 1.18208, middle: 1.3251, offset: 2.10588, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, offset: 1.46428, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.99932, middle: 6.066, offset: 4.25124, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 7.55777, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 11.4308, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: -3.91887, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 6.99932, middle: 6.066, offset: 4.25124, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 7.55777, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 11.4308, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: -3.91887, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: 1.90753, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "oy":
    "b":
      ULH: {apex: 5.52899, middle: 5.247, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: 1.54953, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 7.59546, middle: 6.1182, offset: 6.91046, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 13.503, middle: 10.8768, offset: 12.2852, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 22.8989, middle: 19.2422, offset: 23.0988, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, offset: -1.58887, time: 0.294, rule: "surprise.width"}
      UP: {apex: 1.56433, middle: 1.4686, offset: 0.14521, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 6.99932, middle: 6.066, offset: 6.32489, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 11.2442, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 20.4415, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: 1.62447, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.98211, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 10.6349, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 18.81, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, offset: 1.78788, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: -1.09403, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 7.70414, middle: 5.967, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: 2.00041, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 7.70414, middle: 5.967, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: 2.00041, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 8.12998, middle: 7.434, offset: 7.84985, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 14.4533, middle: 13.216, offset: 13.9553, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 24.7666, middle: 18.7142, offset: 24.1832, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -1.43152, middle: -1.4241, offset: 2.09041, time: 0.486, rule: "surprise.width"}
      UP: {apex: 0.632679, middle: 0.639102, offset: -1.05099, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, offset: -0.692533, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 5.52899, middle: 5.247, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: 1.54953, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 7.70414, middle: 5.967, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: 2.00041, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 5.52899, middle: 5.247, offset: 5.45166, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, offset: 9.69184, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, offset: 18.2334, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, offset: 1.54953, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, offset: -0.494442, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 6.78899, middle: 5.247, offset: 6.17166, time: 0.364, rule: "surprise.opening"}
      LLH: {apex: 12.0694, middle: 9.328, offset: 10.9718, time: 0.364, rule: "surprise.opening"}
      JAW: {apex: 22.5101, middle: 18.2342, offset: 20.1534, time: 0.364, rule: "surprise.opening"}
      LW: {apex: -1.20257, middle: -1.11, offset: 1.36047, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.75109, middle: 0.6146, offset: -0.697442, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, offset: -0.312538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 7.70414, middle: 5.967, offset: 6.12671, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, offset: 10.8919, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, offset: 20.1846, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, offset: 2.00041, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, offset: -1.05099, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.99932, middle: 6.066, offset: 6.32489, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 11.2442, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 20.4415, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: 1.62447, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 7.59546, middle: 6.1182, offset: 6.91046, time: 0.588, rule: "surprise.opening"}
      LLH: {apex: 13.503, middle: 10.8768, offset: 12.2852, time: 0.588, rule: "surprise.opening"}
      JAW: {apex: 22.8989, middle: 19.2422, offset: 23.0988, time: 0.588, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, offset: -1.58887, time: 0.294, rule: "surprise.width"}
      UP: {apex: 0.794333, middle: 1.1536, offset: 0.14521, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 6.99932, middle: 6.066, offset: 6.32489, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 11.2442, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 20.4415, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: 1.62447, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.98211, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 10.6349, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 18.81, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, offset: 1.78788, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, offset: -1.09403, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 6.97237, middle: 5.59458, offset: 5.98211, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, offset: 10.6349, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, offset: 18.81, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -3.41208, middle: -3.6066, offset: -2.02788, time: 0.45, rule: "surprise.width"}
      UP: {apex: 1.18208, middle: 1.3251, offset: 0.165974, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, offset: 0.402748, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.99932, middle: 6.066, offset: 6.32489, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 11.2442, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 20.4415, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: 1.62447, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 6.99932, middle: 6.066, offset: 6.32489, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, offset: 11.2442, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, offset: 20.4415, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, offset: 0.72447, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, offset: -1.05099, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "uh":
    "b":
      ULH: {apex: 3.5748, middle: 3.168, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.35521, middle: 5.632, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.5984, middle: 11.1302, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.97291, middle: -2.0208, time: 0.562, rule: "surprise.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.48926, middle: 3.4128, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.20315, middle: 6.0672, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.38024, middle: 6.72384, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.52125, middle: -1.7508, time: 0.75, rule: "surprise.width"}
      UP: {apex: 1.23704, middle: 1.27155, time: 0.5}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.9168, middle: 3.8556, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 6.9632, middle: 6.8544, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 10.6502, middle: 10.0742, time: 0.571, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.75247, middle: 3.564, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 6.67106, middle: 6.336, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 10.7235, middle: 10.3142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -1.93165, middle: -2.0658, time: 0.667, rule: "surprise.width"}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 3.85391, middle: 3.8484, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 6.85139, middle: 6.8416, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 10.5516, middle: 12.0902, time: 0.467, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.6, rule: "surprise.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.85391, middle: 3.8484, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 6.85139, middle: 6.8416, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 10.5516, middle: 12.0902, time: 0.467, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.6, rule: "surprise.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.63133, middle: 4.608, time: 0.267, rule: "surprise.opening"}
      LLH: {apex: 8.23348, middle: 8.192, time: 0.267, rule: "surprise.opening"}
      JAW: {apex: 12.8833, middle: 12.6278, time: 0.4, rule: "surprise.opening"}
      LW: {apex: -1.99853, middle: -2.0883, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.730095, middle: 0.73955, time: 0.333}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.5748, middle: 3.168, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.35521, middle: 5.632, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.5984, middle: 11.1302, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.97291, middle: -2.0208, time: 0.562, rule: "surprise.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.85391, middle: 3.8484, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 6.85139, middle: 6.8416, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 10.5516, middle: 12.0902, time: 0.467, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.6, rule: "surprise.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 3.5748, middle: 3.168, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.35521, middle: 5.632, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.5984, middle: 11.1302, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.97291, middle: -2.0208, time: 0.562, rule: "surprise.width"}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.5748, middle: 3.168, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.35521, middle: 5.632, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.5984, middle: 11.1302, time: 0.625, rule: "surprise.opening"}
      LW: {apex: -1.47791, middle: -1.3458, time: 0.562, rule: "surprise.width"}
      UP: {apex: 0.69856, middle: 0.64155, time: 0.625}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.85391, middle: 3.8484, time: 0.467, rule: "surprise.opening"}
      LLH: {apex: 6.85139, middle: 6.8416, time: 0.467, rule: "surprise.opening"}
      JAW: {apex: 10.5516, middle: 12.0902, time: 0.467, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.6, rule: "surprise.width"}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.9168, middle: 3.8556, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 6.9632, middle: 6.8544, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 10.6502, middle: 10.0742, time: 0.571, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.48926, middle: 3.4128, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.20315, middle: 6.0672, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.38024, middle: 6.72384, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.52125, middle: -1.7508, time: 0.75, rule: "surprise.width"}
      UP: {apex: 1.34204, middle: 1.20155, time: 0.5}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.9168, middle: 3.8556, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 6.9632, middle: 6.8544, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 10.6502, middle: 10.0742, time: 0.571, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.75247, middle: 3.564, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 6.67106, middle: 6.336, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 10.7235, middle: 10.3142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -1.93165, middle: -2.0658, time: 0.667, rule: "surprise.width"}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 3.75247, middle: 3.564, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.67106, middle: 6.336, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 10.7235, middle: 10.3142, time: 0.733, rule: "surprise.opening"}
      LW: {apex: -2.15665, middle: -2.2008, time: 0.667, rule: "surprise.width"}
      UP: {apex: 1.01902, middle: 1.07905, time: 0.533}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "y":
      ULH: {apex: 3.9168, middle: 3.8556, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 6.9632, middle: 6.8544, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 10.6502, middle: 10.0742, time: 0.571, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.9168, middle: 3.8556, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 6.9632, middle: 6.8544, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 10.6502, middle: 10.0742, time: 0.571, rule: "surprise.opening"}
      LW: {apex: -1.7283, middle: -1.8633, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "uw":
    "b":
      ULH: {apex: 3.74234, middle: 4.374, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.65305, middle: 7.776, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6026, middle: 13.6262, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.90514, middle: -4.0566, time: 0.705, rule: "surprise.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.89997, middle: 3.3444, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 8.71105, middle: 5.9456, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 15.3247, middle: 11.0342, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -3.23632, middle: -3.6066, time: 0.294, rule: "surprise.width"}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -3.91615, middle: -4.0566, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 5.35194, middle: 4.896, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 9.51456, middle: 8.704, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 16.6108, middle: 13.4342, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -3.86561, middle: -3.9666, time: 0.486, rule: "surprise.width"}
      UP: {apex: 1.5281, middle: 1.5631, time: 0.714}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.74234, middle: 4.374, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.65305, middle: 7.776, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6026, middle: 13.6262, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.90514, middle: -4.0566, time: 0.705, rule: "surprise.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.74234, middle: 4.374, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.65305, middle: 7.776, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6026, middle: 13.6262, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.90514, middle: -4.0566, time: 0.705, rule: "surprise.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.54234, middle: 5.094, time: 0.364, rule: "surprise.opening"}
      LLH: {apex: 9.85306, middle: 9.056, time: 0.364, rule: "surprise.opening"}
      JAW: {apex: 17.5226, middle: 14.5862, time: 0.364, rule: "surprise.opening"}
      LW: {apex: -3.09514, middle: -2.8866, time: 0.705, rule: "surprise.width"}
      UP: {apex: 1.65235, middle: 1.3531, time: 0.614}
      LP: {apex: 1.03468, middle: 0.8685, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 4.89997, middle: 3.3444, time: 0.588, rule: "surprise.opening"}
      LLH: {apex: 8.71105, middle: 5.9456, time: 0.588, rule: "surprise.opening"}
      JAW: {apex: 15.3247, middle: 11.0342, time: 0.588, rule: "surprise.opening"}
      LW: {apex: -3.23632, middle: -3.6066, time: 0.294, rule: "surprise.width"}
      UP: {apex: 1.27045, middle: 2.2631, time: 0.235}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -3.91615, middle: -4.0566, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -4.09615, middle: -4.2366, time: 0.45, rule: "surprise.width"}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 3.93024, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.3056, time: 0.6, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.855997, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.95232, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.46877, time: 0.625, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "eh":
      ULH: {apex: -1.29512, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.49894, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.60049, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.24024, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.06763, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.89538, time: 0.786, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.361993, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 5.9744, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.625, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
  "ch":
    "aa":
      ULH: {apex: 2.90456, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.16367, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.50734, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.36918, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.99128, time: 0.4, rule: "surprise.opening"}
      LLH: {apex: 5.31781, time: 0.4, rule: "surprise.opening"}
      JAW: {apex: 8.44156, time: 0.4, rule: "surprise.opening"}
      LW: {apex: -3.12289, time: 0.5, rule: "surprise.width"}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 3.06349, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 5.4462, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 9.00599, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -2.40761, time: 0.571, rule: "surprise.width"}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.22241, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 5.72873, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 8.50463, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -2.44604, time: 0.571, rule: "surprise.width"}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.07798, time: 0.4, rule: "surprise.opening"}
      LLH: {apex: 5.47195, time: 0.4, rule: "surprise.opening"}
      JAW: {apex: 7.37578, time: 0.4, rule: "surprise.opening"}
      LW: {apex: -3.8766, time: 0.5, rule: "surprise.width"}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "aa":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.14179, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.824, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "f":
    "aa":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "g":
    "aa":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "k":
    "aa":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "l":
    "aa":
      ULH: {apex: 6.984, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.416, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.1988, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 5.75299, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 10.2276, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 18.1862, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -1.41592, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 6.25842, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 11.1261, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 20.0582, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.7256, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "iy":
      ULH: {apex: 5.53284, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 9.83616, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 18.4262, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 2.2524, time: 0.4, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "uw":
      ULH: {apex: 4.522, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 8.0391, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 14.6822, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -4.03063, time: 0.556, rule: "surprise.width"}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.20516, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.109782, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.817093, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 6.43298, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.02374, time: 0.688, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.18388, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.46623, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.442798, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.13723, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.7273, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.99538, time: 0.5, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.403656, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.66081, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.93769, time: 0.688, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "aa":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.24122, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.074564, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -1.01083, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 5.93082, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.653082, time: 0.875, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.40347, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.5391, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.460406, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.31356, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 2.83699, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.99538, time: 0.786, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.528283, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.62042, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.2316, time: 0.875, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
  "r":
    "aa":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.393613, time: 0.375}
      LP: {apex: 0.259594, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -2.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19469, time: 0.8}
      LP: {apex: 0.879409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 4.38278, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 0.5906, time: 0.875, rule: "surprise.width"}
      UP: {apex: -0.07849, time: 0.875}
      LP: {apex: -0.064156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "iy":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.55059, time: 0.7}
      LP: {apex: -0.387905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.99577, time: 0.8}
      LP: {apex: 1.49923, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "s":
    "aa":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.14179, time: 0.35, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.35, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.35, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.7, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "sh":
    "aa":
      ULH: {apex: 2.90456, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.16367, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.50734, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.36918, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.99128, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.31781, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.44156, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.12289, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.88329, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.12586, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.98471, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.40761, time: 0.571, rule: "surprise.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.86201, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.08804, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.4621, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.44604, time: 0.571, rule: "surprise.width"}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.07798, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.47195, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.37578, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.8766, time: 0.5, rule: "surprise.width"}
      UP: {apex: 2.38979, time: 0.5}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "aa":
      ULH: {apex: 3.67795, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.53857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 12.7609, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.50179, time: 0.438, rule: "surprise.opening"}
      LLH: {apex: 6.22542, time: 0.438, rule: "surprise.opening"}
      JAW: {apex: 10.8905, time: 0.438, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.875, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.93131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.21123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.0885, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.64815, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "v":
    "aa":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "w":
    "aa":
      ULH: {apex: 2.83546, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.0408, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.66293, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.60515, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.21792, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 3.94296, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.93202, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.02057, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 2.19728, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.90629, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.99105, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.3462, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.55912, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 2.77178, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.31917, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.08724, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.60038, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.84513, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.20112, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.43599, time: 0.733, rule: "surprise.width"}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
  "y":
    "aa":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.14179, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -0.97443, time: 0.824, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "z":
    "aa":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.14179, time: 0.35, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.35, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.35, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.7, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
