# yaml-language-server: $schema=../schemas/face.schema.json
# The 7 labial parameters -> MPEG-4 FAPs, and how the lip model and facial expressions compose.
provenance:
  kind: published
  source: "Greta LipModel.java / Viseme.java lipToFap (phonetics.md §1.3, §2.4): gains ULO x8, LLO x38, JAW x11, LW x15, ULP x70, LLP x70, CR x1; G4's group gets 0.5 of the LLO displacement; speech-over-emotion priority bilabial/labiodental 1000, other phones 500, pause 0 (of 1000)"
  rule: "signs follow the MPEG-4 directions (formats.md §4): ULH (upper lip up) drives the 'lower_t_*' FAPs negatively, LLH (lower lip down) the 'raise_b_*' FAPs negatively"
lips:
  - {param: ULH, faps: [lower_t_midlip, lower_t_lip_lm, lower_t_lip_rm, lower_t_midlip_o, lower_t_lip_lm_o, lower_t_lip_rm_o], gain: -8}
  - {param: LLH, faps: [raise_b_midlip, raise_b_lip_lm, raise_b_lip_rm], gain: -38}
  - {param: LLH, faps: [raise_b_midlip_o, raise_b_lip_lm_o, raise_b_lip_rm_o], gain: -19}
  - {param: JAW, faps: [open_jaw], gain: 11}
  - {param: LW, faps: [stretch_l_cornerlip, stretch_r_cornerlip, stretch_l_cornerlip_o, stretch_r_cornerlip_o], gain: 15}
  - {param: UP, faps: [push_t_lip], gain: 70}
  - {param: LP, faps: [push_b_lip], gain: 70}
  - {param: CR, faps: [raise_l_cornerlip, raise_r_cornerlip, raise_l_cornerlip_o, raise_r_cornerlip_o], gain: 1}
overlap: max
# Lip opening keeps the phonetic distinctions, lip corners carry the emotion (Padova, phonetics.md §1.2):
# the vertical lip FAPs, jaw and protrusion belong to speech; corners and width add the expression.
default: add
mouth:
  open_jaw: lips
  lower_t_midlip: lips
  raise_b_midlip: lips
  lower_t_lip_lm: lips
  lower_t_lip_rm: lips
  raise_b_lip_lm: lips
  raise_b_lip_rm: lips
  push_b_lip: lips
  push_t_lip: lips
  lower_t_midlip_o: lips
  raise_b_midlip_o: lips
  lower_t_lip_lm_o: lips
  lower_t_lip_rm_o: lips
  raise_b_lip_lm_o: lips
  raise_b_lip_rm_o: lips
priority:
  - {when: {class: [bilabial, labiodental]}, value: 1.0}
  - {when: {type: consonant}, value: 0.5}
  - {when: {type: vowel}, value: 0.5}
closure_classes: [bilabial]
