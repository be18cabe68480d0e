# yaml-language-server: $schema=../../schemas/correlation.schema.json
# Correlation rules (paper §8): muscular phenomena applied after coarticulation, in the order written.
# "when a bilabial consonant (as /b/) is uttered, lip compression must appear. Thus when a strong lip
# closing occurs the FAPs on the external boundary of the lips must be further lowered down."
provenance:
  kind: published
  source: "Greta lipToFap gains (Viseme.java, LipModel.java; docs/sources.md#greta-correlation), ported by FAP number"
rules:
  - id: cs.corr.bilabial_closure
    when: {class: bilabial}
    max: {ULH: 0.0, LLH: 0.0}
    comment: "A bilabial always closes: coarticulation may never open it (hard constraint, docs/sources.md#sampling-constraints)."
    source: "paper §8; docs/sources.md#sampling-constraints"
  - id: cs.corr.bilabial_compression
    when: {class: bilabial}
    fap_gain: {51: 3.0, 55: 3.0, 56: 3.0}
    comment: "Lip compression: the outer upper-lip FAPs are lowered further (Greta G2 x3)."
    source: "paper §8; docs/sources.md#greta-correlation"
  - id: cs.corr.spreading_thins_lips
    when: {not: {class: bilabial}, params: {LW: {gt: 0.0}}}
    fap_gain: {4: 0.9, 8: 0.9, 9: 0.9, 51: 0.7, 55: 0.7, 56: 0.7, 5: 0.9, 10: 0.9, 11: 0.9, 52: 0.6, 57: 0.6, 58: 0.6}
    comment: "Lip stretching: when the width increases the lips get thinner."
    source: "paper §7.1, §8; docs/sources.md#greta-correlation (G1-G4 x0.9/0.7/0.9/0.6)"
  - id: cs.corr.rounding_thickens_lips
    when: {not: {class: bilabial}, params: {LW: {lt: 0.0}}}
    fap_gain: {51: 1.1, 55: 1.1, 56: 1.1, 52: 1.1, 57: 1.1, 58: 1.1}
    comment: "Rounded lips thicken (outer contours x1.1)."
    source: "docs/sources.md#greta-correlation"
  - id: cs.corr.bilabial_spill_over
    when: [{not: {class: bilabial}, prev: {class: bilabial}}, {not: {class: bilabial}, next: {class: bilabial}}]
    fap_gain: {51: 0.8, 55: 0.8, 56: 0.8, 52: 0.8, 57: 0.8, 58: 0.8}
    comment: "Pressure spill-over next to a bilabial."
    source: "docs/sources.md#greta-correlation"
