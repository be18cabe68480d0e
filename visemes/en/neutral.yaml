# yaml-language-server: $schema=../../schemas/visemes.schema.json
# Viseme targets (neutral) of 'en', BUILT from the measured it table by
# `moue kb map-visemes --lang en` with the mapping of rules/en/visemes-from-it.yaml. Do not edit by hand.
provenance:
  kind: derived
  source: "visemes/it/neutral.yaml (measured: Greta LipData.xml)"
  rule: "phoneme-to-phoneme mapping and adjustments of rules/en/visemes-from-it.yaml"
  notes: "Greta data: LGPL-3.0 / GPL-3.0, keep the attribution."
language: "en"
emotion: neutral
vowels:
  "aa":
    "b":
      ULH: {apex: 5.48672, middle: 4.59, time: 0.5}
      LLH: {apex: 9.7542, middle: 8.16, time: 0.5}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 7.7182, middle: 6.669, time: 0.514}
      LLH: {apex: 13.7212, middle: 11.856, time: 0.514}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "d":
      ULH: {apex: 7.31055, middle: 6.129, time: 0.6}
      LLH: {apex: 12.9965, middle: 10.896, time: 0.6}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 6.61801, middle: 5.20587, time: 0.6}
      LLH: {apex: 11.7653, middle: 9.25488, time: 0.6}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 7.73522, middle: 6.75, time: 0.5}
      LLH: {apex: 13.7515, middle: 12.0, time: 0.5}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 7.73522, middle: 6.75, time: 0.5}
      LLH: {apex: 13.7515, middle: 12.0, time: 0.5}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 8.181, middle: 7.479, time: 0.5}
      LLH: {apex: 14.544, middle: 13.296, time: 0.5}
      JAW: {apex: 24.6917, middle: 17.9957, time: 0.5}
      LW: {apex: 1.30257, middle: 1.4184, time: 0.435}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 5.48672, middle: 4.59, time: 0.5}
      LLH: {apex: 9.7542, middle: 8.16, time: 0.5}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 7.73522, middle: 6.75, time: 0.5}
      LLH: {apex: 13.7515, middle: 12.0, time: 0.5}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 5.48672, middle: 4.59, time: 0.5}
      LLH: {apex: 9.7542, middle: 8.16, time: 0.5}
      JAW: {apex: 17.7431, middle: 15.6917, time: 0.5}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 6.02672, middle: 4.05, time: 0.5}
      LLH: {apex: 10.7141, middle: 7.2, time: 0.5}
      JAW: {apex: 20.6231, middle: 16.4117, time: 0.5}
      LW: {apex: 0.99, middle: 0.966599, time: 0.4}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 7.73522, middle: 6.75, time: 0.5}
      LLH: {apex: 13.7515, middle: 12.0, time: 0.5}
      JAW: {apex: 23.9029, middle: 21.4517, time: 0.5}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 7.31055, middle: 6.129, time: 0.6}
      LLH: {apex: 12.9965, middle: 10.896, time: 0.6}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 7.7182, middle: 6.669, time: 0.514}
      LLH: {apex: 13.7212, middle: 11.856, time: 0.514}
      JAW: {apex: 22.8549, middle: 20.5877, time: 0.514}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 7.31055, middle: 6.129, time: 0.6}
      LLH: {apex: 12.9965, middle: 10.896, time: 0.6}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 6.61801, middle: 5.20587, time: 0.6}
      LLH: {apex: 11.7653, middle: 9.25488, time: 0.6}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.61801, middle: 5.20587, time: 0.6}
      LLH: {apex: 11.7653, middle: 9.25488, time: 0.6}
      JAW: {apex: 20.0614, middle: 16.9798, time: 0.6}
      LW: {apex: -2.428, middle: -2.6766, time: 0.32}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 7.31055, middle: 6.129, time: 0.6}
      LLH: {apex: 12.9965, middle: 10.896, time: 0.6}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 7.31055, middle: 6.129, time: 0.6}
      LLH: {apex: 12.9965, middle: 10.896, time: 0.6}
      JAW: {apex: 22.8442, middle: 19.4357, time: 0.6}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ae":
    "b":
      ULH: {apex: 3.60517, middle: 2.805, time: 0.5}
      LLH: {apex: 6.40919, middle: 4.98666, time: 0.5}
      JAW: {apex: 12.4454, middle: 5.0352, time: 0.5}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.33073, middle: 4.30782, time: 0.5}
      LLH: {apex: 7.69909, middle: 7.65834, time: 0.5}
      JAW: {apex: 14.5354, middle: 14.2352, time: 0.5}
      LW: {apex: -0.30518, middle: -0.4816, time: 0.25}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 4.97255, middle: 4.62, time: 0.583}
      LLH: {apex: 8.84008, middle: 8.21334, time: 0.583}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 4.52205, middle: 3.993, time: 0.5}
      LLH: {apex: 8.03918, middle: 7.09866, time: 0.5}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: 2.11403, middle: 1.9934, time: 0.556}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.4949, middle: 5.313, time: 0.5}
      LLH: {apex: 9.7687, middle: 9.44534, time: 0.5}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.4949, middle: 5.313, time: 0.5}
      LLH: {apex: 9.7687, middle: 9.44534, time: 0.5}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.039, middle: 5.973, time: 0.5}
      LLH: {apex: 10.736, middle: 10.6187, time: 0.5}
      JAW: {apex: 18.0752, middle: 17.9152, time: 0.5}
      LW: {apex: 1.9934, middle: 2.0834, time: 0.35}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.60517, middle: 2.805, time: 0.5}
      LLH: {apex: 6.40919, middle: 4.98666, time: 0.5}
      JAW: {apex: 12.4454, middle: 5.0352, time: 0.5}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.4949, middle: 5.313, time: 0.5}
      LLH: {apex: 9.7687, middle: 9.44534, time: 0.5}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.26517, middle: 3.465, time: 0.5}
      LLH: {apex: 7.58252, middle: 6.16, time: 0.5}
      JAW: {apex: 13.2454, middle: 10.6352, time: 0.5}
      LW: {apex: 1.70443, middle: 1.8566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 4.26517, middle: 3.465, time: 0.5}
      LLH: {apex: 7.58252, middle: 6.16, time: 0.5}
      JAW: {apex: 14.0454, middle: 6.6352, time: 0.5}
      LW: {apex: 1.70443, middle: 1.4966, time: 0.4}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.4949, middle: 5.313, time: 0.5}
      LLH: {apex: 9.7687, middle: 9.44534, time: 0.5}
      JAW: {apex: 17.4662, middle: 16.4752, time: 0.5}
      LW: {apex: 1.61443, middle: 1.7666, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.97255, middle: 4.62, time: 0.583}
      LLH: {apex: 8.84008, middle: 8.21334, time: 0.583}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.33073, middle: 4.30782, time: 0.5}
      LLH: {apex: 7.69909, middle: 7.65834, time: 0.5}
      JAW: {apex: 14.5354, middle: 14.2352, time: 0.5}
      LW: {apex: -0.30518, middle: -0.4816, time: 0.25}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.97255, middle: 4.62, time: 0.583}
      LLH: {apex: 8.84008, middle: 8.21334, time: 0.583}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 4.52205, middle: 3.993, time: 0.5}
      LLH: {apex: 8.03918, middle: 7.09866, time: 0.5}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: 2.11403, middle: 1.9934, time: 0.556}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.52205, middle: 3.993, time: 0.5}
      LLH: {apex: 8.03918, middle: 7.09866, time: 0.5}
      JAW: {apex: 15.6733, middle: 14.8752, time: 0.5}
      LW: {apex: -1.23403, middle: -1.6066, time: 0.556}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.97255, middle: 4.62, time: 0.583}
      LLH: {apex: 8.84008, middle: 8.21334, time: 0.583}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.97255, middle: 4.62, time: 0.583}
      LLH: {apex: 8.84008, middle: 8.21334, time: 0.583}
      JAW: {apex: 15.3422, middle: 14.5552, time: 0.583}
      LW: {apex: 1.81431, middle: 1.9034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ah":
    "b":
      ULH: {apex: 2.94969, middle: 2.295, time: 0.5}
      LLH: {apex: 5.24389, middle: 4.08, time: 0.5}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5}
      LW: {apex: 0.904429, middle: 1.0566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.54333, middle: 3.52458, time: 0.5}
      LLH: {apex: 6.29925, middle: 6.26592, time: 0.5}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5}
      LW: {apex: -1.10518, middle: -1.2816, time: 0.25}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 4.06845, middle: 3.78, time: 0.583}
      LLH: {apex: 7.2328, middle: 6.72, time: 0.583}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.01431, middle: 1.1034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.69985, middle: 3.267, time: 0.5}
      LLH: {apex: 6.57752, middle: 5.808, time: 0.5}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: 1.31403, middle: 1.1934, time: 0.556}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.49582, middle: 4.347, time: 0.5}
      LLH: {apex: 7.99258, middle: 7.728, time: 0.5}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 0.814429, middle: 0.966598, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 4.49582, middle: 4.347, time: 0.5}
      LLH: {apex: 7.99258, middle: 7.728, time: 0.5}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 0.814429, middle: 0.966598, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 4.941, middle: 4.887, time: 0.5}
      LLH: {apex: 8.784, middle: 8.688, time: 0.5}
      JAW: {apex: 16.2677, middle: 16.1237, time: 0.5}
      LW: {apex: 1.1934, middle: 1.2834, time: 0.35}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.7}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.94969, middle: 2.295, time: 0.5}
      LLH: {apex: 5.24389, middle: 4.08, time: 0.5}
      JAW: {apex: 11.2009, middle: 4.53168, time: 0.5}
      LW: {apex: 0.904429, middle: 1.0566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.49582, middle: 4.347, time: 0.5}
      LLH: {apex: 7.99258, middle: 7.728, time: 0.5}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 0.814429, middle: 0.966598, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 3.48969, middle: 2.835, time: 0.5}
      LLH: {apex: 6.20388, middle: 5.04, time: 0.5}
      JAW: {apex: 11.9209, middle: 9.57168, time: 0.5}
      LW: {apex: 0.904429, middle: 1.0566, time: 0.4}
      UP: {apex: -0.144469, middle: -0.0958986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.078497, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.48969, middle: 2.835, time: 0.5}
      LLH: {apex: 6.20388, middle: 5.04, time: 0.5}
      JAW: {apex: 12.6409, middle: 5.97168, time: 0.5}
      LW: {apex: 0.904429, middle: 0.696598, time: 0.4}
      UP: {apex: -0.102469, middle: -0.0258986, time: 0.7}
      LP: {apex: -0.110313, middle: -0.0884965, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.49582, middle: 4.347, time: 0.5}
      LLH: {apex: 7.99258, middle: 7.728, time: 0.5}
      JAW: {apex: 15.7196, middle: 14.8277, time: 0.5}
      LW: {apex: 0.814429, middle: 0.966598, time: 0.643}
      UP: {apex: -0.177472, middle: -0.137898, time: 0.571}
      LP: {apex: -0.0632445, middle: -0.0315025, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 4.06845, middle: 3.78, time: 0.583}
      LLH: {apex: 7.2328, middle: 6.72, time: 0.583}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.01431, middle: 1.1034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.54333, middle: 3.52458, time: 0.5}
      LLH: {apex: 6.29925, middle: 6.26592, time: 0.5}
      JAW: {apex: 13.0819, middle: 12.8117, time: 0.5}
      LW: {apex: -1.10518, middle: -1.2816, time: 0.25}
      UP: {apex: 0.182034, middle: 0.443102, time: 0.25}
      LP: {apex: 0.132023, middle: 0.318496, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 4.06845, middle: 3.78, time: 0.583}
      LLH: {apex: 7.2328, middle: 6.72, time: 0.583}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.01431, middle: 1.1034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.69985, middle: 3.267, time: 0.5}
      LLH: {apex: 6.57752, middle: 5.808, time: 0.5}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: 1.31403, middle: 1.1934, time: 0.556}
      UP: {apex: -0.178529, middle: -0.0889, time: 0.111}
      LP: {apex: -0.933724, middle: -1.0565, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.69985, middle: 3.267, time: 0.5}
      LLH: {apex: 6.57752, middle: 5.808, time: 0.5}
      JAW: {apex: 14.106, middle: 13.3877, time: 0.5}
      LW: {apex: -2.03403, middle: -2.4066, time: 0.556}
      UP: {apex: 0.38529, middle: 0.5789, time: 0.111}
      LP: {apex: 0.216276, middle: 0.443496, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 4.06845, middle: 3.78, time: 0.583}
      LLH: {apex: 7.2328, middle: 6.72, time: 0.583}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.01431, middle: 1.1034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 4.06845, middle: 3.78, time: 0.583}
      LLH: {apex: 7.2328, middle: 6.72, time: 0.583}
      JAW: {apex: 13.808, middle: 13.0997, time: 0.583}
      LW: {apex: 1.01431, middle: 1.1034, time: 0.833}
      UP: {apex: -0.311726, middle: -0.1869, time: 0.667}
      LP: {apex: -0.149294, middle: -0.081501, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ao":
    "b":
      ULH: {apex: 4.14674, middle: 3.93525, time: 0.5}
      LLH: {apex: 7.37199, middle: 6.996, time: 0.5}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 5.6966, middle: 4.58865, time: 0.294}
      LLH: {apex: 10.1273, middle: 8.1576, time: 0.294}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.235}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294}
      UP: {apex: 1.4079, middle: 1.32174, time: 0.235}
      LP: {apex: 0.939483, middle: 1.01565, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 5.24949, middle: 4.5495, time: 0.455}
      LLH: {apex: 9.33246, middle: 8.088, time: 0.455}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "f":
      ULH: {apex: 5.22928, middle: 4.19593, time: 0.45}
      LLH: {apex: 9.29646, middle: 7.45944, time: 0.45}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 5.77811, middle: 4.47525, time: 0.5}
      LLH: {apex: 10.2722, middle: 7.956, time: 0.5}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 5.77811, middle: 4.47525, time: 0.5}
      LLH: {apex: 10.2722, middle: 7.956, time: 0.5}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 6.09748, middle: 5.5755, time: 0.371}
      LLH: {apex: 10.84, middle: 9.91197, time: 0.371}
      JAW: {apex: 18.5749, middle: 14.0357, time: 0.286}
      LW: {apex: -1.13152, middle: -1.1241, time: 0.486}
      UP: {apex: 0.569411, middle: 0.575192, time: 0.714}
      LP: {apex: 0.41135, middle: 0.410397, time: 0.714}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "m":
      ULH: {apex: 4.14674, middle: 3.93525, time: 0.5}
      LLH: {apex: 7.37199, middle: 6.996, time: 0.5}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 5.77811, middle: 4.47525, time: 0.5}
      LLH: {apex: 10.2722, middle: 7.956, time: 0.5}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 4.14674, middle: 3.93525, time: 0.5}
      LLH: {apex: 7.37199, middle: 6.996, time: 0.5}
      JAW: {apex: 14.7226, middle: 12.9557, time: 0.5}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705}
      UP: {apex: 0.738981, middle: 0.773641, time: 0.614}
      LP: {apex: 0.499504, middle: 0.550057, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 5.09174, middle: 3.93525, time: 0.364}
      LLH: {apex: 9.05202, middle: 6.996, time: 0.364}
      JAW: {apex: 16.8826, middle: 13.6757, time: 0.364}
      LW: {apex: -0.902569, middle: -0.81, time: 0.705}
      UP: {apex: 0.675981, middle: 0.55314, time: 0.614}
      LP: {apex: 0.409503, middle: 0.357751, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 5.77811, middle: 4.47525, time: 0.5}
      LLH: {apex: 10.2722, middle: 7.956, time: 0.5}
      JAW: {apex: 18.1227, middle: 15.0437, time: 0.5}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5}
      UP: {apex: 0.542133, middle: 0.480691, time: 0.625}
      LP: {apex: 0.523849, middle: 0.48915, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 5.24949, middle: 4.5495, time: 0.455}
      LLH: {apex: 9.33246, middle: 8.088, time: 0.455}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 5.6966, middle: 4.58865, time: 0.588}
      LLH: {apex: 10.1273, middle: 8.1576, time: 0.588}
      JAW: {apex: 17.1742, middle: 14.4317, time: 0.588}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294}
      UP: {apex: 0.7149, middle: 1.03824, time: 0.235}
      LP: {apex: 0.534487, middle: 0.723147, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 5.24949, middle: 4.5495, time: 0.455}
      LLH: {apex: 9.33246, middle: 8.088, time: 0.455}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 5.22928, middle: 4.19593, time: 0.45}
      LLH: {apex: 9.29646, middle: 7.45944, time: 0.45}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.45}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45}
      UP: {apex: 0.295917, middle: 0.392493, time: 0.8}
      LP: {apex: -0.0672332, middle: -0.181352, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 5.22928, middle: 4.19593, time: 0.2}
      LLH: {apex: 9.29646, middle: 7.45944, time: 0.2}
      JAW: {apex: 15.8441, middle: 13.0597, time: 0.2}
      LW: {apex: -3.11208, middle: -3.3066, time: 0.45}
      UP: {apex: 1.06387, middle: 1.19259, time: 0.8}
      LP: {apex: 0.720266, middle: 0.876149, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.24949, middle: 4.5495, time: 0.455}
      LLH: {apex: 9.33246, middle: 8.088, time: 0.455}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 5.24949, middle: 4.5495, time: 0.455}
      LLH: {apex: 9.33246, middle: 8.088, time: 0.455}
      JAW: {apex: 15.7086, middle: 13.7297, time: 0.455}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727}
      UP: {apex: 0.677155, middle: 0.795693, time: 0.606}
      LP: {apex: 0.464698, middle: 0.500397, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
  "aw":
    "b":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 3.11862}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 5.54421}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 13.0022}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: -3.60514}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: 1.79235}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "ch":
      ULH: {apex: 8.57578, middle: 7.41, time: 0.514, offset: 4.08331}
      LLH: {apex: 15.2458, middle: 13.1733, time: 0.514, offset: 7.25921}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514, offset: 12.7706}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143, offset: -2.93632}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514, offset: 2.81045}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514, offset: 1.8692}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "d":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 3.5427}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 6.29814}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 9.52565}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: -3.61887}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: 1.90753}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "f":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.26728}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 7.58628}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 12.9186}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32, offset: -3.61615}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72, offset: 0.915876}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26, offset: 0.964275}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "g":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 4.24555}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 7.54764}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 13.7138}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: -3.43887}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: 1.46748}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "k":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 4.24555}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 7.54764}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 13.7138}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: -3.43887}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: 1.46748}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "l":
      ULH: {apex: 9.09, middle: 8.31, time: 0.5, offset: 4.45995}
      LLH: {apex: 16.16, middle: 14.7733, time: 0.5, offset: 7.9288}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5, offset: 13.8423}
      LW: {apex: 1.30257, middle: 1.4184, time: 0.435, offset: -3.56561}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457, offset: 1.5281}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457, offset: 1.0185}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "m":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 3.11862}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 5.54421}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 13.0022}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: -3.60514}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: 1.79235}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "n":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 4.24555}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 7.54764}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 13.7138}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: -3.43887}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: 1.46748}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "p":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 3.11862}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 5.54421}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 13.0022}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: -3.60514}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: 1.79235}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "pause":
      ULH: {apex: 6.69636, middle: 4.5, time: 0.5, offset: 4.61862}
      LLH: {apex: 11.9046, middle: 8.0, time: 0.5, offset: 8.21088}
      JAW: {apex: 22.9146, middle: 18.2352, time: 0.5, offset: 14.6022}
      LW: {apex: 0.99, middle: 0.966599, time: 0.4, offset: -2.79514}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: 1.65235}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: 1.03468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "r":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 4.24555}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 7.54764}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 13.7138}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: -3.43887}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: 1.46748}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "s":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 3.5427}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 6.29814}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 9.52565}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: -3.61887}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: 1.90753}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "sh":
      ULH: {apex: 8.57578, middle: 7.41, time: 0.514, offset: 4.08331}
      LLH: {apex: 15.2458, middle: 13.1733, time: 0.514, offset: 7.25921}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514, offset: 12.7706}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143, offset: -2.93632}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514, offset: 1.27045}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514, offset: 0.9692}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "t":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 3.5427}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 6.29814}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 9.52565}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: -3.61887}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: 1.90753}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "v":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.26728}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 7.58628}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 12.9186}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32, offset: -3.61615}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72, offset: 0.915876}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26, offset: 0.964275}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "w":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.26728}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 7.58628}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 12.9186}
      LW: {apex: -2.428, middle: -2.6766, time: 0.32, offset: -3.79615}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72, offset: 2.10588}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26, offset: 1.46428}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "y":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 3.5427}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 6.29814}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 9.52565}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: -3.61887}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: 1.90753}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "z":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 3.5427}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 6.29814}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 9.52565}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: -3.61887}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: 1.90753}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
  "ax":
    "b":
      ULH: {apex: 1.63871, middle: 1.275, time: 0.5}
      LLH: {apex: 2.91327, middle: 2.26667, time: 0.5}
      JAW: {apex: 6.2227, middle: 2.5176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.4}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 1.96852, middle: 1.9581, time: 0.5}
      LLH: {apex: 3.49959, middle: 3.48107, time: 0.5}
      JAW: {apex: 7.2677, middle: 7.1176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.25}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.25}
    "d":
      ULH: {apex: 2.26025, middle: 2.1, time: 0.583}
      LLH: {apex: 4.01822, middle: 3.73333, time: 0.583}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.0, middle: 0.0, time: 0.833}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.05547, middle: 1.815, time: 0.5}
      LLH: {apex: 3.65417, middle: 3.22667, time: 0.5}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.556}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 2.49768, middle: 2.415, time: 0.5}
      LLH: {apex: 4.44032, middle: 4.29333, time: 0.5}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.643}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "k":
      ULH: {apex: 2.49768, middle: 2.415, time: 0.5}
      LLH: {apex: 4.44032, middle: 4.29333, time: 0.5}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.643}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "l":
      ULH: {apex: 2.745, middle: 2.715, time: 0.5}
      LLH: {apex: 4.88, middle: 4.82667, time: 0.5}
      JAW: {apex: 9.0376, middle: 8.9576, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.35}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 1.63871, middle: 1.275, time: 0.5}
      LLH: {apex: 2.91327, middle: 2.26667, time: 0.5}
      JAW: {apex: 6.2227, middle: 2.5176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.4}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 2.49768, middle: 2.415, time: 0.5}
      LLH: {apex: 4.44032, middle: 4.29333, time: 0.5}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.643}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "p":
      ULH: {apex: 1.93871, middle: 1.575, time: 0.5}
      LLH: {apex: 3.4466, middle: 2.8, time: 0.5}
      JAW: {apex: 6.6227, middle: 5.3176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.4}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 1.93871, middle: 1.575, time: 0.5}
      LLH: {apex: 3.4466, middle: 2.8, time: 0.5}
      JAW: {apex: 7.0227, middle: 3.3176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.4}
      UP: {apex: 0.0, middle: 0.0, time: 0.7}
      LP: {apex: 0.0, middle: 0.0, time: 0.7}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 2.49768, middle: 2.415, time: 0.5}
      LLH: {apex: 4.44032, middle: 4.29333, time: 0.5}
      JAW: {apex: 8.7331, middle: 8.2376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.643}
      UP: {apex: 0.0, middle: 0.0, time: 0.571}
      LP: {apex: 0.0, middle: 0.0, time: 0.571}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 2.26025, middle: 2.1, time: 0.583}
      LLH: {apex: 4.01822, middle: 3.73333, time: 0.583}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.0, middle: 0.0, time: 0.833}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 1.96852, middle: 1.9581, time: 0.5}
      LLH: {apex: 3.49959, middle: 3.48107, time: 0.5}
      JAW: {apex: 7.2677, middle: 7.1176, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.25}
      UP: {apex: 0.0, middle: 0.0, time: 0.25}
      LP: {apex: 0.0, middle: 0.0, time: 0.25}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 2.26025, middle: 2.1, time: 0.583}
      LLH: {apex: 4.01822, middle: 3.73333, time: 0.583}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.0, middle: 0.0, time: 0.833}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.05547, middle: 1.815, time: 0.5}
      LLH: {apex: 3.65417, middle: 3.22667, time: 0.5}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.556}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.05547, middle: 1.815, time: 0.5}
      LLH: {apex: 3.65417, middle: 3.22667, time: 0.5}
      JAW: {apex: 7.83665, middle: 7.4376, time: 0.5}
      LW: {apex: 0.0, middle: 0.0, time: 0.556}
      UP: {apex: 0.0, middle: 0.0, time: 0.111}
      LP: {apex: 0.0, middle: 0.0, time: 0.722}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.26025, middle: 2.1, time: 0.583}
      LLH: {apex: 4.01822, middle: 3.73333, time: 0.583}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.0, middle: 0.0, time: 0.833}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.26025, middle: 2.1, time: 0.583}
      LLH: {apex: 4.01822, middle: 3.73333, time: 0.583}
      JAW: {apex: 7.6711, middle: 7.2776, time: 0.583}
      LW: {apex: 0.0, middle: 0.0, time: 0.833}
      UP: {apex: 0.0, middle: 0.0, time: 0.667}
      LP: {apex: 0.0, middle: 0.0, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "axr":
    "b":
      ULH: {apex: 2.24875, middle: 1.8585, time: 0.5}
      LLH: {apex: 3.99778, middle: 3.304, time: 0.5}
      JAW: {apex: 8.50661, middle: 5.61064, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.83116, middle: 2.75667, time: 0.667}
      LLH: {apex: 5.03317, middle: 4.90075, time: 0.667}
      JAW: {apex: 8.84464, middle: 8.36864, time: 0.667}
      LW: {apex: -1.06202, middle: -1.3041, time: 0.733}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.77418, middle: 2.58825, time: 0.6}
      LLH: {apex: 4.93187, middle: 4.60133, time: 0.6}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.41807, middle: 2.142, time: 0.5}
      LLH: {apex: 4.29879, middle: 3.808, time: 0.5}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: 1.61532, middle: 1.5984, time: 0.5}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.29291, middle: 3.2235, time: 0.467}
      LLH: {apex: 5.85406, middle: 5.73067, time: 0.467}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.29291, middle: 3.2235, time: 0.467}
      LLH: {apex: 5.85406, middle: 5.73067, time: 0.467}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.54642, middle: 3.5091, time: 0.5}
      LLH: {apex: 6.30476, middle: 6.2384, time: 0.5}
      JAW: {apex: 11.5038, middle: 11.4626, time: 0.5}
      LW: {apex: 1.74266, middle: 1.8234, time: 0.45}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.24875, middle: 1.8585, time: 0.5}
      LLH: {apex: 3.99778, middle: 3.304, time: 0.5}
      JAW: {apex: 8.50661, middle: 5.61064, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.29291, middle: 3.2235, time: 0.467}
      LLH: {apex: 5.85406, middle: 5.73067, time: 0.467}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.45875, middle: 2.0685, time: 0.5}
      LLH: {apex: 4.37111, middle: 3.67733, time: 0.5}
      JAW: {apex: 8.78661, middle: 7.57064, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.56375, middle: 2.0685, time: 0.5}
      LLH: {apex: 4.55778, middle: 3.67733, time: 0.5}
      JAW: {apex: 9.20661, middle: 6.17064, time: 0.5}
      LW: {apex: 1.23656, middle: 1.1106, time: 0.643}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.29291, middle: 3.2235, time: 0.467}
      LLH: {apex: 5.85406, middle: 5.73067, time: 0.467}
      JAW: {apex: 11.5116, middle: 11.1126, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.77418, middle: 2.58825, time: 0.6}
      LLH: {apex: 4.93187, middle: 4.60133, time: 0.6}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.83116, middle: 2.75667, time: 0.667}
      LLH: {apex: 5.03317, middle: 4.90075, time: 0.667}
      JAW: {apex: 8.84464, middle: 8.36864, time: 0.667}
      LW: {apex: -1.06202, middle: -1.3041, time: 0.733}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.77418, middle: 2.58825, time: 0.6}
      LLH: {apex: 4.93187, middle: 4.60133, time: 0.6}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.41807, middle: 2.142, time: 0.5}
      LLH: {apex: 4.29879, middle: 3.808, time: 0.5}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: 1.61532, middle: 1.5984, time: 0.5}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.41807, middle: 2.142, time: 0.5}
      LLH: {apex: 4.29879, middle: 3.808, time: 0.5}
      JAW: {apex: 9.7384, middle: 9.20864, time: 0.5}
      LW: {apex: -1.70532, middle: -2.3616, time: 0.5}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.77418, middle: 2.58825, time: 0.6}
      LLH: {apex: 4.93187, middle: 4.60133, time: 0.6}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.77418, middle: 2.58825, time: 0.6}
      LLH: {apex: 4.93187, middle: 4.60133, time: 0.6}
      JAW: {apex: 9.95512, middle: 9.55864, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ay":
    "b":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 4.54305}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 8.07653}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: 1.84953}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: -0.494442}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "ch":
      ULH: {apex: 8.57578, middle: 7.41, time: 0.514, offset: 5.75872}
      LLH: {apex: 15.2458, middle: 13.1733, time: 0.514, offset: 10.2377}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514, offset: 19.249}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143, offset: -1.28887}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514, offset: 0.14521}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "d":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 5.27074}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 9.3702}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 17.0346}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: 1.92447}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: -1.05099}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "f":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.98509}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 8.86239}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 15.675}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32, offset: 2.08788}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72, offset: -1.09403}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "g":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 5.10559}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 9.07661}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 16.8205}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: 2.30041}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: -1.05099}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "k":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 5.10559}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 9.07661}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 16.8205}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: 2.30041}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: -1.05099}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "l":
      ULH: {apex: 9.09, middle: 8.31, time: 0.5, offset: 6.54154}
      LLH: {apex: 16.16, middle: 14.7733, time: 0.5, offset: 11.6294}
      JAW: {apex: 27.4352, middle: 19.9952, time: 0.5, offset: 20.1527}
      LW: {apex: 1.30257, middle: 1.4184, time: 0.435, offset: 2.39041}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.457, offset: -1.05099}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.457, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "m":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 4.54305}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 8.07653}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: 1.84953}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: -0.494442}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "n":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 5.10559}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 9.07661}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 16.8205}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: 2.30041}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: -1.05099}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "p":
      ULH: {apex: 6.09636, middle: 5.1, time: 0.5, offset: 4.54305}
      LLH: {apex: 10.838, middle: 9.06667, time: 0.5, offset: 8.07653}
      JAW: {apex: 19.7146, middle: 17.4352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.12906, middle: 1.2366, time: 0.4, offset: 1.84953}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: -0.494442}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "pause":
      ULH: {apex: 6.69636, middle: 4.5, time: 0.5, offset: 5.14305}
      LLH: {apex: 11.9046, middle: 8.0, time: 0.5, offset: 9.14319}
      JAW: {apex: 22.9146, middle: 18.2352, time: 0.5, offset: 16.7945}
      LW: {apex: 0.99, middle: 0.966599, time: 0.4, offset: 1.66047}
      UP: {apex: -0.150172, middle: -0.123899, time: 0.7, offset: -0.697442}
      LP: {apex: -0.124668, middle: -0.073498, time: 0.7, offset: -0.312538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "r":
      ULH: {apex: 8.59469, middle: 7.5, time: 0.5, offset: 5.10559}
      LLH: {apex: 15.2795, middle: 13.3333, time: 0.5, offset: 9.07661}
      JAW: {apex: 26.5588, middle: 23.8352, time: 0.5, offset: 16.8205}
      LW: {apex: 1.03906, middle: 1.2366, time: 0.4, offset: 2.30041}
      UP: {apex: -0.262744, middle: -0.284897, time: 0.5, offset: -1.05099}
      LP: {apex: -0.104387, middle: -0.156501, time: 0.5, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "s":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 5.27074}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 9.3702}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 17.0346}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: 1.92447}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: -1.05099}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "sh":
      ULH: {apex: 8.57578, middle: 7.41, time: 0.514, offset: 5.75872}
      LLH: {apex: 15.2458, middle: 13.1733, time: 0.514, offset: 10.2377}
      JAW: {apex: 25.3943, middle: 22.8752, time: 0.514, offset: 19.249}
      LW: {apex: -1.3037, middle: -1.5516, time: 0.143, offset: -1.28887}
      UP: {apex: 0.318218, middle: 0.0441035, time: 0.514, offset: 0.14521}
      LP: {apex: 0.218548, middle: 0.343498, time: 0.514, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "t":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 5.27074}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 9.3702}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 17.0346}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: 1.92447}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: -1.05099}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "v":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.98509}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 8.86239}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 15.675}
      LW: {apex: 1.442, middle: 1.3734, time: 0.32, offset: 2.08788}
      UP: {apex: -0.258281, middle: -0.165897, time: 0.72, offset: -1.09403}
      LP: {apex: -1.11368, middle: -1.2965, time: 0.26, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "w":
      ULH: {apex: 7.35334, middle: 5.7843, time: 0.6, offset: 4.98509}
      LLH: {apex: 13.0726, middle: 10.2832, time: 0.6, offset: 8.86239}
      JAW: {apex: 22.2904, middle: 18.8664, time: 0.6, offset: 15.675}
      LW: {apex: -2.428, middle: -2.6766, time: 0.32, offset: -1.72788}
      UP: {apex: 0.258281, middle: 0.422103, time: 0.72, offset: 0.165974}
      LP: {apex: 0.136318, middle: 0.4035, time: 0.26, offset: 0.402748}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "y":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 5.27074}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 9.3702}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 17.0346}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: 1.92447}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: -1.05099}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "z":
      ULH: {apex: 8.12283, middle: 6.81, time: 0.6, offset: 5.27074}
      LLH: {apex: 14.4406, middle: 12.1067, time: 0.6, offset: 9.3702}
      JAW: {apex: 25.3824, middle: 21.5952, time: 0.6, offset: 17.0346}
      LW: {apex: 1.21257, middle: 1.3284, time: 0.3, offset: 1.02447}
      UP: {apex: -0.402744, middle: -0.214897, time: 0.8, offset: -1.05099}
      LP: {apex: -0.154387, middle: -0.106501, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
  "eh":
    "b":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "g":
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
    "r":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429}
      LW: {apex: 1.11852, middle: 1.0809, time: 0.457}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "er":
    "b":
      ULH: {apex: 3.2125, middle: 2.655, time: 0.5}
      LLH: {apex: 5.71111, middle: 4.72, time: 0.5}
      JAW: {apex: 12.1523, middle: 8.0152, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.04451, middle: 3.9381, time: 0.667}
      LLH: {apex: 7.19025, middle: 7.00107, time: 0.667}
      JAW: {apex: 12.6352, middle: 11.9552, time: 0.667}
      LW: {apex: -1.06202, middle: -1.3041, time: 0.733}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 3.96311, middle: 3.6975, time: 0.6}
      LLH: {apex: 7.04553, middle: 6.57333, time: 0.6}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.45439, middle: 3.06, time: 0.5}
      LLH: {apex: 6.14113, middle: 5.44, time: 0.5}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: 1.61532, middle: 1.5984, time: 0.5}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 4.70415, middle: 4.605, time: 0.467}
      LLH: {apex: 8.36294, middle: 8.18667, time: 0.467}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 4.70415, middle: 4.605, time: 0.467}
      LLH: {apex: 8.36294, middle: 8.18667, time: 0.467}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 5.06632, middle: 5.013, time: 0.5}
      LLH: {apex: 9.0068, middle: 8.912, time: 0.5}
      JAW: {apex: 16.434, middle: 16.3752, time: 0.5}
      LW: {apex: 1.74266, middle: 1.8234, time: 0.45}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.55}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 3.2125, middle: 2.655, time: 0.5}
      LLH: {apex: 5.71111, middle: 4.72, time: 0.5}
      JAW: {apex: 12.1523, middle: 8.0152, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 4.70415, middle: 4.605, time: 0.467}
      LLH: {apex: 8.36294, middle: 8.18667, time: 0.467}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 3.5125, middle: 2.955, time: 0.5}
      LLH: {apex: 6.24444, middle: 5.25333, time: 0.5}
      JAW: {apex: 12.5523, middle: 10.8152, time: 0.5}
      LW: {apex: 1.28787, middle: 1.431, time: 0.643}
      UP: {apex: 0.196378, middle: 0.201101, time: 0.143}
      LP: {apex: 0.143887, middle: 0.127502, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 3.6625, middle: 2.955, time: 0.5}
      LLH: {apex: 6.51111, middle: 5.25333, time: 0.5}
      JAW: {apex: 13.1523, middle: 8.8152, time: 0.5}
      LW: {apex: 1.23656, middle: 1.1106, time: 0.643}
      UP: {apex: 0.14738, middle: 0.253601, time: 0.143}
      LP: {apex: 0.1958, middle: 0.214002, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 4.70415, middle: 4.605, time: 0.467}
      LLH: {apex: 8.36294, middle: 8.18667, time: 0.467}
      JAW: {apex: 16.4452, middle: 15.8752, time: 0.467}
      LW: {apex: 1.50818, middle: 1.62, time: 0.667}
      UP: {apex: -0.045275, middle: -0.022898, time: 0.733}
      LP: {apex: -0.038336, middle: -0.006502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.96311, middle: 3.6975, time: 0.6}
      LLH: {apex: 7.04553, middle: 6.57333, time: 0.6}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 4.04451, middle: 3.9381, time: 0.667}
      LLH: {apex: 7.19025, middle: 7.00107, time: 0.667}
      JAW: {apex: 12.6352, middle: 11.9552, time: 0.667}
      LW: {apex: -1.06202, middle: -1.3041, time: 0.733}
      UP: {apex: 0.770237, middle: 1.0299, time: 0.2}
      LP: {apex: 0.475807, middle: 0.668497, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 3.96311, middle: 3.6975, time: 0.6}
      LLH: {apex: 7.04553, middle: 6.57333, time: 0.6}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.45439, middle: 3.06, time: 0.5}
      LLH: {apex: 6.14113, middle: 5.44, time: 0.5}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: 1.61532, middle: 1.5984, time: 0.5}
      UP: {apex: -0.064077, middle: -0.050899, time: 0.333}
      LP: {apex: -0.573792, middle: -0.696503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 3.45439, middle: 3.06, time: 0.5}
      LLH: {apex: 6.14113, middle: 5.44, time: 0.5}
      JAW: {apex: 13.912, middle: 13.1552, time: 0.5}
      LW: {apex: -1.70532, middle: -2.3616, time: 0.5}
      UP: {apex: 0.847831, middle: 0.983001, time: 0.333}
      LP: {apex: 0.576208, middle: 0.753497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.96311, middle: 3.6975, time: 0.6}
      LLH: {apex: 7.04553, middle: 6.57333, time: 0.6}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.5}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.96311, middle: 3.6975, time: 0.6}
      LLH: {apex: 7.04553, middle: 6.57333, time: 0.6}
      JAW: {apex: 14.2216, middle: 13.6552, time: 0.6}
      LW: {apex: 1.37108, middle: 1.3455, time: 0.4}
      UP: {apex: -0.112402, middle: -0.047399, time: 0.2}
      LP: {apex: -0.081361, middle: -0.031502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "ey":
    "b":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5, offset: 4.54305}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5, offset: 8.07653}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65, offset: 1.84953}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5, offset: -0.494442}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "ch":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429, offset: 5.75872}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429, offset: 10.2377}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429, offset: 19.249}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457, offset: -1.28887}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486, offset: 0.14521}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "d":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429, offset: 5.27074}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429, offset: 9.3702}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429, offset: 17.0346}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457, offset: 1.92447}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486, offset: -1.05099}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "f":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583, offset: 4.98509}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583, offset: 8.86239}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583, offset: 15.675}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25, offset: 2.08788}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55, offset: -1.09403}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "g":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44, offset: 5.10559}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44, offset: 9.07661}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44, offset: 16.8205}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32, offset: 2.30041}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48, offset: -1.05099}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.52, offset: 1.0}
    "k":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44, offset: 5.10559}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44, offset: 9.07661}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44, offset: 16.8205}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32, offset: 2.30041}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48, offset: -1.05099}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.52, offset: 1.0}
    "l":
      ULH: {apex: 7.81577, middle: 6.855, time: 0.42, offset: 6.54154}
      LLH: {apex: 13.8947, middle: 12.1867, time: 0.42, offset: 11.6294}
      JAW: {apex: 23.794, middle: 18.4752, time: 0.42, offset: 20.1527}
      LW: {apex: 1.84649, middle: 1.9584, time: 0.36, offset: 2.39041}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.4, offset: -1.05099}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.4, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "m":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5, offset: 4.54305}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5, offset: 8.07653}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65, offset: 1.84953}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5, offset: -0.494442}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "n":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44, offset: 5.10559}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44, offset: 9.07661}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44, offset: 16.8205}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32, offset: 2.30041}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48, offset: -1.05099}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.52, offset: 1.0}
    "p":
      ULH: {apex: 5.3197, middle: 4.635, time: 0.5, offset: 4.54305}
      LLH: {apex: 9.45725, middle: 8.24, time: 0.5, offset: 8.07653}
      JAW: {apex: 17.4546, middle: 15.8352, time: 0.5, offset: 15.1945}
      LW: {apex: 1.48929, middle: 1.611, time: 0.65, offset: 1.84953}
      UP: {apex: -0.322307, middle: -0.340899, time: 0.5, offset: -0.494442}
      LP: {apex: -0.186103, middle: -0.167499, time: 0.625, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "pause":
      ULH: {apex: 5.9197, middle: 4.485, time: 0.75, offset: 5.14305}
      LLH: {apex: 10.5239, middle: 7.97333, time: 0.75, offset: 9.14319}
      JAW: {apex: 19.8546, middle: 17.0352, time: 0.75, offset: 16.7945}
      LW: {apex: 1.32523, middle: 1.2456, time: 0.65, offset: 1.66047}
      UP: {apex: -0.423807, middle: -0.330399, time: 0.5, offset: -0.697442}
      LP: {apex: -0.218603, middle: -0.227499, time: 0.625, offset: -0.312538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "r":
      ULH: {apex: 6.85014, middle: 6.24, time: 0.44, offset: 5.10559}
      LLH: {apex: 12.178, middle: 11.0933, time: 0.44, offset: 9.07661}
      JAW: {apex: 21.6896, middle: 20.0352, time: 0.44, offset: 16.8205}
      LW: {apex: 1.66973, middle: 1.8225, time: 0.32, offset: 2.30041}
      UP: {apex: -0.656867, middle: -0.634897, time: 0.48, offset: -1.05099}
      LP: {apex: -0.39846, middle: -0.386502, time: 0.52, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.52, offset: 1.0}
    "s":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429, offset: 5.27074}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429, offset: 9.3702}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429, offset: 17.0346}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457, offset: 1.92447}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486, offset: -1.05099}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "sh":
      ULH: {apex: 7.16725, middle: 6.465, time: 0.429, offset: 5.75872}
      LLH: {apex: 12.7418, middle: 11.4933, time: 0.429, offset: 10.2377}
      JAW: {apex: 22.3216, middle: 20.1952, time: 0.429, offset: 19.249}
      LW: {apex: -1.29629, middle: -1.6641, time: 0.457, offset: -1.28887}
      UP: {apex: 0.231714, middle: 0.194603, time: 0.486, offset: 0.14521}
      LP: {apex: 0.160811, middle: 0.363499, time: 0.371, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "t":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429, offset: 5.27074}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429, offset: 9.3702}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429, offset: 17.0346}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457, offset: 1.92447}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486, offset: -1.05099}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "v":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583, offset: 4.98509}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583, offset: 8.86239}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583, offset: 15.675}
      LW: {apex: 1.76494, middle: 1.7784, time: 0.25, offset: 2.08788}
      UP: {apex: -0.676153, middle: -0.648896, time: 0.55, offset: -1.09403}
      LP: {apex: -1.05547, middle: -1.2765, time: 0.417, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "w":
      ULH: {apex: 6.16922, middle: 4.27215, time: 0.583, offset: 4.98509}
      LLH: {apex: 10.9675, middle: 7.59493, time: 0.583, offset: 8.86239}
      JAW: {apex: 18.9827, middle: 15.5108, time: 0.583, offset: 15.675}
      LW: {apex: -2.07794, middle: -2.2716, time: 0.25, offset: -1.72788}
      UP: {apex: 0.212127, middle: 0.450101, time: 0.55, offset: 0.165974}
      LP: {apex: 0.269533, middle: 0.548498, time: 0.417, offset: 0.402748}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "y":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429, offset: 5.27074}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429, offset: 9.3702}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429, offset: 17.0346}
      LW: {apex: 1.56852, middle: 1.5309, time: 0.457, offset: 1.92447}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486, offset: -1.05099}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "z":
      ULH: {apex: 6.69678, middle: 5.925, time: 0.429, offset: 5.27074}
      LLH: {apex: 11.9054, middle: 10.5333, time: 0.429, offset: 9.3702}
      JAW: {apex: 21.2085, middle: 18.4352, time: 0.429, offset: 17.0346}
      LW: {apex: 1.11852, middle: 1.0809, time: 0.457, offset: 1.02447}
      UP: {apex: -0.726867, middle: -0.599897, time: 0.486, offset: -1.05099}
      LP: {apex: -0.42346, middle: -0.361502, time: 0.371, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
  "ih":
    "b":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.33705, middle: 1.44432, time: 0.643}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 3.3216, middle: 3.168, time: 0.667}
      LLH: {apex: 5.90506, middle: 5.632, time: 0.667}
      JAW: {apex: 10.7349, middle: 9.6752, time: 0.667}
      LW: {apex: -0.815096, middle: -1.06128, time: 0.733}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "d":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.38227, middle: 1.27008, time: 0.4}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: 1.53329, middle: 1.60272, time: 0.5}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "g":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 1.76154, middle: 1.81872, time: 0.667}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 1.76154, middle: 1.81872, time: 0.667}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.71412, middle: 3.6768, time: 0.5}
      LLH: {apex: 6.60287, middle: 6.53654, time: 0.5}
      JAW: {apex: 14.7928, middle: 14.8352, time: 0.5}
      LW: {apex: 1.83354, middle: 1.89072, time: 0.45}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.55}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.55}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.33705, middle: 1.44432, time: 0.643}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 1.76154, middle: 1.81872, time: 0.667}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.51806, middle: 2.208, time: 0.5}
      LLH: {apex: 4.47655, middle: 3.92534, time: 0.5}
      JAW: {apex: 11.8592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.33705, middle: 1.44432, time: 0.643}
      UP: {apex: -0.462773, middle: -0.501899, time: 0.143}
      LP: {apex: -0.201913, middle: -0.2665, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.75806, middle: 2.208, time: 0.5}
      LLH: {apex: 4.90322, middle: 3.92534, time: 0.5}
      JAW: {apex: 12.2592, middle: 10.9952, time: 0.5}
      LW: {apex: 1.25495, middle: 1.21968, time: 0.643}
      UP: {apex: -0.602771, middle: -0.4669, time: 0.143}
      LP: {apex: -0.0980875, middle: -0.0835, time: 0.214}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.53036, middle: 3.504, time: 0.467}
      LLH: {apex: 6.27619, middle: 6.22934, time: 0.467}
      JAW: {apex: 15.4242, middle: 15.2752, time: 0.467}
      LW: {apex: 1.76154, middle: 1.81872, time: 0.667}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.733}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.733}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.38227, middle: 1.27008, time: 0.4}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 3.3216, middle: 3.168, time: 0.667}
      LLH: {apex: 5.90506, middle: 5.632, time: 0.667}
      JAW: {apex: 10.7349, middle: 9.6752, time: 0.667}
      LW: {apex: -0.815096, middle: -1.06128, time: 0.733}
      UP: {apex: 0.358441, middle: 0.616699, time: 0.2}
      LP: {apex: 0.219591, middle: 0.418499, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "t":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.38227, middle: 1.27008, time: 0.4}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: 1.53329, middle: 1.60272, time: 0.5}
      UP: {apex: -0.949626, middle: -1.0129, time: 0.333}
      LP: {apex: -0.81386, middle: -0.936503, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 2.23826, middle: 1.992, time: 0.5}
      LLH: {apex: 3.97913, middle: 3.54134, time: 0.5}
      JAW: {apex: 12.1507, middle: 11.4352, time: 0.5}
      LW: {apex: -1.10129, middle: -1.85328, time: 0.5}
      UP: {apex: 0.310373, middle: 0.387101, time: 0.333}
      LP: {apex: 0.33614, middle: 0.463497, time: 0.833}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.38227, middle: 1.27008, time: 0.4}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.5}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 2.72458, middle: 2.556, time: 0.6}
      LLH: {apex: 4.8437, middle: 4.544, time: 0.6}
      JAW: {apex: 13.1011, middle: 12.7552, time: 0.6}
      LW: {apex: 1.38227, middle: 1.27008, time: 0.4}
      UP: {apex: -0.913077, middle: -0.907898, time: 0.2}
      LP: {apex: -0.613427, middle: -0.581502, time: 0.5}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "iy":
    "b":
      ULH: {apex: 4.54305, middle: 4.17, time: 0.5}
      LLH: {apex: 8.07653, middle: 7.41333, time: 0.5}
      JAW: {apex: 15.1945, middle: 14.2352, time: 0.5}
      LW: {apex: 1.84953, middle: 1.9854, time: 0.65}
      UP: {apex: -0.494442, middle: -0.557899, time: 0.5}
      LP: {apex: -0.247538, middle: -0.2615, time: 0.625}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 5.75872, middle: 5.52, time: 0.429}
      LLH: {apex: 10.2377, middle: 9.81333, time: 0.429}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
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
    "g":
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
    "r":
      ULH: {apex: 5.10559, middle: 4.98, time: 0.44}
      LLH: {apex: 9.07661, middle: 8.85333, time: 0.44}
      JAW: {apex: 16.8205, middle: 16.2352, time: 0.44}
      LW: {apex: 2.30041, middle: 2.4084, time: 0.32}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.48}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.52}
      CR: {apex: 1.0, middle: 0.8, time: 0.52}
    "s":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "sh":
      ULH: {apex: 5.75872, middle: 5.52, time: 0.429}
      LLH: {apex: 10.2377, middle: 9.81333, time: 0.429}
      JAW: {apex: 19.249, middle: 17.5152, time: 0.429}
      LW: {apex: -1.28887, middle: -1.7766, time: 0.457}
      UP: {apex: 0.14521, middle: 0.345103, time: 0.486}
      LP: {apex: 0.103073, middle: 0.383499, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "t":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "v":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: 2.08788, middle: 2.1834, time: 0.25}
      UP: {apex: -1.09403, middle: -1.1319, time: 0.55}
      LP: {apex: -0.997252, middle: -1.2565, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.98509, middle: 2.76, time: 0.583}
      LLH: {apex: 8.86239, middle: 4.90667, time: 0.583}
      JAW: {apex: 15.675, middle: 12.1552, time: 0.583}
      LW: {apex: -1.72788, middle: -1.8666, time: 0.25}
      UP: {apex: 0.165974, middle: 0.478099, time: 0.55}
      LP: {apex: 0.402748, middle: 0.693497, time: 0.417}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.92447, middle: 1.7334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
    "z":
      ULH: {apex: 5.27074, middle: 5.04, time: 0.429}
      LLH: {apex: 9.3702, middle: 8.96, time: 0.429}
      JAW: {apex: 17.0346, middle: 15.2752, time: 0.429}
      LW: {apex: 1.02447, middle: 0.8334, time: 0.457}
      UP: {apex: -1.05099, middle: -0.984897, time: 0.486}
      LP: {apex: -0.692533, middle: -0.616503, time: 0.371}
      CR: {apex: 1.0, middle: 0.8, time: 0.514}
  "ow":
    "b":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 3.11862}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 5.54421}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 13.0022}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: -3.60514}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: 1.79235}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "ch":
      ULH: {apex: 6.32955, middle: 5.0985, time: 0.294, offset: 4.08331}
      LLH: {apex: 11.2525, middle: 9.064, time: 0.294, offset: 7.25921}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.235, offset: 12.7706}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294, offset: -2.93632}
      UP: {apex: 1.56433, middle: 1.4686, time: 0.235, offset: 2.81045}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441, offset: 1.8692}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "d":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 3.5427}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 6.29814}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 9.52565}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: -3.61887}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: 1.90753}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "f":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45, offset: 4.26728}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45, offset: 7.58628}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45, offset: 12.9186}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45, offset: -3.61615}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8, offset: 0.915876}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75, offset: 0.964275}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "g":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 4.24555}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 7.54764}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 13.7138}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: -3.43887}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: 1.46748}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "k":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 4.24555}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 7.54764}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 13.7138}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: -3.43887}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: 1.46748}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "l":
      ULH: {apex: 6.77498, middle: 6.195, time: 0.371, offset: 4.45995}
      LLH: {apex: 12.0444, middle: 11.0133, time: 0.371, offset: 7.9288}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286, offset: 13.8423}
      LW: {apex: -1.13152, middle: -1.1241, time: 0.486, offset: -3.56561}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714, offset: 1.5281}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714, offset: 1.0185}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "m":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 3.11862}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 5.54421}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 13.0022}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: -3.60514}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: 1.79235}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "n":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 4.24555}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 7.54764}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 13.7138}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: -3.43887}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: 1.46748}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "p":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 3.11862}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 5.54421}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 13.0022}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: -3.60514}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: 1.79235}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: 1.23468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "pause":
      ULH: {apex: 5.65749, middle: 4.3725, time: 0.364, offset: 4.61862}
      LLH: {apex: 10.0578, middle: 7.77333, time: 0.364, offset: 8.21088}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364, offset: 14.6022}
      LW: {apex: -0.902569, middle: -0.81, time: 0.705, offset: -2.79514}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614, offset: 1.65235}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886, offset: 1.03468}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "r":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 4.24555}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 7.54764}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 13.7138}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: -3.43887}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: 1.46748}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: 1.2685}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "s":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 3.5427}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 6.29814}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 9.52565}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: -3.61887}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: 1.90753}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "sh":
      ULH: {apex: 6.32955, middle: 5.0985, time: 0.588, offset: 4.08331}
      LLH: {apex: 11.2525, middle: 9.064, time: 0.588, offset: 7.25921}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588, offset: 12.7706}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294, offset: -2.93632}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235, offset: 1.27045}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441, offset: 0.9692}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "t":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 3.5427}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 6.29814}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 9.52565}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: -3.61887}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: 1.90753}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "v":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45, offset: 4.26728}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45, offset: 7.58628}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45, offset: 12.9186}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45, offset: -3.61615}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8, offset: 0.915876}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75, offset: 0.964275}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "w":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.2, offset: 4.26728}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.2, offset: 7.58628}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.2, offset: 12.9186}
      LW: {apex: -3.11208, middle: -3.3066, time: 0.45, offset: -3.79615}
      UP: {apex: 1.18208, middle: 1.3251, time: 0.8, offset: 2.10588}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75, offset: 1.46428}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "y":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 3.5427}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 6.29814}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 9.52565}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: -3.61887}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: 1.90753}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "z":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 3.5427}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 6.29814}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 9.52565}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: -3.61887}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: 1.90753}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: 1.18705}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
  "oy":
    "b":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 4.54305}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 8.07653}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 15.1945}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: 1.84953}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: -0.494442}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "ch":
      ULH: {apex: 6.32955, middle: 5.0985, time: 0.294, offset: 5.75872}
      LLH: {apex: 11.2525, middle: 9.064, time: 0.294, offset: 10.2377}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.235, offset: 19.249}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294, offset: -1.28887}
      UP: {apex: 1.56433, middle: 1.4686, time: 0.235, offset: 0.14521}
      LP: {apex: 1.04387, middle: 1.1285, time: 0.441, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "d":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 5.27074}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 9.3702}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 17.0346}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: 1.92447}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: -1.05099}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "f":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45, offset: 4.98509}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45, offset: 8.86239}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45, offset: 15.675}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45, offset: 2.08788}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8, offset: -1.09403}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "g":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 5.10559}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 9.07661}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 16.8205}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: 2.30041}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: -1.05099}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "k":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 5.10559}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 9.07661}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 16.8205}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: 2.30041}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: -1.05099}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "l":
      ULH: {apex: 6.77498, middle: 6.195, time: 0.371, offset: 6.54154}
      LLH: {apex: 12.0444, middle: 11.0133, time: 0.371, offset: 11.6294}
      JAW: {apex: 20.6388, middle: 15.5952, time: 0.286, offset: 20.1527}
      LW: {apex: -1.13152, middle: -1.1241, time: 0.486, offset: 2.39041}
      UP: {apex: 0.632679, middle: 0.639102, time: 0.714, offset: -1.05099}
      LP: {apex: 0.457056, middle: 0.455997, time: 0.714, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.514, offset: 1.0}
    "m":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 4.54305}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 8.07653}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 15.1945}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: 1.84953}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: -0.494442}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "n":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 5.10559}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 9.07661}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 16.8205}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: 2.30041}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: -1.05099}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "p":
      ULH: {apex: 4.60749, middle: 4.3725, time: 0.5, offset: 4.54305}
      LLH: {apex: 8.1911, middle: 7.77333, time: 0.5, offset: 8.07653}
      JAW: {apex: 16.3584, middle: 14.3952, time: 0.5, offset: 15.1945}
      LW: {apex: -1.23804, middle: -1.26, time: 0.705, offset: 1.84953}
      UP: {apex: 0.82109, middle: 0.859601, time: 0.614, offset: -0.494442}
      LP: {apex: 0.555004, middle: 0.611174, time: 0.886, offset: -0.247538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "pause":
      ULH: {apex: 5.65749, middle: 4.3725, time: 0.364, offset: 5.14305}
      LLH: {apex: 10.0578, middle: 7.77333, time: 0.364, offset: 9.14319}
      JAW: {apex: 18.7584, middle: 15.1952, time: 0.364, offset: 16.7945}
      LW: {apex: -0.902569, middle: -0.81, time: 0.705, offset: 1.66047}
      UP: {apex: 0.75109, middle: 0.6146, time: 0.614, offset: -0.697442}
      LP: {apex: 0.455003, middle: 0.397501, time: 0.886, offset: -0.312538}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "r":
      ULH: {apex: 6.42012, middle: 4.9725, time: 0.5, offset: 5.10559}
      LLH: {apex: 11.4135, middle: 8.84, time: 0.5, offset: 9.07661}
      JAW: {apex: 20.1363, middle: 16.7152, time: 0.5, offset: 16.8205}
      LW: {apex: -1.19991, middle: -1.1385, time: 0.5, offset: 2.30041}
      UP: {apex: 0.60237, middle: 0.534101, time: 0.625, offset: -1.05099}
      LP: {apex: 0.582055, middle: 0.5435, time: 0.8, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "s":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 5.27074}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 9.3702}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 17.0346}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: 1.92447}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: -1.05099}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "sh":
      ULH: {apex: 6.32955, middle: 5.0985, time: 0.588, offset: 5.75872}
      LLH: {apex: 11.2525, middle: 9.064, time: 0.588, offset: 10.2377}
      JAW: {apex: 19.0824, middle: 16.0352, time: 0.588, offset: 19.249}
      LW: {apex: -2.12001, middle: -2.4291, time: 0.294, offset: -1.28887}
      UP: {apex: 0.794333, middle: 1.1536, time: 0.235, offset: 0.14521}
      LP: {apex: 0.593874, middle: 0.803497, time: 0.441, offset: 0.103073}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "t":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 5.27074}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 9.3702}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 17.0346}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: 1.92447}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: -1.05099}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "v":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.45, offset: 4.98509}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.45, offset: 8.86239}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.45, offset: 15.675}
      LW: {apex: -1.08708, middle: -1.1916, time: 0.45, offset: 2.08788}
      UP: {apex: 0.328797, middle: 0.436103, time: 0.8, offset: -1.09403}
      LP: {apex: -0.0747035, middle: -0.201502, time: 0.75, offset: -0.997252}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "w":
      ULH: {apex: 5.81031, middle: 4.66215, time: 0.2, offset: 4.98509}
      LLH: {apex: 10.3294, middle: 8.28827, time: 0.2, offset: 8.86239}
      JAW: {apex: 17.6045, middle: 14.5108, time: 0.2, offset: 15.675}
      LW: {apex: -3.11208, middle: -3.3066, time: 0.45, offset: -1.72788}
      UP: {apex: 1.18208, middle: 1.3251, time: 0.8, offset: 0.165974}
      LP: {apex: 0.800296, middle: 0.973499, time: 0.75, offset: 0.402748}
      CR: {apex: 1.0, middle: 0.8, time: 0.5, offset: 1.0}
    "y":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 5.27074}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 9.3702}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 17.0346}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: 1.92447}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: -1.05099}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
    "z":
      ULH: {apex: 5.83277, middle: 5.055, time: 0.455, offset: 5.27074}
      LLH: {apex: 10.3694, middle: 8.98667, time: 0.455, offset: 9.3702}
      JAW: {apex: 17.454, middle: 15.2552, time: 0.455, offset: 17.0346}
      LW: {apex: -1.20315, middle: -1.0791, time: 0.727, offset: 1.02447}
      UP: {apex: 0.752394, middle: 0.884103, time: 0.606, offset: -1.05099}
      LP: {apex: 0.516331, middle: 0.555997, time: 0.667, offset: -0.692533}
      CR: {apex: 1.0, middle: 0.8, time: 0.515, offset: 1.0}
  "uh":
    "b":
      ULH: {apex: 2.979, middle: 2.64, time: 0.5}
      LLH: {apex: 5.29601, middle: 4.69333, time: 0.5}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.67291, middle: -1.7208, time: 0.562}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 2.90772, middle: 2.844, time: 0.5}
      LLH: {apex: 5.16929, middle: 5.056, time: 0.5}
      JAW: {apex: 6.1502, middle: 5.6032, time: 0.5}
      LW: {apex: -1.22125, middle: -1.4508, time: 0.75}
      UP: {apex: 1.23704, middle: 1.27155, time: 0.5}
      LP: {apex: 1.73341, middle: 1.7685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "d":
      ULH: {apex: 3.264, middle: 3.213, time: 0.571}
      LLH: {apex: 5.80267, middle: 5.712, time: 0.571}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.643}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "f":
      ULH: {apex: 3.12706, middle: 2.97, time: 0.6}
      LLH: {apex: 5.55922, middle: 5.28, time: 0.6}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.6}
      LW: {apex: -1.63165, middle: -1.7658, time: 0.667}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "g":
      ULH: {apex: 3.21159, middle: 3.207, time: 0.467}
      LLH: {apex: 5.70949, middle: 5.70133, time: 0.467}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.6}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "k":
      ULH: {apex: 3.21159, middle: 3.207, time: 0.467}
      LLH: {apex: 5.70949, middle: 5.70133, time: 0.467}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.6}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "l":
      ULH: {apex: 3.85944, middle: 3.84, time: 0.267}
      LLH: {apex: 6.86123, middle: 6.82667, time: 0.267}
      JAW: {apex: 10.7361, middle: 10.5232, time: 0.4}
      LW: {apex: -1.69853, middle: -1.7883, time: 0.5}
      UP: {apex: 0.730095, middle: 0.73955, time: 0.333}
      LP: {apex: 0.967049, middle: 1.0085, time: 0.333}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "m":
      ULH: {apex: 2.979, middle: 2.64, time: 0.5}
      LLH: {apex: 5.29601, middle: 4.69333, time: 0.5}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.67291, middle: -1.7208, time: 0.562}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "n":
      ULH: {apex: 3.21159, middle: 3.207, time: 0.467}
      LLH: {apex: 5.70949, middle: 5.70133, time: 0.467}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.6}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "p":
      ULH: {apex: 2.979, middle: 2.64, time: 0.5}
      LLH: {apex: 5.29601, middle: 4.69333, time: 0.5}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.5}
      LW: {apex: -1.67291, middle: -1.7208, time: 0.562}
      UP: {apex: 0.80356, middle: 0.81655, time: 0.625}
      LP: {apex: 1.06105, middle: 1.1185, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "pause":
      ULH: {apex: 2.979, middle: 2.64, time: 0.5}
      LLH: {apex: 5.29601, middle: 4.69333, time: 0.5}
      JAW: {apex: 9.66532, middle: 9.2752, time: 0.625}
      LW: {apex: -1.17791, middle: -1.0458, time: 0.562}
      UP: {apex: 0.69856, middle: 0.64155, time: 0.625}
      LP: {apex: 0.961046, middle: 0.818497, time: 0.688}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "r":
      ULH: {apex: 3.21159, middle: 3.207, time: 0.467}
      LLH: {apex: 5.70949, middle: 5.70133, time: 0.467}
      JAW: {apex: 8.79298, middle: 10.0752, time: 0.467}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.6}
      UP: {apex: 0.765095, middle: 0.63455, time: 0.8}
      LP: {apex: 1.46705, middle: 1.0585, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "s":
      ULH: {apex: 3.264, middle: 3.213, time: 0.571}
      LLH: {apex: 5.80267, middle: 5.712, time: 0.571}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.643}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "sh":
      ULH: {apex: 2.90772, middle: 2.844, time: 0.5}
      LLH: {apex: 5.16929, middle: 5.056, time: 0.5}
      JAW: {apex: 6.1502, middle: 5.6032, time: 0.5}
      LW: {apex: -1.22125, middle: -1.4508, time: 0.75}
      UP: {apex: 1.34204, middle: 1.20155, time: 0.5}
      LP: {apex: 2.73341, middle: 2.6685, time: 0.65}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.264, middle: 3.213, time: 0.571}
      LLH: {apex: 5.80267, middle: 5.712, time: 0.571}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.643}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "v":
      ULH: {apex: 3.12706, middle: 2.97, time: 0.6}
      LLH: {apex: 5.55922, middle: 5.28, time: 0.6}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.6}
      LW: {apex: -1.63165, middle: -1.7658, time: 0.667}
      UP: {apex: 0.424021, middle: 0.48405, time: 0.533}
      LP: {apex: 0.948677, middle: 0.5635, time: 0.533}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "w":
      ULH: {apex: 3.12706, middle: 2.97, time: 0.533}
      LLH: {apex: 5.55922, middle: 5.28, time: 0.533}
      JAW: {apex: 8.93629, middle: 8.5952, time: 0.733}
      LW: {apex: -1.85665, middle: -1.9008, time: 0.667}
      UP: {apex: 1.01902, middle: 1.07905, time: 0.533}
      LP: {apex: 1.44868, middle: 1.4635, time: 0.867}
      CR: {apex: 1.0, middle: 0.8, time: 0.533}
    "y":
      ULH: {apex: 3.264, middle: 3.213, time: 0.571}
      LLH: {apex: 5.80267, middle: 5.712, time: 0.571}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.643}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "z":
      ULH: {apex: 3.264, middle: 3.213, time: 0.571}
      LLH: {apex: 5.80267, middle: 5.712, time: 0.571}
      JAW: {apex: 8.8752, middle: 8.3952, time: 0.571}
      LW: {apex: -1.4283, middle: -1.5633, time: 0.643}
      UP: {apex: 0.86555, middle: 0.88305, time: 0.357}
      LP: {apex: 1.0435, middle: 1.1185, time: 0.357}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
  "uw":
    "b":
      ULH: {apex: 3.11862, middle: 3.645, time: 0.5}
      LLH: {apex: 5.54421, middle: 6.48, time: 0.5}
      JAW: {apex: 13.0022, middle: 11.3552, time: 0.5}
      LW: {apex: -3.60514, middle: -3.7566, time: 0.705}
      UP: {apex: 1.79235, middle: 1.8431, time: 0.614}
      LP: {apex: 1.23468, middle: 1.29585, time: 0.886}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "ch":
      ULH: {apex: 4.08331, middle: 2.787, time: 0.294}
      LLH: {apex: 7.25921, middle: 4.95467, time: 0.294}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.235}
      LW: {apex: -2.93632, middle: -3.3066, time: 0.294}
      UP: {apex: 2.81045, middle: 2.8931, time: 0.235}
      LP: {apex: 1.8692, middle: 1.9135, time: 0.441}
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
    "g":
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
    "r":
      ULH: {apex: 4.24555, middle: 2.445, time: 0.5}
      LLH: {apex: 7.54764, middle: 4.34667, time: 0.5}
      JAW: {apex: 13.7138, middle: 9.5952, time: 0.5}
      LW: {apex: -3.43887, middle: -3.5136, time: 0.5}
      UP: {apex: 1.46748, middle: 1.3531, time: 0.625}
      LP: {apex: 1.2685, middle: 1.2435, time: 0.8}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "s":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "sh":
      ULH: {apex: 4.08331, middle: 2.787, time: 0.588}
      LLH: {apex: 7.25921, middle: 4.95467, time: 0.588}
      JAW: {apex: 12.7706, middle: 9.1952, time: 0.588}
      LW: {apex: -2.93632, middle: -3.3066, time: 0.294}
      UP: {apex: 1.27045, middle: 2.2631, time: 0.235}
      LP: {apex: 0.9692, middle: 1.2635, time: 0.441}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "t":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "v":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.45}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.45}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.45}
      LW: {apex: -3.61615, middle: -3.7566, time: 0.45}
      UP: {apex: 0.915876, middle: 1.0381, time: 0.8}
      LP: {apex: 0.964275, middle: 0.893498, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "w":
      ULH: {apex: 4.26728, middle: 3.54, time: 0.2}
      LLH: {apex: 7.58628, middle: 6.29333, time: 0.2}
      JAW: {apex: 12.9186, middle: 10.1552, time: 0.2}
      LW: {apex: -3.79615, middle: -3.9366, time: 0.45}
      UP: {apex: 2.10588, middle: 2.2281, time: 0.8}
      LP: {apex: 1.46428, middle: 1.5435, time: 0.75}
      CR: {apex: 1.0, middle: 0.8, time: 0.5}
    "y":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
    "z":
      ULH: {apex: 3.5427, middle: 3.3, time: 0.455}
      LLH: {apex: 6.29814, middle: 5.86667, time: 0.455}
      JAW: {apex: 9.52565, middle: 8.9152, time: 0.455}
      LW: {apex: -3.61887, middle: -3.4866, time: 0.727}
      UP: {apex: 1.90753, middle: 1.9831, time: 0.606}
      LP: {apex: 1.18705, middle: 1.2185, time: 0.667}
      CR: {apex: 1.0, middle: 0.8, time: 0.515}
consonants:
  "b":
    "aa":
      ULH: {apex: -1.35, time: 0.533}
      LLH: {apex: -2.4, time: 0.533}
      JAW: {apex: 3.2752, time: 0.533}
      LW: {apex: 1.6056, time: 0.6}
      UP: {apex: -0.0469007, time: 0.467}
      LP: {apex: -0.018499, time: 0.467}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.855997, time: 0.5}
      LLH: {apex: -1.52177, time: 0.5}
      JAW: {apex: 4.12693, time: 0.5}
      LW: {apex: -1.16877, time: 0.625}
      UP: {apex: 0.653099, time: 0.375}
      LP: {apex: 0.675, time: 0.375}
      CR: {apex: 1.5, time: 0.5}
    "eh":
      ULH: {apex: -1.29512, time: 0.5}
      LLH: {apex: -2.30244, time: 0.5}
      JAW: {apex: 2.91578, time: 0.5}
      LW: {apex: 1.90049, time: 0.786}
      UP: {apex: -0.571901, time: 0.357}
      LP: {apex: -0.275001, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.24024, time: 0.5}
      LLH: {apex: -2.20487, time: 0.5}
      JAW: {apex: 2.55636, time: 0.5}
      LW: {apex: 2.19538, time: 0.786}
      UP: {apex: -1.0969, time: 0.357}
      LP: {apex: -0.531502, time: 0.357}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.361993, time: 0.5}
      LLH: {apex: -0.643544, time: 0.5}
      JAW: {apex: 4.97867, time: 0.5}
      LW: {apex: -3.94314, time: 0.625}
      UP: {apex: 1.3531, time: 0.375}
      LP: {apex: 1.3685, time: 0.375}
      CR: {apex: 2.0, time: 0.5}
  "ch":
    "aa":
      ULH: {apex: 2.42047, time: 0.5}
      LLH: {apex: 4.30306, time: 0.5}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.49273, time: 0.4}
      LLH: {apex: 4.43151, time: 0.4}
      JAW: {apex: 7.03463, time: 0.4}
      LW: {apex: -2.82289, time: 0.5}
      UP: {apex: 2.28368, time: 0.4}
      LP: {apex: 1.4617, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.55291, time: 0.429}
      LLH: {apex: 4.5385, time: 0.429}
      JAW: {apex: 7.50499, time: 0.429}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.18957, time: 0.571}
      LP: {apex: 0.787249, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.68534, time: 0.429}
      LLH: {apex: 4.77394, time: 0.429}
      JAW: {apex: 7.08719, time: 0.429}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 0.901559, time: 0.571}
      LP: {apex: 0.619591, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.56498, time: 0.4}
      LLH: {apex: 4.55996, time: 0.4}
      JAW: {apex: 6.14648, time: 0.4}
      LW: {apex: -3.5766, time: 0.5}
      UP: {apex: 3.08979, time: 0.4}
      LP: {apex: 1.9685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "d":
    "aa":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61816, time: 0.412}
      LLH: {apex: 4.65452, time: 0.412}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -1.17443, time: 0.824}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "f":
    "aa":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "g":
    "aa":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "k":
    "aa":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "l":
    "aa":
      ULH: {apex: 5.82, time: 0.5}
      LLH: {apex: 10.3467, time: 0.5}
      JAW: {apex: 18.0752, time: 0.5}
      LW: {apex: 1.4988, time: 0.3}
      UP: {apex: -0.406387, time: 0.3}
      LP: {apex: -0.240406, time: 0.3}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 4.79416, time: 0.556}
      LLH: {apex: 8.52296, time: 0.556}
      JAW: {apex: 15.1552, time: 0.556}
      LW: {apex: -1.11592, time: 0.556}
      UP: {apex: 0.604689, time: 0.833}
      LP: {apex: 0.43441, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 5.21535, time: 0.533}
      LLH: {apex: 9.27173, time: 0.533}
      JAW: {apex: 16.7152, time: 0.533}
      LW: {apex: 2.0256, time: 0.4}
      UP: {apex: -0.87849, time: 0.667}
      LP: {apex: -0.564156, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "iy":
      ULH: {apex: 4.6107, time: 0.533}
      LLH: {apex: 8.1968, time: 0.533}
      JAW: {apex: 15.3552, time: 0.533}
      LW: {apex: 2.5524, time: 0.4}
      UP: {apex: -1.35059, time: 0.667}
      LP: {apex: -0.887905, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "uw":
      ULH: {apex: 3.76833, time: 0.556}
      LLH: {apex: 6.69925, time: 0.556}
      JAW: {apex: 12.2352, time: 0.556}
      LW: {apex: -3.73063, time: 0.556}
      UP: {apex: 1.61577, time: 0.833}
      LP: {apex: 1.10923, time: 0.833}
      CR: {apex: 1.0, time: 0.5}
  "m":
    "aa":
      ULH: {apex: -1.23053, time: 0.533}
      LLH: {apex: -2.18761, time: 0.533}
      JAW: {apex: 3.5043, time: 0.533}
      LW: {apex: 0.190218, time: 0.667}
      UP: {apex: -0.0469007, time: 0.667}
      LP: {apex: -0.031502, time: 0.667}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -0.817093, time: 0.5}
      LLH: {apex: -1.45261, time: 0.5}
      JAW: {apex: 5.36082, time: 0.5}
      LW: {apex: -0.723738, time: 0.688}
      UP: {apex: 0.653099, time: 0.625}
      LP: {apex: 0.418499, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.18388, time: 0.5}
      LLH: {apex: -2.10467, time: 0.5}
      JAW: {apex: 3.72186, time: 0.5}
      LW: {apex: 0.742798, time: 0.5}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.13723, time: 0.5}
      LLH: {apex: -2.02174, time: 0.5}
      JAW: {apex: 3.93942, time: 0.5}
      LW: {apex: 1.29538, time: 0.5}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.403656, time: 0.5}
      LLH: {apex: -0.717611, time: 0.5}
      JAW: {apex: 7.21734, time: 0.5}
      LW: {apex: -1.63769, time: 0.688}
      UP: {apex: 1.3531, time: 0.625}
      LP: {apex: 0.8685, time: 0.625}
      CR: {apex: 1.0, time: 0.5}
  "n":
    "aa":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 1.3188, time: 0.5}
      UP: {apex: -0.406387, time: 0.375}
      LP: {apex: -0.240406, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -1.16092, time: 0.267}
      UP: {apex: 0.394689, time: 0.8}
      LP: {apex: 0.379409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.65232, time: 0.6}
      LLH: {apex: 6.49301, time: 0.6}
      JAW: {apex: 13.0413, time: 0.6}
      LW: {apex: 1.8906, time: 0.7}
      UP: {apex: -0.87849, time: 0.7}
      LP: {apex: -0.564156, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 2.4624, time: 0.7}
      UP: {apex: -1.35059, time: 0.7}
      LP: {apex: -0.887905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -3.64063, time: 0.267}
      UP: {apex: 1.19577, time: 0.8}
      LP: {apex: 0.999225, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "p":
    "aa":
      ULH: {apex: -1.49337, time: 0.533}
      LLH: {apex: -2.65488, time: 0.533}
      JAW: {apex: 3.53435, time: 0.533}
      LW: {apex: 0.225436, time: 0.667}
      UP: {apex: -0.0469007, time: 0.6}
      LP: {apex: -0.031502, time: 0.6}
      CR: {apex: 1.0, time: 0.533}
    "ao":
      ULH: {apex: -1.01083, time: 0.5}
      LLH: {apex: -1.79702, time: 0.5}
      JAW: {apex: 4.94235, time: 0.5}
      LW: {apex: -0.353082, time: 0.875}
      UP: {apex: 0.653099, time: 0.75}
      LP: {apex: 0.468498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: -1.40347, time: 0.5}
      LLH: {apex: -2.49505, time: 0.5}
      JAW: {apex: 2.94925, time: 0.5}
      LW: {apex: 0.760406, time: 0.786}
      UP: {apex: -0.571901, time: 0.286}
      LP: {apex: -0.281502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -1.31356, time: 0.5}
      LLH: {apex: -2.33523, time: 0.5}
      JAW: {apex: 2.36416, time: 0.5}
      LW: {apex: 1.29538, time: 0.786}
      UP: {apex: -1.0969, time: 0.286}
      LP: {apex: -0.531502, time: 0.286}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: -0.528283, time: 0.5}
      LLH: {apex: -0.939169, time: 0.5}
      JAW: {apex: 6.35035, time: 0.5}
      LW: {apex: -0.931599, time: 0.875}
      UP: {apex: 1.3531, time: 0.75}
      LP: {apex: 0.968498, time: 0.75}
      CR: {apex: 1.0, time: 0.5}
  "r":
    "aa":
      ULH: {apex: 3.8193, time: 0.5}
      LLH: {apex: 6.78987, time: 0.5}
      JAW: {apex: 13.5586, time: 0.5}
      LW: {apex: 0.3188, time: 0.5}
      UP: {apex: 0.393613, time: 0.375}
      LP: {apex: 0.259594, time: 0.375}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 3.18363, time: 0.533}
      LLH: {apex: 5.6598, time: 0.533}
      JAW: {apex: 10.6811, time: 0.533}
      LW: {apex: -2.16092, time: 0.267}
      UP: {apex: 1.19469, time: 0.8}
      LP: {apex: 0.879409, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 3.65232, time: 0.75}
      LLH: {apex: 6.49301, time: 0.75}
      JAW: {apex: 13.0413, time: 0.75}
      LW: {apex: 0.8906, time: 0.875}
      UP: {apex: -0.07849, time: 0.875}
      LP: {apex: -0.064156, time: 0.875}
      CR: {apex: 1.0, time: 0.625}
    "iy":
      ULH: {apex: 3.48533, time: 0.6}
      LLH: {apex: 6.19615, time: 0.6}
      JAW: {apex: 12.5241, time: 0.6}
      LW: {apex: 1.4624, time: 0.7}
      UP: {apex: -0.55059, time: 0.7}
      LP: {apex: -0.387905, time: 0.7}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.54797, time: 0.533}
      LLH: {apex: 4.52972, time: 0.533}
      JAW: {apex: 7.80364, time: 0.533}
      LW: {apex: -4.64063, time: 0.267}
      UP: {apex: 1.99577, time: 0.8}
      LP: {apex: 1.49923, time: 0.8}
      CR: {apex: 1.0, time: 0.533}
  "s":
    "aa":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61816, time: 0.35}
      LLH: {apex: 4.65452, time: 0.35}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "sh":
    "aa":
      ULH: {apex: 2.42047, time: 0.5}
      LLH: {apex: 4.30306, time: 0.5}
      JAW: {apex: 7.92278, time: 0.5}
      LW: {apex: -2.06918, time: 0.5}
      UP: {apex: 1.47758, time: 0.45}
      LP: {apex: 0.954907, time: 0.45}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.49273, time: 0.5}
      LLH: {apex: 4.43151, time: 0.5}
      JAW: {apex: 7.03463, time: 0.5}
      LW: {apex: -2.82289, time: 0.5}
      UP: {apex: 1.93368, time: 0.5}
      LP: {apex: 1.2117, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.40274, time: 0.5}
      LLH: {apex: 4.27155, time: 0.5}
      JAW: {apex: 8.32059, time: 0.5}
      LW: {apex: -2.10761, time: 0.571}
      UP: {apex: 1.26731, time: 0.571}
      LP: {apex: 0.928074, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 2.38501, time: 0.5}
      LLH: {apex: 4.24003, time: 0.5}
      JAW: {apex: 8.71839, time: 0.5}
      LW: {apex: -2.14604, time: 0.571}
      UP: {apex: 1.05704, time: 0.571}
      LP: {apex: 0.901241, time: 0.571}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.56498, time: 0.5}
      LLH: {apex: 4.55996, time: 0.5}
      JAW: {apex: 6.14648, time: 0.5}
      LW: {apex: -3.5766, time: 0.5}
      UP: {apex: 2.38979, time: 0.5}
      LP: {apex: 1.4685, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
  "t":
    "aa":
      ULH: {apex: 3.06496, time: 0.5}
      LLH: {apex: 5.44881, time: 0.5}
      JAW: {apex: 10.6341, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.91816, time: 0.438}
      LLH: {apex: 5.18785, time: 0.438}
      JAW: {apex: 9.07539, time: 0.438}
      LW: {apex: -1.17443, time: 0.875}
      UP: {apex: 0.966497, time: 0.688}
      LP: {apex: 0.609046, time: 0.688}
      CR: {apex: 1.0, time: 0.5}
    "eh":
      ULH: {apex: 2.44276, time: 0.5}
      LLH: {apex: 4.34269, time: 0.5}
      JAW: {apex: 9.24042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.20679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "v":
    "aa":
      ULH: {apex: 0.196149, time: 0.571}
      LLH: {apex: 0.348709, time: 0.571}
      JAW: {apex: 6.43792, time: 0.571}
      LW: {apex: 1.6956, time: 0.524}
      UP: {apex: -0.0533771, time: 0.667}
      LP: {apex: -2.3004, time: 0.19}
      CR: {apex: 1.0, time: 0.524}
    "ao":
      ULH: {apex: 0.709523, time: 0.533}
      LLH: {apex: 1.26137, time: 0.533}
      JAW: {apex: 6.09258, time: 0.533}
      LW: {apex: -1.12377, time: 0.733}
      UP: {apex: 0.509861, time: 0.667}
      LP: {apex: -1.49535, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 0.0277326, time: 0.5}
      LLH: {apex: 0.0493032, time: 0.5}
      JAW: {apex: 6.62942, time: 0.357}
      LW: {apex: 1.99049, time: 0.429}
      UP: {apex: -0.400139, time: 0.714}
      LP: {apex: -2.35406, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: -0.140683, time: 0.5}
      LLH: {apex: -0.250102, time: 0.5}
      JAW: {apex: 6.82093, time: 0.357}
      LW: {apex: 2.28538, time: 0.429}
      UP: {apex: -0.746901, time: 0.714}
      LP: {apex: -2.40773, time: 0.143}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.2229, time: 0.533}
      LLH: {apex: 2.17404, time: 0.533}
      JAW: {apex: 5.74724, time: 0.533}
      LW: {apex: -3.94314, time: 0.733}
      UP: {apex: 1.0731, time: 0.667}
      LP: {apex: -0.690292, time: 0.4}
      CR: {apex: 1.0, time: 0.533}
  "w":
    "aa":
      ULH: {apex: 2.36288, time: 0.5}
      LLH: {apex: 4.20067, time: 0.5}
      JAW: {apex: 7.21911, time: 0.5}
      LW: {apex: -3.30515, time: 0.5}
      UP: {apex: 0.704983, time: 0.111}
      LP: {apex: 0.636318, time: 0.111}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 1.84827, time: 0.533}
      LLH: {apex: 3.2858, time: 0.533}
      JAW: {apex: 6.61002, time: 0.533}
      LW: {apex: -3.72057, time: 0.733}
      UP: {apex: 1.48709, time: 0.667}
      LP: {apex: 1.07853, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
    "eh":
      ULH: {apex: 1.83107, time: 0.5}
      LLH: {apex: 3.25524, time: 0.5}
      JAW: {apex: 6.65921, time: 0.5}
      LW: {apex: -3.0462, time: 0.643}
      UP: {apex: 0.644041, time: 0.5}
      LP: {apex: 0.594557, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.29927, time: 0.5}
      LLH: {apex: 2.30982, time: 0.5}
      JAW: {apex: 6.09931, time: 0.5}
      LW: {apex: -2.78724, time: 0.643}
      UP: {apex: 0.5831, time: 0.5}
      LP: {apex: 0.552796, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 1.33365, time: 0.533}
      LLH: {apex: 2.37094, time: 0.533}
      JAW: {apex: 6.00093, time: 0.533}
      LW: {apex: -4.13599, time: 0.733}
      UP: {apex: 2.26921, time: 0.667}
      LP: {apex: 1.52074, time: 0.867}
      CR: {apex: 1.0, time: 0.533}
  "y":
    "aa":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.85873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61816, time: 0.412}
      LLH: {apex: 4.65452, time: 0.412}
      JAW: {apex: 8.67538, time: 0.412}
      LW: {apex: -0.67443, time: 0.824}
      UP: {apex: 0.966497, time: 0.647}
      LP: {apex: 0.609046, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
    "eh":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 2.19559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.53246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.20758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
  "z":
    "aa":
      ULH: {apex: 2.46495, time: 0.5}
      LLH: {apex: 4.38214, time: 0.5}
      JAW: {apex: 9.83405, time: 0.5}
      LW: {apex: 1.35873, time: 0.417}
      UP: {apex: -0.147387, time: 0.667}
      LP: {apex: -0.050406, time: 0.667}
      CR: {apex: 1.0, time: 0.5}
    "ao":
      ULH: {apex: 2.61816, time: 0.35}
      LLH: {apex: 4.65452, time: 0.35}
      JAW: {apex: 8.67538, time: 0.35}
      LW: {apex: -1.17443, time: 0.7}
      UP: {apex: 0.966497, time: 0.55}
      LP: {apex: 0.609046, time: 0.55}
      CR: {apex: 1.0, time: 0.4}
    "eh":
      ULH: {apex: 2.14276, time: 0.5}
      LLH: {apex: 3.80936, time: 0.5}
      JAW: {apex: 8.84042, time: 0.5}
      LW: {apex: 1.69559, time: 0.3}
      UP: {apex: -0.437895, time: 0.5}
      LP: {apex: -0.281916, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "iy":
      ULH: {apex: 1.82057, time: 0.5}
      LLH: {apex: 3.23658, time: 0.5}
      JAW: {apex: 7.84679, time: 0.5}
      LW: {apex: 2.03246, time: 0.3}
      UP: {apex: -0.728403, time: 0.5}
      LP: {apex: -0.513427, time: 0.5}
      CR: {apex: 1.0, time: 0.5}
    "uw":
      ULH: {apex: 2.77137, time: 0.412}
      LLH: {apex: 4.92689, time: 0.412}
      JAW: {apex: 5.91672, time: 0.412}
      LW: {apex: -3.70758, time: 0.824}
      UP: {apex: 2.08038, time: 0.647}
      LP: {apex: 1.2685, time: 0.647}
      CR: {apex: 1.0, time: 0.471}
