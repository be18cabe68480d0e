# yaml-language-server: $schema=../../schemas/consonant-groups.schema.json
# English consonant groups acting on vowels (paper §8), after the MPEG-4 / Fisher viseme classes
# (phonetics.md §7.1) and the Italian groups: bilabials act on opening, labiodentals on opening and the
# lower lip, the protruded class (/ʃ ʒ tʃ dʒ w ɹ/) on every parameter.
provenance:
  kind: derived
  source: "paper §8; phonetics.md §2.2 (Greta vowel rules), §7.1 (viseme classes), §7.3 (/ɹ/ rounding)"
groups:
  - id: en.cg.bilabial
    consonants: {class: bilabial}
    parameters: [ULH, LLH, JAW]
    degree: mild
    source: "paper §8"
  - id: en.cg.labiodental
    consonants: {class: labiodental}
    parameters: [ULH, LLH, JAW, UP, LP, CR]
    degree: mild
    source: "phonetics.md §2.2"
  - id: en.cg.protruded
    consonants: {class: protruded}
    parameters: [ULH, LLH, JAW, LW, UP, LP, CR]
    degree: strong
    source: "phonetics.md §2.2, §7.3"
