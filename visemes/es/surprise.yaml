# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (surprise), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/es/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang es: rules surprise.opening, surprise.width"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "es"
emotion: surprise
vowels:
  "a":
    "b":
      ULH: {apex: 7.31563, middle: 6.12, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 9.7474, middle: 8.172, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 8.82401, middle: 6.94116, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 10.908, middle: 9.972, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 19.392, middle: 17.728, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 32.9222, middle: 23.9942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.00257, middle: 1.1184, time: 0.435, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 7.31563, middle: 6.12, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 7.31563, middle: 6.12, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.0056, middle: 10.88, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 23.6575, middle: 20.9222, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.82906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 8.03563, middle: 5.4, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 14.2855, middle: 9.6, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 27.4975, middle: 21.8822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.69, middle: 0.666599, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 9.7474, middle: 8.172, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 9.7474, middle: 8.172, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tʃ":
      ULH: {apex: 10.2909, middle: 8.892, time: 0.514, rule: "surprise.opening"}
      LLH: {apex: 18.295, middle: 15.808, time: 0.514, rule: "surprise.opening"}
      JAW: {apex: 30.4732, middle: 27.4502, time: 0.514, rule: "surprise.opening"}
      LW: {apex: -1.6037, middle: -1.8516, time: 0.143, rule: "surprise.width"}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 8.82401, middle: 6.94116, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, time: 0.6, rule: "surprise.opening"}
      LW: {apex: -2.728, middle: -2.9766, time: 0.32, rule: "surprise.width"}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 8.82401, middle: 6.94116, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 10.3136, middle: 9.0, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 18.3354, middle: 16.0, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 31.8706, middle: 28.6022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.73906, middle: 0.9366, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 10.908, middle: 9.972, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 19.392, middle: 17.728, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 32.9222, middle: 23.9942, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.00257, middle: 1.1184, time: 0.435, rule: "surprise.width"}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 9.7474, middle: 8.172, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 17.3287, middle: 14.528, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 30.4589, middle: 25.9142, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 0.91257, middle: 1.0284, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "β":
      ULH: {apex: 8.82401, middle: 6.94116, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 8.82401, middle: 6.94116, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 15.6871, middle: 12.3398, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 26.7485, middle: 22.6397, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.142, middle: 1.0734, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "e":
    "b":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 8.6007, middle: 7.758, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.37794, middle: -2.5716, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 9.37892, middle: 8.226, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 16.6736, middle: 14.624, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 28.5528, middle: 22.1702, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 1.54649, middle: 1.6584, time: 0.36, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.81852, middle: 0.7809, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "i":
    "b":
      ULH: {apex: 5.45166, middle: 5.004, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.69184, middle: 8.896, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 18.2334, middle: 17.0822, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.54953, middle: 1.6854, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.62447, middle: 1.4334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 6.91046, middle: 6.624, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 12.2852, middle: 11.776, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 23.0988, middle: 21.0182, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.58887, middle: -2.0766, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.02788, middle: -2.1666, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.78788, middle: 1.8834, time: 0.25, rule: "surprise.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 6.12671, middle: 5.976, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 10.8919, middle: 10.624, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 20.1846, middle: 19.4822, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 2.00041, middle: 2.1084, time: 0.32, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 7.84985, middle: 6.48, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 13.9553, middle: 11.52, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 24.1832, middle: 20.3462, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 2.09041, middle: 2.1984, time: 0.36, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.4}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 6.32489, middle: 6.048, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 11.2442, middle: 10.752, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 20.4415, middle: 18.3302, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.72447, middle: 0.5334, time: 0.457, rule: "surprise.width"}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.78788, middle: 1.8834, time: 0.25, rule: "surprise.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 5.98211, middle: 3.312, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 10.6349, middle: 5.888, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 18.81, middle: 14.5862, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.78788, middle: 1.8834, time: 0.25, rule: "surprise.width"}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "o":
    "b":
      ULH: {apex: 5.52899, middle: 5.247, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.99932, middle: 6.066, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 6.97237, middle: 5.59458, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 8.12998, middle: 7.434, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 14.4533, middle: 13.216, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 24.7666, middle: 18.7142, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -1.43152, middle: -1.4241, time: 0.486, rule: "surprise.width"}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 5.52899, middle: 5.247, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 5.52899, middle: 5.247, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.82932, middle: 9.328, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 19.6301, middle: 17.2742, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.53804, middle: -1.56, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.78899, middle: 5.247, time: 0.364, rule: "surprise.opening"}
      LLH: {apex: 12.0694, middle: 9.328, time: 0.364, rule: "surprise.opening"}
      JAW: {apex: 22.5101, middle: 18.2342, time: 0.364, rule: "surprise.opening"}
      LW: {apex: -1.20257, middle: -1.11, time: 0.705, rule: "surprise.width"}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.99932, middle: 6.066, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 6.99932, middle: 6.066, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 7.59546, middle: 6.1182, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 13.503, middle: 10.8768, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 22.8989, middle: 19.2422, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -2.42001, middle: -2.7291, time: 0.294, rule: "surprise.width"}
      UP: {apex: 1.56433, middle: 1.4686, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.97237, middle: 5.59458, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -3.41208, middle: -3.6066, time: 0.45, rule: "surprise.width"}
      UP: {apex: 1.18208, middle: 1.3251, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 6.97237, middle: 5.59458, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 7.70414, middle: 5.967, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 13.6962, middle: 10.608, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 24.1636, middle: 20.0582, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.49991, middle: -1.4385, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 8.12998, middle: 7.434, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 14.4533, middle: 13.216, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 24.7666, middle: 18.7142, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -1.43152, middle: -1.4241, time: 0.486, rule: "surprise.width"}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 6.99932, middle: 6.066, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 12.4433, middle: 10.784, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 20.9448, middle: 18.3062, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -1.50315, middle: -1.3791, time: 0.727, rule: "surprise.width"}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 6.97237, middle: 5.59458, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 6.97237, middle: 5.59458, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 12.3953, middle: 9.94592, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 21.1254, middle: 17.413, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -1.38708, middle: -1.4916, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "u":
    "b":
      ULH: {apex: 3.74234, middle: 4.374, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.65305, middle: 7.776, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 15.6026, middle: 13.6262, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.90514, middle: -4.0566, time: 0.705, rule: "surprise.width"}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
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
    "j":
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
    "s":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 4.89997, middle: 3.3444, time: 0.294, rule: "surprise.opening"}
      LLH: {apex: 8.71105, middle: 5.9456, time: 0.294, rule: "surprise.opening"}
      JAW: {apex: 15.3247, middle: 11.0342, time: 0.235, rule: "surprise.opening"}
      LW: {apex: -3.23632, middle: -3.6066, time: 0.294, rule: "surprise.width"}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.2, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.2, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.2, rule: "surprise.opening"}
      LW: {apex: -4.09615, middle: -4.2366, time: 0.45, rule: "surprise.width"}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -3.91615, middle: -4.0566, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 5.09466, middle: 2.934, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 9.05717, middle: 5.216, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.4566, middle: 11.5142, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.73887, middle: -3.8136, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 5.35194, middle: 4.896, time: 0.371, rule: "surprise.opening"}
      LLH: {apex: 9.51456, middle: 8.704, time: 0.371, rule: "surprise.opening"}
      JAW: {apex: 16.6108, middle: 13.4342, time: 0.286, rule: "surprise.opening"}
      LW: {apex: -3.86561, middle: -3.9666, time: 0.486, rule: "surprise.width"}
      UP: {apex: 1.5281, middle: 1.5631, time: 0.714}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 4.25124, middle: 3.96, time: 0.455, rule: "surprise.opening"}
      LLH: {apex: 7.55777, middle: 7.04, time: 0.455, rule: "surprise.opening"}
      JAW: {apex: 11.4308, middle: 10.6982, time: 0.455, rule: "surprise.opening"}
      LW: {apex: -3.91887, middle: -3.7866, time: 0.727, rule: "surprise.width"}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -3.91615, middle: -4.0566, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 5.12074, middle: 4.248, time: 0.45, rule: "surprise.opening"}
      LLH: {apex: 9.10354, middle: 7.552, time: 0.45, rule: "surprise.opening"}
      JAW: {apex: 15.5023, middle: 12.1862, time: 0.45, rule: "surprise.opening"}
      LW: {apex: -3.91615, middle: -4.0566, time: 0.45, rule: "surprise.width"}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɛ":
    "b":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 8.6007, middle: 7.758, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.37794, middle: -2.5716, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 9.37892, middle: 8.226, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 16.6736, middle: 14.624, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 28.5528, middle: 22.1702, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 1.54649, middle: 1.6584, time: 0.36, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.81852, middle: 0.7809, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɪ":
    "b":
      ULH: {apex: 6.38364, middle: 5.562, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 11.3487, middle: 9.888, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 20.9455, middle: 19.0022, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.18929, middle: 1.311, time: 0.65, rule: "surprise.width"}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 1.26852, middle: 1.2309, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 8.6007, middle: 7.758, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 15.2902, middle: 13.792, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 26.7859, middle: 24.2342, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -1.59629, middle: -1.9641, time: 0.457, rule: "surprise.width"}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: -2.37794, middle: -2.5716, time: 0.25, rule: "surprise.width"}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 8.22017, middle: 7.488, time: 0.44, rule: "surprise.opening"}
      LLH: {apex: 14.6136, middle: 13.312, time: 0.44, rule: "surprise.opening"}
      JAW: {apex: 26.0275, middle: 24.0422, time: 0.44, rule: "surprise.opening"}
      LW: {apex: 1.36973, middle: 1.5225, time: 0.32, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 9.37892, middle: 8.226, time: 0.42, rule: "surprise.opening"}
      LLH: {apex: 16.6736, middle: 14.624, time: 0.42, rule: "surprise.opening"}
      JAW: {apex: 28.5528, middle: 22.1702, time: 0.42, rule: "surprise.opening"}
      LW: {apex: 1.54649, middle: 1.6584, time: 0.36, rule: "surprise.width"}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 8.03614, middle: 7.11, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 14.2865, middle: 12.64, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 25.4502, middle: 22.1222, time: 0.429, rule: "surprise.opening"}
      LW: {apex: 0.81852, middle: 0.7809, time: 0.457, rule: "surprise.width"}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 7.40306, middle: 5.12658, time: 0.583, rule: "surprise.opening"}
      LLH: {apex: 13.161, middle: 9.11392, time: 0.583, rule: "surprise.opening"}
      JAW: {apex: 22.7792, middle: 18.613, time: 0.583, rule: "surprise.opening"}
      LW: {apex: 1.46494, middle: 1.4784, time: 0.25, rule: "surprise.width"}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 3.93024, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.3056, time: 0.6, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.49894, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.60049, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.06763, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.89538, time: 0.786, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.95232, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.46877, time: 0.625, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "u":
      ULH: {apex: -0.361993, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 5.9744, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.625, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.35, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 3.93024, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.3056, time: 0.6, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.29512, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.49894, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.60049, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "a":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.14179, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.824, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "u":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "f":
    "a":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "j":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "k":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "l":
    "a":
      ULH: {apex: 6.984, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.416, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.1988, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 6.25842, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 11.1261, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 20.0582, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.7256, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 5.53284, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 9.83616, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 18.4262, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 2.2524, time: 0.4, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 5.75299, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 10.2276, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 18.1862, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -1.41592, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 4.522, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 8.0391, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 14.6822, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -4.03063, time: 0.556, rule: "surprise.width"}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 6.984, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.416, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.1988, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 6.25842, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 11.1261, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 20.0582, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.7256, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.20516, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.109782, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.46623, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.442798, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.7273, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.99538, time: 0.5, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 6.43298, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.02374, time: 0.688, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.403656, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.66081, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.93769, time: 0.688, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.23053, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.20516, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.109782, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.18388, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 4.46623, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.442798, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.24122, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.074564, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.5391, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.460406, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 2.83699, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.99538, time: 0.786, rule: "surprise.width"}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 5.93082, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -0.653082, time: 0.875, rule: "surprise.width"}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.528283, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.62042, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -1.2316, time: 0.875, rule: "surprise.width"}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.49337, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 4.24122, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -0.074564, time: 0.667, rule: "surprise.width"}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.40347, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 3.5391, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 0.460406, time: 0.786, rule: "surprise.width"}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "s":
    "a":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.14179, time: 0.35, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.35, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.35, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.7, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "a":
      ULH: {apex: 3.67795, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.53857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 12.7609, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.93131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.21123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.0885, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.64815, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.50179, time: 0.438, rule: "surprise.opening"}
      LLH: {apex: 6.22542, time: 0.438, rule: "surprise.opening"}
      JAW: {apex: 10.8905, time: 0.438, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.875, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 3.67795, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 6.53857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 12.7609, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.93131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.21123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.0885, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "tʃ":
    "a":
      ULH: {apex: 2.90456, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.16367, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.50734, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.36918, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.06349, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 5.4462, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 9.00599, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -2.40761, time: 0.571, rule: "surprise.width"}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.22241, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 5.72873, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 8.50463, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -2.44604, time: 0.571, rule: "surprise.width"}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.99128, time: 0.4, rule: "surprise.opening"}
      LLH: {apex: 5.31781, time: 0.4, rule: "surprise.opening"}
      JAW: {apex: 8.44156, time: 0.4, rule: "surprise.opening"}
      LW: {apex: -3.12289, time: 0.5, rule: "surprise.width"}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.07798, time: 0.4, rule: "surprise.opening"}
      LLH: {apex: 5.47195, time: 0.4, rule: "surprise.opening"}
      JAW: {apex: 7.37578, time: 0.4, rule: "surprise.opening"}
      LW: {apex: -3.8766, time: 0.5, rule: "surprise.width"}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.90456, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.16367, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.50734, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -2.36918, time: 0.5, rule: "surprise.width"}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.06349, time: 0.429, rule: "surprise.opening"}
      LLH: {apex: 5.4462, time: 0.429, rule: "surprise.opening"}
      JAW: {apex: 9.00599, time: 0.429, rule: "surprise.opening"}
      LW: {apex: -2.40761, time: 0.571, rule: "surprise.width"}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
  "w":
    "a":
      ULH: {apex: 2.83546, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.0408, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.66293, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.60515, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.19728, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.90629, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.99105, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.3462, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.55912, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 2.77178, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.31917, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.08724, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.21792, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 3.94296, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.93202, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.02057, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.60038, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.84513, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.20112, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.43599, time: 0.733, rule: "surprise.width"}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 2.83546, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.0408, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.66293, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.60515, time: 0.5, rule: "surprise.width"}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.19728, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.90629, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.99105, time: 0.5, rule: "surprise.opening"}
      LW: {apex: -3.3462, time: 0.643, rule: "surprise.width"}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "x":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ð":
    "a":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "ɣ":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɲ":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.7, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɾ":
    "a":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.38278, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.875, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "i":
      ULH: {apex: 4.1824, time: 0.6, rule: "surprise.opening"}
      LLH: {apex: 7.43538, time: 0.6, rule: "surprise.opening"}
      JAW: {apex: 15.0289, time: 0.6, rule: "surprise.opening"}
      LW: {apex: 2.1624, time: 0.7, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.82036, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 6.79176, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 12.8173, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.46092, time: 0.267, rule: "surprise.width"}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 3.05756, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 5.43566, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 9.36437, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -3.94063, time: 0.267, rule: "surprise.width"}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 4.58316, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 8.14784, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 16.2703, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.0188, time: 0.5, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.38278, time: 0.75, rule: "surprise.opening"}
      LLH: {apex: 7.79161, time: 0.75, rule: "surprise.opening"}
      JAW: {apex: 15.6496, time: 0.75, rule: "surprise.opening"}
      LW: {apex: 1.5906, time: 0.875, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
  "ʎ":
    "a":
      ULH: {apex: 6.984, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.416, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.1988, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 6.25842, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 11.1261, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 20.0582, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.7256, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 5.53284, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 9.83616, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 18.4262, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 2.2524, time: 0.4, rule: "surprise.width"}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 5.75299, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 10.2276, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 18.1862, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -1.41592, time: 0.556, rule: "surprise.width"}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 4.522, time: 0.556, rule: "surprise.opening"}
      LLH: {apex: 8.0391, time: 0.556, rule: "surprise.opening"}
      JAW: {apex: 14.6822, time: 0.556, rule: "surprise.opening"}
      LW: {apex: -4.03063, time: 0.556, rule: "surprise.width"}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 6.984, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 12.416, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 21.6902, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.1988, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 6.25842, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 11.1261, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 20.0582, time: 0.533, rule: "surprise.opening"}
      LW: {apex: 1.7256, time: 0.4, rule: "surprise.width"}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "ʝ":
    "a":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.18468, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 3.8839, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 9.41615, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.73246, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.14179, time: 0.35, rule: "surprise.opening"}
      LLH: {apex: 5.58542, time: 0.35, rule: "surprise.opening"}
      JAW: {apex: 10.4105, time: 0.35, rule: "surprise.opening"}
      LW: {apex: -1.47443, time: 0.7, rule: "surprise.width"}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 3.32564, time: 0.412, rule: "surprise.opening"}
      LLH: {apex: 5.91227, time: 0.412, rule: "surprise.opening"}
      JAW: {apex: 7.10006, time: 0.412, rule: "surprise.opening"}
      LW: {apex: -4.00758, time: 0.824, rule: "surprise.width"}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.95794, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 5.25857, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 11.8009, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.05873, time: 0.417, rule: "surprise.width"}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.57131, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 4.57123, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 10.6085, time: 0.5, rule: "surprise.opening"}
      LW: {apex: 1.39559, time: 0.3, rule: "surprise.width"}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "β":
    "a":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "θ":
    "a":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 8.18512, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.98538, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.851428, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 1.51364, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 7.3111, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -1.42377, time: 0.733, rule: "surprise.width"}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.46748, time: 0.533, rule: "surprise.opening"}
      LLH: {apex: 2.60885, time: 0.533, rule: "surprise.opening"}
      JAW: {apex: 6.89669, time: 0.533, rule: "surprise.opening"}
      LW: {apex: -4.24314, time: 0.733, rule: "surprise.width"}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.235379, time: 0.571, rule: "surprise.opening"}
      LLH: {apex: 0.418451, time: 0.571, rule: "surprise.opening"}
      JAW: {apex: 7.7255, time: 0.571, rule: "surprise.opening"}
      LW: {apex: 1.3956, time: 0.524, rule: "surprise.width"}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0332791, time: 0.5, rule: "surprise.opening"}
      LLH: {apex: 0.0591638, time: 0.5, rule: "surprise.opening"}
      JAW: {apex: 7.9553, time: 0.357, rule: "surprise.opening"}
      LW: {apex: 1.69049, time: 0.429, rule: "surprise.width"}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
