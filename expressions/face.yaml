# yaml-language-server: $schema=../schemas/face.schema.json
# The 7 labial parameters -> MPEG-4 FAPs, and how the lip model and facial expressions compose.
provenance:
  kind: published
  source: "Greta LipModel.java / Viseme.java lipToFap (docs/sources.md#labial-parameters, docs/sources.md#greta-correlation): gains ULO x8, LLO x38, JAW x11, LW x15, ULP x70, LLP x70, CR x1; G4's group gets 0.5 of the LLO displacement; speech-over-emotion priority bilabial/labiodental 1000, other phones 500, pause 0 (of 1000)"
  rule: "signs follow the MPEG-4 directions (docs/sources.md#mpeg4-fba): ULH (upper lip up) drives the 'lower_t_*' FAPs negatively, LLH (lower lip down) the 'raise_b_*' FAPs negatively"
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
# One owner of the mouth while speaking (issue 30; paper §7: the emotion of the lips is computed in the
# lip model, from the emotional viseme tables): an expression's lip opening, jaw, protrusion and lip
# width are left out while the lips speak and show fully outside speech, fading over
# `speaking.crossfade` at its edges (policy `speech`). Without this the emotion reached the mouth twice:
# the emotional tables, then half of the expression's FAPs on top (anger's lip tightener halved the
# lower-lip opening, and the outer upper lip went down while the inner went up: the contours crossed).
# The corner raise stays the expression's (`add`): the lip model's CR drives it with Greta's gain 1, so
# the tables carry about 1-2 FAPU of it, and a smile would vanish whenever the agent speaks. Brows, eyes
# and head add the expression.
default: add
# Co-occurring expressions on one face region (issue 30). Greta composes complex expressions face area by
# face area, each area showing one of the expressions (Niewiadomski & Pelachaud 2010, "Affect expression in
# ECAs: application to politeness displays", Int. J. Human-Computer Studies 68:851-871: eight face areas).
# Here the expressions in a region are ranked by their communicative function, and a weaker one shows by
# as much as its envelope exceeds the stronger ones' (values x max(0, envelope - stronger envelope)), so
# transitions stay smooth and an affect keeps its temporal course (paper Fig. 3) when both start together. Without it the
# largest magnitude won FAP by FAP: the theme's gen-spec brow raise (+372) beat anger's frown (-234) on the
# middle brows of the paper's §5 example, a surprised face where the paper's Fig. 4 shows anger.
regions:
  brows:
    faps: [raise_l_i_eyebrow, raise_r_i_eyebrow, raise_l_m_eyebrow, raise_r_m_eyebrow, raise_l_o_eyebrow,
           raise_r_o_eyebrow, squeeze_l_eyebrow, squeeze_r_eyebrow]
    order: [affect, affective, certainty, belief-relation, meta-cognitive, emphasis, adjectival, performative]
    source: "proposed: an affect is the speaker's state over its whole span (paper §4-5: its intensity and temporal course are the expressivity being modelled), certainty and belief relations mark a proposition, emphasis and adjectival signals a word, a performative the act; the more lasting and the more specific meaning keeps the brows"
  eyelids:
    faps: [close_t_l_eyelid, close_t_r_eyelid, close_b_l_eyelid, close_b_r_eyelid]
    order: [blink, affect, affective, certainty, belief-relation, meta-cognitive, emphasis, adjectival, performative]
    source: "proposed: a blink is physiological and always completes (Stern et al. 1984: a blink closes the lid fully); after it, the same order as the brows"
# The outer lip contour never lies inside the inner one (issue 30): an expression's outer-lip FAPs outside
# speech (anger's lip tightener) could push the outer upper lip below the inner one. The neutral face's lip
# thicknesses are moue's player face (engine/moue/player/geometry.py: published adult averages, Farkas 1994).
contours:
  min_lip: 1.2
  mns_mm: 28.0
  source: "moue's MPEG-4 neutral face (player/geometry.py): mouth-nose 28 mm, upper lip 8.0 mm at the middle and 9.5 at the bow, lower lip 10.5 and 9.0, a pressed lip at least 1.2 mm (proposed)"
  pairs:
    - {inner: lower_t_midlip, outer: lower_t_midlip_o, thickness: 8.0}
    - {inner: lower_t_lip_lm, outer: lower_t_lip_lm_o, thickness: 9.5}
    - {inner: lower_t_lip_rm, outer: lower_t_lip_rm_o, thickness: 9.5}
    - {inner: raise_b_midlip, outer: raise_b_midlip_o, thickness: 10.5}
    - {inner: raise_b_lip_lm, outer: raise_b_lip_lm_o, thickness: 9.0}
    - {inner: raise_b_lip_rm, outer: raise_b_lip_rm_o, thickness: 9.0}
speaking:
  crossfade: 0.12
  source: "proposed: 3 frames at 25 fps, about two phones at normal rate (Italian 14.1 phones/s: 71 ms a phone), so an expression's mouth returns within a short pause and not inside a word"
  # The outer upper lip follows the inner one by the lip model's gains (lips: above, and the correlation
  # rules), and while speaking Greta's lips also carry a base tension: the outer upper contour sits lower,
  # the lip thinner (issue 30 item 3). The three outer upper-lip points, on the speaking curve above.
  tension:
    faps: {lower_t_midlip_o: 48.5, lower_t_lip_lm_o: 48.5, lower_t_lip_rm_o: 48.5}
    source: "derived: the intercept of the linear fit F51 = 0.89 x F4 + 48.5 FAPU of Greta's lip output within speech (docs/sources.md, 'Greta's outer-lip tension'); the slope is left to the lip model's gains and correlation rules; the bow points (FAPs 55, 56) take the mid point's value (assumed: no fit of their own)"
mouth:
  open_jaw: speech
  lower_t_midlip: speech
  raise_b_midlip: speech
  stretch_l_cornerlip: speech
  stretch_r_cornerlip: speech
  lower_t_lip_lm: speech
  lower_t_lip_rm: speech
  raise_b_lip_lm: speech
  raise_b_lip_rm: speech
  thrust_jaw: speech
  shift_jaw: speech
  push_b_lip: speech
  push_t_lip: speech
  lower_t_midlip_o: speech
  raise_b_midlip_o: speech
  stretch_l_cornerlip_o: speech
  stretch_r_cornerlip_o: speech
  lower_t_lip_lm_o: speech
  lower_t_lip_rm_o: speech
  raise_b_lip_lm_o: speech
  raise_b_lip_rm_o: speech
