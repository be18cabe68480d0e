# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (disgust), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/ja/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang ja: rules disgust.lips, disgust.lower_lip"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "ja"
emotion: disgust
vowels:
  "a":
    "b":
      ULH: {apex: 6.706, middle: 5.61, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.5028, middle: 5.44, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 15.7717, middle: 13.9482, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: 0.175332, middle: 0.226502, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 8.93511, middle: 7.491, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 8.66436, middle: 7.26402, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 20.3059, middle: 17.2762, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: 0.145613, middle: 0.193499, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 6.706, middle: 5.61, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.5028, middle: 5.44, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 15.7717, middle: 13.9482, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: 0.175332, middle: 0.226502, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 6.706, middle: 5.61, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.5028, middle: 5.44, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 15.7717, middle: 13.9482, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: 0.175332, middle: 0.226502, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 7.366, middle: 4.95, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 7.14276, middle: 4.8, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 18.3317, middle: 14.5882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 0.99, middle: 0.966599, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: 0.175332, middle: 0.226502, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 8.93511, middle: 7.491, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 8.66436, middle: 7.26402, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 20.3059, middle: 17.2762, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: 0.145613, middle: 0.193499, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 8.93511, middle: 7.491, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 8.66436, middle: 7.26402, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 20.3059, middle: 17.2762, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: 0.145613, middle: 0.193499, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 8.93511, middle: 7.491, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 8.66436, middle: 7.26402, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 20.3059, middle: 17.2762, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: 0.145613, middle: 0.193499, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 9.43336, middle: 8.151, time: 0.514, rule: "disgust.lips"}
      LLH: {apex: 9.14748, middle: 7.90398, time: 0.514, rule: "disgust.lips"}
      JAW: {apex: 20.3154, middle: 18.3002, time: 0.514, rule: "disgust.lips"}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.518548, middle: 0.643498, time: 0.514, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 8.08867, middle: 6.36273, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 7.84356, middle: 6.16992, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 17.8323, middle: 15.0931, time: 0.6, rule: "disgust.lips"}
      LW: {apex: -2.428, middle: -2.6766, time: 0.32}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.436318, middle: 0.7035, time: 0.26, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 8.93511, middle: 7.491, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 8.66436, middle: 7.26402, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 20.3059, middle: 17.2762, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: 0.145613, middle: 0.193499, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 9.43336, middle: 8.151, time: 0.514, rule: "disgust.lips"}
      LLH: {apex: 9.14748, middle: 7.90398, time: 0.514, rule: "disgust.lips"}
      JAW: {apex: 20.3154, middle: 18.3002, time: 0.514, rule: "disgust.lips"}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.518548, middle: 0.643498, time: 0.514, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 8.08867, middle: 6.36273, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 7.84356, middle: 6.16992, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 17.8323, middle: 15.0931, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -0.81368, middle: -0.9965, time: 0.26, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 9.45416, middle: 8.25, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 9.1677, middle: 7.99998, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 21.247, middle: 19.0682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: 0.195613, middle: 0.143499, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
  "e":
    "b":
      ULH: {apex: 5.85167, middle: 5.0985, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 5.67435, middle: 4.944, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.9637, middle: 12.6682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: 0.113897, middle: 0.132501, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 7.36646, middle: 6.5175, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.14324, middle: 6.31998, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 16.9668, middle: 14.7482, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.12346, middle: -0.061502, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 5.85167, middle: 5.0985, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 5.67435, middle: 4.944, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.9637, middle: 12.6682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: 0.113897, middle: 0.132501, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 5.85167, middle: 5.0985, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 5.67435, middle: 4.944, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.9637, middle: 12.6682, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: 0.113897, middle: 0.132501, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 6.51167, middle: 4.9335, time: 0.75, rule: "disgust.lips"}
      LLH: {apex: 6.31434, middle: 4.784, time: 0.75, rule: "disgust.lips"}
      JAW: {apex: 15.8837, middle: 13.6282, time: 0.75, rule: "disgust.lips"}
      LW: {apex: 1.32523, middle: 1.2456, time: 0.65}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: 0.081397, middle: 0.072501, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 7.36646, middle: 6.5175, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.14324, middle: 6.31998, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 16.9668, middle: 14.7482, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.12346, middle: -0.061502, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 7.36646, middle: 6.5175, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.14324, middle: 6.31998, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 16.9668, middle: 14.7482, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.12346, middle: -0.061502, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 7.36646, middle: 6.5175, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.14324, middle: 6.31998, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 16.9668, middle: 14.7482, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.12346, middle: -0.061502, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 7.88398, middle: 7.1115, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.64508, middle: 6.89598, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 17.8573, middle: 16.1562, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.460811, middle: 0.663499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 6.78614, middle: 4.69937, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 6.5805, middle: 4.55696, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 15.1862, middle: 12.4086, time: 0.583, rule: "disgust.lips"}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.569533, middle: 0.848498, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 7.36646, middle: 6.5175, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.14324, middle: 6.31998, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 16.9668, middle: 14.7482, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.12346, middle: -0.061502, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 7.88398, middle: 7.1115, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 7.64508, middle: 6.89598, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 17.8573, middle: 16.1562, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.460811, middle: 0.663499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 6.78614, middle: 4.69937, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 6.5805, middle: 4.55696, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 15.1862, middle: 12.4086, time: 0.583, rule: "disgust.lips"}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -0.75547, middle: -0.9765, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 7.53515, middle: 6.864, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 7.3068, middle: 6.65598, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 17.3517, middle: 16.0282, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.09846, middle: -0.086502, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
  "i":
    "b":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 5.65735, middle: 4.917, time: 0.75, rule: "disgust.lips"}
      LLH: {apex: 5.48591, middle: 4.768, time: 0.75, rule: "disgust.lips"}
      JAW: {apex: 13.4356, middle: 12.6682, time: 0.75, rule: "disgust.lips"}
      LW: {apex: 1.66047, middle: 1.5246, time: 0.65}
      UP: {apex: -0.697442, middle: -0.536899, time: 0.5}
      LP: {apex: -0.012538, middle: -0.0815, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 6.33459, middle: 6.072, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 6.14262, middle: 5.888, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 15.3992, middle: 14.0122, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.403073, middle: 0.683499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 5.4836, middle: 3.036, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 5.31743, middle: 2.944, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 12.54, middle: 9.72416, time: 0.583, rule: "disgust.lips"}
      LW: {apex: -1.72788, middle: -1.8666, time: 0.25}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.702748, middle: 0.993497, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 6.33459, middle: 6.072, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 6.14262, middle: 5.888, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 15.3992, middle: 14.0122, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.403073, middle: 0.683499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 5.4836, middle: 3.036, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 5.31743, middle: 2.944, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 12.54, middle: 9.72416, time: 0.583, rule: "disgust.lips"}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.697252, middle: -0.9565, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
  "o":
    "b":
      ULH: {apex: 5.06824, middle: 4.80975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.91466, middle: 4.664, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.0867, middle: 11.5162, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.855004, middle: 0.911174, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 6.41605, middle: 5.5605, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 6.22164, middle: 5.392, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 13.9632, middle: 12.2042, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.816331, middle: 0.855997, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 5.06824, middle: 4.80975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.91466, middle: 4.664, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.0867, middle: 11.5162, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.855004, middle: 0.911174, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 5.06824, middle: 4.80975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.91466, middle: 4.664, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 13.0867, middle: 11.5162, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.855004, middle: 0.911174, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 6.22324, middle: 4.80975, time: 0.364, rule: "disgust.lips"}
      LLH: {apex: 6.03468, middle: 4.664, time: 0.364, rule: "disgust.lips"}
      JAW: {apex: 15.0067, middle: 12.1562, time: 0.364, rule: "disgust.lips"}
      LW: {apex: -0.902569, middle: -0.81, time: 0.705}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.755003, middle: 0.697501, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 6.41605, middle: 5.5605, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 6.22164, middle: 5.392, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 13.9632, middle: 12.2042, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.816331, middle: 0.855997, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 6.41605, middle: 5.5605, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 6.22164, middle: 5.392, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 13.9632, middle: 12.2042, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.816331, middle: 0.855997, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 6.41605, middle: 5.5605, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 6.22164, middle: 5.392, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 13.9632, middle: 12.2042, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.816331, middle: 0.855997, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 6.96251, middle: 5.60835, time: 0.294, rule: "disgust.lips"}
      LLH: {apex: 6.7515, middle: 5.4384, time: 0.294, rule: "disgust.lips"}
      JAW: {apex: 15.2659, middle: 12.8282, time: 0.235, rule: "disgust.lips"}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294}
      UP: {apex: 1.56433, middle: 1.4686, time: 0.235}
      LP: {apex: 1.34387, middle: 1.4285, time: 0.441, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 6.39134, middle: 5.12836, time: 0.2, rule: "disgust.lips"}
      LLH: {apex: 6.19764, middle: 4.97296, time: 0.2, rule: "disgust.lips"}
      JAW: {apex: 14.0836, middle: 11.6086, time: 0.2, rule: "disgust.lips"}
      LW: {apex: -3.11208, middle: -3.3066, time: 0.45}
      UP: {apex: 1.18208, middle: 1.3251, time: 0.8}
      LP: {apex: 1.1003, middle: 1.2735, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 6.41605, middle: 5.5605, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 6.22164, middle: 5.392, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 13.9632, middle: 12.2042, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.816331, middle: 0.855997, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 6.96251, middle: 5.60835, time: 0.588, rule: "disgust.lips"}
      LLH: {apex: 6.7515, middle: 5.4384, time: 0.588, rule: "disgust.lips"}
      JAW: {apex: 15.2659, middle: 12.8282, time: 0.588, rule: "disgust.lips"}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235}
      LP: {apex: 0.893874, middle: 1.1035, time: 0.441, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 6.39134, middle: 5.12836, time: 0.45, rule: "disgust.lips"}
      LLH: {apex: 6.19764, middle: 4.97296, time: 0.45, rule: "disgust.lips"}
      JAW: {apex: 14.0836, middle: 11.6086, time: 0.45, rule: "disgust.lips"}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: 0.225296, middle: 0.098498, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 7.06213, middle: 5.46975, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 6.8481, middle: 5.304, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 16.109, middle: 13.3722, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.882055, middle: 0.8435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
  "u":
    "b":
      ULH: {apex: 3.43048, middle: 4.0095, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 3.32653, middle: 3.888, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.4018, middle: 9.08416, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.53468, middle: 1.59585, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 3.89697, middle: 3.63, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 3.77888, middle: 3.52, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 7.62052, middle: 7.13216, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.48705, middle: 1.5185, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 3.43048, middle: 4.0095, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 3.32653, middle: 3.888, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.4018, middle: 9.08416, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.53468, middle: 1.59585, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 3.43048, middle: 4.0095, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 3.32653, middle: 3.888, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.4018, middle: 9.08416, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.53468, middle: 1.59585, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 5.08048, middle: 4.6695, time: 0.364, rule: "disgust.lips"}
      LLH: {apex: 4.92653, middle: 4.528, time: 0.364, rule: "disgust.lips"}
      JAW: {apex: 11.6818, middle: 9.72416, time: 0.364, rule: "disgust.lips"}
      LW: {apex: -2.79514, middle: -2.5866, time: 0.705}
      UP: {apex: 1.65235, middle: 1.3531, time: 0.614}
      LP: {apex: 1.33468, middle: 1.1685, time: 0.886, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 3.89697, middle: 3.63, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 3.77888, middle: 3.52, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 7.62052, middle: 7.13216, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.48705, middle: 1.5185, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 3.89697, middle: 3.63, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 3.77888, middle: 3.52, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 7.62052, middle: 7.13216, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.48705, middle: 1.5185, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 3.89697, middle: 3.63, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 3.77888, middle: 3.52, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 7.62052, middle: 7.13216, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.48705, middle: 1.5185, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 4.49164, middle: 3.0657, time: 0.294, rule: "disgust.lips"}
      LLH: {apex: 4.35553, middle: 2.9728, time: 0.294, rule: "disgust.lips"}
      JAW: {apex: 10.2165, middle: 7.35616, time: 0.235, rule: "disgust.lips"}
      LW: {apex: -2.93632, middle: -3.3066, time: 0.294}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 2.1692, middle: 2.2135, time: 0.441, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 4.69401, middle: 3.894, time: 0.2, rule: "disgust.lips"}
      LLH: {apex: 4.55177, middle: 3.776, time: 0.2, rule: "disgust.lips"}
      JAW: {apex: 10.3349, middle: 8.12416, time: 0.2, rule: "disgust.lips"}
      LW: {apex: -3.79615, middle: -3.9366, time: 0.45}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.76428, middle: 1.8435, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 3.89697, middle: 3.63, time: 0.455, rule: "disgust.lips"}
      LLH: {apex: 3.77888, middle: 3.52, time: 0.455, rule: "disgust.lips"}
      JAW: {apex: 7.62052, middle: 7.13216, time: 0.455, rule: "disgust.lips"}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.48705, middle: 1.5185, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.515, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 4.49164, middle: 3.0657, time: 0.588, rule: "disgust.lips"}
      LLH: {apex: 4.35553, middle: 2.9728, time: 0.588, rule: "disgust.lips"}
      JAW: {apex: 10.2165, middle: 7.35616, time: 0.588, rule: "disgust.lips"}
      LW: {apex: -2.93632, middle: -3.3066, time: 0.294}
      UP: {apex: 1.27045, middle: 2.2631, time: 0.235}
      LP: {apex: 1.2692, middle: 1.5635, time: 0.441, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 4.69401, middle: 3.894, time: 0.45, rule: "disgust.lips"}
      LLH: {apex: 4.55177, middle: 3.776, time: 0.45, rule: "disgust.lips"}
      JAW: {apex: 10.3349, middle: 8.12416, time: 0.45, rule: "disgust.lips"}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 1.26428, middle: 1.1935, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 4.67011, middle: 2.6895, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.52858, middle: 2.608, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.971, middle: 7.67616, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.5685, middle: 1.5435, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
  "ɯ":
    "b":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "d":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "h":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "j":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "k":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "m":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "n":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "p":
      ULH: {apex: 4.99736, middle: 4.587, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.84592, middle: 4.448, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 12.1556, middle: 11.3882, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: 0.052462, middle: 0.0385, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "pause":
      ULH: {apex: 5.65735, middle: 4.917, time: 0.75, rule: "disgust.lips"}
      LLH: {apex: 5.48591, middle: 4.768, time: 0.75, rule: "disgust.lips"}
      JAW: {apex: 13.4356, middle: 12.6682, time: 0.75, rule: "disgust.lips"}
      LW: {apex: 1.66047, middle: 1.5246, time: 0.65}
      UP: {apex: -0.697442, middle: -0.536899, time: 0.5}
      LP: {apex: -0.012538, middle: -0.0815, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "s":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "t":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ts":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "tɕ":
      ULH: {apex: 6.33459, middle: 6.072, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 6.14262, middle: 5.888, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 15.3992, middle: 14.0122, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.403073, middle: 0.683499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "w":
      ULH: {apex: 5.4836, middle: 3.036, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 5.31743, middle: 2.944, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 12.54, middle: 9.72416, time: 0.583, rule: "disgust.lips"}
      LW: {apex: -1.72788, middle: -1.8666, time: 0.25}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.702748, middle: 0.993497, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ç":
      ULH: {apex: 5.79781, middle: 5.544, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 5.62212, middle: 5.376, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 13.6277, middle: 12.2202, time: 0.429, rule: "disgust.lips"}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɕ":
      ULH: {apex: 6.33459, middle: 6.072, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 6.14262, middle: 5.888, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 15.3992, middle: 14.0122, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.403073, middle: 0.683499, time: 0.371, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.514, rule: "disgust.lower_lip"}
    "ɡ":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
    "ɸ":
      ULH: {apex: 5.4836, middle: 3.036, time: 0.583, rule: "disgust.lips"}
      LLH: {apex: 5.31743, middle: 2.944, time: 0.583, rule: "disgust.lips"}
      JAW: {apex: 12.54, middle: 9.72416, time: 0.583, rule: "disgust.lips"}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.697252, middle: -0.9565, time: 0.417, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.5, rule: "disgust.lower_lip"}
    "ɽ":
      ULH: {apex: 5.61615, middle: 5.478, time: 0.44, rule: "disgust.lips"}
      LLH: {apex: 5.44597, middle: 5.312, time: 0.44, rule: "disgust.lips"}
      JAW: {apex: 13.4564, middle: 12.9882, time: 0.44, rule: "disgust.lips"}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.392533, middle: -0.316503, time: 0.52, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, middle: 0.5, time: 0.52, rule: "disgust.lower_lip"}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: -2.4, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 2.62016, time: 0.533, rule: "disgust.lips"}
      LW: {apex: 1.6056, time: 0.6}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: 0.281501, time: 0.467, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.30244, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 2.33262, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.90049, time: 0.786}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: 0.024999, time: 0.357, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.20487, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 2.04509, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.19538, time: 0.786}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.231502, time: 0.357, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -1.52177, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 3.30154, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.16877, time: 0.625}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.975, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 1.2, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: -0.361993, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -0.643544, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 3.98294, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.94314, time: 0.625}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.6685, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 1.7, time: 0.5, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: -1.24024, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.20487, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 2.04509, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.19538, time: 0.786}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.231502, time: 0.357, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "d":
    "a":
      ULH: {apex: 2.71145, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.62928, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.86724, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: 0.249594, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.35704, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.28562, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.07234, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: 0.018084, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.87998, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.79271, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 6.9403, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -1.17443, time: 0.824}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.909046, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 3.04851, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.95613, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 4.73338, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.5685, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "h":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.264156, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "j":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.264156, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "k":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.264156, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: -2.18761, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 2.80344, time: 0.533, rule: "disgust.lips"}
      LW: {apex: 0.190218, time: 0.667}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: 0.268498, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.10467, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 2.97749, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 0.742798, time: 0.5}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: 0.018498, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.02174, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 3.15154, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.29538, time: 0.5}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.231502, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -1.45261, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 4.28866, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -0.723738, time: 0.688}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.718499, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: -0.403656, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -0.717611, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.77387, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -1.63769, time: 0.688}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 1.1685, time: 0.625, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: -1.13723, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.02174, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 3.15154, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.29538, time: 0.5}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.231502, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "n":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.264156, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: -2.65488, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 2.82748, time: 0.533, rule: "disgust.lips"}
      LW: {apex: 0.225436, time: 0.667}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: 0.268498, time: 0.6, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.49505, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 2.3594, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 0.760406, time: 0.786}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: 0.018498, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.33523, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 1.89133, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.29538, time: 0.786}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.231502, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -1.79702, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 3.95388, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -0.353082, time: 0.875}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.768498, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: -0.528283, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -0.939169, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.08028, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -0.931599, time: 0.875}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 1.2685, time: 0.75, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: -1.31356, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -2.33523, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 1.89133, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.29538, time: 0.786}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.231502, time: 0.286, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "s":
    "a":
      ULH: {apex: 2.71145, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.62928, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.86724, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: 0.249594, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.35704, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.28562, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.07234, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: 0.018084, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.87998, time: 0.35, rule: "disgust.lips"}
      LLH: {apex: 2.79271, time: 0.35, rule: "disgust.lips"}
      JAW: {apex: 6.9403, time: 0.35, rule: "disgust.lips"}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.909046, time: 0.55, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.4, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 3.04851, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.95613, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 4.73338, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.5685, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "t":
    "a":
      ULH: {apex: 3.37146, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 3.26929, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 8.50728, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: 0.249594, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.68704, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.60561, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.39234, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: 0.018084, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.76543, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.20998, time: 0.438, rule: "disgust.lips"}
      LLH: {apex: 3.11271, time: 0.438, rule: "disgust.lips"}
      JAW: {apex: 7.26031, time: 0.438, rule: "disgust.lips"}
      LW: {apex: -1.17443, time: 0.875}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.909046, time: 0.688, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 3.04851, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.95613, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 4.73338, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.5685, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.76543, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ts":
    "a":
      ULH: {apex: 2.71145, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.62928, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.86724, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: 0.249594, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.35704, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.28562, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.07234, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: 0.018084, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.87998, time: 0.35, rule: "disgust.lips"}
      LLH: {apex: 2.79271, time: 0.35, rule: "disgust.lips"}
      JAW: {apex: 6.9403, time: 0.35, rule: "disgust.lips"}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.909046, time: 0.55, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.4, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 3.04851, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.95613, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 4.73338, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.5685, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "tɕ":
    "a":
      ULH: {apex: 2.66252, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.58184, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.33822, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 1.25491, time: 0.45, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.8082, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 2.7231, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 6.00399, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 1.08725, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.95387, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 2.86436, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 5.66975, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.919591, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.742, time: 0.4, rule: "disgust.lips"}
      LLH: {apex: 2.65891, time: 0.4, rule: "disgust.lips"}
      JAW: {apex: 5.6277, time: 0.4, rule: "disgust.lips"}
      LW: {apex: -2.82289, time: 0.5}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.7617, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.82148, time: 0.4, rule: "disgust.lips"}
      LLH: {apex: 2.73598, time: 0.4, rule: "disgust.lips"}
      JAW: {apex: 4.91718, time: 0.4, rule: "disgust.lips"}
      LW: {apex: -3.5766, time: 0.5}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 2.2685, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.95387, time: 0.429, rule: "disgust.lips"}
      LLH: {apex: 2.86436, time: 0.429, rule: "disgust.lips"}
      JAW: {apex: 5.66975, time: 0.429, rule: "disgust.lips"}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.919591, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "w":
    "a":
      ULH: {apex: 2.59917, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.5204, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.77529, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.30515, time: 0.5}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.936318, time: 0.111, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.01418, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.95314, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.32737, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.0462, time: 0.643}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.894557, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 1.4292, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.38589, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 4.87945, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.78724, time: 0.643}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.852796, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.0331, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 1.97148, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 5.28802, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.72057, time: 0.733}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.37853, time: 0.867, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 1.46702, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 1.42256, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 4.80074, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -4.13599, time: 0.733}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.82074, time: 0.867, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 1.4292, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.38589, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 4.87945, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.78724, time: 0.643}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.852796, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ç":
    "a":
      ULH: {apex: 2.71145, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.62928, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.86724, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: 0.249594, time: 0.667, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.35704, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.28562, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 7.07234, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: 0.018084, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.87998, time: 0.35, rule: "disgust.lips"}
      LLH: {apex: 2.79271, time: 0.35, rule: "disgust.lips"}
      JAW: {apex: 6.9403, time: 0.35, rule: "disgust.lips"}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.909046, time: 0.55, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.4, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 3.04851, time: 0.412, rule: "disgust.lips"}
      LLH: {apex: 2.95613, time: 0.412, rule: "disgust.lips"}
      JAW: {apex: 4.73338, time: 0.412, rule: "disgust.lips"}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.5685, time: 0.647, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.471, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.00263, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 1.94195, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.27743, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.213427, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ɕ":
    "a":
      ULH: {apex: 2.66252, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.58184, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.33822, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 1.25491, time: 0.45, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 2.64301, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.56293, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.65647, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 1.22807, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 2.62351, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.54402, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.97471, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 1.20124, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 2.742, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.65891, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.6277, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.82289, time: 0.5}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.5117, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.82148, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.73598, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 4.91718, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -3.5766, time: 0.5}
      UP: {apex: 2.38979, time: 0.5}
      LP: {apex: 1.7685, time: 0.5, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 2.62351, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 2.54402, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 6.97471, time: 0.5, rule: "disgust.lips"}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 1.20124, time: 0.571, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ɡ":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.264156, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ɸ":
    "a":
      ULH: {apex: 0.215764, time: 0.571, rule: "disgust.lips"}
      LLH: {apex: 0.209225, time: 0.571, rule: "disgust.lips"}
      JAW: {apex: 5.15034, time: 0.571, rule: "disgust.lips"}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.0004, time: 0.19, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.524, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 0.0305059, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 0.0295819, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.30354, time: 0.357, rule: "disgust.lips"}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.05406, time: 0.143, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -0.250102, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.45674, time: 0.357, rule: "disgust.lips"}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.10773, time: 0.143, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 0.780475, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 0.756822, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 4.87406, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.19535, time: 0.4, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 1.34519, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 1.30442, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 4.59779, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.390292, time: 0.4, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: -0.140683, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: -0.250102, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 5.45674, time: 0.357, rule: "disgust.lips"}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.10773, time: 0.143, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
  "ɽ":
    "a":
      ULH: {apex: 4.20123, time: 0.5, rule: "disgust.lips"}
      LLH: {apex: 4.07392, time: 0.5, rule: "disgust.lips"}
      JAW: {apex: 10.8469, time: 0.5, rule: "disgust.lips"}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: 0.059594, time: 0.375, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "e":
      ULH: {apex: 4.01755, time: 0.75, rule: "disgust.lips"}
      LLH: {apex: 3.89581, time: 0.75, rule: "disgust.lips"}
      JAW: {apex: 10.433, time: 0.75, rule: "disgust.lips"}
      LW: {apex: 1.8906, time: 0.875}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.264156, time: 0.875, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.625, rule: "disgust.lower_lip"}
    "i":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
    "o":
      ULH: {apex: 3.50199, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 3.39588, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 8.54488, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.679409, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "u":
      ULH: {apex: 2.80277, time: 0.533, rule: "disgust.lips"}
      LLH: {apex: 2.71783, time: 0.533, rule: "disgust.lips"}
      JAW: {apex: 6.24291, time: 0.533, rule: "disgust.lips"}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 1.29923, time: 0.8, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.533, rule: "disgust.lower_lip"}
    "ɯ":
      ULH: {apex: 3.83386, time: 0.6, rule: "disgust.lips"}
      LLH: {apex: 3.71769, time: 0.6, rule: "disgust.lips"}
      JAW: {apex: 10.0193, time: 0.6, rule: "disgust.lips"}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.587905, time: 0.7, rule: "disgust.lower_lip"}
      CR: {apex: 0.7, time: 0.5, rule: "disgust.lower_lip"}
