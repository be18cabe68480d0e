# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (sadness), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/en/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang en: rules sadness.amplitude, sadness.corners"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: sadness
vowels:
  "aa":
    "b":
      ULH: {apex: 4.66371, middle: 3.9015, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.29107, middle: 6.936, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 6.56047, middle: 5.66865, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 11.663, middle: 10.0776, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 19.4267, middle: 17.4995, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 6.21397, middle: 5.20965, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.047, middle: 9.2616, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 5.62531, middle: 4.42499, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 10.0005, middle: 7.86665, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 6.57494, middle: 5.7375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 11.6888, middle: 10.2, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 6.57494, middle: 5.7375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 11.6888, middle: 10.2, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 6.95385, middle: 6.35715, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.3624, middle: 11.3016, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 20.9879, middle: 15.2963, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.10257, middle: 1.2184, time: 0.435, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.457, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.457, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 4.66371, middle: 3.9015, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.29107, middle: 6.936, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 6.57494, middle: 5.7375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 11.6888, middle: 10.2, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 4.66371, middle: 3.9015, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.29107, middle: 6.936, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.0816, middle: 13.3379, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.12271, middle: 3.4425, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.10698, middle: 6.12, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.5296, middle: 13.9499, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.79, middle: 0.766599, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 6.57494, middle: 5.7375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 11.6888, middle: 10.2, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 20.3175, middle: 18.2339, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 6.21397, middle: 5.20965, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.047, middle: 9.2616, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 6.56047, middle: 5.66865, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 11.663, middle: 10.0776, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 19.4267, middle: 17.4995, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 6.21397, middle: 5.20965, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.047, middle: 9.2616, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 5.62531, middle: 4.42499, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 10.0005, middle: 7.86665, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 5.62531, middle: 4.42499, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 10.0005, middle: 7.86665, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 17.0522, middle: 14.4328, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -2.628, middle: -2.8766, time: 0.32, rule: "sadness.corners"}
      UP: {apex: 0.219539, middle: 0.358788, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: 0.11587, middle: 0.342975, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 6.21397, middle: 5.20965, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.047, middle: 9.2616, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 6.21397, middle: 5.20965, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.047, middle: 9.2616, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 19.4176, middle: 16.5203, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ae":
    "b":
      ULH: {apex: 3.06439, middle: 2.38425, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.44781, middle: 4.23866, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 3.68112, middle: 3.66165, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.54423, middle: 6.50959, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.50518, middle: -0.6816, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.154729, middle: 0.376637, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.11222, middle: 0.270722, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.25, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.22667, middle: 3.927, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.51407, middle: 6.98134, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 3.84374, middle: 3.39405, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.8333, middle: 6.03386, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.91403, middle: 1.7934, time: 0.556, rule: "sadness.corners"}
      UP: {apex: -0.15175, middle: -0.075565, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: -0.793665, middle: -0.898025, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 4.67067, middle: 4.51605, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.3034, middle: 8.02854, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 4.67067, middle: 4.51605, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.3034, middle: 8.02854, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 5.13315, middle: 5.07705, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.1256, middle: 9.0259, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.3639, middle: 15.2279, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.7934, middle: 1.8834, time: 0.35, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.06439, middle: 2.38425, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.44781, middle: 4.23866, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 4.67067, middle: 4.51605, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.3034, middle: 8.02854, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.62539, middle: 2.94525, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.44514, middle: 5.236, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.2586, middle: 9.03992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.50443, middle: 1.6566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 3.62539, middle: 2.94525, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.44514, middle: 5.236, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.9386, middle: 5.63992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.50443, middle: 1.2966, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0870986, middle: -0.0220138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.075222, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 4.67067, middle: 4.51605, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.3034, middle: 8.02854, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41443, middle: 1.5666, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.22667, middle: 3.927, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.51407, middle: 6.98134, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 3.68112, middle: 3.66165, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.54423, middle: 6.50959, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.50518, middle: -0.6816, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.154729, middle: 0.376637, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.11222, middle: 0.270722, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.22667, middle: 3.927, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.51407, middle: 6.98134, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 3.84374, middle: 3.39405, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.8333, middle: 6.03386, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.91403, middle: 1.7934, time: 0.556, rule: "sadness.corners"}
      UP: {apex: -0.15175, middle: -0.075565, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: -0.793665, middle: -0.898025, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 3.84374, middle: 3.39405, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.8333, middle: 6.03386, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43403, middle: -1.8066, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.327497, middle: 0.492065, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.183835, middle: 0.376972, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 4.22667, middle: 3.927, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.51407, middle: 6.98134, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 4.22667, middle: 3.927, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.51407, middle: 6.98134, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.61431, middle: 1.7034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ah":
    "b":
      ULH: {apex: 2.50724, middle: 1.95075, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.45731, middle: 3.468, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 9.52077, middle: 3.85193, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.704429, middle: 0.8566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 3.01183, middle: 2.99589, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.35436, middle: 5.32603, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.1196, middle: 10.8899, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.30518, middle: -1.4816, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.154729, middle: 0.376637, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.11222, middle: 0.270722, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.25, rule: "sadness.corners"}
    "d":
      ULH: {apex: 3.45818, middle: 3.213, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 6.14788, middle: 5.712, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 0.81431, middle: 0.9034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 3.14487, middle: 2.77695, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.59089, middle: 4.9368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.11403, middle: 0.9934, time: 0.556, rule: "sadness.corners"}
      UP: {apex: -0.15175, middle: -0.075565, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: -0.793665, middle: -0.898025, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 3.82145, middle: 3.69495, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.79369, middle: 6.5688, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.614429, middle: 0.766598, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 3.82145, middle: 3.69495, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.79369, middle: 6.5688, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.614429, middle: 0.766598, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 4.19985, middle: 4.15395, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 7.4664, middle: 7.3848, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.8275, middle: 13.7051, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.9934, middle: 1.0834, time: 0.35, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 2.50724, middle: 1.95075, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.45731, middle: 3.468, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 9.52077, middle: 3.85193, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.704429, middle: 0.8566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 3.82145, middle: 3.69495, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.79369, middle: 6.5688, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.614429, middle: 0.766598, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.96624, middle: 2.40975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.2733, middle: 4.284, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.1328, middle: 8.13593, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.704429, middle: 0.8566, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.122799, middle: -0.0815138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.0667225, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 2.96624, middle: 2.40975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.2733, middle: 4.284, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.7448, middle: 5.07593, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.704429, middle: 0.496598, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0870986, middle: -0.0220138, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.093766, middle: -0.075222, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 3.82145, middle: 3.69495, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.79369, middle: 6.5688, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.3617, middle: 12.6035, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.614429, middle: 0.766598, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.150851, middle: -0.117213, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: -0.0537578, middle: -0.0267771, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 3.45818, middle: 3.213, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 6.14788, middle: 5.712, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 0.81431, middle: 0.9034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 3.01183, middle: 2.99589, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.35436, middle: 5.32603, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.1196, middle: 10.8899, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.30518, middle: -1.4816, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.154729, middle: 0.376637, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.11222, middle: 0.270722, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 3.45818, middle: 3.213, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 6.14788, middle: 5.712, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 0.81431, middle: 0.9034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 3.14487, middle: 2.77695, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.59089, middle: 4.9368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.11403, middle: 0.9934, time: 0.556, rule: "sadness.corners"}
      UP: {apex: -0.15175, middle: -0.075565, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: -0.793665, middle: -0.898025, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 3.14487, middle: 2.77695, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.59089, middle: 4.9368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.9901, middle: 11.3795, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.23403, middle: -2.6066, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.327497, middle: 0.492065, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.183835, middle: 0.376972, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 3.45818, middle: 3.213, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 6.14788, middle: 5.712, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 0.81431, middle: 0.9034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 3.45818, middle: 3.213, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 6.14788, middle: 5.712, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 11.7368, middle: 11.1347, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 0.81431, middle: 0.9034, time: 0.833, rule: "sadness.corners"}
      UP: {apex: -0.264967, middle: -0.158865, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.1269, middle: -0.0692758, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ao":
    "b":
      ULH: {apex: 3.52473, middle: 3.34496, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.26619, middle: 5.9466, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.628134, middle: 0.657595, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.424578, middle: 0.467548, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 4.84211, middle: 3.90035, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 8.6082, middle: 6.93396, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 14.5981, middle: 12.2669, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.19671, middle: 1.12348, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.798561, middle: 0.863302, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.46207, middle: 3.86707, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 7.93259, middle: 6.8748, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.575582, middle: 0.676339, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.394993, middle: 0.425337, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "f":
      ULH: {apex: 4.44489, middle: 3.56654, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 7.90199, middle: 6.34052, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.251529, middle: 0.333619, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.0571482, middle: -0.154149, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 4.91139, middle: 3.80396, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.73137, middle: 6.7626, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.460813, middle: 0.408587, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.445272, middle: 0.415777, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 4.91139, middle: 3.80396, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.73137, middle: 6.7626, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.460813, middle: 0.408587, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.445272, middle: 0.415777, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 5.18286, middle: 4.73917, time: 0.371, rule: "sadness.amplitude"}
      LLH: {apex: 9.214, middle: 8.42517, time: 0.371, rule: "sadness.amplitude"}
      JAW: {apex: 15.7887, middle: 11.9303, time: 0.286, rule: "sadness.amplitude"}
      LW: {apex: -1.33152, middle: -1.3241, time: 0.486, rule: "sadness.corners"}
      UP: {apex: 0.483999, middle: 0.488913, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: 0.349647, middle: 0.348837, time: 0.714, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.52473, middle: 3.34496, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.26619, middle: 5.9466, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.628134, middle: 0.657595, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.424578, middle: 0.467548, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 4.91139, middle: 3.80396, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.73137, middle: 6.7626, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.460813, middle: 0.408587, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.445272, middle: 0.415777, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.52473, middle: 3.34496, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.26619, middle: 5.9466, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.5142, middle: 11.0123, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.628134, middle: 0.657595, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.424578, middle: 0.467548, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 4.32798, middle: 3.34496, time: 0.364, rule: "sadness.amplitude"}
      LLH: {apex: 7.69422, middle: 5.9466, time: 0.364, rule: "sadness.amplitude"}
      JAW: {apex: 14.3502, middle: 11.6243, time: 0.364, rule: "sadness.amplitude"}
      LW: {apex: -1.10257, middle: -1.01, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.574584, middle: 0.470169, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.348078, middle: 0.304088, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 4.91139, middle: 3.80396, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.73137, middle: 6.7626, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.4043, middle: 12.7871, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.460813, middle: 0.408587, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.445272, middle: 0.415777, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.46207, middle: 3.86707, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 7.93259, middle: 6.8748, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.575582, middle: 0.676339, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.394993, middle: 0.425337, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 4.84211, middle: 3.90035, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 8.6082, middle: 6.93396, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 14.5981, middle: 12.2669, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 0.607665, middle: 0.882504, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.454314, middle: 0.614675, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.46207, middle: 3.86707, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 7.93259, middle: 6.8748, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.575582, middle: 0.676339, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.394993, middle: 0.425337, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "v":
      ULH: {apex: 4.44489, middle: 3.56654, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 7.90199, middle: 6.34052, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.251529, middle: 0.333619, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.0571482, middle: -0.154149, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.44489, middle: 3.56654, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 7.90199, middle: 6.34052, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 13.4675, middle: 11.1007, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.31208, middle: -3.5066, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.90429, middle: 1.0137, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.612226, middle: 0.744727, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 4.46207, middle: 3.86707, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 7.93259, middle: 6.8748, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.575582, middle: 0.676339, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.394993, middle: 0.425337, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "z":
      ULH: {apex: 4.46207, middle: 3.86707, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 7.93259, middle: 6.8748, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 13.3523, middle: 11.6702, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.575582, middle: 0.676339, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.394993, middle: 0.425337, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
  "aw":
    "b":
      ULH: {apex: 5.18191, middle: 4.335, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: -3.80514, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: 1.5235, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: 1.04948, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 7.28941, middle: 6.2985, offset: 3.47081, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, offset: 6.17033, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 10.855, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, offset: -3.13632, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, offset: 2.38888, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, offset: 1.58882, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 3.0113, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 5.35342, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: -3.81887, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: 1.6214, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: 1.00899, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 3.62719, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 6.44834, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, offset: -3.81615, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, offset: 0.778495, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, offset: 0.819634, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 7.30549, middle: 6.375, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: -3.63887, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: 1.24736, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: 1.07822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 7.30549, middle: 6.375, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: -3.63887, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: 1.24736, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: 1.07822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 7.7265, middle: 7.0635, offset: 3.79096, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 13.736, middle: 12.5573, offset: 6.73948, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 23.3199, middle: 16.9959, offset: 11.766, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.10257, middle: 1.2184, offset: -3.76561, time: 0.435, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: 1.29889, time: 0.457, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: 0.865725, time: 0.457, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 5.18191, middle: 4.335, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: -3.80514, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: 1.5235, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: 1.04948, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 7.30549, middle: 6.375, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: -3.63887, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: 1.24736, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: 1.07822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 5.18191, middle: 4.335, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: -3.80514, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: 1.5235, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: 1.04948, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.69191, middle: 3.825, offset: 3.92583, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 10.1189, middle: 6.8, offset: 6.97925, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 19.4774, middle: 15.4999, offset: 12.4119, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.79, middle: 0.766599, offset: -2.99514, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: 1.4045, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: 0.879478, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 7.30549, middle: 6.375, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: -3.63887, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: 1.24736, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: 1.07822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 3.0113, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 5.35342, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: -3.81887, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: 1.6214, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: 1.00899, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 7.28941, middle: 6.2985, offset: 3.47081, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, offset: 6.17033, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 10.855, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, offset: -3.13632, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, offset: 1.07988, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, offset: 0.82382, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 3.0113, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 5.35342, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: -3.81887, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: 1.6214, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: 1.00899, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 3.62719, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 6.44834, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, offset: -3.81615, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, offset: 0.778495, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, offset: 0.819634, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 3.62719, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 6.44834, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 10.9808, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -2.628, middle: -2.8766, offset: -3.99615, time: 0.32, rule: "sadness.corners"}
      UP: {apex: 0.219539, middle: 0.358788, offset: 1.79, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: 0.11587, middle: 0.342975, offset: 1.24464, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 3.0113, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 5.35342, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: -3.81887, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: 1.6214, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: 1.00899, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 3.0113, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 5.35342, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 8.0968, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: -3.81887, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: 1.6214, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: 1.00899, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
  "ax":
    "b":
      ULH: {apex: 1.3929, middle: 1.08375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.47628, middle: 1.92667, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.28929, middle: 2.13996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.4, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 1.67324, middle: 1.66439, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.97465, middle: 2.95891, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.17754, middle: 6.04996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.25, rule: "sadness.corners"}
    "d":
      ULH: {apex: 1.92121, middle: 1.785, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 3.41549, middle: 3.17333, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.833, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 1.74715, middle: 1.54275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.10604, middle: 2.74267, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 2.12303, middle: 2.05275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.77427, middle: 3.64933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 2.12303, middle: 2.05275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.77427, middle: 3.64933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 2.33325, middle: 2.30775, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.148, middle: 4.10267, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.68196, middle: 7.61396, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.35, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 1.3929, middle: 1.08375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.47628, middle: 1.92667, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.28929, middle: 2.13996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.4, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 2.12303, middle: 2.05275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.77427, middle: 3.64933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 1.6479, middle: 1.33875, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.92961, middle: 2.38, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.62929, middle: 4.51996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.4, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 1.6479, middle: 1.33875, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.92961, middle: 2.38, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.96929, middle: 2.81996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.4, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 2.12303, middle: 2.05275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.77427, middle: 3.64933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.42314, middle: 7.00196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 1.92121, middle: 1.785, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 3.41549, middle: 3.17333, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.833, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 1.67324, middle: 1.66439, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.97465, middle: 2.95891, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.17754, middle: 6.04996, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.25, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.25, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 1.92121, middle: 1.785, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 3.41549, middle: 3.17333, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.833, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 1.74715, middle: 1.54275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.10604, middle: 2.74267, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 1.74715, middle: 1.54275, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.10604, middle: 2.74267, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66115, middle: 6.32196, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.722, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 1.92121, middle: 1.785, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 3.41549, middle: 3.17333, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.833, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 1.92121, middle: 1.785, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 3.41549, middle: 3.17333, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 6.52043, middle: 6.18596, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -0.2, middle: -0.2, time: 0.833, rule: "sadness.corners"}
      UP: {apex: 0.0, middle: 0.0, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.0, middle: 0.0, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "axr":
    "b":
      ULH: {apex: 1.91144, middle: 1.57973, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.39811, middle: 2.8084, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.23062, middle: 4.76904, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 2.40649, middle: 2.34317, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 4.27819, middle: 4.16564, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 7.51794, middle: 7.11334, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.26202, middle: -1.5041, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.654701, middle: 0.875415, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.404436, middle: 0.568222, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "d":
      ULH: {apex: 2.35805, middle: 2.20001, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.19209, middle: 3.91113, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 2.05536, middle: 1.8207, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.65397, middle: 3.2368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41532, middle: 1.3984, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.0544654, middle: -0.0432642, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.487723, middle: -0.592028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 2.79897, middle: 2.73997, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.97595, middle: 4.87107, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "k":
      ULH: {apex: 2.79897, middle: 2.73997, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.97595, middle: 4.87107, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "l":
      ULH: {apex: 3.01446, middle: 2.98273, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.35905, middle: 5.30264, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 9.77823, middle: 9.74321, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.54266, middle: 1.6234, time: 0.45, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 1.91144, middle: 1.57973, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.39811, middle: 2.8084, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.23062, middle: 4.76904, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 2.79897, middle: 2.73997, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.97595, middle: 4.87107, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.08994, middle: 1.75822, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.71544, middle: 3.12573, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.46862, middle: 6.43504, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 2.17919, middle: 1.75822, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.87411, middle: 3.12573, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.82562, middle: 5.24504, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.03656, middle: 0.9106, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.125273, middle: 0.215561, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.16643, middle: 0.181902, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 2.79897, middle: 2.73997, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.97595, middle: 4.87107, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 9.78486, middle: 9.44571, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "s":
      ULH: {apex: 2.35805, middle: 2.20001, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.19209, middle: 3.91113, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 2.40649, middle: 2.34317, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 4.27819, middle: 4.16564, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 7.51794, middle: 7.11334, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.26202, middle: -1.5041, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.654701, middle: 0.875415, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.404436, middle: 0.568222, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "t":
      ULH: {apex: 2.35805, middle: 2.20001, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.19209, middle: 3.91113, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 2.05536, middle: 1.8207, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.65397, middle: 3.2368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41532, middle: 1.3984, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.0544654, middle: -0.0432642, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.487723, middle: -0.592028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 2.05536, middle: 1.8207, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.65397, middle: 3.2368, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.27764, middle: 7.82734, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.90532, middle: -2.5616, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.720656, middle: 0.835551, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: 0.489777, middle: 0.640472, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 2.35805, middle: 2.20001, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.19209, middle: 3.91113, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 2.35805, middle: 2.20001, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.19209, middle: 3.91113, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 8.46185, middle: 8.12484, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ay":
    "b":
      ULH: {apex: 5.18191, middle: 4.335, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: 1.64953, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: -0.420276, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: -0.210407, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 7.28941, middle: 6.2985, offset: 4.89491, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, offset: 8.70205, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 16.3616, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, offset: -1.48887, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, offset: 0.123428, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, offset: 0.087612, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 4.48013, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 7.96467, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: 1.72447, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: -0.893342, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 4.23733, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 7.53303, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, offset: 1.88788, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, offset: -0.929926, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, offset: -0.847664, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 7.30549, middle: 6.375, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: 2.10041, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: -0.893342, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: -0.588653, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 7.30549, middle: 6.375, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: 2.10041, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: -0.893342, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: -0.588653, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 7.7265, middle: 7.0635, offset: 5.56031, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 13.736, middle: 12.5573, offset: 9.88499, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 23.3199, middle: 16.9959, offset: 17.1298, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.10257, middle: 1.2184, offset: 2.19041, time: 0.435, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: -0.893342, time: 0.457, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: -0.588653, time: 0.457, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 5.18191, middle: 4.335, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: 1.64953, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: -0.420276, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: -0.210407, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 7.30549, middle: 6.375, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: 2.10041, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: -0.893342, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: -0.588653, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 5.18191, middle: 4.335, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, offset: 1.64953, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: -0.420276, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: -0.210407, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.69191, middle: 3.825, offset: 4.37159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 10.1189, middle: 6.8, offset: 7.77171, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 19.4774, middle: 15.4999, offset: 14.2753, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.79, middle: 0.766599, offset: 1.46047, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, offset: -0.592826, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, offset: -0.265657, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 7.30549, middle: 6.375, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, offset: 2.10041, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, offset: -0.893342, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, offset: -0.588653, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 4.48013, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 7.96467, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: 1.72447, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: -0.893342, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 7.28941, middle: 6.2985, offset: 4.89491, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, offset: 8.70205, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, offset: 16.3616, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, offset: -1.48887, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, offset: 0.123428, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, offset: 0.087612, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 4.48013, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 7.96467, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: 1.72447, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: -0.893342, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 4.23733, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 7.53303, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, offset: 1.88788, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, offset: -0.929926, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, offset: -0.847664, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 6.25034, middle: 4.91665, offset: 4.23733, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, offset: 7.53303, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, offset: 13.3238, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -2.628, middle: -2.8766, offset: -1.92788, time: 0.32, rule: "sadness.corners"}
      UP: {apex: 0.219539, middle: 0.358788, offset: 0.141078, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: 0.11587, middle: 0.342975, offset: 0.342336, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 4.48013, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 7.96467, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: 1.72447, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: -0.893342, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 6.90441, middle: 5.7885, offset: 4.48013, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, offset: 7.96467, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, offset: 14.4794, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, offset: 0.82447, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, offset: -0.893342, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
  "eh":
    "b":
      ULH: {apex: 4.52175, middle: 3.93975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 6.09216, middle: 5.49525, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "f":
      ULH: {apex: 5.24384, middle: 3.63133, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.56494, middle: 1.5784, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.57473, middle: -0.551562, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.897149, middle: -1.08502, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "k":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "l":
      ULH: {apex: 6.6434, middle: 5.82675, time: 0.42, rule: "sadness.amplitude"}
      LLH: {apex: 11.8105, middle: 10.3587, time: 0.42, rule: "sadness.amplitude"}
      JAW: {apex: 20.2249, middle: 15.7039, time: 0.42, rule: "sadness.amplitude"}
      LW: {apex: 1.64649, middle: 1.7584, time: 0.36, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 4.52175, middle: 3.93975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "p":
      ULH: {apex: 4.52175, middle: 3.93975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.03174, middle: 3.81225, time: 0.75, rule: "sadness.amplitude"}
      LLH: {apex: 8.94531, middle: 6.77733, time: 0.75, rule: "sadness.amplitude"}
      JAW: {apex: 16.8764, middle: 14.4799, time: 0.75, rule: "sadness.amplitude"}
      LW: {apex: 1.12523, middle: 1.0456, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.360236, middle: -0.280839, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.185813, middle: -0.193374, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "s":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 6.09216, middle: 5.49525, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "v":
      ULH: {apex: 5.24384, middle: 3.63133, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.56494, middle: 1.5784, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.57473, middle: -0.551562, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.897149, middle: -1.08502, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 5.24384, middle: 3.63133, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -2.27794, middle: -2.4716, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.180308, middle: 0.382586, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.229103, middle: 0.466223, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "z":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 0.91852, middle: 0.8809, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
  "er":
    "b":
      ULH: {apex: 2.73062, middle: 2.25675, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.85444, middle: 4.012, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 3.43783, middle: 3.34739, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 6.11171, middle: 5.95091, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.26202, middle: -1.5041, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.654701, middle: 0.875415, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.404436, middle: 0.568222, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "d":
      ULH: {apex: 3.36864, middle: 3.14287, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.9887, middle: 5.58733, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 2.93623, middle: 2.601, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.21996, middle: 4.624, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41532, middle: 1.3984, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.0544654, middle: -0.0432642, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.487723, middle: -0.592028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 3.99853, middle: 3.91425, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 7.1085, middle: 6.95867, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "k":
      ULH: {apex: 3.99853, middle: 3.91425, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 7.1085, middle: 6.95867, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "l":
      ULH: {apex: 4.30637, middle: 4.26105, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 7.65578, middle: 7.5752, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9689, middle: 13.9189, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.54266, middle: 1.6234, time: 0.45, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 2.73062, middle: 2.25675, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.85444, middle: 4.012, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 3.99853, middle: 3.91425, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 7.1085, middle: 6.95867, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.98563, middle: 2.51175, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.30777, middle: 4.46533, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.6695, middle: 9.19292, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.08787, middle: 1.231, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.166921, middle: 0.170936, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.122304, middle: 0.108377, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 3.11313, middle: 2.51175, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.53444, middle: 4.46533, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.1795, middle: 7.49292, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.03656, middle: 0.9106, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.125273, middle: 0.215561, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: 0.16643, middle: 0.181902, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 3.99853, middle: 3.91425, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 7.1085, middle: 6.95867, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.30818, middle: 1.42, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0384838, middle: -0.0194633, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.0325856, middle: -0.0055267, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "s":
      ULH: {apex: 3.36864, middle: 3.14287, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.9887, middle: 5.58733, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 3.43783, middle: 3.34739, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 6.11171, middle: 5.95091, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.26202, middle: -1.5041, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.654701, middle: 0.875415, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.404436, middle: 0.568222, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "t":
      ULH: {apex: 3.36864, middle: 3.14287, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.9887, middle: 5.58733, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 2.93623, middle: 2.601, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.21996, middle: 4.624, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.41532, middle: 1.3984, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.0544654, middle: -0.0432642, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.487723, middle: -0.592028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 2.93623, middle: 2.601, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.21996, middle: 4.624, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.90532, middle: -2.5616, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.720656, middle: 0.835551, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: 0.489777, middle: 0.640472, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 3.36864, middle: 3.14287, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.9887, middle: 5.58733, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 3.36864, middle: 3.14287, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.9887, middle: 5.58733, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.17108, middle: 1.1455, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.0955417, middle: -0.0402891, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.0691569, middle: -0.0267767, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ey":
    "b":
      ULH: {apex: 4.52175, middle: 3.93975, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, offset: 1.64953, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, offset: -0.420276, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, offset: -0.210407, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 6.09216, middle: 5.49525, offset: 4.89491, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, offset: 8.70205, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, offset: 16.3616, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, offset: -1.48887, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, offset: 0.123428, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, offset: 0.087612, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 5.69226, middle: 5.03625, offset: 4.48013, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, offset: 7.96467, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, offset: 1.72447, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, offset: -0.893342, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, offset: -0.588653, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "f":
      ULH: {apex: 5.24384, middle: 3.63133, offset: 4.23733, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, offset: 7.53303, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.56494, middle: 1.5784, offset: 1.88788, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.57473, middle: -0.551562, offset: -0.929926, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.897149, middle: -1.08502, offset: -0.847664, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 5.82262, middle: 5.304, offset: 4.33975, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, offset: 7.71512, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, offset: 2.10041, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, offset: -0.893342, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, offset: -0.588653, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.52, rule: "sadness.corners"}
    "k":
      ULH: {apex: 5.82262, middle: 5.304, offset: 4.33975, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, offset: 7.71512, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, offset: 2.10041, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, offset: -0.893342, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, offset: -0.588653, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.52, rule: "sadness.corners"}
    "l":
      ULH: {apex: 6.6434, middle: 5.82675, offset: 5.56031, time: 0.42, rule: "sadness.amplitude"}
      LLH: {apex: 11.8105, middle: 10.3587, offset: 9.88499, time: 0.42, rule: "sadness.amplitude"}
      JAW: {apex: 20.2249, middle: 15.7039, offset: 17.1298, time: 0.42, rule: "sadness.amplitude"}
      LW: {apex: 1.64649, middle: 1.7584, offset: 2.19041, time: 0.36, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, offset: -0.893342, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, offset: -0.588653, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 4.52175, middle: 3.93975, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, offset: 1.64953, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, offset: -0.420276, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, offset: -0.210407, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 5.82262, middle: 5.304, offset: 4.33975, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, offset: 7.71512, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, offset: 2.10041, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, offset: -0.893342, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, offset: -0.588653, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.52, rule: "sadness.corners"}
    "p":
      ULH: {apex: 4.52175, middle: 3.93975, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, offset: 1.64953, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, offset: -0.420276, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, offset: -0.210407, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.03174, middle: 3.81225, offset: 4.37159, time: 0.75, rule: "sadness.amplitude"}
      LLH: {apex: 8.94531, middle: 6.77733, offset: 7.77171, time: 0.75, rule: "sadness.amplitude"}
      JAW: {apex: 16.8764, middle: 14.4799, offset: 14.2753, time: 0.75, rule: "sadness.amplitude"}
      LW: {apex: 1.12523, middle: 1.0456, offset: 1.46047, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.360236, middle: -0.280839, offset: -0.592826, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.185813, middle: -0.193374, offset: -0.265657, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 5.82262, middle: 5.304, offset: 4.33975, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, offset: 7.71512, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, offset: 14.2974, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, offset: 2.10041, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, offset: -0.893342, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, offset: -0.588653, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.52, rule: "sadness.corners"}
    "s":
      ULH: {apex: 5.69226, middle: 5.03625, offset: 4.48013, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, offset: 7.96467, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, offset: 1.72447, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, offset: -0.893342, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, offset: -0.588653, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 6.09216, middle: 5.49525, offset: 4.89491, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, offset: 8.70205, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, offset: 16.3616, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, offset: -1.48887, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, offset: 0.123428, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, offset: 0.087612, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 5.69226, middle: 5.03625, offset: 4.48013, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, offset: 7.96467, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, offset: 1.72447, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, offset: -0.893342, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, offset: -0.588653, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "v":
      ULH: {apex: 5.24384, middle: 3.63133, offset: 4.23733, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, offset: 7.53303, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.56494, middle: 1.5784, offset: 1.88788, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.57473, middle: -0.551562, offset: -0.929926, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.897149, middle: -1.08502, offset: -0.847664, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 5.24384, middle: 3.63133, offset: 4.23733, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, offset: 7.53303, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, offset: 13.3238, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -2.27794, middle: -2.4716, offset: -1.92788, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.180308, middle: 0.382586, offset: 0.141078, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.229103, middle: 0.466223, offset: 0.342336, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 5.69226, middle: 5.03625, offset: 4.48013, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, offset: 7.96467, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, offset: 1.72447, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, offset: -0.893342, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, offset: -0.588653, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "z":
      ULH: {apex: 5.69226, middle: 5.03625, offset: 4.48013, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, offset: 7.96467, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, offset: 14.4794, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 0.91852, middle: 0.8809, offset: 0.82447, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, offset: -0.893342, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, offset: -0.588653, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
  "ih":
    "b":
      ULH: {apex: 2.14035, middle: 1.8768, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.80507, middle: 3.33654, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.13705, middle: 1.24432, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.393357, middle: -0.426614, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: -0.171626, middle: -0.226525, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 2.82336, middle: 2.6928, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 5.0193, middle: 4.7872, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.0151, middle: -1.26128, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.304675, middle: 0.524194, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.186652, middle: 0.355724, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "d":
      ULH: {apex: 2.31589, middle: 2.1726, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.11714, middle: 3.8624, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.18227, middle: 1.07008, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 1.90252, middle: 1.6932, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.38226, middle: 3.01014, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.33329, middle: 1.40272, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.807182, middle: -0.860965, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.691781, middle: -0.796028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 3.00081, middle: 2.9784, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 5.33476, middle: 5.29494, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.56154, middle: 1.61872, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "k":
      ULH: {apex: 3.00081, middle: 2.9784, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 5.33476, middle: 5.29494, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.56154, middle: 1.61872, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "l":
      ULH: {apex: 3.157, middle: 3.12528, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.61244, middle: 5.55606, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.5739, middle: 12.6099, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.63354, middle: 1.69072, time: 0.45, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 2.14035, middle: 1.8768, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.80507, middle: 3.33654, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.13705, middle: 1.24432, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.393357, middle: -0.426614, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: -0.171626, middle: -0.226525, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 3.00081, middle: 2.9784, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 5.33476, middle: 5.29494, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.56154, middle: 1.61872, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.14035, middle: 1.8768, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.80507, middle: 3.33654, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.13705, middle: 1.24432, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.393357, middle: -0.426614, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: -0.171626, middle: -0.226525, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 2.34435, middle: 1.8768, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.16774, middle: 3.33654, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.4203, middle: 9.34592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.05495, middle: 1.01968, time: 0.643, rule: "sadness.corners"}
      UP: {apex: -0.512355, middle: -0.396865, time: 0.143, rule: "sadness.amplitude"}
      LP: {apex: -0.0833744, middle: -0.070975, time: 0.214, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 3.00081, middle: 2.9784, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 5.33476, middle: 5.29494, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: 1.56154, middle: 1.61872, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.733, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.733, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "s":
      ULH: {apex: 2.31589, middle: 2.1726, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.11714, middle: 3.8624, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.18227, middle: 1.07008, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 2.82336, middle: 2.6928, time: 0.667, rule: "sadness.amplitude"}
      LLH: {apex: 5.0193, middle: 4.7872, time: 0.667, rule: "sadness.amplitude"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "sadness.amplitude"}
      LW: {apex: -1.0151, middle: -1.26128, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.304675, middle: 0.524194, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: 0.186652, middle: 0.355724, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "t":
      ULH: {apex: 2.31589, middle: 2.1726, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.11714, middle: 3.8624, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.18227, middle: 1.07008, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 1.90252, middle: 1.6932, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.38226, middle: 3.01014, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.33329, middle: 1.40272, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.807182, middle: -0.860965, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: -0.691781, middle: -0.796028, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 1.90252, middle: 1.6932, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.38226, middle: 3.01014, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.30129, middle: -2.05328, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.263817, middle: 0.329036, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: 0.285719, middle: 0.393972, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 2.31589, middle: 2.1726, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.11714, middle: 3.8624, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.18227, middle: 1.07008, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 2.31589, middle: 2.1726, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.11714, middle: 3.8624, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.18227, middle: 1.07008, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.776115, middle: -0.771713, time: 0.2, rule: "sadness.amplitude"}
      LP: {apex: -0.521413, middle: -0.494277, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "iy":
    "b":
      ULH: {apex: 3.86159, middle: 3.5445, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.86505, middle: 6.30133, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.64953, middle: 1.7854, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.420276, middle: -0.474214, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.210407, middle: -0.222275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "f":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.88788, middle: 1.9834, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.929926, middle: -0.962115, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.847664, middle: -1.06803, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "k":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "l":
      ULH: {apex: 5.56031, middle: 4.59, time: 0.42, rule: "sadness.amplitude"}
      LLH: {apex: 9.88499, middle: 8.16, time: 0.42, rule: "sadness.amplitude"}
      JAW: {apex: 17.1298, middle: 14.4119, time: 0.42, rule: "sadness.amplitude"}
      LW: {apex: 2.19041, middle: 2.2984, time: 0.36, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.86159, middle: 3.5445, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.86505, middle: 6.30133, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.64953, middle: 1.7854, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.420276, middle: -0.474214, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.210407, middle: -0.222275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.86159, middle: 3.5445, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.86505, middle: 6.30133, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.64953, middle: 1.7854, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.420276, middle: -0.474214, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.210407, middle: -0.222275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 4.37159, middle: 3.7995, time: 0.75, rule: "sadness.amplitude"}
      LLH: {apex: 7.77171, middle: 6.75467, time: 0.75, rule: "sadness.amplitude"}
      JAW: {apex: 14.2753, middle: 13.4599, time: 0.75, rule: "sadness.amplitude"}
      LW: {apex: 1.46047, middle: 1.3246, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.592826, middle: -0.456364, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.265657, middle: -0.324275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "v":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.88788, middle: 1.9834, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.929926, middle: -0.962115, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.847664, middle: -1.06803, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -1.92788, middle: -2.0666, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.141078, middle: 0.406384, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.342336, middle: 0.589472, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "z":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 0.82447, middle: 0.6334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
  "ow":
    "b":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: -3.80514, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: 1.5235, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: 1.04948, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 5.38012, middle: 4.33372, offset: 3.47081, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, offset: 6.17033, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 10.855, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, offset: -3.13632, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.32968, middle: 1.24831, offset: 2.38888, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.88729, middle: 0.959225, offset: 1.58882, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 3.0113, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 5.35342, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: -3.81887, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: 1.6214, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: 1.00899, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "f":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 3.62719, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 6.44834, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, offset: -3.81615, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.279477, middle: 0.370688, offset: 0.778495, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.063498, middle: -0.171277, offset: 0.819634, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: -3.63887, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: 1.24736, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: 1.07822, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: -3.63887, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: 1.24736, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: 1.07822, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 5.75873, middle: 5.26575, offset: 3.79096, time: 0.371, rule: "sadness.amplitude"}
      LLH: {apex: 10.2377, middle: 9.3613, offset: 6.73948, time: 0.371, rule: "sadness.amplitude"}
      JAW: {apex: 17.543, middle: 13.2559, offset: 11.766, time: 0.286, rule: "sadness.amplitude"}
      LW: {apex: -1.33152, middle: -1.3241, offset: -3.76561, time: 0.486, rule: "sadness.corners"}
      UP: {apex: 0.537777, middle: 0.543237, offset: 1.29889, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: 0.388498, middle: 0.387597, offset: 0.865725, time: 0.714, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: -3.80514, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: 1.5235, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: 1.04948, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: -3.63887, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: 1.24736, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: 1.07822, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 2.65083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 4.71258, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 11.0519, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: -3.80514, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: 1.5235, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: 1.04948, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 4.80887, middle: 3.71662, offset: 3.92583, time: 0.364, rule: "sadness.amplitude"}
      LLH: {apex: 8.54913, middle: 6.60733, offset: 6.97925, time: 0.364, rule: "sadness.amplitude"}
      JAW: {apex: 15.9446, middle: 12.9159, offset: 12.4119, time: 0.364, rule: "sadness.amplitude"}
      LW: {apex: -1.10257, middle: -1.01, offset: -2.99514, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.638427, middle: 0.52241, offset: 1.4045, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.386753, middle: 0.337876, offset: 0.879478, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 3.60872, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 6.41549, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 11.6567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: -3.63887, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: 1.24736, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: 1.07822, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 3.0113, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 5.35342, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: -3.81887, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: 1.6214, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: 1.00899, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 5.38012, middle: 4.33372, offset: 3.47081, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, offset: 6.17033, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 10.855, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, offset: -3.13632, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 0.675183, middle: 0.98056, offset: 1.07988, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.504793, middle: 0.682972, offset: 0.82382, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 3.0113, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 5.35342, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: -3.81887, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: 1.6214, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: 1.00899, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "v":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 3.62719, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 6.44834, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, offset: -3.81615, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.279477, middle: 0.370688, offset: 0.778495, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.063498, middle: -0.171277, offset: 0.819634, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 3.62719, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 6.44834, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 10.9808, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.31208, middle: -3.5066, offset: -3.99615, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 1.00477, middle: 1.12633, offset: 1.79, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.680252, middle: 0.827474, offset: 1.24464, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 3.0113, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 5.35342, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: -3.81887, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: 1.6214, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: 1.00899, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "z":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 3.0113, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 5.35342, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 8.0968, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: -3.81887, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: 1.6214, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: 1.00899, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
  "oy":
    "b":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: 1.64953, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: -0.420276, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: -0.210407, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 5.38012, middle: 4.33372, offset: 4.89491, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, offset: 8.70205, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 16.3616, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, offset: -1.48887, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.32968, middle: 1.24831, offset: 0.123428, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.88729, middle: 0.959225, offset: 0.087612, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 4.48013, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 7.96467, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: 1.72447, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: -0.893342, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: -0.588653, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "f":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 4.23733, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 7.53303, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, offset: 1.88788, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.279477, middle: 0.370688, offset: -0.929926, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.063498, middle: -0.171277, offset: -0.847664, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: 2.10041, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: -0.893342, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: 2.10041, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: -0.893342, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 5.75873, middle: 5.26575, offset: 5.56031, time: 0.371, rule: "sadness.amplitude"}
      LLH: {apex: 10.2377, middle: 9.3613, offset: 9.88499, time: 0.371, rule: "sadness.amplitude"}
      JAW: {apex: 17.543, middle: 13.2559, offset: 17.1298, time: 0.286, rule: "sadness.amplitude"}
      LW: {apex: -1.33152, middle: -1.3241, offset: 2.19041, time: 0.486, rule: "sadness.corners"}
      UP: {apex: 0.537777, middle: 0.543237, offset: -0.893342, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: 0.388498, middle: 0.387597, offset: -0.588653, time: 0.714, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.514, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: 1.64953, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: -0.420276, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: -0.210407, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: 2.10041, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: -0.893342, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.91637, middle: 3.71662, offset: 3.86159, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, offset: 6.86505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, offset: 12.9153, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, offset: 1.64953, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, offset: -0.420276, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, offset: -0.210407, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 4.80887, middle: 3.71662, offset: 4.37159, time: 0.364, rule: "sadness.amplitude"}
      LLH: {apex: 8.54913, middle: 6.60733, offset: 7.77171, time: 0.364, rule: "sadness.amplitude"}
      JAW: {apex: 15.9446, middle: 12.9159, offset: 14.2753, time: 0.364, rule: "sadness.amplitude"}
      LW: {apex: -1.10257, middle: -1.01, offset: 1.46047, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.638427, middle: 0.52241, offset: -0.592826, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.386753, middle: 0.337876, offset: -0.265657, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 5.4571, middle: 4.22663, offset: 4.33975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, offset: 7.71512, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, offset: 14.2974, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, offset: 2.10041, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, offset: -0.893342, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, offset: -0.588653, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 4.48013, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 7.96467, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: 1.72447, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: -0.893342, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: -0.588653, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 5.38012, middle: 4.33372, offset: 4.89491, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, offset: 8.70205, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, offset: 16.3616, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, offset: -1.48887, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 0.675183, middle: 0.98056, offset: 0.123428, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.504793, middle: 0.682972, offset: 0.087612, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 4.48013, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 7.96467, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: 1.72447, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: -0.893342, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: -0.588653, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "v":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 4.23733, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 7.53303, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, offset: 1.88788, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.279477, middle: 0.370688, offset: -0.929926, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.063498, middle: -0.171277, offset: -0.847664, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.93876, middle: 3.96283, offset: 4.23733, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, offset: 7.53303, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, offset: 13.3238, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.31208, middle: -3.5066, offset: -1.92788, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 1.00477, middle: 1.12633, offset: 0.141078, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.680252, middle: 0.827474, offset: 0.342336, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 4.48013, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 7.96467, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: 1.72447, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: -0.893342, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: -0.588653, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
    "z":
      ULH: {apex: 4.95785, middle: 4.29675, offset: 4.48013, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, offset: 7.96467, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, offset: 14.4794, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, offset: 0.82447, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, offset: -0.893342, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, offset: -0.588653, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, offset: 0.5, time: 0.515, rule: "sadness.corners"}
  "uh":
    "b":
      ULH: {apex: 2.53215, middle: 2.244, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.50161, middle: 3.98933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.87291, middle: -1.9208, time: 0.562, rule: "sadness.corners"}
      UP: {apex: 0.683026, middle: 0.694067, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.901892, middle: 0.950725, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 2.47156, middle: 2.4174, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.3939, middle: 4.2976, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.42125, middle: -1.6508, time: 0.75, rule: "sadness.corners"}
      UP: {apex: 1.05148, middle: 1.08082, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 1.4734, middle: 1.50323, time: 0.65, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 2.7744, middle: 2.73105, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 4.93227, middle: 4.8552, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.735718, middle: 0.750592, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: 0.886975, middle: 0.950725, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "f":
      ULH: {apex: 2.658, middle: 2.5245, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.72534, middle: 4.488, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -1.83165, middle: -1.9658, time: 0.667, rule: "sadness.corners"}
      UP: {apex: 0.360418, middle: 0.411442, time: 0.533, rule: "sadness.amplitude"}
      LP: {apex: 0.806375, middle: 0.478975, time: 0.533, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "g":
      ULH: {apex: 2.72985, middle: 2.72595, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.85307, middle: 4.84613, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.6, rule: "sadness.corners"}
      UP: {apex: 0.650331, middle: 0.539367, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24699, middle: 0.899725, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "k":
      ULH: {apex: 2.72985, middle: 2.72595, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.85307, middle: 4.84613, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.6, rule: "sadness.corners"}
      UP: {apex: 0.650331, middle: 0.539367, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24699, middle: 0.899725, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "l":
      ULH: {apex: 3.28052, middle: 3.264, time: 0.267, rule: "sadness.amplitude"}
      LLH: {apex: 5.83205, middle: 5.80267, time: 0.267, rule: "sadness.amplitude"}
      JAW: {apex: 9.12569, middle: 8.94472, time: 0.4, rule: "sadness.amplitude"}
      LW: {apex: -1.89853, middle: -1.9883, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.620581, middle: 0.628618, time: 0.333, rule: "sadness.amplitude"}
      LP: {apex: 0.821992, middle: 0.857225, time: 0.333, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 2.53215, middle: 2.244, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.50161, middle: 3.98933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.87291, middle: -1.9208, time: 0.562, rule: "sadness.corners"}
      UP: {apex: 0.683026, middle: 0.694067, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.901892, middle: 0.950725, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 2.72985, middle: 2.72595, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.85307, middle: 4.84613, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.6, rule: "sadness.corners"}
      UP: {apex: 0.650331, middle: 0.539367, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24699, middle: 0.899725, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.53215, middle: 2.244, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.50161, middle: 3.98933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.87291, middle: -1.9208, time: 0.562, rule: "sadness.corners"}
      UP: {apex: 0.683026, middle: 0.694067, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.901892, middle: 0.950725, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 2.53215, middle: 2.244, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.50161, middle: 3.98933, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.625, rule: "sadness.amplitude"}
      LW: {apex: -1.37791, middle: -1.2458, time: 0.562, rule: "sadness.corners"}
      UP: {apex: 0.593776, middle: 0.545317, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.816889, middle: 0.695722, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 2.72985, middle: 2.72595, time: 0.467, rule: "sadness.amplitude"}
      LLH: {apex: 4.85307, middle: 4.84613, time: 0.467, rule: "sadness.amplitude"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.6, rule: "sadness.corners"}
      UP: {apex: 0.650331, middle: 0.539367, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24699, middle: 0.899725, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "s":
      ULH: {apex: 2.7744, middle: 2.73105, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 4.93227, middle: 4.8552, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.735718, middle: 0.750592, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: 0.886975, middle: 0.950725, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 2.47156, middle: 2.4174, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.3939, middle: 4.2976, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.42125, middle: -1.6508, time: 0.75, rule: "sadness.corners"}
      UP: {apex: 1.14073, middle: 1.02132, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 2.3234, middle: 2.26822, time: 0.65, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 2.7744, middle: 2.73105, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 4.93227, middle: 4.8552, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.735718, middle: 0.750592, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: 0.886975, middle: 0.950725, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "v":
      ULH: {apex: 2.658, middle: 2.5245, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 4.72534, middle: 4.488, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -1.83165, middle: -1.9658, time: 0.667, rule: "sadness.corners"}
      UP: {apex: 0.360418, middle: 0.411442, time: 0.533, rule: "sadness.amplitude"}
      LP: {apex: 0.806375, middle: 0.478975, time: 0.533, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "w":
      ULH: {apex: 2.658, middle: 2.5245, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.72534, middle: 4.488, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.733, rule: "sadness.amplitude"}
      LW: {apex: -2.05665, middle: -2.1008, time: 0.667, rule: "sadness.corners"}
      UP: {apex: 0.866167, middle: 0.917193, time: 0.533, rule: "sadness.amplitude"}
      LP: {apex: 1.23138, middle: 1.24398, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.533, rule: "sadness.corners"}
    "y":
      ULH: {apex: 2.7744, middle: 2.73105, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 4.93227, middle: 4.8552, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.735718, middle: 0.750592, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: 0.886975, middle: 0.950725, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "z":
      ULH: {apex: 2.7744, middle: 2.73105, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 4.93227, middle: 4.8552, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: -1.6283, middle: -1.7633, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.735718, middle: 0.750592, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: 0.886975, middle: 0.950725, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "uw":
    "b":
      ULH: {apex: 2.65083, middle: 3.09825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.71258, middle: 5.508, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.80514, middle: -3.9566, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 1.5235, middle: 1.56663, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 1.04948, middle: 1.10147, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ch":
      ULH: {apex: 3.47081, middle: 2.36895, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 6.17033, middle: 4.21147, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -3.13632, middle: -3.5066, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 2.38888, middle: 2.45913, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 1.58882, middle: 1.62647, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "f":
      ULH: {apex: 3.62719, middle: 3.009, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 6.44834, middle: 5.34933, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -3.81615, middle: -3.9566, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.778495, middle: 0.882385, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.819634, middle: 0.759473, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "g":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "l":
      ULH: {apex: 3.79096, middle: 3.468, time: 0.371, rule: "sadness.amplitude"}
      LLH: {apex: 6.73948, middle: 6.16533, time: 0.371, rule: "sadness.amplitude"}
      JAW: {apex: 11.766, middle: 9.51592, time: 0.286, rule: "sadness.amplitude"}
      LW: {apex: -3.76561, middle: -3.8666, time: 0.486, rule: "sadness.corners"}
      UP: {apex: 1.29889, middle: 1.32864, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: 0.865725, middle: 0.908225, time: 0.714, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "m":
      ULH: {apex: 2.65083, middle: 3.09825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.71258, middle: 5.508, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.80514, middle: -3.9566, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 1.5235, middle: 1.56663, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 1.04948, middle: 1.10147, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 2.65083, middle: 3.09825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.71258, middle: 5.508, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.80514, middle: -3.9566, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 1.5235, middle: 1.56663, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 1.04948, middle: 1.10147, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 3.92583, middle: 3.60825, time: 0.364, rule: "sadness.amplitude"}
      LLH: {apex: 6.97925, middle: 6.41467, time: 0.364, rule: "sadness.amplitude"}
      JAW: {apex: 12.4119, middle: 10.3319, time: 0.364, rule: "sadness.amplitude"}
      LW: {apex: -2.99514, middle: -2.7866, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 1.4045, middle: 1.15013, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.879478, middle: 0.738225, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "r":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "sh":
      ULH: {apex: 3.47081, middle: 2.36895, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 6.17033, middle: 4.21147, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -3.13632, middle: -3.5066, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.07988, middle: 1.92363, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.82382, middle: 1.07398, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "v":
      ULH: {apex: 3.62719, middle: 3.009, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 6.44834, middle: 5.34933, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -3.81615, middle: -3.9566, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.778495, middle: 0.882385, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.819634, middle: 0.759473, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 3.62719, middle: 3.009, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 6.44834, middle: 5.34933, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.99615, middle: -4.1366, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 1.79, middle: 1.89388, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24464, middle: 1.31198, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "y":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "z":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.4, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 2.78392, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 1.4056, time: 0.6, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.467, rule: "sadness.amplitude"}
      LP: {apex: -0.0157241, time: 0.467, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ao":
      ULH: {apex: -0.855997, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.52177, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.50789, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.36877, time: 0.625, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: 0.57375, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 1.0, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: -1.29512, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.30244, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.47841, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.70049, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: -0.233751, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: -1.24024, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.20487, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.17291, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.99538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: -0.361993, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.643544, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.23187, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -4.14314, time: 0.625, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: 1.16322, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 1.5, time: 0.5, rule: "sadness.corners"}
  "ch":
    "aa":
      ULH: {apex: 2.0574, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.6576, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.73436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.26918, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.25594, time: 0.45, rule: "sadness.amplitude"}
      LP: {apex: 0.811671, time: 0.45, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.11882, time: 0.4, rule: "sadness.amplitude"}
      LLH: {apex: 3.76678, time: 0.4, rule: "sadness.amplitude"}
      JAW: {apex: 5.97944, time: 0.4, rule: "sadness.amplitude"}
      LW: {apex: -3.02289, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.94113, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: 1.24245, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 2.16997, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 3.85772, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 6.37924, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -2.30761, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 1.01113, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.669162, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.28254, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 4.05785, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 6.02411, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.766325, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.526652, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.18023, time: 0.4, rule: "sadness.amplitude"}
      LLH: {apex: 3.87597, time: 0.4, rule: "sadness.amplitude"}
      JAW: {apex: 5.22451, time: 0.4, rule: "sadness.amplitude"}
      LW: {apex: -3.7766, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 2.62632, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: 1.67322, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "d":
    "aa":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.22544, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
  "f":
    "aa":
      ULH: {apex: 0.166727, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 0.296403, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 5.47223, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: 1.4956, time: 0.524, rule: "sadness.corners"}
      UP: {apex: -0.0453705, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.95534, time: 0.19, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.524, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 0.603095, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.07216, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.17869, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.32377, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.433382, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.27105, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 0.0235727, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 0.0419077, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.63501, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 1.79049, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.340118, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.00095, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.250102, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.79779, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 2.08538, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.634866, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.04657, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 1.03947, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.84793, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 4.88515, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.14314, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.912135, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.586748, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "g":
    "aa":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "k":
    "aa":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "l":
    "aa":
      ULH: {apex: 4.947, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.7947, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 15.3639, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.2988, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.3, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.3, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 4.07504, time: 0.556, rule: "sadness.amplitude"}
      LLH: {apex: 7.24452, time: 0.556, rule: "sadness.amplitude"}
      JAW: {apex: 12.8819, time: 0.556, rule: "sadness.amplitude"}
      LW: {apex: -1.31592, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 0.513986, time: 0.833, rule: "sadness.amplitude"}
      LP: {apex: 0.369248, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 4.43305, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 7.88097, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 14.2079, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 1.8256, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 3.91909, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 6.96728, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 13.0519, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 2.3524, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 3.20308, time: 0.556, rule: "sadness.amplitude"}
      LLH: {apex: 5.69436, time: 0.556, rule: "sadness.amplitude"}
      JAW: {apex: 10.3999, time: 0.556, rule: "sadness.amplitude"}
      LW: {apex: -3.93063, time: 0.556, rule: "sadness.corners"}
      UP: {apex: 1.3734, time: 0.833, rule: "sadness.amplitude"}
      LP: {apex: 0.942845, time: 0.833, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.18761, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 2.97866, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -0.009782, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0267767, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ao":
      ULH: {apex: -0.817093, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.45261, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.5567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.923738, time: 0.688, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.355724, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: -1.18388, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.10467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.16358, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.542798, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.239277, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: -1.13723, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.02174, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.34851, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: -0.403656, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.717611, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.13474, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.83769, time: 0.688, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.738225, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "n":
    "aa":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.65488, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 3.0042, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 0.025436, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.6, rule: "sadness.amplitude"}
      LP: {apex: -0.0267767, time: 0.6, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ao":
      ULH: {apex: -1.01083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.79702, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.201, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.553082, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.75, rule: "sadness.amplitude"}
      LP: {apex: 0.398223, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: -1.40347, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.49505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.50686, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.560406, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.239277, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: -1.31356, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.33523, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.00954, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: -0.528283, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.939169, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.3978, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.1316, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.75, rule: "sadness.amplitude"}
      LP: {apex: 0.823223, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "r":
    "aa":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.334571, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: 0.220655, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -2.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.01549, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.747498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 3.10447, time: 0.75, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.75, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.75, rule: "sadness.amplitude"}
      LW: {apex: 0.6906, time: 0.875, rule: "sadness.corners"}
      UP: {apex: -0.0667165, time: 0.875, rule: "sadness.amplitude"}
      LP: {apex: -0.0545326, time: 0.875, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.625, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.468002, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.329719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.6964, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.27435, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "s":
    "aa":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.22544, time: 0.35, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.35, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.35, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.7, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.4, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
  "sh":
    "aa":
      ULH: {apex: 2.0574, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.6576, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.73436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.26918, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.25594, time: 0.45, rule: "sadness.amplitude"}
      LP: {apex: 0.811671, time: 0.45, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.11882, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.76678, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.97944, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.02289, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.64363, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 1.02994, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 2.04233, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.63082, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.0725, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.30761, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 1.07721, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.788863, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 2.02726, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.60403, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.41063, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.898484, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.766055, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.18023, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.87597, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.22451, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.7766, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 2.03132, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 1.24822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "t":
    "aa":
      ULH: {apex: 2.60522, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.63149, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 9.03899, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.48044, time: 0.438, rule: "sadness.amplitude"}
      LLH: {apex: 4.40967, time: 0.438, rule: "sadness.amplitude"}
      JAW: {apex: 7.71408, time: 0.438, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.688, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 2.07635, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.69129, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.85436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.12577, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
  "v":
    "aa":
      ULH: {apex: 0.166727, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 0.296403, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 5.47223, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: 1.4956, time: 0.524, rule: "sadness.corners"}
      UP: {apex: -0.0453705, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.95534, time: 0.19, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.524, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 0.603095, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.07216, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.17869, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.32377, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.433382, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.27105, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 0.0235727, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 0.0419077, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.63501, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 1.79049, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.340118, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.00095, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: -0.140683, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.250102, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.79779, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 2.08538, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.634866, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.04657, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 1.03947, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.84793, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 4.88515, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.14314, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.912135, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.586748, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "w":
    "aa":
      ULH: {apex: 2.00845, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.57057, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.13624, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.50515, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.599236, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.54087, time: 0.111, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 1.57103, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 2.79293, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.61852, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.92057, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 1.26403, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.91675, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 1.55641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.76695, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.66033, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.2462, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.547435, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 0.505373, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.10438, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 1.96335, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.18441, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.98724, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.495635, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 0.469877, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 1.1336, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 2.0153, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.10079, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.33599, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 1.92883, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 1.29263, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
  "y":
    "aa":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.65873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.22544, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -0.87443, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.99559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 2.33246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.40758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
  "z":
    "aa":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ao":
      ULH: {apex: 2.22544, time: 0.35, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.35, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.35, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.7, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.4, rule: "sadness.corners"}
    "eh":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "iy":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "uw":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
