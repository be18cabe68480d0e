# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (neutral) of 'es', BUILT from the measured it table by
# `moue kb map-visemes --lang es` with the mapping of rules/es/visemes-from-it.yaml. Do not edit by hand.
provenance:
  kind: derived
  source: "visemes/it/neutral.yaml (measured: Greta LipData.xml)"
  rule: "phoneme-to-phoneme mapping and adjustments of rules/es/visemes-from-it.yaml"
  notes: "Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "es"
emotion: neutral
vowels:
  "a":
    "b":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 9.09, middle: 8.31, time: 0.5}
      LLH: {apex: 16.16, middle: 14.7733, time: 0.5}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5}
      LW: {apex: 1.30257, middle: 1.4184, time: 0.435}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.69636, middle: 4.5, time: 0.5}
      LLH: {apex: 11.9046, middle: 8.0, time: 0.5}
      JAW: {apex: 22.9146, middle: 18.2352, time: 0.5}
      LW: {apex: 0.99, middle: 0.966599, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "tʃ":
      ULH: {apex: 8.57578, middle: 7.41, time: 0.514}
      LLH: {apex: 15.2458, middle: 13.1733, time: 0.514}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: -2.428, middle: -2.6766, time: 0.32}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 9.09, middle: 8.31, time: 0.5}
      LLH: {apex: 16.16, middle: 14.7733, time: 0.5}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5}
      LW: {apex: 1.30257, middle: 1.4184, time: 0.435}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "β":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "e":
    "b":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.9197, middle: 4.485, time: 0.75}
      LLH: {apex: 10.5239, middle: 7.97333, time: 0.75}
      JAW: {apex: 19.8546, middle: 17.0352, time: 0.75}
      LW: {apex: 1.32523, middle: 1.2456, time: 0.65}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.11852, middle: 1.0809, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "i":
    "b":
      ULH: {apex: 4.54305, middle: 4.17, time: 0.5}
      LLH: {apex: 8.07653, middle: 7.41333, time: 0.5}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 6.54154, middle: 5.4, time: 0.42}
      LLH: {apex: 11.6294, middle: 9.6, time: 0.42}
      JAW: {apex: 20.1527, middle: 16.9552, time: 0.42}
      LW: {apex: 2.39041, middle: 2.4984, time: 0.36}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.4}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 4.54305, middle: 4.17, time: 0.5}
      LLH: {apex: 8.07653, middle: 7.41333, time: 0.5}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 4.54305, middle: 4.17, time: 0.5}
      LLH: {apex: 8.07653, middle: 7.41333, time: 0.5}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.14305, middle: 4.47, time: 0.75}
      LLH: {apex: 9.14319, middle: 7.94667, time: 0.75}
      JAW: {apex: 16.7945, middle: 15.8352, time: 0.75}
      LW: {apex: 1.66047, middle: 1.5246, time: 0.65}
      UP: {apex: -0.697442, middle: -0.536899, time: 0.5}
      LP: {apex: -0.312538, middle: -0.3815, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 5.75872, middle: 5.52, time: 0.429}
      LLH: {apex: 10.2377, middle: 9.81333, time: 0.429}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: -1.72788, middle: -1.8666, time: 0.25}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 6.54154, middle: 5.4, time: 0.42}
      LLH: {apex: 11.6294, middle: 9.6, time: 0.42}
      JAW: {apex: 20.1527, middle: 16.9552, time: 0.42}
      LW: {apex: 2.39041, middle: 2.4984, time: 0.36}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.4}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.02447, middle: 0.8334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "o":
    "b":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.77498, middle: 6.195, time: 0.371}
      LLH: {apex: 12.0444, middle: 11.0133, time: 0.371}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -1.13152, middle: -1.1241, time: 0.486}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.65749, middle: 4.3725, time: 0.364}
      LLH: {apex: 10.0578, middle: 7.77333, time: 0.364}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364}
      LW: {apex: -0.902569, middle: -0.81, time: 0.705}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 6.32955, middle: 5.0985, time: 0.294}
      LLH: {apex: 11.2525, middle: 9.064, time: 0.294}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.235}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294}
      UP: {apex: 1.56433, middle: 1.4686, time: 0.235}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.2}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.2}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.2}
      LW: {apex: -3.11208, middle: -3.3066, time: 0.45}
      UP: {apex: 1.18208, middle: 1.3251, time: 0.8}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 6.77498, middle: 6.195, time: 0.371}
      LLH: {apex: 12.0444, middle: 11.0133, time: 0.371}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286}
      LW: {apex: -1.13152, middle: -1.1241, time: 0.486}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "u":
    "b":
      ULH: {apex: 3.11862, middle: 3.645, time: 0.5}
      LLH: {apex: 5.54421, middle: 6.48, time: 0.5}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.45}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.45}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.45995, middle: 4.08, time: 0.371}
      LLH: {apex: 7.9288, middle: 7.25333, time: 0.371}
      JAW: {apex: 13.8423, middle: 11.1952, time: 0.286}
      LW: {apex: -3.56561, middle: -3.6666, time: 0.486}
      UP: {apex: 1.5281, middle: 1.5631, time: 0.714}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 3.11862, middle: 3.645, time: 0.5}
      LLH: {apex: 5.54421, middle: 6.48, time: 0.5}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.11862, middle: 3.645, time: 0.5}
      LLH: {apex: 5.54421, middle: 6.48, time: 0.5}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.61862, middle: 4.245, time: 0.364}
      LLH: {apex: 8.21088, middle: 7.54667, time: 0.364}
      JAW: {apex: 14.6022, middle: 12.1552, time: 0.364}
      LW: {apex: -2.79514, middle: -2.5866, time: 0.705}
      UP: {apex: 1.65235, middle: 1.3531, time: 0.614}
      LP: {apex: 1.03468, middle: 0.8685, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "t":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "tʃ":
      ULH: {apex: 4.08331, middle: 2.787, time: 0.294}
      LLH: {apex: 7.25921, middle: 4.95467, time: 0.294}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.235}
      LW: {apex: -2.93632, middle: -3.3066, time: 0.294}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.2}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.2}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.2}
      LW: {apex: -3.79615, middle: -3.9366, time: 0.45}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ð":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.45}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.45}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɲ":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɾ":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʎ":
      ULH: {apex: 4.45995, middle: 4.08, time: 0.371}
      LLH: {apex: 7.9288, middle: 7.25333, time: 0.371}
      JAW: {apex: 13.8423, middle: 11.1952, time: 0.286}
      LW: {apex: -3.56561, middle: -3.6666, time: 0.486}
      UP: {apex: 1.5281, middle: 1.5631, time: 0.714}
      LP: {apex: 1.0185, middle: 1.0685, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "ʝ":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "β":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.45}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.45}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.45}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.45}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɛ":
    "b":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.9197, middle: 4.485, time: 0.75}
      LLH: {apex: 10.5239, middle: 7.97333, time: 0.75}
      JAW: {apex: 19.8546, middle: 17.0352, time: 0.75}
      LW: {apex: 1.32523, middle: 1.2456, time: 0.65}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.11852, middle: 1.0809, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ɪ":
    "b":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "f":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "j":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "k":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "l":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "p":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.9197, middle: 4.485, time: 0.75}
      LLH: {apex: 10.5239, middle: 7.97333, time: 0.75}
      JAW: {apex: 19.8546, middle: 17.0352, time: 0.75}
      LW: {apex: 1.32523, middle: 1.2456, time: 0.65}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "tʃ":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "w":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "x":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ð":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ɣ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɲ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ɾ":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "ʎ":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ʝ":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.11852, middle: 1.0809, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "β":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "θ":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
consonants:
  "b":
    "a":
      ULH: {apex: -1.35, time: 0.533}
      LLH: {apex: -2.4, time: 0.533}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 1.6056, time: 0.6}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.29512, time: 0.5}
      LLH: {apex: -2.30244, time: 0.5}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 1.90049, time: 0.786}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.24024, time: 0.5}
      LLH: {apex: -2.20487, time: 0.5}
      JAW: {apex: 2.55636, time: 0.5}
      LW: {apex: 2.19538, time: 0.786}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.855997, time: 0.5}
      LLH: {apex: -1.52177, time: 0.5}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -1.16877, time: 0.625}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "u":
      ULH: {apex: -0.361993, time: 0.5}
      LLH: {apex: -0.643544, time: 0.5}
      JAW: {apex: 4.97867, time: 0.5}
      LW: {apex: -3.94314, time: 0.625}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.35, time: 0.533}
      LLH: {apex: -2.4, time: 0.533}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 1.6056, time: 0.6}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.29512, time: 0.5}
      LLH: {apex: -2.30244, time: 0.5}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 1.90049, time: 0.786}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "a":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.61816, time: 0.412}
      LLH: {apex: 4.65452, time: 0.412}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -1.17443, time: 0.824}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "u":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "f":
    "a":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "j":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "k":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "l":
    "a":
      ULH: {apex: 5.82, time: 0.5}
      LLH: {apex: 10.3467, time: 0.5}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 1.4988, time: 0.3}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 5.21535, time: 0.533}
      LLH: {apex: 9.27173, time: 0.533}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.0256, time: 0.4}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 4.6107, time: 0.533}
      LLH: {apex: 8.1968, time: 0.533}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 2.5524, time: 0.4}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 4.79416, time: 0.556}
      LLH: {apex: 8.52296, time: 0.556}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -1.11592, time: 0.556}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.76833, time: 0.556}
      LLH: {apex: 6.69925, time: 0.556}
      JAW: {apex: 12.2352, time: 0.556}
      LW: {apex: -3.73063, time: 0.556}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 5.82, time: 0.5}
      LLH: {apex: 10.3467, time: 0.5}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 1.4988, time: 0.3}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 5.21535, time: 0.533}
      LLH: {apex: 9.27173, time: 0.533}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.0256, time: 0.4}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "m":
    "a":
      ULH: {apex: -1.23053, time: 0.533}
      LLH: {apex: -2.18761, time: 0.533}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.190218, time: 0.667}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.18388, time: 0.5}
      LLH: {apex: -2.10467, time: 0.5}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 0.742798, time: 0.5}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.13723, time: 0.5}
      LLH: {apex: -2.02174, time: 0.5}
      JAW: {apex: 3.93942, time: 0.5}
      LW: {apex: 1.29538, time: 0.5}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -0.817093, time: 0.5}
      LLH: {apex: -1.45261, time: 0.5}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.723738, time: 0.688}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.403656, time: 0.5}
      LLH: {apex: -0.717611, time: 0.5}
      JAW: {apex: 7.21734, time: 0.5}
      LW: {apex: -1.63769, time: 0.688}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.23053, time: 0.533}
      LLH: {apex: -2.18761, time: 0.533}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.190218, time: 0.667}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.18388, time: 0.5}
      LLH: {apex: -2.10467, time: 0.5}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 0.742798, time: 0.5}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "p":
    "a":
      ULH: {apex: -1.49337, time: 0.533}
      LLH: {apex: -2.65488, time: 0.533}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.225436, time: 0.667}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "e":
      ULH: {apex: -1.40347, time: 0.5}
      LLH: {apex: -2.49505, time: 0.5}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 0.760406, time: 0.786}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -1.31356, time: 0.5}
      LLH: {apex: -2.33523, time: 0.5}
      JAW: {apex: 2.36416, time: 0.5}
      LW: {apex: 1.29538, time: 0.786}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: -1.01083, time: 0.5}
      LLH: {apex: -1.79702, time: 0.5}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: -0.353082, time: 0.875}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: -0.528283, time: 0.5}
      LLH: {apex: -0.939169, time: 0.5}
      JAW: {apex: 6.35035, time: 0.5}
      LW: {apex: -0.931599, time: 0.875}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: -1.49337, time: 0.533}
      LLH: {apex: -2.65488, time: 0.533}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.225436, time: 0.667}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ɪ":
      ULH: {apex: -1.40347, time: 0.5}
      LLH: {apex: -2.49505, time: 0.5}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 0.760406, time: 0.786}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
  "s":
    "a":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.61816, time: 0.35}
      LLH: {apex: 4.65452, time: 0.35}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "a":
      ULH: {apex: 3.06496, time: 0.5}
      LLH: {apex: 5.44881, time: 0.5}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.44276, time: 0.5}
      LLH: {apex: 4.34269, time: 0.5}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.20679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.91816, time: 0.438}
      LLH: {apex: 5.18785, time: 0.438}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -1.17443, time: 0.875}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 3.06496, time: 0.5}
      LLH: {apex: 5.44881, time: 0.5}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.44276, time: 0.5}
      LLH: {apex: 4.34269, time: 0.5}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "tʃ":
    "a":
      ULH: {apex: 2.42047, time: 0.5}
      LLH: {apex: 4.30306, time: 0.5}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.55291, time: 0.429}
      LLH: {apex: 4.5385, time: 0.429}
      JAW: {apex: 7.50499, time: 0.429}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 2.68534, time: 0.429}
      LLH: {apex: 4.77394, time: 0.429}
      JAW: {apex: 7.08719, time: 0.429}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.49273, time: 0.4}
      LLH: {apex: 4.43151, time: 0.4}
      JAW: {apex: 7.03463, time: 0.4}
      LW: {apex: -2.82289, time: 0.5}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 2.56498, time: 0.4}
      LLH: {apex: 4.55996, time: 0.4}
      JAW: {apex: 6.14648, time: 0.4}
      LW: {apex: -3.5766, time: 0.5}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 2.42047, time: 0.5}
      LLH: {apex: 4.30306, time: 0.5}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.55291, time: 0.429}
      LLH: {apex: 4.5385, time: 0.429}
      JAW: {apex: 7.50499, time: 0.429}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
  "w":
    "a":
      ULH: {apex: 2.36288, time: 0.5}
      LLH: {apex: 4.20067, time: 0.5}
      JAW: {apex: 7.21911, time: 0.5}
      LW: {apex: -3.30515, time: 0.5}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 1.83107, time: 0.5}
      LLH: {apex: 3.25524, time: 0.5}
      JAW: {apex: 6.65921, time: 0.5}
      LW: {apex: -3.0462, time: 0.643}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.29927, time: 0.5}
      LLH: {apex: 2.30982, time: 0.5}
      JAW: {apex: 6.09931, time: 0.5}
      LW: {apex: -2.78724, time: 0.643}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 1.84827, time: 0.533}
      LLH: {apex: 3.2858, time: 0.533}
      JAW: {apex: 6.61002, time: 0.533}
      LW: {apex: -3.72057, time: 0.733}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.33365, time: 0.533}
      LLH: {apex: 2.37094, time: 0.533}
      JAW: {apex: 6.00093, time: 0.533}
      LW: {apex: -4.13599, time: 0.733}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 2.36288, time: 0.5}
      LLH: {apex: 4.20067, time: 0.5}
      JAW: {apex: 7.21911, time: 0.5}
      LW: {apex: -3.30515, time: 0.5}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 1.83107, time: 0.5}
      LLH: {apex: 3.25524, time: 0.5}
      JAW: {apex: 6.65921, time: 0.5}
      LW: {apex: -3.0462, time: 0.643}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "x":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ð":
    "a":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "ɣ":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɲ":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
  "ɾ":
    "a":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 3.65232, time: 0.75}
      LLH: {apex: 6.49301, time: 0.75}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 1.8906, time: 0.875}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "i":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 3.65232, time: 0.75}
      LLH: {apex: 6.49301, time: 0.75}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 1.8906, time: 0.875}
      UP: {apex: -0.87849, time: 0.875}
      LP: {apex: -0.564156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
  "ʎ":
    "a":
      ULH: {apex: 5.82, time: 0.5}
      LLH: {apex: 10.3467, time: 0.5}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 1.4988, time: 0.3}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 5.21535, time: 0.533}
      LLH: {apex: 9.27173, time: 0.533}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.0256, time: 0.4}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "i":
      ULH: {apex: 4.6107, time: 0.533}
      LLH: {apex: 8.1968, time: 0.533}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 2.5524, time: 0.4}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "o":
      ULH: {apex: 4.79416, time: 0.556}
      LLH: {apex: 8.52296, time: 0.556}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -1.11592, time: 0.556}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "u":
      ULH: {apex: 3.76833, time: 0.556}
      LLH: {apex: 6.69925, time: 0.556}
      JAW: {apex: 12.2352, time: 0.556}
      LW: {apex: -3.73063, time: 0.556}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "ɛ":
      ULH: {apex: 5.82, time: 0.5}
      LLH: {apex: 10.3467, time: 0.5}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 1.4988, time: 0.3}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 5.21535, time: 0.533}
      LLH: {apex: 9.27173, time: 0.533}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.0256, time: 0.4}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
  "ʝ":
    "a":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "e":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 2.61816, time: 0.35}
      LLH: {apex: 4.65452, time: 0.35}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "u":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "ɛ":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ɪ":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "β":
    "a":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
  "θ":
    "a":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "e":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "i":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "o":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "u":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "ɛ":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ɪ":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
