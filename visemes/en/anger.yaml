# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (anger), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/en/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang en: rules anger.opening, anger.width"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: anger
vowels:
  "aa":
    "b":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 6.17456, middle: 5.3352, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 10.977, middle: 9.4848, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 19.4267, middle: 17.4995, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.5448, middle: 5.9832, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 11.6352, middle: 10.6368, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 20.9879, middle: 15.2963, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.50257, middle: 1.6184, time: 0.435, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.457, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.38938, middle: 3.672, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.80336, middle: 6.528, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.82138, middle: 3.24, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.57128, middle: 5.76, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.5296, middle: 13.9499, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.19, middle: 1.1666, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 6.18818, middle: 5.4, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 11.0012, middle: 9.6, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 6.17456, middle: 5.3352, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 10.977, middle: 9.4848, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 19.4267, middle: 17.4995, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.29441, middle: 4.1647, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 9.41224, middle: 7.4039, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "anger.opening"}
      LW: {apex: -2.228, middle: -2.4766, time: 0.32, rule: "anger.width"}
      UP: {apex: 0.158281, middle: 0.322103, time: 0.72, rule: "anger.width"}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 5.84844, middle: 4.9032, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.3972, middle: 8.7168, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ae":
    "b":
      ULH: {apex: 2.88414, middle: 2.244, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.12735, middle: 3.98933, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.90443, middle: 2.0566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.46458, middle: 3.44626, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.15927, middle: 6.12667, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.10518, middle: -0.2816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.01431, middle: 2.1034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.31403, middle: 2.1934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81443, middle: 1.9666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81443, middle: 1.9666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.8312, middle: 4.7784, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.5888, middle: 8.49496, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, middle: 15.2279, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.1934, middle: 2.2834, time: 0.35, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.88414, middle: 2.244, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.12735, middle: 3.98933, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.90443, middle: 2.0566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81443, middle: 1.9666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.41214, middle: 2.772, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.06602, middle: 4.928, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.2586, middle: 9.03992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.90443, middle: 2.0566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.41214, middle: 2.772, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.06602, middle: 4.928, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.9386, middle: 5.63992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.90443, middle: 1.6966, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.202469, middle: -0.125899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.39592, middle: 4.2504, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.81496, middle: 7.55627, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81443, middle: 1.9666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.01431, middle: 2.1034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.46458, middle: 3.44626, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.15927, middle: 6.12667, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.10518, middle: -0.2816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.01431, middle: 2.1034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.31403, middle: 2.1934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.61764, middle: 3.1944, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.43134, middle: 5.67893, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03403, middle: -1.4066, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.28529, middle: 0.4789, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.01431, middle: 2.1034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.97804, middle: 3.696, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.07206, middle: 6.57067, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.01431, middle: 2.1034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ah":
    "b":
      ULH: {apex: 2.35975, middle: 1.836, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.19511, middle: 3.264, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.52077, middle: 3.85193, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.83466, middle: 2.81966, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.0394, middle: 5.01274, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.1196, middle: 10.8899, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.90518, middle: -1.0816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.51403, middle: 1.3934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 3.9528, middle: 3.9096, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.0272, middle: 6.9504, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.8275, middle: 13.7051, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.3934, middle: 1.4834, time: 0.35, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.35975, middle: 1.836, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.19511, middle: 3.264, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.52077, middle: 3.85193, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 2.79175, middle: 2.268, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9631, middle: 4.032, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.1328, middle: 8.13593, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.79175, middle: 2.268, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9631, middle: 4.032, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.7448, middle: 5.07593, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 0.896598, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.202469, middle: -0.125899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.59666, middle: 3.4776, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.39406, middle: 6.1824, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.83466, middle: 2.81966, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.0394, middle: 5.01274, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.1196, middle: 10.8899, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.90518, middle: -1.0816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.51403, middle: 1.3934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.95988, middle: 2.6136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.26202, middle: 4.6464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.83403, middle: -2.2066, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.28529, middle: 0.4789, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.25476, middle: 3.024, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 5.78624, middle: 5.376, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ao":
    "b":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.638981, middle: 0.673641, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.55728, middle: 3.67092, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 8.10184, middle: 6.52608, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 14.5981, middle: 12.2669, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.3079, middle: 1.22174, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.939483, middle: 1.01565, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.577155, middle: 0.695693, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.195917, middle: 0.292493, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.442133, middle: 0.380691, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.442133, middle: 0.380691, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.87798, middle: 4.4604, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 8.672, middle: 7.92958, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 15.7887, middle: 11.9303, time: 0.286, rule: "anger.opening"}
      LW: {apex: -0.93152, middle: -0.9241, time: 0.486, rule: "anger.width"}
      UP: {apex: 0.469411, middle: 0.475192, time: 0.714, rule: "anger.width"}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.638981, middle: 0.673641, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.442133, middle: 0.380691, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.31739, middle: 3.1482, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.89759, middle: 5.5968, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.638981, middle: 0.673641, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.07339, middle: 3.1482, time: 0.364, rule: "anger.opening"}
      LLH: {apex: 7.24162, middle: 5.5968, time: 0.364, rule: "anger.opening"}
      JAW: {apex: 14.3502, middle: 11.6243, time: 0.364, rule: "anger.opening"}
      LW: {apex: -0.702569, middle: -0.61, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.575981, middle: 0.45314, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.62249, middle: 3.5802, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.21776, middle: 6.3648, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.442133, middle: 0.380691, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.577155, middle: 0.695693, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 4.55728, middle: 3.67092, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 8.10184, middle: 6.52608, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 14.5981, middle: 12.2669, time: 0.588, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 0.6149, middle: 0.93824, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.577155, middle: 0.695693, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.195917, middle: 0.292493, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.18342, middle: 3.35674, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 7.43717, middle: 5.96755, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.96387, middle: 1.09259, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.720266, middle: 0.876149, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.577155, middle: 0.695693, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 4.19959, middle: 3.6396, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 7.46597, middle: 6.4704, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.577155, middle: 0.695693, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "aw":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: -3.40514, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: 1.69235, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 6.86062, middle: 5.928, offset: 3.26665, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 5.80737, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 10.855, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, offset: -2.73632, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, offset: 2.71045, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 1.8692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: -3.41887, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: 1.80753, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, offset: -3.41615, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, offset: 0.815876, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: -3.23887, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: 1.36748, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: -3.23887, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: 1.36748, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 7.272, middle: 6.648, offset: 3.56796, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.928, middle: 11.8186, offset: 6.34304, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 23.3199, middle: 16.9959, offset: 11.766, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.50257, middle: 1.6184, offset: -3.36561, time: 0.435, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: 1.4281, time: 0.457, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.0185, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: -3.40514, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: 1.69235, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: -3.23887, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: 1.36748, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: -3.40514, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: 1.69235, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.23468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, offset: 3.6949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.52368, middle: 6.4, offset: 6.5687, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 19.4774, middle: 15.4999, offset: 12.4119, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.19, middle: 1.1666, offset: -2.59514, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: 1.55235, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: 1.03468, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 6.87575, middle: 6.0, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: -3.23887, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: 1.36748, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: 1.2685, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: -3.41887, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: 1.80753, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 6.86062, middle: 5.928, offset: 3.26665, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 5.80737, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 10.855, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, offset: -2.73632, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, offset: 1.17045, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.9692, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: -3.41887, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: 1.80753, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, offset: -3.41615, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, offset: 0.815876, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, offset: 0.964275, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.41382, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 6.06902, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "anger.opening"}
      LW: {apex: -2.228, middle: -2.4766, offset: -3.59615, time: 0.32, rule: "anger.width"}
      UP: {apex: 0.158281, middle: 0.322103, offset: 2.00588, time: 0.72, rule: "anger.width"}
      LP: {apex: 0.136318, middle: 0.4035, offset: 1.46428, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: -3.41887, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: 1.80753, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 6.49826, middle: 5.448, offset: 2.83416, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 5.03851, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: -3.41887, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: 1.80753, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: 1.18705, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "ax":
    "b":
      ULH: {apex: 1.31097, middle: 1.02, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.33062, middle: 1.81334, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.28929, middle: 2.13996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.7, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 1.57482, middle: 1.56648, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.79967, middle: 2.78486, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.17754, middle: 6.04996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.667, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 2.196, middle: 2.172, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.904, middle: 3.86134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.68196, middle: 7.61396, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.35, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.7, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 1.31097, middle: 1.02, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.33062, middle: 1.81334, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.28929, middle: 2.13996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.7, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 1.55097, middle: 1.26, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.75728, middle: 2.24, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.62929, middle: 4.51996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.7, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 1.55097, middle: 1.26, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.75728, middle: 2.24, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.96929, middle: 2.81996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.7, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 1.99814, middle: 1.932, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.55226, middle: 3.43466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.667, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 1.57482, middle: 1.56648, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.79967, middle: 2.78486, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.17754, middle: 6.04996, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.667, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 1.64438, middle: 1.452, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.92334, middle: 2.58134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.667, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 1.8082, middle: 1.68, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 3.21458, middle: 2.98666, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "anger.opening"}
      LW: {apex: 0.2, middle: 0.2, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.1, middle: -0.1, time: 0.667, rule: "anger.width"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "axr":
    "b":
      ULH: {apex: 1.799, middle: 1.4868, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.19822, middle: 2.6432, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.23062, middle: 4.76904, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.26493, middle: 2.20534, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 4.02654, middle: 3.9206, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 7.51794, middle: 7.11334, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.670237, middle: 0.9299, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.164077, middle: -0.150899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 2.83714, middle: 2.80728, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.04381, middle: 4.99072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.77823, middle: 9.74321, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.94266, middle: 2.0234, time: 0.45, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 1.799, middle: 1.4868, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.19822, middle: 2.6432, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.23062, middle: 4.76904, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 1.967, middle: 1.6548, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.49689, middle: 2.94186, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.46862, middle: 6.43504, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.051, middle: 1.6548, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.64622, middle: 2.94186, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.82562, middle: 5.24504, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.43656, middle: 1.3106, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.04738, middle: 0.153601, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.63433, middle: 2.5788, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.68325, middle: 4.58454, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.26493, middle: 2.20534, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 4.02654, middle: 3.9206, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 7.51794, middle: 7.11334, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.670237, middle: 0.9299, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.164077, middle: -0.150899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 1.93446, middle: 1.7136, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.43903, middle: 3.0464, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.50532, middle: -2.1616, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.747831, middle: 0.883001, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.21934, middle: 2.0706, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.9455, middle: 3.68106, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ay":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: 2.04953, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: -0.594442, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 6.86062, middle: 5.928, offset: 4.60698, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 8.19016, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 16.3616, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, offset: -1.08887, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, offset: 0.04521, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: 2.12447, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: -1.15099, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "f":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, offset: 2.28788, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, offset: -1.19403, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: 2.50041, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: -1.15099, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: 2.50041, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: -1.15099, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 7.272, middle: 6.648, offset: 5.23323, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.928, middle: 11.8186, offset: 9.30352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 23.3199, middle: 16.9959, offset: 17.1298, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.50257, middle: 1.6184, offset: 2.59041, time: 0.435, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: -1.15099, time: 0.457, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: 2.04953, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: -0.594442, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: 2.50041, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: -1.15099, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, offset: 2.04953, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: -0.594442, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.247538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, offset: 4.11444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.52368, middle: 6.4, offset: 7.31455, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 19.4774, middle: 15.4999, offset: 14.2753, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.19, middle: 1.1666, offset: 1.86047, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, offset: -0.797442, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, offset: -0.312538, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 6.87575, middle: 6.0, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, offset: 2.50041, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, offset: -1.15099, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, offset: -0.692533, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: 2.12447, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: -1.15099, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "sh":
      ULH: {apex: 6.86062, middle: 5.928, offset: 4.60698, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, offset: 8.19016, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 16.3616, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, offset: -1.08887, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, offset: 0.04521, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, offset: 0.103073, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: 2.12447, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: -1.15099, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "v":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, offset: 2.28788, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, offset: -1.19403, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, offset: -0.997252, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, offset: 3.98807, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, offset: 7.08991, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "anger.opening"}
      LW: {apex: -2.228, middle: -2.4766, offset: -1.52788, time: 0.32, rule: "anger.width"}
      UP: {apex: 0.158281, middle: 0.322103, offset: 0.065974, time: 0.72, rule: "anger.width"}
      LP: {apex: 0.136318, middle: 0.4035, offset: 0.402748, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: 2.12447, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: -1.15099, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "z":
      ULH: {apex: 6.49826, middle: 5.448, offset: 4.21659, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, offset: 7.49616, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, offset: 1.22447, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, offset: -1.15099, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
  "eh":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 6.25262, middle: 5.484, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 20.2249, middle: 15.7039, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.04649, middle: 2.1584, time: 0.36, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.73576, middle: 3.588, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 8.41912, middle: 6.37866, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 16.8764, middle: 14.4799, time: 0.75, rule: "anger.opening"}
      LW: {apex: 1.52523, middle: 1.4456, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.523807, middle: -0.430399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.87794, middle: -2.0716, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.112127, middle: 0.350101, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "er":
    "b":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.670237, middle: 0.9299, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.164077, middle: -0.150899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.05306, middle: 4.0104, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.20544, middle: 7.1296, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9689, middle: 13.9189, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.94266, middle: 2.0234, time: 0.45, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.81, middle: 2.364, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.99555, middle: 4.20266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.6695, middle: 9.19292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.096378, middle: 0.101101, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.93, middle: 2.364, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.20889, middle: 4.20266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.1795, middle: 7.49292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.43656, middle: 1.3106, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.04738, middle: 0.153601, time: 0.143, rule: "anger.width"}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.145275, middle: -0.122898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.670237, middle: 0.9299, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.164077, middle: -0.150899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.50532, middle: -2.1616, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.747831, middle: 0.883001, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.212402, middle: -0.147399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ey":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, offset: 2.04953, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, offset: -0.594442, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 5.7338, middle: 5.172, offset: 4.60698, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, offset: 8.19016, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, offset: 16.3616, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, offset: -1.08887, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, offset: 0.04521, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "d":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, offset: 2.12447, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, offset: -1.15099, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "f":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, offset: 2.28788, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, offset: -1.19403, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, offset: 2.50041, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, offset: -1.15099, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "k":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, offset: 2.50041, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, offset: -1.15099, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "l":
      ULH: {apex: 6.25262, middle: 5.484, offset: 5.23323, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, offset: 9.30352, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 20.2249, middle: 15.7039, offset: 17.1298, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.04649, middle: 2.1584, offset: 2.59041, time: 0.36, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, offset: -1.15099, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "m":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, offset: 2.04953, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, offset: -0.594442, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, offset: 2.50041, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, offset: -1.15099, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "p":
      ULH: {apex: 4.25576, middle: 3.708, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, offset: 2.04953, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, offset: -0.594442, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, offset: -0.247538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 4.73576, middle: 3.588, offset: 4.11444, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 8.41912, middle: 6.37866, offset: 7.31455, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 16.8764, middle: 14.4799, offset: 14.2753, time: 0.75, rule: "anger.opening"}
      LW: {apex: 1.52523, middle: 1.4456, offset: 1.86047, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.523807, middle: -0.430399, offset: -0.797442, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.218603, middle: -0.227499, offset: -0.312538, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 5.48011, middle: 4.992, offset: 4.08447, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, offset: 7.26129, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, offset: 2.50041, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, offset: -1.15099, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, offset: -0.692533, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.52}
    "s":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, offset: 2.12447, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, offset: -1.15099, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "sh":
      ULH: {apex: 5.7338, middle: 5.172, offset: 4.60698, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, offset: 8.19016, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, offset: 16.3616, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, offset: -1.08887, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, offset: 0.04521, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, offset: 0.103073, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, offset: 2.12447, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, offset: -1.15099, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "v":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, offset: 2.28788, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, offset: -1.19403, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, offset: -0.997252, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, offset: 3.98807, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, offset: 7.08991, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.87794, middle: -2.0716, offset: -1.52788, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.112127, middle: 0.350101, offset: 0.065974, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.269533, middle: 0.548498, offset: 0.402748, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, offset: 2.12447, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, offset: -1.15099, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "z":
      ULH: {apex: 5.35742, middle: 4.74, offset: 4.21659, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, offset: 7.49616, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, offset: 1.22447, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, offset: -1.15099, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, offset: -0.692533, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
  "ih":
    "b":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.53705, middle: 1.64432, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.65728, middle: 2.5344, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 4.72405, middle: 4.5056, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.615096, middle: -0.86128, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.258441, middle: 0.516699, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.58227, middle: 1.47008, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.73329, middle: 1.80272, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.04963, middle: -1.1129, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.96154, middle: 2.01872, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.96154, middle: 2.01872, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 2.9713, middle: 2.94144, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.2823, middle: 5.22923, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.5739, middle: 12.6099, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.03354, middle: 2.09072, time: 0.45, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.53705, middle: 1.64432, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.96154, middle: 2.01872, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.01445, middle: 1.7664, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.58124, middle: 3.14027, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.53705, middle: 1.64432, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.20645, middle: 1.7664, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.92258, middle: 3.14027, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.4203, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.45495, middle: 1.41968, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.702771, middle: -0.5669, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.82429, middle: 2.8032, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.02095, middle: 4.98347, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.96154, middle: 2.01872, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.58227, middle: 1.47008, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.65728, middle: 2.5344, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 4.72405, middle: 4.5056, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.615096, middle: -0.86128, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.258441, middle: 0.516699, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.58227, middle: 1.47008, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.73329, middle: 1.80272, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.04963, middle: -1.1129, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 1.79061, middle: 1.5936, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.1833, middle: 2.83307, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.90129, middle: -1.65328, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.210373, middle: 0.287101, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.58227, middle: 1.47008, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.17966, middle: 2.0448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 3.87496, middle: 3.6352, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.58227, middle: 1.47008, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "iy":
    "b":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.04953, middle: 2.1854, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.594442, middle: -0.657899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.08887, middle: -1.5766, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.04521, middle: 0.245103, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.28788, middle: 2.3834, time: 0.25, rule: "anger.width"}
      UP: {apex: -1.19403, middle: -1.2319, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 5.23323, middle: 4.32, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 9.30352, middle: 7.68, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 17.1298, middle: 14.4119, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.59041, middle: 2.6984, time: 0.36, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.04953, middle: 2.1854, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.594442, middle: -0.657899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.04953, middle: 2.1854, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.594442, middle: -0.657899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.11444, middle: 3.576, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 7.31455, middle: 6.35734, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 14.2753, middle: 13.4599, time: 0.75, rule: "anger.opening"}
      LW: {apex: 1.86047, middle: 1.7246, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.797442, middle: -0.636899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.08887, middle: -1.5766, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.04521, middle: 0.245103, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.28788, middle: 2.3834, time: 0.25, rule: "anger.width"}
      UP: {apex: -1.19403, middle: -1.2319, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.52788, middle: -1.6666, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.065974, middle: 0.378099, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.22447, middle: 1.0334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ow":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: -3.40514, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: 1.69235, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 3.26665, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 5.80737, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 10.855, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, offset: -2.73632, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.46433, middle: 1.3686, offset: 2.71045, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.04387, middle: 1.1285, offset: 1.8692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: -3.41887, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: 1.80753, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, offset: -3.41615, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, offset: 0.815876, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: -3.23887, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: 1.36748, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: -3.23887, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: 1.36748, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 5.41998, middle: 4.956, offset: 3.56796, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, offset: 6.34304, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 17.543, middle: 13.2559, offset: 11.766, time: 0.286, rule: "anger.opening"}
      LW: {apex: -0.93152, middle: -0.9241, offset: -3.36561, time: 0.486, rule: "anger.width"}
      UP: {apex: 0.532679, middle: 0.539102, offset: 1.4281, time: 0.714, rule: "anger.width"}
      LP: {apex: 0.457056, middle: 0.455997, offset: 1.0185, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: -3.40514, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: 1.69235, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: -3.23887, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: 1.36748, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, offset: 2.4949, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 4.43537, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: -3.40514, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: 1.69235, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: 1.23468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, offset: 3.6949, time: 0.364, rule: "anger.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, offset: 6.5687, time: 0.364, rule: "anger.opening"}
      JAW: {apex: 15.9446, middle: 12.9159, offset: 12.4119, time: 0.364, rule: "anger.opening"}
      LW: {apex: -0.702569, middle: -0.61, offset: -2.59514, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.65109, middle: 0.5146, offset: 1.55235, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.455003, middle: 0.397501, offset: 1.03468, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 5.1361, middle: 3.978, offset: 3.39644, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 6.03811, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: -3.23887, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: 1.36748, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: 1.2685, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: -3.41887, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: 1.80753, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 3.26665, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 5.80737, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 10.855, time: 0.588, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, offset: -2.73632, time: 0.294, rule: "anger.width"}
      UP: {apex: 0.694333, middle: 1.0536, offset: 1.17045, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.9692, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: -3.41887, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: 1.80753, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, offset: -3.41615, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, offset: 0.815876, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: 0.964275, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.41382, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 6.06902, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, offset: -3.59615, time: 0.45, rule: "anger.width"}
      UP: {apex: 1.08208, middle: 1.2251, offset: 2.00588, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.800296, middle: 0.973499, offset: 1.46428, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: -3.41887, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: 1.80753, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, offset: 2.83416, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 5.03851, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: -3.41887, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: 1.80753, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: 1.18705, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "oy":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: 2.04953, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: -0.594442, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "ch":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 4.60698, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 8.19016, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 16.3616, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, offset: -1.08887, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.46433, middle: 1.3686, offset: 0.04521, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.04387, middle: 1.1285, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: 2.12447, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: -1.15099, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "f":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, offset: 2.28788, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, offset: -1.19403, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "g":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: 2.50041, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: -1.15099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: 2.50041, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: -1.15099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "l":
      ULH: {apex: 5.41998, middle: 4.956, offset: 5.23323, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, offset: 9.30352, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 17.543, middle: 13.2559, offset: 17.1298, time: 0.286, rule: "anger.opening"}
      LW: {apex: -0.93152, middle: -0.9241, offset: 2.59041, time: 0.486, rule: "anger.width"}
      UP: {apex: 0.532679, middle: 0.539102, offset: -1.15099, time: 0.714, rule: "anger.width"}
      LP: {apex: 0.457056, middle: 0.455997, offset: -0.692533, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.514}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: 2.04953, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: -0.594442, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: 2.50041, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: -1.15099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, offset: 3.63444, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, offset: 6.46122, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, offset: 2.04953, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, offset: -0.594442, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, offset: -0.247538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, offset: 4.11444, time: 0.364, rule: "anger.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, offset: 7.31455, time: 0.364, rule: "anger.opening"}
      JAW: {apex: 15.9446, middle: 12.9159, offset: 14.2753, time: 0.364, rule: "anger.opening"}
      LW: {apex: -0.702569, middle: -0.61, offset: 1.86047, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.65109, middle: 0.5146, offset: -0.797442, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.455003, middle: 0.397501, offset: -0.312538, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "r":
      ULH: {apex: 5.1361, middle: 3.978, offset: 4.08447, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, offset: 7.26129, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, offset: 2.50041, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, offset: -1.15099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, offset: -0.692533, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: 2.12447, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: -1.15099, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "sh":
      ULH: {apex: 5.06364, middle: 4.0788, offset: 4.60698, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, offset: 8.19016, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 16.3616, time: 0.588, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, offset: -1.08887, time: 0.294, rule: "anger.width"}
      UP: {apex: 0.694333, middle: 1.0536, offset: 0.04521, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.593874, middle: 0.803497, offset: 0.103073, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: 2.12447, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: -1.15099, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, offset: 2.28788, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, offset: -1.19403, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, offset: -0.997252, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, offset: 3.98807, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, offset: 7.08991, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, offset: -1.52788, time: 0.45, rule: "anger.width"}
      UP: {apex: 1.08208, middle: 1.2251, offset: 0.065974, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.800296, middle: 0.973499, offset: 0.402748, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.5}
    "y":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: 2.12447, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: -1.15099, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, offset: 4.21659, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, offset: 7.49616, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, offset: 1.22447, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, offset: -1.15099, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, offset: -0.692533, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, offset: 1.0, time: 0.515}
  "uh":
    "b":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.47291, middle: -1.5208, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.70356, middle: 0.71655, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.02125, middle: -1.2508, time: 0.75, rule: "anger.width"}
      UP: {apex: 1.13704, middle: 1.17155, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.76555, middle: 0.78305, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "anger.opening"}
      LW: {apex: -1.43165, middle: -1.5658, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.324021, middle: 0.38405, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.665095, middle: 0.53455, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.665095, middle: 0.53455, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.08755, middle: 3.072, time: 0.267, rule: "anger.opening"}
      LLH: {apex: 5.48898, middle: 5.46134, time: 0.267, rule: "anger.opening"}
      JAW: {apex: 9.12569, middle: 8.94472, time: 0.4, rule: "anger.opening"}
      LW: {apex: -1.49853, middle: -1.5883, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.630095, middle: 0.63955, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.47291, middle: -1.5208, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.70356, middle: 0.71655, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.665095, middle: 0.53455, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.47291, middle: -1.5208, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.70356, middle: 0.71655, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.625, rule: "anger.opening"}
      LW: {apex: -0.97791, middle: -0.8458, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.59856, middle: 0.54155, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.665095, middle: 0.53455, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.76555, middle: 0.78305, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.02125, middle: -1.2508, time: 0.75, rule: "anger.width"}
      UP: {apex: 1.24204, middle: 1.10155, time: 0.5, rule: "anger.width"}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.76555, middle: 0.78305, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "anger.opening"}
      LW: {apex: -1.43165, middle: -1.5658, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.324021, middle: 0.38405, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.733, rule: "anger.opening"}
      LW: {apex: -1.65665, middle: -1.7008, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.91902, middle: 0.97905, time: 0.533, rule: "anger.width"}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "y":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.76555, middle: 0.78305, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -1.2283, middle: -1.3633, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.76555, middle: 0.78305, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "uw":
    "b":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.40514, middle: -3.5566, time: 0.705, rule: "anger.width"}
      UP: {apex: 1.69235, middle: 1.7431, time: 0.614, rule: "anger.width"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.235, rule: "anger.opening"}
      LW: {apex: -2.73632, middle: -3.1066, time: 0.294, rule: "anger.width"}
      UP: {apex: 2.71045, middle: 2.7931, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "anger.opening"}
      LW: {apex: -3.41615, middle: -3.5566, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.815876, middle: 0.9381, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 3.56796, middle: 3.264, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 6.34304, middle: 5.80266, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 11.766, middle: 9.51592, time: 0.286, rule: "anger.opening"}
      LW: {apex: -3.36561, middle: -3.4666, time: 0.486, rule: "anger.width"}
      UP: {apex: 1.4281, middle: 1.4631, time: 0.714, rule: "anger.width"}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.40514, middle: -3.5566, time: 0.705, rule: "anger.width"}
      UP: {apex: 1.69235, middle: 1.7431, time: 0.614, rule: "anger.width"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.40514, middle: -3.5566, time: 0.705, rule: "anger.width"}
      UP: {apex: 1.69235, middle: 1.7431, time: 0.614, rule: "anger.width"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.6949, middle: 3.396, time: 0.364, rule: "anger.opening"}
      LLH: {apex: 6.5687, middle: 6.03734, time: 0.364, rule: "anger.opening"}
      JAW: {apex: 12.4119, middle: 10.3319, time: 0.364, rule: "anger.opening"}
      LW: {apex: -2.59514, middle: -2.3866, time: 0.705, rule: "anger.width"}
      UP: {apex: 1.55235, middle: 1.2531, time: 0.614, rule: "anger.width"}
      LP: {apex: 1.03468, middle: 0.8685, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.588, rule: "anger.opening"}
      LW: {apex: -2.73632, middle: -3.1066, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.17045, middle: 2.1631, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "anger.opening"}
      LW: {apex: -3.41615, middle: -3.5566, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.815876, middle: 0.9381, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.2, rule: "anger.opening"}
      LW: {apex: -3.59615, middle: -3.7366, time: 0.45, rule: "anger.width"}
      UP: {apex: 2.00588, middle: 2.1281, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.78392, time: 0.533, rule: "anger.opening"}
      LW: {apex: 1.8056, time: 0.6, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.467, rule: "anger.width"}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.855997, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.50789, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.96877, time: 0.625, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.375, rule: "anger.width"}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "eh":
      ULH: {apex: -1.29512, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.47841, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.10049, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.357, rule: "anger.width"}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.24024, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.17291, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.39538, time: 0.786, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.357, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.361993, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.23187, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.625, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.375, rule: "anger.width"}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
  "ch":
    "aa":
      ULH: {apex: 1.93638, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.73436, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.86918, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.37758, time: 0.45, rule: "anger.width"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 1.99418, time: 0.4, rule: "anger.opening"}
      LLH: {apex: 3.54521, time: 0.4, rule: "anger.opening"}
      JAW: {apex: 5.97944, time: 0.4, rule: "anger.opening"}
      LW: {apex: -2.62289, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.18368, time: 0.4, rule: "anger.width"}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.04233, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 3.6308, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 6.37924, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.90761, time: 0.571, rule: "anger.width"}
      UP: {apex: 1.08957, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.14827, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 3.81915, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 6.02411, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.94604, time: 0.571, rule: "anger.width"}
      UP: {apex: 0.801559, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.05198, time: 0.4, rule: "anger.opening"}
      LLH: {apex: 3.64797, time: 0.4, rule: "anger.opening"}
      JAW: {apex: 5.22451, time: 0.4, rule: "anger.opening"}
      LW: {apex: -3.3766, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.98979, time: 0.4, rule: "anger.width"}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.09453, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.412, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.824, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.647, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "f":
    "aa":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "g":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "k":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "l":
    "aa":
      ULH: {apex: 4.656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.6988, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.3, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.83533, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 6.81837, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 12.8819, time: 0.556, rule: "anger.opening"}
      LW: {apex: -0.91592, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.504689, time: 0.833, rule: "anger.width"}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 4.17228, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 14.2079, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.2256, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "iy":
      ULH: {apex: 3.68856, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 6.55744, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 13.0519, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.7524, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "uw":
      ULH: {apex: 3.01466, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 5.3594, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 10.3999, time: 0.556, rule: "anger.opening"}
      LW: {apex: -3.53063, time: 0.556, rule: "anger.width"}
      UP: {apex: 1.51577, time: 0.833, rule: "anger.width"}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.97866, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.390218, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.817093, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.5567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.523738, time: 0.688, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.18388, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.16358, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.942798, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.13723, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.34851, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.49538, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.403656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.13474, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.43769, time: 0.688, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 3.0042, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.425436, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.6, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -1.01083, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.201, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.153082, time: 0.875, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.75, rule: "anger.width"}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.40347, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.50686, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.960406, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.31356, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.00954, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.49538, time: 0.786, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.528283, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.3978, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.731599, time: 0.875, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.75, rule: "anger.width"}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
  "r":
    "aa":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.293613, time: 0.375, rule: "anger.width"}
      LP: {apex: 0.259594, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -1.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09469, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.879409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 2.92186, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.75, rule: "anger.opening"}
      LW: {apex: 1.0906, time: 0.875, rule: "anger.width"}
      UP: {apex: -0.17849, time: 0.875, rule: "anger.width"}
      LP: {apex: -0.064156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "iy":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.65059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.387905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -4.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.89577, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.49923, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "s":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.09453, time: 0.35, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.35, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.7, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "sh":
    "aa":
      ULH: {apex: 1.93638, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.73436, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.86918, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.37758, time: 0.45, rule: "anger.width"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 1.99418, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.54521, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.97944, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.62289, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.83368, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 1.92219, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.41724, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.0725, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.90761, time: 0.571, rule: "anger.width"}
      UP: {apex: 1.16731, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.90801, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.39202, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.41063, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.94604, time: 0.571, rule: "anger.width"}
      UP: {apex: 0.95704, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.05198, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.64797, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22451, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.3766, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.28979, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "aa":
      ULH: {apex: 2.45197, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.35905, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.03899, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.33453, time: 0.438, rule: "anger.opening"}
      LLH: {apex: 4.15028, time: 0.438, rule: "anger.opening"}
      JAW: {apex: 7.71408, time: 0.438, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.875, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.688, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 1.95421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.47415, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.85436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.12577, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "v":
    "aa":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "w":
    "aa":
      ULH: {apex: 1.8903, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.36054, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.13624, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.10515, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.604983, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 1.47862, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 2.62864, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.61852, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.52057, time: 0.733, rule: "anger.width"}
      UP: {apex: 1.38709, time: 0.667, rule: "anger.width"}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 1.46486, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.60419, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.66033, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.8462, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.544041, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.03942, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 1.84786, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.18441, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.58724, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.4831, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.06692, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.89675, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.10079, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.93599, time: 0.733, rule: "anger.width"}
      UP: {apex: 2.16921, time: 0.667, rule: "anger.width"}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
  "y":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.05873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.09453, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.412, rule: "anger.opening"}
      LW: {apex: -0.47443, time: 0.824, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.647, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.39559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.73246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.00758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "z":
    "aa":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.09453, time: 0.35, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.35, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.7, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
