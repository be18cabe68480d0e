# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (anger), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/es/neutral.yaml (derived: visemes/it/neutral.yaml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang es: rules anger.opening, anger.width"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "es"
emotion: anger
vowels:
  "a":
    "b":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 7.272, middle: 6.648, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.928, middle: 11.8186, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 23.3199, middle: 16.9959, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.50257, middle: 1.6184, time: 0.435, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.457, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.87709, middle: 4.08, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.6704, middle: 7.25334, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 16.7574, middle: 14.8199, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.32906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.35709, middle: 3.6, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.52368, middle: 6.4, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 19.4774, middle: 15.4999, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.19, middle: 1.1666, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.250172, middle: -0.223899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tʃ":
      ULH: {apex: 6.86062, middle: 5.928, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: -2.228, middle: -2.4766, time: 0.32, rule: "anger.width"}
      UP: {apex: 0.158281, middle: 0.322103, time: 0.72, rule: "anger.width"}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 7.272, middle: 6.648, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.928, middle: 11.8186, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 23.3199, middle: 16.9959, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.50257, middle: 1.6184, time: 0.435, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.457, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "β":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "e":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.87794, middle: -2.0716, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.112127, middle: 0.350101, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 6.25262, middle: 5.484, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 20.2249, middle: 15.7039, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.04649, middle: 2.1584, time: 0.36, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "i":
    "b":
      ULH: {apex: 3.63444, middle: 3.336, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.46122, middle: 5.93066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.9153, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.04953, middle: 2.1854, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.594442, middle: -0.657899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.08887, middle: -1.5766, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.04521, middle: 0.245103, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.52788, middle: -1.6666, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.065974, middle: 0.378099, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.28788, middle: 2.3834, time: 0.25, rule: "anger.width"}
      UP: {apex: -1.19403, middle: -1.2319, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 4.08447, middle: 3.984, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 7.26129, middle: 7.08266, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 14.2974, middle: 13.7999, time: 0.44, rule: "anger.opening"}
      LW: {apex: 2.50041, middle: 2.6084, time: 0.32, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 5.23323, middle: 4.32, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 9.30352, middle: 7.68, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 17.1298, middle: 14.4119, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.59041, middle: 2.6984, time: 0.36, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.22447, middle: 1.0334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.28788, middle: 2.3834, time: 0.25, rule: "anger.width"}
      UP: {apex: -1.19403, middle: -1.2319, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 3.98807, middle: 2.208, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 7.08991, middle: 3.92534, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.3238, middle: 10.3319, time: 0.583, rule: "anger.opening"}
      LW: {apex: 2.28788, middle: 2.3834, time: 0.25, rule: "anger.width"}
      UP: {apex: -1.19403, middle: -1.2319, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "o":
    "b":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 5.41998, middle: 4.956, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 17.543, middle: 13.2559, time: 0.286, rule: "anger.opening"}
      LW: {apex: -0.93152, middle: -0.9241, time: 0.486, rule: "anger.width"}
      UP: {apex: 0.532679, middle: 0.539102, time: 0.714, rule: "anger.width"}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.68599, middle: 3.498, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.55288, middle: 6.21866, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9046, middle: 12.2359, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.03804, middle: -1.06, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.72109, middle: 0.759601, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.52599, middle: 3.498, time: 0.364, rule: "anger.opening"}
      LLH: {apex: 8.04624, middle: 6.21866, time: 0.364, rule: "anger.opening"}
      JAW: {apex: 15.9446, middle: 12.9159, time: 0.364, rule: "anger.opening"}
      LW: {apex: -0.702569, middle: -0.61, time: 0.705, rule: "anger.width"}
      UP: {apex: 0.65109, middle: 0.5146, time: 0.614, rule: "anger.width"}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.46433, middle: 1.3686, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, time: 0.45, rule: "anger.width"}
      UP: {apex: 1.08208, middle: 1.2251, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 5.41998, middle: 4.956, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 9.63552, middle: 8.81064, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 17.543, middle: 13.2559, time: 0.286, rule: "anger.opening"}
      LW: {apex: -0.93152, middle: -0.9241, time: 0.486, rule: "anger.width"}
      UP: {apex: 0.532679, middle: 0.539102, time: 0.714, rule: "anger.width"}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "u":
    "b":
      ULH: {apex: 2.4949, middle: 2.916, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.43537, middle: 5.184, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.0519, middle: 9.65192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.40514, middle: -3.5566, time: 0.705, rule: "anger.width"}
      UP: {apex: 1.69235, middle: 1.7431, time: 0.614, rule: "anger.width"}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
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
    "j":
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
    "s":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.235, rule: "anger.opening"}
      LW: {apex: -2.73632, middle: -3.1066, time: 0.294, rule: "anger.width"}
      UP: {apex: 2.71045, middle: 2.7931, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.2, rule: "anger.opening"}
      LW: {apex: -3.59615, middle: -3.7366, time: 0.45, rule: "anger.width"}
      UP: {apex: 2.00588, middle: 2.1281, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "anger.opening"}
      LW: {apex: -3.41615, middle: -3.5566, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.815876, middle: 0.9381, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 3.39644, middle: 1.956, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.03811, middle: 3.47734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.6567, middle: 8.15592, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.23887, middle: -3.3136, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36748, middle: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 3.56796, middle: 3.264, time: 0.371, rule: "anger.opening"}
      LLH: {apex: 6.34304, middle: 5.80266, time: 0.371, rule: "anger.opening"}
      JAW: {apex: 11.766, middle: 9.51592, time: 0.286, rule: "anger.opening"}
      LW: {apex: -3.36561, middle: -3.4666, time: 0.486, rule: "anger.width"}
      UP: {apex: 1.4281, middle: 1.4631, time: 0.714, rule: "anger.width"}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "anger.opening"}
      LW: {apex: -3.41615, middle: -3.5566, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.815876, middle: 0.9381, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 3.41382, middle: 2.832, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 6.06902, middle: 5.03466, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 10.9808, middle: 8.63192, time: 0.45, rule: "anger.opening"}
      LW: {apex: -3.41615, middle: -3.5566, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.815876, middle: 0.9381, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɛ":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.87794, middle: -2.0716, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.112127, middle: 0.350101, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 6.25262, middle: 5.484, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 20.2249, middle: 15.7039, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.04649, middle: 2.1584, time: 0.36, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɪ":
    "b":
      ULH: {apex: 4.25576, middle: 3.708, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.5658, middle: 6.592, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8364, middle: 13.4599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.68929, middle: 1.811, time: 0.65, rule: "anger.width"}
      UP: {apex: -0.422307, middle: -0.440899, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "j":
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
    "s":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: -1.87794, middle: -2.0716, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.112127, middle: 0.350101, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 5.48011, middle: 4.992, time: 0.44, rule: "anger.opening"}
      LLH: {apex: 9.7424, middle: 8.87464, time: 0.44, rule: "anger.opening"}
      JAW: {apex: 18.4362, middle: 17.0299, time: 0.44, rule: "anger.opening"}
      LW: {apex: 1.86973, middle: 2.0225, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.48, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 6.25262, middle: 5.484, time: 0.42, rule: "anger.opening"}
      LLH: {apex: 11.1158, middle: 9.74936, time: 0.42, rule: "anger.opening"}
      JAW: {apex: 20.2249, middle: 15.7039, time: 0.42, rule: "anger.opening"}
      LW: {apex: 2.04649, middle: 2.1584, time: 0.36, rule: "anger.width"}
      UP: {apex: -0.756867, middle: -0.734897, time: 0.4, rule: "anger.width"}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.93538, middle: 3.41772, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 8.774, middle: 6.07594, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 16.1353, middle: 13.1842, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.96494, middle: 1.9784, time: 0.25, rule: "anger.width"}
      UP: {apex: -0.776153, middle: -0.748896, time: 0.55, rule: "anger.width"}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.78392, time: 0.533, rule: "anger.opening"}
      LW: {apex: 1.8056, time: 0.6, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.467, rule: "anger.width"}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.29512, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.47841, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.10049, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.357, rule: "anger.width"}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.24024, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.20487, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.17291, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.39538, time: 0.786, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.357, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.855997, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.52177, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.50789, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.96877, time: 0.625, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.375, rule: "anger.width"}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "u":
      ULH: {apex: -0.361993, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.643544, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.23187, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.625, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.375, rule: "anger.width"}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.35, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.4, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.78392, time: 0.533, rule: "anger.opening"}
      LW: {apex: 1.8056, time: 0.6, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.467, rule: "anger.width"}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.29512, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.30244, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.47841, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.10049, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.357, rule: "anger.width"}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.09453, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.412, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.824, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.647, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "f":
    "a":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "j":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "k":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "l":
    "a":
      ULH: {apex: 4.656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.6988, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.3, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.17228, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 14.2079, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.2256, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 3.68856, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 6.55744, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 13.0519, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.7524, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 3.83533, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 6.81837, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 12.8819, time: 0.556, rule: "anger.opening"}
      LW: {apex: -0.91592, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.504689, time: 0.833, rule: "anger.width"}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.01466, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 5.3594, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 10.3999, time: 0.556, rule: "anger.opening"}
      LW: {apex: -3.53063, time: 0.556, rule: "anger.width"}
      UP: {apex: 1.51577, time: 0.833, rule: "anger.width"}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.6988, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.3, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.17228, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 14.2079, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.2256, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.97866, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.390218, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.18388, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.16358, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.942798, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.13723, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.02174, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.34851, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.49538, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.817093, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.45261, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.5567, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.523738, time: 0.688, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.403656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.717611, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.13474, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.43769, time: 0.688, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.23053, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.18761, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 2.97866, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.390218, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.18388, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.10467, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 3.16358, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.942798, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 3.0042, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.425436, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.6, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.40347, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.50686, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.960406, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.31356, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.33523, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.00954, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.49538, time: 0.786, rule: "anger.width"}
      UP: {apex: -1.1969, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -1.01083, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -1.79702, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 4.201, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.153082, time: 0.875, rule: "anger.width"}
      UP: {apex: 0.553099, time: 0.75, rule: "anger.width"}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.528283, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.939169, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.3978, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.731599, time: 0.875, rule: "anger.width"}
      UP: {apex: 1.2531, time: 0.75, rule: "anger.width"}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.49337, time: 0.533, rule: "anger.opening"}
      LLH: {apex: -2.65488, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 3.0042, time: 0.533, rule: "anger.opening"}
      LW: {apex: 0.425436, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.146901, time: 0.6, rule: "anger.width"}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.40347, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -2.49505, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 2.50686, time: 0.5, rule: "anger.opening"}
      LW: {apex: 0.960406, time: 0.786, rule: "anger.width"}
      UP: {apex: -0.671901, time: 0.286, rule: "anger.width"}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "s":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.09453, time: 0.35, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.35, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.7, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "a":
      ULH: {apex: 2.45197, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.35905, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.03899, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.95421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.47415, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.85436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.12577, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.33453, time: 0.438, rule: "anger.opening"}
      LLH: {apex: 4.15028, time: 0.438, rule: "anger.opening"}
      JAW: {apex: 7.71408, time: 0.438, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.875, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.688, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.45197, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.35905, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.03899, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.95421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.47415, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.85436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "tʃ":
    "a":
      ULH: {apex: 1.93638, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.73436, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.86918, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.37758, time: 0.45, rule: "anger.width"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.04233, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 3.6308, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 6.37924, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.90761, time: 0.571, rule: "anger.width"}
      UP: {apex: 1.08957, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.14827, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 3.81915, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 6.02411, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.94604, time: 0.571, rule: "anger.width"}
      UP: {apex: 0.801559, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 1.99418, time: 0.4, rule: "anger.opening"}
      LLH: {apex: 3.54521, time: 0.4, rule: "anger.opening"}
      JAW: {apex: 5.97944, time: 0.4, rule: "anger.opening"}
      LW: {apex: -2.62289, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.18368, time: 0.4, rule: "anger.width"}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 2.05198, time: 0.4, rule: "anger.opening"}
      LLH: {apex: 3.64797, time: 0.4, rule: "anger.opening"}
      JAW: {apex: 5.22451, time: 0.4, rule: "anger.opening"}
      LW: {apex: -3.3766, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.98979, time: 0.4, rule: "anger.width"}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 1.93638, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.73436, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.86918, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.37758, time: 0.45, rule: "anger.width"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.04233, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 3.6308, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 6.37924, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.90761, time: 0.571, rule: "anger.width"}
      UP: {apex: 1.08957, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
  "w":
    "a":
      ULH: {apex: 1.8903, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.36054, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.13624, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.10515, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.604983, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.46486, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.60419, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.66033, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.8462, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.544041, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.03942, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 1.84786, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.18441, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.58724, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.4831, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 1.47862, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 2.62864, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.61852, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.52057, time: 0.733, rule: "anger.width"}
      UP: {apex: 1.38709, time: 0.667, rule: "anger.width"}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.06692, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.89675, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.10079, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.93599, time: 0.733, rule: "anger.width"}
      UP: {apex: 2.16921, time: 0.667, rule: "anger.width"}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 1.8903, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.36054, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.13624, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.10515, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.604983, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.46486, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.60419, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.66033, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.8462, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.544041, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "x":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ð":
    "a":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "ɣ":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɲ":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.7, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɾ":
    "a":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.92186, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.75, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.875, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.875, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "i":
      ULH: {apex: 2.78826, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.95692, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.6455, time: 0.6, rule: "anger.opening"}
      LW: {apex: 2.6624, time: 0.7, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.5469, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.52784, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 9.07893, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.96092, time: 0.267, rule: "anger.width"}
      UP: {apex: 0.294689, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.03838, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 3.62378, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 6.63309, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.44063, time: 0.267, rule: "anger.width"}
      UP: {apex: 1.09577, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.05544, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.4319, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.5248, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.5188, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.375, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.92186, time: 0.75, rule: "anger.opening"}
      LLH: {apex: 5.19441, time: 0.75, rule: "anger.opening"}
      JAW: {apex: 11.0851, time: 0.75, rule: "anger.opening"}
      LW: {apex: 2.0906, time: 0.875, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.875, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
  "ʎ":
    "a":
      ULH: {apex: 4.656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.6988, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.3, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 4.17228, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 14.2079, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.2256, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 3.68856, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 6.55744, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 13.0519, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.7524, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.45059, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 3.83533, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 6.81837, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 12.8819, time: 0.556, rule: "anger.opening"}
      LW: {apex: -0.91592, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.504689, time: 0.833, rule: "anger.width"}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.01466, time: 0.556, rule: "anger.opening"}
      LLH: {apex: 5.3594, time: 0.556, rule: "anger.opening"}
      JAW: {apex: 10.3999, time: 0.556, rule: "anger.opening"}
      LW: {apex: -3.53063, time: 0.556, rule: "anger.width"}
      UP: {apex: 1.51577, time: 0.833, rule: "anger.width"}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 4.656, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 8.27736, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.6988, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.506387, time: 0.3, rule: "anger.width"}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 4.17228, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 7.41738, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 14.2079, time: 0.533, rule: "anger.opening"}
      LW: {apex: 2.2256, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.97849, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "ʝ":
    "a":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.45646, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 2.58926, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.66977, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.23246, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.828403, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.09453, time: 0.35, rule: "anger.opening"}
      LLH: {apex: 3.72362, time: 0.35, rule: "anger.opening"}
      JAW: {apex: 7.37407, time: 0.35, rule: "anger.opening"}
      LW: {apex: -0.97443, time: 0.7, rule: "anger.width"}
      UP: {apex: 0.866497, time: 0.55, rule: "anger.width"}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 2.2171, time: 0.412, rule: "anger.opening"}
      LLH: {apex: 3.94151, time: 0.412, rule: "anger.opening"}
      JAW: {apex: 5.02921, time: 0.412, rule: "anger.opening"}
      LW: {apex: -3.50758, time: 0.824, rule: "anger.width"}
      UP: {apex: 1.98038, time: 0.647, rule: "anger.width"}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 1.97196, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.50571, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.35894, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.55873, time: 0.417, rule: "anger.width"}
      UP: {apex: -0.247387, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.71421, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.04749, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.51436, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.89559, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.537895, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "β":
    "a":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "θ":
    "a":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5, rule: "anger.opening"}
      LLH: {apex: -0.250102, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.79779, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.48538, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.846901, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.567618, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.0091, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 5.17869, time: 0.533, rule: "anger.opening"}
      LW: {apex: -0.92377, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.409861, time: 0.667, rule: "anger.width"}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 0.97832, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 1.73923, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 4.88515, time: 0.533, rule: "anger.opening"}
      LW: {apex: -3.74314, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.9731, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.156919, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 0.278967, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 5.47223, time: 0.571, rule: "anger.opening"}
      LW: {apex: 1.8956, time: 0.524, rule: "anger.width"}
      UP: {apex: -0.153377, time: 0.667, rule: "anger.width"}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0221861, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 0.0394426, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.63501, time: 0.357, rule: "anger.opening"}
      LW: {apex: 2.19049, time: 0.429, rule: "anger.width"}
      UP: {apex: -0.500139, time: 0.714, rule: "anger.width"}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
