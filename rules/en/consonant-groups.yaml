# yaml-language-server: $schema=../../schemas/consonant-groups.schema.json
# English consonant groups acting on vowels (paper §8), after the MPEG-4 / Fisher viseme classes
# (docs/sources.md#viseme-classes) and the Italian groups: bilabials act on opening, labiodentals on opening and the
# lower lip, the protruded class (/ʃ ʒ tʃ dʒ w ɹ/) on every parameter.
provenance:
  kind: derived
  source: "paper §8; docs/sources.md#greta-coarticulation-rules (Greta vowel rules), docs/sources.md#viseme-classes (viseme classes), docs/sources.md#english-lips (/ɹ/ rounding)"
groups:
  - id: en.cg.bilabial
    consonants: {class: bilabial}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "paper §8"
  # Greta's vowel rules (docs/sources.md#greta-coarticulation-rules) give labiodentals two degrees: opening mild, protrusion and
  # corners strong; one group per degree (issue 18: the single mild group followed only the first)
  - id: en.cg.labiodental
    consonants: {class: labiodental}
    parameters: [ULH, LLH, JAW]
    degree: mild
    comment: "f v: the lower lip is drawn in under the teeth (LP about -2.3 mm)"
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULO/LLO/JAW mild next to a labiodental)"
  - id: en.cg.labiodental_lips
    consonants: {class: labiodental}
    parameters: [UP, LP, CR]
    degree: strong
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULP/LLP and CR strong next to a labiodental)"
  # and the protruded consonants: opening mild, width, protrusion and corners strong
  - id: en.cg.protruded
    consonants: {class: protruded}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: ULO/LLO/JAW mild next to tS SS q w)"
  - id: en.cg.protruded_lips
    consonants: {class: protruded}
    parameters: [LW, UP, LP, CR]
    degree: strong
    source: "docs/sources.md#greta-coarticulation-rules (Greta CalculationCoarticulation.java: LW, ULP/LLP and CR strong next to tS SS q w)"
