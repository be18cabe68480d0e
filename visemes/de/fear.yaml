# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (fear), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/de/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang de: rules fear.width, fear.opening"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "de"
emotion: fear
vowels:
  "a":
    "b":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 7.72101, middle: 6.07352, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 9.5445, middle: 8.7255, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.968, middle: 15.512, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5}
      LW: {apex: 1.90257, middle: 2.0184, time: 0.435, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 7.03118, middle: 4.725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 12.4998, middle: 8.4, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 22.9146, middle: 18.2352, time: 0.5}
      LW: {apex: 1.59, middle: 1.5666, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ts":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 7.72101, middle: 6.07352, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ç":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɡ":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 9.00457, middle: 7.7805, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "e":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "i":
    "b":
      ULH: {apex: 4.7702, middle: 4.3785, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.48036, middle: 7.784, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 2.44953, middle: 2.5854, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 5.53428, middle: 5.292, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 9.83871, middle: 9.408, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 2.52447, middle: 2.3334, time: 0.457, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 5.36087, middle: 5.229, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 9.53044, middle: 9.296, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.90041, middle: 3.0084, time: 0.32, rule: "fear.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 6.04666, middle: 5.796, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 10.7496, middle: 10.304, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -0.68887, middle: -1.1766, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "o":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 6.64603, middle: 5.35342, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "y":
    "b":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.61312, middle: 1.65879, time: 0.614}
      LP: {apex: 1.11121, middle: 1.16626, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 4.48064, middle: 3.717, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 7.96559, middle: 6.608, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.01615, middle: -3.1566, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.824288, middle: 0.93429, time: 0.8}
      LP: {apex: 0.867847, middle: 0.804148, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.68295, middle: 4.284, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 8.32524, middle: 7.616, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 13.8423, middle: 11.1952, time: 0.286}
      LW: {apex: -2.96561, middle: -3.0666, time: 0.486, rule: "fear.width"}
      UP: {apex: 1.37529, middle: 1.40679, time: 0.714}
      LP: {apex: 0.91665, middle: 0.96165, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.61312, middle: 1.65879, time: 0.614}
      LP: {apex: 1.11121, middle: 1.16626, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.27455, middle: 3.82725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.82142, middle: 6.804, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.00514, middle: -3.1566, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.61312, middle: 1.65879, time: 0.614}
      LP: {apex: 1.11121, middle: 1.16626, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.84955, middle: 4.45725, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 8.62142, middle: 7.924, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 14.6022, middle: 12.1552, time: 0.364}
      LW: {apex: -2.19514, middle: -1.9866, time: 0.705, rule: "fear.width"}
      UP: {apex: 1.48711, middle: 1.21779, time: 0.614}
      LP: {apex: 0.931212, middle: 0.78165, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 4.48064, middle: 3.717, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 7.96559, middle: 6.608, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.01615, middle: -3.1566, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.824288, middle: 0.93429, time: 0.8}
      LP: {apex: 0.867847, middle: 0.804148, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 3.71984, middle: 3.465, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 6.61305, middle: 6.16, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.01887, middle: -2.8866, time: 0.727, rule: "fear.width"}
      UP: {apex: 1.71678, middle: 1.78479, time: 0.606}
      LP: {apex: 1.06834, middle: 1.09665, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 4.45783, middle: 2.56725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.92502, middle: 4.564, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -2.83887, middle: -2.9136, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.32073, middle: 1.21779, time: 0.625}
      LP: {apex: 1.14165, middle: 1.11915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 4.28748, middle: 2.92635, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 7.62217, middle: 5.2024, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.588}
      LW: {apex: -2.33632, middle: -2.7066, time: 0.294, rule: "fear.width"}
      UP: {apex: 1.14341, middle: 2.03679, time: 0.235}
      LP: {apex: 0.87228, middle: 1.13715, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ø":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.569411, middle: 0.575192, time: 0.714}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.675981, middle: 0.55314, time: 0.614}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 6.64603, middle: 5.35342, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.7149, middle: 1.03824, time: 0.235}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "œ":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.569411, middle: 0.575192, time: 0.714}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.675981, middle: 0.55314, time: 0.614}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 6.64603, middle: 5.35342, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.7149, middle: 1.03824, time: 0.235}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɑ":
    "b":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 7.72101, middle: 6.07352, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 9.5445, middle: 8.7255, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.968, middle: 15.512, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5}
      LW: {apex: 1.90257, middle: 2.0184, time: 0.435, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 6.40118, middle: 5.355, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.3799, middle: 9.52, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.72906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 7.03118, middle: 4.725, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 12.4998, middle: 8.4, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 22.9146, middle: 18.2352, time: 0.5}
      LW: {apex: 1.59, middle: 1.5666, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ts":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 7.72101, middle: 6.07352, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 13.7262, middle: 10.7974, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 2.042, middle: 1.9734, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ç":
      ULH: {apex: 8.52897, middle: 7.1505, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 15.1626, middle: 12.712, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.81257, middle: 1.9284, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɡ":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 9.02442, middle: 7.875, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 16.0435, middle: 14.0, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.63906, middle: 1.8366, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 9.00457, middle: 7.7805, time: 0.514, rule: "fear.opening"}
      LLH: {apex: 16.0081, middle: 13.832, time: 0.514, rule: "fear.opening"}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514}
      LW: {apex: -0.7037, middle: -0.9516, time: 0.143, rule: "fear.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ɔ":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 6.64603, middle: 5.35342, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ə":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ɛ":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ɜ":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ɪ":
    "b":
      ULH: {apex: 5.58569, middle: 4.86675, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 9.93011, middle: 8.652, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 2.08929, middle: 2.211, time: 0.65, rule: "fear.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "h":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "j":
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
    "t":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ts":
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
    "z":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.71852, middle: 1.6809, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ç":
      ULH: {apex: 7.03162, middle: 6.22125, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 12.5007, middle: 11.06, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 2.16852, middle: 2.1309, time: 0.457, rule: "fear.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ɡ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 7.19265, middle: 6.552, time: 0.44, rule: "fear.opening"}
      LLH: {apex: 12.7869, middle: 11.648, time: 0.44, rule: "fear.opening"}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 2.26973, middle: 2.4225, time: 0.32, rule: "fear.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʃ":
      ULH: {apex: 7.52561, middle: 6.78825, time: 0.429, rule: "fear.opening"}
      LLH: {apex: 13.3789, middle: 12.068, time: 0.429, rule: "fear.opening"}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -0.69629, middle: -1.0641, time: 0.457, rule: "fear.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ʊ":
    "b":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "h":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.11373, middle: 6.50475, time: 0.371, rule: "fear.opening"}
      LLH: {apex: 12.6466, middle: 11.564, time: 0.371, rule: "fear.opening"}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -0.53152, middle: -0.5241, time: 0.486, rule: "fear.width"}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.83786, middle: 4.59112, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 8.60066, middle: 8.162, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -0.63804, middle: -0.66, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.94036, middle: 4.59112, time: 0.364, rule: "fear.opening"}
      LLH: {apex: 10.5607, middle: 8.162, time: 0.364, rule: "fear.opening"}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.302569, middle: -0.21, time: 0.705, rule: "fear.width"}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ts":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 6.10083, middle: 4.89526, time: 0.45, rule: "fear.opening"}
      LLH: {apex: 10.8459, middle: 8.70268, time: 0.45, rule: "fear.opening"}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -0.48708, middle: -0.5916, time: 0.45, rule: "fear.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ç":
      ULH: {apex: 6.12441, middle: 5.30775, time: 0.455, rule: "fear.opening"}
      LLH: {apex: 10.8879, middle: 9.436, time: 0.455, rule: "fear.opening"}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -0.60315, middle: -0.4791, time: 0.727, rule: "fear.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "ɡ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.74113, middle: 5.22113, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 11.9842, middle: 9.282, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -0.59991, middle: -0.5385, time: 0.5, rule: "fear.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʃ":
      ULH: {apex: 6.64603, middle: 5.35342, time: 0.588, rule: "fear.opening"}
      LLH: {apex: 11.8151, middle: 9.5172, time: 0.588, rule: "fear.opening"}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588}
      LW: {apex: -1.52001, middle: -1.8291, time: 0.294, rule: "fear.width"}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 2.50049, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.55636, time: 0.5}
      LW: {apex: 2.79538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -0.56877, time: 0.625, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "y":
      ULH: {apex: -1.24024, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.55636, time: 0.5}
      LW: {apex: 2.79538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: -1.29512, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 2.50049, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɑ":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɔ":
      ULH: {apex: -0.855997, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -0.56877, time: 0.625, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "ə":
      ULH: {apex: -1.29512, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 2.50049, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɜ":
      ULH: {apex: -1.35, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 2.2056, time: 0.6, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.29512, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 2.50049, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: -0.855997, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -0.56877, time: 0.625, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
  "d":
    "a":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.74907, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.57443, time: 0.824, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.74907, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.57443, time: 0.824, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ə":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.74907, time: 0.412, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.412, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.57443, time: 0.824, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "f":
    "a":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɑ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɔ":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɜ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "h":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "j":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "k":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "l":
    "a":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 5.47612, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 9.73532, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.6256, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 4.84124, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 8.60664, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 3.1524, time: 0.4, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 5.03387, time: 0.556, rule: "fear.opening"}
      LLH: {apex: 8.94911, time: 0.556, rule: "fear.opening"}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -0.51592, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "y":
      ULH: {apex: 4.84124, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 8.60664, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 3.1524, time: 0.4, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ø":
      ULH: {apex: 5.47612, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 9.73532, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.6256, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "œ":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 5.03387, time: 0.556, rule: "fear.opening"}
      LLH: {apex: 8.94911, time: 0.556, rule: "fear.opening"}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -0.51592, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ə":
      ULH: {apex: 5.47612, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 9.73532, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.6256, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 6.111, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 10.864, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 2.0988, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 5.47612, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 9.73532, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.6256, time: 0.4, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ʊ":
      ULH: {apex: 5.03387, time: 0.556, rule: "fear.opening"}
      LLH: {apex: 8.94911, time: 0.556, rule: "fear.opening"}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -0.51592, time: 0.556, rule: "fear.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 1.3428, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.93942, time: 0.5}
      LW: {apex: 1.89538, time: 0.5, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.123738, time: 0.688, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "y":
      ULH: {apex: -1.13723, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.93942, time: 0.5}
      LW: {apex: 1.89538, time: 0.5, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: -1.18388, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 1.3428, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɑ":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɔ":
      ULH: {apex: -0.817093, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.123738, time: 0.688, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "ə":
      ULH: {apex: -1.18388, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 1.3428, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɜ":
      ULH: {apex: -1.23053, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.790218, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.18388, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 1.3428, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: -0.817093, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.123738, time: 0.688, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 1.36041, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.36416, time: 0.5}
      LW: {apex: 1.89538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: 0.246918, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "y":
      ULH: {apex: -1.31356, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.36416, time: 0.5}
      LW: {apex: 1.89538, time: 0.786, rule: "fear.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: -1.40347, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 1.36041, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɑ":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɔ":
      ULH: {apex: -1.01083, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: 0.246918, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "ə":
      ULH: {apex: -1.40347, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 1.36041, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɜ":
      ULH: {apex: -1.49337, time: 0.533, rule: "fear.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.825436, time: 0.667, rule: "fear.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.40347, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 1.36041, time: 0.786, rule: "fear.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: -1.01083, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: 0.246918, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
  "r":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "s":
    "a":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "ə":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
  "t":
    "a":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.5649, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.55982, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.20679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.06407, time: 0.438, rule: "fear.opening"}
      LLH: {apex: 5.44724, time: 0.438, rule: "fear.opening"}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -0.57443, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.20679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.5649, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.55982, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.06407, time: 0.438, rule: "fear.opening"}
      LLH: {apex: 5.44724, time: 0.438, rule: "fear.opening"}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -0.57443, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "ə":
      ULH: {apex: 2.5649, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.55982, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 3.21821, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 5.72125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.5649, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.55982, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.06407, time: 0.438, rule: "fear.opening"}
      LLH: {apex: 5.44724, time: 0.438, rule: "fear.opening"}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -0.57443, time: 0.875, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
  "ts":
    "a":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "ə":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
  "v":
    "a":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: -0.140683, time: 0.5, rule: "fear.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.88538, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɑ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɔ":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɜ":
      ULH: {apex: 0.205956, time: 0.571, rule: "fear.opening"}
      LLH: {apex: 0.366144, time: 0.571, rule: "fear.opening"}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 2.2956, time: 0.524, rule: "fear.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0291192, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 0.0517684, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 2.59049, time: 0.429, rule: "fear.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 0.744999, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 1.32444, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -0.52377, time: 0.733, rule: "fear.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "z":
    "a":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "ə":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
  "ç":
    "a":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "y":
      ULH: {apex: 1.9116, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.39841, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.63246, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "ə":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.5882, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.60125, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.95873, time: 0.417, rule: "fear.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.2499, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 3.99983, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.29559, time: 0.3, rule: "fear.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.74907, time: 0.35, rule: "fear.opening"}
      LLH: {apex: 4.88725, time: 0.35, rule: "fear.opening"}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -0.57443, time: 0.7, rule: "fear.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
  "ɡ":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 2.4906, time: 0.7, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "ɾ":
    "a":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "i":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "y":
      ULH: {apex: 3.6596, time: 0.6, rule: "fear.opening"}
      LLH: {apex: 6.50596, time: 0.6, rule: "fear.opening"}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 3.0624, time: 0.7, rule: "fear.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "œ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ə":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "ɛ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 4.01027, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 7.12936, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.9188, time: 0.5, rule: "fear.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.83494, time: 0.75, rule: "fear.opening"}
      LLH: {apex: 6.81766, time: 0.75, rule: "fear.opening"}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 2.4906, time: 0.875, rule: "fear.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "ʊ":
      ULH: {apex: 3.34281, time: 0.533, rule: "fear.opening"}
      LLH: {apex: 5.94279, time: 0.533, rule: "fear.opening"}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -0.56092, time: 0.267, rule: "fear.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "ʃ":
    "a":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.52288, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.48513, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.50426, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.45203, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.71839, time: 0.5}
      LW: {apex: -1.54604, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.61737, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.65309, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.03463, time: 0.5}
      LW: {apex: -2.22289, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "y":
      ULH: {apex: 2.50426, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.45203, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.71839, time: 0.5}
      LW: {apex: -1.54604, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "ø":
      ULH: {apex: 2.52288, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.48513, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "œ":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɑ":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɔ":
      ULH: {apex: 2.61737, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.65309, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.03463, time: 0.5}
      LW: {apex: -2.22289, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ə":
      ULH: {apex: 2.52288, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.48513, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɜ":
      ULH: {apex: 2.54149, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.51821, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -1.46918, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.52288, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.48513, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -1.50761, time: 0.571, rule: "fear.width"}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "ʊ":
      ULH: {apex: 2.61737, time: 0.5, rule: "fear.opening"}
      LLH: {apex: 4.65309, time: 0.5, rule: "fear.opening"}
      JAW: {apex: 7.03463, time: 0.5}
      LW: {apex: -2.22289, time: 0.5, rule: "fear.width"}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
