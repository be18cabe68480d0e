# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (anger), DERIVED from neutral.yaml by `moue kb derive-emotions`
# with the rules of rules/derive-emotions.yaml (each value names the rules that changed it).
# Do not edit by hand: edit the rules and re-run. A measured table can replace this file.
provenance:
  kind: derived
  source: "visemes/it/neutral.yaml (measured: Greta LipData.xml) transformed by rules/derive-emotions.yaml"
  rule: "moue kb derive-emotions --lang it: rules anger.opening, anger.width"
  notes: "Directions from published findings (phonetics.md §1.2); magnitudes proposed. Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "it"
emotion: anger
vowels:
  "E1":
    "S":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tS":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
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
    "z":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "O1":
    "S":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.588, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 0.694333, middle: 1.0536, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "g":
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
    "r":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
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
    "tS":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.46433, middle: 1.3686, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, time: 0.45, rule: "anger.width"}
      UP: {apex: 1.08208, middle: 1.2251, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "a":
    "S":
      ULH: {apex: 3.14962, middle: 3.13296, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.59934, middle: 5.5697, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.90518, middle: -1.0816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "b":
      ULH: {apex: 2.62194, middle: 2.04, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.66123, middle: 3.62666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.6164, middle: 3.36, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 6.42915, middle: 5.97334, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.28876, middle: 2.904, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.84668, middle: 5.16266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.51403, middle: 1.3934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.99629, middle: 3.864, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.10451, middle: 6.86934, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 3.99629, middle: 3.864, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.10451, middle: 6.86934, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.392, middle: 4.344, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.808, middle: 7.72266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 15.3639, middle: 15.2279, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.3934, middle: 1.4834, time: 0.35, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.62194, middle: 2.04, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.66123, middle: 3.62666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.5786, middle: 4.27992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.99629, middle: 3.864, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.10451, middle: 6.86934, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.10194, middle: 2.52, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.51456, middle: 4.48, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.2586, middle: 9.03992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 1.2566, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.244469, middle: -0.195899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.10194, middle: 2.52, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.51456, middle: 4.48, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.9386, middle: 5.63992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.10443, middle: 0.896598, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.202469, middle: -0.125899, time: 0.7, rule: "anger.width"}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.99629, middle: 3.864, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.10451, middle: 6.86934, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 14.8463, middle: 14.0039, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.01443, middle: 1.1666, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.277472, middle: -0.237898, time: 0.571, rule: "anger.width"}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.6164, middle: 3.36, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 6.42915, middle: 5.97334, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.6164, middle: 3.36, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 6.42915, middle: 5.97334, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tS":
      ULH: {apex: 3.14962, middle: 3.13296, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.59934, middle: 5.5697, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.3551, middle: 12.0999, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.90518, middle: -1.0816, time: 0.25, rule: "anger.width"}
      UP: {apex: 0.082034, middle: 0.343102, time: 0.25, rule: "anger.width"}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "v":
      ULH: {apex: 3.28876, middle: 2.904, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.84668, middle: 5.16266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.51403, middle: 1.3934, time: 0.556, rule: "anger.width"}
      UP: {apex: -0.278529, middle: -0.1889, time: 0.111, rule: "anger.width"}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.28876, middle: 2.904, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.84668, middle: 5.16266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.3223, middle: 12.6439, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.83403, middle: -2.2066, time: 0.556, rule: "anger.width"}
      UP: {apex: 0.28529, middle: 0.4789, time: 0.111, rule: "anger.width"}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.6164, middle: 3.36, time: 0.583, rule: "anger.opening"}
      LLH: {apex: 6.42915, middle: 5.97334, time: 0.583, rule: "anger.opening"}
      JAW: {apex: 13.0409, middle: 12.3719, time: 0.583, rule: "anger.opening"}
      LW: {apex: 1.21431, middle: 1.3034, time: 0.833, rule: "anger.width"}
      UP: {apex: -0.411726, middle: -0.2869, time: 0.667, rule: "anger.width"}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "a1":
    "S":
      ULH: {apex: 6.86062, middle: 5.928, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "g":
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
    "r":
      ULH: {apex: 6.87575, middle: 6.0, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 12.2236, middle: 10.6666, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 22.575, middle: 20.2599, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.23906, middle: 1.4366, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.362744, middle: -0.384897, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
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
    "tS":
      ULH: {apex: 6.86062, middle: 5.928, time: 0.514, rule: "anger.opening"}
      LLH: {apex: 12.1966, middle: 10.5386, time: 0.514, rule: "anger.opening"}
      JAW: {apex: 21.5852, middle: 19.4439, time: 0.514, rule: "anger.opening"}
      LW: {apex: -1.1037, middle: -1.3516, time: 0.143, rule: "anger.width"}
      UP: {apex: 0.218218, middle: -0.0558965, time: 0.514, rule: "anger.width"}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.642, middle: 1.5734, time: 0.32, rule: "anger.width"}
      UP: {apex: -0.358281, middle: -0.265897, time: 0.72, rule: "anger.width"}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.88267, middle: 4.62744, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 10.4581, middle: 8.22656, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 18.9468, middle: 16.0364, time: 0.6, rule: "anger.opening"}
      LW: {apex: -2.228, middle: -2.4766, time: 0.32, rule: "anger.width"}
      UP: {apex: 0.158281, middle: 0.322103, time: 0.72, rule: "anger.width"}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 6.49826, middle: 5.448, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 11.5525, middle: 9.68536, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 21.575, middle: 18.3559, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.41257, middle: 1.5284, time: 0.3, rule: "anger.width"}
      UP: {apex: -0.502744, middle: -0.314897, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "e":
    "S":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.170237, middle: 0.429901, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.175807, middle: 0.368497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "b":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.403622, middle: -0.398899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.156113, middle: -0.172498, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.712402, middle: -0.647399, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.381361, middle: -0.331502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.664077, middle: -0.650899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.873792, middle: -0.996503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.645275, middle: -0.622898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.338336, middle: -0.306502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.645275, middle: -0.622898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.338336, middle: -0.306502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 4.05306, middle: 4.0104, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 7.20544, middle: 7.1296, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 13.9689, middle: 13.9189, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.94266, middle: 2.0234, time: 0.45, rule: "anger.width"}
      UP: {apex: -0.645275, middle: -0.622898, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.338336, middle: -0.306502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.57, middle: 2.124, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.56889, middle: 3.776, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3295, middle: 6.81292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.403622, middle: -0.398899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.156113, middle: -0.172498, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.645275, middle: -0.622898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.338336, middle: -0.306502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.81, middle: 2.364, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.99555, middle: 4.20266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.6695, middle: 9.19292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.48787, middle: 1.631, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.403622, middle: -0.398899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.156113, middle: -0.172498, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.93, middle: 2.364, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 5.20889, middle: 4.20266, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.1795, middle: 7.49292, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.43656, middle: 1.3106, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.45262, middle: -0.346399, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.1042, middle: -0.085998, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.76332, middle: 3.684, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.69035, middle: 6.54934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.9784, middle: 13.4939, time: 0.467, rule: "anger.opening"}
      LW: {apex: 1.70818, middle: 1.82, time: 0.667, rule: "anger.width"}
      UP: {apex: -0.645275, middle: -0.622898, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.338336, middle: -0.306502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.712402, middle: -0.647399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.381361, middle: -0.331502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.712402, middle: -0.647399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.381361, middle: -0.331502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tS":
      ULH: {apex: 3.23561, middle: 3.15048, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.7522, middle: 5.60086, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 10.7399, middle: 10.1619, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.86202, middle: -1.1041, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.170237, middle: 0.429901, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.175807, middle: 0.368497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "v":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.81532, middle: 1.7984, time: 0.5, rule: "anger.width"}
      UP: {apex: -0.664077, middle: -0.650899, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.873792, middle: -0.996503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.76351, middle: 2.448, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.9129, middle: 4.352, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 11.8252, middle: 11.1819, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.50532, middle: -2.1616, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.247831, middle: 0.383001, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.276208, middle: 0.453497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.17049, middle: 2.958, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.63642, middle: 5.25866, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 12.0884, middle: 11.6069, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.57108, middle: 1.5455, time: 0.4, rule: "anger.width"}
      UP: {apex: -0.712402, middle: -0.647399, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.381361, middle: -0.331502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "e1":
    "S":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "t":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.76852, middle: 1.7309, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tS":
      ULH: {apex: 5.7338, middle: 5.172, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 10.1934, middle: 9.19464, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.9734, middle: 17.1659, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.09629, middle: -1.4641, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.131714, middle: 0.094603, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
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
    "z":
      ULH: {apex: 5.35742, middle: 4.74, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 9.52432, middle: 8.42664, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 18.0272, middle: 15.6699, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.31852, middle: 1.2809, time: 0.457, rule: "anger.width"}
      UP: {apex: -0.826867, middle: -0.699897, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "i":
    "S":
      ULH: {apex: 3.3216, middle: 3.168, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.90506, middle: 5.632, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.81887, middle: -1.1266, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.258441, middle: 0.516699, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "b":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.87131, middle: 2.0054, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.92784, middle: 1.7876, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.5, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.11661, middle: 2.2034, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.04963, middle: -1.1129, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 2.40192, middle: 2.4734, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 2.40192, middle: 2.4734, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.71412, middle: 3.6768, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 6.60287, middle: 6.53654, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 12.5739, middle: 12.6099, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.49192, middle: 2.5634, time: 0.45, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.55, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.87131, middle: 2.0054, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 2.40192, middle: 2.4734, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0803, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.87131, middle: 2.0054, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.562773, middle: -0.601899, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.75806, middle: 2.208, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.90322, middle: 3.92534, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.4203, middle: 9.34592, time: 0.5, rule: "anger.opening"}
      LW: {apex: 1.76869, middle: 1.7246, time: 0.643, rule: "anger.width"}
      UP: {apex: -0.702771, middle: -0.5669, time: 0.143, rule: "anger.width"}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 13.1106, middle: 12.9839, time: 0.467, rule: "anger.opening"}
      LW: {apex: 2.40192, middle: 2.4734, time: 0.667, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.733, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.92784, middle: 1.7876, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.92784, middle: 1.7876, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tS":
      ULH: {apex: 3.3216, middle: 3.168, time: 0.667, rule: "anger.opening"}
      LLH: {apex: 5.90506, middle: 5.632, time: 0.667, rule: "anger.opening"}
      JAW: {apex: 9.12467, middle: 8.22392, time: 0.667, rule: "anger.opening"}
      LW: {apex: -0.81887, middle: -1.1266, time: 0.733, rule: "anger.width"}
      UP: {apex: 0.258441, middle: 0.516699, time: 0.2, rule: "anger.width"}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "v":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: 2.11661, middle: 2.2034, time: 0.5, rule: "anger.width"}
      UP: {apex: -1.04963, middle: -1.1129, time: 0.333, rule: "anger.width"}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.3281, middle: 9.71992, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.17661, middle: -2.1166, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.210373, middle: 0.287101, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 11.1359, middle: 10.8419, time: 0.6, rule: "anger.opening"}
      LW: {apex: 1.92784, middle: 1.7876, time: 0.4, rule: "anger.width"}
      UP: {apex: -1.01308, middle: -1.0079, time: 0.2, rule: "anger.width"}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "i1":
    "S":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.08887, middle: -1.5766, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.04521, middle: 0.245103, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "t":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 2.12447, middle: 1.9334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tS":
      ULH: {apex: 4.60698, middle: 4.416, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 8.19016, middle: 7.85066, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 16.3616, middle: 14.8879, time: 0.429, rule: "anger.opening"}
      LW: {apex: -1.08887, middle: -1.5766, time: 0.457, rule: "anger.width"}
      UP: {apex: 0.04521, middle: 0.245103, time: 0.486, rule: "anger.width"}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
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
    "z":
      ULH: {apex: 4.21659, middle: 4.032, time: 0.429, rule: "anger.opening"}
      LLH: {apex: 7.49616, middle: 7.168, time: 0.429, rule: "anger.opening"}
      JAW: {apex: 14.4794, middle: 12.9839, time: 0.429, rule: "anger.opening"}
      LW: {apex: 1.22447, middle: 1.0334, time: 0.457, rule: "anger.width"}
      UP: {apex: -1.15099, middle: -1.0849, time: 0.486, rule: "anger.width"}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "o":
    "S":
      ULH: {apex: 2.7379, middle: 2.70408, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.86738, middle: 4.80726, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.79138, middle: 8.43132, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.57384, middle: -1.8916, time: 0.75, rule: "anger.width"}
      UP: {apex: 1.33306, middle: 1.3231, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.43271, middle: 1.4935, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "b":
      ULH: {apex: 2.50258, middle: 2.076, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.44902, middle: 3.69066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.39709, middle: 6.08192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.02069, middle: -0.9925, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.631326, middle: 0.668602, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.475367, middle: 0.520001, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.1138, middle: 2.9652, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 5.53565, middle: 5.27146, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 10.2924, middle: 9.75392, time: 0.571, rule: "anger.opening"}
      LW: {apex: -0.721145, middle: -0.8116, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.609688, middle: 0.6896, time: 0.357, rule: "anger.width"}
      LP: {apex: 0.447101, middle: 0.518499, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.89521, middle: 2.64, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.14703, middle: 4.69334, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.4591, middle: 9.97492, time: 0.6, rule: "anger.opening"}
      LW: {apex: -0.774635, middle: -0.9691, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.234756, middle: 0.339601, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.0074765, middle: -0.246502, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 3.28278, middle: 3.2148, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.83605, middle: 5.7152, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 11.1602, middle: 11.2839, time: 0.467, rule: "anger.opening"}
      LW: {apex: -0.82109, middle: -0.88, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.57636, middle: 0.465603, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.701902, middle: 0.513498, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.28278, middle: 3.2148, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.83605, middle: 5.7152, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 11.1602, middle: 11.2839, time: 0.467, rule: "anger.opening"}
      LW: {apex: -0.82109, middle: -0.88, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.57636, middle: 0.465603, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.701902, middle: 0.513498, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.73978, middle: 3.708, time: 0.267, rule: "anger.opening"}
      LLH: {apex: 6.6485, middle: 6.592, time: 0.267, rule: "anger.opening"}
      JAW: {apex: 12.2448, middle: 12.0863, time: 0.4, rule: "anger.opening"}
      LW: {apex: -0.90183, middle: -0.9466, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.54136, middle: 0.570602, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.451902, middle: 0.488497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.50258, middle: 2.076, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.44902, middle: 3.69066, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.39709, middle: 6.08192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.02069, middle: -0.9925, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.631326, middle: 0.668602, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.475367, middle: 0.520001, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.28278, middle: 3.2148, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.83605, middle: 5.7152, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 11.1602, middle: 11.2839, time: 0.467, rule: "anger.opening"}
      LW: {apex: -0.82109, middle: -0.88, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.57636, middle: 0.465603, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.701902, middle: 0.513498, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.74258, middle: 2.316, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.87569, middle: 4.11734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 9.73709, middle: 8.46192, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.02069, middle: -0.9925, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.631326, middle: 0.668602, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.475367, middle: 0.520001, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.74258, middle: 2.316, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.87569, middle: 4.11734, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 10.0771, middle: 6.76192, time: 0.625, rule: "anger.opening"}
      LW: {apex: -0.525693, middle: -0.497499, time: 0.562, rule: "anger.width"}
      UP: {apex: 0.547326, middle: 0.528601, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.425366, middle: 0.365, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.28278, middle: 3.2148, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 5.83605, middle: 5.7152, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 11.1602, middle: 11.2839, time: 0.467, rule: "anger.opening"}
      LW: {apex: -0.82109, middle: -0.88, time: 0.6, rule: "anger.width"}
      UP: {apex: 0.57636, middle: 0.465603, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.701902, middle: 0.513498, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.1138, middle: 2.9652, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 5.53565, middle: 5.27146, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 10.2924, middle: 9.75392, time: 0.571, rule: "anger.opening"}
      LW: {apex: -0.721145, middle: -0.8116, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.609688, middle: 0.6896, time: 0.357, rule: "anger.width"}
      LP: {apex: 0.447101, middle: 0.518499, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.1138, middle: 2.9652, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 5.53565, middle: 5.27146, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 10.2924, middle: 9.75392, time: 0.571, rule: "anger.opening"}
      LW: {apex: -0.721145, middle: -0.8116, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.609688, middle: 0.6896, time: 0.357, rule: "anger.width"}
      LP: {apex: 0.447101, middle: 0.518499, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tS":
      ULH: {apex: 2.7379, middle: 2.70408, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.86738, middle: 4.80726, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.79138, middle: 8.43132, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.57384, middle: -1.8916, time: 0.75, rule: "anger.width"}
      UP: {apex: 1.22806, middle: 1.3931, time: 0.5, rule: "anger.width"}
      LP: {apex: 0.932715, middle: 1.0435, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.89521, middle: 2.64, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 5.14703, middle: 4.69334, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 10.4591, middle: 9.97492, time: 0.6, rule: "anger.opening"}
      LW: {apex: -0.774635, middle: -0.9691, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.234756, middle: 0.339601, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.0074765, middle: -0.246502, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 2.89521, middle: 2.64, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 5.14703, middle: 4.69334, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 10.4591, middle: 9.97492, time: 0.733, rule: "anger.opening"}
      LW: {apex: -2.67367, middle: -2.9041, time: 0.667, rule: "anger.width"}
      UP: {apex: 1.11167, middle: 1.2685, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.832478, middle: 0.953498, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "z":
      ULH: {apex: 3.1138, middle: 2.9652, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 5.53565, middle: 5.27146, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 10.2924, middle: 9.75392, time: 0.571, rule: "anger.opening"}
      LW: {apex: -0.721145, middle: -0.8116, time: 0.643, rule: "anger.width"}
      UP: {apex: 0.609688, middle: 0.6896, time: 0.357, rule: "anger.width"}
      LP: {apex: 0.447101, middle: 0.518499, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "o1":
    "S":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.588, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 0.694333, middle: 1.0536, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "g":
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
    "r":
      ULH: {apex: 5.1361, middle: 3.978, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 9.1308, middle: 7.072, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 17.1159, middle: 14.2079, time: 0.5, rule: "anger.opening"}
      LW: {apex: -0.99991, middle: -0.9385, time: 0.5, rule: "anger.width"}
      UP: {apex: 0.50237, middle: 0.434101, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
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
    "tS":
      ULH: {apex: 5.06364, middle: 4.0788, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 9.002, middle: 7.2512, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 16.22, middle: 13.6299, time: 0.235, rule: "anger.opening"}
      LW: {apex: -1.92001, middle: -2.2291, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.46433, middle: 1.3686, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.45, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.45, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.45, rule: "anger.opening"}
      LW: {apex: -0.88708, middle: -0.9916, time: 0.45, rule: "anger.width"}
      UP: {apex: 0.228797, middle: 0.336103, time: 0.8, rule: "anger.width"}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.64825, middle: 3.72972, time: 0.2, rule: "anger.opening"}
      LLH: {apex: 8.26352, middle: 6.63062, time: 0.2, rule: "anger.opening"}
      JAW: {apex: 14.9638, middle: 12.3342, time: 0.2, rule: "anger.opening"}
      LW: {apex: -2.91208, middle: -3.1066, time: 0.45, rule: "anger.width"}
      UP: {apex: 1.08208, middle: 1.2251, time: 0.8, rule: "anger.width"}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.66622, middle: 4.044, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 8.29552, middle: 7.18934, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 14.8359, middle: 12.9669, time: 0.455, rule: "anger.opening"}
      LW: {apex: -1.00315, middle: -0.8791, time: 0.727, rule: "anger.width"}
      UP: {apex: 0.652394, middle: 0.784103, time: 0.606, rule: "anger.width"}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "u":
    "S":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.2425, middle: -2.7016, time: 0.75, rule: "anger.width"}
      UP: {apex: 2.58408, middle: 2.3031, time: 0.5, rule: "anger.width"}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "b":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.14582, middle: -3.2416, time: 0.562, rule: "anger.width"}
      UP: {apex: 1.50712, middle: 1.5331, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.643, rule: "anger.width"}
      UP: {apex: 1.6311, middle: 1.6661, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "anger.opening"}
      LW: {apex: -3.0633, middle: -3.3316, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.748041, middle: 0.868101, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.6, rule: "anger.width"}
      UP: {apex: 1.43019, middle: 1.1691, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.6, rule: "anger.width"}
      UP: {apex: 1.43019, middle: 1.1691, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.08755, middle: 3.072, time: 0.267, rule: "anger.opening"}
      LLH: {apex: 5.48898, middle: 5.46134, time: 0.267, rule: "anger.opening"}
      JAW: {apex: 9.12569, middle: 8.94472, time: 0.4, rule: "anger.opening"}
      LW: {apex: -3.19707, middle: -3.3766, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.36019, middle: 1.3791, time: 0.333, rule: "anger.width"}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.14582, middle: -3.2416, time: 0.562, rule: "anger.width"}
      UP: {apex: 1.50712, middle: 1.5331, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.6, rule: "anger.width"}
      UP: {apex: 1.43019, middle: 1.1691, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.14582, middle: -3.2416, time: 0.562, rule: "anger.width"}
      UP: {apex: 1.50712, middle: 1.5331, time: 0.625, rule: "anger.width"}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.3832, middle: 2.112, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.23681, middle: 3.75466, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 8.21552, middle: 7.88392, time: 0.625, rule: "anger.opening"}
      LW: {apex: -2.15582, middle: -1.8916, time: 0.562, rule: "anger.width"}
      UP: {apex: 1.29712, middle: 1.1831, time: 0.625, rule: "anger.width"}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.56927, middle: 2.5656, time: 0.467, rule: "anger.opening"}
      LLH: {apex: 4.56759, middle: 4.56106, time: 0.467, rule: "anger.opening"}
      JAW: {apex: 7.47403, middle: 8.56392, time: 0.467, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.6, rule: "anger.width"}
      UP: {apex: 1.43019, middle: 1.1691, time: 0.8, rule: "anger.width"}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.643, rule: "anger.width"}
      UP: {apex: 1.6311, middle: 1.6661, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.643, rule: "anger.width"}
      UP: {apex: 1.6311, middle: 1.6661, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tS":
      ULH: {apex: 2.32618, middle: 2.2752, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 4.13543, middle: 4.0448, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22767, middle: 4.76272, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.2425, middle: -2.7016, time: 0.75, rule: "anger.width"}
      UP: {apex: 2.37408, middle: 2.4431, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.6, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.6, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.6, rule: "anger.opening"}
      LW: {apex: -3.0633, middle: -3.3316, time: 0.667, rule: "anger.width"}
      UP: {apex: 0.748041, middle: 0.868101, time: 0.533, rule: "anger.width"}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 2.50165, middle: 2.376, time: 0.533, rule: "anger.opening"}
      LLH: {apex: 4.44738, middle: 4.224, time: 0.533, rule: "anger.opening"}
      JAW: {apex: 7.59585, middle: 7.30592, time: 0.733, rule: "anger.opening"}
      LW: {apex: -3.5133, middle: -3.6016, time: 0.667, rule: "anger.width"}
      UP: {apex: 1.93804, middle: 2.0581, time: 0.533, rule: "anger.width"}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "z":
      ULH: {apex: 2.6112, middle: 2.5704, time: 0.571, rule: "anger.opening"}
      LLH: {apex: 4.64214, middle: 4.5696, time: 0.571, rule: "anger.opening"}
      JAW: {apex: 7.54392, middle: 7.13592, time: 0.571, rule: "anger.opening"}
      LW: {apex: -2.6566, middle: -2.9266, time: 0.643, rule: "anger.width"}
      UP: {apex: 1.6311, middle: 1.6661, time: 0.357, rule: "anger.width"}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "u1":
    "S":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.588, rule: "anger.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.588, rule: "anger.opening"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.588, rule: "anger.opening"}
      LW: {apex: -2.73632, middle: -3.1066, time: 0.294, rule: "anger.width"}
      UP: {apex: 1.17045, middle: 2.1631, time: 0.235, rule: "anger.width"}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "t":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tS":
      ULH: {apex: 3.26665, middle: 2.2296, time: 0.294, rule: "anger.opening"}
      LLH: {apex: 5.80737, middle: 3.96374, time: 0.294, rule: "anger.opening"}
      JAW: {apex: 10.855, middle: 7.81592, time: 0.235, rule: "anger.opening"}
      LW: {apex: -2.73632, middle: -3.1066, time: 0.294, rule: "anger.width"}
      UP: {apex: 2.71045, middle: 2.7931, time: 0.235, rule: "anger.width"}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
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
    "z":
      ULH: {apex: 2.83416, middle: 2.64, time: 0.455, rule: "anger.opening"}
      LLH: {apex: 5.03851, middle: 4.69334, time: 0.455, rule: "anger.opening"}
      JAW: {apex: 8.0968, middle: 7.57792, time: 0.455, rule: "anger.opening"}
      LW: {apex: -3.41887, middle: -3.2866, time: 0.727, rule: "anger.width"}
      UP: {apex: 1.80753, middle: 1.8831, time: 0.606, rule: "anger.width"}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
consonants:
  "S":
    "a":
      ULH: {apex: 1.93638, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.44245, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 6.73436, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.86918, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.37758, time: 0.45, rule: "anger.width"}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.92219, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.41724, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.0725, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.90761, time: 0.571, rule: "anger.width"}
      UP: {apex: 1.16731, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.90801, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.39202, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 7.41063, time: 0.5, rule: "anger.opening"}
      LW: {apex: -1.94604, time: 0.571, rule: "anger.width"}
      UP: {apex: 0.95704, time: 0.571, rule: "anger.width"}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 1.99418, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.54521, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.97944, time: 0.5, rule: "anger.opening"}
      LW: {apex: -2.62289, time: 0.5, rule: "anger.width"}
      UP: {apex: 1.83368, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 2.05198, time: 0.5, rule: "anger.opening"}
      LLH: {apex: 3.64797, time: 0.5, rule: "anger.opening"}
      JAW: {apex: 5.22451, time: 0.5, rule: "anger.opening"}
      LW: {apex: -3.3766, time: 0.5, rule: "anger.width"}
      UP: {apex: 2.28979, time: 0.5, rule: "anger.width"}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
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
  "g":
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
  "r":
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
  "tS":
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
  "v":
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
  "z":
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
