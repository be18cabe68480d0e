# yaml-language-server: $schema=../../schemas/consonant-groups.schema.json
# Vowel coarticulation (paper §8): "Vocalic targets are modified in a very similar way, according to
# the consonantal context ... Consonants are grouped on the base of which labial parameters they
# influence. For example, /b/, /m/ and /p/ will affect vowels on ULH and LLH parameters."
# A vowel between C1 and C2 takes, on each parameter, its measured target in C1's context and in
# C2's context, blended by the logistic function of the group's degree (like eq. 1).
provenance:
  kind: derived
  source: "paper §8 (bilabials act on ULH, LLH); the other groups and degrees from Greta CalculationCoarticulation.java vowel rules (phonetics.md §2.2)"
groups:
  - id: cs.cg.bilabial
    consonants: {class: bilabial}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "paper §8; phonetics.md §2.2 (ULO/LLO/JAW mild next to a bilabial)"
  - id: cs.cg.labiodental
    consonants: {class: labiodental}
    parameters: [ULH, LLH, JAW, UP, LP, CR]
    degree: mild
    comment: "f v: the lower lip is drawn in under the teeth (LP about -2.3 mm)"
    source: "phonetics.md §2.2 (opening mild, protrusion and CR strong next to labiodentals)"
  - id: cs.cg.protruded
    consonants: {class: protruded}
    parameters: [ULH, LLH, JAW, LW, UP, LP, CR]
    degree: strong
    source: "phonetics.md §2.2 (tS SS w: LW, ULP, LLP, CR strong; opening mild)"
