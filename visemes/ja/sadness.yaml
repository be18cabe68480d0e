# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (sadness), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/ja/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang ja: rules sadness.amplitude, sadness.corners"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "ja"
emotion: sadness
vowels:
  "a":
    "b":
      ULH: {apex: 5.18191, middle: 4.335, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 6.90441, middle: 5.7885, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "h":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "j":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 5.18191, middle: 4.335, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 5.18191, middle: 4.335, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.2123, middle: 7.70667, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.92906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 5.69191, middle: 3.825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 10.1189, middle: 6.8, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 19.4774, middle: 15.4999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.79, middle: 0.766599, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.127646, middle: -0.105314, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.105968, middle: -0.0624733, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 6.90441, middle: 5.7885, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "t":
      ULH: {apex: 6.90441, middle: 5.7885, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 6.90441, middle: 5.7885, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 7.28941, middle: 6.2985, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "w":
      ULH: {apex: 6.25034, middle: 4.91665, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: -2.628, middle: -2.8766, time: 0.32, rule: "sadness.corners"}
      UP: {apex: 0.219539, middle: 0.358788, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: 0.11587, middle: 0.342975, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 6.90441, middle: 5.7885, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 12.2745, middle: 10.2907, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.01257, middle: 1.1284, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.342332, middle: -0.182662, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.131229, middle: -0.0905258, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 7.28941, middle: 6.2985, time: 0.514, rule: "sadness.amplitude"}
      LLH: {apex: 12.9589, middle: 11.1973, time: 0.514, rule: "sadness.amplitude"}
      JAW: {apex: 21.5852, middle: 19.4439, time: 0.514, rule: "sadness.amplitude"}
      LW: {apex: -1.5037, middle: -1.7516, time: 0.143, rule: "sadness.corners"}
      UP: {apex: 0.270485, middle: 0.037488, time: 0.514, rule: "sadness.amplitude"}
      LP: {apex: 0.185766, middle: 0.291973, time: 0.514, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 6.25034, middle: 4.91665, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 11.1117, middle: 8.74072, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.242, middle: 1.1734, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.219539, middle: -0.141012, time: 0.72, rule: "sadness.amplitude"}
      LP: {apex: -0.946628, middle: -1.10203, time: 0.26, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 7.30549, middle: 6.375, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 12.9876, middle: 11.3333, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.83906, middle: 1.0366, time: 0.4, rule: "sadness.corners"}
      UP: {apex: -0.223332, middle: -0.242162, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.0887289, middle: -0.133026, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "e":
    "b":
      ULH: {apex: 4.52175, middle: 3.93975, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 8.03866, middle: 7.004, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.28929, middle: 1.411, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.273961, middle: -0.289764, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.158188, middle: -0.142374, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "h":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "j":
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
    "s":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 6.09216, middle: 5.49525, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "w":
      ULH: {apex: 5.24384, middle: 3.63133, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -2.27794, middle: -2.4716, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.180308, middle: 0.382586, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.229103, middle: 0.466223, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 5.69226, middle: 5.03625, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.1196, middle: 8.95331, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.36852, middle: 1.3309, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.617837, middle: -0.509912, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.359941, middle: -0.307277, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 6.09216, middle: 5.49525, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 10.8305, middle: 9.7693, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.49629, middle: -1.8641, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.196957, middle: 0.165413, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.136689, middle: 0.308974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 5.24384, middle: 3.63133, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 9.32237, middle: 6.45569, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.56494, middle: 1.5784, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.57473, middle: -0.551562, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.897149, middle: -1.08502, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 5.82262, middle: 5.304, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 10.3513, middle: 9.4293, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 1.46973, middle: 1.6225, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.558337, middle: -0.539662, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.338691, middle: -0.328527, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
  "i":
    "b":
      ULH: {apex: 3.86159, middle: 3.5445, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.86505, middle: 6.30133, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.64953, middle: 1.7854, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.420276, middle: -0.474214, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.210407, middle: -0.222275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "h":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "j":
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
    "s":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -1.92788, middle: -2.0666, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.141078, middle: 0.406384, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.342336, middle: 0.589472, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.88788, middle: 1.9834, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.929926, middle: -0.962115, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.847664, middle: -1.06803, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
  "o":
    "b":
      ULH: {apex: 3.91637, middle: 3.71662, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.95785, middle: 4.29675, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "h":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "j":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "k":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "m":
      ULH: {apex: 3.91637, middle: 3.71662, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "n":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "p":
      ULH: {apex: 3.91637, middle: 3.71662, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.96244, middle: 6.60733, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.43804, middle: -1.46, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.697927, middle: 0.730661, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.471753, middle: 0.519498, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "pause":
      ULH: {apex: 4.80887, middle: 3.71662, time: 0.364, rule: "sadness.amplitude"}
      LLH: {apex: 8.54913, middle: 6.60733, time: 0.364, rule: "sadness.amplitude"}
      JAW: {apex: 15.9446, middle: 12.9159, time: 0.364, rule: "sadness.amplitude"}
      LW: {apex: -1.10257, middle: -1.01, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 0.638427, middle: 0.52241, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 0.386753, middle: 0.337876, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "s":
      ULH: {apex: 4.95785, middle: 4.29675, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.95785, middle: 4.29675, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 4.95785, middle: 4.29675, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 5.38012, middle: 4.33372, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.32968, middle: 1.24831, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.88729, middle: 0.959225, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.93876, middle: 3.96283, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.31208, middle: -3.5066, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 1.00477, middle: 1.12633, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.680252, middle: 0.827474, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 4.95785, middle: 4.29675, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 8.81399, middle: 7.63867, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -1.40315, middle: -1.2791, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 0.639535, middle: 0.751488, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 0.438881, middle: 0.472597, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 5.38012, middle: 4.33372, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 9.56462, middle: 7.7044, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -2.32001, middle: -2.6291, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 0.675183, middle: 0.98056, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.504793, middle: 0.682972, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 4.93876, middle: 3.96283, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 8.77999, middle: 7.04503, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -1.28708, middle: -1.3916, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.279477, middle: 0.370688, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: -0.063498, middle: -0.171277, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 5.4571, middle: 4.22663, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 9.70148, middle: 7.514, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.39991, middle: -1.3385, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.512014, middle: 0.453986, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.494747, middle: 0.461975, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "u":
    "b":
      ULH: {apex: 2.65083, middle: 3.09825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.71258, middle: 5.508, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.80514, middle: -3.9566, time: 0.705, rule: "sadness.corners"}
      UP: {apex: 1.5235, middle: 1.56663, time: 0.614, rule: "sadness.amplitude"}
      LP: {apex: 1.04948, middle: 1.10147, time: 0.886, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "h":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "j":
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
    "s":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "t":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 3.47081, middle: 2.36895, time: 0.294, rule: "sadness.amplitude"}
      LLH: {apex: 6.17033, middle: 4.21147, time: 0.294, rule: "sadness.amplitude"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.235, rule: "sadness.amplitude"}
      LW: {apex: -3.13632, middle: -3.5066, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 2.38888, middle: 2.45913, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 1.58882, middle: 1.62647, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "w":
      ULH: {apex: 3.62719, middle: 3.009, time: 0.2, rule: "sadness.amplitude"}
      LLH: {apex: 6.44834, middle: 5.34933, time: 0.2, rule: "sadness.amplitude"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.2, rule: "sadness.amplitude"}
      LW: {apex: -3.99615, middle: -4.1366, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 1.79, middle: 1.89388, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 1.24464, middle: 1.31198, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 3.0113, middle: 2.805, time: 0.455, rule: "sadness.amplitude"}
      LLH: {apex: 5.35342, middle: 4.98667, time: 0.455, rule: "sadness.amplitude"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "sadness.amplitude"}
      LW: {apex: -3.81887, middle: -3.6866, time: 0.727, rule: "sadness.corners"}
      UP: {apex: 1.6214, middle: 1.68563, time: 0.606, rule: "sadness.amplitude"}
      LP: {apex: 1.00899, middle: 1.03573, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.515, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 3.47081, middle: 2.36895, time: 0.588, rule: "sadness.amplitude"}
      LLH: {apex: 6.17033, middle: 4.21147, time: 0.588, rule: "sadness.amplitude"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.588, rule: "sadness.amplitude"}
      LW: {apex: -3.13632, middle: -3.5066, time: 0.294, rule: "sadness.corners"}
      UP: {apex: 1.07988, middle: 1.92363, time: 0.235, rule: "sadness.amplitude"}
      LP: {apex: 0.82382, middle: 1.07398, time: 0.441, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 3.62719, middle: 3.009, time: 0.45, rule: "sadness.amplitude"}
      LLH: {apex: 6.44834, middle: 5.34933, time: 0.45, rule: "sadness.amplitude"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "sadness.amplitude"}
      LW: {apex: -3.81615, middle: -3.9566, time: 0.45, rule: "sadness.corners"}
      UP: {apex: 0.778495, middle: 0.882385, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.819634, middle: 0.759473, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 3.60872, middle: 2.07825, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.41549, middle: 3.69467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.63887, middle: -3.7136, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.24736, middle: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, middle: 1.05697, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
  "ɯ":
    "b":
      ULH: {apex: 3.86159, middle: 3.5445, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 6.86505, middle: 6.30133, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.64953, middle: 1.7854, time: 0.65, rule: "sadness.corners"}
      UP: {apex: -0.420276, middle: -0.474214, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.210407, middle: -0.222275, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "d":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "h":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "j":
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
    "s":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "t":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ts":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "tɕ":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "w":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: -1.92788, middle: -2.0666, time: 0.25, rule: "sadness.corners"}
      UP: {apex: 0.141078, middle: 0.406384, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.342336, middle: 0.589472, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ç":
      ULH: {apex: 4.48013, middle: 4.284, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 7.96467, middle: 7.616, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: 1.72447, middle: 1.5334, time: 0.457, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɕ":
      ULH: {apex: 4.89491, middle: 4.692, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 8.70205, middle: 8.34133, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -1.48887, middle: -1.9766, time: 0.457, rule: "sadness.corners"}
      UP: {apex: 0.123428, middle: 0.293338, time: 0.486, rule: "sadness.amplitude"}
      LP: {apex: 0.087612, middle: 0.325974, time: 0.371, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.514, rule: "sadness.corners"}
    "ɡ":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
    "ɸ":
      ULH: {apex: 4.23733, middle: 2.346, time: 0.583, rule: "sadness.amplitude"}
      LLH: {apex: 7.53303, middle: 4.17067, time: 0.583, rule: "sadness.amplitude"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "sadness.amplitude"}
      LW: {apex: 1.88788, middle: 1.9834, time: 0.25, rule: "sadness.corners"}
      UP: {apex: -0.929926, middle: -0.962115, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: -0.847664, middle: -1.06803, time: 0.417, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.5, rule: "sadness.corners"}
    "ɽ":
      ULH: {apex: 4.33975, middle: 4.233, time: 0.44, rule: "sadness.amplitude"}
      LLH: {apex: 7.71512, middle: 7.52533, time: 0.44, rule: "sadness.amplitude"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "sadness.amplitude"}
      LW: {apex: 2.10041, middle: 2.2084, time: 0.32, rule: "sadness.corners"}
      UP: {apex: -0.893342, middle: -0.837162, time: 0.48, rule: "sadness.amplitude"}
      LP: {apex: -0.588653, middle: -0.524028, time: 0.52, rule: "sadness.amplitude"}
      CR: {apex: 0.5, middle: 0.3, time: 0.52, rule: "sadness.corners"}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.4, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 2.78392, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 1.4056, time: 0.6, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.467, rule: "sadness.amplitude"}
      LP: {apex: -0.0157241, time: 0.467, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.30244, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.47841, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.70049, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: -0.233751, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.20487, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.17291, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.99538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.52177, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.50789, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.36877, time: 0.625, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: 0.57375, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 1.0, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: -0.361993, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.643544, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.23187, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -4.14314, time: 0.625, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: 1.16322, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 1.5, time: 0.5, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: -1.24024, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.20487, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.17291, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.99538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.357, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.357, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "d":
    "a":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.22544, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "h":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "j":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "k":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.18761, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 2.97866, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -0.009782, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0267767, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.10467, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.16358, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.542798, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.239277, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.02174, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.34851, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.45261, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.5567, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.923738, time: 0.688, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.355724, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: -0.403656, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.717611, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.13474, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.83769, time: 0.688, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.625, rule: "sadness.amplitude"}
      LP: {apex: 0.738225, time: 0.625, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: -1.13723, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.02174, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 3.34851, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "n":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: -2.65488, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 3.0042, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: 0.025436, time: 0.667, rule: "sadness.corners"}
      UP: {apex: -0.0398656, time: 0.6, rule: "sadness.amplitude"}
      LP: {apex: -0.0267767, time: 0.6, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.49505, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.50686, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 0.560406, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.486116, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.239277, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.33523, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.00954, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -1.79702, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 4.201, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -0.553082, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 0.555134, time: 0.75, rule: "sadness.amplitude"}
      LP: {apex: 0.398223, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: -0.528283, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.939169, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.3978, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -1.1316, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 1.15013, time: 0.75, rule: "sadness.amplitude"}
      LP: {apex: 0.823223, time: 0.75, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: -1.31356, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -2.33523, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 2.00954, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.09538, time: 0.786, rule: "sadness.corners"}
      UP: {apex: -0.932365, time: 0.286, rule: "sadness.amplitude"}
      LP: {apex: -0.451777, time: 0.286, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "s":
    "a":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.22544, time: 0.35, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.35, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.35, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.7, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.4, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "t":
    "a":
      ULH: {apex: 2.60522, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 4.63149, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 9.03899, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 2.07635, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.69129, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.85436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.12577, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.48044, time: 0.438, rule: "sadness.amplitude"}
      LLH: {apex: 4.40967, time: 0.438, rule: "sadness.amplitude"}
      JAW: {apex: 7.71408, time: 0.438, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.875, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.688, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.688, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.12577, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ts":
    "a":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.22544, time: 0.35, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.35, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.35, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.7, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.4, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "tɕ":
    "a":
      ULH: {apex: 2.0574, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.6576, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.73436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.26918, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.25594, time: 0.45, rule: "sadness.amplitude"}
      LP: {apex: 0.811671, time: 0.45, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 2.16997, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 3.85772, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 6.37924, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -2.30761, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 1.01113, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.669162, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.28254, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 4.05785, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 6.02411, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.766325, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.526652, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.11882, time: 0.4, rule: "sadness.amplitude"}
      LLH: {apex: 3.76678, time: 0.4, rule: "sadness.amplitude"}
      JAW: {apex: 5.97944, time: 0.4, rule: "sadness.amplitude"}
      LW: {apex: -3.02289, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.94113, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: 1.24245, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.18023, time: 0.4, rule: "sadness.amplitude"}
      LLH: {apex: 3.87597, time: 0.4, rule: "sadness.amplitude"}
      JAW: {apex: 5.22451, time: 0.4, rule: "sadness.amplitude"}
      LW: {apex: -3.7766, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 2.62632, time: 0.4, rule: "sadness.amplitude"}
      LP: {apex: 1.67322, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.28254, time: 0.429, rule: "sadness.amplitude"}
      LLH: {apex: 4.05785, time: 0.429, rule: "sadness.amplitude"}
      JAW: {apex: 6.02411, time: 0.429, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.766325, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.526652, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "w":
    "a":
      ULH: {apex: 2.00845, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.57057, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.13624, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.50515, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 0.599236, time: 0.111, rule: "sadness.amplitude"}
      LP: {apex: 0.54087, time: 0.111, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 1.55641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.76695, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.66033, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.2462, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.547435, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 0.505373, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.10438, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 1.96335, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.18441, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.98724, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.495635, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 0.469877, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 1.57103, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 2.79293, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.61852, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.92057, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 1.26403, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 0.91675, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 1.1336, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 2.0153, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.10079, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.33599, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 1.92883, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: 1.29263, time: 0.867, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.10438, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 1.96335, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.18441, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.98724, time: 0.643, rule: "sadness.corners"}
      UP: {apex: 0.495635, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 0.469877, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ç":
    "a":
      ULH: {apex: 2.09521, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.72482, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 8.35894, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.15873, time: 0.417, rule: "sadness.corners"}
      UP: {apex: -0.125279, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.0428451, time: 0.667, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 1.82135, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.23796, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.51436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.49559, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.372211, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.239629, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.22544, time: 0.35, rule: "sadness.amplitude"}
      LLH: {apex: 3.95634, time: 0.35, rule: "sadness.amplitude"}
      JAW: {apex: 7.37407, time: 0.35, rule: "sadness.amplitude"}
      LW: {apex: -1.37443, time: 0.7, rule: "sadness.corners"}
      UP: {apex: 0.821522, time: 0.55, rule: "sadness.amplitude"}
      LP: {apex: 0.517689, time: 0.55, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.4, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.35566, time: 0.412, rule: "sadness.amplitude"}
      LLH: {apex: 4.18786, time: 0.412, rule: "sadness.amplitude"}
      JAW: {apex: 5.02921, time: 0.412, rule: "sadness.amplitude"}
      LW: {apex: -3.90758, time: 0.824, rule: "sadness.corners"}
      UP: {apex: 1.76832, time: 0.647, rule: "sadness.amplitude"}
      LP: {apex: 1.07822, time: 0.647, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.471, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 1.54748, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 2.75109, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.66977, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.83246, time: 0.3, rule: "sadness.corners"}
      UP: {apex: -0.619143, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: -0.436413, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ɕ":
    "a":
      ULH: {apex: 2.0574, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.6576, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 6.73436, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.26918, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.25594, time: 0.45, rule: "sadness.amplitude"}
      LP: {apex: 0.811671, time: 0.45, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 2.04233, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.63082, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.0725, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.30761, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 1.07721, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.788863, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.02726, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.60403, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.41063, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.898484, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.766055, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.11882, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.76678, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.97944, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.02289, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 1.64363, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 1.02994, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.18023, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.87597, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.22451, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -3.7766, time: 0.5, rule: "sadness.corners"}
      UP: {apex: 2.03132, time: 0.5, rule: "sadness.amplitude"}
      LP: {apex: 1.24822, time: 0.5, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.02726, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 3.60403, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 7.41063, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: -2.34604, time: 0.571, rule: "sadness.corners"}
      UP: {apex: 0.898484, time: 0.571, rule: "sadness.amplitude"}
      LP: {apex: 0.766055, time: 0.571, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ɡ":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ɸ":
    "a":
      ULH: {apex: 0.166727, time: 0.571, rule: "sadness.amplitude"}
      LLH: {apex: 0.296403, time: 0.571, rule: "sadness.amplitude"}
      JAW: {apex: 5.47223, time: 0.571, rule: "sadness.amplitude"}
      LW: {apex: 1.4956, time: 0.524, rule: "sadness.corners"}
      UP: {apex: -0.0453705, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.95534, time: 0.19, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.524, rule: "sadness.corners"}
    "e":
      ULH: {apex: 0.0235727, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 0.0419077, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.63501, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 1.79049, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.340118, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.00095, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.250102, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.79779, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 2.08538, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.634866, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.04657, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 0.603095, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.07216, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 5.17869, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.32377, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.433382, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -1.27105, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 1.03947, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 1.84793, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 4.88515, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -4.14314, time: 0.733, rule: "sadness.corners"}
      UP: {apex: 0.912135, time: 0.667, rule: "sadness.amplitude"}
      LP: {apex: -0.586748, time: 0.4, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: -0.140683, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: -0.250102, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 5.79779, time: 0.357, rule: "sadness.amplitude"}
      LW: {apex: 2.08538, time: 0.429, rule: "sadness.corners"}
      UP: {apex: -0.634866, time: 0.714, rule: "sadness.amplitude"}
      LP: {apex: -2.04657, time: 0.143, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
  "ɽ":
    "a":
      ULH: {apex: 3.24641, time: 0.5, rule: "sadness.amplitude"}
      LLH: {apex: 5.77139, time: 0.5, rule: "sadness.amplitude"}
      JAW: {apex: 11.5248, time: 0.5, rule: "sadness.amplitude"}
      LW: {apex: 1.1188, time: 0.5, rule: "sadness.corners"}
      UP: {apex: -0.345429, time: 0.375, rule: "sadness.amplitude"}
      LP: {apex: -0.204345, time: 0.375, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "e":
      ULH: {apex: 3.10447, time: 0.75, rule: "sadness.amplitude"}
      LLH: {apex: 5.51906, time: 0.75, rule: "sadness.amplitude"}
      JAW: {apex: 11.0851, time: 0.75, rule: "sadness.amplitude"}
      LW: {apex: 1.6906, time: 0.875, rule: "sadness.corners"}
      UP: {apex: -0.746717, time: 0.875, rule: "sadness.amplitude"}
      LP: {apex: -0.479533, time: 0.875, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.625, rule: "sadness.corners"}
    "i":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
    "o":
      ULH: {apex: 2.70609, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 4.81083, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 9.07893, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -1.36092, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 0.335486, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.322498, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "u":
      ULH: {apex: 2.16577, time: 0.533, rule: "sadness.amplitude"}
      LLH: {apex: 3.85026, time: 0.533, rule: "sadness.amplitude"}
      JAW: {apex: 6.63309, time: 0.533, rule: "sadness.amplitude"}
      LW: {apex: -3.84063, time: 0.267, rule: "sadness.corners"}
      UP: {apex: 1.0164, time: 0.8, rule: "sadness.amplitude"}
      LP: {apex: 0.849341, time: 0.8, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.533, rule: "sadness.corners"}
    "ɯ":
      ULH: {apex: 2.96253, time: 0.6, rule: "sadness.amplitude"}
      LLH: {apex: 5.26673, time: 0.6, rule: "sadness.amplitude"}
      JAW: {apex: 10.6455, time: 0.6, rule: "sadness.amplitude"}
      LW: {apex: 2.2624, time: 0.7, rule: "sadness.corners"}
      UP: {apex: -1.148, time: 0.7, rule: "sadness.amplitude"}
      LP: {apex: -0.754719, time: 0.7, rule: "sadness.amplitude"}
      CR: {apex: 0.5, time: 0.5, rule: "sadness.corners"}
