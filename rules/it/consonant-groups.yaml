# yaml-language-server: $schema=../../schemas/consonant-groups.schema.json
# Vowel coarticulation (paper §8): "Vocalic targets are modified in a very similar way, according to
# the consonantal context ... Consonants are grouped on the base of which labial parameters they
# influence. For example, /b/, /m/ and /p/ will affect vowels on ULH and LLH parameters."
# A vowel between C1 and C2 takes, on each parameter, its measured target in C1's context and in
# C2's context, blended by the logistic function of the group's degree (like eq. 1).
provenance:
  kind: derived
  source: "paper §8 (bilabials act on ULH, LLH); the other groups and degrees from Greta CalculationCoarticulation.java vowel rules (docs/sources.md#greta-coarticulation-rules)"
groups:
  - id: it.cg.bilabial
    consonants: {class: bilabial}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "paper §8; docs/sources.md#greta-coarticulation-rules (ULO/LLO/JAW mild next to a bilabial)"
  # Greta's vowel rules (docs/sources.md#greta-coarticulation-rules) give labiodentals two degrees: opening mild, protrusion and
  # corners strong; one group per degree (issue 18: the single mild group followed only the first)
  - id: it.cg.labiodental
    consonants: {class: labiodental}
    parameters: [ULH, LLH, JAW]
    degree: mild
    comment: "f v: the lower lip is drawn in under the teeth (LP about -2.3 mm)"
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULO/LLO/JAW mild next to a labiodental)"
  - id: it.cg.labiodental_lips
    consonants: {class: labiodental}
    parameters: [UP, LP, CR]
    degree: strong
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULP/LLP and CR strong next to a labiodental)"
  # and the protruded consonants: opening mild, width, protrusion and corners strong
  - id: it.cg.protruded
    consonants: {class: protruded}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULO/LLO/JAW mild next to tS SS q w)"
  - id: it.cg.protruded_lips
    consonants: {class: protruded}
    parameters: [LW, UP, LP, CR]
    degree: strong
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: LW, ULP/LLP and CR strong next to tS SS q w)"
