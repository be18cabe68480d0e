# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (joy), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/ja/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang ja: rules joy.opening, joy.corners"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "ja"
emotion: joy
vowels:
  "a":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "h":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "j":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.52368, middle: 6.4, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 20.6231, middle: 16.4117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.79, middle: 1.7666, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ts":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 6.86062, middle: 5.928, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6, rule: "joy.opening"}
      LW: {apex: -1.628, middle: -1.8766, time: 0.32, rule: "joy.corners"}
      UP: {apex: 0.058281, middle: 0.222103, time: 0.72, rule: "joy.corners"}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 6.86062, middle: 5.928, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "e":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "h":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "j":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "k":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.73576, middle: 3.588, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 8.41912, middle: 6.37866, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 17.8691, middle: 15.3317, time: 0.75, rule: "joy.opening"}
      LW: {apex: 2.12523, middle: 2.0456, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.623807, middle: -0.530399, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ts":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, time: 0.583, rule: "joy.opening"}
      LW: {apex: -1.27794, middle: -1.4716, time: 0.25, rule: "joy.corners"}
      UP: {apex: 0.012127, middle: 0.250101, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.56494, middle: 2.5784, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.876153, middle: -0.848896, time: 0.55, rule: "joy.corners"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
  "i":
    "b":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "h":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "j":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "k":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.11444, middle: 3.576, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 7.31455, middle: 6.35734, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 15.1151, middle: 14.2517, time: 0.75, rule: "joy.opening"}
      LW: {apex: 2.46047, middle: 2.3246, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.897442, middle: -0.736899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ts":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: -0.92788, middle: -1.0666, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.034026, middle: 0.278099, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.88788, middle: 2.9834, time: 0.25, rule: "joy.corners"}
      UP: {apex: -1.29403, middle: -1.3319, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
  "o":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "h":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "j":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, time: 0.364, rule: "joy.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, time: 0.364, rule: "joy.opening"}
      JAW: {apex: 16.8826, middle: 13.6757, time: 0.364, rule: "joy.opening"}
      LW: {apex: -0.102569, middle: -0.01, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.55109, middle: 0.4146, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "ts":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.235, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.36433, middle: 1.2686, time: 0.235, rule: "joy.corners"}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.31208, middle: -2.5066, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.98208, middle: 1.1251, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.588, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, time: 0.294, rule: "joy.corners"}
      UP: {apex: 0.594333, middle: 0.9536, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.128797, middle: 0.236103, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "u":
    "b":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.702, middle: 10.2197, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.80514, middle: -2.9566, time: 0.705, rule: "joy.corners"}
      UP: {apex: 1.59235, middle: 1.6431, time: 0.614, rule: "joy.corners"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "h":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "j":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.702, middle: 10.2197, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.80514, middle: -2.9566, time: 0.705, rule: "joy.corners"}
      UP: {apex: 1.59235, middle: 1.6431, time: 0.614, rule: "joy.corners"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.702, middle: 10.2197, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.80514, middle: -2.9566, time: 0.705, rule: "joy.corners"}
      UP: {apex: 1.59235, middle: 1.6431, time: 0.614, rule: "joy.corners"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 3.6949, middle: 3.396, time: 0.364, rule: "joy.opening"}
      LLH: {apex: 6.5687, middle: 6.03734, time: 0.364, rule: "joy.opening"}
      JAW: {apex: 13.142, middle: 10.9397, time: 0.364, rule: "joy.opening"}
      LW: {apex: -1.99514, middle: -1.7866, time: 0.705, rule: "joy.corners"}
      UP: {apex: 1.45235, middle: 1.1531, time: 0.614, rule: "joy.corners"}
      LP: {apex: 1.03468, middle: 0.8685, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "t":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "ts":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 11.4935, middle: 8.27568, time: 0.235, rule: "joy.opening"}
      LW: {apex: -2.13632, middle: -2.5066, time: 0.294, rule: "joy.corners"}
      UP: {apex: 2.61045, middle: 2.6931, time: 0.235, rule: "joy.corners"}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 11.6267, middle: 9.13968, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.99615, middle: -3.1366, time: 0.45, rule: "joy.corners"}
      UP: {apex: 1.90588, middle: 2.0281, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 11.4935, middle: 8.27568, time: 0.588, rule: "joy.opening"}
      LW: {apex: -2.13632, middle: -2.5066, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.07045, middle: 2.0631, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 11.6267, middle: 9.13968, time: 0.45, rule: "joy.opening"}
      LW: {apex: -2.81615, middle: -2.9566, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.715876, middle: 0.8381, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ɯ":
    "b":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "h":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "j":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "k":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.11444, middle: 3.576, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 7.31455, middle: 6.35734, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 15.1151, middle: 14.2517, time: 0.75, rule: "joy.opening"}
      LW: {apex: 2.46047, middle: 2.3246, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.897442, middle: -0.736899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ts":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "tɕ":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: -0.92788, middle: -1.0666, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.034026, middle: 0.278099, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ç":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɕ":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "ɡ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "ɸ":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.88788, middle: 2.9834, time: 0.25, rule: "joy.corners"}
      UP: {apex: -1.29403, middle: -1.3319, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ɽ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 2.94768, time: 0.533, rule: "joy.opening"}
      LW: {apex: 2.4056, time: 0.6, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.467, rule: "joy.corners"}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.6242, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.70049, time: 0.786, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.357, rule: "joy.corners"}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.30072, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.99538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.357, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.71424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.36877, time: 0.625, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.375, rule: "joy.corners"}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 2.0, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: -0.361993, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.4808, time: 0.5, rule: "joy.opening"}
      LW: {apex: -3.14314, time: 0.625, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.375, rule: "joy.corners"}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.5, time: 0.5, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: -1.24024, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.30072, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.99538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.357, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "d":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.09453, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.412, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.824, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.647, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "h":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "j":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "k":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 3.15387, time: 0.533, rule: "joy.opening"}
      LW: {apex: 0.990218, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.34967, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.5428, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.54548, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.5, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.82474, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.076262, time: 0.688, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: -0.403656, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.49561, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.83769, time: 0.688, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: -1.13723, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.54548, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.5, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "n":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 3.18092, time: 0.533, rule: "joy.opening"}
      LW: {apex: 1.02544, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.6, rule: "joy.corners"}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.65433, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.56041, time: 0.786, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.12774, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.44812, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.446918, time: 0.875, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.75, rule: "joy.corners"}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: -0.528283, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.71531, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.131599, time: 0.875, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.75, rule: "joy.corners"}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: -1.31356, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.12774, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "s":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.09453, time: 0.35, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.35, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.7, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.5, time: 0.4, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "t":
    "a":
      ULH: {apex: 2.45197, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.35905, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 9.57069, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.95421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.47415, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.31638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.48611, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.33453, time: 0.438, rule: "joy.opening"}
      LLH: {apex: 4.15028, time: 0.438, rule: "joy.opening"}
      JAW: {apex: 8.16785, time: 0.438, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.875, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.688, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.48611, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ts":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.09453, time: 0.35, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.35, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.7, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.5, time: 0.4, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "tɕ":
    "a":
      ULH: {apex: 1.93638, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.1305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.26918, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.27758, time: 0.45, rule: "joy.corners"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.04233, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 3.6308, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 6.75449, time: 0.429, rule: "joy.opening"}
      LW: {apex: -1.30761, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.98957, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.14827, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 3.81915, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 6.37847, time: 0.429, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.701559, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 1.99418, time: 0.4, rule: "joy.opening"}
      LLH: {apex: 3.54521, time: 0.4, rule: "joy.opening"}
      JAW: {apex: 6.33117, time: 0.4, rule: "joy.opening"}
      LW: {apex: -2.02289, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.08368, time: 0.4, rule: "joy.corners"}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.05198, time: 0.4, rule: "joy.opening"}
      LLH: {apex: 3.64797, time: 0.4, rule: "joy.opening"}
      JAW: {apex: 5.53183, time: 0.4, rule: "joy.opening"}
      LW: {apex: -2.7766, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.88979, time: 0.4, rule: "joy.corners"}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.14827, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 3.81915, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 6.37847, time: 0.429, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.701559, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "w":
    "a":
      ULH: {apex: 1.8903, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.36054, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.4972, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.50515, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.504983, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.46486, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.60419, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.99329, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.2462, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.444041, time: 0.5, rule: "joy.corners"}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.03942, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 1.84786, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.48938, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.98724, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.3831, time: 0.5, rule: "joy.corners"}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 1.47862, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 2.62864, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.94902, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.92057, time: 0.733, rule: "joy.corners"}
      UP: {apex: 1.28709, time: 0.667, rule: "joy.corners"}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 1.06692, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.89675, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.40084, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.33599, time: 0.733, rule: "joy.corners"}
      UP: {apex: 2.06921, time: 0.667, rule: "joy.corners"}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.03942, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 1.84786, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.48938, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.98724, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.3831, time: 0.5, rule: "joy.corners"}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ç":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.09453, time: 0.35, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.35, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.7, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.5, time: 0.4, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ɕ":
    "a":
      ULH: {apex: 1.93638, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.1305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.26918, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.27758, time: 0.45, rule: "joy.corners"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 1.92219, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.41724, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.48853, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.30761, time: 0.571, rule: "joy.corners"}
      UP: {apex: 1.06731, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 1.90801, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.39202, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.84655, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.85704, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 1.99418, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.54521, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.33117, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.02289, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.73368, time: 0.5, rule: "joy.corners"}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.05198, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.64797, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.53183, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.7766, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.18979, time: 0.5, rule: "joy.corners"}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 1.90801, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.39202, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.84655, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.85704, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ɡ":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ɸ":
    "a":
      ULH: {apex: 0.156919, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 5.79413, time: 0.571, rule: "joy.opening"}
      LW: {apex: 2.4956, time: 0.524, rule: "joy.corners"}
      UP: {apex: -0.253377, time: 0.667, rule: "joy.corners"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.5, time: 0.524, rule: "joy.corners"}
    "e":
      ULH: {apex: 0.0221861, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.96648, time: 0.357, rule: "joy.opening"}
      LW: {apex: 2.79049, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.600139, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.13884, time: 0.357, rule: "joy.opening"}
      LW: {apex: 3.08538, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.946901, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 0.567618, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.48332, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.32377, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.309861, time: 0.667, rule: "joy.corners"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 0.97832, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.17252, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.14314, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.8731, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: -0.140683, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.13884, time: 0.357, rule: "joy.opening"}
      LW: {apex: 3.08538, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.946901, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "ɽ":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "e":
      ULH: {apex: 2.92186, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.75, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.875, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.875, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.5, time: 0.625, rule: "joy.corners"}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ɯ":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
