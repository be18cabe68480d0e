# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (joy), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/en/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang en: rules joy.opening, joy.corners"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: joy
vowels:
  "aa":
    "b":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.9688, middle: 14.1225, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 6.17456, middle: 5.3352, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 10.977, middle: 9.4848, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 20.5694, middle: 18.5289, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.5598, middle: 17.4921, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 18.0553, middle: 15.2818, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 21.5126, middle: 19.3065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 21.5126, middle: 19.3065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 6.5448, middle: 5.9832, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 11.6352, middle: 10.6368, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 22.2225, middle: 16.1961, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.10257, middle: 2.2184, time: 0.435, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.457, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.9688, middle: 14.1225, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 21.5126, middle: 19.3065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.9688, middle: 14.1225, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.82138, middle: 3.24, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.57128, middle: 5.76, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.5608, middle: 14.7705, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.79, middle: 1.7666, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 21.5126, middle: 19.3065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.5598, middle: 17.4921, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 6.17456, middle: 5.3352, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 10.977, middle: 9.4848, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 20.5694, middle: 18.5289, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.5598, middle: 17.4921, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 18.0553, middle: 15.2818, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 18.0553, middle: 15.2818, time: 0.6, rule: "joy.opening"}
      LW: {apex: -1.628, middle: -1.8766, time: 0.32, rule: "joy.corners"}
      UP: {apex: 0.058281, middle: 0.222103, time: 0.72, rule: "joy.corners"}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.5598, middle: 17.4921, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.5598, middle: 17.4921, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ae":
    "b":
      ULH: {apex: 2.88414, middle: 2.244, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.12735, middle: 3.98933, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.50443, middle: 2.6566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 3.46458, middle: 3.44626, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.15927, middle: 6.12667, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.49482, middle: 0.3184, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.017966, middle: 0.243102, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.25, rule: "joy.corners"}
    "d":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.61431, middle: 2.7034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.91403, middle: 2.7934, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.378529, middle: -0.2889, time: 0.111, rule: "joy.corners"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41443, middle: 2.5666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41443, middle: 2.5666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 4.8312, middle: 4.7784, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.5888, middle: 8.49496, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.2677, middle: 16.1237, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.7934, middle: 2.8834, time: 0.35, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.88414, middle: 2.244, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.12735, middle: 3.98933, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.50443, middle: 2.6566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41443, middle: 2.5666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.41214, middle: 2.772, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.06602, middle: 4.928, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.9209, middle: 9.57168, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.50443, middle: 2.6566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 3.41214, middle: 2.772, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.06602, middle: 4.928, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.6409, middle: 5.97168, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.50443, middle: 2.2966, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.302469, middle: -0.225899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41443, middle: 2.5666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.61431, middle: 2.7034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 3.46458, middle: 3.44626, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.15927, middle: 6.12667, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.49482, middle: 0.3184, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.017966, middle: 0.243102, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.61431, middle: 2.7034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.91403, middle: 2.7934, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.378529, middle: -0.2889, time: 0.111, rule: "joy.corners"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43403, middle: -0.8066, time: 0.556, rule: "joy.corners"}
      UP: {apex: 0.18529, middle: 0.3789, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.61431, middle: 2.7034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.61431, middle: 2.7034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ah":
    "b":
      ULH: {apex: 2.35975, middle: 1.836, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.19511, middle: 3.264, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.0808, middle: 4.07851, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 2.83466, middle: 2.81966, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.0394, middle: 5.01274, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.7737, middle: 11.5305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.30518, middle: -0.4816, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.017966, middle: 0.243102, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.25, rule: "joy.corners"}
    "d":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 12.4272, middle: 11.7897, time: 0.583, rule: "joy.opening"}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.6954, middle: 12.0489, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.11403, middle: 1.9934, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.378529, middle: -0.2889, time: 0.111, rule: "joy.corners"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.1476, middle: 13.3449, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.1476, middle: 13.3449, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 3.9528, middle: 3.9096, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.0272, middle: 6.9504, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.6409, middle: 14.5113, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.9934, middle: 2.0834, time: 0.35, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.35975, middle: 1.836, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.19511, middle: 3.264, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.0808, middle: 4.07851, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.1476, middle: 13.3449, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 2.79175, middle: 2.268, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.9631, middle: 4.032, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.7288, middle: 8.61451, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.344469, middle: -0.295899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 2.79175, middle: 2.268, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.9631, middle: 4.032, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.3768, middle: 5.37451, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.70443, middle: 1.4966, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.302469, middle: -0.225899, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.1476, middle: 13.3449, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.377472, middle: -0.337898, time: 0.571, rule: "joy.corners"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 12.4272, middle: 11.7897, time: 0.583, rule: "joy.opening"}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 2.83466, middle: 2.81966, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.0394, middle: 5.01274, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.7737, middle: 11.5305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.30518, middle: -0.4816, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.017966, middle: 0.243102, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 12.4272, middle: 11.7897, time: 0.583, rule: "joy.opening"}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.6954, middle: 12.0489, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.11403, middle: 1.9934, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.378529, middle: -0.2889, time: 0.111, rule: "joy.corners"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.6954, middle: 12.0489, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.23403, middle: -1.6066, time: 0.556, rule: "joy.corners"}
      UP: {apex: 0.18529, middle: 0.3789, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 12.4272, middle: 11.7897, time: 0.583, rule: "joy.opening"}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 12.4272, middle: 11.7897, time: 0.583, rule: "joy.opening"}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.511726, middle: -0.3869, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ao":
    "b":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.2503, middle: 11.6601, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.538981, middle: 0.573641, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 4.55728, middle: 3.67092, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 8.10184, middle: 6.52608, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 15.4568, middle: 12.9885, time: 0.235, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.2079, middle: 1.12174, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.939483, middle: 1.01565, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 14.1377, middle: 12.3567, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.477155, middle: 0.595693, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "f":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 14.2597, middle: 11.7537, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.095917, middle: 0.192493, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.3104, middle: 13.5393, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.342133, middle: 0.280691, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.3104, middle: 13.5393, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.342133, middle: 0.280691, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 4.87798, middle: 4.4604, time: 0.371, rule: "joy.opening"}
      LLH: {apex: 8.672, middle: 7.92958, time: 0.371, rule: "joy.opening"}
      JAW: {apex: 16.7174, middle: 12.6321, time: 0.286, rule: "joy.opening"}
      LW: {apex: -0.33152, middle: -0.3241, time: 0.486, rule: "joy.corners"}
      UP: {apex: 0.369411, middle: 0.375192, time: 0.714, rule: "joy.corners"}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.2503, middle: 11.6601, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.538981, middle: 0.573641, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.3104, middle: 13.5393, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.342133, middle: 0.280691, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.2503, middle: 11.6601, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.538981, middle: 0.573641, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.07339, middle: 3.1482, time: 0.364, rule: "joy.opening"}
      LLH: {apex: 7.24162, middle: 5.5968, time: 0.364, rule: "joy.opening"}
      JAW: {apex: 15.1943, middle: 12.3081, time: 0.364, rule: "joy.opening"}
      LW: {apex: -0.102569, middle: -0.01, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.475981, middle: 0.35314, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.3104, middle: 13.5393, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.342133, middle: 0.280691, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 14.1377, middle: 12.3567, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.477155, middle: 0.595693, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "sh":
      ULH: {apex: 4.55728, middle: 3.67092, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 8.10184, middle: 6.52608, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 15.4568, middle: 12.9885, time: 0.588, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, time: 0.294, rule: "joy.corners"}
      UP: {apex: 0.5149, middle: 0.83824, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 14.1377, middle: 12.3567, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.477155, middle: 0.595693, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "v":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 14.2597, middle: 11.7537, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.095917, middle: 0.192493, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 14.2597, middle: 11.7537, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.31208, middle: -2.5066, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.86387, middle: 0.99259, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.720266, middle: 0.876149, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 14.1377, middle: 12.3567, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.477155, middle: 0.595693, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "z":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 14.1377, middle: 12.3567, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.477155, middle: 0.595693, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
  "aw":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: -2.80514, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: 1.59235, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 6.86062, middle: 5.928, offset: 3.26665, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 5.80737, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, offset: 11.4935, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, offset: -2.13632, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, offset: 2.61045, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 1.8692, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 8.57309, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: -2.81887, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: 1.70753, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 11.6267, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, offset: -2.81615, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, offset: 0.715876, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: -2.63887, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: 1.26748, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: -2.63887, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: 1.26748, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 7.272, middle: 6.648, offset: 3.56796, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.928, middle: 11.8186, offset: 6.34304, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 24.6917, middle: 17.9957, offset: 12.4581, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.10257, middle: 2.2184, offset: -2.76561, time: 0.435, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: 1.3281, time: 0.457, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.0185, time: 0.457}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: -2.80514, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: 1.59235, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: -2.63887, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: 1.26748, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: -2.80514, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: 1.59235, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, offset: 3.6949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.52368, middle: 6.4, offset: 6.5687, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 20.6231, middle: 16.4117, offset: 13.142, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.79, middle: 1.7666, offset: -1.99514, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: 1.45235, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.03468, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: -2.63887, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: 1.26748, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 8.57309, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: -2.81887, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: 1.70753, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 6.86062, middle: 5.928, offset: 3.26665, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 5.80737, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, offset: 11.4935, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, offset: -2.13632, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, offset: 1.07045, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.9692, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 8.57309, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: -2.81887, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: 1.70753, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 11.6267, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, offset: -2.81615, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, offset: 0.715876, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 11.6267, time: 0.6, rule: "joy.opening"}
      LW: {apex: -1.628, middle: -1.8766, offset: -2.99615, time: 0.32, rule: "joy.corners"}
      UP: {apex: 0.058281, middle: 0.222103, offset: 1.90588, time: 0.72, rule: "joy.corners"}
      LP: {apex: 0.136318, middle: 0.4035, offset: 1.46428, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 8.57309, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: -2.81887, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: 1.70753, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 8.57309, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: -2.81887, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: 1.70753, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
  "ax":
    "b":
      ULH: {apex: 1.31097, middle: 1.02, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.33062, middle: 1.81334, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.60043, middle: 2.26584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.7, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 1.57482, middle: 1.56648, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.79967, middle: 2.78486, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.54093, middle: 6.40584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.25, rule: "joy.corners"}
    "d":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 6.90399, middle: 6.54984, time: 0.583, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.667, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.05298, middle: 6.69384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.85979, middle: 7.41384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.85979, middle: 7.41384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 2.196, middle: 2.172, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.904, middle: 3.86134, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.13384, middle: 8.06184, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.35, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.7, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 1.31097, middle: 1.02, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.33062, middle: 1.81334, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.60043, middle: 2.26584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.7, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.85979, middle: 7.41384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 1.55097, middle: 1.26, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.75728, middle: 2.24, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.96043, middle: 4.78584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.7, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 1.55097, middle: 1.26, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.75728, middle: 2.24, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.32043, middle: 2.98584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.7, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.85979, middle: 7.41384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 6.90399, middle: 6.54984, time: 0.583, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.667, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 1.57482, middle: 1.56648, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.79967, middle: 2.78486, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.54093, middle: 6.40584, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.25, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 6.90399, middle: 6.54984, time: 0.583, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.667, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.05298, middle: 6.69384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.05298, middle: 6.69384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.556, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 6.90399, middle: 6.54984, time: 0.583, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.667, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 6.90399, middle: 6.54984, time: 0.583, rule: "joy.opening"}
      LW: {apex: 0.8, middle: 0.8, time: 0.833, rule: "joy.corners"}
      UP: {apex: -0.2, middle: -0.2, time: 0.667, rule: "joy.corners"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "axr":
    "b":
      ULH: {apex: 1.799, middle: 1.4868, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.19822, middle: 2.6432, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.65595, middle: 5.04958, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 2.26493, middle: 2.20534, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 4.02654, middle: 3.9206, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 7.96018, middle: 7.53178, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.26202, middle: -0.5041, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.570237, middle: 0.8299, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "d":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.95961, middle: 8.60278, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.76456, middle: 8.28778, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41532, middle: 2.3984, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.264077, middle: -0.250899, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 10.3604, middle: 10.0013, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "k":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 10.3604, middle: 10.0013, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "l":
      ULH: {apex: 2.83714, middle: 2.80728, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.04381, middle: 4.99072, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.3534, middle: 10.3163, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.54266, middle: 2.6234, time: 0.45, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 1.799, middle: 1.4868, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.19822, middle: 2.6432, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.65595, middle: 5.04958, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 10.3604, middle: 10.0013, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "p":
      ULH: {apex: 1.967, middle: 1.6548, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.49689, middle: 2.94186, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.90795, middle: 6.81358, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 2.051, middle: 1.6548, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.64622, middle: 2.94186, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.28595, middle: 5.55358, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.03656, middle: 1.9106, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.05262, middle: 0.053601, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 10.3604, middle: 10.0013, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "s":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.95961, middle: 8.60278, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 2.26493, middle: 2.20534, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 4.02654, middle: 3.9206, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 7.96018, middle: 7.53178, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.26202, middle: -0.5041, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.570237, middle: 0.8299, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "t":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.95961, middle: 8.60278, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.76456, middle: 8.28778, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41532, middle: 2.3984, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.264077, middle: -0.250899, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.76456, middle: 8.28778, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.90532, middle: -1.5616, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.647831, middle: 0.783001, time: 0.333, rule: "joy.corners"}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.95961, middle: 8.60278, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.95961, middle: 8.60278, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ay":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: 2.64953, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: -0.694442, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 6.86062, middle: 5.928, offset: 4.60698, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 8.19016, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, offset: 17.3241, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, offset: -0.48887, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, offset: -0.05479, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 15.3311, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: 2.72447, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: -1.25099, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 14.1075, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, offset: 2.88788, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, offset: -1.29403, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: 3.10041, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: -1.25099, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: 3.10041, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: -1.25099, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 7.272, middle: 6.648, offset: 5.23323, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.928, middle: 11.8186, offset: 9.30352, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 24.6917, middle: 17.9957, offset: 18.1374, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.10257, middle: 2.2184, offset: 3.19041, time: 0.435, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: -1.25099, time: 0.457, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.457}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: 2.64953, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: -0.694442, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: 3.10041, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: -1.25099, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 17.7431, middle: 15.6917, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.92906, middle: 2.0366, offset: 2.64953, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: -0.694442, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, offset: 4.11444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.52368, middle: 6.4, offset: 7.31455, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 20.6231, middle: 16.4117, offset: 15.1151, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.79, middle: 1.7666, offset: 2.46047, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.350172, middle: -0.323899, offset: -0.897442, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.312538, time: 0.7}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 23.9029, middle: 21.4517, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.83906, middle: 2.0366, offset: 3.10041, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.462744, middle: -0.484897, offset: -1.25099, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 15.3311, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: 2.72447, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: -1.25099, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 6.86062, middle: 5.928, offset: 4.60698, time: 0.514, rule: "joy.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 8.19016, time: 0.514, rule: "joy.opening"}
      JAW: {apex: 22.8549, middle: 20.5877, offset: 17.3241, time: 0.514, rule: "joy.opening"}
      LW: {apex: -0.5037, middle: -0.7516, offset: -0.48887, time: 0.143, rule: "joy.corners"}
      UP: {apex: 0.118218, middle: -0.155897, offset: -0.05479, time: 0.514, rule: "joy.corners"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 15.3311, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: 2.72447, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: -1.25099, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 14.1075, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.242, middle: 2.1734, offset: 2.88788, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.458281, middle: -0.365897, offset: -1.29403, time: 0.72, rule: "joy.corners"}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 20.0614, middle: 16.9798, offset: 14.1075, time: 0.6, rule: "joy.opening"}
      LW: {apex: -1.628, middle: -1.8766, offset: -0.92788, time: 0.32, rule: "joy.corners"}
      UP: {apex: 0.058281, middle: 0.222103, offset: -0.034026, time: 0.72, rule: "joy.corners"}
      LP: {apex: 0.136318, middle: 0.4035, offset: 0.402748, time: 0.26}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 15.3311, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: 2.72447, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: -1.25099, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 22.8442, middle: 19.4357, offset: 15.3311, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.01257, middle: 2.1284, offset: 1.82447, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.602744, middle: -0.414897, offset: -1.25099, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
  "eh":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "f":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.56494, middle: 2.5784, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.876153, middle: -0.848896, time: 0.55, rule: "joy.corners"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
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
    "l":
      ULH: {apex: 6.25262, middle: 5.484, time: 0.42, rule: "joy.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, time: 0.42, rule: "joy.opening"}
      JAW: {apex: 21.4146, middle: 16.6277, time: 0.42, rule: "joy.opening"}
      LW: {apex: 2.64649, middle: 2.7584, time: 0.36, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.4, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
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
    "r":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "sh":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "v":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.56494, middle: 2.5784, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.876153, middle: -0.848896, time: 0.55, rule: "joy.corners"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, time: 0.583, rule: "joy.opening"}
      LW: {apex: -1.27794, middle: -1.4716, time: 0.25, rule: "joy.corners"}
      UP: {apex: 0.012127, middle: 0.250101, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "z":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, time: 0.429, rule: "joy.opening"}
      LW: {apex: 1.91852, middle: 1.8809, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
  "er":
    "b":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.9371, middle: 7.21368, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 11.3717, middle: 10.7597, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.26202, middle: -0.5041, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.570237, middle: 0.8299, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "d":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 12.7994, middle: 12.2897, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.5208, middle: 11.8397, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41532, middle: 2.3984, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.264077, middle: -0.250899, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 14.8007, middle: 14.2877, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "k":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 14.8007, middle: 14.2877, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "l":
      ULH: {apex: 4.05306, middle: 4.0104, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.20544, middle: 7.1296, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7906, middle: 14.7377, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.54266, middle: 2.6234, time: 0.45, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.9371, middle: 7.21368, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 14.8007, middle: 14.2877, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "p":
      ULH: {apex: 2.81, middle: 2.364, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.99555, middle: 4.20266, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.2971, middle: 9.73368, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.08787, middle: 2.231, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.003622, middle: 0.001101, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 2.93, middle: 2.364, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.20889, middle: 4.20266, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.8371, middle: 7.93368, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.03656, middle: 1.9106, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.05262, middle: 0.053601, time: 0.143, rule: "joy.corners"}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 14.8007, middle: 14.2877, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.30818, middle: 2.42, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.245275, middle: -0.222898, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "s":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 12.7994, middle: 12.2897, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 11.3717, middle: 10.7597, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.26202, middle: -0.5041, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.570237, middle: 0.8299, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "t":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 12.7994, middle: 12.2897, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.5208, middle: 11.8397, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.41532, middle: 2.3984, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.264077, middle: -0.250899, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.5208, middle: 11.8397, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.90532, middle: -1.5616, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.647831, middle: 0.783001, time: 0.333, rule: "joy.corners"}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 12.7994, middle: 12.2897, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 12.7994, middle: 12.2897, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.17108, middle: 2.1455, time: 0.4, rule: "joy.corners"}
      UP: {apex: -0.312402, middle: -0.247399, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "ey":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, offset: 2.64953, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, offset: -0.694442, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 5.7338, middle: 5.172, offset: 4.60698, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, offset: 8.19016, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, offset: 17.3241, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, offset: -0.48887, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, offset: -0.05479, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, offset: 15.3311, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, offset: 2.72447, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, offset: -1.25099, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "f":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, offset: 14.1075, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.56494, middle: 2.5784, offset: 2.88788, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.876153, middle: -0.848896, offset: -1.29403, time: 0.55, rule: "joy.corners"}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, offset: 15.1384, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, offset: 3.10041, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, offset: -1.25099, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.52, rule: "joy.corners"}
    "k":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, offset: 15.1384, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, offset: 3.10041, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, offset: -1.25099, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.52, rule: "joy.corners"}
    "l":
      ULH: {apex: 6.25262, middle: 5.484, offset: 5.23323, time: 0.42, rule: "joy.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, offset: 9.30352, time: 0.42, rule: "joy.opening"}
      JAW: {apex: 21.4146, middle: 16.6277, offset: 18.1374, time: 0.42, rule: "joy.opening"}
      LW: {apex: 2.64649, middle: 2.7584, offset: 3.19041, time: 0.36, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, offset: -1.25099, time: 0.4, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.4}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, offset: 2.64953, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, offset: -0.694442, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, offset: 15.1384, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, offset: 3.10041, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, offset: -1.25099, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.52, rule: "joy.corners"}
    "p":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 15.7091, middle: 14.2517, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.28929, middle: 2.411, offset: 2.64953, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.522307, middle: -0.540899, offset: -0.694442, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.73576, middle: 3.588, offset: 4.11444, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 8.41912, middle: 6.37866, offset: 7.31455, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 17.8691, middle: 15.3317, offset: 15.1151, time: 0.75, rule: "joy.opening"}
      LW: {apex: 2.12523, middle: 2.0456, offset: 2.46047, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.623807, middle: -0.530399, offset: -0.897442, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.218603, middle: -0.227499, offset: -0.312538, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 19.5206, middle: 18.0317, offset: 15.1384, time: 0.44, rule: "joy.opening"}
      LW: {apex: 2.46973, middle: 2.6225, offset: 3.10041, time: 0.32, rule: "joy.corners"}
      UP: {apex: -0.856867, middle: -0.834897, offset: -1.25099, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.52, rule: "joy.corners"}
    "s":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, offset: 15.3311, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, offset: 2.72447, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, offset: -1.25099, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "sh":
      ULH: {apex: 5.7338, middle: 5.172, offset: 4.60698, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, offset: 8.19016, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 20.0894, middle: 18.1757, offset: 17.3241, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.49629, middle: -0.8641, offset: -0.48887, time: 0.457, rule: "joy.corners"}
      UP: {apex: 0.031714, middle: -0.005397, offset: -0.05479, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, offset: 15.3311, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, offset: 2.72447, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, offset: -1.25099, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "v":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, offset: 14.1075, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.56494, middle: 2.5784, offset: 2.88788, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.876153, middle: -0.848896, offset: -1.29403, time: 0.55, rule: "joy.corners"}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 17.0844, middle: 13.9597, offset: 14.1075, time: 0.583, rule: "joy.opening"}
      LW: {apex: -1.27794, middle: -1.4716, offset: -0.92788, time: 0.25, rule: "joy.corners"}
      UP: {apex: 0.012127, middle: 0.250101, offset: -0.034026, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.269533, middle: 0.548498, offset: 0.402748, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, offset: 15.3311, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.36852, middle: 2.3309, offset: 2.72447, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, offset: -1.25099, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "z":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 19.0877, middle: 16.5917, offset: 15.3311, time: 0.429, rule: "joy.opening"}
      LW: {apex: 1.91852, middle: 1.8809, offset: 1.82447, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.926867, middle: -0.799897, offset: -1.25099, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
  "ih":
    "b":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.6733, middle: 9.89568, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.13705, middle: 2.24432, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.662773, middle: -0.701899, time: 0.143, rule: "joy.corners"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 2.65728, middle: 2.5344, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 4.72405, middle: 4.5056, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 9.66141, middle: 8.70768, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.015096, middle: -0.26128, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.158441, middle: 0.416699, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "d":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.791, middle: 11.4797, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.18227, middle: 2.07008, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.9356, middle: 10.2917, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.33329, middle: 2.40272, time: 0.5, rule: "joy.corners"}
      UP: {apex: -1.14963, middle: -1.2129, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 13.8818, middle: 13.7477, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.56154, middle: 2.61872, time: 0.667, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "k":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 13.8818, middle: 13.7477, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.56154, middle: 2.61872, time: 0.667, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "l":
      ULH: {apex: 2.9713, middle: 2.94144, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.2823, middle: 5.22923, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.3135, middle: 13.3517, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.63354, middle: 2.69072, time: 0.45, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.6733, middle: 9.89568, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.13705, middle: 2.24432, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.662773, middle: -0.701899, time: 0.143, rule: "joy.corners"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 13.8818, middle: 13.7477, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.56154, middle: 2.61872, time: 0.667, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "p":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.6733, middle: 9.89568, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.13705, middle: 2.24432, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.662773, middle: -0.701899, time: 0.143, rule: "joy.corners"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 2.20645, middle: 1.7664, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.92258, middle: 3.14027, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.0333, middle: 9.89568, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.05495, middle: 2.01968, time: 0.643, rule: "joy.corners"}
      UP: {apex: -0.802771, middle: -0.6669, time: 0.143, rule: "joy.corners"}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 13.8818, middle: 13.7477, time: 0.467, rule: "joy.opening"}
      LW: {apex: 2.56154, middle: 2.61872, time: 0.667, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.733, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "s":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.791, middle: 11.4797, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.18227, middle: 2.07008, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 2.65728, middle: 2.5344, time: 0.667, rule: "joy.opening"}
      LLH: {apex: 4.72405, middle: 4.5056, time: 0.667, rule: "joy.opening"}
      JAW: {apex: 9.66141, middle: 8.70768, time: 0.667, rule: "joy.opening"}
      LW: {apex: -0.015096, middle: -0.26128, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.158441, middle: 0.416699, time: 0.2, rule: "joy.corners"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "t":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.791, middle: 11.4797, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.18227, middle: 2.07008, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.9356, middle: 10.2917, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.33329, middle: 2.40272, time: 0.5, rule: "joy.corners"}
      UP: {apex: -1.14963, middle: -1.2129, time: 0.333, rule: "joy.corners"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 10.9356, middle: 10.2917, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.30129, middle: -1.05328, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.110373, middle: 0.187101, time: 0.333, rule: "joy.corners"}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.791, middle: 11.4797, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.18227, middle: 2.07008, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.791, middle: 11.4797, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.18227, middle: 2.07008, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.11308, middle: -1.1079, time: 0.2, rule: "joy.corners"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "iy":
    "b":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 13.6751, middle: 12.8117, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.64953, middle: 2.7854, time: 0.65, rule: "joy.corners"}
      UP: {apex: -0.694442, middle: -0.757899, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "f":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.88788, middle: 2.9834, time: 0.25, rule: "joy.corners"}
      UP: {apex: -1.29403, middle: -1.3319, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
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
    "l":
      ULH: {apex: 5.23323, middle: 4.32, time: 0.42, rule: "joy.opening"}
      LLH: {apex: 9.30352, middle: 7.68, time: 0.42, rule: "joy.opening"}
      JAW: {apex: 18.1374, middle: 15.2597, time: 0.42, rule: "joy.opening"}
      LW: {apex: 3.19041, middle: 3.2984, time: 0.36, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.4, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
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
    "r":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "joy.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "joy.opening"}
      JAW: {apex: 15.1384, middle: 14.6117, time: 0.44, rule: "joy.opening"}
      LW: {apex: 3.10041, middle: 3.2084, time: 0.32, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.48, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.5, middle: 1.3, time: 0.52, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "sh":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 17.3241, middle: 15.7637, time: 0.429, rule: "joy.opening"}
      LW: {apex: -0.48887, middle: -0.9766, time: 0.457, rule: "joy.corners"}
      UP: {apex: -0.05479, middle: 0.145103, time: 0.486, rule: "joy.corners"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "v":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: 2.88788, middle: 2.9834, time: 0.25, rule: "joy.corners"}
      UP: {apex: -1.29403, middle: -1.3319, time: 0.55, rule: "joy.corners"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "joy.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "joy.opening"}
      JAW: {apex: 14.1075, middle: 10.9397, time: 0.583, rule: "joy.opening"}
      LW: {apex: -0.92788, middle: -1.0666, time: 0.25, rule: "joy.corners"}
      UP: {apex: -0.034026, middle: 0.278099, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 2.72447, middle: 2.5334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
    "z":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 15.3311, middle: 13.7477, time: 0.429, rule: "joy.opening"}
      LW: {apex: 1.82447, middle: 1.6334, time: 0.457, rule: "joy.corners"}
      UP: {apex: -1.25099, middle: -1.1849, time: 0.486, rule: "joy.corners"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
  "ow":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: -2.80514, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: 1.59235, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 3.26665, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 5.80737, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, offset: 11.4935, time: 0.235, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, offset: -2.13632, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.36433, middle: 1.2686, offset: 2.61045, time: 0.235, rule: "joy.corners"}
      LP: {apex: 1.04387, middle: 1.1285, offset: 1.8692, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 8.57309, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: -2.81887, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: 1.70753, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "f":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 11.6267, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, offset: -2.81615, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.128797, middle: 0.236103, offset: 0.715876, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: -2.63887, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: 1.26748, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: -2.63887, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: 1.26748, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 5.41998, middle: 4.956, offset: 3.56796, time: 0.371, rule: "joy.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, offset: 6.34304, time: 0.371, rule: "joy.opening"}
      JAW: {apex: 18.5749, middle: 14.0357, offset: 12.4581, time: 0.286, rule: "joy.opening"}
      LW: {apex: -0.33152, middle: -0.3241, offset: -2.76561, time: 0.486, rule: "joy.corners"}
      UP: {apex: 0.432679, middle: 0.439102, offset: 1.3281, time: 0.714, rule: "joy.corners"}
      LP: {apex: 0.457056, middle: 0.455997, offset: 1.0185, time: 0.714}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: -2.80514, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: 1.59235, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: -2.63887, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: 1.26748, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 11.702, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: -2.80514, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: 1.59235, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, offset: 3.6949, time: 0.364, rule: "joy.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, offset: 6.5687, time: 0.364, rule: "joy.opening"}
      JAW: {apex: 16.8826, middle: 13.6757, offset: 13.142, time: 0.364, rule: "joy.opening"}
      LW: {apex: -0.102569, middle: -0.01, offset: -1.99514, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.55109, middle: 0.4146, offset: 1.45235, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.455003, middle: 0.397501, offset: 1.03468, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 12.3424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: -2.63887, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: 1.26748, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 8.57309, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: -2.81887, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: 1.70753, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "sh":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 3.26665, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 5.80737, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, offset: 11.4935, time: 0.588, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, offset: -2.13632, time: 0.294, rule: "joy.corners"}
      UP: {apex: 0.594333, middle: 0.9536, offset: 1.07045, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.9692, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 8.57309, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: -2.81887, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: 1.70753, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 11.6267, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, offset: -2.81615, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.128797, middle: 0.236103, offset: 0.715876, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 11.6267, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.31208, middle: -2.5066, offset: -2.99615, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.98208, middle: 1.1251, offset: 1.90588, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.800296, middle: 0.973499, offset: 1.46428, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 8.57309, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: -2.81887, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: 1.70753, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 8.57309, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: -2.81887, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: 1.70753, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
  "oy":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: 2.64953, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: -0.694442, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 4.60698, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 8.19016, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, offset: 17.3241, time: 0.235, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, offset: -0.48887, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.36433, middle: 1.2686, offset: -0.05479, time: 0.235, rule: "joy.corners"}
      LP: {apex: 1.04387, middle: 1.1285, offset: 0.103073, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 15.3311, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: 2.72447, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: -1.25099, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "f":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 14.1075, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, offset: 2.88788, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.128797, middle: 0.236103, offset: -1.29403, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "g":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: 3.10041, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: -1.25099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: 3.10041, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: -1.25099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "l":
      ULH: {apex: 5.41998, middle: 4.956, offset: 5.23323, time: 0.371, rule: "joy.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, offset: 9.30352, time: 0.371, rule: "joy.opening"}
      JAW: {apex: 18.5749, middle: 14.0357, offset: 18.1374, time: 0.286, rule: "joy.opening"}
      LW: {apex: -0.33152, middle: -0.3241, offset: 3.19041, time: 0.486, rule: "joy.corners"}
      UP: {apex: 0.432679, middle: 0.439102, offset: -1.25099, time: 0.714, rule: "joy.corners"}
      LP: {apex: 0.457056, middle: 0.455997, offset: -0.692533, time: 0.714}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.514, rule: "joy.corners"}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: 2.64953, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: -0.694442, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: 3.10041, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: -1.25099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 14.7226, middle: 12.9557, offset: 13.6751, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.43804, middle: -0.46, offset: 2.64953, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.62109, middle: 0.659601, offset: -0.694442, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, offset: 4.11444, time: 0.364, rule: "joy.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, offset: 7.31455, time: 0.364, rule: "joy.opening"}
      JAW: {apex: 16.8826, middle: 13.6757, offset: 15.1151, time: 0.364, rule: "joy.opening"}
      LW: {apex: -0.102569, middle: -0.01, offset: 2.46047, time: 0.705, rule: "joy.corners"}
      UP: {apex: 0.55109, middle: 0.4146, offset: -0.897442, time: 0.614, rule: "joy.corners"}
      LP: {apex: 0.455003, middle: 0.397501, offset: -0.312538, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 18.1227, middle: 15.0437, offset: 15.1384, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.39991, middle: -0.3385, offset: 3.10041, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.40237, middle: 0.334101, offset: -1.25099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 15.3311, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: 2.72447, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: -1.25099, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "sh":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 4.60698, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 8.19016, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 17.1742, middle: 14.4317, offset: 17.3241, time: 0.588, rule: "joy.opening"}
      LW: {apex: -1.32001, middle: -1.6291, offset: -0.48887, time: 0.294, rule: "joy.corners"}
      UP: {apex: 0.594333, middle: 0.9536, offset: -0.05479, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.103073, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 15.3311, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: 2.72447, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: -1.25099, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 14.1075, time: 0.45, rule: "joy.opening"}
      LW: {apex: -0.28708, middle: -0.3916, offset: 2.88788, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.128797, middle: 0.236103, offset: -1.29403, time: 0.8, rule: "joy.corners"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 15.8441, middle: 13.0597, offset: 14.1075, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.31208, middle: -2.5066, offset: -0.92788, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.98208, middle: 1.1251, offset: -0.034026, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.800296, middle: 0.973499, offset: 0.402748, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 15.3311, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: 2.72447, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: -1.25099, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 15.7086, middle: 13.7297, offset: 15.3311, time: 0.455, rule: "joy.opening"}
      LW: {apex: -0.40315, middle: -0.2791, offset: 1.82447, time: 0.727, rule: "joy.corners"}
      UP: {apex: 0.552394, middle: 0.684103, offset: -1.25099, time: 0.606, rule: "joy.corners"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, offset: 1.5, time: 0.515, rule: "joy.corners"}
  "uh":
    "b":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.69879, middle: 8.34768, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.87291, middle: -0.9208, time: 0.562, rule: "joy.corners"}
      UP: {apex: 0.60356, middle: 0.61655, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.53518, middle: 5.04288, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.42125, middle: -0.6508, time: 0.75, rule: "joy.corners"}
      UP: {apex: 1.03704, middle: 1.07155, time: 0.5, rule: "joy.corners"}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 7.98768, middle: 7.55568, time: 0.571, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.66555, middle: 0.68305, time: 0.357, rule: "joy.corners"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "f":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.04266, middle: 7.73568, time: 0.6, rule: "joy.opening"}
      LW: {apex: -0.83165, middle: -0.9658, time: 0.667, rule: "joy.corners"}
      UP: {apex: 0.224021, middle: 0.28405, time: 0.533, rule: "joy.corners"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "g":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 7.91368, middle: 9.06768, time: 0.467, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.6, rule: "joy.corners"}
      UP: {apex: 0.565095, middle: 0.43455, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "k":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 7.91368, middle: 9.06768, time: 0.467, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.6, rule: "joy.corners"}
      UP: {apex: 0.565095, middle: 0.43455, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "l":
      ULH: {apex: 3.08755, middle: 3.072, time: 0.267, rule: "joy.opening"}
      LLH: {apex: 5.48898, middle: 5.46134, time: 0.267, rule: "joy.opening"}
      JAW: {apex: 9.66249, middle: 9.47088, time: 0.4, rule: "joy.opening"}
      LW: {apex: -0.89853, middle: -0.9883, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.530095, middle: 0.53955, time: 0.333, rule: "joy.corners"}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "m":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.69879, middle: 8.34768, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.87291, middle: -0.9208, time: 0.562, rule: "joy.corners"}
      UP: {apex: 0.60356, middle: 0.61655, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "n":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 7.91368, middle: 9.06768, time: 0.467, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.6, rule: "joy.corners"}
      UP: {apex: 0.565095, middle: 0.43455, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "p":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.69879, middle: 8.34768, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.87291, middle: -0.9208, time: 0.562, rule: "joy.corners"}
      UP: {apex: 0.60356, middle: 0.61655, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "pause":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.69879, middle: 8.34768, time: 0.625, rule: "joy.opening"}
      LW: {apex: -0.37791, middle: -0.2458, time: 0.562, rule: "joy.corners"}
      UP: {apex: 0.49856, middle: 0.44155, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "r":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "joy.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "joy.opening"}
      JAW: {apex: 7.91368, middle: 9.06768, time: 0.467, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.6, rule: "joy.corners"}
      UP: {apex: 0.565095, middle: 0.43455, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "s":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 7.98768, middle: 7.55568, time: 0.571, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.66555, middle: 0.68305, time: 0.357, rule: "joy.corners"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "sh":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.53518, middle: 5.04288, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.42125, middle: -0.6508, time: 0.75, rule: "joy.corners"}
      UP: {apex: 1.14204, middle: 1.00155, time: 0.5, rule: "joy.corners"}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 7.98768, middle: 7.55568, time: 0.571, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.66555, middle: 0.68305, time: 0.357, rule: "joy.corners"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "v":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 8.04266, middle: 7.73568, time: 0.6, rule: "joy.opening"}
      LW: {apex: -0.83165, middle: -0.9658, time: 0.667, rule: "joy.corners"}
      UP: {apex: 0.224021, middle: 0.28405, time: 0.533, rule: "joy.corners"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "w":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 8.04266, middle: 7.73568, time: 0.733, rule: "joy.opening"}
      LW: {apex: -1.05665, middle: -1.1008, time: 0.667, rule: "joy.corners"}
      UP: {apex: 0.81902, middle: 0.87905, time: 0.533, rule: "joy.corners"}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.5, middle: 1.3, time: 0.533, rule: "joy.corners"}
    "y":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 7.98768, middle: 7.55568, time: 0.571, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.66555, middle: 0.68305, time: 0.357, rule: "joy.corners"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "z":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 7.98768, middle: 7.55568, time: 0.571, rule: "joy.opening"}
      LW: {apex: -0.6283, middle: -0.7633, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.66555, middle: 0.68305, time: 0.357, rule: "joy.corners"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
  "uw":
    "b":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 11.702, middle: 10.2197, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.80514, middle: -2.9566, time: 0.705, rule: "joy.corners"}
      UP: {apex: 1.59235, middle: 1.6431, time: 0.614, rule: "joy.corners"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "ch":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.294, rule: "joy.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.294, rule: "joy.opening"}
      JAW: {apex: 11.4935, middle: 8.27568, time: 0.235, rule: "joy.opening"}
      LW: {apex: -2.13632, middle: -2.5066, time: 0.294, rule: "joy.corners"}
      UP: {apex: 2.61045, middle: 2.6931, time: 0.235, rule: "joy.corners"}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "d":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "f":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 11.6267, middle: 9.13968, time: 0.45, rule: "joy.opening"}
      LW: {apex: -2.81615, middle: -2.9566, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.715876, middle: 0.8381, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "g":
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
    "l":
      ULH: {apex: 3.56796, middle: 3.264, time: 0.371, rule: "joy.opening"}
      LLH: {apex: 6.34304, middle: 5.80266, time: 0.371, rule: "joy.opening"}
      JAW: {apex: 12.4581, middle: 10.0757, time: 0.286, rule: "joy.opening"}
      LW: {apex: -2.76561, middle: -2.8666, time: 0.486, rule: "joy.corners"}
      UP: {apex: 1.3281, middle: 1.3631, time: 0.714, rule: "joy.corners"}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.5, middle: 1.3, time: 0.514, rule: "joy.corners"}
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
    "r":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.3424, middle: 8.63568, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.63887, middle: -2.7136, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.26748, middle: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "s":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "sh":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.588, rule: "joy.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.588, rule: "joy.opening"}
      JAW: {apex: 11.4935, middle: 8.27568, time: 0.588, rule: "joy.opening"}
      LW: {apex: -2.13632, middle: -2.5066, time: 0.294, rule: "joy.corners"}
      UP: {apex: 1.07045, middle: 2.0631, time: 0.235, rule: "joy.corners"}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "t":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "v":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "joy.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "joy.opening"}
      JAW: {apex: 11.6267, middle: 9.13968, time: 0.45, rule: "joy.opening"}
      LW: {apex: -2.81615, middle: -2.9566, time: 0.45, rule: "joy.corners"}
      UP: {apex: 0.715876, middle: 0.8381, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "w":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.2, rule: "joy.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.2, rule: "joy.opening"}
      JAW: {apex: 11.6267, middle: 9.13968, time: 0.2, rule: "joy.opening"}
      LW: {apex: -2.99615, middle: -3.1366, time: 0.45, rule: "joy.corners"}
      UP: {apex: 1.90588, middle: 2.0281, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.5, middle: 1.3, time: 0.5, rule: "joy.corners"}
    "y":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
    "z":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "joy.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "joy.opening"}
      JAW: {apex: 8.57309, middle: 8.02368, time: 0.455, rule: "joy.opening"}
      LW: {apex: -2.81887, middle: -2.6866, time: 0.727, rule: "joy.corners"}
      UP: {apex: 1.70753, middle: 1.7831, time: 0.606, rule: "joy.corners"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.5, middle: 1.3, time: 0.515, rule: "joy.corners"}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 2.94768, time: 0.533, rule: "joy.opening"}
      LW: {apex: 2.4056, time: 0.6, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.467, rule: "joy.corners"}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ao":
      ULH: {apex: -0.855997, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.71424, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.36877, time: 0.625, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.375, rule: "joy.corners"}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 2.0, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: -1.29512, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.6242, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.70049, time: 0.786, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.357, rule: "joy.corners"}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: -1.24024, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.30072, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.99538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.357, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: -0.361993, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.4808, time: 0.5, rule: "joy.opening"}
      LW: {apex: -3.14314, time: 0.625, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.375, rule: "joy.corners"}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.5, time: 0.5, rule: "joy.corners"}
  "ch":
    "aa":
      ULH: {apex: 1.93638, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.1305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.26918, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.27758, time: 0.45, rule: "joy.corners"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 1.99418, time: 0.4, rule: "joy.opening"}
      LLH: {apex: 3.54521, time: 0.4, rule: "joy.opening"}
      JAW: {apex: 6.33117, time: 0.4, rule: "joy.opening"}
      LW: {apex: -2.02289, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.08368, time: 0.4, rule: "joy.corners"}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: 2.04233, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 3.6308, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 6.75449, time: 0.429, rule: "joy.opening"}
      LW: {apex: -1.30761, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.98957, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 2.14827, time: 0.429, rule: "joy.opening"}
      LLH: {apex: 3.81915, time: 0.429, rule: "joy.opening"}
      JAW: {apex: 6.37847, time: 0.429, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.701559, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.05198, time: 0.4, rule: "joy.opening"}
      LLH: {apex: 3.64797, time: 0.4, rule: "joy.opening"}
      JAW: {apex: 5.53183, time: 0.4, rule: "joy.opening"}
      LW: {apex: -2.7766, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.88979, time: 0.4, rule: "joy.corners"}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "d":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.09453, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.412, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.824, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.647, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
  "f":
    "aa":
      ULH: {apex: 0.156919, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 5.79413, time: 0.571, rule: "joy.opening"}
      LW: {apex: 2.4956, time: 0.524, rule: "joy.corners"}
      UP: {apex: -0.253377, time: 0.667, rule: "joy.corners"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.5, time: 0.524, rule: "joy.corners"}
    "ao":
      ULH: {apex: 0.567618, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.48332, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.32377, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.309861, time: 0.667, rule: "joy.corners"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 0.0221861, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.96648, time: 0.357, rule: "joy.opening"}
      LW: {apex: 2.79049, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.600139, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.13884, time: 0.357, rule: "joy.opening"}
      LW: {apex: 3.08538, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.946901, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 0.97832, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.17252, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.14314, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.8731, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "g":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "k":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "l":
    "aa":
      ULH: {apex: 4.656, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 16.2677, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.2988, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.3, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 3.83533, time: 0.556, rule: "joy.opening"}
      LLH: {apex: 6.81837, time: 0.556, rule: "joy.opening"}
      JAW: {apex: 13.6397, time: 0.556, rule: "joy.opening"}
      LW: {apex: -0.31592, time: 0.556, rule: "joy.corners"}
      UP: {apex: 0.404689, time: 0.833, rule: "joy.corners"}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: 4.17228, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 15.0437, time: 0.533, rule: "joy.opening"}
      LW: {apex: 2.8256, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "iy":
      ULH: {apex: 3.68856, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 6.55744, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 13.8197, time: 0.533, rule: "joy.opening"}
      LW: {apex: 3.3524, time: 0.4, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "uw":
      ULH: {apex: 3.01466, time: 0.556, rule: "joy.opening"}
      LLH: {apex: 5.3594, time: 0.556, rule: "joy.opening"}
      JAW: {apex: 11.0117, time: 0.556, rule: "joy.opening"}
      LW: {apex: -2.93063, time: 0.556, rule: "joy.corners"}
      UP: {apex: 1.41577, time: 0.833, rule: "joy.corners"}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 3.15387, time: 0.533, rule: "joy.opening"}
      LW: {apex: 0.990218, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ao":
      ULH: {apex: -0.817093, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.82474, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.076262, time: 0.688, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: -1.18388, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.34967, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.5428, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: -1.13723, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 3.54548, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.5, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: -0.403656, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.49561, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.83769, time: 0.688, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.625, rule: "joy.corners"}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "n":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: -0.606387, time: 0.375, rule: "joy.corners"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.194689, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.6906, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.07849, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 3.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -1.55059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533, rule: "joy.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 3.18092, time: 0.533, rule: "joy.opening"}
      LW: {apex: 1.02544, time: 0.667, rule: "joy.corners"}
      UP: {apex: -0.246901, time: 0.6, rule: "joy.corners"}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "ao":
      ULH: {apex: -1.01083, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 4.44812, time: 0.5, rule: "joy.opening"}
      LW: {apex: 0.446918, time: 0.875, rule: "joy.corners"}
      UP: {apex: 0.453099, time: 0.75, rule: "joy.corners"}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: -1.40347, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.65433, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.56041, time: 0.786, rule: "joy.corners"}
      UP: {apex: -0.771901, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: -1.31356, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 2.12774, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.09538, time: 0.786, rule: "joy.corners"}
      UP: {apex: -1.2969, time: 0.286, rule: "joy.corners"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: -0.528283, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.71531, time: 0.5, rule: "joy.opening"}
      LW: {apex: -0.131599, time: 0.875, rule: "joy.corners"}
      UP: {apex: 1.1531, time: 0.75, rule: "joy.corners"}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "r":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 12.2027, time: 0.5, rule: "joy.opening"}
      LW: {apex: 1.1188, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.193613, time: 0.375, rule: "joy.corners"}
      LP: {apex: 0.259594, time: 0.375}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 9.61299, time: 0.533, rule: "joy.opening"}
      LW: {apex: -1.36092, time: 0.267, rule: "joy.corners"}
      UP: {apex: 0.99469, time: 0.8, rule: "joy.corners"}
      LP: {apex: 0.879409, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 2.92186, time: 0.75, rule: "joy.opening"}
      LLH: {apex: 5.19441, time: 0.75, rule: "joy.opening"}
      JAW: {apex: 11.7372, time: 0.75, rule: "joy.opening"}
      LW: {apex: 1.6906, time: 0.875, rule: "joy.corners"}
      UP: {apex: -0.27849, time: 0.875, rule: "joy.corners"}
      LP: {apex: -0.064156, time: 0.875}
      CR: {apex: 1.5, time: 0.625, rule: "joy.corners"}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "joy.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "joy.opening"}
      JAW: {apex: 11.2717, time: 0.6, rule: "joy.opening"}
      LW: {apex: 2.2624, time: 0.7, rule: "joy.corners"}
      UP: {apex: -0.75059, time: 0.7, rule: "joy.corners"}
      LP: {apex: -0.387905, time: 0.7}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 7.02328, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.84063, time: 0.267, rule: "joy.corners"}
      UP: {apex: 1.79577, time: 0.8, rule: "joy.corners"}
      LP: {apex: 1.49923, time: 0.8}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "s":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.09453, time: 0.35, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.35, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.7, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.5, time: 0.4, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
  "sh":
    "aa":
      ULH: {apex: 1.93638, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.1305, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.26918, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.27758, time: 0.45, rule: "joy.corners"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 1.99418, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.54521, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.33117, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.02289, time: 0.5, rule: "joy.corners"}
      UP: {apex: 1.73368, time: 0.5, rule: "joy.corners"}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.92219, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.41724, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.48853, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.30761, time: 0.571, rule: "joy.corners"}
      UP: {apex: 1.06731, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.90801, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.39202, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.84655, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.34604, time: 0.571, rule: "joy.corners"}
      UP: {apex: 0.85704, time: 0.571, rule: "joy.corners"}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.05198, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.64797, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.53183, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.7766, time: 0.5, rule: "joy.corners"}
      UP: {apex: 2.18979, time: 0.5, rule: "joy.corners"}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
  "t":
    "aa":
      ULH: {apex: 2.45197, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 4.35905, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 9.57069, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.33453, time: 0.438, rule: "joy.opening"}
      LLH: {apex: 4.15028, time: 0.438, rule: "joy.opening"}
      JAW: {apex: 8.16785, time: 0.438, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.875, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.688, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.95421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.47415, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.31638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.48611, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
  "v":
    "aa":
      ULH: {apex: 0.156919, time: 0.571, rule: "joy.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "joy.opening"}
      JAW: {apex: 5.79413, time: 0.571, rule: "joy.opening"}
      LW: {apex: 2.4956, time: 0.524, rule: "joy.corners"}
      UP: {apex: -0.253377, time: 0.667, rule: "joy.corners"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.5, time: 0.524, rule: "joy.corners"}
    "ao":
      ULH: {apex: 0.567618, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.48332, time: 0.533, rule: "joy.opening"}
      LW: {apex: -0.32377, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.309861, time: 0.667, rule: "joy.corners"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 0.0221861, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.96648, time: 0.357, rule: "joy.opening"}
      LW: {apex: 2.79049, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.600139, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "joy.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.13884, time: 0.357, rule: "joy.opening"}
      LW: {apex: 3.08538, time: 0.429, rule: "joy.corners"}
      UP: {apex: -0.946901, time: 0.714, rule: "joy.corners"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 0.97832, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.17252, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.14314, time: 0.733, rule: "joy.corners"}
      UP: {apex: 0.8731, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "w":
    "aa":
      ULH: {apex: 1.8903, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.36054, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 6.4972, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.50515, time: 0.5, rule: "joy.corners"}
      UP: {apex: 0.504983, time: 0.111, rule: "joy.corners"}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 1.47862, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 2.62864, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.94902, time: 0.533, rule: "joy.opening"}
      LW: {apex: -2.92057, time: 0.733, rule: "joy.corners"}
      UP: {apex: 1.28709, time: 0.667, rule: "joy.corners"}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.46486, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.60419, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.99329, time: 0.5, rule: "joy.opening"}
      LW: {apex: -2.2462, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.444041, time: 0.5, rule: "joy.corners"}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.03942, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 1.84786, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 5.48938, time: 0.5, rule: "joy.opening"}
      LW: {apex: -1.98724, time: 0.643, rule: "joy.corners"}
      UP: {apex: 0.3831, time: 0.5, rule: "joy.corners"}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 1.06692, time: 0.533, rule: "joy.opening"}
      LLH: {apex: 1.89675, time: 0.533, rule: "joy.opening"}
      JAW: {apex: 5.40084, time: 0.533, rule: "joy.opening"}
      LW: {apex: -3.33599, time: 0.733, rule: "joy.corners"}
      UP: {apex: 2.06921, time: 0.667, rule: "joy.corners"}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.5, time: 0.533, rule: "joy.corners"}
  "y":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.65873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.09453, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.412, rule: "joy.opening"}
      LW: {apex: 0.12557, time: 0.824, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.647, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.99559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 3.33246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.40758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
  "z":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 8.85065, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.15873, time: 0.417, rule: "joy.corners"}
      UP: {apex: -0.347387, time: 0.667, rule: "joy.corners"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "ao":
      ULH: {apex: 2.09453, time: 0.35, rule: "joy.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "joy.opening"}
      JAW: {apex: 7.80784, time: 0.35, rule: "joy.opening"}
      LW: {apex: -0.37443, time: 0.7, rule: "joy.corners"}
      UP: {apex: 0.766497, time: 0.55, rule: "joy.corners"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.5, time: 0.4, rule: "joy.corners"}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.95638, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.49559, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.637895, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "joy.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "joy.opening"}
      JAW: {apex: 7.06211, time: 0.5, rule: "joy.opening"}
      LW: {apex: 2.83246, time: 0.3, rule: "joy.corners"}
      UP: {apex: -0.928403, time: 0.5, rule: "joy.corners"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.5, time: 0.5, rule: "joy.corners"}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "joy.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "joy.opening"}
      JAW: {apex: 5.32505, time: 0.412, rule: "joy.opening"}
      LW: {apex: -2.90758, time: 0.824, rule: "joy.corners"}
      UP: {apex: 1.88038, time: 0.647, rule: "joy.corners"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.5, time: 0.471, rule: "joy.corners"}
